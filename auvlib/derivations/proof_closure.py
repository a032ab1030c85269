"""Closing the corrected law's proof: the compensation states derived step by step, V4 exact
with its cross term, and the convergence of x_e, y_e as a cascade whose conditions are checked.

Sec. 3.6 of the thesis ends with V4 = (r_e^2 + u_e^2 + psi_bar^2)/2, which does not contain
V1 = (x_e^2 + y_e^2)/2: nothing shows x_e, y_e -> 0 (errata 9). The corrected law
(:mod:`auvlib.control.corrected_law`) has the same gap unless it is closed here. Notation of
that module: z1 = psi_bar, z2 = r - r_c, compensated errors z1_bar = z1 - xi_1,
z2_bar = z2 - xi_2, beta_u the coefficient of r in psi_bar_dot, b = N_uudr u^2 / (I_z - N_rdot)
the rudder's yaw authority, h = u^2 Y_uudr u / ((m - Y_vdot) U^2) the rudder's direct sway
term, cross = gamma U y_e (sin psi_e* - sin alpha) / psi_bar.

The steps (each a :class:`auvlib.lyapunov.LyapunovStep`, derived in
``notebooks/03c_proof_closure``):

1. psi_bar_dot = beta_u (r - r_0) - K_psi psi_bar - cross + h (delta_r - delta_r_f): the
   virtual control r_0 at work, with the rudder low-pass difference it leaves.
2. xi_1_dot = -K_psi xi_1 + beta_u (r_c - r_0) + beta_u xi_2 + h (delta_r - delta_r_f).
3. z1_bar_dot = -K_psi z1_bar - cross + beta_u z2_bar (1 - 2: the filter error r_c - r_0 and
   the low-pass term cancel).
4. z2_dot = -K_r z2 - beta_u z1_bar + b (delta_r - delta_r0): the rudder with its saturation.
5. xi_2_dot = -K_r xi_2 + b (delta_r - delta_r0).
6. z2_bar_dot = -K_r z2_bar - beta_u z1_bar (4 - 5: the saturation cancels).
7. V4 = (z1_bar^2 + z2_bar^2)/2: dV4/dt = -K_psi z1_bar^2 - K_r z2_bar^2 - z1_bar cross,
   exact for every gamma >= 0; the cross term vanishes only at gamma = 0.
8. V1 with psi_bar as its input: dV1/dt = -K_s x_e^2 + U y_e sin alpha + U y_e c psi_bar,
   c = (sin psi_e* - sin alpha)/psi_bar in [-1, 1].
9. The compensation as a system driven by e_1 = beta_u (r_c - r_0) + h (delta_r - delta_r_f)
   and e_2 = b (delta_r - delta_r0): V_xi = (xi_1^2 + c_xi xi_2^2)/2 has
   dV_xi/dt = -K_psi xi_1^2 + beta_u xi_1 xi_2 - c_xi K_r xi_2^2 + xi_1 e_1 + c_xi xi_2 e_2.
10. For gamma > 0, the composite V = V1 + V4/gamma: dV/dt = -K_s x_e^2 + U y_e sin alpha -
    (K_psi z1_bar^2 + K_r z2_bar^2)/gamma + U y_e c xi_1 (the cross term cancels up to xi_1).

The cascade theorem (gamma = 0, the law the book flies) needs, besides these identities, the
inequalities :func:`bound_checks` and :func:`gain_invariance` check numerically. ``expect_pass``
records what we found; the steps named "... wrong: ..." are deliberately wrong variants (a
dropped term), recorded to fail.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from .. import paths
from ..control import path_following as pf
from ..lyapunov import (
    LyapunovStep,
    default_step,
    loop_field,
    loop_rate_data,
    sample_box,
    used_names,
)
from ..params import INFANTE, VehicleParams
from .path_following import path_window

__all__ = [
    "GAMMA_COMPOSITE",
    "C_XI",
    "closure_box",
    "closure_steps",
    "BoundCheck",
    "verify_bound",
    "bound_checks",
    "GainInvariance",
    "gain_invariance",
    "input_residuals",
]

#: Weight gamma [1/(m s)] of the composite check V1 + V4/gamma (any gamma > 0 would do: the
#: identity holds for each; this one keeps V1 and V4/gamma of similar size on the region).
GAMMA_COMPOSITE = 0.02

#: Weight c_xi of xi_2^2 in V_xi: 4 c_xi K_psi K_r > beta_u^2 on the region (K_psi >= 0.15,
#: K_r >= 0.5, beta_u <= 1 need c_xi > 3.3).
C_XI = 10.0

# Measured envelope of the 12 acceptance runs (600 s, rudder +-0.4 rad, gamma = 0), widened:
# |v| <= 0.28, |r| <= 0.08, |r_c| <= 0.08, |r_c_dot| <= 0.016, |xi_1| <= 3.33, |xi_2| <= 1.28,
# u in [0.5, 1] m/s; the notebook recomputes it and asserts that it lies inside the box.
_LAW_LO = [-0.1, -0.02, -4.5, -3.5, -0.4]  # r_c, r_c_dot, xi_1, xi_2, delta_r_f
_LAW_HI = [0.1, 0.02, 4.5, 3.5, 0.4]


def closure_box(path, gains: pf.CorrectedGains | None = None):
    """The region (lo, hi) of the corrected law's augmented state on which the closure is
    checked: positions within 30 m of the path's bounding box, any heading, u in [0.45, 2] m/s,
    |v| <= 0.5 m/s, |r| <= 0.2 rad/s, each gain in [K_i0, K_max K_i0] (the invariant set of
    the corrected (3.40), :func:`gain_invariance`), and the law states within the widened
    envelope of the acceptance runs (r_c, r_c_dot, xi_1, xi_2, delta_r_f).

    Parameters
    ----------
    path : Path
        The path (positions lie within 30 m of its bounding box; of its first 200 m if open).
    gains : CorrectedGains or None
        The law's settings (default the recommended ones): the nominal gains and K_max.
    """
    g = pf.CorrectedGains() if gains is None else gains
    xs, ys, s_hi = path_window(path)
    pad = 30.0
    k0 = np.array([g.K_s0, g.K_psi0, g.K_u0, g.K_r0])
    lo = [xs.min() - pad, ys.min() - pad, -math.pi, 0.45, -0.5, -0.2, 0.0, *k0, *_LAW_LO]
    hi = [xs.max() + pad, ys.max() + pad, math.pi, 2.0, 0.5, 0.2, s_hi, *(g.K_max * k0), *_LAW_HI]
    return np.array(lo), np.array(hi)


_NAMES = (
    "u",
    "v",
    "r",
    "x_e",
    "y_e",
    "psi_e_star",
    "alpha",
    "psi_bar",
    "r_e",
    "r_c",
    "xi_1",
    "xi_2",
    "z1_bar",
    "z2_bar",
    "beta_u",
    "r_0",
    "cross",
    "delta_r",
    "delta_r_cmd",
    "delta_r_f",
    "T_cmd",
    "K_s",
    "K_psi",
    "K_u",
    "K_r",
)


def _c_factor(psi_bar, alpha):
    """(sin(alpha + psi_bar) - sin alpha) / psi_bar, written here apart from the law's
    :func:`auvlib.control.guidance.cross_factor` (a check must not reuse what it checks)."""
    pb = np.asarray(psi_bar, dtype=float)
    small = np.abs(pb) < 1e-6
    safe = np.where(small, 1.0, pb)
    return np.where(small, np.cos(alpha), (np.sin(alpha + pb) - np.sin(alpha)) / safe)


def closure_steps(
    path=None, params: VehicleParams = INFANTE, gamma: float = GAMMA_COMPOSITE
) -> dict:
    """The steps that close the corrected law's proof (module docstring), as
    :class:`LyapunovStep` objects keyed by name.

    Steps 1-7 are checked twice: along the law the book flies (gamma = 0, suffix
    "(gamma = 0)") and along the law with the cross-term cancellation on (suffix
    "(gamma > 0)"). The deliberately wrong variants ("wrong: ...") drop one term each.

    Parameters
    ----------
    path : Path or None
        The path the loops follow (default: a counter-clockwise circle of R = 50 m).
    params : VehicleParams
        The vehicle, for the plant and the claimed rates.
    gamma : float
        The cross-term weight of the "(gamma > 0)" loop [1/(m s)], > 0.
    """
    if not (isinstance(gamma, (int, float)) and math.isfinite(gamma) and gamma > 0):
        raise ValueError(f"gamma must be a finite number > 0 1/(m s), got {gamma!r}")
    path = paths.Circle(radius=50.0) if path is None else path
    c = params
    m_v, I_r = c.m_v, c.I_r
    g0 = pf.CorrectedGains()
    loops = {
        "gamma = 0": pf.corrected(path, g0, params=params),
        "gamma > 0": pf.corrected(path, replace(g0, gamma=float(gamma)), params=params),
    }
    lo, hi = closure_box(path, g0)

    def U(g):
        return np.hypot(g["u"], g["v"])

    def h_dr(g):  # the rudder's direct sway term in psi_bar_dot [1/s]
        u = g["u"]
        return u * c.Y_uudr * u * u / (m_v * np.maximum(u * u + g["v"] ** 2, g0.u_min**2))

    def b_r(g):  # the rudder's yaw authority [1/s^2 per rad]
        ue = np.maximum(g["u"], g0.u_min)
        return c.N_uudr * ue * ue / I_r

    def sq(fn):
        return lambda g: 0.5 * fn(g) ** 2

    def z1b(g):
        return g["psi_bar"] - g["xi_1"]

    def z2b(g):
        return g["r_e"] - g["xi_2"]

    def e1(g):
        return g["beta_u"] * (g["r_c"] - g["r_0"]) + h_dr(g) * (g["delta_r"] - g["delta_r_f"])

    def e2(g):
        return b_r(g) * (g["delta_r"] - g["delta_r_cmd"])

    def away(g):  # psi_bar is wrapped: its rate is a jump at +-pi
        return np.abs(g["psi_bar"]) < 3.0

    def w1(g):
        pb = g["psi_bar"]
        return pb * (
            g["beta_u"] * (g["r"] - g["r_0"])
            - g["K_psi"] * pb
            - g["cross"]
            + h_dr(g) * (g["delta_r"] - g["delta_r_f"])
        )

    def w2(g):
        x1 = g["xi_1"]
        return x1 * (
            -g["K_psi"] * x1
            + g["beta_u"] * (g["r_c"] - g["r_0"])
            + g["beta_u"] * g["xi_2"]
            + h_dr(g) * (g["delta_r"] - g["delta_r_f"])
        )

    def w3(g):
        z = z1b(g)
        return z * (-g["K_psi"] * z - g["cross"] + g["beta_u"] * z2b(g))

    def w4(g):
        z = g["r_e"]
        return z * (-g["K_r"] * z - g["beta_u"] * z1b(g) + e2(g))

    def w5(g):
        x2 = g["xi_2"]
        return x2 * (-g["K_r"] * x2 + e2(g))

    def w6(g):
        z = z2b(g)
        return z * (-g["K_r"] * z - g["beta_u"] * z1b(g))

    def v4(g):
        return 0.5 * (z1b(g) ** 2 + z2b(g) ** 2)

    def w7(g):
        return -g["K_psi"] * z1b(g) ** 2 - g["K_r"] * z2b(g) ** 2 - z1b(g) * g["cross"]

    def w7_no_cross(g):
        return -g["K_psi"] * z1b(g) ** 2 - g["K_r"] * z2b(g) ** 2

    def v1(g):
        return 0.5 * (g["x_e"] ** 2 + g["y_e"] ** 2)

    def w8(g):
        Uy = U(g) * g["y_e"]
        return (
            -g["K_s"] * g["x_e"] ** 2
            + Uy * np.sin(g["alpha"])
            + Uy * _c_factor(g["psi_bar"], g["alpha"]) * g["psi_bar"]
        )

    def w8_no_input(g):
        return -g["K_s"] * g["x_e"] ** 2 + U(g) * g["y_e"] * np.sin(g["alpha"])

    def v_xi(g):
        return 0.5 * (g["xi_1"] ** 2 + C_XI * g["xi_2"] ** 2)

    def w9(g):
        x1, x2 = g["xi_1"], g["xi_2"]
        return (
            -g["K_psi"] * x1**2
            + g["beta_u"] * x1 * x2
            - C_XI * g["K_r"] * x2**2
            + x1 * e1(g)
            + C_XI * x2 * e2(g)
        )

    def v_comp(g):
        return v1(g) + v4(g) / gamma

    def w10(g):
        Uy = U(g) * g["y_e"]
        return (
            -g["K_s"] * g["x_e"] ** 2
            + Uy * np.sin(g["alpha"])
            - (g["K_psi"] * z1b(g) ** 2 + g["K_r"] * z2b(g) ** 2) / gamma
            + Uy * _c_factor(g["psi_bar"], g["alpha"]) * g["xi_1"]
        )

    def w10_no_xi(g):
        return (
            -g["K_s"] * g["x_e"] ** 2
            + U(g) * g["y_e"] * np.sin(g["alpha"])
            - (g["K_psi"] * z1b(g) ** 2 + g["K_r"] * z2b(g) ** 2) / gamma
        )

    base = [
        ("1 psi_bar with r_0", "corrected (3.21)-(3.23)", sq(lambda g: g["psi_bar"]), w1, away),
        ("2 xi_1", "corrected (3.23), compensation", sq(lambda g: g["xi_1"]), w2, None),
        ("3 z1_bar", "corrected (3.23), 1 - 2", sq(z1b), w3, away),
        ("4 z2 with the rudder", "corrected (3.32)-(3.36)", sq(lambda g: g["r_e"]), w4, None),
        ("5 xi_2", "corrected (3.36), compensation", sq(lambda g: g["xi_2"]), w5, None),
        ("6 z2_bar", "corrected (3.36), 4 - 5", sq(z2b), w6, None),
        ("7 V4 exact", "corrected (3.33)-(3.35)", v4, w7, away),
    ]
    notes = {
        "1": "r_0 cancels phi_1 up to the rudder low-pass difference h (delta_r - delta_r_f)",
        "2": "the compensation state as the law integrates it",
        "3": "the filter error r_c - r_0 and the low-pass term cancel",
        "4": "the saturated rudder: b (delta_r - delta_r0) is left",
        "5": "xi_2 integrates the saturation b (delta_r - delta_r0)",
        "6": "the saturation cancels; -beta_u z1_bar is step 3's +beta_u z2_bar mirrored",
        "7": "the cross term -z1_bar cross is kept: zero only at gamma = 0",
    }
    zero, pos = loops["gamma = 0"], loops["gamma > 0"]
    rows = [
        (f"{name} ({key})", eq, loop, V, W, "any", mask, notes[name[0]], True)
        for key, loop in loops.items()
        for name, eq, V, W, mask in base
    ]
    eq = "corrected (3.13), (3.33)-(3.35)"
    rows += [
        ("7 V4 without the cross term (gamma = 0)", eq, zero, v4, w7_no_cross, "nonpositive",
         away, "at gamma = 0 the book's claim -K_psi z1_bar^2 - K_r z2_bar^2 <= 0 is exact",
         True),
        ("wrong: 7 V4 without the cross term (gamma > 0)", eq, pos, v4, w7_no_cross,
         "nonpositive", away, "the claim of the earlier book: exact only at gamma = 0", False),
        ("8 V1 with psi_bar as input (gamma = 0)", eq, zero, v1, w8, "any", away,
         "sin psi_e* = sin alpha + c psi_bar, c in [-1, 1]", True),
        ("wrong: 8 V1 without its input (gamma = 0)", eq, zero, v1, w8_no_input, "nonpositive",
         away, "the printed (3.16) claim again: the psi_bar term is what the cascade must handle",
         False),
        ("9 V_xi, the compensation (gamma = 0)", eq, zero, v_xi, w9, "any", away,
         f"V_xi = (xi_1^2 + {C_XI:g} xi_2^2)/2 driven by e_1, e_2", True),
        ("10 V1 + V4/gamma (gamma > 0)", eq, pos, v_comp, w10, "any", away,
         "the cross term cancels up to U y_e c xi_1", True),
        ("wrong: 10 V1 + V4/gamma, xi_1 term dropped (gamma > 0)", eq, pos, v_comp, w10_no_xi,
         "nonpositive", away, "full cancellation holds only while xi_1 = 0", False),
    ]  # fmt: skip
    steps = [
        LyapunovStep(
            name=name,
            equation=equation,
            loop=loop,
            names=_NAMES,
            V=V,
            W=W,
            lo=lo,
            hi=hi,
            sign=sign,
            mask=mask,
            note=note,
            expect_pass=ok,
        )
        for name, equation, loop, V, W, sign, mask, note, ok in rows
    ]
    return {st.name: st for st in steps}


# --------------------------------------------------------------------------------------------
# Inequalities: the numerical rate against an upper bound
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class BoundCheck:
    """Result of :func:`verify_bound`: is dV/dt (numerical) <= the claimed bound?

    Parameters
    ----------
    name : str
        The claim.
    n : int
        States compared (inside the step's mask).
    fraction : float
        Fraction of them where numerical dV/dt <= bound + tolerance.
    max_violation : float
        Largest numerical dV/dt - bound [units of V per s] (<= 0 when the bound holds).
    passed : bool
        The bound holds on every compared state.
    """

    name: str
    n: int
    fraction: float
    max_violation: float
    passed: bool

    @property
    def text(self) -> str:
        """One line: the claim, the numbers, the verdict."""
        verdict = "PASS" if self.passed else "FAIL"
        return (
            f"{self.name}: dV/dt <= bound on {100 * self.fraction:.2f} % of {self.n} states, "
            f"max(dV/dt - bound) = {self.max_violation:.3g} -> {verdict}"
        )


def verify_bound(step: LyapunovStep, bound, n: int, seed: int = 3, name: str = "") -> BoundCheck:
    """Sample n states in the step's box and compare the numerical rate of step.V (central
    difference along the loop, as :func:`auvlib.lyapunov.verify`) with bound(g).

    Parameters
    ----------
    step : LyapunovStep
        Supplies V, the loop, the box, the mask and the time.
    bound : callable
        Function of g (name -> (N,) array at the sampled states) -> (N,) upper bound on dV/dt.
    n : int
        Number of states, >= 1.
    seed : int
        Seed of the sample.
    name : str
        Label of the claim (default the step's name).
    """
    h = default_step()
    X = sample_box(step.lo, step.hi, n, seed)
    probe = replace(step, W=lambda g: bound(g) + step.W(g))
    data = loop_rate_data(step.loop, used_names(probe, X[:8], h))
    g0, gp, gm = data(step.t, X, h)
    num = (np.asarray(step.V(gp)) - np.asarray(step.V(gm))) / (2.0 * h)
    b = np.asarray(bound(g0), dtype=float)
    keep = np.ones(num.size, bool) if step.mask is None else np.asarray(step.mask(g0), bool)
    num, b = num[keep], b[keep]
    tol = 1e-9 + 1e-6 * (np.abs(num) + np.abs(b))  # the central difference's own error
    ok = num <= b + tol
    return BoundCheck(
        name=name or step.name,
        n=int(num.size),
        fraction=float(ok.mean()) if ok.size else 1.0,
        max_violation=float(np.max(num - b)) if num.size else 0.0,
        passed=bool(ok.all()),
    )


def bound_checks(steps: dict, n: int, seed: int = 3, gamma: float = GAMMA_COMPOSITE) -> dict:
    """The inequalities of the cascade theorem, each checked with :func:`verify_bound`:

    - "ISS of (x_e, y_e)": dV1/dt <= -K_s x_e^2 - U |y_e| (|sin alpha| - |psi_bar|) (gamma = 0);
    - "ISS, composite": d(V1 + V4/gamma)/dt <= -K_s x_e^2 - U |y_e| (|sin alpha| - |xi_1|)
      - (K_psi z1_bar^2 + K_r z2_bar^2)/gamma (gamma > 0);
    - "z_bar decays": dV4/dt <= -min(K_psi, K_r) 2 V4 (gamma = 0);
    - "xi is ISS": dV_xi/dt <= -lambda_min(Q) |xi|^2 + |xi_1 e_1| + c_xi |xi_2 e_2|, with
      lambda_min(Q) > 0 the smallest eigenvalue of Q = [[K_psi, -beta_u/2], [-beta_u/2,
      c_xi K_r]] (also checked > 0 on every state: "Q positive definite");
    - "wrong: ISS without the input term": dV1/dt <= -K_s x_e^2 - U |y_e| |sin alpha|, a
      deliberately wrong bound (it fails).

    Parameters
    ----------
    steps : dict
        The output of :func:`closure_steps`.
    n : int
        Number of states per check, >= 1.
    seed : int
        Seed of the samples.
    gamma : float
        The gamma [1/(m s)] the steps were built with (:func:`closure_steps`), > 0.

    Returns
    -------
    dict
        name -> (BoundCheck, expected outcome).
    """
    if not (isinstance(gamma, (int, float)) and math.isfinite(gamma) and gamma > 0):
        raise ValueError(f"gamma must be a finite number > 0 1/(m s), got {gamma!r}")

    def U(g):
        return np.hypot(g["u"], g["v"])

    def z1b(g):
        return g["psi_bar"] - g["xi_1"]

    def z2b(g):
        return g["r_e"] - g["xi_2"]

    def b_iss(g):
        return -g["K_s"] * g["x_e"] ** 2 - U(g) * np.abs(g["y_e"]) * (
            np.abs(np.sin(g["alpha"])) - np.abs(g["psi_bar"])
        )

    def b_iss_wrong(g):
        return -g["K_s"] * g["x_e"] ** 2 - U(g) * np.abs(g["y_e"]) * np.abs(np.sin(g["alpha"]))

    def b_comp(g):
        return (
            -g["K_s"] * g["x_e"] ** 2
            - U(g) * np.abs(g["y_e"]) * (np.abs(np.sin(g["alpha"])) - np.abs(g["xi_1"]))
            - (g["K_psi"] * z1b(g) ** 2 + g["K_r"] * z2b(g) ** 2) / gamma
        )

    def b_decay(g):
        return -np.minimum(g["K_psi"], g["K_r"]) * (z1b(g) ** 2 + z2b(g) ** 2)

    def lam_min(g):
        a, d, off = g["K_psi"], C_XI * g["K_r"], -0.5 * g["beta_u"]
        return 0.5 * (a + d) - np.sqrt(0.25 * (a - d) ** 2 + off**2)

    w9 = steps["9 V_xi, the compensation (gamma = 0)"].W
    st9 = steps["9 V_xi, the compensation (gamma = 0)"]

    def b_xi(g):
        # w9 minus its input terms gives the quadratic form; bound the inputs by |.|
        x1, x2 = g["xi_1"], g["xi_2"]
        quad = -g["K_psi"] * x1**2 + g["beta_u"] * x1 * x2 - C_XI * g["K_r"] * x2**2
        inputs = w9(g) - quad
        bound = -lam_min(g) * (x1**2 + x2**2) + np.abs(inputs)
        # Q positive definite on every state, or the bound proves nothing
        return np.where(lam_min(g) > 0, bound, -np.inf)

    plan = [
        ("ISS of (x_e, y_e) (gamma = 0)", "8 V1 with psi_bar as input (gamma = 0)", b_iss, True),
        ("ISS, composite (gamma > 0)", "10 V1 + V4/gamma (gamma > 0)", b_comp, True),
        ("z_bar decays (gamma = 0)", "7 V4 exact (gamma = 0)", b_decay, True),
        ("xi is ISS, Q positive definite (gamma = 0)", st9.name, b_xi, True),
        ("wrong: ISS without the input term (gamma = 0)", "8 V1 with psi_bar as input (gamma = 0)",
         b_iss_wrong, False),
    ]  # fmt: skip
    return {
        name: (verify_bound(steps[key], b, n, seed, name=name), ok) for name, key, b, ok in plan
    }


# --------------------------------------------------------------------------------------------
# The gains stay in [K_i0, K_max K_i0]
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class GainInvariance:
    """Result of :func:`gain_invariance`.

    Parameters
    ----------
    n : int
        States sampled per face.
    min_rate_low : dict
        Gain name -> smallest dK/dt [1/s^2] on its lower face K = K_i0 (>= 0: it cannot leave
        downwards).
    max_rate_high : dict
        Gain name -> largest dK/dt [1/s^2] on its upper face K = K_max K_i0 (<= 0).
    passed : bool
        Both hold for every gain.
    """

    n: int
    min_rate_low: dict
    max_rate_high: dict
    passed: bool


def gain_invariance(path=None, n: int = 10_000, seed: int = 3) -> GainInvariance:
    """Check that the corrected (3.40) keeps each gain in [K_i0, K_max K_i0]: sample states on
    each face of that box (the other coordinates in :func:`closure_box`) and evaluate dK_i/dt
    along the closed loop (:func:`auvlib.lyapunov.loop_field`).

    Parameters
    ----------
    path : Path or None
        The path (default: a counter-clockwise circle of R = 50 m).
    n : int
        States per face, >= 1.
    seed : int
        Seed of the sample.
    """
    path = paths.Circle(radius=50.0) if path is None else path
    g = pf.CorrectedGains()
    loop = pf.corrected(path, g)
    lo, hi = closure_box(path, g)
    f = loop_field(loop)
    X = sample_box(lo, hi, n, seed)
    low, high = {}, {}
    for name in ("K_s", "K_psi", "K_u", "K_r"):
        i = loop.state_names.index(name)
        for face, store, pick in ((lo[i], low, np.min), (hi[i], high, np.max)):
            Xf = X.copy()
            Xf[:, i] = face
            store[name] = float(pick(f(0.0, Xf)[:, i]))
    passed = min(low.values()) >= 0.0 and max(high.values()) <= 1e-12
    return GainInvariance(n, low, high, bool(passed))


def input_residuals(res) -> dict:
    """The inputs of the compensation, e_1 = beta_u (r_c - r_0) + h (delta_r - delta_r_f) and
    e_2 = b (delta_r - delta_r0), along a simulated corrected run; the cascade needs them to
    vanish. Returns name -> (N,) array [rad/s, rad/s^2].

    Parameters
    ----------
    res : SimResult
        A run of the corrected law (:func:`auvlib.control.path_following.run`).
    """
    c = INFANTE
    g = pf.CorrectedGains()
    u, v = res["u"], res["v"]
    h = u * c.Y_uudr * u * u / (c.m_v * np.maximum(u * u + v * v, g.u_min**2))
    ue = np.maximum(u, g.u_min)
    b = c.N_uudr * ue * ue / c.I_r
    e1 = res["beta_u"] * (res["r_c"] - res["r_0"]) + h * (res["delta_r"] - res["delta_r_f"])
    e2 = b * (res["delta_r"] - res["delta_r_cmd"])
    return {"e_1": e1, "e_2": e2}
