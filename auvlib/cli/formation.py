"""``python -m auvlib simulate formation``: one formation run (chapter 4) and its metrics.

Unset flags take the recommended defaults, which pass every acceptance scenario: the
backstepping follower (:class:`auvlib.control.formation.BacksteppingGains`), the barrier safety
filter (:mod:`auvlib.control.formation.safety`, safety radius 1.2 hull lengths), chapter 3's
corrected leader at 1 m/s, a triangle of two followers 20 m apart on a
counter-clockwise circle of R = 50 m, followers scattered within 30 m of their places (seed 0),
900 s. JSON keys, once published, stay stable.
"""

from __future__ import annotations

import math

from ._common import (
    UsageError,
    add_current_argument,
    current_from_args,
    emit,
    finite_or_none,
    integer,
    real,
    stop_reason,
    subcommand,
)
from ._paths import add_path_arguments, path_from_args

__all__ = ["SHAPES", "PATHS", "LAWS", "SAFETY", "register_simulation"]

SAFETY = ("cbf", "heuristic", "off")
SHAPES = ("triangle", "wedge", "line", "column", "diamond")
PATHS = ("circle", "line", "lemniscate", "line-arc-line")
LAWS = ("backstepping", "fuzzy")


def _failure(text: str):
    import argparse

    try:
        vid, time = text.split("@")
        vid, time = int(vid), float(time)
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"expected VEHICLE@TIME (a follower id and a time in s), got {text!r}"
        ) from None
    if not (math.isfinite(time) and time >= 0):
        raise argparse.ArgumentTypeError(f"TIME must be finite and >= 0 s, got {text!r}")
    return vid, time


def register_simulation(group) -> None:
    """Add the ``formation`` kind (chapter 4) and its flags.

    Parameters
    ----------
    group : argparse._SubParsersAction
        The kinds group of the ``simulate`` command.
    """
    from .simulate import add_integrator_arguments

    p = subcommand(
        group,
        "formation",
        "formation control of N AUVs (chapter 4): a leader on a path, followers in a shape",
        _run,
    )
    p.add_argument("--shape", choices=SHAPES, default="triangle", help="(default triangle)")
    p.add_argument(
        "--followers", type=integer(1, 32), default=2, help="number of followers (default 2)"
    )
    p.add_argument(
        "--spacing",
        type=real(0, 1e3, lo_open=True, unit="m"),
        default=20.0,
        help="distance between neighbouring places [m] (default 20)",
    )
    p.add_argument(
        "--topology",
        choices=("chain", "star"),
        default="chain",
        help="chain: each follows the vehicle ahead of it (default); star: all follow the leader",
    )
    add_path_arguments(p, PATHS, a=150.0)
    p.add_argument("--law", choices=LAWS, default="backstepping", help="(default backstepping)")
    p.add_argument(
        "--follower-model",
        choices=("thesis", "full"),
        default="thesis",
        help="thesis: no rudder force in sway, (4.7) (default); full: (3.3)",
    )
    p.add_argument(
        "--t-final",
        type=real(0, 1e5, lo_open=True, unit="s"),
        default=900.0,
        help="run length [s] (default 900)",
    )
    p.add_argument(
        "--fail",
        type=_failure,
        action="append",
        default=None,
        metavar="VEHICLE@TIME",
        help="follower VEHICLE stops (thrust 0) at TIME [s]; repeatable",
    )
    p.add_argument(
        "--form-tolerance",
        type=real(0, 1e3, lo_open=True, unit="m"),
        default=0.5,
        help="formation error [m] that counts as formed (default 0.5)",
    )
    p.add_argument("--seed", type=integer(0, 2**31 - 1), default=0, help="start seed (default 0)")
    p.add_argument(
        "--safety",
        choices=SAFETY,
        default=None,
        help="cbf: the control-barrier-function filter on thrust and rudder (default); "
        "heuristic: the predictive avoid-robot schema; off: neither",
    )
    p.add_argument(
        "--safety-radius",
        type=real(1.0, 5.0, unit="hull lengths"),
        default=1.2,
        help="distance every pair is to stay above, in hull lengths (INFANTE: 4.215 m; "
        "default 1.2 = 5.06 m)",
    )
    p.add_argument(
        "--no-avoidance", action="store_true", help="the same as --safety off (kept for scripts)"
    )
    add_current_argument(p)
    add_integrator_arguments(p)
    p.set_defaults(sample_dt=0.5, rtol=1e-6)


def _run(args) -> int:
    import numpy as np

    from .. import formation as fm
    from ..control.formation import formation_loop, scattered_start, track
    from ..control.formation.safety import SafetyFilter
    from ..control.formation.scenarios import rudder_extremes
    from ..control.path_following import CorrectedGains
    from ..metrics_formation import formation_metrics
    from ..sim import simulate

    form = fm.make_formation(args.shape, args.followers, args.spacing, topology=args.topology)
    mode = args.safety or ("off" if args.no_avoidance else "cbf")
    if args.no_avoidance and args.safety not in (None, "off"):
        raise UsageError(f"argument --no-avoidance: not allowed with --safety {args.safety}")
    safety = SafetyFilter(mode, radius_hulls=args.safety_radius)
    dmin = form.min_slot_distance()
    if mode == "cbf" and not safety.barrier_distance < dmin:
        raise UsageError(
            f"argument --spacing: spacing too small for the safety filter: the closest places "
            f"are {dmin:.3g} m apart, the barrier distance (radius + 2 look-ahead) is "
            f"{safety.barrier_distance:.3g} m (a larger --spacing or a smaller --safety-radius)"
        )
    failures = None
    if args.fail:
        failures = {}
        for vid, time in args.fail:
            if not 1 <= vid <= args.followers:
                raise UsageError(
                    f"argument --fail: VEHICLE must be a follower id in [1, {args.followers}], "
                    f"got {vid}"
                )
            failures[vid] = time
    loop = formation_loop(
        form,
        path_from_args(args),
        args.law,
        failures=failures,
        follower_model=args.follower_model,
        safety=safety,
        current=current_from_args(args, below=CorrectedGains().u_d, below_flag="the leader's u_d"),
    )
    x0 = scattered_start(loop, seed=args.seed)
    res = simulate(
        loop,
        x0,
        args.t_final,
        method=args.method,
        rtol=args.rtol,
        atol=args.rtol * 1e-2,
        sample_dt=min(args.sample_dt, args.t_final),
    )
    m = formation_metrics(track(res, loop), args.form_tolerance)
    d = m.as_dict()
    out = {
        "diverged": res.diverged,
        "diverged_at_s": finite_or_none(res.divergences[0].t) if res.diverged else None,
        "min_separation_m": finite_or_none(d["min_separation_m"]),
        "min_separation_time_s": finite_or_none(d["min_separation_time_s"]),
        "min_separation_pair": d["min_separation_pair"],
        "safety_radius_m": d["safety_radius_m"],
        "safety": mode,
        "safety_radius_hulls": args.safety_radius,
        "separation_violations": int(np.sum(res["min_separation"] < safety.radius)),
        "cbf_active_samples": int(np.sum(res["cbf_active"] > 0)),
        "cbf_infeasible_samples": int(np.sum(res["cbf_infeasible"] > 0)),
        "form_tolerance_m": d["tolerance_m"],
        "formed": d["formed"],
        "time_to_form_s": finite_or_none(d["time_to_form_s"]),
        "vehicles": [
            {k: (finite_or_none(v) if isinstance(v, float) else v) for k, v in veh.items()}
            for veh in d["vehicles"]
        ],
        "rudder": rudder_extremes(res, form.n_vehicles),
        "shape": args.shape,
        "followers": args.followers,
        "spacing_m": args.spacing,
        "path": args.path,
        "law": args.law,
        "seed": args.seed,
        "t_final_s": args.t_final,
        "integrator": res.integrator,
        "stop_reason": stop_reason(res),
    }
    emit(out, args.json)
    return 0
