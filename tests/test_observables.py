"""The observables of docs/observables.md on synthetic trajectories with known answers: twist cycles
and their dependence on the band floor, amplitude per cycle and its mean, the first trough, the
time of entry into the bore, the end speed in the helical phase, the wrap angle of the literature,
and the initial-shape perturbations of an ensemble."""
from __future__ import annotations

import math

import numpy as np
import pytest

from test_analysis import helix_run, write_dump
from vortexfiber import analysis, fiber, scene, sweep
from vortexfiber.materials import COTTON

MM = 1e-3
AMPS = np.array([2.0, 1.5, 1.0, 0.3, 0.3]) * MM     # one sine period each, then rest on the axis


def staircase_run(tmp_path, per_period=400, T=1e-4, dt=1e-8):
    """A free end swinging in z: z = -A_k sin(2 pi t / T) in period k (A_k = AMPS), then z = 0 for
    one more period; x = 1 mm, y fixed."""
    f = fiber.straight(0.4e-3, n_rods=4, start=(0.0, -1e-3, 0.0), direction=(0, 1, 0))
    data = fiber.write_data(tmp_path / "f.data", f, box=(-8e-3, 8e-3, -8e-3, 8e-3, -8e-3, 8e-3))
    n = (len(AMPS) + 1) * per_period + 1
    every = int(round(T / per_period / dt))
    steps = np.arange(n) * every
    t = steps * dt
    k = np.minimum((t / T).astype(int), len(AMPS))
    amp = np.append(AMPS, 0.0)[k]
    z = -amp * np.sin(2 * np.pi * t / T)
    pos = np.repeat(f.points[None], n, axis=0)
    pos[:, -1] = np.column_stack([np.full(n, 1 * MM), np.full(n, 1 * MM), z])
    write_dump(tmp_path / "s.dump", steps, pos)
    return analysis.universe(data, tmp_path / "s.dump", dt=dt), t, z, T


@pytest.mark.parametrize("kw, cycles, amplitudes", [
    ({}, 3, AMPS[1:4]),                            # band 10 % of 2 mm = 0.2 mm: the 0.3 mm swings count
    ({"band_abs": 0.1 * MM}, 3, AMPS[1:4]),
    ({"band_abs": 0.5 * MM}, 1, AMPS[1:2]),        # the 0.3 mm swings are below the band
    ({"floor_diameters": 25.0}, 1, AMPS[1:2]),     # floor 25 x 20 um = 0.5 mm above 10 % of max |z|
    ({"band_abs": 1.2 * MM}, 0, []),               # only the 2 -> 1.5 mm crossing passes the band
])
def test_twist_cycles_depend_on_the_band_as_designed(tmp_path, kw, cycles, amplitudes):
    """Down crossings are registered where z goes from above +band to below -band; a cycle is
    the interval between two of them, so a swing of amplitude below the band ends the count."""
    u, t, z, T = staircase_run(tmp_path)
    fe = analysis.FreeEndMotion(u.atoms, **kw).run()
    r = fe.results
    assert r.n_cycles == cycles
    np.testing.assert_allclose(r.cycles["amplitude"], amplitudes, rtol=1e-3)
    if cycles:
        np.testing.assert_allclose(r.cycles["start"], np.arange(1, cycles + 1) * T, atol=1e-3 * T)
        assert r.mean_amplitude == pytest.approx(float(np.mean(amplitudes)), rel=1e-3)
        assert fe.summary()["mean_amplitude"] == pytest.approx(r.mean_amplitude)
    else:
        assert r.mean_amplitude is None and r.helical_speed is None


def test_first_trough_is_the_bottom_of_the_first_excursion_below_the_band(tmp_path):
    u, t, z, T = staircase_run(tmp_path)
    r = analysis.FreeEndMotion(u.atoms).run().results
    # z = -2 mm sin(2 pi t / T): first below -band at once, lowest at T/4
    assert r.first_trough == pytest.approx(-AMPS[0], rel=1e-6)
    assert r.first_trough_time == pytest.approx(T / 4, rel=1e-3)
    # an end that first rises: the trough is that of the first negative excursion after it
    tt = np.linspace(0, 3e-4, 3001)
    zz = np.where(tt < 1e-4, 1e-3 * np.sin(np.pi * tt / 1e-4), -0.7e-3 * np.sin(np.pi * (tt - 1e-4) / 1e-4))
    zz[tt >= 2e-4] = -0.4e-3 * np.sin(np.pi * (tt[tt >= 2e-4] - 2e-4) / 1e-4)
    t0, z0 = analysis.first_trough(tt, zz, band=0.1e-3)
    assert z0 == pytest.approx(-0.7e-3, rel=1e-6) and t0 == pytest.approx(1.5e-4, rel=1e-3)
    assert analysis.first_trough(tt, np.abs(zz), band=0.1e-3) == (None, None)


def test_helical_end_speed_is_the_mean_speed_over_the_cycles(tmp_path):
    R, w, c = 1.5 * MM, 2 * math.pi / 2e-4, 3.0
    u, t, end, vend, T = helix_run(tmp_path, R, w, c, periods=4.3)
    r = analysis.FreeEndMotion(u.atoms).run().results
    assert r.helical_speed == pytest.approx(math.hypot(R * w, c), rel=1e-6)     # 47.2 m/s
    # a speed ramp: the time mean over [t0, t1] of a linear q is its value at the middle
    tt = np.linspace(0, 1, 11)
    assert analysis.time_mean(tt, 5 + 2 * tt, 0.15, 0.75) == pytest.approx(5 + 2 * 0.45, rel=1e-12)
    with pytest.raises(ValueError, match="empty interval"):
        analysis.time_mean(tt, tt, 0.5, 0.5)


def test_bore_entry_time():
    t = np.linspace(0, 1e-3, 11)
    axial = np.array([1, 0, -1, -2, -1, -2, -2, -3, -3, -3, -3], float) * 1e-3
    radius = np.array([2, 2, 0.3, 0.3, 0.3, 0.8, 0.3, 0.3, 0.2, 0.2, 0.2]) * 1e-3
    # face at y = -1.05 mm, bore radius 0.55 mm: inside from sample 6 on (sample 5 is off the axis)
    assert analysis.bore_entry_time(t, axial, radius, -1.05e-3, 0.55e-3) == pytest.approx(6e-4)
    assert analysis.bore_entry_time(t, axial, radius + 1e-3, -1.05e-3, 0.55e-3) is None


def test_wrap_angle_of_the_literature(tmp_path):
    """tan(alpha) = 2 pi r_y / p with p the yarn delivered per wrap; on the default 20 tex yarn."""
    r_y = analysis.yarn_radius_from_count(20.0)
    assert math.pi * r_y ** 2 * 0.55 * COTTON.density == pytest.approx(20e-6, rel=1e-12)      # kg/m
    assert r_y == pytest.approx(86.7e-6, rel=2e-3) and analysis.YARN_RADIUS == r_y
    R, w, c = 1.5 * MM, 2 * math.pi / 1.5e-4, -2.0      # the end sinks at 2 m/s relative to the nozzle
    u, t, end, vend, T = helix_run(tmp_path, R, w, c, periods=3.3)
    r = analysis.FreeEndMotion(u.atoms, draw_speed=6.5).run().results
    pitch = (c + 6.5) * T                                # 0.675 mm of yarn per wrap
    np.testing.assert_allclose(r.cycles["wrap_pitch"], pitch, rtol=1e-3)
    np.testing.assert_allclose(r.cycles["wrap_angle"], math.degrees(math.atan(2 * math.pi * r_y / pitch)),
                               atol=0.02)                # 38.9 deg
    np.testing.assert_allclose(r.cycles["orbit_angle"], math.degrees(math.atan(2 * math.pi * R / pitch)),
                               atol=0.02)                # 86.0 deg, the end's own orbit
    with pytest.raises(ValueError, match="yarn_radius"):
        analysis.FreeEndMotion(u.atoms, yarn_radius=0.0)


def test_swing_has_no_wrap(tmp_path):
    """A planar swing (no turn about the axis) lays no wrap: pitch infinite (None in JSON), angle 0."""
    u, t, z, T = staircase_run(tmp_path)
    fe = analysis.FreeEndMotion(u.atoms).run()
    cyc = fe.results.cycles
    assert np.all(np.abs(cyc["wrap_angle"]) < 1.0)
    assert fe.summary()["cycles"]["wrap_pitch"][0] is None or fe.summary()["cycles"]["wrap_pitch"][0] > 0.1


# ------------------------------------------------------------------------------ perturbations
def test_bead_perturbation_is_transverse_of_set_size_and_seeded():
    sc = scene.NozzleScene(condition="B")
    base = sc.fiber()
    pert = scene.NozzleScene(condition="B", shape_noise=1e-9, shape_seed=7).fiber()
    d = pert.points - base.points
    held = sc.n_held(base)
    assert np.all(d[:held] == 0.0)
    np.testing.assert_allclose(np.linalg.norm(d[held:], axis=1), 1e-9, rtol=1e-6)
    tang = np.gradient(base.points, axis=0)
    tang /= np.linalg.norm(tang, axis=1, keepdims=True)
    assert np.max(np.abs(np.sum(d * tang, axis=1))) < 1e-15
    again = scene.NozzleScene(condition="B", shape_noise=1e-9, shape_seed=7).fiber()
    other = scene.NozzleScene(condition="B", shape_noise=1e-9, shape_seed=8).fiber()
    assert np.array_equal(again.points, pert.points) and not np.array_equal(other.points, pert.points)
    with pytest.raises(ValueError, match="shape_noise"):
        scene.NozzleScene(shape_noise=-1e-9)
    with pytest.raises(ValueError, match="not a small perturbation"):
        scene.NozzleScene(shape_noise=2e-5)


def test_bow_perturbation_moves_the_beads_by_k_delta_times_the_bow():
    """Turning the bow by k x 1e-5 deg moves a bead at distance rho from the axis by rho x k x delta:
    0.43 nm at the widest bead of the bow (2.47 mm from the axis) for k = 1."""
    params = [sweep.perturbed({}, k, "bow", 1e-5, 0) for k in range(3)]
    assert [p["bow_azimuth"] for p in params] == [225.0, 225.0 + 1e-5, 225.0 + 2e-5]
    f0, f2 = (scene.NozzleScene(**params[k]).fiber() for k in (0, 2))
    rho = np.hypot(f0.points[:, 0], f0.points[:, 2])
    shift = np.linalg.norm(f2.points - f0.points, axis=1)
    np.testing.assert_allclose(shift, rho * math.radians(2e-5), rtol=1e-5, atol=1e-17)   # round-off at 10 mm: 2e-18
    assert rho.max() * math.radians(1e-5) == pytest.approx(4.31e-10, rel=0.01)
    beads = [sweep.perturbed({}, k, "beads", 1e-9, 4) for k in range(3)]
    assert len({p["shape_seed"] for p in beads}) == 3 and all(p["shape_noise"] == 1e-9 for p in beads)


def test_drag_extra_hook_reaches_the_fix_line(tmp_path):
    """drag_extra is appended to fix cfd/drag; {seed} becomes an integer seed per realisation."""
    p = sweep.perturbed({"drag_extra": "dispersion yes seed {seed}"}, 2, "bow", 1e-5, 0)
    seed = int(p["drag_extra"].split()[-1])
    assert 1 <= seed <= 900_000_000
    assert p["drag_extra"] != sweep.perturbed({"drag_extra": "dispersion yes seed {seed}"}, 3, "bow", 1e-5, 0)["drag_extra"]
    files = scene.write(tmp_path / "s", scene.NozzleScene(duration=1e-6, **p))
    line = [x for x in files.input.read_text().splitlines() if x.startswith("fix drag ")]
    assert line == [f"fix drag free cfd/drag ${{field}} drag ${{drag}} torque ${{torque}} outside still "
                    f"dispersion yes seed {seed}"]
    with pytest.raises(ValueError, match="one line"):
        scene.NozzleScene(drag_extra="a\nb")


def test_wall_distance_and_contact(tmp_path):
    """Beads at known distances from the walls of condition B: on the chamber wall (r = 3 mm), on
    the spindle tip face (y = -1.05 mm), in the bore near its wall, and far from any wall."""
    from vortexfiber import geometry

    nz = geometry.condition("B")
    pts = np.array([[2.991e-3, 0.0, 0.0],          # 9 um inside the chamber wall, at mid height
                    [0.0, 0.0, -2.986e-3],         # 14 um, on the other side
                    [0.0, -1.036e-3, 0.65e-3],     # 14 um above the tip face (annulus 0.55-0.75 mm)
                    [0.541e-3, -5e-3, 0.0],        # 9 um inside the bore wall (r = 0.55 mm)
                    [1.5e-3, 0.0, 0.0]])           # 1.5 mm from the chamber wall, 1.0 mm below the roof
    np.testing.assert_allclose(analysis.wall_distance(nz, pts), [9e-6, 14e-6, 14e-6, 9e-6, 1.0e-3], atol=1e-9)
    # a dump: frame 0 with beads 1-4 touching (radius 10 um + gap 5 um), frame 1 none
    f = fiber.straight(0.4e-3, n_rods=4, start=(0.0, -1e-3, 0.0), direction=(0, 1, 0))
    data = fiber.write_data(tmp_path / "f.data", f, box=(-8e-3, 8e-3, -12e-3, 8e-3, -8e-3, 8e-3))
    pos = np.array([pts, pts * [0.5, 1.0, 0.5]])
    write_dump(tmp_path / "w.dump", [0, 100], pos)
    u = analysis.universe(data, tmp_path / "w.dump", dt=1e-8)
    c = analysis.wall_contact(u, nz, end_id=5)
    assert c["fraction"] == pytest.approx((4 / 5 + 0) / 2)          # 9 and 14 um are within 15 um
    assert c["end_time"] == 0.0
    c = analysis.wall_contact(u, nz, end_id=1, gap=0.0)          # only the beads 9 um away
    assert c["fraction"] == pytest.approx(2 / 5 / 2) and c["end_time"] == pytest.approx(1e-6)
    # the frames FreeEndMotion keeps (one read of the dump) give the same answer
    fr = analysis.FreeEndMotion(u.atoms, keep_frames=True, band_abs=1e-5).run().results.frames
    assert fr[1].shape == (2, 5, 3) and np.allclose(fr[1][0], pts, atol=1e-9)
    assert analysis.wall_contact(u, nz, end_id=1, gap=0.0, frames=fr) == c
