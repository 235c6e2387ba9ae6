"""Sweeps of moored-ship simulations into a computed allowable-height table.

One job: run the simulations of a :class:`~calmberth.allowable.request.TableRequest`'s grid
(every record x angle x period x height, in vectorised batches of the time loop -- the sweep's
tasks, run in this process or by a :class:`SweepExecutor` the edge passes in, e.g. on a Dask
cluster; record r uses the wave seed ``seed + r`` for every height, period and angle), collect the note's statistics,
average the records' maxima and hand them to :func:`calmberth.allowable.table.assemble`; and
keep computed tables in a directory cache keyed by the request's content hash.

Depends on: numpy, threadpoolctl, :mod:`calmberth.simulation` (the moored ship), :mod:`calmberth.allowable.request`,
:mod:`calmberth.allowable.table`, :mod:`calmberth.progress`.
"""

from __future__ import annotations

import inspect
import math
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Protocol

import numpy as np
from threadpoolctl import threadpool_limits

from calmberth.allowable.loads import fender_law, fender_loads, line_load_heights, line_mbl_n, table_loads
from calmberth.allowable.request import TableRequest
from calmberth.allowable.table import ComputedTable, assemble
from calmberth.motions.statistics import COMPONENTS
from calmberth.progress import CancelCheck, Cancelled, Progress, check
from calmberth.simulation import (
    MooredShip, build_moored_ship, case_statistics, hydro_database_inputs, rope_material_used, table3_angles_deg,
)
from calmberth.waves import cumulative_energy_m2, zeroth_moment_m2

__all__ = [
    "MAX_BATCH", "TASK_OUTPUTS", "Cancelled", "InProcessSweep", "Progress", "SweepExecutor", "SweepTask",
    "compute_table", "compute_table_cached", "energy_above_band", "run_task", "sweep_maxima", "sweep_tasks",
    "table_cache_path", "table_from_records", "table_hydro_inputs", "table_model",
]

#: Most cases in one vectorised run of a sweep (memory: about 1.4 MB per case for a 1,920 s record).
MAX_BATCH = 480


def _phase(progress: Any, phase: str) -> Progress | None:
    """``progress`` reporting ``phase`` when it takes one (the job layer's ``progress(done, total,
    phase=...)``); None for a plain two-argument callback, which counts the simulations only."""
    if progress is None:
        return None
    try:
        if "phase" not in inspect.signature(progress).parameters:
            return None
    except (TypeError, ValueError):
        return None
    return lambda done, total: progress(done, total, phase=phase)


@dataclass(frozen=True)
class SweepTask:
    """One unit of work of a sweep: cases of the grid run together by :func:`run_task`.

    number : the task's place in the sweep (0, 1, ...)
    index : per case (record, angle, period, height) -- indices into the grid and the records
    cases : per case (height_m, period_s, angle_deg) [m, s, deg]
    seeds : per case the wave seed (record r: ``seed + r``)
    """

    number: int
    index: tuple[tuple[int, int, int, int], ...]
    cases: tuple[tuple[float, float, float], ...]
    seeds: tuple[int, ...]

    def __len__(self) -> int:
        return len(self.index)


def _grid_index(request: TableRequest) -> list[tuple[int, int, int, int]]:
    """Every (record, angle, period, height) of the grid, record-major (the sweep's order)."""
    g = request.grid
    n_a, n_p, n_h = len(g.angles_deg), len(g.periods_s), len(g.heights_m)
    return [(r, i, j, m) for r in range(request.solver.n_records) for i in range(n_a) for j in range(n_p)
            for m in range(n_h)]


def _task(request: TableRequest, number: int, index: list[tuple[int, int, int, int]]) -> SweepTask:
    g, seed = request.grid, request.solver.seed
    return SweepTask(
        number=number, index=tuple(index),
        cases=tuple((float(g.heights_m[m]), float(g.periods_s[j]), float(g.angles_deg[i])) for _, i, j, m in index),
        seeds=tuple(seed + r for r, _, _, _ in index))


def sweep_tasks(request: TableRequest, cases_per_task: int | None = None) -> list[SweepTask]:
    """The tasks of a request's sweep.

    ``cases_per_task=None``: the in-process batching -- the index cut into equal batches of up
    to :data:`MAX_BATCH` cases.  A number: whole wave groups -- all the angles and heights of
    one (record, period), which share one synthesis of the wave components -- packed into
    equal tasks of about that many cases (at least one group each).  A case's result does not
    depend on the other cases of its task as long as its group is whole (the compiled loop
    runs the cases independently; the group's force records are one matrix product either
    way), so with the state-space memory both batchings give the same table bit for bit.  The
    numpy convolution is one BLAS product over the task's cases per time step, and some BLAS
    kernels (OpenBLAS on AVX-512) round its last bits differently for another number of
    columns: there the batchings agree to round-off, about 1e-14 relative
    (tests/allowable/test_sweep.py).
    """
    index = _grid_index(request)
    n_all = len(index)
    if cases_per_task is None:
        n_batches = -(-n_all // MAX_BATCH)
        size = -(-n_all // n_batches)  # equal batches
        return [_task(request, k, index[start:start + size]) for k, start in enumerate(range(0, n_all, size))]
    if cases_per_task < 1:
        raise ValueError(f"cases_per_task must be at least 1, got {cases_per_task}")
    groups: dict[tuple[int, int], list[tuple[int, int, int, int]]] = {}
    for rec in index:
        groups.setdefault((rec[0], rec[2]), []).append(rec)
    order = list(groups.values())
    n_tasks = min(len(order), max(1, round(n_all / cases_per_task)))
    out, start = [], 0
    for k in range(n_tasks):  # groups spread evenly: the first tasks take one more if needed
        stop = start + len(order) // n_tasks + (1 if k < len(order) % n_tasks else 0)
        members = {rec for grp in order[start:stop] for rec in grp}
        out.append(_task(request, k, [rec for rec in index if rec in members]))
        start = stop
    return out


def _database_angles(request: TableRequest) -> tuple[float, ...]:
    """The hydrodynamic database must hold every angle of the grid; the note's four angles are
    the default (and the cached databases), other grids add theirs."""
    return tuple(sorted(set(table3_angles_deg()) | {float(a) for a in request.grid.angles_deg}))


def table_model(request: TableRequest, hydro_progress: Progress | None = None, cancelled: CancelCheck | None = None,
                n_jobs: int | None = None) -> MooredShip:
    """The moored ship of a request (its hydrodynamic database from the cache, or computed)."""
    return build_moored_ship(request.ship, water_depth_m=request.water_depth_m,
                             quay_reflection=request.quay_reflection, settings=request.solver,
                             wave_angles_deg=_database_angles(request), hydro_progress=hydro_progress,
                             cancelled=cancelled, n_jobs=n_jobs, hull_type=request.hull_type)


def table_hydro_inputs(request: TableRequest) -> tuple[Any, Any]:
    """(HullParticulars, HydroSettings) of the database :func:`table_model` reads: tables of one
    hull at one berth (other criteria, records, seeds, mooring) share it."""
    return hydro_database_inputs(request.ship, water_depth_m=request.water_depth_m,
                                 quay_reflection=request.quay_reflection, settings=request.solver,
                                 wave_angles_deg=_database_angles(request), hull_type=request.hull_type)


#: What :func:`run_task` returns per case: the statistics the table needs [m, deg, N].
TASK_OUTPUTS = tuple(f"{c}_{'deg' if c in ('roll', 'pitch', 'yaw') else 'm'}" for c in COMPONENTS) + (
    "fender_deflection_m", "line_tension_n")


def run_task(model: MooredShip, task: SweepTask, progress: Progress | None = None) -> dict[str, np.ndarray]:
    """Run one task's cases: per :data:`TASK_OUTPUTS` entry an array (len(task),).

    progress(steps_done, steps_total) is called by the time loop (it may raise Cancelled).
    One BLAS thread: the wave-force records are matrix products whose last bits depend on the
    number of BLAS threads, so a process with two cores and a cluster worker with one
    (``dask worker --nthreads 1`` runs BLAS single-threaded) give the same table bit for bit
    (the time loops already run on one thread: the parallelism is across tasks and jobs)."""
    with threadpool_limits(limits=1, user_api="blas"):
        st = case_statistics(model, list(task.cases), progress=progress, seeds=list(task.seeds))
    return {k: np.asarray(st[k], dtype=float) for k in TASK_OUTPUTS}


#: progress inside task k: within(k) -> progress(steps_done, steps_total) of its time loop, or None.
WithinTask = Callable[[int], Progress | None]


class SweepExecutor(Protocol):
    """Where a sweep's tasks run (in this process by default; a cluster at the edge).

    ``cases_per_task(request)``: the task size it wants (None: the in-process batches, see
    :func:`sweep_tasks`).  ``run(...)`` builds the model (``table_model``) and runs
    every task (``run_task``), returning the model and an iterator of (task number, result) in
    the order the tasks finish; it reports the hydrodynamic database through ``hydro_progress``,
    polls ``cancelled`` (raising :class:`Cancelled`) at least between tasks, and releases what
    is still queued when the iterator is closed early.
    """

    def cases_per_task(self, request: TableRequest) -> int | None: ...

    def run(self, request: TableRequest, tasks: list[SweepTask], *, hydro_progress: Progress | None,
            within: WithinTask, cancelled: CancelCheck | None,
            n_jobs: int | None) -> tuple[MooredShip, Iterator[tuple[int, dict[str, np.ndarray]]]]: ...


class InProcessSweep:
    """The default executor: the tasks one after another in this process."""

    def cases_per_task(self, request: TableRequest) -> int | None:
        return None

    def run(self, request: TableRequest, tasks: list[SweepTask], *, hydro_progress: Progress | None,
            within: WithinTask, cancelled: CancelCheck | None,
            n_jobs: int | None) -> tuple[MooredShip, Iterator[tuple[int, dict[str, np.ndarray]]]]:
        model = table_model(request, hydro_progress=hydro_progress, cancelled=cancelled, n_jobs=n_jobs)

        def results() -> Iterator[tuple[int, dict[str, np.ndarray]]]:
            for task in tasks:
                check(cancelled)
                yield task.number, run_task(model, task, progress=within(task.number))

        return model, results()


def sweep_maxima(request: TableRequest, progress: Progress | None = None,
                 cancelled: CancelCheck | None = None,
                 n_jobs: int | None = None,
                 executor: SweepExecutor | None = None) -> tuple[MooredShip, dict[str, np.ndarray], np.ndarray]:
    """Every record's TN-779 statistics over a TableRequest's grid.

    Returns the model, per component an array (n_records, n_angle, n_period, n_height) of record
    maxima [m or deg] (``fender_deflection`` included) and the largest line tension of each
    record, same shape [N].  Record r uses the wave seed ``seed + r`` for every height, period
    and angle.  executor: where the tasks run (default :class:`InProcessSweep`); the table is
    the same wherever they run.
    """
    executor = executor or InProcessSweep()
    g = request.grid
    n_rec = request.solver.n_records
    shape = (n_rec, len(g.angles_deg), len(g.periods_s), len(g.heights_m))
    total = g.n_cases
    names = list(COMPONENTS) + ["fender_deflection"]
    per_record = {c: np.zeros(shape) for c in names}
    tension = np.zeros(shape)
    # Every (record, angle, period, height) is one case of the vectorised time loop; batches of
    # up to MAX_BATCH cases share one run (larger batches amortise the per-step Python work).
    tasks = sweep_tasks(request, executor.cases_per_task(request))
    sizes = {t.number: len(t) for t in tasks}
    n_all = sum(sizes.values())
    done = [0]

    def within(number: int) -> Progress:
        def step_progress(n, n_total, n_here=sizes[number]):
            # progress in grid cases: the share of all case-records done
            if progress:
                progress(int(total * (done[0] + n_here * n / n_total * 0.999) / n_all), total)
            check(cancelled)
        return step_progress

    by_number = {t.number: t for t in tasks}
    model, results = executor.run(request, tasks, hydro_progress=_phase(progress, "hydrodynamics"), within=within,
                                  cancelled=cancelled, n_jobs=n_jobs)
    try:
        if progress:
            progress(0, total)
        for number, st in results:
            for k, (r, i, j, m) in enumerate(by_number[number].index):
                for c in COMPONENTS:
                    per_record[c][r, i, j, m] = st[f"{c}_{'deg' if c in ('roll', 'pitch', 'yaw') else 'm'}"][k]
                per_record["fender_deflection"][r, i, j, m] = st["fender_deflection_m"][k]
                tension[r, i, j, m] = st["line_tension_n"][k]
            done[0] += sizes[number]
            if progress:
                progress(int(total * done[0] / n_all), total)
    finally:
        close = getattr(results, "close", None)
        if close is not None:
            close()  # an early exit (cancel, error) releases the tasks still queued
    return model, per_record, tension


def table_from_records(request: TableRequest, model: MooredShip, per_record: dict[str, np.ndarray],
                       tension: np.ndarray, records: list[int] | None = None,
                       compute_time_s: float | None = None) -> ComputedTable:
    """Assemble the table of ``request`` from the records' maxima (:func:`sweep_maxima`).

    The table takes, cell by cell, the mean of the records' maxima -- the expected largest
    excursion in a record of ``duration_s``; the single record's maximum scatters by 10-20 %
    from seed to seed (docs/solver/motions.md, "Convergence").  records: which records to use
    (default all).  The table's ``loads`` hold the line and fender loads per cell and at the
    allowable heights (:func:`calmberth.allowable.loads.table_loads`); with the solver's
    ``line_load_criterion`` the line-load limit is one more criterion (``line_load``).
    """
    sv, g = request.solver, request.grid
    idx = list(range(sv.n_records)) if records is None else list(records)
    sel = {c: v[idx] for c, v in per_record.items()}
    n = len(idx)
    maxima = {c: v.mean(axis=0) for c, v in sel.items()}
    std_err = None if n < 2 else {c: v.std(axis=0, ddof=1) / math.sqrt(n) for c, v in sel.items()}
    provenance = {
        "solver_version": request.solver_version, "settings": request.solver.model_dump(),
        "grid": request.grid.model_dump(), "compute_time_s": compute_time_s, **model.info,
        "wave_energy_above_bem_band": energy_above_band(model, g.periods_s),
    }
    tension_mean = tension[idx].mean(axis=0)
    # Loads (issue 15 part 3): each record's fender reaction and energy at its largest deflection,
    # then the mean over the records, as for the maxima.
    reaction_r, energy_r = fender_loads(fender_law(request.ship), sel["fender_deflection"])
    share = tension_mean / line_mbl_n(request.ship)
    extra, criterion = None, {"on": False}
    if sv.line_load_criterion:
        mo = request.ship.mooring
        h_line, beyond = line_load_heights(np.array(g.heights_m), share, sv.line_load_limit_share,
                                           share_at_rest=mo.initial_tension_tf / mo.breaking_load_tf)
        extra = {"line_load": h_line}
        criterion = {"on": True, "limit_share": sv.line_load_limit_share,
                     "heights_m": [[None if not math.isfinite(v) else float(v) for v in row] for row in h_line],
                     "extrapolated": beyond.tolist()}
    table = assemble(
        maxima, heights_m=np.array(g.heights_m), periods_s=np.array(g.periods_s), angles_deg=np.array(g.angles_deg),
        criteria=request.criteria, fender_allowable_deflection_m=request.ship.fender.allowable_deflection_m,
        standard_limit_m=request.ship.standard_limit_m, fit_form=request.solver.fit_form,
        request_hash=request.content_hash(), case_type=request.case_type, size=request.ship.size,
        provenance=provenance, line_tension_max_n=tension_mean, maxima_standard_error=std_err,
        record_seeds=[sv.seed + r for r in idx], extra_criteria=extra,
    )
    loads = table_loads(ship=request.ship, heights_m=np.array(g.heights_m), table_m=table.table_m,
                        line_tension_max_n=tension_mean, fender_deflection_m=maxima["fender_deflection"],
                        fender_reaction_n=reaction_r.mean(axis=0), fender_energy_j=energy_r.mean(axis=0),
                        line_share_limit=sv.line_load_limit_share,
                        line_material=rope_material_used(request.ship, sv.rope_material_source)["material"])
    loads["criterion"] = criterion
    return table.model_copy(update={"loads": loads})


def energy_above_band(model: MooredShip, periods_s) -> dict[str, Any]:
    """Per table period, the share of the sea state's energy above the BEM's highest frequency
    [-], and what the model does with it (``asymptote``: kept, with the short-wave forces;
    ``truncate``: dropped)."""
    f_max = float(model.omega_rad_s[-1]) / (2 * math.pi)
    share = {f"{p:g}": float(1.0 - cumulative_energy_m2(f_max, 1.0, float(p)) / zeroth_moment_m2(1.0))
             for p in periods_s}
    kept = model.settings.high_frequency == "asymptote"
    return {"share_by_period_s": share, "treatment": model.settings.high_frequency,
            "energy_kept_by_period_s": {p: 1.0 if kept else 1.0 - v for p, v in share.items()}}


def compute_table(
    request: TableRequest,
    progress: Progress | None = None,
    cancelled: Callable[[], bool] | None = None,
    n_jobs: int | None = None,
    executor: SweepExecutor | None = None,
) -> ComputedTable:
    """Compute the table of ``request``.

    progress(cases_done, cases_total) is called as simulations finish (and, if it takes a
    ``phase`` keyword, progress(frequencies_done, total, phase="hydrodynamics") while the
    hydrodynamic database is built); cancelled() is polled between BEM frequencies, batches and
    time steps, and a True answer raises :class:`Cancelled`.  n_jobs: BEM worker processes.
    executor: where the sweep's tasks run (default: this process, :class:`InProcessSweep`).
    """
    t_start = time.perf_counter()
    model, per_record, tension = sweep_maxima(request, progress=progress, cancelled=cancelled, n_jobs=n_jobs,
                                              executor=executor)
    return table_from_records(request, model, per_record, tension, compute_time_s=time.perf_counter() - t_start)


def table_cache_path(request: TableRequest, cache_dir: Path) -> Path:
    """Where :func:`compute_table_cached` keeps the table of ``request``."""
    return Path(cache_dir) / f"{request.content_hash()}.json"


def compute_table_cached(
    request: TableRequest,
    cache_dir: Path,
    progress: Progress | None = None,
    n_jobs: int | None = None,
    executor: SweepExecutor | None = None,
) -> ComputedTable:
    """The table of ``request`` from ``cache_dir/<content hash>.json``, computed and stored there
    (atomically: concurrent processes never read half a file) when it is missing."""
    path = table_cache_path(request, cache_dir)
    if path.exists():
        return ComputedTable.model_validate_json(path.read_text(encoding="utf-8"))
    table = compute_table(request, progress=progress, n_jobs=n_jobs, executor=executor)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(f".{id(table)}.tmp")
    tmp.write_text(table.model_dump_json(), encoding="utf-8")
    tmp.replace(path)
    return table
