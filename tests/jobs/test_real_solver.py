"""The job service with the real solver (``compute_table``) on a tiny grid.  Slow; it fails until
the solver (calmberth.simulation) is in place."""

from __future__ import annotations

import pytest

from calmberth.allowable.request import SolverSettings, WaveGrid, catalogue_request

from jobs_helpers import wait_for


@pytest.mark.slow
@pytest.mark.timeout(1800)
def test_real_compute_table_through_a_job(make_service):
    from calmberth.jobs.service import default_compute

    svc = make_service(default_compute)
    req = catalogue_request(
        "general_cargo", 1000, grid=WaveGrid(heights_m=(0.1, 0.3), periods_s=(8,), angles_deg=(30,)),
        solver=SolverSettings(duration_s=60, ramp_s=20, mesh="coarse", n_components=32, memory_s=20, n_records=2),
    )
    job = svc.submit(req).job
    wait_for(lambda: svc.get(job.id).status not in ("queued", "running"), timeout=1700)
    j = svc.get(job.id)
    assert j.status == "succeeded", j.error
    assert j.cases_done == j.cases_total == 2  # grid cases; each one simulated once per record
    row = svc.get_table(j.result_table_id, with_detail=True)
    assert row is not None and row.input_hash == req.content_hash()
    assert len(row.heights_m) == 1 and len(row.heights_m[0]) == 1
    assert row.computed["record_seeds"] == [req.solver.seed, req.solver.seed + 1]
    assert row.computed["maxima_standard_error"]["sway"][0][0][0] >= 0
    assert svc.submit(req).cached
