"""Figs. 2 (undrained) and 3 (drained): per stress level at the fastest rate, mu_app(t) with every
failure window shaded and the slip onset marked, and p/E at three times spanning the first
failure window (its failure-snapshot times: start - lead, detected, end + lag) or, without a
window, around the slip onset."""
import numpy as np

from figures import failure_times as ft
from figures import pressure_maps
from figures.output import WINDOW_COLOUR, label_panel, new_figure, shade_windows, write_figure
from figures.selection import fastest_rate_cases

DEFAULT_LEAD_S = 0.01  # the failure snapshots' default lead and lag (writer.pressure_slice)


def snapshot_lead(resolved):
    for w in resolved.get("writers", []):
        if w.get("type") == "pressure_slice" and w.get("failure_snapshots"):
            return w["failure_snapshots"].get("lead", DEFAULT_LEAD_S)
    return DEFAULT_LEAD_S


def three_times(failure, shear_time, lead):
    """(times, phrase): the first window's failure-snapshot times (start - lead, detected, end +
    lead: failure_times.reference_times, as the snapshot triggers write them), else around the
    slip onset."""
    windows = failure.get("windows") or []
    if windows:
        targets, phrase = ft.reference_times(failure)
        times = np.clip([targets[label] for label in ft.LABELS], shear_time[0], shear_time[-1])
        return list(times), phrase
    onset = failure.get("slip_onset")
    if onset:
        t = onset["time_s"]
        times = np.clip([t - lead, t, t + lead], shear_time[0], shear_time[-1])
        return list(times), f"no window of friction drop: around the slip onset at {t:.4g} s"
    times = list(np.quantile(shear_time, [0.25, 0.5, 0.75]))
    return times, "no window and no slip onset: at a quarter, half and three quarters of the run"


def draw_friction(ax, case, failure):
    shear = case.csv("shear.csv")
    ax.plot(shear["time_s"], shear["mu_app"], "k-", lw=1, label="mu_app")
    shade_windows(ax, failure.get("windows") or [])
    onset = failure.get("slip_onset")
    if onset:
        ax.axvline(onset["time_s"], color="tab:blue", ls="--", lw=1, label="slip onset")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("mu_app = tau/(sigma_n - p) (-)")
    ax.set_title(case.label, fontsize=9)
    ax.legend(fontsize=7, loc="lower left")
    return shear["time_s"]


def draw_row(axes, case):
    failure = case.json("failure.json")
    shear_time = draw_friction(axes[0], case, failure)
    times, phrase = three_times(failure, shear_time, snapshot_lead(case.json("resolved.json")))
    for t in times:
        axes[0].axvline(t, color=WINDOW_COLOUR, ls=":", lw=0.8)
    source = pressure_maps.draw(axes[1:], case, times)
    return f"{case.label}: {phrase}; p/E {source}"


def make_for(study, out_dir, fmt, top, name):
    cases = fastest_rate_cases(study, top)
    fig, axes = new_figure(14, 3.2 * len(cases), len(cases), 4)
    notes = []
    for i, case in enumerate(cases):
        notes.append(draw_row(axes[i], case))
        label_panel(axes[i][0], "ABCDEF"[i])
    caption = (f"{top.capitalize()} pressurization at the fastest rate, one row per stress level: mu_app(t) "
               f"(shear.csv) with every failure window shaded (failure.json windows), the slip onset dashed, "
               f"the three times dotted; beside it p/E at those times. " + " | ".join(notes))
    return write_figure(fig, study, out_dir, name, fmt, caption)


def make_undrained(study, out_dir, fmt):
    return make_for(study, out_dir, fmt, "undrained", "fig2")


def make_drained(study, out_dir, fmt):
    return make_for(study, out_dir, fmt, "drained", "fig3")
