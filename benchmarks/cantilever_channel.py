"""Lawryshyn cantilever in laminar channel flow (seed section 3.1.2, Table 2).

Prints the free-end deflection for 20, 30, 40, 50, 60 rods next to the seed's Table 2 and the
analytic 24.8 um, running input_scripts/in.cantilever_channel once per rod count (the case of
tests/channel_cantilever.py).

    python benchmarks/cantilever_channel.py [--rods 20 30 40 50 60] [--np 1]
"""
from __future__ import annotations

import argparse
import pathlib
import sys
import tempfile

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "tests"))
from channel_cantilever import analytic_deflection, deflection  # noqa: E402  (the case of the tests)

SEED_TABLE2 = {20: 29.4, 30: 25.8, 40: 25.6, 50: 24.4, 60: 25.1}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--rods", type=int, nargs="+", default=[20, 30, 40, 50, 60])
    ap.add_argument("--np", type=int, default=1)
    a = ap.parse_args(argv)
    w = analytic_deflection()
    print(f"Lawryshyn cantilever, analytic deflection (seed eq. 37): {w * 1e6:.2f} um")
    print("| rods | rod length (um) | this code (um) | error | seed Table 2 (um) | seed error |")
    print("|---:|---:|---:|---:|---:|---:|")
    with tempfile.TemporaryDirectory() as tmp:
        for n in a.rods:
            r = deflection(n, pathlib.Path(tmp), a.np)
            seed = SEED_TABLE2.get(n)
            seed_s = f"{seed:.1f} | {100 * (seed - 24.8) / 24.8:+.1f} %" if seed else "- | -"
            print(f"| {n} | {r['rod_length'] * 1e6:.1f} | {r['deflection'] * 1e6:.3f} | "
                  f"{100 * (r['deflection'] - w) / w:+.3f} % | {seed_s} |", flush=True)
        print("\nother drag laws at 50 rods (the analytic solution assumes f_n = 4 pi mu u / ln(L/D)):")
        for law in ("stokes/rft", "cotton", "paper"):
            r = deflection(50, pathlib.Path(tmp), a.np, drag=law)
            print(f"| {law} | {r['deflection'] * 1e6:.3f} um | {100 * (r['deflection'] - w) / w:+.2f} % |", flush=True)
        r14 = deflection(50, pathlib.Path(tmp), a.np, periods=14.0)
        r20 = deflection(50, pathlib.Path(tmp), a.np, periods=20.0)
        print(f"\ntransient: 50 rods after 14/omega_1 {r14['deflection'] * 1e6:.4f} um, after 20/omega_1 "
              f"{r20['deflection'] * 1e6:.4f} um (relative change {abs(r20['deflection'] / r14['deflection'] - 1):.1e})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
