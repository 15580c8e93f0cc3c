"""The pre-, during- and post-failure times of a case, for the figures drawn at those three states
(Figs. 4 and 5).

With failure snapshots (failure_snapshots.json, or rows labelled pre_failure/during_failure/
post_failure) the states are those. Without them the figures fall back on the case's regular
snapshots nearest to reference times from failure.json: the first window's start - LEAD, the
time its drop reached the threshold (detected_time_s, the snapshot triggers' during_failure) and
its end + LAG, or, when the case had no window, the slip onset - LEAD, the onset and
the onset + LAG (the paper's pre/during/post columns from the slip onset)."""
import numpy as np

LABELS = ("pre_failure", "during_failure", "post_failure")
LEAD = LAG = 0.01  # s, the failure snapshots' defaults (docs/snapshot_triggers.md)
#: A regular snapshot stands in for a reference time only this close to it, s.
NEAREST_WITHIN = 0.01


def reference_times(failure):
    """({label: target time}, description) from a parsed failure.json; ({}, reason) if neither a
    window nor a slip onset is there."""
    windows = failure.get("windows") or []
    if windows:
        w = windows[0]
        t0, t1 = float(w["start_time_s"]), float(w["end_time_s"])
        during = float(w.get("detected_time_s", 0.5 * (t0 + t1)))
        return ({"pre_failure": t0 - LEAD, "during_failure": during, "post_failure": t1 + LAG},
                f"first failure window {t0:.4g}-{t1:.4g} s (start - {LEAD:g} s, detected, end + {LAG:g} s)")
    onset = failure.get("slip_onset")
    if isinstance(onset, dict) and onset.get("time_s") is not None:
        t = float(onset["time_s"])
        return ({"pre_failure": t - LEAD, "during_failure": t, "post_failure": t + LAG},
                f"no failure window: slip onset {t:.4g} s - {LEAD:g} s, at, + {LAG:g} s")
    return {}, "no failure window and no slip onset"


def nearest(available, targets, within=NEAREST_WITHIN):
    """{label: time} of the available times nearest each target, those within `within` only."""
    available = np.asarray(sorted(set(float(t) for t in available)))
    out = {}
    if available.size == 0:
        return out
    for label, t in targets.items():
        k = int(np.argmin(np.abs(available - t)))
        if abs(available[k] - t) <= within + 1e-12:
            out[label] = float(available[k])
    return out
