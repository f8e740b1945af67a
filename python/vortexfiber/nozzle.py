"""The nozzle scene of the seed (sections 2.4 and 3.2; docs/nozzle_scene.md): its parameters
(:class:`NozzleScene`, the speed/accuracy :data:`PRESETS`), the fiber's initial shape
(:func:`initial_fiber`, :func:`perturb_shape`) and the surrogate flow placed in the frame of the
walls (:func:`fluid_mask`, :func:`nozzle_field`).

A 10.5 mm x 20 um cotton fiber in a vortex-spinning nozzle of one of the seed's conditions A-G
(Table 3): its tail 0.5 mm inside the fiber inlet channel, its head 1.5 mm inside the hollow
spindle, the head drawn with the yarn at a constant 6.5 m/s along -y, in the steady gas flow of
the nozzle, with gravity and the nozzle walls. :func:`vortexfiber.scene.write` writes it as
files for LAMMPS, :func:`vortexfiber.scene.run` runs them.

Frame (that of :mod:`vortexfiber.geometry`, in metres here): nozzle axis y, yarn drawn to -y,
y = 0 at the jet orifice outlets, spindle tip face at y = -H.
"""
from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field, replace

import numpy as np

from . import _styles
from . import fiber as vf_fiber
from . import geometry
from .field import AIR_DENSITY, AIR_VISCOSITY, NozzleSurrogate, from_function
from .field.grid import Grid
from .lmp_input import ENGINES, SPEED_LIMIT, STABLE_STEP_FACTOR, STRAIN_LIMIT, nozzle_input
from .materials import COTTON

MM = 1e-3

# Speed/accuracy presets (--preset; measured on condition B's CFD field, 8 realisations each:
# docs/performance.md, "The speed/accuracy trade"): scene parameters that override the defaults.
# fast: 52 rods, 0.38x the LAMMPS time; its first amplitude is 0.28 mm (23 %) smaller, about 3
# ensemble standard deviations, so it is for quick looks, not results. accurate: 210 rods,
# 3.9x the time; the first amplitude moves by +1.6 sd from the default's 105 rods. (Halving the
# time step moves no observable by more than 0.9 sd: the default step is converged.)
PRESETS = {"default": {}, "fast": {"rod_length": 2e-4}, "accurate": {"rod_length": 5e-5}}


# ------------------------------------------------------------------------------ fluid domain
def fluid_mask(nozzle: geometry.Nozzle, points: np.ndarray) -> np.ndarray:
    """1 where the points (..., 3), in metres, lie in the nozzle's fluid, else 0.

    The fluid is the axisymmetric body of :meth:`geometry.Nozzle.profile` (fiber inlet channel,
    twist chamber, conical cavity of the vortex tube, annulus round the hollow spindle, spindle
    bore) minus the guide needle (shaft and conical tip). The four jet orifices, 0.4 mm channels
    entering through the chamber wall, are left out of the field: a bead that reaches one sees
    still gas (``outside still``)."""
    p = np.asarray(points, float) / MM
    r = np.hypot(p[..., 0], p[..., 2])
    y = p[..., 1]
    poly = np.asarray(nozzle.profile(), float)
    inside = np.zeros(r.shape, bool)
    for (r1, y1), (r2, y2) in zip(poly, np.roll(poly, -1, axis=0)):   # even-odd ray casting in r
        if y1 == y2:
            continue
        crosses = (y1 > y) != (y2 > y)
        with np.errstate(invalid="ignore", divide="ignore"):
            rc = r1 + (y - y1) * (r2 - r1) / (y2 - y1)
        inside ^= crosses & (r < rc)
    # the guide needle of geometry.Nozzle.solid: a shaft of radius rn on the channel wall from
    # 0.3 mm above its tip to needle_length above it, and a conical tip (radius 0.02 -> rn)
    rn = nozzle.needle_diameter / 2
    y_tip = nozzle.chamber_top - nozzle.needle_protrusion
    r_needle = np.where(y < y_tip + 0.3, 0.02 + (rn - 0.02) * (y - y_tip) / 0.3, rn)
    needle = ((np.hypot(p[..., 0] - nozzle.inlet_diameter / 2, p[..., 2]) < r_needle)
              & (y >= y_tip) & (y <= y_tip + nozzle.needle_length))
    return (inside & ~needle).astype(float)


@dataclass(frozen=True)
class _OpenSurrogate(NozzleSurrogate):
    """The surrogate's formulas everywhere (the scene masks them with the real fluid domain)."""

    def inside(self, p: np.ndarray) -> np.ndarray:
        return np.ones(p.shape[:-1])


def swirl_sense(nozzle: geometry.Nozzle) -> float:
    """+1 if the jets of the walls swirl the gas right-handed about +y, -1 if about -y."""
    entry, d = nozzle.jets()[0]
    return float(np.sign(np.cross(entry, d)[1]))


def surrogate_for(nozzle: geometry.Nozzle, **params) -> NozzleSurrogate:
    """The surrogate's parameters for this nozzle: chamber diameter D, jets H above the spindle
    inlet, bore radius, and the swirl turned the way the walls' jets turn it."""
    base = dict(chamber_diameter=nozzle.D * MM, jet_height=nozzle.H * MM,
                bore_radius=nozzle.bore_diameter / 2 * MM)
    base.update(params)
    s = _OpenSurrogate(**base)
    return replace(s, swirl_speed=swirl_sense(nozzle) * abs(s.swirl_speed))


def nozzle_field(nozzle: geometry.Nozzle, spacing: float = 2e-4, **params) -> Grid:
    """The surrogate nozzle flow (NOT CFD; docs/field.md) on a grid in the frame of the walls.

    :class:`NozzleSurrogate` is written with the spindle inlet at y = 0; here it is moved to the
    spindle tip face (y = -H), given the nozzle's D, H and bore, swirled in the sense of the
    walls' tangential jets, and masked with :func:`fluid_mask` (zero velocity in the walls), so
    the field and the walls describe the same nozzle. The surrogate has no taper angle: theta
    enters through the mask (the conical cavity); there the surrogate's wall-jet suction, built
    for the cylinder of diameter D, is zero and the swirl carries on. The grid covers the whole
    fluid domain, with the axis on grid points."""
    s = surrogate_for(nozzle, **params)
    shift = np.array([0.0, nozzle.H * MM, 0.0])

    def velocity(p: np.ndarray) -> np.ndarray:
        return s(p + shift)

    h = float(spacing)
    rx = math.ceil((max(nozzle.r_outlet, nozzle.D / 2) * MM + 2 * h) / h) * h
    ylo = math.floor((nozzle.y_yarn * MM - 2 * h) / h) * h
    yhi = math.ceil((nozzle.y_inlet * MM + 2 * h) / h) * h
    bounds = (-rx, rx, ylo, yhi, -rx, rx)
    grid = from_function(velocity, bounds, h, AIR_DENSITY, AIR_VISCOSITY, lambda p: fluid_mask(nozzle, p))
    grid.meta.update({"surrogate": asdict(s), "frame_shift_y": -nozzle.H * MM})
    return grid


# ------------------------------------------------------------------------------ the fiber
def initial_fiber(nozzle: geometry.Nozzle, length: float = 10.5e-3, rod_length: float = 1e-4,
                  tail_depth: float = 0.5e-3, head_depth: float = 1.5e-3, azimuth: float = 225.0,
                  diameter: float = COTTON.diameter, density: float = COTTON.density,
                  wall_clearance: float = 0.4e-3) -> vf_fiber.Fiber:
    """The seed's fiber at t = 0 (section 2.4): head ``head_depth`` below the spindle tip face on
    the axis, tail ``tail_depth`` below the top of the fiber inlet channel on the axis.

    The straight distance between them (7.05 mm for condition B) is shorter than the fiber, so
    the fiber runs straight down the inlet channel to the twist chamber roof, bows out into the
    chamber in the half-plane at ``azimuth`` degrees (between two jet orifices, away from the
    guide needle) and runs straight down the spindle bore. The bow's distance from the axis is
    rho(u) = A f(u), u in [0, 1] from the spindle tip face to the roof, with f = sin^2(pi u)
    (smooth, vertical at both ends); A is chosen so the chain of equal rods is ``length`` long.
    Where that A would come closer than ``wall_clearance`` to the chamber wall (short H, small D),
    A stays there and f gets a plateau (sin^2 rises over u < w and falls over u > 1 - w, with w
    chosen for the length). Beads go from the head (bead 1) to the tail (the free end)."""
    y_head = (-nozzle.H) * MM - head_depth
    y_face = -nozzle.H * MM
    y_roof = nozzle.chamber_top * MM
    y_tail = nozzle.y_inlet * MM - tail_depth
    if not y_tail > y_roof:
        raise ValueError(f"tail_depth {tail_depth} m puts the tail below the twist chamber roof")
    bow = length - (y_face - y_head) - (y_tail - y_roof)
    span = y_roof - y_face
    if bow <= span:
        raise ValueError(f"a {length} m fiber is too short to reach from {head_depth} m inside the spindle "
                         f"to {tail_depth} m inside the inlet")
    u = np.linspace(0.0, 1.0, 4001)
    e = np.array([math.cos(math.radians(azimuth)), 0.0, math.sin(math.radians(azimuth))])
    n_rods = max(1, round(length / rod_length))
    a_max = nozzle.D / 2 * MM - wall_clearance

    def chain(a: float, w: float) -> vf_fiber.Fiber:
        f = np.ones_like(u)
        f[u < w] = np.sin(0.5 * np.pi * u[u < w] / w) ** 2
        f[u > 1 - w] = np.sin(0.5 * np.pi * (1 - u[u > 1 - w]) / w) ** 2
        rho = np.concatenate([[0.0], a * f, [0.0]])
        ys = np.concatenate([[y_head], y_face + span * u, [y_tail]])
        pts = rho[:, None] * e + ys[:, None] * np.array([0.0, 1.0, 0.0])
        return vf_fiber.polyline(pts, n_rods=n_rods, diameter=diameter, density=density)

    def bisect(fn, lo: float, hi: float) -> float:   # fn(lo) < length <= fn(hi), fn monotonic
        for _ in range(60):
            mid = 0.5 * (lo + hi)
            lo, hi = (mid, hi) if fn(mid) < length else (lo, mid)
        return 0.5 * (lo + hi)

    if chain(a_max, 0.5).length >= length:          # the sin^2 bow fits
        return chain(bisect(lambda a: chain(a, 0.5).length, 0.0, a_max), 0.5)
    w_min = 0.05
    if chain(a_max, w_min).length < length:
        raise ValueError(f"a {length * 1e3:.2f} mm fiber does not fit between the spindle, the inlet and "
                         f"the twist chamber wall of this nozzle (D = {nozzle.D} mm, H = {nozzle.H} mm)")
    # a narrower rise (smaller w) makes a longer chain: bisect on -w
    return chain(a_max, -bisect(lambda mw: chain(a_max, -mw).length, -0.5, -w_min))


def perturb_shape(points: np.ndarray, amplitude: float, seed: int, first: int = 0) -> np.ndarray:
    """The bead positions with beads ``first``.. (0-based) moved by ``amplitude`` (m) each, in a
    direction drawn uniformly in the plane normal to the fiber's local tangent (the chord of the
    neighbouring beads) by ``numpy.random.default_rng(seed)``; the beads before ``first`` (the
    head held by the yarn) stay."""
    p = np.array(points, float)
    rng = np.random.default_rng(seed)
    tang = np.gradient(p, axis=0)
    tang /= np.linalg.norm(tang, axis=1, keepdims=True)
    helper = np.where(np.abs(tang[:, [0]]) < 0.9, [[1.0, 0.0, 0.0]], [[0.0, 1.0, 0.0]])
    n1 = np.cross(tang, helper)
    n1 /= np.linalg.norm(n1, axis=1, keepdims=True)
    n2 = np.cross(tang, n1)
    ang = rng.uniform(0.0, 2 * np.pi, len(p))
    d = amplitude * (np.cos(ang)[:, None] * n1 + np.sin(ang)[:, None] * n2)
    d[:first] = 0.0
    return p + d


# ------------------------------------------------------------------------------ the scene
@dataclass
class NozzleScene:
    """Parameters of the nozzle scene (SI units; defaults: the seed's, condition B)."""

    condition: str = "B"
    nozzle: geometry.Nozzle | None = None     # default: geometry.condition(condition)
    fiber_length: float = 10.5e-3             # seed section 2.4
    fiber_diameter: float = COTTON.diameter
    fiber_density: float = COTTON.density
    rod_length: float = 1e-4                  # seed section 3.1.2
    youngs: float = COTTON.youngs             # Table 1
    poisson: float = COTTON.poisson
    tail_depth: float = 0.5e-3                # tail below the top of the fiber inlet
    head_depth: float = 1.5e-3                # head below the spindle tip face
    held_length: float | None = None          # head part drawn with the yarn (default: head_depth)
    draw_speed: float = 6.5                   # m/s along -y
    bow_azimuth: float = 225.0                # degrees, plane of the initial bow
    gravity: float = 9.81
    drag: str = "paper"                       # fix cfd/drag law: the seed's, for Re_p ~ 20
    torque: str = "lukerchenko"
    friction: float = 0.3
    wall_model: str = "impulse"
    duration: float = 1.5e-3                  # simulated time (s)
    timestep: float | None = None             # default: 0.8 x the fix's stable step
    dtcheck: str = "error"
    strain_max: float = STRAIN_LIMIT           # rod strain that stops the run as unstable
    dump_interval: float = 2e-6               # s between dump frames
    thermo_interval: float = 2e-5
    field_spacing: float = 2e-4
    field_file: str | None = None             # an existing grid instead of the surrogate
    field_source: str = "surrogate"           # "surrogate" (not CFD), "cfd" (vortexfiber.cfd) or a file
    cfd_dir: str | None = None                # where field "cfd" is computed if not shipped
    surrogate: dict = field(default_factory=dict)   # NozzleSurrogate parameter overrides
    # ensembles (docs/observables.md): a random transverse displacement of every free bead, of this
    # length (m) in a random direction normal to the fiber, drawn with shape_seed; 0 = none
    shape_noise: float = 0.0
    shape_seed: int = 0
    # extra keywords appended to the fix cfd/drag line (e.g. a stochastic dispersion model's)
    drag_extra: str = ""
    # the beads' atom style (vortexfiber.fiber.ATOM_STYLES): "hybrid bond sphere" for LAMMPS builds
    # without the BPM package (Debian's; docs/engines.md); default bpm/sphere, on LIGGGHTS hybrid
    atom_style: str | None = None
    # the input's dialect: "lammps" (PyPI and Debian LAMMPS) or "liggghts" (LIGGGHTS 3.8.0,
    # vortexfiber-liggghts; its beads are hybrid: the data file of "hybrid bond sphere")
    engine: str = "lammps"

    def __post_init__(self) -> None:
        if self.nozzle is None:
            self.nozzle = geometry.condition(self.condition)
        _styles.check("drag", self.drag, "drag law")
        _styles.check("torque", self.torque, "torque law")
        _styles.check("wall_model", self.wall_model, "wall_model")
        for name in ("fiber_length", "rod_length", "draw_speed", "duration", "dump_interval", "field_spacing"):
            if not getattr(self, name) > 0:
                raise ValueError(f"{name} must be > 0, got {getattr(self, name)}")
        if not (0 < self.strain_max < 1):
            raise ValueError(f"strain_max must be a rod strain in (0, 1), got {self.strain_max}")
        if not (self.shape_noise >= 0 and math.isfinite(self.shape_noise)):
            raise ValueError(f"shape_noise must be a finite length >= 0 (m), got {self.shape_noise}")
        if not self.shape_noise < 0.1 * self.rod_length:
            raise ValueError(f"shape_noise {self.shape_noise} m is not a small perturbation: keep it below a tenth "
                             f"of the rod length ({0.1 * self.rod_length:g} m)")
        if self.engine not in ENGINES:
            raise ValueError(f"engine must be one of {', '.join(ENGINES)}, got {self.engine!r}")
        if self.atom_style is None:
            self.atom_style = "hybrid bond sphere" if self.engine == "liggghts" else "bpm/sphere"
        if self.engine == "liggghts" and self.atom_style != "hybrid bond sphere":
            raise ValueError(f"atom_style {self.atom_style!r}: LIGGGHTS has no bpm/sphere; a scene for engine "
                             f"'liggghts' has atom_style 'hybrid bond sphere' (the default there)")
        if self.atom_style not in vf_fiber.ATOM_STYLES:
            raise ValueError(f"atom_style must be one of {', '.join(vf_fiber.ATOM_STYLES)}, got {self.atom_style!r}")
        if not isinstance(self.drag_extra, str) or "\n" in self.drag_extra or "&" in self.drag_extra:
            raise ValueError(f"drag_extra must be keywords on one line, got {self.drag_extra!r}")

    # derived numbers
    @property
    def stable_step(self) -> float:
        """Estimate of fix beadrod's largest stable step (the fix checks it at setup)."""
        return STABLE_STEP_FACTOR * self.rod_length * math.sqrt(self.fiber_density / self.youngs)

    @property
    def dt(self) -> float:
        return self.timestep if self.timestep else float(f"{0.8 * self.stable_step:.3g}")

    @property
    def nsteps(self) -> int:
        return int(round(self.duration / self.dt))

    def every(self, interval: float) -> int:
        return max(1, int(round(interval / self.dt)))

    def fiber(self) -> vf_fiber.Fiber:
        f = initial_fiber(self.nozzle, self.fiber_length, self.rod_length, self.tail_depth, self.head_depth,
                          self.bow_azimuth, self.fiber_diameter, self.fiber_density)
        if self.shape_noise > 0:
            f.points = perturb_shape(f.points, self.shape_noise, self.shape_seed, first=self.n_held(f))
        f.velocity = np.array([0.0, -self.draw_speed, 0.0])
        return f

    def n_held(self, fib: vf_fiber.Fiber) -> int:
        """Beads 1..n_held (arc length from the head below held_length) move with the yarn."""
        held = self.head_depth if self.held_length is None else self.held_length
        s = np.concatenate([[0.0], np.cumsum(fib.rod_lengths)])
        return max(2, int(np.sum(s < held - 1e-9)))

    def box(self, fib: vf_fiber.Fiber) -> tuple[float, ...]:
        nz = self.nozzle
        rx = (max(nz.r_outlet, nz.D / 2) + 1.0) * MM
        ylo = min(nz.y_yarn * MM, float(fib.points[:, 1].min()) - self.draw_speed * self.duration) - 1.0 * MM
        return (-rx, rx, ylo, (nz.y_inlet + 1.0) * MM, -rx, rx)

    def variables(self, fib: vf_fiber.Fiber, files: dict[str, str]) -> dict[str, object]:
        """Values of the ``index`` variables of :func:`template` for this scene."""
        return {
            "vf_beads": "bpm" if self.atom_style == "bpm/sphere" else "hybrid",
            "data": files["data"], "field": files["field"], "meshdir": files["meshdir"],
            "dumpfile": files["dump"], "finaldump": files.get("final", "final.dump"), "dt": f"{self.dt:.6g}",
            "nsteps": self.nsteps,
            "dumpevery": self.every(self.dump_interval), "thermoevery": self.every(self.thermo_interval),
            "nhead": self.n_held(fib), "vdraw": self.draw_speed, "g": self.gravity, "E": f"{self.youngs:g}",
            "nu": self.poisson, "drag": self.drag, "torque": self.torque, "friction": self.friction,
            "wallmodel": self.wall_model, "dtcheck": self.dtcheck,
            "cutoff": f"{3 * float(fib.rod_lengths.max()):.6g}", "strainmax": f"{self.strain_max:g}",
            "vmax": f"{SPEED_LIMIT:g}",
        }



def preset(name: str) -> dict:
    """The scene parameters of a speed/accuracy preset (:data:`PRESETS`)."""
    if name not in PRESETS:
        raise ValueError(f"unknown preset {name!r}: choose from {', '.join(PRESETS)}")
    return dict(PRESETS[name])


def default_variables() -> dict[str, object]:
    """The variables of the default scene (condition B) with its files in the run folder: the
    defaults of the static ``input_scripts/in.nozzle``."""
    sc = NozzleScene()
    return sc.variables(sc.fiber(), {"data": "fiber.data", "field": "field.vtk", "meshdir": "meshes/B",
                                     "dump": "nozzle.dump"})


def template(values: dict[str, object] | None = None, drag_extra: str = "", engine: str = "lammps") -> str:
    """The LAMMPS input of the nozzle scene (:func:`vortexfiber.lmp_input.nozzle_input`);
    ``values`` set the defaults of its variables (those of :func:`default_variables` otherwise);
    ``engine="liggghts"``: the input for LIGGGHTS 3.8.0."""
    return nozzle_input({**default_variables(), **(values or {})}, drag_extra, engine)
