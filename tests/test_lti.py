"""Loop functions, internal stability, bandwidth, realizations and comparisons."""

from __future__ import annotations

import control as ct
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from cltr import (
    DimensionError,
    bandwidth,
    compare_systems,
    crossing_frequencies,
    frequency_response,
    internal_stability,
    loop_sensitivities,
    minimal_realization,
    singular_values,
)
from tests.conftest import lightly_damped_system

W = np.logspace(-2, 3, 200)


def test_s_plus_t_is_identity_and_matches_definitions():
    G = lightly_damped_system(1, 4, 2, 2)
    K = ct.ss(-np.eye(2), np.eye(2), 0.3 * np.eye(2), np.zeros((2, 2)))
    S, T = loop_sensitivities(G, K)
    np.testing.assert_allclose(frequency_response(S, W) + frequency_response(T, W),
                               np.broadcast_to(np.eye(2), (W.size, 2, 2)), atol=1e-12)
    GK = frequency_response(G, W) @ frequency_response(K, W)
    expected_S = np.linalg.inv(np.eye(2) + GK)
    np.testing.assert_allclose(frequency_response(S, W), expected_S, rtol=1e-9, atol=1e-12)


def test_hidden_unstable_cancellation_is_not_internally_stable():
    # G = 1/(s − 1), K = (s − 1)/(s + 1): T = 1/(s + 2) is stable, the loop is not.
    G = ct.tf([1.0], [1.0, -1.0])
    K = ct.tf([1.0, -1.0], [1.0, 1.0])
    result = internal_stability(G, K)
    assert not result.stable
    assert np.any(np.isclose(result.poles, 1.0))
    T = result.block("y", "r")
    assert np.allclose(frequency_response(T, W)[:, 0, 0], 1 / (1j * W + 2))
    # the block from u' to y carries the unstable mode
    assert np.any(ct.ss(ct.minreal(ct.ss2tf(result.block("y", "u'")), verbose=False)).poles()
                  > 0.5)


def test_four_blocks_of_equation_2_3_2_1():
    G = lightly_damped_system(3, 3, 1, 1)
    K = ct.tf([2.0, 1.0], [1.0, 5.0])
    result = internal_stability(G, K)
    g = frequency_response(G, W)[:, 0, 0]
    k = frequency_response(K, W)[:, 0, 0]
    expected = {("y", "r"): g * k / (1 + g * k), ("y", "u'"): g / (1 + g * k),
                ("u", "r"): k / (1 + g * k), ("u", "u'"): -k * g / (1 + g * k)}
    for (out, inp), value in expected.items():
        np.testing.assert_allclose(frequency_response(result.block(out, inp), W)[:, 0, 0],
                                   value, rtol=1e-9)


def test_mismatched_controller_is_refused():
    with pytest.raises(DimensionError, match="K must map"):
        internal_stability(lightly_damped_system(0, 3, 2, 1), np.eye(2))


def test_bandwidth_and_crossings_of_known_systems():
    assert bandwidth(ct.tf([5.0], [1.0, 5.0])) == pytest.approx(5.0, rel=1e-12)
    w2 = 3.0
    second = ct.tf([w2**2], [1.0, np.sqrt(2) * w2, w2**2])   # Butterworth: −3 dB at ω_n
    assert bandwidth(second) == pytest.approx(w2, rel=1e-10)
    crossings = crossing_frequencies(ct.tf([100.0], [1.0, 1.0]), 1.0)
    assert crossings == pytest.approx([np.sqrt(100.0**2 - 1)], rel=1e-12)


def test_minimal_realization_removes_hidden_states():
    G = lightly_damped_system(5, 4, 1, 1)
    padded = ct.append(G, ct.ss([[-3.0]], [[1.0]], [[0.0]], [[0.0]]))  # unobservable state
    padded = ct.ss(padded.A, padded.B[:, :1], padded.C[:1], padded.D[:1, :1])
    assert padded.nstates == 5
    reduced = minimal_realization(padded)
    assert reduced.nstates == 4
    np.testing.assert_allclose(frequency_response(reduced, W), frequency_response(G, W),
                               rtol=1e-8)


@given(seed=st.integers(0, 10_000))
def test_comparison_is_realization_invariant(seed):
    rng = np.random.default_rng(seed)
    G = lightly_damped_system(seed, 5, 2, 2, zeta_range=(1e-2, 0.5), with_d=True)
    T = rng.standard_normal((5, 5)) + 3 * np.eye(5)
    same = ct.similarity_transform(G, T)
    assert compare_systems(G, same).equivalent
    different = ct.ss(G.A, G.B, G.C * 1.001, G.D)
    result = compare_systems(G, different)
    assert not result.equivalent
    assert result.response_error > result.rtol


def test_singular_values_are_sorted_and_match_svd():
    G = lightly_damped_system(7, 4, 3, 2)
    sv = singular_values(G, W)
    assert sv.shape == (W.size, 2)
    assert np.all(np.diff(sv, axis=1) <= 0)
    np.testing.assert_allclose(sv[10], np.linalg.svd(G(1j * W[10]), compute_uv=False))
