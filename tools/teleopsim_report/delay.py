"""The downlink delay: the truncated GEV model, the logged transit delays, the delay-scale figure."""

import matplotlib.pyplot as plt
import numpy as np

from .plot import save
from .stats import COLORS, DELAYED, MODES, mean_ci

GEV_XI, GEV_MU, GEV_SIGMA, GEV_TRUNC = 0.29, 0.200, 0.009, 0.300
TAU1 = 0.060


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
                if ts is None:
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
