"""The separation campaign: seeded random starts of the acceptance scenarios, per safety mode.

Issue 17's target: over many seeded random starts per acceptance scenario
(:func:`~.scenarios.acceptance_scenarios`, the recommended defaults), how many runs come closer
than the safety radius, and what fraction forms within 900 s. Run i of a scenario starts from
:func:`~.starts.scattered_start` with seed ``seed + i`` (followers within 30 m of their places,
headings within 45 deg of the leader's, 0.5 m/s, at least 10 m apart), the same start for every
safety mode, so the modes are compared on the same draws.

The runs of one (scenario, mode) go in chunks, each one compiled batch (:func:`run_chunk`);
the chunks run in this process or on Dask (:func:`run_separation`, the cluster of
:func:`auvlib.cluster.connect`, as :mod:`auvlib.campaign` does for chapter 3), and the table is
the same either way: a run depends on its seed alone.

A run **comes closer** when any pair is below r_s at any sample (0.5 s); it **forms within
900 s** when every follower still active has a time to form (0.5 m, staying) of at most 900 s.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from ... import validate
from .safety import DEFAULT_RADIUS_HULLS, SAFETY_MODES, SafetyFilter, outside_safe_set
from .scenarios import FORM_TOLERANCE_M, acceptance_scenarios, build, metrics
from .starts import run, scattered_start

__all__ = [
    "FORM_WITHIN_900_S",
    "SeparationSpec",
    "run_chunk",
    "SeparationResult",
    "run_separation",
]

#: The issue's "formed within" time [s].
FORM_WITHIN_900_S = 900.0
_NAMES = tuple(sc.name for sc in acceptance_scenarios())


@dataclass(frozen=True)
class SeparationSpec:
    """What the separation campaign runs.

    Parameters
    ----------
    scenarios : tuple of str
        Acceptance scenarios by name ("thesis", "wedge", "line", "failure").
    modes : tuple of str
        Safety modes ("cbf", "heuristic", "off"); every mode runs every start.
    runs : int
        Starts per scenario, >= 1.
    seed : int
        Run i starts with seed + i, >= 0.
    radius_hulls : float
        Safety radius in hull lengths (:class:`~.safety.SafetyFilter`), in [1, 5].
    form_within : float
        A run must have formed by this time [s], > 0.
    chunk : int
        Runs per task (one compiled batch), >= 1.
    """

    scenarios: tuple = _NAMES
    modes: tuple = ("cbf",)
    runs: int = 100
    seed: int = 0
    radius_hulls: float = DEFAULT_RADIUS_HULLS
    form_within: float = FORM_WITHIN_900_S
    chunk: int = 25

    def __post_init__(self):
        sc = (self.scenarios,) if isinstance(self.scenarios, str) else tuple(self.scenarios)
        md = (self.modes,) if isinstance(self.modes, str) else tuple(self.modes)
        if not sc or not md:
            raise ValueError("scenarios and modes must name at least one each")
        for s in sc:
            validate.choice("scenarios", s, _NAMES)
        for m in md:
            validate.choice("modes", m, SAFETY_MODES)
        object.__setattr__(self, "scenarios", sc)
        object.__setattr__(self, "modes", md)
        object.__setattr__(self, "runs", validate.integer("runs", self.runs, 1, 10**6))
        object.__setattr__(self, "seed", validate.integer("seed", self.seed, 0, 2**31 - 1))
        object.__setattr__(self, "chunk", validate.integer("chunk", self.chunk, 1, 10**6))
        SafetyFilter(radius_hulls=self.radius_hulls)  # validates the radius
        object.__setattr__(
            self, "form_within", validate.positive("form_within", self.form_within, "s")
        )

    def safety(self, mode: str) -> SafetyFilter:
        """The :class:`~.safety.SafetyFilter` of a mode with this campaign's radius.

        Parameters
        ----------
        mode : str
            "cbf", "heuristic" or "off".
        """
        return SafetyFilter(mode, radius_hulls=self.radius_hulls)


def _scenario(name):
    return next(sc for sc in acceptance_scenarios() if sc.name == name)


def run_chunk(spec: SeparationSpec, scenario: str, mode: str, seeds) -> list:
    """Run the starts ``seeds`` of one scenario and mode as one compiled batch, in this process.

    Parameters
    ----------
    spec : SeparationSpec
        The campaign.
    scenario : str
        The scenario's name.
    mode : str
        The safety mode.
    seeds : sequence of int
        Start seeds.

    Returns
    -------
    list of dict
        One row per start: scenario, mode, seed, min_separation_m, violations (samples below
        r_s), closer (bool), formed_within (bool), time_to_form_s (None: never),
        start_outside_C (some pair starts outside the barrier's safe set, where the guarantee
        does not apply; "cbf" only, else False), cbf_infeasible_samples,
        cbf_active_samples, steps, stop_reason, wall_s (the chunk's wall time shared equally).
    """
    t0 = time.perf_counter()
    sc = _scenario(scenario)
    sf = spec.safety(mode)
    loop = build(sc, safety=sf)
    seeds = [int(s) for s in seeds]
    X0 = np.stack([scattered_start(loop, seed=s) for s in seeds])
    outside = outside_safe_set(loop, X0) if mode == "cbf" else np.zeros(len(seeds), bool)
    res = run(loop, X0, sc.t_final, parallel=False, max_steps=2_000_000)
    wall = (time.perf_counter() - t0) / len(seeds)
    rows = []
    for i, s in enumerate(seeds):
        ri = res.run(i)
        m = metrics(loop, ri, FORM_TOLERANCE_M)
        ttf = m.time_to_form_s
        stop = ri.stop_reason
        rows.append(
            {
                "scenario": scenario,
                "mode": mode,
                "seed": s,
                "min_separation_m": float(m.min_separation_m),
                "violations": int(np.sum(ri["min_separation"] < sf.radius)),
                "closer": bool(m.min_separation_m < sf.radius),
                "formed_within": stop == "completed"
                and ttf is not None
                and ttf <= spec.form_within,
                "time_to_form_s": ttf,
                "start_outside_C": bool(outside[i]),
                "cbf_infeasible_samples": int(np.sum(ri["cbf_infeasible"] > 0)),
                "cbf_active_samples": int(np.sum(ri["cbf_active"] > 0)),
                "steps": int(np.atleast_1d(ri.n_steps)[0]) if ri.n_steps is not None else -1,
                "stop_reason": stop,
                "wall_s": wall,
            }
        )
    return rows


@dataclass
class SeparationResult:
    """A separation campaign's table and how it ran.

    Attributes
    ----------
    spec : SeparationSpec
        What ran.
    rows : list of dict
        One row per (scenario, mode, start), sorted so.
    wall_s : float
        Wall time of the whole campaign [s].
    scheduler : str
        "in-process", "local" (an embedded LocalCluster) or the scheduler's address.
    workers : int
        Workers that ran it.
    """

    spec: SeparationSpec
    rows: list
    wall_s: float
    scheduler: str
    workers: int

    def summary(self) -> list:
        """One dict per (scenario, mode): runs, closer (runs below r_s), formed_within
        (fraction), min_separation_m (the closest over the runs), outside_C_starts (runs
        starting outside the safe set), infeasible_runs (runs with any infeasible instant),
        steps_max, run_s (mean compute time per run [s], one core).
        """
        out = []
        for sc in self.spec.scenarios:
            for md in self.spec.modes:
                rows = [r for r in self.rows if r["scenario"] == sc and r["mode"] == md]
                out.append(
                    {
                        "scenario": sc,
                        "mode": md,
                        "runs": len(rows),
                        "closer": sum(r["closer"] for r in rows),
                        "formed_within": sum(r["formed_within"] for r in rows) / len(rows),
                        "min_separation_m": min(r["min_separation_m"] for r in rows),
                        "outside_C_starts": sum(r["start_outside_C"] for r in rows),
                        "infeasible_runs": sum(r["cbf_infeasible_samples"] > 0 for r in rows),
                        "steps_max": max(r["steps"] for r in rows),
                        "run_s": float(np.mean([r["wall_s"] for r in rows])),
                    }
                )
        return out


def _tasks(spec):
    for sc in spec.scenarios:
        for md in spec.modes:
            for a in range(0, spec.runs, spec.chunk):
                seeds = range(spec.seed + a, spec.seed + min(spec.runs, a + spec.chunk))
                yield sc, md, list(seeds)


def run_separation(
    spec: SeparationSpec, scheduler: str = "in-process", workers: int | None = None
) -> SeparationResult:
    """Run a separation campaign.

    Parameters
    ----------
    spec : SeparationSpec
        The campaign.
    scheduler : str
        "in-process" (default, no Dask), "local" (an embedded ``distributed.LocalCluster``,
        :func:`auvlib.cluster.connect`) or a Dask scheduler's address.
    workers : int or None
        Workers of the embedded LocalCluster; only with "local".

    Returns
    -------
    SeparationResult
    """
    if not isinstance(spec, SeparationSpec):
        raise TypeError(f"spec must be a SeparationSpec, got {type(spec).__name__}")
    if not isinstance(scheduler, str):
        raise TypeError(f"scheduler must be a string, got {scheduler!r}")
    if workers is not None and scheduler != "local":
        raise ValueError("workers applies to scheduler='local' only")
    tasks = list(_tasks(spec))
    t0 = time.perf_counter()
    rows = []
    if scheduler == "in-process":
        nw = 1
        for sc, md, seeds in tasks:
            rows += run_chunk(spec, sc, md, seeds)
    else:
        from ...cluster import connect

        client = connect(scheduler, workers=workers)
        try:
            nw = max(1, len(client.scheduler_info().get("workers", {})))
            futures = [client.submit(run_chunk, spec, *tk, pure=False) for tk in tasks]
            for fut in futures:
                rows += fut.result()
        finally:
            cluster = client.cluster if scheduler == "local" else None
            client.close()
            if cluster is not None:
                cluster.close()
    osc = {s: k for k, s in enumerate(spec.scenarios)}
    omd = {m: k for k, m in enumerate(spec.modes)}
    rows.sort(key=lambda r: (osc[r["scenario"]], omd[r["mode"]], r["seed"]))
    return SeparationResult(spec, rows, time.perf_counter() - t0, scheduler, nw)
