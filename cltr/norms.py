"""Exact H∞ and L∞ norms by Hamiltonian methods, never a grid maximum.

The two-step iteration of Bruinsma and Steinbuch (a quadratically convergent
refinement of Boyd–Balakrishnan bisection) on the extended Hamiltonian pencil,
and the one-shot test ‖G‖∞ < γ that the γ searches use.
"""

from __future__ import annotations

from typing import NamedTuple

import control as ct
import numpy as np
import scipy.linalg as sla
from numpy.typing import NDArray
from scipy.optimize import minimize_scalar

from cltr.bilinear import z_to_w
from cltr.errors import ConvergenceError, UnstableSystemError
from cltr.lti import is_stable
from cltr.realization import balance_states
from cltr.validation import SystemLike, as_statespace, domain_of, sample_period, unstable_region

__all__ = ["HinfNorm", "hinf_norm", "hinf_norm_below", "linf_norm"]


class HinfNorm(NamedTuple):
    """The H∞ norm ‖G‖∞ = sup_ω σ̄(G(jω)) and a frequency (rad/s) where it is attained."""

    norm: float
    peak_frequency: float


def hinf_norm(sys: SystemLike, tol: float = 1e-10) -> HinfNorm:
    """Exact H∞ norm of a stable system by Hamiltonian bisection.

    The two-step algorithm of Bruinsma and Steinbuch (1990), a quadratically
    convergent refinement of Boyd–Balakrishnan bisection: a level γ above the
    current lower bound is tested by the purely imaginary eigenvalues of the
    Hamiltonian

        H(γ) = [[A − B R⁻¹DᵀC, −γ B R⁻¹Bᵀ], [γ CᵀS⁻¹C, −(A − B R⁻¹DᵀC)ᵀ]],
        R = DᵀD − γ²I, S = DDᵀ − γ²I,

    which are the frequencies where a singular value of G(jω) equals γ; the
    lower bound is then raised to the largest σ̄ at the midpoints between them.
    The eigenvalues are computed from the equivalent extended pencil (QZ), which
    stays accurate for the 10⁸–10¹⁰ gains of the thesis, after an exact
    power-of-two balancing of the states (:func:`cltr.realization.balance_states`).
    A discrete system is mapped to continuous time by the bilinear
    transformation z = (1 + w)/(1 − w) (:func:`cltr.bilinear.z_to_w` with
    α = 1), which preserves the norm.

    Parameters
    ----------
    sys
        A stable continuous or discrete system.
    tol
        Relative accuracy: the returned norm is a value of σ̄ attained at the
        returned frequency, and the true norm is at most (1 + 2·tol) times it.

    Returns
    -------
    HinfNorm
        ``(norm, peak_frequency)``; the peak frequency is in rad/s (for a
        discrete system, ω with z = e^{jωT}); ``inf`` if the supremum is
        approached as ω → ∞.

    Raises
    ------
    UnstableSystemError
        If the system has a pole on or outside the stability boundary.

    Examples
    --------
    A lightly damped mode (ζ = 10⁻⁴) whose peak a grid misses:

    >>> import control as ct
    >>> G = ct.tf([1.0], [1.0, 2e-4, 1.0])
    >>> norm, peak = hinf_norm(G)
    >>> round(norm, 2), round(peak, 6)
    (5000.0, 1.0)
    """
    G = as_statespace(sys, name="sys")
    domain = domain_of(G)
    if unstable_region(G.poles(), domain).any():
        raise UnstableSystemError(
            "the H∞ norm is defined for stable systems only; this system has poles "
            f"{_format_roots(G.poles()[unstable_region(G.poles(), domain)])} outside the "
            "stability region")
    return linf_norm(G, tol)


def linf_norm(sys: SystemLike, tol: float = 1e-10) -> HinfNorm:
    """L∞ norm sup_ω σ̄(G(jω)) (or on the unit circle) of a system without boundary poles.

    The same Hamiltonian iteration as :func:`hinf_norm`, which it serves; it
    equals the H∞ norm for stable systems, and for a difference such as
    L − KG whose unstable poles cancel it measures the (stable) difference
    without a minimal realization.

    Raises
    ------
    UnstableSystemError
        If a pole lies on the imaginary axis (continuous) or the unit circle.

    Examples
    --------
    >>> round(linf_norm(([[1.0]], [[1.0]], [[1.0]], [[0.0]])).norm, 9)    # 1/(s − 1)
    1.0
    """
    G = as_statespace(sys, name="sys")
    domain = domain_of(G)
    poles = G.poles()
    boundary = np.abs(poles.real) if domain == "continuous" else np.abs(np.abs(poles) - 1.0)
    if np.any(boundary <= 1e-12 * np.maximum(1.0, np.abs(poles))):
        raise UnstableSystemError(
            "the norm over the boundary is infinite: poles "
            f"{_format_roots(poles[boundary <= 1e-12 * np.maximum(1.0, np.abs(poles))])} "
            "lie on it")
    if domain == "discrete":                 # w = (z − 1)/(z + 1): α = 1
        # Balanced first: the map inverts I + A, whose conditioning a state scaling of
        # 10^±6 alone would push past the test for a pole at z = −1.
        W = z_to_w(ct.ss(*balance_states(G.A, G.B, G.C), G.D, G.dt), alpha=1.0)
        norm, peak = _bruinsma_steinbuch(*balance_states(W.A, W.B, W.C), W.D, tol)
        return HinfNorm(norm, 2.0 * np.arctan(peak) / sample_period(G))
    return HinfNorm(*_bruinsma_steinbuch(*balance_states(G.A, G.B, G.C), G.D, tol))


def _format_roots(roots: NDArray[np.complex128]) -> str:
    return ", ".join(f"{r:.6g}" for r in roots)


def _hamiltonian_pencil(A: NDArray, B: NDArray, C: NDArray, D: NDArray, gamma: float
                        ) -> tuple[NDArray, NDArray]:
    """The extended pencil M − λN whose finite eigenvalues are those of the Hamiltonian H(γ).

    M = [[A, 0, B, 0], [0, −Aᵀ, 0, −Cᵀ], [C, 0, D, −γI], [0, Bᵀ, −γI, Dᵀ]],
    N = diag(I, I, 0, 0). An eigenvalue jω means G(jω)v = γu and G(jω)ᴴu = γv,
    i.e. γ is a singular value of G(jω). Unlike H(γ), which contains
    B R⁻¹Bᵀ and CᵀS⁻¹C, the pencil never squares B or C, so the 10⁹-sized
    gains of high-gain compensators do not swamp the eigenvalues near jω.
    """
    n, m, p = A.shape[0], B.shape[1], C.shape[0]
    M = np.block([
        [A, np.zeros((n, n)), B, np.zeros((n, p))],
        [np.zeros((n, n)), -A.T, np.zeros((n, m)), -C.T],
        [C, np.zeros((p, n)), D, -gamma * np.eye(p)],
        [np.zeros((m, n)), B.T, -gamma * np.eye(m), D.T]])
    N = np.zeros_like(M)
    N[:2 * n, :2 * n] = np.eye(2 * n)
    return M, N


#: Pencil eigenvalues with |Re λ| up to this fraction of |λ| give candidate crossing
#: frequencies. Near a high, lightly damped peak the true (imaginary) eigenvalues come
#: in close pairs computed off the axis by far more than round-off; a candidate that is
#: not a crossing costs only one evaluation of σ̄, a missed one under-reports the norm.
CANDIDATE_RTOL = 1e-3


def _candidate_frequencies(A: NDArray, B: NDArray, C: NDArray, D: NDArray, gamma: float
                           ) -> NDArray:
    """Frequencies ω ≥ 0 where γ may be a singular value of G(jω) (near-imaginary eigenvalues)."""
    M, N = _hamiltonian_pencil(A, B, C, D, gamma)
    eigenvalues = sla.eigvals(M, N, check_finite=False)
    eigenvalues = eigenvalues[np.isfinite(eigenvalues)]
    threshold = CANDIDATE_RTOL * np.abs(eigenvalues) + 1e-10 * np.linalg.norm(M, 1)
    near = np.abs(eigenvalues.real) <= threshold
    return np.unique(np.abs(eigenvalues[near].imag))


def _above(A: NDArray, B: NDArray, C: NDArray, D: NDArray, gamma: float
           ) -> tuple[float, float, tuple[float, float]] | None:
    """The largest σ̄ above γ at the candidate crossings and the midpoints between them.

    σ̄ − γ changes sign only at crossings, and every crossing is a candidate, so if
    σ̄ > γ anywhere, it is so at a candidate or at a midpoint between two adjacent
    ones. Returns (value, frequency, bracket of the neighbouring points), or
    ``None`` if σ̄ ≤ γ at every point tested.
    """
    edges = np.unique(np.concatenate([[0.0], _candidate_frequencies(A, B, C, D, gamma)]))
    points = np.sort(np.concatenate([edges, (edges[:-1] + edges[1:]) / 2.0]))
    values = np.array([_sigma_max_at(A, B, C, D, w) for w in points])
    best = int(np.argmax(values))
    if not values[best] > gamma:
        return None
    left = float(points[max(best - 1, 0)])
    right = float(points[best + 1]) if best + 1 < points.size else 2.0 * float(points[best])
    return float(values[best]), float(points[best]), (left, right)


def hinf_norm_below(sys: SystemLike, level: float) -> bool:
    """Whether ‖G‖∞ < level for a stable continuous G, decided exactly by one Hamiltonian test.

    σ̄(G(jω)) < level at ω = ∞ and at every candidate crossing of the level
    (near-imaginary eigenvalues of the pencil of :func:`hinf_norm` at γ = level)
    and every midpoint between them imply σ̄ < level at every ω: σ̄ can only
    exceed the level between two crossings. One generalized eigenvalue problem
    instead of the iteration of :func:`hinf_norm`; the γ searches use it. A
    lightly damped pole whose eigenvalues lie near the axis is a candidate, not
    a crossing: σ̄ is evaluated there.

    Examples
    --------
    >>> G = ([[-1.0]], [[1.0]], [[2.0]], [[0.0]])      # 2/(s + 1), norm 2
    >>> hinf_norm_below(G, 2.001), hinf_norm_below(G, 1.999)
    (True, False)
    """
    G = as_statespace(sys, name="sys", domain="continuous")
    if not is_stable(G):
        raise UnstableSystemError("hinf_norm_below needs a stable system; this one has poles "
                                  f"{_format_roots(G.poles()[G.poles().real >= 0])}")
    A, B, C = balance_states(G.A, G.B, G.C)
    ends = max(_sigma_max_at(A, B, C, G.D, 0.0), _sigma_max_at(A, B, C, G.D, np.inf))
    if not ends < level:
        return False
    return A.shape[0] == 0 or _above(A, B, C, G.D, float(level)) is None


#: How many of the least damped poles seed the H∞-norm iteration's lower bound.
START_POLES = 12


def _bruinsma_steinbuch(A: NDArray, B: NDArray, C: NDArray, D: NDArray, tol: float,
                        max_iterations: int = 200) -> tuple[float, float]:
    """H∞ norm and peak frequency of a stable continuous system (A, B, C, D).

    Returns the lower bound, a value σ̄(G(jω)) actually attained at the returned
    frequency; the true norm lies within a factor (1 + 2·tol) above it.
    """
    poles = np.linalg.eigvals(A) if A.size else np.array([], dtype=complex)
    # The starting lower bound only sets how many iterations follow, not the result:
    # σ̄ at 0, ∞ and the natural frequencies of the least damped poles.
    damping = np.abs(poles.real) / np.maximum(np.abs(poles), np.finfo(float).tiny)
    light = poles[np.argsort(damping)[:START_POLES]]
    candidates = np.unique(np.concatenate([[0.0, np.inf], np.abs(light), np.abs(light.imag)]))
    values = [_sigma_max_at(A, B, C, D, w) for w in candidates]
    lower = max(values)
    peak = float(candidates[int(np.argmax(values))])
    if A.shape[0] == 0 or lower == 0.0:
        return lower, peak
    for _ in range(4):                 # a resonance sharper than the candidates' accuracy
        lower, peak = _iterate(A, B, C, D, tol, lower, peak, max_iterations)
        sharpened = _sharpen_resonances(A, B, C, D, poles, lower)
        if sharpened is None or not sharpened[0] > (1.0 + 2.0 * tol) * lower:
            break
        lower, peak = sharpened
    return lower, peak


def _iterate(A: NDArray, B: NDArray, C: NDArray, D: NDArray, tol: float, lower: float,
             peak: float, max_iterations: int) -> tuple[float, float]:
    """Raise the lower bound until no σ̄ exceeds (1 + 2·tol) times it (Bruinsma–Steinbuch)."""
    bracket: tuple[float, float] | None = None
    for _ in range(max_iterations):
        found = _above(A, B, C, D, (1.0 + 2.0 * tol) * lower)
        if found is None:
            break
        lower, peak, bracket = found
    else:
        raise ConvergenceError(f"H∞ norm bisection did not converge in {max_iterations} iterations")
    if bracket is not None:
        lower, peak = _polish_peak(A, B, C, D, bracket, lower, peak)
    return lower, peak


def _sharpen_resonances(A: NDArray, B: NDArray, C: NDArray, D: NDArray, poles: NDArray,
                        lower: float) -> tuple[float, float] | None:
    """The largest σ̄ near the resonances that come within 10 % of the current bound.

    A resonance of half-width |Re λ| ≪ |λ| can be narrower than the accuracy of the
    pencil's crossing frequencies; a bounded search over [|Im λ| − 20|Re λ|,
    |Im λ| + 20|Re λ|] finds its top directly.
    """
    best: tuple[float, float] | None = None
    for pole in poles[(poles.imag > 0) & (np.abs(poles.real) < 1e-3 * np.abs(poles))]:
        centre, width = float(pole.imag), 20.0 * abs(float(pole.real))
        if _sigma_max_at(A, B, C, D, centre) < 0.9 * lower:
            continue
        bracket = (max(centre - width, 0.0), centre + width)
        value, where = _polish_peak(A, B, C, D, bracket, 0.0, centre)
        if best is None or value > best[0]:
            best = (value, where)
    return best


def _polish_peak(A: NDArray, B: NDArray, C: NDArray, D: NDArray, bracket: tuple[float, float],
                 lower: float, peak: float) -> tuple[float, float]:
    """Locate the maximum of σ̄ inside the last crossing interval more precisely.

    The Hamiltonian iteration fixes the norm to ``tol`` but the frequency only
    to about √tol, because σ̄ is flat at its peak; a bounded scalar search on
    the interval between the last two crossings sharpens the frequency.
    """
    result = minimize_scalar(lambda w: -_sigma_max_at(A, B, C, D, w), bounds=bracket,
                             method="bounded", options={"xatol": 1e-12 * max(bracket[1], 1e-300)})
    if result.success and -result.fun > lower:
        return float(-result.fun), float(result.x)
    return lower, peak


def _sigma_max_at(A: NDArray, B: NDArray, C: NDArray, D: NDArray, omega: float) -> float:
    """σ̄(C(jωI − A)⁻¹B + D), with ω = ∞ meaning σ̄(D)."""
    if not np.isfinite(omega):
        return float(np.linalg.norm(D, 2)) if D.size else 0.0
    n = A.shape[0]
    value = C @ np.linalg.solve(1j * omega * np.eye(n) - A, B) + D
    return float(np.linalg.norm(value, 2))
