"""Refitting a computed table's maxima with another fit form gives what the solver gives with
that form: the fit does not enter the simulation."""

from __future__ import annotations

import pytest

from calmberth.allowable.request import SolverSettings, WaveGrid
from calmberth.allowable.sweep import compute_table
from calmberth.allowable.table import refit

from golden_cases import golden_hydro_cache, golden_table_request

FITTED = ("fits", "components", "beyond_fit", "governing_m", "governing_component", "table_m")


def _request(fit_form: str):
    req = golden_table_request("general_cargo", 10000)
    sv = SolverSettings(**{**req.solver.model_dump(), "fit_form": fit_form})
    # four heights, so that the three forms tell apart; few periods and angles keep it quick
    grid = WaveGrid(heights_m=(0.1, 0.2, 0.5, 0.7), periods_s=(8, 15), angles_deg=(30, 60))
    return req.model_copy(update={"solver": sv, "grid": grid})


@pytest.fixture(scope="module")
def tables():
    with golden_hydro_cache():
        return {f: compute_table(_request(f)) for f in ("quadratic_origin", "linear")}


def test_refit_gives_the_solvers_table_of_the_other_form(tables):
    ship = _request("linear").ship
    got = refit(tables["quadratic_origin"], "linear", ship=ship)
    want = tables["linear"]
    assert got.maxima == want.maxima  # the same records: the form did not enter the simulation
    for k in FITTED:
        assert getattr(got, k) == getattr(want, k), k
    # the loads at the allowable heights are recomputed for the new table, not copied (a table
    # whose loads at the allowable heights were lost gets them back)
    assert got.loads == want.loads
    q = tables["quadratic_origin"]
    lost = q.model_copy(update={"loads": {**q.loads, "at_allowable": None, "summary": None}})
    assert refit(lost, "linear", ship=ship).loads == want.loads
    assert got.provenance["settings"]["fit_form"] == "linear"
    assert got.provenance["refit_from"] == "quadratic_origin"


def test_the_forms_differ_on_these_maxima(tables):
    # otherwise the test above could not fail
    assert tables["quadratic_origin"].components != tables["linear"].components


def test_refit_to_its_own_form_changes_nothing(tables):
    t = tables["linear"]
    same = refit(t, "linear")
    for k in FITTED:
        assert getattr(same, k) == getattr(t, k), k


def test_without_the_ship_a_refitted_table_has_no_stale_loads(tables):
    assert tables["quadratic_origin"].loads is not None
    assert refit(tables["quadratic_origin"], "linear").loads is None
