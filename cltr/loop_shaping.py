"""Normalized-coprime-factor H∞ loop shaping (Glover–McFarlane) and the stability margin b.

The successor of LQG/LTR loop shaping: the loop is shaped by weights, the
shaped plant G_s = W₂GW₁ is robustly stabilized against perturbations of its
normalized coprime factors, and the controller is K = W₁K_sW₂. With
G_s = [A B; C D], R = I + DDᵀ and S = I + DᵀD, the two Riccati equations of the
normalized coprime factorizations

    (A − BS⁻¹DᵀC)ᵀX + X(A − BS⁻¹DᵀC) − XBS⁻¹BᵀX + CᵀR⁻¹C = 0      (control)
    (A − BS⁻¹DᵀC)Z + Z(A − BS⁻¹DᵀC)ᵀ − ZCᵀR⁻¹CZ + BS⁻¹Bᵀ = 0      (filter)

give the optimal level without a γ iteration,

    γ_min = (1 + ρ(XZ))^½,   b_max = 1/γ_min,

and at any γ > γ_min the central controller (McFarlane and Glover 1990, with
F = −S⁻¹(DᵀC + BᵀX) and L = (1 − γ²)I + XZ)

    K_s = −[A + BF + γ²L⁻ᵀZCᵀ(C + DF),  γ²L⁻ᵀZCᵀ;  BᵀX,  −Dᵀ],

written here for negative feedback u = −K_s y, the convention of every cltr
controller (the printed form is for positive feedback). It keeps

    ‖[I; K_s](I + G_sK_s)⁻¹[I  G_s]‖∞ ≤ γ,

the reciprocal of the stability margin b(G_s, K_s) (:func:`ncf_margin`). A
discrete plant is designed in the w-plane (:func:`cltr.bilinear.z_to_w`), which
maps the unit circle onto the imaginary axis and so preserves γ_min, b and every
H∞ norm exactly; the controller is mapped back by :func:`cltr.bilinear.w_to_z`.

References
----------
D. McFarlane and K. Glover, *Robust Controller Design Using Normalized Coprime
Factor Plant Descriptions*, LNCIS 138, Springer, 1990. K. Zhou, J. C. Doyle and
K. Glover, *Robust and Optimal Control*, Prentice Hall, 1996, ch. 18.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple

import control as ct
import numpy as np
from numpy.typing import NDArray

from cltr.bilinear import w_to_z, z_to_w
from cltr.errors import (
    DimensionError,
    InfeasibleGammaError,
    ParameterError,
    UndecidedGammaError,
)
from cltr.lti import internal_stability, named_controller
from cltr.norms import hinf_norm
from cltr.report import DesignReport
from cltr.riccati import RiccatiSolution, certified_stable, psd_sqrt, solve_care
from cltr.validation import (
    SystemLike,
    as_real,
    as_statespace,
    domain_of,
    require_detectable,
    require_stabilizable,
    sample_period,
)

__all__ = ["NcfLoopShapingDesign", "NcfMargin", "central_controller", "four_block",
           "ncf_loop_shaping", "ncf_margin", "normalized_coprime_riccati", "optimal_level"]


class NcfMargin(NamedTuple):
    """The stability margin b(G, K) and the frequency (rad/s) where its norm peaks."""

    margin: float
    frequency: float


def four_block(G: SystemLike, K: SystemLike) -> tuple[ct.StateSpace, bool]:
    """[I; K](I + GK)⁻¹[I  G] of the negative-feedback loop, and whether the loop is stable.

    The transfer from output and input disturbances [d_o; d_i] to [y; u] of the
    loop y = G(u + d_i) + d_o, u = −Ky, up to the signs of its block rows and
    columns (which no norm sees). Built on the realization of
    :func:`cltr.lti.internal_stability`, whose poles decide stability.
    """
    loop = internal_stability(G, K)
    T, p, m = loop.closed_loop, loop.plant_outputs, loop.closed_loop.noutputs - loop.plant_outputs
    rows = np.concatenate([-np.ones(p), np.ones(m)])
    cols = np.concatenate([np.ones(p), -np.ones(m)])
    D = rows[:, None] * T.D * cols[None, :]
    D[:p, :p] += np.eye(p)
    return ct.ss(T.A, T.B * cols[None, :], rows[:, None] * T.C, D, T.dt), loop.stable


def ncf_margin(G: SystemLike, K: SystemLike) -> NcfMargin:
    """The normalized-coprime-factor stability margin b(G, K) of the loop u = −Ky, exact.

    b(G, K) = 1/‖[I; K](I + GK)⁻¹[I  G]‖∞ where the loop is internally stable, and
    0 where it is not. It is the radius of the ball of normalized-coprime-factor
    perturbations of G that K stabilizes (0 ≤ b ≤ 1; the sign convention is that
    of every cltr controller, negative feedback u = −Ky; for a controller written
    for positive feedback pass −K). The norm is the certified H∞ norm of
    :func:`cltr.norms.hinf_norm`, never a grid maximum. MATLAB's ``ncfmargin``.

    Returns
    -------
    NcfMargin
        ``(margin, frequency)``: b, and the frequency (rad/s) where the norm
        peaks (``nan`` for an unstable loop).

    Raises
    ------
    DimensionError
        If K does not map G's outputs to its inputs, or the loop is ill-posed.
    TimeDomainError
        If G and K are not of the same time domain.

    References
    ----------
    G. Vinnicombe, *Uncertainty and Feedback*, Imperial College Press, 2001, ch. 3.

    Examples
    --------
    >>> G = ([[1.0]], [[1.0]], [[1.0]], [[0.0]])          # unstable 1/(s − 1)
    >>> round(ncf_margin(G, 1 + np.sqrt(2)).margin, 6)     # the optimal static gain
    0.382683
    >>> ncf_margin(G, 0.5).margin                          # does not stabilize
    0.0
    """
    closed, stable = four_block(G, K)
    if not stable:
        return NcfMargin(0.0, float("nan"))
    norm = hinf_norm(closed)
    return NcfMargin(1.0 / norm.norm, norm.peak_frequency)


@dataclass(frozen=True, repr=False)
class NcfLoopShapingDesign(DesignReport):
    """Normalized-coprime-factor H∞ loop shaping: G_s = W₂GW₁, K_s at γ, K = W₁K_sW₂.

    Attributes
    ----------
    plant
        G.
    W1
        The input weight (identity by default).
    W2
        The output weight (identity by default).
    shaped_plant
        G_s = W₂GW₁.
    gamma_min
        (1 + ρ(XZ))^½, the smallest ‖[I; K_s](I + G_sK_s)⁻¹[I G_s]‖∞ any
        stabilizing K_s reaches; 1/``gamma_min`` is b_max.
    gamma_lower
        The lower end of ``gamma_min``'s bracket: ``gamma_min`` with X and Z
        moved by their forward-error estimates (see :func:`ncf_loop_shaping`).
        No controller reaches a level below it.
    gamma_upper
        The upper end of that bracket.
    gamma
        The level the central controller was built for, above ``gamma_upper``.
    X
        The verified control Riccati solution (of the w-plane plant for a discrete G).
    Z
        The verified filter Riccati solution, likewise.
    shaped_controller
        K_s, for negative feedback u = −K_s y around G_s.
    controller
        K = W₁K_sW₂, for negative feedback around G (inputs ``e[i]``, outputs
        ``u[i]``).
    closed_loop
        [I; K_s](I + G_sK_s)⁻¹[I G_s] (:func:`four_block`).
    closed_loop_norm
        Its exact H∞ norm, at most γ.
    margin
        b(G_s, K_s) = 1/``closed_loop_norm``: the shaped loop's guaranteed margin.
    warnings
        Notes the design made (none so far: the field every design shares).
    """

    plant: ct.StateSpace
    W1: ct.StateSpace
    W2: ct.StateSpace
    shaped_plant: ct.StateSpace
    gamma_min: float
    gamma_lower: float
    gamma_upper: float
    gamma: float
    X: RiccatiSolution
    Z: RiccatiSolution
    shaped_controller: ct.StateSpace
    controller: ct.StateSpace
    closed_loop: ct.StateSpace
    closed_loop_norm: float
    margin: float
    warnings: tuple[str, ...] = ()

    def summary(self) -> str:
        """The shared summary, with γ_min's bracket and the margins b and b_max."""
        lines = super().summary().splitlines()
        lines[2:2] = [
            f"  optimal level γ_min     {self.gamma_min:.6g}, bracket [{self.gamma_lower:.6g}, "
            f"{self.gamma_upper:.6g}] (from X and Z; b_max = 1/γ_min = {1 / self.gamma_min:.6g})",
            f"  stability margin        b(G_s, K_s) = {self.margin:.6g} (≥ 1/γ = "
            f"{1 / self.gamma:.6g})"]
        return "\n".join(lines)


def _weight(W: SystemLike | None, size: int, name: str, G: ct.StateSpace) -> ct.StateSpace:
    """A weight as a system of G's domain and sampling period (identity when None)."""
    dt = G.dt if domain_of(G) == "discrete" else 0
    if W is None:
        return ct.ss(np.zeros((0, 0)), np.zeros((0, size)), np.zeros((size, 0)), np.eye(size), dt)
    if isinstance(W, (int, float, np.ndarray)):
        W = as_statespace(W, name=name)
        W = ct.ss(W.A, W.B, W.C, W.D, dt)
    weight = as_statespace(W, name=name, domain=domain_of(G))
    if (weight.ninputs, weight.noutputs) != (size, size):
        raise DimensionError(f"{name} must be {size}×{size} to fit G ({G.noutputs} outputs, "
                             f"{G.ninputs} inputs); got {weight.noutputs}×{weight.ninputs}")
    return weight


def normalized_coprime_riccati(A: NDArray, B: NDArray, C: NDArray, D: NDArray
                               ) -> RiccatiSolution:
    """X of the control equation of the normalized right coprime factors of [A B; C D], verified.

    The LQR of ‖y‖² + ‖u‖² with y = Cx + Du: Q = CᵀC, R = I + DᵀD, cross term CᵀD
    (I − DS⁻¹Dᵀ = R⁻¹ gives the printed form). The filter equation's Z, of the left
    coprime factors, is this of the dual (Aᵀ, Cᵀ, Bᵀ, Dᵀ).
    """
    return solve_care(A, B, C.T @ C, np.eye(B.shape[1]) + D.T @ D, C.T @ D)


def _coprime_riccati(Gs: ct.StateSpace) -> tuple[RiccatiSolution, RiccatiSolution]:
    """X and Z of the normalized coprime factorizations of G_s (the module's equations)."""
    A, B, C, D = (np.asarray(part, dtype=float) for part in (Gs.A, Gs.B, Gs.C, Gs.D))
    require_stabilizable(A, B, names=("A of G_s", "B of G_s"))
    require_detectable(A, C, names=("A of G_s", "C of G_s"))
    return normalized_coprime_riccati(A, B, C, D), normalized_coprime_riccati(A.T, C.T, B.T, D.T)


def optimal_level(X: RiccatiSolution, Z: RiccatiSolution) -> tuple[float, float, float]:
    """γ_min = (1 + ρ(XZ))^½ and its bracket from the forward errors of X and Z.

    ρ(XZ) = ‖X^½Z^½‖₂² is computed from the roots of X and Z clipped to ≥ 0. The
    true X, Z (≥ 0, each within its forward error e of the computed one, so within
    2e of the clipped one) move it by at most (‖Z‖ + 2e_Z)·2e_X + ‖X‖·2e_Z: Weyl's
    inequality twice, on Z^½XZ^½ for δX and on X^½ZX^½ for δZ. The SVD adds its own
    rounding, n·u·‖X‖^½‖Z‖^½, to ρ^½.

    Returns
    -------
    tuple of float
        (γ_min, lower end, upper end).
    """
    root_x, root_z = psd_sqrt(X.X), psd_sqrt(Z.X)
    s = float(np.linalg.norm(root_x @ root_z, 2))
    size_x, size_z = float(np.linalg.norm(X.X, 2)), float(np.linalg.norm(Z.X, 2))
    error_x, error_z = 2.0 * X.forward_error, 2.0 * Z.forward_error
    spread = (size_z + error_z) * error_x + size_x * error_z
    svd = len(X.X) * np.finfo(float).eps * np.sqrt(size_x * size_z)
    low, high = max(s - svd, 0.0) ** 2 - spread, (s + svd) ** 2 + spread
    return (float(np.sqrt(1.0 + s * s)), float(np.sqrt(1.0 + max(low, 0.0))),
            float(np.sqrt(1.0 + high)))


def central_controller(Gs: ct.StateSpace, X: NDArray, Z: NDArray, gamma: float
                       ) -> ct.StateSpace:
    """The central loop-shaping controller K_s at γ > γ_min, for negative feedback.

    The module's formula; L = (1 − γ²)I + XZ is nonsingular for γ > γ_min.
    """
    A, B, C, D = (np.asarray(part, dtype=float) for part in (Gs.A, Gs.B, Gs.C, Gs.D))
    S = np.eye(B.shape[1]) + D.T @ D
    F = -np.linalg.solve(S, D.T @ C + B.T @ X)
    L = (1.0 - gamma**2) * np.eye(A.shape[0]) + X @ Z
    H = gamma**2 * np.linalg.solve(L.T, Z @ C.T)
    return ct.ss(A + B @ F + H @ (C + D @ F), H, -(B.T @ X), D.T)


def _level(gamma_min: float, lower: float, upper: float, factor: float | None,
           gamma: float | None) -> float:
    """The level to design at: ``factor``·γ_min or ``gamma``, above γ_min's bracket."""
    if gamma is None:
        factor = as_real("factor", 1.1 if factor is None else factor)
        if not factor > 1.0:
            raise ParameterError(f"factor must exceed 1 (γ = factor·γ_min), got {factor}")
        gamma = factor * gamma_min
    elif factor is not None:
        raise ParameterError("give factor or gamma, not both")
    gamma = as_real("gamma", gamma)
    if gamma <= lower:
        raise InfeasibleGammaError(
            f"γ = {gamma:.6g} is not above γ_min = {gamma_min:.6g} (its bracket from the "
            f"Riccati solutions: [{lower:.6g}, {upper:.6g}]): no controller reaches it")
    if gamma <= upper:
        raise UndecidedGammaError(
            f"γ = {gamma:.6g} lies within γ_min's bracket [{lower:.6g}, {upper:.6g}]",
            gamma_lower=lower, gamma_upper=upper)
    return gamma


def ncf_loop_shaping(G: SystemLike, W1: SystemLike | None = None, W2: SystemLike | None = None,
                     *, factor: float | None = None, gamma: float | None = None
                     ) -> NcfLoopShapingDesign:
    """Glover–McFarlane loop shaping: the central controller at ``factor``·γ_min (or ``gamma``).

    Continuous or discrete (a discrete G_s is designed in its w-plane with α = T/2,
    which preserves every level and margin). No γ iteration: γ_min comes from the
    two Riccati equations of the module docstring, each solved and verified by
    :func:`cltr.riccati.solve_care` (residual, stabilizing, X ≥ 0). The central
    controller is then built at γ and its loop checked: internally stable
    beyond its eigenvalues' error bounds, and ‖[I; K_s](I + G_sK_s)⁻¹[I G_s]‖∞,
    computed exactly, at most γ. MATLAB's ``ncfsyn``.

    Parameters
    ----------
    G
        The plant (p outputs, m inputs), continuous or discrete.
    W1, W2
        Input weight (m × m, applied first) and output weight (p × p), of G's
        domain; identity when omitted. A number or matrix is a static weight.
    factor
        γ = factor·γ_min, factor > 1 (default 1.1, as MATLAB's ``ncfsyn``).
    gamma
        The level itself, instead of ``factor``.

    Returns
    -------
    NcfLoopShapingDesign
        The shaped plant, γ_min with its bracket, X, Z, K_s, K = W₁K_sW₂ and the
        margin b(G_s, K_s) ≥ 1/γ.

    Raises
    ------
    StabilizabilityError
        If G_s is not stabilizable or not detectable.
    InfeasibleGammaError
        If ``gamma`` is below γ_min's bracket.
    UndecidedGammaError
        If ``gamma`` lies within that bracket, or the built loop fails its check
        (round-off: ask a larger ``factor``).
    RiccatiError
        If a Riccati equation has no verified solution.

    References
    ----------
    McFarlane and Glover (1990), section 6.3; Zhou, Doyle and Glover (1996),
    Theorem 18.1 and section 18.3.

    Examples
    --------
    >>> import control as ct
    >>> design = ncf_loop_shaping(ct.tf([1.0], [1.0, -1.0]))      # unstable 1/(s − 1)
    >>> round(design.gamma_min, 6), round(design.margin, 4)
    (2.613126, 0.3497)
    """
    plant = as_statespace(G, name="G")
    domain = domain_of(plant)
    weights = (_weight(W1, plant.ninputs, "W1", plant), _weight(W2, plant.noutputs, "W2", plant))
    shaped = ct.ss(weights[1] * plant * weights[0])
    if shaped.nstates == 0:
        raise DimensionError("the shaped plant W2·G·W1 has no states: for a static G_s = D "
                             "the optimal controller is the static gain Dᵀ (b_max = 1)")
    period = sample_period(plant) if domain == "discrete" else 0.0
    solved = z_to_w(shaped) if domain == "discrete" else shaped
    X, Z = _coprime_riccati(solved)
    gamma_min, lower, upper = optimal_level(X, Z)
    level = _level(gamma_min, lower, upper, factor, gamma)
    Ks = central_controller(solved, X.X, Z.X, level)
    if domain == "discrete":
        Ks = w_to_z(Ks, period / 2.0, period)
    closed, _ = four_block(shaped, Ks)
    if not certified_stable(closed.A, domain):
        raise UndecidedGammaError(f"γ = {level:.6g}: the central controller's loop is not "
                                  "certified stable (round-off; ask a larger factor)",
                                  gamma_lower=lower)
    norm = hinf_norm(closed).norm
    if not norm < level:
        raise UndecidedGammaError(f"γ = {level:.6g}: the central controller reaches {norm:.6g}, "
                                  "above γ (round-off; ask a larger factor)", gamma_lower=lower)
    controller = named_controller(ct.ss(weights[0] * Ks * weights[1]))
    return NcfLoopShapingDesign(
        plant=plant, W1=weights[0], W2=weights[1], shaped_plant=shaped, gamma_min=gamma_min,
        gamma_lower=lower, gamma_upper=upper, gamma=level, X=X, Z=Z, shaped_controller=Ks,
        controller=controller, closed_loop=closed, closed_loop_norm=norm, margin=1.0 / norm)

