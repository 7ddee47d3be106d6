"""The findings: each qualitative claim of the paper's section V checked against the sweep."""

import math

import numpy as np

from .delay import truncated_gev_mean
from .stats import SMITH, SRPT, fnum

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
                peaks = {v: max((abs(r) for s, r in pts if a <= s <= b), default=None)
                         for v, pts in sorted(by_speed.items())}
                if None in peaks.values():  # no samples of the region at some speed: no verdict
                    parts.append(f"{reg}: no steer-rate samples")
                    continue
                over = [v for v, peak in peaks.items() if peak > float(limit)]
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
            add("G (μ 0.33) at the highest speed: all modes but SRPT have high error / resets", txt, v)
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
        if not np.isfinite(inc):
            v = "n/a"  # no smith-lookahead time in H: nothing to compare
        else:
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
        add("(beyond the paper) Transit delays of the frames in use follow the truncated GEV (docs/design.md section 5)",
            f"KS distance {ks:.4f} over {n} frames (5 % critical ≈ {crit:.4f}); mean {1000 * extra['mean_down']:.1f} ms "
            f"vs GEV mean {1000 * truncated_gev_mean():.1f} ms. Caveat: the log holds the transit delay of the "
            f"frame in use; a slow frame overtaken by a newer one is never used, so the used frames "
            f"under-sample the tail even when the channel draws from the GEV exactly",
            "supported" if ks <= crit else ("partly" if ks <= 3 * crit else "not supported"))
    return F
