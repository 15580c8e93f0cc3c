"""Figure 4: micromechanics of T1 and T3 (undrained, fastest rate) before, during and after
failure, as in the paper: rows particle rotation magnitude, force chains (width and colour by
the log-normalised normal force F_n/<F_n>), coordination number (with C and Z_m), and porosity
profiles n(z/H) against t = 0 with their change; columns the three states of each case.

The maps are an x-z section of writer.vtk's snapshots (particles.pvd, contacts.pvd): each
particle cut by the mid-plane y = y_c is drawn as its section circle, and contacts with both ends
within SLAB mean diameters of it as lines, in X/H and Z/H. The states come from
failure_snapshots.json, or else from the snapshots nearest the reference times of
failure_times (window or slip onset +- 10 ms); without either, MissingInput on writer.vtk."""
import pathlib

import numpy as np

from . import failure_times as ft
from .case_files import (case_csv, case_json, configured, load_each, need, read_csv, t1_t3_undrained,
                         write_caption)
from .missing import MissingInput
from .vtp_read import line_segments, read_collection, read_polydata

NAME = "fig4"
SLAB = 0.5  # contacts drawn: both ends within this many mean diameters of the section plane
WIDTH_MAX = 2.5  # line width of the strongest drawn chain, pt
MISSING_KEY = '/writers/N (vtk): "failure_snapshots": {"lead": 0.01, "lag": 0.01}'


def _snapshot_times(folder, times):
    """{label: time} of the vtk failure snapshots of failure_snapshots.json, and how chosen."""
    path = folder / "failure_snapshots.json"
    if path.is_file():
        record = case_json(folder, "failure_snapshots.json")
        chosen = {s["label"]: float(s["time_s"]) for s in record.get("snapshots", [])
                  if "vtk" in str(s.get("type", "")) and s.get("label") in ft.LABELS}
        if chosen:
            return ft.nearest(times, chosen, within=1e-6), "failure snapshots (failure_snapshots.json)", [path]
    targets, reason = ft.reference_times(case_json(folder, "failure.json"))
    return ft.nearest(times, targets), f"regular vtk snapshots nearest the references: {reason}", \
        [folder / "failure.json"]


def _profile(profiles, time):
    """(z/H, porosity) of layer_profiles.csv at the sample nearest `time`."""
    times = np.unique(profiles["time_s"])
    t = times[int(np.argmin(np.abs(times - time)))]
    rows = profiles["time_s"] == t
    order = np.argsort(profiles["z_over_H"][rows])
    return float(t), profiles["z_over_H"][rows][order], profiles["porosity"][rows][order]


def _counts(folder, particles, contacts, time):
    """(C, Z_m, where from): coordination.csv's row nearest `time`, else from the snapshot."""
    path = folder / "coordination.csv"
    if path.is_file():
        c = read_csv(path)
        if c.get("time_s") is not None and c["time_s"].size:
            k = int(np.argmin(np.abs(c["time_s"] - time)))
            return int(c["contacts"][k]), float(c["Z_m"][k]), "coordination.csv"
    z = particles["point_data"]["coordination"][particles["point_data"]["motion"] == 0]
    kept = z[z >= 2]
    return int(len(line_segments(contacts))), float(kept.mean()) if kept.size else 0.0, "snapshot"


def _no_snapshots(folder):
    """MissingInput for a case without vtk collections, saying why when the writer is there."""
    k, writer = configured(folder, "writers", "vtk")
    if writer is None:
        return MissingInput("writer.vtk", '/writers: {"type": "vtk", "failure_snapshots": {}}',
                            f"{folder}: no vtk writer")
    if writer.get("failure_snapshots") and not (writer["failure_snapshots"].get("regular")):
        _, reason = ft.reference_times(case_json(folder, "failure.json"))
        return MissingInput("writer.vtk", f'/writers/{k}/failure_snapshots/regular: true (or /writers/{k}/at: '
                            f'times around the slip onset)', f"{folder}: only failure snapshots were asked for, "
                            f"and none was written ({reason})")
    return MissingInput("writer.vtk", f"/writers/{k}", f"{folder}: the vtk writer wrote no particles.pvd")


def load_case(folder, label=""):
    """A case's states: {"label", "how", "states": {label: {...}}, "files", "initial" profile}."""
    folder = pathlib.Path(folder)
    if not (folder / "particles.pvd").is_file() or not (folder / "contacts.pvd").is_file():
        raise _no_snapshots(folder)
    parts, links = need(folder, "particles.pvd"), need(folder, "contacts.pvd")
    p_files, c_files = dict(read_collection(parts)), dict(read_collection(links))
    picked, how, extra = _snapshot_times(folder, sorted(set(p_files) & set(c_files)))
    if not picked:
        raise MissingInput("writer.vtk", MISSING_KEY,
                           f"{folder}: no failure snapshot and no vtk snapshot within {ft.NEAREST_WITHIN:g} s "
                           f"of the references ({how})")
    profiles = case_csv(folder, "layer_profiles.csv", ("time_s", "z_over_H", "porosity"))
    files = [parts, links, folder / "layer_profiles.csv"] + extra
    if (folder / "coordination.csv").is_file():
        files.append(folder / "coordination.csv")
    states = {}
    for name in ft.LABELS:
        if name not in picked:
            continue
        t = picked[name]
        particles, contacts = read_polydata(p_files[t]), read_polydata(c_files[t])
        files += [p_files[t], c_files[t]]
        C, zm, zfrom = _counts(folder, particles, contacts, t)
        states[name] = {"time": t, "particles": particles, "contacts": contacts, "profile": _profile(profiles, t),
                        "C": C, "Z_m": zm, "counts_from": zfrom}
    return {"label": label, "how": how, "states": states, "files": files, "initial": _profile(profiles, 0.0)}


def section(particles, contacts):
    """The x-z section of a snapshot at the free particles' mid-y: circles (x, z, r, index) and
    contact segments (x0, z0, x1, z1, index), in X/H and Z/H from the free particles' extent."""
    pts, pd = particles["points"], particles["point_data"]
    r = pd["radius"]
    free = pd["motion"] == 0
    if not free.any():  # a layer of frozen spheres (a test's stack): measure it by all but the plates
        free = pd["motion"] != 2
    if not free.any():
        free = np.ones(len(r), dtype=bool)
    zb, zt = float(np.min(pts[free, 2] - r[free])), float(np.max(pts[free, 2] + r[free]))
    h = zt - zb
    x0 = float(np.min(pts[:, 0] - r))
    yc = 0.5 * (np.min(pts[free, 1]) + np.max(pts[free, 1]))
    dy = pts[:, 1] - yc
    cut = np.abs(dy) < r
    rc = np.sqrt(np.maximum(r[cut] ** 2 - dy[cut] ** 2, 0.0))
    circles = ((pts[cut, 0] - x0) / h, (pts[cut, 2] - zb) / h, rc / h, np.flatnonzero(cut))
    seg = line_segments(contacts)
    d = 2.0 * float(np.mean(r[free]))
    near = (np.abs(seg[:, 0, 1] - yc) < SLAB * d) & (np.abs(seg[:, 1, 1] - yc) < SLAB * d)
    s = seg[near]
    segments = np.stack([(s[:, :, 0] - x0) / h, (s[:, :, 2] - zb) / h], axis=2)
    return {"circles": circles, "segments": segments, "seg_index": np.flatnonzero(near), "H": h}


def _circles(ax, sec, values, cmap, vmin, vmax, motion):
    from matplotlib.collections import EllipseCollection
    x, z, rc, idx = sec["circles"]
    coll = EllipseCollection(2 * rc, 2 * rc, np.zeros_like(rc), units="xy", offsets=np.column_stack([x, z]),
                             transOffset=ax.transData, cmap=cmap, lw=0)
    v = np.asarray(values, dtype=float)[idx].copy()
    v[motion[idx] != 0] = np.nan  # plate members grey
    coll.set_array(np.ma.masked_invalid(v))
    coll.set_clim(vmin, vmax)
    ax.add_collection(coll)
    return coll


def _chains(ax, sec, contacts, lmin, lmax, cmap):
    from matplotlib.collections import LineCollection
    cd = contacts["cell_data"]
    ratio = cd["normal_force_ratio"][sec["seg_index"]]
    log = cd["log10_normal_force_ratio"][sec["seg_index"]]
    keep = ratio > 0
    width = 0.2 + (WIDTH_MAX - 0.2) * np.clip((log[keep] - lmin) / (lmax - lmin), 0, 1)
    lc = LineCollection(sec["segments"][keep], linewidths=width, cmap=cmap)
    lc.set_array(log[keep])
    lc.set_clim(lmin, lmax)
    ax.add_collection(lc)
    return lc, int(keep.sum())


def _map_axes(ax, sec, first_col):
    x, z, rc, _ = sec["circles"]
    ax.set_xlim(0.0, float(np.max(x + rc)) if x.size else 1.0)
    ax.set_ylim(0.0, 1.0)
    ax.set_aspect("equal")
    ax.tick_params(labelsize=6)
    if first_col:
        ax.set_ylabel("$Z/H$", fontsize=7)


def _porosity(ax, initial, profile, name):
    _, z0, n0 = initial
    t, z, n = profile
    ax.plot(n0, z0, "k-", lw=1, label="t = 0")
    ax.plot(n, z, "-", color="tab:blue", lw=1.2, label=f"{name.split('_')[0]}, t = {t:.3g} s")
    ax.set_xlabel("porosity $n$ (-)", fontsize=7)
    ax.set_ylim(0.0, 1.0)
    ax.tick_params(labelsize=6)
    ax.legend(fontsize=5, loc="lower left")
    twin = ax.twiny()
    if len(z0) == len(z):
        twin.plot(n - n0, z, "--", color="tab:red", lw=1)
    twin.set_xlabel("$\\Delta n$ from t = 0 (red, -)", fontsize=6, color="tab:red")
    twin.tick_params(labelsize=5, colors="tab:red")


def draw(cases, out_dir, fmt="png", skipped=()):
    """Figure 4 from plain inputs: cases as load_case gives them. Returns the written paths."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out_dir = pathlib.Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    columns = [(c, n) for c in cases for n in ft.LABELS if n in c["states"]]
    rot = np.concatenate([s["particles"]["point_data"]["rotation"][s["particles"]["point_data"]["motion"] == 0]
                          for c, n in columns for s in [c["states"][n]]])
    rot_max = float(np.percentile(rot, 99)) if rot.size else 1.0
    rot_max = rot_max if rot_max > 0 else 1.0
    fig, axes = plt.subplots(4, len(columns), figsize=(2.6 * len(columns) + 0.8, 8.0), dpi=150, squeeze=False)
    cmaps = {"rot": plt.get_cmap("magma").copy(), "coord": plt.get_cmap("viridis", 11).copy(),
             "force": plt.get_cmap("inferno_r")}
    for cm in (cmaps["rot"], cmaps["coord"]):
        cm.set_bad("0.7")
    handles = [None, None, None]
    notes = []
    for j, (case, name) in enumerate(columns):
        s = case["states"][name]
        sec = section(s["particles"], s["contacts"])
        pd = s["particles"]["point_data"]
        handles[0] = _circles(axes[0][j], sec, pd["rotation"], cmaps["rot"], 0.0, rot_max, pd["motion"])
        handles[1], drawn = _chains(axes[1][j], sec, s["contacts"], -1.0, 1.0, cmaps["force"])
        handles[2] = _circles(axes[2][j], sec, pd["coordination"], cmaps["coord"], -0.5, 10.5, pd["motion"])
        axes[2][j].text(0.02, 0.97, f"C = {s['C']}, $Z_m$ = {s['Z_m']:.2f}", transform=axes[2][j].transAxes,
                        fontsize=6, va="top", bbox={"fc": "white", "alpha": 0.7, "lw": 0})
        for i in range(3):
            _map_axes(axes[i][j], sec, j == 0)
        axes[0][j].set_title(f"{case['label']}\n{name.replace('_', ' ')}, t = {s['time']:.4g} s", fontsize=7)
        axes[2][j].set_xlabel("$X/H$", fontsize=7)
        _porosity(axes[3][j], case["initial"], s["profile"], name)
        if j == 0:
            axes[3][j].set_ylabel("$z/H$", fontsize=7)
        notes.append(f"{case['label']} {name} t = {s['time']:.4g} s: C = {s['C']}, Z_m = {s['Z_m']:.3f} "
                     f"({s['counts_from']}), {drawn} chains drawn, H = {sec['H'] * 1e3:.2f} mm")
    fig.tight_layout(rect=(0, 0, 0.93, 1))
    labels = ("rotation $\\int|\\omega|dt$ (rad)", "$\\log_{10}(F_n/\\langle F_n\\rangle)$",
              "coordination (contacts)")
    for i, (h, text) in enumerate(zip(handles, labels)):
        box = axes[i][-1].get_position()
        cax = fig.add_axes((0.945, box.y0, 0.012, box.height))
        fig.colorbar(h, cax=cax).set_label(text, fontsize=6)
        cax.tick_params(labelsize=5)
    path = out_dir / f"{NAME}.{fmt}"
    fig.savefig(path)
    plt.close(fig)
    hows = "; ".join(f"{c['label']}: {c['how']}" for c in cases)
    caption = (f"Fig. 4: x-z sections (X/H, Z/H) at the mid-plane of writer.vtk's snapshots: particles cut by "
               f"it (section circles) coloured by accumulated rotation (colour limit the 99th percentile, "
               f"{rot_max:.3g} rad), contacts with both ends within {SLAB:g} mean diameters of it as force "
               f"chains (width and colour by log10 F_n/<F_n>, -1..1), particles by coordination (C and Z_m "
               f"in the panel); plate members grey; porosity n(z/H) from layer_profiles.csv at the nearest "
               f"sample with t = 0 and the change. States: {hows}. {' | '.join(notes)}."
               + (f" Left out: {'; '.join(skipped)}." if skipped else ""))
    side = write_caption(path, caption, [str(f) for c in cases for f in c["files"]])
    return [path, side]


def make(study, out_dir, fmt="png"):
    """Figure 4 from the study's T1 and T3 undrained cases at the fastest rate."""
    loaded, skipped = load_each(t1_t3_undrained(study), load_case)
    return draw(loaded, out_dir, fmt, skipped)
