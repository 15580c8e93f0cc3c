"""The reference paper's figures from a study's output folder (`quicksand figures`, or
`apps/plot/figures/cli.py STUDY_OUTPUT`). See registry.py for the list of figures and how to add
one, study.py for the Study object a figure receives, output.py for writing a figure and its
side-car, and docs/figures.md for each figure's inputs."""
