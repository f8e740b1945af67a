"""fix trajectory writes the bytes of dump custom (sort id, format float %.<D>g) on 1 and 2
ranks (PyPI and Debian LAMMPS), over two runs, for a group and every column; bad input stops with a message that names
it; a force fix defined after it is warned about (docs/fix_trajectory.md)."""
from __future__ import annotations

import pathlib
import re

import pytest

from vortexfiber import run

COLUMNS = "id mol type mass diameter radius x y z vx vy vz fx fy fz omegax omegay omegaz tqx tqy tqz"

# 64 spheres in a box periodic in x and y, falling under gravity with a drag, spinning; the two
# outputs every 7 steps over two runs (the second starts on a multiple of 7, at step 70)
SCRIPT = """
units si
atom_style hybrid bond sphere
atom_modify map array
boundary p p m
region box block 0 1e-3 0 1e-3 0 1e-3
create_box 2 box
lattice sc 2.5e-4 origin 0.5 0.5 0.5
create_atoms 1 box
set group all type/fraction 2 0.5 77
set group all diameter 2e-5
set group all density 1500
set atom 1*32 mol 1
set atom 33*64 mol 2
variable vx atom 0.3*sin(1e4*y)
variable vy atom 0.2*cos(2e4*x)
variable w atom 1e3*sin(3e4*z)
set group all vx v_vx
set group all vy v_vy
set group all omega v_w 0 1
pair_style zero 1e-4
pair_coeff * *
neighbor 1e-4 bin
comm_modify cutoff 3e-4
group half id 5:30
fix nve all nve/sphere
fix grav all gravity 9.81 vector 0 0 -1
fix drag all viscous 1e-9
FIXES
timestep 1e-5
run 70
run 35
"""


DEBIAN = pytest.mark.skipif(not pathlib.Path("/usr/lib/x86_64-linux-gnu/liblammps.so.0").is_file(),
                            reason="Debian's LAMMPS is not installed (apt-get install lammps liblammps-dev libfmt-dev)")


def write_input(path, fixes):
    path.write_text(SCRIPT.replace("FIXES", fixes))
    return path


@pytest.mark.parametrize("engine, nprocs", [("pypi", 1), ("pypi", 2),
                                            pytest.param("debian", 1, marks=DEBIAN),
                                            pytest.param("debian", 2, marks=DEBIAN)])
def test_same_bytes_as_dump_custom(tmp_path, engine, nprocs):
    fixes = "\n".join([
        f"dump d all custom 7 dump.txt {COLUMNS}",
        "dump_modify d sort id format float %.9g",
        f"fix traj all trajectory 7 traj.txt {COLUMNS} digits 9",
        "dump e half custom 10 dump6.txt id type x vz fz",
        "dump_modify e sort id",
        "fix traj6 half trajectory 10 traj6.txt id type x vz fz",
    ])
    inp = write_input(tmp_path / "in.traj", fixes)
    proc = run.run_script(inp, nprocs=nprocs, cwd=tmp_path, log=str(tmp_path / "log"), engine=engine)
    assert "WARNING: Fix trajectory" not in proc.stdout
    for mine, theirs, frames, atoms in (("traj.txt", "dump.txt", 16, 64), ("traj6.txt", "dump6.txt", 11, 26)):
        a, b = (tmp_path / mine).read_bytes(), (tmp_path / theirs).read_bytes()
        assert a == b
        text = a.decode()
        assert text.count("ITEM: TIMESTEP") == frames    # steps 0, 7, ..., 105, none twice
        assert re.search(rf"ITEM: NUMBER OF ATOMS\n{atoms}\nITEM: BOX BOUNDS pp pp mm\n", text)
    # the columns carry values (spins, torques of zero, forces), not only zeros
    last = (tmp_path / "traj.txt").read_text().splitlines()[-1].split()
    assert len(last) == 21 and float(last[15]) != 0.0 and float(last[14]) != 0.0


@pytest.mark.parametrize("fix, message", [
    ("fix t all trajectory 7 t.txt id x foo", r"Fix trajectory: unknown trajectory column 'foo': the known "
                                              r"trajectory columns are id, mol, type, mass"),
    ("fix t all trajectory 7 t.txt id x digits 18", r"Fix trajectory digits must be 1 to 17, got 18"),
    ("fix t all trajectory 0 t.txt id x", r"Fix trajectory N must be > 0, got 0"),
    ("fix t all trajectory 7 t.txt", r"Illegal fix trajectory command: missing argument"),
    ("fix t all trajectory 7 t.txt id digits", r"Illegal fix trajectory digits command: missing argument"),
    ("fix t all trajectory 7 nodir/t.txt id", r"Fix trajectory cannot open file nodir/t.txt: No such file"),
])
def test_bad_input_is_named(tmp_path, fix, message):
    inp = write_input(tmp_path / "in.bad", fix)
    proc = run.run_script(inp, cwd=tmp_path, log=str(tmp_path / "log"), check=False, timeout=60)
    assert proc.returncode != 0
    assert re.search(message, proc.stdout + proc.stderr), (proc.stdout + proc.stderr)[-2000:]


def test_force_fix_after_it_is_warned(tmp_path):
    inp = write_input(tmp_path / "in.late", "fix t all trajectory 7 t.txt id fz\nfix late all addforce 0 0 1e-9")
    proc = run.run_script(inp, cwd=tmp_path, log=str(tmp_path / "log"))
    out = proc.stdout
    assert len(re.findall(r"WARNING: Fix trajectory t: fix late \(addforce\) is defined after it", out)) == 1
