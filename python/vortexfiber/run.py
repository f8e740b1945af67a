"""Running LAMMPS with the plug-in: in-process through the ``lammps`` module, or as ``lmp``
(optionally under ``mpirun``) for input scripts and MPI runs."""
from __future__ import annotations

import numbers
import os
import pathlib
import shutil
import subprocess
import sys
from typing import Mapping, Sequence

from . import plugin_path
from ._lammps_hook import preload_mpi
from .progress import RunProgress, run_process


def lammps_with_plugin(screen: bool = False, log: str | None = None, extra_args: Sequence[str] = ()):
    """A ``lammps.lammps`` instance with the vortexfiber styles loaded."""
    preload_mpi()
    import lammps as _lammps

    args = ["-log", log or "none"] + ([] if screen else ["-screen", "none"]) + list(extra_args)
    lmp = _lammps.lammps(cmdargs=args)
    if not lmp.has_style("fix", "beadrod"):  # not loaded from LAMMPS_PLUGIN_PATH at start-up
        lmp.command(f"plugin load {plugin_path()}")
    return lmp


def _venv_tool(name: str) -> str:
    cand = pathlib.Path(sys.executable).parent / name
    if cand.exists():
        return str(cand)
    found = shutil.which(name)
    if not found:
        raise FileNotFoundError(f"'{name}' not found next to {sys.executable} or on PATH: install 'lammps[mpi]'")
    return found


ENGINES = ("pypi", "debian", "liggghts")   # run_script's engines (docs/engines.md)
DEBIAN_MPIRUN = "/usr/bin/mpirun.openmpi"   # the MPI Debian's liblammps is built with


def debian_launcher() -> pathlib.Path:
    """``vortexfiber-lmp``, the launcher for Debian's LAMMPS 20220106 (docs/engines.md): the
    ``VORTEXFIBER_LMP`` environment variable, else next to the plug-in (a CMake build folder),
    else on PATH."""

    from ._lammps_hook import plugin_dir

    env = os.environ.get("VORTEXFIBER_LMP")
    if env:
        if not pathlib.Path(env).is_file():
            raise FileNotFoundError(f"VORTEXFIBER_LMP={env}: no such file")
        return pathlib.Path(env)
    cand = pathlib.Path(plugin_dir()) / "vortexfiber-lmp"
    if cand.is_file():
        return cand
    found = shutil.which("vortexfiber-lmp")
    if not found:
        raise FileNotFoundError("vortexfiber-lmp not found (VORTEXFIBER_LMP, the plug-in folder, PATH): "
                                "build it with CMake where Debian's liblammps-dev and libfmt-dev are "
                                "installed (docs/engines.md)")
    return pathlib.Path(found)


def liggghts_launcher() -> pathlib.Path:
    """``vortexfiber-liggghts``, the launcher for Debian's LIGGGHTS 3.8.0 (docs/engines.md): the
    ``VORTEXFIBER_LIGGGHTS`` environment variable, else next to the plug-in (a CMake build folder),
    else on PATH."""

    from ._lammps_hook import plugin_dir

    env = os.environ.get("VORTEXFIBER_LIGGGHTS")
    if env:
        if not pathlib.Path(env).is_file():
            raise FileNotFoundError(f"VORTEXFIBER_LIGGGHTS={env}: no such file")
        return pathlib.Path(env)
    cand = pathlib.Path(plugin_dir()) / "vortexfiber-liggghts"
    if cand.is_file():
        return cand
    found = shutil.which("vortexfiber-liggghts")
    if not found:
        raise FileNotFoundError("vortexfiber-liggghts not found (VORTEXFIBER_LIGGGHTS, the plug-in folder, "
                                "PATH): build it with CMake where Debian's libliggghts-dev is installed "
                                "(docs/engines.md)")
    return pathlib.Path(found)


def _command(engine: str, nprocs: int) -> list[str]:
    if engine == "pypi":
        cmd = [_venv_tool("lmp")]
        return [_venv_tool("mpirun"), "-np", str(nprocs)] + cmd if nprocs > 1 else cmd
    if engine in ("debian", "liggghts"):
        cmd = [str(debian_launcher() if engine == "debian" else liggghts_launcher())]
        if nprocs == 1:
            return cmd

        root = ["--allow-run-as-root"] if os.geteuid() == 0 else []
        return [DEBIAN_MPIRUN, *root, "-np", str(nprocs)] + cmd
    raise ValueError(f"engine must be one of {', '.join(ENGINES)}, got {engine!r}")


def run_script(script: str | pathlib.Path, variables: Mapping[str, object] | None = None, nprocs: int = 1,
               cwd: str | pathlib.Path | None = None, log: str | None = "log.lammps",
               extra_args: Sequence[str] = (), check: bool = True, timeout: float | None = None,
               progress: "RunProgress | None" = None, engine: str = "pypi") -> subprocess.CompletedProcess:
    """Run ``lmp -in script`` (under ``mpirun -np nprocs`` if nprocs > 1) with ``-var`` pairs.
    With ``progress`` (a :class:`vortexfiber.progress.RunProgress`), LAMMPS writes its output
    unbuffered and each line goes to it as it comes; the result is the same. ``engine="debian"``
    runs ``vortexfiber-lmp`` (Debian's LAMMPS, under Debian's ``mpirun.openmpi``) instead,
    ``engine="liggghts"`` ``vortexfiber-liggghts`` (Debian's LIGGGHTS 3.8.0, the same MPI)."""
    if isinstance(nprocs, bool) or not isinstance(nprocs, numbers.Integral) or nprocs < 1:
        raise ValueError(f"nprocs (MPI ranks) must be a whole number >= 1, got {nprocs!r}")
    if not pathlib.Path(script).is_file():
        raise FileNotFoundError(f"LAMMPS input script {script} does not exist")
    cmd = _command(engine, nprocs) + ["-in", str(pathlib.Path(script).resolve())]
    for k, v in (variables or {}).items():
        cmd += ["-var", str(k), str(v)]
    cmd += ["-log", log or "none"] + list(extra_args)
    if progress is None:
        proc = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, errors="replace",
                              timeout=timeout)    # an engine may print bytes that are no UTF-8
    else:
        try:
            proc = run_process(cmd + ["-nonbuf"], progress.feed, cwd=cwd, timeout=timeout)
        finally:
            progress.close()
    if check and proc.returncode != 0:
        tail = "\n".join((proc.stdout + proc.stderr).splitlines()[-25:])
        raise RuntimeError(f"LAMMPS failed ({' '.join(cmd)}):\n{tail}")
    return proc
