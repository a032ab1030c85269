"""auvlib.lyapunov: the numerical check of claimed Lyapunov rates can pass and can fail."""

import numpy as np
import pytest

from auvlib import lyapunov as ly
from auvlib import paths
from auvlib.control import path_following as pf
from auvlib.derivations import path_following as dpf


def test_sample_box_is_seeded_and_inside():
    lo, hi = np.array([-1.0, 2.0, 5.0]), np.array([1.0, 3.0, 5.0])
    a = ly.sample_box(lo, hi, 1000, seed=3)
    b = ly.sample_box(lo, hi, 1000, seed=3)
    assert a.shape == (1000, 3) and np.array_equal(a, b)
    assert np.all(a >= lo) and np.all(a <= hi) and np.all(a[:, 2] == 5.0)
    assert not np.array_equal(a, ly.sample_box(lo, hi, 1000, seed=4))


@pytest.mark.parametrize(
    ("lo", "hi", "n", "match"),
    [
        ([0.0], [1.0, 2.0], 10, "equal length"),
        ([1.0], [0.0], 10, "hi >= lo"),
        ([np.nan], [0.0], 10, "finite"),
        ([0.0], [1.0], 0, "n must"),
        ([0.0], [1.0], 2.5, "n must"),
    ],
)
def test_sample_box_validation(lo, hi, n, match):
    with pytest.raises(ValueError, match=match):
        ly.sample_box(lo, hi, n)


def _linear():
    A = np.array([[-1.0, 2.0], [-2.0, -1.0]])

    def f(t, X):
        return X @ A.T

    def V(t, X):
        return 0.5 * np.sum(X**2, axis=1)

    return f, V


def test_check_rate_passes_a_true_claim_and_fails_a_false_one():
    f, V = _linear()
    X = ly.sample_box([-3, -3], [3, 3], 5000, seed=0)
    good = ly.check_rate(V, lambda t, X: -np.sum(X**2, axis=1), f, X, sign="nonpositive")
    assert good.passed and good.max_rel_error < 1e-8 and good.sign_fraction == 1.0
    # a missing factor: rate off by a factor 2
    bad = ly.check_rate(V, lambda t, X: -0.5 * np.sum(X**2, axis=1), f, X)
    assert not bad.passed and bad.max_rel_error == pytest.approx(1 / 3, rel=1e-5)
    # right rate, wrong sign claim
    f2 = lambda t, X: X  # noqa: E731  (an unstable field)
    wrong = ly.check_rate(V, lambda t, X: np.sum(X**2, axis=1), f2, X, sign="negative")
    assert wrong.rate_ok and not wrong.passed and wrong.sign_fraction < 0.01
    assert "FAIL" in wrong.summary() and "PASS" in good.summary()


def test_check_rate_mask_and_time_dependence():
    def f(t, X):
        return -t * X

    def V(t, X):
        return t * X[:, 0] ** 2

    def W(t, X):  # d/dt (t x^2) = x^2 + 2 t x (-t x)
        return X[:, 0] ** 2 - 2 * t**2 * X[:, 0] ** 2

    X = ly.sample_box([-1], [1], 2000, seed=1)
    r = ly.check_rate(V, W, f, X, t=2.0)
    assert r.passed
    m = ly.check_rate(V, W, f, X, t=2.0, mask=lambda t, X: X[:, 0] > 0)
    assert m.n + m.n_masked == 2000 and 0 < m.n < 2000


@pytest.mark.parametrize(
    ("kw", "match"), [({"sign": "positive"}, "sign"), ({"rtol": 0.0}, "rtol"), ({"h": -1}, "h")]
)
def test_check_rate_validation(kw, match):
    f, V = _linear()
    with pytest.raises(ValueError, match=match):
        ly.check_rate(V, V, f, np.ones((3, 2)), **kw)


def test_central_difference_error_shrinks_like_h_squared():
    # V = x^3 along x' = 1: dV/dt = 3 x^2, central-difference error exactly h^2
    def f(t, X):
        return np.ones_like(X)

    def V(t, X):
        return X[:, 0] ** 3

    X = np.array([[2.0]])
    e = [abs(ly.numerical_rate(V, f, 0.0, X, h=h)[0] - 12.0) for h in (1e-1, 1e-2)]
    assert e[0] == pytest.approx(1e-2, rel=1e-6) and e[1] == pytest.approx(1e-4, rel=1e-3)
    assert ly.default_step() == pytest.approx(6.055e-6, rel=1e-3)


def test_loop_field_matches_simulation_rhs_and_signals_select():
    c = paths.Circle(radius=50.0)
    loop = pf.corrected(c)
    x0 = pf.initial_state(loop, (0.0, -75.0, 0.3, 0.8, 0.05, 0.01))
    F = ly.loop_field(loop)(0.0, x0[None, :])
    dx = np.empty(loop.nx)
    loop.rhs.py_func(0.0, x0, np.atleast_2d(loop.params)[0], dx)
    assert np.allclose(F[0], dx)
    g = ly.loop_signals(loop, ("x_e", "y_e"))(0.0, x0[None, :])
    assert set(g) == {"x_e", "y_e"} and g["y_e"].shape == (1,)
    with pytest.raises(ValueError, match="names"):
        ly.loop_signals(loop, ("nope",))
    with pytest.raises(ValueError, match="names"):
        ly.loop_rate_data(loop, ("nope",))


def test_verify_reports_a_printed_step_failing_and_the_corrected_one_passing():
    steps = dpf.derivation_steps()
    bad = ly.verify(steps["V2 printed (3.21)"], n=20_000, seed=0)
    good = ly.verify(steps["V2 (3.21) signs of (3.18)"], n=20_000, seed=0)
    assert not bad.passed and good.passed
    assert bad.max_rel_error > 0.1 and good.max_rel_error < 1e-5
    assert ly.relative_error(np.array([1.0]), np.array([1.0]))[0] == 0.0


@pytest.mark.parametrize("name", ["V4 corrected", "V3 F5 F6 fixed (3.31)"])
def test_fused_kernel_gives_the_same_numbers_as_rhs_and_signals_apart(name):
    # verify takes f and the signals at x from one evaluation of the law (rhs_signals)
    step = dpf.derivation_steps()[name]
    loop = step.loop
    assert ly._fused_for(loop.rhs, loop.signals) is not None
    X = ly.sample_box(step.lo, step.hi, 3000, seed=5)
    cols = np.array([loop.signal_names.index(n) for n in ("psi_bar", "u_e", "T", "delta_r")])
    P = np.atleast_2d(loop.params)
    h = ly.default_step()
    args = (step.t, X, P, h, cols, len(loop.signal_names))
    fused = ly._rate_kernel(loop.rhs, loop.signals)(*args)
    apart = ly._rate_kernel(loop.rhs, loop.signals, fuse=False)(*args)
    assert np.array_equal(fused, apart, equal_nan=True)
    # and the centre row is the loop's signals, the +- rows the signals at x +- h f
    g = ly.loop_signals(loop, ["psi_bar"])(step.t, X)["psi_bar"]
    assert np.array_equal(fused[0, 0], g)
    F = ly.loop_field(loop)(step.t, X)
    gp = ly.loop_signals(loop, ["u_e"])(step.t + h, X + h * F)["u_e"]
    assert np.array_equal(fused[1, 1], gp)


def test_no_fused_kernel_for_a_loop_without_one():
    cur, cor, thesis = (pf.LAWS[k] for k in ("corrected-current", "corrected", "thesis"))
    assert not hasattr(cur, "rhs_signals")
    assert ly._fused_for(cur.rhs, cur.signals) is None
    assert ly._fused_for(cor.rhs, thesis.signals) is None  # not a pair of one module
    assert ly._fused_for(cor.rhs, cor.signals) is cor.rhs_signals


def test_sample_box_scaling_matches_numpy():
    lo, hi = np.array([-3.0, 0.5, 7.0]), np.array([2.0, 0.5, 9.5])
    a = ly.sample_box(lo, hi, 10_001, seed=9)
    b = np.random.default_rng(9).random((10_001, 3))
    b *= hi - lo
    b += lo
    assert np.array_equal(a, b)
