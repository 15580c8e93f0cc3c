"""Fig. 1, set-up and calibration: (a) the layer between its plates, a schematic drawn from a
pressurization case's resolved.json; (b) the Mohr-Coulomb envelope, tau_ss points and the fit,
with the stress levels T1-T3 on it; (c) sigma_n and tau against time in one stress-controlled case;
(d) the basal pore-pressure ramps of each rate against time."""
import numpy as np
from matplotlib.patches import Rectangle

from figures import envelope
from figures.output import RATE_COLOURS, RATIO_COLOURS, label_panel, new_figure, write_figure
from figures.selection import one_per_rate
from figures.study import NothingToPlot, rate_label, ratio_label


def controller(resolved, kind):
    return next((c for c in resolved.get("controllers", []) if c.get("type") == kind), None)


def plate_gap(resolved):
    """(z of the bottom plate's top, z of the top plate's bottom), m, from the plates' regions."""
    plates = {p["name"]: p["region"] for p in resolved.get("plates", [])}
    if "bottom" not in plates or "top" not in plates:
        raise NothingToPlot("resolved.json has no plates named bottom and top")
    return plates["bottom"]["upper"][2], plates["top"]["lower"][2]


def draw_schematic(ax, resolved, top, thickness_m):
    lower, upper = resolved["domain"]["lower"], resolved["domain"]["upper"]
    length_mm = (upper[0] - lower[0]) * 1e3
    width_mm = (upper[1] - lower[1]) * 1e3
    z0, z1 = (v * 1e3 for v in plate_gap(resolved))
    band = 0.15 * (z1 - z0)
    ax.add_patch(Rectangle((0, z0 - band), length_mm, band, color="0.5"))
    ax.add_patch(Rectangle((0, z1), length_mm, band, color="0.5"))
    ax.add_patch(Rectangle((0, z0), length_mm, z1 - z0, color="tan", alpha=0.6))
    mid = length_mm / 2
    ax.annotate("", (mid, z1 + band), (mid, z1 + 3 * band), arrowprops=dict(arrowstyle="->"))
    ax.text(mid + 0.5, z1 + 2.2 * band, "sigma_n", fontsize=8)
    ax.annotate("", (0.8 * length_mm, z1 + 0.5 * band), (0.55 * length_mm, z1 + 0.5 * band),
                arrowprops=dict(arrowstyle="->"))
    ax.text(0.82 * length_mm, z1 + 0.3 * band, "tau", fontsize=8)
    ax.annotate("", (mid, z0 + 2 * band), (mid, z0 - band), arrowprops=dict(arrowstyle="->", color="tab:blue"))
    ax.text(mid + 0.5, z0 + 0.2 * band, "p_base(t)", fontsize=8, color="tab:blue")
    ax.text(0.02 * length_mm, z1 - 0.8 * band, f"top: {top}", fontsize=8)
    ax.set_xlim(-0.05 * length_mm, 1.05 * length_mm)
    ax.set_ylim(z0 - 2 * band, z1 + 4 * band)
    ax.set_xlabel("x (mm), periodic")
    ax.set_ylabel("z (mm)")
    ax.set_title(f"L = {length_mm:.1f} mm, W = {width_mm:.1f} mm, plate gap {z1 - z0:.1f} mm, "
                 f"H = {thickness_m * 1e3:.2f} mm at t = 0", fontsize=8)


def stress_levels(cases):
    """(ratio, sigma_n Pa, tau Pa) of each stress level, from the cases' resolved controllers."""
    levels = {}
    for c in cases:
        resolved = c.json("resolved.json")
        normal, shear = controller(resolved, "servo_normal_stress"), controller(resolved, "shear_stress")
        if normal and shear and normal["stress"].get("type") == "constant":
            levels.setdefault(c.key["ratio"], (normal["stress"]["value"], shear["stress"]["value"]))
    return sorted(((r, s, t) for r, (s, t) in levels.items()), reverse=True)


def draw_envelope(ax, study, levels):
    points, fit, source = envelope.calibration(study)
    sigma = np.array([p[0] for p in points]) / 1e3
    ax.errorbar(sigma, [p[1] / 1e3 for p in points], yerr=[p[2] / 1e3 for p in points], fmt="ko", capsize=3,
                label="tau_ss +- sd (calibration)")
    top = max([*sigma, *[s / 1e3 for _, s, _ in levels]]) * 1.15
    if fit:
        line = np.array([0, top])
        ax.plot(line, fit["cohesion_Pa"] / 1e3 + fit["mu_mc"] * line, "k-",
                label=f"fit: c = {fit['cohesion_Pa']:.0f} Pa, mu_MC = {fit['mu_mc']:.3f}, R^2 = {fit['r2']:.3f}")
    else:
        ax.text(0.5, 0.5, "one normal stress: no fit", transform=ax.transAxes, ha="center", fontsize=8)
    for ratio, s, t in levels:
        name = ratio_label(ratio)
        ax.plot(s / 1e3, t / 1e3, "s", color=RATIO_COLOURS.get(name, "k"), label=f"{name}: tau = {t:.0f} Pa")
        if fit:
            ax.annotate("", ((t - fit["cohesion_Pa"]) / fit["mu_mc"] / 1e3, t / 1e3), (s / 1e3, t / 1e3),
                        arrowprops=dict(arrowstyle="->", color=RATIO_COLOURS.get(name, "k"), ls=":"))
    ax.set_xlim(0, top)
    ax.set_ylim(bottom=0)
    ax.set_xlabel("sigma_n (kPa)")
    ax.set_ylabel("tau (kPa)")
    ax.legend(fontsize=6)
    return source


def draw_stress_history(ax, case):
    shear = case.csv("shear.csv")
    ax.plot(shear["time_s"], shear["sigma_n_Pa"] / 1e3, "k-", lw=1, label="sigma_n")
    ax.plot(shear["time_s"], shear["tau_Pa"] / 1e3, "tab:red", lw=1, label="tau")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("stress (kPa)")
    ax.set_title(case.label, fontsize=8)
    ax.legend(fontsize=7)


def basal_ramp(resolved):
    """The base pressure's ramp {rate, start}: the pore_pressure controller's, else the fluid's; or None."""
    control = controller(resolved, "pore_pressure")
    pressure = control["pressure"] if control else resolved.get("fluid", {}).get("base_pressure", {})
    return pressure if pressure.get("type") == "ramp" else None


def draw_ramps(ax, cases):
    for c in cases:
        shear = c.csv("shear.csv")
        ramp = basal_ramp(c.json("resolved.json"))
        name = rate_label(c.key["rate"])
        colour = RATE_COLOURS.get(name, None)
        t = np.linspace(0, shear["time_s"][-1], 200)
        if ramp:
            p = ramp
            ax.plot(t, p["rate"] * np.clip(t - p.get("start", 0), 0, None) / 1e3, color=colour,
                    label=f"{name}: {c.key['rate']:g} Pa/s (paper), run at {p['rate']:g} Pa/s")
        ax.plot(shear["time_s"], shear["p_base_Pa"] / 1e3, ".", ms=2, color=colour)
    ax.set_xlabel("t (s)")
    ax.set_ylabel("basal pore pressure (kPa)")
    ax.legend(fontsize=6)


def make(study, out_dir, fmt):
    cases = one_per_rate(study)
    if not cases:
        raise NothingToPlot("no pressurization case (ratio, rate, top) in the study")
    fig, axes = new_figure(11, 8, 2, 2)
    draw_schematic(axes[0][0], cases[-1].json("resolved.json"), cases[-1].key["top"],
                   cases[-1].csv("shear.csv")["thickness_m"][0])
    source = draw_envelope(axes[0][1], study, stress_levels(study.overview_cases()))
    draw_stress_history(axes[1][0], cases[-1])
    draw_ramps(axes[1][1], cases)
    for ax, letter in zip([axes[0][0], axes[0][1], axes[1][0], axes[1][1]], "abcd"):
        label_panel(ax, letter)
    shown = cases[-1].label
    caption = (f"Set-up and calibration: (a) the layer and plates of {shown} (resolved.json: domain and "
               f"plate regions; H, shear.csv thickness_m); (b) tau_ss against sigma_n of the calibration "
               f"({source}), the stress levels T1-T3 at their sigma_n and the effective-stress path to the "
               f"envelope (dotted arrows); (c) sigma_n and tau of {shown} (shear.csv); (d) the basal pore "
               f"pressure of each rate, the resolved ramp (lines) and the measured p_base (dots, shear.csv).")
    return write_figure(fig, study, out_dir, "fig1", fmt, caption)
