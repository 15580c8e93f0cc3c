"""Fig. 6: the mechanical coordination number Z_m(t) of the three stress levels at the fastest
rate, undrained and drained side by side (solid and dashed), each case's slip onset marked."""
import numpy as np

from figures.output import DRAINAGE_STYLE, RATIO_COLOURS, label_panel, new_figure, write_figure
from figures.selection import drained_first_undrained, fastest_rate_cases
from figures.study import NothingToPlot, ratio_label


def draw_case(ax, case):
    z = case.csv("coordination.csv")
    colour = RATIO_COLOURS.get(ratio_label(case.key["ratio"]), None)
    ax.plot(z["time_s"], z["Z_m"], DRAINAGE_STYLE.get(case.key["top"], "-"), color=colour, lw=1.2, label=case.label)
    onset = case.json("failure.json").get("slip_onset") if case.has("failure.json") else None
    if onset:
        ax.plot(onset["time_s"], np.interp(onset["time_s"], z["time_s"], z["Z_m"]), "o", color=colour, ms=4)


def make(study, out_dir, fmt):
    tops = drained_first_undrained(study.representative_cases())
    if not tops:
        raise NothingToPlot("no pressurization case (ratio, rate, top) in the study")
    fig, axes = new_figure(5 * len(tops), 4, 1, len(tops), sharey=True)
    for j, top in enumerate(tops):
        ax = axes[0][j]
        for case in fastest_rate_cases(study, top):
            draw_case(ax, case)
        ax.set_xlabel("t (s)")
        ax.set_ylabel("Z_m (-), contacts per non-rattler particle")
        ax.set_title(f"{top}, fastest rate", fontsize=9)
        ax.legend(fontsize=7)
        label_panel(ax, "ab"[j])
    caption = ("Mechanical coordination number Z_m (rattlers removed; coordination.csv) against time for the "
               "stress levels T1-T3 at the fastest rate, " + " and ".join(tops) + "; dots: slip onset (failure.json).")
    return write_figure(fig, study, out_dir, "fig6", fmt, caption)
