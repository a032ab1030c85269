"""Serret-Frenet path following, sec. 3.6: three laws behind one interface.

Each builder returns a :class:`auvlib.sim.ClosedLoop` over the state

    x, y, psi, u, v, r                       (the plant, :mod:`auvlib.models`)
    s, K_s, K_psi, K_u, K_r                  (virtual target (3.15) and the gains of (3.40))
    one to five law states                   (filters, see each law)

with the named parameter layout of :mod:`auvlib.control.guidance` (plant, the law's model,
guidance, the law's block, the path), so one compiled right-hand side serves every path, gain
set, vehicle and actuator limit. The loop carries a :class:`PathFollowingSpec` of what built it.

- :func:`thesis_as_printed`: the law exactly as printed, errors included; ``fixes`` repairs
  chosen errata one at a time (:mod:`auvlib.control.printed_law`).
- :func:`corrected`: the design with the confirmed errata fixed and made saturation-aware
  (command-filtered backstepping); the law of the workbench (:mod:`auvlib.control.corrected_law`).
- :func:`baseline`: the thesis's reference [1] in the Lapierre-Soetanto form
  (:mod:`auvlib.control.baseline_law`), for Table 3.4.

Signals every law records (one source of truth, recomputed from the state): ``T``, ``delta_r``
(applied, i.e. saturated), ``T_cmd``, ``delta_r_cmd`` (what the law asked for), ``x_e``, ``y_e``,
``psi_e``, ``psi_e_star``, ``alpha`` (approach angle), ``psi_bar`` (= psi_e* - alpha), ``u_e``,
``r_e``, ``alpha_r`` (desired yaw rate), ``s_dot``, ``beta_s`` (sideslip), ``beta`` (the
coefficient of r, (3.24)), ``K_s``, ``K_psi``, ``K_u``, ``K_r``; plus law-specific ones
(:data:`SIGNALS`).

The derivation steps V1 -> V4 of each law, with the claims the notebook verifies, are in
:mod:`auvlib.derivations.path_following`.

Examples
--------
>>> from auvlib import paths
>>> res = run("corrected", paths.Circle(radius=50.0), t_final=200.0)
>>> res.final["t"], bool(abs(res.final["y_e"]) < 1.0)
(200.0, True)
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, fields

import numpy as np

from .. import models, paths, validate
from ..disturbances import RealWater, pack_disturbances
from ..models import PLANT_BOUNDS, ActuatorLimits, Current
from ..params import INFANTE, VehicleParams
from ..sim import ClosedLoop, SimResult, simulate
from . import baseline_law, corrected_law, current_law, disturbed, los_law, printed_law
from .baseline_law import BaselineGains
from .corrected_law import CorrectedGains
from .current_law import CurrentGains
from .guidance import I_LAW, IKR, IKS, IS
from .los_law import LOSGains
from .printed_law import (
    FIX_NAMES,
    FIX_REPAIRS,
    FIXES,
    ThesisGains,
    filtered_differentiator,
    fix_bits,
    hp_filter_339,
)

__all__ = [
    "ThesisGains",
    "CorrectedGains",
    "BaselineGains",
    "CurrentGains",
    "LOSGains",
    "GAINS",
    "FIXES",
    "FIX_NAMES",
    "FIX_REPAIRS",
    "LAWS",
    "LAW_NAMES",
    "STATE_NAMES",
    "SIGNALS",
    "SECTION_3_7_STATE",
    "PathFollowingSpec",
    "thesis_as_printed",
    "corrected",
    "baseline",
    "corrected_current",
    "line_of_sight",
    "default_gains",
    "build",
    "law_of",
    "path_of",
    "initial_state",
    "run",
    "gains_dict",
    "Scenario",
    "acceptance_scenarios",
    "hp_filter_339",
    "filtered_differentiator",
]

#: The laws: their module (gains, layout, states, signals, compiled rhs and signals). The first
#: three are chapter 3's; corrected-current is the corrected law with a current estimate; los,
#: ilos and alos are the practitioner's peer (:mod:`auvlib.control.los_law`).
LAWS = {
    "thesis": printed_law,
    "corrected": corrected_law,
    "baseline": baseline_law,
    "corrected-current": current_law,
    "los": los_law,
    "ilos": los_law,
    "alos": los_law,
}
GAINS = {
    "thesis": ThesisGains,
    "corrected": CorrectedGains,
    "baseline": BaselineGains,
    "corrected-current": CurrentGains,
    "los": LOSGains,
    "ilos": LOSGains,
    "alos": LOSGains,
}
LAW_NAMES = {
    "thesis": "thesis as printed",
    "corrected": "corrected",
    "baseline": "baseline",
    "corrected-current": "corrected-current",
    "los": "LOS",
    "ilos": "ILOS",
    "alos": "ALOS",
}


def default_gains(law: str, u_d: float = 1.0):
    """The recommended gains of a law for a desired speed.

    Parameters
    ----------
    law : str
        A name of :data:`LAWS`.
    u_d : float
        Desired surge speed [m/s]; the LOS family is tuned for it by
        :func:`auvlib.control.los_law.tune` (the others take it as their ``u_d``;
        corrected-current also bounds its current estimate by V_max = min(0.5, u_d / 2) m/s).

    Returns
    -------
    dataclass
    """
    validate.choice("law", law, tuple(LAWS))
    if law in ("los", "ilos", "alos"):
        if u_d == 1.0:
            return LOSGains(variant=law)
        return LOSGains(variant=law, u_d=u_d, **los_law.tune(u_d=u_d))
    if law == "corrected-current":
        # the estimate's projection radius must stay below u_d: 0.5 m/s at 1 m/s, scaled below
        u_d = validate.real("u_d", u_d, 0.01, 10.0, unit="m/s")
        return GAINS[law](u_d=u_d, V_max=min(0.5, 0.5 * u_d))
    return GAINS[law](u_d=u_d)


STATE_NAMES = {law: mod.STATES for law, mod in LAWS.items()}
SIGNALS = {law: mod.SIGNALS for law, mod in LAWS.items()}

#: Bounds beyond which a run has diverged: the plant's (15 m/s, 5 rad/s, ...), s within 1e7 m,
#: gains within 1e6 (a gain beyond that is a runaway adaptation), filter states within 1e6.
_LAW_BOUND = 1e6

#: The sec. 3.7 initial plant state [x, y, psi, u, v, r]: at the origin, heading 0, u = 0.5 m/s.
SECTION_3_7_STATE = (0.0, 0.0, 0.0, 0.5, 0.0, 0.0)


@dataclass(frozen=True)
class PathFollowingSpec:
    """What a path-following :class:`~auvlib.sim.ClosedLoop` was built from.

    Parameters
    ----------
    law : str
        A name of :data:`LAWS`.
    gains : dataclass
        The law's settings (:data:`GAINS`).
    path : auvlib.paths.Path
        The path.
    plant_params : VehicleParams
        The vehicle the simulation integrates.
    law_params : VehicleParams
        The vehicle the law believes it controls (equal to ``plant_params`` unless a model
        error is studied).
    limits : ActuatorLimits
        Saturation, applied by the plant and known to the law.
    current : Current
        Constant ocean current (kinematic, :mod:`auvlib.models`).
    fixes : tuple of str
        Errata repaired in the printed law (names of :data:`FIX_NAMES`, as given).
    water : RealWater or None
        Model error, time-varying current and measurement noise (:mod:`auvlib.disturbances`).
    """

    law: str
    gains: object
    path: object
    plant_params: VehicleParams
    law_params: VehicleParams
    limits: ActuatorLimits
    current: Current
    fixes: tuple = ()
    water: RealWater | None = None


def _loop(
    law, gains, path, params, limits, current, law_params=None, fixes=(), water=None
) -> ClosedLoop:
    mod = LAWS[law]
    if not isinstance(gains, GAINS[law]):
        raise TypeError(f"gains must be a {GAINS[law].__name__}, got {type(gains).__name__}")
    if mod is los_law and gains.variant != law:
        raise ValueError(f"gains.variant must be {law!r} for law {law!r}, got {gains.variant!r}")
    if not isinstance(path, paths.Path):
        raise TypeError(f"path must be an auvlib.paths path, got {type(path).__name__}")
    for name, value, kind in (
        ("params", params, VehicleParams),
        ("law_params", params if law_params is None else law_params, VehicleParams),
        ("limits", limits, (ActuatorLimits, type(None))),
        ("current", current, (Current, type(None))),
        ("water", water, (RealWater, type(None))),
    ):
        if not isinstance(value, kind):
            raise TypeError(f"{name} must be a {kind}, got {type(value).__name__}")
    limits = ActuatorLimits() if limits is None else limits
    current = Current() if current is None else current
    law_params = params if law_params is None else law_params
    plant_params, eta = params, 1.0
    if water is not None and water.model_error is not None:
        plant_params = water.model_error.plant(params)
        eta = water.model_error.thrust_efficiency
    bits = fix_bits(fixes)
    dist = pack_disturbances(
        None if water is None else water.disturbances, 1.0 if water is None else water.horizon
    )
    p = mod.LAYOUT.pack(
        header={"path_kind": float(path.kind)},
        plant=models.plant_parameters(plant_params, limits, current, eta),
        model=law_params.as_array(),
        guide=gains,
        law=mod.BLOCK.pack(gains, fixes=float(bits)) if law == "thesis" else gains,
        path=np.asarray(path.kernel_params, dtype=float),
        dist=dist,
    )
    bounds = np.full(len(mod.STATES), _LAW_BOUND)
    bounds[:6] = PLANT_BOUNDS
    bounds[IS] = 1e7
    spec = PathFollowingSpec(
        law, gains, path, plant_params, law_params, limits, current, tuple(fixes), water
    )
    rhs, sig = mod.rhs, mod.signals
    if water is not None and water.disturbed:
        rhs, sig = disturbed.kernels(mod.KERNEL, mod.signals)
    return ClosedLoop(
        name=LAW_NAMES[law],
        state_names=mod.STATES,
        rhs=rhs,
        params=p,
        bounds=bounds,
        signal_names=mod.SIGNALS,
        signals=sig,
        spec=spec,
        layout=mod.LAYOUT,
    )


def thesis_as_printed(
    path,
    gains: ThesisGains | None = None,
    params: VehicleParams = INFANTE,
    limits: ActuatorLimits | None = None,
    current: Current | None = None,
    fixes=(),
    law_params: VehicleParams | None = None,
    water: RealWater | None = None,
) -> ClosedLoop:
    """The law of sec. 3.6 exactly as printed (:mod:`auvlib.control.printed_law`).

    Parameters
    ----------
    path : auvlib.paths.Path
        The path to follow.
    gains : ThesisGains or None
        Settings (default: Table 3.3 and sec. 3.7).
    params : VehicleParams
        The vehicle the simulation integrates.
    limits : ActuatorLimits or None
        Saturation (default :class:`~auvlib.models.ActuatorLimits`).
    current : Current or None
        Ocean current (default none).
    fixes : sequence of str
        Names from :data:`FIX_NAMES` to repair those errata only: "F3", "F5_F6", "gain_law"
        (:data:`FIXES`), "F5" or "F6" alone, or the equation numbers "3.22" (= F3), "3.30"
        (= F5 and F6), "3.40" (= gain_law); :data:`FIX_REPAIRS` says what each repairs.
    law_params : VehicleParams or None
        The vehicle the law believes it controls (default ``params``).

    water : RealWater or None
        Model error, time-varying current and measurement noise the law does not model
        (:mod:`auvlib.disturbances`).

    Returns
    -------
    ClosedLoop
        States :data:`STATE_NAMES` ["thesis"] (h_1, h_2: the filter states).
    """
    fix_bits(fixes)  # validates: a sequence of names from FIX_NAMES
    fixes = tuple(fixes)
    gains = ThesisGains() if gains is None else gains
    return _loop("thesis", gains, path, params, limits, current, law_params, fixes, water)


def corrected(
    path,
    gains: CorrectedGains | None = None,
    params: VehicleParams = INFANTE,
    limits: ActuatorLimits | None = None,
    current: Current | None = None,
    law_params: VehicleParams | None = None,
    water: RealWater | None = None,
) -> ClosedLoop:
    """The corrected law: sec. 3.6's design with the confirmed errata fixed, saturation-aware
    (:mod:`auvlib.control.corrected_law` derives it step by step).

    Parameters
    ----------
    path : auvlib.paths.Path
        The path to follow.
    gains : CorrectedGains or None
        Settings (default: the recommended ones).
    params : VehicleParams
        The vehicle the simulation integrates.
    limits : ActuatorLimits or None
        Saturation (default :class:`~auvlib.models.ActuatorLimits`).
    current : Current or None
        Ocean current (default none).
    law_params : VehicleParams or None
        The vehicle the law believes it controls (default ``params``).

    water : RealWater or None
        Model error, time-varying current and measurement noise the law does not model
        (:mod:`auvlib.disturbances`).

    Returns
    -------
    ClosedLoop
        States :data:`STATE_NAMES` ["corrected"].
    """
    gains = CorrectedGains() if gains is None else gains
    return _loop("corrected", gains, path, params, limits, current, law_params, (), water)


def baseline(
    path,
    gains: BaselineGains | None = None,
    params: VehicleParams = INFANTE,
    limits: ActuatorLimits | None = None,
    current: Current | None = None,
    law_params: VehicleParams | None = None,
    water: RealWater | None = None,
) -> ClosedLoop:
    """Reference [1] of the thesis in the Lapierre-Soetanto form
    (:mod:`auvlib.control.baseline_law`).

    Parameters
    ----------
    path : auvlib.paths.Path
        The path to follow.
    gains : BaselineGains or None
        Settings (default: the recommended ones).
    params : VehicleParams
        The vehicle the simulation integrates.
    limits : ActuatorLimits or None
        Saturation (default :class:`~auvlib.models.ActuatorLimits`).
    current : Current or None
        Ocean current (default none).
    law_params : VehicleParams or None
        The vehicle the law believes it controls (default ``params``).

    water : RealWater or None
        Model error, time-varying current and measurement noise the law does not model
        (:mod:`auvlib.disturbances`).

    Returns
    -------
    ClosedLoop
        States :data:`STATE_NAMES` ["baseline"] (r_f: filtered r_d).
    """
    gains = BaselineGains() if gains is None else gains
    return _loop("baseline", gains, path, params, limits, current, law_params, (), water)


def corrected_current(
    path,
    gains: CurrentGains | None = None,
    params: VehicleParams = INFANTE,
    limits: ActuatorLimits | None = None,
    current: Current | None = None,
    law_params: VehicleParams | None = None,
    water: RealWater | None = None,
) -> ClosedLoop:
    """The corrected law with a current estimate (:mod:`auvlib.control.current_law`).

    Parameters
    ----------
    path : auvlib.paths.Path
        The path to follow.
    gains : CurrentGains or None
        Settings (default: the recommended ones).
    params : VehicleParams
        The vehicle the simulation integrates.
    limits : ActuatorLimits or None
        Saturation (default :class:`~auvlib.models.ActuatorLimits`).
    current : Current or None
        Ocean current (default none); the law does not know it.
    law_params : VehicleParams or None
        The vehicle the law believes it controls (default ``params``).

    water : RealWater or None
        Model error, time-varying current and measurement noise the law does not model
        (:mod:`auvlib.disturbances`).

    Returns
    -------
    ClosedLoop
        States :data:`STATE_NAMES` ["corrected-current"].
    """
    gains = CurrentGains() if gains is None else gains
    return _loop("corrected-current", gains, path, params, limits, current, law_params, (), water)


def line_of_sight(
    path,
    gains: LOSGains | None = None,
    params: VehicleParams = INFANTE,
    limits: ActuatorLimits | None = None,
    current: Current | None = None,
    law_params: VehicleParams | None = None,
    water: RealWater | None = None,
) -> ClosedLoop:
    """The LOS family with its PID heading autopilot (:mod:`auvlib.control.los_law`).

    Parameters
    ----------
    path : auvlib.paths.Path
        The path to follow.
    gains : LOSGains or None
        Settings; its ``variant`` ("los", "ilos", "alos") picks the guidance (default ILOS).
    params : VehicleParams
        The vehicle the simulation integrates.
    limits : ActuatorLimits or None
        Saturation (default :class:`~auvlib.models.ActuatorLimits`).
    current : Current or None
        Ocean current (default none); the law does not know it.
    law_params : VehicleParams or None
        The vehicle the law (its feedforward and tuning) believes (default ``params``).

    water : RealWater or None
        Model error, time-varying current and measurement noise the law does not model
        (:mod:`auvlib.disturbances`).

    Returns
    -------
    ClosedLoop
        States :data:`STATE_NAMES` ["ilos"] (the same for every variant).
    """
    gains = LOSGains() if gains is None else gains
    if not isinstance(gains, LOSGains):
        raise TypeError(f"gains must be a LOSGains, got {type(gains).__name__}")
    return _loop(gains.variant, gains, path, params, limits, current, law_params, (), water)


_BUILDERS = {
    "thesis": thesis_as_printed,
    "corrected": corrected,
    "baseline": baseline,
    "corrected-current": corrected_current,
    "los": line_of_sight,
    "ilos": line_of_sight,
    "alos": line_of_sight,
}


def build(law: str, path, gains=None, **kwargs) -> ClosedLoop:
    """The loop of one law on a path.

    Parameters
    ----------
    law : str
        A name of :data:`LAWS`.
    path : auvlib.paths.Path
        The path to follow.
    gains : dataclass or None
        The law's gains (default: its recommended ones).
    **kwargs
        Keywords of the law's builder (params, limits, current, law_params, water; fixes
        for "thesis").

    Returns
    -------
    ClosedLoop
    """
    validate.choice("law", law, tuple(_BUILDERS))
    gains = default_gains(law) if gains is None else gains
    if LAWS[law] is los_law and isinstance(gains, LOSGains) and gains.variant != law:
        raise ValueError(f"gains.variant must be {law!r} for law {law!r}, got {gains.variant!r}")
    return _BUILDERS[law](path, gains, **kwargs)


def _spec(loop) -> PathFollowingSpec:
    if not isinstance(loop, ClosedLoop) or not isinstance(loop.spec, PathFollowingSpec):
        name = getattr(loop, "name", type(loop).__name__)
        raise ValueError(f"loop must be built by auvlib.control.path_following, got {name!r}")
    return loop.spec


def law_of(loop: ClosedLoop) -> str:
    """The law of a loop built here.

    Parameters
    ----------
    loop : ClosedLoop
        A loop built by this module.

    Returns
    -------
    str
        A name of :data:`LAWS`.
    """
    return _spec(loop).law


def path_of(loop: ClosedLoop):
    """The path of a loop built here, as the kernels see it.

    Parameters
    ----------
    loop : ClosedLoop
        A loop built by this module.

    Returns
    -------
    tuple
        (kind, kernel_params) of :func:`auvlib.paths.path_eval`.
    """
    path = _spec(loop).path
    return int(path.kind), np.asarray(path.kernel_params, dtype=float)


def initial_state(loop: ClosedLoop, plant_state=SECTION_3_7_STATE, s0=None) -> np.ndarray:
    """The augmented initial state for a plant state (or an (N, 6) batch of them).

    Gains start at their initial/nominal values, filters at rest (r_c = r(0), r_f = r(0)),
    compensations at 0.

    Parameters
    ----------
    loop : ClosedLoop
        A loop built by this module.
    plant_state : array_like
        [x, y, psi, u, v, r] (SI), shape (6,) or (N, 6).
    s0 : float or array_like or None
        The virtual target's start [m]; default: the closest point of the path (a global
        search, :func:`auvlib.paths.path_project`).

    Returns
    -------
    numpy.ndarray
        (nx,) or (N, nx).
    """
    spec = _spec(loop)
    X = validate.array("plant_state", plant_state)
    single = X.ndim == 1
    X = np.atleast_2d(X)
    if X.ndim != 2 or X.shape[1] != 6:
        raise ValueError(f"plant_state must have shape (6,) or (N, 6), got {X.shape}")
    out = np.zeros((X.shape[0], loop.nx))
    out[:, :6] = X
    kind, pp = path_of(loop)
    if s0 is None:
        s = np.array([paths.path_project(kind, pp, float(a), float(b), 2048) for a, b in X[:, :2]])
    else:
        s = np.broadcast_to(validate.array("s0", s0, unit="m"), (X.shape[0],))
    out[:, IS] = s
    g = spec.gains
    out[:, IKS : IKR + 1] = (g.K_s0, g.K_psi0, g.K_u0, g.K_r0)
    if spec.law in ("corrected", "baseline", "corrected-current"):
        out[:, I_LAW] = X[:, 5]  # the command / r_d filter at rest on r(0)
    return out[0] if single else out


def run(
    law: str,
    path,
    plant_state=SECTION_3_7_STATE,
    t_final: float = 1000.0,
    gains=None,
    s0=None,
    params: VehicleParams = INFANTE,
    limits: ActuatorLimits | None = None,
    current: Current | None = None,
    **sim_kwargs,
) -> SimResult:
    """Build the law, start it from ``plant_state`` and simulate.

    Parameters
    ----------
    law : str
        A name of :data:`LAWS`.
    path : auvlib.paths.Path
        The path to follow.
    plant_state : array_like
        Initial [x, y, psi, u, v, r] (default sec. 3.7's), or (N, 6) for a batch.
    t_final : float
        Run length [s].
    gains : dataclass or None
        The law's gains (default: its recommended ones).
    s0 : float or None
        The virtual target's start [m] (default: the closest point of the path).
    params : VehicleParams
        The vehicle.
    limits : ActuatorLimits or None
        Saturation.
    current : Current or None
        Ocean current.
    **sim_kwargs
        Keywords of :func:`auvlib.sim.simulate` (and ``fixes``, ``law_params``, ``water`` for
        the builder).

    Returns
    -------
    SimResult
    """
    build_kw = {k: sim_kwargs.pop(k) for k in ("fixes", "law_params", "water") if k in sim_kwargs}
    loop = build(law, path, gains, params=params, limits=limits, current=current, **build_kw)
    return simulate(loop, initial_state(loop, plant_state, s0), t_final, **sim_kwargs)


def gains_dict(gains) -> dict:
    """A gains dataclass as a plain dict (for JSON and tables).

    Parameters
    ----------
    gains : dataclass
        Any of the gains dataclasses.

    Returns
    -------
    dict
    """
    return {f.name: getattr(gains, f.name) for f in fields(gains)} if gains else asdict(gains)


# --------------------------------------------------------------------------------------------
# Acceptance scenarios (chapter 3)
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Scenario:
    """A path and a plant initial state, for tables.

    Parameters
    ----------
    name : str
        Label.
    path : auvlib.paths.Path
        The path.
    plant_state : tuple
        Initial [x, y, psi, u, v, r] (SI).
    """

    name: str
    path: object
    plant_state: tuple


def acceptance_scenarios(radii=(20.0, 50.0, 100.0)) -> list:
    """The chapter's acceptance scenarios, u(0) = 0.5 m/s, v(0) = r(0) = 0 (sec. 3.7).

    Circles: centre (0, 0), counter-clockwise, s = 0 at (0, -R) where psi_d = 0; the vehicle
    starts 0.5 R outside at (0, -1.5 R) heading 0, at the centre heading 0, and on the path at
    (0, -R) heading pi (opposite to the path). Line: the x axis, vehicle at (0, 30) m heading
    +pi/2 (90 deg error, moving away). Lemniscate and waypoint curve: the defaults of
    :mod:`auvlib.paths`, from the sec. 3.7 state (origin, heading 0).

    Parameters
    ----------
    radii : sequence of float
        Circle radii [m].

    Returns
    -------
    list of Scenario
    """
    out = []
    for R in radii:
        R = validate.positive("radius", R, "m")
        c = paths.make_path("circle", size=R)
        out.append(Scenario(f"circle R={R:g} outside", c, (0.0, -1.5 * R, 0.0, 0.5, 0.0, 0.0)))
        out.append(Scenario(f"circle R={R:g} centre", c, (0.0, 0.0, 0.0, 0.5, 0.0, 0.0)))
        out.append(Scenario(f"circle R={R:g} opposite", c, (0.0, -R, math.pi, 0.5, 0.0, 0.0)))
    out.append(
        Scenario(
            "line 30 m, 90 deg",
            paths.make_path("line"),
            (0.0, 30.0, math.pi / 2, 0.5, 0.0, 0.0),
        )
    )
    out.append(Scenario("lemniscate", paths.default_lemniscate(), SECTION_3_7_STATE))
    out.append(Scenario("waypoints", paths.default_waypoint_curve(), SECTION_3_7_STATE))
    return out
