"""Geometry: the parametric mesh reproduces the catalogue volume and waterplane (no BEM)."""
import math

import pytest

from calmberth.geometry import (HullParticulars, PRODUCTION_RESOLUTION, TEST_RESOLUTION, catalogue_hull,
                                form_check, hull_form, hull_mesh, iter_catalogue_hulls, lid_mesh)

HULLS = list(iter_catalogue_hulls())


def test_catalogue_has_36_hulls():
    assert len(HULLS) == 36


@pytest.mark.parametrize("label,ship", HULLS, ids=[h[0] for h in HULLS])
def test_mesh_volume_and_waterplane_within_2_percent(label, ship):
    p = HullParticulars.from_catalogue(ship, label)
    r = form_check(p, PRODUCTION_RESOLUTION)
    # 2 %: the brief's acceptance limit; chords of the curved bilge and waterline make the
    # panel hull slightly smaller than the analytic one (about -0.6 % volume, -0.1 % area)
    assert abs(r["volume_error"]) < 0.02
    assert abs(r["waterplane_error"]) < 0.02
    # the analytic form hits Cb and Cw exactly (float round-off only)
    f = hull_form(p)
    cw = f.parallel_body_fraction + (1 - f.parallel_body_fraction) * f.waterline_exponent / (f.waterline_exponent + 1)
    assert math.isclose(cw, p.Cw, rel_tol=1e-9)
    assert math.isclose(cw * f.section_exponent / (f.section_exponent + 1), p.Cb, rel_tol=1e-9)


def test_coarse_test_mesh_also_within_2_percent():
    # the BEM tests use the coarse mesh; it must still be a fair model of the hull
    for label, ship in HULLS:
        r = form_check(HullParticulars.from_catalogue(ship), TEST_RESOLUTION)
        assert abs(r["volume_error"]) < 0.02 and abs(r["waterplane_error"]) < 0.02, label


def test_printed_displacement_mismatches_are_reported():
    # the note's known misprints: printed displacement far from L B d Cb 1.025
    for label in ("tanker_50000", "tanker_100000", "container_30000", "container_50000"):
        p = HullParticulars.from_catalogue(catalogue_hull(label))
        assert p.printed_displacement_mismatch() > 0.25
    p = HullParticulars.from_catalogue(catalogue_hull("general_cargo_10000"))
    assert abs(p.printed_displacement_mismatch()) < 0.01  # an ordinary hull agrees within 1 %


def test_mesh_symmetric_form_and_lid():
    p = HullParticulars.from_catalogue(catalogue_hull("tanker_10000"))
    m = hull_mesh(p, TEST_RESOLUTION, symmetric=True)
    assert m.nb_faces == TEST_RESOLUTION.hull_panels
    lid = lid_mesh(p, TEST_RESOLUTION)
    assert lid.nb_faces > 0 and abs(lid.vertices[:, 2]).max() < 1e-12
    # normals point out of the hull: the keel panels face down
    mm = m.merged()
    assert (mm.faces_normals[mm.faces_centers[:, 2] < -0.9 * p.draft_m, 2] < 0).all()


def test_from_catalogue_accepts_objects():
    ship = catalogue_hull("container_20000")

    class Obj:
        pass

    o = Obj()
    for k, v in ship.items():
        setattr(o, k, v)
    assert HullParticulars.from_catalogue(o) == HullParticulars.from_catalogue(ship)


@pytest.mark.parametrize("label,ship", HULLS[::7], ids=[h[0] for h in HULLS[::7]])
def test_hull_is_fore_aft_and_port_starboard_symmetric(label, ship):
    # The BEM solves on a quarter of the hull (nested mirror symmetries, calmberth.hydrodynamics.bem):
    # valid only if the form is symmetric about midship and the centre plane, ends included.
    import numpy as np

    from calmberth.geometry import waterline_half_breadth

    p = HullParticulars.from_catalogue(ship)
    x = np.linspace(0.0, p.L_pp_m / 2, 101)
    assert np.array_equal(waterline_half_breadth(x, p), waterline_half_breadth(-x, p))
    v = hull_mesh(p, TEST_RESOLUTION, symmetric=True).merged().vertices
    key = {tuple(np.round(r, 6)) for r in v}
    for sx, sy in ((-1, 1), (1, -1), (-1, -1)):
        assert {tuple(np.round(r * (sx, sy, 1), 6)) for r in v} == key



@pytest.mark.parametrize("step,nb", [(1, 3), (2, 3), (2, 2), (3, 1)])
def test_lid_on_every_kth_hull_station_lies_inside_the_waterline(step, nb):
    import dataclasses

    import numpy as np

    from calmberth.geometry import mesh_hydrostatics
    from calmberth.geometry.hull import waterline_half_breadth

    p = HullParticulars.from_catalogue(catalogue_hull("car_carrier_10000"))
    res = dataclasses.replace(PRODUCTION_RESOLUTION, lid_station_step=step, n_lid_breadth=nb)
    hull, lid = hull_mesh(p, res), lid_mesh(p, res)
    stations = np.unique(np.round(hull.vertices[np.abs(hull.vertices[:, 2]) < 1e-9, 0], 9))
    lid_x = np.unique(np.round(lid.vertices[:, 0], 9))
    # the lid's stations are every k-th hull station of each half, stem and midship included
    half = stations[stations <= 0]
    assert set(lid_x[lid_x <= 0]) == set(half[::step]) | {half[-1]}
    assert set(lid_x) <= set(stations)
    n_half = PRODUCTION_RESOLUTION.n_length // 2
    assert lid.nb_faces == 4 * nb * len(range(0, n_half, step))
    # inside the hull: no lid vertex beyond the waterline's half breadth at its station
    bw = waterline_half_breadth(-np.abs(lid.vertices[:, 0]), p, hull_form(p))
    assert (np.abs(lid.vertices[:, 1]) <= bw + 1e-9).all()
    # and it covers the waterplane: its corners lie on hull waterline vertices, so only the
    # chords over the skipped stations of the ends are left open (0.1 % of the area at k = 1
    # from the 1e-3 shrink; under 2 % at k = 3)
    ratio = lid.faces_areas.sum() / mesh_hydrostatics(hull)["waterplane_area_m2"]
    assert 0.98 < ratio <= 1.0, ratio


def test_lid_station_step_below_one_is_refused():
    from calmberth.geometry.hull import lid_quarter_vertices_faces

    with pytest.raises(ValueError, match="station_step"):
        lid_quarter_vertices_faces(HullParticulars.from_catalogue(catalogue_hull("tanker_1000")), 36, 3, 0)
