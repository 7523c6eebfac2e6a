"""What every figure function of the reproduction returns, and the helpers they share.

Each figure function of :mod:`cltr.thesis` returns a :class:`FigureData`: the
``arrays`` are deterministic to far better than the reference tolerance and are
compared with ``data/reference/`` by the notebooks; the ``diagnostics`` are
round-off-level checks (identities that hold exactly in exact arithmetic), shown
and bounded but not stored, because their last digits depend on the machine.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import control as ct
import numpy as np
from numpy.typing import ArrayLike, NDArray

from cltr.extrema import refined_extremum
from cltr.generalized import GeneralizedPlant
from cltr.hinf import HinfDesign
from cltr.lti import (
    balanced_frequency_response,
    frequency_response,
    loop_sensitivities,
    loop_sensitivity_responses,
)
from cltr.ltr import LQGLTRDesign
from cltr.observers import full_order_observer, recovery_error_response
from cltr.recovery import HinfCLTRDesign

__all__ = ["ComparedDesigns", "FigureData", "closed_loop_sigma", "floats", "input_recovery",
           "largest_recovery_gap", "proved_bracket", "recovered_loop_response", "recovery_gap",
           "root_arrays", "siso_recovery"]


@dataclass(frozen=True)
class FigureData:
    """What a figure shows: reference-checked arrays and round-off diagnostics.

    ``tolerances`` overrides the reference tolerance for arrays that come out of
    a γ search, which is only determined to the search's relative tolerance.
    """

    name: str
    title: str
    arrays: dict[str, NDArray[np.float64]]
    diagnostics: dict[str, float] = field(default_factory=dict)
    tolerances: dict[str, float] = field(default_factory=dict)


@dataclass(frozen=True)
class ComparedDesigns:
    """An example's LQG/LTR, H∞ (DGKF) and H∞/CLTR designs and the plant they close."""

    lqg: LQGLTRDesign
    lqg_controller: ct.StateSpace
    hinf: HinfDesign
    cltr: HinfCLTRDesign
    plant: ct.StateSpace

    def controller_of(self, name: str) -> ct.StateSpace:
        """The compensator of design ``name`` ("lqg", "hinf" or "cltr")."""
        return {"lqg": self.lqg_controller, "hinf": self.hinf.controller,
                "cltr": self.cltr.controller}[name]

    def sensitivities(self, name: str) -> tuple[ct.StateSpace, ct.StateSpace]:
        """(S, T) of the loop closed by design ``name`` with the plant, as systems."""
        return loop_sensitivities(self.plant, self.controller_of(name))

    def sensitivity_responses(self, name: str, omega: NDArray[np.float64]
                              ) -> tuple[NDArray[np.complex128], NDArray[np.complex128]]:
        """S(jω) and T(jω) of design ``name``, closed on the responses of G and K.

        What the figures plot (:func:`cltr.lti.loop_sensitivity_responses`):
        accurate where the closed loop's own realization, which carries gains of
        up to 10¹⁶, loses digits.
        """
        return loop_sensitivity_responses(self.plant, self.controller_of(name), omega)


def closed_loop_sigma(P: GeneralizedPlant, K: ct.StateSpace, omega: NDArray[np.float64]
                      ) -> NDArray[np.float64]:
    """σ(T_zw(jω)), largest first, with T_zw closed on the responses of P and K.

    What the closed-loop figures plot
    (:meth:`cltr.generalized.GeneralizedPlant.closed_loop_response`): the closed
    loop's own realization carries the
    compensator's gains (10⁸–10¹⁴) and its response loses digits.
    """
    return np.linalg.svd(P.closed_loop_response(K, omega), compute_uv=False)


#: ω ↦ (L(jω), E(jω)), as :func:`input_recovery` returns it.
LoopResponses = Callable[[ArrayLike], tuple[NDArray[np.complex128], NDArray[np.complex128]]]


def input_recovery(design: LQGLTRDesign) -> LoopResponses:
    """ω ↦ (L(jω), E(jω)) of an input-side design, E = L − KG its recovery error.

    E = M(I + M)⁻¹(I + L) of the full-order observer, evaluated point by point
    (:func:`cltr.observers.recovery_error_response`): the series connection K·G
    carries the filter gains (10⁷–10¹⁰) and its response is accurate to about
    10⁻⁷ of L, which is 10⁻⁴ of an E of 10⁻³. The observer is built once.
    """
    observer = full_order_observer(design.plant, design.Kc, design.Kf)

    def responses(omega: ArrayLike) -> tuple[NDArray[np.complex128], NDArray[np.complex128]]:
        return (frequency_response(design.target_loop, omega),
                recovery_error_response(observer, design.plant, design.Kc, omega))
    return responses


def recovered_loop_response(design: LQGLTRDesign, omega: ArrayLike) -> NDArray[np.complex128]:
    """K(jω)G(jω) of an input-side design, closed on the responses of K and G.

    K is evaluated on its balanced realization
    (:func:`cltr.lti.balanced_frequency_response`) and multiplied by G(jω) at each
    frequency: on the large space structure (K_f ≈ 10¹⁰) this moved by 1.5e-7 between
    BLAS kernels, the series connection's realization by 3e-4 even balanced, and L − E
    cancels wherever the recovery fails.
    """
    return (balanced_frequency_response(design.controller, omega)
            @ frequency_response(design.plant, omega))


def recovery_gap(L: NDArray[np.complex128], E: NDArray[np.complex128]) -> NDArray[np.float64]:
    """σ̄(L − KG)/σ̄(L) = σ̄(E)/σ̄(L) at each frequency."""
    return np.linalg.norm(E, 2, axis=(1, 2)) / np.linalg.norm(L, 2, axis=(1, 2))


def largest_recovery_gap(responses: LoopResponses, grid: NDArray[np.float64],
                         samples: NDArray[np.float64]) -> float:
    """Max σ̄(L − KG)/σ̄(L) over [grid[0], grid[-1]], refined off the grid from ``samples``.

    ``responses`` is :func:`input_recovery` of the design, evaluated at every point
    Brent's method tries.
    """
    def gap(frequency: float) -> float:
        return float(recovery_gap(*responses([frequency]))[0])
    return refined_extremum(gap, grid, kind="max", samples=samples).value


def siso_recovery(design: LQGLTRDesign, omega: NDArray[np.float64], up_to: float
                  ) -> tuple[dict[str, NDArray[np.float64]], float]:
    """Abs L, abs KG and abs(KG − L)/abs(L) on ω, and that ratio's largest value for ω ≤ ``up_to``.

    The arrays are keyed ``L``, ``KG``, ``relative_error``; the largest value is
    refined off the grid (:func:`largest_recovery_gap`). What the SISO recovery
    figures (Figs 4.4, 4.13) state: KG approaches L at low frequency. L and
    L − KG come from :func:`input_recovery`, KG from :func:`recovered_loop_response`.
    """
    responses = input_recovery(design)
    L, E = responses(omega)
    relative = recovery_gap(L, E)
    below = omega <= up_to
    largest = largest_recovery_gap(responses, omega[below], relative[below])
    KG = recovered_loop_response(design, omega)
    return ({"L": np.abs(L[:, 0, 0]), "KG": np.abs(KG[:, 0, 0]), "relative_error": relative},
            largest)


def proved_bracket(search: object) -> NDArray[np.float64]:
    """[γ_lower, γ] of a γ search's result: what the reference data compares as a bracket.

    For a singular D₁₂ (the thesis's H∞/CLTR problems have D₁₂ = 0) this is the
    bracket of the ε-regularized family, whose lower end is
    ``regularized_gamma_lower``: the certificates bound that family, not the
    problem's own infimum.
    """
    regularized = getattr(search, "regularized_gamma_lower", None)
    return floats([search.gamma_lower if regularized is None else regularized, search.gamma])


def floats(value: object) -> NDArray[np.float64]:
    """A value as a float array of at least one dimension (how figures store numbers)."""
    return np.atleast_1d(np.asarray(value, dtype=float))


def root_arrays(name: str, roots: object) -> dict[str, NDArray[np.float64]]:
    """Roots stored as ``<name>_real`` and ``<name>_imag``, in a machine-independent order.

    Sorted by real part rounded to 8 significant digits, then imaginary part,
    so that a conjugate pair whose real parts differ in the last bit keeps its order.

    Examples
    --------
    >>> root_arrays("p", [-1 + 2j, -1 - 2j, -3.0])["p_imag"]
    array([ 0., -2.,  2.])
    """
    values = np.atleast_1d(np.asarray(roots, dtype=complex))
    rounded = np.array([float(f"{x:.8g}") for x in values.real])
    order = np.lexsort((values.imag, rounded))
    return {f"{name}_real": values.real[order], f"{name}_imag": values.imag[order]}
