"""The sweep's tasks: the in-process batches and the whole-wave-group tasks of a cluster give the
same table bit for bit, and every case of the grid is in exactly one task."""

from __future__ import annotations

import numpy as np
import pytest

from calmberth.allowable.request import SolverSettings, WaveGrid
from calmberth.allowable.sweep import MAX_BATCH, Cancelled, InProcessSweep, compute_table, sweep_tasks

from golden_cases import golden_hydro_cache, golden_table_request, table_record


class FineSweep(InProcessSweep):
    """In this process, but in the small tasks a cluster would get."""

    def __init__(self, cases: int) -> None:
        self.cases = cases

    def cases_per_task(self, request):
        return self.cases


def _covers_grid_once(request, tasks):
    seen = [rec for t in tasks for rec in t.index]
    g = request.grid
    assert len(seen) == len(set(seen)) == request.solver.n_records * g.n_cases
    for t in tasks:
        assert len(t.cases) == len(t.seeds) == len(t)
        for (r, i, j, m), (h, p, a), s in zip(t.index, t.cases, t.seeds):
            assert (h, p, a) == (g.heights_m[m], g.periods_s[j], g.angles_deg[i])
            assert s == request.solver.seed + r


def test_default_tasks_are_the_equal_batches_of_max_batch():
    req = golden_table_request("general_cargo", 10000)  # 120 cases x 2 records: one batch
    tasks = sweep_tasks(req)
    assert [len(t) for t in tasks] == [240]
    big = req.model_copy(update={"solver": SolverSettings(**{**req.solver.model_dump(), "n_records": 7})})
    tasks = sweep_tasks(big)  # 840 cases -> two equal batches, in index order
    assert [len(t) for t in tasks] == [420, 420] and max(len(t) for t in tasks) <= MAX_BATCH
    assert tasks[0].index[0] == (0, 0, 0, 0) and tasks[1].index[-1] == (6, 3, 5, 4)
    _covers_grid_once(big, tasks)


def test_group_tasks_keep_every_wave_group_whole_and_are_balanced():
    req = golden_table_request("general_cargo", 10000)
    for per_task in (1, 20, 50, 100, 10_000):
        tasks = sweep_tasks(req, per_task)
        _covers_grid_once(req, tasks)
        owner = {}
        for t in tasks:
            for r, i, j, m in t.index:
                assert owner.setdefault((r, j), t.number) == t.number  # (record, period) never split
        sizes = [len(t) for t in tasks]
        assert max(sizes) - min(sizes) <= 20  # one group (4 angles x 5 heights) at most
    assert len(sweep_tasks(req, 1)) == 12 and len(sweep_tasks(req, 10_000)) == 1  # 2 records x 6 periods
    with pytest.raises(ValueError, match="cases_per_task"):
        sweep_tasks(req, 0)


@pytest.mark.parametrize("memory_model", ["state_space", "convolution"])
def test_small_tasks_give_the_in_process_table_bit_for_bit(memory_model):
    req = golden_table_request("general_cargo", 10000)
    sv = SolverSettings(**{**req.solver.model_dump(), "memory_model": memory_model,
                           **({"duration_s": 120.0} if memory_model == "convolution" else {})})
    grid = WaveGrid(heights_m=(0.2, 0.5), periods_s=(6, 10, 15), angles_deg=(15, 45, 60))
    req = req.model_copy(update={"solver": sv, "grid": grid})
    with golden_hydro_cache():
        ref = compute_table(req)
        fine = compute_table(req, executor=FineSweep(7))  # 6 cases a group: one group a task
    assert fine.table_m == ref.table_m
    if memory_model == "state_space":
        # the compiled loop runs every case on its own: bit for bit
        assert table_record(fine) == table_record(ref)
        assert fine.components == ref.components
    else:
        # the numpy convolution is one BLAS product over the task's cases per step, and with
        # OpenBLAS's AVX-512 kernels its last bits depend on the number of columns (seen
        # 1.5e-14 relative on an AMD EPYC): equal to round-off (1e-11 leaves a factor 1,000)
        for comp in ref.components:
            np.testing.assert_allclose(fine.components[comp], ref.components[comp], rtol=1e-11, atol=0)


def test_cancel_between_tasks():
    req = golden_table_request("general_cargo", 10000)
    calls = []

    def progress(done, total):
        calls.append(done)

    with golden_hydro_cache(), pytest.raises(Cancelled):
        # cancelled once the first task has reported its progress
        compute_table(req, progress=progress, cancelled=lambda: len(calls) > 3, executor=FineSweep(20))
