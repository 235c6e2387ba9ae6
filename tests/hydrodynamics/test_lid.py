"""The interior lid only above a fraction of the first irregular frequency (issue 11, a speed option).

Coarse mesh (288 hull panels + lid), general cargo 10,000 DWT at its quay: the option must drop
the lid exactly where it says, leave every frequency above untouched (bit for bit: the same
configuration solves them), change the low band by less than the 1 % of issue 11, and leave the
cache key of the default unchanged (the stored databases were computed with the lid everywhere).
The production-mesh measurement is benchmarks/bem_options.py -> benchmarks/results/bem_options.json.
"""
import dataclasses

import numpy as np
import pytest
from calmberth.geometry import TEST_RESOLUTION, HullParticulars, catalogue_hull, first_irregular_frequency_rad_s
from calmberth.hydrodynamics import HydroSettings, compare_databases, compute_database
from calmberth.hydrodynamics.cache import cache_key


def _case():
    ship = catalogue_hull("general_cargo_10000")
    p = HullParticulars.from_catalogue(ship, "general_cargo_10000")
    yw = p.B_m / 2 + ship["fender"]["height_mm"] / 1000.0
    w_irr = first_irregular_frequency_rad_s(p)  # 1.62 rad/s
    # two frequencies below 0.3 omega_irr, two above
    s = HydroSettings(water_depth_m=ship["water_depth_m"], wall_distance_m=yw,
                      omegas_rad_s=(0.2, 0.4, 0.6, 1.0), wave_angles_deg=(30.0, 60.0), resolution=TEST_RESOLUTION)
    return p, s, w_irr


def test_lid_is_dropped_only_below_the_ratio():
    p, s, w_irr = _case()
    fast = dataclasses.replace(s, lid_from_irregular_ratio=0.3)
    assert [fast.lid_at(p, w) for w in s.omegas_rad_s] == [w >= 0.3 * w_irr for w in s.omegas_rad_s] \
        == [False, False, True, True]
    assert fast.lid_at(p, np.inf)  # A_inf keeps the lid
    assert all(s.lid_at(p, w) for w in s.omegas_rad_s)  # default: the lid everywhere


@pytest.mark.slow
def test_database_without_the_lid_below_the_ratio_is_within_one_percent():
    p, s, _ = _case()
    ref = compute_database(p, s, n_jobs=1)
    fast = compute_database(p, dataclasses.replace(s, lid_from_irregular_ratio=0.3), n_jobs=1)
    low = fast.omega.values < 0.5
    for var in ("added_mass", "radiation_damping", "excitation_force_re", "excitation_force_im"):
        # the frequencies above the ratio are solved by the same configuration as before
        np.testing.assert_array_equal(fast[var].values[:, ~low], ref[var].values[:, ~low])
        # and the option does act below it
        assert not np.array_equal(fast[var].values[:, low], ref[var].values[:, low]), var
    np.testing.assert_array_equal(fast.added_mass_inf.values, ref.added_mass_inf.values)
    diff = compare_databases(fast, ref)
    # Issue 11's "same results within 1 %" (errors as compare_databases scales them). Observed on
    # this coarse mesh 0.07-0.6 %; on the production mesh 0.4 % at 0.3 omega_irr
    # (benchmarks/results/bem_options.json).
    for q in ("added_mass", "radiation_damping", "excitation_force", "drift_force"):
        assert diff[q] < 0.01 or (q == "drift_force" and np.isnan(diff[q])), (q, diff)
    assert "upwards; the hull alone below" in fast.attrs["irregular_frequencies"]
    assert ref.attrs["irregular_frequencies"] == "removed with an interior lid on z = 0"


def test_cache_key_of_the_default_is_unchanged_and_the_option_has_its_own():
    p, s, _ = _case()
    # the default is left out of the key (cache.KEY_OMITTED_AT): test_cache.py finds every
    # committed database under its old key; the option's values each have their own
    assert cache_key(p, s) != cache_key(p, dataclasses.replace(s, lid_from_irregular_ratio=0.3))
    assert cache_key(p, dataclasses.replace(s, lid_from_irregular_ratio=0.3)) != \
        cache_key(p, dataclasses.replace(s, lid_from_irregular_ratio=0.25))


@pytest.mark.parametrize("bad", [0.0, -0.1, 1.5])
def test_bad_ratio_is_refused_naming_the_field(bad):
    p, s, _ = _case()
    with pytest.raises(ValueError, match="lid_from_irregular_ratio"):
        dataclasses.replace(s, lid_from_irregular_ratio=bad)
