"""Writes the OpenFOAM case of a nozzle's steady flow (docs/cfd.md).

Background ``blockMesh`` box -> ``surfaceFeatureExtract`` -> ``snappyHexMesh`` from the nozzle's
fluid surface split into its named parts (housing, spindle, inlet, jet_inlet, vortex_outlet,
yarn_outlet), refined at the jet orifices, the guide needle, the spindle tip face and the bore
entrance -> ``topoSet`` monitor zones -> ``simpleFoam`` (steady incompressible RANS,
realizable k-epsilon as in the seed, SIMPLEC) with monitors: the characteristic speed over the
1 mm above the spindle inlet face, the patch fluxes (mass balance), probes on the axis.

Everything is in metres here (the geometry module works in mm).
"""
from __future__ import annotations

import json
import math
import pathlib
from dataclasses import asdict, dataclass

import numpy as np

from .. import geometry
from ..field.analytic import AIR_DENSITY, AIR_VISCOSITY
from ..stl import write_stl

MM = 1e-3
PARTS = ("housing", "spindle", "inlet", "jet_inlet", "vortex_outlet", "yarn_outlet")
OPEN = ("inlet", "vortex_outlet", "yarn_outlet")
SECTIONS_MM = (0.5, -0.5, -1.5, -2.5, -3.5)   # cross-sections of the mesh study (seed Fig. 10)
WALLS = ("housing", "spindle")
# the wall law for nut: "standard" switches from the laminar to the log law at y+ = 11 (valid for
# y+ > 30 or y+ ~ 1); "spalding" is one law through the sublayer, the buffer and the log layer
WALL_FUNCTIONS = {"standard": "nutkWallFunction", "spalding": "nutUSpaldingWallFunction"}

# background cell size (mm) per mesh level; the refinement levels on top are the same for all
# of them, so the cell size halves at each of them everywhere (a consistent mesh family, seed
# Fig. 10); "extrafine" exists to check the fine mesh (docs/cfd.md, mesh study)
MESH_LEVELS = {"coarse": 0.6, "medium": 0.4, "fine": 0.3, "extrafine": 0.25}
# iterations (SIMPLE from rest) and the averaging window at the end of them: on the medium and fine
# meshes the swirl oscillates with a period of 200-300 iterations, so the mean spans about two
AVERAGE_LAST = {"coarse": 200, "medium": 500, "fine": 500, "extrafine": 400}
ITERATIONS = {"coarse": 500, "medium": 1500, "fine": 1200, "extrafine": 800}

# jet inflow speed (m/s, normal to the jet entry disks) giving the seed's characteristic 90 m/s
# within 1 mm above the spindle inlet face for condition B, on the exported mean field of the
# medium mesh (calibrated, docs/cfd.md)
DEFAULT_JET_SPEED = 720.0


class CFDError(RuntimeError):
    """A CFD stage failed; the message names the stage and quotes the log's last lines."""


def header(cls: str, obj: str) -> str:
    return (f"FoamFile {{ version 2.0; format ascii; class {cls}; object {obj}; }}\n"
            f"// written by vortexfiber.cfd\n")


def _vec(p) -> str:
    return "(" + " ".join(f"{float(v):.9g}" for v in p) + ")"


@dataclass
class CaseSettings:
    """What the case writer needs beyond the nozzle."""

    mesh: str = "medium"
    jet_speed: float = DEFAULT_JET_SPEED    # m/s into the jet orifices
    iterations: int | None = None            # default ITERATIONS[mesh]
    average_last: int | None = None          # default AVERAGE_LAST[mesh], at most half the iterations
    nprocs: int = 2
    nu: float = AIR_VISCOSITY / AIR_DENSITY  # kinematic viscosity of air (m^2/s)
    intensity: float = 0.05                  # jet turbulence intensity
    mixing_length: float = 2.8e-5            # jet mixing length (0.07 x jet diameter)
    relax_p: float = 0.3
    relax_u: float = 0.7
    simplec: bool = False                    # SIMPLEC (consistent yes) instead of SIMPLE
    jet_exit_level: int = 3                  # refinement level of the jets' exits (3: as the jets)
    wall_band_level: int = 3                 # level of a band along the chamber and cone walls (0: none)
    window: int = 1                          # averaging window: the n-th of a case continued (pipeline.new_window)
    wall_function: str = "standard"          # nut at the walls: a key of WALL_FUNCTIONS

    def __post_init__(self) -> None:
        if self.mesh not in MESH_LEVELS:
            raise ValueError(f"unknown mesh level {self.mesh!r}: choose one of {', '.join(MESH_LEVELS)}")
        if not self.jet_speed > 0:
            raise ValueError(f"jet_speed must be > 0 m/s, got {self.jet_speed}")
        if self.iterations is None:
            self.iterations = ITERATIONS[self.mesh]
        if self.average_last is None:
            self.average_last = min(AVERAGE_LAST[self.mesh], self.iterations // 2)
        if self.iterations < 20 or not 0 < self.average_last < self.iterations:
            raise ValueError(f"need iterations >= 20 and 0 < average_last < iterations, got "
                             f"{self.iterations}, {self.average_last}")
        if self.nprocs < 1:
            raise ValueError(f"nprocs must be >= 1, got {self.nprocs}")
        if self.jet_exit_level not in (3, 4, 5):
            raise ValueError(f"jet_exit_level must be 3 (the jets' own level), 4 or 5, got {self.jet_exit_level}")
        if self.wall_band_level not in (0, 3, 4):
            raise ValueError(f"wall_band_level must be 0 (no band), 3 or 4, got {self.wall_band_level}")
        if self.wall_function not in WALL_FUNCTIONS:
            raise ValueError(f"unknown wall_function {self.wall_function!r}: choose one of {', '.join(WALL_FUNCTIONS)}")
        if self.window < 1:
            raise ValueError(f"window must be >= 1, got {self.window}")


# ------------------------------------------------------------------------------ surface
def open_edges(tris: np.ndarray) -> int:
    """Edges of a triangle surface not shared by exactly two triangles (0 for a closed surface)."""
    v = np.asarray(tris, float).reshape(-1, 3)      # shared vertices have identical coordinates
    _, ids = np.unique(v, axis=0, return_inverse=True)
    f = ids.reshape(-1, 3)
    e = np.sort(np.concatenate([f[:, [0, 1]], f[:, [1, 2]], f[:, [2, 0]]]), axis=1)
    _, cnt = np.unique(e, axis=0, return_counts=True)
    return int(np.sum(cnt != 2))


def write_surface(parts: dict[str, np.ndarray], path: pathlib.Path) -> dict[str, int]:
    """ASCII STL in metres, one ``solid <part>`` per patch, normals out of the fluid (as
    snappyHexMesh wants them). Refuses a surface that does not close."""
    missing = [p for p in PARTS if p not in parts or len(parts[p]) == 0]
    if missing:
        raise CFDError(f"nozzle surface: no triangles for the patches {', '.join(missing)}")
    allt = np.concatenate([parts[p] for p in PARTS])
    n_open = open_edges(allt)
    if n_open:
        raise CFDError(f"nozzle surface: the walls do not close ({n_open} edges not shared by exactly two "
                       f"triangles); snappyHexMesh needs a closed fluid surface")
    lines = []
    for name in PARTS:
        t = np.asarray(parts[name], float)[:, ::-1] * MM       # flip: normals out of the fluid
        nv = np.cross(t[:, 1] - t[:, 0], t[:, 2] - t[:, 0])
        nv /= np.linalg.norm(nv, axis=1, keepdims=True) + 1e-300
        lines.append(f"solid {name}")
        for tri, nn in zip(t, nv):
            lines.append(f" facet normal {nn[0]:.6e} {nn[1]:.6e} {nn[2]:.6e}\n  outer loop")
            lines += [f"   vertex {p[0]:.10e} {p[1]:.10e} {p[2]:.10e}" for p in tri]
            lines.append("  endloop\n endfacet")
        lines.append(f"endsolid {name}")
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text("\n".join(lines) + "\n")
    return {p: int(len(parts[p])) for p in PARTS}


# ------------------------------------------------------------------------------ dictionaries
def block_mesh(nozzle: geometry.Nozzle, h_mm: float) -> str:
    """Background box around the fluid with cubic cells of h_mm, its origin shifted by a fraction
    of a cell so no cell face lies on a flat patch of the surface."""
    r = max(nozzle.r_outlet, nozzle.D / 2) + h_mm
    lo = np.array([-r, nozzle.y_yarn - h_mm, -r]) - 0.37 * h_mm
    hi = np.array([r, nozzle.y_inlet + h_mm, r])
    n = np.ceil((hi - lo) / h_mm).astype(int)
    hi = lo + n * h_mm
    x0, y0, z0 = lo
    x1, y1, z1 = hi
    verts = [(x0, y0, z0), (x1, y0, z0), (x1, y1, z0), (x0, y1, z0), (x0, y0, z1), (x1, y0, z1), (x1, y1, z1),
             (x0, y1, z1)]
    return (header("dictionary", "blockMeshDict") + "scale 0.001;\n"
            + "vertices (" + " ".join(_vec(v) for v in verts) + ");\n"
            + f"blocks ( hex (0 1 2 3 4 5 6 7) ({n[0]} {n[1]} {n[2]}) simpleGrading (1 1 1) );\nedges ();\n"
            + "boundary ( background { type patch; faces ( (0 3 2 1) (4 5 6 7) (0 4 7 3) (1 2 6 5) (0 1 5 4) "
              "(3 7 6 2) ); } );\n")


def refinement_regions(nozzle: geometry.Nozzle, jet_exit_level: int = 3
                       ) -> dict[str, tuple[np.ndarray, np.ndarray, float, int]]:
    """Cylinders (point1, point2, radius in m, level): chamber with the whole conical cavity down to
    the vortex tube outlet (the wall jet down the cone, mesh study sections y = -1.5 ... -3.5 mm),
    fiber channel and bore at level 2; the spindle tip, the guide needle and each jet orifice at
    level 3; with jet_exit_level > 3, each jet's last 0.6 mm and its first 0.6 mm in the chamber
    at that level (where the jets' sheet leaves the orifice, docs/cfd.md)."""
    nz = nozzle
    y = lambda v: np.array([0.0, v, 0.0]) * MM  # noqa: E731
    reg = {
        "chamber": (y(nz.y_cone1 - 0.3), y(nz.chamber_top + 0.1), (nz.r_outlet + 0.1) * MM, 2),
        "channel": (y(nz.chamber_top - 0.1), y(nz.y_inlet + 0.1), (nz.inlet_diameter / 2 + 0.1) * MM, 2),
        "bore": (y(nz.y_yarn - 0.05), y(-nz.H + 0.15), (nz.bore_diameter / 2 + 0.1) * MM, 2),
        "tip": (y(-nz.H - 0.3), y(-nz.H + 0.5), (nz.tip_diameter / 2 + 0.25) * MM, 3),
    }
    y_tip = nz.chamber_top - nz.needle_protrusion
    xn = nz.inlet_diameter / 2
    reg["needle"] = (np.array([xn, y_tip - 0.15, 0.0]) * MM, np.array([xn, y_tip + 2.6, 0.0]) * MM,
                     (nz.needle_diameter / 2 + 0.15) * MM, 3)
    for k, (entry, d) in enumerate(nz.jets()):
        reg[f"jet{k}"] = ((entry - 0.1 * d) * MM, (entry + (nz.jet_length + 0.6) * d) * MM,
                          (nz.jet_diameter / 2 + 0.1) * MM, 3)
        if jet_exit_level > 3:
            reg[f"jetexit{k}"] = ((entry + (nz.jet_length - 0.6) * d) * MM, (entry + (nz.jet_length + 0.6) * d) * MM,
                                  (nz.jet_diameter / 2 + 0.05) * MM, jet_exit_level)
    return reg


WALL_BAND_MM = 0.15   # thickness of the wall band (4 cells at level 3 on the fine mesh)


def wall_band(nozzle: geometry.Nozzle, housing: np.ndarray) -> np.ndarray:
    """The housing triangles (mm) of the twist chamber's wall, from its roof down to the cone,
    and of the cone's wall: where the jets' sheet and the wall jet down the cone run (docs/cfd.md).
    A triangle belongs if all its corners lie on that part of the axisymmetric outline."""
    nz = nozzle
    t = np.asarray(housing, float)
    y = t[..., 1]
    r = np.hypot(t[..., 0], t[..., 2])
    tol = 0.01   # mm; a corner on a jet's rim lies on a facet of the 72-gon, up to 0.003 mm inside it
    slope = (nz.r_outlet - nz.D / 2) / (nz.y_cone0 - nz.y_cone1)
    r_wall = np.where(y >= nz.y_cone0, nz.D / 2, nz.D / 2 + (nz.y_cone0 - y) * slope)
    on = (np.abs(r - r_wall) < tol) & (y <= nz.chamber_top + tol) & (y >= nz.y_cone1 - tol)
    return t[on.all(axis=1)]


def location_in_mesh(nozzle: geometry.Nozzle) -> np.ndarray:
    """A point inside the twist chamber, clear of the jets, the needle and the spindle (m)."""
    a = math.radians(29.1)
    r = 0.6 * nozzle.D / 2
    return np.array([r * math.cos(a), -0.3 * nozzle.H + 0.0107, r * math.sin(a)]) * MM


def snappy(nozzle: geometry.Nozzle, jet_exit_level: int = 3, wall_band_level: int = 0) -> str:
    reg = refinement_regions(nozzle, jet_exit_level)
    geo = "\n".join(f"    {k} {{ type searchableCylinder; point1 {_vec(p1)}; point2 {_vec(p2)}; radius {r:.6g}; }}"
                    for k, (p1, p2, r, _) in reg.items())
    regions = "\n".join(f"        {k} {{ mode inside; levels ((1e15 {lev})); }}" for k, (_, _, _, lev) in reg.items())
    if wall_band_level:
        geo += "\n    wallband.stl { type triSurfaceMesh; name wallband; }"
        regions += (f"\n        wallband {{ mode distance; levels (({WALL_BAND_MM * MM:.6g} {wall_band_level})); }}")
    parts = "\n".join(f"            {p} {{ name {p}; }}" for p in PARTS)
    return header("dictionary", "snappyHexMeshDict") + f"""castellatedMesh true;
snap true;
addLayers false;
geometry
{{
    fluid.stl
    {{
        type triSurfaceMesh;
        name fluid;
        regions
        {{
{parts}
        }}
    }}
{geo}
}}
castellatedMeshControls
{{
    maxLocalCells 4000000;
    maxGlobalCells 8000000;
    minRefinementCells 0;
    maxLoadUnbalance 0.10;
    nCellsBetweenLevels 3;
    features ( {{ file "fluid.eMesh"; level 2; }} );
    refinementSurfaces
    {{
        fluid
        {{
            level (1 1);
            patchInfo {{ type wall; inGroups (walls); }}
            regions
            {{
                inlet         {{ level (2 2); patchInfo {{ type patch; }} }}
                jet_inlet     {{ level (3 3); patchInfo {{ type patch; }} }}
                vortex_outlet {{ level (1 1); patchInfo {{ type patch; }} }}
                yarn_outlet   {{ level (2 2); patchInfo {{ type patch; }} }}
            }}
        }}
    }}
    resolveFeatureAngle 30;
    refinementRegions
    {{
{regions}
    }}
    locationInMesh {_vec(location_in_mesh(nozzle))};
    allowFreeStandingZoneFaces true;
}}
snapControls
{{
    nSmoothPatch 3; tolerance 2.0; nSolveIter 100; nRelaxIter 5; nFeatureSnapIter 10;
    implicitFeatureSnap false; explicitFeatureSnap true; multiRegionFeatureSnap true;
}}
addLayersControls
{{
    relativeSizes true; layers {{}}; expansionRatio 1.2; finalLayerThickness 0.5; minThickness 0.1;
    nGrow 0; featureAngle 60; nRelaxIter 3; nSmoothSurfaceNormals 1; nSmoothNormals 3; nSmoothThickness 10;
    maxFaceThicknessRatio 0.5; maxThicknessToMedialRatio 0.3; minMedialAxisAngle 90; nBufferCellsNoExtrude 0;
    nLayerIter 50;
}}
meshQualityControls
{{
    #includeEtc "caseDicts/mesh/generation/meshQualityDict.cfg"
    minVol 1e-25;          // the default 1e-13 m^3 rejects nearly every cell of a mm-size nozzle
    minTetQuality 1e-30;
    maxBoundarySkewness 4;   // as checkMesh judges it (the default 20 lets snapping leave faces checkMesh fails)
}}
mergeTolerance 1e-6;
"""


FEATURES = header("dictionary", "surfaceFeatureExtractDict") + """fluid.stl
{
    extractionMethod extractFromSurface;
    extractFromSurfaceCoeffs { includedAngle 150; }
    subsetFeatures { nonManifoldEdges no; openEdges yes; }
    writeObj no;
}
"""


def decompose(n: int) -> str:
    return header("dictionary", "decomposeParDict") + (
        f"numberOfSubdomains {n};\n"
        "method hierarchical;   // scotch and metis are stubs in Debian's OpenFOAM 1912\n"
        f"coeffs {{ n ({n} 1 1); order xyz; delta 0.001; }}\n")


def tip_zone(nozzle: geometry.Nozzle) -> tuple[float, float, float]:
    """(y_lo, y_hi, radius) in m of the characteristic-speed zone: the 1 mm above the spindle
    inlet face, across the chamber."""
    return (-nozzle.H * MM, (-nozzle.H + 1.0) * MM, nozzle.D / 2 * MM)


def topo_set(nozzle: geometry.Nozzle) -> str:
    y0, y1, r = tip_zone(nozzle)
    return header("dictionary", "topoSetDict") + f"""actions
(
    {{ name tipZone; type cellZoneSet; action new; source cylinderToCell;
      sourceInfo {{ p1 (0 {y0:.9g} 0); p2 (0 {y1:.9g} 0); radius {r:.9g}; }} }}
    {{ name tipPlane; type faceZoneSet; action new; source searchableSurfaceToFaceZone;
      sourceInfo {{ surface searchablePlane; planeType pointAndNormal;
                   pointAndNormalDict {{ point (0 {0.5 * (y0 + y1):.9g} 0); normal (0 1 0); }} }} }}
);
"""


def axis_probes(nozzle: geometry.Nozzle) -> list[float]:
    """y (m) of the axis probes: in the bore, just above the spindle inlet face, in the chamber,
    in the fiber channel."""
    H = nozzle.H
    ys = [nozzle.y_bottom, -H - 0.45, -H + 0.1, -H + 0.25, -H + 0.55, 0.0, 0.5, 2.0, nozzle.y_inlet - 0.5]
    return [v * MM for v in ys]


def section_monitor_name(y_mm: float) -> str:
    return f"section_y{y_mm:+.1f}"


def monitors(nozzle: geometry.Nozzle, average_from: int, window: int = 1) -> str:
    """The function objects: characteristic speed, patch fluxes, jet pressure, axis probes, the
    area average of |U| on each cross-section of the mesh study (a cutting plane 0.1 um above y,
    each cut cell's own value) and the field average from ``average_from`` (``fieldAverage<window>``:
    a new window starts without the state of the one before)."""
    probes = " ".join(f"(0 {y:.9g} 0)" for y in axis_probes(nozzle))
    fluxes = "\n".join(f"flux_{p} {{ $flux_jet_inlet; name {p}; }}" for p in OPEN)
    sections = "\n".join(
        f"{section_monitor_name(y)} {{ type surfaceFieldValue; libs (\"libfieldFunctionObjects.so\"); "
        f"regionType sampledSurface; name {section_monitor_name(y)}; sampledSurfaceDict {{ type cuttingPlane; "
        f"planeType pointAndNormal; pointAndNormalDict {{ point (0 {y * MM + 1e-7:.9g} 0); normal (0 1 0); }} "
        f"interpolate false; }} operation areaAverage; fields (mag(U)); writeFields false; writeControl timeStep; "
        f"writeInterval 1; log true; }}" for y in SECTIONS_MM)
    return f"""// function objects (included from controlDict)
magU {{ type mag; libs ("libfieldFunctionObjects.so"); field U; executeControl timeStep; writeControl writeTime; }}
tipZoneSpeed
{{
    type volFieldValue; libs ("libfieldFunctionObjects.so");
    regionType cellZone; name tipZone; operation volAverage; fields (mag(U) U);
    writeFields false; writeControl timeStep; writeInterval 1; log true;
}}
magUf {{ type surfaceInterpolate; libs ("libfieldFunctionObjects.so"); fields ((mag(U) magUf)); executeControl timeStep; writeControl none; }}
tipPlaneSpeed
{{
    type surfaceFieldValue; libs ("libfieldFunctionObjects.so");
    regionType faceZone; name tipPlane; operation areaAverage; fields (magUf);
    writeFields false; writeControl timeStep; writeInterval 1; log true;
}}
flux_jet_inlet {{ type surfaceFieldValue; libs ("libfieldFunctionObjects.so"); regionType patch; name jet_inlet; operation sum; fields (phi); writeFields false; writeControl timeStep; writeInterval 1; log true; }}
{fluxes}
pJet {{ type surfaceFieldValue; libs ("libfieldFunctionObjects.so"); regionType patch; name jet_inlet; operation areaAverage; fields (p); writeFields false; writeControl timeStep; writeInterval 10; log true; }}
axisProbes
{{
    type probes; libs ("libsampling.so"); writeControl timeStep; writeInterval 10;
    fields (U p);
    probeLocations ( {probes} );
}}
{sections}
yPlus {{ type yPlus; libs ("libfieldFunctionObjects.so"); writeControl writeTime; log false; }}
fieldAverage{window}
{{
    type fieldAverage; libs ("libfieldFunctionObjects.so"); timeStart {average_from}; restartOnRestart false;
    writeControl writeTime;
    fields ( U {{ mean on; prime2Mean off; base time; }} k {{ mean on; prime2Mean off; base time; }}
             epsilon {{ mean on; prime2Mean off; base time; }} );
}}
"""


def control(s: CaseSettings) -> str:
    return header("dictionary", "controlDict") + f"""application simpleFoam;
startFrom latestTime; startTime 0; stopAt endTime; endTime {s.iterations}; deltaT 1;
writeControl timeStep; writeInterval 50; purgeWrite 2; writeFormat binary; writePrecision 8;
writeCompression off; timeFormat general; timePrecision 6; runTimeModifiable true;
functions
{{
    #include "monitors"
}}
"""


SCHEMES = header("dictionary", "fvSchemes") + """ddtSchemes { default steadyState; }
gradSchemes { default Gauss linear; grad(U) cellLimited Gauss linear 1; }
divSchemes
{
    default none;
    div(phi,U) bounded Gauss linearUpwind grad(U);
    div(phi,k) bounded Gauss upwind;
    div(phi,epsilon) bounded Gauss upwind;
    div((nuEff*dev2(T(grad(U))))) Gauss linear;
}
laplacianSchemes { default Gauss linear limited corrected 0.5; }
interpolationSchemes { default linear; }
snGradSchemes { default limited corrected 0.5; }
wallDist { method meshWave; }
"""


def solution(s: CaseSettings) -> str:
    return header("dictionary", "fvSolution") + f"""solvers
{{
    p {{ solver GAMG; smoother GaussSeidel; tolerance 1e-7; relTol 0.01; }}   // 0.05 left the fine mesh 1.1 % out of mass balance
    "(U|k|epsilon)" {{ solver smoothSolver; smoother symGaussSeidel; tolerance 1e-8; relTol 0.1; }}
}}
SIMPLE
{{
    nNonOrthogonalCorrectors 0;
    consistent {'yes' if s.simplec else 'no'};   // yes: SIMPLEC (the seed's); no: SIMPLE with the relaxation below
    // residuals plateau near 1e-2 (the swirl is unsteady); convergence is judged on the monitors,
    // so residualControl is kept out of reach (a loose one stops the run in its first iterations)
    residualControl {{ p 1e-9; U 1e-9; "(k|epsilon)" 1e-9; }}
}}
relaxationFactors
{{
    fields {{ p {s.relax_p}; }}
    equations {{ U {s.relax_u}; "(k|epsilon)" 0.7; }}
}}
"""


def initial_fields(s: CaseSettings) -> dict[str, str]:
    op = "|".join(OPEN)
    wl = "|".join(WALLS)
    k0 = 1.5 * (s.intensity * s.jet_speed) ** 2
    eps0 = 0.09 ** 0.75 * k0 ** 1.5 / s.mixing_length
    return {
        "U": header("volVectorField", "U") + f"""dimensions [0 1 -1 0 0 0 0];
internalField uniform (0 0 0);
boundaryField
{{
    jet_inlet {{ type surfaceNormalFixedValue; refValue uniform {-s.jet_speed:.6g}; }}   // into the orifices
    "({op})" {{ type pressureInletOutletVelocity; value uniform (0 0 0); }}
    "({wl})" {{ type noSlip; }}
}}
""",
        "p": header("volScalarField", "p") + f"""dimensions [0 2 -2 0 0 0 0];   // p/rho
internalField uniform 0;
boundaryField
{{
    jet_inlet {{ type zeroGradient; }}
    "({op})" {{ type totalPressure; p0 uniform 0; value uniform 0; }}   // ambient
    "({wl})" {{ type zeroGradient; }}
}}
""",
        "k": header("volScalarField", "k") + f"""dimensions [0 2 -2 0 0 0 0];
internalField uniform 1;
boundaryField
{{
    jet_inlet {{ type turbulentIntensityKineticEnergyInlet; intensity {s.intensity}; value uniform {k0:.6g}; }}
    "({op})" {{ type inletOutlet; inletValue uniform 1e-3; value uniform 1; }}
    "({wl})" {{ type kqRWallFunction; value uniform 1; }}
}}
""",
        "epsilon": header("volScalarField", "epsilon") + f"""dimensions [0 2 -3 0 0 0 0];
internalField uniform 1e5;
boundaryField
{{
    jet_inlet {{ type turbulentMixingLengthDissipationRateInlet; mixingLength {s.mixing_length:.6g}; value uniform {eps0:.6g}; }}
    "({op})" {{ type inletOutlet; inletValue uniform 1; value uniform 1e5; }}
    "({wl})" {{ type epsilonWallFunction; value uniform 1e5; }}
}}
""",
        "nut": header("volScalarField", "nut") + f"""dimensions [0 2 -1 0 0 0 0];
internalField uniform 0;
boundaryField
{{
    "(jet_inlet|{op})" {{ type calculated; value uniform 0; }}
    "({wl})" {{ type {WALL_FUNCTIONS[s.wall_function]}; value uniform 0; }}
}}
""",
    }


def write_case(nozzle: geometry.Nozzle, folder: str | pathlib.Path, settings: CaseSettings | None = None,
               condition: str | None = None) -> pathlib.Path:
    """Write the whole case into ``folder`` (created); returns it. The nozzle is validated and
    its fluid surface checked to be closed first."""
    s = settings or CaseSettings()
    nozzle.validate()
    case = pathlib.Path(folder)
    for sub in ("system", "constant/triSurface", "0.orig"):
        (case / sub).mkdir(parents=True, exist_ok=True)
    parts = nozzle.surfaces()
    counts = write_surface(parts, case / "constant" / "triSurface" / "fluid.stl")
    if s.wall_band_level:
        band = wall_band(nozzle, parts["housing"])
        if len(band) == 0:
            raise CFDError("wall band: no housing triangles on the twist chamber's or the cone's wall")
        write_stl(case / "constant" / "triSurface" / "wallband.stl", band * MM, binary=False, name="wallband")
    h = MESH_LEVELS[s.mesh]
    sysd = case / "system"
    (sysd / "blockMeshDict").write_text(block_mesh(nozzle, h))
    (sysd / "surfaceFeatureExtractDict").write_text(FEATURES)
    (sysd / "snappyHexMeshDict").write_text(snappy(nozzle, s.jet_exit_level, s.wall_band_level))
    (sysd / "decomposeParDict").write_text(decompose(s.nprocs))
    (sysd / "topoSetDict").write_text(topo_set(nozzle))
    (sysd / "monitors").write_text(monitors(nozzle, s.iterations - s.average_last, s.window))
    (sysd / "controlDict").write_text(control(s))
    (sysd / "fvSchemes").write_text(SCHEMES)
    (sysd / "fvSolution").write_text(solution(s))
    const = case / "constant"
    (const / "transportProperties").write_text(header("dictionary", "transportProperties")
                                               + f"transportModel Newtonian;\nnu {s.nu:.6g};\n")
    (const / "turbulenceProperties").write_text(header("dictionary", "turbulenceProperties")
                                                + "simulationType RAS;\nRAS { RASModel realizableKE; turbulence on; "
                                                  "printCoeffs on; }\n")
    for name, text in initial_fields(s).items():
        (case / "0.orig" / name).write_text(text)
    meta = {"condition": condition, "nozzle": asdict(nozzle), "settings": asdict(s), "triangles": counts,
            "background_cell_mm": h, "tip_zone_m": tip_zone(nozzle), "axis_probes_y_m": axis_probes(nozzle)}
    (case / "vortexfiber-case.json").write_text(json.dumps(meta, indent=1) + "\n")
    return case
