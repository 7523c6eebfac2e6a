"""Frequency weights: from a user's specification to a realization plus a polynomial part.

A weight may be a number, a python-control ``TransferFunction`` or
``StateSpace``, SISO (applied to every channel, W·I) or square of the loop's
size. Improper weights such as W₂(s) = s/2000 (thesis section 4.5) are split
into a proper part, realized in state space, and a polynomial part
W₁s + W₂s² + ..., which :func:`cltr.generalized.augment` absorbs through the
plant's Markov parameters.
"""

from __future__ import annotations

from dataclasses import dataclass

import control as ct
import numpy as np
import scipy.signal as sig
from numpy.typing import NDArray

from cltr.errors import DimensionError, TimeDomainError
from cltr.validation import as_matrix, as_real, as_statespace

__all__ = ["Weight", "realize_weight"]


@dataclass(frozen=True)
class Weight:
    """A square weight W(s) = C(sI − A)⁻¹B + D + Σ_k P_k s^k (k ≥ 1).

    Attributes
    ----------
    proper
        The proper part as a ``StateSpace`` (size × size).
    polynomial
        The matrices P₁, P₂, ... of the polynomial part (empty when proper).
    """

    proper: ct.StateSpace
    polynomial: tuple[NDArray[np.float64], ...]

    @property
    def size(self) -> int:
        """Number of channels the weight acts on."""
        return self.proper.ninputs


def _split_siso(num: NDArray, den: NDArray) -> tuple[ct.StateSpace, list[float]]:
    """Proper realization and polynomial coefficients (s¹, s², ...) of num/den."""
    num = np.trim_zeros(np.atleast_1d(np.asarray(num, dtype=float)), "f")
    den = np.trim_zeros(np.atleast_1d(np.asarray(den, dtype=float)), "f")
    if num.size == 0:
        return ct.ss(np.zeros((0, 0)), np.zeros((0, 1)), np.zeros((1, 0)), [[0.0]]), []
    quotient, remainder = np.polydiv(num, den)
    constant = float(quotient[-1])
    higher = list(quotient[:-1][::-1])      # coefficients of s, s², ...
    if den.size == 1:
        proper = ct.ss(np.zeros((0, 0)), np.zeros((0, 1)), np.zeros((1, 0)),
                       [[constant + float(remainder[-1]) / den[0] if remainder.size else constant]])
        return proper, higher
    numerator = np.trim_zeros(np.polyadd(np.polymul([constant], den), remainder), "f")
    A, B, C, D = sig.tf2ss(numerator if numerator.size else [0.0], den)
    return ct.ss(A, B, C, D), higher


def realize_weight(spec: object, size: int, name: str, dt: float = 0.0) -> Weight:
    """Turn a weight specification into a :class:`Weight` acting on ``size`` channels.

    ``dt`` is the plant's: 0 for a continuous plant, whose weights are continuous,
    or its sampling period T, whose weights are discrete with the same T (a
    number is a static weight in either domain). A discrete weight must be
    proper (causal).

    Raises
    ------
    DimensionError
        If the weight is neither SISO nor ``size`` × ``size``.
    TimeDomainError
        If the weight's time domain or sampling period is not the plant's.

    Examples
    --------
    >>> w = realize_weight(ct.tf([1.0, 0.0], [2000.0]), 1, "wt")   # s/2000
    >>> w.proper.nstates, [float(p[0, 0]) for p in w.polynomial]
    (0, [0.0005])
    """
    if isinstance(spec, ct.LTI):
        _require_weight_domain(spec, name, dt)
    if isinstance(spec, ct.TransferFunction):
        rows, cols = spec.noutputs, spec.ninputs
        entries = [[(spec.num[i][j], spec.den[i][j]) for j in range(cols)] for i in range(rows)]
    else:
        sys = as_statespace(spec if not np.isscalar(spec) else as_real(name, spec), name=name)
        rows, cols = sys.noutputs, sys.ninputs
        entries = None
    if (rows, cols) not in ((1, 1), (size, size)):
        raise DimensionError(
            f"{name} must be SISO or {size}×{size} (the size of the loop it weights); "
            f"got {rows}×{cols}")
    if entries is None:
        proper = sys if rows == size else ct.append(*([sys] * size))   # SISO: W·I
        return Weight(proper=proper, polynomial=())
    if rows == 1 and size > 1:
        entries = [[entries[0][0] if i == j else (np.array([0.0]), np.array([1.0]))
                    for j in range(size)] for i in range(size)]
    return _assemble(entries, size, name)


def _require_weight_domain(spec: ct.LTI, name: str, dt: float) -> None:
    """Raise :class:`~cltr.errors.TimeDomainError` unless ``spec`` lives where the plant does."""
    discrete = ct.isdtime(spec, strict=True)
    if not dt and discrete:
        raise TimeDomainError(
            f"{name} is a discrete-time weight (dt={spec.dt}) but the plant is continuous; "
            "give a continuous weight (or, for the w-plane design, a w-plane transfer "
            "function: see cltr.discrete_hinf_cltr)")
    if dt and not discrete and ct.ss(spec).nstates:
        raise TimeDomainError(
            f"{name} is a continuous-time weight but the plant is discrete (T = {dt}); "
            "give a discrete weight with the same sampling period, e.g. ct.c2d(W, T, 'tustin')")
    if dt and discrete and spec.dt is not True and not np.isclose(float(spec.dt), dt):
        raise TimeDomainError(f"{name} has sampling period {spec.dt} but the plant has {dt}")


def _assemble(entries: list[list[tuple[NDArray, NDArray]]], size: int, name: str) -> Weight:
    """Realize each entry separately and stack them into one size × size weight."""
    blocks, degree = [], 0
    polys: dict[tuple[int, int, int], float] = {}
    for i in range(size):
        for j in range(size):
            proper, higher = _split_siso(*entries[i][j])
            blocks.append((i, j, proper))
            for k, value in enumerate(higher, start=1):
                polys[(k, i, j)] = value
                degree = max(degree, k)
    n = sum(b.nstates for _, _, b in blocks)
    A, B, C = np.zeros((n, n)), np.zeros((n, size)), np.zeros((size, n))
    D = np.zeros((size, size))
    offset = 0
    for i, j, block in blocks:
        k = block.nstates
        A[offset:offset + k, offset:offset + k] = block.A
        B[offset:offset + k, j] = block.B[:, 0]
        C[i, offset:offset + k] = block.C[0, :]
        D[i, j] = block.D[0, 0]
        offset += k
    polynomial = tuple(as_matrix(f"{name} s^{k} coefficient",
                                 [[polys.get((k, i, j), 0.0) for j in range(size)]
                                  for i in range(size)])
                       for k in range(1, degree + 1))
    return Weight(proper=ct.ss(A, B, C, D), polynomial=polynomial)
