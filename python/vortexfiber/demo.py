"""The product's demo: the seed's nozzle scene (condition B) on its shipped CFD field (OpenFOAM,
docs/cfd.md; ``field_source="surrogate"`` for the surrogate, not CFD), end to end — scene files, one LAMMPS run in this process, MDAnalysis analysis of the free end, plots and
a summary. ``python -m vortexfiber demo [--out DIR]`` (docs/nozzle_scene.md)."""
from __future__ import annotations

import json
import pathlib
import time

from . import analysis, scene, vtkout


def _text(s: dict) -> str:
    fe = s["free_end"]
    cyc = fe["cycles"]
    ms = 1e3
    lines = [
        f"vortexfiber demo: fiber in a vortex-spinning nozzle, condition {s['condition']} (seed Table 3)",
        f"field: {s['field']}" + (" - qualitative only, NOT CFD" if "surrogate" in s["field"] else ""),
    ]
    if not s["complete"]:
        lines.append(f"INCOMPLETE RUN: {s['incomplete_reason']}; the numbers below cover "
                     f"{s['simulated_interval_s'] * ms:.3f} ms of the planned {s['planned_interval_s'] * ms:.3f} ms "
                     f"({s['planned_steps']} steps)")
    lines += [
        f"simulated interval (in the dump): {s['simulated_interval_s'] * ms:.3f} ms in {s['steps']} steps of "
        f"{s['timestep_s'] * 1e9:.3g} ns ({s['frames']} dump frames); {s['beads']} beads, "
        f"{s['fiber_length_m'] * 1e3:.2f} mm, {s['fiber_mass_kg'] * 1e9:.3f} ug",
        f"twist cycles (z zero crossings, - to + to -): {s['twist_cycles']}; "
        f"turns of the free end about the axis: {s['turns_about_axis']:+.2f}; cycles ended before the end "
        f"entered the bore: {s['twist_cycles_before_bore']}",
    ]
    for k in range(s["twist_cycles"]):
        pitch = cyc["wrap_pitch"][k]
        lines.append(f"  cycle {k + 1}: {cyc['start'][k] * ms:.3f}-{cyc['end'][k] * ms:.3f} ms, amplitude "
                     f"{cyc['amplitude'][k] * 1e3:.2f} mm, turns {cyc['turns'][k]:+.2f}, wrap pitch "
                     f"{'-' if pitch is None else '%.2f mm' % (pitch * 1e3)}, wrap angle {cyc['wrap_angle'][k]:.1f} deg "
                     f"(orbit angle {cyc['orbit_angle'][k]:.1f} deg)")
    entry = s["end_enters_spindle_s"]

    def mm(x):
        return "-" if x is None else f"{x * 1e3:.2f} mm"

    trough_t = fe["first_trough_time"]
    lines += [
        f"mean amplitude {mm(fe['mean_amplitude'])}; first trough {mm(fe['first_trough'])}"
        + ("" if trough_t is None else f" at {trough_t * ms:.3f} ms") + "; wrap angles on a yarn of "
        f"{fe['yarn_radius'] * 1e6:.0f} um radius (docs/observables.md)",
        f"end speed in the helical phase (mean |v| over the cycles): "
        f"{'-' if fe['helical_end_speed'] is None else '%.1f m/s' % fe['helical_end_speed']}",
        f"max free-end speed: {s['max_end_speed_m_s']:.1f} m/s at {s['time_of_max_end_speed_s'] * ms:.3f} ms",
        f"free end inside the spindle bore from: {'%.3f ms' % (entry * ms) if entry is not None else 'not at the end of the run'}",
        f"wall impacts (numerics: they scale with beads and 1/dt): {s['wall_impacts']} (housing "
        f"{s['wall_impacts_housing']}, spindle "
        f"{s['wall_impacts_spindle']}); largest bead Reynolds number "
        f"{'-' if s['max_bead_reynolds'] is None else '%.0f' % s['max_bead_reynolds']}",
        f"wall contact (bead within its radius + {s['wall_contact']['gap'] * 1e6:.0f} um of a wall, from the dump): "
        f"{s['wall_contact']['fraction'] * 100:.2f} % of the fiber on average; free end "
        f"{s['wall_contact']['end_time'] * 1e6:.0f} us",
    ]
    if "wall_time_s" in s:
        w = s["wall_time_s"]
        lines.append(f"wall time: {w['total']:.1f} s (scene {w['scene']:.1f}, LAMMPS {w['lammps']:.1f}, analysis + "
                     f"plots {w['analysis']:.1f}"
                     + (f", ParaView files {w['paraview']:.1f}" if "paraview" in w else "") + ")")
    return "\n".join(lines) + "\n"


def run_demo(out: pathlib.Path | str = "vortexfiber-demo", condition: str = "B", duration: float | None = None,
             verbose: bool = True, force: bool = False, progress=None, **params) -> dict:
    """Write, run and analyse the nozzle scene in ``out``; returns the summary (also written to
    ``out/summary.json`` and ``out/summary.txt``). ``out`` must be new or empty unless ``force``
    (then the older scene and results in it are removed first: :func:`vortexfiber.scene.write`).
    ``progress``: the LAMMPS run's progress line (:mod:`vortexfiber.progress`; default: on a terminal)."""
    out = pathlib.Path(out)
    t0 = time.perf_counter()
    if duration is not None:
        params["duration"] = duration
    params.setdefault("field_source", "cfd")   # condition B's shipped CFD field (vortexfiber.cfd)
    files = scene.write(out, scene.NozzleScene(condition=condition, **params), force=force)
    t1 = time.perf_counter()
    if verbose:
        info = files.scene_info()
        print(f"vortexfiber demo: condition {condition}, {info['run']['duration'] * 1e3:.2f} ms simulated in "
              f"{info['run']['nsteps']} steps; running LAMMPS (log: {files.log}) ...", flush=True)
    scene.run(files, paraview=False, progress=progress)
    t2 = time.perf_counter()
    _, summary = analysis.analyse(out)
    t3 = time.perf_counter()
    vtkout.write_scene(out, force=True)          # paraview/: fibers over time, walls, field
    t4 = time.perf_counter()
    summary["wall_time_s"] = {"scene": t1 - t0, "lammps": t2 - t1, "analysis": t3 - t2, "paraview": t4 - t3,
                              "total": t4 - t0}
    summary["files"] = {"folder": str(out), "input": str(files.input), "data": str(files.data),
                        "field": str(files.field), "walls": str(files.meshdir), "dump": str(files.dump),
                        "log": str(files.log), "paraview": str(out / "paraview" / "scene.pvd")}
    (out / "summary.json").write_text(json.dumps(summary, indent=1) + "\n")
    text = _text(summary)
    (out / "summary.txt").write_text(text)
    if verbose:
        print(text, end="")
        print(f"results in {out}/: summary.txt, summary.json, plots/ ({', '.join(pathlib.Path(p).name for p in summary['plots'])}),")
        print(f"  trajectory {files.dump.name} (MDAnalysis: vortexfiber.analysis.load_scene('{out}')), "
              f"LAMMPS input {files.input.name}, log {files.log.name}; ParaView: paraview/scene.pvd")
    return summary
