"""fix beadrod across several runs: trade factors are per run, atoms created later carry no rods."""
import math

import numpy as np

from vortexfiber import fiber, run
from beadrod_scene import axial_dt, setup
from conftest import by_id


def test_dtcheck_auto_factors_are_per_run(tmp_path):
    log = tmp_path / "log.lammps"
    lmp = run.lammps_with_plugin(log=str(log))
    fib = fiber.straight(1e-3, n_rods=10)
    dt0 = axial_dt(fib.rod_lengths[0])
    setup(lmp, fib, tmp_path, fix_args="8e9 nu 0.0 dtcheck auto", dt=3.0 * dt0)
    lmp.command("run 10")
    lmp.command(f"timestep {0.3 * dt0}")
    lmp.command("run 10")
    lmp.close()
    lines = [l for l in log.read_text().splitlines() if "stiffness scales axial" in l]
    assert len(lines) == 2
    assert "stiffness scales axial 1 bending 1 torsion 1" not in lines[0]
    assert lines[1].endswith("stiffness scales axial 1 bending 1 torsion 1")


def test_atom_created_later_is_not_a_fiber_bead(lmp, tmp_path):
    fib = fiber.straight(1e-3, n_rods=10)
    fib.velocity = [0.0, 0.2, 0.0]
    setup(lmp, fib, tmp_path)
    lmp.command("create_atoms 1 single 0 1e-3 0 units box")
    lmp.command("set atom 12 diameter 2e-5 density 1540")
    lmp.command("run 200")
    f = by_id(lmp, "f")
    x = by_id(lmp, "x")
    assert np.all(np.isfinite(x)) and np.all(np.isfinite(f))
    assert np.abs(f[11]).max() == 0.0 and math.isclose(x[11, 1], 1e-3)
