"""The physics and consistency checks of the 6-DOF model, as functions the chapter and the tests
call (each returns numbers; what they must be is stated, and asserted, where they are used).

- :func:`matrix_form_error`: the compiled kernel (A.4)-(A.10) term by term against the numpy
  matrix form M nu_dot + C(nu) nu + D(nu) nu + g(eta) = tau, on random states and inputs;
- :func:`planar_equivalence`: with heave, roll and pitch locked, the 6-DOF model against chapter
  3's 3-DOF model (3.1)-(3.4) with the same coefficients;
- :func:`energy_rate_check`: along the zero-input flow, dE/dt = -nu^T D(nu) nu (C
  skew-symmetric, g conservative), numerically;
- :func:`dissipation_sample`: the sign of nu^T D(nu) nu on random velocities;
- :func:`energy_along_runs`: the total mechanical energy along zero-input runs from random
  initial states, neutrally buoyant;
- :func:`straight_running_poles`: the open-loop stability of straight running.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .. import validate
from ..lyapunov import RateCheck, check_rate, loop_field
from ..open_loop import open_loop
from ..sim import simulate
from . import energy, model
from .open_loop import open_loop6
from .params import SixDofParams

__all__ = [
    "random_states",
    "matrix_form_error",
    "PlanarComparison",
    "planar_equivalence",
    "energy_rate_check",
    "dissipation_sample",
    "EnergyRuns",
    "energy_along_runs",
    "straight_running",
    "straight_running_poles",
]

#: Half-widths of the random states: position [m], phi, theta, psi [rad], u range [m/s], v, w
#: [m/s], p, q, r [rad/s].
_HALF = np.array([50.0, 50.0, 20.0, 0.5, 0.5, np.pi, 0.0, 0.3, 0.3, 0.5, 0.2, 0.2])


def random_states(n: int, seed: int = 0, u_range=(0.3, 2.0), depth: float = 10.0) -> np.ndarray:
    """n seeded random 12-states: positions within 50 m and 20 m of ``depth``, abs(phi),
    abs(theta) <= 0.5 rad, any heading, u in ``u_range``, abs(v), abs(w) <= 0.3 m/s,
    abs(p) <= 0.5, abs(q), abs(r) <= 0.2 rad/s.

    Parameters
    ----------
    n : int
        Number of states, >= 1.
    seed : int
        Seed.
    u_range : tuple of float
        (lo, hi) of the surge speed [m/s].
    depth : float
        Centre of the depth range [m].

    Returns
    -------
    numpy.ndarray
        (n, 12).
    """
    n = validate.integer("n", n, 1, 10**7)
    lo, hi = (validate.real("u_range", u, -15, 15, unit="m/s") for u in u_range)
    if not hi >= lo:
        raise ValueError(f"u_range must be (lo, hi) with hi >= lo, got {u_range!r}")
    rng = np.random.default_rng(seed)
    X = (2.0 * rng.random((n, 12)) - 1.0) * _HALF
    X[:, 2] += depth
    X[:, 6] = lo + (hi - lo) * rng.random(n)
    return X


def matrix_form_error(params: SixDofParams, n: int = 1000, seed: int = 0, locks=()) -> float:
    """Largest relative difference between the compiled kernel and the matrix form.

    States from :func:`random_states` (u in [-2, 2] m/s), inputs uniform within the vehicle's
    limits; the measure is abs(a - b) / (abs(a) + abs(b) + 1e-12) over all 12 derivatives.

    Parameters
    ----------
    params : SixDofParams
        The vehicle.
    n : int
        Number of random states.
    seed : int
        Seed.
    locks : sequence of str
        Locked degrees of freedom.

    Returns
    -------
    float
        Round-off (about 1e-12) when the two agree.
    """
    rng = np.random.default_rng(seed + 1)
    X = random_states(n, seed, u_range=(-2.0, 2.0))
    d = params
    worst = 0.0
    p = model.plant_parameters(d, locks)
    dx = np.empty(12)
    for x in X:
        T = rng.uniform(d.thrust_min, d.thrust_max)
        dr = rng.uniform(-d.rudder_max, d.rudder_max)
        ds = rng.uniform(-d.stern_max, d.stern_max)
        model.plant_rhs(x, T, dr, ds, p, 0, dx)
        ref = model.state_derivative_matrix_form(x, T, dr, ds, d, locks)
        worst = max(worst, float(np.max(np.abs(dx - ref) / (np.abs(dx) + np.abs(ref) + 1e-12))))
    return worst


@dataclass(frozen=True)
class PlanarComparison:
    """The 6-DOF model with heave, roll and pitch locked against the 3-DOF model.

    Attributes
    ----------
    max_difference : dict
        State name (x, y, psi, u, v, r) -> largest absolute difference over the run [SI].
    locked_motion : float
        Largest abs(w), abs(p), abs(q), abs(phi), abs(theta) and depth change of the locked run.
    six : SimResult
        The 6-DOF run.
    three : SimResult
        The 3-DOF run.
    rtol : float
        The integrators' relative tolerance.
    """

    max_difference: dict
    locked_motion: float
    six: object
    three: object
    rtol: float


def planar_equivalence(
    params: SixDofParams,
    thrust: float,
    rudder: float,
    t_final: float = 600.0,
    u0: float = 0.5,
    rtol: float = 1e-9,
) -> PlanarComparison:
    """Fly the 6-DOF model with heave, roll and pitch locked and chapter 3's model with the
    vehicle's horizontal-plane coefficients (:meth:`SixDofParams.planar`), same inputs.

    Parameters
    ----------
    params : SixDofParams
        The vehicle; its horizontal plane must be chapter 3's kind (strict planar()).
    thrust : float
        Thrust [N].
    rudder : float
        Rudder [rad].
    t_final : float
        Run length [s].
    u0 : float
        Initial surge speed [m/s] (everything else at rest, level, heading 0).
    rtol : float
        Relative tolerance of both integrators (atol = rtol / 100).

    Returns
    -------
    PlanarComparison
        The differences are of the order of the integrator tolerance when the models agree.
    """
    planar = params.planar(strict=True)
    from ..models import ActuatorLimits

    limits = ActuatorLimits(params.rudder_max, params.thrust_min, params.thrust_max)
    kw = {"rtol": rtol, "atol": rtol * 1e-2}
    six = simulate(
        open_loop6(thrust, rudder, 0.0, params, locks=("heave", "roll", "pitch")),
        np.array([0, 0, 10.0, 0, 0, 0, u0, 0, 0, 0, 0, 0]),
        t_final,
        **kw,
    )
    three = simulate(open_loop(thrust, rudder, planar, limits), [0, 0, 0, u0, 0, 0], t_final, **kw)
    diff = {k: float(np.max(np.abs(six[k] - three[k]))) for k in ("x", "y", "psi", "u", "v", "r")}
    locked = max(float(np.max(np.abs(six[k]))) for k in ("w", "p", "q", "phi", "theta"))
    locked = max(locked, float(np.max(np.abs(six["z"] - 10.0))))
    return PlanarComparison(diff, locked, six, three, rtol)


def energy_rate_check(params: SixDofParams, n: int = 20000, seed: int = 0) -> RateCheck:
    """dE/dt along the zero-input 6-DOF flow against -nu^T D(nu) nu, on random states.

    The numerical rate is the central difference of :func:`auvlib.sixdof.energy.mechanical_energy`
    along the compiled vector field (:func:`auvlib.lyapunov.check_rate`); the claim is the
    matrix form's -:func:`auvlib.sixdof.energy.dissipated_power`. Passing means C(nu) does no
    work and g(eta) is the gradient of the potential, for any u.

    Parameters
    ----------
    params : SixDofParams
        The vehicle (any buoyancy: U contains (B - W) z).
    n : int
        Number of random states.
    seed : int
        Seed.

    Returns
    -------
    RateCheck
    """
    loop = open_loop6(0.0, 0.0, 0.0, params)
    X = random_states(n, seed, u_range=(-2.0, 2.0))

    def E(t, X):
        return energy.mechanical_energy(X, params)

    def W(t, X):
        return -energy.dissipated_power(X[:, model.NU], params)

    return check_rate(E, W, loop_field(loop), X, rtol=1e-5)


def dissipation_sample(params: SixDofParams, n: int = 100000, seed: int = 0, u_range=(0.0, 2.0)):
    """The smallest nu^T D(nu) nu [W] over random velocities, and the fraction that are >= 0.

    Velocities as in :func:`random_states` (v, w within 0.3 m/s, p within 0.5, q, r within
    0.2 rad/s), u in ``u_range``.

    Parameters
    ----------
    params : SixDofParams
        The vehicle.
    n : int
        Number of velocities.
    seed : int
        Seed.
    u_range : tuple of float
        (lo, hi) of u [m/s].

    Returns
    -------
    tuple
        (min power [W], fraction >= 0, the velocity of the minimum (6,)).
    """
    nu = random_states(n, seed, u_range)[:, model.NU]
    P = energy.dissipated_power(nu, params)
    i = int(np.argmin(P))
    return float(P[i]), float(np.mean(P >= 0.0)), nu[i]


@dataclass(frozen=True)
class EnergyRuns:
    """Mechanical energy along zero-input runs.

    Attributes
    ----------
    t : numpy.ndarray
        (nt,) sample times [s].
    energy : numpy.ndarray
        (n, nt) E [J] of each run.
    u : numpy.ndarray
        (n, nt) surge speed [m/s].
    max_rise : float
        Largest E[k+1] - E[k] between samples where u >= 0 at both, relative to E at t = 0
        (<= integrator tolerance when E never increases in forward flight).
    max_rise_any : float
        The same over all samples (u < 0 included).
    min_u : float
        Smallest u reached [m/s].
    """

    t: np.ndarray
    energy: np.ndarray
    u: np.ndarray
    max_rise: float
    max_rise_any: float
    min_u: float


def energy_along_runs(
    params: SixDofParams,
    n: int = 50,
    t_final: float = 120.0,
    seed: int = 0,
    rtol: float = 1e-10,
) -> EnergyRuns:
    """Zero-input runs of the neutrally buoyant vehicle from random initial states
    (:func:`random_states`, u in [0.3, 2] m/s), with their total mechanical energy.

    Parameters
    ----------
    params : SixDofParams
        The vehicle; it is made neutrally buoyant here (:meth:`SixDofParams.neutral`).
    n : int
        Number of runs.
    t_final : float
        Run length [s].
    seed : int
        Seed of the initial states.
    rtol : float
        Relative tolerance of the integrator (atol = rtol / 100).

    Returns
    -------
    EnergyRuns
    """
    d = params.neutral()
    X0 = random_states(n, seed, u_range=(0.3, 2.0))
    res = simulate(
        open_loop6(0.0, 0.0, 0.0, d), X0, t_final, sample_dt=0.05, rtol=rtol, atol=rtol * 1e-2
    )
    S = res.states if res.batch else res.states[None]
    E = energy.mechanical_energy(S, d)
    u = S[..., 6]
    rise = np.diff(E, axis=1) / np.abs(E[:, :1])
    fwd = (u[:, 1:] >= 0.0) & (u[:, :-1] >= 0.0)
    ok = np.isfinite(rise)
    return EnergyRuns(
        t=res.t,
        energy=E,
        u=u,
        max_rise=float(np.max(np.where(fwd & ok, rise, -np.inf))),
        max_rise_any=float(np.max(np.where(ok, rise, -np.inf))),
        min_u=float(np.nanmin(u)),
    )


def straight_running(params: SixDofParams, thrust: float) -> np.ndarray:
    """The straight, level, zero-fin equilibrium of a neutrally buoyant vehicle at a thrust:
    u = sqrt(T / -X_uu), heeled by the propeller torque to sin(phi) = K_T T / (z_g W - z_b B)
    (the metacentric restoring moment balancing it), everything else zero.

    Parameters
    ----------
    params : SixDofParams
        The vehicle (use :meth:`SixDofParams.neutral`; with B != W there is no level
        equilibrium without the planes).
    thrust : float
        Thrust [N], > 0.

    Returns
    -------
    numpy.ndarray
        (12,) state at 10 m depth, heading 0.

    Raises
    ------
    ValueError
        If the vehicle has no drag (X_uu = 0), no metacentric height to balance the torque, or
        the torque is more than it can balance.
    """
    d = params
    thrust = validate.positive("thrust", thrust, "N")
    if d.X_uu >= 0:
        raise ValueError(f"X_uu must be < 0 for a straight-running speed, got {d.X_uu}")
    k = d.z_g * d.W - d.z_b * d.B
    torque = d.K_T * thrust
    if torque != 0.0 and (k <= 0.0 or abs(torque) > k):
        raise ValueError(
            f"{d.name!r}: the propeller torque {torque:.3g} N m exceeds the roll restoring "
            f"moment {k:.3g} N m per rad"
        )
    x = np.zeros(12)
    x[2] = 10.0
    x[3] = math.asin(torque / k) if torque else 0.0
    x[6] = math.sqrt(thrust / -d.X_uu)
    return x


def straight_running_poles(params: SixDofParams, thrust: float, h: float = 1e-6) -> dict:
    """Eigenvalues of the open-loop 6-DOF model linearised about :func:`straight_running`, by
    central differences of the matrix form, split by plane.

    The positions x, y, z and the heading are left out (nothing depends on them); the rest
    separate, for a vehicle symmetric about its x-z plane with no heel, into the vertical plane
    (u, w, q, theta) and the horizontal-roll plane (v, p, r, phi). With a heel the two couple and
    the split is by the eigenvector's larger share.

    Parameters
    ----------
    params : SixDofParams
        The vehicle (made neutrally buoyant here).
    thrust : float
        Thrust [N].
    h : float
        Difference step.

    Returns
    -------
    dict
        "vertical" and "horizontal" -> arrays of eigenvalues [1/s], and "state" -> the
        equilibrium.
    """
    d = params.neutral()
    x0 = straight_running(d, thrust)
    keep = [3, 4, 6, 7, 8, 9, 10, 11]  # phi, theta, u, v, w, p, q, r
    J = np.empty((8, 8))
    for c, j in enumerate(keep):
        e = np.zeros(12)
        e[j] = h
        f = model.state_derivative_matrix_form(x0 + e, thrust, 0.0, 0.0, d)
        b = model.state_derivative_matrix_form(x0 - e, thrust, 0.0, 0.0, d)
        J[:, c] = (f - b)[keep] / (2 * h)
    lam, vec = np.linalg.eig(J)
    vertical = [1, 2, 4, 6]  # theta, u, w, q in keep's order
    share = np.sum(np.abs(vec[vertical]) ** 2, axis=0) / np.sum(np.abs(vec) ** 2, axis=0)
    return {
        "vertical": np.sort_complex(lam[share >= 0.5]),
        "horizontal": np.sort_complex(lam[share < 0.5]),
        "state": x0,
    }
