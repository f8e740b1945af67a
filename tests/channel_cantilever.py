"""The Lawryshyn cantilever in laminar channel flow (seed section 3.1.2, Table 2;
docs/validation.md, known answer 1): its data file and channel field, and its run by
input_scripts/in.cantilever_channel. Used by tests/test_cfd_drag.py and
benchmarks/cantilever_channel.py."""
from __future__ import annotations

import math
import pathlib
import re

from vortexfiber import fiber, field, run
from vortexfiber.materials import COTTON
from vortexfiber.reference import beam

REPO = pathlib.Path(__file__).resolve().parents[1]
SCRIPT = REPO / "input_scripts" / "in.cantilever_channel"
H, U_M, L, MU = 15e-3, 0.68, 5e-3, 1.7894e-5
D, E, RHO_F = COTTON.diameter, COTTON.youngs, COTTON.density


def analytic_deflection() -> float:
    """The seed's case (docs/validation.md, known answer 1): 24.8 um."""
    return beam.channel_cantilever_deflection(U_M, H, L, E, D, MU)


def make_case(workdir: pathlib.Path, n_rods: int, grid_spacing=(2.5e-4, 2.5e-4, 2.5e-5),
              atom_style: str = "bpm/sphere"):
    """Data file + channel field. The clamp (beads 1, 2) straddles the wall z = H, so the rod
    length is L / (N - 1/2) and the free length from the wall to the tip is exactly L."""
    f = fiber.cantilever(L, n_rods, start=(0.0, 0.0, H), direction=(0, 0, -1), diameter=D, density=RHO_F)
    data = fiber.write_data(workdir / f"cantilever{n_rods}.data", f,
                            box=(-2e-3, 2e-3, -1e-3, 1e-3, -1e-3, H + 1e-3), atom_style=atom_style)
    channel = field.PlanePoiseuille(u_max=U_M, height=H, lo=0.0, flow_axis=0, wall_axis=2)
    g = field.from_function(channel, (-2e-3, 2e-3, -1e-3, 1e-3, 0.0, H), grid_spacing, 1.225, MU)
    grid = g.write_vtk(workdir / "channel.vtk")
    return data, grid, L / (n_rods - 0.5)


def deflection(n_rods: int, workdir: pathlib.Path, nprocs: int = 1, periods: float = 20.0,
               drag: str = "stokes") -> dict:
    """Run the scene; fix viscous damps the first bending mode critically, the run lasts
    ``periods`` / omega_1 (the static deflection is then reached to ~1e-4)."""
    data, grid, rod = make_case(workdir, n_rods)
    m = RHO_F * math.pi * D**2 / 4 * rod   # an interior bead
    w1 = 2 * math.pi * beam.bending_frequency(L, E, D, RHO_F)
    gamma = 2.0 * w1 * m
    dt = min(1e-7, 0.2e-6 * (rod / 1e-4) ** 2)
    nsteps = int(math.ceil(periods / w1 / dt))
    variables = {"data": data, "field": grid, "L": L, "E": E, "dt": dt,
                 "nsteps": nsteps, "gamma": gamma, "drag": drag}
    proc = run.run_script(SCRIPT, variables, nprocs=nprocs, cwd=workdir, log=None)
    out = proc.stdout
    mt = re.findall(r"CANTILEVER_DEFLECTION\s+(\S+)", out)
    if not mt:
        raise RuntimeError(f"no deflection in output:\n{out[-2000:]}")
    return {"rods": n_rods, "rod_length": rod, "deflection": float(mt[-1]), "dt": dt, "steps": nsteps,
            "time": nsteps * dt}
