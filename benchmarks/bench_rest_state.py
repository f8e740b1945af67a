"""Memory and time of fix beadrod's rest-state capture: by fiber (molecule IDs, the default for
data files of vortexfiber.fiber.write_data) against the gathered capture (every rank holds the
whole group; forced here by `set atom * mol 0`), for straight fibers of 106 beads, on 1 and 2
MPI ranks. Prints a Markdown table: the fix's own count of its capture buffers (largest over
the ranks), the rise of rank 0's peak resident set size across the fix command (`info memory`
before and after; 0 when the capture stays below the peak of read_data) and the capture's wall
time (largest over the ranks).

    python benchmarks/bench_rest_state.py [--beads 1e4 1e5 1e6] [--nprocs 1 2]
"""
from __future__ import annotations

import argparse
import pathlib
import re
import tempfile

from vortexfiber import fiber, run

BEADS_PER_FIBER = 106
ROD = 1e-4

SCRIPT = """
units si
atom_style bpm/sphere
boundary f f f
atom_modify map array
read_data {data}
bond_style zero
bond_coeff *
{setmol}
info memory out log
fix br all beadrod 8e9 nu 0.0
info memory out log
"""


def write_fibers(path: pathlib.Path, nbeads: int) -> int:
    """Straight fibers of 106 beads along x on a square grid in y-z; returns their number."""
    nfib = max(1, round(nbeads / BEADS_PER_FIBER))
    side = int(nfib**0.5) + 1
    proto = fiber.straight((BEADS_PER_FIBER - 1) * ROD, n_rods=BEADS_PER_FIBER - 1)
    fibers = [proto.translated((0.0, 2e-4 * (k % side), 2e-4 * (k // side))) for k in range(nfib)]
    hi = 2e-4 * side + 1e-3
    fiber.write_data(path, fibers, box=(-1e-3, BEADS_PER_FIBER * ROD + 1e-3, -1e-3, hi, -1e-3, hi))
    return nfib


def measure(tmp: pathlib.Path, data: pathlib.Path, nprocs: int, gathered: bool) -> dict:
    tag = f"{data.stem}_{nprocs}_{'g' if gathered else 'f'}"
    script = tmp / f"in.{tag}"
    script.write_text(SCRIPT.format(data=data, setmol="set atom * mol 0" if gathered else ""))
    log = tmp / f"{tag}.log"
    run.run_script(script, nprocs=nprocs, cwd=tmp, log=str(log))
    text = log.read_text()
    m = re.search(r"rest state (by fiber|gathered on every rank).* in (\S+) s, buffers of at most (\S+) MB "
                  r"per rank", text)
    rss = [float(v) for v in re.findall(r"Maximum resident set size: (\S+) Mbyte", text)]
    return {"path": m.group(1), "seconds": float(m.group(2)), "mb": float(m.group(3)),
            "rss": rss[1] - rss[0] if len(rss) == 2 else float("nan")}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--beads", type=float, nargs="+", default=[1e4, 1e5])
    ap.add_argument("--nprocs", type=int, nargs="+", default=[1, 2])
    args = ap.parse_args()
    print("| beads | fibers | ranks | capture | buffers per rank (MB) | rank-0 peak RSS rise (MB) | time (s) |")
    print("|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmpdir:
        tmp = pathlib.Path(tmpdir)
        for nbeads in args.beads:
            data = tmp / f"fibers_{int(nbeads)}.data"
            nfib = write_fibers(data, int(nbeads))
            for nprocs in args.nprocs:
                for gathered in (True, False):
                    r = measure(tmp, data, nprocs, gathered)
                    print(f"| {nfib * BEADS_PER_FIBER} | {nfib} | {nprocs} | {r['path']} | {r['mb']:.3g} | "
                          f"{r['rss']:.3g} | {r['seconds']:.3g} |", flush=True)
            data.unlink()


if __name__ == "__main__":
    main()
