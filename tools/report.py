#!/usr/bin/env python3
"""Figures, tables and findings of a teleopsim sweep (paper section V).

Usage:
  tools/report.py SWEEP      writes SWEEP/report/{*.png,report.md,report.html}
  tools/report.py --selftest builds a tiny synthetic sweep in a temp dir and checks the report

Inputs (docs/design.md section 8.5): SWEEP/summary.csv (required), SWEEP/delay_scale.csv (optional),
SWEEP/runs/<mode>_<speed>kmh_seed<N>[_ds<scale>]/timeseries.csv, SWEEP/report/track/*
(centerline.csv, regions.csv, steer_rate.csv, track.json) and SWEEP/report/tuning/tuning_*.csv.
Every figure whose inputs are missing is skipped and the report says so; a missing summary.csv
or any input file that is present but invalid is an error: one `FILE:LINE: what (expected ...)`
line each on stderr, exit status 1, nothing written. Needs numpy and matplotlib (Debian: python3-numpy python3-matplotlib).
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
from teleopsim_report.inputs import InputError  # noqa: E402
from teleopsim_report.selftest import selftest  # noqa: E402


def main(argv: list[str]) -> int:
    if len(argv) == 2 and argv[1] == "--selftest":
        return selftest()
    if len(argv) != 2 or argv[1].startswith("-"):
        sys.stderr.write(__doc__)
        return 2
    try:
        generate(argv[1])
    except InputError as e:
        sys.stderr.write("".join(p + "\n" for p in e.problems))
        sys.stderr.write(f"report.py: {len(e.problems)} problem(s) in the inputs; nothing written\n")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
