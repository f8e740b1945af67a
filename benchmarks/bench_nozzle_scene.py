"""Cost of the nozzle scene and the demo (not a test; docs/nozzle_scene.md).

1. The demo end to end (``vortexfiber.demo.run_demo``): wall time of each stage.
2. The cost per step of the scene's fixes: the first ``--steps`` steps of condition B with all
   fixes, without fix wall/mesh, and without fix cfd/drag (the difference is the fix's share).
3. With ``--sweep``: conditions A-G, one ``lmp`` process each, ``--jobs`` at a time.

    PYTHONPATH=python python benchmarks/bench_nozzle_scene.py [--steps 5000] [--sweep --jobs 2]
"""
from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

from vortexfiber import run, scene
from vortexfiber.demo import run_demo
from vortexfiber.sweep import run_sweep


def loop_time(files: scene.SceneFiles, steps: int, drop: str | None) -> float:
    lmp = run.lammps_with_plugin()
    try:
        for k, v in files.variables().items():
            lmp.command(f"variable {k} index {v}")
        lmp.command("variable nsteps index 0")
        lmp.file(str(files.input))
        lmp.command("unfix traj")
        lmp.command("thermo_style custom step")
        lmp.command(f"thermo {steps}")
        if drop:
            lmp.command(f"unfix {drop}")
        t = time.perf_counter()
        lmp.command(f"run {steps}")
        return time.perf_counter() - t
    finally:
        lmp.close()


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--steps", type=int, default=5000)
    ap.add_argument("--sweep", action="store_true")
    ap.add_argument("--jobs", type=int, default=2)
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        s = run_demo(Path(tmp) / "demo", verbose=False)
        w = s["wall_time_s"]
        print("| demo stage | wall time (s) |\n|---|---:|")
        for k in ("scene", "lammps", "analysis", "total"):
            print(f"| {k} | {w[k]:.1f} |")
        print(f"\nsimulated {s['simulated_interval_s'] * 1e3:.2f} ms in {s['steps']} steps of "
              f"{s['timestep_s'] * 1e9:.3g} ns, {s['beads']} beads: "
              f"{w['lammps'] / s['steps'] * 1e6:.0f} us per step on average\n")
        files = scene.write(Path(tmp) / "cost")
        full = loop_time(files, args.steps, None)
        print(f"| first {args.steps} steps of condition B | loop (s) | us/step | fix share (us/step) |")
        print("|---|---:|---:|---:|")
        print(f"| all fixes | {full:.3f} | {full / args.steps * 1e6:.1f} | |")
        for fix, name in (("wall", "without fix wall/mesh"), ("drag", "without fix cfd/drag")):
            t = loop_time(files, args.steps, fix)
            print(f"| {name} | {t:.3f} | {t / args.steps * 1e6:.1f} | {(full - t) / args.steps * 1e6:.1f} |")
        if args.sweep:
            t = time.perf_counter()
            run_sweep(Path(tmp) / "sweep", "ABCDEFG", jobs=args.jobs, verbose=True)
            print(f"\nsweep A-G with {args.jobs} processes at a time: {time.perf_counter() - t:.1f} s")


if __name__ == "__main__":
    main()
