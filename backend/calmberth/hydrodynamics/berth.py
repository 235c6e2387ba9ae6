"""Catalogue adapter: settings and database of a catalogue ship at its TN-779 berth."""
from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import xarray as xr

from calmberth.geometry import HullParticulars, MeshResolution, PRODUCTION_RESOLUTION
from calmberth.hydrodynamics.cache import load_or_compute
from calmberth.hydrodynamics.database import HydroSettings, default_frequencies_rad_s, with_reflection


def wall_distance_m(B_m: float, fender_height_m: float) -> float:
    """Centre plane to quay wall [m]: half beam plus the fender height (ship at rest against
    uncompressed fenders, TN-779 Appendix B.1 fender heights)."""
    return B_m / 2.0 + fender_height_m


def berth_settings(ship: Mapping[str, Any], resolution: MeshResolution = PRODUCTION_RESOLUTION,
                   n_omega: int = 24, **overrides) -> tuple[HullParticulars, HydroSettings, float]:
    """Particulars, settings and reflection coefficient for a ships.json entry.

    Returns
    -------
    (HullParticulars, HydroSettings, reflection_coefficient [-])
    """
    p = HullParticulars.from_catalogue(ship)
    R = float(ship.get("quay_reflection", 0.9))
    yw = wall_distance_m(p.B_m, float(ship["fender"]["height_mm"]) / 1000.0) if R > 0 else None
    kw = dict(water_depth_m=float(ship["water_depth_m"]), wall_distance_m=yw,
              omegas_rad_s=default_frequencies_rad_s(p, resolution, n_omega, float(ship["water_depth_m"])), resolution=resolution)
    kw.update(overrides)
    return p, HydroSettings(**kw), R


def hydrodynamic_database(ship: Mapping[str, Any], resolution: MeshResolution = PRODUCTION_RESOLUTION,
                          **overrides) -> xr.Dataset:
    """Cached, reflection-blended hydrodynamic database of a catalogue ship at its berth."""
    p, s, R = berth_settings(ship, resolution, **overrides)
    return with_reflection(load_or_compute(p, s), R)
