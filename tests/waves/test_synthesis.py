"""Wave synthesis: seeds and phases, record statistics, first-order and Newman drift forces."""
import numpy as np
import pytest

from calmberth.constants import GRAVITY_M_S2
from calmberth.waves import (elevation_m, first_order_force, mean_drift_force, slow_drift_newman, wave_force_records,
                             spectral_significant_height_m, synthesise_components, wavenumber_rad_m,
                             zero_upcrossing, zeroth_moment_m2)


def test_same_seed_same_phases_across_a_sweep():
    base = synthesise_components(0.1, 8.0, seed=42)
    for h in (0.2, 0.3, 0.5, 0.7, 2.0):
        c = synthesise_components(h, 8.0, seed=42)
        np.testing.assert_array_equal(c.phase_rad, base.phase_rad)
        np.testing.assert_allclose(c.amplitude_m, base.amplitude_m * h / 0.1, rtol=1e-12)
        sc = base.scaled_to(h)
        np.testing.assert_allclose(sc.amplitude_m, c.amplitude_m, rtol=1e-12)
        np.testing.assert_array_equal(sc.frequency_hz, c.frequency_hz)
    # phases do not depend on the period, on spreading or on the frequency perturbation either
    for kw in (dict(), dict(s_max=25.0), dict(perturb=True)):
        np.testing.assert_array_equal(synthesise_components(0.5, 12.0, seed=42, **kw).phase_rad, base.phase_rad)
    assert not np.array_equal(synthesise_components(0.1, 8.0, seed=43).phase_rad, base.phase_rad)


def test_equal_energy_discretisation():
    n, h, t = 200, 0.5, 10.0
    c = synthesise_components(h, t, seed=1, n_components=n)
    assert c.m0_m2 == pytest.approx(zeroth_moment_m2(h), rel=1e-12)   # full range: exact
    assert np.all(np.diff(c.frequency_hz) > 0)
    # Goda's closed form of the band medians, f_i = 1.007/T {ln[2N/(2i-1)]}^-1/4 (1.007 = 1.03^1/4)
    i = np.arange(1, n + 1)
    goda = 1.03**0.25 / t * np.log(2 * n / (2 * i - 1)) ** -0.25
    np.testing.assert_allclose(c.frequency_hz, goda, rtol=1e-12)
    # no common frequency step: the smallest spacing is far below the mean spacing
    df = np.diff(c.frequency_hz)
    assert df.min() < 0.5 * df.mean()
    # truncation keeps equal amplitudes, drops the outside energy
    ct = synthesise_components(h, t, seed=1, n_components=n, f_max_hz=0.3)
    assert ct.frequency_hz.max() < 0.3 and ct.m0_m2 < c.m0_m2


@pytest.mark.parametrize("t13", [4.0, 8.0, 15.0])
def test_record_reproduces_h13_and_t13(t13):
    h = 0.5
    c = synthesise_components(h, t13, seed=7, n_components=256)
    dt = t13 / 20.0
    t = np.arange(0.0, 7200.0, dt)              # 2 h: 500-1800 waves
    eta = elevation_m(c, t)
    # 4 sqrt(m0) of the record vs input H1/3: m0 = H^2/16.03 by construction; the sample
    # variance of a 2-h record scatters by ~0.5 % (1 sigma, measured over 8 seeds), so 3 %.
    assert spectral_significant_height_m(eta) == pytest.approx(h, rel=0.03)
    z = zero_upcrossing(eta, dt)
    # Zero-up-crossing H1/3 ~ 3.8 sqrt(m0) = 0.95 H1/3 for wind-wave spectra (Goda 2000, Sec. 2.4);
    # +-5 % for spectral width and sampling.
    assert z.significant_height_m == pytest.approx(0.95 * h, rel=0.05)
    # T1/3 by zero crossings: Goda (2000, Eq. 2.12, from simulations) gives T1/3 = 0.88 Tp for a
    # gamma = 1 spectrum; with Tp = 1.05 T1/3 of this spectrum that is 0.925 x the nominal T1/3.
    # Within 10 % of the input, and within 4 % of Goda's simulated ratio (scatter over seeds
    # is ~0.6 %, plus the dt = T/20 sampling of the short high-frequency waves).
    assert z.significant_period_s == pytest.approx(t13, rel=0.10)
    assert z.significant_period_s == pytest.approx(0.925 * t13, rel=0.04)


def test_first_order_force_transfer():
    c = synthesise_components(0.5, 8.0, seed=3, n_components=64)
    t = np.linspace(0, 600, 3001)
    eta = elevation_m(c, t)
    np.testing.assert_allclose(first_order_force(c, np.ones(64), t), eta, atol=1e-12)
    # two DOFs at once, and a callable transfer: X = 2 e^{i pi/2} gives -2 x the quadrature part
    x2 = lambda w, th: np.stack([np.full(w.shape, 3.0 + 0j), np.full(w.shape, 2j)], axis=1)
    f = first_order_force(c, x2, t)
    assert f.shape == (t.size, 2)
    np.testing.assert_allclose(f[:, 0], 3 * eta, atol=1e-12)
    quad = -(np.sin(np.outer(t, c.omega_rad_s) + c.phase_rad) @ c.amplitude_m)
    np.testing.assert_allclose(f[:, 1], 2 * quad, atol=1e-12)


def test_newman_equals_double_sum():
    n = 20
    c = synthesise_components(1.0, 10.0, seed=5, n_components=n)
    d = 1e4 * (1.0 + np.linspace(0, 2, n) ** 2)          # [N/m^2], varies with frequency
    t = np.linspace(0, 500, 1001)
    psi = np.outer(t, c.omega_rad_s) + c.phase_rad
    a = c.amplitude_m
    brute = np.zeros(t.size)
    for i in range(n):
        for j in range(n):
            brute += a[i] * a[j] * 0.5 * (d[i] + d[j]) * np.cos(psi[:, i] - psi[:, j])
    # Same sum, factorised: rounding only
    np.testing.assert_allclose(slow_drift_newman(c, d, t), brute, rtol=1e-10, atol=1e-8 * brute.max())


def test_newman_constant_coefficient_is_envelope_squared_and_mean():
    c = synthesise_components(1.0, 8.0, seed=9, n_components=256)
    t = np.arange(0, 7200.0, 0.5)
    dcoef = 5e4
    f2 = slow_drift_newman(c, np.full(256, dcoef), t)
    # with D constant, F2 = D |sum a e^{i psi}|^2 >= 0 (squared envelope)
    assert np.all(f2 >= 0)
    psi = np.outer(t[:500], c.omega_rad_s) + c.phase_rad
    env2 = np.abs(np.exp(1j * psi) @ c.amplitude_m) ** 2
    np.testing.assert_allclose(f2[:500], dcoef * env2, rtol=1e-10)
    # time mean -> sum a^2 D; the envelope of a 2-h record averages to within ~2 % (1 sigma ~0.7 %)
    assert f2.mean() == pytest.approx(float(mean_drift_force(c, np.full(256, dcoef))), rel=0.04)
    # two DOFs, and slowly varying: almost no energy at wave frequencies
    f2d = slow_drift_newman(c, np.stack([np.full(256, dcoef), np.full(256, -dcoef)], 1), t[:2000])
    np.testing.assert_allclose(f2d[:, 1], -f2d[:, 0])
    # Slowly varying: no sum-frequency (2 f) content. Above 1.5 f_p the Newman record holds
    # ~5 % of its variance (the tail of the difference-frequency spectrum of a broad sea);
    # the squared form 2 D eta^2, which keeps the sum frequencies, holds ~50 %. Limit 10 %.
    fr = np.fft.rfftfreq(t.size, 0.5)
    fp = 1.0 / (1.05 * 8.0)

    def high_fraction(x):
        spec = np.abs(np.fft.rfft(x - x.mean())) ** 2
        return spec[fr > 1.5 * fp].sum() / spec.sum()

    assert high_fraction(f2) < 0.10
    assert high_fraction(2 * dcoef * elevation_m(c, t) ** 2) > 0.3


def test_directional_spreading():
    th0 = np.radians(-30.0)
    lc = synthesise_components(0.5, 8.0, seed=11, direction_rad=th0)
    assert np.all(lc.direction_rad == th0)
    spreads = []
    for smax in (10.0, 75.0):
        c = synthesise_components(0.5, 8.0, seed=11, n_components=512, direction_rad=th0, s_max=smax)
        rel = np.angle(np.exp(1j * (c.direction_rad - th0)))
        # circular mean within 5°: 512 draws of a spread of ~20-40° give a standard error ~1-2°
        assert abs(np.angle(np.mean(np.exp(1j * rel)))) < np.radians(5.0)
        spreads.append(np.std(rel))
    assert spreads[1] < spreads[0]                    # larger s_max, narrower sea


def test_dispersion():
    w = np.array([0.3, 1.0, 2.0])
    k_deep = wavenumber_rad_m(w)
    np.testing.assert_allclose(k_deep, w**2 / GRAVITY_M_S2)
    h = 12.0
    k = wavenumber_rad_m(w, h)
    np.testing.assert_allclose(GRAVITY_M_S2 * k * np.tanh(k * h), w**2, rtol=1e-12)
    # shallow limit k ~ w / sqrt(g h) for k h << 1 (k h = 0.03 here, error ~ (kh)^2/6)
    assert wavenumber_rad_m(0.01, 1.0) == pytest.approx(0.01 / np.sqrt(GRAVITY_M_S2), rel=1e-3)


def test_elevation_at_a_point_has_travel_delay():
    c = synthesise_components(0.5, 8.0, seed=2, n_components=128, water_depth_m=None)
    t = np.arange(0, 300, 0.25)
    x = 50.0
    # deep water, long-crested along +x: the record at x equals the origin record with each
    # component phase-shifted by -k x (checked component-wise via the transfer function)
    shifted = first_order_force(c, np.exp(-1j * c.wavenumber_rad_m * x), t)
    np.testing.assert_allclose(elevation_m(c, t, x_m=x), shifted, atol=1e-12)


def _direct_phasors(c, t):
    """The direct arithmetic: one complex exponential per entry."""
    return np.exp(1j * (np.asarray(t)[:, None] * c.omega_rad_s[None, :] + c.phase_rad[None, :]))


@pytest.mark.parametrize("grid", ["uniform", "non_uniform", "short"])
def test_fast_synthesis_equals_the_direct_sums(grid):
    """wave_force_records (angle addition, one real matrix product, several angles' columns in
    one pass) equals first_order_force / slow_drift_newman and the direct complex sums, 1-D and
    several DOFs, on uniform grids (the solver's) and others."""
    c = synthesise_components(0.8, 9.0, seed=21, n_components=200, water_depth_m=15.0, f_max_hz=0.3)
    rng = np.random.default_rng(4)
    t = {"uniform": np.arange(9601) * 0.2, "non_uniform": np.sort(rng.uniform(0, 1900, 3000)),
         "short": np.arange(100) * 0.2}[grid]
    x = rng.normal(size=(200, 6)) + 1j * rng.normal(size=(200, 6))
    d = rng.normal(size=(200, 3)) * 1e4
    e = _direct_phasors(c, t)
    f1_ref = (e @ (x * c.amplitude_m[:, None])).real
    big_a, big_b = e @ (d * c.amplitude_m[:, None]), e @ c.amplitude_m
    f2_ref = (big_a * np.conj(big_b)[:, None]).real
    f1, f2 = first_order_force(c, x, t), slow_drift_newman(c, d, t)
    # The phase omega t + phi is rounded either way (~|omega t| 1e-16 = 1e-12 rad at 1,900 s):
    # the evaluations agree to ~1e-13 of the largest value; 1e-11 leaves room.
    for got, want in ((f1, f1_ref), (f2, f2_ref)):
        np.testing.assert_allclose(got, want, rtol=0, atol=1e-11 * np.abs(want).max())
    g1, g2 = wave_force_records(c, np.concatenate([x, 2 * x], axis=1), np.concatenate([d, -d], axis=1), t)
    for got, want in ((g1[:, :6], f1), (g1[:, 6:], 2 * f1), (g2[:, :3], f2), (g2[:, 3:], -f2)):
        np.testing.assert_allclose(got, want, rtol=0, atol=1e-11 * np.abs(want).max())
    h1, h2 = wave_force_records(c, x[:, 2], d[:, 1], t)  # one column: the shapes of the inputs
    assert h1.shape == h2.shape == t.shape
    np.testing.assert_allclose(h1, f1[:, 2], rtol=0, atol=1e-11 * np.abs(f1).max())
    np.testing.assert_allclose(h2, f2[:, 1], rtol=0, atol=1e-11 * np.abs(f2).max())


def _records(seed, n_components, t):
    c = synthesise_components(0.8, 9.0, seed=seed, n_components=n_components, water_depth_m=15.0, f_max_hz=0.3)
    rng = np.random.default_rng(seed)
    x = rng.normal(size=(n_components, 12)) + 1j * rng.normal(size=(n_components, 12))
    d = rng.normal(size=(n_components, 6)) * 1e4
    return c, x, d, t


def test_the_synthesis_work_arrays_leave_no_trace_between_calls():
    """wave_force_records keeps its block arrays per thread between calls: a call after a
    larger one (other components, another record), and calls in several threads at once, give
    bit for bit what a fresh thread gives."""
    import threading

    big, small = _records(3, 300, np.arange(9601) * 0.2), _records(5, 120, np.arange(3000) * 0.2)

    def fresh(args):
        out = []
        th = threading.Thread(target=lambda: out.append(wave_force_records(*args)))
        th.start(), th.join()
        return out[0]

    want_small, want_big = fresh(small), fresh(big)
    wave_force_records(*big)
    got = wave_force_records(*small)
    for g, w in zip(got, want_small):
        assert np.array_equal(g, w)
    results = {}
    threads = [threading.Thread(target=lambda k=k, a=a: results.__setitem__(k, wave_force_records(*a)))
               for k, a in enumerate([big, small, big, small])]
    for th in threads:
        th.start()
    for th in threads:
        th.join()
    for k, w in enumerate([want_big, want_small, want_big, want_small]):
        assert all(np.array_equal(g, ww) for g, ww in zip(results[k], w))


def test_a_repeated_synthesis_allocates_no_new_block_array():
    """The second call of the same size reuses the first one's block arrays: its peak of
    traced memory stays below one block of phasors (2048 steps x 300 components, complex:
    9.8 MB), which a new array per block or per call would reach.  (A fresh block array is
    an mmap and page faults in a Dask worker: about 10 % of the time loop there.)"""
    import tracemalloc

    args = _records(3, 300, np.arange(9601) * 0.2)
    wave_force_records(*args)
    tracemalloc.start()
    try:
        tracemalloc.reset_peak()
        f1, f2 = wave_force_records(*args)
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    block_bytes = 2048 * 300 * 16
    outputs = f1.nbytes + f2.nbytes  # 0.9 + 0.5 MB, and the weights (0.1 MB)
    assert peak < outputs + block_bytes / 4, (peak, outputs)
