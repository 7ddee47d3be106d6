"""The report: all figures, the findings and the tables, written to SWEEP/report all or not at all.

The inputs are validated before anything is drawn (Sweep), and the outputs are drawn into a
temporary directory beside them and moved into SWEEP/report only once every one is written, so a
failure leaves the previous report, or none, never a mix.
"""

import os
import shutil
import tempfile

from .delay import TAU1, collect_transit, fig_delay_hist, fig_delay_scale, ks_truncated, truncated_gev_mean
from .doc import Doc
from .figures_results import fig_bars, fig_completion, fig_speed, fig_traversed
from .figures_track import fig_steer_rate, fig_track, fig_tuning
from .findings import findings
from .inputs import InputError
from .stats import MODES, SMITH, fmt_ci, fnum
from .sweep import Sweep

FIGURES = ["06_trajectory.png", "03_2lookAheadK1K2.png", "04_kStanley.png", "10_steerRateRequirement.png",
           "08_crossTrackError3dBars.png", "11_completionTime.png", "06_trajectoryTraversed.png",
           "09_speedSteerModulations.png", "delay_histogram.png", "delay_scale.png"]
DOCUMENTS = ["report.md", "report.html"]


def generate(root: str) -> tuple[list[str], list[tuple[str, str]], list[tuple]]:
    """Write SWEEP/report; InputError (nothing written) if an input is invalid."""
    sw = Sweep(root)
    sw.out = tempfile.mkdtemp(prefix=".report-", dir=root)
    try:
        skipped, F = draw(sw)
        written = publish(sw.out, sw.report)
    finally:
        shutil.rmtree(sw.out, ignore_errors=True)
    for p in written:
        print(f"report.py: wrote {p}")
    for n, why in skipped:
        print(f"report.py: skipped {n}: {why}")
    return written, skipped, F


def publish(tmp: str, report: str) -> list[str]:
    """Move the outputs drawn in tmp into report (the html last), removing a previous report's
    figures that this one did not draw, so report/ holds one report."""
    os.makedirs(report, exist_ok=True)
    drawn = [n for n in FIGURES + DOCUMENTS if os.path.exists(os.path.join(tmp, n))]
    for n in FIGURES:
        if n not in drawn and os.path.exists(os.path.join(report, n)):
            os.remove(os.path.join(report, n))
    for n in drawn:
        os.replace(os.path.join(tmp, n), os.path.join(report, n))
    return [os.path.join(report, n) for n in drawn]


def draw(sw: Sweep) -> tuple[list[tuple[str, str]], list[tuple]]:
    """Every figure whose inputs are there, the findings and the document, into sw.out."""
    root = sw.root
    skipped, figs, extra = [], [], {}

    def attempt(name, needs, fn):
        if needs is not True:
            skipped.append((name, needs))
            return None
        try:
            res = fn()
        except InputError:  # an invalid input stops the whole report
            raise
        except Exception as ex:  # a figure's own failure must not cost the rest of the report
            skipped.append((name, f"failed: {type(ex).__name__}: {ex}"))
            return None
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
        r = attempt(name, need(driver in sw.tuning, f"report/tuning/tuning_{driver}.csv missing"),
                    lambda d=driver, n=name: fig_tuning(sw, d, n))
        if r:
            chosen = ", ".join(f"{v:g} km/h: {g:.3g}" for v, (g, e) in sorted(r[1].items()))
            figs.append((name, f"Tuning curve of the {driver} driver, RMS error in region A vs gain per "
                         f"speed, no delay; chosen minima {chosen} ({label})."))
    r = attempt("10_steerRateRequirement.png",
                need(sw.steer_rate is not None, "report/track/steer_rate.csv missing"),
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

    with open(os.path.join(sw.out, "report.md"), "w") as f:
        f.write(doc.markdown())
    with open(os.path.join(sw.out, "report.html"), "w") as f:
        f.write(doc.html("teleopsim reproduction report"))
    return skipped, F
