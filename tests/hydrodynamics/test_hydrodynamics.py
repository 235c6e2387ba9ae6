"""Hydrodynamics: image-method forms, damping/retardation, drift near vs far field, cache."""
import numpy as np
import pytest

from calmberth.geometry import TEST_RESOLUTION, HullParticulars, catalogue_hull
from calmberth.hydrodynamics import (HydroSettings, check_frequency_grid, compute_database,
                                     default_frequencies_rad_s,
                                     load_or_compute, retardation_function, with_reflection)
from calmberth.hydrodynamics import cache as hydro_cache
from calmberth.hydrodynamics.database import _solve_configuration, far_field_drift_open_water

SHIP = catalogue_hull("general_cargo_10000")
P = HullParticulars.from_catalogue(SHIP, "general_cargo_10000")
YW = P.B_m / 2 + SHIP["fender"]["height_mm"] / 1000.0


def _rel(a, b):
    """Largest difference relative to the largest magnitude of the reference."""
    return float(np.max(np.abs(a - b)) / np.max(np.abs(b)))


def test_image_method_two_forms_agree():
    kw = dict(water_depth_m=SHIP["water_depth_m"], wall_distance_m=YW, omegas_rad_s=(0.5, 0.9),
              wave_angles_deg=(30.0, 60.0), resolution=TEST_RESOLUTION, drift=False)
    sym = _solve_configuration(P, HydroSettings(form="symmetric", **kw), wall=True)
    exp = _solve_configuration(P, HydroSettings(form="explicit", **kw), wall=True)
    # 3 % of the largest entry: both forms use the same panels and physics; they differ in how
    # capytaine assembles and solves (block-circulant symmetric/antisymmetric split vs one dense
    # system, pair force / 2 vs real-hull integration). Observed: A within 0.5 %, B within 2.1 %
    # (worst at 0.5 rad/s, where B is small and the coarse mesh's noise is relatively largest)
    for key in ("A", "B"):
        for iw in range(2):
            assert _rel(sym[key][iw], exp[key][iw]) < 0.03
    assert _rel(sym["FK"] + sym["FD"], exp["FK"] + exp["FD"]) < 0.03
    # A_inf: the same 3 %. (It was 10 % while capytaine's omega = inf fit was random -- pitch
    # differed by 2.4 % in one run and 5.9 % in another; the deterministic fit of
    # database.infinite_frequency_green_function gives 0.2 %.)
    assert _rel(sym["A_inf"], exp["A_inf"]) < 0.03


def test_wall_changes_the_answer_and_reflection_blend_limits():
    s = HydroSettings(water_depth_m=SHIP["water_depth_m"], wall_distance_m=YW, omegas_rad_s=(0.6,),
                      wave_angles_deg=(45.0,), resolution=TEST_RESOLUTION, drift=False)
    ds = compute_database(P, s)
    r0, r1 = with_reflection(ds, 0.0), with_reflection(ds, 1.0)
    xr_open = ds.sel(configuration="open_water")
    assert np.allclose(r0.added_mass, xr_open.added_mass)
    assert np.allclose(r1.added_mass, ds.sel(configuration="quay_wall").added_mass)
    # the wall must matter for sway (a 10 % change is far above solver noise of ~0.5 %)
    a_o = float(r0.added_mass.sel(influenced_dof="Sway", radiating_dof="Sway")[0])
    a_w = float(r1.added_mass.sel(influenced_dof="Sway", radiating_dof="Sway")[0])
    assert abs(a_w - a_o) / a_o > 0.1
    r09 = with_reflection(ds, 0.9)
    assert np.allclose(r09.added_mass, r0.added_mass + 0.9 * (r1.added_mass - r0.added_mass))


@pytest.mark.slow
def test_damping_decays_and_retardation_converges_and_is_passive():
    # open water, deep enough to be a clean reference; grid up to lambda ~ 3 panel lengths
    omegas = tuple(np.round(np.linspace(0.1, 2.6, 26), 4))
    s = HydroSettings(water_depth_m=SHIP["water_depth_m"], wall_distance_m=None, omegas_rad_s=omegas,
                      wave_angles_deg=(30.0,), resolution=TEST_RESOLUTION, drift=False)
    ds = with_reflection(compute_database(P, s), 0.0)
    rep = check_frequency_grid(ds)
    for dof in ("Heave", "Pitch"):
        # damping has fallen to below 15 % of its peak at the top of the grid: the neglected tail
        # of the cosine transform is then a small part of K(t). Surge/sway/yaw damping of a
        # slender hull peaks late and is not decayed at any grid this coarse mesh can carry
        # (surge tail ratio 0.5 here); their K(t) is checked by the refinement test below.
        assert rep[dof]["damping_tail_ratio"] < 0.15, (dof, rep[dof])
    for dof in ("Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"):
        # halving the grid changes K(t) by less than 10 % of its peak (piecewise-linear B with
        # exact segment integrals; the remaining change is the interpolation of B's peaks)
        assert rep[dof]["k_change_refinement"] < 0.10, (dof, rep[dof])
        # passivity: diagonal damping >= 0 up to 1e-3 of its peak (BEM round-off), inside the
        # mesh's validity range (wavelength >= 6 panel lengths); beyond it this coarse mesh gives
        # B < 0 (heave -6 % of peak at 2.4 rad/s), which is why production grids stop there
        b = ds.radiation_damping.sel(influenced_dof=dof, radiating_dof=dof)
        valid = b.omega <= default_frequencies_rad_s(P, TEST_RESOLUTION)[-1]
        assert float(b[valid].min()) > -1e-3 * float(np.abs(b).max()), dof


def test_retardation_function_of_known_damping():
    # B = exp(-w^2) -> K(t) = (2/pi) (sqrt(pi)/2) exp(-t^2/4); the grid to w = 6 is converged
    w = np.linspace(1e-4, 6.0, 600)
    t = np.linspace(0.0, 5.0, 11)
    k = retardation_function(w, np.exp(-w ** 2), t)
    exact = (2 / np.pi) * (np.sqrt(np.pi) / 2) * np.exp(-t ** 2 / 4)
    # 1e-3: error of piecewise-linear B on a 0.01 rad/s grid (B(0) = 0 is prepended by design,
    # so the grid starts at 1e-4 rad/s to make that slice negligible)
    assert np.max(np.abs(k - exact)) < 1e-3


@pytest.mark.parametrize("free_floating", [False, True])
def test_open_water_near_field_drift_matches_far_field(free_floating):
    s = HydroSettings(water_depth_m=np.inf, wall_distance_m=None, omegas_rad_s=(0.8, 1.1),
                      wave_angles_deg=(30.0, 60.0), resolution=TEST_RESOLUTION, free_floating=free_floating,
                      drift_model="near_field_wall")
    r = _solve_configuration(P, s, wall=False)
    near = r["drift"]
    far = far_field_drift_open_water(r, s)
    # Tolerance 35 % of the largest component (per force type): the near-field pressure
    # integration converges slowly with constant panels (velocities at panel centres, waterline
    # elevation at the hull edge); on this 288-panel mesh sway differs by up to ~30 %, and the
    # difference shrinks with refinement (25 % -> 18 % at 1536 panels, see the design doc).
    # The far field (Maruo, capytaine) is the more accurate reference in open water.
    for c in (0, 1):  # surge, sway forces
        assert np.max(np.abs(near[..., c] - far[..., c])) < 0.35 * np.max(np.abs(far[..., :2]))
    # yaw moment: same tolerance on its own scale
    assert np.max(np.abs(near[..., 2] - far[..., 2])) < 0.45 * np.max(np.abs(far[..., 2]))
    # the sign of the dominant sway drift is right: waves push the ship towards +y
    assert (near[..., 1] > 0).all() and (far[..., 1] > 0).all()


def test_cache_reuses_and_keys_on_inputs(tmp_path):
    s = HydroSettings(water_depth_m=SHIP["water_depth_m"], wall_distance_m=None, omegas_rad_s=(0.7,),
                      wave_angles_deg=(30.0,), resolution=TEST_RESOLUTION, drift=False)
    ds1 = load_or_compute(P, s, directory=tmp_path)  # an explicit directory
    files = list(tmp_path.glob("hydro_*.nc"))
    assert len(files) == 1
    with hydro_cache.configured(tmp_path):  # the directory the application configured
        ds2 = load_or_compute(P, s)
    assert np.allclose(ds1.added_mass.values, ds2.added_mass.values)
    assert ds2.attrs["capytaine_version"] == "3.0.0"
    assert ds2.omega.attrs["units"] == "rad/s"
    load_or_compute(P, HydroSettings(**{**s.__dict__, "water_depth_m": 20.0}), directory=tmp_path)
    assert len(list(tmp_path.glob("hydro_*.nc"))) == 2


def test_cache_directory_is_explicit_or_configured(tmp_path):
    """The core reads no environment: the directory is a parameter, or what the edge configured."""
    assert hydro_cache.cache_dir(tmp_path / "a") == tmp_path / "a"
    before = hydro_cache.cache_dir()
    with hydro_cache.configured(tmp_path / "b") as d:
        assert d == tmp_path / "b" and hydro_cache.cache_dir() == d and d.is_dir()
        assert hydro_cache.cache_dir(tmp_path / "c") == tmp_path / "c"  # the parameter wins
    assert hydro_cache.cache_dir() == before
