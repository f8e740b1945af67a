"""Names for the global outputs of the three fixes (docs/outputs.md).

LAMMPS addresses a fix's global vector by a 1-based index, ``f_ID[n]`` in thermo and variables
(``lmp.extract_fix(ID, 0, 1, n - 1)`` from Python); the fix's global scalar is ``f_ID``. The maps
below give every entry a name, e.g. ``BEADROD["max_strain"] == 7``; :func:`ref` builds the thermo
reference and :func:`extract` reads a value from a ``lammps`` object by name.

- ``fix beadrod`` (docs/fix_beadrod.md): scalar ``energy``, a vector of 7;
- ``fix cfd/drag`` (docs/fix_cfd_drag.md): no scalar, a vector of 8;
- ``fix wall/mesh`` (docs/fix_wall_mesh.md): scalar ``impacts_total``, a vector of
  4 N_walls + 3: per wall w (0-based, in the order of the files) ``impacts``, ``impulse_x/y/z``
  at 4 w + 1..4 w + 4, then ``rod_impacts`` (all walls) at 4 N_walls + 1, ``wall_time`` and
  ``wall_travel`` (keyword move) at 4 N_walls + 2, 4 N_walls + 3.
"""
from __future__ import annotations

from .materials import closest

BEADROD = {
    "energy_axial": 1, "energy_bending": 2, "energy_torsion": 3, "energy_alignment": 4,   # J, extensive
    "dt_stable": 5,            # s, the largest step the fix accepts with the stiffness in use
    "dt_stable_bending": 6,    # s, the same for the bending springs alone (what dtcheck auto can reach)
    "max_strain": 7,           # largest rod |strain| of the last step
}
CFD_DRAG = {
    "force_x": 1, "force_y": 2, "force_z": 3,       # N, total drag force on the group
    "torque_x": 4, "torque_y": 5, "torque_z": 6,    # N m, total drag torque
    "max_reynolds": 7,                              # largest bead Reynolds number of the step
    "min_relaxation_time": 8,                       # s, smallest drag relaxation time of the step
}
# per wall w (0-based): index 4 w + the entry; cumulative
WALL_MESH_PER_WALL = {"impacts": 1, "impulse_x": 2, "impulse_y": 3, "impulse_z": 4}   # count, N s
WALL_MESH_ROD_IMPACTS = "rod_impacts"        # index 4 N_walls + 1: rod impacts of all walls
# index 4 N_walls + the entry: the walls' time since the fix was defined (s) and their travel
# (move linear: |V| t in m; move rotate: the angle turned in rad; fixed walls: 0)
WALL_MESH_MOTION = {"wall_time": 2, "wall_travel": 3}

SCALARS = {"beadrod": "energy", "cfd/drag": None, "wall/mesh": "impacts_total"}
VECTOR_LENGTH = {"beadrod": len(BEADROD), "cfd/drag": len(CFD_DRAG)}   # wall/mesh: 4 N_walls + 3
STYLES = tuple(SCALARS)


def _style(style: str) -> str:
    if style not in SCALARS:
        raise ValueError(f"unknown fix style {style!r}{closest(style, SCALARS)}; named outputs exist for "
                         f"{', '.join(STYLES)}")
    return style


def names(style: str, n_walls: int = 1) -> list[str]:
    """Every output name of a fix style (the scalar's first, if it has one)."""
    scalar = [SCALARS[_style(style)]] if SCALARS[style] else []
    if style == "beadrod":
        return scalar + list(BEADROD)
    if style == "cfd/drag":
        return scalar + list(CFD_DRAG)
    return scalar + list(WALL_MESH_PER_WALL) + [WALL_MESH_ROD_IMPACTS] + list(WALL_MESH_MOTION)


def index(style: str, name: str, wall: int = 0, n_walls: int = 1) -> int | None:
    """The 1-based global-vector index of output ``name`` of a fix ``style``, or None for the
    fix's scalar. ``wall`` (0-based) and ``n_walls`` only for ``wall/mesh``."""
    if name == SCALARS[_style(style)]:
        return None
    if style == "wall/mesh":
        if not (isinstance(n_walls, int) and n_walls >= 1 and isinstance(wall, int) and 0 <= wall < n_walls):
            raise ValueError(f"wall must be 0..{n_walls - 1} for a fix wall/mesh of {n_walls} walls, got {wall!r}")
        if name == WALL_MESH_ROD_IMPACTS:
            return 4 * n_walls + 1
        if name in WALL_MESH_MOTION:
            return 4 * n_walls + WALL_MESH_MOTION[name]
        table, base = WALL_MESH_PER_WALL, 4 * wall
    else:
        table, base = (BEADROD if style == "beadrod" else CFD_DRAG), 0
    if name not in table:
        every = names(style, n_walls)
        raise ValueError(f"fix {style} has no output {name!r}{closest(name, every)}; its outputs: {', '.join(every)}")
    return base + table[name]


def ref(fix_id: str, style: str, name: str, wall: int = 0, n_walls: int = 1) -> str:
    """The thermo/variable reference of an output: ``f_ID[n]``, or ``f_ID`` for the scalar."""
    n = index(style, name, wall, n_walls)
    return f"f_{fix_id}" if n is None else f"f_{fix_id}[{n}]"


def extract(lmp, fix_id: str, style: str, name: str, wall: int = 0, n_walls: int = 1) -> float:
    """The current value of an output from a ``lammps.lammps`` object (global: the same on every rank)."""
    n = index(style, name, wall, n_walls)
    if n is None:
        return float(lmp.extract_fix(fix_id, 0, 0))
    return float(lmp.extract_fix(fix_id, 0, 1, n - 1))
