"""fix beadrod notices when its fibers change under it: a deleted bead or bond cuts the fiber
(the pieces keep their rest states), a new bond stops the run; it
refuses a second fix beadrod on the same beads, and honours the rest keyword after
read_restart."""
import numpy as np
import pytest

from vortexfiber import fiber, run
from beadrod_scene import D_FIBER, E_COTTON, quat_from_axis_angle, quat_mul, setup
from conftest import commands

EA = E_COTTON * np.pi * D_FIBER**2 / 4


def _error(lmp, cmd):
    with pytest.raises(Exception) as err:
        lmp.command(cmd)
    return str(err.value)


CRIMP = dict(length=1e-3, amplitude=0.1e-3, wavelength=0.5e-3, n_rods=10)    # rods of 125-135 um


def _by_tag(lmp, name):
    ids = np.asarray(lmp.numpy.extract_atom("id"))
    n = lmp.get_natoms()
    arr = np.asarray(lmp.numpy.extract_atom(name))[:n]
    order = np.argsort(ids[:n])
    return ids[:n][order].copy(), arr[order].copy()


def _set_by_tag(lmp, name, ids, values):
    mine = np.asarray(lmp.numpy.extract_atom("id"))[:lmp.get_natoms()]
    arr = lmp.numpy.extract_atom(name)
    where = {int(t): k for k, t in enumerate(ids)}
    for row, t in enumerate(mine):
        arr[row] = values[where[int(t)]]


def _deformed_loads(lmp, seed=4):
    """Loads after a random displacement (0.1 um) and bead rotation (0.01 rad) of every bead."""
    ids, x = _by_tag(lmp, "x")
    _, q = _by_tag(lmp, "quat")
    rng = np.random.default_rng(seed)
    x = x + rng.normal(scale=1e-7, size=x.shape)
    q = np.array([quat_mul(quat_from_axis_angle(rng.normal(size=3), 0.01), qq) for qq in q])
    _set_by_tag(lmp, "x", ids, x)
    _set_by_tag(lmp, "quat", ids, q)
    lmp.command("run 0")
    e = np.array([lmp.extract_fix("br", 0, 1, k) for k in range(4)])
    return ids, _by_tag(lmp, "f")[1], _by_tag(lmp, "torque")[1], e


@pytest.mark.parametrize("gone,partner,rods,fibers", [(1, 2, 1, 1), (11, 10, 1, 1), (6, 5, 2, 2)])
def test_deleted_bead_cuts_the_fiber(tmp_path, gone, partner, rods, fibers):
    """Both ends and the middle of a crimped 10-rod fiber: the fiber is cut where the bead was,
    the pieces stay at rest, and their loads under a deformation are exactly those of the same
    pieces given to a fix defined after the deletion (their own rest states)."""
    log = tmp_path / "log.lammps"
    lmp = run.lammps_with_plugin(log=str(log))
    try:
        setup(lmp, fiber.crimped(**CRIMP), tmp_path)
        lmp.command("run 10")
        commands(lmp, f"group gone id {gone}\ndelete_atoms group gone bond yes")
        lmp.command("run 0")
        ids, f = _by_tag(lmp, "f")
        assert len(ids) == 10 and gone not in ids
        assert np.abs(f).max() < 1e-14 * EA    # still at rest: the new ends keep their rest state
        cut = _deformed_loads(lmp)
    finally:
        lmp.close()
    text = log.read_text()
    assert f"{rods} rods removed (bead {gone}, the rod partner of bead {partner}, is gone" in text
    assert f"now {fibers} fibers" in text

    ref = run.lammps_with_plugin()
    try:
        commands(ref, f"""units si
atom_style bpm/sphere
boundary f f f
atom_modify map array
comm_modify cutoff 3e-4
read_data {tmp_path / 'fiber.data'}
bond_style zero
bond_coeff *
group gone id {gone}
delete_atoms group gone bond yes
fix br all beadrod {E_COTTON} nu 0.0
fix nve all nve/bpm/sphere
timestep 1e-9""")
        fresh = _deformed_loads(ref)
    finally:
        ref.close()
    assert np.array_equal(cut[0], fresh[0])
    for a, b in zip(cut[1:], fresh[1:]):
        np.testing.assert_allclose(a, b, rtol=1e-8, atol=1e-9 * np.abs(b).max())


def test_deleted_bond_cuts_the_fiber(tmp_path):
    log = tmp_path / "log.lammps"
    lmp = run.lammps_with_plugin(log=str(log))
    try:
        setup(lmp, fiber.crimped(**CRIMP), tmp_path)
        commands(lmp, "group pair id 4 5\ndelete_bonds pair bond 1 remove")
        lmp.command("run 0")
        assert np.abs(_by_tag(lmp, "f")[1]).max() < 1e-14 * EA
    finally:
        lmp.close()
    text = log.read_text()
    assert "1 rods removed (the bond of the rod between beads 4 and 5 was deleted)" in text
    assert "now 2 fibers" in text


def test_new_bond_stops_the_run(lmp, tmp_path):
    data = fiber.write_data(tmp_path / "f.data", fiber.arc(0.2e-3, 5.0, 10), box=(-2e-3, 2e-3) * 3)
    commands(lmp, f"""units si
atom_style bpm/sphere
boundary f f f
atom_modify map array
comm_modify cutoff 2e-3
read_data {data} extra/bond/per/atom 2 extra/special/per/atom 4
bond_style zero
bond_coeff *
fix br all beadrod {E_COTTON} nu 0.0
fix nve all nve/bpm/sphere
timestep 1e-9
run 10
create_bonds single/bond 1 1 11 special yes""")
    assert "a new bond joins beads 1 and 11" in _error(lmp, "run 10")


def test_deleted_bead_on_two_ranks(tmp_path):
    """The cut, collectively, with the fiber split over two ranks: the same trajectory as on one."""
    fib = fiber.crimped(**CRIMP)
    fib.points = fib.points - [5e-4, 0.0, 0.0]
    fib.velocity = np.random.default_rng(2).normal(scale=0.05, size=(11, 3))
    data = fiber.write_data(tmp_path / "f.data", fib, box=(-2e-3, 2e-3) * 3)
    script = tmp_path / "in.delete"
    script.write_text(f"""units si
atom_style bpm/sphere
boundary f f f
processors * 1 1
atom_modify map array
comm_modify cutoff 3e-4
read_data {data}
bond_style zero
bond_coeff *
fix br all beadrod {E_COTTON} nu 0.0
fix nve all nve/bpm/sphere
timestep 1e-9
run 100
group gone id 6
delete_atoms group gone bond yes
run 1000
write_dump all custom ${{out}} id x y z vx vy vz omegax omegay omegaz modify sort id format float %.17g
""")
    rows = {}
    for n in (1, 2):
        proc = run.run_script(script, {"out": tmp_path / f"d{n}.dump"}, nprocs=n, cwd=tmp_path,
                              log=str(tmp_path / f"log{n}.lammps"), timeout=120)
        out = (tmp_path / f"log{n}.lammps").read_text()
        assert "now 2 fibers" in out and proc.returncode == 0
        rows[n] = np.loadtxt(tmp_path / f"d{n}.dump", skiprows=9)
    assert "2 by 1 by 1 MPI processor grid" in (tmp_path / "log2.lammps").read_text()
    assert rows[1].shape == (10, 10)
    scale = np.abs(rows[1]).max(axis=0)
    assert np.all(np.abs(rows[2] - rows[1]) <= 1e-10 * scale)
    assert np.abs(rows[1][:, 4:7]).max() > 1e-3    # the pieces move


@pytest.mark.parametrize("change,expect", [
    ("group pair id 6 7\ndelete_bonds pair bond 1 remove\nrun 10",
     "1 rods removed (the bond of the rod between beads 6 and 7 was deleted)"),
    ("create_bonds single/bond 1 1 11 special yes\nrun 10", "a new bond joins beads 1 and 11")])
def test_topology_check_on_two_ranks(tmp_path, change, expect):
    """The topology is checked pair by pair at a rendezvous rank: a deleted bond in the middle
    of a fiber split over two ranks, and a new bond between beads on different ranks, are found
    there and reported by every rank's run alike."""
    data = fiber.write_data(tmp_path / "f.data", fiber.arc(0.2e-3, 5.0, 10), box=(-2e-3, 2e-3) * 3)
    script = tmp_path / "in.topo"
    script.write_text(f"""units si
atom_style bpm/sphere
boundary f f f
processors * 1 1
atom_modify map array
comm_modify cutoff 2e-3
read_data {data} extra/bond/per/atom 2 extra/special/per/atom 4
bond_style zero
bond_coeff *
fix br all beadrod {E_COTTON} nu 0.0
fix nve all nve/bpm/sphere
timestep 1e-9
run 10
{change}
""")
    for n in (1, 2):
        log = tmp_path / f"log{n}.lammps"
        proc = run.run_script(script, {}, nprocs=n, cwd=tmp_path, log=str(log), timeout=120, check=False)
        text = log.read_text() + proc.stdout + proc.stderr
        assert expect in text, text[-2000:]
        assert (proc.returncode == 0) == ("removed" in expect)
    assert "2 by 1 by 1 MPI processor grid" in (tmp_path / "log2.lammps").read_text()


def test_two_fixes_on_the_same_beads(lmp, tmp_path):
    setup(lmp, fiber.straight(1e-3, n_rods=10), tmp_path)
    commands(lmp, f"group half id 1:6\nfix br2 half beadrod {E_COTTON} nu 0.0")
    msg = _error(lmp, "run 10")
    assert "Fix beadrod br (group all) and fix beadrod br2 (group half) share 6 atoms" in msg \
        or "Fix beadrod br2 (group half) and fix beadrod br (group all) share 6 atoms" in msg


def _restart(tmp_path, rest=""):
    """A crimped fiber (rest geometry) written to a restart file, read back into a new instance
    with ``fix br all beadrod ... <rest>``; returns (instance, log text) after run 0."""
    fib = fiber.crimped(1e-3, amplitude=0.1e-3, wavelength=0.5e-3)
    lmp = run.lammps_with_plugin()
    setup(lmp, fib, tmp_path)
    lmp.command("run 0")
    lmp.command(f"write_restart {tmp_path / 'f.restart'}")
    lmp.close()
    log = tmp_path / "log.lammps"
    lmp = run.lammps_with_plugin(log=str(log))
    commands(lmp, f"""read_restart {tmp_path / 'f.restart'}
comm_modify cutoff 3e-4
fix br all beadrod {E_COTTON} nu 0.0 {rest}
fix nve all nve/bpm/sphere
timestep 1e-9""")
    return lmp, log


def _energies(lmp):
    lmp.command("run 0")
    return np.array([lmp.extract_fix("br", 0, 1, k) for k in range(4)])


def test_rest_straight_after_restart(tmp_path):
    lmp, log = _restart(tmp_path, "rest straight")
    try:
        e = _energies(lmp)
    finally:
        lmp.close()
    assert "rest state straight (restored from the restart file and made straight" in log.read_text()
    # the same loads as rest straight from the data file
    ref = run.lammps_with_plugin()
    try:
        setup(ref, fiber.crimped(1e-3, amplitude=0.1e-3, wavelength=0.5e-3), tmp_path,
              fix_args=f"{E_COTTON} nu 0.0 rest straight")
        e_ref = _energies(ref)
    finally:
        ref.close()
    assert e_ref[1] > 1e-12    # a crimped fiber with a straight rest state is bent
    np.testing.assert_allclose(e, e_ref, rtol=1e-9, atol=1e-12 * e_ref.sum())


def test_restart_keeps_its_rest_state(tmp_path):
    lmp, log = _restart(tmp_path)
    try:
        e = _energies(lmp)
    finally:
        lmp.close()
    assert "rest state geometry (restored from the restart file)" in log.read_text()
    assert abs(e).max() < 1e-20


def test_rest_geometry_cannot_undo_a_straight_restart(tmp_path):
    fib = fiber.crimped(1e-3, amplitude=0.1e-3, wavelength=0.5e-3)
    lmp = run.lammps_with_plugin()
    setup(lmp, fib, tmp_path, fix_args=f"{E_COTTON} nu 0.0 rest straight")
    lmp.command("run 0")
    lmp.command(f"write_restart {tmp_path / 's.restart'}")
    lmp.close()
    lmp = run.lammps_with_plugin()
    try:
        commands(lmp, f"read_restart {tmp_path / 's.restart'}\ncomm_modify cutoff 3e-4\n"
                      f"fix br all beadrod {E_COTTON} nu 0.0 rest geometry\nfix nve all nve/bpm/sphere")
        assert "restart file holds a straight rest state" in _error(lmp, "run 0")
    finally:
        lmp.close()


# ------------------------------------------------------------------ a cut inside one run
EVAPORATE = """group gone id {gone}
region everywhere block INF INF INF INF INF INF
thermo_modify lost/bond ignore
fix cut gone evaporate 50 1 everywhere 4321"""


@pytest.mark.parametrize("gone,partner,fibers", [(6, 5, 2), (1, 2, 1)])
def test_fiber_cut_inside_a_run_by_fix_evaporate(tmp_path, gone, partner, fibers):
    """fix evaporate removes a bead at step 50 of a 120-step run (it leaves the bonds to it:
    thermo_modify lost/bond ignore): the fix notices it at that step, cuts the fiber there, and
    the pieces stay at rest for the rest of the run."""
    log = tmp_path / "log.lammps"
    lmp = run.lammps_with_plugin(log=str(log))
    try:
        setup(lmp, fiber.crimped(**CRIMP), tmp_path)
        _, x0 = _by_tag(lmp, "x")
        commands(lmp, EVAPORATE.format(gone=gone))
        lmp.command("run 120")
        ids, x = _by_tag(lmp, "x")
        f = _by_tag(lmp, "f")[1]
        assert len(ids) == 10 and gone not in ids
        assert np.abs(f).max() < 1e-14 * EA
        assert np.abs(x - x0[np.arange(11) + 1 != gone]).max() < 1e-18
    finally:
        lmp.close()
    text = log.read_text()
    assert f"rods removed (bead {gone}, the rod partner of bead {partner}, is gone" in text
    assert f"now {fibers} fibers" in text
    # the time-step check is redone for the pieces within the run: two checks in one run
    assert text.count("fix beadrod: largest stable step") == 2


def test_fiber_cut_inside_a_run_on_two_ranks(tmp_path):
    """The same cut, of a moving fiber split over two ranks: the same trajectory as on one."""
    fib = fiber.crimped(**CRIMP)
    fib.points = fib.points - [5e-4, 0.0, 0.0]
    fib.velocity = np.random.default_rng(2).normal(scale=0.05, size=(11, 3))
    data = fiber.write_data(tmp_path / "f.data", fib, box=(-2e-3, 2e-3) * 3)
    script = tmp_path / "in.evaporate"
    script.write_text(f"""units si
atom_style bpm/sphere
boundary f f f
processors * 1 1
atom_modify map array
comm_modify cutoff 3e-4
read_data {data}
bond_style zero
bond_coeff *
fix br all beadrod {E_COTTON} nu 0.0
fix nve all nve/bpm/sphere
timestep 1e-9
{EVAPORATE.format(gone=6)}
run 1100
write_dump all custom ${{out}} id x y z vx vy vz omegax omegay omegaz modify sort id format float %.17g
""")
    rows = {}
    for n in (1, 2):
        proc = run.run_script(script, {"out": tmp_path / f"d{n}.dump"}, nprocs=n, cwd=tmp_path,
                              log=str(tmp_path / f"log{n}.lammps"), timeout=120)
        out = (tmp_path / f"log{n}.lammps").read_text()
        assert "now 2 fibers" in out and proc.returncode == 0
        rows[n] = np.loadtxt(tmp_path / f"d{n}.dump", skiprows=9)
    assert "2 by 1 by 1 MPI processor grid" in (tmp_path / "log2.lammps").read_text()
    assert rows[1].shape == (10, 10) and 6 not in rows[1][:, 0]
    scale = np.abs(rows[1]).max(axis=0)
    assert np.all(np.abs(rows[2] - rows[1]) <= 1e-10 * scale)
    assert np.abs(rows[1][:, 4:7]).max() > 1e-3    # the pieces move
