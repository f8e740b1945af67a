"""The validation cases on Debian's LAMMPS 20220106 (``vortexfiber-lmp``: ``atom_style hybrid bond
sphere``, bead orientations carried by fix beadrod, ``fix nve/sphere``) against the PyPI build
(``atom_style bpm/sphere``, ``fix nve/bpm/sphere``), each on 1 and 2 ranks: every number a case
reports agrees to 1e-8 relative (docs/engines.md). Skipped only when Debian's LAMMPS is not
installed; installed but without a built ``vortexfiber-lmp`` the tests fail and say how to build it."""
from __future__ import annotations

import pathlib

import numpy as np
import pytest

from vortexfiber import geometry, run, scene, scenefile
from vortexfiber.reference import beam
import channel_cantilever
from conftest import REPO

DEBIAN_LIB = pathlib.Path("/usr/lib/x86_64-linux-gnu/liblammps.so.0")
TOL = 1e-8
SCRIPTS = REPO / "input_scripts"

pytestmark = pytest.mark.skipif(
    not DEBIAN_LIB.is_file(),
    reason="Debian's LAMMPS is not installed (apt-get install lammps liblammps-dev libfmt-dev)")


def _final(path: pathlib.Path) -> np.ndarray:
    """Rows of a write_dump file sorted by atom ID: id x y z vx vy vz wx wy wz."""
    return np.loadtxt(path, skiprows=9, ndmin=2)


def _trace(path: pathlib.Path) -> np.ndarray:
    return np.loadtxt(path, comments="#")


def cantilever(alpha: float):
    def case(tmp: pathlib.Path, beads: str) -> dict:
        return {"script": "in.cantilever_tip",
                "vars": {"alpha": alpha, "steps": 1000, "dump": tmp / "final.dump"},
                "read": lambda: {"state": _final(tmp / "final.dump")[:, 1:]}}
    return case


def vibration(mode: str):
    col = 1 if mode == "bending" else 2

    def case(tmp: pathlib.Path, beads: str) -> dict:
        def read():
            tr = _trace(tmp / "trace.txt")
            out = {"trace": tr[:, col]}
            if mode == "torsion":    # the bending period takes 80000 steps: its trace's start only
                out["period"] = beam.zero_crossing_period(tr[:, 0], tr[:, col])
            return out
        return {"script": "in.cantilever_vibration",
                "vars": {"mode": mode, "out": tmp / "trace.txt",
                         **({"steps": 2000} if mode == "bending" else {"every": 2})},
                "read": read}
    return case


def bead_plate(vt: float, nbeads: int):
    def case(tmp: pathlib.Path, beads: str) -> dict:
        plate = geometry.write_plate(tmp / "plate.stl")
        return {"script": "in.bead_plate",
                "vars": {"plate": plate, "vt": vt, "nbeads": nbeads, "out": tmp / "final.dump"},
                "read": lambda: {"state": _final(tmp / "final.dump")[:, 1:]}}
    return case


def fiber_plate(tmp: pathlib.Path, beads: str) -> dict:
    plate = geometry.write_plate(tmp / "plate.stl")
    return {"script": "in.fiber_plate",
            "vars": {"plate": plate, "dump": tmp / "final.dump", "tallies": tmp / "tallies",
                     "contacts": tmp / "contacts"},
            "read": lambda: {"state": _final(tmp / "final.dump")[:, 1:10],
                             "tallies": np.loadtxt(tmp / "tallies")}}


def channel(tmp: pathlib.Path, beads: str) -> dict:
    """The Lawryshyn cantilever in channel flow (field drag, stokes law), 3000 steps."""
    style = "hybrid bond sphere" if beads == "hybrid" else "bpm/sphere"
    data, grid, _ = channel_cantilever.make_case(tmp, 20, atom_style=style)
    return {"script": "in.cantilever_channel",
            "vars": {"data": data, "field": grid, "L": channel_cantilever.L, "dt": 1e-7, "nsteps": 3000,
                     "gamma": 1e-9, "dump": tmp / "final.dump"},
            "read": lambda: {"state": _final(tmp / "final.dump")[:, 1:]}}


def nozzle_scene(tmp: pathlib.Path, beads: str) -> dict:
    """The nozzle scene of condition B (surrogate field, walls, drawn head) for 60 us (2013 steps, the
    first 18 wall impacts), through scene.run on each engine. Longer runs part at contact events:
    a round-off difference decides whether a bead touches the wall in a step (docs/engines.md)."""
    sc = scene.NozzleScene(duration=6e-5, atom_style="hybrid bond sphere" if beads == "hybrid" else "bpm/sphere")
    files = scene.write(tmp / "scene", sc)
    return {"run": lambda engine, nprocs: scene.run(files, paraview=False, progress=False, engine=engine,
                                                    nprocs=nprocs),
            "read": lambda res: {"state": np.hstack([res["x"], res["v"]]),
                                 "impacts": [res["impacts_housing"], res["impacts_spindle"], res["step"]]}}


def box_fibers(tmp: pathlib.Path, beads: str) -> dict:
    """The general scene examples/box_fibers (ten fibers, pair granular contact between them,
    box and floor walls, a shear field), through SceneFiles.run on each engine."""
    sc = scenefile.load(REPO / "examples" / "box_fibers" / "box_fibers.toml")
    sc.atom_style = "hybrid bond sphere" if beads == "hybrid" else "bpm/sphere"
    files = sc.write(tmp / "scene")
    return {"run": lambda engine, nprocs: files.run(nprocs=nprocs, engine=engine, progress=False),
            "read": lambda res: {"state": np.hstack([res["x"], res["v"]]), "step": [res["step"]]}}


CASES = {
    "cantilever_small": cantilever(0.03),
    "cantilever_elastica": cantilever(2.0),
    "bending_frequency": vibration("bending"),
    "torsion_frequency": vibration("torsion"),
    "impact_normal": bead_plate(0.0, 1),
    "impact_oblique": bead_plate(5.0, 4),
    "fiber_impact": fiber_plate,
    "channel_cantilever": channel,
    "nozzle_scene": nozzle_scene,
    "box_fibers": box_fibers,
}

_results: dict = {}


def _run(name: str, engine: str, nprocs: int, tmp_factory) -> dict:
    key = (name, engine, nprocs)
    if key not in _results:
        tmp = tmp_factory.mktemp(f"{name}_{engine}_{nprocs}")
        beads = "hybrid" if engine == "debian" else "bpm"
        case = CASES[name](tmp, beads)
        if "run" in case:       # a scene: run through its own Python runner
            _results[key] = case["read"](case["run"](engine, nprocs))
        else:
            run.run_script(SCRIPTS / case["script"], {"repo": REPO, "vf_beads": beads, **case["vars"]},
                           nprocs=nprocs, cwd=tmp, log=str(tmp / "log.lammps"), engine=engine, timeout=600)
            _results[key] = case["read"]()
    return _results[key]


def _rel(a, b) -> float:
    """Largest |a - b| relative to the largest |b|."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    assert a.shape == b.shape
    assert np.abs(b).max() > 0.0, "a case must report something that is not all zero"
    return float(np.abs(a - b).max() / np.abs(b).max())


@pytest.fixture(scope="module")
def launcher():
    return run.debian_launcher()     # fails with how to build it


@pytest.mark.parametrize("nprocs", [1, 2])
@pytest.mark.parametrize("name", list(CASES))
def test_debian_agrees_with_pypi(launcher, tmp_path_factory, name, nprocs):
    ref = _run(name, "pypi", nprocs, tmp_path_factory)
    got = _run(name, "debian", nprocs, tmp_path_factory)
    assert ref.keys() == got.keys()
    for k in ref:
        r = _rel(got[k], ref[k])
        print(f"{name} {nprocs} ranks {k}: relative difference {r:.3g}")
        assert r <= TOL, (name, nprocs, k, r)
