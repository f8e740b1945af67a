"""fix beadrod with atom_style hybrid bond sphere (no per-atom quaternion): the fix carries the
bead orientations and turns them as fix nve/bpm/sphere does, so a spinning, crimped, twisted
fiber follows the bpm/sphere trajectory to round-off; restarts keep the carried orientations;
the ordering rule with fixes acting after the integration (docs/engines.md)."""
import numpy as np
import pytest

from conftest import by_id, make_data
from vortexfiber import fiber, geometry, run

STYLES = {"bpm": ("bpm/sphere", "nve/bpm/sphere"), "hybrid": ("hybrid bond sphere", "nve/sphere")}


def _setup(lmp, tmp, beads, extra_fixes=(), restart=None):
    style, nve = STYLES[beads]
    data = fiber.write_data(tmp / f"{beads}.data", make_data().crimped_fiber(),
                            box=(-1e-3, 1e-3, -1e-3, 1e-3, -1e-3, 1e-3), atom_style=style)
    cmds = ["units si", f"atom_style {style}", "boundary f f f", "atom_modify map array"]
    cmds += [f"read_restart {restart}"] if restart else [f"read_data {data}", "bond_style zero", "bond_coeff *"]
    cmds += ["comm_modify cutoff 2e-4", *extra_fixes, "fix br all beadrod 8e9 nu 0.3 damping 1e-9",
             f"fix nve all {nve}", "timestep 1e-9"]
    for c in cmds:
        lmp.command(c)


def _state(lmp):
    return np.hstack([by_id(lmp, "x"), by_id(lmp, "v"), by_id(lmp, "omega")])


def _rel(a, b):
    return float(np.abs(a - b).max() / np.abs(b).max())


def test_carried_orientation_follows_bpm_sphere(tmp_path):
    states = {}
    for beads in STYLES:
        lmp = run.lammps_with_plugin()
        _setup(lmp, tmp_path, beads)
        lmp.command("run 3000")
        states[beads] = (_state(lmp), lmp.extract_fix("br", 0, 0))
        lmp.close()
    (ref, e_ref), (got, e_got) = states["bpm"], states["hybrid"]
    assert _rel(got, ref) < 1e-9
    assert e_got == pytest.approx(e_ref, rel=1e-9)
    assert e_ref > 0.0


def test_carried_orientation_survives_restart(tmp_path):
    """Run, write_restart, read_restart, run on: the carried orientations come back (reset to the
    identity, the bead frames and so the whole continuation would differ from bpm/sphere's)."""
    states = {}
    for beads in STYLES:
        lmp = run.lammps_with_plugin()
        _setup(lmp, tmp_path, beads)
        lmp.command("run 1000")
        lmp.command(f"write_restart {tmp_path / beads}.restart")
        lmp.close()
        lmp = run.lammps_with_plugin()
        _setup(lmp, tmp_path, beads, restart=tmp_path / f"{beads}.restart")
        lmp.command("run 1000")
        states[beads] = _state(lmp)
        lmp.close()
    assert _rel(states["hybrid"], states["bpm"]) < 1e-9


def test_carried_orientation_needs_beadrod_before_post_integrate_fixes(tmp_path):
    plate = geometry.write_plate(tmp_path / "plate.stl", half=2e-3)
    lmp = run.lammps_with_plugin()
    _setup(lmp, tmp_path, "hybrid", extra_fixes=[f"displace_atoms all move 0 0 5e-4",
                                                 f"fix w all wall/mesh {plate}"])
    with pytest.raises(Exception, match="Fix beadrod br carries the bead orientations .* before fix w "
                                        r"\(wall/mesh\) .*define fix beadrod first"):
        lmp.command("run 1")
    lmp.close()
