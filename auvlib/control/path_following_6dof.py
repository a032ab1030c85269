"""Chapter 3's path-following laws flown on the 6-DOF plant, with the depth autopilot on the stern
planes: what the roll, pitch and heave the laws were not designed for cost them.

Each law (:mod:`auvlib.control.printed_law`, :mod:`~auvlib.control.corrected_law`,
:mod:`~auvlib.control.baseline_law`) runs unchanged. It is given chapter 3's view of the 6-DOF
state, the measurements a 3-DOF design reads:

    (x, y, psi, u, v, r)  <-  position, Euler heading and body velocities of the 6-DOF state

and its own states (virtual target, gains, filters), and it believes chapter 3's model of the
vehicle's horizontal plane (:meth:`auvlib.sixdof.params.SixDofParams.planar`). Its thrust and
rudder drive the 6-DOF plant; the stern planes come from the depth loop of
:mod:`auvlib.control.autopilot6` (steps 1-3), given the law's rudder. The commanded depth follows
the path's arc length, z_d = z_0 + slope * s with z_d_dot = slope * s_dot (the law's virtual
target), so a circle with a slope is a helix: a 3-D path followed by heading (the law's rudder)
plus depth (the stern planes).

Augmented state: the 12 plant states (:data:`auvlib.sixdof.model.STATE_NAMES`), the law's own
states (its STATES after the first six), then theta_c, theta_c_dot, xi_z (the depth loop). The
parameter vector nests the law's whole chapter-3 vector as its last part, so the law reads it
with its own constant offsets.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .. import models, paths, validate
from ..integrators import clone_kernel, clone_tag
from ..layout import Block, Field, Layout, Part
from ..models import ActuatorLimits, Current
from ..sim import ClosedLoop
from ..sixdof import model
from ..sixdof.model import PLANT6
from ..sixdof.params import SixDofParams
from . import autopilot6 as ap
from . import path_following as pf
from .guidance import IS, PL0

__all__ = [
    "DEPTH",
    "LAYOUT",
    "DEPTH_STATES",
    "DEPTH_SIGNALS",
    "PathFollowing6Spec",
    "states_of",
    "signals_of",
    "kernels_of",
    "path_following6",
    "initial_state",
    "run",
    "helix_slope",
]

#: The depth command along the path: z_d = z_0 + slope * s.
DEPTH = Block(
    "depth along the path",
    [Field("z_0", doc="commanded depth at s = 0 [m]"), Field("slope", doc="dz_d/ds [-]")],
)
#: Parameter layout: the 6-DOF plant, the model the depth loop inverts, its gains, the depth
#: command, then the law's chapter-3 vector (its own layout, path included).
LAYOUT = Layout(
    "path following 6-DOF",
    [
        Part("plant", PLANT6),
        Part("model", PLANT6),
        Part("gains", ap.GAINS6),
        Part("depth", DEPTH),
        Part("law"),
    ],
)
_PL0 = LAYOUT.static["plant"]
_MD0 = LAYOUT.static["model"]
_G0 = LAYOUT.static["gains"]
_LAW0 = LAYOUT.static["law"]
_D = LAYOUT.index("depth")
_H = LAYOUT.H
_G = ap.GAINS6.index

DEPTH_STATES = ("theta_c", "theta_c_dot", "xi_z")
#: Signals after the law's own: the stern planes and the depth loop.
DEPTH_SIGNALS = (
    "delta_s",
    "delta_s_cmd",
    "z_d",
    "e_z",
    "theta_d",
    "z2",
    "z3",
    "U3",
)


def states_of(law: str) -> tuple:
    """The augmented state names of one law on the 6-DOF plant.

    Parameters
    ----------
    law : str
        "thesis", "corrected" or "baseline".

    Returns
    -------
    tuple of str
    """
    validate.choice("law", law, tuple(pf.LAWS))
    return model.STATE_NAMES + pf.LAWS[law].STATES[6:] + DEPTH_STATES


def signals_of(law: str) -> tuple:
    """The signal names of one law on the 6-DOF plant: the law's, then :data:`DEPTH_SIGNALS`.

    Parameters
    ----------
    law : str
        "thesis", "corrected" or "baseline".

    Returns
    -------
    tuple of str
    """
    validate.choice("law", law, tuple(pf.LAWS))
    return pf.LAWS[law].SIGNALS + DEPTH_SIGNALS


# --------------------------------------------------------------------------------------------
# Compiled templates, cloned per law (LAW, LAW_SIGNALS, NX3, NSIG3 bound as globals)
# --------------------------------------------------------------------------------------------

LAW = None
LAW_SIGNALS = None
NX3 = 0
NSIG3 = 0


def _eval_template(t, x, p, dx):
    n = int(p[_H.law_n])
    pl = p[_LAW0 : _LAW0 + n]
    x3 = np.empty(NX3)
    o3 = np.zeros(NX3)
    # chapter 3's view: position, Euler heading, body velocities; then the law's states
    x3[0] = x[0]
    x3[1] = x[1]
    x3[2] = x[5]
    x3[3] = x[6]
    x3[4] = x[7]
    x3[5] = x[11]
    for i in range(6, NX3):
        x3[i] = x[6 + i]
    r = LAW(t, x3, pl, o3)
    for i in range(6, NX3):
        dx[6 + i] = o3[i]
    T, dr = models.saturate(r.T_cmd, r.delta_r_cmd, pl, PL0)
    # depth along the path, from the law's virtual target
    j = 6 + NX3
    slope = p[_D.slope]
    z_d = p[_D.z_0] + slope * x3[IS]
    z_rate = slope * o3[IS]
    thc, thcd, xi = x[j], x[j + 1], x[j + 2]
    u_min = p[_G0 + _G.u_min]
    c_min = p[_G0 + _G.c_phi_min]
    thcdd, xi_dot, e_z, R, alpha_e, gamma, gamma_d, theta_d = ap.pitch_loop(
        t, x, thc, thcd, xi, z_d, z_rate, p, _G0
    )
    c3, z2, z3, q_d, cg = ap.pitch_request(
        x, thc, thcd, thcdd, p[_G0 + _G.k_theta], p[_G0 + _G.k_q], c_min
    )
    a_q, a_r, br_q, br_r, bs_q, bs_r, cr_q, cr_r, cs_q, cs_r = ap.fin_model(x, T, p, _MD0, u_min)
    tp = math.sin(x[3]) / cg
    ds_cmd = ap.stern_for_request(
        c3, tp, dr, a_q, a_r, br_q, br_r, bs_q, bs_r, cr_q, cr_r, cs_q, cs_r
    )
    dx[j] = thcd
    dx[j + 1] = thcdd
    dx[j + 2] = xi_dot
    return T, dr, ds_cmd, z_d, e_z, theta_d, z2, z3, x3


def _rhs_template(t, x, p, dx):
    T, dr, ds_cmd, z_d, e_z, theta_d, z2, z3, x3 = EVAL(t, x, p, dx)
    model.plant_rhs(x, T, dr, ds_cmd, p, _PL0, dx)


def _signals_template(t, x, p, out):
    dx = np.empty(x.shape[0])
    T, dr, ds_cmd, z_d, e_z, theta_d, z2, z3, x3 = EVAL(t, x, p, dx)
    n = int(p[_H.law_n])
    buf = np.empty(NSIG3)
    LAW_SIGNALS(t, x3, p[_LAW0 : _LAW0 + n], buf)
    for i in range(NSIG3):
        out[i] = buf[i]
    _, _, ds = model.saturate(T, dr, ds_cmd, p, _PL0)
    out[NSIG3] = ds
    out[NSIG3 + 1] = ds_cmd
    out[NSIG3 + 2] = z_d
    out[NSIG3 + 3] = e_z
    out[NSIG3 + 4] = theta_d
    out[NSIG3 + 5] = z2
    out[NSIG3 + 6] = z3
    out[NSIG3 + 7] = math.sqrt(x[6] * x[6] + x[7] * x[7] + x[8] * x[8])


EVAL = None
_KERNELS: dict = {}


def kernels_of(law: str):
    """The compiled (rhs, signals) of one law on the 6-DOF plant (cloned once per law with the
    law's kernels bound, like :func:`auvlib.integrators.kernels_for`, so numba caches them).

    Parameters
    ----------
    law : str
        "thesis", "corrected" or "baseline".

    Returns
    -------
    tuple
        (rhs, signals), compiled.
    """
    validate.choice("law", law, tuple(pf.LAWS))
    if law in _KERNELS:
        return _KERNELS[law]
    mod = pf.LAWS[law]
    law_fn = {"thesis": "thesis_law", "corrected": "corrected_law", "baseline": "baseline_law"}
    bound = {
        "LAW": getattr(mod, law_fn[law]),
        "LAW_SIGNALS": mod.signals,
        "NX3": len(mod.STATES),
        "NSIG3": len(mod.SIGNALS),
    }
    tag = clone_tag(mod.signals)
    ev = clone_kernel(_eval_template, bound, f"_eval6__{tag}")
    rhs = clone_kernel(_rhs_template, {"EVAL": ev}, f"_rhs6__{tag}")
    sig = clone_kernel(_signals_template, {**bound, "EVAL": ev}, f"_signals6__{tag}")
    _KERNELS[law] = (rhs, sig)
    return rhs, sig


# --------------------------------------------------------------------------------------------
# Builder
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class PathFollowing6Spec:
    """What a 6-DOF path-following loop was built from.

    Parameters
    ----------
    law : str
        "thesis", "corrected" or "baseline".
    law_loop : ClosedLoop
        The law's chapter-3 loop (its gains, path, the planar model it believes).
    params : SixDofParams
        The 6-DOF vehicle.
    gains : AutopilotGains6
        The depth loop's settings.
    z_0 : float
        Commanded depth at s = 0 [m].
    slope : float
        dz_d/ds [-] (0: constant depth; > 0: a descending helix on a circle).
    current : Current
        A constant current.
    """

    law: str
    law_loop: ClosedLoop
    params: SixDofParams
    gains: ap.AutopilotGains6
    z_0: float
    slope: float
    current: Current


def path_following6(
    law: str,
    path,
    params: SixDofParams,
    gains=None,
    depth: float = 10.0,
    slope: float = 0.0,
    depth_gains: ap.AutopilotGains6 | None = None,
    current: Current | None = None,
) -> ClosedLoop:
    """Chapter 3's law ``law`` on ``path`` flying the 6-DOF vehicle, the stern planes holding
    the depth z_d = depth + slope * s.

    Parameters
    ----------
    law : str
        "thesis", "corrected" or "baseline".
    path : auvlib.paths.Path
        The horizontal path.
    params : SixDofParams
        The 6-DOF vehicle; the law believes its planar coefficients (non-strict:
        :meth:`~auvlib.sixdof.params.SixDofParams.planar`) and its rudder and thrust limits.
    gains : dataclass or None
        The law's gains (default its recommended ones).
    depth : float
        Commanded depth at s = 0 [m], in [0, 1e4].
    slope : float
        dz_d/ds [-], in [-1, 1].
    depth_gains : AutopilotGains6 or None
        The depth loop's settings (default :meth:`AutopilotGains6.for_vehicle`).
    current : Current or None
        A constant current (default none).

    Returns
    -------
    ClosedLoop
        States :func:`states_of`, signals :func:`signals_of`.
    """
    validate.choice("law", law, tuple(pf.LAWS))
    if not isinstance(params, SixDofParams):
        raise TypeError(f"params must be a SixDofParams, got {type(params).__name__}")
    if not isinstance(path, paths.Path):
        raise TypeError(f"path must be an auvlib.paths path, got {type(path).__name__}")
    depth = validate.real("depth", depth, 0.0, 1e4, unit="m")
    slope = validate.real("slope", slope, -1.0, 1.0)
    depth_gains = ap.AutopilotGains6.for_vehicle(params) if depth_gains is None else depth_gains
    if not isinstance(depth_gains, ap.AutopilotGains6):
        raise TypeError(f"depth_gains must be an AutopilotGains6, got {type(depth_gains)}")
    current = Current() if current is None else current
    limits = ActuatorLimits(params.rudder_max, params.thrust_min, params.thrust_max)
    law_loop = pf.build(law, path, gains, params=params.planar(strict=False), limits=limits)
    p = LAYOUT.pack(
        plant=model.plant_parameters(params, (), current),
        model=model.plant_parameters(params),
        gains=depth_gains,
        depth={"z_0": depth, "slope": slope},
        law=law_loop.params,
    )
    rhs, sig = kernels_of(law)
    bounds = np.concatenate([model.BOUNDS, law_loop.bounds[6:], [10.0, 10.0, 1e7]])
    return ClosedLoop(
        name=f"{pf.LAW_NAMES[law]} law on the 6-DOF {params.name}",
        state_names=states_of(law),
        rhs=rhs,
        params=p,
        bounds=bounds,
        signal_names=signals_of(law),
        signals=sig,
        spec=PathFollowing6Spec(law, law_loop, params, depth_gains, depth, slope, current),
        layout=LAYOUT,
    )


def initial_state(loop: ClosedLoop, plant_state, s0=None) -> np.ndarray:
    """The augmented initial state of a 6-DOF path-following loop.

    The law's states start as chapter 3 starts them (:func:`auvlib.control.path_following.
    initial_state` on the horizontal view of ``plant_state``); the pitch filter starts at the
    vehicle's pitch, the depth integral at 0.

    Parameters
    ----------
    loop : ClosedLoop
        A loop built by :func:`path_following6`.
    plant_state : array_like
        The 12 plant states.
    s0 : float or None
        The virtual target's start [m] (default: the closest point of the path).

    Returns
    -------
    numpy.ndarray
    """
    spec = getattr(loop, "spec", None)
    if not isinstance(spec, PathFollowing6Spec):
        raise ValueError("loop must be built by auvlib.control.path_following_6dof")
    x = validate.array("plant_state", plant_state, (12,))
    x3 = pf.initial_state(spec.law_loop, x[[0, 1, 5, 6, 7, 11]], s0)
    return np.concatenate([x, x3[6:], [x[4], 0.0, 0.0]])


def run(
    law: str,
    path,
    params: SixDofParams,
    plant_state,
    t_final: float = 1000.0,
    **kwargs,
):
    """Build, start and simulate a 6-DOF path-following loop.

    Parameters
    ----------
    law : str
        "thesis", "corrected" or "baseline".
    path : auvlib.paths.Path
        The horizontal path.
    params : SixDofParams
        The 6-DOF vehicle.
    plant_state : array_like
        The 12 initial plant states.
    t_final : float
        Run length [s].
    **kwargs
        Keywords of :func:`path_following6` (gains, depth, slope, depth_gains, current) and of
        :func:`auvlib.sim.simulate` (sample_dt, rtol, ...).

    Returns
    -------
    SimResult
    """
    from ..sim import simulate

    build = {
        k: kwargs.pop(k)
        for k in ("gains", "depth", "slope", "depth_gains", "current")
        if k in kwargs
    }
    loop = path_following6(law, path, params, **build)
    return simulate(loop, initial_state(loop, plant_state), t_final, **kwargs)


def helix_slope(pitch: float, radius: float) -> float:
    """dz/ds of a helix that descends ``pitch`` metres per turn of a circle of ``radius``.

    Parameters
    ----------
    pitch : float
        Depth change per turn [m] (> 0 descends).
    radius : float
        Radius of the circle [m], > 0.

    Returns
    -------
    float
        pitch / (2 pi radius) [-].
    """
    pitch = validate.real("pitch", pitch, -1e3, 1e3, unit="m")
    radius = validate.positive("radius", radius, "m")
    return pitch / (2.0 * math.pi * radius)
