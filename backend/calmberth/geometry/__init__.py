"""calmberth.geometry -- one job: turn catalogue particulars into a panel mesh of the hull.

Depends on: numpy, capytaine (mesh classes only), calmberth.constants. Used by: calmberth.hydrodynamics.

Coordinates: x forward along the ship, y to starboard (the quay side), z up; origin midship on
the waterline. SI units throughout ([m], [m^2], [m^3], [kg]).
"""
from calmberth.geometry.hull import (
    SEA_WATER_DENSITY_KG_M3,
    HullForm,
    HullParticulars,
    MeshResolution,
    PRODUCTION_RESOLUTION,
    TEST_RESOLUTION,
    first_irregular_frequency_rad_s,
    form_check,
    hull_form,
    hull_mesh,
    lid_mesh,
    mesh_hydrostatics,
    waterline_half_breadth,
)
from calmberth.geometry.catalogue_hulls import iter_catalogue_hulls, catalogue_hull

__all__ = [
    "SEA_WATER_DENSITY_KG_M3", "HullForm", "HullParticulars", "MeshResolution",
    "PRODUCTION_RESOLUTION", "TEST_RESOLUTION", "first_irregular_frequency_rad_s", "form_check",
    "hull_form", "hull_mesh", "lid_mesh", "mesh_hydrostatics", "waterline_half_breadth",
    "iter_catalogue_hulls", "catalogue_hull",
]
