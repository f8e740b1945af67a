"""Fiber materials: diameter, density, Young's modulus, Poisson's ratio and the yield strength the
wall restitution law uses (``fix wall/mesh`` keyword ``bead``), and the nozzle wall's elastic
constants (keyword ``wall``). One place for the numbers of the seed's Table 1 (cotton fiber,
ceramic nozzle), which are also the defaults of the C++ fixes: :mod:`vortexfiber.fiber`, the
scenes, :mod:`vortexfiber.reference`, the tests and the benchmarks take them from here."""
from __future__ import annotations

import difflib
from dataclasses import dataclass


@dataclass(frozen=True)
class Material:
    """A fiber material in SI units."""

    diameter: float            # m
    density: float             # kg/m^3
    youngs: float              # Pa
    poisson: float = 0.0
    yield_strength: float = 0.5e9   # Pa, for the wall restitution (fix wall/mesh bead ...)

    def __post_init__(self) -> None:
        for name in ("diameter", "density", "youngs", "yield_strength"):
            v = getattr(self, name)
            if not (isinstance(v, (int, float)) and v > 0 and v < float("inf")):
                raise ValueError(f"material {name} must be a finite number > 0, got {v!r}")
        if not -1.0 < self.poisson <= 0.5:
            raise ValueError(f"material poisson must be in (-1, 0.5], got {self.poisson!r}")


# seed Table 1: a 20 um cotton fiber, 1540 kg/m^3, E = 8 GPa, nu = 0, yield strength 0.5 GPa
COTTON = Material(diameter=20e-6, density=1540.0, youngs=8e9, poisson=0.0, yield_strength=0.5e9)

MATERIALS: dict[str, Material] = {"cotton": COTTON}

# seed Table 1: the nozzle wall, E = 320 GPa, nu = 0.22 (fix wall/mesh's default keyword wall)
WALL_YOUNGS, WALL_POISSON = 320e9, 0.22


def closest(name: str, choices) -> str:
    """' (did you mean X?)' for the closest of ``choices``, or ''."""
    near = difflib.get_close_matches(str(name), list(choices), n=1, cutoff=0.5)
    return f" (did you mean {near[0]!r}?)" if near else ""


def get(name: str, extra: dict[str, Material] | None = None) -> Material:
    """The material called ``name`` (the built-in ones and ``extra``); a clear error otherwise."""
    known = {**MATERIALS, **(extra or {})}
    if name not in known:
        raise ValueError(f"unknown material {name!r}{closest(name, known)}; known: {', '.join(sorted(known))}")
    return known[name]
