"""Dask benchmark: one table in this process and on local Dask clusters, side by side, and the
measured task times replayed for 8, 40 and 200 workers.

    PYTHONPATH=backend .venv/bin/python benchmarks/bench_dask.py [--rounds 9]    (~4 min)

Writes benchmarks/results/dask.json.

Measured (general cargo 1,000 DWT, production records -- 4 records of 1,800 s after the ramp,
dt 0.2 s, state-space memory -- on the coarse mesh, whose database is cached: the time loop
does not depend on the mesh): in rounds, one after another so that they share the machine's
load, the in-process table (``compute_table``), the table on a LocalCluster of 2 worker
processes (one thread each) and on one of 1 worker.  Each cluster is warmed with one table
first (the workers' first task loads the compiled loop).  The 1-minute load average is
recorded beside every figure: the machine is shared.

* ``ratio_in_process_over_dask_2`` -- the speed-up of 2 workers over the in-process sweep;
* ``overhead_1_worker`` -- a 1-worker cluster against the in-process sweep, the same core
  count: what Dask costs (scheduling, shipping the model and the results, the client's
  polling) -- the target is <= 10 %; ``tasks.overhead_share_1_worker`` -- the same from the
  1-worker cluster's own task stream (its wall time not spent in a task), which the machine's
  load does not blur;
* ``batch_compute_s`` -- the batch tasks' compute time summed per table: in the 1-worker
  cluster's task stream against the same tasks timed in this process; what the worker process
  itself does to the same code (``worker_environment``: a nanny sets MALLOC_TRIM_THRESHOLD_,
  which made every new block array of the wave synthesis an mmap with page faults until the
  synthesis kept its work arrays -- about 10 % of the loop);
* ``efficiency_2_workers`` -- in-process time / (2 x cluster time);
* ``median_cpu_s``, ``cpu_overhead_*`` -- the same runs in CPU time: this process (the client and
  the LocalCluster's scheduler, which runs in it) plus the cluster's worker processes, against
  this process alone running the same tasks.

Simulated scale-out: the measured task times (the model task from a cached database and the
batch tasks' time per case) replayed by list scheduling -- every table's tasks submitted at
once as DaskSweep submits them (one database task per hull, a model task per table after it,
the batches after the model), a free worker takes the ready task of highest priority (Dask's
rule: user priority, then submission order) -- for 8, 40 and 200 workers, plus the per-task
overhead measured on the 1-worker cluster.  The
assumptions are written into the results file.
"""

from __future__ import annotations

import argparse
import heapq
import json
import os
import platform
import statistics
import subprocess
import time
from pathlib import Path

import psutil
from distributed import Client, LocalCluster, get_task_stream

from calmberth.allowable.request import SolverSettings, catalogue_request
from calmberth.allowable.sweep import InProcessSweep, compute_table, sweep_tasks, table_hydro_inputs, table_model
from calmberth.hydrodynamics import cache as hydro_cache
from calmberth.jobs.dask_sweep import DaskSweep, default_cases_per_task
from calmberth.validation import all_cases

RESULTS = Path(__file__).resolve().parent / "results" / "dask.json"
#: A hydrodynamic database on one worker core, production mesh [s]: measured 43 s alone and
#: about 46 s with two side by side, one thread each (benchmarks/results/catalogue_cold.json).
HYDRO_TASK_S = 46.0


class InProcessSameTasks(InProcessSweep):
    """The in-process executor cutting the sweep into the cluster's tasks: what separates Dask's
    own cost from the cost of smaller batches (a time loop vectorised over fewer cases)."""

    def __init__(self, cases_per_task: int) -> None:
        self._cases_per_task = cases_per_task
        self.batch_s: list[float] = []  # each batch task's time, as the worker's task stream has them

    def cases_per_task(self, request):
        return self._cases_per_task

    def run(self, request, tasks, **kwargs):
        model, results = super().run(request, tasks, **kwargs)

        def timed():  # the time from asking for a task's result to having it: the task's run
            t0 = time.perf_counter()
            for item in results:
                self.batch_s.append(time.perf_counter() - t0)
                yield item
                t0 = time.perf_counter()

        return model, timed()


def load() -> list[float]:
    return [round(x, 2) for x in os.getloadavg()]


def uptime() -> str:
    try:
        return subprocess.run(["uptime"], capture_output=True, text=True, timeout=5).stdout.strip()
    except Exception:  # noqa: BLE001
        return ""


def cpu_s(pids: list[int]) -> float:
    """CPU time [s] (user + system) of this process and of the processes ``pids``: the work a run
    costs, scheduler and client included (it moved with the host's load as the wall time did)."""
    own = time.process_time()
    return own + sum(sum(psutil.Process(p).cpu_times()[:2]) for p in pids)


def compute_times(stream: list[dict]) -> list[dict]:
    """Per task of a task stream: its key and compute time [s]."""
    out = []
    for t in stream:
        comp = [s for s in t["startstops"] if s["action"] == "compute"]
        if comp:
            out.append({"key": str(t["key"]), "compute_s": sum(s["stop"] - s["start"] for s in comp)})
    return out


def simulate(tasks: list[dict], workers: int, overhead_s: float) -> float:
    """Makespan [s] of list scheduling on ``workers``: tasks = [{"id", "s", "deps", "priority"}],
    in submission order; a free worker takes the ready task of highest priority (Dask's rule:
    the user priority, then the earlier submission)."""
    deps_left = {t["id"]: len(t["deps"]) for t in tasks}
    dependents: dict = {}
    for t in tasks:
        for d in t["deps"]:
            dependents.setdefault(d, []).append(t["id"])
    by_id = {t["id"]: (seq, t) for seq, t in enumerate(tasks)}
    ready = [(-t["priority"], seq, t["id"]) for seq, t in enumerate(tasks) if not t["deps"]]
    heapq.heapify(ready)
    idle, clock, end = workers, 0.0, 0.0
    running: list[tuple[float, str]] = []
    while ready or running:
        while ready and idle:
            _, _, tid = heapq.heappop(ready)
            idle -= 1
            heapq.heappush(running, (clock + by_id[tid][1]["s"] + overhead_s, tid))
        finish, tid = heapq.heappop(running)
        clock = end = finish
        idle += 1
        for d in dependents.get(tid, ()):
            deps_left[d] -= 1
            if deps_left[d] == 0:
                seq, t = by_id[d]
                heapq.heappush(ready, (-t["priority"], seq, d))
    return end


def table_graph(name: str, hull: str, model_s: float, batches_s: list[float], hydro_s: float,
                hulls_seen: set) -> list[dict]:
    """The tasks DaskSweep submits for one table: the hull's database task (once per hull: the
    same key), the model task, the batches (priority -number)."""
    out = []
    if hull not in hulls_seen:
        hulls_seen.add(hull)
        out.append({"id": f"hydro-{hull}", "s": hydro_s, "deps": [], "priority": 0})
    out.append({"id": f"model-{name}", "s": model_s, "deps": [f"hydro-{hull}"], "priority": 0})
    out += [{"id": f"batch-{name}-{k}", "s": b, "deps": [f"model-{name}"], "priority": -k}
            for k, b in enumerate(batches_s)]
    return out


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--out", default=str(RESULTS))
    args = ap.parse_args()

    req = catalogue_request("general_cargo", 1000, solver=SolverSettings(mesh="coarse"))
    per_task = default_cases_per_task(req)
    tasks = sweep_tasks(req, per_task)
    report: dict = {
        "what": "one table (general cargo 1,000 DWT, 4 records x 1,800 s, state-space memory, coarse mesh, "
                "database cached) in-process vs LocalCluster(2 workers x 1 thread) and (1 worker), side by side",
        "date": time.strftime("%Y-%m-%d %H:%M"), "machine": {"python": platform.python_version(), "cpus": os.cpu_count()},
        "uptime_start": uptime(), "cases": req.grid.n_cases * req.solver.n_records,
        "cases_per_task": per_task, "batch_tasks": len(tasks), "batch_task_sizes": [len(t) for t in tasks],
    }
    t0 = time.perf_counter()
    table_model(req)  # the database and memory in the cache before anything is timed
    report["model_from_cache_in_process_s"] = round(time.perf_counter() - t0, 3)

    clusters = {}
    t0 = time.perf_counter()
    for n in (2, 1):
        cl = LocalCluster(n_workers=n, threads_per_worker=1, processes=True, dashboard_address=":0", silence_logs=40)
        clusters[n] = (cl, Client(cl, set_as_default=False))
    report["cluster_start_s"] = round(time.perf_counter() - t0, 2)
    # the worker processes of each cluster: their CPU time counts with this process's (the
    # scheduler, the client) towards a cluster run's cost
    worker_pids = {n: list(c.run(os.getpid).values()) for n, (_, c) in clusters.items()}
    sweeps = {n: DaskSweep(c, cases_per_task=per_task) for n, (_, c) in clusters.items()}
    ref = compute_table(req)
    same_tasks = InProcessSameTasks(per_task)
    assert compute_table(req, executor=same_tasks).table_m == ref.table_m, "batching changed the table"
    for n, sw in sweeps.items():  # warm: the workers' first tasks load the compiled loop
        warm = compute_table(req, executor=sw)
        assert warm.components == ref.components and warm.table_m == ref.table_m, "cluster table differs"
    report["identical_tables"] = True

    # the workers' allocator settings (a Dask nanny sets MALLOC_TRIM_THRESHOLD_ for its worker,
    # which turns off glibc's dynamic mmap threshold: every large new array is a fresh mmap)
    report["worker_environment"] = {k: sorted(set(clusters[1][1].run(os.environ.get, k).values()), key=str)
                                    for k in ("MALLOC_TRIM_THRESHOLD_",)}
    rounds, streams, same_task_s = [], {1: [], 2: []}, []
    for r in range(args.rounds):
        row: dict = {}
        for what in ("in_process", "in_process_same_tasks", "dask_2", "dask_1"):
            before = load()
            pids = worker_pids[int(what[-1])] if what.startswith("dask") else []
            c0 = cpu_s(pids)
            t0 = time.perf_counter()
            if what == "in_process":
                compute_table(req)
            elif what == "in_process_same_tasks":
                same_tasks.batch_s = []
                compute_table(req, executor=same_tasks)
                same_task_s.append(sum(same_tasks.batch_s))
            else:
                n = int(what[-1])
                with get_task_stream(clusters[n][1]) as ts:
                    compute_table(req, executor=sweeps[n])
                streams[n].append(compute_times(ts.data))
            row[what] = {"wall_s": round(time.perf_counter() - t0, 3), "cpu_s": round(cpu_s(pids) - c0, 3),
                         "load_before": before, "load_after": load()}
        rounds.append(row)
        print(json.dumps(row), flush=True)
    report["rounds"] = rounds

    def med(what):
        return statistics.median(r[what]["wall_s"] for r in rounds)

    t_in, t_d2, t_d1 = med("in_process"), med("dask_2"), med("dask_1")
    t_same = med("in_process_same_tasks")
    report["median_wall_s"] = {"in_process": t_in, "in_process_same_tasks": t_same, "dask_2_workers": t_d2,
                               "dask_1_worker": t_d1}
    report["ratio_in_process_over_dask_2"] = round(t_in / t_d2, 3)
    report["efficiency_2_workers"] = round(t_in / (2 * t_d2), 3)
    report["overhead_1_worker"] = round(t_d1 / t_in - 1, 3)
    # Dask's own cost at equal work: the 1-worker cluster against this process running the very
    # same tasks one after another (the rest of overhead_1_worker is the smaller batches)
    report["overhead_1_worker_same_tasks"] = round(t_d1 / t_same - 1, 3)
    report["cost_of_task_batching_in_process"] = round(t_same / t_in - 1, 3)
    # The same in CPU time (this process -- client and scheduler -- plus the cluster's workers):
    # what Dask costs in work done, its background CPU included, which the wall times leave out.
    def med_cpu(what):
        return statistics.median(r[what]["cpu_s"] for r in rounds)

    report["median_cpu_s"] = {"in_process": med_cpu("in_process"), "in_process_same_tasks": med_cpu("in_process_same_tasks"),
                              "dask_2_workers": med_cpu("dask_2"), "dask_1_worker": med_cpu("dask_1")}
    report["cpu_overhead_1_worker_same_tasks"] = round(med_cpu("dask_1") / med_cpu("in_process_same_tasks") - 1, 3)
    report["cpu_overhead_2_workers_same_tasks"] = round(med_cpu("dask_2") / med_cpu("in_process_same_tasks") - 1, 3)
    report["cpu_overhead_note"] = ("CPU time of this process (client, and the LocalCluster's scheduler, which runs in it) "
                                   "plus the cluster's worker processes, against this process alone running the same "
                                   "tasks; median of the rounds")

    # task times (the 1-worker cluster: no competition between the workers for the 2 cores)
    model_s, per_case = [], []
    for stream in streams[1]:
        for t in stream:
            if t["key"].startswith("calmberth-model-"):
                model_s.append(t["compute_s"])
            elif t["key"].startswith("calmberth-batch-"):
                number = int(t["key"].rsplit("-", 1)[1])
                per_case.append(t["compute_s"] / len(tasks[number]))
    batch_s = [t["compute_s"] for s in streams[1] for t in s if t["key"].startswith("calmberth-batch-")]
    busy_1 = statistics.median(sum(t["compute_s"] for t in s) for s in streams[1])
    # the batch tasks' own compute time, in the worker against in this process: what the worker
    # process does to the same code (its allocator settings, its background threads), apart from
    # the scheduling, the transfers and the model task
    batch_busy_1 = statistics.median(sum(t["compute_s"] for t in s if str(t["key"]).startswith("calmberth-batch-"))
                                     for s in streams[1])
    batch_in_process = statistics.median(same_task_s)
    report["batch_compute_s"] = {"worker_1": round(batch_busy_1, 3), "in_process": round(batch_in_process, 3),
                                 "worker_over_in_process": round(batch_busy_1 / batch_in_process - 1, 3)}
    overhead_per_task = max(0.0, (t_d1 - busy_1) / (len(tasks) + 1))
    report["tasks"] = {
        "model_task_s": [round(x, 3) for x in model_s], "batch_task_s": [round(x, 3) for x in batch_s],
        "batch_task_s_range": [round(min(batch_s), 3), round(max(batch_s), 3)],
        "per_case_s_median": round(statistics.median(per_case), 5),
        "overhead_per_task_s": round(overhead_per_task, 4),
        "overhead_share_1_worker": round((t_d1 - busy_1) / t_d1, 4),
        "note": "compute times from the 1-worker cluster's task stream; the overhead per task is "
                "(1-worker wall - sum of its task times) / tasks: scheduling, transfers, the client's polling; "
                "overhead_share_1_worker is that idle time as a share of the 1-worker wall time (the Dask cost "
                "that the side-by-side wall times cannot resolve on a loaded machine)",
    }

    # ---- simulated scale-out ---------------------------------------------------------------
    pc = statistics.median(per_case)
    model_cached = statistics.median(model_s)

    def catalogue(hydro_s: float) -> list[dict]:
        seen: set = set()
        out = []
        for t, s_ in all_cases():
            r = catalogue_request(t, s_)
            p, hs = table_hydro_inputs(r)
            out += table_graph(f"{t}-{s_:g}", hydro_cache.cache_key(p, hs), model_cached,
                               [pc * len(x) for x in sweep_tasks(r, default_cases_per_task(r))], hydro_s, seen)
        return out

    one = [pc * len(x) for x in sweep_tasks(req, per_task)]
    seen: set = set()
    study = [t for k in range(1000) for t in table_graph(f"variant-{k}", "hull", model_cached, one, HYDRO_TASK_S, seen)]
    cat_cold, cat_warm = catalogue(HYDRO_TASK_S), catalogue(0.2)
    sim = {}
    for w in (1, 2, 8, 40, 200):
        sim[str(w)] = {
            "catalogue_cold_min": round(simulate(cat_cold, w, overhead_per_task) / 60, 2),
            "catalogue_databases_cached_min": round(simulate(cat_warm, w, overhead_per_task) / 60, 2),
            "study_1000_variants_min": round(simulate(study, w, overhead_per_task) / 60, 2),
        }
    n_hulls = sum(1 for t in cat_cold if t["id"].startswith("hydro-"))
    report["simulated_scale_out"] = {
        "workers": sim,
        "assumptions": [
            f"a batch task takes the measured median time per case ({pc * 1000:.2f} ms per 1,800 s record, "
            "1-worker cluster) times its cases; tasks as default_cases_per_task cuts them "
            "(very large ships: 8 heights, more tasks)",
            f"a model task from a cached database: the measured median {model_cached:.2f} s; a hydrodynamic "
            f"database (production mesh) on one worker core: {HYDRO_TASK_S:.0f} s per hull (measured on a quiet "
            "machine: 43 s alone, about 46 s with two side by side, one thread each; benchmarks/results/"
            "catalogue_cold.json)",
            f"catalogue: the 40 cases of calmberth validate --cases all, every table submitted at once; from cold "
            f"one database task per hull ({n_hulls} distinct cache keys: tables of one hull share the task), cached: "
            "0.2 s to read one",
            "1,000-variant study: 1,000 tables of general cargo 1,000 DWT (480 simulations each; mooring, fender or "
            "criteria variants) submitted at once, sharing one database task (built once, from cold)",
            f"every task also costs the measured overhead per task ({overhead_per_task * 1000:.0f} ms); "
            "the scheduler's own limit (~1 ms per task, some thousand tasks per second) is not reached "
            "(the 1,000-variant study is 7,001 tasks)",
            "workers are whole cores with nothing else running, the network moves the ~0.2-1 MB model once "
            "per worker and table in negligible time, no worker is lost",
        ],
    }
    report["uptime_end"] = uptime()
    # the benchmark itself keeps up to two cores busy (the 2-worker cluster): above 2.5 something else ran
    report["quiet_machine"] = max(load()[0], *(r["in_process"]["load_before"][0] for r in rounds)) <= 2.5
    for cl, c in clusters.values():
        c.close()
        cl.close()
    Path(args.out).write_text(json.dumps(report, indent=1) + "\n", encoding="utf-8")
    print(json.dumps({k: report[k] for k in ("median_wall_s", "ratio_in_process_over_dask_2", "overhead_1_worker",
                                              "batch_compute_s", "worker_environment",
                                              "overhead_1_worker_same_tasks", "cost_of_task_batching_in_process",
                                              "efficiency_2_workers", "median_cpu_s", "cpu_overhead_1_worker_same_tasks",
                                              "cpu_overhead_2_workers_same_tasks")}, indent=1))
    print(json.dumps(sim, indent=1))


if __name__ == "__main__":
    main()
