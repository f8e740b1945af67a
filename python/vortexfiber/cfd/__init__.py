"""The nozzle's steady flow computed with OpenFOAM (docs/cfd.md).

``python -m vortexfiber cfd --condition B --mesh medium --np 2 --out DIR`` (or :func:`run`):
writes the case (:mod:`.case`), meshes and solves it (:mod:`.pipeline`, resumable), exports the
field grid of ``fix cfd/drag`` (:mod:`.export`), and writes a summary and two figures.
:func:`shipped_field` is condition B's field that comes with the package (no OpenFOAM needed).
"""
from __future__ import annotations

import json
import math
import pathlib
import time
from dataclasses import asdict

import numpy as np

from .. import geometry
from .case import (DEFAULT_JET_SPEED, MESH_LEVELS, SECTIONS_MM, CaseSettings, CFDError, write_case)
from .foam import INSTALL_HINT, OpenFOAMMissing

DATA = pathlib.Path(__file__).resolve().parent / "data"

__all__ = ["DEFAULT_JET_SPEED", "run", "shipped_field", "shipped_path", "CFDError", "OpenFOAMMissing", "INSTALL_HINT", "CaseSettings",
           "write_case", "section_speeds", "mesh_section_speeds", "characteristic_speed"]


def shipped_path(condition: str = "B") -> pathlib.Path:
    return DATA / f"field_{condition}.npz"


def shipped_field(condition: str = "B", spacing: float = 2e-4):
    """The packaged CFD field grid of a condition (only B is shipped), at 0.1 mm or a multiple."""
    p = shipped_path(condition)
    if not p.exists():
        have = ", ".join(sorted(q.stem[6:] for q in DATA.glob("field_*.npz"))) or "none"
        raise FileNotFoundError(f"no shipped CFD field for condition {condition} (shipped: {have}); make it with "
                                f"'python -m vortexfiber cfd --condition {condition} --out DIR' (needs OpenFOAM)")
    return load_from(p, spacing)


def load_from(path: str | pathlib.Path, spacing: float = 2e-4):
    from .export import load_compact

    g = load_compact(path)
    stride = spacing / g.spacing[0]
    if abs(stride - round(stride)) > 1e-6 or round(stride) < 1:
        raise ValueError(f"the CFD field {path} has {g.spacing[0] * 1e3:.3g} mm spacing; the field spacing must be a "
                         f"whole multiple of it, got {spacing * 1e3:.3g} mm")
    return load_compact(path, int(round(stride))) if round(stride) > 1 else g


def section_speeds(g, ys_mm=SECTIONS_MM) -> dict[float, float]:
    """Area-weighted mean speed (m/s) of the fluid on the cross-sections y (mm) of the grid."""
    out = {}
    ax = g.axes()[1]
    sp = np.linalg.norm(g.velocity, axis=-1)
    for y in ys_mm:
        j = int(np.argmin(np.abs(ax - y * 1e-3)))
        if abs(ax[j] - y * 1e-3) > 0.51 * g.spacing[1]:
            raise ValueError(f"section y = {y} mm outside the grid")
        m = g.mask[:, j, :] > 0.5
        out[float(y)] = float(sp[:, j, :][m].mean())
    return out


def section_areas(points: np.ndarray, tets: np.ndarray, y: float) -> np.ndarray:
    """The area (m^2) of the cut of each tetrahedron by the plane y (0 for the tetrahedra it
    misses): a triangle where one vertex lies on one side, a quadrilateral where two do. A vertex
    exactly on the plane counts as above it."""
    d = points[tets][:, :, 1] - y                                  # (K, 4) signed heights
    below = d < 0.0
    nb = below.sum(axis=1)
    area = np.zeros(len(tets))
    order = np.argsort(d, axis=1, kind="stable")                   # lowest vertex first
    v = np.take_along_axis(points[tets], order[:, :, None], axis=1)
    h = np.take_along_axis(d, order, axis=1)

    def cut(a, b):                                                 # the plane's point on edge a-b
        t = (h[sel, a] / (h[sel, a] - h[sel, b]))[:, None]
        return v[sel, a] + t * (v[sel, b] - v[sel, a])

    for k in (1, 3):                                               # a triangle
        sel = nb == k
        if not sel.any():
            continue
        apex, others = (0, (1, 2, 3)) if k == 1 else (3, (0, 1, 2))
        p0, p1, p2 = (cut(apex, o) for o in others)
        area[sel] = 0.5 * np.linalg.norm(np.cross(p1 - p0, p2 - p0), axis=1)
    sel = nb == 2                                                  # a quadrilateral: 0, 1 below
    if sel.any():
        q0, q1, q2, q3 = cut(0, 2), cut(0, 3), cut(1, 3), cut(1, 2)   # in order around it
        area[sel] = 0.5 * np.linalg.norm(np.cross(q2 - q0, q3 - q1), axis=1)
    return area


def mesh_section_speeds(src, ys_mm=SECTIONS_MM) -> dict[float, float]:
    """Area-weighted mean speed (m/s) on the cross-sections y (mm) of the CFD mesh itself: each
    cell's own value (the solver's cell-centred solution) weighted by the area the plane cuts from
    it, the surface average of the seed's mesh study. A section on a layer of cell faces is the
    mean of its two sides (the plane moved by 1e-4 of the smallest cell height either way)."""
    if src.tets is None or not src.cell_values:
        raise ValueError(f"{src.name}: mesh_section_speeds needs the mesh's cells and cell values")
    pts, tets = src.points, src.tets
    sp = np.linalg.norm(src.cell_values["velocity"], axis=1)
    ty = pts[tets][:, :, 1]
    lo, hi = ty.min(axis=1), ty.max(axis=1)
    out = {}
    for y in ys_mm:
        y0 = y * 1e-3
        near = (lo <= y0 + 1e-9) & (hi >= y0 - 1e-9)
        if not near.any():
            raise ValueError(f"section y = {y} mm misses the mesh {src.name}")
        eps = 1e-4 * float(np.min((hi - lo)[near][(hi - lo)[near] > 0]))
        means = []
        for yy in (y0 - eps, y0 + eps):
            a = section_areas(pts, tets[near], yy)
            if a.sum() <= 0.0:
                raise ValueError(f"section y = {y} mm cuts no cell of the mesh {src.name}")
            means.append(float((a * sp[near]).sum() / a.sum()))
        out[float(y)] = 0.5 * (means[0] + means[1])
    return out


def characteristic_speed(g, nozzle: geometry.Nozzle) -> float:
    """Volume mean speed (m/s) of the fluid within 1 mm above the spindle inlet face."""
    y = g.axes()[1]
    sel = (y >= -nozzle.H * 1e-3 - 1e-9) & (y <= (-nozzle.H + 1.0) * 1e-3 + 1e-9)
    sp = np.linalg.norm(g.velocity[:, sel], axis=-1)
    m = g.mask[:, sel] > 0.5
    return float(sp[m].mean())


def flow_checks(g, nozzle: geometry.Nozzle, flux: dict) -> dict:
    """The seed's flow statements on a field: counterflow on the axis above the spindle inlet,
    swirl sense (sign of the mean angular momentum about +y in the chamber), suction at the inlet."""
    ax = g.axes()
    i0, k0 = int(np.argmin(np.abs(ax[0]))), int(np.argmin(np.abs(ax[2])))

    def uy(y_mm):
        return float(g.velocity[i0, int(np.argmin(np.abs(ax[1] - y_mm * 1e-3))), k0, 1])

    p = g.points()
    ch = (g.mask > 0.5) & (p[..., 1] > -nozzle.H * 1e-3) & (p[..., 1] < nozzle.chamber_top * 1e-3)
    lz = p[..., 2] * g.velocity[..., 0] - p[..., 0] * g.velocity[..., 2]   # (r x u)_y
    from ..scene import swirl_sense

    return {"axis_uy_m_s": {f"{y:+.2f}": uy(y) for y in (-nozzle.H - 0.5, -nozzle.H + 0.1, -nozzle.H + 0.25,
                                                           -nozzle.H + 0.55, 0.0, 0.5, 2.0)},
            "counterflow_above_spindle_inlet": uy(-nozzle.H + 0.1) > 0,
            "swirl_sense_about_plus_y": float(np.sign(lz[ch].mean())), "jets_swirl_sense": swirl_sense(nozzle),
            "fiber_inlet_sucks": flux.get("inlet", 0.0) < 0,
            "fiber_inlet_flow_fraction_of_jets": -flux.get("inlet", 0.0) / -flux.get("jet_inlet", -1.0)}


def mach(g, temperature: float = 293.0) -> dict:
    """Mach number of the incompressible field (air at 293 K) and where it exceeds 0.3."""
    c = math.sqrt(1.4 * 287.0 * temperature)
    sp = np.linalg.norm(g.velocity, axis=-1)
    m = g.mask > 0.5
    ma = sp / c
    p = g.points()
    hi = m & (ma > 0.3)
    vol = g.spacing.prod()
    r = np.hypot(p[..., 0], p[..., 2])
    return {"max": float(ma[m].max()), "fluid_volume_fraction_above_0.3": float(hi.sum() / m.sum()),
            "volume_above_0.3_mm3": float(hi.sum() * vol * 1e9),
            "where_above_0.3": {"y_mm": [float(p[..., 1][hi].min() * 1e3), float(p[..., 1][hi].max() * 1e3)]
                                if hi.any() else None,
                                "r_mm": [float(r[hi].min() * 1e3), float(r[hi].max() * 1e3)] if hi.any() else None}}


def run(condition: str = "B", mesh: str = "medium", nprocs: int = 2, out: str | pathlib.Path = "cfd-B",
        jet_speed: float = DEFAULT_JET_SPEED, iterations: int | None = None, spacing: float = 1e-4,
        nozzle: geometry.Nozzle | None = None, say=print, progress=None, extensions: int = 2,
        require_converged: bool = True, initial_from: str | pathlib.Path | None = None,
        average_last: int | None = None, jet_exit_level: int = 3, wall_band_level: int = 3,
        more: int | None = None, wall_function: str = "standard") -> dict:
    """Mesh, solve and export one condition in ``out`` (resumable: run again after an interruption).
    Writes ``out/field.npz`` (compact grid), ``out/summary.json``, ``summary.txt`` and the figures.
    ``average_last``: iterations averaged into the exported mean field (default per mesh).
    ``initial_from``: a finished ``cfd`` folder of the same nozzle on another mesh whose solution
    is mapped onto this mesh as the start (the solve then needs fewer iterations).
    ``jet_exit_level``: 4 or 5 refines the jets' exits beyond the mesh level (CaseSettings).
    ``wall_band_level``: the level of a band along the chamber and cone walls (default 3, as the
    shipped field; 4 finer; 0: none, the earlier mesh family).
    ``wall_function``: the wall law for nut, ``standard`` or ``spalding`` (CaseSettings).
    ``more``: continue the finished case in ``out`` by that many iterations in a new averaging
    window (:func:`pipeline.new_window`; the previous window's results move to ``out/window-<n>``);
    a window left unfinished by an interruption is resumed instead.
    ``progress``: the solver's progress line (:mod:`vortexfiber.progress`; default: on a terminal)."""
    from . import export, figures, foam, pipeline

    foam.project_dir()       # OpenFOAM present? (raises OpenFOAMMissing with the install line)
    out = pathlib.Path(out)
    nozzle = nozzle or geometry.condition(condition)
    case = out / "case"
    meta_p = case / "vortexfiber-case.json"
    s = CaseSettings(mesh=mesh, jet_speed=jet_speed, iterations=iterations, nprocs=nprocs, average_last=average_last,
                     jet_exit_level=jet_exit_level, wall_band_level=wall_band_level, wall_function=wall_function)
    if meta_p.exists():
        old = json.loads(meta_p.read_text())
        same = (old["nozzle"] == asdict(nozzle) and old["settings"]["mesh"] == mesh
                and old["settings"]["jet_speed"] == jet_speed and old["settings"]["nprocs"] == nprocs
                and old["settings"].get("jet_exit_level", 3) == jet_exit_level
                and old["settings"].get("wall_band_level", 0) == wall_band_level
                and old["settings"].get("wall_function", "standard") == wall_function)
        if not same:
            raise CFDError(f"{case} holds a different case (condition, mesh, jet speed, jet exit level, wall band "
                           f"level, wall function or ranks); "
                           f"choose another --out or delete it")
        if more is not None and (case / ".done-export").exists() and (out / "summary.json").exists():
            pipeline.new_window(out, more, say)
        else:
            say(f"cfd: resuming the case in {case}")
    elif more is not None:
        raise CFDError(f"--more: {case} holds no case to continue; run it first without --more")
    else:
        write_case(nozzle, case, s, condition)
    t0 = time.perf_counter()
    m = pipeline.mesh(case, nprocs, say)
    sol = pipeline.solve(case, nprocs, say, progress, extensions, initial_from=initial_from)
    field_p = out / "field.npz"
    if not field_p.exists() or not (case / ".done-export").exists():
        g, ex = export.export(case, nozzle, nprocs, spacing, say)
        summ_meta = {"condition": condition, "mesh": mesh, "jet_exit_level": jet_exit_level,
                     "wall_band_level": wall_band_level, "wall_function": wall_function,
                     "jet_speed_m_s": jet_speed, "cells": m["cells"],
                     "iterations": sol["iterations"], "kind": "CFD (OpenFOAM simpleFoam, realizableKE)",
                     "tip_speed_m_s": sol["tip_speed_m_s"], "flux_m3_s": sol["flux_m3_s"],
                     "converged": sol["converged"], "mass_imbalance": sol["mass_imbalance"]}
        export.save_compact(g, field_p, summ_meta)
        (case / ".done-export").write_text(json.dumps(ex, indent=1) + "\n")
    else:
        ex = json.loads((case / ".done-export").read_text())
    g = load_from(field_p, spacing)
    flux = sol["flux_m3_s"]
    summary = {
        "condition": condition, "mesh": mesh, "jet_exit_level": jet_exit_level, "wall_band_level": wall_band_level,
        "wall_function": wall_function, "nprocs": nprocs, "window": pipeline.settings_of(case).window,
        "jet_speed_m_s": jet_speed, "initial_from": None if initial_from is None else str(initial_from),
        "mesh_info": m, "solve": sol, "export": ex,
        "characteristic_speed_m_s": {"monitor_tip_zone": sol["tip_speed_m_s"], "monitor_plane": sol["plane_speed_m_s"],
                                     "grid_tip_zone": characteristic_speed(g, nozzle)},
        "section_speeds_m_s": section_speeds(g),
        # the same on the mesh itself (exports before this was added: None)
        "mesh_section_speeds_m_s": ({float(k): v for k, v in ex["mesh_section_speeds_m_s"].items()}
                                    if ex.get("mesh_section_speeds_m_s") else None),
        "flow": flow_checks(g, nozzle, flux), "mach": mach(g), "wall_y_plus": ex.get("wall_y_plus"),
        "jet_total_pressure_gauge_Pa": _jet_pressure(case, jet_speed),
        "field": str(field_p), "field_mb": field_p.stat().st_size / 1e6,
        "wall_time_s": time.perf_counter() - t0,
    }
    summary["figures"] = [str(p) for p in figures.both(g, nozzle, out, f"condition {condition}, {mesh} mesh, CFD")]
    (out / "summary.json").write_text(json.dumps(summary, indent=1, default=float) + "\n")
    text = summary_text(summary)
    (out / "summary.txt").write_text(text)
    say(text)
    if require_converged and not sol["converged"]:
        raise CFDError(f"the solution in {case} did not converge by the monitors (mass imbalance "
                       f"{sol['mass_imbalance']:.2%} >= 0.5 % or tip speed change {sol['speed_change_last_100']:.2%} "
                       f">= 1 % over the last 100 iterations); the field in {field_p} is written but not converged")
    return summary


def _jet_pressure(case: pathlib.Path, jet_speed: float, rho: float = 1.225) -> float | None:
    """Gauge total pressure rho (p + U^2/2) at the jet entries over the last 100 iterations (Pa)."""
    from .pipeline import _dat

    a = _dat(case, "pJet", "surfaceFieldValue.dat")
    if len(a) == 0:
        return None
    p = a[a[:, 0] > a[-1, 0] - 100, 1].mean()
    return float(rho * (p + 0.5 * jet_speed ** 2))


def _where(w: dict) -> str:
    if w["y_mm"] is None:
        return ""
    return ", y {:.2f} to {:.2f} mm, r {:.2f} to {:.2f} mm".format(*w["y_mm"], *w["r_mm"])


def _monitored_sections(sol: dict) -> str:
    iv = sol.get("section_speeds_monitored_m_s")
    if not iv:
        return "monitored cross-sections: none over the whole averaged window (a case made before they existed)"
    first = next(iter(iv.values()))
    return (f"monitored cross-section means of |U| over the {first['iterations']} averaged iterations (95 % interval "
            f"from {first['batches']} batch means): "
            + ", ".join(f"{float(k):+.1f}: {v['mean']:.1f} +- {v['half_width_95']:.1f}" for k, v in iv.items()))


def _y_plus_line(yp: dict | None) -> str:
    if not yp:
        return "wall y+: not computed (a case made before the yPlus function object)"
    return ("wall y+ at the last iteration (area-weighted 5/50/95 % quantiles; share of the area below 11.53, where "
            "the standard wall function turns laminar): " + "; ".join(
                f"{p} {v['p05']:.1f}/{v['p50']:.1f}/{v['p95']:.1f}, {v['area_below_11.53']:.0%}" for p, v in yp.items()))


def summary_text(s: dict) -> str:
    sol, f, ma = s["solve"], s["flow"], s["mach"]
    cs = s["characteristic_speed_m_s"]
    lines = [
        f"vortexfiber cfd: condition {s['condition']}, {s['mesh']} mesh ({s['mesh_info']['cells']} cells"
        + (f", jet exits at level {s['jet_exit_level']}" if s.get("jet_exit_level", 3) > 3 else "")
        + (f", wall band at level {s['wall_band_level']}" if s.get("wall_band_level", 0) else "")
        + (f", {s['wall_function']} wall function" if s.get("wall_function", "standard") != "standard" else "")
        + f"), {s['nprocs']} ranks, jets {s['jet_speed_m_s']:.0f} m/s",
        f"converged by the monitors: {'yes' if sol['converged'] else 'NO'} after {sol['iterations']} iterations, "
        f"averaged from {sol['averaged_from']:.0f}" + (f" (window {s['window']})" if s.get("window", 1) > 1 else "")
        + f"; mass imbalance {sol['mass_imbalance']:.2%}, tip speed change over the last 100 iterations "
        f"{sol['speed_change_last_100']:.2%}",
        f"characteristic speed within 1 mm above the spindle inlet: {cs['monitor_tip_zone']:.1f} m/s (monitor, last 100 "
        f"iterations; std {sol['tip_speed_std_m_s']:.1f}), {cs['grid_tip_zone']:.1f} m/s on the averaged field grid",
        "flows (m^3/s, + out): " + ", ".join(f"{k} {v:+.3e}" for k, v in sol["flux_m3_s"].items()),
        f"fiber inlet sucks: {f['fiber_inlet_sucks']} ({f['fiber_inlet_flow_fraction_of_jets']:.1%} of the jet flow); "
        f"counterflow on the axis just above the spindle inlet: {f['counterflow_above_spindle_inlet']}; swirl sense "
        f"{f['swirl_sense_about_plus_y']:+.0f} (jets {f['jets_swirl_sense']:+.0f})",
        "axis u_y (m/s) at y (mm): " + ", ".join(f"{k}: {v:+.1f}" for k, v in f["axis_uy_m_s"].items()),
        "cross-section mean speeds (m/s) at y (mm), on the field grid: " + ", ".join(
            f"{float(k):+.1f}: {v:.1f}" for k, v in s["section_speeds_m_s"].items()),
        "the same on the CFD mesh (area-weighted cell values): " + (", ".join(
            f"{float(k):+.1f}: {v:.1f}" for k, v in s["mesh_section_speeds_m_s"].items())
            if s.get("mesh_section_speeds_m_s") else "not computed (an older export)"),
        _monitored_sections(sol),
        f"Mach number (incompressible field, air 293 K): max {ma['max']:.2f}; Ma > 0.3 in "
        f"{ma['fluid_volume_fraction_above_0.3']:.1%} of the fluid ({ma['volume_above_0.3_mm3']:.1f} mm^3)"
        + _where(ma['where_above_0.3']),
        _y_plus_line(s.get("wall_y_plus")),
        f"jet supply: {s['jet_speed_m_s']:.0f} m/s, total pressure {s['jet_total_pressure_gauge_Pa'] / 1e6:.3f} MPa gauge "
        "(incompressible estimate)",
        f"field grid: {s['field']} ({s['field_mb']:.1f} MB); figures: {', '.join(s['figures'])}",
        f"time: mesh {s['mesh_info']['seconds']:.0f} s, solve {sol['seconds']:.0f} s "
        f"({sol['seconds_per_iteration']:.2f} s/iteration), export {sum(s['export']['seconds'].values()):.0f} s",
    ]
    return "\n".join(lines) + "\n"


def field_available(condition: str, nozzle: geometry.Nozzle | None = None,
                    cfd_dir: str | pathlib.Path | None = None) -> bool:
    """True where :func:`field_for` needs no new CFD run (shipped, or computed before in ``cfd_dir``)."""
    nz = nozzle or geometry.condition(condition)
    if condition in geometry.CONDITIONS and nz == geometry.condition(condition) and shipped_path(condition).exists():
        return True
    folder = pathlib.Path(cfd_dir or f"cfd-{condition}")
    return (folder / "field.npz").exists() and (folder / "case" / ".done-export").exists()


def field_for(condition: str, nozzle: geometry.Nozzle | None = None, spacing: float = 2e-4,
              cfd_dir: str | pathlib.Path | None = None, nprocs: int = 2, mesh: str = "medium", say=print):
    """The CFD field grid of a nozzle for a scene, and where it came from: one computed before in
    an explicitly given ``cfd_dir``; else the shipped one (condition B's standard nozzle); else one
    computed before in ``cfd-<condition>``; else computed now with :func:`run` in ``cfd_dir``
    (default ``cfd-<condition>``; needs OpenFOAM)."""
    nz = nozzle or geometry.condition(condition)
    std = condition in geometry.CONDITIONS and nz == geometry.condition(condition)
    folder = pathlib.Path(cfd_dir or f"cfd-{condition}")
    f = folder / "field.npz"
    computed = f.exists() and (folder / "case" / ".done-export").exists()
    if std and shipped_path(condition).exists() and not (cfd_dir is not None and computed):
        return load_from(shipped_path(condition), spacing), f"shipped {shipped_path(condition).name}"
    if not computed:
        say(f"no CFD field for condition {condition} yet: computing it in {folder} (OpenFOAM, {mesh} mesh)")
        run(condition, mesh, nprocs, folder, nozzle=nz, say=say)
    meta = json.loads((folder / "case" / "vortexfiber-case.json").read_text())
    if meta["nozzle"] != asdict(nz):
        raise CFDError(f"{f} was computed for another nozzle; use another folder")
    return load_from(f, spacing), str(f)
