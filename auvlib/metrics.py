"""Path-following metrics computed from a simulation result and its path (Table 3.4 and the
acceptance table of chapter 3).

All metrics are computed on the result's output samples (``res.t``, uniform ``sample_dt``), so
they are as fine as the sampling; a run that diverged is measured up to its divergence and
flagged. Definitions:

- **distance to the path** d(t) [m]: the distance from (x, y) to the closest point of the path,
  :func:`distance_to_path`;
- **reaching time** [s]: the first sample time after which d stays below ``tol`` (default
  0.1 m) for the rest of the run; 0 if it always does, None if it never does (or the run
  did not complete: it diverged, or stopped at the step budget);
- **rudder range** [rad]: min/max of the applied delta_r over the whole run and after the first
  5 s (the start-up transient excluded); the commanded range is reported beside it;
- **thrust range** [N]: min/max of the applied T;
- **steady cross-track error** [m]: max d over the last 10 % of the run;
- **cross-track error after reaching** [m]: max d from the reaching time on;
- **surge-speed error RMS after reaching** [m/s]: sqrt(mean((u - u_d)^2)) from the reaching time
  on (None if never reached);
- **rudder total variation** [rad]: sum |delta_r[k+1] - delta_r[k]| over the samples, a fair
  "less actuation" figure (it grows with chattering, unlike the range).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

import numpy as np

from . import validate

__all__ = [
    "REACH_TOLERANCE",
    "STARTUP_S",
    "STEADY_FRACTION",
    "distance_to_path",
    "reaching_time",
    "total_variation",
    "PathFollowingMetrics",
    "path_following_metrics",
]

#: Default reaching tolerance [m].
REACH_TOLERANCE = 0.1
#: Start-up window excluded from the "after start-up" rudder range [s].
STARTUP_S = 5.0
#: Fraction of the run over which the steady cross-track error is taken.
STEADY_FRACTION = 0.1


def distance_to_path(path, x, y, s_guess=None) -> np.ndarray:
    """Distance [m] from points (x, y) [m] to the path (vectorised).

    The global closest point (``path.project``) is used; if ``s_guess`` (e.g. the virtual
    target's arc length, ``res["s"]``) is given, the local closest point near it is computed
    too and the smaller distance kept. Both are distances to points of the path, so neither can
    underestimate the true distance; the second guards against a global search that settles on
    the wrong branch where a path crosses itself (the lemniscate's centre).

    Parameters
    ----------
    path : Path
        An :mod:`auvlib.paths` path.
    x, y : array_like
        Positions in the inertial frame [m], equal shapes, within +-1e15 m.
    s_guess : array_like or None
        Arc lengths [m] near which to search locally as well (same shape as ``x``), e.g. the
        virtual target's ``res["s"]``; None: the global search only.
    """
    # 1e15 m is far beyond any ocean, and keeps hypot from overflowing
    x = validate.array("x", x, lo=-1e15, hi=1e15, unit="m")
    y = validate.array("y", y, lo=-1e15, hi=1e15, unit="m")
    s = path.project(x, y)
    px, py = path.position(s)
    d = np.hypot(x - px, y - py)
    if s_guess is not None:
        sl = path.project(x, y, s_guess=np.asarray(s_guess, dtype=float))
        qx, qy = path.position(sl)
        d = np.minimum(d, np.hypot(x - qx, y - qy))
    return d


def reaching_time(t, d, tol: float = REACH_TOLERANCE):
    """First sample time after which the distance stays below the tolerance.

    Parameters
    ----------
    t : array_like
        Sample times [s], 1-D, nonempty.
    d : array_like
        Distance to the path at those times [m], same shape as ``t``.
    tol : float
        Reaching tolerance [m], > 0.

    Returns
    -------
    float or None
        t[k] [s] for the first k with d[k:] < tol everywhere; None if d[-1] >= tol.
    """
    tol = validate.positive("tol", tol, "m")
    t = np.asarray(t, dtype=float)
    d = np.asarray(d, dtype=float)
    if t.shape != d.shape or t.ndim != 1 or t.size == 0:
        raise ValueError(f"t and d must be 1-D of equal nonzero length, got {t.shape}, {d.shape}")
    bad = np.flatnonzero(~(d < tol))
    if bad.size == 0:
        return float(t[0])
    if bad[-1] == t.size - 1:
        return None
    return float(t[bad[-1] + 1])


def total_variation(a) -> float:
    """sum abs(a[k+1] - a[k]) over the finite samples (in the units of a).

    Parameters
    ----------
    a : array_like
        A sampled signal, e.g. the applied rudder delta_r [rad]; non-finite samples are dropped
        first.
    """
    try:
        a = np.asarray(a, dtype=float)
    except OverflowError:  # an int beyond float64
        raise ValueError("a must hold numbers within float64's range") from None
    except (TypeError, ValueError):
        raise TypeError("a must be an array of real numbers") from None
    a = a[np.isfinite(a)]
    with np.errstate(over="ignore"):
        tv = float(np.sum(np.abs(np.diff(a)))) if a.size > 1 else 0.0
    if not math.isfinite(tv):
        raise ValueError("a has samples too large: its total variation overflows float64")
    return tv


@dataclass(frozen=True)
class PathFollowingMetrics:
    """The metrics of one run (SI units; None where undefined). See the module docstring.

    Parameters
    ----------
    law : str
        Label of the law (or run).
    diverged : bool
        Whether the run diverged.
    diverged_at_s : float or None
        Time of the earliest divergence [s] (None if the run did not diverge).
    diverged_signal : str or None
        Name of the state that diverged first (None if the run did not diverge).
    reaching_time_s : float or None
        Reaching time [s] at ``reach_tolerance_m`` (None if never reached or diverged).
    rudder_min_rad, rudder_max_rad : float
        Range of the applied rudder delta_r over the whole run [rad].
    rudder_min_after_startup_rad, rudder_max_after_startup_rad : float
        Range of the applied rudder from :data:`STARTUP_S` on [rad].
    rudder_cmd_min_rad, rudder_cmd_max_rad : float
        Range of the commanded (unsaturated) rudder [rad]; the applied one if not recorded.
    thrust_min_N, thrust_max_N : float
        Range of the applied thrust T [N].
    cross_track_steady_m : float
        Largest distance to the path over the last :data:`STEADY_FRACTION` of the run [m].
    cross_track_after_reaching_m : float or None
        Largest distance to the path from the reaching time on [m].
    surge_error_rms_mps : float or None
        RMS of u - u_d from the reaching time on [m/s].
    rudder_total_variation_rad : float
        Total variation of the applied rudder, :func:`total_variation` [rad].
    t_final_s : float
        Last valid sample time [s] (a diverged run is cut at its divergence).
    reach_tolerance_m : float
        The reaching tolerance used [m].
    stop_reason : str
        Why the run ended (:attr:`auvlib.sim.SimResult.stop_reason`): ``"completed"``,
        ``"diverged"``, ``"step_budget"``, ``"step_underflow"`` or ``"interrupted"``. A run that
        did not complete has no reaching time.
    """

    law: str
    diverged: bool
    diverged_at_s: float | None
    diverged_signal: str | None
    reaching_time_s: float | None
    rudder_min_rad: float
    rudder_max_rad: float
    rudder_min_after_startup_rad: float
    rudder_max_after_startup_rad: float
    rudder_cmd_min_rad: float
    rudder_cmd_max_rad: float
    thrust_min_N: float
    thrust_max_N: float
    cross_track_steady_m: float
    cross_track_after_reaching_m: float | None
    surge_error_rms_mps: float | None
    rudder_total_variation_rad: float
    t_final_s: float
    reach_tolerance_m: float
    stop_reason: str = "completed"

    def as_dict(self) -> dict:
        return asdict(self)


def path_following_metrics(
    res,
    path,
    u_d: float = 1.0,
    tol: float = REACH_TOLERANCE,
    law: str | None = None,
) -> PathFollowingMetrics:
    """The metrics of a single-run :class:`auvlib.sim.SimResult` of a path-following loop.

    Parameters
    ----------
    res : single run with states x, y, u and signals T, delta_r (and delta_r_cmd, s if present)
    path : the path followed
    u_d : desired surge speed [m/s]
    tol : reaching tolerance [m], > 0
    law : label (default: res.name)
    """
    if res.batch:
        raise ValueError("res must be a single run; use res.run(i) for run i of a batch")
    for key in ("x", "y", "u", "T", "delta_r"):
        if key not in res:
            raise ValueError(f"res must contain {key!r} (a path-following result)")
    if not tol > 0:
        raise ValueError(f"tol must be > 0 m, got {tol!r}")
    t = res.t
    s_guess = res["s"] if "s" in res else None
    d = distance_to_path(path, res["x"], res["y"], s_guess)
    div = min(res.divergences, key=lambda e: e.t) if res.diverged else None
    stop = getattr(res, "stop_reason", "diverged" if div is not None else "completed")
    tr = reaching_time(t, d, tol) if stop == "completed" else None
    dr = res["delta_r"]
    drc = res["delta_r_cmd"] if "delta_r_cmd" in res else dr
    T = res["T"]
    late = t >= STARTUP_S
    if not late.any():
        late = np.ones_like(t, dtype=bool)
    n_last = max(1, int(np.ceil(STEADY_FRACTION * t.size)))
    after = t >= tr if tr is not None else None
    u_e = res["u"] - u_d
    return PathFollowingMetrics(
        law=law if law is not None else res.name,
        diverged=div is not None,
        diverged_at_s=None if div is None else float(div.t),
        diverged_signal=None if div is None else div.signal,
        reaching_time_s=tr,
        rudder_min_rad=float(dr.min()),
        rudder_max_rad=float(dr.max()),
        rudder_min_after_startup_rad=float(dr[late].min()),
        rudder_max_after_startup_rad=float(dr[late].max()),
        rudder_cmd_min_rad=float(drc.min()),
        rudder_cmd_max_rad=float(drc.max()),
        thrust_min_N=float(T.min()),
        thrust_max_N=float(T.max()),
        cross_track_steady_m=float(d[-n_last:].max()),
        cross_track_after_reaching_m=None if after is None else float(d[after].max()),
        surge_error_rms_mps=None if after is None else float(np.sqrt(np.mean(u_e[after] ** 2))),
        rudder_total_variation_rad=total_variation(dr),
        t_final_s=float(t[-1]),
        reach_tolerance_m=float(tol),
        stop_reason=stop,
    )
