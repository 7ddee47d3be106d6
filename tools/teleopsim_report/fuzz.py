"""A mutation fuzzer of the summary.csv reader: any exception but InputError is a finding.

Usage (from tools/): python3 -m teleopsim_report.fuzz SECONDS [SEED]

Starts from the valid synthetic summary.csv and stacks 1-4 mutations (byte flips, truncation,
line duplication, removal and swaps, field swaps and odd field values, random bytes). An input
the reader accepts must also hold only what the writer can write (ASCII, finite non-negative
metrics, one row per cell and region), else that is a finding too. Prints the executions and
the findings, one example each; exit status 1 with findings.
"""

import random
import sys
import time
import traceback
from collections.abc import Callable

from .inputs import InputError, Problems
from .summary import cell_of, read_summary
from .synthetic import BOUNDS, summary_csv

ODD = ["", "nan", "NaN", "inf", "-inf", "-1", "-0", "1e309", "1e-400", "0x10", "1_0", " 1", "1 ", "+1", ".", "-",
       "lap", "A", "Z", "0", "2", "true", "１４", "٣", "é", "\t", "\"1\"", "9" * 400, "delay-srpt", "human-srpt",
       "1.5", "61", "10", "1e2", "-.5"]


def mutate(rng: random.Random, data: bytes) -> bytes:
    """One random mutation of data."""
    lines = data.split(b"\n")
    kind = rng.randrange(10)
    if kind == 0 and data:  # flip a bit
        i = rng.randrange(len(data))
        return data[:i] + bytes([data[i] ^ (1 << rng.randrange(8))]) + data[i + 1:]
    if kind == 1 and data:  # truncate
        return data[:rng.randrange(len(data))]
    if kind == 2:  # duplicate a line
        i = rng.randrange(len(lines))
        return b"\n".join(lines[:i + 1] + [lines[i]] + lines[i + 1:])
    if kind == 3 and len(lines) > 1:  # remove a line
        i = rng.randrange(len(lines))
        return b"\n".join(lines[:i] + lines[i + 1:])
    if kind == 4 and len(lines) > 1:  # swap two lines
        i, j = rng.randrange(len(lines)), rng.randrange(len(lines))
        lines[i], lines[j] = lines[j], lines[i]
        return b"\n".join(lines)
    if kind in (5, 6):  # swap two fields of a line, or set one to an odd value
        i = rng.randrange(len(lines))
        fields = lines[i].split(b",")
        a, b = rng.randrange(len(fields)), rng.randrange(len(fields))
        if kind == 5:
            fields[a], fields[b] = fields[b], fields[a]
        else:
            fields[a] = rng.choice(ODD).encode()
        lines[i] = b",".join(fields)
        return b"\n".join(lines)
    if kind == 7:  # insert random bytes
        i = rng.randrange(len(data) + 1)
        return data[:i] + rng.randbytes(rng.randrange(1, 16)) + data[i:]
    if kind == 8:  # replace a byte
        i = rng.randrange(len(data) + 1)
        return data[:i] + rng.randbytes(1) + data[i + 1:]
    return rng.randbytes(rng.randrange(200))  # random bytes only


def accepted_ok(data: bytes, rows: list[dict]) -> str | None:
    """Why an accepted input is not one the writer could have written, or None."""
    if not data.isascii():
        return "accepted non-ASCII input"
    seen = set()
    for r in rows:
        key = cell_of(r) + (r["region"],)
        if key in seen:
            return f"accepted a duplicate row {key}"
        seen.add(key)
        if not all(r[k] >= 0 and r[k] < float("inf") for k in ("rms", "max", "time", "vmean")):
            return f"accepted a metric out of range at line {r['line']}"
    return None


def run(seconds: float, seed: int, out: Callable[[str], None] = print) -> int:
    """Fuzz for `seconds`; returns the number of distinct findings."""
    rng = random.Random(seed)
    valid = summary_csv().encode()
    regions = list(BOUNDS)
    findings: dict[str, tuple[bytes, str]] = {}
    executions = accepted = 0
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        data = valid
        for _ in range(rng.randint(1, 4)):
            data = mutate(rng, data)
        problems = Problems()
        try:
            rows = read_summary("summary.csv", problems, regions if rng.random() < 0.5 else None, data)
            problems.check()
            accepted += 1
            why = accepted_ok(data, rows)
            if why is not None:
                findings.setdefault(why, (data, why))
        except InputError as e:
            if not e.problems or not all(p.startswith("summary.csv:") for p in e.problems):
                findings.setdefault("malformed problem lines", (data, "\n".join(e.problems)))
        except Exception as e:  # a finding: the reader must fail with InputError only
            frame = traceback.extract_tb(e.__traceback__)[-1]
            key = f"{type(e).__name__} at {frame.filename}:{frame.lineno}"
            findings.setdefault(key, (data, traceback.format_exc()))
        executions += 1
    out(f"fuzz summary-csv: {executions} executions in {seconds:g} s (seed {seed}), {accepted} accepted, "
        f"{executions - accepted} rejected with InputError, {len(findings)} finding(s)")
    for key, (data, detail) in findings.items():
        out(f"finding: {key}\n  input: {data[:300]!r}\n  {detail.strip()}")
    return len(findings)


def main(argv: list[str]) -> int:
    if len(argv) not in (2, 3) or not all(a.isdigit() for a in argv[1:]):
        sys.stderr.write(__doc__)
        return 2
    return 1 if run(float(argv[1]), int(argv[2]) if len(argv) == 3 else int(time.time())) else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
