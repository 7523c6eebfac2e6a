"""Verified algebraic Riccati equation solvers.

scipy's :func:`~scipy.linalg.solve_continuous_are` and
:func:`~scipy.linalg.solve_discrete_are` do the solving; this module checks
what they return, after Newton refinement (one closed-loop Lyapunov solve per
step), which matters for the ill-conditioned high-gain equations of LTR. Every
solution comes back as a :class:`RiccatiSolution` with
its residual, whether it stabilizes, and its sign-definiteness; a solution that
fails any requested check raises :class:`~cltr.errors.RiccatiError`.
"""

from __future__ import annotations

import warnings
from collections.abc import Callable
from dataclasses import dataclass
from typing import Literal

import numpy as np
import scipy.linalg as sla
from numpy.typing import ArrayLike, NDArray

from cltr.errors import DimensionError, RiccatiAccuracyError, RiccatiError
from cltr.validation import Domain, as_matrix, unstable_region

__all__ = ["RiccatiSolution", "definiteness", "solve_care", "solve_dare"]

Definiteness = Literal["positive definite", "positive semidefinite", "negative semidefinite",
                       "negative definite", "indefinite"]
Requirement = Literal["psd", "pd"] | None

#: Default bound on the relative residual of an accepted solution.
RESIDUAL_RTOL = 1e-8
#: Eigenvalues of X below this fraction of X's natural scale (‖terms‖/‖A_cl‖)
#: count as zero when classifying definiteness.
ZERO_RTOL = 1e-10


@dataclass(frozen=True)
class RiccatiSolution:
    """A verified solution X of an algebraic Riccati equation.

    Attributes
    ----------
    X
        The symmetric solution.
    gain
        The gain the solution defines: K = R⁻¹(BᵀX + Sᵀ) (continuous) or
        K = (R + BᵀXB)⁻¹(BᵀXA + Sᵀ) (discrete), so that A − BK is the closed loop.
    closed_loop_eigenvalues
        Eigenvalues of A − BK.
    residual
        Frobenius norm of the equation's left-hand side at X.
    relative_residual
        ``residual`` divided by the sum of the Frobenius norms of the equation's terms.
    forward_error
        Estimated error of X: the Frobenius norm of the last Newton correction.
    stabilizing
        Whether A − BK is Hurwitz (continuous) or Schur (discrete).
    definiteness
        The sign-definiteness of X, e.g. ``"positive semidefinite"``.
    min_eigenvalue
        The smallest eigenvalue of X.
    domain
        ``"continuous"`` or ``"discrete"``.
    """

    X: NDArray[np.float64]
    gain: NDArray[np.float64]
    closed_loop_eigenvalues: NDArray[np.complex128]
    residual: float
    relative_residual: float
    forward_error: float
    stabilizing: bool
    definiteness: Definiteness
    min_eigenvalue: float
    domain: Domain


def definiteness(X: ArrayLike, rtol: float = 1e-10, absolute: float = 0.0) -> Definiteness:
    """Classify a symmetric matrix by the signs of its eigenvalues.

    An eigenvalue whose magnitude is below ``rtol`` times the largest magnitude
    (times the size), or below ``absolute`` (e.g. the estimated forward error
    of a computed X), counts as zero.

    Examples
    --------
    >>> definiteness([[1.0, 0.0], [0.0, 0.0]])
    'positive semidefinite'
    """
    X = as_matrix("X", X)
    eigenvalues = np.linalg.eigvalsh((X + X.T) / 2)
    zero = max(rtol * X.shape[0] * max(float(np.max(np.abs(eigenvalues))), np.finfo(float).tiny),
               absolute)
    positive, negative = eigenvalues > zero, eigenvalues < -zero
    if positive.all():
        return "positive definite"
    if negative.all():
        return "negative definite"
    if not negative.any():
        return "positive semidefinite"
    if not positive.any():
        return "negative semidefinite"
    return "indefinite"


def _weights(A: ArrayLike, B: ArrayLike, Q: ArrayLike, R: ArrayLike, S: ArrayLike | None
             ) -> tuple[NDArray[np.float64], ...]:
    A = as_matrix("A", A)
    n = A.shape[0]
    if A.shape != (n, n):
        raise DimensionError(f"A must be square, got {A.shape}")
    B = as_matrix("B", B, (n, None))
    m = B.shape[1]
    Q = as_matrix("Q", Q, (n, n))
    R = as_matrix("R", R, (m, m))
    S = np.zeros((n, m)) if S is None else as_matrix("S", S, (n, m))
    for name, M in (("Q", Q), ("R", R)):
        if not np.allclose(M, M.T, rtol=1e-12, atol=1e-14 * max(1.0, np.abs(M).max())):
            raise DimensionError(f"{name} must be symmetric")
    return A, B, Q, R, S


@dataclass(frozen=True)
class _Evaluation:
    """The equation evaluated at a candidate X: residual F(X), gain, closed loop, terms."""

    residual: NDArray[np.float64]
    gain: NDArray[np.float64]
    closed_loop: NDArray[np.float64]
    terms: list[NDArray[np.float64]]


Evaluator = Callable[[NDArray[np.float64]], _Evaluation]
Corrector = Callable[[NDArray[np.float64], NDArray[np.float64]], NDArray[np.float64]]


def _refine(X: NDArray[np.float64], evaluate: Evaluator, correct: Corrector,
            max_steps: int = 4) -> tuple[NDArray[np.float64], _Evaluation, float]:
    """Newton refinement of a Riccati solution.

    Each step solves the closed-loop Lyapunov (or Stein) equation for the
    correction Δ that cancels the residual to first order. The norm of the
    last correction estimates the forward error of X; the refinement stops
    when the residual no longer decreases. For the high-gain filters of LTR
    (q up to 10¹⁰) the first step typically removes most of the error of the
    direct solver.
    """
    X = (X + X.T) / 2
    current = evaluate(X)
    error = np.inf
    for _ in range(max_steps):
        try:
            with warnings.catch_warnings():
                # scipy warns (and perturbs) when the closed loop has eigenvalue pairs
                # summing to ~0: the correction is then unreliable, so stop refining.
                warnings.simplefilter("error", RuntimeWarning)
                delta = correct(current.closed_loop, current.residual)
        except (np.linalg.LinAlgError, ValueError, RuntimeWarning):
            break
        delta = (delta + delta.T) / 2
        candidate = X + delta
        trial = evaluate(candidate)
        step = float(np.linalg.norm(delta, "fro"))
        if not np.all(np.isfinite(candidate)) or (
                np.linalg.norm(trial.residual) >= np.linalg.norm(current.residual)):
            error = min(error, step)
            break
        X, current, error = candidate, trial, step
    return X, current, float(error)


def _verify(X: NDArray[np.float64], current: _Evaluation, forward_error: float, domain: Domain,
            require: Requirement, rtol: float) -> RiccatiSolution:
    """Check a refined solution and package it, raising where a check fails."""
    norm = float(np.linalg.norm(current.residual, "fro"))
    scale = sum(float(np.linalg.norm(t, "fro")) for t in current.terms)
    relative = norm / scale if scale > 0 else norm
    eigenvalues = np.linalg.eigvals(current.closed_loop)
    stabilizing = not bool(unstable_region(eigenvalues, domain).any())
    if not np.isfinite(forward_error):
        forward_error = 0.0
    # Zero threshold for eigenvalues, relative to the natural scale of X, the size it
    # must have to balance the equation's terms (‖terms‖/‖A_cl‖). X can be exactly 0
    # (an H∞ filter Y when A − B1 D21⁻¹ C2 is stable), when its own eigenvalues give
    # no scale; there scipy returned ±1.7e-13 against a Newton estimate of 6e-14.
    floor = ZERO_RTOL * scale / max(float(np.linalg.norm(current.closed_loop, "fro")),
                                    np.finfo(float).tiny)
    kind = definiteness(X, absolute=max(forward_error, floor))
    solution = RiccatiSolution(
        X=X, gain=current.gain, closed_loop_eigenvalues=eigenvalues, residual=norm,
        relative_residual=relative, forward_error=forward_error, stabilizing=stabilizing,
        definiteness=kind, min_eigenvalue=float(np.linalg.eigvalsh(X).min()), domain=domain)
    if not relative <= rtol:
        raise RiccatiAccuracyError(
            f"{domain} ARE residual too large: relative residual {relative:.3e} > {rtol:.1e}")
    if not stabilizing:
        worst = eigenvalues[unstable_region(eigenvalues, domain)][0]
        raise RiccatiError(
            f"{domain} ARE solution is not stabilizing: closed-loop eigenvalue {worst:.6g}")
    accepted = {"psd": ("positive definite", "positive semidefinite"),
                "pd": ("positive definite",), None: None}[require]
    if accepted is not None and kind not in accepted:
        raise RiccatiError(
            f"{domain} ARE solution is {kind} (smallest eigenvalue "
            f"{solution.min_eigenvalue:.3e}, estimated forward error {forward_error:.1e}) "
            f"but must be {' or '.join(accepted)}")
    return solution


def _scipy_solution(solver: Callable[..., NDArray[np.float64]], A: NDArray, B: NDArray,
                    Q: NDArray, R: NDArray, S: NDArray, domain: Domain) -> NDArray[np.float64]:
    """Call a scipy ARE solver, turning its failures into :class:`RiccatiError`."""
    try:
        return solver(A, B, Q, R, s=S)
    except (np.linalg.LinAlgError, ValueError) as exc:
        raise RiccatiError(f"{domain} ARE has no stabilizing solution: {exc}") from exc


def solve_care(A: ArrayLike, B: ArrayLike, Q: ArrayLike, R: ArrayLike, S: ArrayLike | None = None,
               *, require: Requirement = "psd", rtol: float = RESIDUAL_RTOL) -> RiccatiSolution:
    """Solve and verify AᵀX + XA − (XB + S)R⁻¹(BᵀX + Sᵀ) + Q = 0.

    This is eq. (2.4-4) of the thesis (with S = 0, Q = HᵀH, R = ρI) and, with
    an indefinite R, the H∞ form of section 2.6.2.

    Parameters
    ----------
    A, B, Q, R, S
        The equation's matrices; R must be nonsingular, Q and R symmetric.
    require
        ``"psd"`` (default) requires X ≥ 0, ``"pd"`` requires X > 0, ``None``
        accepts any sign.
    rtol
        Largest accepted relative residual.

    Raises
    ------
    RiccatiError
        If scipy finds no solution, or the solution is not stabilizing, has a
        relative residual above ``rtol`` or the wrong definiteness.

    Examples
    --------
    >>> A, B = [[0.0, 1.0], [0.0, 0.0]], [[0.0], [1.0]]
    >>> sol = solve_care(A, B, [[1.0, 0.0], [0.0, 0.0]], [[1.0]])
    >>> sol.gain.round(6)
    array([[1.      , 1.414214]])
    >>> sol.stabilizing, sol.definiteness
    (True, 'positive definite')
    """
    A, B, Q, R, S = _weights(A, B, Q, R, S)
    X = _scipy_solution(sla.solve_continuous_are, A, B, Q, R, S, "continuous")

    def evaluate(X: NDArray[np.float64]) -> _Evaluation:
        gain = np.linalg.solve(R, B.T @ X + S.T)
        quadratic = (X @ B + S) @ gain
        residual = A.T @ X + X @ A - quadratic + Q
        return _Evaluation(residual, gain, A - B @ gain, [A.T @ X, X @ A, quadratic, Q])

    def correct(closed_loop: NDArray[np.float64], residual: NDArray[np.float64]
                ) -> NDArray[np.float64]:
        return sla.solve_continuous_lyapunov(closed_loop.T, -residual)

    X, current, error = _refine(X, evaluate, correct)
    return _verify(X, current, error, "continuous", require, rtol)


def solve_dare(A: ArrayLike, B: ArrayLike, Q: ArrayLike, R: ArrayLike, S: ArrayLike | None = None,
               *, require: Requirement = "psd", rtol: float = RESIDUAL_RTOL) -> RiccatiSolution:
    """Solve and verify AᵀXA − X − (AᵀXB + S)(R + BᵀXB)⁻¹(BᵀXA + Sᵀ) + Q = 0.

    The discrete LQR equation of section 3.4 of the thesis.

    Parameters
    ----------
    A, B, Q, R, S
        The equation's matrices; Q and R symmetric.
    require, rtol
        As for :func:`solve_care`.

    Examples
    --------
    >>> A, B = [[1.0, 1.0], [0.0, 1.0]], [[0.5], [1.0]]
    >>> sol = solve_dare(A, B, [[1.0, 0.0], [0.0, 0.0]], [[1.0]])
    >>> bool(sol.stabilizing), bool(sol.relative_residual < 1e-12)
    (True, True)
    """
    A, B, Q, R, S = _weights(A, B, Q, R, S)
    X = _scipy_solution(sla.solve_discrete_are, A, B, Q, R, S, "discrete")

    def evaluate(X: NDArray[np.float64]) -> _Evaluation:
        gain = np.linalg.solve(R + B.T @ X @ B, B.T @ X @ A + S.T)
        quadratic = (A.T @ X @ B + S) @ gain
        residual = A.T @ X @ A - X - quadratic + Q
        return _Evaluation(residual, gain, A - B @ gain, [A.T @ X @ A, X, quadratic, Q])

    def correct(closed_loop: NDArray[np.float64], residual: NDArray[np.float64]
                ) -> NDArray[np.float64]:
        return sla.solve_discrete_lyapunov(closed_loop.T, residual)

    X, current, error = _refine(X, evaluate, correct)
    return _verify(X, current, error, "discrete", require, rtol)
