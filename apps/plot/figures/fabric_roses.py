"""Figure 5: rose diagrams of contact orientations for T1 and T3 (undrained, fastest rate) before,
during and after failure: strong contacts (a_s), force-weighted (a_F) and all contacts (a_c),
the rows of the paper's Fig. 5. Polar bars of fabric_histogram.csv (probe.fabric; bins over
[0, pi) mirrored to [pi, 2 pi)), with the second-Fourier density (1/2 pi)[1 + a cos 2(theta -
theta_a)] from fabric.csv's a and theta at that time, and a_s, a_F, a_c written in each panel.

The states are the histogram rows labelled pre_failure/during_failure/post_failure (the
failure snapshots); without them, the scheduled rows nearest the reference times of
failure_times; without either, MissingInput on probe.fabric."""
import pathlib

import numpy as np

from . import failure_times as ft
from .case_files import case_csv, case_json, configured, load_each, t1_t3_undrained, write_caption
from .missing import MissingInput

NAME = "fig5"
HIST_COLUMNS = ("time_s", "label", "bin", "theta_low_rad", "theta_high_rad", "contacts", "strong_contacts",
                "force_N")
FABRIC_COLUMNS = ("time_s", "a_c", "theta_c_rad", "a_F", "theta_F_rad", "a_s", "theta_s_rad")
ROWS = (("strong_contacts", "a_s", "theta_s_rad", "strong contacts"),
        ("force_N", "a_F", "theta_F_rad", "force-weighted"),
        ("contacts", "a_c", "theta_c_rad", "all contacts"))
MISSING_KEY = ('/probes/N (fabric): "failure_snapshots": {} (or "histogram_times" near the failure); '
               'the vtk writer\'s failure_snapshots')


def _state(hist, rows, fabric, time):
    """One state's histogram (fractions over [0, pi) per column of ROWS) and fabric.csv values."""
    order = np.argsort(hist["bin"][rows])
    sel = np.flatnonzero(rows)[order]
    state = {"time": time, "lo": hist["theta_low_rad"][sel], "hi": hist["theta_high_rad"][sel]}
    for column, *_ in ROWS:
        v = hist[column][sel]
        state[column] = v / v.sum() if v.sum() > 0 else np.zeros_like(v)
    k = int(np.argmin(np.abs(fabric["time_s"] - time)))
    state["fabric_time"] = float(fabric["time_s"][k])
    for _, a, theta, _ in ROWS:
        state[a], state[theta] = float(fabric[a][k]), float(fabric[theta][k])
    return state


def load_case(folder, label=""):
    """A case's three states: {"label", "how", "states": {state label: state}, "files"}."""
    folder = pathlib.Path(folder)
    hist = case_csv(folder, "fabric_histogram.csv", HIST_COLUMNS)
    fabric = case_csv(folder, "fabric.csv", FABRIC_COLUMNS)
    files = [folder / "fabric_histogram.csv", folder / "fabric.csv"]
    labels = hist.get("label", np.array([], dtype=str))
    chosen = {}
    for name in ft.LABELS:
        rows = labels == name
        if rows.any():
            chosen[name] = (rows & (hist["time_s"] == hist["time_s"][rows][0]), float(hist["time_s"][rows][0]))
    how = "failure snapshots (rows labelled pre/during/post_failure)"
    if not chosen:
        failure = case_json(folder, "failure.json")
        files.append(folder / "failure.json")
        targets, reason = ft.reference_times(failure)
        scheduled = hist["time_s"][labels == "scheduled"] if labels.size else np.array([])
        picked = ft.nearest(scheduled, targets)
        k, probe = configured(folder, "probes", "fabric")
        if not picked and probe is not None and probe.get("failure_snapshots"):
            raise MissingInput("probe.fabric", f"/probes/{k}/histogram_times: times around the slip onset",
                               f"{folder}: only failure snapshots were asked for, and none was written ({reason})")
        if not picked:
            raise MissingInput("probe.fabric", MISSING_KEY,
                               f"{folder}: no histogram labelled pre/during/post_failure, and no scheduled one "
                               f"within {ft.NEAREST_WITHIN:g} s of the references ({reason})")
        for name, t in picked.items():
            chosen[name] = ((labels == "scheduled") & (hist["time_s"] == t), t)
        how = f"scheduled histograms nearest the references: {reason}"
    states = {name: _state(hist, rows, fabric, t) for name, (rows, t) in chosen.items()}
    return {"label": label, "how": how, "states": states, "files": files}


def _rose(ax, state, column, a_key, theta_key):
    import matplotlib.ticker
    lo, hi = state["lo"], state["hi"]
    width = hi - lo
    density = 0.5 * state[column] / width  # half of each fraction on each of the mirrored bins
    for shift in (0.0, np.pi):
        ax.bar(lo + shift, density, width=width, align="edge", color="tab:blue", alpha=0.6, lw=0)
    theta = np.linspace(0.0, 2.0 * np.pi, 361)
    a, theta_a = state[a_key], state[theta_key]
    ax.plot(theta, (1.0 + a * np.cos(2.0 * (theta - theta_a))) / (2.0 * np.pi), color="tab:orange", lw=1.2)
    ax.set_xticks(np.radians([0, 45, 90, 135, 180, 225, 270, 315]))
    ax.set_xticklabels(["x", "", "z", "", "", "", "", ""], fontsize=6)
    ax.tick_params(axis="y", labelsize=5)
    ax.yaxis.set_major_locator(matplotlib.ticker.MaxNLocator(3))


def draw(cases, out_dir, fmt="png", skipped=()):
    """Figure 5 from plain inputs: cases as load_case gives them. Returns the written paths."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out_dir = pathlib.Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    columns = [(c, name) for c in cases for name in ft.LABELS if name in c["states"]]
    fig, axes = plt.subplots(len(ROWS), len(columns), figsize=(2.1 * len(columns), 2.3 * len(ROWS)), dpi=150,
                             squeeze=False, subplot_kw={"projection": "polar"})
    for j, (case, name) in enumerate(columns):
        state = case["states"][name]
        for i, (column, a_key, theta_key, title) in enumerate(ROWS):
            ax = axes[i][j]
            _rose(ax, state, column, a_key, theta_key)
            ax.set_title(f"{a_key} = {state[a_key]:.3f}", fontsize=7, pad=2)
            if j == 0:
                ax.text(-0.35, 0.5, title, transform=ax.transAxes, rotation=90, va="center", fontsize=8)
        axes[0][j].text(0.5, 1.32, f"{case['label']}\n{name.replace('_', ' ')}, t = {state['time']:.4g} s",
                        transform=axes[0][j].transAxes, ha="center", fontsize=7)
    fig.tight_layout()
    path = out_dir / f"{NAME}.{fmt}"
    fig.savefig(path)
    plt.close(fig)
    notes = []
    for c in cases:
        values = "; ".join(f"{n.split('_')[0]} t = {s['time']:.4g} s (fabric.csv at {s['fabric_time']:.4g} s): "
                           f"a_s = {s['a_s']:.3f}, a_F = {s['a_F']:.3f}, a_c = {s['a_c']:.3f}"
                           for n, s in c["states"].items())
        notes.append(f"{c['label']} from {c['how']}: {values}")
    caption = ("Fig. 5: rose diagrams of contact-normal orientations in the x-z plane (theta from +x "
               "towards +z, bins over [0, pi) mirrored), rows strong contacts, force-weighted (F_n) and all "
               "contacts, as densities (blue) with the second-Fourier density of fabric.csv's a and theta "
               f"(orange). {' | '.join(notes)}." + (f" Left out: {'; '.join(skipped)}." if skipped else ""))
    side = write_caption(path, caption, [f for c in cases for f in c["files"]])
    return [path, side]


def make(study, out_dir, fmt="png"):
    """Figure 5 from the study's T1 and T3 undrained cases at the fastest rate."""
    loaded, skipped = load_each(t1_t3_undrained(study), load_case)
    return draw(loaded, out_dir, fmt, skipped)
