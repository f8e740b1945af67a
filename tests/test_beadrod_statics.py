"""Static cantilever with a tip load (docs/validation.md, known answer 2), through real LAMMPS runs."""
import math

import numpy as np
import pytest

from vortexfiber import fiber
from vortexfiber.reference import beam
from beadrod_scene import D_FIBER, E_COTTON, RHO_COTTON, axial_dt, setup
from conftest import by_id

LENGTH = 1e-3


def relaxed_tip(lmp, tmp_path, n_rods: int, alpha: float, duration: float = 300e-6) -> np.ndarray:
    """Tip position of a cantilever (clamp at x = 0, free length 1 mm along x) under a dead
    transverse tip load P = alpha E I / L^2 along y, relaxed by viscous damping critical for
    the first bending mode."""
    fib = fiber.cantilever(LENGTH, n_rods)
    rod = fib.rod_lengths[0]
    dt = 0.75 * axial_dt(rod)
    load = alpha * E_COTTON * beam.second_moment(D_FIBER) / LENGTH**2
    omega1 = 2 * math.pi * beam.bending_frequency(LENGTH, E_COTTON, D_FIBER, RHO_COTTON)
    gamma = 2.0 * omega1 * fib.masses[1]
    setup(lmp, fib, tmp_path, pin=(1, 2), dt=dt, extra=f"""
        group tip id {n_rods + 1}
        fix load tip addforce 0 {load} 0
        fix relax free viscous {gamma}""")
    lmp.command(f"run {int(duration / dt)}")
    return by_id(lmp, "x")[-1]


def test_elastica_elliptic_matches_ode():
    for alpha in (0.01, 1.0, 2.0, 5.0):
        x, d, _ = beam.elastica_tip(alpha)
        xo, do = beam.elastica_tip_ode(alpha)
        assert x == pytest.approx(xo, rel=1e-8) and d == pytest.approx(do, rel=1e-8)
    # small loads: the linear beam, delta/L = alpha/3; published alpha = 1 value 0.3017
    assert beam.elastica_tip(1e-3)[1] == pytest.approx(1e-3 / 3, rel=1e-4)
    assert beam.elastica_tip(1.0)[1] == pytest.approx(0.3017, abs=1e-4)


def test_small_deflection_50_rods(lmp, tmp_path):
    alpha = 0.03
    tip = relaxed_tip(lmp, tmp_path, 50, alpha)
    load = alpha * E_COTTON * beam.second_moment(D_FIBER) / LENGTH**2
    w = beam.cantilever_tip_deflection(load, LENGTH, E_COTTON, D_FIBER)
    assert abs(tip[1] / w - 1) < 0.01
    assert tip[0] == pytest.approx(LENGTH, rel=1e-3)


def test_large_deflection_elastica(lmp, tmp_path):
    alpha = 2.0  # tip deflection 49 % of L
    tip = relaxed_tip(lmp, tmp_path, 40, alpha, duration=400e-6)
    x, d, _ = beam.elastica_tip(alpha)
    assert d > 0.3
    err = math.hypot(tip[0] / LENGTH - x, tip[1] / LENGTH - d) / math.hypot(x, d)
    assert err < 0.02, (tip / LENGTH, x, d)


def test_input_script_cantilever_tip(tmp_path):
    """input_scripts/in.cantilever_tip, run by lmp from another folder, prints the beam answer."""
    from conftest import REPO
    from vortexfiber import run

    out = run.run_script(REPO / "input_scripts" / "in.cantilever_tip", {"repo": REPO}, cwd=tmp_path,
                         log=None).stdout
    line = next(l for l in out.splitlines() if l.startswith("tip deflection"))
    w, w_beam = float(line.split()[2]), float(line.split()[6])
    assert abs(w / w_beam - 1) < 0.01
