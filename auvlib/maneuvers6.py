"""Standard manoeuvres in 6-DOF, beside their 3-DOF counterparts: the turning circle (with roll),
the zig-zag and the dive.

In 6-DOF the depth is not free to drift during a horizontal manoeuvre test: the stern planes hold
it (the depth loop of :mod:`auvlib.control.autopilot6`, flown alone by
:func:`auvlib.control.depth_hold6.depth_hold`), as a real vehicle's depth autopilot does during
its turning and zig-zag trials.
The rudder and thrust are fixed (turning circle) or switched on heading events (zig-zag), as in
:mod:`auvlib.maneuvers`. The zig-zag integrates each leg with ``scipy.integrate.solve_ivp`` and a
terminal heading event, with the same tolerances as the 3-DOF :func:`auvlib.maneuvers.zigzag`, so
the two compare fairly; its right-hand side is the compiled 6-DOF loop.

Turning-circle figures (Fossen 2011, sec. 13.1): the advance (distance along the initial course
when the heading has changed by 90 deg), the tactical diameter (distance across it at 180 deg),
and from the steady turn (the last quarter of the run) the turning radius U_h / abs(psi_dot)
(U_h the horizontal speed), the speed, the roll (heel) and the drift angle.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.integrate import solve_ivp

from . import validate
from .control import depth_hold6 as dh
from .integrators import kernels_for
from .maneuvers import zigzag
from .models import ActuatorLimits
from .open_loop import open_loop
from .sim import SimResult, simulate
from .sixdof.open_loop import initial_state, open_loop6
from .sixdof.params import SixDofParams

__all__ = [
    "TurningFigures",
    "turning_figures",
    "turning_circle6",
    "turning_circle3",
    "ZigZag6Result",
    "zigzag6",
    "zigzag3",
    "dive",
]


@dataclass(frozen=True)
class TurningFigures:
    """The figures of a turning circle (module docstring).

    Attributes
    ----------
    advance_m : float or None
        Along the initial course when the heading has turned 90 deg [m] (None: never turned).
    tactical_diameter_m : float or None
        Across the initial course when it has turned 180 deg [m].
    radius_m : float
        Steady turning radius U_h / abs(psi_dot) [m].
    yaw_rate : float
        Steady psi_dot [rad/s].
    speed : float
        Steady speed U [m/s].
    roll : float
        Steady roll (heel) angle [rad] (0 in 3-DOF).
    drift : float
        Steady drift (sideslip) angle atan2(v, u) [rad].
    """

    advance_m: float | None
    tactical_diameter_m: float | None
    radius_m: float
    yaw_rate: float
    speed: float
    roll: float
    drift: float


def turning_figures(res: SimResult) -> TurningFigures:
    """The turning-circle figures of a run that starts at heading psi(0) on a straight course.

    Parameters
    ----------
    res : SimResult
        A single run with states x, y, psi, u, v (and phi, w if 6-DOF).

    Returns
    -------
    TurningFigures
    """
    if res.batch:
        raise ValueError("res must be a single run; use res.run(i) for run i of a batch")
    t = res.t
    psi = np.unwrap(res["psi"])
    turned = np.abs(psi - psi[0])
    c, s = math.cos(psi[0]), math.sin(psi[0])
    along = c * (res["x"] - res["x"][0]) + s * (res["y"] - res["y"][0])
    across = -s * (res["x"] - res["x"][0]) + c * (res["y"] - res["y"][0])

    def at(angle, what):
        k = np.flatnonzero(turned >= angle)
        if k.size == 0:
            return None
        i = int(k[0])
        f = (angle - turned[i - 1]) / (turned[i] - turned[i - 1]) if i > 0 else 0.0
        return float(abs(what[i - 1] + f * (what[i] - what[i - 1]))) if i > 0 else 0.0

    late = t >= t[0] + 0.75 * (t[-1] - t[0])
    psi_dot = np.gradient(psi, t)[late].mean()
    u, v = res["u"][late], res["v"][late]
    w = res["w"][late] if "w" in res else np.zeros_like(u)
    U = np.sqrt(u**2 + v**2 + w**2).mean()
    vx, vy = np.gradient(res["x"], t)[late], np.gradient(res["y"], t)[late]
    U_h = np.hypot(vx, vy).mean()
    return TurningFigures(
        advance_m=at(math.pi / 2, along),
        tactical_diameter_m=at(math.pi, across),
        radius_m=float(U_h / abs(psi_dot)) if psi_dot != 0 else math.inf,
        yaw_rate=float(psi_dot),
        speed=float(U),
        roll=float(res["phi"][late].mean()) if "phi" in res else 0.0,
        drift=float(np.arctan2(v, u).mean()),
    )


def turning_circle6(
    params: SixDofParams,
    thrust: float,
    rudder: float,
    t_final: float = 600.0,
    depth: float = 10.0,
    u0: float | None = None,
    **sim_kwargs,
) -> SimResult:
    """A turning circle in 6-DOF: fixed thrust and rudder from a straight run, depth held.

    Parameters
    ----------
    params : SixDofParams
        The vehicle.
    thrust : float
        Thrust [N].
    rudder : float
        Rudder [rad].
    t_final : float
        Run length [s].
    depth : float
        Depth held by the stern planes [m].
    u0 : float or None
        Initial surge [m/s] (default: the straight-running speed sqrt(T / -X_uu)).
    **sim_kwargs
        Keywords of :func:`auvlib.sim.simulate`.

    Returns
    -------
    SimResult
    """
    u0 = _straight_speed(params.X_uu, thrust) if u0 is None else validate.real("u0", u0)
    loop = dh.depth_hold(params, thrust, rudder, depth)
    return simulate(loop, dh.hold_initial_state(initial_state(u0, depth)), t_final, **sim_kwargs)


def turning_circle3(
    params: SixDofParams,
    thrust: float,
    rudder: float,
    t_final: float = 600.0,
    u0: float | None = None,
    **sim_kwargs,
) -> SimResult:
    """The same turning circle with chapter 3's model of the vehicle's horizontal plane.

    Parameters
    ----------
    params : SixDofParams
        The vehicle (its :meth:`~auvlib.sixdof.params.SixDofParams.planar` coefficients and
        limits are flown; non-strict).
    thrust : float
        Thrust [N].
    rudder : float
        Rudder [rad].
    t_final : float
        Run length [s].
    u0 : float or None
        Initial surge [m/s] (default sqrt(T / -X_uu)).
    **sim_kwargs
        Keywords of :func:`auvlib.sim.simulate`.

    Returns
    -------
    SimResult
    """
    u0 = _straight_speed(params.X_uu, thrust) if u0 is None else validate.real("u0", u0)
    limits = ActuatorLimits(params.rudder_max, params.thrust_min, params.thrust_max)
    loop = open_loop(thrust, rudder, params.planar(strict=False), limits)
    return simulate(loop, [0.0, 0.0, 0.0, u0, 0.0, 0.0], t_final, **sim_kwargs)


def _straight_speed(X_uu, thrust):
    thrust = validate.positive("thrust", thrust, "N")
    return math.sqrt(thrust / -X_uu) if X_uu < 0 else 0.0


@dataclass(frozen=True)
class ZigZag6Result:
    """A 6-DOF zig-zag run.

    Attributes
    ----------
    t : numpy.ndarray
        (n,) [s].
    states : numpy.ndarray
        (n, 15): the 12 plant states, theta_c, theta_c_dot, xi_z (the depth loop).
    rudder : numpy.ndarray
        (n,) applied delta_r [rad].
    stern : numpy.ndarray
        (n,) applied delta_s [rad].
    switch_times : numpy.ndarray
        Times the rudder was flipped [s].
    overshoots : numpy.ndarray
        Heading overshoot after each switch beyond the threshold [rad].
    """

    t: np.ndarray
    states: np.ndarray
    rudder: np.ndarray
    stern: np.ndarray
    switch_times: np.ndarray
    overshoots: np.ndarray

    def __getitem__(self, name: str) -> np.ndarray:
        i = dh.HOLD_STATES.index(name)
        return self.states[:, i]


def zigzag6(
    params: SixDofParams,
    rudder: float = math.radians(20.0),
    heading_switch: float = math.radians(20.0),
    thrust: float | None = None,
    u0: float | None = None,
    depth: float = 10.0,
    n_switches: int = 6,
    t_max: float = 2000.0,
) -> ZigZag6Result:
    """The rudder/heading zig-zag test in 6-DOF, depth held by the stern planes.

    As in :func:`auvlib.maneuvers.zigzag`: delta_r > 0 turns the vehicle to negative r, so the
    first leg applies +rudder until psi <= -heading_switch, the next -rudder until
    psi >= +heading_switch, and so on.

    Parameters
    ----------
    params : SixDofParams
        The vehicle.
    rudder : float
        Rudder amplitude [rad], in (0, rudder_max].
    heading_switch : float
        Heading change that flips the rudder [rad], in (0, pi/2).
    thrust : float or None
        Thrust [N] (default: the thrust that holds 1 m/s, -X_uu).
    u0 : float or None
        Initial surge [m/s] (default: the straight-running speed of the thrust).
    depth : float
        Depth held [m].
    n_switches : int
        Rudder flips, 1..50.
    t_max : float
        Give up after this time [s].

    Returns
    -------
    ZigZag6Result
    """
    if not isinstance(params, SixDofParams):
        raise TypeError(f"params must be a SixDofParams, got {type(params).__name__}")
    rudder = validate.real("rudder", rudder, 0.0, params.rudder_max, lo_open=True, unit="rad")
    heading_switch = validate.real(
        "heading_switch", heading_switch, 0.0, math.pi / 2, lo_open=True, hi_open=True, unit="rad"
    )
    thrust = -params.X_uu if thrust is None else validate.positive("thrust", thrust, "N")
    u0 = _straight_speed(params.X_uu, thrust) if u0 is None else validate.positive("u0", u0)
    n_switches = validate.integer("n_switches", n_switches, 1, 50)
    loop = dh.depth_hold(params, thrust, rudder, depth)
    kern = kernels_for(loop.rhs, loop.signals)
    x = dh.hold_initial_state(initial_state(u0, depth))
    P = np.atleast_2d(loop.params).copy()
    i_dr = dh.HOLD_LAYOUT.index("command").delta_r

    def f(t, y):
        dX = np.empty((1, y.size))
        kern.rhs_many(t, y[None, :], P, dX)
        return dX[0]

    t0, sign = 0.0, 1.0
    ts, xs, rs, events = [], [], [], []
    for _ in range(n_switches + 1):
        target = -sign * heading_switch
        P[0, i_dr] = sign * rudder

        def reached(t, s, target=target):
            return s[5] - target

        reached.terminal = True
        reached.direction = 1.0 if target > 0 else -1.0
        leg = solve_ivp(
            f, (t0, t_max), x, events=reached, rtol=1e-9, atol=1e-11, max_step=0.5
        )  # the tolerances of auvlib.maneuvers.zigzag
        ts.append(leg.t)
        xs.append(leg.y.T)
        rs.append(np.full(leg.t.size, sign * rudder))
        if leg.status != 1:
            break
        t0, x = leg.t_events[0][0], leg.y_events[0][0]
        events.append(t0)
        sign = -sign
    t = np.concatenate(ts)
    states = np.concatenate(xs)
    rud = np.concatenate(rs)
    stern = np.empty(t.size)
    sig = np.empty(len(dh.HOLD_SIGNALS))
    Pk = P.copy()
    j = dh.HOLD_SIGNALS.index("delta_s")
    for k in range(t.size):
        Pk[0, i_dr] = rud[k]
        loop.signals(t[k], states[k], Pk[0], sig)
        stern[k] = sig[j]
    over = []
    for k in range(len(events) - 1):
        seg = (t >= events[k]) & (t <= events[k + 1])
        over.append(np.max(np.abs(states[seg, 5])) - heading_switch)
    return ZigZag6Result(t, states, rud, stern, np.array(events[:n_switches]), np.array(over))


def zigzag3(
    params: SixDofParams,
    rudder: float = math.radians(20.0),
    heading_switch: float = math.radians(20.0),
    thrust: float | None = None,
    u0: float | None = None,
    n_switches: int = 6,
    t_max: float = 2000.0,
):
    """The same zig-zag with chapter 3's model of the vehicle's horizontal plane
    (:func:`auvlib.maneuvers.zigzag` on :meth:`~auvlib.sixdof.params.SixDofParams.planar`).

    Parameters
    ----------
    params : SixDofParams
        The vehicle.
    rudder : float
        Rudder amplitude [rad].
    heading_switch : float
        Heading change that flips the rudder [rad].
    thrust : float or None
        Thrust [N] (default -X_uu, which holds 1 m/s).
    u0 : float or None
        Initial surge [m/s] (default the straight-running speed of the thrust).
    n_switches : int
        Rudder flips.
    t_max : float
        Give up after this time [s].

    Returns
    -------
    auvlib.maneuvers.ZigZagResult
    """
    thrust = -params.X_uu if thrust is None else validate.positive("thrust", thrust, "N")
    u0 = _straight_speed(params.X_uu, thrust) if u0 is None else validate.positive("u0", u0)
    limits = ActuatorLimits(params.rudder_max, params.thrust_min, params.thrust_max)
    return zigzag(
        rudder, heading_switch, thrust, u0, n_switches, t_max, params.planar(strict=False), limits
    )


def dive(
    params: SixDofParams,
    thrust: float,
    stern: float,
    t_final: float = 120.0,
    depth: float = 5.0,
    u0: float | None = None,
    rudder: float = 0.0,
    **sim_kwargs,
) -> SimResult:
    """An open-loop dive: a constant stern-plane angle from straight and level running.

    Parameters
    ----------
    params : SixDofParams
        The vehicle.
    thrust : float
        Thrust [N].
    stern : float
        Stern planes [rad] (> 0 dives).
    t_final : float
        Run length [s].
    depth : float
        Initial depth [m].
    u0 : float or None
        Initial surge [m/s] (default sqrt(T / -X_uu)).
    rudder : float
        Rudder [rad].
    **sim_kwargs
        Keywords of :func:`auvlib.sim.simulate`.

    Returns
    -------
    SimResult
    """
    u0 = _straight_speed(params.X_uu, thrust) if u0 is None else validate.real("u0", u0)
    return simulate(
        open_loop6(thrust, rudder, stern, params), initial_state(u0, depth), t_final, **sim_kwargs
    )
