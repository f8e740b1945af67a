"""Cost per bead-step of many fibers with bead-bead contact, on 1 and 2 MPI ranks (docs/performance.md).

A general scene (``vortexfiber.Scene``): N crimped cotton fibers of the seed's length (10.5 mm
along the crimp, rods of 0.1 mm: 109 beads) at random positions and orientations in a closed box of air in
simple shear (u_x = 2000 1/s x z, drag law ``paper``), under gravity, with bead-bead contact
between the fibers (``pair_style granular``, bonded neighbours excluded) and the six box walls
(``fix wall/mesh``). The box grows with N so that the fibers fill it alike (the same volume per
fiber). One fiber without contact (no pair style) in the same box is the peer of the cost per
bead-step; the largest case without this project's fixes (LAMMPS's pair, neighbour lists,
communication and integration alone) is the peer of the 2-rank speed-up.

Each case runs ``--steps`` steps, and at least ``--min-bead-steps`` bead-steps (the single
fiber's 200 steps alone would be a 13 ms loop), under ``lmp`` (``mpirun -np 2 lmp`` for 2
ranks) from the written scene; the cases alternate within a round and the rounds repeat them; a
case's time is the median over the rounds of LAMMPS's ``Loop time`` (wall clock of the run, without setup).
Memory: the largest resident set of one rank (``ru_maxrss`` of the LAMMPS processes), and
LAMMPS's own ``Per MPI rank memory allocation``.

    PYTHONPATH=python python benchmarks/bench_many_fibers.py [--quick] [--fibers 10 100 1000] [--steps 200] [--rounds 3] [--min-bead-steps 2000000]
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


def run_case(files, nprocs: int, inp: str = "in.scene") -> dict:
    cmd = [sys.executable, "-c", _RSS] + run._command("pypi", nprocs) + ["-in", inp, "-log", "log.lammps"]
    p = subprocess.run(cmd, cwd=files.folder, capture_output=True, text=True)
    log = (files.folder / "log.lammps").read_text(errors="replace")
    if p.returncode != 0:
        raise RuntimeError(f"{files.folder}: LAMMPS failed:\n" + "\n".join(log.splitlines()[-15:]))
    loop = float(re.findall(r"^Loop time of (\S+)", log, re.M)[-1])
    mem = re.findall(r"Per MPI rank memory allocat\w+ \(min/avg/max\) = \S+ \| \S+ \| (\S+) Mbytes", log)
    rss = int(re.search(r"MAXRSS_KB (\d+)", p.stdout).group(1))
    return {"loop": loop, "lammps_mb": float(mem[-1]) if mem else float("nan"), "rss_mb": rss / 1024}


def lammps_only(files) -> None:
    """The peer for the 2-rank speed-up: the same scene without this project's fixes (beadrod,
    cfd/drag, wall/mesh) and gravity: LAMMPS's own pair, neighbour, communication and integration."""
    ours = ("fix br ", "fix drag ", "fix wall ", "fix grav ")
    inp = files.folder / "in.scene"
    lines = [ln for ln in inp.read_text().splitlines() if not ln.startswith(ours)]
    lines = [ln.split(" f_br")[0] if ln.startswith("thermo_style") else ln for ln in lines]
    (files.folder / "in.lammps_only").write_text("\n".join(lines) + "\n")


BEADS_PER_FIBER = 109


def case_steps(n_fibers: int, steps: int, min_bead_steps: int) -> int:
    return max(steps, -(-min_bead_steps // (n_fibers * BEADS_PER_FIBER)))


def measure(fibers, steps: int, rounds: int, tmp: Path, peer_lammps: bool = True,
            min_bead_steps: int = 0) -> tuple[dict, float]:
    """Cost per bead-step and memory of each case on 1 and 2 ranks. Returns the rows (by case
    name) and the single fiber's cost (s per bead-step, 1 rank)."""
    nsteps = {n: case_steps(n, steps, min_bead_steps) for n in [1] + list(fibers)}
    cases = {("1 fiber, no contact", 1): box_scene(1, False, nsteps[1])}
    for n in fibers:
        cases[(f"{n} fibers", n)] = box_scene(n, True, nsteps[n])
    written = {k: sc.write(tmp / sc.name) for k, sc in cases.items()}
    beads = {k: sum(f["beads"] for f in w.info()["fibers"]) for k, w in written.items()}
    if any(b != k[1] * BEADS_PER_FIBER for k, b in beads.items()):
        raise RuntimeError(f"expected {BEADS_PER_FIBER} beads per fiber, the scenes have {beads}")
    runs = [(k, "in.scene") for k in written]
    if peer_lammps:
        big = ("%d fibers" % max(fibers), max(fibers))
        lammps_only(written[big])
        runs.append((big, "in.lammps_only"))
    times = {(k, inp, np): [] for k, inp in runs for np in (1, 2)}
    mem = {}
    for r in range(rounds):
        order = list(times) if r % 2 == 0 else list(times)[::-1]
        for k, inp, np in order:
            res = run_case(written[k], np, inp)
            times[(k, inp, np)].append(res["loop"])
            mem[(k, inp, np)] = res
    one = ("1 fiber, no contact", 1)
    peer = statistics.median(times[(one, "in.scene", 1)]) / (nsteps[1] * beads[one])
    out = {}
    for k, inp in runs:
        name = k[0] if inp == "in.scene" else k[0] + ", LAMMPS's parts only"
        t1 = statistics.median(times[(k, inp, 1)]) / (nsteps[k[1]] * beads[k])
        t2 = statistics.median(times[(k, inp, 2)]) / (nsteps[k[1]] * beads[k])
        m1, m2 = mem[(k, inp, 1)], mem[(k, inp, 2)]
        out[name] = {"beads": beads[k], "steps": nsteps[k[1]], "us1": t1 * 1e6, "us2": t2 * 1e6,
                     "speedup": t1 / t2,
                     "ratio": t1 / peer, "rss1": m1["rss_mb"], "rss2": m2["rss_mb"],
                     "lammps1": m1["lammps_mb"], "lammps2": m2["lammps_mb"]}
    return out, peer


def print_table(out: dict) -> None:
    print("| case | beads | steps | us per bead-step, 1 rank | ratio to 1 fiber | 2 ranks | speed-up 2/1 | "
          "max RSS per rank (MB), 1 / 2 ranks | LAMMPS MB per rank, 1 / 2 | kB per bead (RSS, 1 rank) |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for name, o in out.items():
        print(f"| {name} | {o['beads']} | {o['steps']} | {o['us1']:.3f} | {o['ratio']:.2f} | {o['us2']:.3f} | {o['speedup']:.2f} | "
              f"{o['rss1']:.0f} / {o['rss2']:.0f} | {o['lammps1']:.1f} / {o['lammps2']:.1f} | "
              f"{o['rss1'] * 1024 / o['beads']:.2f} |")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--quick", action="store_true", help="100 steps, 1 round")
    ap.add_argument("--fibers", type=int, nargs="+", default=[10, 100, 1000])
    ap.add_argument("--steps", type=int, default=200)
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--min-bead-steps", type=int, default=2_000_000,
                    help="at least this many bead-steps per case (more steps for the small ones)")
    ap.add_argument("--json", default=None, help="also write the results here")
    args = ap.parse_args()
    if args.quick:
        args.steps, args.rounds = 100, 1
    with tempfile.TemporaryDirectory() as tmpdir:
        out, peer = measure(args.fibers, args.steps, args.rounds, Path(tmpdir),
                            min_bead_steps=args.min_bead_steps)
    print(f"{args.steps} steps (at least {args.min_bead_steps} bead-steps) x {args.rounds} rounds per case, "
          f"dt 2.5e-8 s; time = median Loop time (wall clock)\n")
    print_table(out)
    if args.json:
        Path(args.json).write_text(json.dumps(out, indent=1))
    big = f"{max(args.fibers)} fibers"
    print(f"\n{big} 2-rank speed-up: {out[big]['speedup']:.2f} (LAMMPS's parts alone: "
          f"{out[big + ', LAMMPS' + chr(39) + 's parts only']['speedup']:.2f}); cost at {big} {out[big]['ratio']:.2f} x the single fiber")


if __name__ == "__main__":
    main()
