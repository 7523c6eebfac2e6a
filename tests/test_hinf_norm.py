"""The exact H∞ norm: analytic values, dense grids, and slycot's AB13DD as a peer."""

from __future__ import annotations

import control as ct
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from cltr import UnstableSystemError, hinf_norm, norms, singular_values
from tests.conftest import lightly_damped_system


@pytest.mark.parametrize("zeta", [0.3, 1e-2, 1e-4, 1e-6])
def test_second_order_peak_matches_closed_form(zeta):
    G = ct.tf([1.0], [1.0, 2 * zeta, 1.0])
    norm, peak = hinf_norm(G)
    assert norm == pytest.approx(1 / (2 * zeta * np.sqrt(1 - zeta**2)), rel=1e-9)
    assert peak == pytest.approx(np.sqrt(1 - 2 * zeta**2), rel=1e-6)


def test_grid_misses_lightly_damped_peak_that_hinf_norm_finds():
    G = ct.tf([1.0], [1.0, 2e-5, 1.0])
    grid_max = singular_values(G, np.logspace(-2, 2, 10_000))[:, 0].max()
    norm, _ = hinf_norm(G)
    assert grid_max < 0.9 * norm          # a 10⁴-point grid is 10 % short or worse
    assert norm == pytest.approx(5e4, rel=1e-9)


def test_peak_at_infinity_and_static_gain():
    norm, peak = hinf_norm(ct.tf([10.0, 1.0], [1.0, 1.0]))
    assert norm == pytest.approx(10.0, rel=1e-12)
    assert peak == np.inf
    assert hinf_norm(np.array([[3.0, 4.0]])).norm == pytest.approx(5.0)


def test_unstable_system_is_refused():
    with pytest.raises(UnstableSystemError, match="stable systems only"):
        hinf_norm(ct.tf([1.0], [1.0, -1.0]))
    with pytest.raises(UnstableSystemError):
        hinf_norm(ct.tf([1.0], [1.0, 0.0]))


@given(seed=st.integers(0, 10_000), n=st.integers(1, 10), p=st.integers(1, 3),
       m=st.integers(1, 3), with_d=st.booleans())
def test_norm_is_attained_and_not_exceeded_on_a_dense_grid(seed, n, p, m, with_d):
    G = lightly_damped_system(seed, n, p, m, zeta_range=(1e-3, 0.5), with_d=with_d)
    norm, peak = hinf_norm(G)
    # attained: σ̄ at the reported frequency equals the norm
    at_peak = (np.linalg.norm(np.atleast_2d(G(1j * peak)), 2) if np.isfinite(peak)
               else np.linalg.norm(G.D, 2))
    assert at_peak == pytest.approx(norm, rel=1e-9)
    # an upper bound for a dense evaluation that includes the pole frequencies
    w = np.unique(np.concatenate([np.logspace(-3, 4, 3000), np.abs(G.poles())]))
    assert singular_values(G, w)[:, 0].max() <= norm * (1 + 1e-9)


@given(seed=st.integers(0, 10_000), n=st.integers(2, 12), p=st.integers(1, 3),
       m=st.integers(1, 3), with_d=st.booleans())
def test_agrees_with_slycot_ab13dd(seed, n, p, m, with_d):
    pytest.importorskip("slycot")
    G = lightly_damped_system(seed, n, p, m, with_d=with_d)
    norm, _ = hinf_norm(G)
    peer, _ = ct.linfnorm(G, tol=1e-12)
    assert norm == pytest.approx(peer, rel=1e-8)


@given(seed=st.integers(0, 10_000))
def test_discrete_agrees_with_slycot_and_is_attained(seed):
    pytest.importorskip("slycot")
    rng = np.random.default_rng(seed)
    G = ct.drss(int(rng.integers(1, 8)), 2, 2, dt=0.1)
    norm, peak = hinf_norm(G)
    peer, _ = ct.linfnorm(G, tol=1e-12)
    assert norm == pytest.approx(peer, rel=1e-8)
    assert 0.0 <= peak <= np.pi / 0.1 + 1e-12
    assert np.linalg.norm(np.atleast_2d(G(np.exp(1j * peak * 0.1))), 2) == pytest.approx(
        norm, rel=1e-8)


@given(seed=st.integers(0, 10_000), n=st.integers(2, 12), p=st.integers(1, 3),
       m=st.integers(1, 3), with_d=st.booleans())
def test_same_norm_with_and_without_the_compiled_candidate(seed, n, p, m, with_d):
    # AB13DD's peak (where slycot is installed) is only a candidate: with it, without it,
    # or with a wrong one in its place, the certified result is the same to the
    # certified tolerance (both are attained values within a factor 1 + 2·tol of the norm).
    G = lightly_damped_system(seed, n, p, m, with_d=with_d)
    with_candidate = hinf_norm(G).norm
    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(norms, "compiled_peak_frequency", lambda *args: np.zeros(0))
        without = hinf_norm(G).norm
        patch.setattr(norms, "compiled_peak_frequency", lambda *args: np.array([1e-3]))
        wrong = hinf_norm(G).norm
    assert with_candidate == pytest.approx(without, rel=1e-9)
    assert wrong == pytest.approx(without, rel=1e-9)


def test_a_compiled_peak_that_is_not_the_peak_is_not_returned():
    # Two resonances; the candidate points at the lower one (as AB13DD's peak on the
    # hydraulic H∞/CLTR loop does: 9.39 rad/s against the true 10⁻³ rad/s, 4e-7 low).
    G = ct.ss(ct.tf([1.0], [1.0, 2e-2, 1.0]) + ct.tf([100.0], [1.0, 2.0, 100.0]))
    low = float(np.linalg.norm(np.atleast_2d(G(10j)), 2))
    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(norms, "compiled_peak_frequency", lambda *args: np.array([10.0]))
        norm, peak = hinf_norm(G)
    assert norm > 5 * low
    assert norm == pytest.approx(hinf_norm(G).norm, rel=1e-9)
    assert peak == pytest.approx(1.0, rel=1e-3)


def test_a_peak_beyond_the_last_crossing_is_found():
    """The level's crossings are tested between each other and beyond the last one.

    A discrete controller minus its 5-state Hankel-norm reduction: the error equals
    σ̄(D) = 1.063172e-7 at z = −1 and stays above it from the one crossing of the
    next level on, peaking at 17.99 rad/s. Before, the interval beyond the last
    crossing was never tested and the norm was reported 0.2 % low, at the wrong peak.
    """
    import mpmath as mp

    from cltr.reduction import reduce_controller
    from tests.test_reduction import random_controller

    K = random_controller(71, dt=0.1)
    difference = ct.ss(ct.parallel(K, -reduce_controller(K, 5, method="hankel").controller))
    mp.mp.dps = 40
    z = mp.exp(1j * 17.988515563906557 * 0.1)
    A, B, C, D = (mp.matrix(np.asarray(M).tolist()) for M in (
        difference.A, difference.B, difference.C, difference.D))
    exact = max(abs(v) for v in mp.svd_c(C * mp.inverse(z * mp.eye(A.rows) - A) * B + D,
                                          compute_uv=False))
    norm = hinf_norm(difference)
    assert norm.norm >= float(exact) * (1 - 1e-9)
    assert abs(norm.peak_frequency - 17.9885) < 0.05
