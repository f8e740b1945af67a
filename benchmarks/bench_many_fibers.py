"""Cost per bead-step of many fibers with bead-bead contact, on 1 and 2 MPI ranks (docs/performance.md).

A general scene (``vortexfiber.Scene``): N crimped cotton fibers of the seed's length (10.5 mm
along the crimp, rods of 0.1 mm: 109 beads) at random positions and orientations in a closed box of air in
simple shear (u_x = 2000 1/s x z, drag law ``paper``), under gravity, with bead-bead contact
between the fibers (``pair_style granular``, bonded neighbours excluded) and the six box walls
(``fix wall/mesh``). The box grows with N so that the fibers fill it alike (the same volume per
fiber). One fiber without contact (no pair style) in the same box is the peer.

Each case runs ``--steps`` steps under ``lmp`` (``mpirun -np 2 lmp`` for 2 ranks) from the
written scene; the cases alternate within a round and the rounds repeat them; a case's time is
the median over the rounds of LAMMPS's ``Loop time`` (wall clock of the run, without setup).
Memory: the largest resident set of one rank (``ru_maxrss`` of the LAMMPS processes), and
LAMMPS's own ``Per MPI rank memory allocation``.

    PYTHONPATH=python python benchmarks/bench_many_fibers.py [--quick] [--fibers 10 100 1000] [--steps 200] [--rounds 3]
"""
from __future__ import annotations

import argparse
import json
import re
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

from vortexfiber import general, run

VOLUME_PER_FIBER = (4e-3) ** 3     # m^3 of box per fiber (a 40 mm box for 1000 fibers)
_RSS = ("import resource, subprocess, sys; p = subprocess.run(sys.argv[1:], capture_output=True, text=True); "
        "sys.stdout.write(p.stdout); print('MAXRSS_KB', resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss); "
        "sys.exit(p.returncode)")


def box_scene(n_fibers: int, contact: bool, steps: int) -> general.Scene:
    side = max(16e-3, (n_fibers * VOLUME_PER_FIBER) ** (1 / 3))
    h = side / 2
    bounds = (-h, h, -h, h, -h, h)
    inner = tuple(b * 0.97 for b in bounds)
    return general.Scene(
        name=f"fibers{n_fibers}",
        fibers=[general.FiberSet(shape="crimped", length=10.5e-3, rod_length=1e-4, amplitude=1e-4,
                                 wavelength=2e-3, layout="random" if n_fibers > 1 else "single",
                                 count=n_fibers, region=inner if n_fibers > 1 else None, seed=7,
                                 position=(-5.25e-3, 0.0, 0.0))],
        walls=[general.Wall(name="box", box=list(bounds), friction=0.3)],
        field=general.Field(type="linear", velocity=(0.0, 0.0, 0.0),
                            gradient=((0.0, 0.0, 2000.0), (0.0, 0.0, 0.0), (0.0, 0.0, 0.0)),
                            origin=(0.0, 0.0, 0.0), bounds=bounds, spacing=side / 40, outside="error"),
        gravity=(0.0, 0.0, -9.81), fiber_contact=contact, timestep=2.5e-8, duration=steps * 2.5e-8,
        dump_interval=steps * 2.5e-8, thermo_interval=steps * 2.5e-8)


def run_case(files, nprocs: int) -> dict:
    cmd = [sys.executable, "-c", _RSS] + run._command("pypi", nprocs) + ["-in", "in.scene", "-log", "log.lammps"]
    p = subprocess.run(cmd, cwd=files.folder, capture_output=True, text=True)
    log = (files.folder / "log.lammps").read_text(errors="replace")
    if p.returncode != 0:
        raise RuntimeError(f"{files.folder}: LAMMPS failed:\n" + "\n".join(log.splitlines()[-15:]))
    loop = float(re.findall(r"^Loop time of (\S+)", log, re.M)[-1])
    mem = re.findall(r"Per MPI rank memory allocat\w+ \(min/avg/max\) = \S+ \| \S+ \| (\S+) Mbytes", log)
    rss = int(re.search(r"MAXRSS_KB (\d+)", p.stdout).group(1))
    return {"loop": loop, "lammps_mb": float(mem[-1]) if mem else float("nan"), "rss_mb": rss / 1024}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--quick", action="store_true", help="100 steps, 1 round")
    ap.add_argument("--fibers", type=int, nargs="+", default=[10, 100, 1000])
    ap.add_argument("--steps", type=int, default=200)
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--json", default=None, help="also write the results here")
    args = ap.parse_args()
    if args.quick:
        args.steps, args.rounds = 100, 1
    with tempfile.TemporaryDirectory() as tmpdir:
        tmp = Path(tmpdir)
        cases = {("1 fiber, no contact", 1): box_scene(1, False, args.steps)}
        for n in args.fibers:
            cases[(f"{n} fibers", n)] = box_scene(n, True, args.steps)
        written = {k: sc.write(tmp / sc.name) for k, sc in cases.items()}
        beads = {k: sum(f["beads"] for f in w.info()["fibers"]) for k, w in written.items()}
        times = {(k, np): [] for k in written for np in (1, 2)}
        mem = {}
        for r in range(args.rounds):
            order = list(times) if r % 2 == 0 else list(times)[::-1]
            for k, np in order:
                res = run_case(written[k], np)
                times[(k, np)].append(res["loop"])
                mem[(k, np)] = res
    peer = statistics.median(times[(("1 fiber, no contact", 1), 1)]) / (args.steps * beads[("1 fiber, no contact", 1)])
    print(f"{args.steps} steps x {args.rounds} rounds per case, dt 2.5e-8 s; time = median Loop time (wall clock)\n")
    print("| case | beads | us per bead-step, 1 rank | ratio to 1 fiber | 2 ranks | speed-up 2/1 | "
          "max RSS per rank (MB), 1 / 2 ranks | LAMMPS MB per rank, 1 / 2 | kB per bead (RSS, 1 rank) |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|")
    out = {}
    for k in written:
        t1 = statistics.median(times[(k, 1)]) / (args.steps * beads[k])
        t2 = statistics.median(times[(k, 2)]) / (args.steps * beads[k])
        m1, m2 = mem[(k, 1)], mem[(k, 2)]
        out[k[0]] = {"beads": beads[k], "us1": t1 * 1e6, "us2": t2 * 1e6, "speedup": t1 / t2,
                     "rss1": m1["rss_mb"], "rss2": m2["rss_mb"]}
        print(f"| {k[0]} | {beads[k]} | {t1 * 1e6:.3f} | {t1 / peer:.2f} | {t2 * 1e6:.3f} | {t1 / t2:.2f} | "
              f"{m1['rss_mb']:.0f} / {m2['rss_mb']:.0f} | {m1['lammps_mb']:.1f} / {m2['lammps_mb']:.1f} | "
              f"{m1['rss_mb'] * 1024 / beads[k]:.2f} |")
    if args.json:
        Path(args.json).write_text(json.dumps(out, indent=1))
    big = max(args.fibers)
    print(f"\n{big}-fiber 2-rank speed-up: {out[f'{big} fibers']['speedup']:.2f}; cost at {big} fibers "
          f"{out[f'{big} fibers']['us1'] / (peer * 1e6):.2f} x the single fiber")


if __name__ == "__main__":
    main()
