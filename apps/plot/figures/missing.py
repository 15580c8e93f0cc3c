"""MissingInput: what a figure raises when an input it needs is not in a case's output.

The figures' framework catches it and prints one line naming the probe (or writer) whose output
is missing and the case key to add, never a traceback."""


class MissingInput(Exception):
    """A figure's input is missing. probe: the probe or writer whose output is needed (for
    example "probe.rheology", "writer.vtk"); key: what to add to the case to get it (for example
    "/probes: {\"type\": \"rheology\"}" or "failure_snapshots"); detail: the file or case."""

    def __init__(self, probe, key, detail=""):
        self.probe, self.key, self.detail = probe, key, detail
        text = f"{probe}: add {key}"
        super().__init__(f"{text} ({detail})" if detail else text)
