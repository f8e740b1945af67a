"""Small STL reader/writer on numpy arrays of triangles, shape (n, 3, 3).

Vertex order is counter-clockwise seen from the side the normal points to (right-hand rule);
the normal written to the file is computed from it. ``fix wall/mesh`` wants normals into the
fluid.
"""
from __future__ import annotations

import pathlib
import struct

import numpy as np


def normals(tris: np.ndarray) -> np.ndarray:
    """Unit normals (n, 3) of triangles (n, 3, 3) by the right-hand rule; 0 for a degenerate one."""
    t = np.asarray(tris, float)
    n = np.cross(t[:, 1] - t[:, 0], t[:, 2] - t[:, 0])
    ln = np.linalg.norm(n, axis=1, keepdims=True)
    return np.divide(n, ln, out=np.zeros_like(n), where=ln > 0)


def write_stl(path: str | pathlib.Path, tris, binary: bool = True, name: str = "wall") -> pathlib.Path:
    """Write triangles (n, 3, 3) to an STL file, binary (float32) or ASCII."""
    path = pathlib.Path(path)
    t = np.asarray(tris, float).reshape(-1, 3, 3)
    n = normals(t)
    if binary:
        rec = np.zeros(len(t), dtype=[("n", "<f4", 3), ("v", "<f4", (3, 3)), ("a", "<u2")])
        rec["n"] = n
        rec["v"] = t
        header = f"vortexfiber {name}".encode()[:80].ljust(80, b" ")
        path.write_bytes(header + struct.pack("<I", len(t)) + rec.tobytes())
    else:
        lines = [f"solid {name}"]
        for tri, nn in zip(t, n):
            lines.append(f"  facet normal {nn[0]:.9e} {nn[1]:.9e} {nn[2]:.9e}")
            lines.append("    outer loop")
            lines += [f"      vertex {p[0]:.12e} {p[1]:.12e} {p[2]:.12e}" for p in tri]
            lines.append("    endloop")
            lines.append("  endfacet")
        lines.append(f"endsolid {name}")
        path.write_text("\n".join(lines) + "\n")
    return path


def read_stl(path: str | pathlib.Path) -> np.ndarray:
    """Read a binary or ASCII STL into an (n, 3, 3) float array."""
    data = pathlib.Path(path).read_bytes()
    if len(data) >= 84:
        (count,) = struct.unpack("<I", data[80:84])
        if len(data) == 84 + 50 * count:
            rec = np.frombuffer(data[84:], dtype=[("n", "<f4", 3), ("v", "<f4", (3, 3)), ("a", "<u2")])
            return rec["v"].astype(float)
    if not data.strip():
        raise ValueError(f"STL file {path} is empty")
    try:
        text = data.decode()
    except UnicodeDecodeError:
        if len(data) >= 84:
            raise ValueError(f"binary STL file {path} is truncated or padded: its header announces {count} "
                             f"triangles ({84 + 50 * count} bytes), the file has {len(data)} bytes") from None
        raise ValueError(f"STL file {path}: {len(data)} bytes of binary data, shorter than a binary STL "
                         f"header (84 bytes)") from None
    if text.lstrip().startswith("solid") and "facet" not in text:
        raise ValueError(f"ASCII STL file {path} has no facets: a 'solid' with no triangles")
    try:
        verts = [list(map(float, ln.split()[1:4])) for ln in text.splitlines() if ln.strip().startswith("vertex")]
    except ValueError as e:
        raise ValueError(f"ASCII STL file {path}: a vertex line that is not three numbers ({e})") from None
    if not verts:
        raise ValueError(f"STL file {path}: neither a binary STL of the size its header announces nor an ASCII "
                         f"STL with facets")
    if len(verts) % 3 or any(len(v) != 3 for v in verts):
        raise ValueError(f"STL file {path}: {len(verts)} ASCII vertices, not a whole number of triangles")
    return np.asarray(verts, float).reshape(-1, 3, 3)


def closest_points(tris, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """For each point (M, 3): the squared distance to every triangle (M, n) and the closest points
    on them (M, n, 3) (regions of the triangle: face, edges, vertices)."""
    t = np.asarray(tris, float)
    p = np.asarray(points, float)[:, None, :]
    a, b, c = t[None, :, 0], t[None, :, 1], t[None, :, 2]
    ab, ac, ap = b - a, c - a, p - a
    dot = lambda u, v: np.sum(u * v, axis=-1)  # noqa: E731
    d1, d2 = dot(ab, ap), dot(ac, ap)
    bp, cp = p - b, p - c
    d3, d4, d5, d6 = dot(ab, bp), dot(ac, bp), dot(ab, cp), dot(ac, cp)
    va, vb, vc = d3 * d6 - d5 * d4, d5 * d2 - d1 * d6, d1 * d4 - d3 * d2
    with np.errstate(invalid="ignore", divide="ignore"):
        denom = va + vb + vc
        v_in, w_in = vb / denom, vc / denom                      # inside the face
        q = a + v_in[..., None] * ab + w_in[..., None] * ac
        cases = [                                                # (condition, closest point), last wins
            ((va <= 0) & (d4 - d3 >= 0) & (d5 - d6 >= 0),         # edge bc
             b + ((d4 - d3) / ((d4 - d3) + (d5 - d6)))[..., None] * (c - b)),
            ((vb <= 0) & (d2 >= 0) & (d6 <= 0), a + (d2 / (d2 - d6))[..., None] * ac),   # edge ac
            ((vc <= 0) & (d1 >= 0) & (d3 <= 0), a + (d1 / (d1 - d3))[..., None] * ab),   # edge ab
            ((d6 >= 0) & (d5 <= d6), np.broadcast_to(c, q.shape)),                          # vertex c
            ((d3 >= 0) & (d4 <= d3), np.broadcast_to(b, q.shape)),                          # vertex b
            ((d1 <= 0) & (d2 <= 0), np.broadcast_to(a, q.shape)),                           # vertex a
        ]
    for cond, val in cases:
        q = np.where(cond[..., None], val, q)
    return np.sum((p - q) ** 2, axis=-1), q


def wall_clearance(tris, points: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Distance of each point (M, 3) to the triangles and whether it lies behind them (on the side
    away from the normals, which point into the fluid): the side of the nearest face, or at an edge
    or vertex of the mean normal of all equally near triangles, as ``fix wall/mesh check yes``
    decides it (so walls that share a fix are tested together). Returns distance (M,), behind (M,)
    bool and the index of the nearest triangle (M,)."""
    t = np.asarray(tris, float).reshape(-1, 3, 3)
    n = normals(t)
    pts = np.atleast_2d(np.asarray(points, float))
    dist, behind, nearest = np.empty(len(pts)), np.zeros(len(pts), bool), np.zeros(len(pts), int)
    chunk = max(1, 500_000 // len(t))          # points per pass: arrays of chunk x triangles
    for s in range(0, len(pts), chunk):
        p = pts[s:s + chunk]
        d2, q = closest_points(t, p)
        k = np.argmin(d2, axis=1)
        d = np.sqrt(d2[np.arange(len(p)), k])
        near = np.sqrt(d2) <= d[:, None] * (1 + 1e-9) + 1e-15
        nsum = near.astype(float) @ n
        g = p - q[np.arange(len(p)), k]
        dist[s:s + chunk], nearest[s:s + chunk] = d, k
        side = np.sum(g * nsum, axis=1)
        # equally near triangles all round (a point on the axis of a faceted tube): no side
        behind[s:s + chunk] = side < -1e-9 * d * np.maximum(1.0, near.sum(axis=1))
    return dist, behind, nearest
