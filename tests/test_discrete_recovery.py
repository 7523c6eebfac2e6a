"""Direct discrete H∞/CLTR (section 5.2 in full): the recovery identities on random plants."""

from __future__ import annotations

import warnings

import control as ct
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

import cltr
from cltr.discrete_recovery import (
    current_estimator_compensator,
    discrete_hinf_cltr_direct,
    full_information_loop,
)
from cltr.generalized import GeneralizedPlant
from cltr.lti import frequency_response
from cltr.recovery import observer_compensator

T = 0.1


def random_plant(seed: int, n: int, radius: float = 0.9, d22: bool = False) -> GeneralizedPlant:
    """A stable discrete plant with D21 = I and A − B1C2 Schur stable (D22 ≠ 0 if ``d22``)."""
    rng = np.random.default_rng(seed)
    while True:
        A = rng.standard_normal((n, n))
        A *= radius / max(np.abs(np.linalg.eigvals(A)).max(), 1e-3)
        B1 = 0.3 * rng.standard_normal((n, 1))
        C2 = rng.standard_normal((1, n))
        if np.abs(np.linalg.eigvals(A - B1 @ C2)).max() < 0.95:
            break
    return GeneralizedPlant(A=A, B1=B1, B2=rng.standard_normal((n, 1)),
                            C1=np.vstack([rng.standard_normal((1, n)), np.zeros((1, n))]),
                            D11=np.zeros((2, 1)), D12=np.array([[0.0], [1.0]]), C2=C2,
                            D21=np.eye(1), D22=0.3 * rng.standard_normal((1, 1)) if d22 else None,
                            dt=T)


def dlqr_gain(A: np.ndarray, B: np.ndarray) -> np.ndarray:
    K, _, _ = ct.dlqr(A, B, np.eye(A.shape[0]), np.eye(B.shape[1]))
    return np.asarray(K)


def on_circle(seed: int) -> np.ndarray:
    return np.random.default_rng(seed + 1).uniform(0.01, np.pi, 6) / T


def assert_loop_is(T_c: ct.StateSpace, loop: ct.StateSpace, gain: ct.StateSpace,
                   error: ct.StateSpace, seed: int) -> None:
    """T_c(z) = loop(z) + gain(z)·error(z) at random points of the unit circle."""
    omega = on_circle(seed)
    formula = frequency_response(loop, omega) + frequency_response(gain, omega) @ \
        frequency_response(error, omega)
    assert np.max(np.abs(frequency_response(T_c, omega) - formula)) <= 1e-9 * max(
        1.0, np.max(np.abs(formula)))


@given(seed=st.integers(0, 10_000), n=st.integers(1, 5))
def test_predictor_closed_loop_is_the_discrete_2_6_3_10(seed, n):
    """T_c = T_cs + α(z)(zI − A + K_fC₂)⁻¹(B₁ − K_fD₂₁) for any stabilizing K_c, K_f."""
    P = random_plant(seed, n)
    Kc = dlqr_gain(P.A, P.B2)
    Kf = dlqr_gain(P.A.T, P.C2.T).T
    T_c = P.closed_loop(observer_compensator(P, Kc, Kf))
    T_cs = P.state_feedback_closed_loop(Kc)
    alpha = ct.ss(P.A - P.B2 @ Kc, P.B2 @ Kc, P.C1 - P.D12 @ Kc, P.D12 @ Kc, T)
    error = ct.ss(P.A - Kf @ P.C2, P.B1 - Kf @ P.D21, np.eye(n), 0, T)
    assert_loop_is(T_c, T_cs, alpha, error, seed)


@given(seed=st.integers(0, 10_000), n=st.integers(1, 5))
def test_predictor_with_kf_d21_equal_b1_recovers_tcs_exactly(seed, n):
    P = random_plant(seed, n)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", cltr.CLTRWarning)
        design = discrete_hinf_cltr_direct(P, tol=1e-3)
    assert design.recovery == "perfect"
    assert np.allclose(design.Kf @ P.D21, P.B1, rtol=0, atol=1e-14)
    difference = cltr.hinf_norm(design.closed_loop - design.state_feedback_loop).norm
    assert difference <= 1e-8 * design.closed_loop_norm
    assert design.closed_loop_norm < design.gamma


@given(seed=st.integers(0, 10_000), n=st.integers(1, 5), d22=st.booleans())
def test_current_estimator_closed_loop_formula(seed, n, d22):
    """T_c = T_fi + β(z)(zI − A(I − LC₂))⁻¹(B₁ − ALD₂₁) with K_w = K_cLD₂₁, any L, any D₂₂."""
    P = random_plant(seed, n, d22=d22)
    Kc = dlqr_gain(P.A, P.B2)
    L = np.linalg.solve(P.A, dlqr_gain(P.A.T, P.C2.T).T) if abs(np.linalg.det(P.A)) > 1e-6 \
        else 0.1 * np.ones((n, 1))
    if np.abs(np.linalg.eigvals(P.A @ (np.eye(n) - L @ P.C2))).max() >= 1:
        return
    I = np.eye(n)
    T_c = P.closed_loop(current_estimator_compensator(P, Kc, L))
    T_fi = full_information_loop(P, Kc, Kc @ L @ P.D21)
    beta = ct.ss(P.A - P.B2 @ Kc, P.B2 @ Kc @ (I - L @ P.C2), P.C1 - P.D12 @ Kc,
                 P.D12 @ Kc @ (I - L @ P.C2), T)
    error = ct.ss(P.A @ (I - L @ P.C2), P.B1 - P.A @ L @ P.D21, I, 0, T)
    assert_loop_is(T_c, T_fi, beta, error, seed)


@given(seed=st.integers(0, 10_000), n=st.integers(1, 5))
def test_current_estimator_with_a_l_d21_equal_b1_recovers_the_full_information_loop(seed, n):
    P = random_plant(seed, n)
    if np.linalg.cond(P.A) > 1e8:
        return
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", cltr.CLTRWarning)
        design = discrete_hinf_cltr_direct(P, tol=1e-3, estimator="current")
    assert np.allclose(P.A @ design.L @ P.D21, P.B1, atol=1e-12 * max(1.0, np.abs(P.B1).max()))
    gap = cltr.hinf_norm(design.closed_loop - design.recovered_loop).norm
    assert gap <= 1e-8 * max(1.0, design.closed_loop_norm)
    # and it differs from T_cs by exactly the one-step term
    Kw = design.Kc @ design.L @ P.D21
    G_cl = ct.ss(P.A - P.B2 @ design.Kc, P.B2, P.C1 - P.D12 @ design.Kc, P.D12, T)
    omega = on_circle(seed)
    one_step = frequency_response(design.state_feedback_loop, omega) - \
        frequency_response(G_cl, omega) @ Kw
    assert np.max(np.abs(frequency_response(design.closed_loop, omega) - one_step)) <= 1e-8


def test_discrete_integrating_plant_uses_the_origin_shift():
    Gz = ct.c2d(ct.ss(ct.tf([1.0], [1.0, 1.0, 0.0])), T)
    P = cltr.augment(Gz, ws=ct.c2d(ct.tf([1.0], [1.0, 0.01]), T, "tustin"), wks=0.1)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", cltr.CLTRWarning)
        design = discrete_hinf_cltr_direct(P, tol=1e-3)
    assert design.recovery == "origin-shift"
    assert cltr.is_stable(design.closed_loop)
    shifted = np.linalg.eigvals(design.state_feedback.closed_loop.A)
    assert np.all(np.abs(shifted) < 1)


def test_discrete_unstable_plant_gets_approximate_recovery():
    Gz = ct.c2d(ct.ss(ct.tf([1.0], [1.0, -1.0])), T)
    P = cltr.augment(Gz, ws=ct.c2d(ct.tf([1.0], [1.0, 0.01]), T, "tustin"), wks=0.1)
    with pytest.warns(cltr.ApproximateRecoveryWarning, match="against the state-feedback level"):
        design = discrete_hinf_cltr_direct(P, tol=1e-3)
    assert design.recovery == "approximate" and cltr.is_stable(design.closed_loop)
    poles = design.observer_gain_design.observer_poles
    assert np.all(np.abs(poles) <= np.exp(-1.0 * T) + 1e-9)


def test_direct_discrete_design_refuses_what_it_cannot_do():
    P = cltr.augment(ct.tf([1.0], [1.0, 1.0]), ws=0.5, wks=0.1)
    with pytest.raises(cltr.TimeDomainError, match="needs a discrete"):
        discrete_hinf_cltr_direct(P)
    Pz = cltr.augment(ct.c2d(ct.ss(ct.tf([1.0], [1.0, 1.0])), T), ws=0.5, wks=0.1)
    with pytest.raises(cltr.ParameterError, match="estimator must be"):
        discrete_hinf_cltr_direct(Pz, estimator="filter")
    delayed = cltr.augment(ct.ss([[0.0]], [[1.0]], [[1.0]], [[0.0]], T), ws=0.5, wks=0.1)
    with pytest.raises(cltr.PlantAssumptionError, match="A invertible"):
        discrete_hinf_cltr_direct(delayed, estimator="current")


@given(seed=st.integers(0, 10_000), n=st.integers(1, 5))
def test_the_2n_state_error_system_is_the_loop_difference_for_any_d22(seed, n):
    """recovery_error_system = T_c − T_cs, D₂₂ ≠ 0 included (the observer subtracts D₂₂u)."""
    from cltr.recovery import recovery_error_system

    P = random_plant(seed, n, d22=True)
    Kc = dlqr_gain(P.A, P.B2)
    Kf = dlqr_gain(P.A.T, P.C2.T).T
    difference = P.closed_loop(observer_compensator(P, Kc, Kf)) - P.state_feedback_closed_loop(Kc)
    omega = on_circle(seed)
    exact = frequency_response(recovery_error_system(P, Kc, Kf), omega)
    assert np.max(np.abs(frequency_response(difference, omega) - exact)) <= 1e-9 * max(
        1.0, np.max(np.abs(exact)))
