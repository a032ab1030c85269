"""Benchmark of issue 17's Separation target: seeded random starts of every acceptance scenario,
per safety mode, the runs closer than the safety radius, the fraction formed within 900 s, and
the time a 1000-start campaign of one scenario takes on this machine.

    .venv/bin/python benchmarks/bench_formation_safety.py [--runs N] [--modes cbf,heuristic,off]
        [--scenarios thesis,wedge,line,failure] [--scheduler local|in-process] [--workers W]

Settings (stated because the figures depend on them): the recommended defaults of every
scenario (:mod:`auvlib.control.formation.scenarios`: backstepping follower, chapter 3's
corrected leader at 1 m/s, 20 m spacing, each scenario's own run length: 900 s, 900 s, 1400 s,
1000 s), safety radius 1.2 hull lengths = 5.06 m, the barrier filter's defaults (look-ahead
0.25 L, lambda = 0.1 1/s); run i starts from ``scattered_start(seed=i)`` (followers within 30 m
of their places, headings +-45 deg, 0.5 m/s, at least 10 m apart), the same starts for every
mode; dopri5, rtol 1e-6, atol 1e-8, samples every 0.5 s; chunks of min(25, N) runs.

The kernels are compiled (and cached) by a warm-up before anything is timed. "run s" is the
mean compute time of one run on one core (a chunk's wall time over its runs); "1000 runs" is
1000 x run s / workers, the extrapolation to the issue's target (<= 2 min per scenario); the
campaign's own wall time is printed too. "out C" counts the starts (cbf only) where some pair
is outside the barrier's safe set C = {h >= 0, psi_1 >= 0}, from which nothing is guaranteed;
"infeas." the runs with an instant at which some follower's program had no feasible command.
Machines are shared: compare ratios within one run.
"""

from __future__ import annotations

import argparse
import time

from auvlib.control.formation.separation import SeparationSpec, run_chunk, run_separation

TARGET_RUNS = 1000
TARGET_S = 120.0


def _warm(spec: SeparationSpec) -> float:
    """Compile (and cache on disk) the batch kernels of every scenario and mode in-process."""
    t0 = time.perf_counter()
    for sc in spec.scenarios:
        for md in spec.modes:
            run_chunk(spec, sc, md, [spec.seed])
    return time.perf_counter() - t0


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=100, help="starts per scenario (default 100)")
    ap.add_argument("--modes", default="cbf,heuristic,off", help="safety modes, comma-separated")
    ap.add_argument(
        "--scenarios", default="thesis,wedge,line,failure", help="scenarios, comma-separated"
    )
    ap.add_argument("--scheduler", default="local", help="local (LocalCluster) or in-process")
    ap.add_argument("--workers", type=int, default=2, help="LocalCluster workers (default 2)")
    args = ap.parse_args(argv)
    spec = SeparationSpec(
        scenarios=tuple(args.scenarios.split(",")),
        modes=tuple(args.modes.split(",")),
        runs=args.runs,
        chunk=min(25, args.runs),
    )
    warm = _warm(spec)
    print(f"warm-up (compile, cache) {warm:.1f} s")
    res = run_separation(
        spec, args.scheduler, workers=args.workers if args.scheduler == "local" else None
    )
    nw = res.workers
    print(
        f"campaign: {len(res.rows)} runs in {res.wall_s:.1f} s wall, scheduler {res.scheduler}, "
        f"{nw} worker(s)"
    )
    head = (
        f"{'scenario':<9} {'mode':<10} {'runs':>5} {'closer':>6} {'formed<=900s':>12} "
        f"{'min sep m':>9} {'out C':>5} {'infeas.':>7} {'steps max':>9} {'run s':>6} "
        f"{'1000 runs s':>11}"
    )
    print(head)
    print("-" * len(head))
    for s in res.summary():
        est = TARGET_RUNS * s["run_s"] / nw
        print(
            f"{s['scenario']:<9} {s['mode']:<10} {s['runs']:>5} {s['closer']:>6} "
            f"{100 * s['formed_within']:>11.1f}% {s['min_separation_m']:>9.2f} "
            f"{s['outside_C_starts']:>5} {s['infeasible_runs']:>7} {s['steps_max']:>9} "
            f"{s['run_s']:>6.3f} {est:>11.0f}"
        )
    print(
        f"target: 0 runs closer than the radius, >= 99 % formed within 900 s, "
        f"{TARGET_RUNS} runs of one scenario in <= {TARGET_S:.0f} s"
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
