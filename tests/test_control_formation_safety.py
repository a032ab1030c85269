"""auvlib.control.formation.safety: the exact box QP, the settings, the filter in the loop, and
the heuristic left exactly as it was on main."""

import math

import numpy as np
import pytest
from scipy.optimize import minimize

from auvlib import formation as fm
from auvlib import paths
from auvlib.control.formation import formation_loop, initial_state, run, scattered_start, track
from auvlib.control.formation.avoidance import Avoidance
from auvlib.control.formation.safety import HULL_LENGTH, SafetyFilter, box_qp
from auvlib.metrics_formation import formation_metrics


def _random_qp(rng, m):
    A = rng.normal(size=(m, 2))
    A /= np.linalg.norm(A, axis=1, keepdims=True)
    b = rng.uniform(-1.0, 0.6, m)
    x0, y0 = rng.uniform(-1.5, 1.5, 2)
    return x0, y0, A, b


def test_box_qp_matches_scipy_on_feasible_programs():
    rng = np.random.default_rng(1)
    n_checked = 0
    for _ in range(300):
        m = int(rng.integers(1, 5))
        x0, y0, A, b = _random_qp(rng, m)
        x, y, feas, worst = box_qp(x0, y0, -0.5, 1.0, -1.0, 1.0, A, b, m)
        cons = [
            {"type": "ineq", "fun": lambda s, a=a, c=c: a @ s - c}
            for a, c in zip(A, b, strict=True)
        ]
        s0 = np.array([x0, y0])
        ref = minimize(
            lambda s, s0=s0: float(np.sum((s - s0) ** 2)),
            [0.25, 0.0],
            bounds=[(-0.5, 1.0), (-1.0, 1.0)],
            constraints=cons,
            method="SLSQP",
            options={"ftol": 1e-12, "maxiter": 500},
        )
        ref_ok = ref.success and np.all(A @ ref.x - b >= -1e-7)
        if feas:
            assert -0.5 <= x <= 1.0 and -1.0 <= y <= 1.0 and worst >= -1e-9
            if ref_ok:
                assert (x - x0) ** 2 + (y - y0) ** 2 <= ref.fun + 1e-7
                n_checked += 1
        else:
            assert not ref_ok  # scipy finds no feasible point either
            assert -0.5 <= x <= 1.0 and -1.0 <= y <= 1.0 and worst < 0
    assert n_checked > 100


def test_box_qp_returns_the_nominal_when_it_is_feasible_and_a_vertex_when_needed():
    A = np.array([[1.0, 0.0], [0.0, 1.0]])
    x, y, feas, _ = box_qp(0.2, 0.3, -1, 1, -1, 1, A, np.array([0.0, 0.0]), 2)
    assert (x, y, feas) == (0.2, 0.3, True)
    x, y, feas, _ = box_qp(-0.5, -0.5, -1, 1, -1, 1, A, np.array([0.1, 0.2]), 2)
    assert feas and math.isclose(x, 0.1) and math.isclose(y, 0.2)
    # infeasible: x >= 0.5 and -x >= 0.5 cannot both hold; the worst margin is -0.5 at best
    A2 = np.array([[1.0, 0.0], [-1.0, 0.0]])
    x, y, feas, worst = box_qp(0.0, 0.0, -1, 1, -1, 1, A2, np.array([0.5, 0.5]), 2)
    assert not feas and math.isclose(worst, -0.5)


def test_settings_are_in_hull_lengths_and_validated():
    sf = SafetyFilter()
    assert sf.mode == "cbf" and HULL_LENGTH == 4.215
    assert math.isclose(sf.radius, 1.2 * 4.215) and sf.radius > HULL_LENGTH
    assert math.isclose(sf.barrier_distance, sf.radius + 2 * 0.25 * 4.215)
    with pytest.raises(ValueError, match="radius_hulls"):
        SafetyFilter(radius_hulls=0.9)
    with pytest.raises(ValueError, match="mode"):
        SafetyFilter("magic")
    with pytest.raises(ValueError, match="rate"):
        SafetyFilter(rate=0.0)
    with pytest.raises(TypeError, match="radius_hulls"):
        SafetyFilter(radius_hulls="1.2")
    with pytest.raises(ValueError, match="safety filter"):
        formation_loop(fm.triangle(2, 7.0), paths.make_path("circle", size=50.0), safety=sf)
    with pytest.raises(TypeError, match="SafetyFilter"):
        formation_loop(fm.triangle(2, 20.0), paths.make_path("circle", size=50.0), safety="cbf")


DIAMOND = (fm.make_formation("diamond", 3, 20.0), paths.make_path("circle", size=60.0))
# Main's default (the heuristic) on this start, computed on main at 29289d7 before the filter
# existed: run(loop, scattered_start(loop, seed=0), 900.0) of the diamond on a 60 m circle.
MAIN_SEED0_MIN_SEPARATION = 3.2919632486496866
MAIN_SEED0_STEPS = 5736


def _run(loop, seed=0, t_final=900.0):
    res = run(loop, scattered_start(loop, seed=seed), t_final)
    return res, formation_metrics(track(res, loop))


@pytest.mark.parametrize("safety", [None, SafetyFilter("heuristic")])
def test_heuristic_is_mains_default_bit_for_bit(safety):
    res, m = _run(formation_loop(*DIAMOND, safety=safety))
    assert m.min_separation_m == MAIN_SEED0_MIN_SEPARATION
    assert int(np.atleast_1d(res.n_steps)[0]) == MAIN_SEED0_STEPS
    assert np.all(res["cbf_active"] == 0) and np.all(res["cbf_infeasible"] == 0)


def test_off_is_the_heuristic_disabled():
    r1, m1 = _run(formation_loop(*DIAMOND, safety=SafetyFilter("off")), t_final=200.0)
    r2, m2 = _run(formation_loop(*DIAMOND, avoidance=Avoidance(enabled=False)), t_final=200.0)
    np.testing.assert_array_equal(r1.states, r2.states)


def test_cbf_keeps_the_radius_on_starts_where_the_heuristic_collides():
    loop = formation_loop(*DIAMOND, safety=SafetyFilter())
    # seed 45: the 0.59 m near-collision with the heuristic
    for seed in (0, 45):
        res, m = _run(loop, seed)
        assert m.min_separation_m >= SafetyFilter().radius
        assert m.formed and np.any(res["cbf_active"] > 0)
        assert int(np.atleast_1d(res.n_steps)[0]) < 20_000
    _, mh = _run(formation_loop(*DIAMOND, safety=SafetyFilter("heuristic")), 45)
    assert mh.min_separation_m < 1.0


def test_filter_is_silent_once_in_formation():
    # started on the places (heading and speed the leader's, not yet turning with it), the
    # nominal's first seconds of acceleration may touch (C); in formation it never acts
    loop = formation_loop(*DIAMOND, safety=SafetyFilter())
    res = run(loop, initial_state(loop), 300.0)
    assert np.any(res["cbf_active"] > 0)  # the first minute of settling
    assert np.all(res["cbf_active"][res.t > 60.0] == 0)
    assert np.all(res["cbf_infeasible"] == 0)
    assert max(np.max(res[f"e_{k}"][res.t > 100.0]) for k in (1, 2, 3)) < 0.5
