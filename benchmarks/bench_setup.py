"""The set-up cost of many fibers: a 1-step run of the box scene of ``bench_many_fibers.py`` (N
crimped fibers of 109 beads with bead-bead contact), CPU time of the LAMMPS process, for one or
more builds of the plug-in (docs/performance.md, "set-up of each run command").

Most of a 1-step run of 1000 fibers is set-up, and most of that is fix beadrod's time-step check
(the Lanczos estimate of the highest mode). The builds alternate within a round, so two builds
are compared under the same load; the table gives each build's CPU times and median, and the
ratio of the medians to the first build.

    PYTHONPATH=python python benchmarks/bench_setup.py --plugin-dir DIR [--plugin-dir DIR2 ...]
        [--fibers 1000] [--rounds 3] [--nprocs 1]
"""
from __future__ import annotations

import argparse
import os
import resource
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import bench_many_fibers    # noqa: E402  (the box scene)

from vortexfiber import run    # noqa: E402


def cpu_of_run(folder: Path, plugin_dir: str, nprocs: int) -> float:
    """CPU seconds (user + system) of one ``lmp -in in.scene`` with the plug-in from plugin_dir."""
    env = dict(os.environ, VORTEXFIBER_PLUGIN_DIR=plugin_dir)
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    p = subprocess.run(run._command("pypi", nprocs) + ["-in", "in.scene", "-log", "log.lammps"], cwd=folder,
                       env=env, capture_output=True, text=True)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if p.returncode != 0:
        log = (folder / "log.lammps").read_text(errors="replace").splitlines()
        raise RuntimeError(f"LAMMPS failed with the plug-in of {plugin_dir}:\n" + "\n".join(log[-15:]))
    return after.ru_utime + after.ru_stime - before.ru_utime - before.ru_stime


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--plugin-dir", action="append", required=True,
                    help="a folder holding vortexfiberplugin.so (repeat to compare builds)")
    ap.add_argument("--fibers", type=int, default=1000)
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--nprocs", type=int, default=1)
    a = ap.parse_args()
    for d in a.plugin_dir:
        if not (Path(d) / "vortexfiberplugin.so").is_file():
            ap.error(f"--plugin-dir {d}: no vortexfiberplugin.so there")
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp) / "case"
        bench_many_fibers.box_scene(a.fibers, True, 1).write(folder)
        times: dict[str, list[float]] = {d: [] for d in a.plugin_dir}
        for _ in range(a.rounds):
            for d in a.plugin_dir:
                times[d].append(cpu_of_run(folder, d, a.nprocs))
    first = statistics.median(times[a.plugin_dir[0]])
    print(f"{a.fibers} fibers, 1 step, {a.nprocs} rank(s), {a.rounds} rounds: CPU time of the LAMMPS run")
    print("| plug-in | CPU time per round (s) | median (s) | / first |")
    print("|---|---|---:|---:|")
    for d, t in times.items():
        med = statistics.median(t)
        print(f"| {d} | {', '.join(f'{x:.1f}' for x in t)} | {med:.1f} | {med / first:.2f} |")


if __name__ == "__main__":
    main()
