"""The figures, by name: each entry is a function (study, out_dir, fmt) -> list of written paths.

A figure module exposes `make(study, out_dir, fmt)`; registering it is one line here,
`"fig7": figure("zt_maps"),`. The module is imported only when its figure is made, so a module
that fails to import costs only its own figure (the CLI reports it).
"""
import importlib


def figure(module, function="make"):
    """The function `module.function` of this package, imported when first called."""

    def make(study, out_dir, fmt):
        return getattr(importlib.import_module(f"figures.{module}"), function)(study, out_dir, fmt)

    make.__doc__ = f"figures.{module}.{function}"
    return make


FIGURES = {
    "fig1": figure("setup_calibration"),
    "fig2": figure("failure_response", "make_undrained"),
    "fig3": figure("failure_response", "make_drained"),
    "fig6": figure("coordination_history"),
    "fig8": figure("friction_velocity"),
    "fig9": figure("friction_porosity"),
    "fig4": figure("micromechanics"),
    "fig5": figure("fabric_roses"),
    "fig7": figure("zt_maps"),
    "fig10": figure("rheology_figure"),
}
