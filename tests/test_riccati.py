"""Verified Riccati solutions: residuals, stabilization, definiteness, refusals."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from cltr import DimensionError, NonFiniteError, RiccatiError, solve_care, solve_dare
from cltr.riccati import definiteness
from cltr.thesis.plants import two_by_two_example


def random_problem(seed: int, n: int, m: int):
    rng = np.random.default_rng(seed)
    A = rng.standard_normal((n, n))
    B = rng.standard_normal((n, m))
    H = rng.standard_normal((n, n))
    return A, B, H.T @ H, np.eye(m) * rng.uniform(0.1, 10)


@given(seed=st.integers(0, 10_000), n=st.integers(1, 8), m=st.integers(1, 3))
def test_care_solution_is_verified(seed, n, m):
    A, B, Q, R = random_problem(seed, n, m)
    sol = solve_care(A, B, Q, R)
    X = sol.X
    residual = A.T @ X + X @ A - X @ B @ np.linalg.solve(R, B.T @ X) + Q
    assert np.linalg.norm(residual) <= 1e-8 * (np.linalg.norm(Q) + np.linalg.norm(X) ** 2 + 1)
    assert np.all(np.linalg.eigvals(A - B @ sol.gain).real < 0)
    assert sol.stabilizing and sol.definiteness == "positive definite"
    np.testing.assert_allclose(sol.gain, np.linalg.solve(R, B.T @ X), rtol=1e-12, atol=1e-12)


@given(seed=st.integers(0, 10_000), n=st.integers(1, 8), m=st.integers(1, 3))
def test_dare_solution_is_verified(seed, n, m):
    A, B, Q, R = random_problem(seed, n, m)
    sol = solve_dare(A, B, Q, R)
    X = sol.X
    K = np.linalg.solve(R + B.T @ X @ B, B.T @ X @ A)
    residual = A.T @ X @ A - X - A.T @ X @ B @ K + Q
    assert np.linalg.norm(residual) <= 1e-8 * (np.linalg.norm(A.T @ X @ A) + np.linalg.norm(Q))
    assert np.all(np.abs(np.linalg.eigvals(A - B @ K)) < 1)
    assert sol.stabilizing


def test_high_gain_filter_equation_is_refined_to_a_psd_solution():
    # The LTR filter equation at q = 1e10: scipy alone returns X with a
    # smallest eigenvalue of about -2.8e6; Newton refinement must fix it.
    G = two_by_two_example()
    q = 1e10
    sol = solve_care(G.A.T, G.C.T, q**2 * G.B @ G.B.T, np.eye(2))
    assert sol.definiteness in ("positive definite", "positive semidefinite")
    assert sol.min_eigenvalue > -10 * sol.forward_error
    # An error estimate is never below round-off times the solution's size (issue 25).
    assert sol.forward_error >= np.finfo(float).eps * np.linalg.norm(sol.X)
    # Doyle–Stein asymptotics, independent of the solver: K_f K_fᵀ / q² → BBᵀ
    Kf = sol.gain.T
    assert np.linalg.norm(Kf @ Kf.T / q**2 - G.B @ G.B.T) < 1e-6 * np.linalg.norm(G.B @ G.B.T)


def test_unstabilizable_problem_raises():
    A = np.array([[1.0, 0.0], [0.0, -1.0]])
    B = np.array([[0.0], [1.0]])
    with pytest.raises(RiccatiError, match="stabiliz"):
        solve_care(A, B, np.eye(2), np.eye(1))
    with pytest.raises(RiccatiError):
        solve_dare(2 * A, B, np.eye(2), np.eye(1))


def test_definiteness_requirement_is_enforced():
    # With S ≠ 0 and Q − S R⁻¹ Sᵀ indefinite, the stabilizing X can be indefinite.
    A = np.array([[-1.0, 0.0], [0.0, -2.0]])
    B = np.eye(2)
    Q = np.diag([1.0, -3.0])
    sol = solve_care(A, B, Q, np.eye(2), require=None)
    assert sol.definiteness == "indefinite"
    with pytest.raises(RiccatiError, match="indefinite"):
        solve_care(A, B, Q, np.eye(2))


@pytest.mark.parametrize("bad, error, message", [
    (dict(Q=np.eye(3)), DimensionError, "Q must have shape"),
    (dict(R=np.array([[1.0, 2.0], [0.0, 1.0]])), DimensionError, "R must be symmetric"),
    (dict(A=np.array([[np.nan, 0.0], [0.0, 1.0]])), NonFiniteError, "A has NaN"),
])
def test_bad_arguments_are_named(bad, error, message):
    args = dict(A=np.eye(2), B=np.eye(2), Q=np.eye(2), R=np.eye(2))
    args.update(bad)
    with pytest.raises(error, match=message):
        solve_care(args["A"], args["B"], args["Q"], args["R"])


def test_definiteness_classes():
    assert definiteness(np.diag([1.0, 2.0])) == "positive definite"
    assert definiteness(np.diag([0.0, 2.0])) == "positive semidefinite"
    assert definiteness(np.diag([-1.0, 2.0])) == "indefinite"
    assert definiteness(-np.eye(2)) == "negative definite"
    assert definiteness(np.diag([-1.0, 1e-3]), absolute=1e-2) == "negative semidefinite"


def test_closed_loop_formed_by_cancellation_is_not_called_stabilizing():
    # −2X + X² + 1 = (X − 1)² = 0 (A = −1, B = 1, Q = 1, R = −1): the only solution X = 1
    # leaves the closed loop A − BR⁻¹BᵀX = 0, computed as −1.1e-16 from −1 + 1. It was
    # returned stabilizing=True; the rounding error of −1 + 1 is u·2, not u·1e-16.
    with pytest.raises(RiccatiError, match="not stabilizing beyond round-off"):
        solve_care([[-1.0]], [[1.0]], [[1.0]], [[-1.0]], require=None)


def test_newton_is_not_taken_to_a_double_root():
    # Newton's iteration from X = 0 reaches X = 1 − 7e-9 on the same equation, whose closed
    # loop −7e-9 looks stable; the Hamiltonian's eigenvalues (0, 0) are within round-off of
    # the axis, so no stabilizing solution can be certified and Newton is not tried.
    from unittest import mock

    import scipy.linalg as sla

    with mock.patch.object(sla, "solve_continuous_are", return_value=np.array([[1.0 - 7.45e-9]])):
        with pytest.raises(RiccatiError, match="undecided"):
            solve_care([[-1.0]], [[1.0]], [[1.0]], [[-1.0]], require=None)
