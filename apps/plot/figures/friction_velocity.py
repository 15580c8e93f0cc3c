"""Fig. 8: mu_app against the slip velocity V (log axis) per stress level (rows) and drainage
(columns), the samples of every rate as a point-density background and each rate's median mu in
log-spaced V bins as a coloured line."""
import numpy as np

from figures.output import RATE_COLOURS, write_figure
from figures.rheology_grid import draw_density, panels
from figures.study import rate_label, ratio_label

MEDIAN_BINS = 20
MIN_SAMPLES = 3


def binned_median(v, mu):
    keep = np.isfinite(v) & np.isfinite(mu) & (v > 0)
    v, mu = v[keep], mu[keep]
    if len(v) < MIN_SAMPLES:
        return [], []
    edges = np.logspace(np.log10(v.min()), np.log10(v.max()) + 1e-9, MEDIAN_BINS + 1)
    which = np.digitize(v, edges) - 1
    centres, medians = [], []
    for b in range(MEDIAN_BINS):
        if np.sum(which == b) >= MIN_SAMPLES:
            centres.append(np.sqrt(edges[b] * edges[b + 1]))
            medians.append(np.median(mu[which == b]))
    return centres, medians


def draw_panel(ax, ratio, top, cases):
    series = [(c, c.csv("rheology.csv")) for c in cases]
    v_all = np.concatenate([np.abs(r["slip_velocity_m_s"]) for _, r in series])
    mu_all = np.concatenate([r["mu_app"] for _, r in series])
    draw_density(ax, v_all, mu_all, log_x=True)
    for c, r in series:
        name = rate_label(c.key["rate"])
        centres, medians = binned_median(np.abs(r["slip_velocity_m_s"]), r["mu_app"])
        ax.plot(centres, medians, "-", color=RATE_COLOURS.get(name), lw=1.5, label=f"{name} median")
    ax.set_xscale("log")
    ax.set_xlabel("slip velocity |V| (m/s)")
    ax.set_ylabel("mu_app (-)")
    ax.set_title(f"{ratio_label(ratio)} {top}", fontsize=9)
    ax.legend(fontsize=7)


def make(study, out_dir, fmt):
    fig, grid = panels(study)
    for ax, ratio, top, cases in grid:
        if cases:
            draw_panel(ax, ratio, top, cases)
    caption = ("mu_app against the top plate's slip velocity |V| (log axis), rows T1-T3, columns by drainage: "
               "the point density of every rate's samples (grey, samples per bin) and each rate's median mu in "
               "log-spaced V bins of >= 3 samples (rheology.csv slip_velocity_m_s, mu_app); samples with V = 0 "
               "are left out of the log axis.")
    return write_figure(fig, study, out_dir, "fig8", fmt, caption)
