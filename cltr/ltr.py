"""Continuous LQG/LTR (thesis section 2.4): LQR loop shaping, Kalman–Bucy filter, recovery.

The design has two steps. Loop shaping: an LQR gain K_c with Q = HᵀH and
R = ρI shapes the target loop L(s) = K_c(sI − A)⁻¹B through the Kalman
equality (2.4-6). Recovery: a Kalman–Bucy filter with R_w = q²BBᵀ, R_v = I
gives the compensator K(s) = K_c(sI − A + BK_c + K_fC)⁻¹K_f, and
K(s)G(s) → L(s) as q → ∞ for minimum-phase square plants (Doyle–Stein [12]).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal, TypeVar

import control as ct
import numpy as np
from numpy.typing import ArrayLike, NDArray

from cltr.diagnostics import NonMinimumPhaseWarning, caution
from cltr.errors import DimensionError, ParameterError
from cltr.lti import frequency_response, loop_sensitivities, named_controller
from cltr.norms import cancelled_linf_norm, hinf_norm
from cltr.observers import full_order_observer, state_feedback_loop, strictly_proper_plant
from cltr.report import DesignReport
from cltr.riccati import RiccatiSolution, solve_care, solve_dare
from cltr.validation import (
    SystemLike,
    as_matrix,
    as_positive,
    as_psd_matrix,
    as_statespace,
    domain_of,
    require_detectable,
    require_stabilizable,
    unstable_region,
)

Design = TypeVar("Design")

__all__ = [
    "KalmanBucyFilter",
    "KalmanEquality",
    "LQGLTRDesign",
    "LQRDesign",
    "check_side",
    "crossover_estimate",
    "kalman_bucy_filter",
    "kalman_equality",
    "loop_design",
    "lqg_compensator",
    "lqg_ltr",
    "lqr_design",
    "lqr_loop_shaping",
    "non_minimum_phase_cautions",
    "recovery_factor",
    "require_square_loop",
    "transposed",
    "unstable_zeros",
]


@dataclass(frozen=True)
class LQRDesign:
    """An LQR loop-shaping design: continuous (eqs. 2.4-4, 2.4-5) or discrete (section 3.4.1).

    Attributes
    ----------
    Kc
        The state-feedback gain, K_c = R⁻¹BᵀP_c (continuous) or
        K_c = (R + BᵀP_cB)⁻¹BᵀP_cA (discrete); u = −K_c x.
    riccati
        The verified solution P_c of (2.4-4) or of the discrete LQR equation.
    H
        The state weight, Q = HᵀH.
    rho
        The control weight ρ, R = ρI.
    target_loop
        L(s) = K_c(sI − A)⁻¹B (or L(z)).
    design_loop
        W(s) = H(sI − A)⁻¹B (or W(z)), which L(s) follows as σ_i(L) ≈ σ_i(W)/√ρ
        (2.4-7).
    """

    Kc: NDArray[np.float64]
    riccati: RiccatiSolution
    H: NDArray[np.float64]
    rho: float
    target_loop: ct.StateSpace
    design_loop: ct.StateSpace


def lqr_loop_shaping(G: SystemLike, H: ArrayLike, rho: float) -> LQRDesign:
    """Solve the LQR problem of section 2.4.1 with Q = HᵀH and R = ρI.

    Parameters
    ----------
    G
        Continuous plant (A, B, C); only A and B enter the gain.
    H
        Weight on the states, a matrix with n columns.
    rho
        Control weight ρ > 0.

    Raises
    ------
    StabilizabilityError
        If (A, B) is not stabilizable or (A, H) not detectable.

    Examples
    --------
    >>> design = lqr_loop_shaping(([[0.0]], [[1.0]], [[1.0]], [[0.0]]), [[1.0]], 0.25)
    >>> design.Kc
    array([[2.]])
    """
    return lqr_design(strictly_proper_plant(G), H, rho)


def lqr_design(plant: ct.StateSpace, H: ArrayLike, rho: float) -> LQRDesign:
    """LQR with Q = HᵀH, R = ρI in the plant's own time domain (2.4-4 or section 3.4.1)."""
    domain = domain_of(plant)
    n, m = plant.nstates, plant.ninputs
    H = as_matrix("H", H, (None, n))
    rho = as_positive("rho", rho)
    require_stabilizable(plant.A, plant.B, domain=domain)
    require_detectable(plant.A, H, domain=domain, names=("A", "H"))
    solve = solve_care if domain == "continuous" else solve_dare
    riccati = solve(plant.A, plant.B, H.T @ H, rho * np.eye(m))
    Kc = riccati.gain
    design_loop = ct.ss(plant.A, plant.B, H, np.zeros((H.shape[0], m)), plant.dt)
    return LQRDesign(Kc=Kc, riccati=riccati, H=H, rho=rho,
                     target_loop=state_feedback_loop(plant, Kc), design_loop=design_loop)


@dataclass(frozen=True)
class KalmanEquality:
    """Both sides of the Kalman equality (2.4-6) on a frequency grid.

    [I + L(jω)]ᴴ R [I + L(jω)] = R + Wᴴ(jω)W(jω),   R = ρI.
    """

    omega: NDArray[np.float64]
    lhs: NDArray[np.complex128]
    rhs: NDArray[np.complex128]

    @property
    def relative_error(self) -> float:
        """Max over ω of ‖lhs − rhs‖₂ / ‖rhs‖₂."""
        difference = np.linalg.norm(self.lhs - self.rhs, 2, axis=(1, 2))
        return float(np.max(difference / np.linalg.norm(self.rhs, 2, axis=(1, 2))))


def kalman_equality(G: SystemLike, H: ArrayLike, rho: float, Kc: ArrayLike, omega: ArrayLike,
                    Pc: ArrayLike | None = None) -> KalmanEquality:
    """Evaluate both sides of the Kalman equality for a given gain K_c.

    Continuous (2.4-6): [I + L]ᴴρ[I + L] = ρI + WᴴW at s = jω. Discrete
    (3.4.1-1), for a discrete G, which needs the Riccati solution ``Pc``:
    [I + L]ᴴ(ρI + BᵀP_cB)[I + L] = ρI + WᴴW at z = e^{jωT}. It holds for the
    LQR gain and fails for any other, so it checks a gain independently of the
    Riccati solver.

    Examples
    --------
    >>> plant = ([[0.0]], [[1.0]], [[1.0]], [[0.0]])
    >>> check = kalman_equality(plant, [[1.0]], 0.25, [[2.0]], [0.1, 1.0, 10.0])
    >>> check.relative_error < 1e-14
    True
    """
    plant = as_statespace(G)
    plant = strictly_proper_plant(plant, domain=domain_of(plant))
    n, m = plant.nstates, plant.ninputs
    H = as_matrix("H", H, (None, n))
    rho = as_positive("rho", rho)
    weight = rho * np.eye(m)
    if domain_of(plant) == "discrete":
        if Pc is None:
            raise DimensionError("the discrete Kalman equality (3.4.1-1) needs P_c (Pc=...)")
        weight = weight + plant.B.T @ as_matrix("Pc", Pc, (n, n)) @ plant.B
    omega = np.asarray(omega, dtype=float)
    L = frequency_response(state_feedback_loop(plant, Kc), omega)
    W = frequency_response(ct.ss(plant.A, plant.B, H, np.zeros((H.shape[0], m)), plant.dt),
                           omega)
    return_difference = np.eye(m) + L
    lhs = np.conj(np.swapaxes(return_difference, 1, 2)) @ weight @ return_difference
    rhs = rho * np.eye(m) + np.conj(np.swapaxes(W, 1, 2)) @ W
    return KalmanEquality(omega=omega, lhs=lhs, rhs=rhs)


def crossover_estimate(G: SystemLike, H: ArrayLike, rho: float) -> float:
    """The maximum asymptotic crossover frequency ω_c,max = σ̄(HB)/√ρ (eq. 2.4-8).

    Examples
    --------
    >>> crossover_estimate(([[0.0]], [[2.0]], [[1.0]], [[0.0]]), [[3.0]], 4.0)
    3.0
    """
    plant = strictly_proper_plant(G)
    H = as_matrix("H", H, (None, plant.nstates))
    return float(np.linalg.norm(H @ plant.B, 2) / np.sqrt(as_positive("rho", rho)))


@dataclass(frozen=True)
class KalmanBucyFilter:
    """A Kalman–Bucy filter: gain K_f = P_f CᵀR_v⁻¹ and the verified solution P_f.

    P_f solves AP_f + P_fAᵀ + R_w − P_fCᵀR_v⁻¹CP_f = 0 (section 2.4.2.2; the OCR
    copy prints R_w⁻¹ where R_v⁻¹ is meant).
    """

    Kf: NDArray[np.float64]
    riccati: RiccatiSolution
    Rw: NDArray[np.float64]
    Rv: NDArray[np.float64]


def kalman_bucy_filter(G: SystemLike, q: float, process_noise: ArrayLike | None = None
                       ) -> KalmanBucyFilter:
    """The LTR Kalman–Bucy filter with R_w = Ξ + q²BBᵀ and R_v = I (section 2.4.2.2).

    ``process_noise`` is Ξ, the nominal process-noise intensity the recovery term
    q²BBᵀ is added to (Ξ = 0, the thesis's R_w = q²BBᵀ, when omitted; the
    1988 Robust-Control Toolbox's ``ltru`` writes the same filter as
    Xi + r·BBᵀ with r = q²).

    Raises
    ------
    StabilizabilityError
        If (A, C) is not detectable or (A, B) not stabilizable.
    DimensionError
        If Ξ is not n × n.
    ParameterError
        If Ξ is not symmetric positive semidefinite.

    Examples
    --------
    >>> kbf = kalman_bucy_filter(([[0.0]], [[1.0]], [[1.0]], [[0.0]]), 3.0)
    >>> kbf.Kf
    array([[3.]])
    """
    plant = strictly_proper_plant(G)
    q = as_positive("q", q)
    require_detectable(plant.A, plant.C)
    require_stabilizable(plant.A, plant.B)
    Rw = q**2 * plant.B @ plant.B.T
    if process_noise is not None:
        Rw = Rw + as_psd_matrix("process_noise", process_noise, plant.nstates)
    Rv = np.eye(plant.noutputs)
    riccati = solve_care(plant.A.T, plant.C.T, Rw, Rv)
    return KalmanBucyFilter(Kf=riccati.gain.T, riccati=riccati, Rw=Rw, Rv=Rv)


def lqg_compensator(G: SystemLike, Kc: ArrayLike, Kf: ArrayLike) -> ct.StateSpace:
    """K(s) = K_c(sI − A + BK_c + K_fC)⁻¹K_f, used as u = K(s)e with e = r − y.

    Examples
    --------
    >>> K = lqg_compensator(([[0.0]], [[1.0]], [[1.0]], [[0.0]]), [[2.0]], [[3.0]])
    >>> K.poles().real
    array([-5.])
    """
    return full_order_observer(G, Kc, Kf).compensator()


Side = Literal["input", "output"]


@dataclass(frozen=True, repr=False)
class LQGLTRDesign(DesignReport):
    """An LQG/LTR design (section 2.4), recovered at the plant input or output.

    Attributes
    ----------
    Kc
        State-feedback gain K_c.
    Kf
        Filter gain K_f.
    controller
        K(s) = K_c(sI − A + BK_c + K_fC)⁻¹K_f, used as u = K(s)e (inputs
        ``e[i]``, outputs ``u[i]``).
    target_loop
        Input side: L(s) = K_c(sI − A)⁻¹B. Output side: L(s) = C(sI − A)⁻¹K_f.
    recovered_loop
        Input side: K(s)G(s), the loop broken at the plant input. Output side:
        G(s)K(s), broken at the output. It approaches L(s) as q → ∞ on a
        minimum-phase plant.
    recovery_error
        sup_ω σ̄(L(jω) − recovered(jω)), exact (:func:`cltr.norms.difference_norm`);
        ``inf`` where an integrator of the plant does not cancel in the difference
        (then see ``relative_recovery_error``).
    relative_recovery_error
        ‖E‖∞, exact, for the factor E of the return differences,
        I + KG = (I − E)(I + L) (input side; (I + L)(I − E) = I + GK on the
        output side), i.e. E = (L − KG)(I + L)⁻¹: finite for integrating plants,
        0 for perfect recovery, and → 0 as q → ∞ on a minimum-phase plant.
    recovery
        ``"partial"``: recovery is asymptotic in q (section 2.4.2.2).
    closed_loop
        T(s) = GK(I + GK)⁻¹, from r to y.
    closed_loop_norm
        ‖T‖∞, exact: the peak of the complementary sensitivity.
    side
        ``"input"`` (the thesis's) or ``"output"`` (the dual).
    plant
        The realization of G the design used: H, K_c and K_f refer to its states
        (for a transfer function, the one python-control's ``tf2ss`` chose).
    lqr
        Input side: the LQR design behind K_c. Output side: the loop-shaping
        filter, as the LQR of the dual plant (Aᵀ, Cᵀ, Bᵀ) (its ``Kc`` is K_fᵀ).
    kbf
        Input side: the Kalman–Bucy filter behind K_f. Output side: the recovery
        regulator, as the filter of the dual plant (its ``Kf`` is K_cᵀ).
    q
        The recovery parameter.
    warnings
        The :mod:`cltr.diagnostics` warnings the design issued, as text.
    """

    Kc: NDArray[np.float64]
    Kf: NDArray[np.float64]
    controller: ct.StateSpace
    target_loop: ct.StateSpace
    recovered_loop: ct.StateSpace
    recovery_error: float
    relative_recovery_error: float
    recovery: Literal["partial"]
    closed_loop: ct.StateSpace
    closed_loop_norm: float
    side: Side
    plant: ct.StateSpace
    lqr: LQRDesign
    kbf: KalmanBucyFilter
    q: float
    warnings: tuple[str, ...] = ()

    @property
    def state_feedback(self) -> LQRDesign:
        """The design behind K_c, ``lqr``, under the name every two-step design uses for it."""
        return self.lqr

    @property
    def observer_gain_design(self) -> KalmanBucyFilter:
        """The design behind K_f, ``kbf``, under the name every two-step design uses for it."""
        return self.kbf


def check_side(side: object) -> Side:
    """Return ``side`` if it is ``"input"`` or ``"output"``, else raise ParameterError."""
    if side not in ("input", "output"):
        raise ParameterError(f"side must be 'input' or 'output' (where the loop is broken and "
                             f"recovered), got {side!r}")
    return side  # type: ignore[return-value]


def transposed(G: ct.StateSpace) -> ct.StateSpace:
    """The dual system Gᵀ, realized as (Aᵀ, Cᵀ, Bᵀ, Dᵀ) with the same sampling period."""
    return ct.ss(G.A.T, G.C.T, G.B.T, G.D.T, G.dt)


def unstable_zeros(plant: ct.StateSpace) -> NDArray[np.complex128]:
    """The finite transmission zeros of ``plant`` in the unstable region of its domain."""
    zeros = plant.zeros() if plant.nstates else np.array([], dtype=complex)
    zeros = zeros[np.isfinite(zeros)]
    return zeros[unstable_region(zeros, domain_of(plant))] if zeros.size else zeros


def non_minimum_phase_cautions(unstable: NDArray[np.complex128], method: str
                               ) -> tuple[str, ...]:
    """A :class:`~cltr.diagnostics.NonMinimumPhaseWarning` naming the plant's unstable zeros."""
    if not unstable.size:
        return ()
    return (caution(NonMinimumPhaseWarning,
                    f"{method}: the plant has zeros at {', '.join(f'{z:.4g}' for z in unstable)} "
                    "in the unstable region; the compensator cannot cancel them, so the loop is "
                    "not recovered there however large q is"),)


def require_square_loop(plant: ct.StateSpace, method: str) -> None:
    """Raise :class:`~cltr.errors.DimensionError` naming the squaring-down step, unless square.

    The LQG/LTR routes here are built for square plants, the thesis's setting: the
    perfect-recovery gain B(CB)⁻¹ and the minimum-phase test that decides whether
    recovery can hold use the square plant's transmission zeros. A non-square plant
    is first squared down: output combinations W·G to control (W of m × p, e.g. the
    leading left singular vectors of G(0) or of C, transposed), or input
    combinations G·V.
    """
    p, m = plant.noutputs, plant.ninputs
    if p == m:
        return
    if p > m:
        step = (f"square it down to W·G with a {m}×{p} W choosing the {m} output combinations "
                "to control (e.g. the first left singular vectors of G(0) or of C, transposed)")
    else:
        step = (f"square it down to G·V with a {m}×{p} V choosing {p} input combinations "
                "(e.g. the first right singular vectors of G(0))")
    raise DimensionError(
        f"{method} needs a square plant (as many outputs as inputs); G has {p} outputs and "
        f"{m} inputs: {step}, then design on the square plant; mixed_sensitivity designs "
        "non-square plants directly")


def lqg_ltr(G: SystemLike, H: ArrayLike, rho: float, *, q: float,
            side: Side = "input", process_noise: ArrayLike | None = None) -> LQGLTRDesign:
    """Design an LQG/LTR compensator: loop shaping, then recovery, at the plant input or output.

    Input side (the thesis's, section 2.4): an LQR gain shapes L(s) = K_c(sI − A)⁻¹B
    and a Kalman–Bucy filter with R_w = q²BBᵀ (+ Ξ if given) recovers it at the plant input,
    K(s)G(s) → L(s). Output side (the dual): a Kalman–Bucy filter with process
    noise through Hᵀ and R_v = ρI shapes L(s) = C(sI − A)⁻¹K_f, and an LQR with
    Q = q²CᵀC, R = I recovers it at the plant output, G(s)K(s) → L(s). The output
    side is designed as the input side of the dual plant (Aᵀ, Cᵀ, Bᵀ), transposed.

    Parameters
    ----------
    G
        Square, strictly proper continuous plant (as many outputs as inputs).
    H, rho
        Loop-shaping weights: Q = HᵀH, R = ρI (input side, section 2.4.1), or the
        filter's R_w = HᵀH, R_v = ρI (output side).
    q
        Recovery parameter: R_w = q²BBᵀ, R_v = I (input side, section 2.4.2.2), or
        Q = q²CᵀC, R = I (output side).
    side
        ``"input"`` or ``"output"``: where the loop is shaped and recovered.
    process_noise
        Ξ, added to the recovery filter's R_w = q²BBᵀ (input side only; see
        :func:`cltr.ltr.kalman_bucy_filter`).

    Warns
    -----
    NonMinimumPhaseWarning
        If the plant has zeros in the right half-plane.

    Examples
    --------
    >>> plant = ([[0.0, 1.0], [-1.0, -1.0]], [[0.0], [1.0]], [[1.0, 1.0]], [[0.0]])
    >>> design = lqg_ltr(plant, [[1.0, 1.0]], 1.0, q=1e4)
    >>> bool(design.recovery_error < 1e-3)
    True
    """
    plant = strictly_proper_plant(G)
    require_square_loop(plant, "lqg_ltr")
    side = check_side(side)
    notes = non_minimum_phase_cautions(unstable_zeros(plant), "lqg_ltr")
    if process_noise is not None and side == "output":
        raise ParameterError("process_noise (Ξ) belongs to the input-side recovery filter; the "
                        "output side recovers with an LQR (Q = q²CᵀC)")
    shaped = plant if side == "input" else transposed(plant)
    lqr = lqr_loop_shaping(shaped, H, rho)
    kbf = kalman_bucy_filter(shaped, q, process_noise)
    K = lqg_compensator(shaped, lqr.Kc, kbf.Kf)
    Kc, Kf, target = lqr.Kc, kbf.Kf, lqr.target_loop
    factor = recovery_factor(shaped, lqr.Kc, K)
    if side == "output":
        K, Kc, Kf, target = transposed(K), kbf.Kf.T, lqr.Kc.T, transposed(target)
        factor = transposed(factor)
    return loop_design(LQGLTRDesign, plant, named_controller(K, "e"), target, side, factor,
                       Kc=Kc, Kf=Kf, recovery="partial", lqr=lqr, kbf=kbf, q=float(q),
                       warnings=notes)


def recovery_factor(plant: ct.StateSpace, Kc: NDArray, K: ct.StateSpace) -> ct.StateSpace:
    """E = (L − KG)(I + L)⁻¹ for L = K_c(sI − A)⁻¹B, as (K_c − K(s)C)(sI − A + BK_c)⁻¹B.

    L − KG = (K_c − K(s)C)(sI − A)⁻¹B, and (sI − A)⁻¹B(I + L)⁻¹ = (sI − A + BK_c)⁻¹B
    (push-through), so E has the poles of A − BK_c and of K only. The product of
    L − KG with (I + L)⁻¹ instead carries A's integrators, whose cancellation
    round-off splits into slow spurious poles: on Maciejowski's AIRC with integral
    action (issue 28) they made a peak of 1.873 at ω = 0 where E, evaluated in
    50 digits, peaks at 0.635 (16 rad/s). Also for z, with (zI − A).
    """
    A, B, C = plant.A, plant.B, plant.C
    n, nk = A.shape[0], K.nstates
    return ct.ss(np.block([[A - B @ Kc, np.zeros((n, nk))], [K.B @ C, K.A]]),
                 np.vstack([B, np.zeros((nk, B.shape[1]))]),
                 np.hstack([Kc - K.D @ C, -K.C]), np.zeros((Kc.shape[0], B.shape[1])), plant.dt)


def loop_design(cls: type[Design], plant: ct.StateSpace, K: ct.StateSpace,
                target: ct.StateSpace, side: Side, factor: ct.StateSpace | None = None,
                **fields: object) -> Design:
    """A loop-shaping design of class ``cls``: its recovered loop, error and closed loop.

    One place for what continuous and discrete LQG/LTR share: the loop broken at
    the ``side`` (KG or GK), ‖L − recovered‖∞ and ‖E‖∞ with
    E = (L − KG)(I + L)⁻¹ (or (I + L)⁻¹(L − GK)) exact, T = GK(I + GK)⁻¹ and ‖T‖∞.
    ``factor`` is E's realization where the caller has one free of L's poles
    (:func:`recovery_factor`); otherwise E is formed as that product.
    """
    recovered = K * plant if side == "input" else plant * K
    difference = target - recovered
    if factor is None:
        identity = ct.ss(np.zeros((0, 0)), np.zeros((0, target.ninputs)),
                         np.zeros((target.ninputs, 0)), np.eye(target.ninputs), plant.dt)
        target_sensitivity = ct.feedback(identity, target)
        factor = (difference * target_sensitivity if side == "input"
                  else target_sensitivity * difference)
    closed = loop_sensitivities(plant, K).T
    return cls(controller=K, target_loop=target, recovered_loop=recovered,
               recovery_error=cancelled_linf_norm(difference),
               relative_recovery_error=cancelled_linf_norm(factor), closed_loop=closed,
               closed_loop_norm=hinf_norm(closed).norm, side=side, plant=plant, **fields)

