"""A run directory's manifest, summary.json and timeseries.csv (docs/design.md section 8.4), checked.

manifest.json is written last and lists every file's size and SHA-256, so a run directory without
it, or whose files do not match it, is an interrupted or altered run; the summary's identity and
metrics must be the ones summary.csv lists for the cell, else the timeseries beside it belongs to
another run than the numbers the report prints.
"""

import hashlib
import os

import numpy as np

from .inputs import Problems, json_field, json_number, json_type, number, read_csv, read_json
from .summary import Cell, cell_name

METRICS = {"rms_cte_m": ("rms", 1e-6), "max_cte_m": ("max", 1e-6), "time_s": ("time", 1e-4),
           "mean_speed_mps": ("vmean", 1e-5)}  # key in the rows, printing tolerance of summary.csv

# the timeseries columns the report reads and what each must hold (empty where a mode has none)
TIMESERIES = {"s": number(0), "x": number(), "y": number(), "v": number(), "steer_wheel_deg": number(),
              "tau2_transit": number(0, empty=True)}


def sha256_of(path: str) -> str:
    digest = hashlib.sha256()
    with open(path, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 16), b""):
            digest.update(chunk)
    return digest.hexdigest()


def check_manifest(run: str, problems: Problems) -> bool:
    """runs/<cell>/manifest.json present and every file it lists as the run wrote it."""
    path = os.path.join(run, "manifest.json")
    if not os.path.exists(path):
        problems.add(path, 0, "missing: the run is incomplete (expected manifest.json, written last by "
                              "teleopsim run)")
        return False
    doc = read_json(path, problems)
    files = doc.get("files") if isinstance(doc, dict) else None
    if not isinstance(files, list) or not files:
        problems.add(path, 1, "no 'files' list (expected teleopsim run's manifest)")
        return False
    for entry in files:
        name = entry.get("path") if isinstance(entry, dict) else None
        if not isinstance(name, str) or os.path.isabs(name) or ".." in name.split("/"):
            problems.add(path, 1, f"file entry {entry!r} (expected a path inside the run directory)")
            return False
        file = os.path.join(run, name)
        if (not os.path.isfile(file) or os.path.getsize(file) != entry.get("bytes")
                or sha256_of(file) != entry.get("sha256")):
            problems.add(file, 0, "does not match manifest.json (expected the file as the run wrote it: "
                                  "missing, changed or truncated since)")
            return False
    if not any(isinstance(e, dict) and e.get("path") == "summary.json" for e in files):
        problems.add(os.path.join(run, "summary.json"), 0, "missing: manifest.json lists no summary.json "
                                                           "(expected teleopsim run's summary)")
        return False
    return True


def check_run(run: str, problems: Problems, cell: Cell, rows: dict[str, dict], csv_path: str) -> None:
    """runs/<cell>/summary.json: complete, of this cell, with the metrics of summary.csv's rows
    {region: row} for the cell."""
    if not check_manifest(run, problems):
        return
    path = os.path.join(run, "summary.json")
    doc = read_json(path, problems)
    if doc is None:
        return
    if not isinstance(doc, dict):
        problems.add(path, 1, "not a JSON object (expected teleopsim run's summary)")
        return
    mode = json_field(path, problems, doc, "mode", json_type(str, "a mode name"))
    speed = json_field(path, problems, doc, "speed_kmh", json_number(0, lo_open=True))
    seed = json_field(path, problems, doc, "seed", json_type(int, "a positive integer"))
    if (mode, speed, seed) != cell[:3] and None not in (mode, speed, seed):
        problems.add(path, 1, f"is the run of {mode} at {speed:g} km/h seed {seed} (expected "
                              f"{cell_name(cell)}'s, as its directory says)")
        return
    lap = json_field(path, problems, doc, "lap", json_type(dict, "an object"))
    regions = json_field(path, problems, doc, "regions", json_type(list, "a list of objects"))
    if lap is None or regions is None:
        return
    seen = {}
    for i, obj in enumerate([lap] + regions):
        where = "lap" if i == 0 else f"regions[{i - 1}]"
        region = json_field(path, problems, obj, "region", json_type(str, "a region name"), where)
        if region is None:
            continue
        if (i == 0) != (region == "lap"):
            problems.add(path, 1, f"{where}.region is '{region}' (expected 'lap' in lap only)")
            continue
        seen[region] = obj
        row = rows.get(region)
        if row is None:
            problems.add(path, 1, f"{where}: region {region} has no row in {csv_path} (expected the regions "
                                  f"{','.join(rows)})")
            continue
        for key, (col, tol) in METRICS.items():
            v = json_field(path, problems, obj, key, json_number(0), where)
            if v is not None and abs(v - row[col]) > tol:
                problems.add(csv_path, row["line"], f"{key} {row[col]:g} differs from {path}'s {v:g} (expected "
                                                    f"the run's value)")
        reset = json_field(path, problems, obj, "reset", json_type(bool, "true or false"), where)
        if reset is not None and reset != row["reset"]:
            problems.add(csv_path, row["line"], f"reset {int(row['reset'])} differs from {path}'s "
                                                f"{str(reset).lower()} (expected the run's value)")
    absent = [r for r in rows if r not in seen]
    if absent:
        problems.add(path, 1, f"no metrics of {', '.join(absent)} (expected every region of {csv_path})")


def read_timeseries(path: str, problems: Problems, columns: list[str]) -> dict[str, np.ndarray] | None:
    """The named columns of a run's timeseries.csv as float arrays (NaN: empty), or None.

    Columns are looked up by name (a column added at the end breaks no reader), every row must
    have the header's field count and each column read its type."""
    spec = {c: (c, TIMESERIES[c]) for c in columns}
    rows = read_csv(path, problems, spec)
    if rows is None or not problems.clean(path):
        return None
    if not rows:
        problems.add(path, 2, "no rows after the header (expected 100 Hz samples of a run)")
        return None
    return {c: np.array([r[c] for r in rows], dtype=float) for c in columns}
