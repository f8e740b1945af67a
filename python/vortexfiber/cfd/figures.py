"""The two flow figures of the cfd command (like the seed's flow figures): speed on the mid-plane
through the axis (z = 0) and on the cross-section at the jet plane (y = 0), walls drawn as the
boundary of the fluid mask."""
from __future__ import annotations

import pathlib

import numpy as np

from .. import geometry


def _plane(g, axis: int, value: float):
    ax = g.axes()
    j = int(np.argmin(np.abs(ax[axis] - value)))
    sl = [slice(None)] * 3
    sl[axis] = j
    sp = np.linalg.norm(g.velocity[tuple(sl)], axis=-1)
    m = g.mask[tuple(sl)]
    return sp, m


def midplane(g, nozzle: geometry.Nozzle, path: pathlib.Path, title: str) -> pathlib.Path:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    sp, m = _plane(g, 2, 0.0)
    x, y = g.axes()[0] * 1e3, g.axes()[1] * 1e3
    fig, ax = plt.subplots(figsize=(5.2, 7.5))
    im = ax.pcolormesh(x, y, np.ma.masked_where(m.T < 0.5, sp.T), shading="nearest", cmap="jet", vmin=0,
                       vmax=min(float(sp.max()), 200.0))
    ax.contour(x, y, m.T, levels=[0.5], colors="k", linewidths=0.8)
    ax.axhline(-nozzle.H, color="w", lw=0.5, ls=":")
    return _finish(fig, ax, im, path, "y (mm), nozzle axis", f"speed |u| on the mid-plane z = 0\n{title}",
                   "|u| (m/s), clipped at 200", 0.7)


def jetplane(g, nozzle: geometry.Nozzle, path: pathlib.Path, title: str) -> pathlib.Path:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    ax3 = g.axes()
    j = int(np.argmin(np.abs(ax3[1])))
    u = g.velocity[:, j, :]
    sp = np.linalg.norm(u, axis=-1)
    m = g.mask[:, j, :]
    x, z = ax3[0] * 1e3, ax3[2] * 1e3
    fig, ax = plt.subplots(figsize=(6.2, 5.4))
    im = ax.pcolormesh(x, z, np.ma.masked_where(m.T < 0.5, sp.T), shading="nearest", cmap="jet", vmin=0,
                       vmax=float(np.percentile(sp[m > 0.5], 99.5)))
    ax.contour(x, z, m.T, levels=[0.5], colors="k", linewidths=0.8)
    s = 4
    X, Z = np.meshgrid(x[::s], z[::s], indexing="ij")
    U, W = u[::s, ::s, 0], u[::s, ::s, 2]
    keep = m[::s, ::s] > 0.5
    ax.quiver(X[keep], Z[keep], U[keep], W[keep], color="w", scale=3000, width=0.003)
    return _finish(fig, ax, im, path, "z (mm)",
                   f"speed |u| on the jet plane y = 0 (arrows: in-plane velocity)\n{title}", "|u| (m/s)", 0.8)


def _finish(fig, ax, im, path: pathlib.Path, ylabel: str, title: str, bar: str, shrink: float) -> pathlib.Path:
    """Axes in mm at equal scale, the title and the colour bar; writes the figure to ``path``."""
    import matplotlib.pyplot as plt

    ax.set_aspect("equal")
    ax.set_xlabel("x (mm)")
    ax.set_ylabel(ylabel)
    ax.set_title(title, fontsize=9)
    fig.colorbar(im, ax=ax, label=bar, shrink=shrink)
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)
    return path


def both(g, nozzle, out: pathlib.Path, title: str) -> list[pathlib.Path]:
    out = pathlib.Path(out)
    return [midplane(g, nozzle, out / "speed_midplane.png", title), jetplane(g, nozzle, out / "speed_jetplane.png", title)]
