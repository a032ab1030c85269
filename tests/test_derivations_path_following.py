"""The derivation of sec. 3.6 (auvlib.derivations.path_following): every step V1 -> V4 checked
along its closed loop, the printed ones failing and the corrected ones passing."""

import pytest

from auvlib import lyapunov
from auvlib.derivations import path_following as dpf

STEPS = dpf.derivation_steps()


@pytest.mark.parametrize("name", list(STEPS))
def test_derivation_steps_match_what_we_found(name):
    step = STEPS[name]
    rep = lyapunov.verify(step, n=40_000, seed=1)
    assert rep.n > 200, "too few states inside the step's mask to decide"
    assert rep.passed == step.expect_pass, rep.summary()
    if step.expect_pass:
        assert rep.max_rel_error < 1e-4
    else:
        assert rep.max_rel_error > 1e-2 or rep.sign_fraction < 1.0 or rep.numeric_sign_fraction < 1


def test_derivation_covers_the_errata():
    names = set(STEPS)
    for n in (
        "V1 printed (3.16)",
        "V2 printed (3.21)",
        "V2 printed F3 (3.23)",
        "V3 printed F5 F6 (3.31)",
        "V4 printed (3.35)",
    ):
        assert n in names and not STEPS[n].expect_pass
    for n in ("V1 corrected", "V2 corrected", "V3 corrected", "V4 corrected"):
        assert n in names and STEPS[n].expect_pass


def test_path_window_covers_closed_paths_whole_and_open_paths_for_200_m():
    from auvlib import paths

    xs, ys, s_hi = dpf.path_window(paths.Circle(radius=50.0))
    assert s_hi == pytest.approx(2 * 3.141592653589793 * 50.0)
    assert xs.min() == pytest.approx(-50.0, abs=1.0) and ys.max() == pytest.approx(50.0, abs=1.0)
    xs, ys, s_hi = dpf.path_window(paths.make_path("line"))
    assert s_hi == 200.0 and xs.max() - xs.min() == pytest.approx(200.0, rel=1e-6)
