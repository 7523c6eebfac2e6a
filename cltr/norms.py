"""Exact H∞ and L∞ norms by Hamiltonian methods, never a grid maximum.

The two-step iteration of Bruinsma and Steinbuch (a quadratically convergent
refinement of Boyd–Balakrishnan bisection) on the extended Hamiltonian pencil,
and the one-shot test ‖G‖∞ < γ that the γ searches use.
"""

from __future__ import annotations

import warnings
from typing import NamedTuple

import control as ct
import numpy as np
import scipy.linalg as sla
from numpy.typing import NDArray

from cltr.bilinear import z_to_w
from cltr.errors import ConvergenceError, UnstableSystemError
from cltr.lti import is_stable
from cltr.realization import balance_states, split_modes
from cltr.validation import (
    SystemLike,
    as_statespace,
    as_tolerance,
    domain_of,
    sample_period,
    unstable_region,
)

__all__ = ["BOUNDARY_TOLERANCE", "HinfNorm", "cancelled_linf_norm", "compiled_peak_frequency",
           "difference_norm", "hinf_norm", "hinf_norm_below", "linf_norm"]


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
    α = 1), which preserves the norm. Where slycot is installed, the peak
    frequency of SLICOT's AB13DD (:func:`compiled_peak_frequency`) starts the
    iteration; its value is certified by the same Hamiltonian test just above it,
    and a candidate that fails (AB13DD can miss the peak on badly conditioned
    loops) costs iterations, not accuracy: the answer is the same without slycot,
    to the tolerance.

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
    poles = np.linalg.eigvals(G.A) if G.nstates else np.zeros(0, dtype=complex)
    unstable = unstable_region(poles, domain)
    if unstable.any():
        raise UnstableSystemError(
            "the H∞ norm is defined for stable systems only; this system has poles "
            f"{_format_roots(poles[unstable])} outside the stability region")
    return _linf_norm(G, domain, poles, tol)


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
    poles = np.linalg.eigvals(G.A) if G.nstates else np.zeros(0, dtype=complex)
    return _linf_norm(G, domain_of(G), poles, tol)


#: A pole closer than this to the boundary (relative) is treated as on it; the
#: double integrator of the thesis's plants is a Jordan block, whose computed
#: eigenvalues scatter by about √ε ≈ 1e-8 around s = 0 or z = 1.
BOUNDARY_TOLERANCE = 1e-6


def _boundary_distance(poles: NDArray, domain: str) -> NDArray:
    """|Re p| (continuous) or ||p| − 1| (discrete), relative to max(1, |p|)."""
    distance = np.abs(poles.real) if domain == "continuous" else np.abs(np.abs(poles) - 1.0)
    return distance / np.maximum(1.0, np.abs(poles))


#: A boundary part of a difference counts as cancelled when its Markov parameters
#: are below this fraction of the difference realization's ‖C‖‖B‖.
CANCELLATION_RTOL = 1e-8


def _without_boundary_modes(system: ct.StateSpace, domain: str) -> ct.StateSpace | None:
    """``system`` with its boundary modes removed if they cancel, else ``None``.

    An ordered real Schur form puts the modes on the boundary first, a Sylvester
    equation decouples them from the rest, and the boundary part
    C_b(sI − A_b)⁻¹B_b is dropped when its Markov parameters C_bA_bᵏB_b vanish to
    ``CANCELLATION_RTOL`` of the realization's scale: the poles are then not poles of
    the transfer function. (A minimal realization cannot decide this for a
    difference that is itself round-off: its reduction check is relative to the
    difference, not to the terms.)
    """
    def on_boundary(real: float, imag: float) -> bool:
        return bool(_boundary_distance(np.array([real + 1j * imag]), domain)[0]
                    <= BOUNDARY_TOLERANCE)

    boundary, rest = split_modes(system, on_boundary)
    A11, B_b, C_b, count = boundary.A, boundary.B, boundary.C, boundary.nstates
    scale = max(np.linalg.norm(system.C, 2) * np.linalg.norm(system.B, 2), np.finfo(float).tiny)
    markov, power = [], np.eye(count)
    for _ in range(count):
        markov.append(np.linalg.norm(C_b @ power @ B_b, 2))
        power = power @ A11
    if max(markov) > CANCELLATION_RTOL * scale:
        return None
    return rest


def difference_norm(first: ct.StateSpace, second: ct.StateSpace) -> float:
    """Sup over the boundary of σ̄(first − second), exact (:func:`linf_norm`).

    For an unstable plant L and KG share its unstable poles, which cancel in
    the difference's transfer function; the L∞ norm measures it without
    removing them. Poles on the boundary (integrators) must cancel: they are
    decoupled and dropped when their part of the transfer function vanishes
    (by an ordered Schur form and a Sylvester decoupling). ``inf`` if one remains, never the huge
    finite value a Jordan block's scattered eigenvalues would give.

    Examples
    --------
    >>> integrator = ct.ss([[0.0]], [[1.0]], [[1.0]], [[0.0]])
    >>> difference_norm(integrator + 0.5, integrator), difference_norm(integrator, 0.0)
    (0.5, inf)
    """
    return cancelled_linf_norm(first - second)


def cancelled_linf_norm(system: ct.StateSpace) -> float:
    """L∞ norm of a system whose boundary poles cancel (``inf`` if one does not).

    The boundary modes are dropped when their part of the transfer function
    vanishes (by an ordered Schur form and a Sylvester decoupling); the rest is measured exactly by
    :func:`linf_norm`.
    """
    domain = domain_of(system)
    if system.nstates == 0:
        return float(np.linalg.norm(system.D, 2))
    if not np.any(_boundary_distance(system.poles(), domain) <= BOUNDARY_TOLERANCE):
        return linf_norm(system).norm
    reduced = _without_boundary_modes(system, domain)
    if reduced is None:
        return float("inf")
    if reduced.nstates == 0:
        return float(np.linalg.norm(reduced.D, 2))
    return linf_norm(reduced).norm


def _linf_norm(G: ct.StateSpace, domain: str, poles: NDArray, tol: float) -> HinfNorm:
    """:func:`linf_norm` for a system whose poles are known."""
    tol = as_tolerance("tol", tol)
    boundary = np.abs(poles.real) if domain == "continuous" else np.abs(np.abs(poles) - 1.0)
    # Relative to the pole, and for a slow system to its own frequency scale (its fastest
    # pole): time scaled by 10⁻⁸ leaves a weight pole at −5·10⁻¹³ as far from the axis as
    # one at −5·10⁻⁵ in seconds.
    fastest = float(np.max(np.abs(poles))) if poles.size and domain == "continuous" else 1.0
    floor = min(1.0, fastest) if fastest > 0 else 1.0
    on_boundary = boundary <= 1e-12 * np.maximum(floor, np.abs(poles))
    if np.any(on_boundary):
        raise UnstableSystemError(
            f"the norm over the boundary is infinite: poles {_format_roots(poles[on_boundary])} "
            "lie on it")
    if domain == "discrete":                 # w = (z − 1)/(z + 1): α = 1
        # Balanced first: the map inverts I + A, whose conditioning a state scaling of
        # 10^±6 alone would push past the test for a pole at z = −1.
        W = z_to_w(ct.ss(*balance_states(G.A, G.B, G.C), G.D, G.dt), alpha=1.0)
        norm, peak = _bruinsma_steinbuch(*balance_states(W.A, W.B, W.C), W.D, tol)
        return HinfNorm(norm, 2.0 * np.arctan(peak) / sample_period(G))
    return HinfNorm(*_bruinsma_steinbuch(*balance_states(G.A, G.B, G.C), G.D, tol, poles))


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


#: The Hamiltonian matrix certifies the last step of the norm iteration only if its
#: 1-norm is at most this multiple of the extended pencil's (its eigenvalues' errors are
#: then at most that much larger); otherwise the pencil does.
INFLATION_LIMIT = 100.0


def _hamiltonian_eigenvalues(A: NDArray, B: NDArray, C: NDArray, D: NDArray, gamma: float
                             ) -> tuple[NDArray[np.complex128], float]:
    """Eigenvalues of the 2n × 2n Hamiltonian H(γ) (γ > σ̄(D)) and its norm over the pencil's.

    Half the size of the extended pencil and a standard (QR, not QZ) eigenvalue
    problem: several times cheaper. It contains BR⁻¹Bᵀ and CᵀS⁻¹C, so for
    high-gain systems its norm, and with it the error of its eigenvalues, can be
    far larger than the pencil's (the returned ratio ‖H‖₁ / ‖M‖₁ says by how
    much). The iteration uses it to raise its lower bound (every bound is a σ̄
    value actually evaluated, so a poor crossing costs iterations, never
    correctness) and, where that ratio exceeds ``INFLATION_LIMIT``, certifies its
    last step with the pencil.
    """
    m, p = B.shape[1], C.shape[0]
    R = D.T @ D - gamma**2 * np.eye(m)
    S = D @ D.T - gamma**2 * np.eye(p)
    R_inv = np.linalg.solve(R, np.hstack([D.T @ C, B.T]))            # [R⁻¹DᵀC, R⁻¹Bᵀ]
    n = A.shape[0]
    A_bar = A - B @ R_inv[:, :n]
    H = np.block([[A_bar, -gamma * B @ R_inv[:, n:]],
                  [gamma * C.T @ np.linalg.solve(S, C), -A_bar.T]])
    pencil_norm = sum(float(np.linalg.norm(M, 1)) for M in (A, B, C, D) if M.size) + gamma
    return np.linalg.eigvals(H), float(np.linalg.norm(H, 1)) / pencil_norm


#: Eigenvalues with |Re λ| up to this fraction of |λ| give candidate crossing
#: frequencies. Near a high, lightly damped peak the true (imaginary) eigenvalues come
#: in close pairs computed off the axis by far more than round-off; a candidate that is
#: not a crossing costs only one evaluation of σ̄, a missed one under-reports the norm.
CANDIDATE_RTOL = 1e-3


def _candidate_frequencies(A: NDArray, B: NDArray, C: NDArray, D: NDArray, gamma: float,
                           pencil: bool = True) -> tuple[NDArray, bool]:
    """Frequencies ω ≥ 0 where γ may be a singular value of G(jω) (near-imaginary eigenvalues).

    From the extended pencil (accurate for high gains) or, with ``pencil=False``,
    from the Hamiltonian matrix (cheaper). The flag says whether the eigenvalues
    were accurate enough to certify that no other crossing exists: always for the
    pencil, for the matrix when its norm is within ``INFLATION_LIMIT`` of the
    pencil's.
    """
    if pencil:
        M, N = _hamiltonian_pencil(A, B, C, D, gamma)
        eigenvalues = sla.eigvals(M, N, check_finite=False)
        eigenvalues = eigenvalues[np.isfinite(eigenvalues)]
        size, certifying = np.linalg.norm(M, 1), True
    else:
        eigenvalues, inflation = _hamiltonian_eigenvalues(A, B, C, D, gamma)
        size = np.max(np.abs(eigenvalues), initial=0.0)
        certifying = inflation <= INFLATION_LIMIT
    threshold = CANDIDATE_RTOL * np.abs(eigenvalues) + 1e-10 * size
    near = np.abs(eigenvalues.real) <= threshold
    return np.unique(np.abs(eigenvalues[near].imag)), certifying


def _above(A: NDArray, B: NDArray, C: NDArray, D: NDArray, gamma: float, pencil: bool = True
           ) -> tuple[tuple[float, float, tuple[float, float]] | None, bool]:
    """The largest σ̄ above γ at the candidate crossings and the midpoints between them.

    σ̄ − γ changes sign only at crossings, and every crossing is a candidate, so if
    σ̄ > γ anywhere, it is so at a candidate, at a midpoint between two adjacent
    ones, or beyond the last one (tested at twice its frequency: σ̄ can stay above γ
    from the last crossing on and approach it as ω → ∞, as a difference of two
    controllers equal at ω = ∞ to 10⁻⁷ does). Returns (value, frequency, bracket of
    the neighbouring points), or
    ``None`` if σ̄ ≤ γ at every point tested, and whether the candidates were
    accurate enough for ``None`` to certify σ̄ ≤ γ everywhere
    (:func:`_candidate_frequencies`).
    """
    candidates, certifying = _candidate_frequencies(A, B, C, D, gamma, pencil)
    edges = np.unique(np.concatenate([[0.0], candidates]))
    beyond = 2.0 * edges[-1] if edges[-1] > 0 else 1.0
    points = np.sort(np.concatenate([edges, (edges[:-1] + edges[1:]) / 2.0, [beyond]]))
    values = _sigma_max_many(A, B, C, D, points)
    best = int(np.argmax(values))
    if not values[best] > gamma:
        return None, certifying
    left = float(points[max(best - 1, 0)])
    right = float(points[best + 1]) if best + 1 < points.size else 2.0 * float(points[best])
    return (float(values[best]), float(points[best]), (left, right)), certifying


def hinf_norm_below(sys: SystemLike, level: float) -> bool:
    """Whether ‖G‖∞ < level for a stable continuous G, decided exactly by one Hamiltonian test.

    σ̄(G(jω)) < level at ω = ∞ and at every candidate crossing of the level
    (near-imaginary eigenvalues of the Hamiltonian of :func:`hinf_norm` at
    γ = level) and every midpoint between them imply σ̄ < level at every ω: σ̄ can
    only exceed the level between two crossings. One eigenvalue problem instead
    of the iteration of :func:`hinf_norm` — of the 2n × 2n Hamiltonian matrix, or
    of the extended pencil where the matrix's norm is inflated (high gains); the γ
    searches use it. A lightly damped pole whose eigenvalues lie near the axis is a
    candidate, not a crossing: σ̄ is evaluated there.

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
    ends = float(np.max(_sigma_max_many(A, B, C, G.D, np.array([0.0, np.inf]))))
    if not ends < level:
        return False
    if A.shape[0] == 0:
        return True
    # The Hamiltonian matrix first: a σ̄ above the level it finds is evaluated, so a
    # proof either way; "none" from it is a proof only when its eigenvalues are
    # accurate enough (its norm not inflated), else the extended pencil decides.
    found, certifying = _above(A, B, C, G.D, float(level), pencil=False)
    if found is None and not certifying:
        found, _ = _above(A, B, C, G.D, float(level), pencil=True)
    return found is None


#: How many of the least damped poles seed the H∞-norm iteration's lower bound.
START_POLES = 12


def compiled_peak_frequency(A: NDArray, B: NDArray, C: NDArray, D: NDArray, tol: float
                            ) -> NDArray[np.float64]:
    """The peak frequency that SLICOT's AB13DD finds (through ``control.linfnorm``), if any.

    A candidate only, never a result: on the hydraulic H∞/CLTR loop AB13DD puts the
    peak at 9.39 rad/s, 4·10⁻⁷ below the true one at 10⁻³ rad/s, so :func:`hinf_norm`
    evaluates σ̄ there itself and certifies the value with a Hamiltonian test just
    above it. Empty where slycot is not installed or AB13DD fails; cltr's own
    iteration then finds the peak, to the same tolerance.
    """
    if A.shape[0] == 0:
        return np.zeros(0)
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            _, frequency = ct.linfnorm(ct.ss(A, B, C, D), tol=tol)
    except (ImportError, RuntimeError):      # no slycot (ControlSlycot), or AB13DD failed
        return np.zeros(0)
    frequency = float(frequency)
    return np.array([frequency]) if np.isfinite(frequency) and frequency >= 0 else np.zeros(0)


def _bruinsma_steinbuch(A: NDArray, B: NDArray, C: NDArray, D: NDArray, tol: float,
                        poles: NDArray | None = None, max_iterations: int = 200
                        ) -> tuple[float, float]:
    """H∞ norm and peak frequency of a stable continuous system (A, B, C, D).

    Returns the lower bound, a value σ̄(G(jω)) actually attained at the returned
    frequency; the true norm lies within a factor (1 + 2·tol) above it. ``poles``
    are A's eigenvalues, if already known.
    """
    if poles is None:
        poles = np.linalg.eigvals(A) if A.size else np.array([], dtype=complex)
    # The starting lower bound only sets how many iterations follow, not the result:
    # σ̄ at 0, ∞ and the natural frequencies of the least damped poles.
    # AB13DD's peak frequency, where slycot is installed, is one more candidate: its σ̄
    # is evaluated here, and the first step of the iteration below certifies it (no
    # crossing just above it) or goes on from it.
    damping = np.abs(poles.real) / np.maximum(np.abs(poles), np.finfo(float).tiny)
    light = poles[np.argsort(damping)[:START_POLES]]
    candidates = np.unique(np.concatenate([[0.0, np.inf], np.abs(light), np.abs(light.imag),
                                           compiled_peak_frequency(A, B, C, D, tol)]))
    values = _sigma_max_many(A, B, C, D, candidates)
    lower = float(np.max(values))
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
    """Raise the lower bound until no σ̄ exceeds (1 + 2·tol) times it (Bruinsma–Steinbuch).

    The steps use the Hamiltonian matrix. The last one certifies the bound: with
    the matrix if its eigenvalues are accurate enough, else with the extended
    pencil (if that finds a crossing the matrix missed, the iteration goes on with
    the pencil).
    """
    bracket: tuple[float, float] | None = None
    pencil = False
    for _ in range(max_iterations):
        found, certifying = _above(A, B, C, D, (1.0 + 2.0 * tol) * lower, pencil)
        if found is None and not certifying:
            pencil = True
            found, _ = _above(A, B, C, D, (1.0 + 2.0 * tol) * lower, pencil)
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
    crossing frequencies; a bounded search over [|Im λ| − 20|Re λ|,
    |Im λ| + 20|Re λ|] finds its top directly.
    """
    resonant = poles[(poles.imag > 0) & (np.abs(poles.real) < 1e-3 * np.abs(poles))]
    if not resonant.size:
        return None
    centres = resonant.imag
    near = _sigma_max_many(A, B, C, D, centres) >= 0.9 * lower
    best: tuple[float, float] | None = None
    for pole in resonant[near]:
        centre, width = float(pole.imag), 20.0 * abs(float(pole.real))
        value, where = _polish_peak(A, B, C, D, (max(centre - width, 0.0), centre + width),
                                    0.0, centre)
        if best is None or value > best[0]:
            best = (value, where)
    return best


#: Points per round of the peak polish, and its rounds.
POLISH_POINTS, POLISH_ROUNDS = 9, 12


def _polish_peak(A: NDArray, B: NDArray, C: NDArray, D: NDArray, bracket: tuple[float, float],
                 lower: float, peak: float) -> tuple[float, float]:
    """Locate the maximum of σ̄ inside the last crossing interval more precisely.

    The Hamiltonian iteration fixes the norm to ``tol`` but the frequency only
    to about √tol, because σ̄ is flat at its peak. Each round evaluates σ̄ at
    ``POLISH_POINTS`` points of the interval at once and keeps the two intervals
    beside the best one (a factor 4 narrower); it stops when the interval is 10⁻¹²
    of its frequency wide. Only values actually evaluated are returned.
    """
    left, right = bracket
    for _ in range(POLISH_ROUNDS):
        points = np.linspace(left, right, POLISH_POINTS)
        values = _sigma_max_many(A, B, C, D, points)
        best = int(np.argmax(values))
        if values[best] > lower:
            lower, peak = float(values[best]), float(points[best])
        left, right = points[max(best - 1, 0)], points[min(best + 1, POLISH_POINTS - 1)]
        if right - left <= 1e-12 * max(right, 1e-300):
            break
    return lower, peak


def _sigma_max_many(A: NDArray, B: NDArray, C: NDArray, D: NDArray, omegas: NDArray
                    ) -> NDArray[np.float64]:
    """σ̄(C(jωI − A)⁻¹B + D) at every ω at once (ω = ∞ means σ̄(D)), by batched solves."""
    omegas = np.asarray(omegas, dtype=float)
    values = np.empty(omegas.shape)
    finite = np.isfinite(omegas)
    values[~finite] = float(np.linalg.norm(D, 2)) if D.size else 0.0
    if finite.any():
        n = A.shape[0]
        shifted = 1j * omegas[finite, None, None] * np.eye(n) - A
        responses = C @ np.linalg.solve(shifted, np.broadcast_to(B, (shifted.shape[0], *B.shape)))
        values[finite] = np.linalg.svd(responses + D, compute_uv=False)[:, 0]
    return values
