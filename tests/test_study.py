"""The seed's statements judged on ensembles (vortexfiber.study): each verdict on synthetic
realisations whose answer is known."""
from __future__ import annotations

import json

import numpy as np
import pytest

from test_cli import cli_error
from vortexfiber import cli, study

RNG = np.random.default_rng(3)


def obs(cycles, amp_mm=0.5, trough_mm=-2.0, wrap=40.0, n=20, sd=0.3):
    return [{"twist_cycles": float(c), "mean_amplitude": (amp_mm + 0.05 * RNG.normal()) * 1e-3,
             "first_trough": (trough_mm + 0.05 * RNG.normal()) * 1e-3, "mean_wrap_angle": wrap + RNG.normal()}
            for c in np.round(cycles + sd * RNG.normal(size=n))]


def statement(text):
    return next(s for s in study.STATEMENTS if s.text == text)


def test_orderings_confirm_contradict_or_cannot_decide():
    vals = {"B": obs(4.0, amp_mm=0.8), "E": obs(3.0), "D": obs(3.0, trough_mm=-3.0), "A": obs(4.0, amp_mm=0.8)}
    assert study.judge(statement("E completes fewer twists than B"), vals)["verdict"] == "confirms"
    # B's trough (-2 mm) is shallower than D's (-3 mm): "B separates more than D" is contradicted
    r = study.judge(statement("B separates the fiber more than D (first trough)"), vals)
    assert r["verdict"] == "contradicts" and r["detail"].startswith("|B| - |D| = -")
    r = study.judge(statement("B has a larger mean amplitude than A"), vals)    # same means: undecided
    assert r["verdict"] == "cannot decide"
    assert study.judge(statement("B has a larger mean amplitude than C"), vals)["verdict"] == "not run"


def test_values_and_similarity():
    vals = {"B": obs(4.0, wrap=34.8), "C": obs(2.0, sd=0.0), "F": obs(3.0, trough_mm=-2.0)}
    assert study.judge(statement("B completes four twists"), vals)["verdict"] == "consistent"
    assert study.judge(statement("C completes four twists"), vals)["verdict"] == "contradicts"
    assert study.judge(statement("B's mean wrap angle is 34.80 deg"), vals)["verdict"] == "consistent"
    assert study.judge(statement("F's first trough is similar to B's"), vals)["verdict"] == "consistent"
    vals["F"] = obs(3.0, trough_mm=-4.0)
    assert study.judge(statement("F's first trough is similar to B's"), vals)["verdict"] == "contradicts"


def test_study_command(tmp_path, capsys):
    pert = {"kind": "bow", "delta": 1e-5, "unit": "deg", "seed": 0}
    for name, conds in (("s1", "BCEF"), ("s2", "ADG")):
        (tmp_path / name).mkdir()
        runs = {c: [{"free_end": {"n_cycles": 2, "cycles": {"wrap_angle": [30.0 + k, 40.0], "amplitude": [1e-3, 2e-3]}}}
                    for k in range(3)] for c in conds}
        doc = {"realisations": 20, "perturbation": pert, "observables": {c: obs(3.0) for c in conds}, "runs": runs}
        (tmp_path / name / "sweep.json").write_text(json.dumps(doc))
    assert cli.main(["study", str(tmp_path / "s1"), str(tmp_path / "s2"), "--figures", str(tmp_path / "fig")]) == 0
    out = capsys.readouterr().out
    assert sorted(p.name for p in (tmp_path / "fig").iterdir()) == ["study_cycles_D.png", "study_cycles_H.png",
                                                                    "study_cycles_theta.png"]
    assert out.count("\n| Fig.") == len(study.STATEMENTS) and "20 realisations per condition" in out
    assert "not run" not in out                      # the two sweeps hold all seven conditions
    assert "sweep.json" in cli_error(capsys, ["study", str(tmp_path / "none")])
    assert "already in another sweep" in cli_error(capsys, ["study", str(tmp_path / "s1"), str(tmp_path / "s1")])
    doc["perturbation"] = pert | {"delta": 2e-5}
    (tmp_path / "s2" / "sweep.json").write_text(json.dumps(doc))
    assert "perturbation" in cli_error(capsys, ["study", str(tmp_path / "s1"), str(tmp_path / "s2")])


def _sweep(folder, conds, ks, field="CFD B", cycles=2.0):
    folder.mkdir()
    runs = {c: [{"realisation": k, "field": field, "beads": 106, "timestep_s": 3e-8, "planned_interval_s": 1.5e-3,
                 "free_end": {"n_cycles": 2, "cycles": {"wrap_angle": [30.0], "amplitude": [1e-3]}}} for k in ks]
            for c in conds}
    doc = {"realisations": len(ks), "first_realisation": ks[0], "perturbation": {"kind": "bow", "delta": 1e-5},
           "observables": {c: obs(cycles, n=len(ks)) for c in conds}, "runs": runs}
    (folder / "sweep.json").write_text(json.dumps(doc))
    return doc


def test_an_ensemble_extended_by_a_second_sweep(tmp_path, capsys):
    """Realisations 0-2 and 3-6 of B in two sweeps are one ensemble of 7; the same realisation
    twice, or another field, is refused."""
    a = _sweep(tmp_path / "a", "BE", [0, 1, 2])
    b = _sweep(tmp_path / "b", "B", [3, 4, 5, 6])
    doc = study.load(tmp_path / "a", tmp_path / "b")
    assert doc["realisations"] == {"B": 7, "E": 3}
    assert doc["observables"]["B"] == a["observables"]["B"] + b["observables"]["B"]
    assert [r["realisation"] for r in doc["runs"]["B"]] == list(range(7))
    assert study.markdown(doc).startswith("realisations per condition: B 7, E 3; mean")
    _sweep(tmp_path / "c", "B", [2, 3])
    assert "condition B realisation(s) 2 already in another sweep" in cli_error(
        capsys, ["study", str(tmp_path / "a"), str(tmp_path / "c")])
    _sweep(tmp_path / "d", "B", [7, 8], field="CFD B medium")
    with pytest.raises(ValueError, match="condition B has field .* not one ensemble"):
        study.load(tmp_path / "a", tmp_path / "d")
