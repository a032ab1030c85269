"""Energy, dissipation and statics of the 6-DOF model (Appendix A): the quantities its physics
checks (:mod:`auvlib.sixdof.checks`) and the trim of the designed hull are stated in."""

from __future__ import annotations

import math

import numpy as np

from .model import (
    ETA,
    NU,
    mass_matrix,
)
from .params import SixDofParams

__all__ = [
    "kinetic_energy",
    "potential_energy",
    "mechanical_energy",
    "damping_forces",
    "dissipated_power",
    "static_attitude",
]


def kinetic_energy(nu, params: SixDofParams):
    """(1/2) nu^T M nu [J], rigid body plus added mass.

    Parameters
    ----------
    nu : array_like
        (..., 6) body velocities (u, v, w, p, q, r); leading batch axes allowed.
    params : SixDofParams
        The vehicle.

    Returns
    -------
    float or numpy.ndarray
        One value per velocity vector.
    """
    nu = np.asarray(nu, dtype=float)
    return 0.5 * np.einsum("...i,ij,...j->...", nu, mass_matrix(params), nu)[()]


def potential_energy(eta, params: SixDofParams):
    """U(eta) = (B - W) z - (W r_G - B r_B) . R^T e_3 [J] (z down, R = J1 of (A.1)).

    Its gradient mapped by J(eta) is g(eta): dU/dt = nu^T g(eta), so g is conservative.

    Parameters
    ----------
    eta : array_like
        (..., 6) positions and angles (x, y, z, phi, theta, psi); leading batch axes allowed.
    params : SixDofParams
        The vehicle.

    Returns
    -------
    float or numpy.ndarray
    """
    d = params
    eta = np.asarray(eta, dtype=float)
    z, phi, theta = eta[..., 2], eta[..., 3], eta[..., 4]
    a = d.W * np.array([d.x_g, d.y_g, d.z_g]) - d.B * np.array([d.x_b, d.y_b, d.z_b])
    down = (-np.sin(theta), np.cos(theta) * np.sin(phi), np.cos(theta) * np.cos(phi))
    return ((d.B - d.W) * z - (a[0] * down[0] + a[1] * down[1] + a[2] * down[2]))[()]


def mechanical_energy(state, params: SixDofParams):
    """Kinetic plus potential energy [J].

    Parameters
    ----------
    state : array_like
        (..., 12) states (x, y, z, phi, theta, psi, u, v, w, p, q, r).
    params : SixDofParams
        The vehicle.

    Returns
    -------
    float or numpy.ndarray
    """
    s = np.asarray(state, dtype=float)
    return kinetic_energy(s[..., NU], params) + potential_energy(s[..., ETA], params)


def damping_forces(nu, params: SixDofParams) -> np.ndarray:
    """D(nu) nu, vectorised (:func:`damping_matrix` for one velocity).

    Parameters
    ----------
    nu : array_like
        (..., 6) body velocities.
    params : SixDofParams
        The vehicle.

    Returns
    -------
    numpy.ndarray
        (..., 6) [N, N m].
    """
    d = params
    nu = np.asarray(nu, dtype=float)
    u, v, w, p, q, r = np.moveaxis(nu, -1, 0)
    Y_ur = d.Y_ur - d.X_udot
    Z_uq = d.Z_uq + d.X_udot
    M_uw = d.M_uw - (d.X_udot - d.Z_wdot)
    M_uq = d.M_uq + d.Z_qdot
    N_uv = d.N_uv - (d.Y_vdot - d.X_udot)
    N_ur = d.N_ur - d.Y_rdot
    out = np.stack(
        [
            (d.X_u + d.X_uu * np.abs(u)) * u + d.X_vv * v * v + d.X_ww * w * w,
            (d.Y_v + d.Y_vv * np.abs(v) + d.Y_uv * u) * v + (d.Y_rr * np.abs(r) + Y_ur * u) * r,
            (d.Z_w + d.Z_ww * np.abs(w) + d.Z_uw * u) * w + (d.Z_qq * np.abs(q) + Z_uq * u) * q,
            (d.K_p + d.K_pp * np.abs(p)) * p,
            (d.M_ww * np.abs(w) + M_uw * u) * w + (d.M_q + d.M_qq * np.abs(q) + M_uq * u) * q,
            (d.N_vv * np.abs(v) + N_uv * u) * v + (d.N_r + d.N_rr * np.abs(r) + N_ur * u) * r,
        ],
        axis=-1,
    )
    return -out


def dissipated_power(nu, params: SixDofParams):
    """nu^T D(nu) nu [W]: with zero inputs, dE/dt = -nu^T D(nu) nu (C skew-symmetric, g
    conservative). E never increases where it is >= 0; the published lift and cross-flow
    terms are forward-flight models and make it >= 0 only for u >= 0 (see the 6-DOF chapter).

    Parameters
    ----------
    nu : array_like
        (..., 6) body velocities.
    params : SixDofParams
        The vehicle.

    Returns
    -------
    float or numpy.ndarray
    """
    nu = np.asarray(nu, dtype=float)
    return np.sum(nu * damping_forces(nu, params), axis=-1)[()]


def static_attitude(params: SixDofParams) -> tuple[float, float]:
    """The roll and pitch (phi, theta) [rad] at which the restoring moments of g(eta) vanish,
    with the centre of gravity below the centre of buoyancy's line of action (the stable one).

    With W r_G - B r_B = (a, b, c), the moments vanish when the vector (a, b, c) points along
    R^T e_3 (the body-axes "down"): tan(theta) = -a / sqrt(b^2 + c^2) (nose up positive when
    the CG moment lies aft, a < 0) and tan(phi) = b / c.

    Parameters
    ----------
    params : SixDofParams
        The vehicle.

    Returns
    -------
    tuple of float
        (phi, theta).

    Raises
    ------
    ValueError
        If W r_G - B r_B is zero (no restoring moment: every attitude is an equilibrium).
    """
    d = params
    a = d.W * d.x_g - d.B * d.x_b
    b = d.W * d.y_g - d.B * d.y_b
    c = d.W * d.z_g - d.B * d.z_b
    if math.hypot(a, b, c) == 0.0:
        raise ValueError(
            f"{d.name!r} has W r_G = B r_B: no restoring moment, every attitude is an equilibrium"
        )
    # down = (-sin theta, cos theta sin phi, cos theta cos phi) parallel to (a, b, c), with the
    # positive multiple (stable: the weight's moment arm hangs below)
    n = math.hypot(a, b, c)
    theta = math.asin(max(-1.0, min(1.0, -a / n)))
    phi = math.atan2(b, c)
    return float(phi), float(theta)
