"""Figure 7: (z, t) maps at 0.90 tau_ss, undrained and drained (columns): cumulative dilatancy
D = -eps_v / gamma, excess pore pressure p/E and log10(k_eff/k_ref) (rows), from each case's
layer_profiles.csv (probe.layer_profiles), with the first failure window of failure.json
(probe.shear) boxed, or its slip onset marked when there is no window.

D is meaningless while the plate's shear strain is tiny (it divides by it): samples at times when
|shear_strain| of shear.csv is below MIN_STRAIN are masked (grey) and the caption says so."""
import pathlib

import numpy as np

from .case_files import case_csv, case_json, case_label, fastest, write_caption
from .missing import MissingInput

NAME = "fig7"
MIN_STRAIN = 0.01
FIELDS = (("dilatancy", "cumulative dilatancy $D$ (-)", "RdBu_r", True),
          ("p_over_E", "excess pore pressure $p/E$ (-)", "viridis", False),
          ("log10_k_ratio", "$\\log_{10}(k_{eff}/k_{ref})$ (-)", "PuOr", True))


def load_case(folder, label=""):
    """A case's maps: {"t", "z" (z/H of each bin), field: array (bins, times)}, the shear strain
    at the profile times, the failure reference and the files read."""
    folder = pathlib.Path(folder)
    cols = ("time_s", "bin", "z_over_H") + tuple(f[0] for f in FIELDS)
    prof = case_csv(folder, "layer_profiles.csv", cols)
    if prof["time_s"].size == 0:
        raise MissingInput("probe.layer_profiles", '/probes: {"type": "layer_profiles"}', f"{folder}: no rows")
    shear = case_csv(folder, "shear.csv", ("time_s", "shear_strain"))
    failure = case_json(folder, "failure.json")
    times = np.unique(prof["time_s"])
    bins = np.unique(prof["bin"]).astype(int)
    ti = np.searchsorted(times, prof["time_s"])
    bi = np.searchsorted(bins, prof["bin"].astype(int))
    out = {"t": times, "label": label, "folder": folder,
           "files": [folder / "layer_profiles.csv", folder / "shear.csv", folder / "failure.json"]}
    z = np.full(len(bins), np.nan)
    z[bi] = prof["z_over_H"]
    out["z"] = z
    for name, *_ in FIELDS:
        grid = np.full((len(bins), len(times)), np.nan)
        grid[bi, ti] = prof[name]
        out[name] = grid
    order = np.argsort(shear["time_s"])
    out["strain"] = np.interp(times, shear["time_s"][order], np.abs(shear["shear_strain"][order]))
    windows = failure.get("windows") or []
    out["window"] = (windows[0]["start_time_s"], windows[0]["end_time_s"]) if windows else None
    onset = failure.get("slip_onset")
    out["onset"] = onset.get("time_s") if isinstance(onset, dict) else None
    return out


def _limits(values, symmetric):
    v = values[np.isfinite(values)]
    if v.size == 0:
        return (-1.0, 1.0) if symmetric else (0.0, 1.0)
    if symmetric:
        m = float(np.percentile(np.abs(v), 98)) or 1e-12
        return -m, m
    lo, hi = float(np.percentile(v, 1)), float(np.percentile(v, 99))
    return (lo, hi) if hi > lo else (lo, lo + 1e-12)


def _mark(ax, case):
    import matplotlib.patches as patches
    if case["window"] is not None:
        t0, t1 = case["window"]
        ax.add_patch(patches.Rectangle((t0, 0.0), t1 - t0, 1.0, fill=False, ec="magenta", lw=1.5))
    elif case["onset"] is not None:
        ax.axvline(case["onset"], color="magenta", ls="--", lw=1.2)


def draw(cases, out_dir, fmt="png"):
    """Figure 7 from plain inputs: cases as load_case gives them (one column each). Returns the
    written paths (figure, side-car caption)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out_dir = pathlib.Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    fig, axes = plt.subplots(len(FIELDS), len(cases), figsize=(4.2 * len(cases), 7.8), dpi=150,
                             squeeze=False, sharex="col", sharey=True)
    notes = []
    for j, case in enumerate(cases):
        masked = case["strain"] < MIN_STRAIN
        for i, (name, title, cmap_name, symmetric) in enumerate(FIELDS):
            ax = axes[i][j]
            values = case[name].copy()
            if name == "dilatancy":
                values[:, masked] = np.nan
            cmap = plt.get_cmap(cmap_name).copy()
            cmap.set_bad("0.85")
            lo, hi = _limits(values, symmetric)
            mesh = ax.pcolormesh(case["t"], case["z"], np.ma.masked_invalid(values), cmap=cmap, vmin=lo, vmax=hi,
                                 shading="nearest")
            fig.colorbar(mesh, ax=ax, fraction=0.05, pad=0.02).set_label(title, fontsize=7)
            _mark(ax, case)
            ax.set_ylim(0.0, 1.0)
            if i == 0:
                ax.set_title(case["label"], fontsize=9)
            if j == 0:
                ax.set_ylabel("$z/H$ (-)")
            if i == len(FIELDS) - 1:
                ax.set_xlabel("time $t$ (s)")
        ref = (f"window {case['window'][0]:.4g}-{case['window'][1]:.4g} s boxed" if case["window"] else
               f"no failure window: slip onset {case['onset']:.4g} s dashed" if case["onset"] is not None else
               "no failure window and no slip onset")
        first = case["t"][~masked][0] if (~masked).any() else None
        notes.append(f"{case['label']}: {ref}; D masked before t = {first:.4g} s" if first is not None else
                     f"{case['label']}: {ref}; D masked throughout (plate shear strain < {MIN_STRAIN})")
    fig.tight_layout()
    path = out_dir / f"{NAME}.{fmt}"
    fig.savefig(path)
    plt.close(fig)
    caption = (f"Fig. 7: (z, t) maps at 0.90 tau_ss ({', '.join(c['label'] for c in cases)}): cumulative "
               f"dilatancy D = -eps_v/gamma (grey where the plate's |shear strain| from shear.csv is below "
               f"{MIN_STRAIN}, where D is meaningless), excess pore pressure p/E and log10(k_eff/k_ref) from "
               f"layer_profiles.csv; colour limits at the 98th percentile of |value| (D, k) or the 1st-99th "
               f"(p/E). {'; '.join(notes)}.")
    side = write_caption(path, caption, [f for c in cases for f in c["files"]])
    return [path, side]


def pick_cases(study, ratio=0.9):
    """The representative cases (the paper-rate stages' if any) at `ratio`, undrained then drained,
    each at the fastest rate there is."""
    cases = study.representative_cases()
    return [c for c in (fastest(cases, ratio, top) for top in ("undrained", "drained")) if c is not None]


def make(study, out_dir, fmt="png"):
    """Figure 7 from the study's 0.90 tau_ss cases at the fastest rate, undrained and drained."""
    chosen = pick_cases(study)
    if not chosen:
        raise MissingInput("study", "the pressurization cases at ratio 0.9", "no such case in the study")
    return draw([load_case(c.folder, case_label(c)) for c in chosen], out_dir, fmt)
