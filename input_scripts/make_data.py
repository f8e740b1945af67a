"""Regenerate the data files of input_scripts/ (python input_scripts/make_data.py)."""
import pathlib

import numpy as np

from vortexfiber import fiber

HERE = pathlib.Path(__file__).resolve().parent / "data"


def crimped_fiber() -> fiber.Fiber:
    """A 0.6 mm helically crimped fiber of 12 rods, with small random velocities and spins."""
    f = fiber.crimped(0.6e-3, amplitude=40e-6, wavelength=0.5e-3, n_rods=12, helix=True)
    f = f.translated([-0.3e-3, 0.0, 0.0])  # crosses x = 0, the sub-domain boundary on 2 ranks
    rng = np.random.default_rng(11)
    f.velocity = rng.normal(scale=0.05, size=f.points.shape)
    f.omega = rng.normal(scale=2000.0, size=f.points.shape)
    return f


def two_fibers() -> list[fiber.Fiber]:
    """Two crossed 0.4 mm fibers of 20 rods of one bead diameter, 80 um apart in z, closing at
    20 m/s (input_scripts/in.two_fibers)."""
    length, n = 0.4e-3, 20
    upper = fiber.straight(length, n_rods=n, start=(-length / 2, 0.0, 40e-6), direction=(1, 0, 0))
    lower = fiber.straight(length, n_rods=n, start=(0.0, -length / 2 + 1e-5, -40e-6), direction=(0, 1, 0))
    upper.velocity = np.array([0.0, 0.0, -10.0])
    lower.velocity = np.array([0.0, 0.0, 10.0])
    return [upper, lower]


def cantilever_twist() -> fiber.Fiber:
    """The 1 mm cantilever of 50 rods with the twist rate of input_scripts/in.cantilever_vibration's
    torsion mode, omega_x = 100 sin(pi x / 2L) 1/s on beads 3.. (beads 1 and 2 clamped, at rest): for
    LIGGGHTS, whose set command has no omega (input_scripts/liggghts/in.cantilever_vibration)."""
    f = fiber.cantilever(1e-3, 50)
    w = np.zeros_like(f.points)
    w[2:, 0] = 100.0 * np.sin(0.5 * np.pi * f.points[2:, 0] / 1e-3)
    f.omega = w
    return f


def main() -> None:
    """Each data file twice: for atom_style bpm/sphere (NAME.data) and, for LAMMPS builds without
    the BPM package (Debian's LAMMPS 20220106), for hybrid bond sphere (NAME.hybrid.data)."""
    HERE.mkdir(exist_ok=True)
    box = 1e-3
    cube = (-box, box, -box, box, -box, box)
    files = [("crimped_fiber", crimped_fiber(), cube),
             ("cantilever_50", fiber.cantilever(1e-3, 50), (-1e-4, 1.2e-3, -1.2e-3, 1.2e-3, -1e-4, 1e-4)),
             ("two_fibers", two_fibers(), cube)]
    for name, fibers, b in files:
        fiber.write_data(HERE / f"{name}.data", fibers, box=b)
        fiber.write_data(HERE / f"{name}.hybrid.data", fibers, box=b, atom_style="hybrid bond sphere")
    fiber.write_data(HERE / "cantilever_50_twist.hybrid.data", cantilever_twist(), box=files[1][2],
                     atom_style="hybrid bond sphere")


if __name__ == "__main__":
    main()
