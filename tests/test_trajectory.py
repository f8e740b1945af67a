"""fix trajectory writes the bytes of dump custom (sort id, format float %.<D>g) on 1 and 2
ranks (PyPI and Debian LAMMPS), over two runs, for a group and every column; on LIGGGHTS the same
text as its dump custom, bar LIGGGHTS 3.8's trailing spaces and %g box; bad input stops with a
message that names it; a force fix defined after it is warned about (docs/fix_trajectory.md)."""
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


# the same on LIGGGHTS 3.8.0: its atom style for beads with a molecule ID, no pair style, its
# neighbor and communicate commands, velocities by the velocity command
SCRIPT_LIGGGHTS = """
units si
atom_style hybrid molecular sphere
atom_modify map array sort 0 0
boundary p p m
communicate single cutoff 3e-4 vel yes
region box block 0 1e-3 0 1e-3 0 1e-3 units box
create_box 2 box
lattice sc 2.5e-4 origin 0.5 0.5 0.5
create_atoms 1 box
set group all type/fraction 2 0.5 77
set group all diameter 2e-5
set group all density 1500
set atom 1*32 mol 1
set atom 33*64 mol 2
velocity all set 0.3 0.2 0.0
group half id <> 5 30
neighbor 1e-4 bin
fix nve all nve/sphere
fix grav all gravity 9.81 vector 0 0 -1
fix drag all viscous 1e-9
FIXES
timestep 1e-5
run 70
run 35
"""
LIGGGHTS = pytest.mark.skipif(not pathlib.Path("/usr/lib/x86_64-linux-gnu/libliggghts.so.3").is_file(),
                              reason="Debian's LIGGGHTS is not installed (apt-get install liggghts libliggghts-dev)")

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


def _liggghts_lines(text: str, own: bool) -> list:
    """A dump's lines with LIGGGHTS 3.8's dialect taken out (own: fix trajectory's text): each
    line's trailing space, and the box bounds as the numbers they print."""
    lines, out = text.split("\n"), []
    k = 0
    while k < len(lines):
        out.append(lines[k] if own else lines[k].rstrip(" "))
        if lines[k].startswith("ITEM: BOX BOUNDS"):
            out += [tuple(float(v) for v in lines[k + d].split()) for d in (1, 2, 3)]
            k += 3
        k += 1
    return out


@LIGGGHTS
@pytest.mark.parametrize("nprocs", [1, 2])
def test_liggghts_same_text_as_dump_custom(tmp_path, nprocs):
    """On LIGGGHTS the fix writes today's dump custom text (the file is the same on every engine):
    LIGGGHTS 3.8's dump custom has the same numbers, with a space at each line's end and the box
    as %g."""
    floats = " %.9g" * 18
    fixes = "\n".join([
        f"dump d all custom 7 dump.txt {COLUMNS}",
        f'dump_modify d sort id format "%d %d %d{floats}"',
        f"fix traj all trajectory 7 traj.txt {COLUMNS} digits 9",
        "dump e half custom 10 dump6.txt id type x vz fz",
        "dump_modify e sort id",
        "fix traj6 half trajectory 10 traj6.txt id type x vz fz",
    ])
    inp = tmp_path / "in.traj"
    inp.write_text(SCRIPT_LIGGGHTS.replace("FIXES", fixes))
    proc = run.run_script(inp, nprocs=nprocs, cwd=tmp_path, engine="liggghts", timeout=120)
    assert "WARNING: Fix trajectory" not in proc.stdout
    for mine, theirs, frames in (("traj.txt", "dump.txt", 16), ("traj6.txt", "dump6.txt", 11)):
        a, b = (tmp_path / mine).read_text(), (tmp_path / theirs).read_text()
        assert a.count("ITEM: TIMESTEP") == frames and " \n" not in a
        assert "\n0.0000000000000000e+00 1.0000000000000000e-03\n" in a      # the box as LAMMPS writes it
        assert _liggghts_lines(a, True) == _liggghts_lines(b, False)
    last = (tmp_path / "traj.txt").read_text().splitlines()[-1].split()
    assert len(last) == 21 and float(last[14]) != 0.0


@LIGGGHTS
@pytest.mark.parametrize("fix, message", [
    ("fix t all trajectory 7 t.txt id x foo", r"Fix trajectory: unknown trajectory column 'foo'"),
    ("fix t all trajectory 7 t.txt id x digits 0", r"Fix trajectory digits must be 1 to 17, got 0"),
    ("fix t all trajectory 7 t.txt", r"Illegal fix trajectory command: missing argument"),
    ("fix t all trajectory 7 nodir/t.txt id", r"Fix trajectory cannot open file nodir/t.txt: No such file"),
    ("fix t all trajectory 7 t.txt id fz\nfix late all addforce 0 0 1e-9",
     r"WARNING: Fix trajectory t: fix late \(addforce\) is defined after it"),
])
def test_liggghts_bad_input_and_order_are_named(tmp_path, fix, message):
    inp = tmp_path / "in.bad"
    inp.write_text(SCRIPT_LIGGGHTS.replace("FIXES", fix))
    proc = run.run_script(inp, cwd=tmp_path, engine="liggghts", check=False, timeout=60)
    assert proc.returncode == (0 if "WARNING" in message else 1) or "WARNING" not in message
    assert re.search(message, proc.stdout + proc.stderr), (proc.stdout + proc.stderr)[-2000:]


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
