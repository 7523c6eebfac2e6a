"""Data behind section 4.4 (hydraulic actuator, discrete H∞/CLTR): Figs 4.23–4.25, Tables 4.4–4.5.

The plant is the ZOH of G_o(s) = 9000/(s³ + 30s² + 700s + 1000) at
T = 0.01 s, the period of the toolbox demo ``actdemo.m`` that section 4.4
follows (the thesis does not print it), in controller-canonical form. The design is
:func:`cltr.discrete.hinf_cltr_discrete`: w-plane plant (α = T/2), the
weights W₁ = 2·5/(s + .001) and W₂ = 9.5(s + 10)/(s + 300) of section 4.3 as
w-plane weights, H∞/CLTR at its optimal level with K_f = B₁, the controller
mapped back to z.
"""

from __future__ import annotations

from collections.abc import Callable
from functools import cache

import control as ct
import numpy as np

from cltr.bilinear import w_to_z, z_to_w
from cltr.discrete import DiscreteHinfCLTR, hinf_cltr_discrete
from cltr.generalized import GeneralizedPlant, augment
from cltr.lti import frequency_response, loop_sensitivities, singular_values
from cltr.norms import hinf_norm
from cltr.thesis.figure_data import FigureData, floats, root_arrays
from cltr.thesis.hydraulic_actuator import GAMMA_TOL, HYDRAULIC_GAMMA
from cltr.thesis.plants import hydraulic_actuator, hydraulic_weights, zoh_companion
from cltr.thesis.printed import compare_printed, printed

__all__ = ["DISCRETE_HYDRAULIC_PERIOD", "FIGURES", "discrete_hydraulic_actuator",
           "discrete_hydraulic_design", "implied_sampling_period", "table_4_4", "table_4_5",
           "thesis_table_4_4_plant", "thesis_table_4_5_controller", "w_plane_plant"]

SOURCE = "section_4_4_discrete_hydraulic"
#: The sampling period (s): 0.01 s in the toolbox's digital actuator demo ``actdemo.m``
#: ("[az,bz] = c2d(a,b,0.01)"), which section 4.4 follows; the printed denominator's
#: constant term e^(−30T) = .741 implies the same (0.00999 s).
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
    """The w-plane augmented plant our design uses (compare Table 4.4)."""
    W1, W2 = hydraulic_weights(HYDRAULIC_GAMMA)
    return augment(z_to_w(discrete_hydraulic_actuator(), DISCRETE_HYDRAULIC_PERIOD / 2.0),
                   ws=W1, wt=W2)


@cache
def discrete_hydraulic_design() -> DiscreteHinfCLTR:
    """The section-4.4 design at the optimal level (relative tolerance 10⁻⁴)."""
    W1, W2 = hydraulic_weights(HYDRAULIC_GAMMA)
    return hinf_cltr_discrete(discrete_hydraulic_actuator(), ws=W1, wt=W2, tol=GAMMA_TOL,
                              balance=False)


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
              "recovery_error": floats(design.recovery_error)}
    return FigureData(name="fig_4_23", title="Fig. 4.23 Designed and recovered closed-loop "
                      "transfer function (discrete H∞/CLTR)", arrays=arrays,
                      tolerances={key: GAMMA_TOL for key in arrays if key != "recovery_error"}
                      | {"recovery_error": 1.0})


def _sensitivity(name: str, which: int, title: str) -> FigureData:
    design = discrete_hydraulic_design()
    loops = loop_sensitivities(discrete_hydraulic_actuator(), design.controller)
    weight = _discrete_weight(hydraulic_weights(HYDRAULIC_GAMMA)[which])
    arrays = {"omega": OMEGA_4_4, "value": _magnitude(loops[which]),
              "inverse_weight": 1.0 / _magnitude(weight),
              "weighted_peak": floats(hinf_norm(weight * loops[which]).norm)}
    return FigureData(name=name, title=title, arrays=arrays,
                      tolerances=dict.fromkeys(arrays, GAMMA_TOL))


def thesis_table_4_4_plant() -> GeneralizedPlant:
    """Table 4.4's w-plane augmented plant as transcribed (columns 4–6 of A as recorded)."""
    D = printed(SOURCE, "table_4_4_D").values
    return GeneralizedPlant(A=printed(SOURCE, "table_4_4_A").values,
                            B1=printed(SOURCE, "table_4_4_B1").values[:, None],
                            B2=printed(SOURCE, "table_4_4_B2").values[:, None],
                            C1=printed(SOURCE, "table_4_4_C1").values,
                            C2=printed(SOURCE, "table_4_4_C2").values[None, :],
                            D11=D[:2, :1], D12=D[:2, 1:], D21=D[2:, :1], D22=D[2:, 1:])


def thesis_table_4_5_controller() -> ct.StateSpace:
    """Table 4.5's K(z) as transcribed (T = 0.01 s)."""
    return ct.ss(printed(SOURCE, "table_4_5_A").values,
                 printed(SOURCE, "table_4_5_B").values[:, None],
                 printed(SOURCE, "table_4_5_C").values[None, :],
                 printed(SOURCE, "table_4_5_D").values.reshape(1, 1), DISCRETE_HYDRAULIC_PERIOD)


def table_4_4() -> FigureData:
    """Table 4.4 by invariants: order, D blocks, poles; the printed K_c on the printed plant.

    The D blocks are realization-invariant (D₂₂ is the w-plane plant's
    feedthrough, D₁₂ = [−d_W₁ D_G; d_W₂ D_G]); the poles of A are the plant's
    w-plane poles and the weights' poles. The printed K_c is applied to the
    printed plant: the stability of A − B₂K_c and the level ‖T_cs‖∞ it reaches.
    """
    ours = w_plane_plant()
    thesis = thesis_table_4_4_plant()
    Kc = printed(SOURCE, "Kc").values[None, :]
    closed = thesis.A - thesis.B2 @ Kc
    arrays = {"order": floats([ours.n, thesis.n]),
              "D": ours.ss.D, "printed_D": thesis.ss.D,
              **root_arrays("poles", np.linalg.eigvals(ours.A)),
              **root_arrays("printed_poles", np.linalg.eigvals(thesis.A)),
              "printed_Kc_closed_loop_max_real": floats(np.max(np.linalg.eigvals(closed).real)),
              "Kf": discrete_hydraulic_design().w_plane.Kf.ravel(),
              "Kc_norm": floats(np.linalg.norm(discrete_hydraulic_design().w_plane.Kc))}
    if arrays["printed_Kc_closed_loop_max_real"][0] < 0:
        arrays["printed_Kc_level"] = floats(hinf_norm(thesis.state_feedback_closed_loop(Kc)).norm)
    return FigureData(name="table_4_4", title="Table 4.4 State-space matrices of the augmented "
                      "system (w-plane)", arrays=arrays,
                      diagnostics={"D22 vs printed, excess (half-units)": compare_printed(
                          ours.ss.D[2:, 1:].ravel(),
                          printed(SOURCE, "table_4_4_D").part(np.s_[2:, 1:])).excess},
                      tolerances={"Kc_norm": GAMMA_TOL})


def table_4_5() -> FigureData:
    """Table 4.5 by invariants: order, D_K, poles and DC gain of our K(z) and the printed one."""
    ours = discrete_hydraulic_design().controller
    thesis = thesis_table_4_5_controller()
    arrays = {"order": floats([ours.nstates, thesis.nstates]),
              "D": ours.D.ravel(), "printed_D": thesis.D.ravel(),
              **root_arrays("poles", ours.poles()),
              **root_arrays("printed_poles", thesis.poles()),
              "printed_max_pole_modulus": floats(np.max(np.abs(thesis.poles())))}
    return FigureData(name="table_4_5", title="Table 4.5 State-space matrices for K(z)",
                      arrays=arrays, tolerances={key: GAMMA_TOL for key in arrays})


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
