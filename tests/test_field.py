"""Field grid, interpolation, readers, resampler and the surrogate (docs/field.md)."""
from __future__ import annotations

import math

import numpy as np
import pytest

from conftest import commands
from vortexfiber import field

MU, RHO = 1.8e-5, 1.2


def sample_in_lammps(lmp, grid_path, pts):
    """Gas velocity and omega that fix cfd/drag interpolates at free spherical beads."""
    lo, hi = pts.min(axis=0) - 1e-3, pts.max(axis=0) + 1e-3
    commands(lmp, f"""
        units si
        atom_style sphere
        atom_modify map array
        boundary f f f
        region b block {lo[0]} {hi[0]} {lo[1]} {hi[1]} {lo[2]} {hi[2]}
        create_box 1 b
    """)
    for p in pts:
        lmp.command(f"create_atoms 1 single {p[0]:.17g} {p[1]:.17g} {p[2]:.17g}")
    commands(lmp, f"""
        set group all diameter 20e-6 density 1000
        fix d all cfd/drag {grid_path} torque stokes
        run 0
    """)
    st = np.array(lmp.numpy.extract_fix("d", 1, 2), copy=True)
    ids = np.array(lmp.numpy.extract_atom("id"), copy=True)
    st = st[np.argsort(ids)]
    return st[:, 0:3], st[:, 6:9], st


def test_interpolation_exact_for_linear_fields(lmp, tmp_path):
    A = np.array([[1.0, 2.0, -0.5], [0.3, -1.0, 4.0], [2.0, 0.1, 0.7]]) * 1e3
    b = np.array([1.0, -2.0, 3.0])
    g = field.from_function(lambda p: p @ A.T + b, (0, 2e-3, 0, 3e-3, 0, 1e-3), 2.5e-4, RHO, MU)
    path = g.write_vtk(tmp_path / "lin.vtk")
    rng = np.random.default_rng(1)
    pts = rng.uniform([0, 0, 0], [2e-3, 3e-3, 1e-3], size=(40, 3))
    u, om, st = sample_in_lammps(lmp, path, pts)
    np.testing.assert_allclose(u, pts @ A.T + b, rtol=0, atol=1e-11)
    curl = np.array([A[2, 1] - A[1, 2], A[0, 2] - A[2, 0], A[1, 0] - A[0, 1]]) / 2
    np.testing.assert_allclose(om, np.broadcast_to(curl, om.shape), rtol=1e-10)
    np.testing.assert_allclose(st[:, 3], RHO, rtol=1e-14)
    np.testing.assert_allclose(st[:, 4], MU, rtol=1e-14)


def test_interpolation_second_order(tmp_path):
    """Max error of trilinear interpolation of a smooth field falls 4x per halving of h."""
    from vortexfiber import run

    k = 2 * math.pi / 2e-3
    f = lambda p: np.stack([np.sin(k * p[..., 0]) * np.cos(k * p[..., 1]), np.cos(k * p[..., 2]),  # noqa: E731
                            np.sin(k * (p[..., 0] + p[..., 2]))], axis=-1)
    rng = np.random.default_rng(2)
    pts = rng.uniform(0, 2e-3, size=(30, 3))
    errs = []
    for h in (2e-4, 1e-4, 5e-5):
        g = field.from_function(f, (0, 2e-3, 0, 2e-3, 0, 2e-3), h, RHO, MU)
        path = g.write_vtk(tmp_path / f"s{h}.vtk")
        inst = run.lammps_with_plugin()
        try:
            u, _, _ = sample_in_lammps(inst, path, pts)
        finally:
            inst.close()
        errs.append(np.abs(u - f(pts)).max())
        # the Python sampler gives the same numbers as the fix
        np.testing.assert_allclose(g.sample(pts)["velocity"], u, atol=1e-13)
    r1, r2 = errs[0] / errs[1], errs[1] / errs[2]
    assert 3.2 < r1 < 4.8 and 3.2 < r2 < 4.8, (errs, r1, r2)


def _box_tets(n=6, size=1e-3, jitter=0.15, seed=3):
    """Unstructured tetrahedral mesh of a cube: jittered lattice + Delaunay."""
    from scipy.spatial import Delaunay

    ax = np.linspace(0, size, n)
    P = np.stack(np.meshgrid(ax, ax, ax, indexing="ij"), -1).reshape(-1, 3)
    rng = np.random.default_rng(seed)
    interior = np.all((P > 0) & (P < size), axis=1)
    P[interior] += rng.uniform(-jitter, jitter, (interior.sum(), 3)) * size / (n - 1)
    return P, Delaunay(P).simplices


def _linear(p):
    return np.column_stack([1 + 2e3 * p[:, 0] - 1e3 * p[:, 2], 3e3 * p[:, 1], -0.5 + 1e3 * (p[:, 0] + p[:, 1])])


def test_resample_tet_mesh_from_meshio(tmp_path):
    import meshio

    P, T = _box_tets()
    rho = 1.0 + 100.0 * P[:, 0]
    m = meshio.Mesh(P, [("tetra", T)], point_data={"U": _linear(P), "rho": rho, "mu": np.full(len(P), MU)})
    path = tmp_path / "box.vtu"
    meshio.write(path, m)
    src = field.read(path)
    assert src.tets is not None and len(src.tets) == len(T)
    g = field.resample(src, spacing=1e-4)
    assert g.shape == (11, 11, 11)
    assert np.all(g.mask == 1.0)  # every grid point of the cube is inside a cell
    pts = g.points().reshape(-1, 3)
    np.testing.assert_allclose(g.velocity.reshape(-1, 3), _linear(pts), atol=1e-10)
    np.testing.assert_allclose(g.density.ravel(), 1.0 + 100.0 * pts[:, 0], atol=1e-12)
    # curl of the linear field (1e3, -2e3, 0): omega = (500, -1000, 0)
    np.testing.assert_allclose(g.omega.reshape(-1, 3), np.broadcast_to([500.0, -1000.0, 0.0], (len(pts), 3)), atol=1e-7)
    # a quadratic field: errors second order in the source cell size, far below its scale
    q = lambda p: np.column_stack([(p[:, 0] / 1e-3) ** 2, 0 * p[:, 0], 0 * p[:, 0]])  # noqa: E731
    m2 = meshio.Mesh(P, [("tetra", T)], point_data={"velocity": q(P)})
    meshio.write(tmp_path / "q.vtu", m2)
    g2 = field.resample(field.read(tmp_path / "q.vtu"), spacing=1e-4, density=RHO, viscosity=MU)
    err = np.abs(g2.velocity[..., 0].ravel() - q(pts)[:, 0]).max()
    # linear-interpolation bound |f''| h^2 / 4 with source edges h <= 0.25 (units of 1 mm), f'' = 2
    assert 0 < err < 0.25 * 0.25**2 * 2


def test_resample_fluent_ascii_and_csv(tmp_path):
    """A small Fluent ASCII node export and a CSV point cloud of a linear field."""
    P, _ = _box_tets(n=5, seed=4)
    U = _linear(P)
    lines = ["nodenumber, x-coordinate, y-coordinate, z-coordinate,  x-velocity,  y-velocity,  z-velocity,"
             "     density, viscosity-lam"]
    for k, (p, u) in enumerate(zip(P, U), start=1):
        lines.append(f"{k:10d}, {p[0]:.9E}, {p[1]:.9E}, {p[2]:.9E}, {u[0]:.9E}, {u[1]:.9E}, {u[2]:.9E}, "
                     f"{1.225:.9E}, {MU:.9E}")
    fl = tmp_path / "export"
    fl.write_text("\n".join(lines) + "\n")
    src = field.read(fl)
    assert src.tets is None and len(src.points) == len(P)
    g = field.resample(src, spacing=1.25e-4)
    inside = g.mask.ravel() == 1
    assert inside.mean() > 0.95
    pts = g.points().reshape(-1, 3)
    np.testing.assert_allclose(g.velocity.reshape(-1, 3)[inside], _linear(pts[inside]), atol=1e-7)
    np.testing.assert_allclose(g.viscosity, MU, rtol=1e-9)
    np.testing.assert_allclose(g.density, 1.225, rtol=1e-9)

    cs = tmp_path / "cloud.csv"
    rows = ["x,y,z,u,v,w"] + [",".join(f"{v:.12g}" for v in (*p, *u)) for p, u in zip(P, U)]
    cs.write_text("\n".join(rows) + "\n")
    g3 = field.resample(field.read(cs), spacing=1.25e-4, density=RHO, viscosity=MU)
    np.testing.assert_allclose(g3.velocity.reshape(-1, 3)[g3.mask.ravel() == 1],
                               _linear(pts[g3.mask.ravel() == 1]), atol=1e-7)


def test_reader_errors(tmp_path):
    bad = tmp_path / "bad.csv"
    bad.write_text("x,y,z,pressure\n0,0,0,1\n")
    with pytest.raises(ValueError, match="no column for u, v, w"):
        field.read(bad)
    with pytest.raises(FileNotFoundError, match="nothere.vtu"):
        field.read(tmp_path / "nothere.vtu")


@pytest.mark.parametrize("title", ["vortexfiber field grid", ""])
def test_grid_file_roundtrip_and_meshio_opens_it(tmp_path, title):
    import meshio

    g = field.from_function(field.BurgersVortex(), (-2e-3, 2e-3, -1e-3, 1e-3, -2e-3, 2e-3), 2e-4, RHO, MU)
    path = g.write_vtk(tmp_path / "bv.vtk", title=title)
    h = field.read_vtk(path)
    np.testing.assert_array_equal(h.velocity, g.velocity)
    np.testing.assert_array_equal(h.omega, g.omega)
    np.testing.assert_array_equal(h.density, g.density)
    np.testing.assert_array_equal(h.origin, g.origin)
    np.testing.assert_array_equal(h.spacing, g.spacing)
    m = meshio.read(path)  # as ParaView would: legacy VTK structured points
    assert len(m.points) == np.prod(g.shape)
    np.testing.assert_allclose(m.point_data["velocity"], g.velocity.transpose(2, 1, 0, 3).reshape(-1, 3))


def test_burgers_vortex_core_rotation():
    """Omega on the axis of a Burgers vortex is Gamma / (2 pi r_c^2) along y (from the grid)."""
    bv = field.BurgersVortex(circulation=1e-2, core_radius=1e-3, strain=100.0)
    g = field.from_function(bv, (-1e-3, 1e-3, -5e-4, 5e-4, -1e-3, 1e-3), 2.5e-5, RHO, MU)
    c = g.sample(np.array([[0.0, 0.0, 0.0]]))["omega"][0]
    expect = bv.circulation / (2 * math.pi * bv.core_radius**2)
    assert abs(c[1] - expect) / expect < 2e-3 and abs(c[0]) < 1e-6 * expect


def test_nozzle_surrogate_features():
    nz = field.NozzleSurrogate()
    g = field.nozzle_surrogate_grid(spacing=1e-4)
    # fluid mask: chamber and spindle bore; wall below the chamber outside the bore is solid
    s = g.sample(np.array([[0, 1e-3, 0], [2e-3, -1e-3, 0], [0.0, -1e-3, 0]]))
    np.testing.assert_array_equal(s["mask"], [1, 0, 1])
    # speeds of the seed's order near the spindle inlet (about 90 m/s, seed section 2.1.2)
    r = np.linspace(0.2e-3, 2.9e-3, 40)
    ring = np.column_stack([r, np.full_like(r, 0.5e-3), 0 * r])
    speed = np.linalg.norm(nz(ring), axis=1)
    assert 80.0 < speed.max() < 100.0
    # counterflow at the spindle inlet: +y on the axis just above the inlet, suction (-y) near the wall
    assert nz(np.array([[0.0, 0.2e-3, 0.0]]))[0, 1] > 0
    assert nz(np.array([[2.5e-3, 0.5e-3, 0.0]]))[0, 1] < -10
    # swirl is right-handed about +y: at +x the tangential velocity points to -z
    assert nz(np.array([[2e-3, 1e-3, 0.0]]))[0, 2] < -50


# ------------------------------------------------------------------ bad sources
def _cloud_csv(path, P, U, extra=None):
    """A CSV point cloud x,y,z,u,v,w[,density] of points P and velocities U."""
    names = "x,y,z,u,v,w" + (",density" if extra is not None else "")
    rows = [names]
    for k, (p, u) in enumerate(zip(P, U)):
        vals = [*p, *u] + ([extra[k]] if extra is not None else [])
        rows.append(",".join(f"{v:.12g}" for v in vals))
    path.write_text("\n".join(rows) + "\n")
    return path


@pytest.mark.parametrize("how", ["truncated", "garbage"])
def test_unreadable_mesh_raises_a_normal_error(tmp_path, how):
    """meshio exits (SystemExit(1)) on a bad .vtu: read_mesh/convert raise ValueError naming it."""
    import meshio

    P, T = _box_tets(n=4)
    good = tmp_path / "good.vtu"
    meshio.write(good, meshio.Mesh(P, [("tetra", T)], point_data={"U": _linear(P)}))
    bad = tmp_path / "bad.vtu"
    raw = good.read_bytes()
    bad.write_bytes(raw[: len(raw) // 2] if how == "truncated" else b"\x00\x01 garbage, not XML\n" * 20)
    for call in (lambda: field.read_mesh(bad), lambda: field.convert(bad, tmp_path / "out.vtk", density=RHO,
                                                                     viscosity=MU)):
        with pytest.raises(ValueError, match=r"mesh file .*bad\.vtu: meshio cannot read it"):
            call()
    assert not (tmp_path / "out.vtk").exists()
    assert len(field.read_mesh(good).points) == len(P)   # the intact file still reads


def test_ragged_csv_rows_name_the_line(tmp_path):
    P, _ = _box_tets(n=4)
    path = _cloud_csv(tmp_path / "r.csv", P, _linear(P))
    lines = path.read_text().splitlines()
    lines[7] = ",".join(lines[7].split(",")[:5])   # file line 8: 5 values for 6 columns
    path.write_text("\n".join(lines) + "\n")
    with pytest.raises(ValueError, match=r"r\.csv: line 8 has 5 values, the header has 6 columns"):
        field.read(path)
    lines[7] = lines[8] + ",7"                      # too many values
    path.write_text("\n".join(lines) + "\n")
    with pytest.raises(ValueError, match=r"r\.csv: line 8 has 7 values"):
        field.read(path)
    lines[7] = lines[8].replace(lines[8].split(",")[3], "fast", 1)
    path.write_text("\n".join(lines) + "\n")
    with pytest.raises(ValueError, match=r"r\.csv: line 8 has a non-numeric value 'fast'"):
        field.read(path)


def test_coplanar_csv_cloud_is_refused_clearly(tmp_path):
    """A plane of points (a 2-D export) gave scipy's raw QhullError."""
    rng = np.random.default_rng(5)
    P = np.column_stack([rng.uniform(0, 1e-3, 200), rng.uniform(0, 1e-3, 200), np.full(200, 2e-4)])
    path = _cloud_csv(tmp_path / "plane.csv", P, _linear(P))
    with pytest.raises(ValueError, match=r"plane\.csv: the 200 points are coplanar or collinear"):
        field.convert(path, tmp_path / "out.vtk", spacing=1e-4, density=RHO, viscosity=MU)
    assert not (tmp_path / "out.vtk").exists()


@pytest.mark.parametrize("value", [0.0, -1.0, np.nan])
def test_convert_refuses_bad_density_naming_the_point(tmp_path, value):
    """Regression: field.convert wrote grids with density <= 0 from a CSV without complaint."""
    P, _ = _box_tets(n=4)
    rho = np.full(len(P), 1.2)
    rho[17] = value
    path = _cloud_csv(tmp_path / "c.csv", P, _linear(P), extra=rho)
    with pytest.raises(ValueError, match=r"c\.csv: array density has a (value <= 0|NaN or Inf value) .* at point 17"):
        field.convert(path, tmp_path / "out.vtk", spacing=1e-4, viscosity=MU)
    assert not (tmp_path / "out.vtk").exists()


@pytest.mark.parametrize("name,value", [("velocity", np.nan), ("density", 0.0), ("viscosity", -1e-5),
                                        ("viscosity", np.inf), ("mask", np.nan)])
def test_grid_writer_refuses_what_the_fix_refuses(tmp_path, name, value):
    g = field.from_function(field.Uniform((1.0, 0, 0)), (0, 1e-3, 0, 1e-3, 0, 1e-3), 2.5e-4, RHO, MU,
                            mask=lambda p: np.ones(p.shape[:3]))
    getattr(g, name)[1, 2, 3] = value
    with pytest.raises(ValueError, match=rf"out\.vtk: array {name} has .* at grid point \(1, 2, 3\)"):
        g.write_vtk(tmp_path / "out.vtk")
    assert not (tmp_path / "out.vtk").exists()
