"""The nozzle scene (docs/nozzle_scene.md): the written fiber, field, walls
and input carry the seed's numbers, and a short real run keeps the fiber in the fluid, draws the
head at 6.5 m/s and leaves a dump that the analysis reads."""
from __future__ import annotations

import json
import math

import numpy as np
import pytest

from vortexfiber import analysis, geometry, scene
from vortexfiber.field import read_vtk
from vortexfiber.materials import COTTON

MM = 1e-3
L_SEED, D_SEED, RHO_SEED = 10.5e-3, COTTON.diameter, COTTON.density


def read_data_atoms(path):
    """(id, x, y, z) and velocities (id, vx, vy, vz) of a bpm/sphere data file."""
    lines = path.read_text().splitlines()
    out: dict[str, list] = {"Atoms": [], "Velocities": []}
    sec = None
    for ln in lines:
        head = ln.split("#")[0].strip()
        if head in ("Atoms", "Velocities", "Bonds"):
            sec = head
            continue
        if sec in out and head:
            out[sec].append([float(v) for v in head.split()])
    return np.array(out["Atoms"]), np.array(out["Velocities"])


def test_fiber_is_the_seeds_and_sits_in_the_nozzle():
    sc = scene.NozzleScene()
    nz = sc.nozzle
    assert (nz.H, nz.D, nz.theta) == (1.05, 6.0, 55.0)      # condition B of Table 3
    f = sc.fiber()
    assert f.n_rods == 105 and len(f.points) == 106         # 0.1 mm rods (seed section 3.1.2)
    assert f.length == pytest.approx(L_SEED, rel=1e-9)
    mass = RHO_SEED * math.pi / 4 * D_SEED**2 * L_SEED
    assert f.masses.sum() == pytest.approx(mass, rel=1e-9)
    assert f.masses.sum() == pytest.approx(5.08e-9, rel=1e-3)  # seed: 5.08 ug
    np.testing.assert_allclose(f.rod_lengths, 1e-4, rtol=0.06)
    # head 1.5 mm inside the spindle (below its tip face y = -H), tail 0.5 mm inside the inlet
    np.testing.assert_allclose(f.points[0], [0.0, -(1.05 + 1.5) * MM, 0.0], atol=1e-12)
    np.testing.assert_allclose(f.points[-1], [0.0, (nz.y_inlet - 0.5) * MM, 0.0], atol=1e-12)
    # every bead in the fluid, clear of the walls by more than its radius
    assert np.all(scene.fluid_mask(nz, f.points) == 1.0)
    r = np.hypot(f.points[:, 0], f.points[:, 2])
    y = f.points[:, 1] / MM
    in_bore = y < -nz.H
    assert np.all(r[in_bore] < nz.bore_diameter / 2 * MM - D_SEED)
    in_channel = y > nz.chamber_top
    assert np.all(r[in_channel] < nz.inlet_diameter / 2 * MM - D_SEED)
    assert r.max() < nz.D / 2 * MM - 0.3e-3
    # the held head: the beads inside the spindle, 1.5 mm of fiber
    assert sc.n_held(f) == 15
    assert np.all(y[: sc.n_held(f)] < -nz.H)


def test_fluid_mask_follows_the_walls():
    nz = geometry.condition("B")
    pts = np.array([
        [0.0, 4.0, 0.0],      # inlet channel
        [0.0, 5.2, 0.0],      # above the inlet: outside
        [1.0, 3.0, 0.0],      # channel wall region r > 0.8 above the chamber roof: solid
        [0.7, 2.0, 0.0],      # inside the guide needle (in the channel, r < 0.8)
        [2.5, 0.0, 1.0],      # twist chamber
        [1.2, -3.0, 0.0],     # inside the spindle wall (between bore and cone)
        [0.0, -5.0, 0.3],     # spindle bore
        [2.5, -3.0, 0.0],     # annulus between spindle and vortex tube
        [3.6, -3.0, 0.0],     # conical cavity, wider than D/2: fluid thanks to theta
        [3.3, -1.2, 0.0],     # beside the chamber above the cone start: housing solid
    ]) * MM
    want = [1, 0, 0, 0, 1, 0, 1, 1, 1, 0]
    assert scene.fluid_mask(nz, pts).tolist() == want
    # theta moves the cone wall: at y = -3 mm the cavity radius is D/2 + 1.45 tan(theta/2)
    for cond in ("F", "G"):
        n = geometry.condition(cond)
        rc = n.D / 2 + (-n.H - n.cone_start + 3.0) * math.tan(math.radians(n.theta / 2))
        assert scene.fluid_mask(n, np.array([[rc - 0.02, -3.0, 0.0], [rc + 0.02, -3.0, 0.0]]) * MM).tolist() == [1, 0]


def test_field_is_the_surrogate_in_the_frame_of_the_walls():
    nz = geometry.condition("C")             # H = 1.45 mm: the shift matters
    grid = scene.nozzle_field(nz, spacing=2e-4)
    assert grid.mask.min() == 0.0 and grid.mask.max() == 1.0
    # the axis lies on grid points and the grid covers the fluid domain
    assert np.any(np.isclose(grid.axes()[0], 0.0, atol=1e-12))
    b = grid.bounds / MM
    assert b[0] <= -nz.r_outlet and b[1] >= nz.r_outlet and b[2] <= nz.y_yarn and b[3] >= nz.y_inlet
    # values at grid points: the surrogate with its spindle inlet moved to y = -H and the swirl
    # turned the way of the walls' jets
    s = scene.surrogate_for(nz)
    assert s.jet_height == pytest.approx(1.45e-3) and s.chamber_diameter == pytest.approx(6e-3)
    ax = grid.axes()
    i, j, k = np.searchsorted(ax[0], 2.0e-3), np.searchsorted(ax[1], 0.0), np.searchsorted(ax[2], 0.0)
    p = np.array([ax[0][i], ax[1][j], ax[2][k]])
    np.testing.assert_allclose(grid.velocity[i, j, k], s(p[None] + [0.0, 1.45e-3, 0.0])[0], rtol=1e-12)
    entry, d = nz.jets()[0]           # jet at +x blows towards +z: the swirl is about -y
    assert d[2] > 0 and scene.swirl_sense(nz) == -1.0
    assert grid.velocity[i, j, k, 2] * np.sign(d[2]) > 50.0   # tens of m/s of swirl at the jets
    # no velocity inside the walls
    assert np.all(grid.velocity[grid.mask == 0] == 0.0)


def test_written_scene_files(tmp_path, repo):
    files = scene.write(tmp_path, condition="B")
    info = json.loads(files.meta.read_text())
    # walls generated from the geometry module are the repository's meshes
    for name in ("housing.stl", "spindle.stl"):
        assert (files.meshdir / name).read_bytes() == (repo / "meshes" / "B" / name).read_bytes()
    atoms, vel = read_data_atoms(files.data)
    assert len(atoms) == 106 and len(vel) == 106
    np.testing.assert_allclose(vel[:, 1:4], np.tile([0.0, -6.5, 0.0], (106, 1)))   # drawn at 6.5 m/s
    # per-bead density x sphere volume = bead mass; the sum is the fiber's mass
    m = atoms[:, 4] * math.pi / 6 * atoms[:, 3] ** 3
    assert m.sum() == pytest.approx(RHO_SEED * math.pi / 4 * D_SEED**2 * L_SEED, rel=1e-9)
    assert info["fiber"]["free_end_id"] == 106 and info["fiber"]["held_beads"] == 15
    assert info["run"]["dt"] < info["run"]["stable_step_estimate"]
    assert info["run"]["nsteps"] * info["run"]["dt"] == pytest.approx(1.5e-3, rel=1e-3)
    text = files.input.read_text()
    for line in ("variable nhead index 15", "variable vdraw index 6.5", "variable drag index paper",
                 "variable meshdir index meshes/B"):
        assert line in text
    # the field the fix reads is the scene's grid, and the beads are in its fluid
    grid = read_vtk(files.field)
    assert np.all(grid.sample(atoms[:, 5:8])["mask"] > 0.5)


def test_static_template_is_the_generated_one(repo):
    """input_scripts/in.nozzle is `python -m vortexfiber scene --template` (regenerate it after
    changing vortexfiber.lmp_input or the defaults of vortexfiber.nozzle)."""
    assert (repo / "input_scripts" / "in.nozzle").read_text() == scene.template()


def test_scene_parts_have_their_own_modules():
    """vortexfiber.scene writes and runs; the nozzle preset, the fiber's initial shape and the
    field placement are vortexfiber.nozzle's, the input text vortexfiber.lmp_input's; the public
    names stay importable from vortexfiber.scene (the same objects)."""
    from vortexfiber import lmp_input, nozzle

    for name in ("NozzleScene", "PRESETS", "preset", "initial_fiber", "perturb_shape", "fluid_mask",
                 "nozzle_field", "surrogate_for", "swirl_sense", "template", "default_variables", "MM"):
        assert getattr(scene, name) is getattr(nozzle, name), name
    for name in ("WALLS", "THERMO_OUTPUTS", "DUMP_COLUMNS", "STRAIN_LIMIT", "SPEED_LIMIT", "STABLE_STEP_FACTOR"):
        assert getattr(scene, name) is getattr(lmp_input, name), name
    assert nozzle.NozzleScene.__module__ == "vortexfiber.nozzle" and not hasattr(nozzle, "write")
    text = lmp_input.nozzle_input(nozzle.default_variables(), drag_extra="dispersion drw")
    assert f"{lmp_input.NOZZLE_DRAG} dispersion drw\n" in text
    assert text.replace(" dispersion drw", "") == scene.template()


def test_short_nozzle_run(tmp_path):
    """A few hundred steps of the real scene: finite state, head drawn at exactly 6.5 m/s, every
    free bead still in the fluid, and a dump the analysis reads back."""
    sc = scene.NozzleScene(duration=600 * 2.98e-8, dump_interval=100 * 2.98e-8)
    files = scene.write(tmp_path, sc)
    res = scene.run(files)
    info = files.scene_info()
    n_held = info["fiber"]["held_beads"]
    x0 = np.array(info["fiber"]["initial_points"])
    assert res["step"] == 600
    assert np.all(np.isfinite(res["x"])) and np.all(np.isfinite(res["v"]))
    t = res["time"]
    assert t == pytest.approx(600 * sc.dt)
    np.testing.assert_allclose(res["x"][:n_held], x0[:n_held] + [0.0, -6.5 * t, 0.0], atol=1e-12)
    np.testing.assert_allclose(res["v"][:n_held], np.tile([0.0, -6.5, 0.0], (n_held, 1)), atol=1e-12)
    assert np.all(scene.fluid_mask(sc.nozzle, res["x"]) == 1.0)
    # the accepted step of a nearly straight fiber: 0.9 x the axial limit l sqrt(rho/E) within 1 %;
    # the bending springs alone allow more (the largest step dtcheck auto can reach)
    axial = 0.9 * sc.rod_length * math.sqrt(sc.fiber_density / sc.youngs)
    assert res["stable_step"] == pytest.approx(axial, rel=1e-2) and res["stable_step"] > sc.dt
    assert res["stable_step_bending"] > 2 * res["stable_step"]
    assert 10 < res["max_reynolds"] < 500          # the seed's regime (Re_p ~ 20) and above
    # the analysis reads the dump: 7 frames at step x dt, positions in the frame of the walls
    u, info2 = analysis.load_scene(tmp_path)
    assert len(u.trajectory) == 7 and u.atoms.n_atoms == 106
    u.trajectory[0]
    np.testing.assert_allclose(u.atoms.positions, x0, atol=2e-9)           # float32 of mm-scale metres
    u.trajectory[-1]
    assert u.trajectory.ts.time == pytest.approx(t)
    np.testing.assert_allclose(u.atoms.positions, res["x"], atol=2e-9)
    np.testing.assert_allclose(u.atoms.masses.sum(), 5.08e-9, rtol=1e-3)
    fe = analysis.FreeEndMotion(u.atoms, end_id=106).run()
    np.testing.assert_allclose(fe.results.time, np.arange(7) * 100 * sc.dt, rtol=1e-9)
    np.testing.assert_allclose(fe.results.position[0], x0[-1], atol=2e-9)


def test_demo_writes_summary_and_plots(tmp_path):
    from vortexfiber.demo import run_demo

    s = run_demo(tmp_path, duration=400 * 2.98e-8, dump_interval=20 * 2.98e-8, verbose=False)
    assert s["steps"] == 400 and s["frames"] == 21 and s["beads"] == 106
    assert s["simulated_interval_s"] == pytest.approx(400 * 2.98e-8)
    assert s["max_end_speed_m_s"] == pytest.approx(6.5, rel=0.1)    # the tail, still in the inlet (6.66)
    # in 12 us no bead moves 0.1 mm, and every bead starts more than 0.3 mm from the walls:
    # no impact (read back from the thermo log), no twist, the free end not yet in the spindle
    assert s["twist_cycles"] == 0 and s["wall_impacts"] == 0 and s["wall_impacts_spindle"] == 0
    assert s["end_enters_spindle_s"] is None
    saved = json.loads((tmp_path / "summary.json").read_text())
    assert saved["steps"] == 400 and (tmp_path / "summary.txt").read_text().startswith("vortexfiber demo")
    for p in saved["plots"]:
        assert open(p, "rb").read(8) == b"\x89PNG\r\n\x1a\n"


def test_thermo_table_reads_the_last_run(tmp_path):
    from vortexfiber.analysis import thermo_table

    log = tmp_path / "log.lammps"
    first = "LAMMPS (22 Jul 2025)\n   Step   f_wall\n 0 0\n 10 1\nLoop time of 0.1 on 1 procs\n"
    log.write_text(first + "   Step   f_wall   v_endy\n 10 1 -0.5\nWARNING: a warning line\n 20 3 -0.25\n"
                   "Loop time of 0.1 on 1 procs\nTotal wall time: 0:00:00\n")
    table = thermo_table(log)
    assert sorted(table) == ["Step", "f_wall", "v_endy"]
    np.testing.assert_array_equal(table["Step"], [10, 20])
    np.testing.assert_array_equal(table["f_wall"], [1, 3])
    # an interrupted run (no end line, its last line cut): its complete lines
    log.write_text(first + "   Step   f_wall   v_endy\n 10 1 -0.5\n 20 3 -0.25\n 30 4")
    table = thermo_table(log)
    np.testing.assert_array_equal(table["Step"], [10, 20])
    np.testing.assert_array_equal(table["v_endy"], [-0.5, -0.25])
    log.write_text("LAMMPS (22 Jul 2025)\nERROR: Unknown command\n")
    assert thermo_table(log) == {}


def test_thermo_table_names_the_columns_of_a_liggghts_log(tmp_path):
    """LIGGGHTS heads the columns of fixes and variables without f_ and v_: thermo_table gives them
    their names of the run's thermo_style line, as in a LAMMPS log."""
    from vortexfiber.analysis import thermo_table

    log = tmp_path / "log.liggghts"
    log.write_text("LIGGGHTS (Version LIGGGHTS-PUBLIC 3.8.0)\nthermo_style custom step f_br[5] v_endy\n"
                   "thermo_style custom step time f_br f_wall[1] v_endy\nrun 10\n"
                   "    Step   Time   br   wall[1]   endy \n 0 0 1e-22 0 0.0045 \n 10 3e-7 2e-20 1 0.0044 \n"
                   "Loop time of 0.1 on 1 procs for 10 steps with 106 atoms\n")
    table = thermo_table(log)
    assert sorted(table) == ["Step", "Time", "f_br", "f_wall[1]", "v_endy"]
    np.testing.assert_array_equal(table["f_wall[1]"], [0, 1])


def test_a_liggghts_scene_is_written_in_its_dialect(tmp_path):
    """engine='liggghts': hybrid beads, LIGGGHTS commands, and the scene runs on LIGGGHTS only; a
    LAMMPS scene refuses LIGGGHTS, a bpm/sphere scene for LIGGGHTS is refused when it is made."""
    from vortexfiber import scene

    with pytest.raises(ValueError, match="LIGGGHTS has no bpm/sphere"):
        scene.NozzleScene(engine="liggghts", atom_style="bpm/sphere")
    with pytest.raises(ValueError, match="engine must be one of lammps, liggghts, got 'lig'"):
        scene.NozzleScene(engine="lig")
    sc = scene.NozzleScene(duration=6e-5, engine="liggghts")
    assert sc.atom_style == "hybrid bond sphere"
    files = scene.write(tmp_path / "lig", sc)
    text = files.input.read_text()
    assert "atom_style hybrid molecular sphere" in text and "bond_style harmonic" in text
    assert "$(" not in text and "vf_beads" not in text and files.log.name == "log.liggghts"
    assert "atom_style hybrid bond sphere" in files.data.read_text().splitlines()[0]
    with pytest.raises(ValueError, match="written for liggghts, not for engine 'pypi'"):
        scene.run(files, engine="pypi")
    lammps = scene.write(tmp_path / "lmp", scene.NozzleScene(duration=6e-5))
    with pytest.raises(ValueError, match="written for lammps, not for engine 'liggghts'"):
        scene.run(lammps, engine="liggghts")


def test_interrupted_run_reports_what_the_dump_holds(tmp_path):
    """A run killed after 335 of its 671 steps (its dump cut inside the frame of step 402, its
    log without the end line): the analysis reports the 335 steps the dump holds and marks the
    run incomplete (before: the planned 671 steps and 20 us from scene.json, as if complete)."""
    from test_analysis import write_dump
    from vortexfiber.analysis import analyse
    from vortexfiber.demo import _text

    sc = scene.NozzleScene(duration=2e-5)
    files = scene.write(tmp_path, sc)
    info = files.scene_info()
    assert info["run"]["nsteps"] == 671 and info["run"]["dump_every"] == 67
    x0 = np.array(info["fiber"]["initial_points"])

    def dump(last_step: int, cut: bool) -> None:
        steps = np.arange(0, last_step + 1, 67)
        write_dump(files.dump, steps, np.repeat(x0[None], len(steps), axis=0))
        if cut:
            with open(files.dump, "a") as fh:
                fh.write(f"ITEM: TIMESTEP\n{last_step + 67}\nITEM: NUMBER OF ATOMS\n106\nITEM: BOX BOUNDS ff mm ff\n")

    log = "   Step   f_wall\n 0 0\n 335 0\n"
    dump(335, cut=True)
    files.log.write_text(log)
    with pytest.warns(UserWarning) as rec:
        _, s = analyse(tmp_path, plots=False)
    msgs = [str(w.message) for w in rec]
    assert any("nozzle.dump: the last frame (from line 691) is incomplete" in m for m in msgs)
    assert any("incomplete run" in m and "the results cover the 0.009983 ms in the dump" in m for m in msgs)
    assert s["complete"] is False
    assert s["steps"] == 335 and s["frames"] == 6 and s["planned_steps"] == 671
    assert s["simulated_interval_s"] == pytest.approx(335 * sc.dt, rel=1e-12)
    assert s["planned_interval_s"] == pytest.approx(671 * sc.dt, rel=1e-12)
    reason = s["incomplete_reason"]
    assert "log.lammps has no end-of-run line" in reason and "nozzle.dump is cut (from line 691)" in reason
    assert "the dump ends at step 335 of 671" in reason
    assert _text(s).splitlines()[2].startswith("INCOMPLETE RUN:")
    # the finished run: its log's end line, the dump up to its last dump step (670 = 10 x 67)
    dump(670, cut=False)
    files.log.write_text(log + "NOZZLE_SCENE_DONE steps 671 impacts 0 free end at 0 0 0 m\n")
    _, s = analyse(tmp_path, plots=False)
    assert s["complete"] is True and s["incomplete_reason"] is None
    assert s["steps"] == 670 and s["frames"] == 11
    assert "INCOMPLETE" not in _text(s)
    # finished by its log, but the dump stops early (deleted frames): incomplete
    dump(402, cut=False)
    with pytest.warns(UserWarning, match="incomplete run"):
        _, s = analyse(tmp_path, plots=False)
    assert s["complete"] is False and s["incomplete_reason"] == "the dump ends at step 402 of 671"
