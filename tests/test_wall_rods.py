"""fix wall/mesh rod-wall (capsule) contact: a rod touching a sharp wall edge between its two beads
(docs/fix_wall_mesh.md, "Rod-wall contact").

Known answers on a free rod (two bonded beads, no rod forces) hitting the top edge of a knife fin
(a single sheet in the plane x = 0, top edge z = 0 along y) at rod coordinate u: the beads get
(1-u) J and u J of the wall's impulse J, which the two beads give as one sphere of mass
1/m* = (1-u)^2/m_i + u^2/m_j at the contact point (so the contact point rebounds with e_n). Then a
cotton fiber (fix beadrod) dropped across a thin fin (input_scripts/in.fiber_edge): no rod passes
the edge, with `rods no` the fiber falls through it; same run on 1 and 2 ranks (the rod on the
edge has a bead on each rank) and split by a restart."""
from __future__ import annotations

import math

import numpy as np
import pytest

from conftest import REPO, commands, dump_rows
from vortexfiber import run
from vortexfiber.materials import COTTON
from vortexfiber.reference import impact
from vortexfiber.geometry import write_plate
from vortexfiber.stl import write_stl
from wallscene import R_BEAD, fin_stl

L_ROD = 1e-4
M_BEAD = COTTON.density * math.pi * R_BEAD**2 * L_ROD / 2      # half a 0.1 mm rod's mass, as the fiber ends
VY = impact.yield_velocity_sphere()


def knife(tmp_path, half_y=5e-4, depth=5e-4):
    """A single sheet in the plane x = 0, top edge along y at z = 0 (an open mesh)."""
    a, b, c, d = [0, -half_y, -depth], [0, half_y, -depth], [0, half_y, 0], [0, -half_y, 0]
    return write_stl(tmp_path / "knife.stl", np.array([[a, b, c], [a, c, d]], float))


def free_rod(lmp, stl, xa, xb, v, dt, fixargs="", w=(0, 0, 0), newton="on on"):
    """Beads 1 (at xa) and 2 (at xb) bonded (bond_style zero: no rod force), same velocity v."""
    commands(lmp, f"""
units si
newton {newton}
atom_style bpm/sphere
atom_modify map array
boundary f f f
region box block -1e-3 1e-3 -1e-3 1e-3 -1e-3 1e-3
create_box 1 box bond/types 1 extra/bond/per/atom 2 extra/special/per/atom 4
create_atoms 1 single {xa[0]} {xa[1]} {xa[2]}
create_atoms 1 single {xb[0]} {xb[1]} {xb[2]}
set group all diameter {2 * R_BEAD} density {M_BEAD / (4 / 3 * math.pi * R_BEAD**3)}
bond_style zero
bond_coeff *
create_bonds single/bond 1 1 2
neighbor 1e-5 bin
comm_modify cutoff 2e-4
velocity all set {v[0]} {v[1]} {v[2]}
set group all omega {w[0]} {w[1]} {w[2]}
fix 1 all nve/bpm/sphere
fix w all wall/mesh {stl} check no {fixargs}
timestep {dt}
""")


def vel(lmp):
    from conftest import by_id
    return by_id(lmp, "v"), by_id(lmp, "omega"), by_id(lmp, "x")


def kinetic(v, w):
    return 0.5 * M_BEAD * (v**2).sum() + 0.5 * 0.4 * M_BEAD * R_BEAD**2 * (w**2).sum()


@pytest.mark.parametrize("u", [0.5, 0.25, 0.9])
@pytest.mark.parametrize("V", [2.0, 20.0])
def test_normal_rod_impact_known_answer(lmp, tmp_path, u, V):
    """A horizontal rod falls on the knife edge at rod coordinate u: bead i gets (1-u) J, bead j
    u J, J = (1 + e_n) m* V; the contact point leaves at e_n V, no spin."""
    z0 = R_BEAD + 0.3 * V * 1e-8 * 5        # touches during the 5th step (fraction 0.3)
    xa = [-u * L_ROD, 0.0, z0]
    xb = [(1 - u) * L_ROD, 0.0, z0]
    free_rod(lmp, knife(tmp_path), xa, xb, (0, 0, -V), 1e-8)
    lmp.command("run 10")
    v, w, x = vel(lmp)
    e = impact.restitution(V, VY)
    ms = 1.0 / ((1 - u) ** 2 / M_BEAD + u**2 / M_BEAD)
    J = (1 + e) * ms * V
    np.testing.assert_allclose(v[0], [0, 0, -V + (1 - u) * J / M_BEAD], rtol=0, atol=1e-9 * V)
    np.testing.assert_allclose(v[1], [0, 0, -V + u * J / M_BEAD], rtol=0, atol=1e-9 * V)
    assert abs((1 - u) * v[0, 2] + u * v[1, 2] - e * V) < 1e-9 * V
    assert R_BEAD * np.abs(w).max() < 1e-12 * V     # no spin (rounding of the normal)
    assert lmp.extract_fix("w", 0, 1, 4) == 1.0      # f_w[5]: one rod impact
    assert lmp.extract_fix("w", 0, 0) == 1.0         # counted once in the impacts
    # the wall took -J (f_w[4] = z impulse on the wall)
    assert abs(lmp.extract_fix("w", 0, 1, 3) + J) < 1e-9 * J
    # no bead touched: the beads are R/u L_ROD away from the edge's plane... and the axis clears
    # the edge by R (to the sweep's tolerance)
    za = x[0, 2] + (x[1, 2] - x[0, 2]) * (-x[0, 0]) / (x[1, 0] - x[0, 0])
    assert za >= R_BEAD * (1 - 1e-5)
    # energy: kept for e_n = 1, lost otherwise
    k0, k1 = kinetic(np.array([[0, 0, -V]] * 2), np.zeros((2, 3))), kinetic(v, w)
    if e == 1.0:
        assert abs(k1 - k0) < 1e-12 * k0
    else:
        assert k1 < k0


@pytest.mark.parametrize("u", [0.5, 0.25])
@pytest.mark.parametrize("V", [2.0, 20.0])
def test_hertz_rod_contact_rebounds_with_e_n(lmp, tmp_path, u, V):
    """model hertz: the rod's spring-dashpot on the knife edge (m* at the contact point, 50 steps
    per contact) gives each bead the impulse model's answer within 1 % of V, counted once."""
    ms = 1.0 / ((1 - u) ** 2 / M_BEAD + u**2 / M_BEAD)
    estar = impact.equivalent_modulus()
    tc = 2.87 * (ms**2 / (R_BEAD * estar**2 * V)) ** 0.2
    dt = tc / 50
    z0 = R_BEAD + 3.3 * V * dt
    free_rod(lmp, knife(tmp_path), [-u * L_ROD, 0, z0], [(1 - u) * L_ROD, 0, z0], (0, 0, -V), dt,
             fixargs="model hertz")
    lmp.command("run 80")
    v, w, x = vel(lmp)
    e = impact.restitution(V, VY)
    J = (1 + e) * ms * V
    np.testing.assert_allclose(v[:, 2], [-V + (1 - u) * J / M_BEAD, -V + u * J / M_BEAD], rtol=0, atol=1e-2 * V)
    assert lmp.extract_fix("w", 0, 1, 4) == 1.0 and lmp.extract_fix("w", 0, 0) == 1.0
    # the contact is over and the wall took -J (the time integral of the force)
    assert abs(lmp.extract_fix("w", 0, 1, 3) + J) < 1e-2 * J


@pytest.mark.parametrize("newton", ["on on", "on off"])
def test_rod_stored_on_both_beads_counts_once(lmp, tmp_path, newton):
    """With newton_bond off both beads store the bond: the rod still gets one impact (u = 0.25,
    20 m/s, the known answer of the test above)."""
    V, u = 20.0, 0.25
    z0 = R_BEAD + 0.3 * V * 1e-8 * 5
    free_rod(lmp, knife(tmp_path), [-u * L_ROD, 0, z0], [(1 - u) * L_ROD, 0, z0], (0, 0, -V), 1e-8,
             newton=newton)
    lmp.command("run 10")
    v, w, x = vel(lmp)
    e = impact.restitution(V, VY)
    J = (1 + e) * V / ((1 - u) ** 2 / M_BEAD + u**2 / M_BEAD)
    np.testing.assert_allclose(v[:, 2], [-V + (1 - u) * J / M_BEAD, -V + u * J / M_BEAD], rtol=1e-12)
    assert lmp.extract_fix("w", 0, 1, 4) == 1.0


@pytest.mark.parametrize("vt", [20.0, 1.0])
def test_oblique_rod_impact_friction(lmp, tmp_path, vt):
    """Rod falling at 2 m/s (e_n = 1) and moving along the edge at vt, contact at u = 1/2: sliding
    (vt = 20) gives J_t = f J_n, each bead v_y' = vt - f (1 + e) V as a sphere would; sticking
    (vt = 1: |u_t| <= k_t f J_n with k_t = 3.5 / m*) stops the contact point's slip."""
    V, f, u = 2.0, 0.3, 0.5
    z0 = R_BEAD + 0.3 * V * 1e-8 * 5
    free_rod(lmp, knife(tmp_path), [-u * L_ROD, 0, z0], [u * L_ROD, 0, z0], (0, vt, -V), 1e-8,
             fixargs=f"friction {f}")
    lmp.command("run 10")
    v, w, x = vel(lmp)
    e = 1.0
    np.testing.assert_allclose(v[:, 2], e * V, rtol=1e-12)
    if vt == 20.0:
        np.testing.assert_allclose(v[:, 1], vt - f * (1 + e) * V, rtol=1e-12)
        # spin impulse (-R n) x J_t shared 1/2 : 1/2: omega_x = -(R J_t / 2) / I
        Jt = f * (1 + e) * 2 * M_BEAD * V
        np.testing.assert_allclose(w[:, 0], -(R_BEAD * Jt / 2) / (0.4 * M_BEAD * R_BEAD**2), rtol=1e-12)
    else:
        # contact point slip v_y + omega_x R (point -R n = -R z) removed
        slip = 0.5 * (v[0, 1] + v[1, 1]) + 0.5 * (w[0, 0] + w[1, 0]) * R_BEAD
        assert abs(slip) < 1e-12 * vt
        np.testing.assert_allclose(v[:, 1], vt * 5 / 7, rtol=1e-12)   # the sphere's 5/7 (same m*/I*)
    k0 = kinetic(np.array([[0, vt, -V]] * 2), np.zeros((2, 3)))
    assert kinetic(v, w) < k0


@pytest.mark.parametrize("rods", ["yes", "no"])
def test_large_step_does_not_cross_the_edge(lmp, tmp_path, rods):
    """At 100 m/s and 1e-6 s per step the rod moves 10 bead radii per step: it still bounces off
    the knife edge (rods yes); without rod contact it passes through (both beads below z = 0)."""
    free_rod(lmp, knife(tmp_path), [-0.4 * L_ROD, 0, 5e-5], [0.6 * L_ROD, 0, 5e-5], (0, 0, -100.0), 1e-6,
             fixargs=f"rods {rods}")
    lmp.command("run 3")
    v, w, x = vel(lmp)
    if rods == "yes":
        assert (x[:, 2] > 0).all() and (v[:, 2] > 0).all()
        assert lmp.extract_fix("w", 0, 1, 4) == 1.0
    else:
        assert (x[:, 2] < -1e-4).all()
        assert lmp.extract_fix("w", 0, 1, 4) == 0.0


# --- a fix beadrod fiber dropped across a thin fin: input_scripts/in.fiber_edge -------------------

def edge_distance(x, half_thick=1e-6):
    """Smallest distance from each rod axis (beads k, k+1) to the fin's two top edges (lines
    x = +-half_thick, z = 0 along y, |y| < 5e-4), over the rods that span the fin."""
    out = []
    for a, b in zip(x[:-1], x[1:]):
        best = np.inf
        for xe in (-half_thick, half_thick):
            # distance from the segment a-b to the line x = xe, z = 0 (y free): 2-D in (x, z)
            p, q = a[[0, 2]], b[[0, 2]]
            d = q - p
            t = np.clip(np.dot(np.array([xe, 0.0]) - p, d) / np.dot(d, d), 0, 1)
            best = min(best, np.linalg.norm(p + t * d - [xe, 0.0]))
        out.append(best)
    return np.array(out)


def frames(path, natoms=11):
    """Dump frames of 'id x y z vx vy vz' (sorted by id) as an array (frames, atoms, 7)."""
    lines = open(path).read().splitlines()
    rows, k = [], 0
    while k < len(lines):
        if lines[k].startswith("ITEM: ATOMS"):
            rows.append(np.array([[float(s) for s in ln.split()] for ln in lines[k + 1:k + 1 + natoms]]))
            k += natoms
        k += 1
    return np.array(rows)


def energies(log):
    """(step, v_etot, f_w, f_w[5]) rows of the thermo output of in.fiber_edge."""
    rows, on = [], False
    for ln in open(log).read().splitlines():
        if ln.strip().startswith("Step"):
            on = True
            continue
        if ln.startswith("Loop"):
            on = False
        if on:
            try:
                r = [float(s) for s in ln.split()]
            except ValueError:
                continue
            if len(r) == 7:
                rows.append([r[0], r[3], r[4], r[6]])
    return np.array(rows)


@pytest.fixture(scope="module")
def fin_runs(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("fin")
    stl = fin_stl(tmp / "fin.stl")
    script = REPO / "input_scripts" / "in.fiber_edge"
    out = {}

    def go(name, nprocs=1, **extra):
        var = {"repo": REPO, "fin": stl, "traj": tmp / f"{name}.traj", "dump": tmp / f"{name}.dump",
               "tallies": tmp / f"{name}.tallies", "every": 1, **extra}
        run.run_script(script, var, nprocs=nprocs, cwd=tmp, log=str(tmp / f"{name}.log"))
        out[name] = {"dump": dump_rows(tmp / f"{name}.dump"), "tallies": np.loadtxt(tmp / f"{name}.tallies"),
                     "log": tmp / f"{name}.log", "traj": tmp / f"{name}.traj"}

    go("yes")
    go("no", rods="no")
    go("two", nprocs=2)
    go("split1", steps=250, split=1, restart_file=tmp / "s1.restart")
    go("split2", nprocs=2, steps=250, split=1, restart_file=tmp / "s2.restart")
    go("restart21", steps=250, restart=1, restart_file=tmp / "s2.restart")
    go("plate", fin=write_plate(tmp / "plate.stl"), steps=300)
    go("hertz", model="hertz", dt=5e-9, steps=2000, every=4)
    # the rod's Hertz contact lasts from about step 800 to 841: split at 820, in the contact
    hz = {"model": "hertz", "dt": 5e-9, "every": 10000}
    go("hertz_one", steps=1640, **hz)
    go("hertz_two", nprocs=2, steps=1640, **hz)
    go("hertz_split1", steps=820, split=1, restart_file=tmp / "h1.restart", **hz)
    go("hertz_split2", nprocs=2, steps=820, split=1, restart_file=tmp / "h2.restart", **hz)
    go("hertz_restart21", steps=820, restart=1, restart_file=tmp / "h2.restart", **hz)
    return out


def test_fiber_does_not_pass_the_fin_edge(fin_runs):
    """Every step: every rod axis stays at least R from the fin's top edges (to 1e-4 R), and
    beads 5 and 6 (the rod on the edge) stay on their sides of the fin."""
    tr = frames(fin_runs["yes"]["traj"])
    assert tr.shape == (501, 11, 7)
    dmin = min(edge_distance(f[:, 1:4]).min() for f in tr)
    assert dmin >= R_BEAD * (1 - 1e-4), dmin
    assert (tr[:, 4, 1] < -R_BEAD).all() and (tr[:, 5, 1] > R_BEAD).all()
    tal = fin_runs["yes"]["tallies"]    # f_w, f_w[1..4], f_w[5] (rod impacts)
    assert tal[5] >= 1 and tal[0] == tal[5]    # the fiber touched the fin only with the rod
    # the fiber is held at the edge: the rod on it ends above the fin (its beads fell past it)
    end = tr[-1, :, 1:4]
    za = end[4, 2] + (end[5, 2] - end[4, 2]) * (-end[4, 0]) / (end[5, 0] - end[4, 0])
    assert za > 0.99 * R_BEAD and end[0, 2] < 0 and end[-1, 2] < 0


def test_without_rod_contact_the_fiber_falls_through(fin_runs):
    tr = frames(fin_runs["no"]["traj"])
    end = tr[-1, :, 1:4]
    assert (end[:, 2] < -R_BEAD).all()        # every bead below the fin's top
    assert fin_runs["no"]["tallies"][0] == 0


def test_fiber_energy_never_grows(fin_runs):
    """Kinetic (with the beads' spin) + elastic energy never exceeds its start (1e-9) and ends
    below it; while the rod is on the edge it may rise by at most 2e-3 of it between impacts:
    the impulse acts within a step whose forces come from its ends (O(dt), as for the beads of
    a bent fiber on a plate, docs/fix_wall_mesh.md)."""
    e = energies(fin_runs["yes"]["log"])
    assert e[-1, 2] >= 1 and e[0, 1] > 0
    assert e[:, 1].max() <= e[0, 1] * (1 + 1e-9)
    assert e[-1, 1] < e[0, 1]
    rise = max(e[k, 1] - e[:k + 1, 1].min() for k in range(len(e))) / e[0, 1]
    assert rise < 2e-3


def test_rod_landing_flat_rebounds_as_its_beads(fin_runs):
    """A straight fiber landing flat on a plate: its beads take the impact (no rod impact), all at
    e_n V (5 m/s, e_n = 0.9812), the fiber rebounds as one rod."""
    d, tal = fin_runs["plate"]["dump"], fin_runs["plate"]["tallies"]
    assert tal[0] == 11 and tal[5] == 0
    np.testing.assert_allclose(d[:, 6], impact.restitution(5.0, VY) * 5.0, rtol=1e-4)


@pytest.mark.parametrize("name", ["two", "split1", "split2", "restart21", "hertz_two", "hertz_split1",
                                  "hertz_split2", "hertz_restart21"])
def test_same_on_two_ranks_and_across_a_restart(fin_runs, name):
    ref, other = fin_runs["hertz_one" if name.startswith("hertz") else "yes"], fin_runs[name]
    assert other["tallies"][5] >= 1
    np.testing.assert_array_equal(other["dump"][:, 0], ref["dump"][:, 0])
    scale = np.abs(ref["dump"][:, 1:]).max(axis=0)
    assert (np.abs(other["dump"][:, 1:] - ref["dump"][:, 1:]) <= 1e-10 * scale).all(), name
    np.testing.assert_array_equal(other["tallies"][[0, 1, 5]], ref["tallies"][[0, 1, 5]])
    np.testing.assert_allclose(other["tallies"][2:5], ref["tallies"][2:5], rtol=1e-10,
                               atol=1e-10 * np.abs(ref["tallies"][2:5]).max())


def test_rod_starting_across_an_edge_is_refused(lmp, tmp_path):
    """Beads on both sides of a thin fin, the axis 2 um below its top edges: an error naming the rod."""
    free_rod(lmp, fin_stl(tmp_path / "fin.stl"), [-0.5 * L_ROD, 0, -2e-6], [0.5 * L_ROD, 0, -2e-6], (0, 0, 0), 1e-8,
             fixargs="check yes")
    with pytest.raises(Exception, match=r"the rod from bead 1 to bead 2 starts across an edge of wall "
                                        r".*fin.stl: its axis passes 2e-06 m from it, inside the rod's "
                                        r"radius 1e-05 m"):
        lmp.command("run 0")


def test_hertz_fiber_on_the_fin(fin_runs):
    """model hertz: the fiber on the fin is held by the rod's soft contact: every rod axis stays
    beyond the hard core (R/2) of the fin's top edges, the overlap stays small (Hertz at 5 m/s:
    below 0.1 R), the total energy never exceeds its start."""
    tr = frames(fin_runs["hertz"]["traj"])
    dmin = min(edge_distance(f[:, 1:4]).min() for f in tr)
    assert 0.9 * R_BEAD <= dmin < R_BEAD, dmin
    e = energies(fin_runs["hertz"]["log"])
    assert e[:, 1].max() <= e[0, 1] * (1 + 1e-9)
    assert fin_runs["hertz"]["tallies"][5] >= 1
    end = tr[-1, :, 1:4]
    za = end[4, 2] + (end[5, 2] - end[4, 2]) * (-end[4, 0]) / (end[5, 0] - end[4, 0])
    assert za > 0.49 * R_BEAD
