"""Free vibration of the bead-rod fiber: bending and torsion frequencies, energy, momentum."""
import math

import numpy as np
import pytest

from vortexfiber import fiber
from vortexfiber.reference import beam
from beadrod_scene import D_FIBER, E_COTTON, RHO_COTTON, axial_dt, quat_from_axis_angle, quat_mul, setup, trace
from conftest import by_id, set_by_id

LENGTH = 1e-3


def test_first_bending_frequency(lmp, tmp_path):
    n = 30
    fib = fiber.cantilever(LENGTH, n)
    setup(lmp, fib, tmp_path, pin=(1, 2), dt=0.7 * axial_dt(fib.rod_lengths[0]))
    lmp.command("run 0")
    # start from the static tip-load shape, w(x) ~ x^2 (3L - x), 1 % of L at the tip
    x = by_id(lmp, "x")
    s = np.clip(x[:, 0], 0.0, None)
    x[:, 1] = 0.01 * LENGTH * s**2 * (3 * LENGTH - s) / (2 * LENGTH**3)
    set_by_id(lmp, "x", x)
    f1 = beam.bending_frequency(LENGTH, E_COTTON, D_FIBER, RHO_COTTON)
    steps = int(3.2 / f1 / lmp.extract_global("dt"))
    t, y = trace(lmp, steps, 20, lambda l: by_id(l, "x")[-1, 1])
    f = 1.0 / beam.zero_crossing_period(t, y)
    assert f == pytest.approx(f1, rel=0.02)


def test_first_torsion_frequency(lmp, tmp_path):
    n = 30
    fib = fiber.cantilever(LENGTH, n)
    setup(lmp, fib, tmp_path, clamp=(1, 2), fix_args=f"{E_COTTON} nu 0.0",
          dt=0.5 * axial_dt(fib.rod_lengths[0]))
    lmp.command("run 0")
    x = by_id(lmp, "x")
    w = np.zeros((n + 1, 3))
    w[:, 0] = 100.0 * np.sin(0.5 * math.pi * np.clip(x[:, 0], 0, None) / LENGTH)  # first mode
    w[:2] = 0.0
    set_by_id(lmp, "omega", w)
    ft = beam.torsion_frequency(LENGTH, E_COTTON / 2, RHO_COTTON, sphere_inertia=True)
    steps = int(4.2 / ft / lmp.extract_global("dt"))
    t, wx = trace(lmp, steps, 2, lambda l: by_id(l, "omega")[-1, 0])
    f = 1.0 / beam.zero_crossing_period(t, wx)
    assert f == pytest.approx(ft, rel=0.03)
    # torsion springs are per rod, so the torsional clamp is the second held bead, half a rod
    # past the bending clamp: with that length the chain matches to the lumping error
    rod = fib.rod_lengths[0]
    ft_chain = beam.torsion_frequency(LENGTH - rod / 2, E_COTTON / 2, RHO_COTTON)
    assert f == pytest.approx(ft_chain, rel=0.003)


def _twisted_bent_fiber(lmp, tmp_path, steps_dt=0.4, shake=2e-7):
    """A free helically crimped fiber, shaken (random bead displacements of rms ``shake``),
    twisted (bead i turned by 0.05 i rad about x) and thrown with random velocities and spins."""
    fib = fiber.crimped(0.6e-3, amplitude=40e-6, wavelength=0.5e-3, n_rods=12, helix=True)
    setup(lmp, fib, tmp_path, dt=steps_dt * axial_dt(fib.rod_lengths.min()))
    lmp.command("run 0")
    rng = np.random.default_rng(7)
    x = by_id(lmp, "x")
    x += rng.normal(scale=shake, size=x.shape)
    set_by_id(lmp, "x", x)
    q = by_id(lmp, "quat")
    for i in range(len(q)):
        q[i] = quat_mul(quat_from_axis_angle([1, 0, 0], 0.05 * i), q[i])
    set_by_id(lmp, "quat", q)
    set_by_id(lmp, "v", rng.normal(scale=0.05, size=x.shape))
    set_by_id(lmp, "omega", rng.normal(scale=500.0, size=x.shape))
    return fib


def _momenta(lmp):
    m = by_id(lmp, "rmass")
    r = by_id(lmp, "radius")
    x, v, w = by_id(lmp, "x"), by_id(lmp, "v"), by_id(lmp, "omega")
    p = (m[:, None] * v).sum(axis=0)
    ang = (np.cross(x, m[:, None] * v) + (0.4 * m * r**2)[:, None] * w).sum(axis=0)
    return p, ang, (m[:, None] * np.abs(v)).sum(), np.linalg.norm(np.cross(x, m[:, None] * v), axis=1).sum()


def test_momentum_conserved_without_load(lmp, tmp_path):
    _twisted_bent_fiber(lmp, tmp_path)
    p0, l0, pscale, lscale = _momenta(lmp)
    lmp.command("run 4000")
    p1, l1, _, _ = _momenta(lmp)
    assert np.abs(p1 - p0).max() < 1e-12 * pscale
    assert np.abs(l1 - l0).max() < 1e-10 * lscale


def test_energy_bounded_free_vibration(lmp, tmp_path):
    _twisted_bent_fiber(lmp, tmp_path, steps_dt=0.2)
    lmp.command("compute ke all ke")
    lmp.command("compute rot all erotate/sphere")
    lmp.command("thermo_style custom step c_ke c_rot f_br")

    def total(l):
        return (l.extract_compute("ke", 0, 0) + l.extract_compute("rot", 0, 0)
                + l.extract_fix("br", 0, 0))

    lmp.command("run 0")
    e0 = total(lmp)
    t, e = trace(lmp, 100_000, 2000, total)
    assert np.all(np.isfinite(e))
    # velocity Verlet keeps the energy within an O((omega dt)^2) band and does not drift
    assert np.abs(e - e0).max() < 0.02 * e0
    assert abs(e[-10:].mean() - e[1:11].mean()) < 0.005 * e0


def test_internal_damping_decay_rate(lmp, tmp_path):
    """Kelvin-Voigt damping: a stretched single rod rings down as exp(-k tau t / (2 mu))."""
    rod = 1e-4
    fib = fiber.straight(rod, n_rods=1)
    m = fib.masses[0]
    mu = m / 2  # reduced mass of the two end beads
    k = E_COTTON * math.pi * D_FIBER**2 / 4 / rod
    omega = math.sqrt(k / mu)
    tau = 0.05 * 2 / omega  # damping ratio 0.05
    setup(lmp, fib, tmp_path, fix_args=f"{E_COTTON} nu 0.0 damping {tau}", dt=0.02 * 2 / omega)
    lmp.command("run 0")
    x = by_id(lmp, "x")
    x[1, 0] += 1e-7
    set_by_id(lmp, "x", x)
    period = 2 * math.pi / omega
    steps = int(6 * period / lmp.extract_global("dt"))
    t, stretch = trace(lmp, steps, 1, lambda l: np.diff(by_id(l, "x")[:, 0])[0] - rod)
    peaks = [i for i in range(1, len(stretch) - 1) if stretch[i - 1] < stretch[i] >= stretch[i + 1] and stretch[i] > 0]
    rate = -np.polyfit(t[peaks], np.log(stretch[peaks]), 1)[0]
    assert rate == pytest.approx(k * tau / (2 * mu), rel=0.02)


SPIN = 4.6e3 * np.array([1.0, -0.5, 2.0]) / math.sqrt(5.25)  # rad/s, |SPIN| = 4.6e3


def _deformed_arc(lmp, tmp_path, tau, dt):
    """A bent rest state (arc) with its beads displaced (rms 0.5 um) and turned (0.1 rad): bent
    and twisted away from rest, with Kelvin-Voigt damping ``tau``."""
    setup(lmp, fiber.arc(0.4e-3, 1.2, 10), tmp_path, fix_args=f"{E_COTTON} nu 0.0 damping {tau}", dt=dt)
    lmp.command("run 0")
    rng = np.random.default_rng(11)
    x = by_id(lmp, "x")
    set_by_id(lmp, "x", x + rng.normal(scale=5e-7, size=x.shape))
    q = by_id(lmp, "quat")
    set_by_id(lmp, "quat", np.array([quat_mul(quat_from_axis_angle(rng.normal(size=3), 0.1), qi) for qi in q]))


def _spin(lmp, V=(0.3, -0.2, 0.1)):
    """Rigid velocities: v = V + SPIN x (x - centroid), every bead spinning at SPIN."""
    x = by_id(lmp, "x")
    v = np.asarray(V) + np.cross(SPIN, x - x.mean(axis=0))
    set_by_id(lmp, "v", v)
    set_by_id(lmp, "omega", np.tile(SPIN, (len(x), 1)))
    return v


def _loads(lmp):
    lmp.command("run 0")
    return by_id(lmp, "f"), by_id(lmp, "torque")


def test_rigid_spin_of_bent_fiber_is_not_damped(lmp, tmp_path):
    """A bent, twisted fiber spinning (4.6e3 rad/s) and translating rigidly: the Kelvin-Voigt
    damping adds no load (the bending rate is taken in the bead's frame) and dissipates nothing."""
    _deformed_arc(lmp, tmp_path, 1e-7, dt=1e-9)  # the stable step with this damping: 1.9e-9 s
    n = len(by_id(lmp, "x"))
    set_by_id(lmp, "v", np.zeros((n, 3)))
    set_by_id(lmp, "omega", np.zeros((n, 3)))
    f0, t0 = _loads(lmp)  # at rest: the elastic loads alone
    fs, ts = np.abs(f0).max(), np.abs(t0).max()
    assert fs > 0 and ts > 0
    v = _spin(lmp)
    f1, t1 = _loads(lmp)
    assert np.abs(f1 - f0).max() < 1e-10 * fs
    assert np.abs(t1 - t0).max() < 1e-10 * ts
    # the loads' power in the rigid motion (zero for internal loads that balance)
    w = by_id(lmp, "omega")
    power = np.sum(f1 * v) + np.sum(t1 * w)
    scale = np.sum(np.abs(f1 * v)) + np.sum(np.abs(t1 * w))
    assert abs(power) < 1e-10 * scale
    # the damping is on: a deformation rate of the same speed (no spin) changes the loads
    rng = np.random.default_rng(2)
    set_by_id(lmp, "v", rng.normal(scale=np.abs(v).max(), size=v.shape))
    set_by_id(lmp, "omega", np.zeros((n, 3)))
    f2, _ = _loads(lmp)
    assert np.abs(f2 - f0).max() > 1e-3 * fs


def test_damped_spinning_fiber_conserves_momentum(lmp, tmp_path):
    """The deformed arc, free, spinning and vibrating with damping on: the internal loads
    (damping included) conserve linear and angular momentum."""
    _deformed_arc(lmp, tmp_path, 1e-8, dt=4e-9)
    _spin(lmp)
    p0, l0, pscale, lscale = _momenta(lmp)
    lmp.command("run 2000")
    p1, l1, _, _ = _momenta(lmp)
    assert np.abs(p1 - p0).max() < 1e-12 * pscale
    assert np.abs(l1 - l0).max() < 1e-10 * lscale
