"""A study's output folder as the figures read it.

The API a figure module uses (`make(study, out_dir, fmt)` receives a `Study`):

    study.root                  the output folder of `quicksand study` (holds summary.csv)
    study.stages()              stage names in the order of summary.csv (or of the folders)
    study.cases(stage)          the stage's cases (list of Case), in summary.csv order
    study.failure_cases()       cases whose key has ratio, rate and top (every pressurization stage)
    study.overview_cases()      those of the 18-run overview (the stages not named paper_rate*)
    study.representative_cases()  for each drainage, the cases of the paper-rate stages (paper_rate*,
                                the paper's own rate, run past failure) when the study has some,
                                else the overview's: the cases of Figs. 2-7
    study.json(relative_path)   a JSON file under root (recorded as read), or MissingInput
    study.files_read()          the files read since study.start_figure(), relative to root

    case.stage, case.name       e.g. "pressurization", "rate-3360_ratio-0.9_top-undrained"
    case.key                    the matrix values: {"ratio": 0.9, "rate": 3360.0, "top": "undrained"}
    case.folder                 the case's output folder (absolute path)
    case.label                  the paper's label, "R3 T1 undrained" (R1-R3: 462/798/3360 Pa/s,
                                T1-T3: 0.90/0.68/0.46 tau_ss; other values as "rate 1000"), with
                                " (paper rate)" for a case of a paper-rate stage
    case.csv(name)              {column: numpy array} of CASE/name, or MissingInput when the file is
                                absent or has no rows (the probe that writes it and the key to add);
                                a column it lacks raises MissingColumn (a MissingInput)
    case.json(name)             a JSON file of the case (failure.json, resolved.json), or MissingInput
    case.has(name)              whether CASE/name exists

Beside it: figures.selection picks cases (fastest_rate_cases(study, top), one_per_rate(study),
ratios_high_to_low(cases), drained_first_undrained(cases)); figures.output writes a figure and its
side-car (new_figure, write_figure, shade_windows, the colours of R1-R3 and T1-T3).

A figure that cannot be drawn raises MissingInput (an input absent) or NothingToPlot (no case of
the kind it needs); the CLI prints either as one line, never a traceback.
"""
import csv
import json
import math
import os
import re
import sys

import numpy as np

from figures.sources import source_of

RATE_LABELS = {462.0: "R1", 798.0: "R2", 3360.0: "R3"}
RATIO_LABELS = {0.90: "T1", 0.68: "T2", 0.46: "T3"}
#: Stages whose names start so run the paper's own rate past failure (docs/studies.md).
PAPER_RATE_STAGE = "paper_rate"


def is_paper_rate(stage):
    return stage.startswith(PAPER_RATE_STAGE)


class MissingInput(Exception):
    """An input file is absent or has no rows: names it, the probe that writes it and the key to add."""

    def __init__(self, path, case_name=None, empty=False):
        self.path = path
        self.case_name = case_name
        self.probe, self.key_to_add = source_of(os.path.basename(path))
        state = "has no rows" if empty else "is missing"
        where = f" to the case file of {case_name}" if case_name else ""
        super().__init__(f"{path} {state}: it is written by {self.probe}; add {self.key_to_add}{where}")


class MissingColumn(MissingInput):
    """An input file lacks a column a figure reads (an older or differently configured probe)."""

    def __init__(self, path, column, case_name=None, present=()):
        super().__init__(path, case_name)
        has = f"; it has {', '.join(present)}" if present else ""
        self.args = (f"{path} has no column {column!r}{has}: it is written by {self.probe} "
                     f"(docs/plugins/{self.probe.replace('.', '/')}.md lists its columns)",)


class Columns(dict):
    """A CSV's columns by name; a missing name raises MissingColumn instead of KeyError."""

    def __init__(self, columns, path, case_name):
        super().__init__(columns)
        self.path, self.case_name = path, case_name

    def __missing__(self, column):
        raise MissingColumn(self.path, column, self.case_name, list(self))


class NothingToPlot(Exception):
    """The study has no case of the kind a figure needs."""


def number_or_text(text):
    try:
        return float(text)
    except (TypeError, ValueError):
        return text


def parse_case_name(name):
    """'rate-3360_ratio-0.9_top-drained' -> {'rate': 3360.0, 'ratio': 0.9, 'top': 'drained'}."""
    pairs = re.findall(r"([A-Za-z][A-Za-z0-9_]*?)-([^_]+)(?:_|$)", name)
    return {k: number_or_text(v) for k, v in pairs}


def rate_label(rate):
    for value, label in RATE_LABELS.items():
        if isinstance(rate, float) and math.isclose(rate, value, rel_tol=1e-6):
            return label
    return f"rate {rate:g}" if isinstance(rate, float) else f"rate {rate}"


def ratio_label(ratio):
    for value, label in RATIO_LABELS.items():
        if isinstance(ratio, float) and math.isclose(ratio, value, abs_tol=1e-6):
            return label
    return f"{ratio:g} tau_ss" if isinstance(ratio, float) else f"ratio {ratio}"


def case_label(key):
    parts = []
    if "rate" in key:
        parts.append(rate_label(key["rate"]))
    if "ratio" in key:
        parts.append(ratio_label(key["ratio"]))
    if "top" in key:
        parts.append(str(key["top"]))
    if "sigma_n" in key:
        sigma = key["sigma_n"]
        parts.append(f"sigma_n = {sigma / 1e3:g} kPa" if isinstance(sigma, float) else f"sigma_n {sigma}")
    return " ".join(parts) or "case"


def read_columns(path):
    """The CSV's columns as float arrays (non-numbers become NaN); an empty dict when it has no rows."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if len(rows) < 2:
        return {}
    header, body = rows[0], [r for r in rows[1:] if len(r) == len(rows[0])]
    columns = {}
    for j, name in enumerate(header):
        columns[name] = np.array([as_float(r[j]) for r in body])
    return columns


def as_float(text):
    try:
        return float(text)
    except ValueError:
        return math.nan


class Case:
    """One case's output folder (see the module docstring)."""

    def __init__(self, study, stage, name, key):
        self.study = study
        self.stage = stage
        self.name = name
        self.key = key
        self.folder = os.path.join(study.root, stage, name)
        self.label = case_label(key) + (" (paper rate)" if is_paper_rate(stage) else "")
        self._csv = {}

    def path(self, name):
        return os.path.join(self.folder, name)

    def has(self, name):
        return os.path.exists(self.path(name))

    def csv(self, name):
        if name not in self._csv:
            path = self.path(name)
            if not os.path.exists(path):
                raise MissingInput(self.study.relative(path), self.name)
            self._csv[name] = Columns(read_columns(path), self.study.relative(path), self.name)
        self.study.record(self.path(name))
        if not self._csv[name]:
            raise MissingInput(self.study.relative(self.path(name)), self.name, empty=True)
        return self._csv[name]

    def json(self, name):
        return self.study.json(os.path.join(self.stage, self.name, name))


def open_study(path, command):
    """The Study of the output folder `path`, or None after a line on stderr (prefixed by
    `command`) saying that `path` is not a folder."""
    if not os.path.isdir(path):
        print(f"{command}: {path} is not a folder (the output folder of `quicksand study`)", file=sys.stderr)
        return None
    return Study(path)


class Study:
    """A study's output folder (see the module docstring)."""

    def __init__(self, root):
        self.root = os.path.abspath(root)
        self._read = []
        self._cases = self._find_cases()

    def _find_cases(self):
        summary = os.path.join(self.root, "summary.csv")
        cases = {}
        if os.path.exists(summary):
            with open(summary, newline="") as f:
                for row in csv.DictReader(f):
                    cases.setdefault(row["stage"], []).append(row["case"])
        else:
            for stage in sorted(os.listdir(self.root)):
                folder = os.path.join(self.root, stage)
                if os.path.isdir(folder):
                    cases[stage] = sorted(n for n in os.listdir(folder) if os.path.isdir(os.path.join(folder, n)))
        return {stage: [Case(self, stage, n, parse_case_name(n)) for n in names
                        if os.path.isdir(os.path.join(self.root, stage, n))]
                for stage, names in cases.items()}

    def stages(self):
        return list(self._cases)

    def cases(self, stage):
        return list(self._cases.get(stage, []))

    def failure_cases(self):
        return [c for stage in self._cases for c in self._cases[stage]
                if all(k in c.key for k in ("ratio", "rate", "top"))]

    def overview_cases(self):
        return [c for c in self.failure_cases() if not is_paper_rate(c.stage)]

    def representative_cases(self):
        chosen = []
        for top in dict.fromkeys(c.key["top"] for c in self.failure_cases()):
            same = [c for c in self.failure_cases() if c.key["top"] == top]
            chosen += [c for c in same if is_paper_rate(c.stage)] or [c for c in same if not is_paper_rate(c.stage)]
        return chosen

    def relative(self, path):
        return os.path.relpath(path, self.root)

    def record(self, path):
        relative = self.relative(path)
        if relative not in self._read:
            self._read.append(relative)

    def json(self, relative_path):
        path = os.path.join(self.root, relative_path)
        if not os.path.exists(path):
            raise MissingInput(relative_path)
        self.record(path)
        with open(path) as f:
            return json.load(f)

    def start_figure(self):
        self._read = []

    def files_read(self):
        return list(self._read)
