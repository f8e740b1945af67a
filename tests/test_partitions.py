"""`vortexfiber sweep --mpi N`: the runs of a sweep as one MPI job of LAMMPS partitions give the
results of the process pool; the queue runs more folders than partitions, each as in a new
process; a failing run is reported by folder with its log; bad values write nothing."""
from __future__ import annotations

import io
import json
import re

import pytest

from test_cli import cli_error
from vortexfiber import cli, partitions, scene, sweep

FINAL = "write_dump all custom final.dump id x y z vx vy vz modify sort id format float %.17g"


def _thermo(path) -> list[str]:
    """The thermo rows of a log (the lines between the header and 'Loop time')."""
    rows, on = [], False
    for ln in path.read_text().splitlines():
        if ln.split()[:1] == ["Step"]:
            on = True
        elif ln.startswith("Loop time"):
            on = False
        if on:
            rows.append(ln)
    return rows


def _without_times(doc: dict) -> dict:
    doc = json.loads(json.dumps(doc))
    for key in ("wall_time_s", "mpi_partitions"):
        doc.pop(key)
    for rows in doc["runs"].values():
        for s in rows:
            s.pop("lammps_wall_time_s")
    for row in doc["table"].values():
        row.pop("lammps_wall_time_s")
    return doc


def test_partitions_give_the_results_of_the_process_pool(tmp_path, monkeypatch):
    args = ["sweep", "--conditions", "AB", "--realisations", "2", "--duration", "2e-5"]
    pool, mpi = tmp_path / "pool", tmp_path / "mpi"
    # both sweeps also write the final state in full precision (%.17g: every bit of a double)
    template = scene.template
    monkeypatch.setattr(scene, "template", lambda values=None, drag_extra="", engine="lammps": template(values, drag_extra, engine).replace(
        'print "NOZZLE_SCENE_DONE', FINAL + '\nprint "NOZZLE_SCENE_DONE'))
    assert cli.main(args + ["--out", str(pool), "--jobs", "2"]) == 0
    shown = io.StringIO()                         # the progress display, as on a terminal
    monkeypatch.setattr(cli, "_progress", lambda _: shown)
    assert cli.main(args + ["--out", str(mpi), "--mpi", "2", "--jobs", "1"]) == 0
    # the bar of the finished runs; 4 runs on 2 partitions: the queue hands each partition a
    # second run after its first
    assert "runs done 100%" in shown.getvalue() and "4/4 runs" in shown.getvalue()
    ends = re.findall(r"condition ([AB]) realisation (\d): LAMMPS done in [\d.]+ s \(partition (\d)\)",
                      shown.getvalue())
    assert sorted(c + k for c, k, _ in ends) == ["A0", "A1", "B0", "B1"] and {p for *_, p in ends} == {"0", "1"}
    assert sorted(p.name for p in mpi.iterdir()) == sorted([p.name for p in pool.iterdir()] + ["partitions"])
    a, b = (json.loads((d / "sweep.json").read_text()) for d in (pool, mpi))
    assert b["mpi_partitions"] == 2 and a["mpi_partitions"] is None
    assert _without_times(a) == _without_times(b)        # every observable and statistic, exactly
    for c in "AB":
        for k in (0, 1):
            run_a, run_b = pool / c / f"r{k:02d}", mpi / c / f"r{k:02d}"
            # the same trajectory: the final state to the last bit, every dump frame and thermo row
            final = (run_b / "final.dump").read_text()
            assert final == (run_a / "final.dump").read_text() and final.count("\n") > 100
            assert (run_b / "nozzle.dump").read_text() == (run_a / "nozzle.dump").read_text()
            assert _thermo(run_b / "log.lammps") == _thermo(run_a / "log.lammps") != []
            assert "NOZZLE_SCENE_DONE" in (run_b / "log.lammps").read_text()
    # the driver stays beside the runs, the queue's lock file does not
    kept = sorted(p.name for p in (mpi / "partitions").iterdir())
    assert kept == ["driver.in", "log.lammps", "run_1.in", "run_2.in", "run_3.in", "run_4.in"]


def _folder(path, tag: str, steps: int = 10, extra: str = "") -> None:
    """A tiny LAMMPS input (no plug-in): index variables it prints, so that a value left over from
    the run before would show."""
    path.mkdir(parents=True)
    (path / "in.x").write_text(f"variable tag index {tag}\nvariable nsteps index {steps}\nvariable twice equal "
                               f"2*v_nsteps\nunits lj\nregion b block 0 5 0 5 0 5\ncreate_box 1 b\n"
                               f"create_atoms 1 single 1 1 1\nmass 1 1\nfix 1 all nve\n{extra}run ${{nsteps}}\n"
                               f"print \"DONE ${{tag}} $(step) ${{twice}}\"\n")


def test_queue_runs_each_folder_as_a_new_process(tmp_path):
    folders = [tmp_path / f"run {k}#" for k in range(5)]       # blanks and '#' in the path
    for k, f in enumerate(folders):
        _folder(f, f"t{k}", steps=10 * (k + 1))
    seen = []
    times = partitions.run_folders(tmp_path / "drv", folders, 2, input="in.x", done="DONE",
                                   on_done=lambda k, t, p: seen.append((k, p)))
    assert sorted(k for k, _ in seen) == list(range(5)) and len(times) == 5 and all(t > 0 for t in times)
    for k, f in enumerate(folders):      # each run has its own variables, log and working folder
        assert f"DONE t{k} {10 * (k + 1)} {20 * (k + 1)}" in (f / "log.lammps").read_text().splitlines()
    assert partitions.input_variables(folders[0] / "in.x") == ["tag", "nsteps", "twice"]
    assert not (tmp_path / "drv" / "tmp.lammps.variable").exists()


def test_failing_run_names_its_folder_and_log(tmp_path):
    slow, bad, later = tmp_path / "slow", tmp_path / "bad", tmp_path / "later"
    _folder(slow, "s", steps=10**9)       # minutes: still running when the bad run stops the job
    _folder(bad, "b", extra="no_such_command 1\n")
    _folder(later, "l")
    with pytest.raises(partitions.PartitionError) as exc:
        partitions.run_folders(tmp_path / "drv", [slow, bad, later], 2, input="in.x", done="DONE", timeout=120)
    msg = str(exc.value)
    assert msg.startswith("LAMMPS on 2 MPI partitions: 3 of 3 runs did not complete (mpirun exit code ")
    assert f"{bad}: FAILED; the last lines of {bad / 'log.lammps'}:" in msg
    assert "ERROR: Unknown command: no_such_command 1" in msg
    # the slow run is stopped with the job (before or after it opened its log); the third never starts
    assert re.search(f"{re.escape(str(slow))}: (interrupted|not started)", msg) and f"{later}: not started" in msg


def test_cli_error_of_a_failing_partition_run(tmp_path, capsys, monkeypatch):
    out = tmp_path / "s"
    real = partitions.write_driver

    def broken(root, folders, input="in.nozzle", log="log.lammps"):     # condition B's input gets a bad line
        script = folders[-1] / input
        script.write_text(script.read_text().replace("run ${nsteps}", "run ${nsteps} every"))
        return real(root, folders, input, log)

    monkeypatch.setattr(partitions, "write_driver", broken)
    assert cli.main(["sweep", "--conditions", "AB", "--duration", "2e-6", "--out", str(out), "--mpi", "2"]) == 1
    err = capsys.readouterr().err
    assert "vortexfiber sweep: error: LAMMPS on 2 MPI partitions: " in err
    assert f"{out / 'B'}: FAILED; the last lines of {out / 'B' / 'log.lammps'}:" in err and "ERROR" in err
    assert not (out / "sweep.json").exists()


@pytest.mark.parametrize("argv, match", [
    (["--mpi", "0"], "argument --mpi: must be >= 1, got 0"),
    (["--mpi", "two"], "argument --mpi: 'two' is not a whole number"),
    (["--mpi", "3"], "mpi 3 is more MPI partitions than runs (2): every partition needs a run to start with; use "
                     "mpi (--mpi) 2 or fewer"),
    (["--mpi", "5", "--realisations", "2"], "mpi 5 is more MPI partitions than runs (4)"),
])
def test_bad_mpi_writes_nothing(tmp_path, capsys, argv, match):
    out = tmp_path / "s"
    assert match in cli_error(capsys, ["sweep", "--conditions", "AB", "--out", str(out)] + argv)
    assert not out.exists()


def test_api_checks_mpi(tmp_path):
    for bad in (0, 1.5, True, "2"):
        with pytest.raises(ValueError, match=r"mpi \(MPI partitions\) must be a whole number >= 1"):
            sweep.check_sweep(tmp_path / "s", "AB", 1, mpi=bad)
    assert len(sweep.check_sweep(tmp_path / "s", "AB", 1, mpi=2)) == 2
    with pytest.raises(ValueError, match="has no LAMMPS input in.nozzle"):
        partitions.write_driver(tmp_path / "drv", [tmp_path])
