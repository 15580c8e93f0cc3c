"""p/E in the x-z plane at chosen times, from writer.pressure_slice's long-format CSV; where the
slice has no snapshot, p/E against z/H from probe.layer_profiles (the x-mean of the same field)."""
import numpy as np

from figures.study import MissingInput


def nearest_times(available, wanted):
    available = np.unique(available)
    return [float(available[np.argmin(np.abs(available - t))]) for t in wanted]


def slice_at(columns, time):
    """(p/E on an (nz, nx) grid, extent [x0, x1, z0, z1] in mm) of the snapshot at `time`."""
    rows = columns["time_s"] == time
    ix, iz = columns["ix"][rows].astype(int), columns["iz"][rows].astype(int)
    grid = np.full((iz.max() + 1, ix.max() + 1), np.nan)
    grid[iz, ix] = columns["p_over_E"][rows]
    x, z = columns["x_m"][rows] * 1e3, columns["z_m"][rows] * 1e3
    dx = (x.max() - x.min()) / max(ix.max(), 1) / 2
    dz = (z.max() - z.min()) / max(iz.max(), 1) / 2
    return grid, [x.min() - dx, x.max() + dx, z.min() - dz, z.max() + dz]


def draw_maps(axes, columns, wanted):
    times = nearest_times(columns["time_s"], wanted)
    maps = [slice_at(columns, t) for t in times]
    low = min(np.nanmin(g) for g, _ in maps)
    high = max(np.nanmax(g) for g, _ in maps)
    for ax, t, (grid, extent) in zip(axes, times, maps):
        image = ax.imshow(grid, origin="lower", extent=extent, aspect="auto", vmin=low, vmax=high, cmap="viridis")
        ax.set_xlabel("x (mm)")
        ax.set_ylabel("z (mm)")
        ax.set_title(f"p/E at t = {t:.4g} s", fontsize=8)
    axes[-1].figure.colorbar(image, ax=axes[-1], label="p/E (-)")
    listed = ", ".join(f"{t:.4g}" for t in times)
    return f"maps in x-z from pressure_slice.csv at the nearest snapshots, {listed} s"


def draw_profiles(axes, columns, wanted):
    times = nearest_times(columns["time_s"], wanted)
    high = max(float(np.nanmax(np.abs(columns["p_over_E"]))), 1e-12)
    for ax, t in zip(axes, times):
        rows = columns["time_s"] == t
        ax.plot(columns["p_over_E"][rows], columns["z_over_H"][rows], "k.-", ms=3)
        ax.set_xlim(-0.05 * high, 1.05 * high)
        ax.set_xlabel("p/E (-), mean over x and y")
        ax.set_ylabel("z/H (-)")
        ax.set_title(f"t = {t:.4g} s (no x-z slice)", fontsize=8)
    return ("profiles against z/H from layer_profiles.csv at " + ", ".join(f"{t:.4g}" for t in times)
            + " s (pressure_slice.csv has no snapshot)")


def draw(axes, case, wanted):
    """Draws p/E at the times nearest `wanted` into three axes; returns a phrase naming the source."""
    try:
        return draw_maps(axes, case.csv("pressure_slice.csv"), wanted)
    except MissingInput as missing:
        try:
            profiles = case.csv("layer_profiles.csv")
        except MissingInput:
            raise missing
        return draw_profiles(axes, profiles, wanted)
