"""Depth, heading and speed autopilots for the 6-DOF model: backstepping on the stern planes and
the rudder, verified step by step in :mod:`auvlib.derivations.depth`.

Depth guidance (step 1). With a = u and b = v sin(phi) + w cos(phi), the depth rate of (A.1) is
exactly

    z_dot = -u sin(theta) + cos(theta) (v sin(phi) + w cos(phi)) = -R sin(theta - alpha_e),

R = sqrt(a^2 + b^2), alpha_e = atan2(b, a) (the angle of attack, with roll). The flight-path
angle gamma = theta - alpha_e is what moves the vehicle up or down, not theta: a vehicle that
needs lift to carry its net weight flies with alpha_e != 0. The desired flight path is

    sin(gamma_d) = sin(gamma_max) tanh((e_z + k_I xi_z) / Delta) - z_d_dot / R,  e_z = z - z_d,

clipped to +-sin(gamma_max), so that with gamma = gamma_d and no integral action (k_I = 0),
V1 = e_z^2 / 2 has dV1/dt = -R sin(gamma_max) e_z tanh(e_z / Delta) <= 0. The integral
xi_z_dot = e_z (while abs(e_z) < Delta, and held within abs(k_I xi_z) <= Delta, so that a long
descent does not wind it up) removes the steady depth error that a model
error leaves in the inner loops (a 20 % error in REMUS 100's fin and Munk coefficients leaves
0.47 m without it). The pitch command is
theta_d = alpha_e + gamma_d, clipped to +-theta_max, and passes a second-order command filter
(natural frequency omega_theta, damping zeta_theta, rate bound q_max) whose states theta_c,
theta_c_dot and whose theta_c_ddot are known exactly (theta_d needs no differentiation).

Pitch (steps 2-3). z2 = theta - theta_c. Since theta_dot = q cos(phi) - r sin(phi), the virtual
pitch rate q_d = (theta_c_dot - k_theta z2 + r sin(phi)) / cos(phi) gives
z2_dot = cos(phi) z3 - k_theta z2 with z3 = q - q_d. Asking
z3_dot = -k_q z3 - cos(phi) z2 makes V23 = (z2^2 + z3^2) / 2 decrease as
dV23/dt = -k_theta z2^2 - k_q z3^2.

Heading (steps 4-5), the same with psi_dot = (q sin(phi) + r cos(phi)) / cos(theta): z4 =
wrap(psi - psi_c) (psi_c from a command filter with the commanded turn rate as feed-forward),
r_d = (cos(theta) (psi_c_dot - k_psi z4) - q sin(phi)) / cos(phi), z5 = r - r_d, asking
z5_dot = -k_r z5 - (cos(phi) / cos(theta)) z4: dV45/dt = -k_psi z4^2 - k_r z5^2.

Both requests are linear in (q_dot, r_dot) (roll couples them: z3_dot contains
-tan(phi) r_dot, z5_dot +tan(phi) q_dot); (q_dot, r_dot) = M^-1 F are affine in (delta_r,
delta_s) through the fins' forces, so one 2x2 solve gives both fin angles. The model the
autopilot inverts is the 6-DOF model of its ``model`` block (the plant's, unless a model error
is studied). Exact where: no fin saturates, u >= u_min, cos(phi) >= c_phi_min (the guards),
and the fins' quadratic drag does not reach q_dot, r_dot (zero for REMUS 100, whose
X_drdr = X_dsds = 0, and INFANTE, whose M^-1 does not couple surge with pitch and yaw;
otherwise two fixed-point passes account for it).

Speed: a constant thrust T0 (``speed_mode`` 0: Prestero's cruise thrust, say) or a surge loop
T = -F_x(T = 0) + m_u (-a_u tanh(K_u (u - u_d) / a_u)) with m_u = 1 / (M^-1)_11 (``speed_mode`` 1).

Roll has no actuator: it is left to the metacentric restoring moment and the roll damping.
"""

from __future__ import annotations

import math
from collections import namedtuple
from dataclasses import dataclass

import numpy as np

from .. import validate
from .._jit import jit
from ..layout import Layout, Part, slots
from ..models import Current
from ..serret_frenet import wrap_kernel
from ..sim import ClosedLoop
from ..sixdof import model
from ..sixdof.model import PLANT6
from ..sixdof.params import SixDofParams, coefficients6_kernel
from .autopilot6_settings import COMMAND, GAINS6, AutopilotGains6, Command6

__all__ = [
    "LAYOUT",
    "STATES",
    "SIGNALS",
    "Autopilot6Spec",
    "Autopilot6Out",
    "fin_model",
    "depth_guidance",
    "pitch_loop",
    "stern_for_request",
    "pitch_request",
    "heading_request",
    "autopilot6_law",
    "rhs",
    "signals",
    "autopilot6",
    "initial_state",
    "equilibrium_poles",
    "STEADY_FRACTION",
    "HOLD_TOLERANCE_M",
    "depth_summary",
]


#: Parameter layout: the plant, the model the autopilot believes, its gains, the command.
LAYOUT = Layout(
    "autopilot 6-DOF",
    [
        Part("plant", PLANT6),
        Part("model", PLANT6),
        Part("gains", GAINS6),
        Part("command", COMMAND),
    ],
)
_PL0 = LAYOUT.static["plant"]
_MD0 = LAYOUT.static["model"]
_G0 = LAYOUT.static["gains"]
_G = GAINS6.index
_CM = LAYOUT.index("command")
_P6 = PLANT6.index
_PLANT = PLANT6.at(_PL0)

#: Augmented state: the 12 plant states, the pitch and heading command filters, the depth
#: integral xi_z [m s].
STATES = model.STATE_NAMES + ("theta_c", "theta_c_dot", "psi_c", "psi_c_dot", "xi_z")
_I = 12  # first autopilot state

SIGNALS = (
    "T",
    "delta_r",
    "delta_s",
    "T_cmd",
    "delta_r_cmd",
    "delta_s_cmd",
    "z_d",
    "e_z",
    "xi_z",
    "alpha_e",
    "gamma",
    "gamma_d",
    "R",
    "theta_d",
    "theta_c",
    "z2",
    "z3",
    "psi_d",
    "psi_c",
    "z4",
    "z5",
    "q_d",
    "r_d",
    "c_phi",
    "u_e",
    "U",
)
_S = slots("autopilot 6-DOF", SIGNALS)

#: What :func:`autopilot6_law` returns.
Autopilot6Out = namedtuple(
    "Autopilot6Out",
    (
        "T",
        "dr",
        "ds",
        "T_cmd",
        "dr_cmd",
        "ds_cmd",
        "z_d",
        "e_z",
        "alpha_e",
        "gamma",
        "gamma_d",
        "R",
        "theta_d",
        "z2",
        "z3",
        "psi_d",
        "z4",
        "z5",
        "q_d",
        "r_d",
        "c_phi",
        "u_e",
    ),
)


@dataclass(frozen=True)
class Autopilot6Spec:
    """What a 6-DOF autopilot loop was built from.

    Parameters
    ----------
    params : SixDofParams
        The vehicle the simulation integrates.
    model_params : SixDofParams
        The vehicle the autopilot believes it flies.
    gains : AutopilotGains6
        The settings.
    command : Command6
        What it is asked to hold.
    current : Current
        A constant current (kinematic).
    """

    params: SixDofParams
    model_params: SixDofParams
    gains: AutopilotGains6
    command: Command6
    current: Current


# --------------------------------------------------------------------------------------------
# Compiled
# --------------------------------------------------------------------------------------------


@jit()
def fin_model(x, T, p, md, u_min):
    """The accelerations of the model at ``p[md:]`` (a :data:`PLANT6` block) as affine functions
    of the fins: nu_dot = a + b_r delta_r + b_s delta_s (+ the fins' quadratic drag, returned
    separately).

    Parameters
    ----------
    x : numpy.ndarray
        The state (12 plant states first).
    T : float
        Applied thrust [N].
    p : numpy.ndarray
        The parameter vector.
    md : int
        Offset of the model's :data:`PLANT6` block.
    u_min : float
        Speed guard [m/s]: the fin columns use max(u, u_min)^2.

    Returns
    -------
    tuple
        (a_q, a_r, br_q, br_r, bs_q, bs_r, cr_q, cr_r, cs_q, cs_r): pitch and yaw rows of a, of
        the rudder and stern columns, and of the quadratic columns (coefficients of delta_r^2
        and delta_s^2).
    """
    k = coefficients6_kernel(p, md + _P6.coefficients)
    u, w, q = x[6], x[8], x[10]
    F = model.forces_kernel(x[3], x[4], u, x[7], w, x[9], q, x[11], T, 0.0, 0.0, k)
    mi = md + _P6.Minv
    ug = max(u, u_min)
    uu = ug * ug
    # the fins' force columns (module docstring of auvlib.sixdof.model, control_forces)
    Fr1, Fr5 = k.Y_uudr * uu, k.N_uudr * uu
    Fs0, Fs2, Fs4 = (k.X_wds * w + k.X_qds * q) * u, k.Z_uuds * uu, k.M_uuds * uu
    out = np.empty(10)
    for j, row in enumerate((4, 5)):
        a = 0.0
        for c in range(6):
            a += p[mi + 6 * row + c] * F[c]
        m0 = p[mi + 6 * row]
        out[j] = a
        out[2 + j] = p[mi + 6 * row + 1] * Fr1 + p[mi + 6 * row + 5] * Fr5
        out[4 + j] = m0 * Fs0 + p[mi + 6 * row + 2] * Fs2 + p[mi + 6 * row + 4] * Fs4
        out[6 + j] = m0 * k.X_drdr * u * u
        out[8 + j] = m0 * k.X_dsds * u * u
    return (
        out[0],
        out[1],
        out[2],
        out[3],
        out[4],
        out[5],
        out[6],
        out[7],
        out[8],
        out[9],
    )


@jit()
def depth_guidance(x, z_d, z_rate, e_i, Delta, gamma_max, theta_max, u_min):
    """Step 1 (module docstring): the flight path and the pitch command.

    Parameters
    ----------
    x : numpy.ndarray
        The state (12 plant states first).
    z_d, z_rate : float
        Commanded depth [m] and its rate [m/s].
    e_i : float
        The integral term k_I xi_z [m].
    Delta : float
        Guidance length [m].
    gamma_max, theta_max : float
        Largest flight-path angle and pitch command [rad].
    u_min : float
        Speed guard [m/s] (R is floored there where it divides).

    Returns
    -------
    tuple
        (e_z [m], R [m/s], alpha_e, gamma, gamma_d, theta_d [rad]).
    """
    phi, theta, u, v, w = x[3], x[4], x[6], x[7], x[8]
    b = v * math.sin(phi) + w * math.cos(phi)
    R = math.sqrt(u * u + b * b)
    alpha_e = math.atan2(b, u)
    e_z = x[2] - z_d
    Rg = max(R, u_min)
    smax = math.sin(gamma_max)
    s = smax * math.tanh((e_z + e_i) / Delta) - z_rate / Rg
    s = min(max(s, -smax), smax)
    gamma_d = math.asin(s)
    theta_d = min(max(alpha_e + gamma_d, -theta_max), theta_max)
    return e_z, R, alpha_e, theta - alpha_e, gamma_d, theta_d


@jit()
def pitch_request(x, thc, thcd, thcdd, k_theta, k_q, c_min):
    """Steps 2-3: the request z3_dot = -k_q z3 - cos(phi) z2 written as
    q_dot - tan(phi) r_dot = c3.

    Parameters
    ----------
    x : numpy.ndarray
        The state (12 plant states first).
    thc, thcd, thcdd : float
        The filtered pitch command, its rate and acceleration [rad, rad/s, rad/s^2].
    k_theta, k_q : float
        Gains [1/s].
    c_min : float
        Guard on cos(phi).

    Returns
    -------
    tuple
        (c3, z2, z3, q_d, c_phi_guarded).
    """
    phi, theta, q, r, pr = x[3], x[4], x[10], x[11], x[9]
    cph, sph = math.cos(phi), math.sin(phi)
    cg = max(cph, c_min)
    phi_dot = pr + (q * sph + r * cph) * math.tan(theta)
    theta_dot = q * cph - r * sph
    z2 = theta - thc
    n3 = thcd - k_theta * z2 + r * sph
    q_d = n3 / cg
    z3 = q - q_d
    z2_dot = theta_dot - thcd
    c3 = (
        -k_q * z3
        - cph * z2
        + (thcdd - k_theta * z2_dot + r * cph * phi_dot) / cg
        + n3 * sph * phi_dot / (cg * cg)
    )
    return c3, z2, z3, q_d, cg


@jit()
def heading_request(x, psc, pscd, pscdd, k_psi, k_r, c_min):
    """Steps 4-5: the request z5_dot = -k_r z5 - (cos(phi) / cos(theta)) z4 written as
    r_dot + tan(phi) q_dot = c5.

    Parameters
    ----------
    x : numpy.ndarray
        The state (12 plant states first).
    psc, pscd, pscdd : float
        The filtered heading command (unwrapped), its rate and acceleration.
    k_psi, k_r : float
        Gains [1/s].
    c_min : float
        Guard on cos(phi).

    Returns
    -------
    tuple
        (c5, z4, z5, r_d).
    """
    phi, theta, q, r, pr = x[3], x[4], x[10], x[11], x[9]
    cph, sph = math.cos(phi), math.sin(phi)
    cth, sth = math.cos(theta), math.sin(theta)
    cg = max(cph, c_min)
    phi_dot = pr + (q * sph + r * cph) * sth / cth
    theta_dot = q * cph - r * sph
    psi_dot = (q * sph + r * cph) / cth
    z4 = wrap_kernel(x[5] - psc)
    m5 = cth * (pscd - k_psi * z4) - q * sph
    r_d = m5 / cg
    z5 = r - r_d
    z4_dot = psi_dot - pscd
    c5 = (
        -k_r * z5
        - (cph / cth) * z4
        + (-sth * theta_dot * (pscd - k_psi * z4) + cth * (pscdd - k_psi * z4_dot)) / cg
        - q * cph * phi_dot / cg
        + m5 * sph * phi_dot / (cg * cg)
    )
    return c5, z4, z5, r_d


@jit()
def _filter(target, xcd, omega, zeta, rate_ff, rate_max):
    """Second-order command filter (target = command - output): its output's acceleration."""
    rate = rate_ff + omega / (2.0 * zeta) * target
    rate = min(max(rate, -rate_max), rate_max)
    return 2.0 * zeta * omega * (rate - xcd)


@jit()
def pitch_loop(t, x, thc, thcd, xi, z_d, z_rate, p, g0):
    """Step 1, its integral and the pitch command filter, for a :data:`GAINS6` block at
    ``p[g0:]``.

    Parameters
    ----------
    t : float
        Time [s] (unused; the command's time dependence is in z_d and z_rate).
    x : numpy.ndarray
        The state (12 plant states first).
    thc, thcd : float
        The pitch filter's states theta_c [rad], theta_c_dot [rad/s].
    xi : float
        The depth integral xi_z [m s].
    z_d, z_rate : float
        Commanded depth [m] and its rate [m/s].
    p : numpy.ndarray
        The parameter vector.
    g0 : int
        Offset of the :data:`GAINS6` block.

    Returns
    -------
    tuple
        (theta_c_ddot, xi_z_dot, e_z, R, alpha_e, gamma, gamma_d, theta_d).
    """
    k_I = p[g0 + _G.k_I]
    Delta = p[g0 + _G.Delta]
    e_i = k_I * xi
    e_z, R, alpha_e, gamma, gamma_d, theta_d = depth_guidance(
        x, z_d, z_rate, e_i, Delta, p[g0 + _G.gamma_max], p[g0 + _G.theta_max],
        p[g0 + _G.u_min],
    )  # fmt: skip
    # integrate the depth error only near the commanded depth and not beyond
    # abs(k_I xi) = Delta: a long descent must not wind the integral up
    xi_dot = e_z if abs(e_z) < Delta else 0.0
    if (e_i >= Delta and xi_dot > 0.0) or (e_i <= -Delta and xi_dot < 0.0):
        xi_dot = 0.0
    thcdd = _filter(
        theta_d - thc, thcd, p[g0 + _G.omega_theta], p[g0 + _G.zeta_theta], 0.0,
        p[g0 + _G.q_max],
    )  # fmt: skip
    return thcdd, xi_dot, e_z, R, alpha_e, gamma, gamma_d, theta_d


@jit()
def stern_for_request(c3, tp, dr, a_q, a_r, br_q, br_r, bs_q, bs_r, cr_q, cr_r, cs_q, cs_r):
    """The stern-plane angle that meets the pitch request q_dot - tp r_dot = c3 when the rudder
    is given (chapter 3's laws steer, this autopilot only dives).

    Parameters
    ----------
    c3 : float
        The request of :func:`pitch_request` [rad/s^2].
    tp : float
        tan(phi) with the guarded cosine.
    dr : float
        The applied rudder [rad].
    a_q, a_r, br_q, br_r, bs_q, bs_r, cr_q, cr_r, cs_q, cs_r : float
        The rows of :func:`fin_model`.

    Returns
    -------
    float
        delta_s [rad], before saturation.
    """
    base = (a_q + br_q * dr + cr_q * dr * dr) - tp * (a_r + br_r * dr + cr_r * dr * dr)
    B = bs_q - tp * bs_r
    C = cs_q - tp * cs_r
    ds = 0.0
    if B != 0.0:
        for _ in range(2):  # fixed point on the quadratic drag term (exact when it is zero)
            ds = (c3 - base - C * ds * ds) / B
    return ds


@jit()
def autopilot6_law(t, x, p, out):
    """Speed, depth and heading autopilots (module docstring). Writes the derivatives of the
    filter and integral states into out[12:17] and returns an :data:`Autopilot6Out`.

    Parameters
    ----------
    t : float
        Time [s].
    x : numpy.ndarray
        The augmented state (:data:`STATES`).
    p : numpy.ndarray
        The parameter vector (:data:`LAYOUT`).
    out : numpy.ndarray
        Scratch; out[12:17] is written.

    Returns
    -------
    Autopilot6Out
    """
    g0 = _G0
    u_min = p[g0 + _G.u_min]
    c_min = p[g0 + _G.c_phi_min]
    thc, thcd, psc, pscd, xi = x[_I], x[_I + 1], x[_I + 2], x[_I + 3], x[_I + 4]
    # ---- speed
    mi = _MD0 + _P6.Minv
    u_d = p[_CM.u_d]
    u_e = x[6] - u_d
    if p[_CM.speed_mode] == 0.0:
        T_cmd = p[_CM.T0]
    else:
        k = coefficients6_kernel(p, _MD0 + _P6.coefficients)
        F = model.forces_kernel(x[3], x[4], x[6], x[7], x[8], x[9], x[10], x[11], 0.0, 0.0, 0.0, k)
        a_u = p[g0 + _G.a_u]
        T_cmd = -F[0] + (-a_u * math.tanh(p[g0 + _G.K_u] * u_e / a_u)) / p[mi]
    T = min(max(T_cmd, p[_PLANT.thrust_min]), p[_PLANT.thrust_max])
    # ---- depth guidance and the pitch command filter
    z_d = p[_CM.z_d0] + p[_CM.z_rate] * t
    thcdd, xi_dot, e_z, R, alpha_e, gamma, gamma_d, theta_d = pitch_loop(
        t, x, thc, thcd, xi, z_d, p[_CM.z_rate], p, g0
    )
    # ---- heading command filter (the commanded turn rate as feed-forward)
    psi_d = p[_CM.psi_d0] + p[_CM.psi_rate] * t
    pscdd = _filter(
        wrap_kernel(psi_d - psc), pscd, p[g0 + _G.omega_psi], p[g0 + _G.zeta_psi],
        p[_CM.psi_rate], p[g0 + _G.r_max],
    )  # fmt: skip
    out[_I] = thcd
    out[_I + 1] = thcdd
    out[_I + 2] = pscd
    out[_I + 3] = pscdd
    out[_I + 4] = xi_dot
    # ---- the requests and the fins
    c3, z2, z3, q_d, cg = pitch_request(
        x, thc, thcd, thcdd, p[g0 + _G.k_theta], p[g0 + _G.k_q], c_min
    )
    c5, z4, z5, r_d = heading_request(x, psc, pscd, pscdd, p[g0 + _G.k_psi], p[g0 + _G.k_r], c_min)
    tp = math.sin(x[3]) / cg
    qdd = (c3 + tp * c5) / (1.0 + tp * tp)
    rdd = (c5 - tp * c3) / (1.0 + tp * tp)
    a_q, a_r, br_q, br_r, bs_q, bs_r, cr_q, cr_r, cs_q, cs_r = fin_model(x, T, p, _MD0, u_min)
    det = br_q * bs_r - bs_q * br_r
    dr, ds = 0.0, 0.0
    for _ in range(2):  # fixed point on the fins' quadratic drag (exact when it is zero)
        e_q = qdd - a_q - cr_q * dr * dr - cs_q * ds * ds
        e_r = rdd - a_r - cr_r * dr * dr - cs_r * ds * ds
        if abs(det) > 1e-12 * (abs(br_q * bs_r) + abs(bs_q * br_r) + 1e-300):
            dr = (bs_r * e_q - bs_q * e_r) / det
            ds = (br_q * e_r - br_r * e_q) / det
        else:
            dr = e_r / br_r if br_r != 0.0 else 0.0
            ds = e_q / bs_q if bs_q != 0.0 else 0.0
    dr_cmd, ds_cmd = dr, ds
    _, dr, ds = model.saturate(T, dr_cmd, ds_cmd, p, _PL0)
    return Autopilot6Out(
        T,
        dr,
        ds,
        T_cmd,
        dr_cmd,
        ds_cmd,
        z_d,
        e_z,
        alpha_e,
        gamma,
        gamma_d,
        R,
        theta_d,
        z2,
        z3,
        psi_d,
        z4,
        z5,
        q_d,
        r_d,
        cg,
        u_e,
    )


@jit()
def rhs(t, x, p, dx):
    """The compiled right-hand side of the 6-DOF autopilot loop.

    Parameters
    ----------
    t : float
        Time [s].
    x : numpy.ndarray
        The augmented state (:data:`STATES`).
    p : numpy.ndarray
        The parameter vector (:data:`LAYOUT`).
    dx : numpy.ndarray
        Output: d/dt of the state.
    """
    a = autopilot6_law(t, x, p, dx)
    model.plant_rhs(x, a.T, a.dr, a.ds, p, _PL0, dx)


@jit()
def signals(t, x, p, out):
    """The compiled :data:`SIGNALS` of the 6-DOF autopilot loop.

    Parameters
    ----------
    t : float
        Time [s].
    x : numpy.ndarray
        The augmented state (:data:`STATES`).
    p : numpy.ndarray
        The parameter vector (:data:`LAYOUT`).
    out : numpy.ndarray
        Output: the signals, in the order of :data:`SIGNALS`.
    """
    a = autopilot6_law(t, x, p, out)
    out[_S.T] = a.T
    out[_S.delta_r] = a.dr
    out[_S.delta_s] = a.ds
    out[_S.T_cmd] = a.T_cmd
    out[_S.delta_r_cmd] = a.dr_cmd
    out[_S.delta_s_cmd] = a.ds_cmd
    out[_S.z_d] = a.z_d
    out[_S.e_z] = a.e_z
    out[_S.xi_z] = x[_I + 4]
    out[_S.alpha_e] = a.alpha_e
    out[_S.gamma] = a.gamma
    out[_S.gamma_d] = a.gamma_d
    out[_S.R] = a.R
    out[_S.theta_d] = a.theta_d
    out[_S.theta_c] = x[_I]
    out[_S.z2] = a.z2
    out[_S.z3] = a.z3
    out[_S.psi_d] = a.psi_d
    out[_S.psi_c] = x[_I + 2]
    out[_S.z4] = a.z4
    out[_S.z5] = a.z5
    out[_S.q_d] = a.q_d
    out[_S.r_d] = a.r_d
    out[_S.c_phi] = a.c_phi
    out[_S.u_e] = a.u_e
    out[_S.U] = math.sqrt(x[6] * x[6] + x[7] * x[7] + x[8] * x[8])


assert len(SIGNALS) >= len(STATES)  # the signals' out doubles as derivative scratch


# --------------------------------------------------------------------------------------------
# Builder
# --------------------------------------------------------------------------------------------


def autopilot6(
    params: SixDofParams,
    command: Command6 | None = None,
    gains: AutopilotGains6 | None = None,
    model_params: SixDofParams | None = None,
    current: Current | None = None,
) -> ClosedLoop:
    """The 6-DOF vehicle under its depth, heading and speed autopilots.

    Parameters
    ----------
    params : SixDofParams
        The vehicle the simulation integrates.
    command : Command6 or None
        Depth, heading and speed to hold (default :class:`Command6`).
    gains : AutopilotGains6 or None
        Settings (default :meth:`AutopilotGains6.for_vehicle`).
    model_params : SixDofParams or None
        The vehicle the autopilot believes it flies (default ``params``).
    current : Current or None
        A constant current (default none).

    Returns
    -------
    ClosedLoop
        States :data:`STATES`, signals :data:`SIGNALS`.
    """
    for name, value, kind in (
        ("params", params, SixDofParams),
        ("model_params", params if model_params is None else model_params, SixDofParams),
        ("command", command, (Command6, type(None))),
        ("gains", gains, (AutopilotGains6, type(None))),
        ("current", current, (Current, type(None))),
    ):
        if not isinstance(value, kind):
            raise TypeError(f"{name} must be a {kind}, got {type(value).__name__}")
    command = Command6() if command is None else command
    gains = AutopilotGains6.for_vehicle(params) if gains is None else gains
    model_params = params if model_params is None else model_params
    current = Current() if current is None else current
    p = LAYOUT.pack(
        plant=model.plant_parameters(params, (), current),
        model=model.plant_parameters(model_params),
        gains=gains,
        command={
            "z_d0": command.depth,
            "z_rate": command.depth_rate,
            "psi_d0": command.heading,
            "psi_rate": command.heading_rate,
            "u_d": command.speed,
            "T0": command.thrust,
            "speed_mode": 0.0 if command.speed_mode == "thrust" else 1.0,
        },
    )
    bounds = np.concatenate([model.BOUNDS, [10.0, 10.0, 1e5, 10.0, 1e7]])
    return ClosedLoop(
        name=f"6-DOF autopilots ({params.name})",
        state_names=STATES,
        rhs=rhs,
        params=p,
        bounds=bounds,
        signal_names=SIGNALS,
        signals=signals,
        spec=Autopilot6Spec(params, model_params, gains, command, current),
        layout=LAYOUT,
    )


def initial_state(loop: ClosedLoop, plant_state) -> np.ndarray:
    """The augmented initial state: the plant state and the filters at rest on it
    (theta_c = theta, psi_c = psi, rates 0), the depth integral at 0.

    Parameters
    ----------
    loop : ClosedLoop
        A loop built by :func:`autopilot6`.
    plant_state : array_like
        (12,) or (N, 12) plant states.

    Returns
    -------
    numpy.ndarray
        (17,) or (N, 17).
    """
    if not isinstance(getattr(loop, "spec", None), Autopilot6Spec):
        raise ValueError("loop must be built by auvlib.control.autopilot6.autopilot6")
    X = validate.array("plant_state", plant_state)
    single = X.ndim == 1
    X = np.atleast_2d(X)
    if X.shape[1] != 12:
        raise ValueError(f"plant_state must have shape (12,) or (N, 12), got {X.shape}")
    out = np.zeros((X.shape[0], len(STATES)))
    out[:, :12] = X
    out[:, _I] = X[:, 4]
    out[:, _I + 2] = X[:, 5]
    return out[0] if single else out


def equilibrium_poles(loop: ClosedLoop, state, t: float = 0.0, h: float = 1e-6) -> np.ndarray:
    """Eigenvalues of the closed loop linearised about a state (an equilibrium: hold a depth,
    a heading and a speed), by central differences of the compiled vector field.

    The positions x, y are left out (nothing depends on them, so they only add zeros); the
    other 15 states give the local stability of the whole loop: the inner loops, the filters,
    the integral and the motions no actuator controls (heave, sway, roll).

    Parameters
    ----------
    loop : ClosedLoop
        A loop built by :func:`autopilot6` (with a constant command).
    state : array_like
        The augmented state (:data:`STATES`), e.g. the end of a long run.
    t : float
        Time [s] (the command must not depend on it for an equilibrium).
    h : float
        Difference step [state units].

    Returns
    -------
    numpy.ndarray
        The 15 eigenvalues [1/s], sorted by real part.
    """
    from ..lyapunov import loop_field

    if not isinstance(getattr(loop, "spec", None), Autopilot6Spec):
        raise ValueError("loop must be built by auvlib.control.autopilot6.autopilot6")
    x0 = validate.array("state", state, (len(STATES),))
    f = loop_field(loop)
    keep = [i for i in range(len(STATES)) if STATES[i] not in ("x", "y")]
    E = np.eye(len(STATES))[keep] * h
    Jac = (f(t, x0 + E) - f(t, x0 - E)).T / (2.0 * h)
    lam = np.linalg.eigvals(Jac[np.ix_(keep, range(len(keep)))])
    return lam[np.argsort(lam.real)]


#: Fraction of a run that counts as its steady state (:func:`depth_summary`).
STEADY_FRACTION = 0.1
#: Depth band [m] of the settling time (:func:`depth_summary`).
HOLD_TOLERANCE_M = 0.1


def depth_summary(res, depth: float, stern_max: float) -> dict:
    """The depth figures of an autopilot run.

    Parameters
    ----------
    res : auvlib.sim.SimResult
        A single run with the state z and the signals e_z and delta_s (:func:`autopilot6`).
    depth : float
        The commanded depth [m].
    stern_max : float
        The stern-plane limit [rad].

    Returns
    -------
    dict
        steady_window_s (the last :data:`STEADY_FRACTION` of the run), steady_max_abs_error_m,
        steady_mean_error_m, overshoot_m (beyond the command, in the direction of travel),
        settling_time_s (after which abs(e_z) < :data:`HOLD_TOLERANCE_M`; None if never),
        stern_max_abs_rad, stern_limit_rad, stern_within_limit.
    """
    if res.batch:
        raise ValueError("res must be a single run; use res.run(i) for run i of a batch")
    t, e = res.t, res["e_z"]
    n = max(1, int(math.ceil(STEADY_FRACTION * t.size)))
    start = float(res["z"][0])
    sign = 1.0 if depth >= start else -1.0
    over = max(0.0, float(np.max(sign * (res["z"] - depth))))
    outside = np.flatnonzero(np.abs(e) >= HOLD_TOLERANCE_M)
    if outside.size == 0:
        settle = float(t[0])
    elif outside[-1] == t.size - 1:
        settle = None
    else:
        settle = float(t[outside[-1] + 1])
    ds = float(np.max(np.abs(res["delta_s"])))
    return {
        "steady_window_s": [float(t[-n]), float(t[-1])],
        "steady_max_abs_error_m": float(np.max(np.abs(e[-n:]))),
        "steady_mean_error_m": float(np.mean(e[-n:])),
        "overshoot_m": over,
        "settling_time_s": settle,
        "stern_max_abs_rad": ds,
        "stern_limit_rad": float(stern_max),
        "stern_within_limit": bool(ds <= stern_max),
    }
