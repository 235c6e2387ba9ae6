"""Which rope the lines of a catalogue ship take (docs/decisions.md, "Rope material")."""

import numpy as np
import pytest

from calmberth.catalogue import load_catalogue
from calmberth.mooring import rope_law
from calmberth.simulation import SimulationSettings, build_moored_ship, lines_stiffness, rope_material_used

from .decay_settings import DECAY_HYDRO, DECAY_SETTINGS


def test_rope_material_used_follows_the_setting():
    ship = load_catalogue().case("general_cargo", 10000).ship
    assert rope_material_used(ship, "text")["material"] == "polypropylene"
    assert rope_material_used(ship, "text")["printed"] == "polyester"
    assert rope_material_used(ship, "table")["material"] == "polyester"
    own = ship.model_copy(update={"B_m": ship.B_m + 0.5})  # a ship of the user's own keeps its rope
    assert rope_material_used(own, "text") == {"material": "polyester", "source": "the ship's own"}
    nylon = load_catalogue().case("ore_carrier", 150000).ship
    assert rope_material_used(nylon, "text") == {"material": "nylon", "source": "Table B.2, as the text"}
    assert rope_material_used(nylon, "table") == {"material": "nylon", "source": "Table B.2 as printed"}
    with pytest.raises(ValueError, match="rope_material_source"):
        rope_material_used(ship, "catalogue")
    with pytest.raises(ValueError, match="rope_material_source"):
        SimulationSettings(rope_material_source="catalogue")


@pytest.mark.slow
def test_the_texts_polypropylene_lines_are_softer_than_the_printed_polyester():
    ship = load_catalogue().case("general_cargo", 10000).ship
    text = build_moored_ship(ship, settings=DECAY_SETTINGS, **DECAY_HYDRO)
    table = build_moored_ship(ship, settings=DECAY_SETTINGS.model_copy(update={"rope_material_source": "table"}),
                              **DECAY_HYDRO)
    assert text.info["rope_material"]["material"] == "polypropylene"
    assert table.info["rope_material"]["material"] == "polyester"
    assert set(text.lines.layout.material) == {"polypropylene"}
    # The same pretension (7 % of the breaking load) on a rope with more strain at it: polypropylene
    # is softer at rest (the slope of T(e) = BL (e/e_b)^n is n T / e), so surge and sway stiffen less.
    k_text = np.diag(lines_stiffness(text.lines, text.equilibrium))
    k_table = np.diag(lines_stiffness(table.lines, table.equilibrium))
    assert k_text[0] < 0.95 * k_table[0] and k_text[1] < 0.95 * k_table[1]
    assert rope_law("polypropylene").strain_at(0.07) > rope_law("polyester").strain_at(0.07)
