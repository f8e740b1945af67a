"""The general scene (vortexfiber.general, scene files, docs/scene.md): the examples run on 1 and
2 ranks with the same result, held ends move as asked, and bad scene files stop with a clear
message before LAMMPS starts."""
from __future__ import annotations

import pathlib

import numpy as np
import pytest

import vortexfiber
from vortexfiber import cli, fiber, general, materials, scenefile

REPO = pathlib.Path(__file__).resolve().parents[1]
EXAMPLES = REPO / "examples"
CASES = ["duct/duct.toml", "box_fibers/box_fibers.toml", "fluent_export/fluent_export.toml",
         "nozzle_fibers/nozzle_fibers.toml"]


@pytest.mark.parametrize("case", CASES)
def test_example_same_on_one_and_two_ranks(case, tmp_path):
    sc = scenefile.load(EXAMPLES / case)
    one = sc.run(tmp_path / "one", nsteps=200)
    two = scenefile.load(EXAMPLES / case).run(tmp_path / "two", nsteps=200, nprocs=2)
    assert one["step"] == two["step"] == 200
    assert np.array_equal(one["ids"], np.arange(1, len(one["ids"]) + 1))
    assert np.array_equal(one["ids"], two["ids"])
    for r in (one, two):
        assert np.all(np.isfinite(r["x"])) and np.all(np.isfinite(r["v"]))
    # the beads moved (a run that did nothing would also agree)
    x0 = np.vstack([np.array(f["initial_points"]) for f in one["info"]["fibers"]])
    assert np.abs(one["x"] - x0).max() > 1e-9
    scale = np.abs(one["x"]).max()
    assert np.abs(one["x"] - two["x"]).max() < 1e-10 * scale
    # the named outputs: read from the lammps object (1 rank) and from the thermo log (2 ranks)
    assert one["outputs"].keys() == two["outputs"].keys()
    for k, v in one["outputs"].items():
        assert np.isfinite(v)
        assert v == pytest.approx(two["outputs"][k], rel=1e-6, abs=1e-30), k


def test_example_outputs_mean_what_they_are_named(tmp_path):
    """The duct: air along +x faster than the fiber drags it along +x; the accepted step of the full
    stiffness is below that of the bending springs alone; the fix's step fits the scene's."""
    res = scenefile.load(EXAMPLES / "duct/duct.toml").run(tmp_path / "d", nsteps=50)
    out = res["outputs"]
    assert out["force_x"] > 0 and abs(out["force_y"]) < 1e-3 * out["force_x"]
    assert res["info"]["run"]["dt"] < out["dt_stable"] < res["info"]["run"]["dt"] / 0.8 * 1.1
    assert 0 <= out["max_strain"] < 0.01 and out["max_reynolds"] > 0
    assert out["duct.impacts"] == out["impacts_total"] >= 0


def _single(tmp_path, first_end, last_end="free", n=100, **fiber_kw):
    kw = {"shape": "straight", "length": 1e-3, "rod_length": 1e-4, **fiber_kw}
    sc = general.Scene(
        fibers=[general.FiberSet(first_end=first_end, last_end=last_end, **kw)],
        field=general.Field(type="uniform", velocity=(0.0, 0.0, 4.0), bounds=(-1e-3, 3e-3, -1e-3, 1e-3, -1e-3, 1e-3),
                            spacing=2e-4, outside="still"),
        gravity=(0, 0, -9.81), duration=1e-6, name="held")
    files = sc.write(tmp_path / "s")
    return files, files.run(nsteps=n)


def test_drawn_end_moves_at_its_speed(tmp_path):
    v = np.array([3.0, -1.0, 0.5])
    files, res = _single(tmp_path, {"hold": "drawn", "beads": 3, "velocity": list(v)})
    info = res["info"]
    t = 100 * info["run"]["dt"]
    x0 = np.array(info["fibers"][0]["initial_points"])
    assert info["fibers"][0]["held"][0]["ids"] == [1, 3]
    np.testing.assert_allclose(res["x"][:3] - x0[:3], np.tile(v * t, (3, 1)), rtol=1e-9, atol=1e-15)
    np.testing.assert_allclose(res["v"][:3], np.tile(v, (3, 1)), rtol=1e-12)
    # the free beads do not follow the drawn end rigidly
    assert np.abs(res["x"][-1] - x0[-1] - v * t).max() > 1e-3 * np.linalg.norm(v * t)


def test_clamped_end_stays_put(tmp_path):
    files, res = _single(tmp_path, "clamped", last_end={"hold": "clamped", "beads": 1}, rod_length=None,
                         n_rods=10)
    x0 = np.array(res["info"]["fibers"][0]["initial_points"])
    assert np.array_equal(res["x"][:2], x0[:2]) and np.array_equal(res["x"][-1], x0[-1])
    assert np.abs(res["v"][[0, 1, -1]]).max() == 0.0
    assert np.abs(res["x"][5] - x0[5]).max() > 1e-12      # the middle moves with the gas


# ------------------------------------------------------------------ errors before LAMMPS starts
DUCT = (EXAMPLES / "duct/duct.toml").read_text()


def _fails(tmp_path, text, capsys, name="bad.toml", files=("duct.stl",)):
    """Run the scene file through the CLI: exit code 2, the message, and nothing written."""
    for f in files:
        (tmp_path / f).write_bytes((EXAMPLES / "duct" / f).read_bytes())
    path = tmp_path / name
    path.write_text(text)
    out = tmp_path / "out"
    with pytest.raises(SystemExit) as e:
        cli.main(["run-scene", str(path), "--out", str(out)])
    assert e.value.code == 2
    assert not out.exists()
    return capsys.readouterr().err


def test_duct_file_itself_is_fine(tmp_path, capsys):
    (tmp_path / "duct.stl").write_bytes((EXAMPLES / "duct" / "duct.stl").read_bytes())
    (tmp_path / "ok.toml").write_text(DUCT)
    assert cli.main(["run-scene", str(tmp_path / "ok.toml"), "--out", str(tmp_path / "o"), "--write-only"]) == 0
    assert (tmp_path / "o" / "in.scene").is_file() and not (tmp_path / "o" / "log.lammps").exists()
    from vortexfiber import run

    proc = run.run_script(tmp_path / "o" / "in.scene", {"nsteps": 5}, cwd=tmp_path / "o")    # plain lmp -in
    assert "SCENE_DONE steps 5" in proc.stdout
    assert cli.main(["run-scene", str(tmp_path / "ok.toml"), "--out", str(tmp_path / "o"), "--force",
                     "--steps", "10", "-np", "2"]) == 0
    assert "10 steps, 31 beads; max_strain " in capsys.readouterr().out
    assert vortexfiber.Scene is general.Scene


@pytest.mark.parametrize("old,new,expect", [
    ("friction = 0.3", "fricton = 0.3", ["unknown key 'fricton' in [[walls]] #1", "did you mean 'friction'"]),
    ("[run]", "[runs]", ["unknown key 'runs' in the top level", "did you mean 'run'"]),
    ("spacing = 2e-4", "spaceing = 2e-4", ["unknown key 'spaceing' in [field]", "did you mean 'spacing'"]),
    ("beads = 2,", "bead = 2,", ["unknown key 'bead' in [[fibers]] #1 first_end", "did you mean 'beads'"]),
    ("dt_factor = 0.8", "dt_facter = 0.8", ["unknown key 'dt_facter' in [run]", "did you mean 'dt_factor'"]),
    ('material = "cotton"', 'material = "coton"', ["unknown material 'coton'", "did you mean 'cotton'"]),
    ('file = "duct.stl"', 'file = "ducts.stl"', ["wall 'duct': file ducts.stl not found"]),
    ('"max_reynolds"]', '"max_reynold"]', ["unknown output 'max_reynold'", "did you mean 'max_reynolds'"]),
    ('"duct.impacts"', '"dukt.impacts"', ["'dukt' is not a wall of the scene", "did you mean 'duct'"]),
    ('model = "impulse"', 'model = "hertzian"', ["wall 'duct' model 'hertzian' is not one of impulse, hertz"]),
    ('"duct.impacts"', '"duct.impacts_total"', ["impacts_total counts all walls of a fix"]),
    ('outside = "still"', 'outside = "still"\noffset = [0.0, 1e-3, 0.0]', ["length_scale and offset place a file"]),
    ('[[walls]]', '[materials.my-fiber]\ndiameter = 2e-5\ndensity = 1000.0\nyoungs = 1e9\n\n[[walls]]',
     ["material name 'my-fiber' must be a word"]),
    ("position = [1.0e-3, 0.0, 0.2e-3]", "position = [1.0e-3, 0.0, 1.5e-3]",
     ["fiber 1 (fiber set 1) bead 3", "starts inside wall 'duct': behind its triangles"]),   # 1, 2 held
    ("position = [1.0e-3, 0.0, 0.2e-3]", "position = [1.0e-3, 0.0, 0.995e-3]",
     ["starts inside wall 'duct': overlapping it"]),
    ("position = [1.0e-3, 0.0, 0.2e-3]", "position = [4.0e-3, 0.0, 0.2e-3]",
     ["fiber 1 (fiber set 1) bead 22", "lies outside the field grid"]),
])
def test_scene_file_errors(tmp_path, capsys, old, new, expect):
    assert old in DUCT
    err = _fails(tmp_path, DUCT.replace(old, new, 1), capsys)
    for e in expect:
        assert e in err, err


def test_missing_field_export_and_masked_start(tmp_path, capsys):
    text = (EXAMPLES / "fluent_export/fluent_export.toml").read_text()
    err = _fails(tmp_path, text.replace('file = "export.txt"', 'file = "exprt.txt"'), capsys, files=())
    assert "field cfd: file exprt.txt not found" in err
    # the same export placed away from the fiber: its start lies outside the fluid
    (tmp_path / "export.txt").write_bytes((EXAMPLES / "fluent_export/export.txt").read_bytes())
    with pytest.raises(ValueError, match=r"fiber 1 \(fiber set 1\) bead 3 .* lies outside the field grid"):
        sc = scenefile.from_dict(_toml(text.replace("offset = [0.0, 0.0, 0.0]", "offset = [0.0, 5e-3, 0.0]")),
                                 tmp_path)
        sc.write(tmp_path / "o")
    assert not (tmp_path / "o").exists()


def _toml(text: str) -> dict:
    import tomllib

    return tomllib.loads(text)


def test_shape_parameters_and_layouts_are_checked():
    with pytest.raises(ValueError, match=r"radius is not a parameter of shape 'straight'"):
        general.FiberSet(shape="straight", length=1e-3, radius=1e-3).check("f")
    with pytest.raises(ValueError, match=r"layout 'random' needs region"):
        general.FiberSet(length=1e-3, layout="random", count=3).check("f")
    with pytest.raises(ValueError, match=r"count 2 needs layout 'random' or 'sliver'"):
        general.FiberSet(length=1e-3, count=2).check("f")
    with pytest.raises(ValueError, match=r"needs at least two fibers"):
        general.Scene(fibers=[general.FiberSet(length=1e-3)], fiber_contact=True).check()
    with pytest.raises(ValueError, match=r"3 beads, its held ends 4"):
        general.Scene(fibers=[general.FiberSet(length=2e-4, rod_length=1e-4, first_end="clamped",
                                               last_end="clamped")]).build()


def test_random_layout_places_fibers_apart_inside_the_region():
    sc = general.Scene(fibers=[general.FiberSet(length=1e-3, layout="random", count=6, seed=3,
                                                region=(0, 3e-3, 0, 3e-3, 0, 3e-3))],
                       walls=[general.Wall(name="box", box=(-1e-4, 3.1e-3, -1e-4, 3.1e-3, -1e-4, 3.1e-3))])
    fibs = sc.build()["fibers"]
    assert len(fibs) == 6
    for k, f in enumerate(fibs):
        assert np.all((f.points >= 0) & (f.points <= 3e-3))
        assert f.length == pytest.approx(1e-3)
        for g in fibs[:k]:
            d = np.linalg.norm(f.points[:, None] - g.points[None], axis=-1)
            assert d.min() >= 2 * f.diameter
    again = sc.build()["fibers"]
    assert all(np.array_equal(a.points, b.points) for a, b in zip(fibs, again))     # seeded
    with pytest.raises(ValueError, match=r"could not place fiber 1 of 1"):
        general.Scene(fibers=[general.FiberSet(length=5e-3, layout="random", count=1,
                                               region=(0, 1e-3, 0, 1e-3, 0, 1e-3))]).build()


def test_random_layout_keeps_the_fibers_of_one_set_apart_when_crowded():
    """Thirty 1 mm fibers in a 1.3 mm cube: placed independently, some would cross; every bead
    must stay two diameters from the beads of every other fiber of the same set."""
    fibs = general.Scene(fibers=[general.FiberSet(length=1e-3, n_rods=10, layout="random", count=30, seed=1,
                                                  region=(0, 1.3e-3, 0, 1.3e-3, 0, 1.3e-3))]).build()["fibers"]
    pts = np.vstack([f.points for f in fibs])
    owner = np.repeat(np.arange(len(fibs)), [len(f.points) for f in fibs])
    d = np.linalg.norm(pts[:, None] - pts[None], axis=-1)
    d[owner[:, None] == owner[None]] = np.inf
    assert d.min() >= 2 * fibs[0].diameter


def test_nozzle_example_is_ten_fibers_in_the_chamber_on_the_cfd_field():
    """examples/nozzle_fibers: ten fibers inside nozzle B's twist chamber on the shipped CFD grid
    (a .npz of vortexfiber cfd read by field type grid)."""
    from vortexfiber import cfd

    parts = scenefile.load(EXAMPLES / "nozzle_fibers" / "nozzle_fibers.toml").build()
    assert len(parts["fibers"]) == 10
    g, ref = parts["grid"], cfd.shipped_field("B", 2e-4)
    assert np.array_equal(g.velocity, ref.velocity) and np.allclose(g.origin, ref.origin)
    pts = np.vstack([f.points for f in parts["fibers"]])
    assert np.all(np.hypot(pts[:, 0], pts[:, 2]) < 3e-3) and np.all((pts[:, 1] > -1.05e-3) & (pts[:, 1] < 1e-3))


def test_sliver_is_parallel_and_spaced():
    fibs = general.Scene(fibers=[general.FiberSet(shape="crimped", length=1e-3, amplitude=2e-5, wavelength=4e-4,
                                                  rod_length=1e-4, layout="sliver", count=4, spacing=5e-5,
                                                  direction=(0, 0, 1), across=(1, 0, 0))]).build()["fibers"]
    for a, b in zip(fibs, fibs[1:]):
        np.testing.assert_allclose(b.points - a.points, np.tile([5e-5, 0, 0], (len(a.points), 1)), atol=1e-15)
    assert np.ptp(fibs[0].points[:, 2]) == pytest.approx(1e-3, rel=0.01)      # turned to +z


def test_cotton_defaults_come_from_materials():
    assert (fiber.COTTON_DIAMETER, fiber.COTTON_DENSITY, fiber.COTTON_MODULUS) == \
        (materials.COTTON.diameter, materials.COTTON.density, materials.COTTON.youngs) == (20e-6, 1540.0, 8e9)
    with pytest.raises(ValueError, match=r"unknown material 'cottn' \(did you mean 'cotton'\?\)"):
        materials.get("cottn")


def test_grid_file_is_scaled_placed_and_masked(tmp_path):
    """A field grid in mm (u_x = z in m/s with z in mm, so du_x/dz = 1000 1/s), placed 1 mm up in
    y, with its half x > 2 mm solid: the scene's grid has metres, the rotation of the scaled
    shear (omega_y = 500 rad/s), and a fiber in the solid half is refused."""
    from vortexfiber.field import from_function, read_vtk

    g = from_function(lambda p: np.stack([p[..., 2], 0 * p[..., 0], 0 * p[..., 0]], axis=-1),
                      (0, 4, -1, 1, -1, 1), 0.2, 1.2, 1.8e-5, lambda p: (p[..., 0] < 2.05).astype(float))
    g.write_vtk(tmp_path / "mm.vtk")
    field = dict(type="grid", file="mm.vtk", length_scale=1e-3, offset=(0, 1e-3, 0), outside="still")
    sc = general.Scene(fibers=[general.FiberSet(length=1e-3, position=(0.5e-3, 1e-3, 0))], field=field,
                       base=tmp_path)
    files = sc.write(tmp_path / "ok")
    out = read_vtk(files.folder / "field.vtk")
    np.testing.assert_allclose(out.origin, [0, 0, -1e-3], atol=1e-15)
    np.testing.assert_allclose(out.spacing, 2e-4)
    s = out.sample(np.array([[1e-3, 1e-3, 0.5e-3]]))
    np.testing.assert_allclose(s["velocity"][0], [0.5, 0, 0], atol=1e-12)
    np.testing.assert_allclose(s["omega"][0], [0, 500.0, 0], rtol=1e-9)
    bad = general.Scene(fibers=[general.FiberSet(length=1e-3, position=(2.5e-3, 1e-3, 0))], field=field,
                        base=tmp_path)
    with pytest.raises(ValueError, match=r"bead 1 at .* lies in a solid cell of the field's mask"):
        bad.write(tmp_path / "bad")
    assert not (tmp_path / "bad").exists()


def test_linear_field_and_box_walls(tmp_path):
    grad = [[0, 0, 100.0], [0, 0, 0], [-50.0, 0, 0]]
    sc = general.Scene(fibers=[general.FiberSet(length=1e-3)],
                       field=general.Field(type="linear", velocity=(1, 2, 3), gradient=grad, origin=(1e-3, 0, 0),
                                           bounds=(-1e-3, 2e-3, -1e-3, 1e-3, -1e-3, 1e-3), spacing=1e-4),
                       walls=[general.Wall(name="box", box=(-1e-3, 2e-3, -1e-3, 1e-3, -1e-3, 1e-3))])
    parts = sc.build()
    x = np.array([[0.3e-3, 0.2e-3, -0.4e-3]])
    np.testing.assert_allclose(parts["grid"].sample(x)["velocity"][0],
                               np.array([1, 2, 3]) + np.array(grad) @ (x[0] - [1e-3, 0, 0]), rtol=1e-12)
    from vortexfiber import stl

    tris = parts["walls"][0]
    dist, behind, _ = stl.wall_clearance(tris, np.array([[0.5e-3, 0, 0], [3e-3, 0, 0], [0.5e-3, 0, 0.99e-3]]))
    assert list(behind) == [False, True, False]
    np.testing.assert_allclose(dist, [1e-3, 1e-3, 1e-5], rtol=1e-5)      # a single-precision STL


def test_walls_alike_share_one_fix(tmp_path):
    box = lambda h: (-h, h, -h, h, -h, h)   # noqa: E731
    sc = general.Scene(fibers=[general.FiberSet(length=1e-3, position=(-0.5e-3, 0, 0))],
                       walls=[general.Wall(name="a", box=box(2e-3)), general.Wall(name="b", box=box(3e-3)),
                              general.Wall(name="c", box=box(4e-3), friction=0.5)],
                       thermo=["impacts", "rod_impacts"])
    files = sc.write(tmp_path / "w")
    text = files.input.read_text()
    assert "fix wall_a_b free wall/mesh walls/a.stl walls/b.stl model impulse friction 0.3 " in text
    assert "fix wall_c free wall/mesh walls/c.stl model impulse friction 0.5 " in text
    refs = {k: o["ref"] for k, o in files.info()["outputs"].items()}
    assert refs["a.impacts"] == "f_wall_a_b[1]" and refs["b.impacts"] == "f_wall_a_b[5]"
    assert refs["c.impacts"] == "f_wall_c[1]"
    assert refs["wall_a_b.rod_impacts"] == "f_wall_a_b[9]" and refs["wall_c.rod_impacts"] == "f_wall_c[5]"
    res = files.run(nsteps=20)
    assert res["step"] == 20 and res["outputs"]["a.impacts"] == 0


@pytest.mark.parametrize("contact", [True, False])
def test_fiber_contact_keeps_crossed_fibers_apart(tmp_path, contact):
    """Two crossed 0.4 mm fibers (rods of one bead diameter), 80 um apart in z, closing at 20 m/s:
    with fiber_contact they bounce back, without it they pass through each other."""
    kw = dict(length=4e-4, rod_length=2e-5)
    sc = general.Scene(fibers=[general.FiberSet(position=(-2e-4, 0, -4e-5), velocity=(0, 0, 10.0), **kw),
                               general.FiberSet(position=(0, -2e-4, 4e-5), direction=(0, 1, 0),
                                                velocity=(0, 0, -10.0), **kw)],
                       fiber_contact=contact, timestep=2e-9, duration=1e-5, name="cross")
    res = sc.run(tmp_path / "c", nsteps=3000)
    z1, z2 = res["x"][:21, 2].mean(), res["x"][21:, 2].mean()
    if contact:
        assert z1 < -1e-5 and z2 > 1e-5                  # bounced back
        assert "pair_style granular" in (tmp_path / "c" / "in.scene").read_text()
    else:
        assert z1 > 1e-5 and z2 < -1e-5                  # passed through


def test_nozzle_walls_checked_as_the_fix_checks_them(tmp_path, repo=REPO):
    """The nozzle scene's fiber and walls as a general scene: housing and spindle in one fix pass
    the check and run; in two fixes (different friction) the check refuses bead 16 (just above the
    spindle's open bore rim, shielded only by the housing's tip face), and so does the fix."""
    from vortexfiber import run, scene

    ns = scene.NozzleScene()
    f = ns.fiber()
    walls = [general.Wall(name="housing", file=str(repo / "meshes/B/housing.stl"), units="mm"),
             general.Wall(name="spindle", file=str(repo / "meshes/B/spindle.stl"), units="mm")]
    fs = general.FiberSet(shape="polyline", vertices=f.points.tolist(), n_rods=f.n_rods,
                          first_end={"hold": "drawn", "beads": ns.n_held(f), "velocity": [0, -6.5, 0]})
    sc = general.Scene(fibers=[fs], walls=walls, gravity=(0, -9.81, 0), name="nozzle")
    files = sc.write(tmp_path / "one")
    assert (files.folder / "walls/housing.stl").read_bytes()[84:] == (repo / "meshes/B/housing.stl").read_bytes()[84:]
    assert files.run(nsteps=20)["step"] == 20
    walls[1].friction = 0.5
    with pytest.raises(ValueError, match=r"bead 16 at .* starts inside wall 'housing': behind its triangles"):
        sc.write(tmp_path / "two")
    text = files.input.read_text()
    line = next(ln for ln in text.splitlines() if "wall/mesh" in ln)
    keys = line.split("walls/spindle.stl ")[1]
    split = f"fix wall free wall/mesh walls/housing.stl {keys}\nfix wall2 free wall/mesh walls/spindle.stl {keys}"
    files.input.write_text(text.replace(line, split))
    proc = run.run_script(files.input, {"nsteps": 1}, cwd=files.folder, check=False)
    assert proc.returncode != 0
    assert "bead 16 at" in proc.stdout + proc.stderr and "starts inside wall walls/housing.stl" in proc.stdout + proc.stderr
