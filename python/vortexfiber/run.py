"""Running LAMMPS with the plug-in: in-process through the ``lammps`` module, or as ``lmp``
(optionally under ``mpirun``) for input scripts and MPI runs."""
from __future__ import annotations

import numbers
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


def run_script(script: str | pathlib.Path, variables: Mapping[str, object] | None = None, nprocs: int = 1,
               cwd: str | pathlib.Path | None = None, log: str | None = "log.lammps",
               extra_args: Sequence[str] = (), check: bool = True, timeout: float | None = None,
               progress: "RunProgress | None" = None) -> subprocess.CompletedProcess:
    """Run ``lmp -in script`` (under ``mpirun -np nprocs`` if nprocs > 1) with ``-var`` pairs.
    With ``progress`` (a :class:`vortexfiber.progress.RunProgress`), LAMMPS writes its output
    unbuffered and each line goes to it as it comes; the result is the same."""
    if isinstance(nprocs, bool) or not isinstance(nprocs, numbers.Integral) or nprocs < 1:
        raise ValueError(f"nprocs (MPI ranks) must be a whole number >= 1, got {nprocs!r}")
    if not pathlib.Path(script).is_file():
        raise FileNotFoundError(f"LAMMPS input script {script} does not exist")
    cmd = [_venv_tool("lmp"), "-in", str(pathlib.Path(script).resolve())]
    if nprocs > 1:
        cmd = [_venv_tool("mpirun"), "-np", str(nprocs)] + cmd
    for k, v in (variables or {}).items():
        cmd += ["-var", str(k), str(v)]
    cmd += ["-log", log or "none"] + list(extra_args)
    if progress is None:
        proc = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=timeout)
    else:
        try:
            proc = run_process(cmd + ["-nonbuf"], progress.feed, cwd=cwd, timeout=timeout)
        finally:
            progress.close()
    if check and proc.returncode != 0:
        tail = "\n".join((proc.stdout + proc.stderr).splitlines()[-25:])
        raise RuntimeError(f"LAMMPS failed ({' '.join(cmd)}):\n{tail}")
    return proc
