"""Choosing the cases a figure shows: by drainage, stress level (ratio) and rate."""
from figures.study import NothingToPlot


def values(cases, key):
    return sorted({c.key[key] for c in cases if key in c.key})


def ratios_high_to_low(cases):
    """The stress levels present, T1 (0.90) first."""
    return sorted(values(cases, "ratio"), reverse=True)


def drained_first_undrained(cases):
    """The drainages present, undrained first (the paper's left column)."""
    return sorted(values(cases, "top"), key=lambda t: (t != "undrained", t))


def with_top(study, top):
    return [c for c in study.representative_cases() if c.key["top"] == top]


def fastest_rate_cases(study, top):
    """The representative cases (Study.representative_cases: the paper-rate stages' when there are
    any) of one drainage at the fastest rate present, T1 first; NothingToPlot if none."""
    cases = with_top(study, top)
    if not cases:
        raise NothingToPlot(f"no {top} case with ratio, rate and top in the study")
    fastest = max(values(cases, "rate"))
    chosen = [c for c in cases if c.key["rate"] == fastest]
    return sorted(chosen, key=lambda c: -c.key["ratio"])


def one_per_rate(study):
    """One overview case for each rate present (the highest ratio, undrained if there is one)."""
    chosen = {}
    for c in sorted(study.overview_cases(), key=lambda c: (-c.key["ratio"], c.key["top"] != "undrained")):
        chosen.setdefault(c.key["rate"], c)
    return [chosen[r] for r in sorted(chosen)]
