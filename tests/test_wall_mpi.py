"""fix wall/mesh gives the same trajectory on 1 and 2 MPI ranks (beads cross the sub-domains)."""
from __future__ import annotations

import re

import numpy as np
import pytest

from conftest import dump_rows
from vortexfiber import run
from vortexfiber.reference import impact
from vortexfiber.geometry import plate
from vortexfiber.stl import write_stl


@pytest.mark.parametrize("model", ["impulse", "hertz"])
def test_same_on_one_and_two_ranks(repo, tmp_path, model):
    f = write_stl(tmp_path / "plate.stl", plate(half=1.1e-3, n=7))
    out = {}
    for np_ in (1, 2):
        o = tmp_path / f"out{np_}.txt"
        run.run_script(repo / "input_scripts" / "in.bead_plate",
                       {"plate": f, "V": 20.0, "nbeads": 16, "out": o, "model": model}, nprocs=np_,
                       cwd=tmp_path, log=str(tmp_path / f"log{np_}"))
        out[np_] = dump_rows(o)
    a, b = out[1], out[2]
    assert a.shape == (16, 10)
    np.testing.assert_allclose(a, b, rtol=1e-12, atol=1e-15)
    # every bead has bounced once: v_z > 0 and near e_n * 20 m/s (gravity changes it by < 1e-5;
    # hertz at 25 steps per contact: within 1 %, docs/fix_wall_mesh.md)
    e = impact.restitution(20.0, impact.yield_velocity_sphere())
    np.testing.assert_allclose(a[:, 6], e * 20.0, rtol=1e-4 if model == "impulse" else 1e-2)


def test_step_error_on_two_ranks(repo, tmp_path):
    """The Hertz step check stops a 2-rank run too (bead 16 is on the second rank), with the
    message on every rank (error->all): an error->one from rank 1 was lost about 1 run in 6."""
    f = write_stl(tmp_path / "plate.stl", plate(half=1.1e-3, n=7))
    proc = run.run_script(repo / "input_scripts" / "in.bead_plate",
                          {"plate": f, "V": 20.0, "nbeads": 16, "model": "hertz", "dt": 1e-7,
                           "out": tmp_path / "o.txt"}, nprocs=2, cwd=tmp_path, log=str(tmp_path / "log"),
                          check=False, timeout=120)
    assert proc.returncode != 0
    assert re.search(r"ERROR: Fix wall/mesh: bead \d+ hits wall .*plate.stl at 20 m/s: its Hertz "
                     r"contact lasts 5.81e-08 s, 0.581 time steps of 1e-07 s; model hertz needs 20 steps per "
                     r"contact: use timestep 2.91e-09 s or smaller", proc.stdout + proc.stderr)
