"""A computed allowable-height table with every intermediate kept.

One job: from the simulated maxima of a sweep (component x angle x period x height), build the
fits, the uncapped per-component heights (the form of TN-779 Table 4), the governing component,
and the capped, rounded table (the form of Tables 5-11).

Depends on: numpy, pydantic, :mod:`calmberth.allowable.regression`, :mod:`calmberth.allowable.loads`
(a refitted table's loads), :mod:`calmberth.catalogue`.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from pydantic import BaseModel, ConfigDict

from calmberth.allowable.loads import table_loads
from calmberth.allowable.regression import FitForm, fit_maxima, governing, height_at_criterion, table_value
from calmberth.catalogue import AllowableHeightTable, CriteriaSet, Ship

#: The components of the note's regression, with the criteria field that limits each.
COMPONENTS: dict[str, str | None] = {
    "surge": "surge_m", "sway": "sway_m", "heave": "heave_m",
    "roll": "roll_deg", "pitch": "pitch_deg", "yaw": "yaw_deg",
    "fender_deflection": None,  # limited by the fender's allowable deflection
}
UNITS = {"surge": "m", "sway": "m", "heave": "m", "roll": "deg", "pitch": "deg", "yaw": "deg", "fender_deflection": "m"}


class ComputedTable(BaseModel):
    """An allowable-height table computed by simulation, with its intermediates and provenance.

    Arrays are nested lists indexed ``[angle][period]`` (and ``[height]`` for maxima).
    ``components[c][i][j]`` is the uncapped height at which component c reaches its criterion
    [m] (``None`` where c has no criterion, ``inf`` is stored as ``None`` with
    ``beyond_fit`` marking it).
    """

    model_config = ConfigDict(extra="forbid")

    request_hash: str
    case_type: str | None
    size: float
    standard_limit_m: float
    heights_m: list[float]
    periods_s: list[float]
    angles_deg: list[float]
    criteria: dict[str, float | None]
    maxima: dict[str, list[list[list[float]]]]
    fits: dict[str, list[list[dict[str, Any]]]]
    components: dict[str, list[list[float | None]]]
    beyond_fit: dict[str, list[list[bool]]]
    governing_m: list[list[float | None]]
    governing_component: list[list[str | None]]
    table_m: list[list[float]]
    line_tension_max_n: list[list[list[float]]] | None = None
    #: Standard error of each mean maximum over the records (None from one record) [m or deg].
    maxima_standard_error: dict[str, list[list[list[float]]]] | None = None
    #: Wave seeds of the records whose maxima were averaged (one record per seed).
    record_seeds: list[int] | None = None
    #: Mooring-line and fender loads per cell and at the allowable heights, with the limits and
    #: flags (:func:`calmberth.allowable.loads.table_loads`); None for tables made before them.
    loads: dict[str, Any] | None = None
    provenance: dict[str, Any]

    def to_allowable_height_table(self, reference: str = "") -> AllowableHeightTable:
        return AllowableHeightTable(
            source="computed", case_type=self.case_type, size=self.size, periods_s=self.periods_s,
            angles_deg=self.angles_deg, heights_m=[list(r) for r in self.table_m],
            reference=reference or f"CalmBerth simulation {self.provenance.get('solver_version', '')}",
        )


def assemble(
    maxima: dict[str, np.ndarray],
    *,
    heights_m: np.ndarray,
    periods_s: np.ndarray,
    angles_deg: np.ndarray,
    criteria: CriteriaSet,
    fender_allowable_deflection_m: float,
    standard_limit_m: float,
    fit_form: FitForm,
    request_hash: str,
    case_type: str | None,
    size: float,
    provenance: dict[str, Any],
    line_tension_max_n: np.ndarray | None = None,
    maxima_standard_error: dict[str, np.ndarray] | None = None,
    record_seeds: list[int] | None = None,
    extra_criteria: dict[str, np.ndarray] | None = None,
) -> ComputedTable:
    """Fit, solve, govern, cap and round.

    maxima : per component an array (n_angle, n_period, n_height) of record maxima
        [m or deg] -- the note's statistics (:mod:`calmberth.motions.statistics`), the mean
        over the records where there are several
    maxima_standard_error : the standard error of those means, same shapes [m or deg]
    extra_criteria : further limits of the allowable height that are no motion component, name ->
        (n_angle, n_period) height at which it is reached [m] (inf: never); they govern like the
        components (e.g. ``line_load``, :func:`calmberth.allowable.loads.line_load_heights`)
    """
    crit = {c: (getattr(criteria, f) if f else fender_allowable_deflection_m) for c, f in COMPONENTS.items()}
    fitted = _fit_and_govern(maxima, heights_m, crit, standard_limit_m, fit_form, extra_criteria)
    return ComputedTable(
        request_hash=request_hash, case_type=case_type, size=size, standard_limit_m=standard_limit_m,
        heights_m=[float(h) for h in heights_m], periods_s=[float(p) for p in periods_s],
        angles_deg=[float(a) for a in angles_deg], criteria=crit,
        maxima={c: np.asarray(maxima[c], float).tolist() for c in COMPONENTS},
        **fitted, provenance=provenance,
        line_tension_max_n=None if line_tension_max_n is None else np.asarray(line_tension_max_n, float).tolist(),
        maxima_standard_error=None if maxima_standard_error is None else {
            c: np.asarray(maxima_standard_error[c], float).tolist() for c in COMPONENTS},
        record_seeds=None if record_seeds is None else [int(x) for x in record_seeds],
    )


def refit(table: ComputedTable, fit_form: FitForm, ship: Ship | None = None) -> ComputedTable:
    """The same table with its maxima fitted by another form: what the solver gives with
    ``fit_form`` set to it, since the fit does not enter the simulation (the records and their
    maxima are the table's own).  The governing heights and the table follow; a line-load
    criterion the table was computed with governs as before.

    The loads at the allowable heights move with the table: with ``ship`` (the table's) they are
    recomputed from the table's per-cell loads; without it a table that has loads gets none.
    ``provenance["settings"]`` names the new form and ``provenance["refit_from"]`` the old one;
    ``request_hash`` stays that of the request whose records these are, so a refitted table is
    for comparison, not for a cache keyed by request.
    """
    extra = None
    criterion = (table.loads or {}).get("criterion") or {}
    if criterion.get("on"):
        extra = {"line_load": np.array([[math.inf if v is None else v for v in row] for row in criterion["heights_m"]])}
    maxima = {c: np.asarray(v, float) for c, v in table.maxima.items()}
    fitted = _fit_and_govern(maxima, np.asarray(table.heights_m, float), table.criteria, table.standard_limit_m,
                             fit_form, extra)
    prov = dict(table.provenance)
    settings = dict(prov.get("settings") or {})
    prov["refit_from"] = settings.get("fit_form")
    prov["settings"] = {**settings, "fit_form": fit_form}
    loads = None
    if table.loads is not None and ship is not None:
        cell = table.loads["per_cell"]
        loads = table_loads(ship=ship, heights_m=np.asarray(table.heights_m, float), table_m=fitted["table_m"],
                            line_tension_max_n=np.asarray(cell["line_tension_max_n"], float),
                            fender_deflection_m=np.asarray(cell["fender_deflection_max_m"], float),
                            fender_reaction_n=np.asarray(cell["fender_reaction_max_n"], float),
                            fender_energy_j=np.asarray(cell["fender_energy_max_j"], float),
                            line_share_limit=table.loads["line_share_limit"],
                            line_material=table.loads.get("line_material"))
        loads["criterion"] = criterion or {"on": False}
    return table.model_copy(update={**fitted, "provenance": prov, "loads": loads})


def _fit_and_govern(maxima: dict[str, np.ndarray], heights_m: np.ndarray, crit: dict[str, float | None],
                    standard_limit_m: float, fit_form: FitForm,
                    extra_criteria: dict[str, np.ndarray] | None) -> dict[str, Any]:
    """The fits, per-component heights, governing component and capped table of the maxima."""
    na, npd = np.asarray(maxima["surge"]).shape[:2]
    fits: dict[str, list[list[dict[str, Any]]]] = {}
    comps: dict[str, list[list[float | None]]] = {}
    beyond: dict[str, list[list[bool]]] = {}
    for c in COMPONENTS:
        fits[c], comps[c], beyond[c] = [], [], []
        for i in range(na):
            frow, crow, brow = [], [], []
            for j in range(npd):
                f = fit_maxima(heights_m, maxima[c][i, j], fit_form)
                h = height_at_criterion(f, crit[c])
                frow.append(f.as_dict())
                crow.append(None if h is None or not math.isfinite(h) else float(h))
                brow.append(h is not None and not math.isfinite(h))
            fits[c].append(frow)
            comps[c].append(crow)
            beyond[c].append(brow)
    gov_m: list[list[float | None]] = []
    gov_c: list[list[str | None]] = []
    table: list[list[float]] = []
    for i in range(na):
        gm, gc, tr = [], [], []
        for j in range(npd):
            per = {c: (math.inf if beyond[c][i][j] else comps[c][i][j]) for c in COMPONENTS if crit[c] is not None}
            for name, heights in (extra_criteria or {}).items():
                per[name] = float(heights[i][j])
            g, comp = governing(per)
            gm.append(None if not math.isfinite(g) else g)
            gc.append(comp if math.isfinite(g) else None)
            tr.append(table_value(g, standard_limit_m))
        gov_m.append(gm)
        gov_c.append(gc)
        table.append(tr)
    return {"fits": fits, "components": comps, "beyond_fit": beyond, "governing_m": gov_m,
            "governing_component": gov_c, "table_m": table}
