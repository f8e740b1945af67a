"""Reference formulas of the bead-wall impact model (seed section 2.2; docs/fix_wall_mesh.md).

The C++ fix ``wall/mesh`` implements the same laws; these functions give the known answers its
tests compare against, and the numbers quoted in ``docs/fix_wall_mesh.md``. Their defaults are
the fix's: the cotton fiber and nozzle wall of :mod:`vortexfiber.materials`.
"""
from __future__ import annotations

import math

import numpy as np

from ..materials import COTTON, WALL_POISSON, WALL_YOUNGS


def equivalent_modulus(E_s: float = WALL_YOUNGS, nu_s: float = WALL_POISSON, E_p: float = COTTON.youngs,
                       nu_p: float = COTTON.poisson) -> float:
    """E* = [(1 - nu_s^2)/E_s + (1 - nu_p^2)/E_p]^-1 (seed eq. 37)."""
    return 1.0 / ((1 - nu_s**2) / E_s + (1 - nu_p**2) / E_p)


def yield_velocity_sphere(sigma_y: float = COTTON.yield_strength, estar: float | None = None,
                          rho: float = COTTON.density) -> float:
    """V_y = 1.56 sqrt(sigma_y^5 / (E*^4 rho)), a solid sphere of the particle density."""
    estar = equivalent_modulus() if estar is None else estar
    return 1.56 * math.sqrt(sigma_y**5 / (estar**4 * rho))


def yield_velocity_mass(radius: float, mass: float, sigma_y: float = COTTON.yield_strength,
                        estar: float | None = None) -> float:
    """V_y^2 = pi^5 R^3 sigma_y^5 / (30 E*^4 m), the bead's real mass."""
    estar = equivalent_modulus() if estar is None else estar
    return math.sqrt(math.pi**5 * radius**3 * sigma_y**5 / (30 * estar**4 * mass))


def hertz_contact_time(vn: float, mass: float, radius: float, estar: float | None = None) -> float:
    """Duration of an elastic Hertz impact of a sphere at normal speed vn on a plane,
    t_c = 2.87 (m^2 / (R E*^2 V))^(1/5) (Johnson 1985, sec. 11.4)."""
    estar = equivalent_modulus() if estar is None else estar
    return 2.87 * (mass**2 / (radius * estar**2 * vn)) ** 0.2


def restitution(vn: float, vy: float) -> float:
    """Normal restitution: 1 up to V_y, Thornton (1997) above it."""
    if vn <= vy:
        return 1.0
    r = vy / vn
    return (math.sqrt(6 * math.sqrt(3) / 5) * math.sqrt(1 - r * r / 6)
            * (r / (r + 2 * math.sqrt(6 / 5 - r * r / 5))) ** 0.25)


def impact(v, w, n, mass: float, radius: float, en: float, friction: float,
           inertia: float | None = None):
    """Impulse solution of a sphere hitting a plane of unit normal n (seed eq. 33-40).

    Returns (v', w', sliding). Sticking (rolling without slip) when the slip of the contact
    point can be removed within the friction cone, else Coulomb sliding.
    """
    v = np.asarray(v, float).copy()
    w = np.asarray(w, float).copy()
    n = np.asarray(n, float) / np.linalg.norm(n)
    inertia = 0.4 * mass * radius**2 if inertia is None else inertia
    vn = v @ n
    if vn >= 0:
        return v, w, False
    jn = -(1 + en) * mass * vn
    rc = -radius * n
    u = v + np.cross(w, rc)
    ut = u - (u @ n) * n
    slip = np.linalg.norm(ut)
    kt = 1 / mass + radius**2 / inertia
    jt = np.zeros(3)
    sliding = False
    if slip > 0:
        if slip / kt <= friction * jn:
            jt = -ut / kt
        else:
            jt = -friction * jn * ut / slip
            sliding = True
    J = jn * n + jt
    return v + J / mass, w + np.cross(rc, jt) / inertia, sliding


def critical_angle(en: float, friction: float, spin_term: float = 0.0) -> float:
    """Critical impact angle from the wall normal, tan(theta_m) = 7/2 f (1 + e_n) + R w / V cos(theta)
    (seed eq. 40, solid sphere)."""
    return math.atan(3.5 * friction * (1 + en) + spin_term)
