"""The search on the H∞ level γ, shared by the DGKF and the state-feedback syntheses.

The thesis searches γ by hand (section 2.5.5.2; steps (1)–(5) of section
2.6.2). Here a test at one γ is bracketed — quadrupling up from a start value
until it succeeds, dividing by four until it fails or reaches the lower bound —
and then bisected geometrically until the bracket's relative width is below
``tol``. Every γ tried is logged with its outcome and why.

A test has three outcomes, and only proofs are conclusions:

- *feasible*: the attempt returned a design;
- *infeasible*: it raised :class:`~cltr.errors.InfeasibleGammaError`, which the
  syntheses raise only with a certificate clear of round-off;
- *undecided*: any other :class:`~cltr.errors.CLTRError` (a solver failure, or a
  level that a cheap screening rejected without proof).

An undecided γ moves the bisection up like an infeasible one, so the returned γ
is always one at which a design was found, but only certified trials raise the
proved lower end of the bracket, ``gamma_lower`` of :class:`GammaSearch`. The
syntheses test the levels of the search cheaply — one Hamiltonian Schur form
per Riccati equation (:func:`cltr.riccati.screen_care`) and the theorem's
conditions — then run the full, verified test once at the bracket's lower end
(``prove``) and verify the returned level exactly (:func:`confirm_gamma`).
:func:`synthesize` is that sequence, with the retry in another formulation
(:func:`retried`), for any synthesis that gives its :class:`LevelTests`.
"""

from __future__ import annotations

import textwrap
from collections.abc import Callable
from dataclasses import dataclass, replace
from typing import ClassVar, Generic, Literal, TypeVar

import numpy as np

from cltr.errors import (
    CLTRError,
    ConvergenceError,
    InfeasibleGammaError,
    ParameterError,
    UndecidedGammaError,
)
from cltr.validation import as_real, as_tolerance

__all__ = ["GammaSearch", "GammaTrial", "LevelTests", "Outcome", "TrialLog", "check_gamma",
           "confirm_gamma", "reconciled", "retried", "search_gamma", "synthesize"]

Result = TypeVar("Result")
Outcome = Literal["feasible", "infeasible", "undecided"]
#: The largest level a search tries, relative to max(1, lower bound).
GAMMA_CEILING = 1e12


@dataclass(frozen=True)
class GammaTrial:
    """One γ tried: its outcome (feasible, infeasible by a certificate, undecided) and why."""

    gamma: float
    outcome: Outcome
    reason: str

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
    if value < 1e-150:
        raise ParameterError(f"{name} = {value:.3g} is too small: γ² underflows the equations "
                             "(rescale z or w)")
    return value


#: Factor between the levels tried while no bracket [infeasible, feasible] is known.
BRACKET_FACTOR = 4.0
#: A downward bracket ends this factor below its first feasible level: there the
#: optimum is taken to be γ = 0.
FLOOR = 1e-12


#: How many of the levels a screening rejected, from the top, the full test tries to
#: prove infeasible one after the other; after them it skips down (the 5th, 9th, 17th, …
#: from the top), because just below an optimum a certificate may not clear round-off
#: while one a percent lower does.
PROOF_ATTEMPTS = 3


class TrialLog(list[GammaTrial]):
    """The trials of a search, printed one line each as they are logged when ``display``.

    The display follows MATLAB's ``hinfsyn``: one line per γ tested, its outcome
    (``p`` feasible, ``f`` infeasible by a certificate, ``?`` undecided) and why.
    """

    MARKS: ClassVar[dict[str, str]] = {"feasible": "p", "infeasible": "f", "undecided": "?"}

    def __init__(self, trials: tuple[GammaTrial, ...] = (), display: bool = False) -> None:
        super().__init__(trials)
        self.display = display
        if display and not trials:
            print(f"  {'gamma':>12}  p/f  reason")

    def append(self, trial: GammaTrial) -> None:
        """Log ``trial``, and print it when displaying."""
        super().append(trial)
        if self.display:
            # The whole reason, wrapped under its column: a cut reason hid the part that
            # explains the outcome.
            print(textwrap.fill(trial.reason, width=100, break_long_words=False,
                                initial_indent=f"  {trial.gamma:12.6g}   "
                                               f"{self.MARKS[trial.outcome]}   ",
                                subsequent_indent=" " * 22))


def _tried(test: Callable[[float], Result], gamma: float, trials: list[GammaTrial],
           proved: list[float], max_trials: int, prefix: str = "",
           describe: Callable[[Result], str] | None = None) -> Result | None:
    """Run ``test`` at γ and log the trial: the one place where outcomes are classified.

    A certificate (:class:`~cltr.errors.InfeasibleGammaError`) logs *infeasible*
    and adds γ to ``proved``; any other :class:`~cltr.errors.CLTRError` logs
    *undecided*; a design logs *feasible* and is returned. ``prefix`` starts the
    recorded reason.
    """
    if len(trials) >= max_trials:
        raise ConvergenceError(f"γ search used {max_trials} trials without converging")
    try:
        result = test(gamma)
    except InfeasibleGammaError as exc:
        trials.append(GammaTrial(gamma, "infeasible", f"{prefix}{exc}"))
        proved.append(gamma)
        return None
    except CLTRError as exc:
        trials.append(GammaTrial(gamma, "undecided", f"{prefix}{exc}"))
        return None
    trials.append(GammaTrial(gamma, "feasible",
                             prefix + (describe(result) if describe else "feasible")))
    return result


#: New levels the proof walk adds between the screened ones: 4, 16, 64 and 256
#: tolerances below the highest (for 10⁻⁴, down to 2.6 %). Certificates clear round-off
#: a little below an optimum, and the screened levels can be a percent apart there; a
#: bracket left that open was retried in the other units, a whole second search.
PROOF_STEPS_BELOW = 4


def _prove_below(trials: list[GammaTrial], proved: list[float],
                 full: Callable[[float], Result | None], low: float, lower: float, tol: float
                 ) -> tuple[float, Result] | None:
    """Prove the bracket's lower end with the full test, walking down the screened levels.

    The levels at or below ``low`` that were not feasible and not proved are tried
    from the top with ``full`` (the full test, logged): the first ``PROOF_ATTEMPTS``,
    then every level whose place from the top is a power of two, and the lowest,
    among them new levels 4ᵏ tolerances below the highest (k = 1 …
    ``PROOF_STEPS_BELOW``), until one is proved infeasible. A level the
    full test finds feasible after all becomes the new upper end and the walk goes
    on below it. Returns the lowest such level and its design, or ``None`` if there
    was none.
    """
    if low <= lower or low <= max(proved):
        return None
    unproved = sorted({t.gamma for t in trials if not t.feasible and max(proved) < t.gamma <= low},
                      reverse=True)
    found: tuple[float, Result] | None = None
    top = unproved[0] if unproved else low
    below = {top / (1.0 + tol) ** (4**k) for k in range(1, PROOF_STEPS_BELOW + 1)}
    walk = sorted({*unproved, *(level for level in below if level > max(proved))}, reverse=True)
    places = sorted({*range(PROOF_ATTEMPTS), *(2**k for k in range(2, 12)), len(walk) - 1})
    for level in (walk[k] for k in places if k < len(walk)):
        candidate = full(level)
        if trials[-1].outcome == "infeasible":
            break
        if candidate is not None:
            found = (level, candidate)
    return found


def search_gamma(attempt: Callable[[float], Result], *, lower: float, tol: float,
                 start: float | None = None, prove: Callable[[float], Result] | None = None,
                 max_trials: int = 200, describe: Callable[[Result], str] | None = None,
                 display: bool = False) -> GammaSearch[Result]:
    """Find the smallest γ > ``lower`` at which ``attempt(γ)`` succeeds, to relative ``tol``.

    ``attempt`` returns a design, raises :class:`~cltr.errors.InfeasibleGammaError`
    with a certificate, or raises another :class:`~cltr.errors.CLTRError`
    (undecided); the message is recorded as the reason. ``describe`` turns a
    design into the reason recorded for a feasible γ.

    ``prove`` is the full test, for an ``attempt`` that only screens levels (and
    reports a failed screening as undecided): once the bracket is closed it is run
    at the bracket's lower end, so that ``gamma_lower`` is proved there, and, while
    that is undecided, at the next screened levels below (``PROOF_ATTEMPTS`` in
    all); if it finds a level feasible after all, the search goes on below it
    with the full test alone.

    ``start`` is the first level tried (default max(1, 2·lower)); the syntheses
    pass the level the plant's units suggest, so that a plant whose z is in
    units 10⁸ times larger is searched from a level 10⁸ times larger.
    ``display`` prints each trial as it is made (:class:`TrialLog`).

    Raises
    ------
    InfeasibleGammaError
        If every γ up to 10¹² times max(1, lower, start) is proved infeasible.
    UndecidedGammaError
        If no γ up to that ceiling is feasible and some were undecided; it
        carries the proved lower bound.

    Examples
    --------
    >>> def attempt(gamma):
    ...     if gamma < 2.0:
    ...         raise InfeasibleGammaError("too small")
    ...     return gamma
    >>> search = search_gamma(attempt, lower=0.0, tol=1e-6)
    >>> round(search.gamma, 5), round(search.gamma_lower, 5)
    (2.0, 2.0)
    """
    tol = as_tolerance("tol", tol)
    trials = TrialLog(display=display)
    proved = [float(lower)]
    test = attempt                         # becomes prove if a screening proves wrong

    def run(gamma: float) -> Result | None:
        return _tried(test, gamma, trials, proved, max_trials, describe=describe)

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
        floor = FLOOR * high               # an optimum γ = 0 ends the bracket here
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
        while high > low * (1.0 + tol):
            middle = float(np.sqrt(low * high)) if low > 0 else high / 2.0
            candidate = run(middle)
            if candidate is None:
                low = middle
            else:
                high, best = middle, candidate
        if prove is None or test is prove:
            break
        found = _prove_below(
            trials, proved, lambda level: _tried(prove, level, trials, proved, max_trials,
                                                 "full test: ", lambda _: "feasible after all"),
            low, lower, tol)
        if found is None:
            break
        # The screening was wrong there: the search goes on below the lowest level the
        # full test found feasible, with the full test alone, from the largest level
        # below it that is not feasible (or the floor an optimum γ = 0 ends at).
        high, best = found
        test = prove
        below = [t.gamma for t in trials if not t.feasible and t.gamma < high]
        low = max(below, default=FLOOR * high)
    return GammaSearch(gamma=high, result=best, trials=tuple(trials), lower=lower,
                       gamma_lower=max(proved))


def confirm_gamma(attempt: Callable[[float], Result], search: GammaSearch[Result], tol: float,
                  steps: int = 3, display: bool = False) -> GammaSearch[Result]:
    """Verify a search's γ with the exact test ``attempt``.

    At the optimum the closed-loop norm equals γ to round-off, so a γ the
    search's cheaper test accepts can fail a strict exact ‖T‖∞ < γ; the next
    levels up, by factors (1 + tol), usually pass. If ``steps`` of them fail,
    the cheaper test was wrong by more than round-off, and the search is
    resumed with the exact test alone, from the proved lower end (the failed
    levels are undecided, not proved). The returned
    search reports the confirmed γ, its design, every trial and the proved
    lower bound. ``display`` prints each check as it is made.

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
    trials = TrialLog(search.trials, display=display)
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
    # Resumed from the proved lower end: the levels whose exact check failed are
    # undecided, not proved, and a search's ``lower`` counts as proved.
    resumed = search_gamma(attempt, lower=proved, tol=tol, start=gamma, display=display)
    proved_resumed = max([proved] + [t.gamma for t in resumed.trials if t.outcome == "infeasible"])
    return GammaSearch(gamma=resumed.gamma, result=resumed.result,
                       trials=(*trials, *resumed.trials), lower=search.lower,
                       gamma_lower=proved_resumed)


def reconciled(search: GammaSearch[Result], achieved: float) -> GammaSearch[Result]:
    """The search with every certificate that its own design contradicts demoted to undecided.

    A design whose loop reaches ‖T_zw‖∞ = ``achieved`` proves the optimum is at most
    that, so a level above it "proved infeasible" was a false certificate (round-off
    the certificate's error estimate missed). Such trials are logged as undecided
    with the contradiction as their reason, and ``gamma_lower`` is the largest level
    still proved (at least ``lower``, unless ``lower`` itself is contradicted).

    Examples
    --------
    >>> search = GammaSearch(1.0, None, (GammaTrial(0.9, "infeasible", "round-off"),),
    ...                      lower=0.0, gamma_lower=0.9)
    >>> reconciled(search, achieved=0.5).gamma_lower
    0.0
    """
    if not np.isfinite(achieved):
        return search
    trials = tuple(
        replace(t, outcome="undecided",
                reason=f"certificate contradicted (the design reaches {achieved:.6g}): {t.reason}")
        if t.outcome == "infeasible" and t.gamma > achieved else t
        for t in search.trials)
    proved = [t.gamma for t in trials if t.outcome == "infeasible"]
    lower = search.lower if search.lower <= achieved else 0.0
    return replace(search, trials=trials, lower=lower, gamma_lower=max([lower, *proved]))


def retried(search: Callable[[], GammaSearch[Result]], switch: Callable[[], None], tol: float,
            shared_proofs: bool = True) -> GammaSearch[Result]:
    """Run ``search``; if it is undecided or proves too little, ``switch`` and run again.

    Balanced units make most problems better conditioned, not every one (a tiny D₁₂
    at unit level makes R of (2.6.2-1) singular to working precision). The second
    run is made only where the first says its units failed: no level verified, or a
    bracket open wider than twice the proof walk's reach (:func:`search_gamma` tries
    levels down to 4^``PROOF_STEPS_BELOW`` = 256 tolerances below the optimum, 2.6 %
    for 10⁻⁴); a narrower one is the certificates' round-off just below the optimum,
    which the other units share (the bench's random n = 8 plant: [2.20847, 2.20941]
    balanced, [2.20775, 2.20943] in plant units, at twice the cost). It is also
    made where the two runs solve different problems (not ``shared_proofs``: the
    ε-regularized families of a singular D₁₂ differ between coordinates, since εQ
    with Q = I does, and either may reach the lower level). Where both runs' proofs
    are about the same problem, the result is the lower feasible level of the two
    with the higher proved lower end; where they are not, it is the run with the
    lower level, with its own proofs. Every trial of both is kept (the second
    run's marked "plant units").
    """
    try:
        first: GammaSearch[Result] | None = search()
    except UndecidedGammaError:
        first = None
    if first is not None and shared_proofs and first.gamma <= max(first.gamma_lower, 0.0) * (
            1.0 + tol) ** (2 * 4**PROOF_STEPS_BELOW):
        return first
    switch()
    try:
        second = search()
    except (UndecidedGammaError, InfeasibleGammaError):
        if first is None:
            raise
        return first                         # a verified design outranks the other run
    if first is None:
        return second
    best = min(first, second, key=lambda found: found.gamma)
    runs = (first, second) if shared_proofs else (best,)
    proved = max(found.gamma_lower for found in runs if found.gamma_lower <= best.gamma)
    marked = tuple(replace(t, reason=f"plant units: {t.reason}") for t in second.trials)
    return replace(best, trials=first.trials + marked, gamma_lower=proved)


@dataclass(frozen=True)
class LevelTests(Generic[Result]):
    """What one H∞ synthesis gives the γ engine (:func:`synthesize`).

    ``screen`` tests a level cheaply (a failed screening is undecided, not a
    proof); ``prove`` is the full test that certifies infeasibility (None when
    ``screen`` already is the full test); ``design`` returns the design exactly at
    a level, its closed-loop norm computed. ``lower`` is the a-priori lower bound,
    ``start`` gives the first level to try in the current formulation (it is asked
    again after a reformulation), ``describe`` the reason recorded for a
    feasible level, and ``reformulate`` switches the synthesis to another
    formulation of the same problem (the plant's own units) for a retry, or is
    None. ``shared_proofs`` says whether the two formulations' certificates are
    about the same problem (see :func:`retried`).
    """

    screen: Callable[[float], Result]
    prove: Callable[[float], Result] | None
    design: Callable[[float], Result]
    lower: float
    start: Callable[[], float | None]
    describe: Callable[[Result], str] | None = None
    reformulate: Callable[[], None] | None = None
    shared_proofs: bool = True


def synthesize(tests: LevelTests[Result], gamma: float | None, tol: float,
               display: bool = False) -> GammaSearch[Result]:
    """The one γ engine of the H∞ syntheses: a design at ``gamma``, or the searched optimum.

    With ``gamma`` given, the design exactly at that level (retried once in the
    other formulation if undecided). Otherwise the screened search
    (:func:`search_gamma`) with its proofs, the returned level confirmed by the
    exact design (:func:`confirm_gamma`), and, where a reformulation exists, a
    second run in it when the first stays undecided or open (:func:`retried`).

    Returns
    -------
    GammaSearch
        The level, its design, every trial and the proved lower end (at a given
        ``gamma``, one feasible trial and ``tests.lower``).

    Raises
    ------
    UndecidedGammaError
        If a given ``gamma`` is undecided in every formulation, or no search
        level could be verified.
    InfeasibleGammaError
        If a given ``gamma`` is proved infeasible.
    """
    describe = tests.describe or (lambda design: "feasible")
    if gamma is not None:
        level = check_gamma(gamma)
        try:
            design = tests.design(level)
        except UndecidedGammaError:
            if tests.reformulate is None:
                raise
            tests.reformulate()              # undecided in these units: retry in the other
            design = tests.design(level)
        return GammaSearch(gamma=level, result=design,
                           trials=(GammaTrial(level, "feasible", describe(design)),),
                           lower=tests.lower, gamma_lower=tests.lower)

    def searched() -> GammaSearch[Result]:
        return confirm_gamma(tests.design, search_gamma(
            tests.screen, lower=tests.lower, tol=tol, start=tests.start(), prove=tests.prove,
            describe=tests.describe, display=display), tol, display=display)

    if tests.reformulate is None:
        return searched()
    return retried(searched, tests.reformulate, tol, shared_proofs=tests.shared_proofs)
