"""Scene files: a :class:`vortexfiber.general.Scene` as TOML (docs/scene.md has every key).

Top level: ``name``, ``gravity``, ``atom_style``; tables ``[run]``, ``[output]``, ``[contact]``, ``[field]``,
``[materials.NAME]``; arrays of tables ``[[walls]]`` and ``[[fibers]]`` (a fiber's ends as
``first_end = "clamped"`` or ``first_end = {hold = "drawn", beads = 2, velocity = [...]}``).
A key that is not in the format stops the load with its table and the closest known key;
relative file names are taken from the folder of the scene file.
"""
from __future__ import annotations

import dataclasses
import pathlib

from . import general
from .materials import Material, closest

TOP = {"name", "gravity", "atom_style", "run", "output", "contact", "field", "materials", "walls", "fibers"}
RUN = {"duration": "duration", "timestep": "timestep", "dt_factor": "dt_factor", "dtcheck": "dtcheck",
       "strain_max": "strain_max", "speed_max": "speed_max"}
OUTPUT = {"dump_interval": "dump_interval", "thermo_interval": "thermo_interval", "thermo": "thermo"}
CONTACT = {"fibers": "fiber_contact", "restitution": "contact_restitution", "friction": "contact_friction"}


def _keys(cls) -> set[str]:
    return {f.name for f in dataclasses.fields(cls)}


def _check_keys(table, known, where: str, path) -> None:
    if not isinstance(table, dict):
        raise ValueError(f"{path}: {where} must be a table, got {table!r}")
    for key in table:
        if key not in known:
            raise ValueError(f"{path}: unknown key {key!r} in {where}{closest(key, known)}; "
                             f"known keys: {', '.join(sorted(known))}")


def _load_toml(path: pathlib.Path) -> dict:
    try:
        import tomllib
    except ModuleNotFoundError:          # Python 3.10
        try:
            import tomli as tomllib
        except ModuleNotFoundError:
            raise RuntimeError("reading scene files needs Python 3.11 (tomllib) or the tomli package") from None
    try:
        with open(path, "rb") as fh:
            return tomllib.load(fh)
    except tomllib.TOMLDecodeError as e:
        raise ValueError(f"{path}: not valid TOML: {e}") from None


def from_dict(doc: dict, base: str | pathlib.Path = ".", path: str = "scene") -> general.Scene:
    """A Scene from the parsed TOML document ``doc`` (errors name ``path``)."""
    _check_keys(doc, TOP, "the top level", path)
    kw: dict = {"base": pathlib.Path(base)}
    for key in ("name", "gravity", "atom_style"):
        if key in doc:
            kw[key] = doc[key]
    for table, mapping in (("run", RUN), ("output", OUTPUT), ("contact", CONTACT)):
        sub = doc.get(table, {})
        _check_keys(sub, mapping, f"[{table}]", path)
        kw.update({mapping[k]: v for k, v in sub.items()})
    mats = doc.get("materials", {})
    if not isinstance(mats, dict):
        raise ValueError(f"{path}: [materials] must be tables [materials.NAME]")
    kw["materials"] = {}
    for name, m in mats.items():
        _check_keys(m, _keys(Material), f"[materials.{name}]", path)
        try:
            kw["materials"][name] = Material(**m)
        except TypeError as e:
            raise ValueError(f"{path}: [materials.{name}]: {e}") from None
    if "field" in doc:
        _check_keys(doc["field"], _keys(general.Field), "[field]", path)
        kw["field"] = general.Field(**doc["field"])
    walls = doc.get("walls", [])
    if not isinstance(walls, list):
        raise ValueError(f"{path}: walls must be an array of tables [[walls]]")
    kw["walls"] = []
    for k, w in enumerate(walls, start=1):
        _check_keys(w, _keys(general.Wall), f"[[walls]] #{k}", path)
        if "name" not in w:
            raise ValueError(f"{path}: [[walls]] #{k} needs a name")
        kw["walls"].append(general.Wall(**w))
    fibers = doc.get("fibers", [])
    if not isinstance(fibers, list) or not fibers:
        raise ValueError(f"{path}: a scene needs at least one [[fibers]] table")
    kw["fibers"] = []
    end_keys = _keys(general.End)
    for k, f in enumerate(fibers, start=1):
        _check_keys(f, _keys(general.FiberSet), f"[[fibers]] #{k}", path)
        for end in ("first_end", "last_end"):
            if isinstance(f.get(end), dict):
                _check_keys(f[end], end_keys, f"[[fibers]] #{k} {end}", path)
        kw["fibers"].append(general.FiberSet(**f))
    return general.Scene(**kw)


def load(path: str | pathlib.Path) -> general.Scene:
    """Read a scene file and check its keys and values (the files it names and the bead
    placement are checked when the scene is built or written, still before LAMMPS starts)."""
    path = pathlib.Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"scene file {path} not found")
    scene = from_dict(_load_toml(path), path.resolve().parent, str(path))
    try:
        scene.check()
    except ValueError as e:
        raise ValueError(f"{path}: {e}") from None
    return scene
