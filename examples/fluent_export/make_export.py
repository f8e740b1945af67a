"""Write export.txt: a small synthetic stand-in for a Fluent ASCII solution export (File > Export >
Solution Data > ASCII), with Fluent's column names and its coordinates in mm, for
fluent_export.toml. The flow (NOT a CFD solution): a swirl about the x axis at 1000 rad/s on an
axial 3 m/s, in air, sampled at a slightly jittered 0.5 mm lattice of nodes over a 3 mm cube.
Run: python make_export.py (writes export.txt next to this script)."""
import pathlib

import numpy as np

AXIAL, SWIRL = 3.0, 1000.0          # m/s, rad/s
RHO, MU = 1.225, 1.7894e-5


def export_rows(seed: int = 1) -> list[str]:
    rng = np.random.default_rng(seed)
    g = np.arange(-1.5, 1.51, 0.5)                       # mm
    p = np.stack(np.meshgrid(g + 1.5, g, g, indexing="ij"), axis=-1).reshape(-1, 3)
    p = p + rng.uniform(-0.05, 0.05, p.shape)            # mm, a node cloud, not a grid
    y, z = p[:, 1] * 1e-3, p[:, 2] * 1e-3
    u = np.column_stack([np.full(len(p), AXIAL), -SWIRL * z, SWIRL * y])
    pressure = 101325.0 - 0.5 * RHO * (SWIRL ** 2) * (y ** 2 + z ** 2)
    head = ("nodenumber, x-coordinate, y-coordinate, z-coordinate, pressure, x-velocity, y-velocity, "
            "z-velocity, density, viscosity-lam")
    rows = [head]
    for k, (pt, pr, v) in enumerate(zip(p, pressure, u), start=1):
        vals = [*pt, pr, *v, RHO, MU]
        rows.append(f"{k:10d}, " + ", ".join(f"{x:.6e}" for x in vals))
    return rows


if __name__ == "__main__":
    pathlib.Path(__file__).with_name("export.txt").write_text("\n".join(export_rows()) + "\n")
