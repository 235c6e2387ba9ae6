# The database code of main before issue 11 (git show f60d1e1:backend/calmberth/hydrodynamics/database.py),
# kept verbatim as the "before" of benchmarks/bench_hydrodynamics.py. Not used by the product.
"""Hydrodynamic database of one hull: A(omega), B(omega), A_inf, exciting forces, mean drift.

Everything is per unit incident-wave amplitude (1 m), referred to the ship origin (midship,
waterline), capytaine's time convention ``Re[x exp(-i omega t)]``.

Wave angle ``theta`` [deg]: angle between the direction of wave propagation and the ship's
x axis; the waves travel towards the quay (+y), i.e. capytaine ``wave_direction = theta``.

References
----------
.. [1] Pinkster, J. A., 1980, Low frequency second order wave exciting forces on floating
   structures, thesis, TU Delft (near-field mean drift force).
.. [2] Maruo, H., 1960, The drift of a body floating on waves, J. Ship Res. 4 (far field).
.. [3] Ancellin, M., Dias, F., 2019, Capytaine: a Python-based linear potential flow solver,
   JOSS 4(36), 1341.
"""
from __future__ import annotations

import dataclasses
import time

import numpy as np
import xarray as xr

from calmberth.geometry import HullParticulars, MeshResolution, PRODUCTION_RESOLUTION
from calmberth.hydrodynamics.bodies import (DOF_NAMES, open_water_body, rigid_motion, wall_body)

G_M_S2 = 9.81
WAVE_ANGLES_DEG = (15.0, 30.0, 45.0, 60.0)


@dataclasses.dataclass(frozen=True)
class HydroSettings:
    """Settings of one BEM run (everything that changes the answer goes in the cache key).

    Attributes
    ----------
    water_depth_m : float
        Water depth [m] (``inf`` for deep water).
    wall_distance_m : float or None
        Ship centre plane to quay wall [m]; None = open water (dolphin berth).
    omegas_rad_s : tuple of float
        Finite wave frequencies [rad/s]; A_inf is always added.
    wave_angles_deg : tuple of float
        Wave angles theta [deg].
    resolution : MeshResolution
    form : {"symmetric", "explicit"}
        Image-method implementation (see :func:`calmberth.hydrodynamics.bodies.wall_body`).
    drift : bool
        Compute mean drift forces.
    drift_method : {"far_field_open", "near_field"}
        ``far_field_open`` (default): Maruo's far-field drift from capytaine's Kochin functions,
        open-water configuration only (what the open-water superposition drift model of
        :mod:`calmberth.simulation` uses; the far field of a wall problem is no free outgoing
        wave, so the quay-wall configuration gets NaN); cheap.  ``near_field``: Pinkster's
        near-field pressure integration in both configurations (about 5 s per frequency and
        configuration on the production mesh).
    rho_kg_m3 : float
        Water density [kg/m^3].
    free_floating : bool
        Drift with the free-floating wave-frequency motions (True) or the restrained ship
        (False; used to verify the drift integration without the motion terms).
    """

    water_depth_m: float
    wall_distance_m: float | None
    omegas_rad_s: tuple
    wave_angles_deg: tuple = WAVE_ANGLES_DEG
    resolution: MeshResolution = PRODUCTION_RESOLUTION
    form: str = "symmetric"
    drift: bool = True
    drift_method: str = "far_field_open"
    rho_kg_m3: float = 1025.0
    free_floating: bool = True


# ----------------------------------------------------------------------------- mass & statics
def mass_matrix(p: HullParticulars) -> np.ndarray:
    """6x6 rigid-body mass matrix about the origin (midship, waterline) [kg, kg m, kg m^2].

    Centre of gravity on the centre line at midship, ``z_G = KG - T``.
    """
    m = p.mass_kg
    zg = (p.KG_m if p.KG_m is not None else p.draft_m) - p.draft_m
    kxx = p.Kxx_m if p.Kxx_m is not None else 0.35 * p.B_m
    kyy = p.Kyy_m if p.Kyy_m is not None else 0.25 * p.L_pp_m
    kzz = p.Kzz_m if p.Kzz_m is not None else 0.25 * p.L_pp_m
    M = np.zeros((6, 6))
    M[:3, :3] = m * np.eye(3)
    M[0, 4] = M[4, 0] = m * zg
    M[1, 3] = M[3, 1] = -m * zg
    # radii of gyration are about G; shift the roll/pitch inertia to the origin
    M[3, 3] = m * (kxx ** 2 + zg ** 2)
    M[4, 4] = m * (kyy ** 2 + zg ** 2)
    M[5, 5] = m * kzz ** 2
    return M


def hydrostatic_stiffness(p: HullParticulars, mesh, rho_kg_m3: float = 1025.0) -> np.ndarray:
    """6x6 hydrostatic + gravity stiffness about the origin [N/m, N, N m].

    Heave and pitch from the mesh; roll from the catalogue GM (the ballast GM that gives the
    catalogue roll period) when available.
    """
    mm = mesh.merged() if hasattr(mesh, "merged") else mesh
    n, a, c = mm.faces_normals, mm.faces_areas, mm.faces_centers
    awp = -np.sum(n[:, 2] * a)
    vol = np.sum(c[:, 2] * n[:, 2] * a)
    zb = np.sum(0.5 * c[:, 2] ** 2 * n[:, 2] * a) / vol
    il = -np.sum(c[:, 0] ** 2 * n[:, 2] * a)
    it = -np.sum(c[:, 1] ** 2 * n[:, 2] * a)
    zg = (p.KG_m if p.KG_m is not None else p.draft_m) - p.draft_m
    rg = rho_kg_m3 * G_M_S2
    gm_t = p.GM_m if p.GM_m is not None else zb + it / vol - zg
    gm_l = zb + il / vol - zg
    C = np.zeros((6, 6))
    C[2, 2] = rg * awp
    C[3, 3] = rg * vol * gm_t
    C[4, 4] = rg * vol * gm_l
    return C


def make_solver():
    """capytaine solver with the Fortran Prony fit of the finite-depth Green function: the
    default Python fit fails below k h = 0.15, and the long swell of the note (15 s in 5-22 m
    depth) reaches k h of about 0.1."""
    import capytaine as cpt

    return cpt.BEMSolver(green_function=cpt.Delhommeau(finite_depth_prony_decomposition_method="fortran"))


# ----------------------------------------------------------------------------- helpers
def _waterline_segments(mesh, faces_mask):
    """Midpoints [m], lengths [m] and outward horizontal unit normals of waterline edges."""
    mm = mesh.merged() if hasattr(mesh, "merged") else mesh
    verts, faces, normals = mm.vertices, mm.faces, mm.faces_normals
    mids, lens, nors = [], [], []
    for i in np.nonzero(faces_mask)[0]:
        f = faces[i]
        for a_, b_ in zip(f, np.roll(f, -1)):
            if a_ != b_ and abs(verts[a_, 2]) < 1e-9 and abs(verts[b_, 2]) < 1e-9:
                nh = normals[i, :2]
                mids.append(0.5 * (verts[a_] + verts[b_]))
                lens.append(np.linalg.norm(verts[a_] - verts[b_]))
                nors.append(nh / np.linalg.norm(nh))
    return np.array(mids), np.array(lens), np.array(nors)


class _IncidentWave:
    """Airy wave of unit amplitude, direction beta, referenced at the frame origin."""

    def __init__(self, omega, k, h, beta):
        self.omega, self.k, self.h, self.beta = omega, k, h, beta

    def _depth(self, z):
        if np.isinf(self.h) or self.k * self.h >= 20:
            return np.exp(self.k * z), np.exp(self.k * z)
        return (np.cosh(self.k * (z + self.h)) / np.cosh(self.k * self.h),
                np.sinh(self.k * (z + self.h)) / np.cosh(self.k * self.h))

    def potential(self, pts):
        ch, _ = self._depth(pts[:, 2])
        w = pts[:, 0] * np.cos(self.beta) + pts[:, 1] * np.sin(self.beta)
        return -1j * G_M_S2 / self.omega * ch * np.exp(1j * self.k * w)

    def velocity(self, pts):
        ch, sh = self._depth(pts[:, 2])
        w = pts[:, 0] * np.cos(self.beta) + pts[:, 1] * np.sin(self.beta)
        e = G_M_S2 * self.k / self.omega * np.exp(1j * self.k * w)
        return np.stack([np.cos(self.beta) * ch * e, np.sin(self.beta) * ch * e, -1j * sh * e], axis=1)


# ----------------------------------------------------------------------------- one configuration
def _solve_configuration(p: HullParticulars, s: HydroSettings, wall: bool, solver=None):
    """Solve radiation/diffraction for the ship alone (``wall=False``) or at the wall.

    Returns a dict of numpy arrays (see :func:`compute_database`).
    """
    import capytaine as cpt

    solver = solver or make_solver()
    h = s.water_depth_m
    yw = s.wall_distance_m if wall else 0.0
    if wall:
        body = wall_body(p, s.resolution, yw, form=s.form)
    else:
        body = open_water_body(p, s.resolution)
    explicit = wall and s.form == "explicit"
    rad_names = [f"Pair_{d}" if explicit else d for d in DOF_NAMES]
    # force on the real ship: pair force / 2 in the symmetric form (the pair flow is
    # mirror-symmetric), real-hull-only influenced DOFs in the explicit form, all of it alone
    scale = 0.5 if (wall and not explicit) else 1.0

    mesh_incl = body.mesh_including_lid
    centres_incl = mesh_incl.faces_centers
    hull_mask = np.asarray(body.hull_mask)
    real_incl = hull_mask & ((centres_incl[:, 1] < 0.0) if wall else True)
    hull_centres = body.mesh.faces_centers
    real_hull = (hull_centres[:, 1] < 0.0) if wall else np.ones(len(hull_centres), bool)
    ship_centre = np.array([0.0, -yw, 0.0])

    betas = np.deg2rad(np.asarray(s.wave_angles_deg, float))
    nw, nb = len(s.omegas_rad_s), len(betas)
    A = np.zeros((nw, 6, 6)); B = np.zeros((nw, 6, 6))
    FK = np.zeros((nw, nb, 6), complex); FD = np.zeros((nw, nb, 6), complex)
    wn = np.zeros(nw)
    drift = np.full((nw, nb, 3), np.nan)
    rao = np.zeros((nw, nb, 6), complex)
    rad_results_all, dif_results_all = [], []

    M = mass_matrix(p)
    C = hydrostatic_stiffness(p, open_water_body(p, s.resolution).mesh if wall else body.mesh, s.rho_kg_m3)

    # geometry on the real hull for the near-field drift force
    mm = mesh_incl.merged()
    real_idx = np.nonzero(real_incl)[0]
    n_real = mm.faces_normals[real_idx]
    a_real = mm.faces_areas[real_idx]
    c_real = mm.faces_centers[real_idx]
    r_rel = c_real - ship_centre
    wl_mid, wl_len, wl_nor = _waterline_segments(mesh_incl, real_incl)
    wl_rel = wl_mid - ship_centre

    def fdict(res):
        return np.array([res.forces[d] for d in DOF_NAMES])

    for iw, omega in enumerate(s.omegas_rad_s):
        rads = [solver.solve(cpt.RadiationProblem(body=body, radiating_dof=r, omega=omega,
                                                  water_depth=h, rho=s.rho_kg_m3), _check_wavelength=False)
                for r in rad_names]
        k = rads[0].wavenumber
        wn[iw] = k
        for j, r in enumerate(rads):
            A[iw, :, j] = [scale * r.added_mass[d] for d in DOF_NAMES]
            B[iw, :, j] = [scale * r.radiation_damping[d] for d in DOF_NAMES]
        dirs = list(betas) + (list(-betas) if wall else [])
        difs = []
        for beta in dirs:
            pb = cpt.DiffractionProblem(body=body, wave_direction=beta, omega=omega,
                                        water_depth=h, rho=s.rho_kg_m3)
            res = solver.solve(pb, _check_wavelength=False)
            fk = cpt.bem.airy_waves.froude_krylov_force(pb)
            difs.append((res, np.array([fk[d] for d in DOF_NAMES]), fdict(res)))
        rad_results_all.append(rads)
        dif_results_all.append(difs)
        for ib, beta in enumerate(betas):
            fk, fd = difs[ib][1], difs[ib][2]
            if wall:  # add the wall-reflected incident wave (direction -beta, same phase at y'=0)
                fk = fk + difs[nb + ib][1]
                fd = fd + difs[nb + ib][2]
                # back to the ship frame: unit wave amplitude at the ship origin
                phase = np.exp(1j * k * yw * np.sin(beta))
                fk, fd = fk * phase, fd * phase
            FK[iw, ib] = scale * fk
            FD[iw, ib] = scale * fd

        # free-floating wave-frequency motions (the soft moorings barely change them; drift only)
        crit = 2.0 * np.sqrt(C[3, 3] * (M[3, 3] + A[iw, 3, 3]))
        Bv = np.zeros((6, 6)); Bv[3, 3] = 2.0 * p.roll_damping_ratio * crit / 2.0
        Z = -omega ** 2 * (M + A[iw]) - 1j * omega * (B[iw] + Bv) + C
        for ib in range(nb):
            if s.free_floating:
                rao[iw, ib] = np.linalg.solve(Z, FK[iw, ib] + FD[iw, ib])

        if s.drift and s.drift_method == "near_field":
            drift[iw] = _near_field_drift(
                solver, body, mm, real_idx, n_real, a_real, c_real, r_rel, wl_mid, wl_len, wl_nor,
                wl_rel, rads, difs, betas, rao[iw], M, omega, k, h, yw, wall, s.rho_kg_m3)

    # infinite frequency added mass (capytaine solves omega = inf directly, also in finite depth)
    A_inf = np.zeros((6, 6))
    inf_solver = cpt.BEMSolver()  # the Fortran Prony fit has no omega = inf branch; Python's has
    for j, r in enumerate(rad_names):
        res = inf_solver.solve(cpt.RadiationProblem(body=body, radiating_dof=r, omega=np.inf,
                                                water_depth=h, rho=s.rho_kg_m3), _check_wavelength=False)
        A_inf[:, j] = [scale * res.added_mass[d] for d in DOF_NAMES]

    out = dict(A=A, B=B, A_inf=A_inf, FK=FK, FD=FD, wavenumber=wn, drift=drift, rao=rao,
               nb_faces=int(body.mesh.nb_faces), nb_lid=int(mesh_incl.nb_faces - body.mesh.nb_faces),
               M=M, C=C, body=body, rad_results=rad_results_all, dif_results=dif_results_all)
    if s.drift and s.drift_method == "far_field_open" and not wall:
        out["drift"] = far_field_drift_open_water(out, s)
    elif s.drift and s.drift_method not in ("far_field_open", "near_field"):
        raise ValueError(f"unknown drift_method {s.drift_method!r}")
    return out


def _near_field_drift(solver, body, mm, real_idx, n_real, a_real, c_real, r_rel, wl_mid, wl_len,
                      wl_nor, wl_rel, rads, difs, betas, rao, M, omega, k, h, yw, wall, rho):
    """Mean drift force (surge [N], sway [N], yaw [N m]) per unit amplitude^2, Pinkster [1]_.

    F = -1/4 rho g  oint |zeta_r|^2 n dl + 1/4 rho iint |grad phi|^2 n dS
        + 1/2 rho iint Re[X . conj(-i omega grad phi)] n dS + 1/2 Re[alpha x conj(F1)],
    n the body's outward normal, X = xi + alpha x r, F1 = -omega^2 M xi (total first-order
    force on the free-floating ship) and zeta_r the relative wave elevation at the waterline.
    Potentials and velocities come from the panel sources (velocity with the +sigma n / 2 jump).
    """
    gf = solver.engine.green_function
    gfp = dict(free_surface=0.0, water_depth=h, wavenumber=k)
    # one influence build per frequency, reused for all results
    _, gradG = gf.evaluate(c_real, mm, adjoint_double_layer=True, early_dot_product=False,
                           diagonal_term_in_double_layer=False, **gfp)
    gradG = np.asarray(gradG)  # (3, n_real, N) or (n_real, N, 3)
    if gradG.shape[0] != 3:
        gradG = np.moveaxis(gradG, -1, 0)
    Swl, _ = gf.evaluate(wl_mid, mm, early_dot_product=True, diagonal_term_in_double_layer=False, **gfp)
    ncol = len(real_idx)

    def fields(res):
        sig = res.sources
        v = np.stack([gradG[i] @ sig for i in range(3)], axis=1)
        v = v + 0.5 * sig[real_idx][:, None] * n_real  # jump of the normal derivative
        return v, Swl @ sig

    rad_v = [fields(r) for r in rads]
    out = np.zeros((len(betas), 3))
    nb = len(betas)
    for ib, beta in enumerate(betas):
        res, _, _ = difs[ib]
        v, phi_wl = fields(res)
        inc = [_IncidentWave(omega, k, h, beta)]
        if wall:
            res2 = difs[nb + ib][0]
            v2, p2 = fields(res2)
            v, phi_wl = v + v2, phi_wl + p2
            inc.append(_IncidentWave(omega, k, h, -beta))
        for w in inc:
            v = v + w.velocity(c_real)
            phi_wl = phi_wl + w.potential(wl_mid)
        # rao is referred to the ship-frame wave; convert to the frame of these fields
        xi = rao[ib] * (np.exp(-1j * k * yw * np.sin(beta)) if wall else 1.0)
        for j in range(6):
            v = v + xi[j] * rad_v[j][0]
            phi_wl = phi_wl + xi[j] * rad_v[j][1]
        t, al = xi[:3], xi[3:]
        X = t[None, :] + np.cross(al[None, :], r_rel)
        Xwl = t[None, :] + np.cross(al[None, :], wl_rel)
        zeta_r = 1j * omega / G_M_S2 * phi_wl - Xwl[:, 2]
        p_q = 0.25 * rho * np.sum(np.abs(v) ** 2, axis=1)  # |grad phi|^2 term
        p_x = 0.5 * rho * np.real(np.sum(X * np.conj(-1j * omega * v), axis=1))
        pa = (p_q + p_x) * a_real
        f_s = np.array([np.sum(pa * n_real[:, 0]), np.sum(pa * n_real[:, 1]),
                        np.sum(pa * (r_rel[:, 0] * n_real[:, 1] - r_rel[:, 1] * n_real[:, 0]))])
        wl = -0.25 * rho * G_M_S2 * np.abs(zeta_r) ** 2 * wl_len
        f_w = np.array([np.sum(wl * wl_nor[:, 0]), np.sum(wl * wl_nor[:, 1]),
                        np.sum(wl * (wl_rel[:, 0] * wl_nor[:, 1] - wl_rel[:, 1] * wl_nor[:, 0]))])
        F1 = -omega ** 2 * (M @ xi)
        rot_f = 0.5 * np.real(np.cross(al, np.conj(F1[:3])))
        rot_m = 0.5 * np.real(np.cross(al, np.conj(F1[3:])))
        out[ib] = f_s + f_w + np.array([rot_f[0], rot_f[1], rot_m[2]])
    return out


def far_field_drift_open_water(result_cfg: dict, settings: HydroSettings, n_theta: int = 361):
    """Maruo far-field mean drift (surge [N], sway [N], yaw [N m]) via capytaine's Kochin
    functions, for the open-water configuration only (the far field of a wall problem is not
    a free outgoing wave) [2]_.

    Returns
    -------
    ndarray (n_omega, n_angle, 3)
    """
    from capytaine.post_pro.kochin import compute_kochin
    from capytaine.post_pro.mean_drift_force import far_field_mean_drift_force

    theta = np.linspace(0.0, 2 * np.pi, n_theta)
    omegas = np.asarray(settings.omegas_rad_s)
    betas = np.deg2rad(np.asarray(settings.wave_angles_deg))
    Hr = np.array([[compute_kochin(r, theta) for r in rads] for rads in result_cfg["rad_results"]])
    Hd = np.array([[compute_kochin(d[0], theta) for d in difs] for difs in result_cfg["dif_results"]])
    ds = xr.Dataset(
        {"kochin_radiation": (("omega", "radiating_dof", "theta"), Hr),
         "kochin_diffraction": (("omega", "wave_direction", "theta"), Hd),
         "wavenumber": (("omega",), result_cfg["wavenumber"])},
        coords={"omega": omegas, "radiating_dof": list(DOF_NAMES), "theta": theta,
                "wave_direction": betas, "water_depth": settings.water_depth_m,
                "rho": settings.rho_kg_m3, "g": G_M_S2})
    X = xr.DataArray(result_cfg["rao"], dims=("omega", "wave_direction", "radiating_dof"),
                     coords={"omega": omegas, "wave_direction": betas, "radiating_dof": list(DOF_NAMES)})
    ff = far_field_mean_drift_force(X, ds)
    out = np.zeros((len(omegas), len(betas), 3))
    for ib in range(len(betas)):
        for ic, name in enumerate(["drift_force_surge", "drift_force_sway", "drift_force_yaw"]):
            out[:, ib, ic] = np.real(ff[name].values[:, ib, ib])
    return out


# ----------------------------------------------------------------------------- public API
def default_frequencies_rad_s(p: HullParticulars, resolution: MeshResolution = PRODUCTION_RESOLUTION,
                              n_omega: int = 36, water_depth_m: float = np.inf) -> tuple:
    """Frequency grid [rad/s] for one hull.

    Upper end where the wavelength is 6 panel lengths of the mesh (capytaine's own
    resolution rule of thumb; beyond it the BEM is not trustworthy), lower end at 1/n_omega
    of it but not below k h = 0.05 (the finite-depth Green function's Prony fit fails lower;
    B is taken to fall linearly to 0 at omega = 0 below that); uniform spacing so the
    retardation integral has no gaps at the damping peaks.
    """
    panel_m = p.L_pp_m / resolution.n_length
    omega_max = float(np.sqrt(2 * np.pi * G_M_S2 / (6.0 * panel_m)))
    omega_min = omega_max / n_omega
    if np.isfinite(water_depth_m):
        k = 0.05 / water_depth_m
        omega_min = max(omega_min, float(np.sqrt(G_M_S2 * k * np.tanh(k * water_depth_m))))
    return tuple(np.round(np.linspace(omega_min, omega_max, n_omega), 6))


def _config_arrays(r: dict):
    return r["A"], r["B"], r["A_inf"], r["FK"], r["FD"], r["drift"]


def compute_database(p: HullParticulars, settings: HydroSettings, solver=None) -> xr.Dataset:
    """Solve the BEM problems of one hull and assemble the hydrodynamic database.

    Parameters
    ----------
    p : HullParticulars
    settings : HydroSettings
        With ``wall_distance_m`` None only the open-water configuration is solved, otherwise
        both (the open-water one is needed for the reflection-coefficient blend).
    solver : capytaine.BEMSolver, optional

    Returns
    -------
    xarray.Dataset
        Dims ``configuration`` ("open_water", "quay_wall"), ``omega`` [rad/s],
        ``wave_direction`` (the wave angle theta [deg]), ``influenced_dof``, ``radiating_dof``,
        ``drift_dof`` (Surge, Sway, Yaw). Complex quantities are split in ``*_re``/``*_im``
        so the file is plain NetCDF4. Use :func:`with_reflection` to get the R-blended one.
    """
    import capytaine as cpt

    t0 = time.perf_counter()
    configs = [("open_water", False)] + ([("quay_wall", True)] if settings.wall_distance_m is not None else [])
    outs = {}
    nb_faces = {}
    for name, wall in configs:
        r = _solve_configuration(p, settings, wall, solver)
        outs[name] = r
        nb_faces[name] = (r["nb_faces"], r["nb_lid"])
    names = [c[0] for c in configs]

    def stack(key):
        return np.stack([outs[n][key] for n in names])

    omegas = np.asarray(settings.omegas_rad_s, float)
    dof = list(DOF_NAMES)
    dims_m = ("configuration", "omega", "influenced_dof", "radiating_dof")
    dims_f = ("configuration", "omega", "wave_direction", "influenced_dof")
    fk, fd = stack("FK"), stack("FD")
    ds = xr.Dataset(
        {
            "added_mass": (dims_m, stack("A"), {"units": "kg, kg m, kg m^2 (by DOF pair)"}),
            "radiation_damping": (dims_m, stack("B"), {"units": "kg/s, kg m/s, kg m^2/s"}),
            "added_mass_inf": (("configuration", "influenced_dof", "radiating_dof"), stack("A_inf"),
                               {"units": "kg, kg m, kg m^2", "note": "capytaine omega = inf solve"}),
            "froude_krylov_force_re": (dims_f, fk.real, {"units": "N/m, N m/m"}),
            "froude_krylov_force_im": (dims_f, fk.imag, {"units": "N/m, N m/m"}),
            "diffraction_force_re": (dims_f, fd.real, {"units": "N/m, N m/m"}),
            "diffraction_force_im": (dims_f, fd.imag, {"units": "N/m, N m/m"}),
            "excitation_force_re": (dims_f, (fk + fd).real, {"units": "N/m, N m/m"}),
            "excitation_force_im": (dims_f, (fk + fd).imag, {"units": "N/m, N m/m"}),
            "drift_force": (("configuration", "omega", "wave_direction", "drift_dof"), stack("drift"),
                            {"units": "N/m^2, N m/m^2", "method": (
                                "far-field (Maruo, capytaine Kochin), open water only; NaN next to the wall"
                                if settings.drift_method == "far_field_open" else "near-field (Pinkster)")
                             + (", free-floating motions" if settings.free_floating else ", restrained ship")}),
            "wavenumber": (("omega",), outs[names[0]]["wavenumber"], {"units": "rad/m"}),
            "mass_matrix": (("influenced_dof", "radiating_dof"), outs[names[0]]["M"], {"units": "kg, kg m, kg m^2"}),
            "hydrostatic_stiffness": (("influenced_dof", "radiating_dof"), outs[names[0]]["C"], {"units": "N/m, N, N m"}),
        },
        coords={
            "configuration": names,
            "omega": ("omega", omegas, {"units": "rad/s"}),
            "wave_direction": ("wave_direction", np.asarray(settings.wave_angles_deg, float),
                               {"units": "deg", "long_name": "wave angle theta between propagation and ship x axis, towards +y (quay)"}),
            "influenced_dof": dof, "radiating_dof": dof, "drift_dof": ["Surge", "Sway", "Yaw"],
        },
        attrs={
            "capytaine_version": cpt.__version__,
            "hull": p.name,
            "hull_particulars": repr(p.as_dict()),
            "settings": repr(dataclasses.asdict(settings)),
            "water_depth_m": float(settings.water_depth_m),
            "wall_distance_m": float("nan") if settings.wall_distance_m is None else float(settings.wall_distance_m),
            "rho_kg_m3": settings.rho_kg_m3,
            "g_m_s2": G_M_S2,
            "mesh_hull_panels": str(nb_faces),
            "image_method_form": settings.form,
            "green_function": "Delhommeau, finite_depth_prony_decomposition_method=fortran",
            "reference_point": "midship, waterline, centre plane (x fwd, y to quay, z up)",
            "time_convention": "Re[x exp(-i omega t)], per unit wave amplitude at the ship origin",
            "irregular_frequencies": "removed with an interior lid on z = 0",
            "compute_time_s": time.perf_counter() - t0,
        },
    )
    return ds


def with_reflection(ds: xr.Dataset, reflection_coefficient: float) -> xr.Dataset:
    """Blend the open-water and perfect-wall (image method) solutions for a wall of
    reflection coefficient R:  X(R) = X_open + R (X_wall - X_open)  for A, B, A_inf, the
    exciting forces and the drift forces.

    R = 0 gives the dolphin berth, R = 1 the image method. Every wall-induced part of the
    field (the reflected incident wave, the re-reflected scattered and radiated waves) scales
    with the amplitude reflected by the wall, hence linearly with R to first order; a convex
    combination also keeps B positive. See docs/solver/hydrodynamics.md for the reasoning.

    Parameters
    ----------
    ds : xarray.Dataset
        From :func:`compute_database`.
    reflection_coefficient : float
        R in [0, 1] [-].
    """
    R = float(reflection_coefficient)
    if not 0.0 <= R <= 1.0:
        raise ValueError("reflection coefficient must be in [0, 1]")
    open_ = ds.sel(configuration="open_water", drop=True)
    if R == 0.0 or "quay_wall" not in ds.configuration.values:
        if R > 0.0:
            raise ValueError("database has no quay-wall configuration")
        out = open_
    else:
        wall = ds.sel(configuration="quay_wall", drop=True)
        out = open_.copy()
        for v in ds.data_vars:
            if "configuration" in ds[v].dims:
                out[v] = open_[v] + R * (wall[v] - open_[v])
                out[v].attrs = ds[v].attrs
    out.attrs = dict(ds.attrs, reflection_coefficient=R)
    return out


def complex_var(ds: xr.Dataset, name: str) -> xr.DataArray:
    """Recombine ``<name>_re`` and ``<name>_im`` into a complex DataArray."""
    return ds[f"{name}_re"] + 1j * ds[f"{name}_im"]
