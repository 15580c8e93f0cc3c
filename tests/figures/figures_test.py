"""`quicksand figures` on a tiny study: every figure is a PNG of the size its side-car states and
the side-car names the files it read.

    figures_test.py QUICKSAND_EXECUTABLE WORK_DIR synthetic
        the synthetic study of tiny_study.py (failure windows, a slice in one case), and also: a
        missing or empty probe output gives one line naming the probe and the key to add (exit 5,
        no traceback), --format pdf, and a bad --only refused
    figures_test.py QUICKSAND_EXECUTABLE WORK_DIR real
        a study run by `quicksand study` from tiny_real_study.py's files (about a second)
"""
import os
import shutil
import struct
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, "..", "..", "apps", "plot"))
from figures.study import case_label, parse_case_name  # noqa: E402
import tiny_real_study  # noqa: E402
import tiny_study  # noqa: E402

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
# Each figure and input files its side-car must list (by file name).
EXPECTED_INPUTS = {
    "fig1": ["mohr_coulomb.json", "resolved.json", "shear.csv"],
    "fig2": ["shear.csv", "failure.json", "pressure_slice.csv"],
    "fig3": ["shear.csv", "failure.json", "layer_profiles.csv"],
    "fig6": ["coordination.csv"],
    "fig8": ["rheology.csv"],
    "fig9": ["rheology.csv", "failure.json"],
}
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print(f"FAIL: {message}")


def run_figures(quicksand, *args):
    done = subprocess.run([quicksand, "figures", *args], capture_output=True, text=True, timeout=300)
    return done.returncode, done.stdout, done.stderr


def png_size(path):
    """(width, height) from the IHDR chunk, or None when the file is not a PNG."""
    with open(path, "rb") as f:
        head = f.read(24)
    if head[:8] != PNG_SIGNATURE or head[12:16] != b"IHDR":
        return None
    return struct.unpack(">II", head[16:24])


def read_side_car(path):
    """(caption line, [input files], (width, height) or None)."""
    with open(path) as f:
        lines = f.read().splitlines()
    inputs = [l.strip() for l in lines if l.startswith("  ")]
    size = next((l for l in lines if l.startswith("size: ")), None)
    stated = tuple(int(v) for v in size[len("size: "):-len(" px")].split(" x ")) if size else None
    return lines[0] if lines else "", inputs, stated


def check_figure(study, out, name, expected_inputs):
    png, side_car = os.path.join(out, f"{name}.png"), os.path.join(out, f"{name}.txt")
    check(os.path.exists(png), f"{name}.png written")
    check(os.path.exists(side_car), f"{name}.txt written")
    if not (os.path.exists(png) and os.path.exists(side_car)):
        return
    caption, inputs, stated = read_side_car(side_car)
    actual = png_size(png)
    check(actual is not None, f"{name}.png has the PNG signature and an IHDR chunk")
    check(stated is not None and actual == stated, f"{name}.png is {actual}, its side-car states {stated}")
    check(caption.startswith(f"{name}: ") and len(caption) > 40, f"{name}.txt starts with a caption line: {caption!r}")
    check(all(os.path.exists(os.path.join(study, i)) for i in inputs), f"{name}.txt lists existing files: {inputs}")
    names = {os.path.basename(i) for i in inputs}
    for expected in expected_inputs:
        check(expected in names, f"{name}.txt lists a {expected} (it lists {sorted(names)})")


def test_every_figure(quicksand, study, out, expected_inputs, only=None):
    rc, stdout, stderr = run_figures(quicksand, study, "--out", out, *(["--only", only] if only else []))
    check(rc == 0, f"figures exit 0 (got {rc}): {stdout}{stderr}")
    for name, inputs in expected_inputs.items():
        check(f"wrote {name}:" in stdout, f"the CLI says it wrote {name}")
        check_figure(study, out, name, inputs)


def test_case_keys_and_labels():
    check(parse_case_name("rate-3360_ratio-0.9_top-undrained") == {"rate": 3360.0, "ratio": 0.9, "top": "undrained"},
          "a case folder's name gives its matrix values")
    check(parse_case_name("sigma_n-20000") == {"sigma_n": 20000.0}, "a key with an underscore")
    check(case_label({"rate": 798.0, "ratio": 0.68, "top": "drained"}) == "R2 T2 drained", "the paper's R2 T2")
    check(case_label({"rate": 462.0, "ratio": 0.46, "top": "undrained"}) == "R1 T3 undrained", "the paper's R1 T3")
    check(case_label({"rate": 1000.0, "ratio": 0.5, "top": "drained"}) == "rate 1000 0.5 tau_ss drained",
          "values outside the paper's as they are")


def test_captions_say_where_the_times_come_from(out):
    caption = read_side_car(os.path.join(out, "fig2.txt"))[0]
    check("first failure window" in caption, "fig2's caption: times from the window")
    check(all(label in caption for label in ("R3 T1 undrained", "R3 T2 undrained", "R3 T3 undrained")),
          f"fig2's caption names the paper's cases: {caption}")
    check("slip onset" in read_side_car(os.path.join(out, "fig3.txt"))[0], "fig3's caption: no window, the onset")


def test_missing_probe(quicksand, study, work, file_name, figure, probe, key_fragment, empty):
    broken = os.path.join(work, f"missing_{file_name}")
    shutil.rmtree(broken, ignore_errors=True)
    shutil.copytree(study, broken)
    case = "rate-3360_ratio-0.68_top-drained"
    path = os.path.join(broken, "pressurization", case, file_name)
    if empty:
        with open(path) as f:
            header = f.readline()
        with open(path, "w") as f:
            f.write(header)
    else:
        os.remove(path)
    rc, stdout, stderr = run_figures(quicksand, broken, "--out", os.path.join(work, "out_missing"), "--only", figure)
    lines = [l for l in stdout.splitlines() if "could not write" in l]
    check(rc == 5, f"a missing {file_name}: exit 5 (got {rc})")
    check(len(lines) == 1, f"a missing {file_name}: one 'could not write' line: {stdout!r}")
    line = lines[0] if lines else ""
    for fragment in (figure, probe, key_fragment, case, file_name):
        check(fragment in line, f"a missing {file_name}: the line names {fragment!r}: {line!r}")
    check("Traceback" not in stdout + stderr, f"a missing {file_name}: no traceback: {stderr!r}")


def test_missing_column(quicksand, study, work):
    broken = os.path.join(work, "missing_column")
    shutil.rmtree(broken, ignore_errors=True)
    shutil.copytree(study, broken)
    path = os.path.join(broken, "pressurization", "rate-3360_ratio-0.9_top-drained", "coordination.csv")
    with open(path) as f:
        text = f.read()
    with open(path, "w") as f:
        f.write(text.replace("Z_m", "Zm", 1))
    rc, stdout, stderr = run_figures(quicksand, broken, "--out", os.path.join(work, "out_column"), "--only", "fig6")
    check(rc == 5 and "has no column 'Z_m'" in stdout and "probe.coordination" in stdout,
          f"a missing column: exit 5 and a line naming it and the probe (got {rc}: {stdout!r})")
    check("Traceback" not in stdout + stderr, "a missing column: no traceback")


def test_paper_rate_stage(quicksand, study, work):
    """A stage named paper_rate* (the paper's own rate, run past failure) supplies Figs. 2-7;
    the 18-run overview (Figs. 1, 8-10) keeps to the other stages."""
    both = os.path.join(work, "with_paper_rate")
    shutil.copytree(study, both)
    names = [f"rate-3360_ratio-{r}_top-undrained" for r in ("0.9", "0.68", "0.46")]
    for name in names:
        shutil.copytree(os.path.join(both, "pressurization", name), os.path.join(both, "paper_rate_undrained", name))
    with open(os.path.join(both, "summary.csv"), "a") as f:
        f.writelines(f"paper_rate_undrained,{name},completed\n" for name in names)
    out = os.path.join(work, "out_paper_rate")
    rc, stdout, stderr = run_figures(quicksand, both, "--out", out, "--only", "fig2,fig3,fig8")
    check(rc == 0, f"figures with a paper-rate stage: exit 0 (got {rc}: {stdout}{stderr})")
    caption, inputs, _ = read_side_car(os.path.join(out, "fig2.txt"))
    check(inputs and all(i.startswith("paper_rate_undrained/") for i in inputs),
          f"fig2 reads the paper-rate stage only: {inputs}")
    check("R3 T1 undrained (paper rate)" in caption, f"fig2's caption labels the paper-rate case: {caption}")
    fig3_inputs = read_side_car(os.path.join(out, "fig3.txt"))[1]
    check(fig3_inputs and all(i.startswith("pressurization/") for i in fig3_inputs),
          f"fig3 (drained, no paper-rate stage of its own) reads the overview: {fig3_inputs}")
    fig8_inputs = read_side_car(os.path.join(out, "fig8.txt"))[1]
    overview = len(os.listdir(os.path.join(both, "pressurization")))
    check(len(fig8_inputs) == overview and not any(i.startswith("paper_rate") for i in fig8_inputs),
          f"fig8 reads the {overview} overview runs only: {len(fig8_inputs)} inputs")


def test_plot_any_column(quicksand, study, work):
    """quicksand plot: one column against another over the cases a --where keeps, grouped by a key."""
    out = os.path.join(work, "plot", "mu.png")
    done = subprocess.run([quicksand, "plot", study, "--y", "mu_app", "--x", "p_mean_Pa", "--where", "top=undrained",
                           "--group", "ratio", "--out", out], capture_output=True, text=True, timeout=120)
    check(done.returncode == 0, f"plot: exit 0 (got {done.returncode}: {done.stdout}{done.stderr})")
    undrained = [n for n in os.listdir(os.path.join(study, "pressurization")) if n.endswith("top-undrained")]
    check(png_size(out) is not None, "plot: a PNG")
    caption, inputs, _ = read_side_car(os.path.splitext(out)[0] + ".txt")
    check(sorted(inputs) == sorted(f"pressurization/{n}/shear.csv" for n in undrained),
          f"plot: the side-car lists the undrained cases' shear.csv: {inputs}")
    check("coloured by ratio" in caption, f"plot: the caption names the group: {caption}")
    done = subprocess.run([quicksand, "plot", study, "--y", "no_such_column"], capture_output=True, text=True, timeout=120)
    check(done.returncode == 5 and "has no column 'no_such_column'; it has time_s" in done.stdout,
          f"plot: a missing column is named with the columns there are, exit 5 (got {done.returncode}: {done.stdout})")
    check("Traceback" not in done.stdout + done.stderr, "plot: no traceback")
    done = subprocess.run([quicksand, "plot", study, "--y", "mu_app", "--where", "ratio"], capture_output=True, text=True)
    check(done.returncode == 1 and "is not KEY=VALUE" in done.stderr, f"plot: a bad --where, exit 1 (got {done.returncode})")


def test_other_format_and_bad_name(quicksand, study, work):
    out = os.path.join(work, "out_pdf")
    rc, _, _ = run_figures(quicksand, study, "--out", out, "--only", "fig6", "--format", "pdf")
    check(rc == 0, "--format pdf: exit 0")
    with open(os.path.join(out, "fig6.pdf"), "rb") as f:
        check(f.read(5) == b"%PDF-", "fig6.pdf is a PDF")
    rc, stdout, stderr = run_figures(quicksand, study, "--only", "fig99")
    check(rc == 1 and "unknown figure fig99" in stderr, f"--only fig99 refused with exit 1 (got {rc}: {stderr!r})")


def synthetic(quicksand, work):
    study = os.path.join(work, "study_output")
    tiny_study.write_study(study)
    # Figures 4, 5, 7 and 10 read outputs this synthetic study does not write (VTK, fabric
    # histograms, profiles): micromechanics_figures_test.py and the real tiny study cover them.
    test_every_figure(quicksand, study, os.path.join(work, "out"), EXPECTED_INPUTS, only=",".join(EXPECTED_INPUTS))
    test_captions_say_where_the_times_come_from(os.path.join(work, "out"))
    test_case_keys_and_labels()
    test_missing_probe(quicksand, study, work, "coordination.csv", "fig6", "probe.coordination",
                       '{"type": "coordination"}', empty=False)
    test_missing_probe(quicksand, study, work, "rheology.csv", "fig8", "probe.rheology",
                       '"type": "rheology"', empty=True)
    test_missing_column(quicksand, study, work)
    test_other_format_and_bad_name(quicksand, study, work)
    test_paper_rate_stage(quicksand, study, work)
    test_plot_any_column(quicksand, study, work)


def real(quicksand, work):
    study_file = tiny_real_study.write_study_files(work)
    done = subprocess.run([quicksand, "study", study_file], capture_output=True, text=True, timeout=600, cwd=work)
    check(done.returncode == 0, f"the tiny study runs (exit {done.returncode}): {done.stdout}{done.stderr}")
    # Every case samples the pressure slice regularly, so Fig. 3 reads a slice, not the profiles.
    expected = dict(EXPECTED_INPUTS, fig3=["shear.csv", "failure.json", "pressure_slice.csv"],
                    fig4=["layer_profiles.csv"], fig5=["fabric_histogram.csv", "fabric.csv"],
                    fig7=["layer_profiles.csv", "shear.csv"], fig10=["rheology.csv"])
    test_every_figure(quicksand, os.path.join(work, "study_output"), os.path.join(work, "out"), expected)


def main():
    quicksand, work, which = sys.argv[1], sys.argv[2], sys.argv[3]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    {"synthetic": synthetic, "real": real}[which](quicksand, work)
    print(f"{len(failures)} failure(s)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
