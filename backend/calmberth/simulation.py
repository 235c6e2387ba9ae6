"""The moored ship at its berth: assemble the model and simulate it (TN-779 step 1).

One job: put the pipeline together -- geometry -> hydrodynamics -> mooring and fenders ->
waves -> motions -> statistics -- for one ship at one berth, and run many cases (heights,
periods, angles) through one vectorised time integration.

Frames.  The hydrodynamics (:mod:`calmberth.hydrodynamics`) work with the quay at +y; the
mooring and fender modules (:mod:`calmberth.mooring`, :mod:`calmberth.fenders`) with the quay
at -y (starboard side to the quay).  Both are right-handed with x forward and z up, so they are
mirror images in the x-z plane: a displacement or force vector maps with
``S = diag(1, -1, 1, -1, 1, -1)`` (y flips; rotations about x and z flip because angular
quantities are pseudo-vectors).  The model integrates in the hydrodynamic frame and calls the
restraint through ``S``.

Modelling choices (with reasons in docs/solver/motions.md and docs/decisions.md):

* roll inertia from the catalogue roll period: the catalogue's T_phi equals 2 pi K_xx /
  sqrt(g GM) for every hull, i.e. it counts no added mass; we trust T_phi and GM, and take the
  dry roll inertia about G as C44 / omega_phi^2 - A44_G(omega_phi);
* viscous roll damping: a linear damping that brings the total roll damping at omega_phi to the
  catalogue's non-dimensional 0.07 of critical;
* retardation functions by direct convolution over ``memory_s``;
* first-order wave forces from the reflection-blended exciting forces; second-order slowly
  varying drift by Newman's approximation from the near-field mean drift coefficients.

Depends on: numpy, scipy, :mod:`calmberth.geometry`, :mod:`calmberth.hydrodynamics`,
:mod:`calmberth.mooring`, :mod:`calmberth.fenders`, :mod:`calmberth.waves`,
:mod:`calmberth.motions`, :mod:`calmberth.allowable`.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from calmberth.catalogue import Ship
from calmberth.motions.integrate import LinearSystem, Record, integrate, ramp
from calmberth.motions.retardation import (
    extend_damping_tail,
    kernel_report,
    ogilvie_added_mass_inf,
    response_from_kernel,
    retardation_kernel,
)
from calmberth.motions.statistics import COMPONENTS, summary

G = 9.81
RHO = 1025.0
#: Mirror between the hydrodynamic frame (quay at +y) and the mooring frame (quay at -y).
MIRROR = np.array([1.0, -1.0, 1.0, -1.0, 1.0, -1.0])
#: Most cases in one vectorised run of a sweep (memory: about 1.4 MB per case for a 1,920 s record).
MAX_BATCH = 480


@dataclass(frozen=True)
class SimulationSettings:
    """Numerical settings of one simulation run.

    duration_s : record kept for the statistics, after the ramp [s]
    ramp_s : start-up ramp [s]
    dt_s : time step [s]
    seed : random wave phases (the same for every height of a sweep)
    n_components : wave components
    memory_s : length of the retardation kernel [s]
    mesh : "coarse" (tests) or "production" panel mesh
    """

    duration_s: float = 1800.0
    ramp_s: float = 120.0
    dt_s: float = 0.2
    seed: int = 1994
    n_components: int = 200
    memory_s: float = 60.0
    mesh: str = "production"
    drift_model: str = "open_water_superposition"
    n_omega: int = 24
    wave_angles_deg: tuple[float, ...] = (15.0, 30.0, 45.0, 60.0)
    drift: bool = True
    drift_method: str = "far_field_open"


def settings_from_solver(solver: Any, **overrides: Any) -> SimulationSettings:
    """The run settings of a request's :class:`~calmberth.allowable.request.SolverSettings`: every
    field the two share by name (duration, ramp, step, seed, components, memory, mesh, frequencies,
    drift model), then ``overrides``."""
    from dataclasses import fields

    shared = {f.name: getattr(solver, f.name) for f in fields(SimulationSettings) if f.name in type(solver).model_fields}
    return SimulationSettings(**{**shared, **overrides})


DRIFT_MODELS = ("open_water_superposition", "near_field_wall")


def mean_drift_coefficients(raw, reflection: float, model: str) -> np.ndarray:
    """Mean drift coefficients D(omega, theta) for (surge, sway, yaw) [N/m^2, N m/m^2].

    ``open_water_superposition`` (default): the ship in open water feels the incident wave at
    theta and the wall-reflected wave of amplitude R a travelling at -theta, each with its
    open-water drift (near-field, checked against capytaine's far field); the reflected wave's
    drift is the mirror image (surge equal, sway and yaw opposite).  The interaction of the two
    wave systems is neglected.
    ``near_field_wall``: the near-field drift of the image-method solution, R-blended.  Next to
    a wall the narrow ship-wall gap (the fender height) resonates; linear potential flow
    without gap damping over-predicts it (Molin 2001; Chen 2004) and the computed sway drift
    reaches several times the full-reflection bound 1/2 rho g L -- kept for comparison only.
    """
    if "drift_force" not in raw:  # a database computed without drift (free-decay tests)
        return np.zeros((raw.sizes["omega"], raw.sizes["wave_direction"], 3))
    if model == "near_field_wall":
        from calmberth.hydrodynamics import with_reflection

        return with_reflection(raw, reflection)["drift_force"].transpose("omega", "wave_direction", "drift_dof").values
    if model != "open_water_superposition":
        raise ValueError(f"unknown drift model {model!r} (one of {', '.join(DRIFT_MODELS)})")
    d_open = raw["drift_force"].sel(configuration="open_water").transpose("omega", "wave_direction", "drift_dof").values
    mirror = np.array([{"Surge": 1.0, "Sway": -1.0, "Yaw": -1.0}[str(n)] for n in raw["drift_dof"].values])
    return d_open * (1.0 + reflection**2 * mirror)


@dataclass
class MooredShip:
    """A ship at its berth, ready to simulate (hydrodynamic frame, SI units)."""

    ship: Ship
    hydro: Any  # xarray.Dataset, reflection-blended
    system: LinearSystem
    mass: np.ndarray
    added_mass_inf: np.ndarray
    stiffness: np.ndarray
    viscous_damping: np.ndarray
    equilibrium: np.ndarray  # (6,) static position under pretension [m, rad]
    lines: Any
    fenders: Any
    omega_rad_s: np.ndarray
    angles_deg: np.ndarray
    excitation: np.ndarray  # (n_w, n_angle, 6) complex, e^{+i omega t} convention [N/m, N m/m]
    drift: np.ndarray  # (n_w, n_angle, 6) real, mean drift per amplitude^2 [N/m^2, N m/m^2]
    settings: SimulationSettings
    info: dict[str, Any] = field(default_factory=dict)

    # ---- forces ----------------------------------------------------------------------------
    def restraint(self, n_cases: int) -> Restraint:
        return Restraint(self.lines, self.fenders, n_cases)

    def transfer(self, omega: np.ndarray, angle_deg: float) -> tuple[np.ndarray, np.ndarray]:
        """X(omega_i) (n, 6) complex and D(omega_i) (n, 6) at one wave angle (linear in omega
        and in angle between computed points; zero beyond the frequency grid)."""
        a = self.angles_deg
        if angle_deg < a[0] - 1e-9 or angle_deg > a[-1] + 1e-9:
            raise ValueError(f"wave angle {angle_deg:g} deg outside the hydrodynamic database's {a[0]:g}-{a[-1]:g} deg")
        j = int(np.clip(np.searchsorted(a, angle_deg) - 1, 0, max(a.size - 2, 0)))
        w = 0.0 if a.size == 1 else float(np.clip((angle_deg - a[j]) / (a[j + 1] - a[j]), 0, 1))
        jn = min(j + 1, a.size - 1)
        x_ang = (1 - w) * self.excitation[:, j] + w * self.excitation[:, jn]
        d_ang = (1 - w) * self.drift[:, j] + w * self.drift[:, jn]
        xs = np.empty((omega.size, 6), complex)
        ds = np.empty((omega.size, 6))
        for k in range(6):
            xs[:, k] = np.interp(omega, self.omega_rad_s, x_ang[:, k].real, left=0, right=0) + 1j * np.interp(
                omega, self.omega_rad_s, x_ang[:, k].imag, left=0, right=0)
            ds[:, k] = np.interp(omega, self.omega_rad_s, d_ang[:, k], left=0, right=0)
        return xs, ds

    def wave_forces(self, height_m: float, period_s: float, angle_deg: float, time_s: np.ndarray,
                    spreading_s_max: float | None = None, seed: int | None = None) -> tuple[np.ndarray, np.ndarray]:
        """First-order and slow-drift force records (n_t, 6) for one sea state [N, N m].

        seed: random phases (default: the settings' seed)."""
        from calmberth.waves import first_order_force, slow_drift_newman, synthesise_components

        s = self.settings
        comp = synthesise_components(
            height_m, period_s, seed=s.seed if seed is None else int(seed), n_components=s.n_components,
            direction_rad=math.radians(angle_deg), s_max=spreading_s_max,
            water_depth_m=self.ship.water_depth_m, f_max_hz=float(self.omega_rad_s[-1]) / (2 * math.pi),
        )
        if spreading_s_max is None:
            x, d = self.transfer(comp.omega_rad_s, angle_deg)
        else:
            def _per(attr):
                def fn(omega, direction):
                    out = np.empty((np.size(omega), 6), complex if attr == 0 else float)
                    for i, (w_i, th_i) in enumerate(zip(np.atleast_1d(omega), np.atleast_1d(direction))):
                        ang = float(np.clip(math.degrees(th_i), self.angles_deg[0], self.angles_deg[-1]))
                        out[i] = self.transfer(np.array([w_i]), ang)[attr][0]
                    return out
                return fn
            x, d = _per(0), _per(1)
        return first_order_force(comp, x, time_s), slow_drift_newman(comp, d, time_s)

    # ---- simulation ------------------------------------------------------------------------
    def simulate(
        self,
        forces: np.ndarray,
        progress: Callable[[int, int], None] | None = None,
        record_every: int = 1,
    ) -> SimulationResult:
        """Integrate ``forces`` (n_cases, n_steps + 1, 6) [N, N m] from the equilibrium."""
        n_cases, n_rec, _ = forces.shape
        n_steps = n_rec - 1
        restraint = self.restraint(n_cases)
        x0 = np.repeat(self.equilibrium[None], n_cases, axis=0)
        restraint(x0, None, True)  # the fenders start at their static compression
        rec = integrate(self.system, n_steps, lambda k: forces[:, k], restraint, x0,
                        record_every=record_every, progress=progress)
        return SimulationResult(record=rec, restraint=restraint, equilibrium=self.equilibrium,
                                ramp_s=self.settings.ramp_s)


@dataclass
class SimulationResult:
    record: Record
    restraint: Restraint
    equilibrium: np.ndarray
    ramp_s: float

    def statistics(self) -> dict[str, np.ndarray]:
        """TN-779 statistics per case over the record after the ramp (see motions.statistics)."""
        keep = self.record.time_s >= self.ramp_s - 1e-9
        x = self.record.displacement[:, keep]
        s = summary(x, np.repeat(self.equilibrium[None], x.shape[0], axis=0), quay_side=+1.0)
        s["fender_deflection_m"] = self.restraint.max_deflection_m.max(axis=1)
        s["line_tension_n"] = self.restraint.max_tension_n.max(axis=1)
        return s


class Restraint:
    """Mooring lines + fenders in the hydrodynamic frame (through the mirror ``S``).

    Records the largest fender deflection and line tension of every case over committed steps.
    """

    def __init__(self, lines: Any, fenders: Any, n_cases: int) -> None:
        self.lines = lines
        self.fenders = fenders
        self.state = fenders.initial_state(n_cases)
        self.max_tension_n = np.zeros((n_cases, lines.n_lines))
        self.max_deflection_m = np.full((n_cases, fenders.n_fenders), -np.inf)

    def __call__(self, disp: np.ndarray, vel: np.ndarray | None = None, commit: bool = False) -> np.ndarray:
        d = disp * MIRROR
        line = self.lines.forces(d)
        fen = self.fenders.forces(d, self.state)
        if commit:
            self.state.commit(fen.deflection_m, fen.reaction_n)
            np.maximum(self.max_tension_n, line.tension_n, out=self.max_tension_n)
            np.maximum(self.max_deflection_m, fen.deflection_m, out=self.max_deflection_m)
        return (line.generalised_n + fen.generalised_n) * MIRROR


# ---- assembly -------------------------------------------------------------------------------
def _resolution(mesh: str):
    from calmberth.geometry import PRODUCTION_RESOLUTION, TEST_RESOLUTION

    if mesh == "production":
        return PRODUCTION_RESOLUTION
    if mesh == "coarse":
        return TEST_RESOLUTION
    raise ValueError(f"unknown mesh {mesh!r} (coarse or production)")


def _panel_counts(attr: str | None) -> dict[str, dict[str, int]] | None:
    """The database's panel counts attribute, "{'quay_wall': (hull, lid), ...}", as a mapping."""
    import ast

    if not attr:
        return None
    return {k: {"hull": int(v[0]), "lid": int(v[1])} for k, v in ast.literal_eval(attr).items()}


def _shift_to(a: np.ndarray, zg: float) -> float:
    """Roll added mass about a point zg above the origin: A44 - 2 zg A24 + zg^2 A22."""
    return float(a[3, 3] - 2 * zg * a[1, 3] + zg * zg * a[1, 1])


def memory_taper(time_s: np.ndarray, memory_s: float, fraction: float = 0.5) -> np.ndarray:
    """1 up to (1 - fraction) memory_s, then cos^2 down to 0 at memory_s [-]."""
    r = np.clip((np.asarray(time_s, float) / memory_s - (1.0 - fraction)) / fraction, 0.0, 1.0)
    return np.cos(0.5 * np.pi * r) ** 2


def _consistent_added_mass_inf(ogilvie: np.ndarray, direct: np.ndarray, mass: np.ndarray) -> tuple[np.ndarray, str]:
    """A_inf from Ogilvie's relation where it is physical, else capytaine's direct value.

    Ogilvie's value is what makes the time-domain model reproduce the BEM's A(omega) in the band
    (and so the roll period the roll inertia was chosen for), even where it differs from the
    direct solve.  A DOF whose estimate is not positive (a frequency grid too coarse for the
    relation) takes the direct row and column; if M + A_inf is still not positive definite the
    direct matrix is used throughout.
    """
    a = 0.5 * (ogilvie + ogilvie.T)
    d_o, d_d = np.diag(a), np.diag(direct)
    bad = [i for i in range(6) if d_o[i] <= 0 < d_d[i]]
    for i in bad:
        a[i, :] = direct[i, :]
        a[:, i] = direct[:, i]
    a = 0.5 * (a + a.T)
    if np.linalg.eigvalsh(mass + a).min() <= 0:
        return 0.5 * (direct + direct.T), "direct (Ogilvie estimate not positive definite)"
    names = ("surge", "sway", "heave", "roll", "pitch", "yaw")
    return a, "Ogilvie" + (f"; direct for {', '.join(names[i] for i in bad)}" if bad else "")


def build_moored_ship(
    ship: Ship,
    *,
    water_depth_m: float | None = None,
    quay_reflection: float | None = None,
    settings: SimulationSettings | None = None,
) -> MooredShip:
    """Assemble the moored ship model (hydrodynamics cached on disk, see hydrodynamics.cache)."""
    from scipy.optimize import least_squares

    from calmberth.fenders import FenderSystem
    from calmberth.hydrodynamics import berth_settings, complex_var, load_or_compute, with_reflection
    from calmberth.mooring import MooringLines, layout_from_ship

    s = settings or SimulationSettings()
    t0 = time.perf_counter()
    rec = ship.model_dump(mode="json")
    if water_depth_m is not None:
        rec["water_depth_m"] = float(water_depth_m)
    if quay_reflection is not None:
        rec["quay_reflection"] = float(quay_reflection)
    p, hs, refl = berth_settings(rec, _resolution(s.mesh), n_omega=s.n_omega,
                                 wave_angles_deg=tuple(float(a) for a in s.wave_angles_deg), drift=s.drift,
                                 drift_method="near_field" if s.drift_model == "near_field_wall" else s.drift_method)
    raw = load_or_compute(p, hs)
    ds = with_reflection(raw, refl)
    t_hydro = time.perf_counter() - t0

    omega = ds["omega"].values.astype(float)
    a_w = ds["added_mass"].values
    b_w = ds["radiation_damping"].values
    a_inf = ds["added_mass_inf"].values.astype(float)
    c_mat = ds["hydrostatic_stiffness"].values.astype(float)
    m_mat = ds["mass_matrix"].values.astype(float).copy()

    # Memory: B continued beyond the grid by a decaying tail, K(t) by exact segment integrals;
    # A_inf from Ogilvie's relation so that the time-domain model reproduces the BEM's A(omega)
    # over the band (capytaine's direct omega = inf solve ignores the finite depth).
    w_ext, b_ext = extend_damping_tail(omega, b_w)
    n_lag = int(round(s.memory_s / s.dt_s)) + 1
    t_lag = np.arange(n_lag) * s.dt_s
    kern = retardation_kernel(w_ext, b_ext, t_lag)
    # Cut the kernel with a cos^2 taper over the second half of the memory: a hard cut at
    # memory_s leaves a non-passive kernel (negative damping at the 50-100 s periods of the
    # moored surge/sway/yaw modes, found as a slow instability of tanker 5,000 DWT in 4 s
    # waves); the taper restores it to within 1e-4 of the peak damping (docs/solver/motions.md).
    kern = kern * memory_taper(t_lag, s.memory_s)[:, None, None]
    t_long = np.linspace(0.0, max(120.0, s.memory_s), 1201)
    k_long = retardation_kernel(w_ext, b_ext, t_long)
    a_inf_direct = a_inf
    a_inf, a_inf_note = _consistent_added_mass_inf(
        ogilvie_added_mass_inf(omega, a_w, k_long, t_long), a_inf_direct, m_mat)

    # Roll inertia from the catalogue roll period (which counts no added mass: T = 2 pi Kxx /
    # sqrt(g GM) for every hull).  The ship rolls with sway free (the lines are soft), so the
    # inertia that sets the roll period is the sway-condensed one about the origin,
    #   I_eff = (M44 + A44) - (M24 + A24)^2 / (M22 + A22),
    # and we choose the dry M44 so that I_eff(omega_phi) = C44 / omega_phi^2, with the added
    # mass the time-domain model itself has at omega_phi (A_inf - int K sin(w t) dt / w), so
    # that its free roll decay gives T_phi whichever A_inf the consistency check kept.
    mass = float(m_mat[0, 0])
    zg = float(ship.KG_m - ship.draft_m)
    w_phi = 2 * math.pi / ship.roll_period_s
    a_phi = response_from_kernel(k_long, t_long, np.array([w_phi]), a_inf)[0][0]
    b_phi = np.array([np.interp(w_phi, omega, b_w[:, i, j]) for i in range(6) for j in range(6)]).reshape(6, 6)
    c44 = float(c_mat[3, 3])
    i_eff = c44 / w_phi**2
    m24 = m_mat[1, 3] + a_phi[1, 3]
    m44_dry = i_eff - a_phi[3, 3] + m24 * m24 / (m_mat[1, 1] + a_phi[1, 1])
    i_dry_g = m44_dry - mass * zg * zg
    roll_note = "dry roll inertia from T_phi (sway-condensed)"
    if i_dry_g < 0.02 * mass * ship.B_m**2:  # K_xx below 0.14 B is not a ship: keep the catalogue's
        i_dry_g = mass * ship.Kxx_m**2
        roll_note = "catalogue Kxx kept (T_phi would need an implausibly small dry inertia)"
    m_mat[3, 3] = i_dry_g + mass * zg * zg
    if np.linalg.eigvalsh(m_mat + a_inf).min() <= 0:  # never integrate a non-physical inertia
        i_dry_g = mass * ship.Kxx_m**2
        m_mat[3, 3] = i_dry_g + mass * zg * zg
        roll_note = "catalogue Kxx kept (the T_phi inertia made M + A_inf indefinite)"
    i_total_g = i_eff

    # Linear viscous roll damping: total at omega_phi = 0.07 of critical (catalogue ratio).
    b_crit = 2.0 * math.sqrt(c44 * i_total_g)
    b_visc = np.zeros((6, 6))
    b_visc[3, 3] = max(ship.roll_damping_ratio * b_crit - _shift_to(b_phi, zg), 0.0)

    rep = kernel_report(omega, b_w, a_inf, t_lag, kern)
    system = LinearSystem(inertia=m_mat + a_inf, damping=b_visc, stiffness=c_mat, kernel=kern, dt_s=s.dt_s)

    # Excitation: capytaine's Re[X exp(-i w t)] -> our Re[conj(X) exp(+i w t)].
    exc = np.conj(complex_var(ds, "excitation_force").transpose("omega", "wave_direction", "influenced_dof").values)
    drift = np.zeros(exc.shape)
    dd = mean_drift_coefficients(raw, refl, s.drift_model)
    for k, name in enumerate(ds["drift_dof"].values):
        drift[:, :, {"Surge": 0, "Sway": 1, "Yaw": 5}[str(name)]] = dd[:, :, k]

    lines = MooringLines(layout_from_ship(rec))
    fenders = FenderSystem.from_ship(rec)

    # Static equilibrium under pretension: C x = F_lines(x) + F_fenders(x).  Surge, sway and
    # yaw have no hydrostatic restoring, so the residual is scaled per DOF by the restoring
    # stiffness (hydrostatic + lines) and solved with a trust-region least-squares method.
    probe = Restraint(lines, fenders, 1)

    def residual(x):
        return probe(x[None], None, False)[0] - c_mat @ x

    eps = np.array([1e-3, 1e-3, 1e-3, 1e-4, 1e-4, 1e-4])
    k_diag = np.array([abs(residual(eps[i] * np.eye(6)[i])[i] - residual(np.zeros(6))[i]) / eps[i] for i in range(6)])
    k_diag = np.maximum(k_diag, 1e3)
    sol = least_squares(lambda x: residual(x) / k_diag, np.zeros(6), xtol=1e-12, ftol=1e-12, gtol=1e-12)
    x_eq = sol.x
    eq_residual = float(np.max(np.abs(residual(x_eq)) / k_diag))  # [m, rad] equivalent
    info = {
        "hydro_time_s": t_hydro, "hydro_cache_key": raw.attrs.get("cache_key"),
        "capytaine_version": raw.attrs.get("capytaine_version"), "mesh_panels": _panel_counts(raw.attrs.get("mesh_hull_panels")),
        "reflection_coefficient": refl, "wall_distance_m": hs.wall_distance_m, "water_depth_m": hs.water_depth_m,
        "n_omega": int(omega.size), "omega_range_rad_s": [float(omega[0]), float(omega[-1])],
        "kernel": rep.as_dict(), "roll_inertia": roll_note,
        "added_mass_inf_used_diag": np.diag(a_inf).tolist(), "added_mass_inf_direct_diag": np.diag(a_inf_direct).tolist(),
        "added_mass_inf_choice": a_inf_note,
        "roll_dry_radius_of_gyration_m": math.sqrt(i_dry_g / mass), "roll_viscous_damping_n_m_s": b_visc[3, 3],
        "equilibrium": x_eq.tolist(), "equilibrium_residual": eq_residual,
    }
    return MooredShip(
        ship=ship, hydro=ds, system=system, mass=m_mat, added_mass_inf=a_inf, stiffness=c_mat,
        viscous_damping=b_visc, equilibrium=x_eq, lines=lines, fenders=fenders, omega_rad_s=omega,
        angles_deg=ds["wave_direction"].values.astype(float), excitation=exc, drift=drift, settings=s, info=info,
    )


def simulate_cases(
    model: MooredShip,
    cases: list[tuple[float, float, float]],
    progress: Callable[[int, int], None] | None = None,
    spreading_s_max: float | None = None,
    seeds: list[int] | None = None,
) -> tuple[SimulationResult, np.ndarray]:
    """Simulate (height_m, period_s, angle_deg) cases together; returns the result and time [s].

    Records of one (period, angle, seed) are synthesised once at unit height and scaled: the
    phases are shared by all heights (first order ~ H, slow drift ~ H^2).  seeds: one per case
    (default: the settings' seed for all).
    """
    if seeds is not None and len(seeds) != len(cases):
        raise ValueError(f"seeds: {len(seeds)} given for {len(cases)} cases")
    s = model.settings
    n_steps = int(round((s.ramp_s + s.duration_s) / s.dt_s))
    t = np.arange(n_steps + 1) * s.dt_s
    r = ramp(t, s.ramp_s)[:, None]
    unit: dict[tuple[float, float, int], tuple[np.ndarray, np.ndarray]] = {}
    forces = np.empty((len(cases), n_steps + 1, 6))
    for c, (h, per, ang) in enumerate(cases):
        seed = s.seed if seeds is None else int(seeds[c])
        key = (per, ang, seed)
        if key not in unit:
            unit[key] = model.wave_forces(1.0, per, ang, t, spreading_s_max, seed=seed)
        f1, f2 = unit[key]
        forces[c] = r * (h * f1 + h * h * f2)
    return model.simulate(forces, progress=progress), t


def statistics_dict(stats: dict[str, np.ndarray], k: int) -> dict[str, float]:
    """One case's statistics as plain floats with unit-carrying names."""
    out = {name: float(v[k]) for name, v in stats.items()}
    out["line_tension_tf"] = out.pop("line_tension_n") / 9806.65
    return out


# ---- sweeps into tables -----------------------------------------------------------------------
def sweep_maxima(request, progress=None, cancelled=None) -> tuple[MooredShip, dict[str, np.ndarray], np.ndarray]:
    """Every record's TN-779 statistics over a TableRequest's grid.

    Returns the model, per component an array (n_records, n_angle, n_period, n_height) of record
    maxima [m or deg] (``fender_deflection`` included) and the largest line tension of each
    record, same shape [N].  Record r uses the wave seed ``seed + r`` for every height, period
    and angle.
    """
    from calmberth.allowable.sweep import Cancelled

    sv = request.solver
    # The hydrodynamic database must hold every angle of the grid; the note's four angles are
    # the default (and the cached databases), other grids add theirs.
    default_angles = SimulationSettings().wave_angles_deg
    angles_db = tuple(sorted(set(default_angles) | {float(a) for a in request.grid.angles_deg}))
    settings = settings_from_solver(sv, wave_angles_deg=angles_db)
    model = build_moored_ship(request.ship, water_depth_m=request.water_depth_m,
                              quay_reflection=request.quay_reflection, settings=settings)
    g = request.grid
    heights, periods, angles = np.array(g.heights_m), np.array(g.periods_s), np.array(g.angles_deg)
    n_rec = sv.n_records
    seeds = [sv.seed + r for r in range(n_rec)]
    total = g.n_cases
    names = list(COMPONENTS) + ["fender_deflection"]
    per_record = {c: np.zeros((n_rec, angles.size, periods.size, heights.size)) for c in names}
    tension = np.zeros((n_rec, angles.size, periods.size, heights.size))
    # Every (record, angle, period, height) is one case of the vectorised time loop; batches of
    # up to MAX_BATCH cases share one run (larger batches amortise the per-step Python work).
    index = [(r, i, j, m) for r in range(n_rec) for i in range(angles.size) for j in range(periods.size)
             for m in range(heights.size)]
    n_all = len(index)
    n_batches = -(-n_all // MAX_BATCH)
    size = -(-n_all // n_batches)  # equal batches
    done = 0
    if progress:
        progress(0, total)
    for start in range(0, n_all, size):
        if cancelled and cancelled():
            raise Cancelled("cancelled")
        batch = index[start:start + size]
        cases = [(float(heights[m]), float(periods[j]), float(angles[i])) for _, i, j, m in batch]
        case_seeds = [seeds[r] for r, _, _, _ in batch]

        def step_progress(n, n_total, base=done, n_here=len(batch)):
            # progress in grid cases: the share of all case-records done
            if progress:
                progress(int(total * (base + n_here * n / n_total * 0.999) / n_all), total)
            if cancelled and cancelled():
                raise Cancelled("cancelled")

        res, _ = simulate_cases(model, cases, progress=step_progress, seeds=case_seeds)
        st = res.statistics()
        for k, (r, i, j, m) in enumerate(batch):
            for c in COMPONENTS:
                key = f"{c}_{'deg' if c in ('roll', 'pitch', 'yaw') else 'm'}"
                per_record[c][r, i, j, m] = st[key][k]
            per_record["fender_deflection"][r, i, j, m] = st["fender_deflection_m"][k]
            tension[r, i, j, m] = st["line_tension_n"][k]
        done += len(batch)
        if progress:
            progress(int(total * done / n_all), total)
    return model, per_record, tension


def table_from_records(request, model: MooredShip, per_record: dict[str, np.ndarray], tension: np.ndarray,
                       records: list[int] | None = None, compute_time_s: float | None = None):
    """Assemble the table of ``request`` from the records' maxima (:func:`sweep_maxima`).

    The table takes, cell by cell, the mean of the records' maxima -- the expected largest
    excursion in a record of ``duration_s``; the single record's maximum scatters by 10-20 %
    from seed to seed (docs/solver/motions.md, "Convergence").  records: which records to use
    (default all).
    """
    from calmberth.allowable.table import assemble

    sv, g = request.solver, request.grid
    idx = list(range(sv.n_records)) if records is None else list(records)
    sel = {c: v[idx] for c, v in per_record.items()}
    n = len(idx)
    maxima = {c: v.mean(axis=0) for c, v in sel.items()}
    std_err = None if n < 2 else {c: v.std(axis=0, ddof=1) / math.sqrt(n) for c, v in sel.items()}
    provenance = {
        "solver_version": request.solver_version, "settings": request.solver.model_dump(),
        "grid": request.grid.model_dump(), "compute_time_s": compute_time_s, **model.info,
    }
    return assemble(
        maxima, heights_m=np.array(g.heights_m), periods_s=np.array(g.periods_s), angles_deg=np.array(g.angles_deg),
        criteria=request.criteria, fender_allowable_deflection_m=request.ship.fender.allowable_deflection_m,
        standard_limit_m=request.ship.standard_limit_m, fit_form=request.solver.fit_form,
        request_hash=request.content_hash(), case_type=request.case_type, size=request.ship.size,
        provenance=provenance, line_tension_max_n=tension[idx].mean(axis=0), maxima_standard_error=std_err,
        record_seeds=[sv.seed + r for r in idx],
    )


def run_sweep(request, progress=None, cancelled=None):
    """Compute a :class:`~calmberth.allowable.table.ComputedTable` for a TableRequest."""
    t_start = time.perf_counter()
    model, per_record, tension = sweep_maxima(request, progress=progress, cancelled=cancelled)
    return table_from_records(request, model, per_record, tension, compute_time_s=time.perf_counter() - t_start)


def record_dataset(res: SimulationResult, model: MooredShip, meta: dict[str, Any]):
    """The time series of a simulation as an xarray Dataset (SI; rotations in degrees)."""
    import xarray as xr

    rec = res.record
    data = {}
    for k, name in enumerate(COMPONENTS):
        v = rec.displacement[..., k]
        unit = "deg" if k >= 3 else "m"
        data[f"{name}_{unit}"] = (("case", "time"), np.degrees(v) if k >= 3 else v, {"units": unit})
    return xr.Dataset(
        data, coords={"time": ("time", rec.time_s, {"units": "s"}), "case": np.arange(rec.displacement.shape[0])},
        attrs={"source": "CalmBerth moored-ship simulation", "ramp_s": res.ramp_s,
               **{k: str(v) for k, v in meta.items() if k not in ("statistics", "per_record")}},
    )
