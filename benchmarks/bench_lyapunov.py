"""Benchmark of the one-step Lyapunov check (issue 9): prints wall times and ratios of one run.

    .venv/bin/python benchmarks/bench_lyapunov.py [--repeat 5] [--sizes 10000,100000,1000000]

``auvlib.lyapunov.verify`` of the corrected law's steps "V1 corrected" .. "V4 corrected"
(:func:`auvlib.derivations.path_following.derivation_steps`: circle R = 50 m, the box of
:func:`~auvlib.derivations.path_following.sampling_box`, seed 1) on 10^4, 10^5 and 10^6
sampled states: sampling, the compiled pass over x and x +- h f(x), V, W, the mask and the
comparison, as the notebooks call it. Target: <= 1 s for 10^6 states on a 2-core machine.

The reference is the check as it ran before issue 9: the right-hand side and the signals
evaluated separately at x (four evaluations of the law per state) and the sample scaled by two
numpy passes; the current kernel takes both from one evaluation of the law (``rhs_signals``,
three per state) and scales the sample in one parallel pass. The two give
bit-identical reports (checked here). Each figure is the median of ``--repeat`` runs after a
warm-up (numba's compile or cache load excluded); the machines are shared and noisy, so compare
the ratios of one run.
"""

from __future__ import annotations

import argparse
import functools
import os
import statistics
import time

import numba
import numpy as np

from auvlib import lyapunov
from auvlib.derivations import path_following as dpf

STEPS = ("V1 corrected", "V2 corrected", "V3 corrected", "V4 corrected")


def median_time(f, repeat):
    times, out = [], None
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = f()
        times.append(time.perf_counter() - t0)
    return statistics.median(times), out


def _two_pass_scale(out, lo, width):
    # sample_box's scaling before issue 9: two serial numpy passes (the same numbers)
    out *= width
    out += lo


class unfused:
    """Within the block, verify runs as before issue 9: the rhs and the signals evaluated
    apart at x, the sample scaled by two numpy passes."""

    def __enter__(self):
        self.orig = lyapunov._rate_kernel, lyapunov._scale_rows
        lyapunov._rate_kernel = lambda rhs, signals: self.orig[0](rhs, signals, fuse=False)
        lyapunov._scale_rows = _two_pass_scale

    def __exit__(self, *exc):
        lyapunov._rate_kernel, lyapunov._scale_rows = self.orig


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=5, help="repeats per figure (median)")
    ap.add_argument("--sizes", default="10000,100000,1000000", help="comma-separated n")
    args = ap.parse_args(argv)
    sizes = [int(s) for s in args.sizes.split(",")]
    print(
        f"numba {numba.__version__}, {numba.get_num_threads()} threads "
        f"({numba.threading_layer() if hasattr(numba, 'threading_layer') else '?'}), "
        f"{os.cpu_count()} CPUs; load average {os.getloadavg()[0]:.2f}"
    )
    steps = dpf.derivation_steps()
    # warm-up: compile or load both kernels
    for name in STEPS:
        lyapunov.verify(steps[name], n=1000, seed=1)
        with unfused():
            lyapunov.verify(steps[name], n=1000, seed=1)
    print(f"{'step':<14}{'n':>9}{'check [s]':>11}{'reference [s]':>15}{'ratio':>7}  report")
    for name in STEPS:
        step = steps[name]
        for n in sizes:
            check = functools.partial(lyapunov.verify, step, n=n, seed=1)
            t_new, rep = median_time(check, args.repeat)
            with unfused():
                t_ref, ref = median_time(check, args.repeat)
            same = (
                rep.max_rel_error == ref.max_rel_error
                and rep.n == ref.n
                and np.array_equal(rep.numeric, ref.numeric)
            )
            assert same, f"{name}: the fused kernel changed the result"
            print(
                f"{name:<14}{n:>9}{t_new:>11.3f}{t_ref:>15.3f}{t_ref / t_new:>7.2f}  "
                f"{'PASS' if rep.passed else 'FAIL'}, {rep.n} states, "
                f"max rel error {rep.max_rel_error:.2g}"
            )
    print(f"load average after: {os.getloadavg()[0]:.2f}; target: check of 10^6 states <= 1 s")


if __name__ == "__main__":
    main()
