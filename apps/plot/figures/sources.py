"""Which probe or writer writes each input file, and the case key that makes it (for MissingInput)."""

SOURCES = {
    "shear.csv": ("probe.shear", '/probes/-: {"type": "shear", "plate": "top", "bottom": "bottom"}'),
    "failure.json": ("probe.shear", '/probes/-: {"type": "shear", "plate": "top", "bottom": "bottom"}'),
    "coordination.csv": ("probe.coordination", '/probes/-: {"type": "coordination"}'),
    "rheology.csv": ("probe.rheology", '/probes/-: {"type": "rheology", "plate": "top", "bottom": "bottom"}'),
    "layer_profiles.csv": ("probe.layer_profiles",
                           '/probes/-: {"type": "layer_profiles", "plate": "top", "bottom": "bottom", '
                           '"material": "glass"}'),
    "stress.csv": ("probe.stress", '/probes/-: {"type": "stress", "plate": "top", "bottom": "bottom"}'),
    "fabric.csv": ("probe.fabric", '/probes/-: {"type": "fabric"}'),
    "fabric_histogram.csv": ("probe.fabric", '/probes/-: {"type": "fabric", "histogram_bins": 36}'),
    "pressure_slice.csv": ("writer.pressure_slice",
                           '/writers/-: {"type": "pressure_slice", "material": "glass", '
                           '"failure_snapshots": {"lead": 0.01, "lag": 0.01}}'),
    "resolved.json": ("every run (quicksand run writes it at the start)", "nothing: rerun the case"),
    "mohr_coulomb.json": ("quicksand study (a Mohr-Coulomb stage)",
                          '"mohr_coulomb": true to the calibration stage of the study file'),
    "summary.csv": ("quicksand study", "nothing: run the study (quicksand study STUDY.json)"),
}


def source_of(file_name):
    """(probe or writer, key to add) for an input file name; a generic answer for unknown names."""
    return SOURCES.get(file_name, ("the case's probes and writers", f"the probe or writer that writes {file_name}"))
