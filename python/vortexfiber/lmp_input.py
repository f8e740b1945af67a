"""The LAMMPS inputs the scenes write: the values of the fix beadrod guards, the dump columns, the
nozzle scene's input (:func:`nozzle_input`, the text of ``input_scripts/in.nozzle``) and a general
scene's (:func:`plan` of its groups, fixes and named output columns, :func:`input_text`)."""
from __future__ import annotations

import numpy as np

from . import materials, outputs

# Estimate of fix beadrod's accepted step for the scene's fiber (cotton, nu = 0), in units of
# l sqrt(rho/E) (l the rod length). The fix accepts up to 0.9 x the stable step of the axial
# mode, 0.896 l sqrt(rho/E) = 39.3 ns for the seed's 0.1 mm rods (its f_br[5];
# docs/fix_beadrod.md); the estimate stays 5 % below that.
STABLE_STEP_FACTOR = 0.85
# Guards of the scene (fix beadrod strain/max and speed/max; docs/nozzle_scene.md): a run that
# goes unstable stops with an error instead of finishing. A normal run of condition B reaches
# 2.2 % rod strain and 129 m/s (gas at most 87 m/s on the surrogate); 1000 m/s is about three
# times the speed of sound, which no air flow in the nozzle gives a fiber.
STRAIN_LIMIT = 0.05
SPEED_LIMIT = 1000.0
# the per-bead columns of the scenes' trajectory dumps
DUMP_COLUMNS = "id mol type diameter mass x y z vx vy vz omegax omegay omegaz fx fy fz"


# ------------------------------------------------------------------------------ the nozzle scene
# the fix outputs in the thermo columns (vortexfiber.outputs; walls: 0 housing, 1 spindle)
WALLS = ("housing", "spindle")
THERMO_OUTPUTS = " ".join(
    [outputs.ref("br", "beadrod", n) for n in ("energy", "dt_stable", "dt_stable_bending")]
    + [outputs.ref("drag", "cfd/drag", n) for n in ("force_x", "force_y", "force_z", "max_reynolds")]
    + [outputs.ref("wall", "wall/mesh", "impacts_total")]
    + [outputs.ref("wall", "wall/mesh", "impacts", w, len(WALLS)) for w in range(len(WALLS))])
# the index variables of the input and what they set
NOZZLE_VARIABLES = {
    "vf_beads": "atom style of the data file: bpm (bpm/sphere) or hybrid (hybrid bond sphere; Debian LAMMPS)",
    "data": "fiber data file (atom style vf_beads), bead 1 = head, last bead = free end",
    "field": "field grid for fix cfd/drag (default: the nozzle surrogate, NOT CFD)",
    "meshdir": "folder with housing.stl and spindle.stl (mm)",
    "dumpfile": "trajectory (custom dump, MDAnalysis format LAMMPSDUMP)",
    "finaldump": "final state (id x y z vx vy vz omegax omegay omegaz, full precision)",
    "dt": "time step (s); fix beadrod stops if it is above the stable step",
    "nsteps": "steps to run",
    "dumpevery": "steps between dump frames",
    "thermoevery": "steps between thermo lines",
    "nhead": "beads 1..nhead: the head, drawn with the yarn (fix move)",
    "vdraw": "drawing speed (m/s) along -y",
    "g": "gravity (m/s^2) along -y",
    "E": "fiber Young's modulus (Pa)",
    "nu": "fiber Poisson's ratio",
    "drag": "fix cfd/drag law (paper = seed eq. 26-29, for Re_p ~ 20)",
    "torque": "rotational drag torque (seed eq. 30)",
    "friction": "fiber-wall Coulomb friction",
    "wallmodel": "fix wall/mesh model (impulse or hertz)",
    "dtcheck": "fix beadrod dtcheck (error, warn, auto)",
    "cutoff": "ghost cutoff, > 1.2 x rod length (fix beadrod); the neighbor skin is half of it",
    "strainmax": "rod strain that stops the run as unstable (fix beadrod strain/max; none: off)",
    "vmax": "bead speed (m/s) that stops the run as unstable (fix beadrod speed/max; none: off)",
}

# the drag line (NozzleScene.drag_extra appends keywords to it)
NOZZLE_DRAG = "fix drag free cfd/drag ${field} drag ${drag} torque ${torque} outside still"
NOZZLE_BODY = """
units si
if "${vf_beads} == hybrid" then "atom_style hybrid bond sphere" else "atom_style bpm/sphere"
atom_modify map array
boundary f m f
comm_modify cutoff ${cutoff} vel yes
read_data ${data}
bond_style zero
bond_coeff *
neighbor $(v_cutoff/2) nsq

group head id 1:${nhead}
group free subtract all head
variable nend equal count(all)
variable endx equal x[${nend}]
variable endy equal y[${nend}]
variable endz equal z[${nend}]
variable endv equal sqrt(vx[${nend}]^2+vy[${nend}]^2+vz[${nend}]^2)

# elastic bead-rod fiber on all beads; the head beads are moved with the yarn, the rest integrated
fix br all beadrod ${E} nu ${nu} dtcheck ${dtcheck} strain/max ${strainmax} speed/max ${vmax}
fix draw head move linear 0.0 $(-v_vdraw) 0.0
if "${vf_beads} == hybrid" then "fix nve free nve/sphere" else "fix nve free nve/bpm/sphere"
fix grav free gravity ${g} vector 0 -1 0
NOZZLE_DRAG
fix wall free wall/mesh ${meshdir}/housing.stl ${meshdir}/spindle.stl units mm model ${wallmodel} friction ${friction}

# the trajectory: the text of dump custom (sorted by id, %.9g), written faster (docs/fix_trajectory.md)
fix traj all trajectory ${dumpevery} ${dumpfile} DUMP_COLUMNS digits 9
timestep ${dt}
thermo_style custom step time THERMO_OUTPUTS v_endx v_endy v_endz v_endv
thermo_modify format float %.6g norm no
thermo ${thermoevery}
run ${nsteps}
write_dump all custom ${finaldump} id x y z vx vy vz omegax omegay omegaz modify sort id format float %.17g
print "NOZZLE_SCENE_DONE steps ${nsteps} impacts $(f_wall) free end at $(v_endx:%.6g) $(v_endy:%.6g) $(v_endz:%.6g) m"
""".replace("DUMP_COLUMNS", DUMP_COLUMNS).replace("THERMO_OUTPUTS", THERMO_OUTPUTS).replace("NOZZLE_DRAG", NOZZLE_DRAG)



# the same scene in the dialect of LIGGGHTS 3.8.0 (vortexfiber-liggghts; docs/engines.md): beads of
# atom_style hybrid molecular sphere (the data file of hybrid bond sphere), zero-stiffness harmonic
# bonds, no $(...) (equal-style variables), write_dump formats for every column
NOZZLE_BODY_LIGGGHTS = """
units si
atom_style hybrid molecular sphere
atom_modify map array sort 0 0
boundary f m f
read_data ${data}
bond_style harmonic
bond_coeff * 0.0 0.0
communicate single cutoff ${cutoff} vel yes
variable skin equal ${cutoff}/2
neighbor ${skin} nsq

group head id <> 1 ${nhead}
group free subtract all head
variable nend equal count(all)
variable endx equal x[${nend}]
variable endy equal y[${nend}]
variable endz equal z[${nend}]
variable endv equal sqrt(vx[${nend}]^2+vy[${nend}]^2+vz[${nend}]^2)
variable drawvy equal -${vdraw}

# elastic bead-rod fiber on all beads; the head beads are moved with the yarn, the rest integrated
fix br all beadrod ${E} nu ${nu} dtcheck ${dtcheck} strain/max ${strainmax} speed/max ${vmax}
fix draw head move linear 0.0 ${drawvy} 0.0
fix nve free nve/sphere
fix grav free gravity ${g} vector 0 -1 0
NOZZLE_DRAG
fix wall free wall/mesh ${meshdir}/housing.stl ${meshdir}/spindle.stl units mm model ${wallmodel} friction ${friction}

fix traj all trajectory ${dumpevery} ${dumpfile} DUMP_COLUMNS digits 9
timestep ${dt}
thermo_style custom step time THERMO_OUTPUTS v_endx v_endy v_endz v_endv
thermo_modify format float %.6g norm no
thermo ${thermoevery}
run ${nsteps}
write_dump all custom ${finaldump} id x y z vx vy vz omegax omegay omegaz modify sort id format "%dFINAL_FLOATS"
variable impacts equal f_wall
print "NOZZLE_SCENE_DONE steps ${nsteps} impacts ${impacts} free end at ${endx} ${endy} ${endz} m"
""".replace("DUMP_COLUMNS", DUMP_COLUMNS).replace("THERMO_OUTPUTS", THERMO_OUTPUTS).replace(
    "NOZZLE_DRAG", NOZZLE_DRAG).replace("FINAL_FLOATS", " %.17g" * 9)
ENGINES = ("lammps", "liggghts")   # the dialects of the nozzle input
_LIGGGHTS_DATA = "fiber data file (atom style hybrid bond sphere), bead 1 = head, last bead = free end"


def nozzle_input(values: dict[str, object], drag_extra: str = "", engine: str = "lammps") -> str:
    """The nozzle scene's input with ``values`` (one for each of :data:`NOZZLE_VARIABLES`) as the
    defaults of its ``index`` variables (``-var NAME VALUE`` on the lmp command line still
    overrides them); ``drag_extra``: keywords appended to the fix cfd/drag line. ``engine``:
    "lammps" (PyPI and Debian LAMMPS) or "liggghts" (LIGGGHTS 3.8.0, beads always hybrid, no
    ``vf_beads`` variable)."""
    if engine not in ENGINES:
        raise ValueError(f"engine must be one of {', '.join(ENGINES)}, got {engine!r}")
    if engine == "liggghts":
        run_line = "# then: cd run_B && vortexfiber-liggghts -in in.nozzle   (or -var NAME VALUE to change a default)"
        last = "# vortexfiber-liggghts is Debian's LIGGGHTS 3.8.0 with the vortexfiber fixes (docs/engines.md)."
    else:
        run_line = "# then: cd run_B && lmp -in in.nozzle            (or -var NAME VALUE to change a default)"
        last = "# The vortexfiber plug-in is autoloaded by the lmp of the installed package."
    head = [
        "# Fiber in a vortex-spinning nozzle (seed sections 2.4, 3.2; docs/nozzle_scene.md).",
        "# Written by vortexfiber.scene; make the data file, field grid and walls it reads with",
        "#   python -m vortexfiber scene --condition B --out run_B" + (" --engine liggghts" if engine == "liggghts" else ""),
        run_line,
        last,
    ]
    names = [k for k in NOZZLE_VARIABLES if engine == "lammps" or k != "vf_beads"]
    width = max(len(f"variable {k} index {values[k]}") for k in names)
    for k in names:
        line = f"variable {k} index {values[k]}"
        what = NOZZLE_VARIABLES[k] if (engine, k) != ("liggghts", "data") else _LIGGGHTS_DATA
        head.append(f"{line:<{width}}  # {what}")
    text = "\n".join(head) + "\n" + (NOZZLE_BODY_LIGGGHTS if engine == "liggghts" else NOZZLE_BODY)
    if drag_extra.strip():
        text = text.replace(NOZZLE_DRAG, f"{NOZZLE_DRAG} {drag_extra.strip()}")
    return text


# ------------------------------------------------------------------------------ a general scene
def plan(sc, fibers, mat_list, mat_names, sets) -> dict:
    """Groups, fixes and output columns of the input."""
    first_id, held, ident = [], [], 1
    for f, s in zip(fibers, sets):
        first_id.append(ident)
        fs = sc.fibers[s - 1]
        ends = []
        n = len(f.points)
        for which, e in (("first", fs.first_end), ("last", fs.last_end)):
            if e.hold == "free":
                continue
            lo, hi = (ident, ident + e.beads - 1) if which == "first" else (ident + n - e.beads, ident + n - 1)
            ends.append({"end": which, "hold": e.hold, "ids": [lo, hi],
                         "velocity": [float(v) for v in (e.velocity if e.hold == "drawn" else (0, 0, 0))]})
        held.append(ends)
        ident += n
    several = len(mat_list) > 1
    br = [(f"br_{n}" if several else "br", f"fibers_{n}" if several else "all", n, m)
          for n, m in zip(mat_names, mat_list)]
    # one fix wall/mesh per distinct contact setting (and material): walls alike share a fix
    wall_fixes = []
    for mname, m in zip(mat_names, mat_list):
        groups: dict[str, list[int]] = {}
        for i, w in enumerate(sc.walls):
            groups.setdefault(w.keywords(m), []).append(i)
        for kw, idx in groups.items():
            fid = "wall" if len(groups) == 1 else "wall_" + "_".join(sc.walls[i].name for i in idx)
            wall_fixes.append({"id": fid + (f"_{mname}" if several else ""), "material": mname,
                               "group": f"free_{mname}" if several else "free", "walls": idx, "keywords": kw})
    outs = []   # (label, ref, fix id, style, name, wall, n_walls)

    def add(label, fid, style, name, wall=0, n_walls=1):
        outs.append((label, outputs.ref(fid, style, name, wall, n_walls), fid, style, name, wall, n_walls))

    requested = list(sc.thermo)
    defaults = ["max_strain", "dt_stable"] + (["force_x", "force_y", "force_z", "max_reynolds"] if sc.field else []) \
        + (["impacts_total"] if sc.walls else [])
    by_style = {n: s for s in outputs.STYLES for n in outputs.names(s)}
    wall_names = [w.name for w in sc.walls]
    for item in dict.fromkeys(defaults + requested):
        wall_sel, name = (item.split(".", 1) if "." in item else (None, item))
        if name not in by_style:
            raise ValueError(f"unknown output {item!r}{materials.closest(name, by_style)}; outputs: "
                             f"{', '.join(by_style)} (a wall's as WALL.impacts)")
        style = by_style[name]
        if wall_sel is not None and (style != "wall/mesh" or wall_sel not in wall_names):
            raise ValueError(f"output {item!r}: {wall_sel!r} is not a wall of the scene "
                             f"({', '.join(wall_names) or 'none'}){materials.closest(wall_sel, wall_names)}")
        if wall_sel is not None and name not in outputs.WALL_MESH_PER_WALL:
            raise ValueError(f"output {item!r}: {name} counts all walls of a fix; a single wall has "
                             f"{', '.join(outputs.WALL_MESH_PER_WALL)}")
        if style == "beadrod":
            for fid, _, mname, _ in br:
                add(name if not several else f"{mname}.{name}", fid, style, name)
        elif style == "cfd/drag":
            if sc.field is None:
                raise ValueError(f"output {item!r}: the scene has no field (no fix cfd/drag)")
            add(name, "drag", style, name)
        else:
            if not sc.walls:
                raise ValueError(f"output {item!r}: the scene has no walls (no fix wall/mesh)")
            for wf in wall_fixes:
                if name in ("impacts_total", "rod_impacts", *outputs.WALL_MESH_MOTION):
                    add(name if len(wall_fixes) == 1 else f"{wf['id']}.{name}", wf["id"], style,
                        name, 0, len(wf["walls"]))
                    continue
                for j, i in enumerate(wf["walls"]):
                    if wall_sel in (None, wall_names[i]):
                        label = f"{wall_names[i]}.{name}" + (f".{wf['material']}" if several else "")
                        add(label, wf["id"], style, name, j, len(wf["walls"]))
    return {"first_id": first_id, "held": held, "beadrod": br, "wall_fixes": wall_fixes, "outputs": outs}


def input_text(sc, lay: dict, fibers, mat_list, mat_names, dt: float, nsteps: int, dump_every: int,
               thermo_every: int) -> str:
    """The text of ``in.scene``."""
    from . import plugin_path

    try:
        plugin = str(plugin_path())
    except FileNotFoundError:
        plugin = "<python -m vortexfiber plugin-path>"
    cutoff = 3 * max(float(f.rod_lengths.max()) for f in fibers)
    L = [f"# vortexfiber scene {sc.name!r}: written by vortexfiber.general (docs/scene.md).",
         "# Run in this folder:  lmp -in in.scene   (or mpirun -np 2 lmp -in in.scene; -var nsteps N to change the",
         "# number of steps). The lmp of the vortexfiber environment loads the plug-in by itself; with another",
         f"# LAMMPS binary add:  plugin load {plugin}",
         f"variable nsteps index {nsteps}",
         "",
         "units si",
         f"atom_style {sc.atom_style}",
         "atom_modify map array",
         "boundary m m m",
         f"comm_modify cutoff {cutoff:.6g} vel yes      # ghost cutoff > 1.2 x the longest rod (fix beadrod)",
         "read_data fibers.data",
         "bond_style zero",
         "bond_coeff *"]
    if sc.fiber_contact:
        L += ["",
              "# bead-bead contact between fibers (LAMMPS pair_style granular); bonded neighbours excluded: fix",
              "# beadrod holds them; beads of another fiber can pass between beads where rods are longer than",
              "# the bead diameter",
              "special_bonds lj 0.0 1.0 1.0 coul 0.0 1.0 1.0",
              "pair_style granular"]
        for k, m in enumerate(mat_list, 1):
            L.append(f"pair_coeff {k} {k} hertz/material {m.youngs:g} {sc.contact_restitution:g} {m.poisson:g} "
                     f"tangential mindlin NULL 1.0 {sc.contact_friction:g} damping tsuji")
        # neighbour bins of two rod lengths: bins of the pair cutoff (a bead diameter) would fill
        # a box of centimetres with about 1e9 of them. No spatial sorting of the atoms: the data
        # file stores them fiber by fiber, so a rod's beads are neighbours in memory, which fix
        # beadrod's loops over rods need; sorting into bins scatters them (1000 fibers: about
        # 20 % slower per step, docs/performance.md)
        L += [f"neighbor {0.5 * max(m.diameter for m in mat_list):.6g} bin",
              f"neigh_modify every 1 delay 0 check yes binsize {2 * cutoff / 3:.6g}",
              "atom_modify sort 0 0.0"]
    else:
        L.append(f"neighbor {cutoff / 2:.6g} nsq")
    L += ["", "# fibers: molecule ID = fiber number, atom type = material"]
    for n, f in enumerate(fibers, start=1):
        a = lay["first_id"][n - 1]
        L.append(f"#   fiber {n}: atoms {a}:{a + len(f.points) - 1}")
    several = len(mat_list) > 1
    if several:
        for k, n in enumerate(mat_names, 1):
            L.append(f"group fibers_{n} type {k}")
    # held ends: one group (and fix move) per hold velocity, so many fibers need few groups
    by_velocity: dict[tuple, list] = {}
    for n, ends in enumerate(lay["held"], start=1):
        for e in ends:
            by_velocity.setdefault((e["hold"], tuple(e["velocity"])), []).append((n, e))
    held_groups = []
    for k, ((hold, vel), ends) in enumerate(by_velocity.items(), start=1):
        g = hold if sum(h == hold for h, _ in by_velocity) == 1 else f"{hold}{k}"
        held_groups.append((g, vel))
        which = ", ".join(f"fiber {n} {e['end']} end" for n, e in ends)
        ranges = " ".join(f"{e['ids'][0]}:{e['ids'][1]}" for _, e in ends)
        L.append(f"group {g} id {ranges}      # {which}")
    if held_groups:
        L += [f"group held union {' '.join(g for g, _ in held_groups)}", "group free subtract all held"]
    else:
        L.append("group free union all")
    if several:
        for n in mat_names:
            L.append(f"group free_{n} intersect free fibers_{n}")
    L += ["", "# elastic bead-rod fibers (one fix beadrod per material); held beads moved by fix move, the rest"
              " integrated"]
    for fid, grp, _, m in lay["beadrod"]:
        L.append(f"fix {fid} {grp} beadrod {m.youngs:g} nu {m.poisson:g} dtcheck {sc.dtcheck} "
                 f"strain/max {sc.strain_max:g} speed/max {sc.speed_max:g}")
    for g, vel in held_groups:
        L.append(f"fix move_{g} {g} move linear " + " ".join(f"{v:.9g}" for v in vel))
    L.append("fix nve free " + ("nve/bpm/sphere" if sc.atom_style == "bpm/sphere" else "nve/sphere"))
    gvec = np.asarray(sc.gravity, float)
    if np.linalg.norm(gvec) > 0:
        gn = float(np.linalg.norm(gvec))
        L.append(f"fix grav free gravity {gn:.9g} vector " + " ".join(f"{c / gn:.9g}" for c in gvec))
    if sc.field is not None:
        L.append(f"fix drag free cfd/drag field.vtk drag {sc.field.drag} torque {sc.field.torque} "
                 f"outside {sc.field.outside}")
    for wf in lay["wall_fixes"]:
        files = " ".join(f"walls/{sc.walls[i].name}.stl" for i in wf["walls"])
        L.append(f"fix {wf['id']} {wf['group']} wall/mesh {files} {wf['keywords']}")
    refs = " ".join(dict.fromkeys(r for _, r, *_ in lay["outputs"]))
    L += ["",
          f"# thermo columns: {', '.join(label for label, *_ in lay['outputs'])} (docs/outputs.md)",
          f"fix traj all trajectory {dump_every} fibers.dump {DUMP_COLUMNS} digits 9",
          f"timestep {dt:.6g}",
          f"thermo_style custom step time {refs}",
          "thermo_modify format float %.9g norm no",
          f"thermo {thermo_every}",
          "run ${nsteps}",
          "write_dump all custom final.dump id mol x y z vx vy vz modify sort id format float %.17g",
          'print "SCENE_DONE steps ${nsteps}"']
    return "\n".join(L) + "\n"
