"""Shared helpers of ``python -m auvlib size``: design-file merging, error mapping, output."""

from __future__ import annotations

import sys

from ._common import UsageError, emit, finite_or_none

HULL_KEYS = ("a", "b", "c", "n", "theta_deg", "d", "a_offset", "c_offset")


class ComputeError(Exception):
    """Valid inputs whose result cannot be computed; one line on stderr, exit status 1."""


# ---- helpers ------------------------------------------------------------------------------------
def design_of(args):
    """The parsed design file of ``--design`` (or None)."""
    path = getattr(args, "design", None)
    if path is None:
        return None
    from auvlib.hardware.design import DesignError, load_design

    try:
        return load_design(path)
    except DesignError as exc:
        raise UsageError(f"--design: {exc}") from None


def section_of(design, name: str) -> dict:
    if design is None:
        return {}
    sec = design.section(name)
    return dict(sec) if isinstance(sec, dict) else {}


def flag_name(key: str) -> str:
    return "--" + key.replace("_", "-")


def merged(args, design, section: str, keys, flags: dict | None = None) -> dict:
    """Section values from the file, overridden by the flags given on the command line."""
    out = section_of(design, section)
    flags = flags or {}
    for k in keys:
        v = getattr(args, flags.get(k, k), None)
        if v is not None:
            out[k] = v
    return out


def call_library(call, flagmap: dict | None = None, where: str = ""):
    """Run a library call; its ValueError/TypeError becomes one usage line naming the flag."""
    try:
        return call()
    except (ValueError, TypeError) as exc:
        msg = str(exc).splitlines()[0]
        for param, flag in (flagmap or {}).items():
            if msg.startswith(param + " ") or msg.startswith(param + ":"):
                raise UsageError(f"{flag}: {msg}") from None
        raise UsageError(f"{where}{msg}") from None


def compute(call, where: str = ""):
    """Run a computation whose ValueError means 'cannot be computed' (exit status 1)."""
    try:
        return call()
    except ValueError as exc:
        raise ComputeError(f"{where}{str(exc).splitlines()[0]}") from None


def handler(fn):
    """Wrap a command: a ComputeError prints one line and returns exit status 1."""

    def run(args) -> int:
        try:
            return fn(args)
        except ComputeError as exc:
            sys.stderr.write(f"python -m auvlib: error: {exc}\n")
            return 1

    return run


def _json_safe(obj):
    if isinstance(obj, dict):
        return {k: _json_safe(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_json_safe(v) for v in obj]
    if isinstance(obj, (bool, str)) or obj is None:
        return obj
    if isinstance(obj, int) and abs(obj) < 2**53:
        return obj
    if isinstance(obj, (int, float)) or hasattr(obj, "__float__"):
        f = finite_or_none(obj)
        if f is None:
            raise ComputeError("a result is not finite (NaN or infinite); check the inputs")
        return f
    return str(obj)


def emit_result(obj, args) -> int:
    emit(_json_safe(obj), args.json)
    return 0


def add_common_flags(p, design=True) -> None:
    if design:
        p.add_argument(
            "--design",
            default=None,
            metavar="FILE",
            help="design file (YAML or JSON; schema in auvlib.hardware.design); flags override it",
        )
    p.add_argument("--json", action="store_true", help="print one JSON object (SI units)")
