"""Write duct.stl: a straight round duct along x (radius 1 mm, 6 mm long, open ends), in mm,
normals pointing inwards (into the fluid), as a user's CAD export would give it.
Run: python make_duct.py (writes duct.stl next to this script)."""
import pathlib

import numpy as np

from vortexfiber.stl import write_stl

RADIUS, LENGTH, SEGMENTS, RINGS = 1.0, 6.0, 16, 6     # mm


def duct() -> np.ndarray:
    phi = np.linspace(0.0, 2 * np.pi, SEGMENTS + 1)
    x = np.linspace(0.0, LENGTH, RINGS + 1)
    ring = lambda xi, p: [xi, RADIUS * np.cos(p), RADIUS * np.sin(p)]   # noqa: E731
    tris = []
    for i in range(RINGS):
        for j in range(SEGMENTS):
            a, b = ring(x[i], phi[j]), ring(x[i + 1], phi[j])
            c, d = ring(x[i + 1], phi[j + 1]), ring(x[i], phi[j + 1])
            tris += [[a, b, c], [a, c, d]]      # this order: normals towards the axis
    return np.array(tris)


if __name__ == "__main__":
    write_stl(pathlib.Path(__file__).with_name("duct.stl"), duct(), name="duct")
