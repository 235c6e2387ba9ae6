"""Time integration of the Cummins equation for many cases at once.

One job: step

    (M + A_inf) x''(t) + integral_0^t K(t - tau) x'(tau) dtau + B_v x'(t) + C x(t)
        = F_wave(t) + F_nl(x, x', history)

forward in time with a fixed step, vectorised over an axis of independent cases (a sweep of
heights, periods and angles shares one ship, so one loop over time serves all of them).

Scheme: classical 4-stage Runge-Kutta for the state (x, x'); the memory integral is evaluated
once per step by direct convolution of the stored velocity history with the retardation kernel
sampled at the time step (trapezoidal rule), and linearly extrapolated across the step's stages.
The nonlinear forces (mooring lines, fenders) are evaluated at every stage; their hysteresis
state is committed once per step at the accepted displacement.

Depends on: numpy.

References
----------
.. [1] Cummins, W. E. (1962). The impulse response function and ship motions. DTMB Report 1661.
.. [2] van Oortmerssen, G. (1976). The motions of a moored ship in waves. NSMB Publ. 510.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from threadpoolctl import threadpool_limits


@dataclass(frozen=True)
class LinearSystem:
    """The linear part of the equation of motion (SI units, 6 DOF about the reference point).

    Attributes
    ----------
    inertia : (6, 6) rigid-body mass matrix M plus infinite-frequency added mass A_inf [kg, kg m, kg m^2]
    damping : (6, 6) linear viscous damping B_v [N s/m, N m s/rad]
    stiffness : (6, 6) hydrostatic restoring C [N/m, N m/rad]
    kernel : (n_lag, 6, 6) retardation functions K(k dt), k = 0 .. n_lag-1 [N/m, N m/rad per s]
    dt_s : time step at which the kernel is sampled [s]
    """

    inertia: np.ndarray
    damping: np.ndarray
    stiffness: np.ndarray
    kernel: np.ndarray
    dt_s: float


#: nonlinear(disp (n, 6), vel (n, 6), commit: bool) -> force (n, 6); with commit=True the
#: callable also updates its history state (fender hysteresis) at this accepted displacement.
NonlinearForce = Callable[[np.ndarray, np.ndarray, bool], np.ndarray]
#: external(step_index) -> (n, 6) wave force at t = step * dt; stages use the half step by
#: linear interpolation between the records, so records are given at the integer steps only.
ExternalForce = Callable[[int], np.ndarray]


@dataclass
class Record:
    """Output of :func:`integrate`: displacement and velocity at every ``record_every`` step."""

    time_s: np.ndarray  # (n_out,)
    displacement: np.ndarray  # (n_cases, n_out, 6) [m, rad]
    velocity: np.ndarray  # (n_cases, n_out, 6) [m/s, rad/s]


def ramp(time_s: np.ndarray, ramp_s: float) -> np.ndarray:
    """Half-cosine start-up ramp from 0 to 1 over ``ramp_s`` [s] (avoids a start-up transient)."""
    if ramp_s <= 0:
        return np.ones_like(time_s)
    r = np.clip(time_s / ramp_s, 0.0, 1.0)
    return 0.5 * (1.0 - np.cos(np.pi * r))


def integrate(
    system: LinearSystem,
    n_steps: int,
    external: ExternalForce,
    nonlinear: NonlinearForce | None,
    x0: np.ndarray,
    record_every: int = 1,
    progress: Callable[[int, int], None] | None = None,
) -> Record:
    """Integrate the Cummins equation for ``n_cases`` cases from rest at ``x0``.

    Parameters
    ----------
    system : the linear part; its ``dt_s`` is the integration step [s]
    n_steps : number of steps
    external : wave force per step, shape (n_cases, 6) [N, N m]
    nonlinear : mooring and fender forces, or None
    x0 : (n_cases, 6) initial displacement [m, rad] (the pretensioned equilibrium)
    record_every : keep every k-th step
    progress : called as progress(step, n_steps) about 50 times over the run

    Returns
    -------
    Record
    """
    dt = float(system.dt_s)
    x = np.array(x0, dtype=float, copy=True)
    n_cases = x.shape[0]
    v = np.zeros_like(x)
    minv = np.linalg.inv(system.inertia)
    kern = np.asarray(system.kernel, dtype=float)  # (n_lag, 6, 6)
    n_lag = kern.shape[0]
    # Trapezoidal weights of the convolution: the newest and the oldest sample count half.
    w = np.full(n_lag, dt)
    w[0] = w[-1] = 0.5 * dt
    kw = kern * w[:, None, None]  # (n_lag, 6, 6)
    # The convolution as one matrix product: the velocity history lives in a buffer of twice
    # the kernel length, written at p and p - n_lag, so the last n_lag samples are always the
    # contiguous window buf[p - n_lag + 1 : p + 1] (oldest first); the kernel is stored reversed
    # to match, as a (6, n_lag * 6) matrix.
    k_rev = np.ascontiguousarray(kw[::-1].transpose(1, 0, 2).reshape(6, n_lag * 6))
    buf = np.zeros((2 * n_lag, 6, n_cases))
    bv, c = system.damping, system.stiffness
    pos = n_lag - 1
    n_out = n_steps // record_every + 1
    out_x = np.empty((n_cases, n_out, 6))
    out_v = np.empty((n_cases, n_out, 6))
    out_x[:, 0], out_v[:, 0] = x, v

    def memory() -> np.ndarray:
        window = buf[pos - n_lag + 1: pos + 1].reshape(n_lag * 6, n_cases)
        return (k_rev @ window).T

    def accel(xs, vs, f_ext, mu, commit=False):
        f = f_ext - mu - vs @ bv.T - xs @ c.T
        if nonlinear is not None:
            f = f + nonlinear(xs, vs, commit)
        return f @ minv.T

    every = max(1, n_steps // 50)
    mu_prev = np.zeros_like(x)
    f_now = external(0)
    # The static offset of the nonlinear forces at x0 is part of the equilibrium: the
    # caller chooses x0 so that C x0 balances the mooring and fender forces (see motions.model).
    # One BLAS thread: the products here are small (6 x 6 n_lag by 6 n_lag x n_cases), where a
    # second thread gains little on an idle machine and loses up to 10x when the other core is
    # busy (two jobs, a worker beside the web server); parallelism is across jobs instead
    # (benchmarks/results/simulation.json).
    with threadpool_limits(limits=1, user_api="blas"):
        for n in range(n_steps):
            pos = pos + 1 if pos + 1 < 2 * n_lag else n_lag
            buf[pos] = v.T
            buf[pos - n_lag] = v.T
            mu = memory()
            dmu = mu - mu_prev
            f_next = external(n + 1)
            f_half = 0.5 * (f_now + f_next)
            k1x, k1v = v, accel(x, v, f_now, mu)
            k2x, k2v = v + 0.5 * dt * k1v, accel(x + 0.5 * dt * k1x, v + 0.5 * dt * k1v, f_half, mu + 0.5 * dmu)
            k3x, k3v = v + 0.5 * dt * k2v, accel(x + 0.5 * dt * k2x, v + 0.5 * dt * k2v, f_half, mu + 0.5 * dmu)
            k4x, k4v = v + dt * k3v, accel(x + dt * k3x, v + dt * k3v, f_next, mu + dmu)
            x = x + dt / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x)
            v = v + dt / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v)
            if nonlinear is not None:
                nonlinear(x, v, True)  # commit the hysteresis state at the accepted step
            mu_prev, f_now = mu, f_next
            if (n + 1) % record_every == 0:
                out_x[:, (n + 1) // record_every] = x
                out_v[:, (n + 1) // record_every] = v
            if progress is not None and (n + 1) % every == 0:
                progress(n + 1, n_steps)
            if not np.all(np.isfinite(x)):
                raise FloatingPointError(f"the integration diverged at t = {(n + 1) * dt:.1f} s (reduce the time step)")
    t = np.arange(n_out) * dt * record_every
    return Record(time_s=t, displacement=out_x, velocity=out_v)
