"""Whether a partly legible printed realization is a state transform of a known one.

A realization (A′, B′, C′) printed with some entries lost is compared with a
known (A, B, C) the realization-invariant way: is there an invertible T with
A T = T A′, B = T B′ and C T = C′ on every legible entry? Each fully legible
column of A′ gives n linear equations in T, each legible column of B′ gives n
(a lost entry of B′ is an unknown too), each legible entry of C′ gives one.
The equations are weighted by the printed precision (half a unit of the last
printed digit), and the least-squares residual says how far the printed
numbers are from the best transform found. It bounds the distance to every
transform from above only: the lost entries of B′ enter nonlinearly and are
found by a local search.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from scipy.optimize import least_squares

from cltr.errors import DimensionError

__all__ = ["PrintedRealization", "TransformFit", "fit_state_transform"]


@dataclass(frozen=True)
class PrintedRealization:
    """A printed (A′, B′, C′) with NaN where an entry is lost, and each entry's half unit."""

    A: NDArray[np.float64]
    B: NDArray[np.float64]
    C: NDArray[np.float64]
    half_A: NDArray[np.float64]
    half_B: NDArray[np.float64]
    half_C: NDArray[np.float64]


@dataclass(frozen=True)
class TransformFit:
    """The least-squares state transform T (x_known = T x_printed) and what it leaves.

    ``residual`` is the 2-norm of the weighted equation errors, in half units of
    the printed digits; ``lost_B`` are the fitted values of B′'s lost entries;
    ``equations`` and ``unknowns`` count the linear equations and the unknowns
    (T's n² entries and the lost entries of B′).
    """

    T: NDArray[np.float64]
    lost_B: NDArray[np.float64]
    residual: float
    equations: int
    unknowns: int


def _equations(A: NDArray, B: NDArray, C: NDArray, printed: PrintedRealization,
               B_printed: NDArray) -> tuple[NDArray, NDArray]:
    """The weighted linear equations M·vec(T) = b (T row-major) for a given B′."""
    n = A.shape[0]
    identity = np.eye(n)
    blocks, rhs, scale = [], [], []
    for k in np.flatnonzero(np.isfinite(printed.A).all(axis=0)):
        # (T A′)[:, k] − A T[:, k] = 0
        block = np.kron(identity, printed.A[:, k]) - np.kron(A, identity[k])
        blocks.append(block)
        rhs.append(np.zeros(n))
        scale.append(np.full(n, printed.half_A[:, k].max()))
    for k in range(B.shape[1]):
        blocks.append(np.kron(identity, B_printed[:, k]))
        rhs.append(B[:, k])
        scale.append(np.full(n, np.nanmax(printed.half_B[:, k])))
    for i, k in zip(*np.nonzero(np.isfinite(printed.C)), strict=True):
        blocks.append(np.kron(C[i], identity[k])[None, :])
        rhs.append([printed.C[i, k]])
        scale.append([printed.half_C[i, k]])
    s = np.concatenate(scale)
    return np.vstack(blocks) / s[:, None], np.concatenate(rhs) / s


def fit_state_transform(A: NDArray, B: NDArray, C: NDArray,
                        printed: PrintedRealization) -> TransformFit:
    """Fit the state transform that takes the printed realization to the known one.

    The lost entries of B′ are found by variable projection (for each guess,
    T is the linear least-squares solution), started from zero and from the
    largest legible abs(B′) entry; the better of the two is kept.

    Returns
    -------
    TransformFit
        T, the fitted lost entries of B′, the weighted residual in half units
        and the counts of equations and unknowns.

    Raises
    ------
    DimensionError
        If the printed and known realizations differ in shape.
    """
    if (printed.A.shape != A.shape or printed.B.shape != B.shape
            or printed.C.shape != C.shape):
        raise DimensionError("the printed realization's shapes differ from the known one's")
    lost = ~np.isfinite(printed.B)

    def solve(values: NDArray) -> tuple[NDArray, NDArray]:
        B_printed = printed.B.copy()
        B_printed[lost] = values
        M, b = _equations(A, B, C, printed, B_printed)
        t = np.linalg.lstsq(M, b, rcond=None)[0]
        return M @ t - b, t

    starts = [np.zeros(lost.sum())]
    if lost.any():
        fits = [least_squares(lambda values: solve(values)[0], start, x_scale="jac",
                              ftol=1e-15, xtol=1e-15, gtol=1e-15, max_nfev=2000)
                for start in [*starts, np.full(lost.sum(), np.nanmax(np.abs(printed.B)))]]
        values = min(fits, key=lambda fit: fit.cost).x
    else:
        values = starts[0]
    error, t = solve(values)
    n = A.shape[0]
    return TransformFit(T=t.reshape(n, n), lost_B=values,
                        residual=float(np.linalg.norm(error)), equations=error.size,
                        unknowns=n * n + int(lost.sum()))
