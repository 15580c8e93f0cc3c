#!/usr/bin/env python3
"""Micromechanics of a pressurization case around its failure (docs/results.md, "Fabric and
dilatancy around failure"): the fabric, stress and rheology measures before, at and after the
failure reference, and the range of the dilatancy map D(z, t).

The reference is the first failure window of failure.json when there is one, else the slip
onset (the plate faster than probe.shear's slip_speed). "before" is the sample `lead` s before
it, "after" the case's last sample.

Usage: apps/plot/failure_summary.py CASE_FOLDER [--lead 0.01] [--markdown]
"""
import argparse
import csv
import json
import math
import os


def rows(path):
    with open(path) as f:
        return [{k: float(v) if k != "label" else v for k, v in r.items()} for r in csv.DictReader(f)]


def at(series, t):
    """The row of `series` (time-ordered) at or just before time t (the first row if none)."""
    best = series[0]
    for r in series:
        if r["time_s"] <= t + 1e-9:
            best = r
    return best


def reference(folder):
    failure = json.load(open(os.path.join(folder, "failure.json")))
    if failure.get("windows"):
        w = failure["windows"][0]
        return "window", w["start_time_s"], failure
    if failure.get("slip_onset"):
        return "slip onset", failure["slip_onset"]["time_s"], failure
    return "none", None, failure


def summary(folder, lead):
    kind, t_ref, failure = reference(folder)
    fabric = rows(os.path.join(folder, "fabric.csv"))
    stress = rows(os.path.join(folder, "stress.csv"))
    rheology = rows(os.path.join(folder, "rheology.csv"))
    profiles = rows(os.path.join(folder, "layer_profiles.csv"))
    end = fabric[-1]["time_s"]
    times = {"before": t_ref - lead, "at": t_ref, "after": end} if t_ref is not None else {"end": end}
    out = {"case": os.path.basename(os.path.normpath(folder)), "reference": kind, "t_ref": t_ref, "samples": {}}
    for name, t in times.items():
        f, s, r = at(fabric, t), at(stress, t), at(rheology, t)
        out["samples"][name] = {
            "t": f["time_s"], "a_c": f["a_c"], "a_F": f["a_F"], "a_s": f["a_s"],
            "theta_c_deg": math.degrees(f["theta_c_rad"]), "strong_force_share": f["strong_force_share"],
            "tau_over_sigma": f["tau_over_sigma"], "sff_tau_over_sigma": f["sff_tau_over_sigma"],
            "sigma_zz": s["sigma_zz_Pa"], "P_prime": r["P_prime_Pa"], "mu_app": r["mu_app"],
            "I_v": r["viscous_number"], "I": r["inertial_number"], "porosity": r["porosity"],
        }
    # D(z, t) = -eps_v / gamma with the plate's gamma (probe.layer_profiles), once the plate has
    # sheared the layer by 1 % (before, D is a ratio of two small, noisy numbers).
    shear = rows(os.path.join(folder, "shear.csv"))
    d = [p for p in profiles if at(shear, p["time_s"])["shear_strain"] >= 0.01]
    if d:
        lo, hi = min(d, key=lambda p: p["dilatancy"]), max(d, key=lambda p: p["dilatancy"])
        final = [p for p in d if p["time_s"] == d[-1]["time_s"]]
        out["dilatancy"] = {
            "min": lo["dilatancy"], "min_at": (lo["time_s"], lo["z_over_H"]),
            "max": hi["dilatancy"], "max_at": (hi["time_s"], hi["z_over_H"]),
            "final_mean": sum(p["dilatancy"] for p in final) / len(final), "final_t": d[-1]["time_s"],
            "final_gamma": at(shear, d[-1]["time_s"])["shear_strain"],
            "final_profile": [(p["z_over_H"], p["dilatancy"]) for p in final],
        }
    return out


def markdown(s):
    lines = [f"**{s['case']}** (reference: {s['reference']} at t = {s['t_ref']:.4f} s)", "",
             "| sample | t (s) | a_c | a_F | a_s | θ_c (°) | strong force share | τ/σ (contacts) | SFF τ/σ | μ_app | I_v | I | n |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for name, v in s["samples"].items():
        lines.append(f"| {name} | {v['t']:.4f} | {v['a_c']:.3f} | {v['a_F']:.3f} | {v['a_s']:.3f} | {v['theta_c_deg']:.0f} | "
                     f"{v['strong_force_share']:.3f} | {v['tau_over_sigma']:.3f} | {v['sff_tau_over_sigma']:.3f} | "
                     f"{v['mu_app']:.3f} | {v['I_v']:.2e} | {v['I']:.2e} | {v['porosity']:.4f} |")
    if "dilatancy" in s:
        d = s["dilatancy"]
        lines += ["", f"D(z, t) over the samples with the plate's γ ≥ 0.01: {d['min']:.3f} (t = {d['min_at'][0]:.4f} s, z/H = "
                  f"{d['min_at'][1]:.2f}) to {d['max']:.3f} (t = {d['max_at'][0]:.4f} s, z/H = {d['max_at'][1]:.2f}); "
                  f"at the end (t = {d['final_t']:.4f} s, γ = {d['final_gamma']:.4f}) its height mean is {d['final_mean']:.3f} and by "
                  "z/H " + ", ".join(f"{z:.2f}: {v:+.3f}" for z, v in d["final_profile"]) + "."]
    return "\n".join(lines)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("folders", nargs="+")
    ap.add_argument("--lead", type=float, default=0.01)
    ap.add_argument("--markdown", action="store_true")
    a = ap.parse_args()
    for folder in a.folders:
        s = summary(folder, a.lead)
        print(markdown(s) + "\n" if a.markdown else json.dumps(s, indent=1))


if __name__ == "__main__":
    main()
