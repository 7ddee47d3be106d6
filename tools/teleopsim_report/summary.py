"""summary.csv and delay_scale.csv: the writer's columns, one row per cell and region, a complete grid.

The columns are app/cli/sweep_command.cpp's (docs/design.md section 8.5). A sweep writes every
mode x speed x seed 1..N cell with a row per track region and `lap`, so a cell or row that is
missing, doubled or out of range means a damaged file, and the report refuses it instead of
averaging what is left.
"""

from .inputs import Problems, flag, name, number, one_of, positive_int, read_bytes, read_csv
from .stats import MODES

COLUMNS = ["mode", "speed_kmh", "seed", "region", "rms_cte_m", "max_cte_m", "time_s",
           "mean_speed_mps", "reset"]
SCALE_COLUMNS = COLUMNS[:3] + ["delay_scale"] + COLUMNS[3:]
VALUES = ("rms", "max", "time", "vmean", "reset")

Cell = tuple  # (mode, speed, seed) or (mode, speed, seed, scale)


def cell_name(cell: Cell) -> str:
    """The run directory name of a cell, as sweep_command.cpp's CellName (%g speeds and scales)."""
    mode, speed, seed = cell[:3]
    return f"{mode}_{speed:g}kmh_seed{seed}" + (f"_ds{cell[3]:g}" if len(cell) > 3 and cell[3] != 1.0 else "")


def cell_of(row: dict) -> Cell:
    key = (row["mode"], row["speed"], row["seed"])
    return key + (row["scale"],) if "scale" in row else key


def read_summary(path: str, problems: Problems, regions: list[str] | None,
                 data: bytes | None = None) -> list[dict] | None:
    """summary.csv's rows, checked; None when the file is unusable (problems then say why).

    regions: the track's region names (report/track/regions.csv), None if not exported; then
    every cell must have the regions some cell has."""
    rows = read_rows(path, problems, regions, False, data)
    cells = by_cell(path, problems, rows, regions) if rows is not None else None
    if cells is None:
        return None
    modes = sorted({c[0] for c in cells}, key=MODES.index)
    speeds = sorted({c[1] for c in cells})
    seeds = range(1, max(c[2] for c in cells) + 1)
    for m in modes:
        for v in speeds:
            for s in seeds:
                if (m, v, s) not in cells:
                    problems.add(path, 1, f"cell {cell_name((m, v, s))} missing (expected rows for every mode x "
                                          f"speed x seed: {', '.join(modes)} x {', '.join(f'{x:g}' for x in speeds)}"
                                          f" km/h x seeds 1..{seeds[-1]})")
    return rows if problems.clean(path) else None


def read_delay_scale(path: str, problems: Problems, regions: list[str] | None,
                     summary: list[dict] | None, summary_path: str) -> list[dict] | None:
    """delay_scale.csv's rows, checked against summary.csv's (None: that is unusable, this file's
    own checks only); None when the file is unusable.

    Its grid is summary.csv's at delay_scale 1 (the same values) plus, at the highest speed, every
    other scale for every mode and seed."""
    rows = read_rows(path, problems, regions, True)
    cells = by_cell(path, problems, rows, regions) if rows is not None else None
    if cells is None or summary is None:
        return None
    base = {}
    for r in summary:
        base.setdefault(cell_of(r), {})[r["region"]] = r
    vmax = max(c[1] for c in base)
    scales = sorted({c[3] for c in cells} - {1.0})
    expected = {c + (1.0,) for c in base} | {c + (s,) for c in base if c[1] == vmax for s in scales}
    for cell, region_rows in cells.items():
        if cell not in expected:
            problems.add(path, min(r["line"] for r in region_rows.values()),
                         f"cell {cell_name(cell[:3])} at delay_scale {cell[3]:g} is not in {summary_path}'s grid "
                         f"(expected scale 1 for each of its cells, other scales at {vmax:g} km/h only)")
            continue
        if cell[3] != 1.0:
            continue
        for region, r in region_rows.items():
            b = base[cell[:3]].get(region)
            if b is not None and any(r[k] != b[k] for k in VALUES):
                problems.add(path, r["line"], f"differs from {summary_path}:{b['line']} (expected the same "
                                              f"values at delay_scale 1)")
    for cell in sorted(expected - set(cells), key=str):
        problems.add(path, 1, f"cell {cell_name(cell[:3])} at delay_scale {cell[3]:g} missing (expected every "
                              f"cell of {summary_path} at scale 1 and {', '.join(f'{s:g}' for s in scales) or 'none'} "
                              f"at {vmax:g} km/h)")
    return rows if problems.clean(path) else None


def read_rows(path: str, problems: Problems, regions: list[str] | None, with_scale: bool,
              data: bytes | None = None) -> list[dict] | None:
    """The rows, each field typed and in range and rms <= max; None if any is not (the grid checks
    then would only repeat the problem)."""
    spec = {
        "mode": ("mode", one_of(MODES, "mode")),
        "speed_kmh": ("speed", number(0, 60, lo_open=True)),
        "seed": ("seed", positive_int),
    }
    if with_scale:
        spec["delay_scale"] = ("scale", number(0, 10))
    spec.update({
        "region": ("region", one_of(regions + ["lap"], "region") if regions is not None else name),
        "rms_cte_m": ("rms", number(0)),
        "max_cte_m": ("max", number(0)),
        "time_s": ("time", number(0)),
        "mean_speed_mps": ("vmean", number(0)),
        "reset": ("reset", flag),
    })
    if data is None:
        data = read_bytes(path, problems)
        if data is None:
            return None
    rows = read_csv(path, problems, spec, SCALE_COLUMNS if with_scale else COLUMNS, data)
    if rows is None:
        return None
    if not rows and problems.clean(path):
        problems.add(path, 2, "no rows after the header (expected a row per mode x speed x seed x region)")
    for r in rows:
        if r["rms"] > r["max"] + 1e-6:
            problems.add(path, r["line"], f"rms_cte_m {r['rms']:g} > max_cte_m {r['max']:g} (expected RMS <= max)")
    return rows if problems.clean(path) else None


def by_cell(path: str, problems: Problems, rows: list[dict],
            regions: list[str] | None) -> dict[Cell, dict[str, dict]] | None:
    """{cell: {region: row}}, each region once and every cell with every region and lap; None if not."""
    cells: dict[Cell, dict[str, dict]] = {}
    for r in rows:
        cell = cells.setdefault(cell_of(r), {})
        first = cell.get(r["region"])
        if first is not None:
            problems.add(path, r["line"], f"duplicate of line {first['line']}: {cell_name(cell_of(r)[:3])} region "
                                          f"{r['region']} (expected one row per cell and region)")
            continue
        cell[r["region"]] = r
    if regions is None:
        regions = sorted({r["region"] for r in rows} - {"lap"})
    want = regions + ["lap"]
    for cell, region_rows in cells.items():
        absent = [x for x in want if x not in region_rows]
        if absent:
            problems.add(path, min(r["line"] for r in region_rows.values()),
                         f"cell {cell_name(cell[:3])}{'' if len(cell) == 3 else f' at delay_scale {cell[3]:g}'} has no "
                         f"row for {', '.join(absent)} (expected {','.join(want)})")
    return cells if problems.clean(path) else None
