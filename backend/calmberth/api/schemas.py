"""Request and response models of the REST API (separate from the database tables).

Study-shaped bodies reuse the core's documented study format (``StudySpec`` and its parts), so
that the API, the CLI and the files accept the same JSON.  Every field with a unit carries it in
its name or description.

Depends on: pydantic, :mod:`calmberth.catalogue`, :mod:`calmberth.workability.study`.
"""

from __future__ import annotations

from datetime import datetime
from typing import Annotated, Any, Literal

import math

from pydantic import BaseModel, ConfigDict, Field, field_validator

from calmberth.catalogue import CriteriaSet, Erratum, Ship
from calmberth.textfields import Description, Label, Name
from calmberth.workability.study import (
    MAX_RATIO,
    Angle,
    TableAngle,
    TableHeight,
    TablePeriod,
    AllowableSource,
    CatalogueShipRef,
    CustomShip,
    OptionsSpec,
    Ratio,
    WaveClimateSpec,
)


class _In(BaseModel):
    model_config = ConfigDict(extra="forbid")


# ---- errors ------------------------------------------------------------------------------


class ErrorDetail(BaseModel):
    field: str | None = Field(description="Where the problem is, e.g. 'body.scenarios.0.wave_height_ratio.P2.E'")
    problem: str


class ErrorBody(BaseModel):
    code: Literal["validation_error", "not_found", "conflict", "bad_request", "unauthorized", "forbidden",
                  "precondition_failed", "payload_too_large", "unsupported_media_type", "unavailable",
                  "internal_error"]
    message: str
    details: list[ErrorDetail] = []


class ErrorResponse(BaseModel):
    error: ErrorBody


ERRORS: dict[int | str, dict[str, Any]] = {
    400: {"model": ErrorResponse, "description": "Bad request"},
    404: {"model": ErrorResponse, "description": "Not found"},
    409: {"model": ErrorResponse, "description": "Conflict with stored data"},
    422: {"model": ErrorResponse, "description": "Invalid input; details name the field"},
}
#: The routes that take a file also answer 413 (larger than Settings.upload_max_bytes).
UPLOAD_ERRORS: dict[int | str, dict[str, Any]] = {
    413: {"model": ErrorResponse, "description": "The file is larger than the upload limit (code payload_too_large)"},
}

# ---- catalogue ---------------------------------------------------------------------------


class ShipTypeOut(BaseModel):
    key: str = Field(description="Case type of TN-779 Tables 5-11, e.g. 'tanker'")
    hull_type: str
    name_en: str
    name_ja: str
    size_unit: str = Field(description="Unit of the sizes: DWT, or GT for car carriers")
    sizes: list[float] = Field(description="Sizes in the catalogue [size_unit]")
    criteria_keys: list[str]


class ShipCaseOut(BaseModel):
    case_type: str
    hull_type: str
    name_en: str
    name_ja: str
    size: float = Field(description="Size [size_unit]")
    size_unit: str
    criteria_keys: list[str]
    ship: Ship
    rope_material_of_text: str | None = Field(
        default=None, description="The rope of the note's text (Appendix B) where Table B.2 prints another "
                                  "(ship.mooring.material as printed); computed tables take it by default "
                                  "(solver setting rope_material_source)")


class CriteriaOut(CriteriaSet):
    origin: Literal["catalogue", "user"] = Field(description="TN-779 Table 1, or defined by a user")
    id: int | None = Field(default=None, description="Row id of a user-defined set")


class PublishedTableOut(BaseModel):
    source: Literal["published"] = "published"
    case_type: str
    size: float = Field(description="Ship size [DWT, or GT for car carriers]")
    errata_applied: Literal["as_printed", "corrected"]
    periods_s: list[float] = Field(description="Significant wave periods [s]")
    angles_deg: list[float] = Field(description="Angles between wave and ship axis [deg]")
    heights_m: list[list[float | None]] = Field(description="Allowable H1/3 per angle (row) and period (column) [m]")
    errata: list[Erratum]
    reference: str


class CustomShipOut(BaseModel):
    id: int
    name: str
    ship: CustomShip
    created_at: datetime


# ---- allowable-height tables -------------------------------------------------------------


class TableIn(_In):
    """A user's allowable-height table (UserTable's fields plus a name and what it came from)."""

    name: Name
    case_type: str | None = Field(default=None, description="Ship case type it is for (optional)")
    size: float | None = Field(default=None, gt=0, description="Ship size it is for [DWT/GT] (optional)")
    periods_s: list[TablePeriod] = Field(min_length=1, description="Significant periods [s], increasing")
    angles_deg: list[TableAngle] = Field(min_length=1, description="Angles between wave and ship axis [deg], increasing, 0-90")
    heights_m: list[list[TableHeight | None]] = Field(description="Allowable height per angle (row) and period (column) [m]; null = not computed")
    inputs: dict[str, Any] = Field(default_factory=dict, description="What the table came from (free form)")


class TableOut(BaseModel):
    id: str
    source: Literal["published", "computed", "user"]
    name: str
    case_type: str | None
    size: float | None = Field(description="Ship size [DWT/GT]")
    periods_s: list[float] = Field(description="[s]")
    angles_deg: list[float] = Field(description="[deg]")
    heights_m: list[list[float | None]] = Field(description="[m]")
    inputs: dict[str, Any]
    input_hash: str | None
    provenance: dict[str, Any]
    created_at: datetime


# ---- ports, berths, scenarios ------------------------------------------------------------

RatioValue = Ratio | list[Ratio]
#: Ids of stored rows (32-bit in both databases).
RowId = Annotated[int, Field(ge=1, le=2**31 - 1)]


def _check_angles(v: float | dict[str, float] | None) -> float | dict[str, float] | None:
    values = v.values() if isinstance(v, dict) else [] if v is None else [v]
    for a in values:
        if not math.isfinite(a) or not 0 <= a <= 90:
            raise ValueError(f"{a} deg: the angle between waves and the ship's axis must lie within 0-90 deg")
    return v


class BerthIn(_In):
    """A berth: the study format's berth plus a stored custom ship and its ratios per scenario."""

    name: Name
    ship: CatalogueShipRef | None = Field(default=None, description="A catalogue ship (or custom_ship / custom_ship_id)")
    custom_ship: CustomShip | None = Field(default=None, description="An inline user-defined ship")
    custom_ship_id: RowId | None = Field(default=None, description="A stored custom ship (/api/v1/custom-ships)")
    wave_angle_deg: Angle | dict[str, Angle] = Field(
        description="Angle between waves and the ship's axis [deg], 0-90: one value, or one per offshore direction"
    )
    allowable_heights: AllowableSource = Field(default_factory=AllowableSource)
    wave_height_ratio: dict[str, dict[str, RatioValue]] | None = Field(
        default=None,
        description="Berth / offshore wave-height ratio [-] per scenario name and direction (a number, or one per "
        "period bin); required for a new berth: every scenario needs one",
    )

    _angles = field_validator("wave_angle_deg")(_check_angles)


class BerthPatch(_In):
    name: Name | None = None
    ship: CatalogueShipRef | None = None
    custom_ship: CustomShip | None = None
    custom_ship_id: RowId | None = None
    wave_angle_deg: Angle | dict[str, Angle] | None = Field(default=None, description="[deg], 0-90")
    allowable_heights: AllowableSource | None = None
    wave_height_ratio: dict[str, dict[str, RatioValue]] | None = Field(
        default=None, description="Ratios [-] per scenario name and direction; given scenarios are replaced"
    )

    _angles = field_validator("wave_angle_deg")(_check_angles)


class BerthOut(BaseModel):
    id: int
    position: int
    name: str
    ship: CatalogueShipRef | None
    custom_ship: CustomShip | None
    custom_ship_id: int | None
    wave_angle_deg: float | dict[str, float] = Field(description="[deg]")
    allowable_heights: AllowableSource


class ScenarioIn(_In):
    name: Name
    label: Label | None = None
    wave_height_ratio: dict[str, dict[str, RatioValue]] = Field(
        description="Berth / offshore wave-height ratio [-] per berth name and direction (a number, or one per period bin)"
    )


class ScenarioPatch(_In):
    name: Name | None = None
    label: Label | None = None
    wave_height_ratio: dict[str, dict[str, RatioValue]] | None = Field(
        default=None, description="Ratios [-] per berth name and direction; given berths are replaced"
    )


class ScenarioOut(BaseModel):
    id: int
    position: int
    name: str
    label: str | None
    wave_height_ratio: dict[str, dict[str, RatioValue]] = Field(description="[-] per berth name and direction")


class PortSummary(BaseModel):
    id: int
    name: str
    description: str
    directions: list[str]
    berth_count: int
    scenario_count: int
    created_at: datetime
    updated_at: datetime
    version: int = Field(default=1, description="Incremented by every save (see PortOut.version)")


class PortOut(BaseModel):
    id: int
    format_version: int
    name: str
    description: str
    wave_climate: WaveClimateSpec
    options: OptionsSpec
    berths: list[BerthOut]
    scenarios: list[ScenarioOut]
    created_at: datetime
    updated_at: datetime
    version: int = Field(default=1, description="Incremented by every save; the ETag is \"p<id>.v<version>\"")


class PortUpdate(_In):
    """PUT: the port's own fields (berths and scenarios are kept and must stay consistent)."""

    name: Name
    description: Description = ""
    wave_climate: WaveClimateSpec
    options: OptionsSpec = Field(default_factory=OptionsSpec)


class PortPatch(_In):
    name: Name | None = None
    description: Description | None = None
    wave_climate: WaveClimateSpec | None = None
    options: OptionsSpec | None = None


class DuplicateIn(_In):
    name: Name | None = Field(default=None, description="Default: '<name> (copy)'")


class TermOut(BaseModel):
    """One term of the terminology catalogue (docs/decisions.md, Terminology)."""

    en: str = Field(description="The English term, as written mid-sentence")
    ja: str = Field(description="The Japanese term")
    source: str = Field(description="Where the term comes from (TN-779, the Technical Standards, CalmBerth)")
    avoid_ja: list[str] = Field(default_factory=list, description="Japanese synonyms ruled out (regular expressions)")
    avoid_en: list[str] = Field(default_factory=list, description="English synonyms ruled out (regular expressions)")


class TerminologyOut(BaseModel):
    """The one terminology catalogue of the dashboard and the PDF report."""

    about: str
    sources: dict[str, str] = Field(description="The documents the terms come from")
    terms: dict[str, TermOut] = Field(description="Per key (as strings refer to it: {{key}}), the term in both languages")
