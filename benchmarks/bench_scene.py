"""Cost per bead-step of the nozzle scene and of its parts (docs/performance.md).

The demo's scene (condition B, ``vortexfiber.scene``: 106 beads, dt = 2.98e-8 s, 50,336 steps)
is run once with all its fixes and outputs, writing restart files at evenly spaced times
("snapshots": the fiber in the inlet, in the chamber, sliding on the housing, in the spindle).
From every snapshot each variant below runs ``--steps`` steps in a fresh LAMMPS instance of this
process; the variants alternate within a round, every round repeats them all, and a variant's
cost at a snapshot is the median over the rounds of its CPU time (this process's, so that other
jobs on the machine count less); a ratio is the median of the per-round ratios. The costs are
then averaged over the snapshots (the demo's time average).

- ``bare``: fix beadrod, the head's fix move and fix nve/bpm/sphere (no drag, gravity, walls or dump);
- ``drag LAW``: bare + fix cfd/drag with that law (torque lukerchenko, the scene's);
- ``walls``: bare + fix wall/mesh (the fiber keeps the snapshot's velocities, no drag);
- ``scene``: the demo's input itself (drag paper, gravity, walls, its dump and thermo output);
- ``scene - walls``: the scene without fix wall/mesh (its dump and thermo output kept, the
  thermo without the wall's columns); walls us/bead-step = scene - this;
- ``scene - outputs``: the scene without its dump and thermo output; outputs = scene - this.

Then the boxes of 10, 100 and 1000 fibers with bead-bead contact of bench_many_fibers.py run on
1 and 2 ranks (``--fiber-steps`` steps, at least ``--fiber-min-bead-steps`` bead-steps,
``--fiber-rounds`` rounds; LAMMPS's Loop time), with the
1000 fibers without this project's fixes as the peer of the speed-up.

    PYTHONPATH=python python benchmarks/bench_scene.py [--quick] [--snapshots 10] [--steps 3000] [--rounds 5]

Its last line is ``scene/bare ratio: X.XX; walls us/bead-step: Y.YY; 1000-fiber 2-rank speed-up: Z.ZZ``.
"""
from __future__ import annotations

import argparse
import statistics
import sys
import tempfile
import time
from pathlib import Path

from vortexfiber import run, scene

sys.path.insert(0, str(Path(__file__).resolve().parent))
import bench_many_fibers  # noqa: E402

LAWS = ("paper", "stokes", "stokes/rft", "cotton", "sphere")
VARIANTS = ("bare",) + tuple(f"drag {law}" for law in LAWS) + ("walls", "scene", "scene - walls", "scene - outputs")


def restart_input(files: scene.SceneFiles) -> str:
    """The scene's input with read_restart instead of read_data and without its run."""
    text = files.input.read_text()
    text = text.replace("read_data ${data}", "read_restart ${snap}")
    keep = [ln for ln in text.splitlines() if not ln.startswith(("run ", "print "))]
    return "\n".join(keep) + "\n"


def make_snapshots(files: scene.SceneFiles, folder: Path, count: int) -> tuple[list[Path], float, int]:
    """Run the whole scene once, writing ``count`` restart files at evenly spaced steps (the
    first at step 0). Returns them, the CPU time of the run and its number of steps."""
    info = files.scene_info()
    nsteps = int(info["run"]["nsteps"])
    lmp = run.lammps_with_plugin()
    snaps, cpu = [], 0.0
    try:
        for k, v in files.variables().items():
            lmp.command(f"variable {k} index {v}")
        lmp.command("variable nsteps index 0")
        lmp.file(str(files.input))
        done = 0
        for k in range(count):
            snaps.append(folder / f"snap{k}.restart")
            lmp.command(f"write_restart {snaps[-1]}")
            upto = round(nsteps * (k + 1) / count)
            t0 = time.process_time()
            lmp.command(f"run {upto - done} post no")
            cpu += time.process_time() - t0
            done = upto
    finally:
        lmp.close()
    return snaps, cpu, nsteps


def thermo_without_walls(files: scene.SceneFiles) -> str:
    """The scene's thermo_style without the columns of fix wall/mesh (f_wall...)."""
    line = next(ln for ln in files.input.read_text().splitlines() if ln.startswith("thermo_style "))
    return " ".join(w for w in line.split() if not w.startswith("f_wall"))


def variant(inp: Path, files: scene.SceneFiles, snap: Path, name: str, dump: Path):
    """A LAMMPS instance at the snapshot with the fixes of variant ``name``, set up (run 0)."""
    lmp = run.lammps_with_plugin()
    for k, v in files.variables().items():
        lmp.command(f"variable {k} index {v}")
    lmp.command(f"variable dumpfile index {dump}")
    lmp.command(f"variable snap index {snap}")
    lmp.file(str(inp))
    if name not in ("scene", "scene - walls"):
        lmp.command("unfix traj")
        lmp.command("thermo_style custom step")
    if name == "scene - walls":
        lmp.command(thermo_without_walls(files))
        lmp.command("unfix wall")
    elif not name.startswith("scene"):
        lmp.command("unfix grav")
        lmp.command("unfix drag")
        if name != "walls":
            lmp.command("unfix wall")
        if name.startswith("drag "):
            law = name.split()[1]
            lmp.command(f"fix drag free cfd/drag {files.field} drag {law} torque lukerchenko outside still")
    lmp.command("run 0 post no")
    return lmp


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--quick", action="store_true", help="6 snapshots, 2000 steps, 3 rounds; 1000 fibers only, "
                    "50 steps, 1 round (under 3 minutes)")
    ap.add_argument("--snapshots", type=int, default=10)
    ap.add_argument("--steps", type=int, default=3000)
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--fibers", type=int, nargs="+", default=[10, 100, 1000])
    ap.add_argument("--fiber-steps", type=int, default=200)
    ap.add_argument("--fiber-rounds", type=int, default=3)
    ap.add_argument("--fiber-min-bead-steps", type=int, default=2_000_000,
                    help="at least this many bead-steps per box (the single fiber runs longer)")
    args = ap.parse_args()
    if args.quick:
        args.snapshots, args.steps, args.rounds = 6, 2000, 3
        args.fibers, args.fiber_steps, args.fiber_rounds = [1000], 50, 1
        args.fiber_min_bead_steps = 1_000_000
    wall0 = time.perf_counter()
    with tempfile.TemporaryDirectory() as tmpdir:
        tmp = Path(tmpdir)
        files = scene.write(tmp / "scene")
        nbeads = files.scene_info()["fiber"]["beads"]
        snaps, demo_cpu, demo_steps = make_snapshots(files, tmp, args.snapshots)
        inp = tmp / "in.restart"
        inp.write_text(restart_input(files))
        # per snapshot and variant: CPU seconds of each round
        cost = {v: [] for v in VARIANTS}            # per snapshot: median ns per bead-step
        ratio = {v: [] for v in VARIANTS}           # per snapshot: median of per-round ratios to bare
        wall_cost = []                              # per snapshot: median of scene - (scene - walls)
        out_cost = []                               # per snapshot: median of scene - (scene - outputs)
        for snap in snaps:
            times = {v: [] for v in VARIANTS}
            for r in range(args.rounds):
                order = VARIANTS if r % 2 == 0 else VARIANTS[::-1]
                for name in order:
                    lmp = variant(inp, files, snap, name, tmp / "traj.dump")
                    try:
                        t0 = time.process_time()
                        lmp.command(f"run {args.steps} post no")
                        times[name].append(time.process_time() - t0)
                    finally:
                        lmp.close()
            per = 1e9 / (args.steps * nbeads)
            for v in VARIANTS:
                cost[v].append(statistics.median(times[v]) * per)
                ratio[v].append(statistics.median(a / b for a, b in zip(times[v], times["bare"])))
            wall_cost.append(statistics.median(a - b for a, b in zip(times["scene"], times["scene - walls"])) * per)
            out_cost.append(statistics.median(a - b for a, b in zip(times["scene"], times["scene - outputs"])) * per)
        many, _ = bench_many_fibers.measure(args.fibers, args.fiber_steps, args.fiber_rounds, tmp,
                                            min_bead_steps=args.fiber_min_bead_steps)
    mean = lambda xs: sum(xs) / len(xs)
    print(f"nozzle scene, condition B: {nbeads} beads, {demo_steps} steps in the demo; {args.snapshots} snapshots "
          f"over it, {args.steps} steps x {args.rounds} rounds per variant and snapshot (CPU time of this process; "
          f"benchmark wall time {time.perf_counter() - wall0:.0f} s)")
    print(f"the whole demo run once (making the snapshots): {demo_cpu / (demo_steps * nbeads) * 1e9:.0f} ns per "
          f"bead-step, {demo_cpu:.2f} s CPU\n")
    print("| variant | ns per bead-step | ratio to bare | " + " | ".join(f"snapshot {k}" for k in range(len(snaps))) + " |")
    print("|---|---:|---:|" + "---:|" * len(snaps))
    for v in VARIANTS:
        print(f"| {v} | {mean(cost[v]):.0f} | {mean(ratio[v]):.2f} | " +
              " | ".join(f"{c:.0f}" for c in cost[v]) + " |")
    walls = mean(wall_cost)
    print(f"| walls in the scene (scene - (scene - walls)) | {walls:.0f} | | " +
          " | ".join(f"{c:.0f}" for c in wall_cost) + " |")
    print(f"| outputs in the scene (scene - (scene - outputs)) | {mean(out_cost):.0f} | | " +
          " | ".join(f"{c:.0f}" for c in out_cost) + " |")
    share = {law: mean(ratio[f"drag {law}"]) - 1.0 for law in LAWS}
    print(f"\ndrag fix share (ratio - 1) x bare, ns per bead-step: " +
          ", ".join(f"{law} {share[law] * mean(cost['bare']):.0f}" for law in LAWS))
    print(f"paper/stokes: {mean(ratio['drag paper']) / mean(ratio['drag stokes']):.2f} (bare + drag), "
          f"{share['paper'] / share['stokes']:.2f} (the drag fix alone)")
    print(f"\nboxes of fibers with bead-bead contact (bench_many_fibers.py), {args.fiber_steps} steps (at least "
          f"{args.fiber_min_bead_steps} bead-steps) x {args.fiber_rounds} rounds, LAMMPS's Loop time:\n")
    bench_many_fibers.print_table(many)
    big = f"{max(args.fibers)} fibers"
    print(f"scene/bare ratio: {mean(ratio['scene']):.2f}; walls us/bead-step: {walls / 1000:.2f}; "
          f"{max(args.fibers)}-fiber 2-rank speed-up: {many[big]['speedup']:.2f}")


if __name__ == "__main__":
    main()
