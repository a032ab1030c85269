"""Every figure of auvlib.viz is legible where the book shows it: no text under 8 pt.

Each figure is built with data like the book's, then measured by
:func:`auvlib.viz.legibility.legibility` at every resolution the book shows it at: inline in a
notebook (the figure's 100 dpi, cropped to its content), in a precomputed slider gallery (the
dpi the gallery passes) or as animation frames (full figure). The content column is
:data:`auvlib.viz.legibility.COLUMN_PX` = 688 CSS px wide; tests/test_browser.py checks that
number against the built book.

A meta-test keeps the list complete: every public name of every module of ``auvlib.viz`` is
either measured here or listed as not drawing a figure.
"""

from __future__ import annotations

import importlib
import math
import pkgutil

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

import auvlib.viz  # noqa: E402
from auvlib import formation as F  # noqa: E402
from auvlib import fuzzy, paths  # noqa: E402
from auvlib.control import behaviour_based as bb  # noqa: E402
from auvlib.control import formation as FL  # noqa: E402
from auvlib.control import path_following as pf  # noqa: E402
from auvlib.control import virtual_structure as vs  # noqa: E402
from auvlib.hardware import (  # noqa: E402
    battery,
    catalog,
    estimate,
    hydro,
    materials,
    power,
    pressure_hull,
    propulsion,
)
from auvlib.hardware.reference import (  # noqa: E402
    REMUS100_FINS,
    REMUS100_HULL,
    REMUS100_PUBLISHED,
)
from auvlib.metrics import path_following_metrics  # noqa: E402
from auvlib.models import ActuatorLimits  # noqa: E402
from auvlib.open_loop import open_loop  # noqa: E402
from auvlib.roa import PoseGrid, RegionOfAttraction  # noqa: E402
from auvlib.sim import simulate  # noqa: E402
from auvlib.viz import formation as vf  # noqa: E402
from auvlib.viz import fuzzy as vfz  # noqa: E402
from auvlib.viz import hardware as vh  # noqa: E402
from auvlib.viz import literature as vl  # noqa: E402
from auvlib.viz import navigation as vn  # noqa: E402
from auvlib.viz import open_loop as vo  # noqa: E402
from auvlib.viz import path_following as vpf  # noqa: E402
from auvlib.viz import paths as vp  # noqa: E402
from auvlib.viz import scene3d as S  # noqa: E402
from auvlib.viz import sixdof as vs6  # noqa: E402
from auvlib.viz.legibility import COLUMN_PX, MIN_PT, legibility  # noqa: E402

#: How the book shows a figure: (dpi, cropped to its content).
INLINE = (None, True)  # the inline backend saves at the figure's own dpi
GALLERY_HARDWARE = (90, True)  # auvlib.widgets.precomputed.slider_gallery's default
GALLERY_FORMATION = (70, True)  # auvlib.widgets.formation's gallery
GALLERY_DASHBOARD = (70, False)
FUZZY_PNG = (90, True)  # chapter 4b saves the fuzzy figures at 90 dpi
CIRCLE = paths.Circle(radius=50.0)


@pytest.fixture(autouse=True)
def _close():
    yield
    plt.close("all")


@pytest.fixture(scope="module")
def team():
    shape = F.make_formation("triangle", 2, 20.0)
    loop = FL.formation_loop(shape, paths.Circle(radius=80.0))
    res = FL.run(loop, FL.scattered_start(loop, seed=1), 120.0)
    return res, loop


@pytest.fixture(scope="module")
def chapter3():
    start = (0.0, -75.0, 0.0, 0.5, 0.0, 0.0)
    res = pf.run("corrected", CIRCLE, start, 200.0)
    bad = pf.run("thesis", CIRCLE, start, 20.0, limits=ActuatorLimits.unlimited())
    return res, path_following_metrics(res, CIRCLE), bad


@pytest.fixture(scope="module")
def navigation():
    from auvlib.navigation.measurements import sensor_suite
    from auvlib.navigation.monte_carlo import simulate_navigation
    from auvlib.navigation.tracks import make_track

    track = make_track("lawnmower", 600.0, gps_interval_s=300.0, leg_length=200.0)
    return {
        f"{imu} + {dvl}": simulate_navigation(track, sensor_suite(imu, dvl), runs=10, seed=0)
        for imu, dvl in (
            ("Razor 9DOF IMU", "NavQuest DVL"),
            ("Xsens MTi-300 AHRS", "Nortek DVL1000"),
        )
    }


@pytest.fixture(scope="module")
def families(team):
    form = F.triangle(2, 20.0)
    path = paths.Circle(radius=80.0)
    x0 = vs.scattered_plant_states(form, path, seed=1, radius=30.0)
    vloop = vs.virtual_structure(form, path)
    vres = vs.run(vloop, vs.initial_state(vloop, x0), 120.0)
    gains = bb.MotorSchemaGains.table_2_1(20.0)
    bloop = bb.behaviour_based(form, path, gains, bb.BehaviourSettings(seed=0))
    bres = bb.run(bloop, bb.initial_state(bloop, x0), 120.0)
    runs = {
        "leader–follower": vs.tracks(team[0]),
        "virtual structure": vs.tracks(vres),
        "behaviour-based": vs.tracks(bres),
    }
    return runs, path, bres


def _roa(law, times):
    g = PoseGrid(np.array([-50.0, 50.0]), np.array([-50.0, 50.0]), np.array([-1.0, 1.0]))
    times = np.asarray(times, dtype=float).reshape(g.shape)
    z = np.zeros(g.shape, dtype=bool)
    return RegionOfAttraction(law, g, times, z, z, 600.0, 0.1)


def _cmap(law, seed):
    # a ConvergenceMap of the chapter's size (6 k_delta x 6 tau), outcomes drawn at random
    from auvlib.guidance_study import ConvergenceMap

    rng = np.random.default_rng(seed)
    out = rng.integers(0, 5, (6, 6))
    tr = np.where(out == 0, rng.uniform(70.0, 1300.0, (6, 6)), np.inf)
    kd = np.array([0.01, 0.02, 0.05, 0.1, 0.2, 1.0])
    tau = np.array([0.0, 1.0, 10.0, 25.0, 50.0, 100.0])
    return ConvergenceMap(
        law, "circle R=50 outside", "rudder 0.4 rad", 0.785, kd, tau, out, tr, 1500.0
    )


def _fig(obj):
    """The Figure of what a plotting function returns (Figure, Axes, array of Axes, tuple)."""
    if isinstance(obj, tuple):
        obj = obj[0]
    if isinstance(obj, np.ndarray):
        obj = obj.flat[0]
    return getattr(obj, "figure", obj) if not isinstance(obj, plt.Figure) else obj


def _open_loop_runs():
    return [simulate(open_loop(35.4, d), [0, 0, 0, 1.0, 0, 0], 150.0) for d in (0.05, 0.1, 0.4)]


def _sixdof(kind):
    """Short runs of the 6-DOF chapter's figures (its own calls, shortened)."""
    import math

    from auvlib import maneuvers6 as M6
    from auvlib.control import autopilot6 as ap
    from auvlib.control import path_following as pf
    from auvlib.control import path_following_6dof as p6
    from auvlib.sixdof import checks
    from auvlib.sixdof import vehicles as V
    from auvlib.sixdof.open_loop import initial_state

    remus, thrust = V.REMUS100, V.REMUS100_CRUISE_THRUST
    if kind == "dive":
        return [M6.dive(remus, thrust, ds, 40.0) for ds in (0.1, 0.05, -0.05)]
    if kind == "turn":
        r6, r3 = (
            M6.turning_circle6(remus, thrust, 0.2, 200.0),
            M6.turning_circle3(remus, thrust, 0.2, 200.0),
        )
        return r6, r3, M6.turning_figures(r6), M6.turning_figures(r3)
    if kind == "zigzag":
        zz = {"rudder": math.radians(10.0), "heading_switch": math.radians(10.0), "n_switches": 3}
        return M6.zigzag6(remus, thrust=thrust, **zz), M6.zigzag3(remus, thrust=thrust, **zz)
    if kind == "energy":
        return {d.name: checks.energy_along_runs(d, 8, 30.0) for d in (remus, V.INFANTE6)}
    if kind == "poles":
        loop = ap.autopilot6(remus, ap.Command6(depth=20.0, speed=1.54))
        eq = simulate(loop, ap.initial_state(loop, initial_state(1.54, 20.0)), 600.0, sample_dt=5.0)
        return {"REMUS 100 at 1.54 m/s": ap.equilibrium_poles(loop, eq.states[-1])}
    if kind == "helix":
        return p6.run(
            "corrected",
            paths.make_path("circle", size=50.0),
            remus,
            initial_state(1.0, 5.0, y=-75.0),
            300.0,
            depth=5.0,
            slope=p6.helix_slope(5.0, 50.0),
            gains=pf.CorrectedGains(u_d=1.5),
        )
    raise ValueError(kind)


def _depth_dashboard():
    from auvlib.widgets import depth as wd

    s = wd.Settings(t_final=100.0)
    o = wd.simulate_settings(s)
    return vs6.plot_depth_dashboard(
        o.result, s.depth, wd.vehicle_of(s).stern_max, wd.describe(s), ("a note", "another")
    )


#: name -> (builder taking the fixtures' request, ways the book shows the figure)
FIGURES = {
    "formation.plot_formation": (lambda r: vf.plot_formation(*r("team")), [INLINE]),
    "formation.plot_relative": (lambda r: vf.plot_relative(*r("team")), [INLINE]),
    "formation.plot_errors": (lambda r: vf.plot_errors(*r("team")), [INLINE]),
    "formation.plot_speeds": (lambda r: vf.plot_speeds(*r("team")), [INLINE]),
    "formation.plot_yaw_rates": (lambda r: vf.plot_yaw_rates(*r("team")), [INLINE]),
    "formation.plot_separation": (lambda r: vf.plot_separation(*r("team")), [INLINE]),
    "formation.dashboard": (
        lambda r: vf.dashboard(*r("team"), title="triangle, scattered start", snapshots=7),
        [INLINE, GALLERY_FORMATION],
    ),
    "formation.dashboard(leader frame)": (
        lambda r: vf.dashboard(*r("team"), frame="leader", t_from=20.0),
        [INLINE, GALLERY_FORMATION],
    ),
    "formation.message_figure": (
        lambda r: vf.message_figure("a setting outside its range"),
        [INLINE, GALLERY_FORMATION],
    ),
    "formation.plot_shapes": (
        lambda r: vf.plot_shapes([F.make_formation(k, 4, 20.0) for k in F.SHAPES]),
        [INLINE],
    ),
    "fuzzy.plot_memberships": (
        lambda r: vfz.plot_memberships(fuzzy.thesis_surge_flc()),
        [INLINE, FUZZY_PNG],
    ),
    "fuzzy.plot_rule_table": (
        lambda r: vfz.plot_rule_table(fuzzy.thesis_yaw_table()),
        [INLINE, FUZZY_PNG],
    ),
    "fuzzy.plot_control_surface": (
        lambda r: vfz.plot_control_surface(fuzzy.thesis_yaw_flc(), n=11),
        [INLINE, FUZZY_PNG],
    ),
    "fuzzy.plot_output_set": (
        lambda r: vfz.plot_output_set(fuzzy.thesis_surge_flc(), 1.2, 3.0),
        [INLINE, FUZZY_PNG],
    ),
    "hardware.hull_profile_figure": (
        lambda r: vh.hull_profile_figure(
            REMUS100_HULL, hydro.hydrostatics(REMUS100_HULL, [hydro.Component("m", 30, 0.6, 0.02)])
        ),
        [INLINE, GALLERY_HARDWARE],
    ),
    "hardware.drag_power_figure": (
        lambda r: vh.drag_power_figure(
            [propulsion.AxialDrag(REMUS100_HULL, m) for m in propulsion.ESTIMATES],
            np.linspace(0.2, 2.5, 24),
            title="REMUS 100: drag and power by method",
        ),
        [INLINE, GALLERY_HARDWARE],
    ),
    "hardware.endurance_range_figure": (
        lambda r: vh.endurance_range_figure(
            battery.Endurance(500.0, 15.0, propulsion.AxialDrag(REMUS100_HULL)),
            np.linspace(0.3, 3.0, 30),
            battery.range_optimal_speed(
                battery.Endurance(500.0, 15.0, propulsion.AxialDrag(REMUS100_HULL))
            ),
            title="Endurance and range",
        ),
        [INLINE, GALLERY_HARDWARE],
    ),
    "hardware.power_budget_figure": (
        lambda r: vh.power_budget_figure(
            power.power_budget(catalog.load_components()),
            {"surface": 0.0, "transit": 10.0, "survey": 10.0},
            title="Thesis vehicle: average load by phase at 1.5 m/s",
        ),
        [INLINE, GALLERY_HARDWARE],
    ),
    "hardware.coefficient_ratio_figure": (
        lambda r: vh.coefficient_ratio_figure(
            estimate.compare(
                estimate.estimate_coefficients(REMUS100_HULL, REMUS100_FINS, 30.48, 3.45),
                REMUS100_PUBLISHED.values,
            ),
            title="REMUS 100: estimate / Prestero (red: outside 0.5-2)",
        ),
        [INLINE],
    ),
    "hardware.trajectory_figure": (
        lambda r: vh.trajectory_figure(
            [x.t for x in _open_loop_runs()],
            [x.states for x in _open_loop_runs()],
            [f"rudder {d} rad" for d in (0.05, 0.1, 0.4)],
            title="Thesis design, open loop, 2.1 kgf",
        ),
        [INLINE, GALLERY_HARDWARE],
    ),
    "hardware.pressure_hull_figure": (
        lambda r: vh.pressure_hull_figure(
            pressure_hull.PressureHull(
                materials.material("al6061-t6"),
                0.20,
                0.006,
                1.0,
                end_cap="flat-clamped",
                cap_thickness=0.012,
            ),
            np.linspace(0.0015, 0.012, 30),
            1.5,
        ),
        [INLINE, GALLERY_HARDWARE],
    ),
    "hardware.seawater_figure": (
        lambda r: vh.seawater_figure(np.linspace(-2.0, 35.0, 38)),
        [INLINE, GALLERY_HARDWARE],
    ),
    "sixdof.plot_dive": (
        lambda r: vs6.plot_dive(_sixdof("dive"), ["a", "b", "c"], title="REMUS 100 dives"),
        [INLINE],
    ),
    "sixdof.plot_turning_circles": (
        lambda r: vs6.plot_turning_circles(*_sixdof("turn"), title="REMUS 100 turning circle"),
        [INLINE],
    ),
    "sixdof.plot_zigzags": (
        lambda r: vs6.plot_zigzags(*_sixdof("zigzag"), 0.1745, title="REMUS 100 zig-zag"),
        [INLINE],
    ),
    "sixdof.plot_energy": (lambda r: vs6.plot_energy(_sixdof("energy")), [INLINE]),
    "sixdof.plot_poles": (lambda r: vs6.plot_poles(_sixdof("poles")), [INLINE]),
    "sixdof.plot_helix": (lambda r: vs6.plot_helix(_sixdof("helix")), [INLINE]),
    "sixdof.plot_depth_dashboard": (
        lambda r: _depth_dashboard(),
        [INLINE, (70, False), (100, False)],
    ),
    "literature.plot_tracks": (
        lambda r: vl.plot_tracks(r("families")[0]["virtual structure"], r("families")[1]),
        [INLINE],
    ),
    "literature.plot_error_histories": (
        lambda r: vl.plot_error_histories(r("families")[0]),
        [INLINE],
    ),
    "literature.plot_yaw_rates": (lambda r: vl.plot_yaw_rates(r("families")[0]), [INLINE]),
    "literature.comparison_figure": (
        lambda r: vl.comparison_figure(
            r("families")[0], r("families")[1], title="circle: tracks, errors and yaw rates"
        ),
        [INLINE],
    ),
    "literature.plot_schema_magnitudes": (
        lambda r: vl.plot_schema_magnitudes(r("families")[2], 2),
        [INLINE],
    ),
    "open_loop.plot_trajectories": (
        lambda r: vo.plot_trajectories(
            _open_loop_runs(), [f"$\\delta_r$ = {d} rad" for d in (0.05, 0.1, 0.4)]
        ),
        [INLINE],
    ),
    "open_loop.plot_time_histories": (
        lambda r: vo.plot_time_histories(_open_loop_runs()[0], title="Straight run"),
        [INLINE],
    ),
    "path_following.plot_dashboard": (
        lambda r: vpf.plot_dashboard(
            r("chapter3")[0], CIRCLE, r("chapter3")[1], ActuatorLimits(), title="a run"
        ),
        [INLINE, GALLERY_DASHBOARD],
    ),
    "path_following.plot_dashboard(diverged)": (
        lambda r: vpf.plot_dashboard(r("chapter3")[2], CIRCLE, title="the printed law"),
        [INLINE, GALLERY_DASHBOARD],
    ),
    "path_following.message_figure": (
        lambda r: vpf.message_figure("a setting outside its range"),
        [INLINE, GALLERY_DASHBOARD],
    ),
    "path_following.plot_beta_coefficient": (lambda r: vpf.plot_beta_coefficient(), [INLINE]),
    "path_following.plot_bode_339": (lambda r: vpf.plot_bode_339(), [INLINE]),
    "path_following.plot_printed_commands": (
        lambda r: vpf.plot_printed_commands({"as printed": r("chapter3")[2]}),
        [INLINE],
    ),
    "path_following.plot_roa": (
        lambda r: vpf.plot_roa(
            [_roa("corrected", [100, 120, 90, 95, 200, 210, 80, 85]), _roa("baseline", [90] * 8)],
            CIRCLE,
        ),
        [INLINE],
    ),
    "path_following.plot_convergence_map": (
        lambda r: vpf.plot_convergence_map(
            [_cmap(n, k) for k, n in enumerate(("printed, all three", "baseline", "corrected"))]
            + [_cmap("printed, (3.30) + (3.40)", 7), _cmap("printed, as printed", 8)]
        ),
        [INLINE],
    ),
    "navigation.plot_nees": (
        lambda r: vn.plot_nees(next(iter(r("navigation").values()))),
        [INLINE],
    ),
    "navigation.plot_error_growth": (lambda r: vn.plot_error_growth(r("navigation")), [INLINE]),
    "navigation.plot_error_ellipses": (
        lambda r: vn.plot_error_ellipses(r("navigation")),
        [INLINE],
    ),
    "paths.plot_path": (lambda r: vp.plot_path(paths.default_lemniscate(), frames=4), [INLINE]),
    "paths.plot_profiles": (lambda r: vp.plot_profiles(paths.default_lemniscate()), [INLINE]),
    "scene3d.draw_scene": (
        lambda r: S.draw_scene(r("chapter3")[0], t=100.0, camera="follow"),
        [INLINE],
    ),
    "scene3d.camera_presets_figure": (
        lambda r: S.camera_presets_figure(r("team")[0], t=60.0, names=["leader", "f1", "f2"]),
        [INLINE],
    ),
    "scene3d.Scene3D(animation frame)": (
        lambda r: _animation_frame(r("team")[0]),
        [(S.ANIMATION_DPI, False)],
    ),
}

#: Public functions and classes of auvlib.viz that draw no figure of their own (constants,
#: named in capitals, are not listed).
NOT_FIGURES = {
    "formation": {"vehicle_color"},
    "legibility": {"DrawnText", "Legibility", "ensure_legible", "legibility", "legible_pt"},
    "literature": {"formation_errors"},
    "navigation": {"confidence_ellipse"},
    # the design report's figures are the figures above, drawn for a design file
    "hardware": {"design_figures", "design_report_html"},
    "path_following": {
        "divergence_text",
        "divergence_short",
        "metrics_lines",
        "markdown_table",
        "DashboardFigure",  # measured through plot_dashboard, which draws with it
    },
    "scene3d": {
        "hull_surface",
        "place",
        "auto_vehicle_scale",
        "default_follow_span",
        "offline_player",
        "animate",  # its frames: "Scene3D(animation frame)"
        "animation_html",  # likewise
        "Scene3D",
    },
    "sixdof": {"DepthDashboard"},  # measured through plot_depth_dashboard, which draws with it
    "x3d_player": {"player_html", "scene_markup"},  # HTML, no matplotlib figure
}


def _animation_frame(result):
    scene = S.Scene3D(result, camera="top", names=["leader", "f1", "f2"], dpi=S.ANIMATION_DPI)
    scene.draw(60.0)
    return scene.fig


@pytest.mark.parametrize("name", sorted(FIGURES))
def test_figure_text_is_at_least_8_pt_on_the_page(name, request):
    build, ways = FIGURES[name]
    fig = _fig(build(request.getfixturevalue))
    for dpi, tight in ways:
        m = legibility(fig, dpi=dpi, tight=tight)
        assert m.texts, f"{name}: no text drawn"
        small = m.too_small()
        assert not small, (
            f"{name} at {dpi} dpi ({m.png_width_px:.0f} px wide, shown at "
            f"{min(m.png_width_px, COLUMN_PX):.0f} px): {len(small)} texts under {MIN_PT:g} pt, "
            f"smallest {small[0].displayed_pt:.1f} pt ({small[0].size_pt:.1f} pt in the figure): "
            f"{sorted({t.text[:30] for t in small})[:6]}"
        )


def test_every_viz_module_is_covered():
    covered = {n.split(".")[0] + "." + n.split(".")[1].split("(")[0] for n in FIGURES}
    missing = []
    for mod in pkgutil.iter_modules(auvlib.viz.__path__):
        module = importlib.import_module(f"auvlib.viz.{mod.name}")
        public = getattr(module, "__all__", None)
        assert public is not None, f"auvlib.viz.{mod.name} has no __all__"
        for n in public:
            if n.isupper() or f"{mod.name}.{n}" in covered:
                continue
            if n not in NOT_FIGURES.get(mod.name, ()):
                missing.append(f"auvlib.viz.{mod.name}.{n}")
    assert missing == [], f"figures not measured for legibility: {missing}"


def test_the_measure_sees_a_figure_too_wide_for_the_column():
    """The fault this file guards against: a wide figure with default text shows it at 6 pt."""
    fig, ax = plt.subplots(figsize=(12, 3))
    ax.plot([0, 1], [0, 1])
    ax.set_xlabel("x [m]")
    m = legibility(fig)
    assert m.png_width_px > COLUMN_PX and math.isclose(m.scale, COLUMN_PX / m.png_width_px)
    label = next(t for t in m.texts if t.text == "x [m]")
    assert label.displayed_pt == pytest.approx(10 * 100 * m.scale / 96)
    assert 5.0 < label.displayed_pt < MIN_PT and label in m.too_small()
    small, _ = plt.subplots(figsize=(6, 3))
    small.axes[0].set_xlabel("x [m]")
    assert legibility(small).too_small() == []  # 10 pt at 100 dpi, not scaled: 10.4 pt
    assert legibility(small, dpi=70).too_small() != []  # the same at 70 dpi: 7.3 pt
