"""Reading a sweep's CSVs: summary, delay scale, run timeseries and the track export."""

import csv
import json
import os

import numpy as np

from .stats import MODES, mean_ci, speed_key

def read_csv_dicts(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def to_float(x):
    try:
        return float(x)
    except (TypeError, ValueError):
        return float("nan")


def read_summary(path, with_scale=False):
    rows = []
    for r in read_csv_dicts(path):
        try:
            row = {
                "mode": r["mode"].strip(), "speed": float(r["speed_kmh"]), "seed": int(float(r["seed"])),
                "region": r["region"].strip(), "rms": to_float(r["rms_cte_m"]),
                "max": to_float(r["max_cte_m"]), "time": to_float(r["time_s"]),
                "vmean": to_float(r["mean_speed_mps"]),
                "reset": str(r.get("reset", "0")).strip().lower() in ("1", "true", "yes"),
            }
            if with_scale:
                row["scale"] = float(r["delay_scale"])
        except (KeyError, ValueError):
            continue
        rows.append(row)
    return rows


def read_columns(path, columns, max_rows=None):
    """Only the named columns of a (large) CSV as float arrays; NaN for empty/non-numeric cells,
    None for a column that is absent."""
    with open(path, newline="") as f:
        reader = csv.reader(f)
        header = next(reader)
        index = {name: i for i, name in enumerate(header)}
        want = [(c, index.get(c)) for c in columns]
        data = {c: [] for c in columns}
        for n, row in enumerate(reader):
            if max_rows is not None and n >= max_rows:
                break
            for c, i in want:
                if i is None:
                    continue
                cell = row[i] if i < len(row) else ""
                try:
                    data[c].append(float(cell))
                except ValueError:
                    data[c].append(float("nan") if c != "region" else cell)
    out = {}
    for c, i in want:
        if i is None:
            out[c] = None
        elif c == "region":
            out[c] = np.asarray(data[c], dtype=object)
        else:
            out[c] = np.asarray(data[c], dtype=float)
    return out


class Sweep:
    def __init__(self, root):
        self.root = root
        self.report = os.path.join(root, "report")
        self.rows = read_summary(os.path.join(root, "summary.csv"))
        ds = os.path.join(root, "delay_scale.csv")
        self.scale_rows = read_summary(ds, with_scale=True) if os.path.exists(ds) else None
        present = {r["mode"] for r in self.rows}
        self.modes = [m for m in MODES if m in present] + sorted(present - set(MODES))
        self.speeds = sorted({r["speed"] for r in self.rows})
        self.seeds = sorted({r["seed"] for r in self.rows})
        self.regions = sorted({r["region"] for r in self.rows if r["region"] != "lap"})
        self.index = {}
        for r in self.rows:
            self.index.setdefault((r["mode"], r["speed"], r["region"]), []).append(r)
        self.track_dir = os.path.join(self.report, "track")
        self.tuning_dir = os.path.join(self.report, "tuning")
        self.track_json = None
        tj = os.path.join(self.track_dir, "track.json")
        if os.path.exists(tj):
            try:
                with open(tj) as f:
                    self.track_json = json.load(f)
            except (OSError, ValueError):
                self.track_json = None
        self.centerline = None
        cl = os.path.join(self.track_dir, "centerline.csv")
        if os.path.exists(cl):
            c = read_columns(cl, ["s", "x", "y", "heading", "curvature", "region", "mu"])
            if c["x"] is not None and c["x"].size > 1:
                self.centerline = c

    def cell(self, mode, speed, region, key="rms"):
        """(mean, ci, n) of a metric over seeds."""
        rs = self.index.get((mode, speed, region), [])
        m, ci = mean_ci([r[key] for r in rs])
        return m, ci, len(rs)

    def mean(self, mode, speed, region, key="rms"):
        return self.cell(mode, speed, region, key)[0]

    def resets(self, mode, speed, region):
        return sum(1 for r in self.index.get((mode, speed, region), []) if r["reset"])

    def has(self, *modes):
        return all(m in self.modes for m in modes)

    def run_dir(self, mode, speed, seed, scale=None):
        name = f"{mode}_{speed_key(speed)}kmh_seed{seed}"
        if scale is not None:
            name += f"_ds{scale:g}"
        return os.path.join(self.root, "runs", name)

    def timeseries(self, mode, speed, seed, columns):
        path = os.path.join(self.run_dir(mode, speed, seed), "timeseries.csv")
        if not os.path.exists(path):
            return None
        return read_columns(path, columns)

    def region_bounds(self):
        """{region: (s_start, s_end)} from track.json, track/regions.csv or a run's regions.csv."""
        if self.track_json and isinstance(self.track_json.get("regions"), list):
            out = {}
            for r in self.track_json["regions"]:
                name = r.get("name", r.get("region", r.get("id")))
                if name is not None and "s_start" in r and "s_end" in r:
                    out[str(name)] = (float(r["s_start"]), float(r["s_end"]))
            if out:
                return out
        candidates = [os.path.join(self.track_dir, "regions.csv")]
        runs = os.path.join(self.root, "runs")
        if os.path.isdir(runs):
            candidates += [os.path.join(runs, d, "regions.csv") for d in sorted(os.listdir(runs))[:3]]
        for p in candidates:
            if os.path.exists(p):
                try:
                    rows = read_csv_dicts(p)
                    name = "region" if rows and "region" in rows[0] else "name"
                    return {r[name]: (float(r["s_start"]), float(r["s_end"])) for r in rows}
                except (KeyError, ValueError, OSError):
                    continue
        return {}
