"""The selftest: a tiny synthetic sweep in a temp dir, reported twice (full and degraded)."""

import os
import shutil
import tempfile

from .generate import generate
from .synthetic import write_sweep


def selftest() -> int:
    tmp = tempfile.mkdtemp(prefix="teleopsim_report_selftest_")
    try:
        write_sweep(tmp)
        written, skipped, F = generate(tmp)
        expect = ["06_trajectory.png", "03_2lookAheadK1K2.png", "04_kStanley.png", "10_steerRateRequirement.png",
                  "08_crossTrackError3dBars.png", "11_completionTime.png", "06_trajectoryTraversed.png",
                  "09_speedSteerModulations.png", "delay_histogram.png", "delay_scale.png", "report.md",
                  "report.html"]
        for e in expect:
            p = os.path.join(tmp, "report", e)
            assert os.path.exists(p) and os.path.getsize(p) > 0, f"missing {e} (skipped: {skipped})"
        assert not [s for s in skipped if s[1].startswith("failed")], skipped
        assert len(F) >= 8, F
        md = open(os.path.join(tmp, "report", "report.md")).read()
        assert "Findings" in md and md.count("\n| ") >= len(F), "findings table missing"
        assert any(f[3] in ("supported", "not supported", "partly") for f in F), F
        assert "smith-lookahead | 26 | 2 | B" in md, "reset list missing"
        # degraded input: no track, no tuning, no delay_scale, one seed -> still a report, figures skipped
        shutil.rmtree(os.path.join(tmp, "report", "track"))
        shutil.rmtree(os.path.join(tmp, "report", "tuning"))
        os.remove(os.path.join(tmp, "delay_scale.csv"))
        lines = open(os.path.join(tmp, "summary.csv")).read().splitlines()
        with open(os.path.join(tmp, "summary.csv"), "w") as f:
            f.write("\n".join([lines[0]] + [l for l in lines[1:] if l.split(",")[2] == "1"]) + "\n")
        written, skipped, F = generate(tmp)
        assert os.path.exists(os.path.join(tmp, "report", "report.html"))
        names = {n for n, _ in skipped}
        assert {"06_trajectory.png", "delay_scale.png", "04_kStanley.png"} <= names, skipped
        assert "Figures not produced" in open(os.path.join(tmp, "report", "report.md")).read()
        assert not os.path.exists(os.path.join(tmp, "report", "delay_scale.png")), "a stale figure stayed"
        assert not [n for n in os.listdir(tmp) if n.startswith(".report-")], "a temporary directory stayed"
        print("report.py: selftest passed")
        return 0
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
