"""Lawryshyn cantilever in laminar channel flow (seed section 3.1.2, Table 2).

Prints the free-end deflection for 20, 30, 40, 50, 60 rods next to the seed's Table 2 and the
analytic 24.8 um, running input_scripts/in.cantilever_channel once per rod count.

    python benchmarks/cantilever_channel.py [--rods 20 30 40 50 60] [--np 1]
"""
from __future__ import annotations

import argparse
import math
import pathlib
import re
import sys
import tempfile


from vortexfiber import fiber, field, run
from vortexfiber.materials import COTTON
from vortexfiber.reference import beam

REPO = pathlib.Path(__file__).resolve().parents[1]
SCRIPT = REPO / "input_scripts" / "in.cantilever_channel"
H, U_M, L, MU = 15e-3, 0.68, 5e-3, 1.7894e-5
D, E, RHO_F = COTTON.diameter, COTTON.youngs, COTTON.density
SEED_TABLE2 = {20: 29.4, 30: 25.8, 40: 25.6, 50: 24.4, 60: 25.1}


def analytic_deflection() -> float:
    """The seed's case (docs/validation.md, known answer 1): 24.8 um."""
    return beam.channel_cantilever_deflection(U_M, H, L, E, D, MU)


def make_case(workdir: pathlib.Path, n_rods: int, grid_spacing=(2.5e-4, 2.5e-4, 2.5e-5)):
    """Data file + channel field. The clamp (beads 1, 2) straddles the wall z = H, so the rod
    length is L / (N - 1/2) and the free length from the wall to the tip is exactly L."""
    f = fiber.cantilever(L, n_rods, start=(0.0, 0.0, H), direction=(0, 0, -1), diameter=D, density=RHO_F)
    data = fiber.write_data(workdir / f"cantilever{n_rods}.data", f,
                            box=(-2e-3, 2e-3, -1e-3, 1e-3, -1e-3, H + 1e-3))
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


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--rods", type=int, nargs="+", default=[20, 30, 40, 50, 60])
    ap.add_argument("--np", type=int, default=1)
    a = ap.parse_args(argv)
    w = analytic_deflection()
    print(f"Lawryshyn cantilever, analytic deflection (seed eq. 37): {w * 1e6:.2f} um")
    print("| rods | rod length (um) | this code (um) | error | seed Table 2 (um) | seed error |")
    print("|---:|---:|---:|---:|---:|---:|")
    with tempfile.TemporaryDirectory() as tmp:
        for n in a.rods:
            r = deflection(n, pathlib.Path(tmp), a.np)
            seed = SEED_TABLE2.get(n)
            seed_s = f"{seed:.1f} | {100 * (seed - 24.8) / 24.8:+.1f} %" if seed else "- | -"
            print(f"| {n} | {r['rod_length'] * 1e6:.1f} | {r['deflection'] * 1e6:.3f} | "
                  f"{100 * (r['deflection'] - w) / w:+.3f} % | {seed_s} |", flush=True)
        print("\nother drag laws at 50 rods (the analytic solution assumes f_n = 4 pi mu u / ln(L/D)):")
        for law in ("stokes/rft", "cotton", "paper"):
            r = deflection(50, pathlib.Path(tmp), a.np, drag=law)
            print(f"| {law} | {r['deflection'] * 1e6:.3f} um | {100 * (r['deflection'] - w) / w:+.2f} % |", flush=True)
        r14 = deflection(50, pathlib.Path(tmp), a.np, periods=14.0)
        r20 = deflection(50, pathlib.Path(tmp), a.np, periods=20.0)
        print(f"\ntransient: 50 rods after 14/omega_1 {r14['deflection'] * 1e6:.4f} um, after 20/omega_1 "
              f"{r20['deflection'] * 1e6:.4f} um (relative change {abs(r20['deflection'] / r14['deflection'] - 1):.1e})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
