"""CFD exports and their resampling onto a field grid.

Readers return a :class:`Source`: points with velocity (and density/viscosity when present) and,
for meshes, the cells as tetrahedra. :func:`resample` interpolates linearly inside the source cells
(barycentric in each tetrahedron; hexahedra, wedges and pyramids are split into tetrahedra). A
point cloud without cells (Fluent ASCII, CSV) is tetrahedralised by Delaunay first; grid points
inside no cell (or, for a point cloud, farther than ``max_distance`` from any source point) are
outside the fluid: mask 0, velocity 0 (the no-slip wall value), density and viscosity copied from
the nearest fluid point so that interpolation near a wall does not blend them with zero.
"""
from __future__ import annotations

import csv
import pathlib
import re
from dataclasses import dataclass

import numpy as np

from .grid import Grid


@dataclass
class Source:
    points: np.ndarray  # (M, 3)
    velocity: np.ndarray  # (M, 3)
    density: np.ndarray | None = None
    viscosity: np.ndarray | None = None
    tets: np.ndarray | None = None  # (K, 4) point indices, or None for a point cloud
    name: str = ""
    extra: dict | None = None  # name -> (M,) scalars resampled alongside (e.g. k, epsilon)
    # the solver's own cell values, one per tetrahedron (its parent cell's): "velocity" (K, 3) and
    # any extra name (K,); resample(sampling="cell") takes these instead of interpolating the points
    cell_values: dict | None = None

    def __post_init__(self) -> None:
        self.points = np.asarray(self.points, float)
        self.velocity = np.asarray(self.velocity, float)
        if self.points.ndim != 2 or self.points.shape[1] != 3:
            raise ValueError(f"{self.name}: points must be (M, 3), got {self.points.shape}")
        if self.velocity.shape != self.points.shape:
            raise ValueError(f"{self.name}: velocity must be (M, 3) like the points, got {self.velocity.shape}")
        for k in ("density", "viscosity"):
            a = getattr(self, k)
            if a is not None:
                a = np.asarray(a, float).reshape(-1)
                if len(a) != len(self.points):
                    raise ValueError(f"{self.name}: {k} has {len(a)} values for {len(self.points)} points")
                setattr(self, k, a)
        self.extra = {k: np.asarray(a, float).reshape(-1) for k, a in (self.extra or {}).items()}
        for k, a in self.extra.items():
            if len(a) != len(self.points):
                raise ValueError(f"{self.name}: {k} has {len(a)} values for {len(self.points)} points")
        self.cell_values = {k: np.asarray(a, float) for k, a in (self.cell_values or {}).items()}
        for k, a in self.cell_values.items():
            if self.tets is None or len(a) != len(self.tets):
                raise ValueError(f"{self.name}: cell values {k} need one value per tetrahedron "
                                 f"({0 if self.tets is None else len(self.tets)}), got {len(a)}")
            if not np.all(np.isfinite(a)):
                raise ValueError(f"{self.name}: cell values {k} have a NaN or Inf value")
        for k, a in [(k, getattr(self, k)) for k in ("points", "velocity", "density", "viscosity")] + \
                list(self.extra.items()):
            if a is None:
                continue
            bad, what = ~np.isfinite(a), "a NaN or Inf value"
            if not bad.any() and k in ("density", "viscosity"):
                bad, what = ~(a > 0), "a value <= 0"   # 1/mu and Re_p enter every drag law
            if bad.any():
                i = int(np.flatnonzero(bad.reshape(len(a), -1).any(axis=1))[0])
                raise ValueError(f"{self.name}: array {k} has {what} ({a[i]}) at point {i} (0-based) "
                                 f"at x = {self.points[i]}")


# ---------------------------------------------------------------- readers

_ALIASES = {
    "x": ("x-coordinate", "x", "points:0", "points_0", "coordinates:0", "x [m]"),
    "y": ("y-coordinate", "y", "points:1", "points_1", "coordinates:1", "y [m]"),
    "z": ("z-coordinate", "z", "points:2", "points_2", "coordinates:2", "z [m]"),
    "u": ("x-velocity", "u", "vx", "velocity:0", "u:0", "velocity_0", "u_0", "velocity[i] [m s^-1]", "velocity u"),
    "v": ("y-velocity", "v", "vy", "velocity:1", "u:1", "velocity_1", "u_1", "velocity[j] [m s^-1]", "velocity v"),
    "w": ("z-velocity", "w", "vz", "velocity:2", "u:2", "velocity_2", "u_2", "velocity[k] [m s^-1]", "velocity w"),
    "rho": ("density", "rho", "density [kg m^-3]"),
    "mu": ("viscosity-lam", "molecular-viscosity", "viscosity", "mu", "dynamic-viscosity", "viscosity-lam [kg m^-1 s^-1]"),
}


def _columns(names: list[str], path) -> dict[str, int]:
    low = [n.strip().strip('"').lower() for n in names]
    col: dict[str, int] = {}
    for key, al in _ALIASES.items():
        for a in al:
            if a in low:
                col[key] = low.index(a)
                break
    missing = [k for k in ("x", "y", "z", "u", "v", "w") if k not in col]
    if missing:
        raise ValueError(f"{path}: no column for {', '.join(missing)} (columns are {', '.join(names)})")
    return col


def _table(path: pathlib.Path, rows: list[tuple[int, list[str]]], names: list[str]) -> Source:
    """rows: (line number in the file, values) below the header row of column names."""
    col = _columns(names, path)
    rows = [(n, r) for n, r in rows if r]
    if not rows:
        raise ValueError(f"{path}: no data rows below the header")
    for n, r in rows:
        if len(r) != len(names):
            raise ValueError(f"{path}: line {n} has {len(r)} values, the header has {len(names)} columns "
                             f"({', '.join(names)})")
    try:
        data = np.array([[float(v) for v in r] for _, r in rows], float)
    except ValueError:
        n, r, v = next((n, r, v) for n, r in rows for v in r if not _is_float(v))
        raise ValueError(f"{path}: line {n} has a non-numeric value {v!r}") from None
    pick = lambda k: data[:, col[k]] if k in col else None  # noqa: E731
    return Source(np.column_stack([pick("x"), pick("y"), pick("z")]), np.column_stack([pick("u"), pick("v"), pick("w")]),
                  pick("rho"), pick("mu"), None, str(path))


def _is_float(v: str) -> bool:
    try:
        float(v)
        return True
    except ValueError:
        return False


def read_fluent_ascii(path: str | pathlib.Path) -> Source:
    """Fluent's ASCII solution export (File > Export > Solution Data > ASCII): a header line of
    column names (``nodenumber`` or ``cellnumber``, ``x-coordinate``, ..., ``x-velocity``, ...,
    ``density``, optional ``viscosity-lam``), comma- or space-separated values below it. Node and
    cell values are both point clouds here (cell values sit at the cell centres)."""
    path = pathlib.Path(path)
    lines = [(n, ln) for n, ln in enumerate(path.read_text().splitlines(), start=1) if ln.strip()]
    if not lines:
        raise ValueError(f"{path}: empty file")
    split = (lambda s: [t for t in s.split(",")]) if "," in lines[0][1] else (lambda s: s.split())
    names = [n.strip() for n in split(lines[0][1]) if n.strip()]
    rows = [(n, [t for t in (x.strip() for x in split(ln)) if t]) for n, ln in lines[1:]]
    return _table(path, rows, names)


def read_csv(path: str | pathlib.Path) -> Source:
    """A CSV point cloud with a header row: x, y, z, u, v, w (or x-velocity..., velocity:0...),
    optional density/rho and viscosity/mu (ParaView's 'Save Data' CSV names are understood)."""
    path = pathlib.Path(path)
    with open(path, newline="") as fh:
        reader = csv.reader(fh)
        rows = [(reader.line_num, r) for r in reader if r]
    if not rows:
        raise ValueError(f"{path}: empty file")
    return _table(path, rows[1:], rows[0][1])


_SPLIT = {  # cell type -> tetrahedra as local vertex indices
    "tetra": [(0, 1, 2, 3)],
    "hexahedron": [(0, 1, 3, 4), (1, 2, 3, 6), (1, 4, 5, 6), (3, 4, 6, 7), (1, 3, 4, 6)],
    "wedge": [(0, 1, 2, 3), (1, 2, 3, 4), (2, 3, 4, 5)],
    "pyramid": [(0, 1, 2, 4), (0, 2, 3, 4)],
}


def _pick_array(data: dict, names: tuple[str, ...]):
    low = {k.lower(): k for k in data}
    for n in names:
        if n in low:
            return data[low[n]]
    return None


def read_mesh(path: str | pathlib.Path, velocity: str | None = None, density: str | None = None,
              viscosity: str | None = None) -> Source:
    """Any unstructured mesh meshio reads (VTK, VTU, Gmsh, Exodus, ...; OpenFOAM via foamToVTK)
    with point data: velocity (3 components, named ``velocity``/``U``/``u`` unless given),
    optional density (``rho``/``density``) and viscosity (``mu``/``viscosity``). Volume cells are
    split into tetrahedra; with cell data only, cell centres become a point cloud."""
    import meshio

    path = pathlib.Path(path)
    if not path.exists():
        raise FileNotFoundError(f"mesh file {path} does not exist")
    try:
        m = meshio.read(path)
    except SystemExit as e:  # meshio exits (SystemExit(1)) on a file it cannot parse
        raise ValueError(f"mesh file {path}: meshio cannot read it (truncated or not a {path.suffix or 'mesh'} "
                         f"file; meshio exited with status {e.code})") from None
    except Exception as e:
        raise ValueError(f"mesh file {path}: meshio cannot read it ({type(e).__name__}: {e})") from None
    pd = m.point_data
    vel = pd.get(velocity) if velocity else _pick_array(pd, ("velocity", "u", "vel"))
    if vel is not None:
        tets = []
        for block in m.cells:
            if block.type in _SPLIT:
                c = np.asarray(block.data)
                for t in _SPLIT[block.type]:
                    tets.append(c[:, t])
        if not tets:
            raise ValueError(f"{path}: no volume cells (tetra, hexahedron, wedge, pyramid)")
        rho = pd.get(density) if density else _pick_array(pd, ("rho", "density"))
        # dynamic viscosity only: a kinematic one (OpenFOAM's nu, nuEff) would need the density
        mu = pd.get(viscosity) if viscosity else _pick_array(pd, ("mu", "viscosity"))
        return Source(m.points[:, :3], np.asarray(vel)[:, :3], rho, mu, np.vstack(tets), str(path))
    # cell data: centres of volume cells as a point cloud
    cents, vels, rhos, mus = [], [], [], []
    for k, block in enumerate(m.cells):
        if block.type not in _SPLIT:
            continue
        cd = {name: arrs[k] for name, arrs in m.cell_data.items()}
        v = cd.get(velocity) if velocity else _pick_array(cd, ("velocity", "u", "vel"))
        if v is None:
            continue
        cents.append(m.points[block.data][:, :, :3].mean(axis=1))
        vels.append(np.asarray(v)[:, :3])
        r = cd.get(density) if density else _pick_array(cd, ("rho", "density"))
        mm = cd.get(viscosity) if viscosity else _pick_array(cd, ("mu", "viscosity"))
        rhos.append(r)
        mus.append(mm)
    if not cents:
        raise ValueError(f"{path}: no velocity array in point or cell data (names {list(pd)} / {list(m.cell_data)})")
    cat = lambda a: None if any(x is None for x in a) else np.concatenate(a)  # noqa: E731
    return Source(np.vstack(cents), np.vstack(vels), cat(rhos), cat(mus), None, str(path))


def read(path: str | pathlib.Path) -> Source:
    """Pick a reader by file name: .csv -> CSV, Fluent ASCII (no extension, .txt, .ascii, .dat
    with a Fluent header) -> Fluent, anything else -> meshio."""
    path = pathlib.Path(path)
    if not path.exists():
        raise FileNotFoundError(f"field source {path} does not exist")
    if path.suffix.lower() == ".csv":
        return read_csv(path)
    if path.suffix.lower() in ("", ".txt", ".ascii", ".dat", ".asc"):
        with open(path, errors="replace") as fh:
            head = fh.readline().lower()
        if re.search(r"(node|cell)number|x-coordinate", head):
            return read_fluent_ascii(path)
    return read_mesh(path)


# ---------------------------------------------------------------- resampling

def default_spacing(src: Source) -> float:
    """Median edge of the source cells (point cloud: (bounding volume / points)^(1/3))."""
    if src.tets is not None and len(src.tets):
        p = src.points[src.tets]
        e = np.linalg.norm(p[:, [1, 2, 3, 2, 3, 3]] - p[:, [0, 0, 0, 1, 1, 2]], axis=2)
        return float(np.median(e))
    ext = np.ptp(src.points, axis=0)
    ext = ext[ext > 0]
    return float((np.prod(ext) / len(src.points)) ** (1.0 / len(ext)))


def _locate(src: Source, tets: np.ndarray, origin: np.ndarray, h: np.ndarray, n: np.ndarray,
            chunk: int = 20000, tol: float = 1e-10):
    """For every grid point inside a tetrahedron: (flat grid index, tet row index, barycentric weights)."""
    P = src.points
    out_idx, out_tet, out_w = [], [], []
    for s in range(0, len(tets), chunk):
        T = tets[s:s + chunk]
        v = P[T]  # (k, 4, 3)
        A = np.transpose(v[:, 1:] - v[:, :1], (0, 2, 1))  # columns v1-v0, v2-v0, v3-v0
        det = np.linalg.det(A)
        ok = np.abs(det) > 1e-30 * np.max(np.abs(A), axis=(1, 2)) ** 3
        rows = s + np.flatnonzero(ok)
        T, v, A = T[ok], v[ok], A[ok]
        Ainv = np.linalg.inv(A)
        lo = np.ceil((v.min(axis=1) - origin) / h - 1e-9).astype(int)
        hi = np.floor((v.max(axis=1) - origin) / h + 1e-9).astype(int)
        lo = np.maximum(lo, 0)
        hi = np.minimum(hi, n - 1)
        cnt = np.prod(np.maximum(hi - lo + 1, 0), axis=1)
        if cnt.sum() == 0:
            continue
        tid = np.repeat(np.arange(len(T)), cnt)
        start = np.repeat(np.cumsum(cnt) - cnt, cnt)
        r = np.arange(cnt.sum()) - start
        span = (hi - lo + 1)[tid]
        ijk = lo[tid] + np.column_stack([r % span[:, 0], (r // span[:, 0]) % span[:, 1], r // (span[:, 0] * span[:, 1])])
        x = origin + ijk * h
        lam = np.einsum("kij,kj->ki", Ainv[tid], x - v[tid, 0])
        w = np.column_stack([1.0 - lam.sum(axis=1), lam])
        inside = np.all(w >= -tol, axis=1)
        flat = ijk[:, 0] + n[0] * (ijk[:, 1] + n[1] * ijk[:, 2])
        out_idx.append(flat[inside])
        out_tet.append(rows[tid[inside]])
        out_w.append(w[inside])
    if not out_idx:
        return np.zeros(0, int), np.zeros(0, int), np.zeros((0, 4))
    idx, tet, w = np.concatenate(out_idx), np.concatenate(out_tet), np.concatenate(out_w)
    idx, first = np.unique(idx, return_index=True)  # a point on a shared face: the first cell
    return idx, tet[first], w[first]


def _delaunay(src: Source, Delaunay) -> np.ndarray:
    """Tetrahedra of a point cloud; a cloud that spans no volume (coplanar, collinear: a 2-D
    export, or a slice) is refused with its extent rather than Qhull's error."""
    from scipy.spatial import QhullError

    p = src.points
    if len(p) < 4:
        raise ValueError(f"{src.name}: a point cloud needs at least 4 points to span a volume, has {len(p)}")
    c = p - p.mean(axis=0)
    sv = np.linalg.svd(c, compute_uv=False)
    if sv[0] == 0 or sv[2] <= 1e-9 * sv[0]:
        normal = np.linalg.svd(c, full_matrices=False)[2][2]
        raise ValueError(f"{src.name}: the {len(p)} points are coplanar or collinear (thickness "
                         f"{np.ptp(c @ normal):.3g} m across extent {np.ptp(p, axis=0)} m, normal {normal.round(6)}): a "
                         "field grid needs a 3-D point cloud; export the volume, not a plane or a 2-D case")
    try:
        return Delaunay(p).simplices
    except QhullError as e:
        first = str(e).strip().splitlines()[0] if str(e).strip() else ""
        raise ValueError(f"{src.name}: cannot tetrahedralise the point cloud (Qhull: {first})") from None


def resample(src: Source, spacing: float | None = None, bounds=None, density: float | None = None,
             viscosity: float | None = None, max_distance: float | None = None, sampling: str = "point") -> Grid:
    """Resample a source onto a regular grid by linear interpolation inside the source cells.

    ``spacing``: grid spacing (default :func:`default_spacing`); ``bounds`` (xlo, xhi, ylo, yhi,
    zlo, zhi), default the source's bounding box; ``density``/``viscosity``: constants used when
    the source has none; ``max_distance`` (point clouds): grid points farther than this from every
    source point are outside the fluid (default 2 x spacing), so a concave domain's walls stay walls.
    ``sampling="cell"``: a grid point takes the value of the cell it lies in (the source's
    ``cell_values``: a finite-volume solution's own cell averages) instead of interpolating the
    point values, which are zero on no-slip walls and so thin a near-wall jet over one cell.
    """
    if sampling not in ("point", "cell"):
        raise ValueError(f"sampling must be 'point' or 'cell', got {sampling!r}")
    if sampling == "cell" and "velocity" not in (src.cell_values or {}):
        raise ValueError(f"{src.name}: sampling='cell' needs the source's cell values (cell_values['velocity'])")
    from scipy.spatial import Delaunay, cKDTree

    h = float(spacing) if spacing else default_spacing(src)
    if not h > 0:
        raise ValueError(f"grid spacing must be > 0, got {h}")
    b = np.column_stack([src.points.min(axis=0), src.points.max(axis=0)]) if bounds is None \
        else np.asarray(bounds, float).reshape(3, 2)
    n = np.maximum(2, np.floor((b[:, 1] - b[:, 0]) / h + 1e-9).astype(int) + 1)
    origin = b[:, 0].copy()
    hv = np.full(3, h)
    tets = src.tets
    if tets is None:
        tets = _delaunay(src, Delaunay)
    tets = np.asarray(tets)
    idx, row, w = _locate(src, tets, origin, hv, n)
    npts = int(np.prod(n))

    def coords(flat: np.ndarray) -> np.ndarray:   # grid point of a flat index (x fastest)
        return origin + np.column_stack([flat % n[0], (flat // n[0]) % n[1], flat // (n[0] * n[1])]) * hv

    if max_distance is None and src.tets is None:
        max_distance = 2.0 * h
    if max_distance is not None and len(idx):
        d, _ = cKDTree(src.points).query(coords(idx))
        keep = d <= max_distance
        idx, row, w = idx[keep], row[keep], w[keep]
    if len(idx) == 0:
        raise ValueError(f"{src.name}: no grid point lies inside the source cells; check bounds and spacing")
    mask = np.zeros(npts)
    mask[idx] = 1.0
    outside = np.flatnonzero(mask == 0.0)
    nearest = outside   # masked points take the nearest fluid point's density and viscosity
    if len(outside) and (src.density is not None or src.viscosity is not None or src.extra):
        nearest = idx[cKDTree(coords(idx)).query(coords(outside))[1]]

    def interp(a: np.ndarray, name: str | None = None) -> np.ndarray:
        if sampling == "cell" and name in src.cell_values:
            vals = src.cell_values[name][row]
        else:
            vals = np.einsum("kc,kc...->k...", w, a[tets[row]])
        full = np.zeros((npts,) + a.shape[1:])
        full[idx] = vals
        return full

    def scalar(a: np.ndarray | None, const: float | None, name: str | None = None) -> np.ndarray | None:
        if a is None:
            return None if const is None else np.full(npts, float(const))
        full = interp(a, name)
        full[outside] = full[nearest]   # no blending with zero at walls
        return full

    shape = tuple(int(v) for v in n)

    def to3(a: np.ndarray | None) -> np.ndarray | None:   # flat (x fastest) -> (nx, ny, nz[, 3])
        return None if a is None else a.reshape(shape[::-1] + a.shape[1:]).swapaxes(0, 2)

    vel = to3(interp(src.velocity, "velocity"))
    rho = scalar(src.density, density)
    mu = scalar(src.viscosity, viscosity)
    extra = {k: to3(scalar(a, None, k)) for k, a in src.extra.items()}
    g = Grid(origin, hv, vel, to3(rho), to3(mu), None, to3(mask), extra=extra)
    g.meta["source"] = src.name
    g.meta["sampling"] = sampling
    return g


def convert(source: str | pathlib.Path, output: str | pathlib.Path, **kw) -> Grid:
    """Read a CFD export, resample it and write the grid file: ``convert('case.vtu', 'field.vtk')``."""
    g = resample(read(source), **kw)
    g.write_vtk(output)
    return g
