"""CSV / TSV / XLSX in and out: the one reader and writer of spreadsheet files.

What it reads and writes (formats in docs/report.md, "Export and import"; grid rules in
docs/frontend.md):

* **grids** of non-negative numbers with one error per bad cell (:func:`parse_table`: a
  direction's joint distribution pasted or uploaded in the dashboard);
* the **exchange formats** -- allowable-height tables, joint wave distributions, workability
  results -- each with a writer and a reader that gives back exactly what was written (numbers
  as Python's shortest round-tripping ``repr``, also in XLSX, which this module writes itself).

Reading is bounded (issue 13): a file is refused before its cells are materialised when its
declared extent (the XLSX ``<dimension>``), its actual extent (rows and cells as they stream
in), its number of sheets or its uncompressed size exceed :class:`ReadLimits` -- set by the
caller from the study's grid with a margin.  A workbook is opened once, read-only and lazily
(openpyxl ``read_only``); a formula cell is refused with its cell reference (CalmBerth reads
values, not formulas it cannot recompute).

Writing neutralises formula injection (issue 13): a text cell that starts with ``= + - @``, a
tab or a carriage return (or with ``'``) is written with a leading ``'`` in CSV, and as a
string cell with Excel's quote prefix in XLSX; the readers of the exchange formats undo it, so
names round-trip exactly.

No web or database imports: this is part of the core (tests/test_layering.py).

Depends on: openpyxl (reading XLSX); the results export takes a
:class:`calmberth.workability.result.StudyResult`.
"""

from __future__ import annotations

import csv
import io
import math
import re
import unicodedata
import zipfile
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any
from xml.sax.saxutils import escape, quoteattr

import openpyxl
from openpyxl.utils import get_column_letter
from openpyxl.utils.exceptions import InvalidFileException

from calmberth.io.isolation import refused_allocation

if TYPE_CHECKING:  # for the annotations only: the upload reader's process stays small
    from calmberth.workability.result import StudyResult

FORMAT_TAG_TABLE = "calmberth allowable-height table"
FORMAT_TAG_CLIMATE = "calmberth joint distribution"
FORMAT_TAG_RESULTS = "calmberth workability results"
#: The corner cell of a table grid: rows are angles, columns periods.
GRID_CORNER = "angle_deg \\ period_s"
CLIMATE_HEAD = ("direction", "height_from_m", "height_to_m")

CSV_MEDIA_TYPE = "text/csv; charset=utf-8"
XLSX_MEDIA_TYPE = "application/vnd.openxmlformats-officedocument.spreadsheetml.sheet"

DASHES = {"-", "\u2010", "\u2011", "\u2012", "\u2013", "\u2014", "\u2015", "\u2212", "\uff0d", "\u30fc"}


# ---- errors and limits -------------------------------------------------------------------------


class TableReadError(ValueError):
    """The file as a whole cannot be read (not CSV, a broken XLSX, too large, a formula...);
    ``where`` names the place (the request's field)."""

    def __init__(self, message: str, where: str = "body.file") -> None:
        super().__init__(message)
        self.where = where

    def __reduce__(self) -> tuple[Any, ...]:  # picklable with its place (uploads are read in a child process)
        return type(self), (str(self), self.where)


class ExchangeError(TableReadError):
    """A file that does not hold the expected exchange format."""


class ExtentError(TableReadError):
    """A sheet larger than the grid it should hold (declared or actual extent, sheets, size)."""


@dataclass(frozen=True)
class ReadLimits:
    """The largest file a reader accepts: rows and columns of a sheet (counted from A1), sheets,
    and the workbook's uncompressed size [bytes] (its members as the zip declares them)."""

    max_rows: int = 500
    max_cols: int = 200
    max_sheets: int = 64
    max_uncompressed_bytes: int = 64 * 1024 * 1024

    @classmethod
    def around(cls, rows: int, cols: int, sheets: int = 1) -> ReadLimits:
        """Limits for a grid of ``rows`` x ``cols`` on ``sheets`` sheets, with a margin: twice the
        grid or 50 more rows / columns / sheets, whichever is more (room for headers, notes, a
        finer binning), so that only a sheet far beyond the study's grid is refused."""

        def margin(n: int) -> int:
            return n + max(n, 50)

        r, c, s = margin(rows), margin(cols), margin(sheets)
        # ~64 bytes of sheet XML per cell is generous (a number cell is ~30); 8 MiB at least
        return cls(max_rows=r, max_cols=c, max_sheets=s, max_uncompressed_bytes=max(8 << 20, 64 * r * c * s))


DEFAULT_LIMITS = ReadLimits()


# ---- numbers and text ---------------------------------------------------------------------------


def fmt_number(x: float | int | None) -> str:
    """The shortest text that reads back as exactly ``x`` ('' for None; integers without '.0')."""
    if x is None:
        return ""
    v = float(x)
    if v.is_integer() and abs(v) < 1e15:
        return str(int(v))
    return repr(v)


#: What makes a spreadsheet read a text cell as a formula (OWASP "CSV injection").
FORMULA_TRIGGERS = ("=", "+", "-", "@", "\t", "\r")


def neutralise(text: str) -> str:
    """``text`` with a leading ``'`` if a spreadsheet could take it for a formula (or if it starts
    with ``'`` itself, so that :func:`restore` is exact for every text)."""
    return "'" + text if text.startswith(FORMULA_TRIGGERS) or text.startswith("'") else text


def restore(text: str) -> str:
    """The inverse of :func:`neutralise`."""
    if len(text) > 1 and text[0] == "'" and (text[1] == "'" or text[1:].startswith(FORMULA_TRIGGERS)):
        return text[1:]
    return text


def _num(raw: Any, where: str, *, allow_empty: bool = False) -> float | None:
    if raw is None or (isinstance(raw, str) and raw.strip() == ""):
        if allow_empty:
            return None
        raise ExchangeError(f"{where}: a number is required")
    if isinstance(raw, bool):
        raise ExchangeError(f"{where}: {raw!r} is not a number")
    if isinstance(raw, (int, float)):
        v = float(raw)
    else:
        text = unicodedata.normalize("NFKC", str(raw)).strip()
        try:
            v = float(text)
        except ValueError:
            raise ExchangeError(f"{where}: {raw!r} is not a number") from None
    if not math.isfinite(v):
        raise ExchangeError(f"{where}: {raw!r} is not a finite number")
    return v


def _text(raw: Any) -> str:
    """A text cell of an exchange file as written (formula neutralisation undone)."""
    if raw is None:
        return ""
    if isinstance(raw, (int, float)) and not isinstance(raw, bool):
        return fmt_number(raw)
    return restore(str(raw).strip())


_BIN = re.compile(r"^\s*(\d+(?:\.\d*)?(?:[eE][+-]?\d+)?)\s*[-\u2013]\s*(\d+(?:\.\d*)?(?:[eE][+-]?\d+)?)\s*(?:s)?\s*$")


def bin_label(lo: float, hi: float) -> str:
    """A period bin as a column header: ``3-4`` (edges in seconds)."""
    return f"{fmt_number(lo)}-{fmt_number(hi)}"


def parse_bin_label(text: Any, where: str) -> tuple[float, float]:
    m = _BIN.match(_text(text))
    if not m:
        raise ExchangeError(f"{where}: {text!r} is not a period bin 'lower-upper' in seconds (e.g. '3-4')")
    return float(m.group(1)), float(m.group(2))


# ---- reading cells (bounded) ----------------------------------------------------------------------


@dataclass
class Cells:
    """The cells of a file: per sheet read, its name (None for CSV) and rows of raw values."""

    sheets: list[tuple[str | None, list[list[Any]]]]
    sheet_names: list[str]  # XLSX: every sheet of the workbook
    is_xlsx: bool


def is_xlsx(data: bytes, filename: str | None) -> bool:
    return data[:2] == b"PK" or (filename or "").lower().endswith((".xlsx", ".xlsm"))


def _decode(data: bytes) -> str:
    for enc in ("utf-8-sig", "cp932"):  # Excel saves Japanese CSV as Shift_JIS (cp932)
        try:
            return data.decode(enc)
        except UnicodeDecodeError:
            continue
    raise TableReadError("the file is neither UTF-8 nor Shift_JIS text")


def _too_large(what: str, limits: ReadLimits) -> ExtentError:
    return ExtentError(f"{what}: more than the {limits.max_rows} rows x {limits.max_cols} columns this file may hold "
                       "(the study's grid with a margin)")


def read_delimited(text: str, limits: ReadLimits = DEFAULT_LIMITS) -> list[list[str]]:
    """Text -> rows of cells: tab-separated if it has a tab, else ';' or ',' (sniffed); refused
    (ExtentError) at the first row or cell beyond ``limits``."""
    lines = text.replace("\r\n", "\n").replace("\r", "\n")
    if "\t" in lines:
        delim = "\t"
    else:
        sample = lines[:4096]
        delim = ";" if sample.count(";") > sample.count(",") else ","
    rows: list[list[str]] = []
    for i, row in enumerate(csv.reader(io.StringIO(lines), delimiter=delim), start=1):
        if len(row) > limits.max_cols and any(c.strip() for c in row[limits.max_cols:]):
            raise _too_large(f"row {i} has {len(row)} cells", limits)
        if i > limits.max_rows:
            if any(c.strip() for c in row):
                raise _too_large(f"row {i}", limits)
            continue  # blank lines beyond the grid: dropped
        rows.append(row[:limits.max_cols])
    return rows


def _check_archive(data: bytes, limits: ReadLimits) -> None:
    """The zip's directory, before anything is decompressed: its declared uncompressed sizes
    (which bound what decompression yields: zipfile stops at them and checks the CRC)."""
    try:
        with zipfile.ZipFile(io.BytesIO(data)) as z:
            total = sum(i.file_size for i in z.infolist())
    except (zipfile.BadZipFile, OSError, ValueError) as e:
        if refused_allocation(e):
            raise  # the memory bound, not a bad file (calmberth.io.isolation)
        raise TableReadError(f"not a readable XLSX workbook ({e.__class__.__name__})") from None
    if total > limits.max_uncompressed_bytes:
        raise ExtentError(f"the workbook expands to {total / 2**20:.0f} MiB, more than the "
                          f"{limits.max_uncompressed_bytes / 2**20:.0f} MiB a sheet of this grid may need")


def _sheet_cells(ws: Any, name: str, limits: ReadLimits) -> list[list[Any]]:
    """One read-only worksheet's values, streamed row by row within ``limits``."""
    at = f"sheet {name!r}"
    rows, cols = ws.max_row, ws.max_column  # the declared <dimension>, read before any cell
    if (rows or 0) > limits.max_rows or (cols or 0) > limits.max_cols:
        raise _too_large(f"{at} declares the extent {ws.calculate_dimension()}", limits)
    ws.reset_dimensions()  # a dimension may also understate: read what is there, row by row
    out: list[list[Any]] = []
    for i, row in enumerate(ws.iter_rows(), start=1):
        if len(row) > limits.max_cols:
            raise _too_large(f"{at}, cell {get_column_letter(len(row))}{i}", limits)
        if i > limits.max_rows:
            if row:
                raise _too_large(f"{at}, row {i}", limits)
            continue
        values = []
        for j, c in enumerate(row):
            if getattr(c, "data_type", None) == "f":
                raise TableReadError(
                    f"{at}, cell {get_column_letter(j + 1)}{i} holds a formula ({str(c.value)[:40]}): CalmBerth reads "
                    "values only -- paste the values (Paste Special > Values) and upload again")
            values.append(c.value)
        out.append(values)
    return out


def read_cells(data: bytes, filename: str | None = None, *, limits: ReadLimits = DEFAULT_LIMITS,
               sheet: str | None = None, all_sheets: bool = False) -> Cells:
    """File bytes (CSV, TSV, TXT or XLSX, told apart by name and content) -> its cells.

    XLSX: ``sheet`` names the sheet to read if the workbook has it (default: the first), or
    ``all_sheets`` reads every sheet; the workbook is opened once.
    """
    if not is_xlsx(data, filename):
        return Cells([(None, read_delimited(_decode(data), limits))], [], False)
    _check_archive(data, limits)
    try:
        wb = openpyxl.load_workbook(io.BytesIO(data), read_only=True, data_only=False)
    except Exception as e:  # a broken part openpyxl trips over  # noqa: BLE001
        if refused_allocation(e):
            raise  # the memory bound, not a bad file (calmberth.io.isolation)
        raise TableReadError(f"not a readable XLSX workbook ({e.__class__.__name__})") from None
    try:
        names = list(wb.sheetnames)
        if len(names) > limits.max_sheets:
            raise ExtentError(f"the workbook has {len(names)} sheets, more than the {limits.max_sheets} it may hold")
        chosen = names if all_sheets else [sheet if sheet in names else names[0]]
        return Cells([(n, _sheet_cells(wb[n], n, limits)) for n in chosen], names, True)
    finally:
        wb.close()


def _blank_row(r: Sequence[Any]) -> bool:
    return all(c is None or (isinstance(c, str) and c.strip() == "") for c in r)


def _strip_row(r: Sequence[Any]) -> list[Any]:
    r = list(r)
    while r and (r[-1] is None or (isinstance(r[-1], str) and r[-1].strip() == "")):
        r.pop()
    return r


# ---- grids with per-cell errors (the dashboard's uploads and pastes) ---------------------------------
#
# Rules (docs/frontend.md; mirrored in the browser by frontend/js/tablegrid.js, so that a paste and an
# upload of the same cells give the same grid):
#
# * leading and trailing empty rows and columns are dropped;
# * a header row (column) is dropped if the table has one row (column) more than expected, or if
#   all its cells are labels (not even number-like: ``0-3``, ``T (s)``; a bad number such as ``-1``
#   or ``0,5`` counts as data) -- the corner cell may be blank; a header column needs a header row or
#   two rows or more;
# * an empty cell, ``-`` or a dash means 0 (no occurrence, as spreadsheets and printed tables write
#   it); a trailing ``%`` is ignored; full-width digits are accepted (NFKC);
# * anything else that is not a finite number >= 0 is an error of that cell (``not a number``,
#   ``negative``, ``decimal comma``...), and the grid has ``null`` there.

@dataclass
class CellError:
    row: int | None  # 0-based in the data grid (after headers are dropped); None: the whole table
    col: int | None
    text: str
    problem: str

    @property
    def code(self) -> str:
        """A stable key of the problem (for translations): nan, not_finite, negative, decimal_comma, shape."""
        for key, code in (("wrong size", "shape"), ("decimal comma", "decimal_comma"), ("negative", "negative"),
                          ("finite", "not_finite")):
            if self.problem.startswith(key) or key in self.problem:
                return code
        return "nan"

    def as_dict(self) -> dict[str, Any]:
        return {"row": self.row, "col": self.col, "text": self.text, "problem": self.problem, "code": self.code}


@dataclass
class ParsedTable:
    values: list[list[float | None]]
    errors: list[CellError] = field(default_factory=list)
    header_row: list[str] | None = None
    header_col: list[str] | None = None
    sheet: str | None = None
    sheets: list[str] = field(default_factory=list)
    #: Totals dropped: ``row``/``col`` the label of a dropped total row/column ("" recognised by its
    #: sums, None: none) and ``mismatches`` {row: [{index (column), given, sum}], col: [...]}.
    totals: dict[str, Any] | None = None
    #: Labelled totals that do not match the data (the data are kept).
    warnings: list[str] = field(default_factory=list)

    @property
    def ok(self) -> bool:
        return not self.errors

    @property
    def shape(self) -> tuple[int, int]:
        return len(self.values), (len(self.values[0]) if self.values else 0)

    def as_dict(self) -> dict[str, Any]:
        rows, cols = self.shape
        return {
            "ok": self.ok, "rows": rows, "cols": cols, "values": self.values,
            "errors": [e.as_dict() for e in self.errors],
            "header_row": self.header_row, "header_col": self.header_col,
            "sheet": self.sheet, "sheets": self.sheets, "totals": self.totals, "warnings": self.warnings,
        }


def parse_cell(raw: Any) -> tuple[float | None, str | None]:
    """One cell -> (value, None) or (None, problem)."""
    if raw is None:
        return 0.0, None
    if isinstance(raw, bool):
        return None, "not a number"
    if isinstance(raw, (int, float)):
        v = float(raw)
        if not math.isfinite(v):
            return None, "not a finite number"
        if v < 0:
            return None, "negative: a share of time must be >= 0"
        return v, None
    text = unicodedata.normalize("NFKC", str(raw)).strip()
    if text == "" or text in DASHES:
        return 0.0, None
    if text.endswith("%"):
        text = text[:-1].strip()
    try:
        v = float(text)
    except ValueError:
        if text.count(",") == 1 and text.replace(",", "", 1).replace(".", "", 1).lstrip("-").isdigit():
            return None, "decimal comma: write the number with a dot (0.25)"
        return None, "not a number"
    if not math.isfinite(v):
        return None, "not a finite number"
    if v < 0:
        return None, "negative: a share of time must be >= 0"
    return v, None


_NUMERIC = re.compile(r"^[+-]?(\d+[.,]?\d*|[.,]\d+)([eE][+-]?\d+)?\s*%?$")


def _is_label(raw: Any) -> bool:
    """A header-like cell: not blank and not even number-like (a bad number such as -1 or 0,5 is data)."""
    if raw is None or isinstance(raw, (int, float)):
        return False
    text = unicodedata.normalize("NFKC", str(raw)).strip()
    return text != "" and text not in DASHES and not _NUMERIC.match(text) and text.lower() not in ("nan", "inf", "-inf")


def _blank(raw: Any) -> bool:
    return raw is None or (isinstance(raw, str) and unicodedata.normalize("NFKC", raw).strip() == "")


def _trim(cells: list[list[Any]]) -> list[list[Any]]:
    width = max((len(r) for r in cells), default=0)
    grid = [list(r) + [None] * (width - len(r)) for r in cells]
    while grid and all(_blank(c) for c in grid[-1]):
        grid.pop()
    while grid and all(_blank(c) for c in grid[0]):
        grid.pop(0)
    if not grid:
        return []
    used = [j for j in range(width) if any(not _blank(r[j]) for r in grid)]
    lo, hi = used[0], used[-1] + 1
    return [r[lo:hi] for r in grid]


#: A label that names a totals row or column (Excel's "Total"/"Sum", "合計", "計" ...): the rule of
#: the dashboard's paste (frontend/js/tablegrid.js, TOTAL_LABEL), so an upload reads as a paste.
TOTAL_LABEL = re.compile(r"^(grand\s*)?(total|totals|sum|合計|総計|小計|計)(\s*\(%\)|\s*%|\s*\[%\])?$", re.IGNORECASE)


def is_total_label(raw: Any) -> bool:
    """Does a cell name a totals row or column (after NFKC, trimmed, spaces collapsed)?"""
    if raw is None or isinstance(raw, (int, float)):
        return False
    return bool(TOTAL_LABEL.match(re.sub(r"\s+", " ", unicodedata.normalize("NFKC", str(raw)).strip())))


def _value(raw: Any) -> float | None:
    v, problem = parse_cell(raw)
    return None if problem else v


def sum_tolerance(n: int, total: float) -> float:
    """How far a copied sum of n cells may be off: each copied cell may be rounded to the shown
    decimals (0.005 each), plus a relative 1e-6 (the dashboard's rule)."""
    return 0.005 * (n + 1) + 1e-6 * abs(total)


def _last_row_is_sums(grid: list[list[Any]]) -> bool:
    """Is the last row the column sums of the rows above (at least two of them, some sum not 0)?"""
    if len(grid) < 3:
        return False
    last, body = grid[-1], grid[:-1]
    anything = False
    for j, c in enumerate(last):
        given = _value(c)
        vals = [_value(r[j]) for r in body]
        if given is None or any(v is None for v in vals):
            return False
        total = sum(vals)  # type: ignore[arg-type]
        if abs(given - total) > sum_tolerance(len(vals), total):
            return False
        anything = anything or total != 0
    return anything


def _transpose(grid: list[list[Any]]) -> list[list[Any]]:
    return [list(c) for c in zip(*grid)] if grid else []


def _total_mismatches(totals: Sequence[Any], lines: list[list[Any]]) -> list[dict[str, float]]:
    """Where a totals line differs from the sums of the data: [{index, given, sum}] (along the line)."""
    out = []
    for k, c in enumerate(totals):
        given = _value(c)
        vals = [_value(r[k]) for r in lines]
        if given is None or any(v is None for v in vals):
            continue
        total = sum(vals)  # type: ignore[arg-type]
        if abs(given - total) > sum_tolerance(len(vals), total):
            out.append({"index": k, "given": given, "sum": total})
    return out


def _header_row(grid: list[list[Any]], rows: int | None) -> bool:
    if len(grid) < 2:
        return False
    if rows is not None and len(grid) == rows + 1 and not _last_row_is_sums(grid):
        return True
    first, rest = grid[0][0], [c for c in grid[0][1:] if not _blank(c)]
    return bool(rest) and (_blank(first) or _is_label(first)) and all(_is_label(c) for c in rest)


def _header_col(grid: list[list[Any]], cols: int | None, after_header_row: bool) -> bool:
    if not grid or len(grid[0]) < 2:
        return False
    if cols is not None and len(grid[0]) == cols + 1 and not _last_row_is_sums(_transpose(grid)):
        return True
    return (after_header_row or len(grid) >= 2) and all(_is_label(r[0]) for r in grid)


def grid_from_cells(cells: list[list[Any]], rows: int | None = None, cols: int | None = None) -> ParsedTable:
    """Raw cells (strings, numbers, None) -> a ParsedTable; ``rows``/``cols``: the expected shape.

    Totals are recognised and dropped as the dashboard's paste does (frontend/js/tablegrid.js,
    ``gridFromCells``): (1) labelled -- a last row whose first cell, a last column whose first
    cell names a total (:data:`TOTAL_LABEL`); (2) unlabelled -- one row (column) more than
    expected that holds the sums of the others.  Labelled totals are checked against the data:
    a mismatch is a warning (``totals.mismatches``, ``warnings``), the data are kept.
    """
    grid = _trim(cells)
    if not grid:
        raise TableReadError("the table is empty")
    totals: dict[str, Any] = {"row": None, "col": None, "mismatches": {"row": [], "col": []}}
    tot_row: list[Any] | None = None
    tot_col: list[Any] | None = None
    # 1. labelled totals
    if len(grid) >= 2 and is_total_label(grid[-1][0]):
        tot_row = grid.pop()
        totals["row"] = str(tot_row[0]).strip()
    if len(grid[0]) >= 2 and is_total_label(grid[0][-1]):
        totals["col"] = str(grid[0][-1]).strip()
        tot_col = [r[-1] for r in grid]
        grid = [r[:-1] for r in grid]
        if tot_row is not None:
            tot_row = tot_row[:-1]
    header_row = header_col = None
    if _header_row(grid, rows):
        header_row = ["" if c is None else str(c) for c in grid[0]]
        grid = grid[1:]
        if tot_col is not None:
            tot_col = tot_col[1:]
    if _header_col(grid, cols, header_row is not None):
        header_col = ["" if r[0] is None else str(r[0]) for r in grid]
        grid = [r[1:] for r in grid]
        if header_row is not None:
            header_row = header_row[1:]
        if tot_row is not None:
            tot_row = tot_row[1:]
    # 2. unlabelled totals, recognised by shape and sums
    if tot_row is None and rows is not None and len(grid) == rows + 1 and _last_row_is_sums(grid):
        tot_row = grid.pop()
        totals["row"] = ""
        if header_col is not None:
            header_col = header_col[:-1]
        if tot_col is not None:
            tot_col = tot_col[:-1]
    if tot_col is None and cols is not None and grid and len(grid[0]) == cols + 1 and _last_row_is_sums(_transpose(grid)):
        tot_col = [r[-1] for r in grid]
        grid = [r[:-1] for r in grid]
        totals["col"] = ""
        if header_row is not None:
            header_row = header_row[:-1]
        if tot_row is not None:
            tot_row = tot_row[:-1]
    if not grid or not grid[0]:
        raise TableReadError("the table holds only totals and headers")
    # 3. labelled totals are checked against the data
    warnings: list[str] = []
    if tot_row is not None and totals["row"]:
        totals["mismatches"]["row"] = _total_mismatches(tot_row[:len(grid[0])], grid)
    if tot_col is not None and totals["col"]:
        totals["mismatches"]["col"] = _total_mismatches(tot_col[:len(grid)], _transpose(grid))
    for axis, what in (("row", "column"), ("col", "row")):
        for m in totals["mismatches"][axis]:
            warnings.append(f"the {totals[axis]!r} {'row' if axis == 'row' else 'column'} says "
                            f"{fmt_number(m['given'])} for {what} {m['index'] + 1}, its cells sum to {fmt_number(m['sum'])}")
    values: list[list[float | None]] = []
    errors: list[CellError] = []
    for i, r in enumerate(grid):
        out = []
        for j, c in enumerate(r):
            v, problem = parse_cell(c)
            if problem:
                errors.append(CellError(i, j, "" if c is None else str(c), problem))
            out.append(v)
        values.append(out)
    table = ParsedTable(values=values, errors=errors, header_row=header_row, header_col=header_col,
                        totals=totals, warnings=warnings)
    n, m = table.shape
    if (rows is not None and n != rows) or (cols is not None and m != cols):
        want = f"{rows if rows is not None else n} rows x {cols if cols is not None else m} columns"
        errors.insert(0, CellError(None, None, "", f"wrong size: expected {want}, got {n} x {m}"))
    return table


def parse_table(data: bytes, filename: str | None = None, *, rows: int | None = None, cols: int | None = None,
                sheet: str | None = None, limits: ReadLimits | None = None) -> ParsedTable:
    """File bytes (CSV, TSV, TXT or XLSX) -> a ParsedTable; ``rows``/``cols``: the expected shape.

    ``limits`` default: around the expected shape (one header row and column more), else
    :data:`DEFAULT_LIMITS`.
    """
    if limits is None:
        limits = ReadLimits.around(rows + 1, cols + 1) if rows is not None and cols is not None else DEFAULT_LIMITS
    cells = read_cells(data, filename, limits=limits, sheet=sheet)
    name, grid = cells.sheets[0]
    table = grid_from_cells(grid, rows, cols)
    if cells.is_xlsx:
        table.sheet, table.sheets = name, cells.sheet_names
    return table


# ---- writing --------------------------------------------------------------------------------------


def _csv_cell(c: Any) -> Any:
    if c is None:
        return ""
    if isinstance(c, (int, float)) and not isinstance(c, bool):
        return fmt_number(c)
    return neutralise(str(c))


def rows_to_csv(rows: Iterable[Sequence[Any]]) -> bytes:
    """Rows of cells -> UTF-8 CSV (numbers by :func:`fmt_number`, None as an empty cell, text
    neutralised against formula injection)."""
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\r\n")
    for r in rows:
        w.writerow([_csv_cell(c) for c in r])
    return buf.getvalue().encode("utf-8")


_BAD_SHEET = re.compile(r"[\[\]:*?/\\]")
#: Characters XML 1.0 cannot hold (a name may carry them; the file must stay readable).
_NOT_XML = re.compile("[\x00-\x08\x0b\x0c\x0e-\x1f\ufffe\uffff\ud800-\udfff]")


def _xml_text(s: str) -> str:
    return escape(_NOT_XML.sub("\ufffd", s))


def _sheet_names(names: Sequence[str]) -> list[str]:
    """Excel's rules: at most 31 characters, none of ``[]:*?/`` or a backslash, unique (case-insensitively)."""
    out: list[str] = []
    for n in names:
        base = _NOT_XML.sub("_", _BAD_SHEET.sub("_", n)).strip("'")[:31] or "sheet"
        name, k = base, 2
        while name.lower() in (x.lower() for x in out):
            name = f"{base[:31 - len(str(k)) - 1]}~{k}"
            k += 1
        out.append(name)
    return out


def _xlsx_cell(ref: str, c: Any) -> str:
    if isinstance(c, bool):
        return f'<c r="{ref}" t="b"><v>{int(c)}</v></c>'
    if isinstance(c, (int, float)):
        v = float(c)
        if math.isfinite(v):
            return f'<c r="{ref}"><v>{fmt_number(v)}</v></c>'  # repr: the double exactly
        c = fmt_number(v)
    text = str(c).strip()
    # a text that a spreadsheet could take for a formula: a string cell with Excel's quote prefix
    # (style 1), which keeps it text even when the cell is edited
    style = ' s="1"' if neutralise(text) != text else ""
    return f'<c r="{ref}" t="inlineStr"{style}><is><t xml:space="preserve">{_xml_text(text)}</t></is></c>'


def _sheet_xml(rows: Sequence[Sequence[Any]]) -> str:
    out, width = [], 1
    for i, r in enumerate(rows, start=1):
        cells = "".join(_xlsx_cell(f"{get_column_letter(j)}{i}", c) for j, c in enumerate(r, start=1) if c is not None)
        width = max(width, len(r))
        out.append(f'<row r="{i}">{cells}</row>')
    dim = f"A1:{get_column_letter(width)}{max(len(rows), 1)}"
    return (f'<?xml version="1.0" encoding="UTF-8" standalone="yes"?>\n<worksheet xmlns="{_NS_MAIN}">'
            f'<dimension ref="{dim}"/><sheetData>{"".join(out)}</sheetData></worksheet>')


_NS_MAIN = "http://schemas.openxmlformats.org/spreadsheetml/2006/main"
_NS_REL = "http://schemas.openxmlformats.org/officeDocument/2006/relationships"
_NS_PKG_REL = "http://schemas.openxmlformats.org/package/2006/relationships"
_STYLES = (f'<?xml version="1.0" encoding="UTF-8" standalone="yes"?>\n<styleSheet xmlns="{_NS_MAIN}">'
           '<fonts count="1"><font><sz val="11"/><name val="Calibri"/></font></fonts>'
           '<fills count="2"><fill><patternFill patternType="none"/></fill><fill><patternFill patternType="gray125"/></fill></fills>'
           '<borders count="1"><border><left/><right/><top/><bottom/><diagonal/></border></borders>'
           '<cellStyleXfs count="1"><xf numFmtId="0" fontId="0" fillId="0" borderId="0"/></cellStyleXfs>'
           '<cellXfs count="2"><xf numFmtId="0" fontId="0" fillId="0" borderId="0" xfId="0"/>'
           '<xf numFmtId="0" fontId="0" fillId="0" borderId="0" xfId="0" quotePrefix="1"/></cellXfs>'
           '<cellStyles count="1"><cellStyle name="Normal" xfId="0" builtinId="0"/></cellStyles></styleSheet>')


def sheets_to_xlsx(sheets: Sequence[tuple[str, Sequence[Sequence[Any]]]]) -> bytes:
    """[(sheet name, rows)] -> an XLSX workbook (numbers as numbers, exactly; None as an empty cell;
    text as string cells, quote-prefixed where it could be taken for a formula).

    Written here rather than by openpyxl, which stores doubles with 16 significant digits and so
    changes the last bit of some (1/7, 0.1 + 0.2): exchange files must read back exactly.
    """
    names = _sheet_names([n for n, _ in sheets])
    n = len(names)
    ctypes = "".join(f'<Override PartName="/xl/worksheets/sheet{k}.xml" ContentType="application/'
                     f'vnd.openxmlformats-officedocument.spreadsheetml.worksheet+xml"/>' for k in range(1, n + 1))
    parts = {
        "[Content_Types].xml": (
            '<?xml version="1.0" encoding="UTF-8" standalone="yes"?>\n'
            '<Types xmlns="http://schemas.openxmlformats.org/package/2006/content-types">'
            '<Default Extension="rels" ContentType="application/vnd.openxmlformats-package.relationships+xml"/>'
            '<Default Extension="xml" ContentType="application/xml"/>'
            '<Override PartName="/xl/workbook.xml" ContentType="application/'
            'vnd.openxmlformats-officedocument.spreadsheetml.sheet.main+xml"/>'
            '<Override PartName="/xl/styles.xml" ContentType="application/'
            f'vnd.openxmlformats-officedocument.spreadsheetml.styles+xml"/>{ctypes}</Types>'),
        "_rels/.rels": (
            f'<?xml version="1.0" encoding="UTF-8" standalone="yes"?>\n<Relationships xmlns="{_NS_PKG_REL}">'
            f'<Relationship Id="rId1" Type="{_NS_REL}/officeDocument" Target="xl/workbook.xml"/></Relationships>'),
        "xl/workbook.xml": (
            f'<?xml version="1.0" encoding="UTF-8" standalone="yes"?>\n<workbook xmlns="{_NS_MAIN}" '
            f'xmlns:r="{_NS_REL}"><sheets>'
            + "".join(f'<sheet name={quoteattr(_xml_text(nm))} sheetId="{k}" r:id="rId{k}"/>'
                      for k, nm in enumerate(names, start=1))
            + "</sheets></workbook>"),
        "xl/_rels/workbook.xml.rels": (
            f'<?xml version="1.0" encoding="UTF-8" standalone="yes"?>\n<Relationships xmlns="{_NS_PKG_REL}">'
            + "".join(f'<Relationship Id="rId{k}" Type="{_NS_REL}/worksheet" Target="worksheets/sheet{k}.xml"/>'
                      for k in range(1, n + 1))
            + f'<Relationship Id="rId{n + 1}" Type="{_NS_REL}/styles" Target="styles.xml"/></Relationships>'),
        "xl/styles.xml": _STYLES,
    }
    for k, (_, rows) in enumerate(sheets, start=1):
        parts[f"xl/worksheets/sheet{k}.xml"] = _sheet_xml(rows)
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w", zipfile.ZIP_DEFLATED) as z:
        for name, text in parts.items():
            z.writestr(name, text.encode("utf-8"))
    return buf.getvalue()


# ---- allowable-height tables -------------------------------------------------------------------


@dataclass
class TableData:
    """An allowable-height table as exchanged: ``heights_m[angle][period]`` [m], None = not computed."""

    periods_s: list[float]
    angles_deg: list[float]
    heights_m: list[list[float | None]]
    name: str = ""
    source: str = ""
    case_type: str | None = None
    size: float | None = None
    standard_limit_m: float | None = None
    meta: dict[str, str] = field(default_factory=dict)


_TABLE_META = ("name", "source", "case_type", "size", "standard_limit_m")


def table_rows(t: TableData) -> list[list[Any]]:
    """The table's rows: ``format``, key-value lines, a blank line, then the grid."""
    rows: list[list[Any]] = [["format", FORMAT_TAG_TABLE]]
    for k in _TABLE_META:
        v = getattr(t, k)
        if v is not None and v != "":
            rows.append([k, v])
    for k, v in t.meta.items():
        if k not in _TABLE_META and k != "format":
            rows.append([k, v])
    rows.append([])
    rows.append([GRID_CORNER, *t.periods_s])
    for a, row in zip(t.angles_deg, t.heights_m):
        rows.append([a, *row])
    return rows


def table_to_csv(t: TableData) -> bytes:
    return rows_to_csv(table_rows(t))


def table_to_xlsx(t: TableData) -> bytes:
    return sheets_to_xlsx([("allowable_heights", table_rows(t))])


def read_table(data: bytes, filename: str | None = None, *, limits: ReadLimits = DEFAULT_LIMITS) -> TableData:
    """A CSV or XLSX written by :func:`table_to_csv` / :func:`table_to_xlsx` (or by hand in that
    layout: optional key-value lines, then a grid whose corner cell starts with ``angle``,
    periods [s] across, angles [deg] down, heights [m]; an empty cell or a dash = not computed)."""
    rows = read_cells(data, filename, limits=limits).sheets[0][1]
    meta: dict[str, str] = {}
    start = None
    for i, r in enumerate(rows):
        r = _strip_row(r)
        if not r:
            continue
        head = _text(r[0])
        if head.lower().startswith("angle"):
            start = i
            break
        if len(r) >= 2:
            meta[head] = _text(r[1])
    if start is None:
        raise ExchangeError(f"no grid found: a row whose first cell is {GRID_CORNER!r} (periods [s] across) is required")
    header = _strip_row(rows[start])
    line = start + 1
    periods = [_num(c, f"row {line}, column {j + 2} (period)") for j, c in enumerate(header[1:])]
    if not periods:
        raise ExchangeError(f"row {line}: no periods after {GRID_CORNER!r}")
    angles: list[float] = []
    heights: list[list[float | None]] = []
    for i in range(start + 1, len(rows)):
        r = _strip_row(rows[i])
        if not r:
            break
        line = i + 1
        angles.append(_num(r[0], f"row {line}, column 1 (angle)"))  # type: ignore[arg-type]
        cells = list(r[1:]) + [None] * (len(periods) - len(r) + 1)
        if len(cells) > len(periods):
            raise ExchangeError(f"row {line}: {len(r) - 1} values, but {len(periods)} periods")
        out: list[float | None] = []
        for j, c in enumerate(cells):
            if c is None or (isinstance(c, str) and (c.strip() == "" or unicodedata.normalize("NFKC", c).strip() in ("-", "----"))):
                out.append(None)
            else:
                v = _num(c, f"row {line}, column {j + 2} (height)")
                if v is not None and v < 0:
                    raise ExchangeError(f"row {line}, column {j + 2}: a height must be >= 0 (got {fmt_number(v)})")
                out.append(v)
        heights.append(out)
    if not angles:
        raise ExchangeError("the grid has no rows (one row per angle is required)")
    size = _num(meta["size"], "size") if meta.get("size") else None
    limit = _num(meta["standard_limit_m"], "standard_limit_m") if meta.get("standard_limit_m") else None
    return TableData(
        periods_s=[float(p) for p in periods],  # type: ignore[arg-type]
        angles_deg=angles, heights_m=heights, name=meta.get("name", ""), source=meta.get("source", ""),
        case_type=meta.get("case_type") or None, size=size, standard_limit_m=limit,
        meta={k: v for k, v in meta.items() if k not in _TABLE_META and k != "format"},
    )


# ---- joint wave distributions --------------------------------------------------------------------


@dataclass
class ClimateData:
    """``joint_distribution_percent[direction][height bin][period bin]`` [% of all time]."""

    directions: list[str]
    height_bins_m: list[tuple[float, float | None]]
    period_bins_s: list[tuple[float, float]]
    joint_distribution_percent: dict[str, list[list[float]]]
    #: What the reader did besides reading (totals dropped, per-direction tables converted).
    notes: list[str] = field(default_factory=list, compare=False)
    #: Totals that do not match the data (the data are kept).
    warnings: list[str] = field(default_factory=list, compare=False)

    def as_wave_climate(self) -> dict[str, Any]:
        """The study format's ``wave_climate`` (to validate with ``WaveClimateSpec``)."""
        return {
            "directions": list(self.directions),
            "height_bins_m": [list(b) for b in self.height_bins_m],
            "period_bins_s": [list(b) for b in self.period_bins_s],
            "joint_distribution_percent": {d: [list(r) for r in self.joint_distribution_percent[d]] for d in self.directions},
        }

    @classmethod
    def from_wave_climate(cls, wc: dict[str, Any]) -> ClimateData:
        return cls(
            directions=list(wc["directions"]),
            height_bins_m=[(float(lo), None if hi is None else float(hi)) for lo, hi in wc["height_bins_m"]],
            period_bins_s=[(float(lo), float(hi)) for lo, hi in wc["period_bins_s"]],
            joint_distribution_percent={d: [[float(x) for x in r] for r in wc["joint_distribution_percent"][d]]
                                        for d in wc["directions"]},
        )


def _climate_header(c: ClimateData, with_direction: bool) -> list[Any]:
    head = list(CLIMATE_HEAD if with_direction else CLIMATE_HEAD[1:])
    return head + [bin_label(lo, hi) for lo, hi in c.period_bins_s]


def climate_to_csv(c: ClimateData) -> bytes:
    """One table: ``direction, height_from_m, height_to_m, <period bin 'lo-hi'> ...`` [% of all time]."""
    rows: list[list[Any]] = [_climate_header(c, True)]
    for d in c.directions:
        for (lo, hi), row in zip(c.height_bins_m, c.joint_distribution_percent[d]):
            rows.append([d, lo, hi, *row])
    return rows_to_csv(rows)


def climate_to_xlsx(c: ClimateData) -> bytes:
    """One sheet per direction (named like it, in order): ``height_from_m, height_to_m, <period bins>``."""
    sheets = []
    for d in c.directions:
        rows: list[list[Any]] = [_climate_header(c, False)]
        for (lo, hi), row in zip(c.height_bins_m, c.joint_distribution_percent[d]):
            rows.append([lo, hi, *row])
        sheets.append((d, rows))
    return sheets_to_xlsx(sheets)


#: A column of a direction's share of all time [%], for per-direction tables that each sum to 100 %.
SHARE_COLUMNS = ("direction_share_percent", "share_percent")
#: The XLSX sheet that gives the direction shares (columns ``direction``, ``share_percent``).
SHARE_SHEET = "direction_shares"
#: How far a per-direction table may total from 100 % and still be read as one [pp] (the study's
#: default ``total_tolerance_percent``).
PER_DIRECTION_TOLERANCE_PP = 1.0


@dataclass
class _Block:
    """One climate sheet (or the CSV) read: its period bins and rows, what it said about totals."""

    periods: list[tuple[float, float]]
    rows: list[tuple[str | None, float, float | None, list[float]]]
    shares: dict[str | None, float] = field(default_factory=dict)  # direction (None: the sheet's) -> [%]
    notes: list[str] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)


def _climate_block(rows: list[list[Any]], with_direction: bool, sheet: str | None) -> _Block:
    """One climate table.  Besides the bins and values it recognises, as the dashboard's paste does,
    Total rows (a row whose direction or height cell names a total, :data:`TOTAL_LABEL`) and a Total
    column (a header cell naming one), checks them against the data (a mismatch is a warning) and
    drops them; and a direction-share column (:data:`SHARE_COLUMNS`)."""
    at = f"sheet {sheet!r}, " if sheet else ""
    body = [(i, _strip_row(r)) for i, r in enumerate(rows)]
    body = [(i, r) for i, r in body if r]
    if not body:
        raise ExchangeError(f"{at}the table is empty")
    hi0, header = body[0]
    fixed = 3 if with_direction else 2
    names = [_text(x).lower() for x in header[:fixed]]
    want = list(CLIMATE_HEAD if with_direction else CLIMATE_HEAD[1:])
    if names != want:
        raise ExchangeError(f"{at}row {hi0 + 1}: the header must start with {', '.join(want)} (got {', '.join(names)})")
    blk = _Block(periods=[], rows=[])
    period_cols: list[int] = []
    total_col = share_col = None
    for j, x in enumerate(header[fixed:], start=fixed):
        if is_total_label(x):
            total_col = j
        elif _text(x).lower() in SHARE_COLUMNS:
            share_col = j
        else:
            blk.periods.append(parse_bin_label(x, f"{at}row {hi0 + 1}, column {j + 1}"))
            period_cols.append(j)
    if not blk.periods:
        raise ExchangeError(f"{at}row {hi0 + 1}: no period bins after {want[-1]}")
    width = len(header)
    totals: list[tuple[int, str | None, list[Any]]] = []  # (line, direction or None: all, cells)
    row_totals: list[tuple[int, Any, list[float]]] = []
    for i, r in body[1:]:
        line = i + 1
        r = list(r) + [None] * (width - len(r))
        if len(r) > width:
            raise ExchangeError(f"{at}row {line}: {len(r) - fixed} values, but {len(blk.periods)} period bins")
        d = _text(r[0]) if with_direction else None
        if with_direction and is_total_label(r[0]) or is_total_label(r[fixed - 2]):
            totals.append((line, None if d is None or is_total_label(r[0]) else d, r))
            continue
        if with_direction and not d:
            raise ExchangeError(f"{at}row {line}: the direction is empty")
        lo = _num(r[fixed - 2], f"{at}row {line}, {want[-2]}")
        hi = _num(r[fixed - 1], f"{at}row {line}, {want[-1]}", allow_empty=True)
        vals = []
        for j in period_cols:
            v, problem = parse_cell(r[j])
            if problem:
                raise ExchangeError(f"{at}row {line}, column {j + 1} ({bin_label(*blk.periods[len(vals)])} s): "
                                    f"{_text(r[j])!r}: {problem}")
            vals.append(v)
        if share_col is not None and not _blank(r[share_col]):
            share = _num(r[share_col], f"{at}row {line}, {_text(header[share_col])}")
            if share is not None:
                if d in blk.shares and abs(blk.shares[d] - share) > 1e-9:
                    raise ExchangeError(f"{at}row {line}: direction {d or sheet!r} has two shares, "
                                        f"{fmt_number(blk.shares[d])} and {fmt_number(share)} %")
                blk.shares[d] = share
        if total_col is not None:
            row_totals.append((line, r[total_col], vals))
        blk.rows.append((d, lo, hi, vals))  # type: ignore[arg-type]
    # the totals, checked against the data (the data are kept)
    if total_col is not None:
        blk.notes.append(f"{at}column {total_col + 1} ({_text(header[total_col])!r}): row totals, left out")
        for line, given_raw, vals in row_totals:
            given = _value(given_raw)
            if given is not None and abs(given - sum(vals)) > sum_tolerance(len(vals), sum(vals)):
                blk.warnings.append(f"{at}row {line}: the total says {fmt_number(given)}, its cells sum to "
                                    f"{fmt_number(sum(vals))}")
    for line, d, r in totals:
        mine = [v for dd, _, _, v in blk.rows if d is None or dd == d]
        blk.notes.append(f"{at}row {line}: a total row{f' of {d}' if d else ''}, left out")
        for k, j in enumerate(period_cols):
            given = _value(r[j])
            s = sum(v[k] for v in mine)
            if given is not None and abs(given - s) > sum_tolerance(len(mine), s):
                blk.warnings.append(f"{at}row {line}, column {j + 1} ({bin_label(*blk.periods[k])} s): the total says "
                                    f"{fmt_number(given)}, the cells above sum to {fmt_number(s)}")
    return blk


def _shares_sheet(rows: list[list[Any]]) -> dict[str, float]:
    """The :data:`SHARE_SHEET`: ``direction, share_percent`` rows -> {direction: share [%]}."""
    body = [(i, _strip_row(r)) for i, r in enumerate(rows) if not _blank_row(r)]
    if not body or [_text(x).lower() for x in body[0][1][:2]] not in (["direction", c] for c in SHARE_COLUMNS):
        raise ExchangeError(f"sheet {SHARE_SHEET!r}: the header must be direction, share_percent")
    out: dict[str, float] = {}
    for i, r in body[1:]:
        d = _text(r[0])
        if not d or is_total_label(d):
            continue
        v = _num(r[1] if len(r) > 1 else None, f"sheet {SHARE_SHEET!r}, row {i + 1}, share_percent")
        out[d] = v  # type: ignore[assignment]
    return out


def _per_direction(joint: dict[str, list[list[float]]], shares: dict[str, float], notes: list[str],
                   tol_pp: float = PER_DIRECTION_TOLERANCE_PP) -> dict[str, list[list[float]]]:
    """Per-direction tables that each sum to 100 % and the directions' shares [%] -> the joint
    distribution in % of all time (each table times its share / 100)."""
    missing = [d for d in joint if d not in shares]
    if missing:
        raise ExchangeError(f"direction shares are given, but not for {', '.join(missing)}")
    unknown = [d for d in shares if d not in joint]
    if unknown:
        raise ExchangeError(f"a direction share is given for {', '.join(unknown)}, which has no table")
    total = sum(shares.values())
    if abs(total - 100.0) > tol_pp:
        raise ExchangeError(f"the direction shares total {fmt_number(round(total, 6))} %, not 100 % (± {tol_pp:g})")
    out = {}
    for d, rows in joint.items():
        s = sum(sum(r) for r in rows)
        if abs(s - 100.0) > tol_pp:
            raise ExchangeError(f"direction {d!r}: with direction shares each table must sum to 100 % of its "
                                f"direction, this one sums to {fmt_number(round(s, 6))} %")
        f = shares[d] / 100.0
        out[d] = [[v * f for v in r] for r in rows]
    notes.append("per-direction tables (each 100 %) converted to % of all time with the direction shares "
                 + ", ".join(f"{d} {fmt_number(shares[d])} %" for d in joint))
    return out


def read_climate(data: bytes, filename: str | None = None, *, limits: ReadLimits = DEFAULT_LIMITS,
                 direction_shares_percent: dict[str, float] | None = None) -> ClimateData:
    """A CSV with a ``direction`` column, or an XLSX with one sheet per direction (as written by
    :func:`climate_to_csv` / :func:`climate_to_xlsx`) -> the joint distribution.

    Every direction must have the same height bins (in the same order); the directions keep
    the order of their first row (CSV) or of the sheets (XLSX).

    Tables as planners keep them are accepted too: Total rows and a Total column are recognised,
    checked against the data (``warnings`` on a mismatch) and left out; and per-direction tables
    that each sum to 100 % of their direction are converted to % of all time with the direction
    shares [%] -- from a :data:`SHARE_COLUMNS` column, an XLSX sheet :data:`SHARE_SHEET`
    (``direction, share_percent``) or ``direction_shares_percent``.  Several directions that
    each sum to 100 % without shares are refused (they would total n x 100 %)."""
    cells = read_cells(data, filename, limits=limits, all_sheets=True)
    sheets, is_xlsx = cells.sheets, cells.is_xlsx
    blocks: list[tuple[str, list[tuple[float, float]], list[tuple[float, float | None, list[float]]]]] = []
    notes: list[str] = []
    warnings: list[str] = []
    shares: dict[str, float] = {}

    def first_cell(rows: list[list[Any]]) -> str:
        r = next((_strip_row(r) for r in rows if not _blank_row(r)), [])
        return _text(r[0]).lower() if r else ""

    def take(blk: _Block) -> None:
        notes.extend(blk.notes)
        warnings.extend(blk.warnings)

    data_sheets = [(n, r) for n, r in sheets if not (is_xlsx and str(n).strip().lower() == SHARE_SHEET)]
    if is_xlsx and len(data_sheets) < len(sheets):
        shares.update(_shares_sheet(next(r for n, r in sheets if str(n).strip().lower() == SHARE_SHEET)))
    if not data_sheets:
        raise ExchangeError("no directions found")
    if is_xlsx and first_cell(data_sheets[0][1]) != "direction":
        for name, rows in data_sheets:
            if all(_blank_row(r) for r in rows):
                continue
            blk = _climate_block(rows, False, name)
            take(blk)
            if None in blk.shares:
                shares.setdefault(str(name), blk.shares[None])
            blocks.append((str(name), blk.periods, [(lo, hi, v) for _, lo, hi, v in blk.rows]))
    else:
        blk = _climate_block(data_sheets[0][1], True, data_sheets[0][0])
        take(blk)
        for d, v in blk.shares.items():
            shares.setdefault(str(d), v)
        order: list[str] = []
        per: dict[str, list[tuple[float, float | None, list[float]]]] = {}
        for d, lo, hi, v in blk.rows:
            if d not in per:
                order.append(d)  # type: ignore[arg-type]
                per[d] = []  # type: ignore[index]
            per[d].append((lo, hi, v))  # type: ignore[index]
        blocks = [(d, blk.periods, per[d]) for d in order]
    if not blocks:
        raise ExchangeError("no directions found")
    if direction_shares_percent:
        shares.update({str(k): float(v) for k, v in direction_shares_percent.items()})
    periods0 = blocks[0][1]
    hbins0 = [(lo, hi) for lo, hi, _ in blocks[0][2]]
    joint: dict[str, list[list[float]]] = {}
    for d, periods, rows in blocks:
        if periods != periods0:
            raise ExchangeError(f"direction {d!r}: its period bins differ from those of {blocks[0][0]!r}")
        hb = [(lo, hi) for lo, hi, _ in rows]
        if hb != hbins0:
            raise ExchangeError(f"direction {d!r}: its height bins differ from those of {blocks[0][0]!r}")
        if d in joint:
            raise ExchangeError(f"direction {d!r} appears twice")
        joint[d] = [v for _, _, v in rows]
    if not hbins0:
        raise ExchangeError("no height bins (rows) found")
    if shares:
        joint = _per_direction(joint, shares, notes)
    elif len(joint) > 1 and all(abs(sum(map(sum, rows)) - 100.0) <= PER_DIRECTION_TOLERANCE_PP for rows in joint.values()):
        raise ExchangeError(
            f"every direction's table sums to 100 % (of its direction): give the directions' shares of all time "
            f"[%] -- a {SHARE_COLUMNS[0]} column, or an XLSX sheet {SHARE_SHEET!r} with columns direction, share_percent")
    return ClimateData(directions=[b[0] for b in blocks], height_bins_m=hbins0,  # type: ignore[arg-type]
                       period_bins_s=periods0, joint_distribution_percent=joint, notes=notes, warnings=warnings)


# ---- workability results ------------------------------------------------------------------------

RESULT_COLUMNS = ("berth", "scenario", "method", "workability_percent", "downtime_days_per_year",
                  "target_percent", "gap_to_target_pp", "meets_target")


def results_rows(result: StudyResult) -> list[list[Any]]:
    """One row per berth x scenario x method; per direction its workable share [% of all time]
    and the workability within the direction [%]."""
    dirs = list(result.directions)
    head = [*RESULT_COLUMNS]
    for d in dirs:
        head += [f"{d}.workable_percent", f"{d}.workability_within_direction_percent"]
    rows: list[list[Any]] = [head]
    for r in result.results:
        row = [getattr(r, c) if c != "meets_target" else ("true" if r.meets_target else "false") for c in RESULT_COLUMNS]
        for d in dirs:
            bd = r.by_direction.get(d)
            row += [None, None] if bd is None else [bd.workable_percent, bd.workability_within_direction_percent]
        rows.append(row)
    return rows


def allowable_rows(result: StudyResult) -> list[list[Any]]:
    """The allowable height [m] used per berth, direction and period bin (XLSX second sheet)."""
    rows: list[list[Any]] = [["berth", "direction", *[bin_label(lo, hi) for lo, hi in result.period_bins_s]]]
    for b, info in result.berths.items():
        for d, vals in info.allowable_m_by_direction.items():
            rows.append([b, d, *vals])
    return rows


def results_to_csv(result: StudyResult) -> bytes:
    return rows_to_csv(results_rows(result))


def results_to_xlsx(result: StudyResult) -> bytes:
    return sheets_to_xlsx([("workability", results_rows(result)), ("allowable_m", allowable_rows(result))])


def read_results(data: bytes, filename: str | None = None, *, limits: ReadLimits = DEFAULT_LIMITS) -> list[dict[str, Any]]:
    """The rows of a results export as dicts (numbers as floats, ``meets_target`` as bool)."""
    rows = [r for r in read_cells(data, filename, limits=limits).sheets[0][1] if not _blank_row(r)]
    if not rows:
        raise ExchangeError("the file is empty")
    head = [_text(c) for c in rows[0]]
    out = []
    for r in rows[1:]:
        rec: dict[str, Any] = {}
        for k, v in zip(head, r):
            if k in ("berth", "scenario", "method"):
                rec[k] = _text(v)
            elif k == "meets_target":
                rec[k] = _text(v).lower() == "true" or v is True
            else:
                rec[k] = _num(v, k, allow_empty=True)
        out.append(rec)
    return out
