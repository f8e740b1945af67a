"""Command line: ``python -m vortexfiber plugin-path | run SCRIPT | demo | scene | run-scene FILE | sweep | cfd | meshes |
vtk FOLDER``.

Every argument is checked before anything is written; a bad one ends the command with one
line ``vortexfiber <command>: error: ...`` and exit code 2 (argparse's convention). A failure
while running (LAMMPS stops, an unreadable result) ends it with ``... error: ...`` and exit
code 1; a missing OpenFOAM where a CFD field must be computed, with exit code 3."""
from __future__ import annotations

import argparse
import math
import pathlib
import sys


def _whole_number(minimum: int):
    """An argparse type: a whole number >= ``minimum``."""
    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r} is not a whole number") from None
        if value < minimum:
            raise argparse.ArgumentTypeError(f"must be >= {minimum}, got {value}")
        return value
    return parse


_whole_number_at_least_1 = _whole_number(1)
_whole_number_at_least_0 = _whole_number(0)


def _positive_float(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number") from None
    if not (value > 0 and math.isfinite(value)):
        raise argparse.ArgumentTypeError(f"must be a finite number > 0, got {text}")
    return value


def _condition(text: str) -> str:
    from .geometry import CONDITIONS

    if text not in CONDITIONS:
        raise argparse.ArgumentTypeError(f"unknown nozzle condition {text!r}: choose from {''.join(CONDITIONS)}")
    return text


def _conditions(text: str) -> str:
    from .sweep import check_conditions

    try:
        return "".join(check_conditions(text))
    except ValueError as e:
        raise argparse.ArgumentTypeError(str(e)) from None


def _field(text: str) -> str:
    """--field: cfd, surrogate or an existing file."""
    if text in ("cfd", "surrogate") or pathlib.Path(text).is_file():
        return text
    raise argparse.ArgumentTypeError(f"{text!r} is not 'cfd', 'surrogate' or an existing field file")


def _default_field(field: str | None, condition: str, sub_parser: argparse.ArgumentParser) -> str:
    """No --field: the CFD field where one exists; never start a CFD run nobody asked for."""
    if field is not None:
        return field
    from . import cfd

    if cfd.field_available(condition):
        return "cfd"
    sub_parser.error(f"no CFD field for condition {condition} yet: compute it with 'python -m vortexfiber cfd "
                     f"--condition {condition}' (OpenFOAM, about 10 min on 2 cores), or pass --field cfd to compute "
                     f"it now, --field FILE for your own, or --field surrogate (not CFD)")


def _progress(args: argparse.Namespace) -> bool | None:
    """--quiet: no progress display; else the default (on a terminal only)."""
    return False if args.quiet else None


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="vortexfiber", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="cmd", required=True)
    sub.add_parser("plugin-path", help="print the plug-in's path for 'plugin load'")
    p_run = sub.add_parser("run", help="run a LAMMPS input script with the plug-in")
    p_run.add_argument("script")
    p_run.add_argument("-np", type=_whole_number_at_least_1, default=1, help="MPI ranks (>= 1)")
    p_run.add_argument("-var", nargs=2, action="append", default=[], metavar=("NAME", "VALUE"))
    p_run.add_argument("--engine", choices=("pypi", "debian", "liggghts"), default="pypi",
                       help="pypi: the lmp of this environment with the plug-in; debian: vortexfiber-lmp on Debian's "
                            "LAMMPS; liggghts: vortexfiber-liggghts on Debian's LIGGGHTS (docs/engines.md)")
    p_demo = sub.add_parser("demo", help="run the demo and write its results and plots")
    p_demo.add_argument("--out", default="vortexfiber-demo", help="output folder (new or empty)")
    p_demo.add_argument("--force", action="store_true",
                        help="use a non-empty --out: remove the older scene and results in it first")
    p_scene = sub.add_parser("scene", help="write the nozzle scene's input, data file, field grid and walls")
    p_scene.add_argument("--condition", type=_condition, default="B", help="nozzle condition A-G (seed Table 3)")
    p_scene.add_argument("--out", default="nozzle-scene", help="output folder (new or empty)")
    p_scene.add_argument("--force", action="store_true",
                         help="use a non-empty --out: remove the older scene and run results in it first")
    p_scene.add_argument("--template", action="store_true", help="print the static in.nozzle and exit")
    p_scene.add_argument("--atom-style", choices=("bpm", "hybrid"), default=None,
                         help="beads as atom_style bpm/sphere (default for --engine lammps) or hybrid bond sphere (runs "
                              "on Debian's LAMMPS too: vortexfiber-lmp; the only one on LIGGGHTS; docs/engines.md)")
    p_scene.add_argument("--engine", choices=("lammps", "liggghts"), default="lammps",
                         help="the input's dialect: lammps (PyPI and Debian LAMMPS) or liggghts (Debian's LIGGGHTS "
                              "3.8.0, vortexfiber-liggghts; beads hybrid; docs/engines.md)")
    p_gen = sub.add_parser("run-scene", help="write and run a general scene from a TOML scene file (docs/scene.md)")
    p_gen.add_argument("file", help="scene file (.toml)")
    p_gen.add_argument("--out", default=None, help="output folder (new or empty; default <file stem>-run)")
    p_gen.add_argument("--force", action="store_true",
                       help="use a non-empty --out: remove the older scene's files in it first")
    p_gen.add_argument("-np", type=_whole_number_at_least_1, default=1, help="MPI ranks (>= 1)")
    p_gen.add_argument("--steps", type=_whole_number_at_least_1, default=None,
                       help="steps to run (default: the scene's duration)")
    p_gen.add_argument("--write-only", action="store_true", help="write the scene's files, do not run it")
    p_gen.add_argument("--engine", choices=("pypi", "debian"), default="pypi",
                       help="debian: run with vortexfiber-lmp (the scene file needs atom_style = 'hybrid bond sphere')")
    p_gen.set_defaults(parser=p_gen)
    p_sweep = sub.add_parser("sweep", help="run the nozzle scene for several conditions, one process each (or one "
                                           "MPI partition each, --mpi)")
    p_sweep.add_argument("--conditions", type=_conditions, default="ABCDEFG",
                         help="conditions to run, each once (default ABCDEFG)")
    p_sweep.add_argument("--out", default="vortexfiber-sweep", help="output folder (new or empty)")
    p_sweep.add_argument("--force", action="store_true",
                         help="use a non-empty --out: remove the older sweep's results in it first")
    p_sweep.add_argument("--jobs", type=_whole_number_at_least_1, default=2,
                         help="processes at a time (>= 1); with --mpi: the analysis processes after the MPI job")
    p_sweep.add_argument("--mpi", type=_whole_number_at_least_1, default=None, metavar="N",
                         help="run LAMMPS as one MPI job of N partitions of one rank (mpirun -np N lmp -partition "
                              "Nx1; 1 <= N <= the number of runs), on the machines mpirun reaches, with the same "
                              "results; its driver is written to OUT/partitions; the progress shows the finished "
                              "runs only (docs/nozzle_scene.md)")
    p_sweep.add_argument("--duration", type=_positive_float, default=None, help="simulated time (s)")
    p_sweep.add_argument("--realisations", type=_whole_number_at_least_1, default=1,
                         help="runs per condition, each with its initial shape perturbed (default 1)")
    p_sweep.add_argument("--first-realisation", type=_whole_number_at_least_0, default=0, metavar="K",
                         help="number the realisations from K (default 0): a second sweep with K = the first's "
                              "--realisations extends its ensembles with new perturbations ('study' merges them)")
    p_sweep.add_argument("--perturbation", choices=("bow", "beads"), default="bow",
                         help="bow: realisation k turns the initial bow by k x delta degrees; beads: every free "
                              "bead moved by delta metres in a random transverse direction (docs/observables.md)")
    p_sweep.add_argument("--delta", type=_positive_float, default=None,
                         help="size of the perturbation (default 1e-5 deg for bow, 1e-9 m for beads)")
    p_sweep.add_argument("--seed", type=_whole_number_at_least_0, default=0, help="random seed (beads, bootstrap)")
    p_sweep.add_argument("--cfd-dir", default=None, metavar="DIR",
                         help="with --field cfd: the CFD folders are DIR/cfd-<condition> (default ./cfd-<condition>; "
                              "the shipped field of B is used where it applies)")
    for p in (p_demo, p_scene, p_sweep):
        p.add_argument("--preset", choices=("default", "fast", "accurate"), default="default",
                       help="speed/accuracy preset: fast (52 rods, 0.38x the time, first amplitude about 23 %% "
                            "off: quick looks), accurate (210 rods, 3.9x); docs/performance.md")
        p.add_argument("--field", type=_field, default=None if p is not p_sweep else "surrogate",
                       metavar="cfd|surrogate|FILE",
                       help="flow field: cfd (shipped for B, else the one computed before in cfd-<condition>, else "
                            "computed now with OpenFOAM), surrogate (NOT CFD) or a file (.npz from 'cfd', field grid "
                            ".vtk, or a CFD export to resample); default " +
                            ("surrogate" if p is p_sweep else "cfd where a CFD field exists, else an error saying how "
                             "to make one"))
    p_cfd = sub.add_parser("cfd", help="compute a nozzle's steady flow with OpenFOAM and export its field grid")
    p_cfd.add_argument("--condition", type=_condition, default="B", help="nozzle condition A-G (seed Table 3)")
    p_cfd.add_argument("--mesh", default="medium", choices=["coarse", "medium", "fine", "extrafine"])
    p_cfd.add_argument("--np", type=_whole_number_at_least_1, default=2, help="MPI ranks")
    p_cfd.add_argument("--out", default=None, help="output folder (default cfd-<condition>)")
    p_cfd.add_argument("--jet-speed", type=_positive_float, default=None,
                       help="jet inflow speed (m/s), default calibrated")
    p_cfd.add_argument("--iterations", type=_whole_number_at_least_1, default=None,
                       help="SIMPLE iterations (default per mesh)")
    p_cfd.add_argument("--average-last", type=_whole_number_at_least_1, default=None, metavar="N",
                       help="average the last N iterations into the exported mean field (default 200 coarse, "
                            "500 medium and fine, at most half the iterations)")
    p_cfd.add_argument("--jet-exit-level", type=int, default=3, choices=[3, 4, 5],
                       help="refinement level of the jets' last 0.6 mm and first 0.6 mm in the chamber (default 3, "
                            "the jets' own; 4 halves the cells there, docs/cfd.md)")
    p_cfd.add_argument("--wall-band-level", type=int, default=3, choices=[0, 3, 4],
                       help="refinement level of a 0.15 mm band along the twist chamber's and the cone's walls "
                            "(default 3, as the shipped field; 0: no band, the earlier meshes; docs/cfd.md)")
    p_cfd.add_argument("--wall-function", default="standard", choices=["standard", "spalding"],
                       help="the wall law for nut: standard (nutkWallFunction, laminar below y+ = 11, log law "
                            "above) or spalding (nutUSpaldingWallFunction, one law for every y+; docs/cfd.md)")
    p_cfd.add_argument("--initial-from", default=None, metavar="DIR",
                       help="start from the solution of a finished 'cfd' folder of the same nozzle on another mesh "
                            "(mapFields), e.g. the fine mesh from the medium one")
    p_cfd.add_argument("--more", type=_whole_number_at_least_1, default=None, metavar="N",
                       help="continue the finished case in --out by N iterations (at least 200) in a new averaging "
                            "window; the previous window's field, summary and figures move to OUT/window-<n>; "
                            "each call adds a window (an interrupted one is resumed)")
    for p in (p_demo, p_gen, p_sweep, p_cfd):
        p.add_argument("--quiet", action="store_true",
                       help="no progress display (it is shown only on a terminal anyway; docs/progress.md)")
    p_mesh = sub.add_parser("meshes", help="regenerate the nozzle STL walls of conditions A-G")
    p_mesh.add_argument("--out", default="meshes", help="output folder")
    p_vtk = sub.add_parser("vtk", help="write a run scene folder's ParaView files (fibers over time, walls, field)")
    p_vtk.add_argument("folder", help="a scene folder that has been run (scene.json, dump)")
    p_vtk.add_argument("--out", default=None, help="output folder (default FOLDER/paraview)")
    p_vtk.add_argument("--force", action="store_true", help="write into an --out that holds other files")
    p_study = sub.add_parser("study", help="judge the seed's statements on conditions A-G on an ensemble sweep")
    p_study.add_argument("folders", nargs="+", metavar="FOLDER",
                         help="sweep folders (sweep.json) of 'sweep --realisations N'; several are merged by condition")
    p_study.add_argument("--figures", default=None, metavar="DIR",
                         help="also write the wrap angle and amplitude per cycle of the seed's groups (H, D, theta) here")
    args = parser.parse_args(argv)
    sub_parser = {"run": p_run, "demo": p_demo, "scene": p_scene, "sweep": p_sweep, "cfd": p_cfd,
                  "meshes": p_mesh, "vtk": p_vtk, "study": p_study}.get(args.cmd)
    try:
        return _command(args, sub_parser)
    except (ValueError, OSError, RuntimeError) as e:      # a failure while running: one clean message
        first = str(e).strip().splitlines()
        print(f"vortexfiber {args.cmd}: error: {first[0] if first else type(e).__name__}", file=sys.stderr)
        if len(first) > 1:
            print("\n".join(first[1:]), file=sys.stderr)
        return 1


def _command(args: argparse.Namespace, sub_parser: argparse.ArgumentParser | None) -> int:
    if args.cmd == "plugin-path":
        from . import plugin_path

        print(plugin_path())
        return 0
    if args.cmd == "run":
        from .run import run_script

        if not pathlib.Path(args.script).is_file():
            sub_parser.error(f"LAMMPS input script {args.script} does not exist")
        proc = run_script(args.script, dict(args.var), nprocs=args.np, check=False, engine=args.engine)
        sys.stdout.write(proc.stdout)
        sys.stderr.write(proc.stderr)
        return proc.returncode
    if args.cmd == "demo":
        from . import scene
        from .demo import run_demo

        try:
            scene.check_folder(args.out, args.force)
        except FileExistsError as e:
            sub_parser.error(str(e))
        run_demo(pathlib.Path(args.out), force=args.force, field_source=_default_field(args.field, "B", sub_parser),
                 **scene.preset(args.preset), progress=_progress(args))
        return 0
    if args.cmd == "scene":
        from . import scene

        if args.template:
            sys.stdout.write(scene.template())
            return 0
        try:
            field = _default_field(args.field, args.condition, sub_parser)
            if args.atom_style is None:
                args.atom_style = "hybrid" if args.engine == "liggghts" else "bpm"
            sc = scene.NozzleScene(condition=args.condition, field_source=field, **scene.preset(args.preset),
                                   atom_style="bpm/sphere" if args.atom_style == "bpm" else "hybrid bond sphere",
                                   engine=args.engine)
            scene.check_folder(args.out, args.force)
        except (ValueError, FileExistsError) as e:
            sub_parser.error(str(e))
        files = scene.write(args.out, sc, force=args.force)
        lmp = {"bpm": "lmp", "hybrid": "lmp (or vortexfiber-lmp)"}[args.atom_style]
        if args.engine == "liggghts":
            lmp = "vortexfiber-liggghts"
        print(f"wrote {files.input}, {files.data}, {files.field}, {files.meshdir}/; run: cd {files.folder} && {lmp} -in "
              f"{files.input.name}")
        return 0
    if args.cmd == "run-scene":
        from . import scene, scenefile

        sub_parser = args.parser
        out = args.out or f"{pathlib.Path(args.file).stem}-run"
        try:
            sc = scenefile.load(args.file)
            scene.check_folder(out, args.force)
        except (ValueError, FileNotFoundError, FileExistsError) as e:
            sub_parser.error(str(e))
        try:
            files = sc.write(out, force=args.force)
        except (ValueError, FileNotFoundError) as e:     # placement, files: still before LAMMPS
            sub_parser.error(str(e))
        if args.write_only:
            print(f"wrote {files.input}; run: cd {files.folder} && lmp -in {files.input.name}")
            return 0
        res = files.run(nsteps=args.steps, nprocs=args.np, progress=_progress(args), engine=args.engine)
        shown = ", ".join(f"{k} {v:.6g}" for k, v in res["outputs"].items())
        print(f"{files.folder}: {res['step']} steps, {len(res['ids'])} beads; {shown}")
        return 0
    if args.cmd == "sweep":
        from . import scene
        from .sweep import check_sweep, run_sweep

        extra = {} if args.duration is None else {"duration": args.duration}
        extra.update(realisations=args.realisations, first_realisation=args.first_realisation,
                     perturbation=args.perturbation, delta=args.delta,
                     seed=args.seed, field_source=args.field, **scene.preset(args.preset))
        if args.cfd_dir is not None:
            extra["cfd_root"] = args.cfd_dir
        try:
            check_sweep(args.out, args.conditions, args.jobs, args.force, mpi=args.mpi, **extra)
        except (ValueError, FileExistsError) as e:
            sub_parser.error(str(e))
        run_sweep(args.out, args.conditions, jobs=args.jobs, force=args.force, progress=_progress(args), mpi=args.mpi,
                  **extra)
        return 0
    if args.cmd == "cfd":
        from . import cfd

        try:
            cfd.run(args.condition, args.mesh, args.np, args.out or f"cfd-{args.condition}",
                    jet_speed=args.jet_speed or cfd.DEFAULT_JET_SPEED, iterations=args.iterations,
                    initial_from=args.initial_from, average_last=args.average_last, progress=_progress(args),
                    jet_exit_level=args.jet_exit_level, wall_band_level=args.wall_band_level, more=args.more,
                    wall_function=args.wall_function)
        except cfd.OpenFOAMMissing as e:
            print(f"vortexfiber cfd: {e}", file=sys.stderr)
            return 3
        except cfd.CFDError as e:
            print(f"vortexfiber cfd: ERROR: {e}", file=sys.stderr)
            return 1
        return 0
    if args.cmd == "study":
        from . import study

        try:
            doc = study.load(*args.folders)
        except (FileNotFoundError, ValueError) as e:
            sub_parser.error(str(e))
        print(study.markdown(doc), end="")
        if args.figures:
            pathlib.Path(args.figures).mkdir(parents=True, exist_ok=True)
            for f in study.cycle_figures(doc, args.figures):
                print(f"wrote {f}")
        return 0
    if args.cmd == "vtk":
        from .vtkout import write_scene

        if not (pathlib.Path(args.folder) / "scene.json").is_file():
            sub_parser.error(f"{args.folder} is not a scene folder (no scene.json)")
        pv = write_scene(args.folder, args.out, force=args.force)
        print(f"wrote {len(pv.frames)} frames ({pv.times[0]:.6g} to {pv.times[-1]:.6g} s), {len(pv.walls)} walls"
              f"{', the field' if pv.field else ''}; open {pv.scene} in ParaView (or paraview --script={pv.state})")
        return 0
    if args.cmd == "meshes":
        from .geometry import write_meshes

        for path in write_meshes(args.out):
            print(path)
        return 0
    return 2
