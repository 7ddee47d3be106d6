"""Figures of the results: error bars, completion times, trajectories, speed and steering."""

import math

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.patches import Rectangle

from .plot import region_points, save, shade_regions
from .stats import COLORS, SMITH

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
        if ts is not None:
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
        if ts is not None:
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
