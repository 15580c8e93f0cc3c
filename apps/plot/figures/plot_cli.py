#!/usr/bin/python3
"""Any time-series column against any other over a study's cases (python3-matplotlib).

    quicksand plot STUDY_OUTPUT --y COLUMN [--x COLUMN] [--file NAME.csv] [--stage NAME]
                   [--group KEY] [--where KEY=VALUE ...] [--logx] [--logy] [--out FILE]
    apps/plot/figures/plot_cli.py STUDY_OUTPUT ...       (the same, without the CLI)

Reads NAME.csv (default shear.csv) of every case of the study (or of --stage), keeps the cases
whose matrix values match every --where (a number compares as a number: --where ratio=0.9),
and draws --y against --x (default time_s), one line per case, coloured by the value of --group
(a matrix key; default: the first key whose value differs between the cases kept), with a
legend of the group's values. Writes FILE (default STUDY_OUTPUT/plots/Y_vs_X.png; the format
from its extension: png, pdf or svg) and its side-car FILE.txt (the caption line and the input
files). A file or column that a case lacks is named in one line (the column list of the first
case that has the file is printed), never a traceback.

Exit status: 0 written, 1 a bad command line, 5 nothing to plot (no case, file or column).
See docs/figures.md ("Any column against any other").
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
except ImportError as missing:  # one line, not a traceback
    print(f"plot: {missing}: install Debian's python3-matplotlib and python3-numpy "
          "(scripts/test.sh does), or set QUICKSAND_PYTHON to a python3 that has them", file=sys.stderr)
    sys.exit(5)

from figures.output import write_figure  # noqa: E402
from figures.study import MissingInput, number_or_text, open_study  # noqa: E402

EXIT_USAGE = 1
EXIT_NOTHING = 5


def parse(argv):
    parser = argparse.ArgumentParser(prog="quicksand plot", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("study", help="the output folder of `quicksand study` (holds summary.csv)")
    parser.add_argument("--y", required=True, help="the column on the vertical axis")
    parser.add_argument("--x", default="time_s", help="the column on the horizontal axis (default time_s)")
    parser.add_argument("--file", default="shear.csv", help="the CSV of each case (default shear.csv)")
    parser.add_argument("--stage", help="only this stage's cases (default: every stage's)")
    parser.add_argument("--group", help="the matrix key that colours the lines (default: the first that varies)")
    parser.add_argument("--where", action="append", default=[], metavar="KEY=VALUE",
                        help="keep the cases with this matrix value (repeatable)")
    parser.add_argument("--logx", action="store_true", help="a logarithmic x axis")
    parser.add_argument("--logy", action="store_true", help="a logarithmic y axis")
    parser.add_argument("--out", help="the figure's file (default STUDY/plots/Y_vs_X.png)")
    return parser.parse_args(argv)


def conditions(texts):
    """{key: value} of the --where texts; SystemExit with a message for one without '='."""
    out = {}
    for text in texts:
        key, sep, value = text.partition("=")
        if not sep or not key:
            raise SystemExit(f"plot: --where {text!r} is not KEY=VALUE")
        out[key] = number_or_text(value)
    return out


def matches(case, where):
    for key, value in where.items():
        have = case.key.get(key)
        if isinstance(value, float) and isinstance(have, float):
            if not np.isclose(have, value, rtol=1e-9, atol=0):
                return False
        elif str(have) != str(value):
            return False
    return True


def chosen_cases(study, stage, where):
    stages = [stage] if stage else study.stages()
    return [c for s in stages for c in study.cases(s) if matches(c, where)]


def default_group(cases):
    keys = list(dict.fromkeys(k for c in cases for k in c.key))
    for key in keys:
        if len({str(c.key.get(key)) for c in cases}) > 1:
            return key
    return None


def group_value(case, group):
    """The case's value of the group key as text (numbers as %g), or its label without a group."""
    if not group:
        return case.label
    value = case.key.get(group, "-")
    return f"{value:g}" if isinstance(value, float) else str(value)


def value_order(text):
    """Numbers first, ascending, then text."""
    value = number_or_text(text)
    return (0, value, "") if isinstance(value, float) else (1, 0.0, text)


def read_columns(case, args):
    """(x, y) of the case; MissingInput naming an absent file, MissingColumn (a MissingInput) an
    absent column with the columns the file has."""
    columns = case.csv(args.file)
    return columns[args.x], columns[args.y]


def draw(study, cases, args):
    """The figure's path and the cases drawn; SystemExit(5-reason) when none has the columns."""
    group = args.group or default_group(cases)
    values = sorted({str(group_value(c, group)) for c in cases}, key=value_order)
    cmap = plt.get_cmap("tab10") if len(values) <= 10 else plt.get_cmap("viridis", len(values))
    colours = {v: cmap(i) for i, v in enumerate(values)}
    fig, ax = plt.subplots(figsize=(7, 4.5))
    drawn, problems, labelled = [], [], set()
    for c in cases:
        try:
            x, y = read_columns(c, args)
        except MissingInput as e:
            problems.append(str(e))
            continue
        v = str(group_value(c, group))
        ax.plot(x, y, color=colours[v], lw=1, label=f"{group} = {v}" if group and v not in labelled else
                (c.label if not group else None))
        labelled.add(v)
        drawn.append(c)
    if not drawn:
        plt.close(fig)
        raise SystemExit(f"plot: nothing to plot: {problems[0] if problems else 'no case'}")
    ax.set_xlabel(args.x)
    ax.set_ylabel(args.y)
    if args.logx:
        ax.set_xscale("log")
    if args.logy:
        ax.set_yscale("log")
    ax.legend(fontsize=7)
    ax.set_title(f"{args.y} against {args.x} ({args.file}, {len(drawn)} case(s))", fontsize=9)
    out = args.out or os.path.join(study.root, "plots", f"{args.y}_vs_{args.x}.png")
    stem, extension = os.path.splitext(os.path.abspath(out))
    caption = (f"{args.y} against {args.x} from {args.file} of {len(drawn)} case(s)"
               + (f", coloured by {group}" if group else "") + ".")
    out = write_figure(fig, study, os.path.dirname(stem), os.path.basename(stem),
                       extension.lstrip(".").lower() or "png", caption)[0]
    return out, drawn, problems


def main(argv=None):
    try:
        args = parse(sys.argv[1:] if argv is None else argv)
        where = conditions(args.where)
    except SystemExit as e:
        if isinstance(e.code, str):
            print(e.code, file=sys.stderr)
        return EXIT_USAGE if e.code else 0
    study = open_study(args.study, "plot")
    if study is None:
        return EXIT_USAGE
    if args.stage and args.stage not in study.stages():
        print(f"plot: no stage {args.stage!r}; the study has {', '.join(study.stages())}", file=sys.stderr)
        return EXIT_USAGE
    cases = chosen_cases(study, args.stage, where)
    if not cases:
        print("plot: nothing to plot: no case matches " + (" and ".join(args.where) or "(the study has none)"))
        return EXIT_NOTHING
    try:
        out, drawn, problems = draw(study, cases, args)
    except SystemExit as e:
        print(e.code)
        return EXIT_NOTHING
    for p in problems:
        print(f"plot: left out: {p}")
    print(f"plot: wrote {out} ({len(drawn)} case(s))")
    return 0


if __name__ == "__main__":
    sys.exit(main())
