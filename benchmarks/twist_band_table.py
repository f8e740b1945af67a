"""How the twist-cycle count depends on the hysteresis band and its floor (docs/observables.md).

Reads the runs of a sweep folder (``vortexfiber sweep --realisations N``), follows each free end
once, and counts the cycles again for several bands: relative (a fraction of max |z|, with the
default floor of one fiber diameter) and absolute (``band_abs``). Prints a Markdown table of the
mean +- sd over the realisations per condition, and the count of realisation 0.

    python benchmarks/twist_band_table.py SWEEP_FOLDER
"""
from __future__ import annotations

import json
import pathlib
import sys

import numpy as np

from vortexfiber import analysis
from vortexfiber.materials import COTTON

D = COTTON.diameter                               # fiber diameter (m): the default floor
RELATIVE = (0.05, 0.10, 0.15, 0.20)               # fractions of max |z|, floor one diameter
ABSOLUTE = (20e-6, 0.1e-3, 0.25e-3, 0.55e-3, 1.0e-3)   # m: 1 diameter ... bore radius ... 1 mm


def count(t, z, band: float) -> int:
    up, down = analysis.zero_crossings(t, z, band)
    return max(0, len(down) - 1)


def main(folder: str) -> None:
    folder = pathlib.Path(folder)
    doc = json.loads((folder / "sweep.json").read_text())
    n = doc["realisations"]
    rows = {}
    for c in doc["runs"]:
        counts = []
        for k in range(n):
            run = folder / c if n == 1 else folder / c / f"r{k:02d}"
            u, info = analysis.load_scene(run)
            r = analysis.FreeEndMotion(u.atoms, end_id=info["fiber"]["free_end_id"]).run().results
            zmax = float(np.abs(r.z).max())
            row = [count(r.time, r.z, max(f * zmax, D)) for f in RELATIVE]
            row += [count(r.time, r.z, b) for b in ABSOLUTE]
            counts.append(row)
        rows[c] = np.array(counts, float)
    heads = [f"{f:.0%} of max abs z" for f in RELATIVE] + [f"{b * 1e3:g} mm" for b in ABSOLUTE]
    print("| condition | " + " | ".join(heads) + " |")
    print("|---|" + "---:|" * len(heads))
    for c, a in rows.items():
        sd = a.std(axis=0, ddof=1) if len(a) > 1 else np.zeros(a.shape[1])
        cells = [f"{m:.2f} +-{s:.2f} ({int(r0)})" for m, s, r0 in zip(a.mean(axis=0), sd, a[0])]
        print(f"| {c} (N = {len(a)}) | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main(sys.argv[1])
