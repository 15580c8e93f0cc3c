#!/usr/bin/env python3
"""Reads quicksand's VTK output with VTK's own XML reader (python3-vtk9) and checks it against the
particle_trace CSV of the same run: same particles, positions, velocities and radii; contact lines
whose ends are touching particles; collections that list every snapshot; and the fluid grid
(StructuredGrid) against the fluid_profiles CSV of a fluid run.
Usage: vtk_output_test.py QUICKSAND_CLI WORK_DIR"""
import csv
import json
import math
import os
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

import vtk


def values(array):
    """The tuples of a vtkDataArray, as lists (no numpy needed)."""
    n = array.GetNumberOfComponents()
    return [list(array.GetTuple(i)) if n > 1 else array.GetTuple(i)[0] for i in range(array.GetNumberOfTuples())]

cli, work = sys.argv[1], sys.argv[2]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
case = {
    "run": {"duration": 5e-5, "dem": {"time_step": 1e-5}, "output": {"every": 1e-5, "progress": "none"}},
    "domain": {"lower": [0, 0, 0], "upper": [0.002997, 0.002997, 0.01], "periodic": [True, True, False]},
    "materials": {"glass": {"density": 2500, "youngs_modulus": 1e8, "poisson_ratio": 0.23}},
    "walls": [{"point": [0, 0, 0], "normal": [0, 0, 1], "material": "glass"}],
    # 3 x 3 x 3 spheres of 1 mm, slightly overlapping (spacing 0.999 mm): contacts everywhere,
    # across the periodic faces too.
    "sources": [{"type": "list", "particles": [
        {"position": [0.0005 + 0.000999 * i, 0.0005 + 0.000999 * j, 0.0004995 + 0.000999 * k],
         "diameter": 0.001, "material": "glass"} for k in range(3) for j in range(3) for i in range(3)]}],
    "contact": {"type": "hertz_mindlin"},
    "probes": [{"type": "particle_trace"}],
    "writers": [{"type": "vtk"}],
}
with open(os.path.join(work, "case.json"), "w") as f:
    json.dump(case, f)
subprocess.run([cli, "run", "case.json"], cwd=work, check=True)
out = os.path.join(work, "case_output")

failures = []


def check(condition, what):
    if not condition:
        failures.append(what)


def read(path):
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    check(reader.GetErrorCode() == 0, f"VTK could not read {path}")
    return reader.GetOutput()


# The collections list every snapshot (t = 0 and 5 steps), and each file reads.
for name in ("particles.pvd", "contacts.pvd"):
    entries = ET.parse(os.path.join(out, name)).getroot().find("Collection").findall("DataSet")
    check(len(entries) == 6, f"{name} lists {len(entries)} snapshots, expected 6")
    for e in entries:
        check(os.path.exists(os.path.join(out, e.get("file"))), f"{name} names a missing {e.get('file')}")

rows = list(csv.DictReader(open(os.path.join(out, "trace.csv"))))
last_time = rows[-1]["time_s"]
last = {int(r["tag"]): r for r in rows if r["time_s"] == last_time}

particles = read(os.path.join(out, "vtk", "particles_000005.vtp"))
check(particles.GetNumberOfPoints() == 27, f"{particles.GetNumberOfPoints()} points, expected 27")
check(particles.GetNumberOfVerts() == 27, "every particle is a vertex cell")
points = values(particles.GetPoints().GetData())
data = particles.GetPointData()
tags = values(data.GetArray("tag"))
radius = values(data.GetArray("radius"))
velocity = values(data.GetArray("velocity"))
coordination = [int(c) for c in values(data.GetArray("coordination"))]
for k, tag in enumerate(tags):
    r = last[int(tag)]
    for c, axis in enumerate("xyz"):
        check(abs(points[k][c] - float(r[f"{axis}_m"])) <= 1e-15, f"tag {tag}: position {axis} differs from the trace")
        check(abs(velocity[k][c] - float(r[f"v{axis}_m_s"])) <= 1e-12, f"tag {tag}: velocity {axis} differs")
    check(radius[k] == 0.0005, f"tag {tag}: radius {radius[k]}")
# Periodic in x and y with 3 per row: every sphere touches 4 in its layer, and 1 or 2 vertically.
expected = sorted([5] * 18 + [6] * 9)
check(sorted(coordination) == expected, f"coordination {sorted(coordination)}")

contacts = read(os.path.join(out, "vtk", "contacts_000005.vtp"))
normal = values(contacts.GetCellData().GetArray("normal_force"))
check(contacts.GetNumberOfLines() == sum(expected) // 2, f"{contacts.GetNumberOfLines()} contact lines, expected {sum(expected) // 2}")
check(all(f > 0 for f in normal), "every contact line carries a normal force")
ends = values(contacts.GetPoints().GetData())
for line in range(contacts.GetNumberOfLines()):
    a, b = ends[2 * line], ends[2 * line + 1]
    length = math.dist(a, b)
    check(length < 0.001, f"contact {line} joins centres {length} m apart: not touching")

# The fluid grid: a frozen lattice of 1 mm spheres, 4 x 4 x 10 cells of 1 mm, the base pressure
# ramped. The StructuredGrid's cells and pressures are those of the fluid_profiles CSV.
fluid_case = {
    "run": {"duration": 3e-5, "dem": {"time_step": 1e-5}, "fluid": {"time_step": 1e-5, "adaptive": False},
            "gravity": [0, 0, 0], "output": {"every": 1e-5, "progress": "none"}},
    "domain": {"lower": [0, 0, 0], "upper": [0.004, 0.004, 0.01], "periodic": [True, True, False]},
    "materials": {"glass": {"density": 2500, "youngs_modulus": 1e8, "poisson_ratio": 0.23}},
    "sources": [{"type": "lattice", "material": "glass", "diameter": 0.001, "counts": [4, 4, 10], "frozen": True}],
    "grid": {"cell_size": 0.001, "bottom": {"z": 0}, "top": {"z": 0.01}},
    "fluid": {"type": "darcy_compressible", "compressibility": 1e-5, "base_pressure": {"type": "ramp", "rate": 1e7}},
    "coupling": {"type": "centroid"},
    "writers": [{"type": "vtk", "contacts": False}, {"type": "fluid_profiles"}],
}
with open(os.path.join(work, "fluid.json"), "w") as f:
    json.dump(fluid_case, f)
subprocess.run([cli, "run", "fluid.json"], cwd=work, check=True)
fluid_out = os.path.join(work, "fluid_output")
entries = ET.parse(os.path.join(fluid_out, "fluid.pvd")).getroot().find("Collection").findall("DataSet")
check(len(entries) == 4, f"fluid.pvd lists {len(entries)} snapshots, expected 4")
reader = vtk.vtkXMLStructuredGridReader()
reader.SetFileName(os.path.join(fluid_out, "vtk", "fluid_000003.vts"))
reader.Update()
check(reader.GetErrorCode() == 0, "VTK could not read the fluid grid")
grid = reader.GetOutput()
check(list(grid.GetDimensions()) == [5, 5, 11], f"fluid grid dimensions {grid.GetDimensions()}, expected 5 5 11 points")
bounds = grid.GetBounds()
check(abs(bounds[4]) < 1e-15 and abs(bounds[5] - 0.01) < 1e-15, f"fluid grid z bounds {bounds[4:]}")
pressure = values(grid.GetCellData().GetArray("pressure"))
porosity = values(grid.GetCellData().GetArray("porosity"))
check(all(abs(n - (1 - math.pi / 6)) < 1e-12 for n in porosity), "one sphere per cell: porosity 1 - pi/6")
profile = [r for r in csv.DictReader(open(os.path.join(fluid_out, "fluid_profiles.csv"))) if abs(float(r["time_s"]) - 3e-5) < 1e-12]
check(len(profile) == 10, f"{len(profile)} profile layers at the last sample, expected 10")
for r in profile:
    layer = int(r["layer"])
    cells = pressure[16 * layer:16 * (layer + 1)]
    check(abs(sum(cells) / 16 - float(r["pressure_Pa"])) <= 1e-8 * (1 + abs(float(r["pressure_Pa"]))),  # 9 digits in the CSV
          f"layer {layer}: VTK pressure differs from the profile")
check(max(pressure) > 0, "the ramped base pressure has entered the grid")

if failures:
    print("FAIL:\n  " + "\n  ".join(failures[:20]))
    sys.exit(1)
print(f"PASS: VTK read {particles.GetNumberOfPoints()} particles and {contacts.GetNumberOfLines()} contacts, equal to the trace, "
      f"and a {grid.GetNumberOfCells()}-cell fluid grid equal to the profiles")
