"""Data behind section 4.5 (large space structure) and Appendix B: Figs 4.26–4.36.

Three designs for the 4-state reduced model G(s) = C_g(sI − A_g)⁻¹B_g
(:func:`cltr.thesis.plants.large_space_structure`, the toolbox demo's matrices,
which the thesis's printed ones round once their OCR damage is corrected):

- LQG/LTR on G_α = G·I/s (:func:`cltr.thesis.plants.lss_with_integrators`, the
  integrator states first, which is the ordering of the printed gains) with
  the balancing weight of section 4.5.2 (:func:`balancing_weight`), ρ = 3·10⁻⁷
  and the toolbox's recovery filter R_w = Ξ + r·BBᵀ with Ξ = 10¹⁵I, r = q² = 10²⁰
  (none of the three is printed; they are the round values the printed gains'
  scales point at, and with them the printed K_c and K_f come out);
- H∞ (DGKF) with W₁ at γ = 1.5 and W₂ = s/2000 (the improper W₂ gives the
  D₁₂ = C_gB_g/2000 that DGKF needs, so no control weight is added);
- H∞/CLTR with the same weights, K_f = B₁.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from functools import cache

import control as ct
import numpy as np
from scipy.optimize import brentq

from cltr.errors import CLTRError
from cltr.generalized import GeneralizedPlant, augment
from cltr.hinf import hinf_dgkf
from cltr.lti import bandwidth, singular_values
from cltr.ltr import lqg_ltr
from cltr.norms import hinf_norm
from cltr.realization import balance_states
from cltr.recovery import hinf_cltr
from cltr.riccati import RiccatiSolution
from cltr.state_feedback import hinf_state_feedback
from cltr.thesis.design_levels import design_level
from cltr.thesis.double_mass_spring import fit_rho
from cltr.thesis.figure_data import (
    ComparedDesigns,
    FigureData,
    closed_loop_sigma,
    floats,
    input_recovery,
    largest_recovery_gap,
    proved_bracket,
    recovered_loop_response,
    recovery_gap,
)
from cltr.thesis.plants import (
    LSS_SOURCE,
    large_space_structure,
    lss_transcription_excess,
    lss_weights,
    lss_with_integrators,
)
from cltr.thesis.printed import half_unit, printed
from cltr.thesis.state_transform import PrintedRealization, fit_state_transform

__all__ = ["FIGURES", "LSS_GAMMA", "LSS_Q", "LSS_RHO", "LSS_XI", "LSSDesigns",
           "balancing_weight", "conditioning_report", "evaluation_agreement", "lss_designs",
           "lss_plant", "optimal_weight_scale_bracket", "optimum_brackets"]

#: The W₁ scaling γ = 1.5 of the figures (section 4.5.1).
LSS_GAMMA = 1.5
#: The LQR weight R = ρI behind the printed K_c (not printed; one significant digit).
LSS_RHO = 3e-7
#: The recovery filter behind the printed K_f, R_w = Ξ + q²BBᵀ (the toolbox's ``ltru`` Xi + r·BBᵀ).
LSS_Q = 1e10
LSS_XI = 1e15
OMEGA_LSS = np.logspace(-2, 6, 321)
GAMMA_TOL = 1e-4
#: Tolerances of the curves and bandwidths whose spread across the BLAS kernels
#: (``python -m cltr.thesis.reference spread``) is above a fifth of the default 1e-7:
#: the smallest power of ten at least five times the spread measured (K(jω)G(jω) of
#: Fig. 4.28 and the gap: 1.5e-7 and 6.0e-8). The LQG/LTR compensator
#: carries K_f ≈ 10¹⁰ and the H∞/CLTR one K_c ≈ 10¹³, and the DGKF controller's
#: matrices move by about 10⁻⁶ between kernels while its closed-loop norm moves by
#: 10⁻¹¹ (D₁₂ = C_gB_g/2000 is small): the curves below carry that.
CURVE_TOLERANCES = {
    "fig_4_28": {"KG": 1e-6, "relative_gap_below_1e3": 1e-6},   # 1.5e-7 and 6.0e-8
    "fig_4_29": {"value": 1e-4},           # LQG/LTR σ(S), σ_min at low ω: 6.0e-6
    "fig_4_30": {"value": 1e-6},           # LQG/LTR σ(T): 8.0e-8
    "fig_4_31": {"T_zw": 1e-5},            # DGKF T_zw: 1.9e-6
    "fig_4_32": {"value": 1e-5},           # DGKF σ(S): 1.9e-6
    "fig_4_33": {"bandwidth": 1e-6},       # DGKF −3 dB crossing of σ̄(T): 8.9e-8
    "fig_4_36": {"bandwidth": 1e-4},       # H∞/CLTR −3 dB crossing of σ̄(T): 2.6e-6
    "ch4_lss_comparison": {"bandwidths": 1e-4},   # the same crossing: 2.6e-6
}


def balancing_weight(G: ct.StateSpace) -> np.ndarray:
    """H = [H_l  H_k] of section 4.5.2 for G·I/s with the integrator states first.

    H_l = −[C_gA_g⁻¹B_g]⁻¹ and H_k = C_gᵀ(C_gC_gᵀ)⁻¹, printed as the stacked
    [H_l; H_k]; as a weight on x = (x_i, x_g) it is [H_lᵀ  H_kᵀ] (2 × 6). Then
    s·H(sI − A_α)⁻¹B_α tends to H_lᵀ as s → ∞ and to H_lᵀ − H_kᵀA_g⁻¹B_g as
    s → 0; for this plant both are close to multiples of I (1.0 and 1.5), so
    the two singular values of the loop coincide at both ends, as the thesis
    requires. (These are Athans's formulas for the *filter* loop; on the
    state-feedback side they balance the loop without making the two ends equal.)
    """
    low = -np.linalg.inv(G.C @ np.linalg.solve(G.A, G.B))
    high = G.C.T @ np.linalg.inv(G.C @ G.C.T)
    return np.hstack([low.T, high.T])


def lss_plant(gamma: float = LSS_GAMMA) -> GeneralizedPlant:
    """The mixed-sensitivity plant [W₁S; W₂T] of section 4.5.3 (compare Appendix B)."""
    W1, W2 = lss_weights(gamma)
    return augment(large_space_structure(), ws=W1, wt=W2)


@dataclass(frozen=True)
class LSSDesigns(ComparedDesigns):
    """The three section-4.5 designs and the loops they close with G, with the LQG ρ and q."""

    rho: float
    q: float


@cache
def lss_designs() -> LSSDesigns:
    """Compute the section-4.5 designs (once per process)."""
    G = large_space_structure()
    Ga = lss_with_integrators()
    H = balancing_weight(G)
    lqg = lqg_ltr(Ga, H, LSS_RHO, q=LSS_Q, process_noise=LSS_XI * np.eye(Ga.nstates))
    integrators = ct.ss(np.zeros((2, 2)), np.eye(2), np.eye(2), np.zeros((2, 2)))
    P = lss_plant()
    return LSSDesigns(lqg=lqg, lqg_controller=integrators * lqg.controller,
                      hinf=hinf_dgkf(P, design_level("lss_hinf")),
                      cltr=hinf_cltr(P, design_level("lss_cltr")),
                      plant=G, rho=LSS_RHO, q=LSS_Q)


@cache
def optimum_brackets() -> dict[str, np.ndarray]:
    """The proved brackets [γ_lower, γ] of the DGKF and H∞/CLTR searches on :func:`lss_plant`.

    Keyed ``lss_hinf`` and ``lss_cltr`` (``data/design_levels.yaml``), searched to
    ``GAMMA_TOL`` in balanced units: in the plant's units (W₂ = s/2000 and poles
    up to 10³ rad/s) the searches' ends moved by up to 4 % between BLAS kernels.
    """
    P = lss_plant()
    return {"lss_hinf": proved_bracket(hinf_dgkf(P, tol=GAMMA_TOL)),
            "lss_cltr": proved_bracket(hinf_cltr(P, tol=GAMMA_TOL))}


def optimal_weight_scale_bracket(method: str) -> list[float]:
    """A proved bracket of the W₁ scaling γ at which the optimal level reaches 1 (the "optimal γ").

    The thesis raises γ "until the computer program responds that no solution
    exists", i.e. until the optimal ‖[W₁S; W₂T]‖∞ reaches one. That optimum grows
    with the scaling of W₁, so a scaling whose search finds level 1 feasible
    (upper end γ(g) = 1) lies below the answer and one whose search proves level 1
    infeasible (lower end γ_lower(g) = 1) above it; Brent's method finds both. For
    H∞/CLTR the level is the state-feedback optimum of (2.6.2-1), which K_f = B₁
    recovers exactly on this stable plant, so only step 1 is searched. Where a
    search ends inside its bracket depends on round-off, so the answer is the
    bracket, not a number.
    """
    design = {"hinf": hinf_dgkf, "cltr": hinf_state_feedback}[method]

    def end(which: str) -> float:
        return float(brentq(lambda g: getattr(design(lss_plant(g), tol=GAMMA_TOL), which) - 1.0,
                            1.0, 4.0, xtol=1e-6))
    return [end("gamma"), end("gamma_lower")]


def _sigma(sys: ct.StateSpace) -> np.ndarray:
    return singular_values(sys, OMEGA_LSS)


def _figure(name: str, title: str, arrays: dict[str, np.ndarray], **extra: object
            ) -> FigureData:
    return FigureData(name=name, title=title, arrays={"omega": OMEGA_LSS, **arrays},
                      tolerances=CURVE_TOLERANCES.get(name, {}), **extra)


def weights_figure() -> FigureData:
    """Fig. 4.26: W₁ (γ = 1.5) and W₂ (the same in both channels)."""
    W1, W2 = lss_weights(LSS_GAMMA)
    return _figure("fig_4_26", "Fig. 4.26 Weighting functions", {
        "W1": _sigma(ct.ss(W1))[:, 0], "W2": np.abs(W2(1j * OMEGA_LSS))})


def _balance(sigma: np.ndarray) -> np.ndarray:
    return sigma[:, 0] / sigma[:, -1]


def lqg_target_loop() -> FigureData:
    """Fig. 4.27: σ(L), L = K_c(sI − A_α)⁻¹B_α, with W₂⁻¹; σ̄/σ_ at the ends of the grid."""
    L = _sigma(lss_designs().lqg.target_loop)
    _, W2 = lss_weights(LSS_GAMMA)
    return _figure("fig_4_27", "Fig. 4.27 State-feedback loop transfer function", {
        "L": L, "inverse_W2": 1.0 / np.abs(W2(1j * OMEGA_LSS)),
        "balance_low_high": floats(_balance(L)[[0, -1]])})


def lqg_loops() -> FigureData:
    """Fig. 4.28: σ(L) and σ(KG_α); the recovery gap max σ̄(L − KG)/σ̄(L) below 10³ rad/s.

    E = L − KG evaluated point by point
    (:func:`cltr.thesis.figure_data.input_recovery`; K_f ≈ 10¹⁰), KG closed on the
    responses of K and G
    (:func:`cltr.thesis.figure_data.recovered_loop_response`); the maximum is refined off
    the grid
    (:func:`cltr.thesis.figure_data.largest_recovery_gap`).
    """
    design = lss_designs().lqg
    responses = input_recovery(design)
    L, E = responses(OMEGA_LSS)
    gap = recovery_gap(L, E)
    below = OMEGA_LSS <= 1e3
    largest = largest_recovery_gap(responses, OMEGA_LSS[below], gap[below])
    return _figure("fig_4_28", "Fig. 4.28 Designed and recovered loop transfer function",
                   {"L": np.linalg.svd(L, compute_uv=False), "KG": np.linalg.svd(
                       recovered_loop_response(design, OMEGA_LSS), compute_uv=False),
                    "relative_gap_below_1e3": floats(largest)},
                   diagnostics={"relative gap at 10⁴ rad/s": float(
                       np.interp(4.0, np.log10(OMEGA_LSS), gap))})


def _sensitivity(name: str, design: str, which: int, title: str) -> FigureData:
    """S (``which`` = 0, against W₁⁻¹) or T (1, against W₂⁻¹) of one design."""
    loop = lss_designs().sensitivities(design)[which]
    weight = ct.ss(lss_weights(LSS_GAMMA)[0])
    _, W2 = lss_weights(LSS_GAMMA)
    response = lss_designs().sensitivity_responses(design, OMEGA_LSS)[which]
    arrays = {"value": np.linalg.svd(response, compute_uv=False),
              "peak": floats(hinf_norm(loop).norm)}
    if which == 0:
        arrays["inverse_weight"] = 1.0 / _sigma(weight)[:, 0]
        arrays["weighted_peak"] = floats(hinf_norm(weight * loop).norm)
    else:
        arrays["inverse_weight"] = 1.0 / np.abs(W2(1j * OMEGA_LSS))
        arrays["bandwidth"] = floats(bandwidth(loop, omega=OMEGA_LSS))
    return _figure(name, title, arrays)


def hinf_closed_loop() -> FigureData:
    """Fig. 4.31: σ of the H∞ closed loop T_zw = [W₁S; W₂T] and the level reached."""
    design = lss_designs().hinf
    return _figure("fig_4_31", "Fig. 4.31 Closed-loop transfer function (H∞)", {
        "T_zw": closed_loop_sigma(lss_plant(), design.controller, OMEGA_LSS),
        "level": floats(design.gamma),
        "optimum_bracket": optimum_brackets()["lss_hinf"]})


def cltr_closed_loops() -> FigureData:
    """Fig. 4.34: σ̄ of the designed T_cs and the recovered T_c, with ‖T_c − T_cs‖∞."""
    design = lss_designs().cltr
    return _figure("fig_4_34", "Fig. 4.34 Designed and recovered closed-loop transfer function",
                   {"T_cs": _sigma(design.state_feedback_loop)[:, 0],
                    "T_c": closed_loop_sigma(lss_plant(), design.controller, OMEGA_LSS)[:, 0],
                    "level": floats(design.gamma),
                    "optimum_bracket": optimum_brackets()["lss_cltr"]},
                   diagnostics={"recovery error ‖T_c − T_cs‖∞ / ‖T_cs‖∞":
                                design.recovery_error / design.closed_loop_norm})


def comparison_4_5_5() -> FigureData:
    """Section 4.5.5: −3 dB bandwidths of σ̄(T), compensator orders, the "optimal γ" of W₁.

    The "optimal γ" is a bracket per method (:func:`optimal_weight_scale_bracket`).
    """
    designs = lss_designs()
    widths = {name: bandwidth(designs.sensitivities(name)[1], omega=OMEGA_LSS)
              for name in ("lqg", "hinf", "cltr")}
    return FigureData(name="ch4_lss_comparison", title="Section 4.5.5: the three designs compared",
                      arrays={"bandwidths": floats([widths["lqg"], widths["hinf"],
                                                    widths["cltr"]]),
                              "orders": floats([designs.lqg_controller.nstates,
                                                designs.hinf.controller.nstates,
                                                designs.cltr.controller.nstates]),
                              "hinf_order": floats(designs.hinf.controller.nstates),
                              **{f"{method}_optimal_weight_scale_bracket": floats(
                                  optimal_weight_scale_bracket(method))
                                 for method in ("hinf", "cltr")}},
                      tolerances=CURVE_TOLERANCES["ch4_lss_comparison"])


#: Readings of the printed K_f/10¹⁰ entries (1,1) "1.001" and (1,2) "−0.0118" that the
#: block's rotation structure suggests (tried in issue 26, not adopted).
ROTATION_READINGS = {(0, 0): "1.000", (0, 1): "-0.0119"}


def lss_puzzle() -> FigureData:
    """The printed LQG/LTR gains of section 4.5.2 recomputed: K_c, K_f and the evidence for ρ, Ξ.

    Both gains are realization-fixed (the printed ordering, integrators first)
    and compared entry by entry, in half units of the printed digit
    (``*_excess``; at most one everywhere means reproduced). ρ, q and Ξ are
    not printed: the continuous best fit of ρ to the printed K_c
    (``rho_fitted``) shows that the one-digit ρ = 3·10⁻⁷ is the optimum, and
    ``Kf_excess_by_xi`` shows the decade Ξ = 10¹⁵ against its neighbours (with
    Ξ = 0, the thesis's R_w = q²BBᵀ, the top block is a rotation by 3.2°,
    where the printed one turns by 0.68°).
    """
    designs = lss_designs()
    Kc_printed = printed(LSS_SOURCE, "lqg_Kc")
    Kf_printed = printed(LSS_SOURCE, "lqg_Kf")
    Ga = lss_with_integrators()
    H = balancing_weight(designs.plant)
    Kc, Kf = designs.lqg.Kc, designs.lqg.Kf

    def excess(computed: np.ndarray, value: object) -> np.ndarray:
        return np.abs(computed - value.values) / value.half_units

    # The readings of K_f's (1,1) and (1,2) that the top block's rotation structure
    # suggests ((1,1) = (2,2) = 0.9999, (1,2) = −(2,1) = −0.0119): a 0 read as 1 and a
    # 9 read as 8. They rest only on the same gain's other entries, so they are not adopted.
    values, halves = Kf_printed.values.copy(), Kf_printed.half_units.copy()
    for (row, column), text in ROTATION_READINGS.items():
        values[row, column], halves[row, column] = float(text) * 1e10, half_unit(text) * 1e10

    by_xi = [float(np.max(excess(lqg_ltr(Ga, H, LSS_RHO, q=LSS_Q, process_noise=xi * np.eye(
        Ga.nstates)).Kf, Kf_printed))) for xi in (1e13, 1e14, 1e15, 1e16, 1e17)]
    return FigureData(
        name="ch4_lss_puzzle",
        title="Section 4.5.2: the model and weights behind the printed gains",
        arrays={"rho": floats(designs.rho), "q": floats(designs.q), "Kc": Kc, "Kf": Kf,
                "Kc_excess": excess(Kc, Kc_printed), "Kf_excess": excess(Kf, Kf_printed),
                "Kf_excess_rotation_readings": np.abs(Kf - values) / halves,
                "rho_fitted": floats(fit_rho(Ga, H, Kc_printed.values,
                                             log10_bounds=(-8.0, -6.0))),
                "Kf_excess_by_xi": floats(by_xi),
                "Kf_top_block_rotation_degrees": floats(np.degrees(np.arctan2(Kf[1, 0],
                                                                              Kf[0, 0]))),
                "printed_Kf_top_block_rotation_degrees": floats(np.degrees(np.arctan2(
                    Kf_printed.values[1, 0], Kf_printed.values[0, 0]))),
                "transcription_excess": floats(lss_transcription_excess()),
                "plant_poles": np.sort(designs.plant.poles().real)},
        tolerances={"Kc": 1e-6, "Kf": 1e-6})


def _markov_eigenvalues(C: np.ndarray, B: np.ndarray) -> np.ndarray:
    """The eigenvalues of a first Markov parameter C·B, which every realization shares.

    Sorted by real part; the imaginary parts are dropped only when they vanish.
    """
    eigenvalues = np.linalg.eigvals(C @ B)
    if np.abs(eigenvalues.imag).max() > 1e-9 * np.abs(eigenvalues).max():
        raise CLTRError(f"C·B has complex eigenvalues {eigenvalues}")
    return np.sort(eigenvalues.real)


def _appendix_b_realization() -> PrintedRealization:
    """Appendix B's legible A, B = [B₁ B₂] and C₁, NaN where the print is lost.

    The legible parts are A's columns 1–4, B's rows 2–8 and C₁'s columns 1–4.
    """
    def block(key: str, shape: tuple[int, int], rows: slice, columns: slice
              ) -> tuple[np.ndarray, np.ndarray]:
        value = printed(LSS_SOURCE, key)
        full, half = np.full(shape, np.nan), np.full(shape, np.nan)
        full[rows, columns] = value.values
        half[rows, columns] = value.half_units
        return full, half

    A, half_A = block("appendix_b_A_columns_1_4", (8, 8), slice(None), slice(0, 4))
    B1, half_B1 = block("appendix_b_B1_rows_2_8", (8, 2), slice(1, None), slice(None))
    B2, half_B2 = block("appendix_b_B2_rows_2_8", (8, 2), slice(1, None), slice(None))
    C1, half_C1 = block("appendix_b_C1_columns_1_4", (4, 8), slice(None), slice(0, 4))
    return PrintedRealization(A=A, B=np.hstack([B1, B2]), C=C1, half_A=half_A,
                              half_B=np.hstack([half_B1, half_B2]), half_C=half_C1)


def appendix_b() -> FigureData:
    """Appendix B by invariants: orders, D's legible entries, a state-transform fit, K_f = B₁.

    Much of Appendix B is lost in the OCR (columns 5–8 of A and C₁, a row of
    B₁ and B₂, a scrambled D), so what is compared is what survives:

    - the legible entries of D — D₁₁'s W₁(∞) = 0.04γ, D₁₂'s W₂ row C_gB_g/2000
      and D₂₁ = I — which every realization shares;
    - the legible A, B₁, B₂ and C₁ against a state transform of ours
      (:func:`cltr.thesis.state_transform.fit_state_transform`): the residual
      of the best transform found, in half units of the printed digits, and how
      many equations the 80 legible numbers give beyond the unknowns;
    - the thesis's own consistency: its H∞/CLTR K_f (section 4.5.4) equals its
      B₁ (rows 2–8) and its compensator's B_K, and the compensator's C_K is
      −K_c within a few per cent (``thesis_Ck_over_minus_Kc``): Appendix B's
      compensator is the H∞/CLTR one;
    - the first Markov parameter C_KB_K = −K_cB₁, whose eigenvalues every
      realization shares: from Appendix B's B_K and C_K, from section 4.5.4's
      K_c and K_f, and from our H∞/CLTR and DGKF compensators at the toolbox's
      level 1;
    - the largest entry of our H∞ compensator's A_K against the printed 2.48e10
      (not invariant, but the scale shows how close to the optimum each is), and
      ‖K_c‖ of our H∞/CLTR design, both at the toolbox's level 1: towards the
      optimum both grow without bound, so there they are not defined.
    """
    designs = lss_designs()
    P = lss_plant()
    Kc, Kf = (printed(LSS_SOURCE, key).values for key in ("cltr_Kc", "cltr_Kf"))
    B1 = printed(LSS_SOURCE, "appendix_b_B1_rows_2_8").values
    Bk = printed(LSS_SOURCE, "appendix_b_compensator_Bk").values
    lines = printed(LSS_SOURCE, "appendix_b_compensator_Ck").values
    Ck = np.hstack([lines[:2], lines[2:]])
    fit = fit_state_transform(P.A, np.hstack([P.B1, P.B2]), P.C1, _appendix_b_realization())
    cltr, hinf = designs.cltr.controller, designs.hinf.controller
    return FigureData(
        name="appendix_b", title="Appendix B: the augmented plant and the H∞ compensator",
        arrays={"order": floats([P.n, hinf.nstates]),
                "D12_W2_block": P.D12[2:],
                "D_legible": floats([P.D11[1, 1], *P.D12[2], P.D21[0, 0], P.D21[1, 1]]),
                "transform_residual": floats(fit.residual),
                "redundant_equations": floats(fit.equations - fit.unknowns),
                "thesis_Kf_minus_B1": floats(np.abs(Kf[1:] - B1).max()),
                "thesis_Bk_minus_Kf": floats(np.abs(Bk - Kf).max()),
                "thesis_Ck_over_minus_Kc": floats([(Ck / -Kc).min(), (Ck / -Kc).max()]),
                "printed_CkBk_eigenvalues": _markov_eigenvalues(Ck, Bk),
                "thesis_minus_KcKf_eigenvalues": _markov_eigenvalues(-Kc, Kf),
                "cltr_CkBk_eigenvalues": _markov_eigenvalues(cltr.C, cltr.B),
                "hinf_CkBk_eigenvalues": _markov_eigenvalues(hinf.C, hinf.B),
                "Ak_largest": floats(np.abs(hinf.A).max()),
                "cltr_Kc_norm_at_level_1": floats(np.linalg.norm(designs.cltr.Kc, 2))},
        # The residual is a least-squares optimum over B′'s lost row, which the
        # local search converges to about 1e-7 relative on every BLAS kernel.
        tolerances={"transform_residual": 1e-5})


def _riccati_rows(name: str, solution: RiccatiSolution) -> dict[str, float]:
    size = max(float(np.linalg.norm(solution.X, 2)), np.finfo(float).tiny)
    return {f"{name}: relative residual": solution.relative_residual,
            f"{name}: stabilizing (1 = yes)": float(solution.stabilizing),
            f"{name}: positive semidefinite (1 = yes)": float(
                solution.definiteness in ("positive definite", "positive semidefinite")),
            f"{name}: forward error / ‖X‖": solution.forward_error / size}


def balanced_direct_sigma(sys: ct.StateSpace, omega: np.ndarray = OMEGA_LSS) -> np.ndarray:
    """σ̄(G(jω)) by a direct solve (jωI − Ã)X = B̃ on the power-of-two balanced realization.

    Independent of python-control's evaluation; used to judge it
    (:func:`cltr.realization.balance_states`).
    """
    A, B, C = balance_states(sys.A, sys.B, sys.C)
    identity = np.eye(A.shape[0])
    return np.array([np.linalg.norm(C @ np.linalg.solve(1j * w * identity - A, B) + sys.D, 2)
                     for w in omega])


def _relative_gap(first: np.ndarray, second: np.ndarray) -> float:
    return float(np.max(np.abs(first - second) / np.maximum(second, np.finfo(float).tiny)))


def evaluation_agreement(sys: ct.StateSpace, omega: np.ndarray = OMEGA_LSS) -> float:
    """Max relative difference of σ̄(G(jω)) from python-control and from a balanced direct solve."""
    return _relative_gap(singular_values(sys, omega)[:, 0], balanced_direct_sigma(sys, omega))


def conditioning_report() -> FigureData:
    """Riccati residuals, eigenvector conditioning and frequency-response agreement of the designs.

    For each design: every Riccati solution's relative residual, whether it
    stabilizes and its definiteness margin; the condition number of the
    closed loop's eigenvector matrix (how far eigenvalue-based statements can
    be trusted); how far python-control's evaluation of the closed loop's own
    realization is from the curves the figures plot, which close the loop on
    the responses of G and K (``*_closed_loop_evaluation_error``); and how far
    those plotted curves are from a balanced direct solve of the closed loop,
    an independent third evaluation (``*_evaluation_agreement``). All of them
    are round-off measures, so they are diagnostics, checked against bounds by
    the page, and nothing of them is stored as reference data.
    """
    designs = lss_designs()
    diagnostics: dict[str, float] = {}
    diagnostics |= _riccati_rows("LQR", designs.lqg.lqr.riccati)
    diagnostics |= _riccati_rows("KBF", designs.lqg.kbf.riccati)
    diagnostics |= _riccati_rows("DGKF X∞", designs.hinf.X)
    diagnostics |= _riccati_rows("DGKF Y∞", designs.hinf.Y)
    diagnostics |= _riccati_rows("H∞/CLTR X", designs.cltr.state_feedback.X)
    for name in ("lqg", "hinf", "cltr"):
        S, T = designs.sensitivities(name)
        diagnostics[f"{name}_eigenvector_condition"] = float(np.linalg.cond(
            np.linalg.eig(T.A)[1]))
        plotted = [np.linalg.svd(response, compute_uv=False)[:, 0]
                   for response in designs.sensitivity_responses(name, OMEGA_LSS)]
        independent = [balanced_direct_sigma(S), balanced_direct_sigma(T)]
        diagnostics[f"{name}_closed_loop_evaluation_error"] = float(max(
            _relative_gap(singular_values(loop, OMEGA_LSS)[:, 0], reference)
            for loop, reference in zip((S, T), plotted, strict=True)))
        diagnostics[f"{name}_evaluation_agreement"] = float(max(
            _relative_gap(curve, reference)
            for curve, reference in zip(plotted, independent, strict=True)))
    diagnostics["cltr_recovery_evaluation_agreement"] = float(
        evaluation_agreement(designs.cltr.closed_loop))
    return FigureData(name="ch4_lss_conditioning", title="Section 4.5: conditioning of the designs",
                      arrays={}, diagnostics=diagnostics)


FIGURES: dict[str, Callable[[], FigureData]] = {
    "appendix_b": appendix_b,
    "ch4_lss_comparison": comparison_4_5_5,
    "ch4_lss_conditioning": conditioning_report,
    "ch4_lss_puzzle": lss_puzzle,
    "fig_4_26": weights_figure,
    "fig_4_27": lqg_target_loop,
    "fig_4_28": lqg_loops,
    "fig_4_29": lambda: _sensitivity("fig_4_29", "lqg", 0, "Fig. 4.29 Sensitivity function "
                                     "(LQG/LTR)"),
    "fig_4_30": lambda: _sensitivity("fig_4_30", "lqg", 1, "Fig. 4.30 Complementary sensitivity "
                                     "function (LQG/LTR)"),
    "fig_4_31": hinf_closed_loop,
    "fig_4_32": lambda: _sensitivity("fig_4_32", "hinf", 0, "Fig. 4.32 Sensitivity function "
                                     "and W₁⁻¹ (H∞)"),
    "fig_4_33": lambda: _sensitivity("fig_4_33", "hinf", 1, "Fig. 4.33 Complementary sensitivity "
                                     "function and W₂⁻¹ (H∞)"),
    "fig_4_34": cltr_closed_loops,
    "fig_4_35": lambda: _sensitivity("fig_4_35", "cltr", 0, "Fig. 4.35 Sensitivity function "
                                     "and W₁⁻¹ (H∞/CLTR)"),
    "fig_4_36": lambda: _sensitivity("fig_4_36", "cltr", 1, "Fig. 4.36 Complementary sensitivity "
                                     "function and W₂⁻¹ (H∞/CLTR)"),
}
