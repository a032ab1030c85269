"""The exercises of chapter 4 (formations): checkers and their references."""

from __future__ import annotations

import math

import numpy as np

from .core import (
    Fail,
    angle_diff,
    as_array,
    as_number,
    as_pair,
    call,
    close,
    exercise,
    first_bad,
    fmt_args,
    samples,
)

__all__ = [
    "check_desired_point",
    "check_triangle_angles",
    "check_follower_speed",
    "check_outer_follower_speed",
    "check_sideslip_rate",
]


# --------------------------------------------------------------------------------------------
# Chapter 4: formations (references written here from (4.9))
# --------------------------------------------------------------------------------------------


def _ref_desired_point(x_L, y_L, psi_L, d, theta_delta):
    """(4.9)."""
    return x_L + d * math.cos(theta_delta - psi_L), y_L - d * math.sin(theta_delta - psi_L)


_DP_CASES = samples(40, 41, [(-100, 100), (-100, 100), (-np.pi, np.pi), (0, 30), (-np.pi, np.pi)])


@exercise("4.1", "The desired follower point (4.9)", "4", "function")
def check_desired_point(point):
    """Exercise 4.1: ``point(x_L, y_L, psi_L, d, theta_delta)`` returns (x_Fd, y_Fd) of (4.9).

    Parameters
    ----------
    point : callable
        The student's function of the leader's position [m] and heading [rad], the distance
        d [m] and the angle theta_delta [rad], returning the desired point (x_Fd, y_Fd) [m].
    """
    got = [as_array(call(point, c, fmt_args(c)), (2,), "your point") for c in _DP_CASES]
    want = [np.array(_ref_desired_point(*c)) for c in _DP_CASES]
    k = first_bad(got, want, 0.0, 1e-9)
    if k is None:
        return f"Matches (4.9) on {len(want)} random leader poses and offsets."
    c = _DP_CASES[k]
    x_L, y_L, psi_L, d, th = c
    g = got[k]
    msg = (
        f"for (x_L, y_L, psi_L, d, theta_delta) = {fmt_args(c)} your point is {fmt_args(g)} m, "
        f"(4.9) gives {fmt_args(want[k])} m"
    )
    if close(g, [x_L + d * math.cos(th - psi_L), y_L + d * math.sin(th - psi_L)], 0, 1e-9):
        hint = "your point is the mirror image: (4.9) subtracts d sin(theta_delta - psi_L) in y."
    elif close(g, [x_L + d * math.cos(th + psi_L), y_L + d * math.sin(th + psi_L)], 0, 1e-9):
        hint = (
            "(4.9) measures theta_delta the other way round: its angle is theta_delta - psi_L, "
            "so the point sits at the angle psi_L - theta_delta from the x axis."
        )
    elif close(g, [x_L + d * math.sin(th - psi_L), y_L - d * math.cos(th - psi_L)], 0, 1e-9):
        hint = "cos and sin are swapped: the x offset is d cos(theta_delta - psi_L)."
    else:
        hint = (
            "the point is the leader's position plus the offset (a, b) = (d cos(theta_delta), "
            "-d sin(theta_delta)) of the leader's body axes, rotated by psi_L."
        )
    raise Fail(msg, hint)


#: The triangle of exercises 4.2 and 4.4: distance [m] and half-angle [rad] from the stern line.
TRIANGLE_D, TRIANGLE_HALF_ANGLE = 10.0, math.pi / 6


@exercise("4.2", "The triangle's angles", "4", "number")
def check_triangle_angles(angles):
    """Exercise 4.2: (theta_delta of the port follower, theta_delta of the starboard follower)
    [rad] for the triangle with both followers d = 10 m from the leader, 30 deg either side of
    straight behind. Angles are compared modulo 2 pi.

    Parameters
    ----------
    angles : tuple of two floats
        The student's (port, starboard) theta_delta [rad].
    """
    port, stbd = as_pair(angles, "your answer", "rad")
    ref = (math.pi - TRIANGLE_HALF_ANGLE, -(math.pi - TRIANGLE_HALF_ANGLE))

    def same(a, b, tol=1e-3):
        return abs(float(angle_diff(a, b))) < tol

    if same(port, ref[0]) and same(stbd, ref[1]):
        return "Both angles within 1e-3 rad of the reference (modulo 2 pi)."
    msg = f"({port:.6g}, {stbd:.6g}) rad are not the two followers' angles"
    if same(port, ref[1]) and same(stbd, ref[0]):
        hint = (
            "port and starboard are swapped. In (4.9) the offset to starboard is "
            "b = -d sin(theta_delta): theta_delta = +pi/2 is abeam to port."
        )
    elif same(port, TRIANGLE_HALF_ANGLE) or same(stbd, -TRIANGLE_HALF_ANGLE):
        hint = (
            "those angles put the followers ahead of the leader: theta_delta = pi is straight "
            "behind."
        )
    elif same(math.radians(port), ref[0]) or same(math.radians(stbd), ref[1]):
        hint = "those look like degrees; the exercise asks for radians."
    else:
        hint = (
            "(a, b) = (d cos(theta_delta), -d sin(theta_delta)) in the leader's axes, a forward, "
            "b to starboard: behind means a < 0, port means b < 0."
        )
    raise Fail(msg, hint)


def _ref_follower_speed(U_L, R, a, b):
    """Speed [m/s] of the body-fixed point (a, b) of a leader on a counter-clockwise circle of
    radius R at speed U_L without sideslip: V_d = R(psi)(U_L - r b, r a), r = U_L / R."""
    r = U_L / R
    return math.hypot(U_L - r * b, r * a)


_FS_CASES = samples(40, 43, [(0.5, 2.0), (15.0, 200.0), (-12.0, 12.0), (-12.0, 12.0)])


@exercise("4.3", "A follower's speed on a circle", "4", "function")
def check_follower_speed(speed):
    """Exercise 4.3: ``speed(U_L, R, a, b)`` returns the speed [m/s] of the desired point at body
    offset (a forward, b to starboard) [m] of a leader on a counter-clockwise circle of radius R
    [m] at speed U_L [m/s], without sideslip.

    Parameters
    ----------
    speed : callable
        The student's function of U_L [m/s], R [m], a [m] and b [m], returning a speed [m/s].
    """
    got = [as_number(call(speed, c, fmt_args(c)), "your speed", "m/s") for c in _FS_CASES]
    want = [_ref_follower_speed(*c) for c in _FS_CASES]
    k = first_bad(got, want, 1e-9, 1e-12)
    if k is None:
        return f"Matches the rigid-rotation speed on {len(want)} random cases."
    U_L, R, a, b = _FS_CASES[k]
    g = got[k]
    msg = f"for (U_L, R, a, b) = {fmt_args(_FS_CASES[k])} your speed is {g:.6g} m/s"
    if close(g, U_L * math.hypot(a, R + b) / R, 1e-9):
        hint = (
            "which side is the centre? With r > 0 the heading turns towards starboard (+y), so "
            "the centre is at (0, +R) in the leader's axes and a starboard offset b > 0 is inside."
        )
    elif close(g, U_L * (R - b) / R, 1e-9):
        hint = (
            "the along-track offset a moves the point away from the centre too: use the "
            "distance sqrt(a^2 + (R - b)^2)."
        )
    else:
        hint = (
            "the leader and its desired point rotate rigidly about the centre at r = U_L / R: the "
            "point's speed is r times its distance from the centre."
        )
    raise Fail(msg, hint)


#: Leader speed [m/s] and circle radius [m] of exercise 4.4.
E44_SPEED, E44_RADIUS = 1.0, 20.0


@exercise("4.4", "The outer follower's speed and Table 4.4", "4", "number")
def check_outer_follower_speed(U_F):
    """Exercise 4.4: the steady speed [m/s] of the outer follower of the triangle of exercise 4.2
    when the leader runs a counter-clockwise circle of 20 m radius at 1 m/s.

    Parameters
    ----------
    U_F : float
        The student's speed [m/s].
    """
    x = as_number(U_F, "your speed", "m/s")
    a = TRIANGLE_D * math.cos(math.pi - TRIANGLE_HALF_ANGLE)
    b = TRIANGLE_D * math.sin(TRIANGLE_HALF_ANGLE)
    ref = _ref_follower_speed(E44_SPEED, E44_RADIUS, a, -b)  # port follower: outside
    if close(x, ref, 2e-3):
        return "Within 0.2 % of the reference."
    inner = _ref_follower_speed(E44_SPEED, E44_RADIUS, a, b)
    if close(x, inner, 2e-3):
        hint = (
            "that is the inner (starboard) follower: the centre of a counter-clockwise turn is "
            "to starboard."
        )
    elif close(x, E44_SPEED * (E44_RADIUS + b) / E44_RADIUS, 2e-3):
        hint = (
            "include the along-track offset a = d cos(theta_delta): it moves the point away "
            "from the centre."
        )
    elif close(x, 1.1, 1e-3):
        hint = "1.1 m/s is the thesis's Table 4.4 bound; compute the speed the geometry demands."
    else:
        hint = "use your function of exercise 4.3 with (a, b) of the port follower of exercise 4.2."
    raise Fail(f"{x:.6g} m/s is not the outer follower's steady speed", hint)


# u_L [m/s], v_L [m/s], u_L_dot, v_L_dot [m/s^2]
_SIDESLIP_CASES = samples(200, 45, [(0.5, 2.0), (-0.3, 0.3), (-0.05, 0.05), (-0.05, 0.05)])


@exercise("4.5", "The leader's sideslip rate in (4.22)", "4", "function")
def check_sideslip_rate(beta_dot):
    """Exercise 4.5: ``beta_dot(u_L, v_L, u_L_dot, v_L_dot)`` returns the rate [rad/s] of the
    leader's sideslip beta_L = atan2(v_L, u_L), the term of d psi_bar_EF/dt in (4.22) (printed
    with U_L where U_L^2 belongs, errata 12).

    The checker differentiates beta_L numerically along u_dot = u_L_dot, v_dot = v_L_dot on
    seeded states (:func:`auvlib.lyapunov.check_rate`) and compares.

    Parameters
    ----------
    beta_dot : callable
        The student's function of u_L, v_L [m/s] and u_L_dot, v_L_dot [m/s^2], returning
        d beta_L / dt [rad/s].
    """
    from ..lyapunov import check_rate  # lazily: the exercises import without the kernels

    X = _SIDESLIP_CASES
    got = np.array(
        [
            as_number(call(beta_dot, tuple(map(float, row)), fmt_args(row)), "your rate", "rad/s")
            for row in X
        ]
    )

    def f(t, Y):
        dY = np.zeros_like(Y)
        dY[:, 0], dY[:, 1] = Y[:, 2], Y[:, 3]
        return dY

    rep = check_rate(
        lambda t, Y: np.arctan2(Y[:, 1], Y[:, 0]), lambda t, Y: got, f, X, sign="any", rtol=1e-6
    )
    if rep.passed:
        return f"Matches d beta_L/dt along the flow on {rep.n} sampled states."
    u, v, ud, vd = X.T
    U2 = u * u + v * v
    mistakes = [
        (
            (u * vd - v * ud) / np.sqrt(U2),
            "wrong coefficient: that is (4.22) as printed, divided by U_L; the derivative of "
            "atan2(v, u) divides by U_L^2 = u^2 + v^2 (errata item 12).",
        ),
        ((v * ud - u * vd) / U2, "flipped sign: d/dt atan2(v, u) = (u v_dot - v u_dot) / U^2."),
        (
            u * vd / U2,
            "missing term: the surge acceleration also turns the velocity: -v u_dot / U^2.",
        ),
        ((u * vd - v * ud) / (u * u), "divide by U^2 = u^2 + v^2, not by u^2."),
    ]
    hint = next(
        (h for w, h in mistakes if close(got, w, 1e-9, 1e-12)),
        "differentiate beta_L = atan2(v_L, u_L) with the chain rule: d atan2(y, x) = (x dy - y "
        "dx) / (x^2 + y^2).",
    )
    k = rep.worst
    raise Fail(
        f"with (u_L, v_L, u_L_dot, v_L_dot) = {fmt_args(X[k])} your rate is {got[k]:.6g} rad/s, "
        f"the rate along the flow is {rep.numeric[k]:.6g} (max relative error "
        f"{rep.max_rel_error:.2g} on {rep.n} states)",
        hint,
    )
