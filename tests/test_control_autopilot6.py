"""Tests of auvlib.control.autopilot6: the 6-DOF depth, heading and speed autopilots."""

from __future__ import annotations

import math

import numpy as np
import pytest

from auvlib.control import autopilot6 as A
from auvlib.control import depth_hold6 as DH
from auvlib.sim import SimResult, simulate
from auvlib.sixdof.open_loop import initial_state as plant_state
from auvlib.sixdof.vehicles import INFANTE6, REMUS100, REMUS100_CRUISE_THRUST

CRUISE = {"REMUS 100": 1.54, "INFANTE": 1.0}


def run(d, command, t_final, z0=0.0, model_params=None, gains=None):
    loop = A.autopilot6(d, command, gains, model_params)
    u0 = command.speed if command.speed_mode == "hold" else 0.5
    return simulate(loop, A.initial_state(loop, plant_state(u0, z0)), t_final, sample_dt=0.5)


@pytest.mark.parametrize("d", [REMUS100, INFANTE6], ids=lambda d: d.name)
def test_depth_step_is_held_within_10_cm_with_the_planes_inside_their_limit(d):
    U = CRUISE[d.name]
    res = run(d, A.Command6(depth=20.0, speed=U), 900.0)
    assert not res.diverged
    late = res.t >= 800.0
    assert np.max(np.abs(res["e_z"][late])) < 0.1
    assert np.max(np.abs(res["delta_s"])) < d.stern_max
    assert np.max(np.abs(res["delta_s_cmd"])) < d.stern_max  # never asked beyond the limit
    assert abs(res["u"][-1] - U) < 0.01 * U
    assert np.max(np.abs(res["z4"][late])) < 1e-6  # heading held too


def test_cruise_thrust_settles_at_the_speed_the_axial_drag_gives():
    d = REMUS100.neutral()
    cmd = A.Command6(depth=10.0, speed_mode="thrust", thrust=REMUS100_CRUISE_THRUST)
    res = run(d, cmd, 600.0, z0=10.0)
    u_drag = math.sqrt(REMUS100_CRUISE_THRUST / -d.X_uu)
    assert res["u"][-1] == pytest.approx(u_drag, rel=1e-3)
    assert np.all(res["T"] == REMUS100_CRUISE_THRUST)
    # straight and level: no residual sway, heave, pitch or turn
    assert max(abs(res[k][-1]) for k in ("v", "w", "q", "r", "theta")) < 1e-6


def test_integral_action_removes_the_error_a_model_error_leaves():
    wrong = REMUS100.replace(M_uuds=0.8 * REMUS100.M_uuds, Z_uuds=0.8 * REMUS100.Z_uuds)
    cmd = A.Command6(depth=20.0, speed=1.54)
    no_int = A.AutopilotGains6.for_vehicle(REMUS100, k_I=0.0)
    without = run(REMUS100, cmd, 600.0, model_params=wrong, gains=no_int)
    with_int = run(REMUS100, cmd, 600.0, model_params=wrong)
    assert abs(without["e_z"][-1]) > 0.1 > 1e3 * abs(with_int["e_z"][-1])


def test_a_turning_descent():
    cmd = A.Command6(depth=5.0, depth_rate=0.1, heading_rate=0.05, speed=1.54)
    res = run(REMUS100, cmd, 300.0, z0=5.0)
    late = res.t > 100.0
    assert np.max(np.abs(res["e_z"][late])) < 0.05
    assert np.max(np.abs(res["z4"][late])) < 1e-6
    assert np.gradient(np.unwrap(res["psi"]), res.t)[late].mean() == pytest.approx(0.05, rel=1e-3)


@pytest.mark.parametrize("d", [REMUS100, INFANTE6], ids=lambda d: d.name)
def test_the_equilibrium_is_exponentially_stable(d):
    U = CRUISE[d.name]
    loop = A.autopilot6(d, A.Command6(depth=20.0, speed=U))
    res = simulate(loop, A.initial_state(loop, plant_state(U, 20.0)), 1500.0, sample_dt=5.0)
    lam = A.equilibrium_poles(loop, res.states[-1])
    assert lam.shape == (15,) and np.all(lam.real < 0)


def test_gains_and_command_validation():
    with pytest.raises(ValueError, match="Delta must be"):
        A.AutopilotGains6(Delta=0.0)
    with pytest.raises(TypeError, match="k_q must be a real number"):
        A.AutopilotGains6(k_q="1")
    with pytest.raises(ValueError, match="gamma_max must be in"):
        A.AutopilotGains6(gamma_max=2.0)
    with pytest.raises(ValueError, match="speed_mode must be one of"):
        A.Command6(speed_mode="fast")
    with pytest.raises(ValueError, match="depth must be in"):
        A.Command6(depth=-1.0)
    with pytest.raises(TypeError, match="params must be"):
        A.autopilot6("remus")
    with pytest.raises(ValueError, match="built by"):
        A.initial_state(object(), np.zeros(12))
    # slower vehicles get slower gains, REMUS 100 the defaults
    assert A.AutopilotGains6.for_vehicle(REMUS100) == A.AutopilotGains6()
    g = A.AutopilotGains6.for_vehicle(INFANTE6)
    assert g.k_q < A.AutopilotGains6().k_q and g.Delta > A.AutopilotGains6().Delta
    assert A.GAINS6.pack(g)[A.GAINS6.index.k_I] == g.k_I


def test_initial_state_puts_the_filters_on_the_vehicle():
    loop = A.autopilot6(REMUS100)
    x = A.initial_state(loop, plant_state(1.0, 3.0, 0.7, theta=0.1))
    assert x.shape == (len(A.STATES),)
    assert x[A.STATES.index("theta_c")] == 0.1 and x[A.STATES.index("psi_c")] == 0.7
    assert x[A.STATES.index("xi_z")] == 0.0


def test_depth_hold_under_fixed_thrust_and_rudder():
    loop = DH.depth_hold(REMUS100, [3.86, 3.86], [0.0, 0.1], depth=15.0)
    x0 = DH.hold_initial_state(plant_state(1.5, 15.0))
    res = simulate(loop, x0, 300.0)
    assert res.batch and res.state_names == DH.HOLD_STATES
    assert np.max(np.abs(res["e_z"][:, res.t > 200])) < 0.01
    assert np.all(res["delta_r"][1] == 0.1) and np.all(res["T"] == 3.86)
    assert np.max(np.abs(res["delta_s"])) <= REMUS100.stern_max
    with pytest.raises(ValueError, match=r"shape \(12,\) or \(N, 12\)"):
        DH.hold_initial_state(np.zeros(5))
    with pytest.raises(TypeError, match="params must be"):
        DH.depth_hold(None, 1.0, 0.0)


def test_depth_summary_figures():
    t = np.linspace(0.0, 100.0, 1001)
    z = 10.0 * (1.0 - np.exp(-t / 10.0)) + 0.5 * np.exp(-((t - 40.0) ** 2) / 20.0)
    res = SimResult(
        t=t,
        states=np.stack([z], axis=1),
        _signals={"e_z": z - 10.0, "delta_s": 0.1 * np.cos(t)},
        state_names=("z",),
        signal_names=("e_z", "delta_s"),
        integrator="test",
        options={},
        divergences=[],
        n_valid=np.array([t.size]),
        batch=False,
    )
    s = A.depth_summary(res, 10.0, 0.2)
    assert s["overshoot_m"] == pytest.approx(np.max(z - 10.0))
    assert s["stern_max_abs_rad"] == pytest.approx(0.1) and s["stern_within_limit"]
    assert s["steady_window_s"][1] == 100.0
    after = t >= s["settling_time_s"]
    assert np.all(np.abs(z[after] - 10.0) < 0.1) and not np.all(np.abs(z - 10.0) < 0.1)
    assert not A.depth_summary(res, 10.0, 0.05)["stern_within_limit"]
    res._signals["e_z"] = res._signals["e_z"] + 1.0  # a run that ends 1 m off
    assert A.depth_summary(res, 10.0, 0.2)["settling_time_s"] is None
