"""The corrected law with a current estimate ("corrected-current"): chapter 3's saturation-aware
backstepping, redesigned for an unknown constant ocean current and proved with the estimation
error inside the Lyapunov function.

The plant is :mod:`auvlib.models`' with a constant current V = (V_x, V_y) [m/s] in the inertial
frame (kinematic: (u, v, r) are velocities through the water). The law estimates it, V_hat, and
each step below is checked numerically along the closed loop by
:mod:`auvlib.derivations.current` (the claims marked [claim]).

1. **Virtual target with the estimate.** With psi_e* the angle of the water-relative velocity
   to the path tangent, e_I = (x - x_d, y - y_d) the inertial position error and
   (V_hat_t, V_hat_n) = R(psi_d)^T V_hat, choose s_dot = U cos psi_e* + V_hat_t + K_s x_e. Then
   (3.10) with the current gives, for V1 = (x_e^2 + y_e^2)/2 [claim],
   dV1/dt = -K_s x_e^2 + y_e (U sin psi_e* + V_hat_n) + e_I . V_tilde, V_tilde = V - V_hat.
2. **Desired velocity angle** psi_d* = asin(sin alpha - V_hat_n / U), alpha = -theta_a
   tanh(k_delta y_e) (3.17): the relative velocity crabs so that the estimated ground velocity
   across the path is U sin alpha. Then y_e (U sin psi_e* + V_hat_n) = U y_e sin alpha +
   U y_e Phi psi_bar, psi_bar = psi_e* - psi_d*, Phi = (sin(psi_d* + psi_bar) - sin psi_d*) /
   psi_bar (while abs(sin alpha - V_hat_n/U) <= sin_max; beyond, psi_d* is held at asin(+-sin_max)).
3. **Normalised position function.** V1' = (L_V^2 / 2) ln(1 + 2 V1 / L_V^2) has
   dV1'/dt = (dV1/dt) / N, N = 1 + (x_e^2 + y_e^2)/L_V^2: the same signs, but the estimation
   term e_I . V_tilde / N is bounded, which keeps the estimator calm far from the path.
4. **Velocity angle.** psi_bar_dot = D r + phi_1 + h (delta_r - delta_r,f) - lambda V_tilde_n
   exactly [claim], where, besides chapter 3's terms, psi_d* depends on V_hat (whose rate the law
   knows), on U (whose rate involves r and delta_r: D and h change accordingly) and on y_e, whose
   rate contains the unknown V_tilde_n = n_d . V_tilde, n_d = (-sin psi_d, cos psi_d):
   lambda = cos(alpha) (d alpha / d y_e) / cos(psi_d*) <= 0.
5. **Command-filtered backstepping** as chapter 3's corrected law (its steps 4-6), with three
   changes: the cross-term cancellation gamma U y_e Phi / N in the desired yaw rate, a weight
   mu [s^2] on the yaw-rate error (so the rudder command carries D z1_bar / mu, not D z1_bar),
   and a proportional term that saturates at the command filter's bound
   M = max(kappa_r delta_max u, kappa_c (U + abs(V_hat)) abs(c_c(s))) (a correction authority,
   or the path's own turn rate at the estimated ground speed with a margin, whichever is larger;
   a bound tied to the rudder alone, chapter 3's, lets a plant with weaker rudder or yaw damping
   than the model turn faster than it can stop, :class:`CurrentGains`):
   r_0 = (-M tanh(K_psi psi_bar / M) - gamma U y_e Phi / N - phi_1) / D, with the compensation
   xi_1_dot = -M tanh(K_psi psi_bar / M) + M tanh(K_psi z1_bar / M) + D (r_c - r_0) + D xi_2
   + h (delta_r - delta_r,f) (the linear -K_psi psi_bar of chapter 3 asks a vehicle facing away
   from the path for twenty times the turn the filter passes, the compensation winds up, and
   unwinding it turns the vehicle the wrong way). With z1_bar = psi_bar - xi_1 and z2_bar = r -
   r_c - xi_2, V4 = (z1_bar^2 + mu z2_bar^2)/2 has [claim] dV4/dt = -z1_bar M tanh(K_psi
   z1_bar / M) - mu K_r z2_bar^2 - z1_bar gamma U y_e Phi / N - z1_bar lambda V_tilde_n, with
   the rudder and the filter saturating or not. Near psi_bar = +-pi the turn latch of
   :func:`auvlib.control.guidance.latch_turn` keeps the chosen turn.
6. **The estimator** (tuning function): V_hat_dot = Proj(gamma_V (e_I / N - (z1_bar lambda /
   gamma) n_d)), the projection keeping abs(V_hat) <= V_max. With V_a = abs(V_tilde)^2 /
   (2 gamma_V) and V = V1' + V_a + V4 / gamma, every V_tilde term cancels and [claim]
   dV/dt = -K_s x_e^2 / N + U y_e sin alpha / N - (z1_bar M tanh(K_psi z1_bar / M) +
   mu K_r z2_bar^2) / gamma + U y_e Phi xi_1 / N while the projection is idle (it can only lower
   dV/dt). The last term is the compensation state xi_1, which is driven only by the command
   filter's and the rudder's saturation and decays once they are idle; at xi = 0 the rate is
   <= 0 and zero only at x_e = y_e = z1_bar = z2_bar = 0.

The surge loop is chapter 3's (V3 = u_e^2/2, dV3/dt = -u_e a_u tanh(K_u u_e / a_u)). Law states
after the common ones: r_c, r_c_dot, xi_1, xi_2, delta_r_f (as the corrected law) and V_hat_x,
V_hat_y [m/s].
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
from ..serret_frenet import approach_angle_kernel, beta_coefficient_kernel, errors_kernel
from ..serret_frenet import wrap_kernel as wrap
from .corrected_law import BLOCK as CORRECTED_BLOCK
from .corrected_law import CorrectedGains, adapt_corrected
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
    latch_turn,
    layout_for,
    path_at,
)

__all__ = [
    "CurrentGains",
    "BLOCK",
    "LAYOUT",
    "STATES",
    "SIGNALS",
    "CurrentOut",
    "current_law",
    "rhs",
    "signals",
    "KERNEL",
]


@dataclass(frozen=True)
class CurrentGains(CorrectedGains):
    """Settings of the corrected-current law: :class:`CorrectedGains`' (same meanings and
    defaults), a positive cross-term weight, and the estimator's.

    Parameters
    ----------
    gamma : float
        Cross-term weight of steps 5-6 [1/(m s)], > 0 (V = V1' + V_a + V4/gamma).
    gamma_V : float
        Estimator gain [1/s], > 0.
    L_V : float
        Normalisation length of step 3 [m], > 0.
    V_max : float
        Radius of the estimate's projection [m/s], in (0, u_d).
    sin_max : float
        Largest abs(sin psi_d*), in (0, 1).
    kappa_r : float
        Correction authority of the turn bound M (step 5) [1/(m rad)]: 0.1 here, half of
        chapter 3's 0.2 (0.04 rad/s at 1 m/s). Tuned once on the robustness campaign's first
        40 draws (seed 1) without noise: with 0.2, five of them (coefficients +-20 %, rudder
        effectiveness 0.7-1) turn into yaw rates their rudder cannot stop in time and circle.
    mu : float
        Weight of the yaw-rate error in V4 = (z1_bar^2 + mu z2_bar^2)/2 [s^2], in [0.1, 10^4]
        (step 5); 1 is chapter 3's unweighted sum (larger values weaken the direct heading term
        of the rudder command; on the campaign they cost robustness).
    kappa_c : float
        Margin on the path's own turn rate in M, in [0, 10]: 1.6, the smallest value at which
        the 20 m circle started opposite is reached under a 0.2 m/s current in all eight
        directions (1.25 fails one).
    """

    gamma: float = 0.02
    gamma_V: float = 0.003
    L_V: float = 2.0
    V_max: float = 0.5
    sin_max: float = 0.95
    kappa_r: float = 0.1
    mu: float = 1.0
    kappa_c: float = 1.6

    def __post_init__(self):
        super().__post_init__()
        object.__setattr__(self, "kappa_c", validate.real("kappa_c", self.kappa_c, 0.0, 10.0))
        object.__setattr__(self, "mu", validate.real("mu", self.mu, 0.1, 1e4, unit="s^2"))
        object.__setattr__(self, "gamma", validate.positive("gamma", self.gamma, "1/(m s)"))
        object.__setattr__(self, "gamma_V", validate.positive("gamma_V", self.gamma_V, "1/s"))
        object.__setattr__(self, "L_V", validate.positive("L_V", self.L_V, "m"))
        object.__setattr__(
            self,
            "V_max",
            validate.real(
                f"V_max (below u_d = {self.u_d:g} m/s)",
                self.V_max,
                0.0,
                self.u_d,
                lo_open=True,
                hi_open=True,
                unit="m/s",
            ),
        )
        object.__setattr__(
            self,
            "sin_max",
            validate.real("sin_max", self.sin_max, 0.0, 1.0, lo_open=True, hi_open=True),
        )


#: The corrected-current law's own block: the corrected law's fields, then the estimator's.
BLOCK = Block(
    "corrected-current law",
    list(CORRECTED_BLOCK.fields)
    + [
        Field("gamma_V", doc="estimator gain [1/s]"),
        Field("L_V", doc="normalisation length [m]"),
        Field("V_max", doc="projection radius [m/s]"),
        Field("sin_max", doc="largest abs(sin psi_d*)"),
        Field("mu", doc="yaw-rate error weight of V4 [s^2]"),
        Field("kappa_c", doc="share of the path's own turn rate in the bound M"),
    ],
)
LAYOUT = layout_for("corrected-current", BLOCK)
_L = BLOCK.at(LAW0)
_PLANT = PLANT.at(PL0)

STATES = COMMON_STATES + ("r_c", "r_c_dot", "xi_1", "xi_2", "delta_r_f", "V_hat_x", "V_hat_y")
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
    "V_hat_x",
    "V_hat_y",
    "psi_star_d",
    "lam",
    "psi_p",
    "e_x",
    "e_y",
    "N",
    "clipped",
    "projecting",
    "h_dr",
    "Phi",
    "r_K",
)
_S = slots("corrected-current", SIGNALS)

#: What :func:`current_law` returns.
CurrentOut = namedtuple(
    "CurrentOut",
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
        "psi_star_d",
        "lam",
        "psi_p",
        "e_x",
        "e_y",
        "N",
        "clipped",
        "projecting",
        "h_dr",
        "Phi",
        "r_K",
    ),
)


@jit()
def current_law(t, x, p, out):
    """The corrected-current law (module docstring, steps 1-6); writes its state derivatives
    into out[6:18] and returns a :data:`CurrentOut`.

    Parameters
    ----------
    t : float
        Time [s].
    x : numpy.ndarray
        Augmented state, :data:`STATES` order (plant states in SI, s [m], gains [1/s],
        r_c [rad/s], r_c_dot [rad/s^2], xi_1 [rad], xi_2 [rad/s], delta_r_f [rad],
        V_hat_x, V_hat_y [m/s]).
    p : numpy.ndarray
        Parameter vector of :data:`LAYOUT`.
    out : numpy.ndarray
        Output: entries 6..17 receive d/dt of s, the four gains and the law states (the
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
    Vhx, Vhy = x[I_LAW + 5], x[I_LAW + 6]
    u_min = p[_L.u_min]
    # --- 1. errors and the virtual target with the estimate
    xd, yd, psid, c_c, _ = path_at(p, x[IS])
    x_e, y_e, psi_e, pes = errors_kernel(x[0], x[1], x[2], u, v, xd, yd, psid)
    ex = x[0] - xd
    ey = x[1] - yd
    cd = math.cos(psid)
    sd = math.sin(psid)
    Vht = cd * Vhx + sd * Vhy
    Vhn = -sd * Vhx + cd * Vhy
    U = math.sqrt(u * u + v * v)
    Ug = max(U, u_min)
    s_dot = U * math.cos(pes) + Vht + K_s * x_e
    y_hat_dot = U * math.sin(pes) + Vhn - s_dot * c_c * x_e
    # --- 2. desired velocity angle
    alpha, a_y, a_t = approach_angle_kernel(y_e, t, p[G.theta_a], p[G.k_delta], p[G.tau])
    sig = math.sin(alpha) - Vhn / Ug
    smax = p[_L.sin_max]
    clipped = 0.0
    if sig > smax:
        sig, clipped = smax, 1.0
    elif sig < -smax:
        sig, clipped = -smax, 1.0
    psd = math.asin(sig)
    cpsd = math.cos(psd)
    psi_bar = latch_turn(wrap(pes - psd), q1, q2)
    Nn = 1.0 + (x_e * x_e + y_e * y_e) / (p[_L.L_V] * p[_L.L_V])
    # --- surge: chapter 3's, the X_vr v r coupling cancelled
    u_e = u - p[G.u_d]
    a_u = p[_L.a_u]
    T_cmd = m_u * (-a_u * math.tanh(K_u * u_e / a_u)) - X_uu * u * abs(u) - (m + X_vr) * v * r
    T = min(max(T_cmd, p[_PLANT.thrust_min]), p[_PLANT.thrust_max])
    u_dot = ((m + X_vr) * v * r + X_uu * u * abs(u) + T) / m_u
    # --- 6. the estimator (before step 4: psi_d*'s rate needs V_hat_dot)
    lam = 0.0 if clipped > 0.0 else math.cos(alpha) * a_y / cpsd
    z1 = psi_bar
    z1b = z1 - xi1
    gam = p[_L.gamma]
    nx, ny = -sd, cd
    gV = p[_L.gamma_V]
    tx = gV * (ex / Nn - z1b * lam / gam * nx)
    ty = gV * (ey / Nn - z1b * lam / gam * ny)
    Vmax = p[_L.V_max]
    vv = Vhx * Vhx + Vhy * Vhy
    vt = Vhx * tx + Vhy * ty
    projecting = 0.0
    if vv >= Vmax * Vmax and vt > 0.0:
        tx -= vt / vv * Vhx
        ty -= vt / vv * Vhy
        projecting = 1.0
    # --- 4. psi_bar_dot = D r + phi_1 + h (dr - dr_f) - lambda V_tilde_n
    U2 = max(U * U, u_min * u_min)
    # psi_d* = asin(sin alpha - V_hat_n / U): its U-dependence adds to the coefficients of
    # v_dot and u_dot (through U_dot = (u u_dot + v v_dot) / U), unless U is floored or clipped
    gU = 0.0 if (clipped > 0.0 or U < u_min) else Vhn / (Ug * Ug * Ug * cpsd)
    c_v = u / U2 - gU * v
    c_u = -v / U2 - gU * u
    a_ur = (m - Y_ur) / m_v
    D = 1.0 - c_v * a_ur * u
    if D < 0.05:
        D = 0.05
    Vhn_dot = -c_c * s_dot * Vht + nx * tx + ny * ty
    if clipped > 0.0:
        psd_dot = 0.0
    else:
        psd_dot = (math.cos(alpha) * (a_y * y_hat_dot + a_t) - Vhn_dot / Ug) / cpsd
    v_dot_no_r = (Y_uv * u * v + Y_vv * v * abs(v) + Y_uudr * u * u * dr_f) / m_v
    phi1 = c_v * v_dot_no_r + c_u * u_dot - c_c * s_dot - psd_dot
    h_dr = c_v * Y_uudr * u * u / m_v
    # --- 5. command-filtered backstepping (chapter 3's steps 4-6)
    ue = max(u, u_min)
    b = N_uudr * ue * ue / I_r
    f_r = (N_vv * v * abs(v) + N_rr * r * abs(r) + N_ur * u * r + N_uv * u * v) / I_r
    z2 = r - q1
    dr_cmd = (-K_r * z2 - f_r + q2 - D * z1b / p[_L.mu]) / b
    dmax = p[_PLANT.rudder_max]
    dr = min(max(dr_cmd, -dmax), dmax)
    Phi = cross_factor(psi_bar, psd)
    cross = gam * U * y_e * Phi / Nn
    d_auth = min(dmax, 0.5)
    M = max(p[_L.kappa_r] * d_auth * ue, p[_L.kappa_c] * (U + math.sqrt(vv)) * abs(c_c))
    # the proportional term saturates at the filter's own bound M: far from alignment the
    # virtual control asks for the turn the filter can deliver, not twenty times it, so the
    # compensation xi_1 does not wind up (and turn the vehicle the wrong way when it unwinds)
    rK = M
    sat1 = rK * math.tanh(K_psi * z1 / rK)
    sat1b = rK * math.tanh(K_psi * z1b / rK)
    r0 = (-sat1 - cross - phi1) / D
    R = p[_L.rate_frac] * abs(b) * d_auth
    om = p[_L.omega_n] * ue
    ze = p[_L.zeta]
    r0s = min(max(r0, -M), M)
    rate = om / (2.0 * ze) * (r0s - q1)
    rate = min(max(rate, -R), R)
    out[I_LAW] = q2
    out[I_LAW + 1] = 2.0 * ze * om * (rate - q2)
    out[I_LAW + 2] = -sat1 + sat1b + D * (q1 - r0) + D * xi2 + h_dr * (dr - dr_f)
    out[I_LAW + 3] = -K_r * xi2 + b * (dr - dr_cmd)
    out[I_LAW + 4] = (dr - dr_f) / p[_L.T_delta]
    out[I_LAW + 5] = tx
    out[I_LAW + 6] = ty
    out[IS] = s_dot
    d_s, d_psi, d_u, d_r = adapt_corrected(p, z1, u_e, z2, x_e, K_psi, K_u, K_r, K_s)
    out[IKS] = d_s
    out[IKPSI] = d_psi
    out[IKU] = d_u
    out[IKR] = d_r
    beta = beta_coefficient_kernel(u, v, k)
    return CurrentOut(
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
        psd_dot,
        psd,
        lam,
        psid,
        ex,
        ey,
        Nn,
        clipped,
        projecting,
        h_dr,
        Phi,
        rK,
    )


@jit()
def rhs(t, x, p, dx):
    """The compiled right-hand side of the corrected-current law's closed loop.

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
    r = current_law(t, x, p, dx)
    models.plant_rhs(x, r.T, r.delta_r, p, PL0, dx)


@jit()
def signals(t, x, p, out):
    """The compiled :data:`SIGNALS` of the corrected-current law's closed loop.

    Parameters
    ----------
    t : float
        Time [s].
    x : numpy.ndarray
        Augmented state, :data:`STATES` order.
    p : numpy.ndarray
        Parameter vector of :data:`LAYOUT`.
    out : numpy.ndarray
        Output: one entry per :data:`SIGNALS` name.
    """
    # out doubles as the scratch for the law-state derivatives (slots 6-17), all of which
    # common_out overwrites below: no allocation per sample.
    r = current_law(t, x, p, out)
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
    out[_S.V_hat_x] = x[I_LAW + 5]
    out[_S.V_hat_y] = x[I_LAW + 6]
    out[_S.psi_star_d] = r.psi_star_d
    out[_S.lam] = r.lam
    out[_S.psi_p] = r.psi_p
    out[_S.e_x] = r.e_x
    out[_S.e_y] = r.e_y
    out[_S.N] = r.N
    out[_S.clipped] = r.clipped
    out[_S.projecting] = r.projecting
    out[_S.h_dr] = r.h_dr
    out[_S.Phi] = r.Phi
    out[_S.r_K] = r.r_K


assert len(SIGNALS) >= len(STATES)  # the signals' out doubles as derivative scratch

#: The law kernel (what :mod:`auvlib.control.disturbed` wraps).
KERNEL = current_law
