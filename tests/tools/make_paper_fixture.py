#!/usr/bin/env python3
"""Extract from a paper sweep what the report's findings read, into tests/tools/data/paper_sweep/
(the fixture of report_paper_test.py). Rerun it whenever docs/paper_reproduction.md is
regenerated, from the same sweep:

  build/release/bin/teleopsim sweep --out SWEEP          (the paper grid: 8 modes x 14-26 km/h)
  build/release/bin/teleopsim track --config SWEEP/config.resolved.toml --out SWEEP/report/track
  /usr/bin/python3 tests/tools/make_paper_fixture.py SWEEP

What is kept (the findings' inputs, no more):
- summary.csv, whole: the findings read every region row and the lap rows, and the reader checks
  the complete mode x speed x seed grid;
- report/track/regions.csv, whole, and track.json cut to what the reader takes (the steer-rate
  limit, the regions, the gusts);
- report/track/steer_rate.csv cut to its peak |rate| row per region (by the regions' bounds, ends
  included, as finding 2 reads them) and speed: finding 2 takes exactly these maxima;
- transit.json: the KS distance, frame count and mean of the delay modes' transit delays
  (collect_transit and ks_truncated over the runs' timeseries, which are not kept).
"""

import json
import os
import shutil
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "tools"))

from teleopsim_report.delay import collect_transit, ks_truncated  # noqa: E402
from teleopsim_report.sweep import Sweep  # noqa: E402

OUT = os.path.join(HERE, "data", "paper_sweep")


def main(argv: list[str]) -> int:
    if len(argv) != 2:
        sys.stderr.write(__doc__)
        return 2
    src = argv[1]
    sw = Sweep(src)  # validated as the report validates it
    if sw.steer_rate is None or sw.track is None:
        sys.stderr.write(f"{src}/report/track: no steer_rate.csv or track.json (run teleopsim track, above)\n")
        return 1
    track = os.path.join(OUT, "report", "track")
    shutil.rmtree(OUT, ignore_errors=True)
    os.makedirs(track)
    shutil.copyfile(os.path.join(src, "summary.csv"), os.path.join(OUT, "summary.csv"))
    shutil.copyfile(os.path.join(src, "report", "track", "regions.csv"), os.path.join(track, "regions.csv"))
    with open(os.path.join(src, "report", "track", "track.json")) as f:
        doc = json.load(f)
    cut = {"steer_rate_limit_dps": doc["steer_rate_limit_dps"],
           "regions": [{k: r[k] for k in ("name", "s_start", "s_end")} for r in doc["regions"]],
           "gusts": [{k: g[k] for k in ("center_s", "from")} for g in doc["gusts"]]}
    with open(os.path.join(track, "track.json"), "w") as f:
        f.write(json.dumps(cut, indent=2) + "\n")
    with open(os.path.join(src, "report", "track", "steer_rate.csv")) as f:
        header, *lines = f.read().splitlines()
    keep = set()
    for a, b in sw.region_bounds().values():
        best = {}
        for i, line in enumerate(lines):
            s, _, v, rate = line.split(",")
            if a <= float(s) <= b and (v not in best or abs(float(rate)) > best[v][0]):
                best[v] = (abs(float(rate)), i)
        keep |= {i for _, i in best.values()}
    with open(os.path.join(track, "steer_rate.csv"), "w") as f:
        f.write(header + "\n" + "".join(lines[i] + "\n" for i in sorted(keep)))
    samples, runs = collect_transit(sw)
    with open(os.path.join(OUT, "transit.json"), "w") as f:
        f.write(json.dumps({"ks_distance": ks_truncated(samples), "frames": int(samples.size),
                            "mean_s": float(samples.mean()), "runs": runs}, indent=2) + "\n")
    print(f"wrote {OUT}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
