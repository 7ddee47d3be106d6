"""Validation of every file the report reads, so no figure or verdict rests on unchecked data.

Every reader goes through this module: bytes are decoded strictly, a CSV's header must be the
writer's, every row must have the header's field count and end in a newline (a truncated last
row is caught), every field used is parsed with its type and range. Problems are collected as
`FILE:LINE: what is wrong (expected ...)` lines and raised together as one InputError.
"""

import json
import math
import re
from collections.abc import Callable, Iterable

MAX_PER_FILE = 20  # problems listed per file; the rest are counted
NUMBER = re.compile(r"-?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][-+]?[0-9]+)?")  # [0-9]: \d takes any script's digits
NAME = re.compile(r"[A-Za-z0-9_-]+")


class InputError(Exception):
    """Inputs that failed validation; `problems` holds one `FILE:LINE: ...` line each."""

    def __init__(self, problems: list[str]):
        super().__init__("\n".join(problems))
        self.problems = problems


class FieldError(ValueError):
    """One field that does not parse; the message says what was expected."""


class Problems:
    """The problems of all files read so far, so one run of the report names all of them."""

    def __init__(self) -> None:
        self.lines: list[str] = []
        self.count: dict[str, int] = {}

    def add(self, path: str, line: int, what: str) -> None:
        n = self.count.get(path, 0) + 1
        self.count[path] = n
        if n <= MAX_PER_FILE:
            self.lines.append(f"{path}:{line}: {what}")
        elif n == MAX_PER_FILE + 1:
            self.lines.append(f"{path}:{line}: more problems after this line, not listed")

    def clean(self, path: str) -> bool:
        """True while `path` has no problem: its data may be used."""
        return path not in self.count

    def check(self) -> None:
        """Raise the problems collected so far, if any."""
        if self.lines:
            raise InputError(self.lines)


Parser = Callable[[str], object]


def number(lo: float | None = None, hi: float | None = None, lo_open: bool = False,
           empty: bool = False) -> Parser:
    """A parser of a finite decimal number in [lo, hi] ((lo, hi] with lo_open); '' -> NaN if empty."""
    if lo is None and hi is None:
        want = "a finite number"
    elif hi is None:
        want = f"a finite number {'>' if lo_open else '>='} {lo:g}"
    elif lo is None:
        want = f"a finite number <= {hi:g}"
    else:
        want = f"a number in {'(' if lo_open else '['}{lo:g}, {hi:g}]"
    if empty:
        want += " or empty"

    def parse(text: str) -> float:
        if text == "" and empty:
            return math.nan
        if not NUMBER.fullmatch(text):
            raise FieldError(f"'{clip(text)}' is not a number (expected {want})")
        x = float(text)
        if not math.isfinite(x) or (lo is not None and (x <= lo if lo_open else x < lo)) \
                or (hi is not None and x > hi):
            raise FieldError(f"{text} is out of range (expected {want})")
        return x
    return parse


def positive_int(text: str) -> int:
    if not re.fullmatch(r"[1-9][0-9]{0,8}", text):
        raise FieldError(f"'{clip(text)}' is not a positive integer (expected 1, 2, ...)")
    return int(text)


def flag(text: str) -> bool:
    if text not in ("0", "1"):
        raise FieldError(f"'{clip(text)}' is not a flag (expected 0 or 1)")
    return text == "1"


def name(text: str) -> str:
    if not NAME.fullmatch(text):
        raise FieldError(f"'{clip(text)}' is not a name (expected letters, digits, '_' or '-')")
    return text


def one_of(names: Iterable[str], what: str) -> Parser:
    allowed = list(names)

    def parse(text: str) -> str:
        if text not in allowed:
            raise FieldError(f"unknown {what} '{clip(text)}' (expected one of {', '.join(allowed)})")
        return text
    return parse


def clip(text: str, n: int = 40) -> str:
    """A field as quoted in a message: printable and short, whatever the input holds."""
    text = text.encode("unicode_escape").decode("ascii")
    return text if len(text) <= n else text[:n] + "..."


def decode(path: str, data: bytes, problems: Problems) -> str | None:
    """UTF-8 text without control characters (other than newline and tab), else None."""
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as e:
        problems.add(path, data[:e.start].count(b"\n") + 1,
                     f"byte 0x{data[e.start]:02x} at offset {e.start} is not UTF-8 text "
                     f"(expected a text file; is it binary or damaged?)")
        return None
    bad = re.search(r"[\x00-\x08\x0b-\x1f\x7f]", text)
    if bad:
        problems.add(path, text.count("\n", 0, bad.start()) + 1,
                     f"control character {clip(bad.group())} (expected a text file; is it binary or damaged?)")
        return None
    return text


def read_bytes(path: str, problems: Problems) -> bytes | None:
    try:
        with open(path, "rb") as f:
            return f.read()
    except OSError as e:
        problems.add(path, 0, f"cannot be read: {e.strerror} (expected a readable file)")
        return None


Row = tuple[int, list[str]]


def csv_rows(path: str, data: bytes, problems: Problems, columns: list[str],
             exact: bool = True) -> tuple[dict[str, int], list[Row]] | None:
    """The header's column index and the rows (line number, fields) with the header's field count.

    exact: the header must be `columns`; else it must hold them (a reader that looks columns up
    by name). The writers never quote, so a field is the text between commas."""
    text = decode(path, data, problems)
    if text is None:
        return None
    want = ",".join(columns)
    if text == "":
        problems.add(path, 1, f"empty file (expected the header {want})")
        return None
    lines = text.split("\n")
    if lines[-1] == "":
        lines.pop()
    else:
        problems.add(path, len(lines), "last line has no newline: the file is truncated (expected every "
                                       "line to end in a newline)")
    header = lines[0].split(",") if lines else []
    if exact and header != columns:
        problems.add(path, 1, f"header '{clip(lines[0] if lines else '', 120)}' (expected {want})")
        return None
    index: dict[str, int] = {}
    for i, c in enumerate(header):
        if c in index:
            problems.add(path, 1, f"column '{clip(c)}' appears twice (expected each column once)")
            return None
        index[c] = i
    absent = [c for c in columns if c not in index]
    if absent:
        problems.add(path, 1, f"no column {', '.join(absent)} (expected a header with {want})")
        return None
    rows = []
    for n, line in enumerate(lines[1:], start=2):
        fields = line.split(",")
        if len(fields) != len(header):
            problems.add(path, n, f"{len(fields)} fields (expected {len(header)}: {','.join(header)})")
            continue
        rows.append((n, fields))
    return index, rows


def parse_rows(path: str, problems: Problems, index: dict[str, int], rows: list[Row],
               spec: dict[str, tuple[str, Parser]]) -> list[dict]:
    """Rows as dicts {key: value} by spec {column: (key, parser)}, plus 'line'; bad rows are dropped."""
    out = []
    for n, fields in rows:
        row: dict = {"line": n}
        for column, (key, parse) in spec.items():
            try:
                row[key] = parse(fields[index[column]])
            except FieldError as e:
                problems.add(path, n, f"{column} {e}")
                row = None
                break
        if row is not None:
            out.append(row)
    return out


def read_csv(path: str, problems: Problems, spec: dict[str, tuple[str, Parser]],
             columns: list[str] | None = None, data: bytes | None = None) -> list[dict] | None:
    """A CSV with the exact header `columns` (default: spec's columns) parsed by spec; None if unusable.

    With columns None the header need only hold spec's columns (lookup by name)."""
    if data is None:
        data = read_bytes(path, problems)
        if data is None:
            return None
    table = csv_rows(path, data, problems, columns if columns is not None else list(spec),
                     exact=columns is not None)
    if table is None:
        return None
    return parse_rows(path, problems, table[0], table[1], spec)


def read_json(path: str, problems: Problems) -> object | None:
    """A parsed JSON file, or None with the problem named (line of a syntax error)."""
    data = read_bytes(path, problems)
    if data is None:
        return None
    text = decode(path, data, problems)
    if text is None:
        return None
    try:
        return json.loads(text, parse_constant=reject_constant)
    except FieldError as e:
        problems.add(path, 1, str(e))
    except json.JSONDecodeError as e:
        problems.add(path, e.lineno, f"not JSON: {e.msg} at column {e.colno} (expected a JSON document)")
    return None


def reject_constant(text: str) -> None:
    raise FieldError(f"{text} in JSON (expected finite numbers only)")


def json_field(path: str, problems: Problems, obj: object, key: str, parse: Callable[[object], object],
               where: str = "") -> object:
    """obj[key] checked by parse (raising FieldError); None with the problem named."""
    label = f"{where}.{key}" if where else key
    if not isinstance(obj, dict) or key not in obj:
        problems.add(path, 1, f"no '{label}' (expected the key in {where or 'the top-level object'})")
        return None
    try:
        return parse(obj[key])
    except FieldError as e:
        problems.add(path, 1, f"{label} {e}")
        return None


def json_number(lo: float | None = None, lo_open: bool = False) -> Callable[[object], float]:
    """A JSON number (not a bool), finite, >= lo (> lo with lo_open)."""
    want = "a finite number" + ("" if lo is None else f" {'>' if lo_open else '>='} {lo:g}")

    def parse(v: object) -> float:
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) \
                or (lo is not None and (v <= lo if lo_open else v < lo)):
            raise FieldError(f"is {clip(json.dumps(v))} (expected {want})")
        return float(v)
    return parse


def json_type(kind: type, what: str) -> Callable[[object], object]:
    def parse(v: object) -> object:
        if not isinstance(v, kind) or (kind is int and isinstance(v, bool)):
            raise FieldError(f"is {clip(json.dumps(v))} (expected {what})")
        return v
    return parse
