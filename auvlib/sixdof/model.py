"""The 6-DOF dynamics of Appendix A, (A.1)-(A.10): a readable matrix form and the compiled kernel.

State (leading batch axes allowed, ``state[..., i]``)::

    eta = (x, y, z, phi, theta, psi)   position [m] (north, east, down) and Euler angles [rad]
    nu  = (u, v, w, p, q, r)           body velocities [m/s] and rates [rad/s]

Inputs: the propeller thrust T [N], the rudder delta_r and the stern planes delta_s [rad].
Sign conventions: the thesis's (chapter 3) rudder, delta_r > 0 gives a negative yaw moment
(N_uudr < 0); Prestero's stern planes, delta_s > 0 gives Z < 0 at the tail and a nose-down
pitch moment (Z_uuds < 0, M_uuds < 0), so it dives the vehicle.

The matrix form (Fossen 2011, secs. 3.3, 4.1, 6.3), in the notation of the thesis's Appendix A::

    eta_dot = J(eta) nu                                                     (A.3)
    (M_RB + M_A) nu_dot + C_RB(nu) nu + C_A(nu) nu + D(nu) nu + g(eta) = tau  (A.4)-(A.10)

- :func:`rigid_body_mass_matrix` and :func:`rigid_body_coriolis`: the left-hand sides of
  (A.4)-(A.9), which are exactly Fossen's rigid-body equations about the body origin;
- :func:`added_mass_matrix` and :func:`added_mass_coriolis`: the ``X_udot u_dot ...`` terms of
  (A.10) and the added-mass cross terms (X_wq w q, X_vr v r, ..., the Munk moments), from
  Kirchhoff's equations with a symmetric M_A. Both C matrices are skew-symmetric, so
  ``nu^T C(nu) nu = 0``: they move energy between the axes and never create it;
- :func:`damping_matrix`: quadratic drag, cross-flow, linear damping and the lift left in the
  published lift coefficients after their added-mass part;
- :func:`restoring_forces`: g(eta) from W, B, r_G and r_B (the X_HS ... N_HS of (A.10));
- :func:`control_forces`: tau from the thruster, the rudder and the stern planes.

The compiled kernel :func:`plant_rhs` instead writes (A.4)-(A.10) term by term, as printed (with
the completions named in :mod:`auvlib.sixdof.params`); the tests hold it to the matrix form on
random states to round-off. It reads the :data:`PLANT6` block (:mod:`auvlib.layout`), which
carries the inverse of M = M_RB + M_A computed once when the block is packed: M is constant, so
every right-hand side costs one 6x6 product instead of a solve.

Locked degrees of freedom (e.g. roll, pitch and heave, to compare with the 3-DOF model): a locked
velocity keeps zero acceleration; the others follow from M restricted to the free ones (the
reaction forces of the lock do no work). :func:`plant_parameters` builds the block with the
locks in its inverse mass matrix.
"""

from __future__ import annotations

import math

import numpy as np

from .. import validate
from .._jit import kernel
from ..kinematics import J
from ..layout import Block, Field
from .params import COEFFICIENTS6, SixDofParams, coefficients6_kernel

__all__ = [
    "STATE_NAMES",
    "ETA",
    "NU",
    "DOF_NAMES",
    "THETA_BOUND",
    "BOUNDS",
    "PLANT6",
    "skew",
    "rigid_body_mass_matrix",
    "added_mass_matrix",
    "mass_matrix",
    "coriolis_from_mass",
    "rigid_body_coriolis",
    "added_mass_coriolis",
    "damping_matrix",
    "restoring_forces",
    "control_forces",
    "locked_inverse",
    "nu_dot_matrix_form",
    "state_derivative_matrix_form",
    "plant_parameters",
    "saturate",
    "forces_kernel",
    "plant_rhs",
    "state_derivative",
]

STATE_NAMES = ("x", "y", "z", "phi", "theta", "psi", "u", "v", "w", "p", "q", "r")
#: Slices of the state: the position and attitude eta, the body velocities nu.
ETA = slice(0, 6)
NU = slice(6, 12)
#: The six degrees of freedom, in the order of nu.
DOF_NAMES = ("surge", "sway", "heave", "roll", "pitch", "yaw")

#: A run stops when abs(theta) exceeds this [rad] (89.4 deg): J2 of (A.2) divides by cos(theta),
#: so the Euler angles cannot follow a vehicle pitching through the vertical (gimbal lock).
THETA_BOUND = math.pi / 2 - 0.01

#: Physical bounds of the 12 states: positions [m], angles [rad] (theta: :data:`THETA_BOUND`),
#: velocities [m/s] and rates [rad/s]. Beyond them a run has diverged.
BOUNDS = np.array([1e7, 1e7, 1e5, 1e5, THETA_BOUND, 1e5, 15.0, 15.0, 15.0, 20.0, 5.0, 5.0])

#: The 6-DOF plant block: the (A.10) coefficients, the inverse mass matrix (row-major, with any
#: locks), the actuator limits and a constant horizontal current (kinematic, as in
#: :mod:`auvlib.models`).
PLANT6 = Block(
    "plant6",
    [
        Field("coefficients", COEFFICIENTS6.size, "auvlib.sixdof.params.COEFFICIENTS6"),
        Field("Minv", 36, "(M_RB + M_A)^-1, row-major, locked rows/columns zero [1/kg, ...]"),
        Field("rudder_max", doc="limit on abs(delta_r) [rad]"),
        Field("stern_max", doc="limit on abs(delta_s) [rad]"),
        Field("thrust_min", doc="thrust limits [N]"),
        Field("thrust_max"),
        Field("V_cx", doc="current, inertial frame [m/s]"),
        Field("V_cy"),
    ],
)
_PL = PLANT6.index


# --------------------------------------------------------------------------------------------
# The matrix form (readable numpy reference)
# --------------------------------------------------------------------------------------------


def skew(a) -> np.ndarray:
    """S(a): the skew-symmetric matrix with S(a) b = a x b.

    Parameters
    ----------
    a : array_like
        A 3-vector.

    Returns
    -------
    numpy.ndarray
        (3, 3).
    """
    a1, a2, a3 = np.asarray(a, dtype=float)
    return np.array([[0.0, -a3, a2], [a3, 0.0, -a1], [-a2, a1, 0.0]])


def _rg(d: SixDofParams):
    return np.array([d.x_g, d.y_g, d.z_g])


def _inertia(d: SixDofParams) -> np.ndarray:
    """I_o: the inertia tensor about the body origin, as (A.7)-(A.9) use it."""
    return np.array(
        [
            [d.I_x, -d.I_xy, -d.I_xz],
            [-d.I_xy, d.I_y, -d.I_yz],
            [-d.I_xz, -d.I_yz, d.I_z],
        ]
    )


def rigid_body_mass_matrix(params: SixDofParams) -> np.ndarray:
    """M_RB = [[m I, -m S(r_G)], [m S(r_G), I_o]]: the acceleration terms of (A.4)-(A.9).

    Fossen (2011, sec. 3.3). Row 4, for example, reads I_x p_dot - I_xy q_dot - I_xz r_dot +
    m (y_g w_dot - z_g v_dot), the acceleration part of (A.7).

    Parameters
    ----------
    params : SixDofParams
        The vehicle.

    Returns
    -------
    numpy.ndarray
        (6, 6), symmetric.
    """
    m = params.m
    S = skew(_rg(params))
    out = np.zeros((6, 6))
    out[:3, :3] = m * np.eye(3)
    out[:3, 3:] = -m * S
    out[3:, :3] = m * S
    out[3:, 3:] = _inertia(params)
    return out


def added_mass_matrix(params: SixDofParams) -> np.ndarray:
    """M_A = -[the derivatives X_udot ... N_rdot of Table A.2], symmetric (N_vdot = Y_rdot,
    M_wdot = Z_qdot); the added-mass terms of (A.10) are -M_A nu_dot.

    Parameters
    ----------
    params : SixDofParams
        The vehicle.

    Returns
    -------
    numpy.ndarray
        (6, 6).
    """
    d = params
    out = -np.diag([d.X_udot, d.Y_vdot, d.Z_wdot, d.K_pdot, d.M_qdot, d.N_rdot])
    out[1, 5] = out[5, 1] = -d.Y_rdot
    out[2, 4] = out[4, 2] = -d.Z_qdot
    return out


def mass_matrix(params: SixDofParams) -> np.ndarray:
    """M = M_RB + M_A [kg, kg m, kg m^2].

    Parameters
    ----------
    params : SixDofParams
        The vehicle.

    Returns
    -------
    numpy.ndarray
        (6, 6), symmetric positive definite (checked by :class:`SixDofParams`).
    """
    return rigid_body_mass_matrix(params) + added_mass_matrix(params)


def coriolis_from_mass(M, nu) -> np.ndarray:
    """C(nu) of a symmetric 6x6 mass matrix, in the skew-symmetric form

        C(nu) = [[0, -S(M11 nu1 + M12 nu2)], [-S(M11 nu1 + M12 nu2), -S(M21 nu1 + M22 nu2)]]

    (Fossen 2011, sec. 3.3 for M_RB, sec. 6.3 for M_A): C(nu) = -C(nu)^T, so nu^T C nu = 0.

    Parameters
    ----------
    M : array_like
        (6, 6) symmetric mass matrix.
    nu : array_like
        (u, v, w, p, q, r).

    Returns
    -------
    numpy.ndarray
        (6, 6).
    """
    M = np.asarray(M, dtype=float)
    nu = np.asarray(nu, dtype=float)
    n1, n2 = nu[:3], nu[3:]
    a = skew(M[:3, :3] @ n1 + M[:3, 3:] @ n2)
    b = skew(M[3:, :3] @ n1 + M[3:, 3:] @ n2)
    out = np.zeros((6, 6))
    out[:3, 3:] = -a
    out[3:, :3] = -a
    out[3:, 3:] = -b
    return out


def rigid_body_coriolis(nu, params: SixDofParams) -> np.ndarray:
    """C_RB(nu): the velocity terms of the left-hand sides of (A.4)-(A.9) (e.g. m (w q - v r)
    in surge, (I_z - I_y) q r in roll), as C_RB(nu) nu.

    Parameters
    ----------
    nu : array_like
        (u, v, w, p, q, r).
    params : SixDofParams
        The vehicle.

    Returns
    -------
    numpy.ndarray
        (6, 6), skew-symmetric.
    """
    return coriolis_from_mass(rigid_body_mass_matrix(params), nu)


def added_mass_coriolis(nu, params: SixDofParams) -> np.ndarray:
    """C_A(nu): the added-mass cross terms of (A.10) (X_wq w q, X_vr v r, Y_wp w p, the Munk
    moments (X_udot - Z_wdot) u w and (Y_vdot - X_udot) u v, ...) as -C_A(nu) nu.

    Parameters
    ----------
    nu : array_like
        (u, v, w, p, q, r).
    params : SixDofParams
        The vehicle.

    Returns
    -------
    numpy.ndarray
        (6, 6), skew-symmetric.
    """
    return coriolis_from_mass(added_mass_matrix(params), nu)


def damping_matrix(nu, params: SixDofParams) -> np.ndarray:
    """D(nu): the damping and lift of (A.10) that C_A does not carry, as -D(nu) nu.

    Quadratic drag and cross-flow (X_uu abs(u), Y_vv abs(v), Y_rr abs(r), ...), linear damping
    (X_u ...), Table B.2's X_vv v^2 and X_ww w^2, and the lift part of each published lift
    coefficient, i.e. the total minus its added-mass part: Y_ur - X_udot, Z_uq + X_udot,
    M_uw - (X_udot - Z_wdot), M_uq + Z_qdot, N_uv - (Y_vdot - X_udot), N_ur - Y_rdot (Y_uv
    and Z_uw have no added-mass part).

    Parameters
    ----------
    nu : array_like
        (u, v, w, p, q, r).
    params : SixDofParams
        The vehicle.

    Returns
    -------
    numpy.ndarray
        (6, 6). nu^T D(nu) nu is the power the water takes out (:func:`dissipated_power`).
    """
    d = params
    u, v, w, p, q, r = np.asarray(nu, dtype=float)
    Y_ur = d.Y_ur - d.X_udot
    Z_uq = d.Z_uq + d.X_udot
    M_uw = d.M_uw - (d.X_udot - d.Z_wdot)
    M_uq = d.M_uq + d.Z_qdot
    N_uv = d.N_uv - (d.Y_vdot - d.X_udot)
    N_ur = d.N_ur - d.Y_rdot
    D = np.zeros((6, 6))
    D[0, 0] = d.X_u + d.X_uu * abs(u)
    D[0, 1] = d.X_vv * v
    D[0, 2] = d.X_ww * w
    D[1, 1] = d.Y_v + d.Y_vv * abs(v) + d.Y_uv * u
    D[1, 5] = d.Y_rr * abs(r) + Y_ur * u
    D[2, 2] = d.Z_w + d.Z_ww * abs(w) + d.Z_uw * u
    D[2, 4] = d.Z_qq * abs(q) + Z_uq * u
    D[3, 3] = d.K_p + d.K_pp * abs(p)
    D[4, 2] = d.M_ww * abs(w) + M_uw * u
    D[4, 4] = d.M_q + d.M_qq * abs(q) + M_uq * u
    D[5, 1] = d.N_vv * abs(v) + N_uv * u
    D[5, 5] = d.N_r + d.N_rr * abs(r) + N_ur * u
    return -D


def restoring_forces(eta, params: SixDofParams) -> np.ndarray:
    """g(eta): weight W = m g at r_G and buoyancy B at r_B, as -g(eta) in (A.10)'s X_HS ... N_HS.

    Written in vector form: with R = J1(phi, theta, psi) of (A.1), the weight in body axes is
    f_G = R^T (0, 0, W), the buoyancy f_B = -R^T (0, 0, B), and
    g = -[f_G + f_B; r_G x f_G + r_B x f_B] (Fossen 2011, sec. 4.1).

    Parameters
    ----------
    eta : array_like
        (x, y, z, phi, theta, psi); only the angles matter.
    params : SixDofParams
        The vehicle.

    Returns
    -------
    numpy.ndarray
        (6,) [N, N, N, N m, N m, N m].
    """
    d = params
    phi, theta, psi = np.asarray(eta, dtype=float)[3:6]
    R = J(np.array([phi, theta, psi]))[:3, :3]
    f_G = R.T @ np.array([0.0, 0.0, d.W])
    f_B = -R.T @ np.array([0.0, 0.0, d.B])
    r_B = np.array([d.x_b, d.y_b, d.z_b])
    return -np.concatenate([f_G + f_B, np.cross(_rg(d), f_G) + np.cross(r_B, f_B)])


def control_forces(nu, thrust: float, rudder: float, stern: float, params: SixDofParams):
    """tau of the thruster, the rudder and the stern planes (A.10):

        X = T + (X_drdr delta_r^2 + X_dsds delta_s^2) u^2 + (X_wds w + X_qds q) u delta_s
        Y = Y_uudr u^2 delta_r,  Z = Z_uuds u^2 delta_s,  K = K_T T,
        M = M_uuds u^2 delta_s,  N = N_uudr u^2 delta_r

    Parameters
    ----------
    nu : array_like
        (u, v, w, p, q, r).
    thrust : float
        Applied thrust T [N].
    rudder : float
        Applied rudder angle delta_r [rad].
    stern : float
        Applied stern-plane angle delta_s [rad].
    params : SixDofParams
        The vehicle.

    Returns
    -------
    numpy.ndarray
        (6,) [N, N, N, N m, N m, N m].
    """
    d = params
    u, _, w, _, q, _ = np.asarray(nu, dtype=float)
    uu = u * u
    return np.array(
        [
            thrust
            + (d.X_drdr * rudder**2 + d.X_dsds * stern**2) * uu
            + (d.X_wds * w + d.X_qds * q) * u * stern,
            d.Y_uudr * uu * rudder,
            d.Z_uuds * uu * stern,
            d.K_T * thrust,
            d.M_uuds * uu * stern,
            d.N_uudr * uu * rudder,
        ]
    )


def _locks(locks) -> tuple:
    if isinstance(locks, str):
        locks = (locks,)
    out = []
    for k in locks:
        validate.choice("locks", k, DOF_NAMES)
        out.append(DOF_NAMES.index(k))
    return tuple(sorted(set(out)))


def locked_inverse(M, locks=()) -> np.ndarray:
    """The inverse mass matrix with some degrees of freedom locked: zero rows and columns for
    the locked ones, the inverse of M restricted to the free ones elsewhere.

    Parameters
    ----------
    M : array_like
        (6, 6) mass matrix.
    locks : sequence of str
        Names from :data:`DOF_NAMES` ("heave", "roll", "pitch", ...).

    Returns
    -------
    numpy.ndarray
        (6, 6).
    """
    M = np.asarray(M, dtype=float)
    free = [i for i in range(6) if i not in _locks(locks)]
    out = np.zeros((6, 6))
    if free:
        out[np.ix_(free, free)] = np.linalg.inv(M[np.ix_(free, free)])
    return out


def nu_dot_matrix_form(eta, nu, thrust, rudder, stern, params: SixDofParams, locks=()):
    """nu_dot = M^-1 (tau - C_RB(nu) nu - C_A(nu) nu - D(nu) nu - g(eta)), (A.4)-(A.10).

    Inputs are applied as given (no saturation); a locked degree of freedom has zero
    acceleration.

    Parameters
    ----------
    eta : array_like
        (x, y, z, phi, theta, psi).
    nu : array_like
        (u, v, w, p, q, r).
    thrust : float
        Thrust T [N].
    rudder : float
        Rudder delta_r [rad].
    stern : float
        Stern planes delta_s [rad].
    params : SixDofParams
        The vehicle.
    locks : sequence of str
        Locked degrees of freedom (:data:`DOF_NAMES`).

    Returns
    -------
    numpy.ndarray
        (u_dot, v_dot, w_dot, p_dot, q_dot, r_dot).

    Examples
    --------
    REMUS 100 ballasted neutrally, running straight and level at the speed Prestero's cruise
    thrust holds against his axial drag, does not accelerate:

    >>> from auvlib.sixdof.vehicles import REMUS100
    >>> d = REMUS100.replace(B=REMUS100.W, K_T=0.0)
    >>> u = (3.86 / 1.62) ** 0.5
    >>> a = nu_dot_matrix_form([0, 0, 10, 0, 0, 0], [u, 0, 0, 0, 0, 0], 3.86, 0.0, 0.0, d)
    >>> bool(np.allclose(a, 0.0))
    True

    The stern planes (delta_s > 0) pitch it nose down:

    >>> q_dot = nu_dot_matrix_form([0, 0, 10, 0, 0, 0], [u, 0, 0, 0, 0, 0], 3.86, 0.0, 0.1, d)[4]
    >>> bool(q_dot < 0)
    True
    """
    nu = np.asarray(nu, dtype=float)
    C = rigid_body_coriolis(nu, params) + added_mass_coriolis(nu, params)
    rhs = (
        control_forces(nu, thrust, rudder, stern, params)
        - C @ nu
        - damping_matrix(nu, params) @ nu
        - restoring_forces(eta, params)
    )
    M = mass_matrix(params)
    if locks:
        return locked_inverse(M, locks) @ rhs
    return np.linalg.solve(M, rhs)


def state_derivative_matrix_form(state, thrust, rudder, stern, params: SixDofParams, locks=()):
    """d/dt of the 12 states from the matrix form: eta_dot = J(eta) nu (A.3) and
    :func:`nu_dot_matrix_form`. What a student would hand to ``scipy.integrate.solve_ivp``.

    Parameters
    ----------
    state : array_like
        (x, y, z, phi, theta, psi, u, v, w, p, q, r).
    thrust : float
        Thrust T [N].
    rudder : float
        Rudder delta_r [rad].
    stern : float
        Stern planes delta_s [rad].
    params : SixDofParams
        The vehicle.
    locks : sequence of str
        Locked degrees of freedom.

    Returns
    -------
    numpy.ndarray
        (12,).
    """
    s = np.asarray(state, dtype=float)
    eta, nu = s[ETA], s[NU]
    return np.concatenate(
        [J(eta[3:6]) @ nu, nu_dot_matrix_form(eta, nu, thrust, rudder, stern, params, locks)]
    )


# --------------------------------------------------------------------------------------------
# The compiled model
# --------------------------------------------------------------------------------------------


def plant_parameters(params: SixDofParams, locks=(), current=None) -> np.ndarray:
    """The :data:`PLANT6` block that the compiled kernels read.

    Parameters
    ----------
    params : SixDofParams
        The vehicle (coefficients and actuator limits).
    locks : sequence of str
        Locked degrees of freedom (:data:`DOF_NAMES`), e.g. ("heave", "roll", "pitch").
    current : auvlib.models.Current or None
        A constant horizontal current (default none).

    Returns
    -------
    numpy.ndarray
    """
    if not isinstance(params, SixDofParams):
        raise TypeError(f"params must be a SixDofParams, got {type(params).__name__}")
    V_x = V_y = 0.0
    if current is not None:
        V_x, V_y = current.V_x, current.V_y
    return PLANT6.pack(
        coefficients=params.as_block(),
        Minv=locked_inverse(mass_matrix(params), locks).ravel(),
        rudder_max=params.rudder_max,
        stern_max=params.stern_max,
        thrust_min=params.thrust_min,
        thrust_max=params.thrust_max,
        V_cx=V_x,
        V_cy=V_y,
    )


@kernel
def saturate(T, dr, ds, p, base):
    """Clip thrust [N], rudder and stern planes [rad] to the limits of the :data:`PLANT6` block
    at ``p[base]``.

    Parameters
    ----------
    T, dr, ds : float
        Commanded thrust [N], rudder [rad], stern planes [rad].
    p : numpy.ndarray
        The parameter vector.
    base : int
        Offset of the :data:`PLANT6` block.

    Returns
    -------
    tuple of float
        The applied (T, dr, ds).
    """
    lim = p[base + _PL.rudder_max]
    dr = min(max(dr, -lim), lim)
    lim = p[base + _PL.stern_max]
    ds = min(max(ds, -lim), lim)
    T = min(max(T, p[base + _PL.thrust_min]), p[base + _PL.thrust_max])
    return T, dr, ds


@kernel
def forces_kernel(phi, theta, u, v, w, p, q, r, T, dr, ds, k):
    """Everything in (A.4)-(A.10) except the accelerations, moved to the right-hand side:
    F = X_total - m[-v r + w q - x_g(q^2 + r^2) + y_g p q + z_g p r], ... so that
    M nu_dot = F with M = M_RB + M_A.

    Written term by term from the thesis's (A.4)-(A.9) (rigid body), (A.10) (hydrostatics,
    drag, lift, added-mass cross terms, propeller, fins) and the completions of
    :mod:`auvlib.sixdof.params` (Kirchhoff's roll moments, linear damping, Table B.2's surge
    drag terms, the propeller's roll torque).

    Parameters
    ----------
    phi, theta : float
        Roll and pitch [rad].
    u, v, w : float
        Body velocities [m/s].
    p, q, r : float
        Body rates [rad/s].
    T, dr, ds : float
        Applied thrust [N], rudder and stern planes [rad].
    k : Coefficients6
        The coefficients (:func:`auvlib.sixdof.params.coefficients6_kernel`).

    Returns
    -------
    tuple of float
        (F_X, F_Y, F_Z, F_K, F_M, F_N) [N, N m].
    """
    m = k.m
    xg, yg, zg = k.x_g, k.y_g, k.z_g
    # rigid-body velocity terms of the left-hand sides of (A.4)-(A.9)
    cX = m * (-v * r + w * q - xg * (q * q + r * r) + yg * p * q + zg * p * r)
    cY = m * (-w * p + u * r - yg * (p * p + r * r) + zg * q * r + xg * p * q)
    cZ = m * (-u * q + v * p - zg * (q * q + p * p) + xg * p * r + yg * q * r)
    cK = (
        (k.I_z - k.I_y) * q * r
        - p * q * k.I_xz
        + (r * r - q * q) * k.I_yz
        + p * r * k.I_xy
        + m * (yg * (-u * q + v * p) - zg * (-w * p + u * r))
    )
    cM = (
        (k.I_x - k.I_z) * p * r
        - q * r * k.I_xy
        + (p * p - r * r) * k.I_xz
        + q * p * k.I_yz
        + m * (zg * (-v * r + w * q) - xg * (-u * q + v * p))
    )
    cN = (
        (k.I_y - k.I_x) * p * q
        - r * p * k.I_yz
        + (q * q - p * p) * k.I_xy
        + r * q * k.I_xz
        + m * (xg * (-w * p + u * r) - yg * (-v * r + w * q))
    )
    # hydrostatics X_HS ... N_HS
    sth, cth = math.sin(theta), math.cos(theta)
    sph, cph = math.sin(phi), math.cos(phi)
    W, B = k.W, k.B
    gx = xg * W - k.x_b * B
    gy = yg * W - k.y_b * B
    gz = zg * W - k.z_b * B
    X_HS = -(W - B) * sth
    Y_HS = (W - B) * cth * sph
    Z_HS = (W - B) * cth * cph
    K_HS = gy * cth * cph - gz * cth * sph
    M_HS = -gz * sth - gx * cth * cph
    N_HS = gx * cth * sph + gy * sth
    uu = u * u
    # (A.10), with the completions
    X = (
        X_HS
        + k.X_uu * u * abs(u)
        + k.X_u * u
        + k.X_wq * w * q
        + k.X_qq * q * q
        + k.X_vr * v * r
        + k.X_rr * r * r
        + k.X_vv * v * v
        + k.X_ww * w * w
        + (k.X_drdr * dr * dr + k.X_dsds * ds * ds) * uu
        + (k.X_wds * w + k.X_qds * q) * u * ds
        + T
    )
    Y = (
        Y_HS
        + k.Y_vv * v * abs(v)
        + k.Y_rr * r * abs(r)
        + k.Y_v * v
        + k.Y_ur * u * r
        + k.Y_wp * w * p
        + k.Y_pq * p * q
        + k.Y_uv * u * v
        + k.Y_uudr * uu * dr
    )
    Z = (
        Z_HS
        + k.Z_ww * w * abs(w)
        + k.Z_qq * q * abs(q)
        + k.Z_w * w
        + k.Z_uq * u * q
        + k.Z_vp * v * p
        + k.Z_rp * r * p
        + k.Z_uw * u * w
        + k.Z_uuds * uu * ds
    )
    K = (
        K_HS
        + k.K_pp * p * abs(p)
        + k.K_p * p
        + k.K_vw * v * w
        + k.K_vq * v * q
        + k.K_wr * w * r
        + k.K_qr * q * r
        + k.K_T * T
    )
    M = (
        M_HS
        + k.M_ww * w * abs(w)
        + k.M_qq * q * abs(q)
        + k.M_q * q
        + k.M_uq * u * q
        + k.M_vp * v * p
        + k.M_rp * r * p
        + k.M_uw * u * w
        + k.M_uuds * uu * ds
    )
    N = (
        N_HS
        + k.N_vv * v * abs(v)
        + k.N_rr * r * abs(r)
        + k.N_r * r
        + k.N_ur * u * r
        + k.N_wp * w * p
        + k.N_pq * p * q
        + k.N_uv * u * v
        + k.N_uudr * uu * dr
    )
    return X - cX, Y - cY, Z - cZ, K - cK, M - cM, N - cN


@kernel
def plant_rhs(x, T, dr, ds, p, base, dx):
    """Write d/dt of the 12 plant states into dx[0:12]: (A.3) with J1, J2 of (A.1)-(A.2) plus
    the current, and nu_dot = M^-1 F (:func:`forces_kernel`). Commands are saturated here.

    Parameters
    ----------
    x : numpy.ndarray
        The state; x[0:12] are the plant's :data:`STATE_NAMES`.
    T, dr, ds : float
        Commanded thrust [N], rudder [rad], stern planes [rad].
    p : numpy.ndarray
        The parameter vector; p[base:] holds the :data:`PLANT6` block.
    base : int
        Offset of the block.
    dx : numpy.ndarray
        Output; dx[0:12] is written.

    Returns
    -------
    tuple of float
        The applied (T, dr, ds).
    """
    T, dr, ds = saturate(T, dr, ds, p, base)
    phi, theta, psi = x[3], x[4], x[5]
    u, v, w, pp, q, r = x[6], x[7], x[8], x[9], x[10], x[11]
    cph, sph = math.cos(phi), math.sin(phi)
    cth, sth = math.cos(theta), math.sin(theta)
    cps, sps = math.cos(psi), math.sin(psi)
    # (A.1): eta1_dot = J1 nu1, plus the current
    dx[0] = (
        cps * cth * u
        + (-sps * cph + cps * sth * sph) * v
        + (sps * sph + cps * cph * sth) * w
        + p[base + _PL.V_cx]
    )
    dx[1] = (
        sps * cth * u
        + (cps * cph + sph * sth * sps) * v
        + (-cps * sph + sth * sps * cph) * w
        + p[base + _PL.V_cy]
    )
    dx[2] = -sth * u + cth * sph * v + cth * cph * w
    # (A.2): eta2_dot = J2 nu2 (singular at cos(theta) = 0: theta is bounded, THETA_BOUND)
    tth = sth / cth
    dx[3] = pp + sph * tth * q + cph * tth * r
    dx[4] = cph * q - sph * r
    dx[5] = (sph * q + cph * r) / cth
    k = coefficients6_kernel(p, base + _PL.coefficients)
    F = forces_kernel(phi, theta, u, v, w, pp, q, r, T, dr, ds, k)
    mi = base + _PL.Minv
    for i in range(6):
        acc = 0.0
        for j in range(6):
            acc += p[mi + 6 * i + j] * F[j]
        dx[6 + i] = acc
    return T, dr, ds


def state_derivative(state, thrust, rudder, stern, params: SixDofParams, locks=(), current=None):
    """d/dt of one 12-state through the compiled kernel (for tests, events and debugging).

    Parameters
    ----------
    state : array_like
        (x, y, z, phi, theta, psi, u, v, w, p, q, r).
    thrust : float
        Commanded thrust T [N] (clipped to the vehicle's limits).
    rudder : float
        Commanded rudder delta_r [rad] (clipped).
    stern : float
        Commanded stern planes delta_s [rad] (clipped).
    params : SixDofParams
        The vehicle.
    locks : sequence of str
        Locked degrees of freedom.
    current : auvlib.models.Current or None
        A constant current.

    Returns
    -------
    numpy.ndarray
        (12,).
    """
    x = validate.array("state", state, (12,))
    p = plant_parameters(params, locks, current)
    dx = np.empty(12)
    plant_rhs(x, float(thrust), float(rudder), float(stern), p, 0, dx)
    return dx
