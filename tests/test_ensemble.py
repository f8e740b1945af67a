"""`vortexfiber sweep --realisations N`: a 2-condition x 3-realisation ensemble on a short run
(20 us, the tail still in the inlet channel): folders, perturbations, every realisation in
sweep.json, the statistics of the recorded values, the band plot and the printed verdict."""
from __future__ import annotations

import json

import numpy as np
import pytest

from test_cli import cli_error
from vortexfiber import cli, stats, sweep


def test_two_conditions_three_realisations(tmp_path, capsys):
    out = tmp_path / "ens"
    assert cli.main(["sweep", "--conditions", "AB", "--realisations", "3", "--duration", "2e-5", "--out", str(out),
                     "--jobs", "2"]) == 0
    printed = capsys.readouterr().out
    assert sorted(p.name for p in out.iterdir()) == ["A", "B", "conditions_z.png", "ensemble_cycles.png", "ensemble_z.png",
                                                     "sweep.json"]
    assert sorted(p.name for p in (out / "A").iterdir()) == ["r00", "r01", "r02"]
    assert (out / "ensemble_z.png").stat().st_size > 10_000
    doc = json.loads((out / "sweep.json").read_text())
    assert doc["realisations"] == 3
    assert doc["perturbation"] == {"kind": "bow", "delta": 1e-5, "unit": "deg", "seed": 0}
    for c in "AB":
        runs = doc["runs"][c]
        assert [r["realisation"] for r in runs] == [0, 1, 2]
        assert all(r["complete"] for r in runs)
        np.testing.assert_allclose([r["scene_perturbation"]["bow_azimuth"] for r in runs],
                                   225.0 + 1e-5 * np.arange(3), rtol=0, atol=1e-12)
        # the bow turned by 1e-5 deg moves the beads by < 0.5 nm: 20 us later, before any wall
        # contact, the realisations still agree (float32 dump: 1e-7 relative)
        speeds = [r["max_end_speed"] for r in doc["observables"][c]]
        assert all(r["wall_impacts"] == 0 for r in doc["observables"][c])
        assert np.ptp(speeds) <= 1e-6 * np.mean(speeds)
        # the ensemble statistics are those of the recorded realisations
        ens = doc["ensemble"]["conditions"][c]["max_end_speed"]
        ref = stats.describe(speeds)
        assert ens["n"] == 3 and ens["mean"] == pytest.approx(ref["mean"], rel=1e-12)
        assert doc["ensemble"]["conditions"][c]["twist_cycles"]["mean"] == 0.0
        assert doc["ensemble"]["conditions"][c]["first_trough"] == {"defined": 0, "realisations": 3}
    assert doc["ensemble"]["prob_best"]["twist_cycles"] == {"A": 0.5, "B": 0.5}
    # no twist anywhere yet: the command says that no number of realisations separates A and B
    assert "A vs B: +0.00 twist cycles" in printed and "too small to separate them" in printed
    assert "wall impacts (numerics)" in printed and "95% t interval" in printed


@pytest.mark.parametrize("argv, match", [
    (["--realisations", "0"], "argument --realisations: must be >= 1, got 0"),
    (["--perturbation", "twist"], "argument --perturbation: invalid choice: 'twist'"),
    (["--delta", "-1"], "argument --delta: must be a finite number > 0, got -1"),
    (["--seed", "-2"], "argument --seed: must be >= 0, got -2"),
    (["--perturbation", "beads", "--delta", "1e-4"], "shape_noise 0.0001 m is not a small perturbation"),
    (["--cfd-dir", "."], "cfd_root (--cfd-dir) needs field_source 'cfd' (--field cfd)"),
    (["--field", "cfd", "--cfd-dir", "no/such/dir"], "cfd_root (--cfd-dir) 'no/such/dir' is not a folder"),
])
def test_bad_ensemble_arguments_write_nothing(tmp_path, capsys, argv, match):
    out = tmp_path / "s"
    assert match in cli_error(capsys, ["sweep", "--out", str(out)] + argv)
    assert not out.exists()


def test_api_checks_the_ensemble_arguments(tmp_path):
    with pytest.raises(ValueError, match="realisations must be a whole number >= 1"):
        sweep.check_sweep(tmp_path / "s", "A", 1, realisations=2.5)
    with pytest.raises(ValueError, match="unknown perturbation"):
        sweep.check_sweep(tmp_path / "s", "A", 1, perturbation="x")
    with pytest.raises(ValueError, match="delta must be a finite number > 0"):
        sweep.check_sweep(tmp_path / "s", "A", 1, delta=float("inf"))
    scenes = sweep.check_sweep(tmp_path / "s", "AB", 1, realisations=2, perturbation="beads", delta=2e-9, seed=5)
    assert sorted(scenes) == [("A", 0), ("A", 1), ("B", 0), ("B", 1)]
    assert scenes["A", 1].shape_noise == 2e-9 and scenes["A", 1].shape_seed == sweep.realisation_seed(5, 1)
    assert scenes["A", 1].shape_seed == scenes["B", 1].shape_seed != scenes["A", 0].shape_seed
    # --first-realisation K continues the numbering: realisation K of a second sweep is the
    # perturbation a sweep of K + 1 realisations would have given its last one
    ext = sweep.check_sweep(tmp_path / "s", "A", 1, realisations=2, first_realisation=2)
    base = sweep.check_sweep(tmp_path / "s", "A", 1, realisations=4)
    assert sorted(ext) == [("A", 2), ("A", 3)]
    assert [ext["A", k].bow_azimuth for k in (2, 3)] == [base["A", k].bow_azimuth for k in (2, 3)]
    assert base["A", 2].bow_azimuth != base["A", 1].bow_azimuth
    with pytest.raises(ValueError, match="first_realisation must be a whole number >= 0"):
        sweep.check_sweep(tmp_path / "s", "A", 1, first_realisation=-1)
