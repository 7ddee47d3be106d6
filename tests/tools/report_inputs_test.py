#!/usr/bin/env python3
"""tools/report.py on damaged inputs: each must fail with exit status 1, a `FILE:LINE: ...` line
naming the damage, and no report output left behind (issue 16, defect 4).

Usage: report_inputs_test.py [SOURCE_DIR]   (default: the tree this file is in)
"""

import os
import re
import shutil
import subprocess
import sys
import tempfile
from collections.abc import Callable

SOURCE = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", ".."))
sys.path.insert(0, os.path.join(SOURCE, "tools"))

from teleopsim_report.synthetic import write_manifest, write_sweep  # noqa: E402

REPORT = os.path.join(SOURCE, "tools", "report.py")
OUTPUTS = re.compile(r".*\.png|report\.(md|html)")


def edit_lines(path: str, fn: Callable[[list[str]], list[str]]) -> None:
    """Rewrite a text file through fn on its lines (newlines kept)."""
    with open(path) as f:
        lines = f.read().splitlines(keepends=True)
    with open(path, "w") as f:
        f.write("".join(fn(lines)))


def set_field(line_no: int, column: int, value: str) -> Callable[[list[str]], list[str]]:
    """A line edit: field `column` of file line `line_no` (1-based) set to value."""
    def fn(lines: list[str]) -> list[str]:
        fields = lines[line_no - 1].rstrip("\n").split(",")
        fields[column] = value
        lines[line_no - 1] = ",".join(fields) + "\n"
        return lines
    return fn


def write_bytes(path: str, data: bytes) -> None:
    with open(path, "wb") as f:
        f.write(data)


def drop_cell(lines: list[str]) -> list[str]:
    return [l for l in lines if not l.startswith("delay-srpt,26,2,")]


# (name, file damaged, edit of that file, line expected, text expected in the message)
CASES = [
    ("truncated row", "summary.csv", lambda p: edit_lines(p, lambda l: l[:11] + [l[11][:27]]),
     12, "5 fields (expected 9"),
    ("truncated last newline", "summary.csv", lambda p: edit_lines(p, lambda l: l[:-1] + [l[-1].rstrip("\n")]),
     25, "truncated"),
    ("empty file", "summary.csv", lambda p: write_bytes(p, b""), 1, "empty file (expected the header"),
    ("header only", "summary.csv", lambda p: edit_lines(p, lambda l: l[:1]), 2, "no rows after the header"),
    ("wrong columns", "summary.csv",
     lambda p: edit_lines(p, lambda l: [l[0].replace("rms_cte_m,max_cte_m", "max_cte_m,rms_cte_m")] + l[1:]),
     1, "(expected mode,speed_kmh,seed,region,rms_cte_m,"),
    ("binary bytes", "summary.csv", lambda p: write_bytes(p, b"\x1f\x8b\x08\x00" + bytes(range(256)) * 4), 1,
     "byte 0x8b at offset 1 is not UTF-8 text"),
    ("NUL bytes", "summary.csv", lambda p: edit_lines(p, lambda l: l[:5] + ["\0\0\0\n"] + l[5:]), 6,
     "control character"),
    ("duplicate row", "summary.csv", lambda p: edit_lines(p, lambda l: l[:8] + [l[7]] + l[8:]), 9,
     "duplicate of line 8"),
    ("missing cell", "summary.csv", lambda p: edit_lines(p, drop_cell), 1, "cell delay-srpt_26kmh_seed2 missing"),
    ("missing region row", "summary.csv", lambda p: edit_lines(p, lambda l: l[:2] + l[3:]), 2,
     "has no row for B"),
    ("NaN value", "summary.csv", lambda p: edit_lines(p, set_field(3, 4, "nan")), 3, "'nan' is not a number"),
    ("negative value", "summary.csv", lambda p: edit_lines(p, set_field(4, 6, "-1.5")), 4,
     "time_s -1.5 is out of range (expected a finite number >= 0)"),
    ("bad reset flag", "summary.csv", lambda p: edit_lines(p, set_field(5, 8, "2")), 5, "expected 0 or 1"),
    ("unknown mode", "summary.csv", lambda p: edit_lines(p, set_field(6, 0, "warp-drive")), 6,
     "unknown mode 'warp-drive'"),
    ("unknown region", "summary.csv", lambda p: edit_lines(p, set_field(7, 3, "Z")), 7, "unknown region 'Z'"),
    ("bad seed", "summary.csv", lambda p: edit_lines(p, set_field(7, 2, "0")), 7, "not a positive integer"),
    ("rms above max", "summary.csv", lambda p: edit_lines(p, set_field(7, 4, "9.5")), 7, "(expected RMS <= max)"),
    ("value unlike the run's", "summary.csv", lambda p: edit_lines(p, set_field(12, 4, "0.3")), 12,
     "differs from"),
    ("delay scale 1 unlike summary", "delay_scale.csv", lambda p: edit_lines(p, set_field(3, 5, "0.3")), 3,
     "differs from"),
    ("delay scale cell missing", "delay_scale.csv", lambda p: edit_lines(p, lambda l: l[:-3]), 1,
     "at delay_scale 2 missing"),
    ("run of another cell", "runs/delay-srpt_14kmh_seed1/summary.json",
     lambda p: edit_lines(p, lambda l: [x.replace('"seed": 1,', '"seed": 2,') for x in l]), 1,
     "(expected delay-srpt_14kmh_seed1's"),
    ("run summary not JSON", "runs/delay-srpt_14kmh_seed1/summary.json", lambda p: edit_lines(p, lambda l: l[:5]),
     6, "not JSON"),
    ("run summary missing", "runs/delay-srpt_14kmh_seed1/summary.json", os.remove, 0,
     "manifest.json lists no summary.json"),
    ("manifest missing", "runs/delay-srpt_14kmh_seed1/manifest.json", os.remove, 0, "the run is incomplete"),
    ("manifest mismatch", "runs/delay-srpt_26kmh_seed1/timeseries.csv",
     lambda p: edit_lines(p, lambda l: l[:-3]), 0, "does not match manifest.json"),
    ("timeseries value", "runs/delay-srpt_26kmh_seed1/timeseries.csv", lambda p: edit_lines(p, set_field(40, 3, "x")),
     40, "x 'x' is not a number"),
    ("track regions overlap", "report/track/regions.csv", lambda p: edit_lines(p, set_field(3, 1, "40")), 3,
     "spans 40-100 m"),
    ("centerline s decreasing", "report/track/centerline.csv", lambda p: edit_lines(p, set_field(10, 0, "0.1")),
     10, "(expected s increasing)"),
    ("tuning duplicate", "report/tuning/tuning_stanley.csv", lambda p: edit_lines(p, lambda l: l + [l[1]]), 18,
     "duplicate of line 2"),
    ("track.json gust side", "report/track/track.json",
     lambda p: edit_lines(p, lambda l: [x.replace('"left"', '"up"') for x in l]), 1, "gusts[0].from"),
]


def outputs(root: str) -> list[str]:
    """Report outputs (and temporary directories) present in a sweep directory."""
    report = os.path.join(root, "report")
    found = [n for n in os.listdir(report) if OUTPUTS.fullmatch(n)] if os.path.isdir(report) else []
    return found + [n for n in os.listdir(root) if n.startswith(".report-")]


def run(root: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, REPORT, root], capture_output=True, text=True, timeout=300)


def check(base: str, tmp: str, case: tuple) -> str | None:
    """None if the case fails as it must, else what is wrong."""
    name, file, damage, line, text = case
    root = os.path.join(tmp, re.sub(r"\W+", "_", name))
    shutil.copytree(base, root)
    path = os.path.join(root, file)
    damage(path)
    if file.startswith("runs/") and not name.startswith("manifest"):
        # the damage is to the content, as a run could have written it: the manifest agrees
        write_manifest(os.path.dirname(path))
    r = run(root)
    if r.returncode != 1:
        return f"exit status {r.returncode} (expected 1); stderr: {r.stderr[-500:]}"
    if "Traceback" in r.stderr:
        return f"a traceback: {r.stderr[-800:]}"
    want = f"{path}:{line}: "
    if not any(l.startswith(want) and text in l for l in r.stderr.splitlines()):
        return f"no line '{want}...{text}...' in stderr:\n{r.stderr}"
    left = outputs(root)
    if left:
        return f"outputs left behind: {left}"
    return None


def main() -> int:
    tmp = tempfile.mkdtemp(prefix="report_inputs_test_")
    try:
        base = os.path.join(tmp, "base")
        write_sweep(base)
        failed = []
        for case in CASES:
            why = check(base, tmp, case)
            print(f"{'ok  ' if why is None else 'FAIL'} {case[0]}" + ("" if why is None else f": {why}"))
            if why is not None:
                failed.append(case[0])
        # a valid report, then a damaged input: the first report stays as it was
        keep = os.path.join(tmp, "kept")
        shutil.copytree(base, keep)
        r = run(keep)
        if r.returncode != 0:
            failed.append("valid sweep")
            print(f"FAIL valid sweep: exit status {r.returncode}: {r.stderr[-800:]}")
        else:
            html = os.path.join(keep, "report", "report.html")
            before = sorted(outputs(keep)), open(html).read()
            edit_lines(os.path.join(keep, "summary.csv"), set_field(2, 8, "yes"))
            r = run(keep)
            after = sorted(outputs(keep)), open(html).read()
            ok = r.returncode == 1 and after == before
            print(f"{'ok  ' if ok else 'FAIL'} a failed report leaves the previous one as it was")
            if not ok:
                failed.append("previous report kept")
        print(f"{len(CASES) + 1 - len(failed)}/{len(CASES) + 1} passed")
        return 1 if failed else 0
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
