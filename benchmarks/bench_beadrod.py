"""Cost per bead-step of fix beadrod on the three engines (docs/performance_engines.md).

The same 106-bead chain (the seed's 10.5 mm cotton fiber in 0.1 mm rods, small random
velocities), the same time step (0.5 x the axial limit) and number of steps, each run in its own
process on one rank, timed by the `Loop time` that LAMMPS and LIGGGHTS print (the run loop
alone: no start-up, no setup). The engines alternate in every round; the median and the fastest
of the rounds are reported (on a shared machine the fastest is the least disturbed), with their
ratios to the first engine (the PyPI plug-in by default).

- `pypi`: the plug-in in the PyPI LAMMPS's `lmp`, `atom_style bpm/sphere`, `fix nve/bpm/sphere`;
- `debian`: `vortexfiber-lmp` (Debian's LAMMPS), `atom_style hybrid bond sphere`, `fix nve/sphere`;
- `liggghts`: `vortexfiber-liggghts` (Debian's LIGGGHTS 3.8.0), `atom_style hybrid molecular
  sphere`, `fix nve/sphere`;
- `bpm/rotational`: not fix beadrod but LAMMPS's own `bond_style bpm/rotational` with stiffnesses
  of the same rods, on the PyPI build (`fix nve/bpm/sphere`): the reference for the model's cost.

    python benchmarks/bench_beadrod.py [--steps 20000] [--repeats 5] [--engines pypi debian liggghts]
"""
from __future__ import annotations

import argparse
import math
import re
import statistics
import tempfile
from pathlib import Path

import numpy as np

from vortexfiber import fiber, run
from vortexfiber.materials import COTTON

E, NU, D, RHO, ROD = COTTON.youngs, COTTON.poisson, COTTON.diameter, COTTON.density, 1e-4
ENGINES = ("pypi", "debian", "liggghts", "bpm/rotational")


def script(engine: str, data: dict[str, Path], dt: float, steps: int) -> str:
    """The input script of one engine: the chain, fix beadrod (or bpm/rotational bonds), the
    integrator, `run steps`."""
    if engine == "liggghts":
        lines = ["units si", "atom_style hybrid molecular sphere", "boundary f f f",
                 "atom_modify map array sort 0 0", f"read_data {data['hybrid']}", "bond_style harmonic",
                 "bond_coeff * 0.0 0.0", "communicate single cutoff 3e-4 vel yes",
                 f"fix br all beadrod {E} nu {NU}", "fix nve all nve/sphere"]
    else:
        style = "hybrid bond sphere" if engine == "debian" else "bpm/sphere"
        lines = ["units si", f"atom_style {style}", "boundary f f f", "atom_modify map array",
                 "comm_modify cutoff 3e-4 vel yes", "special_bonds lj 0 1 1 coul 1 1 1",
                 f"read_data {data['hybrid' if engine == 'debian' else 'bpm']}"]
        if engine == "bpm/rotational":
            area, inertia = math.pi * D**2 / 4, math.pi * D**4 / 64
            G = E / (2 * (1 + NU))
            kr, kt, kb = E * area / ROD, G * 2 * inertia / ROD, E * inertia / ROD
            ks = 12 * E * inertia / ROD**3
            lines += ["bond_style bpm/rotational break no smooth no",
                      f"bond_coeff 1 {kr} {ks} {kt} {kb} 1 1 1 1 0 0 0 0"]
        else:
            lines += ["bond_style zero", "bond_coeff *", f"fix br all beadrod {E} nu {NU}"]
        lines += ["fix nve all nve/sphere" if engine == "debian" else "fix nve all nve/bpm/sphere"]
    lines += [f"timestep {dt}", f"thermo {steps}", f"run {steps}"]
    return "\n".join(lines) + "\n"


def loop_time(log: Path) -> float:
    """The `Loop time of T on P procs for N steps` of the last run in a log file, in seconds."""
    found = re.findall(r"^Loop time of (\S+) on", log.read_text(errors="replace"), re.M)
    if not found:
        raise RuntimeError(f"{log}: no `Loop time` line (the run did not finish)")
    return float(found[-1])


def engine_of(name: str) -> str:
    return "pypi" if name == "bpm/rotational" else name


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=20000)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--engines", nargs="+", default=["pypi", "debian", "liggghts"], choices=ENGINES,
                    help="engines to time (default: pypi debian liggghts); the ratio is to the first")
    args = ap.parse_args()
    tmp = Path(tempfile.mkdtemp())
    fib = fiber.straight(10.5e-3, rod_length=ROD, start=(-5.25e-3, 0, 0))
    fib.velocity = np.random.default_rng(1).normal(scale=0.01, size=fib.points.shape)
    box = (-6e-3, 6e-3, -6e-3, 6e-3, -6e-3, 6e-3)
    data = {"bpm": fiber.write_data(tmp / "chain.data", fib, box=box),
            "hybrid": fiber.write_data(tmp / "chain.hybrid.data", fib, box=box, atom_style="hybrid bond sphere")}
    dt = 0.5 * ROD * math.sqrt(RHO / E)
    nbeads = len(fib.points)
    times: dict[str, list[float]] = {e: [] for e in args.engines}
    for rep in range(args.repeats):
        for e in args.engines:
            tag = f"{e.replace('/', '_')}_{rep}"
            path = tmp / f"in.{tag}"
            path.write_text(script(e, data, dt, args.steps))
            log = tmp / f"{tag}.log"
            run.run_script(path, cwd=tmp, log=str(log), engine=engine_of(e), timeout=3600)
            times[e].append(loop_time(log))
    per = 1e9 / (args.steps * nbeads)
    median = {e: statistics.median(t) * per for e, t in times.items()}
    fastest = {e: min(t) * per for e, t in times.items()}
    ref = args.engines[0]
    print(f"{nbeads}-bead chain, dt = {dt:.3g} s, {args.steps} steps x {args.repeats} rounds, 1 rank")
    print(f"| engine | ns per bead-step, median | ratio to {ref} | fastest round | ratio to {ref} | Loop times (s) |")
    print("|---|---:|---:|---:|---:|---|")
    for e in args.engines:
        print(f"| {e} | {median[e]:.1f} | {median[e] / median[ref]:.2f} | {fastest[e]:.1f} | "
              f"{fastest[e] / fastest[ref]:.2f} | {' '.join(f'{t:.3g}' for t in times[e])} |")


if __name__ == "__main__":
    main()
