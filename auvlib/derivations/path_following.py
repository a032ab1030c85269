"""The derivation of sec. 3.6 (V1 -> V4) as claims that can be checked, and can fail.

Each :class:`auvlib.lyapunov.LyapunovStep` pairs a function V of the closed-loop state with the
claimed dV/dt and the closed-loop vector field it is claimed along (a loop of
:mod:`auvlib.control.path_following`); :func:`auvlib.lyapunov.verify` samples states and
compares. ``expect_pass`` records what we found.
"""

from __future__ import annotations

import math

import numpy as np

from .. import paths
from ..control import path_following as pf
from ..lyapunov import LyapunovStep
from ..models import ActuatorLimits
from ..params import INFANTE, VehicleParams

__all__ = ["path_window", "sampling_box", "derivation_steps"]


def path_window(path):
    """The stretch of path the derivation checks sample around: (xs, ys, s_hi), 200 points
    [m] of the whole path if closed (s_hi its length) or of its first 200 m (s_hi = 200 m).

    Parameters
    ----------
    path : Path
        The path.
    """
    if path.closed:
        xs, ys = path.sample(200)
        return xs, ys, path.length
    xs, ys = path.sample(200, 0.0, 200.0)
    return xs, ys, 200.0


def sampling_box(law, path):
    """Sampling box (lo, hi) of the augmented state for the derivation checks: positions within
    the path's neighbourhood, u in [0.5, 2] m/s, |v| <= 0.2 m/s (|sideslip| <= 21.8 deg, below
    the beta zero crossing), |r| <= 0.2 rad/s, gains in [0.05, 1] 1/s.

    Parameters
    ----------
    law : str
        "thesis", "corrected" or "baseline": which law states follow the common ones.
    path : Path
        The path: positions lie within 30 m of its bounding box (of its first 200 m if open).
    """
    xs, ys, s_hi = path_window(path)
    pad = 30.0
    lo = [xs.min() - pad, ys.min() - pad, -math.pi, 0.5, -0.2, -0.2, 0.0, 0.05, 0.05, 0.05, 0.05]
    hi = [xs.max() + pad, ys.max() + pad, math.pi, 2.0, 0.2, 0.2, s_hi, 1.0, 1.0, 1.0, 1.0]
    if law == "thesis":
        lo += [-0.05, -0.01]
        hi += [0.05, 0.01]
    elif law == "corrected":
        lo += [-0.1, -0.02, -0.2, -0.05, -0.4]
        hi += [0.1, 0.02, 0.2, 0.05, 0.4]
    else:
        lo += [-0.1]
        hi += [0.1]
    return np.array(lo), np.array(hi)


def derivation_steps(path=None, params: VehicleParams = INFANTE) -> dict:
    """The Lyapunov steps of sec. 3.6, printed and corrected, as :class:`LyapunovStep` objects.

    Each step pairs V with the claimed dV/dt and the closed-loop vector field it is claimed
    along; ``auvlib.lyapunov.verify(step, n, seed)`` samples states and compares. ``expect_pass``
    records what we found. Keys (thesis equation in brackets):

    - "V1 printed (3.16)": printed s_dot (3.15) with alpha; claim -K_s x_e^2 + U y_e sin alpha.
      Fails: the cross term of errata 9.
    - "V1 exact (3.13)": same field; claim x_e (U cos psi_e* - s_dot) + U y_e sin psi_e*. Passes.
    - "V1 corrected": corrected field (s_dot = U cos psi_e* + K_s x_e); claim -K_s x_e^2 +
      U y_e sin psi_e*. Passes.
    - "V2 printed (3.21)": claim with +c_c s_dot + alpha_dot. Fails (errata 4).
    - "V2 (3.21) signs of (3.18)": claim with -c_c s_dot - alpha_dot. Passes.
    - "V2 printed F3 (3.23)" / "V2 F3 fixed (3.23)": psi_bar (beta r_e - K psi_bar), r_e =
      r - (F1 + F2 delta_r + F3 T). Fails with the printed F3, passes with errata 5's.
    - "V3 printed F5 F6 (3.31)" / "V3 F5 F6 fixed (3.31)": a_vr v r_e u_e - K_ue u_e^2 along the
      law whose T is (3.30). Fails as printed, passes with errata 6's F5, F6.
    - "V4 printed (3.35)": V4 = (r_e^2 + u_e^2 + psi_bar^2)/2 with the printed law's r_e.
      Fails.
    - "V2 corrected", "V3 corrected", "V4 corrected": the corrected law (rudder limit on,
      gamma = 0). Pass; V4's claim -K_psi z1_bar^2 - K_r z2_bar^2 - z1_bar cross is exact for
      every gamma, and <= 0 at gamma = 0, where cross = 0, with the limits active (the
      convergence of x_e, y_e: :mod:`auvlib.derivations.proof_closure`).

    Parameters
    ----------
    path : Path or None
        The path the loops follow (default: a counter-clockwise circle of R = 50 m).
    params : VehicleParams
        The vehicle, for both the plant and the claimed rates.
    """
    path = paths.Circle(radius=50.0) if path is None else path
    c = params
    m_u, m_v, I_r = c.m_u, c.m_v, c.I_r
    a_vr = (c.m + c.X_vr) / m_u
    unl = ActuatorLimits.unlimited()
    cg = pf.CorrectedGains()
    loops = {
        "printed": pf.thesis_as_printed(path, params=params, limits=unl),
        "F3": pf.thesis_as_printed(path, params=params, limits=unl, fixes=("F3",)),
        "F3F5F6": pf.thesis_as_printed(path, params=params, limits=unl, fixes=("F3", "F5_F6")),
        "corrected": pf.corrected(path, cg, params=params),
    }
    tn = (
        "u",
        "v",
        "r",
        "x_e",
        "y_e",
        "psi_e_star",
        "alpha",
        "psi_bar",
        "s_dot",
        "c_c",
        "alpha_dot",
        "u_e",
        "r_e",
        "alpha_r_322",
        "beta",
        "T",
        "delta_r",
        "delta_r_cmd",
        "T_cmd",
        "K_s",
        "K_psi",
        "K_u",
        "K_r",
    )
    cn = (
        "u",
        "v",
        "r",
        "x_e",
        "y_e",
        "psi_e_star",
        "psi_bar",
        "u_e",
        "z1_bar",
        "z2_bar",
        "K_s",
        "K_psi",
        "K_u",
        "K_r",
        "beta_u",
        "r_0",
        "delta_r",
        "delta_r_f",
        "T_cmd",
        "cross",
    )
    lo_t, hi_t = sampling_box("thesis", path)
    lo_c, hi_c = sampling_box("corrected", path)
    lim = ActuatorLimits()

    def U(g):
        return np.hypot(g["u"], g["v"])

    def V1(g):
        return 0.5 * (g["x_e"] ** 2 + g["y_e"] ** 2)

    def sq(name):
        return lambda g: 0.5 * g[name] ** 2

    def away_from_wrap(g):
        return np.abs(g["psi_bar"]) < 3.0

    def physical(g):
        # the printed law's commands are huge at most states: compare where they are physical
        # (|delta_r| < 1.5 rad, |T| < 1e4 N), away from the wrap of psi_bar
        return (
            (np.abs(g["psi_bar"]) < 3.0)
            & (np.abs(g["delta_r_cmd"]) < 1.5)
            & (np.abs(g["T_cmd"]) < 1e4)
        )

    def w_v1_printed(g):
        return -g["K_s"] * g["x_e"] ** 2 + U(g) * g["y_e"] * np.sin(g["alpha"])

    def w_v1_exact(g):
        return g["x_e"] * (U(g) * np.cos(g["psi_e_star"]) - g["s_dot"]) + U(g) * g["y_e"] * np.sin(
            g["psi_e_star"]
        )

    def w_v1_corr(g):
        return -g["K_s"] * g["x_e"] ** 2 + U(g) * g["y_e"] * np.sin(g["psi_e_star"])

    def w_v2_321(flip):
        def W(g):
            u, v, r = g["u"], g["v"], g["r"]
            U2 = u * u + v * v
            A = u / U2 * (c.Y_uv * u * v + c.Y_vv * np.abs(v) * v + c.Y_uudr * u * u * g["delta_r"])
            A = A / m_v - v / U2 * (c.X_uu * u * u + g["T"]) / m_u
            ff = g["c_c"] * g["s_dot"] + g["alpha_dot"]
            return g["psi_bar"] * (A + g["beta"] * r + (ff if flip else -ff))

        return W

    def w_v2_323(g):
        r_e = g["r"] - g["alpha_r_322"]
        return g["psi_bar"] * (g["beta"] * r_e - g["K_psi"] * g["psi_bar"])

    def w_v3_331(g):
        r_e = g["r"] - g["alpha_r_322"]
        return a_vr * g["v"] * r_e * g["u_e"] - g["K_u"] * g["u_e"] ** 2

    def v4_printed(g):
        return 0.5 * (g["r_e"] ** 2 + g["u_e"] ** 2 + g["psi_bar"] ** 2)

    def w_v4_printed(g):
        n_r = (c.N_rr * np.abs(g["r"]) + c.N_ur * g["u"]) / I_r
        return (
            -g["K_r"] * g["r_e"] ** 2
            + n_r * g["r_e"] ** 2
            - g["K_u"] * g["u_e"] ** 2
            - g["K_psi"] * g["psi_bar"] ** 2
        )

    def w_v2_corr(g):
        u = g["u"]
        U2 = np.maximum(u * u + g["v"] ** 2, cg.u_min**2)
        h = u * c.Y_uudr * u * u / (m_v * U2)
        pb = g["psi_bar"]
        return (
            -g["K_psi"] * pb**2
            + g["beta_u"] * pb * (g["r"] - g["r_0"])
            + pb * h * (g["delta_r"] - g["delta_r_f"])
            - pb * g["cross"]
        )

    def w_v3_corr(g):
        return -g["u_e"] * cg.a_u * np.tanh(g["K_u"] * g["u_e"] / cg.a_u)

    def thrust_inside(g):
        return (g["T_cmd"] > lim.thrust_min) & (g["T_cmd"] < lim.thrust_max)

    def v4_corr(g):
        return 0.5 * (g["z1_bar"] ** 2 + g["z2_bar"] ** 2)

    def w_v4_corr(g):
        # exact for every gamma: the cross term -z1_bar cross vanishes only at gamma = 0
        # (the default, where the claimed sign <= 0 holds); auvlib.derivations.proof_closure
        # checks both cases and derives the compensation states step by step
        return (
            -g["K_psi"] * g["z1_bar"] ** 2 - g["K_r"] * g["z2_bar"] ** 2 - g["z1_bar"] * g["cross"]
        )

    L = loops
    S = LyapunovStep
    steps = [
        S(
            name="V1 printed (3.16)",
            equation="(3.15)-(3.16)",
            loop=L["printed"],
            names=tn,
            V=V1,
            W=w_v1_printed,
            lo=lo_t,
            hi=hi_t,
            sign="nonpositive",
            mask=None,
            t=1.0,
            note="s_dot = U cos(alpha) + K_s x_e leaves the cross term of errata 9",
            expect_pass=False,
        ),
        S(
            name="V1 exact (3.13)",
            equation="(3.13)",
            loop=L["printed"],
            names=tn,
            V=V1,
            W=w_v1_exact,
            lo=lo_t,
            hi=hi_t,
            sign="any",
            mask=None,
            t=1.0,
            note="the first line of (3.13) is right",
            expect_pass=True,
        ),
        S(
            name="V1 corrected",
            equation="(3.13) with s_dot = U cos psi_e* + K_s x_e",
            loop=L["corrected"],
            names=cn,
            V=V1,
            W=w_v1_corr,
            lo=lo_c,
            hi=hi_c,
            sign="any",
            mask=None,
            t=0.0,
            note="Lapierre-Soetanto virtual target: no cross term in x_e",
            expect_pass=True,
        ),
        S(
            name="V2 printed (3.21)",
            equation="(3.21)",
            loop=L["printed"],
            names=tn,
            V=sq("psi_bar"),
            W=w_v2_321(True),
            lo=lo_t,
            hi=hi_t,
            sign="any",
            mask=physical,
            t=1.0,
            note="signs of c_c s_dot and alpha_dot flipped (errata 4)",
            expect_pass=False,
        ),
        S(
            name="V2 (3.21) signs of (3.18)",
            equation="(3.18), (3.21)",
            loop=L["printed"],
            names=tn,
            V=sq("psi_bar"),
            W=w_v2_321(False),
            lo=lo_t,
            hi=hi_t,
            sign="any",
            mask=physical,
            t=1.0,
            note="with (3.18)'s signs the expansion is right",
            expect_pass=True,
        ),
        S(
            name="V2 printed F3 (3.23)",
            equation="(3.22)-(3.23)",
            loop=L["printed"],
            names=tn,
            V=sq("psi_bar"),
            W=w_v2_323,
            lo=lo_t,
            hi=hi_t,
            sign="any",
            mask=physical,
            t=1.0,
            note="F3 = v/(beta U^2 m - X_udot) as printed (errata 5)",
            expect_pass=False,
        ),
        S(
            name="V2 F3 fixed (3.23)",
            equation="(3.22)-(3.23)",
            loop=L["F3"],
            names=tn,
            V=sq("psi_bar"),
            W=w_v2_323,
            lo=lo_t,
            hi=hi_t,
            sign="any",
            mask=physical,
            t=1.0,
            note="F3 = v/(beta U^2 (m - X_udot))",
            expect_pass=True,
        ),
        S(
            name="V3 printed F5 F6 (3.31)",
            equation="(3.30)-(3.31)",
            loop=L["F3"],
            names=tn,
            V=sq("u_e"),
            W=w_v3_331,
            lo=lo_t,
            hi=hi_t,
            sign="any",
            mask=physical,
            t=1.0,
            note="F5, F6 of (3.30) as printed (errata 6)",
            expect_pass=False,
        ),
        S(
            name="V3 F5 F6 fixed (3.31)",
            equation="(3.30)-(3.31)",
            loop=L["F3F5F6"],
            names=tn,
            V=sq("u_e"),
            W=w_v3_331,
            lo=lo_t,
            hi=hi_t,
            sign="any",
            mask=physical,
            t=1.0,
            note="F5 = a_vr v F2, F6 with X_uu u^2",
            expect_pass=True,
        ),
        S(
            name="V4 printed (3.35)",
            equation="(3.33)-(3.36)",
            loop=L["printed"],
            names=tn,
            V=v4_printed,
            W=w_v4_printed,
            lo=lo_t,
            hi=hi_t,
            sign="nonpositive",
            mask=physical,
            t=1.0,
            note="r_e uses (3.38) and the (3.39) filter for alpha_r_dot",
            expect_pass=False,
        ),
        S(
            name="V2 corrected",
            equation="corrected (3.23)",
            loop=L["corrected"],
            names=cn,
            V=sq("psi_bar"),
            W=w_v2_corr,
            lo=lo_c,
            hi=hi_c,
            sign="any",
            mask=away_from_wrap,
            t=0.0,
            note="beta_u in place of beta; the rudder sway force kept",
            expect_pass=True,
        ),
        S(
            name="V3 corrected",
            equation="corrected (3.31)",
            loop=L["corrected"],
            names=cn,
            V=sq("u_e"),
            W=w_v3_corr,
            lo=lo_c,
            hi=hi_c,
            sign="nonpositive",
            mask=thrust_inside,
            t=0.0,
            note="surge loop closed with the X_vr v r coupling cancelled",
            expect_pass=True,
        ),
        S(
            name="V4 corrected",
            equation="corrected (3.35)",
            loop=L["corrected"],
            names=cn,
            V=v4_corr,
            W=w_v4_corr,
            lo=lo_c,
            hi=hi_c,
            sign="nonpositive",
            mask=away_from_wrap,
            t=0.0,
            note="command-filtered backstepping, gamma = 0: exact with the rudder limit on",
            expect_pass=True,
        ),
    ]
    return {st.name: st for st in steps}
