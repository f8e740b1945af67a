"""Mesh, solve and export one nozzle case, resumable: each finished stage leaves a marker
``.done-<stage>`` in the case folder and is skipped on the next call; the solver restarts from its
latest written iteration (``startFrom latestTime``)."""
from __future__ import annotations

import json
import math
import pathlib
import re
import shutil
import time
from dataclasses import dataclass, field

import numpy as np

from . import foam
from .. import geometry
from .. import progress as vf_progress
from . import case as vf_case
from .case import OPEN, CFDError, CaseSettings


def _done(case: pathlib.Path, stage: str) -> bool:
    return (case / f".done-{stage}").exists()


def _mark(case: pathlib.Path, stage: str, info: dict | None = None) -> None:
    (case / f".done-{stage}").write_text(json.dumps(info or {}, indent=1) + "\n")


def _info(case: pathlib.Path, stage: str) -> dict:
    p = case / f".done-{stage}"
    return json.loads(p.read_text()) if p.exists() else {}


def settings_of(case: pathlib.Path) -> CaseSettings:
    meta = json.loads((case / "vortexfiber-case.json").read_text())
    return CaseSettings(**meta["settings"])


# ------------------------------------------------------------------------------ mesh
def check_mesh_log(text: str) -> dict:
    """Numbers and verdict of a checkMesh log."""
    out: dict = {}
    m = re.search(r"^\s*cells:\s+(\d+)", text, re.M)
    out["cells"] = int(m.group(1)) if m else None
    for key, pat in (("hexahedra", r"hexahedra:\s+(\d+)"), ("polyhedra", r"polyhedra:\s+(\d+)")):
        m = re.search(pat, text)
        out[key] = int(m.group(1)) if m else None
    m = re.search(r"Mesh non-orthogonality Max:\s*([\d.eE+-]+)", text)
    out["max_non_orthogonality"] = float(m.group(1)) if m else None
    m = re.search(r"Max skewness = ([\d.eE+-]+)", text)
    out["max_skewness"] = float(m.group(1)) if m else None
    m = re.search(r"Total volume = ([\d.eE+-]+?)\.?\s", text)
    out["volume_m3"] = float(m.group(1)) if m else None
    m = re.search(r"Failed (\d+) mesh checks", text)
    out["failed_checks"] = int(m.group(1)) if m else 0
    out["ok"] = "Mesh OK." in text and out["failed_checks"] == 0
    return out


def mesh(case: pathlib.Path, nprocs: int, say=print) -> dict:
    if _done(case, "mesh"):
        return _info(case, "mesh")
    t0 = time.perf_counter()
    for d in case.glob("processor*"):
        shutil.rmtree(d)
    say("mesh: blockMesh, surfaceFeatureExtract ...")
    foam.run(case, "blockMesh")
    foam.run(case, "surfaceFeatureExtract")
    say(f"mesh: snappyHexMesh on {nprocs} rank(s) ...")
    if nprocs > 1:
        foam.run(case, "decomposePar", ["-force"])
        foam.run(case, "snappyHexMesh", ["-overwrite"], nprocs=nprocs)
        foam.run(case, "reconstructParMesh", ["-constant"])
        for d in case.glob("processor*"):
            shutil.rmtree(d)
    else:
        foam.run(case, "snappyHexMesh", ["-overwrite"])
    log = foam.run(case, "checkMesh", ["-constant"])
    chk = check_mesh_log(log.read_text(errors="replace"))
    if not chk["ok"] or not chk["cells"]:
        raise CFDError(f"checkMesh: the mesh of {case} fails {chk['failed_checks']} check(s); last lines of "
                       f"{log.name}:\n{foam.tail(log)}")
    patches = _patch_faces(case)
    missing = [p for p in ("housing", "spindle", "jet_inlet", *OPEN) if not patches.get(p)]
    if missing:
        raise CFDError(f"snappyHexMesh: the mesh of {case} has no faces on the patches {', '.join(missing)} "
                       f"(patches: {patches}); the surface was not snapped")
    foam.run(case, "topoSet")
    chk["patch_faces"] = patches
    chk["seconds"] = time.perf_counter() - t0
    say(f"mesh: {chk['cells']} cells ({chk['hexahedra']} hex, {chk['polyhedra']} polyhedra), max non-orthogonality "
        f"{chk['max_non_orthogonality']}, {chk['seconds']:.0f} s")
    _mark(case, "mesh", chk)
    return chk


def _patch_faces(case: pathlib.Path) -> dict[str, int]:
    text = (case / "constant" / "polyMesh" / "boundary").read_text(errors="replace")
    out = {}
    for m in re.finditer(r"\n\s*(\w+)\s*\{[^}]*?nFaces\s+(\d+);", text):
        out[m.group(1)] = int(m.group(2))
    return out


# ------------------------------------------------------------------------------ monitors
def _dat(case: pathlib.Path, name: str, fname: str) -> np.ndarray:
    """Rows (time, values...) of a function object's output over all restarts (later wins)."""
    rows: dict[float, list[float]] = {}
    base = case / "postProcessing" / name
    if not base.is_dir():
        return np.zeros((0, 2))
    for sub in sorted(base.iterdir(), key=lambda p: float(p.name) if re.match(r"^[\d.eE+-]+$", p.name) else -1):
        f = sub / fname
        if not f.exists():
            continue
        for line in f.read_text(errors="replace").splitlines():
            if not line.strip() or line.startswith("#"):
                continue
            vals = [float(v) for v in line.replace("(", " ").replace(")", " ").split()]
            rows[vals[0]] = vals
    if not rows:
        return np.zeros((0, 2))
    w = max(len(v) for v in rows.values())
    return np.array([v + [math.nan] * (w - len(v)) for _, v in sorted(rows.items())], float)


@dataclass
class Monitors:
    iteration: np.ndarray
    tip_speed: np.ndarray       # volume average of |U| over the 1 mm above the spindle inlet face
    plane_speed: np.ndarray     # area average of |U| on the plane 0.5 mm above it
    flux: dict[str, np.ndarray] = field(default_factory=dict)   # m^3/s out of the domain (phi sums)
    sections: dict[float, np.ndarray] = field(default_factory=dict)  # y (mm): area average of |U| on the section

    @classmethod
    def read(cls, case: pathlib.Path) -> "Monitors":
        tz = _dat(case, "tipZoneSpeed", "volFieldValue.dat")
        tp = _dat(case, "tipPlaneSpeed", "surfaceFieldValue.dat")
        fl = {p: _dat(case, f"flux_{p}", "surfaceFieldValue.dat") for p in ("jet_inlet", *OPEN)}
        its = tz[:, 0] if len(tz) else np.zeros(0)
        n = len(its)
        for a in [tp, *fl.values()]:
            n = min(n, len(a))
        its = its[:n]

        def col(a: np.ndarray) -> np.ndarray:
            if len(a) == 0:
                return np.full(n, math.nan)
            d = {r[0]: r[1] for r in a}
            return np.array([d.get(t, math.nan) for t in its])

        secs = {y: _dat(case, vf_case.section_monitor_name(y), "surfaceFieldValue.dat") for y in vf_case.SECTIONS_MM}
        return cls(its, col(tz), col(tp), {p: col(a) for p, a in fl.items()},
                   {y: col(a) for y, a in secs.items() if len(a)})

    def section_intervals(self, since: float, batches: int = 5) -> dict[str, dict] | None:
        """Per cross-section (key: y in mm as text, as JSON reads it back): the mean of the
        monitored area average of |U| over the iterations after ``since`` and the half-width of
        its 95 % interval from ``batches`` consecutive batch means (Student t), the spread an
        averaging window of that length leaves on a section mean. None for cases without section
        monitors over the whole window or with fewer than 2 iterations per batch."""
        from scipy import stats

        w = self.iteration > since
        if not self.sections or w.sum() < 2 * batches:
            return None
        out = {}
        for y, a in self.sections.items():
            v = a[w]
            if not np.all(np.isfinite(v)):
                return None         # the section monitor started after the window (a case continued)
            m = np.array([b.mean() for b in np.array_split(v, batches)])
            hw = stats.t.ppf(0.975, batches - 1) * m.std(ddof=1) / math.sqrt(batches)
            out[str(float(y))] = {"mean": float(v.mean()), "half_width_95": float(hw), "iterations": int(w.sum()),
                             "batches": batches}
        return out

    def window(self, last: int) -> np.ndarray:
        return self.iteration > self.iteration[-1] - last if len(self.iteration) else np.zeros(0, bool)

    def imbalance(self, last: int = 100) -> float:
        """|sum of patch fluxes| / inflow, averaged over the last iterations."""
        w = self.window(last)
        tot = sum(np.nanmean(a[w]) for a in self.flux.values())
        inflow = -sum(min(np.nanmean(a[w]), 0.0) for a in self.flux.values())
        return abs(tot) / inflow if inflow > 0 else math.inf

    def speed_change(self, last: int = 100, since: float | None = None, smooth: int = 50) -> float:
        """Relative change of the characteristic speed over the last ``last`` iterations. With
        ``since`` (the first averaged iteration): of its running mean from there, i.e. of the
        averaged field that is exported; else of ``smooth``-iteration means at both ends."""
        it, s = self.iteration, self.tip_speed
        if len(it) == 0:
            return math.inf
        if since is not None:
            if it[-1] - since < 2 * last:
                return math.inf
            now = np.nanmean(s[it > since])
            before = np.nanmean(s[(it > since) & (it <= it[-1] - last)])
            return abs(now - before) / abs(now) if now else math.inf
        if it[-1] - it[0] < last + smooth:
            return math.inf
        end = np.nanmean(s[it > it[-1] - smooth])
        start = np.nanmean(s[(it > it[-1] - last - smooth) & (it <= it[-1] - last)])
        return abs(end - start) / abs(end) if end else math.inf

    def mean(self, a: np.ndarray, last: int) -> float:
        return float(np.nanmean(a[self.window(last)]))


# ------------------------------------------------------------------------------ solve
_RES = re.compile(r"Solving for (\w+), Initial residual = ([\d.eE+-]+|nan|inf)", re.I)


def check_log(log: pathlib.Path, end_time: int) -> int:
    """The last iteration of a solver log; raises CFDError if it diverged (NaN, FPE, fatal error)
    or stopped before ``end_time``."""
    text = log.read_text(errors="replace")
    times = [int(float(t)) for t in re.findall(r"^Time = ([\d.eE+-]+)\s*$", text, re.M)]
    last = times[-1] if times else 0
    bad = re.search(r"Initial residual = (nan|inf)|printStack|Floating point exception(?! trapping)|FOAM FATAL|"
                    r"bounding (k|epsilon), min: -?nan", text, re.I)
    if bad:
        raise CFDError(f"simpleFoam diverged in {log.parent} at iteration {last} ({bad.group(0)!r}); "
                       f"last lines of {log.name}:\n{foam.tail(log)}")
    if last < end_time or "\nEnd" not in text:
        raise CFDError(f"simpleFoam stopped early in {log.parent}: iteration {last} of {end_time}; last lines of "
                       f"{log.name}:\n{foam.tail(log)}")
    return last


def latest_iteration(case: pathlib.Path) -> int:
    dirs = case.glob("processor0/[0-9]*") if (case / "processor0").is_dir() else case.glob("[0-9]*")
    its = [int(float(d.name)) for d in dirs if re.match(r"^\d+$", d.name)]
    return max(its, default=0)


def _source_case(case: pathlib.Path, initial_from: str | pathlib.Path) -> pathlib.Path:
    """The finished case of another ``vortexfiber cfd`` folder of the same nozzle, to start from."""
    src = pathlib.Path(initial_from).resolve()
    src = src / "case" if (src / "case").is_dir() else src
    if not (src / ".done-solve").exists() or not (src / "vortexfiber-case.json").exists():
        raise CFDError(f"initial_from {initial_from}: not a finished 'vortexfiber cfd' folder (no case/.done-solve)")
    mine = json.loads((case / "vortexfiber-case.json").read_text())["nozzle"]
    theirs = json.loads((src / "vortexfiber-case.json").read_text())["nozzle"]
    if mine != theirs:
        raise CFDError(f"initial_from {initial_from}: its nozzle differs from this case's; map only between meshes of "
                       "the same nozzle")
    if not any(d.is_dir() and re.match(r"^\d+$", d.name) and d.name != "0" for d in src.iterdir()):
        raise CFDError(f"initial_from {initial_from}: no reconstructed solution in {src} (run its export first)")
    return src


def _mapping_source(case: pathlib.Path, src: pathlib.Path) -> pathlib.Path:
    """A view of ``src`` (links) whose latest time holds only the solved fields of ``0.orig``:
    mapFields 1912 maps every field it finds and crashes on function-object fields such as
    mag(U). Absolute: OpenFOAM runs in the case folder, a relative ``case`` would not resolve there."""
    latest = max((d for d in src.iterdir() if d.is_dir() and re.match(r"^\d+$", d.name)), key=lambda d: int(d.name))
    view = case.resolve() / "mapsource"
    if view.exists():
        shutil.rmtree(view)
    (view / latest.name).mkdir(parents=True)
    for part in ("constant", "system"):
        (view / part).symlink_to(src / part)
    for f in (case / "0.orig").iterdir():
        if (latest / f.name).exists():
            (view / latest.name / f.name).symlink_to(latest / f.name)
    return view


def _prepare_fields(case: pathlib.Path, nprocs: int, initial_from: str | pathlib.Path | None = None) -> None:
    """Time 0 from 0.orig; with ``initial_from``, U, p, k, epsilon and nut mapped from the latest
    solution of another mesh of the same nozzle (``mapFields -consistent``), e.g. a fine mesh from
    the medium one: it starts from a developed flow instead of rest."""
    if (case / "0").exists():
        shutil.rmtree(case / "0")
    shutil.copytree(case / "0.orig", case / "0")
    for d in case.glob("processor*"):
        shutil.rmtree(d)
    if initial_from is not None:
        src = _mapping_source(case, _source_case(case, initial_from))
        try:
            foam.run(case, "mapFields", [str(src), "-consistent", "-sourceTime", "latestTime"])
        except CFDError:    # mapFields 1912 can crash (seen: 662k onto 1.1M cells); the AMI mapper works
            shutil.rmtree(case / "0")
            shutil.copytree(case / "0.orig", case / "0")
            foam.run(case, "mapFieldsPar", [str(src), "-consistent", "-sourceTime", "latestTime"])
        shutil.rmtree(src)
        keep = {f.name for f in (case / "0.orig").iterdir()}
        for f in (case / "0").iterdir():      # mapped averages and function-object fields: start afresh
            if f.name not in keep:
                f.unlink()
    if nprocs > 1:
        foam.run(case, "decomposePar", ["-force"])


def extend(case: pathlib.Path, more: int) -> int:
    """Run ``more`` iterations past the current end; fieldAverage carries on from its start."""
    meta_p = case / "vortexfiber-case.json"
    meta = json.loads(meta_p.read_text())
    s = CaseSettings(**meta["settings"])
    s.iterations += more
    s.average_last += more          # the average keeps its start and grows
    meta["settings"]["iterations"] = s.iterations
    meta["settings"]["average_last"] = s.average_last
    meta_p.write_text(json.dumps(meta, indent=1) + "\n")
    (case / "system" / "controlDict").write_text(vf_case.control(s))
    (case / ".done-solve").unlink(missing_ok=True)
    return s.iterations


def new_window(out: pathlib.Path, more: int, say=print) -> int:
    """Continue a finished ``vortexfiber cfd`` folder by ``more`` iterations in a new averaging
    window: the exported mean is of these iterations only. The previous window's field, summary
    and figures move to ``out/window-<n>``; the averaged fields of the latest solution are removed
    so that ``fieldAverage<n+1>`` starts afresh. Returns the new iteration count."""
    case = out / "case"
    if not (_done(case, "export") and (out / "summary.json").exists()):
        raise CFDError(f"{out}: --more needs a finished case (solved and exported); run it to the end first")
    if more < 200:
        raise CFDError(f"--more {more}: a new averaging window needs at least 200 iterations (convergence is "
                       f"judged on the change over its last 100)")
    meta_p = case / "vortexfiber-case.json"
    meta = json.loads(meta_p.read_text())
    s = CaseSettings(**meta["settings"])
    start = latest_iteration(case)
    if start != s.iterations:
        raise CFDError(f"{case}: the latest solution is at iteration {start}, not at the case's end {s.iterations}")
    arch = out / f"window-{s.window}"
    arch.mkdir(exist_ok=False)
    for f in ["field.npz", "summary.json", "summary.txt", *(p.name for p in out.glob("speed_*.png"))]:
        shutil.move(out / f, arch / f)
    s.iterations += more
    s.average_last = more
    s.window += 1
    meta["settings"] = {**meta["settings"], "iterations": s.iterations, "average_last": s.average_last,
                        "window": s.window}
    nozzle = geometry.Nozzle(**meta["nozzle"])
    read = list(case.glob(f"processor*/{start}")) or [case / str(start)]     # what the solver restarts from
    for d in read:
        for f in d.glob("*Mean"):
            f.unlink()
    (case / "system" / "monitors").write_text(vf_case.monitors(nozzle, start, s.window))
    (case / "system" / "controlDict").write_text(vf_case.control(s))
    meta_p.write_text(json.dumps(meta, indent=1) + "\n")
    for stage in ("solve", "export"):
        (case / f".done-{stage}").unlink(missing_ok=True)
    say(f"cfd: window {s.window - 1} kept in {arch}; window {s.window}: iterations {start}..{s.iterations}")
    return s.iterations


def solve(case: pathlib.Path, nprocs: int, say=print, progress=None, extensions: int = 2,
          more: int = 300, initial_from: str | pathlib.Path | None = None) -> dict:
    """Run simpleFoam to the case's iteration count (from rest, or from ``initial_from``: see
    :func:`_prepare_fields`); while the monitors say it has not converged, run ``more`` iterations
    again, at most ``extensions`` times."""
    info = _solve_once(case, nprocs, say, progress, initial_from)
    for _ in range(extensions):
        if info["converged"]:
            break
        n = extend(case, more)
        say(f"solve: not converged yet (mass imbalance {info['mass_imbalance']:.2%}, tip speed change "
            f"{info['speed_change_last_100']:.2%} over the last 100 iterations): continuing to {n}")
        info = _solve_once(case, nprocs, say, progress)
    return info


def _solve_once(case: pathlib.Path, nprocs: int, say=print, progress=None,
                initial_from: str | pathlib.Path | None = None) -> dict:
    s = settings_of(case)
    if _done(case, "solve"):
        return _info(case, "solve")
    start = latest_iteration(case)
    if start == 0:
        _prepare_fields(case, nprocs, initial_from)
    elif nprocs > 1 and not (case / "processor0").is_dir():
        raise CFDError(f"{case}: cannot resume on {nprocs} ranks from a serial run; delete the case or use --np 1")
    say(f"solve: simpleFoam (realizableKE) on {nprocs} rank(s), iterations {start}..{s.iterations}")
    shown = vf_progress.output(progress)            # where the progress line goes, None: nowhere
    on_tty = shown is not None and shown.isatty()
    state = {"it": start, "res": {}, "speed": math.nan, "t0": time.perf_counter(), "it0": start, "shown": 0.0}

    def on_line(line: str) -> None:
        m = re.match(r"^Time = ([\d.eE+-]+)\s*$", line)
        if m:
            state["it"] = int(float(m.group(1)))
            return
        m = _RES.search(line)
        if m:
            state["res"].setdefault(m.group(1), m.group(2))
            return
        if "volAverage(tipZone) of mag(U)" in line:
            state["speed"] = float(line.split("=")[-1])
        elif line.startswith("ExecutionTime") and shown is not None:
            now = time.perf_counter()
            if now - state["shown"] >= 5.0 or state["it"] == s.iterations:
                done = state["it"] - state["it0"]
                rate = (now - state["t0"]) / max(done, 1)
                left = rate * (s.iterations - state["it"])
                res = " ".join(f"{k} {float(v):.1e}" for k, v in state["res"].items() if k in ("Ux", "p", "k"))
                msg = (f"  it {state['it']:5d}/{s.iterations}  residuals {res}  tip speed {state['speed']:6.1f} m/s  "
                       f"{rate:.2f} s/it  left {left / 60:4.1f} min")
                print("\r" + msg if on_tty else msg, end="" if on_tty else "\n", file=shown, flush=True)
                state["shown"] = now
            state["res"] = {}

    if start < s.iterations:
        log_name = f"log.simpleFoam.{start}"
        try:
            log = foam.run(case, "simpleFoam", nprocs=nprocs, log=log_name, on_line=on_line)
        except CFDError as e:
            raise CFDError(f"simpleFoam failed in {case} at iteration {state['it']}: {e}") from None
        finally:
            if on_tty:
                print(file=shown)
        check_log(log, s.iterations)
    mon = Monitors.read(case)
    if not len(mon.iteration) or mon.iteration[-1] < s.iterations:
        raise CFDError(f"{case}: the monitors end at iteration {mon.iteration[-1] if len(mon.iteration) else 0}, "
                       f"not at {s.iterations}: the solver did not finish")
    conv = convergence(mon, since=s.iterations - s.average_last)
    secs, its = solver_time(case)
    info = {"iterations": s.iterations, "seconds": secs, "seconds_per_iteration": secs / max(its, 1), **conv}
    _mark(case, "solve", info)
    return info


def solver_time(case: pathlib.Path) -> tuple[float, int]:
    """Wall (clock) seconds and iterations of all simpleFoam runs of the case, from their logs."""
    secs, its = 0.0, 0
    for log in case.glob("log.simpleFoam.*"):
        text = log.read_text(errors="replace")
        clock = re.findall(r"ClockTime = ([\d.eE+-]+) s", text)
        times = re.findall(r"^Time = ", text, re.M)
        if clock:
            secs += float(clock[-1])
            its += len(times)
    return secs, its


def convergence(mon: Monitors, last: int = 100, since: float | None = None) -> dict:
    """Mass balance and the change of the (averaged, with ``since``) characteristic speed."""
    if len(mon.iteration) < last:
        raise CFDError("no monitor output (postProcessing/tipZoneSpeed, flux_*): the function objects did not run")
    imb = mon.imbalance(last)
    dv = mon.speed_change(last, since)
    bad = [n for n, a in [("tip speed", mon.tip_speed), *mon.flux.items()] if not np.all(np.isfinite(a[mon.window(last)]))]
    if bad:
        raise CFDError(f"NaN in the monitors {', '.join(bad)} over the last {last} iterations")
    return {"mass_imbalance": imb, "speed_change_last_100": dv, "averaged_from": since,
            "tip_speed_averaged_m_s": float(np.nanmean(mon.tip_speed[mon.iteration > since])) if since else None,
            "tip_speed_m_s": mon.mean(mon.tip_speed, last), "plane_speed_m_s": mon.mean(mon.plane_speed, last),
            "tip_speed_std_m_s": float(np.nanstd(mon.tip_speed[mon.window(last)])),
            "flux_m3_s": {p: mon.mean(a, last) for p, a in mon.flux.items()},
            "section_speeds_monitored_m_s": mon.section_intervals(since) if since is not None else None,
            "converged": bool(imb < 0.005 and dv < 0.01)}
