"""Named plants used by the book.

The thesis's own plants: the double mass–spring of section 4.2, the
hydraulic actuator of section 4.3 and the large space structure of section
4.5, with the realizations the thesis's printed gains are expressed in, and
their ZOH equivalents (:func:`zoh_companion`). The chapter-2 illustrations
use :func:`two_by_two_example`, which is *not* from the thesis: it is chosen to
satisfy the assumptions of section 2.4 visibly (square, stable, minimum phase,
det CB ≠ 0) while having lightly damped modes that make singular-value plots
informative.
"""

from __future__ import annotations

from typing import Literal

import control as ct
import numpy as np
import scipy.signal as sig

from cltr.thesis.printed import printed, reference_data
from cltr.validation import as_positive, as_statespace

__all__ = [
    "ACTUATOR_REFERENCE",
    "LSS_REFERENCE",
    "LSS_SOURCE",
    "MASS_SPRING_NOMINAL",
    "TWO_BY_TWO_H",
    "companion_realization",
    "double_mass_spring",
    "hydraulic_actuator",
    "hydraulic_actuator_with_integrator",
    "hydraulic_weights",
    "large_space_structure",
    "lss_transcription_excess",
    "lss_weights",
    "lss_with_integrators",
    "toolbox_actuator_weights",
    "two_by_two_example",
    "zoh_companion",
]

#: The transcription the large-space-structure model is read from.
LSS_SOURCE = "section_4_5_large_space_structure"
#: The toolbox demo that gives the model to five digits (``data/thesis/external/``).
LSS_REFERENCE = "josedemo_large_space_structure"
#: The toolbox demo of the digital actuator design (period, weights; ``data/thesis/external/``).
ACTUATOR_REFERENCE = "actdemo_hydraulic_actuator"

#: The nominal (k₀, b₀) of section 4.2.2.
MASS_SPRING_NOMINAL = (1.5, 0.25)

MassSpringModel = Literal["computed", "equations"]


def companion_realization(num: object, den: object, dt: float = 0.0) -> ct.StateSpace:
    """Controller-canonical realization with the states ordered s^(n−1), …, s, 1.

    This is MATLAB's (and scipy's) ``tf2ss`` ordering: B = e₁ and the first row
    of A holds the negated denominator coefficients. The thesis's printed gains
    are expressed in it, so it is fixed here rather than left to
    python-control (whose ``ss(tf)`` realization depends on whether slycot is
    installed). ``dt`` > 0 makes it a discrete system with that period.

    Examples
    --------
    >>> companion_realization([1.0], [1.0, 3.0, 2.0]).A
    array([[-3., -2.],
           [ 1.,  0.]])
    """
    A, B, C, D = sig.tf2ss(np.atleast_1d(np.asarray(num, dtype=float)),
                           np.atleast_1d(np.asarray(den, dtype=float)))
    return ct.ss(A, B, C, D, dt)


def zoh_companion(G: object, T: float) -> ct.StateSpace:
    """The ZOH equivalent G(z) of a SISO G(s), in :func:`companion_realization` ordering.

    The thesis's discrete gains (sections 4.2 and 4.4) are expressed in the
    controller-canonical realization of G(z) — MATLAB's ``tf2ss`` of ``c2d`` —
    not in the sampled continuous realization.

    Examples
    --------
    >>> Gz = zoh_companion(ct.tf([1.0], [1.0, 1.0]), 0.1)
    >>> round(float(Gz.A[0, 0]), 6), Gz.dt
    (0.904837, 0.1)
    """
    T = as_positive("T", T)
    Gz = ct.tf(ct.c2d(as_statespace(G, name="G", domain="continuous"), T, "zoh"))
    return companion_realization(np.trim_zeros(Gz.num[0][0], "f"), Gz.den[0][0], T)


def double_mass_spring(k: float = MASS_SPRING_NOMINAL[0], b: float = MASS_SPRING_NOMINAL[1], *,
                       model: MassSpringModel = "computed") -> ct.StateSpace:
    """The double mass–spring of section 4.2: position of mass 2 per force on mass 1.

    ``model="equations"`` is the transfer function the thesis derives from its
    equations of motion (section 4.2.1),

        G(s, k, b) = (bs + k) / (s²(s² + 2bs + 2k)),

    and ``model="computed"`` is the one its printed numbers were computed with,

        G(s, k, b) = (bs + k) / (s²(s² + bs + k)),

    which reproduces the printed LQR gain, KBF gain and discrete denominator
    (z − 1)²(z² − 0.6093z + 0.7788) to every printed digit (the book's
    double mass–spring page gives the evidence). Both are realized in
    :func:`companion_realization` ordering, the ordering of the printed gains.

    Parameters
    ----------
    k, b
        Spring constant (1 ≤ k ≤ 2) and damping coefficient (0.1 ≤ b ≤ 0.5).
    model
        ``"computed"`` (default) or ``"equations"``.

    Examples
    --------
    >>> G = double_mass_spring()
    >>> np.round(np.poly(G.A), 4)
    array([1.  , 0.25, 1.5 , 0.  , 0.  ])
    """
    k = as_positive("k", k)
    b = as_positive("b", b)
    scale = {"computed": 1.0, "equations": 2.0}[model]
    return companion_realization([b, k], [1.0, scale * b, scale * k, 0.0, 0.0])


def hydraulic_actuator() -> ct.StateSpace:
    """The hydraulic actuator of section 4.3: G_o(s) = 9000/(s³ + 30s² + 700s + 1000).

    Examples
    --------
    >>> round(float(hydraulic_actuator().dcgain()), 6)
    9.0
    """
    return ct.ss(ct.tf([9000.0], [1.0, 30.0, 700.0, 1000.0]))


def hydraulic_actuator_with_integrator() -> ct.StateSpace:
    """G_a(s) = G_o(s)/s of section 4.3.2 in the realization of Table 4.1.

    The integrator sits at the plant input and its state comes first:
    x = [x_i; x_p] with ẋ_i = u, ẋ_p = A_p x_p + B_p x_i, y = C_p x_p, and
    (A_p, B_p, C_p) the companion realization of G_o, so C = [0 0 0 9000] as
    Table 4.1 prints it. This is the realization in which the printed KBF gain
    K_f = [1.0·10⁷ ·4325·10⁴ 109.0398 .1557]ᵀ comes out, its damaged second entry
    aside (the companion realization of G_a gives the same last three entries
    but 8.59·10⁶ first).

    Examples
    --------
    >>> Ga = hydraulic_actuator_with_integrator()
    >>> Ga.C
    array([[   0.,    0.,    0., 9000.]])
    """
    plant = companion_realization([9000.0], [1.0, 30.0, 700.0, 1000.0])
    A = np.zeros((4, 4))
    A[1:, 1:] = plant.A
    A[1:, :1] = plant.B
    C = np.hstack([np.zeros((1, 1)), plant.C])
    return ct.ss(A, np.eye(4)[:, :1], C, np.zeros((1, 1)))


def hydraulic_weights(gamma: float = 1.0) -> tuple[ct.TransferFunction, ct.TransferFunction]:
    """The weights of section 4.3.3, W₁ on S and W₂ on T.

    W₁(s) = γ·5/(s + 0.001) and W₂(s) = 9.5(s + 10)/(s + 300).

    Examples
    --------
    >>> W1, W2 = hydraulic_weights(2.0)
    >>> round(float(W1.dcgain()), 1), round(float(W2.dcgain()), 4)
    (10000.0, 0.3167)
    """
    gamma = as_positive("gamma", gamma)
    return ct.tf([5.0 * gamma], [1.0, 0.001]), ct.tf([9.5, 95.0], [1.0, 300.0])


def toolbox_actuator_weights(gamma: float | None = None
                             ) -> tuple[ct.TransferFunction, ct.TransferFunction]:
    """The hydraulic-actuator weights of the toolbox demo ``actdemo.m``: W₁ on S, W₃ on T.

    W₁(s) = Gam·(1 + s/30)²/(0.01(1 + s)²) and W₃(s) = (1 + s/10)/(3.16(1 + s/300)),
    inverted from the demo's printed W₁⁻¹ and W₃⁻¹
    (``data/thesis/external/actdemo_hydraulic_actuator.yaml``); ``gamma`` is the
    demo's Gam (its final 1.5 when omitted). W₃ is the thesis's W₂ with the gain
    30/3.16 = 9.4937 that the thesis rounds to 9.5.

    Examples
    --------
    >>> W1, W3 = toolbox_actuator_weights()
    >>> round(float(W1(1e9).real), 4), round(float(W3(1e9).real), 4)
    (0.1667, 9.4937)
    """
    values = reference_data(ACTUATOR_REFERENCE)["values"]
    gamma = as_positive("gamma", values["Gam"] if gamma is None else gamma)

    def weight(inverse: dict) -> ct.TransferFunction:
        def factors(corners: list[float]) -> np.ndarray:
            polynomial = np.array([1.0])
            for corner in corners:
                polynomial = np.polymul(polynomial, [1.0 / corner, 1.0])
            return polynomial
        return ct.tf(factors(inverse["denominator_corners"]),
                     inverse["gain"] * factors(inverse["numerator_corners"]))
    return gamma * weight(values["W1_inverse"]), weight(values["W3_inverse"])


def large_space_structure() -> ct.StateSpace:
    """The 4-state reduced model (A_g, B_g, C_g) of the large space structure (section 4.5).

    The thesis takes the model from the Robust-Control Toolbox manual ([25]);
    its demo ``josedemo.m`` prints the same matrices to five significant digits
    (``data/thesis/external/josedemo_large_space_structure.yaml``), and those
    are used. Every entry the thesis prints rounds from them once its OCR damage
    is corrected (:func:`cltr.thesis.plants.lss_transcription_excess`). Poles
    −0.99987, −1.00014, −312.14, −397.85.

    Examples
    --------
    >>> np.round(np.sort(large_space_structure().poles().real), 2)
    array([-397.85, -312.14,   -1.  ,   -1.  ])
    """
    values = reference_data(LSS_REFERENCE)["values"]
    return ct.ss(*(np.array(values[key], dtype=float) for key in ("Ag", "Bg", "Cg")),
                 np.zeros((2, 2)))


def lss_transcription_excess() -> float:
    """Largest difference of the thesis's printed A_g, B_g, C_g from the toolbox's, in half units.

    The unit is half of the last digit of the coarser of the two (the demo
    prints five significant digits, the thesis four decimals). At most one
    means every printed entry (after the recorded OCR corrections) and the
    toolbox's value agree to the digits both print.
    """
    values = reference_data(LSS_REFERENCE)["values"]
    excess = 0.0
    for key in ("Ag", "Bg", "Cg"):
        transcribed = printed(LSS_SOURCE, key)
        reference = np.array(values[key], dtype=float).ravel()
        five_digits = 0.5 * 10.0 ** (np.floor(np.log10(np.abs(reference))) - 4)
        unit = np.maximum(transcribed.half_units.ravel(), five_digits)
        excess = max(excess, float(np.max(np.abs(reference - transcribed.values.ravel()) / unit)))
    return excess


def lss_with_integrators() -> ct.StateSpace:
    """G_α(s) = G(s)·I/s of section 4.5.2: an integrator in each input channel, states first.

    The printed gains put the two integrator states first, x = (x_i, x_g):

        A_α = [[0, 0], [B_g, A_g]],  B_α = [I; 0],  C_α = [0  C_g]

    (the thesis writes the same system with x_g first).
    """
    G = large_space_structure()
    A = np.block([[np.zeros((2, 2)), np.zeros((2, 4))], [G.B, G.A]])
    return ct.ss(A, np.vstack([np.eye(2), np.zeros((4, 2))]),
                 np.hstack([np.zeros((2, 2)), G.C]), np.zeros((2, 2)))


def lss_weights(gamma: float = 1.5) -> tuple[ct.TransferFunction, ct.TransferFunction]:
    """The weights of section 4.5.1, applied to each of the two channels.

    W₁(s) = γ(1 + s/5000)²/(0.01(1 + s/100)²) on S and W₂(s) = s/2000 on T.
    """
    gamma = as_positive("gamma", gamma)
    lead = np.polymul([1.0 / 5000.0, 1.0], [1.0 / 5000.0, 1.0])
    lag = np.polymul([1.0 / 100.0, 1.0], [1.0 / 100.0, 1.0])
    return ct.tf(gamma * lead, 0.01 * lag), ct.tf([1.0 / 2000.0, 0.0], [1.0])


def two_by_two_example() -> ct.StateSpace:
    """A 2-input, 2-output, 4-state illustrative plant (not from the thesis).

    ẋ = Ax + Bu, y = Cx with C = [I 0]: poles −0.066 ± 1.96j and
    −0.58 ± 3.00j (damping ratios 0.034 and 0.19), transmission zeros −0.7 and
    −1.1, CB = [[1, 0.2], [0, 1]].

    Examples
    --------
    >>> G = two_by_two_example()
    >>> np.sort(G.zeros().real).round(6)
    array([-1.1, -0.7])
    """
    A = np.array([[0.0, 0.0, 1.0, 0.0],
                  [0.0, -1.0, 0.0, 1.0],
                  [-4.0, 1.0, -0.1, 0.0],
                  [1.0, -9.0, 0.0, -0.2]])
    B = np.array([[1.0, 0.2],
                  [0.0, 1.0],
                  [1.0, 0.0],
                  [0.0, 0.5]])
    C = np.hstack([np.eye(2), np.zeros((2, 2))])
    return ct.ss(A, B, C, np.zeros((2, 2)))


#: The loop-shaping weight H = C used with :func:`two_by_two_example`, so that
#: W(s) = H(sI − A)⁻¹B is the plant itself and L(s) ≈ G(s)/√ρ (eq. 2.4-7).
TWO_BY_TWO_H = np.hstack([np.eye(2), np.zeros((2, 2))])
