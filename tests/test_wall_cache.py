"""fix wall/mesh search cache (docs/fix_wall_mesh.md, Geometry): the per-bead triangle
lists and per-rod edge clearances only skip triangles and edges a step cannot touch, so runs with
`cache yes` (the default) and `cache no` (the grid searched every step) give bit-identical
trajectories and tallies: a fiber sliding round the twist chamber wall (bead contacts, lists
rebuilt as it moves), a fiber thrown at the spindle cone, a fiber dropped across a knife fin
(rod-edge contacts; impulse and hertz), and the nozzle scene itself (1 and 2 ranks)."""
from __future__ import annotations

import numpy as np
import pytest

from conftest import REPO, by_id
from vortexfiber import run, scene
from wallscene import fin_stl


def _state(lmp, fix):
    nw = lmp.extract_fix(fix, 0, 0)    # impacts (scalar)
    tallies = [lmp.extract_fix(fix, 0, 1, k) for k in range(5)]
    return {"x": by_id(lmp, "x"), "v": by_id(lmp, "v"), "omega": by_id(lmp, "omega"),
            "tallies": np.array([nw] + tallies)}


def _script_run(script, variables, fix, cache, steps, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    lmp = run.lammps_with_plugin()
    try:
        for k, v in variables.items():
            lmp.command(f"variable {k} index {v}")
        lmp.command("variable nsteps index 0")
        lmp.command("variable steps index 0")
        lmp.file(str(REPO / "input_scripts" / script))
        if cache == "no":    # the same fix with the cache off (same ID: replaces it)
            line = [ln for ln in (REPO / "input_scripts" / script).read_text().splitlines()
                    if ln.startswith("fix") and "wall/mesh" in ln][0]
            lmp.command(f"unfix {fix}")    # LAMMPS substitutes the script's variables in line
            lmp.command(line + " cache no")
        lmp.command(f"run {steps}")
        return _state(lmp, fix)
    finally:
        lmp.close()


def _same(a, b):
    for k in a:
        assert np.array_equal(a[k], b[k]), k


@pytest.mark.parametrize("script,steps", [("in.fiber_vortex_tube", 4000), ("in.fiber_cone", 4000)])
def test_cache_same_trajectory_bead_contacts(script, steps, tmp_path, monkeypatch):
    var = {"repo": REPO}
    on = _script_run(script, var, "wall", "yes", steps, tmp_path, monkeypatch)
    off = _script_run(script, var, "wall", "no", steps, tmp_path, monkeypatch)
    assert on["tallies"][0] > 10    # the fiber did touch the walls
    _same(on, off)


@pytest.mark.parametrize("model,dt", [("impulse", 2e-8), ("hertz", 5e-9)])
def test_cache_same_trajectory_rod_contacts(model, dt, tmp_path, monkeypatch):
    var = {"repo": REPO, "fin": fin_stl(tmp_path / "fin.stl"), "model": model, "dt": dt,
           "traj": tmp_path / "t.traj", "dump": tmp_path / "d.dump", "tallies": tmp_path / "t.txt"}
    steps = int(round(500 * 2e-8 / dt))
    on = _script_run("in.fiber_edge", var, "w", "yes", steps, tmp_path, monkeypatch)
    off = _script_run("in.fiber_edge", var, "w", "no", steps, tmp_path, monkeypatch)
    assert on["tallies"][5] >= 1    # rod impacts
    _same(on, off)


@pytest.fixture(scope="module")
def nozzle(tmp_path_factory):
    return scene.write(tmp_path_factory.mktemp("nozzle") / "B")


def _nozzle_run(files, cache, nprocs, tmp):
    """3000 steps of the nozzle scene (rods of the bow hit the housing), final state as text."""
    inp = tmp / f"in.{cache}{nprocs}"
    text = files.input.read_text()
    if cache == "no":
        text = text.replace("friction ${friction}", "friction ${friction} cache no")
    text += "write_dump all custom ${final} id x y z vx vy vz omegax omegay omegaz modify sort id " \
            "format float %.17g\nprint \"TALLIES $(f_wall:%.17g) $(f_wall[5]:%.17g) $(f_wall[9]:%.17g)\"\n"
    inp.write_text(text)
    out = tmp / f"final.{cache}{nprocs}"
    var = dict(files.variables(), nsteps=3000, dumpevery=3000, final=out, dumpfile=tmp / f"t.{cache}{nprocs}")
    proc = run.run_script(inp, var, nprocs=nprocs, cwd=tmp, log=str(tmp / f"log.{cache}{nprocs}"))
    tallies = [ln for ln in proc.stdout.splitlines() if ln.startswith("TALLIES")][-1]
    return out.read_text().splitlines()[9:], tallies


@pytest.mark.parametrize("nprocs", [1, 2])
def test_cache_same_trajectory_nozzle_scene(nozzle, tmp_path, nprocs):
    on, t_on = _nozzle_run(nozzle, "yes", nprocs, tmp_path)
    off, t_off = _nozzle_run(nozzle, "no", nprocs, tmp_path)
    assert float(t_on.split()[1]) > 50    # impacts on the walls in these steps
    assert on == off and t_on == t_off
