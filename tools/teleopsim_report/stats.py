"""The modes of the paper and the statistics over seeds."""

import math

import numpy as np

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
