#!/usr/bin/env python3
"""Writes our case for one of the peers' settled beds: the peers' common.liggghts (Hertz normal
force, Mindlin tangential history, mu 0.5, e 0.5 with LIGGGHTS' Tsuji damping, dt 2.7 us, skin
0.2 mm, floor and lid walls, gravity), reading the bed with source.lammps_data.
Usage: peer_case.py BED.data CASE.json"""
import json, sys
data, out = sys.argv[1], sys.argv[2]
box = {}
for line in open(data):
    p = line.split()
    if len(p) == 4 and p[2].endswith("lo"):
        box[p[2][0]] = (float(p[0]), float(p[1]))
    if line.startswith("Atoms"):
        break
case = {
    "description": "peer benchmark bed " + data,
    "run": {"duration": 1e-6, "dem": {"time_step": 2.7e-6, "skin": 2e-4}, "output": {"progress": "none"}},
    "domain": {"lower": [box["x"][0], box["y"][0], box["z"][0]], "upper": [box["x"][1], box["y"][1], box["z"][1]],
               "periodic": [True, True, False]},
    "materials": {"glass": {"density": 2500, "youngs_modulus": 1e8, "poisson_ratio": 0.23, "friction": 0.5,
                            "restitution": 0.5}},
    "walls": [{"point": [0, 0, box["z"][0]], "normal": [0, 0, 1], "material": "glass"},
              {"point": [0, 0, box["z"][1]], "normal": [0, 0, -1], "material": "glass"}],
    "sources": [{"type": "lammps_data", "file": data, "material": "glass"}],
    "contact": {"type": "hertz_mindlin", "damping": "tsuji"},
}
json.dump(case, open(out, "w"), indent=1)
