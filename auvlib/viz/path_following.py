"""Figures of chapter 3 (Serret-Frenet path following).

Runs: a dashboard (:class:`DashboardFigure`, :func:`plot_dashboard`) of the path with the
trajectory and the Serret-Frenet (S-F) point, the errors, the inputs T and delta_r (applied and
commanded, with the actuator limits), the adaptive gains, and the metrics. Analysis: the
beta coefficient (3.41) over sideslip, the Bode plot of the (3.39) filter beside a true filtered
differentiator, the commands of the printed law on its way to divergence, and region-of-
attraction maps. Every axis is labelled with its unit; a run that diverged is drawn up to its
divergence (a single-run :class:`auvlib.sim.SimResult` is cut there, so no NaN is plotted) and
says so in red.
"""

from __future__ import annotations

import io
import math
import textwrap

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.colors import Normalize
from matplotlib.figure import Figure
from scipy import signal

from auvlib import serret_frenet as sf
from auvlib.control.path_following import filtered_differentiator, hp_filter_339
from auvlib.params import INFANTE

from .legibility import ensure_legible, legible_pt

__all__ = [
    "DASHBOARD_DPIS",
    "MAX_POINTS",
    "METRICS_WIDTH",
    "DashboardFigure",
    "divergence_short",
    "divergence_text",
    "markdown_table",
    "message_figure",
    "metrics_lines",
    "plot_beta_coefficient",
    "plot_bode_339",
    "plot_convergence_map",
    "plot_dashboard",
    "plot_printed_commands",
    "plot_roa",
]

#: Most points drawn per time series: longer runs are decimated (plotting cost, not accuracy).
MAX_POINTS = 1500
#: Resolutions the dashboard is shown at: inline (100 dpi) and in chapter 3's precomputed
#: gallery (:mod:`auvlib.widgets.path_following` renders it at 70 dpi); its text is legible at
#: both. 9.8 in at 70 dpi is the column's width.
DASHBOARD_DPIS = (70, 100)
#: Characters per line of the dashboard's metrics text (longer lines are wrapped).
METRICS_WIDTH = 38


def _stride(n: int) -> int:
    return max(1, int(math.ceil(n / MAX_POINTS)))


def _first_stop(res):
    # the earliest early stop: a divergence, the step budget or a step-size underflow
    events = list(getattr(res, "stops", None) or res.divergences)
    return min(events, key=lambda e: e.t) if events else None


def divergence_text(res) -> str | None:
    """One line describing the first divergence of a single run, or None if it did not.

    A bound violation or a non-finite state names the state and its value; a step-size underflow
    or an exhausted step budget names only the integrator's verdict (the state index the engine
    records for those is not the offending one).

    Parameters
    ----------
    res : a single-run :class:`auvlib.sim.SimResult`
    """
    d = _first_stop(res)
    if d is None:
        return None
    if "step" in d.reason:
        return f"stopped at t = {d.t:.3g} s: the integrator {d.reason}"
    return f"diverged at t = {d.t:.3g} s: {d.signal} = {d.value:.3g} {d.reason}"


def divergence_short(res) -> str | None:
    """A table cell for the first divergence of a single run; None if it did not diverge.

    For example "K_r beyond its bound, t = 41.9 s", "step budget exhausted, t = 23.6 s", "step size
    underflow, t = 9.76 s".

    Parameters
    ----------
    res : a single-run :class:`auvlib.sim.SimResult`
    """
    d = _first_stop(res)
    if d is None:
        return None
    if "max_steps" in d.reason:
        how = "step budget exhausted"
    elif "underflow" in d.reason:
        how = "step size underflow"
    elif "non-finite" in d.reason:
        how = f"{d.signal} non-finite"
    else:
        how = f"{d.signal} beyond its bound"
    return f"{how}, t = {d.t:.3g} s"


def _path_extent(path, res):
    if path.closed:
        px, py = path.sample(600)
    else:
        s = res["s"]
        lo, hi = float(np.min(s)) - 20.0, float(np.max(s)) + 20.0
        px, py = path.sample(600, lo, hi)
    return px, py


def metrics_lines(m) -> list:
    """Text lines of a :class:`auvlib.metrics.PathFollowingMetrics` (units in the text).

    Parameters
    ----------
    m : the metrics
    """

    def f(v, fmt, unit):
        return "n/a" if v is None else f"{format(v, fmt)} {unit}"

    reach = (
        f"never (within {m.t_final_s:.0f} s)"
        if m.reaching_time_s is None
        else f"{m.reaching_time_s:.1f} s"
    )
    lines = [
        f"reaching time ({m.reach_tolerance_m:g} m): {reach}",
        f"rudder: [{m.rudder_min_rad:+.3f}, {m.rudder_max_rad:+.3f}] rad, "
        f"after 5 s [{m.rudder_min_after_startup_rad:+.3f}, {m.rudder_max_after_startup_rad:+.3f}]",
        f"rudder total variation: {m.rudder_total_variation_rad:.2f} rad",
        f"thrust: [{m.thrust_min_N:.1f}, {m.thrust_max_N:.1f}] N",
        f"steady cross-track (last 10 %): {m.cross_track_steady_m:.3g} m",
        f"surge error RMS after reaching: {f(m.surge_error_rms_mps, '.3g', 'm/s')}",
    ]
    if m.diverged:
        lines.append(f"diverged at t = {m.diverged_at_s:.3g} s")
    return lines


class DashboardFigure:
    """A reusable dashboard of one run: trajectory with the S-F point, errors, rudder, thrust,
    gains, and the metrics as text.

    The figure and its artists are made once; :meth:`update` replaces the data, limits and texts,
    so the live widget redraws without rebuilding the figure (about half the cost of a new one).
    :func:`plot_dashboard` is the one-shot form. Its text is legible at :data:`DASHBOARD_DPIS`.

    Parameters
    ----------
    figsize : (width, height) [in]; 9.8 in fills the column at 70 dpi
    pyplot : make the figure through pyplot (a notebook shows it); False: a bare Figure, which
        the live widget shows as a PNG
    """

    N_LINKS = 8

    def __init__(self, figsize=(9.8, 10.6), pyplot: bool = True):
        # pyplot=False: a figure unknown to pyplot, so a notebook never shows it by itself
        # (the live widget displays its PNG instead, see auvlib.widgets.path_following).
        fig = plt.figure(figsize=figsize) if pyplot else Figure(figsize=figsize)
        # Top: the plane and, beside it, the metrics and the plane's legend; below, the five
        # time series two to a row (gains across the bottom), each legend above its axes.
        gs = fig.add_gridspec(
            4, 2, height_ratios=(2.3, 1.0, 1.0, 1.0), hspace=0.55, wspace=0.36, top=0.94
        )
        self.fig = fig
        self.ax_traj = fig.add_subplot(gs[0, 0])
        self.ax_txt = fig.add_subplot(gs[0, 1])
        ax = [
            fig.add_subplot(gs[1, 0]),
            fig.add_subplot(gs[1, 1]),
            fig.add_subplot(gs[2, 0]),
            fig.add_subplot(gs[2, 1]),
            fig.add_subplot(gs[3, :]),
        ]
        for a in ax[1:]:
            a.sharex(ax[0])
        for a in ax[:-1]:
            a.tick_params(labelbottom=False)
        self.axes = ax
        t = self.ax_traj
        (self.l_path,) = t.plot([], [], color="0.55", lw=1.5, label="path")
        (self.l_veh,) = t.plot([], [], color="C0", lw=1.2, label="vehicle")
        self.l_links = [
            t.plot(
                [], [], ":", color="C3", lw=0.9, label="vehicle to S-F point" if i == 0 else None
            )[0]
            for i in range(self.N_LINKS)
        ]
        (self.l_start,) = t.plot([], [], "ko", ms=4, label="start")
        (self.l_head,) = t.plot([], [], color="C0", lw=2.5, label="final heading")
        (self.l_sf,) = t.plot([], [], "*", color="C3", ms=10, label="S-F point at the end")
        t.set_aspect("equal", adjustable="datalim")
        t.set_xlabel("x [m]")
        t.set_ylabel("y [m]")
        t.grid(alpha=0.3)
        self.ax_txt.axis("off")
        handles, labels = t.get_legend_handles_labels()
        self.ax_txt.legend(
            handles,
            labels,
            loc="upper left",
            ncol=2,
            frameon=False,
            borderaxespad=0.0,
            columnspacing=1.0,
            handlelength=1.5,
        )
        self.series = {}

        def lines(a, names, labels, ylabel, zero=True):
            for n, lab in zip(names, labels, strict=True):
                (self.series[n],) = a.plot([], [], lw=1.0, label=lab)
            if zero:
                a.axhline(0.0, color="0.6", lw=0.7)
            a.set_ylabel(ylabel)
            a.grid(alpha=0.3)
            return a.legend(
                loc="lower left",
                bbox_to_anchor=(0.0, 1.0),
                ncol=len(names),
                frameon=False,
                borderaxespad=0.1,
                columnspacing=1.0,
                handlelength=1.5,
            )

        lines(ax[0], ("x_e", "y_e"), (r"$x_e$ [m]", r"$y_e$ [m]"), "S-F error [m]")
        lines(ax[1], ("psi_bar", "u_e"), (r"$\bar\psi_e$ [rad]", r"$u_e$ [m/s]"), "[rad], [m/s]")
        self.leg_dr = lines(
            ax[2], ("delta_r", "delta_r_cmd"), ("applied", "commanded"), r"$\delta_r$ [rad]"
        )
        self.leg_T = lines(ax[3], ("T", "T_cmd"), ("applied", "commanded"), "T [N]")
        lines(
            ax[4],
            ("K_s", "K_psi", "K_u", "K_r"),
            (r"$K_s$", r"$K_{\bar\psi}$", r"$K_u$", r"$K_r$"),
            "gain [1/s]",
            zero=False,
        )
        for n in ("delta_r_cmd", "T_cmd"):
            self.series[n].set_linestyle(":")
        for a in ax:
            a.ticklabel_format(axis="y", useOffset=False)
        self.lim_dr = [ax[2].axhline(0.0, color="C3", lw=0.8, ls="--") for _ in range(2)]
        self.lim_T = [ax[3].axhline(0.0, color="C3", lw=0.8, ls="--") for _ in range(2)]
        ax[4].set_xlabel("t [s]")
        # Empty until update(): sized now for the page (ensure_legible sees drawn text only).
        size = legible_pt(figsize[0], DASHBOARD_DPIS)
        self.text = self.ax_txt.text(
            0.0, 0.66, "", va="top", ha="left", family="monospace", fontsize=size
        )
        self.title = fig.suptitle("", fontsize=max(size, 1.2 * plt.rcParams["font.size"]))
        # Every text, tick labels included, at the size the page needs: set once, kept by every
        # update (set_text and tick_params keep sizes).
        ensure_legible(fig, DASHBOARD_DPIS, tight=False)

    def update(self, res, path, metrics=None, limits=None, title=None, notes=()):
        """Show a run on its path with its metrics, limits, a title and notes; returns self.

        Parameters
        ----------
        res : a single-run :class:`auvlib.sim.SimResult` of a chapter-3 loop
        path : the path it follows
        metrics : its :class:`auvlib.metrics.PathFollowingMetrics`, or None
        limits : the :class:`auvlib.models.ActuatorLimits` drawn on the rudder and thrust axes
        title : the figure's title (default: the run's name)
        notes : extra text lines under the metrics
        """
        k = _stride(res.t.size)
        t = res.t[::k]
        px, py = _path_extent(path, res)
        self.l_path.set_data(px, py)
        x, y = res["x"], res["y"]
        self.l_veh.set_data(x[::k], y[::k])
        sx, sy = path.position(res["s"])
        idx = np.linspace(0, res.t.size - 1, self.N_LINKS + 1).astype(int)[1:]
        for ln, i in zip(self.l_links, idx, strict=True):
            ln.set_data([x[i], sx[i]], [y[i], sy[i]])
        self.l_start.set_data([x[0]], [y[0]])
        self.l_sf.set_data([sx[-1]], [sy[-1]])
        span = max(np.ptp(px), np.ptp(py), 10.0)
        psi = res["psi"][-1]
        hx, hy = x[-1] + 0.06 * span * math.cos(psi), y[-1] + 0.06 * span * math.sin(psi)
        self.l_head.set_data([x[-1], hx], [y[-1], hy])
        self.ax_traj.relim()
        self.ax_traj.autoscale_view()
        for n, ln in self.series.items():
            ln.set_data(t, res[n][::k])
        for a in self.axes:
            a.relim()
            a.autoscale_view()
        self.axes[0].set_xlim(0.0, max(float(res.t[-1]), 1e-3))
        self._clip(2, "delta_r", "delta_r_cmd", self.leg_dr, self.lim_dr, limits, "rad", res)
        self._clip(3, "T", "T_cmd", self.leg_T, self.lim_T, limits, "N", res)
        lines = [] if metrics is None else metrics_lines(metrics)
        # wrapped to the text's half of the figure (about 34 monospace characters at 11 pt)
        wrapped = [
            textwrap.fill(x, METRICS_WIDTH, subsequent_indent="  ") for x in [*lines, *notes]
        ]
        self.text.set_text("\n".join(wrapped))
        div = divergence_text(res)
        head = title or res.name
        self.title.set_text(f"{head}\n{div}" if div else head)
        self.title.set_color("C3" if div else "k")
        return self

    def _clip(self, i, applied, cmd, leg, lim_lines, limits, unit, res):
        # The y range follows the applied signal and the limits; a commanded signal beyond it
        # leaves the frame, and its legend entry says how far it went. A limit far beyond the
        # applied range (ActuatorLimits.unlimited()) is neither drawn nor framed.
        a = res[applied]
        lo, hi = float(np.min(a)), float(np.max(a))
        floor = 0.05 if unit == "rad" else 5.0
        scale = max(abs(lo), abs(hi), floor)
        lv = ()
        if limits is not None:
            lv = (
                (-limits.rudder_max, limits.rudder_max)
                if unit == "rad"
                else (limits.thrust_min, limits.thrust_max)
            )
        for ln, v in zip(lim_lines, lv or (0.0, 0.0), strict=True):
            show = bool(lv) and abs(v) <= 10.0 * scale
            ln.set_visible(show)
            if show:
                ln.set_ydata([v, v])
                lo, hi = min(lo, v), max(hi, v)
        span = max(hi - lo, floor)
        mid = 0.5 * (hi + lo)
        self.axes[i].set_ylim(mid - 0.6 * span, mid + 0.6 * span)
        big = float(np.max(np.abs(res[cmd])))
        leg.get_texts()[1].set_text(f"commanded (max abs {big:.3g} {unit})")

    def png(self, dpi: int = 72) -> bytes:
        """The figure as PNG bytes (the figure stays open for the next update).

        Parameters
        ----------
        dpi : resolution [dots per inch]
        """
        buf = io.BytesIO()
        self.fig.savefig(buf, format="png", dpi=dpi)
        return buf.getvalue()


def plot_dashboard(res, path, metrics=None, limits=None, title=None, notes=()):
    """Trajectory with the S-F point, errors, rudder, thrust and gains of one run, and its
    metrics and notes printed beside them.

    A diverged run is drawn up to its divergence and its title says where and why (red).

    Parameters
    ----------
    res : a single-run :class:`auvlib.sim.SimResult` of a chapter-3 loop
    path : the path it follows
    metrics : its :class:`auvlib.metrics.PathFollowingMetrics`, or None
    limits : the :class:`auvlib.models.ActuatorLimits` drawn on the rudder and thrust axes
    title : the figure's title (default: the run's name)
    notes : extra text lines under the metrics

    Returns
    -------
    Figure (see :class:`DashboardFigure`)
    """
    return DashboardFigure().update(res, path, metrics, limits, title, notes).fig


def message_figure(text: str, title: str = "No simulation"):
    """A figure that shows a message instead of a plot (e.g. an invalid setting).

    Parameters
    ----------
    text : the message
    title : the figure's title (red)

    Returns
    -------
    Figure
    """
    fig, ax = plt.subplots(figsize=(8, 2.2))
    ax.axis("off")
    ax.set_title(title, color="C3")
    ax.text(0.5, 0.5, text, ha="center", va="center", wrap=True)
    return ensure_legible(fig, DASHBOARD_DPIS)


# --------------------------------------------------------------------------------------------
# Analysis figures
# --------------------------------------------------------------------------------------------


def plot_beta_coefficient(params=INFANTE, ax=None):
    """The thesis's beta (3.41) over the sideslip angle beta_s [deg].

    Beside it beta_u (the coefficient with the surge loop closed), the printed bound (3.44) and
    the true AM-GM bound; the zero crossings of (3.41) are marked.

    Parameters
    ----------
    params : the :class:`auvlib.params.VehicleParams`
    ax : Axes to draw on (default: a new figure)

    Returns
    -------
    Axes
    """
    own = ax is None
    if own:
        _, ax = plt.subplots(figsize=(6.8, 4))
    bs = np.linspace(-np.pi / 2 + 1e-3, np.pi / 2 - 1e-3, 721)
    u, v = np.cos(bs), np.sin(bs)  # U = 1 m/s; every curve depends on the sideslip only
    deg = np.rad2deg(bs)
    beta = sf.beta_coefficient(u, v, params)
    ax.plot(deg, beta, lw=2, label=r"$\beta$ of (3.41)")
    ax.plot(deg, sf.beta_surge_closed(u, v, params), lw=1.5, label=r"$\beta_u$ (surge loop closed)")
    ax.plot(
        deg, sf.beta_bound_printed(u, v), "--", lw=1, label=r"printed bound (3.44) $(u-v)^2/U^2$"
    )
    ax.plot(
        deg, sf.beta_bound_amgm(u, v, params), ":", lw=1.2, label="what AM-GM gives (upper bound)"
    )
    z = sf.beta_coefficient_zero_sideslip(params)
    if z is not None:
        for s in (-z, z):
            ax.axvline(np.rad2deg(s), color="C3", lw=0.8)
        ax.annotate(
            rf"$\beta = 0$ at $|\beta_s|$ = {np.rad2deg(z):.1f}°",
            xy=(np.rad2deg(z), 0.0),
            xytext=(np.rad2deg(z) + 4, 0.6),
            arrowprops={"arrowstyle": "->", "color": "C3"},
            color="C3",
        )
    ax.fill_between(deg, beta, 0.0, where=beta < 0, color="C3", alpha=0.15, label=r"$\beta < 0$")
    ax.axhline(0.0, color="k", lw=0.8)
    ax.set_xlabel(r"sideslip angle $\beta_s = \mathrm{atan2}(v, u)$ [deg]")
    ax.set_ylabel("coefficient of r [-]")
    ax.set_xlim(-90, 90)
    ax.grid(alpha=0.3)
    ax.legend(loc="lower center")
    if own:
        ensure_legible(ax.figure)
    return ax


def plot_bode_339(omega_c: float = 2.0 * math.pi, w=None, axes=None):
    """Bode plot of the (3.39) filter as printed, beside three references.

    Scipy's Butterworth high-pass with the same corner omega_c, a filtered differentiator
    omega_c s/(s + omega_c) and the ideal differentiator s.

    Parameters
    ----------
    omega_c : corner frequency [rad/s], > 0
    w : frequencies [rad/s] (default 10^-2..10^3)
    axes : two Axes (magnitude, phase) to draw on (default: a new figure)

    Returns
    -------
    the two Axes
    """
    if not omega_c > 0:
        raise ValueError(f"omega_c must be > 0 rad/s, got {omega_c!r}")
    w = np.logspace(-2, 3, 600) if w is None else np.asarray(w, dtype=float)
    own = axes is None
    if own:
        _, axes = plt.subplots(2, 1, sharex=True, figsize=(6.8, 5.4))
    A, B, C, D = hp_filter_339()
    num, den = signal.ss2tf(A, B, C, D)
    b_bw, a_bw = signal.butter(2, omega_c, "high", analog=True)
    nd, dd = filtered_differentiator(omega_c)
    curves = [
        ("(3.39) as printed", (num[0], den), "-", 2.0),
        (f"butter(2, {omega_c:.3g}, 'high')", (b_bw, a_bw), "--", 1.2),
        (r"filtered differentiator $\omega_c s/(s+\omega_c)$", (nd, dd), "-", 1.5),
        ("ideal differentiator s", ([1.0, 0.0], [1.0]), ":", 1.2),
    ]
    for lab, (b, a), ls, lw in curves:
        _, h = signal.freqs(b, a, worN=w)
        axes[0].semilogx(w, 20 * np.log10(np.abs(h)), ls, lw=lw, label=lab)
        axes[1].semilogx(w, np.rad2deg(np.unwrap(np.angle(h))), ls, lw=lw, label=lab)
    for a in axes:
        a.axvline(omega_c, color="0.5", lw=0.7)
        a.grid(alpha=0.3, which="both")
    axes[0].set_ylabel("magnitude [dB]")
    axes[0].set_ylim(-100, 70)
    axes[1].set_ylabel("phase [deg]")
    axes[1].set_xlabel(r"$\omega$ [rad/s]")
    axes[0].legend()
    if own:
        ensure_legible(axes[0].figure)
    return axes


def plot_printed_commands(runs: dict, axes=None):
    """abs(commanded rudder) [rad] and abs(commanded thrust) [N] (log scale) of printed-law
    runs up to their divergence; a cross marks each divergence.

    Parameters
    ----------
    runs : label -> single-run :class:`auvlib.sim.SimResult`, one line each
    axes : two Axes to draw on (default: a new figure)

    Returns
    -------
    the two Axes
    """
    own = axes is None
    if own:
        _, axes = plt.subplots(2, 1, sharex=True, figsize=(6.8, 5))
    for i, (lab, res) in enumerate(runs.items()):
        col = f"C{i}"
        for ax, name in zip(axes, ("delta_r_cmd", "T_cmd"), strict=True):
            y = np.maximum(np.abs(res[name]), 1e-6)
            ax.semilogy(res.t, y, color=col, lw=1.0, label=lab)
            if res.diverged:
                ax.plot(res.t[-1], y[-1], "x", color=col, ms=8)
    axes[0].set_ylabel(r"abs($\delta_r$ commanded) [rad]")
    axes[1].set_ylabel("abs(T commanded) [N]")
    axes[1].set_xlabel("t [s]")
    for a in axes:
        a.grid(alpha=0.3, which="both")
    axes[0].legend()
    if own:
        ensure_legible(axes[0].figure)
    return axes


def plot_roa(results, path, axes=None):
    """Region-of-attraction maps, one column per :class:`auvlib.roa.RegionOfAttraction`.

    Top row: the worst reaching time [s] over the grid's headings at each start position (grey:
    some heading never reached the path within the horizon); red crosses mark positions from
    which some heading diverged, orange pluses those where a run was stopped unfinished. Bottom
    row: the fraction of headings that reached. The path is drawn on each map (white).

    Parameters
    ----------
    results : the regions of attraction, one column each
    path : the path they were computed for
    axes : a (2, n) grid of Axes to draw on (default: a new figure)

    Returns
    -------
    Figure
    """
    results = list(results)
    if not results:
        raise ValueError("results must hold at least one RegionOfAttraction")
    n = len(results)
    own = axes is None
    if own:
        fig, axes = plt.subplots(2, n, figsize=(4.6 * n, 8.2), squeeze=False)
    else:
        axes = np.asarray(axes).reshape(2, n)
        fig = axes[0, 0].figure
    finite = np.concatenate([r.reaching_time_s[np.isfinite(r.reaching_time_s)] for r in results])
    vmax = float(finite.max()) if finite.size else 1.0
    norm = Normalize(0.0, vmax)
    cmap = plt.get_cmap("viridis").with_extremes(bad="0.75")
    px, py = path.sample(400) if path.closed else path.sample(400, -200.0, 200.0)
    for j, r in enumerate(results):
        g = r.grid
        worst = np.ma.masked_invalid(r.worst_over_headings()).T
        im = axes[0, j].pcolormesh(g.x, g.y, worst, cmap=cmap, norm=norm, shading="nearest")
        frac = r.fraction_over_headings().T
        im2 = axes[1, j].pcolormesh(g.x, g.y, frac, cmap="magma", vmin=0, vmax=1, shading="nearest")
        for a in axes[:, j]:
            a.plot(px, py, color="w", lw=1.5)
            a.set_xlim(g.x[0] - 0.5 * _step(g.x), g.x[-1] + 0.5 * _step(g.x))
            a.set_ylim(g.y[0] - 0.5 * _step(g.y), g.y[-1] + 0.5 * _step(g.y))
            a.set_aspect("equal")
            a.set_xlabel("x(0) [m]")
            if j == 0:
                a.set_ylabel("y(0) [m]")
        X, Y = np.meshgrid(g.x, g.y, indexing="ij")
        for mask, mk, col, lab in (
            (r.diverged.any(axis=2), "x", "C3", "a heading diverged"),
            (r.stopped.any(axis=2), "+", "C1", "a heading stopped (step budget)"),
        ):
            if mask.any():
                axes[0, j].plot(X[mask], Y[mask], mk, color=col, ms=7, mew=1.5, label=lab)
        if r.diverged.any() or r.stopped.any():
            axes[0, j].legend(loc="lower right")
        axes[0, j].set_title(
            f"{r.law}: {100 * r.fraction_reached:.1f} % of {g.n} runs reach\n"
            f"(tol {r.tol_m:g} m within {r.t_final_s:.0f} s; {int(r.diverged.sum())} diverged, "
            f"{int(r.stopped.sum())} stopped)",
            fontsize="medium",
        )
        axes[1, j].set_title(
            f"{r.law}: fraction of the {g.psi.size} headings\nthat reach", fontsize="medium"
        )
    fig.colorbar(im, ax=list(axes[0]), label="worst reaching time over headings [s]", shrink=0.85)
    fig.colorbar(im2, ax=list(axes[1]), label="fraction of headings reaching [-]", shrink=0.85)
    return ensure_legible(fig) if own else fig


def _step(a):
    return float(a[1] - a[0]) if a.size > 1 else 1.0


#: Colours of the outcomes of :data:`auvlib.guidance_study.OUTCOMES`, best first.
_OUTCOME_COLOURS = ("#1a9850", "#a6d96a", "#fee08b", "#bdbdbd", "#d73027")


def plot_convergence_map(maps, outcomes=None, ncols: int = 3):
    """Where each law converges in the (k_delta, tau) plane: one panel per
    :class:`auvlib.guidance_study.ConvergenceMap`, each cell coloured by its outcome and
    labelled with the reaching time [s] (0.1 m) where the law converges.

    Parameters
    ----------
    maps : sequence of ConvergenceMap
        The maps, one panel each (same scenario, limits and theta_a expected; the title states
        those of the first).
    outcomes : sequence of str or None
        The outcome names, best first (default :data:`auvlib.guidance_study.OUTCOMES`).
    ncols : int
        Panels per row, >= 1.

    Returns
    -------
    Figure
    """
    from matplotlib.colors import BoundaryNorm, ListedColormap
    from matplotlib.patches import Patch

    if outcomes is None:
        from auvlib.guidance_study import OUTCOMES as outcomes
    maps = list(maps)
    if not maps:
        raise ValueError("maps must hold at least one ConvergenceMap")
    if not isinstance(ncols, int) or isinstance(ncols, bool) or ncols < 1:
        raise ValueError(f"ncols must be an integer >= 1, got {ncols!r}")
    n_out = len(outcomes)
    if n_out > len(_OUTCOME_COLOURS):
        raise ValueError(f"outcomes must hold at most {len(_OUTCOME_COLOURS)} names")
    ncols = min(ncols, len(maps))
    nrows = math.ceil(len(maps) / ncols)
    fig, axes = plt.subplots(nrows, ncols, figsize=(3.4 * ncols, 3.3 * nrows + 0.9), squeeze=False)
    cmap = ListedColormap(_OUTCOME_COLOURS[:n_out])
    norm = BoundaryNorm(np.arange(n_out + 1) - 0.5, n_out)
    for ax, m in zip(axes.flat, maps, strict=False):
        ax.imshow(m.outcome, cmap=cmap, norm=norm, origin="lower", aspect="auto")
        for (i, j), tr in np.ndenumerate(m.reaching_time_s):
            if m.outcome[i, j] == 0 and np.isfinite(tr):
                ax.text(j, i, f"{tr:.0f}", ha="center", va="center", fontsize="small")
        ax.set_xticks(range(m.tau.size), [f"{t:g}" for t in m.tau])
        ax.set_yticks(range(m.k_delta.size), [f"{k:g}" for k in m.k_delta])
        ax.set_xlabel(r"ramp $\tau$ [s]")
        ax.set_ylabel(r"$k_\delta$ [1/m]")
        ax.set_title(f"{m.law}\n{100 * m.fraction_converged:.0f} % of cells converge")
    for ax in list(axes.flat)[len(maps) :]:
        ax.set_axis_off()
    m0 = maps[0]
    fig.legend(
        handles=[Patch(color=_OUTCOME_COLOURS[k], label=o) for k, o in enumerate(outcomes)],
        loc="lower center",
        ncol=n_out,
        frameon=False,
    )
    fig.suptitle(
        f"{m0.scenario}, {m0.limits}, theta_a = {math.degrees(m0.theta_a):.0f} deg, "
        f"{m0.t_final_s:.0f} s: outcome per (k_delta, tau); numbers: reaching time [s]"
    )
    fig.tight_layout(rect=(0, 0.07, 1, 1))
    return ensure_legible(fig)


def markdown_table(headers, rows) -> str:
    """A Markdown table (for ``IPython.display.Markdown``) from headers and rows of cells.

    Parameters
    ----------
    headers : the column headers
    rows : the rows, each with one cell per header
    """
    headers = [str(h) for h in headers]
    out = ["| " + " | ".join(headers) + " |", "|" + "---|" * len(headers)]
    for r in rows:
        if len(r) != len(headers):
            raise ValueError(f"rows must have {len(headers)} cells, got {len(r)}: {r!r}")
        out.append("| " + " | ".join(str(c) for c in r) + " |")
    return "\n".join(out)
