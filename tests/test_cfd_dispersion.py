"""fix cfd/drag dispersion drw: the discrete random walk of the gas velocity seen by a bead
(docs/fix_cfd_drag.md, "Turbulent dispersion"). Tracer dispersion in homogeneous
isotropic turbulence gives D = (2/3) k T_L; runs are identical on 1 and 2 MPI ranks and across
write_restart/read_restart; bad k/epsilon arrays and keywords stop with clear errors."""
from __future__ import annotations

import math

import numpy as np
import pytest

from conftest import by_id, commands, dump_rows
from vortexfiber import field, run

RHO, MU = 1.2, 1.8e-5
K, EPS, CL = 1.0, 1500.0, 0.15           # m^2/s^2, m^3/s^2: T_L = C_L k / eps = 1e-4 s
T_L = CL * K / EPS
D_TRACER, RHO_P = 1e-6, 1000.0           # tau_p = rho_p D^2 / (18 mu) = 3.1e-6 s = 0.031 T_L
BOX = 5e-3


def turbulent_field(path, k=K, eps=EPS, u=(0.0, 0.0, 0.0), spacing=2.5e-3, box=BOX, kfun=None):
    """A uniform flow with k and epsilon point arrays appended to the grid file (as the CFD
    export writes them beside velocity, density and viscosity). kfun(points) -> (k, eps)
    overrides the uniform values; k=None or eps=None leaves that array out."""
    g = field.from_function(field.Uniform(u), (-box, box, -box, box, -box, box), spacing, RHO, MU)
    g.write_vtk(path)
    nx, ny, nz = g.shape
    pts = g.points()
    if kfun is not None:
        kk, ee = kfun(pts)
    else:
        kk = None if k is None else np.full((nx, ny, nz), k)
        ee = None if eps is None else np.full((nx, ny, nz), eps)
    with open(path, "ab") as fh:
        for name, a in (("k", kk), ("epsilon", ee)):
            if a is None:
                continue
            fh.write(f"SCALARS {name} double 1\nLOOKUP_TABLE default\n".encode())
            fh.write(np.ascontiguousarray(np.asarray(a, ">f8").transpose(2, 1, 0)).tobytes())
            fh.write(b"\n")
    return path


def tracer_scene(lmp, grid, n, dt, drw="dispersion drw seed 4711", seed=12345, region=1e-4):
    commands(lmp, f"""
        units si
        atom_style sphere
        boundary f f f
        atom_modify map array
        region box block -{BOX} {BOX} -{BOX} {BOX} -{BOX} {BOX}
        create_box 1 box
        region start block -{region} {region} -{region} {region} -{region} {region}
        create_atoms 1 random {n} {seed} start
        set type 1 diameter {D_TRACER}
        set type 1 density {RHO_P}
        velocity all set 0 0 0
        fix nve all nve/sphere
        fix d all cfd/drag {grid} fiber none {drw}
        timestep {dt}
    """)


@pytest.mark.parametrize("lifetime", ["constant", "random"])
def test_tracer_diffusivity_homogeneous_isotropic(lmp, tmp_path, lifetime):
    """Zero mean flow, uniform k and epsilon, 6000 tracers (tau_p = 0.031 T_L, all eddies held
    by the bead: the crossing time never cuts them). The long-time diffusivity from the growth
    of the mean-square displacement between 10 T_L and 40 T_L must be (2/3) k T_L within 5 %
    (the statistical error of the estimate is about 1.5 %); its velocity variance 2k/3 within 3 %."""
    grid = turbulent_field(tmp_path / "hit.vtk")
    n, dt = 6000, T_L / 100
    tracer_scene(lmp, grid, n, dt, drw=f"dispersion drw seed 4711 lifetime {lifetime}")
    lmp.command("compute msd all msd")
    lmp.command("thermo_style custom step c_msd[4]")
    lmp.command("run 0")
    assert lmp.extract_compute("msd", 0, 1)[3] == 0.0
    lmp.command("run 1000")                               # t1 = 10 T_L
    m1 = lmp.extract_compute("msd", 0, 1)[3]
    v2 = (by_id(lmp, "v") ** 2).mean()                    # per component
    lmp.command("run 3000")                               # t2 = 40 T_L
    m2 = lmp.extract_compute("msd", 0, 1)[3]
    D = (m2 - m1) / (6.0 * 3000 * dt)
    D_ref = 2.0 / 3.0 * K * T_L
    assert abs(D / D_ref - 1.0) < 0.05, (lifetime, D, D_ref)
    # the fluctuations themselves: variance 2k/3 per component (the tracers follow them)
    up = np.asarray(lmp.numpy.extract_fix("d", 1, 2))[:, 9:12]
    assert abs(up.var() / (2 * K / 3) - 1.0) < 0.03
    assert abs(v2 / (2 * K / 3) - 1.0) < 0.05
    assert abs(up.mean()) < 0.03 * math.sqrt(2 * K / 3)


def test_off_by_default_and_no_fluctuation_without_k(lmp, tmp_path):
    """Without the keyword the fix ignores k and epsilon and keeps its 9 per-atom columns; with
    it but k = 0 everywhere the beads see the mean flow only (no random force)."""
    grid = turbulent_field(tmp_path / "g.vtk")
    tracer_scene(lmp, grid, 20, T_L / 100, drw="")
    lmp.command("run 50")
    assert np.abs(by_id(lmp, "v")).max() == 0.0
    assert np.asarray(lmp.numpy.extract_fix("d", 1, 2)).shape == (20, 9)


def test_k_zero_gives_no_fluctuation(lmp, tmp_path):
    grid = turbulent_field(tmp_path / "g0.vtk", k=0.0)
    tracer_scene(lmp, grid, 20, T_L / 100)
    lmp.command("run 50")
    assert np.abs(by_id(lmp, "v")).max() == 0.0


# ------------------------------------------------------------------ MPI and restart identity
SCRIPT = """
variable restart index 0
variable split index 0
variable fid index d
units si
atom_style sphere
boundary f f f
processors * 1 1
atom_modify map array
if "${restart} == 0" then &
  "region box block -5e-3 5e-3 -5e-3 5e-3 -5e-3 5e-3" &
  "create_box 1 box" &
  "region start block -8e-4 -2e-4 -3e-4 3e-4 -3e-4 3e-4" &
  "create_atoms 1 random 300 777 start" &
  "set type 1 diameter 1e-6" &
  "set type 1 density 1000" &
  "velocity all set 1.0 0 0" &
else &
  "read_restart ${restart_file}"
neighbor 1e-5 bin
fix nve all nve/sphere
fix ${fid} all cfd/drag ${grid} fiber none dispersion drw seed 99 lifetime ${lifetime}
timestep 1e-6
thermo 100
run ${steps}
if "${split} == 1" then "write_restart ${restart_file}" "run ${steps}"
write_dump all custom ${dump} id x y z vx vy vz f_${fid}[10] f_${fid}[11] f_${fid}[12] modify sort id format float %.17g
"""


@pytest.fixture(scope="module", params=["constant", "random"])
def mpi_runs(request, tmp_path_factory):
    """300 tracers carried across x = 0 (the sub-domain boundary on 2 ranks) by a 1 m/s mean
    flow through turbulence with k varying in space, 2 x 300 steps (about 6 eddies each)."""
    tmp = tmp_path_factory.mktemp(f"drw_{request.param}")

    def kfun(p):
        r2 = (p ** 2).sum(axis=-1)
        return 0.5 + 0.5 * np.exp(-r2 / 4e-6), np.full(r2.shape, 2000.0)

    grid = turbulent_field(tmp / "g.vtk", u=(1.0, 0.0, 0.0), spacing=2.5e-4, kfun=kfun)
    script = tmp / "in.drw"
    script.write_text(SCRIPT)
    out = {}

    def go(name, nprocs, **extra):
        v = {"grid": grid, "lifetime": request.param, "dump": tmp / f"{name}.dump", **extra}
        run.run_script(script, v, nprocs=nprocs, cwd=tmp, log=str(tmp / f"{name}.log"))
        out[name] = dump_rows(tmp / f"{name}.dump")

    go("one", 1, steps=600)
    go("two", 2, steps=600)
    go("split1", 1, steps=300, split=1, restart_file=tmp / "s1.restart")
    go("split2", 2, steps=300, split=1, restart_file=tmp / "s2.restart")
    go("restart1", 1, steps=300, restart=1, restart_file=tmp / "s2.restart")
    go("restart2", 2, steps=300, restart=1, restart_file=tmp / "s1.restart")
    # the same restart read by a fix of another ID: it gets no eddy state back
    go("fresh", 1, steps=300, restart=1, restart_file=tmp / "s1.restart", fid="other")
    out["tmp"] = tmp
    return out


@pytest.mark.parametrize("name,ref", [("two", "one"), ("split2", "split1"), ("restart1", "split1"),
                                      ("restart2", "split1")])
def test_same_on_1_and_2_ranks_and_across_restart(mpi_runs, name, ref):
    """A straight run on 2 ranks is the 1-rank run; a run split by write_restart (1 or 2
    ranks) and continued from the file on the other number of ranks is the 1-rank split run.
    (A run split in two ``run`` commands differs from a straight one by the velocity-dependent
    drag that LAMMPS re-evaluates at setup from full-step velocities; that is not compared.)"""
    ref, other = mpi_runs[ref], mpi_runs[name]
    assert ref.shape == other.shape == (300, 10)
    np.testing.assert_array_equal(other[:, 0], ref[:, 0])
    # the tracers really crossed the sub-domain boundary and really saw fluctuations
    assert (ref[:, 1] > 0).sum() > 100 and (ref[:, 1] < 0).sum() > 0
    assert np.abs(ref[:, 7:10]).max() > 0.1
    scale = np.abs(ref[:, 1:4]).max()
    assert np.abs(other[:, 1:4] - ref[:, 1:4]).max() <= 1e-12 * scale, name
    assert np.abs(other[:, 4:10] - ref[:, 4:10]).max() <= 1e-9, name


def test_restart_carries_the_eddies(mpi_runs):
    """The eddy state is what makes the continued run identical: a fix that does not get it
    back (another fix ID) draws eddy 1 again for every bead and goes elsewhere."""
    ref, fresh = mpi_runs["split1"], mpi_runs["fresh"]
    assert np.abs(fresh[:, 7:10] - ref[:, 7:10]).max() > 0.1
    assert np.abs(fresh[:, 1:4] - ref[:, 1:4]).max() > 1e-6


def test_seed_changes_the_walk(lmp, tmp_path):
    grid = turbulent_field(tmp_path / "g.vtk")
    res = []
    for seed in (1, 2, 1):
        inst = run.lammps_with_plugin()
        tracer_scene(inst, grid, 50, T_L / 100, drw=f"dispersion drw seed {seed}")
        inst.command("run 200")
        res.append(by_id(inst, "x"))
        inst.close()
    assert np.array_equal(res[0], res[2])
    assert np.abs(res[0] - res[1]).max() > 1e-7


# ------------------------------------------------------------------ bad input
@pytest.mark.parametrize("missing", ["k", "epsilon"])
def test_missing_array_names_file(lmp, tmp_path, missing):
    kw = {"k" if missing == "k" else "eps": None}
    grid = turbulent_field(tmp_path / "nok.vtk", **kw)
    with pytest.raises(Exception, match=rf"nok.vtk: no '{missing}' array.*dispersion drw"):
        tracer_scene(lmp, grid, 5, 1e-6)


@pytest.mark.parametrize("array,value,msg", [("k", -0.1, "array k must be >= 0, has -0.1"),
                                             ("epsilon", -5.0, "array epsilon must be > 0"),
                                             ("epsilon", 0.0, "array epsilon must be > 0")])
def test_bad_values_name_file_and_point(lmp, tmp_path, array, value, msg):
    def kfun(p):
        k, e = np.full(p.shape[:3], K), np.full(p.shape[:3], EPS)
        (k if array == "k" else e)[1, 2, 3] = value
        return k, e
    grid = turbulent_field(tmp_path / "bad.vtk", kfun=kfun)
    with pytest.raises(Exception, match=rf"bad.vtk: {msg}.*at grid point \(1, 2, 3\)"):
        tracer_scene(lmp, grid, 5, 1e-6)


def test_missing_arrays_ignored_without_keyword(lmp, tmp_path):
    grid = turbulent_field(tmp_path / "plain.vtk", k=None, eps=None)
    tracer_scene(lmp, grid, 5, 1e-6, drw="")
    lmp.command("run 1")


@pytest.mark.parametrize("kw,msg", [("dispersion drw", "needs keyword seed"),
                                    ("seed 5", "need dispersion drw"),
                                    ("dispersion drw seed 0", "seed must be a positive integer"),
                                    ("dispersion drw seed 3 lifetime long", "lifetime must be constant or random"),
                                    ("dispersion drw seed 3 cl -1", "cl must be > 0"),
                                    ("dispersion walk seed 3", "dispersion must be drw or no")])
def test_bad_keywords(lmp, tmp_path, kw, msg):
    grid = turbulent_field(tmp_path / "g.vtk")
    with pytest.raises(Exception, match=msg):
        tracer_scene(lmp, grid, 5, 1e-6, drw=kw)


# ------------------------------------------------------------------ crossing time, fibers
@pytest.mark.parametrize("crossing", ["yes", "no"])
def test_crossing_time_cuts_the_eddies_of_a_fast_heavy_bead(lmp, tmp_path, crossing):
    """A 50 um bead moved at 5 m/s through still turbulent gas (fix move: the slip stays
    about 5 m/s) has tau_p ~ 1.4e-3 s >> L_e / slip, so its crossing time
    -tau_p ln(1 - L_e/(tau_p |V_rel|)) ~ L_e / |V_rel| = 2.2e-5 s << 2 T_L = 2e-4 s: over
    1e-3 s it meets ~ 1e-3 |V_rel| / L_e = 46 eddies (10 %), 5 without the crossing time."""
    grid = turbulent_field(tmp_path / "g.vtk")
    commands(lmp, f"""
        units si
        atom_style sphere
        boundary f f f
        region box block -{BOX} {BOX} -{BOX} {BOX} -{BOX} {BOX}
        create_box 1 box
        create_atoms 1 single -4e-3 0 0
        set type 1 diameter 50e-6
        set type 1 density 1000
        velocity all set 5.0 0 0
        fix mv all move linear 5.0 0 0
        fix d all cfd/drag {grid} fiber none dispersion drw seed 8 crossing {crossing}
        timestep 5e-7
        run 0
    """)
    seen = [tuple(np.asarray(lmp.numpy.extract_fix("d", 1, 2))[0, 9:12])]
    for _ in range(2000):
        lmp.command("run 1 pre no post no")
        up = tuple(np.asarray(lmp.numpy.extract_fix("d", 1, 2))[0, 9:12])
        if up != seen[-1]:
            seen.append(up)
    L_e = 0.09 ** 0.75 * K ** 1.5 / EPS
    expected = 1e-3 * 5.0 / L_e + 1 if crossing == "yes" else 1e-3 / (2 * T_L) + 1
    assert abs(len(seen) / expected - 1.0) < 0.1, (crossing, len(seen), expected)


def test_fiber_beads_get_their_own_eddies(lmp, tmp_path):
    """With a fix beadrod fiber (paper law) every bead draws its own fluctuations (per-bead
    eddies, docs/fix_cfd_drag.md): variance 2k/3 over the beads, neighbours uncorrelated."""
    from vortexfiber import fiber
    grid = turbulent_field(tmp_path / "g.vtk")
    f = fiber.straight(4e-3, n_rods=200, start=(-2e-3, 0, 0), diameter=20e-6)
    data = fiber.write_data(tmp_path / "f.data", f, box=(-BOX, BOX, -BOX, BOX, -BOX, BOX))
    commands(lmp, f"""
        units si
        atom_style bpm/sphere
        boundary f f f
        read_data {data}
        bond_style zero
        bond_coeff *
        comm_modify cutoff 3e-4
        fix br all beadrod 8e9 nu 0.0
        fix nve all nve/bpm/sphere
        fix d all cfd/drag {grid} drag paper dispersion drw seed 3
        timestep 5e-9
        run 10
    """)
    ids = np.asarray(lmp.numpy.extract_atom("id"))
    up = np.asarray(lmp.numpy.extract_fix("d", 1, 2))[np.argsort(ids), 9:12]
    assert up.shape == (201, 3)
    assert abs(up.var() / (2 * K / 3) - 1.0) < 0.15
    r = np.corrcoef(up[:-1].ravel(), up[1:].ravel())[0, 1]
    assert abs(r) < 0.1


def test_warns_once_when_eddies_are_shorter_than_the_step(tmp_path):
    """epsilon = 1e6 m^2/s^3 with k = 1 m^2/s^2: T_L = 1.5e-7 s < dt = 1e-6 s. The walk is not
    resolved: one warning naming a bead, T_L and the step (not one per step)."""
    grid = turbulent_field(tmp_path / "g.vtk", eps=1e6)
    log = tmp_path / "log.lammps"
    inst = run.lammps_with_plugin(log=str(log))
    tracer_scene(inst, grid, 20, 1e-6)
    inst.command("run 20")
    inst.close()
    text = log.read_text()
    assert text.count("WARNING: Fix cfd/drag dispersion") == 1
    assert "T_L = 1.5e-07 s" in text and "shorter than the time step 1e-06 s" in text
