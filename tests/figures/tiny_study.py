"""A tiny synthetic study output folder in the formats `quicksand study` and the probes write
(docs/studies.md, docs/plugins/probe/*.md, docs/plugins/writer/pressure_slice.md): a calibration
stage of three normal stresses with its mohr_coulomb.json, and a pressurization stage of
2 rates x 3 ratios x 2 drainages whose mu_app rises, peaks and drops (one failure window in the
undrained R3 cases, none in the drained ones). The undrained R3 T1 case has an x-z pressure slice;
the others only its header, as a run without a failure window writes it."""
import csv
import json
import math
import os

RATES = [462, 3360]
RATIOS = [0.9, 0.68, 0.46]
TOPS = ["drained", "undrained"]
SIGMA_N = 20000.0
TAU_SS = 7500.0
SAMPLES = 60
DT = 0.001


def write_csv(path, header, rows):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(rows)


def write_json(path, value):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        json.dump(value, f, indent=2)


def mu_at(k, ratio, has_window):
    """A rise to a peak at sample 40, then a drop of 0.03 (with a window) or a plateau."""
    base = 0.3 + 0.1 * ratio
    if k <= 40:
        return base + 0.002 * k
    return base + 0.08 - (0.003 * (k - 40) if has_window and k <= 50 else (0.03 if has_window else 0.0))


def calibration(root):
    cases = []
    for sigma in (10000.0, 20000.0, 30000.0):
        tau = 1900.0 + 0.28 * sigma
        rows = [[k * DT, tau * (1 - math.exp(-k / 5)), sigma, 0, 0, 0, 0.28] for k in range(SAMPLES)]
        write_csv(os.path.join(root, "calibration", f"sigma_n-{sigma:.0f}", "shear.csv"),
                  ["time_s", "tau_Pa", "sigma_n_Pa", "p_base_Pa", "p_mean_Pa", "p_top_Pa", "mu_app"], rows)
        cases.append({"case": f"sigma_n-{sigma:.0f}", "sigma_n_Pa": sigma, "tau_ss_Pa": tau, "tau_sd_Pa": 50.0})
    write_json(os.path.join(root, "calibration", "mohr_coulomb.json"),
               {"cases": cases, "cohesion_Pa": 1900.0, "mu_mc": 0.28, "r2": 1.0})
    return [c["case"] for c in cases]


def resolved(rate, ratio, top):
    return {
        "domain": {"lower": [0, 0, 0], "upper": [0.005, 0.005, 0.01], "periodic": [True, True, False]},
        "plates": [{"name": "bottom", "region": {"lower": [-1, -1, -1], "upper": [1, 1, 0.001]}},
                   {"name": "top", "region": {"lower": [-1, -1, 0.007], "upper": [1, 1, 1]}}],
        "fluid": {"top": top},
        "controllers": [
            {"type": "servo_normal_stress", "plate": "top", "stress": {"type": "constant", "value": SIGMA_N}},
            {"type": "shear_stress", "plate": "top", "stress": {"type": "constant", "value": ratio * TAU_SS}},
            {"type": "pore_pressure", "pressure": {"type": "ramp", "rate": rate * 50.0, "start": 0.01}}],
        "writers": [{"type": "pressure_slice", "material": "glass",
                     "failure_snapshots": {"lead": 0.005, "lag": 0.005}}],
    }


def failure(has_window, ratio):
    windows = []
    if has_window:
        windows.append({"start_time_s": 40 * DT, "end_time_s": 50 * DT, "mu_app_start": mu_at(40, ratio, True),
                        "mu_app_end": mu_at(50, ratio, True), "friction_drop": 0.03, "closed": True,
                        "porosity_min": 0.41 + 0.0001 * 40, "porosity_max": 0.41 + 0.0001 * 50})
    return {"failed": has_window, "pressure": "mean",
            "slip_onset": {"time_s": 42 * DT, "p_Pa": 5000.0, "mu_app": mu_at(42, ratio, has_window),
                           "speed_m_s": 0.01},
            "windows": windows}


def pressurization_case(folder, rate, ratio, top):
    has_window = top == "undrained" and rate == max(RATES)
    times = [k * DT for k in range(SAMPLES)]
    p_base = [rate * 50.0 * max(0.0, t - 0.01) for t in times]
    mu = [mu_at(k, ratio, has_window) for k in range(SAMPLES)]
    write_csv(os.path.join(folder, "shear.csv"),
              ["time_s", "tau_Pa", "sigma_n_Pa", "p_base_Pa", "p_mean_Pa", "mu_app", "thickness_m", "porosity"],
              [[t, ratio * TAU_SS, SIGMA_N, p, p / 2, m, 0.0055, 0.41] for t, p, m in zip(times, p_base, mu)])
    write_csv(os.path.join(folder, "coordination.csv"), ["time_s", "particles", "contacts", "Z", "Z_m", "rattlers"],
              [[t, 100, 200, 4.0, 4.6 - 0.3 * ratio - 0.002 * k, 5] for k, t in enumerate(times)])
    write_csv(os.path.join(folder, "rheology.csv"),
              ["time_s", "shear_rate_1_s", "slip_velocity_m_s", "thickness_m", "P_prime_Pa", "mu_app",
               "viscous_number", "inertial_number", "stokes_number", "porosity"],
              [[t, 0, 1e-4 * math.exp(k / 8), 0.0055, SIGMA_N, m, 1e-8, 1e-4, 1, 0.41 + 0.0001 * k]
               for k, (t, m) in enumerate(zip(times, mu))])
    write_csv(os.path.join(folder, "layer_profiles.csv"), ["time_s", "bin", "z_over_H", "pressure_Pa", "p_over_E"],
              [[t, b, (b + 0.5) / 5, p * (1 - b / 10), p * (1 - b / 10) / 1e8]
               for t, p in zip(times, p_base) for b in range(5)])
    slices = [] if not (has_window and ratio == max(RATIOS)) else [
        [t, ix, iz, 0.0005 + 0.001 * ix, 0.0015 + 0.001 * iz, (iz + 0.5) / 5, p * (1 - iz / 10) + 10 * ix,
         (p * (1 - iz / 10) + 10 * ix) / 1e8]
        for t, p in zip(times[35:56:5], p_base[35:56:5]) for iz in range(5) for ix in range(5)]
    write_csv(os.path.join(folder, "pressure_slice.csv"),
              ["time_s", "ix", "iz", "x_m", "z_m", "z_over_H", "pressure_Pa", "p_over_E"], slices)
    write_json(os.path.join(folder, "failure.json"), failure(has_window, ratio))
    write_json(os.path.join(folder, "resolved.json"), resolved(rate, ratio, top))


def write_study(root):
    """Writes the study under root; returns the pressurization case names."""
    rows = [["calibration", name, "completed"] for name in calibration(root)]
    names = []
    for rate in RATES:
        for ratio in RATIOS:
            for top in TOPS:
                name = f"rate-{rate}_ratio-{ratio:g}_top-{top}"
                pressurization_case(os.path.join(root, "pressurization", name), rate, ratio, top)
                rows.append(["pressurization", name, "completed"])
                names.append(name)
    write_csv(os.path.join(root, "summary.csv"), ["stage", "case", "status"], rows)
    return names
