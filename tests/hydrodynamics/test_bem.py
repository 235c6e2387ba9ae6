"""The fast hydrodynamic database: batched symmetric BEM, worker processes, progress, cancel.

Coarse mesh (288 hull panels), a few frequencies and angles: these tests pin the *method*
(the fast path gives the reference path's numbers); the production-mesh check of the same
comparison is benchmarks/bench_hydrodynamics.py -> benchmarks/results/hydrodynamics.json.
"""
import multiprocessing

import numpy as np
import pytest

from calmberth.geometry import TEST_RESOLUTION, HullParticulars, catalogue_hull
from calmberth.hydrodynamics import (DOF_NAMES, HydroSettings, compare_databases, compute_database,
                                     interpolate_frequencies, load_or_compute, open_water_body, wall_body)
from calmberth.hydrodynamics import database as db
from calmberth.hydrodynamics.bem import BodyGeometry, solve_batch
from calmberth.progress import Cancelled


def _hull(label):
    ship = catalogue_hull(label)
    p = HullParticulars.from_catalogue(ship, label)
    yw = p.B_m / 2 + ship["fender"]["height_mm"] / 1000.0 if ship.get("quay_reflection", 0.9) > 0 else None
    return ship, p, yw


def _settings(ship, yw, **kw):
    base = dict(water_depth_m=ship["water_depth_m"], wall_distance_m=yw, omegas_rad_s=(0.4, 0.9, 1.4),
                wave_angles_deg=(15.0, 60.0), resolution=TEST_RESOLUTION)
    return HydroSettings(**{**base, **kw})


@pytest.mark.parametrize("wall", [False, True], ids=["open_water", "quay_wall"])
def test_batched_solve_equals_capytaine_solve_problem_by_problem(wall):
    import capytaine as cpt

    ship, p, yw = _hull("general_cargo_10000")
    body = wall_body(p, TEST_RESOLUTION, yw) if wall else open_water_body(p, TEST_RESOLUTION)
    solver = db.make_solver("float64")
    omega, h = 0.8, ship["water_depth_m"]
    probs = [cpt.RadiationProblem(body=body, radiating_dof=d, omega=omega, water_depth=h, rho=1025.0) for d in DOF_NAMES]
    probs += [cpt.DiffractionProblem(body=body, wave_direction=b, omega=omega, water_depth=h, rho=1025.0) for b in (0.5, -0.5)]
    ref = [solver.solve(pb, _check_wavelength=False) for pb in probs]
    geo = BodyGeometry.of(body)
    f_ref = np.array([[r.forces[d] for r in ref] for d in geo.dof_names])
    rhs = np.stack([pb.boundary_condition for pb in probs], axis=1)
    sol = solve_batch(solver.engine.green_function, geo, float(probs[0].wavenumber), h, omega, 1025.0, rhs)
    # the same matrices and the same algebra, only the factorisation is split into the four
    # symmetry blocks: agreement to round-off
    assert np.abs(sol.forces - f_ref).max() < 1e-10 * np.abs(f_ref).max()
    assert np.abs(sol.sources - np.stack([r.sources for r in ref], axis=1)).max() < 1e-10 * np.abs(sol.sources).max()
    if wall:
        # every radiation problem of the mirrored pair is even about the wall: the two
        # wall-even blocks alone give it (round-off, 1e-12 observed)
        even = solve_batch(solver.engine.green_function, geo, float(probs[0].wavenumber), h, omega, 1025.0,
                           rhs[:, :6], wall_even=True)
        assert np.abs(even.forces - f_ref[:, :6]).max() < 1e-9 * np.abs(f_ref[:, :6]).max()


def test_one_influence_build_per_frequency(monkeypatch):
    # capytaine's own LU cache serves the problems of one frequency (the reference path), and the
    # batched path builds once per frequency too
    ship, p, yw = _hull("tanker_5000")
    s = _settings(ship, yw, omegas_rad_s=(0.5, 1.0), drift=False)
    import capytaine as cpt

    calls = []
    orig = cpt.Delhommeau.evaluate

    def counting(self, *a, **k):
        calls.append(k.get("wavenumber"))
        return orig(self, *a, **k)

    monkeypatch.setattr(cpt.Delhommeau, "evaluate", counting)
    for reference in (False, True):
        calls.clear()
        db._CONFIGS.clear()
        db._solve_configuration(p, s, True, reference=reference)
        finite = [k for k in calls if np.isfinite(float(k))]
        assert len(finite) == 2, (reference, calls)  # 6 radiation + 2x2 diffraction problems each


@pytest.mark.slow
@pytest.mark.parametrize("label", ["general_cargo_10000", "tanker_5000", "car_carrier_10000", "tanker_200000"])
def test_fast_database_equals_reference_within_1_percent(label):
    ship, p, yw = _hull(label)
    s = _settings(ship, yw)
    fast = compute_database(p, s, n_jobs=1)
    ref = compute_database(p, HydroSettings(**{**s.__dict__, "precision": "float64"}), n_jobs=1, reference=True)
    diff = compare_databases(fast, ref)
    # The brief's 1 % on every quantity (definitions: compare_databases). Observed about 1e-6
    # (single-precision Green function) and 2e-4 on the near-wall diffraction force: the warped
    # quads of the mesh make the face centres of the image 1-3 cm off a perfect mirror, so the
    # reference's two diffraction problems (theta, -theta) are not exact mirrors, while the wall-
    # even solve symmetrises them.
    for q in ("added_mass", "radiation_damping", "added_mass_inf", "excitation_force", "drift_force"):
        assert diff[q] < 0.01 or (q == "drift_force" and np.isnan(diff[q])), (q, diff)
    assert diff["added_mass"] < 1e-4 and diff["radiation_damping"] < 1e-4  # far below the 1 %
    assert sorted(fast.configuration.values) == sorted(ref.configuration.values)


def test_float32_green_function_changes_nothing_that_matters():
    ship, p, yw = _hull("general_cargo_10000")
    s = _settings(ship, yw, omegas_rad_s=(0.6, 1.2), wave_angles_deg=(30.0,))
    d32 = compute_database(p, s, n_jobs=1)
    d64 = compute_database(p, HydroSettings(**{**s.__dict__, "precision": "float64"}), n_jobs=1)
    diff = compare_databases(d32, d64)
    for q in ("added_mass", "radiation_damping", "added_mass_inf", "excitation_force", "drift_force"):
        assert diff[q] < 1e-4, (q, diff)  # observed 1e-7 - 1e-6


def test_added_mass_inf_is_reproducible():
    # capytaine 3.0's omega = inf fit is random (heave A_inf of this hull varied by +-5 % from
    # solve to solve); the deterministic fit gives the same bits every time
    ship, p, _ = _hull("general_cargo_10000")
    s = _settings(ship, None, omegas_rad_s=(0.8,), wave_angles_deg=(30.0,), drift=False)
    a = [db._Configuration(p, s, False).solve_infinite()["A_inf"] for _ in range(2)]
    assert np.array_equal(a[0], a[1])


@pytest.mark.slow
def test_worker_processes_give_the_serial_numbers_and_report_progress():
    ship, p, yw = _hull("tanker_5000")
    s = _settings(ship, yw)
    calls = []
    par = compute_database(p, s, n_jobs=2, progress=lambda d, n: calls.append((d, n)))
    ser = compute_database(p, s, n_jobs=1)
    total = 2 * (len(s.omegas_rad_s) + 1)  # frequencies (+ omega = inf) of both configurations
    assert calls == [(i, total) for i in range(1, total + 1)]
    # the same arithmetic in other processes; single-precision round-off differs with the thread
    # count of the solve (1 per worker here, the default in this process): ~1e-7 observed
    diff = compare_databases(par, ser)
    for q in ("added_mass", "radiation_damping", "added_mass_inf", "excitation_force", "drift_force"):
        assert diff[q] < 1e-5, (q, diff)
    assert not multiprocessing.active_children()  # the pool is gone


def test_progress_counts_bem_frequencies_over_configurations():
    ship, p, yw = _hull("general_cargo_10000")
    s = _settings(ship, yw, omegas_rad_s=(0.5, 1.0), wave_angles_deg=(30.0,), drift=False)
    calls = []
    compute_database(p, s, n_jobs=1, progress=lambda d, n: calls.append((d, n)))
    assert calls == [(i, 6) for i in range(1, 7)]  # 2 configurations x (2 frequencies + inf)


@pytest.mark.parametrize("n_jobs", [1, 2], ids=["serial", "workers"])
def test_cancel_stops_between_frequencies_and_caches_nothing(n_jobs, tmp_path, monkeypatch):
    monkeypatch.setenv("CALMBERTH_HYDRO_CACHE", str(tmp_path))
    ship, p, yw = _hull("general_cargo_10000")
    s = _settings(ship, yw, omegas_rad_s=tuple(np.linspace(0.3, 1.5, 8)), wave_angles_deg=(30.0,))
    done = []
    with pytest.raises(Cancelled):
        load_or_compute(p, s, n_jobs=n_jobs, progress=lambda d, n: done.append(d), cancelled=lambda: len(done) >= 2)
    total = 2 * (8 + 1)
    # stopped at the first poll after the second frequency: the queued frequencies never ran
    assert 2 <= len(done) < total
    assert not list(tmp_path.glob("hydro_*")) and not list(tmp_path.glob("*.tmp"))
    assert not multiprocessing.active_children()


def test_cancel_before_start():
    ship, p, _ = _hull("general_cargo_10000")
    with pytest.raises(Cancelled):
        compute_database(p, _settings(ship, None), cancelled=lambda: True)


def test_interpolated_frequencies_are_exact_at_the_bem_frequencies():
    ship, p, _ = _hull("general_cargo_10000")
    out = (0.4, 0.6, 0.8, 1.0, 1.2)
    s = _settings(ship, None, omegas_rad_s=out, bem_omegas_rad_s=(0.4, 0.8, 1.2), wave_angles_deg=(30.0,))
    direct = compute_database(p, HydroSettings(**{**s.__dict__, "bem_omegas_rad_s": None}), n_jobs=1)
    interp = compute_database(p, s, n_jobs=1)
    for i in (0, 2, 4):  # solved: same numbers as the direct database
        for v in ("added_mass", "radiation_damping", "excitation_force_re", "drift_force"):
            np.testing.assert_allclose(interp[v].isel(omega=i), direct[v].isel(omega=i), rtol=1e-12,
                                       atol=1e-12 * float(np.abs(direct[v]).max()))
    np.testing.assert_allclose(interp.wavenumber, direct.wavenumber, rtol=1e-12)
    # between them: interpolated, close but not equal (coarse 0.4 rad/s steps here)
    assert 0 < compare_databases(interp, direct)["added_mass"] < 0.2


def test_bem_frequencies_are_checked():
    ship, p, _ = _hull("general_cargo_10000")
    with pytest.raises(ValueError, match="span"):
        db.bem_frequencies_rad_s(_settings(ship, None, bem_omegas_rad_s=(0.5, 1.4)))
    with pytest.raises(ValueError, match="increasing"):
        db.bem_frequencies_rad_s(_settings(ship, None, bem_omegas_rad_s=(1.4, 0.4)))
    with pytest.raises(ValueError, match="near-field"):
        db.bem_frequencies_rad_s(_settings(ship, None, bem_omegas_rad_s=(0.4, 1.4), drift_model="near_field_wall"))
    assert db.bem_frequencies_rad_s(_settings(ship, None)) == (0.4, 0.9, 1.4)


def test_interpolation_of_a_smooth_complex_function():
    x = np.linspace(0.1, 2.0, 20)
    f = lambda w: (np.exp(-w) * np.exp(1j * 2 * w))[:, None] * np.ones(3)  # noqa: E731
    xn = np.linspace(0.1, 2.0, 77)
    # PCHIP's slopes are only second-order accurate: error ~ h^2 |f''| / 8 ~ 5e-3 for h = 0.1
    assert np.abs(interpolate_frequencies(x, f(x), xn) - f(xn)).max() < 5e-3
    assert np.abs(interpolate_frequencies(x, f(x), x) - f(x)).max() < 1e-15  # exact at the nodes


def test_compare_databases_measures_what_the_docs_say():
    ship, p, yw = _hull("general_cargo_10000")
    ds = compute_database(p, _settings(ship, yw, omegas_rad_s=(0.6, 1.0), wave_angles_deg=(30.0,), drift=False), n_jobs=1)
    assert compare_databases(ds, ds)["added_mass"] == 0.0
    other = ds.copy(deep=True)
    a = other["added_mass"].values
    i = DOF_NAMES.index("Heave")
    peak = np.abs(a[1, :, i, i]).max()  # quay wall, heave peak over frequencies
    a[1, 0, i, i] += 0.02 * peak
    other["added_mass"].values[:] = a
    diff = compare_databases(other, ds)
    assert abs(diff["by_configuration"]["quay_wall"]["added_mass"] - 0.02) < 1e-12
    assert diff["by_configuration"]["open_water"]["added_mass"] == 0.0


@pytest.mark.slow
def test_adaptive_bem_grid_interpolates_where_smooth():
    import ast

    ship, p, _ = _hull("general_cargo_10000")
    s = _settings(ship, None, omegas_rad_s=tuple(np.round(np.linspace(0.2, 0.45, 21), 6)), wave_angles_deg=(30.0,))
    direct = compute_database(p, s, n_jobs=1)
    adaptive = compute_database(p, HydroSettings(**{**s.__dict__, "bem_tolerance": 0.01}), n_jobs=1)
    solved = ast.literal_eval(adaptive.attrs["bem_omegas_rad_s"])["open_water"]
    assert len(solved) < 21  # smooth here (long waves, below roll resonance): some interpolated
    diff = compare_databases(adaptive, direct)
    # the 1 % is checked at each interval's midpoint; elsewhere in the interval the error is
    # of the same size (observed 0.14 % on A, B, F, 19 of 21 frequencies solved); the drift,
    # quadratic in the motions, observed 0.8 %, up to twice the tolerance allowed
    for q in ("added_mass", "radiation_damping", "excitation_force"):
        assert diff[q] < 0.01, (q, diff)
    assert diff["drift_force"] < 0.025, diff
