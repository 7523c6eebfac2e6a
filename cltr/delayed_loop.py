"""Loop shaping of the one-step-delay loop of section 3.4.2 (the thesis's second recommendation).

With one sample of processing delay the control is u[k] = −K_c(Ax[k−1] + Bu[k−1]),
and the loop broken at the plant input is

    L_d(z) = K_c(zI + BK_c)⁻¹A(zI − A)⁻¹B.

**Identity.** With L(z) = K_c(zI − A)⁻¹B the delay-free loop of the same gain,

    I + L_d(z) = (I + z⁻¹K_cB)⁻¹ (I + L(z))          for every K_c.

*Proof:* A(zI − A)⁻¹ = z(zI − A)⁻¹ − I, so L_d = K_c(zI + BK_c)⁻¹(z(zI − A)⁻¹B − B);
push-through, K_c(zI + BK_c)⁻¹ = (zI + K_cB)⁻¹K_c, gives
L_d = (zI + K_cB)⁻¹(zL − K_cB), and I + L_d = (zI + K_cB)⁻¹ z (I + L). ∎

With the discrete Kalman equality (3.4.1-1) of the LQR gain,
(I + L)ᴴ(ρI + BᵀP_cB)(I + L) = ρI + WᴴW with W = H(zI − A)⁻¹B, the delayed loop
satisfies a return-difference identity of Kalman type with a frequency-dependent
weight:

    (I + L_d)ᴴ Γ(z) (I + L_d) = ρI + WᴴW,   Γ(z) = (I + z⁻¹K_cB)ᴴ(ρI + BᵀP_cB)(I + z⁻¹K_cB),

so σ̲(I + L_d(e^{jθ})) ≥ √(ρ / λ_max Γ(e^{jθ})) ≥ √(ρ/σ̄(ρI + BᵀP_cB)) / (1 + σ̄(K_cB)):
guaranteed margins that the delay erodes by the factor 1 + σ̄(K_cB), and where
∣L∣ ≫ 1, L_d ≈ (I + z⁻¹K_cB)⁻¹L — the delay-free shape seen through a known filter.
:func:`delayed_loop_shaping` uses this to place the delayed loop's crossover.
"""

from __future__ import annotations

from dataclasses import dataclass

import control as ct
import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.optimize import brentq

from cltr.discrete import discrete_lqr, discrete_plant, one_step_delay_loop
from cltr.errors import ConvergenceError, ParameterError
from cltr.lti import crossing_frequencies, frequency_response
from cltr.ltr import KalmanEquality, LQRDesign
from cltr.renames import renamed_attribute
from cltr.validation import SystemLike, as_matrix, as_positive, sample_period

__all__ = ["DelayedLoopShapingDesign", "delay_factor", "delayed_kalman_equality",
           "delayed_loop_shaping", "delayed_margin_bound", "delayed_weight"]


def delay_factor(Gz: SystemLike, Kc: ArrayLike) -> ct.StateSpace:
    """(I + z⁻¹K_cB)⁻¹, the factor between the delayed and the delay-free return differences.

    I + L_d(z) = (I + z⁻¹K_cB)⁻¹(I + L(z)). Realized as z(zI + K_cB)⁻¹ =
    I − K_cB(zI + K_cB)⁻¹.

    Examples
    --------
    >>> G = ct.ss([[0.5]], [[1.0]], [[1.0]], [[0.0]], 1.0)
    >>> float(delay_factor(G, [[0.25]]).dcgain())          # 1/(1 + 0.25)
    0.8
    """
    plant = discrete_plant(Gz)
    m = plant.ninputs
    KB = as_matrix("Kc", Kc, (m, plant.nstates)) @ plant.B
    return ct.ss(-KB, np.eye(m), -KB, np.eye(m), plant.dt)


def delayed_kalman_equality(Gz: SystemLike, design: LQRDesign, omega: ArrayLike
                            ) -> KalmanEquality:
    """Both sides of (I + L_d)ᴴΓ(I + L_d) = ρI + WᴴW at z = e^{jωT} (module docstring).

    ``design`` is the LQR design of Gz; its H, ρ and P_c enter W and Γ.

    Examples
    --------
    >>> G = ct.ss([[1.2]], [[1.0]], [[1.0]], [[0.0]], 0.1)
    >>> d = discrete_lqr(G, [[1.0]], 0.5)
    >>> delayed_kalman_equality(G, d, [0.5, 5.0, 30.0]).relative_error < 1e-12
    True
    """
    plant = discrete_plant(Gz)
    m = plant.ninputs
    H, rho = design.H, design.rho
    omega = np.asarray(omega, dtype=float)
    delayed = frequency_response(one_step_delay_loop(plant, design.Kc), omega)
    W = frequency_response(ct.ss(plant.A, plant.B, H, np.zeros((H.shape[0], m)), plant.dt),
                           omega)
    gamma = delayed_weight(plant, design, omega)
    difference = np.eye(m) + delayed
    lhs = np.conj(np.swapaxes(difference, 1, 2)) @ gamma @ difference
    rhs = rho * np.eye(m) + np.conj(np.swapaxes(W, 1, 2)) @ W
    return KalmanEquality(omega=omega, lhs=lhs, rhs=rhs)


def delayed_weight(plant: ct.StateSpace, design: LQRDesign, omega: NDArray
                   ) -> NDArray[np.complex128]:
    """Γ(e^{jωT}) = (I + z⁻¹K_cB)ᴴ(ρI + BᵀP_cB)(I + z⁻¹K_cB) on ``omega``."""
    factor = np.linalg.inv(frequency_response(delay_factor(plant, design.Kc), omega))
    return np.conj(np.swapaxes(factor, 1, 2)) @ _return_difference_weight(plant, design) @ factor


def _return_difference_weight(plant: ct.StateSpace, design: LQRDesign) -> NDArray[np.float64]:
    """ρI + BᵀP_cB, the weight of the discrete Kalman equality (3.4.1-1)."""
    return design.rho * np.eye(plant.ninputs) + plant.B.T @ design.riccati.X @ plant.B


def delayed_margin_bound(Gz: SystemLike, design: LQRDesign) -> float:
    """The guaranteed √(ρ/σ̄(ρI + BᵀP_cB)) / (1 + σ̄(K_cB)) ≤ σ̲(I + L_d) at every frequency.

    Examples
    --------
    >>> G = ct.ss([[1.2]], [[1.0]], [[1.0]], [[0.0]], 0.1)
    >>> round(delayed_margin_bound(G, discrete_lqr(G, [[1.0]], 0.5)), 4)
    0.2594
    """
    plant = discrete_plant(Gz)
    weight = _return_difference_weight(plant, design)
    return float(np.sqrt(design.rho / np.linalg.norm(weight, 2))
                 / (1.0 + np.linalg.norm(design.Kc @ plant.B, 2)))


@dataclass(frozen=True)
class DelayedLoopShapingDesign:
    """An LQR gain whose one-step-delay loop L_d crosses over where asked.

    Attributes
    ----------
    lqr
        The LQR design (Q = HᵀH, R = ρI) with the ρ found.
    rho
        The ρ that puts σ̄(L_d) through 1 at ``crossover``.
    delayed_loop
        L_d(z) = K_c(zI + BK_c)⁻¹A(zI − A)⁻¹B.
    crossover
        The frequency (rad/s) where σ̄(L_d) crosses 1, as achieved.
    margin_bound
        The guaranteed lower bound of σ̲(I + L_d) (:func:`delayed_margin_bound`).
    """

    lqr: LQRDesign
    rho: float
    delayed_loop: ct.StateSpace
    crossover: float
    margin_bound: float


def _last_crossing(loop: ct.StateSpace) -> float:
    """The highest frequency below Nyquist where σ̄(loop) crosses 1 (``nan`` if none)."""
    nyquist = np.pi / sample_period(loop)
    grid = np.geomspace(1e-7 * nyquist, nyquist * (1 - 1e-12), 4000)
    crossings = crossing_frequencies(loop, 1.0, which="max", omega=grid)
    return float(crossings.max()) if crossings.size else float("nan")


def delayed_loop_shaping(Gz: SystemLike, H: ArrayLike, crossover: float, *,
                         rho_bracket: tuple[float, float] = (1e-8, 1e8)
                         ) -> DelayedLoopShapingDesign:
    """Choose ρ so that the delayed loop's σ̄(L_d) crosses 1 at ``crossover`` (rad/s).

    The shape comes from H as in section 3.4.1 (σ_i(L) follow σ_i(W)/√ρ below
    crossover); the identity I + L_d = (I + z⁻¹K_cB)⁻¹(I + L) says the delay
    bends that shape by a known factor, so the one free parameter ρ is found by a
    bracketed root search on log ρ for the delayed loop's last crossing
    (:func:`cltr.lti.crossing_frequencies`, exact to machine precision).

    Raises
    ------
    ParameterError
        If ``crossover`` is not below the Nyquist frequency π/T.
    ConvergenceError
        If no ρ in ``rho_bracket`` brackets the crossover, or the crossing jumps past
        it as ρ varies (the delay caps the bandwidth).

    Examples
    --------
    >>> G = ct.c2d(ct.ss(ct.tf([1.0], [1.0, 1.0, 0.0])), 0.1)
    >>> shaped = delayed_loop_shaping(G, [[0.0, 1.0]], 2.0)
    >>> round(shaped.crossover, 6)
    2.0
    """
    plant = discrete_plant(Gz)
    T = sample_period(plant)
    crossover = as_positive("crossover", crossover)
    if crossover >= np.pi / T:
        raise ParameterError(f"crossover {crossover:g} rad/s is not below the Nyquist "
                             f"frequency π/T = {np.pi / T:g} rad/s")

    def miss(log_rho: float) -> float:
        lqr = discrete_lqr(plant, H, float(np.exp(log_rho)))
        reached = _last_crossing(one_step_delay_loop(plant, lqr.Kc))
        return np.log(reached / crossover) if np.isfinite(reached) else -np.inf

    low, high = np.log(rho_bracket[0]), np.log(rho_bracket[1])
    if not (miss(low) > 0 > miss(high)):
        raise ConvergenceError(
            f"no ρ in [{rho_bracket[0]:g}, {rho_bracket[1]:g}] puts the delayed loop's "
            f"crossover at {crossover:g} rad/s (the loops at the ends cross at "
            f"{crossover * np.exp(miss(low)):.4g} and {crossover * np.exp(miss(high)):.4g})")
    rho = float(np.exp(brentq(miss, low, high, xtol=1e-12, rtol=1e-12)))
    lqr = discrete_lqr(plant, H, rho)
    delayed = one_step_delay_loop(plant, lqr.Kc)
    reached = _last_crossing(delayed)
    if not abs(reached / crossover - 1.0) <= 1e-6:
        # The last crossing jumps as ρ varies: the delay caps the bandwidth below the target.
        raise ConvergenceError(
            f"the delayed loop cannot cross over at {crossover:g} rad/s: as ρ varies its last "
            f"crossing jumps past it (to {reached:.4g} rad/s at ρ = {rho:.3g}); one sample of "
            "delay limits the bandwidth this H can reach")
    return DelayedLoopShapingDesign(lqr=lqr, rho=rho, delayed_loop=delayed, crossover=reached,
                              margin_bound=delayed_margin_bound(plant, lqr))


def __getattr__(name: str) -> object:
    """An old name of this module, renamed for one naming scheme (:mod:`cltr.renames`)."""
    return renamed_attribute(__name__, name)
