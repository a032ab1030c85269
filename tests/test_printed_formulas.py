"""Each formula the library implements "as printed" in the thesis, checked on its own.

For every equation of sec. 3.6 that :mod:`auvlib.control.printed_law` implements as printed
(and for the baseline's formulas in :mod:`auvlib.control.baseline_law`), the library's compiled
signals and right-hand side are evaluated on sampled states and compared with a transcription
written here, independently, from the thesis text (the printed line is quoted above each one).
The fixed forms of the errata are checked the same way, each fix alone, so that a silent "fix"
of any one printed formula, or a fix that repairs more (or less) than it says, fails this suite.

The last tests recompute the outcomes of the printed-variants table of
notebooks/03_path_following.ipynb through the library.
"""

import math

import numpy as np
import pytest

from auvlib import lyapunov as ly
from auvlib import paths
from auvlib.control import path_following as pf
from auvlib.control import printed_law as pl
from auvlib.control.guidance import IKPSI, IKR, IKS, IKU, IS
from auvlib.derivations.path_following import sampling_box
from auvlib.models import ActuatorLimits
from auvlib.params import INFANTE
from auvlib.sim import simulate

R = 50.0
CIRCLE = paths.Circle(radius=R)
T_CHECK = 1.0  # s: inside the (3.17) ramp, so its time derivative is exercised
N = 2000
RTOL = 1e-9

# Table 3.2 coefficients, read from the parameter set (not from the library's kernels)
c = INFANTE
m, I_z = c.m, c.I_z
X_udot, Y_vdot, N_rdot = c.X_udot, c.Y_vdot, c.N_rdot
X_uu, Y_vv, N_rr, N_vv = c.X_uu, c.Y_vv, c.N_rr, c.N_vv
X_vr, Y_ur, N_ur, Y_uv, N_uv = c.X_vr, c.Y_ur, c.N_ur, c.Y_uv, c.N_uv
Y_uudr, N_uudr = c.Y_uudr, c.N_uudr

# (order of the gains in ThesisGains.sigma / alpha_gain: K_psi, K_u, K_r, K_s). Table 3.3 has
# alpha_2 = alpha_3 and sigma_1 = sigma_3: distinct rates here, so that a line of (3.40) that
# reads another line's rate cannot pass
GAINS = pf.ThesisGains(sigma=(0.011, 0.043, 0.017, 0.029), alpha_gain=(0.023, 0.081, 0.067, 0.41))
SIG, ALP = GAINS.sigma, GAINS.alpha_gain

VARIANTS = {
    "printed": (),
    "F3": ("F3",),
    "F5": ("F5",),
    "F6": ("F6",),
    "gain_law": ("gain_law",),
    "3.30": ("3.30",),
    "all": ("3.22", "3.30", "3.40"),
}


def wrap(a):
    return (a + np.pi) % (2 * np.pi) - np.pi


def states():
    lo, hi = sampling_box("thesis", CIRCLE)
    return ly.sample_box(lo, hi, N, seed=11)


def transcription(X, t, fixed=frozenset()):
    """The thesis's sec. 3.6 formulas, written out from the text (``fixed``: names among F3,
    F5, F6, gain_law whose erratum fix to apply instead of the printed line)."""
    x, y, psi, u, v, r = X[:, :6].T
    s = X[:, IS]
    K_s, K_psi, K_ue, K_re = X[:, IKS], X[:, IKPSI], X[:, IKU], X[:, IKR]
    h1, h2 = X[:, 11], X[:, 12]
    g = GAINS
    # the path: circle of radius R about the origin, counter-clockwise, s = 0 at (0, -R)
    psi_d = s / R
    xd, yd = R * np.sin(psi_d), -R * np.cos(psi_d)
    c_c = np.full_like(s, 1.0 / R)
    # (3.5)-(3.9): the S-F errors; beta_s the sideslip
    x_e = np.cos(psi_d) * (x - xd) + np.sin(psi_d) * (y - yd)
    y_e = -np.sin(psi_d) * (x - xd) + np.cos(psi_d) * (y - yd)
    psi_e_star = wrap(psi - psi_d + np.arctan2(v, u))
    U2 = u**2 + v**2
    U = np.sqrt(U2)
    # (3.17): alpha = -(1 - e^{-t/tau}) theta_a tanh(k_delta y_e)
    ramp = 1.0 - math.exp(-t / g.tau)
    alpha = -ramp * g.theta_a * np.tanh(g.k_delta * y_e)
    # (3.15): s_dot = U cos(alpha) + k_s x_e
    s_dot = U * np.cos(alpha) + K_s * x_e
    # (3.10): y_e_dot = U sin(psi_e*) - s_dot c_c x_e; alpha_dot by the chain rule of (3.17)
    y_e_dot = U * np.sin(psi_e_star) - s_dot * c_c * x_e
    alpha_dot = -ramp * g.theta_a * g.k_delta / np.cosh(g.k_delta * y_e) ** 2 * y_e_dot - math.exp(
        -t / g.tau
    ) / g.tau * g.theta_a * np.tanh(g.k_delta * y_e)
    psi_bar = wrap(psi_e_star - alpha)
    # (3.41): beta = 1 - u^2/U^2 (m - Y_ur)/(m - Y_vdot) - v^2/U^2 (m + X_vr)/(m - X_udot)
    beta = 1 - u**2 / U2 * (m - Y_ur) / (m - Y_vdot) - v**2 / U2 * (m + X_vr) / (m - X_udot)
    u_e = u - g.u_d  # (3.25)
    bU2 = beta * U2
    # F1 = -K psi_bar/beta - u/(beta U^2) (Y_uv/(m - Y_vdot) u v + Y_vv/(m - Y_vdot) |v| v)
    #      + v/(beta U^2) (X_uu/(m - X_udot) u^2) + (c_c s_dot + alpha_dot)/beta
    F1 = (
        -K_psi * psi_bar / beta
        - u / bU2 * (Y_uv / (m - Y_vdot) * u * v + Y_vv / (m - Y_vdot) * np.abs(v) * v)
        + v / bU2 * (X_uu / (m - X_udot) * u**2)
        + (c_c * s_dot + alpha_dot) / beta
    )
    # F2 = -u/(beta U^2) Y_uudr u^2/(m - Y_vdot)
    F2 = -u / bU2 * Y_uudr * u**2 / (m - Y_vdot)
    if "F3" in fixed:  # errata 5: v / (beta U^2 (m - X_udot))
        F3 = v / (bU2 * (m - X_udot))
    else:  # printed: F3 = v / (beta U^2 m - X_udot)
        F3 = v / (beta * U2 * m - X_udot)
    # F4 = 1/(m - X_udot) + (m + X_vr)/(m - X_udot) v F3
    a_vr = (m + X_vr) / (m - X_udot)
    F4 = 1 / (m - X_udot) + a_vr * v * F3
    if "F5" in fixed:  # errata 6: (m + X_vr)/(m - X_udot) v F2
        F5 = a_vr * v * F2
    else:  # printed: F5 = (m + X_vr)/(m - X_udot)
        F5 = (m + X_vr) / (m - X_udot) + 0 * v
    if "F6" in fixed:  # errata 6: the u^2 of X_uu u^2
        F6 = -K_ue * u_e - X_uu / (m - X_udot) * u**2 - a_vr * v * F1
    else:  # printed: F6 = -K_ue u_e - X_uu/(m - X_udot) - ((m + X_vr)/(m - X_udot)) v F1
        F6 = -K_ue * u_e - X_uu / (m - X_udot) - (m + X_vr) / (m - X_udot) * v * F1
    # n_r = N_rr/(I_z - N_rdot) |r| + N_ur/(I_z - N_rdot) u
    n_r = N_rr / (I_z - N_rdot) * np.abs(r) + N_ur / (I_z - N_rdot) * u
    # F7 = F3 (N_rr/(I_z - N_rdot) |r| + N_ur/(I_z - N_rdot) u) - K_re F3
    F7 = F3 * n_r - K_re * F3
    # F8 = N_uudr u^2/(I_z - N_rdot) + F2 (...) - K_re F2
    F8 = N_uudr * u**2 / (I_z - N_rdot) + F2 * n_r - K_re * F2
    # F9 = K_re (F1 - r) - beta psi_bar - ((m + X_vr)/(m - X_udot)) u_e v - (...) F1
    #      - N_uv/(I_z - N_rdot) u v - N_vv/(I_z - N_rdot) |v| v
    F9 = (
        K_re * (F1 - r)
        - beta * psi_bar
        - a_vr * u_e * v
        - n_r * F1
        - N_uv / (I_z - N_rdot) * u * v
        - N_vv / (I_z - N_rdot) * np.abs(v) * v
    )
    # (3.38), with K_1 = K_psi (errata 11):
    # alpha_r = -K_1 psi_bar/beta - u/(beta U^2)(Y_uv/(m - Y_vdot) u v + Y_vv/(m - Y_vdot) |v| v)
    #           - K_ue u_e v/(beta U^2) + c_c s_dot/beta + alpha_dot/beta
    alpha_r = (
        -K_psi * psi_bar / beta
        - u / bU2 * (Y_uv / (m - Y_vdot) * u * v + Y_vv / (m - Y_vdot) * np.abs(v) * v)
        - K_ue * u_e * v / bU2
        + c_c * s_dot / beta
        + alpha_dot / beta
    )
    # (3.39): x' = [[-8.85, -39.47], [1, 0]] x + [1, 0]^T u, y = [-8.85, -39.47] x + u, u = alpha_r
    h1_dot = -8.85 * h1 - 39.47 * h2 + alpha_r
    h2_dot = h1
    alpha_r_dot = -8.85 * h1 - 39.47 * h2 + alpha_r
    # (3.30) T = F6/F4 - (F5/F4) delta_r and (3.36) T F7 + delta_r F8 - alpha_r_dot = F9, solved
    A = np.stack([np.stack([F4, F5], -1), np.stack([F7, F8], -1)], -2)
    b = np.stack([F6, F9 + alpha_r_dot], -1)
    with np.errstate(all="ignore"):
        cond = np.linalg.cond(A)
    sol = np.linalg.solve(A, b[..., None])[..., 0]
    T, delta_r = sol[:, 0], sol[:, 1]
    r_e = r - alpha_r
    # (3.40) printed:
    #   K_psi' = -sigma_1 K_ue + alpha_1 psi_bar^2     K_ue' = -sigma_2 K_ue + alpha_2 u_e^2
    #   K_re'  = -sigma_3 K_re + alpha_3 r_e^2         K_s'  = -sigma_4 K_s + alpha_4 s^2
    if "gain_law" in fixed:  # errata 8: line 1 leaks K_psi, line 4 drives K_s with x_e^2
        dK_psi = -SIG[0] * K_psi + ALP[0] * psi_bar**2
        dK_s = -SIG[3] * K_s + ALP[3] * x_e**2
    else:
        dK_psi = -SIG[0] * K_ue + ALP[0] * psi_bar**2
        dK_s = -SIG[3] * K_s + ALP[3] * s**2
    dK_ue = -SIG[1] * K_ue + ALP[1] * u_e**2
    dK_re = -SIG[2] * K_re + ALP[2] * r_e**2
    return {
        "x_e": x_e,
        "y_e": y_e,
        "alpha": alpha,
        "alpha_dot": alpha_dot,
        "s_dot": s_dot,
        "psi_bar": psi_bar,
        "beta": beta,
        "u_e": u_e,
        **{f"F{i}": F for i, F in enumerate((F1, F2, F3, F4, F5, F6, F7, F8, F9), start=1)},
        "alpha_r": alpha_r,
        "alpha_r_dot": alpha_r_dot,
        "h_1_dot": h1_dot,
        "h_2_dot": h2_dot,
        "T_cmd": T,
        "delta_r_cmd": delta_r,
        "r_e": r_e,
        "alpha_r_322": F1 + F2 * delta_r + F3 * T,  # (3.22) with the commands
        "K_psi_dot": dK_psi,
        "K_u_dot": dK_ue,
        "K_r_dot": dK_re,
        "K_s_dot": dK_s,
        "cond": cond,
    }


SIGNAL_NAMES = (
    "x_e", "y_e", "alpha", "alpha_dot", "s_dot", "psi_bar", "beta", "u_e",
    *pl.F_NAMES, "alpha_r", "alpha_r_dot", "T_cmd", "delta_r_cmd", "r_e", "alpha_r_322",
)  # fmt: skip
RATES = {"K_psi_dot": IKPSI, "K_u_dot": IKU, "K_r_dot": IKR, "K_s_dot": IKS, "h_1_dot": 11}
RATES["h_2_dot"] = 12
_CACHE = {}


def library(variant):
    """The library's signals and gain/filter rates on the sampled states, for one variant."""
    if variant not in _CACHE:
        loop = pf.thesis_as_printed(
            CIRCLE, GAINS, limits=ActuatorLimits.unlimited(), fixes=VARIANTS[variant]
        )
        X = states()
        out = dict(ly.loop_signals(loop, SIGNAL_NAMES)(T_CHECK, X))
        dX = ly.loop_field(loop)(T_CHECK, X)
        out.update({k: dX[:, j] for k, j in RATES.items()})
        _CACHE[variant] = (X, out)
    return _CACHE[variant]


def fixed_names(variant):
    names = set()
    for f in VARIANTS[variant]:
        bits = pl.FIX_NAMES[f]
        names |= {n for n in ("F3", "F5", "F6", "gain_law") if bits & pl.FIX_NAMES[n]}
    return frozenset(names)


def rel_err(a, b):
    return np.abs(a - b) / (np.abs(a) + np.abs(b) + 1e-300)


FORMULAS = [
    *("x_e", "y_e", "alpha", "alpha_dot", "s_dot", "psi_bar", "beta", "u_e"),
    *pl.F_NAMES,
    *("alpha_r", "alpha_r_dot", "h_1_dot", "h_2_dot", "T_cmd", "delta_r_cmd", "r_e"),
    *("alpha_r_322", "K_psi_dot", "K_u_dot", "K_r_dot", "K_s_dot"),
]


@pytest.mark.parametrize("variant", list(VARIANTS))
@pytest.mark.parametrize("name", FORMULAS)
def test_printed_formula_matches_the_thesis(name, variant):
    X, lib = library(variant)
    ref = transcription(X, T_CHECK, fixed_names(variant))
    a, b = lib[name], ref[name]
    if name == "psi_bar":
        a, b = np.cos(a) + 2 * np.sin(a), np.cos(b) + 2 * np.sin(b)  # modulo 2 pi
    keep = np.ones(len(a), bool)
    tol = RTOL
    if name in ("T_cmd", "delta_r_cmd", "alpha_r_322"):
        # the library solves the 2x2 system by Cramer's rule, the test by LU: they agree to
        # the system's condition number times eps
        keep = ref["cond"] < 1e6
        tol = 1e-7
    assert keep.mean() > 0.5
    err = rel_err(a[keep], b[keep])
    worst = int(np.argmax(err))
    assert err[worst] <= tol, f"{name} ({variant}): rel error {err[worst]:.3g} at {worst}"


@pytest.mark.parametrize("name", ["F3", "F5", "F6", "K_psi_dot", "K_s_dot"])
def test_each_printed_slip_differs_from_its_fix(name):
    # the test above would pass vacuously if the printed and fixed lines were numerically
    # equal on the sample: they are not
    X, _ = library("printed")
    printed = transcription(X, T_CHECK)[name]
    fixed = transcription(X, T_CHECK, frozenset({"F3", "F5", "F6", "gain_law"}))[name]
    assert np.median(rel_err(printed, fixed)) > 1e-3


def test_fix_names_map_onto_the_errata():
    assert pl.fix_bits(("3.22",)) == pl.FIX_F3
    assert pl.fix_bits(("3.30",)) == pl.FIX_F5_F6 == pl.FIX_F5 | pl.FIX_F6
    assert pl.fix_bits(("3.40",)) == pl.FIX_GAIN_LAW
    assert pl.fix_bits(pl.FIXES) == sum(pl.FIXES.values())  # disjoint bits
    assert set(pl.FIX_REPAIRS) == set(pl.FIX_NAMES)
    with pytest.raises(ValueError, match="fixes"):
        pl.fix_bits(("3.31",))
    with pytest.raises(TypeError, match="fixes"):
        pl.fix_bits("F3")


# --- the baseline (Lapierre-Soetanto form of [1]), as written in baseline_law.py -------------

BASE = pf.BaselineGains(gamma=0.05, tau=2.0, T_f=2.0)


def baseline_transcription(X, t):
    x, y, psi, u, v, r = X[:, :6].T
    s, r_f = X[:, IS], X[:, 11]
    g = BASE
    psi_d = s / R
    xd, yd = R * np.sin(psi_d), -R * np.cos(psi_d)
    x_e = np.cos(psi_d) * (x - xd) + np.sin(psi_d) * (y - yd)
    y_e = -np.sin(psi_d) * (x - xd) + np.cos(psi_d) * (y - yd)
    pes = wrap(psi - psi_d + np.arctan2(v, u))
    U2 = u**2 + v**2
    U = np.sqrt(U2)
    # s_dot = U cos psi_e* + k1 x_e; alpha = -(1 - e^{-t/tau}) theta_a tanh(k_delta y_e)
    s_dot = U * np.cos(pes) + g.K_s0 * x_e
    ramp = 1 - math.exp(-t / g.tau)
    alpha = -ramp * g.theta_a * np.tanh(g.k_delta * y_e)
    y_e_dot = U * np.sin(pes) - s_dot * x_e / R
    alpha_dot = -ramp * g.theta_a * g.k_delta / np.cosh(g.k_delta * y_e) ** 2 * y_e_dot - (
        math.exp(-t / g.tau) / g.tau * g.theta_a * np.tanh(g.k_delta * y_e)
    )
    psi_bar = wrap(pes - alpha)
    # beta_u = 1 - (m - Y_ur)/(m - Y_vdot) u^2/U^2 (constant speed), floored at 0.05
    beta_u = np.maximum(1 - (m - Y_ur) / (m - Y_vdot) * u**2 / U2, 0.05)
    # g(u, v) = u (Y_uv u v + Y_vv v|v|) / ((m - Y_vdot) U^2)
    gg = u * (Y_uv * u * v + Y_vv * v * np.abs(v)) / ((m - Y_vdot) * U2)
    # r_d = (-k2 psi_bar - gamma U y_e (sin psi_e* - sin alpha)/psi_bar - g + c_c s_dot
    #        + alpha_dot) / beta_u
    cross = g.gamma * U * y_e * (np.sin(pes) - np.sin(alpha)) / psi_bar
    r_d = (-g.K_psi0 * psi_bar - cross - gg + s_dot / R + alpha_dot) / beta_u
    r_f_dot = (r_d - r_f) / g.T_f
    # delta_r = (-k3 (r - r_f) - f_r + r_f_dot - beta_u psi_bar) / (N_uudr u^2 / (I_z - N_rdot))
    f_r = (N_vv * v * np.abs(v) + N_rr * r * np.abs(r) + N_ur * u * r + N_uv * u * v) / (
        I_z - N_rdot
    )
    dr = (-g.K_r0 * (r - r_f) - f_r + r_f_dot - beta_u * psi_bar) / (N_uudr * u**2 / (I_z - N_rdot))
    # T = -X_uu u |u| - (m - X_udot) k_u u_e
    T = -X_uu * u * np.abs(u) - (m - X_udot) * g.K_u0 * (u - g.u_d)
    names = ("s_dot", "alpha", "alpha_dot", "psi_bar", "beta_u", "r_d", "r_f_dot")
    return dict(
        zip(names, (s_dot, alpha, alpha_dot, psi_bar, beta_u, r_d, r_f_dot), strict=True)
    ) | {
        "delta_r_cmd": dr,
        "T_cmd": T,
    }


@pytest.mark.parametrize(
    "name", ["s_dot", "alpha", "alpha_dot", "beta_u", "r_d", "r_f_dot", "delta_r_cmd", "T_cmd"]
)
def test_baseline_formula_matches_its_statement(name):
    loop = pf.baseline(CIRCLE, BASE, limits=ActuatorLimits.unlimited())
    lo, hi = sampling_box("baseline", CIRCLE)
    X = ly.sample_box(lo, hi, N, seed=12)
    ref = baseline_transcription(X, T_CHECK)
    if name == "r_f_dot":
        a = ly.loop_field(loop)(T_CHECK, X)[:, 11]
    else:
        a = ly.loop_signals(loop, [name])(T_CHECK, X)[name]
    err = rel_err(a, ref[name])
    assert err.max() <= 1e-9, f"{name}: rel error {err.max():.3g}"


# --- the printed-variants table of notebooks/03_path_following.ipynb -------------------------

START_OUT = (0.0, -R - 25.0, 0.0, 0.5, 0.0, 0.0)  # 25 m outside the circle, heading 0
NOTEBOOK_VARIANTS = {
    "as printed": ((), pf.ThesisGains()),
    "F3": (("F3",), pf.ThesisGains()),
    "F5, F6": (("F5_F6",), pf.ThesisGains()),
    "gain law": (("gain_law",), pf.ThesisGains()),
    "F3 + F5, F6": (("F3", "F5_F6"), pf.ThesisGains()),
    "all three": (("F3", "F5_F6", "gain_law"), pf.ThesisGains()),
    "all three, K(0) > 0": (
        ("F3", "F5_F6", "gain_law"),
        pf.ThesisGains(K_s0=0.2, K_psi0=0.15, K_u0=0.1, K_r0=0.5),
    ),
}


@pytest.mark.parametrize("limits", ["none", "rudder 0.4 rad"])
@pytest.mark.parametrize("label", list(NOTEBOOK_VARIANTS))
def test_printed_variants_table_every_variant_diverges_at_the_default_guidance(label, limits):
    # The table's settings: Table 3.2/3.3, ThesisGains' guidance (theta_a = 0.5 rad,
    # k_delta = 1 1/m, tau = 1 s), circle R = 50 m, start 25 m outside, 100 s (the shortened
    # notebook run; its full run is 300 s), the 3e5-step budget.
    fixes, gains = NOTEBOOK_VARIANTS[label]
    lim = ActuatorLimits.unlimited() if limits == "none" else ActuatorLimits()
    loop = pf.thesis_as_printed(CIRCLE, gains, limits=lim, fixes=fixes)
    res = simulate(loop, pf.initial_state(loop, START_OUT), 100.0, max_steps=300_000)
    assert res.stop_summary()["reason"] in ("diverged", "step_budget", "step_underflow"), (
        label,
        limits,
        res.stop_summary(),
    )


def test_gentle_guidance_makes_the_printed_law_with_3_30_and_3_40_fixed_converge():
    # Issue 9 item 1: the table's "no fix converges" holds for its guidance only
    g = pf.ThesisGains(k_delta=0.05, tau=50.0)
    loop = pf.thesis_as_printed(CIRCLE, g, limits=ActuatorLimits(), fixes=("3.30", "3.40"))
    res = simulate(loop, pf.initial_state(loop, START_OUT), 600.0)
    assert not res.diverged
    assert abs(res["y_e"][-1]) < 0.2 and np.abs(res["delta_r"]).max() <= 0.4 + 1e-12
    # ... from this start only: from the circle's centre the same law still diverges
    centre = simulate(loop, pf.initial_state(loop, pf.SECTION_3_7_STATE), 600.0)
    assert centre.diverged
