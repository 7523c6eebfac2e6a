"""Data behind the chapter-3 figures (discrete time), in the form of :mod:`cltr.thesis.chapter2`.

The illustrations use the ZOH equivalents (T = 0.1 s) of the chapter-2
example plant and of small SISO plants, and the hydraulic actuator of section
4.3 sampled at T = 0.01 s; the thesis's own discrete examples have chapter-4
pages.
"""

from __future__ import annotations

from collections.abc import Callable

import control as ct
import numpy as np
from numpy.typing import NDArray

from cltr.bilinear import w_to_z, z_to_w
from cltr.comparison import compare_systems
from cltr.discrete import (
    discrete_hinf_cltr,
    discrete_kalman_equality,
    discrete_lqg_ltr,
    discrete_lqr,
    simplified_siso_ltr,
)
from cltr.lti import frequency_response, loop_sensitivities, singular_values
from cltr.norms import hinf_norm
from cltr.thesis.figure_data import FigureData, floats
from cltr.thesis.plants import TWO_BY_TWO_H, hydraulic_actuator, two_by_two_example

__all__ = ["FIGURES", "bilinear_properties", "discrete_hinf_cltr_figure", "discrete_lqg_ltr_figure",
           "simplified_siso"]

#: Sampling period of the chapter-3 illustrations (s).
T_CH3 = 0.1
#: Frequencies up to just below the Nyquist frequency π/T.
OMEGA_CH3 = np.logspace(-2, np.log10(0.999 * np.pi / T_CH3), 241)
CH3_RHO = 0.01


def discrete_lqg_ltr_figure() -> FigureData:
    """Section 3.4: the discrete Kalman equality and both perfect recoveries."""
    G = ct.c2d(two_by_two_example(), T_CH3)
    w = OMEGA_CH3
    lqr = discrete_lqr(G, TWO_BY_TWO_H, CH3_RHO)
    check = discrete_kalman_equality(G, TWO_BY_TWO_H, CH3_RHO, lqr.Kc, lqr.riccati.X, w)
    without = discrete_kalman_equality(G, TWO_BY_TWO_H, CH3_RHO, lqr.Kc, 0 * lqr.riccati.X, w)
    W = singular_values(lqr.design_loop, w)
    arrays: dict[str, NDArray[np.float64]] = {
        "omega": w,
        "sigma_return_difference": singular_values(
            ct.ss(lqr.target_loop.A, lqr.target_loop.B, lqr.target_loop.C, np.eye(2), G.dt), w),
        "continuous_prediction": np.sqrt(1 + W**2 / CH3_RHO),
        "BtPB_eigenvalues": np.linalg.eigvalsh(G.B.T @ lqr.riccati.X @ G.B)}
    diagnostics = {"Kalman equality (3.4.1-1) relative error": check.relative_error,
                   "same without the BᵀP_cB term": without.relative_error}
    for delay, name in ((False, "negligible"), (True, "delay")):
        design = discrete_lqg_ltr(G, TWO_BY_TWO_H, CH3_RHO, delay=delay)
        L = frequency_response(design.target_loop, w)
        KG = frequency_response(design.recovered_loop, w)
        arrays[f"{name}_sigma_L"] = np.linalg.svd(L, compute_uv=False)
        arrays[f"{name}_sigma_KG"] = np.linalg.svd(KG, compute_uv=False)
        diagnostics[f"{name}: sup σ̄(L − KG) (exact)"] = design.recovery_error
        diagnostics[f"{name}: max |L − KG| / max |L| on the grid"] = float(
            np.abs(L - KG).max() / np.abs(L).max())
    return FigureData(name="ch3_discrete_lqg_ltr",
                      title="Discrete LQG/LTR: Kalman equality and perfect recovery (section 3.4)",
                      arrays=arrays, diagnostics=diagnostics)


#: A SISO plant with n − 1 = 1 minimum-phase zero: G(s) = (s + 2)/((s + 1)(s + 3)), ZOH.
SISO_CHOSEN_ZERO = 0.6


def simplified_siso() -> FigureData:
    """Section 3.5: poles of K(z) at the plant's zeros, K(z)G(z) = L(z) exactly."""
    G = ct.c2d(ct.ss(ct.tf([1.0, 2.0], [1.0, 4.0, 3.0])), T_CH3)
    design = simplified_siso_ltr(G, [SISO_CHOSEN_ZERO])
    w = OMEGA_CH3
    KG = frequency_response(design.controller * G, w)[:, 0, 0]
    L = frequency_response(design.loop, w)[:, 0, 0]
    step = ct.step_response(design.closed_loop, T=np.arange(0, 3.0, T_CH3))
    return FigureData(
        name="ch3_simplified_siso", title="Simplified SISO discrete LTR (section 3.5)",
        arrays={"omega": w, "abs_L": np.abs(L), "abs_G": np.abs(frequency_response(G, w)[:, 0, 0]),
                "plant_zeros": np.sort(np.real(G.zeros())),
                "controller_poles": np.sort(np.real(design.controller.poles())),
                "step_time": floats(step.time), "step_output": floats(step.outputs)},
        diagnostics={"max |KG − L| / max |L|": float(np.abs(KG - L).max() / np.abs(L).max()),
                     "closed loop stable": float(design.stable)})


def bilinear_properties() -> FigureData:
    """Section 3.6.1: round trip, agreement with Tustin, H∞ norm, frequency warping."""
    Gz = ct.c2d(two_by_two_example(), T_CH3)
    alpha = T_CH3 / 2
    Gw = z_to_w(Gz)
    w = OMEGA_CH3
    warped = np.tan(w * T_CH3 / 2) / alpha          # ν = (1/α) tan(ωT/2)
    return FigureData(
        name="ch3_bilinear", title="Bilinear transformation properties (section 3.6.1)",
        arrays={"omega": w, "warped": warped, "sigma_z": singular_values(Gz, w),
                "sigma_w_at_warped": singular_values(Gw, warped),
                "sigma_w_at_omega": singular_values(Gw, w),
                "hinf_z": floats(hinf_norm(Gz).norm), "hinf_w": floats(hinf_norm(Gw).norm)},
        diagnostics={
            "round trip: relative response error": compare_systems(
                w_to_z(Gw, alpha, Gz.dt), Gz).response_error,
            "against python-control Tustin": compare_systems(
                ct.sample_system(Gw, T_CH3, "bilinear"), Gz).response_error})


#: Sampling period of the discrete hydraulic-actuator illustration (s).
T_HYDRAULIC = 0.01


def discrete_hinf_cltr_figure() -> FigureData:
    """Section 3.6.2: H∞/CLTR of the sampled hydraulic actuator through the w-plane."""
    Gz = ct.c2d(hydraulic_actuator(), T_HYDRAULIC)
    ws, wt = ct.tf([5.0], [1.0, 0.001]), ct.tf([9.5, 95.0], [1.0, 300.0])
    design = discrete_hinf_cltr(Gz, ws=ws, wt=wt, gamma=0.5, balance=False)
    w = np.logspace(-3, np.log10(0.999 * np.pi / T_HYDRAULIC), 241)
    S, T = loop_sensitivities(Gz, design.controller)
    return FigureData(
        name="ch3_discrete_hinf_cltr",
        title="Discrete H∞/CLTR of the sampled hydraulic actuator (section 3.6.2)",
        arrays={"omega": w, "sigma_Tc": singular_values(design.closed_loop, w),
                "sigma_Tcs": singular_values(design.state_feedback_loop, w),
                "sigma_S": singular_values(S, w), "sigma_T": singular_values(T, w),
                "norm_Tc": floats(design.closed_loop_norm),
                "norm_Tcs": floats(design.state_feedback_norm),
                "w_plane_norm": floats(design.w_plane.closed_loop_norm)},
        diagnostics={"‖T_c − T_cs‖∞ / ‖T_cs‖∞ (discrete)":
                     design.recovery_error / design.state_feedback_norm,
                     "max |K_c| (w-plane)": float(np.abs(design.w_plane.Kc).max())})


#: The chapter-3 figures by reference name.
FIGURES: dict[str, Callable[[], FigureData]] = {
    "ch3_discrete_lqg_ltr": discrete_lqg_ltr_figure,
    "ch3_simplified_siso": simplified_siso,
    "ch3_bilinear": bilinear_properties,
    "ch3_discrete_hinf_cltr": discrete_hinf_cltr_figure,
}
