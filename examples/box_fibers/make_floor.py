"""Write floor.stl: a 3.6 mm square plate at z = -0.8 mm (metres, normal +z, 32 triangles).
Run: python make_floor.py (writes floor.stl next to this script)."""
import pathlib

from vortexfiber.geometry import plate
from vortexfiber.stl import write_stl

if __name__ == "__main__":
    write_stl(pathlib.Path(__file__).with_name("floor.stl"), plate(half=1.8e-3, n=4, z=-0.8e-3), name="floor")
