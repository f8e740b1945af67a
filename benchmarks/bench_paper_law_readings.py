"""Which reading of the seed's drag law (eq. 28-29) is right? (docs/fix_cfd_drag.md,
"Reading of eq. 28-29").

The extracted text of the seed prints, with theta the angle between the incoming flow and the rod,

    C_Dn = 0.9 Re_p 0.316 cos(theta) 1.355 + 0.078 sin(2 theta) 1.12          (eq. 28)
    C_Dt = 0.811 sin(theta) 1.395 + 10.593 Re_p 0.847 sin(theta) 0.895          (eq. 29)

with the superscripts (and their signs) lost. Re_p exponents are read negative (a drag coefficient
falls with Re_p; positive ones make C_D grow without bound) and the angular exponents positive
(negative ones make the force diverge in axial or cross flow). That leaves where the labels and
the angle belong:

    swapped  : theta from the rod axis, the sin(theta) law is C_Dn, the cos(theta) law C_Dt
               (what `drag paper` implements)
    printed  : theta from the rod axis, the labels as printed
    normal   : the labels as printed, theta measured from the rod normal (an angle of incidence)

Each is compared, with the other laws of fix cfd/drag (evaluated by the plug-in itself on a bead
of a straight fiber, L_f/D = 525 as the seed's fiber), against references for long circular
cylinders: cross flow, White's correlation C_D = 1 + 10 Re^-2/3 (1 <= Re <= 2e5; Viscous Fluid
Flow) and Lamb's Oseen solution 8 pi / (Re (1/2 - gamma - ln(Re/8))) (Re < 1); inclined cylinders
at Re >= 10, the independence (cross-flow) principle C_Dn = sin(theta) C_D,White(Re sin(theta))
(normal force from the normal velocity component alone); axial flow, the requirement that the
tangential (skin-friction) coefficient stay below the cross-flow one (slender-body theory: 1/2 of
it as Re_p -> 0).

    python benchmarks/bench_paper_law_readings.py
"""
from __future__ import annotations

import math
import pathlib
import sys
import tempfile

import numpy as np

from vortexfiber import fiber, field, run
from vortexfiber.materials import COTTON
from vortexfiber.reference.drag import READINGS, cylinder, independence, reading

RHO, MU, D, ROD = 1.2, 1.8e-5, COTTON.diameter, 1e-4
L_FIBER = 525 * D
LAWS = ("paper", "stokes", "stokes/rft", "cotton")


# ------------------------------------------------------------------ the plug-in's laws
class Probe:
    """A straight 4-rod fiber at rest in still gas; the beads are given -V_rel and run 0 gives the
    drag on the middle bead (carried length one rod), from which C_Dn, C_Dt are recovered."""

    def __init__(self, tmp: pathlib.Path):
        f = fiber.straight(4 * ROD, n_rods=4, start=(-2 * ROD, 0, 0), diameter=D)
        data = fiber.write_data(tmp / "f.data", f, box=(-1e-3, 1e-3, -1e-3, 1e-3, -1e-3, 1e-3))
        g = field.from_function(field.Uniform((0.0, 0.0, 0.0)), (-1e-3, 1e-3, -1e-3, 1e-3, -1e-3, 1e-3),
                                2.5e-4, RHO, MU)
        self.grid = g.write_vtk(tmp / "still.vtk")
        self.lmp = run.lammps_with_plugin()
        for c in ("units si", "atom_style bpm/sphere", "boundary f f f", "atom_modify map array",
                  f"read_data {data}", "bond_style zero", "bond_coeff *", "comm_modify cutoff 3e-4",
                  f"fix br all beadrod {COTTON.youngs:g} nu {COTTON.poisson:g} dtcheck auto", "timestep 1e-12"):
            self.lmp.command(c)
        self.law = None

    def cd(self, law: str, Re: float, theta: float) -> tuple[float, float]:
        if law != self.law:
            if self.law is not None:
                self.lmp.command("unfix d")
            self.lmp.command(f"fix d all cfd/drag {self.grid} drag {law} length {L_FIBER}")
            self.law = law
        V = Re * MU / (RHO * D)
        vrel = V * np.array([math.cos(theta), math.sin(theta), 0.0])
        self.lmp.command(f"velocity all set {-vrel[0]:.17g} {-vrel[1]:.17g} 0")
        self.lmp.command("run 0 post no")
        ids = np.asarray(self.lmp.numpy.extract_atom("id"))
        F = np.asarray(self.lmp.numpy.extract_atom("f"))[np.argsort(ids)][2]
        q = 0.5 * RHO * D * ROD * V
        cdn = F[1] / (q * vrel[1]) if abs(vrel[1]) > 1e-12 * V else math.nan
        cdt = F[0] / (q * vrel[0]) if abs(vrel[0]) > 1e-12 * V else math.nan
        return cdn, cdt

    def close(self):
        self.lmp.close()


def fmt(x: float, nd: int = 3) -> str:
    if x is None or not math.isfinite(x):
        return "-"
    return "0" if abs(x) < 1e-12 else f"{x:.{nd}g}"


def pct(a: float, b: float) -> str:
    return "-" if not (math.isfinite(a) and math.isfinite(b)) else f"{100 * (a / b - 1):+.0f} %"


def main() -> int:
    with tempfile.TemporaryDirectory() as tmpd:
        probe = Probe(pathlib.Path(tmpd))
        deg = math.radians
        print(__doc__.split("\n\n")[0])
        print()

        # 1. cross flow
        res = (0.1, 0.5, 1, 2, 5, 10, 20, 50, 100)
        print("### 1. Cross flow (theta = 90 deg): normal coefficient C_Dn against the infinite cylinder\n")
        print("| Re_p | " + " | ".join(f"`{r}`" for r in READINGS) + " | " +
              " | ".join(f"`{l}`" for l in LAWS[1:]) + " | cylinder (White / Oseen) | `swapped` vs cylinder | `paper` (plug-in) vs `swapped` |")
        print("|---:|" + "---:|" * (len(READINGS) + len(LAWS) - 1 + 3))
        for Re in res:
            rd = [reading(r, Re, deg(90))[0] for r in READINGS]
            pl = [probe.cd(l, Re, deg(90))[0] for l in LAWS]
            ref = cylinder(Re)
            print(f"| {Re:g} | " + " | ".join(fmt(x) for x in rd) + " | " + " | ".join(fmt(x) for x in pl[1:]) +
                  f" | {fmt(ref)} | {pct(rd[0], ref)} | {abs(pl[0] / rd[0] - 1):.1e} |")
        print()

        # 2. inclined
        print("### 2. Inclined flow: C_Dn (on |V| V_n) against the independence principle "
              "sin(theta) C_D,White(Re_p sin(theta))\n")
        thetas = (15, 30, 45, 60, 75, 90)
        for Re in (10, 20, 100):
            print(f"Re_p = {Re}\n")
            print("| theta (deg) | " + " | ".join(f"`{r}`" for r in READINGS) + " | `cotton` | independence | "
                  + " | ".join(f"`{r}` vs it" for r in READINGS) + " |")
            print("|---:|" + "---:|" * (2 * len(READINGS) + 2))
            for th in thetas:
                rd = [reading(r, Re, deg(th))[0] for r in READINGS]
                ct = probe.cd("cotton", Re, deg(th))[0]
                ref = independence(Re, deg(th))
                print(f"| {th} | " + " | ".join(fmt(x) for x in rd) + f" | {fmt(ct)} | {fmt(ref)} | " +
                      " | ".join(pct(x, ref) for x in rd) + " |")
            print()

        # 3. axial flow
        print("### 3. Axial flow (theta = 0): tangential coefficient C_Dt, and its ratio to the same law's "
              "cross-flow C_Dn (slender-body theory: 1/2 as Re_p -> 0; a slender body has less axial than "
              "normal drag)\n")
        print("| Re_p | " + " | ".join(f"`{r}` C_Dt | ratio" for r in READINGS) + " | " +
              " | ".join(f"`{l}` C_Dt | ratio" for l in LAWS[1:]) + " |")
        print("|---:|" + "---:|" * (2 * (len(READINGS) + len(LAWS) - 1)))
        for Re in (0.1, 1, 10, 20, 100):
            cells = []
            for r in READINGS:
                t0, n90 = reading(r, Re, 0.0)[1], reading(r, Re, deg(90))[0]
                cells += [fmt(t0), fmt(t0 / n90 if n90 > 0 else math.inf)]
            for l in LAWS[1:]:
                t0, n90 = probe.cd(l, Re, 0.0)[1], probe.cd(l, Re, deg(90))[0]
                cells += [fmt(t0), fmt(t0 / n90)]
            print(f"| {Re:g} | " + " | ".join(cells) + " |")
        print()

        # 4. one-line verdicts
        print("### 4. Checks\n")
        for r in READINGS:
            n90 = [reading(r, Re, deg(90))[0] for Re in (1, 10, 100)]
            t0 = [reading(r, Re, 0.0)[1] for Re in (1, 10, 100)]
            err = [n / cylinder(Re) - 1 for n, Re in zip(n90, (1, 10, 100))]
            ratio = [t / n if n > 0 else math.inf for t, n in zip(t0, n90)]
            print(f"- `{r}`: cross-flow C_Dn at Re_p = 1, 10, 100 is "
                  + ", ".join(f"{100 * e:+.0f} %" for e in err)
                  + " from the cylinder; axial C_Dt / cross-flow C_Dn = " + ", ".join(fmt(x) for x in ratio))
        probe.close()
    return 0


if __name__ == "__main__":
    sys.exit(main())
