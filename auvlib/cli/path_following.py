"""``python -m auvlib simulate path-following``: one run of a chapter-3 law and its metrics.

Unset flags take the law's recommended defaults (:class:`auvlib.control.path_following.
CorrectedGains` and friends), the sec. 3.7 initial state (origin, heading 0, u = 0.5 m/s) and a
counter-clockwise circle of radius 50 m about the origin. JSON keys, once published, stay stable.

Guidance flags (``--k-delta``, ``--tau``, ``--approach-angle-deg``) and ``--initial-gains``
override the law's settings for the laws that have them (the printed law, the corrected laws and
the baseline); ``--fixes`` repairs errata of the printed law only (``--law thesis``). A flag
that does not apply to the chosen law is an error, not silently ignored. The output's
``settings`` states what the run used (guidance, initial gains, fixes), so a number carries its
settings.
"""

from __future__ import annotations

import math

from ._common import (
    UsageError,
    add_current_argument,
    current_from_args,
    emit,
    finite_or_none,
    real,
    stop_reason,
    subcommand,
)
from ._paths import add_path_arguments, path_from_args

__all__ = ["PATHS", "LAWS", "GUIDED_LAWS", "parse_fixes", "register_simulation"]

PATHS = ("circle", "line", "lemniscate", "waypoints")
LAWS = {
    "corrected": "corrected",
    "thesis": "thesis",
    "baseline": "baseline",
    "corrected-current": "corrected-current",
    "los": "los",
    "ilos": "ilos",
    "alos": "alos",
}
#: The laws with the Serret-Frenet guidance (3.15)/(3.17) and the four gains K_psi, K_u, K_r,
#: K_s: the guidance flags and --initial-gains apply to them (the LOS family has neither).
GUIDED_LAWS = ("thesis", "corrected", "corrected-current", "baseline")
_GUIDANCE_FLAGS = {
    "k_delta": "--k-delta",
    "tau": "--tau",
    "approach_angle_deg": "--approach-angle-deg",
}


def parse_fixes(text: str) -> tuple:
    """The fix names of ``--fixes``: a comma-separated list of names of
    :data:`auvlib.control.printed_law.FIX_NAMES` (equation numbers 3.22, 3.30, 3.40 or the
    errata names), ``all`` (every erratum) or ``none``.

    Parameters
    ----------
    text : str
        The flag's value.

    Returns
    -------
    tuple of str
        The names, in the order given, duplicates removed.

    Raises
    ------
    argparse.ArgumentTypeError
        For an empty item or an unknown name (the message lists the valid names).
    """
    import argparse

    from ..control.printed_law import FIX_NAMES, FIXES

    text = text.strip()
    if text == "all":
        return tuple(FIXES)
    if text == "none":
        return ()
    names = tuple(dict.fromkeys(n.strip() for n in text.split(",")))
    bad = [n for n in names if n not in FIX_NAMES]
    if bad:
        valid = ", ".join(("all", "none") + tuple(FIX_NAMES))
        raise argparse.ArgumentTypeError(f"unknown fix {bad[0]!r}; valid: {valid}")
    return names


def register_simulation(group) -> None:
    """Add the ``path-following`` kind (chapter 3) and its flags.

    Parameters
    ----------
    group : argparse._SubParsersAction
        The kinds group of the ``simulate`` command.
    """
    from .simulate import add_integrator_arguments

    p = subcommand(
        group,
        "path-following",
        "Serret-Frenet path following (chapter 3): one law on one path; prints its metrics",
        _run,
    )
    add_path_arguments(p, PATHS)
    p.add_argument("--x0", type=real(-1e6, 1e6, unit="m"), default=0.0, help="x(0) [m]")
    p.add_argument("--y0", type=real(-1e6, 1e6, unit="m"), default=0.0, help="y(0) [m]")
    p.add_argument("--psi0", type=real(-10, 10, unit="rad"), default=0.0, help="psi(0) [rad]")
    p.add_argument(
        "--u0",
        type=real(0, 5, lo_open=True, unit="m/s"),
        default=0.5,
        help="initial surge speed [m/s] (default 0.5, sec. 3.7)",
    )
    p.add_argument(
        "--u-d",
        type=real(0, 2.5, lo_open=True, unit="m/s"),
        default=1.0,
        help="desired surge speed u_d [m/s] (default 1)",
    )
    p.add_argument("--law", choices=tuple(LAWS), default="corrected", help="(default corrected)")
    p.add_argument(
        "--t-final",
        type=real(0, 1e5, lo_open=True, unit="s"),
        default=1000.0,
        help="run length [s] (default 1000)",
    )
    p.add_argument(
        "--rudder-limit",
        type=real(0, math.pi / 2, lo_open=True, hi_open=True, unit="rad"),
        default=0.4,
        help="|delta_r| limit [rad] (default 0.4)",
    )
    p.add_argument(
        "--reach-tolerance",
        type=real(0, 1e3, lo_open=True, unit="m"),
        default=0.1,
        help="distance [m] that counts as on the path (default 0.1)",
    )
    p.add_argument(
        "--k-delta",
        type=real(0, 100, lo_open=True, unit="1/m"),
        default=None,
        help="approach-angle steepness k_delta of (3.17) [1/m] (default: the law's)",
    )
    p.add_argument(
        "--tau",
        type=real(0, 1e4, unit="s"),
        default=None,
        help="start-up ramp time constant tau of (3.17) [s], 0 = no ramp (default: the law's)",
    )
    p.add_argument(
        "--approach-angle-deg",
        type=real(0, 90, lo_open=True, unit="deg"),
        default=None,
        help="largest approach angle theta_a of (3.17) [deg] (default: the law's)",
    )
    p.add_argument(
        "--initial-gains",
        nargs=4,
        type=real(0, 100, unit="1/s"),
        metavar=("KPSI", "KU", "KR", "KS"),
        default=None,
        help="initial (printed law) or nominal gains K_psi, K_u, K_r, K_s [1/s] (default: the "
        "thesis's zeros for --law thesis, the law's own otherwise; > 0 for the other laws)",
    )
    p.add_argument(
        "--fixes",
        type=parse_fixes,
        default=None,
        help="errata of the printed law to repair (--law thesis only): comma-separated "
        "equation numbers 3.22 (F3), 3.30 (F5 and F6), 3.40 (the gain law), or names F3, F5, "
        "F6, F5_F6, gain_law; 'all' or 'none' (default none)",
    )
    add_current_argument(p)
    add_integrator_arguments(p)


def _run(args) -> int:
    from ..control import path_following as pf
    from ..metrics import path_following_metrics
    from ..models import ActuatorLimits
    from ..sim import simulate

    path = path_from_args(args)
    law = LAWS[args.law]
    gains = _gains_from_args(args, law, pf.default_gains(law, u_d=args.u_d))
    fixes = () if args.fixes is None else args.fixes
    kw = {"fixes": fixes} if law == "thesis" else {}
    loop = pf.build(
        law,
        path,
        gains,
        limits=ActuatorLimits(rudder_max=args.rudder_limit),
        current=current_from_args(args, below=args.u_d),
        **kw,
    )
    x0 = pf.initial_state(loop, (args.x0, args.y0, args.psi0, args.u0, 0.0, 0.0))
    res = simulate(
        loop,
        x0,
        args.t_final,
        method=args.method,
        rtol=args.rtol,
        atol=args.rtol * 1e-2,
        sample_dt=min(args.sample_dt, args.t_final),
    )
    m = path_following_metrics(res, path, args.u_d, args.reach_tolerance, law=law)
    out = {k: (finite_or_none(v) if isinstance(v, float) else v) for k, v in m.as_dict().items()}
    out["path"] = args.path
    out["integrator"] = res.integrator
    fin = res.final
    out["final"] = {k: finite_or_none(fin[k]) for k in ("t", "x", "y", "psi", "u", "v", "r", "s")}
    out["stop_reason"] = stop_reason(res)
    out["settings"] = _settings(law, gains, fixes, args)
    emit(out, args.json)
    return 0


def _gains_from_args(args, law, gains):
    """The law's gains with the guidance and --initial-gains flags applied (UsageError naming
    the flag for one that does not apply to the law or a value the law rejects)."""
    import dataclasses

    given = [f for a, f in _GUIDANCE_FLAGS.items() if getattr(args, a) is not None]
    if args.initial_gains is not None:
        given.append("--initial-gains")
    if law not in GUIDED_LAWS and given:
        raise UsageError(
            f"argument {given[0]}: does not apply to --law {law} (it applies to "
            f"{', '.join(GUIDED_LAWS)})"
        )
    if args.fixes is not None and law != "thesis":
        raise UsageError(f"argument --fixes: applies to --law thesis only, not --law {law}")
    changes = {}
    if args.k_delta is not None:
        changes["k_delta"] = ("--k-delta", args.k_delta)
    if args.tau is not None:
        changes["tau"] = ("--tau", args.tau)
    if args.approach_angle_deg is not None:
        changes["theta_a"] = ("--approach-angle-deg", math.radians(args.approach_angle_deg))
    if args.initial_gains is not None:
        for name, value in zip(("K_psi0", "K_u0", "K_r0", "K_s0"), args.initial_gains, strict=True):
            changes[name] = ("--initial-gains", value)
    try:
        return dataclasses.replace(gains, **{k: v for k, (_, v) in changes.items()})
    except ValueError as e:
        flag = next((f for k, (f, _) in changes.items() if str(e).startswith(k)), "--initial-gains")
        raise UsageError(f"argument {flag}: for --law {law}, {e}") from None


def _settings(law, gains, fixes, args) -> dict:
    """The settings a run's numbers depend on, for its JSON."""
    from ..control.printed_law import FIX_REPAIRS, fix_bits

    out = {"law": law, "u_d_mps": gains.u_d, "rudder_limit_rad": args.rudder_limit}
    if law in GUIDED_LAWS:
        out["guidance"] = {
            "approach_angle_deg": round(math.degrees(gains.theta_a), 9),
            "approach_angle_rad": gains.theta_a,
            "k_delta_per_m": gains.k_delta,
            "tau_s": gains.tau,
        }
        out["initial_gains_per_s"] = {
            "K_psi": gains.K_psi0,
            "K_u": gains.K_u0,
            "K_r": gains.K_r0,
            "K_s": gains.K_s0,
        }
        out["gains_adapt"] = bool(getattr(gains, "adapt", False))
    if law == "thesis":
        bits = fix_bits(fixes)
        out["fixes"] = list(fixes)
        out["fixes_repair"] = {n: FIX_REPAIRS[n] for n in fixes}
        out["fixes_bits"] = bits
    return out
