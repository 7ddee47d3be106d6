"""The selftest: a tiny synthetic sweep in a temp dir, reported twice (full and degraded)."""

import json
import math
import os
import shutil
import tempfile

import numpy as np

from .delay import GEV_MU, GEV_SIGMA, GEV_XI
from .generate import generate

def selftest():
    tmp = tempfile.mkdtemp(prefix="teleopsim_report_selftest_")
    try:
        rng = np.random.default_rng(1)
        modes, speeds, seeds, regions = ["smith-lookahead", "delay-srpt"], [14, 26], [1, 2], ["A", "B"]
        bounds = {"A": (0.0, 50.0), "B": (50.0, 100.0)}
        os.makedirs(os.path.join(tmp, "report", "track"))
        os.makedirs(os.path.join(tmp, "report", "tuning"))
        s = np.linspace(0, 100, 201)
        th = np.where(s < 50, 0.0, (s - 50) / 15.0)
        x = np.cumsum(np.cos(th)) * 0.5
        y = np.cumsum(np.sin(th)) * 0.5
        with open(os.path.join(tmp, "report", "track", "centerline.csv"), "w") as f:
            f.write("s,x,y,heading,curvature,region,mu\n")
            for i in range(len(s)):
                reg = "A" if s[i] < 50 else "B"
                f.write(f"{s[i]:.3f},{x[i]:.4f},{y[i]:.4f},{th[i]:.5f},{0 if s[i] < 50 else 1 / 15:.5f},{reg},"
                        f"{1.0 if reg == 'A' else 0.7}\n")
        with open(os.path.join(tmp, "report", "track", "regions.csv"), "w") as f:
            f.write("region,s_start,s_end\n" + "".join(f"{k},{a},{b}\n" for k, (a, b) in bounds.items()))
        with open(os.path.join(tmp, "report", "track", "steer_rate.csv"), "w") as f:
            f.write("s,region,speed_kmh,steer_rate_dps\n")
            for v in speeds:
                for si in s:
                    f.write(f"{si},{'A' if si < 50 else 'B'},{v},{v * 10 * (si > 50)}\n")
        with open(os.path.join(tmp, "report", "track", "track.json"), "w") as f:
            json.dump({"steer_rate_limit_dps": 360, "cones": 0, "gusts": [{"center_s": 25.0}],
                       "regions": [{"name": k, "s_start": a, "s_end": b} for k, (a, b) in bounds.items()]}, f)
        for d in ("lookahead", "stanley"):
            with open(os.path.join(tmp, "report", "tuning", f"tuning_{d}.csv"), "w") as f:
                f.write("speed_kmh,gain,rms_cte_m,max_cte_m,reset\n")
                for v in speeds:
                    for g in np.geomspace(0.1, 10, 8):
                        e = 0.05 + 0.02 * math.log(g) ** 2
                        f.write(f"{v},{g:.4f},{e:.4f},{2 * e:.4f},0\n")
        with open(os.path.join(tmp, "summary.csv"), "w") as f:
            f.write("mode,speed_kmh,seed,region,rms_cte_m,max_cte_m,time_s,mean_speed_mps,reset\n")
            for m in modes:
                for v in speeds:
                    for sd in seeds:
                        base = 0.05 if m == "delay-srpt" else 0.2
                        for reg in regions + ["lap"]:
                            e = base * (1 + 0.1 * rng.random())
                            vm = v / 3.6 * (0.85 if m == "delay-srpt" else 1.0)
                            f.write(f"{m},{v},{sd},{reg},{e:.4f},{3 * e:.4f},{50 / vm:.3f},{vm:.3f},"
                                    f"{1 if (m == 'smith-lookahead' and v == 26 and reg == 'B' and sd == 2) else 0}\n")
                        run = os.path.join(tmp, "runs", f"{m}_{v}kmh_seed{sd}")
                        os.makedirs(run)
                        with open(os.path.join(run, "timeseries.csv"), "w") as f2:
                            f2.write("t,s,region,x,y,z,roll,pitch,yaw,v,steer_wheel_deg,road_wheel_deg,cte,"
                                     "heading_err,tau1,tau2_transit,tau2_age,x_del,y_del,yaw_del,x_pred,y_pred,"
                                     "yaw_pred,x_ref,y_ref,yaw_ref,wind_mps\n")
                            tau = GEV_MU + GEV_SIGMA * ((-np.log(rng.random(400))) ** (-GEV_XI) - 1) / GEV_XI
                            tau = np.minimum(tau, 0.299)
                            for i in range(len(s)):
                                f2.write(f"{i * 0.01:.2f},{s[i]:.3f},{'A' if s[i] < 50 else 'B'},"
                                         f"{x[i] + 0.1 * rng.standard_normal():.4f},{y[i]:.4f},0,0,0,{th[i]:.4f},"
                                         f"{v / 3.6:.3f},1.0,0.06,0.01,0.0,0.06,{tau[i // 2]:.4f},0.25,,,,,,,,,,0\n")
        with open(os.path.join(tmp, "delay_scale.csv"), "w") as f:
            f.write("mode,speed_kmh,seed,delay_scale,region,rms_cte_m,max_cte_m,time_s,mean_speed_mps,reset\n")
            for m in modes:
                for sd in seeds:
                    for sc in (0, 1, 2):
                        f.write(f"{m},26,{sd},{sc},lap,{0.1 * (1 + sc) * (1 + 0.1 * sd):.4f},0.5,100,7,0\n")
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
        shutil.rmtree(os.path.join(tmp, "report"))
        os.remove(os.path.join(tmp, "delay_scale.csv"))
        lines = open(os.path.join(tmp, "summary.csv")).read().splitlines()
        with open(os.path.join(tmp, "summary.csv"), "w") as f:
            f.write("\n".join([lines[0]] + [l for l in lines[1:] if l.split(",")[2] == "1"]) + "\n")
        written, skipped, F = generate(tmp)
        assert os.path.exists(os.path.join(tmp, "report", "report.html"))
        names = {n for n, _ in skipped}
        assert {"06_trajectory.png", "delay_scale.png", "04_kStanley.png"} <= names, skipped
        assert "Figures not produced" in open(os.path.join(tmp, "report", "report.md")).read()
        print("report.py: selftest passed")
        return 0
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
