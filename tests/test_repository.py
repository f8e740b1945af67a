"""The repository stands alone: no file refers to files outside it, the tests do not import the
benchmarks, and the known answers live in vortexfiber.reference."""
from __future__ import annotations

import re
import subprocess

import pytest

from conftest import REPO

# names of documents and folders of the project's surroundings, not of this repository
OUTSIDE = re.compile(r"/work/|\.\./shared|\bshared/|PHYSICS\.md|DESIGN\.md|LAMMPS-NOTES|CFD-NOTES|\bseed/"
                     r"|\bissue \d+|\bItem \d+\b")


def tracked_text_files():
    out = subprocess.run(["git", "ls-files"], cwd=REPO, capture_output=True, text=True)
    if out.returncode != 0:
        pytest.skip("not a git checkout")
    for name in out.stdout.splitlines():
        path = REPO / name
        if path.suffix in {".py", ".md", ".toml", ".txt", ".cpp", ".h", ".inc", ".json", ".cmake"} or \
                path.name.startswith("in.") or path.name == "CMakeLists.txt":
            if path.is_file():
                yield name, path.read_text(errors="replace")


def test_no_references_outside_the_repository():
    found = [f"{name}:{text.count(chr(10), 0, m.start()) + 1}: {m.group(0)}"
             for name, text in tracked_text_files() if name != "tests/test_repository.py"
             for m in OUTSIDE.finditer(text)]
    assert not found, "references to files outside the repository:\n" + "\n".join(found)


def test_tests_do_not_import_the_benchmarks():
    modules = "|".join(p.stem for p in (REPO / "benchmarks").glob("*.py"))
    reach = re.compile(rf"""["']benchmarks["']|^\s*(?:from|import)\s+(?:{modules})\b""", re.M)
    bad = [p.name for p in (REPO / "tests").glob("*.py")
           if p.name != "test_repository.py" and reach.search(p.read_text())]
    assert not bad, f"tests that reach into benchmarks/: {bad}"


def test_known_answers_live_in_reference():
    import vortexfiber.reference.beam
    import vortexfiber.reference.drag
    import vortexfiber.reference.impact  # noqa: F401

    assert not (REPO / "python" / "vortexfiber" / "analytic.py").exists()
    assert not (REPO / "python" / "vortexfiber" / "contact.py").exists()


def test_trimesh_only_where_it_is_used():
    """The package does not import trimesh (the tests do): it is a test extra, not a dependency."""
    import tomllib

    project = tomllib.loads((REPO / "pyproject.toml").read_text())["project"]
    users = [p.relative_to(REPO).as_posix() for p in (REPO / "python").rglob("*.py")
             if re.search(r"^\s*(?:import|from)\s+trimesh\b", p.read_text(), re.M)]
    assert not users
    assert not any(d.startswith("trimesh") for d in project["dependencies"])
    assert any(d.startswith("trimesh") for d in project["optional-dependencies"]["test"])
