"""Controller reduction: balanced truncation of the stable part, with its bound and its truth.

An H∞/CLTR or LQG/LTR compensator has the order of the plant and its weights.
:func:`reduce_controller` gives one of lower order and says both what theory
guarantees and what was measured:

- K is split into its stable part K_s and the rest K_u (poles on or beyond the
  stability boundary: integrators, unstable modes), by an ordered Schur form and
  a Sylvester equation (:func:`cltr.realization.split_modes`); K_u is kept whole.
- K_s is balanced and truncated (square-root method): with its Hankel singular
  values σ₁ ≥ σ₂ ≥ …, the truncation to r states keeps

      ‖K − K_r‖∞ ≤ 2 (σ_{r+1} + … + σ_n)              (Enns 1984; Glover 1984)

  (each σ counted as often as it repeats, which only loosens the bound).
- The true ‖K − K_r‖∞ is then computed exactly (:func:`cltr.norms.difference_norm`),
  and, given the generalized plant, the loop K_r closes: its internal stability
  and its exact level ‖T_zw‖∞.

A discrete controller is reduced in its w-plane (:func:`cltr.bilinear.z_to_w`),
which preserves the Hankel singular values and every H∞ norm, and mapped back.
The high-gain controllers of the thesis (gains of 10⁸–10¹⁶) are balanced by exact
powers of two before their Gramians are formed (:func:`cltr.realization.balance_states`),
and the reduced controller is checked against the original on a frequency grid.
"""

from __future__ import annotations

from dataclasses import dataclass

import control as ct
import numpy as np
import scipy.linalg as sla
from numpy.typing import NDArray

from cltr.bilinear import w_to_z, z_to_w
from cltr.errors import DimensionError, ParameterError, UnstableSystemError
from cltr.generalized import GeneralizedPlant
from cltr.lti import is_stable
from cltr.norms import BOUNDARY_TOLERANCE, difference_norm, hinf_norm
from cltr.realization import balance_states, split_modes
from cltr.riccati import DATA_ERROR_UNITS, psd_sqrt
from cltr.validation import SystemLike, as_statespace, domain_of, sample_period

__all__ = ["ControllerReduction", "hankel_singular_values", "reduce_controller"]


@dataclass(frozen=True)
class ControllerReduction:
    """A reduced controller, what theory guarantees for it, and what was measured.

    Attributes
    ----------
    controller
        K_r, with the original's signal names.
    original
        K.
    order
        K_r's number of states (the kept unstable part's included).
    kept_states
        States of K's part on or beyond the stability boundary, kept unreduced.
    hankel_singular_values
        Those of K's stable part, largest first (of its w-plane image for a discrete K,
        which has the same ones).
    hankel_upper_ends
        Upper ends of their error bounds (from the Gramians' residuals): each exact
        value lies below its upper end. The bound is formed from them.
    bound
        The a-priori bound 2·Σ_{i>r} σᵢ on ‖K − K_r‖∞, each σᵢ taken at its upper end
        (``hankel_upper_ends``): a bound for the exact Hankel singular values of the
        computed stable part.
    rounding
        ‖K − K_n‖∞, exact, with K_n the same computation kept at full order (the
        split, the balanced realization of the stable part, the bilinear maps of a
        discrete K): the round-off of the computation, which the bound does not
        cover (10⁻¹²–10⁻¹⁰ of K's size on random controllers). An error or a bound
        near it is round-off.
    error
        ‖K − K_r‖∞, computed exactly: at most ``bound`` plus about ``rounding``.
    closed_loop_stable
        Whether K_r stabilizes the generalized plant given (``None`` without one).
    closed_loop_norm
        ‖T_zw‖∞ with K_r in the loop, exact (``None`` without a plant, ``inf``
        where K_r does not stabilize it).
    original_closed_loop_norm
        The same with K.
    """

    controller: ct.StateSpace
    original: ct.StateSpace
    order: int
    kept_states: int
    hankel_singular_values: NDArray[np.float64]
    hankel_upper_ends: NDArray[np.float64]
    bound: float
    rounding: float
    error: float
    closed_loop_stable: bool | None
    closed_loop_norm: float | None
    original_closed_loop_norm: float | None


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


def _balanced_truncation(K: ct.StateSpace, order: int | None
                         ) -> tuple[NDArray, NDArray, ct.StateSpace | None]:
    """Hankel singular values of a stable continuous K, their upper ends, and the truncation.

    Square-root method on the power-of-two balanced realization: Gramians
    P = LₚLₚᵀ, Q = L_qL_qᵀ, L_qᵀLₚ = UΣVᵀ; with T = LₚV₁Σ₁^(−½) and W = L_qU₁Σ₁^(−½)
    (WᵀT = I) the truncation to ``order`` states is (WᵀAT, WᵀB, CT, D). The upper
    ends bound the exact values: σᵢ² = λᵢ(Q^½PQ^½) moves by at most
    ‖Q‖e_P + ‖P‖e_Q + e_Pe_Q (Weyl) for Gramian errors e (:func:`_gramian`, doubled for
    the clipping of the roots to ≥ 0), and the SVD adds n·u·‖L_q‖‖Lₚ‖ to σᵢ.
    """
    A, B, C = balance_states(np.asarray(K.A), np.asarray(K.B), np.asarray(K.C))
    (P, error_p), (Q, error_q) = _gramian(A, B @ B.T), _gramian(A.T, C.T @ C)
    root_p, root_q = psd_sqrt(P), psd_sqrt(Q)
    U, sigma, Vt = np.linalg.svd(root_q.T @ root_p)
    error_p, error_q = 2 * error_p, 2 * error_q
    spread = (np.linalg.norm(Q, 2) * error_p + np.linalg.norm(P, 2) * error_q
              + error_p * error_q)
    svd = len(A) * np.finfo(float).eps * np.linalg.norm(root_q, 2) * np.linalg.norm(root_p, 2)
    upper = np.sqrt((sigma + svd) ** 2 + spread)
    if order is None:
        return sigma, upper, None
    inverse_root = 1.0 / np.sqrt(sigma[:order])
    T = (root_p @ Vt[:order].T) * inverse_root[None, :]
    W = (root_q @ U[:, :order]) * inverse_root[None, :]
    return sigma, upper, ct.ss(W.T @ A @ T, W.T @ B, C @ T, K.D)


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
    return _balanced_truncation(system, None)[0]


def _level(plant: GeneralizedPlant | None, K: ct.StateSpace) -> tuple[bool | None, float | None]:
    """Whether K stabilizes ``plant`` and the exact ‖T_zw‖∞ it reaches (``inf`` if unstable)."""
    if plant is None:
        return None, None
    closed = plant.closed_loop(K)
    if not is_stable(closed):
        return False, float("inf")
    return True, hinf_norm(closed).norm


def _reduced(kept: ct.StateSpace, stable: ct.StateSpace, order: int, original: ct.StateSpace
             ) -> ct.StateSpace:
    """The kept part plus the stable part truncated to ``order`` states, in K's domain."""
    truncated = _balanced_truncation(stable, order)[2]
    total = ct.ss(ct.parallel(kept, truncated)) if kept.nstates else truncated
    if domain_of(original) == "discrete":
        period = sample_period(original)
        total = w_to_z(total, period / 2.0, period)
    return ct.ss(total.A, total.B, total.C, total.D, original.dt,
                 inputs=original.input_labels, outputs=original.output_labels, name=original.name)


def reduce_controller(K: SystemLike, order: int | None = None, *,
                      plant: GeneralizedPlant | None = None, level_within: float = 0.01
                      ) -> ControllerReduction:
    """A lower-order K_r: K's stable part balanced and truncated, its bound and its exact error.

    Parameters
    ----------
    K
        The controller, continuous or discrete (e.g. ``design.controller``).
    order
        K_r's number of states, at least the states of K's part on or beyond the
        stability boundary (kept whole). ``None`` picks the lowest order whose
        loop with ``plant`` is stable and reaches a level within ``level_within``
        of K's.
    plant
        The generalized plant K closes as u = K y
        (:meth:`~cltr.generalized.GeneralizedPlant.closed_loop`); with it the
        reduction reports stability and the level reached.
    level_within
        The relative rise of ‖T_zw‖∞ the automatic order accepts (default 1 %).

    Returns
    -------
    ControllerReduction
        K_r, the Hankel singular values, the bound 2Σ_{i>r}σᵢ, the exact
        ‖K − K_r‖∞ and, with a plant, the loop's stability and level.

    Raises
    ------
    ParameterError
        If ``order`` is outside [kept states, n], or is ``None`` without a plant.

    References
    ----------
    D. F. Enns, Model reduction with balanced realizations: an error bound and a
    frequency weighted generalization, CDC 1984. K. Glover, All optimal Hankel-norm
    approximations of linear multivariable systems and their L∞-error bounds,
    Int. J. Control 39 (1984). Zhou, Doyle and Glover (1996), Theorem 7.9.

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
    system = _continuous(original)
    kept, stable = split_modes(system, _kept_pole)
    sigma, upper = (_balanced_truncation(stable, None)[:2] if stable.nstates
                    else (np.zeros(0), np.zeros(0)))
    orders = range(kept.nstates, original.nstates + 1)
    if order is None and plant is None:
        raise ParameterError("reduce_controller needs an order, or the plant to choose one by "
                             "the level reached")
    if order is not None and order not in orders:
        raise ParameterError(f"order must be between {kept.nstates} (the states of K's part on "
                             f"or beyond the stability boundary, kept whole) and "
                             f"{original.nstates}, got {order}")
    original_level = _level(plant, original)[1]
    for candidate in ([order] if order is not None else orders):
        reduced = (original if candidate == original.nstates
                   else _reduced(kept, stable, candidate - kept.nstates, original))
        stable_loop, level = _level(plant, reduced)
        if order is not None or (stable_loop and level <= original_level * (1 + level_within)):
            break
    bound = 2.0 * float(np.sum(upper[candidate - kept.nstates:]))
    unchanged = reduced is original
    return ControllerReduction(
        controller=reduced, original=original, order=candidate, kept_states=kept.nstates,
        hankel_singular_values=sigma, hankel_upper_ends=upper,
        bound=0.0 if unchanged else bound,
        rounding=0.0 if unchanged else difference_norm(
            original, _reduced(kept, stable, stable.nstates, original)),
        error=0.0 if unchanged else difference_norm(original, reduced),
        closed_loop_stable=stable_loop, closed_loop_norm=level,
        original_closed_loop_norm=original_level)
