"""Direct discrete H∞/CLTR: discrete H∞ state feedback, then discrete transfer recovery.

The thesis's recommendation of section 5.2 in full: no bilinear transformation.
Step 1 is :func:`cltr.discrete_state_feedback.discrete_hinf_state_feedback`,
u[k] = −K_c x[k], with the state-feedback loop

    T_cs(z) = (C₁ − D₁₂K_c)(zI − A + B₂K_c)⁻¹B₁ + D₁₁.

Step 2 estimates the state, in one of two forms.

**Predictor estimator** x̂[k+1] = Ax̂[k] + B₂u[k] + K_f(y[k] − C₂x̂[k] − D₂₂u[k]),
u[k] = −K_c x̂[k]. With the error e = x − x̂,

    e[k+1] = (A − K_fC₂)e[k] + (B₁ − K_fD₂₁)w[k],
    T_c(z) = T_cs(z) + α(z)(zI − A + K_fC₂)⁻¹(B₁ − K_fD₂₁),
    α(z) = (C₁ − D₁₂K_c)(zI − A + B₂K_c)⁻¹B₂K_c + D₁₂K_c,

the discrete counterpart of (2.6.3-10), term for term. So **K_fD₂₁ = B₁ recovers
T_cs exactly**, admissible when A − B₁D₂₁⁻¹C₂ is Schur stable. The controller is
K(z) = −K_c(zI − A + B₂K_c + K_fC₂ − K_fD₂₂K_c)⁻¹K_f, strictly proper: u[k]
does not use y[k].

**Current estimator** x̄[k] = x̂[k] + L(y[k] − C₂x̂[k] − D₂₂u[k]), u[k] = −K_c x̄[k],
x̂[k+1] = Ax̄[k] + B₂u[k] (D₂₂ cancels from the error). Now

    e[k+1] = A(I − LC₂)e[k] + (B₁ − ALD₂₁)w[k],
    u[k] = −K_c x[k] + K_c(I − LC₂)e[k] − K_cLD₂₁ w[k],

so the condition has the one-step structure of section 3.4.1, **A L D₂₁ = B₁**
(the predictor gain K_fᴾ = AL = B₁D₂₁⁻¹, L = A⁻¹B₁D₂₁⁻¹), with the same error
dynamics A(I − LC₂) = A − B₁D₂₁⁻¹C₂. But it does not recover T_cs: the error is
not excited, and the loop is the *full-information* loop of
u[k] = −K_c x[k] − K_cLD₂₁ w[k],

    T_c(z) = T_fi(z) = T_cs(z) − [(C₁ − D₁₂K_c)(zI − A + B₂K_c)⁻¹B₂ + D₁₂] K_cLD₂₁,

because y[k] carries w[k] within the step. T_c = T_cs would need K_cLD₂₁ = 0 as
well, which K_c A⁻¹B₁ ≠ 0 forbids for an invertible D₂₁.

The unstable cases follow the continuous design (:func:`cltr.recovery.observer_plan`):
eigenvalues of A − B₁D₂₁⁻¹C₂ at z = 1 (integrators) are moved to e^{λT} in the
design model (``origin_shift`` = λ, the same keyword as the continuous design,
mapped by z = e^{sT}); other unstable ones get the minimum-norm correction, inside
the radius e^{−margin·T}.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import control as ct
import numpy as np
from numpy.typing import NDArray

from cltr.diagnostics import recovery_cautions
from cltr.discrete_state_feedback import (
    DiscreteHinfStateFeedbackDesign,
    discrete_hinf_state_feedback,
)
from cltr.errors import ParameterError, PlantAssumptionError
from cltr.generalized import GeneralizedPlant, require_generalized
from cltr.lti import named_controller
from cltr.observer_design import MinimumNormGain
from cltr.recovery import (
    Recovery,
    observer_compensator,
    observer_plan,
    reached_level,
    recovery_loops,
)
from cltr.renames import renamed_attribute
from cltr.report import RecoveredDesign
from cltr.validation import is_numerically_singular

__all__ = [
    "DiscreteHinfCLTRDirectDesign",
    "current_estimator_compensator",
    "discrete_hinf_cltr_direct",
    "full_information_loop",
]

Estimator = Literal["predictor", "current"]


@dataclass(frozen=True, repr=False)
class DiscreteHinfCLTRDirectDesign(RecoveredDesign):
    """A direct discrete H∞/CLTR design (section 5.2, no bilinear transformation).

    Attributes
    ----------
    gamma
        Step 1's discrete state-feedback level γ, the proved bracket's upper end;
        the loop reaches ``closed_loop_norm``.
    Kc
        The discrete H∞ state-feedback gain (u[k] = −K_c x̂[k] or −K_c x̄[k]).
    Kf
        The predictor gain K_fᴾ (K_fᴾD₂₁ = B₁ for perfect recovery).
    L
        The current-estimator gain L = A⁻¹K_fᴾ (``None`` for the predictor).
    estimator
        ``"predictor"`` or ``"current"``.
    controller
        K(z), used as u = K(z)y (inputs ``y[i]``, outputs ``u[i]``).
    closed_loop
        T_c(z): the true plant closed by ``controller``.
    state_feedback_loop
        T_cs(z) for the true plant and K_c.
    recovered_loop
        The loop the estimator recovers exactly when the error is not excited:
        T_cs(z) (predictor) or the full-information loop T_fi(z) (current).
    recovery_error
        ‖T_c − T_cs‖∞ on the unit circle, exact.
    closed_loop_norm
        ‖T_c‖∞ on the unit circle, exact.
    recovery
        ``"perfect"``, ``"origin-shift"`` or ``"approximate"``: the case of the error
        dynamics A − B₁D₂₁⁻¹C₂ (perfect: the error is never excited).
    state_feedback
        The step-1 design (on the design model).
    observer_gain_design
        For approximate recovery, the minimum-norm correction.
    warnings
        The :mod:`cltr.diagnostics` warnings the design issued, as text.
    """

    gamma: float
    Kc: NDArray[np.float64]
    Kf: NDArray[np.float64]
    L: NDArray[np.float64] | None
    estimator: Estimator
    controller: ct.StateSpace
    closed_loop: ct.StateSpace
    state_feedback_loop: ct.StateSpace
    recovered_loop: ct.StateSpace
    recovery_error: float
    closed_loop_norm: float
    recovery: Recovery
    state_feedback: DiscreteHinfStateFeedbackDesign
    observer_gain_design: MinimumNormGain | None
    warnings: tuple[str, ...] = ()


def current_estimator_compensator(P: GeneralizedPlant, Kc: NDArray, L: NDArray
                                  ) -> ct.StateSpace:
    """K(z) of the current estimator: u[k] = −K_c x̄[k], x̄[k] = x̂[k] + L(y[k] − C₂x̂[k] − D₂₂u[k]).

    With x̂[k+1] = Ax̄[k] + B₂u[k]. The measurement update uses u[k] through D₂₂,
    an algebraic loop solved by M = (I − K_cLD₂₂)⁻¹: u = M(−K_c(I − LC₂)x̂ − K_cLy).
    For D₂₂ = 0: A_K = (A − B₂K_c)(I − LC₂), B_K = (A − B₂K_c)L,
    C_K = −K_c(I − LC₂), D_K = −K_cL. The error dynamics do not depend on D₂₂.

    Raises
    ------
    PlantAssumptionError
        If I − K_cLD₂₂ is singular (the loop through D₂₂ is ill-posed).

    Examples
    --------
    >>> P = GeneralizedPlant(A=[[0.5]], B1=[[1.0]], B2=[[1.0]], C1=[[1.0]], C2=[[1.0]],
    ...                      D21=[[1.0]], dt=1.0)
    >>> current_estimator_compensator(P, np.array([[0.2]]), np.array([[2.0]])).D
    array([[-0.4]])
    """
    loop = np.eye(P.nu) - Kc @ L @ P.D22
    if is_numerically_singular(loop):
        raise PlantAssumptionError("the current estimator's loop through D22 is ill-posed: "
                                   "I − K_c L D22 is singular")
    M = np.linalg.inv(loop)
    update = np.eye(P.n) - L @ P.C2
    C_K, D_K = -M @ Kc @ update, -M @ Kc @ L
    drive = P.B2 - P.A @ L @ P.D22                    # x̂[k+1] = A x̄ + B2 u
    return ct.ss(P.A @ update + drive @ C_K, P.A @ L + drive @ D_K, C_K, D_K, P.dt)


def full_information_loop(P: GeneralizedPlant, Kc: NDArray, Kw: NDArray) -> ct.StateSpace:
    """T_fi(z) of u[k] = −K_c x[k] − K_w w[k], the loop a current estimator recovers.

    (C₁ − D₁₂K_c)(zI − A + B₂K_c)⁻¹(B₁ − B₂K_w) + D₁₁ − D₁₂K_w; with K_w = 0 it is T_cs.

    Examples
    --------
    >>> P = GeneralizedPlant(A=[[0.5]], B1=[[1.0]], B2=[[1.0]], C1=[[1.0]], dt=1.0)
    >>> float(full_information_loop(P, np.array([[0.5]]), np.array([[1.0]])).dcgain())
    0.0
    """
    return ct.ss(P.A - P.B2 @ Kc, P.B1 - P.B2 @ Kw, P.C1 - P.D12 @ Kc, P.D11 - P.D12 @ Kw,
                 P.dt)


def discrete_hinf_cltr_direct(P: GeneralizedPlant, gamma: float | None = None, *,
                     estimator: Estimator = "predictor", tol: float = 1e-4,
                     origin_shift: float = -1e-3, observer_margin: float = 1.0,
                     balance: bool = True, display: bool = False) -> DiscreteHinfCLTRDirectDesign:
    """Direct discrete H∞/CLTR: discrete H∞ state feedback, then a discrete estimator.

    Parameters
    ----------
    P
        Discrete generalized plant (``dt`` > 0) with D₂₁ square and invertible,
        e.g. :func:`cltr.generalized.augment` of a discrete plant and weights.
    gamma
        State-feedback level γ; ``None`` searches the optimum to ``tol``.
    estimator
        ``"predictor"`` (recovers T_cs exactly for a stable plant) or
        ``"current"`` (uses y[k] in u[k]; recovers the full-information loop).
    tol
        Relative tolerance of the γ search.
    balance
        Solve in balanced units (default); as for
        :func:`cltr.discrete_state_feedback.discrete_hinf_state_feedback`.
    display
        Print each γ tested, as it is tested.
    origin_shift
        The λ < 0 to which eigenvalues of A − B₁D₂₁⁻¹C₂ at z = 1 are moved, as
        z = e^{λT}, in the design model.
    observer_margin
        Other unstable modes are moved inside ∣z∣ ≤ e^{−margin·T}.

    Warns
    -----
    ApproximateRecoveryWarning, RecoveryErrorWarning, HighGainWarning
        As :func:`cltr.recovery.hinf_cltr`, with the norms on the unit circle.

    Raises
    ------
    TimeDomainError
        If P is continuous.
    ParameterError
        If ``estimator`` is unknown.
    PlantAssumptionError
        If D₂₁ is not invertible, or, for the current estimator, A is singular
        (L = A⁻¹K_fᴾ) or I − K_cLD₂₂ is.
    UnstableSystemError
        If the loop closed on the true plant is not stable.

    Examples
    --------
    >>> import control as ct
    >>> from cltr.generalized import augment
    >>> Gz = ct.c2d(ct.ss(ct.tf([1.0], [1.0, 1.0])), 0.1)
    >>> P = augment(Gz, ws=ct.c2d(ct.tf([1.0], [1.0, 0.01]), 0.1, "tustin"), wks=0.1)
    >>> design = discrete_hinf_cltr_direct(P)
    >>> design.recovery, bool(design.recovery_error < 1e-8 * design.closed_loop_norm)
    ('perfect', True)
    """
    P = require_generalized(P, "discrete_hinf_cltr_direct")
    P.require_domain("discrete", "discrete_hinf_cltr_direct")
    if estimator not in ("predictor", "current"):
        raise ParameterError(f"estimator must be 'predictor' or 'current', got {estimator!r}")
    plan = observer_plan(P, "discrete_hinf_cltr_direct", origin_shift, observer_margin)
    design_plant, recovery, Kf, gain_design = plan
    L = None
    if estimator == "current":
        if is_numerically_singular(design_plant.A):
            raise PlantAssumptionError(
                "the current estimator needs A invertible (L = A⁻¹K_f with K_f D21 = B1); "
                "A has an eigenvalue at z = 0 (a pure delay): use estimator='predictor'")
        L = np.linalg.solve(design_plant.A, Kf)
    state_feedback = discrete_hinf_state_feedback(design_plant, gamma, tol=tol, balance=balance,
                                                  display=display)
    Kc = state_feedback.Kc
    if L is None:
        compensator = observer_compensator(design_plant, Kc, Kf)
        recovered = P.state_feedback_closed_loop(Kc)
    else:
        compensator = current_estimator_compensator(design_plant, Kc, L)
        recovered = full_information_loop(P, Kc, Kc @ L @ P.D21)
    controller = named_controller(compensator, "y")
    closed, target, error = recovery_loops(P, plan, controller, Kc, predictor=L is None,
                                           label=f"direct discrete H∞/CLTR ({estimator} estimator)")
    reached = reached_level(closed, target, error)
    notes = recovery_cautions(recovery if L is None else "current-estimator",
                              state_feedback.gamma, reached, error)
    return DiscreteHinfCLTRDirectDesign(
        gamma=state_feedback.gamma, Kc=Kc, Kf=Kf, L=L, estimator=estimator,
        controller=controller, closed_loop=closed, state_feedback_loop=target,
        recovered_loop=recovered, recovery_error=error, closed_loop_norm=reached,
        recovery=recovery, state_feedback=state_feedback, observer_gain_design=gain_design,
        warnings=state_feedback.warnings + notes)


def __getattr__(name: str) -> object:
    """An old name of this module, renamed for one naming scheme (:mod:`cltr.renames`)."""
    return renamed_attribute(__name__, name)
