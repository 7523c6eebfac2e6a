"""Linear time-invariant tools: frequency responses, loop functions, crossings, bandwidth.

Everything here takes python-control systems (or ``(A, B, C, D)`` tuples) and
returns python-control systems or plain arrays. The exact norms are in
:mod:`cltr.norms`, realizations in :mod:`cltr.realization` and the
realization-invariant comparison of two systems in :mod:`cltr.comparison`.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import NamedTuple

import control as ct
import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.optimize import brentq

from cltr.errors import DimensionError
from cltr.realization import balanced
from cltr.validation import (
    SystemLike,
    as_statespace,
    domain_of,
    is_numerically_singular,
    sample_period,
    unstable_region,
)

__all__ = [
    "InternalStability",
    "balanced_frequency_response",
    "bandwidth",
    "crossing_frequencies",
    "frequency_grid",
    "frequency_response",
    "internal_stability",
    "is_stable",
    "loop_sensitivities",
    "loop_sensitivity_responses",
    "named_controller",
    "singular_values",
]


# ----------------------------------------------------------------------------- controllers

def named_controller(K: ct.StateSpace, measured: str = "e") -> ct.StateSpace:
    """``K`` with its signals named: inputs ``e[i]`` (or ``y[i]``), outputs ``u[i]``.

    ``measured`` is ``"e"`` for a loop-shaping controller (u = K e, e = r − y) and
    ``"y"`` for an H∞ controller of a generalized plant (u = K y, y the
    measurement; for :func:`cltr.generalized.augment` y = e). The states are
    ``xk[i]``. Connect it by these names with ``control.interconnect``.

    Examples
    --------
    >>> K = named_controller(ct.ss([[-1.0]], [[1.0]], [[2.0]], [[0.0]]))
    >>> K.input_labels, K.output_labels, K.name
    (['e[0]'], ['u[0]'], 'K')
    """
    return ct.ss(K.A, K.B, K.C, K.D, K.dt, name="K",
                 inputs=[f"{measured}[{i}]" for i in range(K.ninputs)],
                 outputs=[f"u[{i}]" for i in range(K.noutputs)],
                 states=[f"xk[{i}]" for i in range(K.nstates)])


# ----------------------------------------------------------------------------- frequency response

def frequency_grid(*systems: SystemLike, points: int = 400, decades_beyond: float = 2.0
                   ) -> NDArray[np.float64]:
    """A logarithmic frequency grid (rad/s) covering the dynamics of ``systems``.

    The grid spans ``decades_beyond`` decades below the slowest and above the
    fastest nonzero pole or zero; for discrete systems it stops at the Nyquist
    frequency π/T.

    Examples
    --------
    >>> w = frequency_grid(([[-10.0]], [[1.0]], [[1.0]], [[0.0]]), points=5)
    >>> w.round(3)
    array([1.e-01, 1.e+00, 1.e+01, 1.e+02, 1.e+03])
    """
    magnitudes, nyquist = [], np.inf
    for sys in systems:
        G = as_statespace(sys)
        roots = G.poles()
        if domain_of(G) == "discrete":
            T = sample_period(G)
            nyquist = min(nyquist, np.pi / T)
            roots = np.log(roots[np.abs(roots) > 0].astype(complex)) / T
        magnitudes.extend(np.abs(roots[np.abs(roots) > 1e-12]))
    low, high = (min(magnitudes), max(magnitudes)) if magnitudes else (1.0, 1.0)
    start = np.floor(np.log10(low) - decades_beyond)
    stop = np.ceil(np.log10(high) + decades_beyond)
    if np.isfinite(nyquist):
        stop = min(stop, np.log10(nyquist))
    return np.minimum(np.logspace(start, stop, points), nyquist)   # 10**log10(π/T) can round up


def frequency_response(sys: SystemLike, omega: ArrayLike) -> NDArray[np.complex128]:
    """Complex frequency response, shape ``(len(omega), outputs, inputs)``.

    Continuous systems are evaluated at s = jω, discrete ones at z = e^{jωT}
    (python-control's ``frequency_response``), in the order ``omega`` is given
    (python-control sorts the frequencies; negative ones are allowed).

    Examples
    --------
    >>> frequency_response(([[-1.0]], [[1.0]], [[1.0]], [[0.0]]), [1.0]).round(6)
    array([[[0.5-0.5j]]])
    >>> frequency_response(([[-1.0]], [[1.0]], [[1.0]], [[0.0]]), [1.0, -1.0])[:, 0, 0].round(6)
    array([0.5-0.5j, 0.5+0.5j])
    """
    G = as_statespace(sys, name="sys")
    omega = np.atleast_1d(np.asarray(omega, dtype=float))
    order = np.argsort(omega, kind="stable")
    response = G.frequency_response(omega[order], squeeze=False)
    values = np.moveaxis(np.asarray(response.complex), -1, 0)
    result = np.empty_like(values)
    result[order] = values
    return result


def balanced_frequency_response(sys: SystemLike, omega: ArrayLike) -> NDArray[np.complex128]:
    """:func:`frequency_response` of ``sys`` on its power-of-two balanced realization.

    The scaling is exact (:func:`cltr.realization.balance_states`), so the transfer
    function is the same; a compensator with gains of 10¹⁴–10¹⁶ is evaluated far more
    accurately on it than on the realization a design formula returned.

    Examples
    --------
    >>> K = ct.ss([[-1.0]], [[1e8]], [[1e-8]], [[0.0]])
    >>> balanced_frequency_response(K, [0.0]).real.round(12)
    array([[[1.]]])
    """
    return frequency_response(balanced(sys), omega)


def singular_values(sys: SystemLike, omega: ArrayLike) -> NDArray[np.float64]:
    """Singular values σ_i(G(jω)), largest first, shape ``(len(omega), min(p, m))``.

    Examples
    --------
    >>> G = ([[-1.0, 0.0], [0.0, -2.0]], [[1.0, 0.0], [0.0, 1.0]], [[1.0, 0.0], [0.0, 3.0]],
    ...      [[0.0, 0.0], [0.0, 0.0]])
    >>> singular_values(G, [0.0]).round(6)
    array([[1.5, 1. ]])
    """
    return np.linalg.svd(frequency_response(sys, omega), compute_uv=False)


# ----------------------------------------------------------------------------- loop functions

@dataclass(frozen=True)
class InternalStability:
    """The 2×2 block transfer matrix of eq. (2.3.2-1) and its stability.

    Attributes
    ----------
    closed_loop
        The system from ``[r; u']`` to ``[y; u]``: its four blocks are
        G K(I+GK)⁻¹, (I+GK)⁻¹G, K(I+GK)⁻¹ and −K(I+GK)⁻¹G.
    poles
        Eigenvalues of the closed-loop state matrix (plant states then
        controller states).
    stable
        True when every pole lies in the open left half plane (continuous) or
        the open unit disc (discrete).
    plant_outputs
        The number p of plant outputs (the size of y and of r).
    """

    closed_loop: ct.StateSpace
    poles: NDArray[np.complex128]
    stable: bool
    plant_outputs: int

    def block(self, output: str, input: str) -> ct.StateSpace:
        """One block of (2.3.2-1): ``output`` in {"y", "u"}, ``input`` in {"r", "u'"}."""
        if output not in ("y", "u") or input not in ("r", "u'"):
            raise DimensionError("blocks are named by output 'y' or 'u' and input 'r' or \"u'\"")
        p = self.plant_outputs
        rows = slice(0, p) if output == "y" else slice(p, None)
        cols = slice(0, p) if input == "r" else slice(p, None)
        sys = self.closed_loop
        return ct.ss(sys.A, sys.B[:, cols], sys.C[rows, :], sys.D[rows, cols], sys.dt)


def internal_stability(G: SystemLike, K: SystemLike) -> InternalStability:
    """Interconnect plant and controller as in Fig. 2.3 and test internal stability.

    The loop is y = G(u + u'), u = K(r − y): negative feedback with the error
    e = r − y, the sign convention of every :mod:`cltr` controller. The result
    holds the 2×2 block transfer matrix of eq. (2.3.2-1); the loop is
    internally stable when all its poles are stable [22].

    Raises
    ------
    DimensionError
        If G and K do not fit (K must have as many inputs as G has outputs and
        the reverse), or the loop is ill-posed (I + D_G D_K singular).

    Examples
    --------
    >>> G = ([[1.0]], [[1.0]], [[1.0]], [[0.0]])          # unstable 1/(s − 1)
    >>> K = 3.0                                            # static gain
    >>> result = internal_stability(G, K)
    >>> result.stable, result.poles.real.round(6)
    (True, array([-2.]))
    """
    Gs = as_statespace(G, name="G")
    Ks = as_statespace(K, name="K", domain=domain_of(Gs))
    if Ks.ninputs != Gs.noutputs or Ks.noutputs != Gs.ninputs:
        raise DimensionError(
            f"K must map the {Gs.noutputs} outputs of G to its {Gs.ninputs} inputs; "
            f"K has {Ks.ninputs} inputs and {Ks.noutputs} outputs")
    closed = _closed_loop_2x2(Gs, Ks)
    poles = np.linalg.eigvals(closed.A) if closed.A.size else np.array([], dtype=complex)
    stable = not bool(unstable_region(poles, domain_of(Gs)).any())
    return InternalStability(closed_loop=closed, poles=poles, stable=stable,
                             plant_outputs=Gs.noutputs)


def _closed_loop_2x2(G: ct.StateSpace, K: ct.StateSpace) -> ct.StateSpace:
    """State-space realization of (2.3.2-1) from inputs [r; u'] to outputs [y; u]."""
    p, m = G.noutputs, G.ninputs
    ng, nk = G.nstates, K.nstates
    loop = np.eye(p) + G.D @ K.D
    if is_numerically_singular(loop):
        raise DimensionError("the feedback loop is ill-posed: I + D_G D_K is singular")
    # y = Cy x + Dy w with x = [x_G; x_K], w = [r; u'].
    Cy = np.linalg.solve(loop, np.hstack([G.C, G.D @ K.C]))
    Dy = np.linalg.solve(loop, np.hstack([G.D @ K.D, G.D]))
    Ce, De = -Cy, np.hstack([np.eye(p), np.zeros((p, m))]) - Dy
    Cu, Du = np.hstack([np.zeros((m, ng)), K.C]) + K.D @ Ce, K.D @ De
    Dv = Du + np.hstack([np.zeros((m, p)), np.eye(m)])
    A = np.block([[G.A, np.zeros((ng, nk))], [np.zeros((nk, ng)), K.A]])
    A = A + np.vstack([G.B @ Cu, K.B @ Ce])
    B = np.vstack([G.B @ Dv, K.B @ De])
    return ct.ss(A, B, np.vstack([Cy, Cu]), np.vstack([Dy, Du]), G.dt)


class LoopSensitivities(NamedTuple):
    """S = (I + GK)⁻¹ and T = GK(I + GK)⁻¹ (eqs. 2.3.1-4 and 2.3.1-5)."""

    S: ct.StateSpace
    T: ct.StateSpace


def loop_sensitivities(G: SystemLike, K: SystemLike) -> LoopSensitivities:
    """Output sensitivity S = (I+GK)⁻¹ and complementary sensitivity T = GK(I+GK)⁻¹.

    Both share the realization of the internally-stable loop of
    :func:`internal_stability`, so S + T = I holds exactly (eq. 2.3.1-6).

    Examples
    --------
    >>> G = ([[-1.0]], [[1.0]], [[1.0]], [[0.0]])
    >>> S, T = loop_sensitivities(G, 4.0)
    >>> round(float(T.dcgain()), 6), round(float(S.dcgain()), 6)
    (0.8, 0.2)
    """
    T = internal_stability(G, K).block("y", "r")
    S = ct.ss(T.A, T.B, -T.C, np.eye(T.noutputs) - T.D, T.dt)
    return LoopSensitivities(S=S, T=T)


def loop_sensitivity_responses(G: SystemLike, K: SystemLike, omega: ArrayLike
                               ) -> tuple[NDArray[np.complex128], NDArray[np.complex128]]:
    """S(jω) = (I + G(jω)K(jω))⁻¹ and T(jω) = I − S(jω), closed on the frequency responses.

    The closed loop's realization carries the compensator's gains in its A
    matrix; with gains of 10¹⁵ (the large-space-structure designs near their
    optimum) evaluating it directly loses digits — 9 % of σ̄(S) where it is
    −44 dB. Here G and K are evaluated separately, K on its power-of-two balanced
    realization (:func:`cltr.realization.balance_states`, exact scaling), and
    the loop is closed on the p × p matrices at each frequency. Arrays of shape
    ``(len(omega), p, p)``.

    Examples
    --------
    >>> S, T = loop_sensitivity_responses(([[-1.0]], [[1.0]], [[1.0]], [[0.0]]), 4.0, [0.0])
    >>> round(float(S[0, 0, 0].real), 6), round(float(T[0, 0, 0].real), 6)
    (0.2, 0.8)
    """
    plant = as_statespace(G, name="G")
    controller = as_statespace(K, name="K", domain=domain_of(plant))
    loop = frequency_response(plant, omega) @ balanced_frequency_response(controller, omega)
    identity = np.eye(loop.shape[1])
    S = np.linalg.inv(identity + loop)
    return S, identity - S


# ----------------------------------------------------------------------------- stability, bandwidth

def is_stable(sys: SystemLike) -> bool:
    """True when every pole is in the open LHP (continuous) or open unit disc (discrete).

    A pole on the boundary (an integrator, say) counts as unstable.

    Examples
    --------
    >>> is_stable(([[-1.0]], [[1.0]], [[1.0]], [[0.0]]))
    True
    >>> is_stable(([[0.0]], [[1.0]], [[1.0]], [[0.0]]))
    False
    """
    G = as_statespace(sys, name="sys")
    return not bool(unstable_region(G.poles(), domain_of(G)).any())


def crossing_frequencies(sys: SystemLike, level: float, *, which: str = "max",
                         omega: ArrayLike | None = None) -> NDArray[np.float64]:
    """Frequencies where σ̄ (``which="max"``) or σ̲ (``"min"``) of G(jω) equals ``level``.

    Crossings are bracketed on ``omega`` and each is refined to machine
    precision with Brent's method. The default grid is :func:`frequency_grid`
    with 4000 points, extended a decade at a time at either end (up to 12
    decades) while the response there is still moving towards ``level``, since
    beyond the last pole it is monotone and can cross only once more.

    Examples
    --------
    >>> G = ([[-1.0]], [[1.0]], [[10.0]], [[0.0]])       # 10/(s + 1)
    >>> crossing_frequencies(G, 1.0).round(6)
    array([9.949874])
    """
    G = balanced(sys)          # the same response, evaluated far more accurately at high gain
    index = {"max": 0, "min": -1}[which]

    def excess(w: ArrayLike) -> NDArray[np.float64]:
        return singular_values(G, w)[:, index] - level

    if omega is None:
        grid = _extend_towards_level(G, frequency_grid(G, points=4000), excess)
    else:
        grid = np.asarray(omega, dtype=float)
    values = excess(grid)
    roots = [brentq(lambda w: float(excess([w])[0]), grid[i], grid[i + 1],
                    xtol=1e-14 * grid[i + 1], rtol=1e-14)
             for i in np.flatnonzero(np.sign(values[:-1]) * np.sign(values[1:]) < 0)]
    roots.extend(grid[values == 0.0])
    return np.sort(np.asarray(roots, dtype=float))


def _extend_towards_level(G: ct.StateSpace, grid: NDArray[np.float64],
                          excess: Callable[[ArrayLike], NDArray[np.float64]],
                          max_decades: int = 12) -> NDArray[np.float64]:
    """Add decades at the ends of ``grid`` while the response there still nears the level."""
    nyquist = np.pi / sample_period(G) if domain_of(G) == "discrete" else np.inf

    def extend(edge: float, factor: float) -> float:
        for _ in range(max_decades):
            step = min(edge * factor, nyquist)
            if step == edge:
                break
            inner, outer = excess([edge, step])
            if np.sign(inner) != np.sign(outer):
                return step
            if abs(outer) >= abs(inner):
                break
            edge = step
        return edge

    low, high = extend(grid[0], 0.1), extend(grid[-1], 10.0)
    if (low, high) == (grid[0], grid[-1]):
        return grid
    per_decade = grid.size / max(np.log10(grid[-1] / grid[0]), 1.0)
    return np.logspace(np.log10(low), np.log10(high),
                       int(np.ceil(per_decade * np.log10(high / low))) + 1)


def bandwidth(T: SystemLike, *, ratio: float = 1 / np.sqrt(2), omega: ArrayLike | None = None
              ) -> float:
    """Closed-loop bandwidth: the first ω where σ̄(T(jω)) falls to ``ratio``·σ̄(T(0)).

    The default ratio 1/√2 is the half-power (−3.01 dB) bandwidth. Returns
    ``inf`` if σ̄(T) never falls that far on the grid.

    Examples
    --------
    >>> round(bandwidth(([[-2.0]], [[2.0]], [[1.0]], [[0.0]])), 12)   # 2/(s + 2)
    2.0
    """
    G = as_statespace(T, name="T")
    low = float(singular_values(G, [0.0])[0, 0])
    crossings = crossing_frequencies(G, low * ratio, omega=omega)
    return float(crossings[0]) if crossings.size else float("inf")
