"""Mooring-line and fender loads of a computed table, against the lines' breaking load and the
fender's rated values (issue 15, part 3).

One job: from the records' largest line tension and fender deflection per cell (angle x period x
height), give per cell and at the allowable height of each angle and period

* the largest line tension [N] and its share of the line's minimum breaking load (MBL) [-],
* the largest fender reaction [N] and absorbed energy [J] (on the fender law's loading curve, at
  the largest deflection) against the fender's rated reaction, energy and deflection,
* flags where a line exceeds a set share of its MBL (default 50 %) or a fender its rated
  deflection or energy,

and, optionally, the height at which the line load reaches that share (a line-load criterion of
the allowable height).

Depends on: numpy; :mod:`calmberth.fenders.law` (the fender law the simulation uses),
:mod:`calmberth.mooring.units`, :mod:`calmberth.catalogue` (the ship's fender and rope data).

Definitions
-----------
* MBL: the breaking load of TN-779 Appendix B.2 (``ship.mooring.breaking_load_tf``), the rope the
  simulation's lines are made of (every line of the standard layout has it).
* Share of MBL: the table's largest line tension (mean over the records of each record's largest
  tension of any line) / MBL.
* Fender reaction and energy: each record's largest deflection d on the loading (backbone) curve
  of :class:`~calmberth.fenders.law.FenderLaw`: R = U(d), E = integral_0^d U.  U and E grow with
  d and every fender of a ship has the same law, so the largest over the fenders is that of the
  largest deflection; the simulated reaction never exceeds U(d) (hysteresis keeps it between the
  unloading and loading curves), so R is the reaction at the record's deepest compression.
* Rated values: the allowable deflection and the energy absorbed at it of Appendix B.1, and the
  rated reaction of the fender law (``R = E / (d_a - d1/2)``: the note does not print one).
* Loads at the allowable height: the per-cell values interpolated linearly in wave height at the
  table's (capped, rounded) value; below the lowest simulated height the lowest height's value
  (loads grow with the height, so this overstates them), above the highest extrapolated linearly
  from the top two heights and marked ``extrapolated``.

References
----------
.. [1] OCIMF, *Mooring Equipment Guidelines*, 4th ed. (MEG4), 2018: the working load limit of a
       mooring line is 50 % of the ship design MBL for synthetic lines (55 % for steel wire); the
       3rd ed. (2008) gives the same design limits.  TN-779's lines are all synthetic.
.. [2] S. Ueda et al., PHRI Technical Note No. 779, 1994, Appendix B.1 (fenders), B.2 (ropes).
.. [3] PIANC, *Guidelines for the Design of Fender Systems*, WG 33, 2002 (rated deflection,
       reaction and energy of constant-reaction fenders).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from calmberth.catalogue import Ship
from calmberth.fenders.law import FenderLaw
from calmberth.mooring.units import tf_to_n

__all__ = [
    "DEFAULT_LINE_SHARE_LIMIT", "LINE_SHARE_BASIS", "fender_law", "fender_loads", "line_load_heights",
    "line_mbl_n", "rated_fender", "table_loads",
]

#: Default limit of a line's tension as a share of its MBL [-] (OCIMF MEG4 working load limit of
#: synthetic lines).
DEFAULT_LINE_SHARE_LIMIT = 0.5
LINE_SHARE_BASIS = ("OCIMF Mooring Equipment Guidelines, 4th ed. (MEG4, 2018): working load limit "
                    "50 % of the ship design MBL for synthetic lines (55 % for steel wire)")
MBL_SOURCE = "TN-779 Appendix B.2 breaking load of the ship's ropes (ship.mooring.breaking_load_tf)"
RATED_SOURCE = ("TN-779 Appendix B.1: allowable deflection and energy absorbed at it; rated reaction of the "
                "fender law R = E / (d_a - d1/2) (calmberth.fenders.law; the note prints none)")


def line_mbl_n(ship: Ship) -> float:
    """The minimum breaking load of the ship's mooring lines [N]."""
    return float(tf_to_n(ship.mooring.breaking_load_tf))


def fender_law(ship: Ship) -> FenderLaw:
    """The ship's fender law, built as the simulation builds it (FenderSystem.from_ship)."""
    f = ship.fender
    return FenderLaw.from_catalogue_tf(f.height_mm, f.absorbed_energy_tf_m, f.allowable_deflection_m)


def rated_fender(ship: Ship) -> dict[str, float]:
    """Rated deflection [m], energy [J] and reaction [N] of the ship's fender."""
    law = fender_law(ship)
    return {"deflection_m": float(law.allowable_deflection_m),
            "energy_j": float(law.energy_to_j(law.allowable_deflection_m)),
            "reaction_n": float(law.rated_reaction_n)}


def fender_loads(law: FenderLaw, deflection_m: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Reaction [N] and absorbed energy [J] on the loading curve at the largest deflection [m]."""
    d = np.asarray(deflection_m, float)
    return np.asarray(law.loading_n(d), float), np.asarray(law.energy_to_j(d), float)


def _at_height(heights_m: np.ndarray, values: np.ndarray, h: float) -> tuple[float, bool]:
    """``values`` (n_height,) at height h [m]: linear inside, the lowest value below, linear
    extrapolation of the top two above (True: extrapolated)."""
    if h <= heights_m[0]:
        return float(values[0]), False
    if h <= heights_m[-1]:
        return float(np.interp(h, heights_m, values)), False
    slope = (values[-1] - values[-2]) / (heights_m[-1] - heights_m[-2])
    return float(values[-1] + slope * (h - heights_m[-1])), True


def line_load_heights(heights_m: np.ndarray, share: np.ndarray, limit: float,
                      share_at_rest: float) -> tuple[np.ndarray, np.ndarray]:
    """Height at which the line-tension share reaches ``limit`` per (angle, period) [m].

    share : (n_angle, n_period, n_height) [-]; share_at_rest : the share with no waves (the
    pretension share) [-], the value at height 0.  Piecewise linear through (0, share_at_rest)
    and the simulated heights; beyond the highest, the top two heights' line.  Returns the heights
    (inf where the share never reaches the limit) and where they were extrapolated.
    """
    h = np.concatenate([[0.0], np.asarray(heights_m, float)])
    na, npd, _ = share.shape
    out = np.full((na, npd), math.inf)
    beyond = np.zeros((na, npd), bool)
    for i in range(na):
        for j in range(npd):
            s = np.concatenate([[share_at_rest], share[i, j]])
            if s[0] >= limit:
                out[i, j] = 0.0
                continue
            for k in range(1, s.size):
                if s[k] >= limit:
                    out[i, j] = h[k - 1] + (limit - s[k - 1]) / (s[k] - s[k - 1]) * (h[k] - h[k - 1])
                    break
            else:
                slope = (s[-1] - s[-2]) / (h[-1] - h[-2])
                if slope > 0:
                    out[i, j] = h[-1] + (limit - s[-1]) / slope
                    beyond[i, j] = True
    return out, beyond


def _lists(a: np.ndarray) -> list:
    return np.asarray(a).tolist()


def table_loads(
    *,
    ship: Ship,
    heights_m: np.ndarray,
    table_m: list[list[float]],
    line_tension_max_n: np.ndarray,
    fender_deflection_m: np.ndarray,
    fender_reaction_n: np.ndarray | None = None,
    fender_energy_j: np.ndarray | None = None,
    line_share_limit: float = DEFAULT_LINE_SHARE_LIMIT,
    line_material: str | None = None,
) -> dict[str, Any]:
    """The loads block of a computed table (JSON-ready; SI units).

    line_tension_max_n, fender_deflection_m : (n_angle, n_period, n_height) mean of the records'
        largest line tension [N] and fender deflection [m]
    fender_reaction_n, fender_energy_j : the same of the records' largest reaction [N] and energy
        [J]; None: from the mean deflection on the loading curve
    table_m : the allowable heights [angle][period] [m]
    line_material : the rope the lines were simulated with
        (:func:`calmberth.simulation.rope_material_used`); None: the ship's printed one
    """
    heights = np.asarray(heights_m, float)
    tension = np.asarray(line_tension_max_n, float)
    defl = np.asarray(fender_deflection_m, float)
    law = fender_law(ship)
    if fender_reaction_n is None or fender_energy_j is None:
        fender_reaction_n, fender_energy_j = fender_loads(law, defl)
    reaction = np.asarray(fender_reaction_n, float)
    energy = np.asarray(fender_energy_j, float)
    mbl = line_mbl_n(ship)
    rated = rated_fender(ship)
    share = tension / mbl
    per_cell = {
        "line_tension_max_n": tension, "line_tension_share": share,
        "fender_reaction_max_n": reaction, "fender_energy_max_j": energy, "fender_deflection_max_m": defl,
    }
    flags = {
        "line_over_limit": share > line_share_limit,
        "fender_over_deflection": defl > rated["deflection_m"],
        "fender_over_energy": energy > rated["energy_j"],
    }
    na, npd = tension.shape[:2]
    at: dict[str, list[list[Any]]] = {k: [[None] * npd for _ in range(na)] for k in (
        "line_tension_n", "line_tension_share", "fender_reaction_n", "fender_energy_j", "fender_deflection_m",
        "extrapolated")}
    src = {"line_tension_n": tension, "line_tension_share": share, "fender_reaction_n": reaction,
           "fender_energy_j": energy, "fender_deflection_m": defl}
    for i in range(na):
        for j in range(npd):
            h = float(table_m[i][j])
            ex = False
            for k, arr in src.items():
                at[k][i][j], ex = _at_height(heights, arr[i, j], h)
            at["extrapolated"][i][j] = ex
    at_share = np.array(at["line_tension_share"], float)
    at_defl = np.array(at["fender_deflection_m"], float)
    at_energy = np.array(at["fender_energy_j"], float)
    at_flags = {
        "line_over_limit": at_share > line_share_limit,
        "fender_over_deflection": at_defl > rated["deflection_m"],
        "fender_over_energy": at_energy > rated["energy_j"],
    }
    return {
        "line_mbl_n": mbl, "line_mbl_source": MBL_SOURCE, "line_material": str(line_material or ship.mooring.material),
        "line_share_limit": float(line_share_limit), "line_share_basis": LINE_SHARE_BASIS,
        "fender_rated": rated, "fender_rated_source": RATED_SOURCE,
        "per_cell": {k: _lists(v) for k, v in per_cell.items()},
        "per_cell_flags": {k: _lists(v) for k, v in flags.items()},
        "at_allowable": {"height_m": [[float(v) for v in row] for row in table_m], **at},
        "at_allowable_flags": {k: _lists(v) for k, v in at_flags.items()},
        "summary": {
            "max_line_share_at_allowable": float(at_share.max()),
            "max_fender_energy_share_at_allowable": float(at_energy.max() / rated["energy_j"]),
            "max_fender_reaction_share_at_allowable": float(np.max(np.array(at["fender_reaction_n"], float))
                                                            / rated["reaction_n"]),
            "cells_line_over_limit": int(flags["line_over_limit"].sum()),
            "cells_fender_over_rated": int((flags["fender_over_deflection"] | flags["fender_over_energy"]).sum()),
            "allowable_cells_line_over_limit": int(at_flags["line_over_limit"].sum()),
            "allowable_cells_fender_over_rated": int((at_flags["fender_over_deflection"]
                                                      | at_flags["fender_over_energy"]).sum()),
        },
    }
