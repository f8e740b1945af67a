"""Many written scene folders as one MPI job split into LAMMPS partitions (docs/nozzle_scene.md,
"Sweeps on MPI partitions"): ``mpirun -np N lmp -partition Nx1 -in driver.in``, one rank per
partition. The runs form a queue (a ``uloop`` variable shared by the partitions): each partition
takes the next run, changes into its folder, opens the folder's own log, ``include``s the
folder's input, then ``clear``s LAMMPS and deletes the input's variables, so the next run starts
as in a new ``lmp`` process, and takes the next run until none is left.

The driver files stay in ``root`` (default ``<sweep>/partitions``): ``driver.in``, one
``run_<k>.in`` per run and ``log.lammps`` (LAMMPS's universe log).
A run that stops LAMMPS stops every partition (LAMMPS aborts the MPI job): :class:`PartitionError`
then names each folder that failed, with the last lines of its log, and those interrupted or
never started."""
from __future__ import annotations

import numbers
import pathlib
import re
import time
from typing import Callable, Sequence

from .progress import run_process
from .run import _venv_tool

FOLDER = "partitions"                  # the driver's folder inside a sweep
DRIVER = "driver.in"
QUEUE = "vf_run"                       # the uloop variable: the number of the run a partition takes
LOCK_FILES = ("tmp.lammps.variable", "tmp.lammps.variable.lock")   # the queue's files (LAMMPS's names)
TAIL = 12                              # log lines shown for a failed run
_NEXT = re.compile(r"Increment via next: value (\d+) on partition (\d+)")
_VARIABLE = re.compile(r"^\s*variable\s+(\S+)\s+(?!delete\b)\S+", re.MULTILINE)


class PartitionError(RuntimeError):
    """Runs of an MPI partition job that did not complete (the message names their folders)."""


def check_partitions(partitions, runs: int) -> int:
    """The number of partitions: ``ValueError`` unless it is a whole number from 1 to ``runs``
    (LAMMPS gives every partition a run at the start, so it cannot have more partitions than runs)."""
    if isinstance(partitions, bool) or not isinstance(partitions, numbers.Integral) or partitions < 1:
        raise ValueError(f"mpi (MPI partitions) must be a whole number >= 1, got {partitions!r}")
    if partitions > runs:
        raise ValueError(f"mpi {partitions} is more MPI partitions than runs ({runs}): every partition needs a run "
                         f"to start with; use mpi (--mpi) {runs} or fewer")
    return int(partitions)


def input_variables(script: str | pathlib.Path) -> list[str]:
    """The names of the variables an input script defines (deleted after its run)."""
    return list(dict.fromkeys(_VARIABLE.findall(pathlib.Path(script).read_text())))


def _quoted(path: pathlib.Path) -> str:
    """A path as one LAMMPS argument: triple quotes keep blanks, '#' and '$' as they are."""
    text = str(path.resolve())
    if '"""' in text or "\n" in text:
        raise ValueError(f"folder {text!r}: a path with triple quotes or a line break cannot be named in a LAMMPS "
                         f"input")
    return f'"""{text}"""'


def write_driver(root: str | pathlib.Path, folders: Sequence[str | pathlib.Path], input: str = "in.nozzle",
                 log: str = "log.lammps") -> pathlib.Path:
    """Write ``root/driver.in`` and ``root/run_<k>.in`` (k = 1 .. len(folders)) to run
    ``folder/input`` in each folder with its log ``folder/log``; returns the driver's path.
    ``ValueError`` for a folder without that input, or whose input uses the queue's name."""
    root = pathlib.Path(root)
    root.mkdir(parents=True, exist_ok=True)
    width = len(str(len(folders)))
    for k, folder in enumerate(folders, start=1):
        folder = pathlib.Path(folder)
        script = folder / input
        if not script.is_file():
            raise ValueError(f"folder {folder} has no LAMMPS input {input}")
        names = input_variables(script)
        if QUEUE in names:
            raise ValueError(f"{script} defines the variable {QUEUE}, which the partition driver uses for its queue")
        lines = [f"# run {k} of {len(folders)}: {folder}",
                 f"shell cd {_quoted(folder)}",
                 f"log {log}",
                 f"include {input}",
                 "log none",
                 "clear",
                 *(f"variable {n} delete" for n in names),
                 f"shell cd {_quoted(root)}"]          # the queue's files are in root
        (root / f"run_{k:0{width}d}.in").write_text("\n".join(lines) + "\n")
    driver = root / DRIVER
    driver.write_text("\n".join([
        f"# {len(folders)} runs on MPI partitions, written by vortexfiber.partitions (docs/nozzle_scene.md). In this",
        f"# folder: mpirun -np N lmp -partition Nx1 -plog none -pscreen none -in {DRIVER}   (1 <= N <= {len(folders)})",
        "# Each partition takes the next run of the queue; the plug-in is loaded at start-up and stays",
        "# loaded through clear.",
        f"variable {QUEUE} uloop {len(folders)} pad",
        "label next_run",
        f"include run_${{{QUEUE}}}.in",
        f"next {QUEUE}",
        "jump SELF next_run",
    ]) + "\n")
    return driver


def _tail(path: pathlib.Path, n: int = TAIL) -> str:
    lines = path.read_text(errors="replace").splitlines()[-n:] if path.is_file() else []
    return "\n".join("    " + ln for ln in lines) or "    (empty)"


def run_folders(root: str | pathlib.Path, folders: Sequence[str | pathlib.Path], partitions: int,
                input: str = "in.nozzle", log: str = "log.lammps", done: str = "NOZZLE_SCENE_DONE",
                on_done: Callable[[int, float, int], None] | None = None,
                timeout: float | None = None) -> list[float]:
    """Run ``folder/input`` in every folder as one MPI job of ``partitions`` partitions of one
    rank (:func:`write_driver` into ``root``). A run has completed when a line of its log starts
    with ``done`` (what its input prints last).
    ``on_done(k, seconds, partition)`` is called as run k (index into ``folders``) ends.
    Returns each run's wall time (s, from the job's start or the end of the partition's previous
    run to the end of the run). ``PartitionError`` unless every run completed and mpirun ended
    cleanly."""
    folders = [pathlib.Path(f) for f in folders]
    n = check_partitions(partitions, len(folders))
    root = pathlib.Path(root)
    driver = write_driver(root, folders, input, log)
    for f in folders:
        (f / log).unlink(missing_ok=True)                # completion is read from the new logs
    cmd = [_venv_tool("mpirun"), "-np", str(n), _venv_tool("lmp"), "-partition", f"{n}x1", "-plog", "none",
           "-pscreen", "none", "-nonbuf", "-log", "log.lammps", "-in", driver.name]
    t0 = time.perf_counter()
    current = {p: p for p in range(n)}                   # partition -> index of the run it has
    started = {p: t0 for p in range(n)}
    times = [float("nan")] * len(folders)

    def line(text: str) -> None:
        m = _NEXT.search(text)
        if not m:
            return
        nxt, p = int(m.group(1)) - 1, int(m.group(2))
        k, now = current[p], time.perf_counter()
        times[k] = now - started[p]
        current[p], started[p] = nxt, now
        if on_done:
            on_done(k, times[k], p)

    try:
        proc = run_process(cmd, line, cwd=root, timeout=timeout)
    finally:
        for name in LOCK_FILES:
            (root / name).unlink(missing_ok=True)
    problems = []
    for f in folders:
        text = (f / log).read_text(errors="replace") if (f / log).is_file() else None
        if text is None:
            problems.append(f"  {f}: not started")
        elif re.search(f"^{re.escape(done)}", text, re.MULTILINE):     # printed (the echoed command starts "print")
            continue
        elif re.search(r"^ERROR", text, re.MULTILINE):
            problems.append(f"  {f}: FAILED; the last lines of {f / log}:\n{_tail(f / log)}")
        else:
            problems.append(f"  {f}: interrupted (a failure in one partition stops all); the last lines of "
                            f"{f / log}:\n{_tail(f / log, 3)}")
    if problems or proc.returncode != 0:
        ended = "\n".join((proc.stdout + proc.stderr).strip().splitlines()[-5:])
        raise PartitionError(f"LAMMPS on {n} MPI partitions: {len(problems)} of {len(folders)} runs did not complete "
                             f"(mpirun exit code {proc.returncode}, in {root}: {' '.join(cmd)})\n"
                             + "\n".join(problems) + (f"\nmpirun's last output:\n{ended}" if ended else ""))
    return times
