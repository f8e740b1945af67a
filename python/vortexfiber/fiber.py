"""Fibers as bead-rod chains (seed section 2.1.1) and LAMMPS data files for them.

A fiber of length L and diameter D is cut into N rods; its N+1 beads sit at the rod ends and
have the fiber diameter. Each rod's mass rho*A*l is split half to each end bead, so the total
mass is exactly rho*A*L (seed: 10.5 mm x 20 um cotton, 1540 kg/m^3 -> 5.08 ug). The data file
is for ``atom_style bpm/sphere`` (``id mol type diameter density x y z``); the per-atom density
written there is the bead mass over the volume of a sphere of diameter D, so LAMMPS's ``rmass``
is the bead mass and its rotational inertia 0.4 m r^2 is the seed's J = m D^2 / 10 (eq. 32).
"""
from __future__ import annotations

import math
import pathlib
from dataclasses import dataclass, field
from typing import Iterable, Sequence

import numpy as np

from .materials import COTTON

COTTON_DENSITY = COTTON.density  # kg/m^3, seed Table 1
COTTON_DIAMETER = COTTON.diameter  # m
COTTON_MODULUS = COTTON.youngs  # Pa


@dataclass
class Fiber:
    """A chain of beads: ``points`` (N+1, 3) in metres, diameter D, density rho."""

    points: np.ndarray
    diameter: float = COTTON_DIAMETER
    density: float = COTTON_DENSITY
    velocity: np.ndarray | None = field(default=None)  # (3,) or (N+1, 3), m/s
    omega: np.ndarray | None = field(default=None)  # (3,) or (N+1, 3), rad/s

    def __post_init__(self) -> None:
        self.points = np.asarray(self.points, dtype=float)
        if self.points.ndim != 2 or self.points.shape[1] != 3 or len(self.points) < 2:
            raise ValueError(f"a fiber needs an (N+1, 3) array of bead positions with N >= 1, got shape {self.points.shape}")
        if not self.diameter > 0:
            raise ValueError(f"fiber diameter must be > 0, got {self.diameter}")
        if not self.density > 0:
            raise ValueError(f"fiber density must be > 0, got {self.density}")
        lengths = self.rod_lengths
        if np.any(lengths <= 0):
            i = int(np.argmin(lengths))
            raise ValueError(f"rod {i} (beads {i} and {i + 1}) has zero length")

    @property
    def n_rods(self) -> int:
        return len(self.points) - 1

    @property
    def rod_lengths(self) -> np.ndarray:
        return np.linalg.norm(np.diff(self.points, axis=0), axis=1)

    @property
    def length(self) -> float:
        return float(self.rod_lengths.sum())

    @property
    def area(self) -> float:
        return math.pi * self.diameter**2 / 4.0

    @property
    def masses(self) -> np.ndarray:
        """Bead masses: half of each adjacent rod's mass rho*A*l (seed eq. 1)."""
        rod_mass = self.density * self.area * self.rod_lengths
        m = np.zeros(len(self.points))
        m[:-1] += 0.5 * rod_mass
        m[1:] += 0.5 * rod_mass
        return m

    @property
    def inertias(self) -> np.ndarray:
        """Bead rotational inertia J = m D^2 / 10 (solid sphere, seed eq. 32)."""
        return self.masses * self.diameter**2 / 10.0

    @property
    def bead_densities(self) -> np.ndarray:
        """Per-bead density for the data file: mass over the volume of a sphere of diameter D."""
        return self.masses / (math.pi / 6.0 * self.diameter**3)

    def translated(self, offset: Sequence[float]) -> "Fiber":
        return Fiber(self.points + np.asarray(offset, float), self.diameter, self.density, self.velocity,
                     self.omega)


def _resolve_rods(length: float, n_rods: int | None, rod_length: float | None) -> int:
    if length <= 0:
        raise ValueError(f"fiber length must be > 0, got {length}")
    if n_rods is not None and rod_length is not None:
        raise ValueError("give n_rods or rod_length, not both")
    if n_rods is None:
        rod_length = 1e-4 if rod_length is None else rod_length  # seed section 3.1.2: 0.1 mm
        if rod_length <= 0:
            raise ValueError(f"rod_length must be > 0, got {rod_length}")
        n_rods = max(1, round(length / rod_length))
    if n_rods < 1:
        raise ValueError(f"n_rods must be >= 1, got {n_rods}")
    return int(n_rods)


def _unit(direction: Sequence[float]) -> np.ndarray:
    d = np.asarray(direction, float)
    norm = np.linalg.norm(d)
    if d.shape != (3,) or not norm > 0:
        raise ValueError(f"direction must be a non-zero 3-vector, got {direction!r}")
    return d / norm


def polyline(vertices: Sequence[Sequence[float]], n_rods: int | None = None, rod_length: float | None = None,
             diameter: float = COTTON_DIAMETER, density: float = COTTON_DENSITY) -> Fiber:
    """A fiber along any polyline, resampled into N rods of equal arc length."""
    v = np.asarray(vertices, dtype=float)
    if v.ndim != 2 or v.shape[1] != 3 or len(v) < 2:
        raise ValueError(f"polyline needs at least two 3-D vertices, got shape {v.shape}")
    seg = np.linalg.norm(np.diff(v, axis=0), axis=1)
    s = np.concatenate([[0.0], np.cumsum(seg)])
    n = _resolve_rods(float(s[-1]), n_rods, rod_length)
    t = np.linspace(0.0, s[-1], n + 1)
    pts = np.column_stack([np.interp(t, s, v[:, k]) for k in range(3)])
    return Fiber(pts, diameter, density)


def straight(length: float, n_rods: int | None = None, rod_length: float | None = None,
             start: Sequence[float] = (0.0, 0.0, 0.0), direction: Sequence[float] = (1.0, 0.0, 0.0),
             diameter: float = COTTON_DIAMETER, density: float = COTTON_DENSITY) -> Fiber:
    """A straight fiber from ``start`` along ``direction``."""
    d = _unit(direction)
    n = _resolve_rods(length, n_rods, rod_length)
    t = np.linspace(0.0, length, n + 1)[:, None]
    return Fiber(np.asarray(start, float) + t * d, diameter, density)


def cantilever(length: float, n_rods: int, start: Sequence[float] = (0.0, 0.0, 0.0),
               direction: Sequence[float] = (1.0, 0.0, 0.0), diameter: float = COTTON_DIAMETER,
               density: float = COTTON_DENSITY) -> Fiber:
    """A straight fiber to be clamped by holding its first two beads fixed.

    The bending triplets of a bead chain cover the fiber from half a rod past the first bead, so
    the discrete clamp of two fixed beads sits midway between them (docs/model.md). The fiber
    is placed so that this clamp is at ``start`` and the free length is ``length``: rods of
    l = length / (n_rods - 1/2), the first bead half a rod behind ``start``.
    """
    if n_rods < 2:
        raise ValueError(f"a cantilever needs n_rods >= 2, got {n_rods}")
    d = _unit(direction)
    rod = length / (n_rods - 0.5)
    origin = np.asarray(start, float) - 0.5 * rod * d
    return straight(rod * n_rods, n_rods=n_rods, start=origin, direction=d, diameter=diameter, density=density)


def arc(radius: float, angle: float, n_rods: int, center: Sequence[float] = (0.0, 0.0, 0.0),
        diameter: float = COTTON_DIAMETER, density: float = COTTON_DENSITY) -> Fiber:
    """A fiber bent into a circular arc in the x-y plane (a bent rest state)."""
    phi = np.linspace(0.0, angle, n_rods + 1)
    pts = np.column_stack([radius * np.cos(phi), radius * np.sin(phi), np.zeros_like(phi)])
    return Fiber(pts + np.asarray(center, float), diameter, density)


def crimped(length: float, amplitude: float, wavelength: float, n_rods: int | None = None,
            rod_length: float | None = None, helix: bool = False,
            diameter: float = COTTON_DIAMETER, density: float = COTTON_DENSITY) -> Fiber:
    """A crimped fiber along x: planar sine crimp (or a helix if ``helix``) of the given
    amplitude and wavelength; resampled to equal rod lengths along its arc."""
    x = np.linspace(0.0, length, 4000)
    k = 2.0 * math.pi / wavelength
    y = amplitude * np.sin(k * x)
    z = amplitude * (np.cos(k * x) - 1.0) if helix else np.zeros_like(x)
    return polyline(np.column_stack([x, y, z]), n_rods, rod_length, diameter, density)


def hairpin(leg: float, radius: float, n_rods: int | None = None, rod_length: float | None = None,
            diameter: float = COTTON_DIAMETER, density: float = COTTON_DENSITY) -> Fiber:
    """A fiber folded back by 180 degrees in the x-y plane: a leg of length ``leg`` along +x at
    y = -radius, a half circle of ``radius`` about the origin, and a leg back along -x at
    y = +radius; resampled to equal arc lengths (so the rods next to the bend are shorter)."""
    if not (leg >= 0 and radius > 0):
        raise ValueError(f"hairpin needs leg >= 0 and radius > 0, got {leg}, {radius}")
    phi = np.linspace(-0.5 * math.pi, 0.5 * math.pi, 721)
    bend = np.column_stack([radius * np.cos(phi), radius * np.sin(phi), np.zeros_like(phi)])
    verts = [[-leg, -radius, 0.0]] if leg > 0 else []
    verts += bend.tolist()
    verts += [[-leg, radius, 0.0]] if leg > 0 else []
    return polyline(verts, n_rods, rod_length, diameter, density)


ATOM_STYLES = ("bpm/sphere", "hybrid bond sphere")   # the bead atom styles write_data writes


def write_data(path: str | pathlib.Path, fibers: Fiber | Iterable[Fiber], box: Sequence[float] | None = None,
               margin: float = 1e-3, atom_type: int | Sequence[int] = 1, atom_types: int = 1,
               atom_style: str = "bpm/sphere") -> pathlib.Path:
    """Write a LAMMPS data file for ``atom_style bpm/sphere``: beads, one bond per rod, molecule
    id = fiber id (1, 2, ...). ``box`` is (xlo, xhi, ylo, yhi, zlo, zhi); the default is the
    fibers' bounding box grown by ``margin``. ``atom_type``: one type for all beads, or one per fiber.
    ``atom_style="hybrid bond sphere"`` writes the same beads for LAMMPS builds without the BPM
    package (Debian's LAMMPS 20220106, docs/engines.md)."""
    if atom_style not in ATOM_STYLES:
        raise ValueError(f"atom_style must be one of {', '.join(ATOM_STYLES)}, got {atom_style!r}")
    hybrid = atom_style != "bpm/sphere"
    fibers = [fibers] if isinstance(fibers, Fiber) else list(fibers)
    if not fibers:
        raise ValueError("write_data needs at least one fiber")
    types = [atom_type] * len(fibers) if isinstance(atom_type, int) else list(atom_type)
    if len(types) != len(fibers) or not all(1 <= t <= atom_types for t in types):
        raise ValueError(f"atom_type must be one type or one per fiber, each in 1..{atom_types}, got {atom_type!r}")
    allpts = np.vstack([f.points for f in fibers])
    if box is None:
        lo, hi = allpts.min(axis=0) - margin, allpts.max(axis=0) + margin
        box = (lo[0], hi[0], lo[1], hi[1], lo[2], hi[2])
    if len(box) != 6:
        raise ValueError("box must be (xlo, xhi, ylo, yhi, zlo, zhi)")
    lo, hi = np.array(box[0::2], float), np.array(box[1::2], float)
    outside = np.flatnonzero(np.any((allpts < lo) | (allpts > hi), axis=1))
    if len(outside):
        k = int(outside[0])
        raise ValueError(f"bead {k + 1} at {allpts[k].tolist()} lies outside the box {tuple(box)}")
    natoms = len(allpts)
    nbonds = sum(f.n_rods for f in fibers)
    lines = [f"LAMMPS data file: vortexfiber bead-rod fibers (atom_style {atom_style})", "",
             f"{natoms} atoms", f"{nbonds} bonds", f"{atom_types} atom types", "1 bond types", "",
             f"{box[0]:.17g} {box[1]:.17g} xlo xhi", f"{box[2]:.17g} {box[3]:.17g} ylo yhi",
             f"{box[4]:.17g} {box[5]:.17g} zlo zhi", "", f"Atoms # {'hybrid' if hybrid else 'bpm/sphere'}", ""]
    atom_id, bonds, vel = 0, [], []
    for mol, (f, atype) in enumerate(zip(fibers, types), start=1):
        first = atom_id + 1
        for p, rho in zip(f.points, f.bead_densities):
            atom_id += 1
            xyz = f"{p[0]:.17g} {p[1]:.17g} {p[2]:.17g}"
            if hybrid:    # id type x y z, then bond (molecule) and sphere (diameter density)
                lines.append(f"{atom_id} {atype} {xyz} {mol} {f.diameter:.17g} {rho:.17g}")
            else:
                lines.append(f"{atom_id} {mol} {atype} {f.diameter:.17g} {rho:.17g} {xyz}")
        bonds += [(first + k, first + k + 1) for k in range(f.n_rods)]
        shape = (len(f.points), 3)
        v = np.zeros(shape) if f.velocity is None else np.broadcast_to(f.velocity, shape)
        w = np.zeros(shape) if f.omega is None else np.broadcast_to(f.omega, shape)
        vel += [(first + k, *v[k], *w[k]) for k in range(len(f.points))]
    lines += ["", "Bonds", ""]
    lines += [f"{k} 1 {a} {b}" for k, (a, b) in enumerate(bonds, start=1)]
    if any(f.velocity is not None or f.omega is not None for f in fibers):
        lines += ["", "Velocities", ""]
        lines += [f"{i} " + " ".join(f"{c:.17g}" for c in rest) for i, *rest in vel]
    path = pathlib.Path(path)
    path.write_text("\n".join(lines) + "\n")
    return path
