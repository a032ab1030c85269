"""The multi-vehicle loop (auvlib.control.formation.loop), the acceptance scenarios
(auvlib.control.formation.scenarios) and their figures and widget."""

from __future__ import annotations

import math

import numpy as np
import pytest

from auvlib import formation as fm
from auvlib import paths
from auvlib.control import formation as L
from auvlib.control.formation import scenarios as S
from auvlib.control.formation.backstepping import BacksteppingGains
from auvlib.control.formation.vector import H


@pytest.fixture(scope="module")
def acceptance():
    out = {}
    for sc in S.acceptance_scenarios():
        loop, res = S.run_scenario(sc)
        out[sc.name] = (sc, loop, res, S.metrics(loop, res))
    return out


@pytest.mark.parametrize("name", ["thesis", "wedge", "line", "failure"])
def test_acceptance_scenario(acceptance, name):
    sc, loop, res, m = acceptance[name]
    assert not res.diverged
    assert res.t[-1] == pytest.approx(sc.t_final)
    followers = [v for v in m.vehicles if v.role == "follower"]
    assert followers
    for v in followers:
        # formed below 0.5 m within 600 s and held there to the end
        assert v.time_to_form_s is not None and v.time_to_form_s <= S.FORM_WITHIN_S, v
        assert v.formation_error_max_after_formed_m < S.FORM_TOLERANCE_M
        assert v.formation_error_final_m < 0.05
    assert m.min_separation_m >= 5.0 and m.separation_ok
    rud = S.rudder_extremes(res, sc.formation.n_vehicles)
    assert rud["applied"] <= 0.4 + 1e-12


def test_failure_reattaches_up_the_chain_and_the_others_keep_formation(acceptance):
    sc, loop, res, m = acceptance["failure"]
    t_fail = sc.failures[1]
    after = res.t >= t_fail
    assert np.all(res["failed_1"][after] == 1.0) and np.all(res["failed_1"][~after] == 0.0)
    assert np.all(res["leader_3"][~after] == 1.0) and np.all(res["leader_3"][after] == 0.0)
    # the failed vehicle coasts to a stop: thrust and rudder 0
    assert np.all(res["T_1"][after] == 0.0) and np.all(res["delta_r_1"][after] == 0.0)
    assert res["u_1"][-1] < 0.1
    # vehicles 2 and 4 (the other arm) never leave their places; 3 re-forms at the same place
    for k in (2, 4):
        assert res[f"e_{k}"][after].max() < 0.5
    v3 = m.vehicles[3]
    assert t_fail < v3.time_to_form_s < t_fail + 300.0
    assert m.vehicles[1].role == "failed"
    P = sc.formation.shape_offsets()
    j, a, b = sc.formation.effective_slot(3, failed={1})
    assert j == 0 and (a, b) == pytest.approx(tuple(P[3]))


def test_errata_12_printed_angle_leaves_metres_of_error():
    sc = S.thesis_scenario()
    loop = S.build(sc, printed_angle=True)
    res = L.run(loop, L.initial_state(loop), 900.0)
    ok = L.run(S.build(sc), L.initial_state(S.build(sc)), 900.0)
    late = res.t >= 600
    assert min(res[f"e_{k}"][late].min() for k in (1, 2)) > 1.0
    assert min(res[f"e_{k}"][late].mean() for k in (1, 2)) > 5.0
    assert max(ok[f"e_{k}"][late].max() for k in (1, 2)) < 1e-3


def test_errata_12_exactly_as_printed_differs_from_the_hybrid():
    sc = S.thesis_scenario()
    exact = S.build(sc, printed_angle=True, printed_everywhere=True)
    hybrid = S.build(sc, printed_angle=True)
    assert exact.params[H.printed] == 2.0 and hybrid.params[H.printed] == 1.0
    assert exact.spec.printed_everywhere and not hybrid.spec.printed_everywhere
    res = L.run(exact, L.initial_state(exact), 900.0)
    ref = L.run(hybrid, L.initial_state(hybrid), 900.0)
    late = res.t >= 600
    assert not res.diverged
    # exactly as printed, the followers also stay metres off their places, differently
    assert min(res[f"e_{k}"][late].mean() for k in (1, 2)) > 5.0
    assert np.abs(res["e_2"][late] - ref["e_2"][late]).max() > 1.0
    with pytest.raises(ValueError, match="printed_everywhere=True needs printed_angle=True"):
        S.build(sc, printed_everywhere=True)


def test_errata_13_uncancelled_sway_leaves_a_residual_on_the_circle():
    sc = S.thesis_scenario()
    loop = S.build(sc, gains=BacksteppingGains(cancel_sway=False))
    res = L.run(loop, L.initial_state(loop), 900.0)
    late = res.t >= 600
    assert min(res[f"e_{k}"][late].min() for k in (1, 2)) > 1.0


def test_full_model_still_forms_within_tolerance():
    sc = S.thesis_scenario()
    loop, res = S.run_scenario(sc, follower_model="full")
    late = res.t >= 600
    assert not res.diverged
    assert max(res[f"e_{k}"][late].max() for k in (1, 2)) < 0.5


def test_layout_round_trip_and_initial_state():
    form = fm.wedge(4, 20.0)
    path = paths.Circle(radius=80.0)
    loop = L.formation_loop(form, path, failures={2: 100.0})
    lay = L.layout(loop)
    assert lay.n_vehicles == 5 and lay.local_leaders == (0, 0, 1, 2)
    assert lay.failure_times[2] == 100.0 and np.isinf(lay.failure_times[1])
    assert np.allclose(lay.formation.shape_offsets(), form.shape_offsets())
    assert lay.clearance == pytest.approx(0.8 * form.min_slot_distance())
    x0 = L.initial_state(loop)
    assert x0.shape == (loop.nx,)
    # followers start on their places, filters at rest
    P = form.slot_points(*x0[:3])
    for k in range(1, 5):
        o = lay.state_offsets[k]
        assert x0[o : o + 2] == pytest.approx(P[k])
        assert x0[o + 6] == x0[o + 5] and x0[o + 10] == x0[o + 3]
    X = L.scattered_start(loop, seed=3, n_runs=4)
    assert X.shape == (4, loop.nx)
    assert np.array_equal(X, L.scattered_start(loop, seed=3, n_runs=4))


def test_scattered_start_assignment_does_not_cross_paths():
    form = fm.line_abreast(5, 20.0)
    loop = L.formation_loop(form, paths.Line((0.0, 0.0), 0.0))
    lay = L.layout(loop)
    X = L.scattered_start(loop, seed=9, n_runs=30)
    places = form.slot_points(*L.default_leader_state(loop)[:3])[1:]
    for x in X:
        starts = np.array([x[lay.state_offsets[k] : lay.state_offsets[k] + 2] for k in range(1, 6)])
        for i in range(5):
            for j in range(i + 1, 5):
                assert not _segments_cross(starts[i], places[i], starts[j], places[j])


def _segments_cross(p1, q1, p2, q2):
    def orient(a, b, c):
        return np.sign((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]))

    return (orient(p1, q1, p2) != orient(p1, q1, q2)) and (orient(p2, q2, p1) != orient(p2, q2, q1))


def test_avoidance_is_silent_in_formation_and_acts_in_a_conflict():
    sc = S.scenario("wedge")
    loop = S.build(sc)
    res = L.run(loop, L.initial_state(loop), 200.0)
    assert max(np.max(res[f"nu_{k}"]) for k in range(1, 5)) < 0.01  # [m/s], negligible
    # a crossing: follower 1 starts 28 m ahead-starboard of the leader, heading across its track
    form = fm.Formation((fm.Slot(1, 0, 30.0, math.pi / 2),))
    path = paths.Line((0.0, 0.0), 0.0)
    for on in (True, False):
        lp = L.formation_loop(form, path, avoidance=L.Avoidance(enabled=on))
        F = np.array([[20.0, -20.0, math.pi / 2, 0.5, 0.0, 0.0]])
        r = L.run(lp, L.initial_state(lp, None, F), 120.0)
        if on:
            assert r["min_separation"].min() >= 5.0 and r["nu_1"].max() > 0.1
        else:
            assert r["min_separation"].min() < 5.0


def test_virtual_leader_moves_exactly_along_its_path():
    form = fm.triangle(2, 20.0)
    path = paths.Circle(radius=60.0)
    loop = L.formation_loop(form, path, leader="virtual", leader_speed=0.8)
    res = L.run(loop, L.initial_state(loop), 300.0)
    assert np.allclose(np.hypot(res["x_0"], res["y_0"]), 60.0, atol=1e-6)
    assert res["s_0"][-1] == pytest.approx(0.8 * 300.0, rel=1e-9)


@pytest.mark.parametrize(
    "kw, match",
    [
        ({"law": "pid"}, "law must be one of"),
        ({"leader": "ghost"}, "leader must be one of"),
        ({"follower_model": "cfd"}, "follower_model must be one of"),
        ({"failures": {0: 10.0}}, "follower id"),
        ({"failures": {1: -1.0}}, r"failures: time must be in \[0, inf\) s"),
        ({"leader": "virtual", "leader_speed": 5.0}, "leader_speed"),
    ],
)
def test_bad_loop_arguments_name_the_parameter(kw, match):
    kw = {"law": "backstepping", **kw}
    law = kw.pop("law")
    with pytest.raises(ValueError, match=match):
        L.formation_loop(fm.triangle(2, 20.0), paths.Circle(radius=50.0), law, **kw)


@pytest.mark.parametrize(
    "kw, match",
    [
        ({"failures": [(1, 2.0)]}, "failures must be a dict"),
        ({"failures": {1.0: 2.0}}, "follower id must be an integer"),
        ({"gains": "fast"}, "gains must be a BacksteppingGains"),
        ({"printed_angle": 1}, "printed_angle must be True or False"),
    ],
)
def test_wrong_kinds_of_loop_arguments_are_type_errors(kw, match):
    with pytest.raises(TypeError, match=match):
        L.formation_loop(fm.triangle(2, 20.0), paths.Circle(radius=50.0), **kw)


def test_spacing_below_the_clearance_is_refused():
    with pytest.raises(ValueError, match="spacing too small"):
        L.formation_loop(fm.triangle(2, 5.0), paths.Circle(radius=50.0))
    L.formation_loop(fm.triangle(2, 5.0), paths.Circle(), avoidance=L.Avoidance(enabled=False))
    with pytest.raises(ValueError, match=r"clearance must be in \(5, inf\) m"):
        L.Avoidance(clearance=4.0)


def test_track_feeds_the_law_independent_metrics(acceptance):
    sc, loop, res, m = acceptance["thesis"]
    tr = L.track(res, loop)
    assert tr.n_vehicles == 3 and not tr.has_desired(0) and tr.has_desired(2)
    e = np.hypot(*(tr.xy[1] - tr.desired[1]).T)
    assert np.allclose(e, res["e_1"])
    with pytest.raises(ValueError, match="single-run"):
        L.track(L.run(loop, L.scattered_start(loop, n_runs=2), 10.0), loop)


def test_batch_of_starts_runs_in_one_call():
    sc = S.thesis_scenario()
    loop = S.build(sc)
    X = L.scattered_start(loop, seed=0, n_runs=8)
    res = L.run(loop, X, 600.0)
    assert res.states.shape[0] == 8 and not res.diverged
    assert np.all(res["e_1"][:, -1] < 0.5)


def test_steady_place_speeds_quantify_table_44s_bound():
    v = S.steady_place_speeds(S.thesis_scenario().formation, 50.0)
    assert v[0] == 1.0
    # the outer follower of the 20 m triangle on R = 50 m must fly 1.25 m/s > 1.1
    assert v.max() == pytest.approx(math.hypot(50.0 + 10.0, 20 * math.cos(math.pi / 6)) / 50.0)
    assert v.max() > 1.1


def test_dashboard_and_widget_figures():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from auvlib.viz import formation as vf
    from auvlib.widgets import formation as wf

    sc = S.scenario("failure")
    loop, res = S.run_scenario(sc, t_final=450.0)
    fig = vf.dashboard(res, loop, title="failure")
    assert len(fig.axes) == 5
    fig2, ax = vf.plot_relative(res, loop)
    assert ax.get_xlabel().startswith("starboard")
    plt.close("all")
    out = wf.simulate_settings(wf.Settings(spacing=5.0))
    assert out.error and "spacing too small" in out.error
    fig3 = wf.settings_figure(wf.Settings(shape="column", n_followers=2, t_final=100.0))
    assert fig3.axes
    plt.close("all")
    with pytest.raises(ValueError, match="theta_delta_deg"):
        wf.Settings(theta_delta_deg=200.0)
