"""H∞ state feedback by one Riccati equation (thesis section 2.6.2, [18]).

The Zhou–Khargonekar procedure as the thesis prints it. For γ with
γ²I − D₁₁ᵀD₁₁ > 0, factor D₁₂ = UΣ₂ (rank i), take Φ with ΦΣ₂ᵀ = 0, and form

    N = (γ²I − D₁₁ᵀD₁₁)⁻¹,   R = I + D₁₁ N D₁₁ᵀ,
    Ξ_H = Σ₂ᵀ(Σ₂Σ₂ᵀ)⁻¹(UᵀRU)⁻¹(Σ₂Σ₂ᵀ)⁻¹Σ₂,
    A_H = A + B₁ N D₁₁ᵀC₁,   B_H = B₂ + B₁ N D₁₁ᵀD₁₂,
    C_H = R^½ C₁,   D_H = B₁ N^½,   E_H = R^½ D₁₂.

If for some ε > 0 the Riccati equation (2.6.2-1)

    (A_H − B_HΞ_HE_HᵀC_H)ᵀX + X(A_H − B_HΞ_HE_HᵀC_H) + X D_HD_HᵀX − X B_HΞ_HB_HᵀX
        − (1/ε) X B_HΦᵀΦB_HᵀX + C_Hᵀ(I − E_HΞ_HE_Hᵀ)C_H + εQ = 0

has a solution X > 0, the gain (2.6.2-2)

    K_c = ((1/2ε)ΦᵀΦ + Ξ_H)B_HᵀX + Ξ_HE_HᵀC_H

makes A − B₂K_c stable and ‖T_cs‖∞ < γ for u = −K_c x, with
T_cs(s) = (C₁ − D₁₂K_c)(sI − A + B₂K_c)⁻¹B₁ + D₁₁ (2.6.2-3). (The OCR copy
prints E_H where the transpose E_Hᵀ is needed for the products to exist.)

Since Ξ_H and ΦᵀΦ/ε act on complementary subspaces, M = Ξ_H + ΦᵀΦ/ε is
positive definite, and (2.6.2-1) is the indefinite-weight Riccati equation
with B = [D_H B_H] and R = diag(−I, M⁻¹), which :func:`cltr.riccati.solve_care`
solves and verifies.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import control as ct
import numpy as np
import scipy.linalg as sla
from numpy.typing import ArrayLike, NDArray

from cltr.diagnostics import high_gain_cautions
from cltr.errors import (
    CLTRError,
    InfeasibleGammaError,
    ParameterError,
    RiccatiNoSolutionError,
    UndecidedGammaError,
)
from cltr.gamma_search import GammaTrial, LevelTests, reconciled, synthesize
from cltr.generalized import GeneralizedPlant, require_generalized
from cltr.norms import hinf_norm, hinf_norm_below
from cltr.renames import renamed_attribute
from cltr.report import DesignReport
from cltr.riccati import (
    RiccatiSolution,
    Screening,
    psd_sqrt,
    screen_care,
    solve_care,
)
from cltr.validation import as_matrix, unstable_region

__all__ = ["HinfStateFeedbackDesign", "ZhouKhargonekarData", "hinf_state_feedback",
           "riccati_matrices", "solve_at", "state_feedback_controller", "state_feedback_gain",
           "zhou_khargonekar_data"]

#: The ε grid of step (4) of section 2.6.2 (start at ε = 1 and decrease it until
#: (2.6.2-1) has a positive definite solution): 1, 10⁻¹, …, 10⁻¹².
EPSILONS = tuple(10.0 ** -k for k in range(0, 13))
#: Grid indices probed to decide feasibility at a γ: the smallest ε first, then larger
#: ones while the answer is undecided. Both ε-terms of (2.6.2-1) shrink with ε, so in
#: exact arithmetic a γ feasible for some ε of the grid is feasible for the smallest,
#: and a certificate of infeasibility at the smallest ε holds for every ε of the grid.
#: In floating point the smallest ε can fail by round-off alone (its 1/ε term reaches
#: 10¹²: seen on the large space structure and on a benign 2×2 plant whose gains at
#: ε = 10⁻¹² overflow the solver), so a solver failure there is not a verdict: the
#: larger ε of the list are tried before the level is called undecided.
PROBES = (len(EPSILONS) - 1, len(EPSILONS) - 4, len(EPSILONS) - 7, len(EPSILONS) - 10, 0)
#: The rules for the ε of the returned design (``eps_choice`` of :func:`hinf_state_feedback`).
EPS_CHOICES = ("largest", "lowest level")


class _NoSolutionAtEpsError(CLTRError):
    """(2.6.2-1) at one ε has no X ≥ 0: ``proved`` by a certificate, or by a screening only."""

    def __init__(self, message: str, proved: bool) -> None:
        super().__init__(message)
        self.proved = proved


@dataclass(frozen=True)
class ZhouKhargonekarData:
    """The matrices of section 2.6.2 at one γ (step (2) of the algorithm)."""

    U: NDArray[np.float64]
    Sigma2: NDArray[np.float64]
    Phi: NDArray[np.float64]
    Xi: NDArray[np.float64]
    R: NDArray[np.float64]
    A_H: NDArray[np.float64]
    B_H: NDArray[np.float64]
    C_H: NDArray[np.float64]
    D_H: NDArray[np.float64]
    E_H: NDArray[np.float64]


@dataclass(frozen=True, repr=False)
class HinfStateFeedbackDesign(DesignReport):
    """An H∞ state-feedback design u = −K_c x.

    Attributes
    ----------
    gamma
        The level γ (the smallest γ proved feasible when searching).
    Kc
        The gain (2.6.2-2).
    X
        The verified solution of (2.6.2-1), positive (semi)definite (for the
        balanced plant unless ``balance=False``).
    eps
        The ε for which (2.6.2-1) was solved (likewise).
    closed_loop
        T_cs of eq. (2.6.2-3).
    closed_loop_norm
        ‖T_cs‖∞, computed exactly; below γ.
    data
        U, Σ₂, Φ, Ξ_H, R, A_H, … at γ.
    trials
        Every (γ, ε) tried, its outcome and why.
    gamma_lower
        A proved lower bound on the optimum of the problem posed: the optimum
        lies in [``gamma_lower``, ``closed_loop_norm``]. Where D₁₂ has full column
        rank and P₁₂ no zero on the imaginary axis it is the largest γ proved
        infeasible (the ε = 0 equation decides), equal to ``gamma`` within ``tol``
        when every trial was decided; otherwise (a *regularized* problem) it is
        σ̄(D₁₁) = ‖T_cs(∞)‖, which no static state feedback can go below (the
        search's certificates bound only the ε-family, see
        ``regularized_gamma_lower``). Never above the level the design reaches: a
        certificate that design contradicts is demoted to undecided
        (:func:`cltr.gamma_search.reconciled`).
    regularized_gamma_lower
        For a singular D₁₂, or a P₁₂ with a zero on the imaginary axis, only
        (``None`` otherwise): the largest γ proved infeasible for every
        ε ≥ 10⁻¹² of the grid, the lower end of the ε-family's bracket
        [``regularized_gamma_lower``, ``gamma``]. The problem's own infimum,
        approached as ε → 0, can lie below it: for such a problem
        ``closed_loop_norm``, the level reached, is the result.
    warnings
        The :mod:`cltr.diagnostics` warnings the design issued, as text.
    """

    gamma: float
    Kc: NDArray[np.float64]
    X: RiccatiSolution
    eps: float
    closed_loop: ct.StateSpace
    closed_loop_norm: float
    data: ZhouKhargonekarData
    trials: tuple[GammaTrial, ...]
    gamma_lower: float = 0.0
    warnings: tuple[str, ...] = ()
    regularized_gamma_lower: float | None = None

    @property
    def controller(self) -> ct.StateSpace:
        """The static controller u = −K_c x, with inputs ``x[i]`` and outputs ``u[i]``."""
        return state_feedback_controller(self.Kc)


def _rank(singular_values: NDArray) -> int:
    """The rank of D₁₂ that section 2.6.2's factorization D₁₂ = UΣ₂ uses."""
    largest = singular_values[0] if singular_values.size else 0.0
    return int(np.sum(singular_values > 1e-12 * max(1.0, largest)))


def zhou_khargonekar_data(P: GeneralizedPlant, gamma: float) -> ZhouKhargonekarData:
    """Step (2) of section 2.6.2: U, Σ₂, Φ, Ξ_H, R, A_H, B_H, C_H, D_H, E_H at γ.

    Raises
    ------
    InfeasibleGammaError
        If γ²I − D₁₁ᵀD₁₁ is not positive definite.

    Examples
    --------
    >>> P = GeneralizedPlant(A=[[1.0]], B1=[[1.0]], B2=[[1.0]], C1=[[1.0]])
    >>> data = zhou_khargonekar_data(P, 2.0)       # D12 = 0: Ξ_H = 0, Φ = I
    >>> data.Xi, data.Phi, data.D_H
    (array([[0.]]), array([[1.]]), array([[0.5]]))
    """
    D11, D12 = P.D11, P.D12
    margin = gamma**2 * np.eye(P.nw) - D11.T @ D11
    if np.linalg.eigvalsh(margin).min() <= 0:
        raise InfeasibleGammaError(
            f"γ = {gamma:.6g} does not make γ²I − D11ᵀD11 positive definite "
            f"(σ̄(D11) = {np.linalg.norm(D11, 2):.6g})")
    N = np.linalg.inv(margin)
    R = np.eye(P.nz) + D11 @ N @ D11.T
    left, singular, right_t = np.linalg.svd(D12)
    rank = _rank(singular)
    U = left[:, :rank] * singular[:rank]
    Sigma2 = right_t[:rank]
    Phi = right_t[rank:]
    if rank:
        gram_inv = np.linalg.inv(Sigma2 @ Sigma2.T)
        Xi = Sigma2.T @ gram_inv @ np.linalg.inv(U.T @ R @ U) @ gram_inv @ Sigma2
    else:
        Xi = np.zeros((P.nu, P.nu))
    root_R = psd_sqrt(R)
    return ZhouKhargonekarData(
        U=U, Sigma2=Sigma2, Phi=Phi, Xi=Xi, R=R,
        A_H=P.A + P.B1 @ N @ D11.T @ P.C1, B_H=P.B2 + P.B1 @ N @ D11.T @ D12,
        C_H=root_R @ P.C1, D_H=P.B1 @ psd_sqrt(N), E_H=root_R @ D12)


def riccati_matrices(P: GeneralizedPlant, data: ZhouKhargonekarData, eps: float, Q: NDArray
                     ) -> tuple[NDArray, NDArray, NDArray, NDArray]:
    """(A, B, Q, R) of (2.6.2-1) at ε in the form AᵀX + XA − XBR⁻¹BᵀX + Q = 0.

    B = [D_H B_H] and R = diag(−I, M⁻¹) with M = Ξ_H + ΦᵀΦ/ε. ε = 0 is admissible when
    D₁₂ has full column rank (Φ is empty): then it is the standard state-feedback
    H∞ equation, with no ε-term at all.

    M⁻¹ is formed in closed form, M⁻¹ = Ξ_H⁺ + εΦᵀΦ with Ξ_H⁺ = Σ₂ᵀ(UᵀRU)Σ₂: Ξ_H and
    ΦᵀΦ act on complementary subspaces and Φ has orthonormal rows. Inverting the sum
    M instead loses Ξ_H's part where ΦᵀΦ/ε dwarfs it (COMPleib AC9 in balanced units:
    cond(M) ≈ 10²², which numpy refused as singular).
    """
    H = data
    M_inv = H.Sigma2.T @ (H.U.T @ H.R @ H.U) @ H.Sigma2 + (
        eps * H.Phi.T @ H.Phi if H.Phi.size else 0.0)
    A_bar = H.A_H - H.B_H @ H.Xi @ H.E_H.T @ H.C_H
    # E_HΞ_HE_Hᵀ is the orthogonal projector onto range(E_H), so C_Hᵀ(I − E_HΞ_HE_Hᵀ)C_H
    # is the Gram matrix of C_H's part orthogonal to it: formed so, it has no cancellation
    # (it is exactly 0 for a square D₁₂, where the difference left 10⁻¹⁶ of noise that a
    # Hamiltonian with a 10¹³ quadratic term turned into a false "no solution").
    rank = H.Sigma2.shape[0]
    orthogonal = np.linalg.svd(H.E_H)[0][:, rank:].T @ H.C_H
    Q_bar = orthogonal.T @ orthogonal + eps * Q
    B_bar = np.hstack([H.D_H, H.B_H])
    R_bar = sla.block_diag(-np.eye(P.nw), M_inv)
    return A_bar, B_bar, (Q_bar + Q_bar.T) / 2, (R_bar + R_bar.T) / 2


def state_feedback_gain(data: ZhouKhargonekarData, eps: float, X: NDArray) -> NDArray:
    """The gain (2.6.2-2), K_c = ((1/2ε)ΦᵀΦ + Ξ_H)B_HᵀX + Ξ_HE_HᵀC_H."""
    H = data
    singular = H.Phi.T @ H.Phi / (2 * eps) if H.Phi.size else 0.0
    return (singular + H.Xi) @ H.B_H.T @ X + H.Xi @ H.E_H.T @ H.C_H


def solve_at(P: GeneralizedPlant, data: ZhouKhargonekarData, eps: float, Q: NDArray,
             initial: NDArray | None = None) -> tuple[NDArray, RiccatiSolution]:
    """Solve (2.6.2-1) at ε and return the gain (2.6.2-2) with the verified X ≥ 0.

    X's closed loop may be stable only by its computed eigenvalues
    (``X.stabilizing`` is then ``False``); the synthesis then verifies A − B₂K_c
    and ‖T_cs‖∞ < γ directly. ``initial`` (X at the same ε and a neighbouring γ)
    starts Newton's iteration if the direct solvers give no verified answer.
    """
    X = solve_care(*riccati_matrices(P, data, eps, Q), require="psd", certify_stability=False,
                   initial=initial)
    return state_feedback_gain(data, eps, X.X), X


def state_feedback_controller(Kc: NDArray) -> ct.StateSpace:
    """The static gain u = −K_c x as a system with inputs ``x[i]`` and outputs ``u[i]``.

    Examples
    --------
    >>> state_feedback_controller(np.array([[2.0, 3.0]])).D
    array([[-2., -3.]])
    """
    return ct.ss(np.zeros((0, 0)), np.zeros((0, Kc.shape[1])), np.zeros((Kc.shape[0], 0)), -Kc,
                 name="K", inputs=[f"x[{i}]" for i in range(Kc.shape[1])],
                 outputs=[f"u[{i}]" for i in range(Kc.shape[0])])


class _AtLevel:
    """(2.6.2-1) at one γ: the ε probes that decide it, and the ε scan of step (4)."""

    def __init__(self, levels: _StateFeedbackLevels, level: float, screen: bool) -> None:
        self.levels, self.level, self.screen = levels, level, screen
        self.plant, unit = levels.scaling.level_problem(levels.plant, level)
        self.data = zhou_khargonekar_data(self.plant, unit)
        self.reasons: dict[int, str] = {}
        self.proved: set[int] = set()

    def feasible_at(self, index: int, screened: bool | None = None
                    ) -> HinfStateFeedbackDesign | None:
        """The design at ε = EPSILONS[index], or None with the reason (and proof) recorded."""
        try:
            return self.levels.at_eps(self.level, self.plant, self.data, EPSILONS[index],
                                      self.screen if screened is None else screened)
        except _NoSolutionAtEpsError as exc:
            if not exc.proved:
                raise
            self.reasons[index] = f"ε={EPSILONS[index]:.0e}: proved: {exc}"
            self.proved.add(index)
            return None
        except CLTRError as exc:
            self.reasons[index] = f"ε={EPSILONS[index]:.0e}: {exc}"
            return None

    def screened_at(self, index: int) -> HinfStateFeedbackDesign | None:
        try:
            return self.feasible_at(index, screened=True)
        except _NoSolutionAtEpsError:
            return None

    def probe(self, exact: bool) -> tuple[int | None, HinfStateFeedbackDesign]:
        """The first ε of ``PROBES`` with a design, or (None, the ε = 0 design) where it decides.

        Raises the level's verdict: infeasible on a certificate at the smallest ε,
        undecided where a screening fails there or every probe fails unproved.
        """
        level, data = self.level, self.data
        if not (exact or self.screen or not self.levels.limit_decides):
            # The full test where D12 has full column rank: the ε = 0 equation decides γ
            # in any units, and the probes' equations differ from it only by εQ, so
            # where it is undecided they are too (each a verified solve and a Newton
            # iteration: five times the cost of a proof walk's undecided level).
            return None, self.levels.limit_design(level, self.plant, data)
        for index in PROBES:
            try:
                design = self.feasible_at(index)
            except _NoSolutionAtEpsError as exc:       # a screening only
                if index == PROBES[0]:
                    # Larger ε only strengthens both ε-terms: a screening that fails at
                    # the smallest ε stops here (undecided; the
                    # search's full test decides at the level it ends on).
                    raise UndecidedGammaError(
                        f"γ = {level:.6g}: ε={EPSILONS[index]:.0e}: {exc}") from exc
                self.reasons[index] = f"ε={EPSILONS[index]:.0e}: {exc}"
                design = None
            if design is not None:
                return index, design
            if index in self.proved and index == PROBES[0]:
                if self.levels.limit_decides:
                    # D12 has full column rank: ε = 0 is admissible and its equation
                    # decides γ in any units. A certificate at ε = 1e-12 alone is none:
                    # εQ need not be small where Ξ_H is large (a tiny D12 in the
                    # units solved in), and was seen to refuse a feasible γ.
                    limit = self.levels.limit_design(level, self.plant, data)
                    return None, self.levels.verified(limit, level) if exact else limit
                # A certificate at the smallest ε holds for every ε of the grid.
                raise InfeasibleGammaError(
                    f"γ = {level:.6g}: (2.6.2-1) has no stabilizing solution X ≥ 0 for any "
                    f"ε ≥ {EPSILONS[index]:.0e} ({self.reasons[index]})")
        if self.levels.limit_decides:
            # D12 has full column rank: the ε = 0 equation, the standard H∞ state
            # feedback one, decides where every ε of the grid was undecided.
            try:
                limit = self.levels.limit_design(level, self.plant, data)
            except UndecidedGammaError:
                pass
            else:
                return None, self.levels.verified(limit, level) if exact else limit
        raise UndecidedGammaError(
            f"γ = {level:.6g}: (2.6.2-1) has no verified solution X ≥ 0 for ε = "
            f"{', '.join(f'{EPSILONS[i]:.0e}' for i in PROBES)} (nor for ε = 0 where D12 "
            f"has full column rank), and no certificate that none exists (smallest ε: "
            f"{self.reasons[PROBES[0]]})")

    def largest_eps(self, index: int, design: HinfStateFeedbackDesign) -> HinfStateFeedbackDesign:
        """Step (4): the design at the largest ε of the grid that works, verified in full.

        Larger ε only strengthens both ε-terms of (2.6.2-1), so a galloping search
        goes up the grid from the ε found (steps 1, 2, 4, … grid places) and bisects
        the last gap, with screened solutions; near the optimum only the smallest ε
        work and it ends after one more screening. The ε it picks is then solved and
        verified in full (largest ε first, the verified ε of the probes last).
        """
        found, works = index, {index: design}
        failed, step = -1, 1
        while index > 0:
            trial = max(index - step, 0)
            candidate = self.screened_at(trial)
            if candidate is None:
                failed = trial
                break
            works[trial], index, step = candidate, trial, 2 * step
        while failed + 1 < index:
            middle = (failed + 1 + index) // 2
            candidate = self.screened_at(middle)
            if candidate is None:
                failed = middle
            else:
                works[middle], index = candidate, middle
        failure: CLTRError | None = None
        for trial in sorted(works):
            candidate = works[trial] if trial == found else self.feasible_at(trial)
            if candidate is None:
                continue
            try:
                return self.levels.verified(candidate, self.level)
            except UndecidedGammaError as exc:
                failure = exc
        raise failure or UndecidedGammaError(f"γ = {self.level:.6g}: no ε of the scan verified")

    def lowest_level(self, index: int, design: HinfStateFeedbackDesign) -> HinfStateFeedbackDesign:
        """Of the grid's ε with a verified design at this γ, the one whose ‖T_cs‖∞ is least.

        Every ε of the grid is solved and verified in full (``design`` is the one
        the probes found at ``EPSILONS[index]``) and its exact ‖T_cs‖∞ compared.
        """
        best: HinfStateFeedbackDesign | None = None
        failure: CLTRError | None = None
        for trial in range(len(EPSILONS)):
            candidate = design if trial == index else self.feasible_at(trial)
            if candidate is None:
                continue
            try:
                candidate = self.levels.verified(candidate, self.level)
            except UndecidedGammaError as exc:
                failure = exc
                continue
            if best is None or candidate.closed_loop_norm < best.closed_loop_norm:
                best = candidate
        if best is None:
            raise failure or UndecidedGammaError(f"γ = {self.level:.6g}: no ε of the grid verified")
        return best


class _StateFeedbackLevels:
    """The level tests of (2.6.2-1) that :func:`cltr.gamma_search.synthesize` runs.

    One Riccati equation per γ of the search, solved cheaply. A search trial
    screens (2.6.2-1) by one ordered Schur form of its Hamiltonian
    (:func:`cltr.riccati.screen_care`; the verified solver where the screening
    is unusable) and checks the theorem's conditions: X > 0 and stabilizing,
    A − B₂K_c stable; where X is only ≥ 0 the theorem says nothing and
    ‖T_cs‖∞ < γ is tested by one Hamiltonian eigenvalue problem
    (:func:`cltr.norms.hinf_norm_below`). A screening that rejects a level is not
    a proof: the level is undecided, and the verified test is run once at the
    lower end of the final bracket, so that ``gamma_lower`` is proved. The
    returned design is solved and verified in full and its ‖T_cs‖∞ computed
    exactly (:func:`cltr.gamma_search.confirm_gamma`). At that γ the ε of step (4)
    is found by a galloping scan up the grid from the ε the search used, with
    screened solutions, stopping at the first failure (usually one more
    screening, because near the optimum only the smallest ε work); the ε it
    picks is then verified in full.

    (2.6.2-1) is solved for ``plant`` (the balanced plant, or the plant itself in
    its own units after :meth:`in_plant_units`), and K_c mapped back to P's units.
    """

    def __init__(self, P: GeneralizedPlant, weight: NDArray, balance: bool,
                 eps_choice: str = "largest", limit_decides: bool = True) -> None:
        self.P, self.weight, self.balance, self.eps_choice = P, weight, balance, eps_choice
        # Whether the ε = 0 equation decides γ: D12 of full column rank and P12 with no
        # zero on the imaginary axis (where it has one, that equation has no stabilizing
        # solution at any γ, and a negative X it yields proves nothing).
        self.limit_decides = limit_decides
        self.plant, self.scaling = P.solving_form(balance)
        self.neighbours: dict[float, NDArray] = {}   # X at each ε, from the last γ with one

    def in_plant_units(self) -> None:
        """Another formulation of the same problem, for a retry: the plant's own units."""
        self.plant, self.scaling = self.P.solving_form(False)
        self.neighbours.clear()

    def at_eps(self, level: float, plant: GeneralizedPlant, data: ZhouKhargonekarData,
               eps: float, screen: bool = False) -> HinfStateFeedbackDesign:
        """The design at one ε, its X screened or verified, or the reason there is none."""
        X: RiccatiSolution | Screening | None = None
        if screen:                         # a level the search only tests
            X = screen_care(*riccati_matrices(plant, data, eps, self.weight))
            if X is not None and not X.stable:
                X = None
            if X is not None and X.definiteness not in ("positive definite",
                                                        "positive semidefinite"):
                raise _NoSolutionAtEpsError(f"screening: X is {X.definiteness} (not certified)",
                                            proved=False)
        if X is None:
            try:
                X = solve_care(*riccati_matrices(plant, data, eps, self.weight), require="psd",
                               certify_stability=False, initial=self.neighbours.get(eps))
            except RiccatiNoSolutionError as exc:
                raise _NoSolutionAtEpsError(str(exc), proved=True) from exc
        self.neighbours[eps] = X.X
        Kc = self.scaling.state_gain(state_feedback_gain(data, eps, X.X))
        P = self.P
        # The theorem makes A − B2 Kc stable and ‖T_cs‖∞ < γ when X > 0; a failure of
        # either with a verified X is round-off, not a proof.
        if unstable_region(np.linalg.eigvals(P.A - P.B2 @ Kc), "continuous").any():
            raise UndecidedGammaError("A − B2 Kc is not stable (round-off at a verified X)")
        # X > 0 and stabilizing: the theorem gives ‖T_cs‖∞ < γ. X only ≥ 0 (near the
        # optimum, or where X is singular over a range of γ) proves nothing: the norm
        # is tested directly, by one Hamiltonian eigenvalue problem.
        theorem = X.definiteness == "positive definite" and (
            X.stable if isinstance(X, Screening) else X.stabilizing)
        if not theorem and not hinf_norm_below(P.state_feedback_closed_loop(Kc), level):
            raise UndecidedGammaError("‖T_cs‖∞ is not below γ although X ≥ 0 (X is singular "
                                      "or its stability uncertified)")
        # The returned design's norm is computed exactly (confirm_gamma).
        return HinfStateFeedbackDesign(gamma=level, Kc=Kc, X=X, eps=eps, closed_loop=None,
                                 closed_loop_norm=float("nan"), data=data, trials=())

    def limit_design(self, level: float, plant: GeneralizedPlant, data: ZhouKhargonekarData
                     ) -> HinfStateFeedbackDesign:
        """The design at ε = 0 (D₁₂ of full column rank), or a verdict valid for every ε."""
        try:
            return self.at_eps(level, plant, data, 0.0)
        except _NoSolutionAtEpsError as exc:
            if not exc.proved:
                raise UndecidedGammaError(f"γ = {level:.6g}: ε = 0: {exc}") from exc
            raise InfeasibleGammaError(
                f"γ = {level:.6g}: (2.6.2-1) has no stabilizing solution X ≥ 0 for any ε ≥ 0 "
                f"(D12 has full column rank, so its ε = 0 form decides): {exc}") from exc
        except CLTRError as exc:
            raise UndecidedGammaError(f"γ = {level:.6g}: ε = 0: {exc}") from exc

    def verified(self, candidate: HinfStateFeedbackDesign, level: float) -> HinfStateFeedbackDesign:
        """``candidate`` with its closed loop T_cs and its exact norm, which must be below γ."""
        closed = self.P.state_feedback_closed_loop(candidate.Kc)
        norm = hinf_norm(closed).norm
        if not norm < level:
            raise UndecidedGammaError(f"γ = {level:.6g}: ‖T_cs‖∞ = {norm:.6g} is not below γ "
                                      "although X ≥ 0 (round-off)")
        return replace(candidate, closed_loop=closed, closed_loop_norm=norm)

    def attempt(self, level: float, exact: bool = False, screen: bool = False
                ) -> HinfStateFeedbackDesign:
        """The level's test: screened (``screen``), full, or the exact design (``exact``)."""
        at = _AtLevel(self, level, screen)
        index, design = at.probe(exact)
        if index is None or not exact:
            return design
        if self.eps_choice == "lowest level":
            return at.lowest_level(index, design)
        return at.largest_eps(index, design)

    def level_tests(self, lower: float, regularized: bool) -> LevelTests[HinfStateFeedbackDesign]:
        """What :func:`cltr.gamma_search.synthesize` needs: screen, prove, design at a level."""
        return LevelTests(screen=lambda level: self.attempt(level, screen=True),
                          prove=self.attempt, design=lambda level: self.attempt(level, exact=True),
                          lower=lower, start=lambda: self.scaling.search_start,
                          describe=lambda design: f"feasible with ε = {design.eps:.0e}",
                          reformulate=self.in_plant_units if self.balance else None,
                          shared_proofs=not regularized)

    def cautions(self, design: HinfStateFeedbackDesign) -> HinfStateFeedbackDesign:
        """``design`` with the high-gain warnings of :func:`cltr.diagnostics.high_gain_cautions`."""
        return replace(design, warnings=high_gain_cautions(
            design.Kc, design.gamma, self.P.D12,
            lambda level: self.attempt(level, exact=True).Kc, self.scaling.scaled_state_gain))


def hinf_state_feedback(P: GeneralizedPlant, gamma: float | None = None, *, tol: float = 1e-4,
                        Q: ArrayLike | None = None, balance: bool = True,
                        eps_choice: str = "largest", display: bool = False
                        ) -> HinfStateFeedbackDesign:
    """H∞ state feedback u = −K_c x by the one-Riccati algorithm of section 2.6.2.

    Works for any rank of D₁₂, including D₁₂ = 0 (then Ξ_H = 0 and the gain is
    carried by the ε term, which is how the thesis obtains gains of 10⁸), and
    for D₁₁ ≠ 0. The returned design uses the largest ε of the grid 1, 10⁻¹, …,
    10⁻¹² (steps (3)–(4)) for which (2.6.2-1) has a verified stabilizing
    solution X that is positive definite to working accuracy (near the optimum
    its smallest eigenvalue falls within the round-off estimate, so X ≥ 0 is
    what can be verified) and whose gain makes A − B₂K_c stable and
    ‖T_cs‖∞ < γ (exact norm) — the conclusions the theorem draws from X > 0,
    checked directly.

    Verdicts: smaller ε only weakens both ε-terms of (2.6.2-1), so a γ feasible
    for some ε of the grid is feasible for the smallest, and a certificate that
    (2.6.2-1) has no stabilizing X ≥ 0 at the smallest ε proves γ infeasible for
    every ε of the grid (:class:`~cltr.errors.InfeasibleGammaError`). A solver
    failure at the smallest ε proves nothing: ε = 10⁻⁹, 10⁻⁶, 10⁻³ and 1 are
    tried next (``PROBES``), with Newton's iteration from X at the same ε and
    the previous γ as the last resort, and if none is verified the level is
    undecided (:class:`~cltr.errors.UndecidedGammaError`).

    Cost: one Riccati equation per γ of the search, screened by one ordered Schur
    form of its Hamiltonian (:func:`cltr.riccati.screen_care`). A failed screening
    is undecided, not a proof; the verified test proves the bracket's lower end,
    and the returned level is solved and verified in full, its ‖T_cs‖∞ computed
    exactly, at the largest ε of step (4) (a galloping scan up the grid).

    Parameters
    ----------
    P
        Generalized plant; C₂, D₂₁, D₂₂ are not used (all states are measured).
    gamma
        The level γ; ``None`` bisects for the smallest feasible γ to ``tol``.
    tol
        Relative tolerance of the γ search.
    Q
        The positive definite matrix Q of (2.6.2-1); the identity by default.
    balance
        Solve (2.6.2-1) for the balanced plant
        (:meth:`~cltr.generalized.GeneralizedPlant.balanced`) and map K_c back
        (default), so that γ does not depend on units or realization. ``False``
        solves it in the plant's own coordinates, where ε and Q = I have the
        meaning the thesis gives them (section 2.6.2).
    eps_choice
        Which ε of the grid the returned design uses at its γ. ``"largest"``
        (default) is step (4) of section 2.6.2: the largest ε whose design is
        verified, as the thesis does. ``"lowest level"`` solves and verifies the
        design at every ε of the grid and returns the one whose exact ‖T_cs‖∞ is
        smallest: for a singular D₁₂, where the level reached and not γ is the
        result, the best level the ε-family reaches at γ (one verified solve and
        one exact norm per ε). Where D₁₂ has full column rank and its ε = 0
        equation decides, the ε = 0 design is returned either way.
    display
        Print each γ tested, as it is tested (MATLAB ``hinfsyn`` style).

    Warns
    -----
    HighGainWarning
        If ‖K_c‖₂ > 10⁸ in the units (2.6.2-1) was solved in, naming a larger γ
        whose gain is below it.

    Raises
    ------
    StabilizabilityError
        If (A, B₂) is not stabilizable.
    InfeasibleGammaError
        If an explicitly given γ is proved not achievable for any ε ≥ 10⁻¹² of
        the grid (a certificate at the smallest ε), or no γ is.
    UndecidedGammaError
        If an explicitly given γ could neither be verified nor refuted (solver
        failures on every ε probed).

    Examples
    --------
    >>> P = GeneralizedPlant(A=[[-1.0]], B1=[[1.0]], B2=[[1.0]], C1=[[1.0], [0.0]],
    ...                      D12=[[0.0], [1.0]])
    >>> design = hinf_state_feedback(P, tol=1e-6)
    >>> round(design.gamma, 4), bool(design.closed_loop_norm < design.gamma)
    (0.7071, True)
    """
    P = require_generalized(P, "hinf_state_feedback")
    P.require_domain("continuous", "hinf_state_feedback")
    P.require_hinf_assumptions("hinf_state_feedback", measured=False)
    weight = np.eye(P.n) if Q is None else as_matrix("Q", Q, (P.n, P.n))
    if np.linalg.eigvalsh((weight + weight.T) / 2).min() <= 0:
        raise ParameterError("Q of (2.6.2-1) must be positive definite")
    if eps_choice not in EPS_CHOICES:
        raise ParameterError(f"eps_choice must be one of {', '.join(map(repr, EPS_CHOICES))}, "
                             f"not {eps_choice!r}")
    lower = float(np.linalg.norm(P.D11, 2)) if P.D11.size else 0.0
    # A singular D12's certificates are about the ε-family of the coordinates solved in,
    # and so are those of a P12 with a zero on the imaginary axis (COMPleib NN16): the
    # ε = 0 equation then has no stabilizing solution at any γ, and only the εQ term
    # (Q > 0) makes the regularized one regular.
    singular = _rank(np.linalg.svd(P.D12, compute_uv=False)) < P.nu
    findings = P.axis_zero_findings(measured=False)     # [] for a singular D12
    regularized = singular or bool(findings)
    # Solved in balanced units (states, u, and one factor each for z and w), the gain
    # mapped back, so that the result does not depend on units or realization.
    levels = _StateFeedbackLevels(P, weight, balance, eps_choice, limit_decides=not regularized)
    try:
        search = synthesize(levels.level_tests(lower, regularized), gamma, tol, display)
    except (InfeasibleGammaError, UndecidedGammaError) as exc:
        if not findings:
            raise
        note = f" (a likely cause: {'; '.join(findings)})"
        if isinstance(exc, UndecidedGammaError):
            raise UndecidedGammaError(str(exc) + note, exc.gamma_lower, exc.gamma_upper) from exc
        raise InfeasibleGammaError(str(exc) + note) from exc
    if gamma is not None:
        return levels.cautions(replace(search.result, gamma_lower=search.gamma_lower,
                                       trials=search.trials))
    if regularized:
        # The certificates are about the ε-regularized equation (ε ≥ 10⁻¹² of the grid),
        # whose infimum need not be the problem's, and which a design of the problem
        # reaching below them does not contradict. σ̄(D11) = ‖T_cs(∞)‖ bounds every
        # static state feedback.
        proved = lower if lower <= search.result.closed_loop_norm else 0.0
        return levels.cautions(replace(search.result, trials=search.trials, gamma_lower=proved,
                                       regularized_gamma_lower=search.gamma_lower))
    # D12 has full column rank: the certificates are about the problem posed, and one
    # its own design contradicts is false.
    search = reconciled(search, search.result.closed_loop_norm)
    return levels.cautions(replace(search.result, trials=search.trials,
                                   gamma_lower=search.gamma_lower))


def __getattr__(name: str) -> object:
    """An old name of this module, renamed for one naming scheme (:mod:`cltr.renames`)."""
    return renamed_attribute(__name__, name)
