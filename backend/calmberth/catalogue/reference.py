"""The TN-779 reference catalogue, loaded from package data and validated.

One job: read ``calmberth/data/*.json`` once, validate it into the models of
:mod:`calmberth.catalogue.models` and answer queries by ship type and size.

Depends on: :mod:`calmberth.catalogue.models`.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from functools import lru_cache
from importlib import resources
from collections.abc import Iterator
from typing import Any

from calmberth.catalogue.models import (
    CASE_TYPES,
    AllowableHeightTable,
    CriteriaSet,
    Erratum,
    Ship,
    ShipCase,
    ShipType,
)

REFERENCE = (
    "Ueda, Shiraishi, Oshima, Asano (1994), PHRI Technical Note No. 779"
)

#: Which hull list each case of Tables 5-11 uses, and which Table 1 criteria rows apply.
#: Tankers have two rows (coastal / ocean-going) and the note does not say which it used per
#: size; both keys are listed, the first is the default (see docs/decisions.md).
CASE_HULL: dict[str, tuple[str, tuple[str, ...]]] = {
    "general_cargo": ("general_cargo", ("general_cargo",)),
    "tanker": ("tanker", ("tanker_coastal", "tanker_ocean")),
    "container_lolo": ("container", ("container_lolo",)),
    "container_roro_side": ("container", ("container_roro_side",)),
    "car_carrier": ("car_carrier", ("car_carrier",)),
    "grain_carrier": ("grain_carrier", ("grain_carrier",)),
    "ore_carrier": ("ore_carrier", ("ore_carrier",)),
}

def hull_type_of(case_type: str | None) -> str | None:
    """The hull type (Appendix A) of a case type; None for a custom ship (no case)."""
    return None if case_type is None else CASE_HULL[case_type][0] if case_type in CASE_HULL else None


CASE_NAMES: dict[str, tuple[str, str]] = {
    "container_lolo": ("Container ship (LO/LO)", "コンテナ船 (LO/LO)"),
    "container_roro_side": ("Container ship (RO/RO-side)", "コンテナ船 (RO/RO-Side)"),
}


class UnknownShipError(KeyError):
    """A ship type or size that the catalogue does not hold."""

    def __init__(self, field: str, message: str) -> None:
        super().__init__(message)
        self.field = field
        self.message = message

    def __str__(self) -> str:  # KeyError would quote the message
        return self.message


def _read(name: str) -> Any:
    return json.loads(resources.files("calmberth.data").joinpath(name).read_text(encoding="utf-8"))


def _size_key(size: float) -> str:
    return str(int(size)) if float(size).is_integer() else str(size)


@dataclass(frozen=True)
class Catalogue:
    """The validated reference data of TN-779."""

    ship_types: dict[str, ShipType]
    cases: dict[tuple[str, float], ShipCase]
    criteria: dict[str, CriteriaSet]
    published_tables: dict[tuple[str, float], AllowableHeightTable]
    simulation_conditions: dict[str, Any]
    #: Labels of the hulls whose printed displacement is read as a misprint.
    displacement_misprints: frozenset[str] = frozenset()
    #: Labels of the hulls whose printed rope material is read as a misprint -> the material of
    #: the note's text (Appendix B (2)).
    rope_material_misprints: tuple[tuple[str, str], ...] = ()

    # ---- queries -------------------------------------------------------------------------
    def case_types(self) -> list[str]:
        return list(CASE_TYPES)

    def hull_label(self, ship: Ship) -> str | None:
        """The catalogue label of ``ship`` (``"<hull type>_<size>"``), or None for a ship of the
        user's own."""
        for label, s in self.hulls():
            if s == ship:
                return label
        return None

    def printed_displacement_is_misprint(self, ship: Ship) -> bool:
        """Whether the catalogue flags ``ship``'s printed displacement as a misprint
        (``particulars_errata.json``); never for a ship of the user's own."""
        return self.hull_label(ship) in self.displacement_misprints

    def corrected_rope_material(self, ship: Ship) -> str | None:
        """The rope material of the note's text where Table B.2 prints another
        (``particulars_errata.json``); None where the printed one stands, and for a ship of the
        user's own."""
        return dict(self.rope_material_misprints).get(self.hull_label(ship) or "")

    def hulls(self) -> Iterator[tuple[str, Ship]]:
        """Each of the 36 hulls once (container hulls serve two cases), labelled
        ``"<hull type>_<size>"`` (e.g. ``"general_cargo_10000"``)."""
        for key, st in self.ship_types.items():
            for ship in st.ships:
                yield f"{key}_{_size_key(ship.size)}", ship

    def sizes(self, case_type: str) -> list[float]:
        self._check_type(case_type)
        return sorted(s for t, s in self.cases if t == case_type)

    def case(self, case_type: str, size: float) -> ShipCase:
        self._check_type(case_type)
        try:
            return self.cases[(case_type, float(size))]
        except KeyError:
            sizes = ", ".join(_size_key(s) for s in self.sizes(case_type))
            raise UnknownShipError(
                "size", f"no {case_type} of size {_size_key(size)} in the catalogue (sizes: {sizes})"
            ) from None

    def published_table(self, case_type: str, size: float) -> AllowableHeightTable:
        self.case(case_type, size)  # raises a clear error for an unknown ship
        return self.published_tables[(case_type, float(size))]

    def criteria_set(self, key: str) -> CriteriaSet:
        try:
            return self.criteria[key]
        except KeyError:
            raise UnknownShipError(
                "criteria", f"unknown criteria set {key!r} (known: {', '.join(self.criteria)})"
            ) from None

    def _check_type(self, case_type: str) -> None:
        if case_type not in CASE_HULL:
            raise UnknownShipError(
                "ship_type", f"unknown ship type {case_type!r} (known: {', '.join(CASE_TYPES)})"
            )


def pianc_criteria(raw: dict[str, Any]) -> dict[str, CriteriaSet]:
    """PIANC (1995) peak-to-peak criteria as TN-779-style sets (conversion in the data file):
    amplitude = peak-to-peak / 2; sway away from the quay = peak-to-peak."""
    out = {}
    for key, v in raw["sets"].items():
        half = {c: (None if v[c] is None else v[c] / 2.0) for c in ("surge", "heave", "roll", "pitch", "yaw")}
        out[key] = CriteriaSet(
            key=key, surge_m=half["surge"], sway_m=v["sway"], heave_m=half["heave"], roll_deg=half["roll"],
            pitch_deg=half["pitch"], yaw_deg=half["yaw"],
            source=f"PIANC (1995) Table 3, {v['description']}; peak-to-peak converted: amplitude = p-p / 2, sway away from quay = p-p",
        )
    return out


@lru_cache(maxsize=1)
def load_catalogue() -> Catalogue:
    """Load and validate the package's TN-779 data (cached: the data are immutable)."""
    ships_raw = _read("ships.json")
    ship_types = {key: ShipType(key=key, **val) for key, val in ships_raw.items()}

    cases: dict[tuple[str, float], ShipCase] = {}
    for case_type, (hull, criteria_keys) in CASE_HULL.items():
        st = ship_types[hull]
        name_en, name_ja = CASE_NAMES.get(case_type, (st.name_en, st.name_ja))
        for ship in st.ships:
            cases[(case_type, float(ship.size))] = ShipCase(
                case_type=case_type, hull_type=hull, name_en=name_en, name_ja=name_ja,
                size=ship.size, size_unit=st.size_unit, ship=ship, criteria_keys=criteria_keys,
            )

    criteria = {k: CriteriaSet(key=k, **v) for k, v in _read("motion_criteria.json").items()}
    criteria.update(pianc_criteria(_read("pianc_1995_criteria.json")))

    pub = _read("published_allowable_heights.json")
    errata_raw = _read("published_errata.json")["errata"]
    tables: dict[tuple[str, float], AllowableHeightTable] = {}
    for case_type, by_size in pub["tables"].items():
        for size_s, by_angle in by_size.items():
            size = float(size_s)
            if (case_type, size) not in cases:
                raise ValueError(f"published table for {case_type} {size_s} has no ship in ships.json")
            errata = [
                Erratum(**{k: e[k] for k in ("angle_deg", "period_s", "printed_m", "suggested_m", "reason")})
                for e in errata_raw
                if e["case_type"] == case_type and float(e["size"]) == size
            ]
            angles = [float(a) for a in pub["directions_deg"]]
            tables[(case_type, size)] = AllowableHeightTable(
                source="published", case_type=case_type, size=size,
                periods_s=[float(p) for p in pub["periods_s"]], angles_deg=angles,
                heights_m=[by_angle[_size_key(a)] for a in angles],
                errata=errata, reference=f"{REFERENCE}, Tables 5-11",
            )
    for e in errata_raw:  # an erratum must point at a printed cell holding the printed value
        t = tables[(e["case_type"], float(e["size"]))]
        printed = t.heights_m[t.angles_deg.index(e["angle_deg"])][t.periods_s.index(e["period_s"])]
        if printed != e["printed_m"]:
            raise ValueError(f"erratum {e} does not match the printed value {printed}")
    missing = set(cases) - set(tables)
    if missing:
        raise ValueError(f"cases without a published table: {sorted(missing)}")

    particulars = _read("particulars_errata.json")
    ropes = []
    for e in particulars["rope_material_misprints"]:  # an erratum must name a hull and its printed material
        ship = next((s for s in ship_types[e["hull_type"]].ships if float(s.size) == float(e["size"])), None)
        if ship is None or ship.mooring.material != e["printed"]:
            raise ValueError(f"rope erratum {e} does not match a hull of ships.json")
        ropes.append((f"{e['hull_type']}_{_size_key(e['size'])}", e["corrected"]))
    return Catalogue(
        ship_types=ship_types, cases=cases, criteria=criteria, published_tables=tables,
        simulation_conditions=_read("simulation_conditions.json"),
        displacement_misprints=frozenset(
            f"{e['hull_type']}_{_size_key(e['size'])}" for e in particulars["displacement_misprints"]),
        rope_material_misprints=tuple(ropes),
    )
