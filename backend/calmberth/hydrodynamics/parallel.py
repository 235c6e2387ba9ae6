"""Run the BEM frequencies of a database in worker processes, one BLAS/OpenMP thread each.

One job: map a task function over a list of tasks in order, serially or in a pool of spawned
processes, reporting ``progress(done, total)`` as tasks finish and polling ``cancelled()``
between them (:mod:`calmberth.progress`).

Why processes and one thread each: the per-frequency work is the Fortran Green function
(OpenMP), small LU factorisations and matrix products (OpenBLAS) and Python glue.  Threaded
BLAS on these small matrices loses most of its time in synchronisation, badly so when other
processes share the cores, and the Python part does not thread at all; independent frequencies
in separate processes scale with the cores instead.  ``spawn`` (not ``fork``): a forked child of
a process that has already used OpenMP can deadlock in libgomp.

Depends on: the standard library, threadpoolctl.
"""
from __future__ import annotations

import contextlib
import multiprocessing
import os
import sys
from collections.abc import Callable, Sequence
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from typing import Any

from calmberth.progress import CancelCheck, Progress, check

#: Seconds between two polls of ``cancelled()`` while the workers compute.
POLL_S = 0.2


def usable_cpus() -> int:
    """CPUs this process may run on (affinity mask, else ``os.cpu_count()``)."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # not on Linux
        return os.cpu_count() or 1


def init_single_thread_worker() -> None:
    """Library logging to stderr, then one thread per worker for OpenBLAS and capytaine's
    OpenMP (libgomp loaded first, so threadpoolctl finds it).

    A worker shares the parent's stdout, which carries the product's output (the CLI's JSON);
    capytaine would put its Rich log handler there (calmberth.logs), so the handler goes on
    stderr before capytaine is imported."""
    from calmberth.logs import route_library_logging_to_stderr

    route_library_logging_to_stderr()
    import capytaine.green_functions.delhommeau  # noqa: F401  (loads the OpenMP runtime)
    import threadpoolctl

    threadpoolctl.threadpool_limits(limits=1)


@contextlib.contextmanager
def _main_module_hidden():
    """Hide the caller's ``__main__`` from the spawned workers while they start.

    A spawned child re-imports the parent's main module to find functions pickled from it; the
    tasks here are module-level functions of calmberth, so the children never need it, and
    re-running a script without an ``if __name__ == "__main__":`` guard in every child would
    start the computation again (and fail in multiprocessing's bootstrap check).
    """
    main = sys.modules.get("__main__")
    if main is None:
        yield
        return
    saved = {k: main.__dict__[k] for k in ("__file__", "__spec__") if k in main.__dict__}
    main.__dict__.pop("__file__", None)
    main.__spec__ = None
    try:
        yield
    finally:
        main.__dict__.update(saved)


class TaskRunner:
    """Map a task function over batches of tasks, in this process or in a pool of spawned
    worker processes kept for all batches (context manager: the pool is shut down on exit).

    Parameters
    ----------
    fn : callable
        Picklable (module-level) function of one task.
    n_jobs : int
        Worker processes; 1 runs in this process with its current thread settings.
    progress : callable(done, total), optional
        Called after each finished task; ``total`` counts the tasks submitted so far (it grows
        when a later batch is submitted).
    cancelled : callable() -> bool, optional
        Polled before each batch, between tasks and every ``POLL_S`` seconds; when it returns
        True the queued tasks are dropped, the running ones (one per worker) finish and
        :class:`calmberth.progress.Cancelled` is raised.
    """

    def __init__(self, fn: Callable[[Any], Any], *, n_jobs: int = 1, progress: Progress | None = None,
                 cancelled: CancelCheck | None = None):
        self.fn, self.n_jobs, self.progress, self.cancelled = fn, max(1, int(n_jobs)), progress, cancelled
        self.done = self.total = 0
        self._pool: ProcessPoolExecutor | None = None

    def __enter__(self) -> "TaskRunner":
        return self

    def __exit__(self, *exc) -> None:
        if self._pool is not None:
            # queued tasks dropped; waits for at most the one running task per worker, so a
            # cancel or an error returns within one task's time and leaves no process behind
            self._pool.shutdown(wait=True, cancel_futures=True)
            self._pool = None

    def _tick(self) -> None:
        self.done += 1
        if self.progress is not None:
            self.progress(self.done, self.total)

    def run(self, tasks: Sequence[Any]) -> list:
        """Results of ``tasks`` in their order (submitted in this order: put the longest first).

        Raises
        ------
        calmberth.progress.Cancelled
        Exception
            The first exception raised by a task (the queued tasks are dropped on exit).
        """
        out: list = [None] * len(tasks)
        check(self.cancelled)
        self.total += len(tasks)
        if self.n_jobs == 1:
            for i, t in enumerate(tasks):
                check(self.cancelled)
                out[i] = self.fn(t)
                self._tick()
            return out
        first = self._pool is None
        if first:
            self._pool = ProcessPoolExecutor(max_workers=self.n_jobs, mp_context=multiprocessing.get_context("spawn"),
                                             initializer=init_single_thread_worker)
        with _main_module_hidden() if first else contextlib.nullcontext():  # workers start on the first submits
            index = {self._pool.submit(self.fn, t): i for i, t in enumerate(tasks)}
        pending = set(index)
        try:
            while pending:
                done, pending = wait(pending, timeout=POLL_S, return_when=FIRST_COMPLETED)
                for f in done:
                    out[index[f]] = f.result()
                    self._tick()
                check(self.cancelled)
        except BaseException:
            for f in pending:
                f.cancel()
            raise
        return out


def run_tasks(fn: Callable[[Any], Any], tasks: Sequence[Any], *, n_jobs: int = 1,
              progress: Progress | None = None, cancelled: CancelCheck | None = None) -> list:
    """``[fn(t) for t in tasks]`` with one :class:`TaskRunner` batch (same parameters)."""
    with TaskRunner(fn, n_jobs=min(n_jobs, max(1, len(tasks))), progress=progress, cancelled=cancelled) as runner:
        return runner.run(tasks)
