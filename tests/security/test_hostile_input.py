"""Issue 13 items 5, 6 and 10: hostile or odd input gets a 4xx/503 in the error shape, never a
500, and nothing is stored."""

from __future__ import annotations

import copy
import json

import pytest
from sqlalchemy.exc import OperationalError

from calmberth.api.failures import classify


def _shape(r, status: int, field: str | None = None) -> dict:  # noqa: ANN001
    assert r.status_code == status, r.text
    err = r.json()["error"]
    assert set(err) == {"code", "message", "details"} and err["message"]
    if field is not None:
        assert field in [d["field"] for d in err["details"]], err
    return err


@pytest.mark.parametrize("big", [2**31, 2**63, 2**64 + 1, 10**30])
def test_huge_ids_are_422(make_client, big):
    c = make_client()
    for url in (f"/api/v1/ports/{big}", f"/api/v1/ports/1/berths/{big}", f"/api/v1/custom-ships/{big}",
                f"/api/v1/ports/{big}/workability", f"/api/v1/ports/1/revisions/{big}"):
        _shape(c.get(url), 422)
    _shape(c.delete(f"/api/v1/ports/{big}"), 422)
    _shape(c.post("/api/v1/ports/1/berths", json={"name": "X", "custom_ship_id": big, "wave_angle_deg": 0}), 422,
           "body.custom_ship_id")


def test_deep_json_is_422_on_every_json_write_route(make_client):
    c = make_client()
    deep = b"[" * 1000 + b"]" * 1000
    spec = c.get("/api/v1/openapi.json").json()
    n = 0
    for path, item in spec["paths"].items():
        for method, op in item.items():
            if method in ("post", "put", "patch") and "application/json" in op.get("requestBody", {}).get("content", {}):
                url = path.replace("{port_id}", "1").replace("{berth_id}", "1").replace("{scenario_id}", "1")
                url = url.replace("{job_id}", "x").replace("{revision_id}", "1")
                r = c.request(method.upper(), url, content=deep, headers={"content-type": "application/json"})
                _shape(r, 422, "body")
                n += 1
    assert n >= 15
    # a deep free-form value inside a valid body too
    body = {"name": "t", "periods_s": [5], "angles_deg": [30], "heights_m": [[0.5]], "inputs": {}}
    raw = json.dumps(body).replace('"inputs": {}', '"inputs": ' + "[" * 100 + "]" * 100).encode()
    _shape(c.post("/api/v1/allowable-tables", content=raw, headers={"content-type": "application/json"}), 422, "body")


def test_nul_characters_are_422(make_client, port_a_example, row_counts_of):
    c = make_client()
    before = row_counts_of(c)
    s = copy.deepcopy(port_a_example)
    s["name"] = "Port\x00A"
    _shape(c.post("/api/v1/ports", json=s), 422, "body.name")
    s = copy.deepcopy(port_a_example)
    s["berths"][0]["name"] = "P\x002"
    _shape(c.post("/api/v1/ports", json=s), 422, "body.berths.0.name")
    _shape(c.patch("/api/v1/ports/1", json={"description": "a\x00b"}), 422, "body.description")
    _shape(c.get("/api/v1/criteria/a%00b"), 422)
    _shape(c.get("/api/v1/ships?ship_type=%00"), 422)
    _shape(c.post("/api/v1/allowable-tables/import", files={"file": ("t.csv", b"x")}, data={"name": "a\x00"}), 422)
    assert row_counts_of(c) == before


def test_body_size_is_limited(make_client, port_a_example, row_counts_of):
    c = make_client(CALMBERTH_MAX_BODY_BYTES=100_000)
    before = row_counts_of(c)
    s = {**port_a_example, "description": "x" * 200_000}
    err = _shape(c.post("/api/v1/ports", json=s), 413)
    assert err["code"] == "payload_too_large"
    _shape(c.post("/api/v1/allowable-tables/import", files={"file": ("t.csv", b"1," * 100_000)}), 413)
    assert row_counts_of(c) == before


def test_text_lengths_are_bounded(make_client, port_a_example):
    c = make_client()
    for field, value in (("name", "n" * 201), ("description", "d" * 10_001)):
        _shape(c.post("/api/v1/ports", json={**port_a_example, field: value}), 422, f"body.{field}")
    s = copy.deepcopy(port_a_example)
    s["berths"][0]["name"] = "b" * 201
    _shape(c.post("/api/v1/ports", json=s), 422, "body.berths.0.name")
    _shape(c.patch("/api/v1/ports/1", json={"name": "n" * 201}), 422, "body.name")


@pytest.mark.parametrize("name", ["", " ", "\t\n  "])
def test_blank_names_are_422(make_client, port_a_example, name):
    c = make_client()
    _shape(c.post("/api/v1/ports", json={**port_a_example, "name": name}), 422, "body.name")
    _shape(c.patch("/api/v1/ports/1", json={"name": name}), 422, "body.name")
    _shape(c.post("/api/v1/allowable-tables", json={"name": name, "periods_s": [5], "angles_deg": [30],
                                                     "heights_m": [[0.5]]}), 422, "body.name")


def test_booleans_and_strings_are_not_numbers(make_client, port_a_example):
    c = make_client()
    s = copy.deepcopy(port_a_example)
    s["scenarios"][0]["wave_height_ratio"]["P2"]["E"] = True
    err = _shape(c.post("/api/v1/workability", json=s), 422, "body.scenarios.0.wave_height_ratio.P2.E")
    assert "number" in err["message"]
    _shape(c.patch("/api/v1/ports/1", json={"options": {"target_percent": "97"}}), 422, "body.options.target_percent")
    _shape(c.post("/api/v1/allowable-tables", json={"name": "t", "periods_s": [True], "angles_deg": [30],
                                                    "heights_m": [[0.5]]}), 422, "body.periods_s.0")


def test_period_bins_with_gaps_and_huge_heights(make_client, port_a_example):
    c = make_client()
    s = copy.deepcopy(port_a_example)
    s["wave_climate"]["period_bins_s"][3] = [6.5, 7]  # the bin before ends at 6
    # located at the offending edge: the lower edge of bin 3
    err = _shape(c.post("/api/v1/workability", json=s), 422, "body.wave_climate.period_bins_s.3.0")
    assert "contiguous" in err["message"]
    s = copy.deepcopy(port_a_example)
    s["wave_climate"]["height_bins_m"][-1] = [5.0, 1e308]
    last = len(s["wave_climate"]["height_bins_m"]) - 1
    _shape(c.post("/api/v1/workability", json=s), 422, f"body.wave_climate.height_bins_m.{last}.1")
    _shape(c.post("/api/v1/allowable-tables", json={"name": "t", "periods_s": [5], "angles_deg": [30],
                                                    "heights_m": [[1e308]]}), 422)


def test_seed_and_criteria_keys(make_client):
    c = make_client()
    r = c.post("/api/v1/allowable/jobs", json={"ship_type": "general_cargo", "size": 10000,
                                               "solver": {"seed": 10**30}})
    _shape(r, 422, "body.solver.seed")
    for key in ("", "../..", "a/b", " x"):
        _shape(c.post("/api/v1/criteria", json={"key": key, "surge_m": 1.0}), 422, "body.key")
    ok = c.post("/api/v1/criteria", json={"key": "site-2026.v1", "surge_m": 1.0})
    assert ok.status_code == 201
    assert c.get("/api/v1/criteria/site-2026.v1").status_code == 200
    assert c.delete("/api/v1/criteria/site-2026.v1").status_code == 204


def test_405_lists_every_allowed_method(make_client):
    c = make_client()
    r = c.request("PATCH", "/api/v1/ports")
    assert r.status_code == 405 and r.headers["allow"] == "GET, HEAD, POST"
    r = c.get("/api/v1/workability")  # a POST-only path (not the dashboard's 404)
    assert r.status_code == 405 and r.headers["allow"] == "POST"
    r = c.get("/api/v1/allowable-tables/import")
    assert r.status_code == 405 and r.headers["allow"] == "POST"


def test_allowed_methods_come_from_the_routes_as_the_openapi_document_gives_them(make_client):
    from calmberth.api.security import API_PREFIX, api_route_methods

    app = make_client().app
    from_routes = {t: ms for t, _, _, ms in api_route_methods(app)}
    documented = {t: {m.upper() for m in item if m in ("get", "post", "put", "patch", "delete")}
                  for t, item in app.openapi()["paths"].items() if t.startswith(API_PREFIX)}
    assert {t: from_routes.get(t) for t in documented} == documented
    # and the one API route the document leaves out, the document itself
    assert set(from_routes) - set(documented) == {f"{API_PREFIX}/openapi.json"}


def test_the_first_api_request_does_not_build_the_openapi_document(make_client):
    # building it takes over a second, and the check of the method runs in the event loop: every
    # other request would wait for it (seen: the first GET of a new server took 1.6 s)
    c = make_client()
    assert c.request("PATCH", "/api/v1/ports").status_code == 405
    assert c.get("/api/v1/ports").status_code == 200
    assert c.app.openapi_schema is None


def test_the_routes_are_read_at_startup_not_by_the_first_request(make_client, monkeypatch):
    # reading them builds every route's state (0.25 s on a quiet machine, 2.7 s on a loaded CI
    # machine, where it stalled the first GET of a new server and every request behind it)
    from calmberth.api import security

    calls: list[int] = []
    real = security.api_route_methods
    monkeypatch.setattr(security, "api_route_methods", lambda app: calls.append(1) or real(app))
    c = make_client()  # started: its lifespan has run
    assert calls == [1]
    assert c.request("PATCH", "/api/v1/ports").status_code == 405
    assert c.get("/api/v1/ports").status_code == 200
    assert calls == [1]


def test_openapi_at_the_root_too(make_client):
    c = make_client()
    assert c.get("/openapi.json").json() == c.get("/api/v1/openapi.json").json()


def test_read_only_database_is_503(make_client, db_backend, database_url):
    """Writes on a read-only database: 503 in the error shape, reads still work."""
    if db_backend == "sqlite":
        c = make_client()
        path = c.app.state.settings.database_url.removeprefix("sqlite:///")
        ro = make_client(database_url=f"sqlite:///file:{path}?mode=ro&uri=true")
    else:
        c = make_client()
        url = c.app.state.settings.database_url  # ...?options=-csearch_path%3D<schema>
        ro = make_client(database_url=url + "%20-cdefault_transaction_read_only%3Don")
    assert ro.get("/api/v1/ports").status_code == 200
    err = _shape(ro.patch("/api/v1/ports/1", json={"name": "x"}), 503)
    assert err["code"] == "unavailable" and "read-only" in err["message"]
    _shape(ro.post("/api/v1/criteria", json={"key": "k1", "surge_m": 1.0}), 503)


def test_database_errors_are_classified():
    class Orig(Exception):
        pass

    def op(msg):  # noqa: ANN001, ANN202
        return OperationalError("stmt", {}, Orig(msg))

    assert classify(op("database is locked"))[:2] == (503, "unavailable")
    assert classify(op("database is locked"))[3]["Retry-After"]
    assert "read-only" in classify(op("attempt to write a readonly database"))[2]
    assert classify(op("connection refused"))[0] == 503


def test_streamed_body_is_limited_too(make_client):
    c = make_client(CALMBERTH_MAX_BODY_BYTES=100_000)

    def chunks():  # noqa: ANN202 - no Content-Length: sent chunked
        for _ in range(50):
            yield b"x" * 10_000

    r = c.post("/api/v1/allowable-tables/import", content=chunks(),
               headers={"content-type": "multipart/form-data; boundary=b"})
    _shape(r, 413)
