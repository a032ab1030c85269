"""Depth hold in 6-DOF under a fixed thrust and rudder: the pitch and stern-plane loop of
:mod:`auvlib.control.autopilot6` alone, for the turning circle and the zig-zag of
:mod:`auvlib.maneuvers6`."""

from __future__ import annotations

import math

import numpy as np

from .. import validate
from .._jit import jit
from ..layout import Block, Field, Layout, Part, slots
from ..models import Current
from ..sim import ClosedLoop
from ..sixdof import model
from ..sixdof.model import PLANT6
from ..sixdof.params import SixDofParams
from .autopilot6 import Autopilot6Spec, fin_model, pitch_loop, pitch_request, stern_for_request
from .autopilot6_settings import GAINS6, AutopilotGains6, Command6

__all__ = [
    "HOLD_COMMAND",
    "HOLD_LAYOUT",
    "HOLD_STATES",
    "HOLD_SIGNALS",
    "hold_rhs",
    "hold_signals",
    "depth_hold",
    "hold_initial_state",
]

_G = GAINS6.index

#: Commands of the depth-hold loop: fixed thrust and rudder, commanded depth.
HOLD_COMMAND = Block(
    "depth hold command",
    [
        Field("T", doc="thrust [N]"),
        Field("delta_r", doc="rudder [rad]"),
        Field("z_d", doc="commanded depth [m]"),
    ],
)
#: Parameter layout of the depth-hold loop.
HOLD_LAYOUT = Layout(
    "depth hold 6-DOF",
    [
        Part("plant", PLANT6),
        Part("model", PLANT6),
        Part("gains", GAINS6),
        Part("command", HOLD_COMMAND),
    ],
)
#: States of the depth-hold loop: the plant's, the pitch filter and the depth integral.
HOLD_STATES = model.STATE_NAMES + ("theta_c", "theta_c_dot", "xi_z")
#: Its signals.
HOLD_SIGNALS = ("T", "delta_r", "delta_s", "delta_s_cmd", "e_z", "z2", "z3", "U")
_HP0 = HOLD_LAYOUT.static["plant"]
_HM0 = HOLD_LAYOUT.static["model"]
_HG0 = HOLD_LAYOUT.static["gains"]
_HC = HOLD_LAYOUT.index("command")
_HS = slots("depth hold 6-DOF", HOLD_SIGNALS)


@jit()
def _hold(t, x, p, dx):
    T, dr, _ = model.saturate(p[_HC.T], p[_HC.delta_r], 0.0, p, _HP0)
    u_min = p[_HG0 + _G.u_min]
    thc, thcd, xi = x[12], x[13], x[14]
    thcdd, xi_dot, e_z, R, alpha_e, gamma, gamma_d, theta_d = pitch_loop(
        t, x, thc, thcd, xi, p[_HC.z_d], 0.0, p, _HG0
    )
    c3, z2, z3, q_d, cg = pitch_request(
        x, thc, thcd, thcdd, p[_HG0 + _G.k_theta], p[_HG0 + _G.k_q], p[_HG0 + _G.c_phi_min]
    )
    a_q, a_r, br_q, br_r, bs_q, bs_r, cr_q, cr_r, cs_q, cs_r = fin_model(x, T, p, _HM0, u_min)
    ds_cmd = stern_for_request(
        c3, math.sin(x[3]) / cg, dr, a_q, a_r, br_q, br_r, bs_q, bs_r, cr_q, cr_r, cs_q, cs_r
    )
    dx[12] = thcd
    dx[13] = thcdd
    dx[14] = xi_dot
    return T, dr, ds_cmd, e_z, z2, z3


@jit()
def hold_rhs(t, x, p, dx):
    """The compiled right-hand side of the depth-hold loop (:func:`depth_hold`).

    Parameters
    ----------
    t : float
        Time [s].
    x : numpy.ndarray
        The state (:data:`HOLD_STATES`).
    p : numpy.ndarray
        The parameter vector (:data:`HOLD_LAYOUT`).
    dx : numpy.ndarray
        Output: d/dt of the state.
    """
    T, dr, ds_cmd, e_z, z2, z3 = _hold(t, x, p, dx)
    model.plant_rhs(x, T, dr, ds_cmd, p, _HP0, dx)


@jit()
def hold_signals(t, x, p, out):
    """The compiled :data:`HOLD_SIGNALS` of the depth-hold loop.

    Parameters
    ----------
    t : float
        Time [s].
    x : numpy.ndarray
        The state (:data:`HOLD_STATES`).
    p : numpy.ndarray
        The parameter vector (:data:`HOLD_LAYOUT`).
    out : numpy.ndarray
        Output: the signals.
    """
    dx = np.empty(x.shape[0])
    T, dr, ds_cmd, e_z, z2, z3 = _hold(t, x, p, dx)
    _, _, ds = model.saturate(T, dr, ds_cmd, p, _HP0)
    out[_HS.T] = T
    out[_HS.delta_r] = dr
    out[_HS.delta_s] = ds
    out[_HS.delta_s_cmd] = ds_cmd
    out[_HS.e_z] = e_z
    out[_HS.z2] = z2
    out[_HS.z3] = z3
    out[_HS.U] = math.sqrt(x[6] * x[6] + x[7] * x[7] + x[8] * x[8])


def depth_hold(
    params: SixDofParams,
    thrust,
    rudder,
    depth: float = 10.0,
    gains: AutopilotGains6 | None = None,
    model_params: SixDofParams | None = None,
    current: Current | None = None,
) -> ClosedLoop:
    """Fixed thrust and rudder, the stern planes holding a depth (steps 1-3 with the rudder
    given): the loop of the 6-DOF turning circle and zig-zag.

    Arrays of thrust and rudder (of equal length) make a batch.

    Parameters
    ----------
    params : SixDofParams
        The vehicle.
    thrust : float or array_like
        Thrust T [N].
    rudder : float or array_like
        Rudder delta_r [rad].
    depth : float
        Depth to hold [m], in [0, 1e4].
    gains : AutopilotGains6 or None
        Settings (default :meth:`AutopilotGains6.for_vehicle`).
    model_params : SixDofParams or None
        The vehicle the depth loop believes it flies (default ``params``).
    current : Current or None
        A constant current (default none).

    Returns
    -------
    ClosedLoop
        States :data:`HOLD_STATES`, signals :data:`HOLD_SIGNALS`.
    """
    if not isinstance(params, SixDofParams):
        raise TypeError(f"params must be a SixDofParams, got {type(params).__name__}")
    gains = AutopilotGains6.for_vehicle(params) if gains is None else gains
    model_params = params if model_params is None else model_params
    depth = validate.real("depth", depth, 0.0, 1e4, unit="m")
    T = validate.array("thrust", thrust, unit="N")
    dr = validate.array("rudder", rudder, unit="rad")
    base = HOLD_LAYOUT.pack(
        plant=model.plant_parameters(params, (), current),
        model=model.plant_parameters(model_params),
        gains=gains,
        command={"T": 0.0, "delta_r": 0.0, "z_d": depth},
    )
    if T.ndim or dr.ndim:
        T, dr = np.broadcast_arrays(np.atleast_1d(T), np.atleast_1d(dr))
        p = np.tile(base, (T.size, 1))
        p[:, _HC.T], p[:, _HC.delta_r] = T, dr
    else:
        p = base
        p[_HC.T], p[_HC.delta_r] = float(T), float(dr)
    bounds = np.concatenate([model.BOUNDS, [10.0, 10.0, 1e7]])
    spec = Autopilot6Spec(
        params,
        model_params,
        gains,
        Command6(depth=depth, speed_mode="thrust", thrust=float(np.ravel(T)[0])),
        Current() if current is None else current,
    )
    return ClosedLoop(
        name=f"depth hold 6-DOF ({params.name})",
        state_names=HOLD_STATES,
        rhs=hold_rhs,
        params=p,
        bounds=bounds,
        signal_names=HOLD_SIGNALS,
        signals=hold_signals,
        spec=spec,
        layout=HOLD_LAYOUT,
    )


def hold_initial_state(plant_state) -> np.ndarray:
    """The depth-hold loop's initial state: the plant state, the pitch filter on the vehicle's
    pitch, the integral at 0.

    Parameters
    ----------
    plant_state : array_like
        (12,) or (N, 12) plant states.

    Returns
    -------
    numpy.ndarray
        (15,) or (N, 15).
    """
    X = validate.array("plant_state", plant_state)
    single = X.ndim == 1
    X = np.atleast_2d(X)
    if X.shape[1] != 12:
        raise ValueError(f"plant_state must have shape (12,) or (N, 12), got {X.shape}")
    out = np.zeros((X.shape[0], len(HOLD_STATES)))
    out[:, :12] = X
    out[:, 12] = X[:, 4]
    return out[0] if single else out
