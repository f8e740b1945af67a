"""Fibers from Python: discretisation, masses, inertia, data files (docs/model.md, Discretisation)."""
import math

import numpy as np
import pytest

from conftest import by_id
from vortexfiber import fiber
from vortexfiber.materials import COTTON


def test_seed_fiber_mass():
    f = fiber.straight(10.5e-3, rod_length=1e-4)
    assert f.n_rods == 105 and len(f.points) == 106
    assert f.masses.sum() == pytest.approx(COTTON.density * math.pi / 4 * COTTON.diameter ** 2 * 10.5e-3, rel=1e-12)
    assert f.masses.sum() == pytest.approx(5.08e-9, rel=1e-3)  # seed: 5.08 ug
    assert f.masses[0] == pytest.approx(0.5 * f.masses[1])
    np.testing.assert_allclose(f.inertias, f.masses * COTTON.diameter ** 2 / 10)


def test_polyline_resamples_equal_rods():
    f = fiber.polyline([[0, 0, 0], [1e-3, 0, 0], [1e-3, 1e-3, 0]], n_rods=8)
    np.testing.assert_allclose(f.rod_lengths, 0.25e-3, rtol=1e-12)
    assert f.length == pytest.approx(2e-3)


def test_crimped_and_arc_shapes():
    c = fiber.crimped(1e-3, amplitude=50e-6, wavelength=0.5e-3, n_rods=40, helix=True)
    assert np.ptp(c.rod_lengths) < 1e-3 * c.rod_lengths.mean()
    assert np.abs(c.points[:, 1]).max() == pytest.approx(50e-6, rel=0.02)
    a = fiber.arc(1e-3, math.pi / 2, 10)
    np.testing.assert_allclose(np.linalg.norm(a.points, axis=1), 1e-3)


def test_cantilever_puts_clamp_midway():
    f = fiber.cantilever(1e-3, 20)
    assert 0.5 * (f.points[0, 0] + f.points[1, 0]) == pytest.approx(0.0, abs=1e-15)
    assert f.points[-1, 0] == pytest.approx(1e-3)


@pytest.mark.parametrize("kwargs,message", [
    (dict(length=-1.0), "fiber length must be > 0"),
    (dict(length=1e-3, n_rods=0), "n_rods must be >= 1"),
    (dict(length=1e-3, n_rods=5, rod_length=1e-4), "n_rods or rod_length, not both"),
    (dict(length=1e-3, diameter=0.0), "fiber diameter must be > 0"),
])
def test_bad_fiber_arguments(kwargs, message):
    with pytest.raises(ValueError, match=message):
        fiber.straight(**kwargs)


def test_zero_direction_and_bead_outside_the_box(tmp_path):
    for make in (fiber.straight, fiber.cantilever):
        with pytest.raises(ValueError, match="direction must be a non-zero 3-vector"):
            make(1e-3, n_rods=4, direction=(0, 0, 0))
    with pytest.raises(ValueError, match=r"bead 5 at \[0.001, 0.0, 0.0\] lies outside the box"):
        fiber.write_data(tmp_path / "f.data", fiber.straight(1e-3, n_rods=4), box=(-1, 0.9e-3, -1, 1, -1, 1))


def test_data_file_gives_lammps_bead_masses(lmp, tmp_path):
    fibers = [fiber.straight(1e-3, n_rods=10), fiber.crimped(1e-3, 30e-6, 0.4e-3, n_rods=12).translated([0, 5e-4, 0])]
    data = fiber.write_data(tmp_path / "two.data", fibers)
    for c in ["units si", "atom_style bpm/sphere", f"read_data {data}"]:
        lmp.command(c)
    rmass, mol = by_id(lmp, "rmass"), by_id(lmp, "molecule")
    np.testing.assert_allclose(rmass, np.concatenate([f.masses for f in fibers]), rtol=1e-12)
    assert list(mol) == [1] * 11 + [2] * 13
    assert lmp.get_natoms() == 24 and lmp.extract_global("nbonds") == 22


def test_write_data_hybrid_columns_and_bad_style(tmp_path):
    f = fiber.straight(1e-4, n_rods=2)
    bpm = fiber.write_data(tmp_path / "a.data", f).read_text().splitlines()
    hyb = fiber.write_data(tmp_path / "b.data", f, atom_style="hybrid bond sphere").read_text().splitlines()
    rows = lambda lines, head: [l.split() for l in lines[lines.index(head) + 2:][:3]]
    for b, h in zip(rows(bpm, "Atoms # bpm/sphere"), rows(hyb, "Atoms # hybrid")):
        i, mol, typ, d, rho, x, y, z = b
        assert h == [i, typ, x, y, z, mol, d, rho]
    with pytest.raises(ValueError, match="atom_style must be one of bpm/sphere, hybrid bond sphere, got 'sphere'"):
        fiber.write_data(tmp_path / "c.data", f, atom_style="sphere")
