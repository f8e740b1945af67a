"""The progress display of long runs (vortexfiber.progress): the thermo parser, the time-left
arithmetic, quiet off a terminal, progress lines on a given stream, unchanged results and errors."""
from __future__ import annotations

import io
import json
import pathlib
import re
import sys

import pytest

from vortexfiber import cli, general, progress, run, sweep

REPO = pathlib.Path(__file__).resolve().parents[1]

# LAMMPS screen output of a run that warns between thermo rows, then of one that stops early
OUTPUT = """\
LAMMPS (22 Jul 2025)
Per MPI rank memory allocation (min/avg/max) = 6.1 | 6.1 | 6.1 Mbytes
   Step          Time          f_wall        v_endz
         0   0              0              0.001
       100   1e-06          0              0.00099
WARNING: Fix beadrod: time step 1e-08 is 0.9 of the stable step (src/fix_beadrod.cpp:120)
       200   2e-06          1              0.00098
Loop time of 0.0123 on 1 procs for 200 steps with 50 atoms

Performance: 1.4 ns/day, 17 hours/ns, 16260 timesteps/s
   Step          Time          f_wall        v_endz
       200   2e-06          1              0.00098
       300   3e-06          2              0.00097
ERROR: Fix beadrod: bead speed 512 m/s above speed/max 500 (src/fix_beadrod.cpp:300)
Last command: run ${nsteps}
"""


def parsed(lines):
    p = progress.ThermoParser()
    rows = [(p.step, p.time) for line in lines if p.feed(line)]
    return p, rows


def test_thermo_parser_reads_rows_and_passes_over_the_rest():
    p, rows = parsed(OUTPUT.splitlines())
    assert rows == [(0, 0.0), (100, 1e-6), (200, 2e-6), (200, 2e-6), (300, 3e-6)]
    assert p.step == 300 and p.columns == ["Step", "Time", "f_wall", "v_endz"]   # the run ended early at 300
    p, rows = parsed(OUTPUT.splitlines()[:9])          # up to "Loop time": the lines after it are no rows
    assert rows[-1] == (200, 2e-6) and not p.reading
    assert not p.feed("         1  2  3  4")           # after "Loop time", before a header: not a row
    p, rows = parsed(["   Step   c_ke\n", "  40  1.5\n", "  50  nonsense\n", "  60\n"])
    assert rows == [(40, None)] and p.step == 40       # no Time column; a short or non-numeric line is no row
    assert parsed(["      0   0   0\n"])[1] == []      # rows before any header


def test_rate_and_time_left_arithmetic():
    assert progress.steps_per_second(1000, 10.0, 3000, 14.0) == 500.0
    assert progress.steps_per_second(1000, 10.0, 1000, 10.0) is None
    assert progress.time_left(3000, 8000, 500.0) == 10.0
    assert progress.time_left(9000, 8000, 500.0) == 0.0
    assert progress.time_left(3000, 8000, None) is None
    clock = iter([5.0, 7.0, 9.0]).__next__
    rp = progress.RunProgress(10_000, 1e-8, "x", stream=io.StringIO(), clock=clock)
    for line in ["Step Time\n", "0 0\n"]:
        rp.feed(line)
    assert rp.status == "t 0.0 us, - steps/s, left -"       # the first row: no rate yet (set-up not counted)
    rp.feed("2000 2e-05\n")                                 # 2000 steps in 2 s, 8000 to go
    assert rp.status == "t 20.0 us, 1e+03 steps/s, left 00:08" and rp.bar.n == 2000
    rp.feed("3000 3e-05\n")                                 # mean since the first row: 3000 in 4 s, 7000 to go
    assert rp.status == "t 30.0 us, 750 steps/s, left 00:09"
    assert progress.simulated(2.5e-3) == "2.500 ms" and progress.simulated(3.0) == "3 s"


def test_output_rule(monkeypatch):
    buf = io.StringIO()
    assert progress.output(None) is None            # pytest's stdout is not a terminal
    assert progress.output(False) is None and progress.output(buf) is buf
    monkeypatch.setattr(sys, "stdout", _Terminal())
    assert progress.output(None) is sys.stdout and progress.output(False) is None


class _Terminal(io.StringIO):
    def isatty(self) -> bool:
        return True


def _scene(tmp_path):
    sc = general.Scene(fibers=[general.FiberSet(shape="straight", length=1e-3, rod_length=1e-4)],
                       field=general.Field(type="uniform", velocity=(0.0, 0.0, 4.0),
                                           bounds=(-1e-3, 3e-3, -1e-3, 1e-3, -1e-3, 1e-3), spacing=2e-4,
                                           outside="still"),
                       duration=1e-6, name="prog")
    return sc.write(tmp_path / "s")


def test_in_process_run_quiet_off_a_terminal_and_shown_on_one(tmp_path, capsys, monkeypatch):
    files = _scene(tmp_path)
    nsteps = files.info()["run"]["nsteps"]
    quiet = files.run()
    assert capsys.readouterr() == ("", "")                   # not a terminal: nothing printed
    buf = io.StringIO()
    shown = files.run(progress=buf)
    text = buf.getvalue()
    assert f"{nsteps}/{nsteps} steps" in text and "steps/s" in text and "left" in text and "prog" in text
    assert shown["step"] == quiet["step"] == nsteps
    assert (shown["x"] == quiet["x"]).all() and shown["outputs"] == quiet["outputs"]
    assert (files.folder / "log.lammps").read_text().count("Loop time") == 1
    term = _Terminal()                                        # on a terminal by default
    monkeypatch.setattr(sys, "stdout", term)
    files.run(nsteps=40)
    assert "40/40 steps" in term.getvalue()
    monkeypatch.setattr(sys, "stdout", _Terminal())
    files.run(nsteps=40, progress=False)
    assert sys.stdout.getvalue() == ""


def test_run_script_streams_to_progress_and_keeps_its_result(tmp_path):
    script = REPO / "input_scripts" / "in.free_vibration"
    var = {"repo": REPO, "steps": 400, "dump": tmp_path / "fv.dump"}
    plain = run.run_script(script, var, cwd=tmp_path, log="plain.log")
    buf = io.StringIO()
    shown = run.run_script(script, var, cwd=tmp_path, log="shown.log",
                           progress=progress.RunProgress(400, 1e-9, "free vibration", stream=buf))
    assert "400/400 steps" in buf.getvalue() and "t 0.4 us" in buf.getvalue()
    assert shown.returncode == plain.returncode == 0 and shown.stderr == plain.stderr

    def rows(text):
        return [ln for ln in text.splitlines() if re.match(r"^\s+\d+\s+-?\d", ln)]

    assert rows(shown.stdout) == rows(plain.stdout) != []
    assert rows((tmp_path / "shown.log").read_text()) == rows(plain.stdout)


def test_run_script_failure_message_unchanged_with_progress(tmp_path):
    bad = tmp_path / "in.bad"
    bad.write_text("units si\nrun_this_is_no_command 10\n")
    messages = []
    for p in (None, progress.RunProgress(10, 1.0, stream=io.StringIO())):
        with pytest.raises(RuntimeError) as e:
            run.run_script(bad, cwd=tmp_path, progress=p)
        messages.append(str(e.value))
    assert messages[0] == messages[1]
    assert messages[0].startswith("LAMMPS failed (") and "run_this_is_no_command" in messages[0]
    assert "-nonbuf" not in messages[1]
    assert (tmp_path / "log.lammps").is_file()


def test_sweep_display_one_line_per_job(tmp_path):
    buf = io.StringIO()
    out = tmp_path / "sw"
    sweep.run_sweep(out, "AB", jobs=2, duration=2e-6, progress=buf)
    text = buf.getvalue()
    for c in "AB":
        nsteps = json.loads((out / c / "scene.json").read_text())["run"]["nsteps"]
        assert f"condition {c}" in text and f"{nsteps}/{nsteps} steps" in text
        assert f"condition {c}: LAMMPS done in" in text
    assert "2/2 runs" in text


def test_cli_quiet_flag(tmp_path, monkeypatch):
    seen = []
    monkeypatch.setattr(general.SceneFiles, "run", lambda self, **kw: seen.append(kw["progress"]) or
                        {"outputs": {}, "step": 1, "ids": [1]})
    toml = REPO / "examples" / "duct" / "duct.toml"
    assert cli.main(["run-scene", str(toml), "--out", str(tmp_path / "a"), "--quiet"]) == 0
    assert cli.main(["run-scene", str(toml), "--out", str(tmp_path / "b")]) == 0
    assert seen == [False, None]


def test_cfd_solver_line_follows_the_same_rule(tmp_path, monkeypatch, capsys):
    """The solver's own line (every 5 s, and at the last iteration): none off a terminal by
    default (before: one line per 5 s on any stdout), on a given stream when asked."""
    from vortexfiber import geometry
    from vortexfiber.cfd import CFDError, case as vf_case, foam, pipeline

    c = vf_case.write_case(geometry.condition("B"), tmp_path / "c",
                           vf_case.CaseSettings(mesh="coarse", nprocs=1, iterations=20, average_last=10), "B")
    solver_output = "".join(
        f"Time = {it}\nsmoothSolver:  Solving for Ux, Initial residual = {it}e-3, Final residual = 1e-5\n"
        f"GAMG:  Solving for p, Initial residual = 0.5, Final residual = 0.01\n"
        f"volAverage(tipZone) of mag(U) = 150.{it}\nExecutionTime = {it} s  ClockTime = {it} s\n"
        for it in (1, 2, 20))   # shown: the first, then after 5 s or at the last iteration

    def fake_run(case, app, nprocs=1, log=None, on_line=None):
        for line in solver_output.splitlines():
            on_line(line)
        raise CFDError("stopped here")                 # the test ends before the monitors are read

    monkeypatch.setattr(pipeline, "_prepare_fields", lambda *a, **k: None)
    monkeypatch.setattr(foam, "run", fake_run)
    for shown in (None, False):
        with pytest.raises(CFDError, match="stopped here"):
            pipeline.solve(c, 1, say=lambda *a: None, progress=shown, extensions=0)
        assert capsys.readouterr().out == ""
    buf = io.StringIO()
    with pytest.raises(CFDError):
        pipeline.solve(c, 1, say=lambda *a: None, progress=buf, extensions=0)
    lines = buf.getvalue().splitlines()
    assert len(lines) == 2 and "it     1/20" in lines[0] and "it    20/20" in lines[1]
    assert "residuals Ux 2.0e-02 p 5.0e-01" in lines[1] and "tip speed  150.2 m/s" in lines[1] and "left" in lines[1]
