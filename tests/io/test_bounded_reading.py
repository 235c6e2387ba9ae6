"""Reading untrusted spreadsheets is bounded (issue 13, items 1 and 10): the hostile files of the
audit are refused before their cells are materialised, with little memory; formula cells are
refused with their cell reference; the child process that reads uploads keeps its limits."""

from __future__ import annotations

import functools
import time
import tracemalloc

import pytest

from calmberth.io.exchange import (
    ExtentError,
    ReadLimits,
    TableReadError,
    parse_table,
    read_cells,
    read_climate,
    read_table,
    sheets_to_xlsx,
)
from calmberth.io.isolation import IsolationLimit, run_isolated
from hostile_files import dense, far_cell, formula, huge_dimension, zip_bomb

#: Port A's grid: 11 height bins x 13 period bins, with a header row and column.
PORT_A = ReadLimits.around(12, 14)


def _peak_mib(fn, *args, **kwargs) -> tuple[float, BaseException | None]:  # noqa: ANN001
    """Peak Python allocation while fn runs [MiB], and what it raised."""
    tracemalloc.start()
    err = None
    try:
        fn(*args, **kwargs)
    except Exception as e:  # noqa: BLE001
        err = e
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    return peak / 2**20, err


def test_limits_around_a_grid():
    lim = ReadLimits.around(12, 14, 4)
    assert (lim.max_rows, lim.max_cols, lim.max_sheets) == (62, 64, 54)  # +50, or twice for large grids
    assert ReadLimits.around(400, 10).max_rows == 800


@pytest.mark.parametrize("dimension", ["A1:A1", None], ids=["understated-dimension", "no-dimension"])
def test_a_far_away_cell_is_refused_without_materialising_the_sheet(dimension):
    """XFD10000: the audit's 5 kB file that took the server to 3.8 GB."""
    data = far_cell(dimension)
    assert len(data) < 10_000
    peak, err = _peak_mib(parse_table, data, "far.xlsx", rows=11, cols=13)
    assert isinstance(err, ExtentError) and "XFD10000" in str(err), err
    assert peak < 20, f"{peak:.1f} MiB"  # one row of 16384 cells at most, never 10000 of them
    with pytest.raises(ExtentError):  # the default limits (no expected shape) refuse it too
        parse_table(data, "far.xlsx")


def test_a_declared_whole_sheet_is_refused_before_any_cell():
    data = huge_dimension()
    peak, err = _peak_mib(parse_table, data, "dim.xlsx", limits=PORT_A)
    assert isinstance(err, ExtentError) and "A1:XFD1048576" in str(err), err
    assert peak < 10, f"{peak:.1f} MiB"


def test_a_dense_multi_megabyte_workbook_is_refused_at_the_grid_margin():
    data = dense()
    assert len(data) > 2 * 2**20  # several MB on the wire
    peak, err = _peak_mib(parse_table, data, "dense.xlsx", rows=11, cols=13)
    assert isinstance(err, ExtentError) and "expands to" in str(err), err  # its size alone gives it away
    assert peak < 20, f"{peak:.1f} MiB"
    # within the size a larger grid may need: its declared extent is checked before any cell
    peak, err = _peak_mib(read_cells, data, "dense.xlsx", limits=ReadLimits(max_rows=500, max_cols=200,
                                                                             max_uncompressed_bytes=64 << 20))
    assert isinstance(err, ExtentError) and "declares the extent A1:DP3000" in str(err), err
    assert peak < 20, f"{peak:.1f} MiB"
    # a dimension that understates it: refused at the first row beyond the margin, while streaming
    unsized = dense(rows=3000, cols=10, dimension="A1:J10")
    peak, err = _peak_mib(read_cells, unsized, "dense.xlsx", limits=PORT_A)
    assert isinstance(err, ExtentError) and "row 63" in str(err), err
    assert peak < 20, f"{peak:.1f} MiB"


def test_a_zip_bomb_is_refused_from_its_directory():
    data = zip_bomb(200)
    assert len(data) < 2**20  # < 1 MB expanding to 200 MiB
    peak, err = _peak_mib(read_climate, data, "bomb.xlsx", limits=PORT_A)
    assert isinstance(err, ExtentError) and "expands to 200 MiB" in str(err), err
    assert peak < 5, f"{peak:.1f} MiB"


def test_csv_beyond_the_grid_is_refused_while_reading():
    wide = ("0," * 100_000 + "1\n").encode()
    with pytest.raises(ExtentError, match="row 1 has 100001 cells"):
        parse_table(wide, "wide.csv", rows=11, cols=13)
    tall = b"0.1,0.2\n" * 100_000
    with pytest.raises(ExtentError, match="row 63"):
        parse_table(tall, "tall.csv", rows=11, cols=13)
    assert parse_table(tall[:8 * 11], "ok.csv", rows=11, cols=2).ok  # the grid itself is fine


def test_formula_cells_are_refused_with_their_cell_reference():
    for reader in (functools.partial(parse_table, rows=2, cols=2), read_table, read_climate):
        with pytest.raises(TableReadError, match=r"cell B2 holds a formula \(=?A1\*2\)") as e:
            reader(formula("B2", "A1*2"), "f.xlsx")
        assert "values only" in str(e.value)


def test_sheets_beyond_the_grid_are_refused():
    data = sheets_to_xlsx([(f"S{k}", [[1]]) for k in range(60)])
    with pytest.raises(ExtentError, match="60 sheets"):
        read_climate(data, "many.xlsx", limits=ReadLimits.around(12, 14, 4))  # 4 directions: at most 54 sheets


# ---- the child process that reads uploads ----------------------------------------------------------


def test_the_child_process_keeps_its_memory_bound():
    with pytest.raises(IsolationLimit) as e:
        run_isolated(bytearray, 2 * 2**30, memory_mb=512, timeout_s=30)  # 2 GiB under a 512 MiB bound
    assert e.value.kind == "memory"
    assert len(run_isolated(bytearray, 2**20, memory_mb=512, timeout_s=30)) == 2**20  # room for a small file


@pytest.mark.parametrize("memory_mb", [64, 128])
def test_an_xml_reader_refused_memory_is_a_memory_limit_not_a_parse_error(memory_mb):
    """The .xlsx readers parse XML with expat, which reports an allocation refused by the bound as
    ParseError "out of memory" (code 1), not MemoryError; it surfaced as a 500 in CI (the upload
    test's 64 MiB case) when the limit struck inside the XML parser."""
    import xml.etree.ElementTree as ET

    doc = "<a>" + "<b x='1'>text</b>" * 400_000 + "</a>"  # about 7 MB of text, a large tree
    with pytest.raises(IsolationLimit) as e:
        run_isolated(ET.fromstring, doc, memory_mb=memory_mb, timeout_s=30)
    assert e.value.kind == "memory"
    with pytest.raises(ET.ParseError):  # a malformed document is still its own error
        run_isolated(ET.fromstring, "<a><b></a>", memory_mb=512, timeout_s=30)


@pytest.mark.parametrize("refusal", ["memory_error", "expat"])
def test_the_xlsx_reader_passes_a_refused_allocation_on_as_such(refusal, monkeypatch):
    """Not as "not a readable XLSX workbook (MemoryError)": the isolation turns it into the
    memory limit's 422 (it reached a client with the wrong message in a CI run)."""
    import xml.etree.ElementTree as ET

    import openpyxl

    def refuse(*a, **k):  # noqa: ANN002, ANN003
        if refusal == "memory_error":
            raise MemoryError
        e = ET.ParseError("out of memory: line 1, column 0")
        e.code = 1
        raise e

    monkeypatch.setattr(openpyxl, "load_workbook", refuse)
    with pytest.raises(MemoryError if refusal == "memory_error" else ET.ParseError):
        parse_table(dense(20, 5), "w.xlsx")


def test_an_address_space_refused_to_mmap_is_a_memory_limit():
    import mmap

    with pytest.raises(IsolationLimit) as e:  # OSError ENOMEM, not MemoryError
        run_isolated(mmap.mmap, -1, 2 * 2**30, memory_mb=512, timeout_s=30)
    assert e.value.kind == "memory"


def test_the_child_process_keeps_its_time_bound():
    t = time.monotonic()
    with pytest.raises(IsolationLimit) as e:
        run_isolated(time.sleep, 30, memory_mb=512, timeout_s=0.5)
    assert e.value.kind == "time" and time.monotonic() - t < 20  # killed, not waited for


def test_the_child_process_hands_back_results_and_read_errors():
    assert run_isolated(parse_table, b"1,2\n3,4\n", "a.csv", memory_mb=512, timeout_s=30).values == [[1, 2], [3, 4]]
    with pytest.raises(ExtentError) as e:
        run_isolated(parse_table, far_cell(), "far.xlsx", memory_mb=512, timeout_s=30)
    assert "XFD10000" in str(e.value) and e.value.where == "body.file"
