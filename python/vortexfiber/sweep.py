"""Sweep of nozzle conditions (seed section 4, Table 3), as ensembles: one scene folder and one
``lmp`` process per condition and realisation, up to ``jobs`` at a time, then the free-end
analysis of each run, the distribution of every observable per condition and a comparison.

    python -m vortexfiber sweep --conditions ABCDEFG --out sweep --jobs 2
    python -m vortexfiber sweep --conditions BE --realisations 8 --perturbation bow --delta 1e-5

The motion is chaotic (docs/observables.md): one run per condition cannot rank conditions, so a
condition is run ``realisations`` times with its initial shape perturbed by a set amount:

- ``bow`` (default): realisation k turns the plane of the initial bow by k x ``delta`` degrees
  (default 1e-5 deg, 0.3 nm at the beads; k = 0 is the unperturbed scene);
- ``beads``: every free bead is moved by ``delta`` metres (default 1 nm) in a random direction
  normal to the fiber, drawn from the seed (``seed``, k) (:func:`vortexfiber.scene.perturb_shape`).

A scene's ``drag_extra`` (keywords appended to ``fix cfd/drag``) may hold ``{seed}``, replaced by
an integer drawn from (``seed``, k): the hook for a stochastic dispersion model of the drag.

With ``mpi`` N (``--mpi N``), the runs go to one MPI job of N LAMMPS partitions instead of N
processes (:mod:`vortexfiber.partitions`, ``mpirun -np N lmp -partition Nx1``): the same results,
on as many machines as mpirun reaches; ``jobs`` is then the number of analysis processes."""
from __future__ import annotations

import contextlib
import json
import math
import numbers
import pathlib
import time
from concurrent.futures import ProcessPoolExecutor, ThreadPoolExecutor
from typing import Iterable

import numpy as np

from . import geometry, partitions, plot, progress as vf_progress, scene, stats
from .analysis import analyse
from .run import run_script


SWEEP_OUTPUTS = ("sweep.json", "conditions_z.png", "ensemble_z.png", "ensemble_cycles.png", partitions.FOLDER)
PERTURBATIONS = {"bow": 1e-5, "beads": 1e-9}     # kind: default delta (degrees, metres)

# the observables of an ensemble (docs/observables.md): key, label, unit scale, unit, higher is better
OBSERVABLES = (
    ("twist_cycles", "twist cycles", 1.0, "", True),
    ("twist_cycles_before_bore", "cycles before the bore", 1.0, "", True),
    ("mean_amplitude", "mean amplitude", 1e3, "mm", True),
    ("first_amplitude", "first amplitude", 1e3, "mm", True),
    ("first_trough", "first trough", 1e3, "mm", False),
    ("bore_entry", "in bore from", 1e3, "ms", None),
    ("helical_end_speed", "helical end speed", 1.0, "m/s", None),
    ("mean_wrap_angle", "wrap angle", 1.0, "deg", True),
    ("turns", "turns about axis", 1.0, "", None),
    ("max_end_speed", "max end speed", 1.0, "m/s", None),
    ("wall_contact_fraction", "wall contact (% of fiber)", 100.0, "", None),
    ("end_wall_contact_time", "free end on walls", 1e6, "us", None),
    ("wall_impacts", "wall impacts (numerics)", 1.0, "", None),
)
RANKED = ("twist_cycles", "mean_amplitude")      # the seed's "best": most twists, largest amplitude


def check_conditions(conditions: Iterable[str]) -> list[str]:
    """The conditions as a list; ``ValueError`` for an unknown or repeated one (each condition
    is one folder and one process)."""
    conds = list(conditions)
    if not conds:
        raise ValueError("no condition given: choose from " + "".join(geometry.CONDITIONS))
    for c in conds:
        if c not in geometry.CONDITIONS:
            raise ValueError(f"unknown nozzle condition {c!r}: choose from {''.join(geometry.CONDITIONS)}")
    dup = sorted({c for c in conds if conds.count(c) > 1})
    if dup:
        raise ValueError(f"condition {', '.join(dup)} given more than once: each condition runs once, in its own "
                         f"folder")
    return conds


def _whole(value, name: str, least: int) -> int:
    if isinstance(value, bool) or not isinstance(value, numbers.Integral) or value < least:
        raise ValueError(f"{name} must be a whole number >= {least}, got {value!r}")
    return int(value)


def realisation_seed(seed: int, k: int) -> int:
    """The integer seed of realisation k of a sweep with ``seed`` (independent streams)."""
    return int(np.random.SeedSequence([int(seed), int(k)]).generate_state(1)[0])


def perturbed(params: dict, k: int, perturbation: str, delta: float, seed: int) -> dict:
    """The scene parameters of realisation k (docs/observables.md, "Perturbations")."""
    p = dict(params)
    if perturbation == "bow":
        p["bow_azimuth"] = p.get("bow_azimuth", scene.NozzleScene.bow_azimuth) + k * delta
    else:
        p["shape_noise"], p["shape_seed"] = delta, realisation_seed(seed, k)
    if "{seed}" in p.get("drag_extra", ""):
        p["drag_extra"] = p["drag_extra"].replace("{seed}", str(realisation_seed(seed, k) % 900_000_000 + 1))
    return p


def check_sweep(out: str | pathlib.Path, conditions: Iterable[str], jobs: int, force: bool = False,
                realisations: int = 1, perturbation: str = "bow", delta: float | None = None, seed: int = 0,
                first_realisation: int = 0, mpi: int | None = None,
                **params) -> dict[tuple[str, int], scene.NozzleScene]:
    """Check every argument of :func:`run_sweep` without writing anything; returns the scenes by
    (condition, realisation). ``ValueError`` for a bad condition, job or realisation count,
    perturbation, delta, seed, first realisation, ``mpi`` (None, or 1 to the number of runs) or scene parameter,
    ``FileExistsError`` for an output folder that is not empty (without ``force``)."""
    conds = check_conditions(conditions)
    _whole(jobs, "jobs", 1)
    n = _whole(realisations, "realisations", 1)
    _whole(seed, "seed", 0)
    k0 = _whole(first_realisation, "first_realisation", 0)
    if perturbation not in PERTURBATIONS:
        raise ValueError(f"unknown perturbation {perturbation!r}: choose from {', '.join(PERTURBATIONS)}")
    delta = PERTURBATIONS[perturbation] if delta is None else delta
    if isinstance(delta, bool) or not isinstance(delta, numbers.Real) or not (delta > 0 and math.isfinite(delta)):
        raise ValueError(f"delta must be a finite number > 0, got {delta!r}")
    root = params.pop("cfd_root", None)
    if root is not None:   # field "cfd": condition X's CFD folder is root/cfd-X (made by 'vortexfiber cfd --out')
        if params.get("field_source") != "cfd":
            raise ValueError("cfd_root (--cfd-dir) needs field_source 'cfd' (--field cfd)")
        if not pathlib.Path(root).is_dir():
            raise ValueError(f"cfd_root (--cfd-dir) {str(root)!r} is not a folder")
    scenes = {(c, k): scene.NozzleScene(condition=c, **perturbed(params, k, perturbation, float(delta), seed),
                                        **({} if root is None else {"cfd_dir": str(pathlib.Path(root) / f"cfd-{c}")}))
              for c in conds for k in range(k0, k0 + n)}
    if mpi is not None:
        partitions.check_partitions(mpi, len(scenes))
    scene.check_folder(out, force)
    return scenes


def observables(s: dict) -> dict[str, float | None]:
    """The scalar observables of one analysed run (a :func:`vortexfiber.analysis.analyse` summary)
    in SI units (None where undefined, e.g. no twist cycle)."""
    fe = s["free_end"]
    amp = fe["cycles"]["amplitude"]
    return {
        "twist_cycles": float(s["twist_cycles"]), "twist_cycles_before_bore": float(s["twist_cycles_before_bore"]),
        "mean_amplitude": fe["mean_amplitude"],
        "first_amplitude": amp[0] if amp else None, "first_trough": fe["first_trough"],
        "bore_entry": s["end_enters_spindle_s"], "helical_end_speed": fe["helical_end_speed"],
        "mean_wrap_angle": fe["mean_wrap_angle"], "turns": s["turns_about_axis"],
        "max_end_speed": s["max_end_speed_m_s"],
        "wall_contact_fraction": s["wall_contact"]["fraction"], "end_wall_contact_time": s["wall_contact"]["end_time"],
        "wall_impacts": None if s["wall_impacts"] is None else float(s["wall_impacts"]),
    }


def _clean(x):
    """JSON-ready: nan/inf -> None, numpy scalars -> Python."""
    if isinstance(x, dict):
        return {k: _clean(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_clean(v) for v in x]
    if isinstance(x, (float, np.floating)):
        return float(x) if math.isfinite(x) else None
    if isinstance(x, np.integer):
        return int(x)
    return x


def ensemble_statistics(values: dict[str, list[dict]], confidence: float = stats.CONFIDENCE, seed: int = 0) -> dict:
    """Per condition and observable: :func:`stats.describe` over the realisations where it is
    defined (``defined`` of ``realisations``); the probability that each condition ranks best for
    the :data:`RANKED` observables; and for twist cycles the comparison of every condition with
    the best-ranked one (:func:`stats.compare`: separated or not, realisations needed)."""
    out: dict = {"confidence": confidence, "conditions": {}, "prob_best": {}, "separation": {}}
    for c, rows in values.items():
        per = {}
        for key, *_ in OBSERVABLES:
            x = [r[key] for r in rows if r[key] is not None]
            per[key] = ({"defined": len(x), "realisations": len(rows)} |
                        (stats.describe(x, confidence, seed=seed) if x else {}))
        out["conditions"][c] = per
    for key in RANKED:
        higher = dict((k, h) for k, *_, h in OBSERVABLES)[key]
        samples = {c: [r[key] for r in rows if r[key] is not None] for c, rows in values.items()}
        if all(samples.values()):
            out["prob_best"][key] = stats.prob_best(samples, higher_is_better=higher, seed=seed)
    cyc = {c: [r["twist_cycles"] for r in rows] for c, rows in values.items()}
    best = max(cyc, key=lambda c: float(np.mean(cyc[c])))
    out["separation"]["twist_cycles"] = {"best": best, "versus": {
        c: stats.compare(cyc[best], cyc[c], confidence) for c in cyc if c != best}}
    return out


def separation_lines(ens: dict, n: int) -> list[str]:
    """What the sweep can and cannot tell about twist cycles, in words."""
    sep = ens["separation"]["twist_cycles"]
    best, lines = sep["best"], []
    pct = f"{ens['confidence']:.0%}"
    for c, cmp in sep["versus"].items():
        d, (lo, hi) = cmp["difference"], cmp["interval"]
        if n < 2:
            lines.append(f"{best} vs {c}: one realisation each cannot separate conditions (the motion is chaotic); "
                         f"run --realisations 8 or more")
        elif cmp["separated"]:
            lines.append(f"{best} vs {c}: {d:+.2f} twist cycles ({pct} interval {lo:+.2f} .. {hi:+.2f}): separated "
                         f"at N = {n}")
        else:
            need = cmp["needed"]
            more = (f"about {need} realisations per condition would (80 % power at the observed difference and "
                    f"spread)" if need else "no number of realisations would, at an observed difference of 0")
            lines.append(f"{best} vs {c}: {d:+.2f} twist cycles ({pct} interval {lo:+.2f} .. {hi:+.2f}): N = {n} is "
                         f"too small to separate them; {more}")
    return lines


def _analyse(folder: pathlib.Path, plots: bool):
    """:func:`vortexfiber.analysis.analyse` of one run in a worker process: its results (without the
    kept frames) and summary."""
    fe, s = analyse(folder, plots=plots)
    res = fe.results
    res.pop("frames", None)
    return res, s


def run_sweep(out: str | pathlib.Path, conditions: Iterable[str] = "ABCDEFG", jobs: int = 2,
              verbose: bool = True, force: bool = False, realisations: int = 1, perturbation: str = "bow",
              delta: float | None = None, seed: int = 0, first_realisation: int = 0, progress=None,
              mpi: int | None = None, **params) -> dict:
    """Write and run the nozzle scene of each condition and realisation (``params`` are
    :class:`vortexfiber.scene.NozzleScene` fields, the same for all), analyse them and write
    ``out/sweep.json``, ``out/conditions_z.png`` (realisation 0 of each condition) and
    ``out/ensemble_z.png`` (bands) and ``out/ensemble_cycles.png`` (wrap angle and amplitude per cycle; both
    with more than one realisation). One realisation: folders ``out/<condition>``; more, or a
    ``first_realisation`` other than 0: ``out/<condition>/r<k>``. Returns the content of sweep.json.

    ``first_realisation`` K numbers the realisations K ... K + realisations - 1, so that a second
    sweep extends an ensemble with new perturbations (``vortexfiber study`` merges them).

    Every argument is checked before anything is written: the conditions (known, each once),
    ``jobs`` and ``realisations`` >= 1, the perturbation and its ``delta``, ``seed`` >= 0, the
    scene parameters, and ``out`` (new or empty; with ``force`` the results of an older sweep,
    its sweep.json, plots and condition folders, are removed first).

    ``mpi`` N: the LAMMPS runs as one MPI job of N partitions of one rank (:mod:`vortexfiber.partitions`;
    its driver in ``out/partitions``), N at most the number of runs; ``jobs`` then only sets the analysis
    processes. A run that fails stops the job, and the error names its folder with its log's last lines.

    ``progress``: one line per running LAMMPS job and a bar of the finished runs; with ``mpi`` the bar
    only (:mod:`vortexfiber.progress`; default: on a terminal)."""
    scenes = check_sweep(out, conditions, jobs, force, realisations, perturbation, delta, seed, first_realisation,
                         mpi, **params)
    delta = PERTURBATIONS[perturbation] if delta is None else float(delta)
    conds = list(dict.fromkeys(c for c, _ in scenes))
    n = int(realisations)
    out = pathlib.Path(out)
    if force:
        scene.clear_outputs(out, SWEEP_OUTPUTS + tuple(geometry.CONDITIONS))
    out.mkdir(parents=True, exist_ok=True)

    def folder(c: str, k: int) -> pathlib.Path:
        return out / c if n == 1 and not first_realisation else out / c / f"r{k:02d}"

    files = {ck: scene.write(folder(*ck), sc, force=force) for ck, sc in scenes.items()}

    display = vf_progress.for_sweep(progress, len(files), 0 if mpi else jobs)
    say = display.write if display else lambda msg: print(msg, flush=True)

    def name(ck: tuple[str, int]) -> str:
        return f"condition {ck[0]}" + (f" realisation {ck[1]}" if n > 1 or first_realisation else "")

    def ended(i: int, t: float, part: int) -> None:     # run i of an MPI job ended on partition part
        if display:
            display.done.update(1)
        if verbose:
            say(f"{name(list(files)[i])}: LAMMPS done in {t:.1f} s (partition {part})")

    def one(ck: tuple[str, int]) -> float:
        t = time.perf_counter()
        label = name(ck)
        plan = files[ck].scene_info()["run"]
        with display.job(label, plan["nsteps"], plan["dt"]) if display else contextlib.nullcontext() as job:
            run_script(files[ck].input, cwd=files[ck].folder, log=files[ck].log.name, progress=job)
        if verbose:
            say(f"{label}: LAMMPS done in {time.perf_counter() - t:.1f} s")
        return time.perf_counter() - t

    t0 = time.perf_counter()
    try:
        if mpi:
            times = dict(zip(files, partitions.run_folders(out / partitions.FOLDER, [f.folder for f in files.values()],
                                                           mpi, on_done=ended)))
        else:
            with ThreadPoolExecutor(max_workers=jobs) as pool:      # each task waits on one lmp process
                times = dict(zip(files, pool.map(one, files)))
    finally:
        if display:
            display.close()
    summaries: dict[str, list[dict]] = {c: [] for c in conds}
    results: dict[str, list] = {c: [] for c in conds}
    with ProcessPoolExecutor(max_workers=jobs) as pool:     # the analysis is Python: one process per job
        analysed = list(pool.map(_analyse, [files[ck].folder for ck in files], [n == 1] * len(files)))
    for ck, (res, s) in zip(files, analysed):
        s["lammps_wall_time_s"] = times[ck]
        s["realisation"] = ck[1]
        s["scene_perturbation"] = {k: getattr(scenes[ck], k) for k in ("bow_azimuth", "shape_noise", "shape_seed")}
        summaries[ck[0]].append(s)
        results[ck[0]].append(res)
    values = {c: [observables(s) for s in rows] for c, rows in summaries.items()}
    ens = ensemble_statistics(values, seed=seed)
    plot.conditions({c: results[c][0] for c in conds}, out / "conditions_z.png")
    if n > 1:
        plot.ensemble_bands(results, out / "ensemble_z.png")
        plot.ensemble_cycles(results, out / "ensemble_cycles.png")
    table = {c: {k: s[k] for k in ("complete", "twist_cycles", "turns_about_axis", "max_end_speed_m_s", "wall_impacts",
                                   "end_enters_spindle_s", "lammps_wall_time_s")} |
             {"mean_wrap_angle_deg": s["free_end"]["mean_wrap_angle"]} for c, (s, *_) in summaries.items()}
    doc = {
        "realisations": n,
        "mpi_partitions": mpi,
        "first_realisation": int(first_realisation),
        "perturbation": {"kind": perturbation, "delta": delta, "unit": "deg" if perturbation == "bow" else "m",
                         "seed": seed},
        "wall_time_s": time.perf_counter() - t0,
        "ensemble": ens,
        "separation_text": separation_lines(ens, n),
        "observables": values,
        "table": table,
        "runs": summaries,
    }
    if n == 1:
        doc["conditions"] = {c: rows[0] for c, rows in summaries.items()}
    doc = _clean(doc)
    (out / "sweep.json").write_text(json.dumps(doc, indent=1) + "\n")
    if verbose:
        print(report(doc))
        print(f"results in {out}/ (sweep.json, conditions_z.png, " + ("ensemble_z.png, ensemble_cycles.png, one folder per condition and "
              "realisation)" if n > 1 else "one folder per condition)"))
    return doc


def _cells(d: dict, scale: float, digits: int = 2) -> tuple[str, str]:
    """'mean +-sd' and '[lo, hi]' of one observable of one condition (scaled), '-' if undefined."""
    if not d.get("defined"):
        return "-", ""
    m, sd = d["mean"] * scale, d["sd"]
    mean = f"{m:.{digits}f}" if sd is None else f"{m:.{digits}f} +-{sd * scale:.{digits}f}"
    lo, hi = d["t_interval"]
    inter = "" if lo is None else f"[{lo * scale:.{digits}f}, {hi * scale:.{digits}f}]"
    if d["defined"] < d["realisations"]:
        inter = (inter + " " if inter else "") + f"({d['defined']}/{d['realisations']})"
    return mean, inter


def report(doc: dict) -> str:
    """The printed table of a sweep: one column per condition; per observable the mean +- sd over
    the realisations and, below it, the 95 % t interval of the mean ("(n/N)": defined in n of the
    N realisations only); then P(best) and what the ensemble can and cannot separate."""
    ens, n = doc["ensemble"], doc["realisations"]
    conds = list(ens["conditions"])
    pert = doc["perturbation"]
    pct = f"{ens['confidence']:.0%}"
    lines = [f"{n} realisation(s) per condition" + (f"; perturbation {pert['kind']} delta {pert['delta']:g} "
                                                    f"{pert['unit']} (seed {pert['seed']})" if n > 1 else "")]
    width = 28
    col = 22
    lines.append(f"{'observable':<{width}}" + "".join(f"{c:>{col}}" for c in conds))
    for key, label, scale, unit, _ in OBSERVABLES:
        cells = [_cells(ens["conditions"][c][key], scale) for c in conds]
        lines.append(f"{label + (' (' + unit + ')' if unit else ''):<{width}}" + "".join(f"{m:>{col}}" for m, _ in cells))
        if n > 1:
            lines.append(f"{'  ' + pct + ' t interval':<{width}}" + "".join(f"{i:>{col}}" for _, i in cells))
    for key, probs in ens["prob_best"].items():
        label = dict((k, lab) for k, lab, *_ in OBSERVABLES)[key]
        if n > 1 and len(conds) > 1:
            lines.append(f"P(ranks best by {label}): " + ", ".join(f"{c} {p:.2f}" for c, p in probs.items()))
    if len(conds) > 1:
        lines += (["one realisation per condition cannot separate conditions (the motion is chaotic): run "
                   "--realisations 8 or more"] if n < 2 else doc["separation_text"])
    bad = [f"{c}" + (f"/r{s['realisation']:02d}" if n > 1 else "") for c, rows in doc["runs"].items() for s in rows
           if not s["complete"]]
    if bad:
        lines.append(f"INCOMPLETE runs: {', '.join(bad)} (see their summary in sweep.json)")
    return "\n".join(lines)
