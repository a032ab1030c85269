"""Checking Lyapunov claims with numbers: sample states, differentiate V along the flow, compare.

A derivation step claims that along the closed-loop vector field f, a function V of the state
has the time derivative dV/dt = W(t, x) (an analytic expression), and usually that W <= 0.
:func:`check_rate` tests both claims on many states at once:

- the numerical rate is the central difference along the flow,
  (V(t + h, x + h f) - V(t - h, x - h f)) / (2 h), second-order accurate in h; it needs no
  derivative of V and no autodiff, only evaluations of V and f;
- the claimed rate W is evaluated at the same states;
- the report gives the largest absolute and relative differences, where they occur, and the
  fraction of states where the claimed sign holds.

The check can fail: a wrong sign or a missing term gives relative errors of order one, while a
correct claim agrees to ~1e-7 (the truncation and rounding of the central difference; see
:func:`default_step`). :func:`loop_field` and :func:`loop_signals` turn a compiled
:class:`auvlib.sim.ClosedLoop` into vectorised functions of (t, X), so 10^6 states cost a few
compiled passes.
"""

from __future__ import annotations

import sys
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numba import prange

from ._jit import jit
from .integrators import clone_kernel, clone_tag, kernels_for
from .sim import ClosedLoop

__all__ = [
    "SIGNS",
    "sample_box",
    "loop_rate_data",
    "loop_field",
    "loop_signals",
    "RateCheck",
    "default_step",
    "numerical_rate",
    "check_rate",
    "LyapunovStep",
    "verify",
    "used_names",
    "relative_error",
]

SIGNS = ("any", "negative", "nonpositive")


# --------------------------------------------------------------------------------------------
# Sampling
# --------------------------------------------------------------------------------------------


def sample_box(lo, hi, n: int, seed: int = 0) -> np.ndarray:
    """n states drawn uniformly (seeded) from the box lo <= x <= hi; returns (n, d).

    Parameters
    ----------
    lo, hi : array_like
        (d,) finite bounds of the box, hi >= lo, in the units of each state (m, rad, m/s, ...);
        an entry with lo == hi fixes that coordinate.
    n : int
        Number of states, >= 1.
    seed : int
        Seed of ``numpy.random.default_rng``.
    """
    lo = np.asarray(lo, dtype=float)
    hi = np.asarray(hi, dtype=float)
    if lo.ndim != 1 or lo.shape != hi.shape:
        raise ValueError(f"lo and hi must be 1-D of equal length, got {lo.shape} and {hi.shape}")
    if not (np.all(np.isfinite(lo)) and np.all(np.isfinite(hi)) and np.all(hi >= lo)):
        raise ValueError("lo and hi must be finite with hi >= lo")
    if int(n) != n or n < 1:
        raise ValueError(f"n must be an integer >= 1, got {n!r}")
    rng = np.random.default_rng(seed)
    out = rng.random((int(n), lo.size))
    _scale_rows(out, lo, hi - lo)
    return out


@jit(parallel=True)
def _scale_rows(out, lo, width):
    # out = lo + out * width in place, in one parallel pass (numpy's `out *= width; out += lo`
    # takes two serial passes over 10^6 x 16 states; the same two roundings, the same numbers)
    for i in prange(out.shape[0]):
        for j in range(out.shape[1]):
            out[i, j] = out[i, j] * width[j] + lo[j]


# --------------------------------------------------------------------------------------------
# Compiled loop -> vectorised functions
# --------------------------------------------------------------------------------------------

SIGNALS = None  # bound per closed loop by _select_kernel / _rate_kernel
RHS = None
FUSED = None
USE_FUSED = False


@jit()
def _no_fused(t, x, p, dx, out):  # the FUSED of a loop without rhs_signals (never called)
    pass


def _select_template(t, X, P, cols, nsig):
    N = X.shape[0]
    out = np.empty((N, cols.shape[0]))
    for i in prange(N):
        buf = np.empty(nsig)
        SIGNALS(t, X[i], P[i] if P.shape[0] > 1 else P[0], buf)
        for j in range(cols.shape[0]):
            out[i, j] = buf[cols[j]]
    return out


_SELECT: dict = {}


def _select_kernel(signals):
    """Compile (or load from cache) the column-selecting evaluator for one signals function;
    cloned per function like :func:`auvlib.integrators.kernels_for` (with its source digest in the
    name, so an edit never loads a stale clone), so numba can cache it."""
    if signals in _SELECT:
        return _SELECT[signals]
    k = clone_kernel(
        _select_template, {"SIGNALS": signals}, f"_select__{clone_tag(signals)}", parallel=True
    )
    _SELECT[signals] = k
    return k


def _rate_template(t, X, P, h, cols, nsig):
    # For each row x: F = f(t, x); the selected quantities at (t, x), (t + h, x + h F) and
    # (t - h, x - h F). cols[j] >= 0 is a signal index, cols[j] < 0 the state -cols[j] - 1.
    # Rows are processed in chunks so the scratch arrays are allocated once per chunk. With
    # FUSED (a law's rhs_signals) f and the signals at x come from one evaluation of the law
    # instead of two: 3 law evaluations per state instead of 4, bit for bit the same numbers.
    # out is (3, k, N), so each returned column is contiguous for the numpy that follows.
    N, nx = X.shape
    k = cols.shape[0]
    out = np.empty((3, k, N))
    n_chunks = min(N, 64)
    size = (N + n_chunks - 1) // n_chunks
    for c in prange(n_chunks):
        F = np.empty(nx)
        xs = np.empty(nx)
        buf = np.empty(max(nsig, nx))
        for i in range(c * size, min(N, (c + 1) * size)):
            p = P[i] if P.shape[0] > 1 else P[0]
            x = X[i]
            if USE_FUSED:
                FUSED(t, x, p, F, buf)
            else:
                RHS(t, x, p, F)
                SIGNALS(t, x, p, buf)
            for j in range(k):
                cj = cols[j]
                out[0, j, i] = buf[cj] if cj >= 0 else x[-cj - 1]
            for q in range(1, 3):
                sgn = 1.0 if q == 1 else -1.0
                for j in range(nx):
                    xs[j] = x[j] + sgn * h * F[j]
                SIGNALS(t + sgn * h, xs, p, buf)
                for j in range(k):
                    cj = cols[j]
                    out[q, j, i] = buf[cj] if cj >= 0 else xs[-cj - 1]
    return out


_RATE: dict = {}


def _fused_for(rhs, signals):
    """The ``rhs_signals(t, x, p, dx, out)`` of the module that defines this rhs/signals pair
    (the path-following laws), or None."""
    py = getattr(rhs, "py_func", None)
    mod = sys.modules.get(getattr(py, "__module__", ""), None)
    fused = getattr(mod, "rhs_signals", None)
    if fused is None or getattr(mod, "rhs", None) is not rhs:
        return None
    return fused if getattr(mod, "signals", None) is signals else None


def _rate_kernel(rhs, signals, fuse=True):
    # fuse=False: the rhs and the signals evaluated separately at x (the reference of
    # benchmarks/bench_lyapunov.py)
    key = (rhs, signals, fuse)
    if key in _RATE:
        return _RATE[key]
    fused = _fused_for(rhs, signals) if fuse else None
    bound = {"RHS": rhs, "SIGNALS": signals, "USE_FUSED": fused is not None}
    bound["FUSED"] = fused if fused is not None else _no_fused
    tag = clone_tag(rhs) + ("" if fused is None else "_fused")
    k = clone_kernel(_rate_template, bound, f"_rate__{tag}", parallel=True)
    _RATE[key] = k
    return k


def loop_rate_data(loop: ClosedLoop, names) -> Callable:
    """d(t, X, h) -> (at, plus, minus): dicts name -> (N,) of the loop's named signals or states
    at the rows x of X, at x + h f(t, x) (time t + h) and at x - h f(t, x) (time t - h).

    One compiled parallel pass, no (N, nx) temporaries: what :func:`verify` uses for 10^6
    states.

    Parameters
    ----------
    loop : ClosedLoop
        A loop with signals.
    names : iterable of str
        Signals or states of the loop to return.
    """
    if loop.signals is None:
        raise ValueError(f"loop {loop.name!r} has no signals")
    names = tuple(names)
    cols = []
    for n in names:
        if n in loop.signal_names:
            cols.append(loop.signal_names.index(n))
        elif n in loop.state_names:
            cols.append(-loop.state_names.index(n) - 1)
        else:
            raise ValueError(f"names must be signals or states of the loop, got {n!r}")
    cols = np.array(cols, dtype=np.int64)
    kern = _rate_kernel(loop.rhs, loop.signals)
    P = np.atleast_2d(loop.params)
    nsig = len(loop.signal_names)

    def d(t, X, h):
        out = kern(float(t), np.ascontiguousarray(X, dtype=float), P, float(h), cols, nsig)
        return tuple({n: out[q, j] for j, n in enumerate(names)} for q in range(3))

    return d


def loop_field(loop: ClosedLoop) -> Callable:
    """f(t, X) -> dX/dt, the loop's compiled right-hand side over the rows of X (N, nx).

    Parameters
    ----------
    loop : ClosedLoop
        The closed loop (its first parameter vector serves every row if it holds one).
    """
    kern = kernels_for(loop.rhs, loop.signals)
    P = np.atleast_2d(loop.params)

    def f(t, X):
        X = np.ascontiguousarray(X, dtype=float)
        dX = np.empty_like(X)
        kern.rhs_many(float(t), X, P, dX)
        return dX

    return f


def loop_signals(loop: ClosedLoop, names) -> Callable:
    """g(t, X) -> dict name -> (N,) array of the loop's named signals at the rows of X.

    Parameters
    ----------
    loop : ClosedLoop
        A loop with signals.
    names : iterable of str
        Signals of the loop to return (states are not accepted here).
    """
    if loop.signals is None:
        raise ValueError(f"loop {loop.name!r} has no signals")
    names = tuple(names)
    missing = [n for n in names if n not in loop.signal_names]
    if missing:
        raise ValueError(f"names must be signals of the loop {loop.signal_names}, got {missing}")
    cols = np.array([loop.signal_names.index(n) for n in names], dtype=np.int64)
    kern = _select_kernel(loop.signals)
    P = np.atleast_2d(loop.params)
    nsig = len(loop.signal_names)

    last = {}

    def g(t, X):
        # The same (t, X) is often asked for several times in a row (V, W and a mask share
        # it): keep the last answer, keyed on the array's identity and a reference to it.
        key = (float(t), id(X), getattr(X, "shape", None))
        if last.get("key") == key and last.get("X") is X:
            return last["out"]
        out = kern(float(t), np.ascontiguousarray(X, dtype=float), P, cols, nsig)
        res = {n: out[:, j] for j, n in enumerate(names)}
        last.update(key=key, X=X, out=res)
        return res

    return g


# --------------------------------------------------------------------------------------------
# The check
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class RateCheck:
    """Result of :func:`check_rate` and :func:`verify`.

    Parameters
    ----------
    n : int
        States compared (after the mask).
    n_masked : int
        States excluded by the mask.
    max_abs_error : float
        max |numerical - claimed| [units of V per s].
    max_rel_error : float
        max |numerical - claimed| / (|numerical| + |claimed| + floor), dimensionless.
    worst : int
        Index (into the sampled X) of the state with the largest relative error; -1 if none
        was compared.
    sign : str
        The claimed sign ("any", "negative", "nonpositive").
    sign_fraction : float
        Fraction of states where the claimed W satisfies the sign (1.0 for "any").
    numeric_sign_fraction : float
        The same for the numerical rate, within 1e-9 + 1e-6 (|numerical| + |claimed|).
    rtol : float
        The relative tolerance used.
    passed : bool
        Both claims hold: max_rel_error <= rtol and sign_fraction == 1.
    numeric, claimed : numpy.ndarray
        The numerical and claimed rates at the compared states [units of V per s].
    """

    n: int
    n_masked: int
    max_abs_error: float
    max_rel_error: float
    worst: int
    sign: str
    sign_fraction: float
    numeric_sign_fraction: float
    rtol: float
    passed: bool
    numeric: np.ndarray = field(repr=False, compare=False, default=None)
    claimed: np.ndarray = field(repr=False, compare=False, default=None)

    @property
    def rate_ok(self) -> bool:
        return self.max_rel_error <= self.rtol

    def summary(self) -> str:
        verdict = "PASS" if self.passed else "FAIL"
        return (
            f"{verdict}: {self.n} states, max |dV/dt error| = {self.max_abs_error:.3g}, "
            f"max relative error = {self.max_rel_error:.3g} (tolerance {self.rtol:g}); "
            f"claimed sign '{self.sign}' holds on {100 * self.sign_fraction:.2f} % "
            f"(numerically {100 * self.numeric_sign_fraction:.2f} %)"
        )


def default_step(t_scale: float = 1.0) -> float:
    """Central-difference step h [s]: ~ eps^(1/3) t_scale, balancing truncation O(h^2) against
    rounding O(eps / h) (6e-6 s for t_scale = 1 s).

    Parameters
    ----------
    t_scale : float
        Time scale of the flow [s], > 0: the time over which the state changes by its own size.
    """
    return float(np.finfo(float).eps ** (1.0 / 3.0) * t_scale)


def numerical_rate(V, f, t, X, h=None) -> np.ndarray:
    """(V(t + h, X + h f) - V(t - h, X - h f)) / (2 h): dV/dt along the flow of f at the rows
    of X.

    Parameters
    ----------
    V : callable
        V(t, X) -> (N,), the function whose rate is wanted.
    f : callable
        f(t, X) -> (N, nx), the vector field (e.g. :func:`loop_field`).
    t : float
        Time [s].
    X : numpy.ndarray
        (N, nx) states.
    h : float or None
        Central-difference step [s], > 0 (default :func:`default_step`).
    """
    h = default_step() if h is None else float(h)
    if not h > 0:
        raise ValueError(f"h must be > 0 s, got {h!r}")
    F = f(t, X)
    return (V(t + h, X + h * F) - V(t - h, X - h * F)) / (2.0 * h)


def check_rate(
    V,
    W,
    f,
    X,
    t: float = 0.0,
    *,
    sign: str = "any",
    rtol: float = 1e-4,
    h=None,
    mask=None,
    floor=None,
) -> RateCheck:
    """Compare the claimed dV/dt = W with the numerical rate of V along f, at the rows of X.

    Parameters
    ----------
    V : V(t, X) -> (N,) the Lyapunov function (or any function of the state)
    W : W(t, X) -> (N,) the claimed analytic rate
    f : f(t, X) -> (N, nx) the closed-loop vector field (e.g. :func:`loop_field`)
    X : (N, nx) states (e.g. :func:`sample_box`)
    t : time [s] (for time-varying laws)
    sign : "any" (rate claim only), "negative" (W < 0) or "nonpositive" (W <= 0)
    rtol : tolerance on the relative error, > 0
    h : central-difference step [s] (default :func:`default_step`)
    mask : optional mask(t, X) -> (N,) bool of states where the claim applies (e.g. away from
        an angle's wrap, or where no actuator saturates); the others are counted, not compared
    floor : absolute floor of the relative error's denominator (default 1e-6 times the median
        |numerical rate|, plus 1e-12)
    """
    if sign not in SIGNS:
        raise ValueError(f"sign must be one of {SIGNS}, got {sign!r}")
    if not rtol > 0:
        raise ValueError(f"rtol must be > 0, got {rtol!r}")
    X = np.ascontiguousarray(X, dtype=float)
    if X.ndim != 2:
        raise ValueError(f"X must be (N, nx), got shape {X.shape}")
    keep = np.ones(X.shape[0], dtype=bool) if mask is None else np.asarray(mask(t, X), bool)
    idx = np.flatnonzero(keep)
    Xk = X[idx]
    num = numerical_rate(V, f, t, Xk, h)
    claim = np.asarray(W(t, Xk), dtype=float)
    return _compare(num, claim, idx, X.shape[0], sign, rtol, floor)


@dataclass(frozen=True)
class LyapunovStep:
    """One step of a derivation, ready to check along a closed loop's vector field.

    Parameters
    ----------
    name : str
        Label, e.g. "V2 (3.23), printed F3".
    equation : str
        The thesis's equation number(s), e.g. "(3.23)".
    loop : ClosedLoop
        The :class:`auvlib.sim.ClosedLoop` whose vector field the claim is made along.
    names : tuple of str
        Signals and states of the loop that V, W and mask read.
    V, W : callable
        Functions of a dict g (name -> (N,) array): the function and its claimed rate
        [units of V per s].
    lo, hi : numpy.ndarray
        The box (nx,) states are sampled from, in the units of each state.
    sign : str
        The claimed sign of W ("any", "negative", "nonpositive").
    mask : callable or None
        Function of g -> (N,) bool: the states where the claim applies (None: all).
    t : float
        Time of the check [s] (for time-varying laws).
    note : str
        What the step shows.
    expect_pass : bool
        The outcome the book reports (what we found): :func:`auvlib.derivations.check`
        insists on it.
    """

    name: str
    equation: str
    loop: Any
    names: tuple
    V: Callable
    W: Callable
    lo: np.ndarray
    hi: np.ndarray
    sign: str = "any"
    mask: Any = None
    t: float = 0.0
    note: str = ""
    expect_pass: bool = True


def verify(step: LyapunovStep, n: int = 10_000, seed: int = 0, rtol: float = 1e-4, h=None):
    """Sample n states (seeded) in the step's box and check its claim (see :func:`check_rate`).

    The quantities at x and at x +- h f(x) come from one compiled pass
    (:func:`loop_rate_data`), so 10^6 states take about a second.

    Parameters
    ----------
    step : LyapunovStep
        The claim.
    n : int
        Number of states sampled uniformly in the box (step.lo, step.hi), >= 1.
    seed : int
        Seed of the sample.
    rtol : float
        Tolerance on the relative error, > 0.
    h : float or None
        Central-difference step [s] (default :func:`default_step`).

    Returns
    -------
    RateCheck
    """
    h = default_step() if h is None else float(h)
    X = sample_box(step.lo, step.hi, n, seed)
    names = used_names(step, X[:8], h)
    data = loop_rate_data(step.loop, names)
    g0, gp, gm = data(step.t, X, h)
    # V and W are evaluated on every state and only their results masked: two selections
    # instead of one per quantity (the states outside the mask may give inf/nan, ignored)
    with np.errstate(all="ignore"):
        num = (np.asarray(step.V(gp)) - np.asarray(step.V(gm))) / (2.0 * h)
        claim = np.asarray(step.W(g0), dtype=float)
    if step.mask is None:
        idx = np.arange(X.shape[0])
    else:
        keep = np.asarray(step.mask(g0), bool)
        idx = np.flatnonzero(keep)
        num, claim = num[idx], claim[idx]
    return _compare(num, claim, idx, X.shape[0], step.sign, rtol)


class _Recorder(dict):
    """A dict that remembers which keys were read."""

    def __init__(self, *a):
        super().__init__(*a)
        self.read = set()

    def __getitem__(self, k):
        self.read.add(k)
        return super().__getitem__(k)


def used_names(step: LyapunovStep, X, h) -> tuple:
    """The subset of step.names that V, W and mask actually read (probed on a few states X),
    so the compiled pass writes only those columns.

    Parameters
    ----------
    step : LyapunovStep
        The claim.
    X : numpy.ndarray
        (k, nx) probe states, a few rows suffice.
    h : float
        Central-difference step [s] (V is probed at x + h f as in :func:`verify`).
    """
    data = loop_rate_data(step.loop, step.names)
    g0, gp, _ = data(step.t, X, h)
    r0, rp = _Recorder(g0), _Recorder(gp)
    step.V(rp)
    step.W(r0)
    if step.mask is not None:
        step.mask(r0)
    read = r0.read | rp.read
    return tuple(n for n in step.names if n in read)


def _compare(num, claim, idx, n_total, sign, rtol, floor=None) -> RateCheck:
    # |num| and |claim| computed once, and the masking skipped when every rate is finite (the
    # usual case): the same numbers in fewer passes over 10^6 states
    finite = np.isfinite(num) & np.isfinite(claim)
    all_finite = bool(finite.all())
    a_num, a_claim = np.abs(num), np.abs(claim)
    err = np.abs(num - claim)
    if not all_finite:
        err = np.where(finite, err, np.inf)
    if floor is None:
        med = float(np.median(a_num if all_finite else a_num[finite])) if finite.any() else 0.0
        floor = 1e-12 + 1e-6 * med
    scale = a_num + a_claim
    rel = err / (scale + floor)
    if not all_finite:
        rel = np.where(finite, rel, np.inf)
    tol_sign = 1e-9 + 1e-6 * scale
    if sign == "any":
        sf = nsf = 1.0
    elif sign == "negative":
        sf = float(np.mean(claim < 0)) if claim.size else 1.0
        nsf = float(np.mean(num < tol_sign)) if num.size else 1.0
    else:
        sf = float(np.mean(claim <= tol_sign)) if claim.size else 1.0
        nsf = float(np.mean(num <= tol_sign)) if num.size else 1.0
    w = int(np.argmax(rel)) if rel.size else 0
    max_rel = float(rel[w]) if rel.size else 0.0
    return RateCheck(
        n=int(idx.size),
        n_masked=int(n_total - idx.size),
        max_abs_error=float(np.max(err)) if err.size else 0.0,
        max_rel_error=max_rel,
        worst=int(idx[w]) if idx.size else -1,
        sign=sign,
        sign_fraction=sf,
        numeric_sign_fraction=nsf,
        rtol=float(rtol),
        passed=bool(max_rel <= rtol and sf == 1.0),
        numeric=num,
        claimed=claim,
    )


def relative_error(a, b, floor: float = 1e-12):
    """|a - b| / (|a| + |b| + floor), elementwise (the measure used by :func:`check_rate`).

    Parameters
    ----------
    a, b : array_like
        The two quantities, broadcastable, in the same units.
    floor : float
        Absolute floor of the denominator (same units as a and b), >= 0; > 0 avoids 0/0.
    """
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    return np.abs(a - b) / (np.abs(a) + np.abs(b) + floor)
