"""The closure of the corrected law's proof (auvlib.derivations.proof_closure): every step
checked along its loop, the wrong variants rejected, the cascade's inequalities holding."""

from dataclasses import replace

import numpy as np
import pytest

from auvlib import lyapunov
from auvlib.control import path_following as pf
from auvlib.derivations import OutcomeChanged, check
from auvlib.derivations import proof_closure as pc

STEPS = pc.closure_steps()


@pytest.mark.parametrize("name", list(STEPS))
def test_closure_steps_match_what_we_found(name):
    step = STEPS[name]
    rep = lyapunov.verify(step, n=20_000, seed=1)
    assert rep.n > 10_000
    assert rep.passed == step.expect_pass, rep.summary()
    assert name.startswith("wrong: ") == (not step.expect_pass)
    if not step.expect_pass:
        assert rep.max_rel_error > 1e-2 or rep.sign_fraction < 1.0


def test_every_step_is_checked_on_both_loops():
    for k in range(1, 8):
        named = [n for n in STEPS if n.startswith(f"{k} ")]
        assert any("(gamma = 0)" in n for n in named) and any("(gamma > 0)" in n for n in named)


def test_a_wrong_step_is_rejected_by_check():
    # drop the beta_u z2_bar coupling from step 3: the check must reject it
    st = STEPS["3 z1_bar (gamma = 0)"]
    wrong = replace(st, W=lambda g: (g["psi_bar"] - g["xi_1"]) * -g["K_psi"] * (
        g["psi_bar"] - g["xi_1"]
    ))  # fmt: skip
    assert not lyapunov.verify(wrong, n=5000, seed=2).passed
    with pytest.raises(OutcomeChanged):
        check(wrong, 5000)


def test_the_cascade_inequalities_hold_and_the_wrong_bound_fails():
    out = pc.bound_checks(STEPS, n=20_000, seed=4)
    assert len(out) == 5
    for name, (rep, ok) in out.items():
        assert rep.n > 10_000, name
        assert rep.passed == ok, rep.text
        assert rep.passed == (rep.max_violation <= 1e-6), rep.text
    wrong = out["wrong: ISS without the input term (gamma = 0)"][0]
    assert wrong.fraction < 0.9


def test_gains_stay_in_their_invariant_box():
    inv = pc.gain_invariance(n=2000, seed=5)
    assert inv.passed
    assert min(inv.min_rate_low.values()) >= 0.0
    assert max(inv.max_rate_high.values()) < 0.0


def test_closure_box_contains_a_converging_run_and_its_inputs_vanish():
    sc = pf.acceptance_scenarios(radii=(50.0,))[0]
    res = pf.run("corrected", sc.path, sc.plant_state, 400.0)
    lo, hi = pc.closure_box(sc.path)
    names = pf.corrected(sc.path).state_names
    for i, n in enumerate(names):
        if n in ("psi", "s"):
            continue  # the law reads psi only wrapped, and s modulo the closed path's length
        a = res[n]
        assert lo[i] - 1e-9 <= a.min() and a.max() <= hi[i] + 1e-9, n
    e = pc.input_residuals(res)
    late = res.t > 300.0
    assert np.abs(e["e_1"][late]).max() < 1e-6 and np.abs(e["e_2"][late]).max() < 1e-6


def test_bad_gamma_is_refused():
    with pytest.raises(ValueError, match="gamma"):
        pc.closure_steps(gamma=0.0)
    with pytest.raises(ValueError, match="gamma"):
        pc.bound_checks(STEPS, 10, gamma=-1.0)
