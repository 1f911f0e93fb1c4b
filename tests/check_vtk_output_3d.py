#!/usr/bin/env python3
"""Runs a 3D slab or a whole mill with VTK output on and reads every file back with VTK's XML
readers: each balls_*.vtp holds one point per sphere, in 3D (z across the slab, in
[0, thickness); along a whole mill, in [0, length]), with radius, velocity and angular
velocity of three components, and moving along the axis as well; each liner_*.vtp the
outline extruded across the slab or along the mill as one quad per piece, and for a whole
mill its two end walls, one polygon of the shell's radius at each end; the .pvd series list
every frame at its time."""
import json
import pathlib
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

try:
    import vtk  # Debian: python3-vtk9 (scripts/install-deps.sh python3-vtk9, as test.sh does)
except ImportError:
    sys.exit("FAIL: the Python module vtk is missing; install python3-vtk9")

millsim, scene, out = sys.argv[1], sys.argv[2], pathlib.Path(sys.argv[3])
shutil.rmtree(out, ignore_errors=True)
every = 0.25
subprocess.run([millsim, "run", scene, "--output", str(out), "--set", f"output.vtk_every={every}"],
               check=True, stdout=subprocess.DEVNULL)
summary = json.loads((out / "summary.json").read_text())
balls, simulated = summary["balls"], summary["simulated_s"]
mill = summary["model"] == "mill_3d"
thickness = summary["mill_length_m"] if mill else summary["slab_thickness_m"]  # along z
frames = int(simulated / every + 1e-9) + 1
failures = []


def check(ok, what):
    if not ok:
        failures.append(what)


def read(name):
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(str(out / "vtk" / name))
    reader.Update()
    return reader.GetOutput()


for name in ("balls", "liner"):
    sets = ET.parse(out / "vtk" / f"{name}.pvd").getroot().findall("./Collection/DataSet")
    check(len(sets) == frames, f"{name}.pvd lists {len(sets)} frames, expected {frames}")
    for k, d in enumerate(sets):
        check(abs(float(d.get("timestep")) - k * every) < 1e-3, f"{name} frame {k} time")
        data = read(d.get("file"))
        bounds = data.GetBounds()
        if name == "balls":
            check(data.GetNumberOfPoints() == balls, f"{d.get('file')}: {data.GetNumberOfPoints()} points")
            check(data.GetNumberOfVerts() == balls, f"{d.get('file')}: verts")
            check(bounds[4] >= 0.0 and (bounds[5] <= thickness if mill else bounds[5] < thickness),
                  f"{d.get('file')}: z in {bounds[4:]}")
            pd = data.GetPointData()
            for array, comps in (("radius", 1), ("velocity", 3), ("angular_velocity", 3)):
                a = pd.GetArray(array)
                check(a is not None and a.GetNumberOfComponents() == comps
                      and a.GetNumberOfTuples() == balls, f"{d.get('file')}: {array}")
            r = pd.GetArray("radius").GetRange()
            check(abs(r[0] - 0.00635) < 1e-9 and abs(r[1] - 0.00635) < 1e-9, "radius range")
            if k == len(sets) - 1:  # turning: the spheres move along the axis and spin about x
                check(max(abs(v) for v in pd.GetArray("velocity").GetRange(2)) > 1e-3, "no axial velocity")
                check(max(abs(v) for v in pd.GetArray("angular_velocity").GetRange(0)) > 1e-2, "no spin about x")
        else:
            polys = data.GetNumberOfPolys()
            band = polys - 2 if mill else polys  # quads; then a whole mill's two end walls
            n = data.GetNumberOfPoints()
            check(band > 16 and (n > 2 * band if mill else n == 2 * band),
                  f"{d.get('file')}: {n} points, {polys} polygons")
            for cell in range(polys):
                ring = [data.GetPoint(data.GetCell(cell).GetPointId(j))
                        for j in range(data.GetCell(cell).GetNumberOfPoints())]
                if cell < band:
                    check(len(ring) == 4 and {p[2] for p in ring} == {0.0, thickness},
                          f"{d.get('file')}: quad {cell} does not span z")
                else:  # an end wall: a disc of the shell's radius at its end
                    check(len(ring) > 32 and {p[2] for p in ring} == {(cell - band) * thickness}
                          and all(abs((p[0] ** 2 + p[1] ** 2) ** 0.5 - 0.127) < 1e-8 for p in ring),
                          f"{d.get('file')}: end wall {cell - band}")
            check(abs(bounds[1] - 0.127) < 2e-3, f"liner extends to {bounds[1]} m, shell 0.127 m")
            check(bounds[4] == 0.0 and abs(bounds[5] - thickness) < 1e-12, f"liner z in {bounds[4:]}")
            check(data.GetCellData().GetArray("surface") is not None, "liner surface")

if failures:
    sys.exit("FAIL: " + "; ".join(failures))
print(f"ok: {frames} frames of {balls} spheres and the extruded liner{' and end walls' if mill else ''} "
      f"read with VTK {vtk.vtkVersion.GetVTKVersion()}")
