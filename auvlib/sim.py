"""One simulation engine for every chapter.

A closed loop (:class:`ClosedLoop`) is a compiled right-hand side ``rhs(t, x, p, dx)`` over an
augmented state (the six plant states of :mod:`auvlib.models` first, then any controller states
such as the Serret-Frenet arc length or adaptive gains), a parameter vector ``p``, a physical
bound for every state, and optionally a compiled ``signals(t, x, p, out)`` that recomputes named
signals (thrust, rudder, errors, ...) from a state, so the law has one source of truth.

:func:`simulate` integrates it with

- ``"dopri5"`` (default): a compiled Dormand-Prince 5(4) with error control and cubic Hermite
  output. Written by hand (rather than calling ``scipy.integrate.solve_ivp``) because the loop then
  runs without the interpreter: ``benchmarks/bench_sim.py`` measures the gain;
- ``"rk4"``: compiled classical fixed-step Runge-Kutta (step ``dt``);
- ``"solve_ivp"``: ``scipy.integrate.solve_ivp`` (any of its methods), the reference.

Batches: pass ``x0`` of shape (N, nx) and/or ``params`` of shape (N, n_p); the compiled
integrators loop over runs inside machine code (no Python loop over N). Each run stops on its own
at the first non-finite state or state beyond its bound, and the result names the time, the signal
and its value (:class:`SimulationDiverged`). Nothing here is random.
"""

from __future__ import annotations

import contextlib
import contextvars
import dataclasses
import math
import time
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .integrators import (
    PARALLEL_MIN_RUNS,
    STATUS_BOUND,
    STATUS_INTERRUPTED,
    STATUS_MAX_STEPS,
    STATUS_NONFINITE,
    STATUS_OK,
    STATUS_STEP_UNDERFLOW,
    kernels_for,
)

__all__ = [
    "STATUS_OK",
    "STATUS_NONFINITE",
    "STATUS_BOUND",
    "STATUS_STEP_UNDERFLOW",
    "STATUS_MAX_STEPS",
    "STATUS_INTERRUPTED",
    "STOP_REASONS",
    "METHODS",
    "MAX_OUTPUT_SAMPLES",
    "MAX_OUTPUT_BYTES",
    "CHUNK_SECONDS",
    "SimulationStopped",
    "SimulationDiverged",
    "SimulationInterrupted",
    "ClosedLoop",
    "SimResult",
    "check_output_budget",
    "MAX_STEPS",
    "work_budget",
    "step_cost",
    "simulate",
]

_REASONS = {
    STATUS_NONFINITE: "became non-finite",
    STATUS_BOUND: "exceeded its bound",
    STATUS_STEP_UNDERFLOW: "made the step size underflow (the solution is blowing up, or the law "
    "is discontinuous there)",
    STATUS_MAX_STEPS: "needed more steps than max_steps (the solution is stiff, chattering on a "
    "discontinuity or blowing up)",
    STATUS_INTERRUPTED: "was interrupted (Ctrl-C)",
}
#: The ``stop_reason`` of each status: why a run ended.
STOP_REASONS = {
    STATUS_OK: "completed",
    STATUS_NONFINITE: "diverged",
    STATUS_BOUND: "diverged",
    STATUS_STEP_UNDERFLOW: "step_underflow",
    STATUS_MAX_STEPS: "step_budget",
    STATUS_INTERRUPTED: "interrupted",
}
METHODS = ("dopri5", "rk4", "solve_ivp")
#: The most output samples (runs x sample times) one :func:`simulate` call may hold.
MAX_OUTPUT_SAMPLES = 10_000_000
#: The most memory [bytes] the states and signals of one :func:`simulate` call may take (1 GB).
MAX_OUTPUT_BYTES = 1_000_000_000
#: Wall time [s] an integrator call aims at between two checks for Ctrl-C.
CHUNK_SECONDS = 0.1
# state-steps (steps x states x runs) of the first call; later calls scale to CHUNK_SECONDS
_CHUNK_WORK = 20_000
#: Default step budget per run (``max_steps``) outside a :func:`work_budget` block.
MAX_STEPS = 10_000_000
_BUDGET = contextvars.ContextVar("auvlib_sim_budget", default=None)


@contextlib.contextmanager
def work_budget(seconds: float | None = None, steps: int | None = None):
    """Within the block, :func:`simulate` calls that do not pass ``max_steps`` get a step
    budget per run: ``steps`` if given, else the steps that :func:`step_cost` estimates to
    take ``seconds`` of compute. The command line runs every command in one, so that no legal
    input can run for hours; the estimate is a deterministic cost model (the same input always
    gets the same budget, and the same result), not a clock.

    Parameters
    ----------
    seconds : float or None
        Compute time [s] to budget per run, > 0.
    steps : int or None
        A fixed step budget per run, >= 1 (overrides ``seconds``).
    """
    from . import validate

    if steps is not None:
        value = ("steps", validate.integer("steps", steps, 1))
    elif seconds is not None:
        value = ("seconds", validate.positive("seconds", seconds, "s"))
    else:
        value = None
    token = _BUDGET.set(value)
    try:
        yield
    finally:
        _BUDGET.reset(token)


def step_cost(nx: int, method: str = "dopri5", n_runs: int = 1) -> float:
    """Estimated compute time [s] of one step of one run (``"dopri5"``, ``"rk4"``) or of one
    right-hand-side evaluation of a coupled batch (``"solve_ivp"``).

    A model fitted to the measured costs of this project's loops (open loop, path following,
    formations of 2 to 32 followers; ``benchmarks/``) on a shared 2-core machine, rounded up:
    the right-hand sides cost about nx^2 (the formation's pairwise terms), plus a fixed cost
    per step (compiled) or per Python call of scipy (solve_ivp).

    Parameters
    ----------
    nx : int
        States per run.
    method : str
        One of :data:`METHODS`.
    n_runs : int
        Runs integrated together (solve_ivp couples them into one system).
    """
    if method == "solve_ivp":
        return 3e-5 + n_runs * 4e-9 * nx * nx
    return 1e-6 + 2.5e-8 * nx * nx


def _budgeted_steps(max_steps, nx: int, method: str, n_runs: int) -> int:
    if max_steps is not None:
        return max_steps
    budget = _BUDGET.get()
    if budget is None:
        return MAX_STEPS
    kind, value = budget
    if kind == "steps":
        return value
    return int(max(1, min(MAX_STEPS, value / step_cost(nx, method, n_runs))))


class SimulationStopped(RuntimeError):
    """A run stopped before its final time: it diverged (:class:`SimulationDiverged`), ran out
    of its step budget, made the step size underflow, or was interrupted.

    Attributes
    ----------
    t : time of the event [s]
    signal : name of the offending state (for the step budget and an underflow: the state
        nearest its bound, since none is beyond it yet)
    value : its value (may be inf/nan)
    bound : its bound
    run : index of the run in a batch (0 for a single run)
    reason : text
    stop_reason : ``"diverged"``, ``"step_budget"``, ``"step_underflow"`` or ``"interrupted"``
    result : the partial :class:`SimResult` (up to the event), when raised by :func:`simulate`
    """

    def __init__(
        self, t, signal, value, bound, run=0, reason="exceeded its bound", stop_reason="diverged"
    ):
        self.t, self.signal, self.value, self.bound = float(t), signal, float(value), float(bound)
        self.run, self.reason, self.result = int(run), reason, None
        self.stop_reason = stop_reason
        where = f" (run {run})" if run else ""
        verb = "diverged" if stop_reason == "diverged" else "stopped"
        super().__init__(
            f"simulation {verb} at t = {self.t:.4g} s: {signal} = {self.value:.4g} "
            f"{reason} (|{signal}| <= {self.bound:g}){where}"
        )

    def as_dict(self) -> dict:
        """The stop as JSON-ready values: reason, t_s, signal, value, bound (None for
        non-finite numbers), run."""

        def num(v):
            return v if math.isfinite(v) else None

        return {
            "reason": self.stop_reason,
            "t_s": num(self.t),
            "signal": self.signal,
            "value": num(self.value),
            "bound": num(self.bound),
            "run": self.run,
        }


class SimulationDiverged(SimulationStopped):
    """A run left the physically meaningful region: a state became non-finite or exceeded its
    bound (see :class:`SimulationStopped` for the attributes)."""

    def __init__(self, t, signal, value, bound, run=0, reason="exceeded its bound"):
        super().__init__(t, signal, value, bound, run, reason, "diverged")


class SimulationInterrupted(KeyboardInterrupt):
    """Ctrl-C during :func:`simulate`: a KeyboardInterrupt carrying the partial result.

    Attributes
    ----------
    result : the :class:`SimResult` up to the interrupt (its runs' stop reason
        ``"interrupted"``), or None if the interrupt came before the integration started
    """

    def __init__(self, result=None):
        self.result = result
        at = ""
        if result is not None and result.t.size:
            at = f" at t = {float(np.max(result.t[result.n_valid - 1])):.4g} s"
        super().__init__(f"simulation interrupted{at} (Ctrl-C)")


@dataclass(frozen=True)
class ClosedLoop:
    """A plant with its controller, ready for :func:`simulate`.

    Parameters
    ----------
    name : label, e.g. ``"open loop"`` or ``"corrected path following"``
    state_names : names of the augmented state, the six plant states first
    rhs : compiled ``rhs(t, x, p, dx)`` writing dx/dt into ``dx``
    params : parameter vector (n_p,), or (N, n_p) for a batch of parameter sets
    bounds : (nx,) physical bound per state: a run diverges when abs(x_j) > bounds[j]
    signal_names : names of the signals ``signals`` writes
    signals : compiled ``signals(t, x, p, out)`` or None
    spec : what built the loop (the builder's dataclass: law, gains, path, vehicle parameters,
        ...), so nothing needs to read it back out of ``params``
    layout : the :class:`auvlib.layout.Layout` of ``params`` (None for a hand-made loop)
    """

    name: str
    state_names: tuple
    rhs: Any
    params: np.ndarray
    bounds: np.ndarray
    signal_names: tuple = ()
    signals: Any = None
    spec: Any = None
    layout: Any = None

    def __post_init__(self):
        object.__setattr__(self, "params", np.ascontiguousarray(self.params, dtype=float))
        object.__setattr__(self, "bounds", np.asarray(self.bounds, dtype=float))
        if self.bounds.shape != (len(self.state_names),):
            raise ValueError(
                f"bounds must have one entry per state ({len(self.state_names)}), "
                f"got shape {self.bounds.shape}"
            )
        if np.any(~(self.bounds > 0)):
            raise ValueError("bounds must be > 0 (use np.inf for an unbounded state)")
        if self.params.ndim not in (1, 2):
            raise ValueError(f"params must be 1-D or 2-D, got shape {self.params.shape}")
        if (self.signals is None) != (len(self.signal_names) == 0):
            raise ValueError("signals and signal_names go together")

    @property
    def nx(self) -> int:
        return len(self.state_names)

    def with_params(self, params) -> ClosedLoop:
        """The same loop with another parameter vector or batch of them.

        Parameters
        ----------
        params : array_like
            A parameter vector (n_p,) of the same layout as :attr:`params`, or a batch
            (N, n_p) of them (one run per row).
        """
        return dataclasses.replace(self, params=params)


@dataclass
class SimResult:
    """Named time series of a simulation.

    ``res["x"]`` is a state or signal: shape (nt,) for a single run, (N, nt) for a batch. After a
    divergence the samples of that run are NaN (batch) or cut off (single run, so a plot never
    shows NaN); ``n_valid[i]`` counts the valid samples of run i.

    Attributes
    ----------
    t : (nt,) sample times [s]
    states : (N, nt, nx) or (nt, nx)
    signals : dict name -> array like a state (computed from the states on first access)
    state_names, signal_names : the names
    integrator : ``"dopri5"``, ``"rk4"`` or ``"solve_ivp:<method>"``
    options : the integrator's settings (rtol, atol, dt, ...)
    divergences : one :class:`SimulationDiverged` per run that diverged (left its bounds or
        became non-finite)
    n_valid : (N,) valid samples per run
    batch : whether the inputs were a batch
    name : the closed loop's label (:attr:`ClosedLoop.name`)
    n_steps : (N,) integration steps per run: attempted steps (dopri5, rejected ones included),
        fixed steps taken (rk4), or right-hand-side evaluations (solve_ivp); None if unknown
    status : (N,) the integrator's ``STATUS_*`` code of each run (``STATUS_OK``: completed);
        None if unknown
    stops : one :class:`SimulationStopped` per run that ended before t_final, for any reason
        (its divergences included); :attr:`stop_reason` says which
    _signals : the signals dict once computed, or None until :attr:`signals` is first read
    _signal_source : callable returning the signals dict (called once, then dropped), or None
    """

    t: np.ndarray
    states: np.ndarray
    _signals: dict | None
    state_names: tuple
    signal_names: tuple
    integrator: str
    options: dict
    divergences: list
    n_valid: np.ndarray
    batch: bool
    name: str = ""
    n_steps: np.ndarray = field(default=None)
    status: np.ndarray = field(default=None)
    stops: list = field(default_factory=list)
    _signal_source: Any = field(default=None, repr=False)

    @property
    def signals(self) -> dict:
        # Lazy: a run whose caller only needs states does not pay for the signals.
        if self._signals is None:
            self._signals = self._signal_source() if self._signal_source else {}
            self._signal_source = None
        return self._signals

    def __getitem__(self, key: str) -> np.ndarray:
        if key in self.state_names:
            return self.states[..., self.state_names.index(key)]
        if key in self.signal_names:
            return self.signals[key]
        if key == "t":
            return self.t
        raise KeyError(
            f"{key!r} is neither a state {self.state_names} nor a signal {self.signal_names}"
        )

    def __contains__(self, key) -> bool:
        return key == "t" or key in self.state_names or key in self.signal_names

    @property
    def diverged(self) -> bool:
        """True if any run diverged."""
        return bool(self.divergences)

    @property
    def diverged_runs(self) -> np.ndarray:
        """(N,) bool: which runs diverged."""
        out = np.zeros(len(self.n_valid), dtype=bool)
        for d in self.divergences:
            out[d.run] = True
        return out

    @property
    def completed(self) -> bool:
        """True if every run reached t_final."""
        return not self._events()

    def _events(self) -> list:
        # every early stop; a result built by hand may list its divergences only
        return self.stops if self.stops else list(self.divergences)

    @property
    def stopped_runs(self) -> np.ndarray:
        """(N,) bool: runs that ended early without diverging (step budget, step-size
        underflow, interrupt)."""
        out = np.zeros(len(self.n_valid), dtype=bool)
        for d in self._events():
            out[d.run] = d.stop_reason != "diverged"
        return out

    def stop_reasons(self) -> list:
        """Why each run ended: ``"completed"``, ``"diverged"``, ``"step_budget"``,
        ``"step_underflow"`` or ``"interrupted"`` (a list of N strings)."""
        out = ["completed"] * len(self.n_valid)
        for d in self._events():
            out[d.run] = d.stop_reason
        return out

    @property
    def first_stop(self):
        """The earliest :class:`SimulationStopped` of any run, or None if all completed."""
        events = self._events()
        return min(events, key=lambda e: (e.t, e.run)) if events else None

    @property
    def stop_reason(self) -> str:
        """Why the run ended (for a batch: the earliest early stop, or ``"completed"``)."""
        first = self.first_stop
        return "completed" if first is None else first.stop_reason

    def stop_summary(self) -> dict:
        """The stop as JSON-ready values: ``{"reason": ..., "t_s": ...}``, plus the signal,
        its value and bound [SI] for an early stop (None for a non-finite number), and the
        run for a batch."""
        first = self.first_stop
        if first is None:
            t_end = float(self.t[-1])
            out = {"reason": "completed", "t_s": t_end if math.isfinite(t_end) else None}
        else:
            out = first.as_dict()
            if not self.batch:
                del out["run"]
        return out

    @property
    def final(self) -> dict:
        """Last valid sample of every state and signal (floats, or (N,) arrays for a batch)."""
        idx = self.n_valid - 1
        out = {"t": self.t[idx] if self.batch else float(self.t[-1])}
        for k in (*self.state_names, *self.signal_names):
            a = self[k]
            out[k] = a[np.arange(a.shape[0]), idx] if self.batch else float(a[-1])
        return out

    def run(self, i: int) -> SimResult:
        """Run i of a batch as a single-run result (cut at its divergence).

        Parameters
        ----------
        i : int
            Index of the run, 0 <= i < N (only 0 for a single-run result, which is returned
            itself).
        """
        if not self.batch:
            if i != 0:
                raise IndexError(f"run index must be 0 for a single run, got {i}")
            return self
        n = int(self.n_valid[i])
        return SimResult(
            t=self.t[:n],
            states=self.states[i, :n],
            _signals={k: v[i, :n] for k, v in self.signals.items()},
            state_names=self.state_names,
            signal_names=self.signal_names,
            integrator=self.integrator,
            options=self.options,
            divergences=[_rerun(d) for d in self.divergences if d.run == i],
            n_valid=np.array([n]),
            batch=False,
            name=self.name,
            n_steps=None if self.n_steps is None else self.n_steps[i : i + 1],
            status=None if self.status is None else self.status[i : i + 1],
            stops=[_rerun(d) for d in self.stops if d.run == i],
        )


def _rerun(event):
    """A copy of a stop event of a batch, as run 0 of a single-run result."""
    if isinstance(event, SimulationDiverged):
        return SimulationDiverged(event.t, event.signal, event.value, event.bound, 0, event.reason)
    return SimulationStopped(
        event.t, event.signal, event.value, event.bound, 0, event.reason, event.stop_reason
    )


# --------------------------------------------------------------------------- Python API


def _n_samples(t_final: float, sample_dt: float) -> float:
    """Number of output sample times of [0, t_final] every sample_dt (a float: may be huge)."""
    return math.ceil(t_final / sample_dt - 1e-9) + 1.0


def _time_grid(t_final: float, sample_dt: float) -> np.ndarray:
    n = int(math.ceil(t_final / sample_dt - 1e-9))
    t = np.arange(n + 1) * sample_dt
    t[-1] = t_final
    return t


def _size_text(n_bytes: float) -> str:
    for unit, scale in (("TB", 1e12), ("GB", 1e9), ("MB", 1e6)):
        if n_bytes >= scale:
            return f"{n_bytes / scale:.3g} {unit}"
    return f"{n_bytes / 1e3:.3g} kB"


def check_output_budget(n_runs: int, t_final: float, sample_dt: float, n_columns: int) -> None:
    """Refuse, before allocating, an output larger than :data:`MAX_OUTPUT_SAMPLES` samples or
    :data:`MAX_OUTPUT_BYTES` bytes.

    Parameters
    ----------
    n_runs : int
        Runs of the batch (1 for a single run).
    t_final, sample_dt : float
        Final time and output sampling interval [s].
    n_columns : int
        Numbers stored per sample and run (states plus signals), 8 bytes each.

    Raises
    ------
    ValueError
        Naming t_final and sample_dt, the estimated size and the limits.
    """
    samples = n_runs * _n_samples(t_final, sample_dt)
    n_bytes = samples * n_columns * 8.0
    if samples > MAX_OUTPUT_SAMPLES or n_bytes > MAX_OUTPUT_BYTES:
        runs = f" x {n_runs} runs" if n_runs > 1 else ""
        raise ValueError(
            f"t_final / sample_dt = {t_final:g} s / {sample_dt:g} s asks for {samples:.3g} output "
            f"samples{runs} ({_size_text(n_bytes)}); the limit is {MAX_OUTPUT_SAMPLES:.0e} samples "
            f"and {_size_text(MAX_OUTPUT_BYTES)}: shorten t_final or raise sample_dt"
        )


def simulate(
    loop: ClosedLoop,
    x0,
    t_final: float,
    *,
    method: str = "dopri5",
    sample_dt: float = 0.1,
    rtol: float = 1e-7,
    atol: float = 1e-9,
    dt: float | None = None,
    max_step: float | None = None,
    max_steps: int | None = None,
    ivp_method: str = "RK45",
    on_divergence: str = "return",
    parallel: bool | None = None,
) -> SimResult:
    """Integrate a closed loop from ``x0`` over [0, t_final].

    The output's size is checked before anything is allocated (:func:`check_output_budget`),
    and the compiled integrators run in chunks of about :data:`CHUNK_SECONDS` with a check for
    Ctrl-C between them: an interrupt raises :class:`SimulationInterrupted` (a
    KeyboardInterrupt) carrying the partial result.

    Parameters
    ----------
    loop : the :class:`ClosedLoop`
    x0 : initial state (nx,) or a batch (N, nx)
    t_final : final time [s], > 0
    method : ``"dopri5"`` (compiled adaptive, default), ``"rk4"`` (compiled fixed step ``dt``),
        or ``"solve_ivp"`` (scipy, with ``ivp_method``; a batch is integrated as one coupled
        system with shared steps, and stops at the first divergence)
    sample_dt : output sampling interval [s], in (0, t_final]
    rtol, atol : error tolerances of the adaptive methods
    dt : step of ``"rk4"`` [s], in (0, sample_dt]; default min(0.01 s, sample_dt)
    max_step : largest adaptive step [s] (default: unlimited; outputs between steps come from
        the integrator's dense output: Shampine's continuous extension for ``"dopri5"``)
    max_steps : int or None
        Step budget per run, >= 1: attempted steps of ``"dopri5"``, steps of ``"rk4"``,
        right-hand-side evaluations of ``"solve_ivp"``. A run that needs more stops with
        ``stop_reason`` ``"step_budget"`` (it is not called a divergence); ``"rk4"`` refuses up
        front a t_final / dt beyond it. None (default): :data:`MAX_STEPS`, or the budget of an
        enclosing :func:`work_budget` block.
    ivp_method : str
        The ``scipy.integrate.solve_ivp`` method used by ``method="solve_ivp"`` (default
        ``"RK45"``; e.g. ``"Radau"`` or ``"LSODA"`` for stiff loops).
    on_divergence : ``"return"`` (the result lists the divergences and other early stops) or
        ``"raise"`` (raise the earliest early stop, with the partial result attached as
        ``.result``: :class:`SimulationDiverged` for a divergence, :class:`SimulationStopped`
        for the step budget or a step-size underflow)
    parallel : bool or None
        Spread a batch's runs over the cores (numba threads): None (default) for batches of at
        least :data:`PARALLEL_MIN_RUNS` runs, False never (e.g. inside a Dask worker that owns
        one core), True always.

    Returns
    -------
    SimResult
    """
    from . import validate

    if not isinstance(loop, ClosedLoop):
        raise TypeError(f"loop must be a ClosedLoop, got {type(loop).__name__}")
    if parallel is not None and not isinstance(parallel, bool):
        raise TypeError(f"parallel must be True, False or None, got {parallel!r}")
    validate.choice("method", method, METHODS)
    validate.choice("on_divergence", on_divergence, ("return", "raise"))
    t_final = validate.real("t_final", t_final, 0.0, lo_open=True, unit="s")
    sample_dt = validate.real("sample_dt", sample_dt, 0.0, t_final, lo_open=True, unit="s")
    rtol = validate.real("rtol", rtol, 0.0, 1.0, lo_open=True, hi_open=True)
    atol = validate.real("atol", atol, 0.0, 1.0, lo_open=True, hi_open=True)
    if max_steps is not None:
        max_steps = validate.integer("max_steps", max_steps, 1)
    x0 = validate.array("x0", x0)
    n_runs = max(1 if x0.ndim < 2 else x0.shape[0], 1 if loop.params.ndim < 2 else len(loop.params))
    max_steps = _budgeted_steps(max_steps, loop.nx, method, n_runs)
    if method == "rk4":
        dt = min(0.01, sample_dt) if dt is None else validate.real("dt", dt, unit="s")
        if not 0 < dt <= sample_dt:
            raise ValueError(f"dt must be in (0, sample_dt] s for rk4, got {dt!r}")
        n_rk4 = math.ceil(t_final / dt - 1e-9)
        if n_rk4 > max_steps:
            raise ValueError(
                f"t_final / dt = {t_final:g} s / {dt:g} s asks for {n_rk4:.3g} rk4 steps, more "
                f"than the step budget max_steps = {max_steps}: shorten t_final, or raise the "
                "step dt (default min(0.01 s, sample_dt)) or max_steps"
            )
    max_step = (
        math.inf if max_step is None else validate.real("max_step", max_step, 0.0, lo_open=True)
    )
    batch = x0.ndim == 2 or loop.params.ndim == 2
    X0 = np.atleast_2d(x0)
    if X0.ndim != 2 or X0.shape[1] != loop.nx:
        raise ValueError(f"x0 must have {loop.nx} states {loop.state_names}, got shape {x0.shape}")
    P = np.atleast_2d(loop.params)
    N = max(X0.shape[0], P.shape[0])
    for name, arr in (("x0", X0), ("params", P)):
        if arr.shape[0] not in (1, N):
            raise ValueError(f"{name} has {arr.shape[0]} runs, expected 1 or {N}")
    check_output_budget(N, t_final, sample_dt, loop.nx + len(loop.signal_names))
    X = np.array(np.broadcast_to(X0, (N, loop.nx)), dtype=float)  # the integrators' own copy
    t_out = _time_grid(t_final, sample_dt)
    kern = kernels_for(loop.rhs, loop.signals)
    run = _Run(N, len(t_out), loop.nx)
    out = None
    try:
        if method == "dopri5":
            options = {"rtol": rtol, "atol": atol, "max_step": max_step}
            use_threads = N >= PARALLEL_MIN_RUNS if parallel is None else parallel
            dopri5 = kern.dopri5_parallel if use_threads else kern.dopri5
            out = np.empty((N, len(t_out), loop.nx))
            X_now, W = X, np.zeros((N, 8, loop.nx))
            fixed = (P, t_out, loop.bounds, rtol, atol, min(0.01, max_step), max_step, max_steps)
            arrays = (out, X_now, W, run.T, run.H, run.phase, *run.reports())
            run.chunks(lambda c: dopri5(*fixed, c, *arrays))
            integrator = "dopri5"
        elif method == "rk4":
            options = {"dt": dt}
            out = np.full((N, len(t_out), loop.nx), np.nan)
            W = np.zeros((N, 7, loop.nx))
            fixed = (P, t_out, loop.bounds, dt, max_steps)
            arrays = (out, X, W, run.T, run.phase, *run.reports())
            run.chunks(lambda c: kern.rk4(*fixed, c, *arrays))
            integrator = "rk4"
        else:
            options = {"rtol": rtol, "atol": atol, "max_step": max_step, "method": ivp_method}
            out, status, which, where, n_valid, n_steps = _solve_ivp_batch(
                loop, kern, X, P, t_out, rtol, atol, max_step, ivp_method, max_steps
            )
            run.status[:], run.which[:], run.where[:] = status, which, where
            run.n_valid[:], run.n_steps[:] = n_valid, n_steps
            integrator = f"solve_ivp:{ivp_method}"
    except KeyboardInterrupt:
        if out is None:  # solve_ivp, or before the output existed
            raise SimulationInterrupted(None) from None
        run.interrupt(out, X0, t_out[0])
        res = _result(loop, kern, run, out, t_out, P, batch, parallel, method, {}, N)
        raise SimulationInterrupted(res) from None

    res = _result(loop, kern, run, out, t_out, P, batch, parallel, integrator, options, N)
    if res.stops and on_divergence == "raise":
        first = res.first_stop
        first.result = res
        raise first
    return res


class _Run:
    """The per-run state of the chunked integrators, and the loop that calls them."""

    def __init__(self, N: int, nout: int, nx: int):
        self.N, self.nout, self.nx = N, nout, nx
        self.T = np.zeros(N)
        self.H = np.zeros(N)
        self.phase = np.zeros(N, dtype=np.int64)
        self.status = np.zeros(N, dtype=np.int64)
        self.which = np.full(N, -1, dtype=np.int64)
        self.where = np.zeros((N, 2))  # time, value
        self.n_valid = np.zeros(N, dtype=np.int64)
        self.n_steps = np.zeros(N, dtype=np.int64)

    def reports(self) -> tuple:
        return self.status, self.which, self.where, self.n_valid, self.n_steps

    def chunks(self, call) -> None:
        """call(chunk) until every run has finished (chunk: steps per run and call)."""
        _in_chunks(call, max(1, _CHUNK_WORK // (self.N * self.nx)), lambda: self.phase.min() == 2)

    def interrupt(self, out: np.ndarray, X0: np.ndarray, t0: float) -> None:
        """Mark the unfinished runs interrupted, their unfilled samples NaN."""
        for i in np.flatnonzero(self.phase != 2):
            if self.phase[i] == 0:  # not started: its initial state is all there is
                self.n_valid[i] = 1
                out[i, 0] = X0[i]
                self.T[i] = t0
            out[i, self.n_valid[i] :] = np.nan
            self.status[i] = STATUS_INTERRUPTED
            self.where[i, 0] = self.T[i]
        self.phase[:] = 2


def _in_chunks(call, first: int, done) -> None:
    """call(size) until done(), sizing each call to take about CHUNK_SECONDS of wall time.

    Why chunks: compiled code does not see Ctrl-C; Python raises KeyboardInterrupt between two
    calls, so a chunk's duration bounds the delay. The size grows at most 4x per call (the
    first call may include compiling) and never below 1.
    """
    size = first
    while True:
        t0 = time.perf_counter()
        call(size)
        if done():
            return
        spent = time.perf_counter() - t0
        size = int(max(1, min(4 * size, size * CHUNK_SECONDS / max(spent, 1e-6), 2**40)))


def _result(loop, kern, run, out, t_out, P, batch, parallel, integrator, options, N) -> SimResult:
    stops, divergences = [], []
    for i in np.flatnonzero(run.status):
        code = int(run.status[i])
        j = int(run.which[i])
        if j < 0:  # an interrupt names no state: the one nearest its bound, from the last sample
            k = max(0, int(run.n_valid[i]) - 1)
            q = np.abs(out[i, k]) / loop.bounds
            j = int(np.nanargmax(q)) if np.isfinite(q).any() else 0
            run.where[i, 1] = out[i, k, j]
        args = (run.where[i, 0], loop.state_names[j], run.where[i, 1], loop.bounds[j], int(i))
        if STOP_REASONS[code] == "diverged":
            event = SimulationDiverged(*args, reason=_REASONS[code])
            divergences.append(event)
        else:
            event = SimulationStopped(*args, reason=_REASONS[code], stop_reason=STOP_REASONS[code])
        stops.append(event)
    n_valid = run.n_valid

    def signal_source():
        if loop.signals is None:
            return {}
        threads = N >= PARALLEL_MIN_RUNS if parallel is None else parallel
        many = kern.signals_many_parallel if threads else kern.signals_many
        S = np.full((N, len(t_out), len(loop.signal_names)), np.nan)
        # in blocks of samples, so Ctrl-C is answered here too
        end = int(n_valid.max(initial=0))
        k = [0]

        def block(size):
            many(t_out, out, P, n_valid, S, k[0], k[0] + size)
            k[0] += size

        _in_chunks(block, max(1, _CHUNK_WORK // N), lambda: k[0] >= end)
        if not batch:
            S = S[0, : int(n_valid[0])]
        return {name: S[..., k] for k, name in enumerate(loop.signal_names)}

    res = SimResult(
        t=t_out,
        states=out,
        _signals=None,
        _signal_source=signal_source,
        state_names=tuple(loop.state_names),
        signal_names=tuple(loop.signal_names),
        integrator=integrator,
        options=options,
        divergences=divergences,
        n_valid=n_valid,
        batch=batch,
        name=loop.name,
        n_steps=run.n_steps,
        status=run.status,
        stops=stops,
    )
    if not batch:
        res = _single(res)
    return res


def _single(res: SimResult) -> SimResult:
    """Strip the batch axis of a one-run result and cut it at its divergence."""
    n = int(res.n_valid[0])
    res.t = res.t[:n]
    res.states = res.states[0, :n]
    return res


def _solve_ivp_batch(loop, kern, X0, P, t_out, rtol, atol, max_step, ivp_method, max_evals):
    from scipy.integrate import solve_ivp

    N, nx = X0.shape
    bounds = np.tile(loop.bounds, N)
    calls = [0]

    def f(t, y):
        calls[0] += 1
        X = y.reshape(N, nx)
        dX = np.empty_like(X)
        kern.rhs_many(t, X, P, dX)
        return dX.ravel()

    hit = [None]

    def leave(t, y):  # > 0 inside the bounds, crosses 0 on the way out; -1 when non-finite
        # the step budget: a terminal event at the end of the step that used it up (negative
        # from that time on, so the event's root finder lands there)
        if hit[0] is None and calls[0] >= max_evals:
            hit[0] = t
        if hit[0] is not None and t >= hit[0]:
            return -1.0
        if not np.all(np.isfinite(y)):
            return -1.0
        return float(np.min(bounds - np.abs(y)))

    leave.terminal = True
    sol = solve_ivp(
        f,
        (t_out[0], t_out[-1]),
        X0.ravel(),
        method=ivp_method,
        t_eval=t_out,
        rtol=rtol,
        atol=atol,
        max_step=max_step,
        events=leave,
    )
    nt = sol.y.shape[1]
    out = np.full((N, len(t_out), nx), np.nan)
    out[:, :nt] = sol.y.T.reshape(nt, N, nx).transpose(1, 0, 2)
    status = np.zeros(N, dtype=np.int64)
    which = np.full(N, -1, dtype=np.int64)
    where = np.zeros((N, 2))
    n_valid = np.full(N, nt, dtype=np.int64)
    if sol.status != 0:  # an event (bound) or a failure (step underflow, non-finite)
        y_end = sol.y_events[0][0] if sol.status == 1 else sol.y[:, -1]
        t_end = sol.t_events[0][0] if sol.status == 1 else sol.t[-1]
        Y = y_end.reshape(N, nx)
        margin = np.where(np.isfinite(Y), loop.bounds - np.abs(Y), -np.inf)
        i, j = np.unravel_index(int(np.argmin(margin)), margin.shape)
        if hit[0] is not None and np.min(margin) >= 0:
            # the step budget; the coupled batch stops as one, each run naming the state
            # nearest its bound
            status[:] = STATUS_MAX_STEPS
            which[:] = np.argmax(np.abs(Y) / loop.bounds, axis=1)
            where[:, 0] = t_end
            where[:, 1] = Y[np.arange(N), which]
        else:
            if sol.status != 1:
                status[i] = STATUS_STEP_UNDERFLOW
            else:
                status[i] = STATUS_BOUND if np.isfinite(Y[i, j]) else STATUS_NONFINITE
            which[i], where[i] = j, (t_end, Y[i, j])
    return out, status, which, where, n_valid, np.full(N, sol.nfev, dtype=np.int64)
