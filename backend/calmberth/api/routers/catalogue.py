"""Catalogue routes: ship types, ships, criteria, published tables; user ships and criteria.

Depends on: :mod:`calmberth.catalogue`, :mod:`calmberth.db`.
"""

from __future__ import annotations

from typing import Literal

from fastapi import APIRouter, Query, Response
from sqlalchemy import select

from calmberth.api.deps import CatalogueDep, SessionDep, ShipId
from calmberth.api.errors import ApiError, StrictJSONRoute, conflict, not_found
from calmberth.api.schemas import (
    ERRORS,
    CriteriaOut,
    CustomShipOut,
    PublishedTableOut,
    ShipCaseOut,
    ShipTypeOut,
    TerminologyOut,
)
from calmberth.catalogue import CriteriaSet
from calmberth.catalogue.reference import CASE_HULL
from calmberth.data.terminology import load_terminology
from calmberth.db.models import CriteriaSetRow, CustomShipRow
from calmberth.workability.study import CustomShip

router = APIRouter(tags=["catalogue"], responses=ERRORS, route_class=StrictJSONRoute)

_CRITERIA_FIELDS = ("surge_m", "sway_m", "heave_m", "roll_deg", "pitch_deg", "yaw_deg", "source")


def _case_out(c, cat) -> ShipCaseOut:  # noqa: ANN001
    return ShipCaseOut(
        case_type=c.case_type, hull_type=c.hull_type, name_en=c.name_en, name_ja=c.name_ja,
        size=c.size, size_unit=c.size_unit, criteria_keys=list(c.criteria_keys), ship=c.ship,
        rope_material_of_text=cat.corrected_rope_material(c.ship),
    )


@router.get("/terminology", summary="The terminology catalogue: every term of the dashboard and the report in English and Japanese")
def terminology(response: Response) -> TerminologyOut:
    """``{"about", "sources", "terms": {key: {"en", "ja", "source", "avoid_ja"?}}}`` (docs/decisions.md, Terminology)."""
    response.headers["Cache-Control"] = "public, max-age=3600"
    return TerminologyOut.model_validate(load_terminology())


@router.get("/ship-types", summary="The seven ship case types of TN-779 with their sizes")
def list_ship_types(cat: CatalogueDep) -> list[ShipTypeOut]:
    out = []
    for key in cat.case_types():
        sizes = cat.sizes(key)
        first = cat.case(key, sizes[0])
        out.append(ShipTypeOut(
            key=key, hull_type=CASE_HULL[key][0], name_en=first.name_en, name_ja=first.name_ja,
            size_unit=first.size_unit, sizes=sizes, criteria_keys=list(first.criteria_keys),
        ))
    return out


@router.get("/ships", summary="The 40 ship cases (optionally of one type)")
def list_ships(cat: CatalogueDep, ship_type: str | None = Query(default=None, description="A case type")) -> list[ShipCaseOut]:
    types = [ship_type] if ship_type else cat.case_types()
    return [_case_out(cat.case(t, s), cat) for t in types for s in cat.sizes(t)]


@router.get("/ships/{ship_type}/{size}", summary="One ship case with its hull, fenders and ropes")
def get_ship(ship_type: str, size: float, cat: CatalogueDep) -> ShipCaseOut:
    return _case_out(cat.case(ship_type, size), cat)


@router.get("/published-tables/{ship_type}/{size}", summary="A published allowable-height table (Tables 5-11)")
def get_published_table(
    ship_type: str, size: float, cat: CatalogueDep,
    errata: Literal["as_printed", "corrected"] = Query(default="as_printed", description="Apply the flagged errata's suggested values?"),
) -> PublishedTableOut:
    t = cat.published_table(ship_type, size)
    if errata == "corrected":
        t = t.corrected()
    return PublishedTableOut(
        case_type=ship_type, size=size, errata_applied=errata, periods_s=t.periods_s, angles_deg=t.angles_deg,
        heights_m=t.heights_m, errata=t.errata, reference=t.reference,
    )


# ---- criteria (catalogue + user) ---------------------------------------------------------


def _user_criteria_out(r: CriteriaSetRow) -> CriteriaOut:
    return CriteriaOut(key=r.key, origin="user", id=r.id, **{f: getattr(r, f) for f in _CRITERIA_FIELDS})


@router.get("/criteria", summary="Allowable-motion criteria sets: TN-779 Table 1 and user-defined")
def list_criteria(cat: CatalogueDep, session: SessionDep) -> list[CriteriaOut]:
    out = [CriteriaOut(**c.model_dump(), origin="catalogue") for c in cat.criteria.values()]
    out += [_user_criteria_out(r) for r in session.scalars(select(CriteriaSetRow).order_by(CriteriaSetRow.id))]
    return out


@router.get("/criteria/{key}", summary="One criteria set")
def get_criteria(key: str, cat: CatalogueDep, session: SessionDep) -> CriteriaOut:
    if key in cat.criteria:
        return CriteriaOut(**cat.criteria[key].model_dump(), origin="catalogue")
    r = session.scalars(select(CriteriaSetRow).where(CriteriaSetRow.key == key)).first()
    if r is None:
        raise not_found(f"criteria set {key!r}", "path.key")
    return _user_criteria_out(r)


@router.post("/criteria", status_code=201, summary="Define a criteria set (the fields of TN-779 Table 1)")
def create_criteria(body: CriteriaSet, cat: CatalogueDep, session: SessionDep) -> CriteriaOut:
    if body.key in cat.criteria or session.scalars(select(CriteriaSetRow).where(CriteriaSetRow.key == body.key)).first():
        raise conflict(f"a criteria set {body.key!r} exists already", "body.key")
    r = CriteriaSetRow(key=body.key, **{f: getattr(body, f) for f in _CRITERIA_FIELDS})
    session.add(r)
    session.commit()
    return _user_criteria_out(r)


@router.delete("/criteria/{key}", status_code=204, summary="Delete a user-defined criteria set")
def delete_criteria(key: str, cat: CatalogueDep, session: SessionDep) -> Response:
    if key in cat.criteria:
        raise ApiError(409, f"criteria set {key!r} belongs to the TN-779 catalogue and cannot be deleted",
                       [{"field": "path.key", "problem": "catalogue criteria are read-only"}])
    r = session.scalars(select(CriteriaSetRow).where(CriteriaSetRow.key == key)).first()
    if r is None:
        raise not_found(f"criteria set {key!r}", "path.key")
    session.delete(r)
    session.commit()
    return Response(status_code=204)


# ---- custom ships ------------------------------------------------------------------------


def _ship_out(r: CustomShipRow) -> CustomShipOut:
    return CustomShipOut(id=r.id, name=r.name, ship=CustomShip.model_validate(r.ship), created_at=r.created_at)


@router.get("/custom-ships", summary="User-defined ships")
def list_custom_ships(session: SessionDep) -> list[CustomShipOut]:
    return [_ship_out(r) for r in session.scalars(select(CustomShipRow).order_by(CustomShipRow.id))]


@router.post("/custom-ships", status_code=201, summary="Define a ship (the catalogue Ship's fields plus a name)")
def create_custom_ship(body: CustomShip, session: SessionDep) -> CustomShipOut:
    if session.scalars(select(CustomShipRow).where(CustomShipRow.name == body.name)).first():
        raise conflict(f"a custom ship named {body.name!r} exists already", "body.name")
    r = CustomShipRow(name=body.name, ship=body.model_dump(mode="json"))
    session.add(r)
    session.commit()
    return _ship_out(r)


@router.get("/custom-ships/{ship_id}", summary="One user-defined ship")
def get_custom_ship(ship_id: ShipId, session: SessionDep) -> CustomShipOut:
    r = session.get(CustomShipRow, ship_id)
    if r is None:
        raise not_found(f"custom ship {ship_id}", "path.ship_id")
    return _ship_out(r)


@router.delete("/custom-ships/{ship_id}", status_code=204,
               summary="Delete a user-defined ship (berths keep their copy of it)")
def delete_custom_ship(ship_id: ShipId, session: SessionDep) -> Response:
    r = session.get(CustomShipRow, ship_id)
    if r is None:
        raise not_found(f"custom ship {ship_id}", "path.ship_id")
    session.delete(r)
    session.commit()
    return Response(status_code=204)



