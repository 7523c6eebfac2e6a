"""DGKF two-Riccati synthesis: verified norms, an independent bisection, and slycot's SB10AD."""

from __future__ import annotations

import control as ct
import numpy as np
import pytest
import scipy.linalg as sla
from hypothesis import given, settings
from hypothesis import strategies as st

from cltr import (
    GeneralizedPlant,
    InfeasibleGammaError,
    PlantAssumptionError,
    StabilizabilityError,
    hinf_dgkf,
    hinf_norm,
    hinf_state_feedback,
    singular_values,
)


def standard_problem(seed: int) -> GeneralizedPlant:
    """A random plant already in the thesis's form: D11 = 0, D12ᵀ[C1 D12] = [0 I], ..."""
    rng = np.random.default_rng(seed)
    n, nw1, nz1 = int(rng.integers(2, 6)), int(rng.integers(1, 3)), int(rng.integers(1, 3))
    nu = ny = 1
    A = rng.standard_normal((n, n))
    B1 = np.hstack([rng.standard_normal((n, nw1)), np.zeros((n, ny))])
    C1 = np.vstack([rng.standard_normal((nz1, n)), np.zeros((nu, n))])
    return GeneralizedPlant(
        A=A, B1=B1, B2=rng.standard_normal((n, nu)), C1=C1,
        D12=np.vstack([np.zeros((nz1, nu)), np.eye(nu)]), C2=rng.standard_normal((ny, n)),
        D21=np.hstack([np.zeros((ny, nw1)), np.eye(ny)]))


def stabilizing_solution(H: np.ndarray) -> np.ndarray | None:
    """Riccati solution from the stable invariant subspace of a Hamiltonian (ordered Schur)."""
    n = H.shape[0] // 2
    eigenvalues = np.linalg.eigvals(H)
    if np.min(np.abs(eigenvalues.real)) < 1e-9 * max(1.0, np.abs(eigenvalues).max()):
        return None
    _, Z, dimension = sla.schur(H, sort="lhp")
    if dimension != n or np.linalg.cond(Z[:n, :n]) > 1e12:
        return None
    X = Z[n:, :n] @ np.linalg.inv(Z[:n, :n])
    return (X + X.T) / 2


def independently_feasible(P: GeneralizedPlant, gamma: float) -> bool:
    """The three conditions of section 2.5.5.2, written from the thesis's equations."""
    A, B1, B2, C1, C2 = P.A, P.B1, P.B2, P.C1, P.C2
    X = stabilizing_solution(np.block([[A, B1 @ B1.T / gamma**2 - B2 @ B2.T],
                                       [-C1.T @ C1, -A.T]]))
    Y = stabilizing_solution(np.block([[A.T, C1.T @ C1 / gamma**2 - C2.T @ C2],
                                       [-B1 @ B1.T, -A]]))
    if X is None or Y is None:
        return False
    psd = all(np.linalg.eigvalsh(M).min() > -1e-8 * max(1.0, np.abs(M).max()) for M in (X, Y))
    return psd and np.max(np.abs(np.linalg.eigvals(X @ Y))) < gamma**2


@settings(max_examples=12)
@given(seed=st.integers(0, 10_000))
def test_optimum_is_confirmed_by_an_independent_bisection(seed):
    P = standard_problem(seed)
    try:
        design = hinf_dgkf(P, tol=1e-4)
    except StabilizabilityError:
        return
    gamma = design.gamma
    assert design.closed_loop_norm < gamma
    assert hinf_norm(design.closed_loop).norm == pytest.approx(design.closed_loop_norm)
    assert independently_feasible(P, gamma * (1 + 1e-3))
    assert not independently_feasible(P, gamma * (1 - 1e-3))
    # the log explains each γ
    assert any(t.feasible for t in design.trials) and all(t.reason for t in design.trials)


@settings(max_examples=12)
@given(seed=st.integers(0, 10_000))
def test_against_slycot_sb10ad_where_the_peer_is_right(seed):
    pytest.importorskip("slycot")
    P = standard_problem(seed)
    try:
        ours = hinf_dgkf(P, tol=1e-5)
        _, closed, peer_gamma, _ = ct.hinfsyn(P.ss, P.ny, P.nu)
    except Exception:         # unstabilizable draws, or the peer refusing the problem
        return
    # our closed loop measured by the peer's norm routine too. Near the optimal γ the
    # loop is almost all-pass (σ̄ ≈ γ over decades); there AB13DD was seen to
    # overshoot by 8e-6 relative (seed 33: 2330.5319 against at most 2330.51311 on any
    # dense evaluation), hence 1e-4 here, and a dense-evaluation check of our value.
    assert ct.linfnorm(ours.closed_loop, tol=1e-10)[0] == pytest.approx(ours.closed_loop_norm,
                                                                         rel=1e-4)
    # Frequency responses of these near-optimal loops differ between evaluation
    # methods (python-control's against cltr's balanced one) by up to ~1e-6
    # relative (seed 22: 6.6e-7), which bounds how exactly any norm can be checked.
    w = np.unique(np.r_[np.logspace(-3, 4, 2000), np.abs(ours.closed_loop.poles())])
    dense = singular_values(ours.closed_loop, w)[:, 0].max()
    assert dense <= ours.closed_loop_norm * (1 + 1e-5)
    # judge the peer: its controller must stabilize and achieve its γ, and its γ must
    # pass the independent existence test; it does not always (unstable loops, or a γ
    # below what its controller achieves have been seen)
    peer_right = (ct.isctime(closed) and np.all(closed.poles().real < 0)
                  and hinf_norm(closed).norm < peer_gamma * 1.001
                  and independently_feasible(P, peer_gamma * (1 + 1e-4)))
    if peer_right:
        assert ours.gamma == pytest.approx(peer_gamma, rel=2e-4)
    assert ours.closed_loop_norm < ours.gamma


@settings(max_examples=12)
@given(seed=st.integers(0, 10_000), scale=st.floats(0.1, 10.0))
def test_unnormalized_d12_d21_and_d11_are_handled(seed, scale):
    base = standard_problem(seed)
    rng = np.random.default_rng(seed)
    D11 = 0.3 * rng.standard_normal(base.D11.shape)
    P = GeneralizedPlant(A=base.A, B1=base.B1, B2=base.B2 * scale, C1=base.C1,
                         D11=D11, D12=base.D12 * scale + 0.2, C2=base.C2 * scale,
                         D21=base.D21 * scale + 0.1)
    try:
        design = hinf_dgkf(P, tol=1e-4)
    except StabilizabilityError:
        return
    assert hinf_norm(P.closed_loop(design.controller)).norm < design.gamma
    # the optimum cannot beat full-state feedback, nor the feedthrough bound
    assert hinf_state_feedback(P, tol=1e-4).gamma <= design.gamma * (1 + 1e-3)


def test_rank_deficient_d12_and_infeasible_gamma_are_refused():
    P = GeneralizedPlant(A=[[-1.0]], B1=[[1.0, 0.0]], B2=[[1.0]], C1=[[1.0]], D12=[[0.0]],
                         C2=[[1.0]], D21=[[0.0, 1.0]])
    with pytest.raises(PlantAssumptionError, match="D12 of full column rank"):
        hinf_dgkf(P)
    Q = GeneralizedPlant(A=[[-1.0]], B1=[[1.0, 0.0]], B2=[[1.0]], C1=[[1.0], [0.0]],
                         D12=[[0.0], [1.0]], C2=[[1.0]], D21=[[0.0, 1.0]])
    with pytest.raises(InfeasibleGammaError, match=r"X \(2.5.5.2-1\) has no solution ≥ 0"):
        hinf_dgkf(Q, gamma=0.5)
    assert hinf_dgkf(Q, gamma=0.8).closed_loop_norm < 0.8
    with pytest.raises(StabilizabilityError, match=r"\(A, B2\) is not stabilizable"):
        hinf_dgkf(GeneralizedPlant(A=[[1.0]], B1=[[1.0, 0.0]], B2=[[0.0]], C1=[[1.0], [0.0]],
                                   D12=[[0.0], [1.0]], C2=[[1.0]], D21=[[0.0, 1.0]]))


def test_a_rank_refusal_quotes_the_plants_own_singular_values():
    """Issue 28: the refusal quoted D12's singular values in balanced units."""
    from cltr import GeneralizedPlant
    from cltr.errors import PlantAssumptionError

    D21 = np.diag([0.0, 0.707])
    P = GeneralizedPlant(A=-np.diag([1.0, 1e4]), B1=np.eye(2), B2=np.eye(2),
                         C1=np.vstack([np.eye(2), np.zeros((2, 2))]),
                         D12=np.vstack([np.zeros((2, 2)), 0.707 * np.eye(2)]), C2=np.eye(2),
                         D21=D21)
    with pytest.raises(PlantAssumptionError, match=r"D21 is 2×2 and its singular values are "
                                                    r"\[0\.707 0\.   \]"):
        hinf_dgkf(P)
