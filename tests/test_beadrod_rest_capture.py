"""The rest state is captured by fiber (each molecule on one rank, rows sent back to the beads'
owners) or, where the molecule IDs do not name the fibers, gathered on every rank; both give
the same trajectories, bit for bit, on 1 and 2 MPI ranks (a straight, a crimped, an unequal-rod
and a hairpin fiber, and all four together), the per-rank buffers of the capture by fiber halve
on 2 ranks, and the molecule IDs that do not name fibers (0, one ID on two chains, a fiber of
two IDs) take the gathered path with a log line naming why. Errors of the fibers stop the run
on 2 ranks with the same texts."""
import re

import numpy as np
import pytest

from vortexfiber import fiber, run

STEPS = 20

FIBERS = {
    "straight": lambda: fiber.straight(1e-3, n_rods=10, direction=(1, 2, -1), start=(-5e-4, 0, 0)),
    "crimped": lambda: fiber.crimped(2e-3, amplitude=0.1e-3, wavelength=0.5e-3).translated((-1e-3, 0, 0)),
    "unequal": lambda: fiber.polyline([[-4e-4, 0, 0], [3e-4, 0, 0], [3e-4, 2e-4, 1e-4], [-3e-4, 4e-4, 0]],
                                      n_rods=9),
    "hairpin": lambda: fiber.hairpin(0.3e-3, 0.1e-3, n_rods=12),
}

SCRIPT = """
units si
atom_style bpm/sphere
boundary f f f
processors * 1 1
atom_modify map array
comm_modify cutoff 4e-4
read_data {data}
bond_style zero
bond_coeff *
{setmol}
set atom * quat/random 8191
fix br all beadrod 8e9 nu 0.0 rest {rest}
"""

# perturbed from the rest state, then a short run: forces, torques and motion all depend on it
RUN = """
displace_atoms all random 2e-6 2e-6 2e-6 4711 units box
fix nve all nve/bpm/sphere
timestep 2e-9
run {steps}
dump final all custom 1 {dump} id x y z vx vy vz omegax omegay omegaz fx fy fz tqx tqy tqz
dump_modify final format float %.17g sort id
run 0
"""


def _fibers(name):
    if name != "all":
        return [FIBERS[name]()]
    return [FIBERS[n]().translated((0, 0, 1e-3 * k - 1.5e-3)) for k, n in enumerate(FIBERS)]


def _run(tmp, name, nprocs, setmol="", rest="geometry", steps=STEPS, fibers=None, check=True):
    """The dump rows (text) after the run (steps None: the fix is only defined) and the log."""
    tag = f"{name}_{nprocs}_{abs(hash((setmol, rest, steps))) % 10**8}"
    data = fiber.write_data(tmp / f"{name}.data", fibers or _fibers(name), box=(-3e-3, 3e-3) * 3)
    script = tmp / f"in.{tag}"
    dump = tmp / f"{tag}.dump"
    text = SCRIPT.format(data=data, setmol=setmol, rest=rest)
    if steps is not None:
        text += RUN.format(steps=steps, dump=dump)
    script.write_text(text)
    proc = run.run_script(script, nprocs=nprocs, cwd=tmp, log=str(tmp / f"{tag}.log"), check=check)
    if not check:
        return proc
    return dump.read_text().splitlines()[9:] if steps is not None else None, (tmp / f"{tag}.log").read_text()


def _capture(log):
    m = re.search(r"fix beadrod br: rest state (by fiber \(molecule IDs\)|gathered on every rank \((.*)\)) "
                  r"on (\d) ranks in \S+ s, buffers of at most (\S+) MB per rank", log)
    assert m, log
    return ("fiber" if m.group(1).startswith("by fiber") else m.group(2)), float(m.group(4))


@pytest.mark.parametrize("name,rest", [(n, "geometry") for n in FIBERS] + [("all", "straight")])
def test_same_trajectory_by_fiber_and_gathered(tmp_path, name, rest):
    """One rank: by fiber and gathered give the same dump."""
    ref, log = _run(tmp_path, name, 1, rest=rest)
    assert _capture(log)[0] == "fiber"
    assert f"fix beadrod: {len(_fibers(name))} fibers" in log
    moved = np.array([l.split() for l in ref], float)
    assert np.abs(moved[:, 4:7]).max() > 1e-3    # the perturbed fibers move
    rows, log = _run(tmp_path, name, 1, "set atom * mol 0", rest=rest)
    assert _capture(log)[0] == "bead 1 has molecule ID 0"
    assert rows == ref    # the dumps' text, 17 digits: bit for bit


def test_same_trajectory_on_two_ranks(tmp_path):
    """The four fibers, split between 2 ranks at x = 0: by fiber and gathered, 1 and 2 ranks."""
    ref, _ = _run(tmp_path, "all", 1)
    for setmol in ("", "set atom * mol 0"):
        rows, log = _run(tmp_path, "all", 2, setmol)
        assert "2 by 1 by 1 MPI processor grid" in log
        assert _capture(log)[0] == ("fiber" if not setmol else "bead 1 has molecule ID 0")
        assert rows == ref, setmol


@pytest.mark.parametrize("setmol,why", [
    ("set atom * mol 1", "molecule 1 holds 4 chains"),
    ("set atom 5*6 mol 3", "the bond between beads 4 and 5 joins molecules 1 and 3"),
    ("set atom 12 mol 0", "bead 12 has molecule ID 0"),
])
def test_molecules_that_are_no_fibers_are_gathered(tmp_path, setmol, why):
    ref, _ = _run(tmp_path, "all", 1, steps=0)
    rows, log = _run(tmp_path, "all", 1, setmol, steps=0)
    assert _capture(log)[0] == why
    assert rows == ref
    _, log = _run(tmp_path, "all", 2, setmol, steps=None)    # the same reason on 2 ranks
    assert _capture(log)[0] == why


def test_buffers_scale_with_beads_per_rank(tmp_path):
    """16 fibers of 41 beads: the capture by fiber needs half the buffers on 2 ranks, the
    gathered capture nearly the same on each rank (it holds the whole group)."""
    fibers = [fiber.straight(2e-3, n_rods=40, start=(-1e-3, 0, 0)).translated((0, 2e-4 * (k % 8), 1e-3 * (k // 8)))
              for k in range(16)]
    mb = {}
    for nprocs in (1, 2):
        for setmol in ("", "set atom * mol 0"):
            _, log = _run(tmp_path, "many", nprocs, setmol, steps=None, fibers=fibers)
            mb[nprocs, bool(setmol)] = _capture(log)[1]
    assert mb[2, False] < 0.6 * mb[1, False]
    assert mb[2, True] > 0.7 * mb[1, True]    # only its copy of this rank's beads halves


ERRORS = {
    "branch": ("11 bonds", "\n11 1 5 8\n", "Fix beadrod bead 5 has 3 bonded neighbours: a fiber is an unbranched chain"),
    "ring": ("11 bonds", "\n11 1 11 1\n", "Fix beadrod bead 1 belongs to a closed ring of bonds: a fiber needs two free ends"),
}


@pytest.mark.parametrize("case", list(ERRORS))
@pytest.mark.parametrize("setmol", ["", "set atom * mol 0"])
def test_errors_on_two_ranks(tmp_path, case, setmol):
    nbonds, extra, message = ERRORS[case]
    fib = fiber.straight(1e-3, n_rods=10, start=(-5e-4, 0, 0))
    data = fiber.write_data(tmp_path / "one.data", fib, box=(-3e-3, 3e-3) * 3)
    text = data.read_text().replace("10 bonds", nbonds).rstrip() + extra
    script = tmp_path / "in.error"
    script.write_text(SCRIPT.format(data=data, setmol=setmol, rest="geometry"))
    data.write_text(text)
    proc = run.run_script(script, nprocs=2, cwd=tmp_path, log=str(tmp_path / "err.log"), check=False)
    assert proc.returncode != 0
    assert message in proc.stdout + proc.stderr
