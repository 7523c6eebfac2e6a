"""Data behind section 4.3 (hydraulic actuator): Figs 4.12–4.22, Tables 4.1–4.3, section 4.3.5.

Three designs for G_o(s) = 9000/(s³ + 30s² + 700s + 1000):

- LQG/LTR on G_a = G_o/s in the realization of Table 4.1, with the weights
  that reproduce the printed gains: Q = I (H = I₄), ρ = 1/800, q = 10⁷. None
  of the three is printed; the spectral factorization of the printed K_c's
  return difference gives √800 on the integrator state
  (:func:`cltr.thesis.hydraulic_actuator.hydraulic_lqg_puzzle`), and with
  Q = I every entry of K_c comes out;
- H∞ (DGKF, :func:`cltr.hinf.hinf_dgkf`) with W₁ at the thesis's γ = 2 and W₂;
  D₁₂ = 0 for that problem, which DGKF cannot solve, so the smallest control
  weight used elsewhere in this book, W_KS = 10⁻³, is added;
- H∞/CLTR (:func:`cltr.recovery.hinf_cltr`) with the same W₁, W₂ and no
  control weight — both drawn at a recorded level 1 % above the optimum their
  γ searches bracket (``data/design_levels.yaml``) — and the thesis's own run
  (:func:`cltr.thesis.hydraulic_actuator.thesis_cltr_run`) on Table 4.2, whose
  gains reproduce the printed ones and which Figs 4.20–4.22 draw.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from functools import cache
from typing import NamedTuple

import control as ct
import numpy as np
from scipy.optimize import brentq

from cltr.comparison import compare_systems
from cltr.errors import RiccatiError
from cltr.generalized import GeneralizedPlant, augment
from cltr.hinf import hinf_dgkf
from cltr.lti import (
    bandwidth,
    crossing_frequencies,
    frequency_response,
    singular_values,
)
from cltr.ltr import lqg_ltr, lqr_loop_shaping
from cltr.norms import hinf_norm
from cltr.realization import balanced
from cltr.recovery import (
    hinf_cltr,
    observer_compensator,
    reached_level,
    recovery_error_system,
)
from cltr.state_feedback import hinf_state_feedback, solve_at, zhou_khargonekar_data
from cltr.thesis.design_levels import design_level
from cltr.thesis.figure_data import (
    ComparedDesigns,
    FigureData,
    closed_loop_sigma,
    floats,
    proved_bracket,
    siso_recovery,
)
from cltr.thesis.plants import (
    hydraulic_actuator,
    hydraulic_actuator_with_integrator,
    hydraulic_weights,
)
from cltr.thesis.printed import printed

__all__ = [
    "FIGURES",
    "HYDRAULIC_GAMMA",
    "HYDRAULIC_H",
    "HYDRAULIC_Q",
    "HYDRAULIC_RHO",
    "HYDRAULIC_WKS",
    "PRINTED_GAIN_SIGNS",
    "TABLE_4_2_GAMMA",
    "HydraulicDesigns",
    "PrintedGainRun",
    "ThesisCLTRRun",
    "cltr_closed_loops",
    "comparison_4_3_5",
    "hinf_closed_loop",
    "hydraulic_cltr_puzzle",
    "hydraulic_designs",
    "hydraulic_lqg_puzzle",
    "lqg_loops",
    "lqg_target_loop",
    "optimum_brackets",
    "printed_gain_run",
    "read_level",
    "table_4_1",
    "table_4_2",
    "table_4_3",
    "thesis_cltr_run",
    "thesis_table_4_2_plant",
    "thesis_table_4_3_controller",
    "toolbox_run_gain",
    "weights_figure",
]

SOURCE = "section_4_3_hydraulic"
#: The LQR weight Q = HᵀH = I that reproduces the printed K_c (with ρ = 1/800).
HYDRAULIC_H = np.eye(4)
HYDRAULIC_RHO = 1.0 / 800.0
#: R_w = q²BBᵀ with q = 10⁷ reproduces the printed K_f.
HYDRAULIC_Q = 1e7
#: The W₁ scaling γ the thesis settled on (section 4.3.3).
HYDRAULIC_GAMMA = 2.0
#: The W₁ scaling of Table 4.2 (the thesis's H∞/CLTR run), with C₁(1,3) = 5γ = 24 as corrected.
TABLE_4_2_GAMMA = float(printed(SOURCE, "table_4_2_C1").values[0, 2]) / 5.0
#: Control weight added for DGKF, which needs D₁₂ of full column rank.
HYDRAULIC_WKS = 1e-3
OMEGA_4_3 = np.logspace(-3, 4, 351)
GAMMA_TOL = 1e-4


@dataclass(frozen=True)
class ThesisCLTRRun:
    """The section-4.3.4 H∞/CLTR design as the thesis ran it, on Table 4.2's plant.

    ``gamma`` is the level read from the printed gain's scale
    (:func:`read_level`), ``eps`` the step-(4) ε, K_c the toolbox-run gain
    (:func:`toolbox_run_gain`) and K_f = B₁ = e₃; T_cs is (2.6.2-3), T_c the
    plant closed by K(s) = −K_c(sI − A + B₂K_c + K_fC₂)⁻¹K_f, ``recovery_error``
    ‖T_c − T_cs‖∞ (exactly zero: the recovery is perfect).
    """

    plant: GeneralizedPlant
    gamma: float
    eps: float
    Kc: np.ndarray
    Kf: np.ndarray
    controller: ct.StateSpace
    closed_loop: ct.StateSpace
    state_feedback_loop: ct.StateSpace
    recovery_error: float
    closed_loop_norm: float


@dataclass(frozen=True)
class HydraulicDesigns(ComparedDesigns):
    """The three section-4.3 designs and the loops they close with G_o, and the thesis's run."""

    thesis_cltr: ThesisCLTRRun

    def controller_of(self, name: str) -> ct.StateSpace:
        """The compensator of "lqg", "hinf", "cltr" (ours) or "thesis_cltr"."""
        if name == "thesis_cltr":
            return self.thesis_cltr.controller
        return super().controller_of(name)


@cache
def hydraulic_designs() -> HydraulicDesigns:
    """Compute the LQG/LTR, H∞ and H∞/CLTR designs of section 4.3 (once per process)."""
    Go = hydraulic_actuator()
    lqg = lqg_ltr(hydraulic_actuator_with_integrator(), HYDRAULIC_H, HYDRAULIC_RHO, q=HYDRAULIC_Q)
    integrator = ct.ss(ct.tf([1.0], [1.0, 0.0]))
    hinf = hinf_dgkf(_hinf_plant(), design_level("hydraulic_hinf"), balance=False)
    cltr = hinf_cltr(_cltr_plant(), design_level("hydraulic_cltr"), balance=False)
    return HydraulicDesigns(lqg=lqg, lqg_controller=integrator * lqg.controller, hinf=hinf,
                            cltr=cltr, plant=Go, thesis_cltr=thesis_cltr_run())


def _hinf_plant() -> GeneralizedPlant:
    W1, W2 = hydraulic_weights(HYDRAULIC_GAMMA)
    return augment(hydraulic_actuator(), ws=W1, wks=HYDRAULIC_WKS, wt=W2)


def _cltr_plant() -> GeneralizedPlant:
    W1, W2 = hydraulic_weights(HYDRAULIC_GAMMA)
    return augment(hydraulic_actuator(), ws=W1, wt=W2)


@cache
def optimum_brackets() -> dict[str, np.ndarray]:
    """The proved brackets [γ_lower, γ] of the searches behind the recorded design levels.

    Keyed ``hydraulic_hinf``, ``hydraulic_cltr`` and ``table_4_2_cltr``
    (``data/design_levels.yaml``): DGKF and H∞/CLTR on the plants of Figs 4.17–4.19
    and on Table 4.2's plant, each searched to ``GAMMA_TOL`` in the plant's units.
    For H∞/CLTR without a control weight the bracket is that of the ε-regularized
    state-feedback family of (2.6.2-1), ε ≥ 10⁻¹².
    """
    searches = {"hydraulic_hinf": hinf_dgkf(_hinf_plant(), tol=GAMMA_TOL, balance=False),
                "hydraulic_cltr": hinf_cltr(_cltr_plant(), tol=GAMMA_TOL, balance=False),
                "table_4_2_cltr": hinf_cltr(thesis_table_4_2_plant(), tol=GAMMA_TOL,
                                            balance=False)}
    return {name: proved_bracket(search) for name, search in searches.items()}


@cache
def thesis_cltr_run() -> ThesisCLTRRun:
    """The thesis's H∞/CLTR design of section 4.3.4, rebuilt by its own procedure.

    Table 4.2's plant, the level read from the printed K_c's scale, the ε of
    step (4), the toolbox-run gain and K_f = B₁ (:class:`ThesisCLTRRun`).
    """
    plant = thesis_table_4_2_plant()
    gamma, Kc, decade = printed_gain_run("cltr_Kc")
    Kf = plant.B1
    controller = observer_compensator(plant, Kc[None, :], Kf)
    closed = plant.closed_loop(controller)
    target_loop = plant.state_feedback_closed_loop(Kc[None, :])
    error = hinf_norm(recovery_error_system(plant, Kc[None, :], Kf)).norm
    return ThesisCLTRRun(plant=plant, gamma=gamma, eps=10.0**-decade, Kc=Kc, Kf=Kf,
                         controller=controller, closed_loop=closed,
                         state_feedback_loop=target_loop, recovery_error=error,
                         closed_loop_norm=reached_level(closed, target_loop, error))


def _magnitude(sys: ct.StateSpace) -> np.ndarray:
    return np.abs(frequency_response(sys, OMEGA_4_3)[:, 0, 0])


def _figure(name: str, title: str, arrays: dict[str, np.ndarray], **extra: dict
            ) -> FigureData:
    return FigureData(name=name, title=title, arrays={"omega": OMEGA_4_3, **arrays}, **extra)


def lqg_target_loop() -> FigureData:
    """Fig. 4.12: the state-feedback loop L(s) = K_c(sI − A)⁻¹B of G_a."""
    design = hydraulic_designs().lqg
    return _figure("fig_4_12", "Fig. 4.12 LQR loop transfer function",
                   {"L": _magnitude(design.target_loop),
                    "crossover": crossing_frequencies(design.target_loop, 1.0)})


def lqg_loops() -> FigureData:
    """Fig. 4.13: L(s), the recovered K(s)G_a(s) and max abs(KG − L)/abs(L) up to 10 rad/s.

    The maximum is refined off the grid (:func:`cltr.thesis.figure_data.siso_recovery`).
    """
    design = hydraulic_designs().lqg
    arrays, largest = siso_recovery(design, OMEGA_4_3, 10.0)
    return _figure("fig_4_13", "Fig. 4.13 Designed and recovered loop transfer functions",
                   arrays | {"max_relative_error_below_10": floats(largest)})


def _sensitivity_figure(name: str, design: str, which: int, title: str) -> FigureData:
    designs = hydraulic_designs()
    loops = designs.sensitivities(design)
    W1, W2 = hydraulic_weights(TABLE_4_2_GAMMA if design == "thesis_cltr" else HYDRAULIC_GAMMA)
    weight = (W1, W2)[which]
    value = np.abs(designs.sensitivity_responses(design, OMEGA_4_3)[which][:, 0, 0])
    arrays = {"value": value, "peak": floats(hinf_norm(loops[which]).norm)}
    if design != "lqg":
        arrays["inverse_weight"] = 1.0 / _magnitude(ct.ss(weight))
        arrays["weighted_peak"] = floats(hinf_norm(ct.ss(weight) * loops[which]).norm)
    if which == 1:
        arrays["bandwidth"] = floats(bandwidth(loops[1]))
    return _figure(name, title, arrays)


def weights_figure() -> FigureData:
    """Fig. 4.16: W₁ (γ = 2) and W₂."""
    W1, W2 = hydraulic_weights(HYDRAULIC_GAMMA)
    return _figure("fig_4_16", "Fig. 4.16 Weighting functions W₁ (γ = 2) and W₂",
                   {"W1": _magnitude(ct.ss(W1)), "W2": _magnitude(ct.ss(W2)),
                    "W2_unity_crossing": crossing_frequencies(ct.ss(W2), 1.0)})


def hinf_closed_loop() -> FigureData:
    """Fig. 4.17: the H∞ design's closed loop T(jω), its level and the optimum's bracket.

    The design is drawn at the recorded level (``data/design_levels.yaml``), 1 %
    above the bracket [γ_lower, γ] the search proves (``optimum_bracket``).
    """
    _, T = hydraulic_designs().sensitivities("hinf")
    arrays = {"T": _magnitude(T), "level": floats(hydraulic_designs().hinf.gamma),
              "optimum_bracket": optimum_brackets()["hydraulic_hinf"]}
    return _figure("fig_4_17", "Fig. 4.17 Closed-loop transfer function (H∞)", arrays)


def cltr_closed_loops() -> FigureData:
    """Fig. 4.20: σ̄ of the thesis's T_cs and its recovered T_c (w → z), with ‖T_c − T_cs‖∞."""
    design = hydraulic_designs().thesis_cltr
    arrays = {"T_cs": singular_values(design.state_feedback_loop, OMEGA_4_3)[:, 0],
              "T_c": closed_loop_sigma(design.plant, design.controller, OMEGA_4_3)[:, 0],
              "level": floats(design.gamma)}
    # T_c is closed by K(s) with K_c = 4.5·10⁸: its curve moved by 1.5e-7 between the BLAS
    # kernels (the smallest power of ten five times that is the tolerance).
    return _figure("fig_4_20", "Fig. 4.20 Designed and recovered closed-loop transfer "
                   "functions", arrays, tolerances={"T_c": 1e-6},
                   diagnostics={"recovery error ‖T_c − T_cs‖∞ / ‖T_cs‖∞":
                                design.recovery_error / design.closed_loop_norm})


def table_4_1() -> FigureData:
    """Table 4.1: the realization of G_a(s) (C as printed; A, B as the printed gains imply)."""
    Ga = hydraulic_actuator_with_integrator()
    comparison = compare_systems(Ga, ct.ss(ct.tf([9000.0], [1.0, 30.0, 700.0, 1000.0, 0.0])))
    return FigureData(name="table_4_1", title="Table 4.1 State-space matrices for G_a(s)",
                      arrays={"A": Ga.A.ravel(), "B": Ga.B.ravel(), "C": Ga.C.ravel()},
                      diagnostics={"relative response error against 9000/(s⁴+30s³+700s²+1000s)":
                                   comparison.response_error})


def thesis_table_4_2_plant() -> GeneralizedPlant:
    """Table 4.2's augmented plant as transcribed (with the corrections recorded).

    B₁, B₂ and the D blocks are lost in the OCR copy and are taken as the
    table's structure implies: B₁ = e₃ (the thesis's K_f = B₁ = [0 0 1 0 0]ᵀ),
    B₂ = e₁ (the companion row of G_o, as A_K = A − B₂K_c − K_fC₂ in Table 4.3
    confirms), D₁₁ = 0, D₁₂ = 0 (the zero middle row), D₂₁ = 1, D₂₂ = 0.
    """
    A = printed(SOURCE, "table_4_2_A").values
    C1 = printed(SOURCE, "table_4_2_C1").values
    C2 = printed(SOURCE, "table_4_2_C2").values.reshape(1, -1)
    return GeneralizedPlant(A=A, B1=np.eye(5)[:, [2]], B2=np.eye(5)[:, [0]], C1=C1, C2=C2,
                            D21=[[1.0]])


def thesis_table_4_3_controller() -> ct.StateSpace:
    """Table 4.3's compensator K(s) = C_K(sI − A_K)⁻¹B_K as transcribed."""
    return ct.ss(printed(SOURCE, "table_4_3_AK").values,
                 printed(SOURCE, "table_4_3_BK").values.reshape(-1, 1),
                 printed(SOURCE, "table_4_3_CK").values.reshape(1, -1), [[0.0]])


def _block(P: GeneralizedPlant, output: int, inputs: str) -> ct.StateSpace:
    """The SISO block of P.ss from w (first input) or u to output ``output`` of [z; y].

    On its balanced realization (:func:`cltr.realization.balanced`): the blocks of
    Table 4.2's plant keep all five states, and their DC gains and responses moved
    by up to 1e-6 between machines on the unbalanced one.
    """
    return balanced(P.ss[output, 0 if inputs == "w" else P.nw])


def table_4_2() -> FigureData:
    """Table 4.2 by invariants: each block of the thesis's plant against augment(G_o, W₁, W₂).

    The thesis's W₁ block turns out to be 240/(s + 0.001), which is γ·5/(s + 0.001)
    with γ = 48, not 2; the blocks are compared with that γ and the W₁ gain is
    reported.
    """
    thesis = thesis_table_4_2_plant()
    W1_thesis = _block(thesis, 0, "w")
    W1_gain = float(W1_thesis.dcgain()) * 0.001
    W1, W2 = hydraulic_weights(W1_gain / 5.0)
    ours = augment(hydraulic_actuator(), ws=W1, wks=0.0, wt=W2)
    arrays: dict[str, np.ndarray] = {"W1_numerator": floats(W1_gain),
                                     "augmented_poles": np.sort(np.linalg.eigvals(thesis.A).real)}
    diagnostics = {}
    for label, output, inputs in (("z1 ← w (W1)", 0, "w"), ("z1 ← u (−W1 G)", 0, "u"),
                                  ("z3 ← u (W2 G)", 2, "u"), ("y ← u (−G)", 3, "u"),
                                  ("y ← w", 3, "w")):
        comparison = compare_systems(_block(thesis, output, inputs), _block(ours, output, inputs),
                                     omega=OMEGA_4_3)
        diagnostics[f"{label}: relative response difference"] = comparison.response_error
    implied_W2 = (frequency_response(_block(thesis, 2, "u"), OMEGA_4_3)[:, 0, 0]
                  / frequency_response(hydraulic_actuator(), OMEGA_4_3)[:, 0, 0])
    arrays["W2_implied"] = np.abs(implied_W2)
    arrays["W2_relative_difference"] = floats(
        np.max(np.abs(implied_W2 / frequency_response(W2, OMEGA_4_3)[:, 0, 0] - 1.0)))
    return FigureData(name="table_4_2", title="Table 4.2 State-space matrices of the augmented "
                      "system, compared by invariants", arrays=arrays, diagnostics=diagnostics)


def table_4_3() -> FigureData:
    """Table 4.3 by invariants: the thesis's compensator on the thesis's plant, and ours.

    The thesis's K(s) is closed with the Table 4.2 plant, giving its level
    ‖T_zw‖∞; ``thesis_run_CK`` is C_K recomputed by the thesis's procedure
    (:func:`toolbox_run_gain` at the level :func:`read_level` reads from C_K's
    largest entry) and ``thesis_run_CK_excess`` its difference in half units of
    the printed digit; our H∞/CLTR design on the same (transcribed) plant, at the
    recorded level 1 % above the optimum (``ours_optimum_bracket``), has its
    compensator's poles, DC gain and norm listed beside the thesis's. Poles are
    stored as real parts (``*_poles``) and imaginary parts (``*_poles_imag``),
    sorted by real then imaginary part.
    """
    thesis_plant = thesis_table_4_2_plant()
    K_thesis = thesis_table_4_3_controller()
    ours = hinf_cltr(thesis_plant, design_level("table_4_2_cltr"), balance=False)
    arrays = {}
    for label, K in (("thesis", K_thesis), ("ours", ours.controller)):
        closed = thesis_plant.closed_loop(K)
        arrays[f"{label}_level"] = floats(hinf_norm(closed).norm)
        # Poles on the balanced realizations: K_c is 10⁸–10¹⁰ (cltr.realization.balanced).
        for key, roots in (("poles", balanced(K).poles()),
                           ("closed_loop_poles", balanced(closed).poles())):
            arrays[f"{label}_{key}"], arrays[f"{label}_{key}_imag"] = _sorted_roots(roots)
        arrays[f"{label}_Kc_norm"] = floats(np.abs(K.C).max())
    arrays["ours_Kf"] = ours.Kf.ravel()
    Kc_thesis = -K_thesis.C.ravel()
    rebuilt = observer_compensator(thesis_plant, Kc_thesis[None, :], thesis_plant.B1)
    arrays["thesis_rebuilt_level"] = floats(hinf_norm(thesis_plant.closed_loop(rebuilt)).norm)
    fixed = hinf_state_feedback(thesis_plant, gamma=float(arrays["thesis_level"][0]) * 1.001,
                                balance=False)
    arrays["Kc_at_thesis_level"] = fixed.Kc.ravel()
    rows = thesis_plant.A[0] - thesis_plant.B2[0, 0] * Kc_thesis
    diagnostics = {"max rel. difference of A_K row 1 and A row 1 − K_c (printed)":
                   float(np.max(np.abs(rows - K_thesis.A[0]) / np.abs(K_thesis.A[0])))}
    C_K = printed(SOURCE, "table_4_3_CK")
    arrays["thesis_run_CK"] = printed_gain_run("table_4_3_CK").gain
    arrays["thesis_run_CK_excess"] = np.abs(arrays["thesis_run_CK"] - C_K.values) / C_K.half_units
    arrays["ours_optimum_bracket"] = optimum_brackets()["table_4_2_cltr"]
    # The printed K(s) carries C_K ≈ 4·10⁸ and our K_c is 10¹⁰: the closed loops' level and
    # poles moved between the BLAS kernels by 1.3e-6 (thesis level), 6.1e-7 (thesis poles)
    # and 2.0e-7 (ours; roots as complex numbers, so the imaginary parts with the real);
    # each tolerance is the smallest power of ten five times that.
    return FigureData(name="table_4_3", title="Table 4.3 State-space matrices for K(s), "
                      "compared by invariants", arrays=arrays, diagnostics=diagnostics,
                      tolerances={"thesis_level": 1e-5, "thesis_closed_loop_poles": 1e-5,
                                  "thesis_closed_loop_poles_imag": 1e-5,
                                  "ours_closed_loop_poles": 1e-6,
                                  "ours_closed_loop_poles_imag": 1e-6})


def _sorted_roots(roots: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Real and imaginary parts of ``roots``, sorted by real part, then imaginary part."""
    roots = np.asarray(roots, dtype=complex)
    order = np.lexsort((roots.imag, roots.real))
    return roots.real[order], roots.imag[order]


def comparison_4_3_5() -> FigureData:
    """Section 4.3.5: closed-loop bandwidths and compensator orders of the designs.

    ``orders`` lists LQG/LTR (with its integrator), DGKF, our H∞/CLTR design and
    the thesis's H∞/CLTR run, in that order.
    """
    designs = hydraulic_designs()
    arrays = {}
    for name in ("lqg", "hinf", "cltr", "thesis_cltr"):
        _, T = designs.sensitivities(name)
        arrays[f"{name}_bandwidth"] = floats(bandwidth(T))
        arrays[f"{name}_T_at_30"] = floats(np.abs(frequency_response(T, [30.0])[0, 0, 0]))
    orders = [designs.lqg_controller.nstates, designs.hinf.controller.nstates,
              designs.cltr.controller.nstates, designs.thesis_cltr.controller.nstates]
    arrays["orders"] = floats(orders)
    arrays["common_order"] = floats(orders[0] if len(set(orders)) == 1 else np.nan)
    for name in ("hinf", "cltr"):
        arrays[f"{name}_optimum_bracket"] = optimum_brackets()[f"hydraulic_{name}"]
    return FigureData(name="ch4_hydraulic_comparison", title="Section 4.3.5 Comparison between "
                      "the designs", arrays=arrays)


def hydraulic_lqg_puzzle() -> FigureData:
    """The weights behind the printed LQG/LTR K_c: spectral factorization, then Q = I.

    For an LQR gain, the Kalman equality makes
    det(sI − A + BK_c)·det(−sI − A + BK_c) − d(s)d(−s) = h(s)h(−s)/ρ with
    h(s)h(−s) = Bᵀadj(−sI − Aᵀ)Q adj(sI − A)B; for a rank-one Q = HᵀH its
    stable factor gives H/√ρ in the realization's coordinates
    (``H_over_sqrt_rho``: √800 on the integrator state and 0.50, 0.73, 0.015 on
    the others, which a rank-one Q does not explain). ``Kc`` is the design's
    gain, with Q = I and ρ = 1/800, and ``Kc_excess`` its difference from the
    printed K_c in half units of the printed digit; ``Kc_excess_rank_one`` is
    the same for H = [1 0 0 0], the earlier reading, which misses the three
    small entries.
    """
    Ga = hydraulic_actuator_with_integrator()
    Kc = printed(SOURCE, "lqg_Kc").values
    closed = np.poly(Ga.A - Ga.B @ Kc[None, :])
    open_loop = np.poly(Ga.A)
    difference = np.polysub(_times_mirror(closed), _times_mirror(open_loop))
    difference[np.abs(difference) < 1e-9 * np.abs(difference).max()] = 0.0
    roots = np.roots(np.trim_zeros(difference, "f"))
    stable = np.sort_complex(roots[roots.real < 0])
    h = np.sqrt(abs(np.trim_zeros(difference, "f")[0])) * np.real(np.poly(stable))
    coordinates = np.eye(4)
    coordinates[0] = np.poly(Ga.A[1:, 1:])     # x_i = [s³ + 30s² + 700s + 1000]·u/(s·den)
    H_over_sqrt_rho = h @ np.linalg.inv(coordinates)
    return FigureData(name="ch4_hydraulic_puzzle", title="Section 4.3.2: the H and ρ behind the "
                      "printed LQG/LTR gains",
                      arrays={"h_roots_real": stable.real, "h_roots_imag": stable.imag,
                              "H_over_sqrt_rho": H_over_sqrt_rho,
                              "Kc": hydraulic_designs().lqg.Kc.ravel(),
                              "Kc_excess": np.abs(hydraulic_designs().lqg.Kc.ravel() - Kc)
                              / printed(SOURCE, "lqg_Kc").half_units,
                              "Kc_excess_rank_one": np.abs(lqr_loop_shaping(
                                  Ga, np.eye(4)[:1], HYDRAULIC_RHO).Kc.ravel() - Kc)
                              / printed(SOURCE, "lqg_Kc").half_units,
                              "printed_loop_relative_difference": floats(np.max(
                                  np.abs(_magnitude(ct.ss(Ga.A, Ga.B, Kc[None, :], 0.0))
                                         / _magnitude(hydraulic_designs().lqg.target_loop)
                                         - 1.0))),
                              "Kf": hydraulic_designs().lqg.Kf.ravel()},
                      tolerances={"Kc": 1e-6})


def hydraulic_cltr_puzzle() -> FigureData:
    """The printed H∞/CLTR gains of section 4.3.4 and Table 4.3 by the thesis's own procedure.

    The recipe, on Table 4.2's plant (with its recorded correction, W₁ =
    24/(s + .001)): Q = I, ε by step (4) of section 2.6.2 — decades from ε = 1
    down, the first with X > 0 (``eps_decade``) — and the toolbox-run gain
    K_c = (1/ε)B_HᵀX (:func:`toolbox_run_gain`). The level γ is not printed:
    step (5) asks for γ below the specified level (the toolbox's 1), and γ is
    read from the gain's largest entry (:func:`read_level`, ``*_gamma``). The
    realization is fixed by the table, so the other four entries are then
    compared entry by entry, in half units of their printed digit
    (``*_excess``). ``*_excess_half_gain`` repeats the comparison with the
    printed (2.6.2-2), ½(1/ε)B_HᵀX, at its own read level: the factor is decided
    by the direction of the gain, not by its scale. ``*_excess_spread`` is the
    largest excess over the four entries on 40 plants whose Table 4.2 entries
    are moved uniformly within half a unit of their printed digit (5th, 50th,
    95th percentiles), the spread the printed inputs' rounding causes.
    """
    plant = thesis_table_4_2_plant()
    arrays: dict[str, np.ndarray] = {"eps_decade": floats(toolbox_run_gain(plant, 1.0)[1])}
    for name, key in (("printed", "cltr_Kc"), ("table_4_3", "table_4_3_CK")):
        value, sign = printed(SOURCE, key), PRINTED_GAIN_SIGNS[key]
        for suffix, factor in (("", 1.0), ("_half_gain", 0.5)):
            run = printed_gain_run(key, factor)
            arrays[f"{name}_gamma{suffix}"] = floats(run.gamma)
            arrays[f"{name}_excess{suffix}"] = np.abs(run.gain - value.values) / value.half_units
            if factor == 1.0:
                arrays[f"{name}_gain"] = run.gain
        T = plant.state_feedback_closed_loop(sign * value.values[None, :])
        arrays[f"{name}_state_feedback_level"] = floats(hinf_norm(T).norm)
        arrays[f"{name}_excess_spread"] = np.percentile(
            _rounding_excess(plant, value, sign), [5.0, 50.0, 95.0])
    return FigureData(name="ch4_hydraulic_cltr_puzzle", title="Section 4.3.4: the printed H∞/CLTR "
                      "gains by the thesis's procedure", arrays=arrays)


def toolbox_run_gain(plant: GeneralizedPlant, level: float) -> tuple[np.ndarray, int]:
    """K_c = (1/ε)B_HᵀX at ``level`` with Q = I and ε from step (4): the first decade with X > 0.

    Twice the gain (2.6.2-2) prints for D₁₂ = 0, K_c = (1/2ε)ΦᵀΦB_HᵀX: both
    printed gains of this example have the direction of this one to their
    printed digits and the printed formula's does not (``*_excess_half_gain``
    of :func:`hydraulic_cltr_puzzle`). Returns the gain and k of ε = 10⁻ᵏ.

    Raises
    ------
    RiccatiError
        If no decade from ε = 1 to 10⁻¹⁴ gives a verified X > 0.
    """
    data = zhou_khargonekar_data(plant, level)
    for k in range(15):
        try:
            Kc, _ = solve_at(plant, data, 10.0**-k, np.eye(plant.n))
        except RiccatiError:
            continue
        return 2.0 * Kc.ravel(), k
    raise RiccatiError(f"step (4) found no verified X > 0 of (2.6.2-1) at γ = {level} for "
                       "ε = 1 … 1e-14 (a solver failure is not a proof that none exists)")


#: How each printed H∞/CLTR gain of section 4.3 relates to K_c (Table 4.3 prints C_K = −K_c).
PRINTED_GAIN_SIGNS = {"cltr_Kc": 1.0, "table_4_3_CK": -1.0}


class PrintedGainRun(NamedTuple):
    """A printed gain recomputed on Table 4.2: the level read, the gain as printed, ε = 10⁻ᵏ."""

    gamma: float
    gain: np.ndarray
    decade: int


@cache
def printed_gain_run(key: str, factor: float = 1.0) -> PrintedGainRun:
    """The thesis's run behind the printed gain ``key`` of section 4.3, on Table 4.2's plant.

    γ is :func:`read_level` from the gain's largest entry, the gain ``factor`` ×
    :func:`toolbox_run_gain` there, in the printed sign (C_K = −K_c for Table 4.3).
    Computed once per process: the run, Table 4.3 and the puzzle all use it.
    """
    plant = thesis_table_4_2_plant()
    sign = PRINTED_GAIN_SIGNS[key]
    gamma = read_level(plant, sign * printed(SOURCE, key).values[-1], factor)
    gain, decade = toolbox_run_gain(plant, gamma)
    return PrintedGainRun(gamma=gamma, gain=sign * factor * gain, decade=decade)


def read_level(plant: GeneralizedPlant, largest_entry: float, factor: float = 1.0) -> float:
    """The γ near 1 at which ``factor`` × the toolbox-run gain's last entry is ``largest_entry``.

    The step-(4) ε is 10⁻⁴ from γ ≈ 0.9991 to beyond 1.01, and near γ = 1 the
    gain's scale grows by about a factor of two per 10⁻⁴ of γ, so a printed
    gain's largest entry fixes γ to about six digits. Brent's method on
    [0.9992, 1.0005].
    """
    def mismatch(level: float) -> float:
        return float(np.log(largest_entry / (factor * toolbox_run_gain(plant, level)[0][-1])))
    return float(brentq(mismatch, 0.9992, 1.0005, xtol=1e-13))


def _rounding_excess(plant: GeneralizedPlant, value: object, sign: float,
                     trials: int = 40) -> np.ndarray:
    """The recipe's largest excess (entries 1–4) on plants moved within Table 4.2's rounding."""
    rng = np.random.default_rng(0)
    A, C1, C2 = (printed(SOURCE, key) for key in ("table_4_2_A", "table_4_2_C1", "table_4_2_C2"))

    def moved(table: object) -> np.ndarray:
        shape = np.shape(table.text)
        step = table.half_units.reshape(shape) * rng.uniform(-1.0, 1.0, shape)
        return table.values.reshape(shape) + step * (table.values.reshape(shape) != 0)
    excess = []
    for _ in range(trials):
        moved_plant = GeneralizedPlant(A=moved(A), B1=plant.B1, B2=plant.B2, C1=moved(C1),
                                       C2=moved(C2).reshape(1, -1), D21=plant.D21)
        gamma = read_level(moved_plant, sign * value.values[-1])
        gain = toolbox_run_gain(moved_plant, gamma)[0]
        excess.append(float(np.max(np.abs(sign * gain - value.values)[:-1]
                                   / value.half_units[:-1])))
    return np.array(excess)


def _times_mirror(p: np.ndarray) -> np.ndarray:
    """Coefficients of p(s)p(−s)."""
    degree = len(p) - 1
    return np.polymul(p, p * (-1.0) ** (degree - np.arange(degree + 1)))


def _lqg_s() -> FigureData:
    return _sensitivity_figure("fig_4_14", "lqg", 0, "Fig. 4.14 Sensitivity function (LQG/LTR)")


def _lqg_t() -> FigureData:
    return _sensitivity_figure("fig_4_15", "lqg", 1,
                               "Fig. 4.15 Complementary sensitivity function (LQG/LTR)")


def _hinf_s() -> FigureData:
    return _sensitivity_figure("fig_4_18", "hinf", 0, "Fig. 4.18 Sensitivity function and W₁⁻¹")


def _hinf_t() -> FigureData:
    return _sensitivity_figure("fig_4_19", "hinf", 1,
                               "Fig. 4.19 Complementary sensitivity function and W₂⁻¹")


def _cltr_s() -> FigureData:
    return _sensitivity_figure("fig_4_21", "thesis_cltr", 0,
                               "Fig. 4.21 Sensitivity function and W₁⁻¹ (H∞/CLTR)")


def _cltr_t() -> FigureData:
    return _sensitivity_figure("fig_4_22", "thesis_cltr", 1,
                               "Fig. 4.22 Complementary sensitivity function and W₂⁻¹ (H∞/CLTR)")


FIGURES: dict[str, Callable[[], FigureData]] = {
    "ch4_hydraulic_comparison": comparison_4_3_5,
    "ch4_hydraulic_cltr_puzzle": hydraulic_cltr_puzzle,
    "ch4_hydraulic_puzzle": hydraulic_lqg_puzzle,
    "fig_4_12": lqg_target_loop,
    "fig_4_13": lqg_loops,
    "fig_4_14": _lqg_s,
    "fig_4_15": _lqg_t,
    "fig_4_16": weights_figure,
    "fig_4_17": hinf_closed_loop,
    "fig_4_18": _hinf_s,
    "fig_4_19": _hinf_t,
    "fig_4_20": cltr_closed_loops,
    "fig_4_21": _cltr_s,
    "fig_4_22": _cltr_t,
    "table_4_1": table_4_1,
    "table_4_2": table_4_2,
    "table_4_3": table_4_3,
}
