"""vortexfiber: flexible bead-rod fibers driven by steady CFD fields, on LAMMPS.

The data flow one way, one module per step, each handing a file to the next:
:mod:`~vortexfiber.geometry` (nozzle walls, STL through :mod:`~vortexfiber.stl`) ->
:mod:`~vortexfiber.field` (CFD import, analytic fields, the field grid) -> :mod:`~vortexfiber.fiber`
(fibers and LAMMPS data files) and :mod:`~vortexfiber.scene` (the nozzle scene's input; any
other scene: :class:`vortexfiber.Scene`, :mod:`~vortexfiber.general`, from TOML files by
:mod:`~vortexfiber.scenefile`) ->
:mod:`~vortexfiber.run` (LAMMPS in-process or as ``lmp``; :mod:`~vortexfiber.sweep` for several
conditions) -> :mod:`~vortexfiber.analysis` (MDAnalysis) -> :mod:`~vortexfiber.plot`;
:mod:`~vortexfiber.demo` runs the chain end to end. Known answers for the tests:
:mod:`~vortexfiber.reference` (:mod:`~vortexfiber.reference.beam`: beams, frequencies;
:mod:`~vortexfiber.reference.impact`: wall impacts).
"""
from __future__ import annotations

import pathlib

__version__ = "0.1.0"


def plugin_path() -> pathlib.Path:
    """Path of the installed plug-in, for ``plugin load`` in an input script."""
    from ._lammps_hook import plugin_dir

    path = pathlib.Path(plugin_dir()) / "vortexfiberplugin.so"
    if not path.is_file():
        raise FileNotFoundError(
            f"vortexfiber plug-in not found at {path}: install the package with 'pip install .'"
        )
    return path


def styles() -> dict[str, dict[str, str]]:
    """The drag laws, torque laws and wall models the plug-in knows, with one-line descriptions:
    ``{"drag": {"paper": "...", ...}, "torque": {...}, "wall_model": {...}}`` (docs/extending.md)."""
    from ._styles import styles as _read

    return _read()


def __getattr__(name: str):
    """``vortexfiber.Scene``: the general scene, imported on first use (``import lammps`` loads
    this package through the plug-in hook and must stay light)."""
    if name == "Scene":
        from .general import Scene

        return Scene
    raise AttributeError(f"module 'vortexfiber' has no attribute {name!r}")
