"""Shared plotting helpers: saving a figure, region shading, the track line."""

import os

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.collections import LineCollection

DPI = 120


def save(fig, sw, name):
    path = os.path.join(sw.out, name)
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
        mu = c["mu"]
        lc = LineCollection(segs, cmap="viridis", norm=plt.Normalize(0.2, 1.0), linewidths=lw)
        lc.set_array(0.5 * (mu[:-1] + mu[1:]))
        ax.add_collection(lc)
        return lc
    ax.plot(c["x"], c["y"], color=color, lw=lw, zorder=1)
    return None


def region_points(sw, name):
    c = sw.centerline
    mask = c["region"] == name
    if not mask.any():
        return None
    return c["x"][mask], c["y"][mask]
