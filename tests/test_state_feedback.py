"""One-Riccati H∞ state feedback (section 2.6.2) and its γ search."""

from __future__ import annotations

import control as ct
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from cltr import (
    GeneralizedPlant,
    InfeasibleGammaError,
    StabilizabilityError,
    augment,
    hinf_dgkf,
    hinf_norm,
    hinf_state_feedback,
)
from cltr.state_feedback import zhou_khargonekar_data


def random_plant(seed: int, *, d12_rank: int | None = None, with_d11: bool = False
                 ) -> GeneralizedPlant:
    rng = np.random.default_rng(seed)
    n, nw, nu, nz = (int(rng.integers(2, 6)), int(rng.integers(1, 3)), int(rng.integers(1, 3)),
                     int(rng.integers(2, 4)))
    D12 = rng.standard_normal((nz, nu))
    if d12_rank is not None:
        U, s, Vt = np.linalg.svd(D12, full_matrices=False)
        s[d12_rank:] = 0.0
        D12 = U @ np.diag(s) @ Vt
    return GeneralizedPlant(
        A=rng.standard_normal((n, n)), B1=rng.standard_normal((n, nw)),
        B2=rng.standard_normal((n, nu)), C1=rng.standard_normal((nz, n)),
        D11=0.2 * rng.standard_normal((nz, nw)) if with_d11 else None, D12=D12)


def test_scalar_example_has_the_closed_form_optimum():
    # ẋ = −x + w + u, z = [x; u]: with u = −kx, ‖T‖∞ = √(1 + k²)/(1 + k), least at k = 1.
    P = GeneralizedPlant(A=[[-1.0]], B1=[[1.0]], B2=[[1.0]], C1=[[1.0], [0.0]],
                         D12=[[0.0], [1.0]])
    design = hinf_state_feedback(P, tol=1e-6)
    assert design.gamma == pytest.approx(1 / np.sqrt(2), rel=2e-6)
    assert design.closed_loop_norm < design.gamma


@settings(max_examples=15)
@given(seed=st.integers(0, 10_000), rank=st.sampled_from([None, 0, 1]),
       with_d11=st.booleans())
def test_design_is_verified_for_any_rank_of_d12(seed, rank, with_d11):
    P = random_plant(seed, d12_rank=rank, with_d11=with_d11)
    try:
        design = hinf_state_feedback(P, tol=1e-3)
    except StabilizabilityError:
        return
    A_cl = P.A - P.B2 @ design.Kc
    assert np.all(np.linalg.eigvals(A_cl).real < 0)
    assert hinf_norm(design.closed_loop).norm == pytest.approx(design.closed_loop_norm)
    assert design.closed_loop_norm < design.gamma
    assert design.X.definiteness in ("positive definite", "positive semidefinite")
    assert design.gamma > np.linalg.norm(P.D11, 2)


@settings(max_examples=10)
@given(seed=st.integers(0, 10_000))
def test_state_feedback_optimum_is_below_output_feedback_and_approached_by_it(seed):
    rng = np.random.default_rng(seed)
    base = random_plant(seed)
    n, nw = base.n, base.nw
    P = GeneralizedPlant(A=base.A, B1=np.hstack([base.B1, np.zeros((n, n))]), B2=base.B2,
                         C1=base.C1, D12=base.D12, C2=rng.standard_normal((1, n)),
                         D21=np.hstack([rng.standard_normal((1, nw)), np.zeros((1, n))]))
    try:
        state = hinf_state_feedback(P, tol=1e-4)
        output = hinf_dgkf(P, tol=1e-4)
    except StabilizabilityError:
        return
    assert state.gamma <= output.gamma * (1 + 2e-4)
    # measuring the whole state through a little noise cannot beat state feedback either
    # (it need not come close: where the state-feedback infimum needs unbounded gain,
    # the noise keeps the output-feedback optimum away, seen at seed 92: 1.6e-5 vs 6.2)
    delta = 1e-3
    full = GeneralizedPlant(A=P.A, B1=P.B1, B2=P.B2, C1=P.C1, D12=P.D12, C2=np.eye(n),
                            D21=np.hstack([np.zeros((n, nw)), delta * np.eye(n)]))
    nearly = hinf_dgkf(full, tol=1e-4).gamma
    assert state.gamma <= nearly * (1 + 2e-4)


def test_hydraulic_actuator_problem_with_d12_zero_gives_large_gains():
    G = ct.tf([9000.0], [1.0, 30.0, 700.0, 1000.0])
    P = augment(G, ws=ct.tf([5.0], [1.0, 0.001]), wt=ct.tf([9.5, 95.0], [1.0, 300.0]))
    assert not np.any(P.D12)
    design = hinf_state_feedback(P, tol=1e-4)
    assert design.closed_loop_norm < design.gamma
    assert np.abs(design.Kc).max() > 1e6          # the ε route: gains the size the thesis prints
    assert design.eps < 1e-3
    assert all(t.reason for t in design.trials)


def test_zhou_khargonekar_matrices():
    P = random_plant(3, with_d11=True)
    data = zhou_khargonekar_data(P, 10.0)
    np.testing.assert_allclose(data.U @ data.Sigma2, P.D12, atol=1e-12)
    if data.Phi.size:
        np.testing.assert_allclose(data.Phi @ data.Sigma2.T, 0.0, atol=1e-12)
    # E_H Ξ_H E_Hᵀ is an orthogonal projector, so C_Hᵀ(I − E_HΞ_HE_Hᵀ)C_H ≥ 0
    projector = data.E_H @ data.Xi @ data.E_H.T
    np.testing.assert_allclose(projector @ projector, projector, atol=1e-10)


def test_bad_input_is_refused():
    P = GeneralizedPlant(A=[[-1.0]], B1=[[1.0]], B2=[[1.0]], C1=[[1.0], [0.0]], D11=[[0.0], [2.0]],
                         D12=[[0.0], [1.0]])
    with pytest.raises(InfeasibleGammaError, match="γ²I − D11ᵀD11 positive definite"):
        hinf_state_feedback(P, gamma=1.5)
    Q = GeneralizedPlant(A=[[-1.0]], B1=[[1.0]], B2=[[1.0]], C1=[[1.0], [0.0]],
                         D12=[[0.0], [1.0]])
    with pytest.raises(InfeasibleGammaError, match="no stabilizing solution X ≥ 0 for any ε"):
        hinf_state_feedback(Q, gamma=0.5)
    with pytest.raises(StabilizabilityError, match=r"\(A, B2\) is not stabilizable"):
        hinf_state_feedback(GeneralizedPlant(A=[[1.0]], B1=[[1.0]], B2=[[0.0]], C1=[[1.0]]))
