"""A sweep directory's inputs, all validated when it is opened (timeseries when first read).

summary.csv is required; delay_scale.csv, runs/, report/track/ and report/tuning/ are optional
(a figure without its inputs is skipped and named), but a file that is present must be valid:
its problems raise InputError and the report writes nothing.
"""

import os

import numpy as np

from .inputs import Problems
from .runs import check_run, read_timeseries
from .stats import MODES, mean_ci
from .summary import cell_name, cell_of, read_delay_scale, read_summary
from .track_files import read_centerline, read_regions, read_steer_rate, read_track_json, read_tuning

DRIVERS = ("lookahead", "stanley")


class Sweep:
    """The validated inputs of a report; `out` is where the figures are drawn (set by generate)."""

    def __init__(self, root: str):
        self.root = root
        self.report = os.path.join(root, "report")
        self.out = self.report
        self.track_dir = os.path.join(self.report, "track")
        self.tuning_dir = os.path.join(self.report, "tuning")
        problems = Problems()
        present = os.path.exists
        regions_csv = os.path.join(self.track_dir, "regions.csv")
        bounds = read_regions(regions_csv, problems) if present(regions_csv) else None
        tj = os.path.join(self.track_dir, "track.json")
        self.track = read_track_json(tj, problems, bounds) if present(tj) else None
        if bounds is None and self.track is not None and self.track["regions"]:
            bounds = self.track["regions"]
        self.bounds = bounds or {}
        names = list(bounds) if bounds else None
        cl = os.path.join(self.track_dir, "centerline.csv")
        self.centerline = read_centerline(cl, problems, bounds) if present(cl) else None
        sr = os.path.join(self.track_dir, "steer_rate.csv")
        self.steer_rate = read_steer_rate(sr, problems, bounds) if present(sr) else None
        self.tuning = {}
        for d in DRIVERS:
            p = os.path.join(self.tuning_dir, f"tuning_{d}.csv")
            if present(p):
                self.tuning[d] = read_tuning(p, problems)

        summary = os.path.join(root, "summary.csv")
        self.rows = read_summary(summary, problems, names)
        ds = os.path.join(root, "delay_scale.csv")
        self.scale_rows = read_delay_scale(ds, problems, names, self.rows, summary) if present(ds) else None
        if self.rows is not None and os.path.isdir(os.path.join(root, "runs")):
            self.check_runs(problems, summary, self.rows)
            if self.scale_rows is not None:
                self.check_runs(problems, ds, [r for r in self.scale_rows if r["scale"] != 1.0])
        problems.check()

        self.modes = [m for m in MODES if any(r["mode"] == m for r in self.rows)]
        self.speeds = sorted({r["speed"] for r in self.rows})
        self.seeds = sorted({r["seed"] for r in self.rows})
        self.regions = names or sorted({r["region"] for r in self.rows} - {"lap"})
        self.index: dict[tuple, list[dict]] = {}
        for r in self.rows:
            self.index.setdefault((r["mode"], r["speed"], r["region"]), []).append(r)

    def check_runs(self, problems: Problems, csv_path: str, rows: list[dict]) -> None:
        """Each cell's run directory, where there is one, against the cell's rows."""
        cells: dict[tuple, dict[str, dict]] = {}
        for r in rows:
            cells.setdefault(cell_of(r), {})[r["region"]] = r
        for cell, by_region in cells.items():
            run = os.path.join(self.root, "runs", cell_name(cell))
            if os.path.isdir(run):
                check_run(run, problems, cell, by_region, csv_path)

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

    def timeseries(self, mode: str, speed: float, seed: int, columns: list[str]) -> dict[str, np.ndarray] | None:
        """The named columns of a run's timeseries.csv, validated; None if the run has none."""
        path = os.path.join(self.root, "runs", cell_name((mode, speed, seed)), "timeseries.csv")
        if not os.path.exists(path):
            return None
        problems = Problems()
        ts = read_timeseries(path, problems, columns)
        problems.check()
        return ts

    def region_bounds(self):
        """{region: (s_start, s_end)} of the track export; empty without one."""
        return self.bounds
