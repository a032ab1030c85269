"""The compiled integrators of :mod:`auvlib.sim`: Dormand-Prince 5(4) with cubic Hermite output and
classical RK4, batched over runs, with the per-run status codes they report.

Each integrator is a plain template that calls the globals ``RHS`` and ``SIGNALS``;
:func:`kernels_for` clones the templates with one closed loop's compiled right-hand side and
signals bound in (:func:`clone_kernel`), so that numba caches every clone like a module function.
A run stops at its first non-finite state (:data:`STATUS_NONFINITE`), state beyond its bound
(:data:`STATUS_BOUND`), step-size underflow (:data:`STATUS_STEP_UNDERFLOW`) or exhausted step
budget (:data:`STATUS_MAX_STEPS`); :mod:`auvlib.sim` turns the codes into stop reasons.
"""

from __future__ import annotations

import math
import types
from dataclasses import dataclass
from typing import Any

import numpy as np
from numba import prange

from ._jit import SOURCE_DIGEST, jit

__all__ = [
    "STATUS_OK",
    "STATUS_NONFINITE",
    "STATUS_BOUND",
    "STATUS_STEP_UNDERFLOW",
    "STATUS_MAX_STEPS",
    "STATUS_INTERRUPTED",
    "Kernels",
    "PARALLEL_MIN_RUNS",
    "clone_tag",
    "clone_kernel",
    "kernels_for",
]

#: Run status: integrated to the end.
STATUS_OK = 0
#: Run status: a state became non-finite.
STATUS_NONFINITE = 1
#: Run status: a state exceeded its bound.
STATUS_BOUND = 2
#: Run status: the step size underflowed.
STATUS_STEP_UNDERFLOW = 3
#: Run status: the step budget ran out.
STATUS_MAX_STEPS = 4
#: Run status: interrupted (Ctrl-C) between two integrator calls.
STATUS_INTERRUPTED = 5


# --------------------------------------------------------------------------- compiled kernels

# Bound per closed loop when the templates below are cloned by kernels_for().
RHS = None
SIGNALS = None


@jit()
def _check(x, bounds):
    """Index of the first non-finite or out-of-bound state, with the status; (-1, STATUS_OK)
    if fine."""
    for j in range(x.shape[0]):
        if not math.isfinite(x[j]):
            return j, STATUS_NONFINITE
        if abs(x[j]) > bounds[j]:
            return j, STATUS_BOUND
    return -1, STATUS_OK


@jit()
def _most_stressed(x, bounds):
    """Index of the state nearest its bound (largest abs(x) / bound): the one an integrator
    failure (step underflow, too many steps) names, since no state is out of bounds yet."""
    best, j = -1.0, 0
    for k in range(x.shape[0]):
        q = abs(x[k]) / bounds[k]
        if q > best:
            best, j = q, k
    return j


@jit()
def _hermite(out_row, x0, x1, f0, f1, h, theta):
    # Cubic Hermite between accepted steps: 3rd-order accurate dense output from data we have.
    t2 = theta * theta
    t3 = t2 * theta
    h00 = 2 * t3 - 3 * t2 + 1
    h10 = t3 - 2 * t2 + theta
    h01 = -2 * t3 + 3 * t2
    h11 = t3 - t2
    for j in range(x0.shape[0]):
        out_row[j] = h00 * x0[j] + h10 * h * f0[j] + h01 * x1[j] + h11 * h * f1[j]


# Dense-output polynomial coefficients of Dormand-Prince 5(4) (Shampine 1986; scipy RK45 "P").
_P01, _P02, _P03 = -8048581381 / 2820520608, 8663915743 / 2820520608, -12715105075 / 11282082432
_P21, _P22, _P23 = 131558114200 / 32700410799, -68118460800 / 10900136933, 87487479700 / 32700410799
_P31, _P32, _P33 = -1754552775 / 470086768, 14199869525 / 1410260304, -10690763975 / 1880347072
_P41, _P42, _P43 = (
    127303824393 / 49829197408,
    -318862633887 / 49829197408,
    701980252875 / 199316789632,
)
_P51, _P52, _P53 = -282668133 / 205662961, 2019193451 / 616988883, -1453857185 / 822651844
_P61, _P62, _P63 = 40617522 / 29380423, -110615467 / 29380423, 69997945 / 29380423


# The integrators run in chunks: each call advances every unfinished run by at most ``chunk``
# steps and leaves its whole state (x, t, h, the FSAL derivative, output index, step count) in
# the arrays it was given, so simulate() can check for Ctrl-C between calls. A pause never
# shortens a step, so the result does not depend on where the chunks end (tests compare chunk
# sizes 1 and 10^9 bit for bit). phase: 0 not started, 1 running, 2 finished.


def _dopri5_batch(
    P,
    t_out,
    bounds,
    rtol,
    atol,
    h0,
    max_step,
    max_steps,
    chunk,
    out,
    X,
    W,
    T,
    H,
    phase,
    status,
    which,
    where,
    n_valid,
    n_steps,
):
    N, nx = X.shape
    nout = t_out.shape[0]
    t_final = t_out[nout - 1]
    # Runs are independent: prange spreads them over the cores.
    for i in prange(N):
        # (no `continue` in a prange body: a finished run is skipped by this test)
        if phase[i] != 2:
            p = P[i] if P.shape[0] > 1 else P[0]
            # work rows K0..K6, xs; K0 (the derivative at x, first same as last) is kept
            # between calls
            K0 = W[i, 0]
            K1 = W[i, 1]
            K2 = W[i, 2]
            K3 = W[i, 3]
            K4 = W[i, 4]
            K5 = W[i, 5]
            K6 = W[i, 6]
            xs = W[i, 7]
            x = X[i]
            st = STATUS_OK
            j = -1
            if phase[i] == 0:
                t = t_out[0]
                out[i, 0] = x
                k = 1
                steps = 0
                h = min(h0, max_step)
                j, st = _check(x, bounds)
                if st != STATUS_OK:
                    status[i], which[i], where[i, 0], where[i, 1] = st, j, t, x[j]
                else:
                    RHS(t, x, p, K0)
                phase[i] = 1
            else:
                t = T[i]
                h = H[i]
                k = n_valid[i]
                steps = n_steps[i]
            limit = steps + chunk
            while st == STATUS_OK and t < t_final:
                if steps >= max_steps:
                    st = STATUS_MAX_STEPS
                    j = _most_stressed(x, bounds)
                    status[i], which[i], where[i, 0], where[i, 1] = st, j, t, x[j]
                    break
                if steps >= limit:
                    break
                if t + h > t_final:
                    h = t_final - t
                # Dormand-Prince 5(4), Hairer-Norsett-Wanner Table 5.2, unrolled: the constant
                # coefficients then compile to immediates (measured ~2x faster than a tableau loop).
                for q in range(nx):
                    xs[q] = x[q] + h * (0.2 * K0[q])
                RHS(t + 0.2 * h, xs, p, K1)
                for q in range(nx):
                    xs[q] = x[q] + h * (3.0 / 40.0 * K0[q] + 9.0 / 40.0 * K1[q])
                RHS(t + 0.3 * h, xs, p, K2)
                for q in range(nx):
                    xs[q] = x[q] + h * (
                        44.0 / 45.0 * K0[q] - 56.0 / 15.0 * K1[q] + 32.0 / 9.0 * K2[q]
                    )
                RHS(t + 0.8 * h, xs, p, K3)
                for q in range(nx):
                    xs[q] = x[q] + h * (
                        19372.0 / 6561.0 * K0[q]
                        - 25360.0 / 2187.0 * K1[q]
                        + 64448.0 / 6561.0 * K2[q]
                        - 212.0 / 729.0 * K3[q]
                    )
                RHS(t + 8.0 / 9.0 * h, xs, p, K4)
                for q in range(nx):
                    xs[q] = x[q] + h * (
                        9017.0 / 3168.0 * K0[q]
                        - 355.0 / 33.0 * K1[q]
                        + 46732.0 / 5247.0 * K2[q]
                        + 49.0 / 176.0 * K3[q]
                        - 5103.0 / 18656.0 * K4[q]
                    )
                RHS(t + h, xs, p, K5)
                for q in range(nx):
                    xs[q] = x[q] + h * (
                        35.0 / 384.0 * K0[q]
                        + 500.0 / 1113.0 * K2[q]
                        + 125.0 / 192.0 * K3[q]
                        - 2187.0 / 6784.0 * K4[q]
                        + 11.0 / 84.0 * K5[q]
                    )
                RHS(t + h, xs, p, K6)  # FSAL: the derivative at the 5th-order solution
                err = 0.0
                for q in range(nx):
                    e = (
                        71.0 / 57600.0 * K0[q]
                        - 71.0 / 16695.0 * K2[q]
                        + 71.0 / 1920.0 * K3[q]
                        - 17253.0 / 339200.0 * K4[q]
                        + 22.0 / 525.0 * K5[q]
                        - 1.0 / 40.0 * K6[q]
                    )
                    sc = atol + rtol * max(abs(x[q]), abs(xs[q]))
                    err += (h * e / sc) ** 2
                err = math.sqrt(err / nx)
                steps += 1
                if not math.isfinite(err):
                    if h < 1e-9:
                        j, st = _check(xs, bounds)
                        j = max(j, 0)
                        st = STATUS_NONFINITE
                        status[i], which[i], where[i, 0], where[i, 1] = st, j, t, xs[j]
                        break
                    h *= 0.1
                    continue
                if err <= 1.0:
                    tn = t + h
                    while k < nout and t_out[k] <= tn + 1e-12 * max(1.0, abs(tn)):
                        # Shampine's 4th-order continuous extension of Dormand-Prince (the
                        # coefficients of scipy's RK45 dense output).
                        th = (t_out[k] - t) / h
                        b0 = th * (1.0 + th * (_P01 + th * (_P02 + th * _P03)))
                        b2 = th * th * (_P21 + th * (_P22 + th * _P23))
                        b3 = th * th * (_P31 + th * (_P32 + th * _P33))
                        b4 = th * th * (_P41 + th * (_P42 + th * _P43))
                        b5 = th * th * (_P51 + th * (_P52 + th * _P53))
                        b6 = th * th * (_P61 + th * (_P62 + th * _P63))
                        for q in range(nx):
                            out[i, k, q] = x[q] + h * (
                                b0 * K0[q]
                                + b2 * K2[q]
                                + b3 * K3[q]
                                + b4 * K4[q]
                                + b5 * K5[q]
                                + b6 * K6[q]
                            )
                        k += 1
                    t = tn
                    for q in range(nx):
                        x[q] = xs[q]
                        K0[q] = K6[q]
                    j, st = _check(x, bounds)
                    if st != STATUS_OK:
                        status[i], which[i], where[i, 0], where[i, 1] = st, j, t, x[j]
                        break
                    h *= min(5.0, max(0.2, 0.9 * err**-0.2)) if err > 0 else 5.0
                else:
                    h *= max(0.2, 0.9 * err**-0.2)
                if h > max_step:
                    h = max_step
                # A step cut short to land on t_final is not an underflow: the run is over.
                if t < t_final and h < 1e-10 * max(1.0, abs(t)):
                    j, st = _check(xs, bounds)
                    if j < 0:
                        j = _most_stressed(xs, bounds)
                    st = STATUS_STEP_UNDERFLOW
                    status[i], which[i], where[i, 0], where[i, 1] = st, j, t, xs[j]
                    break
            T[i] = t
            H[i] = h
            n_valid[i] = k
            n_steps[i] = steps
            if st != STATUS_OK or t >= t_final:
                phase[i] = 2
                for kk in range(k, nout):
                    for q in range(nx):
                        out[i, kk, q] = np.nan


def _rk4_batch(
    P,
    t_out,
    bounds,
    dt,
    max_steps,
    chunk,
    out,
    X,
    W,
    T,
    phase,
    status,
    which,
    where,
    n_valid,
    n_steps,
):
    N, nx = X.shape
    nout = t_out.shape[0]
    t_final = t_out[nout - 1]
    # at least one step: a t_final far below dt is still integrated to its end
    nsteps = max(1, int(math.ceil((t_final - t_out[0]) / dt - 1e-9)))
    for i in range(N):
        if phase[i] == 2:
            continue
        p = P[i] if P.shape[0] > 1 else P[0]
        k1 = W[i, 0]  # kept between calls: the derivative at x
        k2 = W[i, 1]
        k3 = W[i, 2]
        k4 = W[i, 3]
        f1 = W[i, 4]
        tmp = W[i, 5]
        xn = W[i, 6]
        x = X[i]
        st = STATUS_OK
        j = -1
        if phase[i] == 0:
            out[i, 0] = x
            phase[i] = 1
            n_valid[i] = 1
            n_steps[i] = 0
            j, st = _check(x, bounds)
            if st != STATUS_OK:
                status[i], which[i], where[i, 0], where[i, 1] = st, j, t_out[0], x[j]
                phase[i] = 2
                continue
            T[i] = t_out[0]
            RHS(T[i], x, p, k1)
        t = T[i]
        k = n_valid[i]
        n0 = n_steps[i]
        for n in range(n0, min(nsteps, n0 + chunk)):
            if n >= max_steps:
                st = STATUS_MAX_STEPS
                j = _most_stressed(x, bounds)
                status[i], which[i], where[i, 0], where[i, 1] = st, j, t, x[j]
                break
            h = min(dt, t_final - t)
            for q in range(nx):
                tmp[q] = x[q] + 0.5 * h * k1[q]
            RHS(t + 0.5 * h, tmp, p, k2)
            for q in range(nx):
                tmp[q] = x[q] + 0.5 * h * k2[q]
            RHS(t + 0.5 * h, tmp, p, k3)
            for q in range(nx):
                tmp[q] = x[q] + h * k3[q]
            RHS(t + h, tmp, p, k4)
            for q in range(nx):
                xn[q] = x[q] + h / 6.0 * (k1[q] + 2.0 * k2[q] + 2.0 * k3[q] + k4[q])
            tn = t + h
            j, st = _check(xn, bounds)
            if st == STATUS_OK:
                RHS(tn, xn, p, f1)
                while k < nout and t_out[k] <= tn + 1e-12 * max(1.0, abs(tn)):
                    _hermite(out[i, k], x, xn, k1, f1, h, (t_out[k] - t) / h)
                    k += 1
            t = tn
            for q in range(nx):
                x[q] = xn[q]
                k1[q] = f1[q]
            n_steps[i] = n + 1
            if st != STATUS_OK:
                status[i], which[i], where[i, 0], where[i, 1] = st, j, t, x[j]
                break
        T[i] = t
        n_valid[i] = k
        if st != STATUS_OK or n_steps[i] >= nsteps:
            phase[i] = 2


def _rhs_many(t, X, P, dX):
    for i in range(X.shape[0]):
        RHS(t, X[i], P[i] if P.shape[0] > 1 else P[0], dX[i])


def _signals_many(t_out, X, P, n_valid, out, k0, k1):
    # The signals of samples [k0, k1) of every run (below its n_valid), into out (N, nt, nsig)
    # filled with NaN beforehand; simulate() calls it in blocks of samples, like the integrators.
    N, nt, nx = X.shape
    nsig = out.shape[2]
    for i in prange(N):
        p = P[i] if P.shape[0] > 1 else P[0]
        # Copy through small buffers: creating two array views per sample costs more than the
        # signals themselves.
        xb = np.empty(nx)
        ob = np.zeros(nsig)
        for k in range(k0, min(k1, n_valid[i])):
            for q in range(nx):
                xb[q] = X[i, k, q]
            SIGNALS(t_out[k], xb, p, ob)
            for q in range(nsig):
                out[i, k, q] = ob[q]


@jit()
def _no_signals(t, x, p, out):
    pass


@dataclass(frozen=True)
class Kernels:
    """The integrators of one closed loop, compiled with its rhs and signals built in.

    Parameters
    ----------
    dopri5, dopri5_parallel : numba dispatcher
        The adaptive Dormand-Prince 5(4) batch integrator, serial and multi-threaded (used for
        at least :data:`PARALLEL_MIN_RUNS` runs).
    rk4 : numba dispatcher
        The fixed-step classical Runge-Kutta batch integrator.
    rhs_many : numba dispatcher
        The right-hand side over a batch of states (what ``"solve_ivp"`` calls).
    signals_many, signals_many_parallel : numba dispatcher
        The signals at every valid sample of a batch, serial and multi-threaded.
    """

    dopri5: Any
    dopri5_parallel: Any
    rk4: Any
    rhs_many: Any
    signals_many: Any
    signals_many_parallel: Any


_TEMPLATES = ("_dopri5_batch", "_rk4_batch", "_rhs_many", "_signals_many")
# Templates that also get a multi-threaded variant, used for batches of at least PARALLEL_MIN_RUNS
# runs: for a single run, starting the thread pool costs more than it saves, and on a busy
# machine a parallel region waits for a free core.
_PARALLEL = ("_dopri5_batch", "_signals_many")
PARALLEL_MIN_RUNS = 16
_KERNELS: dict = {}


def clone_tag(fn) -> str:
    """A name fragment unique to a compiled function and to the current auvlib sources.

    Parameters
    ----------
    fn : numba dispatcher
        A compiled function (one with ``py_func``); its module and qualified name are used.
    """
    f = fn.py_func
    return f"{f.__module__}.{f.__qualname__}".replace(".", "_") + f"_{SOURCE_DIGEST}"


def clone_kernel(template, bound: dict, name: str, **options):
    """Compile a copy of a plain function with some of its globals rebound; numba caches it like
    a module function.

    Parameters
    ----------
    template : function
        A plain (not yet compiled) Python function, e.g. an integrator template that calls the
        global ``RHS``.
    bound : dict
        Globals to add or override in the copy, e.g. ``{"RHS": rhs}`` (compiled functions).
    name : str
        Name and qualified name of the copy; must be unique per binding (see :func:`clone_tag`),
        since numba's cache is keyed on it.
    **options
        Options for :func:`auvlib._jit.jit`, e.g. ``parallel=True``.
    """
    env = dict(template.__globals__)
    env.update(bound)
    clone = types.FunctionType(template.__code__, env, name, template.__defaults__)
    clone.__qualname__ = name
    clone.__module__ = template.__module__
    return jit(**options)(clone)


def kernels_for(rhs, signals=None) -> Kernels:
    """Compile (or load from numba's on-disk cache) the integrators for one rhs/signals pair.

    Why clones: numba cannot cache a compiled function that receives another compiled function
    as an argument, so every notebook and CLI call would pay seconds of compilation. Instead each
    template above is cloned with the loop's ``rhs`` and ``signals`` as globals and a unique
    qualified name, which numba caches like any module-level function.

    Parameters
    ----------
    rhs : numba dispatcher
        The closed loop's compiled ``rhs(t, x, p, dx)``.
    signals : numba dispatcher or None
        Its compiled ``signals(t, x, p, out)``; None for a loop without signals.

    Returns
    -------
    Kernels
        Memoised per (rhs, signals) pair for the life of the process.
    """
    signals = _no_signals if signals is None else signals
    key = (rhs, signals)
    if key in _KERNELS:
        return _KERNELS[key]
    # numba's cache index is keyed on this file only: the source digest in the name keeps an
    # edit to the rhs (or anything it calls) from loading a stale clone.
    tag = clone_tag(rhs)
    bound = {"RHS": rhs, "SIGNALS": signals}
    made = {}
    for name in _TEMPLATES:
        tmpl = globals()[name]
        variants = [("", {})]
        if name in _PARALLEL:
            variants.append(("_parallel", {"parallel": True}))
        for suffix, opts in variants:
            key_name = name.strip("_").replace("_batch", "") + suffix
            made[key_name] = clone_kernel(tmpl, bound, f"{name}{suffix}__{tag}", **opts)
    k = Kernels(**made)
    _KERNELS[key] = k
    return k
