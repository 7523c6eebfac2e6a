"""The warnings of :mod:`cltr`: a design that returned, but not the design one might assume.

A refusal is an exception (:mod:`cltr.errors`); a design that is returned but
deserves a second look issues a :class:`CLTRWarning` subclass and records it in
the design's ``warnings`` field, so that ``design.summary()`` repeats it. Each
message names what happened and the numbers behind it.

- :class:`ApproximateRecoveryWarning`: the observer cannot recover T_cs exactly
  (unstable plant, eq. 2.6.3-10 with K_fD₂₁ ≠ B₁); the closed loop reaches a level
  above the state-feedback γ.
- :class:`RecoveryErrorWarning`: ‖T_c − T_cs‖∞ is close to ‖T_c‖∞, so T_cs says
  little about the loop (poles at the origin moved by ``origin_shift``).
- :class:`HighGainWarning`: gains above 10⁸ because the γ search approached an
  optimum that is not attained (no control weight, D₁₂ without full column rank).
- :class:`NonMinimumPhaseWarning`: LQG/LTR on a plant with zeros in the right
  half-plane (outside the unit circle), where recovery cannot complete.
- :class:`UncertainLevelWarning`: the exact norm of the loop's realization and
  T_zw closed on the responses of P and K disagree, so the level reached is
  known only to their difference (compensator gains of 10¹¹ and more).

Silence one with the standard library, e.g.
``warnings.simplefilter("ignore", cltr.HighGainWarning)``; the design still
records it.
"""

from __future__ import annotations

import sys
import warnings
from collections.abc import Callable
from typing import Any

import control as ct
import numpy as np
from numpy.typing import NDArray

from cltr.errors import CLTRError
from cltr.norms import hinf_norm

__all__ = [
    "ApproximateRecoveryWarning",
    "CLTRWarning",
    "HighGainWarning",
    "NonMinimumPhaseWarning",
    "RecoveryErrorWarning",
    "UncertainLevelWarning",
    "caution",
    "high_gain_cautions",
    "level_cautions",
    "recovery_cautions",
    "relative_to",
    "share_of",
]

#: ‖K_c‖₂ above which a searched design is flagged (gains of 10⁸–10¹⁰ are the
#: thesis's own near-optimal designs; the conditioning suffers above this).
HIGH_GAIN = 1e8
#: ‖T_c − T_cs‖∞ / ‖T_c‖∞ above which the recovery error is flagged.
RECOVERY_ERROR_RATIO = 0.5


class CLTRWarning(UserWarning):
    """Base class of every warning issued by :mod:`cltr`."""


class ApproximateRecoveryWarning(CLTRWarning):
    """The observer recovers T_cs only approximately; the level reached exceeds γ."""


class RecoveryErrorWarning(CLTRWarning):
    """The recovery error ‖T_c − T_cs‖∞ is close to the closed-loop norm ‖T_c‖∞."""


class HighGainWarning(CLTRWarning):
    """Gains above 10⁸: the searched optimum is approached but not attained."""


class NonMinimumPhaseWarning(CLTRWarning):
    """LQG/LTR on a non-minimum-phase plant: the loop cannot be fully recovered."""


class UncertainLevelWarning(CLTRWarning):
    """Two evaluations of the level reached ‖T_zw‖∞ disagree: it is known only that well."""


#: Relative disagreement between the two evaluations of the level reached above which
#: the level is reported as uncertain.
LEVEL_RTOL = 1e-6


def level_cautions(P: Any, gamma: float, reached: float, controller: ct.StateSpace,
                   realization: ct.StateSpace) -> tuple[str, ...]:
    """The warning that the level reached is uncertain, issued and returned (or none).

    ``reached`` is ‖T_zw‖∞ of ``realization``, the loop (or T_cs) it was computed on,
    exact for that realization. It is compared with the peak of σ̄(T_zw(jω)) closed
    on the responses of the generalized plant ``P`` and ``controller``, near the
    realization's peak frequency
    (:meth:`cltr.generalized.GeneralizedPlant.closed_loop_peak`). With gains of
    10¹¹–10¹⁴ neither keeps every digit; where they differ by more than
    ``LEVEL_RTOL`` the level reached is known to that accuracy only, and γ is said
    to bound it only if it is above both.

    Examples
    --------
    >>> from cltr.generalized import GeneralizedPlant
    >>> P = GeneralizedPlant(A=[[-1.0]], B1=[[1.0]], B2=[[1.0]], C1=[[1.0]], D12=[[0.0]],
    ...                      C2=[[1.0]], D21=[[0.0]])
    >>> K = ct.ss([], [], [], [[-2.0]])
    >>> loop = P.closed_loop(K)
    >>> level_cautions(P, 1.0, hinf_norm(loop).norm, K, loop)      # the two agree
    ()
    """
    evaluated = P.closed_loop_peak(controller, hinf_norm(realization).peak_frequency)
    if not (np.isfinite(reached) and np.isfinite(evaluated)) or abs(evaluated - reached) <= (
            LEVEL_RTOL * max(reached, evaluated)):
        return ()
    spread = abs(evaluated - reached) / max(reached, evaluated)
    bound = (f"γ = {gamma:.6g} is above both" if gamma > max(reached, evaluated) else
             f"γ = {gamma:.6g} is not certified to bound it")
    return (caution(UncertainLevelWarning,
                    f"the level reached is known to {spread:.1e} only: ‖T_zw‖∞ = {reached:.7g} "
                    f"on the loop's realization, {evaluated:.7g} closed on the responses of P "
                    f"and K (the gains cost digits); {bound}"),)


def _caller_stacklevel() -> int:
    """The ``stacklevel`` of the first frame outside the library (cltr.thesis counts as outside).

    So that a warning points at the user's call, however deep in :mod:`cltr` it arose.
    """
    frame, level = sys._getframe(2), 2      # the frame that called caution
    while frame is not None:
        module = frame.f_globals.get("__name__", "")
        library = module == "cltr" or module.startswith("cltr.")
        if not library or module.startswith(("cltr.thesis", "cltr.bench")):
            return level
        frame, level = frame.f_back, level + 1
    return level


def relative_to(value: float, reference: float) -> str:
    """``value`` against ``reference`` in words a reader takes in: "+18.3%", or "157× it".

    A percentage past ±100 % ("+15649.5%") is harder to read than the factor.

    Examples
    --------
    >>> relative_to(1.183, 1.0), relative_to(157.0, 1.0), relative_to(0.5, 1.0)
    ('+18.3%', '157× it', '-50.0%')
    """
    ratio = value / reference
    return f"{ratio - 1:+.1%}" if ratio <= 2 else f"{ratio:.3g}× it"


def share_of(part: float, whole: float) -> str:
    """``part`` as a share of ``whole``: "168%" up to ten times, then "157×".

    Examples
    --------
    >>> share_of(1.68, 1.0), share_of(157.0, 1.0)
    ('168%', '157×')
    """
    ratio = part / whole
    return f"{ratio:.0%}" if ratio < 10 else f"{ratio:.3g}×"


def caution(category: type[CLTRWarning], message: str) -> str:
    """Issue ``message`` as a ``category`` warning and return the text the design records.

    The warning points at the first caller outside the library.

    Examples
    --------
    >>> import warnings
    >>> with warnings.catch_warnings():
    ...     warnings.simplefilter("ignore")
    ...     caution(HighGainWarning, "‖K_c‖ = 1e11")
    'HighGainWarning: ‖K_c‖ = 1e11'
    """
    warnings.warn(message, category, stacklevel=_caller_stacklevel())
    return f"{category.__name__}: {message}"


def recovery_cautions(recovery: str, gamma: float, reached: float, error: float
                      ) -> tuple[str, ...]:
    """The recovery warnings of an H∞/CLTR design (eq. 2.6.3-10), issued and returned.

    ``gamma`` is the state-feedback level, ``reached`` = ‖T_c‖∞ and ``error`` =
    ‖T_c − T_cs‖∞.
    """
    notes = []
    if recovery == "approximate":
        notes.append(caution(
            ApproximateRecoveryWarning,
            f"approximate recovery (K_f D21 ≠ B1 on an unstable plant): the loop reaches "
            f"‖T_c‖∞ = {reached:.6g} against the state-feedback level γ = {gamma:.6g} "
            f"({relative_to(reached, gamma)}); ‖T_c − T_cs‖∞ = {error:.3g}"))
    if reached > 0 and error >= RECOVERY_ERROR_RATIO * reached:
        why = {"origin-shift": "; the origin shift of an integrating plant recovers T_cs only "
                               "above the shifted eigenvalue's frequency",
               "approximate": "; the observer correction of the unstable modes costs this much",
               "current-estimator": "; a current estimator recovers the full-information loop "
                                    "of u = −K_c x − K_c L D21 w, not T_cs"}.get(recovery, "")
        notes.append(caution(
            RecoveryErrorWarning,
            f"‖T_c − T_cs‖∞ = {error:.6g} is {share_of(error, reached)} of ‖T_c‖∞ = "
            f"{reached:.6g} "
            f"({recovery} recovery): the state-feedback loop T_cs says little about this "
            f"loop{why}"))
    return tuple(notes)


#: The levels, relative to the searched γ, at which a tamer gain is looked for.
TAMING_FACTORS = (1.01, 1.1, 1.5, 2.0, 4.0)


def high_gain_cautions(gain: NDArray, gamma: float, D12: NDArray,
                       redesign: Callable[[float], NDArray],
                       units: Callable[[NDArray], NDArray] = np.asarray) -> tuple[str, ...]:
    """A :class:`HighGainWarning` if ‖K_c‖₂ > 10⁸, naming a γ whose gain is below it.

    The size is measured on ``units(K_c)``: the gain in the units the equations
    were solved in (balanced units, :meth:`cltr.generalized.PlantScaling.scaled_state_gain`,
    or the plant's own), so that a change of units alone never raises the warning.
    ``redesign(γ')`` returns the gain at the level γ' (it may raise a
    :class:`~cltr.errors.CLTRError`); the levels of ``TAMING_FACTORS`` are tried in
    turn. Where D₁₂ lacks full column rank (no control weight) the optimum is
    approached only as the gain grows without bound, and the message says so.
    """
    size = float(np.linalg.norm(units(gain), 2))
    if not size > HIGH_GAIN:
        return ()
    rank_deficient = not D12.size or np.linalg.matrix_rank(D12) < D12.shape[1]
    cause = ("D12 has no full column rank (no control weight), so the optimum is not "
             "attained: the gain grows without bound as γ approaches it" if rank_deficient
             else "the gain grows quickly as γ approaches the optimum")
    advice = f"no γ up to {TAMING_FACTORS[-1]}·γ tried brings it below {HIGH_GAIN:.0e}"
    for factor in TAMING_FACTORS:
        try:
            tamer = float(np.linalg.norm(units(redesign(factor * gamma)), 2))
        except CLTRError:
            continue
        if tamer <= HIGH_GAIN:
            advice = (f"the suboptimal γ = {factor * gamma:.6g} ({factor - 1:+.0%}) gives "
                      f"‖K_c‖₂ = {tamer:.3g}")
            break
    plant_units = float(np.linalg.norm(gain, 2))
    where = "" if np.isclose(plant_units, size) else f" ({plant_units:.3g} in the plant's units)"
    return (caution(HighGainWarning, f"‖K_c‖₂ = {size:.3g}{where} at γ = {gamma:.6g}: {cause}; "
                    f"{advice}"),)
