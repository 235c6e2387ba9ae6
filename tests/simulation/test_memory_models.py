"""The two memory models on the assembled moored ship: the state-space realisation of every
catalogue hull is stable and passive; the compiled convolution loop is today's numpy loop; the
state-space loop gives the convolution's statistics within the records' sampling error.

Hydrodynamic databases from tests/data/hydro (coarse mesh), as the other solver tests.
"""

import math

import numpy as np
import pytest

from calmberth.catalogue import load_catalogue
from calmberth.motions.compiled import Forcing, RestraintArrays, integrate_compiled
from calmberth.motions.integrate import ramp
from calmberth.motions.state_space import identify_memory, passivity_grid
from calmberth.simulation import build_moored_ship

from .decay_settings import (DECAY_HYDRO, DECAY_SETTINGS, PLAUSIBILITY_HYDRO, PLAUSIBILITY_SETTINGS, PLAUSIBILITY_SHIP,
                             hull_cases)

HULLS = list(hull_cases())


def _memory(model):
    ds, s = model.hydro, model.settings
    return identify_memory(ds["omega"].values, ds["added_mass"].values, ds["radiation_damping"].values,
                           model.added_mass_inf, s.memory_s, dt_s=s.dt_s)


@pytest.mark.slow
@pytest.mark.parametrize("label,ship", HULLS, ids=[h[0] for h in HULLS])
def test_state_space_memory_is_stable_and_passive(label, ship):
    model = build_moored_ship(ship, settings=DECAY_SETTINGS, **DECAY_HYDRO)
    ssm = _memory(model)
    p = ssm.passivity
    assert p.stable and np.all(ssm.poles.real < 0), label
    assert p.passive, f"{label}: {p}"
    assert all(f.tolerance_met for f in ssm.fits), label
    # An independent check of the report: the Hermitian part of K~(omega), each DOF scaled by
    # its peak damping, is positive semi-definite on the scan grid and on a uniform grid.
    b = model.hydro["radiation_damping"].values
    pk = np.abs(np.einsum("wii->wi", b)).max(axis=0)
    w = np.concatenate([passivity_grid(ssm), np.linspace(0.0, 20.0, 4001)])
    h = ssm.frequency_response(w) / np.sqrt(np.outer(pk, pk))[None]
    herm = 0.5 * (h + np.conj(np.transpose(h, (0, 2, 1))))
    assert np.linalg.eigvalsh(herm)[:, 0].min() >= -1e-9, label
    # The realisation adds nothing that matters to the convolution's own error against the BEM
    # in the wave band, and stays within 0.5 % of the peak damping at the slow-drift periods
    # (the passivity enforcement moves the fit mostly above the BEM's last frequency).
    for f in ssm.fits:
        if f.order:
            assert f.b_error - f.b_error_convolution < 0.005, (label, f)
            assert f.a_error - f.a_error_convolution < 0.005, (label, f)
            assert f.frequency_error_slow < 0.005, (label, f)


@pytest.fixture(scope="module")
def plausibility_model():
    """The plausibility model with the reference memory (its simulate() is the numpy loop)."""
    return build_moored_ship(load_catalogue().case(*PLAUSIBILITY_SHIP).ship, settings=PLAUSIBILITY_SETTINGS.model_copy(
        update={"memory_model": "convolution"}), **PLAUSIBILITY_HYDRO)


def _unit_records(model, periods, angles, seeds, n_steps):
    s = model.settings
    t = np.arange(n_steps + 1) * s.dt_s
    f1, f2, keys = [], [], []
    for seed in seeds:
        for p in periods:
            for a in angles:
                x1, x2 = model.wave_forces(1.0, p, a, t, seed=seed)
                f1.append(x1)
                f2.append(x2)
                keys.append((seed, p, a))
    return np.array(f1), np.array(f2), keys, t


def test_compiled_convolution_equals_the_numpy_loop_on_the_moored_ship(plausibility_model):
    m = plausibility_model
    s = m.settings
    n_steps = int(round(200.0 / s.dt_s))  # the contacts are chaotic: round-off grows with time
    f1, f2, _, t = _unit_records(m, (6.0, 12.0), (15.0, 60.0), (s.seed,), n_steps)
    heights = (0.3, 0.7)
    unit = np.repeat(np.arange(len(f1)), len(heights))
    height = np.tile(heights, len(f1))
    r = ramp(t, s.ramp_s)
    forces = np.stack([r[:, None] * (h * f1[u] + h * h * f2[u]) for u, h in zip(unit, height)])
    ref = m.simulate(forces)
    x0 = np.repeat(m.equilibrium[None], unit.size, axis=0)
    got = integrate_compiled(m.system, n_steps, Forcing(f1, f2, unit, height, r),
                             RestraintArrays.from_objects(m.lines, m.fenders), x0, record_every=1,
                             keep_from=int(math.ceil((s.ramp_s - 1e-9) / s.dt_s)), reference_point_m=m.reference_point_m)
    dev = np.abs(got.record.displacement - ref.record.displacement).max()
    assert dev <= 1e-9 * np.abs(ref.record.displacement - m.equilibrium).max()
    np.testing.assert_allclose(got.max_tension_n, ref.restraint.max_tension_n, rtol=1e-9)
    np.testing.assert_allclose(got.max_deflection_m, ref.restraint.max_deflection_m, rtol=1e-9, atol=1e-12)
    a, b = ref.statistics(), got.statistics(m.equilibrium)  # the motions at the centre of gravity
    for k in a:
        np.testing.assert_allclose(b[k], a[k], rtol=1e-8, atol=1e-12)


@pytest.mark.slow
def test_state_space_statistics_equal_the_convolutions_within_sampling_error(plausibility_model):
    """16 seeds x 2 sea states x 2 heights, 600 s records: the mean of each maximum over the seeds
    with the state-space memory against the convolution's.  Single records decorrelate after a
    few hundred seconds (the contacts are chaotic, docs/solver/motions.md), so the test is on the
    statistic the tables use, against its standard error."""
    m = plausibility_model
    s = m.settings
    n_steps = int(round((s.ramp_s + s.duration_s) / s.dt_s))
    seeds = list(range(s.seed, s.seed + 16))
    f1, f2, keys, t = _unit_records(m, (8.0, 12.0), (60.0,), seeds, n_steps)
    heights = (0.3, 0.5)
    unit = np.repeat(np.arange(len(f1)), len(heights))
    height = np.tile(heights, len(f1))
    fc = Forcing(f1, f2, unit, height, ramp(t, s.ramp_s))
    ra = RestraintArrays.from_objects(m.lines, m.fenders)
    x0 = np.repeat(m.equilibrium[None], unit.size, axis=0)
    keep = int(round(s.ramp_s / s.dt_s))
    point = m.reference_point_m
    conv = integrate_compiled(m.system, n_steps, fc, ra, x0, keep_from=keep, reference_point_m=point
                              ).statistics(m.equilibrium)
    ss = integrate_compiled(m.system, n_steps, fc, ra, x0, keep_from=keep, memory_model="state_space",
                            state_space=_memory(m), reference_point_m=point).statistics(m.equilibrium)
    n_seed = len(seeds)
    worst = 0.0
    for name in conv:
        a = conv[name].reshape(n_seed, -1)
        b = ss[name].reshape(n_seed, -1)
        d = b - a
        se = d.std(axis=0, ddof=1) / math.sqrt(n_seed)
        # 3 standard errors of the paired difference, plus 1 % of the value for the
        # realisation's own (deterministic) difference
        bound = 3.0 * se + 0.01 * np.abs(a.mean(axis=0))
        assert np.all(np.abs(d.mean(axis=0)) <= bound), (name, d.mean(axis=0), bound)
        worst = max(worst, float(np.max(np.abs(d.mean(axis=0)) / np.maximum(se, 1e-300))))
    assert worst > 0  # the two runs are different computations


def test_batch_of_sea_states_equals_simulate_cases(plausibility_model):
    """motions.batch.run_cases (grouped wave synthesis, the compiled loop, statistics in the loop)
    against today's simulate_cases (per-angle synthesis, numpy loop, statistics of the record)."""
    from dataclasses import replace

    from calmberth.motions.batch import run_cases
    from calmberth.simulation import simulate_cases

    m = plausibility_model
    short = replace(m, settings=m.settings.model_copy(update={"duration_s": 140.0}))  # chaos: keep records short
    cases = [(0.3, 6.0, 15.0), (0.7, 6.0, 15.0), (0.5, 12.0, 60.0), (0.5, 6.0, 60.0)]
    seeds = [1994, 1994, 1995, 1996]
    ref, t = simulate_cases(short, cases, seeds=seeds)
    got, t2 = run_cases(short, cases, seeds=seeds, memory_model="convolution", record_every=1)
    np.testing.assert_array_equal(t, t2)
    scale = np.abs(ref.record.displacement - m.equilibrium).max()
    assert np.abs(got.record.displacement - ref.record.displacement).max() <= 1e-9 * scale
    a, b = ref.statistics(), got.statistics(m.equilibrium)
    assert a.keys() == b.keys()
    for k in a:
        np.testing.assert_allclose(b[k], a[k], rtol=1e-8, atol=1e-12)


def test_the_model_carries_its_state_space_memory_and_reports_its_fit():
    """build_moored_ship identifies the memory (default memory_model), keeps it beside the
    database, and the model's info -- a table's provenance, /detail -- reports its fit."""
    from calmberth.simulation import case_statistics, simulate_cases

    ship = load_catalogue().case(*PLAUSIBILITY_SHIP).ship
    settings = PLAUSIBILITY_SETTINGS.model_copy(update={"duration_s": 200.0})
    assert settings.memory_model == "state_space"
    m = build_moored_ship(ship, settings=settings, **PLAUSIBILITY_HYDRO)
    info = m.info["memory"]
    assert m.memory is not None and info["model"] == "state_space"
    rep = info["state_space"]
    assert rep["passivity"]["passive"] and rep["passivity"]["stable"] and rep["tolerance_met"]
    assert {p["influenced"] for p in rep["pairs"]} == {"surge", "sway", "heave", "roll", "pitch", "yaw"}
    again = build_moored_ship(ship, settings=settings, **PLAUSIBILITY_HYDRO)
    assert again.info["memory"]["cached"] and again.info["memory"]["cache_file"] == info["cache_file"]
    np.testing.assert_array_equal(again.memory.poles, m.memory.poles)
    # the compiled loop's statistics: from the record (simulate) and accumulated (the sweep's)
    cases = [(0.3, 8.0, 15.0), (0.5, 12.0, 60.0)]
    a = simulate_cases(m, cases)[0].statistics()
    b = case_statistics(m, cases)
    for k in a:
        np.testing.assert_allclose(b[k], a[k], rtol=1e-12, atol=1e-15)
    conv = build_moored_ship(ship, settings=settings.model_copy(update={"memory_model": "convolution"}),
                             **PLAUSIBILITY_HYDRO)
    assert conv.memory is None and conv.info["memory"] == {"model": "convolution", "memory_s": settings.memory_s}


def test_memory_model_is_a_solver_setting_in_the_request_hash():
    from pydantic import ValidationError

    from calmberth.allowable.request import SolverSettings, catalogue_request

    ss = catalogue_request("general_cargo", 10000)
    conv = catalogue_request("general_cargo", 10000, solver=SolverSettings(memory_model="convolution"))
    assert ss.solver.memory_model == "state_space" and ss.content_hash() != conv.content_hash()
    assert int(ss.solver_version.split("solver-")[1].split("+")[0]) >= 5  # the memory model came with solver 5
    with pytest.raises(ValidationError, match="memory_model"):
        SolverSettings(memory_model="fft")
