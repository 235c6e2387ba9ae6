"""Catalogue routes: ship types, ships, criteria, published tables, custom ships and criteria."""

import copy

import pytest

from calmberth.catalogue import load_catalogue


def test_ship_types(client):
    r = client.get("/api/v1/ship-types")
    assert r.status_code == 200
    types = {t["key"]: t for t in r.json()}
    assert len(types) == 7
    assert types["car_carrier"]["size_unit"] == "GT"
    assert types["tanker"]["criteria_keys"] == ["tanker_coastal", "tanker_ocean"]
    assert sum(len(t["sizes"]) for t in types.values()) == 40


def test_ships_all_and_filtered(client):
    assert len(client.get("/api/v1/ships").json()) == 40
    tankers = client.get("/api/v1/ships", params={"ship_type": "tanker"}).json()
    assert tankers and all(s["case_type"] == "tanker" for s in tankers)


def test_one_ship(client):
    r = client.get("/api/v1/ships/tanker/5000")
    assert r.status_code == 200
    s = r.json()
    assert s["size"] == 5000 and s["ship"]["draft_m"] > 0 and "fender" in s["ship"]
    # the printed rope stays as printed; the text's rope beside it (docs/decisions.md, "Rope material")
    assert s["ship"]["mooring"]["material"] == "polyester" and s["rope_material_of_text"] == "polypropylene"
    car = client.get("/api/v1/ships/car_carrier/10000").json()
    assert car["ship"]["mooring"]["material"] == "polypropylene" and car["rope_material_of_text"] is None


def test_unknown_ship_type_and_size(client, expect_error):
    expect_error(client.get("/api/v1/ships/submarine/5000"), 404, field="ship_type", problem="unknown ship type")
    expect_error(client.get("/api/v1/ships/tanker/1234"), 404, field="size", problem="sizes:")
    expect_error(client.get("/api/v1/ships", params={"ship_type": "submarine"}), 404, field="ship_type")
    expect_error(client.get("/api/v1/published-tables/tanker/1234"), 404, field="size")


def test_published_table_as_printed_and_corrected(client):
    cat = load_catalogue()
    key = next(k for k, t in cat.published_tables.items() if t.errata)
    t = cat.published_tables[key]
    url = f"/api/v1/published-tables/{key[0]}/{key[1]:g}"
    printed = client.get(url).json()
    assert printed["heights_m"] == t.heights_m and printed["errata"]
    corrected = client.get(url, params={"errata": "corrected"}).json()
    assert corrected["heights_m"] == t.corrected().heights_m
    assert corrected["errata_applied"] == "corrected"


def test_criteria_catalogue(client, expect_error):
    crit = client.get("/api/v1/criteria").json()
    keys = {c["key"] for c in crit if c["origin"] == "catalogue"}
    assert keys == set(load_catalogue().criteria)
    one = client.get("/api/v1/criteria/general_cargo").json()
    assert one["origin"] == "catalogue"
    expect_error(client.get("/api/v1/criteria/no_such_set"), 404, field="path.key")
    expect_error(client.delete("/api/v1/criteria/general_cargo"), 409, field="path.key")


def test_user_criteria_crud(client, expect_error, row_counts, send_json):
    body = {"key": "my_barge_crane", "surge_m": 0.5, "sway_m": 0.4, "roll_deg": 2.0, "source": "site trials 2025"}
    r = client.post("/api/v1/criteria", json=body)
    assert r.status_code == 201, r.text
    assert r.json()["origin"] == "user" and r.json()["heave_m"] is None
    assert any(c["key"] == "my_barge_crane" for c in client.get("/api/v1/criteria").json())
    assert client.get("/api/v1/criteria/my_barge_crane").json()["sway_m"] == 0.4
    expect_error(client.post("/api/v1/criteria", json=body), 409, field="body.key")
    expect_error(client.post("/api/v1/criteria", json={**body, "key": "general_cargo"}), 409, field="body.key")
    before = row_counts()
    expect_error(client.post("/api/v1/criteria", json={**body, "key": "neg", "surge_m": -1}), 422, field="body.surge_m")
    expect_error(send_json("POST", "/api/v1/criteria", {**body, "key": "nan", "roll_deg": float("nan")}), 422, field="body.roll_deg")
    assert row_counts() == before
    assert client.delete("/api/v1/criteria/my_barge_crane").status_code == 204
    expect_error(client.get("/api/v1/criteria/my_barge_crane"), 404)
    expect_error(client.delete("/api/v1/criteria/my_barge_crane"), 404)


@pytest.fixture
def ship_body():
    s = load_catalogue().case("general_cargo", 10000).ship.model_dump(mode="json")
    return {**s, "name": "My feeder"}


def test_custom_ship_crud(client, ship_body, expect_error, row_counts):
    r = client.post("/api/v1/custom-ships", json=ship_body)
    assert r.status_code == 201, r.text
    sid = r.json()["id"]
    assert r.json()["ship"]["name"] == "My feeder"
    assert any(s["id"] == sid for s in client.get("/api/v1/custom-ships").json())
    assert client.get(f"/api/v1/custom-ships/{sid}").json()["ship"]["B_m"] == ship_body["B_m"]
    expect_error(client.post("/api/v1/custom-ships", json=ship_body), 409, field="body.name")
    assert client.delete(f"/api/v1/custom-ships/{sid}").status_code == 204
    expect_error(client.get(f"/api/v1/custom-ships/{sid}"), 404, field="path.ship_id")


def test_custom_ship_invalid(client, ship_body, expect_error, row_counts, send_json):
    before = row_counts()
    expect_error(client.post("/api/v1/custom-ships", json={**ship_body, "draft_m": -3}), 422, field="body.draft_m")
    expect_error(send_json("POST", "/api/v1/custom-ships", {**ship_body, "GM_m": float("inf")}), 422, field="body.GM_m")
    deep = copy.deepcopy(ship_body)
    deep["fender"]["height_mm"] = 0
    expect_error(client.post("/api/v1/custom-ships", json=deep), 422, field="body.fender.height_mm")
    expect_error(client.post("/api/v1/custom-ships", json={**ship_body, "draft_m": 50.0}), 422, field="body", problem="water_depth_m")
    assert row_counts() == before
