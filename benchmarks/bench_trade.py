"""The speed/accuracy trade of the nozzle scene, measured on its observables (not a test;
docs/performance.md, "The speed/accuracy trade").

Every variant changes one knob of the reference scene (condition B, 105 rods, 0.8 x the stable
step, drag ``paper``, impulse walls, 0.2 mm field grid on the medium-mesh CFD field) and runs the
same ensemble (``--realisations`` N, the initial bow turned by k x 1e-5 deg) in the same session as
the reference, so the cost ratio is measured against a peer; the cost is the CPU time of the
LAMMPS runs (their logs' loop time x CPU use), which a loaded machine does not distort. For each observable the table gives
the shift of the ensemble mean in units of the reference ensemble's standard deviation, and whether
the Welch 95 % interval of the difference excludes 0 ("*"). A variant whose runs stop with an error
(a guard of fix beadrod, say) is listed with the error.

    PYTHONPATH=python python benchmarks/bench_trade.py --realisations 12 [--cfd-dir DIR] [--only NAME ...]
        [--keep DIR] [--plot trade.png]; --from-dir DIR tabulates a kept run again
"""
from __future__ import annotations

import argparse
import json
import math
import pathlib
import re
import statistics
import tempfile
import time

import numpy as np

from vortexfiber import stats
from vortexfiber.scene import NozzleScene
from vortexfiber.sweep import run_sweep

KEYS = (("twist_cycles", "cycles", 1.0), ("first_amplitude", "first amplitude", 1e3),
        ("mean_amplitude", "mean amplitude", 1e3), ("mean_wrap_angle", "wrap angle", 1.0),
        ("bore_entry", "bore entry", 1e3))


def variants(cfd_dir: pathlib.Path | None) -> dict[str, dict]:
    ref = NozzleScene()
    v = {
        "reference": {},
        "52 rods": {"rod_length": 2e-4},
        "210 rods": {"rod_length": 5e-5},
        "step 0.4 x stable": {"timestep": float(f"{0.4 * ref.stable_step:.3g}")},
        "step 1.6 x stable, dtcheck auto": {"timestep": float(f"{1.6 * ref.stable_step:.3g}"), "dtcheck": "auto",
                                            "strain_max": 0.2},
        "drag stokes": {"drag": "stokes"},
        "drag cotton": {"drag": "cotton"},
        "walls hertz": {"wall_model": "hertz"},
        "field grid 0.1 mm": {"field_spacing": 1e-4},
        "field grid 0.4 mm": {"field_spacing": 4e-4},
    }
    if cfd_dir is not None:
        for mesh in ("coarse", "fine"):
            f = cfd_dir / f"B-{mesh}" / "field.npz"
            if f.exists():
                v[f"CFD {mesh} mesh"] = {"field_source": str(f)}
    return v


def lammps_cpu_seconds(log: pathlib.Path) -> float:
    """CPU time of a LAMMPS run from its log: loop time x CPU use (robust to a loaded machine,
    where wall times of runs made at different moments are not comparable)."""
    text = log.read_text(errors="replace")
    loop = re.findall(r"Loop time of ([\d.eE+-]+) on", text)
    cpu = re.findall(r"([\d.]+)% CPU use", text)
    if not loop or not cpu:
        raise ValueError(f"{log}: no 'Loop time' / 'CPU use' line (the run did not finish)")
    return float(loop[-1]) * float(cpu[-1]) / 100.0


def run_variant(name: str, params: dict, n: int, jobs: int, duration: float | None, base: dict,
                tmp: pathlib.Path) -> dict:
    p = base | params
    if duration:
        p["duration"] = duration
    t = time.perf_counter()
    out = tmp / name.replace(" ", "_").replace(",", "")
    try:
        doc = run_sweep(out, "B", jobs=jobs, verbose=False, realisations=n, **p)
    except Exception as e:   # noqa: BLE001 - a variant that fails is a result of this table
        return {"error": str(e).strip().splitlines()[-1][:200], "wall_s": time.perf_counter() - t}
    runs = doc["runs"]["B"]
    return {"values": doc["observables"]["B"],
            "lammps_cpu_s": [lammps_cpu_seconds(f) for f in sorted(out.glob("B/r*/log.lammps"))],
            "complete": sum(bool(r["complete"]) for r in runs), "wall_s": time.perf_counter() - t}


def column(values: list[dict], key: str) -> list[float]:
    return [float(v[key]) for v in values if v.get(key) is not None and math.isfinite(float(v[key]))]


def table(res: dict[str, dict], n: int) -> str:
    ref = res["reference"]
    t_ref = statistics.mean(ref["lammps_cpu_s"])
    head = "| variant | LAMMPS CPU time (x reference) | " + " | ".join(label for _, label, _ in KEYS) + " |"
    lines = [head, "|---|---:|" + "---:|" * len(KEYS)]

    def spread(k: str, s: float) -> str:
        a = column(ref["values"], k)
        return f"{np.mean(a) * s:.3g} +- {np.std(a, ddof=1) * s:.2g}" if len(a) > 1 else f"({len(a)}/{n} defined)"

    lines.append(f"| reference: mean +- sd | 1.00 ({t_ref:.1f} s) | " + " | ".join(spread(k, s) for k, _, s in KEYS) + " |")
    for name, r in res.items():
        if name == "reference":
            continue
        if "error" in r:
            lines.append(f"| {name} | fails | {r['error']} |" + " |" * (len(KEYS) - 1))
            continue
        cells = []
        for k, _, _ in KEYS:
            a, b = column(r["values"], k), column(ref["values"], k)
            if len(a) < 2 or len(b) < 2:
                cells.append(f"({len(a)}/{n} defined)")
                continue
            sd = float(np.std(b, ddof=1))
            c = stats.compare(a, b)
            shift = c["difference"] / sd if sd > 0 else (0.0 if c["difference"] == 0 else math.inf)
            cells.append(f"{shift:+.2f}{'*' if c['separated'] else ''}")
        cost = statistics.mean(r["lammps_cpu_s"]) / t_ref
        lines.append(f"| {name} | {cost:.2f} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def collect(folder: pathlib.Path, names: list[str]) -> dict[str, dict]:
    """The results of variants already run in ``folder`` (one sub-folder per variant, as this
    script writes them with ``--keep``), to tabulate again without running."""
    res = {}
    for name in names:
        out = folder / name.replace(" ", "_").replace(",", "")
        if not (out / "sweep.json").exists():
            continue
        doc = json.loads((out / "sweep.json").read_text())
        res[name] = {"values": doc["observables"]["B"],
                     "lammps_cpu_s": [lammps_cpu_seconds(f) for f in sorted(out.glob("B/r*/log.lammps"))],
                     "complete": sum(bool(r["complete"]) for r in doc["runs"]["B"])}
    return res


def picture(res: dict[str, dict], path: pathlib.Path) -> None:
    """Cost against the shift of each observable (reference standard deviations), one marker per
    variant and observable."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    ref = res["reference"]
    t_ref = statistics.mean(ref["lammps_cpu_s"])
    fig, ax = plt.subplots(figsize=(7.5, 4.5))
    marks = "osD^v"
    for j, (name, r) in enumerate((k, v) for k, v in res.items() if k != "reference" and "error" not in v):
        cost = statistics.mean(r["lammps_cpu_s"]) / t_ref
        for (key, label, _), m in zip(KEYS, marks):
            a, b = column(r["values"], key), column(ref["values"], key)
            if len(a) < 2 or len(b) < 2 or np.std(b, ddof=1) == 0:
                continue
            ax.scatter(cost, abs(np.mean(a) - np.mean(b)) / np.std(b, ddof=1), marker=m, color=f"C{j % 10}",
                       label=label if j == 0 else None)
        ax.annotate(name, (cost, 0), textcoords="offset points", xytext=(3, -12), fontsize=6, rotation=-30,
                    color=f"C{j % 10}")
    ax.axhline(1.0, color="k", lw=0.6, ls="--")
    ax.set_xscale("log")
    ax.set_xlabel("LAMMPS CPU time (x reference)")
    ax.set_ylabel("|shift of the ensemble mean| (reference sd)")
    ax.set_title("Speed/accuracy trade, condition B (marker: observable; dashed: one sd)", fontsize=9)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--realisations", type=int, default=12)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--duration", type=float, default=None, help="simulated time (s); default the scene's")
    ap.add_argument("--field", default="cfd", help="cfd (the shipped field of B) or surrogate")
    ap.add_argument("--cfd-dir", type=pathlib.Path, default=None,
                    help="folder with B-coarse/ and B-fine/ of 'vortexfiber cfd' (adds the CFD mesh variants)")
    ap.add_argument("--only", nargs="*", default=None, help="variants to run besides the reference")
    ap.add_argument("--json", type=pathlib.Path, default=None, help="write the raw results here")
    ap.add_argument("--keep", type=pathlib.Path, default=None,
                    help="run the variants in this folder (kept) instead of a temporary one")
    ap.add_argument("--from-dir", type=pathlib.Path, default=None,
                    help="do not run: tabulate the variants found in this folder (made with --keep)")
    ap.add_argument("--plot", type=pathlib.Path, default=None, help="write the cost/shift picture (PNG) here")
    args = ap.parse_args()
    vs = variants(args.cfd_dir)
    if args.only:
        unknown = set(args.only) - set(vs)
        if unknown:
            raise SystemExit(f"unknown variants {sorted(unknown)}; known: {list(vs)}")
        vs = {k: v for k, v in vs.items() if k == "reference" or k in args.only}
    base = {"field_source": args.field}
    if args.from_dir:
        res = collect(args.from_dir, list(vs))
    else:
        res = {}
        with tempfile.TemporaryDirectory() as tmp:
            where = args.keep or pathlib.Path(tmp)
            where.mkdir(parents=True, exist_ok=True)
            for name, params in vs.items():
                res[name] = run_variant(name, params, args.realisations, args.jobs, args.duration, base, where)
                r = res[name]
                what = f"error: {r['error']}" if "error" in r else f"{r['complete']}/{args.realisations} complete"
                print(f"{name}: {what} in {r['wall_s']:.0f} s", flush=True)
    if args.json:
        args.json.write_text(json.dumps(res, indent=1, default=float) + "\n")
    print(f"\n{args.realisations} realisations per variant, condition B, field {args.field}; shift of the ensemble "
          "mean in reference standard deviations (* : Welch 95 % interval of the difference excludes 0)\n")
    print(table(res, args.realisations))
    if args.plot:
        picture(res, args.plot)


if __name__ == "__main__":
    main()
