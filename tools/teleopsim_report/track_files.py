"""The track export (report/track/, docs/design.md section 8.6) and the tuning curves, checked.

report/track/regions.csv names the track's regions; every other file's region names must be
among them, and track.json must give the same bounds, so a figure cannot shade one track's
regions over another's data.
"""

import numpy as np

from .inputs import (FieldError, Problems, json_field, json_number, json_type, name, number, one_of,
                     flag, read_csv, read_json)

Bounds = dict[str, tuple[float, float]]


def read_regions(path: str, problems: Problems) -> Bounds | None:
    """regions.csv as {name: (s_start, s_end)}: names once, in order along the track, not overlapping."""
    rows = read_csv(path, problems, {"region": ("name", name), "s_start": ("a", number(0)),
                                     "s_end": ("b", number(0))}, ["region", "s_start", "s_end"])
    if not rows:
        if rows is not None:
            problems.add(path, 2, "no rows after the header (expected one row per region)")
        return None
    out: Bounds = {}
    end = 0.0
    for r in rows:
        if r["name"] in out or r["name"] == "lap":
            problems.add(path, r["line"], f"region {r['name']} again (expected each region once, none named lap)")
        elif r["a"] >= r["b"] or r["a"] < end - 1e-6:
            problems.add(path, r["line"], f"region {r['name']} spans {r['a']:g}-{r['b']:g} m (expected s_start < "
                                          f"s_end, at or after the previous region's end {end:g} m)")
        out[r["name"]] = (r["a"], r["b"])
        end = r["b"]
    return out if problems.clean(path) else None


def read_track_json(path: str, problems: Problems, bounds: Bounds | None) -> dict | None:
    """track.json's steer-rate limit, gusts [(center_s, from)] and region bounds (== regions.csv's)."""
    doc = read_json(path, problems)
    if doc is None:
        return None
    if not isinstance(doc, dict):
        problems.add(path, 1, "not a JSON object (expected teleopsim track's track.json)")
        return None
    limit = json_field(path, problems, doc, "steer_rate_limit_dps", json_number(0, lo_open=True))
    regions = json_field(path, problems, doc, "regions", json_type(list, "a list of objects"))
    gusts = json_field(path, problems, doc, "gusts", json_type(list, "a list of objects"))
    found: Bounds = {}
    for i, r in enumerate(regions or []):
        where = f"regions[{i}]"
        n = json_field(path, problems, r, "name", json_type(str, "a region name"), where)
        a = json_field(path, problems, r, "s_start", json_number(0), where)
        b = json_field(path, problems, r, "s_end", json_number(0), where)
        if None not in (n, a, b):
            found[n] = (a, b)
    if bounds is not None and regions is not None and problems.clean(path):
        same = found.keys() == bounds.keys() and all(
            abs(found[k][0] - bounds[k][0]) < 1e-3 and abs(found[k][1] - bounds[k][1]) < 1e-3 for k in bounds)
        if not same:
            problems.add(path, 1, "regions differ from regions.csv's (expected the same names and bounds)")
    side = json_choice(("left", "right"))
    out_gusts = []
    for i, g in enumerate(gusts or []):
        s = json_field(path, problems, g, "center_s", json_number(0), f"gusts[{i}]")
        frm = json_field(path, problems, g, "from", side, f"gusts[{i}]")
        out_gusts.append((s, frm))
    if not problems.clean(path):
        return None
    return {"limit": limit, "gusts": out_gusts, "regions": found}


def json_choice(names: tuple[str, ...]):
    def parse(v: object) -> str:
        if v not in names:
            raise FieldError(f"is {v!r} (expected one of {', '.join(names)})")
        return v
    return parse


def region_parser(bounds: Bounds | None):
    return one_of(bounds, "region") if bounds is not None else name


def read_centerline(path: str, problems: Problems, bounds: Bounds | None) -> dict[str, np.ndarray] | None:
    """centerline.csv as arrays: s increasing from 0, finite x, y, heading, curvature, mu > 0."""
    spec = {"s": ("s", number(0)), "x": ("x", number()), "y": ("y", number()),
            "heading": ("heading", number()), "curvature": ("curvature", number()),
            "region": ("region", region_parser(bounds)), "mu": ("mu", number(0, lo_open=True))}
    rows = read_csv(path, problems, spec, list(spec))
    if rows is None or not problems.clean(path):
        return None
    if len(rows) < 2:
        problems.add(path, 2 + len(rows), "fewer than 2 rows (expected the centreline, one row per <= 0.1 m)")
        return None
    for prev, r in zip(rows, rows[1:]):
        if r["s"] <= prev["s"]:
            problems.add(path, r["line"], f"s {r['s']:g} after {prev['s']:g} (expected s increasing)")
            return None
    return {k: np.array([r[k] for r in rows], dtype=object if k == "region" else float) for k in spec}


def read_steer_rate(path: str, problems: Problems, bounds: Bounds | None) -> dict[float, list] | None:
    """steer_rate.csv as {speed_kmh: [(s, steer_rate_dps)]}."""
    rows = read_csv(path, problems, {"s": ("s", number(0)), "region": ("region", region_parser(bounds)),
                                     "speed_kmh": ("speed", number(0, 60, lo_open=True)),
                                     "steer_rate_dps": ("rate", number())},
                    ["s", "region", "speed_kmh", "steer_rate_dps"])
    if rows is None or not problems.clean(path):
        return None
    if not rows:
        problems.add(path, 2, "no rows after the header (expected the requirement along s per speed)")
        return None
    out: dict[float, list] = {}
    for r in rows:
        out.setdefault(r["speed"], []).append((r["s"], r["rate"]))
    return out


def read_tuning(path: str, problems: Problems) -> dict[float, list] | None:
    """tuning_<driver>.csv as {speed_kmh: [(gain, rms_cte_m, reset)]}, each speed x gain once."""
    rows = read_csv(path, problems, {"speed_kmh": ("speed", number(0, 60, lo_open=True)),
                                     "gain": ("gain", number(0, lo_open=True)), "rms_cte_m": ("rms", number(0)),
                                     "max_cte_m": ("max", number(0)), "reset": ("reset", flag)},
                    ["speed_kmh", "gain", "rms_cte_m", "max_cte_m", "reset"])
    if rows is None or not problems.clean(path):
        return None
    if not rows:
        problems.add(path, 2, "no rows after the header (expected one row per speed and gain)")
        return None
    out: dict[float, list] = {}
    seen: dict[tuple[float, float], int] = {}
    for r in rows:
        key = (r["speed"], r["gain"])
        if key in seen:
            problems.add(path, r["line"], f"duplicate of line {seen[key]}: {r['speed']:g} km/h gain {r['gain']:g} "
                                          f"(expected each speed and gain once)")
        seen[key] = r["line"]
        out.setdefault(r["speed"], []).append((r["gain"], r["rms"], r["reset"]))
    return out if problems.clean(path) else None
