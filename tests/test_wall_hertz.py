"""fix wall/mesh model hertz: the time-step check against the Hertz contact time, a normal force
that never pulls, sliding impacts against rigid-body impulse theory, and impacts too fast for the
soft shell.

Known answers: the elastic Hertz contact time t_c = 2.87 (m^2 / (R E*^2 V))^(1/5) (Johnson 1985,
sec. 11.4), which the fix resolves in at least 20 steps (docs/fix_wall_mesh.md); a sphere sliding
through the whole impact gets the tangential impulse f J_n, so v_t' = v_t - f (1 + e) V_n and
omega R = 5/2 f (1 + e) V_n (seed eq. 34-35), with e from the restitution law (docs/fix_wall_mesh.md).
"""
from __future__ import annotations

import math
import re

import numpy as np
import pytest

from vortexfiber import run
from vortexfiber.reference import impact
from vortexfiber.geometry import plate, write_plate
from vortexfiber.stl import write_stl
from conftest import REPO, dump_rows
from wallscene import M_SPHERE, R_BEAD, bead_scene, state

STEPS = 20      # steps per contact the fix asks for


def contact_time(V):
    return impact.hertz_contact_time(V, M_SPHERE, R_BEAD)


def needed_step(message):
    """The step the error message asks for."""
    found = re.search(r"needs 20 steps per contact: use timestep (\S+) s or smaller", message)
    assert found, message
    return float(found.group(1))


def plate_drop(lmp, tmp_path, V, dt, vt=0.0, gap_steps=10.3, fixargs="", log=None):
    """A bead gap_steps steps above a plate, falling at V with tangential speed vt; nothing run."""
    f = write_stl(tmp_path / "plate.stl", plate(n=3))
    bead_scene(lmp, [f], (1e-4, 2e-4, R_BEAD + gap_steps * V * dt), (vt, 0, -V), dt=dt,
               fixargs=f"model hertz {fixargs}", box_half=0.05)
    return int(gap_steps) + 1


# ---------------------------------------------------------------- step check

@pytest.mark.parametrize("V,dt", [(20.0, 1e-7), (300.0, 1e-8), (300.0, 1e-6)])
def test_unresolved_step_stops_naming_the_step(lmp, tmp_path, V, dt):
    """dt above t_c / 20 stops at the first contact, with the step that resolves it. At 300 m/s and
    1 us the bead crosses the soft shell within one step and hits the hard core first."""
    plate_drop(lmp, tmp_path, V, dt, gap_steps=3.3)
    with pytest.raises(Exception, match=r"bead 1 hits wall .*plate.stl at .* its Hertz contact lasts") as err:
        lmp.command("run 10")
    assert needed_step(str(err.value)) == pytest.approx(contact_time(V) / STEPS, rel=2e-3)
    x, v, w = state(lmp)
    assert np.linalg.norm(v) <= V * (1 + 1e-9)     # stopped before any energy was made


@pytest.mark.parametrize("N,ok", [(20.3, True), (19.7, False)])
def test_step_check_threshold(lmp, tmp_path, N, ok):
    V = 20.0
    n = plate_drop(lmp, tmp_path, V, contact_time(V) / N)
    if ok:
        lmp.command(f"run {n + 3 * STEPS}")
        x, v, w = state(lmp)
        assert v[2] / V == pytest.approx(impact.restitution(V, impact.yield_velocity_sphere()), rel=0.01)
    else:
        with pytest.raises(Exception, match="needs 20 steps per contact"):
            lmp.command(f"run {n + 3 * STEPS}")


def test_contact_carried_into_a_run_with_a_larger_step(lmp, tmp_path):
    """A bead in mid-contact when the step is raised between runs: the next run's setup stops."""
    V = 20.0
    dt = contact_time(V) / 40
    n = plate_drop(lmp, tmp_path, V, dt)
    lmp.command(f"run {n + 10}")
    assert lmp.numpy.extract_fix("w", 1, 1)[0] == pytest.approx(V, rel=1e-3)   # in contact
    lmp.command(f"timestep {4 * dt}")
    with pytest.raises(Exception, match=r"at 20 m/s \(a contact carried into this run\).*needs 20 steps") as err:
        lmp.command("run 10")
    assert needed_step(str(err.value)) == pytest.approx(contact_time(V) / STEPS, rel=2e-3)


def test_spindle_bore_at_the_seed_step(lmp, repo):
    """meshes/B, a bead flying at 59 m/s across the spindle bore at dt = 1e-6 s: before the check it
    left at 28,721 m/s; now it stops at the first contact."""
    bead_scene(lmp, [repo / "meshes" / "B" / "spindle.stl"], (0.305e-3, -2.5e-3, 0.0), (59.0, 0.0, 0.0),
               dt=1e-6, fixargs="units mm model hertz", box_half=0.02)
    with pytest.raises(Exception, match=r"spindle.stl at 58.9\d m/s: its Hertz contact lasts") as err:
        lmp.command("run 200")
    assert needed_step(str(err.value)) == pytest.approx(contact_time(58.94) / STEPS, rel=2e-3)
    x, v, w = state(lmp)
    assert np.linalg.norm(v) <= 59.0 * (1 + 1e-9)


def test_bead_plate_script(tmp_path):
    """The documented ``lmp -in input_scripts/in.bead_plate -var plate plate.stl -var model hertz
    -var V 20`` resolves the contact (it used to end in "Lost atoms" at 1e-7 s); with that old step
    given as -var dt it stops with the step check."""
    script = REPO / "input_scripts" / "in.bead_plate"
    plate_file = write_plate(tmp_path / "plate.stl")
    out = tmp_path / "out.txt"
    run.run_script(script, {"plate": plate_file, "model": "hertz", "V": 20, "out": out}, cwd=tmp_path,
                   log=str(tmp_path / "log"))
    row = dump_rows(out)
    e = impact.restitution(20.0, impact.yield_velocity_sphere())
    assert row[6] == pytest.approx(e * 20.0, rel=0.01)      # 15.14 m/s up (gravity: < 1e-5)
    assert row[5] == pytest.approx(0.0, abs=1e-6) and row[4] == pytest.approx(0.5 * 5 / 7, rel=0.01)
    log = (tmp_path / "log").read_text()
    dt = float(re.search(r"^timestep ([0-9.eE+-]+)$", log, re.M).group(1))
    assert dt == pytest.approx(contact_time(20.0) / 25, rel=1e-6)
    proc = run.run_script(script, {"plate": plate_file, "model": "hertz", "V": 20, "dt": 1e-7, "out": out},
                          cwd=tmp_path, log=str(tmp_path / "log2"), check=False)
    assert proc.returncode != 0
    assert needed_step(proc.stdout + proc.stderr) == pytest.approx(contact_time(20.0) / STEPS, rel=2e-3)


# ---------------------------------------------------------------- resolved contacts

def test_normal_force_never_pulls(lmp, tmp_path):
    """80 m/s (e = 0.544): the dashpot would pull near separation; the force stays >= 0."""
    V = 80.0
    n = plate_drop(lmp, tmp_path, V, contact_time(V) / 100)
    fz = []
    for _ in range(n + 150):
        lmp.command("run 1 pre no post no")
        fz.append(lmp.numpy.extract_atom("f")[0][2])
    fz = np.array(fz)
    assert fz.max() > 0.0 and np.count_nonzero(fz) > 60        # the contact was resolved
    assert fz.min() >= 0.0


@pytest.mark.parametrize("V", [20.0, 80.0])
def test_sliding_impact_matches_impulse_theory(lmp, tmp_path, V):
    """80 degrees from the normal, f = 0.3, Table 1 material, 100 steps per contact: the bead slides
    through the whole contact. Before the clamp, J_t / J_n was 0.3039 (20 m/s) and 0.3164 (80 m/s)."""
    f, angle = 0.3, math.radians(80.0)
    vt = V * math.tan(angle)
    n = plate_drop(lmp, tmp_path, V, contact_time(V) / 100, vt=vt, fixargs=f"friction {f}")
    lmp.command(f"run {n + 300}")
    x, v, w = state(lmp)
    e = impact.restitution(V, impact.yield_velocity_sphere())
    assert math.atan(vt / V) > impact.critical_angle(e, f)
    # Coulomb all through the contact: the tangential impulse is f times the normal one
    assert (vt - v[0]) / (v[2] + V) == pytest.approx(f, rel=1e-6)
    dvt = f * (1 + e) * V
    assert vt - v[0] == pytest.approx(dvt, rel=5e-3)
    assert v[0] == pytest.approx(vt - dvt, rel=5e-3)
    assert w[1] * R_BEAD == pytest.approx(2.5 * dvt, rel=5e-3)
    assert v[2] == pytest.approx(e * V, rel=0.01)


# ---------------------------------------------------------------- too fast for the soft shell

def test_impact_too_fast_for_the_soft_shell_warns(tmp_path):
    """1000 m/s: the Hertz overlap (5.5 um) would pass the hard core (at 5 um with core 0.5), whose
    impulse then adds a second restitution (e = 0.24 instead of 0.291, and two impacts counted
    before). The fix warns and names a core that fits; with it the rebound is e_n."""
    V = 1000.0
    e = impact.restitution(V, impact.yield_velocity_sphere())
    for core, warned in (("0.5", True), ("0.42", False)):
        log = tmp_path / f"log.{core}"
        lmp = run.lammps_with_plugin(log=str(log))
        try:
            n = plate_drop(lmp, tmp_path, V, contact_time(V) / 100, fixargs=f"core {core}")
            lmp.command(f"run {n + 300}")
            x, v, w = state(lmp)
            assert lmp.extract_fix("w", 0, 0) == 1.0       # one impact, whatever the core did
        finally:
            lmp.close()
        text = log.read_text()
        if warned:
            assert re.search(r"WARNING: Fix wall/mesh: bead 1 at 1000 m/s against wall .*plate.stl: its Hertz "
                             r"overlap would reach 5.5\de-06 m, beyond the soft shell \(1 - core\) R = 5e-06 m; "
                             r"the hard core takes over and the rebound is below e_n = 0.2909: use core 0.42 or "
                             r"smaller, or model impulse", text), text
            assert v[2] / V < 0.95 * e
        else:
            assert "soft shell" not in text
            assert v[2] / V == pytest.approx(e, rel=0.01)
