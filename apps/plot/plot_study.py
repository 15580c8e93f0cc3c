#!/usr/bin/python3
"""Plots of a `quicksand study` output folder, the figures a user of the shear-cell protocol
would otherwise draw by hand (needs python3-matplotlib: `QUICKSAND_EXTRA_PACKAGES=python3-matplotlib scripts/setup.sh`
installs it, as scripts/test.sh does). `quicksand figures` (docs/figures.md) draws the paper's ten.

    apps/plot/plot_study.py STUDY_OUTPUT [--out DIR] [--rows KEY] [--columns KEY] [--curves KEY]

Writes into DIR (default STUDY_OUTPUT/plots):
  mohr_coulomb.png  tau_ss (mean +- sd over the second half of the shear) against sigma_n for each
                    Mohr-Coulomb stage, with its least-squares line tau = c + mu_MC sigma_n.
  onsets.png        each case's layer-mean pore pressure at its slip onset against the fit's
                    prediction p_f = sigma_n - (tau - c)/mu_MC, one marker per drainage.
  friction.png      the apparent friction tau/(sigma_n - p) against the layer-mean pore pressure
                    of every failure case (shear.csv), a panel per (row, column) value pair and a
                    curve per --curves value, the slip onset marked.
Rows, columns and curves default to ratio, top and rate, the reference study's matrix keys.
"""
import argparse
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def number(text):
    try:
        return float(text)
    except (TypeError, ValueError):
        return math.nan


def save(fig, out, name, dpi=120):
    fig.tight_layout()
    fig.savefig(os.path.join(out, name), dpi=dpi)
    plt.close(fig)


def plot_mohr_coulomb(study, stages, out):
    fig, ax = plt.subplots(figsize=(5, 4))
    for stage in stages:
        fit = json.load(open(os.path.join(study, stage, "mohr_coulomb.json")))
        sigma = [c["sigma_n_Pa"] / 1e3 for c in fit["cases"]]
        tau = [c["tau_ss_Pa"] / 1e3 for c in fit["cases"]]
        sd = [c["tau_sd_Pa"] / 1e3 for c in fit["cases"]]
        ax.errorbar(sigma, tau, yerr=sd, fmt="o", capsize=3, label=f"{stage}: tau_ss +- sd")
        line = [0, max(sigma) * 1.1]
        ax.plot(line, [fit["cohesion_Pa"] / 1e3 + fit["mu_mc"] * s for s in line], "-",
                label=f"c = {fit['cohesion_Pa']:.0f} Pa, mu_MC = {fit['mu_mc']:.3f}, R^2 = {fit['r2']:.4f}")
    ax.set_xlabel("sigma_n (kPa)")
    ax.set_ylabel("tau_ss (kPa)")
    ax.set_xlim(left=0)
    ax.set_ylim(bottom=0)
    ax.legend(fontsize=7)
    ax.set_title("Mohr-Coulomb calibration")
    save(fig, out, "mohr_coulomb.png")


def plot_onsets(cases, out, rows_key, columns_key):
    fig, ax = plt.subplots(figsize=(5, 4.5))
    shapes = ["o", "s", "^", "D"]
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    row_values = sorted({r.get(rows_key, "") for r in cases})
    column_values = sorted({r.get(columns_key, "") for r in cases})
    for j, cv in enumerate(column_values):
        for i, rv in enumerate(row_values):
            chosen = [r for r in cases if r.get(rows_key, "") == rv and r.get(columns_key, "") == cv]
            x = [number(r["p_f_predicted_Pa"]) / 1e3 for r in chosen]
            y = [number(r["p_f_Pa"]) / 1e3 for r in chosen]
            ax.plot(x, y, shapes[j % len(shapes)], color=colours[i % len(colours)], fillstyle="full" if j == 0 else "none",
                    label=f"{rows_key} {rv}, {columns_key} {cv}")
    finite = [number(r[k]) / 1e3 for r in cases for k in ("p_f_Pa", "p_f_predicted_Pa") if not math.isnan(number(r[k]))]
    if finite:
        hi = max(finite) * 1.1
        ax.plot([0, hi], [0, hi], "k:", lw=1, label="onset = prediction")
    ax.set_xlabel("fit's p_f = sigma_n - (tau - c)/mu_MC (kPa)")
    ax.set_ylabel("layer-mean p at slip onset (kPa)")
    ax.legend(fontsize=7)
    ax.set_title("Failure pressure against Mohr-Coulomb")
    save(fig, out, "onsets.png")


def plot_friction(study, cases, out, rows_key, columns_key, curves_key):
    row_values = sorted({r.get(rows_key, "") for r in cases}, key=lambda v: -number(v) if not math.isnan(number(v)) else 0)
    column_values = sorted({r.get(columns_key, "") for r in cases})
    fig, axes = plt.subplots(len(row_values), len(column_values), figsize=(4 * len(column_values), 3 * len(row_values)),
                             squeeze=False, sharex="row")
    for i, rv in enumerate(row_values):
        for j, cv in enumerate(column_values):
            ax = axes[i][j]
            chosen = [r for r in cases if r.get(rows_key, "") == rv and r.get(columns_key, "") == cv]
            for r in sorted(chosen, key=lambda r: number(r.get(curves_key))):
                samples = read_rows(os.path.join(study, r["stage"], r["case"], "shear.csv"))
                p = [number(s["p_mean_Pa"]) / 1e3 for s in samples]
                mu = [number(s["mu_app"]) for s in samples]
                line = ax.plot(p, mu, lw=1, label=f"{curves_key} {r.get(curves_key, '')}")[0]
                onset = number(r["p_f_Pa"])
                if not math.isnan(onset):
                    ax.axvline(onset / 1e3, color=line.get_color(), ls="--", lw=0.8)
            ax.set_title(f"{rows_key} {rv}, {columns_key} {cv}", fontsize=9)
            ax.set_xlabel("layer-mean p (kPa)")
            ax.set_ylabel("mu_app = tau/(sigma_n - p)")
            ax.legend(fontsize=7)
    fig.suptitle("Apparent friction during pressurization (dashed: slip onset)")
    save(fig, out, "friction.png", dpi=110)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("study", help="the study's output folder (holds summary.csv)")
    parser.add_argument("--out", help="where the figures go (default STUDY/plots)")
    parser.add_argument("--rows", default="ratio")
    parser.add_argument("--columns", default="top")
    parser.add_argument("--curves", default="rate")
    a = parser.parse_args()
    summary = os.path.join(a.study, "summary.csv")
    if not os.path.exists(summary):
        sys.exit(f"plot_study: no {summary}: is {a.study} the output folder of a study?")
    out = a.out or os.path.join(a.study, "plots")
    os.makedirs(out, exist_ok=True)
    rows = read_rows(summary)
    fits = sorted({r["stage"] for r in rows if os.path.exists(os.path.join(a.study, r["stage"], "mohr_coulomb.json"))})
    written = []
    if fits:
        plot_mohr_coulomb(a.study, fits, out)
        written.append("mohr_coulomb.png")
    failures = [r for r in rows if r["stage"] not in fits and os.path.exists(os.path.join(a.study, r["stage"], r["case"], "failure.json"))]
    if failures:
        plot_onsets(failures, out, a.rows, a.columns)
        plot_friction(a.study, failures, out, a.rows, a.columns, a.curves)
        written += ["onsets.png", "friction.png"]
    print(f"plot_study: wrote {', '.join(written) or 'nothing (no fits, no failure cases)'} in {out}")


if __name__ == "__main__":
    main()
