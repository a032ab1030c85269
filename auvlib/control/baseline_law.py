"""The thesis's reference [1] (Ghommam et al. 2009) in the Lapierre-Soetanto (2007) form: the
baseline of Table 3.4.

Kinematic guidance s_dot = U cos psi_e* + k1 x_e, alpha = -theta_a tanh(k_delta y_e);
psi_bar_dot modelled with u_dot = 0 (constant speed) and no rudder force in sway, giving
r_d = (-k2 psi_bar - gamma U y_e (sin psi_e* - sin alpha)/psi_bar - g(u, v) + c_c s_dot +
alpha_dot)/beta_u; r_d_dot from a first-order filter (time constant T_f, dynamic surface
control); delta_r = (-k3 (r - r_f) - f_r + r_f_dot - beta_u psi_bar)/(N_uudr u^2/(I_z -
N_rdot)); T = -X_uu u abs(u) - (m - X_udot) k_u u_e. Commands are clipped only by the plant.

The builder is :func:`auvlib.control.path_following.baseline`. Law state: r_f (filtered r_d).
"""

from __future__ import annotations

import math
from collections import namedtuple
from dataclasses import dataclass

from .. import models, validate
from .._jit import jit
from ..layout import Block, Field, slots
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

__all__ = [
    "BaselineGains",
    "BLOCK",
    "LAYOUT",
    "STATES",
    "SIGNALS",
    "BaselineOut",
    "baseline_law",
    "rhs",
    "signals",
    "rhs_signals",
    "KERNEL",
]


@dataclass(frozen=True)
class BaselineGains:
    """Settings of the baseline (Lapierre-Soetanto / Ghommam-style). The guidance is the
    corrected law's (same theta_a, k_delta, k1 = K_s0), so Table 3.4 compares dynamic layers.

    Parameters
    ----------
    u_d : float
        Desired surge speed [m/s], > 0.
    theta_a : float
        Largest approach angle of alpha = -theta_a tanh(k_delta y_e) [rad], in (0, pi/2].
    k_delta : float
        Steepness of the approach angle [1/m], > 0.
    K_s0 : float
        Virtual-target gain k1 of s_dot = U cos psi_e* + k1 x_e [1/s], > 0.
    K_psi0 : float
        Heading gain k2 [1/s], > 0.
    K_u0 : float
        Surge-speed gain k_u of T = -X_uu u abs(u) - (m - X_udot) k_u u_e [1/s], > 0.
    K_r0 : float
        Yaw-rate gain k3 [1/s], > 0.
    gamma : cross-term weight [1/(m s)] >= 0
    T_f : time constant of the first-order filter giving d(r_d)/dt (dynamic surface) [s] > 0
    u_min : speed guard [m/s] > 0
    tau : start-up ramp of the approach angle, alpha = -(1 - exp(-t/tau)) theta_a
        tanh(k_delta y_e) as in (3.17) [s], >= 0; default 0: no ramp (the form of [1])
    """

    u_d: float = 1.0
    theta_a: float = 0.7
    k_delta: float = 0.1
    K_s0: float = 0.2
    K_psi0: float = 0.15
    K_u0: float = 0.1
    K_r0: float = 0.5
    gamma: float = 0.0
    T_f: float = 1.0
    u_min: float = 0.1
    tau: float = 0.0

    def __post_init__(self):
        units = {
            "u_d": "m/s",
            "k_delta": "1/m",
            "K_s0": "1/s",
            "K_psi0": "1/s",
            "K_u0": "1/s",
            "K_r0": "1/s",
            "T_f": "s",
            "u_min": "m/s",
        }
        for n, unit in units.items():
            object.__setattr__(self, n, validate.positive(n, getattr(self, n), unit))
        object.__setattr__(self, "gamma", validate.nonnegative("gamma", self.gamma, "1/(m s)"))
        object.__setattr__(self, "tau", validate.nonnegative("tau", self.tau, "s"))
        object.__setattr__(
            self,
            "theta_a",
            validate.real("theta_a", self.theta_a, 0.0, math.pi / 2, lo_open=True, unit="rad"),
        )

    @property
    def omega(self) -> float:
        """1 / T_f [1/s], the filter's rate as the kernel reads it."""
        return 1.0 / self.T_f


#: The baseline's own block.
BLOCK = Block(
    "baseline law",
    [
        Field("gamma", doc="cross-term weight [1/(m s)]"),
        Field("omega", doc="1 / T_f of the r_d filter [1/s]"),
        Field("u_min", doc="speed guard [m/s]"),
    ],
)
LAYOUT = layout_for("baseline", BLOCK)
_L = BLOCK.at(LAW0)

STATES = COMMON_STATES + ("r_f",)
SIGNALS = COMMON_SIGNALS + ("r_d", "beta_u")
_S = slots("baseline", SIGNALS)

#: What :func:`baseline_law` returns (alpha_r is r_f).
BaselineOut = namedtuple(
    "BaselineOut",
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
        "r_d",
        "beta_u",
        "c_c",
        "alpha_dot",
    ),
)


@jit()
def baseline_law(t, x, p, out):
    """The baseline law (module docstring); writes the law-state derivatives into out[6:12]
    and returns a :data:`BaselineOut`.

    Parameters
    ----------
    t : float
        Time [s].
    x : numpy.ndarray
        Augmented state, :data:`STATES` order (plant states in SI, s [m], the unused gain
        states, r_f [rad/s]).
    p : numpy.ndarray
        Parameter vector of :data:`LAYOUT`.
    out : numpy.ndarray
        Output: entries 6..11 receive d/dt of s, zeros for the four fixed gains, and
        d r_f/dt (the closed loop's dx, or the signal vector used as scratch).
    """
    k = coefficients_kernel(p, MODEL0)
    m, Y_vv, X_uu, N_rr, N_vv = k.m, k.Y_vv, k.X_uu, k.N_rr, k.N_vv
    Y_ur, N_ur, Y_uv, N_uv, N_uudr = k.Y_ur, k.N_ur, k.Y_uv, k.N_uv, k.N_uudr
    m_u, m_v, I_r = k.m_u, k.m_v, k.I_r
    u, v, r = x[3], x[4], x[5]
    k1, k2, ku, k3 = p[G.K_s0], p[G.K_psi0], p[G.K_u0], p[G.K_r0]
    u_min = p[_L.u_min]
    x_e, y_e, psi_e, pes, c_c, s_dot, alpha, alpha_dot, psi_bar, U = guidance(t, x, p, k1, True)
    U2 = max(U * U, u_min * u_min)
    a_ur = (m - Y_ur) / m_v
    D = 1.0 - a_ur * u * u / U2
    if D < 0.05:
        D = 0.05
    # constant speed (u_dot = 0), no rudder force in sway:
    # psi_bar_dot = D r + u (Y_uv u v + Y_vv v|v|) / (m_v U^2) - c_c s_dot - alpha_dot
    g = u * (Y_uv * u * v + Y_vv * v * abs(v)) / (m_v * U2)
    cross = p[_L.gamma] * U * y_e * cross_factor(psi_bar, alpha)
    r_d = (-k2 * psi_bar - cross - g + c_c * s_dot + alpha_dot) / D
    r_f = x[I_LAW]
    r_f_dot = p[_L.omega] * (r_d - r_f)
    r_e = r - r_f
    ue = max(u, u_min)
    f_r = (N_vv * v * abs(v) + N_rr * r * abs(r) + N_ur * u * r + N_uv * u * v) / I_r
    dr_cmd = (-k3 * r_e - f_r + r_f_dot - D * psi_bar) / (N_uudr * ue * ue / I_r)
    u_e = u - p[G.u_d]
    T_cmd = -X_uu * u * abs(u) - m_u * ku * u_e
    out[IS] = s_dot
    out[IKS] = 0.0
    out[IKPSI] = 0.0
    out[IKU] = 0.0
    out[IKR] = 0.0
    out[I_LAW] = r_f_dot
    beta = beta_coefficient_kernel(u, v, k)
    return BaselineOut(
        T_cmd,
        dr_cmd,
        x_e,
        y_e,
        psi_e,
        pes,
        alpha,
        psi_bar,
        u_e,
        r_e,
        r_f,
        s_dot,
        beta,
        r_d,
        D,
        c_c,
        alpha_dot,
    )


@jit()
def rhs(t, x, p, dx):
    """The compiled right-hand side of the baseline's closed loop.

    Parameters
    ----------
    t : float
        Time [s].
    x : numpy.ndarray
        Augmented state, :data:`STATES` order.
    p : numpy.ndarray
        Parameter vector of :data:`LAYOUT`.
    dx : numpy.ndarray
        Output: d/dt of every state (the plant's by (3.1)-(3.4) with saturated commands).
    """
    r = baseline_law(t, x, p, dx)
    models.plant_rhs(x, r.T_cmd, r.delta_r_cmd, p, PL0, dx)


@jit()
def _write_signals(out, r, x, p):
    """Write every :data:`SIGNALS` entry from the law's returned tuple, the state and the
    parameters (the applied commands are the saturated ones)."""
    T, dr = models.saturate(r.T_cmd, r.delta_r_cmd, p, PL0)
    common_out(out, T, dr, r, x)
    out[_S.r_d] = r.r_d
    out[_S.beta_u] = r.beta_u


@jit()
def signals(t, x, p, out):
    """The compiled :data:`SIGNALS` of the baseline's closed loop.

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
    # out doubles as the scratch for the law-state derivatives (slots 6-11), all of which
    # _write_signals overwrites: no allocation per sample.
    _write_signals(out, baseline_law(t, x, p, out), x, p)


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
    r = baseline_law(t, x, p, dx)
    models.plant_rhs(x, r.T_cmd, r.delta_r_cmd, p, PL0, dx)
    _write_signals(out, r, x, p)


assert len(SIGNALS) >= len(STATES)  # the signals' out doubles as derivative scratch

#: The law kernel (what :mod:`auvlib.control.disturbed` wraps).
KERNEL = baseline_law
