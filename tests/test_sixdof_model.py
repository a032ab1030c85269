"""Tests of auvlib.sixdof.model: the compiled (A.4)-(A.10) against the matrix form, the
properties of the matrices, the restoring forces, the locks and the J2 singularity."""

from __future__ import annotations

import math

import numpy as np
import pytest

from auvlib.kinematics import J
from auvlib.sim import simulate
from auvlib.sixdof import checks, model
from auvlib.sixdof import energy as E
from auvlib.sixdof import model as M
from auvlib.sixdof.open_loop import initial_state, open_loop6
from auvlib.sixdof.vehicles import INFANTE6, REMUS100

VEHICLES = [REMUS100, INFANTE6]


def scrambled(d, rng):
    """Every coefficient scaled by its own factor in [0.5, 1.5]; a CG offset and products of
    inertia added, so a slot mix-up or a dropped coupling cannot go unnoticed."""
    kw = {}
    for f in ("X_udot", "Y_vdot", "Z_wdot", "K_pdot", "M_qdot", "N_rdot", "X_uu", "Y_vv",
              "Z_ww", "K_pp", "M_qq", "N_rr", "Y_uv", "Y_ur", "Z_uw", "Z_uq", "M_uw", "M_uq",
              "N_uv", "N_ur", "Y_uudr", "N_uudr", "Z_uuds", "M_uuds"):  # fmt: skip
        kw[f] = getattr(d, f) * rng.uniform(0.5, 1.5)
    L = (d.I_z / d.m) ** 0.5
    kw.update(
        x_g=0.05 * L, y_g=-0.02 * L, x_b=-0.03 * L, y_b=0.01 * L, z_b=-0.02 * L,
        I_xy=0.02 * d.I_x, I_yz=-0.01 * d.I_x, I_xz=0.03 * d.I_x,
        Y_rdot=0.01 * d.m * L, Z_qdot=-0.02 * d.m * L, Y_rr=0.1, Z_qq=-0.1, K_p=-0.1 * d.I_x,
        X_u=-0.1 * d.m, Y_v=-0.1 * d.m, Z_w=-0.1 * d.m, M_q=-0.1 * d.I_y, N_r=-0.1 * d.I_z,
        X_vv=-0.05 * d.m / L, X_ww=-0.05 * d.m / L, X_drdr=-0.1, X_dsds=-0.1, X_wds=0.2,
        X_qds=-0.3, K_T=0.01 * L,
    )  # fmt: skip
    return d.replace(**kw, name=f"{d.name} scrambled")


@pytest.mark.parametrize("d", VEHICLES, ids=lambda d: d.name)
def test_matrix_form_equals_the_kernel_to_round_off(d):
    assert checks.matrix_form_error(d, 300) < 1e-10


def test_matrix_form_equals_the_kernel_with_every_coupling():
    rng = np.random.default_rng(7)
    for d in VEHICLES:
        s = scrambled(d, rng)
        assert checks.matrix_form_error(s, 300, seed=3) < 1e-10
        assert checks.matrix_form_error(s, 100, seed=4, locks=("roll", "pitch")) < 1e-10


def test_the_matrices():
    rng = np.random.default_rng(1)
    d = scrambled(REMUS100, rng)
    Mrb = M.rigid_body_mass_matrix(d)
    assert np.allclose(Mrb, Mrb.T)
    assert np.allclose(M.added_mass_matrix(d), M.added_mass_matrix(d).T)
    for _ in range(20):
        nu = rng.normal(size=6)
        for C in (M.rigid_body_coriolis(nu, d), M.added_mass_coriolis(nu, d)):
            assert np.allclose(C, -C.T)  # skew-symmetric: no work
            assert abs(nu @ C @ nu) < 1e-12
        assert np.allclose(M.damping_matrix(nu, d) @ nu, E.damping_forces(nu, d))


def test_rigid_body_coriolis_is_the_velocity_part_of_A4_to_A9():
    """C_RB(nu) nu by hand from (A.4)-(A.9) (thesis lines 1365-1377), with r_G and products."""
    rng = np.random.default_rng(2)
    d = scrambled(INFANTE6, rng)
    m, xg, yg, zg = d.m, d.x_g, d.y_g, d.z_g
    Ix, Iy, Iz, Ixy, Iyz, Ixz = d.I_x, d.I_y, d.I_z, d.I_xy, d.I_yz, d.I_xz
    for _ in range(10):
        u, v, w, p, q, r = nu = rng.normal(size=6)
        hand = [
            m * (-v * r + w * q - xg * (q**2 + r**2) + yg * p * q + zg * p * r),
            m * (-w * p + u * r - yg * (p**2 + r**2) + zg * q * r + xg * q * p),
            m * (-u * q + v * p - zg * (q**2 + p**2) + xg * r * p + yg * r * q),
            (Iz - Iy) * q * r - p * q * Ixz + (r**2 - q**2) * Iyz + p * r * Ixy
            + m * (yg * (-u * q + v * p) - zg * (-w * p + u * r)),
            (Ix - Iz) * p * r - q * r * Ixy + (p**2 - r**2) * Ixz + q * p * Iyz
            + m * (zg * (-v * r + w * q) - xg * (-u * q + v * p)),
            (Iy - Ix) * p * q - r * p * Iyz + (q**2 - p**2) * Ixy + r * q * Ixz
            + m * (xg * (-w * p + u * r) - yg * (-v * r + w * q)),
        ]  # fmt: skip
        assert np.allclose(M.rigid_body_coriolis(nu, d) @ nu, hand, rtol=1e-12, atol=1e-12)


def test_restoring_forces_are_the_gradient_of_the_potential():
    rng = np.random.default_rng(3)
    d = scrambled(INFANTE6, rng)
    h = 1e-6
    for _ in range(10):
        eta = rng.normal(size=6) * [10, 10, 10, 0.5, 0.5, 2]
        grad = np.array(
            [
                (E.potential_energy(eta + h * e, d) - E.potential_energy(eta - h * e, d)) / (2 * h)
                for e in np.eye(6)
            ]
        )
        # dU/dt = grad . J nu = nu . J^T grad, so g = J^T grad
        assert np.allclose(J(eta[3:]).T @ grad, M.restoring_forces(eta, d), rtol=1e-6, atol=1e-6)


def test_static_attitude_cancels_the_restoring_moments():
    rng = np.random.default_rng(4)
    d = scrambled(INFANTE6, rng).neutral()
    phi, theta = E.static_attitude(d)
    g = M.restoring_forces([0, 0, 0, phi, theta, 0.3], d)
    assert np.allclose(g, 0.0, atol=1e-9)
    # a CG aft of the CB (x_g < x_b) trims the nose up
    aft = INFANTE6.neutral().replace(x_g=-0.01)
    assert E.static_attitude(aft)[1] > 0
    with pytest.raises(ValueError, match="no restoring moment"):
        E.static_attitude(INFANTE6.replace(z_b=0.0, B=INFANTE6.W))


def test_locked_inverse():
    Mm = M.mass_matrix(REMUS100)
    full = M.locked_inverse(Mm)
    assert np.allclose(full @ Mm, np.eye(6))
    Li = M.locked_inverse(Mm, ("heave", "roll", "pitch"))
    assert np.all(Li[[2, 3, 4], :] == 0) and np.all(Li[:, [2, 3, 4]] == 0)
    free = [0, 1, 5]
    assert np.allclose(Li[np.ix_(free, free)] @ Mm[np.ix_(free, free)], np.eye(3))
    with pytest.raises(ValueError, match="locks must be one of"):
        M.locked_inverse(Mm, ("spin",))


def test_saturation_and_state_derivative_validation():
    p = M.plant_parameters(REMUS100)
    assert M.saturate(100.0, 1.0, -1.0, p, 0) == (
        REMUS100.thrust_max,
        REMUS100.rudder_max,
        -REMUS100.stern_max,
    )
    with pytest.raises(ValueError, match=r"state must have shape \(12,\)"):
        M.state_derivative(np.zeros(6), 0, 0, 0, REMUS100)
    with pytest.raises(TypeError, match="SixDofParams"):
        M.plant_parameters(object())


def test_locked_model_reproduces_chapter_3_to_integrator_tolerance():
    for rtol in (1e-7, 1e-10):
        cmp = checks.planar_equivalence(INFANTE6, 60.0, 0.2, t_final=600.0, rtol=rtol)
        assert cmp.locked_motion == 0.0
        assert max(cmp.max_difference[k] for k in ("u", "v", "r", "psi")) < 1e3 * rtol
        assert max(cmp.max_difference[k] for k in ("x", "y")) < 1e5 * rtol


def test_pitching_through_the_vertical_stops_at_the_j2_singularity():
    # full thrust and full stern planes loop REMUS 100 (the planes beat its restoring moment)
    loop = open_loop6(REMUS100.thrust_max, 0.0, -REMUS100.stern_max, REMUS100.neutral())
    res = simulate(loop, initial_state(2.0, 20.0), 300.0)
    assert res.diverged
    d = res.divergences[0]
    assert d.signal == "theta" and abs(d.value) > M.THETA_BOUND
    assert M.THETA_BOUND == pytest.approx(math.pi / 2 - 0.01)
    assert abs(res["theta"][-1]) <= M.THETA_BOUND


def test_state_names_and_bounds():
    assert M.STATE_NAMES[M.ETA] == ("x", "y", "z", "phi", "theta", "psi")
    assert M.STATE_NAMES[M.NU] == ("u", "v", "w", "p", "q", "r")
    assert model.BOUNDS.shape == (12,) and model.BOUNDS[4] == M.THETA_BOUND
