"""Tests of auvlib.sixdof.checks: the physics checks give the numbers the chapter reports, and
they can fail."""

from __future__ import annotations

import numpy as np
import pytest

from auvlib.sixdof import checks
from auvlib.sixdof import energy as E
from auvlib.sixdof import model as M
from auvlib.sixdof.vehicles import INFANTE6, REMUS100


def test_random_states():
    X = checks.random_states(500, seed=1, u_range=(0.5, 1.0), depth=20.0)
    assert X.shape == (500, 12)
    assert np.all((X[:, 6] >= 0.5) & (X[:, 6] <= 1.0))
    assert np.all(np.abs(X[:, 2] - 20.0) <= 20.0) and np.all(np.abs(X[:, 4]) <= 0.5)
    assert np.array_equal(X, checks.random_states(500, seed=1, u_range=(0.5, 1.0), depth=20.0))
    with pytest.raises(ValueError, match="u_range"):
        checks.random_states(3, u_range=(1.0, 0.5))


def test_matrix_form_error_detects_a_wrong_coefficient(monkeypatch):
    assert checks.matrix_form_error(REMUS100, 50) < 1e-10
    real = M.damping_matrix

    def wrong(nu, params):  # drop the cross-flow Y_rr
        D = real(nu, params)
        D[1, 5] += params.Y_rr * abs(nu[5])
        return D

    monkeypatch.setattr(M, "damping_matrix", wrong)
    assert checks.matrix_form_error(REMUS100, 50) > 1e-3


@pytest.mark.parametrize("d", [REMUS100, INFANTE6], ids=lambda d: d.name)
def test_energy_balance_holds_to_round_off(d):
    rep = checks.energy_rate_check(d.neutral(), n=5000)
    assert rep.passed and rep.max_rel_error < 1e-5
    # with the buoyancy not neutral the balance still holds: U has (B - W) z
    assert checks.energy_rate_check(d, n=2000).passed


def test_energy_balance_fails_for_a_wrong_potential(monkeypatch):
    monkeypatch.setattr(E, "potential_energy", lambda eta, params: 0.0 * eta[..., 2])
    assert not checks.energy_rate_check(REMUS100, n=500).passed


@pytest.mark.parametrize("d", [REMUS100, INFANTE6], ids=lambda d: d.name)
def test_dissipation_is_nonnegative_in_forward_flight(d):
    lo, frac, _ = checks.dissipation_sample(d, 50000, u_range=(0.0, 2.0))
    assert lo >= 0.0 and frac == 1.0


def test_lift_terms_feed_energy_when_going_astern():
    # INFANTE's lift terms are forward-flight models: with u < 0 they can do positive work
    lo, frac, nu = checks.dissipation_sample(INFANTE6, 50000, u_range=(-2.0, 0.0))
    assert lo < 0.0 and frac < 1.0 and nu[0] < 0.0


@pytest.mark.parametrize("d", [REMUS100, INFANTE6], ids=lambda d: d.name)
def test_energy_never_increases_in_forward_flight(d):
    runs = checks.energy_along_runs(d, n=12, t_final=60.0)
    assert runs.energy.shape == (12, runs.t.size)
    assert runs.max_rise < 1e-7  # the integrator's tolerance, relative to E(0)
    assert np.all(runs.energy[:, -1] < runs.energy[:, 0])


def test_planar_equivalence_needs_a_planar_vehicle():
    with pytest.raises(ValueError, match="horizontal-plane terms"):
        checks.planar_equivalence(REMUS100, 3.86, 0.1, t_final=10.0)
    cmp = checks.planar_equivalence(INFANTE6, 35.4, 0.1, t_final=100.0, rtol=1e-9)
    assert set(cmp.max_difference) == {"x", "y", "psi", "u", "v", "r"}
    assert max(cmp.max_difference.values()) < 1e-4


def test_straight_running_is_an_equilibrium_and_its_poles():
    for d, T in ((REMUS100.neutral(), 3.86), (INFANTE6.neutral(), 35.4)):
        x0 = checks.straight_running(d, T)
        dx = M.state_derivative_matrix_form(x0, T, 0.0, 0.0, d)
        assert np.allclose(dx[2:], 0.0, atol=1e-12) and dx[0] == pytest.approx(x0[6])
        poles = checks.straight_running_poles(d, T)
        assert poles["vertical"].size == poles["horizontal"].size == 4
        # both published models are unstable in yaw and in pitch at cruise
        assert poles["vertical"].real.max() > 0 and poles["horizontal"].real.max() > 0
    # REMUS heels by its propeller torque: -0.543 N m against z_g W = 5.86 N m per rad
    phi = checks.straight_running(REMUS100.neutral(), 3.86)[3]
    assert phi == pytest.approx(np.arcsin(-0.543 / (0.0196 * REMUS100.W)), rel=1e-3)
    with pytest.raises(ValueError, match="exceeds the roll restoring"):
        checks.straight_running(REMUS100.neutral(), 1000.0)
