"""auvlib.derivations.safety: the barrier condition holds where the filter is feasible, and the
same check fails with the filter off."""

import numpy as np
import pytest

from auvlib.control.formation.safety import pair_barrier
from auvlib.derivations import safety as ds


@pytest.fixture(scope="module")
def checks():
    return {m: ds.check(m, n=4000, seed=3) for m in ("cbf", "off")}


def test_rate_of_psi_1_is_right_in_both_modes(checks):
    for mode in ("cbf", "off"):
        for c in checks[mode]:
            assert c.rate.passed, c.summary()
            assert c.rate.max_rel_error < 1e-4


def test_condition_holds_with_the_filter_and_fails_without(checks):
    cbf, off = checks["cbf"], checks["off"]
    assert [c.pair for c in cbf] == [(0, 1), (0, 2), (1, 2)]
    for c in cbf:
        assert c.passed and c.holds_fraction == 1.0, c.summary()
        assert c.n_feasible > 0.8 * c.n and c.active_fraction > 0.2
    for c in off:
        assert not c.passed and c.holds_fraction < 0.95 and c.worst_margin < 0
        assert c.n_feasible == c.n


def test_pair_barrier_reads_the_distance():
    loop = ds.barrier_loop()
    lo, hi = ds.sampling_box(loop)
    X = 0.5 * (lo + hi)[None, :].repeat(2, axis=0)
    g = pair_barrier(loop, 1, 2, X)
    sf = loop.spec.safety
    assert np.allclose(g["h"], -(sf.barrier_distance**2))  # both followers at the box's centre
    with pytest.raises(ValueError, match="safety"):
        from auvlib import formation as fm
        from auvlib import paths
        from auvlib.control.formation import formation_loop

        plain = formation_loop(fm.triangle(2, 20.0), paths.make_path("circle", size=50.0))
        pair_barrier(plain, 1, 2, X[:, : plain.nx])
