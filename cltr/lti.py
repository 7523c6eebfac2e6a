"""Linear time-invariant tools: frequency responses, loop functions, exact H∞ norm.

Everything here takes python-control systems (or ``(A, B, C, D)`` tuples) and
returns python-control systems or plain arrays. The H∞ norm is computed
exactly, by the Hamiltonian bisection of Boyd–Balakrishnan and
Bruinsma–Steinbuch, never as the maximum over a frequency grid.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import NamedTuple

import control as ct
import numpy as np
import scipy.linalg as sla
from numpy.typing import ArrayLike, NDArray
from scipy.optimize import brentq, linear_sum_assignment, minimize_scalar

from cltr.bilinear import z_to_w
from cltr.errors import ConvergenceError, DimensionError, UnstableSystemError
from cltr.validation import (
    SystemLike,
    as_statespace,
    domain_of,
    sample_period,
    unstable_region,
)

__all__ = [
    "HinfNorm",
    "InternalStability",
    "SystemComparison",
    "balance_states",
    "bandwidth",
    "compare_systems",
    "crossing_frequencies",
    "frequency_grid",
    "frequency_response",
    "hinf_norm",
    "hinf_norm_below",
    "internal_stability",
    "is_stable",
    "linf_norm",
    "loop_sensitivities",
    "minimal_realization",
    "singular_values",
]


# ----------------------------------------------------------------------------- frequency response

def frequency_grid(*systems: SystemLike, points: int = 400, decades_beyond: float = 2.0
                   ) -> NDArray[np.float64]:
    """A logarithmic frequency grid (rad/s) covering the dynamics of ``systems``.

    The grid spans ``decades_beyond`` decades below the slowest and above the
    fastest nonzero pole or zero; for discrete systems it stops at the Nyquist
    frequency π/T.

    Examples
    --------
    >>> w = frequency_grid(([[-10.0]], [[1.0]], [[1.0]], [[0.0]]), points=5)
    >>> w.round(3)
    array([1.e-01, 1.e+00, 1.e+01, 1.e+02, 1.e+03])
    """
    magnitudes, nyquist = [], np.inf
    for sys in systems:
        G = as_statespace(sys)
        roots = G.poles()
        if domain_of(G) == "discrete":
            T = sample_period(G)
            nyquist = min(nyquist, np.pi / T)
            roots = np.log(roots[np.abs(roots) > 0].astype(complex)) / T
        magnitudes.extend(np.abs(roots[np.abs(roots) > 1e-12]))
    low, high = (min(magnitudes), max(magnitudes)) if magnitudes else (1.0, 1.0)
    start = np.floor(np.log10(low) - decades_beyond)
    stop = np.ceil(np.log10(high) + decades_beyond)
    if np.isfinite(nyquist):
        stop = min(stop, np.log10(nyquist))
    return np.minimum(np.logspace(start, stop, points), nyquist)   # 10**log10(π/T) can round up


def frequency_response(sys: SystemLike, omega: ArrayLike) -> NDArray[np.complex128]:
    """Complex frequency response, shape ``(len(omega), outputs, inputs)``.

    Continuous systems are evaluated at s = jω, discrete ones at z = e^{jωT}
    (python-control's ``frequency_response``).

    Examples
    --------
    >>> frequency_response(([[-1.0]], [[1.0]], [[1.0]], [[0.0]]), [1.0]).round(6)
    array([[[0.5-0.5j]]])
    """
    G = as_statespace(sys, name="sys")
    omega = np.atleast_1d(np.asarray(omega, dtype=float))
    response = G.frequency_response(omega, squeeze=False)
    return np.moveaxis(np.asarray(response.complex), -1, 0)


def singular_values(sys: SystemLike, omega: ArrayLike) -> NDArray[np.float64]:
    """Singular values σ_i(G(jω)), largest first, shape ``(len(omega), min(p, m))``.

    Examples
    --------
    >>> G = ([[-1.0, 0.0], [0.0, -2.0]], [[1.0, 0.0], [0.0, 1.0]], [[1.0, 0.0], [0.0, 3.0]],
    ...      [[0.0, 0.0], [0.0, 0.0]])
    >>> singular_values(G, [0.0]).round(6)
    array([[1.5, 1. ]])
    """
    return np.linalg.svd(frequency_response(sys, omega), compute_uv=False)


def _sigma_max_at(A: NDArray, B: NDArray, C: NDArray, D: NDArray, omega: float) -> float:
    """σ̄(C(jωI − A)⁻¹B + D), with ω = ∞ meaning σ̄(D)."""
    if not np.isfinite(omega):
        return float(np.linalg.norm(D, 2)) if D.size else 0.0
    n = A.shape[0]
    value = C @ np.linalg.solve(1j * omega * np.eye(n) - A, B) + D
    return float(np.linalg.norm(value, 2))


# ----------------------------------------------------------------------------- loop functions

@dataclass(frozen=True)
class InternalStability:
    """The 2×2 block transfer matrix of eq. (2.3.2-1) and its stability.

    Attributes
    ----------
    closed_loop
        The system from ``[r; u']`` to ``[y; u]``: its four blocks are
        G K(I+GK)⁻¹, (I+GK)⁻¹G, K(I+GK)⁻¹ and −K(I+GK)⁻¹G.
    poles
        Eigenvalues of the closed-loop state matrix (plant states then
        controller states).
    stable
        True when every pole lies in the open left half plane (continuous) or
        the open unit disc (discrete).
    plant_outputs
        The number p of plant outputs (the size of y and of r).
    """

    closed_loop: ct.StateSpace
    poles: NDArray[np.complex128]
    stable: bool
    plant_outputs: int

    def block(self, output: str, input: str) -> ct.StateSpace:
        """One block of (2.3.2-1): ``output`` in {"y", "u"}, ``input`` in {"r", "u'"}."""
        if output not in ("y", "u") or input not in ("r", "u'"):
            raise DimensionError("blocks are named by output 'y' or 'u' and input 'r' or \"u'\"")
        p = self.plant_outputs
        rows = slice(0, p) if output == "y" else slice(p, None)
        cols = slice(0, p) if input == "r" else slice(p, None)
        sys = self.closed_loop
        return ct.ss(sys.A, sys.B[:, cols], sys.C[rows, :], sys.D[rows, cols], sys.dt)


def internal_stability(G: SystemLike, K: SystemLike) -> InternalStability:
    """Interconnect plant and controller as in Fig. 2.3 and test internal stability.

    The loop is y = G(u + u'), u = K(r − y): negative feedback with the error
    e = r − y, the sign convention of every :mod:`cltr` controller. The result
    holds the 2×2 block transfer matrix of eq. (2.3.2-1); the loop is
    internally stable when all its poles are stable [22].

    Raises
    ------
    DimensionError
        If G and K do not fit (K must have as many inputs as G has outputs and
        the reverse), or the loop is ill-posed (I + D_G D_K singular).

    Examples
    --------
    >>> G = ([[1.0]], [[1.0]], [[1.0]], [[0.0]])          # unstable 1/(s − 1)
    >>> K = 3.0                                            # static gain
    >>> result = internal_stability(G, K)
    >>> result.stable, result.poles.real.round(6)
    (True, array([-2.]))
    """
    Gs = as_statespace(G, name="G")
    Ks = as_statespace(K, name="K", domain=domain_of(Gs))
    if Ks.ninputs != Gs.noutputs or Ks.noutputs != Gs.ninputs:
        raise DimensionError(
            f"K must map the {Gs.noutputs} outputs of G to its {Gs.ninputs} inputs; "
            f"K has {Ks.ninputs} inputs and {Ks.noutputs} outputs")
    closed = _closed_loop_2x2(Gs, Ks)
    poles = np.linalg.eigvals(closed.A) if closed.A.size else np.array([], dtype=complex)
    stable = not bool(unstable_region(poles, domain_of(Gs)).any())
    return InternalStability(closed_loop=closed, poles=poles, stable=stable,
                             plant_outputs=Gs.noutputs)


def _closed_loop_2x2(G: ct.StateSpace, K: ct.StateSpace) -> ct.StateSpace:
    """State-space realization of (2.3.2-1) from inputs [r; u'] to outputs [y; u]."""
    p, m = G.noutputs, G.ninputs
    ng, nk = G.nstates, K.nstates
    loop = np.eye(p) + G.D @ K.D
    if np.linalg.cond(loop) > 1e12:
        raise DimensionError("the feedback loop is ill-posed: I + D_G D_K is singular")
    # y = Cy x + Dy w with x = [x_G; x_K], w = [r; u'].
    Cy = np.linalg.solve(loop, np.hstack([G.C, G.D @ K.C]))
    Dy = np.linalg.solve(loop, np.hstack([G.D @ K.D, G.D]))
    Ce, De = -Cy, np.hstack([np.eye(p), np.zeros((p, m))]) - Dy
    Cu, Du = np.hstack([np.zeros((m, ng)), K.C]) + K.D @ Ce, K.D @ De
    Dv = Du + np.hstack([np.zeros((m, p)), np.eye(m)])
    A = np.block([[G.A, np.zeros((ng, nk))], [np.zeros((nk, ng)), K.A]])
    A = A + np.vstack([G.B @ Cu, K.B @ Ce])
    B = np.vstack([G.B @ Dv, K.B @ De])
    return ct.ss(A, B, np.vstack([Cy, Cu]), np.vstack([Dy, Du]), G.dt)


class LoopSensitivities(NamedTuple):
    """S = (I + GK)⁻¹ and T = GK(I + GK)⁻¹ (eqs. 2.3.1-4 and 2.3.1-5)."""

    S: ct.StateSpace
    T: ct.StateSpace


def loop_sensitivities(G: SystemLike, K: SystemLike) -> LoopSensitivities:
    """Output sensitivity S = (I+GK)⁻¹ and complementary sensitivity T = GK(I+GK)⁻¹.

    Both share the realization of the internally-stable loop of
    :func:`internal_stability`, so S + T = I holds exactly (eq. 2.3.1-6).

    Examples
    --------
    >>> G = ([[-1.0]], [[1.0]], [[1.0]], [[0.0]])
    >>> S, T = loop_sensitivities(G, 4.0)
    >>> round(float(T.dcgain()), 6), round(float(S.dcgain()), 6)
    (0.8, 0.2)
    """
    T = internal_stability(G, K).block("y", "r")
    S = ct.ss(T.A, T.B, -T.C, np.eye(T.noutputs) - T.D, T.dt)
    return LoopSensitivities(S=S, T=T)


# ----------------------------------------------------------------------------- stability, bandwidth

def is_stable(sys: SystemLike) -> bool:
    """True when every pole is in the open LHP (continuous) or open unit disc (discrete).

    A pole on the boundary (an integrator, say) counts as unstable.

    Examples
    --------
    >>> is_stable(([[-1.0]], [[1.0]], [[1.0]], [[0.0]]))
    True
    >>> is_stable(([[0.0]], [[1.0]], [[1.0]], [[0.0]]))
    False
    """
    G = as_statespace(sys, name="sys")
    return not bool(unstable_region(G.poles(), domain_of(G)).any())


def crossing_frequencies(sys: SystemLike, level: float, *, which: str = "max",
                         omega: ArrayLike | None = None) -> NDArray[np.float64]:
    """Frequencies where σ̄ (``which="max"``) or σ̲ (``"min"``) of G(jω) equals ``level``.

    Crossings are bracketed on ``omega`` and each is refined to machine
    precision with Brent's method. The default grid is :func:`frequency_grid`
    with 4000 points, extended a decade at a time at either end (up to 12
    decades) while the response there is still moving towards ``level``, since
    beyond the last pole it is monotone and can cross only once more.

    Examples
    --------
    >>> G = ([[-1.0]], [[1.0]], [[10.0]], [[0.0]])       # 10/(s + 1)
    >>> crossing_frequencies(G, 1.0).round(6)
    array([9.949874])
    """
    G = as_statespace(sys, name="sys")
    index = {"max": 0, "min": -1}[which]

    def excess(w: ArrayLike) -> NDArray[np.float64]:
        return singular_values(G, w)[:, index] - level

    if omega is None:
        grid = _extend_towards_level(G, frequency_grid(G, points=4000), excess)
    else:
        grid = np.asarray(omega, dtype=float)
    values = excess(grid)
    roots = [brentq(lambda w: float(excess([w])[0]), grid[i], grid[i + 1],
                    xtol=1e-14 * grid[i + 1], rtol=1e-14)
             for i in np.flatnonzero(np.sign(values[:-1]) * np.sign(values[1:]) < 0)]
    roots.extend(grid[values == 0.0])
    return np.sort(np.asarray(roots, dtype=float))


def _extend_towards_level(G: ct.StateSpace, grid: NDArray[np.float64],
                          excess: Callable[[ArrayLike], NDArray[np.float64]],
                          max_decades: int = 12) -> NDArray[np.float64]:
    """Add decades at the ends of ``grid`` while the response there still nears the level."""
    nyquist = np.pi / sample_period(G) if domain_of(G) == "discrete" else np.inf

    def extend(edge: float, factor: float) -> float:
        for _ in range(max_decades):
            step = min(edge * factor, nyquist)
            if step == edge:
                break
            inner, outer = excess([edge, step])
            if np.sign(inner) != np.sign(outer):
                return step
            if abs(outer) >= abs(inner):
                break
            edge = step
        return edge

    low, high = extend(grid[0], 0.1), extend(grid[-1], 10.0)
    if (low, high) == (grid[0], grid[-1]):
        return grid
    per_decade = grid.size / max(np.log10(grid[-1] / grid[0]), 1.0)
    return np.logspace(np.log10(low), np.log10(high),
                       int(np.ceil(per_decade * np.log10(high / low))) + 1)


def bandwidth(T: SystemLike, *, ratio: float = 1 / np.sqrt(2), omega: ArrayLike | None = None
              ) -> float:
    """Closed-loop bandwidth: the first ω where σ̄(T(jω)) falls to ``ratio``·σ̄(T(0)).

    The default ratio 1/√2 is the half-power (−3.01 dB) bandwidth. Returns
    ``inf`` if σ̄(T) never falls that far on the grid.

    Examples
    --------
    >>> round(bandwidth(([[-2.0]], [[2.0]], [[1.0]], [[0.0]])), 12)   # 2/(s + 2)
    2.0
    """
    G = as_statespace(T, name="T")
    low = float(singular_values(G, [0.0])[0, 0])
    crossings = crossing_frequencies(G, low * ratio, omega=omega)
    return float(crossings[0]) if crossings.size else float("inf")


# ----------------------------------------------------------------------------- exact H∞ norm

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
    power-of-two balancing of the states (:func:`balance_states`).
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
        W = z_to_w(G, alpha=1.0)
        norm, peak = _bruinsma_steinbuch(*balance_states(W.A, W.B, W.C), W.D, tol)
        return HinfNorm(norm, 2.0 * np.arctan(peak) / sample_period(G))
    return HinfNorm(*_bruinsma_steinbuch(*balance_states(G.A, G.B, G.C), G.D, tol))


def balance_states(A: NDArray, B: NDArray, C: NDArray, sweeps: int = 60
                   ) -> tuple[NDArray, NDArray, NDArray]:
    """Diagonal state scaling (A, B, C) → (T⁻¹AT, T⁻¹B, CT) that balances rows and columns.

    Osborne's iteration on the system matrix [[A, B], [C, 0]] with the
    scaling restricted to the states (inputs and outputs keep their units, so
    the transfer function is unchanged) and powers of two as factors (so the
    scaling itself is exact). The high-gain compensators of the thesis
    (gains of 10⁸–10¹⁰) otherwise give Hamiltonians of norm 10¹⁸ whose
    imaginary eigenvalues are lost in round-off.

    Examples
    --------
    >>> A, B, C = balance_states(np.array([[-1.0]]), np.array([[1e8]]), np.array([[1e-8]]))
    >>> round(float(B[0, 0]), 3), round(float(C[0, 0]), 3)      # scaled by 2⁻²⁷ and 2²⁷
    (0.745, 1.342)
    """
    A, B, C = A.copy(), B.copy(), C.copy()
    for _ in range(sweeps):
        off_diagonal = A * A
        np.fill_diagonal(off_diagonal, 0.0)
        columns = np.sqrt(off_diagonal.sum(axis=0) + (C * C).sum(axis=0))
        rows = np.sqrt(off_diagonal.sum(axis=1) + (B * B).sum(axis=1))
        usable = (columns > 0.0) & (rows > 0.0)
        # Every state is rescaled at once (a vectorized Jacobi sweep of Osborne's
        # iteration); the sweeps repeat until no power of two changes.
        exponent = np.zeros_like(columns)
        exponent[usable] = np.round(0.5 * np.log2(rows[usable] / columns[usable]))
        if not np.any(exponent):
            break
        factor = 2.0 ** exponent
        A *= factor[None, :] / factor[:, None]
        C *= factor[None, :]
        B /= factor[:, None]
    return A, B, C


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


def _crossings(A: NDArray, B: NDArray, C: NDArray, D: NDArray, gamma: float) -> NDArray:
    """Frequencies ω ≥ 0 where γ is a singular value of G(jω) (imaginary pencil eigenvalues)."""
    M, N = _hamiltonian_pencil(A, B, C, D, gamma)
    eigenvalues = sla.eigvals(M, N, check_finite=False)
    eigenvalues = eigenvalues[np.isfinite(eigenvalues)]
    threshold = 1e-6 * np.abs(eigenvalues) + 1e-12 * np.linalg.norm(M, 1)
    imaginary = np.abs(eigenvalues.real) <= threshold
    return np.unique(np.abs(eigenvalues[imaginary].imag))


def hinf_norm_below(sys: SystemLike, level: float) -> bool:
    """Whether ‖G‖∞ < level for a stable continuous G, decided exactly by one Hamiltonian test.

    σ̄(G(jω)) < level at ω = 0 and ω = ∞ and no singular value crosses the
    level (the pencil of :func:`hinf_norm` at γ = level has no imaginary
    eigenvalue) imply σ̄ < level at every ω. One generalized eigenvalue problem
    instead of the iteration of :func:`hinf_norm`; the γ searches use it.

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
    return A.shape[0] == 0 or _crossings(A, B, C, G.D, float(level)).size == 0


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
    bracket: tuple[float, float] | None = None
    for _ in range(max_iterations):
        gamma = (1.0 + 2.0 * tol) * lower
        crossings = _crossings(A, B, C, D, gamma)
        if crossings.size == 0:
            break
        edges = np.concatenate([[0.0], crossings])
        midpoints = (edges[:-1] + edges[1:]) / 2.0
        values = [_sigma_max_at(A, B, C, D, w) for w in midpoints]
        best = int(np.argmax(values))
        if values[best] < gamma:  # the eigenvalues flagged were not crossings of σ̄ above γ
            break
        lower, peak = values[best], float(midpoints[best])
        bracket = (float(edges[best]), float(edges[best + 1]))
    else:
        raise ConvergenceError(f"H∞ norm bisection did not converge in {max_iterations} iterations")
    if bracket is not None:
        lower, peak = _polish_peak(A, B, C, D, bracket, lower, peak)
    return lower, peak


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


# ----------------------------------------------------------------------------- realizations

def minimal_realization(sys: SystemLike, rtol: float = 1e-9) -> ct.StateSpace:
    """Remove uncontrollable and unobservable states by orthogonal staircase reductions.

    A rank decision counts a singular value as zero below ``rtol`` times the
    norm of [A B] (or [Aᵀ Cᵀ]). Works without slycot.

    Examples
    --------
    >>> G = ([[-1.0, 0.0], [0.0, -2.0]], [[1.0], [0.0]], [[1.0, 1.0]], [[0.0]])
    >>> minimal_realization(G).nstates
    1
    """
    G = as_statespace(sys, name="sys")
    A, B, C = G.A, G.B, G.C
    V = _reachable_basis(A, B, rtol)
    A, B, C = V.T @ A @ V, V.T @ B, C @ V
    W = _reachable_basis(A.T, C.T, rtol)
    A, B, C = W.T @ A @ W, W.T @ B, C @ W
    return ct.ss(A, B, C, G.D, G.dt)


def _reachable_basis(A: NDArray, B: NDArray, rtol: float) -> NDArray:
    """Orthonormal basis of the reachable subspace of (A, B).

    Block Krylov iteration with re-orthogonalization and SVD rank decisions.
    """
    n = A.shape[0]
    scale = max(np.linalg.norm(np.hstack([A, B]), 2), np.finfo(float).tiny)
    basis = np.zeros((n, 0))
    block = B
    while basis.shape[1] < n:
        for _ in range(2):
            block = block - basis @ (basis.T @ block)
        if block.size == 0:
            break
        U, s, _ = np.linalg.svd(block, full_matrices=False)
        rank = int(np.sum(s > rtol * scale))
        if rank == 0:
            break
        new = U[:, :rank]
        basis = np.hstack([basis, new])
        block = A @ new
    return basis


@dataclass(frozen=True)
class SystemComparison:
    """Realization-invariant differences between two systems.

    Attributes
    ----------
    response_error
        max over the grid of σ̄(G₁(jω) − G₂(jω)) / σ̄(G₁(jω)).
    hinf_error
        ‖G₁ − G₂‖∞ / ‖G₁‖∞ (exact), or ``None`` if either system is unstable.
    dc_gain_error
        Relative difference of the DC gains (``None`` if either has a pole at s = 0).
    pole_error
        Largest relative distance between matched poles of the minimal
        realizations, ``inf`` if their numbers differ.
    zero_error
        The same for transmission zeros, ``None`` for non-square systems.
    orders
        McMillan degrees (minimal orders) of the two systems.
    equivalent
        True when every available error is at most ``rtol``.
    rtol
        The tolerance used for ``equivalent``.
    """

    response_error: float
    hinf_error: float | None
    dc_gain_error: float | None
    pole_error: float
    zero_error: float | None
    orders: tuple[int, int]
    equivalent: bool
    rtol: float


def _match_error(first: NDArray[np.complex128], second: NDArray[np.complex128]) -> float:
    """Largest relative distance between two root sets after optimal matching."""
    if first.size != second.size:
        return float("inf")
    if first.size == 0:
        return 0.0
    cost = np.abs(first[:, None] - second[None, :]) / np.maximum(1.0, np.abs(first[:, None]))
    rows, cols = linear_sum_assignment(cost)
    return float(cost[rows, cols].max())


def _dc_gain(G: ct.StateSpace) -> NDArray | None:
    point = 1.0 if domain_of(G) == "discrete" else 0.0
    poles = G.poles()
    if np.any(np.abs(poles - point) < 1e-12):
        return None
    return np.atleast_2d(np.asarray(G(point)))


def compare_systems(first: SystemLike, second: SystemLike, *, omega: ArrayLike | None = None,
                    rtol: float = 1e-6) -> SystemComparison:
    """Compare two systems through invariants, never matrix entries.

    Frequency response on a grid, exact H∞ norm of the difference, DC gain,
    poles and (for square systems) transmission zeros of minimal realizations.

    Examples
    --------
    >>> import control as ct
    >>> G = ct.ss(ct.tf([1.0, 2.0], [1.0, 3.0, 5.0]))
    >>> T = [[0.0, 1.0], [1.0, 1.0]]
    >>> similar = ct.similarity_transform(G, T)
    >>> compare_systems(G, similar).equivalent
    True
    """
    G1 = as_statespace(first, name="first")
    G2 = as_statespace(second, name="second", domain=domain_of(G1))
    if (G1.noutputs, G1.ninputs) != (G2.noutputs, G2.ninputs):
        raise DimensionError(
            f"systems of different sizes cannot be compared: {G1.noutputs}×{G1.ninputs} and "
            f"{G2.noutputs}×{G2.ninputs}")
    grid = frequency_grid(G1, G2) if omega is None else np.asarray(omega, dtype=float)
    R1, R2 = frequency_response(G1, grid), frequency_response(G2, grid)
    reference = np.linalg.norm(R1, 2, axis=(1, 2))
    floor = max(float(reference.max()), np.finfo(float).tiny) * 1e-12
    response_error = float(np.max(np.linalg.norm(R1 - R2, 2, axis=(1, 2))
                                  / np.maximum(reference, floor)))
    hinf_error = None
    if is_stable(G1) and is_stable(G2):
        size = hinf_norm(G1).norm
        hinf_error = hinf_norm(G1 - G2).norm / size if size > 0 else hinf_norm(G1 - G2).norm
    dc1, dc2 = _dc_gain(G1), _dc_gain(G2)
    dc_error = None
    if dc1 is not None and dc2 is not None:
        dc_error = float(np.linalg.norm(dc1 - dc2, 2) / max(np.linalg.norm(dc1, 2), 1e-300))
    M1, M2 = minimal_realization(G1), minimal_realization(G2)
    pole_error = _match_error(M1.poles(), M2.poles())
    zero_error = None
    if G1.noutputs == G1.ninputs:
        zero_error = _match_error(_finite(M1.zeros()), _finite(M2.zeros()))
    errors = [response_error, hinf_error, dc_error, pole_error, zero_error]
    equivalent = all(e <= rtol for e in errors if e is not None)
    return SystemComparison(response_error, hinf_error, dc_error, pole_error, zero_error,
                            (M1.nstates, M2.nstates), bool(equivalent), rtol)


def _finite(roots: NDArray) -> NDArray[np.complex128]:
    roots = np.asarray(roots, dtype=complex)
    return roots[np.isfinite(roots)]

