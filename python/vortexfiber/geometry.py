"""Parametric vortex-spinning nozzle (seed section 2.4, Fig. 7-8 and 17, Table 3).

The fluid domain is built as a solid with the Manifold library (``manifold3d``): an
axisymmetric body revolved from its (r, y) profile (fiber inlet channel, twist chamber of
diameter D, vortex tube with a conical cavity of taper angle theta, the annular vortex tube
outlet, the hollow spindle's conical tip and its bore down to the yarn outlet), united with four
tangential jet orifices and minus the guide needle. Manifold's booleans give an exactly closed,
consistently oriented (2-manifold) triangle surface, which is why it was chosen over a CAD
kernel (gmsh/OpenCASCADE needs a large native library) or trimesh's own booleans (which call
out to such a backend). Lengths are in mm (CAD convention; ``fix wall/mesh ... units mm``).

Axis convention of the seed: the nozzle axis is y, the yarn is drawn towards -y. y = 0 is the
plane of the jet orifice outlets; the spindle tip face is at y = -H.

Patches: ``inlet`` (fiber inlet), ``jet_inlet`` (the four orifice entries, 0.5 MPa total
pressure in the seed), ``vortex_outlet`` (annulus around the spindle), ``yarn_outlet`` (end
of the spindle bore), ``spindle`` and ``housing`` walls. All normals point into the fluid.
"""
from __future__ import annotations

import json
import math
import pathlib
from dataclasses import asdict, dataclass, replace

import numpy as np

from .stl import normals, write_stl

# seed Table 3: H (mm), D (mm), theta (degrees)
CONDITIONS: dict[str, tuple[float, float, float]] = {
    "A": (0.65, 6.00, 55.0),
    "B": (1.05, 6.00, 55.0),
    "C": (1.45, 6.00, 55.0),
    "D": (1.05, 5.50, 55.0),
    "E": (1.05, 6.80, 55.0),
    "F": (1.05, 6.00, 60.0),
    "G": (1.05, 6.00, 50.0),
}


@dataclass(frozen=True)
class Nozzle:
    """Nozzle dimensions in mm and degrees. H, D, theta are the seed's (Table 3, condition B by
    default); the others are not given in the seed and take values typical of commercial
    vortex-spinning nozzles (documented in docs/geometry.md)."""

    H: float = 1.05              # jet orifice outlet plane to spindle tip face
    D: float = 6.0               # twist chamber diameter
    theta: float = 55.0          # taper (full) angle of the vortex tube's conical cavity
    inlet_diameter: float = 1.6  # fiber inlet channel
    inlet_length: float = 4.0
    chamber_top: float = 1.0     # twist chamber roof above the jet orifice plane
    needle_diameter: float = 0.4     # guide needle, on the inlet channel wall
    needle_length: float = 2.5       # from its root in the channel
    needle_protrusion: float = 0.6   # below the twist chamber roof
    jet_diameter: float = 0.4    # four tangential jet orifices
    jet_length: float = 3.0
    jet_inclination: float = 20.0    # downwards from the horizontal plane, towards the spindle
    n_jets: int = 4
    cone_start: float = 0.5      # below the spindle tip, where the conical cavity begins
    cone_length: float = 3.0
    outlet_length: float = 2.5   # cylindrical vortex tube outlet below the cone
    bore_diameter: float = 1.1   # hollow spindle bore
    tip_diameter: float = 1.5    # spindle tip face outer diameter
    spindle_half_angle: float = 20.0  # half-angle of the spindle's conical tip
    spindle_diameter: float = 4.0
    yarn_outlet_length: float = 3.0   # bore length below the vortex tube outlet plane
    segments: int = 72           # facets around the axis
    jet_segments: int = 16

    # ---------------------------------------------------------------- derived sizes
    @property
    def y_inlet(self) -> float:
        return self.chamber_top + self.inlet_length

    @property
    def y_cone0(self) -> float:
        return -self.H - self.cone_start

    @property
    def y_cone1(self) -> float:
        return self.y_cone0 - self.cone_length

    @property
    def r_outlet(self) -> float:
        return self.D / 2 + self.cone_length * math.tan(math.radians(self.theta / 2))

    @property
    def y_bottom(self) -> float:
        return self.y_cone1 - self.outlet_length

    @property
    def y_spindle_base(self) -> float:
        t = math.tan(math.radians(self.spindle_half_angle))
        return -self.H - (self.spindle_diameter - self.tip_diameter) / 2 / t

    @property
    def y_yarn(self) -> float:
        return self.y_bottom - self.yarn_outlet_length

    def spindle_radius(self, y: float) -> float:
        """Outer radius of the spindle at height y (0 above its tip)."""
        if y > -self.H:
            return 0.0
        if y < self.y_spindle_base:
            return self.spindle_diameter / 2
        t = math.tan(math.radians(self.spindle_half_angle))
        return self.tip_diameter / 2 + (-self.H - y) * t

    def validate(self) -> None:
        def need(cond: bool, msg: str) -> None:
            if not cond:
                raise ValueError(f"nozzle geometry: {msg}")
        for name in ("H", "D", "theta", "inlet_diameter", "jet_diameter", "bore_diameter",
                     "tip_diameter", "spindle_diameter"):
            need(getattr(self, name) > 0, f"{name} must be > 0, got {getattr(self, name)}")
        need(0 < self.theta < 180, f"theta must be in (0, 180) degrees, got {self.theta}")
        need(self.inlet_diameter < self.D, f"inlet_diameter {self.inlet_diameter} must be < D {self.D}")
        need(self.bore_diameter < self.tip_diameter < self.spindle_diameter,
             "need bore_diameter < tip_diameter < spindle_diameter")
        need(self.tip_diameter < self.D, f"spindle tip diameter {self.tip_diameter} must be < D {self.D}")
        need(self.y_spindle_base > self.y_bottom,
             "the spindle cone must end above the vortex tube outlet (shorten it or lengthen the tube)")
        need(self.spindle_radius(self.y_cone0) < self.D / 2 - 0.1,
             "the spindle must stay clear of the twist chamber wall")
        need(self.jet_diameter < self.D / 2, "jet_diameter too large for D")
        need(self.H > self.jet_diameter / 2 * math.cos(math.radians(self.jet_inclination)),
             f"H = {self.H} mm puts the spindle tip inside the jet orifices")

    # ---------------------------------------------------------------- the solid
    def profile(self) -> list[tuple[float, float]]:
        """Counter-clockwise (r, y) outline of the axisymmetric part of the fluid domain."""
        return [
            (0.0, self.y_yarn),
            (self.bore_diameter / 2, self.y_yarn),
            (self.bore_diameter / 2, -self.H),
            (self.tip_diameter / 2, -self.H),
            (self.spindle_diameter / 2, self.y_spindle_base),
            (self.spindle_diameter / 2, self.y_bottom),
            (self.r_outlet, self.y_bottom),
            (self.r_outlet, self.y_cone1),
            (self.D / 2, self.y_cone0),
            (self.D / 2, self.chamber_top),
            (self.inlet_diameter / 2, self.chamber_top),
            (self.inlet_diameter / 2, self.y_inlet),
            (0.0, self.y_inlet),
        ]

    def jets(self) -> list[tuple[np.ndarray, np.ndarray]]:
        """(entry centre, unit flow direction) of each tangential jet orifice."""
        out = []
        a = math.radians(self.jet_inclination)
        rq = self.D / 2 - self.jet_diameter / 2
        for k in range(self.n_jets):
            phi = 2 * math.pi * k / self.n_jets
            q = np.array([rq * math.cos(phi), 0.0, rq * math.sin(phi)])
            t = np.array([-math.sin(phi), 0.0, math.cos(phi)])
            d = math.cos(a) * t + math.sin(a) * np.array([0.0, -1.0, 0.0])
            out.append((q - self.jet_length * d, d))
        return out

    def solid(self):
        """The fluid domain as a ``manifold3d.Manifold`` (axis y, mm)."""
        import manifold3d as mf

        self.validate()
        body = mf.CrossSection([self.profile()]).revolve(self.segments)
        body = body.rotate((-90.0, 0.0, 0.0))    # revolve axis z -> nozzle axis y
        for entry, d in self.jets():
            e3 = d
            e1 = np.cross(e3, [0.0, 1.0, 0.0])
            e1 /= np.linalg.norm(e1)
            e2 = np.cross(e3, e1)
            m = np.column_stack([e1, e2, e3, entry])
            cyl = mf.Manifold.cylinder(self.jet_length + 0.3, self.jet_diameter / 2, self.jet_diameter / 2,
                                       self.jet_segments)
            body = body + cyl.transform(m)
        # guide needle along y on the inlet channel wall, with a conical tip
        rn = self.needle_diameter / 2
        y_tip = self.chamber_top - self.needle_protrusion
        shaft = mf.Manifold.cylinder(self.needle_length - 0.3, rn, rn, self.jet_segments)
        tip = mf.Manifold.cylinder(0.3, 0.02, rn, self.jet_segments).translate((0.0, 0.0, -0.3))
        needle = (shaft + tip).rotate((-90.0, 0.0, 0.0)).translate((self.inlet_diameter / 2, y_tip + 0.3, 0.0))
        body = body - needle
        return body

    # ---------------------------------------------------------------- surfaces
    def surfaces(self) -> dict[str, np.ndarray]:
        """Triangles (n, 3, 3) of each patch, normals into the fluid."""
        mesh = self.solid().to_mesh()
        v = np.asarray(mesh.vert_properties, float)[:, :3]
        f = np.asarray(mesh.tri_verts, int)
        tris = v[f][:, ::-1]          # Manifold's normals point out of the fluid: flip them
        n = normals(tris)
        c = tris.mean(axis=1)
        r = np.hypot(c[:, 0], c[:, 2])
        tol = 1e-4  # mm; Manifold works in single precision
        label = np.full(len(tris), "housing", dtype=object)
        flat = np.abs(np.abs(n[:, 1]) - 1.0) < 1e-6
        label[flat & (np.abs(c[:, 1] - self.y_inlet) < tol)] = "inlet"
        label[flat & (np.abs(c[:, 1] - self.y_bottom) < tol) & (r > self.spindle_diameter / 2 - tol)] = "vortex_outlet"
        label[flat & (np.abs(c[:, 1] - self.y_yarn) < tol)] = "yarn_outlet"
        for entry, d in self.jets():
            on = (np.abs((c - entry) @ d) < tol) & (np.abs(n @ d - 1.0) < 1e-6)
            label[on] = "jet_inlet"
        rs = np.array([self.spindle_radius(y) for y in c[:, 1]])
        spindle = (label == "housing") & (c[:, 1] < -self.H + tol) & (r < rs + tol)
        label[spindle] = "spindle"
        return {name: tris[label == name] for name in
                ("housing", "spindle", "inlet", "jet_inlet", "vortex_outlet", "yarn_outlet")}

    def write(self, folder: str | pathlib.Path) -> dict[str, pathlib.Path]:
        """Write fluid.stl (closed), the walls spindle.stl and housing.stl, and nozzle.json."""
        folder = pathlib.Path(folder)
        folder.mkdir(parents=True, exist_ok=True)
        s = self.surfaces()
        paths = {
            "fluid": write_stl(folder / "fluid.stl", np.concatenate(list(s.values())), name="fluid"),
            "spindle": write_stl(folder / "spindle.stl", s["spindle"], name="spindle"),
            "housing": write_stl(folder / "housing.stl", s["housing"], name="housing"),
        }
        meta = {"units": "mm", "parameters": asdict(self),
                "triangles": {k: int(len(t)) for k, t in s.items()}}
        (folder / "nozzle.json").write_text(json.dumps(meta, indent=1) + "\n")
        paths["json"] = folder / "nozzle.json"
        return paths


def condition(name: str, **overrides) -> Nozzle:
    """The nozzle of one of the seed's conditions A-G (Table 3)."""
    if name not in CONDITIONS:
        raise ValueError(f"unknown nozzle condition {name!r}: choose one of {', '.join(CONDITIONS)}")
    H, D, theta = CONDITIONS[name]
    return replace(Nozzle(H=H, D=D, theta=theta), **overrides)


def write_meshes(folder: str | pathlib.Path = "meshes") -> list[pathlib.Path]:
    """Regenerate meshes/<condition>/ for conditions A-G."""
    folder = pathlib.Path(folder)
    out = []
    for name in CONDITIONS:
        out += list(condition(name).write(folder / name).values())
    return out


def plate(half: float = 1.0e-3, n: int = 4, z: float = 0.0) -> np.ndarray:
    """Triangles (2 n^2, 3, 3) of the square |x|, |y| <= half in the plane z, normal +z."""
    g = np.linspace(-half, half, n + 1)
    tris = []
    for i in range(n):
        for j in range(n):
            a, b, c, d = ([g[i], g[j], z], [g[i + 1], g[j], z], [g[i + 1], g[j + 1], z], [g[i], g[j + 1], z])
            tris += [[a, b, c], [a, c, d]]
    return np.array(tris, float)


def write_plate(path: str | pathlib.Path, half: float = 1.0e-3, n: int = 4) -> pathlib.Path:
    """A square plate z = 0 (metres), normal +z, 2 n^2 triangles: for input_scripts/in.bead_plate
    and in.fiber_plate."""
    return write_stl(path, plate(half, n), name="plate")


def can(radius: float = 3.0e-3, length: float = 2.0e-3, nseg: int = 48) -> np.ndarray:
    """Triangles (4 nseg, 3, 3) of a closed cylinder about the z axis, |z| <= length / 2, faceted
    with ``nseg`` sides (vertices on the circle of ``radius``) and flat ends, normals pointing
    into it: a container with the fluid inside (for ``fix wall/mesh``)."""
    if not (radius > 0 and length > 0 and isinstance(nseg, int) and nseg >= 3):
        raise ValueError(f"can needs radius > 0, length > 0 and nseg >= 3, got {radius!r}, {length!r}, {nseg!r}")
    a = 2 * np.pi * np.arange(nseg) / nseg
    ring = np.column_stack([radius * np.cos(a), radius * np.sin(a)])
    lo, hi = -0.5 * length, 0.5 * length
    tris = []
    for k in range(nseg):
        (x0, y0), (x1, y1) = ring[k], ring[(k + 1) % nseg]
        A, B, C, D = [x0, y0, lo], [x1, y1, lo], [x1, y1, hi], [x0, y0, hi]
        tris += [[A, C, B], [A, D, C], [[0.0, 0.0, lo], A, B], [[0.0, 0.0, hi], C, D]]
    return np.array(tris, float)


def write_can(path: str | pathlib.Path, radius: float = 3.0e-3, length: float = 2.0e-3,
              nseg: int = 48) -> pathlib.Path:
    """The closed cylinder of :func:`can` (metres): for input_scripts/in.fiber_rotating_cylinder."""
    return write_stl(path, can(radius, length, nseg), name="can")


def box_inside(bounds) -> np.ndarray:
    """Triangles (12, 3, 3) of the six faces of the box (xlo, xhi, ylo, yhi, zlo, zhi), normals
    pointing into the box: a closed container with the fluid inside (for ``fix wall/mesh``)."""
    b = np.asarray(bounds, float).reshape(3, 2)
    if not np.all(b[:, 1] > b[:, 0]):
        raise ValueError(f"box bounds must be (xlo, xhi, ylo, yhi, zlo, zhi) with lo < hi, got {list(bounds)}")
    tris = []
    for d in range(3):
        u, v = (d + 1) % 3, (d + 2) % 3
        for side, inward in ((0, 1.0), (1, -1.0)):
            corners = []
            for cu, cv in ((0, 0), (1, 0), (1, 1), (0, 1)):
                p = np.empty(3)
                p[d], p[u], p[v] = b[d, side], b[u, cu], b[v, cv]
                corners.append(p)
            a, bb, c, e = corners
            pair = [[a, bb, c], [a, c, e]]
            if np.cross(bb - a, c - a)[d] * inward < 0:     # turn both so the normal points inwards
                pair = [[a, c, bb], [a, e, c]]
            tris += pair
    return np.array(tris, float)
