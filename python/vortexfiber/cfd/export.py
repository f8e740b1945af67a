"""From the solved case to the field grid of ``fix cfd/drag`` (docs/cfd.md).

``reconstructPar -latestTime`` -> ``foamToVTK -poly-decomp`` (plain foamToVTK writes polyhedra
meshio cannot read) -> :func:`vortexfiber.field.resample` onto a regular grid: the time-averaged
velocity (``UMean`` of fieldAverage over the last iterations), density and dynamic viscosity of
air (incompressible solution), and ``k``, ``epsilon`` as extra arrays. The fluid mask is the mesh
itself: grid points inside no mesh cell are walls (mask 0, velocity 0).

The compact form (:func:`save_compact` / :func:`load_compact`) keeps only the fluid points in
float32 with the mask packed to bits: about 4 MB for condition B at 0.1 mm, against 150 MB for
the legacy VTK grid in doubles.
"""
from __future__ import annotations

import json
import math
import pathlib
import shutil
import time

import numpy as np

from .. import geometry
from ..field import AIR_DENSITY, AIR_VISCOSITY
from ..field.grid import Grid
from ..field.sources import _SPLIT, Source, resample
from . import foam
from .case import CFDError, MM, WALLS

FIELDS = "(U UMean k kMean epsilon epsilonMean p pMean)"


def grid_bounds(nozzle: geometry.Nozzle, h: float) -> tuple[float, ...]:
    """The box of the scene's field grid (that of :func:`vortexfiber.scene.nozzle_field`): the
    whole fluid domain, axis on grid points."""
    rx = math.ceil((max(nozzle.r_outlet, nozzle.D / 2) * MM + 2 * h) / h) * h
    ylo = math.floor((nozzle.y_yarn * MM - 2 * h) / h) * h
    yhi = math.ceil((nozzle.y_inlet * MM + 2 * h) / h) * h
    return (-rx, rx, ylo, yhi, -rx, rx)


def to_vtk(case: pathlib.Path, nprocs: int) -> pathlib.Path:
    """reconstructPar + foamToVTK -poly-decomp of the latest iteration; the internal mesh's .vtu."""
    if nprocs > 1 or (case / "processor0").is_dir():
        foam.run(case, "reconstructPar", ["-latestTime"])
    if (case / "VTK").exists():
        shutil.rmtree(case / "VTK")
    foam.run(case, "foamToVTK", ["-poly-decomp", "-latestTime", "-no-boundary", "-fields", FIELDS])
    vtus = sorted((case / "VTK").glob("*/internal.vtu"))
    if not vtus:
        raise CFDError(f"foamToVTK wrote no internal.vtu in {case / 'VTK'}; last lines:\n"
                       f"{foam.tail(case / 'log.foamToVTK')}")
    return vtus[-1]


YPLUS_LAM = 11.53   # where nutkWallFunction turns from the laminar to the log law (kappa 0.41, E 9.8)


def face_areas(points: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """Areas of planar polygons with the same number of corners (rows of point indices)."""
    p = points[faces]
    cross = np.zeros((len(faces), 3))
    for i in range(1, faces.shape[1] - 1):
        cross += np.cross(p[:, i] - p[:, 0], p[:, i + 1] - p[:, 0])
    return 0.5 * np.linalg.norm(cross, axis=1)


def y_plus_stats(yp: np.ndarray, area: np.ndarray) -> dict:
    """Area-weighted statistics of the wall cells' y+."""
    o = np.argsort(yp)
    yp, area = yp[o], area[o]
    cum = np.cumsum(area) / area.sum()
    q = {f"p{int(f * 100):02d}": float(yp[min(np.searchsorted(cum, f), len(yp) - 1)]) for f in (0.05, 0.5, 0.95)}
    below = {f"area_below_{b:g}": float(area[yp < b].sum() / area.sum()) for b in (5.0, YPLUS_LAM, 30.0)}
    return {"faces": int(len(yp)), "area_mm2": float(area.sum() * 1e6), "mean": float(np.sum(yp * area) / area.sum()),
            "max": float(yp[-1]), **q, **below}


def read_polydata(path: pathlib.Path) -> tuple[np.ndarray, list[np.ndarray], dict[str, np.ndarray]]:
    """An ASCII legacy VTK POLYDATA file (foamToVTK -legacy -ascii; meshio reads no POLYDATA):
    the points, the polygons (rows of point indices) and the cell arrays."""
    tok = path.read_text().split()
    i = tok.index("POLYDATA") + 1
    pts, conn, cell, in_cells = None, None, {}, False
    while i < len(tok):
        key = tok[i]
        if key == "POINTS":
            n = int(tok[i + 1])
            pts = np.array(tok[i + 3:i + 3 + 3 * n], float).reshape(n, 3)
            i += 3 + 3 * n
        elif key == "POLYGONS":
            size = int(tok[i + 2])
            conn = np.array(tok[i + 3:i + 3 + size], np.int64)
            i += 3 + size
        elif key == "CELL_DATA":
            in_cells = True
            i += 2
        elif key == "FIELD":
            i, m = i + 3, int(tok[i + 2])
            for _ in range(m):
                name, nval = tok[i], int(tok[i + 1]) * int(tok[i + 2])
                if in_cells:
                    cell[name] = np.array(tok[i + 4:i + 4 + nval], float)
                i += 4 + nval
        else:
            raise CFDError(f"{path}: unexpected {key!r} in a POLYDATA file")
    if pts is None or conn is None:
        raise CFDError(f"{path}: no POINTS or POLYGONS")
    faces, j = [], 0
    while j < len(conn):
        faces.append(conn[j + 1:j + 1 + conn[j]])
        j += 1 + conn[j]
    return pts, faces, cell


def wall_y_plus(case: pathlib.Path) -> dict | None:
    """y+ of the wall cells at the latest iteration (the ``yPlus`` function object's field, after
    reconstructPar), per wall patch and over all walls, weighted by face area. None when the case
    wrote no yPlus (made before the function object was added)."""
    times = [d for d in case.iterdir() if d.is_dir() and d.name.replace(".", "", 1).isdigit() and d.name != "0"]
    if not times or not (max(times, key=lambda d: float(d.name)) / "yPlus").exists():
        return None
    out = case / "VTK-walls"
    foam.run(case, "foamToVTK", ["-legacy", "-ascii", "-latestTime", "-no-internal", "-no-point-data", "-overwrite",
                                 "-name", out.name, "-fields", "(yPlus)", "-patches", f"({' '.join(WALLS)})"],
             log="log.foamToVTK.walls")
    stats, all_y, all_a = {}, [], []
    for patch in WALLS:
        files = sorted(out.glob(f"{patch}/{patch}_*.vtk"), key=lambda f: float(f.stem.rsplit("_", 1)[1]))
        if not files:
            raise CFDError(f"foamToVTK wrote no {patch}/{patch}_<time>.vtk in {out}; last lines:\n"
                           f"{foam.tail(case / 'log.foamToVTK.walls')}")
        pts, faces, cell = read_polydata(files[-1])
        if "yPlus" not in cell or len(cell["yPlus"]) != len(faces):
            raise CFDError(f"{files[-1]}: no yPlus value per face (cell arrays: {', '.join(cell) or 'none'})")
        area = np.zeros(len(faces))
        for k in {len(f) for f in faces}:          # polygons grouped by their number of corners
            sel = [n for n, f in enumerate(faces) if len(f) == k]
            area[sel] = face_areas(pts, np.array([faces[n] for n in sel]))
        stats[patch] = y_plus_stats(cell["yPlus"], area)
        all_y.append(cell["yPlus"])
        all_a.append(area)
    stats["walls"] = y_plus_stats(np.concatenate(all_y), np.concatenate(all_a))
    return stats


def read_source(vtu: pathlib.Path) -> Source:
    """The solution on the mesh: point values and each cell's own value (the averaged fields where
    fieldAverage wrote them)."""
    import meshio

    m = meshio.read(vtu)
    pd, cd = m.point_data, m.cell_data

    def pick(data, *names):
        for n in names:
            if n in data:
                return n
        raise CFDError(f"{vtu}: no array {' or '.join(names)} (arrays: {', '.join(data)})")

    names = {"velocity": ("UMean", "U"), "k": ("kMean", "k"), "epsilon": ("epsilonMean", "epsilon")}
    point = {q: np.asarray(pd[pick(pd, *n)]) for q, n in names.items()}
    point["velocity"] = point["velocity"][:, :3]
    cell_name = {q: pick(cd, *n) for q, n in names.items()}
    for q, a in point.items():
        if not np.all(np.isfinite(a)):
            raise CFDError(f"{vtu}: NaN or Inf in {q}: the solution is not usable")
    tets, cells = [], {q: [] for q in names}
    for b, block in enumerate(m.cells):  # the polyhedra come as many small blocks of pyramids and tets
        if block.type not in _SPLIT:
            continue
        c = np.asarray(block.data)
        for t in _SPLIT[block.type]:
            tets.append(c[:, t])
            for q, n in cell_name.items():
                cells[q].append(np.asarray(cd[n][b]))
    if not tets:
        raise CFDError(f"{vtu}: no volume cells")
    cv = {q: np.concatenate(a) for q, a in cells.items()}
    cv["velocity"] = cv["velocity"][:, :3]
    return Source(m.points[:, :3], point["velocity"], None, None, np.vstack(tets), str(vtu),
                  extra={"k": point["k"], "epsilon": point["epsilon"]}, cell_values=cv)


def to_grid(src: Source, nozzle: geometry.Nozzle, spacing: float = 1e-4, rho: float = AIR_DENSITY,
            mu: float = AIR_VISCOSITY, sampling: str = "cell") -> Grid:
    """The grid; ``sampling`` "cell" (default) takes each grid point's cell value, "point"
    interpolates the mesh's point values (zero on the walls: it thins the chamber's wall jet)."""
    g = resample(src, spacing, grid_bounds(nozzle, spacing), density=rho, viscosity=mu, sampling=sampling)
    if not np.all(np.isfinite(g.velocity)):
        raise CFDError("resampled field has NaN velocities")
    g.velocity[g.mask < 0.5] = 0.0
    return g


def export(case: pathlib.Path, nozzle: geometry.Nozzle, nprocs: int, spacing: float = 1e-4, say=print,
           sampling: str = "cell") -> tuple[Grid, dict]:
    t0 = time.perf_counter()
    vtu = to_vtk(case, nprocs)
    t1 = time.perf_counter()
    src = read_source(vtu)
    t2 = time.perf_counter()
    g = to_grid(src, nozzle, spacing, sampling=sampling)
    t3 = time.perf_counter()
    from . import mesh_section_speeds

    sections = mesh_section_speeds(src)
    t4 = time.perf_counter()
    y_plus = wall_y_plus(case)
    info = {"vtu": str(vtu), "vtu_points": len(src.points), "tets": len(src.tets), "grid_shape": list(g.shape),
            "spacing": spacing, "sampling": sampling, "fluid_points": int(g.mask.sum()),
            "mesh_section_speeds_m_s": sections, "wall_y_plus": y_plus,
            "seconds": {"reconstruct_foamToVTK": t1 - t0, "read_vtu": t2 - t1, "resample": t3 - t2,
                        "mesh_sections": t4 - t3, "wall_y_plus": time.perf_counter() - t4}}
    say(f"export: {len(src.points)} mesh points -> grid {g.shape} at {spacing * 1e3:.2f} mm "
        f"({info['fluid_points']} fluid points) in {t3 - t0:.0f} s")
    return g, info


# ------------------------------------------------------------------------------ compact form
def save_compact(g: Grid, path: str | pathlib.Path, meta: dict | None = None) -> pathlib.Path:
    path = pathlib.Path(path)
    m = g.mask > 0.5
    arrays = {
        "origin": g.origin, "spacing": g.spacing, "shape": np.array(g.shape),
        "mask_bits": np.packbits(m.ravel()),
        "velocity": g.velocity[m].astype(np.float32),
        "density": np.array(float(np.mean(g.density[m]))), "viscosity": np.array(float(np.mean(g.viscosity[m]))),
        "meta": np.array(json.dumps(meta or {})),
    }
    for k, a in g.extra.items():
        arrays["extra_" + k] = a[m].astype(np.float32)
    if not (np.allclose(g.density[m], arrays["density"]) and np.allclose(g.viscosity[m], arrays["viscosity"])):
        raise ValueError("save_compact keeps one density and viscosity: the grid's vary")
    np.savez_compressed(path, **arrays)
    return path


def load_compact(path: str | pathlib.Path, stride: int = 1) -> Grid:
    """The grid of :func:`save_compact`; ``stride`` 2 keeps every other point (0.1 -> 0.2 mm)."""
    with np.load(path, allow_pickle=False) as z:
        shape = tuple(int(v) for v in z["shape"])
        m = np.unpackbits(z["mask_bits"])[:int(np.prod(shape))].reshape(shape).astype(bool)
        vel = np.zeros(shape + (3,))
        vel[m] = z["velocity"]
        extra = {}
        for k in z.files:
            if k.startswith("extra_"):
                a = np.zeros(shape)
                a[m] = z[k]
                extra[k[6:]] = a
        origin, spacing = z["origin"], z["spacing"]
        rho, mu = float(z["density"]), float(z["viscosity"])
        meta = json.loads(str(z["meta"]))
    sl = (slice(None, None, stride),) * 3
    mk = m[sl].astype(float)
    g = Grid(origin, spacing * stride, vel[sl], rho, mu, None, mk, extra={k: a[sl] for k, a in extra.items()})
    g.meta.update(meta)
    return g
