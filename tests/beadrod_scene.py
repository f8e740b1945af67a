"""Small fiber scenes for the fix beadrod tests (no walls, no field)."""
from __future__ import annotations

import math
import pathlib

import numpy as np

from vortexfiber import fiber as vf_fiber
from vortexfiber.materials import COTTON

E_COTTON = COTTON.youngs
RHO_COTTON = COTTON.density
D_FIBER = COTTON.diameter


def axial_dt(rod: float, youngs: float = E_COTTON, density: float = RHO_COTTON) -> float:
    """sqrt(m/k) of an interior bead on axial rods: the scale of the stable step."""
    return rod * math.sqrt(density / youngs)


def setup(lmp, fib: vf_fiber.Fiber | list, tmp: pathlib.Path, fix_args: str = f"{E_COTTON} nu 0.0",
          clamp: tuple[int, ...] = (), pin: tuple[int, ...] = (), dt: float | None = None,
          box: float = 2e-3, extra: str = "") -> None:
    """Read the fiber(s) into a fresh LAMMPS instance with fix beadrod (ID br) and the sphere
    integrator on all beads but the ``clamp`` ones (held in position and orientation: group
    free). ``pin`` beads are held in position only and may rotate (fix setforce)."""
    fibers = fib if isinstance(fib, list) else [fib]
    data = vf_fiber.write_data(tmp / "fiber.data", fibers, box=(-box, box, -box, box, -box, box))
    rod = min(f.rod_lengths.min() for f in fibers)
    cmds = [
        "units si", "atom_style bpm/sphere", "boundary f f f", "atom_modify map array",
        f"comm_modify cutoff {3 * max(f.rod_lengths.max() for f in fibers)}",
        f"read_data {data}", "bond_style zero", "bond_coeff *",
        f"fix br all beadrod {fix_args}",
    ]
    if clamp:
        cmds += [f"group clamp id {' '.join(map(str, clamp))}", "group free subtract all clamp"]
    else:
        cmds += ["group free union all"]
    cmds += ["fix nve free nve/bpm/sphere", f"timestep {dt if dt else 0.5 * axial_dt(rod)}"]
    if pin:
        cmds += [f"group pin id {' '.join(map(str, pin))}", "fix pin pin setforce 0 0 0"]
    cmds += [c for c in extra.strip().splitlines() if c.strip()]
    for c in cmds:
        lmp.command(c)


def trace(lmp, steps: int, every: int, fn) -> tuple[np.ndarray, np.ndarray]:
    """Run ``steps`` steps and sample ``fn(lmp)`` every ``every`` steps: (times, samples)."""
    dt = lmp.extract_global("dt")
    t, out = [0.0], [fn(lmp)]
    for k in range(steps // every):
        lmp.command(f"run {every} pre no post no")
        t.append((k + 1) * every * dt)
        out.append(fn(lmp))
    return np.array(t), np.array(out)


def rotation(axis, angle: float) -> np.ndarray:
    a = np.asarray(axis, float)
    a = a / np.linalg.norm(a)
    K = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    return np.eye(3) + math.sin(angle) * K + (1 - math.cos(angle)) * K @ K


def quat_from_axis_angle(axis, angle: float) -> np.ndarray:
    a = np.asarray(axis, float)
    a = a / np.linalg.norm(a)
    return np.concatenate([[math.cos(angle / 2)], math.sin(angle / 2) * a])


def quat_mul(p: np.ndarray, q: np.ndarray) -> np.ndarray:
    """Hamilton product of (..., 4) arrays (w, x, y, z)."""
    pw, pv = p[..., :1], p[..., 1:]
    qw, qv = q[..., :1], q[..., 1:]
    w = pw * qw - np.sum(pv * qv, axis=-1, keepdims=True)
    v = pw * qv + qw * pv + np.cross(pv, qv)
    return np.concatenate([w, v], axis=-1)
