"""Monte Carlo robustness campaigns: N seeded draws of (start, current, model error, noise) for
one or more path-following laws, run as chunks of compiled batches, on Dask distributed.

Every draw is seeded by (campaign seed, draw index) alone (:func:`draw`), never by the worker or
the chunk that runs it, and every run of a batch integrates on its own (the engine's batches
share no steps), so a campaign gives the same table whichever cluster runs it, with however
many workers, and in-process (:func:`run_campaign` with ``scheduler="in-process"``).

A draw (:class:`Draw`) picks

- one of chapter 3's acceptance scenarios
  (:func:`auvlib.control.path_following.acceptance_scenarios`) uniformly, and moves its
  start by up to ``start_offset`` m and its heading by up to ``start_heading`` rad (uniform);
- a constant current of speed uniform in [0, current_max] and direction uniform in [0, 2 pi);
- an independent factor uniform in [1 - param_error, 1 + param_error] on each of the 14
  hydrodynamic coefficients of the plant (not m, I_z), and a rudder effectiveness uniform in
  ``rudder_effectiveness`` (:class:`auvlib.disturbances.ModelError`; the law keeps the nominal
  model);
- with ``noise="nominal"``, the measurement errors :data:`auvlib.disturbances.NOMINAL_NOISE`
  with the draw's own seed.

A run succeeds when it comes within ``tolerance`` of the path by ``success_time`` and stays
there until ``t_final`` (the issue's "within 0.5 m of the path by 1000 s, and staying there":
the default runs 1200 s to see the staying).

Results go to a tidy table, one row per run (:meth:`CampaignResult.write`: Parquet with pyarrow,
else CSV); :meth:`CampaignResult.summary` gives the CLI's figures.
"""

from __future__ import annotations

import csv
import dataclasses
import math
import time
from dataclasses import dataclass, field

import numpy as np

from . import validate
from .cluster import connect
from .control import path_following as pf
from .disturbances import NOMINAL_NOISE, Disturbances, ModelError, RealWater
from .metrics import distance_to_path, reaching_time
from .models import Current
from .params import COEFFICIENT_ORDER, INFANTE, VehicleParams
from .sim import simulate

__all__ = [
    "HYDRODYNAMIC",
    "CampaignSpec",
    "Draw",
    "draw",
    "run_chunk",
    "CampaignResult",
    "run_campaign",
]

#: The coefficients a draw perturbs: all of (3.2)-(3.4) but the rigid-body m and I_z.
HYDRODYNAMIC = tuple(c for c in COEFFICIENT_ORDER if c not in ("m", "I_z"))
NOISE = ("off", "nominal")
#: The campaign's integrator tolerances (chapter 4's formation runs use the same): the metrics
#: are decimetres, the runs thousands.
RTOL, ATOL = 1e-6, 1e-8


@dataclass(frozen=True)
class CampaignSpec:
    """What a campaign draws and how it judges a run.

    Parameters
    ----------
    laws : tuple of str
        Laws of :data:`auvlib.control.path_following.LAWS` (each runs every draw).
    runs : int
        Number of draws N, >= 1.
    seed : int
        The campaign's seed, >= 0.
    param_error : float
        Half-width of the uniform coefficient factors, in [0, 0.9].
    rudder_effectiveness : tuple of float
        Range (lo, hi) of the plant's rudder effectiveness, 0 < lo <= hi <= 2.
    current_max : float
        Largest current speed [m/s], in [0, 0.9 u_d).
    noise : str
        "off" or "nominal".
    start_offset : float
        Largest move of the scenario's start position [m], >= 0.
    start_heading : float
        Largest change of its heading [rad], in [0, pi].
    t_final : float
        Run length [s], > success_time.
    success_time : float
        A run must be within ``tolerance`` from this time on [s], > 0.
    tolerance : float
        Distance to the path that counts as on it [m], > 0.
    chunk : int
        Draws per task (one compiled batch), >= 1.
    params : VehicleParams
        The nominal vehicle (what the laws believe).
    """

    laws: tuple = ("corrected-current",)
    runs: int = 100
    seed: int = 0
    param_error: float = 0.2
    rudder_effectiveness: tuple = (0.7, 1.0)
    current_max: float = 0.2
    noise: str = "nominal"
    start_offset: float = 10.0
    start_heading: float = math.pi / 4
    t_final: float = 1200.0
    success_time: float = 1000.0
    tolerance: float = 0.5
    chunk: int = 50
    params: VehicleParams = field(default=INFANTE, compare=False, repr=False)

    def __post_init__(self):
        laws = (self.laws,) if isinstance(self.laws, str) else tuple(self.laws)
        if not laws:
            raise ValueError("laws must name at least one law")
        for law in laws:
            validate.choice("law", law, tuple(pf.LAWS))
        object.__setattr__(self, "laws", laws)
        object.__setattr__(self, "runs", validate.integer("runs", self.runs, 1, 10_000_000))
        object.__setattr__(self, "seed", validate.integer("seed", self.seed, 0, 2**63 - 1))
        object.__setattr__(
            self, "param_error", validate.real("param_error", self.param_error, 0.0, 0.9)
        )
        try:
            lo, hi = self.rudder_effectiveness
        except (TypeError, ValueError):
            raise TypeError(
                f"rudder_effectiveness must be a pair (lo, hi), got {self.rudder_effectiveness!r}"
            ) from None
        lo = validate.real("rudder_effectiveness[0]", lo, 0.0, 2.0, lo_open=True)
        hi = validate.real("rudder_effectiveness[1]", hi, lo, 2.0)
        object.__setattr__(self, "rudder_effectiveness", (lo, hi))
        u_d = 1.0
        object.__setattr__(
            self,
            "current_max",
            validate.real(
                "current_max", self.current_max, 0.0, 0.9 * u_d, hi_open=True, unit="m/s"
            ),
        )
        validate.choice("noise", self.noise, NOISE)
        object.__setattr__(
            self, "start_offset", validate.nonnegative("start_offset", self.start_offset, "m")
        )
        object.__setattr__(
            self,
            "start_heading",
            validate.real("start_heading", self.start_heading, 0.0, math.pi, unit="rad"),
        )
        object.__setattr__(
            self, "success_time", validate.positive("success_time", self.success_time, "s")
        )
        object.__setattr__(
            self,
            "t_final",
            validate.real("t_final", self.t_final, self.success_time, 1e6, lo_open=True, unit="s"),
        )
        object.__setattr__(self, "tolerance", validate.positive("tolerance", self.tolerance, "m"))
        object.__setattr__(self, "chunk", validate.integer("chunk", self.chunk, 1, 100_000))
        if not isinstance(self.params, VehicleParams):
            raise TypeError(f"params must be a VehicleParams, got {type(self.params).__name__}")


@dataclass(frozen=True)
class Draw:
    """One draw of a campaign.

    Parameters
    ----------
    index : int
        Its index in the campaign.
    scenario : int
        Index into the acceptance scenarios.
    start : tuple of float
        The plant's initial state [x, y, psi, u, v, r] (SI).
    current : tuple of float
        The constant current (V_x, V_y) [m/s].
    factors : dict
        Coefficient -> factor of the plant's value.
    rudder_effectiveness : float
        The plant's rudder effectiveness.
    noise_seed : int or None
        Seed of the measurement errors (None: no noise).
    """

    index: int
    scenario: int
    start: tuple
    current: tuple
    factors: dict
    rudder_effectiveness: float
    noise_seed: int | None

    def water(self, horizon: float) -> RealWater:
        """The draw's model error and disturbances for runs of ``horizon`` seconds.

        Parameters
        ----------
        horizon : float
            Run length [s].

        Returns
        -------
        RealWater
        """
        noise = None
        if self.noise_seed is not None:
            noise = dataclasses.replace(NOMINAL_NOISE, seed=self.noise_seed)
        return RealWater(
            ModelError(dict(self.factors), self.rudder_effectiveness),
            Disturbances(noise=noise) if noise is not None else None,
            horizon,
        )


_SCENARIOS = pf.acceptance_scenarios()


def draw(spec: CampaignSpec, index: int) -> Draw:
    """Draw ``index`` of a campaign: seeded by (spec.seed, index) only (module docstring).

    Parameters
    ----------
    spec : CampaignSpec
        The campaign.
    index : int
        The draw, in [0, spec.runs).

    Returns
    -------
    Draw
    """
    index = validate.integer("index", index, 0, spec.runs - 1)
    rng = np.random.default_rng([spec.seed, index])
    k = int(rng.integers(len(_SCENARIOS)))
    sc = _SCENARIOS[k]
    x, y, psi, u, v, r = sc.plant_state
    rho = spec.start_offset * math.sqrt(rng.random())
    th = 2.0 * math.pi * rng.random()
    start = (
        x + rho * math.cos(th),
        y + rho * math.sin(th),
        psi + spec.start_heading * (2.0 * rng.random() - 1.0),
        u,
        v,
        r,
    )
    speed = spec.current_max * rng.random()
    direction = 2.0 * math.pi * rng.random()
    current = (speed * math.cos(direction), speed * math.sin(direction))
    e = spec.param_error
    factors = {c: float(1.0 + e * (2.0 * rng.random() - 1.0)) for c in HYDRODYNAMIC}
    lo, hi = spec.rudder_effectiveness
    eff = float(lo + (hi - lo) * rng.random())
    noise_seed = int(rng.integers(2**31)) if spec.noise == "nominal" else None
    return Draw(index, k, start, current, factors, eff, noise_seed)


def _row(spec, law, d, res, path) -> dict:
    stop = res.stop_reason
    diverged = stop == "diverged"
    # a run cut short (step budget, underflow) is not a divergence, but it has no figures either
    done = stop == "completed"
    t = res.t
    dist = distance_to_path(path, res["x"], res["y"]) if t.size else np.zeros(0)
    tr = None if not done or t.size == 0 else reaching_time(t, dist, spec.tolerance)
    late = t >= spec.success_time
    steady = float(np.max(dist[late])) if (done and late.any()) else math.inf
    return {
        "law": law,
        "run": d.index,
        "scenario": _SCENARIOS[d.scenario].name,
        "current_x_mps": d.current[0],
        "current_y_mps": d.current[1],
        "current_speed_mps": math.hypot(*d.current),
        "rudder_effectiveness": d.rudder_effectiveness,
        "noise": d.noise_seed is not None,
        "diverged": diverged,
        "reach_time_s": tr,  # None: never reached (null in the table)
        "cross_track_steady_m": steady,
        "success": bool(tr is not None and tr <= spec.success_time),
        "steps": int(res.n_steps[0]) if res.n_steps is not None else -1,
        "stop_reason": stop,
    }


def run_chunk(spec: CampaignSpec, law: str, indices) -> list:
    """Run the draws ``indices`` of one law as compiled batches (one per path) in this process.

    Parameters
    ----------
    spec : CampaignSpec
        The campaign.
    law : str
        The law.
    indices : sequence of int
        The draws.

    Returns
    -------
    list of dict
        One row per draw (the table's columns).
    """
    draws = [draw(spec, int(i)) for i in indices]
    rows = []
    by_path: dict = {}
    for d in draws:
        by_path.setdefault(id(_SCENARIOS[d.scenario].path), []).append(d)
    for group in by_path.values():
        path = _SCENARIOS[group[0].scenario].path
        loops = [
            pf.build(
                law,
                path,
                params=spec.params,
                current=Current(*d.current),
                water=d.water(spec.t_final),
            )
            for d in group
        ]
        P = np.stack([np.atleast_2d(lp.params)[0] for lp in loops])
        X0 = np.stack([pf.initial_state(lp, d.start) for lp, d in zip(loops, group, strict=True)])
        res = simulate(
            loops[0].with_params(P),
            X0,
            spec.t_final,
            sample_dt=1.0,
            rtol=RTOL,
            atol=ATOL,
            max_steps=2_000_000,
            parallel=False,
        )
        for i, d in enumerate(group):
            rows.append(_row(spec, law, d, res.run(i), path))
    return rows


@dataclass
class CampaignResult:
    """A campaign's table and how it was run.

    Attributes
    ----------
    spec : CampaignSpec
        What was drawn.
    rows : list of dict
        One row per (law, draw), sorted by law then draw.
    wall_s : float
        Wall time of the campaign [s].
    scheduler : str
        "in-process", "local" (an embedded LocalCluster) or the scheduler's address.
    workers : int
        Number of workers that ran it.
    """

    spec: CampaignSpec
    rows: list
    wall_s: float
    scheduler: str
    workers: int

    def summary(self, law: str | None = None) -> dict:
        """The CLI's figures for one law (default: the first).

        Parameters
        ----------
        law : str or None
            The law.

        Returns
        -------
        dict
            ``law``, ``runs``, ``seed``, ``success_rate``, ``reach_time_s_median``,
            ``cross_track_steady_m_p95``, ``diverged`` (None where no run gives a value).
        """
        law = self.spec.laws[0] if law is None else validate.choice("law", law, self.spec.laws)
        rows = [r for r in self.rows if r["law"] == law]
        reach = np.array([r["reach_time_s"] for r in rows if r["success"]])
        steady = np.array([r["cross_track_steady_m"] for r in rows])
        finite = steady[np.isfinite(steady)]
        return {
            "law": law,
            "runs": len(rows),
            "seed": self.spec.seed,
            "success_rate": sum(r["success"] for r in rows) / len(rows),
            "reach_time_s_median": float(np.median(reach)) if reach.size else None,
            "cross_track_steady_m_p95": (
                float(np.percentile(finite, 95)) if finite.size == steady.size else None
            ),
            "diverged": sum(r["diverged"] for r in rows),
        }

    def write(self, path) -> str:
        """Write the table: Parquet (pyarrow) unless the name ends in ``.csv`` or pyarrow is
        missing (then CSV, with the suffix changed to ``.csv``).

        Parameters
        ----------
        path : str or os.PathLike
            Where to write.

        Returns
        -------
        str
            The file written.
        """
        from pathlib import Path

        path = Path(path)
        if path.suffix.lower() != ".csv":
            try:
                import pyarrow as pa
                import pyarrow.parquet as pq
            except ImportError:
                path = path.with_suffix(".csv")
            else:
                pq.write_table(pa.Table.from_pylist(self.rows), path)
                return str(path)
        with open(path, "w", newline="") as fh:
            w = csv.DictWriter(fh, fieldnames=list(self.rows[0]))
            w.writeheader()
            w.writerows(self.rows)
        return str(path)


def _chunks(spec):
    for law in spec.laws:
        for a in range(0, spec.runs, spec.chunk):
            yield law, list(range(a, min(spec.runs, a + spec.chunk)))


def run_campaign(
    spec: CampaignSpec,
    scheduler: str = "local",
    progress: bool = True,
    workers: int | None = None,
) -> CampaignResult:
    """Run a campaign.

    Parameters
    ----------
    spec : CampaignSpec
        The campaign.
    scheduler : str
        "in-process" (this process, no Dask), "local" (an embedded ``distributed.
        LocalCluster``, one worker per core) or the address of an existing Dask scheduler
        (``dask scheduler`` / ``dask worker``).
    progress : bool
        Show a progress bar (tqdm: a text bar in a terminal, a widget in a notebook).
    workers : int or None
        Workers of the embedded LocalCluster (:func:`connect`); only with "local".

    Returns
    -------
    CampaignResult
    """
    if not isinstance(spec, CampaignSpec):
        raise TypeError(f"spec must be a CampaignSpec, got {type(spec).__name__}")
    if not isinstance(scheduler, str):
        raise TypeError(f"scheduler must be a string, got {scheduler!r}")
    validate.flag("progress", progress)
    if workers is not None and scheduler != "local":
        raise ValueError("workers applies to scheduler='local' only")
    from tqdm.auto import tqdm

    tasks = list(_chunks(spec))
    bar = tqdm(total=spec.runs * len(spec.laws), unit="run", disable=not progress)
    t0 = time.perf_counter()
    rows = []
    if scheduler == "in-process":
        workers = 1
        for law, idx in tasks:
            rows += run_chunk(spec, law, idx)
            bar.update(len(idx))
    else:
        from distributed import as_completed

        from .cluster import abandon

        client = connect(scheduler, workers=workers)
        futures = {}
        try:
            workers = max(1, len(client.scheduler_info().get("workers", {})))
            futures = {
                client.submit(run_chunk, spec, law, idx, pure=False): len(idx) for law, idx in tasks
            }
            for fut in as_completed(futures):
                rows += fut.result()
                bar.update(futures[fut])
        except BaseException:
            # Ctrl-C or a failed run: a graceful close would wait seconds for the busy workers
            abandon(client, list(futures), local=scheduler == "local")
            raise
        finally:
            cluster = client.cluster if scheduler == "local" else None
            client.close()
            if cluster is not None:
                cluster.close()
    bar.close()
    order = {law: k for k, law in enumerate(spec.laws)}
    rows.sort(key=lambda r: (order[r["law"]], r["run"]))
    return CampaignResult(spec, rows, time.perf_counter() - t0, scheduler, workers)
