"""A control-barrier-function safety filter on every follower's thrust and rudder (chapter 4).

The formation laws know nothing of the other vehicles. :mod:`.avoidance`'s avoid-robot schema is
a heuristic: nothing proves it, and from random starts pairs still pass closer than the safety
radius. This filter gives a condition that can be checked, and a guarantee under stated
assumptions. The formation law's (T, delta_r) is the nominal command; the filter changes it as
little as possible so that every pair keeps a barrier condition, within the actuator limits.

**Barrier.** INFANTE is second order in position: thrust sets u_dot, the rudder r_dot (3.2)-(3.4),
and the rudder reaches the position only through the heading. So each vehicle carries a
look-ahead point z = p + l (cos psi, sin psi), l > 0 ahead of its centre, whose acceleration
the rudder reaches directly:

    z_dot = R(psi) (u, v + l r) + V_c,
    z_ddot = R(psi) (u_dot - r (v + l r), v_dot + l r_dot + r u)          (constant current V_c)

with (u_dot, v_dot, r_dot) of (3.2)-(3.4) affine in (T, delta_r). For a pair (i, j), with
q = z_i - z_j and w = z_dot_i - z_dot_j,

    h = q.q - D^2,  D = r_s + 2 l,  h_dot = 2 q.w,  h_ddot = 2 w.w + 2 q.(z_ddot_i - z_ddot_j).

Since abs(p_i - p_j) >= abs(z_i - z_j) - 2 l, h >= 0 keeps the centres at least r_s apart. h has
relative degree 2 in the commands, so the filter enforces the high-order (exponential) barrier
condition (Nguyen and Sreenath 2016; Xiao and Belta 2019) with psi_1 = h_dot + lambda h:

    psi_1_dot + lambda psi_1 = h_ddot + 2 lambda h_dot + lambda^2 h >= 0,                 (C)

which is affine in (T_i, delta_r_i). **Who yields**: the leader and a failed vehicle do not; a
follower facing one enforces (C) in full with the other's actual acceleration. Two followers
share (C) (Wang, Ames and Egerstedt 2017): each enforces 2 q.z_ddot_own + (2 w.w + 2 lambda
h_dot + lambda^2 h)/2 >= 0 with its own acceleration only, and the two halves add to (C).

**The quadratic program.** Per follower: minimise ((T - T_0)/T_max)^2 + ((delta_r - delta_r0)
/delta_max)^2 over the actuator box T_min <= T <= T_max, abs(delta_r) <= delta_max, subject to
one affine constraint (C) per other vehicle. In two variables it is solved exactly by
enumeration (:func:`box_qp`): the minimiser is the nominal, a projection onto one constraint
line, or a vertex where two meet. Constraints that the whole box satisfies are dropped first.

**Guarantee.** If (i) every pair starts in C = {h >= 0, psi_1 >= 0}, (ii) every follower's
program is feasible at every instant, and (iii) the plant is the model the filter uses (the
law's coefficients, a constant known current, the thrust efficiency of the plant block), then
psi_1_dot >= -lambda psi_1 gives psi_1(t) >= psi_1(0) e^(-lambda t) >= 0, hence h_dot >= -lambda
h and h(t) >= h(0) e^(-lambda t) >= 0: no pair comes closer than r_s, whatever the leader does.

**When it cannot.** The box is small: at u = 1 m/s the rudder gives at most abs(N_uudr) u^2
delta_max / (I_z - N_rdot) = 0.032 rad/s^2 and the thrust u_dot in [-0.061, 0.078] m/s^2, both
shrinking with speed. A pair closing fast at short range, a leader that turns into a follower,
or a start outside C can leave no feasible command. The filter then applies the box point of the
arrangement's vertices with the largest worst margin (the constraints are normalised, so a
margin is a distance in the scaled command plane: not the exact minimax, but bounded and
deterministic), and the loop counts the instant in its ``cbf_infeasible`` signal. Only then,
or with a model error, can the guarantee fail.

The backstepping law's compensation state xi_2 (step 7 of :mod:`.backstepping`) sees the filter
as it sees the rudder limit, so its V_4F claim stays true with the filter on.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ... import validate
from ..._jit import jit
from ...formation import Formation
from ...models import nu_dot_kernel
from ...params import INFANTE_RIGID_BODY, coefficients_kernel
from .backstepping import GAINS, I_XI2
from .vector import PL, SAFETY_MODES, SF, H, has_failed, state_offset, vehicle_kinematics

__all__ = [
    "HULL_LENGTH",
    "DEFAULT_RADIUS_HULLS",
    "SAFETY_MODES",
    "SafetyFilter",
    "box_qp",
    "lookahead_state",
    "cbf_filter",
    "compensate",
    "pair_barrier",
    "outside_safe_set",
]

#: INFANTE's length [m] (:data:`auvlib.params.INFANTE_RIGID_BODY`), the unit of the radius.
HULL_LENGTH = float(INFANTE_RIGID_BODY.L)
#: Default safety radius in hull lengths: 1.2 L = 5.06 m for INFANTE (two hulls cannot touch
#: whatever their headings once their centres are more than one length apart).
DEFAULT_RADIUS_HULLS = 1.2
_G = GAINS.index
_TOL = 1e-9


@dataclass(frozen=True)
class SafetyFilter:
    """Which safety scheme the followers fly, and the barrier filter's settings.

    Parameters
    ----------
    mode : str
        "cbf" (this module's filter, the avoid-robot schema off), "heuristic" (the avoid-robot
        schema of :mod:`.avoidance` alone, as before this filter existed) or "off" (neither).
    radius_hulls : float
        Safety radius r_s in hull lengths, in [1, 5] (default 1.2).
    hull_length : float
        The hull length L [m] the radius is counted in, > 0 (default INFANTE's 4.215 m).
    lookahead_hulls : float
        Look-ahead l of the barrier's points in hull lengths, in (0, 1] (default 0.25: about a
        metre ahead of the centre). The filter keeps those points D = r_s + 2 l apart.
    rate : float
        lambda of the barrier condition (C) [1/s], > 0 (default 0.1: at 20 m the filter allows
        a closing speed of about lambda (d^2 - D^2) / (2 d) = 0.8 m/s).
    """

    mode: str = "cbf"
    radius_hulls: float = DEFAULT_RADIUS_HULLS
    hull_length: float = HULL_LENGTH
    lookahead_hulls: float = 0.25
    rate: float = 0.1

    def __post_init__(self):
        validate.choice("mode", self.mode, SAFETY_MODES)
        r = validate.real("radius_hulls", self.radius_hulls, 1.0, 5.0, unit="hull lengths")
        object.__setattr__(self, "radius_hulls", r)
        object.__setattr__(self, "hull_length", validate.positive("hull_length", self.hull_length))
        la = validate.real("lookahead_hulls", self.lookahead_hulls, 0.0, 1.0, lo_open=True)
        object.__setattr__(self, "lookahead_hulls", la)
        object.__setattr__(self, "rate", validate.positive("rate", self.rate, "1/s"))

    @property
    def radius(self) -> float:
        """The safety radius r_s [m]."""
        return self.radius_hulls * self.hull_length

    @property
    def lookahead(self) -> float:
        """The look-ahead l [m]."""
        return self.lookahead_hulls * self.hull_length

    @property
    def barrier_distance(self) -> float:
        """D = r_s + 2 l [m], the distance the filter keeps the look-ahead points apart."""
        return self.radius + 2.0 * self.lookahead

    def check_formation(self, formation: Formation) -> None:
        """ValueError unless the shape leaves room for the barrier (D below its closest places).

        Parameters
        ----------
        formation : Formation
            The shape; in formation the look-ahead points are as far apart as the places.
        """
        dmin = formation.min_slot_distance()
        if self.mode == "cbf" and not self.barrier_distance < dmin:
            raise ValueError(
                f"spacing too small for the safety filter: the closest places of the shape are "
                f"{dmin:.3g} m apart; the barrier distance r_s + 2 l = "
                f"{self.barrier_distance:.3g} m must be below that"
            )

    def kernel_params(self) -> dict:
        """The :data:`~auvlib.control.formation.vector.SAFETY` block's fields."""
        return {
            "cbf": 1.0 if self.mode == "cbf" else 0.0,
            "radius": self.radius,
            "lookahead": self.lookahead,
            "rate": self.rate,
        }


# --------------------------------------------------------------------------------------------
# Compiled


@jit()
def box_qp(x0, y0, xlo, xhi, ylo, yhi, A, b, m):
    """min (x - x0)^2 + (y - y0)^2 over the box, subject to A[k] . (x, y) >= b[k], k < m.

    Exact by enumeration (module docstring); rows of A are unit vectors. If no point satisfies
    every constraint, returns the box point among the candidates with the largest worst margin
    min_k (A[k] . s - b[k]).

    Parameters
    ----------
    x0, y0 : float
        The nominal point.
    xlo, xhi, ylo, yhi : float
        The box, xlo < xhi, ylo < yhi.
    A : numpy.ndarray
        (>= m, 2) constraint normals (unit rows).
    b : numpy.ndarray
        (>= m,) constraint offsets.
    m : int
        Number of constraints used.

    Returns
    -------
    tuple
        (x, y, feasible (bool), worst margin at (x, y)).
    """
    if xlo <= x0 <= xhi and ylo <= y0 <= yhi:
        worst = math.inf
        for j in range(m):
            worst = min(worst, A[j, 0] * x0 + A[j, 1] * y0 - b[j])
        if worst >= -_TOL:
            return x0, y0, True, worst
    n = m + 4
    LA0 = (1.0, -1.0, 0.0, 0.0)
    LA1 = (0.0, 0.0, 1.0, -1.0)
    Lb = (xlo, -xhi, ylo, -yhi)
    best_c = math.inf
    bx = by = 0.0
    best_w = -math.inf
    wx = wy = 0.0
    wc = math.inf
    for q in range(n * (n + 1) // 2):
        # q enumerates projections (k == l) and intersections (k < l) of the n lines
        k = 0
        rem = q
        while rem >= n - k:
            rem -= n - k
            k += 1
        ell = k + rem
        a0 = LA0[k] if k < 4 else A[k - 4, 0]
        a1 = LA1[k] if k < 4 else A[k - 4, 1]
        bk = Lb[k] if k < 4 else b[k - 4]
        if ell == k:
            nn = a0 * a0 + a1 * a1
            s = (bk - a0 * x0 - a1 * y0) / nn
            px = x0 + s * a0
            py = y0 + s * a1
        else:
            c0 = LA0[ell] if ell < 4 else A[ell - 4, 0]
            c1 = LA1[ell] if ell < 4 else A[ell - 4, 1]
            bl = Lb[ell] if ell < 4 else b[ell - 4]
            det = a0 * c1 - a1 * c0
            if abs(det) < 1e-12:
                continue
            px = (bk * c1 - a1 * bl) / det
            py = (a0 * bl - bk * c0) / det
        if px < xlo - _TOL or px > xhi + _TOL or py < ylo - _TOL or py > yhi + _TOL:
            continue
        px = min(max(px, xlo), xhi)
        py = min(max(py, ylo), yhi)
        worst = math.inf
        for j in range(m):
            worst = min(worst, A[j, 0] * px + A[j, 1] * py - b[j])
        cost = (px - x0) ** 2 + (py - y0) ** 2
        if worst >= -_TOL and cost < best_c:
            best_c, bx, by = cost, px, py
        if worst > best_w + _TOL or (abs(worst - best_w) <= _TOL and cost < wc):
            best_w, wx, wy, wc = worst, px, py, cost
    if best_c < math.inf:
        worst = math.inf
        for j in range(m):
            worst = min(worst, A[j, 0] * bx + A[j, 1] * by - b[j])
        return bx, by, True, worst
    return wx, wy, False, best_w


@jit()
def lookahead_state(px, py, psi, r, r_dot, vx, vy, ax, ay, ell):
    """Position, velocity and acceleration of the look-ahead point z = p + l (cos psi, sin psi).

    Parameters
    ----------
    px, py : float
        Position of the vehicle's centre [m].
    psi : float
        Heading [rad].
    r, r_dot : float
        Yaw rate [rad/s] and yaw acceleration [rad/s^2].
    vx, vy, ax, ay : float
        Inertial velocity [m/s] and acceleration [m/s^2] of the centre.
    ell : float
        The look-ahead l [m].

    Returns
    -------
    tuple of six floats
        (z_x, z_y [m], z_dot_x, z_dot_y [m/s], z_ddot_x, z_ddot_y [m/s^2]).
    """
    c = math.cos(psi)
    s = math.sin(psi)
    return (
        px + ell * c,
        py + ell * s,
        vx - ell * r * s,
        vy + ell * r * c,
        ax - ell * (r_dot * s + r * r * c),
        ay + ell * (r_dot * c - r * r * s),
    )


@jit()
def _body_to_inertial(psi, bx, by):
    c = math.cos(psi)
    s = math.sin(psi)
    return c * bx - s * by, s * bx + c * by


@jit()
def cbf_filter(k, t, x, p, dx, fp, fm, T0, dr0, A, bb):
    """The barrier filter of follower k (module docstring): the applied (T, delta_r).

    Parameters
    ----------
    k : int
        Follower id, 1 to N - 1.
    t : float
        Time [s] (it tells which vehicles have failed).
    x : numpy.ndarray
        The loop's state.
    p : numpy.ndarray
        The formation loop's parameter vector.
    dx : numpy.ndarray
        The state derivative, with the leader's already computed.
    fp : int
        Index in ``p`` of the follower's :data:`~auvlib.models.PLANT` block (limits, current).
    fm : int
        Index in ``p`` of the coefficients the law believes.
    T0, dr0 : float
        The formation law's thrust [N] and rudder [rad] commands (the nominal).
    A, bb : numpy.ndarray
        Work arrays, (>= N, 2) and (>= N,).

    Returns
    -------
    tuple
        (T [N], delta_r [rad], active (1.0 if the command changed), infeasible (1.0 if no
        command in the box keeps every condition (C))). With the filter off: (T0, dr0, 0, 0).
    """
    sf = int(p[H.safety_at])
    if p[sf + SF.cbf] == 0.0:
        return T0, dr0, 0.0, 0.0
    ell = p[sf + SF.lookahead]
    D = p[sf + SF.radius] + 2.0 * ell
    lam = p[sf + SF.rate]
    Tlo = p[fp + PL.thrust_min]
    Thi = p[fp + PL.thrust_max]
    dmax = p[fp + PL.rudder_max]
    eff = p[fp + PL.thrust_efficiency]
    Vcx = p[fp + PL.V_cx]
    Vcy = p[fp + PL.V_cy]
    co = coefficients_kernel(p, fm)
    o = state_offset(k, p)
    psi, u, v, r = x[o + 2], x[o + 3], x[o + 4], x[o + 5]
    # (3.2)-(3.4) are affine in (T, delta_r): the drift and the two input directions
    u0, v0, r0 = nu_dot_kernel(u, v, r, 0.0, 0.0, co)
    uT, vT, rT = nu_dot_kernel(u, v, r, eff, 0.0, co)
    ud, vd, rd = nu_dot_kernel(u, v, r, 0.0, 1.0, co)
    c0x, c0y = _body_to_inertial(psi, u0 - r * (v + ell * r), v0 + ell * r0 + r * u)
    cTx, cTy = _body_to_inertial(psi, uT - u0, (vT - v0) + ell * (rT - r0))
    cdx, cdy = _body_to_inertial(psi, ud - u0, (vd - v0) + ell * (rd - r0))
    gx, gy = _body_to_inertial(psi, u, v + ell * r)
    zix = x[o] + ell * math.cos(psi)
    ziy = x[o + 1] + ell * math.sin(psi)
    zvx = gx + Vcx
    zvy = gy + Vcy
    n = int(p[H.n])
    m = 0
    infeasible = 0.0
    for j in range(n):
        if j == k:
            continue
        passive = j == 0 or has_failed(j, t, p)
        if j == 0:
            jx, jy, jpsi, jr, jrd, jvx, jvy, jax, jay = vehicle_kinematics(0, x, p, dx)
        else:
            oj = state_offset(j, p)
            jx, jy, jpsi, ju, jv, jr = x[oj], x[oj + 1], x[oj + 2], x[oj + 3], x[oj + 4], x[oj + 5]
            jvx, jvy = _body_to_inertial(jpsi, ju, jv)
            jvx += Vcx
            jvy += Vcy
            jax = jay = jrd = 0.0
            if passive:  # a failed vehicle drifts with thrust and rudder 0
                au, av, ar = nu_dot_kernel(ju, jv, jr, 0.0, 0.0, co)
                jax, jay = _body_to_inertial(jpsi, au - jr * jv, av + jr * ju)
                jrd = ar
        zjx, zjy, wjx, wjy, ajx, ajy = lookahead_state(
            jx, jy, jpsi, jr, jrd, jvx, jvy, jax, jay, ell
        )
        qx = zix - zjx
        qy = ziy - zjy
        wx = zvx - wjx
        wy = zvy - wjy
        h = qx * qx + qy * qy - D * D
        hd = 2.0 * (qx * wx + qy * wy)
        rest = 2.0 * (wx * wx + wy * wy) + 2.0 * lam * hd + lam * lam * h
        if passive:
            rest -= 2.0 * (qx * ajx + qy * ajy)
        else:
            rest *= 0.5
        # condition (C): a_T T + a_d delta + 2 q.c0 + rest >= 0, in the scaled commands
        aT = 2.0 * (qx * cTx + qy * cTy) * Thi
        ad = 2.0 * (qx * cdx + qy * cdy) * dmax
        bj = -(2.0 * (qx * c0x + qy * c0y) + rest)
        # the smallest value of the left side over the box: if >= b, never active
        lo = min(aT * Tlo / Thi, aT) + min(-ad, ad)
        if lo >= bj:
            continue
        nrm = math.hypot(aT, ad)
        if nrm < 1e-12:
            infeasible = 1.0  # no authority over this pair at all
            continue
        A[m, 0] = aT / nrm
        A[m, 1] = ad / nrm
        bb[m] = bj / nrm
        m += 1
    if m == 0:
        return T0, dr0, 0.0, infeasible
    s0x = min(max(T0, Tlo), Thi) / Thi
    s0y = min(max(dr0, -dmax), dmax) / dmax
    sx, sy, feas, _ = box_qp(s0x, s0y, Tlo / Thi, 1.0, -1.0, 1.0, A, bb, m)
    if feas and sx == s0x and sy == s0y:  # the nominal keeps every condition
        return T0, dr0, 0.0, infeasible
    if not feas:
        infeasible = 1.0
    return sx * Thi, sy * dmax, 1.0, infeasible


@jit()
def compensate(xf, p, g, fm, df, dr_law, dr_applied):
    """Add the filter's rudder change to the compensation state xi_2 (step 7 of
    :mod:`.backstepping`): xi_2_dot gains b (delta_r applied - delta_r of the law), as for the
    rudder limit, so V_4F's claim holds with the filter on.

    Parameters
    ----------
    xf : numpy.ndarray
        The follower's 11 states.
    p : numpy.ndarray
        The formation loop's parameter vector.
    g : int
        Index in ``p`` of the gains block (u_min).
    fm : int
        Index in ``p`` of the coefficients the law believes.
    df : numpy.ndarray
        The follower's slice of dx (entry xi_2 is changed).
    dr_law, dr_applied : float
        The law's (saturated) rudder and the filter's [rad].
    """
    co = coefficients_kernel(p, fm)
    ug = max(xf[3], p[g + _G.u_min])
    df[I_XI2] += co.N_uudr * ug * ug / co.I_r * (dr_applied - dr_law)


# --------------------------------------------------------------------------------------------
# The barrier's values from states (numpy: the checks and the campaign's start test)


def _point(X, dX, o, ell, Vc):
    """Look-ahead point, its velocity (from the states) and its acceleration (from the field)."""
    psi, u, v, r = X[:, o + 2], X[:, o + 3], X[:, o + 4], X[:, o + 5]
    c, s = np.cos(psi), np.sin(psi)
    z = np.stack((X[:, o] + ell * c, X[:, o + 1] + ell * s), axis=1)
    vb = np.stack((u, v + ell * r), axis=1)
    zd = np.stack((c * vb[:, 0] - s * vb[:, 1] + Vc[0], s * vb[:, 0] + c * vb[:, 1] + Vc[1]), 1)
    if dX is None:
        return z, zd, None
    ud, vd, rd = dX[:, o + 3], dX[:, o + 4], dX[:, o + 5]
    bx = ud - r * (v + ell * r)
    by = vd + ell * rd + r * u
    return z, zd, np.stack((c * bx - s * by, s * bx + c * by), axis=1)


def pair_barrier(loop, i: int, j: int, X, dX=None) -> dict:
    """h, h_dot, psi_1 and, given the field dX, h_ddot and psi_1_dot of the pair (i, j).

    Parameters
    ----------
    loop : ClosedLoop
        A formation loop built with a :class:`~auvlib.control.formation.safety.SafetyFilter`.
    i, j : int
        Vehicle ids.
    X : numpy.ndarray
        (N, nx) states.
    dX : numpy.ndarray or None
        (N, nx) the loop's vector field at X (:func:`auvlib.lyapunov.loop_field`).

    Returns
    -------
    dict
        name -> (N,) arrays [m^2, m^2/s, m^2/s^2]: "h", "h_dot", "psi_1" and, with dX,
        "h_ddot", "psi_1_dot", "margin" (psi_1_dot + lambda psi_1) and "scale".
    """
    sp = loop.spec
    sf = sp.safety
    if sf is None:
        raise ValueError("loop must be built with safety=SafetyFilter(...)")
    from .loop import layout  # the loop imports this module

    lay = layout(loop)
    ell, lam, D = sf.lookahead, sf.rate, sf.barrier_distance
    Vc = (sp.current.V_x, sp.current.V_y)
    zi, wi, ai = _point(X, dX, lay.state_offsets[i], ell, Vc)
    zj, wj, aj = _point(X, dX, lay.state_offsets[j], ell, Vc)
    q = zi - zj
    w = wi - wj
    h = np.sum(q * q, axis=1) - D * D
    hd = 2.0 * np.sum(q * w, axis=1)
    out = {"h": h, "h_dot": hd, "psi_1": hd + lam * h}
    if dX is not None:
        hdd = 2.0 * np.sum(w * w, axis=1) + 2.0 * np.sum(q * (ai - aj), axis=1)
        out["h_ddot"] = hdd
        out["psi_1_dot"] = hdd + lam * hd
        out["margin"] = hdd + 2.0 * lam * hd + lam * lam * h
        out["scale"] = np.maximum.reduce([np.abs(hdd), np.abs(2 * lam * hd), np.abs(lam**2 * h)])
    return out


def outside_safe_set(loop, X) -> np.ndarray:
    """(N,) bool: the states of X where some pair is outside C = {h >= 0, psi_1 >= 0}, the set
    the guarantee starts from (module docstring).

    Parameters
    ----------
    loop : ClosedLoop
        A formation loop built with a :class:`SafetyFilter`.
    X : numpy.ndarray
        (N, nx) states, e.g. a campaign's initial states.
    """
    from .loop import layout

    X = np.atleast_2d(np.asarray(X, dtype=float))
    n = layout(loop).n_vehicles
    out = np.zeros(X.shape[0], dtype=bool)
    for i in range(n):
        for j in range(i + 1, n):
            g = pair_barrier(loop, i, j, X)
            out |= (g["h"] < 0) | (g["psi_1"] < 0)
    return out
