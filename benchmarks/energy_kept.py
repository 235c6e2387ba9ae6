"""Share of the wave energy inside each hull's database band (issue 12, item 5).

Usage: python benchmarks/energy_kept.py   -> benchmarks/results/energy_kept.json

The simulation keeps the Bretschneider-Mitsuyasu components between 0 and the database's upper
frequency omega_max (waves.synthesise_components, f_max_hz); the energy share in [0, omega_max]
is C(f_max)/m0 = exp[-1.03 (T1/3 f_max)^-4] (closed form, calmberth.waves.spectrum). Also the
omega_max that would keep 95 % and 99 % of the energy, and the panel length that the mesh rule
(wavelength >= 6 panel lengths, deep-water wavelength) would need there.
"""
from __future__ import annotations

import json
import math
from pathlib import Path

from calmberth.geometry import PRODUCTION_RESOLUTION, iter_catalogue_hulls
from calmberth.hydrodynamics import berth_settings
from calmberth.waves.spectrum import cumulative_energy_m2, zeroth_moment_m2

PERIODS_S = (4.0, 6.0, 8.0, 10.0, 12.0, 15.0)
G = 9.81


def omega_for_share(share: float, period_s: float) -> float:
    """omega [rad/s] below which ``share`` of the energy lies: exp(-1.03 (T f)^-4) = share."""
    f = (-math.log(share) / 1.03) ** -0.25 / period_s
    return 2 * math.pi * f


def main():
    rows = []
    for label, ship in iter_catalogue_hulls():
        p, s, _ = berth_settings(ship, PRODUCTION_RESOLUTION)
        w_max = float(s.omegas_rad_s[-1])
        kept = {f"{t:g}": round(float(cumulative_energy_m2(w_max / (2 * math.pi), 1.0, t) / zeroth_moment_m2(1.0)), 4)
                for t in PERIODS_S}
        rows.append({"hull": label, "L_pp_m": p.L_pp_m, "omega_max_rad_s": round(w_max, 3),
                     "panel_length_m": round(p.L_pp_m / PRODUCTION_RESOLUTION.n_length, 2),
                     "energy_share_kept_by_period_s": kept})
    need = {f"{t:g}": {"omega_95_rad_s": round(omega_for_share(0.95, t), 2),
                       "omega_99_rad_s": round(omega_for_share(0.99, t), 2),
                       "panel_m_for_95": round(2 * math.pi * G / omega_for_share(0.95, t) ** 2 / 6, 2)}
            for t in PERIODS_S}
    out = {"what": __doc__.strip().splitlines()[0], "mesh": "production (36 x 8)", "periods_s": PERIODS_S,
           "band_needed": need, "hulls": rows,
           "min_share_by_period_s": {f"{t:g}": min(r["energy_share_kept_by_period_s"][f"{t:g}"] for r in rows)
                                     for t in PERIODS_S}}
    path = Path(__file__).parent / "results" / "energy_kept.json"
    path.write_text(json.dumps(out, indent=1))
    print(json.dumps(out["min_share_by_period_s"]), json.dumps(need["4"]), json.dumps(need["8"]))
    for r in rows:
        print(f"{r['hull']:22s} w_max {r['omega_max_rad_s']:.2f}", r["energy_share_kept_by_period_s"])


if __name__ == "__main__":
    main()
