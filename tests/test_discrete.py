"""Chapter 3: bilinear transform, discrete LQG/LTR, simplified SISO LTR, w-plane H∞/CLTR."""

from __future__ import annotations

import control as ct
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from cltr import (
    DimensionError,
    ParameterError,
    PlantAssumptionError,
    TimeDomainError,
    compare_systems,
    discrete_hinf_cltr,
    discrete_lqg_ltr,
    discrete_lqr,
    hinf_norm,
    linf_norm,
    multiplicative_uncertainty_bound,
    simplified_siso_ltr,
    w_to_z,
    z_to_w,
    zoh_family,
)
from cltr.discrete import (
    current_estimator_gain,
    discrete_kalman_equality,
    one_step_delay_loop,
    perfect_recovery_gain,
)
from cltr.lti import frequency_response
from tests.conftest import lightly_damped_system, minimum_phase_square_plant

T = 0.1
W = np.linspace(0.01, 0.999 * np.pi / T, 150)


def discrete_plant(seed: int, n: int = 4, m: int = 2) -> ct.StateSpace:
    return ct.c2d(minimum_phase_square_plant(seed, n, m), T)


@given(seed=st.integers(0, 10_000))
def test_bilinear_round_trip_tustin_and_norm(seed):
    Gw = lightly_damped_system(seed, 4, 2, 2, zeta_range=(1e-2, 0.5), with_d=True)
    Gz = w_to_z(Gw, T / 2, T)
    assert compare_systems(Gz, ct.sample_system(Gw, T, "bilinear")).response_error < 1e-9
    assert compare_systems(z_to_w(Gz), Gw).response_error < 1e-9
    assert hinf_norm(Gz).norm == pytest.approx(hinf_norm(Gw).norm, rel=1e-8)


def test_bilinear_refusals():
    with pytest.raises(PlantAssumptionError, match="pole at z = −1"):
        z_to_w(ct.ss([[-1.0]], [[1.0]], [[1.0]], [[0.0]], T))
    with pytest.raises(ParameterError, match=r"α .* must be positive"):
        z_to_w(ct.ss([[0.5]], [[1.0]], [[1.0]], [[0.0]], T), alpha=0.0)
    with pytest.raises(TimeDomainError, match="continuous-time system"):
        z_to_w(ct.tf([1.0], [1.0, 1.0]))
    with pytest.raises(PlantAssumptionError, match="pole at w = 1/α"):
        w_to_z(ct.ss([[20.0]], [[1.0]], [[1.0]], [[0.0]]), 0.05, T)


@settings(max_examples=20)
@given(seed=st.integers(0, 10_000), log_rho=st.floats(-2, 2))
def test_discrete_kalman_equality_and_peer_lqr(seed, log_rho):
    G = discrete_plant(seed)
    H = np.random.default_rng(seed).standard_normal((2, 4))
    rho = 10.0**log_rho
    design = discrete_lqr(G, H, rho)
    check = discrete_kalman_equality(G, H, rho, design.Kc, design.riccati.X, W)
    assert check.relative_error < 1e-9
    # the B^T P_c B term matters: without it the equality fails
    assert discrete_kalman_equality(G, H, rho, design.Kc, 0 * design.riccati.X,
                                    W).relative_error > 1e-6
    peer, _, _ = ct.dlqr(G.A, G.B, H.T @ H, rho * np.eye(2))
    np.testing.assert_allclose(design.Kc, peer, rtol=1e-7, atol=1e-10)


@settings(max_examples=20)
@given(seed=st.integers(0, 10_000), delay=st.booleans())
def test_perfect_recovery_for_minimum_phase_plants(seed, delay):
    G = discrete_plant(seed)
    H = np.random.default_rng(seed).standard_normal((2, 4))
    design = discrete_lqg_ltr(G, H, 1.0, delay=delay)
    assert design.recovery == "perfect" and design.minimum_phase
    assert design.recovery_error <= 1e-10 * max(1.0, linf_norm(design.target_loop).norm)
    np.testing.assert_allclose(design.Kf_predictor, G.A @ design.Kf)
    if delay:
        np.testing.assert_allclose(design.Kf_predictor,
                                   G.A @ G.B @ np.linalg.inv(G.C @ G.B), rtol=1e-9, atol=1e-12)


def test_delayed_loop_formula():
    G = discrete_plant(3)
    Kc = discrete_lqr(G, np.ones((2, 4)), 1.0).Kc
    L = frequency_response(one_step_delay_loop(G, Kc), W)
    for k in (0, 40, 149):
        z = np.exp(1j * W[k] * T)
        expected = (Kc @ np.linalg.solve(z * np.eye(4) + G.B @ Kc, G.A)
                    @ np.linalg.solve(z * np.eye(4) - G.A, G.B))
        np.testing.assert_allclose(L[k], expected, rtol=1e-10, atol=1e-12)


def test_kalman_gain_tends_to_the_perfect_recovery_gain():
    G = discrete_plant(5)
    Kf, _ = current_estimator_gain(G, 1e5)
    target = perfect_recovery_gain(G)
    assert np.linalg.norm(Kf - target) < 1e-4 * np.linalg.norm(target)


def test_non_minimum_phase_plant_gets_partial_recovery():
    G = ct.c2d(ct.ss(ct.tf([-1.0, 1.0], [1.0, 3.0, 2.0])), T)   # zero at s = +1
    H = np.ones((1, 2))
    with pytest.raises(PlantAssumptionError, match="outside the unit circle"):
        discrete_lqg_ltr(G, H, 1.0)
    design = discrete_lqg_ltr(G, H, 1.0, q=100.0)
    assert design.recovery == "partial" and not design.minimum_phase
    assert design.recovery_error > 1e-3


def test_singular_cb_is_refused():
    G = ct.ss([[0.5, 1.0], [0.0, 0.3]], [[0.0], [1.0]], [[1.0, 0.0]], [[0.0]], T)  # CB = 0
    with pytest.raises(PlantAssumptionError, match="det CB ≠ 0"):
        perfect_recovery_gain(G)


def test_continuous_plant_is_refused():
    with pytest.raises(TimeDomainError, match="discrete-time system is required"):
        discrete_lqr(ct.tf([1.0], [1.0, 1.0]), [[1.0]], 1.0)


def test_simplified_siso_method_gives_kg_equal_l():
    G = ct.c2d(ct.ss(ct.tf([1.0, 2.0, 1.5], [1.0, 1.0, 4.0, 0.5])), T)
    plant_zeros = np.sort_complex(G.zeros())
    design = simplified_siso_ltr(G, [0.8, 0.9])
    assert design.stable
    np.testing.assert_allclose(np.sort_complex(design.controller.poles()), plant_zeros,
                               rtol=1e-9, atol=1e-12)
    KG = frequency_response(design.controller * G, W)
    np.testing.assert_allclose(KG, frequency_response(design.loop, W), rtol=1e-8)
    with pytest.raises(DimensionError, match="choose n − 1 = 2"):
        simplified_siso_ltr(G, [0.3])
    nmp = ct.tf([1.0, -1.5], [1.0, -0.2, 0.1], T)
    with pytest.raises(PlantAssumptionError, match="minimum-phase zeros"):
        simplified_siso_ltr(nmp, [0.1])


def test_discrete_hinf_cltr_recovers_and_preserves_norms():
    Gz = ct.c2d(ct.ss(ct.tf([10.0], [1.0, 1.0]) * ct.tf([1.0], [0.1, 1.0])), 0.01)
    design = discrete_hinf_cltr(Gz, ws=ct.tf([1.0], [1.0, 0.01]),
                                wt=ct.tf([1.0, 1.0], [1.0, 100.0]), wks=0.01)
    assert design.recovery_error <= 1e-8 * design.state_feedback_norm
    assert design.closed_loop_norm == pytest.approx(design.w_plane.closed_loop_norm, rel=1e-6)
    assert np.all(np.abs(design.controller.poles()) < 1)


def test_uncertainty_bound_is_the_same_in_both_domains():
    def G_of(k, b):
        return ct.tf([k], [1.0, b, k])
    params = [(k, b) for k in (1.0, 1.5, 2.0) for b in (0.1, 0.5)]
    family = [G_of(*p) for p in params]
    nominal = G_of(1.5, 0.3)
    w = np.logspace(-1, 1, 30)
    bound = multiplicative_uncertainty_bound(family, nominal, w)
    g0 = np.array([complex(nominal(1j * x)) for x in w])
    looped = np.max([np.abs([complex(G(1j * x)) for x in w] - g0) / np.abs(g0) for G in family],
                    axis=0)
    np.testing.assert_allclose(bound, looped, rtol=1e-10)
    zfam = zoh_family(G_of, params, 1.0)
    theta_bound = multiplicative_uncertainty_bound(zfam, ct.c2d(ct.ss(nominal), 1.0), [0.5])
    assert theta_bound.shape == (1,) and np.isfinite(theta_bound).all()


def test_recovery_error_stays_finite_when_a_double_integrator_does_not_reduce():
    # The ZOH double mass–spring has a double pole at z = 1 (a Jordan block): at
    # q = 1e4 a minimal realization at the tightest tolerance keeps it, and the
    # eigenvalues scattered by ~1e-8 used to give a "norm" of 5e16.
    from cltr.thesis.discrete_mass_spring import discrete_mass_spring_design

    errors = [discrete_mass_spring_design(q).recovery_error for q in (3e3, 1e4, 3e4)]
    assert np.all(np.isfinite(errors))
    assert np.ptp(errors) <= 1e-3 * errors[0]


def test_discrete_hinf_cltr_documents_its_levels_and_passes_options_through():
    Gz = ct.c2d(ct.ss(ct.tf([10.0], [1.0, 1.0])), 0.01)
    weights = dict(ws=ct.tf([1.0], [1.0, 0.01]), wt=ct.tf([1.0, 1.0], [1.0, 100.0]))
    design = discrete_hinf_cltr(Gz, **weights, observer_margin=2.0, origin_shift=-1e-2)
    assert design.gamma == design.w_plane.gamma and design.gamma_lower <= design.gamma
    assert design.closed_loop_norm <= design.gamma * (1 + 1e-6)
    with pytest.raises(ParameterError, match="origin_shift"):
        discrete_hinf_cltr(Gz, **weights, origin_shift=0.0)


def _sampled_resonance() -> ct.StateSpace:
    return ct.c2d(ct.ss(ct.tf([1.0], [1.0, 0.1, 1.0])), 0.1, "zoh")


def test_the_recovery_compensator_far_from_recovery_is_refused_with_its_reason():
    """Issue 28: at a small q the thesis's (3.4.1-5) loop is unstable; a norm raised from inside.

    The refusal names the poles and the LQG compensator that the same weights give.
    """
    from cltr.errors import UnstableSystemError

    G = _sampled_resonance()
    with pytest.raises(UnstableSystemError, match=r"compensator='lqg'.*raise q"):
        discrete_lqg_ltr(G, G.C, 1e-2, q=1.0)
    with pytest.raises(ValueError, match="compensator must be"):
        discrete_lqg_ltr(G, G.C, 1e-2, q=1.0, compensator="kalman")


@pytest.mark.parametrize("q", [1.0, 100.0, 1e4])
def test_the_lqg_compensator_has_the_separation_poles_of_dlqr_and_dlqe(q):
    """compensator='lqg' closes with the poles of A − BK (dlqr) and A − LC (dlqe), same weights."""
    from cltr.lti import internal_stability

    G = _sampled_resonance()
    design = discrete_lqg_ltr(G, G.C, 1e-2, q=q, compensator="lqg")
    K, *_ = ct.dlqr(G.A, G.B, G.C.T @ G.C, 1e-2 * np.eye(1))
    L, *_ = ct.dlqe(G.A, G.B, G.C, q**2 * np.eye(1), np.eye(1))
    expected = np.sort_complex(np.r_[np.linalg.eigvals(G.A - G.B @ K),
                                     np.linalg.eigvals(G.A - L @ G.C)])
    poles = np.sort_complex(internal_stability(G, design.controller).poles)
    assert np.allclose(poles, expected, atol=1e-8)
    assert design.closed_loop_norm < np.inf
