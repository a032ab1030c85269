"""Tests of auvlib.guidance_study on tiny cases (one scenario, one or two settings, short runs)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from auvlib import guidance_study as gs
from auvlib.control import path_following as pf
from auvlib.control.guidance import G
from auvlib.models import ActuatorLimits

LIM = {"rudder 0.4 rad": ActuatorLimits()}


@pytest.fixture(scope="module")
def outside50():
    # circle R = 50 m, start 25 m outside heading 0 (the chapter's printed-law scenario)
    return next(s for s in pf.acceptance_scenarios() if s.name == "circle R=50 outside")


def test_settings_are_the_stated_ones():
    assert gs.AGGRESSIVE.theta_a == pytest.approx(math.pi / 4)
    assert (gs.AGGRESSIVE.k_delta, gs.AGGRESSIVE.tau) == (0.1, 10.0)
    assert (gs.GENTLE.k_delta, gs.GENTLE.tau) == (0.05, 50.0)
    assert gs.SLOW.k_delta == 0.02
    assert gs.GENTLE_30.theta_a == pytest.approx(math.pi / 6)
    g = pf.ThesisGains()  # "steep" is the printed law's library default
    assert (gs.STEEP.theta_a, gs.STEEP.k_delta, gs.STEEP.tau) == (g.theta_a, g.k_delta, g.tau)
    assert gs.AGGRESSIVE.text == "theta_a = 45 deg, k_delta = 0.1 1/m, tau = 10 s"


@pytest.mark.parametrize(
    "kw, exc",
    [
        ({"theta_a": 0.0}, ValueError),
        ({"theta_a": 2.0}, ValueError),
        ({"k_delta": 0.0}, ValueError),
        ({"tau": -1.0}, ValueError),
        ({"k_delta": "fast"}, TypeError),
        ({"name": 3}, TypeError),
    ],
)
def test_setting_rejects_bad_input(kw, exc):
    args = {"name": "x", "theta_a": 0.5, "k_delta": 0.1, "tau": 0.0} | kw
    with pytest.raises(exc):
        gs.GuidanceSetting(**args)


def test_study_laws_and_initial_gains():
    laws = gs.study_laws()
    assert [law.label for law in laws][-2:] == ["baseline", "corrected"]
    assert len(laws) == len(gs.PRINTED_FIX_SETS) + 2
    assert laws[0].fixes == () and laws[5].fixes == ("F3", "F5_F6", "gain_law")
    assert gs.initial_gains("thesis") == (0.0, 0.0, 0.0, 0.0)  # sec. 3.7's zeros
    assert all(k > 0 for k in gs.initial_gains("corrected"))
    with pytest.raises(ValueError, match="printed"):
        gs.study_laws(["F4"])
    with pytest.raises(ValueError, match="printed law only"):
        gs.StudyLaw("x", "corrected", ("F3",))
    with pytest.raises(ValueError, match="fixes"):
        gs.StudyLaw("x", "thesis", ("F9",))
    with pytest.raises(TypeError):
        gs.StudyLaw("x", "thesis", "F3")


def test_build_loop_writes_the_guidance(outside50):
    for law in gs.study_laws(["as printed"]):
        loop = gs.build_loop(law, gs.GENTLE, outside50.path, ActuatorLimits())
        assert loop.params[G.k_delta] == 0.05
        assert loop.params[G.tau] == 50.0  # the baseline's too (its gains have no ramp)
        assert loop.params[G.theta_a] == pytest.approx(math.pi / 4)
    with pytest.raises(TypeError, match="StudyLaw"):
        gs.build_loop("corrected", gs.GENTLE, outside50.path, ActuatorLimits())
    with pytest.raises(TypeError, match="GuidanceSetting"):
        gs.build_loop(gs.study_laws([])[1], (0.7, 0.1, 0.0), outside50.path, ActuatorLimits())


def test_corrected_converges_printed_does_not(outside50):
    laws = [gs.study_laws(["as printed"])[0], gs.study_laws([])[1]]
    rows = gs.run_study(laws, [gs.AGGRESSIVE], [outside50], LIM, t_final=300.0)
    printed, corrected = rows
    assert printed.law == "printed, as printed" and printed.outcome in ("diverges", "stopped")
    assert printed.reaching_time_s is None and printed.steady_error_m is None
    assert corrected.outcome == "converges"
    assert 80.0 < corrected.reaching_time_s < 130.0  # measured: 100 s
    assert corrected.reaching_time_1m_s < corrected.reaching_time_s
    assert corrected.steady_error_m < 1e-3
    assert 0.3 < corrected.peak_rudder_rad <= 0.4 + 1e-12


def test_baseline_depends_on_the_guidance(outside50):
    rows = gs.run_study(
        [gs.StudyLaw("baseline", "baseline")],
        [gs.AGGRESSIVE, gs.GENTLE],
        [outside50],
        LIM,
        t_final=400.0,
    )
    aggressive, gentle = rows
    assert aggressive.outcome == "bounded" and aggressive.steady_error_m > 5.0  # limit cycle
    assert gentle.outcome == "within 1 m" and 0.05 < gentle.steady_error_m < 0.2
    assert gentle.reaching_time_1m_s == pytest.approx(130.0, abs=15.0)
    assert gs.select(rows, setting="gentle") == [gentle]
    assert gs.select(rows, setting=("gentle", "aggressive")) == rows


def test_printed_with_all_fixes_converges_under_gentle_guidance(outside50):
    law = gs.study_laws(["all three"])[0]
    (row,) = gs.run_study([law], [gs.GENTLE], [outside50], LIM, t_final=400.0)
    assert row.outcome == "converges"
    assert row.reaching_time_s == pytest.approx(222.0, abs=20.0)
    assert row.peak_rudder_rad <= 0.4 + 1e-12


def test_convergence_map(outside50):
    m = gs.convergence_map(
        gs.StudyLaw("corrected", "corrected"), outside50, [0.1, 1.0], [0.0], t_final=300.0
    )
    assert m.outcome.shape == (2, 1) and m.limits == "rudder 0.4 rad"
    assert gs.OUTCOMES[m.outcome[0, 0]] == "converges"
    assert m.reaching_time_s[0, 0] == pytest.approx(101.0, abs=10.0)
    # 45 deg at k_delta = 1 1/m asks for more turn than the 0.4 rad rudder gives
    assert gs.OUTCOMES[m.outcome[1, 0]] == "bounded" and np.isinf(m.reaching_time_s[1, 0])
    assert m.fraction_converged == 0.5
    with pytest.raises(ValueError, match="k_delta"):
        gs.convergence_map(gs.StudyLaw("c", "corrected"), outside50, [0.0], [0.0], t_final=10.0)
    with pytest.raises(ValueError, match="non-empty"):
        gs.convergence_map(gs.StudyLaw("c", "corrected"), outside50, [], [0.0], t_final=10.0)


def test_run_study_rejects_bad_input(outside50):
    law = gs.study_laws([])[1]
    with pytest.raises(ValueError, match="at least one"):
        gs.run_study([law], [], [outside50], LIM)
    with pytest.raises(ValueError, match="t_final"):
        gs.run_study([law], [gs.GENTLE], [outside50], LIM, t_final=-1.0)
    with pytest.raises(ValueError, match="max_steps"):
        gs.run_study([law], [gs.GENTLE], [outside50], LIM, max_steps=0)
    with pytest.raises(ValueError, match="unknown field"):
        gs.select([], colour="red")
