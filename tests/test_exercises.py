"""Tests of auvlib.exercises: every checker passes the book's reference solutions, fails wrong
answers with the hint that names the mistake, never raises, and its reference values agree with
independent computations (closed loops, finite differences, quadrature, the hardware modules)."""

from __future__ import annotations

import contextlib
import io
import math
import subprocess
import sys
from pathlib import Path

import nbformat
import numpy as np
import pytest
from scipy import integrate, optimize

from auvlib import exercises as ex
from auvlib import kinematics as K
from auvlib import models, paths, serret_frenet
from auvlib.hardware import battery, sensors
from auvlib.hardware.hull import MyringHull
from auvlib.hardware.water import Water
from auvlib.params import INFANTE

ROOT = Path(__file__).resolve().parents[1]
EXERCISE_NOTEBOOKS = {
    "A": "notebooks/A_exercises.ipynb",
    "3": "notebooks/03_exercises.ipynb",
    "4": "notebooks/04_exercises.ipynb",
    "H": "hardware/exercises.ipynb",
}


def _cells(rel):
    return nbformat.read(ROOT / rel, as_version=4).cells


def _tags(cell):
    return cell.metadata.get("tags", [])


def _run_cells(rel, tag):
    """Exec the notebook's setup cell, then the cells tagged ``tag`` in order (other cells are
    skipped); return the ``result`` each tagged cell leaves, with the cell's printed text."""
    cells = [c for c in _cells(rel) if c.cell_type == "code"]
    ns: dict = {}
    exec(compile(cells[0].source, f"{rel}:setup", "exec"), ns)
    out = []
    for i, cell in enumerate(cells):
        if tag not in _tags(cell):
            continue
        ns.pop("result", None)
        buf = io.StringIO()
        with contextlib.redirect_stdout(buf):
            exec(compile(cell.source, f"{rel}:cell{i}", "exec"), ns)
        out.append((ns.get("result"), buf.getvalue()))
    return out


# --------------------------------------------------------------------------------------------
# The book's reference solutions pass, the shipped skeletons fail, and the notebooks are laid
# out for the static book
# --------------------------------------------------------------------------------------------


@pytest.mark.parametrize("chapter", sorted(EXERCISE_NOTEBOOKS))
def test_reference_solutions_in_the_notebooks_pass(chapter):
    results = _run_cells(EXERCISE_NOTEBOOKS[chapter], "solution")
    assert results, "no solution cells"
    for res, printed in results:
        assert isinstance(res, ex.CheckResult)
        assert res.passed, str(res)
        assert printed.startswith(f"\u2713 Exercise {res.exercise} passed")
    ids = [r.exercise for r, _ in results]
    assert ids == [e.id for e in ex.exercises_of(chapter)]  # every exercise, in book order


@pytest.mark.parametrize("chapter", sorted(EXERCISE_NOTEBOOKS))
def test_shipped_skeletons_fail_with_a_hint_and_do_not_raise(chapter):
    results = _run_cells(EXERCISE_NOTEBOOKS[chapter], "exercise")
    assert [r.exercise for r, _ in results] == [e.id for e in ex.exercises_of(chapter)]
    for res, printed in results:
        assert not res.passed
        assert res.hint
        assert "not passed yet" in printed and "Hint:" in printed


@pytest.mark.parametrize("chapter", sorted(EXERCISE_NOTEBOOKS))
def test_exercise_notebook_layout(chapter):
    cells = _cells(EXERCISE_NOTEBOOKS[chapter])
    assert cells[0].cell_type == "markdown" and "**What you will learn.**" in cells[0].source
    assert cells[-1].cell_type == "markdown" and "## Summary" in cells[-1].source
    for c in cells:
        if "solution" in _tags(c):
            assert "hide-input" in _tags(c)  # folded in the book, output (the pass) shown
            assert c.metadata["jupyter"]["source_hidden"] is True  # folded in JupyterLab
            assert "_solution" in c.source
        if "exercise" in _tags(c):
            assert "raises-exception" in _tags(c)  # a student's broken edit cannot stop a build
            assert "# YOUR CODE HERE" in c.source
        if c.cell_type == "code":
            assert not c.outputs and c.execution_count is None
    for e in ex.exercises_of(chapter):
        label = f"(ex-{e.id.replace('.', '-').lower()})="
        assert sum(label in c.source for c in cells if c.cell_type == "markdown") == 1, label


def test_registry_covers_the_four_chapters_in_order():
    assert list(ex.EXERCISES) == [
        *(f"A.{i}" for i in range(1, 7)),
        *(f"3.{i}" for i in range(1, 8)),
        *(f"4.{i}" for i in range(1, 6)),
        *(f"H.{i}" for i in range(1, 5)),
    ]
    assert {e.kind for e in ex.EXERCISES.values()} == {"function", "number"}
    with pytest.raises(ValueError, match="chapter must be one of"):
        ex.exercises_of("7")


# --------------------------------------------------------------------------------------------
# Wrong answers fail with the hint that names the mistake
# --------------------------------------------------------------------------------------------

P = INFANTE
_A = models.linearised_sway_yaw
_EIG15 = np.sort(np.linalg.eigvals(_A(1.5)).real)
_U6, _V6, _R6 = ex.appendix_a._turning_state(ex.A6_THRUST, ex.A6_RUDDER)
_RADIUS6 = math.hypot(_U6, _V6) / abs(_R6)
_BETA0 = ex.chapter3._ref_beta_zero_deg()
_RUDDER34 = ex.steady_turn(50.0).delta_r
_TRI = (5 * math.pi / 6, -5 * math.pi / 6)
_OUTER = ex.chapter4._ref_follower_speed(1.0, 20.0, 10 * math.cos(5 * math.pi / 6), -5.0)
_G10 = 1026.0 * 9.80665 * 10.0 / sensors.PSI
_A10 = _G10 + sensors.P_ATM / sensors.PSI
_K = ex.hardware._h_k()
_UOPT = (ex.H_HOTEL_W / (2 * _K)) ** (1 / 3)


def _j1_order(phi, theta, psi):
    return K.rot_x(phi) @ K.rot_y(theta) @ K.rot_z(psi)


def _vol(scale=1.0, cylinder_only=False):
    def f(a, b, c, n, theta, d):
        if cylinder_only:
            return math.pi * d**2 / 4 * b
        return scale * MyringHull(a, b, c, n, theta, d).volume

    return f


def _endurance(kind):
    def f(E, P_h, U, rho, C_D, A, eta):
        drag = 0.5 * rho * C_D * A
        return {
            "seconds": 3600 * E / (P_h + drag * U**3 / eta),
            "no_eta": E / (P_h + drag * U**3),
            "times_eta": E / (P_h + drag * U**3 * eta),
            "no_hotel": E / (drag * U**3 / eta),
            "force": E / (P_h + drag * U**2 / eta),
        }[kind]

    return f


WRONG = {
    "A.1": [
        (lambda phi, theta, psi: K.J1(phi, theta, psi).T, "transpose"),
        (_j1_order, "wrong order"),
        (lambda phi, theta, psi: K.rot_z(-psi) @ K.rot_y(theta) @ K.rot_x(phi), "is a rotation"),
        (lambda phi, theta, psi: 2 * np.eye(3), "not a rotation"),
    ],
    "A.2": [
        (lambda phi, theta: np.linalg.inv(K.J2(phi, theta)), "inverse"),
        (lambda phi, theta: K.J2(phi, theta).T, "transpose"),
        (lambda phi, theta: np.eye(3), "first row"),
    ],
    "A.3": [(100 / 35.4, "square root"), (-1.68, "forward thrust"), (1.0, "straight running")],
    "A.4": [
        (lambda u0: _A(u0).T, "swapped"),
        (lambda u0: _A(u0) * np.array([[1, -1], [1, 1]]), "sign of the u r term"),
        (lambda u0: _A(u0) * np.array([[P.m_v / P.m] * 2, [P.I_r / P.I_z] * 2]), "effective"),
        (lambda u0: np.zeros((2, 2)), "linearise"),
    ],
    "A.5": [
        (_EIG15[0], "stable eigenvalue"),
        (np.linalg.eigvals(_A(1.0)).real.max(), "1 m/s"),
        (-_EIG15[1], "wrong sign"),
        (1.0, "eigvals"),
    ],
    "A.6": [
        (2 * _RADIUS6, "diameter"),
        (_U6 / abs(_R6), "total speed"),
        (1.0 / abs(_R6), "slows down"),
        (100.0, "simulate long enough"),
    ],
    "3.1": [
        (
            lambda U, pes, x_e, y_e, c_c, sd, r, bd: (
                U * np.cos(pes) - sd,
                U * np.sin(pes) - sd * c_c * x_e,
                r + bd - c_c * sd,
            ),
            "turns with the path",
        ),
        (
            lambda U, pes, x_e, y_e, c_c, sd, r, bd: (
                *ex.chapter3._ref_error_rates(U, pes, x_e, y_e, c_c, sd, r, bd)[:2],
                r - c_c * sd,
            ),
            "sideslip rate",
        ),
        (
            lambda U, pes, x_e, y_e, c_c, sd, r, bd: (
                ex.chapter3._ref_error_rates(U, pes, x_e, y_e, c_c, sd, r, bd)[0],
                U * np.sin(pes) + sd * c_c * x_e,
                r + bd - c_c * sd,
            ),
            "sign of the curvature term",
        ),
        (lambda *args: (0.0, 0.0, 0.0), "rotate the inertial velocity"),
    ],
    "3.2": [
        (lambda U, pes, x_e, k_s: U * np.cos(pes) - k_s * x_e, "flip the sign"),
        (lambda U, pes, x_e, k_s: U * np.cos(pes), "add k_s x_e"),
        (lambda U, pes, x_e, k_s: U + k_s * x_e, "U cos(psi_e*)"),
        (lambda U, pes, x_e, k_s: 0.0, "the curvature terms cancel"),
    ],
    "3.3": [
        (math.radians(_BETA0), "radians"),
        (90 - _BETA0, "swapped"),
        (90.0, "always > 0"),
        (20.0, "solve beta = 0"),
    ],
    "3.4": [
        (-_RUDDER34, "wrong sign"),
        (math.degrees(_RUDDER34), "degrees"),
        (0.1121, "linearised estimate"),
        (0.3, "set v_dot = r_dot = 0"),
    ],
    "3.5": [
        (lambda pb, phi, bu, k: (k * pb - phi) / bu, "flipped sign"),
        (lambda pb, phi, bu, k: -k * pb / bu, "missing term"),
        (lambda pb, phi, bu, k: (-k * pb + phi) / bu, "sign of phi_1"),
        (lambda pb, phi, bu, k: -k * pb - phi, "wrong coefficient"),
        (lambda pb, phi, bu, k: (-k * pb - phi) * bu, "not multiplied"),
        (lambda pb, phi, bu, k: -pb, "choose r_0"),
    ],
    "3.6": [
        (lambda z1, z2, fr, b, rcd, bu, kr: (-kr * z2 - fr + rcd) / b, "missing term: step 1"),
        (lambda z1, z2, fr, b, rcd, bu, kr: (-kr * z2 - fr + rcd + bu * z1) / b, "flipped sign of"),
        (lambda z1, z2, fr, b, rcd, bu, kr: (kr * z2 - fr + rcd - bu * z1) / b, "flipped sign:"),
        (lambda z1, z2, fr, b, rcd, bu, kr: (-kr * z2 - fr - bu * z1) / b, "r_c_dot"),
        (lambda z1, z2, fr, b, rcd, bu, kr: -kr * z2 - fr + rcd - bu * z1, "wrong coefficient"),
        (lambda z1, z2, fr, b, rcd, bu, kr: (-kr * z2 - fr + rcd - bu * z1) * b, "do not multiply"),
        (lambda z1, z2, fr, b, rcd, bu, kr: 0.0, "z2_dot = -K_r z2"),
    ],
    "3.7": [
        (lambda z1, z2, kp, kr, bu, c: -kp * z1**2 - kr * z2**2, "only at gamma = 0"),
        (lambda z1, z2, kp, kr, bu, c: -kp * z1**2 - kr * z2**2 + z1 * c, "flipped sign"),
        (lambda z1, z2, kp, kr, bu, c: 2 * (-kp * z1**2 - kr * z2**2 - z1 * c), "factor 2"),
        (
            lambda z1, z2, kp, kr, bu, c: -kp * z1**2 - kr * z2**2 - z1 * c + 2 * bu * z1 * z2,
            "beta_u terms cancel",
        ),
        (lambda z1, z2, kp, kr, bu, c: -kp * z1**2, "expand dV4/dt"),
    ],
    "4.1": [
        (
            lambda x, y, psi, d, th: (x + d * np.cos(th - psi), y + d * np.sin(th - psi)),
            "mirror image",
        ),
        (
            lambda x, y, psi, d, th: (x + d * np.cos(th + psi), y + d * np.sin(th + psi)),
            "other way round",
        ),
        (
            lambda x, y, psi, d, th: (x + d * np.sin(th - psi), y - d * np.cos(th - psi)),
            "swapped",
        ),
        (lambda x, y, psi, d, th: (x, y), "rotated by psi_L"),
    ],
    "4.2": [
        (_TRI[::-1], "swapped"),
        ((math.pi / 6, -math.pi / 6), "ahead"),
        ((150.0, -150.0), "degrees"),
        ((0.5, 0.5), "behind means a < 0"),
        (2.618, "tuple"),
    ],
    "4.3": [
        (lambda U, R, a, b: U * math.hypot(a, R + b) / R, "which side"),
        (lambda U, R, a, b: U * (R - b) / R, "along-track"),
        (lambda U, R, a, b: U, "rigidly"),
    ],
    "4.4": [
        (ex.chapter4._ref_follower_speed(1.0, 20.0, 10 * math.cos(5 * math.pi / 6), 5.0), "inner"),
        (1.25, "along-track offset"),
        (1.1, "Table 4.4"),
        (2.0, "exercise 4.3"),
    ],
    "4.5": [
        (lambda u, v, ud, vd: (u * vd - v * ud) / math.hypot(u, v), "(4.22) as printed"),
        (lambda u, v, ud, vd: (v * ud - u * vd) / (u * u + v * v), "flipped sign"),
        (lambda u, v, ud, vd: u * vd / (u * u + v * v), "missing term"),
        (lambda u, v, ud, vd: (u * vd - v * ud) / (u * u), "not by u^2"),
        (lambda u, v, ud, vd: vd / u, "chain rule"),
    ],
    "H.1": [
        (_vol(4.0), "radius r = d/2"),
        (_vol(1 / math.pi), "factor pi"),
        (_vol(cylinder_only=True), "cylinder alone"),
        (lambda *h: math.nan, "root of a negative number"),
        (_vol(1.5), "corrected"),
    ],
    "H.2": [
        ((_A10, _G10), "swapped"),
        ((_G10, _G10), "atmosphere"),
        ((1000 * 9.80665 * 10 / sensors.PSI, _A10), "fresh water"),
        ((100626.0, 201951.0), "pascals"),
        (_G10, "tuple"),
    ],
    "H.3": [
        (_endurance("seconds"), "seconds"),
        (_endurance("no_eta"), "divide by eta"),
        (_endurance("times_eta"), "divides the tow power"),
        (_endurance("no_hotel"), "hotel load"),
        (_endurance("force"), "U^3"),
    ],
    "H.4": [
        ((ex.H_HOTEL_W / _K) ** (1 / 3), "P_hotel = 2 k U^3"),
        (0.0, "endurance is longest"),
        (3.0, "half the hotel load"),
    ],
}


def test_every_exercise_has_wrong_answers():
    assert set(WRONG) == set(ex.EXERCISES)


@pytest.mark.parametrize(
    "ex_id, answer, hint",
    [(k, a, h) for k, items in WRONG.items() for a, h in items],
    ids=[f"{k}-{h}" for k, items in WRONG.items() for _, h in items],
)
def test_wrong_answer_fails_with_its_hint(ex_id, answer, hint, capsys):
    res = ex.EXERCISES[ex_id].check(answer)
    assert isinstance(res, ex.CheckResult) and res.exercise == ex_id
    assert not res.passed and not bool(res)
    assert hint in res.hint, f"{ex_id}: hint {res.hint!r} lacks {hint!r} ({res.message})"
    printed = capsys.readouterr().out
    assert printed == str(res) + "\n"
    assert printed.startswith(f"\u2717 Exercise {ex_id} not passed yet: ") and "Hint:" in printed


def _boom(*args):
    raise ZeroDivisionError("student bug")


GARBAGE_FUNCTION = [None, 42, "J1", _boom, lambda *a: None, lambda *a: "text", lambda *a: [1, 2]]
GARBAGE_NUMBER = [None, "1.0", [1.0, 2.0], np.array([1.0, 2.0]), math.nan, math.inf, True, object()]


@pytest.mark.parametrize("ex_id", list(ex.EXERCISES))
def test_checkers_never_raise_on_garbage(ex_id):
    e = ex.EXERCISES[ex_id]
    answers = GARBAGE_FUNCTION if e.kind == "function" else GARBAGE_NUMBER
    for answer in answers:
        res = e.check(answer, verbose=False)
        assert isinstance(res, ex.CheckResult)
        assert not res.passed, (ex_id, answer)
        assert res.message and res.hint, (ex_id, answer, res)


def test_student_exceptions_are_reported_not_raised():
    res = ex.check_J1(_boom, verbose=False)
    assert "ZeroDivisionError: student bug" in res.message
    res = ex.check_J1(lambda phi, theta, psi: np.eye(2), verbose=False)
    assert "shape (2, 2), expected (3, 3)" in res.message
    res = ex.check_steady_speed(None, verbose=False)
    assert "still None" in res.message


def test_verbose_false_prints_nothing_and_results_format(capsys):
    res = ex.check_steady_speed(models.steady_surge_speed(100.0), verbose=False)
    assert capsys.readouterr().out == ""
    assert res.passed and bool(res) and res.hint == ""
    assert str(res) == "\u2713 Exercise A.3 passed. Within 0.2 % of the reference."
    fail = ex.CheckResult("X.1", False, "wrong", "try again")
    assert str(fail) == "\u2717 Exercise X.1 not passed yet: wrong\n  Hint: try again"


def test_number_answers_accept_numpy_scalars_and_tolerances():
    ref = models.steady_surge_speed(100.0)
    assert ex.check_steady_speed(np.float32(ref), verbose=False).passed
    assert ex.check_steady_speed(round(ref, 3), verbose=False).passed  # 3 decimals are enough
    assert not ex.check_steady_speed(ref * 1.01, verbose=False).passed
    assert ex.check_triangle_angles(np.array(_TRI) + 2 * np.pi, verbose=False).passed  # mod 2 pi
    assert ex.check_turning_radius(_RADIUS6 * 1.009, verbose=False).passed  # 1 % accepted


@pytest.mark.parametrize(
    "ex_id, answer",
    [
        ("3.5", lambda pb, phi, bu, k: -(k * pb + phi) / bu),
        ("3.6", lambda z1, z2, fr, b, rcd, bu, kr: -(kr * z2 + fr - rcd + bu * z1) / b),
        ("3.7", lambda z1, z2, kp, kr, bu, c: -(kp * z1 + c) * z1 - kr * z2 * z2),
    ],
)
def test_backstepping_checkers_accept_equivalent_forms(ex_id, answer):
    # the check differentiates V along the field (auvlib.lyapunov), not a formula match
    assert ex.EXERCISES[ex_id].check(answer, verbose=False).passed


def test_backstepping_checkers_use_the_rate_along_the_field(monkeypatch):
    from auvlib import lyapunov

    calls = []
    real = lyapunov.check_rate

    def spy(*a, **k):
        calls.append(1)
        return real(*a, **k)

    monkeypatch.setattr(lyapunov, "check_rate", spy)
    assert ex.check_virtual_yaw_rate(lambda pb, phi, bu, k: (-k * pb - phi) / bu, verbose=False)
    rep = ex.check_v4_rate(lambda z1, z2, kp, kr, bu, c: -kp * z1**2 - kr * z2**2, verbose=False)
    assert not rep.passed and len(calls) == 2
    assert f"on {ex.chapter3.N_BACKSTEP} states" in rep.message


def test_core_module_imports_no_plotting_or_widgets():
    code = (
        "import sys, auvlib.exercises; "
        "bad = [m for m in ('matplotlib', 'ipywidgets') if m in sys.modules]; "
        "print(bad); sys.exit(1 if bad else 0)"
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert done.returncode == 0, done.stdout + done.stderr


# --------------------------------------------------------------------------------------------
# The references agree with independent computations
# --------------------------------------------------------------------------------------------


@pytest.mark.parametrize("R", [20.0, 50.0, 100.0])
def test_steady_turn_is_where_the_corrected_closed_loop_settles(R):
    from auvlib.control import path_following as pf

    turn = ex.steady_turn(R)
    circle = paths.Circle(center=(0.0, 0.0), radius=R, direction=1)
    run = pf.run("corrected", circle, (0.0, -R, 0.0, 1.0, 0.0, 0.0), t_final=400.0)
    assert not run.diverged
    f = run.final
    assert abs(f["delta_r"] - turn.delta_r) < 1e-6
    assert abs(f["v"] - turn.v) < 1e-6 and abs(f["r"] - turn.r) < 1e-7
    assert abs(f["T"] - turn.thrust) < 1e-3
    assert abs(f["y_e"]) < 1e-6


def test_steady_turn_is_an_equilibrium_of_the_model():
    for R, u, direction in ((20.0, 1.0, 1), (50.0, 1.5, -1), (200.0, 0.5, 1)):
        t = ex.steady_turn(R, u, direction)
        x = np.array([0.0, 0.0, 0.0, u, t.v, t.r])
        d = models.dynamics(x, t.thrust, t.delta_r, limits=models.ActuatorLimits.unlimited())
        assert np.abs(d[3:]).max() < 1e-12
        assert math.hypot(u, t.v) / abs(t.r) == pytest.approx(R, rel=1e-12)
        assert np.sign(t.r) == direction
        assert t.beta_s == pytest.approx(math.atan2(t.v, u))
    mirrored = ex.steady_turn(50.0, 1.0, -1)
    assert mirrored.delta_r == pytest.approx(-_RUDDER34, rel=1e-9)
    # the magnitudes of the design notes' leads: about 0.16, 0.09 and 0.05 rad
    assert [round(ex.steady_turn(R).delta_r, 2) for R in (20.0, 50.0, 100.0)] == [0.16, 0.09, 0.05]


@pytest.mark.parametrize(
    "kwargs, match",
    [
        ({"R": 0.0}, "R must be finite and > 0"),
        ({"R": math.nan}, "R must be finite and > 0"),
        ({"R": 50.0, "u": -1.0}, "u must be finite and > 0"),
        ({"R": 50.0, "direction": 0}, "direction must be"),
        ({"R": 50.0, "direction": True}, "direction must be"),
        ({"R": 0.5}, "no steady turn"),
    ],
)
def test_steady_turn_rejects_bad_input(kwargs, match):
    with pytest.raises(ValueError, match=match):
        ex.steady_turn(**kwargs)


def test_turning_radius_reference_matches_a_longer_simulation():
    from auvlib.open_loop import open_loop
    from auvlib.sim import simulate

    run = simulate(open_loop(ex.A6_THRUST, ex.A6_RUDDER), [0, 0, 0, 1.0, 0, 0], 1200.0)
    f = run.final
    assert math.hypot(f["u"], f["v"]) / abs(f["r"]) == pytest.approx(_RADIUS6, rel=1e-6)
    assert _R6 < 0  # a positive rudder starts (and here keeps) a turn with r < 0


def test_beta_zero_reference_matches_the_closed_form():
    assert _BETA0 == pytest.approx(math.degrees(serret_frenet.beta_coefficient_zero_sideslip()))
    bs = math.radians(_BETA0)
    assert abs(serret_frenet.beta_coefficient(math.cos(bs), math.sin(bs))) < 1e-12


def test_error_rates_reference_matches_finite_differences_on_a_circle():
    path = paths.Circle(center=(3.0, -2.0), radius=40.0, direction=1)
    rng = np.random.default_rng(7)
    h = 1e-5
    for _ in range(50):
        x0 = np.array([*rng.uniform(-60, 60, 2), rng.uniform(-np.pi, np.pi)])
        u, v, r = rng.uniform(0.5, 1.5), rng.uniform(-0.3, 0.3), rng.uniform(-0.1, 0.1)
        u_dot, v_dot = rng.uniform(-0.05, 0.05, 2)
        s0, s_dot = rng.uniform(0, path.length), rng.uniform(0.2, 1.5)
        xdot = np.array([*K.planar_velocity(x0[2], u, v, r)[:2], r])

        def errs(t, x0=x0, u=u, v=v, r=r, u_dot=u_dot, v_dot=v_dot, xdot=xdot, s0=s0, s_dot=s_dot):
            state = np.array([*(x0 + t * xdot), u + t * u_dot, v + t * v_dot, r])
            e = serret_frenet.errors(state, path, s0 + t * s_dot)
            return np.array([e.x_e, e.y_e, e.psi_e_star])

        d = errs(h) - errs(-h)
        d[2] = serret_frenet.wrap(d[2])
        fd = d / (2 * h)
        e0 = serret_frenet.errors(np.array([*x0, u, v, r]), path, s0)
        beta_dot = (u * v_dot - v * u_dot) / (u * u + v * v)
        ref = ex.chapter3._ref_error_rates(
            e0.U, e0.psi_e_star, e0.x_e, e0.y_e, 1 / 40.0, s_dot, r, beta_dot
        )
        assert np.allclose(fd, ref, atol=1e-6), (fd, ref)


def test_virtual_target_identity_holds_only_for_the_reference():
    rng = np.random.default_rng(8)
    for U, pes, x_e, y_e, c_c, k_s in rng.uniform(
        [0.2, -3, -20, -20, -0.1, 0.1], [2, 3, 20, 20, 0.1, 1], (100, 6)
    ):
        sd = serret_frenet.virtual_target_rate(U, pes, x_e, k_s)
        xd, yd, _ = ex.chapter3._ref_error_rates(U, pes, x_e, y_e, c_c, sd, 0.0, 0.0)
        assert x_e * xd + y_e * yd == pytest.approx(-k_s * x_e**2 + U * y_e * np.sin(pes), abs=1e-9)


def test_desired_point_reference_is_the_rotated_body_offset():
    rng = np.random.default_rng(9)
    for x_L, y_L, psi_L, d, th in rng.uniform([-50, -50, -4, 0, -4], [50, 50, 4, 30, 4], (200, 5)):
        a, b = d * math.cos(th), -d * math.sin(th)
        rotated = np.array([x_L, y_L]) + K.rot_z(psi_L)[:2, :2] @ [a, b]
        assert np.allclose(
            ex.chapter4._ref_desired_point(x_L, y_L, psi_L, d, th), rotated, atol=1e-12
        )
    # theta_delta = pi is straight behind, +pi/2 abeam to port (b < 0), for a leader heading 0
    assert np.allclose(ex.chapter4._ref_desired_point(0, 0, 0, 10, math.pi), (-10, 0), atol=1e-12)
    assert np.allclose(
        ex.chapter4._ref_desired_point(0, 0, 0, 10, math.pi / 2), (0, -10), atol=1e-12
    )


def test_follower_speed_reference_matches_finite_differences():
    rng = np.random.default_rng(10)
    h = 1e-5
    for U_L, R, a, b in rng.uniform([0.5, 15, -12, -12], [2, 200, 12, 12], (100, 4)):
        d, th = math.hypot(a, b), math.atan2(-b, a)

        def point(t, U_L=U_L, R=R, d=d, th=th):
            psi = U_L / R * t  # counter-clockwise from (0, -R), heading 0: the centre is (0, 0)
            return np.array(
                ex.chapter4._ref_desired_point(R * math.sin(psi), -R * math.cos(psi), psi, d, th)
            )

        fd = np.linalg.norm(point(h) - point(-h)) / (2 * h)
        assert fd == pytest.approx(ex.chapter4._ref_follower_speed(U_L, R, a, b), rel=1e-8)
    # the outer follower of exercise 4.4 exceeds Table 4.4's 1.1 m/s; at 100 m it does not
    assert _OUTER == pytest.approx(math.sqrt(700.0) / 20.0, rel=1e-12)
    assert _OUTER > 1.3
    assert ex.chapter4._ref_follower_speed(1.0, 100.0, 10 * math.cos(5 * math.pi / 6), -5.0) < 1.1


def test_myring_volume_reference_matches_quadrature():
    for a, b, c, n, theta, d in ex.hardware._HULLS:
        t = math.tan(theta)

        def r_tail(x, c=c, d=d, t=t):
            return d / 2 - (1.5 * d / c**2 - t / c) * x**2 + (d / c**3 - t / c**2) * x**3

        def r2_nose(x, a=a, n=n, d=d):
            return (d / 2) ** 2 * (1 - ((x - a) / a) ** 2) ** (2 / n)

        nose = integrate.quad(r2_nose, 0, a)
        tail = integrate.quad(lambda x: r_tail(x) ** 2, 0, c)
        V = math.pi * (nose[0] + (d / 2) ** 2 * b + tail[0])
        assert MyringHull(a, b, c, n, theta, d).volume == pytest.approx(V, rel=1e-9)


def test_pressure_reference_matches_the_sensor_module():
    w = Water(rho=1026.0)  # the exercise's stated density (the default SEAWATER is TEOS-10's)
    assert _G10 == pytest.approx(sensors.pressure_at_depth(10.0, "gauge", w) / sensors.PSI)
    assert _A10 == pytest.approx(sensors.pressure_at_depth(10.0, "absolute", w) / sensors.PSI)
    assert round(_G10, 1) == 14.6 and round(_A10, 1) == 29.3  # errata item 17's figures


def test_range_optimal_speed_reference_matches_the_battery_module_and_a_maximisation():
    assert _UOPT == pytest.approx(battery.optimal_speed_constant_cd(ex.H_HOTEL_W, _K), rel=1e-12)
    A = math.pi * ex.H_DIAMETER**2 / 4

    def range_m(U):
        return U * ex.hardware._ref_endurance_h(
            ex.H_ENERGY_WH, ex.H_HOTEL_W, U, ex.H_RHO, ex.H_CD, A, ex.H_ETA
        )

    best = optimize.minimize_scalar(
        lambda U: -range_m(U), bounds=(0.1, 5), method="bounded", options={"xatol": 1e-10}
    )
    assert best.x == pytest.approx(_UOPT, rel=1e-6)
    assert _K * _UOPT**3 == pytest.approx(ex.H_HOTEL_W / 2, rel=1e-12)  # half the hotel load
