"""fix cfd/drag: drag laws, rotational torque, relaxation times, MPI, bad input, and the
Lawryshyn cantilever (docs/fix_cfd_drag.md, docs/validation.md)."""
from __future__ import annotations

import math

import numpy as np
import pytest

from conftest import by_id, commands
from vortexfiber import fiber, field, run

RHO, MU, D = 1.2, 1.8e-5, 20e-6


# ------------------------------------------------------------------ reference formulas (Python)
def paper_cd(Re, theta):
    """seed eq. 28-29 as reconstructed in docs/fix_cfd_drag.md (theta from the rod axis; the
    sin(theta) law is the normal coefficient, the cos(theta) law the tangential one)."""
    cdt = 0.9 * Re**-0.316 * max(math.cos(theta), 0) ** 1.355 + 0.078 * max(math.sin(2 * theta), 0) ** 1.12
    cdn = 0.811 * max(math.sin(theta), 0) ** 1.395 + 10.593 * Re**-0.847 * max(math.sin(theta), 0) ** 0.895
    return cdn, cdt


def cotton_cd(Re):
    c = 10.35 * Re**-0.825 if Re < 0.8 else 10.8 * Re**-0.876
    return c, 0.5 * c


def expected_force(law, vrel, t, l, Lf, rho=RHO, mu=MU):
    V = np.linalg.norm(vrel)
    vt = np.dot(vrel, t) * t
    vn = vrel - vt
    Re = rho * D * V / mu
    if law in ("stokes", "stokes/rft"):
        lg = math.log(Lf / D)
        cn, ct = (0.0, 0.0) if law == "stokes" else (0.5, -0.5)
        return 4 * math.pi * mu * l / (lg + cn) * vn + 2 * math.pi * mu * l / (lg + ct) * vt
    if law == "sphere":
        return 3 * math.pi * mu * D * (1 + 0.15 * Re**0.687) * vrel
    theta = math.acos(min(1.0, abs(np.dot(vrel, t)) / V))
    cdn, cdt = paper_cd(Re, theta) if law == "paper" else cotton_cd(Re)
    return 0.5 * rho * D * l * V * (cdn * vn + cdt * vt)


def still_field(tmp_path, name="still.vtk", **kw):
    g = field.from_function(field.Uniform((0.0, 0.0, 0.0)), (-1e-3, 1e-3, -1e-3, 1e-3, -1e-3, 1e-3), 2.5e-4,
                            kw.get("rho", RHO), kw.get("mu", MU))
    return g.write_vtk(tmp_path / name)


def _array_offset(raw: bytes, name: str) -> tuple[int, int]:
    """Byte offset of the first value of array ``name`` in a grid file written by Grid.write_vtk,
    and its number of components."""
    for head, nc in ((f"VECTORS {name} double\n".encode(), 3),
                     (f"SCALARS {name} double 1\nLOOKUP_TABLE default\n".encode(), 1)):
        k = raw.find(head)
        if k >= 0:
            return k + len(head), nc
    raise KeyError(name)


def patch_value(src, dst, name, point, value, comp=0):
    """Copy a grid file, replacing component ``comp`` of array ``name`` at flat grid point
    ``point`` (x fastest) by ``value`` (big-endian double): a bad file the Python writer refuses."""
    raw = bytearray(src.read_bytes())
    off, nc = _array_offset(bytes(raw), name)
    k = off + 8 * (point * nc + comp)
    raw[k:k + 8] = np.array([value], ">f8").tobytes()
    dst.write_bytes(bytes(raw))
    return dst


def little_endian_copy(src, dst, npts):
    """The same grid with every array's doubles written little-endian."""
    raw = bytearray(src.read_bytes())
    for name in field.grid.ARRAYS:
        try:
            off, nc = _array_offset(bytes(raw), name)
        except KeyError:
            continue
        n = 8 * npts * nc
        raw[off:off + n] = np.frombuffer(bytes(raw[off:off + n]), ">f8").astype("<f8").tobytes()
    dst.write_bytes(bytes(raw))
    return dst


def fiber_scene(lmp, tmp_path, n_rods=4, rod=1e-4, extra=""):
    f = fiber.straight(n_rods * rod, n_rods=n_rods, start=(-0.5 * n_rods * rod, 0, 0), diameter=D)
    data = fiber.write_data(tmp_path / "f.data", f, box=(-1e-3, 1e-3, -1e-3, 1e-3, -1e-3, 1e-3))
    commands(lmp, f"""
        units si
        atom_style bpm/sphere
        boundary f f f
        read_data {data}
        bond_style zero
        bond_coeff *
        comm_modify cutoff 3e-4
        fix br all beadrod 8e9 nu 0.0 dtcheck auto
        timestep 1e-9
        {extra}
    """)
    return f


# ------------------------------------------------------------------ drag laws on a fixed rod
@pytest.mark.parametrize("law", ["paper", "stokes", "stokes/rft", "cotton"])
def test_drag_on_fixed_rod_matches_formulas(lmp, tmp_path, law):
    still = still_field(tmp_path)
    fiber_scene(lmp, tmp_path)
    lmp.command(f"fix d all cfd/drag {still} drag {law}")
    t = np.array([1.0, 0.0, 0.0])
    Lf = 4e-4
    for deg in (0, 30, 60, 90):
        th = math.radians(deg)
        for Re in (1e-2, 1e-1, 1.0, 10.0, 100.0):
            V = Re * MU / (RHO * D)
            vrel = V * np.array([math.cos(th), math.sin(th), 0.0])
            lmp.command(f"velocity all set {-vrel[0]:.17g} {-vrel[1]:.17g} 0")  # gas still, bead moves
            lmp.command("run 0")
            f = by_id(lmp, "f")
            scale = np.linalg.norm(expected_force(law, vrel, t, 1e-4, Lf))
            np.testing.assert_allclose(f[2], expected_force(law, vrel, t, 1e-4, Lf), rtol=1e-9, atol=1e-9 * scale,
                                       err_msg=f"{law} theta={deg} Re={Re}")
            # an end bead carries half a rod
            np.testing.assert_allclose(f[0], expected_force(law, vrel, t, 5e-5, Lf), rtol=1e-9,
                                       atol=1e-9 * scale)
            tot = np.array([lmp.extract_fix("d", 0, 1, k) for k in range(3)])
            np.testing.assert_allclose(tot, f.sum(axis=0), rtol=1e-9, atol=1e-9 * scale)
            assert abs(lmp.extract_fix("d", 0, 1, 6) - Re) < 1e-9 * Re


def test_drag_coefficients_positive_and_bounded(lmp, tmp_path):
    """C_Dn, C_Dt recovered from the fix's forces: > 0 and finite on theta in [0, pi/2],
    Re_p in [1e-3, 1e3] (paper and cotton laws)."""
    still = still_field(tmp_path)
    fiber_scene(lmp, tmp_path)
    for law in ("paper", "cotton"):
        lmp.command(f"fix d all cfd/drag {still} drag {law}")
        for th in np.linspace(0, math.pi / 2, 7):
            for Re in np.logspace(-3, 3, 7):
                V = Re * MU / (RHO * D)
                vrel = V * np.array([math.cos(th), math.sin(th), 0.0])
                lmp.command(f"velocity all set {-vrel[0]:.17g} {-vrel[1]:.17g} 0")
                lmp.command("run 0")
                f = by_id(lmp, "f")[2]
                q = 0.5 * RHO * D * 1e-4 * V
                if abs(vrel[1]) > 1e-12 * V:
                    cdn = f[1] / (q * vrel[1])
                    assert 0 < cdn < 1e4, (law, th, Re, cdn)
                if abs(vrel[0]) > 1e-12 * V:
                    cdt = f[0] / (q * vrel[0])
                    assert 0 < cdt < 1e4, (law, th, Re, cdt)
        lmp.command("unfix d")


def test_paper_law_normal_drag_exceeds_axial(lmp, tmp_path):
    """A slender body drags more across the flow than along it (Stokes limit: 2x); the seed's
    eq. 28-29 with its printed labels would give the opposite, hence the reconstruction."""
    still = still_field(tmp_path)
    fiber_scene(lmp, tmp_path)
    lmp.command(f"fix d all cfd/drag {still} drag paper")
    for Re in np.logspace(-2, 2, 5):
        V = Re * MU / (RHO * D)
        drag = []
        for direction in ((0.0, 1.0), (1.0, 0.0)):  # across the fiber (along y), along it (x)
            lmp.command(f"velocity all set {-V * direction[0]:.17g} {-V * direction[1]:.17g} 0")
            lmp.command("run 0")
            drag.append(np.linalg.norm(by_id(lmp, "f")[2]))
        assert drag[0] > 1.5 * drag[1], (Re, drag)


# ------------------------------------------------------------------ spheres and torque
def sphere_scene(lmp, still, extra=""):
    commands(lmp, f"""
        units si
        atom_style sphere
        boundary f f f
        region b block -1e-3 1e-3 -1e-3 1e-3 -1e-3 1e-3
        create_box 1 b
        create_atoms 1 single 0 0 0
        set atom 1 diameter {D} density 1000
        {extra}
    """)


def test_torque_stokes_limit(lmp, tmp_path):
    still = still_field(tmp_path)
    sphere_scene(lmp, still)
    w = np.array([300.0, -200.0, 50.0])
    lmp.command(f"set atom 1 omega {w[0]} {w[1]} {w[2]}")
    lmp.command(f"fix d all cfd/drag {still} torque lukerchenko")
    lmp.command("run 0")
    # Re_p = 0: M = pi mu D^3 (Omega_f - omega) exactly
    np.testing.assert_allclose(by_id(lmp, "torque")[0], -math.pi * MU * D**3 * w, rtol=1e-12)
    # with translation the seed's factor (1 + 0.0044 Re_p^1/2) applies
    V = 5.0
    Re = RHO * D * V / MU
    lmp.command(f"velocity all set {V} 0 0")
    lmp.command("run 0")
    np.testing.assert_allclose(by_id(lmp, "torque")[0], -math.pi * MU * D**3 * w * (1 + 0.0044 * math.sqrt(Re)),
                               rtol=1e-12)
    np.testing.assert_allclose([lmp.extract_fix("d", 0, 1, k) for k in (3, 4, 5)],
                               by_id(lmp, "torque")[0], rtol=1e-12)
    # sphere drag of the moving bead: Schiller-Naumann
    np.testing.assert_allclose(by_id(lmp, "f")[0], [-3 * math.pi * MU * D * V * (1 + 0.15 * Re**0.687), 0, 0], rtol=1e-12)


def test_spinning_bead_decays_at_stokes_rate(lmp, tmp_path):
    still = still_field(tmp_path)
    sphere_scene(lmp, still)
    m = 1000 * math.pi * D**3 / 6
    tau = 0.1 * m * D**2 / (math.pi * MU * D**3)  # J / (pi mu D^3), J = m D^2 / 10
    dt = tau / 2000
    commands(lmp, f"""
        set atom 1 omega 0 0 1000
        fix d all cfd/drag {still} torque stokes
        fix n all nve/sphere
        timestep {dt}
        run 2000
    """)
    wz = np.array(lmp.numpy.extract_atom("omega"))[0, 2]
    # velocity Verlet sees the torque with a half-step lag: relative error ~ t dt / (2 tau^2) = 2.5e-4
    assert abs(wz / 1000 / math.exp(-1.0) - 1) < 5e-4, wz


def test_free_bead_reaches_flow_speed(lmp, tmp_path):
    U = 0.05
    g = field.from_function(field.Uniform((U, 0, 0)), (-1e-3, 1e-3, -1e-3, 1e-3, -1e-3, 1e-3), 2.5e-4, RHO, MU)
    path = g.write_vtk(tmp_path / "u.vtk")
    sphere_scene(lmp, path)
    m = 1000 * math.pi * D**3 / 6
    tau = m / (3 * math.pi * MU * D)
    dt = tau / 1000
    commands(lmp, f"""
        fix d all cfd/drag {path}
        fix n all nve/sphere
        timestep {dt}
        run 2000
    """)
    vx = np.array(lmp.numpy.extract_atom("v"))[0, 0]
    # m dv/dt = 3 pi mu D (U - v)(1 + 0.15 Re^0.687), integrated accurately
    from scipy.integrate import solve_ivp

    def rhs(_t, v):
        Re = RHO * D * abs(U - v[0]) / MU
        return [3 * math.pi * MU * D * (1 + 0.15 * Re**0.687) * (U - v[0]) / m]

    ref = solve_ivp(rhs, (0, 2000 * dt), [0.0], rtol=1e-11, atol=1e-14).y[0, -1]
    # the integrator's half-step lag of a velocity-dependent force: O(dt / tau) = 1e-3 relative
    assert abs(vx - ref) < 5e-4 * U, (vx, ref)
    assert abs(vx / U - (1 - math.exp(-2))) < 0.01  # the Stokes time constant m / (3 pi mu D)


def test_free_fiber_relaxes_with_slender_body_time_constants(lmp, tmp_path):
    """A straight fiber in a uniform flow at 30 deg to its axis (stokes law, heavy gas): the
    normal and axial velocity components relax with tau_n = rho_f A ln(L/D) / (4 pi mu) and
    tau_t = 2 tau_n, and the fiber does not turn."""
    mu = 1.8e-3
    Uv = 0.01 * np.array([math.cos(math.radians(30)), math.sin(math.radians(30)), 0.0])
    g = field.from_function(field.Uniform(tuple(Uv)), (-2e-3, 2e-3, -2e-3, 2e-3, -1e-3, 1e-3), 2.5e-4, RHO, mu)
    path = g.write_vtk(tmp_path / "u.vtk")
    fiber_scene(lmp, tmp_path, n_rods=5)
    L = 5e-4
    tau_n = 1540 * math.pi * D**2 / 4 * math.log(L / D) / (4 * math.pi * mu)
    dt = 1e-7
    n = int(round(tau_n / dt))
    commands(lmp, f"""
        fix d all cfd/drag {path} drag stokes
        fix n all nve/bpm/sphere
        timestep {dt}
        run {n}
    """)
    t = n * dt
    v = np.array(lmp.numpy.extract_atom("v"))
    np.testing.assert_allclose(v[:, 0], Uv[0] * (1 - math.exp(-t / (2 * tau_n))), rtol=2e-3)
    np.testing.assert_allclose(v[:, 1], Uv[1] * (1 - math.exp(-t / tau_n)), rtol=2e-3)
    x = by_id(lmp, "x")
    assert np.ptp(x[:, 1]) < 1e-9 * L  # still straight along x


# ------------------------------------------------------------------ MPI
MPI_SCRIPT = """
units si
atom_style bpm/sphere
boundary f f f
processors 2 1 1
read_data {data}
bond_style zero
bond_coeff *
comm_modify cutoff 3e-4
fix br all beadrod 8e9 nu 0.0 dtcheck auto
fix d all cfd/drag {grid} drag paper torque lukerchenko
fix n all nve/bpm/sphere
timestep 1e-7
thermo_style custom step f_d[1] f_d[2] f_d[3] f_d[4] f_d[7]
thermo_modify format float %.15g
thermo 100
dump o all custom 100 {dump} id fx fy fz tqx tqy tqz
dump_modify o sort id format float %.17g
run 100
"""


def test_same_forces_on_one_and_two_ranks(tmp_path):
    bv = field.BurgersVortex(circulation=2e-3, core_radius=5e-4, strain=200.0, axial_velocity=1.0)
    grid = field.from_function(bv, (-1.5e-3, 1.5e-3, -1.5e-3, 1.5e-3, -1.5e-3, 1.5e-3), 1e-4, RHO, MU).write_vtk(
        tmp_path / "bv.vtk")
    f = fiber.polyline([(-8e-4, 1e-4, 0), (0, 3e-4, 2e-4), (8e-4, 0, -1e-4)], n_rods=16, diameter=D)
    data = fiber.write_data(tmp_path / "f.data", f, box=(-1.5e-3, 1.5e-3, -1.5e-3, 1.5e-3, -1.5e-3, 1.5e-3))
    out = {}
    for np_ in (1, 2):
        d = tmp_path / f"r{np_}"
        d.mkdir()
        script = d / "in.mpi"
        script.write_text(MPI_SCRIPT.format(data=data, grid=grid, dump=d / "f.dump").replace(
            "processors 2 1 1", "processors 2 1 1" if np_ == 2 else ""))
        run.run_script(script, nprocs=np_, cwd=d, log=None)
        lines = (d / "f.dump").read_text().splitlines()
        last = max(i for i, s in enumerate(lines) if s.startswith("ITEM: ATOMS"))
        out[np_] = np.loadtxt(lines[last + 1:])
    a, b = out[1], out[2]
    assert a.shape == (17, 7)
    scale = np.abs(a[:, 1:4]).max()
    np.testing.assert_allclose(b[:, 1:4], a[:, 1:4], rtol=0, atol=1e-9 * scale)
    np.testing.assert_allclose(b[:, 4:], a[:, 4:], rtol=0, atol=1e-9 * np.abs(a[:, 4:]).max())
    assert scale > 0


# ------------------------------------------------------------------ bad input
def _err(lmp, cmd, *needles):
    with pytest.raises(Exception) as e:
        lmp.command(cmd)
    for s in needles:
        assert s in str(e.value), str(e.value)


def test_bad_input_errors(lmp, tmp_path):
    sphere_scene(lmp, None)
    good = still_field(tmp_path)
    _err(lmp, f"fix d all cfd/drag {tmp_path / 'missing.vtk'}", "missing.vtk", "cannot open")
    raw = good.read_bytes()
    (tmp_path / "trunc.vtk").write_bytes(raw[: len(raw) - 100])
    _err(lmp, f"fix d all cfd/drag {tmp_path / 'trunc.vtk'}", "trunc.vtk", "truncated")
    (tmp_path / "size.vtk").write_bytes(raw.replace(b"POINT_DATA 729", b"POINT_DATA 700"))
    _err(lmp, f"fix d all cfd/drag {tmp_path / 'size.vtk'}", "size.vtk", "POINT_DATA 700")
    (tmp_path / "comp.vtk").write_bytes(raw.replace(b"SCALARS density double 1", b"SCALARS density double 2"))
    _err(lmp, f"fix d all cfd/drag {tmp_path / 'comp.vtk'}", "comp.vtk", "density")
    g = field.read_vtk(good)
    patch_value(good, tmp_path / "nan.vtk", "velocity", 1 + 9 * (2 + 9 * 3), np.nan)
    _err(lmp, f"fix d all cfd/drag {tmp_path / 'nan.vtk'}", "nan.vtk", "NaN", "(1, 2, 3)")
    _err(lmp, f"fix d all cfd/drag {good} drag magic", "drag law", "magic")
    _err(lmp, f"fix d all cfd/drag {good} torque spin", "torque", "spin")
    _err(lmp, f"fix d all cfd/drag {good} colour red", "Unknown fix cfd/drag keyword colour")
    _err(lmp, f"fix d all cfd/drag {good} mu -1", "mu must be > 0")
    field.Grid(g.origin, g.spacing, np.zeros_like(g.velocity), None, None).write_vtk(tmp_path / "novisc.vtk")
    _err(lmp, f"fix d all cfd/drag {tmp_path / 'novisc.vtk'} rho 1.2", "no viscosity", "keyword mu")
    lmp.command(f"fix d all cfd/drag {good} drag paper")
    _err(lmp, "run 0", "paper needs a fiber")
    lmp.command("unfix d")
    # a bead outside the field domain: error naming the bead and its position
    small = field.from_function(field.Uniform(), (1e-4, 5e-4, -1e-4, 1e-4, -1e-4, 1e-4), 1e-4, RHO, MU)
    small.write_vtk(tmp_path / "small.vtk")
    lmp.command(f"fix d all cfd/drag {tmp_path / 'small.vtk'}")
    _err(lmp, "run 0", "bead 1 at (0, 0, 0)", "outside the domain")
    lmp.command("unfix d")
    lmp.command(f"fix d all cfd/drag {tmp_path / 'small.vtk'} outside still")
    lmp.command("velocity all set 1 0 0")
    lmp.command("run 0")
    Re = RHO * D / MU
    np.testing.assert_allclose(by_id(lmp, "f")[0], [-3 * math.pi * MU * D * (1 + 0.15 * Re**0.687), 0, 0], rtol=1e-12)


@pytest.mark.parametrize("name,value", [("density", -1.2), ("density", 0.0), ("viscosity", 0.0),
                                        ("viscosity", -1.8e-5), ("viscosity", np.nan), ("velocity", np.nan)])
def test_field_file_with_bad_gas_state_is_refused(lmp, tmp_path, name, value):
    """Regression: density or viscosity <= 0 or NaN (and NaN velocity) at one grid point of the
    file: refused naming the file, the array and the point (it gave forces of 1e249 N)."""
    sphere_scene(lmp, None)
    good = still_field(tmp_path)   # 9 x 9 x 9 points
    bad = patch_value(good, tmp_path / "bad.vtk", name, 4 + 9 * (5 + 9 * 6), value)
    _err(lmp, f"fix d all cfd/drag {bad}", "bad.vtk", f"array {name}", "(4, 5, 6)")
    # the keyword overriding the array does not make the file valid
    _err(lmp, f"fix d all cfd/drag {bad} rho 1.2 mu 1.8e-5", "bad.vtk", f"array {name}", "(4, 5, 6)")
    # the Python reader refuses it the same way
    with pytest.raises(ValueError, match=rf"bad.vtk: array {name} .* \(4, 5, 6\)"):
        field.read_vtk(bad)


def test_little_endian_field_file_is_refused(lmp, tmp_path):
    """Regression: a little-endian grid was read as velocities of 1e-320 (and density 1e-320...);
    legacy VTK binary is big-endian: the readers say the file is little-endian."""
    g = field.from_function(field.Uniform((10.0, -3.0, 0.5)), (-1e-3, 1e-3, -1e-3, 1e-3, -1e-3, 1e-3), 2.5e-4,
                            RHO, MU)
    good = g.write_vtk(tmp_path / "be.vtk")
    le = little_endian_copy(good, tmp_path / "le.vtk", 729)
    assert le.read_bytes() != good.read_bytes()
    sphere_scene(lmp, None)
    _err(lmp, f"fix d all cfd/drag {le}", "le.vtk", "array velocity is little-endian", "byte-swapped 10")
    with pytest.raises(ValueError, match="le.vtk: array velocity is little-endian"):
        field.read_vtk(le)
    # the big-endian original is read, and gives the gas velocity
    lmp.command(f"fix d all cfd/drag {good}")
    lmp.command("run 0")
    np.testing.assert_allclose(np.array(lmp.numpy.extract_fix("d", 1, 2))[0, 0:3], [10.0, -3.0, 0.5], rtol=1e-14)


def test_huge_dimensions_line_is_refused(lmp, tmp_path):
    """Regression: DIMENSIONS 100000 100000 100000 (with a matching POINT_DATA) threw std::bad_alloc."""
    sphere_scene(lmp, None)
    good = still_field(tmp_path)
    raw = good.read_bytes()
    huge = tmp_path / "huge.vtk"
    huge.write_bytes(raw.replace(b"DIMENSIONS 9 9 9", b"DIMENSIONS 100000 100000 100000")
                     .replace(b"POINT_DATA 729", b"POINT_DATA 1000000000000000"))
    _err(lmp, f"fix d all cfd/drag {huge}", "huge.vtk", "DIMENSIONS 100000 100000 100000 give 1e+15 grid points",
         "wrong DIMENSIONS or truncated file")
    with pytest.raises(ValueError, match="huge.vtk: DIMENSIONS 100000 100000 100000 give 1e"):
        field.read_vtk(huge)
    # a grid a little larger than the data: also refused before any allocation
    (tmp_path / "big.vtk").write_bytes(raw.replace(b"DIMENSIONS 9 9 9", b"DIMENSIONS 90 90 9")
                                       .replace(b"POINT_DATA 729", b"POINT_DATA 72900"))
    _err(lmp, f"fix d all cfd/drag {tmp_path / 'big.vtk'}", "big.vtk", "DIMENSIONS 90 90 9")


# ------------------------------------------------------------------ time step against the drag
def tiny_sphere(lmp, path, dt, diameter=1e-6, density=1540.0, extra="", xhi=1e-3):
    commands(lmp, f"""
        units si
        atom_style sphere
        boundary f f f
        region b block -1e-3 {xhi} -1e-3 1e-3 -1e-3 1e-3
        create_box 1 b
        create_atoms 1 single 0 0 0
        set atom 1 diameter {diameter} density {density}
        fix d all cfd/drag {path} {extra}
        fix n all nve/sphere
        timestep {dt}
    """)


def sphere_tau(V, diameter=1e-6, density=1540.0, rho=RHO, mu=MU):
    """Relaxation time of velocity perturbations of a sphere under Schiller-Naumann drag at the
    relative speed V: m / (dF/dV) = m / (k (1 + d ln k / d ln V))."""
    m = density * math.pi * diameter**3 / 6
    Re = rho * diameter * V / mu
    c = 0.15 * Re**0.687
    return m / (3 * math.pi * mu * diameter * (1 + c) * (1 + 0.687 * c / (1 + c)))


def test_explicit_drag_step_is_checked(lmp, tmp_path):
    """Regression: a 1 um cotton sphere (1540 kg/m^3) at rest in a 10 m/s flow, Stokes time
    rho_p D^2 / (18 mu) = 4.75e-6 s, at dt = 1e-5 s grew without bound; now the fix refuses,
    naming the relaxation time and the needed step."""
    assert abs(1540 * 1e-12 / (18 * MU) - 4.75e-6) < 0.01e-6
    U = 10.0
    g = field.from_function(field.Uniform((U, 0, 0)), (-1e-3, 1e-3, -1e-3, 1e-3, -1e-3, 1e-3), 2.5e-4, RHO, MU)
    path = g.write_vtk(tmp_path / "u.vtk")
    tiny_sphere(lmp, path, 1e-5)
    tau = sphere_tau(U)    # 3.99e-6 s at Re_p = 0.667
    with pytest.raises(Exception) as e:
        lmp.command("run 10")
    msg = str(e.value)
    assert "time step 1e-05 s exceeds the translational drag relaxation time" in msg, msg
    assert "bead 1" in msg and "at step 0" in msg, msg
    needed = float(msg.split("use timestep <=")[1].split()[0])
    assert abs(needed / tau - 1) < 1e-5, (needed, tau)


def test_explicit_drag_step_is_checked_on_the_fly(lmp, tmp_path):
    """The relaxation time falls as Re_p grows: a sphere pushed through still gas (fix addforce,
    terminal Re_p = 500) starts at a safe step and is stopped with the error at the step where
    its relaxation time drops below dt."""
    rho = 1000.0   # a dense gas keeps the bead in the box (terminal speed 9 m/s)
    still = still_field(tmp_path, rho=rho)
    dt = 0.3 * sphere_tau(0.0)
    tiny_sphere(lmp, still, dt)
    Vt = 500 * MU / (rho * 1e-6)
    push = 3 * math.pi * MU * 1e-6 * Vt * (1 + 0.15 * 500**0.687)
    lmp.command(f"fix push all addforce {push} 0 0")
    with pytest.raises(Exception) as e:
        lmp.command("run 1000")
    msg = str(e.value)
    assert "exceeds the translational drag relaxation time" in msg, msg
    step = int(msg.split(" at step ")[1].split(":")[0])
    Re = float(msg.split("Re_p ")[1].split(")")[0])
    assert step >= 1, msg   # accepted at setup (Re_p = 0), refused during the run
    V = Re * MU / (rho * 1e-6)
    needed = float(msg.split("use timestep <=")[1].split()[0])
    assert abs(needed / sphere_tau(V, rho=rho) - 1) < 1e-4 and needed < dt, (needed, sphere_tau(V, rho=rho), dt)


def test_rotational_drag_step_is_checked(lmp, tmp_path):
    """The rotational relaxation time J / (pi mu D^3), J = m D^2 / 10, is 0.3 of the Stokes time."""
    still = still_field(tmp_path)
    m = 1540 * math.pi * 1e-18 / 6
    tau_r = 0.1 * m * 1e-12 / (math.pi * MU * 1e-18)
    tiny_sphere(lmp, still, 2e-6, extra="torque stokes")
    assert tau_r < 2e-6 < sphere_tau(0.0)
    with pytest.raises(Exception) as e:
        lmp.command("run 0")
    msg = str(e.value)
    assert "rotational drag relaxation time" in msg, msg
    assert abs(float(msg.split("use timestep <=")[1].split()[0]) / tau_r - 1) < 1e-5, msg


def test_drag_within_the_step_limit_is_stable(lmp, tmp_path):
    """At dt = 0.9 tau (the largest step accepted is tau) the sphere relaxes monotonically to the
    gas speed; f_d[8] reports the smallest relaxation time."""
    U = 10.0
    g = field.from_function(field.Uniform((U, 0, 0)), (-1e-3, 5e-3, -1e-3, 1e-3, -1e-3, 1e-3), 2.5e-4, RHO, MU)
    path = g.write_vtk(tmp_path / "u.vtk")
    dt = 0.9 * sphere_tau(U)
    tiny_sphere(lmp, path, dt, xhi=5e-3)
    lmp.command("run 0")
    assert abs(lmp.extract_fix("d", 0, 1, 7) / sphere_tau(U) - 1) < 1e-12
    vx = []
    for _ in range(40):
        lmp.command("run 1")
        vx.append(np.array(lmp.numpy.extract_atom("v"))[0, 0])
    vx = np.array(vx)
    assert np.all(np.diff(vx) >= 0) and np.all(vx <= U * (1 + 1e-12)), vx
    assert abs(vx[-1] - U) < 1e-9 * U
    # in the flow the relaxation time is the Stokes one
    assert abs(lmp.extract_fix("d", 0, 1, 7) / sphere_tau(0.0) - 1) < 1e-6


# ------------------------------------------------------------------ Re_p against the law's range
def test_reynolds_outside_the_law_range_warns_once(lmp, tmp_path):
    """Regression: the nozzle run reached Re_p = 66,667 with the paper law without a word; the fix
    warns once per side of the law's stated range (1e-3 <= Re_p <= 1e3 for paper)."""
    rho = 100.0
    U = 500.0   # Re_p = 100 * 20e-6 * 500 / 1.8e-5 = 55,556
    g = field.from_function(field.Uniform((0, U, 0)), (-1e-3, 1e-3, -1e-3, 1e-3, -1e-3, 1e-3), 2.5e-4, rho, MU)
    path = g.write_vtk(tmp_path / "fast.vtk")
    fiber_scene(lmp, tmp_path)
    log = tmp_path / "log.lammps"
    lmp.command(f"log {log}")
    lmp.command(f"fix d all cfd/drag {path} drag paper")
    lmp.command("run 20")
    lmp.command("run 5")
    lmp.command("log none")
    text = log.read_text()
    warn = [ln for ln in text.splitlines() if "WARNING" in ln and "Re_p" in ln]
    assert len(warn) == 1, warn
    assert "above the range 0.001 <= Re_p <= 1000 of drag law paper" in warn[0], warn[0]
    Re = float(warn[0].split("Re_p = ")[1].split()[0])
    assert abs(Re / (rho * D * U / MU) - 1) < 1e-3, warn[0]
    # in range: no warning
    inst = run.lammps_with_plugin(log=str(tmp_path / "log2.lammps"))
    try:
        g2 = field.from_function(field.Uniform((0, 5.0, 0)), (-1e-3, 1e-3, -1e-3, 1e-3, -1e-3, 1e-3), 2.5e-4, RHO, MU)
        fiber_scene(inst, tmp_path)
        inst.command(f"fix d all cfd/drag {g2.write_vtk(tmp_path / 'slow.vtk')} drag paper")
        inst.command("run 20")
    finally:
        inst.close()
    assert "Re_p" not in (tmp_path / "log2.lammps").read_text()


RANGE_SCRIPT = """
units si
atom_style sphere
boundary f f f
{procs}
region b block -1e-3 1e-3 -1e-3 1e-3 -1e-3 1e-3
create_box 1 b
create_atoms 1 single -5e-4 0 0
create_atoms 1 single 5e-4 0 0
create_atoms 1 single 9e-4 0 0
set group all diameter 20e-6 density 1540
fix d all cfd/drag {grid} drag sphere
fix n all nve/sphere
timestep 1e-8
run 10
"""


def test_range_warning_reaches_rank_zero(tmp_path):
    """On 2 ranks the only bead out of range (sphere law: Re_p <= 2e5) sits on rank 1: the
    warning still appears, once, with its Re_p."""
    rho, A = 1000.0, 1.1e5
    g = field.from_function(lambda p: np.stack([0 * p[..., 0], A * (p[..., 0] + 1e-3), 0 * p[..., 0]], axis=-1),
                            (-1e-3, 1e-3, -1e-3, 1e-3, -1e-3, 1e-3), 2.5e-4, rho, MU)
    grid = g.write_vtk(tmp_path / "shear.vtk")
    Re = [rho * D * A * (x + 1e-3) / MU for x in (-5e-4, 5e-4, 9e-4)]
    assert Re[1] < 2e5 < Re[2]
    for np_ in (1, 2):
        d = tmp_path / f"r{np_}"
        d.mkdir()
        script = d / "in.range"
        script.write_text(RANGE_SCRIPT.format(grid=grid, procs="processors 2 1 1" if np_ == 2 else ""))
        proc = run.run_script(script, nprocs=np_, cwd=d, log=str(d / "log.lammps"))
        text = (d / "log.lammps").read_text()
        warn = [ln for ln in text.splitlines() if "WARNING" in ln and "Re_p" in ln]
        assert len(warn) == 1, (np_, warn, proc.stdout[-2000:])
        assert "bead 3 has Re_p = " in warn[0] and "at step 0" in warn[0], warn[0]
        assert "above the range 0 <= Re_p <= 200000 of drag law sphere" in warn[0], warn[0]
        assert abs(float(warn[0].split("Re_p = ")[1].split()[0].rstrip(",")) / Re[2] - 1) < 1e-5, warn[0]


CROSSING_SCRIPT = """
units si
atom_style sphere
boundary f f f
{procs}
region b block -1e-3 1e-3 -1e-3 1e-3 -1e-3 1e-3
create_box 1 b
create_atoms 1 single 5e-4 0 0
set group all diameter 20e-6 density 1540
velocity all set 50 0 0
fix d all cfd/drag {grid} drag sphere
fix n all nve/sphere
timestep 1e-8
run 600
"""


def test_range_warning_for_a_bead_that_leaves_the_range_between_checks(tmp_path):
    """The range is checked at run start, every 1000 steps and at the run's end (not every step):
    a bead that crosses Re_p = 2e5 (sphere law) at about step 400 of a 600-step run is reported
    once, at the end, as the worst since the start check: step 600 and its Re_p there. (A gas of
    tiny viscosity makes Re_p large while the drag stays too weak to slow the bead.)"""
    rho, mu, A = 1e-3, 1.8e-11, 1.1e5
    g = field.from_function(lambda p: np.stack([0 * p[..., 0], A * (p[..., 0] + 1e-3), 0 * p[..., 0]], axis=-1),
                            (-1e-3, 1e-3, -1e-3, 1e-3, -1e-3, 1e-3), 2.5e-4, rho, mu)
    grid = g.write_vtk(tmp_path / "shear.vtk")
    re_at = lambda x: rho * D * math.hypot(50.0, A * (x + 1e-3)) / mu
    assert re_at(5e-4) < 2e5 < re_at(8e-4)
    for np_ in (1, 2):
        d = tmp_path / f"r{np_}"
        d.mkdir()
        script = d / "in.cross"
        script.write_text(CROSSING_SCRIPT.format(grid=grid, procs="processors 2 1 1" if np_ == 2 else ""))
        proc = run.run_script(script, nprocs=np_, cwd=d, log=str(d / "log.lammps"))
        warn = [ln for ln in (d / "log.lammps").read_text().splitlines() if "WARNING" in ln and "Re_p" in ln]
        assert len(warn) == 1, (np_, warn, proc.stdout[-2000:])
        assert "bead 1 has Re_p = " in warn[0] and "at step 600," in warn[0], warn[0]
        Re = float(warn[0].split("Re_p = ")[1].split()[0].rstrip(","))
        assert abs(Re / re_at(5e-4 + 600 * 1e-8 * 50.0) - 1) < 1e-4, warn[0]


def test_masked_cell_is_an_error_by_default(lmp, tmp_path):
    ch = field.PlanePoiseuille(u_max=1.0, height=1e-3, lo=0.5e-4, flow_axis=0, wall_axis=2)
    g = field.from_function(ch, (-1e-3, 1e-3, -1e-3, 1e-3, -1e-3, 1e-3), 2.5e-4, RHO, MU, mask=ch.inside)
    path = g.write_vtk(tmp_path / "ch.vtk")
    sphere_scene(lmp, path)
    lmp.command(f"fix d all cfd/drag {path}")
    _err(lmp, "run 0", "bead 1", "masked (solid) cell")
    lmp.command("unfix d")
    lmp.command(f"fix d all cfd/drag {path} outside free")
    lmp.command("run 0")
    np.testing.assert_array_equal(by_id(lmp, "f")[0], [0, 0, 0])


# ------------------------------------------------------------------ Lawryshyn cantilever
def test_lawryshyn_cantilever(tmp_path):
    """Seed section 3.1.2 / Table 2: free-end deflection within 3 % of 24.8 um at 50 rods with the
    stokes law (Re_p ~ 1e-3), converging as rods are added (docs/validation.md)."""
    import channel_cantilever as cc

    w = cc.analytic_deflection()
    assert abs(w - 24.8e-6) < 0.05e-6   # docs/validation.md, known answer 1
    err = {}
    for n in (10, 20, 50):
        r = cc.deflection(n, tmp_path, periods=20)
        err[n] = (r["deflection"] - w) / w
    assert abs(err[50]) < 0.03
    assert abs(err[50]) < abs(err[20]) < abs(err[10]), err


def test_paper_law_readings_against_cylinder():
    """The evidence of docs/fix_cfd_drag.md ("Reading of eq. 28-29"), from the closed forms of
    vortexfiber.reference.drag: the printed labels give no cross-flow normal drag, the angle-from-normal
    reading makes axial drag exceed cross-flow drag and misses the cylinder by > 80 %; the
    swapped reading (the one implemented, checked against the plug-in to 1e-12) is within 5 % of
    the cylinder at Re_p = 1, within 35 % on 1 <= Re_p <= 100, with axial < normal drag."""
    from vortexfiber.reference import drag
    res = (1, 2, 5, 10, 20, 50, 100)
    half = math.pi / 2
    for Re in res:
        cyl = drag.white(Re)
        assert drag.reading("printed", Re, half)[0] < 1e-12 and drag.reading("printed", Re, 0.0)[1] == 0.0
        n_cd, n_ct = drag.reading("normal", Re, half)[0], drag.reading("normal", Re, 0.0)[1]
        assert n_ct > n_cd and n_cd < 0.2 * cyl
        s_cd, s_ct = drag.reading("swapped", Re, half)[0], drag.reading("swapped", Re, 0.0)[1]
        assert s_ct < s_cd and abs(s_cd / cyl - 1) < 0.35
        # the implemented law is the swapped reading
        for th in (0.0, 0.3, 0.9, half):
            assert abs(drag.reading("swapped", Re, th)[0] - paper_cd(Re, th)[0]) <= 1e-12 * paper_cd(Re, 1.0)[0]
            assert abs(drag.reading("swapped", Re, th)[1] - paper_cd(Re, th)[1]) <= 1e-12 * paper_cd(Re, 0.0)[1]
    assert abs(drag.reading("swapped", 1.0, half)[0] / drag.white(1.0) - 1) < 0.05
