"""fix wall/mesh: restitution, oblique impacts, tunnelling, faceted walls, errors.

Known answers: docs/fix_wall_mesh.md and docs/validation.md (vortexfiber.reference.impact gives the same formulas; their
constants are checked against the numbers quoted from seed Table 1 first).
"""
from __future__ import annotations

import math

import numpy as np
import pytest

from vortexfiber import run
from vortexfiber.materials import COTTON
from vortexfiber.reference import impact
from vortexfiber.stl import write_stl
from vortexfiber.geometry import plate
from wallscene import M_SPHERE, R_BEAD, bead_scene, box, cylinder, kinetic, state


def test_material_constants_of_table1():
    assert impact.equivalent_modulus() == pytest.approx(7.81e9, rel=2e-3)
    vy = impact.yield_velocity_sphere()
    assert vy == pytest.approx(3.6, abs=0.05)
    # the mass form with a solid sphere's mass agrees with the sphere form (1.5605 vs 1.56)
    assert impact.yield_velocity_mass(R_BEAD, M_SPHERE) == pytest.approx(vy, rel=1e-3)
    assert impact.restitution(vy, vy) == 1.0
    assert impact.restitution(vy * 1.000001, vy) == pytest.approx(1.0, abs=1e-5)
    big = 1e7
    assert impact.restitution(big, vy) == pytest.approx(1.185 * (vy / big) ** 0.25, rel=2e-3)


def drop(lmp, tmp_path, V, fixargs="", density=COTTON.density, dt=None, ascii=False, tangential=0.0, w0=(0, 0, 0)):
    f = write_stl(tmp_path / "plate.stl", plate(n=3) * (1e3 if ascii else 1.0), binary=not ascii)
    gap = 20e-6
    dt = dt if dt is not None else gap / V / 10
    nsteps = 2 * int(gap / V / dt) + 20
    bead_scene(lmp, [f], (1e-4, 2e-4, R_BEAD + gap), (tangential, 0, -V), w0=w0, dt=dt, fixargs=fixargs,
               density=density)
    lmp.command(f"run {nsteps}")
    return state(lmp)


@pytest.mark.parametrize("V", [1.0, 5.0, 20.0, 80.0])
def test_normal_restitution_impulse(lmp, tmp_path, V):
    x, v, w = drop(lmp, tmp_path, V)
    e = impact.restitution(V, impact.yield_velocity_sphere())
    assert v[2] / V == pytest.approx(e, rel=1e-9)
    assert abs(v[0]) < 1e-12 and abs(v[1]) < 1e-12
    assert lmp.extract_fix("w", 0, 0) == 1.0     # one impact counted
    # impulse on the wall = m (1 + e) V along -z
    Jz = lmp.extract_fix("w", 0, 1, 3)
    assert Jz == pytest.approx(-M_SPHERE * (1 + e) * V, rel=1e-9)
    if V == 1.0:
        assert e == 1.0


@pytest.mark.parametrize("V", [1.0, 5.0, 20.0, 80.0])
def test_normal_restitution_hertz(lmp, tmp_path, V):
    # resolve the Hertz contact time with about 100 steps
    tc = impact.hertz_contact_time(V, M_SPHERE, R_BEAD)
    x, v, w = drop(lmp, tmp_path, V, fixargs="model hertz", dt=tc / 100)
    e = impact.restitution(V, impact.yield_velocity_sphere())
    assert v[2] / V == pytest.approx(e, rel=0.01)
    assert lmp.extract_fix("w", 0, 0) == 1.0


def test_ascii_mm_file_same_as_binary_m(lmp, tmp_path):
    x, v, w = drop(lmp, tmp_path, 20.0, fixargs="units mm", ascii=True)
    e = impact.restitution(20.0, impact.yield_velocity_sphere())
    assert v[2] / 20.0 == pytest.approx(e, rel=1e-9)


def test_vy_mass_keyword(lmp, tmp_path):
    # a bead carrying a rod segment 7.5x heavier than its sphere: V_y drops by sqrt(7.5)
    dens = 7.5 * COTTON.density
    x, v, w = drop(lmp, tmp_path, 3.0, fixargs="vy mass", density=dens)
    vy = impact.yield_velocity_mass(R_BEAD, 7.5 * M_SPHERE)
    assert vy == pytest.approx(impact.yield_velocity_sphere() / math.sqrt(7.5), rel=1e-3)
    assert v[2] / 3.0 == pytest.approx(impact.restitution(3.0, vy), rel=1e-9)
    assert v[2] / 3.0 < 0.99


@pytest.mark.parametrize("V,vt", [(2.0, 0.5), (20.0, 2.0)])
def test_oblique_sticking(lmp, tmp_path, V, vt):
    """Below the critical angle (seed eq. 40) the bead leaves rolling: v_t' = 5/7 v_t."""
    f = 0.3
    x, v, w = drop(lmp, tmp_path, V, fixargs=f"friction {f}", tangential=vt)
    e = impact.restitution(V, impact.yield_velocity_sphere())
    assert math.atan(vt / V) < impact.critical_angle(e, f)
    assert v[0] == pytest.approx(5 / 7 * vt, rel=1e-9)
    assert v[2] == pytest.approx(e * V, rel=1e-9)
    assert w[1] == pytest.approx(v[0] / R_BEAD, rel=1e-9)     # rolling without slip
    ref_v, ref_w, sliding = impact.impact([vt, 0, -V], [0, 0, 0], [0, 0, 1], M_SPHERE, R_BEAD, e, f)
    assert not sliding
    np.testing.assert_allclose(v, ref_v, rtol=1e-9, atol=1e-12)


@pytest.mark.parametrize("V,vt", [(2.0, 8.0), (40.0, 100.0)])
def test_oblique_sliding(lmp, tmp_path, V, vt):
    """Above the critical angle: Coulomb impulse f J_n, spin 5/2 f (1+e) V_n / R."""
    f = 0.3
    x, v, w = drop(lmp, tmp_path, V, fixargs=f"friction {f}", tangential=vt)
    e = impact.restitution(V, impact.yield_velocity_sphere())
    assert math.atan(vt / V) > impact.critical_angle(e, f)
    assert v[0] == pytest.approx(vt - f * (1 + e) * V, rel=1e-9)
    assert v[2] == pytest.approx(e * V, rel=1e-9)
    assert w[1] == pytest.approx(2.5 * f * (1 + e) * V / R_BEAD, rel=1e-9)


def test_oblique_with_spin(lmp, tmp_path):
    """Backspin changes the slip (the R w / V cos term of eq. 40): compare with the impulse solution."""
    V, vt, f = 10.0, 1.0, 0.2
    w0 = (0.0, -3e6, 0.0)
    x, v, w = drop(lmp, tmp_path, V, fixargs=f"friction {f}", tangential=vt, w0=w0)
    e = impact.restitution(V, impact.yield_velocity_sphere())
    ref_v, ref_w, sliding = impact.impact([vt, 0, -V], w0, [0, 0, 1], M_SPHERE, R_BEAD, e, f)
    assert sliding
    np.testing.assert_allclose(v, ref_v, rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(w, ref_w, rtol=1e-9, atol=1e-6)


@pytest.mark.parametrize("model", ["impulse", "hertz"])
@pytest.mark.parametrize("dt", [1e-7, 1e-6])
def test_no_tunnelling_thin_wall(lmp, tmp_path, model, dt):
    """300 m/s at a 1 um thick wall: 30-300 um per step, far more than wall and bead. Such steps
    do not resolve a Hertz contact (34 ns): model hertz stops at the first contact, and is run
    at t_c / 20 instead (the bead then starts 0.2 mm from the wall)."""
    f = write_stl(tmp_path / "thin.stl", box([-1e-3, -1e-3, -0.5e-6], [1e-3, 1e-3, 0.5e-6]))
    bead_scene(lmp, [f], (0, 0, 0.5e-3), (3.0, 0, -300.0), dt=dt, fixargs=f"model {model}", box_half=0.5)
    nsteps = 20
    if model == "hertz":
        with pytest.raises(Exception, match="thin.stl at 300 m/s .*needs 20 steps per contact"):
            lmp.command("run 20")
        lmp.command("clear")
        tc = impact.hertz_contact_time(300.0, M_SPHERE, R_BEAD)
        bead_scene(lmp, [f], (0, 0, 0.2e-3), (3.0, 0, -300.0), dt=tc / 20, fixargs="model hertz", box_half=0.5)
        nsteps = int(2 * 0.2e-3 / 300.0 / (tc / 20))
    lmp.command(f"run {nsteps}")
    x, v, w = state(lmp)
    assert x[2] > 0.5e-6 + R_BEAD * (0.5 if model == "hertz" else 1.0) * (1 - 1e-9)
    assert v[2] > 0
    assert lmp.extract_fix("w", 0, 0) == 1.0


def test_bead_stays_inside_coarse_cylinder(lmp, tmp_path):
    """Bead sliding round the inner wall of a 12-facet tube: never out, never gains energy."""
    Rc = 1e-3
    f = write_stl(tmp_path / "tube.stl", cylinder(Rc, -2e-3, 2e-3, 12))
    # apothem of the 12-gon, bead just inside it, moving tangentially at 20 m/s with a push out
    ap = Rc * math.cos(math.pi / 12)
    bead_scene(lmp, [f], (ap - 2 * R_BEAD, 0, 0), (1.0, 0.0, 20.0), dt=5e-7, fixargs="friction 0.05")
    e0 = kinetic(lmp)
    last = e0
    for _ in range(40):
        lmp.command("run 25 post no")
        x, v, w = state(lmp)
        r = math.hypot(x[0], x[2])
        # inside the polygon: the distance to each facet plane is at least the bead radius
        ang = math.atan2(x[2], x[0])
        k = math.floor(ang / (2 * math.pi / 12))
        mid = (k + 0.5) * 2 * math.pi / 12
        assert ap - (x[0] * math.cos(mid) + x[2] * math.sin(mid)) >= R_BEAD * (1 - 1e-6)
        assert r < Rc
        en = kinetic(lmp)
        assert en <= last * (1 + 1e-12)
        last = en
    assert lmp.extract_fix("w", 0, 0) >= 5     # it hit many facets and edges


def test_bead_stays_inside_cone(lmp, tmp_path):
    """Bead spiralling inside a 16-facet cone (vortex tube cavity) with gravity along its axis."""
    f = write_stl(tmp_path / "cone.stl", cylinder(0.4e-3, -1.5e-3, 1.5e-3, 16, cone_radius1=1.5e-3))
    bead_scene(lmp, [f], (0, 0.0, 0.8e-3), (15.0, -2.0, 0.0), dt=2e-7,
               fixargs="friction 0.2 check no")
    for _ in range(20):
        lmp.command("run 50 post no")
        x, v, w = state(lmp)
        # radius of the cone at this y, minus the bead: the bead is inside
        rcone = 0.4e-3 + (x[1] + 1.5e-3) / 3e-3 * 1.1e-3
        if -1.5e-3 < x[1] < 1.5e-3:
            assert math.hypot(x[0], x[2]) < rcone
    assert lmp.extract_fix("w", 0, 0) >= 2


def test_edges_and_vertices_conserve_energy(lmp, tmp_path):
    """Frictionless e = 1 bead (below V_y) bouncing inside a closed box of 12 triangles, aimed at
    edges and corners: kinetic energy is conserved to round-off, never gained."""
    f = write_stl(tmp_path / "cell.stl", box([-1e-4] * 3, [1e-4] * 3, inward=True))
    v0 = np.array([2.0, 1.7, 1.3])  # |v| < V_y
    bead_scene(lmp, [f], (0, 0, 0), v0, dt=1e-6, fixargs="friction 0")
    e0 = kinetic(lmp)
    lmp.command("run 2000")
    assert lmp.extract_fix("w", 0, 0) >= 20
    assert kinetic(lmp) == pytest.approx(e0, rel=1e-9)
    x, v, w = state(lmp)
    assert np.all(np.abs(x) <= 1e-4 - R_BEAD * (1 - 1e-9))
    # corner hit along the diagonal: comes straight back
    np.testing.assert_allclose(sorted(np.abs(v)), sorted(np.abs(v0)), rtol=1e-9)


def test_vertex_hit_reverses_along_vertex_normal(lmp, tmp_path):
    """A bead flying at the apex of a pyramid (a vertex of six triangles) bounces straight back."""
    h, a = 1e-4, 2e-4
    apex = [0, 0, h]
    base = [[a * math.cos(2 * math.pi * k / 6), a * math.sin(2 * math.pi * k / 6), 0] for k in range(6)]
    tris = [[apex, base[k], base[(k + 1) % 6]] for k in range(6)]
    tris += [[[0, 0, 0], base[(k + 1) % 6], base[k]] for k in range(6)]
    f = write_stl(tmp_path / "pyr.stl", np.array(tris))
    bead_scene(lmp, [f], (0, 0, h + 50e-6), (0, 0, -3.0), dt=1e-6, fixargs="friction 0.3")
    lmp.command("run 40")
    x, v, w = state(lmp)
    np.testing.assert_allclose(v, [0, 0, 3.0], atol=1e-9)


# ---------------------------------------------------------------- errors

def expect_error(lmp, tmp_path, files, fixargs, match, x0=(0, 0, 1e-4)):
    with pytest.raises(Exception, match=match):
        bead_scene(lmp, files, x0, (0, 0, -1.0), fixargs=fixargs)
        lmp.command("run 1")


def test_error_unreadable(lmp, tmp_path):
    expect_error(lmp, tmp_path, [tmp_path / "missing.stl"], "", "Cannot open STL file .*missing.stl")


def test_error_truncated_binary(lmp, tmp_path):
    f = write_stl(tmp_path / "p.stl", plate(n=2))
    f.write_bytes(f.read_bytes()[:-30])
    expect_error(lmp, tmp_path, [f], "", "p.stl is truncated: its header announces 8 triangles")


def test_error_truncated_ascii(lmp, tmp_path):
    f = write_stl(tmp_path / "p.stl", plate(n=2), binary=False)
    text = f.read_text().splitlines()
    f.write_text("\n".join(text[:-4]) + "\n")
    expect_error(lmp, tmp_path, [f], "", "p.stl is truncated: it ends inside a facet")


def test_error_degenerate(lmp, tmp_path):
    tris = np.concatenate([plate(n=1), [[[0, 0, 0], [1e-4, 0, 0], [2e-4, 0, 0]]]])
    f = write_stl(tmp_path / "d.stl", tris)
    expect_error(lmp, tmp_path, [f], "", "d.stl triangle 2 is degenerate")


def test_error_non_manifold(lmp, tmp_path):
    t = plate(n=1)
    fin = [[t[0][0], t[0][2], [0, 0, 1e-3]]]   # a third triangle on the plate's diagonal
    f = write_stl(tmp_path / "nm.stl", np.concatenate([t, fin]))
    expect_error(lmp, tmp_path, [f], "", "nm.stl is non-manifold")


def test_error_bead_starts_inside(lmp, tmp_path):
    f = write_stl(tmp_path / "p.stl", plate(n=1))
    expect_error(lmp, tmp_path, [f], "", "bead 1 .* starts inside wall .*p.stl: it overlaps", x0=(0, 0, 5e-6))


def test_error_bead_behind_wall(tmp_path):
    f = write_stl(tmp_path / "p.stl", plate(n=1))
    lmp = run.lammps_with_plugin()
    try:
        expect_error(lmp, tmp_path, [f], "", "bead 1 .* starts inside wall .*behind the triangles",
                     x0=(0, 0, -30e-6))
    finally:
        lmp.close()


@pytest.mark.parametrize("args,match", [
    ("colour red", "Unknown fix wall/mesh keyword colour"),
    ("units inch", "units must be m, mm or um, got inch"),
    ("model soft", "unknown wall model 'soft': the known wall models are impulse, hertz"),
    ("bead 8e9 0 -1 1540", "bead yield strength must be > 0, got -1"),
    ("wall 320e9 0.7", "wall Poisson's ratio must be in"),
    ("friction -0.1", "friction must be >= 0, got -0.1"),
    ("vy weight", "vy must be sphere or mass, got weight"),
])
def test_error_bad_keyword(lmp, tmp_path, args, match):
    f = write_stl(tmp_path / "p.stl", plate(n=1))
    expect_error(lmp, tmp_path, [f], args, match)
