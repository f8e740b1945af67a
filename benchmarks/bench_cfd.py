"""Cost and mesh independence of the nozzle CFD (not a test; docs/cfd.md, docs/performance.md).

1. ``--study DIR...``: the table of finished ``vortexfiber cfd`` folders (cells, iterations, time,
   memory, characteristic speed, area-weighted mean speed on the cross-sections y = +0.5 ... -3.5 mm
   (seed Fig. 10) and the deviation of each mesh from the finest one given); with ``--on-mesh``
   the sections are averaged on each CFD mesh itself (computed from ``case/VTK`` for folders
   exported before that existed); then the walls' y+ of the folders that have it.
2. ``--conditions DIR...``: one row per condition (geometry, cost, characteristic speeds, suction,
   counterflow, Mach number).
   With ``--windows`` (folders continued with ``cfd --more``): the sections per averaging window,
   their change from window to window, and the gap between the first and the last folder per
   window and for the mean of the windows, with a 95 % interval from the section monitors.
   With ``--radial`` the sections are split into rings of 0.2 mm about the axis, to show where
   two meshes differ: per ring the mean speed of each folder and its share of the section's gap
   between the first and the last folder (0.1 mm field grid).
3. ``--drag-cost``: the cost of fix cfd/drag in the nozzle scene (condition B, first ``--steps``
   steps) on the shipped CFD grid against the surrogate grid, alternating, in one process.

    PYTHONPATH=python python benchmarks/bench_cfd.py --study cfd-B-coarse cfd-B-medium cfd-B-fine
    PYTHONPATH=python python benchmarks/bench_cfd.py --on-mesh --study cfd-B-coarse cfd-B-medium cfd-B-fine
    PYTHONPATH=python python benchmarks/bench_cfd.py --radial --study cfd-B-fine cfd-B-extrafine
    PYTHONPATH=python python benchmarks/bench_cfd.py --windows --study cfd-B-fine cfd-B-extrafine
    PYTHONPATH=python python benchmarks/bench_cfd.py --drag-cost --steps 3000
    PYTHONPATH=python python benchmarks/bench_cfd.py --conditions cfd/cfd-A cfd/cfd-B ... cfd/cfd-G
"""
from __future__ import annotations

import argparse
import json
import re
import statistics
import tempfile
import time
from pathlib import Path

import numpy as np

from vortexfiber import cfd, scene


def peak_memory_mb(case: Path) -> float | None:
    """Largest 'peak' memory reported by OpenFOAM's applications in the case logs (per rank, MB)."""
    peaks = []
    for log in case.glob("log.*"):
        peaks += [float(v) / 1024 for v in re.findall(r"(\d+) kB \(peak\)", log.read_text(errors="replace"))]
    return max(peaks) if peaks else None


def mesh_sections(d: str) -> dict:
    """The cross-sections on the mesh of a finished folder: from its summary, or computed from its
    case/VTK (exports made before vortexfiber.cfd computed them) and stored in the summary."""
    p = Path(d) / "summary.json"
    s = json.loads(p.read_text())
    if not s.get("mesh_section_speeds_m_s"):
        from vortexfiber.cfd import export

        vtus = sorted((Path(d) / "case" / "VTK").glob("*/internal.vtu"))
        if not vtus:
            raise SystemExit(f"{d}: no case/VTK/*/internal.vtu to compute the mesh sections from")
        s["mesh_section_speeds_m_s"] = cfd.mesh_section_speeds(export.read_source(vtus[-1]))
        p.write_text(json.dumps(s, indent=1, default=float) + "\n")
    return {str(float(k)): v for k, v in s["mesh_section_speeds_m_s"].items()}


def study(dirs: list[str], on_mesh: bool = False) -> None:
    """The mesh study's table; on_mesh: the sections averaged on the CFD meshes themselves
    (cfd.mesh_section_speeds) instead of the 0.1 mm field grid."""
    rows = []
    for d in dirs:
        s = json.loads((Path(d) / "summary.json").read_text())
        sec = mesh_sections(d) if on_mesh else {str(float(k)): v for k, v in s["section_speeds_m_s"].items()}
        rows.append((d, s, sec))
    ref = rows[-1][2]
    print(f"cross-sections {'on the CFD mesh' if on_mesh else 'on the 0.1 mm field grid'}")
    print("| run | mesh | cells | iterations | s/iteration | solve (min) | mesh (s) | export (s) | peak MB/rank | "
          "tip speed (m/s) | on the grid | " + " | ".join(f"y {float(y):+.1f}" for y in ref) + " | max dev. from last |")
    print("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|" + "---:|" * len(ref) + "---:|")
    for d, s, sec in rows:
        dev = max(abs(sec[y] - ref[y]) / ref[y] for y in ref)
        mem = peak_memory_mb(Path(d) / "case")
        print(f"| {Path(d).name} | {s['mesh']} | {s['mesh_info']['cells']} | {s['solve']['iterations']} | "
              f"{s['solve']['seconds_per_iteration']:.2f} | {s['solve']['seconds'] / 60:.1f} | "
              f"{s['mesh_info']['seconds']:.0f} | {sum(s['export']['seconds'].values()):.0f} | "
              f"{'-' if mem is None else f'{mem:.0f}'} | {s['characteristic_speed_m_s']['monitor_tip_zone']:.1f} | "
              f"{s['characteristic_speed_m_s']['grid_tip_zone']:.1f} | "
              + " | ".join(f"{sec[y]:.1f}" for y in ref) + f" | {dev:.1%} |")
    with_y_plus = [(d, s) for d, s, _ in rows if s.get("wall_y_plus")]
    if with_y_plus:
        print("\nwall y+ at the last iteration (the wall function's own; area-weighted 5/50/95 % quantiles, and the "
              "share of the area below 11.53, where the standard wall function turns laminar)")
        print("| run | wall function | housing y+ | housing below 11.53 | spindle y+ | spindle below 11.53 |")
        print("|---|---|---|---:|---|---:|")
        for d, s in with_y_plus:
            h, sp = s["wall_y_plus"]["housing"], s["wall_y_plus"]["spindle"]
            print(f"| {Path(d).name} | {s.get('wall_function', 'standard')} | "
                  f"{h['p05']:.1f} / {h['p50']:.1f} / {h['p95']:.1f} | {h['area_below_11.53']:.0%} | "
                  f"{sp['p05']:.1f} / {sp['p50']:.1f} / {sp['p95']:.1f} | {sp['area_below_11.53']:.0%} |")


def _windows(d: str) -> list[dict]:
    """The averaging windows of a folder (``window-<n>/`` of ``cfd --more``, then the current one):
    iterations averaged, sections on the mesh, monitored sections with their intervals (or None)."""
    out = []
    for p in [*sorted(Path(d).glob("window-*/summary.json"), key=lambda q: int(q.parent.name[7:])),
              Path(d) / "summary.json"]:
        s = json.loads(p.read_text())
        sol = s["solve"]
        out.append({"from": sol["averaged_from"], "to": sol["iterations"],
                    "mesh": {float(k): v for k, v in s["mesh_section_speeds_m_s"].items()},
                    "monitored": ({float(k): v for k, v in sol["section_speeds_monitored_m_s"].items()}
                                  if sol.get("section_speeds_monitored_m_s") else None)})
    return out


def windows(dirs: list[str]) -> None:
    """Per folder and averaging window the sections on the mesh (|U mean|) and, where monitored,
    the 95 % interval of a window's section mean (batch means of the monitored |U|); then the gap
    between the first and the last folder per window and for the average over all windows, with
    its interval from the monitored half-widths (windows taken as independent)."""
    ys = list(cfd.SECTIONS_MM)
    runs = {Path(d).name: _windows(d) for d in dirs}
    print("| run | window | iterations averaged | " + " | ".join(f"y {y:+.1f}" for y in ys) + " |")
    print("|---|---:|---|" + "---:|" * len(ys))
    for name, ws in runs.items():
        for k, w in enumerate(ws, 1):
            cells = [f"{w['mesh'][y]:.1f}" + (f" +- {w['monitored'][y]['half_width_95']:.1f}" if w["monitored"] else "")
                     for y in ys]
            print(f"| {name} | {k} | {w['from']:.0f}-{w['to']:.0f} | " + " | ".join(cells) + " |")
        if len(ws) > 1:
            a, b = ws[-2]["mesh"], ws[-1]["mesh"]
            print(f"| {name} | change {len(ws) - 1} -> {len(ws)} | | "
                  + " | ".join(f"{(b[y] - a[y]) / b[y]:+.1%}" for y in ys) + " |")
    (na, wa), (nb, wb) = list(runs.items())[0], list(runs.items())[-1]

    def mean_hw(ws, y):
        """The windows' section means weighted by their lengths, and the half-width of that
        average over all their iterations: a monitored window's scaled by sqrt(its length / all)."""
        n = np.array([w["to"] - w["from"] for w in ws], float)
        m = float(np.dot(n, [w["mesh"][y] for w in ws]) / n.sum())
        mon = [(w["monitored"][y]["half_width_95"], w["to"] - w["from"]) for w in ws if w["monitored"]]
        hw = np.mean([h * np.sqrt(L / n.sum()) for h, L in mon]) if mon else np.nan
        return m, hw

    print(f"\ngap {na} - {nb} in % of {nb} (95 % interval from the monitored half-widths)")
    print("| windows | " + " | ".join(f"y {y:+.1f}" for y in ys) + " |")
    print("|---|" + "---:|" * len(ys))
    for k in range(min(len(wa), len(wb))):
        row = []
        for y in ys:
            va, vb = wa[k]["mesh"][y], wb[k]["mesh"][y]
            hws = [w[k]["monitored"][y]["half_width_95"] for w in (wa, wb) if w[k]["monitored"]]
            hw = np.sqrt(sum(h * h for h in hws)) if len(hws) == 2 else np.nan
            row.append(f"{(va - vb) / vb:+.1%}" + ("" if np.isnan(hw) else f" +- {hw / vb:.1%}"))
        print(f"| window {k + 1} of each | " + " | ".join(row) + " |")
    row = []
    for y in ys:
        (ma, ha), (mb, hb) = mean_hw(wa, y), mean_hw(wb, y)
        hw = np.hypot(ha, hb)
        row.append(f"{(ma - mb) / mb:+.1%}" + ("" if np.isnan(hw) else f" +- {hw / mb:.1%}"))
    print(f"| all {len(wa)} and {len(wb)} windows, by length | " + " | ".join(row) + " |")


def radial(dirs: list[str], ring_mm: float = 0.2) -> None:
    """Per cross-section, the mean speed in rings about the axis for each folder's field grid, and
    each ring's share of the gap between the first and the last folder's section means (in % of
    the last's): the shares of a section add up to its gap. The meshes' walls differ a little,
    so the rings' point counts may too (given per folder)."""
    from vortexfiber.cfd.export import load_compact
    grids = [load_compact(Path(d) / "field.npz") for d in dirs]
    names = [Path(d).name for d in dirs]
    for y in cfd.SECTIONS_MM:
        rows, means = [], []
        for g in grids:
            ax = g.axes()
            j = int(np.argmin(np.abs(ax[1] - y * 1e-3)))
            xx, zz = np.meshgrid(ax[0], ax[2], indexing="ij")
            ring = (np.hypot(xx, zz) * 1e3 / ring_mm).astype(int)
            m = g.mask[:, j, :] > 0.5
            sp = np.linalg.norm(g.velocity[:, j, :], axis=-1)
            rows.append((ring[m], sp[m]))
            means.append(float(sp[m].mean()))
        print(f"\ny = {y:+.1f} mm: section means " + ", ".join(f"{a} {m:.1f}" for a, m in zip(names, means))
              + f" m/s; gap {names[0]} - {names[-1]}: {(means[0] - means[-1]) / means[-1]:+.1%}")
        print("| ring r (mm) | points | " + " | ".join(f"{a} (m/s)" for a in names) + " | share of the gap |")
        print("|---|---:|" + "---:|" * len(names) + "---:|")
        for k in np.unique(np.concatenate([r for r, _ in rows])):
            sums = [float(sp[r == k].sum()) for r, sp in rows]
            pts = [int((r == k).sum()) for r, _ in rows]
            v = [sm / p if p else float("nan") for sm, p in zip(sums, pts)]
            # the ring's part of each section mean; their differences add up to the gap
            share = (sums[0] / len(rows[0][0]) - sums[-1] / len(rows[-1][0])) / means[-1]
            print(f"| {k * ring_mm:.1f}-{(k + 1) * ring_mm:.1f} | {' / '.join(map(str, pts))} | "
                  + " | ".join(f"{a:.1f}" for a in v) + f" | {share:+.1%} |")


def conditions(dirs: list[str]) -> None:
    """One row per finished condition folder: geometry, cost and the flow numbers (docs/cfd.md)."""
    print("| condition | H, D, theta | mesh | cells | iterations | s/iteration | tip speed: mean of abs(U) (m/s) | "
          "abs(mean U) on the grid (m/s) | fiber inlet suction (% of jets) | axis u_y 0.1 mm above the tip (m/s) | "
          "Ma > 0.3 (% of fluid) |")
    print("|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|")
    for d in dirs:
        s = json.loads((Path(d) / "summary.json").read_text())
        nz = json.loads((Path(d) / "case" / "vortexfiber-case.json").read_text())["nozzle"]
        f, cs = s["flow"], s["characteristic_speed_m_s"]
        uy = f["axis_uy_m_s"][f"{-nz['H'] + 0.1:+.2f}"]
        print(f"| {s['condition']} | {nz['H']}, {nz['D']}, {nz['theta']} | {s['mesh']} | {s['mesh_info']['cells']} | "
              f"{s['solve']['iterations']} | {s['solve']['seconds_per_iteration']:.2f} | {cs['monitor_tip_zone']:.1f} | "
              f"{cs['grid_tip_zone']:.1f} | {100 * f['fiber_inlet_flow_fraction_of_jets']:.1f} | {uy:+.1f} | "
              f"{100 * s['mach']['fluid_volume_fraction_above_0.3']:.1f} |")


def loop_time(files: scene.SceneFiles, steps: int) -> float:
    from vortexfiber import run

    lmp = run.lammps_with_plugin()
    try:
        for k, v in files.variables().items():
            lmp.command(f"variable {k} index {v}")
        lmp.command("variable nsteps index 0")
        lmp.file(str(files.input))
        lmp.command("unfix traj")
        lmp.command("thermo_style custom step")
        lmp.command(f"thermo {steps}")
        t = time.perf_counter()
        lmp.command(f"run {steps}")
        return time.perf_counter() - t
    finally:
        lmp.close()


def drag_cost(steps: int, rounds: int) -> None:
    with tempfile.TemporaryDirectory() as tmp:
        t = time.perf_counter()
        cf = scene.write(Path(tmp) / "cfd", scene.NozzleScene(field_source="cfd"))
        t_cfd = time.perf_counter() - t
        t = time.perf_counter()
        sf = scene.write(Path(tmp) / "sur", scene.NozzleScene(field_source="surrogate"))
        t_sur = time.perf_counter() - t
        times = {"cfd": [], "surrogate": []}
        for _ in range(rounds):
            times["cfd"].append(loop_time(cf, steps))
            times["surrogate"].append(loop_time(sf, steps))
        print(f"| field (condition B, 0.2 mm grid) | grid | scene write (s) | {steps} steps, median of {rounds} (s) "
              f"| us/step |\n|---|---|---:|---:|---:|")
        for name, f, tw in (("CFD (shipped)", cf, t_cfd), ("surrogate", sf, t_sur)):
            info = f.scene_info()["field"]
            med = statistics.median(times["cfd" if f is cf else "surrogate"])
            print(f"| {name} | {'x'.join(map(str, info['shape']))} | {tw:.1f} | {med:.3f} | {med / steps * 1e6:.1f} |")
        r = [a / b for a, b in zip(times["cfd"], times["surrogate"])]
        print(f"\nratio CFD / surrogate per round: {', '.join(f'{v:.2f}' for v in r)} (median "
              f"{statistics.median(r):.2f})")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--study", nargs="+", default=None)
    ap.add_argument("--on-mesh", action="store_true",
                    help="with --study: the cross-sections averaged on the CFD meshes, not on the field grid")
    ap.add_argument("--radial", action="store_true",
                    help="with --study: the sections in rings about the axis (where the meshes differ)")
    ap.add_argument("--windows", action="store_true",
                    help="with --study: per averaging window (cfd --more) and the gap between the first and "
                         "the last folder with its interval")
    ap.add_argument("--conditions", nargs="+", default=None, help="finished cfd folders, one row each")
    ap.add_argument("--drag-cost", action="store_true")
    ap.add_argument("--steps", type=int, default=3000)
    ap.add_argument("--rounds", type=int, default=3)
    args = ap.parse_args()
    if args.study and args.radial:
        radial(args.study)
    elif args.study and args.windows:
        windows(args.study)
    elif args.study:
        study(args.study, args.on_mesh)
    if args.conditions:
        conditions(args.conditions)
    if args.drag_cost:
        drag_cost(args.steps, args.rounds)


if __name__ == "__main__":
    main()
