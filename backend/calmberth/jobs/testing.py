"""A synthetic ``compute`` with the contract of :func:`calmberth.allowable.sweep.compute_table`.

For tests and demos while (or instead of) running the real solver: it builds a plausible
:class:`~calmberth.allowable.table.ComputedTable` through the core's own
:func:`~calmberth.allowable.table.assemble` from made-up maxima proportional to wave height,
reports progress per angle, honours ``cancelled()``, and counts its calls.  Options: a gate
(``threading.Event``) that each batch waits for, a delay per batch, a failure message.

``calmberth worker --compute calmberth.jobs.testing:instant_compute`` runs a worker with it.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable
from typing import Any

import numpy as np

from calmberth.allowable.loads import line_mbl_n, table_loads
from calmberth.allowable.request import TableRequest
from calmberth.allowable.sweep import Cancelled
from calmberth.allowable.table import COMPONENTS, ComputedTable, assemble

#: How strongly each component responds (larger = governs sooner).
_WEIGHT = {"surge": 0.8, "sway": 1.0, "heave": 0.5, "roll": 0.9, "pitch": 0.4, "yaw": 0.6, "fender_deflection": 0.7}


def _target_height(angle_deg: float, period_s: float) -> float:
    """A made-up allowable height [m]: lower towards beam-on and for long periods."""
    return 0.25 + 0.9 * np.cos(np.radians(angle_deg)) ** 2 * 6.0 / max(period_s, 1.0)


def synthetic_table(request: TableRequest) -> ComputedTable:
    g = request.grid
    h = np.asarray(g.heights_m, float)
    crit = {c: (getattr(request.criteria, f) if f else request.ship.fender.allowable_deflection_m)
            for c, f in COMPONENTS.items()}
    maxima: dict[str, np.ndarray] = {}
    for c in COMPONENTS:
        arr = np.empty((len(g.angles_deg), len(g.periods_s), len(h)))
        for i, a in enumerate(g.angles_deg):
            for j, p in enumerate(g.periods_s):
                ref = crit[c] if crit[c] is not None else 1.0
                # reaches its criterion at target / weight: the heaviest component governs
                arr[i, j, :] = ref * _WEIGHT[c] * h / _target_height(a, p) * (1 + 0.02 * np.sin(7 * h))
        maxima[c] = arr
    table = assemble(
        maxima, heights_m=h, periods_s=np.asarray(g.periods_s, float), angles_deg=np.asarray(g.angles_deg, float),
        criteria=request.criteria, fender_allowable_deflection_m=request.ship.fender.allowable_deflection_m,
        standard_limit_m=request.ship.standard_limit_m, fit_form=request.solver.fit_form,
        request_hash=request.content_hash(), case_type=request.case_type, size=request.ship.size,
        provenance={"solver_version": request.solver_version, "compute": "calmberth.jobs.testing (synthetic)"},
    )
    return table.model_copy(update={"loads": synthetic_loads(request, table)})


def synthetic_loads(request: TableRequest, table: ComputedTable) -> dict:
    """Made-up line tensions (the pretension share plus a part growing with the height, reaching
    about 55 % of the MBL at the largest height of the 60 deg,, long-period cells) and the fender
    deflections of ``table``'s maxima, through the core's :func:`table_loads`."""
    g = request.grid
    h = np.asarray(g.heights_m, float)
    mo = request.ship.mooring
    rest = mo.initial_tension_tf / mo.breaking_load_tf
    share = np.empty((len(g.angles_deg), len(g.periods_s), len(h)))
    for i, a in enumerate(g.angles_deg):
        for j, p in enumerate(g.periods_s):
            share[i, j] = rest + 0.55 * (h / h[-1]) * np.sin(np.radians(a)) * min(p, 15.0) / 15.0
    return table_loads(ship=request.ship, heights_m=h, table_m=table.table_m,
                       line_tension_max_n=share * line_mbl_n(request.ship),
                       fender_deflection_m=np.asarray(table.maxima["fender_deflection"], float),
                       line_share_limit=request.solver.line_load_limit_share) | {"criterion": {"on": False}}


class FakeCompute:
    """compute(request, progress, cancelled) -> ComputedTable, counting calls (thread-safe)."""

    def __init__(self, *, gate: threading.Event | None = None, delay_s: float = 0.0, fail: str | None = None,
                 gate_timeout_s: float = 30.0) -> None:
        self.gate, self.delay_s, self.fail, self.gate_timeout_s = gate, delay_s, fail, gate_timeout_s
        self.calls = 0
        self.hashes: list[str] = []
        self.started = threading.Event()
        self._lock = threading.Lock()

    def __call__(self, request: TableRequest, progress: Callable[[int, int], None] | None = None,
                 cancelled: Callable[[], bool] | None = None) -> ComputedTable:
        with self._lock:
            self.calls += 1
            self.hashes.append(request.content_hash())
        self.started.set()
        g = request.grid
        total = g.n_cases
        per_angle = len(g.heights_m) * len(g.periods_s)
        for i in range(len(g.angles_deg)):
            gate = self.gate  # once: a test may open the gate and set it to None meanwhile
            if gate is not None:
                t0 = time.monotonic()
                while not gate.wait(0.02):
                    if cancelled is not None and cancelled():
                        raise Cancelled("cancelled while waiting")
                    if time.monotonic() - t0 > self.gate_timeout_s:
                        raise TimeoutError("test gate never opened")
            if self.delay_s:
                time.sleep(self.delay_s)
            if cancelled is not None and cancelled():
                raise Cancelled("cancelled")
            if self.fail and i == len(g.angles_deg) - 1:
                raise RuntimeError(self.fail)
            if progress is not None:
                progress((i + 1) * per_angle, total)
        return synthetic_table(request)


def instant_compute(request: TableRequest, progress: Any = None, cancelled: Any = None) -> ComputedTable:
    """A FakeCompute without gate or delay (for ``calmberth worker --compute``)."""
    return FakeCompute()(request, progress, cancelled)


def slow_compute(request: TableRequest, progress: Any = None, cancelled: Any = None) -> ComputedTable:
    """A job that stays running until cancelled (or 10 minutes): for the lease tests."""
    return FakeCompute(gate=threading.Event(), gate_timeout_s=600.0)(request, progress, cancelled)
