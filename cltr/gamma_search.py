"""The search on the H∞ level γ, shared by the DGKF and the state-feedback syntheses.

The thesis searches γ by hand (section 2.5.5.2; steps (1)–(5) of section
2.6.2). Here a test at one γ is bracketed — dividing a feasible start by 16
until a level fails or the lower bound is reached, or multiplying an
infeasible one by 16 until a level succeeds — and the bracket is then closed to
relative width ``tol`` by a safeguarded secant iteration (Dekker–Brent) on a
*margin*: a smooth function of γ that the synthesis reads off each trial's
Riccati solutions, positive where the level is feasible and crossing zero at
the optimum (for the one-Riccati synthesis 1/λ_max(X), which passes through
zero where X blows up; for DGKF 1 − ρ(XY)/γ²). Every step stays inside the
bracket, by at least tol/3 from its ends, and falls back to geometric bisection
when interpolation is unavailable or has not halved the bracket in two steps,
so the iteration never takes more trials than bisection would, up to a
constant. Every γ tried is logged with its outcome, its margin and why.

A test has three outcomes, and only proofs are conclusions:

- *feasible*: the attempt returned a design (a verified solution);
- *infeasible*: it raised :class:`~cltr.errors.InfeasibleGammaError`, which the
  syntheses raise only with a certificate clear of round-off;
- *undecided*: any other :class:`~cltr.errors.CLTRError` (a solver failure).

An undecided γ moves the bracket up like an infeasible one, so the returned γ
is always one at which a design was verified, but only certified trials raise
the proved lower end of the bracket, ``gamma_lower`` of :class:`GammaSearch`. A
margin only chooses where to test next; it never decides an outcome. The
search may use a cheaper test than the final design needs (the syntheses take
‖T‖∞ < γ from their theorems); :func:`confirm_gamma` then verifies the result
exactly.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Generic, Literal, TypeVar

import numpy as np

from cltr.errors import (
    CLTRError,
    ConvergenceError,
    InfeasibleGammaError,
    ParameterError,
    UndecidedGammaError,
)
from cltr.validation import as_real

__all__ = ["GammaSearch", "GammaTrial", "Outcome", "check_gamma", "confirm_gamma",
           "search_gamma"]

Result = TypeVar("Result")
Outcome = Literal["feasible", "infeasible", "undecided"]
#: The largest level a search tries, relative to max(1, lower bound).
GAMMA_CEILING = 1e12


@dataclass(frozen=True)
class GammaTrial:
    """One γ tried: its outcome (feasible, infeasible by a certificate, undecided) and why.

    ``margins`` are the synthesis's smooth feasibility margins at this γ, one per
    condition that can bound γ (positive while the condition holds, crossing zero
    where it fails; ``None`` where the trial gave no value); the search
    interpolates them to choose the next γ.
    """

    gamma: float
    outcome: Outcome
    reason: str
    margins: tuple[float | None, ...] = ()

    @property
    def feasible(self) -> bool:
        """Whether a design achieving ‖T_zw‖∞ < γ was verified at this γ."""
        return self.outcome == "feasible"


@dataclass(frozen=True)
class GammaSearch(Generic[Result]):
    """The smallest γ proved feasible, its design, every trial, and the proved bracket.

    ``lower`` is the a-priori bound the search started from; ``gamma_lower`` the
    largest γ proved infeasible (at least ``lower``): the optimum lies in
    [``gamma_lower``, ``gamma``].
    """

    gamma: float
    result: Result
    trials: tuple[GammaTrial, ...]
    lower: float
    gamma_lower: float


def check_gamma(gamma: object, name: str = "gamma") -> float:
    """Return γ as a float after checking it is real, finite, positive and γ² representable.

    Examples
    --------
    >>> check_gamma(2)
    2.0
    >>> check_gamma(1j)
    Traceback (most recent call last):
    ...
    cltr.errors.ParameterError: gamma must be a real number, got 1j
    """
    value = as_real(name, gamma)
    if not np.isfinite(value) or not value > 0:
        raise ParameterError(f"{name} must be finite and positive, got {value}")
    if not np.isfinite(value * value) or value > 1e150:
        raise ParameterError(f"{name} = {value:.3g} is too large: γ² overflows the equations")
    return value


def _check_tol(tol: float) -> float:
    value = float(tol)
    if not np.isfinite(value) or not 0 < value < 1:
        raise ParameterError(f"tol must be a relative tolerance in (0, 1), got {tol}")
    return value


#: Factor between the levels tried while no bracket [infeasible, feasible] is known.
BRACKET_FACTOR = 8.0
#: Interpolation is used once the bracket's ends are within this factor; wider brackets
#: are halved geometrically first (a margin far from its zero is not near-linear).
INTERPOLATION_RATIO = 4.0

Margins = tuple[float | None, ...]
#: A margin's two values on the feasible side must differ by this fraction for their
#: secant to be used: a margin on a plateau (a bound that is not the active one) says
#: nothing about where the optimum is.
INFORMATIVE_CHANGE = 0.05


def _extrapolated_zero(points: list[tuple[float, float]]) -> float | None:
    """The zero through up to three (γ, margin) points: inverse quadratic, else secant.

    ``None`` when the margins do not change by ``INFORMATIVE_CHANGE`` (a margin on
    a plateau is a bound that is not active) or the zero is not finite.
    """
    (a, fa), (b, fb) = points[:2]
    if abs(fb - fa) < INFORMATIVE_CHANGE * max(abs(fa), abs(fb)):
        return None
    estimate = a - fa * (b - a) / (fb - fa)
    if len(points) >= 3:
        c, fc = points[2]
        if len({fa, fb, fc}) == 3:
            estimate = (a * fb * fc / ((fa - fb) * (fa - fc))
                        + b * fa * fc / ((fb - fa) * (fb - fc))
                        + c * fa * fb / ((fc - fa) * (fc - fb)))
    return float(estimate) if np.isfinite(estimate) else None


def _zero_estimate(trials: list[GammaTrial], kind: int, low: float, high: float
                   ) -> tuple[float, int] | None:
    """The zero of margin ``kind`` below ``high`` and the side it came from, or ``None``.

    The side is +1 for an estimate from infeasible trials (it approaches the zero
    from below), −1 from feasible ones. From the infeasible side first (beyond
    the optimum the margin follows the one condition that failed; on the
    feasible side a margin can sit on a plateau where another bound of the same
    kind is larger): interpolation through the three (or two) infeasible trials
    nearest the optimum; else through the feasible trials nearest it. Regula falsi
    across the bracket is not used: a plateau value at the feasible end makes it
    creep.
    """
    def value(trial: GammaTrial) -> float | None:
        found = trial.margins[kind] if len(trial.margins) > kind else None
        return found if found is not None and np.isfinite(found) else None

    def inside(estimate: float | None) -> bool:
        return estimate is not None and estimate < high

    beyond = sorted(((t.gamma, value(t)) for t in trials if not t.feasible
                     and value(t) is not None and value(t) < 0), reverse=True)
    feasible = sorted((t.gamma, value(t)) for t in trials if t.feasible
                      and value(t) is not None and value(t) > 0)
    if beyond and feasible and beyond[0][0] == low and feasible[0][0] == high:
        # Both sides: through the bracket's ends and the next-nearest trial.
        nearest = sorted(beyond[:2] + feasible[:2],
                         key=lambda p: abs(np.log(p[0] / np.sqrt(low * high))))[:3]
        estimate = _extrapolated_zero(sorted(nearest, key=lambda p: abs(p[1])))
        if inside(estimate):
            return estimate, 0
    if len(beyond) >= 2 and beyond[0][0] == low:
        estimate = _extrapolated_zero(beyond[:3])
        if inside(estimate):
            return estimate, 1
    if len(feasible) >= 2 and feasible[0][0] == high:
        estimate = _extrapolated_zero(feasible[:3])
        if inside(estimate):
            return estimate, -1
    return None


def _interpolated(trials: list[GammaTrial], low: float, high: float
                  ) -> tuple[float, int] | None:
    """The largest of the margins' zero estimates below ``high``, with its side, or ``None``.

    Each margin belongs to one condition; as γ falls the first condition to fail
    bounds it, so the largest of their zeros is the estimate of the optimum.
    """
    kinds = max((len(t.margins) for t in trials), default=0)
    estimates = [e for kind in range(kinds)
                 if (e := _zero_estimate(trials, kind, low, high)) is not None]
    return max(estimates) if estimates else None


#: Trials an interpolating iteration may take without halving the bracket before a
#: bisection step is forced.
PATIENCE = 3


def _close(trials: list[GammaTrial], low: float, high: float, best: Result, tol: float,
           run: Callable[[float], Result | None]) -> tuple[float, float, Result]:
    """Narrow [low, high] to relative width ``tol``.

    Interpolation of the margins (:func:`_interpolated`), the next level moved by
    the factor (1 + tol/3) past the estimate, away from the side it came from, so
    that a good estimate lands on the other side and closes the bracket; an
    estimate from the infeasible side at or below ``low`` gives one closing test
    low·(1 + 0.9·tol). A geometric bisection step is taken whenever no estimate is
    usable, the bracket is wider than ``INTERPOLATION_RATIO``, or ``PATIENCE``
    trials have not halved it.
    """
    step = tol / 3.0
    widths: list[float] = []
    closing = False                        # whether the last trial was a closing test
    while high > low * (1.0 + tol):
        widths.append(float(np.log(high / low)) if low > 0 else np.inf)
        stalled = len(widths) > PATIENCE and widths[-1] > 0.5 * widths[-1 - PATIENCE]
        wide = low <= 0 or high > INTERPOLATION_RATIO * low
        found = None if stalled or wide else _interpolated(trials, low, high)
        level = None
        if found is not None:
            # Past the estimate, away from the side it came from, so that a good
            # estimate lands on the other side and closes the bracket.
            estimate, side = found
            moved = estimate * (1.0 + step) ** side
            if moved > low * (1.0 + step):
                level = min(moved, high / (1.0 + step))
            elif side > 0 and not closing:
                # The infeasible side's model puts the optimum at or below low, among
                # levels that are not feasible: one closing test just above it.
                level = low * (1.0 + 0.9 * tol)
        closing = level is not None and found is not None and level == low * (1.0 + 0.9 * tol)
        if level is None:
            level = float(np.sqrt(low * high)) if low > 0 else high / 2.0
            widths.clear()                 # a bisection restarts the patience count
        candidate = run(level)
        if candidate is None:
            low = level
        else:
            high, best = level, candidate
    return low, high, best


def search_gamma(attempt: Callable[[float], Result], *, lower: float, tol: float,
                 start: float | None = None, margins: Callable[[Result], Margins] | None = None,
                 prove: Callable[[float], Result] | None = None, max_trials: int = 200,
                 describe: Callable[[Result], str] | None = None) -> GammaSearch[Result]:
    """Find the smallest γ > ``lower`` at which ``attempt(γ)`` succeeds, to relative ``tol``.

    ``attempt`` returns a design, raises :class:`~cltr.errors.InfeasibleGammaError`
    with a certificate, or raises another :class:`~cltr.errors.CLTRError`
    (undecided); the message is recorded as the reason. ``describe`` turns a
    design into the reason recorded for a feasible γ. ``margins`` reads the
    feasibility margins off a design (an infeasible trial's are the ``margins``
    attribute of its exception, if any); without margins the bracket is closed
    by geometric bisection.

    ``prove`` is the full test, for an ``attempt`` that only screens levels (and
    reports a failed screening as undecided): once the bracket is closed it is run
    at the bracket's lower end, so that ``gamma_lower`` is proved there; if it
    finds that level feasible after all, the search goes on below it with the
    full test alone.

    ``start`` is the first level tried (default max(1, 2·lower)); the syntheses
    pass the level the plant's units suggest, so that a plant whose z is in
    units 10⁸ times larger is searched from a level 10⁸ times larger.

    Raises
    ------
    InfeasibleGammaError
        If every γ up to 10¹² times max(1, lower, start) is proved infeasible.
    UndecidedGammaError
        If no γ up to that ceiling is feasible and some were undecided; it
        carries the proved lower bound.

    Examples
    --------
    Bisection, then Brent's method on a margin linear in γ (here γ − 2, read off
    the feasible designs and carried by the certificates):

    >>> def plain(gamma):
    ...     if gamma < 2.0:
    ...         raise InfeasibleGammaError("too small")
    ...     return gamma
    >>> search = search_gamma(plain, lower=0.0, tol=1e-6)
    >>> round(search.gamma, 5), round(search.gamma_lower, 5), len(search.trials)
    (2.0, 2.0, 24)
    >>> def with_margin(gamma):
    ...     if gamma < 2.0:
    ...         raise InfeasibleGammaError("too small", (gamma - 2.0,))
    ...     return gamma
    >>> search = search_gamma(with_margin, lower=0.0, tol=1e-6, margins=lambda g: (g - 2.0,))
    >>> round(search.gamma, 5), len(search.trials)
    (2.0, 5)
    """
    tol = _check_tol(tol)
    trials: list[GammaTrial] = []
    proved = [float(lower)]

    test = attempt                         # becomes prove if a screening proves wrong

    def run(gamma: float) -> Result | None:
        if len(trials) >= max_trials:
            raise ConvergenceError(f"γ search used {max_trials} trials without converging")
        try:
            result = test(gamma)
        except InfeasibleGammaError as exc:
            trials.append(GammaTrial(gamma, "infeasible", str(exc), exc.margins))
            proved.append(gamma)
            return None
        except CLTRError as exc:
            trials.append(GammaTrial(gamma, "undecided", str(exc), getattr(exc, "margins", ())))
            return None
        trials.append(GammaTrial(gamma, "feasible", describe(result) if describe else "feasible",
                                 margins(result) if margins else ()))
        return result

    high = max(start, 2.0 * lower) if start is not None else max(1.0, 2.0 * lower)
    ceiling = GAMMA_CEILING * max(1.0, lower, high)
    best = run(high)
    low = lower
    if best is None:                       # bracket upwards: high was not feasible
        while best is None:
            if high > ceiling:
                undecided = [t for t in trials if t.outcome == "undecided"]
                if undecided:
                    raise UndecidedGammaError(
                        f"no γ up to {ceiling:.3g} was proved feasible and "
                        f"{len(undecided)} levels were undecided (solver failures, not proofs); "
                        f"γ is proved above {max(proved):.6g}; last reason: {undecided[-1].reason}",
                        gamma_lower=max(proved))
                raise InfeasibleGammaError(
                    f"every γ up to {ceiling:.3g} is proved infeasible; last reason: "
                    + trials[-1].reason)
            low, high = high, high * BRACKET_FACTOR
            best = run(high)
    else:                                  # bracket downwards: high was feasible
        floor = 1e-12 * high               # an optimum γ = 0 ends the bracket here
        probe = high / BRACKET_FACTOR
        while probe > lower * (1 + tol) and probe > floor:
            candidate = run(probe)
            if candidate is None:
                low = probe
                break
            high, best, probe = probe, candidate, probe / BRACKET_FACTOR
        else:
            low = max(lower, probe)
    while True:
        low, high, best = _close(trials, low, high, best, tol, run)
        if prove is None or test is prove or low <= lower or any(
                t.gamma == low and t.outcome == "infeasible" for t in trials):
            break
        if len(trials) >= max_trials:
            raise ConvergenceError(f"γ search used {max_trials} trials without converging")
        try:
            candidate = prove(low)
        except InfeasibleGammaError as exc:
            trials.append(GammaTrial(low, "infeasible", f"full test: {exc}", exc.margins))
            proved.append(low)
            break
        except CLTRError as exc:
            trials.append(GammaTrial(low, "undecided", f"full test: {exc}"))
            break
        # The screening was wrong there: go on below with the full test alone, from
        # the largest level proved infeasible.
        trials.append(GammaTrial(low, "feasible", "full test: feasible after all"))
        test = prove
        high, best, low = low, candidate, max(proved)
    return GammaSearch(gamma=high, result=best, trials=tuple(trials), lower=lower,
                       gamma_lower=max(proved))


def confirm_gamma(attempt: Callable[[float], Result], search: GammaSearch[Result], tol: float,
                  steps: int = 3) -> GammaSearch[Result]:
    """Verify a search's γ with the exact test ``attempt``.

    At the optimum the closed-loop norm equals γ to round-off, so a γ the
    search's cheaper test accepts can fail a strict exact ‖T‖∞ < γ; the next
    levels up, by factors (1 + tol), usually pass. If ``steps`` of them fail,
    the cheaper test was wrong by more than round-off, and the search is
    resumed above the last failure with the exact test alone. The returned
    search reports the confirmed γ, its design, every trial and the proved
    lower bound.

    Examples
    --------
    >>> def exact(gamma):
    ...     if gamma < 2.0:
    ...         raise InfeasibleGammaError("too small")
    ...     return gamma
    >>> confirmed = confirm_gamma(exact, GammaSearch(1.999, 1.999, (), 0.0, 0.0), tol=1e-3)
    >>> round(confirmed.gamma, 4)
    2.001
    >>> round(confirm_gamma(exact, GammaSearch(1.5, 1.5, (), 0.0, 0.0), tol=1e-3).gamma, 2)
    2.0
    """
    trials = list(search.trials)
    gamma = search.gamma
    proved = search.gamma_lower
    for _ in range(steps):
        try:
            result = attempt(gamma)
        except CLTRError as exc:
            certified = isinstance(exc, InfeasibleGammaError)
            if certified:
                proved = max(proved, gamma)
            trials.append(GammaTrial(gamma, "infeasible" if certified else "undecided",
                                     f"exact check: {exc}"))
            gamma *= 1.0 + tol
            continue
        trials.append(GammaTrial(gamma, "feasible", "exact check passed"))
        return GammaSearch(gamma=gamma, result=result, trials=tuple(trials), lower=search.lower,
                           gamma_lower=proved)
    resumed = search_gamma(attempt, lower=gamma / (1.0 + tol), tol=tol, start=gamma)
    proved_resumed = max([proved] + [t.gamma for t in resumed.trials if t.outcome == "infeasible"])
    return GammaSearch(gamma=resumed.gamma, result=resumed.result,
                       trials=(*trials, *resumed.trials), lower=search.lower,
                       gamma_lower=proved_resumed)
