"""A small synthetic sweep directory, valid in every file, for the selftest, the tests and the fuzzer."""

import hashlib
import json
import math
import os

import numpy as np

from .delay import GEV_MU, GEV_SIGMA, GEV_XI
from .summary import COLUMNS, SCALE_COLUMNS

MODES = ["smith-lookahead", "delay-srpt"]
SPEEDS = [14, 26]
SEEDS = [1, 2]
BOUNDS = {"A": (0.0, 50.0), "B": (50.0, 100.0)}
SCALES = [0, 2]  # beside 1, at the highest speed
TIMESERIES = ("t,s,region,x,y,z,roll,pitch,yaw,v,steer_wheel_deg,road_wheel_deg,cte,heading_err,tau1,"
              "tau2_transit,tau2_age,x_del,y_del,yaw_del,x_pred,y_pred,yaw_pred,x_ref,y_ref,yaw_ref,wind_mps")


def summary_csv(seed: int = 1) -> str:
    """summary.csv of the synthetic grid (deterministic for a seed), as sweep_command.cpp writes it."""
    rng = np.random.default_rng(seed)
    lines = [",".join(COLUMNS)]
    for m, v, sd, reg, vals in cells(rng):
        lines.append(f"{m},{v},{sd},{reg},{vals}")
    return "\n".join(lines) + "\n"


def cells(rng: np.random.Generator):
    """(mode, speed, seed, region, 'rms,max,time,vmean,reset') of every cell and region, then lap."""
    for m in MODES:
        for v in SPEEDS:
            for sd in SEEDS:
                base = 0.05 if m == "delay-srpt" else 0.2
                for reg in list(BOUNDS) + ["lap"]:
                    e = base * (1 + 0.1 * rng.random())
                    vm = v / 3.6 * (0.85 if m == "delay-srpt" else 1.0)
                    reset = 1 if (m == "smith-lookahead" and v == 26 and reg == "B" and sd == 2) else 0
                    yield m, v, sd, reg, f"{e:.6f},{3 * e:.6f},{50 / vm:.4f},{vm:.5f},{reset}"


def write_sweep(root: str) -> None:
    """A complete sweep: summary.csv, delay_scale.csv, runs/ and report/track, report/tuning."""
    rng = np.random.default_rng(1)
    track, tuning = os.path.join(root, "report", "track"), os.path.join(root, "report", "tuning")
    os.makedirs(track)
    os.makedirs(tuning)
    s = np.linspace(0, 100, 201)
    th = np.where(s < 50, 0.0, (s - 50) / 15.0)
    x = np.cumsum(np.cos(th)) * 0.5
    y = np.cumsum(np.sin(th)) * 0.5

    def region(si: float) -> str:
        return "A" if si < 50 else "B"
    write(os.path.join(track, "centerline.csv"), "s,x,y,heading,curvature,region,mu\n" + "".join(
        f"{s[i]:.3f},{x[i]:.4f},{y[i]:.4f},{th[i]:.5f},{0 if s[i] < 50 else 1 / 15:.5f},{region(s[i])},"
        f"{1.0 if region(s[i]) == 'A' else 0.7}\n" for i in range(len(s))))
    write(os.path.join(track, "regions.csv"),
          "region,s_start,s_end\n" + "".join(f"{k},{a},{b}\n" for k, (a, b) in BOUNDS.items()))
    write(os.path.join(track, "steer_rate.csv"), "s,region,speed_kmh,steer_rate_dps\n" + "".join(
        f"{si},{region(si)},{v},{v * 10 * (si > 50)}\n" for v in SPEEDS for si in s))
    write(os.path.join(track, "track.json"), json.dumps(
        {"steer_rate_limit_dps": 360, "cones": 0, "gusts": [{"center_s": 25.0, "from": "left"}],
         "regions": [{"name": k, "s_start": a, "s_end": b} for k, (a, b) in BOUNDS.items()]}, indent=2))
    for d in ("lookahead", "stanley"):
        write(os.path.join(tuning, f"tuning_{d}.csv"), "speed_kmh,gain,rms_cte_m,max_cte_m,reset\n" + "".join(
            f"{v},{g:.4f},{0.05 + 0.02 * math.log(g) ** 2:.4f},{0.1 + 0.04 * math.log(g) ** 2:.4f},0\n"
            for v in SPEEDS for g in np.geomspace(0.1, 10, 8)))
    summary = summary_csv()
    write(os.path.join(root, "summary.csv"), summary)
    scaled = [",".join(SCALE_COLUMNS)]
    for line in summary.splitlines()[1:]:
        f = line.split(",")
        scaled.append(",".join(f[:3] + ["1"] + f[3:]))
    rows = [line.split(",") for line in summary.splitlines()[1:]]
    for m in MODES:
        for sd in SEEDS:
            for sc in SCALES:
                for f in rows:
                    if f[0] == m and f[1] == str(SPEEDS[-1]) and f[2] == str(sd):
                        rms = float(f[4]) * (0.5 + sc)
                        scaled.append(",".join(f[:3] + [str(sc), f[3], f"{rms:.6f}", f"{3 * rms:.6f}"] + f[6:]))
    write(os.path.join(root, "delay_scale.csv"), "\n".join(scaled) + "\n")
    by_cell: dict[tuple, list[list[str]]] = {}
    for f in rows:
        by_cell.setdefault((f[0], f[1], f[2]), []).append(f)
    for (m, v, sd), regs in by_cell.items():
        run = os.path.join(root, "runs", f"{m}_{v}kmh_seed{sd}")
        os.makedirs(run)
        tau = GEV_MU + GEV_SIGMA * ((-np.log(rng.random(400))) ** (-GEV_XI) - 1) / GEV_XI
        tau = np.minimum(tau, 0.299)
        write(os.path.join(run, "timeseries.csv"), TIMESERIES + "\n" + "".join(
            f"{i * 0.01:.2f},{s[i]:.3f},{region(s[i])},{x[i] + 0.1 * rng.standard_normal():.4f},{y[i]:.4f},0,0,0,"
            f"{th[i]:.4f},{int(v) / 3.6:.3f},1.0,0.06,0.01,0.0,0.06,{tau[i // 2]:.4f},0.25,,,,,,,,,,0\n"
            for i in range(len(s))))
        write(os.path.join(run, "summary.json"), json.dumps(run_summary(m, float(v), int(sd), regs), indent=2))
        write_manifest(run)


def write_manifest(run: str) -> None:
    """The run's manifest.json over its files, as teleopsim run writes it last."""
    files = []
    for name in sorted(os.listdir(run)):
        path = os.path.join(run, name)
        if name != "manifest.json" and os.path.isfile(path):
            with open(path, "rb") as f:
                data = f.read()
            files.append({"path": name, "bytes": len(data), "sha256": hashlib.sha256(data).hexdigest()})
    write(os.path.join(run, "manifest.json"),
          json.dumps({"teleopsim": "synthetic", "experiment": "synthetic", "files": files}, indent=2))


def run_summary(mode: str, speed: float, seed: int, rows: list[list[str]]) -> dict:
    """A run's summary.json with the metrics of its summary.csv rows."""
    def metrics(f: list[str]) -> dict:
        return {"region": f[3], "rms_cte_m": float(f[4]), "max_cte_m": float(f[5]), "max_heading_err_rad": 0.1,
                "time_s": float(f[6]), "mean_speed_mps": float(f[7]), "reset": f[8] == "1"}
    return {"mode": mode, "speed_kmh": speed, "seed": seed, "track": "synthetic", "vehicle": "sedan",
            "finished": True, "resets": sum(f[8] == "1" for f in rows), "sim_time_s": 2.0,
            "lap": metrics(rows[-1]), "regions": [metrics(f) for f in rows[:-1]]}


def write(path: str, text: str) -> None:
    with open(path, "w") as f:
        f.write(text)
