"""The drag laws, torque laws and wall models of the plug-in, read from its registries
(src_fix/core/registry.h) through ``vortexfiber_styles.so``, a small library built with the
plug-in and installed next to it (the plug-in itself needs LAMMPS loaded to be opened).
docs/extending.md."""
from __future__ import annotations

import ctypes
import functools
import json
import pathlib

LIBRARY = "vortexfiber_styles.so"
KINDS = {"drag": "drag law", "torque": "torque law", "wall_model": "wall model"}


def library_path() -> pathlib.Path:
    from ._lammps_hook import plugin_dir

    path = pathlib.Path(plugin_dir()) / LIBRARY
    if not path.is_file():
        raise FileNotFoundError(
            f"{path} not found: it is built and installed with the plug-in ('pip install .', or "
            f"cmake --build <dir> with VORTEXFIBER_PLUGIN_DIR=<dir>)"
        )
    return path


@functools.lru_cache(maxsize=None)
def styles() -> dict[str, dict[str, str]]:
    """``{"drag": {name: description}, "torque": {...}, "wall_model": {...}}``, each in the order
    of the docs: the names ``fix cfd/drag`` (keywords ``drag``, ``torque``) and ``fix wall/mesh``
    (keyword ``model``) accept."""
    lib = ctypes.CDLL(str(library_path()))
    lib.vortexfiber_styles.restype = ctypes.c_char_p
    table = json.loads(lib.vortexfiber_styles().decode("utf-8"))
    if set(table) != set(KINDS):
        raise RuntimeError(f"{LIBRARY} lists {sorted(table)}, expected {sorted(KINDS)}: rebuild the plug-in")
    return {kind: dict((name, text) for name, text in table[kind]) for kind in KINDS}


def check(kind: str, value, what: str) -> str:
    """``value`` if it is a known name of ``kind`` ("drag", "torque", "wall_model"), else a
    ValueError naming ``what`` and listing the known names."""
    from .materials import closest

    known = list(styles()[kind])
    if value not in known:
        raise ValueError(f"{what} {value!r} is not one of {', '.join(known)}{closest(value, known)}")
    return value
