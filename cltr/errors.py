"""The exception hierarchy of :mod:`cltr`.

Every refusal of the library is a :class:`CLTRError`; each subclass names one
kind of failed condition, and every message says which condition failed and on
which argument, so that a user never receives a silently wrong answer.

The subclasses that describe bad arguments also derive from :class:`ValueError`
so that generic code catching ``ValueError`` keeps working.
"""

from __future__ import annotations

__all__ = [
    "ArgumentTypeError",
    "CLTRError",
    "ConvergenceError",
    "DesignFileError",
    "DimensionError",
    "InfeasibleGammaError",
    "NonFiniteError",
    "ParameterError",
    "PlantAssumptionError",
    "RiccatiAccuracyError",
    "RiccatiError",
    "RiccatiNoSolutionError",
    "StabilizabilityError",
    "TimeDomainError",
    "UndecidedGammaError",
    "UnstableSystemError",
]


class CLTRError(Exception):
    """Base class of every exception raised by :mod:`cltr`."""


class DimensionError(CLTRError, ValueError):
    """Matrices or systems whose shapes do not fit together (or a non-square loop)."""


class ArgumentTypeError(CLTRError, TypeError):
    """An argument of the wrong kind: text or complex entries, or the wrong object.

    For example a plain plant where a :class:`~cltr.generalized.GeneralizedPlant`
    is needed, or a matrix with complex entries where a real one is required.
    """


class ParameterError(CLTRError, ValueError):
    """A scalar parameter outside its range: ρ ≤ 0, q ≤ 0, a tolerance ≤ 0, γ not real."""


class DesignFileError(CLTRError, ValueError):
    """A design file that is not one: damaged, truncated, edited, or naming what it may not."""


class NonFiniteError(CLTRError, ValueError):
    """An argument holds NaN or infinite entries."""


class TimeDomainError(CLTRError, ValueError):
    """A discrete-time system where a continuous one is expected, or the reverse."""


class StabilizabilityError(CLTRError, ValueError):
    """(A, B) is not stabilizable or (A, C) is not detectable (PBH test)."""


class PlantAssumptionError(CLTRError, ValueError):
    """The plant violates an assumption of the method.

    For example: not strictly proper, not minimum phase, det CB = 0.
    """


class UnstableSystemError(CLTRError, ValueError):
    """A system that must be stable (e.g. for its H∞ norm) has unstable poles."""


class RiccatiError(CLTRError):
    """An algebraic Riccati equation has no verified stabilizing solution."""


class RiccatiAccuracyError(RiccatiError):
    """A Riccati solution was found but its residual is too large to accept (round-off)."""


class RiccatiNoSolutionError(RiccatiError):
    """The equation provably has no solution of the kind required, by a certificate.

    The certificate stands clear of round-off: a Hamiltonian eigenvalue that is on
    the imaginary axis (isolated from every other eigenvalue by more than its error
    bound, so that it is its own mirror image), or a verified solution whose
    smallest eigenvalue is negative by more than its error estimate.
    """


class InfeasibleGammaError(CLTRError, ValueError):
    """No controller achieves the requested H∞ level γ, proved by a certificate.

    An existence condition fails by more than round-off, or the exact closed-loop
    norm is not below γ. A numerical failure is never reported as this; it is an
    :class:`UndecidedGammaError`.
    """


class UndecidedGammaError(CLTRError):
    """Neither feasibility nor infeasibility of an H∞ level γ could be proved.

    The solvers failed on every formulation and scaling tried, without a
    certificate either way. ``gamma_lower`` and ``gamma_upper`` bracket the
    optimum as far as it is known (``gamma_upper`` is ``inf`` when no level was
    proved feasible).
    """

    def __init__(self, message: str, gamma_lower: float = 0.0,
                 gamma_upper: float = float("inf")) -> None:
        super().__init__(message)
        self.gamma_lower = gamma_lower
        self.gamma_upper = gamma_upper


class ConvergenceError(CLTRError):
    """An iteration (bisection, γ search) stopped without meeting its tolerance."""
