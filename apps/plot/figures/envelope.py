"""The Mohr-Coulomb calibration of a study: tau_ss points and the fit tau = c + mu_MC sigma_n.

From STAGE/mohr_coulomb.json when the study wrote one (docs/studies.md); otherwise from the
calibration cases' shear.csv, tau_ss and sigma_n the mean (and tau's standard deviation) over the
second half of the samples, fitted by least squares when there are two normal stresses or more.
"""
import os

import numpy as np

from figures.study import MissingInput, NothingToPlot


def calibration_stages(study):
    """Stages with a mohr_coulomb.json, else stages whose cases vary sigma_n only."""
    with_fit = [s for s in study.stages() if os.path.exists(os.path.join(study.root, s, "mohr_coulomb.json"))]
    if with_fit:
        return with_fit, True
    plain = [s for s in study.stages() if study.cases(s) and all("sigma_n" in c.key and "ratio" not in c.key
                                                                  for c in study.cases(s))]
    return plain, False


def steady_state(case):
    """(sigma_n, tau_ss, sd) in Pa over the second half of the case's shear.csv."""
    shear = case.csv("shear.csv")
    half = len(shear["time_s"]) // 2
    return (float(np.mean(shear["sigma_n_Pa"][half:])), float(np.mean(shear["tau_Pa"][half:])),
            float(np.std(shear["tau_Pa"][half:])))


def least_squares(points):
    sigma, tau = np.array([p[0] for p in points]), np.array([p[1] for p in points])
    mu, c = np.polyfit(sigma, tau, 1)
    residual = tau - (c + mu * sigma)
    r2 = 1 - np.sum(residual ** 2) / np.sum((tau - tau.mean()) ** 2)
    return {"cohesion_Pa": float(c), "mu_mc": float(mu), "r2": float(r2)}


def calibration(study):
    """(points [(sigma_n, tau_ss, sd) Pa], fit dict or None, a phrase naming the source)."""
    stages, has_fit = calibration_stages(study)
    if not stages:
        raise NothingToPlot("no calibration stage (a stage with mohr_coulomb.json or sigma_n cases)")
    if has_fit:
        fit = study.json(os.path.join(stages[0], "mohr_coulomb.json"))
        points = [(c["sigma_n_Pa"], c["tau_ss_Pa"], c["tau_sd_Pa"]) for c in fit["cases"]]
        return points, fit, f"{stages[0]}/mohr_coulomb.json"
    cases = study.cases(stages[0])
    if not cases:
        raise MissingInput(os.path.join(stages[0], "mohr_coulomb.json"))
    points = [steady_state(c) for c in cases]
    if len({round(p[0]) for p in points}) < 2:
        return points, None, "shear.csv's second half; one normal stress, so no fit"
    return points, least_squares(points), "shear.csv's second half, fitted here"
