"""The nozzle scene on 2 ranks with two builds of the plug-in, alternating (not a test;
docs/fix_wall_mesh.md): LAMMPS's loop time of each run (the log's "Loop time", without start-up),
the ratio of the builds per round, and whether the two builds' final states agree bit for bit. For changes to the fixes' communication, whose cost
only shows on several ranks.

    PYTHONPATH=python python benchmarks/bench_wall_comm.py --plugin-dir <build before> --plugin-dir <build> [--rounds 5]
"""
from __future__ import annotations

import argparse
import os
import re
import statistics
import tempfile
from pathlib import Path

import numpy as np

from vortexfiber import scene


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--plugin-dir", action="append", required=True, help="a plug-in build folder (give two)")
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--duration", type=float, default=7.5e-4, help="simulated time (s)")
    ap.add_argument("--nprocs", type=int, default=2)
    a = ap.parse_args()
    if len(a.plugin_dir) != 2:
        ap.error("give --plugin-dir twice: the build before and the build after")
    times = {d: [] for d in a.plugin_dir}
    final = {}
    os.environ["VORTEXFIBER_PLUGIN_DIR"] = a.plugin_dir[0]     # the styles for writing the scene
    with tempfile.TemporaryDirectory() as tmp:
        files = scene.write(Path(tmp) / "scene", scene.NozzleScene(duration=a.duration))
        steps = files.scene_info()["run"]["nsteps"]
        for _ in range(a.rounds):
            for d in a.plugin_dir:
                os.environ["VORTEXFIBER_PLUGIN_DIR"] = d
                res = scene.run(files, nprocs=a.nprocs, paraview=False, progress=False)
                loop = re.findall(r"^Loop time of ([0-9.eE+-]+) on", files.log.read_text(), re.M)
                times[d].append(float(loop[-1]))
                final.setdefault(d, np.hstack([res["x"], res["v"]]))
    print(f"nozzle scene of condition B, {steps} steps, {a.nprocs} ranks, {a.rounds} rounds alternating")
    print("| build | loop time per run (s) | median (s) |")
    print("|---|---|---:|")
    for d, ts in times.items():
        print(f"| {d} | {' '.join(f'{x:.2f}' for x in ts)} | {statistics.median(ts):.2f} |")
    before, after = a.plugin_dir
    r = [y / x for x, y in zip(times[before], times[after])]
    print(f"\nsecond / first per round: {', '.join(f'{v:.3f}' for v in r)} (median {statistics.median(r):.3f})")
    print(f"final states identical: {bool(np.array_equal(final[before], final[after]))}")


if __name__ == "__main__":
    main()
