"""Tests of auvlib.viz.path_following: what each figure draws (data, labels with units, limits),
that a diverged run is drawn up to its divergence without NaN and says so, and the tables."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

from auvlib import paths  # noqa: E402
from auvlib import serret_frenet as sf  # noqa: E402
from auvlib.control import path_following as pf  # noqa: E402
from auvlib.metrics import path_following_metrics  # noqa: E402
from auvlib.models import ActuatorLimits  # noqa: E402
from auvlib.roa import PoseGrid, RegionOfAttraction  # noqa: E402
from auvlib.sim import SimulationDiverged  # noqa: E402
from auvlib.viz import path_following as vpf  # noqa: E402

CIRCLE = paths.Circle(radius=50.0)
START = (0.0, -75.0, 0.0, 0.5, 0.0, 0.0)


@pytest.fixture(scope="module")
def good():
    res = pf.run("corrected", CIRCLE, START, 300.0)
    return res, path_following_metrics(res, CIRCLE)


@pytest.fixture(scope="module")
def bad():
    res = pf.run("thesis", CIRCLE, START, 20.0, limits=ActuatorLimits.unlimited())
    assert res.diverged
    return res


def finite_lines(fig):
    for ax in fig.axes:
        for ln in ax.get_lines():
            xy = np.asarray(ln.get_xydata(), dtype=float)
            assert np.all(np.isfinite(xy)), f"NaN/inf in a line of {ax.get_ylabel()!r}"


def test_dashboard_draws_every_panel_with_units(good):
    res, m = good
    fig = vpf.plot_dashboard(res, CIRCLE, m, limits=ActuatorLimits(), title="a run")
    labels = [ax.get_ylabel() for ax in fig.axes]
    for unit in ("y [m]", "S-F error [m]", "[rad]", "T [N]", "gain [1/s]"):
        assert any(unit in lab for lab in labels), unit
    assert fig.axes[0].get_xlabel() == "x [m]"
    finite_lines(fig)
    d = vpf.DashboardFigure.N_LINKS
    traj = fig.axes[0].get_lines()
    assert len(traj) == 2 + d + 3  # path, vehicle, links, start, heading, S-F point
    # the vehicle line is the run, decimated to at most MAX_POINTS samples
    veh = traj[1].get_xydata()
    assert len(veh) <= vpf.MAX_POINTS + 1
    np.testing.assert_allclose(veh[0], (res["x"][0], res["y"][0]))
    # the S-F point at the end is the path at the final s
    sx, sy = CIRCLE.position(res["s"][-1])
    np.testing.assert_allclose(traj[-1].get_xydata()[0], (sx, sy))
    # rudder limits drawn at +-0.4 rad, and the metrics printed
    dr_ax = fig.axes[4]
    levels = sorted(ln.get_ydata()[0] for ln in dr_ax.get_lines()[-2:])
    np.testing.assert_allclose(levels, [-0.4, 0.4])
    text = "\n".join(t.get_text() for t in fig.axes[1].texts)
    assert f"{m.reaching_time_s:.1f} s" in text and "total variation" in text
    assert fig._suptitle.get_text() == "a run"
    plt.close(fig)


def test_dashboard_of_a_diverged_run_stops_at_the_divergence(bad):
    fig = vpf.plot_dashboard(bad, CIRCLE, path_following_metrics(bad, CIRCLE))
    finite_lines(fig)
    title = fig._suptitle
    assert "diverged at t = " in title.get_text() and title.get_color() == "C3"
    t_end = fig.axes[2].get_lines()[0].get_xdata()[-1]
    assert t_end == pytest.approx(bad.t[-1]) and t_end < 20.0
    assert "never" in fig.axes[1].texts[0].get_text()
    plt.close(fig)


def test_unlimited_actuators_are_not_framed(bad):
    fig = vpf.plot_dashboard(bad, CIRCLE, limits=ActuatorLimits.unlimited())
    lo, hi = fig.axes[5].get_ylim()  # thrust axis: the 1e12 N "limit" is not in the frame
    assert hi < 1e7
    plt.close(fig)


def test_dashboard_figure_updates_in_place_outside_pyplot(good, bad):
    before = plt.get_fignums()
    d = vpf.DashboardFigure(pyplot=False)
    assert plt.get_fignums() == before
    d.update(good[0], CIRCLE, good[1])
    png1 = d.png()
    n1 = len(d.series["x_e"].get_xdata())
    d.update(bad, CIRCLE)
    png2 = d.png()
    assert png1.startswith(b"\x89PNG") and png1 != png2
    assert len(d.series["x_e"].get_xdata()) != n1
    assert "diverged" in d.title.get_text()


class Stub:
    def __init__(self, *divs):
        self.divergences = list(divs)
        self.diverged = bool(divs)


@pytest.mark.parametrize(
    ("reason", "short", "long"),
    [
        ("exceeded its bound", "K_r beyond its bound, t = 41.9 s", "diverged at t = 41.9 s: K_r ="),
        ("became non-finite", "K_r non-finite, t = 41.9 s", "diverged at t = 41.9 s: K_r ="),
        (
            "made the step size underflow (the solution is blowing up)",
            "step size underflow, t = 41.9 s",
            "stopped at t = 41.9 s: the integrator made the step size underflow",
        ),
        (
            "needed more steps than max_steps (the solution is blowing up or stiff)",
            "step budget exhausted, t = 41.9 s",
            "stopped at t = 41.9 s: the integrator needed more steps",
        ),
    ],
)
def test_divergence_texts(reason, short, long):
    late = SimulationDiverged(50.0, "x", 1.0, 10.0, reason=reason)
    first = SimulationDiverged(41.9, "K_r", 2e6, 1e6, reason=reason)
    s = Stub(late, first)
    assert vpf.divergence_short(s) == short
    assert vpf.divergence_text(s).startswith(long)
    assert vpf.divergence_short(Stub()) is None and vpf.divergence_text(Stub()) is None


def test_beta_plot_crosses_zero_where_the_library_says():
    ax = vpf.plot_beta_coefficient()
    line = ax.get_lines()[0]
    deg, beta = line.get_xdata(), line.get_ydata()
    pos = deg > 0
    k = np.flatnonzero(np.diff(np.sign(beta[pos])))[0]
    crossing = deg[pos][k]
    z = np.rad2deg(sf.beta_coefficient_zero_sideslip())
    assert abs(crossing - z) < 0.5 and 39.0 < z < 40.5
    assert ax.get_xlabel().endswith("[deg]")
    assert any("39.8" in t.get_text() for t in ax.texts)
    plt.close(ax.figure)


def test_bode_plot_shows_slopes_of_a_second_and_a_first_derivative():
    axes = vpf.plot_bode_339()
    mag = {ln.get_label(): ln for ln in axes[0].get_lines() if not ln.get_label().startswith("_")}
    assert len(mag) == 4

    def slope(label):  # dB per decade between 0.01 and 0.1 rad/s
        ln = mag[label]
        w, db = ln.get_xdata(), ln.get_ydata()
        return (np.interp(-1, np.log10(w), db) - np.interp(-2, np.log10(w), db)) / 1.0

    printed = next(k for k in mag if k.startswith("(3.39)"))
    diff = next(k for k in mag if k.startswith("filtered"))
    assert slope(printed) == pytest.approx(40.0, abs=0.1)
    assert slope(diff) == pytest.approx(20.0, abs=0.1)
    assert axes[1].get_ylabel() == "phase [deg]" and "rad/s" in axes[1].get_xlabel()
    plt.close(axes[0].figure)
    with pytest.raises(ValueError, match="omega_c"):
        vpf.plot_bode_339(0.0)


def test_printed_commands_mark_the_divergence(bad):
    axes = vpf.plot_printed_commands({"as printed": bad})
    assert axes[0].get_yscale() == "log" and axes[1].get_ylabel().endswith("[N]")
    cross = [ln for ln in axes[0].get_lines() if ln.get_marker() == "x"]
    assert len(cross) == 1 and cross[0].get_xdata()[0] == pytest.approx(bad.t[-1])
    plt.close(axes[0].figure)


def fake_roa(law, times, diverged=None, stopped=None):
    g = PoseGrid(np.array([-50.0, 50.0]), np.array([-50.0, 50.0]), np.array([-1.0, 1.0]))
    times = np.asarray(times, dtype=float).reshape(g.shape)
    z = np.zeros(g.shape, dtype=bool)
    dv = z if diverged is None else np.asarray(diverged).reshape(g.shape)
    st = z if stopped is None else np.asarray(stopped).reshape(g.shape)
    return RegionOfAttraction(law, g, times, dv, st, 600.0, 0.1)


def test_roa_map_colours_worst_time_and_marks_failures():
    a = fake_roa("corrected", [100, 120, 90, 95, 200, 210, 80, 85])
    b = fake_roa(
        "baseline",
        [np.inf, 100, 90, 95, np.inf, np.inf, 80, 85],
        diverged=[1, 0, 0, 0, 0, 0, 0, 0],
        stopped=[0, 0, 0, 0, 1, 0, 0, 0],
    )
    fig = vpf.plot_roa([a, b], CIRCLE)
    mesh = fig.axes[0].collections[0]
    np.testing.assert_allclose(
        np.ma.getdata(mesh.get_array()).reshape(2, 2).T, [[120, 95], [210, 85]]
    )
    worst_b = fig.axes[1].collections[0].get_array()
    assert np.ma.count_masked(worst_b) == 2  # never-reached cells are masked (grey)
    markers = {ln.get_marker() for ln in fig.axes[1].get_lines()}
    assert {"x", "+"} <= markers
    assert "62.5 % of 8 runs reach" in fig.axes[1].get_title()
    assert any("reaching time" in ax.get_ylabel() for ax in fig.axes)
    plt.close(fig)
    with pytest.raises(ValueError, match="results"):
        vpf.plot_roa([], CIRCLE)


def test_markdown_table_and_metrics_lines(good):
    md = vpf.markdown_table(["a", "b"], [[1, 2], ["x", "y"]])
    assert md.splitlines() == ["| a | b |", "|---|---|", "| 1 | 2 |", "| x | y |"]
    with pytest.raises(ValueError, match="rows"):
        vpf.markdown_table(["a", "b"], [[1]])
    lines = vpf.metrics_lines(good[1])
    assert lines[0].startswith("reaching time (0.1 m): ") and lines[0].endswith(" s")
    assert any(ln.startswith("thrust: [") and ln.endswith("] N") for ln in lines)


def test_message_figure():
    fig = vpf.message_figure("theta_a must be in (0, pi/2] rad", title="Invalid")
    assert fig.axes[0].texts[0].get_text().startswith("theta_a")
    plt.close(fig)


def _cmap(law, outcome):
    from auvlib.guidance_study import ConvergenceMap

    out = np.asarray(outcome)
    tr = np.where(out == 0, 100.0, np.inf)
    kd, tau = np.array([0.05, 0.1]), np.array([0.0, 10.0, 50.0])
    return ConvergenceMap(
        law, "circle R=50 outside", "rudder 0.4 rad", 0.785, kd, tau, out, tr, 600.0
    )


def test_convergence_map_draws_one_panel_per_law_and_labels_converged_cells():
    maps = [_cmap("corrected", [[0, 0, 0], [0, 1, 2]]), _cmap("baseline", [[2, 2, 3], [4, 4, 0]])]
    fig = vpf.plot_convergence_map(maps, ncols=3)
    panels = [a for a in fig.axes if a.axison]
    assert len(panels) == 2
    assert panels[0].get_title().startswith("corrected\n67 % of cells converge")
    # a reaching-time label in every converged cell, none elsewhere
    assert [len(a.texts) for a in panels] == [4, 1]
    assert "rudder 0.4 rad" in fig._suptitle.get_text() and "45 deg" in fig._suptitle.get_text()
    assert len(fig.legends[0].get_texts()) == 5
    plt.close(fig)
    with pytest.raises(ValueError, match="at least one"):
        vpf.plot_convergence_map([])
    with pytest.raises(ValueError, match="ncols"):
        vpf.plot_convergence_map(maps, ncols=0)
