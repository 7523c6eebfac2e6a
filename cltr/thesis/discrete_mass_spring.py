"""Data behind the discrete double mass–spring (section 4.2 of the contents): Figs 4.6–4.11.

The nominal model is the ZOH (T_s = 1 s) of the continuous model that
reproduces section 4.2's gains, G(s) = (bs + k)/(s²(s² + bs + k)), realized in
the controller-canonical form of G(z) (:func:`cltr.thesis.plants.zoh_companion`).
With the printed H = [0 1 −.6093 .7788] and ρ = 800 — the continuous
example's ρ, not the printed 10 — the LQR gain reproduces every printed digit
of K_c. G_o(z) has a zero at z = −6.10, so the perfect-recovery gain
B(CB)⁻¹ is refused (:func:`cltr.discrete.discrete_lqg_ltr`) and a current
estimator with R_w = q²BBᵀ is used: recovery is partial, as the thesis says.
q = 9.66 is the value whose compensator numerator is closest to the printed
one (:func:`discrete_mass_spring_puzzle`).
"""

from __future__ import annotations

from collections.abc import Callable
from functools import cache

import control as ct
import numpy as np
from scipy.optimize import minimize_scalar

from cltr.discrete import DiscreteLQGLTRDesign, discrete_lqg_ltr, discrete_lqr
from cltr.discrete import multiplicative_uncertainty_bound as bound_over
from cltr.extrema import (
    largest_loop_gap,
    margin_function,
    refined_extremum,
    threshold_crossings,
)
from cltr.lti import frequency_response, is_stable
from cltr.thesis.double_mass_spring import BOX, FAMILY, MASS_SPRING_RHO, STEP_CASES
from cltr.thesis.figure_data import FigureData, floats
from cltr.thesis.plants import double_mass_spring, zoh_companion
from cltr.thesis.printed import compare_printed, printed

__all__ = ["DISCRETE_MASS_SPRING_Q", "FIGURES", "SAMPLING_PERIOD", "discrete_mass_spring",
           "discrete_mass_spring_design", "discrete_mass_spring_puzzle",
           "discrete_return_differences", "discrete_steps", "fit_q", "printed_compensator"]

SOURCE = "section_4_2d_discrete_mass_spring"
#: T_s of section 4.2.1 (s).
SAMPLING_PERIOD = 1.0
#: The q of R_w = q²BBᵀ (current estimator) whose K(z) numerator fits the printed one.
DISCRETE_MASS_SPRING_Q = 9.66
#: θ = ωT from 0.01 to π (Figs 4.6–4.10 are plotted against frequency in rad/s, T = 1 s).
THETA = np.linspace(0.01, np.pi, 400)
STEP_TIME = np.arange(0.0, 41.0)
#: Arrays refined by an optimizer or root finder (deterministic to its tolerance, not to 1e-7).
REFINED = ("min_margin", "min_margin_at", "violation_band", "max_relative_gap")
#: Tolerance of l_m(θ). At θ = 0.01 it is 3.3e-5: abs(G/G_o − 1) of two responses
#: evaluated next to their common double pole at z = 1, where cond(e^{jθ}I − A) ≈ θ⁻²
#: = 10⁴ leaves G a relative error of about 1e-12, so l_m one of about 3e-8 there.
#: Measured: 8.2e-8 across the BLAS kernels, 3.45e-7 from the machine that first
#: wrote the reference.
L_M_TOL = 1e-6


def discrete_mass_spring(k: float = 1.5, b: float = 0.25) -> ct.StateSpace:
    """G(z, k, b): the ZOH (T_s = 1 s) of the section-4.2 model, controller-canonical."""
    return zoh_companion(double_mass_spring(k, b), SAMPLING_PERIOD)


@cache
def discrete_mass_spring_design(q: float = DISCRETE_MASS_SPRING_Q) -> DiscreteLQGLTRDesign:
    """The discrete LQG/LTR design of section 4.2.2 (negligible processing time)."""
    return discrete_lqg_ltr(discrete_mass_spring(), printed(SOURCE, "H").values[None, :],
                            MASS_SPRING_RHO, q=q)


def printed_compensator() -> ct.TransferFunction:
    """The printed K(z) = (.3349z³ − .5047z² + .444z − .2341)/(z³ + .6705z² + .328z − .0007)."""
    return ct.tf(printed(SOURCE, "K_numerator").values, printed(SOURCE, "K_denominator").values,
                 SAMPLING_PERIOD)


def _numerator(K: ct.StateSpace) -> np.ndarray:
    """The cubic N(z) of K(z) = z·N(z)/D(z) with D monic (the current estimator's zero at z = 0)."""
    tf = ct.tf(K)
    return (tf.num[0][0] / tf.den[0][0][0])[:4]


def fit_q() -> float:
    """The q whose compensator numerator is closest (2-norm) to the printed one."""
    target = printed(SOURCE, "K_numerator").values

    def mismatch(log_q: float) -> float:
        return float(np.linalg.norm(_numerator(discrete_mass_spring_design(10.0**log_q)
                                               .controller) - target))
    return float(10.0 ** minimize_scalar(mismatch, bounds=(0.0, 2.0), method="bounded",
                                         options={"xatol": 1e-8}).x)


@cache
def _bound() -> np.ndarray:
    family = [discrete_mass_spring(k, b) for k, b in FAMILY]
    return bound_over(family, discrete_mass_spring(), THETA / SAMPLING_PERIOD)


def discrete_bound() -> FigureData:
    """Fig. 4.6: l_m(θ) = max over (k, b) of abs((G(e^jθ, k, b) − G_o)/G_o) (section 4.2.1)."""
    return FigureData(name="fig_4_6", title="Fig. 4.6 Uncertainty bound l_m(θ)",
                      arrays={"theta": THETA, "l_m": _bound()}, tolerances={"l_m": L_M_TOL})


def _response(sys: ct.StateSpace) -> np.ndarray:
    return frequency_response(sys, THETA / SAMPLING_PERIOD)[:, 0, 0]


@cache
def discrete_return_differences(which: str) -> dict[str, np.ndarray]:
    """Figs 4.7–4.10: return differences of L(z) and K(z)G_o(z) with the bound l_m(θ).

    ``which`` is ``"lqr"`` (Figs 4.7, 4.8: abs(1 + L) and abs(1 + L⁻¹)) or
    ``"recovered"`` (Figs 4.9, 4.10: the same for KG beside L). Robust
    stability needs abs(1 + (KG)⁻¹) > l_m at every θ (section 4.2.2); the
    minimum ratio is stored as ``min_margin``, refined off the θ grid with l_m
    maximized over the continuous (k, b) box
    (:func:`cltr.extrema.refined_extremum`, :func:`cltr.extrema.worst_case_bound`;
    the grid's value is ``min_margin_grid``), and the θ range where it is below
    one as ``violation_band``, its edges found by Brent's root finder (NaN if
    nowhere). ``max_relative_gap`` is the refined maximum of abs(KG − L)/abs(1 + L).
    """
    design = discrete_mass_spring_design()
    L = _response(design.target_loop)
    arrays: dict[str, np.ndarray] = {"theta": THETA, "l_m": _bound(),
                                     "return_difference_L": np.abs(1.0 + L),
                                     "inverse_return_difference_L": np.abs(1.0 + 1.0 / L)}
    loop = L
    if which == "recovered":
        loop = _response(design.recovered_loop)
        arrays |= {"return_difference_KG": np.abs(1.0 + loop),
                   "inverse_return_difference_KG": np.abs(1.0 + 1.0 / loop),
                   "recovery_error": floats(design.recovery_error)}
    system = design.recovered_loop if which == "recovered" else design.target_loop
    margin = margin_function(system, discrete_mass_spring, discrete_mass_spring(), BOX, FAMILY)
    sampled = np.abs(1.0 + 1.0 / loop) / _bound()
    refined = refined_extremum(margin, THETA, samples=sampled, within=1.25)
    arrays["min_margin"] = floats(refined.value)
    arrays["min_margin_at"] = floats(refined.at)
    arrays["min_margin_grid"] = floats(refined.grid_value)
    edges = threshold_crossings(margin, THETA, 1.0, sampled)
    arrays["violation_band"] = (floats([edges[0], edges[-1]]) if len(edges) >= 2
                                else floats([np.nan, np.nan]))
    if which == "recovered":
        arrays["max_relative_gap"] = floats(largest_loop_gap(
            design.target_loop, design.recovered_loop, THETA / SAMPLING_PERIOD,
            relative_to="return difference", samples=np.abs(loop - L) / np.abs(1.0 + L)).value)
    return arrays



def _figure(name: str, title: str, which: str, keys: tuple[str, ...]) -> Callable[[], FigureData]:
    def figure() -> FigureData:
        arrays = discrete_return_differences(which)
        return FigureData(name=name, title=title,
                          tolerances=dict.fromkeys(REFINED, 1e-6) | {"l_m": L_M_TOL},
                          arrays={key: value for key, value in arrays.items()
                                  if key in keys or not key.endswith(("_L", "_KG"))})
    figure.__doc__ = f"{title} (:func:`discrete_return_differences`)."
    return figure


def discrete_steps() -> FigureData:
    """Fig. 4.11: unit-step responses of the sampled loops for the corner (k, b) and the nominal.

    The designed K(z) and the printed one close the loop with each member
    G(z, k, b) of the ZOH family; the output is the sampled y(kT). The largest
    closed-loop pole modulus of each loop is stored (``…:spectral_radius``):
    our K(z) does not stabilize the whole family (see the book's page).
    """
    arrays: dict[str, np.ndarray] = {"time": STEP_TIME}
    for name, K in (("ours", discrete_mass_spring_design().controller),
                    ("printed", ct.ss(printed_compensator()))):
        for k, b in STEP_CASES:
            loop = ct.feedback(discrete_mass_spring(k, b) * K, 1)
            case = f"{name}:k={k:g},b={b:g}"
            arrays[f"{case}:spectral_radius"] = floats(np.max(np.abs(loop.poles())))
            if is_stable(loop):
                arrays[case] = ct.step_response(loop, STEP_TIME).outputs.ravel()
    return FigureData(name="fig_4_11", title="Fig. 4.11 Step response (discrete)", arrays=arrays)


def discrete_mass_spring_puzzle() -> FigureData:
    """The printed G_o(z), K_c and K(z) against the ZOH model and the designs it gives.

    - the ZOH denominator against the printed one (sign of z³ restored);
    - K_c at the printed ρ = 10 and at ρ = 800;
    - the q fitted to the printed K(z) numerator, our K(z) there, and the
      printed K(z) measured on its own: its poles, the closed loop's
      stability and its robust-stability margin min abs(1 + (KG)⁻¹)/l_m.
    """
    Gz = discrete_mass_spring()
    tf = ct.tf(Gz)
    H = printed(SOURCE, "H").values[None, :]
    printed_K = printed_compensator()
    KG = frequency_response(printed_K * tf, THETA)[:, 0, 0]
    ours = ct.tf(discrete_mass_spring_design().controller)
    denominator = tf.den[0][0] / tf.den[0][0][0]
    Kc_rho_10 = discrete_lqr(Gz, H, float(printed(SOURCE, "rho").values[0])).Kc.ravel()
    Kc = discrete_mass_spring_design().Kc.ravel()
    return FigureData(
        name="ch4_discrete_mass_spring_puzzle",
        title="Section 4.2 (discrete): the printed G_o(z), K_c and K(z)",
        arrays={"zoh_numerator": tf.num[0][0] / tf.den[0][0][0],
                "zoh_denominator": denominator,
                "zoh_zeros": np.sort(np.real(Gz.zeros())),
                "Kc": Kc, "Kc_rho_10": Kc_rho_10,
                "q_fit": floats(fit_q()),
                # N(z) of K(z) = z·N(z)/D(z): the current estimator's zero at z = 0 is
                # structural, and its computed coefficient (±2e-16) only round-off.
                "compensator_numerator": _numerator(discrete_mass_spring_design().controller),
                "compensator_denominator": ours.den[0][0] / ours.den[0][0][0],
                "printed_K_poles_abs": np.sort(np.abs(printed_K.poles())),
                "printed_K_closed_loop_max_pole": floats(np.max(np.abs(
                    ct.feedback(printed_K * tf, 1).poles()))),
                "printed_K_min_margin": floats(refined_extremum(
                    margin_function(printed_K * tf, discrete_mass_spring, Gz, BOX, FAMILY),
                    THETA, samples=np.abs(1.0 + 1.0 / KG) / _bound(), within=1.25).value)},
        diagnostics={
            "ZOH denominator vs printed, excess (half-units)": compare_printed(
                denominator, printed(SOURCE, "Go_denominator")).excess,
            "Kc at ρ = 800 vs printed, excess": compare_printed(
                Kc, printed(SOURCE, "Kc")).excess,
            "Kc at ρ = 10 vs printed, max rel. difference": compare_printed(
                Kc_rho_10, printed(SOURCE, "Kc")).max_relative_difference},
        tolerances={"q_fit": 1e-6, "printed_K_min_margin": 1e-6})


FIGURES: dict[str, Callable[[], FigureData]] = {
    "ch4_discrete_mass_spring_puzzle": discrete_mass_spring_puzzle,
    "fig_4_6": discrete_bound,
    "fig_4_7": _figure("fig_4_7", "Fig. 4.7 LQR return difference", "lqr",
                       ("return_difference_L",)),
    "fig_4_8": _figure("fig_4_8", "Fig. 4.8 LQR inverse return difference", "lqr",
                       ("inverse_return_difference_L",)),
    "fig_4_9": _figure("fig_4_9", "Fig. 4.9 Designed and recovered return difference",
                       "recovered", ("return_difference_L", "return_difference_KG")),
    "fig_4_10": _figure("fig_4_10", "Fig. 4.10 Designed and recovered inverse return difference",
                        "recovered", ("inverse_return_difference_L",
                                      "inverse_return_difference_KG")),
    "fig_4_11": discrete_steps,
}
