"""The practitioner's path follower: line-of-sight guidance (LOS, integral LOS, adaptive LOS) with
a PID heading autopilot and a surge PI, the peer chapter 3's law is compared with.

Guidance, on the path's Serret-Frenet point (the same virtual target as the other laws,
s_dot = U cos psi_e* + k_s x_e, so x_e -> 0 and y_e is the cross-track error; the path tangent
angle there is psi_p, its curvature c_c):

- **LOS** (Fossen 2011, sec. 10.3.2): psi_d = psi_p - atan(y_e / Delta), lookahead Delta [m];
- **ILOS** (Borhaug, Pavlov and Pettersen 2008): psi_d = psi_p - atan((y_e + sigma y_int) /
  Delta) with y_int_dot = Delta y_e / ((y_e + sigma y_int)^2 + Delta^2): the integral absorbs a
  constant crab angle (a current, a sideslip), so straight lines are followed without offset;
- **ALOS** (Fossen 2023): psi_d = psi_p - beta_hat - atan(y_e / Delta) with beta_hat_dot =
  gamma_a Delta y_e / sqrt(Delta^2 + y_e^2): an adaptive estimate of the crab angle, kept in
  [-beta_max, beta_max] by projection (as Fossen's; without it, the estimate integrates the
  large cross-track errors of the approach and winds up).

The desired yaw rate is the exact derivative r_d = psi_d_dot (with y_e_dot of (3.10) written
without current: the law has no current model; ILOS and ALOS learn its effect through their
integrator).

Heading autopilot, PID with yaw-rate damping, on the wrapped error psi_t = wrap(psi - psi_d):
delta_r = -K_p psi_t - K_d (r - r_d) - K_i e_int, clipped to the rudder limit; back-calculation
anti-windup: e_int_dot = psi_t + (delta_r,sat - delta_r) / (-K_i T_aw). Surge PI with thrust
feedforward: T = -X_uu u_d |u_d| + (m - X_udot)(K_pu (u_d - u) + K_iu u_int), u_int_dot =
(u_d - u) + (T_sat - T) / ((m - X_udot) K_iu T_aw_u).

Tuning rule (one rule, stated once, :func:`tune`, the textbook's): the heading PID is Fossen's
pole placement for the first-order Nomoto model T r_dot + r = K delta_r (Fossen 2011, ch. 15,
PID heading autopilot: K_p = m omega_n^2, K_d = 2 zeta omega_n m - d, K_i = omega_n K_p / 10,
m = T/K, d = 1/K), with (T, K) the first-order Nomoto approximation of the linearised sway-yaw
model at u_d (:func:`auvlib.models.linearised_sway_yaw`: K = b_0/a_0, T = a_1/a_0 - b_1/b_0),
zeta = 1 and omega_n = 0.3 rad/s; INFANTE is directionally unstable, so T < 0 and the gains come
out negative, which is right for its rudder sign (:mod:`auvlib.params`). The lookahead is two
vehicle lengths, Delta = 2 L (Fossen 2011, sec. 10.3.2). ILOS's sigma = U_d/4 and ALOS's
gamma_a = U_d/(4 Delta^2) make their integrators critically damped on the kinematic cross-track
model y_dot = U sin(psi - psi_p). The surge PI places the linearised surge loop at a double pole
-omega_u. :func:`heading_loop_poles` gives the PID's closed-loop poles on the full linearised
model (the Nomoto fit is an approximation; the page shows both).
"""

from __future__ import annotations

import math
from collections import namedtuple
from dataclasses import dataclass

import numpy as np

from .. import models, validate
from .._jit import jit
from ..layout import Block, Field, slots
from ..models import PLANT
from ..params import INFANTE, VehicleParams, coefficients_kernel
from ..serret_frenet import beta_coefficient_kernel, wrap_kernel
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
    guidance,
    layout_for,
)

__all__ = [
    "VARIANTS",
    "MIN_TUNED_SPEED",
    "LOSGains",
    "nomoto",
    "LENGTH",
    "tune",
    "heading_loop_poles",
    "BLOCK",
    "LAYOUT",
    "STATES",
    "SIGNALS",
    "LOSOut",
    "los_law",
    "rhs",
    "signals",
    "KERNEL",
]

#: The guidance variants, in the block's ``variant`` code order.
VARIANTS = ("los", "ilos", "alos")


def _heading_model(params: VehicleParams, u: float):
    """(A4, b4): the linearised sway-yaw model at surge u [m/s] with heading and its integral:
    states (v, r, psi, int psi), input delta_r."""
    A = models.linearised_sway_yaw(u, params)
    b = np.array([params.Y_uudr * u * u / params.m_v, params.N_uudr * u * u / params.I_r])
    A4 = np.zeros((4, 4))
    A4[:2, :2] = A
    A4[2, 1] = 1.0
    A4[3, 2] = 1.0
    b4 = np.zeros(4)
    b4[:2] = b
    return A4, b4


def _closed(A4, b4, Kp, Kd, Ki):
    K = np.array([0.0, Kd, Kp, Ki])
    return A4 - np.outer(b4, K)


def heading_loop_poles(gains: LOSGains, params: VehicleParams = INFANTE) -> np.ndarray:
    """The closed-loop poles of the PID heading loop on the linearised model at u_d [1/s].

    Parameters
    ----------
    gains : LOSGains
        The law's settings (their K_p, K_d, K_i).
    params : VehicleParams
        The vehicle.

    Returns
    -------
    numpy.ndarray
        The four eigenvalues (complex).
    """
    A4, b4 = _heading_model(params, gains.u_d)
    return np.linalg.eigvals(_closed(A4, b4, gains.K_p, gains.K_d, gains.K_i))


def nomoto(params: VehicleParams = INFANTE, u: float = 1.0) -> tuple:
    """The first-order Nomoto approximation (T [s], K [1/s]) of the linearised yaw response
    r/delta_r at surge u [m/s]: K = b_0/a_0, T = a_1/a_0 - b_1/b_0 of r/delta_r = (b_1 s + b_0)
    / (s^2 + a_1 s + a_0).

    Parameters
    ----------
    params : VehicleParams
        The vehicle.
    u : float
        Surge speed of the linearisation [m/s], > 0.

    Returns
    -------
    tuple of float
        (T, K).
    """
    u = validate.positive("u", u, "m/s", hi=10.0)
    A4, b4 = _heading_model(params, u)
    A, b = A4[:2, :2], b4[:2]
    a1, a0 = -np.trace(A), np.linalg.det(A)
    b1 = b[1]
    b0 = A[1, 0] * b[0] - A[0, 0] * b[1]
    return float(a1 / a0 - b1 / b0), float(b0 / a0)


#: INFANTE's length [m] (thesis Appendix B.1): the LOS lookahead is two of it.
LENGTH = 4.215


#: The slowest desired speed the tuning rule accepts [m/s].
MIN_TUNED_SPEED = 0.05


def tune(
    params: VehicleParams = INFANTE,
    u_d: float = 1.0,
    omega_n: float = 0.3,
    omega_u: float = 0.1,
    length: float = LENGTH,
) -> dict:
    """The tuning rule of the module docstring.

    Parameters
    ----------
    params : VehicleParams
        The vehicle the law believes.
    u_d : float
        Desired surge speed [m/s], in [:data:`MIN_TUNED_SPEED`, 10].
    omega_n : float
        Natural frequency of the heading loop on the Nomoto model [rad/s], > 0.
    omega_u : float
        Double closed-loop pole of the surge loop [rad/s], > 0.
    length : float
        Vehicle length [m], > 0 (Delta = 2 length).

    Returns
    -------
    dict
        ``K_p`` [-], ``K_d`` [s], ``K_i`` [1/s], ``K_pu`` [1/s], ``K_iu`` [1/s^2], ``Delta``
        [m], ``sigma`` [-], ``gamma_a`` [1/(m s)]: keywords of :class:`LOSGains`.
    """
    # below 5 cm/s the Nomoto gains (~1/u_d^2) make the autopilot's gains meaningless, and
    # below ~1e-150 m/s they overflow
    u_d = validate.real("u_d", u_d, MIN_TUNED_SPEED, 10.0, unit="m/s")
    omega_n = validate.positive("omega_n", omega_n, "rad/s", hi=10.0)
    omega_u = validate.positive("omega_u", omega_u, "rad/s", hi=10.0)
    length = validate.positive("length", length, "m", hi=1e3)
    T, K = nomoto(params, u_d)
    m, d = T / K, 1.0 / K
    Kp = m * omega_n**2
    a_u = -2.0 * params.X_uu * u_d / params.m_u  # linearised surge damping [1/s]
    Delta = 2.0 * length
    return {
        "K_p": float(Kp),
        "K_d": float(2.0 * omega_n * m - d),
        "K_i": float(omega_n * Kp / 10.0),
        "K_pu": float(2.0 * omega_u - a_u),
        "K_iu": float(omega_u * omega_u),
        "Delta": float(Delta),
        "sigma": float(u_d / 4.0),
        "gamma_a": float(u_d / (4.0 * Delta * Delta)),
    }


_DEFAULT = tune()


@dataclass(frozen=True)
class LOSGains:
    """Settings of the LOS family (module docstring); the defaults are :func:`tune`'s for
    INFANTE at u_d = 1 m/s (omega_n = 0.3 rad/s, omega_u = 0.1 rad/s, Delta = 2 L).

    Parameters
    ----------
    variant : str
        "los", "ilos" or "alos".
    u_d : float
        Desired surge speed [m/s], > 0.
    Delta : float
        Lookahead distance [m], > 0.
    sigma : float
        ILOS integral gain [-], > 0 (default U_d / 4).
    gamma_a : float
        ALOS adaptation gain [1/(m s)], > 0 (default U_d / (4 Delta^2)).
    beta_max : float
        ALOS projection bound on the crab-angle estimate [rad], in (0, pi/2).
    K_s0 : float
        Virtual-target gain k_s [1/s], > 0 (the same as the corrected law's).
    K_p, K_d, K_i : float
        Heading PID gains [-], [s], [1/s] (signs as the rule gives them: the rudder turns the
        vehicle to negative r, see :mod:`auvlib.params`).
    T_aw : float
        Anti-windup time constant of the heading integrator [s], > 0.
    K_pu, K_iu : float
        Surge PI gains [1/s], [1/s^2], > 0.
    T_aw_u : float
        Anti-windup time constant of the surge integrator [s], > 0.
    """

    variant: str = "ilos"
    u_d: float = 1.0
    Delta: float = _DEFAULT["Delta"]
    sigma: float = _DEFAULT["sigma"]
    gamma_a: float = _DEFAULT["gamma_a"]
    beta_max: float = 0.5
    K_s0: float = 0.2
    K_p: float = _DEFAULT["K_p"]
    K_d: float = _DEFAULT["K_d"]
    K_i: float = _DEFAULT["K_i"]
    T_aw: float = 20.0
    K_pu: float = _DEFAULT["K_pu"]
    K_iu: float = _DEFAULT["K_iu"]
    T_aw_u: float = 10.0

    def __post_init__(self):
        validate.choice("variant", self.variant, VARIANTS)
        units = {
            "u_d": "m/s",
            "Delta": "m",
            "sigma": "",
            "gamma_a": "1/(m s)",
            "K_s0": "1/s",
            "T_aw": "s",
            "K_pu": "1/s",
            "K_iu": "1/s^2",
            "T_aw_u": "s",
        }
        for n, unit in units.items():
            object.__setattr__(self, n, validate.positive(n, getattr(self, n), unit))
        object.__setattr__(
            self,
            "beta_max",
            validate.real(
                "beta_max", self.beta_max, 0.0, math.pi / 2, lo_open=True, hi_open=True, unit="rad"
            ),
        )
        for n in ("K_p", "K_d", "K_i"):
            object.__setattr__(self, n, validate.real(n, getattr(self, n)))
        if self.K_i == 0.0:
            raise ValueError("K_i must be non-zero (the anti-windup divides by it)")

    # The common layout's guidance block (chapter 3's approach angle and adaptive gains) has no
    # role in LOS guidance: these zeros switch it off.
    @property
    def theta_a(self) -> float:
        """0: LOS has no approach angle (3.17)."""
        return 0.0

    @property
    def k_delta(self) -> float:
        """0: LOS has no approach angle (3.17)."""
        return 0.0

    @property
    def K_psi0(self) -> float:
        """0: LOS has no adaptive gains (3.40)."""
        return 0.0

    @property
    def K_u0(self) -> float:
        """0: LOS has no adaptive gains (3.40)."""
        return 0.0

    @property
    def K_r0(self) -> float:
        """0: LOS has no adaptive gains (3.40)."""
        return 0.0

    @property
    def variant_code(self) -> float:
        """The variant's index in :data:`VARIANTS` (what the kernel reads)."""
        return float(VARIANTS.index(self.variant))


#: The LOS law's own block.
BLOCK = Block(
    "los law",
    [
        Field("variant_code", doc="0 LOS, 1 ILOS, 2 ALOS"),
        Field("Delta", doc="lookahead [m]"),
        Field("sigma", doc="ILOS integral gain"),
        Field("gamma_a", doc="ALOS adaptation gain [1/(m s)]"),
        Field("beta_max", doc="ALOS projection bound [rad]"),
        Field("K_p", doc="heading proportional gain"),
        Field("K_d", doc="yaw-rate gain [s]"),
        Field("K_i", doc="heading integral gain [1/s]"),
        Field("T_aw", doc="heading anti-windup time constant [s]"),
        Field("K_pu", doc="surge proportional gain [1/s]"),
        Field("K_iu", doc="surge integral gain [1/s^2]"),
        Field("T_aw_u", doc="surge anti-windup time constant [s]"),
    ],
)
LAYOUT = layout_for("los", BLOCK)
_L = BLOCK.at(LAW0)
_PLANT = PLANT.at(PL0)

STATES = COMMON_STATES + ("c_int", "e_int", "u_int")
SIGNALS = COMMON_SIGNALS + ("psi_d", "r_d", "psi_tilde", "c_int", "e_int", "u_int")
_S = slots("los", SIGNALS)

#: What :func:`los_law` returns (alpha_r is r_d, r_e is r - r_d).
LOSOut = namedtuple(
    "LOSOut",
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
        "psi_d",
        "psi_tilde",
        "c_c",
        "alpha_dot",
    ),
)


@jit()
def los_law(t, x, p, out):
    """The LOS law (module docstring); writes its state derivatives into out[6:14] and returns
    a :data:`LOSOut`.

    Parameters
    ----------
    t : float
        Time [s].
    x : numpy.ndarray
        Augmented state, :data:`STATES` order (plant states in SI, s [m], unused gains,
        c_int (ILOS y_int [m] or ALOS beta_hat [rad]), e_int [rad s], u_int [m]).
    p : numpy.ndarray
        Parameter vector of :data:`LAYOUT`.
    out : numpy.ndarray
        Output: entries 6..13 receive d/dt of s, the four gains and the law states (the
        closed loop's dx, or the signal vector used as scratch).
    """
    k = coefficients_kernel(p, MODEL0)
    u, v, r = x[3], x[4], x[5]
    c_int, e_int, u_int = x[I_LAW], x[I_LAW + 1], x[I_LAW + 2]
    x_e, y_e, psi_e, pes, c_c, s_dot, alpha, alpha_dot, psi_bar, U = guidance(
        t, x, p, p[G.K_s0], True
    )
    Delta = p[_L.Delta]
    variant = int(p[_L.variant_code])
    # y_e_dot of (3.10) without current (the law has no current model)
    y_dot = U * math.sin(pes) - s_dot * c_c * x_e
    psi_p = wrap_kernel(x[2] - psi_e)
    if variant == 1:  # ILOS
        sg = p[_L.sigma]
        yt = y_e + sg * c_int
        c_dot = Delta * y_e / (yt * yt + Delta * Delta)
        psi_d = psi_p - math.atan(yt / Delta)
        r_d = c_c * s_dot - Delta / (Delta * Delta + yt * yt) * (y_dot + sg * c_dot)
    elif variant == 2:  # ALOS, with projection onto [-beta_max, beta_max]
        c_dot = p[_L.gamma_a] * Delta * y_e / math.sqrt(Delta * Delta + y_e * y_e)
        if abs(c_int) >= p[_L.beta_max] and c_dot * c_int > 0.0:
            c_dot = 0.0
        psi_d = psi_p - c_int - math.atan(y_e / Delta)
        r_d = c_c * s_dot - c_dot - Delta / (Delta * Delta + y_e * y_e) * y_dot
    else:  # LOS
        c_dot = 0.0
        psi_d = psi_p - math.atan(y_e / Delta)
        r_d = c_c * s_dot - Delta / (Delta * Delta + y_e * y_e) * y_dot
    # heading PID with back-calculation anti-windup
    psi_t = wrap_kernel(x[2] - psi_d)
    Ki = p[_L.K_i]
    dr_cmd = -p[_L.K_p] * psi_t - p[_L.K_d] * (r - r_d) - Ki * e_int
    dmax = p[_PLANT.rudder_max]
    dr = min(max(dr_cmd, -dmax), dmax)
    e_dot = psi_t + (dr - dr_cmd) / (-Ki * p[_L.T_aw])
    # surge PI with thrust feedforward and anti-windup
    u_d = p[G.u_d]
    ut = u_d - u
    Kiu = p[_L.K_iu]
    T_cmd = -k.X_uu * u_d * abs(u_d) + k.m_u * (p[_L.K_pu] * ut + Kiu * u_int)
    T = min(max(T_cmd, p[_PLANT.thrust_min]), p[_PLANT.thrust_max])
    u_dot_int = ut + (T - T_cmd) / (k.m_u * Kiu * p[_L.T_aw_u])
    out[IS] = s_dot
    out[IKS] = 0.0
    out[IKPSI] = 0.0
    out[IKU] = 0.0
    out[IKR] = 0.0
    out[I_LAW] = c_dot
    out[I_LAW + 1] = e_dot
    out[I_LAW + 2] = u_dot_int
    beta = beta_coefficient_kernel(u, v, k)
    return LOSOut(
        T_cmd,
        dr_cmd,
        x_e,
        y_e,
        psi_e,
        pes,
        alpha,
        psi_bar,
        u - u_d,
        r - r_d,
        r_d,
        s_dot,
        beta,
        psi_d,
        psi_t,
        c_c,
        alpha_dot,
    )


@jit()
def rhs(t, x, p, dx):
    """The compiled right-hand side of the LOS family's closed loop.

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
    r = los_law(t, x, p, dx)
    models.plant_rhs(x, r.T_cmd, r.delta_r_cmd, p, PL0, dx)


@jit()
def signals(t, x, p, out):
    """The compiled :data:`SIGNALS` of the LOS family's closed loop.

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
    # out doubles as the scratch for the law-state derivatives (slots 6-13), all of which
    # common_out overwrites below: no allocation per sample.
    r = los_law(t, x, p, out)
    T, dr = models.saturate(r.T_cmd, r.delta_r_cmd, p, PL0)
    common_out(out, T, dr, r, x)
    out[_S.psi_d] = r.psi_d
    out[_S.r_d] = r.alpha_r
    out[_S.psi_tilde] = r.psi_tilde
    out[_S.c_int] = x[I_LAW]
    out[_S.e_int] = x[I_LAW + 1]
    out[_S.u_int] = x[I_LAW + 2]


assert len(SIGNALS) >= len(STATES)  # the signals' out doubles as derivative scratch

#: The law kernel (what :mod:`auvlib.control.disturbed` wraps).
KERNEL = los_law
