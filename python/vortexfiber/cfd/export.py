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
from .case import CFDError, MM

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
    info = {"vtu": str(vtu), "vtu_points": len(src.points), "tets": len(src.tets), "grid_shape": list(g.shape),
            "spacing": spacing, "sampling": sampling, "fluid_points": int(g.mask.sum()),
            "mesh_section_speeds_m_s": sections,
            "seconds": {"reconstruct_foamToVTK": t1 - t0, "read_vtu": t2 - t1, "resample": t3 - t2,
                        "mesh_sections": time.perf_counter() - t3}}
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
