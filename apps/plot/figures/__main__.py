"""`python3 -m figures STUDY_OUTPUT ...` with apps/plot on PYTHONPATH: the same as cli.py."""
from figures.cli import main

if __name__ == "__main__":
    raise SystemExit(main())
