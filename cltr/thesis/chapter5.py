"""Direct discrete H∞ state feedback against the bilinear route (the thesis's section 5.2).

Two ways to an H∞ state-feedback gain for a discrete plant P(z):

- **bilinear** (what the thesis does, section 3.6): map P to the w-plane with
  α = T/2 (:func:`cltr.bilinear.z_to_w`), solve the continuous one-Riccati
  problem there (:func:`cltr.state_feedback.hinf_state_feedback`);
- **direct** (the thesis's recommendation for future work):
  :func:`cltr.discrete_state_feedback.discrete_hinf_state_feedback` on P(z).

The bilinear map preserves ‖·‖∞ but not "state feedback": a static gain on the
w-plane state is a dynamic-free but *different* law in z (the w-plane state
mixes x and u), so the two optimal levels need not agree — they are measured
here, with the accuracy of each Riccati solution.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from cltr.bilinear import w_to_z, z_to_w
from cltr.discrete_state_feedback import discrete_hinf_state_feedback
from cltr.generalized import GeneralizedPlant
from cltr.state_feedback import hinf_state_feedback
from cltr.thesis.discrete_hydraulic import DISCRETE_HYDRAULIC_PERIOD, text_weights_w_plane_plant
from cltr.thesis.figure_data import FigureData, floats

__all__ = ["FIGURES", "bilinear_image", "direct_versus_bilinear", "discrete_hydraulic_plant",
           "route_summary"]

GAMMA_TOL = 1e-4


def discrete_hydraulic_plant() -> GeneralizedPlant:
    """Section 4.4's design problem posed in z: the w-plane plant mapped back (α = T/2).

    With the weights section 4.4's text names (section 4.3's,
    :func:`cltr.thesis.discrete_hydraulic.text_weights_w_plane_plant`).
    """
    Pw = text_weights_w_plane_plant()
    Pz = w_to_z(Pw.ss, DISCRETE_HYDRAULIC_PERIOD / 2.0, DISCRETE_HYDRAULIC_PERIOD)
    return GeneralizedPlant.from_statespace(Pz, nw=Pw.nw, nu=Pw.nu, ny=Pw.ny)


def bilinear_image(Pz: GeneralizedPlant, alpha: float) -> GeneralizedPlant:
    """The w-plane plant of a discrete generalized plant (:func:`cltr.bilinear.z_to_w`)."""
    return GeneralizedPlant.from_statespace(z_to_w(Pz.ss, alpha), nw=Pz.nw, nu=Pz.nu, ny=Pz.ny)


def route_summary(design: object) -> dict[str, float]:
    """What both routes are compared by: level, exact norm, Riccati accuracy, gain size."""
    X = design.X
    return {"gamma_lower": design.gamma_lower, "gamma": design.gamma,
            "closed_loop_norm": design.closed_loop_norm,
            "relative_residual": X.relative_residual,
            "forward_error_over_norm": X.forward_error / np.linalg.norm(X.X, 2),
            "X_condition": float(np.linalg.cond(X.X)),
            "gain_norm": float(np.linalg.norm(design.Kc, 2)),
            "trials": float(len(design.trials))}


def _route_rows(Pz: GeneralizedPlant, alpha: float) -> dict[str, dict[str, float]]:
    return {"direct": route_summary(discrete_hinf_state_feedback(Pz, tol=GAMMA_TOL,
                                                                 balance=False)),
            "bilinear": route_summary(hinf_state_feedback(bilinear_image(Pz, alpha),
                                                          tol=GAMMA_TOL, balance=False))}


def direct_versus_bilinear() -> FigureData:
    """Both routes on the discrete hydraulic problem (section 4.4): brackets, then diagnostics.

    The arrays are each route's proved bracket [γ_lower, γ] (``direct_bracket``,
    ``bilinear_bracket``), compared as brackets. What the returned designs show at
    the level each search stopped on — the exact norm, the Riccati residual and
    forward error, cond(X), ‖K_c‖ (which grows without bound towards the optimum,
    as D₁₂ has no full column rank), the levels tried — depends on that stopping
    point and on round-off, so it is a diagnostic (``"<quantity>, <route>"``),
    shown and not stored.
    """
    rows = _route_rows(discrete_hydraulic_plant(), DISCRETE_HYDRAULIC_PERIOD / 2.0)
    return FigureData(name="ch5_direct_discrete_state_feedback",
                      title="Section 5.2: direct discrete H∞ state feedback and the bilinear "
                      "route (discrete hydraulic actuator)",
                      arrays={f"{route}_bracket": floats([row["gamma_lower"], row["gamma"]])
                              for route, row in rows.items()},
                      diagnostics={f"{key}, {route}": value for route, row in rows.items()
                                   for key, value in row.items()})


FIGURES: dict[str, Callable[[], FigureData]] = {
    "ch5_direct_discrete_state_feedback": direct_versus_bilinear,
}
