"""fix wall/mesh move on a fix beadrod fiber: input_scripts/in.fiber_rotating_cylinder (a fiber
thrown outwards inside a turning can) runs, its fiber is dragged along by the wall; the same
trajectory on 1 and 2 ranks (the fiber crosses the sub-domain boundary y = 0), and a run split
by write_restart/read_restart between the fiber's first and last impacts (the restart file
written on 1 rank, read on 2) follows the straight run: the wall's time, and so its pose, comes
back from the restart file. move linear 0 0 0 follows the fixed can bit for bit."""
import numpy as np
import pytest

from conftest import REPO, dump_rows, rel_diff
from vortexfiber import run
from vortexfiber.geometry import write_can

STEPS = 80      # per half: 2 beads hit the wall before the split, the other 4 after it
DT = 2e-8
SCRIPT = REPO / "input_scripts" / "in.fiber_rotating_cylinder"


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("rotating_cylinder")
    # the fiber moved out to 5 um from the wall (the script's default: 290 um), so that two ranks
    # reach the impacts in few steps
    base = {"repo": REPO, "can": write_can(tmp / "can.stl", 1.5e-3, 1e-3), "x0": 1.475e-3}
    out = {}

    def go(name, nprocs, **extra):
        variables = {**base, "dump": tmp / f"{name}.dump", **extra}
        run.run_script(SCRIPT, variables, nprocs=nprocs, cwd=tmp, log=str(tmp / f"{name}.log"))
        out[name] = dump_rows(tmp / f"{name}.dump")
        out[f"{name}.log"] = (tmp / f"{name}.log").read_text()
        out[f"{name}.text"] = (tmp / f"{name}.dump").read_text()

    go("one", 1, steps=2 * STEPS)
    go("two", 2, steps=2 * STEPS)
    go("split", 1, steps=STEPS, split=1, restart_file=tmp / "split.restart")
    go("restart", 2, steps=STEPS, restart=1, restart_file=tmp / "split.restart")
    go("still", 1, steps=2 * STEPS, motion="check yes")
    go("zero", 1, steps=2 * STEPS, motion="move linear 0 0 0")
    return out


def _thermo_last(log, block=-1):
    """The last thermo row of a run's thermo block (default: of the last run) as a dict."""
    lines = log.splitlines()
    k = [i for i, ln in enumerate(lines) if ln.split()[:1] == ["Step"]][block]
    head, last = lines[k].split(), None
    for ln in lines[k + 1:]:
        if ln.startswith("Loop time"):
            break
        last = ln.split()
    return dict(zip(head, map(float, last)))


def _thermo_first(log):
    lines = log.splitlines()
    k = min(i for i, ln in enumerate(lines) if ln.split()[:1] == ["Step"])
    return dict(zip(lines[k].split(), map(float, lines[k + 1].split())))


def test_fiber_is_dragged_by_the_wall(runs):
    x, v = runs["one"][:, 1:4], runs["one"][:, 4:7]
    th = _thermo_last(runs["one.log"])
    assert th["f_w"] == 6                                    # every bead hit the can once
    assert _thermo_last(runs["split.log"], 0)["f_w"] == 2       # two of them before the split
    assert th["f_w[6]"] == pytest.approx(2 * STEPS * DT, rel=1e-7)      # thermo: 8 digits
    assert th["f_w[7]"] == pytest.approx(2 * np.pi * 2 * STEPS * DT / 1e-3, rel=1e-7)
    # thrown along +x across y = 0, with no angular momentum about z: the wall's friction gave
    # it angular momentum in the wall's sense (+z)
    th0 = _thermo_first(runs["one.log"])
    assert abs(th0["c_lz"]) < 1e-3 * th["c_lz"]
    assert th["c_lz"] > 0
    assert np.all(np.hypot(x[:, 0], x[:, 1]) < 1.5e-3 - 1e-5 * (1 - 1e-6))
    assert np.all(np.abs(x[:, 2]) < 0.5e-3)
    # the fiber rebounded off the can (mean radial velocity inwards; a single bead can still move
    # outwards, pulled by its rods) and goes round with the wall (tangential velocity in the
    # wall's sense, +z)
    r_hat = x[:, :2] / np.hypot(x[:, 0], x[:, 1])[:, None]
    t_hat = np.column_stack([-r_hat[:, 1], r_hat[:, 0]])
    assert np.mean(np.sum(v[:, :2] * r_hat, axis=1)) < 0
    assert np.mean(np.sum(v[:, :2] * t_hat, axis=1)) > 0.5


@pytest.mark.parametrize("name", ["two", "restart"])
def test_same_on_two_ranks_and_after_restart(runs, name):
    ref, other = runs["one"], runs[name]
    assert ref.shape == other.shape == (6, 10)
    np.testing.assert_array_equal(other[:, 0], ref[:, 0])
    for cols in (slice(1, 4), slice(4, 7), slice(7, 10)):
        assert rel_diff(other, ref, cols) < 1e-10, (name, cols)
    th, tr = _thermo_last(runs["one.log"]), _thermo_last(runs[f"{name}.log"])
    assert tr["f_w"] == th["f_w"]
    assert tr["f_w[6]"] == pytest.approx(th["f_w[6]"], rel=1e-14)
    assert "1 by 2 by 1 MPI processor grid" in runs[f"{name}.log"]
    y = ref[:, 2]
    assert y.min() < 0 < y.max()                             # beads on both ranks


def test_linear_zero_is_the_fixed_can(runs):
    assert runs["zero.text"] == runs["still.text"]
    still = _thermo_last(runs["still.log"])
    assert still["f_w"] >= 6
    # the fixed can gives the fiber no angular momentum about its axis (friction opposes slip)
    assert abs(still["c_lz"]) < 1e-6 * _thermo_last(runs["one.log"])["c_lz"]
    assert still["f_w[6]"] == pytest.approx(2 * STEPS * DT, rel=1e-7) and still["f_w[7]"] == 0.0
    # and the turning can gave another trajectory
    assert rel_diff(runs["still"], runs["one"], slice(4, 7)) > 1e-3


def test_can_is_closed_with_normals_inside():
    from collections import Counter

    from vortexfiber.geometry import can

    r, length, nseg = 1.5e-3, 1e-3, 12
    t = can(r, length, nseg)
    assert t.shape == (4 * nseg, 3, 3)
    edges = Counter((tuple(a), tuple(b)) for tri in t for a, b in zip(tri, np.roll(tri, -1, axis=0)))
    assert all(n == 1 and edges[(b, a)] == 1 for (a, b), n in edges.items())     # closed, one winding
    # signed volume negative (normals inward), the prism's volume
    vol = np.einsum("ij,ij->i", t[:, 0], np.cross(t[:, 1], t[:, 2])).sum() / 6
    assert vol == pytest.approx(-0.5 * nseg * r * r * np.sin(2 * np.pi / nseg) * length, rel=1e-12)
    with pytest.raises(ValueError, match="can needs radius > 0"):
        can(0.0)
