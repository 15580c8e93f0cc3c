"""Reading a case's output files for the figures, and writing a figure's side-car caption.

A missing file raises MissingInput naming the probe or writer that writes it and the case key
that adds it, so the figures' framework can say what to add instead of printing a traceback."""
import csv
import json
import pathlib

import numpy as np

from .missing import MissingInput

#: Which probe or writer writes each file of a case's output folder, and the case key adding it.
PRODUCERS = {
    "rheology.csv": ("probe.rheology", '/probes: {"type": "rheology"}'),
    "layer_profiles.csv": ("probe.layer_profiles", '/probes: {"type": "layer_profiles"}'),
    "shear.csv": ("probe.shear", '/probes: {"type": "shear"}'),
    "failure.json": ("probe.shear", '/probes: {"type": "shear"}'),
    "fabric.csv": ("probe.fabric", '/probes: {"type": "fabric"}'),
    "fabric_histogram.csv": ("probe.fabric", '/probes: {"type": "fabric"} with histogram_bins > 0'),
    "coordination.csv": ("probe.coordination", '/probes: {"type": "coordination"}'),
    "particles.pvd": ("writer.vtk", '/writers: {"type": "vtk"}'),
    "contacts.pvd": ("writer.vtk", '/writers: {"type": "vtk", "contacts": true}'),
    "failure_snapshots.json": ("writer.vtk", '/writers/N/failure_snapshots: {"lead": 0.01, "lag": 0.01}'),
}


def need(folder, name):
    """The path of file `name` in case folder `folder`; MissingInput when it does not exist."""
    path = pathlib.Path(folder) / name
    if not path.parent.is_dir():
        raise MissingInput("study", "run this case", f"no folder {path.parent} (not run yet?)")
    if not path.is_file():
        probe, key = PRODUCERS.get(name, ("(unknown)", name))
        raise MissingInput(probe, key, f"no {path}")
    return path


def read_csv(path, text_columns=("label",)):
    """A CSV with a header as a dict of column -> numpy array (float, or str for text_columns).
    An empty file (header only) gives empty arrays. A row with another number of fields (the
    last line of a file being written) is left out, and a value that is not a number is NaN."""
    with open(path, newline="") as f:
        reader = csv.reader(f)
        header = next(reader, None)
        if header is None:
            return {}
        rows = [r for r in reader if len(r) == len(header)]
    out = {}
    for j, name in enumerate(header):
        values = [r[j] for r in rows]
        out[name] = np.array(values, dtype=str) if name in text_columns else np.array([_number(v) for v in values])
    return out


def _number(text):
    try:
        return float(text)
    except ValueError:
        return np.nan


def case_csv(folder, name, columns=()):
    """read_csv of `name` in case folder `folder`, checking it has `columns` (MissingInput)."""
    path = need(folder, name)
    data = read_csv(path)
    absent = [c for c in columns if c not in data]
    if absent:
        probe, key = PRODUCERS.get(name, ("(unknown)", name))
        raise MissingInput(probe, key, f"{path} has no column {', '.join(absent)} (an older probe?)")
    return data


def case_json(folder, name):
    """The parsed JSON file `name` of case folder `folder` (MissingInput when absent)."""
    with open(need(folder, name)) as f:
        return json.load(f)


def write_caption(figure_path, caption, inputs):
    """Writes `<figure>.txt` beside figure_path: the caption line, then 'inputs:' and one input
    file a line. Returns the side-car's path."""
    figure_path = pathlib.Path(figure_path)
    side = figure_path.with_suffix(".txt")
    # The framework's side-car (output.py): "NAME: caption", the inputs, a PNG's "size: W x H px".
    lines = [f"{figure_path.stem}: {caption.strip()}", "inputs:"] + [f"  {p}" for p in inputs]
    size = png_size(figure_path)
    if size:
        lines.append(f"size: {size[0]} x {size[1]} px")
    side.write_text("\n".join(lines) + "\n")
    return side


def png_size(path):
    """(width, height) from a PNG's IHDR chunk, or None for any other file."""
    with open(path, "rb") as f:
        head = f.read(24)
    if head[:8] != b"\x89PNG\r\n\x1a\n" or head[12:16] != b"IHDR":
        return None
    return int.from_bytes(head[16:20], "big"), int.from_bytes(head[20:24], "big")


def case_label(case):
    """The paper's label of a case (R1-R3 for 462/798/3360 Pa/s, T1-T3 for 0.90/0.68/0.46)."""
    label = getattr(case, "label", None)
    if label:
        return label
    key = getattr(case, "key", {}) or {}
    rates = {462: "R1", 798: "R2", 3360: "R3"}
    ratios = {0.9: "T1", 0.68: "T2", 0.46: "T3"}
    r = rates.get(int(round(float(key.get("rate", 0)))), f"rate {key.get('rate')}")
    t = ratios.get(round(float(key.get("ratio", 0)), 2), f"ratio {key.get('ratio')}")
    return f"{r} {t} {key.get('top', '')}".strip()


def configured(folder, family, type_name):
    """(index, entry) of the first `type_name` model of `family` ("writers", "probes") in the
    case's resolved.json, or (None, None) when it has none (or no resolved.json)."""
    path = pathlib.Path(folder) / "resolved.json"
    if not path.is_file():
        return None, None
    with open(path) as f:
        entries = json.load(f).get(family) or []
    for k, e in enumerate(entries):
        if isinstance(e, dict) and e.get("type") == type_name:
            return k, e
    return None, None


def fastest(cases, ratio, top):
    """The case at shear-stress ratio `ratio` with top boundary `top` at the fastest rate, or None."""
    same = [c for c in cases if abs(float(c.key.get("ratio", -1)) - ratio) < 1e-6
            and str(c.key.get("top", "")).lower() == top]
    return max(same, key=lambda c: float(c.key.get("rate", 0))) if same else None


def t1_t3_undrained(study):
    """The paper's cases of Figs. 4 and 5: T1 and T3 (0.90 and 0.46 tau_ss), undrained, each at the
    fastest rate there is among the representative cases (the paper-rate stages' if any)."""
    cases = study.representative_cases()
    return [c for c in (fastest(cases, r, "undrained") for r in (0.9, 0.46)) if c is not None]


def load_each(cases, load_case):
    """load_case(folder, label) of each case: (the loaded ones, a note for each left out). Raises
    the first MissingInput when none loads."""
    loaded, skipped, first = [], [], None
    for c in cases:
        try:
            loaded.append(load_case(c.folder, case_label(c)))
        except MissingInput as e:
            skipped.append(f"{case_label(c)} ({e})")
            first = first or e
    if not loaded:
        raise first or MissingInput("study", "the undrained pressurization cases at ratios 0.9 and 0.46",
                                    "no such case in the study")
    return loaded, skipped
