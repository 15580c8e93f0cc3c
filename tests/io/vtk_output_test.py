#!/usr/bin/env python3
"""Reads quicksand's VTK output with VTK's own XML reader (python3-vtk9) and checks it against the
particle_trace CSV of the same run: same particles, positions, velocities and radii; contact lines
whose ends are touching particles; collections that list every snapshot.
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

if failures:
    print("FAIL:\n  " + "\n  ".join(failures[:20]))
    sys.exit(1)
print(f"PASS: VTK read {particles.GetNumberOfPoints()} particles and {contacts.GetNumberOfLines()} contacts, equal to the trace")
