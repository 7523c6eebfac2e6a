"""Realization-invariant comparison of two systems: responses, norms, DC gain, poles, zeros."""

from __future__ import annotations

from dataclasses import dataclass

import control as ct
import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.optimize import linear_sum_assignment

from cltr.errors import DimensionError
from cltr.lti import frequency_grid, frequency_response, is_stable
from cltr.norms import hinf_norm
from cltr.realization import minimal_realization
from cltr.validation import SystemLike, as_statespace, domain_of

__all__ = ["SystemComparison", "compare_systems"]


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
