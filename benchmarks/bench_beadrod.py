"""Cost per bead-step of fix beadrod against LAMMPS's own bond_style bpm/rotational.

The same 106-bead chain (the seed's 10.5 mm cotton fiber in 0.1 mm rods), the same time step,
number of steps and integrator (fix nve/bpm/sphere), in one process; runs alternate between the
two models and the median of several runs is reported, with the ratio.

    python benchmarks/bench_beadrod.py [--steps 20000] [--repeats 5]
"""
from __future__ import annotations

import argparse
import math
import statistics
import tempfile
import time
from pathlib import Path

import numpy as np

from vortexfiber import fiber, run
from vortexfiber.materials import COTTON

E, NU, D, RHO, ROD = COTTON.youngs, COTTON.poisson, COTTON.diameter, COTTON.density, 1e-4


def make_scene(model: str, data: Path, dt: float):
    lmp = run.lammps_with_plugin()
    area, inertia = math.pi * D**2 / 4, math.pi * D**4 / 64
    G = E / (2 * (1 + NU))
    cmds = ["units si", "atom_style bpm/sphere", "boundary f f f", "atom_modify map array",
            "comm_modify cutoff 3e-4 vel yes", "special_bonds lj 0 1 1 coul 1 1 1"]
    if model == "beadrod":
        cmds += [f"read_data {data}", "bond_style zero", "bond_coeff *", f"fix br all beadrod {E} nu {NU}"]
    else:
        kr, kt, kb = E * area / ROD, G * 2 * inertia / ROD, E * inertia / ROD
        ks = 12 * E * inertia / ROD**3
        cmds += [f"read_data {data}", "bond_style bpm/rotational break no smooth no",
                 f"bond_coeff 1 {kr} {ks} {kt} {kb} 1 1 1 1 0 0 0 0"]
    cmds += ["fix nve all nve/bpm/sphere", f"timestep {dt}", "thermo 0", "run 0"]
    for c in cmds:
        lmp.command(c)
    return lmp


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=20000)
    ap.add_argument("--repeats", type=int, default=5)
    args = ap.parse_args()
    tmp = Path(tempfile.mkdtemp())
    fib = fiber.straight(10.5e-3, rod_length=ROD, start=(-5.25e-3, 0, 0))
    rng = np.random.default_rng(1)
    fib.velocity = rng.normal(scale=0.01, size=fib.points.shape)
    data = fiber.write_data(tmp / "chain.data", fib, box=(-6e-3, 6e-3, -6e-3, 6e-3, -6e-3, 6e-3))
    dt = 0.5 * ROD * math.sqrt(RHO / E)
    nbeads = len(fib.points)
    scenes = {m: make_scene(m, data, dt) for m in ("beadrod", "bpm/rotational")}
    times: dict[str, list[float]] = {m: [] for m in scenes}
    for _ in range(args.repeats):
        for m, lmp in scenes.items():
            t0 = time.perf_counter()
            lmp.command(f"run {args.steps} pre no post no")
            times[m].append(time.perf_counter() - t0)
    cost = {m: statistics.median(t) / (args.steps * nbeads) * 1e9 for m, t in times.items()}
    print(f"{nbeads}-bead chain, dt = {dt:.3g} s, {args.steps} steps x {args.repeats} runs (median)")
    print("| model | ns per bead-step | ratio to bpm/rotational |")
    print("|---|---|---|")
    for m in scenes:
        print(f"| {m} | {cost[m]:.1f} | {cost[m] / cost['bpm/rotational']:.2f} |")


if __name__ == "__main__":
    main()
