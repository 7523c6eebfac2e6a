"""Data behind section 4.2 (double mass–spring, continuous LQG/LTR): Figs 4.2–4.5 and its puzzle.

The design is the one that reproduces every printed digit (the model puzzle,
:func:`mass_spring_puzzle`): the plant G(s) = (bs + k)/(s²(s² + bs + k)) in
companion ordering, H = [0 1 .25 1.5], ρ = 800 and q = 10⁹ (R_w = q²BBᵀ).
"""

from __future__ import annotations

from collections.abc import Callable
from functools import cache

import control as ct
import numpy as np
from scipy.optimize import minimize_scalar

from cltr.discrete import multiplicative_uncertainty_bound
from cltr.extrema import robust_stability_margin
from cltr.lti import frequency_response, is_stable
from cltr.ltr import LQGLTRDesign, kalman_bucy_filter, lqg_ltr, lqr_loop_shaping
from cltr.realization import balanced
from cltr.thesis.figure_data import FigureData, floats, root_arrays, siso_recovery
from cltr.thesis.plants import MASS_SPRING_NOMINAL, double_mass_spring
from cltr.thesis.printed import compare_printed, printed

__all__ = ["BOX", "FIGURES", "MASS_SPRING_H", "MASS_SPRING_Q", "MASS_SPRING_RHO", "fit_rho",
           "mass_spring_bound", "mass_spring_design", "mass_spring_loops",
           "mass_spring_puzzle", "mass_spring_stability_margin", "mass_spring_steps"]

SOURCE = "section_4_2_double_mass_spring"
#: H as printed (section 4.2.3).
MASS_SPRING_H = np.array([[0.0, 1.0, 0.25, 1.5]])
#: The ρ that reproduces the printed K_c (the thesis prints ρ = 1.0).
MASS_SPRING_RHO = 800.0
#: The q (R_w = q²BBᵀ) that reproduces the printed K_f.
MASS_SPRING_Q = 1e9
#: Frequencies of Figs 4.2–4.4 (rad/s).
OMEGA_4_2 = np.logspace(-2, 2, 401)
#: The (k, b) grid over which Δ(ω) is maximized: 11 × 9 points of [1, 2] × [0.1, 0.5].
FAMILY = tuple((float(k), float(b)) for k in np.linspace(1.0, 2.0, 11)
               for b in np.linspace(0.1, 0.5, 9))
#: The box of section 4.2, 1 ≤ k ≤ 2 and 0.1 ≤ b ≤ 0.5.
BOX = ((1.0, 2.0), (0.1, 0.5))
#: The corner (k, b) values of Fig. 4.5, then the nominal.
STEP_CASES = ((1.0, 0.1), (1.0, 0.5), (2.0, 0.1), (2.0, 0.5), MASS_SPRING_NOMINAL)
STEP_TIME = np.linspace(0.0, 40.0, 801)


def fit_rho(G: ct.StateSpace, H: np.ndarray, Kc: np.ndarray,
            log10_bounds: tuple[float, float] = (-3.0, 5.0)) -> float:
    """The ρ whose LQR gain for (G, H, ρ) is closest to ``Kc`` (log-spaced bounded search)."""
    def mismatch(log_rho: float) -> float:
        return float(np.linalg.norm(lqr_loop_shaping(G, H, 10.0**log_rho).Kc - Kc))
    return float(10.0 ** minimize_scalar(mismatch, bounds=log10_bounds, method="bounded",
                                         options={"xatol": 1e-10}).x)


@cache
def mass_spring_design() -> LQGLTRDesign:
    """The section 4.2 LQG/LTR design on the computed nominal model."""
    return lqg_ltr(double_mass_spring(), MASS_SPRING_H, MASS_SPRING_RHO, q=MASS_SPRING_Q)


def mass_spring_puzzle() -> FigureData:
    """Which model, ordering, H, ρ and q reproduce the printed K_c and K_f.

    Three candidates are tried with the printed H: the thesis's own
    equations-of-motion model with the printed ρ = 1 ("as stated"), the same
    model with the best-fitting ρ, and the model (bs + k)/(s²(s² + bs + k))
    with ρ = 800; K_f is computed for both models at q = 10⁹. The evidence
    from the discrete example, the ZOH (T = 1 s) denominator, is included.
    """
    Kc_printed = printed(SOURCE, "Kc")
    Kf_printed = printed(SOURCE, "Kf")
    arrays: dict[str, np.ndarray] = {}
    diagnostics: dict[str, float] = {}
    for model in ("equations", "computed"):
        G = double_mass_spring(model=model)
        as_stated = lqr_loop_shaping(G, MASS_SPRING_H, 1.0).Kc.ravel()
        rho = fit_rho(G, MASS_SPRING_H, Kc_printed.values)
        fitted = lqr_loop_shaping(G, MASS_SPRING_H, rho).Kc.ravel()
        Kf = kalman_bucy_filter(G, MASS_SPRING_Q).Kf.ravel()
        Gz = ct.tf(ct.c2d(G, 1.0, "zoh"))
        arrays |= {f"{model}_Kc_rho_1": as_stated, f"{model}_rho_fit": floats(rho),
                   f"{model}_Kc_rho_fit": fitted, f"{model}_Kf": Kf,
                   f"{model}_zoh_denominator": np.asarray(Gz.den[0][0], dtype=float)}
        for name, value, target in (("Kc at ρ = 1", as_stated, Kc_printed),
                                    ("Kc at fitted ρ", fitted, Kc_printed),
                                    ("Kf at q = 1e9", Kf, Kf_printed)):
            diagnostics[f"{model}: {name}, max rel. difference"] = compare_printed(
                value, target).max_relative_difference
    design = mass_spring_design()
    arrays["Kc"] = design.Kc.ravel()
    arrays["Kf"] = design.Kf.ravel()
    return FigureData(name="ch4_mass_spring_puzzle",
                      title="Section 4.2: the model behind the printed gains",
                      arrays=arrays, diagnostics=diagnostics,
                      tolerances={"equations_rho_fit": 1e-6, "computed_rho_fit": 1e-6,
                                  "equations_Kc_rho_fit": 1e-6, "computed_Kc_rho_fit": 1e-6})


@cache
def _bound() -> np.ndarray:
    family = [double_mass_spring(k, b) for k, b in FAMILY]
    return multiplicative_uncertainty_bound(family, double_mass_spring(), OMEGA_4_2)


def mass_spring_bound() -> FigureData:
    """Fig. 4.2: Δ(ω) = max over (k, b) of abs((G − G_o)/G_o) (section 4.2.2)."""
    return FigureData(name="fig_4_2", title="Fig. 4.2 Uncertainty bound",
                      arrays={"omega": OMEGA_4_2, "Delta": _bound()})


def mass_spring_stability_margin() -> FigureData:
    """Fig. 4.3: the LQR loop L and the robust-stability test abs(1 + L⁻¹) > Δ(ω).

    For multiplicative uncertainty at the plant input, the LQR loop
    L = K_c(sI − A)⁻¹B stays stable for every admissible plant when
    abs(1 + L⁻¹(jω)) > Δ(ω) at all ω (section 2.4).
    The minimum ratio is refined off the grid
    (:func:`cltr.extrema.robust_stability_margin`: Brent on log ω, Δ maximized
    over the continuous box by quasi-Newton from the 11 × 9 grid), stored with
    where it is (``min_margin_at``) and the grid's value (``min_margin_grid``).
    """
    loop = mass_spring_design().target_loop
    L = frequency_response(loop, OMEGA_4_2)[:, 0, 0]
    inverse_return_difference = np.abs(1.0 + 1.0 / L)
    margin = robust_stability_margin(loop, double_mass_spring, double_mass_spring(), BOX, FAMILY,
                                     OMEGA_4_2, _bound())
    return FigureData(name="fig_4_3", title="Fig. 4.3 LQR loop transfer function and the "
                      "uncertainty bound",
                      arrays={"omega": OMEGA_4_2, "L": np.abs(L), "Delta": _bound(),
                              "inverse_return_difference": inverse_return_difference,
                              "min_margin": floats(margin.value),
                              "min_margin_at": floats(margin.at),
                              "min_margin_grid": floats(margin.grid_value)},
                      tolerances={"min_margin": 1e-6})


def mass_spring_loops() -> FigureData:
    """Fig. 4.4: the designed loop L(s) and the recovered loop K(s)G(s)."""
    design = mass_spring_design()
    loops, low = siso_recovery(design, OMEGA_4_2, 1.0)
    compensator = balanced(design.controller)
    _, largest = siso_recovery(design, OMEGA_4_2, OMEGA_4_2[-1])
    return FigureData(name="fig_4_4", title="Fig. 4.4 Designed and recovered loop transfer "
                      "functions",
                      arrays={"omega": OMEGA_4_2, **loops,
                              "max_relative_error_below_1": floats(low),
                              "max_relative_error": floats(largest),
                              # on the balanced realization: K_f ≈ 10⁹ (realization.balanced)
                              **root_arrays("compensator_poles", compensator.poles()),
                              **root_arrays("compensator_zeros", compensator.zeros())})


def mass_spring_steps() -> FigureData:
    """Fig. 4.5: unit-step responses y = GK/(1 + GK) r for the corner (k, b) and the nominal."""
    K = mass_spring_design().controller
    arrays: dict[str, np.ndarray] = {"time": STEP_TIME}
    for k, b in STEP_CASES:
        loop = ct.feedback(double_mass_spring(k, b) * K, 1)
        if not is_stable(loop):
            raise AssertionError(f"the loop is unstable for k = {k}, b = {b}")
        arrays[f"k={k:g},b={b:g}"] = ct.step_response(loop, STEP_TIME).outputs.ravel()
    return FigureData(name="fig_4_5", title="Fig. 4.5 Step response", arrays=arrays)


FIGURES: dict[str, Callable[[], FigureData]] = {
    "ch4_mass_spring_puzzle": mass_spring_puzzle,
    "fig_4_2": mass_spring_bound,
    "fig_4_3": mass_spring_stability_margin,
    "fig_4_4": mass_spring_loops,
    "fig_4_5": mass_spring_steps,
}
