"""Fig. 9: mu_app against the bulk porosity per stress level (rows) and drainage (columns), the
samples' point density behind each rate's trajectory, and the porosity band of each case's first
failure window (failure.json porosity_min, porosity_max)."""
import numpy as np

from figures.output import RATE_COLOURS, write_figure
from figures.rheology_grid import draw_density, panels
from figures.study import rate_label, ratio_label


def draw_panel(ax, ratio, top, cases):
    series = [(c, c.csv("rheology.csv")) for c in cases]
    draw_density(ax, np.concatenate([r["porosity"] for _, r in series]),
                 np.concatenate([r["mu_app"] for _, r in series]), log_x=False)
    bands = 0
    for c, r in series:
        name = rate_label(c.key["rate"])
        colour = RATE_COLOURS.get(name)
        ax.plot(r["porosity"], r["mu_app"], "-", color=colour, lw=0.8, label=name)
        windows = c.json("failure.json").get("windows") or []
        if windows:
            ax.axvspan(windows[0]["porosity_min"], windows[0]["porosity_max"], color=colour, alpha=0.2,
                       label=f"{name} failure window")
            bands += 1
    if not bands:
        ax.text(0.98, 0.02, "no failure window", transform=ax.transAxes, ha="right", va="bottom", fontsize=7)
    ax.set_xlabel("bulk porosity n (-)")
    ax.set_ylabel("mu_app (-)")
    ax.set_title(f"{ratio_label(ratio)} {top}", fontsize=9)
    ax.legend(fontsize=7)
    return bands


def make(study, out_dir, fmt):
    fig, grid = panels(study)
    bands = sum(draw_panel(ax, ratio, top, cases) for ax, ratio, top, cases in grid if cases)
    caption = ("mu_app against the bulk porosity n (rheology.csv porosity, mu_app), rows T1-T3, columns by "
               "drainage: the samples' point density (grey), each rate's trajectory, and the porosity range of "
               "its first failure window (failure.json windows[0] porosity_min-porosity_max; "
               f"{bands} case(s) with a window).")
    return write_figure(fig, study, out_dir, "fig9", fmt, caption)
