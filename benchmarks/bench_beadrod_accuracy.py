"""Accuracy and cost of the fix beadrod knobs: rods per fiber, time step, stiffness scaling.

Prints Markdown tables (docs/validation.md, docs/performance.md):
1. cantilever with a tip load, small (P L^2/EI = 0.03) and large (= 2, elastica) deflection,
   against the rod count;
2. first bending frequency against the time step (fraction of the stable step);
3. the dtcheck auto / scale/axial trade on the seed's fiber: larger steps with softer rods, and
   what it costs in accuracy (bending frequency, large deflection).

    python benchmarks/bench_beadrod_accuracy.py
"""
from __future__ import annotations

import math
import tempfile
import time
from pathlib import Path

import numpy as np

from vortexfiber import fiber, run
from vortexfiber.materials import COTTON
from vortexfiber.reference import beam

E, D, RHO, L = COTTON.youngs, COTTON.diameter, COTTON.density, 1e-3
EI = E * beam.second_moment(D)
TMP = Path(tempfile.mkdtemp())


def scene(n_rods: int, dt: float, fix_extra: str = "", length: float = L):
    fib = fiber.cantilever(length, n_rods)
    b = 1.2 * length
    data = fiber.write_data(TMP / f"c{n_rods}.data", fib, box=(-0.1 * b, b, -b, b, -0.1 * b, 0.1 * b))
    lmp = run.lammps_with_plugin()
    for c in ["units si", "atom_style bpm/sphere", "boundary f f f", "atom_modify map array",
              f"comm_modify cutoff {3 * fib.rod_lengths[0]}", f"read_data {data}", "bond_style zero",
              "bond_coeff *", f"fix br all beadrod {E} nu 0.0 {fix_extra}", "group clamp id 1 2",
              "fix nve all nve/bpm/sphere", "fix clamp clamp setforce 0 0 0", f"timestep {dt}",
              f"group tip id {n_rods + 1}"]:
        lmp.command(c)
    return lmp, fib


def tip_of(lmp) -> np.ndarray:
    ids = np.asarray(lmp.numpy.extract_atom("id"))
    return np.asarray(lmp.numpy.extract_atom("x"))[np.argmax(ids)].copy()


def stable_dt(n_rods: int, length: float = L) -> float:
    """The largest step fix beadrod accepts (f_br[5]; f_br[6], the bending springs alone, is larger)
    for an n_rods cantilever."""
    lmp, _ = scene(n_rods, 1e-12, length=length)
    lmp.command("run 0")
    dt = min(lmp.extract_fix("br", 0, 1, 4), lmp.extract_fix("br", 0, 1, 5))
    lmp.close()
    return dt


def omega1(length: float) -> float:
    return 2 * math.pi * beam.bending_frequency(length, E, D, RHO)


def relaxed(n_rods: int, alpha: float, dt_fraction: float = 0.8, fix_extra: str = "", dt=None,
            length: float = L):
    dt = dt or dt_fraction * stable_dt(n_rods, length)
    lmp, fib = scene(n_rods, dt, fix_extra, length)
    load = alpha * EI / length**2
    lmp.command(f"fix load tip addforce 0 {load} 0")
    lmp.command(f"fix relax all viscous {2 * omega1(length) * fib.masses[2]}")
    steps = int(20 / omega1(length) / dt)
    t0 = time.perf_counter()
    lmp.command(f"run {steps}")
    cost = time.perf_counter() - t0
    tip = tip_of(lmp)
    lmp.close()
    return tip, steps, cost


def bending_frequency(n_rods: int, dt: float, fix_extra: str = "", length: float = L):
    lmp, fib = scene(n_rods, dt, fix_extra, length)
    lmp.command("run 0")
    x = lmp.numpy.extract_atom("x")
    s = np.clip(x[:, 0], 0, None)
    x[:, 1] = 0.01 * length * s**2 * (3 * length - s) / (2 * length**3)
    f1 = omega1(length) / (2 * math.pi)
    every = max(1, int(1 / f1 / dt / 200))
    steps = int(3.2 / f1 / dt)
    t, y = [0.0], [tip_of(lmp)[1]]
    t0 = time.perf_counter()
    for k in range(steps // every):
        lmp.command(f"run {every} pre no post no")
        t.append((k + 1) * every * dt)
        y.append(tip_of(lmp)[1])
    cost = time.perf_counter() - t0
    lmp.close()
    return 1.0 / beam.zero_crossing_period(np.array(t), np.array(y)), steps, cost


def main() -> None:
    w_small = beam.cantilever_tip_deflection(0.03 * EI / L**2, L, E, D)
    x_big, d_big, _ = beam.elastica_tip(2.0)
    print("### Cantilever with a tip load against rod count (1 mm cotton fiber, D = 20 um)\n")
    print("Small deflection: P L^2/(E I) = 0.03, reference w = P L^3/(3 E I). Large deflection: "
          "P L^2/(E I) = 2, reference the elastica (elliptic integrals, Bisshopp & Drucker), "
          "tip at (0.8394, 0.4935) L. Relaxed for 20/omega_1 with critical viscous damping.\n")
    print("| rods | w / w_beam - 1 | large: tip error / L | steps | wall s |")
    print("|---|---|---|---|---|")
    for n in (10, 20, 40, 50, 80):
        tip, steps, cost = relaxed(n, 0.03)
        big, _, cost2 = relaxed(n, 2.0)
        err_big = math.hypot(big[0] / L - x_big, big[1] / L - d_big)
        print(f"| {n} | {tip[1] / w_small - 1:+.2e} | {err_big:.2e} | {steps} | {cost + cost2:.2f} |")

    f1 = omega1(L) / (2 * math.pi)
    dt30 = stable_dt(30)
    print("\n### First bending frequency against the time step (30 rods)\n")
    print(f"Beam value f_1 = {f1:.1f} Hz. Time step as a fraction of the stable step that fix "
          f"beadrod reports ({dt30:.3g} s).\n")
    print("| dt / dt_stable | dt (s) | f / f_1 - 1 | steps per period | wall s |")
    print("|---|---|---|---|---|")
    for frac in (0.1, 0.3, 0.6, 0.9):
        dt = frac * dt30
        f, steps, cost = bending_frequency(30, dt)
        print(f"| {frac} | {dt:.3g} | {f / f1 - 1:+.2e} | {1 / f1 / dt:.0f} | {cost:.2f} |")

    seed_l, seed_n = 10.5e-3, 105  # the seed's fiber in 0.1 mm rods
    f1s = omega1(seed_l) / (2 * math.pi)
    dts = stable_dt(seed_n, seed_l)
    xs, ds, _ = beam.elastica_tip(2.0)
    print("\n### Stiffness scaling trade: the seed's fiber (10.5 mm, 105 rods of 0.1 mm) as a cantilever\n")
    print(f"`dtcheck auto` softens the axial rods (and the torsion/bead-alignment springs) so that the "
          f"requested step is 90 % of the stable one. Unscaled stable step {dts:.3g} s; beam "
          f"f_1 = {f1s:.1f} Hz; large deflection P L^2/(E I) = 2.\n")
    print("| dt / dt_stable(unscaled) | fix options | f / f_1 - 1 | large deflection tip error / L | wall s (frequency run) | speed-up |")
    print("|---|---|---|---|---|---|")
    base = None
    for k in (0.9, 2.0, 4.0, 8.0):
        dt = k * dts
        extra = "dtcheck auto" if k > 1 else ""
        f, steps, cost = bending_frequency(seed_n, dt, extra, seed_l)
        big, _, _ = relaxed(seed_n, 2.0, dt=dt, fix_extra=extra, length=seed_l)
        err_big = math.hypot(big[0] / seed_l - xs, big[1] / seed_l - ds)
        base = base or cost
        print(f"| {k} | {extra or '(none)'} | {f / f1s - 1:+.2e} | {err_big:.2e} | {cost:.2f} | {base / cost:.1f} |")


if __name__ == "__main__":
    main()
