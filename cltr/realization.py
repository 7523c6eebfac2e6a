"""Realizations: exact diagonal state balancing and minimal realization (no slycot)."""

from __future__ import annotations

from collections.abc import Callable

import control as ct
import numpy as np
import scipy.linalg as sla
from numpy.typing import NDArray

from cltr.validation import SystemLike, as_statespace, is_numerically_singular

__all__ = ["balance_states", "balanced", "balancing_factors", "minimal_realization", "split_modes"]


def balancing_factors(A: NDArray, B: NDArray, C: NDArray, sweeps: int = 60) -> NDArray:
    """The diagonal T = diag(t) (powers of two) that balances the states of (A, B, C).

    Osborne's iteration on the system matrix [[A, B], [C, 0]] with the scaling
    restricted to the states: in x = T x̃ the realization becomes
    (T⁻¹AT, T⁻¹B, CT), whose rows and columns have balanced norms.

    Examples
    --------
    >>> balancing_factors(np.array([[-1.0]]), np.array([[1e8]]), np.array([[1e-8]]))
    array([67108864.])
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
        # iteration), but only where that reduces its row plus column norm by 5 %
        # (LAPACK's xGEBAL criterion): without it the simultaneous updates can
        # oscillate between two powers of two and never stop.
        exponent = np.zeros_like(columns)
        exponent[usable] = np.round(0.5 * np.log2(rows[usable] / columns[usable]))
        factor = 2.0 ** exponent
        worthwhile = columns * factor + rows / factor < 0.95 * (columns + rows)
        exponent[~worthwhile] = 0.0
        if not np.any(exponent):
            break
        # Steps of two or more powers are halved: the full simultaneous steps of coupled
        # states can overshoot each other forever (the hydraulic H∞/CLTR loop cycled
        # between two scalings for all 60 sweeps); halved, they settle in a few sweeps.
        exponent = np.where(np.abs(exponent) >= 2.0, np.trunc(exponent / 2.0), exponent)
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
    >>> round(float(B[0, 0]), 3), round(float(C[0, 0]), 3)      # scaled by 2⁻²⁶ and 2²⁶
    (1.49, 0.671)
    """
    t = balancing_factors(A, B, C, sweeps)
    return A * t[None, :] / t[:, None], B / t[:, None], C * t[None, :]


def balanced(sys: SystemLike) -> ct.StateSpace:
    """``sys`` on its power-of-two balanced realization (:func:`balance_states`), same dt.

    The same transfer function, exactly; evaluate a high-gain compensator's
    response, poles or zeros on it (the zeros of the section-4.2 LQG/LTR
    compensator, K_f ≈ 10⁹, moved by 3·10⁻⁸ between BLAS kernels on the design
    formula's realization and by 6·10⁻¹⁰ on this one).

    Examples
    --------
    >>> K = balanced(ct.ss([[-1.0]], [[1e8]], [[1e-8]], [[0.0]]))
    >>> round(float(K.B[0, 0]), 3), float(K.dcgain())
    (1.49, 1.0)
    """
    G = as_statespace(sys, name="sys")
    if not G.nstates:
        return G
    return ct.ss(*balance_states(G.A, G.B, G.C), G.D, G.dt)


#: Largest change of the frequency response, relative to its size, that a reduction
#: may make (or 10³ times the rank tolerance asked for, if larger: a rank decision at
#: rtol perturbs the system by about rtol times its conditioning); a reduction that
#: changes the system more is refused.
RESPONSE_RTOL = 1e-6


def minimal_realization(sys: SystemLike, rtol: float = 1e-9) -> ct.StateSpace:
    """Remove uncontrollable and unobservable states by orthogonal staircase reductions.

    The states are balanced first (:func:`balance_states`, exact), then a rank
    decision counts a singular value as zero below ``rtol`` times the norm of
    [A B; C 0]. The result is checked against the input: their
    frequency responses must agree to max(``RESPONSE_RTOL`` = 10⁻⁶, 10³·``rtol``)
    at the frequencies
    of every pole and on a grid spanning them. A reduction that fails the check
    (a high-gain controller whose states a relative rank test would discard) is
    retried with tolerances 10³ and 10⁶ times tighter, and if it still fails the
    system is returned with all its states: a minimal realization never changes
    the system. Works without slycot.

    Examples
    --------
    >>> G = ([[-1.0, 0.0], [0.0, -2.0]], [[1.0], [0.0]], [[1.0, 1.0]], [[0.0]])
    >>> minimal_realization(G).nstates
    1
    """
    G = as_statespace(sys, name="sys")
    if G.nstates == 0:
        return G
    A0, B0, C0 = balance_states(G.A, G.B, G.C)
    points = _check_points(G)
    scale = np.linalg.norm(np.block([[A0, B0], [C0, np.zeros((C0.shape[0], B0.shape[1]))]]), 2)
    for tolerance in (rtol, rtol * 1e-3, rtol * 1e-6):
        V = _reachable_basis(A0, B0, tolerance, scale)
        A, B, C = V.T @ A0 @ V, V.T @ B0, C0 @ V
        W = _reachable_basis(A.T, C.T, tolerance, scale)
        A, B, C = W.T @ A @ W, W.T @ B, C @ W
        if A.shape[0] == G.nstates:
            break                        # nothing to remove: keep the given realization
        if _same_response((G.A, G.B, G.C, G.D), (A, B, C, G.D), points,
                          max(RESPONSE_RTOL, 1e3 * rtol)):
            return ct.ss(A, B, C, G.D, G.dt)
    return ct.ss(G.A, G.B, G.C, G.D, G.dt)


def _check_points(G: ct.StateSpace) -> NDArray[np.complex128]:
    """Points of the stability boundary (s = jω or z = e^{jωT}) where a reduction is checked.

    The frequencies of every pole (|λ| and |Im λ|, or the angle of z), and a
    logarithmic grid two decades beyond them.
    """
    poles = G.poles()
    if ct.isdtime(G, strict=True):
        angles = np.abs(np.angle(poles[np.abs(poles) > 0]))
        points = np.exp(1j * np.concatenate([angles, np.linspace(0.0, np.pi, 41)]))
    else:
        magnitudes = np.concatenate([np.abs(poles), np.abs(poles.imag)])
        positive = magnitudes[magnitudes > 0]
        low, high = (positive.min(), positive.max()) if positive.size else (1.0, 1.0)
        grid = np.logspace(np.log10(low) - 2, np.log10(high) + 2, 41)
        points = 1j * np.concatenate([[0.0], magnitudes, grid])
    # Points on top of a pole (an integrator, a cancelled Jordan block at z = 1) say
    # nothing about the transfer function: there the realization's round-off dominates.
    if poles.size:
        distance = np.min(np.abs(points[:, None] - poles[None, :]), axis=1)
        points = points[distance > 1e-6 * np.maximum(1.0, np.abs(points))]
    return points


def _same_response(first: tuple[NDArray, ...], second: tuple[NDArray, ...],
                   points: NDArray[np.complex128], rtol: float) -> bool:
    """Whether two realizations agree to ``rtol`` wherever both can be evaluated."""
    values = []
    for point in points:
        pair = [_evaluate(*system, point) for system in (first, second)]
        if pair[0] is not None and pair[1] is not None:
            values.append(pair)
    if not values:
        return False
    floor = 1e-12 * max(float(np.linalg.norm(v[0], 2)) for v in values)
    return all(float(np.linalg.norm(a - b, 2)) <= rtol * max(
        float(np.linalg.norm(a, 2)), floor) for a, b in values)


def _evaluate(A: NDArray, B: NDArray, C: NDArray, D: NDArray, point: complex) -> NDArray | None:
    """C(pI − A)⁻¹B + D, or ``None`` where pI − A is numerically singular (a pole)."""
    if A.shape[0] == 0:
        return D.astype(complex)
    shifted = point * np.eye(A.shape[0]) - A
    if is_numerically_singular(shifted):
        return None
    return C @ np.linalg.solve(shifted, B) + D


def _reachable_basis(A: NDArray, B: NDArray, rtol: float, scale: float) -> NDArray:
    """Orthonormal basis of the reachable subspace of (A, B).

    Block Krylov iteration with re-orthogonalization and SVD rank decisions: a
    singular value counts as zero below ``rtol`` · ``scale``, the scale of the
    whole system (a reduced part whose [A B] is itself round-off must not set it).
    """
    n = A.shape[0]
    scale = max(scale, np.finfo(float).tiny)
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


def split_modes(system: ct.StateSpace, selected: Callable[[float, float], bool]
                ) -> tuple[ct.StateSpace, ct.StateSpace]:
    """``system`` = first + second, the poles ``selected`` (by real and imaginary part) in first.

    An ordered real Schur form of the balanced realization (:func:`balance_states`)
    puts the selected modes first and a Sylvester equation A₁₁X − XA₂₂ + A₁₂ = 0
    decouples them from the rest (the additive, or modal, decomposition). ``first``
    has no direct term; ``second`` keeps D.
    Fails (scipy's LinAlgError) only where a selected and an unselected pole coincide.

    Examples
    --------
    >>> G = ct.ss(ct.tf([1.0], [1.0, -1.0]) + ct.tf([2.0], [1.0, 1.0]))
    >>> unstable, stable = split_modes(G, lambda real, imag: real >= 0)
    >>> unstable.poles().round(6), round(float(stable.dcgain()), 6)
    (array([1.+0.j]), 2.0)
    """
    # On the power-of-two balanced realization (an exact similarity): the Schur form is
    # backward stable relative to ‖A‖, and a compensator of gains 10¹⁰ realized as a
    # product has ‖A‖ ≈ 9·10¹⁰ with poles of 500, which the unbalanced split moved by 10².
    A, B, C = balance_states(np.asarray(system.A, dtype=float), np.asarray(system.B, dtype=float),
                             np.asarray(system.C, dtype=float))
    schur, Z, count = sla.schur(A, output="real", sort=selected)
    B, C = Z.T @ B, C @ Z
    A11, A12, A22 = schur[:count, :count], schur[:count, count:], schur[count:, count:]
    X = sla.solve_sylvester(A11, -A22, -A12)
    first = ct.ss(A11, B[:count] - X @ B[count:], C[:, :count],
                  np.zeros_like(system.D), system.dt)
    return first, ct.ss(A22, B[count:], C[:, :count] @ X + C[:, count:], system.D, system.dt)
