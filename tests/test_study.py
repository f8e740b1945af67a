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
    doc["realisations"] = 10
    (tmp_path / "s2" / "sweep.json").write_text(json.dumps(doc))
    assert "realisations (10) differs" in cli_error(capsys, ["study", str(tmp_path / "s1"), str(tmp_path / "s2")])
