"""Closed forms for the drag of a long circular cylinder, and the three readings of the seed's
drag law (eq. 28-29, whose exponents the extracted text lost; docs/fix_cfd_drag.md, "Reading of
eq. 28-29"): ``swapped`` (theta from the rod axis, the sin(theta) law is C_Dn: what
``drag paper`` implements), ``printed`` (the labels as printed) and ``normal`` (the labels as
printed, theta from the rod normal). References: White's correlation C_D = 1 + 10 Re^-2/3
(1 <= Re <= 2e5; Viscous Fluid Flow), Lamb's Oseen solution 8 pi / (Re (1/2 - gamma - ln(Re/8)))
(Re < 1) and, for inclined cylinders, the independence principle C_Dn = sin(theta)
C_D,White(Re sin(theta))."""
from __future__ import annotations

import math

EULER_GAMMA = 0.5772156649015329
READINGS = ("swapped", "printed", "normal")


def _eq28(Re, ang):
    return 0.9 * Re ** -0.316 * max(math.cos(ang), 0.0) ** 1.355 + 0.078 * max(math.sin(2 * ang), 0.0) ** 1.12


def _eq29(Re, ang):
    s = max(math.sin(ang), 0.0)
    return 0.811 * s ** 1.395 + 10.593 * Re ** -0.847 * s ** 0.895


def reading(name: str, Re: float, theta: float) -> tuple[float, float]:
    """(C_Dn, C_Dt) of one reading; theta from the rod axis (0 = axial flow)."""
    if name == "swapped":
        return _eq29(Re, theta), _eq28(Re, theta)
    if name == "printed":
        return _eq28(Re, theta), _eq29(Re, theta)
    if name == "normal":
        psi = math.pi / 2 - theta
        return _eq28(Re, psi), _eq29(Re, psi)
    raise KeyError(name)



def white(Re: float) -> float:
    return 1.0 + 10.0 * Re ** (-2.0 / 3.0) if Re >= 1.0 else math.nan


def oseen(Re: float) -> float:
    return 8 * math.pi / (Re * (0.5 - EULER_GAMMA - math.log(Re / 8))) if Re < 1.0 else math.nan


def cylinder(Re: float) -> float:
    """the cross-flow reference: White for Re >= 1, Oseen below"""
    return white(Re) if Re >= 1.0 else oseen(Re)


def independence(Re: float, theta: float) -> float:
    """C_Dn (on |V| V_n) of an inclined cylinder by the independence principle"""
    return math.sin(theta) * white(Re * math.sin(theta))
