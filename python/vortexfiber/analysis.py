"""Trajectory analysis of fiber runs with MDAnalysis (seed section 3.2, Fig. 14-15, 18-23).

- :func:`universe` builds an MDAnalysis ``Universe`` from the LAMMPS data file (topology: beads,
  bonds, molecule = fiber) and the custom dump (positions, velocities, angular velocities and
  the per-bead ``mass`` and ``diameter`` as ``ts.data`` columns); :func:`load_scene` does it for
  a folder written by :mod:`vortexfiber.scene`, with its time step and free-end bead.
- :class:`FreeEndMotion` follows the free end of a fiber: its position and velocity against
  time, the seed's z(t) twist cycles and a wrap angle per cycle.
- :func:`analyse` sums up a run nozzle scene folder (the free end, the thermo columns of its log
  by :func:`thermo_table`, the wall contact, plots), as ``vortexfiber demo`` and ``sweep`` report it.

MDAnalysis stores positions and velocities in float32: a relative resolution of 6e-8, i.e. about
1 nm on the 10 mm scale of a nozzle in metres. That is ample for z(t) (amplitudes of mm) but
not for displacements below about 10 nm (use LAMMPS's own double-precision output for those).
MDAnalysis does no unit conversion: lengths stay in metres, velocities in m/s, and the time of
a frame is step x dt, in seconds when ``dt`` is LAMMPS's time step in seconds.

MDAnalysis's LAMMPSDUMP reader also moves every frame's positions so that the lower corner of
that frame's box is the origin. The nozzle scene's box changes with time (``boundary f m f``), so
:func:`universe` reads the box of every frame from the dump and adds it back with an on-the-fly
transformation (:class:`RestoreBoxOrigin`): positions are in the frame of the walls and the field.
"""
from __future__ import annotations

import json
import pathlib
import re
import warnings
from dataclasses import dataclass
from typing import Sequence

import numpy as np

from MDAnalysis import Universe
from MDAnalysis.lib.util import anyopen
from MDAnalysis.analysis.base import AnalysisBase
from MDAnalysis.transformations.base import TransformationBase

from .materials import COTTON

# the Atoms columns of the data files vortexfiber.fiber.write_data writes, by the section's comment
DATA_ATOM_STYLES = {"bpm/sphere": "id resid type diameter density x y z",
                    "hybrid": "id type x y z resid diameter density"}


def data_atom_style(data: str | pathlib.Path) -> str:
    """MDAnalysis's ``atom_style`` for a data file: from its ``Atoms # STYLE`` line (bpm/sphere
    when the line has no comment)."""
    with open(data, errors="replace") as fh:
        for line in fh:
            if line.startswith("Atoms"):
                style = line.partition("#")[2].strip() or "bpm/sphere"
                if style not in DATA_ATOM_STYLES:
                    raise ValueError(f"data file {data}: atom style {style!r} is not one of "
                                     f"{', '.join(DATA_ATOM_STYLES)}")
                return DATA_ATOM_STYLES[style]
    raise ValueError(f"data file {data} has no Atoms section")


@dataclass
class DumpFrames:
    """What a LAMMPS custom dump holds (:func:`scan_dump`): the step, atom count and lower box
    corner of every complete frame, its columns, and where an incomplete last frame starts."""

    path: pathlib.Path
    steps: np.ndarray            # (frames,) int
    origins: np.ndarray          # (frames, 3) lower box corner (xlo, ylo, zlo)
    n_atoms: int
    columns: list[str]
    truncated_line: int | None = None    # line of the incomplete last frame (an interrupted run)

    @property
    def truncated(self) -> bool:
        return self.truncated_line is not None


def scan_dump(dump: str | pathlib.Path) -> DumpFrames:
    """Check the layout of a LAMMPS custom dump frame by frame and return what it holds.

    An empty, binary or garbled file, or one whose atom count changes between frames (which
    MDAnalysis cannot read), raises ``ValueError`` naming the file, the line and what is wrong.
    An incomplete last frame (a run killed while writing it) is not an error: it is left out,
    with a warning, and ``truncated_line`` says where it starts. Orthogonal boxes only (for a
    triclinic box the first number of each bound line is taken)."""
    path = pathlib.Path(dump)
    if not path.is_file():
        raise FileNotFoundError(f"dump file {path} does not exist")
    if path.stat().st_size == 0:
        raise ValueError(f"dump file {path} is empty: the run wrote no frame (did it start?)")
    try:
        with anyopen(str(path)) as fh:
            lines = fh.read().splitlines(keepends=True)
    except (UnicodeDecodeError, EOFError, OSError) as e:
        raise ValueError(f"dump file {path} is not a text LAMMPS dump ({type(e).__name__}: {e})") from None
    steps, origins = [], []
    n_atoms, columns = None, None
    k, n, start = 0, len(lines), 0

    def expect(cond: bool, what: str, line: int) -> None:
        if not cond:
            got = lines[line].strip()[:60] if line < n else "the end of the file"
            raise ValueError(f"dump file {path} line {line + 1}: expected {what}, found {got!r}")

    while k < n:
        start = k
        try:
            frame_lines = 9 + (int(lines[k + 3]) if k + 3 < n else 0)
        except ValueError:
            frame_lines = 0
        if k + max(frame_lines, 9) > n or not lines[min(k + frame_lines, n) - 1].endswith("\n"):
            if lines[k].endswith("\n"):                     # a frame begins here, or junk follows
                expect(lines[k].startswith("ITEM: TIMESTEP"), "'ITEM: TIMESTEP'", k)
            break                                           # the last frame is incomplete
        expect(lines[k].startswith("ITEM: TIMESTEP"), "'ITEM: TIMESTEP'", k)
        expect(lines[k + 1].strip().isdigit(), "a time step number", k + 1)
        expect(lines[k + 2].startswith("ITEM: NUMBER OF ATOMS"), "'ITEM: NUMBER OF ATOMS'", k + 2)
        expect(frame_lines > 9, "a positive number of atoms", k + 3)
        expect(lines[k + 4].startswith("ITEM: BOX BOUNDS"), "'ITEM: BOX BOUNDS'", k + 4)
        lo = []
        for d in range(3):
            parts = lines[k + 5 + d].split()
            try:
                lo.append(float(parts[0]))
                float(parts[1])
            except (IndexError, ValueError):
                expect(False, "a box bound line 'lo hi'", k + 5 + d)
        expect(lines[k + 8].startswith("ITEM: ATOMS"), "'ITEM: ATOMS <columns>'", k + 8)
        cols = lines[k + 8].split()[2:]
        natoms = frame_lines - 9
        if n_atoms is None:
            n_atoms, columns = natoms, cols
        elif natoms != n_atoms:
            raise ValueError(f"dump file {path} line {k + 4}: frame {len(steps)} (step {lines[k + 1].strip()}) has "
                             f"{natoms} atoms, the first frame {n_atoms}: atoms were lost or created during the "
                             f"run, which MDAnalysis cannot read")
        elif cols != columns:
            expect(False, f"the columns of the first frame ({' '.join(columns)})", k + 8)
        # LAMMPS writes one space between columns: count them all at once, look line by line if off
        if "".join(lines[k + 9:k + frame_lines]).count(" ") != (len(cols) - 1) * natoms:
            for j in range(k + 9, k + frame_lines):
                if len(lines[j].split()) != len(cols):
                    expect(False, f"an atom line of {len(cols)} numbers ({' '.join(cols)})", j)
        steps.append(int(lines[k + 1]))
        origins.append(lo)
        k += frame_lines
    truncated = start if k < n else None
    if not steps:
        raise ValueError(f"dump file {path} holds no complete frame (it ends inside its first frame, "
                         f"{n} lines)")
    if truncated is not None:
        warnings.warn(f"dump file {path}: the last frame (from line {truncated + 1}) is incomplete, the run "
                      f"was interrupted while writing it; it is left out ({len(steps)} complete frames, up to "
                      f"step {steps[-1]})", stacklevel=2)
    return DumpFrames(path, np.array(steps, int), np.array(origins, float).reshape(-1, 3), n_atoms, columns,
                      None if truncated is None else truncated + 1)


def box_origins(dump: str | pathlib.Path) -> np.ndarray:
    """Lower box corner (xlo, ylo, zlo) of every complete frame of a LAMMPS dump, shape (frames, 3)."""
    return scan_dump(dump).origins


class RestoreBoxOrigin(TransformationBase):
    """On-the-fly transformation adding each frame's lower box corner back to the positions
    (undoes the LAMMPSDUMP reader's shift to the box origin)."""

    def __init__(self, origins: np.ndarray) -> None:
        super().__init__(max_threads=1, parallelizable=True)
        self.origins = np.asarray(origins, np.float64)

    def __call__(self, ts):
        # TransformationBase wraps every frame in threadpoolctl's thread limit, which scans the
        # loaded libraries each time (~2 ms a frame, most of an analysis); one numpy add on a few
        # hundred positions starts no BLAS threads, so the limit is skipped
        return self._transform(ts)

    def _transform(self, ts):
        ts.positions = (ts.positions.astype(np.float64) + self.origins[ts.frame]).astype(np.float32)
        return ts


def universe(data: str | pathlib.Path, dump: str | pathlib.Path, dt: float, **kwargs) -> Universe:
    """MDAnalysis Universe of a fiber run: ``data`` the LAMMPS data file (``atom_style bpm/sphere``
    or ``hybrid bond sphere``, as :func:`vortexfiber.fiber.write_data` writes them),
    ``dump`` a custom dump with ``id x y z`` (and any of ``vx vy vz omegax omegay omegaz mass
    diameter``), ``dt`` the LAMMPS time step (s), so that ``ts.time`` is in seconds.

    Extra dump columns land in ``ts.data[name]`` sorted by atom id. Bead masses are taken from
    the dump's ``mass`` column when present (the data file of ``bpm/sphere`` has per-atom
    densities and no Masses section)."""
    kwargs.setdefault("additional_columns", True)
    frames = scan_dump(dump)
    if not pathlib.Path(data).is_file():
        raise FileNotFoundError(f"data file {data} does not exist")
    with warnings.catch_warnings():
        warnings.filterwarnings("ignore", message=".*[Mm]ass.*")
        warnings.filterwarnings("ignore", message=".*[Gg]uess.*")
        try:
            u = Universe(str(data), str(dump), format="LAMMPSDUMP", topology_format="DATA",
                         atom_style=data_atom_style(data), dt=dt, **kwargs)
        except (ValueError, IndexError, KeyError) as e:
            raise ValueError(f"MDAnalysis cannot read data file {data} with dump file {dump}: "
                             f"{type(e).__name__}: {e}") from None
    traj = u.trajectory
    if len(traj) == len(frames.steps) + 1 and frames.truncated:
        # the incomplete last frame has the line count of a whole one (cut inside its last atom
        # line): MDAnalysis counts frames by lines, so drop it from its frame table
        traj._offsets = traj._offsets[:len(frames.steps)]
        traj._cache["n_frames"] = len(frames.steps)
    if len(traj) != len(frames.steps):
        raise ValueError(f"dump file {dump}: MDAnalysis reads {len(traj)} frames, {len(frames.steps)} are complete")
    traj.add_transformations(RestoreBoxOrigin(frames.origins))
    ts = traj[0]
    if "mass" in ts.data:
        u.atoms.masses = np.asarray(ts.data["mass"], float)
    u.dump_frames = frames      # what the dump holds (steps, truncation), for run_status
    return u


def load_scene(folder: str | pathlib.Path) -> tuple[Universe, dict]:
    """The Universe of a scene folder written (and run) by :mod:`vortexfiber.scene`, and its
    ``scene.json`` (``info["fiber"]["free_end_id"]``, ``info["run"]["dt"]``, ...)."""
    folder = pathlib.Path(folder)
    info = json.loads((folder / "scene.json").read_text())
    files = info["files"]
    dump = pathlib.Path(files["dump"])
    dump = dump if dump.is_absolute() else folder / dump
    return universe(folder / files["data"], dump, info["run"]["dt"]), info


DONE_LINE = re.compile(r"^NOZZLE_SCENE_DONE steps (\d+)", re.M)    # printed by in.nozzle at its end


def run_status(u: Universe, info: dict, log: str | pathlib.Path | None = None) -> dict:
    """What the dump of a scene run holds, against what its ``scene.json`` planned.

    ``u`` from :func:`load_scene` (or :func:`universe`), ``info`` the scene.json, ``log`` the
    LAMMPS log (its ``NOZZLE_SCENE_DONE steps N`` line marks a finished run). Returns
    ``frames``, ``first_step``, ``last_step``, ``steps`` (last - first step in the dump),
    ``simulated_interval_s`` (steps x dt: the interval the dump covers), ``planned_steps``,
    ``planned_interval_s``, ``steps_run`` (from the log's end line; None without it),
    ``complete`` and ``incomplete_reason``.

    A run is incomplete when its log exists without the end line, when the dump's last frame
    is cut, or when the dump ends before the last dump step of the run (the number of steps
    of the end line, or the planned one). Without a log only the dump is judged."""
    frames = u.dump_frames
    dt = float(info["run"]["dt"])
    steps = frames.steps
    planned = int(info["run"]["nsteps"])
    done = None
    have_log = log is not None and pathlib.Path(log).is_file()
    if have_log:
        found = DONE_LINE.findall(pathlib.Path(log).read_text(errors="replace"))
        done = int(found[-1]) if found else None
    target = done if done is not None else planned
    every = int(steps[1] - steps[0]) if len(steps) > 1 else int(info["run"]["dump_every"])
    expected_last = int(steps[0]) + ((target - int(steps[0])) // every) * every
    reasons = []
    if have_log and done is None:
        reasons.append(f"its log {log} has no end-of-run line")
    if frames.truncated:
        reasons.append(f"the last frame of {frames.path} is cut (from line {frames.truncated_line})")
    if steps[-1] < expected_last:
        reasons.append(f"the dump ends at step {int(steps[-1])} of {target}")
    return {
        "frames": len(steps), "first_step": int(steps[0]), "last_step": int(steps[-1]),
        "steps": int(steps[-1] - steps[0]), "simulated_interval_s": float((steps[-1] - steps[0]) * dt),
        "planned_steps": planned, "planned_interval_s": planned * dt, "steps_run": done,
        "complete": not reasons, "incomplete_reason": "; ".join(reasons) or None,
    }


def zero_crossings(t: np.ndarray, z: np.ndarray, band: float) -> tuple[np.ndarray, np.ndarray]:
    """Times of the upward (- to +) and downward (+ to -) zero crossings of z(t), with hysteresis.

    z counts as positive above +band and negative below -band; a crossing is registered when z
    goes from one side to the other, at the last zero of the linear interpolant before it
    reached the other side. The first side z reaches is only its starting side: leaving the
    band for the first time is not a crossing (what z did before the first sample is unknown,
    so t = 0 is never a crossing, even when z(0) = 0)."""
    t = np.asarray(t, float)
    z = np.asarray(z, float)
    up: list[float] = []
    down: list[float] = []
    side = 0
    last_zero = t[0] if len(t) else 0.0
    for k in range(len(z)):
        if k > 0 and (z[k - 1] <= 0.0 < z[k] or z[k - 1] >= 0.0 > z[k] or z[k] == 0.0):
            dz = z[k] - z[k - 1]
            last_zero = t[k] if dz == 0 else t[k - 1] + (t[k] - t[k - 1]) * (-z[k - 1] / dz)
        new = 1 if z[k] > band else (-1 if z[k] < -band else side)
        if new != side:
            if side > 0:
                down.append(last_zero)
            elif side < 0:
                up.append(last_zero)
            side = new
    return np.array(up), np.array(down)


# ------------------------------------------------------------------------------ observables
# (docs/observables.md: one sentence, a formula and a test each)

def yarn_radius_from_count(tex: float, fiber_density: float = COTTON.density, packing: float = 0.55) -> float:
    """Radius (m) of a yarn of linear density ``tex`` (g/km) made of fibers of ``fiber_density``
    (kg/m^3) at a ``packing`` fraction: pi r^2 packing fiber_density = tex x 1e-6 kg/m."""
    if not (tex > 0 and fiber_density > 0 and 0 < packing <= 1):
        raise ValueError(f"need tex > 0, fiber_density > 0 and 0 < packing <= 1, got {tex}, {fiber_density}, "
                         f"{packing}")
    return float(np.sqrt(tex * 1e-6 / (np.pi * fiber_density * packing)))


# The yarn the free end is wound onto: the seed gives no yarn count; a 20 tex (Ne 30) cotton vortex
# yarn at a packing fraction of 0.55 has a radius of 87 um (docs/observables.md)
YARN_TEX = 20.0
YARN_RADIUS = yarn_radius_from_count(YARN_TEX)


def first_trough(t: np.ndarray, z: np.ndarray, band: float) -> tuple[float | None, float | None]:
    """The seed's first trough (fiber separation, Fig. 14 point c): the lowest z of the first
    excursion of z(t) below -band, from the first sample below -band to the next sample at or
    above 0 (or the end). Returns (time, z), or (None, None) if z never goes below -band."""
    t = np.asarray(t, float)
    z = np.asarray(z, float)
    below = np.flatnonzero(z < -band)
    if not len(below):
        return None, None
    k0 = int(below[0])
    back = np.flatnonzero(z[k0:] >= 0.0)
    k1 = k0 + int(back[0]) if len(back) else len(z)
    k = k0 + int(np.argmin(z[k0:k1]))
    return float(t[k]), float(z[k])


def bore_entry_time(t: np.ndarray, axial: np.ndarray, radius: np.ndarray, face: float,
                    bore_radius: float) -> float | None:
    """Time from which the free end stays in the spindle bore (axial < ``face``, radius <
    ``bore_radius``) to the end of the run; None if it is not there at the end."""
    inside = (np.asarray(axial) < face) & (np.asarray(radius) < bore_radius)
    if not len(inside) or not inside[-1]:
        return None
    outside = np.flatnonzero(~inside)
    return float(t[outside[-1] + 1]) if len(outside) else float(t[0])


def time_mean(t: np.ndarray, q: np.ndarray, t0: float, t1: float) -> float:
    """Time average of q(t) over [t0, t1] (trapezoid rule on the samples, ends interpolated)."""
    t = np.asarray(t, float)
    q = np.asarray(q, float)
    if not t1 > t0:
        raise ValueError(f"empty interval [{t0}, {t1}]")
    inside = (t > t0) & (t < t1)
    tt = np.concatenate([[t0], t[inside], [t1]])
    qq = np.concatenate([[np.interp(t0, t, q)], q[inside], [np.interp(t1, t, q)]])
    return float(np.sum(0.5 * (qq[1:] + qq[:-1]) * np.diff(tt)) / (t1 - t0))


# edges k -> k+1 of geometry.Nozzle.profile() that are walls: the spindle (bore wall, tip face,
# cone, outer wall) and the housing (outlet wall, cone, chamber wall, roof, inlet channel); the
# others are the yarn outlet, the vortex tube outlet, the fiber inlet and the axis
WALL_EDGES = (1, 2, 3, 4, 6, 7, 8, 9, 10)
CONTACT_GAP = 5e-6      # m: covers the 72-facet walls' sagitta (2.9 um at the 3 mm chamber wall)


def wall_distance(nozzle, points: np.ndarray) -> np.ndarray:
    """Distance (m) of points (..., 3), in metres in the frame of the walls, from the nozzle's
    axisymmetric walls (:data:`WALL_EDGES` of its profile, revolved; the jets and the guide
    needle are not included)."""
    prof = np.asarray(nozzle.profile(), float) * 1e-3
    if len(prof) != 13:
        raise ValueError(f"the nozzle profile has {len(prof)} points, WALL_EDGES expects 13")
    p = np.asarray(points, float)
    q = np.stack([np.hypot(p[..., 0], p[..., 2]), p[..., 1]], axis=-1)
    best = np.full(q.shape[:-1], np.inf)
    for k in WALL_EDGES:
        a, b = prof[k], prof[k + 1]
        ab = b - a
        u = np.clip(((q - a) @ ab) / (ab @ ab), 0.0, 1.0)
        best = np.minimum(best, np.linalg.norm(q - (a + u[..., None] * ab), axis=-1))
    return best


def wall_contact(u: Universe, nozzle, end_id: int | None = None, gap: float = CONTACT_GAP,
                 frames: tuple[np.ndarray, np.ndarray, np.ndarray] | None = None) -> dict:
    """How much of the fiber touches the walls, from the dump (independent of the time step and,
    as a fraction of the fiber, of the bead count; unlike the impact count of fix wall/mesh):
    a bead touches when its centre is within its radius + ``gap`` of a wall (:func:`wall_distance`).
    ``frames``: (times, positions (frames, beads, 3), radii (frames, beads)), beads sorted by id,
    as ``FreeEndMotion(keep_frames=True)`` records them, instead of reading the dump again.

    Returns ``fraction`` (time average over the frames of the share of beads touching),
    ``end_time`` (s, time the free end touches: frames touching x frame interval) and
    ``end_fraction`` (that time over the dumped interval)."""
    ids = np.sort(u.atoms.ids)
    end_id = int(ids.max()) if end_id is None else int(end_id)
    k_end = int(np.flatnonzero(ids == end_id)[0])
    if frames is None:
        order = np.argsort(u.atoms.ids)
        t, pos, rad = [], [], []
        for ts in u.trajectory:
            if "diameter" not in ts.data:
                raise ValueError("the dump has no diameter column: wall_contact needs the bead radii")
            t.append(ts.time)
            pos.append(u.atoms.positions.astype(float)[order])
            rad.append(0.5 * np.asarray(ts.data["diameter"], float))
        frames = (np.asarray(t), np.asarray(pos), np.asarray(rad))
    t, pos, rad = frames
    if np.isnan(rad).any():
        raise ValueError("the dump has no diameter column: wall_contact needs the bead radii")
    touching = wall_distance(nozzle, pos) <= rad + gap          # (frames, beads)
    dt = float(np.median(np.diff(t))) if len(t) > 1 else 0.0
    span = float(t[-1] - t[0]) if len(t) > 1 else 0.0
    end_time = float(np.sum(touching[:, k_end])) * dt
    return {"fraction": float(touching.mean(axis=1).mean()), "end_time": end_time,
            "end_fraction": end_time / span if span > 0 else 0.0, "gap": gap}


class FreeEndMotion(AnalysisBase):
    """Motion of a fiber's free end in a nozzle (seed section 3.2, Fig. 14-15, 18-23).

    Parameters
    ----------
    atomgroup : AtomGroup
        The fiber's beads (or any group holding the free end).
    end_id : int, optional
        Atom ID of the free end; default: the highest ID of the group (the tail of a
        :mod:`vortexfiber.scene` fiber).
    axis, origin : the nozzle axis (default y through the origin, the seed's).
    transverse : the seed's transverse coordinate z (default the z axis); it must be normal to
        the axis.
    draw_speed : speed (m/s) at which the yarn is drawn along -axis (the seed's 6.5 m/s); the wrap
        angle is measured in the yarn's frame.
    band : hysteresis of the zero crossings, as a fraction of max |z| (default 0.1: smaller
        excursions are wiggles, not twists), but never below ``floor_diameters`` fiber
        diameters; or, with ``band_abs``, in metres (no floor). It is also the distance from
        the axis within which the azimuth is not followed.
    floor_diameters : absolute floor of the band, in fiber diameters (default 1.0): a z
        excursion within one fiber diameter of the axis is no twist. Without it, a fiber at
        rest on the axis (z of 1e-10 m, the float32 resolution of MDAnalysis at mm in metres)
        would count its round-off as cycles, since a relative band shrinks with the motion.
    diameter : the fiber diameter for the floor (m); default: the free end's ``diameter``
        column of the dump (a dump without it needs this or ``band_abs``).
    yarn_radius : radius (m) of the yarn the end is wound onto, for the wrap angle (default
        :data:`YARN_RADIUS`, 87 um: a 20 tex cotton yarn; the scene has no yarn of its own).

    Definitions
    -----------
    Frame: a = axis, e1 = transverse (the seed's z), e2 = a x e1 (the seed's x for the defaults);
    axial coordinate s = (r - origin) . a, z = (r - origin) . e1, radius rho = distance from the
    axis, azimuth phi = atan2(. e2, . e1), unwrapped, increasing right-handed about a; its
    increments between frames are dropped while rho <= band (near the axis phi is undefined).

    *Twist cycle* (seed section 3.2.1: "the displacement value transitions from negative to
    positive and back to negative, representing one complete twist cycle"): the interval between
    two successive downward zero crossings of z(t) (:func:`zero_crossings`, with hysteresis);
    it holds one upward crossing. The start of the trajectory is no crossing (what came before
    it is unknown): a fiber starting at z = 0 into a negative excursion completes its first
    cycle only at its second downward crossing. ``n_cycles`` is the number of complete cycles.

    Per cycle k (``results.cycles``, arrays over the cycles): ``start``, ``end``, ``period``;
    ``z_min``, ``z_max``, ``amplitude`` = (z_max - z_min)/2; ``mean_radius``; ``turns`` = the
    azimuth swept / 2 pi (about +-1 when the z oscillation is a revolution about the axis rather
    than a swing); ``axial_advance`` = the end's axial displacement relative to the yarn,
    Delta s + draw_speed x period; and the

    *wrap pitch* p_k = 2 pi |axial_advance_k| / |Delta phi_k|: the length of yarn delivered per
    wrap of the end round the axis (inf for a swing without a turn), and the

    *wrap angle* alpha_k, the vortex-yarn literature's wrapping angle of a wrapper fiber: the helix
    angle from the yarn axis of a fiber laid on the yarn surface (radius r_y = ``yarn_radius``)
    with that pitch, tan alpha_k = 2 pi r_y / p_k = r_y |Delta phi_k| / |axial_advance_k|
    (docs/observables.md). ``orbit_angle`` is the same with the end's own path, tan = C_k /
    |axial_advance_k|, C_k = int rho dphi (the helix angle of the end's orbit, 70-85 deg in the
    nozzle: the end circles at 1-2 mm, far outside the yarn). The seed shows wrap angles per cycle
    (Fig. 19, 21, 23; 34.8 deg mean for condition B) without defining them.

    Results (``self.results``): ``time`` (s), ``position``, ``velocity`` (frames x 3; velocity from
    the dump, or central differences of the positions without it), ``speed``, ``axial``, ``z``,
    ``radius``, ``azimuth``; ``up_crossings``, ``down_crossings`` (times); ``n_cycles``,
    ``cycles``; ``turns_total``; ``max_speed``, ``time_max_speed``; ``band`` (m, the band used).
    """

    def __init__(self, atomgroup, end_id: int | None = None, axis: Sequence[float] = (0.0, 1.0, 0.0),
                 origin: Sequence[float] = (0.0, 0.0, 0.0), transverse: Sequence[float] = (0.0, 0.0, 1.0),
                 draw_speed: float = 6.5, band: float = 0.1, band_abs: float | None = None,
                 floor_diameters: float = 1.0, diameter: float | None = None,
                 yarn_radius: float = YARN_RADIUS, keep_frames: bool = False, **kwargs) -> None:
        super().__init__(atomgroup.universe.trajectory, **kwargs)
        self.keep_frames = bool(keep_frames)   # results.frames: every bead of every frame (one read of the dump)
        ids = atomgroup.ids
        if len(ids) == 0:
            raise ValueError("FreeEndMotion needs a non-empty AtomGroup")
        end_id = int(ids.max()) if end_id is None else int(end_id)
        sel = atomgroup[ids == end_id]
        if len(sel) != 1:
            raise ValueError(f"atom id {end_id} is not in the group")
        self._end = sel
        a = np.asarray(axis, float)
        e1 = np.asarray(transverse, float)
        if np.linalg.norm(a) == 0 or np.linalg.norm(e1) == 0:
            raise ValueError("axis and transverse must be non-zero vectors")
        a = a / np.linalg.norm(a)
        e1 = e1 / np.linalg.norm(e1)
        if abs(a @ e1) > 1e-9:
            raise ValueError("the transverse direction must be normal to the axis")
        self._a, self._e1, self._e2 = a, e1, np.cross(a, e1)
        self._origin = np.asarray(origin, float)
        self.draw_speed = float(draw_speed)
        self.band = float(band)
        self.band_abs = band_abs
        if not floor_diameters >= 0:
            raise ValueError(f"floor_diameters must be >= 0, got {floor_diameters}")
        if diameter is None and band_abs is None:
            ts = atomgroup.universe.trajectory.ts
            if "diameter" not in ts.data:
                raise ValueError("the dump has no diameter column: give diameter= (m), the floor of the "
                                 "twist band, or band_abs=")
            order = np.sort(atomgroup.universe.atoms.ids)          # ts.data columns are sorted by id
            diameter = float(np.asarray(ts.data["diameter"])[np.searchsorted(order, end_id)])
        if diameter is not None and not diameter > 0:
            raise ValueError(f"the fiber diameter must be > 0, got {diameter}")
        self.floor = floor_diameters * diameter if band_abs is None else 0.0
        if not yarn_radius > 0:
            raise ValueError(f"yarn_radius must be > 0 (m), got {yarn_radius}")
        self.yarn_radius = float(yarn_radius)

    def _prepare(self) -> None:
        self._pos = np.zeros((self.n_frames, 3))
        self._vel = np.full((self.n_frames, 3), np.nan)
        self._time = np.zeros(self.n_frames)
        if self.keep_frames:
            atoms = self._end.universe.atoms
            self._order = np.argsort(atoms.ids)
            self._all = np.zeros((self.n_frames, len(atoms), 3))
            self._radii = np.full((self.n_frames, len(atoms)), np.nan)

    def _single_frame(self) -> None:
        i = self._frame_index
        self._pos[i] = self._end.positions[0]           # float32 -> float64
        self._time[i] = self._ts.time
        if self._ts.has_velocities:
            self._vel[i] = self._end.velocities[0]
        if self.keep_frames:
            self._all[i] = self._end.universe.atoms.positions[self._order]
            if "diameter" in self._ts.data:
                self._radii[i] = 0.5 * np.asarray(self._ts.data["diameter"], float)   # sorted by id

    def _conclude(self) -> None:
        r = self.results
        t, x = self._time, self._pos
        if self.keep_frames:
            r.frames = (t.copy(), self._all, self._radii)
        v = self._vel
        if np.isnan(v).any():
            v = np.gradient(x, t, axis=0) if len(t) > 1 else np.zeros_like(x)
        d = x - self._origin
        axial = d @ self._a
        z = d @ self._e1
        w = d @ self._e2
        radius = np.hypot(z, w)
        if self.band_abs is not None:
            band = float(self.band_abs)
        else:
            band = max(self.band * (float(np.abs(z).max()) if len(z) else 0.0), self.floor)
        # azimuth, unwrapped; its increments are not counted while the end is within `band` of
        # the axis, where the azimuth is undefined (a tail running down the axis would add noise)
        phi = np.arctan2(w, z)
        dphi = np.angle(np.exp(1j * np.diff(phi)))
        dphi[np.minimum(radius[1:], radius[:-1]) <= band] = 0.0
        azimuth = phi[0] + np.concatenate([[0.0], np.cumsum(dphi)]) if len(t) else np.zeros(0)
        up, down = zero_crossings(t, z, band)
        r.time, r.position, r.velocity = t, x, v
        r.speed = np.linalg.norm(v, axis=1)
        r.axial, r.z, r.radius, r.azimuth = axial, z, radius, azimuth
        r.up_crossings, r.down_crossings, r.band = up, down, band
        r.cycles = self._cycles(t, axial, z, radius, azimuth, down)
        r.n_cycles = len(r.cycles["start"])
        r.turns_total = float((azimuth[-1] - azimuth[0]) / (2 * np.pi)) if len(t) else 0.0
        k = int(np.argmax(r.speed)) if len(t) else 0
        r.max_speed = float(r.speed[k]) if len(t) else 0.0
        r.time_max_speed = float(t[k]) if len(t) else 0.0
        # the seed's observables of section 3.2 / 4 (docs/observables.md)
        r.first_trough_time, r.first_trough = first_trough(t, z, band)
        r.mean_amplitude = float(np.mean(r.cycles["amplitude"])) if r.n_cycles else None
        r.helical_speed = (time_mean(t, r.speed, r.cycles["start"][0], r.cycles["end"][-1])
                           if r.n_cycles else None)

    def _cycles(self, t, axial, z, radius, azimuth, down) -> dict[str, np.ndarray]:
        keys = ("start", "end", "period", "z_min", "z_max", "amplitude", "mean_radius", "turns",
                "axial_advance", "circumferential_path", "wrap_pitch", "wrap_angle", "orbit_angle")
        out: dict[str, list] = {k: [] for k in keys}

        def at(q, tt):
            return float(np.interp(tt, t, q))

        for t0, t1 in zip(down[:-1], down[1:]):
            inside = (t >= t0) & (t <= t1)
            tt = np.concatenate([[t0], t[inside], [t1]])
            zz = np.concatenate([[at(z, t0)], z[inside], [at(z, t1)]])
            rr = np.concatenate([[at(radius, t0)], radius[inside], [at(radius, t1)]])
            ph = np.concatenate([[at(azimuth, t0)], azimuth[inside], [at(azimuth, t1)]])
            period = t1 - t0
            dphi = ph[-1] - ph[0]
            circ = float(np.sum(0.5 * (rr[1:] + rr[:-1]) * np.abs(np.diff(ph))))
            adv = at(axial, t1) - at(axial, t0) + self.draw_speed * period
            out["start"].append(t0)
            out["end"].append(t1)
            out["period"].append(period)
            out["z_min"].append(float(zz.min()))
            out["z_max"].append(float(zz.max()))
            out["amplitude"].append(0.5 * float(zz.max() - zz.min()))
            # time average by the trapezoid rule (written out: np.trapezoid needs numpy >= 2)
            out["mean_radius"].append(float(np.sum(0.5 * (rr[1:] + rr[:-1]) * np.diff(tt)) / period)
                                      if period > 0 else float(rr.mean()))
            out["turns"].append(float(dphi / (2 * np.pi)))
            out["axial_advance"].append(float(adv))
            out["circumferential_path"].append(circ)
            out["wrap_pitch"].append(float(2 * np.pi * abs(adv) / abs(dphi)) if dphi != 0 else float("inf"))
            out["wrap_angle"].append(float(np.degrees(np.arctan2(self.yarn_radius * abs(dphi), abs(adv)))))
            out["orbit_angle"].append(float(np.degrees(np.arctan2(circ, abs(adv)))))
        return {k: np.array(v, float) for k, v in out.items()}

    def summary(self) -> dict:
        """The scalar results and per-cycle tables as plain Python numbers (JSON-ready)."""
        r = self.results
        return {
            "n_cycles": int(r.n_cycles), "turns_total": r.turns_total, "max_speed": r.max_speed,
            "time_max_speed": r.time_max_speed, "band": float(r.band),
            "up_crossings": r.up_crossings.tolist(), "down_crossings": r.down_crossings.tolist(),
            "cycles": {k: [float(x) if np.isfinite(x) else None for x in v] for k, v in r.cycles.items()},
            "mean_wrap_angle": float(np.mean(r.cycles["wrap_angle"])) if r.n_cycles else None,
            "mean_orbit_angle": float(np.mean(r.cycles["orbit_angle"])) if r.n_cycles else None,
            "yarn_radius": self.yarn_radius,
            "mean_amplitude": r.mean_amplitude,
            "first_trough": r.first_trough, "first_trough_time": r.first_trough_time,
            "helical_end_speed": r.helical_speed,
        }


# ------------------------------------------------------------------------------ a scene run
def thermo_table(log: str | pathlib.Path) -> dict[str, np.ndarray]:
    """The thermo columns of the last run in a LAMMPS log file, by column name
    (``lammps.formats.LogFile``). A run cut before its end (an interrupted run: no ``Loop time``
    line after its last thermo line) is read up to its last complete line."""
    import tempfile

    from lammps.formats import LogFile

    log = pathlib.Path(log)
    text = log.read_text(errors="replace")
    heads = list(re.finditer(r"^\s*Step\s", text, re.M))
    if not heads:
        return {}
    if "\nLoop time of" in text[heads[-1].start():]:
        runs = LogFile(str(log)).runs
    else:       # LogFile keeps a run at its end line: give the cut run one
        with tempfile.TemporaryDirectory() as tmp:
            closed = pathlib.Path(tmp) / log.name
            closed.write_text(text[:text.rfind("\n") + 1] + "Loop time of (run cut)\n")
            runs = LogFile(str(closed)).runs
    table = {name: np.asarray(values, float) for name, values in runs[-1].items()}
    if text.startswith("LIGGGHTS"):
        table = _liggghts_names(table, text[:heads[-1].start()])
    return table


def _liggghts_names(table: dict[str, np.ndarray], before: str) -> dict[str, np.ndarray]:
    """LIGGGHTS heads the thermo columns of fixes, computes and variables without their f_, c_, v_:
    the names of the run's thermo_style line (the last one the log echoes before it) back."""
    styles = re.findall(r"^thermo_style\s+custom\s+(.*)$", before, re.M)
    if not styles:
        return table
    full = {re.sub(r"^[fcv]_", "", k): k for k in styles[-1].split()}
    return {full.get(name, name): values for name, values in table.items()}


def _last(thermo: dict[str, np.ndarray], column: str) -> int | None:
    """The last value of a count column of the thermo table, or None without that column."""
    return int(thermo[column][-1]) if column in thermo else None


def spindle_entry_time(res, nozzle) -> float | None:
    """Time from which on the free end stays inside the hollow spindle's bore (below its tip
    face, within the bore radius) to the end of the run; None if it is not there at the end
    (:func:`bore_entry_time`)."""
    return bore_entry_time(res.time, res.axial, res.radius, -nozzle.H * 1e-3, nozzle.bore_diameter / 2 * 1e-3)


def analyse(folder: str | pathlib.Path, plots: bool = True) -> tuple[FreeEndMotion, dict]:
    """Analyse a run scene folder: the free end's motion, plots (``plots/*.png``) and the numbers."""
    from . import geometry, outputs, plot
    from .lmp_input import WALLS

    folder = pathlib.Path(folder)
    u, info = load_scene(folder)
    sc = info["scene"]
    fe = FreeEndMotion(u.atoms, end_id=info["fiber"]["free_end_id"], draw_speed=sc["draw_speed"],
                       keep_frames=True).run()
    res = fe.results
    nozzle = geometry.Nozzle(**info["nozzle"])
    log = folder / info["files"]["log"]
    thermo = thermo_table(log) if log.is_file() else {}
    status = run_status(u, info, log)
    entry = spindle_entry_time(res, nozzle)
    if not status["complete"]:
        warnings.warn(f"{folder}: incomplete run ({status['incomplete_reason']}): the results cover the "
                      f"{status['simulated_interval_s'] * 1e3:.4g} ms in the dump, not the planned "
                      f"{status['planned_interval_s'] * 1e3:.4g} ms", stacklevel=2)
    out = {
        "condition": info["condition"],
        "complete": status["complete"],
        "incomplete_reason": status["incomplete_reason"],
        "simulated_interval_s": status["simulated_interval_s"],     # what the dump holds
        "timestep_s": info["run"]["dt"],
        "steps": status["steps"],
        "planned_interval_s": status["planned_interval_s"],
        "planned_steps": status["planned_steps"],
        "frames": status["frames"],
        "beads": info["fiber"]["beads"],
        "fiber_length_m": info["fiber"]["length"],
        "fiber_mass_kg": info["fiber"]["mass"],
        "twist_cycles": int(res.n_cycles),
        "turns_about_axis": res.turns_total,
        "max_end_speed_m_s": res.max_speed,
        "time_of_max_end_speed_s": res.time_max_speed,
        "end_enters_spindle_s": entry,
        # the seed counts the twists before the end enters the spindle (Fig. 14, c-g)
        "twist_cycles_before_bore": int(res.n_cycles if entry is None else np.sum(res.cycles["end"] <= entry)),
        "wall_impacts": _last(thermo, outputs.ref("wall", "wall/mesh", "impacts_total")),
        "wall_impacts_housing": _last(thermo, outputs.ref("wall", "wall/mesh", "impacts", 0, len(WALLS))),
        "wall_impacts_spindle": _last(thermo, outputs.ref("wall", "wall/mesh", "impacts", 1, len(WALLS))),
        "max_bead_reynolds": (float(thermo[re_col].max())
                              if (re_col := outputs.ref("drag", "cfd/drag", "max_reynolds")) in thermo else None),
        "wall_contact": wall_contact(u, nozzle, end_id=info["fiber"]["free_end_id"], frames=res.frames),
        "field": info["field"]["kind"],
        "free_end": fe.summary(),
    }
    if plots:
        pdir = folder / "plots"
        pdir.mkdir(exist_ok=True)
        label = f"condition {info['condition']}"
        out["plots"] = [str(p) for p in (
            plot.end_displacement(res, pdir / "end_z.png", title=f"Free end z(t), {label}"),
            plot.end_velocity(res, pdir / "end_velocity.png"),
            plot.wrap_angles(res, pdir / "wrap_angles.png"),
            plot.snapshots(u, nozzle, pdir / "snapshots.png", end_res=res),
        )]
    return fe, out
