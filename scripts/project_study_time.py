#!/usr/bin/env python3
"""Projected wall time of the full-size study (docs/studies/full) on C cores of one machine.

The model (docs/benchmarks.md, "Projection"):
- each case's simulated time: the calibrations' durations as the full study sets them; each
  pressurization case's from the reduced study's run of the same case (REDUCED: its output
  folder): 0.02 s hold + 50 x its ramp to the slip onset (the full study ramps 50 times more
  slowly) + its time from the onset to the end (the slip);
- its cost on one thread: the measured full-size segment (hours per simulated second: 2.67
  calibration, 2.49 pressurization; docs/studies.md);
- on T threads the case runs S(T) = 1 / (f + (1 - f) / s(T)) times faster, f the fraction of a
  step on one thread (deposit, fluid solve, controllers, probes, writers: 0.13 of a coupled case)
  and s(T) the speedup of the rest: either T x E^log2(T), E the efficiency of each doubling
  taken as that of this machine's first (0.88: the DEM phases 1.76 times faster on two threads,
  100k bed, Darcy-coupled, scripts/bench_fluid.sh of 2026-12-18), or T (ideal);
- stages run one after the other (the pressurization needs the calibration's fit); within a
  stage, J cases at a time on T = C / J threads each, longest first (LPT list scheduling), with
  the J that gives the shortest stage.
Usage: scripts/project_study_time.py REDUCED_STUDY_OUTPUT [CORES...]
"""
import glob
import json
import math
import os
import sys

SERIAL = 0.13
DOUBLING = 0.88
CALIBRATION_H_PER_S, PRESSURIZATION_H_PER_S = 2.67, 2.49
CALIBRATION_S = [1.25, 0.89, 0.73, 0.63]


def pressurization_seconds(reduced):
    times = []
    for case in sorted(glob.glob(os.path.join(reduced, "pressurization", "rate-*", ""))):
        end = json.load(open(os.path.join(case, "resolved.json")))["provenance"]["derived"]["end_time_s"]
        failure = os.path.join(case, "failure.json")
        onset = json.load(open(failure))["slip_onset"]["time_s"] if os.path.exists(failure) else end
        times.append(0.02 + 50 * (onset - 0.02) + (end - onset))
    return times


def speedup(threads, ideal):
    rest = threads if ideal else threads * DOUBLING ** math.log2(threads)
    return 1 / (SERIAL + (1 - SERIAL) / rest)


def stage_hours(case_hours, cores, ideal):
    best = None
    for jobs in range(1, cores + 1):
        if cores % jobs:
            continue
        s = speedup(cores // jobs, ideal)
        slots = [0.0] * jobs
        for h in sorted(case_hours, reverse=True):
            slots[slots.index(min(slots))] += h / s
        wall = max(slots)
        if best is None or wall < best[0]:
            best = (wall, jobs, cores // jobs)
    return best


def main():
    reduced = sys.argv[1]
    cores = [int(c) for c in sys.argv[2:]] or [2, 16, 64]
    press = [t * PRESSURIZATION_H_PER_S for t in pressurization_seconds(reduced)]
    calib = [t * CALIBRATION_H_PER_S for t in CALIBRATION_S]
    print(f"{len(press)} pressurization cases, {sum(press):.0f} core-hours on one thread each (longest {max(press):.0f} h); "
          f"calibration {sum(calib):.1f} core-hours")
    print("| cores | scaling of the threaded part | calibration stage (jobs x threads) | pressurization stage (jobs x threads) | study |")
    print("|---|---|---|---|---|")
    for c in cores:
        for ideal in (False, True):
            cw, cj, ct = stage_hours(calib, c, ideal)
            pw, pj, pt = stage_hours(press, c, ideal)
            total = cw + pw
            print(f"| {c} | {'ideal' if ideal else 'as measured here'} | {cw:.1f} h ({cj} x {ct}) | {pw:.0f} h ({pj} x {pt}) | "
                  f"{total:.0f} h = {total / 24:.1f} days |")


if __name__ == "__main__":
    main()
