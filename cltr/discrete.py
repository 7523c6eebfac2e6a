"""Discrete-time LQG/LTR and H∞/CLTR (thesis chapter 3).

Everything here takes python-control discrete systems (``dt`` set) and refuses
continuous ones. Sign convention as everywhere in :mod:`cltr`: u = K(z)e with
e = r − y; state feedback u = −K_c x.

- Negligible processing time (3.4.1): current estimator, compensator
  K(z) = zK̄_c(zI − A + K_fᴾC)⁻¹K_fᴾ with K_c = K̄_cA, and for minimum-phase plants
  with det CB ≠ 0 the filter gain K_fᶠ = B(CB)⁻¹ (R_v = 0, R_w = BBᵀ) gives
  K(z)G(z) = L(z) = K_c(zI − A)⁻¹B exactly (3.4.1-8).
- One-step processing delay (3.4.2): u_i = −K_c(Ax̂_{i−1} + Bu_{i−1}), loop
  L(z) = K_c(zI + BK_c)⁻¹A(zI − A)⁻¹B, compensator
  K(z) = K_c(zI − A + BK_c + K_fᴾC)⁻¹K_fᴾ with K_fᴾ = AB(CB)⁻¹.
- The simplified SISO method (3.5), the w-plane H∞/CLTR (3.6.2) and the
  sampled-data uncertainty bounds (3.7).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Literal

import control as ct
import numpy as np
from numpy.typing import ArrayLike, NDArray

from cltr.bilinear import w_to_z, z_to_w
from cltr.diagnostics import recovery_cautions
from cltr.errors import (
    DimensionError,
    ParameterError,
    PlantAssumptionError,
    TimeDomainError,
    UnstableSystemError,
)
from cltr.generalized import augment
from cltr.lti import (
    frequency_response,
    internal_stability,
    loop_sensitivities,
    named_controller,
)
from cltr.ltr import (
    KalmanEquality,
    LQRDesign,
    Side,
    check_side,
    kalman_equality,
    loop_design,
    lqr_design,
    non_minimum_phase_cautions,
    recovery_factor,
    require_square_loop,
    transposed,
    unstable_zeros,
)
from cltr.norms import hinf_norm
from cltr.observers import strictly_proper_plant
from cltr.recovery import HinfCLTRDesign, recovered_design
from cltr.renames import renamed_attribute
from cltr.report import DesignReport, RecoveredDesign
from cltr.riccati import RiccatiSolution, solve_dare
from cltr.state_feedback import HinfStateFeedbackDesign
from cltr.validation import (
    SystemLike,
    as_matrix,
    as_positive,
    as_statespace,
    domain_of,
    is_numerically_singular,
    require_detectable,
    require_square,
    sample_period,
    unstable_region,
)

__all__ = [
    "DiscreteHinfCLTRDesign",
    "DiscreteLQGLTRDesign",
    "SimplifiedSISOLTRDesign",
    "current_estimator_gain",
    "current_estimator_lqg_compensator",
    "discrete_hinf_cltr",
    "discrete_kalman_equality",
    "discrete_lqg_ltr",
    "discrete_lqr",
    "discrete_plant",
    "multiplicative_uncertainty_bound",
    "negligible_delay_compensator",
    "one_step_delay_compensator",
    "one_step_delay_loop",
    "perfect_recovery_gain",
    "simplified_siso_ltr",
    "zoh_family",
]


def discrete_plant(G: SystemLike, name: str = "Gz") -> ct.StateSpace:
    """``G`` as a checked, strictly proper, discrete ``StateSpace`` (the plants of chapter 3)."""
    return strictly_proper_plant(G, name, domain="discrete")


def discrete_lqr(Gz: SystemLike, H: ArrayLike, rho: float) -> LQRDesign:
    """Discrete LQR of section 3.4.1: K_c = (R + BᵀP_cB)⁻¹BᵀP_cA, Q = H_wᵀH_w, R = ρI.

    The result's loops are L(z) = K_c(zI − A)⁻¹B and W(z) = H_w(zI − A)⁻¹B.

    Examples
    --------
    >>> import control as ct
    >>> design = discrete_lqr(ct.ss([[1.0]], [[1.0]], [[1.0]], [[0.0]], 1.0), [[1.0]], 1.0)
    >>> round(float(design.Kc[0, 0]), 6)      # (√5 − 1)/2
    0.618034
    """
    return lqr_design(discrete_plant(Gz), H, rho)


def discrete_kalman_equality(Gz: SystemLike, H: ArrayLike, rho: float, Kc: ArrayLike,
                             Pc: ArrayLike, omega: ArrayLike) -> KalmanEquality:
    """Both sides of the discrete Kalman equality (3.4.1-1) at z = e^{jωT}.

    [I + L(z)]ᴴ(R + BᵀP_cB)[I + L(z)] = R + Wᴴ(z)W(z), R = ρI. The extra BᵀP_cB
    is what the continuous equality (2.4-6) does not have; this is
    :func:`cltr.ltr.kalman_equality` with P_c required.

    Examples
    --------
    >>> import control as ct
    >>> G = ct.ss([[1.0]], [[1.0]], [[1.0]], [[0.0]], 1.0)
    >>> d = discrete_lqr(G, [[1.0]], 1.0)
    >>> check = discrete_kalman_equality(G, [[1.0]], 1.0, d.Kc, d.riccati.X, [0.1, 1.0, 3.0])
    >>> check.relative_error < 1e-12
    True
    """
    return kalman_equality(discrete_plant(Gz), H, rho, Kc, omega, Pc=Pc)


def perfect_recovery_gain(Gz: SystemLike) -> NDArray[np.float64]:
    """The current-estimator gain K_fᶠ = B(CB)⁻¹ of the limit R_v = 0, R_w = BBᵀ.

    Raises
    ------
    PlantAssumptionError
        If CB is singular.

    Examples
    --------
    >>> import control as ct
    >>> perfect_recovery_gain(ct.ss([[0.5]], [[2.0]], [[1.0]], [[0.0]], 1.0))
    array([[1.]])
    """
    plant = discrete_plant(Gz)
    require_square(plant)
    CB = plant.C @ plant.B
    if is_numerically_singular(CB):
        raise PlantAssumptionError(
            f"the perfect-recovery gain B(CB)⁻¹ needs det CB ≠ 0, and CB = "
            f"{np.array2string(CB, precision=3)} is singular: G(z) has relative degree above one "
            "in some channel (its first Markov parameter CB vanishes). A common cause is a "
            "discrete integrator T/(z − 1) in series with a strictly proper plant; use "
            "Tz/(z − 1) (cltr.integral_action does), or give q for a Kalman filter")
    return plant.B @ np.linalg.inv(CB)


def current_estimator_gain(Gz: SystemLike, q: float) -> tuple[NDArray, RiccatiSolution]:
    """K_fᶠ = P_fCᵀ(R_v + CP_fCᵀ)⁻¹ from (3.4.1-4) with R_w = q²BBᵀ, R_v = I.

    The predictor gain is K_fᴾ = A K_fᶠ (measurement and time update, 3.4.2-2/3).
    """
    plant = discrete_plant(Gz)
    q = as_positive("q", q)
    require_detectable(plant.A, plant.C, domain="discrete")
    riccati = solve_dare(plant.A.T, plant.C.T, q**2 * plant.B @ plant.B.T,
                         np.eye(plant.noutputs))
    P = riccati.X
    C = plant.C
    return P @ C.T @ np.linalg.inv(np.eye(C.shape[0]) + C @ P @ C.T), riccati


def negligible_delay_compensator(Gz: SystemLike, Kc: ArrayLike, Kf: ArrayLike) -> ct.StateSpace:
    """K(z) = zK̄_c(zI − A + K_fᴾC)⁻¹K_fᴾ with K̄_c = K_cA⁻¹ and K_fᴾ = AK_fᶠ (3.4.1-5).

    (The OCR copy writes K_c = AK̄_c; only K_c = K̄_cA is dimensionally
    possible, and it is what the thesis substitutes.) As a state space:
    z F(z) with F = [A_o, K_fᴾ; K̄_c, 0] is [A_o, K_fᴾ; K̄_cA_o, K̄_cK_fᴾ].

    Raises
    ------
    PlantAssumptionError
        If A is singular (the thesis assumes a sampled continuous plant, A = e^{A_cT}).
    """
    plant = discrete_plant(Gz)
    n, m = plant.nstates, plant.ninputs
    Kc = as_matrix("Kc", Kc, (m, n))
    Kf = as_matrix("Kf", Kf, (n, plant.noutputs))
    if is_numerically_singular(plant.A):
        raise PlantAssumptionError("K̄_c = K_c A⁻¹ needs A nonsingular (a sampled plant)")
    Kc_bar = Kc @ np.linalg.inv(plant.A)
    Kp = plant.A @ Kf
    A_o = plant.A - Kp @ plant.C
    return ct.ss(A_o, Kp, Kc_bar @ A_o, Kc_bar @ Kp, plant.dt)


def current_estimator_lqg_compensator(Gz: SystemLike, Kc: ArrayLike, Kf: ArrayLike
                                      ) -> ct.StateSpace:
    """The textbook LQG compensator with a current estimator, u = −K_c x̂(k), used as u = K(z)e.

    x̂(k) = x̄(k) + K_fᶠ(y(k) − Cx̄(k)) and x̄(k + 1) = Ax̂(k) + Bu(k), so with the
    predicted state x̄ as the compensator's (sign-flipped) state
    K(z) = [(A − BK_c)(I − K_fᶠC), (A − BK_c)K_fᶠ; K_c(I − K_fᶠC), K_cK_fᶠ].
    Unlike the recovery compensator (3.4.1-5) of :func:`negligible_delay_compensator`,
    which leaves out the model's BK_c term, its loop with the plant has the
    separation property: its poles are those of A − BK_c and A − AK_fᶠC.
    """
    plant = discrete_plant(Gz)
    n, m = plant.nstates, plant.ninputs
    Kc = as_matrix("Kc", Kc, (m, n))
    Kf = as_matrix("Kf", Kf, (n, plant.noutputs))
    regulator = plant.A - plant.B @ Kc
    update = np.eye(n) - Kf @ plant.C
    return ct.ss(regulator @ update, regulator @ Kf, Kc @ update, Kc @ Kf, plant.dt)


def one_step_delay_loop(Gz: SystemLike, Kc: ArrayLike) -> ct.StateSpace:
    """L(z) = K_c(zI + BK_c)⁻¹A(zI − A)⁻¹B of the delayed control law (3.4.2-1)."""
    plant = discrete_plant(Gz)
    n, m = plant.nstates, plant.ninputs
    Kc = as_matrix("Kc", Kc, (m, n))
    delay = ct.ss(-plant.B @ Kc, plant.A, Kc, np.zeros((m, n)), plant.dt)
    open_loop = ct.ss(plant.A, plant.B, np.eye(n), np.zeros((n, m)), plant.dt)
    return delay * open_loop


def one_step_delay_compensator(Gz: SystemLike, Kc: ArrayLike, Kf: ArrayLike) -> ct.StateSpace:
    """K(z) = K_c(zI − A + BK_c + K_fᴾC)⁻¹K_fᴾ with K_fᴾ = AK_fᶠ (section 3.4.2)."""
    plant = discrete_plant(Gz)
    n, m = plant.nstates, plant.ninputs
    Kc = as_matrix("Kc", Kc, (m, n))
    Kp = plant.A @ as_matrix("Kf", Kf, (n, plant.noutputs))
    return ct.ss(plant.A - plant.B @ Kc - Kp @ plant.C, Kp, Kc,
                 np.zeros((m, plant.noutputs)), plant.dt)


@dataclass(frozen=True, repr=False)
class DiscreteLQGLTRDesign(DesignReport):
    """A discrete LQG/LTR design, recovered at the plant input or output.

    Attributes
    ----------
    Kc
        LQR gain.
    Kf
        Current-estimator gain K_fᶠ.
    Kf_predictor
        K_fᴾ = A K_fᶠ (output side: the dual's K_fᴾ, transposed).
    controller
        K(z), used as u = K(z)e (inputs ``e[i]``, outputs ``u[i]``).
    target_loop
        L(z): K_c(zI − A)⁻¹B, or the delayed loop of 3.4.2; on the output side
        the transpose of the dual plant's.
    recovered_loop
        K(z)G(z) (input side) or G(z)K(z) (output side).
    recovery_error
        sup over the unit circle of σ̄(L − recovered), exact (``inf`` if an
        integrator does not cancel).
    relative_recovery_error
        ‖E‖∞ on the unit circle, exact, E = (L − KG)(I + L)⁻¹ (output side
        (I + L)⁻¹(L − GK)): I + KG = (I − E)(I + L), as for
        :class:`cltr.ltr.LQGLTRDesign`.
    recovery
        ``"perfect"`` (K_fᶠ = B(CB)⁻¹ on a minimum-phase plant) or ``"partial"``.
    closed_loop
        T(z) = GK(I + GK)⁻¹, from r to y.
    closed_loop_norm
        ‖T‖∞ on the unit circle, exact.
    side
        ``"input"`` (the thesis's) or ``"output"`` (the dual).
    plant
        The realization of G(z) the design used: H, K_c and K_f refer to its states.
    minimum_phase
        Whether every transmission zero is inside the unit circle.
    delay
        Whether the one-step processing delay of section 3.4.2 is modelled.
    lqr
        The LQR design (output side: of the dual plant).
    warnings
        The :mod:`cltr.diagnostics` warnings the design issued, as text.
    """

    Kc: NDArray[np.float64]
    Kf: NDArray[np.float64]
    Kf_predictor: NDArray[np.float64]
    controller: ct.StateSpace
    target_loop: ct.StateSpace
    recovered_loop: ct.StateSpace
    recovery_error: float
    relative_recovery_error: float
    recovery: Literal["perfect", "partial"]
    closed_loop: ct.StateSpace
    closed_loop_norm: float
    side: Side
    plant: ct.StateSpace
    minimum_phase: bool
    delay: bool
    lqr: LQRDesign
    warnings: tuple[str, ...] = ()

    @property
    def state_feedback(self) -> LQRDesign:
        """The design behind K_c, ``lqr``, under the name every two-step design uses for it."""
        return self.lqr


def discrete_lqg_ltr(Gz: SystemLike, H: ArrayLike, rho: float, *, q: float | None = None,
                     delay: bool = False, side: Side = "input",
                     compensator: Literal["recovery", "lqg"] = "recovery") -> DiscreteLQGLTRDesign:
    """Discrete LQG/LTR with a current estimator (section 3.4), at the plant input or output.

    The output side is the input-side design of the dual plant (Aᵀ, Cᵀ, Bᵀ),
    transposed: G(z)K(z) recovers L(z) = C(zI − A)⁻¹F, F the dual's LQR gain
    transposed.

    Parameters
    ----------
    Gz
        Square, strictly proper discrete plant.
    H, rho
        LQR weights, Q = H_wᵀH_w and R = ρI (output side: of the dual plant).
    q
        ``None`` uses the perfect-recovery gain K_fᶠ = B(CB)⁻¹ (needs det CB ≠ 0
        and, for a stable compensator, a minimum-phase plant); a number uses the
        Kalman filter with R_w = q²BBᵀ, R_v = I, as for non-minimum-phase plants,
        whose recovery is then partial.
    delay
        ``False``: negligible processing time (3.4.1); ``True``: one-step delay (3.4.2).
    side
        ``"input"`` or ``"output"``: where the loop is shaped and recovered.
    compensator
        With ``delay=False``: ``"recovery"`` (default) is the thesis's recovery
        compensator (3.4.1-5), K(z) = zK̄_c(zI − A + K_fᴾC)⁻¹K_fᴾ, which leaves out
        the model's BK_c term: it recovers L(z) as K_f → K_fᶠ of perfect recovery,
        but it is not an LQG compensator, and with a Kalman gain far from recovery
        (small q) its loop can be unstable. ``"lqg"`` is the textbook
        current-estimator LQG compensator with the same K_c and K_f
        (:func:`current_estimator_lqg_compensator`), whose loop is stable by the
        separation principle. With ``delay=True`` the thesis's compensator
        (3.4.2) is the predictor LQG compensator, and both choices give it.

    Warns
    -----
    NonMinimumPhaseWarning
        If ``q`` is given and the plant has zeros outside the unit circle.

    Raises
    ------
    PlantAssumptionError
        If ``q`` is ``None`` and CB is singular or the plant is not minimum phase.
    UnstableSystemError
        If the loop closed with the compensator is not internally stable (the
        recovery compensator at a small q): the message names its poles and
        ``compensator="lqg"``.
    """
    plant = discrete_plant(Gz)
    require_square_loop(plant, "discrete_lqg_ltr")
    side = check_side(side)
    if compensator not in ("recovery", "lqg"):
        raise ParameterError(f"compensator must be 'recovery' or 'lqg', not {compensator!r}")
    shaped = plant if side == "input" else transposed(plant)
    lqr = discrete_lqr(shaped, H, rho)
    unstable = unstable_zeros(plant)
    minimum_phase = not unstable.size
    notes: tuple[str, ...] = ()
    if q is None:
        if not minimum_phase:
            raise PlantAssumptionError(
                "the perfect-recovery gain B(CB)⁻¹ puts compensator poles on the plant's zeros "
                "(" + ", ".join(f"{z:.4g}" for z in unstable) + " are outside "
                "the unit circle): give q for a Kalman filter and accept partial recovery")
        Kf = perfect_recovery_gain(shaped)
    else:
        notes = non_minimum_phase_cautions(unstable, "discrete_lqg_ltr")
        Kf, _ = current_estimator_gain(shaped, q)
    factor = None
    if delay:
        controller = one_step_delay_compensator(shaped, lqr.Kc, Kf)
        target = one_step_delay_loop(shaped, lqr.Kc)
    else:
        build = (negligible_delay_compensator if compensator == "recovery"
                 else current_estimator_lqg_compensator)
        controller = build(shaped, lqr.Kc, Kf)
        target = lqr.target_loop
        factor = recovery_factor(shaped, lqr.Kc, controller)
    Kc, predictor = lqr.Kc, shaped.A @ Kf
    if side == "output":
        controller, target = transposed(controller), transposed(target)
        Kc, Kf, predictor = Kf.T, Kc.T, predictor.T
        factor = None if factor is None else transposed(factor)
    loop = internal_stability(plant, controller)
    if not loop.stable:
        outside = ", ".join(f"{p:.4g}" for p in loop.poles[unstable_region(loop.poles,
                                                                           "discrete")][:4])
        thesis_form = compensator == "recovery" and not delay
        hint = ("; the recovery compensator (3.4.1-5) is no LQG compensator, and at "
                f"q = {q:g} its Kalman gain is far from recovery: compensator='lqg' gives "
                "the current-estimator LQG loop with the same K_c and K_f, or raise q"
                if thesis_form and q is not None else "")
        raise UnstableSystemError(
            "discrete_lqg_ltr: the loop closed with the compensator is not internally stable "
            f"(poles {outside} on or outside the unit circle){hint}")
    return loop_design(DiscreteLQGLTRDesign, plant, named_controller(controller, "e"), target, side,
                       factor, Kc=Kc, Kf=Kf, Kf_predictor=predictor,
                       recovery="perfect" if q is None else "partial",
                       minimum_phase=minimum_phase, delay=delay, lqr=lqr, warnings=notes)


@dataclass(frozen=True, repr=False)
class SimplifiedSISOLTRDesign(DesignReport):
    """The simplified SISO design of section 3.5: K(z) poles at the plant's n − 1 zeros.

    Attributes
    ----------
    controller
        K(z) = k Π(z − z_k)/Π(z − z_g), used as u = K(z)e.
    loop
        L(z) = K(z)G(z), exactly the chosen loop.
    closed_loop
        L(z)/(1 + L(z)).
    stable
        Whether the closed loop is stable.
    zeros
        The chosen zeros z_k.
    warnings
        Always empty: the method has no approximation to warn about.
    """

    controller: ct.TransferFunction
    loop: ct.TransferFunction
    closed_loop: ct.TransferFunction
    stable: bool
    zeros: NDArray[np.complex128]
    warnings: tuple[str, ...] = ()


def simplified_siso_ltr(Gz: SystemLike, zeros: ArrayLike, gain: float | None = None
                        ) -> SimplifiedSISOLTRDesign:
    """K(z) = k Π(z − z_k)/Π(z − z_g): the chosen zeros z_k over the plant's zeros z_g (3.5).

    Then L(z) = K(z)G(z) = k b Π(z − z_k)/Π(z − p_g) exactly; by default
    k = 1/b (b the plant's leading coefficient), the thesis's monic L.

    Raises
    ------
    PlantAssumptionError
        If the plant does not have n − 1 finite zeros, all inside the unit circle.
    DimensionError
        If not n − 1 zeros are chosen, or the plant is not SISO.

    Examples
    --------
    >>> import control as ct
    >>> G = ct.tf([1.0, -0.5], [1.0, -1.5, 0.56], 1.0)
    >>> design = simplified_siso_ltr(G, [0.2])
    >>> design.stable
    True
    """
    plant = as_statespace(Gz, name="Gz", domain="discrete")
    if (plant.ninputs, plant.noutputs) != (1, 1):
        raise DimensionError("the simplified method of section 3.5 is for SISO plants")
    tf = ct.ss2tf(plant)
    num = np.trim_zeros(np.asarray(tf.num[0][0], dtype=float), "f")
    den = np.asarray(tf.den[0][0], dtype=float)
    n = den.size - 1
    plant_zeros = np.roots(num)
    if plant_zeros.size != n - 1:
        raise PlantAssumptionError(
            f"the plant must have n − 1 = {n - 1} finite zeros (relative degree 1); it has "
            f"{plant_zeros.size}")
    outside = plant_zeros[np.abs(plant_zeros) >= 1]
    if outside.size:
        raise PlantAssumptionError(
            "the simplified method needs minimum-phase zeros; "
            + ", ".join(f"{z:.4g}" for z in outside) + " are not inside the unit circle")
    chosen = np.atleast_1d(np.asarray(zeros, dtype=complex))
    if chosen.size != n - 1:
        raise DimensionError(f"choose n − 1 = {n - 1} controller zeros, got {chosen.size}")
    leading = num[0] / den[0]
    k = 1.0 / leading if gain is None else float(gain)
    K = ct.tf(k * np.real(np.poly(chosen)), np.real(np.poly(plant_zeros)), plant.dt)
    L = ct.tf(k * leading * np.real(np.poly(chosen)), den / den[0], plant.dt)
    closed = ct.feedback(L, 1)
    return SimplifiedSISOLTRDesign(controller=K, loop=L, closed_loop=closed,
                             stable=bool(np.all(np.abs(closed.poles()) < 1)), zeros=chosen)


@dataclass(frozen=True, repr=False)
class DiscreteHinfCLTRDesign(RecoveredDesign):
    """A discrete H∞/CLTR design through the w-plane (section 3.6.2).

    Attributes
    ----------
    controller
        K(z), the w-plane controller mapped back, used as u = K(z)e (inputs
        ``y[i]``, the measurement e = r − y_p, outputs ``u[i]``).
    w_plane
        The continuous design in the w-plane (:class:`cltr.recovery.HinfCLTRDesign`).
    alpha
        α of the bilinear transformation w = (1/α)(z − 1)/(z + 1).
    closed_loop
        T_c(z), the discrete weighted closed loop [W₁S; W_KS KS; W₂T].
    state_feedback_loop
        T_cs(z), the w-plane state-feedback loop mapped to the z-plane.
    closed_loop_norm
        ‖T_c‖∞ on the unit circle, exact: the level the controller reaches.
    state_feedback_norm
        ‖T_cs‖∞ on the unit circle, exact.
    recovery_error
        ‖T_c − T_cs‖∞ on the unit circle.
    warnings
        The :mod:`cltr.diagnostics` warnings the design issued, as text (the
        recovery warnings measured on the unit circle).
    """

    controller: ct.StateSpace
    w_plane: HinfCLTRDesign
    alpha: float
    closed_loop: ct.StateSpace
    state_feedback_loop: ct.StateSpace
    closed_loop_norm: float
    state_feedback_norm: float
    recovery_error: float
    warnings: tuple[str, ...] = ()

    @property
    def gamma(self) -> float:
        """The state-feedback level γ of the w-plane design (the bilinear map keeps norms)."""
        return self.w_plane.gamma

    @property
    def recovery(self) -> str:
        """How the w-plane observer recovers T_cs (perfect, origin-shift or approximate)."""
        return self.w_plane.recovery

    @property
    def state_feedback(self) -> HinfStateFeedbackDesign:
        """The w-plane state-feedback design of step 1."""
        return self.w_plane.state_feedback


def discrete_hinf_cltr(Gz: SystemLike, *, ws: object, wt: object = None, wks: object = None,
                       alpha: float | None = None, gamma: float | None = None,
                       tol: float = 1e-4, origin_shift: float = -1e-3,
                       observer_margin: float = 1.0, balance: bool = True,
                       display: bool = False) -> DiscreteHinfCLTRDesign:
    """H∞/CLTR for a discrete plant by the bilinear transformation (section 3.6.2).

    The plant is mapped to the w-plane (α = T/2 by default), the weights are
    w-plane transfer functions (a continuous weight W(s) used here bounds the
    loop at the warped frequency ν = (1/α)tan(ωT/2); equivalently it is the
    Tustin discretization of W), :func:`cltr.recovery.hinf_cltr` designs there,
    and the controller is mapped back. The closed loops T_c(z), T_cs(z) and
    their norms are computed on discrete systems: T_c(z) from the discrete
    loop with the discretized weights, T_cs(z) by mapping the w-plane one. A
    weight may also be given as a discrete system of the plant's sampling
    period; it is then mapped to the w-plane with the same α. ``wt`` and ``wks``
    may be left out.
    ``origin_shift``, ``observer_margin``, ``balance`` and ``display`` are passed
    to :func:`cltr.recovery.hinf_cltr`, and mean what they mean there.

    Warns
    -----
    ApproximateRecoveryWarning, RecoveryErrorWarning
        As :func:`cltr.recovery.hinf_cltr`, with the norms on the unit circle.
    HighGainWarning
        From the w-plane state feedback, if ‖K_c‖₂ > 10⁸.

    Examples
    --------
    >>> import control as ct
    >>> Gz = ct.c2d(ct.ss(ct.tf([10.0], [1.0, 1.0])), 0.01)
    >>> d = discrete_hinf_cltr(Gz, ws=ct.tf([1.0], [1.0, 0.01]), wt=ct.tf([1.0, 1.0], [1.0, 100.0]))
    >>> bool(d.recovery_error <= 1e-8 * d.state_feedback_norm)
    True
    """
    plant = as_statespace(Gz, name="Gz", domain="discrete")
    T = sample_period(plant)
    a = T / 2.0 if alpha is None else float(alpha)
    Gw = z_to_w(plant, a)
    weights = {name: _weight_in_both_planes(weight, name, a, plant)
               for name, weight in (("ws", ws), ("wks", wks), ("wt", wt)) if weight is not None}
    design = recovered_design(
        augment(Gw, **{name: w_plane for name, (w_plane, _) in weights.items()}), gamma,
        tol=tol, origin_shift=origin_shift, observer_margin=observer_margin, balance=balance,
        display=display)
    Kz = named_controller(w_to_z(design.controller, a, plant.dt), "y")
    S, Tz = loop_sensitivities(plant, Kz)
    after = {"ws": S, "wks": Kz * S, "wt": Tz}
    closed = _stack([z_plane * after[name] for name, (_, z_plane) in weights.items()])
    target = w_to_z(design.state_feedback_loop, a, plant.dt)
    reached, error = hinf_norm(closed).norm, hinf_norm(closed - target).norm
    notes = recovery_cautions(design.recovery, design.gamma, reached, error)
    return DiscreteHinfCLTRDesign(
        controller=Kz, w_plane=design, alpha=a, closed_loop=closed, state_feedback_loop=target,
        closed_loop_norm=reached, state_feedback_norm=hinf_norm(target).norm,
        recovery_error=error, warnings=design.warnings + notes)


def _weight_in_both_planes(weight: object, name: str, alpha: float, plant: ct.StateSpace
                           ) -> tuple[object, ct.StateSpace]:
    """A weight as (its w-plane form, its z-plane system), from either plane.

    A continuous weight is passed on as given (``augment`` realizes it), a discrete
    one mapped to the w-plane with the design's α.

    Raises
    ------
    TimeDomainError
        If a discrete weight's sampling period is not the plant's.
    """
    W = as_statespace(weight, name=name)
    if domain_of(W) == "continuous":
        return weight, w_to_z(W, alpha, plant.dt)
    if not np.isclose(W.dt, plant.dt, rtol=1e-12, atol=0.0) and W.dt is not True:
        raise TimeDomainError(f"{name} is sampled with dt = {W.dt}, the plant with "
                              f"dt = {plant.dt}: a discrete weight takes the plant's period")
    return z_to_w(W, alpha), W


def _stack(blocks: Sequence[ct.StateSpace]) -> ct.StateSpace:
    """Systems with a common input stacked by output: [G₁; G₂; …]."""
    A = np.zeros((0, 0))
    B, C_rows, D_rows = np.zeros((0, blocks[0].ninputs)), [], []
    offset = 0
    total = sum(b.nstates for b in blocks)
    for block in blocks:
        A = np.block([[A, np.zeros((A.shape[0], block.nstates))],
                      [np.zeros((block.nstates, A.shape[1])), block.A]])
        B = np.vstack([B, block.B])
        C = np.zeros((block.noutputs, total))
        C[:, offset:offset + block.nstates] = block.C
        C_rows.append(C)
        D_rows.append(block.D)
        offset += block.nstates
    return ct.ss(A, B, np.vstack(C_rows), np.vstack(D_rows), blocks[0].dt)


def zoh_family(G_of: object, parameters: Sequence[tuple[float, ...]], T: float
               ) -> list[ct.StateSpace]:
    """ZOH equivalents G(z, β) of a parametrized continuous family G(s, β) (section 3.7)."""
    return [ct.c2d(as_statespace(G_of(*beta), name="G", domain="continuous"), T, "zoh")
            for beta in parameters]


def multiplicative_uncertainty_bound(family: Sequence[SystemLike], nominal: SystemLike,
                                     omega: ArrayLike) -> NDArray[np.float64]:
    """l_m = max over the family of abs((G − G_o)/G_o) at each frequency (SISO, vectorized).

    For discrete systems ω is rad/s with z = e^{jωT} (θ = ωT ∈ [0, π]); for
    continuous ones s = jω — the Δ(ω) of section 4.2.2 and the l_m(θ) of 3.7
    are the same computation.

    Examples
    --------
    >>> import control as ct
    >>> fam = [ct.tf([k], [1.0, 1.0]) for k in (0.9, 1.0, 1.2)]
    >>> multiplicative_uncertainty_bound(fam, ct.tf([1.0], [1.0, 1.0]), [0.0, 1.0]).round(6)
    array([0.2, 0.2])
    """
    omega = np.asarray(omega, dtype=float)
    G0 = frequency_response(nominal, omega)[:, 0, 0]
    members = np.stack([frequency_response(G, omega)[:, 0, 0] for G in family])
    return np.max(np.abs((members - G0) / G0), axis=0)


def __getattr__(name: str) -> object:
    """An old name of this module, renamed for one naming scheme (:mod:`cltr.renames`)."""
    return renamed_attribute(__name__, name)
