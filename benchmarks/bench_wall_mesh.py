"""Contact-search cost of fix wall/mesh against the number of beads (not a test).

Beads are scattered in the twist chamber and vortex tube of nozzle condition B (meshes/B,
1736 triangles) with random velocities of 30 m/s; the time of the fix per bead-step is the
loop time with the fix minus the loop time of the same run without it. Linear cost means a
constant time per bead-step. Times are the CPU time of this process (time.process_time: other
jobs on a shared machine do not count).

Second table: the cost of the rod-wall (capsule) contact. Straight fibers of 10 rods of 0.1 mm
(bond_style zero: the rod topology without rod forces) lie in random horizontal directions in
the same chamber, each moving as a whole at 30 m/s (few reach a wall in 200 steps: the cost of
the search) or 300 m/s (most hit the walls: the cost of contacts) in a random direction; the
loop is timed without the fix, with `rods no` (beads only) and with `rods yes` (default).

    PYTHONPATH=python python benchmarks/bench_wall_mesh.py [--steps 200]
"""
from __future__ import annotations

import argparse
import pathlib
import time

import numpy as np

from vortexfiber import run
from vortexfiber.materials import COTTON

REPO = pathlib.Path(__file__).resolve().parents[1]


def loop_time(n: int, steps: int, wall: bool, seed: int = 1) -> float:
    rng = np.random.default_rng(seed)
    lmp = run.lammps_with_plugin()
    try:
        for c in ["units si", "atom_style sphere", "atom_modify map array", "boundary f f f",
                  "region box block -8e-3 8e-3 -12e-3 6e-3 -8e-3 8e-3", "create_box 1 box"]:
            lmp.command(c)
        # inside the fluid: radius < 2.5 mm in the twist chamber, -0.9 < y < 0.3 mm (below the guide needle)
        r = 2.5e-3 * np.sqrt(rng.random(n))
        a = 2 * np.pi * rng.random(n)
        y = -0.9e-3 + 1.2e-3 * rng.random(n)
        x = np.column_stack([r * np.cos(a), y, r * np.sin(a)])
        lmp.create_atoms(n, None, [1] * n, x.ravel().tolist())
        lmp.command(f"set group all diameter {COTTON.diameter:g} density {COTTON.density:g}")
        v = rng.normal(size=(n, 3))
        v *= 30.0 / np.linalg.norm(v, axis=1, keepdims=True)
        vv = lmp.numpy.extract_atom("v")
        vv[:n] = v
        lmp.command("fix 1 all nve/sphere")
        if wall:
            files = " ".join(str(REPO / "meshes" / "B" / f) for f in ("housing.stl", "spindle.stl"))
            lmp.command(f"fix w all wall/mesh {files} units mm")
        lmp.command("timestep 1e-8")
        lmp.command("run 0 post no")
        t0 = time.process_time()
        lmp.command(f"run {steps} pre no post no")
        return time.process_time() - t0
    finally:
        lmp.close()


def fiber_loop_time(nfib: int, steps: int, wall: str, folder: pathlib.Path, speed: float = 30.0,
                    seed: int = 2) -> tuple[float, float, float]:
    """Loop time of nfib fibers of 10 rods; wall = 'none', 'no' (rods no) or 'yes'."""
    rng = np.random.default_rng(seed)
    nrod, lrod = 10, 1e-4
    data = folder / f"fibers{nfib}_{speed:g}.data"
    if not data.exists():
        rho = COTTON.density * 1.5 * lrod / COTTON.diameter      # a bead carries one rod: rho A l / (pi D^3 / 6)
        atoms, bonds, vel = [], [], []
        for f in range(nfib):
            r = 1.4e-3 * np.sqrt(rng.random())
            a = 2 * np.pi * rng.random()
            c = np.array([r * np.cos(a), -0.8e-3 + 1.0e-3 * rng.random(), r * np.sin(a)])
            b = 2 * np.pi * rng.random()
            t = np.array([np.cos(b), 0.0, np.sin(b)])
            v = rng.normal(size=3)
            v *= speed / np.linalg.norm(v)
            for k in range(nrod + 1):
                p = c + (k - nrod / 2) * lrod * t
                atoms.append(f"{len(atoms) + 1} {f + 1} 1 {COTTON.diameter:g} {rho} {p[0]} {p[1]} {p[2]}")
                vel.append(f"{len(vel) + 1} {v[0]} {v[1]} {v[2]} 0 0 0")
                if k:
                    bonds.append(f"{len(bonds) + 1} 1 {len(atoms) - 1} {len(atoms)}")
        head = [f"fibers for bench_wall_mesh.py", "", f"{len(atoms)} atoms", f"{len(bonds)} bonds",
                "1 atom types", "1 bond types", "", "-8e-3 8e-3 xlo xhi", "-12e-3 6e-3 ylo yhi",
                "-8e-3 8e-3 zlo zhi", "", "Atoms # bpm/sphere", ""]
        data.write_text("\n".join(head + atoms + ["", "Velocities", ""] + vel + ["", "Bonds", ""] + bonds) + "\n")
    lmp = run.lammps_with_plugin()
    try:
        for c in ["units si", "atom_style bpm/sphere", "atom_modify map array", "boundary f f f",
                  f"read_data {data} extra/special/per/atom 4", "bond_style zero", "bond_coeff *",
                  "neighbor 1e-5 bin", "comm_modify cutoff 2e-4", "fix 1 all nve/bpm/sphere"]:
            lmp.command(c)
        if wall != "none":
            files = " ".join(str(REPO / "meshes" / "B" / f) for f in ("housing.stl", "spindle.stl"))
            lmp.command(f"fix w all wall/mesh {files} units mm rods {wall}")
        lmp.command("timestep 1e-8")
        lmp.command("run 0 post no")
        t0 = time.process_time()
        lmp.command(f"run {steps} pre no post no")
        t = time.process_time() - t0
        rod_impacts = lmp.extract_fix("w", 0, 1, 8) if wall != "none" else 0.0
        impacts = lmp.extract_fix("w", 0, 0) if wall != "none" else 0.0
        return t, impacts, rod_impacts
    finally:
        lmp.close()


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--steps", type=int, default=200)
    args = ap.parse_args()
    print(f"fix wall/mesh contact search, nozzle B (1736 triangles), {args.steps} steps, 1 rank")
    print()
    print("| beads | loop with fix (s) | loop without (s) | fix per bead-step (us) |")
    print("|------:|------------------:|-----------------:|-----------------------:|")
    for n in (1000, 4000, 16000, 64000):
        tw = loop_time(n, args.steps, True)
        t0 = loop_time(n, args.steps, False)
        print(f"| {n} | {tw:.3f} | {t0:.3f} | {(tw - t0) / (n * args.steps) * 1e6:.3f} |")
    print()
    print(f"rod-wall contact: fibers of 10 rods (11 beads), {args.steps} steps, 1 rank")
    print()
    print("| speed (m/s) | fibers | rods | loop no fix (s) | rods no (s) | rods yes (s) | "
          "fix us per bead-step, rods no | rods yes | fix cost ratio yes/no | impacts (rod impacts), rods yes |")
    print("|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    import tempfile
    with tempfile.TemporaryDirectory() as tmp:
        for speed in (30.0, 300.0):
            for nfib in (100, 400, 1600):
                t0, _, _ = fiber_loop_time(nfib, args.steps, "none", pathlib.Path(tmp), speed)
                tn, _, _ = fiber_loop_time(nfib, args.steps, "no", pathlib.Path(tmp), speed)
                ty, imp, rimp = fiber_loop_time(nfib, args.steps, "yes", pathlib.Path(tmp), speed)
                nb = 11 * nfib * args.steps
                print(f"| {speed:g} | {nfib} | {10 * nfib} | {t0:.3f} | {tn:.3f} | {ty:.3f} | "
                      f"{(tn - t0) / nb * 1e6:.3f} | {(ty - t0) / nb * 1e6:.3f} | {(ty - t0) / (tn - t0):.2f} | "
                      f"{imp:.0f} ({rimp:.0f}) |")


if __name__ == "__main__":
    main()
