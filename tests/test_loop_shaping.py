"""Normalized-coprime-factor loop shaping and the margin b: the identities, on random plants."""

from __future__ import annotations

import control as ct
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from cltr.bilinear import z_to_w
from cltr.errors import (
    DimensionError,
    InfeasibleGammaError,
    NonFiniteError,
    ParameterError,
    StabilizabilityError,
    TimeDomainError,
)
from cltr.generalized import GeneralizedPlant
from cltr.hinf import hinf_dgkf
from cltr.loop_shaping import four_block, ncf_loop_shaping, ncf_margin
from cltr.lti import frequency_response
from cltr.storage import load_design


def random_plant(seed: int, discrete: bool = False, feedthrough: bool = False) -> ct.StateSpace:
    """A random plant with 1–2 inputs and outputs, its slowest pole at Re s ∈ (−1, 1).

    Unstable in general (half of them), but not so unstable that b_max ≈ 10⁻⁴, where
    a central controller near γ_min is refused as not certified (undecided).
    """
    rng = np.random.default_rng(seed)
    n, m, p = int(rng.integers(1, 6)), int(rng.integers(1, 3)), int(rng.integers(1, 3))
    A = rng.standard_normal((n, n))
    A -= (np.linalg.eigvals(A).real.max() - rng.uniform(-1.0, 1.0)) * np.eye(n)
    B, C = rng.standard_normal((n, m)), rng.standard_normal((p, n))
    D = rng.standard_normal((p, m)) if feedthrough else np.zeros((p, m))
    if discrete:
        A *= 1.2 / max(1.0, float(np.abs(np.linalg.eigvals(A)).max()))
        return ct.ss(A, B, C, D, 0.1)
    return ct.ss(A, B, C, D)


def four_block_plant(G: ct.StateSpace) -> GeneralizedPlant:
    """The general H∞ problem whose optimum is γ_min.

    w = [d_o; d_i], z = [y; u], y = G(u + d_i) + d_o.
    """
    p, m = G.noutputs, G.ninputs
    return GeneralizedPlant(
        A=G.A, B1=np.hstack([np.zeros((G.nstates, p)), G.B]), B2=G.B,
        C1=np.vstack([G.C, np.zeros((m, G.nstates))]),
        D11=np.block([[np.eye(p), G.D], [np.zeros((m, p + m))]]),
        D12=np.vstack([G.D, np.eye(m)]), C2=G.C, D21=np.hstack([np.eye(p), G.D]), D22=G.D)


def test_first_order_unstable_plant_has_the_closed_form_optimum():
    """1/(s − 1): X = Z = 1 + √2, so γ_min = (4 + 2√2)^½ and b_max = 1/γ_min = sin(π/8)."""
    design = ncf_loop_shaping(ct.tf([1.0], [1.0, -1.0]), factor=1.01)
    assert design.X.X[0, 0] == pytest.approx(1 + np.sqrt(2), rel=1e-12)
    assert design.gamma_min == pytest.approx(np.sqrt(4 + 2 * np.sqrt(2)), rel=1e-12)
    assert design.gamma_lower <= np.sqrt(4 + 2 * np.sqrt(2)) <= design.gamma_upper
    assert ncf_margin(([[1.0]], [[1.0]], [[1.0]], [[0.0]]), 1 + np.sqrt(2)).margin == (
        pytest.approx(np.sin(np.pi / 8), rel=1e-9))


@settings(max_examples=8, deadline=None)
@given(seed=st.integers(0, 10_000), feedthrough=st.booleans())
def test_gamma_min_is_the_optimum_of_the_general_hinf_problem(seed, feedthrough):
    """γ_min from two Riccati equations equals DGKF's bisection on the four-block problem."""
    G = random_plant(seed, feedthrough=feedthrough)
    design = ncf_loop_shaping(G)
    searched = hinf_dgkf(four_block_plant(G), tol=1e-5)
    # Both brackets are proved (DGKF's lower end by certificates, its upper end by a
    # design; γ_min's from the Riccati solutions' errors), so they must overlap. (How
    # narrow DGKF's is depends on its search: on a plant with γ_min ≈ 10⁴ it stopped
    # 0.15 % above γ_min, its lower end proved just below.)
    assert searched.gamma_lower <= design.gamma_upper
    assert design.gamma_lower <= searched.gamma


@settings(max_examples=10, deadline=None)
@given(seed=st.integers(0, 10_000), factor=st.sampled_from([1.01, 1.1, 2.0]),
       feedthrough=st.booleans())
def test_the_central_controller_keeps_its_margin_between_one_over_gamma_and_b_max(
        seed, factor, feedthrough):
    """1/γ ≤ b(G_s, K_s) ≤ b_max = 1/γ_min, with b computed independently by ncf_margin.

    b = 1/γ exactly does not hold for the suboptimal central controller: its norm is
    below γ (random plants: b·γ between 1 and 1.2), and it tends to b_max as γ → γ_min.
    """
    design = ncf_loop_shaping(random_plant(seed, feedthrough=feedthrough), factor=factor)
    margin = ncf_margin(design.shaped_plant, design.shaped_controller).margin
    assert margin == pytest.approx(design.margin, rel=1e-9)
    assert 1.0 / design.gamma <= margin <= (1.0 / design.gamma_lower) * (1 + 1e-9)


@settings(max_examples=6, deadline=None)
@given(seed=st.integers(0, 10_000))
def test_the_margin_is_that_of_negative_feedback_and_symmetric(seed):
    """b(G, K) is checked on the frequency responses of the loop u = −Ky, and b(G, K) = b(K, G)."""
    design = ncf_loop_shaping(random_plant(seed))
    G, K = design.shaped_plant, design.shaped_controller
    margin, peak = ncf_margin(G, K)
    omega = np.concatenate([np.logspace(-3, 3, 200), [peak]])
    g, k = frequency_response(G, omega), frequency_response(K, omega)
    identity = np.eye(G.noutputs)
    sensitivity = np.linalg.inv(identity + g @ k)          # negative feedback: I + GK
    blocks = np.concatenate([np.concatenate([sensitivity, sensitivity @ g], axis=2),
                             np.concatenate([k @ sensitivity, k @ sensitivity @ g], axis=2)],
                            axis=1)
    sigma = np.linalg.svd(blocks, compute_uv=False)[:, 0]
    assert sigma.max() <= (1.0 / margin) * (1 + 1e-8)      # the exact norm bounds the grid
    assert sigma[-1] == pytest.approx(1.0 / margin, rel=1e-8)   # and is attained at its peak
    assert ncf_margin(K, G).margin == pytest.approx(margin, rel=1e-8)
    # python-control's negative-feedback loop (its own sign convention) has the same poles.
    peer = np.sort_complex(ct.feedback(G, K, sign=-1).poles())
    ours = np.sort_complex(np.linalg.eigvals(four_block(G, K)[0].A))
    assert np.allclose(peer, ours, rtol=1e-6, atol=1e-9) and (peer.real < 0).all()


def test_the_margin_matches_matlabs_printed_example():
    """MathWorks' ncfmargin page: p = 4/(s − 0.001) with the controllers 1 and 10 (negative
    feedback) prints margins 0.7069 and 0.0995."""
    plant = ct.tf([4.0], [1.0, -0.001])
    assert round(ncf_margin(plant, 1.0).margin, 4) == 0.7069
    assert round(ncf_margin(plant, 10.0).margin, 4) == 0.0995


def test_an_unstable_loop_has_margin_zero():
    assert ncf_margin(ct.tf([1.0], [1.0, -1.0]), 0.5) == (0.0, pytest.approx(np.nan, nan_ok=True))


@settings(max_examples=6, deadline=None)
@given(seed=st.integers(0, 10_000))
def test_a_discrete_design_keeps_its_levels_in_the_z_plane(seed):
    """The w-plane preserves γ_min and b: the discrete loop, on the unit circle, keeps them."""
    G = random_plant(seed, discrete=True)
    design = ncf_loop_shaping(G, factor=1.05)
    assert design.controller.dt == G.dt
    margin = ncf_margin(G, design.shaped_controller).margin
    assert 1.0 / design.gamma <= margin <= (1.0 / design.gamma_lower) * (1 + 1e-9)
    continuous = ncf_loop_shaping(z_to_w(G), factor=1.05)
    assert continuous.gamma_min == pytest.approx(design.gamma_min, rel=1e-12)


def test_weights_shape_the_plant_and_the_controller():
    """G_s = W₂GW₁ and K = W₁K_sW₂, on the responses; stable plants need no special path."""
    G = ct.tf([1.0], [1.0, 2.0, 1.0])
    W1, W2 = ct.tf([1.0, 1.0], [1.0, 0.0]), ct.tf([10.0], [1.0, 10.0])
    design = ncf_loop_shaping(G, W1, W2)
    omega = np.logspace(-2, 2, 50)
    w1, w2 = frequency_response(W1, omega), frequency_response(W2, omega)
    shaped = w2 @ frequency_response(G, omega) @ w1
    assert np.allclose(frequency_response(design.shaped_plant, omega), shaped, rtol=1e-10)
    controller = w1 @ frequency_response(design.shaped_controller, omega) @ w2
    assert np.allclose(frequency_response(design.controller, omega), controller, rtol=1e-9)
    assert design.controller.input_labels == ["e[0]"]
    unweighted = ncf_loop_shaping(G)
    assert unweighted.W2.nstates == 0 and np.array_equal(unweighted.W2.D, [[1.0]])
    assert 1.0 / unweighted.gamma <= unweighted.margin


def test_the_design_reports_and_round_trips(tmp_path):
    design = ncf_loop_shaping(ct.tf([1.0], [1.0, -1.0]))
    text = design.summary()
    assert "γ_min" in text and "b(G_s, K_s)" in text and "bracket" in text
    design.save(tmp_path / "ncf.npz")
    loaded = load_design(tmp_path / "ncf.npz")
    assert loaded.gamma_min == design.gamma_min and loaded.margin == design.margin
    assert np.array_equal(loaded.controller.A, design.controller.A)


def test_four_block_has_the_plants_outputs_first():
    closed, stable = four_block(ct.tf([1.0], [1.0, 1.0]), 0.0)
    assert stable and np.allclose(closed.D, [[1.0, 0.0], [0.0, 0.0]])


@pytest.mark.parametrize(("call", "error", "words"), [
    (lambda: ncf_loop_shaping(ct.tf([1.0], [1.0, -1.0]), factor=1.0), ParameterError,
     "factor must exceed 1"),
    (lambda: ncf_loop_shaping(ct.tf([1.0], [1.0, -1.0]), factor=1.1, gamma=3.0), ParameterError,
     "not both"),
    (lambda: ncf_loop_shaping(ct.tf([1.0], [1.0, -1.0]), gamma=2.0), InfeasibleGammaError,
     "not above γ_min"),
    (lambda: ncf_loop_shaping(ct.tf([1.0], [1.0, -1.0]), np.eye(2)), DimensionError,
     "W1 must be 1×1"),
    (lambda: ncf_loop_shaping(ct.tf([1.0], [1.0, -1.0]), ct.tf([1.0], [1.0, 0.5], 0.1)),
     TimeDomainError, "continuous-time system is required"),
    (lambda: ncf_loop_shaping(([[1.0, 0.0], [0.0, -1.0]], [[0.0], [1.0]], [[1.0, 1.0]], [[0.0]])),
     StabilizabilityError, "not stabilizable"),
    (lambda: ncf_loop_shaping(([[np.nan]], [[1.0]], [[1.0]], [[0.0]])), NonFiniteError, "NaN"),
    (lambda: ncf_loop_shaping(2.0), DimensionError, "no states"),
    (lambda: ncf_margin(ct.tf([1.0], [1.0, 1.0]), np.ones((2, 2))), DimensionError, "K must map"),
])
def test_bad_input_is_refused_by_name(call, error, words):
    with pytest.raises(error, match=words):
        call()
