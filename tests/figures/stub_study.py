"""A minimal stand-in for the figures framework's study object (study_data.py), for testing the
figure modules alone: cases(stage), overview_cases() and representative_cases() over case folders named like a study's output,
rate-3360_ratio-0.9_top-undrained."""
import pathlib
import re

RATES = {462: "R1", 798: "R2", 3360: "R3"}
RATIOS = {0.9: "T1", 0.68: "T2", 0.46: "T3"}


class StubCase:
    def __init__(self, folder):
        self.folder = pathlib.Path(folder)
        m = re.fullmatch(r"rate-([0-9.]+)_ratio-([0-9.]+)_top-(\w+)", self.folder.name)
        if not m:
            raise ValueError(f"not a pressurization case folder: {folder}")
        rate, ratio = float(m.group(1)), float(m.group(2))
        self.key = {"rate": int(rate) if rate.is_integer() else rate, "ratio": ratio, "top": m.group(3)}
        self.label = (f"{RATES.get(int(rate), f'rate {rate:g}')} {RATIOS.get(round(ratio, 2), f'ratio {ratio:g}')} "
                      f"{m.group(3)}")


class StubStudy:
    """cases(stage=...), overview_cases() and representative_cases() give the case folders given
    to it (any stage name)."""

    def __init__(self, folders):
        self._cases = [StubCase(f) for f in folders]

    def cases(self, stage="pressurization"):
        return list(self._cases)

    overview_cases = representative_cases = lambda self: list(self._cases)
