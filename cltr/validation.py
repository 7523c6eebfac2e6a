"""Argument checks shared by every algorithm of :mod:`cltr`.

Each function either returns a clean value (a float ``ndarray`` or a
python-control :class:`~control.StateSpace`) or raises a
:class:`~cltr.errors.CLTRError` whose message names the failed condition.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Literal

import control as ct
import numpy as np
import scipy.linalg as sla
from numpy.typing import ArrayLike, NDArray

from cltr.errors import (
    ArgumentTypeError,
    DimensionError,
    NonFiniteError,
    ParameterError,
    StabilizabilityError,
    TimeDomainError,
)

__all__ = [
    "Domain",
    "SystemLike",
    "as_matrix",
    "as_positive",
    "as_real",
    "as_statespace",
    "as_tolerance",
    "domain_of",
    "is_numerically_singular",
    "require_detectable",
    "require_square",
    "require_stabilizable",
    "sample_period",
    "unstable_region",
]

Domain = Literal["continuous", "discrete"]
SystemLike = ct.StateSpace | ct.TransferFunction | Sequence[ArrayLike] | float | np.ndarray

#: Relative threshold under which a PBH singular value counts as zero.
PBH_RTOL = 1e-9
#: The largest entry magnitude accepted (its square, and products of two such, are finite).
MAX_ENTRY = 1e150
#: A matrix whose 2-norm condition number exceeds this is singular to working precision
#: wherever cltr inverts or solves with it: the solution would keep fewer than four of
#: the sixteen digits of double precision.
SINGULAR_CONDITION = 1e12


def is_numerically_singular(M: ArrayLike) -> bool:
    """Whether cond₂(M) of a real or complex M exceeds ``SINGULAR_CONDITION`` (singular M too).

    Examples
    --------
    >>> is_numerically_singular([[1.0, 0.0], [0.0, 1e-13]]), is_numerically_singular(np.eye(2))
    (True, False)
    """
    return bool(np.linalg.cond(np.asarray(M)) > SINGULAR_CONDITION)


def as_matrix(name: str, value: ArrayLike, shape: tuple[int | None, int | None] | None = None
              ) -> NDArray[np.float64]:
    """Return ``value`` as a finite 2-D float array, checking its shape.

    Parameters
    ----------
    name
        The argument's name, used in error messages.
    value
        Anything :func:`numpy.asarray` accepts; scalars and vectors become 2-D
        (a vector becomes a row).
    shape
        Expected ``(rows, cols)``; ``None`` in either place accepts any size.

    Examples
    --------
    >>> as_matrix("H", [1.0, 2.0]).shape
    (1, 2)
    """
    if isinstance(value, np.ma.MaskedArray):
        raise ArgumentTypeError(f"{name} is a masked array: cltr does not drop masked entries, "
                                "pass the data with np.ma.filled or only the valid part")
    array = _real_array(name, value)
    if array.ndim > 2:
        raise DimensionError(f"{name} must be a matrix, got an array of {array.ndim} dimensions")
    array = np.atleast_2d(array)
    if not np.all(np.isfinite(array)):
        raise NonFiniteError(f"{name} has NaN or infinite entries")
    if array.size and np.abs(array).max() > MAX_ENTRY:
        raise ParameterError(
            f"{name} has an entry of magnitude {np.abs(array).max():.3g}: above {MAX_ENTRY:.0e} "
            "the products the equations form overflow (rescale the units)")
    if shape is not None:
        for axis, expected in enumerate(shape):
            if expected is not None and array.shape[axis] != expected:
                raise DimensionError(
                    f"{name} must have shape {_shape_text(shape)}, got {array.shape}")
    return array


def as_psd_matrix(name: str, value: ArrayLike, n: int) -> NDArray[np.float64]:
    """Return ``value`` as a symmetric positive semidefinite n × n matrix (a noise intensity).

    Symmetry and definiteness are checked relative to the matrix's size, so a
    covariance assembled in floating point passes and a sign error does not.

    Examples
    --------
    >>> as_psd_matrix("Xi", [[2.0, 0.0], [0.0, 0.0]], 2)
    array([[2., 0.],
           [0., 0.]])
    """
    matrix = as_matrix(name, value, (n, n))
    size = max(float(np.abs(matrix).max()), np.finfo(float).tiny)
    if np.abs(matrix - matrix.T).max() > 1e-12 * size:
        raise ParameterError(f"{name} must be symmetric (a noise intensity)")
    smallest = float(np.linalg.eigvalsh((matrix + matrix.T) / 2).min())
    if smallest < -1e-12 * size:
        raise ParameterError(f"{name} must be positive semidefinite; its smallest eigenvalue "
                             f"is {smallest:.3g}")
    return (matrix + matrix.T) / 2


def _real_array(name: str, value: ArrayLike) -> NDArray[np.float64]:
    """``value`` as a float array, refusing ragged, text and complex entries by name."""
    try:
        raw = np.asarray(value)
    except ValueError as exc:                     # ragged nested lists
        raise DimensionError(f"{name} is ragged: its rows have different lengths") from exc
    if raw.dtype.kind in "US":
        raise ArgumentTypeError(f"{name} must hold numbers, got text entries")
    if raw.dtype == object:
        try:
            raw = np.asarray(value, dtype=complex)
        except (TypeError, ValueError) as exc:
            raise ArgumentTypeError(f"{name} must hold numbers, got {raw.dtype} entries "
                                    "that are not") from exc
    if raw.dtype.kind == "c":
        if np.any(raw.imag != 0):
            raise ArgumentTypeError(f"{name} has complex entries; cltr works with real "
                                    "matrices (a complex realization is not a real system)")
        raw = raw.real
    if raw.dtype.kind not in "biuf":
        raise ArgumentTypeError(f"{name} must hold real numbers, got {raw.dtype} entries")
    return raw.astype(float)


def as_real(name: str, value: object) -> float:
    """Return ``value`` as a float, refusing complex numbers and what is not a number.

    Examples
    --------
    >>> as_real("gamma", 2)
    2.0
    >>> as_real("gamma", 1j)
    Traceback (most recent call last):
    ...
    cltr.errors.ParameterError: gamma must be a real number, got 1j
    """
    if isinstance(value, complex) or np.iscomplexobj(value):
        raise ParameterError(f"{name} must be a real number, got {value!r}")
    try:
        return float(value)  # type: ignore[arg-type]
    except (TypeError, ValueError) as exc:
        raise ParameterError(f"{name} must be a real number, got {value!r}") from exc


def as_positive(name: str, value: float) -> float:
    """Return ``value`` as a float after checking it is finite and positive.

    Examples
    --------
    >>> as_positive("rho", 0.5)
    0.5
    >>> as_positive("rho", -1.0)
    Traceback (most recent call last):
    ...
    cltr.errors.ParameterError: rho must be positive, got -1.0
    """
    value = as_real(name, value)
    if not np.isfinite(value):
        raise NonFiniteError(f"{name} must be finite, got {value}")
    if value <= 0:
        raise ParameterError(f"{name} must be positive, got {value}")
    return value


def as_tolerance(name: str, value: object) -> float:
    """Return a relative tolerance after checking it is real and in (0, 1).

    Examples
    --------
    >>> as_tolerance("tol", float("nan"))
    Traceback (most recent call last):
    ...
    cltr.errors.ParameterError: tol must be a relative tolerance in (0, 1), got nan
    """
    tolerance = as_real(name, value)
    if not np.isfinite(tolerance) or not 0 < tolerance < 1:
        raise ParameterError(f"{name} must be a relative tolerance in (0, 1), got {tolerance}")
    return tolerance


def _shape_text(shape: tuple[int | None, int | None]) -> str:
    return "(" + ", ".join("any" if s is None else str(s) for s in shape) + ")"


def domain_of(sys: ct.LTI) -> Domain:
    """Return ``"continuous"`` or ``"discrete"`` for a python-control system.

    A system whose ``dt`` is ``None`` (python-control's "unspecified") counts as
    continuous.

    Examples
    --------
    >>> import control as ct
    >>> domain_of(ct.tf([1.0], [1.0, 1.0])), domain_of(ct.tf([1.0], [1.0, 0.5], 0.1))
    ('continuous', 'discrete')
    """
    return "discrete" if ct.isdtime(sys, strict=True) else "continuous"


def sample_period(sys: ct.LTI) -> float:
    """Return the sampling period T of a discrete system (``dt=True`` means T = 1).

    Examples
    --------
    >>> import control as ct
    >>> sample_period(ct.tf([1.0], [1.0, 0.5], 0.05))
    0.05
    """
    if domain_of(sys) != "discrete":
        raise TimeDomainError("a sampling period was asked of a continuous-time system")
    return 1.0 if sys.dt is True else float(sys.dt)


def as_statespace(sys: SystemLike, *, name: str = "G", domain: Domain | None = None
                  ) -> ct.StateSpace:
    """Convert a system argument to a checked python-control ``StateSpace``.

    Parameters
    ----------
    sys
        A ``StateSpace``, a ``TransferFunction``, a tuple ``(A, B, C, D)``
        (a continuous-time system), a tuple ``(num, den)`` of polynomial
        coefficients (a continuous SISO transfer function, as ``ct.tf(num, den)``)
        or a number or ``ndarray`` (a static gain).
    name
        The argument's name, used in error messages.
    domain
        If given, the time domain the caller requires; a system of the other
        domain raises :class:`~cltr.errors.TimeDomainError`.

    Examples
    --------
    >>> G = as_statespace(([[-1.0]], [[1.0]], [[2.0]], [[0.0]]))
    >>> float(G.dcgain())
    2.0
    >>> float(as_statespace(([2.0], [1.0, 1.0])).dcgain())
    2.0
    """
    if isinstance(sys, (tuple, list)) and len(sys) == 2:
        num, den = (np.atleast_1d(np.asarray(part, dtype=float)) for part in sys)
        if num.ndim != 1 or den.ndim != 1:
            raise DimensionError(f"{name} as (num, den) takes two 1-D coefficient lists, "
                                 "highest power first")
        sys = ct.tf(num, den)
    if isinstance(sys, ct.TransferFunction):
        try:
            sys = ct.tf2ss(sys)
        except ValueError as exc:
            raise DimensionError(f"{name} has no state-space realization ({exc}); an "
                                 "improper transfer function is unbounded at high "
                                 "frequency") from exc
    elif isinstance(sys, ct.StateSpace):
        pass
    elif isinstance(sys, (int, float, np.ndarray)):
        sys = ct.ss(np.zeros((0, 0)), np.zeros((0, np.atleast_2d(sys).shape[1])),
                    np.zeros((np.atleast_2d(sys).shape[0], 0)), as_matrix(f"{name}.D", sys))
    elif isinstance(sys, (tuple, list)) and len(sys) == 4:
        A, B, C, D = sys
        A = as_matrix(f"{name}.A", A)
        n = A.shape[0]
        if A.shape != (n, n):
            raise DimensionError(f"{name}.A must be square, got {A.shape}")
        B = as_matrix(f"{name}.B", B, (n, None))
        C = as_matrix(f"{name}.C", C, (None, n))
        D = as_matrix(f"{name}.D", D, (C.shape[0], B.shape[1]))
        sys = ct.ss(A, B, C, D)
    else:
        raise DimensionError(
            f"{name} must be a StateSpace, a TransferFunction, a tuple (A, B, C, D) or "
            f"(num, den); got {type(sys).__name__}")
    for part in ("A", "B", "C", "D"):
        as_matrix(f"{name}.{part}", getattr(sys, part))      # finite, not masked, not huge
    if sys.A.shape[0] != sys.A.shape[1]:
        raise DimensionError(f"{name}.A must be square, got {sys.A.shape}")
    if domain is not None and domain_of(sys) != domain:
        raise TimeDomainError(
            f"{name} is a {domain_of(sys)}-time system (dt={sys.dt}) but a {domain}-time "
            "system is required")
    return sys


def require_square(sys: ct.StateSpace, name: str = "G") -> int:
    """Return the size m of a square system, or raise :class:`~cltr.errors.DimensionError`.

    Examples
    --------
    >>> import control as ct
    >>> require_square(ct.ss([[-1.0]], [[1.0, 0.0]], [[1.0]], [[0.0, 0.0]]))
    Traceback (most recent call last):
    ...
    cltr.errors.DimensionError: G must be square (as many outputs as inputs) for this loop; ...
    """
    p, m = sys.noutputs, sys.ninputs
    if p != m:
        raise DimensionError(
            f"{name} must be square (as many outputs as inputs) for this loop; "
            f"it has {p} outputs and {m} inputs")
    return m


def unstable_region(eigenvalues: NDArray[np.complex128], domain: Domain,
                    margin: float = 0.0) -> NDArray[np.bool_]:
    """Mask of eigenvalues outside the open stability region (LHP or unit disc).

    ``margin`` moves the boundary inwards: with ``margin > 0`` a continuous
    eigenvalue counts as unstable when Re λ ≥ −margin.

    Examples
    --------
    >>> unstable_region(np.array([-1.0, 0.0, 0.5j]), "continuous")
    array([False,  True,  True])
    """
    if domain == "continuous":
        return eigenvalues.real >= -margin
    return np.abs(eigenvalues) >= 1.0 - margin


def _pbh_failures(A: NDArray[np.float64], B: NDArray[np.float64], domain: Domain
                  ) -> list[complex]:
    """Unstable eigenvalues λ of A at which rank [A − λI, B] < n (PBH test).

    The rank is tested on [A B] balanced by a diagonal similarity of the states and
    a scaling of B's columns, which change no rank: in states 10⁶ apart, a rank test
    relative to ‖[A B]‖ called a double integrator unstabilizable (issue 28).
    """
    n, m = A.shape[0], B.shape[1]
    square = np.block([[A, B], [np.zeros((m, n + m))]])
    square = sla.matrix_balance(square, permute=False)[0]
    A, B = square[:n, :n], square[:n, n:]
    scale = max(1.0, np.linalg.norm(np.hstack([A, B]), 2))
    eigenvalues = np.linalg.eigvals(A)
    failures = []
    for lam in eigenvalues[unstable_region(eigenvalues, domain)]:
        pencil = np.hstack([A - lam * np.eye(n), B.astype(complex)])
        smallest = np.linalg.svd(pencil, compute_uv=False)[-1]
        if smallest <= PBH_RTOL * scale:
            failures.append(complex(lam))
    return failures


def require_stabilizable(A: ArrayLike, B: ArrayLike, *, domain: Domain = "continuous",
                         names: tuple[str, str] = ("A", "B")) -> None:
    """Raise :class:`~cltr.errors.StabilizabilityError` unless (A, B) is stabilizable.

    The PBH test: every eigenvalue λ of A outside the stability region must
    satisfy rank [A − λI, B] = n.

    Examples
    --------
    >>> require_stabilizable([[1.0, 0.0], [0.0, -1.0]], [[0.0], [1.0]])
    Traceback (most recent call last):
    ...
    cltr.errors.StabilizabilityError: (A, B) is not stabilizable: ...
    """
    A = as_matrix(names[0], A)
    B = as_matrix(names[1], B, (A.shape[0], None))
    failures = _pbh_failures(A, B, domain)
    if failures:
        modes = ", ".join(f"{lam:.6g}" for lam in failures)
        raise StabilizabilityError(
            f"({names[0]}, {names[1]}) is not stabilizable: the unstable mode(s) {modes} "
            f"cannot be moved by {names[1]} (PBH rank test)")


def require_detectable(A: ArrayLike, C: ArrayLike, *, domain: Domain = "continuous",
                       names: tuple[str, str] = ("A", "C")) -> None:
    """Raise :class:`~cltr.errors.StabilizabilityError` unless (A, C) is detectable (dual PBH).

    Examples
    --------
    >>> require_detectable([[1.0, 0.0], [0.0, -1.0]], [[1.0, 0.0]])   # detectable: no error
    """
    A = as_matrix(names[0], A)
    C = as_matrix(names[1], C, (None, A.shape[0]))
    failures = _pbh_failures(A.T, C.T, domain)
    if failures:
        modes = ", ".join(f"{lam:.6g}" for lam in failures)
        raise StabilizabilityError(
            f"({names[0]}, {names[1]}) is not detectable: the unstable mode(s) {modes} "
            f"are unobservable from {names[1]} (PBH rank test)")
