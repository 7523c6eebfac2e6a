"""Controller reduction: every bound holds against the exact error, on random controllers."""

from __future__ import annotations

import importlib.util

import control as ct
import mpmath as mp
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from cltr.bilinear import z_to_w
from cltr.errors import DimensionError, ParameterError, UnstableSystemError
from cltr.generalized import augment
from cltr.loop_shaping import ncf_loop_shaping, ncf_margin
from cltr.lti import frequency_response
from cltr.norms import difference_norm
from cltr.recovery import hinf_cltr
from cltr.reduction import hankel_singular_values, reduce_controller
from tests.test_loop_shaping import four_block_plant, random_plant

SLYCOT = importlib.util.find_spec("slycot") is not None
#: The exact error is a value of σ̄ at a frequency, evaluated in floating point: where
#: the bound is attained (the last state of a relaxation system truncated: the error
#: peaks at ω = 0 and equals 2σₙ) the two agree to this relative rounding, not better.
EVALUATION_RTOL = 1e-9
#: The computed K_r carries the round-off of the computation that forms it (the split,
#: the balancing bases, the bilinear maps), which the bound, a theorem about exact
#: arithmetic, does not cover; ``rounding`` measures it on the same computation kept at
#: full order. On 2 700 random reductions the error exceeded the bound in 25, by at
#: most 0.99 × ``rounding``; the tests allow twice that. (The Hankel singular values
#: themselves are bounded from above: see the 50-digit test below.)
ROUNDING_FACTOR = 2.0


def random_controller(seed: int, unstable: int = 0, dt: float = 0.0) -> ct.StateSpace:
    """A random controller of order 3–8, 1–2 inputs and outputs, ``unstable`` poles in the RHP."""
    rng = np.random.default_rng(seed)
    n, m, p = int(rng.integers(3, 9)), int(rng.integers(1, 3)), int(rng.integers(1, 3))
    poles = -rng.uniform(0.05, 20.0, n)
    poles[:unstable] = rng.uniform(0.1, 2.0, unstable)
    V = rng.standard_normal((n, n))
    A = V @ np.diag(poles) @ np.linalg.inv(V)
    K = ct.ss(A, rng.standard_normal((n, m)), rng.standard_normal((p, n)),
              rng.standard_normal((p, m)))
    return ct.c2d(K, dt, "tustin") if dt else K


@settings(max_examples=12, deadline=None)
@given(seed=st.integers(0, 10_000), unstable=st.sampled_from([0, 0, 1, 2]),
       discrete=st.booleans(), method=st.sampled_from(["balanced", "hankel"]))
def test_every_order_keeps_its_bound(seed, unstable, discrete, method):
    """‖K − K_r‖∞ ≤ 2Σ_{i>r}σᵢ (balanced truncation) or Σ of the distinct σᵢ removed
    (Hankel-norm steps) at every order, for stable, unstable and discrete controllers."""
    K = random_controller(seed, unstable, dt=0.1 if discrete else 0.0)
    for order in range(unstable, K.nstates + 1):
        reduced = reduce_controller(K, order, method=method)
        assert reduced.order == reduced.controller.nstates <= order
        assert reduced.kept_states == unstable
        assert reduced.error <= (reduced.bound + ROUNDING_FACTOR * reduced.rounding) * (
            1 + EVALUATION_RTOL)
        # Measured up to 3.2e-7 of σ₁ on the 2 700 (badly conditioned modal bases).
        assert reduced.rounding <= 1e-6 * max(1.0, reduced.hankel_singular_values.max())
        if reduced.controller is not K:
            # The exact error is the difference's norm, computed apart from the reduction.
            assert reduced.error == pytest.approx(difference_norm(K, reduced.controller),
                                                  rel=1e-9)
        assert reduced.controller.dt == K.dt


@settings(max_examples=8, deadline=None)
@given(seed=st.integers(0, 10_000))
def test_a_minimal_controller_at_its_own_order_is_returned_unchanged(seed):
    K = random_controller(seed, unstable=1)
    reduced = reduce_controller(K, K.nstates)
    assert reduced.controller is K and reduced.error == 0.0 and reduced.bound == 0.0


def test_the_hankel_singular_values_do_not_depend_on_the_units_of_the_states():
    """A state scaling of 10⁸ (the thesis's gains) changes no Hankel singular value."""
    K = random_controller(3)
    T = np.diag(10.0 ** np.linspace(-8, 8, K.nstates))
    scaled = ct.ss(np.linalg.solve(T, K.A @ T), np.linalg.solve(T, K.B), K.C @ T, K.D)
    assert np.allclose(hankel_singular_values(scaled), hankel_singular_values(K), rtol=1e-8)
    reduced = reduce_controller(scaled, 2)
    assert reduced.error <= (reduced.bound + ROUNDING_FACTOR * reduced.rounding) * (
        1 + EVALUATION_RTOL)


@settings(max_examples=8, deadline=None)
@given(seed=st.integers(0, 10_000))
def test_one_hankel_step_leaves_an_all_pass_error_of_the_smallest_value(seed):
    """Removing the last state by Glover's formula: ‖K − K_r‖∞ = σₙ exactly, and the
    Hankel-norm bound Σσᵢ is half the truncation's 2Σσᵢ."""
    K = random_controller(seed)
    hankel = reduce_controller(K, K.nstates - 1, method="hankel")
    smallest = hankel.hankel_singular_values[-1]
    # Near the round-off floor (σₙ ≈ 1e-10·σ₁) the computation's own error shows.
    assert abs(hankel.error - smallest) <= 1e-6 * smallest + ROUNDING_FACTOR * hankel.rounding
    truncated = reduce_controller(K, K.nstates - 1)
    assert hankel.bound == pytest.approx(truncated.bound / 2, rel=1e-12)


def test_an_exact_error_below_the_responses_is_refused(monkeypatch):
    """The exact ‖K − K_r‖∞ is checked against a grid: a norm computation that fails
    (here: made to report half) raises instead of returning a wrong error."""
    import cltr.reduction as reduction

    monkeypatch.setattr(reduction, "difference_norm",
                        lambda first, second: 0.5 * difference_norm(first, second))
    with pytest.raises(reduction.ConvergenceError, match="the norm computation failed"):
        reduce_controller(random_controller(3), 2)


def test_the_first_order_lag_has_hankel_value_one_half():
    assert hankel_singular_values(ct.tf([1.0], [1.0, 1.0]))[0] == pytest.approx(0.5, rel=1e-12)


def exact_hankel_singular_values(K: ct.StateSpace) -> np.ndarray:
    """The Hankel singular values to 50 digits (mpmath): Gramians by the Kronecker form."""
    mp.mp.dps = 50
    n = K.nstates
    A, B, C = (mp.matrix(np.asarray(M).tolist()) for M in (K.A, K.B, K.C))

    def gramian(A, M):
        kron = mp.zeros(n * n, n * n)
        for i in range(n):
            for j in range(n):
                for k in range(n):
                    kron[i * n + j, k * n + j] += A[i, k]
                    kron[i * n + j, i * n + k] += A[j, k]
        x = mp.lu_solve(kron, mp.matrix([-M[i, j] for i in range(n) for j in range(n)]))
        return mp.matrix([[x[i * n + j] for j in range(n)] for i in range(n)])

    values = mp.eig(gramian(A, B * B.T) * gramian(A.T, C.T * C))[0]
    return np.array(sorted((float(mp.sqrt(mp.re(v))) for v in values), reverse=True))


@pytest.mark.parametrize(("seed", "dt"), [(0, 0.0), (136, 0.1)])
def test_the_bound_uses_certified_upper_ends_of_the_hankel_singular_values(seed, dt):
    """Each σ's upper end lies above its 50-digit value; the small ones are not exact.

    Seed 136 (discrete, reduced in its w-plane): σ₈ = 7.78697e-9 exactly, computed
    7.7811e-9 after the modal split (7.5e-4 low), so 2σ̂₈ is below the true error of the
    truncation to 7 states, and only the upper end bounds it.
    """
    K = random_controller(seed, dt=dt)
    reduction = reduce_controller(K, 2)
    exact = exact_hankel_singular_values(z_to_w(K) if dt else K)
    computed, upper = reduction.hankel_singular_values, reduction.hankel_upper_ends
    assert np.all(exact <= upper) and np.all(2 * computed - upper <= exact)
    assert np.allclose(computed[:4], exact[:4], rtol=1e-9)


@pytest.mark.skipif(not SLYCOT, reason="python-control's balred and hsvd need slycot")
@settings(max_examples=6, deadline=None)
@given(seed=st.integers(0, 10_000))
def test_balanced_truncation_agrees_with_python_controls_balred(seed):
    """The same large Hankel singular values and (distinct ones) the same K_r as balred.

    The small ones differ: slycot's ``hsvd`` gives σ₈ = 1.8708e-6 for seed 0, whose
    50-digit value is 1.73114e-6 (cltr: 1.73114e-6).
    """
    K = random_controller(seed)
    ours = reduce_controller(K, 2)
    large = ours.hankel_singular_values >= 1e-3 * ours.hankel_singular_values[0]
    assert np.allclose(ours.hankel_singular_values[large], ct.hsvd(K)[large], rtol=1e-7)
    peer = ct.balred(K, 2)
    omega = np.logspace(-3, 3, 60)
    difference = frequency_response(ours.controller, omega) - frequency_response(peer, omega)
    assert np.abs(difference).max() <= 1e-6 * max(1.0, ours.bound)


def test_the_order_is_chosen_by_the_level_reached():
    """An H∞/CLTR compensator reduced to the lowest order within 1 % of its level."""
    G = ct.tf([1.0], [1.0, 2.0, 1.0]) * ct.tf([1.0], [0.1, 1.0])
    P = augment(ct.ss(G), ws=ct.tf([1.0], [1.0, 0.01]), wks=0.1, wt=ct.tf([1.0, 1.0], [0.01, 10.0]))
    design = hinf_cltr(P, 1.2 * hinf_cltr(P).gamma)
    reduced = reduce_controller(design.controller, plant=P, level_within=0.01)
    assert reduced.original_closed_loop_norm == pytest.approx(design.closed_loop_norm, rel=1e-8)
    assert reduced.closed_loop_stable
    assert reduced.closed_loop_norm <= 1.01 * reduced.original_closed_loop_norm
    assert reduced.order < design.controller.nstates
    # The recovery error against T_cs: exactly zero for K (a stable plant, K_f = B₁),
    # measured for K_r.
    recovered = reduce_controller(design.controller, reduced.order, plant=P,
                                  target=design.state_feedback_loop)
    assert recovered.original_recovery_error == pytest.approx(design.recovery_error, abs=1e-9)
    assert recovered.recovery_error == pytest.approx(
        difference_norm(P.closed_loop(reduced.controller), design.state_feedback_loop), rel=1e-9)
    below = reduce_controller(design.controller, reduced.order - 1, plant=P)
    assert not below.closed_loop_stable or (
        below.closed_loop_norm > 1.01 * reduced.original_closed_loop_norm)


@pytest.mark.parametrize(("call", "error", "words"), [
    (lambda: reduce_controller(random_controller(1, unstable=2), 1), ParameterError,
     "order must be between 2"),
    (lambda: reduce_controller(random_controller(1)), ParameterError, "needs the plant"),
    (lambda: reduce_controller(random_controller(1), 1, method="weighted"), ParameterError,
     "needs the plant"),
    (lambda: reduce_controller(random_controller(1), 1, method="optimal"), ParameterError,
     "method must be"),
    (lambda: reduce_controller(random_controller(1), 1, target=random_controller(2)),
     ParameterError, "target loop needs the plant"),
    (lambda: reduce_controller(random_controller(1), 1, plant=ct.tf([1.0], [1.0, 1.0])),
     DimensionError, "GeneralizedPlant"),
    (lambda: hankel_singular_values(ct.tf([1.0], [1.0, -1.0])), UnstableSystemError,
     "stable systems"),
])
def test_bad_input_is_refused_by_name(call, error, words):
    with pytest.raises(error, match=words):
        call()


@settings(max_examples=8, deadline=None)
@given(seed=st.integers(0, 10_000))
def test_coprime_reduction_keeps_its_bound_and_its_stability_guarantee(seed):
    """On loop-shaping controllers: σ < 1 (normalized factors), the factor error within its
    bound, and K_r stabilizing wherever that error is below b(G, K), as the theorem says."""
    G = random_plant(seed)
    design = ncf_loop_shaping(G, factor=1.1)
    K, P = -design.shaped_controller, four_block_plant(G)    # u = K y, positive form
    for order in range(0, K.nstates + 1):
        reduced = reduce_controller(K, order, method="coprime", plant=P)
        assert np.all(reduced.hankel_singular_values < 1.0)
        assert reduced.margin == pytest.approx(design.margin, rel=1e-8)
        assert reduced.bounded_error <= (reduced.bound + ROUNDING_FACTOR * reduced.rounding) * (
            1 + EVALUATION_RTOL)
        if reduced.stability_guaranteed:
            assert reduced.closed_loop_stable
        if reduced.closed_loop_stable:
            # T_zw is the four-block transfer: its level is 1/b of the reduced loop.
            assert reduced.closed_loop_norm == pytest.approx(
                1.0 / ncf_margin(G, -reduced.controller).margin, rel=1e-7)


def test_the_loop_weighted_reduction_reports_its_weighted_error():
    G = ct.tf([1.0], [1.0, 2.0, 1.0]) * ct.tf([1.0], [0.1, 1.0])
    P = augment(ct.ss(G), ws=ct.tf([1.0], [1.0, 0.01]), wks=0.1, wt=ct.tf([1.0, 1.0], [0.01, 10.0]))
    K = hinf_cltr(P, 1.2 * hinf_cltr(P).gamma).controller
    chosen = reduce_controller(K, method="weighted", plant=P)
    assert chosen.bound is None and chosen.order < K.nstates
    assert chosen.closed_loop_stable and (
        chosen.closed_loop_norm <= 1.01 * chosen.original_closed_loop_norm)
    values = chosen.hankel_singular_values
    assert np.all(np.diff(values) <= 0) and chosen.bounded_error > 0
    assert reduce_controller(K, K.nstates, method="weighted", plant=P).controller is K
