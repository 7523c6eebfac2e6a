"""Data behind every figure of the book, one function per figure (arrays, never pictures).

Each function returns a :class:`FigureData`: the ``arrays`` are deterministic
to far better than the reference tolerance and are compared with
``data/reference/`` by the notebooks; the ``diagnostics`` are round-off-level
checks (identities that hold exactly in exact arithmetic), shown and bounded
but not stored, because their last digits depend on the machine.

The chapter-2 figures use :func:`cltr.plants.two_by_two_example`, an
illustrative plant (not from the thesis).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from cltr.lti import (
    bandwidth,
    crossing_frequencies,
    frequency_response,
    hinf_norm,
    internal_stability,
    loop_sensitivities,
    singular_values,
)
from cltr.ltr import crossover_estimate, kalman_equality, lqg_ltr, lqr_loop_shaping
from cltr.observers import (
    full_order_observer,
    minimal_order_observer,
    minimal_order_recovery_gain,
    recovery_error,
)
from cltr.plants import TWO_BY_TWO_H, two_by_two_example

__all__ = [
    "FIGURES",
    "FigureData",
    "doyle_stein_recovery",
    "lqr_loop_shapes",
    "observer_recovery",
    "sensitivity_functions",
]

#: The frequency grid (rad/s) of the chapter-2 figures.
CHAPTER2_OMEGA = np.logspace(-2, 3, 241)
#: ρ and q of the chapter-2 LQG/LTR example design.
CHAPTER2_RHO = 0.01
CHAPTER2_Q = 1e4


@dataclass(frozen=True)
class FigureData:
    """What a figure shows: reference-checked arrays and round-off diagnostics."""

    name: str
    title: str
    arrays: dict[str, NDArray[np.float64]]
    diagnostics: dict[str, float] = field(default_factory=dict)


def _array(value: object) -> NDArray[np.float64]:
    return np.atleast_1d(np.asarray(value, dtype=float))


def sensitivity_functions() -> FigureData:
    """Section 2.3: S, T and GK of the example LQG/LTR loop, and its internal stability."""
    G = two_by_two_example()
    design = lqg_ltr(G, TWO_BY_TWO_H, CHAPTER2_RHO, CHAPTER2_Q)
    S, T = loop_sensitivities(G, design.controller)
    loop = internal_stability(G, design.controller)
    w = CHAPTER2_OMEGA
    identity_gap = np.abs(frequency_response(S, w) + frequency_response(T, w) - np.eye(2)).max()
    return FigureData(
        name="ch2_sensitivity", title="Sensitivity and complementary sensitivity (section 2.3)",
        arrays={
            "omega": w,
            "sigma_S": singular_values(S, w),
            "sigma_T": singular_values(T, w),
            "sigma_GK": singular_values(G * design.controller, w),
            "hinf_S": _array(hinf_norm(S).norm),
            "hinf_T": _array(hinf_norm(T).norm),
            "bandwidth_T": _array(bandwidth(T)),
            "closed_loop_pole_real_max": _array(loop.poles.real.max()),
        },
        diagnostics={"max |S + T - I|": float(identity_gap)})


LQR_RHOS = (1.0, 1e-2, 1e-4, 1e-6)


def lqr_loop_shapes() -> FigureData:
    """Section 2.4.1: σ(L) against σ(W)/√ρ for several ρ, crossover against (2.4-8)."""
    G = two_by_two_example()
    w = CHAPTER2_OMEGA
    arrays: dict[str, NDArray[np.float64]] = {"omega": w, "rho": _array(LQR_RHOS)}
    diagnostics: dict[str, float] = {}
    measured, estimated = [], []
    for i, rho in enumerate(LQR_RHOS):
        design = lqr_loop_shaping(G, TWO_BY_TWO_H, rho)
        arrays[f"sigma_L_{i}"] = singular_values(design.target_loop, w)
        arrays[f"sigma_W_over_sqrt_rho_{i}"] = singular_values(design.design_loop, w) / np.sqrt(rho)
        measured.append(crossing_frequencies(design.target_loop, 1.0, which="max").max())
        estimated.append(crossover_estimate(G, TWO_BY_TWO_H, rho))
        check = kalman_equality(G, TWO_BY_TWO_H, rho, design.Kc, w)
        diagnostics[f"Kalman equality (2.4-6) relative error, rho={rho:g}"] = check.relative_error
        diagnostics[f"Riccati relative residual, rho={rho:g}"] = design.riccati.relative_residual
    arrays["crossover_measured"] = _array(measured)
    arrays["crossover_estimate"] = _array(estimated)
    return FigureData(name="ch2_lqr_loop_shapes",
                      title="LQR loop shaping and the Kalman equality (section 2.4.1)",
                      arrays=arrays, diagnostics=diagnostics)


RECOVERY_QS = (1e2, 1e4, 1e6, 1e8, 1e10)


def doyle_stein_recovery() -> FigureData:
    """Section 2.4.2.2: σ(K G) approaching σ(L) as q grows from 10² to 10¹⁰.

    The recovery error is evaluated two ways: directly, L − KG from the series
    connection K·G, and through E(s) = M(I + M)⁻¹(I + L). With K_f ~ 10¹⁰ the
    series connection loses about six digits (its error stalls near 4·10⁻⁶)
    while the formula keeps following the 1/q law, so the plotted σ(KG) are
    those of L − E, and the direct errors are kept as diagnostics.
    """
    G = two_by_two_example()
    w = CHAPTER2_OMEGA
    arrays: dict[str, NDArray[np.float64]] = {"omega": w, "q": _array(RECOVERY_QS)}
    direct_errors, formula_errors, filter_gains = [], [], []
    for i, q in enumerate(RECOVERY_QS):
        design = lqg_ltr(G, TWO_BY_TWO_H, CHAPTER2_RHO, q)
        L = frequency_response(design.target_loop, w)
        KG = frequency_response(design.recovered_loop, w)
        observer = full_order_observer(G, design.Kc, design.Kf)
        E = frequency_response(recovery_error(observer, G, design.Kc), w)
        scale = np.linalg.norm(L, 2, axis=(1, 2))
        direct_errors.append(np.max(np.linalg.norm(L - KG, 2, axis=(1, 2)) / scale))
        formula_errors.append(np.max(np.linalg.norm(E, 2, axis=(1, 2)) / scale))
        arrays[f"sigma_KG_{i}"] = np.linalg.svd(L - E, compute_uv=False)
        filter_gains.append(np.abs(design.Kf).max())
        if i == 0:
            arrays["sigma_L"] = np.linalg.svd(L, compute_uv=False)
    arrays["recovery_error_formula"] = _array(formula_errors)
    arrays["max_abs_Kf"] = _array(filter_gains)
    return FigureData(
        name="ch2_doyle_stein", title="Doyle–Stein recovery as q grows (section 2.4.2.2)",
        arrays=arrays,
        diagnostics={f"direct recovery error, q={q:g}": float(e)
                     for q, e in zip(RECOVERY_QS, direct_errors, strict=True)})


def observer_recovery() -> FigureData:
    """Sections 2.4.2.1–2.4.2.3: full-order (Kalman–Bucy) versus minimal-order recovery.

    The minimal-order observer uses V₂ = B₂B₁⁻¹, which makes M(s) ≡ 0: exact
    recovery with an (n − m)-state compensator, possible because the plant is
    minimum phase with det CB ≠ 0.
    """
    G = two_by_two_example()
    w = CHAPTER2_OMEGA
    design = lqg_ltr(G, TWO_BY_TWO_H, CHAPTER2_RHO, CHAPTER2_Q)
    observers = {
        "full": full_order_observer(G, design.Kc, design.Kf),
        "minimal": minimal_order_observer(G, design.Kc, minimal_order_recovery_gain(G)),
    }
    L = frequency_response(design.target_loop, w)
    arrays: dict[str, NDArray[np.float64]] = {"omega": w,
                                              "sigma_L": np.linalg.svd(L, compute_uv=False)}
    diagnostics: dict[str, float] = {}
    for kind, observer in observers.items():
        K = observer.compensator()
        KG = frequency_response(K * G, w)
        E = frequency_response(recovery_error(observer, G, design.Kc), w)
        arrays[f"sigma_KG_{kind}"] = np.linalg.svd(KG, compute_uv=False)
        arrays[f"compensator_order_{kind}"] = _array(K.nstates)
        conditions = observer.conditions(G, design.Kc)
        diagnostics[f"{kind}: max |E_formula - (L - KG)| / max |L|"] = float(
            np.abs(E - (L - KG)).max() / np.abs(L).max())
        diagnostics[f"{kind}: recovery error max σ̄(L - KG)/σ̄(L)"] = float(
            np.max(np.linalg.norm(L - KG, 2, axis=(1, 2)) / np.linalg.norm(L, 2, axis=(1, 2))))
        diagnostics[f"{kind}: Luenberger conditions worst residual"] = max(
            conditions.sylvester, conditions.input_map, conditions.gain_split)
    return FigureData(name="ch2_observers",
                      title="Full- versus minimal-order observer recovery (section 2.4.2)",
                      arrays=arrays, diagnostics=diagnostics)


#: Every figure of the book by reference name.
FIGURES: dict[str, Callable[[], FigureData]] = {
    "ch2_sensitivity": sensitivity_functions,
    "ch2_lqr_loop_shapes": lqr_loop_shapes,
    "ch2_doyle_stein": doyle_stein_recovery,
    "ch2_observers": observer_recovery,
}
