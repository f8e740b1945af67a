"""Speed and accuracy of the drag-law knob of fix cfd/drag (docs/performance.md, "Drag laws").

Four tables (the cost scenes all live in this one process; the cantilever runs are ``lmp``
subprocesses, ``--np`` at a time, started after the timing):

1. cost: ns per bead-step of the seed's fiber (10.5 mm x 20 um cotton, 0.1 mm rods, 106 beads,
   ``fix beadrod 8e9 nu 0.0``, ``fix nve/bpm/sphere``, a time step below the beadrod stable
   limit) in a Burgers vortex written with ``vortexfiber.field``, for every drag law x torque
   option, as the median of alternating runs, with the ratio to a peer scene without fix cfd/drag;
2. total drag on the straight fiber in cross flow at Re_p = 0.01, 1, 20, per law, against a
   reference law (``stokes`` at low Re_p, ``paper`` at the seed's Re_p ~ 20) and against
   infinite-cylinder data; then the torque options against the Stokes rotlet;
3. the Lawryshyn cantilever (benchmarks/cantilever_channel.py) at 50 rods, per law and torque.

    python benchmarks/bench_drag_laws.py [--steps 1000] [--repeats 25] [--np 2]
"""
from __future__ import annotations

import argparse
import math
import pathlib
import statistics
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor

import numpy as np

from vortexfiber import fiber, field, run, styles
from vortexfiber.materials import COTTON

LAWS = tuple(styles()["drag"])  # every registered law (docs/extending.md)
TORQUES = tuple(styles()["torque"])
E, D, RHO_F, ROD, L_FIBER = COTTON.youngs, COTTON.diameter, COTTON.density, 1e-4, 10.5e-3
RHO, MU = field.AIR_DENSITY, field.AIR_VISCOSITY
EULER_GAMMA = 0.5772156649015329
SPIN = 1.0e3  # rad/s, bead spin of the torque table

# the cost scene: a Burgers vortex about the y axis (u_theta up to ~5 m/s at r ~ 1 mm, so Re_p
# spans ~0.5-7 along the fiber) with radial inflow, which keeps the fiber inside the grid
VORTEX = field.BurgersVortex(circulation=0.05, core_radius=1e-3, strain=200.0, axial_velocity=0.0)
VORTEX_BOX = (-6.5e-3, 6.5e-3, -1e-3, 1e-3, -6.5e-3, 6.5e-3)


def _commands(lmp, cmds) -> None:
    for c in cmds:
        lmp.command(c)


def fiber_scene(data: pathlib.Path, dt: float | None, beadrod: str = "", log: str | None = None):
    """A LAMMPS instance holding the fiber of ``data`` with fix beadrod and the integrator."""
    lmp = run.lammps_with_plugin(log=log)
    _commands(lmp, ["units si", "atom_style bpm/sphere", "boundary f f f", "atom_modify map array",
                    "comm_modify cutoff 3e-4 vel yes", "special_bonds lj 0 1 1 coul 1 1 1",
                    f"read_data {data}", "bond_style zero", "bond_coeff *",
                    f"fix br all beadrod {E} nu 0.0 {beadrod}", "fix nve all nve/bpm/sphere"])
    if dt is not None:
        lmp.command(f"timestep {dt}")
    return lmp


def stable_step(data: pathlib.Path, tmp: pathlib.Path) -> float:
    """The step fix beadrod accepts for the fiber (f_br[5], set at setup)."""
    lmp = fiber_scene(data, 1e-12, log=str(tmp / "probe.log"))
    try:
        lmp.command("run 0")
        return float(lmp.extract_fix("br", 0, 1, 4))
    finally:
        lmp.close()


# ------------------------------------------------------------------ 1. cost
def cost_table(tmp: pathlib.Path, steps: int, repeats: int) -> tuple[list[dict], dict]:
    grid = field.from_function(VORTEX, VORTEX_BOX, 2.5e-4, RHO, MU).write_vtk(tmp / "vortex.vtk")
    f = fiber.straight(L_FIBER, rod_length=ROD, start=(-0.5 * L_FIBER, 0.2e-3, 0.3e-3), diameter=D, density=RHO_F)
    data = fiber.write_data(tmp / "fiber.data", f, box=VORTEX_BOX)
    nbeads = len(f.points)
    limit = stable_step(data, tmp)
    dt = 0.8 * limit
    configs = [("none", "-")] + [(law, tq) for law in LAWS for tq in TORQUES]
    scenes = {}
    for law, tq in configs:
        lmp = fiber_scene(data, dt)
        if law != "none":
            lmp.command(f"fix drag all cfd/drag {grid} drag {law} torque {tq}")
        lmp.command("thermo 0")
        lmp.command(f"run {steps}")  # warm-up: set-up, caches, the fiber starts moving
        scenes[(law, tq)] = lmp
    times: dict[tuple[str, str], list[float]] = {c: [] for c in configs}
    for rep in range(repeats):
        order = configs[rep % len(configs):] + configs[:rep % len(configs)]  # rotate the order
        for c in order:
            lmp = scenes[c]
            t0 = time.process_time()  # CPU time: the machine may be shared, wall time is not ours
            lmp.command(f"run {steps} pre no post no")
            times[c].append(time.process_time() - t0)
    rows = []
    peer = times[("none", "-")]
    base = statistics.median(peer) / (steps * nbeads) * 1e9
    for c in configs:
        lmp = scenes[c]
        ns = statistics.median(times[c]) / (steps * nbeads) * 1e9
        # the ratio pairs each run with the peer's run of the same round (slow phases of a shared
        # machine then cancel), the median over the rounds
        ratio = statistics.median(t / p for t, p in zip(times[c], peer))
        q1, _, q3 = statistics.quantiles(times[c], n=4)
        x = np.array(lmp.numpy.extract_atom("x"), copy=True)
        v = np.array(lmp.numpy.extract_atom("v"), copy=True)
        re_max = lmp.extract_fix("drag", 0, 1, 6) if c[0] != "none" else float("nan")
        rows.append({"law": c[0], "torque": c[1], "ns": ns, "ratio": ratio, "extra": (ratio - 1.0) * base,
                     "iqr": (q3 - q1) / statistics.median(times[c]), "re_max": re_max,
                     "finite": bool(np.isfinite(x).all() and np.isfinite(v).all()),
                     "vmax": float(np.linalg.norm(v, axis=1).max())})
        lmp.close()
    info = {"nbeads": nbeads, "dt": dt, "limit": limit, "steps": steps, "repeats": repeats,
            "time": (steps + steps * repeats) * dt}
    return rows, info


# ------------------------------------------------------------------ 2. cross flow
def cylinder_cd(re: float) -> tuple[float, str]:
    """Drag coefficient per unit length of an infinite circular cylinder in cross flow:
    Lamb's Oseen solution C_D = 8 pi / (Re (1/2 - gamma - ln(Re/8))) for Re <= 0.1, White's
    correlation C_D = 1 + 10 Re^(-2/3) for 1 <= Re <= 2e5."""
    if re <= 0.1:
        return 8 * math.pi / (re * (0.5 - EULER_GAMMA - math.log(re / 8))), "Lamb (Oseen)"
    if re >= 1.0:
        return 1.0 + 10.0 * re ** (-2.0 / 3.0), "White 1 + 10 Re^-2/3"
    raise ValueError("no cylinder reference between Re = 0.1 and 1")


def cross_flow_tables(tmp: pathlib.Path, reynolds=(0.01, 1.0, 20.0)) -> tuple[dict, dict]:
    """Total drag (N) on the straight 10.5 mm fiber crossing still gas: V_rel = U z,
    perpendicular to the fiber (x), Re_p = rho D U / mu; and the total torque on its beads
    spinning at 1000 rad/s about y (W = Omega_f - omega = -1000 y) at the same Re_p."""
    still = field.from_function(field.Uniform((0.0, 0.0, 0.0)), (-6e-3, 6e-3, -1e-3, 1e-3, -1e-3, 1e-3), 5e-4,
                                RHO, MU).write_vtk(tmp / "still.vtk")
    f = fiber.straight(L_FIBER, rod_length=ROD, start=(-0.5 * L_FIBER, 0, 0), diameter=D, density=RHO_F)
    data = fiber.write_data(tmp / "cross.data", f, box=(-6e-3, 6e-3, -1e-3, 1e-3, -1e-3, 1e-3))
    lmp = fiber_scene(data, 1e-9)
    drag: dict[tuple[str, float], float] = {}
    torque: dict[tuple[str, float], float] = {}
    cases = [(law, "no") for law in LAWS] + [("stokes", "stokes"), ("stokes", "lukerchenko")]
    for law, tq in cases:
        lmp.command(f"fix drag all cfd/drag {still} drag {law} torque {tq}")
        for re_p in reynolds:
            u = re_p * MU / (RHO * D)
            lmp.command(f"velocity all set 0 0 {-u:.17g}")  # the gas is still, the fiber moves
            lmp.command(f"set group all omega 0 {SPIN} 0")
            lmp.command("run 0 post no")
            re_seen = lmp.extract_fix("drag", 0, 1, 6)
            if abs(re_seen / re_p - 1) > 1e-9:
                raise RuntimeError(f"Re_p {re_seen} seen by the fix, {re_p} wanted")
            if tq == "no":
                drag[(law, re_p)] = lmp.extract_fix("drag", 0, 1, 2)
            else:
                torque[(tq, re_p)] = -lmp.extract_fix("drag", 0, 1, 4)
        lmp.command("unfix drag")
    lmp.close()
    return drag, torque


# ------------------------------------------------------------------ 3. Lawryshyn cantilever
def cantilever_table(tmp: pathlib.Path, nprocs: int) -> tuple[list[tuple[str, str, float]], float]:
    sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
    import cantilever_channel as cc

    cases = [(law, "no") for law in LAWS] + [("stokes", "stokes"), ("stokes", "lukerchenko")]

    def one(case):
        law, tq = case
        work = tmp / f"cantilever-{law.replace('/', '-')}-{tq}"
        work.mkdir()
        # the script's ${drag} is substituted into the fix line before it is parsed, so the torque
        # keyword travels with the law
        r = cc.deflection(50, work, drag=law if tq == "no" else f"{law} torque {tq}")
        return law, tq, r["deflection"]

    with ThreadPoolExecutor(max_workers=max(1, nprocs)) as pool:
        out = list(pool.map(one, cases))
    return out, cc.analytic_deflection()


# ------------------------------------------------------------------ output
def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=1000, help="steps per timed run")
    ap.add_argument("--repeats", type=int, default=25, help="timed runs per scene (median)")
    ap.add_argument("--np", type=int, default=2, help="cantilever runs at a time (after the timing)")
    a = ap.parse_args(argv)
    t_start = time.perf_counter()
    with tempfile.TemporaryDirectory() as tmpdir:
        tmp = pathlib.Path(tmpdir)
        rows, info = cost_table(tmp, a.steps, a.repeats)
        drag, torque = cross_flow_tables(tmp)
        cant, w = cantilever_table(tmp, a.np)

    print(f"### Cost: {info['nbeads']}-bead fiber in a Burgers vortex\n")
    print(f"dt = {info['dt']:.3g} s (0.8 x the step fix beadrod accepts, f_br[5] = {info['limit']:.3g} s), "
          f"{info['steps']} steps x {info['repeats']} runs per scene, alternating (median of the CPU "
          f"times); {info['time'] * 1e3:.2f} ms simulated per scene. The peer has no fix cfd/drag; the "
          f"ratio is the median of the per-round ratios to it, and the drag fix's share is "
          f"(ratio - 1) x the peer's cost.\n")
    print("| drag | torque | ns per bead-step | ratio to no drag | drag fix, ns per bead-step | IQR of runs | max Re_p |")
    print("|---|---|---:|---:|---:|---:|---:|")
    for r in rows:
        re_s = "-" if r["law"] == "none" else f"{r['re_max']:.2f}"
        name = "(none: no fix cfd/drag)" if r["law"] == "none" else f"`{r['law']}`"
        tq = "-" if r["law"] == "none" else f"`{r['torque']}`"
        extra = "-" if r["law"] == "none" else f"{r['extra']:.1f}"
        flag = "" if r["finite"] else " (NaN!)"
        print(f"| {name} | {tq} | {r['ns']:.1f}{flag} | {r['ratio']:.2f} | {extra} | {100 * r['iqr']:.0f} % | {re_s} |")

    res = sorted({k[1] for k in drag})
    ref = {x: ("stokes" if x <= 1.0 else "paper") for x in res}
    q = {x: 0.5 * RHO * (x * MU / (RHO * D)) ** 2 * D * L_FIBER for x in res}  # F = C_D q
    cyl = {x: cylinder_cd(x) for x in res}
    print("\n### Total drag on the straight fiber in cross flow (10.5 mm, 105 rods, L/D = 525)\n")
    print("C_D = F / (rho U^2 D L / 2) of the whole fiber; deviation of F from the reference law "
          "(`stokes` at Re_p <= 1, `paper` at Re_p = 20) and from an infinite cylinder: "
          + ", ".join(f"Re_p = {x:g}: {cyl[x][0]:.3g} ({cyl[x][1]})" for x in res) + ".\n")
    print("| drag | " + " | ".join(f"Re_p = {x:g}: C_D | vs `{ref[x]}` | vs cylinder" for x in res) + " |")
    print("|---|" + "---:|" * (3 * len(res)))
    for law in LAWS:
        cells = []
        for x in res:
            cd = drag[(law, x)] / q[x]
            cells += [f"{cd:.3g}", f"{100 * (drag[(law, x)] / drag[(ref[x], x)] - 1):+.1f} %",
                      f"{100 * (cd / cyl[x][0] - 1):+.0f} %"]
        print(f"| `{law}` | " + " | ".join(cells) + " |")

    nb = int(round(L_FIBER / ROD)) + 1
    rotlet = nb * math.pi * MU * D**3 * SPIN
    print(f"\n### Torque on the beads spinning at {SPIN:g} rad/s while the fiber crosses still gas at Re_p\n")
    print("Deviation from the Stokes rotlet pi mu D^3 W per bead (exact for a sphere as Re -> 0).\n")
    print("| torque | " + " | ".join(f"Re_p = {x:g}" for x in res) + " |")
    print("|---|" + "---:|" * len(res))
    print("| `no` | " + " | ".join("-100 %" for _ in res) + " |")
    for tq in ("stokes", "lukerchenko"):
        print(f"| `{tq}` | " + " | ".join(f"{round(100 * (torque[(tq, x)] / rotlet - 1), 2) + 0.0:+.2f} %" for x in res)
              + " |")

    print(f"\n### Lawryshyn cantilever, 50 rods (benchmarks/cantilever_channel.py), analytic {w * 1e6:.2f} um\n")
    print("| drag | torque | deflection (um) | error |")
    print("|---|---|---:|---:|")
    for law, tq, d in cant:
        print(f"| `{law}` | `{tq}` | {d * 1e6:.3f} | {100 * (d - w) / w:+.2f} % |")
    print(f"\n(benchmark wall time {time.perf_counter() - t_start:.0f} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
