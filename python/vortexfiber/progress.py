"""Progress of long runs on the terminal (docs/progress.md): a LAMMPS run's step, simulated time,
steps per second and time left, read from its thermo lines as they are printed; in a sweep one
line per running job and a bar of the finished runs.

Every runner takes ``progress``: ``None`` (default) shows it only when ``sys.stdout`` is a
terminal, ``False`` never, ``True`` always on ``sys.stdout``, a text stream always on that
stream. Off, nothing extra is printed and the runs go as without this module."""
from __future__ import annotations

import contextlib
import pathlib
import queue
import re
import subprocess
import sys
import threading
import time
from typing import Callable, Iterator, Sequence, TextIO

from tqdm import tqdm

_HEADER = re.compile(r"^\s*Step\s")


def output(progress: bool | TextIO | None = None) -> TextIO | None:
    """The stream to show progress on, or None for none (see the module's docstring)."""
    if progress is None:
        try:
            return sys.stdout if sys.stdout.isatty() else None
        except (AttributeError, ValueError):      # a replaced or closed stdout
            return None
    if progress is False:
        return None
    return sys.stdout if progress is True else progress


class ThermoParser:
    """Reads LAMMPS screen or log lines one at a time and keeps the last row of the thermo
    table: ``step`` (and ``time`` with a Time column). Warnings and other messages between the
    rows, rows of another length and lines after "Loop time" are passed over."""

    def __init__(self) -> None:
        self.columns: list[str] | None = None
        self.step: int | None = None
        self.time: float | None = None
        self.reading = False

    def feed(self, line: str) -> bool:
        """Read one line; True if it was a thermo row."""
        if _HEADER.match(line):
            self.columns, self.reading = line.split(), True
            return False
        if line.startswith("Loop time"):
            self.reading = False
            return False
        parts = line.split()
        if not self.reading or len(parts) != len(self.columns):
            return False
        try:
            row = dict(zip(self.columns, (float(p) for p in parts)))
        except ValueError:
            return False
        self.step = int(row["Step"])
        self.time = row.get("Time")
        return True


def steps_per_second(step0: int, t0: float, step: int, t: float) -> float | None:
    """The mean rate between two (step, wall clock) readings; None before any time passed."""
    return (step - step0) / (t - t0) if t > t0 and step > step0 else None


def time_left(step: int, nsteps: int, rate: float | None) -> float | None:
    """Wall time (s) to reach ``nsteps`` from ``step`` at ``rate`` steps/s; None without a rate."""
    return None if not rate else max(nsteps - step, 0) / rate


def simulated(t: float) -> str:
    """A simulated time with a readable unit."""
    return f"{t * 1e6:.1f} us" if abs(t) < 1e-3 else f"{t * 1e3:.3f} ms" if abs(t) < 1 else f"{t:.4g} s"


def _bar(stream: TextIO, total: int | None, desc: str, position: int | None = None, unit: str = "steps") -> tqdm:
    return tqdm(total=total, desc=desc, file=stream, position=position, leave=position is None, disable=False,
                mininterval=0.5, dynamic_ncols=True,
                bar_format="{desc} {percentage:3.0f}%|{bar:20}| {n_fmt}/{total_fmt} " + unit + "{postfix}")


class RunProgress:
    """The progress line of one LAMMPS run of ``nsteps`` steps of ``dt`` s: feed it the run's
    output lines (:meth:`feed`). ``bar``: a tqdm bar to draw on (a sweep's line) instead of a
    new one on ``stream``."""

    def __init__(self, nsteps: int, dt: float, label: str = "LAMMPS", stream: TextIO | None = None,
                 bar: tqdm | None = None, clock: Callable[[], float] = time.monotonic) -> None:
        self.nsteps, self.dt, self.clock = int(nsteps), float(dt), clock
        self.parser = ThermoParser()
        self._own = bar is None
        self.bar = _bar(stream or sys.stdout, self.nsteps, label) if bar is None else bar
        self._first: tuple[int, float] | None = None     # first row seen: the rate leaves the set-up out
        self.status = ""

    def feed(self, line: str) -> None:
        if self.parser.feed(line):
            self.update(self.parser.step, self.clock())

    def update(self, step: int, now: float) -> None:
        if self._first is None:
            self._first = (step, now)
        rate = steps_per_second(*self._first, step, now)
        left = time_left(step, self.nsteps, rate)
        self.status = (f"t {simulated(step * self.dt)}, "
                       + ("- steps/s" if rate is None else f"{rate:.3g} steps/s")
                       + ", left " + ("-" if left is None else tqdm.format_interval(left)))
        self.bar.set_postfix_str(self.status, refresh=False)
        self.bar.update(step - self.bar.n)

    def close(self) -> None:
        if self._own:
            self.bar.close()


def for_run(progress: bool | TextIO | None, nsteps: int, dt: float, label: str = "LAMMPS") -> RunProgress | None:
    """A :class:`RunProgress` if progress is on (:func:`output`), else None."""
    stream = output(progress)
    return None if stream is None else RunProgress(nsteps, dt, label, stream)


class SweepProgress:
    """The display of a sweep: a bar of the finished runs and one line per running job (``jobs``
    lines, reused as jobs finish)."""

    def __init__(self, runs: int, jobs: int, stream: TextIO) -> None:
        self.stream = stream
        self.done = _bar(stream, runs, "runs done", position=0, unit="runs")
        self.lines = [_bar(stream, 1, "(waiting)", position=k + 1) for k in range(min(jobs, runs))]
        self._free: queue.Queue[tqdm] = queue.Queue()
        for b in self.lines:
            self._free.put(b)

    @contextlib.contextmanager
    def job(self, label: str, nsteps: int, dt: float) -> Iterator[RunProgress]:
        """The progress of one run on a free line; counted as done when the block ends."""
        bar = self._free.get()
        bar.reset(total=nsteps)
        bar.set_description_str(label, refresh=False)
        bar.set_postfix_str("", refresh=False)
        try:
            yield RunProgress(nsteps, dt, label, bar=bar)
        finally:
            bar.set_description_str(f"{label} (ended)")
            self.done.update(1)
            self._free.put(bar)

    def write(self, message: str) -> None:
        """A message above the bars."""
        tqdm.write(message, file=self.stream)

    def close(self) -> None:
        for b in self.lines[::-1]:
            b.close()
        self.done.close()


def for_sweep(progress: bool | TextIO | None, runs: int, jobs: int) -> SweepProgress | None:
    stream = output(progress)
    return None if stream is None else SweepProgress(runs, jobs, stream)


def run_process(cmd: Sequence[str], on_line: Callable[[str], None], cwd=None,
                timeout: float | None = None) -> subprocess.CompletedProcess:
    """Like ``subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)``, handing each
    line of stdout to ``on_line`` as it comes."""
    with subprocess.Popen(list(cmd), cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                          errors="replace", bufsize=1) as p:
        err: list[str] = []
        reader = threading.Thread(target=lambda: err.append(p.stderr.read()), daemon=True)
        reader.start()
        expired = threading.Event()

        def kill() -> None:
            expired.set()
            p.kill()

        killer = threading.Timer(timeout, kill) if timeout is not None else None
        if killer:
            killer.start()
        out = []
        try:
            for line in p.stdout:
                out.append(line)
                on_line(line)
            p.wait()
        finally:
            if killer:
                killer.cancel()
            reader.join()
    if expired.is_set():
        raise subprocess.TimeoutExpired(list(cmd), timeout, "".join(out), "".join(err))
    return subprocess.CompletedProcess(list(cmd), p.returncode, "".join(out), "".join(err))


@contextlib.contextmanager
def following(log: str | pathlib.Path, display: RunProgress | None, every: float = 0.2) -> Iterator[None]:
    """While the block runs (an in-process LAMMPS run writing ``log``), feed the lines added to
    the log to ``display``; then the rest, and close it. Nothing with ``display`` None."""
    if display is None:
        yield
        return
    stop = threading.Event()

    def tail() -> None:
        pos, rest = 0, b""
        while True:
            last = stop.is_set()
            try:
                with open(log, "rb") as f:
                    f.seek(pos)
                    chunk = f.read()
                    pos = f.tell()
            except FileNotFoundError:
                chunk = b""
            *lines, rest = (rest + chunk).split(b"\n")
            for line in lines:
                display.feed(line.decode(errors="replace"))
            if last:
                break
            stop.wait(every)

    t = threading.Thread(target=tail, daemon=True)
    t.start()
    try:
        yield
    finally:
        stop.set()
        t.join()
        display.close()
