"""Instructions per bead-step of fix beadrod under callgrind, for one or more builds of a Debian
engine's launcher (docs/performance_engines.md). Instruction counts do not depend on the load of
the machine, so two builds compare exactly where their run times would drown in the noise.

The 106-bead chain of ``bench_beadrod.py`` (its input script for the engine) runs the same
steps under ``valgrind --tool=callgrind`` twice, with ``--steps`` and 3 x ``--steps`` steps; the
difference of the two counts over the extra bead-steps is the cost of a bead-step without the
start-up and the set-up. Needs valgrind.

    PYTHONPATH=python python benchmarks/bench_instructions.py --engine liggghts \
        --launcher <build before>/vortexfiber-liggghts --launcher <build>/vortexfiber-liggghts [--steps 1000]

With ``--trajectory``: the LIGGGHTS nozzle scene of condition B (60 us, 2013 steps, a frame every
67 steps) with its trajectory written by fix trajectory and by LIGGGHTS's dump custom (%.9g), the
whole run's instructions of each (docs/performance_engines.md):

    PYTHONPATH=python python benchmarks/bench_instructions.py --trajectory --launcher <build>/vortexfiber-liggghts
"""
from __future__ import annotations

import argparse
import math
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import bench_beadrod    # noqa: E402  (the chain and its input scripts)

from vortexfiber import fiber    # noqa: E402


def instructions(launcher: str, script: Path, folder: Path) -> int:
    out = folder / "callgrind.out"
    p = subprocess.run(["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}", launcher, "-in",
                        script.name, "-log", "log.run"], cwd=folder, capture_output=True, text=True)
    m = re.search(r"Collected : (\d+)", p.stderr)
    if p.returncode != 0 or not m:
        log = (folder / "log.run").read_text(errors="replace").splitlines() if (folder / "log.run").exists() else []
        raise RuntimeError(f"{launcher} failed under callgrind:\n" + "\n".join((log or p.stderr.splitlines())[-15:]))
    return int(m.group(1))


def trajectory(launcher: str) -> None:
    from vortexfiber import scene

    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        files = scene.write(Path(tmp) / "traj", scene.NozzleScene(duration=6e-5, engine="liggghts"))
        info = files.scene_info()
        nbeads, steps = info["fiber"]["beads"], info["run"]["nsteps"]
        text = files.input.read_text()
        fix = next(ln for ln in text.splitlines() if ln.startswith("fix traj all trajectory"))
        cols = fix.split("${dumpfile} ")[1].replace(" digits 9", "")
        floats = " %.9g" * (len(cols.split()) - 3)       # after id mol type
        dump = (f"dump traj all custom ${{dumpevery}} ${{dumpfile}} {cols}\n"
                f'dump_modify traj sort id format "%d %d %d{floats}"')
        for name, inp in (("fix trajectory", text), ("dump custom", text.replace(fix, dump))):
            files.input.write_text(inp)
            rows.append((name, instructions(launcher, files.input, files.input.parent)))
    print(f"LIGGGHTS nozzle scene, {nbeads} beads, {steps} steps, whole run under callgrind")
    print("| trajectory by | instructions | / dump custom | saved per bead-step |")
    print("|---|---:|---:|---:|")
    ref = rows[-1][1]
    for name, n in rows:
        print(f"| {name} | {n:,} | {n / ref:.3f} | {(ref - n) / (nbeads * steps):.0f} |")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--engine", choices=["debian", "liggghts"], default="liggghts")
    ap.add_argument("--launcher", action="append", required=True,
                    help="a vortexfiber-lmp or vortexfiber-liggghts build (repeat to compare builds)")
    ap.add_argument("--steps", type=int, default=1000)
    ap.add_argument("--trajectory", action="store_true",
                    help="the LIGGGHTS nozzle scene with fix trajectory against dump custom (first --launcher)")
    a = ap.parse_args()
    if not shutil.which("valgrind"):
        ap.error("valgrind is not installed (apt-get install valgrind)")
    if a.trajectory:
        return trajectory(a.launcher[0])
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        fib = fiber.straight(10.5e-3, rod_length=bench_beadrod.ROD, start=(-5.25e-3, 0, 0))
        fib.velocity = np.random.default_rng(1).normal(scale=0.01, size=fib.points.shape)
        box = (-6e-3, 6e-3, -6e-3, 6e-3, -6e-3, 6e-3)
        data = {"hybrid": fiber.write_data(folder / "chain.hybrid.data", fib, box=box,
                                           atom_style="hybrid bond sphere")}
        dt = 0.5 * bench_beadrod.ROD * math.sqrt(bench_beadrod.RHO / bench_beadrod.E)
        nbeads = len(fib.points)
        rows = []
        for launcher in a.launcher:
            counts = []
            for steps in (a.steps, 3 * a.steps):
                script = folder / f"in.{steps}"
                script.write_text(bench_beadrod.script(a.engine, data, dt, steps))
                counts.append(instructions(launcher, script, folder))
            rows.append((launcher, counts, (counts[1] - counts[0]) / (2 * a.steps * nbeads)))
    first = rows[0][2]
    print(f"{nbeads}-bead chain on {a.engine}, {a.steps} and {3 * a.steps} steps under callgrind")
    print(f"| launcher | instructions, {a.steps} steps | {3 * a.steps} steps | per bead-step | / first |")
    print("|---|---:|---:|---:|---:|")
    for launcher, counts, per in rows:
        print(f"| {launcher} | {counts[0]:,} | {counts[1]:,} | {per:.0f} | {per / first:.3f} |")


if __name__ == "__main__":
    main()
