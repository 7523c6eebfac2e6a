"""Output-feedback H∞ synthesis by two Riccati equations (thesis section 2.5.5.2, [13]).

The central controller of Doyle, Glover, Khargonekar and Francis in the
general form of Glover and Doyle (1988), which covers D₁₁ ≠ 0 and
non-orthogonal D₁₂ᵀC₁, B₁D₂₁ᵀ. With D₁₁ = 0, D₁₂ᵀ[C₁ D₁₂] = [0 I] and
[B₁; D₂₁]D₂₁ᵀ = [0; I] it reduces to the thesis's formulas

    AᵀX + XA + X(γ⁻²B₁B₁ᵀ − B₂B₂ᵀ)X + C₁ᵀC₁ = 0              (2.5.5.2-1)
    AY + YAᵀ + Y(γ⁻²C₁ᵀC₁ − C₂ᵀC₂)Y + B₁B₁ᵀ = 0              (2.5.5.2-2)
    K(s) = [Â B̂; Ĉ 0],  Ĉ = −B₂ᵀX,  B̂ = (I − γ⁻²YX)⁻¹YC₂ᵀ,
    Â = A + γ⁻²B₁B₁ᵀX + B₂Ĉ − B̂C₂,

with the three existence conditions X ≥ 0, Y ≥ 0, ρ(XY) < γ². Full-rank but
unnormalized D₁₂, D₂₁ are normalized by orthogonal transformations of z and
w (which preserve ‖T_zw‖∞) and scalings of u and y; D₂₂ ≠ 0 is removed by a
loop shift. The controller is used as u = K(s)y.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, replace

import control as ct
import numpy as np
from numpy.typing import NDArray

from cltr.diagnostics import level_cautions
from cltr.errors import (
    InfeasibleGammaError,
    PlantAssumptionError,
    RiccatiError,
    RiccatiNoSolutionError,
    UndecidedGammaError,
)
from cltr.gamma_search import GammaTrial, LevelTests, reconciled, synthesize
from cltr.generalized import GeneralizedPlant, require_generalized
from cltr.lti import is_stable, named_controller
from cltr.norms import hinf_norm, hinf_norm_below
from cltr.report import DesignReport
from cltr.riccati import (
    RiccatiSolution,
    Screening,
    screen_care,
    solve_care,
)

__all__ = ["HinfDesign", "hinf_dgkf"]


@dataclass(frozen=True, repr=False)
class HinfDesign(DesignReport):
    """A two-Riccati H∞ design.

    Attributes
    ----------
    gamma
        The level γ the controller was built for (the smallest γ proved
        feasible when searching).
    controller
        The central controller K(s), used as u = K(s)y (inputs ``y[i]``,
        outputs ``u[i]``).
    X
        Verified solution of the control Riccati equation (2.5.5.2-1), for the
        balanced plant (:meth:`~cltr.generalized.GeneralizedPlant.balanced`).
    Y
        Verified solution of the filter Riccati equation (2.5.5.2-2), likewise.
    spectral_radius
        ρ(XY) of the balanced plant, below its γ̃² (γ̃ = γ·w/z of the scaling).
    closed_loop
        T_zw with the controller in place.
    closed_loop_norm
        ‖T_zw‖∞, computed exactly; below γ.
    trials
        Every γ tried, its outcome (feasible, infeasible by a certificate,
        undecided) and why.
    gamma_lower
        The largest γ proved infeasible, or the a-priori feedthrough bound: the
        optimum lies in [``gamma_lower``, ``gamma``].
    warnings
        The :mod:`cltr.diagnostics` warnings the design issued: an
        :class:`~cltr.diagnostics.UncertainLevelWarning` when two evaluations of the
        level reached disagree (the central controller's size is not checked).
    """

    gamma: float
    controller: ct.StateSpace
    X: RiccatiSolution
    Y: RiccatiSolution
    spectral_radius: float
    closed_loop: ct.StateSpace
    closed_loop_norm: float
    trials: tuple[GammaTrial, ...]
    gamma_lower: float = 0.0
    warnings: tuple[str, ...] = ()


@dataclass(frozen=True)
class _Normalized:
    """The plant after z, w rotations and u, y scalings that make D₁₂ = [0; I], D₂₁ = [0 I]."""

    A: NDArray
    B1: NDArray
    B2: NDArray
    C1: NDArray
    C2: NDArray
    D11: NDArray
    D22: NDArray
    u_scale: NDArray   # u = u_scale ũ
    y_scale: NDArray   # ỹ = y_scale y


def _normalize(P: GeneralizedPlant, check: bool = True,
               reported: GeneralizedPlant | None = None) -> _Normalized:
    """Rotate and scale P so that D₁₂ = [0; I] and D₂₁ = [0 I] (full rank required).

    ``check=False`` skips the rank tests, for a rescaled copy of a plant whose
    ranks were checked already. A refusal quotes the singular values of
    ``reported``'s D₁₂ or D₂₁ (the user's plant, where P is its balanced form).
    """
    nz, nu, nw, ny = P.nz, P.nu, P.nw, P.ny
    shown = P if reported is None else reported
    U12, s12, V12t = np.linalg.svd(P.D12)
    if check and (nu > nz or s12.size < nu or s12[-1] <= 1e-12 * max(1.0, s12[0])):
        raise PlantAssumptionError(
            f"DGKF needs D12 of full column rank {nu}; D12 is {nz}×{nu} and its singular "
            f"values are {np.array2string(np.linalg.svd(shown.D12, compute_uv=False), precision=3)}"
            ". Add a control weight (augment(..., wks=...)) or use hinf_state_feedback, which "
            "handles any rank of D12")
    U21, s21, V21t = np.linalg.svd(P.D21)
    if check and (ny > nw or s21.size < ny or s21[-1] <= 1e-12 * max(1.0, s21[0])):
        raise PlantAssumptionError(
            f"DGKF needs D21 of full row rank {ny}; D21 is {ny}×{nw} and its singular values "
            f"are {np.array2string(np.linalg.svd(shown.D21, compute_uv=False), precision=3)}")
    theta_z = np.vstack([U12[:, nu:].T, U12[:, :nu].T])          # z̃ = Θ_z z
    u_scale = V12t.T @ np.diag(1.0 / s12)
    V21 = V21t.T
    theta_w = np.hstack([V21[:, ny:], V21[:, :ny]])             # w = Θ_w w̃
    y_scale = np.diag(1.0 / s21) @ U21.T
    return _Normalized(
        A=P.A, B1=P.B1 @ theta_w, B2=P.B2 @ u_scale, C1=theta_z @ P.C1, C2=y_scale @ P.C2,
        D11=theta_z @ P.D11 @ theta_w, D22=y_scale @ P.D22 @ u_scale,
        u_scale=u_scale, y_scale=y_scale)


def _verdict(name: str, solve: Callable[[], RiccatiSolution]) -> RiccatiSolution:
    """A Riccati solution, or the γ verdict its failure supports: proved or undecided."""
    try:
        return solve()
    except RiccatiNoSolutionError as exc:
        raise InfeasibleGammaError(f"{name} has no solution ≥ 0 (proved): {exc}") from exc
    except RiccatiError as exc:
        raise UndecidedGammaError(f"{name}: {exc}") from exc


def _screened_level(equations: tuple[tuple[NDArray, ...], tuple[NDArray, ...]], gamma: float
                    ) -> tuple[Screening, Screening, float] | None:
    """X, Y and ρ(XY) from Hamiltonian Schur forms if both screen as X, Y ≥ 0, stabilizing.

    ``None`` if a screening is unusable (the full solvers decide then); a screened
    X or Y that is indefinite, or ρ(XY) ≥ γ², is reported as undecided: a
    screening steers the search but proves nothing.
    """
    X, Y = (screen_care(*equation) for equation in equations)
    if X is None or Y is None or not (X.stable and Y.stable):
        return None
    radius = float(np.max(np.abs(np.linalg.eigvals(X.X @ Y.X))))
    psd = ("positive definite", "positive semidefinite")
    if X.definiteness not in psd or Y.definiteness not in psd or not radius < gamma**2:
        raise UndecidedGammaError(
            f"screening: X is {X.definiteness}, Y is {Y.definiteness}, "
            f"ρ(XY)/γ² = {radius / gamma**2:.6g} (not certified)")
    return X, Y, radius


def _verified_level(equations: tuple[tuple[NDArray, ...], tuple[NDArray, ...]], gamma: float,
                    guesses: tuple[NDArray, NDArray] | None
                    ) -> tuple[RiccatiSolution, RiccatiSolution, float]:
    """X, Y verified and ρ(XY) < γ², or the verdict (proved or undecided) that fails."""
    X = _verdict("X (2.5.5.2-1)", lambda: solve_care(
        *equations[0], initial=None if guesses is None else guesses[0]))
    Y = _verdict("Y (2.5.5.2-2)", lambda: solve_care(
        *equations[1], initial=None if guesses is None else guesses[1]))
    radius = float(np.max(np.abs(np.linalg.eigvals(X.X @ Y.X))))
    if not radius < gamma**2:
        # ρ(XY) is certified ≥ γ² only beyond the relative errors of X and Y.
        error = sum(S.forward_error / max(float(np.linalg.norm(S.X, 2)), np.finfo(float).tiny)
                    for S in (X, Y))
        margin = 10.0 * error + 1e-10
        # Relative, so that the message holds in the units the caller reports in (the
        # equations are solved at a normalized level).
        message = f"ρ(XY)/γ² = {radius / gamma**2:.6g} is not below 1"
        if radius >= gamma**2 * (1.0 + margin):
            raise InfeasibleGammaError(message + f" (beyond the relative error {margin:.1e})")
        raise UndecidedGammaError(message + f" but within the relative error {margin:.1e}")
    return X, Y, radius


def _central_controller(N: _Normalized, gamma: float, nu: int, ny: int,
                        guesses: tuple[NDArray, NDArray] | None = None, screen: bool = False
                        ) -> tuple[ct.StateSpace | None, RiccatiSolution | Screening,
                                   RiccatiSolution | Screening, float]:
    """Glover–Doyle central controller at level γ for a normalized plant, D₂₂ = 0.

    ``guesses`` are X and Y at a neighbouring γ, Newton's starting points when the
    direct solvers give no verified answer. ``screen`` (for the levels a search
    only tests) first tries Hamiltonian Schur forms (:func:`cltr.riccati.screen_care`);
    if they are usable and X, Y > 0 it returns their X, Y and ρ(XY) with no
    controller (the theorem needs none), and if X or Y is only ≥ 0 it builds the
    controller from them.
    """
    n, nw, nz = N.A.shape[0], N.B1.shape[1], N.C1.shape[0]
    D11 = N.D11
    D1111, D1112 = D11[:nz - nu, :nw - ny], D11[:nz - nu, nw - ny:]
    D1121, D1122 = D11[nz - nu:, :nw - ny], D11[nz - nu:, nw - ny:]
    bound = _feedthrough_bound(D11, nu, ny)
    if not gamma > bound:
        raise InfeasibleGammaError(
            f"γ = {gamma:.6g} is not above the feedthrough bound {bound:.6g} "
            "(max σ̄ of [D1111 D1112] and [D1111; D1121])")
    D12 = np.vstack([np.zeros((nz - nu, nu)), np.eye(nu)])
    D21 = np.hstack([np.zeros((ny, nw - ny)), np.eye(ny)])
    D1dot = np.hstack([D11, D12])
    Ddot1 = np.vstack([D11, D21])
    B = np.hstack([N.B1, N.B2])
    C = np.vstack([N.C1, N.C2])
    R = D1dot.T @ D1dot - np.diag(np.r_[np.full(nw, gamma**2), np.zeros(nu)])
    Rt = Ddot1 @ Ddot1.T - np.diag(np.r_[np.full(nz, gamma**2), np.zeros(ny)])
    equations = ((N.A, B, N.C1.T @ N.C1, R, N.C1.T @ D1dot),
                 (N.A.T, C.T, N.B1 @ N.B1.T, Rt, N.B1 @ Ddot1.T))
    screened = _screened_level(equations, gamma) if screen else None
    if screened is not None:
        X, Y, radius = screened
        if X.definiteness == Y.definiteness == "positive definite":
            return None, X, Y, radius      # the theorem's conditions: no loop needed
    else:
        X, Y, radius = _verified_level(equations, gamma, guesses)
    F = -X.gain                                   # (nw + nu) × n
    L = -Y.gain.T                                 # n × (nz + ny)
    F12, F2 = F[nw - ny:nw], F[nw:]
    L12, L2 = L[:, nz - nu:nz], L[:, nz:]
    eye_nu, eye_ny = np.eye(nu), np.eye(ny)
    if D1111.size:
        inner_row = np.linalg.inv(gamma**2 * np.eye(nz - nu) - D1111 @ D1111.T)
        inner_col = np.linalg.inv(gamma**2 * np.eye(nw - ny) - D1111.T @ D1111)
        D11_hat = -D1121 @ D1111.T @ inner_row @ D1112 - D1122
        D12_hat = np.linalg.cholesky(eye_nu - D1121 @ inner_col @ D1121.T)
        D21_hat = np.linalg.cholesky(eye_ny - D1112.T @ inner_row @ D1112).T
    else:
        D11_hat = -D1122
        D12_hat = np.linalg.cholesky(eye_nu - (D1121 @ D1121.T / gamma**2 if D1121.size
                                               else 0 * eye_nu))
        D21_hat = np.linalg.cholesky(eye_ny - (D1112.T @ D1112 / gamma**2 if D1112.size
                                               else 0 * eye_ny)).T
    Z = np.linalg.inv(np.eye(n) - Y.X @ X.X / gamma**2)
    B2_hat = Z @ (N.B2 + L12) @ D12_hat
    C2_hat = -D21_hat @ (N.C2 + F12)
    B1_hat = -Z @ L2 + B2_hat @ np.linalg.solve(D12_hat, D11_hat)
    C1_hat = F2 + D11_hat @ np.linalg.solve(D21_hat, C2_hat)
    A_hat = N.A + B @ F + B1_hat @ np.linalg.solve(D21_hat, C2_hat)
    return ct.ss(A_hat, B1_hat, C1_hat, D11_hat), X, Y, radius


class _DgkfLevels:
    """The level tests of the two Riccati equations that :func:`hinf_dgkf` gives the γ engine.

    (2.5.5.2-1) and (2.5.5.2-2) are solved for ``plant`` (the balanced plant, or
    the plant in its own units after :meth:`in_plant_units`) and the controller
    mapped back to P's units; X and Y of the last level tried start Newton's
    iteration where the direct solvers give no verified answer.
    """

    def __init__(self, P: GeneralizedPlant, balance: bool) -> None:
        self.P, self.balance = P, balance
        self.plant, self.scaling = P.solving_form(balance)
        self.neighbour: tuple[NDArray, NDArray] | None = None

    def in_plant_units(self) -> None:
        """Another formulation of the same problem, for a retry: the plant's own units."""
        self.plant, self.scaling = self.P.solving_form(False)
        self.neighbour = None

    def attempt(self, level: float, exact: bool = False, screen: bool = False) -> HinfDesign:
        """The level's test: screened (``screen``), full, or the exact design (``exact``)."""
        P, scaling = self.P, self.scaling
        plant, unit = scaling.level_problem(self.plant, level)
        at_level = _normalize(plant, check=False)
        controller, X, Y, radius = _central_controller(at_level, unit, P.nu, P.ny,
                                                       self.neighbour, screen)
        self.neighbour = (X.X, Y.X)
        definite = all(S.definiteness == "positive definite" for S in (X, Y))
        if not exact and definite:
            # A search trial: X, Y > 0 and ρ(XY) < γ², the theorem's conditions
            # (screened, or verified when the screening was unusable); only the
            # returned design's loop is built and its norm computed (confirm_gamma).
            return HinfDesign(gamma=level, controller=controller, X=X, Y=Y,
                              spectral_radius=radius, closed_loop=None,
                              closed_loop_norm=float("nan"), trials=())
        if np.any(at_level.D22):
            controller = ct.feedback(controller, ct.ss([], [], [], at_level.D22))
        controller = named_controller(scaling.controller(ct.ss(
            controller.A, controller.B @ at_level.y_scale, at_level.u_scale @ controller.C,
            at_level.u_scale @ controller.D @ at_level.y_scale)), "y")
        closed = P.closed_loop(controller)
        # With X, Y verified and ρ(XY) < γ² the theorem makes the loop stable and
        # ‖T_zw‖∞ < γ: a failure of either here is round-off, not a proof.
        if not is_stable(closed):
            raise UndecidedGammaError(f"γ = {level:.6g}: the closed loop is not stable")
        if not exact:
            # X or Y only ≥ 0: the theorem says nothing; test the norm directly.
            if not hinf_norm_below(closed, level):
                raise UndecidedGammaError(f"γ = {level:.6g}: ‖T_zw‖∞ is not below γ")
            return HinfDesign(gamma=level, controller=controller, X=X, Y=Y,
                              spectral_radius=radius, closed_loop=closed,
                              closed_loop_norm=float("nan"), trials=())
        norm = hinf_norm(closed).norm
        if not norm < level:
            raise UndecidedGammaError(f"γ = {level:.6g}: ‖T_zw‖∞ = {norm:.6g} is not below γ")
        return HinfDesign(gamma=level, controller=controller, X=X, Y=Y, spectral_radius=radius,
                          closed_loop=closed, closed_loop_norm=norm, trials=())

    def level_tests(self) -> LevelTests[HinfDesign]:
        """What :func:`cltr.gamma_search.synthesize` needs: screen, prove, design at a level."""
        bound = _feedthrough_bound(_normalize(self.plant, reported=self.P).D11, self.P.nu,
                                   self.P.ny)
        return LevelTests(screen=lambda level: self.attempt(level, screen=True),
                          prove=self.attempt, design=lambda level: self.attempt(level, exact=True),
                          lower=self.scaling.gamma(bound), start=lambda: self.scaling.search_start,
                          reformulate=self.in_plant_units if self.balance else None)


def hinf_dgkf(P: GeneralizedPlant, gamma: float | None = None, *, tol: float = 1e-4,
              balance: bool = True, display: bool = False) -> HinfDesign:
    """Two-Riccati H∞ output feedback: the central controller, or the optimal γ by a search.

    The search (:func:`cltr.gamma_search.search_gamma`) screens each level by
    one ordered Schur form per Riccati equation (:func:`cltr.riccati.screen_care`;
    the verified solvers where a screening is unusable) and the theorem's
    conditions — X, Y > 0 and ρ(XY) < γ²; where X or Y is only ≥ 0 the loop is
    built and ‖T_zw‖∞ < γ tested directly. A rejected screening is undecided, not
    a proof; the verified test runs once at the final bracket's lower end, and the
    returned controller's loop is built and its ‖T_zw‖∞ computed exactly.

    Parameters
    ----------
    P
        Generalized plant with a measured output; D₁₂ of full column rank and
        D₂₁ of full row rank (not necessarily normalized).
    gamma
        The level γ; ``None`` searches the smallest feasible γ to relative
        tolerance ``tol`` and records every trial.
    tol
        Relative tolerance of the γ search.
    balance
        Solve for the balanced plant
        (:meth:`~cltr.generalized.GeneralizedPlant.balanced`) and map the
        controller back (default), so that the result does not depend on units
        or realization; ``False`` solves in the plant's own coordinates.
    display
        Print each γ tested, as it is tested (MATLAB ``hinfsyn`` style).

    Raises
    ------
    PlantAssumptionError
        If D₁₂ or D₂₁ is rank deficient.
    StabilizabilityError
        If (A, B₂) is not stabilizable or (A, C₂) not detectable.
    InfeasibleGammaError
        If an explicitly given γ provably fails an existence condition (the
        message says which, with its certificate).
    UndecidedGammaError
        If an explicitly given γ could neither be verified nor refuted (with
        ``balance``, in balanced units nor in the plant's own).

    Examples
    --------
    >>> P = GeneralizedPlant(A=[[-1.0]], B1=[[1.0, 0.0]], B2=[[1.0]], C1=[[1.0], [0.0]],
    ...                      D12=[[0.0], [1.0]], C2=[[1.0]], D21=[[0.0, 1.0]])
    >>> design = hinf_dgkf(P, tol=1e-6)
    >>> bool(design.closed_loop_norm < design.gamma), round(design.gamma, 4)
    (True, 0.7321)
    """
    P = require_generalized(P, "hinf_dgkf")
    P.require_domain("continuous", "hinf_dgkf")
    P.require_measurement()
    P.require_hinf_assumptions("hinf_dgkf", measured=True)
    findings = P.axis_zero_findings(measured=True)
    if findings:
        raise PlantAssumptionError(
            f"hinf_dgkf: {'; '.join(findings)}, so the two H∞ Riccati equations have no "
            "stabilizing solution at any γ. The usual cause is an integrator or a zero on the "
            "axis in the plant or a weight: move it to s = −ε, or use hinf_state_feedback or "
            "hinf_cltr, whose ε term handles a zero of P12 and whose origin shift moves "
            "eigenvalues of A − B1 D21⁻¹ C2 at s = 0")
    # Solved in balanced units (states, u, y, and one factor each for z and w), the
    # controller mapped back, so that the result does not depend on units or realization.
    levels = _DgkfLevels(P, balance)
    search = synthesize(levels.level_tests(), gamma, tol, display)
    if gamma is not None:
        return replace(search.result, trials=search.trials, gamma_lower=search.gamma_lower)
    search = reconciled(search, search.result.closed_loop_norm)
    design = search.result
    notes = level_cautions(P, design.gamma, design.closed_loop_norm, design.controller,
                           design.closed_loop)
    return replace(design, trials=search.trials, gamma_lower=search.gamma_lower,
                   warnings=design.warnings + notes)


def _feedthrough_bound(D11: NDArray, nu: int, ny: int) -> float:
    """max(σ̄[D₁₁₁₁ D₁₁₁₂], σ̄[D₁₁₁₁; D₁₁₂₁]): no controller can push ‖T_zw‖∞ below it.

    D₁₁ is that of the normalized plant, whose last nu rows meet u and last ny
    columns meet y.
    """
    nz, nw = D11.shape
    parts = [D11[:nz - nu, :], D11[:, :nw - ny]]
    return max((float(np.linalg.norm(p, 2)) for p in parts if p.size), default=0.0)

