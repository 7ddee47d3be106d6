"""Figures of the track export: the track, the tuning curves, the steer-rate requirement."""

import math

import matplotlib.pyplot as plt
import numpy as np

from .plot import draw_track, region_points, save, shade_regions

def fig_track(sw):
    c = sw.centerline
    fig, ax = plt.subplots(figsize=(8, 6.5))
    # mu patches: a wide band under the centreline where mu < 1
    mu = c["mu"]
    low = mu < 0.999
    ax.scatter(c["x"][low], c["y"][low], c=mu[low], cmap="viridis", vmin=0.2, vmax=1.0, s=60,
               alpha=0.35, edgecolors="none", zorder=1)
    lc = draw_track(ax, sw, lw=2.5, mu_colors=True)
    cb = fig.colorbar(lc, ax=ax, shrink=0.7)
    cb.set_label("road adherence μ")
    # region labels, offset along the left normal
    span = max(np.ptp(c["x"]), np.ptp(c["y"]), 1.0)
    heading = c["heading"]
    for name in sw.region_bounds() or sorted(set(c["region"])):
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
    for s0, frm in sw.track["gusts"] if sw.track else []:
        i = int(np.argmin(np.abs(c["s"] - s0)))
        nx, ny = -math.sin(heading[i]), math.cos(heading[i])
        sign = -1.0 if frm == "left" else 1.0  # +1: the wind comes from the right of the driving direction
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
    length = float(c["s"][-1])
    ax.set_title(f"Track, regions A–H ({length:.0f} m)")
    ax.grid(alpha=0.3)
    fig.tight_layout()
    return save(fig, sw, "06_trajectory.png")


def fig_tuning(sw, driver, name):
    by_speed = sw.tuning[driver]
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
    by_speed = sw.steer_rate
    limit = sw.track["limit"] if sw.track else None
    fig, ax = plt.subplots(figsize=(10, 4.5))
    shade_regions(ax, sw.region_bounds())
    cmap = plt.get_cmap("viridis")
    speeds = sorted(by_speed)
    for k, v in enumerate(speeds):
        pts = sorted(by_speed[v])
        s = np.array([p[0] for p in pts])
        r = np.abs(np.array([p[1] for p in pts]))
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
