"""Realizations: exact diagonal state balancing and minimal realization (no slycot)."""

from __future__ import annotations

import control as ct
import numpy as np
from numpy.typing import NDArray

from cltr.validation import SystemLike, as_statespace

__all__ = ["balance_states", "balancing_factors", "minimal_realization"]


def balancing_factors(A: NDArray, B: NDArray, C: NDArray, sweeps: int = 60) -> NDArray:
    """The diagonal T = diag(t) (powers of two) that balances the states of (A, B, C).

    Osborne's iteration on the system matrix [[A, B], [C, 0]] with the scaling
    restricted to the states: in x = T x̃ the realization becomes
    (T⁻¹AT, T⁻¹B, CT), whose rows and columns have balanced norms.

    Examples
    --------
    >>> balancing_factors(np.array([[-1.0]]), np.array([[1e8]]), np.array([[1e-8]]))
    array([1.34217728e+08])
    """
    A, B, C = A.copy(), B.copy(), C.copy()
    total = np.zeros(A.shape[0])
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
        total += exponent
    return 2.0 ** total


def balance_states(A: NDArray, B: NDArray, C: NDArray, sweeps: int = 60
                   ) -> tuple[NDArray, NDArray, NDArray]:
    """Diagonal state scaling (A, B, C) → (T⁻¹AT, T⁻¹B, CT) that balances rows and columns.

    T is :func:`balancing_factors`: the scaling is restricted to the states
    (inputs and outputs keep their units, so the transfer function is unchanged)
    and made of powers of two (so the scaling itself is exact). The high-gain
    compensators of the thesis (gains of 10⁸–10¹⁰) otherwise give Hamiltonians of
    norm 10¹⁸ whose imaginary eigenvalues are lost in round-off.

    Examples
    --------
    >>> A, B, C = balance_states(np.array([[-1.0]]), np.array([[1e8]]), np.array([[1e-8]]))
    >>> round(float(B[0, 0]), 3), round(float(C[0, 0]), 3)      # scaled by 2⁻²⁷ and 2²⁷
    (0.745, 1.342)
    """
    t = balancing_factors(A, B, C, sweeps)
    return A * t[None, :] / t[:, None], B / t[:, None], C * t[None, :]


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
