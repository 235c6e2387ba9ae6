"""Rewrite a validation report from the tables it stores, without computing anything.

Usage (from the repository root)::

    .venv/bin/python scripts/rewrite_validation_report.py [docs/validation]

For when the report's form changes (a new summary, a new column) but the solver does not: the
tables of the last ``calmberth validate`` run are read from ``computed_tables.json``, compared
with the note's Tables 5-11 again by :func:`calmberth.validation.compare`, summarised and written
by :func:`calmberth.validation.write_report` (:func:`calmberth.validation.report_from_stored`).
The compute times and the run's elapsed time are taken over from the old report (they describe
the run that computed the tables).

It refuses to write if a recomputed comparison differs from the stored one in any cell: then
the comparison rules, not only the report's form, have changed, and the report must come from a
new ``calmberth validate`` run.
"""

from __future__ import annotations

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "backend"))

from calmberth.validation import StoredReportMismatch, report_from_stored, write_report  # noqa: E402


def main(out_dir: Path) -> int:
    try:
        report = report_from_stored(out_dir)
    except StoredReportMismatch as e:
        print(f"error: {e}; rerun calmberth validate", file=sys.stderr)
        return 1
    write_report(report, out_dir)
    print(f"rewrote {out_dir} from {len(report['cases'])} stored tables")
    return 0


if __name__ == "__main__":
    sys.exit(main(Path(sys.argv[1] if len(sys.argv) > 1 else ROOT / "docs" / "validation")))
