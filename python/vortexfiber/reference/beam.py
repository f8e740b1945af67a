"""Known answers the bead-rod fiber must reproduce (docs/validation.md, Known answers)."""
from __future__ import annotations

import math

import numpy as np
from scipy import integrate, optimize, special


def second_moment(d: float) -> float:
    """Second moment of area of a circular section of diameter d, pi d^4 / 64."""
    return math.pi * d**4 / 64.0


def cantilever_tip_deflection(load: float, length: float, youngs: float, diameter: float) -> float:
    """Small-deflection tip deflection of a cantilever with a tip load: P L^3 / (3 E I)."""
    return load * length**3 / (3.0 * youngs * second_moment(diameter))


def channel_cantilever_deflection(u_max: float, height: float, length: float, youngs: float, diameter: float,
                                  viscosity: float) -> float:
    """Free-end deflection of a fiber clamped on one wall of a laminar channel, hanging across
    the parabolic profile of peak speed U_m (Lawryshyn; seed section 3.1.2, slender-body drag
    4 pi mu u / ln(L/D) per length): w = (2 pi / 45) mu U_m L^5 (33 H - 26 L) / (E I H^2 ln(L/D))."""
    return (2 * math.pi / 45) * viscosity * u_max * length**5 * (33 * height - 26 * length) / (
        youngs * second_moment(diameter) * height**2 * math.log(length / diameter))


def elastica_tip(alpha: float) -> tuple[float, float, float]:
    """Large-deflection cantilever with a dead transverse tip load, alpha = P L^2 / (E I).

    Elliptic-integral solution of Bisshopp & Drucker (1945): with tip slope phi0,
    k^2 = (1 + sin phi0)/2 and sin phi1 = 1/(k sqrt 2),
    sqrt(alpha) = K(k) - F(phi1, k),  delta/L = 1 - 2 [E(k) - E(phi1, k)] / sqrt(alpha),
    x_tip/L = sqrt(2 sin phi0 / alpha). Returns (x_tip/L, delta/L, phi0).
    """
    if alpha <= 0:
        return 1.0, 0.0, 0.0

    def parts(phi0: float):
        m = (1.0 + math.sin(phi0)) / 2.0  # scipy uses the parameter m = k^2
        phi1 = math.asin(min(1.0, 1.0 / math.sqrt(2.0 * m)))
        return m, phi1

    def residual(phi0: float) -> float:
        m, phi1 = parts(phi0)
        return special.ellipk(m) - special.ellipkinc(phi1, m) - math.sqrt(alpha)

    phi0 = optimize.brentq(residual, 1e-12, math.pi / 2 - 1e-12, xtol=1e-15)
    m, phi1 = parts(phi0)
    delta = 1.0 - 2.0 * (special.ellipe(m) - special.ellipeinc(phi1, m)) / math.sqrt(alpha)
    x = math.sqrt(2.0 * math.sin(phi0) / alpha)
    return x, delta, phi0


def elastica_tip_ode(alpha: float) -> tuple[float, float]:
    """The same problem by shooting on theta'' = -alpha cos(theta), theta(0) = 0, theta'(1) = 0
    (an independent check of :func:`elastica_tip`). Returns (x_tip/L, delta/L)."""

    def shoot(kappa0: float):
        def rhs(_s, y):
            theta, dtheta, _x, _y = y
            return [dtheta, -alpha * math.cos(theta), math.cos(theta), math.sin(theta)]

        return integrate.solve_ivp(rhs, (0.0, 1.0), [0.0, kappa0, 0.0, 0.0], rtol=1e-11, atol=1e-13)

    k0 = optimize.brentq(lambda k: shoot(k).y[1, -1], 0.0, 2.0 * alpha + 1.0, xtol=1e-14)
    sol = shoot(k0)
    return float(sol.y[2, -1]), float(sol.y[3, -1])


def bending_frequency(length: float, youngs: float, diameter: float, density: float) -> float:
    """First bending frequency of a clamped-free beam: (1.8751^2 / 2 pi) sqrt(EI / (rho A L^4))."""
    area = math.pi * diameter**2 / 4.0
    beta = 1.8751040687119611
    return beta**2 / (2 * math.pi) * math.sqrt(youngs * second_moment(diameter) / (density * area * length**4))


def torsion_frequency(length: float, shear: float, density: float, sphere_inertia: bool = True) -> float:
    """First torsion frequency of a clamped-free shaft, f = sqrt(G/rho) / (4 L) for the rod's
    polar inertia m D^2/8 per segment; with the seed's bead inertia m D^2/10 the chain gives
    f sqrt(5/4)."""
    f = math.sqrt(shear / density) / (4.0 * length)
    return f * math.sqrt(5.0 / 4.0) if sphere_inertia else f


def zero_crossing_period(t: np.ndarray, y: np.ndarray) -> float:
    """Mean period of a signal from its upward zero crossings (linear interpolation)."""
    t, y = np.asarray(t, float), np.asarray(y, float) - np.mean(y)
    idx = np.nonzero((y[:-1] < 0) & (y[1:] >= 0))[0]
    if len(idx) < 2:
        raise ValueError("fewer than two upward zero crossings: record a longer signal")
    tc = t[idx] - y[idx] * (t[idx + 1] - t[idx]) / (y[idx + 1] - y[idx])
    return float((tc[-1] - tc[0]) / (len(tc) - 1))
