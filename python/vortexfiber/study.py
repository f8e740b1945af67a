"""The seed's nozzle study (section 4, Figs. 18-23) judged on an ensemble sweep (docs/study.md).

Each of the seed's statements about conditions A-G becomes a test on the realisations of a
``vortexfiber sweep --realisations N`` (its ``sweep.json``):

- an ordering "X above Y" on an observable: the Welch 95 % interval of mean(X) - mean(Y)
  (:func:`vortexfiber.stats.compare`) above 0 **confirms** it, below 0 **contradicts** it, and
  across 0 it **cannot decide** (with the realisations per condition that would separate the
  observed difference);
- a value "X has v": the 95 % t interval of the mean of X holding v is **consistent**, else it
  **contradicts** (the interval is given);
- "X similar to Y": an interval of the difference across 0 is **consistent** (not a proof of
  equality), one that excludes 0 **contradicts**.

``python -m vortexfiber study SWEEP_FOLDER [...]`` prints the table in Markdown.
"""
from __future__ import annotations

import json
import math
import pathlib
from dataclasses import dataclass

import numpy as np

from . import stats
from .stats import CONFIDENCE


@dataclass(frozen=True)
class Statement:
    where: str           # the seed's figure
    text: str            # what the seed says
    kind: str            # "above" (a above b), "value" (a has value), "similar" (a and b)
    key: str             # observable of vortexfiber.sweep.observables
    a: str
    b: str | None = None
    value: float | None = None
    transform: str = ""  # "abs": compare |observable| (the trough depth)


# the seed's first trough is a negative z; it reads a deeper trough as stronger fiber separation
STATEMENTS = (
    Statement("Fig. 18", "B completes four twists", "value", "twist_cycles", "B", value=4),
    Statement("Fig. 18", "C completes four twists", "value", "twist_cycles", "C", value=4),
    Statement("Fig. 18", "B has a larger mean amplitude than A", "above", "mean_amplitude", "B", "A"),
    Statement("Fig. 18", "B has a larger mean amplitude than C", "above", "mean_amplitude", "B", "C"),
    Statement("Fig. 18", "A separates the fiber more than C (deeper first trough)", "above", "first_trough", "A", "C",
              transform="abs"),
    Statement("Fig. 18", "B separates the fiber more than C (deeper first trough)", "above", "first_trough", "B", "C",
              transform="abs"),
    Statement("Fig. 19", "B has a larger mean wrap angle than C", "above", "mean_wrap_angle", "B", "C"),
    Statement("Fig. 19", "B's mean wrap angle is 34.80 deg", "value", "mean_wrap_angle", "B", value=34.80),
    Statement("Fig. 20", "E completes fewer twists than B", "above", "twist_cycles", "B", "E"),
    Statement("Fig. 20", "E completes fewer twists than D", "above", "twist_cycles", "D", "E"),
    Statement("Fig. 20", "E completes three twists", "value", "twist_cycles", "E", value=3),
    Statement("Fig. 20", "B separates the fiber more than D (first trough)", "above", "first_trough", "B", "D",
              transform="abs"),
    Statement("Fig. 20", "B has a larger mean amplitude than D", "above", "mean_amplitude", "B", "D"),
    Statement("Fig. 20", "B has a larger mean amplitude than E", "above", "mean_amplitude", "B", "E"),
    Statement("Fig. 21", "B has a larger mean wrap angle than D", "above", "mean_wrap_angle", "B", "D"),
    Statement("Fig. 22", "B completes more twists than F", "above", "twist_cycles", "B", "F"),
    Statement("Fig. 22", "B completes more twists than G", "above", "twist_cycles", "B", "G"),
    Statement("Fig. 22", "F completes three twists", "value", "twist_cycles", "F", value=3),
    Statement("Fig. 22", "F's first trough is similar to B's", "similar", "first_trough", "F", "B"),
    Statement("Fig. 22", "F has a larger mean amplitude than B", "above", "mean_amplitude", "F", "B"),
    Statement("Fig. 23", "B has a larger mean wrap angle than F", "above", "mean_wrap_angle", "B", "F"),
    Statement("Fig. 23", "B has a larger mean wrap angle than G", "above", "mean_wrap_angle", "B", "G"),
)
SCALE = {"mean_amplitude": (1e3, "mm"), "first_trough": (1e3, "mm"), "mean_wrap_angle": (1.0, "deg"),
         "twist_cycles": (1.0, "")}


def _sample(values: dict[str, list[dict]], cond: str, key: str, transform: str) -> list[float]:
    x = [float(r[key]) for r in values.get(cond, []) if r.get(key) is not None and math.isfinite(float(r[key]))]
    return [abs(v) for v in x] if transform == "abs" else x


def judge(st: Statement, values: dict[str, list[dict]], confidence: float = stats.CONFIDENCE) -> dict:
    """The verdict on one statement: ``verdict`` (confirms, contradicts, consistent, cannot decide,
    not run), the numbers it rests on, and ``needed`` (realisations per condition to decide)."""
    scale, unit = SCALE.get(st.key, (1.0, ""))
    a = _sample(values, st.a, st.key, st.transform)
    out = {"statement": st, "n": [len(a)], "needed": None}
    if st.kind == "value":
        if len(a) < 2:
            return out | {"verdict": "not run" if not a else "cannot decide", "detail": f"{len(a)} realisations"}
        lo, hi = stats.t_interval(a, confidence)
        out["detail"] = f"{st.a} {np.mean(a) * scale:.2f} [{lo * scale:.2f}, {hi * scale:.2f}] {unit}".rstrip()
        out["verdict"] = "consistent" if lo * scale <= st.value <= hi * scale else "contradicts"
        return out
    b = _sample(values, st.b, st.key, st.transform)
    out["n"] = [len(a), len(b)]
    if len(a) < 2 or len(b) < 2:
        return out | {"verdict": "not run" if not (a and b) else "cannot decide",
                      "detail": f"{len(a)} and {len(b)} realisations"}
    c = stats.compare(a, b, confidence)
    lo, hi = c["interval"]
    tag = "|" if st.transform == "abs" else ""
    out["detail"] = (f"{tag}{st.a}{tag} - {tag}{st.b}{tag} = {c['difference'] * scale:+.2f} "
                     f"[{lo * scale:+.2f}, {hi * scale:+.2f}] {unit}").rstrip()
    if st.kind == "similar":
        out["verdict"] = "contradicts" if c["separated"] else "consistent"
    elif lo > 0:
        out["verdict"] = "confirms"
    elif hi < 0:
        out["verdict"] = "contradicts"
    else:
        out["verdict"] = "cannot decide"
        out["needed"] = c["needed"]
    return out


def judge_all(doc: dict) -> list[dict]:
    return [judge(st, doc["observables"]) for st in STATEMENTS]


TABLE = (("twist_cycles", "twist cycles", 1.0, ""), ("twist_cycles_before_bore", "cycles before the bore", 1.0, ""),
         ("mean_amplitude", "mean amplitude", 1e3, "mm"), ("first_amplitude", "first amplitude", 1e3, "mm"),
         ("first_trough", "first trough", 1e3, "mm"), ("mean_wrap_angle", "wrap angle", 1.0, "deg"),
         ("bore_entry", "in the bore from", 1e3, "ms"), ("helical_end_speed", "end speed, helical phase", 1.0, "m/s"))


def ensemble_table(doc: dict) -> str:
    """Mean +- sd and the 95 % interval of the mean of each observable, one column per condition
    ("(n/N)": defined in n of the N realisations), and P(best) by twist cycles and mean amplitude."""
    vals = doc["observables"]
    conds = sorted(vals)
    lines = ["| observable | " + " | ".join(conds) + " |", "|---|" + "---:|" * len(conds)]
    for key, label, scale, unit in TABLE:
        cells = []
        for c in conds:
            x = _sample(vals, c, key, "")
            if len(x) < 2:
                cells.append(f"({len(x)}/{len(vals[c])})")
                continue
            lo, hi = stats.t_interval(x, CONFIDENCE)
            part = "" if len(x) == len(vals[c]) else f" ({len(x)}/{len(vals[c])})"
            cells.append(f"{np.mean(x) * scale:.2f} +-{np.std(x, ddof=1) * scale:.2f} "
                         f"[{lo * scale:.2f}, {hi * scale:.2f}]{part}")
        lines.append(f"| {label}{' (' + unit + ')' if unit else ''} | " + " | ".join(cells) + " |")
    for key, label in (("twist_cycles", "P(best) by twist cycles"), ("mean_amplitude", "P(best) by mean amplitude")):
        samples = {c: _sample(vals, c, key, "") for c in conds}
        if all(len(v) > 1 for v in samples.values()):
            pb = stats.prob_best(samples, higher_is_better=True)
            lines.append(f"| {label} | " + " | ".join(f"{pb[c]:.2f}" for c in conds) + " |")
    return "\n".join(lines) + "\n"


def markdown(doc: dict) -> str:
    """The ensemble table and the statements table of the merged sweeps (:func:`load`)."""
    lines = [f"{realisations_text(doc['realisations'])}; mean +- sd [95 % interval of the mean].", "",
             ensemble_table(doc),
             "| seed | statement | ensemble | verdict |", "|---|---|---|---|"]
    for r in judge_all(doc):
        st = r["statement"]
        verdict = r["verdict"] + (f" (about {r['needed']} realisations would decide)" if r.get("needed") else "")
        lines.append(f"| {st.where} | {st.text} | {r['detail']} | {verdict} |")
    return "\n".join(lines) + "\n"


# what the runs of one condition must share to be merged from several sweeps into one ensemble
SAME_SCENE = ("field", "beads", "timestep_s", "planned_interval_s")


def _indices(d: dict, c: str) -> list[int]:
    """The realisation numbers of condition c's runs in sweep.json d."""
    k0 = d.get("first_realisation", 0)
    return [int(r.get("realisation", k0 + i)) for i, r in enumerate(d["runs"].get(c, []))] or \
        list(range(k0, k0 + len(d["observables"][c])))


def load(*folders: str | pathlib.Path) -> dict:
    """The observables of one or several sweep folders (``sweep.json``), merged by condition: a
    study run as several sweeps (e.g. while CFD fields are still being made), or an ensemble
    extended by a sweep with ``--first-realisation``. The sweeps must have the same perturbation;
    a condition in several sweeps must have other realisation numbers in each and the same scene
    (field, beads, time step, duration). ``realisations`` is the count per condition."""
    doc: dict = {"observables": {}, "runs": {}}
    seen: dict[str, set[int]] = {}
    for folder in folders:
        p = pathlib.Path(folder) / "sweep.json"
        if not p.is_file():
            raise FileNotFoundError(f"{folder} has no sweep.json: run 'python -m vortexfiber sweep --realisations N "
                                    f"--out {folder}' first")
        d = json.loads(p.read_text())
        if "perturbation" in doc and d["perturbation"] != doc["perturbation"]:
            raise ValueError(f"{folder}: its perturbation ({d['perturbation']}) differs from the other sweeps' "
                             f"({doc['perturbation']})")
        doc["perturbation"] = d["perturbation"]
        for c, rows in d["observables"].items():
            ks = _indices(d, c)
            twice = seen.setdefault(c, set()) & set(ks)
            if twice:
                raise ValueError(f"{folder}: condition {c} realisation(s) {', '.join(map(str, sorted(twice)))} "
                                 f"already in another sweep (run it with --first-realisation past them)")
            runs = d["runs"].get(c, [])
            for key in SAME_SCENE:
                old = {r.get(key) for r in doc["runs"].get(c, [])}
                new = {r.get(key) for r in runs}
                if old and new and old != new:
                    raise ValueError(f"{folder}: condition {c} has {key} {sorted(map(str, new))}, the other "
                                     f"sweep(s) {sorted(map(str, old))}: not one ensemble")
            seen[c] |= set(ks)
            doc["observables"].setdefault(c, []).extend(rows)
            doc["runs"].setdefault(c, []).extend(runs)
    doc["realisations"] = {c: len(rows) for c, rows in doc["observables"].items()}
    return doc


def realisations_text(counts: dict[str, int]) -> str:
    """'24 realisations per condition', or the count of each condition where they differ."""
    if len(set(counts.values())) == 1:
        return f"{next(iter(counts.values()))} realisations per condition"
    return "realisations per condition: " + ", ".join(f"{c} {n}" for c, n in sorted(counts.items()))


# the seed's figure groups: one dimension varied about B
GROUPS = {"H": "ABC", "D": "BDE", "theta": "BFG"}


def cycle_figures(doc: dict, folder: str | pathlib.Path) -> list[pathlib.Path]:
    """Wrap angle and amplitude per twist cycle with 95 % intervals for each of the seed's groups
    (Figs. 19, 21, 23), from the runs recorded in the sweeps (no re-analysis)."""
    from types import SimpleNamespace

    from . import plot

    folder = pathlib.Path(folder)
    out = []
    for name, conds in GROUPS.items():
        ens = {c: [SimpleNamespace(cycles=r["free_end"]["cycles"], n_cycles=r["free_end"]["n_cycles"])
                   for r in doc["runs"][c]] for c in conds if c in doc["runs"]}
        if ens:
            out.append(plot.ensemble_cycles(ens, folder / f"study_cycles_{name}.png"))
    return out
