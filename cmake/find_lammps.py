"""Print the LAMMPS include dir, the MPI include dir, the LAMMPS version string and its number
(yyyymmdd) (;-separated)
for CMake, located from the installed `lammps` and `mpich` Python packages (without importing
lammps, which needs libmpi at import)."""
import datetime
import importlib.util
import pathlib
import sys
from importlib import metadata

spec = importlib.util.find_spec("lammps")
if spec is None or spec.origin is None:
    sys.exit("the Python package 'lammps' is not installed (pip install 'lammps[mpi]')")
pkg = pathlib.Path(spec.origin).parent
inc = pkg / "include" / "lammps"
if not (inc / "fix.h").is_file():
    sys.exit(f"LAMMPS headers not found under {inc}")
mpi_inc = None
try:
    for f in metadata.files("mpich") or []:
        if str(f).endswith("include/mpi.h"):
            mpi_inc = pathlib.Path(f.locate()).resolve().parent
            break
except metadata.PackageNotFoundError:
    pass
if mpi_inc is None:
    sys.exit("mpi.h not found: install 'lammps[mpi]' (brings MPICH from PyPI)")
# LAMMPS compares the plug-in's version string to its own ("22 Jul 2025")
text = (pkg / "__init__.py").read_text()
num = next(l.split("=")[1].strip() for l in text.splitlines() if l.startswith("__version__"))
d = datetime.datetime.strptime(num, "%Y%m%d")
print(f"{inc};{mpi_inc};{d.day} {d.strftime('%b %Y')};{d.strftime('%Y%m%d')}", end="")
