"""What every figure function of the reproduction returns, and the helpers they share.

Each figure function of :mod:`cltr.thesis` returns a :class:`FigureData`: the
``arrays`` are deterministic to far better than the reference tolerance and are
compared with ``data/reference/`` by the notebooks; the ``diagnostics`` are
round-off-level checks (identities that hold exactly in exact arithmetic), shown
and bounded but not stored, because their last digits depend on the machine.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import control as ct
import numpy as np
from numpy.typing import NDArray

from cltr.extrema import largest_loop_gap
from cltr.hinf import HinfDesign
from cltr.lti import frequency_response, loop_sensitivities, loop_sensitivity_responses
from cltr.ltr import LQGLTRDesign
from cltr.recovery import HinfCLTRDesign

__all__ = ["ComparedDesigns", "FigureData", "floats", "root_arrays", "siso_recovery"]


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


def siso_recovery(target: ct.StateSpace, recovered: ct.StateSpace, omega: NDArray[np.float64],
                  up_to: float) -> tuple[dict[str, NDArray[np.float64]], float]:
    """Abs L, abs KG and abs(KG − L)/abs(L) on ω, and that ratio's largest value for ω ≤ ``up_to``.

    The arrays are keyed ``L``, ``KG``, ``relative_error``; the largest value is
    refined off the grid (:func:`cltr.extrema.largest_loop_gap`). What the SISO
    recovery figures (Figs 4.4, 4.13) state: KG approaches L at low frequency.
    """
    L = frequency_response(target, omega)[:, 0, 0]
    KG = frequency_response(recovered, omega)[:, 0, 0]
    relative = np.abs(KG - L) / np.abs(L)
    below = omega <= up_to
    largest = largest_loop_gap(target, recovered, omega[below], samples=relative[below])
    return {"L": np.abs(L), "KG": np.abs(KG), "relative_error": relative}, largest.value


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
