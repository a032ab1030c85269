"""Leader-follower formations (sec. 4.2-4.4.1): shapes as data, chains, and the error space.

A :class:`Formation` is a global leader (vehicle 0, which knows the path) plus followers 1..N-1.
Each follower is a :class:`Slot`: the id of its *local leader* (any vehicle with a smaller id, so
chains such as the wedge of Fig. 2.2 are data) and its desired offset from it, a distance d and
an angle theta_delta measured in the local leader's frame as in (4.9):

    x_Fd = x_L + d cos(theta_delta - psi_L),   y_Fd = y_L - d sin(theta_delta - psi_L)    (4.9)

i.e. the desired point lies at (a, b) = (d cos theta_delta, -d sin theta_delta) in the leader's
body axes (x forward, y to starboard): theta_delta = pi is straight behind, theta_delta =
-pi/2 abeam to starboard, +pi/2 abeam to port. The shapes :func:`triangle`, :func:`wedge`,
:func:`line_abreast`, :func:`column` and :func:`diamond` build any number of followers;
``topology="chain"`` (default) gives every follower the nearest vehicle ahead of it as local
leader (Fig. 2.2), ``"star"`` makes the global leader everybody's local leader.

Failure and re-attachment (sec. 1.4's robustness argument): when a vehicle fails, every follower
whose local leader failed follows the next vehicle up the chain, with the composed offset, so it
keeps its place in the shape (:meth:`Formation.effective_slot`). Offsets compose by vector
addition in the upper leader's frame, exact for a rigid shape (all headings equal).

The error space (sec. 4.4.1), re-derived (errata item 12)
----------------------------------------------------------
With p_Fd the desired point (4.9) and R(psi) the rotation by psi, (4.10) is
e = (x_EF, y_EF) = R(psi_F)^T (p_Fd - p_F). Differentiating, with d/dt R(psi_F)^T = -r_F S
R(psi_F)^T (S the 90 deg rotation) and the kinematics (4.1), (4.5):

    x_EF_dot = u_L cos(psi_L - psi_F) - v_L sin(psi_L - psi_F)
               + r_L d sin(theta_delta - psi_L + psi_F) + r_F y_EF - u_F
    y_EF_dot = u_L sin(psi_L - psi_F) + v_L cos(psi_L - psi_F)
               + r_L d cos(theta_delta - psi_L + psi_F) - r_F x_EF - v_F

which is (4.13) exactly as printed, and with u_L = U_L cos beta_L, v_L = U_L sin beta_L it is
(4.14) with psi_EF_star = beta_L + psi_L - psi_F, also as printed. (4.11) and (4.12) are right too.
(4.17)-(4.20) and (4.27) print the angle as theta_delta - psi_L - psi_F: wrong (the sign of
psi_F flips); :func:`error_rates_as_printed` evaluates that form so a test can show it fails the
finite-difference check that :func:`error_rates` passes. Dropping r_F y_EF and -r_F x_EF in
(4.17) is legitimate: they cancel in x_EF x_EF_dot + y_EF y_EF_dot.

Equivalently (the form the compiled laws use): e_dot = R(psi_F)^T V_d - (u_F, v_F) + r_F
(y_EF, -x_EF), where V_d = R(psi_L)(u_L - r_L b, v_L + r_L a) is the velocity of the desired
point through the water; with W = abs(V_d) and chi_d its direction, (R^T V_d) = W (cos sigma,
sin sigma), sigma = chi_d - psi_F. For d = 0, sigma = psi_EF_star.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from . import validate
from ._jit import kernel

__all__ = [
    "SHAPES",
    "TOPOLOGIES",
    "DEFAULT_HALF_ANGLE",
    "MAX_FOLLOWERS",
    "offset_vector",
    "offset_polar",
    "Slot",
    "Formation",
    "column",
    "line_abreast",
    "wedge",
    "triangle",
    "diamond",
    "make_formation",
    "desired_point_kernel",
    "errors_kernel",
    "error_rates_kernel",
    "desired_point",
    "formation_errors",
    "error_rates",
    "error_rates_compact",
    "error_rates_as_printed",
    "desired_point_velocity",
    "scattered_positions",
    "sample_pairs",
    "error_rate_residual",
]

#: Shapes built by :func:`make_formation`.
SHAPES = ("triangle", "wedge", "line", "column", "diamond")
TOPOLOGIES = ("chain", "star")
#: Default wedge/triangle half-angle [rad]: 30 deg makes the triangle equilateral.
DEFAULT_HALF_ANGLE = math.pi / 6
#: Largest number of followers a shape builder accepts.
MAX_FOLLOWERS = 64


def offset_vector(d, theta_delta):
    """Desired offset (a, b) [m] in the leader's body axes for (d, theta_delta) of (4.9):
    a = d cos theta_delta (forward), b = -d sin theta_delta (starboard). Vectorised.

    Parameters
    ----------
    d : float or array_like
        Desired distance from the local leader [m], >= 0.
    theta_delta : float or array_like
        Desired angle of (4.9) [rad] (pi = behind, -pi/2 = abeam to starboard).
    """
    d = validate.array("d", d, lo=0.0, unit="m")
    th = validate.array("theta_delta", theta_delta, unit="rad")
    return d * np.cos(th), -d * np.sin(th)


def offset_polar(a, b):
    """Inverse of :func:`offset_vector`: (d [m], theta_delta [rad]) for an offset (a, b).

    Parameters
    ----------
    a, b : float or array_like
        Offset of the desired point in the leader's body axes [m]: a forward, b to starboard.
    """
    a = validate.array("a", a, unit="m")
    b = validate.array("b", b, unit="m")
    return np.hypot(a, b), np.arctan2(-b, a)


@dataclass(frozen=True)
class Slot:
    """One follower: its id, its local leader's id and its desired offset (4.9).

    Parameters
    ----------
    id : vehicle id, 1 <= id (0 is the global leader)
    leader : id of the local leader, 0 <= leader < id
    d : desired distance [m], >= 0
    theta_delta : desired angle [rad] of (4.9), finite (pi = behind, -pi/2 = starboard abeam)
    """

    id: int
    leader: int
    d: float
    theta_delta: float

    def __post_init__(self):
        for name in ("id", "leader"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, int | np.integer):
                raise ValueError(f"{name} must be an integer, got {v!r}")
            object.__setattr__(self, name, int(v))
        if self.id < 1:
            raise ValueError(f"id must be >= 1 (0 is the global leader), got {self.id}")
        if not 0 <= self.leader < self.id:
            raise ValueError(
                f"leader must be in [0, id - 1] = [0, {self.id - 1}] (a vehicle ahead in the "
                f"chain), got {self.leader}"
            )
        object.__setattr__(self, "d", validate.real("d", self.d, 0.0, 1e4, unit="m"))
        object.__setattr__(
            self, "theta_delta", validate.real("theta_delta", self.theta_delta, unit="rad")
        )

    @property
    def offset(self) -> tuple[float, float]:
        """(a, b) [m]: the desired point in the local leader's body axes."""
        a, b = offset_vector(self.d, self.theta_delta)
        return float(a), float(b)


@dataclass(frozen=True)
class Formation:
    """A global leader (id 0) and followers with ids 1..N-1 in order.

    Parameters
    ----------
    slots : one :class:`Slot` per follower, ``slots[k].id == k + 1``
    name : label for tables and plots
    """

    slots: tuple
    name: str = "formation"

    def __post_init__(self):
        slots = tuple(self.slots)
        if not slots:
            raise ValueError("slots must hold at least one follower")
        for k, s in enumerate(slots):
            if not isinstance(s, Slot):
                raise ValueError(f"slots[{k}] must be a Slot, got {type(s).__name__}")
            if s.id != k + 1:
                raise ValueError(
                    f"slots must have ids 1..{len(slots)} in order; slot {k} has id {s.id}"
                )
        object.__setattr__(self, "slots", slots)

    @property
    def n_vehicles(self) -> int:
        """N: the leader and its followers."""
        return len(self.slots) + 1

    @property
    def n_followers(self) -> int:
        return len(self.slots)

    def local_leader(self, vehicle: int) -> int:
        """Id of the local leader of a follower (ignoring failures).

        Parameters
        ----------
        vehicle : int
            Follower id, 1 <= vehicle <= N - 1.
        """
        self._check_follower(vehicle)
        return self.slots[vehicle - 1].leader

    def _check_follower(self, vehicle) -> int:
        if isinstance(vehicle, bool) or not isinstance(vehicle, int | np.integer):
            raise ValueError(f"vehicle must be an integer follower id, got {vehicle!r}")
        if not 1 <= vehicle < self.n_vehicles:
            raise ValueError(
                f"vehicle must be a follower id in [1, {self.n_vehicles - 1}], got {vehicle}"
            )
        return int(vehicle)

    def effective_slot(self, vehicle: int, failed=()) -> tuple[int, float, float]:
        """(local leader id, a, b) of a follower once the vehicles in ``failed`` have failed.

        While the local leader has failed, the follower re-attaches to that vehicle's own local
        leader and the offsets add: the next vehicle up the chain, same place in the shape.

        Parameters
        ----------
        vehicle : int
            Follower id, 1 <= vehicle <= N - 1.
        failed : iterable of int
            Ids of the vehicles that have failed (the global leader 0 never hands over).

        Returns
        -------
        tuple
            (leader id, a [m], b [m]): the vehicle actually followed and the composed offset in
            its body axes.
        """
        k = self._check_follower(vehicle)
        failed = {int(f) for f in failed}
        a, b = self.slots[k - 1].offset
        j = self.slots[k - 1].leader
        while j > 0 and j in failed:
            aj, bj = self.slots[j - 1].offset
            a, b = a + aj, b + bj
            j = self.slots[j - 1].leader
        return j, a, b

    def shape_offsets(self) -> np.ndarray:
        """(N, 2) positions [m] of every vehicle in the global leader's body axes (forward,
        starboard), for a rigid shape (all headings equal); row 0 is (0, 0)."""
        out = np.zeros((self.n_vehicles, 2))
        for s in self.slots:
            out[s.id] = out[s.leader] + s.offset
        return out

    def min_slot_distance(self) -> float:
        """Smallest distance [m] between two places of the shape."""
        P = self.shape_offsets()
        D = np.hypot(*(P[:, None, :] - P[None, :, :]).transpose(2, 0, 1))
        return float(D[np.triu_indices(len(P), 1)].min())

    def slot_points(self, x, y, psi):
        """(N, 2) inertial positions [m] of the shape's places for a leader pose (rigid shape).

        Parameters
        ----------
        x, y : float
            Global leader's position [m].
        psi : float
            Global leader's heading [rad].
        """
        P = self.shape_offsets()
        c, s = math.cos(psi), math.sin(psi)
        return np.column_stack((x + c * P[:, 0] - s * P[:, 1], y + s * P[:, 0] + c * P[:, 1]))


# --------------------------------------------------------------------------------------------
# Shapes (positions in the global leader's axes; local leaders assigned by topology)


def _from_positions(pos, chain_parent, topology, name) -> Formation:
    if topology not in TOPOLOGIES:
        raise ValueError(f"topology must be one of {TOPOLOGIES}, got {topology!r}")
    slots = []
    for k in range(1, len(pos)):
        j = chain_parent[k] if topology == "chain" else 0
        a, b = pos[k][0] - pos[j][0], pos[k][1] - pos[j][1]
        d, th = offset_polar(a, b)
        slots.append(Slot(k, j, float(d), float(th)))
    return Formation(tuple(slots), name)


def _check_shape_args(n_followers, spacing):
    if isinstance(n_followers, bool) or not isinstance(n_followers, int | np.integer):
        raise ValueError(
            f"n_followers must be an integer in [1, {MAX_FOLLOWERS}], got {n_followers!r}"
        )
    if not 1 <= n_followers <= MAX_FOLLOWERS:
        raise ValueError(f"n_followers must be in [1, {MAX_FOLLOWERS}], got {n_followers}")
    return int(n_followers), validate.real("spacing", spacing, 0.0, 1e3, lo_open=True, unit="m")


def _check_half_angle(half_angle):
    return validate.real("half_angle", half_angle, 0.0, math.pi / 2, lo_open=True, unit="rad")


def column(n_followers: int, spacing: float, topology: str = "chain") -> Formation:
    """Single file behind the leader, ``spacing`` apart; chain: each follows the one ahead.

    Parameters
    ----------
    n_followers : int
        Number of followers, 1 to :data:`MAX_FOLLOWERS`.
    spacing : float
        Distance between neighbours [m], in (0, 1000].
    topology : str
        "chain" (each follows the vehicle ahead) or "star" (all follow the leader).
    """
    n, D = _check_shape_args(n_followers, spacing)
    pos = [(-k * D, 0.0) for k in range(n + 1)]
    parent = [0] + list(range(n))
    return _from_positions(pos, parent, topology, f"column ({n + 1} AUVs)")


def line_abreast(n_followers: int, spacing: float, topology: str = "chain") -> Formation:
    """Abreast of the leader (the mine-countermeasure sweep of sec. 1.4.1), ``spacing`` [m]
    apart: starboard 1, port 1, starboard 2, ... ; chain: each follows its inner neighbour.

    Parameters
    ----------
    n_followers : int
        Number of followers, 1 to :data:`MAX_FOLLOWERS`.
    spacing : float
        Lateral distance between neighbours [m], in (0, 1000].
    topology : str
        "chain" (each follows its inner neighbour) or "star" (all follow the leader).
    """
    n, D = _check_shape_args(n_followers, spacing)
    pos = [(0.0, 0.0)]
    parent = [0]
    for k in range(1, n + 1):
        rank, side = (k + 1) // 2, (1.0 if k % 2 else -1.0)
        pos.append((0.0, side * rank * D))
        parent.append(0 if rank == 1 else k - 2)
    return _from_positions(pos, parent, topology, f"line abreast ({n + 1} AUVs)")


def wedge(
    n_followers: int,
    spacing: float,
    half_angle: float = DEFAULT_HALF_ANGLE,
    topology: str = "chain",
) -> Formation:
    """The V of Fig. 2.2: two arms behind the leader at +-half_angle [rad] from its stern,
    ``spacing`` [m] between neighbours on an arm (starboard arm first); chain: each follows the
    vehicle ahead on its arm, so the vehicles next to the leader are local leaders.

    Parameters
    ----------
    n_followers : int
        Number of followers, 1 to :data:`MAX_FOLLOWERS`.
    spacing : float
        Distance between neighbours on an arm [m], in (0, 1000].
    half_angle : float
        Angle of each arm from the leader's stern direction [rad], in (0, pi/2].
    topology : str
        "chain" (each follows the vehicle ahead on its arm) or "star" (all follow the leader).
    """
    n, D = _check_shape_args(n_followers, spacing)
    phi = _check_half_angle(half_angle)
    pos = [(0.0, 0.0)]
    parent = [0]
    for k in range(1, n + 1):
        rank, side = (k + 1) // 2, (1.0 if k % 2 else -1.0)
        pos.append((-rank * D * math.cos(phi), side * rank * D * math.sin(phi)))
        parent.append(0 if rank == 1 else k - 2)
    return _from_positions(pos, parent, topology, f"wedge ({n + 1} AUVs)")


def triangle(
    n_followers: int,
    spacing: float,
    half_angle: float = DEFAULT_HALF_ANGLE,
    topology: str = "chain",
) -> Formation:
    """A filled triangle with the leader at the apex (Fig. 4.12 for two followers).

    Row j (j = 1, 2, ...) lies j spacing cos(half_angle) behind the leader and holds j + 1
    places 2 spacing sin(half_angle) apart (spacing [m] on each side of the equilateral cells
    for the default 30 deg), filled from the centre outwards, starboard first. Chain: each
    follows the nearest place of the row ahead (the one nearer the centre line on a tie).

    Parameters
    ----------
    n_followers : int
        Number of followers, 1 to :data:`MAX_FOLLOWERS`.
    spacing : float
        Side of the triangular cells [m], in (0, 1000].
    half_angle : float
        Half the apex angle [rad], in (0, pi/2]; pi/6 makes the cells equilateral.
    topology : str
        "chain" (each follows the nearest place of the row ahead) or "star" (all follow the
        leader).
    """
    n, D = _check_shape_args(n_followers, spacing)
    phi = _check_half_angle(half_angle)
    h, w = D * math.cos(phi), 2.0 * D * math.sin(phi)
    places = [(0, 0.0)]  # (row, lateral index in units of w, centred)
    j = 1
    while len(places) < n + 1:
        row = sorted(((j, i - j / 2.0) for i in range(j + 1)), key=lambda q: (abs(q[1]), -q[1]))
        places.extend(row)
        j += 1
    places = places[: n + 1]
    pos = [(-r * h, c * w) for r, c in places]
    parent = [0]
    for k in range(1, n + 1):
        r, c = places[k]
        cands = [i for i in range(k) if places[i][0] == r - 1]
        parent.append(min(cands, key=lambda i: (abs(places[i][1] - c), abs(places[i][1]))))
    return _from_positions(pos, parent, topology, f"triangle ({n + 1} AUVs)")


def diamond(n_followers: int, spacing: float, topology: str = "chain") -> Formation:
    """A diamond: the square lattice rotated 45 deg with the leader at the front vertex,
    ``spacing`` [m] between lattice neighbours. Places (i, j), i, j >= 0, at
    (-(i + j), i - j) spacing / sqrt(2), filled rank by rank (i + j) from the centre line out,
    starboard first: 3 followers give the classic diamond, n^2 - 1 a full n x n one. Chain: (i, j)
    follows (i - 1, j) or (i, j - 1), whichever is nearer the centre line.

    Parameters
    ----------
    n_followers : int
        Number of followers, 1 to :data:`MAX_FOLLOWERS`.
    spacing : float
        Distance between lattice neighbours [m], in (0, 1000].
    topology : str
        "chain" (as above) or "star" (all follow the leader).
    """
    n, D = _check_shape_args(n_followers, spacing)
    places = [(0, 0)]
    rank = 1
    while len(places) < n + 1:
        row = [(i, rank - i) for i in range(rank + 1)]
        row.sort(key=lambda q: (abs(q[0] - q[1]), -(q[0] - q[1])))
        places.extend(row)
        rank += 1
    places = places[: n + 1]
    g = D / math.sqrt(2.0)
    pos = [(-(i + j) * g, (i - j) * g) for i, j in places]
    index = {q: k for k, q in enumerate(places)}
    parent = [0]
    for k in range(1, n + 1):
        i, j = places[k]
        cands = [q for q in ((i - 1, j), (i, j - 1)) if q in index and index[q] < k]
        q = min(cands, key=lambda q: (abs(q[0] - q[1]), -(q[0] - q[1])))
        parent.append(index[q])
    return _from_positions(pos, parent, topology, f"diamond ({n + 1} AUVs)")


_BUILDERS = {
    "triangle": triangle,
    "wedge": wedge,
    "line": line_abreast,
    "column": column,
    "diamond": diamond,
}


def make_formation(
    shape: str, n_followers: int, spacing: float, topology: str = "chain", **kwargs
) -> Formation:
    """A formation by shape name.

    Parameters
    ----------
    shape : str
        One of :data:`SHAPES`: "triangle", "wedge", "line" (abreast), "column" or "diamond"
        (case-insensitive).
    n_followers : int
        Number of followers, 1 to :data:`MAX_FOLLOWERS`.
    spacing : float
        Distance between neighbouring places [m], in (0, 1000].
    topology : str
        "chain" or "star" (see the shape builders).
    **kwargs
        Passed to the builder: ``half_angle`` [rad], in (0, pi/2], for triangle and wedge.
    """
    key = str(shape).strip().lower()
    if key not in _BUILDERS:
        raise ValueError(f"shape must be one of {', '.join(SHAPES)}; got {shape!r}")
    return _BUILDERS[key](n_followers, spacing, topology=topology, **kwargs)


# --------------------------------------------------------------------------------------------
# The error space (4.9)-(4.14), vectorised; operator-only so the kernels share the source


def _desired_point(x_L, y_L, psi_L, d, theta_delta):
    """The desired point (x_Fd, y_Fd) [m] of (4.9); compiled as :data:`desired_point_kernel`.

    Parameters
    ----------
    x_L, y_L : float or numpy.ndarray
        Local leader's position [m].
    psi_L : float or numpy.ndarray
        Local leader's heading [rad].
    d : float or numpy.ndarray
        Desired distance [m], >= 0.
    theta_delta : float or numpy.ndarray
        Desired angle of (4.9) [rad].
    """
    x_Fd = x_L + d * np.cos(theta_delta - psi_L)  # (4.9)
    y_Fd = y_L - d * np.sin(theta_delta - psi_L)
    return x_Fd, y_Fd


def _errors(x_F, y_F, psi_F, x_Fd, y_Fd):
    """The formation errors (x_EF, y_EF) [m] of (4.10); compiled as :data:`errors_kernel`.

    Parameters
    ----------
    x_F, y_F : float or numpy.ndarray
        Follower's position [m].
    psi_F : float or numpy.ndarray
        Follower's heading [rad].
    x_Fd, y_Fd : float or numpy.ndarray
        Desired point (4.9) [m].
    """
    c = np.cos(psi_F)
    s = np.sin(psi_F)
    dx = x_Fd - x_F
    dy = y_Fd - y_F
    return c * dx + s * dy, -s * dx + c * dy  # (4.10)


def _error_rates(psi_L, u_L, v_L, r_L, psi_F, u_F, v_F, r_F, x_EF, y_EF, d, theta_delta):
    """(x_EF_dot, y_EF_dot) [m/s] of (4.13); compiled as :data:`error_rates_kernel`.

    Parameters
    ----------
    psi_L, psi_F : float or numpy.ndarray
        Headings of the local leader and of the follower [rad].
    u_L, v_L : float or numpy.ndarray
        Leader's surge and sway speed [m/s].
    r_L : float or numpy.ndarray
        Leader's yaw rate [rad/s].
    u_F, v_F : float or numpy.ndarray
        Follower's surge and sway speed [m/s].
    r_F : float or numpy.ndarray
        Follower's yaw rate [rad/s].
    x_EF, y_EF : float or numpy.ndarray
        Formation errors (4.10) [m].
    d : float or numpy.ndarray
        Desired distance [m].
    theta_delta : float or numpy.ndarray
        Desired angle of (4.9) [rad].
    """
    dpsi = psi_L - psi_F
    ang = theta_delta - psi_L + psi_F
    x_dot = (
        u_L * np.cos(dpsi) - v_L * np.sin(dpsi) + r_L * d * np.sin(ang) + r_F * y_EF - u_F
    )  # (4.13)
    y_dot = u_L * np.sin(dpsi) + v_L * np.cos(dpsi) + r_L * d * np.cos(ang) - r_F * x_EF - v_F
    return x_dot, y_dot


desired_point_kernel = kernel(_desired_point)
errors_kernel = kernel(_errors)
error_rates_kernel = kernel(_error_rates)


def desired_point(x_L, y_L, psi_L, d, theta_delta):
    """(x_Fd, y_Fd) [m] of (4.9) for a leader pose and an offset. Vectorised.

    Parameters
    ----------
    x_L, y_L : float or array_like
        Local leader's position [m].
    psi_L : float or array_like
        Local leader's heading [rad].
    d : float or array_like
        Desired distance [m], >= 0.
    theta_delta : float or array_like
        Desired angle of (4.9) [rad] (pi = behind).
    """
    return _desired_point(*(np.asarray(a, dtype=float) for a in (x_L, y_L, psi_L, d, theta_delta)))


def formation_errors(x_F, y_F, psi_F, x_Fd, y_Fd):
    """(x_EF, y_EF) [m] of (4.10): the desired point in the follower's body axes. Vectorised.

    Parameters
    ----------
    x_F, y_F : float or array_like
        Follower's position [m].
    psi_F : float or array_like
        Follower's heading [rad].
    x_Fd, y_Fd : float or array_like
        Desired point (4.9) [m], e.g. from :func:`desired_point`.
    """
    return _errors(*(np.asarray(a, dtype=float) for a in (x_F, y_F, psi_F, x_Fd, y_Fd)))


def error_rates(psi_L, u_L, v_L, r_L, psi_F, u_F, v_F, r_F, x_EF, y_EF, d, theta_delta):
    """(x_EF_dot, y_EF_dot) [m/s] by (4.13), which this module re-derives and confirms
    (errata item 12). Vectorised.

    Parameters
    ----------
    psi_L, u_L, v_L, r_L : float or array_like
        Local leader's heading [rad], surge and sway speed [m/s] and yaw rate [rad/s].
    psi_F, u_F, v_F, r_F : float or array_like
        The follower's, in the same units.
    x_EF, y_EF : float or array_like
        Formation errors (4.10) [m].
    d, theta_delta : float or array_like
        Desired distance [m] and angle [rad] of (4.9).
    """
    args = (psi_L, u_L, v_L, r_L, psi_F, u_F, v_F, r_F, x_EF, y_EF, d, theta_delta)
    return _error_rates(*(np.asarray(a, dtype=float) for a in args))


def error_rates_compact(U_L, beta_L, psi_L, r_L, psi_F, u_F, v_F, r_F, x_EF, y_EF, d, theta_delta):
    """(x_EF_dot, y_EF_dot) [m/s] by (4.14), psi_EF_star = beta_L + psi_L - psi_F; equal to
    :func:`error_rates` with u_L = U_L cos beta_L, v_L = U_L sin beta_L.

    Parameters
    ----------
    U_L : float or array_like
        Leader's total speed sqrt(u_L^2 + v_L^2) [m/s].
    beta_L : float or array_like
        Leader's sideslip angle atan2(v_L, u_L) [rad].
    psi_L, r_L : float or array_like
        Leader's heading [rad] and yaw rate [rad/s].
    psi_F, u_F, v_F, r_F : float or array_like
        Follower's heading [rad], surge and sway speed [m/s] and yaw rate [rad/s].
    x_EF, y_EF : float or array_like
        Formation errors (4.10) [m].
    d, theta_delta : float or array_like
        Desired distance [m] and angle [rad] of (4.9).
    """
    U_L, beta_L, psi_L, r_L, psi_F, u_F, v_F, r_F, x_EF, y_EF, d, th = (
        np.asarray(a, dtype=float)
        for a in (U_L, beta_L, psi_L, r_L, psi_F, u_F, v_F, r_F, x_EF, y_EF, d, theta_delta)
    )
    ps = beta_L + psi_L - psi_F  # psi_EF_star of (4.14)
    ang = th - psi_L + psi_F
    return (
        U_L * np.cos(ps) + r_L * d * np.sin(ang) + r_F * y_EF - u_F,
        U_L * np.sin(ps) + r_L * d * np.cos(ang) - r_F * x_EF - v_F,
    )


def error_rates_as_printed(psi_L, u_L, v_L, r_L, psi_F, u_F, v_F, r_F, x_EF, y_EF, d, theta_delta):
    """(x_EF_dot, y_EF_dot) with the angle theta_delta - psi_L - psi_F of (4.17)-(4.20) and
    (4.27), as printed (wrong: errata item 12). For showing the finite-difference check fail.

    Parameters
    ----------
    psi_L, u_L, v_L, r_L : float or array_like
        Local leader's heading [rad], surge and sway speed [m/s] and yaw rate [rad/s].
    psi_F, u_F, v_F, r_F : float or array_like
        The follower's, in the same units.
    x_EF, y_EF : float or array_like
        Formation errors (4.10) [m].
    d, theta_delta : float or array_like
        Desired distance [m] and angle [rad] of (4.9).
    """
    U = np.hypot(u_L, v_L)
    beta = np.arctan2(v_L, u_L)
    ang = np.asarray(theta_delta) - psi_L - psi_F
    return (
        U * np.cos(psi_L - psi_F + beta) + r_L * d * np.sin(ang) + r_F * y_EF - u_F,
        U * np.sin(psi_L - psi_F + beta) + r_L * d * np.cos(ang) - r_F * x_EF - v_F,
    )


def desired_point_velocity(psi_L, u_L, v_L, r_L, a, b):
    """Velocity [m/s] (inertial, through the water) of the desired point at a body offset of a
    leader: V_d = R(psi_L) (u_L - r_L b, v_L + r_L a). Vectorised.

    Parameters
    ----------
    psi_L : float or array_like
        Leader's heading [rad].
    u_L, v_L : float or array_like
        Leader's surge and sway speed [m/s].
    r_L : float or array_like
        Leader's yaw rate [rad/s].
    a, b : float or array_like
        Offset of the desired point in the leader's body axes [m] (a forward, b to starboard;
        :func:`offset_vector`).
    """
    psi_L, u_L, v_L, r_L, a, b = (np.asarray(q, dtype=float) for q in (psi_L, u_L, v_L, r_L, a, b))
    bx, by = u_L - r_L * b, v_L + r_L * a
    c, s = np.cos(psi_L), np.sin(psi_L)
    return c * bx - s * by, s * bx + c * by


# --------------------------------------------------------------------------------------------
# Initial states


def scattered_positions(
    formation: Formation,
    leader_pose,
    radius: float = 30.0,
    min_separation: float = 10.0,
    seed: int = 0,
    n_runs: int | None = None,
    max_tries: int = 10_000,
) -> np.ndarray:
    """Follower start positions scattered uniformly in discs of ``radius`` [m] about their
    places in the shape, no two vehicles (leader included) closer than ``min_separation`` [m].

    Parameters
    ----------
    formation : the formation
    leader_pose : (x, y, psi) of the leader [m, m, rad]
    radius : disc radius [m], > 0
    min_separation : smallest start distance between any two vehicles [m], >= 0
    seed : seed of numpy's default generator (reproducible)
    n_runs : None for one draw (array (N-1, 2)), else that many (array (n_runs, N-1, 2))
    max_tries : draws allowed per follower before giving up, >= 1

    Rejection sampling, one follower at a time; ValueError if ``max_tries`` draws fail.
    """
    radius = validate.real("radius", radius, 0.0, 1e4, lo_open=True, unit="m")
    min_separation = validate.real("min_separation", min_separation, 0.0, 1e4, unit="m")
    rng = np.random.default_rng(seed)
    P = formation.slot_points(*[float(q) for q in leader_pose])
    runs = 1 if n_runs is None else int(n_runs)
    out = np.empty((runs, formation.n_followers, 2))
    for i in range(runs):
        placed = [P[0]]
        for k in range(1, formation.n_vehicles):
            for _ in range(max_tries):
                rho = radius * math.sqrt(rng.uniform())
                ang = rng.uniform(-math.pi, math.pi)
                q = P[k] + rho * np.array([math.cos(ang), math.sin(ang)])
                if min(math.dist(q, z) for z in placed) >= min_separation:
                    break
            else:
                raise ValueError(
                    f"min_separation={min_separation} m cannot be met within "
                    f"radius={radius} m for vehicle {k}"
                )
            placed.append(q)
            out[i, k - 1] = q
    return out[0] if n_runs is None else out


# --------------------------------------------------------------------------------------------
# Finite-difference check of the error space (errata 12)


def sample_pairs(n: int, seed: int = 0) -> dict:
    """n random leader-follower states (seeded, uniform): positions within +-50 m, headings in
    [-pi, pi), u in [0.3, 2] m/s, abs(v) <= 0.3 m/s, abs(r) <= 0.1 rad/s, d in [0, 40] m,
    theta_delta in [-pi, pi). Returns a dict of (n,) arrays named as in (4.1)-(4.14).

    Parameters
    ----------
    n : int
        Number of states, >= 1.
    seed : int
        Seed of numpy's default generator.
    """
    if isinstance(n, bool) or not isinstance(n, int | np.integer) or n < 1:
        raise ValueError(f"n must be an integer >= 1, got {n!r}")
    rng = np.random.default_rng(seed)
    q = {}
    for name in ("x_L", "y_L", "x_F", "y_F"):
        q[name] = rng.uniform(-50.0, 50.0, n)
    for name in ("psi_L", "psi_F", "theta_delta"):
        q[name] = rng.uniform(-math.pi, math.pi, n)
    for name in ("u_L", "u_F"):
        q[name] = rng.uniform(0.3, 2.0, n)
    for name in ("v_L", "v_F"):
        q[name] = rng.uniform(-0.3, 0.3, n)
    for name in ("r_L", "r_F"):
        q[name] = rng.uniform(-0.1, 0.1, n)
    q["d"] = rng.uniform(0.0, 40.0, n)
    return q


def error_rate_residual(q: dict, form: str = "exact", h: float = 1e-5) -> float:
    """Max abs difference [m/s] between the central difference of (4.10) along the kinematics
    (4.1), (4.5) and the claimed (x_EF_dot, y_EF_dot): ``form`` "exact" ((4.13), as re-derived)
    or "printed" (the angle theta_delta - psi_L - psi_F of (4.17)-(4.20)). The central
    difference is exact to O(h^2) (about 1e-9 m/s here); a wrong claim is off by order r_L d.

    Parameters
    ----------
    q : dict
        Leader-follower states, as returned by :func:`sample_pairs`.
    form : str
        "exact" or "printed", the claim to test.
    h : float
        Central-difference step [s], > 0.
    """
    if form not in ("exact", "printed"):
        raise ValueError(f"form must be 'exact' or 'printed', got {form!r}")
    if not (math.isfinite(h) and h > 0):
        raise ValueError(f"h must be > 0 s, got {h!r}")

    def errors(tau):
        pL = q["psi_L"] + tau * q["r_L"]
        pF = q["psi_F"] + tau * q["r_F"]
        cL, sL = np.cos(q["psi_L"]), np.sin(q["psi_L"])
        cF, sF = np.cos(q["psi_F"]), np.sin(q["psi_F"])
        xl = q["x_L"] + tau * (q["u_L"] * cL - q["v_L"] * sL)
        yl = q["y_L"] + tau * (q["u_L"] * sL + q["v_L"] * cL)
        xf = q["x_F"] + tau * (q["u_F"] * cF - q["v_F"] * sF)
        yf = q["y_F"] + tau * (q["u_F"] * sF + q["v_F"] * cF)
        xd, yd = desired_point(xl, yl, pL, q["d"], q["theta_delta"])
        return formation_errors(xf, yf, pF, xd, yd)

    xp, yp = errors(h)
    xm, ym = errors(-h)
    x0, y0 = errors(0.0)
    args = (q["psi_L"], q["u_L"], q["v_L"], q["r_L"], q["psi_F"], q["u_F"], q["v_F"], q["r_F"])
    args += (x0, y0, q["d"], q["theta_delta"])
    claim = error_rates(*args) if form == "exact" else error_rates_as_printed(*args)
    num = ((xp - xm) / (2 * h), (yp - ym) / (2 * h))
    return float(max(np.max(np.abs(a - b)) for a, b in zip(num, claim, strict=True)))
