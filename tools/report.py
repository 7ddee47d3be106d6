#!/usr/bin/env python3
"""Figures, tables and findings of a teleopsim sweep (paper section V).

Usage:
  tools/report.py SWEEP      writes SWEEP/report/{*.png,report.md,report.html}
  tools/report.py --selftest builds a tiny synthetic sweep in a temp dir and checks the report

Inputs (docs/design.md section 8.5): SWEEP/summary.csv (required), SWEEP/delay_scale.csv (optional),
SWEEP/runs/<mode>_<speed>kmh_seed<N>[_ds<scale>]/timeseries.csv, SWEEP/report/track/*
(centerline.csv, regions.csv, steer_rate.csv, track.json) and SWEEP/report/tuning/tuning_*.csv.
Every figure whose inputs are missing is skipped and the report says so; only a missing summary.csv
is an error. Needs numpy and matplotlib (Debian: python3-numpy python3-matplotlib).
"""

import os
import sys

try:
    import numpy as np
    import matplotlib
except ImportError:  # e.g. a pyenv python3 first in PATH: fall back to Debian's interpreter
    _debian = "/usr/bin/python3"
    if os.path.exists(_debian) and os.path.realpath(sys.executable) != os.path.realpath(_debian) \
            and not os.environ.get("TELEOPSIM_REPORT_REEXEC"):
        os.environ["TELEOPSIM_REPORT_REEXEC"] = "1"
        os.execv(_debian, [_debian] + sys.argv)
    sys.stderr.write("report.py: needs numpy and matplotlib: apt-get install python3-numpy "
                     "python3-matplotlib (or run tools/setup)\n")
    sys.exit(2)

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402
from matplotlib.patches import Rectangle  # noqa: E402

import csv  # noqa: E402
import html  # noqa: E402
import json  # noqa: E402
import math  # noqa: E402
import re  # noqa: E402
import shutil  # noqa: E402
import tempfile  # noqa: E402

DPI = 120
MODES = ["nodelay-lookahead", "delay-lookahead", "smith-lookahead",
         "nodelay-stanley", "delay-stanley", "smith-stanley",
         "nodelay-srpt", "delay-srpt"]
COLORS = {
    "nodelay-lookahead": "#7f7f7f", "delay-lookahead": "#d62728", "smith-lookahead": "#2ca02c",
    "nodelay-stanley": "#bcbd22", "delay-stanley": "#ff9896", "smith-stanley": "#98df8a",
    "nodelay-srpt": "#1f77b4", "delay-srpt": "#9467bd",
}
SMITH = ["smith-lookahead", "smith-stanley"]
SRPT = ["nodelay-srpt", "delay-srpt"]
DELAYED = ["delay-lookahead", "smith-lookahead", "delay-stanley", "smith-stanley", "delay-srpt"]
GEV_XI, GEV_MU, GEV_SIGMA, GEV_TRUNC = 0.29, 0.200, 0.009, 0.300
TAU1 = 0.060

# two-sided 95 % Student-t critical values, df = 1..30
T975 = [12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179,
        2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064,
        2.060, 2.056, 2.052, 2.048, 2.045, 2.042]


def t975(df):
    if df < 1:
        return float("nan")
    if df <= 30:
        return T975[df - 1]
    if df <= 60:
        return 2.042 + (2.000 - 2.042) * (df - 30) / 30.0
    if df <= 120:
        return 2.000 + (1.980 - 2.000) * (df - 60) / 60.0
    return 1.960


def mean_ci(values):
    """Mean and 95 % half-width (t over seeds); half-width None with fewer than 2 values."""
    v = np.asarray([x for x in values if x is not None and np.isfinite(x)], dtype=float)
    if v.size == 0:
        return float("nan"), None
    if v.size < 2:
        return float(v.mean()), None
    return float(v.mean()), float(t975(v.size - 1) * v.std(ddof=1) / math.sqrt(v.size))


def fnum(x, digits=3):
    if x is None or (isinstance(x, float) and not np.isfinite(x)):
        return "n/a"
    return f"{x:.{digits}f}"


def fmt_ci(m, ci, digits=3):
    if not np.isfinite(m):
        return "–"
    return fnum(m, digits) if ci is None else f"{fnum(m, digits)} ± {fnum(ci, digits)}"


def speed_key(v):
    """Speeds as they appear in file names ('26' not '26.0')."""
    return f"{v:g}"


# ----------------------------------------------------------------------------------------- inputs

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


# ---------------------------------------------------------------------------------------- figures

def save(fig, sw, name):
    path = os.path.join(sw.report, name)
    fig.savefig(path, dpi=DPI)
    plt.close(fig)
    return path


def shade_regions(ax, bounds, label_y=None):
    for i, (name, (a, b)) in enumerate(sorted(bounds.items(), key=lambda kv: kv[1][0])):
        if i % 2 == 0:
            ax.axvspan(a, b, color="0.92", zorder=0)
        ax.axvline(a, color="0.7", lw=0.6, zorder=0)
        y = label_y if label_y is not None else 0.98
        ax.text((a + b) / 2, y, name, transform=ax.get_xaxis_transform(), ha="center", va="top",
                fontsize=9, color="0.3")


def draw_track(ax, sw, lw=1.0, color="0.6", mu_colors=False):
    c = sw.centerline
    if mu_colors:
        pts = np.column_stack([c["x"], c["y"]])
        segs = np.stack([pts[:-1], pts[1:]], axis=1)
        mu = c["mu"] if c["mu"] is not None else np.ones(len(pts))
        lc = LineCollection(segs, cmap="viridis", norm=plt.Normalize(0.2, 1.0), linewidths=lw)
        lc.set_array(0.5 * (mu[:-1] + mu[1:]))
        ax.add_collection(lc)
        return lc
    ax.plot(c["x"], c["y"], color=color, lw=lw, zorder=1)
    return None


def region_points(sw, name):
    c = sw.centerline
    if c["region"] is None:
        return None
    mask = c["region"] == name
    if not mask.any():
        return None
    return c["x"][mask], c["y"][mask]


def fig_track(sw):
    c = sw.centerline
    fig, ax = plt.subplots(figsize=(8, 6.5))
    # mu patches: a wide band under the centreline where mu < 1
    mu = c["mu"] if c["mu"] is not None else np.ones(len(c["x"]))
    low = mu < 0.999
    ax.scatter(c["x"][low], c["y"][low], c=mu[low], cmap="viridis", vmin=0.2, vmax=1.0, s=60,
               alpha=0.35, edgecolors="none", zorder=1)
    lc = draw_track(ax, sw, lw=2.5, mu_colors=True)
    cb = fig.colorbar(lc, ax=ax, shrink=0.7)
    cb.set_label("road adherence μ")
    # region labels, offset along the left normal
    span = max(np.ptp(c["x"]), np.ptp(c["y"]), 1.0)
    heading = c["heading"] if c["heading"] is not None else np.arctan2(np.gradient(c["y"]), np.gradient(c["x"]))
    for name in sw.region_bounds() or sorted(set(c["region"])) if c["region"] is not None else []:
        mask = c["region"] == name
        if not mask.any():
            continue
        idx = np.flatnonzero(mask)
        i = idx[len(idx) // 2]
        nx, ny = -math.sin(heading[i]), math.cos(heading[i])
        off = 0.06 * span
        ax.annotate(name, (c["x"][i], c["y"][i]), (c["x"][i] + off * nx, c["y"][i] + off * ny),
                    ha="center", va="center", fontsize=12, fontweight="bold",
                    arrowprops=dict(arrowstyle="-", color="0.5", lw=0.6))
        ax.plot(c["x"][idx[0]], c["y"][idx[0]], "|", color="k", ms=10, zorder=3)
    # C and H (cones; their positions are not in track.json): mark the regions
    for name, text in (("C", "double lane change (cones)"), ("H", "slalom (cones)")):
        p = region_points(sw, name)
        if p is None:
            continue
        ax.plot(p[0], p[1], color="orange", lw=7, alpha=0.4, zorder=0, solid_capstyle="round")
        ax.text(np.mean(p[0]), np.mean(p[1]), text, fontsize=7, color="darkorange", ha="center",
                va="center", zorder=4)
    # gusts: arrow across the track at each gust centre
    gusts = (sw.track_json or {}).get("gusts", []) or []
    for g in gusts:
        s0 = g.get("center_s") if isinstance(g, dict) else None
        if s0 is None:
            continue
        i = int(np.argmin(np.abs(c["s"] - float(s0))))
        nx, ny = -math.sin(heading[i]), math.cos(heading[i])
        sign = 1.0  # +1: the wind comes from the right of the driving direction
        frm = str(g.get("from", "")).lower()
        for k in ([] if frm in ("left", "right") else ["direction", "sign", "side", "peak_mps"]):
            if k in g:
                try:
                    sign = -1.0 if float(g[k]) < 0 else 1.0
                except (TypeError, ValueError):
                    sign = -1.0 if str(g[k]).lower() in ("right", "-", "negative") else 1.0
                break
        if frm in ("left", "right"):
            sign = -1.0 if frm == "left" else 1.0
        L = 0.08 * span
        # arrow points the way the wind blows: from the side it comes from, across the track
        x0, y0 = c["x"][i] - sign * L * nx, c["y"][i] - sign * L * ny
        ax.annotate("", (c["x"][i], c["y"][i]), (x0, y0),
                    arrowprops=dict(arrowstyle="-|>", color="tab:blue", lw=2))
        ax.text(x0, y0, "gust", color="tab:blue", fontsize=8, ha="center", va="center")
    ax.plot(c["x"][0], c["y"][0], "k>", ms=8, zorder=5)
    ax.text(c["x"][0], c["y"][0], "  start", fontsize=8, va="bottom")
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    length = float(c["s"][-1]) if c["s"] is not None else float("nan")
    ax.set_title(f"Track, regions A–H ({length:.0f} m)")
    ax.grid(alpha=0.3)
    fig.tight_layout()
    return save(fig, sw, "06_trajectory.png")


def fig_tuning(sw, driver, name):
    path = os.path.join(sw.tuning_dir, f"tuning_{driver}.csv")
    rows = read_csv_dicts(path)
    by_speed = {}
    for r in rows:
        try:
            by_speed.setdefault(float(r["speed_kmh"]), []).append(
                (float(r["gain"]), to_float(r["rms_cte_m"]),
                 str(r.get("reset", "0")).strip() in ("1", "true")))
        except (KeyError, ValueError):
            continue
    if not by_speed:
        raise ValueError(f"{path} has no rows")
    fig, ax = plt.subplots(figsize=(7, 4.5))
    cmap = plt.get_cmap("plasma")
    speeds = sorted(by_speed)
    chosen = {}
    for k, v in enumerate(speeds):
        pts = sorted(by_speed[v])
        g = np.array([p[0] for p in pts])
        e = np.array([p[1] for p in pts])
        rs = np.array([p[2] for p in pts])
        col = cmap(k / max(1, len(speeds) - 1) * 0.85)
        ax.plot(g, e, "o-", color=col, ms=3, lw=1.2, label=f"{v:g} km/h")
        if rs.any():
            ax.plot(g[rs], e[rs], "x", color=col, ms=7)
        ok = np.isfinite(e) & ~rs
        if ok.any():
            j = np.flatnonzero(ok)[np.argmin(e[ok])]
            chosen[v] = (g[j], e[j])
            ax.plot(g[j], e[j], "*", color=col, ms=14, mec="k", zorder=5)
    ax.set_xscale("log")
    finite = np.array([p[1] for v in speeds for p in by_speed[v] if np.isfinite(p[1])])
    if finite.size and finite.max() / max(finite.min(), 1e-9) > 50:
        ax.set_yscale("log")
    label = {"lookahead": "look-ahead gain K", "stanley": "Stanley gain k"}[driver]
    ax.set_xlabel(label + " (log)")
    ax.set_ylabel("RMS cross-track error, region A [m]")
    ax.set_title(f"{driver} driver tuning (no delay); ★ chosen minimum, × reset")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8, ncol=2)
    fig.tight_layout()
    return save(fig, sw, name), chosen


def fig_steer_rate(sw):
    rows = read_csv_dicts(os.path.join(sw.track_dir, "steer_rate.csv"))
    by_speed = {}
    for r in rows:
        by_speed.setdefault(float(r["speed_kmh"]), []).append((float(r["s"]), float(r["steer_rate_dps"])))
    limit = (sw.track_json or {}).get("steer_rate_limit_dps")
    fig, ax = plt.subplots(figsize=(10, 4.5))
    shade_regions(ax, sw.region_bounds())
    cmap = plt.get_cmap("viridis")
    speeds = sorted(by_speed)
    peaks = {}
    for k, v in enumerate(speeds):
        pts = sorted(by_speed[v])
        s = np.array([p[0] for p in pts])
        r = np.abs(np.array([p[1] for p in pts]))
        peaks[v] = (s, r)
        ax.plot(s, r, color=cmap(k / max(1, len(speeds) - 1) * 0.9), lw=1, label=f"{v:g} km/h")
    if limit is not None:
        ax.axhline(float(limit), color="r", ls="--", lw=1.5, label=f"limit {float(limit):g} °/s")
    ax.set_xlabel("s [m]")
    ax.set_ylabel("steering-wheel rate requirement [°/s]")
    ax.set_title("Steer-rate requirement |dδ/ds|·V·ratio along the track")
    ax.legend(fontsize=7, ncol=1, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    ax.grid(alpha=0.3)
    fig.tight_layout()
    return save(fig, sw, "10_steerRateRequirement.png"), by_speed, limit


def fig_bars(sw):
    speeds = sw.speeds
    n = len(speeds)
    ncols = 1 if n == 1 else 2
    nrows = int(math.ceil(n / ncols))
    fig, axes = plt.subplots(nrows, ncols, figsize=(6.5 * ncols, 2.8 * nrows + 0.6), squeeze=False,
                             sharey=False)
    regions = sw.regions
    nm = len(sw.modes)
    width = 0.8 / max(nm, 1)
    x = np.arange(len(regions))
    for k, v in enumerate(speeds):
        ax = axes[k // ncols][k % ncols]
        for j, mode in enumerate(sw.modes):
            means, cis, rs = [], [], []
            for reg in regions:
                m, ci, _ = sw.cell(mode, v, reg)
                means.append(m)
                cis.append(ci if ci is not None else 0.0)
                rs.append(sw.resets(mode, v, reg))
            pos = x - 0.4 + width * (j + 0.5)
            ax.bar(pos, means, width, color=COLORS.get(mode, None), label=mode,
                   yerr=cis if len(sw.seeds) > 1 else None, capsize=1.5, error_kw=dict(lw=0.6))
            for p, m, r in zip(pos, means, rs):
                if r and np.isfinite(m):
                    ax.text(p, m, "R", ha="center", va="bottom", fontsize=6, color="k")
        ax.set_xticks(x)
        ax.set_xticklabels(regions)
        ax.set_yscale("log")
        ax.set_title(f"V_ref = {v:g} km/h", fontsize=10)
        ax.set_ylabel("RMS CTE [m]")
        ax.grid(alpha=0.3, axis="y", which="both")
    for k in range(n, nrows * ncols):
        axes[k // ncols][k % ncols].axis("off")
    handles, labels = axes[0][0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="upper center", ncol=min(4, nm), fontsize=8)
    ci_note = f"95 % CI over {len(sw.seeds)} seeds (t)" if len(sw.seeds) > 1 else "one seed, no CI"
    fig.suptitle(f"RMS cross-track error per region ({ci_note}; R = reset in ≥1 seed)", y=0.0,
                 va="bottom", fontsize=9)
    fig.tight_layout(rect=(0, 0.03, 1, 1 - 0.5 / (2.8 * nrows + 0.6) - 0.03))
    return save(fig, sw, "08_crossTrackError3dBars.png")


def fig_completion(sw):
    regs = [r for r in ("B", "D", "G", "H") if r in sw.regions]
    modes = [m for m in ["delay-srpt"] + SMITH if m in sw.modes]
    fig, axes = plt.subplots(1, len(regs), figsize=(3.2 * len(regs), 3.6), squeeze=False)
    for ax, reg in zip(axes[0], regs):
        nm = len(modes)
        width = 0.8 / nm
        x = np.arange(len(sw.speeds))
        for j, mode in enumerate(modes):
            cells = [sw.cell(mode, v, reg, "time") for v in sw.speeds]
            pos = x - 0.4 + width * (j + 0.5)
            ax.bar(pos, [c[0] for c in cells], width, color=COLORS[mode],
                   label=mode, yerr=[c[1] or 0 for c in cells] if len(sw.seeds) > 1 else None,
                   capsize=1.5, error_kw=dict(lw=0.6))
            for p_, c_, v in zip(pos, cells, sw.speeds):
                if sw.resets(mode, v, reg) and np.isfinite(c_[0]):
                    ax.text(p_, c_[0], "R", ha="center", va="bottom", fontsize=7)
        ax.set_xticks(x)
        ax.set_xticklabels([f"{v:g}" for v in sw.speeds], fontsize=8)
        ax.set_xlabel("V_ref [km/h]")
        ax.set_title(f"region {reg}")
        ax.grid(alpha=0.3, axis="y")
    axes[0][0].set_ylabel("completion time [s]")
    axes[0][0].legend(fontsize=7)
    fig.suptitle("Completion time, SRPT (delay) vs the Smith modes (R = reset: a lost car ends its "
                 "region early, so its time is not comparable)", fontsize=9)
    fig.tight_layout()
    return save(fig, sw, "11_completionTime.png")


def break_jumps(x, y, jump=2.0):
    """NaN between samples further apart than `jump` metres (resets), so lines do not connect."""
    d = np.hypot(np.diff(x), np.diff(y))
    cut = np.flatnonzero(d > jump)
    return np.insert(x, cut + 1, np.nan), np.insert(y, cut + 1, np.nan)


def fig_traversed(sw, speed, seed):
    trajs = {}
    for mode in sw.modes:
        ts = sw.timeseries(mode, speed, seed, ["x", "y"])
        if ts is not None and ts["x"] is not None and ts["x"].size:
            trajs[mode] = break_jumps(ts["x"], ts["y"])
    if not trajs:
        raise FileNotFoundError(f"no timeseries at {speed:g} km/h seed {seed}")
    zoom = [r for r in ("C", "G", "H") if region_points(sw, r) is not None]
    fig = plt.figure(figsize=(12, 9))
    gs = fig.add_gridspec(max(1, len(zoom)), 2, width_ratios=[1.25, 1])
    ax = fig.add_subplot(gs[:, 0])
    c = sw.centerline
    ax.plot(c["x"], c["y"], color="k", lw=3, alpha=0.15, zorder=0, label="centreline")
    for mode, (x, y) in trajs.items():
        ax.plot(x, y, color=COLORS.get(mode), lw=0.9, label=mode)
    ax.set_aspect("equal")
    ax.grid(alpha=0.3)
    fig.suptitle(f"Trajectories at V_ref = {speed:g} km/h (seed {seed}); gaps = resets")
    ax.legend(fontsize=7, ncol=2, loc="lower right")
    for k, reg in enumerate(zoom):
        px, py = region_points(sw, reg)
        m = 6.0
        x0, x1, y0, y1 = px.min() - m, px.max() + m, py.min() - m, py.max() + m
        # square-ish boxes so equal aspect does not hide the off-track excursions
        w = max(x1 - x0, (y1 - y0) * 0.6)
        h = max(y1 - y0, (x1 - x0) * 0.35)
        cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
        x0, x1, y0, y1 = cx - w / 2, cx + w / 2, cy - h / 2, cy + h / 2
        ax.add_patch(Rectangle((x0, y0), x1 - x0, y1 - y0, fill=False, ec="0.3", ls="--", lw=0.8))
        ax.text(x0, y1, reg, fontsize=10, fontweight="bold", va="bottom")
        axz = fig.add_subplot(gs[k, 1])
        axz.plot(c["x"], c["y"], color="k", lw=3, alpha=0.15)
        for mode, (x, y) in trajs.items():
            axz.plot(x, y, color=COLORS.get(mode), lw=1.0)
        axz.set_xlim(x0, x1)
        axz.set_ylim(y0, y1)
        axz.set_aspect("equal", adjustable="box")
        axz.set_title(f"region {reg} (zoom)", fontsize=9)
        axz.grid(alpha=0.3)
        axz.tick_params(labelsize=7)
    fig.tight_layout()
    return save(fig, sw, "06_trajectoryTraversed.png")


def fig_speed(sw, speed, seed):
    modes = [m for m in ("smith-lookahead", "delay-srpt") if m in sw.modes]
    data = {}
    for mode in modes:
        ts = sw.timeseries(mode, speed, seed, ["s", "v", "steer_wheel_deg"])
        if ts is not None and ts["s"] is not None:
            data[mode] = ts
    if not data:
        raise FileNotFoundError(f"no timeseries of {', '.join(modes)} at {speed:g} km/h")
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(10, 6), sharex=True)
    bounds = sw.region_bounds()
    shade_regions(ax1, bounds)
    shade_regions(ax2, bounds)
    for mode, ts in data.items():
        cut = np.flatnonzero(np.abs(np.diff(ts["s"])) > 2.0) + 1  # resets: do not join the jump
        s = np.insert(ts["s"], cut, np.nan)
        ax1.plot(s, np.insert(ts["v"] * 3.6, cut, np.nan), color=COLORS[mode], lw=1, label=mode)
        if ts["steer_wheel_deg"] is not None:
            ax2.plot(s, np.insert(ts["steer_wheel_deg"], cut, np.nan), color=COLORS[mode], lw=0.8, label=mode)
    ax1.axhline(speed, color="k", ls=":", lw=1, label=f"V_ref {speed:g} km/h")
    ax1.set_ylabel("speed [km/h]")
    ax1.legend(fontsize=8, loc="lower left")
    ax1.grid(alpha=0.3)
    ax1.set_title(f"Speed and steering along the track, V_ref = {speed:g} km/h, seed {seed}")
    ax2.set_ylabel("steering wheel [°]")
    ax2.set_xlabel("s [m]")
    ax2.grid(alpha=0.3)
    fig.tight_layout()
    return save(fig, sw, "09_speedSteerModulations.png")


def gev_cdf(x):
    z = 1.0 + GEV_XI * (np.asarray(x, float) - GEV_MU) / GEV_SIGMA
    out = np.zeros_like(z)
    ok = z > 0
    out[ok] = np.exp(-z[ok] ** (-1.0 / GEV_XI))
    return out


def gev_pdf(x):
    z = 1.0 + GEV_XI * (np.asarray(x, float) - GEV_MU) / GEV_SIGMA
    out = np.zeros_like(z)
    ok = z > 0
    t = z[ok] ** (-1.0 / GEV_XI)
    out[ok] = t ** (GEV_XI + 1.0) * np.exp(-t) / GEV_SIGMA
    return out


def truncated_gev_mean():
    x = np.linspace(GEV_MU - GEV_SIGMA / GEV_XI, GEV_TRUNC, 20001)
    f = gev_pdf(x) / float(gev_cdf(np.array([GEV_TRUNC]))[0])
    return float(np.trapz(x * f, x))


def collect_transit(sw, max_runs=60):
    vals, used = [], 0
    for mode in [m for m in DELAYED if m in sw.modes]:
        for v in sw.speeds:
            for seed in sw.seeds:
                if used >= max_runs:
                    break
                ts = sw.timeseries(mode, v, seed, ["tau2_transit"])
                if ts is None or ts["tau2_transit"] is None:
                    continue
                a = ts["tau2_transit"]
                a = a[np.isfinite(a) & (a > 0)]
                if a.size == 0:
                    continue
                keep = np.concatenate([[True], np.diff(a) != 0])  # one value per frame
                vals.append(a[keep])
                used += 1
    return (np.concatenate(vals) if vals else np.array([])), used


def fig_delay_hist(sw, samples, runs):
    fig, ax = plt.subplots(figsize=(7, 4.2))
    lo = GEV_MU - GEV_SIGMA / GEV_XI
    bins = np.linspace(lo, GEV_TRUNC, 60)
    ax.hist(samples, bins=bins, density=True, color="0.7", ec="0.5", lw=0.3,
            label=f"tau2 transit, {samples.size} frames of {runs} runs")
    x = np.linspace(lo + 1e-6, GEV_TRUNC, 600)
    ax.plot(x, gev_pdf(x) / gev_cdf(np.array([GEV_TRUNC]))[0], "r-", lw=1.5,
            label=f"GEV(ξ {GEV_XI}, μ {GEV_MU}, σ {GEV_SIGMA}) truncated at {GEV_TRUNC}")
    ax.set_xlabel("downlink transit delay [s]")
    ax.set_ylabel("density [1/s]")
    ax.set_title("Downlink transit delay of the delay modes")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    ax.set_xlim(lo - 0.005, 0.26 if samples.size and np.quantile(samples, 0.999) < 0.26 else GEV_TRUNC)
    fig.tight_layout()
    return save(fig, sw, "delay_histogram.png")


def ks_truncated(samples):
    """Kolmogorov–Smirnov distance of the samples to the truncated GEV."""
    if samples.size == 0:
        return float("nan")
    s = np.sort(samples)
    F = gev_cdf(s) / gev_cdf(np.array([GEV_TRUNC]))[0]
    n = s.size
    return float(max(np.max(np.arange(1, n + 1) / n - F), np.max(F - np.arange(0, n) / n)))


def fig_delay_scale(sw, mean_down):
    rows = [r for r in sw.scale_rows if r["region"] == "lap"]
    speeds = sorted({r["speed"] for r in rows})
    if not speeds:
        raise ValueError("delay_scale.csv has no lap rows")
    v = 26.0 if 26.0 in speeds else speeds[-1]
    rows = [r for r in rows if r["speed"] == v]
    fig, ax = plt.subplots(figsize=(7, 4.5))
    present = {r["mode"] for r in rows}
    table = {}
    for mode in [m for m in MODES if m in present] + sorted(present - set(MODES)):
        scales = sorted({r["scale"] for r in rows if r["mode"] == mode})
        pts = []
        for s in scales:
            vals = [r for r in rows if r["mode"] == mode and r["scale"] == s]
            m, ci = mean_ci([r["rms"] for r in vals])
            pts.append((s * (TAU1 + mean_down), m, ci or 0.0, sum(r["reset"] for r in vals)))
            table[(mode, s)] = (m, ci, sum(r["reset"] for r in vals))
        x = np.array([p[0] for p in pts]) * 1000
        ax.errorbar(x, [p[1] for p in pts], yerr=[p[2] for p in pts], fmt="o-", ms=3, capsize=2,
                    color=COLORS.get(mode), label=mode)
    ax.set_xlabel(f"round-trip delay, scale × ({TAU1 * 1000:.0f} ms + mean downlink "
                  f"{mean_down * 1000:.1f} ms) [ms]")
    ax.set_ylabel("lap RMS cross-track error [m]")
    ax.set_yscale("log")
    ax.set_title(f"Degradation with network delay at {v:g} km/h")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8)
    fig.tight_layout()
    return save(fig, sw, "delay_scale.png"), v, table


# --------------------------------------------------------------------------------------- findings

def verdict(ok, n):
    if n == 0:
        return "n/a"
    if ok == n:
        return "supported"
    if ok == 0:
        return "not supported"
    return "partly" if ok >= n / 2 else "not supported"


def findings(sw, extra):
    F = []  # (no, claim, numbers, verdict)
    regs = sw.regions
    vmax = sw.speeds[-1] if sw.speeds else None
    vmin = sw.speeds[0] if sw.speeds else None

    def add(claim, numbers, v):
        F.append((len(F) + 1, claim, numbers, v))

    # 0: latency matters less at low speed
    parts, ok, n = [], 0, 0
    for d in ("lookahead", "stanley"):
        if sw.has(f"delay-{d}", f"nodelay-{d}") and len(sw.speeds) > 1:
            lo = sw.mean(f"delay-{d}", vmin, "lap") - sw.mean(f"nodelay-{d}", vmin, "lap")
            hi = sw.mean(f"delay-{d}", vmax, "lap") - sw.mean(f"nodelay-{d}", vmax, "lap")
            n += 1
            ok += hi > lo
            parts.append(f"{d}: lap RMS delay−nodelay {fnum(lo)} m at {vmin:g} km/h vs {fnum(hi)} m at {vmax:g} km/h")
    add("Latency degrades tracking more at higher speed (delay − no-delay lap RMS grows with speed)",
        "; ".join(parts) or "needs delay and nodelay modes at ≥2 speeds", verdict(ok, n))

    # steer-rate requirement in C and H exceeds the limit beyond 22 km/h
    sr = extra.get("steer_rate")
    if sr:
        by_speed, limit = sr
        bounds = sw.region_bounds()
        parts, ok, n = [], 0, 0
        if limit is not None and bounds:
            for reg in ("C", "H"):
                if reg not in bounds:
                    continue
                a, b = bounds[reg]
                over = []
                for v, pts in sorted(by_speed.items()):
                    peak = max((abs(r) for s, r in pts if a <= s <= b), default=0.0)
                    if peak > float(limit):
                        over.append(v)
                first = min(over) if over else None
                n += 1
                ok += first is not None and first > 22.0 and all(v in over for v in by_speed if v > 22.0)
                parts.append(f"{reg}: first speed over {float(limit):g} °/s = "
                             f"{'none' if first is None else f'{first:g} km/h'}")
            others = []
            for reg, (a, b) in sorted(bounds.items()):
                if reg in ("C", "H"):
                    continue
                for v, pts in by_speed.items():
                    peak = max((abs(r) for s, r in pts if a <= s <= b), default=0.0)
                    if peak > float(limit):
                        others.append(f"{reg}@{v:g}")
            parts.append("other regions over the limit: " + (", ".join(others) if others else "none"))
            if others:
                ok = min(ok, n - 1)
        add("Steer-rate requirement exceeds the limit in C and H only above 22 km/h",
            "; ".join(parts) or "no limit / regions", verdict(ok, n))
    else:
        add("Steer-rate requirement exceeds the limit in C and H only above 22 km/h",
            "steer_rate.csv missing", "n/a")

    # 1: Smith < delay in A–D for each driver
    AD = [r for r in ("A", "B", "C", "D") if r in regs]
    parts, ok_all, n_all = [], 0, 0
    for d in ("lookahead", "stanley"):
        if not sw.has(f"smith-{d}", f"delay-{d}"):
            continue
        ok = n = 0
        ratios = []
        for v in sw.speeds:
            for r in AD:
                a, b = sw.mean(f"smith-{d}", v, r), sw.mean(f"delay-{d}", v, r)
                if np.isfinite(a) and np.isfinite(b):
                    n += 1
                    ok += a < b
                    ratios.append(a / b if b > 0 else float("nan"))
        ok_all += ok
        n_all += n
        parts.append(f"{d}: smith < delay in {ok}/{n} region×speed cells, median smith/delay "
                     f"{fnum(float(np.nanmedian(ratios)) if ratios else float('nan'), 2)}")
    add("A–D: the Smith predictor reduces the delay's error (smith-X < delay-X) for each driver",
        "; ".join(parts) or "needs smith and delay modes", verdict(ok_all, n_all))

    # 2: delay-srpt < Smith modes in A–D
    def srpt_vs(regions, others, claim, strict_speed=None):
        ok = n = 0
        worst = None
        for v in sw.speeds if strict_speed is None else [strict_speed]:
            for r in regions:
                s = sw.mean("delay-srpt", v, r)
                o = [sw.mean(m, v, r) for m in others if m in sw.modes]
                o = [x for x in o if np.isfinite(x)]
                if not np.isfinite(s) or not o:
                    continue
                n += 1
                ok += s < min(o)
                ratio = s / min(o) if min(o) > 0 else float("nan")
                if worst is None or ratio > worst[0]:
                    worst = (ratio, r, v, s, min(o))
        if n == 0:
            add(claim, "needs delay-srpt and " + ", ".join(others), "n/a")
            return
        txt = f"delay-srpt below the best of {', '.join(m for m in others if m in sw.modes)} in {ok}/{n} cells"
        if worst:
            txt += (f"; worst cell {worst[1]} at {worst[2]:g} km/h: srpt {fnum(worst[3])} m vs "
                    f"{fnum(worst[4])} m (ratio {fnum(worst[0], 2)})")
        add(claim, txt, verdict(ok, n))

    srpt_vs(AD, SMITH, "A–D: SRPT with delay has smaller error than the Smith modes")
    EF = [r for r in ("E", "F") if r in regs]
    srpt_vs(EF, SMITH, "E–F (crosswind): the Smith modes' error is larger than SRPT's")

    # 4: G at highest speed
    if "G" in regs and vmax is not None:
        others = [m for m in sw.modes if m not in SRPT]
        srpt_here = [m for m in SRPT if m in sw.modes]
        if others and srpt_here:
            s_max = max(sw.mean(m, vmax, "G") for m in srpt_here)
            s_reset = sum(sw.resets(m, vmax, "G") for m in srpt_here)
            parts, ok = [], 0
            for m in others:
                e, rs = sw.mean(m, vmax, "G"), sw.resets(m, vmax, "G")
                high = rs > 0 or (np.isfinite(e) and e > 2.0 * s_max)
                ok += high
                parts.append(f"{m} {fnum(e)} m{' (reset ×%d)' % rs if rs else ''}")
            txt = (f"at {vmax:g} km/h, SRPT max {fnum(s_max)} m (resets {s_reset}); criterion: reset or "
                   f"> 2× SRPT; high in {ok}/{len(others)}: " + ", ".join(parts))
            v = verdict(ok, len(others)) if s_reset == 0 else "not supported"
            add(f"G (μ 0.33) at the highest speed: all modes but SRPT have high error / resets", txt, v)
        else:
            add("G (μ 0.33) at the highest speed: all modes but SRPT have high error / resets",
                "needs SRPT and other modes", "n/a")
    else:
        add("G (μ 0.33) at the highest speed: all modes but SRPT have high error / resets",
            "no region G", "n/a")

    srpt_vs([r for r in ("H",) if r in regs], [m for m in sw.modes if m not in SRPT],
            "H (slalom): SRPT with delay reduces the error vs all non-SRPT modes")

    # 6: delay-srpt within X % of nodelay-srpt
    if sw.has("delay-srpt", "nodelay-srpt"):
        worst, rows = None, []
        for v in sw.speeds:
            for r in regs:
                a, b = sw.mean("delay-srpt", v, r), sw.mean("nodelay-srpt", v, r)
                if np.isfinite(a) and np.isfinite(b) and b > 0:
                    x = 100.0 * (a - b) / b
                    rows.append(x)
                    if worst is None or abs(x) > abs(worst[0]):
                        worst = (x, r, v, a, b)
        if worst:
            med = float(np.median(np.abs(rows)))
            txt = (f"worst X = {worst[0]:+.0f} % ({worst[1]} at {worst[2]:g} km/h: {fnum(worst[3])} vs "
                   f"{fnum(worst[4])} m, Δ {fnum(worst[3] - worst[4])} m); median |X| {med:.0f} %; "
                   f"criterion: supported ≤ 20 %, partly ≤ 50 %")
            aw = abs(worst[0])
            add("SRPT with delay is similar to SRPT without delay in every region", txt,
                "supported" if aw <= 20 else ("partly" if aw <= 50 else "not supported"))
        else:
            add("SRPT with delay is similar to SRPT without delay in every region", "no data", "n/a")
    else:
        add("SRPT with delay is similar to SRPT without delay in every region",
            "needs delay-srpt and nodelay-srpt", "n/a")

    # 7: SRPT takes longer in H
    if sw.has("delay-srpt", "smith-lookahead") and "H" in regs:
        parts = []
        for v in sw.speeds:
            a, b = sw.mean("delay-srpt", v, "H", "time"), sw.mean("smith-lookahead", v, "H", "time")
            parts.append((v, a, b, 100.0 * (a - b) / b if b > 0 else float("nan")))
        vv = 26.0 if 26.0 in sw.speeds else vmax
        top = [p for p in parts if p[0] == vv][0]
        txt = (f"at {vv:g} km/h: delay-srpt {fnum(top[1], 2)} s vs smith-lookahead {fnum(top[2], 2)} s = "
               f"{top[3]:+.1f} % (paper +25 %); per speed: "
               + ", ".join(f"{p[0]:g}: {p[3]:+.1f} %" for p in parts))
        rs = {m: sw.resets(m, vv, "H") for m in ("delay-srpt", "smith-lookahead")}
        if any(rs.values()):
            txt += "; resets in H at this speed (times not comparable): " + ", ".join(
                f"{m} ×{n}" for m, n in rs.items() if n)
        inc = top[3]
        v = "supported" if 12.5 <= inc <= 50 else ("partly" if inc > 0 else "not supported")
        add("H: SRPT takes longer (paper: +25 % at 26 km/h vs Smith)", txt, v)
    else:
        add("H: SRPT takes longer (paper: +25 % at 26 km/h vs Smith)",
            "needs delay-srpt and smith-lookahead with region H", "n/a")

    # 8: SRPT moderates speed in cornering regions
    corner = [r for r in ("B", "D", "G", "H") if r in regs]
    if "delay-srpt" in sw.modes and corner:
        parts, ok, n = [], 0, 0
        for r in corner:
            vm = sw.mean("delay-srpt", vmax, r, "vmean")
            vs = sw.mean("smith-lookahead", vmax, r, "vmean") if "smith-lookahead" in sw.modes else float("nan")
            ratio = vm * 3.6 / vmax
            n += 1
            ok += ratio < 0.98
            parts.append(f"{r}: {vm * 3.6:.1f} km/h ({100 * ratio:.0f} % of V_ref"
                         + (f"; smith-lookahead {vs * 3.6:.1f}" if np.isfinite(vs) else "") + ")")
        nres = sum(sw.resets("delay-srpt", vmax, r) for r in corner)
        if nres:
            parts.append(f"delay-srpt was reset {nres}× in these regions at {vmax:g} km/h")
        add(f"SRPT moderates speed in the cornering regions (mean speed < 98 % of V_ref = {vmax:g} km/h)",
            "; ".join(parts), verdict(ok, n))
    else:
        add("SRPT moderates speed in the cornering regions", "needs delay-srpt", "n/a")

    # bonus: truncated GEV fit of the logged delays
    if extra.get("ks") is not None:
        ks, n = extra["ks"]
        crit = 1.36 / math.sqrt(n) if n else float("nan")
        add("(beyond the paper) Transit delays of the frames in use follow the truncated GEV (DESIGN 5)",
            f"KS distance {ks:.4f} over {n} frames (5 % critical ≈ {crit:.4f}); mean {1000 * extra['mean_down']:.1f} ms "
            f"vs GEV mean {1000 * truncated_gev_mean():.1f} ms. Caveat: the log holds the transit delay of the "
            f"frame in use; a slow frame overtaken by a newer one is never used, so the used frames "
            f"under-sample the tail even when the channel draws from the GEV exactly",
            "supported" if ks <= crit else ("partly" if ks <= 3 * crit else "not supported"))
    return F


# ------------------------------------------------------------------------------------------ output

class Doc:
    def __init__(self):
        self.blocks = []

    def h(self, level, text):
        self.blocks.append(("h", level, text))

    def p(self, text):
        self.blocks.append(("p", text))

    def img(self, file, caption):
        self.blocks.append(("img", file, caption))

    def table(self, header, rows):
        self.blocks.append(("table", header, rows))

    def ul(self, items):
        self.blocks.append(("ul", items))

    def markdown(self):
        out = []
        for b in self.blocks:
            if b[0] == "h":
                out.append("#" * b[1] + " " + b[2] + "\n")
            elif b[0] == "p":
                out.append(b[1] + "\n")
            elif b[0] == "img":
                out.append(f"![{b[2]}]({b[1]})\n\n*{b[2]}*\n")
            elif b[0] == "table":
                esc = [lambda c: str(c).replace("|", "\\|")]
                out.append("| " + " | ".join(esc[0](c) for c in b[1]) + " |")
                out.append("|" + "|".join("---" for _ in b[1]) + "|")
                for r in b[2]:
                    out.append("| " + " | ".join(esc[0](c) for c in r) + " |")
                out.append("")
            elif b[0] == "ul":
                out.extend(f"- {i}" for i in b[1])
                out.append("")
        return "\n".join(out) + "\n"

    def html(self, title):
        e = html.escape
        css = ("body{font-family:sans-serif;max-width:1150px;margin:2em auto;padding:0 1em;color:#222}"
               "table{border-collapse:collapse;margin:1em 0;font-size:13px}"
               "td,th{border:1px solid #bbb;padding:3px 7px;text-align:left}"
               "th{background:#eee}tr:nth-child(even){background:#f8f8f8}"
               "figure{margin:1.5em 0}img{max-width:100%;border:1px solid #ddd}"
               "figcaption{font-style:italic;color:#444}"
               ".supported{color:#080;font-weight:bold}.not-supported{color:#b00;font-weight:bold}"
               ".partly{color:#b60;font-weight:bold}")
        out = [f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>{e(title)}</title>"
               f"<style>{css}</style></head><body>"]
        for b in self.blocks:
            if b[0] == "h":
                out.append(f"<h{b[1]}>{e(b[2])}</h{b[1]}>")
            elif b[0] == "p":
                out.append(f"<p>{e(b[1])}</p>")
            elif b[0] == "img":
                out.append(f"<figure><img src='{e(b[1])}' alt='{e(b[2])}'><figcaption>{e(b[2])}"
                           f"</figcaption></figure>")
            elif b[0] == "table":
                out.append("<table><tr>" + "".join(f"<th>{e(str(c))}</th>" for c in b[1]) + "</tr>")
                for r in b[2]:
                    cells = []
                    for c in r:
                        c = str(c)
                        cls = {"supported": "supported", "not supported": "not-supported",
                               "partly": "partly"}.get(c)
                        cells.append(f"<td class='{cls}'>{e(c)}</td>" if cls else f"<td>{e(c)}</td>")
                    out.append("<tr>" + "".join(cells) + "</tr>")
                out.append("</table>")
            elif b[0] == "ul":
                out.append("<ul>" + "".join(f"<li>{e(i)}</li>" for i in b[1]) + "</ul>")
        out.append("</body></html>")
        return "\n".join(out) + "\n"


def generate(root):
    sw = Sweep(root)
    os.makedirs(sw.report, exist_ok=True)
    written, skipped, figs, extra = [], [], [], {}

    def attempt(name, needs, fn):
        if needs is not True:
            skipped.append((name, needs))
            return None
        try:
            res = fn()
        except Exception as ex:  # a broken input must not cost the rest of the report
            skipped.append((name, f"failed: {type(ex).__name__}: {ex}"))
            return None
        path = res[0] if isinstance(res, tuple) else res
        written.append(path)
        return res

    def need(cond, why):
        return True if cond else why

    has_cl = sw.centerline is not None
    vtop = 26.0 if 26.0 in sw.speeds else (sw.speeds[-1] if sw.speeds else None)
    seed1 = 1 if 1 in sw.seeds else (sw.seeds[0] if sw.seeds else None)

    if attempt("06_trajectory.png", need(has_cl, "report/track/centerline.csv missing"), lambda: fig_track(sw)):
        figs.append(("06_trajectory.png", "Track with regions A–H, μ patches, gust centres and the cone "
                     "regions C and H (paper fig:x 06_trajectory). Cone positions are not exported; C and H "
                     "are highlighted instead."))
    for driver, name, label in (("lookahead", "03_2lookAheadK1K2.png", "fig:03_2lookAheadK1K2"),
                                ("stanley", "04_kStanley.png", "fig:04_kStanley")):
        p = os.path.join(sw.tuning_dir, f"tuning_{driver}.csv")
        r = attempt(name, need(os.path.exists(p), f"report/tuning/tuning_{driver}.csv missing"),
                    lambda d=driver, n=name: fig_tuning(sw, d, n))
        if r:
            chosen = ", ".join(f"{v:g} km/h: {g:.3g}" for v, (g, e) in sorted(r[1].items()))
            figs.append((name, f"Tuning curve of the {driver} driver, RMS error in region A vs gain per "
                         f"speed, no delay; chosen minima {chosen} ({label})."))
    r = attempt("10_steerRateRequirement.png",
                need(os.path.exists(os.path.join(sw.track_dir, "steer_rate.csv")), "report/track/steer_rate.csv missing"),
                lambda: fig_steer_rate(sw))
    if r:
        extra["steer_rate"] = (r[1], r[2])
        figs.append(("10_steerRateRequirement.png", "Steering-wheel rate requirement along s per speed with "
                     "the steer-rate limit (paper fig:10_steerRateRequirement)."))
    if attempt("08_crossTrackError3dBars.png", need(sw.regions and sw.modes, "no region rows in summary.csv"),
               lambda: fig_bars(sw)):
        figs.append(("08_crossTrackError3dBars.png", "RMS cross-track error per region, mode and speed, log "
                     "scale" + (f", mean and 95 % t-interval over {len(sw.seeds)} seeds" if len(sw.seeds) > 1
                                else ", one seed (no confidence interval)")
                     + " (paper fig:08_crossTrackError3dBars_edited)."))
    if attempt("11_completionTime.png",
               need("delay-srpt" in sw.modes and any(m in sw.modes for m in SMITH)
                    and any(r in sw.regions for r in "BDGH"), "needs delay-srpt, a Smith mode and regions B/D/G/H"),
               lambda: fig_completion(sw)):
        figs.append(("11_completionTime.png", "Completion time of regions B, D, G, H: delay-srpt vs the "
                     "Smith modes (paper fig:11_completionTime)."))
    if attempt("06_trajectoryTraversed.png", need(has_cl and vtop is not None, "centerline.csv or runs missing"),
               lambda: fig_traversed(sw, vtop, seed1)):
        figs.append(("06_trajectoryTraversed.png", f"Trajectories of all modes at {vtop:g} km/h, seed {seed1}, "
                     "with zooms of C, G and H (paper fig:06_trajectoryTraversed)."))
    if attempt("09_speedSteerModulations.png",
               need(vtop is not None and any(m in sw.modes for m in ("smith-lookahead", "delay-srpt")),
                    "needs smith-lookahead or delay-srpt"),
               lambda: fig_speed(sw, vtop, seed1)):
        figs.append(("09_speedSteerModulations.png", f"Speed and steering-wheel angle along s, smith-lookahead "
                     f"vs delay-srpt at {vtop:g} km/h (paper fig:09_speedSteerModulations)."))
    samples, runs = collect_transit(sw)
    mean_down = float(samples.mean()) if samples.size else truncated_gev_mean()
    if attempt("delay_histogram.png", need(samples.size > 0, "no tau2_transit samples in delay-mode timeseries"),
               lambda: fig_delay_hist(sw, samples, runs)):
        extra["ks"] = (ks_truncated(samples), int(samples.size))
        extra["mean_down"] = mean_down
        figs.append(("delay_histogram.png", f"Downlink transit delay of {runs} delay-mode runs ({samples.size} "
                     f"frames, mean {1000 * mean_down:.1f} ms) vs the truncated GEV density f(x)/F(0.300). The logged value "
                     "is the transit delay of the frame in use (consecutive duplicates removed); frames overtaken "
                     "by a newer frame never appear, which thins the tail."))
    r = attempt("delay_scale.png", need(sw.scale_rows is not None, "no delay_scale.csv (sweep without --delay-scale)"),
                lambda: fig_delay_scale(sw, mean_down))
    if r:
        figs.append(("delay_scale.png", f"Lap RMS error vs round-trip delay per mode at {r[1]:g} km/h "
                     f"(beyond the paper)."))
        extra["delay_scale"] = r

    F = findings(sw, extra)

    # ---- document
    doc = Doc()
    doc.h(1, "teleopsim reproduction report")
    doc.p(f"Sweep: {os.path.abspath(root)}. Modes: {', '.join(sw.modes)}. Speeds: "
          f"{', '.join(f'{v:g}' for v in sw.speeds)} km/h. Seeds: {len(sw.seeds)} "
          f"({', '.join(map(str, sw.seeds))}). Regions: {', '.join(sw.regions)}.")
    missing = [m for m in MODES if m not in sw.modes]
    if missing:
        doc.p("Modes absent from this sweep: " + ", ".join(missing) + ".")
    doc.h(2, "Findings (paper section V)")
    doc.p("Each qualitative claim of the paper's section V, computed from this sweep. Means are over seeds; "
          "a 'cell' is one region at one speed.")
    doc.table(["#", "claim", "this sweep", "verdict"], [list(map(str, f)) for f in F])
    doc.h(2, "Figures")
    for f, cap in figs:
        doc.img(f, cap)
    if skipped:
        doc.h(3, "Figures not produced")
        doc.ul([f"{n}: {why}" for n, why in skipped])
    doc.h(2, "RMS cross-track error [m] per mode × region × speed")
    ci_txt = "mean ± 95 % CI half-width (t over seeds)" if len(sw.seeds) > 1 else "one seed"
    doc.p(f"Values: {ci_txt}; 'R' = reset in that many seeds.")
    cols = sw.regions + ["lap"]
    for v in sw.speeds:
        doc.h(3, f"V_ref = {v:g} km/h")
        rows = []
        for m in sw.modes:
            row = [m]
            for r in cols:
                mu, ci, n = sw.cell(m, v, r)
                rs = sw.resets(m, v, r)
                row.append(fmt_ci(mu, ci) + (f" R{rs}" if rs else ""))
            rows.append(row)
        doc.table(["mode"] + cols, rows)
    doc.h(3, "Completion time [s] and mean speed [km/h] per region at the highest speed")
    if sw.speeds:
        v = sw.speeds[-1]
        rows = []
        for m in sw.modes:
            rows.append([m] + [f"{fnum(sw.mean(m, v, r, 'time'), 2)} / {fnum(sw.mean(m, v, r, 'vmean') * 3.6, 1)}"
                               for r in cols])
        doc.table(["mode (time / speed)"] + cols, rows)
    if "delay_scale" in extra:
        _, v, table = extra["delay_scale"]
        doc.h(3, f"Lap RMS error [m] vs delay scale at {v:g} km/h")
        scales = sorted({s for (_, s) in table})
        modes = [m for m in MODES if any((m, s) in table for s in scales)]
        doc.table(["mode"] + [f"×{s:g} ({1000 * s * (TAU1 + mean_down):.0f} ms)" for s in scales],
                  [[m] + [fmt_ci(table[(m, s)][0], table[(m, s)][1]) + (f" R{table[(m, s)][2]}" if table[(m, s)][2] else "")
                          if (m, s) in table else "–" for s in scales] for m in modes])
    doc.h(2, "Runs with resets")
    resets = sorted((r for r in sw.rows if r["reset"] and r["region"] != "lap"),
                    key=lambda r: (MODES.index(r["mode"]) if r["mode"] in MODES else 99, r["speed"], r["seed"], r["region"]))
    if resets:
        grouped = {}
        for r in resets:
            grouped.setdefault((r["mode"], r["speed"], r["seed"]), []).append(r)
        doc.table(["mode", "speed [km/h]", "seed", "regions reset (RMS, max CTE m)"],
                  [[m, f"{v:g}", str(s), ", ".join(f"{r['region']} ({fnum(r['rms'], 2)}, {fnum(r['max'], 2)})" for r in rs)]
                   for (m, v, s), rs in grouped.items()])
    else:
        doc.p("No run was reset.")

    md = os.path.join(sw.report, "report.md")
    with open(md, "w") as f:
        f.write(doc.markdown())
    htmlp = os.path.join(sw.report, "report.html")
    with open(htmlp, "w") as f:
        f.write(doc.html("teleopsim reproduction report"))
    written += [md, htmlp]
    for p in written:
        print(f"report.py: wrote {p}")
    for n, why in skipped:
        print(f"report.py: skipped {n}: {why}")
    return written, skipped, F


# ---------------------------------------------------------------------------------------- selftest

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


def main(argv):
    if len(argv) == 2 and argv[1] == "--selftest":
        return selftest()
    if len(argv) != 2 or argv[1].startswith("-"):
        sys.stderr.write(__doc__)
        return 2
    root = argv[1]
    if not os.path.exists(os.path.join(root, "summary.csv")):
        sys.stderr.write(f"report.py: {root}/summary.csv not found\n")
        return 1
    generate(root)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
