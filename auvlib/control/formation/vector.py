"""The formation loop's parameter vector and how its kernels read the vehicles' states.

:data:`LAYOUT` (:mod:`auvlib.layout`) holds the leader's own vector (chapter 3's corrected-law
layout, or :data:`VIRTUAL`), the followers' plant, the coefficients their law believes, the gains,
the avoidance settings, the safety filter's, one :data:`VEHICLE` block per follower and the fuzzy
tables. The state
holds the leader's slice first, then 11 states per follower. The small compiled accessors below
(:func:`state_offset`, :func:`vehicle_kinematics`, ...) are what the loop's right-hand side and
the avoidance schema use to find a vehicle in them.
"""

from __future__ import annotations

import math

from ... import paths
from ..._jit import jit
from ...layout import Block, Field, Layout, Part, slots
from ...models import PLANT
from ...params import COEFFICIENTS
from .backstepping import GAINS

__all__ = [
    "LAWS",
    "LEADERS",
    "FOLLOWER_MODELS",
    "LAW_BS",
    "LAW_FUZZY",
    "LEADER_CORRECTED",
    "LEADER_VIRTUAL",
    "VIRTUAL_LEADER_STATES",
    "VIRTUAL_R_TAU",
    "FOLLOWER_SIGNALS",
    "EXTRA_SIGNALS",
    "N_EXTRA",
    "N_FS",
    "LEADER_SIGNALS",
    "N_LSIG",
    "VEHICLE",
    "AVOID",
    "SAFETY",
    "SAFETY_MODES",
    "SF",
    "VIRTUAL",
    "LAYOUT",
    "H",
    "N_VEHICLE",
    "VEH",
    "AV",
    "VH",
    "VL",
    "PL",
    "FS",
    "LSIG",
    "state_offset",
    "virtual_eval",
    "vehicle_kinematics",
    "ground_velocity",
    "has_failed",
    "min_separation",
]

LAWS = ("backstepping", "fuzzy")
LEADERS = ("corrected", "virtual")
FOLLOWER_MODELS = ("thesis", "full")
LAW_BS, LAW_FUZZY = 0, 1
LEADER_CORRECTED, LEADER_VIRTUAL = 0, 1
VIRTUAL_LEADER_STATES = ("x", "y", "psi", "u", "v", "r", "s")
#: Relaxation time [s] of a virtual leader's recorded r toward U c_c(s) (the kinematics use
#: U c_c(s) exactly; the state only records it).
VIRTUAL_R_TAU = 0.2

#: Signals of every follower k (suffix ``_k``).
FOLLOWER_SIGNALS = (
    "e",  # formation error: distance to the desired point [m]
    "x_EF",  # (4.10) [m]
    "y_EF",
    "x_d",  # desired point (4.9) [m]
    "y_d",
    "T",  # applied thrust [N] and rudder [rad]
    "delta_r",
    "T_cmd",  # commanded
    "delta_r_cmd",
    "u_Fd",  # desired surge [m/s] (backstepping) / FLC surge (fuzzy)
    "u_Fd_dot",
    "r_d",  # desired yaw rate [rad/s]: alpha_rF (backstepping) / FLC r_F (fuzzy)
    "leader",  # id of the vehicle it follows now
    "failed",  # 1.0 from its failure time on
    "nu",  # avoidance: magnitude of the requested velocity change [m/s]
    "u_av",  # its surge part [m/s]
)
#: Law-specific signals, padded to the same count.
EXTRA_SIGNALS = {
    "backstepping": (
        "psi_bar",
        "sigma",
        "sigma_d",
        "sigma_d_dot",
        "chi_d_dot",
        "W",
        "alpha_F",
        "d_r",
        "clipped",
        "z1_bar",
        "z2_bar",
    ),
    "fuzzy": (
        "theta_E",
        "theta_E_dot",
        "u_F_flc",
        "r_F_flc",
        "W",
        "u_c",
        "pad_1",
        "pad_2",
        "pad_3",
        "pad_4",
        "pad_5",
    ),
}
N_EXTRA = 11
N_FS = len(FOLLOWER_SIGNALS) + N_EXTRA
#: Signals of the leader (suffix ``_0``): applied thrust and rudder, its chapter-3 path errors
#: and its body accelerations.
LEADER_SIGNALS = ("T", "delta_r", "x_e", "y_e", "u_dot", "v_dot", "r_dot")
N_LSIG = len(LEADER_SIGNALS)


# --------------------------------------------------------------------------------------------
# Parameter layout (auvlib.layout)

#: One follower's block: where its states start, whom it follows, its place, its failure.
VEHICLE = Block(
    "follower",
    [
        Field("state_at", doc="index of the follower's first state"),
        Field("leader", doc="id of its designed local leader"),
        Field("a", doc="offset of its place, forward in the leader's axes [m]"),
        Field("b", doc="offset of its place, to starboard in the leader's axes [m]"),
        Field("t_fail", doc="failure time [s] (inf: never)"),
        Field("d", doc="distance of its place (4.9) [m]"),
        Field("theta_delta", doc="bearing of its place (4.9) [rad]"),
    ],
)
#: The avoidance schema's settings (:class:`Avoidance`).
AVOID = Block(
    "avoidance",
    [
        Field("safety_radius", doc="r_s [m]"),
        Field("clearance", doc="r_c [m]"),
        Field("t_min", doc="floor on the time to closest approach [s]"),
        Field("horizon", doc="tau [s]"),
        Field("enabled", doc="1.0 on, 0.0 off"),
        Field("fuzzy_lead", doc="lead of the fuzzy follower's desired point [s]"),
    ],
)
#: The safety modes: none, the avoid-robot heuristic, the control-barrier-function filter.
SAFETY_MODES = ("off", "heuristic", "cbf")
#: The safety filter's settings (:class:`auvlib.control.formation.safety.SafetyFilter`).
SAFETY = Block(
    "safety",
    [
        Field("cbf", doc="1.0: the CBF filter acts on every follower's commands, 0.0: not"),
        Field("radius", doc="r_s, the safety radius [m]"),
        Field("lookahead", doc="l, the look-ahead of the barrier's points [m]"),
        Field("rate", doc="lambda of the high-order barrier [1/s]"),
    ],
)
#: A virtual leader's part: its speed and its path.
VIRTUAL = Layout(
    "virtual leader",
    [Part("speed", Block("virtual leader speed", [Field("U", doc="[m/s]")])), Part("path")],
    header=["path_kind"],
)
#: The formation loop's vector: the leader's own vector (chapter 3's corrected-law layout, or
#: :data:`VIRTUAL`), the followers' plant, the coefficients their law believes, the gains, the
#: avoidance settings, one :data:`VEHICLE` block per follower and, for the fuzzy law, its
#: tables (:data:`auvlib.control.formation.fuzzy.LAYOUT`; last, so a table runs to the end).
LAYOUT = Layout(
    "formation",
    [
        Part("leader"),
        Part("plant", PLANT),
        Part("model", COEFFICIENTS),
        Part("gains", GAINS),
        Part("avoid", AVOID),
        Part("safety", SAFETY),
        Part("vehicles", VEHICLE, repeat=True),
        Part("fuzzy"),
    ],
    header=["n", "law", "leader_kind", "n_leader_states", "printed"],
)
H = LAYOUT.H
N_VEHICLE = VEHICLE.size  # numba reads ints, not Blocks
VEH = VEHICLE.index
AV = AVOID.index
SF = SAFETY.index
VH = VIRTUAL.H
VL = VIRTUAL.index("speed")
PL = PLANT.index
FS = slots("follower", FOLLOWER_SIGNALS + tuple(f"extra_{i}" for i in range(1, N_EXTRA + 1)))
LSIG = slots("leader", LEADER_SIGNALS)


# --------------------------------------------------------------------------------------------
# Compiled accessors


@jit()
def state_offset(j, p):
    """Index of vehicle j's first state (0 for the leader).

    Parameters
    ----------
    j : int
        Vehicle id, 0 (the leader) to N - 1.
    p : numpy.ndarray
        The formation loop's parameter vector (:data:`LAYOUT`).
    """
    if j == 0:
        return 0
    return int(p[int(p[H.vehicles_at]) + (j - 1) * N_VEHICLE + VEH.state_at])


@jit()
def virtual_eval(x, p):
    """A virtual leader's path at its arc length x[6] (:func:`auvlib.paths.path_eval`).

    Parameters
    ----------
    x : numpy.ndarray
        The loop's state; the virtual leader's states (:data:`VIRTUAL_LEADER_STATES`) come first,
        its arc length s [m] at index 6.
    p : numpy.ndarray
        The formation loop's parameter vector, with a :data:`VIRTUAL` leader part.

    Returns
    -------
    tuple of five floats
        (x [m], y [m], psi_d [rad], c_c [1/m], dc_c/ds [1/m^2]).
    """
    lp0 = int(p[H.leader_at])
    kind = int(p[lp0 + VH.path_kind])
    off = lp0 + int(p[lp0 + VH.path_at])
    n = int(p[lp0 + VH.path_n])
    return paths.path_eval(kind, p[off : off + n], x[6])


@jit()
def vehicle_kinematics(j, x, p, dx):
    """Ground position, heading, yaw rate, yaw acceleration, velocity and acceleration of
    vehicle j (its dx must be computed): (px, py, psi, r, r_dot, vx, vy, ax, ay).

    Units: px, py [m], psi [rad], r [rad/s], r_dot [rad/s^2], (vx, vy) [m/s] (inertial, the
    current included), (ax, ay) [m/s^2] (inertial). A virtual leader's come from its path at
    speed U.

    Parameters
    ----------
    j : int
        Vehicle id, 0 (the leader) to N - 1.
    x : numpy.ndarray
        The loop's state.
    p : numpy.ndarray
        The formation loop's parameter vector (:data:`LAYOUT`).
    dx : numpy.ndarray
        The state derivative, already filled in for vehicle j's plant states.
    """
    if j == 0 and int(p[H.leader_kind]) == LEADER_VIRTUAL:
        U = p[int(p[H.leader_at]) + VL.U]
        xd, yd, psid, cc, dcc = virtual_eval(x, p)
        c = math.cos(psid)
        s = math.sin(psid)
        return xd, yd, psid, U * cc, U * U * dcc, U * c, U * s, -U * U * cc * s, U * U * cc * c
    o = state_offset(j, p)
    psi, u, v, r = x[o + 2], x[o + 3], x[o + 4], x[o + 5]
    c = math.cos(psi)
    s = math.sin(psi)
    bx = dx[o + 3] - r * v
    by = dx[o + 4] + r * u
    return (x[o], x[o + 1], psi, r, dx[o + 5], dx[o], dx[o + 1], c * bx - s * by, s * bx + c * by)


@jit()
def ground_velocity(j, x, p, Vcx, Vcy):
    """Ground velocity (vx, vy) of vehicle j from the states alone [m/s].

    Parameters
    ----------
    j : int
        Vehicle id, 0 (the leader) to N - 1.
    x : numpy.ndarray
        The loop's state.
    p : numpy.ndarray
        The formation loop's parameter vector (:data:`LAYOUT`).
    Vcx, Vcy : float
        The current in the inertial frame [m/s] (not added for a virtual leader, which flies
        its path at speed U over ground).
    """
    o = state_offset(j, p)
    psi = x[o + 2]
    if j == 0 and int(p[H.leader_kind]) == LEADER_VIRTUAL:
        U = p[int(p[H.leader_at]) + VL.U]
        return U * math.cos(psi), U * math.sin(psi)
    u, v = x[o + 3], x[o + 4]
    c = math.cos(psi)
    s = math.sin(psi)
    return c * u - s * v + Vcx, s * u + c * v + Vcy


@jit()
def has_failed(j, t, p):
    """Whether vehicle j has failed by time t (the leader never does).

    Parameters
    ----------
    j : int
        Vehicle id, 0 (the leader) to N - 1.
    t : float
        Time [s]; a follower has failed from its ``t_fail`` on.
    p : numpy.ndarray
        The formation loop's parameter vector (:data:`LAYOUT`).
    """
    if j == 0:
        return False
    return t >= p[int(p[H.vehicles_at]) + (j - 1) * N_VEHICLE + VEH.t_fail]


@jit()
def min_separation(x, p):
    """Smallest distance [m] between any two vehicles of the state x.

    Parameters
    ----------
    x : numpy.ndarray
        The loop's state.
    p : numpy.ndarray
        The formation loop's parameter vector (:data:`LAYOUT`).
    """
    n = int(p[H.n])
    best = math.inf
    for i in range(n):
        oi = state_offset(i, p)
        for j in range(i + 1, n):
            oj = state_offset(j, p)
            d = math.hypot(x[oi] - x[oj], x[oi + 1] - x[oj + 1])
            if d < best:
                best = d
    return best
