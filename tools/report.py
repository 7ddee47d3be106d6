#!/usr/bin/env python3
"""Figures, tables and findings of a teleopsim sweep (paper section V).

Usage:
  tools/report.py SWEEP      writes SWEEP/report/{*.png,report.md,report.html}
  tools/report.py --selftest builds a tiny synthetic sweep in a temp dir and checks the report

Inputs (docs/design.md section 8.5): SWEEP/summary.csv (required), SWEEP/delay_scale.csv (optional),
SWEEP/runs/<mode>_<speed>kmh_seed<N>[_ds<scale>]/timeseries.csv, SWEEP/report/track/*
(centerline.csv, regions.csv, steer_rate.csv, track.json) and SWEEP/report/tuning/tuning_*.csv.
Every figure whose inputs are missing is skipped and the report says so; only a missing summary.csv
is an error. Needs numpy and matplotlib (Debian: python3-numpy python3-matplotlib).
"""

import os
import sys

try:  # the teleopsim_report package next to this file needs both
    import numpy  # noqa: F401
    import matplotlib  # noqa: F401
except ImportError:  # e.g. a pyenv python3 first in PATH: fall back to Debian's interpreter
    _debian = "/usr/bin/python3"
    if os.path.exists(_debian) and os.path.realpath(sys.executable) != os.path.realpath(_debian) \
            and not os.environ.get("TELEOPSIM_REPORT_REEXEC"):
        os.environ["TELEOPSIM_REPORT_REEXEC"] = "1"
        os.execv(_debian, [_debian] + sys.argv)
    sys.stderr.write("report.py: needs numpy and matplotlib: apt-get install python3-numpy "
                     "python3-matplotlib (or run tools/setup)\n")
    sys.exit(2)

from teleopsim_report.generate import generate  # noqa: E402
from teleopsim_report.selftest import selftest  # noqa: E402


def main(argv):
    if len(argv) == 2 and argv[1] == "--selftest":
        return selftest()
    if len(argv) != 2 or argv[1].startswith("-"):
        sys.stderr.write(__doc__)
        return 2
    root = argv[1]
    if not os.path.exists(os.path.join(root, "summary.csv")):
        sys.stderr.write(f"report.py: {root}/summary.csv not found\n")
        return 1
    generate(root)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
