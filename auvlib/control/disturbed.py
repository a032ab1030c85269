"""The path-following laws in real water: the same compiled law, reading the state plus the
measurement errors of :mod:`auvlib.disturbances`, driving a plant that also feels the
time-varying current of the loop's ``dist`` part.

One template right-hand side and one template signals function are cloned per law with the
law's kernel built in (the pattern of :func:`auvlib.integrators.kernels_for`, so numba caches each
clone): :func:`kernels`. The law computes its commands and its own states' rates from the
measured state; the plant integrates the true one. The signals are what the law saw (its
errors x_e, y_e, ...), while the states are the truth: the metrics measure the true cross-track
error from the states.
"""

from __future__ import annotations

from .. import models
from .._jit import jit
from ..disturbances import current_at, noise_at
from ..integrators import clone_kernel, clone_tag
from .guidance import PL0, H

__all__ = ["measured", "kernels"]

# Bound per law by clone_kernel.
LAW = None
LAW_SIGNALS = None


@jit()
def measured(t, x, p):
    """The state the law reads, x + the measurement errors of the loop's ``dist`` part at t,
    and the part's offset.

    Parameters
    ----------
    t : float
        Time [s].
    x : numpy.ndarray
        The true augmented state (its six plant states get the errors).
    p : numpy.ndarray
        A path-following loop's vector (:func:`auvlib.control.guidance.layout_for`).

    Returns
    -------
    tuple
        (the measured state, a copy; the offset of the ``dist`` part).
    """
    d0 = int(p[H.dist_at])
    xm = x.copy()
    for i in range(6):
        xm[i] = x[i] + noise_at(p, d0, t, i)
    return xm, d0


def _rhs_template(t, x, p, dx):
    xm, d0 = measured(t, x, p)
    r = LAW(t, xm, p, dx)
    V_x, V_y = current_at(p, d0, t)
    models.plant_rhs_current(x, r.T_cmd, r.delta_r_cmd, p, PL0, V_x, V_y, dx)


def _signals_template(t, x, p, out):
    xm, _ = measured(t, x, p)
    LAW_SIGNALS(t, xm, p, out)


_CACHE: dict = {}


def kernels(law_kernel, law_signals):
    """The (rhs, signals) pair of a law in real water.

    Parameters
    ----------
    law_kernel : numba dispatcher
        The law's ``*_law(t, x, p, out)`` kernel (returns a namedtuple with ``T_cmd`` and
        ``delta_r_cmd``).
    law_signals : numba dispatcher
        The law's compiled signals function.

    Returns
    -------
    tuple
        Compiled ``rhs(t, x, p, dx)`` and ``signals(t, x, p, out)``.
    """
    key = (law_kernel, law_signals)
    if key not in _CACHE:
        bound = {"LAW": law_kernel, "LAW_SIGNALS": law_signals}
        tag = clone_tag(law_kernel)
        rhs = clone_kernel(_rhs_template, bound, f"_disturbed_rhs__{tag}")
        sig = clone_kernel(_signals_template, bound, f"_disturbed_signals__{tag}")
        _CACHE[key] = (rhs, sig)
    return _CACHE[key]
