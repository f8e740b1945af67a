"""Memory and time of fix beadrod's rest-state capture: by fiber (molecule IDs, the default for
data files of vortexfiber.fiber.write_data) against the gathered capture (every rank holds the
whole group; forced here by `set atom * mol 0`), for straight fibers of 106 beads, on 1 and 2
MPI ranks. Prints a Markdown table: the fix's own count of its capture buffers (largest over
the ranks), the rise of rank 0's peak resident set size across the fix command (`info memory`
before and after; 0 when the capture stays below the peak of read_data) and the capture's wall
time (largest over the ranks). --engine liggghts: the same on Debian's LIGGGHTS 3.8.0
(vortexfiber-liggghts, atom_style hybrid molecular sphere; it has no `info memory`: no RSS column).

    python benchmarks/bench_rest_state.py [--beads 1e4 1e6] [--nprocs 1 2] [--engine pypi|liggghts]
"""
from __future__ import annotations

import argparse
import pathlib
import re
import tempfile

import numpy as np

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

LIGGGHTS_SCRIPT = """
units si
atom_style hybrid molecular sphere
boundary f f f
atom_modify map array sort 0 0
read_data {data}
bond_style harmonic
bond_coeff * 0.0 0.0
{setmol}
fix br all beadrod 8e9 nu 0.0
"""


def write_fibers(path: pathlib.Path, nbeads: int, engine: str = "pypi") -> int:
    """Straight fibers of 106 beads along x on a square grid in y-z; returns their number. One fiber
    is written by vortexfiber.fiber.write_data, the others are copies of its rows (numpy), so 1e6
    beads take seconds. LIGGGHTS: the Atoms rows of hybrid molecular sphere (id type x y z mol
    diameter density)."""
    nfib = max(1, round(nbeads / BEADS_PER_FIBER))
    side = int(nfib**0.5) + 1
    hi = 2e-4 * side + 1e-3
    proto = fiber.straight((BEADS_PER_FIBER - 1) * ROD, n_rods=BEADS_PER_FIBER - 1)
    one = fiber.write_data(path, proto, box=(0.0, 1.0, 0.0, 1.0, 0.0, 1.0)).read_text().splitlines()
    start = one.index("Atoms # bpm/sphere") + 2
    atoms = np.array([[float(v) for v in line.split()] for line in one[start:start + BEADS_PER_FIBER]])
    b0 = one.index("Bonds") + 2
    bonds = np.array([[int(v) for v in line.split()] for line in one[b0:b0 + BEADS_PER_FIBER - 1]])
    k = np.arange(nfib)
    rows = np.tile(atoms, (nfib, 1))                             # id mol type diameter density x y z
    rows[:, 0] += np.repeat(k * BEADS_PER_FIBER, BEADS_PER_FIBER)
    rows[:, 1] = np.repeat(k + 1, BEADS_PER_FIBER)
    rows[:, 6] += np.repeat(2e-4 * (k % side), BEADS_PER_FIBER)
    rows[:, 7] += np.repeat(2e-4 * (k // side), BEADS_PER_FIBER)
    links = np.tile(bonds, (nfib, 1))                            # id type atom1 atom2
    shift = np.repeat(k * BEADS_PER_FIBER, BEADS_PER_FIBER - 1)
    links[:, 0] = np.arange(1, len(links) + 1)
    links[:, 2] += shift
    links[:, 3] += shift
    fmt = ["%d", "%d", "%d", "%.17g", "%.17g", "%.17g", "%.17g", "%.17g"]
    header = "Atoms # bpm/sphere"
    if engine == "liggghts":
        rows = rows[:, [0, 2, 5, 6, 7, 1, 3, 4]]
        fmt = ["%d", "%d", "%.17g", "%.17g", "%.17g", "%d", "%.17g", "%.17g"]
        header = "Atoms # hybrid"
    with open(path, "w") as out:
        out.write(f"LAMMPS data file: {nfib} straight fibers (atom_style {header[8:]})\n\n{len(rows)} atoms\n"
                  f"{len(links)} bonds\n1 atom types\n1 bond types\n\n-1e-3 {BEADS_PER_FIBER * ROD + 1e-3} xlo xhi\n"
                  f"-1e-3 {hi} ylo yhi\n-1e-3 {hi} zlo zhi\n\n{header}\n\n")
        np.savetxt(out, rows, fmt=fmt)
        out.write("\nBonds\n\n")
        np.savetxt(out, links, fmt="%d")
    return nfib


def measure(tmp: pathlib.Path, data: pathlib.Path, nprocs: int, gathered: bool, engine: str = "pypi") -> dict:
    tag = f"{data.stem}_{nprocs}_{'g' if gathered else 'f'}"
    script = tmp / f"in.{tag}"
    text = LIGGGHTS_SCRIPT if engine == "liggghts" else SCRIPT
    script.write_text(text.format(data=data, setmol="set atom * mol 0" if gathered else ""))
    log = tmp / f"{tag}.log"
    run.run_script(script, nprocs=nprocs, cwd=tmp, log=str(log), engine=engine, timeout=3600)
    text = log.read_text()
    m = re.search(r"rest state (by fiber|gathered on every rank).* in (\S+) s, buffers of at most (\S+) MB "
                  r"per rank", text)
    rss = [float(v) for v in re.findall(r"Maximum resident set size: (\S+) Mbyte", text)]
    return {"path": m.group(1), "seconds": float(m.group(2)), "mb": float(m.group(3)),
            "rss": rss[1] - rss[0] if len(rss) == 2 else float("nan")}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--beads", type=float, nargs="+", default=[1e4, 1e6])
    ap.add_argument("--nprocs", type=int, nargs="+", default=[1, 2])
    ap.add_argument("--engine", choices=["pypi", "liggghts"], default="pypi")
    args = ap.parse_args()
    print("| beads | fibers | ranks | capture | buffers per rank (MB) | rank-0 peak RSS rise (MB) | time (s) |")
    print("|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmpdir:
        tmp = pathlib.Path(tmpdir)
        for nbeads in args.beads:
            data = tmp / f"fibers_{int(nbeads)}.data"
            nfib = write_fibers(data, int(nbeads), args.engine)
            for nprocs in args.nprocs:
                for gathered in (True, False):
                    r = measure(tmp, data, nprocs, gathered, args.engine)
                    print(f"| {nfib * BEADS_PER_FIBER} | {nfib} | {nprocs} | {r['path']} | {r['mb']:.3g} | "
                          f"{r['rss']:.3g} | {r['seconds']:.3g} |", flush=True)
            data.unlink()


if __name__ == "__main__":
    main()
