#!/usr/bin/env python3
"""The vtk writer's per-particle and force-chain fields on a configuration computed by hand,
read with VTK's own XML reader (python3-vtk9): docs/plugins/writer/vtk.md, "Tests".
Three 1 mm spheres in a row along x, overlapping by 10 um and 40 um, at rest, and a fourth far
away spinning at w = (30, 0, 40) rad/s; no gravity, 10 steps of 1 us, snapshots at 0 and 10 us.
Usage: vtk_fields_test.py QUICKSAND_CLI WORK_DIR"""
import json
import math
import os
import shutil
import subprocess
import sys

import vtk

cli, work = sys.argv[1], sys.argv[2]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
d1, d2 = 1e-5, 4e-5  # overlaps, m
x0 = 0.002
xs = [x0, x0 + 0.001 - d1, x0 + 0.002 - d1 - d2]
particles = [{"position": [x, 0.005, 0.005], "diameter": 0.001, "material": "glass"} for x in xs]
particles.append({"position": [0.008, 0.005, 0.005], "diameter": 0.001, "material": "glass",
                  "angular_velocity": [30.0, 0.0, 40.0]})
case = {
    "run": {"duration": 1e-5, "gravity": [0, 0, 0], "dem": {"time_step": 1e-6},
            "output": {"every": 1e-5, "progress": "none"}},
    "domain": {"lower": [0, 0, 0], "upper": [0.01, 0.01, 0.01]},
    "materials": {"glass": {"density": 2500, "youngs_modulus": 1e8, "poisson_ratio": 0.23}},
    "sources": [{"type": "list", "particles": particles}],
    "contact": {"type": "hertz_mindlin"},
    "writers": [{"type": "vtk"}],
}
with open(os.path.join(work, "case.json"), "w") as f:
    json.dump(case, f)
subprocess.run([cli, "run", "case.json"], cwd=work, check=True)
out = os.path.join(work, "case_output", "vtk")
failures = []


def check(condition, what):
    if not condition:
        failures.append(what)


def read(name):
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(os.path.join(out, name))
    reader.Update()
    check(reader.GetErrorCode() == 0, f"VTK could not read {name}")
    return reader.GetOutput()


def array(data, name):
    a = data.GetArray(name)
    check(a is not None, f"no array {name}")
    return [a.GetTuple1(i) for i in range(a.GetNumberOfTuples())] if a is not None else []


# Force chains at t = 0: the forces of the initial configuration, at rest (no damping, no
# tangential spring yet): Hertz F_n = (4/3) E* sqrt(R*) delta^(3/2), so F_1 / F_2 =
# (d1 / d2)^(3/2) = 1/8, the mean is (F_1 + F_2) / 2 and the ratios are 2/9 and 16/9, whatever
# E*. Their log10 follow. Tolerance 1e-12: a few floating-point operations on each side.
contacts = read("contacts_000000.vtp")
cells = contacts.GetCellData()
normal = array(cells, "normal_force")
ratio = array(cells, "normal_force_ratio")
log10 = array(cells, "log10_normal_force_ratio")
check(len(normal) == 2, f"{len(normal)} contact lines, expected 2")
if len(normal) == 2:
    order = sorted(range(2), key=lambda k: normal[k])
    for k, expected in zip(order, (2 / 9, 16 / 9)):
        check(abs(ratio[k] - expected) < 1e-12, f"normal_force_ratio {ratio[k]}, expected {expected}")
        check(abs(log10[k] - math.log10(expected)) < 1e-12, f"log10 ratio {log10[k]}, expected {math.log10(expected)}")
    check(abs(normal[order[0]] / normal[order[1]] - 1 / 8) < 1e-12, "F_1 / F_2 is not (1/4)^(3/2)")

# Particles at t = 10 us: the spinner's accumulated rotation is |w| t = 50 x 1e-5 = 5e-4 rad
# both as the integral of |w| dt (rotation) and as |integral of w dt| (rotation_angle): nothing
# touches it, so w stays constant (relative 1e-12: ten additions). The row does not rotate
# (central forces only). Coordination 1, 2, 1 along the row and 0 for the spinner.
snap = read("particles_000001.vtp")
data = snap.GetPointData()
tags = array(data, "tag")
rotation = array(data, "rotation")
angle = array(data, "rotation_angle")
coordination = array(data, "coordination")
by_tag = {int(t): k for k, t in enumerate(tags)}
spin = by_tag.get(3)
if spin is None:
    failures.append("no particle with tag 3")
else:
    for name, v in (("rotation", rotation[spin]), ("rotation_angle", angle[spin])):
        check(abs(v - 5e-4) < 5e-16, f"{name} of the spinner is {v}, expected 5e-4")
    for t in range(3):
        check(angle[by_tag[t]] < 1e-15, f"particle {t} rotated by {angle[by_tag[t]]}")
    check([int(coordination[by_tag[t]]) for t in range(4)] == [1, 2, 1, 0],
          f"coordination {[coordination[by_tag[t]] for t in range(4)]}, expected [1, 2, 1, 0]")

if failures:
    print("\n".join(failures))
    sys.exit(1)
print("vtk fields: all checks passed")
