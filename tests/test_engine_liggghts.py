"""The validation cases on Debian's LIGGGHTS 3.8.0 (``vortexfiber-liggghts``: ``atom_style hybrid
molecular sphere``, bead orientations carried by fix beadrod, ``fix nve/sphere``; its input scripts in
input_scripts/liggghts/) against the PyPI build running the LAMMPS scripts of input_scripts/, each on 1
and 2 ranks: every number a case reports agrees to 1e-8 relative (docs/engines.md); among them fix wall/mesh
(beads and fibers on a plate, normal and oblique, impulse and hertz; rod-edge contact; moving walls). Skipped only when
Debian's LIGGGHTS is not installed; installed but without a built ``vortexfiber-liggghts`` the tests fail
and say how to build it. The launcher look-up and the scenes' refusal of the engine are checked without it."""
from __future__ import annotations

import pathlib
import re

import numpy as np
import pytest

from vortexfiber import fiber, run, scene
from vortexfiber.reference import beam
import channel_cantilever
from conftest import REPO, make_data

LIGGGHTS_LIB = pathlib.Path("/usr/lib/x86_64-linux-gnu/libliggghts.so.3")
TOL = 1e-8
SCRIPTS = REPO / "input_scripts"

needs_liggghts = pytest.mark.skipif(
    not LIGGGHTS_LIB.is_file(),
    reason="Debian's LIGGGHTS is not installed (apt-get install liggghts libliggghts-dev)")


def _final(path: pathlib.Path) -> np.ndarray:
    """Rows of a write_dump file sorted by atom ID: id x y z vx vy vz wx wy wz."""
    return np.loadtxt(path, skiprows=9, ndmin=2)


def _dump_frames(path: pathlib.Path) -> tuple[np.ndarray, np.ndarray]:
    """Steps and rows of a one-atom dump file (every frame: id x y z omegax)."""
    lines = path.read_text().splitlines()
    steps, rows = [], []
    for k, line in enumerate(lines):
        if line.startswith("ITEM: TIMESTEP"):
            steps.append(int(lines[k + 1]))
        elif line.startswith("ITEM: ATOMS"):
            rows.append([float(v) for v in lines[k + 1].split()])
    return np.array(steps), np.array(rows)


def cantilever(alpha: float):
    def case(tmp: pathlib.Path, engine: str) -> dict:
        dump = tmp / "final.dump"
        script = SCRIPTS / ("liggghts" if engine == "liggghts" else "") / "in.cantilever_tip"
        return {"script": script, "vars": {"alpha": alpha, "steps": 1000, "dump": dump},
                "read": lambda: {"state": _final(dump)[:, 1:]}}
    return case


def vibration(mode: str):
    """Free vibration of the cantilever: bending, 2000 steps, the tip's y every 20 steps; torsion, 1500
    steps (2.3 periods), the tip's omega_x every 2 steps and the period of its zero crossings."""
    steps, every, col = (2000, 20, 1) if mode == "bending" else (1500, 2, 2)

    def case(tmp: pathlib.Path, engine: str) -> dict:
        if engine == "liggghts":
            trace = tmp / "trace.dump"

            def read():
                s, rows = _dump_frames(trace)
                assert (s == np.arange(0, steps + 1, every)).all(), s
                return _vibration_outputs(s * 6.6e-9, rows[:, 2 if mode == "bending" else 4])
            return {"script": SCRIPTS / "liggghts" / "in.cantilever_vibration",
                    "vars": {"mode": mode, "steps": steps, "every": every, "out": trace, "dump": tmp / "final.dump"},
                    "read": read}
        trace = tmp / "trace.txt"

        def read():
            t = np.loadtxt(trace, comments="#")
            return _vibration_outputs(t[:, 0], t[:, col])
        return {"script": SCRIPTS / "in.cantilever_vibration",
                "vars": {"mode": mode, "steps": steps, "every": every, "out": trace}, "read": read}

    def _vibration_outputs(t, trace) -> dict:
        out = {"trace": trace}
        if mode == "torsion":    # the bending period takes 80000 steps: its trace's start only
            out["period"] = [beam.zero_crossing_period(t, trace)]
        return out
    return case


def test_twist_data_is_make_data_output(tmp_path):
    """The torsion mode's data file on LIGGGHTS (its set has no omega) holds the twist rate of the
    LAMMPS script's set command: omega_x = 100 sin(pi x / 2L) on beads 3.., the rest at rest."""
    f = make_data().cantilever_twist()
    made = fiber.write_data(tmp_path / "t.data", f, box=(-1e-4, 1.2e-3, -1.2e-3, 1.2e-3, -1e-4, 1e-4),
                            atom_style="hybrid bond sphere").read_text()
    assert made == (SCRIPTS / "data" / "cantilever_50_twist.hybrid.data").read_text()
    assert (f.omega[:2] == 0).all() and (f.omega[:, 1:] == 0).all()
    assert f.omega[-1, 0] == pytest.approx(100.0, rel=1e-3) and (np.diff(f.omega[2:, 0]) > 0).all()


def channel(tmp: pathlib.Path, engine: str) -> dict:
    """The Lawryshyn cantilever in channel flow (fix cfd/drag, field drag, stokes law), 3000 steps."""
    style = "bpm/sphere" if engine == "pypi" else "hybrid bond sphere"
    data, grid, _ = channel_cantilever.make_case(tmp, 20, atom_style=style)
    script = SCRIPTS / ("liggghts" if engine == "liggghts" else "") / "in.cantilever_channel"
    return {"script": script,
            "vars": {"data": data, "field": grid, "L": channel_cantilever.L, "dt": 1e-7, "nsteps": 3000,
                     "gamma": 1e-9, "dump": tmp / "final.dump"},
            "read": lambda: {"state": _final(tmp / "final.dump")[:, 1:]}}


def _script(name: str, engine: str) -> pathlib.Path:
    return SCRIPTS / ("liggghts" if engine == "liggghts" else "") / name


def _tallies(path: pathlib.Path, rods: bool = False) -> dict:
    """The fix wall/mesh outputs printed at the end of a run (impacts, impacts on the wall, the
    wall's impulse x y z, [rod impacts]), compared as counts and as impulse; the run must have had
    impacts (and rod impacts)."""
    t = np.loadtxt(path, ndmin=1)
    assert t[0] > 0, f"no wall impact in {path}: {t}"
    if rods:
        assert t[5] > 0, f"no rod impact in {path}: {t}"
    return {"impacts": np.r_[t[:2], t[5:]], "impulse": t[2:5]}


def bead_plate(model: str, vt: float, nbeads: int):
    """Beads dropped on a plate (in.bead_plate, fix wall/mesh): the final state."""
    def case(tmp: pathlib.Path, engine: str) -> dict:
        from vortexfiber import geometry
        out = tmp / "final.txt"
        return {"script": _script("in.bead_plate", engine),
                "vars": {"plate": geometry.write_plate(tmp / "plate.stl"), "model": model, "vt": vt,
                         "nbeads": nbeads, "out": out},
                "read": lambda: {"state": _final(out)[:, 1:]}}
    return case


def fiber_plate(model: str, vt: float):
    """The crimped fiber dropped on a plate (in.fiber_plate, 1500 steps): final x, v, omega, f, torque,
    contact speeds and the wall's tallies."""
    def case(tmp: pathlib.Path, engine: str) -> dict:
        from vortexfiber import geometry
        dump, tallies = tmp / "final.dump", tmp / "tallies.txt"
        return {"script": _script("in.fiber_plate", engine),
                "vars": {"plate": geometry.write_plate(tmp / "plate.stl"), "model": model, "vt": vt,
                         "steps": 1500, "dump": dump, "tallies": tallies},
                "read": lambda: {"state": _final(dump)[:, 1:], **_tallies(tallies)}}
    return case


def _hybrid_data(tmp: pathlib.Path, engine: str, f, box) -> dict:
    """LIGGGHTS has no create_bonds: its scripts read the fiber the LAMMPS scripts make."""
    from vortexfiber import fiber
    if engine != "liggghts":
        return {}
    return {"data": fiber.write_data(tmp / "fiber.data", f, box=box, atom_style="hybrid bond sphere")}


def fiber_edge(model: str):
    """A fiber dropped across the top edge of a fin (in.fiber_edge): only a rod touches it."""
    def case(tmp: pathlib.Path, engine: str) -> dict:
        from vortexfiber import fiber
        from wallscene import fin_stl
        dump, tallies = tmp / "final.dump", tmp / "tallies.txt"
        f = fiber.straight(1e-3, n_rods=10, start=(-0.475e-3, 0.0, 30e-6))
        timing = {"dt": 2e-8, "steps": 500} if model == "impulse" else {"dt": 1e-9, "steps": 6000}
        return {"script": _script("in.fiber_edge", engine),
                "vars": {"fin": fin_stl(tmp / "fin.stl"), "model": model, **timing, "dump": dump,
                         "traj": tmp / "traj.dump", "tallies": tallies,
                         **_hybrid_data(tmp, engine, f, (-8e-4, 8e-4, -8e-4, 8e-4, -8e-4, 8e-4))},
                "read": lambda: {"state": _final(dump)[:, 1:], **_tallies(tallies, rods=True)}}
    return case


def rotating_can(motion: str):
    """A fiber thrown outwards in a closed can that turns (or translates): fix wall/mesh move."""
    def case(tmp: pathlib.Path, engine: str) -> dict:
        from vortexfiber import fiber, geometry
        dump = tmp / "final.dump"
        f = fiber.straight(5e-4, n_rods=5, start=(1.2e-3, -0.15e-3, -0.2e-3), direction=(0, 0.6, 0.8))
        return {"script": _script("in.fiber_rotating_cylinder", engine),
                "vars": {"can": geometry.write_can(tmp / "can.stl", 1.5e-3, 1e-3), "motion": motion,
                         "steps": 6000, "dump": dump,
                         **_hybrid_data(tmp, engine, f, (-2e-3, 2e-3, -2e-3, 2e-3, -1e-3, 1e-3))},
                "read": lambda: {"state": _final(dump)[:, 1:]}}
    return case


def nozzle_scene(tmp: pathlib.Path, engine: str) -> dict:
    """The nozzle scene of condition B (surrogate field, walls, drawn head) for 60 us (2013 steps, the
    first 18 wall impacts), written for each engine's dialect and run through scene.run. Longer runs
    part at contact events: a round-off difference decides whether a bead touches the wall in a step
    (docs/engines.md). The fix outputs come from the log's thermo line on LIGGGHTS (6 digits): not
    compared."""
    sc = scene.NozzleScene(duration=6e-5, engine="liggghts" if engine == "liggghts" else "lammps")
    files = scene.write(tmp / "scene", sc)
    return {"run": lambda nprocs: scene.run(files, paraview=False, progress=False, engine=engine, nprocs=nprocs),
            "read": lambda res: {"state": np.hstack([res["x"], res["v"]]),
                                 "impacts": [res["impacts_housing"], res["impacts_spindle"], res["step"]]}}


CASES = {
    "cantilever_small": cantilever(0.03),
    "cantilever_elastica": cantilever(2.0),
    "bending_frequency": vibration("bending"),
    "torsion_frequency": vibration("torsion"),
    "channel_cantilever": channel,
    "bead_plate_normal": bead_plate("impulse", 0.0, 1),
    "beads_plate_oblique": bead_plate("impulse", 0.5, 4),
    "beads_plate_oblique_hertz": bead_plate("hertz", 0.5, 4),
    "fiber_plate_normal": fiber_plate("impulse", 0.0),
    "fiber_plate_oblique_hertz": fiber_plate("hertz", 0.5),
    "fiber_edge_rod": fiber_edge("impulse"),
    "fiber_edge_rod_hertz": fiber_edge("hertz"),
    "rotating_can": rotating_can("move rotate 0 0 0 0 0 1 period 1e-3"),
    "moving_can": rotating_can("move linear 2 1 0"),
    "nozzle_scene": nozzle_scene,
}

_results: dict = {}


def _run(name: str, engine: str, nprocs: int, tmp_factory) -> dict:
    key = (name, engine, nprocs)
    if key not in _results:
        tmp = tmp_factory.mktemp(f"{name}_{engine}_{nprocs}")
        case = CASES[name](tmp, engine)
        if "run" in case:       # a scene: run through its own Python runner
            _results[key] = case["read"](case["run"](nprocs))
        else:
            run.run_script(case["script"], {"repo": REPO, **case["vars"]}, nprocs=nprocs, cwd=tmp,
                           log=str(tmp / "log.lammps"), engine=engine, timeout=600)
            _results[key] = case["read"]()
    return _results[key]


def _rel(a, b) -> float:
    """Largest |a - b| relative to the largest |b|."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    assert a.shape == b.shape, (a.shape, b.shape)
    assert np.abs(b).max() > 0.0, "a case must report something that is not all zero"
    return float(np.abs(a - b).max() / np.abs(b).max())


@pytest.fixture(scope="module")
def launcher():
    return run.liggghts_launcher()     # fails with how to build it


@needs_liggghts
@pytest.mark.parametrize("nprocs", [1, 2])
@pytest.mark.parametrize("name", list(CASES))
def test_liggghts_agrees_with_pypi(launcher, tmp_path_factory, name, nprocs):
    ref = _run(name, "pypi", nprocs, tmp_path_factory)
    got = _run(name, "liggghts", nprocs, tmp_path_factory)
    assert ref.keys() == got.keys()
    for k in ref:
        r = _rel(got[k], ref[k])
        print(f"{name} {nprocs} ranks {k}: relative difference {r:.3g}")
        assert r <= TOL, (name, nprocs, k, r)


@needs_liggghts
@pytest.mark.parametrize("nprocs", [1, 2])
def test_fiber_settles_on_liggghts_mesh_wall(launcher, tmp_path, nprocs):
    """A fiber moving down at 1 m/s onto a plate of LIGGGHTS's own fix mesh/surface + fix wall/gran
    (Hertz), beside fix beadrod and fix cfd/drag (still air), then damped to rest: no bead passes
    the plate (the lowest centre stays above 0.85 bead radii), the fiber comes to rest within two
    bead diameters of it, and nothing is NaN."""
    from vortexfiber import fiber, field, geometry

    radius = 10e-6
    f = fiber.straight(0.6e-3, n_rods=20, start=(-0.3e-3, 0.0, 4 * radius), direction=(1, 0, 0.1))
    box = (-1.2e-3, 1.2e-3, -1.2e-3, 1.2e-3, -0.2e-3, 0.3e-3)
    data = fiber.write_data(tmp_path / "fiber.data", f, box=box, atom_style="hybrid bond sphere")
    still = field.from_function(field.Uniform((0.0, 0.0, 0.0)), box, 1e-4, 1.225, 1.8e-5).write_vtk(tmp_path / "still.vtk")
    plate = geometry.write_plate(tmp_path / "plate.stl")
    dump, ztrace = tmp_path / "final.dump", tmp_path / "zmin.txt"
    run.run_script(SCRIPTS / "liggghts" / "in.fiber_settle_mesh",
                   {"data": data, "field": still, "plate": plate, "dump": dump, "zmin_file": ztrace},
                   nprocs=nprocs, cwd=tmp_path, log=str(tmp_path / "log.lammps"), engine="liggghts", timeout=600)
    state = _final(dump)
    zmin = np.loadtxt(ztrace, comments="#")
    assert np.isfinite(state).all() and np.isfinite(zmin).all()
    assert zmin[0] > 3.5 * radius                          # step 100: still falling
    assert zmin.min() > 0.85 * radius, zmin.min()          # stopped at the plate, not through it
    assert zmin.min() < 1.0 * radius                       # it did reach the plate
    assert state[:, 3].min() < 5 * radius                  # at rest on (near) the plate
    assert np.abs(state[:, 4:7]).max() < 0.05              # from 1 m/s to rest


def _cantilever_script(tmp: pathlib.Path, extra: str) -> pathlib.Path:
    """The 50-rod cantilever of in.cantilever_tip on LIGGGHTS with extra commands after fix beadrod."""
    text = f"""units si
atom_style hybrid molecular sphere
boundary f f f
atom_modify map array sort 0 0
read_data {SCRIPTS / "data" / "cantilever_50.hybrid.data"}
bond_style harmonic
bond_coeff * 0.0 0.0
communicate single cutoff 1e-4 vel yes
fix br all beadrod 8e9 nu 0.0
fix nve all nve/sphere
timestep 6.6e-9
{extra}
run 10
"""
    path = tmp / "in.case"
    path.write_text(text)
    return path


@needs_liggghts
@pytest.mark.parametrize("keyword", ["dispersion drw", "seed 4"])
def test_liggghts_cfd_drag_refuses_dispersion(launcher, tmp_path, keyword):
    from vortexfiber import field
    grid = field.from_function(field.Uniform((0.0, 0.0, 0.0)), (-2e-4, 1.2e-3, -1.2e-3, 1.2e-3, -1e-4, 1e-4), 1e-4,
                               1.225, 1.8e-5).write_vtk(tmp_path / "still.vtk")
    script = _cantilever_script(tmp_path, f"fix drag all cfd/drag {grid} {keyword}")
    proc = run.run_script(script, nprocs=1, cwd=tmp_path, engine="liggghts", check=False, timeout=120)
    assert proc.returncode != 0
    assert f"keyword {keyword.split()[0]}: turbulent dispersion is not available on LIGGGHTS" in proc.stdout + proc.stderr


def _tip_script(tmp: pathlib.Path, engine: str, body: str, name: str, restart: pathlib.Path | None = None) -> pathlib.Path:
    """The 50-rod cantilever (clamped by beads 1 and 2, a dead transverse load on the tip, no damping:
    nothing depends on velocities, so a restart can continue it exactly) on LIGGGHTS or the PyPI build,
    then ``body`` and the final state (write_dump to final.dump, every digit)."""
    if engine == "liggghts":
        head = ["units si", "atom_style hybrid molecular sphere", "boundary f f f", "atom_modify map array sort 0 0"]
        head += [f"read_restart {restart}"] if restart else [
            f"read_data {SCRIPTS / 'data' / 'cantilever_50.hybrid.data'}", "bond_style harmonic", "bond_coeff * 0.0 0.0"]
        head += ["communicate single cutoff 1e-4 vel yes"]
        nve, fmt = "nve/sphere", 'format "%d' + " %.17g" * 9 + '"'
    else:
        head = ["units si", "atom_style bpm/sphere", "boundary f f f", "atom_modify map array"]
        head += [f"read_restart {restart}"] if restart else [
            f"read_data {SCRIPTS / 'data' / 'cantilever_50.data'}", "bond_style zero", "bond_coeff *"]
        head += ["comm_modify cutoff 1e-4"]
        nve, fmt = "nve/bpm/sphere", "format float %.17g"
    lines = head + ["fix br all beadrod 8e9 nu 0.0", "group clamp id 1 2", "group tip id 51", f"fix nve all {nve}",
                    "fix clamp clamp setforce 0 0 0", "fix load tip addforce 0 1e-6 0", "timestep 6.6e-9", body,
                    f"write_dump all custom {tmp / 'final.dump'} id x y z vx vy vz omegax omegay omegaz modify sort id {fmt}"]
    path = tmp / f"in.{name}"
    path.write_text("\n".join(lines) + "\n")
    return path


# two cuts after 200 steps: the bond of the rod 10-11 deleted, and bead 30 deleted (with its two bonds first:
# LIGGGHTS's delete_atoms leaves the bonds of a deleted atom, and its bond style then stops on them)
CUT = """run 200
group pair id 10 11
delete_bonds pair multi remove
group around id 29 30 31
delete_bonds around multi remove
group gone id 30
delete_atoms group gone compress no
run 300"""


@needs_liggghts
@pytest.mark.parametrize("model", ["impulse", "hertz"])
def test_liggghts_wall_mesh_restart(launcher, tmp_path, model):
    """The crimped fiber on the plate on LIGGGHTS (in.fiber_plate), 2 x 1500 steps: split by
    write_restart and run on, or restarted from that file on 1 and 2 ranks, it follows the straight
    run's trajectory and tallies (1e-10; with hertz a bead is in contact when the file is written:
    its impact speed and last contact force carry over)."""
    from vortexfiber import geometry
    base = {"repo": REPO, "plate": geometry.write_plate(tmp_path / "plate.stl"), "model": model,
            "restart_file": tmp_path / "split.restart"}

    def go(name, nprocs=1, **extra):
        dump, tallies = tmp_path / f"{name}.dump", tmp_path / f"{name}.tallies"
        run.run_script(_script("in.fiber_plate", "liggghts"), {**base, "dump": dump, "tallies": tallies, **extra},
                       nprocs=nprocs, cwd=tmp_path, log=str(tmp_path / f"{name}.log"), engine="liggghts",
                       timeout=600)
        return _final(dump), np.loadtxt(tallies)

    half, _ = go("half", steps=1500)
    if model == "hertz":
        assert half[:, 16].max() > 0.0, "no bead in a hertz contact at the split"
    ref, tref = go("one", steps=3000)
    assert tref[0] > 0
    for name, nprocs, extra in (("split", 1, {"split": 1}), ("restart1", 1, {"restart": 1}),
                                ("restart2", 2, {"restart": 1})):
        got, tgot = go(name, nprocs, steps=1500, **extra)
        assert got.shape == ref.shape
        for cols in (slice(1, 4), slice(4, 7), slice(7, 10), slice(10, 13), slice(13, 16), slice(16, 17)):
            assert np.abs(got[:, cols] - ref[:, cols]).max() <= 1e-10 * max(np.abs(ref[:, cols]).max(), 1e-300), \
                (name, cols)
        assert (tgot[:2] == tref[:2]).all(), (name, tgot, tref)
        assert np.abs(tgot[2:] - tref[2:]).max() <= 1e-10 * np.abs(tref[2:]).max(), (name, tgot, tref)
        if name == "restart2":
            assert "Resetting per-atom state of Fix w Style wall/mesh" in (tmp_path / "restart2.log").read_text()


@needs_liggghts
@pytest.mark.parametrize("args, message", [
    ("frictoin 0.3", "Unknown fix wall/mesh keyword frictoin"),
    ("rods maybe", "Fix wall/mesh rods must be yes or no, got maybe"),
    ("model soft", "Fix wall/mesh: unknown wall model 'soft'"),
])
def test_liggghts_wall_mesh_names_a_bad_keyword(launcher, tmp_path, args, message):
    from vortexfiber import geometry
    plate = geometry.write_plate(tmp_path / "plate.stl")
    script = tmp_path / "in.case"
    script.write_text(f"""units si
atom_style sphere
atom_modify map array sort 0 0
region box block -1e-3 1e-3 -1e-3 1e-3 -1e-4 1e-3 units box
create_box 1 box
create_atoms 1 single 0 0 5e-5 units box
set group all diameter 20e-6
set group all density 1540
fix nve all nve/sphere
fix w all wall/mesh {plate} {args}
run 1
""")
    proc = run.run_script(script, nprocs=1, cwd=tmp_path, engine="liggghts", check=False, timeout=120)
    assert proc.returncode != 0
    assert message in proc.stdout + proc.stderr, (proc.stdout + proc.stderr)[-2000:]


@needs_liggghts
@pytest.mark.parametrize("nprocs", [1, 2])
def test_liggghts_beadrod_cuts_fibers_as_lammps(launcher, tmp_path, nprocs):
    """A deleted bond and a deleted bead cut the cantilever into three fibers on LIGGGHTS as on the PyPI
    build: the same log lines (the rest state by fiber, the cuts), and the final state of the 50 beads left agrees to 1e-8 relative. Without
    the cuts (the uncut run) the pieces end far from it."""
    states, logs = {}, {}
    for engine in ("pypi", "liggghts"):
        tmp = tmp_path / engine
        tmp.mkdir()
        script = _tip_script(tmp, engine, CUT, "cut")
        run.run_script(script, nprocs=nprocs, cwd=tmp, log=str(tmp / "log.lammps"), engine=engine, timeout=600)
        states[engine] = _final(tmp / "final.dump")
        logs[engine] = (tmp / "log.lammps").read_text()
        assert f"fix beadrod br: rest state by fiber (molecule IDs) on {nprocs} ranks" in logs[engine], engine
        assert ("fix beadrod br: 3 rods removed (the bond of the rod between beads 10 and 11 was deleted, ...): the "
                "fibers are cut there and keep their rest states; now 3 fibers") in logs[engine], engine
    assert states["liggghts"].shape == (50, 10) and 30 not in states["liggghts"][:, 0]
    assert (states["liggghts"][:, 0] == states["pypi"][:, 0]).all()
    r = _rel(states["liggghts"][:, 1:], states["pypi"][:, 1:])
    print(f"cut fibers, {nprocs} ranks: relative difference {r:.3g}")
    assert r <= TOL
    # the cuts matter: the same run without them ends elsewhere
    tmp = tmp_path / "uncut"
    tmp.mkdir()
    run.run_script(_tip_script(tmp, "liggghts", "run 500", "uncut"), nprocs=nprocs, cwd=tmp, engine="liggghts",
                   timeout=600)
    uncut = _final(tmp / "final.dump")
    assert _rel(np.delete(uncut, 29, axis=0)[:, 4:7], states["pypi"][:, 4:7]) > 1e-3


@needs_liggghts
def test_liggghts_beadrod_stops_on_a_new_bond(launcher, tmp_path):
    """A bond between two beads of the fix's group that no rod joins stops the run (a new rod has no rest
    state): the fix holds beads 1-25, then bead 26 joins its group, and with it the bond 25-26."""
    script = _cantilever_script(tmp_path, "run 0\ngroup fib id 26")
    text = script.read_text().replace("fix br all beadrod", "group fib id <> 1 25\nfix br fib beadrod")
    script.write_text(text)
    proc = run.run_script(script, nprocs=1, cwd=tmp_path, engine="liggghts", check=False, timeout=120)
    assert proc.returncode != 0
    assert ("Fix beadrod br: a new bond joins beads 25 and 26 since the rest state was captured, and a new rod "
            "has no rest state") in proc.stdout + proc.stderr


def _crimped_script(tmp: pathlib.Path, data: pathlib.Path | None, body: str, dump: str, restart: pathlib.Path | None = None) -> pathlib.Path:
    """A crimped fiber (30 rods) on LIGGGHTS, clamped by its first two beads, with an out-of-plane load on
    its tip (bending and twist; nothing depends on velocities), then body and the final state."""
    read = [f"read_restart {restart}"] if restart else [f"read_data {data}", "bond_style harmonic", "bond_coeff * 0.0 0.0"]
    lines = ["units si", "atom_style hybrid molecular sphere", "boundary f f f", "atom_modify map array sort 0 0", *read,
             "communicate single cutoff 2e-4 vel yes", "fix br all beadrod 8e9 nu 0.3", "group clamp id 1 2",
             "group tip id 31", "fix nve all nve/sphere", "fix clamp clamp setforce 0 0 0",
             "fix load tip addforce 0 2e-6 1e-5", "timestep 5e-9", body,
             f"write_dump all custom {dump} id x y z vx vy vz omegax omegay omegaz modify sort id format \"%d"
             + " %.17g" * 9 + '"']
    path = tmp / f"in.{pathlib.Path(dump).stem}"
    path.write_text("\n".join(lines) + "\n")
    return path


@needs_liggghts
@pytest.mark.parametrize("nprocs", [1, 2])
def test_liggghts_restart_continues_the_run(launcher, tmp_path, nprocs):
    """write_restart after 400 steps, read_restart in a new vortexfiber-liggghts run, 600 steps more: the
    same final state, bit for bit, as 1000 steps in one run (the rest state and the carried orientations
    come from the file: a fix of another ID, which captures the rest state anew from the bent fiber, ends
    elsewhere). The continued run is not the run from the start again: 600 steps from the data file end
    elsewhere too."""
    from vortexfiber import fiber
    f = fiber.crimped(1e-3, 3e-5, 2.5e-4, n_rods=30, helix=True)
    data = fiber.write_data(tmp_path / "crimped.data", f, box=(-1e-3, 2e-3, -1.5e-3, 1.5e-3, -1.5e-3, 1.5e-3),
                            atom_style="hybrid bond sphere")
    restart = tmp_path / "mid.restart"

    def go(script):
        run.run_script(script, nprocs=nprocs, cwd=tmp_path, log=str(tmp_path / f"log.{script.suffix[1:]}"),
                       engine="liggghts", timeout=600)

    go(_crimped_script(tmp_path, data, "run 1000", "whole.dump"))
    go(_crimped_script(tmp_path, data, f"run 400\nwrite_restart {restart}", "first.dump"))
    go(_crimped_script(tmp_path, None, "run 600", "continued.dump", restart=restart))
    go(_crimped_script(tmp_path, data, "run 600", "fresh.dump"))
    whole, continued = _final(tmp_path / "whole.dump"), _final(tmp_path / "continued.dump")
    assert "Resetting per-atom state of Fix br Style beadrod from restart file info" in (tmp_path / "log.continued").read_text()
    assert np.abs(whole[:, 7:10]).max() > 1.0                 # the beads spin: orientations matter
    assert (continued == whole).all(), _rel(continued, whole)
    assert _rel(_final(tmp_path / "fresh.dump"), whole) > 1e-3
    # a fix of another ID restores nothing: the rest state captured from the bent fiber changes the run
    script = _crimped_script(tmp_path, None, "run 600", "recaptured.dump", restart=restart)
    script.write_text(script.read_text().replace("fix br all beadrod", "fix br2 all beadrod"))
    go(script)
    assert _rel(_final(tmp_path / "recaptured.dump"), whole) > 1e-6



# the rest-state capture on LIGGGHTS (as test_beadrod_rest_capture.py on the PyPI build): by fiber, or
# gathered where the molecule IDs do not name the fibers; the four fibers of that test, split at x = 0, loaded
# by forces that differ from bead to bead (LIGGGHTS's displace_atoms random stops the run)
REST_SCRIPT = """units si
atom_style hybrid molecular sphere
boundary f f f
processors * 1 1
atom_modify map array sort 0 0
read_data {data}
bond_style harmonic
bond_coeff * 0.0 0.0
communicate single cutoff 4e-4 vel yes
{setmol}
fix br all beadrod 8e9 nu 0.0
"""
REST_RUN = """variable fx atom 2e-6*sin(1.3*id)
variable fy atom 2e-6*cos(0.7*id)
variable fz atom 2e-6*sin(2.1*id+0.5)
fix load all addforce v_fx v_fy v_fz
fix nve all nve/sphere
timestep 2e-9
run 200
write_dump all custom {dump} id x y z vx vy vz omegax omegay omegaz fx fy fz tqx tqy tqz modify sort id format "%d""" \
    + " %.17g" * 15 + """"
"""


def _rest_fibers():
    from test_beadrod_rest_capture import FIBERS
    return [FIBERS[n]().translated((0, 0, 1e-3 * k - 1.5e-3)) for k, n in enumerate(FIBERS)]


def _rest_capture(log: str) -> str:
    """"fiber" or the reason of the gathered capture, from the log line of the PyPI build."""
    m = re.search(r"fix beadrod br: rest state (by fiber \(molecule IDs\)|gathered on every rank \((.*)\)) "
                  r"on (\d) ranks in \S+ s, buffers of at most \S+ MB per rank", log)
    assert m, log
    return "fiber" if m.group(1).startswith("by fiber") else m.group(2)


def _rest_run(tmp: pathlib.Path, nprocs: int, setmol: str = "", data_text=None, check: bool = True):
    data = fiber.write_data(tmp / "four.data", _rest_fibers(), box=(-3e-3, 3e-3) * 3, atom_style="hybrid bond sphere")
    if data_text:
        data.write_text(data_text(data.read_text()))
    tag = f"{nprocs}_{abs(hash(setmol)) % 10**8}"
    dump, log = tmp / f"{tag}.dump", tmp / f"{tag}.log"
    script = tmp / f"in.{tag}"
    script.write_text(REST_SCRIPT.format(data=data, setmol=setmol) + ("" if data_text else REST_RUN.format(dump=dump)))
    proc = run.run_script(script, nprocs=nprocs, cwd=tmp, log=str(log), engine="liggghts", check=check, timeout=600)
    if not check:
        return proc
    return _final(dump), log.read_text()


@needs_liggghts
@pytest.mark.parametrize("nprocs", [1, 2])
def test_liggghts_rest_state_by_fiber_and_gathered(launcher, tmp_path, nprocs):
    """The data file's molecule IDs name the fibers: the rest state is captured by fiber; molecule IDs
    that do not (all 0, one ID on four chains, a fiber of two IDs) fall back to the gathered capture with
    the reason in the log, and the perturbed run ends in the same state, bit for bit; 1 and 2 ranks agree
    to 1e-14 relative."""
    ref, log = _rest_run(tmp_path, nprocs)
    assert _rest_capture(log) == "fiber"
    assert f"on {nprocs} ranks" in log and "fix beadrod: 4 fibers" in log
    if nprocs == 2:
        assert "2 by 1 by 1 MPI processor grid" in log
    assert np.abs(ref[:, 4:7]).max() > 1e-3    # the perturbed fibers move
    for setmol, why in (("set atom * mol 0", "bead 1 has molecule ID 0"),
                        ("set atom * mol 1", "molecule 1 holds 4 chains"),
                        ("set atom 5*6 mol 3", "the bond between beads 4 and 5 joins molecules 1 and 3")):
        got, log = _rest_run(tmp_path, nprocs, setmol)
        assert _rest_capture(log) == why
        assert (got == ref).all(), (setmol, _rel(got, ref))
    if nprocs == 2:
        (tmp_path / "one").mkdir()
        one, _ = _rest_run(tmp_path / "one", 1)
        r = _rel(ref[:, 1:], one[:, 1:])
        print(f"rest state on 2 ranks against 1 rank: relative difference {r:.3g}")
        assert r <= 1e-14


@needs_liggghts
@pytest.mark.parametrize("case", ["branch", "ring"])
@pytest.mark.parametrize("setmol", ["", "set atom * mol 0"])
def test_liggghts_rest_state_errors_on_two_ranks(launcher, tmp_path, case, setmol):
    """A branched fiber or a ring stops the run on 2 ranks with the message of the PyPI build, by fiber and
    gathered."""
    from test_beadrod_rest_capture import ERRORS
    _, extra, message = ERRORS[case]
    pair = extra.split()[2:]    # in the first fiber (beads 1-11)

    def edit(text):
        n = int(re.search(r"(\d+) bonds", text).group(1))
        return text.replace(f"{n} bonds", f"{n + 1} bonds").rstrip() + f"\n{n + 1} 1 {pair[0]} {pair[1]}\n"
    proc = _rest_run(tmp_path, 2, setmol, data_text=edit, check=False)
    assert proc.returncode != 0
    assert message in proc.stdout + proc.stderr, (proc.stdout + proc.stderr)[-2000:]

def test_liggghts_launcher_from_the_environment(tmp_path, monkeypatch):
    monkeypatch.setenv("VORTEXFIBER_LIGGGHTS", str(tmp_path / "nowhere"))
    with pytest.raises(FileNotFoundError, match="VORTEXFIBER_LIGGGHTS=.*nowhere: no such file"):
        run.liggghts_launcher()
    exe = tmp_path / "vortexfiber-liggghts"
    exe.write_text("")
    monkeypatch.setenv("VORTEXFIBER_LIGGGHTS", str(exe))
    assert run.liggghts_launcher() == exe
    assert run._command("liggghts", 1) == [str(exe)]
    assert run._command("liggghts", 2)[-3:] == ["-np", "2", str(exe)]


def test_general_scenes_refuse_the_liggghts_engine(tmp_path):
    from vortexfiber import scenefile
    files = scenefile.load(REPO / "examples" / "box_fibers" / "box_fibers.toml").write(tmp_path / "scene")
    with pytest.raises(ValueError, match="general scenes are written for LAMMPS and do not run on LIGGGHTS"):
        files.run(engine="liggghts", progress=False)
