"""The exercises of chapter 3 (path following): checkers and their references."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy import optimize

from ..params import INFANTE, VehicleParams
from .core import (
    Fail,
    as_array,
    as_number,
    call,
    close,
    exercise,
    first_bad,
    fmt_args,
    samples,
)

__all__ = [
    "check_error_rates",
    "check_virtual_target_rate",
    "check_beta_zero_crossing",
    "SteadyTurn",
    "steady_turn",
    "check_steady_turn_rudder",
    "N_BACKSTEP",
    "check_virtual_yaw_rate",
    "check_rudder_command",
    "check_v4_rate",
]


# --------------------------------------------------------------------------------------------
# Chapter 3: path following
# --------------------------------------------------------------------------------------------

# U, psi_e*, x_e, y_e, c_c, s_dot, r, beta_s_dot
_SF_CASES = samples(
    40,
    31,
    [
        (0.2, 2.0),
        (-np.pi, np.pi),
        (-20, 20),
        (-20, 20),
        (-0.1, 0.1),
        (0, 2),
        (-0.2, 0.2),
        (-0.1, 0.1),
    ],
)


def _ref_error_rates(U, pes, x_e, y_e, c_c, s_dot, r, bdot):
    """(3.10)-(3.11)."""
    return (
        U * np.cos(pes) - s_dot * (1.0 - c_c * y_e),
        U * np.sin(pes) - s_dot * c_c * x_e,
        r + bdot - c_c * s_dot,
    )


@exercise("3.1", "The Serret-Frenet error dynamics (3.10)-(3.11)", "3", "function")
def check_error_rates(rates):
    """Exercise 3.1: ``rates(U, psi_e_star, x_e, y_e, c_c, s_dot, r, beta_dot)`` returns
    (x_e_dot, y_e_dot, psi_e_star_dot) of (3.10)-(3.11).

    Parameters
    ----------
    rates : callable
        The student's function of U [m/s], psi_e* [rad], x_e, y_e [m], c_c [1/m], s_dot [m/s],
        r [rad/s] and the sideslip rate [rad/s], returning three rates [m/s, m/s, rad/s].
    """
    names = ("x_e_dot", "y_e_dot", "psi_e_star_dot")
    got = [
        as_array(call(rates, c, "the case " + fmt_args(c)), (3,), "your rates") for c in _SF_CASES
    ]
    want = [np.array(_ref_error_rates(*c)) for c in _SF_CASES]
    k = first_bad(got, want, 0.0, 1e-9)
    if k is None:
        return f"Matches (3.10)-(3.11) on {len(want)} random cases."
    c = _SF_CASES[k]
    U, pes, x_e, y_e, c_c, s_dot, r, bdot = c
    bad = [i for i in range(3) if not close(got[k][i], want[k][i], 0.0, 1e-9)]
    i = bad[0]
    msg = (
        f"{names[i]} is wrong for (U, psi_e*, x_e, y_e, c_c, s_dot, r, beta_dot) = {fmt_args(c)}: "
        f"got {got[k][i]:.6g}"
    )
    g = got[k][i]
    if i == 0 and close(g, U * np.cos(pes) - s_dot, 0.0, 1e-9):
        hint = "the S-F frame turns with the path: x_e_dot has -s_dot (1 - c_c y_e), not -s_dot."
    elif i == 0 and close(g, U * np.cos(pes) - s_dot * (1 + c_c * y_e), 0.0, 1e-9):
        hint = "check the sign of the curvature term: -s_dot (1 - c_c y_e) in (3.10)."
    elif i == 1 and close(g, U * np.sin(pes) + s_dot * c_c * x_e, 0.0, 1e-9):
        hint = "check the sign of the curvature term: -s_dot c_c x_e in (3.10)."
    elif i == 1 and close(g, U * np.sin(pes), 0.0, 1e-9):
        hint = "the S-F frame turns with the path: y_e_dot has the term -s_dot c_c x_e."
    elif i == 2 and close(g, r - c_c * s_dot, 0.0, 1e-9):
        hint = (
            "(3.11) differentiates psi_e* = psi_e + beta_s of (3.9): the sideslip rate beta_dot "
            "appears beside r - c_c s_dot."
        )
    elif i == 2 and close(g, r + bdot + c_c * s_dot, 0.0, 1e-9):
        hint = "the path tangent turns at psi_d_dot = c_c s_dot, which is subtracted."
    else:
        hint = (
            "rotate the inertial velocity into the S-F frame (3.6) and write it with the total "
            "speed U and the angle psi_e* between velocity and tangent."
        )
    raise Fail(msg, hint)


# U, psi_e*, x_e, k_s, and the y_e, c_c the identity must hold for
_VT_CASES = samples(
    40, 32, [(0.2, 2.0), (-np.pi, np.pi), (-20, 20), (0.05, 1.0), (-20, 20), (-0.1, 0.1)]
)


@exercise("3.2", "The virtual-target rate (3.15)", "3", "function")
def check_virtual_target_rate(s_dot):
    """Exercise 3.2: ``s_dot(U, psi_e_star, x_e, k_s)`` returns the update rate of the S-F point
    [m/s] such that V1 = (x_e^2 + y_e^2)/2 has dV1/dt = -k_s x_e^2 + U y_e sin(psi_e*).

    Parameters
    ----------
    s_dot : callable
        The student's function of U [m/s], psi_e* [rad], x_e [m] and k_s [1/s], returning
        s_dot [m/s] (the corrected (3.15), with psi_e* in place of alpha).
    """
    worst, worst_case, worst_sd = 0.0, None, None
    for U, pes, x_e, k_s, y_e, c_c in _VT_CASES:
        sd = as_number(
            call(s_dot, (U, pes, x_e, k_s), fmt_args((U, pes, x_e, k_s))), "your s_dot", "m/s"
        )
        xd, yd, _ = _ref_error_rates(U, pes, x_e, y_e, c_c, sd, 0.0, 0.0)
        dV1 = x_e * xd + y_e * yd
        target = -k_s * x_e**2 + U * y_e * math.sin(pes)
        err = abs(dV1 - target) / (1.0 + abs(target))
        if err > worst:
            worst, worst_case, worst_sd = err, (U, pes, x_e, k_s), sd
    if worst < 1e-9:
        return f"dV1/dt = -k_s x_e^2 + U y_e sin(psi_e*) holds on {len(_VT_CASES)} random states."
    U, pes, x_e, k_s = worst_case
    msg = (
        f"with (U, psi_e*, x_e, k_s) = {fmt_args(worst_case)} your s_dot = {worst_sd:.6g} m/s "
        "leaves "
        "dV1/dt != -k_s x_e^2 + U y_e sin(psi_e*)"
    )
    if close(worst_sd, U * math.cos(pes) - k_s * x_e, 0.0, 1e-9):
        hint = "with -k_s x_e, dV1/dt gets +k_s x_e^2 and V1 grows: flip the sign of that term."
    elif close(worst_sd, U * math.cos(pes), 0.0, 1e-9):
        hint = "add k_s x_e: without it dV1/dt has no -k_s x_e^2 and x_e does not converge."
    elif close(worst_sd, U + k_s * x_e, 0.0, 1e-9):
        hint = "the vehicle's speed along the path is U cos(psi_e*), not U."
    else:
        hint = (
            "write dV1/dt = x_e x_e_dot + y_e y_e_dot with (3.10): the curvature terms cancel, "
            "so choose s_dot to cancel x_e U cos(psi_e*) and leave -k_s x_e^2."
        )
    raise Fail(msg, hint)


def _ref_beta_zero_deg(params: VehicleParams = INFANTE) -> float:
    """Sideslip [deg] where the beta coefficient of (3.41) crosses 0, by root-finding."""
    a_ur = (params.m - params.Y_ur) / (params.m - params.Y_vdot)
    a_vr = (params.m + params.X_vr) / (params.m - params.X_udot)

    def beta(bs):
        return 1.0 - math.cos(bs) ** 2 * a_ur - math.sin(bs) ** 2 * a_vr

    return math.degrees(optimize.brentq(beta, 0.0, math.pi / 2, xtol=1e-14))


@exercise("3.3", "Where the beta coefficient crosses zero", "3", "number")
def check_beta_zero_crossing(angle_deg):
    """Exercise 3.3: the sideslip angle [deg], between 0 and 90, at which the coefficient of r
    in d/dt psi_e* ((3.24) = (3.41)) crosses zero for INFANTE.

    Parameters
    ----------
    angle_deg : float
        The student's sideslip angle [deg]; passes within 0.2 % of the reference.
    """
    x = as_number(angle_deg, "your angle", "deg")
    ref = _ref_beta_zero_deg()
    if close(x, ref, 2e-3):
        return "Within 0.2 % of the reference."
    if close(x, math.radians(ref), 2e-3):
        hint = "that looks like radians; the exercise asks for degrees."
    elif close(x, 90.0 - ref, 2e-3):
        hint = (
            "cos^2 and sin^2 are swapped: u^2/U^2 = cos^2(beta_s) multiplies (m - Y_ur)/(m - "
            "Y_vdot)."
        )
    elif x >= 89.9:
        hint = (
            "the thesis claims the coefficient is always > 0 ((3.41)-(3.44)); evaluate it: it "
            "crosses zero well below 90 deg."
        )
    else:
        hint = (
            "beta = 1 - cos^2(beta_s) (m - Y_ur)/(m - Y_vdot) "
            "- sin^2(beta_s) (m + X_vr)/(m - X_udot); solve beta = 0 for sin^2(beta_s) with "
            "INFANTE's coefficients."
        )
    raise Fail(f"{x:.6g} deg is not where the coefficient crosses zero", hint)


@dataclass(frozen=True)
class SteadyTurn:
    """A steady turn of the 3-DOF model (:func:`steady_turn`).

    Parameters
    ----------
    R : float
        Radius of the circle [m].
    u, v : float
        Surge and sway speed [m/s].
    r : float
        Yaw rate [rad/s], > 0 counter-clockwise.
    delta_r : float
        Rudder angle that holds the turn [rad].
    thrust : float
        Thrust that holds the speed [N].
    beta_s : float
        Sideslip angle atan2(v, u) [rad].
    """

    R: float
    u: float
    v: float
    r: float
    delta_r: float
    thrust: float
    beta_s: float


def steady_turn(
    R: float, u: float = 1.0, direction: int = 1, params: VehicleParams = INFANTE
) -> SteadyTurn:
    """The steady turn at surge speed u [m/s] on a circle of radius R [m] (reference of
    exercise 3.4).

    Setting u_dot = v_dot = r_dot = 0 in (3.2)-(3.4) with U / abs(r) = R, U = sqrt(u^2 + v^2):
    the yaw equation (3.4) gives delta_r in terms of (v, r), the sway equation (3.3) then fixes
    v (solved by bracketing and :func:`scipy.optimize.brentq`), and the surge equation (3.2)
    gives the thrust. It is the equilibrium that a path-following law reaches on a circle.

    Parameters
    ----------
    R : radius [m], > 0
    u : surge speed [m/s], > 0
    direction : +1 counter-clockwise (r > 0, psi increasing) or -1 clockwise
    params : the vehicle

    Raises
    ------
    ValueError
        for R or u not finite and > 0, a direction other than +1 or -1, or when no steady turn
        with a sideslip below 45 deg exists.
    """
    R = float(R)
    u = float(u)
    if not (math.isfinite(R) and R > 0):
        raise ValueError(f"R must be finite and > 0 m, got {R!r}")
    if not (math.isfinite(u) and u > 0):
        raise ValueError(f"u must be finite and > 0 m/s, got {u!r}")
    if direction not in (1, -1) or isinstance(direction, bool):
        raise ValueError(f"direction must be +1 or -1, got {direction!r}")
    p = params

    def rudder(v, r):  # from (3.4) = 0
        n = p.N_vv * v * abs(v) + p.N_rr * r * abs(r) + p.N_ur * u * r + p.N_uv * u * v
        return -n / (p.N_uudr * u * u)

    def sway(v):  # (3.3) = 0 with delta_r from (3.4) and r from the radius
        r = direction * math.hypot(u, v) / R
        return (
            -(p.m - p.Y_ur) * u * r
            + p.Y_uv * u * v
            + p.Y_vv * v * abs(v)
            + p.Y_uudr * u * u * rudder(v, r)
        )

    vs = np.linspace(-u, u, 4001)  # sideslip within 45 deg
    f = np.array([sway(v) for v in vs])
    idx = np.flatnonzero(np.sign(f[1:]) != np.sign(f[:-1]))
    if idx.size == 0:
        raise ValueError(
            f"R = {R:g} m at u = {u:g} m/s has no steady turn with sideslip below 45 deg"
        )
    k = idx[np.argmin(np.abs(vs[idx]))]
    v = optimize.brentq(sway, vs[k], vs[k + 1], xtol=1e-15)
    r = direction * math.hypot(u, v) / R
    dr = rudder(v, r)
    T = -(p.m + p.X_vr) * v * r - p.X_uu * u * abs(u)
    return SteadyTurn(R, u, v, r, dr, T, math.atan2(v, u))


#: Radius [m] and surge speed [m/s] of exercise 3.4 (a counter-clockwise circle).
E34_RADIUS, E34_SPEED = 50.0, 1.0


@exercise("3.4", "The steady-turn rudder on a circle", "3", "number")
def check_steady_turn_rudder(delta_r):
    """Exercise 3.4: the rudder angle [rad] that holds INFANTE on a counter-clockwise circle of
    radius 50 m at u = 1 m/s in steady state.

    Parameters
    ----------
    delta_r : float
        The student's rudder angle [rad]; passes within 1 % of the reference.
    """
    x = as_number(delta_r, "your rudder angle", "rad")
    ref = steady_turn(E34_RADIUS, E34_SPEED).delta_r
    if close(x, ref, 0.01):
        return "Within 1 % of the reference."
    # the linearised estimate: drop v abs(v), r abs(r), and take r = u / R
    p, u, r = INFANTE, E34_SPEED, E34_SPEED / E34_RADIUS
    M = np.array([[p.Y_uv * u, p.Y_uudr * u * u], [p.N_uv * u, p.N_uudr * u * u]])
    lin = np.linalg.solve(M, [(p.m - p.Y_ur) * u * r, -p.N_ur * u * r])[1]
    if close(x, -ref, 0.01):
        hint = (
            "right size, wrong sign. INFANTE is directionally unstable: once it turns, it holds "
            "the turn with the rudder the other way from the one that started it. Check the sign "
            "of r_dot in (3.4) at your answer."
        )
    elif close(x, math.degrees(ref), 0.01):
        hint = "that looks like degrees; the exercise asks for radians."
    elif close(x, lin, 0.03):
        hint = (
            "that is the linearised estimate; keep v abs(v) and r abs(r) and U = sqrt(u^2 + v^2) "
            "in the steady-state equations: the error is about 25 %."
        )
    else:
        hint = (
            "set v_dot = r_dot = 0 in (3.3)-(3.4) with r = U / R, U = sqrt(u^2 + v^2): (3.4) gives "
            "delta_r as a function of v, then (3.3) is one equation for v."
        )
    raise Fail(f"{x:.6g} rad does not hold the 50 m circle", hint)


# --------------------------------------------------------------------------------------------
# Backstepping steps of the corrected law (notebooks/03c_proof_closure): the student writes a
# virtual control or a dV/dt; the checker differentiates V along the resulting vector field
# with auvlib.lyapunov.check_rate on seeded states, then names the typical mistake.
# --------------------------------------------------------------------------------------------

_B_LO, _B_HI = INFANTE.N_uudr * 2.0**2 / INFANTE.I_r, INFANTE.N_uudr * 0.5**2 / INFANTE.I_r
#: Number of sampled states of each backstepping check.
N_BACKSTEP = 200


def _student_column(func, X, what: str, unit: str) -> np.ndarray:
    """The student's function on every row of X (floats in, one number out), or Fail."""
    out = np.empty(X.shape[0])
    for i, row in enumerate(X):
        args = tuple(float(a) for a in row)
        out[i] = as_number(call(func, args, fmt_args(args)), what, unit)
    return out


def _rate_check(V, W, f, X):
    """auvlib.lyapunov.check_rate with the checkers' settings (imported here: the exercise
    package must stay importable without compiling the library's kernels)."""
    from ..lyapunov import check_rate

    return check_rate(lambda t, Y: V(Y), lambda t, Y: W(Y), f, X, sign="any", rtol=1e-6)


def _diagnose(got, mistakes, hint_else):
    """The hint of the first typical mistake that got reproduces on every state."""
    for wrong, hint in mistakes:
        if close(got, wrong, 1e-9, 1e-12):
            return hint
    return hint_else


# psi_bar [rad], phi_1 [rad/s], beta_u [-], K_psi [1/s]
_R0_CASES = samples(N_BACKSTEP, 35, [(-1.0, 1.0), (-0.05, 0.05), (0.46, 1.0), (0.05, 1.0)])


@exercise("3.5", "Backstepping step 1: the virtual yaw rate r_0", "3", "function")
def check_virtual_yaw_rate(r_0):
    """Exercise 3.5: ``r_0(psi_bar, phi_1, beta_u, K_psi)`` returns the desired yaw rate
    [rad/s] such that, with psi_bar_dot = beta_u r + phi_1 and r = r_0, V2 = psi_bar^2 / 2 has
    dV2/dt = -K_psi psi_bar^2 (the corrected (3.22)-(3.23) at gamma = 0).

    The checker evaluates the student's r_0 on seeded states and compares the rate of V2 along
    the resulting field with the claim (:func:`auvlib.lyapunov.check_rate`).

    Parameters
    ----------
    r_0 : callable
        The student's function of psi_bar [rad], phi_1 [rad/s] (the terms of psi_bar_dot
        without r), beta_u (the coefficient of r, > 0) and K_psi [1/s], returning r_0 [rad/s].
    """
    X = _R0_CASES
    got = _student_column(r_0, X, "your r_0", "rad/s")

    def f(t, Y):
        dY = np.zeros_like(Y)
        dY[:, 0] = Y[:, 2] * got + Y[:, 1]
        return dY

    rep = _rate_check(lambda Y: 0.5 * Y[:, 0] ** 2, lambda Y: -Y[:, 3] * Y[:, 0] ** 2, f, X)
    if rep.passed:
        return f"dV2/dt = -K_psi psi_bar^2 holds on {rep.n} sampled states."
    pb, phi, bu, K = X.T
    mistakes = [
        (
            (K * pb - phi) / bu,
            "flipped sign: with +K_psi psi_bar the term K_psi psi_bar^2 makes V2 grow; the "
            "virtual control must push psi_bar towards zero.",
        ),
        (
            -K * pb / bu,
            "missing term: r_0 must also cancel phi_1, the part of psi_bar_dot that does not "
            "depend on r, or dV2/dt keeps psi_bar phi_1, which has no sign.",
        ),
        (
            (-K * pb + phi) / bu,
            "check the sign of phi_1: beta_u r_0 + phi_1 must equal -K_psi psi_bar.",
        ),
        (
            -K * pb - phi,
            "wrong coefficient: r enters psi_bar_dot multiplied by beta_u, so divide by beta_u.",
        ),
        (
            (-K * pb - phi) * bu,
            "wrong coefficient: r enters multiplied by beta_u, so r_0 is divided by beta_u, "
            "not multiplied.",
        ),
    ]
    k = rep.worst
    hint = _diagnose(
        got,
        mistakes,
        "choose r_0 so that beta_u r_0 + phi_1 = -K_psi psi_bar, then dV2/dt = psi_bar "
        "psi_bar_dot is -K_psi psi_bar^2.",
    )
    raise Fail(
        f"with (psi_bar, phi_1, beta_u, K_psi) = {fmt_args(X[k])} your r_0 = {got[k]:.6g} rad/s "
        f"gives dV2/dt = {rep.numeric[k]:.6g}, not -K_psi psi_bar^2 = {rep.claimed[k]:.6g} "
        f"(max relative error {rep.max_rel_error:.2g} on {rep.n} states)",
        hint,
    )


# z1_bar [rad], z2 [rad/s], f_r [rad/s^2], b [1/s^2], r_c_dot [rad/s^2], beta_u, K_psi, K_r
_RUDDER_CASES = samples(
    N_BACKSTEP,
    36,
    [
        (-1.0, 1.0),
        (-0.1, 0.1),
        (-0.01, 0.01),
        (_B_LO, _B_HI),
        (-0.02, 0.02),
        (0.46, 1.0),
        (0.05, 1.0),
        (0.05, 1.0),
    ],
)


@exercise("3.6", "Backstepping step 2: the rudder command", "3", "function")
def check_rudder_command(delta_r0):
    """Exercise 3.6: ``delta_r0(z1, z2, f_r, b, r_c_dot, beta_u, K_r)`` returns the rudder
    [rad] such that, with z1_dot = -K_psi z1 + beta_u z2 (step 1 done) and
    z2_dot = f_r + b delta_r - r_c_dot (z2 = r - r_c, (3.32) with the filtered command),
    V = (z1^2 + z2^2)/2 has dV/dt = -K_psi z1^2 - K_r z2^2 (the corrected (3.36), without
    saturation).

    The checker evaluates the student's rudder on seeded states and compares the rate of V
    along the resulting field with the claim (:func:`auvlib.lyapunov.check_rate`).

    Parameters
    ----------
    delta_r0 : callable
        The student's function of z1 [rad], z2 [rad/s], f_r [rad/s^2] (r_dot without the
        rudder), b = N_uudr u^2 / (I_z - N_rdot) [1/s^2] (< 0 for INFANTE), r_c_dot
        [rad/s^2], beta_u and K_r [1/s], returning delta_r0 [rad].
    """
    X = _RUDDER_CASES
    z1, z2, fr, b, rcd, bu, Kpsi, Kr = X.T
    # the student's function does not take K_psi: it is the first step's gain
    got = _student_column(delta_r0, X[:, [0, 1, 2, 3, 4, 5, 7]], "your delta_r0", "rad")

    def f(t, Y):
        dY = np.zeros_like(Y)
        dY[:, 0] = -Y[:, 6] * Y[:, 0] + Y[:, 5] * Y[:, 1]
        dY[:, 1] = Y[:, 2] + Y[:, 3] * got - Y[:, 4]
        return dY

    rep = _rate_check(
        lambda Y: 0.5 * (Y[:, 0] ** 2 + Y[:, 1] ** 2),
        lambda Y: -Y[:, 6] * Y[:, 0] ** 2 - Y[:, 7] * Y[:, 1] ** 2,
        f,
        X,
    )
    if rep.passed:
        return f"dV/dt = -K_psi z1^2 - K_r z2^2 holds on {rep.n} sampled states."
    mistakes = [
        (
            (-Kr * z2 - fr + rcd) / b,
            "missing term: step 1 leaves the cross term beta_u z1 z2 in dV/dt; the rudder must "
            "cancel it with -beta_u z1 (the backstepping term).",
        ),
        (
            (-Kr * z2 - fr + rcd + bu * z1) / b,
            "flipped sign of the backstepping term: +beta_u z1 doubles the cross term "
            "beta_u z1 z2 instead of cancelling it.",
        ),
        (
            (Kr * z2 - fr + rcd - bu * z1) / b,
            "flipped sign: +K_r z2 makes K_r z2^2 positive; the damping term is -K_r z2.",
        ),
        (
            (-Kr * z2 - fr - bu * z1) / b,
            "missing term: z2 = r - r_c, so z2_dot contains -r_c_dot; the rudder must supply "
            "+r_c_dot (the command filter gives it exactly).",
        ),
        (
            -Kr * z2 - fr + rcd - bu * z1,
            "wrong coefficient: the rudder enters r_dot as b delta_r, so divide by b.",
        ),
        (
            (-Kr * z2 - fr + rcd - bu * z1) * b,
            "wrong coefficient: divide by b, the rudder's yaw authority, do not multiply.",
        ),
    ]
    k = rep.worst
    hint = _diagnose(
        got,
        mistakes,
        "write dV/dt = z1 z1_dot + z2 z2_dot and choose b delta_r so that z2_dot = -K_r z2 - "
        "beta_u z1.",
    )
    raise Fail(
        f"with (z1, z2, f_r, b, r_c_dot, beta_u, K_r) = "
        f"{fmt_args(X[k, [0, 1, 2, 3, 4, 5, 7]])} your delta_r0 = {got[k]:.6g} rad gives "
        f"dV/dt = {rep.numeric[k]:.6g}, not {rep.claimed[k]:.6g} (max relative error "
        f"{rep.max_rel_error:.2g} on {rep.n} states)",
        hint,
    )


# z1_bar [rad], z2_bar [rad/s], K_psi, K_r [1/s], beta_u, cross [rad/s]
_V4_CASES = samples(
    N_BACKSTEP,
    37,
    [(-1.0, 1.0), (-0.1, 0.1), (0.05, 1.0), (0.05, 1.0), (0.46, 1.0), (-0.2, 0.2)],
)


@exercise("3.7", "Backstepping: dV4/dt with the cross term", "3", "function")
def check_v4_rate(v4_dot):
    """Exercise 3.7: ``v4_dot(z1_bar, z2_bar, K_psi, K_r, beta_u, cross)`` returns dV4/dt
    [1/s] for V4 = (z1_bar^2 + z2_bar^2)/2 along the compensated error dynamics of the
    corrected law, z1_bar_dot = -K_psi z1_bar - cross + beta_u z2_bar and
    z2_bar_dot = -K_r z2_bar - beta_u z1_bar (cross = gamma U y_e (sin psi_e* - sin alpha) /
    psi_bar, the Lapierre-Soetanto term).

    The checker compares the student's expression with the rate of V4 along that field on
    seeded states (:func:`auvlib.lyapunov.check_rate`).

    Parameters
    ----------
    v4_dot : callable
        The student's function of z1_bar [rad], z2_bar [rad/s], K_psi, K_r [1/s], beta_u and
        cross [rad/s], returning dV4/dt [in the units of V4 per s].
    """
    X = _V4_CASES
    got = _student_column(v4_dot, X, "your dV4/dt", "1/s")

    def f(t, Y):
        dY = np.zeros_like(Y)
        dY[:, 0] = -Y[:, 2] * Y[:, 0] - Y[:, 5] + Y[:, 4] * Y[:, 1]
        dY[:, 1] = -Y[:, 3] * Y[:, 1] - Y[:, 4] * Y[:, 0]
        return dY

    rep = _rate_check(lambda Y: 0.5 * (Y[:, 0] ** 2 + Y[:, 1] ** 2), lambda Y: got, f, X)
    if rep.passed:
        return f"Your dV4/dt matches the rate along the field on {rep.n} sampled states."
    z1, z2, Kpsi, Kr, bu, cr = X.T
    right = -Kpsi * z1**2 - Kr * z2**2 - z1 * cr
    mistakes = [
        (
            -Kpsi * z1**2 - Kr * z2**2,
            "missing term: the cross term -z1_bar cross stays in dV4/dt; -K_psi z1_bar^2 - K_r "
            "z2_bar^2 alone is exact only at gamma = 0.",
        ),
        (
            -Kpsi * z1**2 - Kr * z2**2 + z1 * cr,
            "flipped sign: z1_bar_dot contains -cross, so dV4/dt has -z1_bar cross.",
        ),
        (
            2.0 * right,
            "wrong coefficient: V4 = (z1_bar^2 + z2_bar^2)/2, so dV4/dt = z1_bar z1_bar_dot + "
            "z2_bar z2_bar_dot, without a factor 2.",
        ),
        (
            right + 2.0 * bu * z1 * z2,
            "the beta_u terms cancel: +beta_u z1_bar z2_bar from z1_bar_dot and -beta_u z2_bar "
            "z1_bar from z2_bar_dot.",
        ),
    ]
    k = rep.worst
    hint = _diagnose(
        got,
        mistakes,
        "expand dV4/dt = z1_bar z1_bar_dot + z2_bar z2_bar_dot with the two rates given.",
    )
    raise Fail(
        f"with (z1_bar, z2_bar, K_psi, K_r, beta_u, cross) = {fmt_args(X[k])} your dV4/dt = "
        f"{got[k]:.6g}, the rate along the field is {rep.numeric[k]:.6g} (max relative error "
        f"{rep.max_rel_error:.2g} on {rep.n} states)",
        hint,
    )
