"""Rewrite a validation report from the tables it stores, without computing anything.

Usage (from the repository root)::

    .venv/bin/python scripts/rewrite_validation_report.py [docs/validation]

For when the report's form changes (a new summary, a new column) but the solver does not: the
tables of the last ``calmberth validate`` run are read from ``computed_tables.json``, compared
with the note's Tables 5-11 again by :func:`calmberth.validation.compare`, summarised and written
by :func:`calmberth.validation.write_report`.  The compute times and the run's elapsed time are
taken over from the old report (they describe the run that computed the tables).

It refuses to write if a recomputed comparison differs from the stored one in any cell: then
the comparison rules, not only the report's form, have changed, and the report must come from a
new ``calmberth validate`` run.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "backend"))

from calmberth.allowable.request import SolverSettings  # noqa: E402
from calmberth.allowable.table import ComputedTable  # noqa: E402
from calmberth.validation import _summarise, compare, trends, write_report  # noqa: E402


def main(out_dir: Path) -> int:
    old = json.loads((out_dir / "tn779_tables_5_11.json").read_text(encoding="utf-8"))
    stored = json.loads((out_dir / "computed_tables.json").read_text(encoding="utf-8"))
    tables, comparisons = {}, []
    for case in old["cases"]:
        t, s = case["case_type"], float(case["size"])
        tab = ComputedTable.model_validate(stored[f"{t}_{int(s)}"])
        comp = compare(tab, t, s)
        if comp["cells"] != case["cells"]:
            print(f"error: {t} {s:g}: the comparison of the stored table differs from the stored "
                  "report; rerun calmberth validate", file=sys.stderr)
            return 1
        comp["trends"] = trends(tab)
        comp["compute_time_s"], comp["hydro_time_s"] = case["compute_time_s"], case.get("hydro_time_s")
        tables[(t, s)] = tab
        comparisons.append(comp)
    report = _summarise(tables, comparisons, SolverSettings.model_validate(old["solver"]), old["elapsed_s"])
    report["tables"] = stored  # as stored, not re-serialised (fields added since would appear)
    write_report(report, out_dir)
    print(f"rewrote {out_dir} from {len(tables)} stored tables")
    return 0


if __name__ == "__main__":
    sys.exit(main(Path(sys.argv[1] if len(sys.argv) > 1 else ROOT / "docs" / "validation")))
