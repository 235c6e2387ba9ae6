"""The TN-779 reference catalogue: completeness, validation, queries, errata."""

import pytest
from pydantic import ValidationError

from calmberth.catalogue import CASE_TYPES, AllowableHeightTable, Ship, UnknownShipError, load_catalogue


@pytest.fixture(scope="module")
def cat():
    return load_catalogue()


def test_appendix_a_has_36_hulls_and_40_cases(cat):
    assert sum(len(t.ships) for t in cat.ship_types.values()) == 36
    assert len(cat.cases) == 40
    assert len(cat.published_tables) == 40
    assert set(CASE_TYPES) == {t for t, _ in cat.cases}


def test_container_cases_share_the_hull(cat):
    lolo = cat.case("container_lolo", 30000)
    roro = cat.case("container_roro_side", 30000)
    assert lolo.ship == roro.ship
    assert lolo.criteria_keys != roro.criteria_keys


def test_tn779_table2_size_classes(cat):
    # Table 2: tanker 1,000 DWT is the only small ship; 100,000 DWT and above are very large.
    assert cat.case("tanker", 1000).ship.size_class.value == "small"
    assert cat.case("tanker", 1000).ship.standard_limit_m == 0.3
    assert cat.case("general_cargo", 100000).ship.standard_limit_m == 1.5
    assert cat.case("ore_carrier", 50000).ship.standard_limit_m == 0.5


def test_published_tables_respect_their_cap_except_flagged_errata(cat):
    for (t, size), table in cat.published_tables.items():
        cap = cat.case(t, size).ship.standard_limit_m
        flagged = {(e.angle_deg, e.period_s) for e in table.errata}
        for a, row in zip(table.angles_deg, table.heights_m):
            for p, v in zip(table.periods_s, row):
                if v is None or v > cap + 1e-9:
                    assert (a, p) in flagged, f"{t} {size} {a} deg {p} s = {v} is neither valid nor flagged"


def test_errata_are_flagged_not_corrected(cat):
    t = cat.published_table("grain_carrier", 40000)
    assert t.heights_m[t.angles_deg.index(15)][t.periods_s.index(4)] == 0.53  # as printed
    assert t.corrected().heights_m[0][0] == 0.5
    assert len(t.corrected().errata) == 1  # still listed after correction
    lolo = cat.published_table("container_lolo", 50000)
    assert lolo.heights_m[3][0] == 0.0 and lolo.corrected().heights_m[3][0] == 0.5


def test_tanker_1000_uncomputed_cells_are_none(cat):
    t = cat.published_table("tanker", 1000)
    assert t.heights_m[0][-1] is None and t.heights_m[1][-1] is None


def test_table1_criteria(cat):
    gc = cat.criteria_set("general_cargo")
    assert (gc.surge_m, gc.sway_m, gc.heave_m, gc.roll_deg, gc.pitch_deg, gc.yaw_deg) == (1.0, 0.75, 0.5, 2.5, 1.0, 1.5)
    assert cat.criteria_set("container_lolo").roll_deg is None
    assert cat.case("tanker", 5000).criteria_keys == ("tanker_coastal", "tanker_ocean")


@pytest.mark.parametrize("call,field", [
    (lambda c: c.case("submarine", 1000), "ship_type"),
    (lambda c: c.case("tanker", 4000), "size"),
    (lambda c: c.criteria_set("nope"), "criteria"),
])
def test_unknown_ship_names_the_field(cat, call, field):
    with pytest.raises(UnknownShipError) as e:
        call(cat)
    assert e.value.field == field
    assert "1000" in str(e.value) or "known" in str(e.value) or "sizes" in str(e.value)


def test_sizes_queryable_by_type(cat):
    assert cat.sizes("tanker") == [1000, 3000, 5000, 10000, 30000, 50000, 100000, 150000, 200000]


def test_user_ship_same_fields_validated(cat):
    data = cat.case("general_cargo", 10000).ship.model_dump()
    Ship.model_validate(data)
    with pytest.raises(ValidationError, match="draft_m"):
        Ship.model_validate({**data, "draft_m": 20.0})  # deeper than the water
    with pytest.raises(ValidationError, match="GM_m"):
        Ship.model_validate({**data, "GM_m": -1.0})
    with pytest.raises(ValidationError):
        Ship.model_validate({**data, "B_m": float("nan")})


def test_user_table_validated():
    ok = dict(source="user", periods_s=[4, 8], angles_deg=[30, 60], heights_m=[[0.5, 0.3], [0.4, 0.2]])
    AllowableHeightTable(**ok)
    with pytest.raises(ValidationError, match="heights must be finite and >= 0"):
        AllowableHeightTable(**{**ok, "heights_m": [[0.5, -0.3], [0.4, 0.2]]})
    with pytest.raises(ValidationError, match="strictly increasing"):
        AllowableHeightTable(**{**ok, "periods_s": [8, 4]})
    with pytest.raises(ValidationError, match="one per period"):
        AllowableHeightTable(**{**ok, "heights_m": [[0.5], [0.4, 0.2]]})


def test_pianc_1995_sets_converted_from_peak_to_peak(cat):
    gc = cat.criteria_set("pianc1995_general_cargo")
    # Table 3 gives 2.0 m surge, 1.5 m sway, 5 deg roll peak-to-peak.
    assert gc.surge_m == 1.0 and gc.sway_m == 1.5 and gc.roll_deg == 2.5
    assert "PIANC (1995)" in gc.source
    assert cat.criteria_set("pianc1995_gas_tanker_arms").heave_m is None


def test_tn779_table_b2_polyester_ropes_are_read_as_the_texts_polypropylene(cat):
    # Appendix B (2): polypropylene below 100,000 DWT, nylon at and above; Table B.2 prints
    # polyester for general cargo ships, tankers and container ships below 100,000 DWT.
    for label, ship in cat.hulls():
        corrected = cat.corrected_rope_material(ship)
        if ship.mooring.material == "polyester":
            assert ship.size < 100000 and corrected == "polypropylene", label
        else:  # the printed material agrees with the text: nothing to correct
            assert corrected is None, label
            assert ship.mooring.material == ("nylon" if ship.size >= 100000 else "polypropylene"), label


def test_tn779_table_b2_polyester_and_polypropylene_ropes_have_one_strength(cat):
    # The evidence behind the erratum: a "polyester" and a "polypropylene" rope of one diameter
    # carry the same printed breaking load, so both are one rope's strength table (polyester
    # of one size breaks at about 1.8 times polypropylene's; docs/decisions.md).
    by_diameter: dict[float, dict[str, set[float]]] = {}
    for _, ship in cat.hulls():
        m = ship.mooring
        by_diameter.setdefault(m.diameter_mm, {}).setdefault(m.material, set()).add(m.breaking_load_tf)
    shared = {d: v for d, v in by_diameter.items() if {"polyester", "polypropylene"} <= set(v)}
    assert set(shared) == {60.0, 75.0, 80.0}
    for d, v in shared.items():
        assert v["polyester"] == v["polypropylene"], d


def test_a_users_ship_keeps_its_rope(cat):
    ship = cat.case("general_cargo", 10000).ship
    own = ship.model_copy(update={"L_pp_m": ship.L_pp_m + 1.0})
    assert cat.corrected_rope_material(ship) == "polypropylene"
    assert cat.corrected_rope_material(own) is None
