"""fix cfd/drag takes its fibers from the fixes that offer bead axes and lengths through
Fix::extract (fix beadrod: "bead_axis", "bead_length"; docs/fix_cfd_drag.md, "Fibers"): beads
created after the fixes, a second fiber added after them, two fix beadrod at once, and a fiber
fix that offers nothing."""
from __future__ import annotations

import numpy as np
import pytest

from conftest import by_id, commands
from test_cfd_drag import D, expected_force, fiber_scene, still_field
from vortexfiber import fiber, run

V = np.array([1.0, 0.0, 0.0])    # bead velocity; the gas is still


def _error(lmp, cmd):
    with pytest.raises(Exception) as err:
        lmp.command(cmd)
    return str(err.value)


@pytest.mark.parametrize("law", ["paper", "stokes"])
def test_bead_created_after_the_fixes_gets_the_sphere_drag(tmp_path, law):
    """A lone bead created after fix beadrod and fix cfd/drag carries no rod: it gets the sphere
    drag of its diameter (it used to stop the run: "cannot find the length of fiber 0"); the
    fiber's beads keep their fiber drag."""
    log = tmp_path / "log.lammps"
    lmp = run.lammps_with_plugin(log=str(log))
    try:
        fiber_scene(lmp, tmp_path)
        lmp.command(f"fix d all cfd/drag {still_field(tmp_path)} drag {law}")
        lmp.command(f"velocity all set {V[0]} {V[1]} {V[2]}")
        lmp.command("run 0")
        before = by_id(lmp, "f")
        commands(lmp, f"""create_atoms 1 single 0 5e-4 0
            set atom 6 diameter {D} density 1540
            velocity all set {V[0]} {V[1]} {V[2]}""")
        lmp.command("run 0")
        f = by_id(lmp, "f")
    finally:
        lmp.close()
    sphere = expected_force("sphere", -V, np.array([1.0, 0.0, 0.0]), 0.0, 0.0)
    np.testing.assert_allclose(f[5], sphere, rtol=1e-9, atol=1e-12 * np.abs(sphere).max())
    np.testing.assert_array_equal(f[:5], before)
    # and the fiber's own beads still see the fiber law (an interior bead carries a whole rod)
    t = np.array([1.0, 0.0, 0.0])
    np.testing.assert_allclose(f[2], expected_force(law, -V, t, 1e-4, 4e-4), rtol=1e-9)
    assert "fix cfd/drag: 1 beads of the fiber groups carry no rod (not bonded into a fiber): " \
           "they get the sphere drag" in log.read_text()


@pytest.mark.parametrize("drag_first", [False, True])
def test_fiber_added_after_the_fixes_stops_with_the_cause(lmp, tmp_path, drag_first):
    """A second fiber read after the fixes has rods without a rest state: the run stops with
    fix beadrod's error saying so and what to do, whatever the order of the fixes (with the drag
    defined first it used to stop with "cannot find the length of fiber 2")."""
    still = still_field(tmp_path)
    box = (-1e-3, 1e-3, -1e-3, 1e-3, -1e-3, 1e-3)
    first = fiber.write_data(tmp_path / "a.data", fiber.straight(4e-4, n_rods=4, start=(-2e-4, 0, 0),
                                                                 diameter=D), box=box)
    second = fiber.write_data(tmp_path / "b.data", fiber.straight(4e-4, n_rods=4, start=(-2e-4, 3e-4, 0),
                                                                  diameter=D), box=box)
    fixes = [f"fix d all cfd/drag {still} drag stokes", "fix br all beadrod 8e9 nu 0.0"]
    commands(lmp, f"""units si
        atom_style bpm/sphere
        boundary f f f
        atom_modify map array
        read_data {first} extra/bond/per/atom 2 extra/special/per/atom 4
        bond_style zero
        bond_coeff *
        comm_modify cutoff 3e-4
        {fixes[0] if drag_first else fixes[1]}
        {fixes[1] if drag_first else fixes[0]}
        fix nve all nve/bpm/sphere
        timestep 1e-9
        run 0
        read_data {second} add append offset 0 0 0 0 0 group new""")
    msg = _error(lmp, "run 0")
    assert "a new bond joins beads 6 and 7 since the rest state was captured" in msg
    assert "unfix the fix and define it again" in msg


def test_two_beadrod_fixes_both_get_the_fiber_drag(lmp, tmp_path):
    """Two fibers, each with its own fix beadrod: both get the fiber law with their own length
    (before, only the first fix beadrod's beads did; the second fiber got the sphere drag)."""
    still = still_field(tmp_path)
    box = (-1e-3, 1e-3, -1e-3, 1e-3, -1e-3, 1e-3)
    fibs = [fiber.straight(4e-4, n_rods=4, start=(-2e-4, 0, 0), diameter=D),
            fiber.straight(6e-4, n_rods=6, start=(-3e-4, 3e-4, 0), diameter=D)]
    data = fiber.write_data(tmp_path / "two.data", fibs, box=box)
    commands(lmp, f"""units si
        atom_style bpm/sphere
        boundary f f f
        atom_modify map array
        read_data {data}
        bond_style zero
        bond_coeff *
        comm_modify cutoff 3e-4
        group one molecule 1
        group two molecule 2
        fix br1 one beadrod 8e9 nu 0.0
        fix br2 two beadrod 8e9 nu 0.0
        fix d all cfd/drag {still} drag stokes
        fix nve all nve/bpm/sphere
        timestep 1e-9
        velocity all set {V[0]} {V[1]} {V[2]}
        run 0""")
    f, x = by_id(lmp, "f"), by_id(lmp, "x")
    t = np.array([1.0, 0.0, 0.0])
    rod = np.linalg.norm(np.diff(x, axis=0), axis=1)    # rod k joins beads k and k+1 (0-based)
    # atom f also holds fix beadrod's round-off loads of the resting fibers (1e-18 N)
    for bead, l, Lf in ((2, 0.5 * (rod[1] + rod[2]), 4e-4), (8, 0.5 * (rod[7] + rod[8]), 6e-4),
                        (5, 0.5 * rod[5], 6e-4)):    # bead 6 (index 5) is an end of fiber 2
        want = expected_force("stokes", -V, t, l, Lf)
        np.testing.assert_allclose(f[bead], want, rtol=1e-9, atol=1e-8 * np.abs(want).max())


def test_fiber_fix_must_offer_the_bead_axes(lmp, tmp_path):
    still = still_field(tmp_path)
    fiber_scene(lmp, tmp_path)
    lmp.command("fix nve all nve/bpm/sphere")
    lmp.command(f"fix d all cfd/drag {still} fiber nve")
    msg = _error(lmp, "run 0")
    assert "Fix cfd/drag fiber fix nve (style nve/bpm/sphere) does not provide the bead axes and " \
           "lengths of a fiber (Fix::extract bead_axis and bead_length): name a fix beadrod" in msg
    lmp.command(f"fix d all cfd/drag {still} fiber none drag paper")
    assert "drag law paper needs a fiber" in _error(lmp, "run 0")
