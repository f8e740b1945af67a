"""The law registries (docs/extending.md): vortexfiber.styles() lists what the plug-in's fixes
accept, the docs' tables list the same names and descriptions, an unknown name in a LAMMPS input
stops with an error listing the known ones, and the Python scenes check names against it."""
from __future__ import annotations

import pathlib
import re

import pytest

import vortexfiber
from vortexfiber import general, scene
from test_cfd_drag import fiber_scene, sphere_scene, still_field
from test_wall_mesh import expect_error, plate, write_stl

DOCS = pathlib.Path(__file__).resolve().parents[1] / "docs"
# registry kind -> (doc page, first header cell of its table, the fix's keyword)
TABLES = {"drag": ("fix_cfd_drag.md", "drag law"), "torque": ("fix_cfd_drag.md", "torque law"),
          "wall_model": ("fix_wall_mesh.md", "wall model")}
ERROR_KIND = {"drag": "drag law", "torque": "torque law", "wall_model": "wall model"}


def doc_table(page: str, header: str) -> dict[str, str]:
    """Rows of the Markdown table of ``page`` whose header starts with ``| header |``: {name: description}."""
    lines = (DOCS / page).read_text().splitlines()
    starts = [i for i, s in enumerate(lines) if re.match(rf"\|\s*{re.escape(header)}\s*\|", s)]
    assert len(starts) == 1, f"{page}: {len(starts)} tables headed '{header}'"
    rows = {}
    for s in lines[starts[0] + 2:]:
        if not s.startswith("|"):
            break
        cells = [c.strip() for c in s.strip().strip("|").split("|")]
        m = re.fullmatch(r"`([^`]+)`", cells[0])
        assert m and len(cells) == 2, f"{page}: bad row {s!r}"
        rows[m.group(1)] = cells[1]
    return rows


def test_styles_lists_every_kind_with_descriptions():
    st = vortexfiber.styles()
    assert list(st) == ["drag", "torque", "wall_model"]
    assert list(st["drag"]) == ["paper", "stokes", "stokes/rft", "cotton", "sphere"]
    assert list(st["torque"]) == ["no", "stokes", "lukerchenko"]
    assert list(st["wall_model"]) == ["impulse", "hertz"]
    for kind, laws in st.items():
        for name, text in laws.items():
            assert isinstance(text, str) and len(text) > 10 and "\n" not in text, (kind, name)


@pytest.mark.parametrize("kind", list(TABLES))
def test_docs_tables_match_the_registry(kind):
    page, header = TABLES[kind]
    assert doc_table(page, header) == vortexfiber.styles()[kind]


def test_docs_keyword_lists_match_the_registry():
    st = vortexfiber.styles()
    text = (DOCS / "fix_cfd_drag.md").read_text()
    for key in ("drag", "torque"):
        row = re.search(rf"^\| `{key}` \| (.*?) \|", text, re.M).group(1)
        assert re.findall(r"`([^`]+)`", row) == list(st[key]), row
    wall = re.search(r"`model ([^`]+)`", (DOCS / "fix_wall_mesh.md").read_text()).group(1)
    assert wall.split("|") == list(st["wall_model"])


def _lammps_error(lmp, cmd: str) -> str:
    with pytest.raises(Exception) as e:
        lmp.command(cmd)
    return str(e.value)


@pytest.mark.parametrize("key,kind", [("drag", "drag"), ("torque", "torque")])
def test_unknown_name_in_fix_cfd_drag_lists_the_known_ones(lmp, tmp_path, key, kind):
    sphere_scene(lmp, None)
    msg = _lammps_error(lmp, f"fix d all cfd/drag {still_field(tmp_path)} {key} oseen")
    known = ", ".join(vortexfiber.styles()[kind])
    assert f"Fix cfd/drag: unknown {ERROR_KIND[kind]} 'oseen': the known {ERROR_KIND[kind]}s are {known}" in msg, msg


def test_unknown_wall_model_lists_the_known_ones(lmp, tmp_path):
    f = write_stl(tmp_path / "p.stl", plate(n=1))
    known = ", ".join(vortexfiber.styles()["wall_model"])
    expect_error(lmp, tmp_path, [f], "model soft",
                 re.escape(f"Fix wall/mesh: unknown wall model 'soft': the known wall models are {known}"))


@pytest.mark.parametrize("name", list(vortexfiber.styles()["drag"]))
def test_every_registered_drag_law_is_accepted_by_the_fix(lmp, tmp_path, name):
    fiber_scene(lmp, tmp_path)
    lmp.command(f"fix d all cfd/drag {still_field(tmp_path)} drag {name} torque lukerchenko length 4e-4")
    lmp.command("velocity all set 0 0.01 0")
    lmp.command("run 0")
    assert lmp.extract_fix("d", 0, 1, 1) != 0.0    # the drag along y acts


def test_scenes_check_names_against_the_registry():
    with pytest.raises(ValueError, match=r"field drag 'oseen' is not one of paper, stokes, stokes/rft, cotton, sphere"):
        general.Field(drag="oseen").check()
    with pytest.raises(ValueError, match=r"field torque 'stoke' is not one of no, stokes, lukerchenko \(did you mean 'stokes'\?\)"):
        general.Field(torque="stoke").check()
    with pytest.raises(ValueError, match=r"wall 'w' model 'soft' is not one of impulse, hertz"):
        general.Wall(name="w", box=(0, 1, 0, 1, 0, 1), model="soft").check()
    with pytest.raises(ValueError, match=r"drag law 'oseen' is not one of paper, stokes"):
        scene.NozzleScene(drag="oseen")
    with pytest.raises(ValueError, match=r"torque law 'spin' is not one of no, stokes, lukerchenko"):
        scene.NozzleScene(torque="spin")
    with pytest.raises(ValueError, match=r"wall_model 'soft' is not one of impulse, hertz"):
        scene.NozzleScene(wall_model="soft")
    general.Field(drag="cotton", torque="no").check()    # known names pass
    scene.NozzleScene(drag="stokes/rft", torque="stokes", wall_model="hertz")


def test_styles_library_sits_next_to_the_plugin():
    from vortexfiber import _styles

    assert _styles.library_path().parent == vortexfiber.plugin_path().parent
