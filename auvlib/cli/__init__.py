"""Command line: ``python -m auvlib <command> ...``.

Each command lives in its own module that defines ``register(subparsers)``; adding one is a new
module plus one line in :data:`COMMAND_MODULES`. Sub-subcommands (``simulate open-loop``) are
registered the same way inside their group with :func:`auvlib.cli._common.subcommand`.

Exit status and stderr (always one line):

- 0: done (a simulation that diverged or hit its step budget is a result: its JSON says so in
  ``stop_reason``);
- 2: a usage error: a bad argument or combination, or an input beyond a budget (memory, steps),
  naming the argument and its range;
- 1: a result that cannot be computed or written: a non-finite value, an overflow or a division
  by zero, an unwritable file;
- 130: interrupted (Ctrl-C).

Every simulation runs under a step budget (:func:`auvlib.sim.work_budget`, about
:data:`WORK_SECONDS` of compute per run unless ``--max-steps`` says otherwise), so no legal
input runs for hours. ``AUVLIB_DEBUG=1`` shows the traceback of an unexpected error.
"""

from __future__ import annotations

import importlib
import math
import numbers
import os
import re
import sys
import warnings

from ._common import OneLineParser, ResultError, UsageError

__all__ = ["COMMAND_MODULES", "WORK_SECONDS", "build_parser", "main"]

#: Estimated compute time [s] of the step budget of each simulated run (see
#: :func:`auvlib.sim.work_budget`).
WORK_SECONDS = 20.0

#: Modules that define ``register(subparsers)``; order is the order in ``--help``.
COMMAND_MODULES = (
    "auvlib.cli.simulate",
    "auvlib.cli.robustness",
    "auvlib.cli.size",
    "auvlib.cli.export",
)


def build_parser() -> OneLineParser:
    parser = OneLineParser(
        prog="python -m auvlib",
        description="The AUV control workbench: simulations and hardware sizing from the shell. "
        "SI units and radians throughout; --json prints one JSON object.",
    )
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=OneLineParser)
    sub.required = True
    for name in COMMAND_MODULES:
        importlib.import_module(name).register(sub)
    return parser


def main(argv=None) -> int:
    """Parse the command line, run the chosen command and return its exit status.

    Parameters
    ----------
    argv : list of str or None
        The arguments after the program name; None reads ``sys.argv[1:]``.

    Returns
    -------
    int
        The command's exit status (0 on success). Failures raise SystemExit with the status of
        the module docstring (2 usage, 1 uncomputable or unwritable result, 130 Ctrl-C) after
        one line on stderr.
    """
    prog, args = "python -m auvlib", None
    try:
        parser = build_parser()
        prog = parser.prog
        args = parser.parse_args(argv)
        return _run(args)
    except UsageError as exc:
        _fail(prog, 2, str(exc))
    except (ValueError, TypeError) as exc:  # library validation names the parameter
        _fail(prog, 2, _flags_named(str(exc), args))
    except ResultError as exc:
        text = str(exc)
        _fail(prog, 1, text if "argument" in text else _extremes(args, text))
    except BrokenPipeError:  # stdout closed early (| head): nothing more to say there
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        _fail(prog, 1, "output closed before the result was written (broken pipe)")
    except OSError as exc:
        _fail(prog, 1, _os_message(exc, args))
    except (OverflowError, ZeroDivisionError, FloatingPointError) as exc:
        _fail(prog, 1, _uncomputable(exc, args))
    except MemoryError:
        _fail(prog, 1, "out of memory: " + _extremes(args, "shorten the run or the inputs"))
    except KeyboardInterrupt as exc:
        if argv is None:  # the real command line: leave now (see _leave_at_once)
            _leave_at_once(prog, str(exc) or "interrupted (Ctrl-C)")
        _fail(prog, 130, str(exc) or "interrupted (Ctrl-C)", label="")
    except SystemError as exc:  # numba's dispatcher, hit by a Ctrl-C while returning
        if _interrupted(exc):
            _fail(prog, 130, "interrupted (Ctrl-C)", label="")
        _unexpected(prog, exc)
    except Exception as exc:  # noqa: BLE001 - the CLI promises one line, never a traceback
        _unexpected(prog, exc)


def _run(args) -> int:
    # numpy's RuntimeWarnings (overflow, invalid value) would add lines to stderr; the result is
    # checked instead (emit refuses a non-finite number, exit 1), so they say nothing more.
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        if not hasattr(args, "max_steps"):  # not a simulation: no budget to set
            return int(args.handler(args) or 0)
        from ..sim import work_budget

        if args.max_steps is None:
            budget = work_budget(seconds=WORK_SECONDS)
        else:
            budget = work_budget(steps=args.max_steps)
        with budget:
            return int(args.handler(args) or 0)


def _fail(prog: str, status: int, message: str, label: str = "error: "):
    line = " ".join(message.split())  # one line, whatever the library wrote
    sys.stderr.write(f"{prog}: {label}{line}\n")
    sys.stderr.flush()
    raise SystemExit(status)


def _leave_at_once(prog: str, message: str):
    """Ctrl-C on the command line: the line, the flushed output, and exit 130 at once.

    Why os._exit: the interpreter's ordinary shutdown joins Dask's and numba's threads and runs
    their exit hooks, which costs most of a second after a campaign; nothing is left to save
    after an interrupt (results are written only when a command completes)."""
    try:
        sys.stdout.flush()
    except (OSError, ValueError):  # closed or broken: nothing more to say there
        pass
    sys.stderr.write(f"{prog}: {' '.join(message.split())}\n")
    sys.stderr.flush()
    os._exit(130)


def _unexpected(prog: str, exc: BaseException):
    if os.environ.get("AUVLIB_DEBUG"):
        raise exc
    first = (str(exc).splitlines() or [""])[0]
    _fail(
        prog,
        1,
        f"internal error ({type(exc).__name__}: {first}); please report it with the command "
        "line (AUVLIB_DEBUG=1 shows the traceback)",
    )


def _interrupted(exc: BaseException) -> bool:
    seen = set()
    while exc is not None and id(exc) not in seen:
        if isinstance(exc, KeyboardInterrupt):
            return True
        seen.add(id(exc))
        exc = exc.__cause__ or exc.__context__
    return False


def _options(args) -> dict:
    """dest -> its flag (--t-final) for the parsed command's arguments."""
    if args is None:
        return {}
    return {dest: "--" + dest.replace("_", "-") for dest in vars(args) if dest != "handler"}


def _flags_named(message: str, args) -> str:
    """The library's message, with the parameters it names at its start given as the command's
    flags: "t_final / sample_dt = ..." -> "argument --t-final/--sample-dt: ... --t-final ..."."""
    if args is None:
        return message
    flags = _options(args)
    head = re.match(r"^([a-z][a-z0-9_]*(?:\s*(?:/|,|and)\s*[a-z][a-z0-9_]*)*)\b", message)
    named = []
    if head:
        named = [w for w in re.findall(r"[a-z][a-z0-9_]*", head.group(1)) if w in flags]
    if not named:
        return message
    for dest in named:
        if "_" in dest:  # safe to replace in the text too (no English word has one)
            message = re.sub(rf"\b{dest}\b", flags[dest], message)
    return f"argument {'/'.join(flags[d] for d in named)}: {message}"


def _os_message(exc: OSError, args) -> str:
    what = exc.strerror or str(exc)
    name = exc.filename
    for dest, flag in _options(args).items():
        value = getattr(args, dest)
        if name is not None and isinstance(value, (str, os.PathLike)) and str(value) == str(name):
            return f"argument {flag}: cannot use {str(name)!r}: {what}"
    return f"cannot use {str(name)!r}: {what}" if name is not None else f"system error: {what}"


def _extremes(args, advice: str) -> str:
    """The arguments with extreme values (the likely cause of an overflow), named."""
    picks = []
    for dest, flag in _options(args).items():
        value = getattr(args, dest)
        values = value if isinstance(value, (list, tuple)) else [value]
        for v in values:
            if isinstance(v, numbers.Real) and not isinstance(v, bool):
                a = abs(float(v))
                if a != 0.0 and (a < 1e-30 or a > 1e30) or not math.isfinite(a):
                    picks.append(f"{flag} {v:g}")
                    break
    if picks:
        return f"{advice} (extreme values: {', '.join(picks)})"
    return advice


def _uncomputable(exc: BaseException, args) -> str:
    kind = {
        OverflowError: "a number overflowed",
        ZeroDivisionError: "a division by zero",
        FloatingPointError: "a floating-point error",
    }.get(type(exc), "an arithmetic error")
    return "the result cannot be computed: " + _extremes(
        args, f"{kind} ({str(exc).splitlines()[0] if str(exc) else type(exc).__name__})"
    )


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
