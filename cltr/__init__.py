"""cltr — H∞ state feedback with closed-loop transfer recovery, and LQG/LTR.

A small library implementing the algorithms of the 1991 M.S. thesis
*H∞ state feedback with closed-loop transfer recovery (H∞/CLTR) design
method* (H. N. Al-Dawaish, KFUPM), on numpy, scipy and python-control.

Sign conventions
----------------
Every controller K(s) returned by :mod:`cltr` is used in **negative feedback
on the error** e = r − y:

    u = K(s) e,   e = r − y,   y = G(s) u,

so the loop transfer function broken at the plant output is G K, the
sensitivity is S = (I + GK)⁻¹ (eq. 2.3.1-4) and the complementary sensitivity
T = GK(I + GK)⁻¹ (eq. 2.3.1-5). The LQG/LTR compensator is therefore
K(s) = K_c(sI − A + BK_c + K_fC)⁻¹K_f with a plus sign (section 2.4.2.2), and
the target loop broken at the plant input is L(s) = K_c(sI − A)⁻¹B, which the
recovered loop K(s)G(s) approaches. State feedback is u = −K_c x.

The H∞ controllers close a generalized plant P as u = K(s)y (the lower LFT of
eq. 2.5.1-4). For the mixed-sensitivity plants of :func:`~cltr.generalized.augment` the
measurement is y = e = r − y_p, so this is the same convention; the H∞/CLTR
compensator is K(s) = −K_c(sI − A + B₂K_c + K_fC₂)⁻¹K_f, the thesis's formula
of section 2.6.3, with C₂ = −C_p carrying the sign of e.

Errors and warnings
-------------------
A design that returns but deserves a second look issues a
:class:`~cltr.diagnostics.CLTRWarning` (approximate recovery, a recovery error
close to the level reached, gains above 10⁸, a non-minimum-phase LQG/LTR plant)
and records it in its ``warnings``; ``design.summary()`` repeats them.

Every refusal is a :class:`~cltr.errors.CLTRError` whose message names the
condition that failed (dimensions, NaN, time domain, stabilizability, Riccati
verification, ...). A numerical failure is never reported as a verdict: a γ is
*infeasible* (:class:`~cltr.errors.InfeasibleGammaError`) only with a
certificate clear of round-off, and *undecided*
(:class:`~cltr.errors.UndecidedGammaError`) otherwise; every H∞ design carries
the bracket [``gamma_lower``, ``gamma``] of what was proved.
"""

from cltr.bilinear import w_to_z, z_to_w
from cltr.comparison import SystemComparison, compare_systems
from cltr.delayed_loop import DelayedLoopShapingDesign, delayed_loop_shaping
from cltr.diagnostics import (
    ApproximateRecoveryWarning,
    CLTRWarning,
    HighGainWarning,
    NonMinimumPhaseWarning,
    RecoveryErrorWarning,
    UncertainLevelWarning,
)
from cltr.discrete import (
    DiscreteHinfCLTRDesign,
    DiscreteLQGLTRDesign,
    SimplifiedSISOLTRDesign,
    discrete_hinf_cltr,
    discrete_kalman_equality,
    discrete_lqg_ltr,
    discrete_lqr,
    multiplicative_uncertainty_bound,
    simplified_siso_ltr,
    zoh_family,
)
from cltr.discrete_recovery import DiscreteHinfCLTRDirectDesign, discrete_hinf_cltr_direct
from cltr.discrete_state_feedback import (
    DiscreteHinfStateFeedbackDesign,
    discrete_hinf_state_feedback,
)
from cltr.errors import (
    ArgumentTypeError,
    CLTRError,
    ConvergenceError,
    DesignFileError,
    DimensionError,
    InfeasibleGammaError,
    NonFiniteError,
    ParameterError,
    PlantAssumptionError,
    RiccatiAccuracyError,
    RiccatiError,
    RiccatiNoSolutionError,
    StabilizabilityError,
    TimeDomainError,
    UndecidedGammaError,
    UnstableSystemError,
)
from cltr.extrema import (
    largest_loop_gap,
    margin_function,
    refined_extremum,
    robust_stability_margin,
    threshold_crossings,
)
from cltr.generalized import GeneralizedPlant, augment
from cltr.hinf import HinfDesign, hinf_dgkf
from cltr.loop_shaping import NcfLoopShapingDesign, NcfMargin, ncf_loop_shaping, ncf_margin
from cltr.lti import (
    InternalStability,
    balanced_frequency_response,
    bandwidth,
    crossing_frequencies,
    frequency_grid,
    frequency_response,
    internal_stability,
    is_stable,
    loop_sensitivities,
    loop_sensitivity_responses,
    named_controller,
    singular_values,
)
from cltr.ltr import (
    KalmanBucyFilter,
    KalmanEquality,
    LQGLTRDesign,
    LQRDesign,
    crossover_estimate,
    kalman_bucy_filter,
    kalman_equality,
    lqg_compensator,
    lqg_ltr,
    lqr_loop_shaping,
)
from cltr.mixed_sensitivity import mixed_sensitivity
from cltr.norms import HinfNorm, difference_norm, hinf_norm, linf_norm
from cltr.observer_design import appendix_a_observer, minimum_norm_observer_gain
from cltr.observers import (
    LuenbergerObserver,
    full_order_observer,
    minimal_order_observer,
    minimal_order_recovery_gain,
    recovery_error,
    recovery_error_response,
    state_feedback_loop,
)
from cltr.realization import balance_states, balanced, minimal_realization
from cltr.recovery import (
    HinfCLTRDesign,
    hinf_cltr,
    observer_compensator,
    reached_level,
    recovery_error_system,
)
from cltr.reduction import (
    ControllerReduction,
    checked_difference_norm,
    hankel_singular_values,
    reduce_controller,
)
from cltr.renames import renamed_attribute
from cltr.riccati import RiccatiSolution, solve_care, solve_dare
from cltr.sampled_data import SampledDataGain, prewarped_weight, sampled_data_gain
from cltr.shaping import IntegralAction, integral_action
from cltr.state_feedback import (
    HinfStateFeedbackDesign,
    hinf_state_feedback,
    solve_at,
    zhou_khargonekar_data,
)
from cltr.storage import load_design, save_design
from cltr.validation import as_positive, as_statespace

__version__ = "0.1.0"

__all__ = [
    "ApproximateRecoveryWarning",
    "ArgumentTypeError",
    "CLTRError",
    "CLTRWarning",
    "ControllerReduction",
    "ConvergenceError",
    "DelayedLoopShapingDesign",
    "DesignFileError",
    "DimensionError",
    "DiscreteHinfCLTRDesign",
    "DiscreteHinfCLTRDirectDesign",
    "DiscreteHinfStateFeedbackDesign",
    "DiscreteLQGLTRDesign",
    "GeneralizedPlant",
    "HighGainWarning",
    "HinfCLTRDesign",
    "HinfDesign",
    "HinfNorm",
    "HinfStateFeedbackDesign",
    "InfeasibleGammaError",
    "IntegralAction",
    "InternalStability",
    "KalmanBucyFilter",
    "KalmanEquality",
    "LQGLTRDesign",
    "LQRDesign",
    "LuenbergerObserver",
    "NcfLoopShapingDesign",
    "NcfMargin",
    "NonFiniteError",
    "NonMinimumPhaseWarning",
    "ParameterError",
    "PlantAssumptionError",
    "RecoveryErrorWarning",
    "RiccatiAccuracyError",
    "RiccatiError",
    "RiccatiNoSolutionError",
    "RiccatiSolution",
    "SampledDataGain",
    "SimplifiedSISOLTRDesign",
    "StabilizabilityError",
    "SystemComparison",
    "TimeDomainError",
    "UncertainLevelWarning",
    "UndecidedGammaError",
    "UnstableSystemError",
    "appendix_a_observer",
    "as_positive",
    "as_statespace",
    "augment",
    "balance_states",
    "balanced",
    "balanced_frequency_response",
    "bandwidth",
    "checked_difference_norm",
    "compare_systems",
    "crossing_frequencies",
    "crossover_estimate",
    "delayed_loop_shaping",
    "difference_norm",
    "discrete_hinf_cltr",
    "discrete_hinf_cltr_direct",
    "discrete_hinf_state_feedback",
    "discrete_kalman_equality",
    "discrete_lqg_ltr",
    "discrete_lqr",
    "frequency_grid",
    "frequency_response",
    "full_order_observer",
    "hankel_singular_values",
    "hinf_cltr",
    "hinf_dgkf",
    "hinf_norm",
    "hinf_state_feedback",
    "integral_action",
    "internal_stability",
    "is_stable",
    "kalman_bucy_filter",
    "kalman_equality",
    "largest_loop_gap",
    "linf_norm",
    "load_design",
    "loop_sensitivities",
    "loop_sensitivity_responses",
    "lqg_compensator",
    "lqg_ltr",
    "lqr_loop_shaping",
    "margin_function",
    "minimal_order_observer",
    "minimal_order_recovery_gain",
    "minimal_realization",
    "minimum_norm_observer_gain",
    "mixed_sensitivity",
    "multiplicative_uncertainty_bound",
    "named_controller",
    "ncf_loop_shaping",
    "ncf_margin",
    "observer_compensator",
    "prewarped_weight",
    "reached_level",
    "recovery_error",
    "recovery_error_response",
    "recovery_error_system",
    "reduce_controller",
    "refined_extremum",
    "robust_stability_margin",
    "sampled_data_gain",
    "save_design",
    "simplified_siso_ltr",
    "singular_values",
    "solve_at",
    "solve_care",
    "solve_dare",
    "state_feedback_loop",
    "threshold_crossings",
    "w_to_z",
    "z_to_w",
    "zhou_khargonekar_data",
    "zoh_family",
]


def __getattr__(name: str) -> object:
    """An old name of the package, renamed for one naming scheme (:mod:`cltr.renames`)."""
    return renamed_attribute(__name__, name)
