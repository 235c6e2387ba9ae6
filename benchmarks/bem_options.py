"""Further speed-ups of the hydrodynamic database, measured (issue 11, item 2): none is the default.

Usage: python benchmarks/bem_options.py [hull_label ...]
Writes benchmarks/results/bem_options.json.

70-85 % of a database is capytaine's finite-depth Green function (docs/solver/hydrodynamics.md),
so the remaining levers change what is evaluated, not how the linear algebra is ordered. Each is
measured here for its time and for its change of the results, against the "within 1 %" of the
issue (errors scaled as :func:`calmberth.hydrodynamics.compare_databases` scales them):

* ``lid_below_irregular``: the interior lid (216 of 792 panels per ship) only removes the
  irregular frequencies, which start at the first interior sloshing frequency
  (:func:`calmberth.geometry.first_irregular_frequency_rad_s`); below it the problem without a
  lid is regular, so the lid could be dropped there (the Green-function matrices shrink by
  (576/792)^2). Measured per frequency, as a function of omega / omega_irr: the change of A, B
  and F = F_FK + F_D from dropping the lid, open water and quay wall, and the CPU time.
* ``database_with_the_option``: the whole production database with
  ``HydroSettings(lid_from_irregular_ratio=RATIO)`` against the default (the lid everywhere),
  side by side: wall time with two worker processes of one thread, CPU time of this process and
  its workers, and :func:`~calmberth.hydrodynamics.compare_databases` of the two.
* ``green_function_variants``: capytaine's other settings of the same Green function at the
  production mesh and two frequencies -- the legacy finite-depth method, the high-frequency
  singularity variant, a quarter of the tabulation's integration points -- time and the largest
  change of the S and K matrices relative to their largest entry.

One BLAS/OpenMP thread, CPU time (process_time), the load average before and after.
"""
from __future__ import annotations

import dataclasses
import json
import os
import resource
import platform
import sys
import time
from pathlib import Path

import numpy as np
import threadpoolctl

from calmberth.geometry import PRODUCTION_RESOLUTION, catalogue_hull, first_irregular_frequency_rad_s
from calmberth.hydrodynamics import berth_settings
from calmberth.hydrodynamics import database as db

DEFAULT_HULLS = ["general_cargo_10000", "tanker_1000"]
#: the option's ratio measured (within 1 % up to about 0.32-0.41 omega_irr, see lid_below_irregular)
RATIO = 0.3


def _errors(with_lid: list, without: list) -> dict:
    """Per frequency: max |dA_ij| / sqrt(P_i P_j), the same for B, max |dF| / max_omega |F|."""
    out = {}
    for key in ("A", "B", "F"):
        get = (lambda r: r["FK"] + r["FD"]) if key == "F" else (lambda r: r[key])
        x = np.array([get(r) for r in with_lid])
        y = np.array([get(r) for r in without])
        if key == "F":
            peak = np.abs(x).max(axis=0)
            err = np.abs(x - y) / np.maximum(peak, 1e-9 * peak.max())
            out[key] = err.max(axis=(1, 2))
        else:
            d = np.abs(np.einsum("fii->fi", x)).max(axis=0)
            out[key] = (np.abs(x - y) / np.sqrt(np.outer(d, d))).max(axis=(1, 2))
    return {k: [round(float(e), 5) for e in v] for k, v in out.items()}


def lid_below_irregular(label: str) -> dict:
    p, s, _ = berth_settings(catalogue_hull(label), PRODUCTION_RESOLUTION)
    w_irr = first_irregular_frequency_rad_s(p)
    omegas = [float(w) for w in s.omegas_rad_s[::2]]
    row = {"omega_irr_rad_s": round(w_irr, 4), "omega_rad_s": omegas,
           "omega_over_omega_irr": [round(w / w_irr, 3) for w in omegas]}
    for wall in (False, True):
        name = "quay_wall" if wall else "open_water"
        res, cpu, faces = {}, {}, {}
        for lid in (True, False):
            cfg = db._Configuration(p, s, wall, lid)
            t = time.process_time()
            res[lid] = [cfg.solve_frequency(w) for w in omegas]
            cpu[lid] = (time.process_time() - t) / len(omegas)
            faces[lid] = int(cfg.geometry.merged.nb_faces)
        err = _errors(res[True], res[False])
        within = [all(err[k][i] <= 0.01 for k in err) for i in range(len(omegas))]
        first_miss = next((i for i, ok in enumerate(within) if not ok), len(omegas))
        row[name] = {"faces": {"with_lid": faces[True], "without_lid": faces[False]},
                     "cpu_s_per_frequency": {"with_lid": round(cpu[True], 3), "without_lid": round(cpu[False], 3)},
                     "change_from_dropping_the_lid": err,
                     "within_1_percent_up_to_omega_over_omega_irr":
                         row["omega_over_omega_irr"][first_miss - 1] if first_miss else None}
    return row


def _cpu_s() -> float:
    own, kids = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
    return own.ru_utime + own.ru_stime + kids.ru_utime + kids.ru_stime


def database_with_the_option(label: str) -> dict:
    from calmberth.hydrodynamics import compare_databases, compute_database

    p, s, _ = berth_settings(catalogue_hull(label), PRODUCTION_RESOLUTION)
    row, dbs = {"ratio": RATIO}, {}
    for name, settings in (("default", s), ("option", dataclasses.replace(s, lid_from_irregular_ratio=RATIO))):
        load = os.getloadavg()[0]
        t, c = time.perf_counter(), _cpu_s()
        dbs[name] = compute_database(p, settings, n_jobs=2)
        row[name] = {"wall_s": round(time.perf_counter() - t, 1), "cpu_s": round(_cpu_s() - c, 1),
                     "load_average_1_min_before": round(load, 2)}
    row["bem_frequencies_without_lid"] = int(sum(not dataclasses.replace(s, lid_from_irregular_ratio=RATIO).lid_at(p, w)
                                                 for w in s.omegas_rad_s))
    row["of_frequencies"] = len(s.omegas_rad_s)
    row["cpu_saved"] = round(1 - row["option"]["cpu_s"] / row["default"]["cpu_s"], 3)
    diff = compare_databases(dbs["option"], dbs["default"])
    row["change"] = {k: float(f"{v:.3g}") for k, v in diff.items() if k != "by_configuration"}
    return row


def green_function_variants(label: str) -> dict:
    import capytaine as cpt
    from calmberth.hydrodynamics.database import wavenumber_rad_m

    p, s, _ = berth_settings(catalogue_hull(label), PRODUCTION_RESOLUTION)
    g = db._Configuration(p, s, True).geometry
    h = s.water_depth_m
    base = dict(finite_depth_prony_decomposition_method="fortran", floating_point_precision="float32")
    variants = {"production": {}, "legacy_finite_depth": {"finite_depth_method": "legacy"},
                "high_freq_singularities": {"gf_singularities": "high_freq"},
                "tabulation_251_points": {"tabulation_nb_integration_points": 251}}
    rows = {}
    for omega in (0.3, 1.0):
        k = wavenumber_rad_m(omega, h)
        kw = dict(free_surface=0.0, water_depth=h, wavenumber=k, adjoint_double_layer=True,
                  early_dot_product=True, diagonal_term_in_double_layer=True)
        ref = None
        for name, extra in variants.items():
            gf = cpt.Delhommeau(**base, **extra)
            gf.evaluate(g.merged, g.quarter, **kw)  # the tabulation is built outside the timing
            t = time.process_time()
            S, K = gf.evaluate(g.merged, g.quarter, **kw)
            dt = time.process_time() - t
            S, K = np.asarray(S), np.asarray(K)
            if ref is None:
                ref = (S, K)
            rows.setdefault(name, {})[f"omega_{omega}"] = {
                "cpu_s": round(dt, 3),
                "S_change": float(f"{np.abs(S - ref[0]).max() / np.abs(ref[0]).max():.3g}"),
                "K_change": float(f"{np.abs(K - ref[1]).max() / np.abs(ref[1]).max():.3g}")}
    return {"hull": label, "faces": [int(g.merged.nb_faces), int(g.quarter.nb_faces)], "variants": rows}


def main(argv):
    hulls = argv or DEFAULT_HULLS
    threadpoolctl.threadpool_limits(1)
    load0 = os.getloadavg()
    out = {"what": __doc__.split("\n")[0], "machine": {"python": platform.python_version(), "cpus": os.cpu_count()},
           "date": time.strftime("%Y-%m-%d %H:%M"), "threads": 1,
           "load_average_before": [round(x, 2) for x in load0]}
    out["lid_below_irregular"] = {h: lid_below_irregular(h) for h in hulls}
    out["green_function_variants"] = green_function_variants(hulls[0])
    threadpoolctl.threadpool_limits(None)  # the database's workers set their own one thread
    out["database_with_the_option"] = {h: database_with_the_option(h) for h in hulls}
    out["load_average_after"] = [round(x, 2) for x in os.getloadavg()]
    path = Path(__file__).parent / "results" / "bem_options.json"
    path.write_text(json.dumps(out, indent=1))
    print(json.dumps(out, indent=1))


if __name__ == "__main__":
    main(sys.argv[1:])
