"""The command line and the scene/sweep/demo folders: every argument is checked before anything
is written, a bad one is one argparse-style error line (exit code 2), a scene never overwrites a
folder by accident, and --force leaves no result of an older run beside the new scene."""
from __future__ import annotations

import json

import numpy as np
import pytest

from vortexfiber import cli, run, scene, sweep


def cli_error(capsys, argv) -> str:
    """Run the CLI expecting an argument error: exit code 2 and one 'error:' line, no traceback."""
    with pytest.raises(SystemExit) as exc:
        cli.main(argv)
    assert exc.value.code == 2
    err = capsys.readouterr().err
    lines = [ln for ln in err.splitlines() if "error:" in ln]
    assert len(lines) == 1 and "Traceback" not in err
    return lines[0]


@pytest.mark.parametrize("argv, match", [
    (["sweep", "--conditions", "AA"], "argument --conditions: condition A given more than once"),
    (["sweep", "--conditions", "ABZ"], "argument --conditions: unknown nozzle condition 'Z': choose from ABCDEFG"),
    (["sweep", "--conditions", ""], "argument --conditions: no condition given"),
    (["sweep", "--jobs", "0"], "argument --jobs: must be >= 1, got 0"),
    (["sweep", "--jobs", "-3"], "argument --jobs: must be >= 1, got -3"),
    (["sweep", "--jobs", "1.5"], "argument --jobs: '1.5' is not a whole number"),
    (["sweep", "--duration", "0"], "argument --duration: must be a finite number > 0, got 0"),
    (["sweep", "--duration", "nan"], "argument --duration: must be a finite number > 0, got nan"),
    (["scene", "--condition", "Z"], "argument --condition: unknown nozzle condition 'Z'"),
    (["scene", "--engine", "liggghts", "--atom-style", "bpm"], "LIGGGHTS has no bpm/sphere"),
    (["run", "-np", "0", "in.x"], "argument -np: must be >= 1, got 0"),
    (["run", "-np", "-2", "in.x"], "argument -np: must be >= 1, got -2"),
    (["run", "missing.in"], "LAMMPS input script missing.in does not exist"),
])
def test_bad_arguments_write_nothing(tmp_path, monkeypatch, capsys, argv, match):
    """Before: AA ran two processes in one folder, --jobs 0/-3 and -np 0 became 1, a bad letter
    was a traceback after half the folders were written."""
    monkeypatch.chdir(tmp_path)
    out = tmp_path / "out"
    line = cli_error(capsys, argv + (["--out", str(out)] if argv[0] != "run" else []))
    assert match in line
    assert not out.exists() and list(tmp_path.iterdir()) == []


def test_api_rejects_the_same(tmp_path):
    with pytest.raises(ValueError, match="condition B given more than once"):
        sweep.run_sweep(tmp_path / "s", "ABB", verbose=False)
    with pytest.raises(ValueError, match="unknown nozzle condition 'Q'"):
        sweep.run_sweep(tmp_path / "s", "AQ", verbose=False)
    with pytest.raises(ValueError, match="jobs must be a whole number >= 1, got 0"):
        sweep.run_sweep(tmp_path / "s", "A", jobs=0, verbose=False)
    with pytest.raises(ValueError, match="duration must be > 0"):
        sweep.run_sweep(tmp_path / "s", "AB", duration=-1.0, verbose=False)
    assert not (tmp_path / "s").exists()
    with pytest.raises(ValueError, match="nprocs .MPI ranks. must be a whole number >= 1, got 0"):
        run.run_script(tmp_path / "in.x", nprocs=0)


def test_scene_refuses_a_folder_in_use(tmp_path, capsys):
    """Before: `scene --out existing` overwrote an edited in.nozzle and left the old nozzle.dump."""
    out = tmp_path / "run_B"
    assert cli.main(["scene", "--out", str(out)]) == 0
    inp = out / "in.nozzle"
    edited = inp.read_text() + "# my edit\n"
    inp.write_text(edited)
    (out / "nozzle.dump").write_text("old run\n")
    line = cli_error(capsys, ["scene", "--condition", "C", "--field", "surrogate", "--out", str(out)])
    assert f"output folder {out} is not empty" in line and "--force" in line
    assert inp.read_text() == edited and (out / "nozzle.dump").exists()
    with pytest.raises(FileExistsError, match="is not empty"):
        scene.write(out, condition="C")
    assert inp.read_text() == edited
    # a file is no folder
    (tmp_path / "afile").write_text("x")
    assert "exists and is not a folder" in cli_error(capsys, ["scene", "--out", str(tmp_path / "afile")])


def test_scene_for_liggghts(tmp_path, capsys):
    """scene --engine liggghts: hybrid beads by default, the input in LIGGGHTS's dialect and the
    command that runs it."""
    out = tmp_path / "lig"
    assert cli.main(["scene", "--engine", "liggghts", "--field", "surrogate", "--out", str(out)]) == 0
    assert "vortexfiber-liggghts -in in.nozzle" in capsys.readouterr().out
    assert "atom_style hybrid molecular sphere" in (out / "in.nozzle").read_text()
    info = json.loads((out / "scene.json").read_text())
    assert info["scene"]["engine"] == "liggghts" and info["scene"]["atom_style"] == "hybrid bond sphere"


def test_no_cfd_run_nobody_asked_for(tmp_path, capsys, monkeypatch):
    """`scene --condition C` without --field: C has no shipped CFD field, so the command stops
    with how to make one instead of starting a 10-minute OpenFOAM run; B uses its shipped field."""
    from vortexfiber import cfd

    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(cfd, "run", lambda *a, **k: pytest.fail("a CFD run was started"))
    line = cli_error(capsys, ["scene", "--condition", "C", "--out", str(tmp_path / "c")])
    assert "no CFD field for condition C" in line and "vortexfiber cfd --condition C" in line
    assert "--field surrogate" in line and not (tmp_path / "c").exists()
    assert cli.main(["scene", "--condition", "B", "--out", str(tmp_path / "b")]) == 0
    assert "OpenFOAM" in json.loads((tmp_path / "b" / "scene.json").read_text())["field"]["kind"]


def test_cfd_refinement_levels_reach_the_run(monkeypatch, capsys):
    from vortexfiber import cfd

    seen = {}
    monkeypatch.setattr(cfd, "run", lambda *a, **k: seen.update(k))
    assert cli.main(["cfd", "--mesh", "coarse", "--jet-exit-level", "4", "--out", "x", "--quiet"]) == 0
    assert seen["jet_exit_level"] == 4 and seen["wall_band_level"] == 3      # the default: the band
    assert cli.main(["cfd", "--mesh", "coarse", "--wall-band-level", "0", "--out", "x", "--quiet"]) == 0
    assert seen["jet_exit_level"] == 3 and seen["wall_band_level"] == 0
    line = cli_error(capsys, ["cfd", "--jet-exit-level", "7"])
    assert "--jet-exit-level" in line and "7" in line
    line = cli_error(capsys, ["cfd", "--wall-band-level", "2"])
    assert "--wall-band-level" in line and "2" in line
    assert cli.main(["cfd", "--mesh", "coarse", "--out", "x", "--quiet"]) == 0 and seen["more"] is None
    assert cli.main(["cfd", "--mesh", "fine", "--more", "300", "--out", "x", "--quiet"]) == 0 and seen["more"] == 300
    line = cli_error(capsys, ["cfd", "--more", "0"])
    assert "--more" in line and "0" in line
    assert seen["wall_function"] == "standard"
    assert cli.main(["cfd", "--wall-function", "spalding", "--out", "x", "--quiet"]) == 0
    assert seen["wall_function"] == "spalding"
    line = cli_error(capsys, ["cfd", "--wall-function", "lowRe"])
    assert "--wall-function" in line and "lowRe" in line


def test_force_removes_the_older_run(tmp_path):
    """With --force the old scene's input, dump, log, summaries, plots and walls go; the user's
    other files and the scene's own field file stay."""
    out = tmp_path / "run"
    scene.write(out, condition="B")
    for name in ("nozzle.dump", "log.lammps", "summary.json", "summary.txt", "old.dump"):
        (out / name).write_text("old\n")
    (out / "plots").mkdir()
    (out / "plots" / "end_z.png").write_bytes(b"png")
    (out / "notes.txt").write_text("mine\n")
    (out / "in.nozzle").write_text("# edited\n")
    assert cli.main(["scene", "--condition", "C", "--field", "surrogate", "--out", str(out), "--force"]) == 0
    names = sorted(p.name for p in out.iterdir())
    assert names == ["fiber.data", "field.vtk", "in.nozzle", "meshes", "notes.txt", "scene.json"]
    assert sorted(p.name for p in (out / "meshes").iterdir()) == ["C"]       # no meshes/B left
    assert "variable meshdir index meshes/C" in (out / "in.nozzle").read_text()
    assert json.loads((out / "scene.json").read_text())["condition"] == "C"
    # a user grid inside the folder is the scene's field: it is kept
    grid = out / "field.vtk"
    sc = scene.NozzleScene(condition="C", field_file=str(grid))
    before = grid.read_bytes()
    scene.write(out, sc, force=True)
    assert grid.read_bytes() == before


def test_sweep_of_a_still_start_is_no_twist(tmp_path, capsys):
    """`sweep --conditions A --duration 2e-5`: before, 1 twist cycle of 2.3e-10 m amplitude and a
    wrap angle of 12.6 deg (float32 noise of the free end still on the axis); now 0 and none.
    Running it again into the same folder needs --force, and --force replaces the results."""
    out = tmp_path / "sw"
    assert cli.main(["sweep", "--conditions", "A", "--duration", "2e-5", "--out", str(out), "--jobs", "1"]) == 0
    table = json.loads((out / "sweep.json").read_text())["table"]
    assert list(table) == ["A"]
    row = table["A"]
    assert row["complete"] is True
    assert row["twist_cycles"] == 0 and row["mean_wrap_angle_deg"] is None
    assert abs(row["turns_about_axis"]) < 1e-9
    s = json.loads((out / "sweep.json").read_text())["conditions"]["A"]
    assert s["steps"] == 670 and s["planned_steps"] == 671          # dump every 67 steps
    assert s["simulated_interval_s"] == pytest.approx(670 * s["timestep_s"])
    capsys.readouterr()
    assert "is not empty" in cli_error(capsys, ["sweep", "--conditions", "B", "--out", str(out)])
    (out / "A" / "stale.dump").write_text("old\n")
    assert cli.main(["sweep", "--conditions", "B", "--duration", "1e-6", "--out", str(out), "--force"]) == 0
    assert sorted(p.name for p in out.iterdir()) == ["B", "conditions_z.png", "sweep.json"]
    assert np.isfinite(json.loads((out / "sweep.json").read_text())["table"]["B"]["max_end_speed_m_s"])


def test_failure_while_running_is_a_clean_message(tmp_path, monkeypatch, capsys):
    """A failure after the arguments were accepted (here: LAMMPS stops) is an 'error:' line and
    LAMMPS's last lines, exit code 1, no Python traceback."""
    def failing(*args, **kwargs):
        raise RuntimeError("LAMMPS failed (lmp -in in.nozzle):\nERROR: Fix beadrod: time step too large")

    monkeypatch.setattr(sweep, "run_sweep", failing)
    assert cli.main(["sweep", "--conditions", "A", "--out", str(tmp_path / "s")]) == 1
    err = capsys.readouterr().err
    assert err.splitlines()[0] == "vortexfiber sweep: error: LAMMPS failed (lmp -in in.nozzle):"
    assert "ERROR: Fix beadrod: time step too large" in err and "Traceback" not in err


@pytest.mark.parametrize("preset, beads", [("default", 106), ("fast", 53), ("accurate", 211)])
def test_scene_presets(tmp_path, preset, beads):
    """--preset sets the rods per fiber (docs/performance.md: the measured speed/accuracy trade)."""
    out = tmp_path / preset
    assert cli.main(["scene", "--out", str(out), "--field", "surrogate", "--preset", preset]) == 0
    info = json.loads((out / "scene.json").read_text())
    assert info["fiber"]["beads"] == beads and info["scene"]["rod_length"] == {"default": 1e-4, "fast": 2e-4,
                                                                                  "accurate": 5e-5}[preset]


def test_unknown_preset(capsys):
    assert "argument --preset: invalid choice: 'quick'" in cli_error(capsys, ["scene", "--preset", "quick"])
