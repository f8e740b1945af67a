"""The fiber wall scripts (fix beadrod fibers, fix wall/mesh, meshes/B) run from any directory
and keep the fibers in the fluid: input_scripts/in.fiber_cone, in.fiber_vortex_tube."""
from __future__ import annotations

import math
import re

import numpy as np
import pytest

from conftest import by_id
from vortexfiber import geometry, run
from vortexfiber.materials import COTTON
from vortexfiber.stl import read_stl
from wallscene import R_BEAD, mesh_distance

NOZZLE = geometry.condition("B")
CHUNKS = 10


def _walls(repo):
    return np.concatenate([read_stl(repo / "meshes" / "B" / f"{w}.stl") for w in ("spindle", "housing")]) * 1e-3


def _in_fluid(x):
    """Coarse inside test of nozzle B (axis y, mm -> m): inside the twist chamber or cone, out of
    the spindle (its bore is fluid)."""
    y, r = x[:, 1] * 1e3, np.hypot(x[:, 0], x[:, 2]) * 1e3
    t = math.tan(math.radians(NOZZLE.theta / 2))
    housing = NOZZLE.D / 2 + np.maximum(NOZZLE.y_cone0 - y, 0.0) * t
    spindle = np.array([NOZZLE.spindle_radius(v) for v in y])
    return (r < housing) & ((y > -NOZZLE.H) | (r < NOZZLE.bore_diameter / 2) | (r > spindle))


def _run_in_chunks(lmp, repo, script, nsteps, tmp_path, monkeypatch):
    """Run ``script`` from a directory that is not the repository's, with the default meshes of
    ${repo}; every chunk, check every bead is in the fluid and at least a radius from the walls."""
    monkeypatch.chdir(tmp_path)
    lmp.command(f"variable repo index {repo}")
    lmp.command("variable nsteps index 0")
    lmp.file(str(repo / "input_scripts" / script))
    walls = _walls(repo)
    x0, v0 = by_id(lmp, "x"), by_id(lmp, "v")
    for _ in range(CHUNKS):
        lmp.command(f"run {nsteps // CHUNKS} pre no post no")
        x = by_id(lmp, "x")
        assert np.all(_in_fluid(x))
        d = mesh_distance(x, walls)
        assert np.all(d > R_BEAD * (1 - 1e-6))
    return x0, v0


def _rods(x):
    return np.linalg.norm(np.diff(x, axis=0), axis=1)


def test_fiber_cone(lmp, repo, tmp_path, monkeypatch):
    x0, v0 = _run_in_chunks(lmp, repo, "in.fiber_cone", 5000, tmp_path, monkeypatch)
    x, v = by_id(lmp, "x"), by_id(lmp, "v")
    # the fiber came down on the spindle cone and touched it, never the housing
    assert lmp.extract_fix("wall", 0, 1, 0) >= 5 and lmp.extract_fix("wall", 0, 1, 4) == 0
    assert x[:, 1].min() * 1e3 < -NOZZLE.H - 0.3      # mm
    # the cone (half-angle 20 deg) turned it outwards: v_x from 0 to a few m/s, v_y slowed
    vm = v.mean(axis=0)
    assert np.all(v0[:, 0] == 0.0) and 1.0 < vm[0] < 6.0 and -11.5 < vm[1] < -8.0
    # fix beadrod held it together (rods within 0.5 % of 0.1 mm) and elastic impacts with a little
    # friction lose little energy: kinetic + elastic energy within 20 % of the start
    assert np.all(np.abs(_rods(x) / 1e-4 - 1.0) < 5e-3)
    m, w = by_id(lmp, "rmass"), by_id(lmp, "omega")
    ke0 = 0.5 * np.sum(m * np.sum(v0**2, axis=1))
    e = 0.5 * np.sum(m * np.sum(v**2, axis=1) + 0.4 * m * R_BEAD**2 * np.sum(w**2, axis=1))
    e += lmp.extract_fix("br", 0, 0)
    assert 0.8 * ke0 < e <= ke0 * (1 + 1e-9)


def test_fiber_vortex_tube(lmp, repo, tmp_path, monkeypatch):
    x0, v0 = _run_in_chunks(lmp, repo, "in.fiber_vortex_tube", 5000, tmp_path, monkeypatch)
    x = by_id(lmp, "x")
    # many impacts on the twist chamber wall, none on the spindle; the fiber stays on the wall
    assert lmp.extract_fix("wall", 0, 1, 4) >= 10 and lmp.extract_fix("wall", 0, 1, 0) == 0
    assert np.hypot(x[:, 0], x[:, 2]).min() > NOZZLE.D / 2 * 1e-3 - 0.1e-3
    # and slides round it: the centroid's azimuth about the axis advanced by ~0.86 rad in 0.1 ms
    azimuth = lambda p: math.atan2(p[:, 2].mean(), p[:, 0].mean())
    assert 0.6 < azimuth(x) - azimuth(x0) < 1.2
    assert np.all(np.abs(_rods(x) / 1e-4 - 1.0) < 5e-3)


@pytest.mark.parametrize("script", ["in.fiber_cone", "in.fiber_vortex_tube"])
def test_scripts_run_with_lmp_from_any_directory(repo, tmp_path, script):
    """``lmp -in <repo>/input_scripts/<script> -var repo <repo>`` from a scratch directory, with a
    timestep inside fix beadrod's stable limit (0.9 l sqrt(rho/E) = 3.95e-8 s for 0.1 mm rods,
    the axial modes of a straight chain; the bending springs alone allow about 10x more)."""
    log = tmp_path / "log.lammps"
    run.run_script(repo / "input_scripts" / script, {"repo": repo, "nsteps": 200}, cwd=tmp_path, log=str(log))
    text = log.read_text()
    assert "fix beadrod: 1 fibers" in text and "Loop time of" in text
    stable = re.search(r"largest stable step (\S+) s \(axial mode\), of the bending springs alone (\S+) s", text)
    limit, bending = float(stable.group(1)), float(stable.group(2))
    assert limit == pytest.approx(0.9 * 1e-4 * (COTTON.density / COTTON.youngs) ** 0.5, rel=0.01)
    assert bending > 5 * limit
    dt = float(re.search(r"; timestep (\S+) s;", text).group(1))
    assert dt == 2e-8 < 0.6 * limit
