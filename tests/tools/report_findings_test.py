#!/usr/bin/env python3
"""The report's 11 findings on a synthetic paper-shaped sweep (findings_sweep.py) whose every
finding has a known verdict: all supported, all partly, all not supported (the inversion: each
claim's numbers changed so it no longer holds), and each finding alone partly or not supported
among supported ones, so each verdict is shown to follow from its own numbers only (issue 21).

Usage: report_findings_test.py [SOURCE_DIR]   (default: the tree this file is in)
"""

import os
import shutil
import sys
import tempfile

SOURCE = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", ".."))
sys.path.insert(0, os.path.join(SOURCE, "tools"))
sys.path.insert(0, os.path.join(SOURCE, "tests", "tools"))

from findings_sweep import SRPT_RESET, UNITS, VERDICTS, write_findings_sweep  # noqa: E402
from teleopsim_report.delay import collect_transit, ks_truncated  # noqa: E402
from teleopsim_report.findings import findings  # noqa: E402
from teleopsim_report.generate import generate  # noqa: E402
from teleopsim_report.sweep import Sweep  # noqa: E402

N = 11


def finding_inputs(sw: Sweep) -> dict:
    """The inputs beside the summary that generate.draw hands to findings (steer rate, KS)."""
    extra = {}
    if sw.steer_rate is not None:
        extra["steer_rate"] = (sw.steer_rate, sw.track["limit"] if sw.track else None)
    samples, _ = collect_transit(sw)
    if samples.size:
        extra["ks"] = (ks_truncated(samples), int(samples.size))
        extra["mean_down"] = float(samples.mean())
    return extra


def verdicts_of(root: str) -> list[str]:
    sw = Sweep(root)
    return [f[3] for f in findings(sw, finding_inputs(sw))]


def cases() -> list[tuple[str, list, list[str]]]:
    """(name, scenario, verdicts expected): all supported, all partly, all not supported; each
    finding alone partly or not supported; each unit (region, mode) of a counted finding alone
    failing, which leaves it partly (at least half of its units hold)."""
    out = [(f"all {v}", [v] * N, [v] * N) for v in VERDICTS]
    for i in range(N):
        for v in VERDICTS[1:]:
            want = ["supported"] * N
            want[i] = v
            out.append((f"finding {i + 1} alone {v}", want, want))
    for i in (2, 4, 5, 6, 10):
        for unit in UNITS[i]:
            scenario, want = ["supported"] * N, ["supported"] * N
            scenario[i - 1], want[i - 1] = (unit,), "partly"
            out.append((f"finding {i} failing in {unit} only", scenario, want))
    scenario, want = ["supported"] * N, ["supported"] * N
    scenario[5], want[5] = (SRPT_RESET,), "not supported"  # an SRPT mode reset in G refutes 6 alone
    out.append(("finding 6 with an SRPT reset", scenario, want))
    return out


def main() -> int:
    tmp = tempfile.mkdtemp(prefix="report_findings_test_")
    failed = []
    try:
        for k, (name, scenario, want) in enumerate(cases()):
            root = os.path.join(tmp, str(k))
            write_findings_sweep(root, scenario)
            got = verdicts_of(root)
            wrong = [f"#{i + 1}: {g!r} (expected {w!r})" for i, (g, w) in enumerate(zip(got, want)) if g != w]
            if len(got) != N:
                wrong.append(f"{len(got)} findings (expected {N})")
            print(f"{'ok  ' if not wrong else 'FAIL'} {name}" + ("" if not wrong else ": " + "; ".join(wrong)))
            if wrong:
                failed.append(name)
        # the report itself (generate: figures, then findings) gives the same verdicts
        root = os.path.join(tmp, "0")
        _, _, F = generate(root)
        got = [f[3] for f in F]
        ok = got == ["supported"] * N
        print(f"{'ok  ' if ok else 'FAIL'} generate's findings on the all-supported sweep" + ("" if ok else f": {got}"))
        if not ok:
            failed.append("generate")
        total = len(cases()) + 1
        print(f"{total - len(failed)}/{total} passed")
        return 1 if failed else 0
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
