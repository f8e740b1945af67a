"""The LAMMPS input of a general scene (:mod:`vortexfiber.general`, docs/scene.md): its groups,
fixes and named output columns (:func:`plan`), the input text (:func:`input_text`) and the
written scene's run (:class:`SceneFiles`)."""
from __future__ import annotations

import json
import os
import pathlib
from dataclasses import dataclass

import numpy as np

from . import materials, outputs
from .scene import DUMP_COLUMNS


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
                if name in ("impacts_total", "rod_impacts"):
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
         "atom_style bpm/sphere",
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
        L += [f"neighbor {0.5 * max(m.diameter for m in mat_list):.6g} bin",
              "neigh_modify every 1 delay 0 check yes"]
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
    L.append("fix nve free nve/bpm/sphere")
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
          f"dump traj all custom {dump_every} fibers.dump {DUMP_COLUMNS}",
          "dump_modify traj sort id format float %.9g",
          f"timestep {dt:.6g}",
          f"thermo_style custom step time {refs}",
          "thermo_modify format float %.9g norm no",
          f"thermo {thermo_every}",
          "run ${nsteps}",
          "write_dump all custom final.dump id mol x y z vx vy vz modify sort id format float %.17g",
          'print "SCENE_DONE steps ${nsteps}"']
    return "\n".join(L) + "\n"


@dataclass
class SceneFiles:
    """A written general scene."""

    folder: pathlib.Path
    input: pathlib.Path
    data: pathlib.Path
    meta: pathlib.Path

    def info(self) -> dict:
        return json.loads(self.meta.read_text())

    def run(self, nsteps: int | None = None, nprocs: int = 1, screen: bool = False, progress=None) -> dict:
        """Run the scene (1 rank: in this process; more: ``lmp`` under mpirun). ``progress``: the
        progress line while it runs (:mod:`vortexfiber.progress`; default: on a terminal)."""
        from . import progress as vf_progress, run as vf_run

        info = self.info()
        var = {} if nsteps is None else {"nsteps": int(nsteps)}
        display = vf_progress.for_run(False if screen else progress,
                                      info["run"]["nsteps"] if nsteps is None else nsteps, info["run"]["dt"],
                                      info["name"])
        values: dict[str, float] = {}
        if nprocs == 1:
            cwd = os.getcwd()
            os.chdir(self.folder)       # the input names its files relative to its folder
            lmp = vf_run.lammps(screen=screen, log="log.lammps", extra_args=("-nonbuf",) if display else ())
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
            from .demo import thermo_table

            vf_run.run_script(self.input, var, nprocs=nprocs, cwd=self.folder, progress=display)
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
