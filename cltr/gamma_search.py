"""Bisection on the H∞ level γ, shared by the DGKF and the state-feedback syntheses.

The thesis searches γ by hand (section 2.5.5.2; steps (1)–(5) of section
2.6.2). Here a feasibility test at one γ is bracketed — doubling up from a
start value until it succeeds, halving down until it fails or reaches the
lower bound — and then bisected geometrically until the bracket's relative
width is below ``tol``. Every γ tried is logged with why it passed or failed.
The bisection may use a cheaper test than the final design needs (the
syntheses take ‖T‖∞ < γ from their theorems); :func:`confirm_gamma` then
verifies the result exactly.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Generic, TypeVar

import numpy as np

from cltr.errors import CLTRError, ConvergenceError, InfeasibleGammaError

__all__ = ["GammaSearch", "GammaTrial", "bisect_gamma", "confirm_gamma"]

Result = TypeVar("Result")


@dataclass(frozen=True)
class GammaTrial:
    """One γ tried: whether a controller achieving ‖T_zw‖∞ < γ was found, and why (not)."""

    gamma: float
    feasible: bool
    reason: str


@dataclass(frozen=True)
class GammaSearch(Generic[Result]):
    """The smallest feasible γ found, the design at that γ, and every trial."""

    gamma: float
    result: Result
    trials: tuple[GammaTrial, ...]
    lower: float


def bisect_gamma(attempt: Callable[[float], Result], *, lower: float, tol: float,
                 start: float | None = None, max_trials: int = 200,
                 describe: Callable[[Result], str] | None = None) -> GammaSearch[Result]:
    """Find the smallest γ > ``lower`` at which ``attempt(γ)`` succeeds, to relative ``tol``.

    ``attempt`` returns a design or raises a :class:`~cltr.errors.CLTRError`
    whose message is recorded as the reason for infeasibility; ``describe``
    turns a design into the reason recorded for a feasible γ.

    Examples
    --------
    >>> def attempt(gamma):
    ...     if gamma < 2.0:
    ...         raise InfeasibleGammaError("too small")
    ...     return gamma
    >>> search = bisect_gamma(attempt, lower=0.0, tol=1e-6)
    >>> round(search.gamma, 5), search.trials[-1].feasible in (True, False)
    (2.0, True)
    """
    if not tol > 0:
        raise ConvergenceError(f"tol must be positive, got {tol}")
    trials: list[GammaTrial] = []

    def run(gamma: float) -> Result | None:
        if len(trials) >= max_trials:
            raise ConvergenceError(f"γ search used {max_trials} trials without converging")
        try:
            result = attempt(gamma)
        except CLTRError as exc:
            trials.append(GammaTrial(gamma, False, str(exc)))
            return None
        trials.append(GammaTrial(gamma, True, describe(result) if describe else "feasible"))
        return result

    high = start if start is not None else max(1.0, 2.0 * lower)
    best = run(high)
    low = lower
    if best is None:                       # bracket upwards: high was infeasible
        while best is None:
            if high > 1e12 * max(1.0, lower):
                raise InfeasibleGammaError(
                    "no γ up to 1e12 is feasible; last reason: " + trials[-1].reason)
            low, high = high, high * 4.0
            best = run(high)
    else:                                  # bracket downwards: high was feasible
        probe = high / 4.0
        while probe > lower * (1 + tol) and probe > 1e-12 * high:
            candidate = run(probe)
            if candidate is None:
                low = probe
                break
            high, best, probe = probe, candidate, probe / 4.0
        else:
            low = max(lower, probe)
    while high > low * (1.0 + tol):
        middle = float(np.sqrt(low * high)) if low > 0 else high / 2.0
        candidate = run(middle)
        if candidate is None:
            low = middle
        else:
            high, best = middle, candidate
    return GammaSearch(gamma=high, result=best, trials=tuple(trials), lower=lower)


def confirm_gamma(attempt: Callable[[float], Result], search: GammaSearch[Result], tol: float,
                  steps: int = 3) -> GammaSearch[Result]:
    """Verify a search's γ with the exact test ``attempt``.

    At the optimum the closed-loop norm equals γ to round-off, so a γ the
    search's cheaper test accepts can fail a strict exact ‖T‖∞ < γ; the next
    levels up, by factors (1 + tol), usually pass. If ``steps`` of them fail,
    the cheaper test was wrong by more than round-off, and the search is
    resumed above the last failure with the exact test alone. The returned
    search reports the confirmed γ, its design and every trial.

    Examples
    --------
    >>> def exact(gamma):
    ...     if gamma < 2.0:
    ...         raise InfeasibleGammaError("too small")
    ...     return gamma
    >>> confirmed = confirm_gamma(exact, GammaSearch(1.999, 1.999, (), 0.0), tol=1e-3)
    >>> round(confirmed.gamma, 4)
    2.001
    >>> round(confirm_gamma(exact, GammaSearch(1.5, 1.5, (), 0.0), tol=1e-3).gamma, 2)
    2.0
    """
    trials = list(search.trials)
    gamma = search.gamma
    for _ in range(steps):
        try:
            result = attempt(gamma)
        except CLTRError as exc:
            trials.append(GammaTrial(gamma, False, f"exact check: {exc}"))
            gamma *= 1.0 + tol
            continue
        trials.append(GammaTrial(gamma, True, "exact check passed"))
        return GammaSearch(gamma=gamma, result=result, trials=tuple(trials), lower=search.lower)
    resumed = bisect_gamma(attempt, lower=gamma / (1.0 + tol), tol=tol, start=gamma)
    return GammaSearch(gamma=resumed.gamma, result=resumed.result,
                       trials=(*trials, *resumed.trials), lower=search.lower)
