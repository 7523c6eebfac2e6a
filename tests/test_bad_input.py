"""Every kind of bad input raises a cltr exception whose message names the condition.

:data:`REFUSALS` is also the source of the book's failure-modes page, which
runs each case and shows the exception and message a user sees.
"""

from __future__ import annotations

import control as ct
import numpy as np
import pytest

from cltr import (
    ArgumentTypeError,
    CLTRError,
    DimensionError,
    GeneralizedPlant,
    InfeasibleGammaError,
    NonFiniteError,
    ParameterError,
    PlantAssumptionError,
    RiccatiError,
    StabilizabilityError,
    TimeDomainError,
    augment,
    discrete_lqg_ltr,
    hinf_cltr,
    hinf_dgkf,
    hinf_norm,
    hinf_state_feedback,
    internal_stability,
    solve_care,
    z_to_w,
)
from cltr.ltr import kalman_bucy_filter, lqg_ltr, lqr_loop_shaping
from cltr.thesis.plants import TWO_BY_TWO_H, two_by_two_example

G = two_by_two_example()
#: A small H∞ problem: W₁ = 1/(s + .01) on S of 1/(s + 1), no control weight.
MIXED = augment(ct.tf([1.0], [1.0, 1.0]), ws=ct.tf([1.0], [1.0, 0.01]), wt=0.5)
#: x⁺ = Ax + Bu with CB = 0 (relative degree two): no perfect-recovery gain B(CB)⁻¹.
DOUBLE_DELAY = ct.ss([[0.0, 1.0], [0.0, 0.5]], [[0.0], [1.0]], [[1.0, 0.0]], [[0.0]], 1.0)

#: (kind of bad input, what is wrong, call, exception, message pattern): the book's
#: failure-modes page is generated from this table.
REFUSALS = [
    ("dimensions", "H with the wrong number of columns",
     lambda: lqr_loop_shaping(G, np.ones((2, 3)), 1.0), DimensionError, "H must have shape"),
    ("dimensions", "a non-square plant for LQG/LTR",
     lambda: lqg_ltr(ct.ss(G.A, G.B[:, :1], G.C, np.zeros((2, 1))), TWO_BY_TWO_H, 1.0, q=10.0),
     DimensionError, "needs a square plant.*square it down"),
    ("dimensions", "a non-square A",
     lambda: lqr_loop_shaping(([[0.0, 1.0]], [[1.0]], [[1.0]], [[0.0]]), [[1.0]], 1.0),
     DimensionError, "G.A must be square"),
    ("dimensions", "a controller with the wrong numbers of inputs and outputs",
     lambda: internal_stability(G, np.ones((3, 2))), DimensionError, "K must map"),
    ("NaN", "NaN in a weight",
     lambda: lqr_loop_shaping(G, np.full((2, 4), np.nan), 1.0), NonFiniteError, "H has NaN"),
    ("NaN", "an infinite entry in A",
     lambda: hinf_norm(ct.ss([[np.inf]], [[1.0]], [[1.0]], [[0.0]])), NonFiniteError,
     "sys.A has NaN or infinite"),
    ("NaN", "ρ = NaN",
     lambda: lqg_ltr(G, TWO_BY_TWO_H, float("nan"), q=10.0), NonFiniteError, "rho must be finite"),
    ("parameter", "ρ < 0",
     lambda: lqg_ltr(G, TWO_BY_TWO_H, -1.0, q=10.0), ParameterError, "rho must be positive"),
    ("time domain", "a discrete plant for continuous LQG/LTR",
     lambda: lqg_ltr(ct.c2d(G, 0.1), TWO_BY_TWO_H, 1.0, q=10.0), TimeDomainError,
     "discrete-time system"),
    ("time domain", "a discrete controller on a continuous plant",
     lambda: internal_stability(G, ct.c2d(ct.ss(-np.eye(2), np.eye(2), np.eye(2),
                                                0 * np.eye(2)), 0.1)),
     TimeDomainError, "continuous-time system is"),
    ("time domain", "a discrete generalized plant for the continuous one-Riccati synthesis",
     lambda: hinf_state_feedback(GeneralizedPlant(**{**MIXED.__dict__, "dt": 0.1})),
     TimeDomainError, "needs a continuous generalized plant"),
    ("unstabilizable", "(A, B) not stabilizable",
     lambda: lqr_loop_shaping(([[1.0, 0.0], [0.0, -1.0]], [[0.0], [1.0]], [[1.0, 1.0]], [[0.0]]),
                              [[1.0, 1.0]], 1.0),
     StabilizabilityError, r"\(A, B\) is not stabilizable"),
    ("unstabilizable", "(A, H) not detectable",
     lambda: lqr_loop_shaping(([[1.0, 0.0], [0.0, -1.0]], [[1.0], [1.0]], [[1.0, 1.0]], [[0.0]]),
                              [[0.0, 1.0]], 1.0),
     StabilizabilityError, r"\(A, H\) is not detectable"),
    ("unstabilizable", "(A, C) not detectable",
     lambda: kalman_bucy_filter(([[1.0, 0.0], [0.0, -1.0]], [[1.0], [1.0]], [[0.0, 1.0]],
                                 [[0.0]]), 10.0),
     StabilizabilityError, r"\(A, C\) is not detectable"),
    ("infeasible γ", "a level below the optimum",
     lambda: hinf_state_feedback(MIXED, gamma=0.01), InfeasibleGammaError,
     "no stabilizing solution X ≥ 0 for any ε"),
    ("D₁₂ rank", "DGKF without a control weight (D₁₂ = 0)",
     lambda: hinf_dgkf(MIXED), PlantAssumptionError, "D12 of full column rank"),
    ("D₂₁", "H∞/CLTR with D₂₁ not square",
     lambda: hinf_cltr(GeneralizedPlant(A=[[-1.0]], B1=[[1.0, 0.0]], B2=[[1.0]], C1=[[1.0]],
                                        C2=[[1.0]], D21=[[0.0, 1.0]])),
     PlantAssumptionError, "D21 square and invertible"),
    ("det CB = 0", "perfect discrete recovery on a plant with CB = 0",
     lambda: discrete_lqg_ltr(DOUBLE_DELAY, [[1.0, 0.0]], 1.0), PlantAssumptionError,
     "det CB"),
    ("α ≤ 0", "a bilinear transformation with α = 0",
     lambda: z_to_w(ct.c2d(ct.ss(ct.tf([1.0], [1.0, 1.0])), 0.1), alpha=0.0), ParameterError,
     "must be positive"),
    ("not a system", "a string where a system is expected",
     lambda: hinf_norm("G(s)"), DimensionError, "must be a StateSpace"),
    ("not a system", "a plain plant where a generalized plant is needed",
     lambda: hinf_dgkf(ct.ss(ct.tf([1.0], [1.0, 1.0]))), ArgumentTypeError,
     r"needs a GeneralizedPlant, got StateSpace: build it .* cltr.augment"),
    ("entries", "complex entries in C",
     lambda: hinf_norm(([[-1.0]], [[1.0]], [[1j]], [[0.0]])), ArgumentTypeError,
     "sys.C has complex entries"),
    ("entries", "a complex A of a generalized plant",
     lambda: GeneralizedPlant(A=[[-1 + 5j]], B1=[[1.0]], B2=[[1.0]], C1=[[1.0]]),
     ArgumentTypeError, "A has complex entries"),
    ("entries", "a ragged matrix",
     lambda: GeneralizedPlant(A=[[1.0, 2.0], [3.0]], B1=[[1.0]], B2=[[1.0]], C1=[[1.0]]),
     DimensionError, "A is ragged"),
    ("entries", "text entries",
     lambda: lqr_loop_shaping(G, [["a", "b", "c", "d"]] * 2, 1.0), ArgumentTypeError,
     "H must hold numbers"),
    ("dimensions", "a generalized plant without states",
     lambda: hinf_state_feedback(GeneralizedPlant(
         A=np.zeros((0, 0)), B1=np.zeros((0, 1)), B2=np.zeros((0, 1)), C1=np.zeros((2, 0)),
         D11=[[1.0], [0.0]], D12=[[0.0], [1.0]])), DimensionError, "has no states"),
    ("dimensions", "a generalized plant without a disturbance w",
     lambda: hinf_state_feedback(GeneralizedPlant(A=[[-1.0]], B1=np.zeros((1, 0)), B2=[[1.0]],
                                                  C1=[[1.0], [0.0]], D12=[[0.0], [1.0]])),
     DimensionError, "no exogenous inputs w"),
    ("parameter", "γ = 1j", lambda: hinf_dgkf(augment(ct.tf([1.0], [1.0, 1.0]), ws=1, wks=1),
                                            gamma=1j), ParameterError, "must be a real number"),
    ("parameter", "γ = 1e300", lambda: hinf_dgkf(augment(ct.tf([1.0], [1.0, 1.0]), ws=1, wks=1),
                                               gamma=1e300), ParameterError, "γ² overflows"),
    ("parameter", "γ = NaN", lambda: hinf_cltr(MIXED, gamma=float("nan")), ParameterError,
     "gamma must be finite and positive"),
    ("parameter", "tol = NaN", lambda: hinf_dgkf(augment(ct.tf([1.0], [1.0, 1.0]), ws=1, wks=1),
                                               tol=float("nan")), ParameterError,
     r"tol must be a relative tolerance in \(0, 1\)"),
    ("parameter", "tol = 0", lambda: hinf_state_feedback(MIXED, tol=0.0), ParameterError,
     r"tol must be a relative tolerance"),
    ("parameter", "q = 0", lambda: lqg_ltr(G, TWO_BY_TWO_H, 1.0, q=0.0), ParameterError,
     "q must be positive"),
    ("parameter", "origin_shift = 0",
     lambda: hinf_cltr(augment(ct.tf([1.0], [1.0, 0.0]), ws=ct.tf([1.0], [1.0, 0.01]), wt=1.0),
                       origin_shift=0.0), ParameterError, "origin_shift must be a finite λ < 0"),
    ("time domain", "a discrete weight on a continuous plant",
     lambda: augment(ct.tf([1.0], [1.0, 1.0]), ws=ct.tf([1.0], [1.0, -0.5], 0.1)),
     TimeDomainError, "ws is a discrete-time weight"),
    ("time domain", "a discrete plant with an unspecified sampling period (dt=True)",
     lambda: GeneralizedPlant.from_statespace(ct.ss([[0.5]], [[1.0, 1.0]], [[1.0], [1.0]],
                                                    np.zeros((2, 2)), True), 1, 1, 1),
     TimeDomainError, "unspecified sampling period"),
    ("unstabilizable", "an integrator in the weight on S",
     lambda: hinf_cltr(augment(ct.tf([1.0], [1.0, 1.0]), ws=ct.tf([1.0], [1.0, 0.0]), wt=1.0)),
     StabilizabilityError, r"not detectable.*put it at s = −ε"),
    ("axis zero", "a plant zero on the imaginary axis (DGKF assumption)",
     lambda: hinf_dgkf(augment(ct.tf([1.0, 0.0], [1.0, 1.0]), ws=ct.tf([1.0], [1.0, 0.01]),
                               wt=ct.tf([1.0, 1.0], [0.01, 10.0]), wks=ct.tf([1.0, 0.0],
                                                                             [1.0, 1.0]))),
     PlantAssumptionError, r"has a zero at s = .* on the imaginary axis"),
    ("Riccati", "a CARE whose closed loop has eigenvalues at ±j",
     lambda: solve_care([[0.0, 1.0], [-1.0, 0.0]], [[0.0], [1.0]], np.zeros((2, 2)), [[1.0]]),
     RiccatiError, "not stabilizing beyond round-off"),
    # Issue 25, item 6: each of these raised a raw numpy, scipy or Python exception.
    ("parameter", "hinf_norm with tol = NaN",
     lambda: hinf_norm(ct.tf([1.0], [1.0, 1.0]), tol=float("nan")), ParameterError,
     "tol must be a relative tolerance"),
    ("not a system", "the H∞ norm of an improper transfer function",
     lambda: hinf_norm(ct.tf([1.0, 0.0, 0.0], [1.0, 1.0])), DimensionError, "improper"),
    ("Riccati", "a CARE with no states",
     lambda: solve_care(np.zeros((0, 0)), np.zeros((0, 1)), np.zeros((0, 0)), [[1.0]]),
     DimensionError, "no states"),
    ("Riccati", "a CARE with R = 0",
     lambda: solve_care([[-1.0]], [[1.0]], [[1.0]], [[0.0]]), ParameterError, "nonsingular"),
    ("Riccati", "require='bogus'",
     lambda: solve_care([[-1.0]], [[1.0]], [[1.0]], [[1.0]], require="bogus"),
     ParameterError, "require must be"),
    ("parameter", "γ = 1e-300 (γ² underflows)",
     lambda: hinf_state_feedback(augment(ct.tf([1.0], [1.0, 1.0]), ws=ct.tf([1.0], [1.0, 1.0]),
                                         wks=0.1), 1e-300), ParameterError, "too small"),
    ("entries", "A = −1e308 (products overflow)",
     lambda: hinf_state_feedback(GeneralizedPlant(A=[[-1e308]], B1=[[1.0]], B2=[[1.0]],
                                                  C1=[[1.0], [0.0]], D12=[[0.0], [1.0]])),
     ParameterError, "overflow"),
    ("parameter", "a complex weight (ws = 1j)",
     lambda: augment(ct.tf([1.0], [1.0, 1.0]), ws=1j), ParameterError,
     "ws must be a real number"),
    ("entries", "a masked array (its mask would be ignored)",
     lambda: hinf_state_feedback(GeneralizedPlant(
         A=np.ma.masked_array([[-1.0]], mask=[[True]]), B1=[[1.0]], B2=[[1.0]],
         C1=[[1.0], [0.0]], D12=[[0.0], [1.0]])), ArgumentTypeError, "masked array"),
]


@pytest.mark.parametrize("kind, what, call, error, message", REFUSALS,
                         ids=[f"{kind}: {what}" for kind, what, *_ in REFUSALS])
def test_refusal_names_the_condition(kind, what, call, error, message):
    with pytest.raises(error, match=message) as info:
        call()
    assert isinstance(info.value, CLTRError)


def test_argument_errors_are_value_errors_too():
    with pytest.raises(ValueError):
        lqr_loop_shaping(G, np.ones((2, 3)), 1.0)
