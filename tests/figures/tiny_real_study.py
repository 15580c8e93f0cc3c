"""The files of a tiny real study for `quicksand study` (seconds of wall time): a plate on a frozen
4 x 4 x 6 stack of 1 mm spheres (as tests/cli/study_test.cpp), calibrated by Mohr-Coulomb at two
normal stresses, then held at 0.90 and 0.46 tau_ss under a basal pore-pressure ramp, drained and
undrained, with the probes and the writer the figures read (shear, coordination, rheology,
layer_profiles, pressure_slice every sample)."""
import json
import os

SIGMA_N = 10000


def stack(duration, controllers):
    return {
        "run": {"duration": duration, "gravity": [0, 0, 0], "output": {"progress": "none", "every": 2e-4}},
        "domain": {"lower": [0, 0, 0], "upper": [0.004, 0.004, 0.02], "periodic": [True, True, False]},
        "materials": {"glass": {"density": 2500, "youngs_modulus": 1e8, "poisson_ratio": 0.23, "restitution": 0.5}},
        "plates": [{"name": "bottom", "region": {"lower": [-1, -1, -1], "upper": [1, 1, 1e-3]}},
                   {"name": "top", "region": {"lower": [-1, -1, 5e-3], "upper": [1, 1, 1]}}],
        "sources": [{"type": "lattice", "material": "glass", "diameter": 1e-3, "counts": [4, 4, 6], "frozen": True}],
        "contact": {"type": "hertz_mindlin"},
        "controllers": controllers,
        "probes": [{"type": "shear", "plate": "top", "bottom": "bottom", "every": 1e-4}],
    }


def servo(stress):
    return {"type": "servo_normal_stress", "plate": "top", "stress": {"type": "constant", "value": stress}}


def calibration_case():
    return stack(0.003, [servo(SIGMA_N), {"type": "shear_velocity", "plate": "top",
                                          "velocity": {"type": "constant", "value": 0.01}}])


def pressurization_case():
    hold = {"type": "shear_stress", "plate": "top", "stress": {"type": "constant", "value": 0}}
    ramp = {"type": "pore_pressure", "pressure": {"type": "ramp", "rate": 1e6, "start": 5e-4}}
    case = stack(0.003, [servo(SIGMA_N), hold, ramp])
    case["grid"] = {"cell_size": 0.001, "bottom": {"plate": "bottom"}, "top": {"plate": "top"}}
    case["fluid"] = {"type": "darcy_compressible", "top": "undrained"}
    case["coupling"] = {"type": "smoothed"}
    case["probes"] += [{"type": "coordination"},
                       {"type": "rheology", "plate": "top", "bottom": "bottom"},
                       {"type": "layer_profiles", "plate": "top", "bottom": "bottom", "material": "glass"},
                       {"type": "fabric", "histogram_bins": 12}]
    case["writers"] = [{"type": "pressure_slice", "material": "glass", "every": 5e-4},
                       {"type": "vtk", "every": 5e-4, "fluid": False}]
    return case


def study_file():
    return {"jobs": 2, "stages": [
        {"name": "calibration", "case": "calibrate.json", "matrix": {"sigma_n": [5000, 10000]},
         "set": {"/controllers/0/stress/value": "= sigma_n"}, "mohr_coulomb": True},
        {"name": "pressurization", "case": "pressurize.json",
         "matrix": {"ratio": [0.9, 0.46], "rate": [3360], "top": ["drained", "undrained"]},
         "set": {"/controllers/1/stress/value": f"= ratio * tau_ss({SIGMA_N})", "/fluid/top": "${top}"}}]}


def write_study_files(folder):
    """Writes study.json and its two case files into folder; returns the study file's path."""
    os.makedirs(folder, exist_ok=True)
    for name, value in (("calibrate.json", calibration_case()), ("pressurize.json", pressurization_case()),
                        ("study.json", study_file())):
        with open(os.path.join(folder, name), "w") as f:
            json.dump(value, f, indent=2)
    return os.path.join(folder, "study.json")


if __name__ == "__main__":
    import sys
    print(write_study_files(sys.argv[1]))
