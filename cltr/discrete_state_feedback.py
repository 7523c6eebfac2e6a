"""Discrete-time H∞ state feedback by one discrete Riccati equation (the thesis's section 5.2).

The thesis designs discrete H∞/CLTR controllers through the w-plane and
recommends, as future work, "a discrete-time solution for the H∞ state
feedback". For x⁺ = Ax + B₁w + B₂u, z = C₁x + D₁₁w + D₁₂u and u = −K_c x,
‖T_zw‖∞ < γ on the unit circle holds for some K_c if and only if the
indefinite-weight discrete Riccati equation

    X = AᵀXA + C₁ᵀC₁ − (AᵀXB + C₁ᵀD)(R + BᵀXB)⁻¹(BᵀXA + DᵀC₁),
    B = [B₁ B₂],  D = [D₁₁ D₁₂],  R = DᵀD − diag(γ²I, 0),

has a stabilizing solution X ≥ 0 with

    Δ = γ²I − D₁₁ᵀD₁₁ − B₁ᵀXB₁ > 0 and V = D₁₂ᵀD₁₂ + B₂ᵀXB₂ + (…)Δ⁻¹(…)ᵀ > 0

(Green and Limebeer, *Linear Robust Control*, ch. 11). The gain follows from
the Bellman inequality taken in the state-feedback order — the worst w is
chosen after u, so u may not depend on w: with the quadratic form

    M = [C₁ D₁₂ D₁₁]ᵀ[C₁ D₁₂ D₁₁] + [A B₂ B₁]ᵀX[A B₂ B₁] − diag(0, 0, γ²I)

over (x, u, w), maximizing over w gives N = M_vv − M_vw M_ww⁻¹ M_wv over
v = (x, u), and K_c = N_uu⁻¹N_ux.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import control as ct
import numpy as np
import scipy.linalg as sla
from numpy.typing import NDArray

from cltr.diagnostics import high_gain_cautions
from cltr.errors import (
    CLTRError,
    InfeasibleGammaError,
    RiccatiNoSolutionError,
    UndecidedGammaError,
)
from cltr.gamma_search import GammaTrial, LevelTests, synthesize
from cltr.generalized import GeneralizedPlant, require_generalized
from cltr.lti import is_stable
from cltr.norms import hinf_norm
from cltr.renames import renamed_attribute
from cltr.report import DesignReport
from cltr.riccati import RiccatiSolution, solve_dare
from cltr.state_feedback import state_feedback_controller

__all__ = ["DiscreteHinfStateFeedbackDesign", "discrete_hinf_state_feedback"]

#: A matrix of the theorem counts as proved indefinite when its smallest eigenvalue is
#: below −DEFINITENESS_RTOL times the norm of the matrix it is computed from.
DEFINITENESS_RTOL = 1e-8


@dataclass(frozen=True, repr=False)
class DiscreteHinfStateFeedbackDesign(DesignReport):
    """A discrete H∞ state-feedback design u = −K_c x.

    Attributes
    ----------
    gamma
        The level γ (the smallest feasible γ found when searching).
    Kc
        The gain N_uu⁻¹N_ux.
    X
        The verified stabilizing solution X ≥ 0 of the discrete Riccati equation.
    closed_loop
        T_zw(z) = (C₁ − D₁₂K_c)(zI − A + B₂K_c)⁻¹B₁ + D₁₁.
    closed_loop_norm
        ‖T_zw‖∞ on the unit circle, computed exactly; below γ.
    trials
        Every γ tried, its outcome and why.
    gamma_lower
        The largest γ proved infeasible, or the a-priori bound σ̄(D₁₁): the
        optimum lies in [``gamma_lower``, ``gamma``].
    warnings
        The :mod:`cltr.diagnostics` warnings the design issued, as text.
    """

    gamma: float
    Kc: NDArray[np.float64]
    X: RiccatiSolution
    closed_loop: ct.StateSpace
    closed_loop_norm: float
    trials: tuple[GammaTrial, ...]
    gamma_lower: float = 0.0
    warnings: tuple[str, ...] = ()

    @property
    def controller(self) -> ct.StateSpace:
        """The static controller u = −K_c x[k], with inputs ``x[i]`` and outputs ``u[i]``."""
        return state_feedback_controller(self.Kc)


def _gain(P: GeneralizedPlant, X: NDArray, gamma: float) -> NDArray:
    """K_c from the state-feedback order of the Bellman inequality; raises if Δ or N_uu ≤ 0."""
    n, nu = P.n, P.nu
    outputs = np.hstack([P.C1, P.D12, P.D11])
    states = np.hstack([P.A, P.B2, P.B1])
    M = outputs.T @ outputs + states.T @ X @ states
    M[n + nu:, n + nu:] -= gamma**2 * np.eye(P.nw)
    Mvv, Mvw, Mww = M[:n + nu, :n + nu], M[:n + nu, n + nu:], M[n + nu:, n + nu:]
    _require_positive(-Mww, f"γ = {gamma:.6g}: Δ = γ²I − D11ᵀD11 − B1ᵀXB1", float(
        np.linalg.norm(M, 2)))
    N = Mvv - Mvw @ np.linalg.solve(Mww, Mvw.T)
    Nuu, Nux = N[n:, n:], N[n:, :n]
    _require_positive(Nuu, f"γ = {gamma:.6g}: the control Hessian N_uu", float(
        np.linalg.norm(N, 2)))
    return np.linalg.solve(Nuu, Nux)


def _require_positive(M: NDArray, name: str, scale: float) -> None:
    """Raise unless M > 0: proved infeasible when clearly not, undecided within round-off."""
    smallest = float(np.linalg.eigvalsh((M + M.T) / 2).min())
    if smallest > 0:
        return
    if smallest < -DEFINITENESS_RTOL * scale:
        raise InfeasibleGammaError(f"{name} is not positive definite (smallest eigenvalue "
                                   f"{smallest:.3e})")
    raise UndecidedGammaError(f"{name} is singular to within round-off (smallest eigenvalue "
                              f"{smallest:.3e})")


def discrete_hinf_state_feedback(P: GeneralizedPlant, gamma: float | None = None, *,
                                 tol: float = 1e-4, balance: bool = True,
                                 display: bool = False) -> DiscreteHinfStateFeedbackDesign:
    """Discrete H∞ state feedback u = −K_c x by one discrete Riccati equation.

    During the γ bisection a level is feasible when the Riccati equation has a
    verified stabilizing X ≥ 0 and Δ, N_uu > 0 (the theorem's conditions); the
    final γ is then confirmed by the exact ‖T_zw‖∞ on the unit circle
    (:func:`cltr.norms.hinf_norm`), raised by steps of tol if round-off at the
    optimum makes it fail (:func:`cltr.gamma_search.confirm_gamma`).

    Parameters
    ----------
    P
        Discrete generalized plant (``dt`` > 0); C₂, D₂₁, D₂₂ are not used.
    gamma
        The level γ; ``None`` bisects for the smallest feasible γ to ``tol``.
    tol
        Relative tolerance of the γ search.
    balance
        Solve for the balanced plant at unit level
        (:meth:`~cltr.generalized.GeneralizedPlant.balanced`) and map K_c back
        (default), so that γ does not depend on units; ``False`` solves in the
        plant's own coordinates.
    display
        Print each γ tested, as it is tested (MATLAB ``hinfsyn`` style).

    Warns
    -----
    HighGainWarning
        If the gain N_uu⁻¹N_ux exceeds 10⁸ in the units the discrete Riccati
        equation was solved in; the message names a larger γ that tames it.

    Raises
    ------
    TimeDomainError
        If P is continuous.
    StabilizabilityError
        If (A, B₂) is not stabilizable.
    InfeasibleGammaError
        If an explicitly given γ is proved not achievable.
    UndecidedGammaError
        If an explicitly given γ could neither be verified nor refuted.

    Examples
    --------
    >>> P = GeneralizedPlant(A=[[0.5]], B1=[[1.0]], B2=[[1.0]], C1=[[1.0], [0.0]],
    ...                      D12=[[0.0], [1.0]], dt=1.0)
    >>> design = discrete_hinf_state_feedback(P, tol=1e-6)
    >>> bool(design.closed_loop_norm < design.gamma), round(design.gamma, 4)   # √5/2, K_c = ½
    (True, 1.118)
    """
    P = require_generalized(P, "discrete_hinf_state_feedback")
    P.require_domain("discrete", "discrete_hinf_state_feedback")
    P.require_hinf_assumptions("discrete_hinf_state_feedback", measured=False)
    # Solve in balanced units at unit level (z divided by γ) and map the gain back, so
    # that the result does not depend on units: cltr.generalized.GeneralizedPlant.balanced.
    scaled, scaling = P.solving_form(balance)

    def attempt(level: float, exact: bool = False) -> DiscreteHinfStateFeedbackDesign:
        plant, unit = scaling.level_problem(scaled, level)
        B = np.hstack([plant.B1, plant.B2])
        D = np.hstack([plant.D11, plant.D12])
        R = D.T @ D - sla.block_diag(unit**2 * np.eye(P.nw), np.zeros((P.nu, P.nu)))
        try:
            X = solve_dare(plant.A, B, plant.C1.T @ plant.C1, (R + R.T) / 2, plant.C1.T @ D,
                           require="psd")
        except RiccatiNoSolutionError as exc:
            raise InfeasibleGammaError(f"γ = {level:.6g} (proved): {exc}") from exc
        except CLTRError as exc:
            raise UndecidedGammaError(f"γ = {level:.6g}: {exc}") from exc
        Kc = scaling.state_gain(_gain(plant, X.X, unit))
        closed = P.state_feedback_closed_loop(Kc)
        if not is_stable(closed):
            raise UndecidedGammaError(f"γ = {level:.6g}: A − B2 Kc is not stable (round-off)")
        norm = float("nan")
        if exact:
            norm = hinf_norm(closed).norm
            if not norm < level:
                raise UndecidedGammaError(f"γ = {level:.6g}: ‖T_zw‖∞ = {norm:.6g} is not "
                                          "below γ")
        return DiscreteHinfStateFeedbackDesign(gamma=level, Kc=Kc, X=X, closed_loop=closed,
                                         closed_loop_norm=norm, trials=())

    def cautions(design: DiscreteHinfStateFeedbackDesign) -> DiscreteHinfStateFeedbackDesign:
        return replace(design, warnings=high_gain_cautions(
            design.Kc, design.gamma, P.D12, lambda level: attempt(level, exact=True).Kc,
            scaling.scaled_state_gain))

    search = synthesize(LevelTests(
        screen=attempt, prove=None, design=lambda level: attempt(level, exact=True),
        lower=float(np.linalg.norm(P.D11, 2)) if P.D11.size else 0.0,
        start=lambda: scaling.search_start), gamma, tol, display)
    return cautions(replace(search.result, trials=search.trials, gamma_lower=search.gamma_lower))


def __getattr__(name: str) -> object:
    """An old name of this module, renamed for one naming scheme (:mod:`cltr.renames`)."""
    return renamed_attribute(__name__, name)
