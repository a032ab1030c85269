"""The depth-autopilot widget of the 6-DOF chapter: live controls (JupyterLab) and a precomputed
gallery (the static book).

:class:`Settings` holds every knob (vehicle, commanded and initial depth, speed, the buoyancy as
measured or neutral, the gains or the vehicle's recommended ones, a model error, the horizon).
:func:`simulate_settings` runs it (or returns a clear message for an invalid combination);
:func:`settings_figure` always returns a figure: the dashboard with the run's depth figures, or
a message. :func:`live_widget` wires ipywidgets controls to it with ``interactive_output``;
:func:`gallery` precomputes one figure per value of one setting for the static page
(:func:`auvlib.widgets.precomputed.slider_gallery`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields, replace

import ipywidgets as widgets
from IPython.display import Image as IPImage
from IPython.display import display

from auvlib import validate
from auvlib.control import autopilot6 as ap
from auvlib.sim import simulate
from auvlib.sixdof.open_loop import initial_state
from auvlib.sixdof.vehicles import VEHICLES, cruise_speed
from auvlib.viz.path_following import message_figure
from auvlib.viz.sixdof import DepthDashboard
from auvlib.widgets.precomputed import figure_png, slider_gallery

__all__ = [
    "Settings",
    "Outcome",
    "vehicle_of",
    "gains_of",
    "simulate_settings",
    "describe",
    "outcome_figure",
    "settings_figure",
    "controls",
    "LiveDepth",
    "live_widget",
    "show_live_widget",
    "gallery",
]

#: Output sampling of widget runs [s].
SAMPLE_DT = 0.5


@dataclass(frozen=True)
class Settings:
    """Every setting of the depth widget (SI units).

    Parameters
    ----------
    vehicle : str
        "remus100" or "infante".
    depth : commanded depth [m], in [0, 200]
    z0 : initial depth [m], in [0, 200]
    speed : commanded surge speed [m/s]; 0 means the vehicle's cruise speed
    neutral : ballast the vehicle neutrally (B = W) instead of its published buoyancy
    recommended : use the vehicle's recommended gains
        (:meth:`auvlib.control.autopilot6_settings.AutopilotGains6.for_vehicle`) and ignore
        the four below
    Delta : depth guidance length [m], > 0
    k_theta : pitch gain [1/s], > 0
    k_q : pitch-rate gain [1/s], > 0
    k_I : depth integral gain [1/s], >= 0
    fin_belief : the fins' lift the autopilot believes, as a fraction of the true one, in
        [0.5, 1.5] (1: no model error)
    t_final : horizon [s], in (0, 3000]
    """

    vehicle: str = "remus100"
    depth: float = 20.0
    z0: float = 1.0
    speed: float = 0.0
    neutral: bool = False
    recommended: bool = True
    Delta: float = 4.0
    k_theta: float = 0.6
    k_q: float = 1.5
    k_I: float = 0.02
    fin_belief: float = 1.0
    t_final: float = 400.0

    def __post_init__(self):
        validate.choice("vehicle", self.vehicle, tuple(VEHICLES))
        for n in ("depth", "z0"):
            object.__setattr__(self, n, validate.real(n, getattr(self, n), 0.0, 200.0, unit="m"))
        object.__setattr__(self, "speed", validate.real("speed", self.speed, 0.0, 5.0, unit="m/s"))
        object.__setattr__(self, "neutral", validate.flag("neutral", self.neutral))
        object.__setattr__(self, "recommended", validate.flag("recommended", self.recommended))
        for n, unit in (("Delta", "m"), ("k_theta", "1/s"), ("k_q", "1/s")):
            object.__setattr__(self, n, validate.positive(n, getattr(self, n), unit, hi=100.0))
        object.__setattr__(self, "k_I", validate.nonnegative("k_I", self.k_I, "1/s", hi=10.0))
        object.__setattr__(
            self, "fin_belief", validate.real("fin_belief", self.fin_belief, 0.5, 1.5)
        )
        object.__setattr__(
            self, "t_final", validate.real("t_final", self.t_final, 0.0, 3000.0, lo_open=True)
        )


def vehicle_of(s: Settings):
    """The 6-DOF vehicle of the settings (neutrally ballasted if asked).

    Parameters
    ----------
    s : Settings
        The settings.

    Returns
    -------
    auvlib.sixdof.params.SixDofParams
    """
    d = VEHICLES[s.vehicle]
    return d.neutral() if s.neutral else d


def gains_of(s: Settings) -> ap.AutopilotGains6:
    """The autopilot gains of the settings.

    Parameters
    ----------
    s : Settings
        The settings.

    Returns
    -------
    AutopilotGains6
    """
    d = vehicle_of(s)
    if s.recommended:
        return ap.AutopilotGains6.for_vehicle(d)
    return ap.AutopilotGains6.for_vehicle(d, Delta=s.Delta, k_theta=s.k_theta, k_q=s.k_q, k_I=s.k_I)


@dataclass
class Outcome:
    """A widget run: the settings, the result, its depth figures; or an error message.

    Parameters
    ----------
    settings : Settings
        What was run.
    result : SimResult or None
        The run.
    summary : dict or None
        :func:`auvlib.control.autopilot6.depth_summary` of the run.
    speed : float or None
        The commanded speed [m/s].
    error : str or None
        Why nothing was run.
    """

    settings: Settings
    result: object = None
    summary: dict | None = None
    speed: float | None = None
    error: str | None = None


def simulate_settings(s: Settings) -> Outcome:
    """Run the settings; a setting the vehicle cannot fly gives an Outcome with ``error`` set.

    Parameters
    ----------
    s : Settings
        The settings.

    Returns
    -------
    Outcome
    """
    try:
        d = vehicle_of(s)
        speed = cruise_speed(d) if s.speed == 0.0 else s.speed
        top = math.sqrt(d.thrust_max / -d.X_uu)
        if speed > top:
            raise ValueError(
                f"speed must be <= {top:.3g} m/s, what {d.name}'s thrust limit holds; got {speed:g}"
            )
        believed = d.replace(
            Z_uuds=s.fin_belief * d.Z_uuds,
            M_uuds=s.fin_belief * d.M_uuds,
            name=f"{d.name} as the autopilot believes it",
        )
        loop = ap.autopilot6(d, ap.Command6(depth=s.depth, speed=speed), gains_of(s), believed)
        res = simulate(
            loop,
            ap.initial_state(loop, initial_state(speed, s.z0)),
            s.t_final,
            sample_dt=min(SAMPLE_DT, s.t_final),
        )
    except ValueError as e:
        return Outcome(s, error=str(e))
    return Outcome(s, res, ap.depth_summary(res, s.depth, d.stern_max), speed)


def describe(s: Settings) -> str:
    """A one-line title for the settings.

    Parameters
    ----------
    s : Settings
        The settings.

    Returns
    -------
    str
    """
    d = vehicle_of(s)
    speed = "cruise" if s.speed == 0.0 else f"{s.speed:g} m/s"
    g = "recommended gains" if s.recommended else (
        f"Delta {s.Delta:g} m, k_theta {s.k_theta:g}, k_q {s.k_q:g}, k_I {s.k_I:g} 1/s"
    )  # fmt: skip
    belief = "" if s.fin_belief == 1.0 else f", fins believed x{s.fin_belief:g}"
    return f"{d.name}, {s.z0:g} -> {s.depth:g} m at {speed}, {g}{belief}"


def _notes(o: Outcome) -> list:
    m = o.summary
    settle = "never" if m["settling_time_s"] is None else f"{m['settling_time_s']:.0f} s"
    div = f"; diverged at {o.result.divergences[0].t:.0f} s" if o.result.diverged else ""
    return [
        f"steady |error| {m['steady_max_abs_error_m']:.2g} m",
        f"overshoot {m['overshoot_m']:.2f} m",
        f"within 0.1 m after {settle}",
        f"max |delta_s| {m['stern_max_abs_rad']:.3f} of {m['stern_limit_rad']:.3f} rad{div}",
    ]


def outcome_figure(o: Outcome):
    """The figure of an Outcome: the dashboard, or a message for an invalid setting.

    Parameters
    ----------
    o : Outcome
        A widget run.

    Returns
    -------
    matplotlib.figure.Figure
    """
    if o.error is not None:
        return message_figure(o.error, title="Invalid setting: nothing simulated")
    d = vehicle_of(o.settings)
    return DepthDashboard().update(
        o.result, o.settings.depth, d.stern_max, describe(o.settings), _notes(o)
    )


def settings_figure(base: Settings | None = None, **changes):
    """Figure of the settings base (default :class:`Settings`) with changes applied; invalid
    values give a message figure rather than an exception.

    Parameters
    ----------
    base : Settings or None
        The settings.
    **changes
        Fields to change.

    Returns
    -------
    matplotlib.figure.Figure
    """
    try:
        s = replace(base or Settings(), **changes)
    except (ValueError, TypeError) as e:
        return message_figure(str(e), title="Invalid setting: nothing simulated")
    return outcome_figure(simulate_settings(s))


def controls(s: Settings | None = None) -> dict:
    """One ipywidgets control per :class:`Settings` field, initialised from s.

    Parameters
    ----------
    s : Settings or None
        Initial values (default :class:`Settings`).

    Returns
    -------
    dict
        Field name -> control.
    """
    s = s or Settings()
    lay = {"style": {"description_width": "initial"}, "continuous_update": False}

    def slider(name, lo, hi, step, label):
        return widgets.FloatSlider(
            value=getattr(s, name), min=lo, max=hi, step=step, description=label, **lay
        )

    return {
        "vehicle": widgets.Dropdown(options=tuple(VEHICLES), value=s.vehicle, description="AUV"),
        "depth": slider("depth", 0.0, 100.0, 1.0, "depth command [m]"),
        "z0": slider("z0", 0.0, 100.0, 1.0, "start depth [m]"),
        "speed": slider("speed", 0.0, 2.5, 0.1, "speed [m/s] (0: cruise)"),
        "neutral": widgets.Checkbox(value=s.neutral, description="neutral ballast B = W"),
        "recommended": widgets.Checkbox(value=s.recommended, description="recommended gains"),
        "Delta": slider("Delta", 0.5, 20.0, 0.5, "Δ [m]"),
        "k_theta": slider("k_theta", 0.05, 3.0, 0.05, "k_θ [1/s]"),
        "k_q": slider("k_q", 0.1, 5.0, 0.1, "k_q [1/s]"),
        "k_I": slider("k_I", 0.0, 0.2, 0.005, "k_I [1/s]"),
        "fin_belief": slider("fin_belief", 0.5, 1.5, 0.05, "fins believed ×"),
        "t_final": slider("t_final", 50.0, 1500.0, 50.0, "t_final [s]"),
    }


class LiveDepth:
    """Renders settings to PNG through one persistent :class:`auvlib.viz.sixdof.DepthDashboard`
    (made on first use): a control change costs the simulation plus one redraw."""

    def __init__(self):
        self.dash = None
        self.last = None

    def render(self, s: Settings, dpi: int = 72) -> bytes:
        """PNG bytes of the settings' run (or of a message for an invalid setting).

        Parameters
        ----------
        s : Settings
            The settings.
        dpi : int
            Resolution.

        Returns
        -------
        bytes
        """
        o = simulate_settings(s)
        self.last = o
        if o.error is not None:
            return figure_png(outcome_figure(o), dpi=dpi)
        if self.dash is None:
            self.dash = DepthDashboard(pyplot=False)
        d = vehicle_of(s)
        self.dash.update(o.result, s.depth, d.stern_max, describe(s), _notes(o))
        return self.dash.png(dpi=dpi)

    def show(self, **kw) -> None:
        """The interactive_output callback: display the PNG of the settings given as keyword
        arguments (one per :class:`Settings` field).

        Parameters
        ----------
        **kw
            Field name -> value.
        """
        try:
            s = Settings(**kw)
        except (ValueError, TypeError) as e:
            display(IPImage(data=figure_png(message_figure(str(e), "Invalid setting"))))
            return
        display(IPImage(data=self.render(s)))


def live_widget(s: Settings | None = None):
    """Controls and an ``interactive_output`` that re-simulates on every change (needs a kernel).

    Parameters
    ----------
    s : Settings or None
        Initial settings.

    Returns
    -------
    ipywidgets.VBox
    """
    c = controls(s)
    if sorted(c) != sorted(f.name for f in fields(Settings)):
        raise RuntimeError("controls and Settings disagree")
    out = widgets.interactive_output(LiveDepth().show, c)
    rows = [
        widgets.HBox([c["vehicle"], c["depth"], c["z0"], c["speed"]]),
        widgets.HBox([c["neutral"], c["recommended"], c["fin_belief"], c["t_final"]]),
        widgets.HBox([c["Delta"], c["k_theta"], c["k_q"], c["k_I"]]),
    ]
    return widgets.VBox([*rows, out])


def show_live_widget(s: Settings | None = None) -> None:
    """Display :func:`live_widget` (for a notebook cell tagged remove-output).

    Parameters
    ----------
    s : Settings or None
        Initial settings.
    """
    display(live_widget(s))


def gallery(field_name: str, values, base: Settings | None = None, fmt=None, description=None):
    """A precomputed slider over one :class:`Settings` field: one figure per value, rendered now,
    so the static page really changes (:func:`auvlib.widgets.precomputed.slider_gallery`).

    Parameters
    ----------
    field_name : str
        A :class:`Settings` field.
    values : sequence
        2 to 60 values of it.
    base : Settings or None
        The other settings (default :class:`Settings`).
    fmt : callable or None
        value -> slider label.
    description : str or None
        Line above the slider (default: what varies).

    Returns
    -------
    ipywidgets.VBox
    """
    names = [f.name for f in fields(Settings)]
    if field_name not in names:
        raise ValueError(f"field_name must be one of {names}, got {field_name!r}")
    base = base or Settings()
    desc = description or f"{describe(base)}; the slider sets {field_name} (precomputed)"
    return slider_gallery(
        lambda v: settings_figure(base, **{field_name: v}),
        field_name,
        list(values),
        description=desc,
        fmt=fmt,
        dpi=70,
    )
