#!/usr/bin/env python3
"""docs/paper_reproduction.md's findings recomputed from the committed fixture of its sweep
(tests/tools/data/paper_sweep/, made by make_paper_fixture.py from a real `teleopsim sweep` of
the paper grid): each verdict must be the document's, and each row of the findings table the
document's row, so the committed report's verdicts follow from its data by the current
findings code (issue 21).

Usage: report_paper_test.py [SOURCE_DIR]   (default: the tree this file is in)
"""

import json
import os
import sys

SOURCE = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", ".."))
sys.path.insert(0, os.path.join(SOURCE, "tools"))

from teleopsim_report.doc import Doc  # noqa: E402
from teleopsim_report.findings import findings  # noqa: E402
from teleopsim_report.sweep import Sweep  # noqa: E402

FIXTURE = os.path.join(SOURCE, "tests", "tools", "data", "paper_sweep")
DOCUMENT = os.path.join(SOURCE, "docs", "paper_reproduction.md")
HEADER = ["#", "claim", "this sweep", "verdict"]  # generate.draw's findings table


def document_rows() -> list[str]:
    """The findings table's rows of the committed report, as markdown lines."""
    with open(DOCUMENT) as f:
        lines = f.read().splitlines()
    start = lines.index("## Findings (paper section V)")
    rows = []
    for line in lines[start + 1:]:
        if line.startswith("## "):
            break
        if line.startswith("| ") and line.split(" | ")[0][2:].isdigit():
            rows.append(line)
    return rows


def verdict_of(row: str) -> str:
    return row.rstrip(" |").rsplit(" | ", 1)[1]


def main() -> int:
    sw = Sweep(FIXTURE)
    with open(os.path.join(FIXTURE, "transit.json")) as f:
        transit = json.load(f)
    extra = {"steer_rate": (sw.steer_rate, sw.track["limit"]),
             "ks": (transit["ks_distance"], transit["frames"]), "mean_down": transit["mean_s"]}
    F = findings(sw, extra)
    doc = Doc()
    doc.table(HEADER, [list(map(str, f)) for f in F])
    ours = [line for line in doc.markdown().splitlines()[2:] if line]
    theirs = document_rows()
    failed = 0
    if len(ours) != len(theirs):
        print(f"FAIL {len(ours)} findings, the document has {len(theirs)}")
        failed += 1
    for no, (a, b) in enumerate(zip(ours, theirs), start=1):
        if verdict_of(a) != verdict_of(b):
            print(f"FAIL finding {no}: verdict {verdict_of(a)!r}, the document says {verdict_of(b)!r}")
            failed += 1
        elif a != b:
            print(f"FAIL finding {no}: verdict {verdict_of(a)!r} as the document's, but the row differs:\n"
                  f"  computed: {a}\n  document: {b}")
            failed += 1
        else:
            print(f"ok   finding {no}: {verdict_of(a)}")
    print(f"{len(theirs) - failed}/{len(theirs)} findings as docs/paper_reproduction.md")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
