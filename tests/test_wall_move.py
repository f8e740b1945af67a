"""fix wall/mesh move: moving walls (docs/fix_wall_mesh.md, "Moving walls").

Known answers: a bead falling at u onto a plate rising at V rebounds at V + e_n (u + V) with e_n
at the impact speed u + V (impulse model, 1e-9), the same relative motion as a bead falling at
u + V onto a fixed plate (Galilean invariance); a bead dropped on a turning disk gets the
tangential velocity of the impulse law applied to its slip relative to the disk's surface
(sliding f (1 + e_n) u, sticking 2/7 of the slip omega r); move linear 0 0 0 is a fixed wall bit
for bit; errors name the keyword and value.
"""
from __future__ import annotations

import math

import numpy as np
import pytest

from conftest import by_id
from vortexfiber.geometry import plate
from vortexfiber.reference import impact
from vortexfiber.stl import write_stl
from wallscene import M_SPHERE, R_BEAD, bead_scene, state

GAP = 20e-6
VY = impact.yield_velocity_sphere()


def _plate(tmp_path, **kw):
    return write_stl(tmp_path / "plate.stl", plate(n=3, **kw))


def _vector(lmp, n):
    return [lmp.extract_fix("w", 0, 1, k) for k in range(n)]


@pytest.mark.parametrize("u,V", [(5.0, 3.0), (20.0, 10.0), (2.0, -1.0)])
def test_rebound_on_a_moving_plate(lmp, tmp_path, u, V):
    """u: the bead's fall speed, V: the plate's speed upwards (V < 0: it runs away from the bead)."""
    dt = GAP / (u + V) / 10
    bead_scene(lmp, [_plate(tmp_path)], (1e-4, 2e-4, R_BEAD + GAP), (0, 0, -u), dt=dt,
               fixargs=f"move linear 0 0 {V!r}")
    nsteps = 25
    lmp.command(f"run {nsteps}")
    x, v, w = state(lmp)
    e = impact.restitution(u + V, VY)
    assert v[2] == pytest.approx(V + e * (u + V), rel=1e-9)
    assert np.abs(v[:2]).max() < 1e-12 * u and np.abs(w).max() < 1e-6
    t = nsteps * dt
    # the bead is above the plate's pose at t by its rebound since the touch
    assert x[2] - V * t > R_BEAD
    tallies = _vector(lmp, 7)
    assert tallies[0] == 1.0
    assert tallies[3] == pytest.approx(-M_SPHERE * (1 + e) * (u + V), rel=1e-9)
    # the wall's time and travel
    assert tallies[5] == pytest.approx(t, rel=1e-12)
    assert tallies[6] == pytest.approx(abs(V) * t, rel=1e-12)


def test_galilean_invariance(lmp, tmp_path):
    """Bead at u on a plate rising at V, and at u + V on the plate at rest (the frame of the
    plate): the same motion relative to the plate, and the same tallies."""
    u, V, dt, nsteps = 4.0, 6.0, 2e-7, 30
    f = _plate(tmp_path)
    x0, w0 = (1e-4, 2e-4, R_BEAD + GAP), (3e3, -2e3, 1e3)
    bead_scene(lmp, [f], x0, (1.5, 0, -u), w0=w0, dt=dt, fixargs=f"move linear 0.0 0.0 {V}")
    lmp.command(f"run {nsteps}")
    xm, vm, wm = state(lmp)
    tm = _vector(lmp, 5)
    from vortexfiber import run

    other = run.lammps_with_plugin()
    try:
        bead_scene(other, [f], x0, (1.5, 0, -(u + V)), w0=w0, dt=dt)
        other.command(f"run {nsteps}")
        xf, vf, wf = state(other)
        tf = [other.extract_fix("w", 0, 1, k) for k in range(5)]
    finally:
        other.close()
    t = nsteps * dt
    np.testing.assert_allclose(xm - [0, 0, V * t], xf, rtol=0, atol=1e-12 * np.abs(xf).max())
    np.testing.assert_allclose(vm - [0, 0, V], vf, rtol=0, atol=1e-9 * np.abs(vf).max())
    np.testing.assert_allclose(wm, wf, rtol=0, atol=1e-9 * np.abs(wf).max())
    assert tm[0] == tf[0] == 1.0
    np.testing.assert_allclose(tm[1:4], tf[1:4], rtol=0, atol=1e-9 * np.abs(tf[1:4]).max())


@pytest.mark.parametrize("u,surface,sliding", [(0.5, 5.0, True), (5.0, 1.0, False)])
def test_turning_disk_drags_the_bead(lmp, tmp_path, u, surface, sliding):
    """A bead falls at u onto a plate turning about z (its surface speed at the bead omega r):
    the impulse law on the slip relative to the surface gives the bead's tangential velocity,
    sliding: f (1 + e_n) u, sticking: 2/7 omega r (it leaves rolling on the disk)."""
    r, f_p = 0.6e-3, 0.3
    omega = surface / r
    period = 2 * math.pi / omega
    dt = 1e-8
    bead_scene(lmp, [_plate(tmp_path)], (r, 0, R_BEAD + GAP), (0, 0, -u), dt=dt,
               fixargs=f"friction {f_p} move rotate 0 0 0 0 0 1 period {period!r}")
    nsteps = int(1.5 * GAP / u / dt)
    lmp.command(f"run {nsteps}")
    x, v, w = state(lmp)
    e = impact.restitution(u, VY)
    W = np.array([0, 0, omega])
    surf = np.cross(W, [r, 0, 0])
    v_rel, w_rel, slid = impact.impact([0, 0, -u] - surf, -W, [0, 0, 1], M_SPHERE, R_BEAD, e, f_p)
    assert slid == sliding
    v_exp, w_exp = v_rel + surf, w_rel + W
    dv = f_p * (1 + e) * u if sliding else 2 / 7 * surface
    assert v_exp[1] == pytest.approx(dv, rel=1e-12)
    tol = 1e-9
    np.testing.assert_allclose(v, v_exp, rtol=0, atol=tol * dv)
    np.testing.assert_allclose(w, w_exp, rtol=0, atol=tol * np.abs(w_exp).max())
    tallies = _vector(lmp, 7)
    assert tallies[0] == 1.0
    np.testing.assert_allclose(tallies[1:4], -M_SPHERE * (v_exp - [0, 0, -u]), rtol=0,
                               atol=tol * M_SPHERE * dv)
    t = nsteps * dt
    assert tallies[5] == pytest.approx(t, rel=1e-12)
    assert tallies[6] == pytest.approx(2 * math.pi * t / period, rel=1e-12)


def test_turning_disk_hertz(lmp, tmp_path):
    """The same sliding impact with model hertz (forces in post_force, in the turning frame):
    J_t = f J_n through the contact, so the same tangential velocity within 1 %."""
    r, u, surface, f_p = 0.6e-3, 0.5, 5.0, 0.3
    period = 2 * math.pi * r / surface
    tc = impact.hertz_contact_time(u, M_SPHERE, R_BEAD)
    dt = tc / 100
    bead_scene(lmp, [_plate(tmp_path)], (r, 0, R_BEAD + 2e-7), (0, 0, -u), dt=dt,
               fixargs=f"model hertz friction {f_p} move rotate 0 0 0 0 0 1 period {period!r}")
    lmp.command(f"run {int((2e-7 / u + 3 * tc) / dt)}")
    x, v, w = state(lmp)
    e = impact.restitution(u, VY)
    assert v[2] == pytest.approx(e * u, rel=1e-2)
    assert v[1] == pytest.approx(f_p * (1 + e) * u, rel=1e-2)
    assert abs(v[0]) < 1e-2 * v[1]


def test_hertz_on_a_moving_plate(lmp, tmp_path):
    u, V = 5.0, 3.0
    tc = impact.hertz_contact_time(u + V, M_SPHERE, R_BEAD)
    dt = tc / 100
    bead_scene(lmp, [_plate(tmp_path)], (1e-4, 2e-4, R_BEAD + 2e-7), (0, 0, -u), dt=dt,
               fixargs=f"model hertz move linear 0 0 {V}")
    lmp.command(f"run {int((2e-7 / (u + V) + 3 * tc) / dt)}")
    x, v, w = state(lmp)
    e = impact.restitution(u + V, VY)
    assert v[2] - V == pytest.approx(e * (u + V), rel=1e-2)
    assert _vector(lmp, 1)[0] == 1.0


@pytest.mark.parametrize("fixargs", ["", "model hertz", "friction 0.5"])
def test_linear_zero_is_a_fixed_wall(lmp, tmp_path, fixargs):
    """move linear 0 0 0: the same trajectory and tallies as no move, bit for bit (an oblique
    impact with spin on a plate)."""
    from vortexfiber import run

    f = _plate(tmp_path)
    dt = 2e-10 if "hertz" in fixargs else 2e-7
    nsteps = int(2 * GAP / 5.0 / dt) + 20
    out = []
    for inst, move in ((lmp, ""), (run.lammps_with_plugin(), " move linear 0 0 0")):
        try:
            bead_scene(inst, [f], (1e-4, 2e-4, R_BEAD + GAP), (3.0, 1.0, -5.0), w0=(1e4, 2e4, -3e4), dt=dt,
                       fixargs=fixargs + move)
            inst.command(f"run {nsteps}")
            out.append((*state(inst), [inst.extract_fix("w", 0, 1, k) for k in range(5)]))
        finally:
            if inst is not lmp:
                inst.close()
    (x0, v0, w0, t0), (x1, v1, w1, t1) = out
    assert t0[0] == 1.0
    assert np.array_equal(x0, x1) and np.array_equal(v0, v1) and np.array_equal(w0, w1)
    assert t0 == t1


def test_start_check_in_the_start_pose(lmp, tmp_path):
    """check yes judges the bead against the pose at the fix's time 0: a plate that will rise
    into the bead is fine at the start, one that starts on it is refused."""
    f = _plate(tmp_path)
    bead_scene(lmp, [f], (1e-4, 2e-4, R_BEAD + GAP), (0, 0, 0), dt=1e-7, fixargs="move linear 0 0 100")
    lmp.command("run 1")
    assert _vector(lmp, 1)[0] == 0.0
    from vortexfiber import run

    other = run.lammps_with_plugin()
    try:
        with pytest.raises(Exception, match="bead 1 .* starts inside wall .*low.stl: it overlaps"):
            bead_scene(other, [write_stl(tmp_path / "low.stl", plate(n=3, z=GAP + 0.5 * R_BEAD))],
                       (1e-4, 2e-4, R_BEAD + GAP), (0, 0, 0), dt=1e-7, fixargs="move linear 0 0 -100")
            other.command("run 1")
    finally:
        other.close()


def test_turning_paddle_hits_a_bead(lmp, tmp_path):
    """A paddle in the plane x = 0 (face normal -x, from y = 0.2 to 2.2 mm) turns about z and
    sweeps into a bead at rest: the contact comes when the turned plane is R from the bead
    centre, and the bead leaves with the impulse law applied to its velocity relative to the
    paddle's surface there (normal turned with the paddle, friction on the slip)."""
    tris = plate(half=1e-3, n=2)[:, :, [2, 0, 1]][:, ::-1]     # the plane x = 0, normal -x
    f = write_stl(tmp_path / "paddle.stl", tris + np.array([0.0, 1.2e-3, 0.0]))
    r, period, dt, f_p = 1.0e-3, 1.0, 2e-5, 0.3
    omega = 2 * math.pi / period
    xb = np.array([-(R_BEAD + GAP), r, 0.0])
    bead_scene(lmp, [f], xb, (0, 0, 0), dt=dt, fixargs=f"friction {f_p} move rotate 0 0 0 0 0 1 period {period}")
    # the turned plane's normal (-cos q, -sin q, 0): touch when n . xb = R
    a, b = -xb[0], xb[1]
    q = math.acos(R_BEAD / math.hypot(a, b)) - math.atan2(b, a)
    n = np.array([-math.cos(q), -math.sin(q), 0.0])
    assert n @ xb == pytest.approx(R_BEAD, rel=1e-12) and 0 < q < 0.1
    lmp.command(f"run {int(1.5 * q / omega / dt)}")
    x, v, w = state(lmp)
    W = np.array([0, 0, omega])
    # relative to the paddle: the bead centre moves at -Omega x xb, its spin is -Omega (1e-8:
    # the step is the chord of the relative path, off it by about r (omega dt)^2 / 8)
    vs = np.cross(W, xb)
    e = impact.restitution(abs(vs @ n), VY)
    v_rel, w_rel, _ = impact.impact(-vs, -W, n, M_SPHERE, R_BEAD, e, f_p)
    assert _vector(lmp, 1)[0] == 1.0
    np.testing.assert_allclose(v, v_rel + vs, rtol=0, atol=1e-8 * np.linalg.norm(vs))
    np.testing.assert_allclose(w, w_rel + W, rtol=0, atol=1e-8 * omega)


def test_wall_time_is_accumulated_per_step(lmp, tmp_path):
    """The wall's time is the time the fix has run: reset_timestep does not move the wall back,
    a new timestep counts from then on."""
    bead_scene(lmp, [_plate(tmp_path)], (1e-4, 2e-4, 5e-4), (0, 0, 0), dt=1e-7,
               fixargs="move rotate 0 0 0 1 0 0 period 0.5")
    lmp.command("run 10")
    lmp.command("reset_timestep 0")
    lmp.command("timestep 3e-7")
    lmp.command("run 5")
    t = 10 * 1e-7 + 5 * 3e-7
    assert _vector(lmp, 7)[5] == pytest.approx(t, rel=1e-12)
    assert _vector(lmp, 7)[6] == pytest.approx(2 * math.pi * t / 0.5, rel=1e-12)


# ---------------------------------------------------------------- errors

@pytest.mark.parametrize("fixargs,match", [
    ("move spin 0 0 1", "Fix wall/mesh move must be linear or rotate, got spin"),
    ("move rotate 0 0 0 0 0 0 period 1", "Fix wall/mesh move rotate: the axis must not be zero"),
    ("move rotate 0 0 0 0 0 1 period 0", "Fix wall/mesh move rotate: the period must be > 0, got 0"),
    ("move rotate 0 0 0 0 0 1 period -2", "Fix wall/mesh move rotate: the period must be > 0, got -2"),
    ("move rotate 0 0 0 0 0 1 every 2", "Fix wall/mesh move rotate needs 'period T' after the origin and the axis, got every"),
    ("move linear 0 0 1 move linear 1 0 0", "Fix wall/mesh keyword move is given twice"),
    ("move linear 0 0", "fix wall/mesh move linear"),
])
def test_errors(lmp, tmp_path, fixargs, match):
    with pytest.raises(Exception, match=match):
        bead_scene(lmp, [_plate(tmp_path)], (1e-4, 2e-4, 1e-4), (0, 0, -1.0), fixargs=fixargs)
        lmp.command("run 1")
