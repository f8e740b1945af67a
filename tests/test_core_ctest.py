"""The engine-neutral core's C++ unit tests (tests/core: kernels against finite differences of
their energies, momentum balance, rigid-motion invariance, drag and impact laws against closed
forms), configured with CMake alone (VF_CORE_ONLY: no LAMMPS headers), built and run by ctest:
once as the plug-in builds the core (Release) and once under -fsanitize=address,undefined.

The build folders are kept (build-core/ and build-core-asan/ in the checkout, or under
$VORTEXFIBER_CORE_BUILD): a second run only rebuilds what changed (a few seconds; about 30 s
from scratch on 2 cores). docs/validation.md, "Core unit tests"."""
from __future__ import annotations

import os
import pathlib
import re
import shutil
import subprocess

import pytest

REPO = pathlib.Path(__file__).resolve().parents[1]
# every program of tests/core/CMakeLists.txt's list (VF_CORE_TESTS)
_LIST = re.search(r"set\(VF_CORE_TESTS(.*?)\)", (REPO / "tests" / "core" / "CMakeLists.txt").read_text(), re.S)
CORE_TESTS = tuple(_LIST.group(1).split()) if _LIST else ()


def _tool(name: str) -> str:
    path = shutil.which(name)
    if path is None:
        pytest.fail(f"the core unit tests need `{name}` on PATH (CMake >= 3.20)")
    return path


def _build_root() -> pathlib.Path:
    root = os.environ.get("VORTEXFIBER_CORE_BUILD")
    return pathlib.Path(root) if root else REPO


def _run(cmd: list[str], what: str) -> str:
    proc = subprocess.run(cmd, cwd=REPO, capture_output=True, text=True)
    out = proc.stdout + proc.stderr
    if proc.returncode != 0:
        pytest.fail(f"{what} failed (exit {proc.returncode}): {' '.join(cmd)}\n{out}", pytrace=False)
    return out


def _configure(build: pathlib.Path, options: list[str]) -> None:
    cmake = _tool("cmake")
    cmd = [cmake, "-S", str(REPO), "-B", str(build), "-DVF_CORE_ONLY=ON", "-DVF_BUILD_TESTS=ON", *options]
    proc = subprocess.run(cmd, cwd=REPO, capture_output=True, text=True)
    if proc.returncode != 0 and (build / "CMakeCache.txt").exists():
        # a cache from another checkout or generator: start the folder afresh
        shutil.rmtree(build)
        proc = subprocess.run(cmd, cwd=REPO, capture_output=True, text=True)
    if proc.returncode != 0:
        pytest.fail(f"configuring the core tests failed: {' '.join(cmd)}\n{proc.stdout}{proc.stderr}",
                    pytrace=False)


@pytest.mark.parametrize("variant", ["release", "sanitize"])
def test_core_ctest(variant: str) -> None:
    if variant == "release":
        build, options = _build_root() / "build-core", ["-DCMAKE_BUILD_TYPE=Release"]
    else:
        build, options = _build_root() / "build-core-asan", ["-DVF_SANITIZE=ON", "-DCMAKE_BUILD_TYPE=Debug"]
    _configure(build, options)
    _run([_tool("cmake"), "--build", str(build), "-j2"], "building the core tests")
    out = _run([_tool("ctest"), "--test-dir", str(build), "--output-on-failure", "--no-tests=error",
                "-L", "core"], "ctest of the core")
    # every core module's program ran
    assert len(CORE_TESTS) >= 17, CORE_TESTS
    assert set(CORE_TESTS) == {p.stem for p in (REPO / "tests" / "core").glob("test_*.cpp")}, CORE_TESTS
    assert "100% tests passed" in out, out
    for name in CORE_TESTS:
        assert f"core.{name}" in out, out
