"""Loop shaping of the one-step-delay loop (section 3.4.2): the identity and its consequences."""

from __future__ import annotations

import control as ct
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from cltr.delayed_loop import (
    delay_factor,
    delayed_kalman_equality,
    delayed_loop_shaping,
    delayed_margin_bound,
)
from cltr.discrete import discrete_lqr, one_step_delay_loop
from cltr.errors import ConvergenceError, ParameterError
from cltr.lti import frequency_response

T = 0.1


def random_discrete_plant(seed: int, n: int, m: int) -> ct.StateSpace:
    rng = np.random.default_rng(seed)
    A = rng.standard_normal((n, n))
    A *= rng.uniform(0.5, 1.3) / max(np.abs(np.linalg.eigvals(A)).max(), 1e-3)
    return ct.ss(A, rng.standard_normal((n, m)), rng.standard_normal((m, n)), np.zeros((m, m)), T)


def points(seed: int) -> np.ndarray:
    return np.random.default_rng(seed + 3).uniform(0.01, np.pi - 0.01, 7) / T


@given(seed=st.integers(0, 10_000), n=st.integers(1, 6), m=st.integers(1, 3))
def test_delayed_return_difference_identity_holds_for_any_gain(seed, n, m):
    """I + L_d(z) = (I + z⁻¹K_cB)⁻¹(I + L(z)) for an arbitrary K_c."""
    G = random_discrete_plant(seed, n, m)
    Kc = np.random.default_rng(seed + 1).standard_normal((m, n))
    omega = points(seed)
    I = np.eye(m)
    delayed = I + frequency_response(one_step_delay_loop(G, Kc), omega)
    plain = I + frequency_response(ct.ss(G.A, G.B, Kc, 0, T), omega)
    right = frequency_response(delay_factor(G, Kc), omega) @ plain
    if np.max(np.abs(right)) > 1e8:
        return                    # z⁻¹K_cB has an eigenvalue near −1 at a test point
    assert np.max(np.abs(delayed - right)) <= 1e-9 * max(1.0, np.max(np.abs(right)))


@given(seed=st.integers(0, 10_000), n=st.integers(1, 6), m=st.integers(1, 3),
       log_rho=st.floats(-3, 2))
def test_delayed_kalman_equality_holds_for_the_lqr_gain(seed, n, m, log_rho):
    G = random_discrete_plant(seed, n, m)
    H = np.random.default_rng(seed + 2).standard_normal((m, n))
    rho = 10.0**log_rho
    design = discrete_lqr(G, H, rho)
    assert delayed_kalman_equality(G, design, points(seed)).relative_error < 1e-8


@given(seed=st.integers(0, 10_000), n=st.integers(1, 5), m=st.integers(1, 2),
       log_rho=st.floats(-3, 2))
def test_the_guaranteed_margin_bound_holds(seed, n, m, log_rho):
    G = random_discrete_plant(seed, n, m)
    H = np.random.default_rng(seed + 2).standard_normal((m, n))
    design = discrete_lqr(G, H, 10.0**log_rho)
    omega = np.linspace(1e-4, np.pi * (1 - 1e-9), 3001) / T
    delayed = frequency_response(one_step_delay_loop(G, design.Kc), omega)
    smallest = np.linalg.svd(np.eye(m) + delayed, compute_uv=False)[:, -1].min()
    assert delayed_margin_bound(G, design) <= smallest * (1 + 1e-9)


def test_delayed_loop_shaping_places_the_crossover():
    G = ct.c2d(ct.ss(ct.tf([1.0], [1.0, 1.0, 0.0])), T)
    for target in (0.5, 2.0, 4.0):
        shaped = delayed_loop_shaping(G, [[0.0, 1.0]], target)
        assert shaped.crossover == pytest.approx(target, rel=1e-9)
        omega = np.linspace(1e-3, np.pi * (1 - 1e-9), 4001) / T
        sigma = np.abs(1.0 + frequency_response(shaped.delayed_loop, omega)[:, 0, 0])
        assert shaped.margin_bound <= sigma.min()
    with pytest.raises(ParameterError, match="Nyquist"):
        delayed_loop_shaping(G, [[0.0, 1.0]], 40.0)
    with pytest.raises(ConvergenceError, match="delay limits the bandwidth"):
        delayed_loop_shaping(G, [[0.0, 1.0]], 8.0)
