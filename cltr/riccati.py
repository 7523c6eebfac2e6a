"""Verified algebraic Riccati equation solvers.

scipy's :func:`~scipy.linalg.solve_continuous_are` and
:func:`~scipy.linalg.solve_discrete_are` do the solving; this module checks
what they return, after Newton refinement (one closed-loop Lyapunov solve per
step), which matters for the ill-conditioned high-gain equations of LTR. Every
solution comes back as a :class:`RiccatiSolution` with
its residual, whether it stabilizes, and its sign-definiteness; a solution that
fails any requested check raises :class:`~cltr.errors.RiccatiError`.

A failure of scipy's solver is not taken as a verdict. When it refuses, or its
solution fails verification, the continuous equation is solved again from the
stable deflating subspace of its state-balanced extended Hamiltonian pencil,
with every eigenvalue's first-order error bound (:func:`hamiltonian_spectrum`).
Only a certificate raises :class:`~cltr.errors.RiccatiNoSolutionError`: an
eigenvalue on the imaginary axis beyond its error bound, or a verified solution
negative definite in some direction by more than its error estimate. Any other
failure is a plain :class:`~cltr.errors.RiccatiError` (undecided).
"""

from __future__ import annotations

import warnings
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from typing import Literal

import numpy as np
import scipy.linalg as sla
from numpy.typing import ArrayLike, NDArray

from cltr.errors import (
    DimensionError,
    ParameterError,
    RiccatiAccuracyError,
    RiccatiError,
    RiccatiNoSolutionError,
)
from cltr.realization import balancing_factors
from cltr.validation import Domain, as_matrix, is_numerically_singular, unstable_region

__all__ = ["HamiltonianSpectrum", "RiccatiSolution", "Screening", "certified_stable",
           "definiteness", "hamiltonian_spectrum", "psd_sqrt", "screen_care",
           "solve_care", "solve_dare", "stability_margins"]

Definiteness = Literal["positive definite", "positive semidefinite", "negative semidefinite",
                       "negative definite", "indefinite"]
Requirement = Literal["psd", "pd"] | None

#: Default bound on the relative residual of an accepted solution.
RESIDUAL_RTOL = 1e-8
#: Eigenvalues of X below this fraction of X's natural scale (‖terms‖/‖A_cl‖)
#: count as zero when classifying definiteness.
ZERO_RTOL = 1e-10
#: Safety factor on first-order eigenvalue error bounds (unit round-off times
#: the norm of the matrix times the eigenvalue's condition number).
EIGENVALUE_SAFETY = 100.0
#: A negative eigenvalue of X certifies "not ≥ 0" only beyond this many times
#: its error estimate; between one and this many, the sign is undecided.
DEFINITENESS_SAFETY = 10.0
#: Relative error, in units of the unit round-off, assumed for each term of the
#: equation's data (the rounding of A, B, Q, R, S and of the products F(X) is made of).
DATA_ERROR_UNITS = 10.0


def _eigenvalue_radii(eigenvalues: NDArray[np.complex128], left: NDArray, right: NDArray,
                      M: NDArray, N: NDArray | None = None, formed: float = 0.0
                      ) -> NDArray[np.float64]:
    """First-order error bounds of the eigenvalues of M − λN (N = I when ``None``).

    |δλ| ≤ u·(‖M‖ + |λ|‖N‖)·‖x‖‖y‖/|yᴴNx| for a backward error of u relative to
    the pencil, times :data:`EIGENVALUE_SAFETY`. ``formed`` is the size of the terms
    M was formed from where it is a difference (A − BK): its rounding error is u
    times that size, not times ‖M‖, and the larger of the two is used.
    """
    unit = np.finfo(float).eps
    norm_n = float(np.linalg.norm(N, "fro")) if N is not None else 1.0
    Nx = right if N is None else N @ right
    overlap = np.abs(np.sum(left.conj() * Nx, axis=0))
    size = np.linalg.norm(left, axis=0) * np.linalg.norm(right, axis=0)
    scale = max(float(np.linalg.norm(M, "fro")), formed) + np.abs(eigenvalues) * norm_n
    with np.errstate(divide="ignore"):
        condition = np.where(overlap > 0, size / np.maximum(overlap, np.finfo(float).tiny), np.inf)
    return EIGENVALUE_SAFETY * unit * scale * condition


def certified_stable(A: ArrayLike, domain: Domain = "continuous") -> bool:
    """Whether every eigenvalue of A lies inside the stability region beyond its error bound.

    An eigenvalue at ±j (or on the unit circle) computed as −10⁻¹⁷ ± j does not
    count as stable: its first-order error bound (unit round-off times ‖A‖ times
    its condition number) reaches the axis.

    Examples
    --------
    >>> certified_stable([[0.0, 1.0], [-1.0, 0.0]]), certified_stable([[-1e-6]])
    (False, True)
    """
    return bool(np.all(stability_margins(A, domain) > 0))


def stability_margins(A: ArrayLike, domain: Domain = "continuous") -> NDArray[np.float64]:
    """Distance of each eigenvalue of A inside the stability boundary, minus its error bound.

    Positive entries are eigenvalues certified stable. A is balanced first (a
    diagonal similarity, which changes no eigenvalue), so that the bound uses the
    balanced norm: the high-gain closed loops of the thesis have ‖A‖ ≈ 10¹² but
    balanced norms of 10⁶.

    Examples
    --------
    >>> stability_margins([[-1.0]]).round(6)
    array([1.])
    """
    return _stability(as_matrix("A", A), domain)[1]


def _stability(A: NDArray, domain: Domain, terms: NDArray | None = None
               ) -> tuple[NDArray[np.complex128], NDArray[np.float64]]:
    """The eigenvalues of A and their certified stability margins (one decomposition).

    ``terms`` bounds, entry by entry, the terms A was formed from (abs(A₀) + abs(B)abs(K)
    for a closed loop A₀ − BK): where they cancel, the rounding error of A is u times
    their size, far above u·‖A‖ (a closed loop −1 + 1 computed as −1.1e-16 is not stable).
    """
    if A.size == 0:
        return np.zeros(0, dtype=complex), np.zeros(0)
    balanced, transform = sla.matrix_balance(A)
    eigenvalues, left, right = sla.eig(balanced, left=True, right=True)
    formed = 0.0 if terms is None else float(np.linalg.norm(
        np.linalg.solve(transform, terms @ transform), "fro"))
    radius = _eigenvalue_radii(eigenvalues, left, right, balanced, formed=formed)
    inside = -eigenvalues.real if domain == "continuous" else 1.0 - np.abs(eigenvalues)
    margins = inside - radius
    if np.any(margins <= 0) and np.all(inside > 0):
        # First-order bounds are infinite for a defective eigenvalue (a Jordan block:
        # COMPleib NN11's X closed loop at −0.97): a Lyapunov certificate covers it.
        perturbation = EIGENVALUE_SAFETY * np.finfo(float).eps * max(
            float(np.linalg.norm(balanced, "fro")), formed)
        margins = np.maximum(margins, _lyapunov_margin(balanced, domain, perturbation))
    return eigenvalues, margins


def _lyapunov_margin(A: NDArray, domain: Domain, perturbation: float) -> float:
    """A margin inside the stability boundary that every A + E, ‖E‖₂ ≤ ``perturbation``, keeps.

    From P ≻ 0 with AᵀP + PA = −I + R (continuous) or AᵀPA − P = −I + R (discrete),
    R the computed residual: (A + E)ᵀP + P(A + E) ⪯ −cI with
    c = 1 − ‖R‖₂ − 2‖P‖₂‖E‖₂, so every eigenvalue of A + E has Re λ ≤ −c/(2‖P‖₂);
    in the discrete case c = 1 − ‖R‖₂ − (2‖A‖₂ + ‖E‖₂)‖P‖₂‖E‖₂ and
    |λ| ≤ √(1 − c/‖P‖₂). 0 where no such certificate is found.
    """
    unit = np.finfo(float).eps
    n = A.shape[0]
    try:
        with warnings.catch_warnings(record=True) as caught:
            # scipy warns where it perturbs a near-singular equation: no certificate then.
            warnings.simplefilter("always", RuntimeWarning)
            if domain == "continuous":
                P = sla.solve_continuous_lyapunov(A.T, -np.eye(n))
            else:
                P = sla.solve_discrete_lyapunov(A.T, np.eye(n))
    except (np.linalg.LinAlgError, ValueError):
        return 0.0
    if caught:
        return 0.0
    P = (P + P.T) / 2
    if not np.all(np.isfinite(P)):
        return 0.0
    size = float(np.linalg.norm(P, 2))
    if not np.linalg.eigvalsh(P).min() > 10 * n * unit * size:
        return 0.0
    if domain == "continuous":
        residual = A.T @ P + P @ A + np.eye(n)
        rounding = 4 * n * unit * float(np.linalg.norm(A, 2)) * size
        c = 1.0 - float(np.linalg.norm(residual, 2)) - rounding - 2 * size * perturbation
        return c / (2 * size) if c > 0 else 0.0
    residual = A.T @ P @ A - P + np.eye(n)
    norm_a = float(np.linalg.norm(A, 2))
    rounding = 4 * n * unit * (norm_a**2 + 1) * size
    c = (1.0 - float(np.linalg.norm(residual, 2)) - rounding
         - (2 * norm_a + perturbation) * size * perturbation)
    return 1.0 - float(np.sqrt(1.0 - min(c / size, 1.0))) if c > 0 else 0.0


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
        Estimated error of X: the larger of the last Newton correction (Frobenius
        norm) and the error that rounding the equation's data causes, ‖L⁻¹(I)‖₂
        times a few units of round-off times the terms' scale (L the closed-loop
        Lyapunov or Stein operator).
    stabilizing
        Whether A − BK is Hurwitz (continuous) or Schur (discrete) beyond the
        error bounds of its eigenvalues (:func:`certified_stable`). Only a
        solver called with ``certify_stability=False`` returns a solution for
        which this is ``False`` (its computed eigenvalues are then still stable).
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


def psd_sqrt(M: NDArray) -> NDArray:
    """The symmetric square root of M's positive semidefinite part (negative eigenvalues → 0).

    Examples
    --------
    >>> psd_sqrt(np.array([[4.0, 0.0], [0.0, -1e-18]]))
    array([[2., 0.],
           [0., 0.]])
    """
    values, vectors = np.linalg.eigh((M + M.T) / 2)
    return vectors @ np.diag(np.sqrt(np.clip(values, 0.0, None))) @ vectors.T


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


def _weights(A: ArrayLike, B: ArrayLike, Q: ArrayLike, R: ArrayLike, S: ArrayLike | None,
             require: object = None) -> tuple[NDArray[np.float64], ...]:
    """The equation's matrices checked: shapes, symmetry, at least one state, ``require``."""
    if require not in ("psd", "pd", None):
        raise ParameterError(f"require must be 'psd', 'pd' or None, got {require!r}")
    A = as_matrix("A", A)
    n = A.shape[0]
    if A.shape != (n, n):
        raise DimensionError(f"A must be square, got {A.shape}")
    if n == 0:
        raise DimensionError("the Riccati equation has no states (A is 0 × 0)")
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
    #: abs(A) + abs(B)·abs(K): the size of what the closed loop A − BK was formed from.
    closed_loop_terms: NDArray[np.float64] | None = None

    @property
    def residual_norm(self) -> float:
        """‖F(X)‖_F."""
        return float(np.linalg.norm(self.residual, "fro"))

    @property
    def scale(self) -> float:
        """The sum of the Frobenius norms of the equation's terms at X."""
        return sum(float(np.linalg.norm(t, "fro")) for t in self.terms)

    @property
    def relative_residual(self) -> float:
        """‖F(X)‖_F over the terms' scale (the residual itself if the scale is 0)."""
        scale = self.scale
        return self.residual_norm / scale if scale > 0 else self.residual_norm


Evaluator = Callable[[NDArray[np.float64]], _Evaluation]
Corrector = Callable[[NDArray[np.float64], NDArray[np.float64]], NDArray[np.float64]]


def _continuous_evaluator(A: NDArray, B: NDArray, Q: NDArray, R: NDArray, S: NDArray
                          ) -> Evaluator:
    """F(X) = AᵀX + XA − (XB + S)R⁻¹(BᵀX + Sᵀ) + Q with its gain, closed loop and terms."""
    def evaluate(X: NDArray[np.float64]) -> _Evaluation:
        gain = np.linalg.solve(R, B.T @ X + S.T)
        quadratic = (X @ B + S) @ gain
        residual = A.T @ X + X @ A - quadratic + Q
        return _Evaluation(residual, gain, A - B @ gain, [A.T @ X, X @ A, quadratic, Q],
                           np.abs(A) + np.abs(B) @ np.abs(gain))
    return evaluate


def _zero_floor(current: _Evaluation) -> float:
    """The size below which an eigenvalue of X counts as zero, from the equation's scale.

    ‖terms‖/‖A_cl‖ is the size X must have to balance the equation's terms. X can be
    exactly 0 (an H∞ filter Y when A − B1 D21⁻¹ C2 is stable), when its own
    eigenvalues give no scale; there scipy returned ±1.7e-13 against a Newton
    estimate of 6e-14.
    """
    return ZERO_RTOL * current.scale / max(float(np.linalg.norm(current.closed_loop, "fro")),
                                           np.finfo(float).tiny)


@dataclass(frozen=True)
class Screening:
    """A fast, unverified solution of a continuous ARE, for screening γ levels.

    One real ordered Schur form of the Hamiltonian gives X, its gain and its
    closed-loop eigenvalues (the stable Hamiltonian eigenvalues); only the residual
    is checked. ``stable`` and ``definiteness`` are read off the computed values,
    with no error bounds: a screening steers a search and never proves anything.
    """

    X: NDArray[np.float64]
    gain: NDArray[np.float64]
    closed_loop_eigenvalues: NDArray[np.complex128]
    relative_residual: float
    forward_error: float
    stable: bool
    definiteness: Definiteness
    domain: Domain = "continuous"


def screen_care(A: ArrayLike, B: ArrayLike, Q: ArrayLike, R: ArrayLike,
                S: ArrayLike | None = None, rtol: float = RESIDUAL_RTOL) -> Screening | None:
    """X of AᵀX + XA − (XB + S)R⁻¹(BᵀX + Sᵀ) + Q = 0 from one Hamiltonian Schur form, unverified.

    The Hamiltonian H = [[A − BR⁻¹Sᵀ, −BR⁻¹Bᵀ], [−(Q − SR⁻¹Sᵀ), −(A − BR⁻¹Sᵀ)ᵀ]]
    is reduced to real Schur form with its stable eigenvalues first (Laub's
    method); X = U₂U₁⁻¹ from the stable invariant subspace. Two to ten times
    cheaper than :func:`solve_care` (no extended pencil, no refinement, no error
    bounds), which is what a γ search needs for the levels it only tests; the
    level it returns is then solved and verified in full. ``None`` when the
    Hamiltonian does not split n/n, U₁ is singular, or the residual exceeds
    ``rtol``: the caller then uses :func:`solve_care`.

    Examples
    --------
    >>> screening = screen_care([[-1.0]], [[1.0]], [[3.0]], [[1.0]])   # X = 1
    >>> round(float(screening.X[0, 0]), 12), screening.stable, screening.definiteness
    (1.0, True, 'positive definite')
    """
    A, B, Q, R, S = _weights(A, B, Q, R, S)
    n = A.shape[0]
    try:
        inverse = np.linalg.solve(R, np.hstack([B.T, S.T]))      # [R⁻¹Bᵀ, R⁻¹Sᵀ]
    except np.linalg.LinAlgError:
        return None
    A_bar = A - B @ inverse[:, n:]
    H = np.block([[A_bar, -B @ inverse[:, :n]], [-(Q - S @ inverse[:, n:]), -A_bar.T]])
    if not np.all(np.isfinite(H)):
        return None
    try:
        T, Z, stable_count = sla.schur(H, output="real", sort="lhp", check_finite=False)
    except (np.linalg.LinAlgError, ValueError):
        return None                        # eigenvalues too close to the axis to order
    U1, U2 = Z[:n, :n], Z[n:, :n]
    if stable_count != n or is_numerically_singular(U1):
        return None
    X = np.linalg.solve(U1.T, U2.T).T
    X = (X + X.T) / 2
    current = _continuous_evaluator(A, B, Q, R, S)(X)
    relative = current.relative_residual
    if not relative <= rtol:
        return None
    eigenvalues = sla.eigvals(T[:n, :n], check_finite=False)
    # A forward-error proxy: the relative residual times ‖X‖ (no Lyapunov solve).
    proxy = relative * float(np.linalg.norm(X, "fro"))
    return Screening(X=X, gain=current.gain, closed_loop_eigenvalues=eigenvalues,
                     relative_residual=relative, forward_error=proxy,
                     stable=bool(np.all(eigenvalues.real < 0)),
                     definiteness=definiteness(X, absolute=max(proxy, _zero_floor(current))))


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
                trial.residual_norm >= current.residual_norm):
            error = min(error, step)
            break
        X, current, error = candidate, trial, step
    return X, current, float(error)


def _newton(X: NDArray[np.float64], evaluate: Evaluator, correct: Corrector,
            max_steps: int = 60) -> NDArray[np.float64]:
    """Newton's iteration from a starting guess, without the monotone safeguard of _refine.

    Used only when the direct solvers give no verified answer: from a neighbouring
    solution (the previous γ of a search) or from X = 0 when its closed loop is
    stable. The result is verified afterwards like any other candidate.
    """
    X = (X + X.T) / 2
    for _ in range(max_steps):
        current = evaluate(X)
        if current.residual_norm <= 1e-14 * max(current.scale, 1e-300):
            break
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("error", RuntimeWarning)
                delta = correct(current.closed_loop, current.residual)
        except (np.linalg.LinAlgError, ValueError, RuntimeWarning) as exc:
            raise RiccatiError(f"Newton's iteration broke down ({exc})") from exc
        X = X + (delta + delta.T) / 2
        if not np.all(np.isfinite(X)):
            raise RiccatiError("Newton's iteration diverged")
    return X


def _data_error(current: _Evaluation, correct: Corrector) -> float:
    """The error of X that rounding errors in the equation's data cause, to first order.

    A relative error of u in each term of F(X) (``DATA_ERROR_UNITS`` units of it)
    perturbs F by δF with ‖δF‖₂ ≤ that times the terms' scale, and X by
    L⁻¹(δF), where L is the closed-loop Lyapunov (or Stein) operator. L⁻¹ is a
    positive map, so its norm is ‖L⁻¹(I)‖₂: one more closed-loop solve. This is
    the floor of any honest error estimate: the last Newton correction alone can
    be 10⁻⁴⁸ for an X of 10⁻¹³ that is zero in exact arithmetic and whose data
    cancel (Q − SR⁻¹Sᵀ of a filter with D₂₁ square). ``inf`` where the solve fails.
    """
    n = current.closed_loop.shape[0]
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("error", RuntimeWarning)
            response = correct(current.closed_loop, np.eye(n))
    except (np.linalg.LinAlgError, ValueError, RuntimeWarning):
        return float("inf")
    sensitivity = float(np.linalg.norm(response, 2)) if n else 0.0
    if not np.isfinite(sensitivity):
        return float("inf")
    return float(DATA_ERROR_UNITS * np.finfo(float).eps * current.scale * sensitivity)


def _verify(X: NDArray[np.float64], current: _Evaluation, newton_error: float,
            data_error: float, domain: Domain, require: Requirement, rtol: float,
            certify: bool = True) -> RiccatiSolution:
    """Check a refined solution and package it, raising where a check fails.

    ``newton_error`` is the last Newton correction, ``data_error`` the error the
    rounding of the data causes (:func:`_data_error`); the forward error is the
    larger. A negative eigenvalue certifies "no solution ≥ 0" only when both are
    finite.
    """
    norm, relative = current.residual_norm, current.relative_residual
    known = [e for e in (newton_error, data_error) if np.isfinite(e)]
    forward_error = float(max(known, default=0.0))
    certifiable = len(known) == 2
    eigenvalues, margins = _stability(current.closed_loop, domain, current.closed_loop_terms)
    stabilizing = bool(np.all(margins > 0))
    floor = _zero_floor(current)          # zero threshold for the eigenvalues of X
    kind = definiteness(X, absolute=max(forward_error, floor))
    solution = RiccatiSolution(
        X=X, gain=current.gain, closed_loop_eigenvalues=eigenvalues, residual=norm,
        relative_residual=relative, forward_error=forward_error, stabilizing=stabilizing,
        definiteness=kind, min_eigenvalue=float(np.linalg.eigvalsh(X).min()), domain=domain)
    if not relative <= rtol:
        raise RiccatiAccuracyError(
            f"{domain} ARE residual too large: relative residual {relative:.3e} > {rtol:.1e}")
    if not stabilizing and (certify or unstable_region(eigenvalues, domain).any()):
        worst = eigenvalues[int(np.argmax(eigenvalues.real if domain == "continuous"
                                          else np.abs(eigenvalues)))]
        raise RiccatiError(
            f"{domain} ARE solution is not stabilizing beyond round-off: closed-loop "
            f"eigenvalue {worst:.6g}")
    accepted = {"psd": ("positive definite", "positive semidefinite"),
                "pd": ("positive definite",), None: None}[require]
    if accepted is not None and kind not in accepted:
        error = max(forward_error, floor)
        message = (f"{domain} ARE solution is {kind} (smallest eigenvalue "
                   f"{solution.min_eigenvalue:.3e}, estimated forward error {forward_error:.1e}) "
                   f"but must be {' or '.join(accepted)}")
        # The stabilizing solution is unique: a verified one that is negative in some
        # direction by well beyond its error proves there is no solution ≥ 0.
        if (require == "psd" and certifiable
                and solution.min_eigenvalue < -DEFINITENESS_SAFETY * error):
            raise RiccatiNoSolutionError(message)
        raise RiccatiError(message + " (within round-off of the boundary: undecided)")
    return solution


def _scipy_solution(solver: Callable[..., NDArray[np.float64]], A: NDArray, B: NDArray,
                    Q: NDArray, R: NDArray, S: NDArray, domain: Domain) -> NDArray[np.float64]:
    """Call a scipy ARE solver, turning its failures into :class:`RiccatiError`."""
    try:
        return solver(A, B, Q, R, s=S)
    except (np.linalg.LinAlgError, ValueError) as exc:
        raise RiccatiError(f"{domain} ARE: scipy's solver failed ({exc})") from exc


@dataclass(frozen=True)
class HamiltonianSpectrum:
    """The eigenvalues of a continuous ARE's Hamiltonian pencil, each with its error bound.

    Attributes
    ----------
    eigenvalues
        The 2n finite eigenvalues of the deflated extended pencil.
    radius
        A first-order error bound of each eigenvalue.
    stable
        How many lie left of the imaginary axis beyond their bound.
    unstable
        How many lie right of it beyond their bound.
    on_axis
        Eigenvalues certified to be on the imaginary axis: within their bound of
        it, and with no other eigenvalue near their mirror image −λ̄, so that the
        exact eigenvalue must be its own mirror image.
    """

    eigenvalues: NDArray[np.complex128]
    radius: NDArray[np.float64]
    stable: int
    unstable: int
    on_axis: NDArray[np.complex128]


def _deflated_pencil(A: NDArray, B: NDArray, Q: NDArray, R: NDArray, S: NDArray
                     ) -> tuple[NDArray, NDArray]:
    """The 2n × 2n pencil left of the extended pencil [[A, 0, B], [−Q, −Aᵀ, −S], [Sᵀ, Bᵀ, R]].

    Its eigenvalues are those of the Hamiltonian, but R is never inverted: the m
    input rows are removed by an orthogonal transformation (van Dooren, 1981).
    """
    n, m = B.shape
    M = np.block([[A, np.zeros((n, n)), B], [-Q, -A.T, -S], [S.T, B.T, R]])
    q, _ = np.linalg.qr(M[:, 2 * n:], mode="complete")
    complement = q[:, m:].T
    return complement @ M[:, :2 * n], complement[:, :2 * n]


def hamiltonian_spectrum(A: ArrayLike, B: ArrayLike, Q: ArrayLike, R: ArrayLike,
                         S: ArrayLike | None = None) -> HamiltonianSpectrum:
    """Classify the Hamiltonian eigenvalues of AᵀX + XA − (XB + S)R⁻¹(BᵀX + Sᵀ) + Q = 0.

    A stabilizing solution exists only if no eigenvalue is on the imaginary axis
    and n are stable. Each eigenvalue gets a first-order error bound; one within
    its bound of the axis is *certified* on it when no other eigenvalue is close
    enough to its mirror image −λ̄ to be that mirror (the eigenvalues of a
    Hamiltonian pencil come in pairs λ, −λ̄). The states are balanced first.
    Raises :class:`~cltr.errors.RiccatiError` if the eigenvalues cannot be computed.

    Examples
    --------
    The H∞ equation −2x + 2x² + 1 = 0 (A = −1, B = 1, Q = 1, R = −½) has no real
    solution; its Hamiltonian's eigenvalues are ±j:

    >>> spectrum = hamiltonian_spectrum([[-1.0]], [[1.0]], [[1.0]], [[-0.5]])
    >>> spectrum.stable, spectrum.on_axis.round(12)
    (0, array([0.+1.j, 0.-1.j]))
    """
    M, N, _ = _balanced_pencil(*_weights(A, B, Q, R, S))
    return _spectrum(M, N)


def _balanced_pencil(A: NDArray, B: NDArray, Q: NDArray, R: NDArray, S: NDArray
                     ) -> tuple[NDArray, NDArray, NDArray]:
    """The deflated pencil of the state-balanced equation, and the balancing factors t."""
    A, B, Q, S, t = _balanced_equation(A, B, Q, S)
    return (*_deflated_pencil(A, B, Q, R, S), t)


def _pencil_eigenvectors(M: NDArray, N: NDArray, domain: Domain
                         ) -> tuple[NDArray, NDArray, NDArray]:
    """Eigenvalues and left and right eigenvectors of M − λN, or :class:`RiccatiError`.

    LAPACK's QZ iteration can fail to converge; that is no verdict on the equation.
    """
    try:
        return sla.eig(M, N, left=True, right=True)
    except np.linalg.LinAlgError as exc:
        raise RiccatiError(f"{domain} ARE: the pencil's eigenvalues could not be computed "
                           f"({exc}); undecided") from exc


def _ordered_qz(M: NDArray, N: NDArray, sort: Callable[[NDArray, NDArray], NDArray],
                domain: Domain) -> NDArray:
    """The right deflating vectors Z of M − λN's QZ form ordered by ``sort``, or RiccatiError."""
    try:
        return sla.ordqz(M, N, sort=sort, output="complex")[-1]
    except np.linalg.LinAlgError as exc:
        raise RiccatiError(f"{domain} ARE: the ordered QZ form failed ({exc}); undecided"
                           ) from exc


def _spectrum(M: NDArray, N: NDArray) -> HamiltonianSpectrum:
    """The classified spectrum of a deflated Hamiltonian pencil M − λN.

    Raises :class:`RiccatiError` (undecided) if LAPACK's QZ iteration does not
    converge (seen on COMPleib NN10's H∞ state feedback equation).
    """
    eigenvalues, left, right = _pencil_eigenvectors(M, N, "continuous")
    finite = np.isfinite(eigenvalues)
    eigenvalues, left, right = eigenvalues[finite], left[:, finite], right[:, finite]
    radius = _eigenvalue_radii(eigenvalues, left, right, M, N)
    near = np.abs(eigenvalues.real) <= radius
    certified = []
    for i in np.flatnonzero(near):
        mirror_distance = 2.0 * abs(eigenvalues[i].real) + 2.0 * radius[i] + radius
        others = np.abs(eigenvalues - eigenvalues[i]) <= mirror_distance
        others[i] = False
        if not others.any():
            certified.append(eigenvalues[i])
    return HamiltonianSpectrum(
        eigenvalues=eigenvalues, radius=radius,
        stable=int(np.sum(eigenvalues.real < -radius)),
        unstable=int(np.sum(eigenvalues.real > radius)),
        on_axis=np.array(certified, dtype=complex))


def _balanced_equation(A: NDArray, B: NDArray, Q: NDArray, S: NDArray
                       ) -> tuple[NDArray, NDArray, NDArray, NDArray, NDArray]:
    """The equation in balanced states x = T x̃ (T = diag(t), powers of two), and t.

    Ã = T⁻¹AT, B̃ = T⁻¹B, Q̃ = TQT, S̃ = TS; its solution is X̃ = TXT.
    """
    t = balancing_factors(A, np.hstack([B, S]), np.sqrt(np.abs(Q)))
    return (A * t[None, :] / t[:, None], B / t[:, None], Q * t[:, None] * t[None, :],
            S * t[:, None], t)


def _subspace_solution(A: NDArray, B: NDArray, Q: NDArray, R: NDArray, S: NDArray
                       ) -> NDArray[np.float64]:
    """X from the stable deflating subspace of the balanced pencil, or a certified refusal."""
    n = A.shape[0]
    M, N, t = _balanced_pencil(A, B, Q, R, S)
    spectrum = _spectrum(M, N)
    if spectrum.on_axis.size:
        raise RiccatiNoSolutionError(
            "continuous ARE has no stabilizing solution: its Hamiltonian has eigenvalues on "
            f"the imaginary axis ({', '.join(f'{z:.6g}' for z in spectrum.on_axis[:4])}; each "
            "isolated from every other eigenvalue by more than its error bound)")
    if not spectrum.stable == spectrum.unstable == n:
        raise RiccatiError(
            f"continuous ARE: {2 * n - spectrum.stable - spectrum.unstable} Hamiltonian "
            "eigenvalues lie within round-off of the imaginary axis and cannot be placed "
            "(undecided)")
    Z = _ordered_qz(M, N, lambda alpha, beta: (np.abs(beta) > 0) & (
        (alpha / np.where(beta == 0, 1.0, beta)).real < 0), "continuous")
    U00, U10 = Z[:n, :n], Z[n:, :n]
    if np.linalg.cond(U00) > 1.0 / np.finfo(float).eps:
        raise RiccatiError("continuous ARE: no stabilizing solution could be formed, the stable "
                           "subspace is not a graph (U₀₀ singular); undecided")
    X_balanced = np.real(np.linalg.solve(U00.T, U10.T).T)
    X = X_balanced / (t[:, None] * t[None, :])
    return (X + X.T) / 2


def solve_care(A: ArrayLike, B: ArrayLike, Q: ArrayLike, R: ArrayLike, S: ArrayLike | None = None,
               *, require: Requirement = "psd", rtol: float = RESIDUAL_RTOL,
               initial: ArrayLike | None = None, certify_stability: bool = True
               ) -> RiccatiSolution:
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
    initial
        A starting guess for Newton's iteration (e.g. the solution at a
        neighbouring γ), used only if the direct solvers give no verified answer.
    certify_stability
        ``True`` (default) refuses a solution whose closed loop A − BK is stable
        only by its computed eigenvalues, not beyond their error bounds. ``False``
        returns it with ``stabilizing=False``, for a caller that verifies what it
        builds from X directly (the H∞ state feedback checks A − B₂K_c and
        ‖T_cs‖∞ itself).

    Raises
    ------
    RiccatiNoSolutionError
        If there provably is no solution of the required kind: a Hamiltonian
        eigenvalue certified on the imaginary axis, or a verified stabilizing
        solution that is negative in some direction by well beyond its error.
    RiccatiError
        If no solution could be verified (residual above ``rtol``, stability or
        definiteness within round-off of the boundary) and nothing was proved:
        undecided.

    Examples
    --------
    >>> A, B = [[0.0, 1.0], [0.0, 0.0]], [[0.0], [1.0]]
    >>> sol = solve_care(A, B, [[1.0, 0.0], [0.0, 0.0]], [[1.0]])
    >>> sol.gain.round(6)
    array([[1.      , 1.414214]])
    >>> sol.stabilizing, sol.definiteness
    (True, 'positive definite')
    """
    A, B, Q, R, S = _weights(A, B, Q, R, S, require)
    if np.linalg.matrix_rank(R) < R.shape[0]:
        raise ParameterError("R of the continuous ARE must be nonsingular (it is inverted in "
                             "R⁻¹(BᵀX + Sᵀ)); a singular control weight has no such equation")
    evaluate = _continuous_evaluator(A, B, Q, R, S)

    def correct(closed_loop: NDArray[np.float64], residual: NDArray[np.float64]
                ) -> NDArray[np.float64]:
        return sla.solve_continuous_lyapunov(closed_loop.T, -residual)

    def verified(X: NDArray[np.float64]) -> RiccatiSolution:
        X, current, error = _refine(X, evaluate, correct)
        solution = _verify(X, current, error, _data_error(current, correct), "continuous",
                           require, rtol, certify_stability)
        # Newton's iteration (in the refinement too) converges, linearly, even to a
        # solution whose closed loop is on the axis: the double root of (X − 1)² = 0 is
        # approached as X = 1 − 7e-9, "stable" by −7e-9. A closed loop within √u of the
        # axis (relative to the terms it is formed from) is stabilizing only if the
        # Hamiltonian's eigenvalues are certified off the axis.
        if solution.stabilizing and solution.closed_loop_eigenvalues.size:
            nearest = float(np.min(np.abs(solution.closed_loop_eigenvalues.real)))
            scale = float(np.linalg.norm(current.closed_loop_terms, "fro"))
            if nearest <= np.sqrt(np.finfo(float).eps) * scale:
                spectrum = _spectrum(*_balanced_pencil(A, B, Q, R, S)[:2])
                if not spectrum.stable == spectrum.unstable == A.shape[0]:
                    raise RiccatiError(
                        f"continuous ARE: closed-loop eigenvalue {nearest:.3g} from the axis, and "
                        f"{2 * A.shape[0] - spectrum.stable - spectrum.unstable} Hamiltonian "
                        "eigenvalues within round-off of it: stabilization is not certified "
                        "(undecided)")
        return solution

    return _first_verified(_candidates("continuous", (A, B, Q, R, S), initial, evaluate,
                                       correct), verified)


def _candidates(domain: Domain, equation: tuple[NDArray, ...], initial: ArrayLike | None,
                evaluate: Evaluator, correct: Corrector
                ) -> Iterator[Callable[[], NDArray[np.float64]]]:
    """The solutions to try, in order, for a CARE or DARE ``equation`` = (A, B, Q, R, S).

    scipy's refusal (or an unverifiable answer) is not a verdict: the equation is solved
    again from the stable deflating subspace of its balanced pencil (Hamiltonian or
    symplectic), then by Newton's iteration from the caller's guess and from X = 0 where
    A − BR⁻¹Sᵀ is stable.
    """
    A, B, Q, R, S = equation
    solver, subspace = ((sla.solve_continuous_are, _subspace_solution) if domain == "continuous"
                        else (sla.solve_discrete_are, _discrete_subspace_solution))
    yield lambda: _scipy_solution(solver, A, B, Q, R, S, domain)
    yield lambda: subspace(A, B, Q, R, S)
    if initial is not None:
        guess = as_matrix("initial", initial, A.shape)
        yield lambda: _newton(guess, evaluate, correct)
    if certified_stable(A - B @ np.linalg.solve(R, S.T), domain):
        yield lambda: _newton(np.zeros_like(A), evaluate, correct)


def _first_verified(candidates: Iterator[Callable[[], NDArray[np.float64]]],
                    verified: Callable[[NDArray[np.float64]], RiccatiSolution]
                    ) -> RiccatiSolution:
    """The first candidate solution that verifies; a certificate stops the search at once.

    Every failure of a candidate is kept, and if none verifies the equation is
    undecided (:class:`RiccatiAccuracyError` when the first two failed on accuracy).
    """
    failures: list[RiccatiError] = []
    for candidate in candidates:
        try:
            return verified(candidate())
        except RiccatiNoSolutionError:
            raise
        except RiccatiError as exc:
            failures.append(exc)
    kind = RiccatiAccuracyError if all(isinstance(f, RiccatiAccuracyError) for f in failures[:2]
                                       ) else RiccatiError
    raise kind("; ".join(str(f) for f in failures) + " (undecided)") from failures[-1]


def solve_dare(A: ArrayLike, B: ArrayLike, Q: ArrayLike, R: ArrayLike, S: ArrayLike | None = None,
               *, require: Requirement = "psd", rtol: float = RESIDUAL_RTOL,
               initial: ArrayLike | None = None) -> RiccatiSolution:
    """Solve and verify AᵀXA − X − (AᵀXB + S)(R + BᵀXB)⁻¹(BᵀXA + Sᵀ) + Q = 0.

    The discrete LQR equation of section 3.4 of the thesis.

    Parameters
    ----------
    A, B, Q, R, S
        The equation's matrices; Q and R symmetric.
    require, rtol, initial
        As for :func:`solve_care`. As there, a refusal of scipy's solver is not a
        verdict: the equation is solved again from the stable deflating subspace of
        the balanced symplectic pencil, then by Newton's iteration (Hewer's) from
        ``initial`` and from X = 0 where A − BR⁻¹Sᵀ is stable.

    Raises
    ------
    RiccatiNoSolutionError, RiccatiError
        As for :func:`solve_care`.

    Examples
    --------
    >>> A, B = [[1.0, 1.0], [0.0, 1.0]], [[0.5], [1.0]]
    >>> sol = solve_dare(A, B, [[1.0, 0.0], [0.0, 0.0]], [[1.0]])
    >>> bool(sol.stabilizing), bool(sol.relative_residual < 1e-12)
    (True, True)
    """
    A, B, Q, R, S = _weights(A, B, Q, R, S, require)

    def evaluate(X: NDArray[np.float64]) -> _Evaluation:
        gain = np.linalg.solve(R + B.T @ X @ B, B.T @ X @ A + S.T)
        quadratic = (A.T @ X @ B + S) @ gain
        residual = A.T @ X @ A - X - quadratic + Q
        return _Evaluation(residual, gain, A - B @ gain, [A.T @ X @ A, X, quadratic, Q],
                           np.abs(A) + np.abs(B) @ np.abs(gain))

    def correct(closed_loop: NDArray[np.float64], residual: NDArray[np.float64]
                ) -> NDArray[np.float64]:
        return sla.solve_discrete_lyapunov(closed_loop.T, residual)

    def verified(X: NDArray[np.float64]) -> RiccatiSolution:
        X, current, error = _refine(X, evaluate, correct)
        return _verify(X, current, error, _data_error(current, correct), "discrete", require,
                       rtol)

    return _first_verified(_candidates("discrete", (A, B, Q, R, S), initial, evaluate, correct),
                           verified)


def _discrete_subspace_solution(A: NDArray, B: NDArray, Q: NDArray, R: NDArray, S: NDArray
                                ) -> NDArray[np.float64]:
    """X from the stable deflating subspace of the balanced symplectic pencil of the DARE.

    The extended pencil [[A, 0, B], [−Q, I, −S], [Sᵀ, 0, R]] − λ[[I, 0, 0], [0, Aᵀ, 0],
    [0, −Bᵀ, 0]] with its m input rows removed by an orthogonal transformation (as
    for the continuous equation, R is never inverted), on the state-balanced
    equation; its n eigenvalues inside the unit circle span the stabilizing
    subspace. Eigenvalues within their error bound of the circle leave it undecided.
    """
    n, m = B.shape
    A, B, Q, S, t = _balanced_equation(A, B, Q, S)
    zeros, identity = np.zeros((n, n)), np.eye(n)
    M = np.block([[A, zeros, B], [-Q, identity, -S], [S.T, np.zeros((m, n)), R]])
    N = np.block([[identity, zeros, np.zeros((n, m))], [zeros, A.T, np.zeros((n, m))],
                  [np.zeros((m, n)), -B.T, np.zeros((m, m))]])
    q, _ = np.linalg.qr(M[:, 2 * n:], mode="complete")
    complement = q[:, m:].T
    M, N = complement @ M[:, :2 * n], complement @ N[:, :2 * n]
    eigenvalues, left, right = _pencil_eigenvectors(M, N, "discrete")
    radius = _eigenvalue_radii(eigenvalues, left, right, M, N)
    inside = np.isfinite(eigenvalues) & (np.abs(eigenvalues) < 1.0 - radius)
    outside = ~np.isfinite(eigenvalues) | (np.abs(eigenvalues) > 1.0 + radius)
    if not inside.sum() == outside.sum() == n:
        raise RiccatiError(
            f"discrete ARE: {2 * n - int(inside.sum()) - int(outside.sum())} eigenvalues of the "
            "symplectic pencil lie within round-off of the unit circle and cannot be placed "
            "(undecided)")
    Z = _ordered_qz(M, N, lambda alpha, beta: np.abs(alpha) < np.abs(beta), "discrete")
    U00, U10 = Z[:n, :n], Z[n:, :n]
    if np.linalg.cond(U00) > 1.0 / np.finfo(float).eps:
        raise RiccatiError("discrete ARE: no stabilizing solution could be formed, the stable "
                           "subspace is not a graph (U₀₀ singular); undecided")
    X = np.real(np.linalg.solve(U00.T, U10.T).T) / (t[:, None] * t[None, :])
    return (X + X.T) / 2
