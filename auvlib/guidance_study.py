"""The guidance study of chapter 3: which law converges under which guidance and rudder limit.

Chapter 3's verdicts ("no fix makes the printed law converge", "the baseline limit-cycles under
the rudder limit") were first measured under one guidance setting only. This module runs every
law of the chapter under several settings of the approach angle (3.17),
alpha = -(1 - exp(-t/tau)) theta_a tanh(k_delta y_e), with and without the +-0.4 rad rudder
limit, on the acceptance scenarios (:func:`auvlib.control.path_following.acceptance_scenarios`),
and reduces every run to the metrics of :func:`auvlib.metrics.path_following_metrics`.

- Laws (:func:`study_laws`): the printed law with each set of fixes of
  :data:`auvlib.control.printed_law.FIXES` (none, each alone, (3.30) + (3.40), all three), the
  baseline and the corrected law. Every other setting is the law's default: in particular the
  **initial gains** are the law's defaults, i.e. the thesis's zeros (sec. 3.7) for the printed
  law and the positive nominal gains for the corrected law and the baseline.
- Guidance (:data:`SETTINGS`): ``steep`` (the printed law's library default, theta_a = 0.5 rad,
  k_delta = 1 1/m, tau = 1 s), ``aggressive`` (theta_a = 45 deg, k_delta = 0.1 1/m, tau = 10 s),
  ``gentle`` (45 deg, 0.05 1/m, 50 s), ``slow`` (45 deg, 0.02 1/m, 50 s) and ``gentle 30 deg``
  (the approach-angle variation). Every law takes the setting through its gains
  (the baseline's ``tau`` included).
- Limits (:data:`LIMITS`): ``unlimited`` and ``rudder 0.4 rad`` (the thrust limits of
  :class:`~auvlib.models.ActuatorLimits` with the latter).

The runs of one (law, scenario) pair are one batched :func:`auvlib.sim.simulate` call over all
(setting, limits) pairs: the settings and limits live in the parameter vector, so one compiled
right-hand side serves them all. :func:`convergence_map` does the same over a (k_delta, tau)
grid. This module is the scenario layer only; the figure is
:func:`auvlib.viz.path_following.plot_convergence_map`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from . import validate
from .control import path_following as pf
from .metrics import path_following_metrics
from .models import ActuatorLimits
from .sim import simulate

__all__ = [
    "GuidanceSetting",
    "AGGRESSIVE",
    "GENTLE",
    "SLOW",
    "STEEP",
    "GENTLE_30",
    "SETTINGS",
    "LIMITS",
    "PRINTED_FIX_SETS",
    "StudyLaw",
    "study_laws",
    "initial_gains",
    "build_loop",
    "StudyRow",
    "run_study",
    "select",
    "ConvergenceMap",
    "convergence_map",
    "OUTCOMES",
]


@dataclass(frozen=True)
class GuidanceSetting:
    """A setting of the approach angle (3.17).

    Parameters
    ----------
    name : str
        Label for tables.
    theta_a : float
        Largest approach angle [rad], in (0, pi/2].
    k_delta : float
        Steepness [1/m], > 0.
    tau : float
        Time constant of the start-up ramp 1 - exp(-t/tau) [s], >= 0 (0: no ramp).
    """

    name: str
    theta_a: float
    k_delta: float
    tau: float

    def __post_init__(self):
        if not isinstance(self.name, str):
            raise TypeError(f"name must be a str, got {type(self.name).__name__}")
        object.__setattr__(
            self,
            "theta_a",
            validate.real("theta_a", self.theta_a, 0.0, math.pi / 2, lo_open=True, unit="rad"),
        )
        object.__setattr__(self, "k_delta", validate.positive("k_delta", self.k_delta, "1/m"))
        object.__setattr__(self, "tau", validate.nonnegative("tau", self.tau, "s"))

    @property
    def text(self) -> str:
        """The setting in words, e.g. ``theta_a = 45 deg, k_delta = 0.1 1/m, tau = 10 s``."""
        return (
            f"theta_a = {math.degrees(self.theta_a):.0f} deg, k_delta = {self.k_delta:g} 1/m, "
            f"tau = {self.tau:g} s"
        )


#: The chapter's former default for every law's runs: steep approach, short ramp.
AGGRESSIVE = GuidanceSetting("aggressive", math.radians(45.0), 0.1, 10.0)
#: Half the steepness, a five times longer ramp.
GENTLE = GuidanceSetting("gentle", math.radians(45.0), 0.05, 50.0)
#: The slow approach that reproduces Table 3.4's order of reaching time.
SLOW = GuidanceSetting("slow", math.radians(45.0), 0.02, 50.0)
#: The printed law's library default (:class:`~auvlib.control.printed_law.ThesisGains`: ISR's
#: Medusa values, the thesis states none): the steepest setting of the study.
STEEP = GuidanceSetting("steep", 0.5, 1.0, 1.0)
#: The approach-angle variation of ``gentle``.
GENTLE_30 = GuidanceSetting("gentle 30 deg", math.radians(30.0), 0.05, 50.0)
#: The settings of the study's table.
SETTINGS = (STEEP, AGGRESSIVE, GENTLE, SLOW, GENTLE_30)
#: The actuator limits of the study.
LIMITS = {"unlimited": ActuatorLimits.unlimited(), "rudder 0.4 rad": ActuatorLimits()}

#: Label -> the errata repaired in the printed law (names of printed_law.FIXES). "(3.30) +
#: (3.40)" repairs F5, F6 of the thrust equation (3.30) and both slips of the gain law (3.40).
PRINTED_FIX_SETS = {
    "as printed": (),
    "F3": ("F3",),
    "F5, F6": ("F5_F6",),
    "gain law": ("gain_law",),
    "(3.30) + (3.40)": ("F5_F6", "gain_law"),
    "all three": ("F3", "F5_F6", "gain_law"),
}

#: Outcomes of a run, best first, judged on the steady error (the largest distance to the path
#: over the last 10 % of the run): below 0.1 m; below 1 m; completed but farther; stopped at the
#: step budget (not a divergence: e.g. chattering on the +-pi wrap of psi_bar); diverged (a state
#: left its bound, or the step size underflowed).
OUTCOMES = ("converges", "within 1 m", "bounded", "stopped", "diverges")


@dataclass(frozen=True)
class StudyLaw:
    """A law of the study.

    Parameters
    ----------
    label : str
        Label for tables, e.g. ``"printed, all three"``.
    law : str
        ``"thesis"``, ``"baseline"`` or ``"corrected"``.
    fixes : tuple of str
        Errata repaired (printed law only; names of printed_law.FIXES).
    """

    label: str
    law: str
    fixes: tuple = ()

    def __post_init__(self):
        validate.choice("law", self.law, ("thesis", "baseline", "corrected"))
        if isinstance(self.fixes, str):
            raise TypeError(f"fixes must be a tuple of names from {tuple(pf.FIXES)}")
        for f in self.fixes:
            validate.choice("fixes", f, tuple(pf.FIXES))
        if self.fixes and self.law != "thesis":
            raise ValueError(f"fixes apply to the printed law only, got law {self.law!r}")
        object.__setattr__(self, "fixes", tuple(self.fixes))


def study_laws(printed=tuple(PRINTED_FIX_SETS)) -> list:
    """The laws of the study: the printed law with the chosen fix sets, the baseline, the
    corrected law.

    Parameters
    ----------
    printed : sequence of str
        Keys of :data:`PRINTED_FIX_SETS` (default: all six).

    Returns
    -------
    list of StudyLaw
    """
    out = []
    for k in printed:
        validate.choice("printed", k, tuple(PRINTED_FIX_SETS))
        out.append(StudyLaw(f"printed, {k}", "thesis", PRINTED_FIX_SETS[k]))
    return out + [StudyLaw("baseline", "baseline"), StudyLaw("corrected", "corrected")]


def _gains(law: str, setting: GuidanceSetting):
    g = pf.default_gains(law)
    return replace(g, theta_a=setting.theta_a, k_delta=setting.k_delta, tau=setting.tau)


def initial_gains(law: str) -> tuple:
    """The initial gains (K_s, K_psi, K_u, K_r) [1/s] a law starts from in this study: its
    defaults (sec. 3.7's zeros for the printed law).

    Parameters
    ----------
    law : str
        ``"thesis"``, ``"baseline"`` or ``"corrected"``.

    Returns
    -------
    tuple of float
    """
    validate.choice("law", law, ("thesis", "baseline", "corrected"))
    g = pf.default_gains(law)
    return (g.K_s0, g.K_psi0, g.K_u0, g.K_r0)


def build_loop(law: StudyLaw, setting: GuidanceSetting, path, limits: ActuatorLimits):
    """The closed loop of one law under one guidance setting and limit.

    Parameters
    ----------
    law : StudyLaw
        The law and its fixes.
    setting : GuidanceSetting
        The approach angle's settings.
    path : auvlib.paths.Path
        The path.
    limits : ActuatorLimits
        The actuator limits.

    Returns
    -------
    auvlib.sim.ClosedLoop
    """
    if not isinstance(law, StudyLaw):
        raise TypeError(f"law must be a StudyLaw, got {type(law).__name__}")
    if not isinstance(setting, GuidanceSetting):
        raise TypeError(f"setting must be a GuidanceSetting, got {type(setting).__name__}")
    kw = {"fixes": law.fixes} if law.law == "thesis" else {}
    return pf.build(law.law, path, _gains(law.law, setting), limits=limits, **kw)


@dataclass(frozen=True)
class StudyRow:
    """One law, guidance setting, limit and scenario.

    Parameters
    ----------
    law : str
        The :class:`StudyLaw` label.
    setting : str
        The :class:`GuidanceSetting` name.
    limits : str
        A key of :data:`LIMITS` (or the caller's label).
    scenario : str
        The scenario's name.
    outcome : str
        One of :data:`OUTCOMES`.
    reaching_time_s : float or None
        Reaching time at 0.1 m [s].
    reaching_time_1m_s : float or None
        Reaching time at 1 m [s].
    steady_error_m : float or None
        Largest distance to the path over the last 10 % of the run [m] (None if the run did
        not complete).
    peak_rudder_rad : float
        Largest |applied delta_r| over the run [rad] (up to the stop if it did not complete).
    stop_reason : str
        :attr:`auvlib.sim.SimResult.stop_reason` of the run.
    t_final_s : float
        The run's length [s].
    """

    law: str
    setting: str
    limits: str
    scenario: str
    outcome: str
    reaching_time_s: float | None
    reaching_time_1m_s: float | None
    steady_error_m: float | None
    peak_rudder_rad: float
    stop_reason: str
    t_final_s: float


def _outcome(m) -> str:
    if m.stop_reason == "step_budget":
        return "stopped"
    if m.stop_reason != "completed":
        return "diverges"
    if m.cross_track_steady_m < 0.1:
        return "converges"
    return "within 1 m" if m.cross_track_steady_m < 1.0 else "bounded"


def _batch(loops, plant_state):
    X0 = np.array([pf.initial_state(lp, plant_state) for lp in loops])
    return loops[0].with_params(np.array([lp.params for lp in loops])), X0


def _check_run(t_final, sample_dt, max_steps):
    t_final = validate.positive("t_final", t_final, "s", hi=1e5)
    sample_dt = validate.real("sample_dt", sample_dt, 0.0, t_final, lo_open=True, unit="s")
    return t_final, sample_dt, validate.integer("max_steps", max_steps, 1)


def _metrics(res, i, path):
    r = res.run(i)
    return path_following_metrics(r, path), path_following_metrics(r, path, tol=1.0)


def run_study(
    laws,
    settings=SETTINGS,
    scenarios=None,
    limits=None,
    t_final: float = 1500.0,
    sample_dt: float = 1.0,
    max_steps: int = 20_000,
) -> list:
    """Run every (law, setting, limits, scenario) and return one :class:`StudyRow` each.

    Parameters
    ----------
    laws : sequence of StudyLaw
        The laws (e.g. :func:`study_laws`).
    settings : sequence of GuidanceSetting
        The guidance settings (default :data:`SETTINGS`).
    scenarios : sequence of auvlib.control.path_following.Scenario or None
        Default: all the acceptance scenarios.
    limits : dict or None
        Label -> ActuatorLimits (default :data:`LIMITS`).
    t_final : float
        Run length [s], > 0.
    sample_dt : float
        Output sampling [s] (the reaching times' resolution), in (0, t_final].
    max_steps : int
        Integrator steps allowed per run, >= 1; a run that needs more stops (outcome "stopped",
        stop reason "step_budget": the printed law's blow-ups are stiff).

    Returns
    -------
    list of StudyRow
    """
    t_final, sample_dt, max_steps = _check_run(t_final, sample_dt, max_steps)
    scenarios = pf.acceptance_scenarios() if scenarios is None else list(scenarios)
    limits = LIMITS if limits is None else dict(limits)
    settings, laws = list(settings), list(laws)
    if not laws or not settings or not scenarios or not limits:
        raise ValueError("laws, settings, scenarios and limits must each hold at least one entry")
    combos = [(s, ln, lim) for s in settings for ln, lim in limits.items()]
    rows = []
    for law in laws:
        for sc in scenarios:
            loops = [build_loop(law, s, sc.path, lim) for s, _, lim in combos]
            loop, X0 = _batch(loops, sc.plant_state)
            res = simulate(loop, X0, t_final, sample_dt=sample_dt, max_steps=max_steps)
            for i, (s, ln, _) in enumerate(combos):
                m, m1 = _metrics(res, i, sc.path)
                done = m.stop_reason == "completed"
                rows.append(
                    StudyRow(
                        law.label,
                        s.name,
                        ln,
                        sc.name,
                        _outcome(m),
                        m.reaching_time_s,
                        m1.reaching_time_s,
                        m.cross_track_steady_m if done else None,
                        max(-m.rudder_min_rad, m.rudder_max_rad),
                        m.stop_reason,
                        t_final,
                    )
                )
    return rows


def select(rows, **where) -> list:
    """The rows whose fields equal the given values, e.g. ``select(rows, law="baseline")``.

    Parameters
    ----------
    rows : sequence of StudyRow
        Rows of :func:`run_study`.
    **where
        Field name -> required value (a tuple or list: any of those values).

    Returns
    -------
    list of StudyRow
    """
    names = StudyRow.__dataclass_fields__
    for k in where:
        if k not in names:
            raise ValueError(f"select: unknown field {k!r}; fields: {tuple(names)}")

    def ok(r):
        return all(
            getattr(r, k) in v if isinstance(v, tuple | list) else getattr(r, k) == v
            for k, v in where.items()
        )

    return [r for r in rows if ok(r)]


@dataclass(frozen=True)
class ConvergenceMap:
    """Where one law converges in the (k_delta, tau) plane, on one scenario.

    Parameters
    ----------
    law : str
        The :class:`StudyLaw` label.
    scenario : str
        The scenario's name.
    limits : str
        Label of the actuator limits.
    theta_a : float
        The approach angle used [rad].
    k_delta : numpy.ndarray
        (n_k,) steepness values [1/m].
    tau : numpy.ndarray
        (n_tau,) ramp time constants [s].
    outcome : numpy.ndarray
        (n_k, n_tau) index into :data:`OUTCOMES` (0 = converges).
    reaching_time_s : numpy.ndarray
        (n_k, n_tau) reaching time at 0.1 m [s], inf where not reached.
    t_final_s : float
        The runs' length [s].
    """

    law: str
    scenario: str
    limits: str
    theta_a: float
    k_delta: np.ndarray
    tau: np.ndarray
    outcome: np.ndarray
    reaching_time_s: np.ndarray
    t_final_s: float

    @property
    def fraction_converged(self) -> float:
        """Fraction of the grid's cells that reach 0.1 m."""
        return float(np.mean(self.outcome == 0))


def convergence_map(
    law: StudyLaw,
    scenario,
    k_delta,
    tau,
    theta_a: float = math.radians(45.0),
    limits=None,
    t_final: float = 1500.0,
    sample_dt: float = 1.0,
    max_steps: int = 20_000,
) -> ConvergenceMap:
    """Simulate one law over a (k_delta, tau) grid on one scenario (one batched call).

    Parameters
    ----------
    law : StudyLaw
        The law.
    scenario : auvlib.control.path_following.Scenario
        Path and initial state.
    k_delta : array_like
        Steepness values [1/m], each > 0.
    tau : array_like
        Ramp time constants [s], each >= 0.
    theta_a : float
        Approach angle [rad], in (0, pi/2].
    limits : tuple or None
        (label, ActuatorLimits); default ("rudder 0.4 rad", ActuatorLimits()).
    t_final : float
        Run length [s], > 0.
    sample_dt : float
        Output sampling [s], in (0, t_final].
    max_steps : int
        Integrator steps allowed per run, >= 1.

    Returns
    -------
    ConvergenceMap
    """
    t_final, sample_dt, max_steps = _check_run(t_final, sample_dt, max_steps)
    kd = np.atleast_1d(validate.array("k_delta", k_delta, unit="1/m"))
    ta = np.atleast_1d(validate.array("tau", tau, unit="s"))
    if kd.ndim != 1 or ta.ndim != 1 or kd.size == 0 or ta.size == 0:
        raise ValueError("k_delta and tau must be non-empty 1-D sequences")
    label, lim = ("rudder 0.4 rad", LIMITS["rudder 0.4 rad"]) if limits is None else limits
    cells = [GuidanceSetting("map", theta_a, k, t) for k in kd for t in ta]
    loops = [build_loop(law, c, scenario.path, lim) for c in cells]
    loop, X0 = _batch(loops, scenario.plant_state)
    res = simulate(loop, X0, t_final, sample_dt=sample_dt, max_steps=max_steps)
    out = np.empty(len(cells), dtype=int)
    tr = np.full(len(cells), np.inf)
    for i in range(len(cells)):
        m, m1 = _metrics(res, i, scenario.path)
        out[i] = OUTCOMES.index(_outcome(m))
        if m.reaching_time_s is not None:
            tr[i] = m.reaching_time_s
    shape = (kd.size, ta.size)
    return ConvergenceMap(
        law.label,
        scenario.name,
        label,
        float(theta_a),
        kd,
        ta,
        out.reshape(shape),
        tr.reshape(shape),
        t_final,
    )
