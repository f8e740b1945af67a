"""Bad input and unstable time steps get a clear error, never NaN."""
import math

import pytest

from vortexfiber import fiber
from beadrod_scene import axial_dt, setup


def _error(lmp, cmd):
    with pytest.raises(Exception) as err:
        lmp.command(cmd)
    return str(err.value)


def _base(lmp, data, style="bpm/sphere"):
    for c in ["units si", f"atom_style {style}", "boundary f f f", "atom_modify map array",
              "comm_modify cutoff 1e-3", f"read_data {data}", "bond_style zero", "bond_coeff *"]:
        lmp.command(c)


def _data(tmp_path, fib=None):
    return fiber.write_data(tmp_path / "f.data", fib or fiber.straight(1e-3, n_rods=10), box=(-2e-3, 2e-3) * 3)


@pytest.mark.parametrize("args,message", [
    ("8e9 nu 0.0 stiffness 3", "Unknown fix beadrod keyword stiffness"),
    ("-8e9 nu 0.0", "Young's modulus must be > 0, got -8e9"),
    ("8e9 G -1", "shear modulus G must be > 0, got -1"),
    ("8e9 nu 0.7", "Poisson's ratio nu must be in (-1, 0.5], got 0.7"),
    ("8e9", "needs the shear modulus: keyword G or nu"),
    ("8e9 nu 0 G 4e9", "takes nu or G, not both"),
    ("8e9 nu 0 rest curved", "rest must be geometry or straight, got curved"),
    ("8e9 nu 0 damping -1", "damping time must be >= 0"),
    ("8e9 nu 0 scale/axial 2", "scale/axial factor must be in (0, 1], got 2"),
    ("8e9 nu 0 dtcheck maybe", "dtcheck must be error, warn or auto, got maybe"),
    ("8e9 nu", "Illegal fix beadrod nu command: missing argument"),
])
def test_bad_keywords(lmp, tmp_path, args, message):
    _base(lmp, _data(tmp_path))
    assert message in _error(lmp, f"fix br all beadrod {args}")


def test_atoms_without_radius(lmp, tmp_path):
    data = tmp_path / "bond.data"
    data.write_text("x\n\n2 atoms\n1 bonds\n1 atom types\n1 bond types\n-1 1 xlo xhi\n-1 1 ylo yhi\n"
                    "-1 1 zlo zhi\n\nMasses\n\n1 1.0\n\nAtoms # bond\n\n1 1 1 0 0 0\n2 1 1 0.1 0 0\n\n"
                    "Bonds\n\n1 1 1 2\n")
    _base(lmp, data, style="bond")
    assert ("needs per-atom radius, rmass, omega and torque: use atom_style bpm/sphere, or hybrid bond "
            "sphere") in _error(lmp, "fix br all beadrod 8e9 nu 0")


def test_atoms_without_bonds(lmp, tmp_path):
    text = _data(tmp_path).read_text().replace("1 1 11 12", "").replace("10 bonds", "9 bonds")
    data = tmp_path / "loose.data"
    data.write_text(text)
    _base(lmp, data)
    assert "bead 11 has no bond to another bead of group all" in _error(lmp, "fix br all beadrod 8e9 nu 0")


def test_rod_of_zero_length(lmp, tmp_path):
    text = _data(tmp_path).read_text().splitlines()
    atoms = text.index("Atoms # bpm/sphere") + 2
    first = text[atoms].split()
    second = text[atoms + 1].split()
    text[atoms + 1] = " ".join(second[:5] + first[5:])  # bead 2 on top of bead 1
    data = tmp_path / "zero.data"
    data.write_text("\n".join(text) + "\n")
    _base(lmp, data)
    assert "rod between beads 1 and 2 has zero length" in _error(lmp, "fix br all beadrod 8e9 nu 0")


def test_branched_fiber(lmp, tmp_path):
    text = _data(tmp_path).read_text().replace("10 bonds", "11 bonds").rstrip() + "\n11 1 5 8\n"
    data = tmp_path / "branch.data"
    data.write_text(text)
    _base(lmp, data)
    assert "has 3 bonded neighbours" in _error(lmp, "fix br all beadrod 8e9 nu 0")


def test_timestep_above_limit_is_an_error(lmp, tmp_path):
    fib = fiber.straight(1e-3, n_rods=10)
    setup(lmp, fib, tmp_path, dt=1.5 * axial_dt(fib.rod_lengths[0]))
    msg = _error(lmp, "run 100")
    assert "exceeds the largest stable step of the axial mode" in msg
    limit = float(msg.split("axial mode, ")[1].split(" s")[0])
    assert 0.8 * axial_dt(1e-4) < limit < axial_dt(1e-4)


def test_seed_time_step_names_bending(lmp, tmp_path):
    """The seed's 1 us with 0.1 mm rods: bending is over its limit, axial scaling cannot help."""
    fib = fiber.straight(10.5e-3, rod_length=1e-4, start=(-5.25e-3, 0, 0))
    setup(lmp, fib, tmp_path, fix_args="8e9 nu 0.0 dtcheck auto", dt=1e-6, box=6e-3)
    assert "exceeds the largest stable step of the bending mode" in _error(lmp, "run 10")


def test_dtcheck_auto_trades_axial_stiffness(tmp_path):
    from vortexfiber import run

    log = tmp_path / "log.lammps"
    lmp = run.lammps_with_plugin(log=str(log))
    try:
        fib = fiber.straight(1e-3, n_rods=10)
        fib.velocity = [0.0, 0.1, 0.0]
        setup(lmp, fib, tmp_path, fix_args="8e9 nu 0.0 dtcheck auto", dt=2.0 * axial_dt(fib.rod_lengths[0]))
        lmp.command("run 2000")
        x = lmp.numpy.extract_atom("x")
        assert all(math.isfinite(v) for v in x.ravel())
    finally:
        lmp.close()
    text = log.read_text()
    assert "dtcheck auto scales the axial stiffness by" in text
    assert "dtcheck auto scales the torsion and bead alignment stiffness by" in text
