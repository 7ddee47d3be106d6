"""A synthetic paper-shaped sweep whose every finding has a known verdict, for report_findings_test.py.

All eight modes, regions A-H, speeds 14-26 km/h, two seeds (each value is the mean of the two:
x * 0.9 and x * 1.1, so the findings' averaging over seeds is exercised). A scenario says per
finding which of its units (drivers, regions, modes, speeds) fail the claim, or for the
thresholded findings 8, 9 and 11 which verdict they get; the numbers are built from that and the
finding's own criterion (docs/paper_reproduction.md's findings table, tools/teleopsim_report/
findings.py), each with a margin on the side of the threshold it is meant to pass or fail:

 1 lap RMS delay - nodelay grows with speed (x b^2) or shrinks (/ b^2), b = V / 14 km/h, per driver
 2 steer-rate peaks of C and H first over the 360 deg/s limit at 24 km/h, or at 22; others over
 3 smith-X 0.6x or 1.5x delay-X in A-D, per driver
 4, 5, 7 delay-srpt 0.3x or 1.2x the best Smith mode (A-D, E-F) or non-SRPT mode (H, per speed),
   below the others (stanley's errors are lookahead's x 2; H's best is nodelay-lookahead)
 6 G at 26 km/h: each non-SRPT mode 3x or 1.9x the SRPT max (delay-stanley: 1.9x and reset);
   or nodelay-srpt reset there
 8 worst delay-srpt / nodelay-srpt - 1 (H at 24 km/h; elsewhere 5 or 15 %): 15 %, 45 %, 60 %
 9 H time delay-srpt vs smith-lookahead: +15 % (>= 12.5), +55 % (> 50), -5 % (<= 0); the
   stanley modes drive at 90 % of V_ref (smith-stanley's time is not smith-lookahead's)
 10 delay-srpt mean speed at 26 km/h in B, D, G, H: 96 % or 99 % of V_ref (< 98 %)
 11 KS distance of the transit delays to the truncated GEV: 1/2n, 1.5x, 4x the 5 % critical value
"""

import json
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))

from teleopsim_report.delay import GEV_MU, GEV_SIGMA, GEV_TRUNC, GEV_XI, gev_cdf  # noqa: E402
from teleopsim_report.stats import MODES, SRPT  # noqa: E402
from teleopsim_report.summary import COLUMNS  # noqa: E402
from teleopsim_report.synthetic import TIMESERIES, run_summary, write, write_manifest  # noqa: E402

SPEEDS = [14, 18, 22, 24, 26]
SEEDS = [1, 2]
SEED_FACTOR = {1: 0.9, 2: 1.1}  # per-seed value = mean x factor; the factors average to 1
REGIONS = "ABCDEFGH"
LENGTH = 50.0  # m per region
BOUNDS = {r: (LENGTH * i, LENGTH * (i + 1)) for i, r in enumerate(REGIONS)}
LIMIT = 360.0  # deg/s, track.json's steer_rate_limit_dps
VERDICTS = ("supported", "partly", "not supported")
NON_SRPT = [m for m in MODES if m not in SRPT]
KS_FRAMES = 400  # transit delays in the one delay-mode run with a timeseries
X_WORST = (15.0, 45.0, 60.0)  # finding 8: % in the worst cell (H at 24 km/h); 15 % in G at 26, 5 % elsewhere
H_TIME = (15.0, 55.0, -5.0)  # finding 9: % at 26 km/h


# the units of each counted finding that a scenario can make fail (numbered as the report does)
DRIVERS = ("lookahead", "stanley")
UNITS = {1: DRIVERS, 2: ("C", "H", "others"), 3: DRIVERS, 4: tuple("ABCD"), 5: tuple("EF"), 6: tuple(NON_SRPT),
         7: tuple(SPEEDS), 10: tuple("BDGH")}
SRPT_RESET = "nodelay-srpt reset"  # 6: a unit beside the modes, the SRPT reset that refutes the claim
PARTLY = {1: ("stanley",), 2: ("others",), 3: ("stanley",), 4: ("C", "D"), 5: ("F",),
          6: ("nodelay-stanley", "delay-stanley", "smith-stanley"), 7: (24, 26), 10: ("G", "H")}


def fail_sets(scenario: list) -> dict[int, object]:
    """{finding: its failing units (counted findings) or verdict index (8, 9, 11)}; a scenario
    entry is a verdict name (its default units: none, PARTLY's, all) or a tuple of failing units."""
    out = {}
    for i, x in enumerate(scenario, start=1):
        if i not in UNITS:
            out[i] = VERDICTS.index(x)
        elif isinstance(x, tuple):
            assert set(x) <= set(UNITS[i]) | ({SRPT_RESET} if i == 6 else set()), (i, x)
            out[i] = x
        else:
            out[i] = ((), PARTLY[i], UNITS[i])[VERDICTS.index(x)]
    return out


def base(v: float) -> float:
    return v / SPEEDS[0]


def rms_table(f: dict[int, object]) -> dict[tuple, float]:
    """{(mode, speed, region): mean RMS} for the fail sets f."""
    t = {}
    for v in SPEEDS:
        b = base(v)
        for r in REGIONS + "L":
            region = "lap" if r == "L" else r
            for d in DRIVERS:
                nodelay = (0.10 if d == "lookahead" else 0.20) * b
                # 1: the lap's delay penalty grows as b^2, or shrinks as 1/b^2 where it fails
                delay = nodelay + (0.05 / (b * b) if d in f[1] else 0.05 * b * b)
                # 3: smith = 0.6x (below) or 1.5x (above, where it fails) delay in A-D; elsewhere 1x,
                # so that nodelay-lookahead is H's best non-SRPT mode (7 compares with all of them)
                smith = delay * ((1.5 if d in f[3] else 0.6) if r in "ABCD" else 1.0)
                t[(f"nodelay-{d}", v, region)] = nodelay
                t[(f"delay-{d}", v, region)] = delay
                t[(f"smith-{d}", v, region)] = smith
            best_smith = min(t[(m, v, region)] for m in ("smith-lookahead", "smith-stanley"))
            best_other = min(t[(m, v, region)] for m in NON_SRPT)
            # 4, 5, 7: delay-srpt 0.3x (below) or 1.2x (above, where it fails) the best of the modes
            # compared, below the others (stanley's errors are lookahead's x 2; in H the Smith modes'
            # are 1 + b/2 x nodelay-lookahead's)
            if r in "ABCD":
                srpt = best_smith * (1.2 if r in f[4] else 0.3)
            elif r in "EF":
                srpt = best_smith * (1.2 if r in f[5] else 0.3)
            elif r == "H":
                srpt = best_other * (1.2 if v in f[7] else 0.3)
            else:
                srpt = 0.02 * b
            # 8: delay-srpt X % above nodelay-srpt, the worst cell H at 24 km/h; 15 % in G at the
            # highest speed, so that 6's SRPT max is not its min
            x = X_WORST[f[8]] if (r, v) == ("H", 24) else 15.0 if (r, v) == ("G", SPEEDS[-1]) else 5.0
            t[("delay-srpt", v, region)] = srpt
            t[("nodelay-srpt", v, region)] = srpt / (1 + x / 100)
    # 6: G at the highest speed, every non-SRPT mode 3x (high) or 1.9x (low, where it fails) the
    # SRPT max (criterion 2x; 1.9x is above 2x the SRPT min, max / 1.15); delay-stanley low but
    # reset unless it fails (summary_rows)
    vmax = SPEEDS[-1]
    s_max = max(t[(m, vmax, "G")] for m in SRPT)
    for m in NON_SRPT:
        t[(m, vmax, "G")] = s_max * (1.9 if m in f[6] or m == "delay-stanley" else 3.0)
    return t


def summary_rows(f: dict[int, object]) -> list[list[str]]:
    """summary.csv's rows (fields as written): every cell, regions A-H then lap."""
    t = rms_table(f)
    vmax = SPEEDS[-1]
    rows = []
    for m in MODES:
        for v in SPEEDS:
            for sd in SEEDS:
                for r in list(REGIONS) + ["lap"]:
                    e = t[(m, v, r)] * SEED_FACTOR[sd]
                    vm = v / 3.6 * (0.9 if "stanley" in m else 1.0)  # smith-stanley's H time: smith-lookahead's / 0.9
                    if m == "delay-srpt" and v == vmax and r in "BDGH":
                        # 10: 96 % (moderated) or 99 % of V_ref (where it fails)
                        vm *= 0.99 if r in f[10] else 0.96
                    length = LENGTH * (len(REGIONS) if r == "lap" else 1)
                    time = length / vm
                    if m == "delay-srpt" and r == "H":
                        time = LENGTH / (v / 3.6) * (1 + H_TIME[f[9]] / 100)  # 9: vs smith-lookahead
                    # 6: delay-stanley is reset in G at the highest speed (its error is low, but a
                    # reset counts as high) unless it fails there; nodelay-srpt where SRPT_RESET fails
                    resets = (m == "delay-stanley" and m not in f[6]) or (m == "nodelay-srpt" and SRPT_RESET in f[6])
                    reset = int(resets and v == vmax and r in ("G", "lap"))
                    rows.append([m, str(v), str(sd), r, f"{e:.6f}", f"{3 * e:.6f}", f"{time:.4f}",
                                 f"{vm:.5f}", str(reset)])
    return rows


def steer_rate_rows(fails: tuple) -> list[str]:
    """steer_rate.csv's rows: three samples per region and speed, the peak in the middle.

    C and H peak at 15.5 deg/s per km/h: 341 at 22 km/h, 372 at 24 (first over 360); the others
    at 5 per km/h. Where C or H fails: 16.5 per km/h, over from 22 km/h (363); where "others" fails, A is
    over the limit at 26 km/h. H's peak is negative (the slalom steers both ways)."""
    rows = []
    for v in SPEEDS:
        for r, (a, b) in BOUNDS.items():
            per_kmh = (16.5 if r in fails else 15.5) if r in "CH" else 5.0
            peak = per_kmh * v
            if "others" in fails and r == "A" and v == SPEEDS[-1]:
                peak = LIMIT + 10.0
            if r == "H":
                peak = -peak
            for s, rate in ((a + 1.0, 0.2 * peak), ((a + b) / 2, peak), (b - 1.0, 0.5 * peak)):
                rows.append(f"{s:g},{r},{v},{rate:.3f}")
    return rows


def transit_delays(k11: int) -> np.ndarray:
    """KS_FRAMES transit delays [s]: the truncated GEV's quantiles at (i - 1/2)/n (KS distance 1/2n),
    or at quantile levels shifted up by d (KS distance ~d): d = 1.5x or 4x the 5 % critical value."""
    n = KS_FRAMES
    crit = 1.36 / math.sqrt(n)
    d = (0.0, 1.5 * crit, 4.0 * crit)[k11]
    u = (np.arange(n) + 0.5) / n
    u = d + (1.0 - d) * u
    u = u * float(gev_cdf(np.array([GEV_TRUNC]))[0])  # the truncation: levels below F(0.300)
    z = (-np.log(u)) ** (-GEV_XI)
    return GEV_MU + GEV_SIGMA * (z - 1.0) / GEV_XI


def write_findings_sweep(root: str, scenario: list) -> None:
    """A sweep directory of a scenario: per finding 1..11 a verdict name or a tuple of failing units."""
    assert len(scenario) == 11
    f = fail_sets(scenario)
    track = os.path.join(root, "report", "track")
    os.makedirs(track)
    write(os.path.join(track, "regions.csv"),
          "region,s_start,s_end\n" + "".join(f"{r},{a:g},{b:g}\n" for r, (a, b) in BOUNDS.items()))
    write(os.path.join(track, "track.json"), json.dumps(
        {"steer_rate_limit_dps": LIMIT, "gusts": [],
         "regions": [{"name": r, "s_start": a, "s_end": b} for r, (a, b) in BOUNDS.items()]}, indent=2))
    write(os.path.join(track, "steer_rate.csv"),
          "s,region,speed_kmh,steer_rate_dps\n" + "".join(f"{x}\n" for x in steer_rate_rows(f[2])))
    rows = summary_rows(f)
    write(os.path.join(root, "summary.csv"), ",".join(COLUMNS) + "\n" + "".join(",".join(f) + "\n" for f in rows))
    # 11: one delay-mode run with a timeseries holds the transit delays
    m, v, sd = "delay-srpt", SPEEDS[0], 1
    run = os.path.join(root, "runs", f"{m}_{v}kmh_seed{sd}")
    os.makedirs(run)
    tau = transit_delays(f[11])
    write(os.path.join(run, "timeseries.csv"), TIMESERIES + "\n" + "".join(
        f"{i * 0.01:.2f},{i * 0.01 * v / 3.6:.4f},A,{i * 0.01 * v / 3.6:.4f},0,0,0,0,0,{v / 3.6:.4f},0,0,0,0,"
        f"0.06,{tau[i]:.7f},0.25,,,,,,,,,,0\n" for i in range(len(tau))))
    cell = [f for f in rows if f[:3] == [m, str(v), str(sd)]]
    write(os.path.join(run, "summary.json"), json.dumps(run_summary(m, float(v), sd, cell), indent=2))
    write_manifest(run)
