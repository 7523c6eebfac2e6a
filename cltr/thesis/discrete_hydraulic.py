"""Data behind section 4.4 (hydraulic actuator, discrete H∞/CLTR): Figs 4.23–4.25, Tables 4.4–4.5.

The plant is the ZOH of G_o(s) = 9000/(s³ + 30s² + 700s + 1000) at
T = 0.01 s, the period of the toolbox demo ``actdemo.m`` that section 4.4
follows (the thesis does not print it), in controller-canonical form. The design is
:func:`cltr.discrete.discrete_hinf_cltr`: w-plane plant (α = T/2) and, as
Table 4.4 shows (:func:`w_plane_plant`), the demo's weights
W₁ = 1.5(1 + s/30)²/(0.01(1 + s)²) and W₃ = (1 + s/10)/(3.16(1 + s/300)) as
w-plane weights — not those of section 4.3 that the text names — H∞/CLTR at its
optimal level with K_f = B₁, the controller mapped back to z.
"""

from __future__ import annotations

from collections.abc import Callable
from functools import cache

import control as ct
import numpy as np

from cltr.bilinear import w_to_z, z_to_w
from cltr.comparison import compare_systems
from cltr.discrete import DiscreteHinfCLTRDesign, discrete_hinf_cltr
from cltr.generalized import GeneralizedPlant, augment
from cltr.lti import frequency_response, loop_sensitivities, singular_values
from cltr.norms import hinf_norm
from cltr.recovery import observer_compensator
from cltr.state_feedback import hinf_state_feedback, solve_at, zhou_khargonekar_data
from cltr.thesis.design_levels import design_level
from cltr.thesis.figure_data import FigureData, floats, proved_bracket, root_arrays
from cltr.thesis.hydraulic_actuator import GAMMA_TOL, HYDRAULIC_GAMMA
from cltr.thesis.plants import (
    hydraulic_actuator,
    hydraulic_weights,
    toolbox_actuator_weights,
    zoh_companion,
)
from cltr.thesis.printed import compare_printed, one_digit_misreadings, printed

__all__ = [
    "DISCRETE_HYDRAULIC_PERIOD",
    "FIGURES",
    "ROUNDING_TRIALS",
    "SMALL_EPS",
    "TABLE_4_4_KEYS",
    "discrete_hydraulic_actuator",
    "discrete_hydraulic_design",
    "implied_sampling_period",
    "optimum_bracket",
    "recovered_controller",
    "small_eps_gain",
    "table_4_4",
    "table_4_5",
    "text_weights_w_plane_plant",
    "thesis_table_4_4_plant",
    "thesis_table_4_5_controller",
    "w_plane_plant",
]

SOURCE = "section_4_4_discrete_hydraulic"
#: The sampling period in s, 0.01 s as in the toolbox's digital actuator demo ``actdemo.m``
#: ("c2d(a,b,0.01)"), which section 4.4 follows (the printed denominator's constant
#: term e^(−30T) = .741 implies the same, 0.00999 s).
DISCRETE_HYDRAULIC_PERIOD = 0.01
#: Frequencies up to the Nyquist frequency π/T (rad/s).
OMEGA_4_4 = np.logspace(-3, np.log10(np.pi / DISCRETE_HYDRAULIC_PERIOD), 301)


def implied_sampling_period() -> float:
    """T from the printed denominator's constant term: −a₀ = Π e^(p_i T) = e^(−30T)."""
    constant = -printed(SOURCE, "Go_denominator").values[-1]
    pole_sum = float(np.sum(hydraulic_actuator().poles().real))
    return float(np.log(constant) / pole_sum)


def discrete_hydraulic_actuator() -> ct.StateSpace:
    """G_o(z): ZOH of the section-4.3 actuator at T = 0.01 s, controller-canonical."""
    return zoh_companion(ct.tf(hydraulic_actuator()), DISCRETE_HYDRAULIC_PERIOD)


def w_plane_plant() -> GeneralizedPlant:
    """The w-plane augmented plant of Table 4.4: the ZOH plant in w, the toolbox demo's weights.

    Section 4.4 says it uses the weights of section 4.3, but Table 4.4 is built
    with those of ``actdemo.m`` (:func:`cltr.thesis.plants.toolbox_actuator_weights`,
    Gam = 1.5): its D₁₁ = 1/6 is W₁(∞) = Gam/9, its six states are three of the
    plant, two of the biproper W₁ and one of W₃ (:func:`table_4_4`).
    """
    W1, W3 = toolbox_actuator_weights()
    return augment(z_to_w(discrete_hydraulic_actuator(), DISCRETE_HYDRAULIC_PERIOD / 2.0),
                   ws=W1, wt=W3)


def text_weights_w_plane_plant() -> GeneralizedPlant:
    """The w-plane plant with the weights section 4.4's text names: section 4.3's, γ = 2.

    W₁ = 2·5/(s + .001), W₂ = 9.5(s + 10)/(s + 300); chapter 5 compares its
    routes on this problem (Table 4.4 itself uses the toolbox demo's weights,
    :func:`w_plane_plant`).
    """
    W1, W2 = hydraulic_weights(HYDRAULIC_GAMMA)
    return augment(z_to_w(discrete_hydraulic_actuator(), DISCRETE_HYDRAULIC_PERIOD / 2.0),
                   ws=W1, wt=W2)


@cache
def discrete_hydraulic_design() -> DiscreteHinfCLTRDesign:
    """The section-4.4 design on Table 4.4's weights at its recorded w-plane level.

    The level is 1 % above the optimum that
    :func:`cltr.thesis.discrete_hydraulic.optimum_bracket` brackets
    (``data/design_levels.yaml``), so that the figures do not depend on where the
    γ search happened to stop.
    """
    W1, W3 = toolbox_actuator_weights()
    return discrete_hinf_cltr(discrete_hydraulic_actuator(), ws=W1, wt=W3,
                              gamma=design_level("discrete_hydraulic_cltr"), balance=False)


@cache
def optimum_bracket() -> np.ndarray:
    """The proved bracket [γ_lower, γ] of the w-plane H∞/CLTR search on Table 4.4's weights.

    Searched to ``GAMMA_TOL``; for this plant without a control weight it brackets
    the ε-regularized state-feedback family of (2.6.2-1), ε ≥ 10⁻¹².
    """
    W1, W3 = toolbox_actuator_weights()
    return proved_bracket(discrete_hinf_cltr(discrete_hydraulic_actuator(), ws=W1, wt=W3,
                                             tol=GAMMA_TOL, balance=False).w_plane)


def _discrete_weight(weight: ct.TransferFunction) -> ct.StateSpace:
    design = discrete_hydraulic_design()
    return w_to_z(ct.ss(weight), design.alpha, DISCRETE_HYDRAULIC_PERIOD)


def _magnitude(sys: ct.StateSpace) -> np.ndarray:
    return np.abs(frequency_response(sys, OMEGA_4_4)[:, 0, 0])


def discrete_closed_loops() -> FigureData:
    """Fig. 4.23: σ̄ of the designed T_cs(z) and the recovered T_c(z), with ‖T_c − T_cs‖∞."""
    design = discrete_hydraulic_design()
    arrays = {"omega": OMEGA_4_4,
              "T_cs": singular_values(design.state_feedback_loop, OMEGA_4_4)[:, 0],
              "T_c": singular_values(design.closed_loop, OMEGA_4_4)[:, 0],
              "level": floats(design.w_plane.gamma),
              "optimum_bracket": optimum_bracket()}
    return FigureData(name="fig_4_23", title="Fig. 4.23 Designed and recovered closed-loop "
                      "transfer function (discrete H∞/CLTR)", arrays=arrays,
                      diagnostics={"recovery error ‖T_c − T_cs‖∞": design.recovery_error,
                                   "recovery error ‖T_c − T_cs‖∞ / ‖T_cs‖∞":
                                   design.recovery_error / design.state_feedback_norm})


def _sensitivity(name: str, which: int, title: str) -> FigureData:
    design = discrete_hydraulic_design()
    loops = loop_sensitivities(discrete_hydraulic_actuator(), design.controller)
    weight = _discrete_weight(toolbox_actuator_weights()[which])
    arrays = {"omega": OMEGA_4_4, "value": _magnitude(loops[which]),
              "inverse_weight": 1.0 / _magnitude(weight),
              "weighted_peak": floats(hinf_norm(weight * loops[which]).norm)}
    return FigureData(name=name, title=title, arrays=arrays)


def thesis_table_4_4_plant(as_printed: bool = False) -> GeneralizedPlant:
    """Table 4.4's w-plane augmented plant as transcribed, with its recorded corrections.

    ``as_printed`` undoes the two sign corrections of A (A(4,1), A(5,5)) to show
    what the identities of :func:`table_4_4` say about the table as the OCR reads it.
    """
    tables = {key: printed(SOURCE, f"table_4_4_{key}").values.copy() for key in TABLE_4_4_KEYS}
    if as_printed:
        A = tables["A"]
        A[3, 0], A[4, 4] = -A[3, 0], -A[4, 4]
    return _table_4_4_plant(tables)


#: The blocks of Table 4.4 as ``data/thesis/`` keys ``table_4_4_<key>``.
TABLE_4_4_KEYS = ("A", "B1", "B2", "C1", "C2", "D")


def _table_4_4_plant(tables: dict[str, np.ndarray]) -> GeneralizedPlant:
    """The generalized plant of Table 4.4's blocks (A, B1, B2, C1, C2 and the 3 × 2 D)."""
    D = tables["D"]
    return GeneralizedPlant(A=tables["A"], B1=tables["B1"].reshape(-1, 1),
                            B2=tables["B2"].reshape(-1, 1), C1=tables["C1"],
                            C2=tables["C2"].reshape(1, -1), D11=D[:2, :1], D12=D[:2, 1:],
                            D21=D[2:, :1], D22=D[2:, 1:])


#: ε of the small-ε limit of (2.6.2-1)/(2.6.2-2) on Table 4.4 at γ = 1 (from there to
#: ε = 10⁻¹⁰ no entry of the gain moves by more than 1.1·10⁻⁶ of itself).
SMALL_EPS = 1e-8
#: How many plants moved within Table 4.4's rounding measure the spread of the gain.
ROUNDING_TRIALS = 40


def small_eps_gain(plant: GeneralizedPlant) -> np.ndarray:
    """K_c of (2.6.2-2) as printed, at the toolbox level γ = 1, Q = I, ε = ``SMALL_EPS``."""
    gain, _ = solve_at(plant, zhou_khargonekar_data(plant, 1.0), SMALL_EPS, np.eye(plant.n))
    return gain.ravel()


def _rounding_spread(measure: Callable[[GeneralizedPlant], np.ndarray]) -> np.ndarray:
    """The 5th and 95th percentiles of ``measure`` over Table 4.4's rounding.

    ``measure`` is evaluated on ``ROUNDING_TRIALS`` plants whose nonzero Table 4.4
    entries (as corrected) are moved uniformly within their half units (seed 0).
    """
    rng = np.random.default_rng(0)
    tables = {key: printed(SOURCE, f"table_4_4_{key}") for key in TABLE_4_4_KEYS}
    samples = []
    for _ in range(ROUNDING_TRIALS):
        moved = {}
        for key, table in tables.items():
            shape = np.shape(table.text)
            values = table.values.reshape(shape)
            step = table.half_units.reshape(shape) * rng.uniform(-1.0, 1.0, shape)
            moved[key] = values + step * (values != 0)
        samples.append(measure(_table_4_4_plant(moved)))
    return np.percentile(np.array(samples), [5.0, 95.0], axis=0)


def recovered_controller(plant: GeneralizedPlant) -> ct.StateSpace:
    """K(z) of the recovered 4.4 design: the small-ε K_c with K_f = B₁, mapped w → z (α = T/2)."""
    compensator = observer_compensator(plant, small_eps_gain(plant)[None, :], plant.B1)
    return w_to_z(compensator, DISCRETE_HYDRAULIC_PERIOD / 2.0)


def thesis_table_4_5_controller() -> ct.StateSpace:
    """Table 4.5's K(z) as transcribed (T = 0.01 s)."""
    return ct.ss(printed(SOURCE, "table_4_5_A").values,
                 printed(SOURCE, "table_4_5_B").values[:, None],
                 printed(SOURCE, "table_4_5_C").values[None, :],
                 printed(SOURCE, "table_4_5_D").values.reshape(1, 1), DISCRETE_HYDRAULIC_PERIOD)


def table_4_4() -> FigureData:
    """Table 4.4 by invariants, the identities that test its transcription, and the printed K_c.

    - ``D`` (ours) and ``printed_D``: realization-invariant (D₁₁ = W₁(∞),
      D₁₂ = [−W₁(∞)D_G; W₃(∞)D_G], D₂₂ = −D_G);
    - ``block_errors``: the relative response difference of each block of the
      printed plant from ours, in the order z₁ ← w, z₁ ← u, z₂ ← u, y ← u, y ← w;
    - ``markov_y_w``: max over k of abs(C₂AᵏB₁)/(‖C₂‖‖Aᵏ‖‖B₁‖), k = 0 … 5 — zero
      exactly, since w reaches y only through D₂₁ = 1 — for the table as printed
      (``_as_printed``, the recorded sign corrections undone) and as corrected;
    - ``pole_distance``: the largest distance of an eigenvalue of A from the
      plant's w-plane poles and the weights' poles, as printed and as corrected;
    - ``z1_u_rounding``: z₁ ← u again after moving B₂(1) = 17.890 to 17.8904,
      inside its half unit — that block is ill-conditioned in the printed digits;
    - the printed K_c on the corrected plant: the largest real part of
      A − B₂K_c's eigenvalues, and the same with the sign of its fourth entry
      (.099) flipped, with the level it then reaches;
    - ``small_eps_Kc``: the thesis's own step 1 on the corrected table, (2.6.2-1) and
      (2.6.2-2) as printed at the toolbox level γ = 1 with Q = I, ε in its small-ε
      limit (:func:`small_eps_gain`); ``small_eps_Kc_excess`` its signed difference
      from the printed K_c in half units of the printed digit, and
      ``small_eps_Kc_excess_spread`` the 5th and 95th percentiles of that excess on
      ``ROUNDING_TRIALS`` plants whose nonzero Table 4.4 entries are moved within
      their half units;
      ``small_eps_Kc_closed_loop_max_real`` and, for the gain rounded to the printed
      digits, ``rounded_Kc_closed_loop_max_real``;
    - ``step4_eps`` and ``step4_gain_ratio``: the ε step (4)'s decade rule picks
      (the largest of 1, 10⁻¹, … with X > 0) and ‖K_c‖ there over the small-ε gain's.
    """
    ours = w_plane_plant()
    thesis = thesis_table_4_4_plant()
    printed_plant = thesis_table_4_4_plant(as_printed=True)
    Kc = printed(SOURCE, "Kc").values[None, :]
    flipped = Kc * np.array([[1.0, 1.0, 1.0, -1.0, 1.0, 1.0]])
    moved = GeneralizedPlant(A=thesis.A, B1=thesis.B1, B2=thesis.B2 + np.eye(6)[:, :1] * 4e-4,
                             C1=thesis.C1, C2=thesis.C2, D11=thesis.D11, D12=thesis.D12,
                             D21=thesis.D21, D22=thesis.D22)
    targets = np.concatenate([z_to_w(discrete_hydraulic_actuator(),
                                     DISCRETE_HYDRAULIC_PERIOD / 2.0).poles(),
                              [-1.0, -1.0, -300.0]])
    Kc_printed = printed(SOURCE, "Kc")
    limit = small_eps_gain(thesis)
    rounded = np.round(limit / (2.0 * Kc_printed.half_units)) * 2.0 * Kc_printed.half_units
    step4 = hinf_state_feedback(thesis, 1.0, balance=False)

    def max_real(gain: np.ndarray) -> np.ndarray:
        return floats(np.max(np.linalg.eigvals(thesis.A - thesis.B2 @ gain.reshape(1, -1)).real))
    arrays = {"order": floats([ours.n, thesis.n]),
              "D": ours.ss.D, "printed_D": thesis.ss.D,
              "block_errors": floats([_block_error(thesis, ours, block) for block in BLOCKS]),
              "block_errors_as_printed": floats([_block_error(printed_plant, ours, block)
                                                 for block in BLOCKS]),
              "z1_u_rounding": floats(_block_error(moved, ours, BLOCKS[1])),
              "markov_y_w": floats(_markov_y_w(thesis)),
              "markov_y_w_as_printed": floats(_markov_y_w(printed_plant)),
              "pole_distance": floats(_pole_distance(thesis.A, targets)),
              "pole_distance_as_printed": floats(_pole_distance(printed_plant.A, targets)),
              **root_arrays("poles", np.linalg.eigvals(ours.A)),
              **root_arrays("printed_poles", np.linalg.eigvals(thesis.A)),
              "printed_Kc_closed_loop_max_real": floats(np.max(np.linalg.eigvals(
                  thesis.A - thesis.B2 @ Kc).real)),
              "flipped_Kc_closed_loop_max_real": floats(np.max(np.linalg.eigvals(
                  thesis.A - thesis.B2 @ flipped).real)),
              "flipped_Kc_level": floats(hinf_norm(thesis.state_feedback_closed_loop(
                  flipped)).norm),
              "small_eps_Kc": limit,
              "small_eps_Kc_excess": (limit - Kc_printed.values) / Kc_printed.half_units,
              "small_eps_Kc_excess_spread": _rounding_spread(
                  lambda plant: (small_eps_gain(plant) - Kc_printed.values)
                  / Kc_printed.half_units),
              "small_eps_Kc_closed_loop_max_real": max_real(limit),
              "rounded_Kc_closed_loop_max_real": max_real(rounded),
              "step4_eps": floats(step4.eps),
              "step4_gain_ratio": floats(np.linalg.norm(step4.Kc) / np.linalg.norm(limit)),
              "Kf": discrete_hydraulic_design().w_plane.Kf.ravel(),
              "Kc_norm": floats(np.linalg.norm(discrete_hydraulic_design().w_plane.Kc))}
    # W₁ = Gam(1 + s/30)²/(0.01(1 + s)²) puts a double pole at w = −1: round-off splits it
    # by about √(u‖A‖), and a relative perturbation of 1e-13 of the plant's matrices moved
    # it by 1.5e-7 (roots compared as complex numbers); five times that, rounded up.
    return FigureData(name="table_4_4", title="Table 4.4 State-space matrices of the augmented "
                      "system (w-plane)", arrays=arrays,
                      diagnostics={"D vs printed, excess (half-units)": compare_printed(
                          ours.ss.D.ravel(), printed(SOURCE, "table_4_4_D").part(
                              np.s_[:, :])).excess},
                      tolerances={"poles_real": 1e-6, "poles_imag": 1e-6})


#: The blocks of Table 4.4 compared: (output, input) of [z₁; z₂; y] ← [w; u].
BLOCKS = ((0, 0), (0, 1), (1, 1), (2, 1), (2, 0))


def _block_error(plant: GeneralizedPlant, reference: GeneralizedPlant,
                 block: tuple[int, int]) -> float:
    output, entry = block
    return compare_systems(plant.ss[output, entry], reference.ss[output, entry],
                           omega=OMEGA_4_4).response_error


def _markov_y_w(plant: GeneralizedPlant) -> float:
    """Max over k = 0 … n − 1 of abs(C₂AᵏB₁)/(‖C₂‖‖Aᵏ‖‖B₁‖): zero for a mixed-sensitivity plant."""
    values = []
    for k in range(plant.n):
        power = np.linalg.matrix_power(plant.A, k)
        scale = np.linalg.norm(plant.C2) * np.linalg.norm(power) * np.linalg.norm(plant.B1)
        values.append(abs((plant.C2 @ power @ plant.B1).item()) / scale)
    return float(max(values))


def _pole_distance(A: np.ndarray, targets: np.ndarray) -> float:
    """The largest distance of an eigenvalue of A from the nearest target pole."""
    return float(max(np.min(np.abs(targets - eigenvalue)) for eigenvalue in np.linalg.eigvals(A)))


def table_4_5() -> FigureData:
    """Table 4.5 by invariants: order, D_K, poles and DC gain of our K(z) and the printed one.

    ``D`` is the D_K of our substitute design (:func:`discrete_hydraulic_design`),
    ``recovered_D`` that of the recovered 4.4 design on Table 4.4 itself
    (:func:`recovered_controller`), with ``recovered_D_spread``, its 5th and 95th
    percentiles over Table 4.4's rounding, and the one-digit misreadings of the
    printed D_K that fall inside that spread.
    """
    ours = discrete_hydraulic_design().controller
    thesis = thesis_table_4_5_controller()
    spread = _rounding_spread(lambda plant: recovered_controller(plant).D.ravel()).ravel()
    readings = one_digit_misreadings(printed(SOURCE, "table_4_5_D").text)
    arrays = {"order": floats([ours.nstates, thesis.nstates]),
              "D": ours.D.ravel(), "printed_D": thesis.D.ravel(),
              "recovered_D": recovered_controller(thesis_table_4_4_plant()).D.ravel(),
              "recovered_D_spread": spread,
              "printed_D_misreadings_in_spread": readings[(readings >= spread[0])
                                                          & (readings <= spread[1])],
              **root_arrays("poles", ours.poles()),
              **root_arrays("printed_poles", thesis.poles()),
              "printed_max_pole_modulus": floats(np.max(np.abs(thesis.poles())))}
    return FigureData(name="table_4_5", title="Table 4.5 State-space matrices for K(z)",
                      arrays=arrays)


def discrete_hydraulic_puzzle() -> FigureData:
    """The printed G_o(z) against the ZOH: the period it implies, its numerator, D₂₂."""
    Gz = ct.tf(discrete_hydraulic_actuator())
    denominator = Gz.den[0][0] / Gz.den[0][0][0]
    return FigureData(
        name="ch4_discrete_hydraulic_puzzle",
        title="Section 4.4: the sampling period and the printed G_o(z)",
        arrays={"implied_period": floats(implied_sampling_period()),
                "zoh_numerator": Gz.num[0][0] / Gz.den[0][0][0],
                "zoh_denominator": denominator,
                "w_plane_feedthrough": floats(z_to_w(discrete_hydraulic_actuator(),
                                                     DISCRETE_HYDRAULIC_PERIOD / 2.0).D.ravel())},
        diagnostics={"ZOH denominator vs printed, excess (half-units)": compare_printed(
            denominator, printed(SOURCE, "Go_denominator")).excess})


FIGURES: dict[str, Callable[[], FigureData]] = {
    "ch4_discrete_hydraulic_puzzle": discrete_hydraulic_puzzle,
    "fig_4_23": discrete_closed_loops,
    "fig_4_24": lambda: _sensitivity("fig_4_24", 0, "Fig. 4.24 Sensitivity function and W₁⁻¹ "
                                     "(discrete)"),
    "fig_4_25": lambda: _sensitivity("fig_4_25", 1, "Fig. 4.25 Complementary sensitivity "
                                     "function and W₂⁻¹ (discrete)"),
    "table_4_4": table_4_4,
    "table_4_5": table_4_5,
}
