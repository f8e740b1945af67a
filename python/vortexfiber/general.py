"""A general scene (docs/scene.md): walls, a flow field, fibers with materials and held ends,
gravity, a time step and outputs, written as one readable LAMMPS input (its text:
:mod:`vortexfiber.lmp_input`) with its data file, field grid and wall STLs, and run
(:class:`SceneFiles`). The same scene is a TOML file (:mod:`vortexfiber.scenefile`,
``python -m vortexfiber run-scene FILE``).

Everything is checked before LAMMPS starts: files, materials, and that no bead starts inside or
overlapping a wall, outside the field grid or in a solid cell of its mask. SI units throughout.
"""
from __future__ import annotations

import json
import math
import os
import pathlib
from dataclasses import asdict, dataclass
from dataclasses import field as dc_field
from typing import Sequence

import numpy as np

from . import _styles
from . import fiber as vf_fiber
from . import geometry, materials, outputs, stl
from .field import AIR_DENSITY, AIR_VISCOSITY, from_function
from .field.grid import Grid
from .lmp_input import SPEED_LIMIT, STABLE_STEP_FACTOR, STRAIN_LIMIT, input_text, plan
from .scene import check_folder, clear_outputs

UNITS = {"m": 1.0, "mm": 1e-3, "um": 1e-6}
OUTSIDE = ("error", "still", "free")
FIELD_TYPES = ("uniform", "linear", "grid", "cfd")
HOLDS = ("free", "clamped", "drawn")
LAYOUTS = ("single", "random", "sliver")
MOTIONS = ("linear", "rotate")          # Wall.motion: fix wall/mesh move
ROTATE_KEYS = ("origin", "axis", "period")
# builder of each shape and the parameters it takes (besides diameter and density)
SHAPES = {
    "straight": ("length", "n_rods", "rod_length"),
    "arc": ("radius", "angle", "n_rods"),
    "crimped": ("length", "amplitude", "wavelength", "n_rods", "rod_length"),
    "helix": ("length", "amplitude", "wavelength", "n_rods", "rod_length"),
    "polyline": ("vertices", "n_rods", "rod_length"),
    "hairpin": ("leg", "radius", "n_rods", "rod_length"),
}
SHAPE_PARAMS = sorted({p for ps in SHAPES.values() for p in ps})
PLACEMENT_TRIES = 500
# what Scene.write(force=True) removes before writing
OUTPUTS = ("in.scene", "fibers.data", "field.vtk", "walls", "general_scene.json", "fibers.dump", "final.dump", "log.lammps*")


def _vec(value, name: str, n: int = 3) -> np.ndarray:
    try:
        a = np.asarray(value, float)
    except (TypeError, ValueError):
        a = np.array([np.nan])
    if a.shape != (n,) or not np.all(np.isfinite(a)):
        raise ValueError(f"{name} must be {n} finite numbers, got {value!r}")
    return a


def _positive(value, name: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not (0 < value < math.inf):
        raise ValueError(f"{name} must be a finite number > 0, got {value!r}")
    return float(value)


def _choice(value, choices: Sequence[str], name: str) -> str:
    if value not in choices:
        raise ValueError(f"{name} {value!r} is not one of {', '.join(choices)}{materials.closest(value, choices)}")
    return value


def _bounds(value, name: str) -> np.ndarray:
    b = _vec(value, name, 6)
    if not np.all(b[1::2] > b[0::2]):
        raise ValueError(f"{name} must be (xlo, xhi, ylo, yhi, zlo, zhi) with lo < hi, got {list(value)}")
    return b


def _resolve(base: pathlib.Path, path, what: str) -> pathlib.Path:
    p = pathlib.Path(path)
    p = p if p.is_absolute() else base / p
    if not p.is_file():
        raise FileNotFoundError(f"{what}: file {path} not found (looked for {p})")
    return p


# ------------------------------------------------------------------------------ walls
@dataclass
class Wall:
    """One wall: an STL file (``file``, in ``units``, moved by ``offset`` metres) or the inner
    faces of a box (``box``, metres, fluid inside); its contact keywords of ``fix wall/mesh``.
    ``motion`` (SI units, from the pose written at time 0): ``None`` (fixed),
    ``{"linear": [vx, vy, vz]}`` (m/s) or ``{"rotate": {"origin": [x, y, z], "axis": [ax, ay, az],
    "period": T}}`` (m, any non-zero axis, s per turn, right-hand rule): the fix's ``move``."""

    name: str
    file: str | None = None
    box: Sequence[float] | None = None
    units: str = "m"
    offset: Sequence[float] = (0.0, 0.0, 0.0)
    friction: float = 0.3
    model: str = "impulse"
    wall_modulus: Sequence[float] | None = None    # (E, nu) of the wall; default the fix's 320e9 0.22
    vy: str = "sphere"
    core: float | None = None                       # hertz only: hard-core radius fraction
    rods: bool = True
    motion: dict | None = None

    def check(self) -> None:
        where = f"wall {self.name!r}"
        if not isinstance(self.name, str) or not self.name.isidentifier():
            raise ValueError(f"wall name must be a word of letters, digits and _, got {self.name!r}")
        if (self.file is None) == (self.box is None):
            raise ValueError(f"{where}: give either file (an STL) or box (xlo, xhi, ylo, yhi, zlo, zhi)")
        _choice(self.units, tuple(UNITS), f"{where} units")
        if self.box is not None and self.units != "m":
            raise ValueError(f"{where}: a box is given in metres; units is for an STL file")
        _vec(self.offset, f"{where} offset")
        if isinstance(self.friction, bool) or not isinstance(self.friction, (int, float)) or not self.friction >= 0:
            raise ValueError(f"{where} friction must be a number >= 0, got {self.friction!r}")
        _styles.check("wall_model", self.model, f"{where} model")
        _choice(self.vy, ("sphere", "mass"), f"{where} vy")
        if self.wall_modulus is not None:
            e, nu = _vec(self.wall_modulus, f"{where} wall_modulus (E, nu)", 2)
            _positive(e, f"{where} wall_modulus E")
            if not -1 < nu <= 0.5:
                raise ValueError(f"{where} wall_modulus nu must be in (-1, 0.5], got {nu}")
        if self.core is not None:
            if self.model != "hertz":
                raise ValueError(f"{where}: core is a keyword of model hertz only")
            if not 0 < self.core < 1:
                raise ValueError(f"{where} core must be in (0, 1), got {self.core!r}")
        if not isinstance(self.rods, bool):
            raise ValueError(f"{where} rods must be true or false, got {self.rods!r}")
        self.move_words()

    def move_words(self) -> str:
        """The ``move`` keyword of its fix wall/mesh (lengths in the wall's ``units``), or ''."""
        where = f"wall {self.name!r} motion"
        m = self.motion
        if m is None:
            return ""
        if not isinstance(m, dict) or len(m) != 1 or next(iter(m)) not in MOTIONS:
            raise ValueError(f"{where} must be a table with one key, linear or rotate "
                             f"({{linear = [vx, vy, vz]}} or {{rotate = {{origin, axis, period}}}}), got {m!r}")
        u = UNITS[self.units]
        num = lambda x: repr(float(x))    # noqa: E731  (exact in the input)
        if "linear" in m:
            v = _vec(m["linear"], f"{where} linear (m/s)")
            return "move linear " + " ".join(num(c / u) for c in v)
        rot = m["rotate"]
        if not isinstance(rot, dict):
            raise ValueError(f"{where} rotate must be a table {{origin, axis, period}}, got {rot!r}")
        for key in rot:
            if key not in ROTATE_KEYS:
                raise ValueError(f"{where} rotate: unknown key {key!r}{materials.closest(key, ROTATE_KEYS)}; "
                                 f"known keys: {', '.join(ROTATE_KEYS)}")
        missing = [k for k in ROTATE_KEYS if k not in rot]
        if missing:
            raise ValueError(f"{where} rotate needs {', '.join(missing)}")
        o = _vec(rot["origin"], f"{where} rotate origin (m)")
        a = _vec(rot["axis"], f"{where} rotate axis")
        if not np.any(a != 0):
            raise ValueError(f"{where} rotate axis must not be zero, got {list(rot['axis'])}")
        period = _positive(rot["period"], f"{where} rotate period (s)")
        return ("move rotate " + " ".join(num(c / u) for c in o) + " " + " ".join(num(c) for c in a)
                + f" period {num(period)}")

    def triangles(self, base: pathlib.Path) -> np.ndarray:
        """The wall's triangles as the scene writes them: in its ``units``, moved by ``offset``,
        rounded to the single precision of a binary STL (the fix reads these numbers)."""
        if self.box is not None:
            tris = geometry.box_inside(_bounds(self.box, f"wall {self.name!r} box"))
        else:
            path = _resolve(base, self.file, f"wall {self.name!r}")
            try:
                tris = stl.read_stl(path)
            except ValueError as e:
                raise ValueError(f"wall {self.name!r}: {e}") from None
        tris = tris + np.asarray(self.offset, float) / UNITS[self.units]
        return tris.astype(np.float32).astype(float)

    def keywords(self, material: materials.Material) -> str:
        """The contact keywords of its fix wall/mesh (the bead's restitution data from the material)."""
        words = [f"units {self.units}"] if self.units != "m" else []
        words += [f"model {self.model}", f"friction {self.friction:g}", f"vy {self.vy}",
                 f"bead {material.youngs:g} {material.poisson:g} {material.yield_strength:g} {material.density:g}"]
        if self.wall_modulus is not None:
            words.append("wall {:g} {:g}".format(*self.wall_modulus))
        if self.core is not None:
            words.append(f"core {self.core:g}")
        if not self.rods:
            words.append("rods no")
        if self.motion is not None:
            words.append(self.move_words())
        return " ".join(words)


# ------------------------------------------------------------------------------ field
@dataclass
class Field:
    """The gas flow for ``fix cfd/drag``.

    ``type``: ``uniform`` (``velocity``), ``linear`` (``velocity`` + ``gradient`` . (x - ``origin``),
    gradient[i][j] = du_i/dx_j) on a grid over ``bounds`` with ``spacing``; ``grid`` (a field grid
    .vtk, or the .npz of ``vortexfiber cfd`` at ``spacing``, default 0.2 mm, ``file``); ``cfd`` (a CFD export, ``file``: Fluent ASCII, CSV, VTU..., resampled onto a
    grid of ``spacing`` over ``bounds``, default the export's extent). Files are in ``length_scale``
    metres per unit and placed by ``offset`` (m): x_scene = length_scale x_file + offset."""

    type: str = "uniform"
    velocity: Sequence[float] = (0.0, 0.0, 0.0)
    gradient: Sequence[Sequence[float]] | None = None
    origin: Sequence[float] = (0.0, 0.0, 0.0)
    bounds: Sequence[float] | None = None
    spacing: float | None = None
    file: str | None = None
    length_scale: float = 1.0
    offset: Sequence[float] = (0.0, 0.0, 0.0)
    density: float = AIR_DENSITY
    viscosity: float = AIR_VISCOSITY
    drag: str = "paper"
    torque: str = "lukerchenko"
    outside: str = "error"

    def check(self) -> None:
        _choice(self.type, FIELD_TYPES, "field type")
        _styles.check("drag", self.drag, "field drag")
        _styles.check("torque", self.torque, "field torque")
        _choice(self.outside, OUTSIDE, "field outside")
        _vec(self.velocity, "field velocity")
        _vec(self.offset, "field offset")
        _positive(self.length_scale, "field length_scale")
        _positive(self.density, "field density")
        _positive(self.viscosity, "field viscosity")
        if self.spacing is not None:
            _positive(self.spacing, "field spacing")
        if self.bounds is not None:
            _bounds(self.bounds, "field bounds")
        if self.type in ("grid", "cfd") and self.file is None:
            raise ValueError(f"field type {self.type!r} needs file")
        if self.type in ("uniform", "linear") and self.file is not None:
            raise ValueError(f"field type {self.type!r} takes no file (type 'grid' or 'cfd' reads one)")
        if self.type == "linear":
            g = np.asarray(self.gradient if self.gradient is not None else [], float)
            if g.shape != (3, 3) or not np.all(np.isfinite(g)):
                raise ValueError(f"field type 'linear' needs gradient, 3 rows of 3 numbers (du_i/dx_j), "
                                 f"got {self.gradient!r}")
            _vec(self.origin, "field origin")
        elif self.gradient is not None:
            raise ValueError(f"field gradient is for type 'linear', not {self.type!r}")
        if self.type != "linear" and np.any(np.asarray(self.origin, float) != 0):
            raise ValueError(f"field origin is for type 'linear', not {self.type!r}")
        if self.type in ("grid", "cfd") and np.any(np.asarray(self.velocity, float) != 0):
            raise ValueError(f"field velocity is for the analytic types uniform and linear, not {self.type!r} "
                             f"(the file gives it)")
        if self.type == "grid" and (self.bounds is not None or
                                    (self.spacing is not None and not str(self.file).endswith(".npz"))):
            raise ValueError("field type 'grid' is used as the file has it: bounds and spacing are for the other "
                             "types (spacing also picks the resolution of a .npz grid)")
        if self.type in ("uniform", "linear") and (self.length_scale != 1.0 or np.any(np.asarray(self.offset) != 0)):
            raise ValueError(f"field length_scale and offset place a file (types grid and cfd), not type {self.type!r}")

    def grid(self, base: pathlib.Path, default_bounds: np.ndarray) -> Grid:
        """The field grid in the scene's frame."""
        from .field import read, read_vtk, resample
        from .field.sources import Source

        offset = np.asarray(self.offset, float)
        if self.type in ("uniform", "linear"):
            h = self.spacing or 2e-4
            b = _bounds(self.bounds, "field bounds") if self.bounds is not None else default_bounds
            u0, x0 = np.asarray(self.velocity, float), np.asarray(self.origin, float)
            g = np.zeros((3, 3)) if self.gradient is None else np.asarray(self.gradient, float)
            return from_function(lambda p: u0 + (p - x0) @ g.T, b, h, self.density, self.viscosity)
        path = _resolve(base, self.file, f"field {self.type}")
        if self.type == "grid":
            if path.suffix == ".npz":      # the compact grid of `vortexfiber cfd` (0.1 mm or a multiple)
                from .cfd import load_from

                g0 = load_from(path, self.spacing or 2e-4)
            else:
                g0 = read_vtk(path)
            same = self.length_scale == 1.0
            return Grid(g0.origin * self.length_scale + offset, g0.spacing * self.length_scale, g0.velocity,
                        g0.density, g0.viscosity, g0.omega if same else None, g0.mask, dict(g0.meta), dict(g0.extra))
        src = read(path)
        src = Source(src.points * self.length_scale + offset, src.velocity, src.density, src.viscosity, src.tets,
                     src.name, src.extra, src.cell_values)
        return resample(src, self.spacing, self.bounds, density=self.density, viscosity=self.viscosity)


# ------------------------------------------------------------------------------ fibers
@dataclass
class End:
    """What holds a fiber end: ``free``; ``clamped`` (its ``beads`` end beads fixed in place);
    ``drawn`` (its ``beads`` end beads moved at ``velocity``, m/s, as the yarn draws the nozzle
    scene's head)."""

    hold: str = "free"
    beads: int = 2
    velocity: Sequence[float] = (0.0, 0.0, 0.0)

    def check(self, where: str) -> None:
        _choice(self.hold, HOLDS, f"{where} hold")
        if isinstance(self.beads, bool) or not isinstance(self.beads, int) or self.beads < 1:
            raise ValueError(f"{where} beads must be a whole number >= 1, got {self.beads!r}")
        _vec(self.velocity, f"{where} velocity")
        if self.hold != "drawn" and np.any(np.asarray(self.velocity, float) != 0):
            raise ValueError(f"{where}: velocity is for hold 'drawn', not {self.hold!r}")


def _end(value) -> End:
    if isinstance(value, End):
        return value
    if isinstance(value, str):
        return End(hold=value)
    if isinstance(value, dict):
        return End(**value)
    raise ValueError(f"a fiber end is 'free', 'clamped', 'drawn' or a table {{hold, beads, velocity}}, got {value!r}")


def _rotation_from_x(d: np.ndarray) -> np.ndarray:
    """The smallest rotation taking +x to the unit vector d."""
    x = np.array([1.0, 0.0, 0.0])
    v, c = np.cross(x, d), float(np.dot(x, d))
    if c < -1 + 1e-12:
        return np.diag([-1.0, -1.0, 1.0])       # half a turn about z
    k = np.array([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])
    return np.eye(3) + k + k @ k / (1 + c)


@dataclass
class FiberSet:
    """One fiber, or several alike (``layout``), built by :mod:`vortexfiber.fiber`.

    ``shape`` and its parameters (:data:`SHAPES`: straight length; arc radius, angle (radians);
    crimped/helix length, amplitude, wavelength; polyline vertices; hairpin leg, radius; and the
    rods: n_rods or rod_length), built in the builder's frame, then turned so its +x goes along
    ``direction`` and moved so its origin is at ``position``. Layouts: ``single``; ``random``
    (``count`` fibers, centres uniform in the box ``region``, orientations uniformly random,
    drawn with ``seed``, none touching a wall or another); ``sliver`` (``count`` parallel copies
    ``spacing`` apart along ``across``, centred on the single fiber). The material is a name
    (``material``) with any of diameter, density, youngs, poisson, yield_strength overridden."""

    shape: str = "straight"
    length: float | None = None
    n_rods: int | None = None
    rod_length: float | None = None
    radius: float | None = None
    angle: float | None = None
    amplitude: float | None = None
    wavelength: float | None = None
    vertices: Sequence[Sequence[float]] | None = None
    leg: float | None = None
    material: str = "cotton"
    diameter: float | None = None
    density: float | None = None
    youngs: float | None = None
    poisson: float | None = None
    yield_strength: float | None = None
    position: Sequence[float] = (0.0, 0.0, 0.0)
    direction: Sequence[float] = (1.0, 0.0, 0.0)
    velocity: Sequence[float] = (0.0, 0.0, 0.0)
    layout: str = "single"
    count: int = 1
    region: Sequence[float] | None = None
    seed: int = 0
    spacing: float | None = None
    across: Sequence[float] | None = None
    first_end: End | str | dict = "free"
    last_end: End | str | dict = "free"

    def check(self, where: str) -> None:
        _choice(self.shape, tuple(SHAPES), f"{where} shape")
        given = [p for p in SHAPE_PARAMS if getattr(self, p) is not None]
        wrong = [p for p in given if p not in SHAPES[self.shape]]
        if wrong:
            raise ValueError(f"{where}: {', '.join(wrong)} is not a parameter of shape {self.shape!r} (its "
                             f"parameters: {', '.join(SHAPES[self.shape])})")
        for p in given:
            v = getattr(self, p)
            if p == "n_rods":
                if isinstance(v, bool) or not isinstance(v, int) or v < 1:
                    raise ValueError(f"{where} n_rods must be a whole number >= 1, got {v!r}")
            elif p == "vertices":
                try:
                    ok = np.asarray(v, float).ndim == 2 and np.asarray(v, float).shape[1] == 3 and len(v) >= 2
                except (TypeError, ValueError):
                    ok = False
                if not ok:
                    raise ValueError(f"{where} vertices must be at least two points [x, y, z], got {v!r}")
            elif p == "angle":
                if isinstance(v, bool) or not isinstance(v, (int, float)) or not (0 < abs(v) < math.inf):
                    raise ValueError(f"{where} angle must be a non-zero number (radians), got {v!r}")
            elif p != "leg":
                _positive(v, f"{where} {p}")
        if self.leg is not None and (isinstance(self.leg, bool) or not isinstance(self.leg, (int, float))
                                     or not 0 <= self.leg < math.inf):
            raise ValueError(f"{where} leg must be a length >= 0, got {self.leg!r}")
        for p in ("diameter", "density", "youngs", "yield_strength"):
            if getattr(self, p) is not None:
                _positive(getattr(self, p), f"{where} {p}")
        _vec(self.position, f"{where} position")
        if not np.linalg.norm(_vec(self.direction, f"{where} direction")) > 0:
            raise ValueError(f"{where} direction must not be zero")
        _vec(self.velocity, f"{where} velocity")
        _choice(self.layout, LAYOUTS, f"{where} layout")
        if isinstance(self.count, bool) or not isinstance(self.count, int) or self.count < 1:
            raise ValueError(f"{where} count must be a whole number >= 1, got {self.count!r}")
        if self.layout == "single" and self.count != 1:
            raise ValueError(f"{where}: count {self.count} needs layout 'random' or 'sliver'")
        if self.layout == "random" and self.region is None:
            raise ValueError(f"{where}: layout 'random' needs region (xlo, xhi, ylo, yhi, zlo, zhi)")
        if self.region is not None:
            if self.layout != "random":
                raise ValueError(f"{where}: region is for layout 'random'")
            _bounds(self.region, f"{where} region")
        if self.layout == "sliver":
            if self.spacing is None:
                raise ValueError(f"{where}: layout 'sliver' needs spacing (m) between the fibers")
            _positive(self.spacing, f"{where} spacing")
        elif self.spacing is not None or self.across is not None:
            raise ValueError(f"{where}: spacing and across are for layout 'sliver'")
        self.first_end, self.last_end = _end(self.first_end), _end(self.last_end)
        self.first_end.check(f"{where} first_end")
        self.last_end.check(f"{where} last_end")

    def material_of(self, extra: dict[str, materials.Material]) -> materials.Material:
        base = materials.get(self.material, extra)
        over = {k: getattr(self, k) for k in ("diameter", "density", "youngs", "poisson", "yield_strength")
                if getattr(self, k) is not None}
        return materials.Material(**{**asdict(base), **over})

    def template(self, mat: materials.Material) -> vf_fiber.Fiber:
        """The fiber in its builder's frame."""
        kw = {p: getattr(self, p) for p in SHAPES[self.shape] if getattr(self, p) is not None}
        kw.update(diameter=mat.diameter, density=mat.density)
        builder = {"straight": vf_fiber.straight, "arc": vf_fiber.arc, "crimped": vf_fiber.crimped,
                   "helix": lambda **k: vf_fiber.crimped(helix=True, **k), "polyline": vf_fiber.polyline,
                   "hairpin": vf_fiber.hairpin}[self.shape]
        try:
            return builder(**kw)
        except TypeError as e:     # a required parameter missing
            raise ValueError(f"shape {self.shape!r} needs {', '.join(SHAPES[self.shape])} "
                             f"(n_rods or rod_length): {e}") from None

    def build(self, mat: materials.Material, accept=None) -> list[vf_fiber.Fiber]:
        """The fibers of the set; ``accept(points)`` (random layout) refuses a placement by returning
        False."""
        f0 = self.template(mat)
        d = np.asarray(self.direction, float)
        rot = _rotation_from_x(d / np.linalg.norm(d))
        pos = np.asarray(self.position, float)
        if self.layout == "random":
            from scipy.spatial.transform import Rotation

            rng = np.random.default_rng(self.seed)
            centred = f0.points - f0.points.mean(axis=0)
            b = np.asarray(self.region, float).reshape(3, 2)
            out = []
            for k in range(self.count):
                for _ in range(PLACEMENT_TRIES):
                    r = Rotation.random(random_state=rng).as_matrix()
                    p = centred @ r.T + rng.uniform(b[:, 0], b[:, 1])
                    if np.all((p >= b[:, 0]) & (p <= b[:, 1])) and (accept is None or accept(p)):
                        break
                else:
                    raise ValueError(f"could not place fiber {k + 1} of {self.count} in region {list(self.region)} "
                                     f"in {PLACEMENT_TRIES} tries (inside the region, clear of the walls and of "
                                     f"the other fibers): make the region larger or the fibers fewer or shorter")
                out.append(p)
        else:
            p = f0.points @ rot.T + pos
            out = [p]
            if self.layout == "sliver":
                a = self.across
                if a is None:      # any direction normal to the fiber's chord
                    chord = p[-1] - p[0] if np.linalg.norm(p[-1] - p[0]) > 0 else rot[:, 0]
                    a = np.cross(chord, [0.0, 0.0, 1.0])
                    if np.linalg.norm(a) < 1e-9 * np.linalg.norm(chord):
                        a = np.cross(chord, [0.0, 1.0, 0.0])
                a = _vec(a, "across")
                if not np.linalg.norm(a) > 0:
                    raise ValueError("sliver across must not be zero")
                a = a / np.linalg.norm(a)
                shifts = (np.arange(self.count) - (self.count - 1) / 2) * self.spacing
                out = [p + s * a for s in shifts]
        fibs = []
        for p in out:
            f = vf_fiber.Fiber(p, mat.diameter, mat.density)
            if np.any(np.asarray(self.velocity, float) != 0):
                f.velocity = np.asarray(self.velocity, float)
            fibs.append(f)
        return fibs


class _Clearance:
    """The placement test of random layouts: a placement is accepted when it is clear of every wall
    and at least two bead diameters from every bead placed so far. An accepted placement is
    recorded, so the fibers of one set keep clear of each other too (the beads in a k-d tree,
    rebuilt when the newer ones, checked directly, pass a thousand)."""

    def __init__(self, wall_tris, diameter: float):
        self.walls, self.gap = wall_tris, 2.0 * diameter
        self.tree, self.indexed, self.newer = None, np.empty((0, 3)), []

    def add(self, p: np.ndarray) -> None:
        self.newer.append(np.asarray(p, float))
        if sum(len(q) for q in self.newer) > 1000:
            from scipy.spatial import cKDTree

            self.indexed = np.vstack([self.indexed, *self.newer])
            self.tree, self.newer = cKDTree(self.indexed), []

    def __call__(self, p: np.ndarray) -> bool:
        for tris in self.walls:
            dist, behind, _ = stl.wall_clearance(tris, p)
            if np.any(behind) or np.any(dist < 0.5 * self.gap):
                return False
        if self.tree is not None and np.any(self.tree.query(p, distance_upper_bound=self.gap)[0] < self.gap):
            return False
        if self.newer:
            q = np.vstack(self.newer)
            if np.min(np.sum((p[:, None] - q[None]) ** 2, axis=-1)) < self.gap ** 2:
                return False
        self.add(p)
        return True


# ------------------------------------------------------------------------------ the scene
@dataclass
class Scene:
    """A general scene (docs/scene.md). Relative file names are taken from ``base``."""

    fibers: list[FiberSet]
    walls: list[Wall] = dc_field(default_factory=list)
    field: Field | None = None
    materials: dict[str, materials.Material] = dc_field(default_factory=dict)
    gravity: Sequence[float] = (0.0, 0.0, 0.0)
    duration: float = 1e-5                  # simulated time (s)
    timestep: float | None = None           # default: dt_factor x the stable step estimate
    dt_factor: float = 0.8
    dtcheck: str = "error"
    strain_max: float = STRAIN_LIMIT
    speed_max: float = SPEED_LIMIT
    dump_interval: float | None = None      # s between dump frames (default: 20 frames)
    thermo_interval: float | None = None    # s between thermo lines (default: 20 lines)
    thermo: Sequence[str] = ()              # extra outputs by name (vortexfiber.outputs)
    fiber_contact: bool = False             # bead-bead contact between fibers (pair_style granular)
    contact_restitution: float = 0.5
    contact_friction: float = 0.3
    atom_style: str = "bpm/sphere"          # or "hybrid bond sphere" (Debian's LAMMPS; docs/engines.md)
    name: str = "scene"
    base: str | pathlib.Path = "."

    # ------------------------------------------------------------ checks and derived values
    def check(self) -> None:
        """Check every parameter (no file is read here)."""
        if not self.fibers:
            raise ValueError("a scene needs at least one fiber")
        self.fibers = [f if isinstance(f, FiberSet) else FiberSet(**f) for f in self.fibers]
        self.walls = [w if isinstance(w, Wall) else Wall(**w) for w in self.walls]
        if isinstance(self.field, dict):
            self.field = Field(**self.field)
        self.materials = {k: m if isinstance(m, materials.Material) else materials.Material(**m)
                          for k, m in self.materials.items()}
        for k in self.materials:
            if not (isinstance(k, str) and k.isidentifier()):
                raise ValueError(f"material name {k!r} must be a word of letters, digits and _ (it names "
                                 f"LAMMPS groups and fixes)")
        for k, f in enumerate(self.fibers, start=1):
            f.check(f"fiber set {k}")
            f.material_of(self.materials)
        names = [w.name for w in self.walls]
        for w in self.walls:
            w.check()
        dup = sorted({n for n in names if names.count(n) > 1})
        if dup:
            raise ValueError(f"wall names must differ: {', '.join(dup)} given twice")
        if self.field is not None:
            self.field.check()
        _vec(self.gravity, "gravity")
        _positive(self.duration, "duration")
        if self.timestep is not None:
            _positive(self.timestep, "timestep")
        if not 0 < self.dt_factor <= 1:
            raise ValueError(f"dt_factor must be in (0, 1] (of the stable step estimate), got {self.dt_factor!r}")
        _choice(self.dtcheck, ("error", "warn", "auto"), "dtcheck")
        _choice(self.atom_style, vf_fiber.ATOM_STYLES, "atom_style")
        if not 0 < self.strain_max < 1:
            raise ValueError(f"strain_max must be a rod strain in (0, 1), got {self.strain_max!r}")
        _positive(self.speed_max, "speed_max")
        for name in ("dump_interval", "thermo_interval"):
            if getattr(self, name) is not None:
                _positive(getattr(self, name), name)
        if not 0 < self.contact_restitution <= 1:
            raise ValueError(f"contact_restitution must be in (0, 1], got {self.contact_restitution!r}")
        if not self.contact_friction >= 0:
            raise ValueError(f"contact_friction must be >= 0, got {self.contact_friction!r}")
        if self.fiber_contact and sum(f.count for f in self.fibers) < 2:
            raise ValueError("fiber_contact (bead-bead contact between fibers) needs at least two fibers")
        if not (isinstance(self.name, str) and self.name.replace("-", "_").isidentifier()):
            raise ValueError(f"scene name must be a word (letters, digits, _ and -), got {self.name!r}")

    def build(self) -> dict:
        """Check the scene and make its parts: walls (metres), fibers, field grid. Raises a
        ValueError naming the fiber and bead that starts in a wall or outside the field."""
        self.check()
        base = pathlib.Path(self.base)
        walls = [w.triangles(base) * UNITS[w.units] for w in self.walls]      # metres
        # walls with the same contact keywords share a fix wall/mesh, whose start check sees them together
        shared: dict[str, list[int]] = {}
        for i, w in enumerate(self.walls):
            shared.setdefault(w.keywords(materials.COTTON), []).append(i)
        fix_walls = [(np.concatenate([walls[i] for i in idx]), np.repeat(idx, [len(walls[i]) for i in idx]))
                     for idx in shared.values()]
        fibers, mats, sets = [], [], []
        placed = _Clearance([t for t, _ in fix_walls], max(fs.material_of(self.materials).diameter
                                                           for fs in self.fibers))
        for k, fs in enumerate(self.fibers, start=1):
            mat = fs.material_of(self.materials)
            for f in fs.build(mat, placed if fs.layout == "random" else None):
                fibers.append(f)
                mats.append(mat)
                sets.append(k)
                if fs.layout != "random":      # random placements are recorded when accepted
                    placed.add(f.points)
        free = []       # per fiber: the beads the walls and the drag act on (not the held ones)
        for n, (f, fs) in enumerate(zip(fibers, sets), start=1):
            first, last = self.fibers[fs - 1].first_end, self.fibers[fs - 1].last_end
            used = sum(e.beads for e in (first, last) if e.hold != "free")
            if used > len(f.points):
                raise ValueError(f"fiber {n} (fiber set {fs}) has {len(f.points)} beads, its held ends {used}")
            lo = first.beads if first.hold != "free" else 0
            hi = len(f.points) - (last.beads if last.hold != "free" else 0)
            free.append(np.arange(lo, hi))
        for tris, owner in fix_walls:
            for n, (f, idx) in enumerate(zip(fibers, free), start=1):
                if not len(idx):
                    continue
                dist, behind, near = stl.wall_clearance(tris, f.points[idx])
                bad = np.flatnonzero(behind | (dist < 0.5 * f.diameter * (1 - 1e-9)))
                if len(bad):
                    j = int(bad[0])
                    b, name = int(idx[j]), self.walls[owner[near[j]]].name
                    why = "behind its triangles (inside the solid; normals point into the fluid)" if behind[j] \
                        else f"overlapping it (distance {dist[j]:.6g} m < bead radius {0.5 * f.diameter:.6g} m)"
                    raise ValueError(f"fiber {n} (fiber set {sets[n - 1]}) bead {b + 1} at {f.points[b].tolist()} "
                                     f"starts inside wall {name!r}: {why}")
        allpts = np.vstack([f.points for f in fibers])
        grid = None
        if self.field is not None:
            pts = [allpts] + [t.reshape(-1, 3) for t in walls]
            lo, hi = np.min([p.min(axis=0) for p in pts], axis=0), np.max([p.max(axis=0) for p in pts], axis=0)
            margin = 2 * (self.field.spacing or 2e-4)
            grid = self.field.grid(base, np.column_stack([lo - margin, hi + margin]).ravel())
            for n, (f, idx) in enumerate(zip(fibers, free), start=1):
                if not len(idx):
                    continue
                s = grid.sample(f.points[idx])
                out = np.flatnonzero(np.isnan(s["velocity"][:, 0]))
                solid = np.flatnonzero(s["mask"] < 0.5) if "mask" in s else np.array([], int)
                if len(out) or len(solid):
                    b = int(idx[out[0] if len(out) else solid[0]])
                    why = (f"outside the field grid {np.round(grid.bounds, 9).tolist()}" if len(out)
                           else "in a solid cell of the field's mask (mask < 0.5)")
                    raise ValueError(f"fiber {n} (fiber set {sets[n - 1]}) bead {b + 1} at {f.points[b].tolist()} "
                                     f"lies {why}")
        return {"walls": walls, "fibers": fibers, "materials": mats, "sets": sets, "grid": grid}

    def stable_step(self, fibers: Sequence[vf_fiber.Fiber], mats: Sequence[materials.Material]) -> float:
        """Estimate of fix beadrod's stable step for the stiffest fiber (as NozzleScene.stable_step)."""
        return min(STABLE_STEP_FACTOR * float(f.rod_lengths.min()) * math.sqrt(m.density / m.youngs)
                   for f, m in zip(fibers, mats))

    def dt(self, fibers, mats) -> float:
        return self.timestep if self.timestep else float(f"{self.dt_factor * self.stable_step(fibers, mats):.3g}")

    # ------------------------------------------------------------ writing
    def write(self, out: str | pathlib.Path, force: bool = False) -> "SceneFiles":
        """Check the scene, then write in.scene, fibers.data, field.vtk, walls/*.stl and general_scene.json
        into ``out`` (new or empty; ``force`` removes an older scene's files first)."""
        parts = self.build()
        fibers, mats, sets = parts["fibers"], parts["materials"], parts["sets"]
        mat_list = list(dict.fromkeys(mats))       # distinct materials, in order: atom types 1, 2, ...
        types = [mat_list.index(m) + 1 for m in mats]
        mat_names = []                             # a material's name from its first fiber set
        for m in mat_list:
            name = self.fibers[parts["sets"][mats.index(m)] - 1].material
            mat_names.append(name if name not in mat_names else f"{name}_{len(mat_names) + 1}")
        dt = self.dt(fibers, mats)
        nsteps = max(1, int(round(self.duration / dt)))
        every = lambda t, n: max(1, int(round(t / dt))) if t else max(1, nsteps // n)   # noqa: E731
        lay = plan(self, fibers, mat_list, mat_names, sets)        # the last check (output names)
        out = check_folder(out, force)                             # nothing is written before here
        if force:
            clear_outputs(out, OUTPUTS)
        out.mkdir(parents=True, exist_ok=True)
        data = vf_fiber.write_data(out / "fibers.data", fibers, atom_type=types, atom_types=len(mat_list),
                                   atom_style=self.atom_style)
        if self.walls:
            (out / "walls").mkdir(exist_ok=True)
            for w in self.walls:      # in the wall's units (the fix's units keyword)
                stl.write_stl(out / "walls" / f"{w.name}.stl", w.triangles(pathlib.Path(self.base)), name=w.name)
        if parts["grid"] is not None:
            parts["grid"].write_vtk(out / "field.vtk", title=f"vortexfiber scene {self.name}: field {self.field.type}")
        text = input_text(self, lay, fibers, mat_list, mat_names, dt, nsteps, every(self.dump_interval, 20),
                      every(self.thermo_interval, 20))
        inp = out / "in.scene"
        inp.write_text(text)
        meta = {
            "name": self.name,
            "atom_style": self.atom_style,
            "fibers": [{"set": s, "beads": len(f.points), "rods": f.n_rods, "length": f.length,
                        "first_id": lay["first_id"][n], "last_id": lay["first_id"][n] + len(f.points) - 1,
                        "held": lay["held"][n], "initial_points": f.points.tolist()}
                       for n, (f, s) in enumerate(zip(fibers, sets))],
            "materials": {n: asdict(m) for n, m in zip(mat_names, mat_list)},
            "run": {"dt": dt, "nsteps": nsteps, "stable_step_estimate": self.stable_step(fibers, mats)},
            "outputs": {label: {"ref": ref, "fix": fid, "style": style, "name": name, "wall": wall, "n_walls": nw}
                        for label, ref, fid, style, name, wall, nw in lay["outputs"]},
            "walls": [w.name for w in self.walls],
            "field": None if parts["grid"] is None else {"type": self.field.type,
                                                         "bounds": parts["grid"].bounds.tolist(),
                                                         "shape": list(parts["grid"].shape)},
        }
        (out / "general_scene.json").write_text(json.dumps(meta, indent=1) + "\n")
        return SceneFiles(out, inp, data, out / "general_scene.json")

    def run(self, out: str | pathlib.Path | None = None, nsteps: int | None = None, nprocs: int = 1,
            force: bool = False, screen: bool = False, progress=None, engine: str = "pypi") -> dict:
        """Write the scene into ``out`` (default ``<name>-run``) and run it: in this process on 1 rank, with
        ``run.run_script`` under mpirun on several. Returns the final bead positions and
        velocities (by atom ID), the step and the named outputs' last values. ``progress``: see
        :mod:`vortexfiber.progress`."""
        return self.write(out or f"{self.name}-run", force).run(nsteps=nsteps, nprocs=nprocs, screen=screen,
                                                                progress=progress, engine=engine)


@dataclass
class SceneFiles:
    """A written general scene."""

    folder: pathlib.Path
    input: pathlib.Path
    data: pathlib.Path
    meta: pathlib.Path

    def info(self) -> dict:
        return json.loads(self.meta.read_text())

    def run(self, nsteps: int | None = None, nprocs: int = 1, screen: bool = False, progress=None,
            engine: str = "pypi") -> dict:
        """Run the scene (1 rank: in this process; more: ``lmp`` under mpirun; ``engine="debian"``:
        ``vortexfiber-lmp``, for a scene written with ``atom_style="hybrid bond sphere"``,
        docs/engines.md). ``progress``: the progress line while it runs (:mod:`vortexfiber.progress`;
        default: on a terminal)."""
        from . import progress as vf_progress, run as vf_run

        info = self.info()
        if engine not in vf_run.ENGINES:
            raise ValueError(f"engine must be one of {', '.join(vf_run.ENGINES)}, got {engine!r}")
        if engine == "liggghts":
            raise ValueError("general scenes are written for LAMMPS and do not run on LIGGGHTS: LIGGGHTS runs its own "
                             "input scripts (input_scripts/liggghts/) and the nozzle scene (scene --engine liggghts; docs/engines.md)")
        if engine == "debian" and info.get("atom_style", "bpm/sphere") == "bpm/sphere":
            raise ValueError(f"{self.input}: the scene's beads are atom_style bpm/sphere, which Debian's LAMMPS "
                             f"does not have: write the scene with atom_style = 'hybrid bond sphere'")
        var = {} if nsteps is None else {"nsteps": int(nsteps)}
        display = vf_progress.for_run(False if screen else progress,
                                      info["run"]["nsteps"] if nsteps is None else nsteps, info["run"]["dt"],
                                      info["name"])
        values: dict[str, float] = {}
        if nprocs == 1 and engine == "pypi":
            cwd = os.getcwd()
            os.chdir(self.folder)       # the input names its files relative to its folder
            lmp = vf_run.lammps_with_plugin(screen=screen, log="log.lammps", extra_args=("-nonbuf",) if display else ())
            try:
                for k, v in var.items():
                    lmp.command(f"variable {k} index {v}")
                with vf_progress.following("log.lammps", display):
                    lmp.file("in.scene")
                step = int(lmp.get_thermo("step"))
                for label, o in info["outputs"].items():
                    values[label] = outputs.extract(lmp, o["fix"], o["style"], o["name"], o["wall"], o["n_walls"])
            finally:
                lmp.close()
                os.chdir(cwd)
        else:
            from .analysis import thermo_table

            vf_run.run_script(self.input, var, nprocs=nprocs, cwd=self.folder, progress=display, engine=engine)
            table = thermo_table(self.folder / "log.lammps")
            step = int(table["Step"][-1])
            values = {label: float(table[o["ref"]][-1]) for label, o in info["outputs"].items()}
        ids, x, v = _read_final(self.folder / "final.dump")
        return {"ids": ids, "x": x, "v": v, "step": step, "outputs": values, "info": info}


def _read_final(path: pathlib.Path) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    lines = path.read_text().splitlines()
    k = next(i for i, ln in enumerate(lines) if ln.startswith("ITEM: ATOMS"))
    cols = lines[k].split()[2:]
    a = np.array([[float(t) for t in ln.split()] for ln in lines[k + 1:] if ln.strip()])
    c = {n: i for i, n in enumerate(cols)}
    return (a[:, c["id"]].astype(int), a[:, [c["x"], c["y"], c["z"]]], a[:, [c["vx"], c["vy"], c["vz"]]])
