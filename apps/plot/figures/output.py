"""Writing a figure and its side-car: `write_figure(fig, study, out_dir, name, fmt, caption)`.

The side-car NAME.txt holds the caption line ("NAME: what is plotted, from which files"), then
`inputs:` and one file a line (relative to the study folder: every file the figure read since
study.start_figure()), then, for a PNG, `size: W x H px` (the figure's size at DPI, which the PNG
has exactly: no tight bounding box).
"""
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

DPI = 100

DRAINAGE_STYLE = {"undrained": "-", "drained": "--"}
RATE_COLOURS = {"R1": "tab:blue", "R2": "tab:orange", "R3": "tab:red"}
RATIO_COLOURS = {"T1": "tab:purple", "T2": "tab:green", "T3": "tab:brown"}
WINDOW_COLOUR = "magenta"


def new_figure(width_in, height_in, rows=1, columns=1, **kwargs):
    """A figure of exactly width_in x height_in inches (DPI pixels an inch) and its axes grid."""
    return plt.subplots(rows, columns, figsize=(width_in, height_in), squeeze=False, **kwargs)


def write_figure(fig, study, out_dir, name, fmt, caption):
    """Saves fig as out_dir/name.fmt and its side-car out_dir/name.txt; returns both paths."""
    os.makedirs(out_dir, exist_ok=True)
    path = os.path.join(out_dir, f"{name}.{fmt}")
    fig.tight_layout()
    fig.savefig(path, format=fmt, dpi=DPI)
    width, height = (round(v * DPI) for v in fig.get_size_inches())
    plt.close(fig)
    side_car = os.path.join(out_dir, f"{name}.txt")
    with open(side_car, "w") as f:
        f.write(f"{name}: {caption}\n")
        f.write("inputs:\n")
        for relative in study.files_read():
            f.write(f"  {relative}\n")
        if fmt == "png":
            f.write(f"size: {width} x {height} px\n")
    return [path, side_car]


def label_panel(ax, letter):
    ax.text(-0.02, 1.02, letter, transform=ax.transAxes, va="bottom", ha="right", fontweight="bold")


def shade_windows(ax, windows, label_first="failure window"):
    """Shades each failure window [start_time_s, end_time_s] of failure.json on a time axis."""
    for i, w in enumerate(windows):
        ax.axvspan(w["start_time_s"], w["end_time_s"], color=WINDOW_COLOUR, alpha=0.25,
                   label=label_first if i == 0 else None)
