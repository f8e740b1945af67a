"""vortexfiber.analysis recovers known synthetic motions of a fiber's free end from LAMMPS dumps
read by MDAnalysis: twist cycles, amplitudes, turns, wrap angles, velocities and positions."""
from __future__ import annotations

import math

import numpy as np
import pytest

from vortexfiber import analysis, fiber

MM = 1e-3


def write_dump(path, steps, positions, velocities=None, box_lo=None, hi=8e-3):
    """A LAMMPS custom dump of the given frames (positions (F, N, 3)), atoms written in reverse id
    order (the reader sorts them), with per-frame box corners ``box_lo`` (F, 3)."""
    F, N, _ = positions.shape
    box_lo = np.full((F, 3), -hi) if box_lo is None else box_lo
    cols = "id mol type diameter mass x y z" + (" vx vy vz" if velocities is not None else "")
    with open(path, "w") as fh:
        for f in range(F):
            fh.write(f"ITEM: TIMESTEP\n{steps[f]}\nITEM: NUMBER OF ATOMS\n{N}\nITEM: BOX BOUNDS ff mm ff\n")
            for d in range(3):
                fh.write(f"{box_lo[f, d]:.17g} {hi:.17g}\n")
            fh.write(f"ITEM: ATOMS {cols}\n")
            for i in reversed(range(N)):
                p = positions[f, i]
                line = f"{i + 1} 1 1 2e-05 4.8e-11 {p[0]:.12g} {p[1]:.12g} {p[2]:.12g}"
                if velocities is not None:
                    v = velocities[f, i]
                    line += f" {v[0]:.12g} {v[1]:.12g} {v[2]:.12g}"
                fh.write(line + "\n")


def helix_run(tmp_path, radius, omega, axial_speed, periods, per_period=200, dt=1e-8, decay=None,
              with_velocity=True, moving_box=True):
    """A 5-bead fiber whose last bead (the free end) runs on a helix about +y, right-handed,
    starting at z = 0 going negative: x = R cos(w t), z = -R sin(w t), y = 2 mm + c t."""
    T = 2 * math.pi / omega
    n = int(periods * per_period) + 1
    step_every = max(1, int(round(T / per_period / dt)))
    steps = np.arange(n) * step_every
    t = steps * dt
    R = radius * (np.exp(-t / decay) if decay else np.ones_like(t))
    dR = -R / decay if decay else np.zeros_like(t)
    end = np.column_stack([R * np.cos(omega * t), 2 * MM + axial_speed * t, -R * np.sin(omega * t)])
    vend = np.column_stack([dR * np.cos(omega * t) - R * omega * np.sin(omega * t), np.full_like(t, axial_speed),
                            -dR * np.sin(omega * t) - R * omega * np.cos(omega * t)])
    f = fiber.straight(0.4e-3, n_rods=4, start=(0.0, -1e-3, 0.0), direction=(0, 1, 0))
    data = fiber.write_data(tmp_path / "f.data", f, box=(-8e-3, 8e-3, -8e-3, 8e-3, -8e-3, 8e-3))
    pos = np.repeat(f.points[None], n, axis=0)
    pos[:, -1] = end
    vel = np.zeros_like(pos)
    vel[:, -1] = vend
    rng = np.random.default_rng(3)
    lo = -8e-3 + (rng.uniform(0, 1e-3, (n, 3)) if moving_box else np.zeros((n, 3)))
    write_dump(tmp_path / "t.dump", steps, pos, vel if with_velocity else None, box_lo=lo)
    return analysis.universe(data, tmp_path / "t.dump", dt=dt), t, end, vend, T


def test_helix_cycles_amplitude_turns_and_wrap_angle(tmp_path):
    R, w, c, vdraw = 1.5 * MM, 2 * math.pi / 2e-4, 0.0, 6.5   # 0.2 ms per turn, end at fixed height
    u, t, end, vend, T = helix_run(tmp_path, R, w, c, periods=4.3)
    fe = analysis.FreeEndMotion(u.atoms, draw_speed=vdraw).run()
    r = fe.results
    # positions come back in the lab frame although the box corner moves from frame to frame
    np.testing.assert_allclose(r.position, end, atol=1e-9)
    np.testing.assert_allclose(r.velocity, vend, rtol=1e-6, atol=1e-5)
    np.testing.assert_allclose(r.time, t, rtol=1e-12)
    # z = -R sin(w t) crosses + to - at T, 2T, 3T, 4T; z(0) = 0 is no crossing (the motion before
    # the first frame is unknown): 3 complete cycles in 4.3 turns
    np.testing.assert_allclose(r.down_crossings, np.arange(1, 5) * T, atol=1e-3 * T)
    np.testing.assert_allclose(r.up_crossings, (np.arange(4) + 0.5) * T, atol=1e-3 * T)
    assert r.n_cycles == 3
    cyc = r.cycles
    np.testing.assert_allclose(cyc["start"], np.arange(1, 4) * T, atol=1e-3 * T)
    np.testing.assert_allclose(cyc["period"], T, rtol=1e-3)
    np.testing.assert_allclose(cyc["amplitude"], R, rtol=2e-4)
    np.testing.assert_allclose(cyc["turns"], 1.0, rtol=1e-3)        # right-handed about +y
    np.testing.assert_allclose(cyc["mean_radius"], R, rtol=1e-6)
    # the end's orbit in the yarn's frame: pitch = (c + vdraw) T, tan(alpha) = 2 pi R / pitch
    alpha = math.degrees(math.atan2(2 * math.pi * R, (c + vdraw) * T))
    np.testing.assert_allclose(cyc["orbit_angle"], alpha, atol=0.05)
    assert alpha == pytest.approx(82.2, abs=0.1)
    # the wrap angle of the literature: the same pitch on the default yarn (87 um radius)
    np.testing.assert_allclose(cyc["wrap_pitch"], (c + vdraw) * T, rtol=1e-3)
    np.testing.assert_allclose(cyc["wrap_angle"],
                               math.degrees(math.atan2(2 * math.pi * analysis.YARN_RADIUS, vdraw * T)), atol=0.05)
    # on a yarn of 0.1 mm radius instead, one wrap per cycle
    fe2 = analysis.FreeEndMotion(u.atoms, draw_speed=vdraw, yarn_radius=0.1 * MM).run()
    np.testing.assert_allclose(fe2.results.cycles["wrap_angle"],
                               math.degrees(math.atan2(2 * math.pi * 0.1 * MM, vdraw * T)), atol=0.05)
    assert r.turns_total == pytest.approx(4.3, rel=1e-3)
    assert r.max_speed == pytest.approx(R * w, rel=1e-6)


def test_decaying_oscillation_like_the_seeds_fig14(tmp_path):
    """Four twists with decaying amplitude while the end rises along the axis, and velocities from
    finite differences when the dump has none."""
    R, w, c, tau = 2.0 * MM, 2 * math.pi / 1.5e-4, 2.0, 4e-4
    u, t, end, vend, T = helix_run(tmp_path, R, w, c, periods=4.5, decay=tau, with_velocity=False)
    r = analysis.FreeEndMotion(u.atoms, draw_speed=6.5).run().results
    assert r.n_cycles == 3           # down crossings at T, 2T, 3T, 4T (t = 0 is none)
    amp = r.cycles["amplitude"]
    assert np.all(np.diff(amp) < 0)
    # amplitude over one cycle of z = -R0 exp(-t/tau) sin(w t): close to R at the cycle's middle
    mid = r.cycles["start"] + 0.5 * T
    np.testing.assert_allclose(amp, R * np.exp(-mid / tau), rtol=0.03)
    np.testing.assert_allclose(r.cycles["axial_advance"], (c + 6.5) * T, rtol=1e-6)
    # path length of a shrinking helix: int R(t) w dt over the cycle
    circ = R * w * tau * (np.exp(-r.cycles["start"] / tau) - np.exp(-r.cycles["end"] / tau))
    np.testing.assert_allclose(r.cycles["circumferential_path"], circ, rtol=1e-3)
    # central differences of the float32 positions: within a percent of the exact velocity
    inner = slice(2, -2)
    err = np.linalg.norm(r.velocity[inner] - vend[inner], axis=1) / np.linalg.norm(vend[inner], axis=1)
    assert np.max(err) < 0.01


def test_swing_is_a_cycle_but_not_a_turn(tmp_path):
    """A planar swing of z at a fixed x > 0 (the flattening motion) counts as z cycles with
    about zero turns about the axis: the 'turns' column tells a swing from a revolution."""
    f = fiber.straight(0.4e-3, n_rods=4, start=(0.0, -1e-3, 0.0), direction=(0, 1, 0))
    data = fiber.write_data(tmp_path / "f.data", f, box=(-8e-3, 8e-3, -8e-3, 8e-3, -8e-3, 8e-3))
    n, dt = 641, 1e-7                # 3.2 swings
    steps = np.arange(n) * 5
    t = steps * dt
    T = 1e-4
    pos = np.repeat(f.points[None], n, axis=0)
    pos[:, -1] = np.column_stack([np.full(n, 2 * MM), np.full(n, 1 * MM), -1 * MM * np.sin(2 * math.pi * t / T)])
    write_dump(tmp_path / "s.dump", steps, pos)
    u = analysis.universe(data, tmp_path / "s.dump", dt=dt)
    r = analysis.FreeEndMotion(u.atoms).run().results
    assert r.n_cycles == 2           # down crossings at T, 2T, 3T (t = 0 is none)
    assert np.all(np.abs(r.cycles["turns"]) < 1e-3)
    np.testing.assert_allclose(r.cycles["amplitude"], 1 * MM, rtol=1e-3)


def test_zero_crossings_hysteresis():
    t = np.linspace(0.0, 5.0, 5001)
    rng = np.random.default_rng(0)
    z = np.sin(2 * np.pi * t) + 0.03 * rng.standard_normal(t.size)     # noise crosses 0 many times
    raw = np.count_nonzero(np.diff(np.sign(z)) > 0)
    up, down = analysis.zero_crossings(t, z, band=0.2)
    assert raw > 10
    assert len(up) == 4 and len(down) == 5       # the start from inside the band is no crossing
    np.testing.assert_allclose(down, np.arange(5) + 0.5, atol=0.02)
    np.testing.assert_allclose(up, np.arange(1, 5), atol=0.02)


def test_universe_topology_and_masses(tmp_path):
    u, *_ = helix_run(tmp_path, 1 * MM, 1e4, 0.0, periods=1.0, moving_box=False)
    assert u.atoms.n_atoms == 5 and len(u.bonds) == 4
    assert set(u.atoms.resids) == {1}
    np.testing.assert_allclose(u.atoms.masses, 4.8e-11)
    assert "diameter" in u.trajectory.ts.data


def test_errors(tmp_path):
    u, *_ = helix_run(tmp_path, 1 * MM, 1e4, 0.0, periods=1.0)
    with pytest.raises(ValueError, match="not in the group"):
        analysis.FreeEndMotion(u.atoms, end_id=99)
    with pytest.raises(ValueError, match="normal to the axis"):
        analysis.FreeEndMotion(u.atoms, transverse=(0, 1, 1))


# ---------------------------------------------------------------- twist band floor, t = 0

def end_run(tmp_path, t, end, dt=1e-8, name="e.dump"):
    """A 5-bead fiber (20 um beads) whose free end follows ``end`` (F, 3) at times t = step x dt."""
    f = fiber.straight(0.4e-3, n_rods=4, start=(0.0, -1e-3, 0.0), direction=(0, 1, 0))
    data = fiber.write_data(tmp_path / "f.data", f, box=(-8e-3, 8e-3, -8e-3, 8e-3, -8e-3, 8e-3))
    steps = np.rint(np.asarray(t) / dt).astype(int)
    pos = np.repeat(f.points[None], len(steps), axis=0)
    pos[:, -1] = end
    write_dump(tmp_path / name, steps, pos)
    return analysis.universe(data, tmp_path / name, dt=dt)


def test_still_fiber_has_no_twist_cycle(tmp_path):
    """A fiber at rest on the axis, its free end 4.4 mm up with the float32 round-off of MDAnalysis
    (z of +-3e-10 m, starting at z = 0): no cycle, no turn, no wrap angle. With the band only
    relative (10 % of max |z|) this noise counted as cycles of 2e-10 m amplitude."""
    rng = np.random.default_rng(7)
    n = 201
    t = np.arange(n) * 1e-7
    end = np.column_stack([3e-10 * rng.standard_normal(n), np.full(n, 4.37e-3), 3e-10 * rng.standard_normal(n)])
    end[0] = [0.0, 4.37e-3, 0.0]
    u = end_run(tmp_path, t, end)
    fe = analysis.FreeEndMotion(u.atoms).run()
    r = fe.results
    assert r.band == pytest.approx(20e-6)              # floor: one fiber diameter (the dump's column)
    assert r.n_cycles == 0 and len(r.up_crossings) == 0 and len(r.down_crossings) == 0
    assert r.turns_total == 0.0                        # the azimuth is not followed within the band
    assert fe.summary()["mean_wrap_angle"] is None
    # the same noise with no floor (band_abs = 10 % of max |z|) is what was counted before
    noisy = analysis.FreeEndMotion(u.atoms, band_abs=0.1 * np.abs(r.z).max()).run().results
    assert noisy.n_cycles > 10


@pytest.mark.parametrize("phase, cycles", [(0.0, 3), (0.5 * math.pi, 3), (1.5 * math.pi, 4)])
def test_known_number_of_cycles(tmp_path, phase, cycles):
    """z = -A sin(w t + phase) over 4.3 periods: a cycle is a down-crossing to the next one; the
    down crossings are at w t + phase = 2 pi k, t > 0 (t = 0 never counts): phase 0 (z(0) = 0,
    going negative) downs at T..4T -> 3 cycles; pi/2 (z(0) = -A) at 0.75T..3.75T -> 3; 3 pi/2
    (z(0) = +A) at 0.25T..4.25T -> 4."""
    A, T = 0.5 * MM, 1e-4
    t = np.arange(861) * 5e-7
    z = -A * np.sin(2 * math.pi * t / T + phase)
    u = end_run(tmp_path, t, np.column_stack([np.full_like(t, 1 * MM), np.full_like(t, 2 * MM), z]))
    r = analysis.FreeEndMotion(u.atoms).run().results
    assert r.n_cycles == cycles
    first = ((2 * math.pi - phase) % (2 * math.pi)) / (2 * math.pi) * T or T
    np.testing.assert_allclose(r.down_crossings, first + np.arange(cycles + 1) * T, atol=1e-3 * T)
    np.testing.assert_allclose(r.cycles["period"], T, rtol=1e-3)
    np.testing.assert_allclose(r.cycles["amplitude"], A, rtol=1e-3)


def test_band_floor_in_fiber_diameters(tmp_path):
    """An oscillation of 15 um amplitude, below one 20 um fiber diameter, is no twist; one of
    30 um is (3 cycles); floor_diameters=2 (40 um) drops that one too; band_abs has no floor."""
    T = 1e-4
    t = np.arange(861) * 5e-7
    for amp, floor, want in [(15e-6, 1.0, 0), (30e-6, 1.0, 3), (30e-6, 2.0, 0)]:
        z = -amp * np.sin(2 * math.pi * t / T)
        u = end_run(tmp_path, t, np.column_stack([np.zeros_like(t), np.full_like(t, 2 * MM), z]),
                    name=f"b{amp}.dump")
        r = analysis.FreeEndMotion(u.atoms, floor_diameters=floor).run().results
        assert r.n_cycles == want, (amp, floor)
        assert r.band == pytest.approx(floor * 20e-6)
    r = analysis.FreeEndMotion(u.atoms, band_abs=3e-6).run().results
    assert r.n_cycles == 3 and r.band == 3e-6
    assert analysis.FreeEndMotion(u.atoms, diameter=1e-6).run().results.band == pytest.approx(3e-6, abs=1e-10)  # 10 % of max |z| (float32)


def test_zero_crossings_start_is_no_crossing():
    t = np.arange(5.0)
    up, down = analysis.zero_crossings(t, np.array([0.0, -1.0, 1.0, -1.0, 0.0]), band=0.5)
    np.testing.assert_allclose(up, [1.5])
    np.testing.assert_allclose(down, [2.5])
    up, down = analysis.zero_crossings(t, np.array([0.2, 1.0, 1.0, -1.0, -1.0]), band=0.5)
    np.testing.assert_allclose(up, [])
    np.testing.assert_allclose(down, [2.5])


def test_floor_needs_a_diameter(tmp_path):
    u, *_ = helix_run(tmp_path, 1 * MM, 1e4, 0.0, periods=1.0)
    u.trajectory.ts.data.pop("diameter")
    with pytest.raises(ValueError, match="no diameter column"):
        analysis.FreeEndMotion(u.atoms)
    with pytest.raises(ValueError, match="diameter must be > 0"):
        analysis.FreeEndMotion(u.atoms, diameter=0.0)


# ---------------------------------------------------------------- bad dumps

def one_frame_dump(tmp_path):
    f = fiber.straight(0.4e-3, n_rods=4, start=(0.0, -1e-3, 0.0), direction=(0, 1, 0))
    data = fiber.write_data(tmp_path / "f.data", f, box=(-8e-3, 8e-3, -8e-3, 8e-3, -8e-3, 8e-3))
    pos = np.repeat(f.points[None], 3, axis=0)
    write_dump(tmp_path / "ok.dump", [0, 10, 20], pos)
    return data, (tmp_path / "ok.dump").read_text().splitlines(keepends=True)


@pytest.mark.parametrize("kind, match", [
    ("empty", r"bad.dump is empty: the run wrote no frame"),
    ("binary", r"bad.dump is not a text LAMMPS dump"),
    ("header", r"bad.dump holds no complete frame"),
    ("garbage", r"bad.dump line 26: expected an atom line of 8 numbers .*found 'garbage here'"),
    ("atoms", r"bad.dump line 18: frame 1 \(step 10\) has 4 atoms, the first frame 5: atoms were lost"),
    ("item", r"bad.dump line 15: expected 'ITEM: TIMESTEP', found 'ITEM: TIMESTOP'"),
    ("junk", r"bad.dump line 43: expected 'ITEM: TIMESTEP', found 'junk'"),
])
def test_bad_dump_is_named(tmp_path, kind, match):
    """Empty, binary, garbled dumps and dumps whose atom count changes: a ValueError naming the
    file, the line and the fault (before: 'Compressed file ended...', EOFError, IndexError,
    'invalid literal for int()')."""
    data, lines = one_frame_dump(tmp_path)
    bad = tmp_path / "bad.dump"
    if kind == "empty":
        bad.write_text("")
    elif kind == "binary":
        bad.write_bytes(bytes(np.random.default_rng(1).integers(128, 256, 3000, dtype=np.uint8)))
    elif kind == "header":
        bad.write_text("".join(lines[:5]))
    elif kind == "garbage":
        bad.write_text("".join(lines[:25] + ["garbage here\n"] + lines[25:]))
    elif kind == "atoms":
        frame1 = lines[14:28]
        frame1[3] = "4\n"
        bad.write_text("".join(lines[:14] + frame1[:-1] + lines[28:]))
    elif kind == "junk":
        bad.write_text("".join(lines) + "junk\n")
    elif kind == "item":
        bad.write_text("".join(lines[:14] + ["ITEM: TIMESTOP\n"] + lines[15:]))
    with pytest.raises(ValueError, match=match):
        analysis.universe(data, bad, dt=1e-8)


@pytest.mark.parametrize("cut", ["mid_frame", "last_atom_line"])
def test_interrupted_dump_keeps_its_complete_frames(tmp_path, cut):
    """A run killed while writing its third frame: the two complete frames are read, with a
    warning, and the dump is marked truncated. Cut inside the last atom line, the frame has the
    line count of a whole one, which MDAnalysis alone would read as a frame with a wrong number."""
    data, lines = one_frame_dump(tmp_path)
    bad = tmp_path / "bad.dump"
    text = "".join(lines[:33]) if cut == "mid_frame" else "".join(lines[:41]) + lines[41][:12]
    bad.write_text(text)
    with pytest.warns(UserWarning, match="bad.dump: the last frame .from line 29. is incomplete"):
        u = analysis.universe(data, bad, dt=1e-8)
    assert len(u.trajectory) == 2 and u.dump_frames.truncated_line == 29
    np.testing.assert_array_equal(u.dump_frames.steps, [0, 10])
    assert [ts.data["step"] for ts in u.trajectory] == [0, 10]


@pytest.mark.parametrize("style", fiber.ATOM_STYLES)
def test_universe_reads_both_data_styles(tmp_path, style):
    """The data files of both bead atom styles (bpm/sphere; hybrid bond sphere for Debian's LAMMPS)
    give the same universe: fiber (molecule) of each bead, bonds, and the dump's positions."""
    f = fiber.crimped(0.6e-3, n_rods=6, amplitude=5e-5, wavelength=3e-4)
    data = fiber.write_data(tmp_path / "f.data", [f, f.translated((0.0, 0.0, 2e-4))], atom_style=style,
                            box=(-2e-3, 2e-3, -2e-3, 2e-3, -2e-3, 2e-3))
    pts = np.vstack([f.points, f.points + [0.0, 0.0, 2e-4]])
    write_dump(tmp_path / "s.dump", np.array([0, 10]), np.stack([pts, pts + 1e-5]), box_lo=np.full((2, 3), -2e-3))
    u = analysis.universe(data, tmp_path / "s.dump", dt=1e-8)
    assert list(u.atoms.resids) == [1] * 7 + [2] * 7
    assert len(u.bonds) == 12
    u.trajectory[1]
    assert np.allclose(u.atoms.positions, pts + 1e-5, rtol=0, atol=1e-9)


def test_unknown_data_style_is_named(tmp_path):
    p = tmp_path / "x.data"
    p.write_text("LAMMPS data\n\n1 atoms\n\nAtoms # full\n\n1 1 1 0 0 0 0\n")
    with pytest.raises(ValueError, match=r"atom style 'full' is not one of bpm/sphere, hybrid"):
        analysis.data_atom_style(p)
