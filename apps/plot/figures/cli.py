#!/usr/bin/python3
"""The reference paper's figures from a study's output folder (python3-matplotlib, python3-numpy).

    quicksand figures STUDY_OUTPUT [--out DIR] [--only fig1,fig2,...] [--format png|pdf|svg]
    apps/plot/figures/cli.py STUDY_OUTPUT ...          (the same, without the CLI)

Writes each figure as DIR/NAME.FORMAT (default DIR: STUDY_OUTPUT/figures) with its side-car
DIR/NAME.txt (the caption line and the input files it read), prints one line per figure written
and one per figure it could not write (a missing probe output names the probe and the case key
to add). Exit status: 0 when every figure asked for was written, 5 when one or more could not
be, 1 for a bad command line. See docs/figures.md.
"""
import argparse
import os
import re
import sys
import traceback

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

from figures.registry import FIGURES  # noqa: E402
from figures.missing import MissingInput as MissingProbeOutput  # noqa: E402
from figures.study import MissingInput, NothingToPlot, open_study  # noqa: E402

EXIT_USAGE = 1
EXIT_NOT_ALL_WRITTEN = 5


def figure_order(name):
    digits = re.findall(r"\d+", name)
    return (int(digits[0]) if digits else 1 << 30, name)


def parse(argv):
    parser = argparse.ArgumentParser(prog="quicksand figures", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("study", help="the output folder of `quicksand study` (holds summary.csv)")
    parser.add_argument("--out", help="where the figures go (default STUDY/figures)")
    parser.add_argument("--only", help="comma-separated figure names: " + ",".join(sorted(FIGURES, key=figure_order)))
    parser.add_argument("--format", default="png", choices=["png", "pdf", "svg"])
    parser.add_argument("--debug", action="store_true", help="print the traceback of an unexpected error")
    return parser.parse_args(argv)


def chosen_figures(only):
    if not only:
        return sorted(FIGURES, key=figure_order)
    names = [n.strip() for n in only.split(",") if n.strip()]
    unknown = [n for n in names if n not in FIGURES]
    if unknown:
        raise SystemExit(f"figures: unknown figure {', '.join(unknown)}; known: "
                         f"{', '.join(sorted(FIGURES, key=figure_order))}")
    return names


def make_one(name, study, out_dir, fmt, debug):
    """Makes one figure; returns (written paths, None) or ([], the one-line reason)."""
    study.start_figure()
    try:
        return FIGURES[name](study, out_dir, fmt), None
    except (MissingInput, MissingProbeOutput, NothingToPlot) as e:
        return [], str(e)
    except Exception as e:  # a bug or an input of an unexpected shape: one line, the traceback on --debug
        if debug:
            traceback.print_exc()
        return [], f"unexpected {type(e).__name__}: {e} (--debug prints the traceback)"


def main(argv=None):
    try:
        args = parse(sys.argv[1:] if argv is None else argv)
        names = chosen_figures(args.only)
    except SystemExit as e:
        if isinstance(e.code, str):
            print(e.code, file=sys.stderr)
        return EXIT_USAGE if e.code else 0
    study = open_study(args.study, "figures")
    if study is None:
        return EXIT_USAGE
    out_dir = args.out or os.path.join(args.study, "figures")
    failed = 0
    for name in names:
        written, reason = make_one(name, study, out_dir, args.format, args.debug)
        if written:
            print(f"figures: wrote {name}: {', '.join(str(w) for w in written)}")
        else:
            failed += 1
            print(f"figures: could not write {name}: {reason}")
    print(f"figures: {len(names) - failed} of {len(names)} written in {out_dir}")
    return EXIT_NOT_ALL_WRITTEN if failed else 0


if __name__ == "__main__":
    sys.exit(main())
