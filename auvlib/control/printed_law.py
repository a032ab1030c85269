"""The path-following law of sec. 3.6 exactly as printed, errors included (for the book).

- virtual target (3.15) s_dot = U cos(alpha) + K_s x_e, approach angle (3.17) with its ramp;
- alpha_r by (3.38) (K_1 = K_psi, errata 11), used in r_e = r - alpha_r and fed to the (3.39)
  high-pass filter, whose output y = C h + alpha_r stands for alpha_r_dot;
- T and delta_r from (3.30) and (3.36) solved together (a 2x2 linear system with F1-F9 as
  printed: F3 = v / (beta U^2 m - X_udot), F5 = (m + X_vr)/(m - X_udot),
  F6 = -K_ue u_e - X_uu/(m - X_udot) - ...);
- gains by (3.40) as printed (line 1 decays K_ue, line 4 integrates s^2), from sec. 3.7's
  zeros; beta by (3.41) (the (3.24) form has an undefined Y_udot, errata 2).

``fixes`` repairs chosen errata one at a time (:data:`FIXES`; :data:`FIX_NAMES` adds F5 and F6
alone and the equation numbers 3.22, 3.30, 3.40); F1-F9 are recorded as signals; the builder is
:func:`auvlib.control.path_following.thesis_as_printed`. Law states: h_1, h_2 (the (3.39) filter).
"""

from __future__ import annotations

import math
from collections import namedtuple
from dataclasses import dataclass

import numpy as np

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
    guidance,
    layout_for,
)

__all__ = [
    "ThesisGains",
    "FIX_F3",
    "FIX_F5",
    "FIX_F6",
    "FIX_F5_F6",
    "FIX_GAIN_LAW",
    "FIXES",
    "FIX_NAMES",
    "FIX_REPAIRS",
    "fix_bits",
    "BLOCK",
    "LAYOUT",
    "STATES",
    "SIGNALS",
    "F_NAMES",
    "ThesisOut",
    "thesis_law",
    "rhs",
    "signals",
    "rhs_signals",
    "hp_filter_339",
    "filtered_differentiator",
    "check_rates",
    "KERNEL",
]


def check_rates(obj) -> None:
    """Validate and store the 4-tuples ``sigma`` and ``alpha_gain`` of a gains dataclass.

    Parameters
    ----------
    obj : dataclass
        A frozen gains dataclass with fields ``sigma`` and ``alpha_gain``.
    """
    for name in ("sigma", "alpha_gain"):
        raw = getattr(obj, name)
        try:
            vals = tuple(raw)
        except TypeError:
            raise TypeError(f"{name} must be 4 numbers >= 0 [1/s], got {raw!r}") from None
        if len(vals) != 4:
            raise ValueError(f"{name} must be 4 numbers >= 0 [1/s], got {raw!r}")
        vals = tuple(validate.nonnegative(f"{name}[{i}]", x) for i, x in enumerate(vals))
        object.__setattr__(obj, name, vals)


@dataclass(frozen=True)
class ThesisGains:
    """Settings of the printed law. sigma/alpha_gain are Table 3.3; the initial gains are
    sec. 3.7's zeros. theta_a, k_delta and tau are not printed anywhere in the thesis: we take
    ISR's Medusa values theta_a = 0.5 rad, k_delta = 1 1/m (sources.md) and tau = 1 s.

    Parameters
    ----------
    u_d : desired surge speed [m/s], > 0 (sec. 3.7: 1)
    theta_a, k_delta, tau : approach angle (3.17): [rad] in (0, pi/2], [1/m] > 0, [s] >= 0
    K_s0, K_psi0, K_u0, K_r0 : initial gains [1/s], >= 0 (sec. 3.7: all 0)
    sigma : (sigma_1..4) of (3.40), Table 3.3 [1/s], >= 0
    alpha_gain : (alpha_1..4) of (3.40), Table 3.3, >= 0
    adapt : gains evolve by (3.40)
    hp_a1, hp_a2 : the (3.39) filter's printed coefficients 8.85 and 39.47
    """

    u_d: float = 1.0
    theta_a: float = 0.5
    k_delta: float = 1.0
    tau: float = 1.0
    K_s0: float = 0.0
    K_psi0: float = 0.0
    K_u0: float = 0.0
    K_r0: float = 0.0
    sigma: tuple = (0.01, 0.04, 0.01, 0.04)
    alpha_gain: tuple = (0.02, 0.08, 0.08, 0.4)
    adapt: bool = True
    hp_a1: float = 8.85
    hp_a2: float = 39.47

    def __post_init__(self):
        units = {"u_d": "m/s", "k_delta": "1/m", "hp_a1": "rad/s", "hp_a2": "rad^2/s^2"}
        for n, unit in units.items():
            object.__setattr__(self, n, validate.positive(n, getattr(self, n), unit))
        for n in ("tau", "K_s0", "K_psi0", "K_u0", "K_r0"):
            unit = "s" if n == "tau" else "1/s"
            object.__setattr__(self, n, validate.nonnegative(n, getattr(self, n), unit))
        object.__setattr__(
            self,
            "theta_a",
            validate.real("theta_a", self.theta_a, 0.0, math.pi / 2, lo_open=True, unit="rad"),
        )
        object.__setattr__(self, "adapt", validate.flag("adapt", self.adapt))
        check_rates(self)


# Bits of the ``fixes`` field: which errata to repair.
FIX_F3 = 1  # errata 5: F3 = v / (beta U^2 (m - X_udot))
FIX_F5 = 2  # errata 6, first half: F5 = (m+X_vr)/(m-X_udot) v F2
FIX_GAIN_LAW = 4  # errata 8: (3.40) line 1 decays K_psi, line 4 uses x_e^2
FIX_F6 = 8  # errata 6, second half: F6 with X_uu u^2/(m - X_udot)
FIX_F5_F6 = FIX_F5 | FIX_F6  # errata 6 whole: both of (3.30)'s slips
#: The three errata fixes (what the notebooks' variants table combines).
FIXES = {"F3": FIX_F3, "F5_F6": FIX_F5_F6, "gain_law": FIX_GAIN_LAW}
#: Every accepted fix name: the errata names of :data:`FIXES`, F5 and F6 alone, and the
#: equation numbers where each slip is printed ("3.22": F3 under (3.22); "3.30": F5 and F6
#: under (3.30); "3.40": the gain law).
FIX_NAMES = {
    **FIXES,
    "F5": FIX_F5,
    "F6": FIX_F6,
    "3.22": FIX_F3,
    "3.30": FIX_F5_F6,
    "3.40": FIX_GAIN_LAW,
}
#: What each fix name repairs (one line each, for the CLI and the tables).
FIX_REPAIRS = {
    "F3": "errata 5: F3 of (3.22) reads v / (beta U^2 (m - X_udot)) (the parentheses)",
    "F5": "errata 6: F5 of (3.30) reads (m + X_vr)/(m - X_udot) v F2 (the factor v F2)",
    "F6": "errata 6: F6 of (3.30) has X_uu u^2/(m - X_udot) (the factor u^2)",
    "F5_F6": "errata 6: F5 of (3.30) gets its factor v F2 and F6 its factor u^2",
    "gain_law": "errata 8: (3.40) line 1 leaks K_psi (not K_ue), line 4 integrates x_e^2 (not s^2)",
}
FIX_REPAIRS.update({"3.22": FIX_REPAIRS["F3"], "3.30": FIX_REPAIRS["F5_F6"]})
FIX_REPAIRS["3.40"] = FIX_REPAIRS["gain_law"]


def fix_bits(names) -> int:
    """The ``fixes`` bit field of a sequence of fix names (:data:`FIX_NAMES`).

    Parameters
    ----------
    names : sequence of str
        Names from :data:`FIX_NAMES`, e.g. ("3.30", "3.40") or ("F3", "F5_F6").

    Returns
    -------
    int
        The OR of their bits (0 for none).
    """
    if isinstance(names, str):
        raise TypeError(f"fixes must be a sequence of names from {tuple(FIX_NAMES)}, got {names!r}")
    bits = 0
    for n in names:
        bits |= FIX_NAMES[validate.choice("fixes", n, tuple(FIX_NAMES))]
    return bits


#: The printed law's own block.
BLOCK = Block(
    "printed law",
    [
        Field("sigma", 4, "leakage rates sigma_1..4 of (3.40) [1/s] (order K_psi, K_u, K_r, K_s)"),
        Field("alpha_gain", 4, "adaptation rates alpha_1..4 of (3.40)"),
        Field("adapt", doc="1.0: gains adapt by (3.40); 0.0: fixed at their initial values"),
        Field("fixes", doc="bit flags of errata repaired (FIX_*)", default=0.0),
        Field("hp_a1", doc="(3.39) filter: 8.85"),
        Field("hp_a2", doc="(3.39) filter: 39.47"),
    ],
)
LAYOUT = layout_for("thesis", BLOCK)
_L = BLOCK.at(LAW0)

STATES = COMMON_STATES + ("h_1", "h_2")
#: F1..F9 are the printed (or, with ``fixes``, repaired) coefficients of (3.22), (3.30) and
#: (3.36), recorded so that each can be checked on its own.
F_NAMES = ("F1", "F2", "F3", "F4", "F5", "F6", "F7", "F8", "F9")
SIGNALS = COMMON_SIGNALS + ("alpha_r_dot", "alpha_r_322", "det") + F_NAMES
_S = slots("thesis", SIGNALS)

#: What :func:`thesis_law` returns.
ThesisOut = namedtuple(
    "ThesisOut",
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
        "alpha_r_dot",
        "alpha_r_322",
        "det",
        "c_c",
        "alpha_dot",
    )
    + F_NAMES,
)


@jit()
def _adapt_printed(p, e_psi, e_u, e_r, x_e, s, K_psi, K_u, K_r, K_s, fixed):
    """(3.40) as printed (fixed False) or with errata 8's two slips repaired (fixed True);
    returns (dK_s, dK_psi, dK_u, dK_r)/dt.

    Printed: dK_psi = -sigma_1 K_ue + alpha_1 psi_bar^2, dK_ue = -sigma_2 K_ue + alpha_2 u_e^2,
    dK_re = -sigma_3 K_re + alpha_3 r_e^2, dK_s = -sigma_4 K_s + alpha_4 s^2.
    """
    if p[_L.adapt] == 0.0:
        return 0.0, 0.0, 0.0, 0.0
    sg = p[_L.sigma : _L.sigma + 4]
    al = p[_L.alpha_gain : _L.alpha_gain + 4]
    if fixed:
        d_psi = -sg[0] * K_psi + al[0] * e_psi * e_psi
        d_s = -sg[3] * K_s + al[3] * x_e * x_e
    else:
        d_psi = -sg[0] * K_u + al[0] * e_psi * e_psi
        d_s = -sg[3] * K_s + al[3] * s * s
    d_u = -sg[1] * K_u + al[1] * e_u * e_u
    d_r = -sg[2] * K_r + al[2] * e_r * e_r
    return d_s, d_psi, d_u, d_r


@jit()
def thesis_law(t, x, p, out):
    """The printed law; writes the derivatives of the law states into out[6:13] and returns a
    :data:`ThesisOut` (the commands and what the signals need).

    Parameters
    ----------
    t : float
        Time [s].
    x : numpy.ndarray
        Augmented state, :data:`STATES` order (plant states in SI, s [m], gains [1/s], the
        (3.39) filter states h_1, h_2).
    p : numpy.ndarray
        Parameter vector of :data:`LAYOUT`.
    out : numpy.ndarray
        Output: entries 6..12 receive d/dt of s, the four gains and h_1, h_2 (the closed loop's
        dx, or the signal vector used as scratch).
    """
    k = coefficients_kernel(p, MODEL0)
    m, X_udot = k.m, k.X_udot
    X_uu, Y_vv, N_rr, N_vv = k.X_uu, k.Y_vv, k.N_rr, k.N_vv
    X_vr, N_ur, Y_uv, N_uv = k.X_vr, k.N_ur, k.Y_uv, k.N_uv
    Y_uudr, N_uudr = k.Y_uudr, k.N_uudr
    m_u, m_v, I_r = k.m_u, k.m_v, k.I_r
    u, v, r = x[3], x[4], x[5]
    K_s, K_psi, K_u, K_r = x[IKS], x[IKPSI], x[IKU], x[IKR]
    fixes = int(p[_L.fixes])
    x_e, y_e, psi_e, pes, c_c, s_dot, alpha, alpha_dot, psi_bar, U = guidance(t, x, p, K_s, False)
    U2 = U * U
    beta = beta_coefficient_kernel(u, v, k)  # (3.41); (3.24)'s m - Y_udot is undefined
    a_vr = (m + X_vr) / m_u
    u_e = u - p[G.u_d]
    bU2 = beta * U2
    F1 = (
        -K_psi * psi_bar / beta
        - u / bU2 * (Y_uv / m_v * u * v + Y_vv / m_v * abs(v) * v)
        + v / bU2 * (X_uu / m_u * u * u)
        + (c_c * s_dot + alpha_dot) / beta
    )
    F2 = -u / bU2 * Y_uudr * u * u / m_v
    if fixes & FIX_F3:
        F3 = v / (bU2 * m_u)
    else:
        F3 = v / (bU2 * m - X_udot)  # as printed: v / (beta U^2 m - X_udot)
    F4 = 1.0 / m_u + a_vr * v * F3
    if fixes & FIX_F5:
        F5 = a_vr * v * F2
    else:
        F5 = a_vr  # as printed: (m + X_vr)/(m - X_udot)
    if fixes & FIX_F6:
        F6 = -K_u * u_e - X_uu / m_u * u * u - a_vr * v * F1
    else:
        F6 = -K_u * u_e - X_uu / m_u - a_vr * v * F1  # as printed: X_uu/(m - X_udot), no u^2
    n_r = N_rr / I_r * abs(r) + N_ur / I_r * u
    F7 = F3 * n_r - K_r * F3
    F8 = N_uudr * u * u / I_r + F2 * n_r - K_r * F2
    F9 = (
        K_r * (F1 - r)
        - beta * psi_bar
        - a_vr * u_e * v
        - n_r * F1
        - N_uv / I_r * u * v
        - N_vv / I_r * abs(v) * v
    )
    # (3.38), K_1 = K_psi (errata 11)
    alpha_r = (
        -K_psi * psi_bar / beta
        - u / bU2 * (Y_uv / m_v * u * v + Y_vv / m_v * abs(v) * v)
        - K_u * u_e * v / bU2
        + c_c * s_dot / beta
        + alpha_dot / beta
    )
    # (3.39): x' = A x + B alpha_r, y = C x + alpha_r, the "differentiator" of alpha_r
    a1 = p[_L.hp_a1]
    a2 = p[_L.hp_a2]
    h1, h2 = x[I_LAW], x[I_LAW + 1]
    alpha_r_dot = -a1 * h1 - a2 * h2 + alpha_r
    # Solve (3.30) F4 T + F5 dr = F6 and (3.36) F7 T + F8 dr = F9 + alpha_r_dot.
    rhs2 = F9 + alpha_r_dot
    det = F4 * F8 - F5 * F7
    T_cmd = (F6 * F8 - F5 * rhs2) / det
    dr_cmd = (F4 * rhs2 - F7 * F6) / det
    r_e = r - alpha_r
    d_s, d_psi, d_u, d_r = _adapt_printed(
        p, psi_bar, u_e, r_e, x_e, x[IS], K_psi, K_u, K_r, K_s, (fixes & FIX_GAIN_LAW) != 0
    )
    out[IS] = s_dot
    out[IKS] = d_s
    out[IKPSI] = d_psi
    out[IKU] = d_u
    out[IKR] = d_r
    out[I_LAW] = -a1 * h1 - a2 * h2 + alpha_r
    out[I_LAW + 1] = h1
    alpha_r_322 = F1 + F2 * dr_cmd + F3 * T_cmd
    return ThesisOut(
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
        alpha_r,
        s_dot,
        beta,
        alpha_r_dot,
        alpha_r_322,
        det,
        c_c,
        alpha_dot,
        F1,
        F2,
        F3,
        F4,
        F5,
        F6,
        F7,
        F8,
        F9,
    )


@jit()
def rhs(t, x, p, dx):
    """The compiled right-hand side of the printed law's closed loop.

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
    r = thesis_law(t, x, p, dx)
    models.plant_rhs(x, r.T_cmd, r.delta_r_cmd, p, PL0, dx)


@jit()
def _write_signals(out, r, x, p):
    """Write every :data:`SIGNALS` entry from the law's returned tuple, the state and the
    parameters (the applied commands are the saturated ones)."""
    T, dr = models.saturate(r.T_cmd, r.delta_r_cmd, p, PL0)
    common_out(out, T, dr, r, x)
    out[_S.alpha_r_dot] = r.alpha_r_dot
    out[_S.alpha_r_322] = r.alpha_r_322
    out[_S.det] = r.det
    out[_S.F1] = r.F1
    out[_S.F2] = r.F2
    out[_S.F3] = r.F3
    out[_S.F4] = r.F4
    out[_S.F5] = r.F5
    out[_S.F6] = r.F6
    out[_S.F7] = r.F7
    out[_S.F8] = r.F8
    out[_S.F9] = r.F9


@jit()
def signals(t, x, p, out):
    """The compiled :data:`SIGNALS` of the printed law's closed loop.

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
    # out doubles as the scratch for the law-state derivatives (slots 6-12), all of which
    # _write_signals overwrites: no allocation per sample.
    _write_signals(out, thesis_law(t, x, p, out), x, p)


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
    r = thesis_law(t, x, p, dx)
    models.plant_rhs(x, r.T_cmd, r.delta_r_cmd, p, PL0, dx)
    _write_signals(out, r, x, p)


def hp_filter_339(a1: float = 8.85, a2: float = 39.47):
    """The (3.39) filter as printed: (A, B, C, D) of x' = A x + B u, y = C x + D u.

    A = [[-a1, -a2], [1, 0]], B = [1, 0]^T, C = [-a1, -a2], D = 1, i.e. H(s) = s^2 / (s^2 +
    a1 s + a2): a 2nd-order high-pass (scipy.signal.butter(2, 2 pi, 'high', analog=True) has
    a1 = sqrt(2) 2 pi = 8.8858, a2 = (2 pi)^2 = 39.478). Below its corner it is ~ s^2 / a2, a
    scaled second derivative with +180 deg phase, not the s of a differentiator (errata 10).

    Parameters
    ----------
    a1 : float
        Coefficient of s in the denominator [rad/s], > 0 (printed 8.85).
    a2 : float
        Constant of the denominator [rad^2/s^2], > 0 (printed 39.47).

    Returns
    -------
    tuple of numpy.ndarray
        (A, B, C, D).
    """
    a1 = validate.positive("a1", a1, "rad/s")
    a2 = validate.positive("a2", a2, "rad^2/s^2")
    A = np.array([[-a1, -a2], [1.0, 0.0]])
    return A, np.array([[1.0], [0.0]]), np.array([[-a1, -a2]]), np.array([[1.0]])


def filtered_differentiator(omega_c: float = 2.0 * math.pi):
    """Transfer function of a true filtered differentiator omega_c s / (s + omega_c): ~ s below
    omega_c (what (3.39) was meant to be, errata 10).

    Parameters
    ----------
    omega_c : float
        Corner frequency [rad/s], > 0.

    Returns
    -------
    tuple of numpy.ndarray
        (num, den) polynomial coefficients.
    """
    omega_c = validate.positive("omega_c", omega_c, "rad/s")
    return np.array([omega_c, 0.0]), np.array([1.0, omega_c])


assert len(SIGNALS) >= len(STATES)  # the signals' out doubles as derivative scratch

#: The law kernel (what :mod:`auvlib.control.disturbed` wraps).
KERNEL = thesis_law
