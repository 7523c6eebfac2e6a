"""The exception hierarchy of :mod:`cltr`.

Every refusal of the library is a :class:`CLTRError`; each subclass names one
kind of failed condition, and every message says which condition failed and on
which argument, so that a user never receives a silently wrong answer.

The subclasses that describe bad arguments also derive from :class:`ValueError`
so that generic code catching ``ValueError`` keeps working.
"""

from __future__ import annotations

__all__ = [
    "CLTRError",
    "ConvergenceError",
    "DimensionError",
    "InfeasibleGammaError",
    "NonFiniteError",
    "PlantAssumptionError",
    "RiccatiAccuracyError",
    "RiccatiError",
    "StabilizabilityError",
    "TimeDomainError",
    "UnstableSystemError",
]


class CLTRError(Exception):
    """Base class of every exception raised by :mod:`cltr`."""


class DimensionError(CLTRError, ValueError):
    """Matrices or systems whose shapes do not fit together (or a non-square loop)."""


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


class InfeasibleGammaError(CLTRError, ValueError):
    """No controller achieves the requested H∞ level γ (an existence condition fails)."""


class ConvergenceError(CLTRError):
    """An iteration (bisection, γ search) stopped without meeting its tolerance."""
