"""The barrier condition of :mod:`auvlib.control.formation.safety`, checked with numbers.

The filter claims, for every pair (i, j) of vehicles and with psi_1 = h_dot + lambda h,

1. **the rate**: psi_1_dot = h_ddot + lambda h_dot
   (:func:`auvlib.control.formation.safety.pair_barrier`), h_ddot = 2 abs(w)^2 + 2 q.(z_ddot_i -
   z_ddot_j), with the look-ahead points' accelerations z_ddot = R(psi) (u_dot - r (v + l r),
   v_dot + l r_dot + r u) taken from the closed loop's own vector field. Checked against the
   central difference of psi_1 along the flow (:func:`auvlib.lyapunov.check_rate`): a wrong term
   gives relative errors of order one;
2. **the condition (C)**: psi_1_dot + lambda psi_1 >= 0 at every state where no follower's
   program is infeasible (the loop's ``cbf_infeasible`` signal is 0). With the filter off the
   same inequality fails on many of the same states: the check can fail.

The loop is the thesis scenario's: chapter 3's corrected leader on a circle of R = 50 m and two
followers of the 20 m triangle. States are sampled with the leader near (0, -50) m on its path
(:func:`auvlib.derivations.formation.sampling_box`) and both followers anywhere within 14 m of
it in x and y, with any heading, u in [0.5, 1.8] m/s, abs(v) <= 0.2 m/s, abs(r) <= 0.08 rad/s:
close enough that the filter acts on most of them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .. import formation as fm
from .. import paths
from ..control.formation import formation_loop, layout
from ..control.formation.safety import SafetyFilter, pair_barrier
from ..lyapunov import RateCheck, check_rate, loop_field, loop_signals, sample_box
from . import formation as formation_steps

__all__ = ["SPREAD_M", "BarrierCheck", "barrier_loop", "sampling_box", "check"]

#: Half-width [m] of the square about the leader the followers are sampled in.
SPREAD_M = 14.0


@dataclass(frozen=True)
class BarrierCheck:
    """The two claims for one pair on sampled states (module docstring).

    Parameters
    ----------
    pair : tuple of int
        The two vehicles (smaller id first).
    mode : str
        The loop's safety mode ("cbf" or "off").
    n : int
        States sampled.
    rate : RateCheck
        Claim 1: the analytic psi_1_dot against the central difference along the flow.
    n_feasible : int
        States where no follower's program is infeasible (all of them with the filter off).
    holds_fraction : float
        Fraction of those where (C) holds, psi_1_dot + lambda psi_1 >= -1e-9 (1 + scale), scale
        the largest abs of its three terms.
    worst_margin : float
        The smallest psi_1_dot + lambda psi_1 over those states [m^2/s^2].
    active_fraction : float
        Fraction of all states where some follower's filter changed its command.
    """

    pair: tuple
    mode: str
    n: int
    rate: RateCheck
    n_feasible: int
    holds_fraction: float
    worst_margin: float
    active_fraction: float

    @property
    def passed(self) -> bool:
        """Claim 1 holds and (C) holds on every feasible state."""
        return self.rate.passed and self.holds_fraction == 1.0

    def summary(self) -> str:
        """One line for the book."""
        return (
            f"pair {self.pair}, {self.mode}: rate {'PASS' if self.rate.passed else 'FAIL'} "
            f"(max relative error {self.rate.max_rel_error:.2g}); (C) holds on "
            f"{100 * self.holds_fraction:.2f} % of {self.n_feasible} feasible states "
            f"(worst margin {self.worst_margin:.3g} m^2/s^2); filter active on "
            f"{100 * self.active_fraction:.1f} % of {self.n}"
        )


def barrier_loop(mode: str = "cbf", safety: SafetyFilter | None = None):
    """The thesis scenario's loop the claims are checked on (module docstring).

    Parameters
    ----------
    mode : str
        "cbf" or "off".
    safety : SafetyFilter or None
        The filter's settings (default: the recommended ones); its mode is replaced by ``mode``.
    """
    sf = SafetyFilter() if safety is None else safety
    sf = SafetyFilter(mode, sf.radius_hulls, sf.hull_length, sf.lookahead_hulls, sf.rate)
    return formation_loop(fm.triangle(2, 20.0), paths.make_path("circle", size=50.0), safety=sf)


def sampling_box(loop) -> tuple:
    """(lo, hi) of the states (module docstring).

    Parameters
    ----------
    loop : ClosedLoop
        A loop of :func:`barrier_loop`.
    """
    lo, hi = formation_steps.sampling_box(loop)
    lay = layout(loop)
    s = SPREAD_M
    for k in range(1, lay.n_vehicles):
        o = lay.state_offsets[k]
        lo[o : o + 11] = [-s, -50 - s, -math.pi, 0.5, -0.2, -0.08, -0.04, -0.005, -0.3, -0.02, 0.5]
        hi[o : o + 11] = [s, -50 + s, math.pi, 1.8, 0.2, 0.08, 0.04, 0.005, 0.3, 0.02, 1.8]
    return lo, hi


def check(mode: str = "cbf", n: int = 20_000, seed: int = 0, rtol: float = 1e-4) -> list:
    """Both claims for every pair of :func:`barrier_loop` on n sampled states.

    Parameters
    ----------
    mode : str
        "cbf" (the claims should hold) or "off" (claim 2 should fail on some states).
    n : int
        States sampled (seeded), >= 1.
    seed : int
        Seed of the sample.
    rtol : float
        Tolerance of claim 1's relative error, > 0.

    Returns
    -------
    list of BarrierCheck
        One per pair (0, 1), (0, 2), (1, 2).
    """
    loop = barrier_loop(mode)
    lo, hi = sampling_box(loop)
    X = sample_box(lo, hi, int(n), seed)
    f = loop_field(loop)
    dX = f(0.0, X)
    sig = loop_signals(loop, ("cbf_infeasible", "cbf_active"))(0.0, X)
    feasible = sig["cbf_infeasible"] == 0
    active = float(np.mean(sig["cbf_active"] > 0))
    out = []
    nv = layout(loop).n_vehicles
    for i in range(nv):
        for j in range(i + 1, nv):

            def V(t, Y, i=i, j=j):
                return pair_barrier(loop, i, j, Y)["psi_1"]

            def W(t, Y, i=i, j=j):
                return pair_barrier(loop, i, j, Y, f(t, Y))["psi_1_dot"]

            rate = check_rate(V, W, f, X, rtol=rtol)
            g = pair_barrier(loop, i, j, X, dX)
            mg = g["margin"][feasible]
            ok = mg >= -1e-9 * (1.0 + g["scale"][feasible])
            out.append(
                BarrierCheck(
                    pair=(i, j),
                    mode=mode,
                    n=X.shape[0],
                    rate=rate,
                    n_feasible=int(feasible.sum()),
                    holds_fraction=float(ok.mean()) if ok.size else 1.0,
                    worst_margin=float(mg.min()) if mg.size else math.inf,
                    active_fraction=active,
                )
            )
    return out
