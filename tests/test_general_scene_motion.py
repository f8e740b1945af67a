"""Moving walls in the general scene ([[walls]] motion, docs/scene.md): the fix's move keyword in
the wall's units, walls of different motion in separate fixes, checks naming the bad key, and a
run in which a moving box wall hits a fiber at rest (it leaves at (1 + e_n) V)."""
from __future__ import annotations

import pytest

from vortexfiber import general, scenefile
from vortexfiber.reference import impact

ROT = {"rotate": {"origin": [1e-3, 0, -2e-3], "axis": [0, 0, 2], "period": 1e-3}}


def test_move_keyword_in_the_wall_units():
    w = general.Wall(name="drum", file="can.stl", units="mm", motion=ROT)
    assert w.move_words() == "move rotate 1.0 0.0 -2.0 0.0 0.0 2.0 period 0.001"
    assert w.keywords(general.materials.COTTON).endswith(" move rotate 1.0 0.0 -2.0 0.0 0.0 2.0 period 0.001")
    lin = general.Wall(name="lid", box=(-1, 1, -1, 1, -1, 1), motion={"linear": [0, 0.25, -3]})
    assert lin.move_words() == "move linear 0.0 0.25 -3.0"
    assert general.Wall(name="still", file="a.stl").move_words() == ""
    assert "move" not in general.Wall(name="still", file="a.stl").keywords(general.materials.COTTON)


@pytest.mark.parametrize("motion,match", [
    ({"spin": [0, 0, 1]}, r"wall 'w' motion must be a table with one key, linear or rotate"),
    ({"linear": [0, 0, 1], "rotate": {}}, r"must be a table with one key"),
    ({"linear": [0, 1]}, r"wall 'w' motion linear \(m/s\) must be 3 finite numbers"),
    ({"rotate": {"origin": [0, 0, 0], "axis": [0, 0, 0], "period": 1.0}}, r"wall 'w' motion rotate axis must not be zero"),
    ({"rotate": {"origin": [0, 0, 0], "axis": [0, 0, 1], "period": 0}}, r"wall 'w' motion rotate period \(s\) must be a finite number > 0"),
    ({"rotate": {"origin": [0, 0, 0], "axis": [0, 0, 1]}}, r"wall 'w' motion rotate needs period"),
    ({"rotate": {"origin": [0, 0, 0], "axis": [0, 0, 1], "period": 1, "perid": 2}},
     r"wall 'w' motion rotate: unknown key 'perid' \(did you mean 'period'\?\)"),
])
def test_bad_motion_is_named(motion, match):
    with pytest.raises(ValueError, match=match):
        general.Wall(name="w", file="a.stl", motion=motion).check()


def test_scene_file_motion(tmp_path):
    doc = {"walls": [{"name": "drum", "file": "can.stl", "motion": ROT}], "fibers": [{"length": 1e-3}]}
    sc = scenefile.from_dict(doc, tmp_path)
    assert sc.walls[0].motion == ROT
    (tmp_path / "s.toml").write_text('[[walls]]\nname = "drum"\nbox = [-1e-3, 1e-3, -1e-3, 1e-3, -1e-3, 1e-3]\n'
                                     'motion = {rotate = {origin = [0, 0, 0], axis = [0, 0, 1], period = 1e-3}}\n'
                                     '[[fibers]]\nlength = 1e-3\nposition = [-5e-4, 0, 0]\n')
    assert scenefile.load(tmp_path / "s.toml").walls[0].move_words() == \
        "move rotate 0.0 0.0 0.0 0.0 0.0 1.0 period 0.001"


def test_moving_box_hits_a_fiber_at_rest(tmp_path):
    """A box wall moving along +x at V reaches a fiber at rest 20 um from its -x face (the
    start check takes the box's pose at time 0) and throws it at (1 + e_n) V; a fixed outer box
    with no motion is a separate fix."""
    V = 2.0
    box = general.Wall(name="box", box=(-1e-3, 2e-3, -1e-3, 1e-3, -1e-3, 1e-3), motion={"linear": [V, 0, 0]})
    outer = general.Wall(name="outer", box=(-4e-3, 4e-3, -4e-3, 4e-3, -4e-3, 4e-3))
    fs = general.FiberSet(length=1e-3, position=(-1e-3 + 30e-6, -5e-4, 0), direction=(0, 1, 0))
    sc = general.Scene(fibers=[fs], walls=[box, outer], duration=3e-5, thermo=["wall_time", "wall_travel"],
                       name="push")
    files = sc.write(tmp_path / "p")
    text = files.input.read_text()
    assert "fix wall_box free wall/mesh walls/box.stl " in text and " move linear 2.0 0.0 0.0" in text
    assert "fix wall_outer free wall/mesh walls/outer.stl " in text
    refs = {k: o["ref"] for k, o in files.info()["outputs"].items()}
    assert refs["wall_box.wall_time"] == "f_wall_box[6]" and refs["wall_outer.wall_travel"] == "f_wall_outer[7]"
    res = files.run()
    e = impact.restitution(V, impact.yield_velocity_sphere())
    vx = res["v"][:, 0]
    assert vx.mean() == pytest.approx((1 + e) * V, rel=1e-3)
    t = res["step"] * files.info()["run"]["dt"]
    assert res["outputs"]["wall_box.wall_time"] == pytest.approx(t, rel=1e-9)
    assert res["outputs"]["wall_box.wall_travel"] == pytest.approx(V * t, rel=1e-9)
    assert res["outputs"]["wall_outer.wall_travel"] == 0.0
    # the fiber is still ahead of the face that pushed it
    assert (res["x"][:, 0] - (-1e-3 + V * t)).min() > 9e-6


def test_start_pose_overlap_is_refused(tmp_path):
    box = general.Wall(name="box", box=(-1e-3, 2e-3, -1e-3, 1e-3, -1e-3, 1e-3), motion={"linear": [-5.0, 0, 0]})
    fs = general.FiberSet(length=1e-3, position=(-1e-3 + 5e-6, -5e-4, 0), direction=(0, 1, 0))
    with pytest.raises(ValueError, match=r"bead 1 at .* starts inside wall 'box': overlapping it"):
        general.Scene(fibers=[fs], walls=[box]).build()
