"""vortexfiber.cfd: the nozzle's flow with OpenFOAM (docs/cfd.md).

The end-to-end test runs a coarse case of condition B (94k cells, 300 SIMPLE iterations, about
2 min on 2 cores) and needs OpenFOAM: CI installs it (.ci/run sets VORTEXFIBER_REQUIRE_OPENFOAM,
so a missing OpenFOAM fails there); elsewhere without OpenFOAM those tests are skipped."""
from __future__ import annotations

import math
import os
import pathlib
import shutil

import numpy as np
import pytest

from vortexfiber import cfd, field, geometry, scene, stl
from vortexfiber.cfd import case as vf_case
from vortexfiber.cfd import export, foam, pipeline

HAVE_FOAM = shutil.which("simpleFoam") is not None
if not HAVE_FOAM and os.environ.get("VORTEXFIBER_REQUIRE_OPENFOAM"):
    raise RuntimeError(foam.INSTALL_HINT)
needs_foam = pytest.mark.skipif(not HAVE_FOAM, reason="OpenFOAM not installed (CI installs it)")
B = geometry.condition("B")


# ------------------------------------------------------------------------------ without OpenFOAM
def test_open_surface_is_refused(tmp_path):
    parts = B.surfaces()
    parts["housing"] = parts["housing"][1:]       # one triangle missing: the walls do not close
    with pytest.raises(cfd.CFDError, match=r"do not close \(3 edges"):
        vf_case.write_surface(parts, tmp_path / "fluid.stl")
    assert vf_case.open_edges(np.concatenate(list(B.surfaces().values()))) == 0


def test_case_dictionaries_follow_the_nozzle(tmp_path):
    for cond in ("A", "E"):
        nz = geometry.condition(cond)
        c = vf_case.write_case(nz, tmp_path / cond, vf_case.CaseSettings(mesh="coarse"), cond)
        text = (c / "system" / "topoSetDict").read_text()
        assert f"p1 (0 {-nz.H * 1e-3:.9g} 0)" in text and f"radius {nz.D / 2 * 1e-3:.9g}" in text
        stl = (c / "constant" / "triSurface" / "fluid.stl").read_text()
        assert [ln.split()[1] for ln in stl.splitlines() if ln.startswith("solid")] == list(vf_case.PARTS)
        assert "realizableKE" in (c / "constant" / "turbulenceProperties").read_text()
        # the point for snappyHexMesh lies in the fluid
        assert scene.fluid_mask(nz, vf_case.location_in_mesh(nz)[None])[0] == 1.0
    with pytest.raises(ValueError, match="unknown mesh level"):
        vf_case.CaseSettings(mesh="huge")


def test_jet_exit_level_refines_each_jet_exit(tmp_path):
    nz = geometry.condition("B")
    plain = vf_case.write_case(nz, tmp_path / "plain", vf_case.CaseSettings(mesh="coarse"), "B")
    assert "jetexit" not in (plain / "system" / "snappyHexMeshDict").read_text()
    c = vf_case.write_case(nz, tmp_path / "exit", vf_case.CaseSettings(mesh="coarse", jet_exit_level=4), "B")
    text = (c / "system" / "snappyHexMeshDict").read_text()
    for k, (entry, d) in enumerate(nz.jets()):
        assert f"jetexit{k} {{ mode inside; levels ((1e15 4)); }}" in text
        # the cylinder spans the orifice's exit: 0.6 mm either side of it along the jet
        exit_ = entry + nz.jet_length * d
        reg = vf_case.refinement_regions(nz, 4)[f"jetexit{k}"]
        assert np.allclose((reg[0] + reg[1]) / 2, exit_ * 1e-3) and np.isclose(np.linalg.norm(reg[1] - reg[0]), 1.2e-3)
    assert vf_case.refinement_regions(nz, 4)["jetexit0"][3] == 4
    with pytest.raises(ValueError, match="jet_exit_level must be 3"):
        vf_case.CaseSettings(mesh="coarse", jet_exit_level=6)


def test_wall_band_covers_the_chamber_and_cone_walls(tmp_path):
    nz = geometry.condition("B")
    plain = vf_case.write_case(nz, tmp_path / "plain", vf_case.CaseSettings(mesh="coarse", wall_band_level=0), "B")
    assert "wallband" not in (plain / "system" / "snappyHexMeshDict").read_text()
    assert not (plain / "constant" / "triSurface" / "wallband.stl").exists()
    c = vf_case.write_case(nz, tmp_path / "band", vf_case.CaseSettings(mesh="coarse"), "B")    # the default
    assert "wallband { mode distance; levels ((0.00015 3)); }" in (c / "system" / "snappyHexMeshDict").read_text()
    band = stl.read_stl(c / "constant" / "triSurface" / "wallband.stl") * 1e3     # mm
    y, r = band[..., 1], np.hypot(band[..., 0], band[..., 2])
    assert y.max() == pytest.approx(nz.chamber_top, abs=1e-3) and y.min() == pytest.approx(nz.y_cone1, abs=1e-3)
    assert r.min() > nz.D / 2 - 0.01 and r.max() < nz.r_outlet + 0.01      # no roof, channel, jet or outlet tube
    # the band's area is the chamber wall's (less the four jet openings) plus the cone's, within 2 %
    cone = math.pi * (nz.D / 2 + nz.r_outlet) * math.hypot(nz.r_outlet - nz.D / 2, nz.cone_length)
    wall = math.pi * nz.D * (nz.chamber_top - nz.y_cone0)
    area = 0.5 * np.linalg.norm(np.cross(band[:, 1] - band[:, 0], band[:, 2] - band[:, 0]), axis=1).sum()
    assert area < cone + wall and area == pytest.approx(cone + wall, rel=0.02)
    with pytest.raises(ValueError, match="wall_band_level must be 0"):
        vf_case.CaseSettings(mesh="coarse", wall_band_level=2)


def test_wall_function_and_y_plus_monitor(tmp_path):
    nz = geometry.condition("B")
    std = vf_case.write_case(nz, tmp_path / "std", vf_case.CaseSettings(mesh="coarse"), "B")    # the default
    spa = vf_case.write_case(nz, tmp_path / "spa", vf_case.CaseSettings(mesh="coarse", wall_function="spalding"), "B")
    wall = '"(housing|spindle)" {{ type {}; value uniform 0; }}'
    assert wall.format("nutkWallFunction") in (std / "0.orig" / "nut").read_text()
    assert wall.format("nutUSpaldingWallFunction") in (spa / "0.orig" / "nut").read_text()
    for c in (std, spa):     # k and epsilon keep their wall functions; y+ is written with the fields
        assert "kqRWallFunction" in (c / "0.orig" / "k").read_text()
        assert "epsilonWallFunction" in (c / "0.orig" / "epsilon").read_text()
        assert "yPlus { type yPlus;" in (c / "system" / "monitors").read_text()
    with pytest.raises(ValueError, match="unknown wall_function 'lowRe'"):
        vf_case.CaseSettings(mesh="coarse", wall_function="lowRe")


def test_y_plus_statistics_weight_by_area():
    # a unit square and a triangle of area 0.5 (rows of point indices)
    pts = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0, 0, 1]], float)
    assert export.face_areas(pts, np.array([[0, 1, 2, 3]])) == pytest.approx([1.0])
    assert export.face_areas(pts, np.array([[0, 1, 4]])) == pytest.approx([0.5])
    # three faces: y+ 2 on 10 % of the area, 20 on 30 %, 50 on 60 %
    s = export.y_plus_stats(np.array([50.0, 2.0, 20.0]), np.array([6.0, 1.0, 3.0]))
    assert s["faces"] == 3 and s["area_mm2"] == pytest.approx(10e6)
    assert s["mean"] == pytest.approx(0.1 * 2 + 0.3 * 20 + 0.6 * 50)
    assert (s["p05"], s["p50"], s["p95"], s["max"]) == (2.0, 50.0, 50.0, 50.0)
    assert s["area_below_5"] == pytest.approx(0.1) and s["area_below_11.53"] == pytest.approx(0.1)
    assert s["area_below_30"] == pytest.approx(0.4)


def test_polydata_of_a_wall_patch_is_read(tmp_path):
    # the layout foamToVTK -legacy -ascii writes for a patch: time as field data, then the faces
    f = tmp_path / "housing_300.vtk"
    f.write_text("# vtk DataFile Version 2.0\nhousing\nASCII\nDATASET POLYDATA\nFIELD FieldData 1\n"
                 "TimeValue 1 1 float\n300\nPOINTS 5 float\n0 0 0 1 0 0 1 1 0\n0 1 0 0 0 1\n"
                 "POLYGONS 2 9\n4 0 1 2 3\n3 0 1 4\nCELL_DATA 2\nFIELD attributes 1\nyPlus 1 2 float\n12.5 3\n")
    pts, faces, cell = export.read_polydata(f)
    assert pts.shape == (5, 3) and [list(x) for x in faces] == [[0, 1, 2, 3], [0, 1, 4]]
    assert list(cell) == ["yPlus"] and list(cell["yPlus"]) == [12.5, 3.0]
    f.write_text(f.read_text().replace("CELL_DATA", "LINES 1 3\n2 0 1\nCELL_DATA"))
    with pytest.raises(cfd.CFDError, match="unexpected 'LINES'"):
        export.read_polydata(f)


def test_missing_openfoam_says_how_to_install(monkeypatch, capsys):
    monkeypatch.setenv("PATH", "/nonexistent")
    with pytest.raises(cfd.OpenFOAMMissing, match=r"apt-get update && apt-get install -y openfoam"):
        foam.project_dir()
    from vortexfiber.cli import main

    assert main(["cfd", "--condition", "B", "--out", "/tmp/never-written"]) == 3
    assert "apt-get install -y openfoam" in capsys.readouterr().err
    assert not pathlib.Path("/tmp/never-written").exists()
    g = cfd.shipped_field("B")            # the shipped field needs no OpenFOAM
    assert g.mask.sum() > 0


def test_failing_checkmesh_is_an_error(tmp_path, monkeypatch):
    bad = ("    cells:            65071\n    hexahedra:     55699\n    polyhedra:     5755\n"
           " ***Max skewness = 4.1392243, 1 highly skew faces detected which may impair the quality of the results\n"
           "Failed 1 mesh checks.\n\nEnd\n")
    chk = pipeline.check_mesh_log(bad)
    assert chk["cells"] == 65071 and chk["failed_checks"] == 1 and not chk["ok"]

    c = vf_case.write_case(B, tmp_path / "c", vf_case.CaseSettings(mesh="coarse", nprocs=1), "B")

    def fake_run(case, app, args=(), nprocs=1, log=None, on_line=None):
        p = case / (log or f"log.{app}")
        p.write_text(bad if app == "checkMesh" else "End\n")
        return p

    monkeypatch.setattr(foam, "run", fake_run)
    monkeypatch.setattr(foam, "project_dir", lambda: pathlib.Path("/"))
    with pytest.raises(cfd.CFDError, match=r"checkMesh: the mesh .* fails 1 check.*\n.*cells:\s+65071"):
        pipeline.mesh(c, 1, say=lambda *a: None)
    assert not (c / ".done-mesh").exists()


def test_diverged_or_short_logs_are_errors(tmp_path):
    log = tmp_path / "log.simpleFoam.0"
    body = "".join(f"Time = {i}\n\nsmoothSolver:  Solving for Ux, Initial residual = 0.01, Final residual = 1e-4\n"
                   for i in range(1, 41))
    log.write_text(body + "Time = 41\n\nsmoothSolver:  Solving for Ux, Initial residual = nan, Final residual = nan\n")
    with pytest.raises(cfd.CFDError, match=r"diverged .* at iteration 41 .*\n(.*\n)*.*residual = nan"):
        pipeline.check_log(log, 100)
    log.write_text(body + "\nEnd\n")
    with pytest.raises(cfd.CFDError, match="stopped early .* iteration 40 of 100"):
        pipeline.check_log(log, 100)
    log.write_text(body + "#0  Foam::error::printStack(Foam::Ostream&)\n")
    with pytest.raises(cfd.CFDError, match="diverged"):
        pipeline.check_log(log, 40)
    assert pipeline.check_log(log.parent / _write(log.parent / "ok", body + "\nEnd\n"), 40) == 40


def test_section_monitors_cut_the_study_planes(tmp_path):
    """Each cross-section of the mesh study is monitored every iteration (a cutting plane 0.1 um
    above it); the field average of window n is its own function object, started afresh."""
    c = vf_case.write_case(B, tmp_path / "c", vf_case.CaseSettings(mesh="coarse"), "B")
    text = (c / "system" / "monitors").read_text()
    for y in cfd.SECTIONS_MM:
        line = next(ln for ln in text.splitlines() if ln.startswith(vf_case.section_monitor_name(y) + " "))
        assert f"point (0 {y * 1e-3 + 1e-7:.9g} 0); normal (0 1 0);" in line and "fields (mag(U))" in line
    assert "fieldAverage1\n" in text and "timeStart 300;" in text and "fieldAverage2" not in text
    assert "fieldAverage3\n" in vf_case.monitors(B, 900, 3)
    with pytest.raises(ValueError, match="window must be >= 1, got 0"):
        vf_case.CaseSettings(window=0)


def _monitor_file(case: pathlib.Path, name: str, fname: str, its, vals, start: int = 0) -> None:
    d = case / "postProcessing" / name / str(start)
    d.mkdir(parents=True, exist_ok=True)
    (d / fname).write_text("# Time  value\n" + "".join(f"{i} {float(v)!r}\n" for i, v in zip(its, vals)))


def test_section_intervals_are_batch_means(tmp_path):
    """The 95 % interval of a monitored section mean: Student t over 5 consecutive batch means;
    a section monitor that started after the window's start gives none."""
    from scipy import stats

    its = np.arange(1, 401)
    for name in ("tipZoneSpeed",):
        _monitor_file(tmp_path, name, "volFieldValue.dat", its, np.full(400, 90.0))
    for name in ("tipPlaneSpeed", "flux_jet_inlet", *(f"flux_{p}" for p in vf_case.OPEN)):
        _monitor_file(tmp_path, name, "surfaceFieldValue.dat", its, np.zeros(400))
    # iterations 101..400 in five batches of 60 with means 100, 101, ..., 104 (+-1 alternating inside)
    vals = np.where(its > 100, 100.0 + (its - 101) // 60, 50.0) + np.where(its % 2, 1.0, -1.0)
    _monitor_file(tmp_path, vf_case.section_monitor_name(0.5), "surfaceFieldValue.dat", its, vals)
    _monitor_file(tmp_path, vf_case.section_monitor_name(-0.5), "surfaceFieldValue.dat", its[200:], vals[200:], 200)
    mon = pipeline.Monitors.read(tmp_path)
    assert set(mon.sections) == {0.5, -0.5}
    assert mon.section_intervals(since=100) is None          # y = -0.5 mm is monitored from 201 only
    del mon.sections[-0.5]
    got = mon.section_intervals(since=100)["0.5"]
    assert (got["iterations"], got["batches"]) == (300, 5) and got["mean"] == pytest.approx(102.0, abs=1e-12)
    assert got["half_width_95"] == pytest.approx(stats.t.ppf(0.975, 4) * math.sqrt(2.5) / math.sqrt(5), rel=1e-12)
    assert mon.section_intervals(since=395) is None          # fewer than 2 iterations per batch
    assert pipeline.Monitors(its, its * 0.0, its * 0.0).section_intervals(100) is None   # an older case


def _finished_folder(tmp_path: pathlib.Path, iterations: int = 300) -> pathlib.Path:
    """A finished 'vortexfiber cfd' folder as the pipeline leaves it, without a solution inside."""
    import json

    out = tmp_path / "B"
    c = vf_case.write_case(B, out / "case", vf_case.CaseSettings(mesh="coarse", iterations=iterations), "B")
    for rank in (0, 1):
        d = c / f"processor{rank}" / str(iterations)
        d.mkdir(parents=True)
        for f in ("U", "UMean", "kMean", "epsilonMean", "p"):
            (d / f).write_text(f)
    for f in ("field.npz", "summary.json", "summary.txt", "speed_midplane.png", "speed_jetplane.png"):
        (out / f).write_text(f)
    for stage in ("mesh", "solve", "export"):
        (c / f".done-{stage}").write_text(json.dumps({}))
    return out


def test_new_window_continues_a_finished_case(tmp_path):
    import json

    out = _finished_folder(tmp_path)
    assert pipeline.new_window(out, 250, say=lambda *a: None) == 550
    c = out / "case"
    assert sorted(p.name for p in (out / "window-1").iterdir()) == sorted(
        ["field.npz", "summary.json", "summary.txt", "speed_midplane.png", "speed_jetplane.png"])
    assert not (out / "field.npz").exists() and not (c / ".done-solve").exists() and not (c / ".done-export").exists()
    s = pipeline.settings_of(c)
    assert (s.iterations, s.average_last, s.window) == (550, 250, 2)
    assert json.loads((c / "vortexfiber-case.json").read_text())["nozzle"]["H"] == B.H
    for rank in (0, 1):   # the solution stays, its averages go: fieldAverage2 starts at 300
        assert sorted(p.name for p in (c / f"processor{rank}" / "300").iterdir()) == ["U", "p"]
    mon = (c / "system" / "monitors").read_text()
    assert "fieldAverage2\n" in mon and "timeStart 300;" in mon
    assert "endTime 550;" in (c / "system" / "controlDict").read_text()
    # an unfinished window, a short one, a solution that is not at the case's end: refused
    with pytest.raises(cfd.CFDError, match="needs a finished case"):
        pipeline.new_window(out, 250)
    out2 = _finished_folder(tmp_path / "x")
    with pytest.raises(cfd.CFDError, match="--more 150: .* at least 200"):
        pipeline.new_window(out2, 150)
    shutil.rmtree(out2 / "case" / "processor1" / "300")
    (out2 / "case" / "processor0" / "300").rename(out2 / "case" / "processor0" / "250")
    with pytest.raises(cfd.CFDError, match="latest solution is at iteration 250, not at the case's end 300"):
        pipeline.new_window(out2, 250)
    assert (out2 / "field.npz").exists() and not (out2 / "window-1").exists()     # nothing moved


def test_resume_with_another_wall_function_is_refused(tmp_path, monkeypatch):
    monkeypatch.setattr(foam, "project_dir", lambda: tmp_path)
    out = _finished_folder(tmp_path / "std")         # made with the standard wall function
    with pytest.raises(cfd.CFDError, match="holds a different case .*wall function"):
        cfd.run("B", "coarse", 2, out, iterations=300, say=lambda *a: None, wall_function="spalding")


def test_more_needs_a_case_to_continue(tmp_path, monkeypatch):
    monkeypatch.setattr(foam, "project_dir", lambda: tmp_path)
    with pytest.raises(cfd.CFDError, match="--more: .* holds no case to continue"):
        cfd.run("B", "coarse", 2, tmp_path / "none", more=300, say=lambda *a: None)


def _write(p: pathlib.Path, text: str) -> str:
    p.write_text(text)
    return p.name


def test_compact_round_trip(tmp_path):
    rng = np.random.default_rng(1)
    shape = (6, 7, 8)
    m = (rng.random(shape) > 0.4).astype(float)
    u = rng.normal(size=shape + (3,)) * m[..., None]
    from vortexfiber.field import Grid

    g = Grid([0, 0, 0], [1e-4] * 3, u, 1.225, 1.79e-5, None, m, extra={"k": rng.random(shape) * m})
    p = export.save_compact(g, tmp_path / "f.npz", {"kind": "test"})
    h = export.load_compact(p)
    assert np.allclose(h.velocity, u, rtol=1e-6, atol=1e-6) and np.array_equal(h.mask, m)
    assert np.allclose(h.extra["k"], g.extra["k"], atol=1e-6) and h.meta["kind"] == "test"
    h2 = export.load_compact(p, 2)
    assert h2.shape == (3, 4, 4) and np.allclose(h2.velocity, u[::2, ::2, ::2], atol=1e-6)
    g.write_vtk(tmp_path / "f.vtk")
    from vortexfiber.field import read_vtk

    assert np.allclose(read_vtk(tmp_path / "f.vtk").extra["k"], g.extra["k"])


def test_export_samples_the_cells_not_the_wall_points(tmp_path):
    """Two hexahedra in a row (as foamToVTK writes them: point and cell arrays). The points are zero
    on the no-slip wall; cell sampling gives every grid point its cell's value, point sampling
    interpolates down to the wall (the thinning of a wall jet)."""
    import meshio

    x = np.array([0.0, 1.0, 2.0]) * 1e-3
    P = np.array([[xi, y, z] for z in (0.0, 1e-3) for y in (0.0, 1e-3) for xi in x])   # x fastest

    def pid(i, j, k):
        return i + 3 * (j + 2 * k)

    hexes = np.array([[pid(i, 0, 0), pid(i + 1, 0, 0), pid(i + 1, 1, 0), pid(i, 1, 0),
                       pid(i, 0, 1), pid(i + 1, 0, 1), pid(i + 1, 1, 1), pid(i, 1, 1)] for i in (0, 1)])
    pu = np.zeros((len(P), 3))
    pu[P[:, 0] == 1e-3, 0] = 10.0                 # the middle points; the end faces x = 0, 2 mm are walls
    cu = np.array([[30.0, 0.0, 0.0], [50.0, 1.0, 0.0]])
    pk = np.full(len(P), 2.0)
    m = meshio.Mesh(P, [("hexahedron", hexes)],
                    point_data={"UMean": pu, "kMean": pk, "epsilonMean": pk * 10},
                    cell_data={"UMean": [cu], "kMean": [np.array([3.0, 4.0])], "epsilonMean": [np.array([5.0, 6.0])]})
    vtu = tmp_path / "internal.vtu"
    meshio.write(vtu, m)
    src = export.read_source(vtu)
    h = 0.25e-3
    box = (0.0, 2e-3, 0.0, 1e-3, 0.0, 1e-3)
    gc = field.resample(src, h, box, density=1.2, viscosity=1.8e-5, sampling="cell")
    gp = field.resample(src, h, box, density=1.2, viscosity=1.8e-5, sampling="point")
    assert gc.meta["sampling"] == "cell" and gp.meta["sampling"] == "point"
    xs = gc.axes()[0]
    inner = (xs > 0) & (xs < 1e-3)
    assert np.all(gc.velocity[inner, :, :, 0] == 30.0) and np.all(gc.extra["k"][inner] == 3.0)
    right = (xs > 1e-3) & (xs < 2e-3)
    assert np.all(gc.velocity[right, :, :, 1] == 1.0) and np.all(gc.extra["epsilon"][right] == 6.0)
    # point sampling: linear from 0 on the wall to 10 in the middle
    np.testing.assert_allclose(gp.velocity[:, 0, 0, 0], 10.0 * (1 - np.abs(xs - 1e-3) / 1e-3), atol=1e-12)
    with pytest.raises(ValueError, match="sampling"):
        field.resample(src, h, box, sampling="nearest")
    with pytest.raises(ValueError, match="cell values"):
        field.resample(field.Source(P, pu, tets=src.tets), h, box, sampling="cell")


def _hex_block(nx, ny, nz, h, shear=0.0):
    """A block of nx x ny x nz hexahedra of size h (x sheared by shear * y), as a Source of
    tetrahedra with one velocity per cell: u_x = 10 + cell layer index in y."""
    P = np.array([[i * h + shear * j * h, j * h, k * h] for k in range(nz + 1) for j in range(ny + 1)
                  for i in range(nx + 1)])

    def pid(i, j, k):
        return i + (nx + 1) * (j + (ny + 1) * k)

    hexes, layer = [], []
    for k in range(nz):
        for j in range(ny):
            for i in range(nx):
                hexes.append([pid(i, j, k), pid(i + 1, j, k), pid(i + 1, j + 1, k), pid(i, j + 1, k),
                              pid(i, j, k + 1), pid(i + 1, j, k + 1), pid(i + 1, j + 1, k + 1), pid(i, j + 1, k + 1)])
                layer.append(j)
    hexes = np.array(hexes)
    from vortexfiber.field.sources import _SPLIT

    tets = np.vstack([hexes[:, t] for t in _SPLIT["hexahedron"]])
    lay = np.concatenate([np.array(layer)] * len(_SPLIT["hexahedron"]))
    u = np.zeros((len(tets), 3))
    u[:, 0] = 10.0 + lay
    return field.Source(P, np.zeros((len(P), 3)), tets=tets, cell_values={"velocity": u})


def test_mesh_sections_are_the_exact_area_average():
    """The cross-section mean on the mesh (seed Fig. 10's surface average): every plane cuts the
    block's whole cross-section (also through sheared cells, where the cuts are triangles and
    quadrilaterals of every shape), each cell weighted by its cut area; a plane on a layer of
    faces gives the mean of the two layers."""
    h = 1e-4
    src = _hex_block(4, 5, 3, h, shear=0.3)
    for y in (0.37e-4, 1.5e-4, 2.9e-4, 4.99e-4):
        np.testing.assert_allclose(cfd.section_areas(src.points, src.tets, y).sum(), 4 * h * 3 * h, rtol=1e-12)
    s = cfd.mesh_section_speeds(src, (0.15, 0.37, 0.2, 0.499))
    assert s[0.15] == pytest.approx(11.0, rel=1e-12)      # inside layer 1
    assert s[0.37] == pytest.approx(13.0, rel=1e-12)      # inside layer 3
    assert s[0.2] == pytest.approx(11.5, rel=1e-9)        # on the faces between layers 1 and 2
    assert s[0.499] == pytest.approx(14.0, rel=1e-12)
    # a cell-constant field that varies in x: the cut areas weight it
    src.cell_values["velocity"][:, 0] = src.points[src.tets][:, :, 0].mean(axis=1) > 2 * h
    a = cfd.section_areas(src.points, src.tets, 2.5e-4)
    expect = (a * src.cell_values["velocity"][:, 0]).sum() / a.sum()
    # (rel 1e-8: the section is the mean of the planes 1e-4 of a cell height either side)
    assert cfd.mesh_section_speeds(src, (0.25,))[0.25] == pytest.approx(expect, rel=1e-8)
    with pytest.raises(ValueError, match="misses the mesh"):
        cfd.mesh_section_speeds(src, (1.0,))


def test_explicit_cfd_dir_wins_over_the_shipped_field(tmp_path):
    """A sweep on another mesh level (--cfd-dir) must use that folder's field for B too, not the
    shipped one; without the folder, B falls back to the shipped field."""
    import json
    from dataclasses import asdict

    from vortexfiber.field import Grid

    folder = tmp_path / "cfd-B"
    (folder / "case").mkdir(parents=True)
    (folder / "case" / ".done-export").write_text("{}")
    (folder / "case" / "vortexfiber-case.json").write_text(json.dumps({"nozzle": asdict(B)}))
    shape = (3, 3, 3)
    g = Grid([0, 0, 0], [1e-4] * 3, np.full(shape + (3,), 7.0), 1.225, 1.79e-5, None, np.ones(shape))
    export.save_compact(g, folder / "field.npz", {"kind": "CFD test"})
    h, origin = cfd.field_for("B", cfd_dir=folder, spacing=1e-4)
    assert origin == str(folder / "field.npz") and np.all(h.velocity == 7.0)
    h2, origin2 = cfd.field_for("B", cfd_dir=tmp_path / "none", spacing=2e-4)
    assert origin2.startswith("shipped")


def test_shipped_field_is_cfd_at_the_seed_speed():
    p = cfd.shipped_path("B")
    assert p.stat().st_size <= 20e6
    g = cfd.shipped_field("B", 1e-4)
    assert "CFD" in g.meta["kind"]
    assert np.all(g.velocity[g.mask < 0.5] == 0.0) and np.all(np.isfinite(g.velocity))
    # calibrated on the field the fiber feels, the mean field: 90 m/s within 10 % over the 1 mm
    # above the spindle inlet face (the solver's mean of |U| there is faster: the swirl is unsteady)
    assert abs(cfd.characteristic_speed(g, B) - 90.0) <= 9.0
    assert g.meta["jet_speed_m_s"] == cfd.DEFAULT_JET_SPEED
    ch = cfd.flow_checks(g, B, g.meta["flux_m3_s"])
    assert ch["counterflow_above_spindle_inlet"] and ch["fiber_inlet_sucks"]
    assert ch["swirl_sense_about_plus_y"] == ch["jets_swirl_sense"]
    # the fluid mask from the mesh has the nozzle's fluid volume (STL 335 mm^3 with the jets)
    assert abs(g.mask.sum() * 1e-12 * 1e9 - 335.0) / 335.0 < 0.03
    assert {"k", "epsilon"} <= set(g.extra)


# ------------------------------------------------------------------------------ with OpenFOAM
@pytest.fixture(scope="module")
def coarse(tmp_path_factory):
    out = tmp_path_factory.mktemp("cfd") / "B-coarse"
    # without the wall band (94k cells instead of 163k), to stay within the test's 5 minutes; the
    # band's case dictionaries are checked above
    summary = cfd.run("B", "coarse", 2, out, iterations=300, spacing=2e-4, say=lambda *a: None, progress=False,
                      extensions=0, require_converged=False, wall_band_level=0)
    return out, summary


@needs_foam
def test_coarse_case_end_to_end(coarse):
    out, s = coarse
    sol = s["solve"]
    assert s["mesh_info"]["ok"] and 70000 < s["mesh_info"]["cells"] < 130000
    assert sol["iterations"] == 300
    assert sol["mass_imbalance"] < 0.01                     # mass balance within 1 %
    f = s["flow"]
    assert f["swirl_sense_about_plus_y"] == f["jets_swirl_sense"] == scene.swirl_sense(B)
    assert f["counterflow_above_spindle_inlet"]             # u_y > 0 on the axis 0.1 mm above the tip face
    assert f["fiber_inlet_sucks"] and sol["flux_m3_s"]["inlet"] < 0
    assert sol["flux_m3_s"]["vortex_outlet"] > 0
    g = cfd.load_from(out / "field.npz", 2e-4)
    assert np.all(np.isfinite(g.velocity)) and np.all(np.isfinite(g.extra["k"]))
    assert np.all(g.velocity[g.mask < 0.5] == 0.0)          # zero in and beyond the walls
    assert 40 < s["characteristic_speed_m_s"]["monitor_tip_zone"] < 140
    # the cross-sections on the mesh; the 0.2 mm grid's planes lie up to 0.1 mm off them, which moves
    # its means by up to 9 % here (docs/cfd.md)
    ms, gs = s["mesh_section_speeds_m_s"], s["section_speeds_m_s"]
    assert list(ms) == list(gs) == list(cfd.SECTIONS_MM)
    for y in ms:
        assert abs(ms[y] - gs[y]) < 0.15 * gs[y], (y, ms[y], gs[y])
    for png in s["figures"]:
        assert pathlib.Path(png).stat().st_size > 10000
    # y+ of the wall cells: the mesh's wall patches carry the nozzle's wall area (within 1 %)
    yp, parts = s["wall_y_plus"], B.surfaces()
    for patch in vf_case.WALLS:
        tri = np.asarray(parts[patch])
        stl_area = 0.5 * np.linalg.norm(np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]), axis=1).sum()
        assert yp[patch]["area_mm2"] == pytest.approx(stl_area, rel=0.01), patch
        assert 0 < yp[patch]["p05"] <= yp[patch]["p50"] <= yp[patch]["p95"] <= yp[patch]["max"]
    assert yp["walls"]["faces"] == yp["housing"]["faces"] + yp["spindle"]["faces"]
    assert "wall y+ at the last iteration" in (out / "summary.txt").read_text()
    # resumable: a second call reuses every stage
    again = cfd.run("B", "coarse", 2, out, iterations=300, spacing=2e-4, say=lambda *a: None, progress=False,
                    extensions=0, require_converged=False, wall_band_level=0)
    assert again["solve"] == sol


@needs_foam
def test_short_fiber_run_on_the_coarse_field(coarse, tmp_path):
    out, _ = coarse
    files = scene.write(tmp_path / "run", scene.NozzleScene(field_source=str(out / "field.npz"), duration=2e-5))
    assert "CFD" in files.scene_info()["field"]["kind"]
    res = scene.run(files)
    assert np.all(np.isfinite(res["x"])) and res["step"] == files.scene_info()["run"]["nsteps"]
    assert res["max_reynolds"] > 0


@needs_foam
def test_early_stopped_solver_is_detected(coarse, tmp_path):
    out, _ = coarse
    c = tmp_path / "short"
    shutil.copytree(out / "case", c, ignore=shutil.ignore_patterns("processor*", "[1-9]*", "postProcessing", "VTK",
                                                                 ".done-solve", ".done-export", "log.simpleFoam*"))
    s = pipeline.settings_of(c)
    s.iterations = 30
    s.average_last = 10
    # the solver is told to stop after its first iteration: an early stop the pipeline must catch
    (c / "system" / "controlDict").write_text(vf_case.control(s).replace("stopAt endTime;", "stopAt writeNow;"))
    meta = (c / "vortexfiber-case.json")
    import json

    m = json.loads(meta.read_text())
    m["settings"]["iterations"] = 30
    m["settings"]["average_last"] = 10
    meta.write_text(json.dumps(m))
    with pytest.raises(cfd.CFDError, match=r"stopped early .* iteration 1 of 30(.*\n)+.*End"):
        pipeline.solve(c, 2, say=lambda *a: None, progress=False, extensions=0)
    assert not (c / ".done-solve").exists()


@needs_foam
def test_initial_from_maps_another_solution(coarse, tmp_path, monkeypatch):
    """--initial-from: time 0 of a new case holds the mapped solution (non-uniform U, the fields of
    0.orig only), also for a case given by a relative path (OpenFOAM runs in the case folder);
    another nozzle or an unsolved folder is refused with its reason."""
    out, _ = coarse
    c = tmp_path / "mapped"
    shutil.copytree(out / "case", c, ignore=shutil.ignore_patterns("processor*", "[1-9]*", "postProcessing", "VTK",
                                                                 ".done-solve", ".done-export", "log.*"))
    monkeypatch.chdir(tmp_path)
    pipeline._prepare_fields(pathlib.Path("mapped"), 1, out)
    assert sorted(p.name for p in (c / "0").iterdir()) == sorted(p.name for p in (c / "0.orig").iterdir())
    head = (c / "0" / "U").read_bytes()[:4000]
    assert b"internalField   nonuniform" in head or b"internalField nonuniform" in head
    with pytest.raises(vf_case.CFDError, match="not a finished 'vortexfiber cfd' folder"):
        pipeline._prepare_fields(c, 1, tmp_path)
    import json

    meta = json.loads((c / "vortexfiber-case.json").read_text())
    meta["nozzle"]["H"] = 1.45
    (c / "vortexfiber-case.json").write_text(json.dumps(meta))
    with pytest.raises(vf_case.CFDError, match="its nozzle differs"):
        pipeline._prepare_fields(c, 1, out)


@needs_foam
def test_more_adds_an_averaging_window(coarse, tmp_path):
    """--more: 200 more iterations in a new averaging window; the first window's results are kept,
    the section monitors give the new window's section means an interval."""
    import json

    out, first = coarse
    w = tmp_path / "B-coarse"
    shutil.copytree(out, w, ignore=shutil.ignore_patterns("VTK"))
    s = cfd.run("B", "coarse", 2, w, iterations=300, spacing=2e-4, say=lambda *a: None, progress=False,
                extensions=0, require_converged=False, wall_band_level=0, more=200)
    sol = s["solve"]
    assert sol["iterations"] == 500 and sol["averaged_from"] == 300 and s["window"] == 2
    kept = json.loads((w / "window-1" / "summary.json").read_text())
    assert kept["mesh_section_speeds_m_s"] == json.loads((out / "summary.json").read_text())["mesh_section_speeds_m_s"]
    assert "U: starting averaging at time 300" in (w / "case" / "log.simpleFoam.300").read_text()
    iv = sol["section_speeds_monitored_m_s"]
    assert list(iv) == [str(y) for y in cfd.SECTIONS_MM]
    for y in cfd.SECTIONS_MM:
        v = iv[str(y)]
        assert v["iterations"] == 200 and 0 < v["half_width_95"] < 0.1 * v["mean"], (y, v)
        # the time mean of |U| bounds |time mean of U| from above, cell by cell (1 %: the monitor's
        # plane sits on one side of a layer of cell faces, the mesh section averages both)
        mesh = s["mesh_section_speeds_m_s"][y]
        assert v["mean"] > 0.99 * mesh, (y, v, mesh)
        assert abs(mesh - kept["mesh_section_speeds_m_s"][str(y)]) < 0.1 * mesh     # the next window, not another flow
    assert "window 2" in (w / "summary.txt").read_text()
