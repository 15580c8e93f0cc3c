"""The grid of Figs. 8 and 9: a row per stress level (T1 first), a column per drainage (undrained
first), each panel the cases of every rate, their samples' point density as its background."""
import numpy as np
from matplotlib.colors import LogNorm

from figures.output import new_figure
from figures.selection import drained_first_undrained, ratios_high_to_low
from figures.study import NothingToPlot

MAX_BINS = 40


def bin_count(samples):
    """About 1.5 sqrt(N) bins a side, 8 to 40: a few samples a bin, whatever the run's length."""
    return int(np.clip(1.5 * np.sqrt(samples), 8, MAX_BINS))


def panels(study, width_in=5, height_in=3.2):
    """(fig, [(ax, ratio, top, cases)]) over the overview's cases; NothingToPlot if there are none."""
    cases = study.overview_cases()
    ratios, tops = ratios_high_to_low(cases), drained_first_undrained(cases)
    if not cases:
        raise NothingToPlot("no pressurization case (ratio, rate, top) in the study")
    fig, axes = new_figure(width_in * len(tops), height_in * len(ratios), len(ratios), len(tops))
    grid = []
    for i, ratio in enumerate(ratios):
        for j, top in enumerate(tops):
            chosen = sorted((c for c in cases if c.key["ratio"] == ratio and c.key["top"] == top),
                            key=lambda c: c.key["rate"])
            grid.append((axes[i][j], ratio, top, chosen))
    return fig, grid


def draw_density(ax, x, y, log_x):
    """A 2-D histogram of the samples (log-scaled counts, grey), log-spaced in x if log_x."""
    keep = np.isfinite(x) & np.isfinite(y) & ((x > 0) if log_x else True)
    x, y = x[keep], y[keep]
    if len(x) < 2:
        return
    bins = bin_count(len(x))
    if log_x:
        x_bins = np.logspace(np.log10(x.min()), np.log10(x.max()) + 1e-9, bins)
        ax.set_xscale("log")
    else:
        x_bins = np.linspace(x.min(), x.max() + 1e-12, bins)
    y_bins = np.linspace(y.min(), y.max() + 1e-12, bins)
    counts, _, _ = np.histogram2d(x, y, bins=[x_bins, y_bins])
    counts[counts == 0] = np.nan
    mesh = ax.pcolormesh(x_bins, y_bins, counts.T, cmap="Greys", norm=LogNorm(vmin=0.5, vmax=max(np.nanmax(counts), 2)))
    ax.figure.colorbar(mesh, ax=ax, label="samples per bin")
