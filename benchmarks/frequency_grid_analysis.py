"""Analysis half of benchmarks/frequency_grid.py (see its docstring); writes
benchmarks/results/frequency_grid.json."""
from __future__ import annotations

import json
import time
from pathlib import Path

import numpy as np
import xarray as xr

from calmberth.hydrodynamics import complex_var, interpolate_frequencies, with_reflection
from calmberth.hydrodynamics.database import upgrade_stored
from calmberth.hydrodynamics.cache import netcdf_engine
from calmberth.motions.retardation import extend_damping_tail, retardation_kernel
from frequency_grid import DENSE, N_PRODUCTION, dense_path, dense_settings
from scipy.interpolate import Akima1DInterpolator, CubicSpline, PchipInterpolator

PROD = np.arange(0, DENSE, 4)  # the 24 production frequencies inside the dense grid
METHODS = ("linear", "pchip", "cubic_spline", "makima")


def _interp(method, x, y, xn):
    if np.iscomplexobj(y):
        return _interp(method, x, y.real, xn) + 1j * _interp(method, x, y.imag, xn)
    if method == "makima":
        return interpolate_frequencies(x, y, xn)
    if method == "pchip":
        return PchipInterpolator(x, y, axis=0)(xn)
    if method == "cubic_spline":
        return CubicSpline(x, y, axis=0)(xn)
    flat = y.reshape(len(x), -1)
    return np.stack([np.interp(xn, x, flat[:, i]) for i in range(flat.shape[1])], 1).reshape((len(xn),) + y.shape[1:])


def _channels(d):
    """A, B (pairs over sqrt of diagonal peaks), exciting force (per channel peak): the
    normalisation of compare_databases, as one complex matrix (omega, channel)."""
    A, B = d.added_mass.values, d.radiation_damping.values
    F = complex_var(d, "excitation_force").transpose("omega", "wave_direction_deg", "influenced_dof").values
    out = {}
    for name, X in (("added_mass", A), ("radiation_damping", B)):
        dd = np.sqrt(np.abs(np.einsum("wii->wi", X)).max(0))
        sc = np.outer(dd, dd)
        sc[sc == 0] = 1
        out[name] = (X / sc).reshape(len(X), -1)
    sc = np.abs(F).max(0)
    sc[sc == 0] = 1
    out["excitation_force"] = (F / sc).reshape(len(F), -1)
    return out


def _errors(ch, w, idx, tgt, method):
    return {q: round(float(np.abs(_interp(method, w[idx], y[idx], w[tgt]) - y[tgt]).max()), 4) for q, y in ch.items()}


def _adaptive(ch, w, method, tol, start=9):
    """The bisection of compute_database(bem_tolerance=tol) replayed on the dense data."""
    y = np.concatenate(list(ch.values()), axis=1)
    n = len(w)
    idx = set(np.unique(np.round(np.linspace(0, n - 1, start)).astype(int)).tolist())
    open_ = list(zip(sorted(idx)[:-1], sorted(idx)[1:]))
    while open_:
        before = sorted(idx)
        checks = [(a, (a + b) // 2, b) for a, b in open_ if b - a > 1]
        idx |= {m for _, m, _ in checks}
        open_ = []
        for a, m, b in checks:
            if np.abs(_interp(method, w[before], y[before], w[[m]])[0] - y[m]).max() > tol:
                open_ += [(a, m), (m, b)]
    cur = sorted(idx)
    return {"n_bem": len(cur), "max_error_on_dense": round(float(np.abs(_interp(method, w[cur], y[cur], w) - y).max()), 4)}


def _kernel_change(ds, R):
    """Largest change of the motion stage's K(t) (diagonal, 0-60 s, tail as in simulation)
    from the 24 production frequencies to the dense grid, relative to each DOF's peak."""
    b = with_reflection(ds, R) if "quay_wall" in ds.configuration.values else ds.sel(configuration="open_water")
    w, B = b.omega.values, b.radiation_damping.values
    t = np.arange(0, 60.01, 0.2)
    k_d = retardation_kernel(*extend_damping_tail(w, B), t)
    k_p = retardation_kernel(*extend_damping_tail(w[PROD], B[PROD]), t)
    names = [str(x) for x in b.influenced_dof.values]
    return {n: round(float(np.abs(k_p[:, i, i] - k_d[:, i, i]).max() / np.abs(k_d[:, i, i]).max()), 4)
            for i, n in enumerate(names)}


def analyse(labels):
    rows = []
    for label in labels:
        ds = upgrade_stored(xr.open_dataset(dense_path(label), engine=netcdf_engine()).load())
        _, _, R = dense_settings(label)
        w = ds.omega.values
        row = {"hull": label, "omega_range_rad_s": [float(w[0]), float(w[-1])], "n_dense": DENSE,
               "dense_compute_time_s": float(ds.attrs["compute_time_s"]),
               "load_average": [ds.attrs.get("load_average_start"), ds.attrs.get("load_average_end")],
               "kernel_change_production_vs_dense": _kernel_change(ds, R), "configurations": {}}
        for cfg in ds.configuration.values:
            ch = _channels(ds.sel(configuration=cfg))
            grids = {"every_other_production_13": np.unique(np.r_[PROD[::2], PROD[-1]]),
                     "uniform_16": np.unique(np.r_[np.arange(0, DENSE, 6), DENSE - 1]),
                     "production_24": PROD}
            c = {"interpolated_at_production_frequencies": {
                    g: {m: _errors(ch, w, idx, PROD, m) for m in METHODS} for g, idx in grids.items() if g != "production_24"},
                 "production_24_interpolated_to_dense": {m: _errors(ch, w, PROD, np.arange(DENSE), m) for m in METHODS},
                 "adaptive": {f"{m}_tol_{tol}": _adaptive(ch, w, m, tol) for m in ("linear", "pchip", "makima")
                              for tol in (0.01, 0.02)}}
            row["configurations"][str(cfg)] = c
        rows.append(row)
    out = {"what": "frequency-grid convergence (benchmarks/frequency_grid.py)", "date": time.strftime("%Y-%m-%d %H:%M"),
           "errors": "largest |interpolated - BEM| relative to each channel's peak (compare_databases' measure)",
           "n_production": N_PRODUCTION, "results": rows}
    path = Path(__file__).parent / "results" / "frequency_grid.json"
    path.write_text(json.dumps(out, indent=1))
    print(json.dumps(out, indent=1))


if __name__ == "__main__":
    import sys

    from frequency_grid import HULLS

    analyse(sys.argv[1:] or HULLS)
