"""The corrected path-following law: sec. 3.6's design with the confirmed errata fixed, made
saturation-aware (command-filtered backstepping). The law of the workbench.

1. Virtual target s_dot = U cos psi_e* + K_s x_e (Lapierre-Soetanto): dV1/dt =
   -K_s x_e^2 + U y_e sin psi_e* exactly (the printed (3.15)/(3.16) with alpha leave a cross
   term, errata 9). Approach angle (3.17) without the ramp by default.
2. Surge closed first: T = (m - X_udot)(-a_u tanh(K_u u_e/a_u)) - X_uu u abs(u) -
   (m + X_vr) v r, so dV3/dt = -u_e a_u tanh(K_u u_e / a_u) while T is inside its limits, and
   u_dot does not depend on r. The coefficient of r in psi_bar_dot is then
   beta_u = 1 - (u^2/U^2)(m - Y_ur)/(m - Y_vdot) >= 0.46
   (:func:`auvlib.serret_frenet.beta_surge_closed`), not the thesis's beta, which crosses zero at
   39.8 deg sideslip (errata 3).
3. Velocity angle: psi_bar_dot = beta_u r + phi_1 exactly, phi_1 from (3.2)-(3.3) with the
   applied T and delta_r (the rudder's sway force kept, which the baseline drops). Desired yaw
   rate r0 = (-K_psi psi_bar - gamma U y_e (sin psi_e* - sin alpha)/psi_bar - phi_1)/beta_u.
4. r0 passes a second-order command filter with magnitude bound kappa_r u and rate bound
   rate_frac |N_uudr| u^2 delta_max / (I_z - N_rdot): its states give r_c and r_c_dot exactly,
   the alpha_r_dot that (3.39) does not deliver (errata 10).
5. Rudder: delta_r0 = (-K_r z2 - f_r(u, v, r) + r_c_dot - beta_u z1_bar) / (N_uudr u^2 /
   (I_z - N_rdot)), z2 = r - r_c, applied as clip(delta_r0, +-delta_max): |delta_r| <=
   delta_max by construction. u is floored at u_min here.
6. Compensation (command-filtered backstepping, Farrell et al. 2009):
   xi_1_dot = -K_psi xi_1 + beta_u (r_c - r0) + beta_u xi_2,
   xi_2_dot = -K_r xi_2 + b (delta_r - delta_r0), so with z1_bar = psi_bar - xi_1 and
   z2_bar = z2 - xi_2, V4 = (z1_bar^2 + z2_bar^2)/2 has dV4/dt = -K_psi z1_bar^2 - K_r z2_bar^2
   (gamma = 0) whether or not the filter or the rudder saturate.
7. Gains by the corrected (3.40): dK_i/dt = -sigma_i (K_i - K_i0) + alpha_i e_i^2 (1 -
   K_i/(K_max K_i0)), e = (psi_bar, u_e, z2, x_e) (errata 8: K_psi not K_ue, x_e not s, leak
   toward the nominal gain so it never reaches 0).

The law computes with the coefficients of the layout's ``model`` part (what it believes), the
plant with its ``plant`` part. Law states: r_c, r_c_dot (the command filter), xi_1, xi_2 (the
compensation), delta_r_f (the low-passed rudder). The builder is
:func:`auvlib.control.path_following.corrected`; chapter 4's formation loop flies its leader on
:func:`rhs` and :func:`signals`.
"""

from __future__ import annotations

import math
from collections import namedtuple
from dataclasses import dataclass

from .. import models, validate
from .._jit import jit
from ..layout import Block, Field, slots
from ..models import PLANT
from ..params import coefficients_kernel
from ..serret_frenet import beta_coefficient_kernel
from .guidance import (
    COMMON_SIGNALS,
    COMMON_STATES,
    I_LAW,
    IKPSI,
    IKR,
    IKS,
    IKU,
    IS,
    LAW0,
    MODEL0,
    PL0,
    G,
    common_out,
    cross_factor,
    guidance,
    layout_for,
)
from .printed_law import check_rates

__all__ = [
    "CorrectedGains",
    "BLOCK",
    "LAYOUT",
    "STATES",
    "SIGNALS",
    "CorrectedOut",
    "adapt_corrected",
    "corrected_law",
    "rhs",
    "signals",
    "rhs_signals",
    "KERNEL",
]


@dataclass(frozen=True)
class CorrectedGains:
    """Recommended settings of the corrected law; they pass every acceptance scenario.

    Parameters
    ----------
    u_d : desired surge speed [m/s], > 0
    theta_a : largest approach angle [rad], in (0, pi/2]
    k_delta : approach-angle steepness [1/m], > 0 (gentle: the rudder is weak)
    tau : ramp of (3.17) [s], >= 0; 0 (default) removes it: the ramp only delays the approach
        and puts alpha_dot(0) != 0 into the start-up command (errata, simulation finding 3)
    K_s0 : virtual-target gain k_s of (3.15) [1/s], > 0
    K_psi0 : velocity-angle gain [1/s], > 0
    K_u0 : surge-speed gain [1/s], > 0
    K_r0 : yaw-rate gain [1/s], > 0
    sigma, alpha_gain : (3.40) rates, Table 3.3, order (K_psi, K_u, K_r, K_s), >= 0; the
        corrected (3.40) leaks each gain toward its nominal value, not toward 0 (errata 8)
    adapt : gains evolve by the corrected (3.40)
    K_max : adapted gains stay below K_max times their nominal value, > 1
    gamma : weight of the Lapierre-Soetanto cross-term cancellation (errata 9) [1/(m s)],
        >= 0; V = V1 + V4/gamma. Default 0: the cascade argument suffices
        (:mod:`auvlib.derivations.proof_closure` states it and checks its conditions)
    omega_n, zeta : command filter of the desired yaw rate [rad/s], [-], > 0
    kappa_r : the filtered desired yaw rate is bounded by kappa_r delta_max max(u, u_min)
        [1/(m rad)], > 0: the steady yaw rate the rudder can hold scales with its limit
        delta_max (default 0.2: 0.08 rad/m at the default 0.4 rad, a 12.5 m turn at 1 m/s;
        a fixed bound failed for limits of 0.25-0.3 rad, where the turn it asks for cannot be
        held). Measured: these defaults pass all 12 acceptance scenarios for rudder limits of
        0.3-1.0 rad; at 0.25 rad the R = 20 m circles keep a 0.6 m offset and at 0.2 rad they
        are not reached (their steady turn alone needs about 0.16 rad)
    rate_frac : its rate by rate_frac |N_uudr| u^2 delta_max / (I_z - N_rdot), in (0, 1]
    a_u : bound on the commanded surge acceleration [m/s^2], > 0 (keeps T inside its limits)
    u_min : speed guard [m/s], > 0
    T_delta : time constant of the rudder low-pass used in the yaw-rate command [s], > 0
    """

    u_d: float = 1.0
    theta_a: float = 0.7
    k_delta: float = 0.1
    tau: float = 0.0
    K_s0: float = 0.2
    K_psi0: float = 0.15
    K_u0: float = 0.1
    K_r0: float = 0.5
    sigma: tuple = (0.01, 0.04, 0.01, 0.04)
    alpha_gain: tuple = (0.02, 0.08, 0.08, 0.4)
    adapt: bool = True
    K_max: float = 1.5
    gamma: float = 0.0
    omega_n: float = 2.0
    zeta: float = 0.9
    kappa_r: float = 0.2
    rate_frac: float = 0.5
    a_u: float = 0.04
    u_min: float = 0.1
    T_delta: float = 5.0

    def __post_init__(self):
        units = {
            "u_d": "m/s",
            "k_delta": "1/m",
            "K_s0": "1/s",
            "K_psi0": "1/s",
            "K_u0": "1/s",
            "K_r0": "1/s",
            "omega_n": "rad/s",
            "zeta": "",
            "kappa_r": "1/(m rad)",
            "a_u": "m/s^2",
            "u_min": "m/s",
            "T_delta": "s",
        }
        for n, unit in units.items():
            object.__setattr__(self, n, validate.positive(n, getattr(self, n), unit))
        object.__setattr__(self, "tau", validate.nonnegative("tau", self.tau, "s"))
        object.__setattr__(self, "gamma", validate.nonnegative("gamma", self.gamma, "1/(m s)"))
        object.__setattr__(
            self,
            "theta_a",
            validate.real("theta_a", self.theta_a, 0.0, math.pi / 2, lo_open=True, unit="rad"),
        )
        object.__setattr__(
            self, "rate_frac", validate.real("rate_frac", self.rate_frac, 0.0, 1.0, lo_open=True)
        )
        object.__setattr__(
            self, "K_max", validate.real("K_max", self.K_max, 1.0, math.inf, lo_open=True)
        )
        object.__setattr__(self, "adapt", validate.flag("adapt", self.adapt))
        check_rates(self)


#: The corrected law's own block (the guidance and nominal gains are in the common block).
BLOCK = Block(
    "corrected law",
    [
        Field("sigma", 4, "leakage rates of (3.40) [1/s] (order K_psi, K_u, K_r, K_s)"),
        Field("alpha_gain", 4, "adaptation rates of (3.40)"),
        Field("adapt", doc="1.0: gains adapt; 0.0: fixed at their nominal values"),
        Field("K_max", doc="cap on adapted gains, as a multiple of the nominal gain"),
        Field("gamma", doc="Lapierre-Soetanto cross-term weight [1/(m s)]"),
        Field("omega_n", doc="command filter natural frequency per unit speed [rad/m]"),
        Field("zeta", doc="command filter damping"),
        Field("kappa_r", doc="bound on the desired yaw rate per unit speed and rudder limit"),
        Field("rate_frac", doc="bound on its rate, as a fraction of the rudder's yaw acceleration"),
        Field("a_u", doc="bound on the commanded surge acceleration [m/s^2]"),
        Field("u_min", doc="speed guard [m/s]: U and u are floored here where they divide"),
        Field("T_delta", doc="time constant of the rudder low-pass [s]"),
    ],
)
LAYOUT = layout_for("corrected", BLOCK)
_L = BLOCK.at(LAW0)
_PLANT = PLANT.at(PL0)

STATES = COMMON_STATES + ("r_c", "r_c_dot", "xi_1", "xi_2", "delta_r_f")
SIGNALS = COMMON_SIGNALS + (
    "r_c",
    "r_c_dot",
    "xi_1",
    "xi_2",
    "beta_u",
    "z1_bar",
    "z2_bar",
    "cross",
    "r_0",
    "delta_r_f",
)
_S = slots("corrected", SIGNALS)

#: What :func:`corrected_law` returns (r_e is z2 = r - r_c, alpha_r is r_c).
CorrectedOut = namedtuple(
    "CorrectedOut",
    (
        "T_cmd",
        "delta_r_cmd",
        "x_e",
        "y_e",
        "psi_e",
        "psi_e_star",
        "alpha",
        "psi_bar",
        "u_e",
        "r_e",
        "alpha_r",
        "s_dot",
        "beta",
        "T",
        "delta_r",
        "beta_u",
        "z1_bar",
        "z2_bar",
        "cross",
        "r_0",
        "c_c",
        "alpha_dot",
    ),
)


@jit()
def adapt_corrected(p, e_psi, e_u, e_r, e_s, K_psi, K_u, K_r, K_s):
    """The corrected (3.40) (errata 8); returns (dK_s, dK_psi, dK_u, dK_r)/dt [1/s^2].

    Parameters
    ----------
    p : numpy.ndarray
        A parameter vector whose law block starts with the corrected law's fields (sigma,
        alpha_gain, adapt, K_max) at the common law offset.
    e_psi, e_u, e_r, e_s : float
        The errors that drive K_psi, K_u, K_r, K_s: psi_bar [rad], u_e [m/s], r_e [rad/s],
        x_e [m].
    K_psi, K_u, K_r, K_s : float
        The gains now [1/s].

    dK_i/dt = -sigma_i (K_i - K_i0) + alpha_i e_i^2 (1 - K_i / (K_max K_i0)): leakage toward the
    nominal gain K_i0 > 0 (not toward 0) and a cap at K_max K_i0, with e = (psi_bar, u_e, r_e,
    x_e) for (K_psi, K_u, K_r, K_s).
    """
    if p[_L.adapt] == 0.0:
        return 0.0, 0.0, 0.0, 0.0
    sg = p[_L.sigma : _L.sigma + 4]
    al = p[_L.alpha_gain : _L.alpha_gain + 4]
    cap = p[_L.K_max]
    d_psi = -sg[0] * (K_psi - p[G.K_psi0]) + al[0] * e_psi * e_psi * (
        1.0 - K_psi / (cap * p[G.K_psi0])
    )
    d_u = -sg[1] * (K_u - p[G.K_u0]) + al[1] * e_u * e_u * (1.0 - K_u / (cap * p[G.K_u0]))
    d_r = -sg[2] * (K_r - p[G.K_r0]) + al[2] * e_r * e_r * (1.0 - K_r / (cap * p[G.K_r0]))
    d_s = -sg[3] * (K_s - p[G.K_s0]) + al[3] * e_s * e_s * (1.0 - K_s / (cap * p[G.K_s0]))
    return d_s, d_psi, d_u, d_r


@jit()
def corrected_law(t, x, p, out):
    """Command-filtered backstepping on psi_bar and r, with the surge loop closed first
    (module docstring, steps 1-7).

    Writes the law-state derivatives into out[6:16]; returns a :data:`CorrectedOut`.

    Parameters
    ----------
    t : float
        Time [s].
    x : numpy.ndarray
        Augmented state, :data:`STATES` order (plant states in SI, s [m], gains [1/s], r_c
        [rad/s], r_c_dot [rad/s^2], xi_1 [rad], xi_2 [rad/s], delta_r_f [rad]).
    p : numpy.ndarray
        Parameter vector of :data:`LAYOUT`.
    out : numpy.ndarray
        Output: entries 6..15 receive d/dt of s, the four gains and the five law states (the
        closed loop's dx, or the signal vector used as scratch).
    """
    k = coefficients_kernel(p, MODEL0)
    m, Y_vv, X_uu, N_rr, N_vv = k.m, k.Y_vv, k.X_uu, k.N_rr, k.N_vv
    X_vr, Y_ur, N_ur, Y_uv, N_uv = k.X_vr, k.Y_ur, k.N_ur, k.Y_uv, k.N_uv
    Y_uudr, N_uudr = k.Y_uudr, k.N_uudr
    m_u, m_v, I_r = k.m_u, k.m_v, k.I_r
    u, v, r = x[3], x[4], x[5]
    K_s, K_psi, K_u, K_r = x[IKS], x[IKPSI], x[IKU], x[IKR]
    q1, q2, xi1, xi2, dr_f = x[I_LAW], x[I_LAW + 1], x[I_LAW + 2], x[I_LAW + 3], x[I_LAW + 4]
    u_min = p[_L.u_min]
    x_e, y_e, psi_e, pes, c_c, s_dot, alpha, alpha_dot, psi_bar, U = guidance(t, x, p, K_s, True)
    # --- surge: u_e_dot = -a_u tanh(K_u u_e / a_u), the X_vr v r coupling cancelled
    u_e = u - p[G.u_d]
    a_u = p[_L.a_u]
    T_cmd = m_u * (-a_u * math.tanh(K_u * u_e / a_u)) - X_uu * u * abs(u) - (m + X_vr) * v * r
    T = min(max(T_cmd, p[_PLANT.thrust_min]), p[_PLANT.thrust_max])
    u_dot = ((m + X_vr) * v * r + X_uu * u * abs(u) + T) / m_u
    # --- yaw rate: rudder from states only (no algebraic loop)
    ue = max(u, u_min)
    b = N_uudr * ue * ue / I_r
    f_r = (N_vv * v * abs(v) + N_rr * r * abs(r) + N_ur * u * r + N_uv * u * v) / I_r
    U2 = max(U * U, u_min * u_min)
    a_ur = (m - Y_ur) / m_v
    D = 1.0 - a_ur * u * u / U2  # beta_u: coefficient of r (surge loop closed)
    if D < 0.05:
        D = 0.05
    z1 = psi_bar
    z1b = z1 - xi1
    z2 = r - q1
    dr_cmd = (-K_r * z2 - f_r + q2 - D * z1b) / b
    dmax = p[_PLANT.rudder_max]
    dr = min(max(dr_cmd, -dmax), dmax)
    # --- desired yaw rate r0 from psi_bar_dot = D r + phi1(dr) (exact, with the applied T).
    # phi1 is evaluated with the low-passed rudder dr_f: inverting the rudder's direct sway
    # force instantly closes a fast loop dr -> r0 -> r_c_dot -> dr that limit-cycles; the
    # difference h (dr - dr_f) goes into the compensation xi_1 instead, so V4 stays exact.
    v_dot_no_r = (Y_uv * u * v + Y_vv * v * abs(v) + Y_uudr * u * u * dr_f) / m_v
    phi1 = (u * v_dot_no_r - v * u_dot) / U2 - c_c * s_dot - alpha_dot
    h_dr = u * Y_uudr * u * u / (m_v * U2)
    cross = p[_L.gamma] * U * y_e * cross_factor(psi_bar, alpha)
    r0 = (-K_psi * z1 - cross - phi1) / D
    # --- command filter: magnitude kappa_r u, rate rate_frac |b| dmax
    # The reachable steady yaw rate scales with the rudder's authority, hence with its limit;
    # beyond ~0.5 rad the linear rudder model overstates it, so the authority is capped there.
    d_auth = min(dmax, 0.5)
    M = p[_L.kappa_r] * d_auth * ue
    R = p[_L.rate_frac] * abs(b) * d_auth
    om = p[_L.omega_n] * ue  # bandwidth scales with speed, like the vehicle's yaw dynamics
    ze = p[_L.zeta]
    r0s = min(max(r0, -M), M)
    rate = om / (2.0 * ze) * (r0s - q1)
    rate = min(max(rate, -R), R)
    out[I_LAW] = q2
    out[I_LAW + 1] = 2.0 * ze * om * (rate - q2)
    # --- compensation (Farrell et al. 2009)
    out[I_LAW + 2] = -K_psi * xi1 + D * (q1 - r0) + D * xi2 + h_dr * (dr - dr_f)
    out[I_LAW + 3] = -K_r * xi2 + b * (dr - dr_cmd)
    out[I_LAW + 4] = (dr - dr_f) / p[_L.T_delta]
    # --- virtual target and gains (corrected (3.40), errata 8)
    out[IS] = s_dot
    d_s, d_psi, d_u, d_r = adapt_corrected(p, z1, u_e, z2, x_e, K_psi, K_u, K_r, K_s)
    out[IKS] = d_s
    out[IKPSI] = d_psi
    out[IKU] = d_u
    out[IKR] = d_r
    beta = beta_coefficient_kernel(u, v, k)
    return CorrectedOut(
        T_cmd,
        dr_cmd,
        x_e,
        y_e,
        psi_e,
        pes,
        alpha,
        psi_bar,
        u_e,
        z2,
        q1,
        s_dot,
        beta,
        T,
        dr,
        D,
        z1b,
        z2 - xi2,
        cross,
        r0,
        c_c,
        alpha_dot,
    )


@jit()
def rhs(t, x, p, dx):
    """The compiled right-hand side of the corrected law's closed loop.

    Parameters
    ----------
    t : float
        Time [s].
    x : numpy.ndarray
        Augmented state, :data:`STATES` order.
    p : numpy.ndarray
        Parameter vector of :data:`LAYOUT`.
    dx : numpy.ndarray
        Output: d/dt of every state (the plant's by (3.1)-(3.4) with the law's clipped
        commands).
    """
    r = corrected_law(t, x, p, dx)
    models.plant_rhs(x, r.T, r.delta_r, p, PL0, dx)


@jit()
def _write_signals(out, r, x):
    """Write every :data:`SIGNALS` entry from the law's returned tuple and the state."""
    common_out(out, r.T, r.delta_r, r, x)
    out[_S.r_c] = x[I_LAW]
    out[_S.r_c_dot] = x[I_LAW + 1]
    out[_S.xi_1] = x[I_LAW + 2]
    out[_S.xi_2] = x[I_LAW + 3]
    out[_S.beta_u] = r.beta_u
    out[_S.z1_bar] = r.z1_bar
    out[_S.z2_bar] = r.z2_bar
    out[_S.cross] = r.cross
    out[_S.r_0] = r.r_0
    out[_S.delta_r_f] = x[I_LAW + 4]


@jit()
def signals(t, x, p, out):
    """The compiled :data:`SIGNALS` of the corrected law's closed loop.

    Parameters
    ----------
    t : float
        Time [s].
    x : numpy.ndarray
        Augmented state, :data:`STATES` order.
    p : numpy.ndarray
        Parameter vector of :data:`LAYOUT`.
    out : numpy.ndarray
        Output: one entry per name of :data:`SIGNALS`, in that order (SI units).
    """
    # out doubles as the scratch for the law-state derivatives (slots 6-15), all of which
    # _write_signals overwrites: no allocation per sample.
    _write_signals(out, corrected_law(t, x, p, out), x)


@jit()
def rhs_signals(t, x, p, dx, out):
    """:func:`rhs` and :func:`signals` at one state from one evaluation of the law (what
    :mod:`auvlib.lyapunov` uses at the centre of its central difference).

    Parameters
    ----------
    t : float
        Time [s].
    x : numpy.ndarray
        Augmented state, :data:`STATES` order.
    p : numpy.ndarray
        Parameter vector of :data:`LAYOUT`.
    dx : numpy.ndarray
        Output: d/dt of every state, as :func:`rhs` writes it.
    out : numpy.ndarray
        Output: the :data:`SIGNALS`, as :func:`signals` writes them.
    """
    r = corrected_law(t, x, p, dx)
    models.plant_rhs(x, r.T, r.delta_r, p, PL0, dx)
    _write_signals(out, r, x)


assert len(SIGNALS) >= len(STATES)  # the signals' out doubles as derivative scratch

#: The law kernel (what :mod:`auvlib.control.disturbed` wraps).
KERNEL = corrected_law
