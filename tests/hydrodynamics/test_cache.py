"""The hydrodynamic cache: its key is a storage format, and stored databases stay readable.

Renaming a field of HullParticulars or HydroSettings (issue 10: one vocabulary for the
particulars, one ``drift_model``) must not move the key of a database already on disk, nor
make an older file unreadable.
"""
import dataclasses
from pathlib import Path

import xarray as xr

from calmberth.allowable.request import SolverSettings, catalogue_request
from calmberth.allowable.sweep import table_hydro_inputs
from calmberth.geometry import HullParticulars
from calmberth.hydrodynamics import cache as hydro_cache
from calmberth.hydrodynamics.database import HydroSettings
from calmberth.validation import SUBSET

VALIDATION_DATA = Path(__file__).resolve().parents[1] / "data" / "validation" / "hydro"


def test_key_of_every_committed_validation_database_is_unchanged():
    # the files were written (and named by their key) before the renames: each case's key
    # must still name one of them
    stored = {f.stem for f in VALIDATION_DATA.glob("hydro_*.nc")}
    for t, s in SUBSET:
        p, hs = table_hydro_inputs(catalogue_request(t, s, solver=SolverSettings()))
        assert f"hydro_{hydro_cache.cache_key(p, hs)}" in stored, (t, s)


def test_key_names_map_only_current_fields_to_former_names():
    fields = {f.name for cls in (HullParticulars, HydroSettings) for f in dataclasses.fields(cls)}
    assert set(hydro_cache.KEY_NAMES) <= fields
    assert set(hydro_cache.KEY_VALUES) <= fields
    # a former name must not be a current field too, or two fields would hash alike
    assert not set(hydro_cache.KEY_NAMES.values()) & fields


def test_key_still_tells_drift_models_apart():
    p, hs = table_hydro_inputs(catalogue_request("general_cargo", 10000, solver=SolverSettings()))
    near = dataclasses.replace(hs, drift_model="near_field_wall")
    assert hydro_cache.cache_key(p, hs) != hydro_cache.cache_key(p, near)


def test_database_written_before_the_coordinate_rename_reads_with_wave_direction_deg(tmp_path):
    p, hs = table_hydro_inputs(catalogue_request(*SUBSET[0], solver=SolverSettings()))
    src = VALIDATION_DATA / f"hydro_{hydro_cache.cache_key(p, hs)}.nc"
    with xr.open_dataset(src, engine=hydro_cache.netcdf_engine()) as raw:
        raw = raw.load()
    assert "wave_direction" in raw.dims  # the committed file is of the old format
    (tmp_path / src.name).write_bytes(src.read_bytes())
    ds = hydro_cache.load_or_compute(p, hs, directory=tmp_path)  # read, not recomputed
    assert sorted(f.name for f in tmp_path.iterdir()) == [src.name]
    assert "wave_direction_deg" in ds.dims and "wave_direction" not in ds.dims
    assert ds["wave_direction_deg"].attrs["units"] == "deg"
    xr.testing.assert_identical(ds["excitation_force_re"].rename(wave_direction_deg="wave_direction"),
                                raw["excitation_force_re"])


def test_lid_station_step_enters_the_key_only_away_from_its_default():
    # the lid on every hull station is how every stored database was computed: the field is
    # left out of the key there (inside the nested mesh resolution), and a coarser lid is a new key
    p, hs = table_hydro_inputs(catalogue_request("general_cargo", 10000, solver=SolverSettings()))
    assert hs.resolution.lid_station_step == 1
    every = dataclasses.replace(hs, resolution=dataclasses.replace(hs.resolution, lid_station_step=1))
    coarse = dataclasses.replace(hs, resolution=dataclasses.replace(hs.resolution, lid_station_step=2))
    assert "lid_station_step" not in hydro_cache._as_keyed(hs)["resolution"]
    assert hydro_cache._as_keyed(coarse)["resolution"]["lid_station_step"] == 2
    assert hydro_cache.cache_key(p, every) == hydro_cache.cache_key(p, hs)
    assert hydro_cache.cache_key(p, coarse) != hydro_cache.cache_key(p, hs)
