"""Named fix outputs (vortexfiber.outputs, docs/outputs.md): every name is an index of the fix's
global vector, the names cover the vector, references and extraction use the same index."""
from __future__ import annotations

import pathlib
import re

import pytest

from vortexfiber import outputs

REPO = pathlib.Path(__file__).resolve().parents[1]


def _size_vector(cpp: str) -> str:
    return re.search(r"size_vector = ([^;]+);", (REPO / "src_fix" / "lammps" / cpp).read_text()).group(1)


@pytest.mark.parametrize("style,cpp,doc", [("beadrod", "fix_beadrod.cpp", "fix_beadrod.md"),
                                           ("cfd/drag", "fix_cfd_drag.cpp", "fix_cfd_drag.md")])
def test_names_cover_the_vector(style, cpp, doc):
    n = int(_size_vector(cpp))
    assert outputs.VECTOR_LENGTH[style] == n
    assert f"global vector of {n}" in " ".join((REPO / "docs" / doc).read_text().split())
    got = sorted(outputs.index(style, name) for name in outputs.names(style) if name != outputs.SCALARS[style])
    assert got == list(range(1, n + 1))          # each index once, none past the end


@pytest.mark.parametrize("n_walls", [1, 2, 3])
def test_wall_names_cover_the_vector(n_walls):
    assert _size_vector("fix_wall_mesh.cpp") == "4 * (int) files.size() + 3"
    assert "Global vector of 4 N_walls + 3 values" in (REPO / "docs" / "fix_wall_mesh.md").read_text()
    got = sorted(outputs.index("wall/mesh", name, w, n_walls) for w in range(n_walls)
                 for name in outputs.WALL_MESH_PER_WALL)
    got += [outputs.index("wall/mesh", name, 0, n_walls) for name in ("rod_impacts", "wall_time", "wall_travel")]
    assert got == list(range(1, 4 * n_walls + 4))


def test_documented_examples_and_references():
    assert outputs.BEADROD["max_strain"] == 7 and outputs.BEADROD["dt_stable"] == 5
    assert outputs.CFD_DRAG["max_reynolds"] == 7
    assert outputs.ref("br", "beadrod", "max_strain") == "f_br[7]"
    assert outputs.ref("br", "beadrod", "energy") == "f_br"
    assert outputs.ref("wall", "wall/mesh", "impacts", 1, 2) == "f_wall[5]"
    assert outputs.ref("wall", "wall/mesh", "rod_impacts", 0, 2) == "f_wall[9]"


def test_unknown_names_fail():
    with pytest.raises(ValueError, match=r"fix beadrod has no output 'max_stran' \(did you mean 'max_strain'\?\)"):
        outputs.index("beadrod", "max_stran")
    with pytest.raises(ValueError, match=r"fix cfd/drag has no output 'energy'"):
        outputs.ref("drag", "cfd/drag", "energy")
    with pytest.raises(ValueError, match=r"unknown fix style 'wall/mash' \(did you mean 'wall/mesh'\?\)"):
        outputs.index("wall/mash", "impacts")
    with pytest.raises(ValueError, match=r"wall must be 0..1 for a fix wall/mesh of 2 walls, got 2"):
        outputs.index("wall/mesh", "impacts", 2, 2)


class _FakeLammps:
    """Records what extract_fix is asked for."""

    def extract_fix(self, fid, style, kind, *idx):
        return float(len(idx) and idx[0] + 1) if kind == 1 else -1.0


def test_extract_asks_for_the_referenced_entry():
    lmp = _FakeLammps()
    for style in outputs.STYLES:
        for name in outputs.names(style, 2):
            ref = outputs.ref("X", style, name, 1 if name in outputs.WALL_MESH_PER_WALL else 0, 2)
            value = outputs.extract(lmp, "X", style, name, 1 if name in outputs.WALL_MESH_PER_WALL else 0, 2)
            assert value == (-1.0 if ref == "f_X" else float(ref[4:-1]))
