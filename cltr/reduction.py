"""Controller reduction with what theory guarantees and what was measured, both exactly.

An H∞/CLTR or LQG/LTR compensator has the order of the plant and its weights.
:func:`reduce_controller` gives one of lower order by one of four methods:

- ``"balanced"``: K is split into its stable part K_s and the rest K_u (poles on or
  beyond the stability boundary: integrators, unstable modes) by an ordered Schur
  form and a Sylvester equation (:func:`cltr.realization.split_modes`); K_u is kept
  whole and K_s balanced and truncated (square-root method). With K_s's Hankel
  singular values σ₁ ≥ σ₂ ≥ …,

      ‖K − K_r‖∞ ≤ 2 (σ_{r+1} + … + σ_n)            (Enns 1984; Glover 1984).

- ``"hankel"``: the same split, and the stable part's smallest Hankel singular value
  removed by Glover's optimal Hankel-norm approximation, one at a time until r states
  remain (each step's error is an all-pass of that σ), so that

      ‖K − K_r‖∞ ≤ σ_{r+1} + … + σ_n                   (each distinct σ once).

- ``"coprime"``: the normalized left coprime factors K = M̃⁻¹Ñ (always stable, so
  an unstable K needs no split) are balanced and truncated, and K_r = M̃_r⁻¹Ñ_r;
  the same bound holds for ‖[Ñ − Ñ_r, M̃ − M̃_r]‖∞, and K_r stabilizes the plant
  whenever that factor error is below the loop's margin b(G, K)
  (:func:`cltr.loop_shaping.ncf_margin`; McFarlane and Glover 1990, Vinnicombe 2001).
- ``"weighted"``: frequency-weighted balanced truncation of K_s (Enns 1984) with
  the loop's own weights, W_i = (I − P₂₂K)⁻¹P₂₁ before K and W_o = P₁₂(I − KP₂₂)⁻¹
  after it, so that ‖W_o(K − K_r)W_i‖∞ is the first-order change of T_zw. It has
  no a-priori bound; the weighted error is measured.

Every bound uses certified upper ends of the Hankel singular values (from the
Gramians' residuals). The true ‖K − K_r‖∞ is computed exactly
(:func:`cltr.norms.difference_norm`), and, given the generalized plant, the loop
K_r closes: its internal stability and its exact level ‖T_zw‖∞.

A discrete controller is reduced in its w-plane (:func:`cltr.bilinear.z_to_w`),
which preserves Hankel singular values, coprime factors' norms and every H∞ norm,
and mapped back. The high-gain controllers of the thesis (gains of 10⁸–10¹⁶) are
balanced by exact powers of two before their Gramians are formed
(:func:`cltr.realization.balance_states`), and the round-off of the whole
computation is measured on the same computation kept at full order.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, replace
from typing import Literal

import control as ct
import numpy as np
import scipy.linalg as sla
from numpy.typing import NDArray

from cltr.bilinear import w_to_z, z_to_w
from cltr.errors import (
    ConvergenceError,
    DimensionError,
    ParameterError,
    RiccatiError,
    UnstableSystemError,
)
from cltr.generalized import GeneralizedPlant
from cltr.loop_shaping import ncf_margin, normalized_coprime_riccati
from cltr.lti import balanced_frequency_response, frequency_grid, is_stable
from cltr.norms import BOUNDARY_TOLERANCE, cancelled_linf_norm, difference_norm, hinf_norm
from cltr.realization import balance_states, split_modes
from cltr.riccati import DATA_ERROR_UNITS, psd_sqrt
from cltr.validation import SystemLike, as_statespace, domain_of, sample_period

__all__ = ["ControllerReduction", "Method", "checked_difference_norm", "hankel_singular_values",
           "reduce_controller"]

Method = Literal["balanced", "hankel", "coprime", "weighted"]
#: A reduction of one order: K_r (continuous) and the exact value of what the bound is on
#: (None where that is ‖K − K_r‖∞ itself).
Reducer = Callable[[int], tuple[ct.StateSpace, float | None]]


@dataclass(frozen=True)
class ControllerReduction:
    """A reduced controller, what theory guarantees for it, and what was measured.

    Attributes
    ----------
    controller
        K_r, with the original's signal names.
    original
        K.
    method
        ``"balanced"``, ``"hankel"``, ``"coprime"`` or ``"weighted"``.
    order
        K_r's number of states (a kept unstable part's included).
    kept_states
        States of K's part on or beyond the stability boundary, kept unreduced
        (0 for ``"coprime"``).
    hankel_singular_values
        Those of what is truncated (K's stable part, its coprime factors, or the
        weighted ones), largest first; of the w-plane image for a discrete K.
    hankel_upper_ends
        Upper ends of their error bounds (from the Gramians' residuals): each exact
        value lies below its upper end (``"weighted"``: the values themselves).
    bound
        The a-priori bound on ``bounded_error``, from the upper ends: 2·Σ_{i>r} σᵢ,
        or Σ of the distinct σᵢ removed for ``"hankel"`` (``None`` for ``"weighted"``,
        which has none).
    bounded_error
        The exact value of what the bound is on: ‖K − K_r‖∞ (``"balanced"``, ``"hankel"``),
        ‖[Ñ − Ñ_r, M̃ − M̃_r]‖∞ (``"coprime"``), ‖W_o(K − K_r)W_i‖∞ (``"weighted"``).
    error
        ‖K − K_r‖∞, computed exactly (an L∞ norm where K is unstable), and checked
        against the responses on a grid and at K's pole frequencies.
    rounding
        ``bounded_error`` of the same computation kept at full order (the split or
        the factors, the balancing bases, the bilinear maps): the round-off that the
        bound, a theorem of exact arithmetic, does not cover.
    margin
        b(G, K) of the loop with the plant's P₂₂ (:func:`cltr.loop_shaping.ncf_margin`),
        ``None`` without a plant.
    stability_guaranteed
        ``"coprime"`` with a plant: whether the factor error is below b(G, K),
        which proves that K_r stabilizes G; ``None`` otherwise.
    closed_loop_stable
        Whether K_r stabilizes the generalized plant given (``None`` without one).
    closed_loop_norm
        ‖T_zw‖∞ with K_r in the loop, exact (``None`` without a plant, ``inf``
        where K_r does not stabilize it).
    original_closed_loop_norm
        The same with K.
    recovery_error
        ‖T_zw(K_r) − T‖∞, exact, for the ``target`` loop T given (the state-feedback
        loop T_cs an H∞/CLTR compensator recovers); ``None`` without one.
    original_recovery_error
        The same with K.
    """

    controller: ct.StateSpace
    original: ct.StateSpace
    method: str
    order: int
    kept_states: int
    hankel_singular_values: NDArray[np.float64]
    hankel_upper_ends: NDArray[np.float64]
    bound: float | None
    bounded_error: float
    error: float
    rounding: float
    margin: float | None
    stability_guaranteed: bool | None
    closed_loop_stable: bool | None
    closed_loop_norm: float | None
    original_closed_loop_norm: float | None
    recovery_error: float | None
    original_recovery_error: float | None


def _kept_pole(real: float, imag: float) -> bool:
    """A continuous pole on or beyond the stability boundary (to the norms' boundary tolerance)."""
    return not -real > BOUNDARY_TOLERANCE * max(1.0, abs(complex(real, imag)))


def _gramian(A: NDArray, M: NDArray) -> tuple[NDArray, float]:
    """G with AG + GAᵀ + M = 0 (A stable, M ≥ 0), and a bound on its error ‖G − G_exact‖₂.

    The error is L⁻¹ of the residual, and L⁻¹ is a positive map, so
    ‖δG‖₂ ≤ (‖R‖₂ + the residual's own rounding)·‖L⁻¹(I)‖₂: one more solve, as
    for the Riccati solutions (:func:`cltr.riccati.solve_care`).
    """
    G = sla.solve_continuous_lyapunov(A, -M)
    G = (G + G.T) / 2
    residual = float(np.linalg.norm(A @ G + G @ A.T + M, 2))
    rounding = DATA_ERROR_UNITS * np.finfo(float).eps * (
        2 * np.linalg.norm(A, 2) * np.linalg.norm(G, 2) + np.linalg.norm(M, 2))
    sensitivity = float(np.linalg.norm(sla.solve_continuous_lyapunov(A, -np.eye(len(A))), 2))
    return G, (residual + rounding) * sensitivity


@dataclass(frozen=True)
class _SquareRoots:
    """The square-root factors of a pair of Gramians, and the truncations they give.

    With P = LₚLₚᵀ, Q = L_qL_qᵀ and L_qᵀLₚ = UΣVᵀ for the realization (A, B, C, D) in
    which P and Q were solved, ``sigma`` is Σ and ``upper`` bounds it from above.
    """

    system: tuple[NDArray, ...]
    root_p: NDArray
    root_q: NDArray
    U: NDArray
    sigma: NDArray
    Vt: NDArray
    upper: NDArray

    def truncated(self, order: int) -> ct.StateSpace:
        """(WᵀAT, WᵀB, CT, D) with T = LₚV₁Σ₁^(−½), W = L_qU₁Σ₁^(−½) (WᵀT = I).

        At most the states whose σ is not zero to round-off are kept (Σ^(−½) is
        infinite for the others).
        """
        A, B, C, D = self.system
        order = min(order, int(np.sum(self.sigma > len(A) * np.finfo(float).eps
                                      * self.sigma[0])))
        inverse_root = 1.0 / np.sqrt(self.sigma[:order])
        T = (self.root_p @ self.Vt[:order].T) * inverse_root[None, :]
        W = (self.root_q @ self.U[:, :order]) * inverse_root[None, :]
        return ct.ss(W.T @ A @ T, W.T @ B, C @ T, D)

    @property
    def balanced(self) -> ct.StateSpace:
        """The balanced realization of every state whose σ is not zero to round-off."""
        return self.truncated(len(self.sigma))


def _square_roots(system: tuple[NDArray, ...], P: NDArray, Q: NDArray,
                  upper: NDArray | None = None) -> _SquareRoots:
    """The factors of P and Q (:class:`_SquareRoots`); ``upper`` defaults to σ itself."""
    root_p, root_q = psd_sqrt(P), psd_sqrt(Q)
    U, sigma, Vt = np.linalg.svd(root_q.T @ root_p)
    return _SquareRoots(system, root_p, root_q, U, sigma, Vt,
                        sigma if upper is None else upper)


def _certified_hankel(K: ct.StateSpace) -> _SquareRoots:
    """One square-root pass on the power-of-two balanced realization of a stable continuous K.

    The upper ends bound the exact values of *this* realization: σᵢ² = λᵢ(Q^½PQ^½)
    moves by at most ‖Q‖e_P + ‖P‖e_Q + e_Pe_Q (Weyl) for Gramian errors e
    (:func:`_gramian`, doubled for the clipping of the roots to ≥ 0), and the SVD adds
    n·u·‖L_q‖‖Lₚ‖ to σᵢ.
    """
    A, B, C = balance_states(np.asarray(K.A), np.asarray(K.B), np.asarray(K.C))
    (P, error_p), (Q, error_q) = _gramian(A, B @ B.T), _gramian(A.T, C.T @ C)
    roots = _square_roots((A, B, C, np.asarray(K.D)), P, Q)
    error_p, error_q = 2 * error_p, 2 * error_q
    size_p, size_q = np.linalg.norm(P, 2), np.linalg.norm(Q, 2)
    spread = size_q * error_p + size_p * error_q + error_p * error_q
    svd = len(A) * np.finfo(float).eps * np.sqrt(size_p * size_q)
    return replace(roots, upper=np.sqrt((roots.sigma + svd) ** 2 + spread))


def _balanced_form(K: ct.StateSpace) -> _SquareRoots:
    """The Hankel singular values of a stable continuous K, their upper ends, its truncations.

    Two square-root passes. The first gives a balanced realization K_b, whose own
    Gramians are then well conditioned: the Hankel singular values of a high-gain
    controller's small modes, lost to ~3 % in the first pass (the section-4.3
    H∞/CLTR compensator's σ₄), come out of the second to ~10⁻⁹. The upper ends are
    the second pass's (:func:`_certified_hankel`) plus ‖K − K_b‖∞, computed exactly,
    since |σᵢ(K) − σᵢ(K_b)| ≤ ‖K − K_b‖_H ≤ ‖K − K_b‖∞. The truncations are those
    of K_b.
    """
    balanced = _certified_hankel(K).balanced
    second = _certified_hankel(balanced)
    moved = difference_norm(K, balanced)
    # Modes the first pass found to have σ ≈ 0 are not in K_b: their σ(K) is at most the move.
    dropped = K.nstates - balanced.nstates
    return replace(second, sigma=np.concatenate([second.sigma, np.zeros(dropped)]),
                   upper=np.concatenate([second.upper + moved, np.full(dropped, moved)]))


def _weighted_truncation(K: ct.StateSpace, weights: tuple[ct.StateSpace, ct.StateSpace]
                         ) -> _SquareRoots:
    """Enns's frequency-weighted balancing of a stable continuous K (its σ are the weighted ones).

    P is the leading block of the controllability Gramian of K·W_i, Q that of the
    observability Gramian of W_o·K (each solved with the weight's states).
    """
    A, B, C = balance_states(np.asarray(K.A), np.asarray(K.B), np.asarray(K.C))
    n, (Wi, Wo) = A.shape[0], weights
    Ai, Bi, Ci, Di = (np.asarray(part) for part in (Wi.A, Wi.B, Wi.C, Wi.D))
    Ao, Bo, Co, Do = (np.asarray(part) for part in (Wo.A, Wo.B, Wo.C, Wo.D))
    A_in = np.block([[A, B @ Ci], [np.zeros((len(Ai), n)), Ai]])
    B_in = np.vstack([B @ Di, Bi])
    A_out = np.block([[A, np.zeros((n, len(Ao)))], [Bo @ C, Ao]])
    C_out = np.hstack([Do @ C, Co])
    P = sla.solve_continuous_lyapunov(A_in, -B_in @ B_in.T)[:n, :n]
    Q = sla.solve_continuous_lyapunov(A_out.T, -C_out.T @ C_out)[:n, :n]
    return _square_roots((A, B, C, np.asarray(K.D)), (P + P.T) / 2, (Q + Q.T) / 2)


#: Hankel singular values within this relative distance of each other count as one
#: repeated value (a symmetric or decoupled system's; computed, they agree to ~1e-9).
REPEATED_RTOL = 1e-7


def _repeated_tail(sigma: NDArray) -> int:
    """How many of the smallest σ equal the last one, to ``REPEATED_RTOL`` of it."""
    return int(np.sum(np.abs(sigma - sigma[-1]) <= REPEATED_RTOL * sigma[-1]))


def _distinct(values: NDArray, sigma: NDArray) -> NDArray:
    """``values`` with one entry per repeated value of ``sigma`` (sorted, largest first)."""
    first = np.concatenate([[True], np.abs(np.diff(sigma)) > REPEATED_RTOL * sigma[1:]])
    return values[first]


def _all_pass_step(balanced: ct.StateSpace, sigma: NDArray, count: int) -> ct.StateSpace:
    """Glover's optimal Hankel-norm approximation of degree n − ``count``: the smallest σ removed.

    For a balanced (A, B, C, D) with Gramians Σ = diag(Σ₁, σI), made square by zero
    rows or columns, and a unitary U with B₂ = −C₂ᵀU:
    Â = Γ⁻¹(σ²A₁₁ᵀ + Σ₁A₁₁Σ₁ − σC₁ᵀUB₁ᵀ), B̂ = Γ⁻¹(Σ₁B₁ + σC₁ᵀU), Ĉ = C₁Σ₁ + σUB₁ᵀ,
    D̂ = D − σU, Γ = Σ₁² − σ²I. Removing the smallest σ leaves no unstable part, and
    G − Ĝ is σ times an all-pass: ‖G − Ĝ‖∞ = σ (Zhou, Doyle and Glover 1996, Theorem 8.6).
    """
    A, B, C, D = (np.asarray(part) for part in (balanced.A, balanced.B, balanced.C, balanced.D))
    (p, m), keep = D.shape, A.shape[0] - count
    size = max(p, m)
    B = np.hstack([B, np.zeros((len(A), size - m))])
    C = np.vstack([C, np.zeros((size - p, len(A)))])
    D = np.pad(D, ((0, size - p), (0, size - m)))
    level, kept = float(np.mean(sigma[keep:])), sigma[:keep]
    A11, B1, C1, B2, C2 = A[:keep, :keep], B[:keep], C[:, :keep], B[keep:], C[:, keep:]
    # B₂B₂ᵀ = C₂ᵀC₂ (balanced), so C₂ᵀ = WSV₁ᵀ and B₂ = −WSV₂ᵀ; U = V₁V₂ᵀ + V₁⊥V₂⊥ᵀ.
    W, S, V1t = np.linalg.svd(C2.T, full_matrices=False)
    rank = int(np.sum(S > size * np.finfo(float).eps * max(S.max(initial=0.0), 1.0)))
    V1 = V1t[:rank].T
    V2 = -(B2.T @ W[:, :rank]) / S[:rank]
    U = V1 @ V2.T + sla.null_space(V1.T) @ sla.null_space(V2.T).T
    gamma = kept**2 - level**2
    A_hat = (level**2 * A11.T + kept[:, None] * A11 * kept[None, :]
             - level * C1.T @ U @ B1.T) / gamma[:, None]
    B_hat = (kept[:, None] * B1 + level * C1.T @ U) / gamma[:, None]
    C_hat = C1 * kept[None, :] + level * U @ B1.T
    return ct.ss(A_hat, B_hat[:, :m], C_hat[:p], (D - level * U)[:p, :m])


def _hankel_reduction(form: _SquareRoots, order: int) -> ct.StateSpace:
    """A stable K reduced to ``order`` states by removing its smallest σ, repeatedly.

    ``form`` is K's balanced form (:func:`_balanced_form`). Each step is
    :func:`_all_pass_step` on a balanced realization of the current system, whose
    Hankel singular values are the remaining ones of K; so ‖K − K_r‖∞ ≤ Σ of the
    distinct σᵢ removed (Glover 1984, Theorem 9.7's argument).
    """
    roots = form
    while True:
        balanced = roots.balanced
        if balanced.nstates <= order:        # what remains (states with σ ≈ 0 dropped)
            return balanced
        sigma = roots.sigma[:balanced.nstates]
        count = _repeated_tail(sigma)
        if balanced.nstates - count < order:
            raise ParameterError(
                f"order {order} would split the repeated Hankel singular value "
                f"{sigma[-1]:.6g} (multiplicity {count}): ask {balanced.nstates - count} or "
                f"{balanced.nstates} states")
        current = _all_pass_step(balanced, sigma, count)
        if current.nstates <= order:
            return current
        roots = _certified_hankel(_certified_hankel(current).balanced)


def _left_coprime_factors(K: ct.StateSpace) -> ct.StateSpace:
    """[Ñ M̃], the normalized left coprime factors of K = M̃⁻¹Ñ (a stable system).

    With Z of the filter equation (:func:`cltr.loop_shaping.normalized_coprime_riccati`
    on the dual), R = I + DDᵀ and H = −(ZCᵀ + BDᵀ)R⁻¹:
    [Ñ M̃] = R^(−½)[C | D  I] on (A + HC, [B + HD  H]).
    """
    A, B, C = balance_states(np.asarray(K.A), np.asarray(K.B), np.asarray(K.C))
    D = np.asarray(K.D)
    R = np.eye(C.shape[0]) + D @ D.T
    try:
        Z = normalized_coprime_riccati(A.T, C.T, B.T, D.T).X
    except RiccatiError as exc:
        raise type(exc)(f"the normalized coprime factors of K cannot be formed: {exc}") from exc
    H = -np.linalg.solve(R, C @ Z + D @ B.T).T
    scale = np.linalg.inv(psd_sqrt(R))
    return ct.ss(A + H @ C, np.hstack([B + H @ D, H]), scale @ C,
                 scale @ np.hstack([D, np.eye(C.shape[0])]))


def _from_left_factors(factors: ct.StateSpace, inputs: int) -> ct.StateSpace:
    """K = M̃⁻¹Ñ from [Ñ M̃] (Ñ has ``inputs`` columns).

    (A − B_MD_M⁻¹C, B_N − B_MD_M⁻¹D_N, D_M⁻¹C, D_M⁻¹D_N).
    """
    A, B, C, D = (np.asarray(part) for part in (factors.A, factors.B, factors.C, factors.D))
    B_n, B_m, D_n, D_m = B[:, :inputs], B[:, inputs:], D[:, :inputs], D[:, inputs:]
    gain = np.linalg.solve(D_m, np.hstack([C, D_n]))
    return ct.ss(A - B_m @ gain[:, :A.shape[0]], B_n - B_m @ gain[:, A.shape[0]:],
                 gain[:, :A.shape[0]], gain[:, A.shape[0]:])


def _continuous(K: ct.StateSpace) -> ct.StateSpace:
    """K itself, or a discrete K's w-plane image (α = T/2)."""
    return z_to_w(K) if domain_of(K) == "discrete" else K


def hankel_singular_values(K: SystemLike) -> NDArray[np.float64]:
    """The Hankel singular values of a stable system, largest first (exact balancing, no grid).

    Raises
    ------
    UnstableSystemError
        If K has a pole on or beyond the stability boundary.

    Examples
    --------
    >>> hankel_singular_values(ct.tf([1.0], [1.0, 1.0])).round(6)     # 1/(s + 1): 1/2
    array([0.5])
    """
    system = _continuous(as_statespace(K, name="K"))
    if not is_stable(system):
        raise UnstableSystemError("Hankel singular values are defined for stable systems; "
                                  "reduce_controller keeps an unstable part whole")
    return _balanced_form(system).sigma


def _level(plant: GeneralizedPlant | None, K: ct.StateSpace) -> tuple[bool | None, float | None]:
    """Whether K stabilizes ``plant`` and the exact ‖T_zw‖∞ it reaches (``inf`` if unstable)."""
    if plant is None:
        return None, None
    closed = plant.closed_loop(K)
    if not is_stable(closed):
        return False, float("inf")
    return True, hinf_norm(closed).norm


def _loop_parts(plant: GeneralizedPlant) -> dict[str, ct.StateSpace]:
    """P₂₂ (u → y), P₂₁ (w → y) and P₁₂ (u → z) of the generalized plant."""
    P = plant
    return {"P22": ct.ss(P.A, P.B2, P.C2, P.D22, P.dt or 0),
            "P21": ct.ss(P.A, P.B1, P.C2, P.D21, P.dt or 0),
            "P12": ct.ss(P.A, P.B2, P.C1, P.D12, P.dt or 0)}


def _loop_weights(plant: GeneralizedPlant, K: ct.StateSpace) -> tuple[ct.StateSpace, ...]:
    """W_i = (I − P₂₂K)⁻¹P₂₁ and W_o = P₁₂(I − KP₂₂)⁻¹ of the loop u = Ky, continuous."""
    parts = _loop_parts(plant)
    P22 = parts["P22"]

    def identity(size: int) -> ct.StateSpace:
        return ct.ss(np.zeros((0, 0)), np.zeros((0, size)), np.zeros((size, 0)), np.eye(size),
                     P22.dt)

    inner = ct.ss(ct.feedback(identity(P22.noutputs), P22 * K, sign=+1) * parts["P21"])
    outer = ct.ss(parts["P12"] * ct.feedback(identity(P22.ninputs), K * P22, sign=+1))
    return _continuous(inner), _continuous(outer)


def _reducer(system: ct.StateSpace, method: str, weights: tuple[ct.StateSpace, ...] | None
             ) -> tuple[int, NDArray, NDArray, Reducer, int]:
    """The kept states, σ, their upper ends, K_r of an order (continuous), and the full order.

    What every order shares (the split, the balanced form) is computed once here.
    """
    if method == "coprime":
        factors = _left_coprime_factors(system)
        form = _balanced_form(factors)

        def by_factors(order: int) -> tuple[ct.StateSpace, float | None]:
            reduced = form.truncated(order)
            return (_from_left_factors(reduced, system.ninputs),
                    difference_norm(factors, reduced))
        return 0, form.sigma, form.upper, by_factors, system.nstates
    kept, stable = split_modes(system, _kept_pole)
    form: _SquareRoots | None = None
    if stable.nstates:
        form = (_weighted_truncation(stable, weights) if method == "weighted"
                else _balanced_form(stable))
    sigma, upper = (form.sigma, form.upper) if form is not None else (np.zeros(0), np.zeros(0))

    def truncate(order: int) -> ct.StateSpace:
        if form is None:
            return stable
        return _hankel_reduction(form, order) if method == "hankel" else form.truncated(order)

    def by_parts(order: int) -> tuple[ct.StateSpace, float | None]:
        truncated = truncate(order - kept.nstates)
        return (ct.ss(ct.parallel(kept, truncated)) if kept.nstates else truncated), None
    return kept.nstates, sigma, upper, by_parts, system.nstates


def _bound(method: str, sigma: NDArray, upper: NDArray, order: int, unchanged: bool
           ) -> float | None:
    """2Σ_{i>r} σᵢ (truncations), Σ of the distinct σᵢ removed (``"hankel"``), or None."""
    if method == "weighted":
        return None
    if unchanged:
        return 0.0
    if method == "hankel":
        return float(np.sum(_distinct(upper[order:], sigma[order:])))
    return 2.0 * float(np.sum(upper[order:]))


def _in_domain(reduced: ct.StateSpace, original: ct.StateSpace) -> ct.StateSpace:
    """A continuous K_r in K's domain (the w-plane mapped back), with K's signal names."""
    if domain_of(original) == "discrete":
        period = sample_period(original)
        reduced = w_to_z(reduced, period / 2.0, period)
    return ct.ss(reduced.A, reduced.B, reduced.C, reduced.D, original.dt,
                 inputs=original.input_labels, outputs=original.output_labels, name=original.name)


def _measured(method: str, original: ct.StateSpace, reduced: ct.StateSpace,
              factor_error: float | None, weights: tuple[ct.StateSpace, ...] | None) -> float:
    """The exact value of what the method's bound is on."""
    if method == "coprime":
        return float(factor_error)
    if method == "weighted":
        difference = ct.ss(ct.parallel(_continuous(original), -_continuous(reduced)))
        return cancelled_linf_norm(ct.ss(weights[1] * difference * weights[0]))
    return difference_norm(original, reduced)


#: How far a grid value of σ̄(K − K_r) may exceed the exact norm before the norm is taken
#: to have failed: relatively, and as a floor relative to K's largest response. Both
#: difference responses of K's size, and a kept unstable part cancels only to the split's
#: round-off: on random controllers they differed by up to 8e-7 relatively (an error of
#: 2e-3 beside an unstable part) and 2.1e-11 of max|K| (errors at the round-off floor).
#: The failures the check exists for were 0.2 % and 23 % (before two fixes of the norms).
GRID_RTOL, GRID_FLOOR = 1e-5, 1e-9


def checked_difference_norm(original: SystemLike, reduced: SystemLike) -> float:
    """‖K − K_r‖∞, exact, checked against σ̄(K − K_r) on a grid and at K's pole frequencies.

    For any two controllers of the same domain (e.g. one reduced by another tool).

    Both responses are evaluated on their power-of-two balanced realizations (the
    high-gain compensators of the thesis lose digits otherwise). A grid value above
    the exact norm, beyond ``GRID_RTOL`` and ``GRID_FLOOR``, means the norm
    computation failed: it raises instead of reporting a wrong error.

    Raises
    ------
    ConvergenceError
        If the exact norm and the grid disagree beyond round-off (undecided).
    TimeDomainError
        If the two controllers are not of the same time domain.

    Examples
    --------
    >>> K = ct.tf([1.0], [1.0, 1.0])
    >>> round(checked_difference_norm(K, ct.tf([1.0], [1.0, 2.0])), 6)     # at ω = 0
    0.5
    """
    original = as_statespace(original, name="K")
    reduced = as_statespace(reduced, name="K_r", domain=domain_of(original))
    error = difference_norm(original, reduced)
    omega = frequency_grid(original, reduced)
    poles = original.poles()
    if domain_of(original) == "discrete":
        poles = np.log(poles[np.abs(poles) > 0].astype(complex)) / sample_period(original)
    omega = np.unique(np.concatenate([omega, np.abs(poles.imag[poles.imag > 0]),
                                      np.abs(poles[np.abs(poles) > 0])]))
    if domain_of(original) == "discrete":
        omega = omega[omega < np.pi / sample_period(original)]
    response = balanced_frequency_response(original, omega)
    gap = np.linalg.svd(response - balanced_frequency_response(reduced, omega),
                        compute_uv=False)[:, 0]
    floor = GRID_FLOOR * float(np.abs(response).max(initial=0.0))
    if gap.max(initial=0.0) > error * (1 + GRID_RTOL) + floor:
        raise ConvergenceError(
            f"‖K − K_r‖∞ was computed as {error:.6g}, but the responses differ by "
            f"{gap.max():.6g} at {omega[int(np.argmax(gap))]:.6g} rad/s: the norm computation "
            "failed on this difference (undecided)")
    return error


def _recovery_error(plant: GeneralizedPlant | None, K: ct.StateSpace,
                    target: ct.StateSpace | None) -> float | None:
    """‖T_zw(K) − T‖∞ of the loop K closes and the target loop, exact (``None`` without one)."""
    if plant is None or target is None:
        return None
    return difference_norm(plant.closed_loop(K), target)


def reduce_controller(K: SystemLike, order: int | None = None, *, method: Method = "balanced",
                      plant: GeneralizedPlant | None = None, level_within: float = 0.01,
                      target: SystemLike | None = None) -> ControllerReduction:
    """A lower-order K_r with its a-priori bound, its exact errors and, given P, its loop.

    Parameters
    ----------
    K
        The controller, continuous or discrete (e.g. ``design.controller``).
    order
        K_r's number of states, at most (states whose Hankel singular value is zero
        to round-off are removed in any case); for every method but ``"coprime"`` at
        least the states of K's part on or beyond the stability boundary, kept whole.
        ``None`` picks the lowest order whose loop with ``plant`` is stable and
        reaches a level within ``level_within`` of K's.
    method
        ``"balanced"`` (default), ``"hankel"``, ``"coprime"`` or ``"weighted"`` (needs
        ``plant``); see the module docstring.
    plant
        The generalized plant K closes as u = K y
        (:meth:`~cltr.generalized.GeneralizedPlant.closed_loop`); with it the
        reduction reports b(G, K), stability and the level reached.
    level_within
        The relative rise of ‖T_zw‖∞ the automatic order accepts (default 1 %).
    target
        A loop the controller is meant to recover, e.g. ``design.state_feedback_loop``
        (T_cs of an H∞/CLTR design); with ``plant``, the recovery error of K and K_r.

    Returns
    -------
    ControllerReduction
        K_r, the Hankel singular values, the bound, the exact errors, the
        computation's round-off and, with a plant, the loop's margin, stability and
        level.

    Raises
    ------
    ParameterError
        If ``order`` is out of range, ``order`` is ``None`` without a plant, the
        method is unknown, or ``"weighted"`` is asked without a plant.
    DimensionError
        If ``plant`` is not a :class:`~cltr.generalized.GeneralizedPlant`.
    ConvergenceError
        If the exact error falls below a grid value of the responses' difference
        (the norm computation failed; undecided rather than wrong).
    RiccatiError
        ``"coprime"``: if the Riccati equation of K's normalized coprime factors has
        no verified solution (undecided, e.g. for gains of 10¹⁵ whose Hamiltonian
        eigenvalues lie within round-off of the axis).

    References
    ----------
    D. F. Enns, Model reduction with balanced realizations: an error bound and a
    frequency weighted generalization, CDC 1984. K. Glover, All optimal Hankel-norm
    approximations of linear multivariable systems and their L∞-error bounds,
    Int. J. Control 39 (1984). Zhou, Doyle and Glover (1996), Theorem 7.9 and
    section 19.2; McFarlane and Glover (1990), section 6.

    Examples
    --------
    >>> K = ct.ss(ct.tf([1.0], [1.0, 1.0]) + ct.tf([1e-3], [1.0, 10.0]))
    >>> reduced = reduce_controller(K, 1)
    >>> reduced.order, f"bound {reduced.bound:.4e}, error {reduced.error:.4e}"  # tight at ω = 0
    (1, 'bound 6.6940e-05, error 6.6940e-05')
    """
    original = as_statespace(K, name="K")
    if plant is not None and not isinstance(plant, GeneralizedPlant):
        raise DimensionError("plant must be a GeneralizedPlant (the loop K closes as u = K y)")
    if method not in ("balanced", "hankel", "coprime", "weighted"):
        raise ParameterError("method must be 'balanced', 'hankel', 'coprime' or 'weighted', got "
                             f"{method!r}")
    if target is not None:
        if plant is None:
            raise ParameterError("a target loop needs the plant whose loop it is compared with")
        target = as_statespace(target, name="target", domain=domain_of(original))
    if plant is None and (order is None or method == "weighted"):
        raise ParameterError("reduce_controller needs the plant to choose the order by the level "
                             "reached, and for the loop's weights of method='weighted'")
    weights = _loop_weights(plant, original) if method == "weighted" else None
    kept, sigma, upper, reduce, full = _reducer(_continuous(original), method, weights)
    if order is not None and order not in range(kept, full + 1):
        raise ParameterError(f"order must be between {kept} (the states of K's part on or beyond "
                             f"the stability boundary, kept whole) and {full}, got {order}")
    original_level = _level(plant, original)[1]
    for candidate in ([order] if order is not None else range(kept, full + 1)):
        try:
            reduced, factor_error = ((original, 0.0) if candidate == full else reduce(candidate))
        except ParameterError:
            if order is not None:
                raise
            continue                         # an order that splits a repeated σ ("hankel")
        reduced = reduced if candidate == full else _in_domain(reduced, original)
        stable_loop, level = _level(plant, reduced)
        if order is not None or (stable_loop and level <= original_level * (1 + level_within)):
            break
    unchanged = reduced is original
    bounded, rounding, error = 0.0, 0.0, 0.0
    if not unchanged:
        error = checked_difference_norm(original, reduced)
        bounded = (error if method in ("balanced", "hankel")
                   else _measured(method, original, reduced, factor_error, weights))
        full_order, full_factor_error = reduce(full)
        rounding = _measured(method, original, _in_domain(full_order, original),
                             full_factor_error, weights)
    margin = None if plant is None else ncf_margin(_loop_parts(plant)["P22"], -original).margin
    return ControllerReduction(
        controller=reduced, original=original, method=method, order=reduced.nstates,
        kept_states=kept, hankel_singular_values=sigma, hankel_upper_ends=upper,
        bound=_bound(method, sigma, upper, candidate - kept, unchanged),
        bounded_error=bounded, error=error,
        rounding=rounding,
        margin=margin,
        stability_guaranteed=(None if method != "coprime" or plant is None
                              else bool(bounded < margin)),
        closed_loop_stable=stable_loop, closed_loop_norm=level,
        original_closed_loop_norm=original_level,
        recovery_error=_recovery_error(plant, reduced, target),
        original_recovery_error=_recovery_error(plant, original, target))
