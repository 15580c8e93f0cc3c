"""Figure 10: apparent friction mu against the viscous number I_v over all runs of the
pressurization stage, binned as the paper does (rheology_fit), bins coloured by their drained or
undrained class, the fit mu = mu1 + (mu2 - mu1) I_v/(I_v + I0) and the Boyer et al. (2011) and
Houssais et al. (2016) curves; the fit's parameters go to fig10.json beside it.

Inputs: each case's rheology.csv (probe.rheology: viscous_number, mu_app), drained or not from
the case's key "top"."""
import json
import pathlib

import numpy as np

from . import rheology_fit as rf
from .case_files import case_csv, case_label, write_caption
from .missing import MissingInput

NAME = "fig10"
COLOURS = {"drained": "tab:blue", "undrained": "tab:orange", "tied": "tab:gray"}


def run_samples(folder, drained, label=""):
    """One run's samples: {"iv", "mu", "drained", "label", "file"} from folder/rheology.csv."""
    data = case_csv(folder, "rheology.csv", ("viscous_number", "mu_app"))
    iv, mu = data["viscous_number"], data["mu_app"]
    return {"iv": iv, "mu": mu, "drained": np.full(iv.shape, bool(drained)), "label": label,
            "file": str(pathlib.Path(folder) / "rheology.csv")}


def analyse(runs):
    """The binned data and the fit over the runs' samples pooled (rheology_fit)."""
    iv = np.concatenate([r["iv"] for r in runs])
    mu = np.concatenate([r["mu"] for r in runs])
    drained = np.concatenate([r["drained"] for r in runs])
    bins = rf.bin_samples(iv, mu, drained)
    fit = rf.fit_mu_iv(bins["centre"], bins["mu"]) if len(bins["centre"]) >= 3 else None
    return iv, mu, drained, bins, fit


def parameters(runs, bins, fit):
    """The JSON record beside the figure: the fit, the paper's values, the bins."""
    keys = ("centre", "mu", "mu_std", "count", "drained", "undrained", "cls")
    table = [{k: (v.item() if hasattr(v, "item") else v) for k, v in zip(keys, row)}
             for row in zip(*(bins[k] for k in keys))]
    return {"fit": fit, "fit_form": "mu = mu1 + (mu2 - mu1) I_v / (I_v + I0), least squares over the bins",
            "paper_fit": rf.PAPER_FIT, "boyer_2011": rf.BOYER_2011, "houssais_2016": rf.HOUSSAIS_2016,
            "bins_total": int(len(bins["edges"]) - 1), "bins_kept": len(table), "min_samples": rf.PAPER_MIN_SAMPLES,
            "samples_used": bins["used"], "dropped_bins": bins["dropped_bins"],
            "dropped_samples": bins["dropped_samples"],
            "iv_range": [float(bins["edges"][0]), float(bins["edges"][-1])],
            "runs": [r["label"] for r in runs], "bins": table}


def draw(runs, out_dir, fmt="png", skipped=()):
    """Figure 10 from plain inputs: runs as run_samples gives them; skipped: lines naming runs
    left out (said in the caption). Returns the written paths (figure, caption, parameters)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    if not runs:
        raise MissingInput("probe.rheology", '/probes: {"type": "rheology"}', "no pressurization case")
    iv, mu, drained, bins, fit = analyse(runs)
    out_dir = pathlib.Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    fig, ax = plt.subplots(figsize=(6.4, 4.8), dpi=150)
    ok = iv > 0
    ax.scatter(iv[ok], mu[ok], s=3, c="0.8", lw=0, label=f"samples ({int(ok.sum())})", zorder=1)
    for cls, colour in COLOURS.items():
        sel = bins["cls"] == cls
        if sel.any():
            ax.errorbar(bins["centre"][sel], bins["mu"][sel], yerr=bins["mu_std"][sel], fmt="o", ms=5,
                        color=colour, ecolor=colour, elinewidth=0.6, capsize=0, zorder=3,
                        label=f"bins, {cls}-dominated ({int(sel.sum())})")
    lo, hi = bins["edges"][0], bins["edges"][-1]
    grid = np.logspace(min(np.log10(lo), -9.0), 0.0, 400)
    if fit is not None:
        data_grid = np.logspace(np.log10(lo), np.log10(hi), 200)
        ax.plot(data_grid, rf.mu_iv(data_grid, fit["mu1"], fit["mu2"], fit["I0"]), "k-", lw=1.5, zorder=4,
                label=f"fit: $\\mu_1$={fit['mu1']:.3g}, $\\mu_2$={fit['mu2']:.3g}, $I_0$={fit['I0']:.3g}, "
                      f"$R^2$={fit['r2']:.2f}")
    p = rf.PAPER_FIT
    ax.plot(grid, rf.mu_iv(grid, p["mu1"], p["mu2"], p["I0"]), "k:", lw=1,
            label=f"paper's fit ($\\mu_1$={p['mu1']}, $\\mu_2$={p['mu2']}, $I_0$={p['I0']:.3g})")
    ax.plot(grid, rf.boyer_2011(grid), "-", color="tab:green", lw=1, label="Boyer et al. (2011)")
    ax.plot(grid, rf.houssais_2016(grid), "--", color="tab:purple", lw=1, label="Houssais et al. (2016)")
    ax.axvspan(*rf.HOUSSAIS_2016_RANGE, color="tab:purple", alpha=0.06, lw=0)
    ax.set_xscale("log")
    ax.set_xlim(grid[0], 1.0)
    ax.set_ylim(0.0, max(1.0, float(np.nanmax(mu[ok])) + 0.05) if ok.any() else 1.0)
    ax.set_xlabel("viscous number $I_v = \\eta_f \\dot\\gamma / P'$ (-)")
    ax.set_ylabel("apparent friction $\\mu$ (-)")
    ax.set_title(f"$\\mu(I_v)$ over {len(runs)} pressurization runs")
    ax.legend(fontsize=6.5, loc="upper left")
    fig.tight_layout()
    path = out_dir / f"{NAME}.{fmt}"
    fig.savefig(path)
    plt.close(fig)
    record = out_dir / f"{NAME}.json"
    record.write_text(json.dumps(parameters(runs, bins, fit), indent=2) + "\n")
    fit_text = ("no fit (fewer than 3 bins)" if fit is None else
                f"fit mu1 = {fit['mu1']:.4g}, mu2 = {fit['mu2']:.4g}, I0 = {fit['I0']:.3g}, R^2 = {fit['r2']:.3f}"
                + (" (I0 at the search bound: not determined)" if fit["at_bound"] else ""))
    caption = (f"Fig. 10: apparent friction mu_app against viscous number I_v over {len(runs)} pressurization "
               f"runs ({', '.join(r['label'] for r in runs)}); {bins['used']} samples with I_v > 0 in "
               f"{len(bins['edges']) - 1} log-spaced bins, {len(bins['centre'])} kept with >= "
               f"{rf.PAPER_MIN_SAMPLES} samples (geometric centre, mean mu, bar = standard deviation), "
               f"coloured by the class with more samples; {fit_text}; the paper's fit (mu1 = 0.0565, "
               f"mu2 = 0.498, I0 = 4.66e-8, R^2 = 0.78), Boyer et al. (2011) and Houssais et al. (2016) "
               f"(shaded: their collapse range 3e-5..2). Parameters in {record.name}."
               + (f" Left out: {'; '.join(skipped)}." if skipped else ""))
    side = write_caption(path, caption, [r["file"] for r in runs])
    return [path, side, record]


def make(study, out_dir, fmt="png"):
    """Figure 10 over the overview's cases (the 18 pressurization runs, not the paper-rate stages)."""
    runs, skipped, first = [], [], None
    for c in study.overview_cases():
        try:
            runs.append(run_samples(c.folder, str(c.key.get("top", "")).lower() == "drained", case_label(c)))
        except MissingInput as e:  # one run without its rheology: the figure goes on without it
            skipped.append(f"{case_label(c)} ({e})")
            first = first or e
    if not runs and first is not None:
        raise first
    return draw(runs, out_dir, fmt, skipped)
