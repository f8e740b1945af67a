"""PNG plots of a nozzle run (matplotlib, Agg backend): the seed's Fig. 14 (z(t) of the free
end), Fig. 15 (its velocity components), Fig. 19-like wrap angles per twist cycle, snapshots of
the fiber in the nozzle outline (side and top views), and z(t) of several conditions (Fig. 18,
20, 22). Inputs are :class:`vortexfiber.analysis.FreeEndMotion` results and MDAnalysis
universes; lengths are shown in mm, times in ms."""
from __future__ import annotations

import pathlib
from typing import Mapping, Sequence

import numpy as np

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from . import geometry  # noqa: E402

MM, MS = 1e3, 1e3   # m -> mm, s -> ms


def _save(fig, path) -> pathlib.Path:
    path = pathlib.Path(path)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def _shade_cycles(ax, cycles: Mapping[str, np.ndarray]) -> None:
    for k, (t0, t1) in enumerate(zip(cycles["start"], cycles["end"])):
        ax.axvspan(t0 * MS, t1 * MS, color="C1" if k % 2 else "C2", alpha=0.12, lw=0)
        ax.text(0.5 * (t0 + t1) * MS, 0.97, str(k + 1), transform=ax.get_xaxis_transform(), ha="center",
                va="top", fontsize=9)


def end_displacement(res, path, title: str = "Free end: transverse displacement z(t)") -> pathlib.Path:
    """z(t) of the free end with its twist cycles shaded and numbered (seed Fig. 14)."""
    fig, ax = plt.subplots(figsize=(7.5, 3.8))
    _shade_cycles(ax, res.cycles)
    ax.plot(res.time * MS, res.z * MM, color="C0", lw=1.4, label="z (transverse)")
    ax.plot(res.time * MS, res.axial * MM, color="0.5", lw=1.0, ls="--", label="y (axial)")
    ax.axhline(0.0, color="k", lw=0.6)
    for t in res.down_crossings:
        ax.axvline(t * MS, color="C3", lw=0.5, alpha=0.5)
    ax.set_xlabel("t (ms)")
    ax.set_ylabel("displacement (mm)")
    ax.set_title(f"{title}: {res.n_cycles} twist cycles")
    ax.legend(loc="lower left", fontsize=8)
    return _save(fig, path)


def end_velocity(res, path, smooth_time: float = 2e-5) -> pathlib.Path:
    """Velocity components of the free end (seed Fig. 15), raw (thin) and smoothed by a running
    mean over ``smooth_time`` seconds (thick; the seed smoothed with an FFT filter)."""
    fig, ax = plt.subplots(figsize=(7.5, 3.8))
    t = res.time * MS
    step = float(np.median(np.diff(res.time))) if len(res.time) > 1 else 0.0
    smooth = max(1, int(round(smooth_time / step))) if step > 0 else 1
    for c, name in enumerate("xyz"):
        v = res.velocity[:, c]
        ax.plot(t, v, color=f"C{c}", lw=0.5, alpha=0.35)
        if smooth > 1 and len(v) > smooth:
            v = np.convolve(v, np.ones(smooth) / smooth, mode="same")
        ax.plot(t, v, color=f"C{c}", lw=1.4, label=f"v{name}")
    ax.plot(t, res.speed, color="k", lw=0.8, ls=":", label="|v|")
    ax.axhline(0.0, color="k", lw=0.6)
    ax.set_xlabel("t (ms)")
    ax.set_ylabel("velocity (m/s)")
    ax.set_title(f"Free end velocity (max |v| = {res.max_speed:.1f} m/s; thick: {smooth_time * 1e6:.0f} us mean)")
    ax.legend(loc="upper left", fontsize=8, ncol=4)
    return _save(fig, path)


def wrap_angles(res, path) -> pathlib.Path:
    """Wrap angle and amplitude per twist cycle (seed Fig. 19)."""
    cyc = res.cycles
    n = len(cyc["start"])
    fig, ax = plt.subplots(figsize=(5.5, 3.6))
    k = np.arange(1, n + 1)
    ax.bar(k - 0.2, cyc["wrap_angle"], 0.4, color="C0", label="wrap angle (deg)")
    ax.set_xlabel("twist cycle")
    ax.set_ylabel("wrap angle (deg)")
    ax.set_ylim(0, 90)
    ax2 = ax.twinx()
    ax2.bar(k + 0.2, cyc["amplitude"] * MM, 0.4, color="C1", label="z amplitude (mm)")
    ax2.set_ylabel("z amplitude (mm)")
    ax.set_xticks(k)
    ax.set_title("Per twist cycle" if n else "No complete twist cycle")
    h1, l1 = ax.get_legend_handles_labels()
    h2, l2 = ax2.get_legend_handles_labels()
    ax.legend(h1 + h2, l1 + l2, loc="upper right", fontsize=8)
    return _save(fig, path)


def _outline(ax, nozzle: geometry.Nozzle) -> None:
    prof = np.asarray(nozzle.profile())        # (r, y) in mm
    for sgn in (1, -1):
        ax.plot(sgn * prof[:, 0], prof[:, 1], color="0.35", lw=1.0)
    ax.plot([-nozzle.r_outlet, nozzle.r_outlet], [0, 0], color="0.7", lw=0.6, ls=":")


def snapshots(u, nozzle: geometry.Nozzle, path, times: Sequence[float] | None = None, end_res=None,
              n: int = 6) -> pathlib.Path:
    """The fiber at a few times in the nozzle: side view (x-y, the outline of the fluid domain
    in the plane z = 0) and top view (x-z, the twist chamber and spindle bore circles), with
    the free end's path in the top view."""
    traj = u.trajectory
    nf = len(traj)
    if times is None:
        frames = np.unique(np.linspace(0, nf - 1, n).round().astype(int))
    else:  # frames are evenly spaced in time
        t0, t1 = traj[0].time, traj[nf - 1].time
        frames = np.unique([int(np.clip(round((t - t0) / (t1 - t0) * (nf - 1)), 0, nf - 1)) for t in times])
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 6.2), gridspec_kw={"width_ratios": [1.25, 1]})
    _outline(a1, nozzle)
    cmap = plt.get_cmap("viridis")
    for j, f in enumerate(frames):
        ts = traj[f]
        p = u.atoms.positions.astype(float) * MM
        c = cmap(j / max(1, len(frames) - 1))
        a1.plot(p[:, 0], p[:, 1], "-", color=c, lw=1.3, label=f"{ts.time * MS:.2f} ms")
        a1.plot(p[-1, 0], p[-1, 1], "o", color=c, ms=3.5)
        a2.plot(p[:, 0], p[:, 2], "-", color=c, lw=1.3)
        a2.plot(p[-1, 0], p[-1, 2], "o", color=c, ms=3.5)
    a1.set_xlabel("x (mm)")
    a1.set_ylabel("y (mm), nozzle axis; yarn drawn to -y")
    a1.set_aspect("equal")
    a1.set_title("Side view (outline at z = 0)")
    a1.legend(fontsize=7, loc="lower right")
    ph = np.linspace(0, 2 * np.pi, 200)
    for rad, ls in ((nozzle.D / 2, "-"), (nozzle.r_outlet, ":"), (nozzle.bore_diameter / 2, "-"),
                    (nozzle.inlet_diameter / 2, "--")):
        a2.plot(rad * np.cos(ph), rad * np.sin(ph), color="0.4", lw=0.8, ls=ls)
    if end_res is not None:
        a2.plot(end_res.position[:, 0] * MM, end_res.position[:, 2] * MM, color="C3", lw=0.5, alpha=0.6,
                label="free end path")
        a2.legend(fontsize=7, loc="lower right")
    a2.set_xlabel("x (mm)")
    a2.set_ylabel("z (mm)")
    a2.set_aspect("equal")
    a2.set_title("Top view (chamber D, cone outlet, bore, inlet)")
    return _save(fig, path)


def conditions(results: Mapping[str, object], path) -> pathlib.Path:
    """z(t) of the free end for several nozzle conditions (seed Fig. 18, 20, 22)."""
    fig, ax = plt.subplots(figsize=(7.5, 3.8))
    for k, (name, res) in enumerate(results.items()):
        ax.plot(res.time * MS, res.z * MM, color=f"C{k}", lw=1.2, label=f"{name}: {res.n_cycles} cycles")
    ax.axhline(0.0, color="k", lw=0.6)
    ax.set_xlabel("t (ms)")
    ax.set_ylabel("z of the free end (mm)")
    ax.legend(fontsize=8)
    ax.set_title("Free end z(t) by nozzle condition")
    return _save(fig, path)


def ensemble_bands(ensembles: Mapping[str, Sequence[object]], path, quantiles: tuple[float, float] = (0.1, 0.9),
                   max_lines: int = 12) -> pathlib.Path:
    """z(t) of the free end per condition over its realisations (one panel per condition): the
    pointwise median (thick), the ``quantiles`` band (shaded) and the single realisations (thin),
    on the time grid of the first realisation (seed Fig. 18, 20, 22 with ensemble bands)."""
    names = list(ensembles)
    fig, axes = plt.subplots(len(names), 1, figsize=(7.5, 1.2 + 2.0 * len(names)), sharex=True, squeeze=False)
    for k, (name, ax) in enumerate(zip(names, axes[:, 0])):
        runs = list(ensembles[name])
        t = runs[0].time
        zz = np.array([np.interp(t, r.time, r.z, left=np.nan, right=np.nan) for r in runs]) * MM
        for z in zz[:max_lines]:
            ax.plot(t * MS, z, color=f"C{k}", lw=0.4, alpha=0.35)
        lo, hi = np.nanquantile(zz, quantiles, axis=0)
        ax.fill_between(t * MS, lo, hi, color=f"C{k}", alpha=0.25, lw=0,
                        label=f"{quantiles[0]:.0%}-{quantiles[1]:.0%} of {len(runs)}")
        ax.plot(t * MS, np.nanmedian(zz, axis=0), color=f"C{k}", lw=1.5, label="median")
        cyc = np.array([r.n_cycles for r in runs], float)
        ax.axhline(0.0, color="k", lw=0.6)
        ax.set_ylabel("z (mm)")
        ax.set_title(f"condition {name}: twist cycles {cyc.mean():.2f} +- {cyc.std(ddof=1) if len(cyc) > 1 else 0:.2f} "
                     f"(mean +- sd, {len(runs)} realisations)", fontsize=9)
        ax.legend(fontsize=7, loc="lower left", ncol=2)
    axes[-1, 0].set_xlabel("t (ms)")
    return _save(fig, path)


def ensemble_cycles(ensembles: Mapping[str, Sequence[object]], path, confidence: float = 0.95) -> pathlib.Path:
    """Wrap angle and z amplitude per twist cycle over the realisations of each condition (seed
    Fig. 19, 21, 23 with ensemble intervals): the mean of cycle k over the realisations that have
    a k-th cycle, with its ``confidence`` t interval; the count of realisations above each point."""
    from .stats import t_interval

    names = list(ensembles)
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 3.8))
    width = 0.8 / max(len(names), 1)
    for j, name in enumerate(names):
        for ax, key, scale in ((ax1, "wrap_angle", 1.0), (ax2, "amplitude", MM)):
            per = {}
            for r in ensembles[name]:
                for k, v in enumerate(np.asarray(r.cycles[key], float)[:r.n_cycles], start=1):
                    per.setdefault(k, []).append(v * scale)
            ks = sorted(per)
            if not ks:
                continue
            m = np.array([np.mean(per[k]) for k in ks])
            iv = np.array([t_interval(per[k], confidence) for k in ks], float)
            x = np.array(ks) - 0.4 + width * (j + 0.5)
            ax.errorbar(x, m, yerr=np.abs(iv.T - m), fmt="o", ms=3, color=f"C{j}", capsize=2,
                        label=name if ax is ax1 else None)
            if ax is ax1:
                for xi, mi, k in zip(x, m, ks):
                    ax.annotate(str(len(per[k])), (xi, mi), textcoords="offset points", xytext=(0, 6),
                                fontsize=5, ha="center", color=f"C{j}")
    ax1.set_ylabel("wrap angle (deg)")
    ax2.set_ylabel("z amplitude (mm)")
    for ax in (ax1, ax2):
        ax.set_xlabel("twist cycle")
    if ax1.get_legend_handles_labels()[0]:
        ax1.set_title(f"mean per cycle, {confidence:.0%} interval (n above)", fontsize=9)
        ax1.legend(fontsize=7, ncol=2)
    else:
        ax1.set_title("no complete twist cycle in any realisation", fontsize=9)
    return _save(fig, path)
