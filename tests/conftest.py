"""Shared helpers: LAMMPS instances with the plug-in, per-atom arrays by atom ID, dump files and
the data-file maker of input_scripts/."""
from __future__ import annotations

import importlib.util
import pathlib
from types import ModuleType

import numpy as np
import pytest

from vortexfiber import run

REPO = pathlib.Path(__file__).resolve().parents[1]


def commands(lmp, text: str) -> None:
    """Run a block of LAMMPS commands, one per line."""
    for line in text.strip().splitlines():
        line = line.strip()
        if line and not line.startswith("#"):
            lmp.command(line)


def by_id(lmp, name: str) -> np.ndarray:
    """Per-atom array sorted by atom ID (a copy)."""
    ids = np.asarray(lmp.numpy.extract_atom("id"))
    arr = np.asarray(lmp.numpy.extract_atom(name))
    return arr[np.argsort(ids)].copy()


def set_by_id(lmp, name: str, values: np.ndarray) -> None:
    """Set a per-atom array from values sorted by atom ID (IDs 1..N)."""
    ids = np.asarray(lmp.numpy.extract_atom("id"))
    arr = lmp.numpy.extract_atom(name)
    arr[:] = np.asarray(values)[ids - 1]


def dump_rows(path: str | pathlib.Path) -> np.ndarray:
    """The atom rows of a one-frame LAMMPS custom dump (or write_dump) file."""
    return np.loadtxt(path, skiprows=9)


def rel_diff(a: np.ndarray, b: np.ndarray, cols) -> float:
    """Largest difference of columns ``cols`` of a and b, relative to the largest |b| there."""
    return float(np.abs(a[:, cols] - b[:, cols]).max() / np.abs(b[:, cols]).max())


def make_data() -> ModuleType:
    """input_scripts/make_data.py as a module (the fibers of the shipped data files)."""
    spec = importlib.util.spec_from_file_location("make_data", REPO / "input_scripts" / "make_data.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


@pytest.fixture
def lmp():
    """A fresh LAMMPS instance with the vortexfiber styles, closed after the test."""
    inst = run.lammps_with_plugin()
    yield inst
    inst.close()


@pytest.fixture
def repo() -> pathlib.Path:
    return REPO
