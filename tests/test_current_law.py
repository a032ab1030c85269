"""The corrected-current law (auvlib.control.current_law): the issue's targets under a constant
0.2 m/s current in any direction, the estimate converging to the true current, the rudder
inside its limit by construction, and no chatter from a start opposite to the path."""

import math

import numpy as np
import pytest

from auvlib import models
from auvlib.control import path_following as pf
from auvlib.metrics import path_following_metrics

SCENARIOS = pf.acceptance_scenarios()
DIRECTIONS = [k * math.pi / 2 + math.pi / 4 * (k % 2) for k in range(4)]  # 0, 135, 180, 315 deg


def _run(sc, current, t_final=1000.0):
    res = pf.run("corrected-current", sc.path, sc.plant_state, t_final, current=current)
    return res, path_following_metrics(res, sc.path, 1.0, 0.1)


@pytest.mark.parametrize("sc", SCENARIOS, ids=[s.name for s in SCENARIOS])
def test_steady_cross_track_under_a_current(sc):
    limit = 0.1 if "R=20" in sc.name else 0.05
    for d in DIRECTIONS:
        res, m = _run(sc, models.Current(0.2 * math.cos(d), 0.2 * math.sin(d)))
        assert not res.diverged, (sc.name, d)
        assert m.cross_track_steady_m <= limit, (sc.name, math.degrees(d), m.cross_track_steady_m)
        assert max(-m.rudder_min_rad, m.rudder_max_rad) <= 0.4 + 1e-12


def test_nominal_acceptance_still_holds():
    for sc in SCENARIOS:
        res, m = _run(sc, None)
        assert not res.diverged and m.reaching_time_s is not None, sc.name
        assert m.cross_track_steady_m < 0.05, sc.name


def test_the_estimate_converges_to_the_current():
    sc = SCENARIOS[9]  # the line
    res, _ = _run(sc, models.Current(0.12, -0.15), t_final=1500.0)
    late = res.t > 1200.0
    assert np.max(np.abs(res["V_hat_x"][late] - 0.12)) < 2e-3
    assert np.max(np.abs(res["V_hat_y"][late] + 0.15)) < 2e-3
    assert np.max(np.hypot(res["V_hat_x"], res["V_hat_y"])) <= 0.5 + 1e-9  # the projection


def test_a_start_opposite_to_the_path_does_not_chatter():
    sc = SCENARIOS[8]  # R = 100 m, on the path, heading opposite
    res, m = _run(sc, models.Current(0.0, 0.2))
    assert int(res.n_steps[0]) < 50_000 and m.reaching_time_s is not None


def test_gains_validation():
    with pytest.raises(ValueError, match="gamma must be in"):
        pf.CurrentGains(gamma=0.0)
    with pytest.raises(ValueError, match=r"V_max .*must be in"):
        pf.CurrentGains(V_max=1.0)
    with pytest.raises(TypeError, match="gamma_V must be a real number"):
        pf.CurrentGains(gamma_V="fast")
