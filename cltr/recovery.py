"""H∞ state feedback with closed-loop transfer recovery, H∞/CLTR (thesis sections 2.6.1, 2.6.3).

Step 1 designs the H∞ state-feedback gain K_c (:func:`cltr.state_feedback.hinf_state_feedback`).
Step 2 estimates the state with the full-order observer (2.6.1-3),
x̂' = (A − K_fC₂)x̂ + K_f y + B₂u, u = −K_c x̂. With it the closed loop is

    T_c(s) = T_cs(s) + α(s)(B₁ − K_fD₂₁),                          (2.6.3-10)

so K_fD₂₁ = B₁ recovers T_cs exactly; for the mixed-sensitivity plants of
section 2.5.5.1 (D₂₁ = I) that is **K_f = B₁**, admissible when A − B₁C₂ is
stable, i.e. when the plant (and the weights) are stable. The controller is

    K(s) = −K_c(sI − A + B₂K_c + K_fC₂)⁻¹K_f,

used as u = K(s)y with y = e = r − y_p: the same negative-feedback convention
as every other :mod:`cltr` controller. Two cases the thesis treats when
A − B₁D₂₁⁻¹C₂ is not stable:

- **poles at the origin** only: the design model's zero eigenvalues are moved
  to a small λ < 0 (``origin_shift``), the design is done on that model, and
  the loop is then closed on the true plant;
- **other unstable poles**: approximate recovery with K_f = B₁D₂₁⁻¹ + ΔK,
  where ΔK acts only on the unstable modes and ‖ΔK‖_F is minimized subject to
  A − K_fC₂ being stable (appendix A), see :mod:`cltr.observer_design`.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Literal, NamedTuple

import control as ct
import numpy as np
from numpy.typing import NDArray

from cltr.diagnostics import level_cautions, recovery_cautions
from cltr.errors import ParameterError, PlantAssumptionError, UnstableSystemError
from cltr.generalized import GeneralizedPlant, require_generalized
from cltr.lti import named_controller
from cltr.norms import hinf_norm
from cltr.observer_design import MinimumNormGain, minimum_norm_observer_gain
from cltr.report import RecoveredDesign
from cltr.state_feedback import HinfStateFeedbackDesign, hinf_state_feedback
from cltr.validation import as_positive, is_numerically_singular, unstable_region

__all__ = ["HinfCLTRDesign", "ObserverPlan", "hinf_cltr", "observer_compensator",
           "observer_plan", "reached_level", "recovered_design", "recovery_error_system",
           "recovery_loops"]

Recovery = Literal["perfect", "origin-shift", "approximate"]


@dataclass(frozen=True, repr=False)
class HinfCLTRDesign(RecoveredDesign):
    """An H∞/CLTR design.

    Attributes
    ----------
    gamma
        The state-feedback level γ of step 1 (the upper end of the proved
        bracket). The level the controller reaches is ``closed_loop_norm``: equal
        to ‖T_cs‖∞ < γ for perfect recovery, above it for approximate recovery.
    Kc
        H∞ state-feedback gain (u = −K_c x̂).
    Kf
        Observer gain.
    controller
        K(s) = −K_c(sI − A + B₂K_c + K_fC₂)⁻¹K_f, used as u = K(s)y (inputs
        ``y[i]``, outputs ``u[i]``).
    closed_loop
        T_c: the true plant closed by ``controller``.
    state_feedback_loop
        T_cs of eq. (2.6.2-3) for the true plant and K_c.
    recovery_error
        ‖T_c − T_cs‖∞, exact.
    closed_loop_norm
        ‖T_c‖∞, exact.
    recovery
        ``"perfect"``, ``"origin-shift"`` or ``"approximate"``.
    state_feedback
        The step-1 design (on the design model).
    observer_gain_design
        For approximate recovery, the minimum-norm correction and its baseline.
    warnings
        The :mod:`cltr.diagnostics` warnings the design issued, as text.
    """

    gamma: float
    Kc: NDArray[np.float64]
    Kf: NDArray[np.float64]
    controller: ct.StateSpace
    closed_loop: ct.StateSpace
    state_feedback_loop: ct.StateSpace
    recovery_error: float
    closed_loop_norm: float
    recovery: Recovery
    state_feedback: HinfStateFeedbackDesign
    observer_gain_design: MinimumNormGain | None
    warnings: tuple[str, ...] = ()


def observer_compensator(P: GeneralizedPlant, Kc: NDArray, Kf: NDArray) -> ct.StateSpace:
    """K(s) = −K_c(sI − A + B₂K_c + K_fC₂ − K_fD₂₂K_c)⁻¹K_f from (2.6.1-2), (2.6.1-3).

    The observer subtracts the feedthrough D₂₂u from y; with D₂₂ = 0 (the
    thesis's assumption) this is the thesis's formula.

    Examples
    --------
    >>> P = GeneralizedPlant(A=[[-1.0]], B1=[[1.0]], B2=[[1.0]], C1=[[1.0]],
    ...                      C2=[[-1.0]], D21=[[1.0]])
    >>> K = observer_compensator(P, np.array([[2.0]]), np.array([[1.0]]))
    >>> float(K.dcgain())
    -1.0
    """
    P.require_measurement()
    A_K = P.A - P.B2 @ Kc - Kf @ P.C2 + Kf @ P.D22 @ Kc
    return ct.ss(A_K, Kf, -Kc, np.zeros((P.nu, P.ny)), P.dt)


def recovery_error_system(P: GeneralizedPlant, Kc: NDArray, Kf: NDArray) -> ct.StateSpace:
    """T_c − T_cs for the observer compensator on P, in the coordinates (x − x_cs, x − x̂).

    With d = x − x_cs (the loop's plant state minus the state-feedback loop's)
    and e = x − x̂ (the observer error), the plant and the target share the
    dynamics A − B₂K_c and cancel exactly:

        ḋ = (A − B₂K_c)d + B₂K_c e,   ė = (A − K_fC₂)e + (B₁ − K_fD₂₁)w,
        T_c − T_cs:  z − z_cs = (C₁ − D₁₂K_c)d + D₁₂K_c e,

    a 2n-state realization of the 3n-state difference, and exactly zero when
    K_fD₂₁ = B₁ (the perfect recovery of section 2.6.1).

    Examples
    --------
    >>> P = GeneralizedPlant(A=[[-1.0]], B1=[[1.0]], B2=[[1.0]], C1=[[1.0]],
    ...                      C2=[[-1.0]], D21=[[1.0]])
    >>> float(np.abs(recovery_error_system(P, np.array([[2.0]]), P.B1).B).max())
    0.0
    """
    n = P.n
    A = np.block([[P.A - P.B2 @ Kc, P.B2 @ Kc], [np.zeros((n, n)), P.A - Kf @ P.C2]])
    B = np.vstack([np.zeros((n, P.nw)), P.B1 - Kf @ P.D21])
    C = np.hstack([P.C1 - P.D12 @ Kc, P.D12 @ Kc])
    return ct.ss(A, B, C, np.zeros((P.nz, P.nw)), P.dt)


class ObserverPlan(NamedTuple):
    """The observer step of H∞/CLTR, chosen before the state feedback is designed.

    ``design_plant`` is P, or P with its boundary eigenvalues of A − B₁D₂₁⁻¹C₂
    shifted (origin shift); ``Kf`` the observer gain (predictor form); ``gain_design``
    the minimum-norm correction of approximate recovery.
    """

    design_plant: GeneralizedPlant
    recovery: Recovery
    Kf: NDArray[np.float64]
    gain_design: MinimumNormGain | None


def observer_plan(P: GeneralizedPlant, method: str, origin_shift: float,
                  observer_margin: float) -> ObserverPlan:
    """The recovery case of section 2.6.3 for P, continuous or discrete, and its observer gain.

    K_f = B₁D₂₁⁻¹ makes the error dynamics A − K_fC₂ = A − B₁D₂₁⁻¹C₂, in either
    domain (eq. 2.6.3-10 and its discrete counterpart). If that matrix is stable
    the recovery is **perfect**. If its only unstable eigenvalues lie on the
    boundary at s = 0 (z = 1 in discrete time), they are moved in the design
    model to λ = ``origin_shift`` (to z = e^{λT}): **origin-shift**. Otherwise
    K_f = B₁D₂₁⁻¹ + ΔK with the minimum-norm ΔK that moves the unstable modes to
    Re s ≤ −``observer_margin`` (∣z∣ ≤ e^{−margin·T}): **approximate**.

    Raises
    ------
    ParameterError
        If ``origin_shift`` is not a finite λ < 0 or ``observer_margin`` ≤ 0.
    PlantAssumptionError
        If D₂₁ is not square and invertible.
    StabilizabilityError
        If (A, B₂) is not stabilizable or (A, C₂) not detectable.
    """
    P.require_measurement()
    if not (np.isfinite(origin_shift) and origin_shift < 0):
        raise ParameterError(f"origin_shift must be a finite λ < 0 (the point the origin "
                             f"eigenvalues move to), got {origin_shift}")
    observer_margin = as_positive("observer_margin", observer_margin)
    if P.ny != P.nw or is_numerically_singular(P.D21):
        raise PlantAssumptionError(
            f"{method} needs D21 square and invertible (D21 = I for a mixed-sensitivity plant), "
            f"so that K_f D21 = B1 can recover T_cs; D21 is {P.D21.shape[0]}×{P.D21.shape[1]}")
    P.require_hinf_assumptions(method, measured=True)
    recovering_gain = P.B1 @ np.linalg.inv(P.D21)
    error_dynamics = P.A - recovering_gain @ P.C2
    eigenvalues = np.linalg.eigvals(error_dynamics)
    unstable = unstable_region(eigenvalues, P.domain)
    if not unstable.any():
        return ObserverPlan(P, "perfect", recovering_gain, None)
    scale = max(1.0, float(np.abs(eigenvalues).max()))
    boundary_point = 1.0 if P.dt else 0.0            # s = 0 or z = 1
    on_point = np.abs(eigenvalues - boundary_point) <= 1e-9 * scale
    if np.all(on_point[unstable]):
        target = np.exp(origin_shift * P.dt) if P.dt else origin_shift
        projector = _eigen_projector(error_dynamics, boundary_point, 1e-9 * scale)
        shifted = replace(P, A=P.A + (target - boundary_point) * projector)
        return ObserverPlan(shifted, "origin-shift", recovering_gain, None)
    gain_design = minimum_norm_observer_gain(error_dynamics, P.C2, observer_margin, P.dt)
    return ObserverPlan(P, "approximate", recovering_gain + gain_design.gain, gain_design)


def recovery_loops(P: GeneralizedPlant, plan: ObserverPlan, controller: ct.StateSpace,
                   Kc: NDArray, *, predictor: bool, label: str
                   ) -> tuple[ct.StateSpace, ct.StateSpace, float]:
    """T_c (checked stable), T_cs and ‖T_c − T_cs‖∞ for an observer controller on the true P.

    The error is computed from the 2n-state :func:`recovery_error_system` where
    the predictor observer's model is the plant's (its error dynamics do not depend
    on D₂₂, which the observer subtracts), and from the full difference otherwise
    (origin shift, a current estimator). In the first case stability is decided by
    the separation principle — the loop's poles are those of A − B₂K_c and of
    A − K_fC₂ — and not from the 2n × 2n loop matrix, whose computed eigenvalues
    are round-off when K_c reaches 10¹⁶ (a stable loop was once refused that way).

    Raises
    ------
    UnstableSystemError
        If the loop closed on the true plant is not internally stable.
    """
    closed = P.closed_loop(controller)       # its state matrix is the loop's: plant + observer
    separated = predictor and plan.design_plant is P
    if separated:
        # Separation: in (x, x − x̂) the loop is block triangular, so its poles are those of
        # A − B₂K_c and A − K_fC₂ — two n × n problems, where the 2n × 2n matrix with gains
        # of 10¹⁶ has eigenvalues that are round-off.
        poles = np.concatenate([np.linalg.eigvals(P.A - P.B2 @ Kc),
                                np.linalg.eigvals(P.A - plan.Kf @ P.C2)])
    else:
        poles = closed.poles()
    if unstable_region(poles, P.domain).any():
        worst = (f"max |z| = {np.abs(poles).max():.6g}" if P.dt
                 else f"max Re s = {poles.real.max():.3g}")
        raise UnstableSystemError(f"the {label} loop closed on the true plant is not internally "
                                  f"stable ({plan.recovery} recovery); {worst}")
    target = P.state_feedback_closed_loop(Kc)
    if predictor and plan.design_plant is P:
        error = hinf_norm(recovery_error_system(P, Kc, plan.Kf)).norm
    else:
        error = hinf_norm(closed - target).norm
    return closed, target, error


def reached_level(closed: ct.StateSpace, target: ct.StateSpace, error: float) -> float:
    """‖T_c‖∞, the level the controller reaches: ‖T_cs‖∞ when the recovery error is exactly zero.

    An exactly zero error means T_c = T_cs as transfer functions (the observer
    error is uncontrollable from w, K_fD₂₁ = B₁), so the norm is taken on the
    n-state T_cs rather than on the 2n-state loop, whose realization carries
    the compensator's gains; otherwise on the loop.
    """
    return hinf_norm(_level_system(closed, target, error)).norm


def _level_system(closed: ct.StateSpace, target: ct.StateSpace, error: float) -> ct.StateSpace:
    """The realization :func:`reached_level` takes the norm on: T_cs if the error is 0, else T_c."""
    return target if error == 0.0 else closed


def _eigen_projector(M: NDArray, point: float, tol: float) -> NDArray:
    """Spectral projector of M onto its eigenvalues at ``point`` (0, or 1 in discrete time)."""
    values, right = np.linalg.eig(M)
    at_origin = np.abs(values - point) <= tol
    left = np.linalg.inv(right)
    projector = right[:, at_origin] @ left[at_origin, :]
    return np.real_if_close(projector, tol=1e6).real


def hinf_cltr(P: GeneralizedPlant, gamma: float | None = None, *, tol: float = 1e-4,
              origin_shift: float = -1e-3, observer_margin: float = 1.0,
              balance: bool = True, eps_choice: str = "largest",
              display: bool = False) -> HinfCLTRDesign:
    """Design an H∞/CLTR controller: H∞ state feedback, then closed-loop transfer recovery.

    Parameters
    ----------
    P
        Generalized plant with D₂₁ square and invertible (D₂₁ = I for
        :func:`cltr.generalized.augment`).
    gamma
        State-feedback level γ; ``None`` searches the optimum to ``tol``.
    tol
        Relative tolerance of the γ search.
    origin_shift
        The λ < 0 to which eigenvalues of A − B₁D₂₁⁻¹C₂ at the origin are moved
        in the design model (section 2.6.3).
    observer_margin
        For other unstable plants, the observer poles of the unstable part must
        have real part ≤ −``observer_margin``. The infimum of ‖ΔK‖_F is not
        attained (it is approached as those poles reach the imaginary axis,
        see appendix A), and slow observer poles make the recovery error large
        at low frequency, so the margin trades ‖ΔK‖_F against ‖T_c − T_cs‖∞.
    balance
        Passed to :func:`cltr.state_feedback.hinf_state_feedback`: solve step 1
        in balanced units (default) or in the plant's own coordinates, where ε
        and Q = I mean what the thesis says.
    eps_choice
        Passed to :func:`cltr.state_feedback.hinf_state_feedback`: step (4)'s
        largest ε (``"largest"``, the thesis's rule) or the ε of the grid whose
        state-feedback loop reaches the lowest ‖T_cs‖∞ (``"lowest level"``).
    display
        Print each γ tested, as it is tested (MATLAB ``hinfsyn`` style).

    Warns
    -----
    ApproximateRecoveryWarning
        For approximate recovery, with ‖T_c‖∞ against γ.
    RecoveryErrorWarning
        If ‖T_c − T_cs‖∞ is at least half of ‖T_c‖∞.
    HighGainWarning
        From step 1, if ‖K_c‖₂ > 10⁸.

    Raises
    ------
    PlantAssumptionError
        If D₂₁ is not square and invertible.
    StabilizabilityError
        If (A, B₂) is not stabilizable or (A, C₂) not detectable.
    UnstableSystemError
        If the loop closed on the true plant is not internally stable.

    Examples
    --------
    >>> import control as ct
    >>> from cltr.generalized import augment
    >>> P = augment(ct.tf([1.0], [1.0, 1.0]), ws=ct.tf([1.0], [1.0, 0.01]), wt=0.5)
    >>> design = hinf_cltr(P)
    >>> design.recovery, bool(design.recovery_error < 1e-8 * design.closed_loop_norm)
    ('perfect', True)
    """
    design = recovered_design(P, gamma, tol=tol, origin_shift=origin_shift,
                              observer_margin=observer_margin, balance=balance,
                              eps_choice=eps_choice, display=display)
    notes = recovery_cautions(design.recovery, design.gamma, design.closed_loop_norm,
                              design.recovery_error)
    notes += level_cautions(P, design.gamma, design.closed_loop_norm, design.controller,
                            _level_system(design.closed_loop, design.state_feedback_loop,
                                          design.recovery_error))
    return replace(design, warnings=design.warnings + notes)


def recovered_design(P: GeneralizedPlant, gamma: float | None, *, tol: float,
                     origin_shift: float, observer_margin: float, balance: bool,
                     display: bool, eps_choice: str = "largest") -> HinfCLTRDesign:
    """What :func:`hinf_cltr` computes, before its recovery warnings are issued.

    :func:`cltr.discrete.discrete_hinf_cltr` issues them for the loop on the unit
    circle instead of the w-plane's.
    """
    P = require_generalized(P, "hinf_cltr")
    P.require_domain("continuous", "hinf_cltr")
    plan = observer_plan(P, "hinf_cltr", origin_shift, observer_margin)
    design_plant, recovery, Kf, gain_design = plan
    state_feedback = hinf_state_feedback(design_plant, gamma, tol=tol, balance=balance,
                                         eps_choice=eps_choice, display=display)
    Kc = state_feedback.Kc
    controller = named_controller(observer_compensator(design_plant, Kc, Kf), "y")
    closed, target, error = recovery_loops(P, plan, controller, Kc, predictor=True,
                                           label="H∞/CLTR")
    return HinfCLTRDesign(
        gamma=state_feedback.gamma, Kc=Kc, Kf=Kf, controller=controller, closed_loop=closed,
        state_feedback_loop=target, recovery_error=error,
        closed_loop_norm=reached_level(closed, target, error), recovery=recovery,
        state_feedback=state_feedback, observer_gain_design=gain_design,
        warnings=state_feedback.warnings)

