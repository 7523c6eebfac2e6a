"""The illustrations of chapter 2 and appendix A, one function per figure (arrays, never pictures).

Each function returns a :class:`~cltr.thesis.figure_data.FigureData`. The chapter-2
figures use :func:`cltr.thesis.plants.two_by_two_example`, an illustrative plant (not
from the thesis).
"""

from __future__ import annotations

from collections.abc import Callable

import control as ct
import numpy as np
from numpy.typing import NDArray

from cltr.generalized import augment
from cltr.hinf import hinf_dgkf
from cltr.lti import (
    bandwidth,
    crossing_frequencies,
    frequency_response,
    internal_stability,
    loop_sensitivities,
    singular_values,
)
from cltr.ltr import (
    crossover_estimate,
    kalman_equality,
    lqg_ltr,
    lqr_loop_shaping,
)
from cltr.norms import hinf_norm
from cltr.observer_design import appendix_a_observer, minimum_norm_observer_gain
from cltr.observers import (
    full_order_observer,
    minimal_order_observer,
    minimal_order_recovery_gain,
    recovery_error_response,
)
from cltr.recovery import hinf_cltr
from cltr.state_feedback import hinf_state_feedback
from cltr.thesis.figure_data import FigureData, floats, proved_bracket
from cltr.thesis.plants import TWO_BY_TWO_H, hydraulic_actuator, two_by_two_example

__all__ = [
    "FIGURES",
    "appendix_a_example",
    "cltr_plants",
    "doyle_stein_recovery",
    "hinf_cltr_examples",
    "hinf_state_feedback_examples",
    "hinf_textbook",
    "lqr_loop_shapes",
    "observer_recovery",
    "sensitivity_functions",
    "textbook_problem",
]

#: The frequency grid (rad/s) of the chapter-2 figures.
CHAPTER2_OMEGA = np.logspace(-2, 3, 241)
#: ρ and q of the chapter-2 LQG/LTR example design.
CHAPTER2_RHO = 0.01
CHAPTER2_Q = 1e4


def sensitivity_functions() -> FigureData:
    """Section 2.3: S, T and GK of the example LQG/LTR loop, and its internal stability."""
    G = two_by_two_example()
    design = lqg_ltr(G, TWO_BY_TWO_H, CHAPTER2_RHO, q=CHAPTER2_Q)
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
            "hinf_S": floats(hinf_norm(S).norm),
            "hinf_T": floats(hinf_norm(T).norm),
            "bandwidth_T": floats(bandwidth(T)),
            "closed_loop_pole_real_max": floats(loop.poles.real.max()),
        },
        diagnostics={"max |S + T - I|": float(identity_gap)})


LQR_RHOS = (1.0, 1e-2, 1e-4, 1e-6)


def lqr_loop_shapes() -> FigureData:
    """Section 2.4.1: σ(L) against σ(W)/√ρ for several ρ, crossover against (2.4-8)."""
    G = two_by_two_example()
    w = CHAPTER2_OMEGA
    arrays: dict[str, NDArray[np.float64]] = {"omega": w, "rho": floats(LQR_RHOS)}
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
    arrays["crossover_measured"] = floats(measured)
    arrays["crossover_estimate"] = floats(estimated)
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
    arrays: dict[str, NDArray[np.float64]] = {"omega": w, "q": floats(RECOVERY_QS)}
    direct_errors, formula_errors, filter_gains = [], [], []
    for i, q in enumerate(RECOVERY_QS):
        design = lqg_ltr(G, TWO_BY_TWO_H, CHAPTER2_RHO, q=q)
        L = frequency_response(design.target_loop, w)
        KG = frequency_response(design.recovered_loop, w)
        observer = full_order_observer(G, design.Kc, design.Kf)
        E = recovery_error_response(observer, G, design.Kc, w)
        scale = np.linalg.norm(L, 2, axis=(1, 2))
        direct_errors.append(np.max(np.linalg.norm(L - KG, 2, axis=(1, 2)) / scale))
        formula_errors.append(np.max(np.linalg.norm(E, 2, axis=(1, 2)) / scale))
        arrays[f"sigma_KG_{i}"] = np.linalg.svd(L - E, compute_uv=False)
        filter_gains.append(np.abs(design.Kf).max())
        if i == 0:
            arrays["sigma_L"] = np.linalg.svd(L, compute_uv=False)
    arrays["recovery_error_formula"] = floats(formula_errors)
    arrays["max_abs_Kf"] = floats(filter_gains)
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
    design = lqg_ltr(G, TWO_BY_TWO_H, CHAPTER2_RHO, q=CHAPTER2_Q)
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
        E = recovery_error_response(observer, G, design.Kc, w)
        arrays[f"sigma_KG_{kind}"] = np.linalg.svd(KG, compute_uv=False)
        arrays[f"compensator_order_{kind}"] = floats(K.nstates)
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


# ----------------------------------------------------------------------------- sections 2.5–2.6

#: γ search tolerance of the chapter-2 H∞ pages; a search's answer is its proved
#: bracket, compared with the stored one as a bracket (they must overlap).
SEARCH_TOL = 1e-4
#: The S/KS mixed-sensitivity textbook problem (Skogestad & Postlethwaite):
#: G = 200/((10s + 1)(0.05s + 1)²), W_P = (s/M + ω_B)/(s + ω_B A), W_u = 1.
TEXTBOOK_M, TEXTBOOK_WB, TEXTBOOK_A = 1.5, 10.0, 1e-4
#: Fixed levels at which the H∞ figures are drawn, about 1–5 % above the optima
#: the γ searches find, so that the curves do not depend on the last bisection step.
TEXTBOOK_GAMMA = 1.38
HYDRAULIC_GAMMA = 0.47
CLTR_GAMMA = 0.1
H_OMEGA = np.logspace(-4, 4, 321)


def textbook_problem() -> tuple[ct.StateSpace, ct.TransferFunction, ct.TransferFunction]:
    """The plant, performance weight and control weight of the S/KS textbook problem."""
    G = ct.ss(ct.tf([200.0], [10.0, 1.0]) * ct.tf([1.0], [0.05, 1.0]) ** 2)
    wp = ct.tf([1.0 / TEXTBOOK_M, TEXTBOOK_WB], [1.0, TEXTBOOK_WB * TEXTBOOK_A])
    return G, wp, ct.tf([1.0], [1.0])


def hinf_textbook() -> FigureData:
    """Section 2.5.5: augmentation and DGKF on the S/KS problem, with its γ iteration."""
    G, wp, wu = textbook_problem()
    P = augment(G, ws=wp, wks=wu)
    search = hinf_dgkf(P, tol=SEARCH_TOL, balance=False)
    design = hinf_dgkf(P, TEXTBOOK_GAMMA, balance=False)
    S, _ = loop_sensitivities(G, design.controller)
    w = H_OMEGA
    KS = design.controller * S
    return FigureData(
        name="ch2_hinf_textbook", title="DGKF H∞ design of the S/KS textbook problem",
        arrays={"omega": w, "sigma_S": singular_values(S, w), "sigma_KS": singular_values(KS, w),
                "inverse_wp": 1.0 / singular_values(wp, w),
                "inverse_wu": 1.0 / singular_values(wu, w),
                "closed_loop_norm": floats(design.closed_loop_norm),
                "optimum_bracket": proved_bracket(search)},
        diagnostics={"ρ(XY) (Y = 0 exactly here)": design.spectral_radius,
                     "X relative residual": design.X.relative_residual,
                     "Y relative residual": design.Y.relative_residual,
                     "‖T_zw‖∞ where the search stopped": search.closed_loop_norm,
                     "trials": float(len(search.trials))})


def hinf_state_feedback_examples() -> FigureData:
    """Section 2.6.2: one-Riccati state feedback on the textbook and hydraulic problems."""
    G, wp, wu = textbook_problem()
    textbook = augment(G, ws=wp, wks=wu)
    hydraulic = augment(hydraulic_actuator(), ws=ct.tf([5.0], [1.0, 0.001]),
                        wt=ct.tf([9.5, 95.0], [1.0, 300.0]))
    w = H_OMEGA
    arrays: dict[str, NDArray[np.float64]] = {"omega": w}
    for name, P, level in (("textbook", textbook, TEXTBOOK_GAMMA),
                           ("hydraulic", hydraulic, HYDRAULIC_GAMMA)):
        search = hinf_state_feedback(P, tol=SEARCH_TOL, balance=False)
        design = hinf_state_feedback(P, level, balance=False)
        arrays[f"{name}_optimum_bracket"] = proved_bracket(search)
        arrays[f"{name}_sigma_Tcs"] = singular_values(design.closed_loop, w)
        arrays[f"{name}_norm"] = floats(design.closed_loop_norm)
        arrays[f"{name}_eps"] = floats(design.eps)
        arrays[f"{name}_max_abs_Kc"] = floats(np.abs(design.Kc).max())
    dgkf = hinf_dgkf(textbook, tol=SEARCH_TOL, balance=False)
    arrays["textbook_dgkf_optimum_bracket"] = proved_bracket(dgkf)
    return FigureData(name="ch2_hinf_state_feedback",
                      title="H∞ state feedback by one Riccati equation (section 2.6.2)",
                      arrays=arrays)


def cltr_plants() -> dict[str, ct.StateSpace]:
    """A stable, an integrating and an unstable plant for the H∞/CLTR page."""
    return {"stable": ct.ss(ct.tf([10.0], [1.0, 1.0]) * ct.tf([1.0], [0.1, 1.0])),
            "integrating": ct.ss(ct.tf([1.0], [1.0, 1.0, 0.0])),
            "unstable": ct.ss(ct.tf([10.0], [1.0, -1.0]) * ct.tf([1.0], [0.1, 1.0]))}


#: Weights of the H∞/CLTR page: W_S = 1/(s + 0.01), W_T = (s + 1)/(s + 100).
CLTR_WS = ct.tf([1.0], [1.0, 0.01])
CLTR_WT = ct.tf([1.0, 1.0], [1.0, 100.0])


def hinf_cltr_examples() -> FigureData:
    """Sections 2.6.1–2.6.3: recovery on a stable, an integrating and an unstable plant."""
    w = H_OMEGA
    arrays: dict[str, NDArray[np.float64]] = {"omega": w}
    diagnostics: dict[str, float] = {}
    tolerances: dict[str, float] = {}
    for name, G in cltr_plants().items():
        P = augment(G, ws=CLTR_WS, wt=CLTR_WT)
        design = hinf_cltr(P, CLTR_GAMMA, balance=False)
        Tc = P.closed_loop_response(design.controller, w)
        Tcs = frequency_response(design.state_feedback_loop, w)
        arrays[f"{name}_sigma_Tc"] = np.linalg.svd(Tc, compute_uv=False)
        arrays[f"{name}_sigma_Tcs"] = np.linalg.svd(Tcs, compute_uv=False)
        arrays[f"{name}_norm_Tc"] = floats(design.closed_loop_norm)
        arrays[f"{name}_norm_Tcs"] = floats(design.state_feedback.closed_loop_norm)
        if design.recovery == "perfect":
            diagnostics[f"{name}: ‖T_c − T_cs‖∞ / ‖T_cs‖∞"] = (
                design.recovery_error / design.state_feedback.closed_loop_norm)
        else:
            # Above 10³ rad/s T_c − T_cs falls 10¹⁰ below its peak, a difference of two
            # responses that agree to 7 digits there: its spread across the BLAS kernels
            # is 2.9e-7 (the pointwise difference; the difference system's was 6.9e-6).
            tolerances[f"{name}_sigma_error"] = 1e-6
            tolerances[f"{name}_sigma_Tc"] = 1e-6          # its T_c: 2.4e-8
            arrays[f"{name}_sigma_error"] = np.linalg.svd(Tc - Tcs, compute_uv=False)
            arrays[f"{name}_recovery_error"] = floats(design.recovery_error)
        diagnostics[f"{name}: max |K_c|"] = float(np.abs(design.Kc).max())
        if design.observer_gain_design is not None:
            arrays[f"{name}_gain_norm"] = floats(design.observer_gain_design.norm)
            arrays[f"{name}_baseline_norm"] = floats(design.observer_gain_design.baseline_norm)
    return FigureData(name="ch2_hinf_cltr",
                      title="H∞/CLTR on stable, integrating and unstable plants (section 2.6)",
                      arrays=arrays, diagnostics=diagnostics, tolerances=tolerances)


#: Appendix A.1: Ā = [[0, −6], [1, 5]], c̄ = [0 1] (eigenvalues 2 and 3).
APPENDIX_A_BAR = np.array([[0.0, -6.0], [1.0, 5.0]])
APPENDIX_C_BAR = np.array([[0.0, 1.0]])
APPENDIX_MARGINS = (1e-3, 1e-2, 1e-1, 1.0)


def appendix_a_example() -> FigureData:
    """Appendix A.1: K_f(λ) of (A-7) and the minimum-norm gains for several margins."""
    lam = -np.logspace(-3, 1, 81)
    Kf_entry = -6 + 5 * lam - lam**2            # each entry of K_f, as a function of its λ
    check = appendix_a_observer(APPENDIX_A_BAR, APPENDIX_C_BAR, [-1.0, -2.0])
    arrays: dict[str, NDArray[np.float64]] = {
        "lambda": lam, "Kf_entry": Kf_entry,
        "Kf_at_minus1_minus2": check.Kf.ravel(), "state_gain_at_minus1_minus2":
            check.state_gain.ravel(), "margins": floats(APPENDIX_MARGINS)}
    optimum, baseline = [], []
    for margin in APPENDIX_MARGINS:
        result = minimum_norm_observer_gain(APPENDIX_A_BAR, APPENDIX_C_BAR, margin)
        optimum.append(result.appendix_a_norm)
        baseline.append(result.baseline_norm)
    arrays["appendix_a_norm"] = floats(optimum)
    arrays["baseline_norm"] = floats(baseline)
    return FigureData(name="appendix_a", title="Appendix A.1: minimum-norm observer gain",
                      arrays=arrays)


#: Every figure of the book by reference name.
FIGURES: dict[str, Callable[[], FigureData]] = {
    "ch2_sensitivity": sensitivity_functions,
    "ch2_lqr_loop_shapes": lqr_loop_shapes,
    "ch2_doyle_stein": doyle_stein_recovery,
    "ch2_observers": observer_recovery,
    "ch2_hinf_textbook": hinf_textbook,
    "ch2_hinf_state_feedback": hinf_state_feedback_examples,
    "ch2_hinf_cltr": hinf_cltr_examples,
    "appendix_a": appendix_a_example,
}
