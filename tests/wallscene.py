"""Small scenes for the wall tests: STL shapes and a single bead against them."""
from __future__ import annotations

import math

import numpy as np

from vortexfiber.materials import COTTON

R_BEAD = COTTON.diameter / 2  # bead radius of the seed's 20 um fiber
M_SPHERE = 4 / 3 * math.pi * R_BEAD**3 * COTTON.density   # a solid cotton sphere of that radius


def box(lo, hi, inward: bool = False) -> np.ndarray:
    """Closed box; normals outward (a solid in the fluid) or inward (fluid inside)."""
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    c = np.array([[lo[0], lo[1], lo[2]], [hi[0], lo[1], lo[2]], [hi[0], hi[1], lo[2]], [lo[0], hi[1], lo[2]],
                  [lo[0], lo[1], hi[2]], [hi[0], lo[1], hi[2]], [hi[0], hi[1], hi[2]], [lo[0], hi[1], hi[2]]])
    quads = [(0, 3, 2, 1), (4, 5, 6, 7), (0, 1, 5, 4), (2, 3, 7, 6), (1, 2, 6, 5), (0, 4, 7, 3)]
    tris = []
    for a, b, cc, d in quads:
        tris += [[c[a], c[b], c[cc]], [c[a], c[cc], c[d]]]
    tris = np.array(tris)
    return tris[:, ::-1] if inward else tris


def cylinder(radius: float, y0: float, y1: float, nseg: int, cone_radius1: float | None = None) -> np.ndarray:
    """Open faceted tube about the y axis (a cone if the radius at y1 differs), normals inward."""
    r1 = radius if cone_radius1 is None else cone_radius1
    tris = []
    for k in range(nseg):
        a0, a1 = 2 * math.pi * k / nseg, 2 * math.pi * (k + 1) / nseg
        p = lambda r, a, y: [r * math.cos(a), y, r * math.sin(a)]
        A, B, C, D = p(radius, a0, y0), p(radius, a1, y0), p(r1, a1, y1), p(r1, a0, y1)
        tris += [[A, C, B], [A, D, C]]
    tris = np.array(tris)
    # orient every triangle with its normal towards the axis (into the fluid)
    n = np.cross(tris[:, 1] - tris[:, 0], tris[:, 2] - tris[:, 0])
    c = tris.mean(axis=1)
    outward = np.einsum("ij,ij->i", n, c * np.array([1.0, 0.0, 1.0])) > 0
    tris[outward] = tris[outward][:, ::-1]
    return tris


def bead_scene(lmp, stl_files, x0, v0, w0=(0, 0, 0), dt=1e-8, fixargs: str = "",
               density: float = COTTON.density, radius: float = R_BEAD, box_half: float = 5e-3, gravity: float = 0.0):
    """One bead (atom_style sphere, nve/sphere) with fix wall/mesh 'w'; nothing run yet."""
    files = " ".join(str(f) for f in stl_files)
    b = box_half
    cmds = f"""
units si
atom_style sphere
atom_modify map array
boundary f f f
region box block {-b} {b} {-b} {b} {-b} {b}
create_box 1 box
create_atoms 1 single {x0[0]} {x0[1]} {x0[2]}
set atom 1 diameter {2 * radius} density {density}
velocity all set {v0[0]} {v0[1]} {v0[2]}
set atom 1 omega {w0[0]} {w0[1]} {w0[2]}
fix 1 all nve/sphere
fix w all wall/mesh {files} {fixargs}
timestep {dt}
"""
    if gravity:
        cmds += f"fix g all gravity {gravity} vector 0 0 -1\n"
    for line in cmds.strip().splitlines():
        lmp.command(line)


def state(lmp):
    x = lmp.numpy.extract_atom("x")[0].copy()
    v = lmp.numpy.extract_atom("v")[0].copy()
    w = lmp.numpy.extract_atom("omega")[0].copy()
    return x, v, w


def kinetic(lmp, radius=R_BEAD):
    m = lmp.numpy.extract_atom("rmass")[0]
    x, v, w = state(lmp)
    return 0.5 * m * v @ v + 0.5 * 0.4 * m * radius**2 * w @ w


def mesh_distance(points, tris) -> np.ndarray:
    """Distance of each point (P, 3) to the nearest of the triangles (T, 3, 3): faces, edges and
    vertices (the bead centre must stay at least one radius from every wall)."""
    p = np.asarray(points, float)[:, None, :]
    a, b, c = (np.asarray(tris, float)[None, :, k, :] for k in range(3))

    def seg(p, u, v):
        d = v - u
        t = np.clip(np.einsum("ptk,ptk->pt", p - u, d) / np.einsum("ptk,ptk->pt", d, d), 0.0, 1.0)
        return np.linalg.norm(p - (u + t[..., None] * d), axis=-1)

    n = np.cross(b - a, c - a)
    n = n / np.linalg.norm(n, axis=-1, keepdims=True)
    h = np.einsum("ptk,ptk->pt", p - a, n)
    q = p - h[..., None] * n       # projection on the triangle's plane
    inside = np.ones(h.shape, bool)
    for u, v in ((a, b), (b, c), (c, a)):
        inside &= np.einsum("ptk,ptk->pt", np.cross(v - u, q - u), n) >= 0.0
    d = np.where(inside, np.abs(h), np.minimum(np.minimum(seg(p, a, b), seg(p, b, c)), seg(p, c, a)))
    return d.min(axis=1)


def fin(half_thick: float = 1e-6, half_y: float = 5e-4, depth: float = 5e-4) -> np.ndarray:
    """A thin vertical fin: closed box |x| <= half_thick, |y| <= half_y, -depth <= z <= 0 (a sharp
    edge along y at the top, z = 0), normals outward (a solid in the fluid)."""
    return box([-half_thick, -half_y, -depth], [half_thick, half_y, 0.0])


def fin_stl(path, **kw):
    from vortexfiber.stl import write_stl
    return write_stl(path, fin(**kw))
