"""Frequency-domain claims checked off the grid: refined extrema and worst-case uncertainty.

A statement such as "abs(1 + L⁻¹(jω)) > Δ(ω) at all ω" or "abs(KG − L) ≤ 0.3 abs(1 + L)"
is a claim about an extremum over frequency. Sampling it on a grid only bounds the
extremum from one side, and a lightly damped resonance falls between grid points.
:func:`refined_extremum` evaluates on the grid and then polishes every local
extremum by Brent's method between its neighbouring grid points (on log ω by
default), so the value it returns is the extremum to ``xtol`` unless two extrema
share one grid interval. :func:`worst_case_bound` does the same for the inner
maximum of a multiplicative uncertainty bound over a box of plant parameters,
Δ(ω) = max over β of abs(G(jω, β)/G_o(jω) − 1) (section 4.2.2, and l_m(θ) of
section 3.7), starting a bounded quasi-Newton search from the best grid points.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike
from scipy.optimize import brentq, minimize, minimize_scalar

from cltr.errors import DimensionError, ParameterError
from cltr.lti import frequency_response
from cltr.validation import SystemLike

__all__ = ["Extremum", "largest_loop_gap", "loop_gap", "margin_function", "refined_extremum",
           "robust_stability_margin", "threshold_crossings", "worst_case_bound"]


@dataclass(frozen=True)
class Extremum:
    """An extremum of f over an interval, refined from a grid.

    ``value`` and ``at`` are the refined extremum and where it is;
    ``grid_value`` and ``grid_at`` the best grid sample (of ``samples`` when
    given), kept to show what the refinement changed.
    """

    value: float
    at: float
    grid_value: float
    grid_at: float


def refined_extremum(f: Callable[[float], float], grid: ArrayLike, *, kind: str = "min",
                     log: bool = True, xtol: float = 1e-10, samples: ArrayLike | None = None,
                     within: float | None = None, keep: int | None = None) -> Extremum:
    """The minimum (or maximum) of f over [grid[0], grid[-1]], grid points refined by Brent.

    Every interior local extremum of the sampled values, and the best end
    point, is polished by bounded Brent minimization between its neighbours;
    the best result is returned.

    Parameters
    ----------
    f
        A scalar function of one argument (a frequency).
    grid
        Increasing sample points (positive when ``log``).
    kind
        ``"min"`` or ``"max"``.
    log
        Refine in log f-argument (frequencies spanning decades).
    xtol
        Brent's tolerance on the (log) argument.
    samples
        Values of a cheaper estimate of f on the grid (e.g. a vectorized
        evaluation), used only to locate the candidate extrema; f itself is
        evaluated at each candidate and in each refinement.
    within
        Refine only the local extrema whose sample lies within this factor of
        the best sample (e.g. 1.25: minima at most 25 % above the lowest); all
        of them when omitted.
    keep
        Refine only this many of those extrema, the best samples first (a flat
        peak whose round-off makes every grid point a local extremum then costs
        ``keep`` refinements, not one per point); all of them when omitted.

    Raises
    ------
    ParameterError
        If ``kind`` is neither, or the grid has fewer than three points, is not
        increasing, or is not positive with ``log``.
    DimensionError
        If ``samples`` does not match the grid.

    Examples
    --------
    >>> peak = refined_extremum(lambda w: 1 / abs(1 - w**2 + 0.02j * w), [0.5, 0.9, 1.3, 2.0],
    ...                         kind="max")
    >>> round(peak.value, 4), round(peak.at, 4), round(peak.grid_value, 4)
    (50.0025, 0.9999, 5.2397)
    """
    if kind not in ("min", "max"):
        raise ParameterError(f"kind must be 'min' or 'max', got {kind!r}")
    points = np.asarray(grid, dtype=float).ravel()
    if points.size < 3 or np.any(np.diff(points) <= 0):
        raise ParameterError("the grid needs at least three increasing points")
    if log and points[0] <= 0:
        raise ParameterError("a log-refined grid must be positive")
    sign = 1.0 if kind == "min" else -1.0
    if samples is None:
        values = np.array([sign * f(x) for x in points])
    else:
        values = sign * np.asarray(samples, dtype=float).ravel()
        if values.shape != points.shape:
            raise DimensionError("samples must have one value per grid point")
    candidates = {int(np.argmin(values))}
    interior = (values[1:-1] <= values[:-2]) & (values[1:-1] <= values[2:])
    candidates |= {int(i) + 1 for i in np.flatnonzero(interior)}
    if within is not None:
        best_sample = float(values.min())
        limit = best_sample * within ** (1.0 if best_sample >= 0 else -1.0)
        candidates = {index for index in candidates if values[index] <= limit}
    if keep is not None:
        candidates = set(sorted(candidates, key=lambda index: values[index])[:max(keep, 1)])
    to_x = np.exp if log else (lambda u: u)
    coordinates = np.log(points) if log else points
    exact = {index: sign * f(float(points[index])) for index in candidates}
    first = min(exact, key=exact.get)
    best_value, best_at = exact[first], float(points[first])
    for index in sorted(candidates):
        low = coordinates[max(index - 1, 0)]
        high = coordinates[min(index + 1, points.size - 1)]
        result = minimize_scalar(lambda u: sign * f(float(to_x(u))), bounds=(low, high),
                                 method="bounded", options={"xatol": xtol})
        if result.fun < best_value:
            best_value, best_at = float(result.fun), float(to_x(result.x))
    grid_index = int(np.argmin(values))
    return Extremum(value=sign * best_value, at=best_at,
                    grid_value=sign * float(values[grid_index]), grid_at=float(points[grid_index]))


def worst_case_bound(model: Callable[..., SystemLike], nominal: SystemLike,
                     box: Sequence[tuple[float, float]], omega: float,
                     starts: Sequence[Sequence[float]], keep: int = 3) -> float:
    """Δ(ω) = max over β in ``box`` of abs(G(jω, β)/G_o(jω) − 1), refined from grid points.

    ``model(*β)`` is the plant at parameters β (continuous, or discrete with
    z = e^{jωT}); ``starts`` are grid points of the box (the family a grid bound
    uses), of which the ``keep`` best start a bounded L-BFGS-B search.

    Raises
    ------
    DimensionError
        If a start does not have one coordinate per box side.
    """
    box = [(float(low), float(high)) for low, high in box]
    starts = np.asarray(starts, dtype=float)
    if starts.ndim != 2 or starts.shape[1] != len(box):
        raise DimensionError(f"starts must be points of the {len(box)}-dimensional box")
    G0 = frequency_response(nominal, [omega])[0, 0, 0]

    def deviation(beta: np.ndarray) -> float:
        return float(abs(frequency_response(model(*beta), [omega])[0, 0, 0] / G0 - 1.0))
    values = np.array([deviation(beta) for beta in starts])
    best = float(values.max())
    for index in np.argsort(values)[::-1][:keep]:
        result = minimize(lambda beta: -deviation(beta), starts[index], method="L-BFGS-B",
                          bounds=box)
        best = max(best, float(-result.fun))
    return best


def robust_stability_margin(loop: SystemLike, model: Callable[..., SystemLike],
                            nominal: SystemLike, box: Sequence[tuple[float, float]],
                            starts: Sequence[Sequence[float]], grid: ArrayLike,
                            grid_bound: ArrayLike, within: float | None = 1.25) -> Extremum:
    """The smallest abs(1 + L⁻¹(jω)) / Δ(ω) over ω, Δ the worst case over the parameter box.

    The robust-stability test of multiplicative uncertainty at the loop's
    input (section 2.4; l_m(θ) of section 3.7 for a discrete loop): the loop is
    stable for every plant of the box if the value exceeds one. ``grid_bound``
    is Δ on ``grid`` from the ``starts`` family alone (a lower bound of Δ), used
    to locate the minima; at the candidates and in the refinement Δ is
    :func:`worst_case_bound`. Minima sampled more than ``within`` above the
    lowest are not refined (the box maximum raises Δ by far less than 25 % over
    the grid's on the thesis's examples; pass ``None`` to refine all).
    """
    margin = margin_function(loop, model, nominal, box, starts)
    grid = np.asarray(grid, dtype=float)
    sampled = np.abs(1.0 + 1.0 / frequency_response(loop, grid)[:, 0, 0])
    return refined_extremum(margin, grid, samples=sampled / np.asarray(grid_bound, dtype=float),
                            within=within)


def margin_function(loop: SystemLike, model: Callable[..., SystemLike], nominal: SystemLike,
                    box: Sequence[tuple[float, float]], starts: Sequence[Sequence[float]]
                    ) -> Callable[[float], float]:
    """ω ↦ abs(1 + L⁻¹(jω)) / Δ(ω) with Δ from :func:`worst_case_bound` (one frequency)."""
    def margin(omega: float) -> float:
        response = frequency_response(loop, [omega])[0, 0, 0]
        return float(abs(1.0 + 1.0 / response)
                     / worst_case_bound(model, nominal, box, omega, starts))
    return margin


def threshold_crossings(f: Callable[[float], float], grid: ArrayLike, level: float,
                        samples: ArrayLike) -> list[float]:
    """Where f crosses ``level``, by Brent's root finder between grid points that bracket it.

    ``samples`` (a cheaper estimate of f on the grid) locates the brackets; f
    decides each: a bracket where f itself does not change sign is dropped.
    """
    points = np.asarray(grid, dtype=float).ravel()
    above = np.asarray(samples, dtype=float).ravel() > level
    crossings = []
    for index in np.flatnonzero(above[1:] != above[:-1]):
        low, high = float(points[index]), float(points[index + 1])
        if (f(low) - level) * (f(high) - level) < 0:
            crossings.append(float(brentq(lambda x: f(x) - level, low, high, xtol=1e-12)))
    return crossings


def loop_gap(target: SystemLike, recovered: SystemLike, omega: float, *,
             relative_to: str = "target") -> float:
    """How far a recovered loop is from its target at one frequency, relatively.

    σ̄(L − KG)/σ̄(L) (``relative_to="target"``) or σ̄(L − KG)/σ̲(I + L)
    (``"return difference"``), at s = jω or z = e^{jωT}; for a SISO loop
    abs(KG − L)/abs(L) and abs(KG − L)/abs(1 + L).

    Raises
    ------
    ParameterError
        If ``relative_to`` is neither.

    Examples
    --------
    >>> round(loop_gap(([[-1.0]], [[1.0]], [[1.0]], [[0.0]]),
    ...                ([[-1.0]], [[1.0]], [[1.1]], [[0.0]]), 0.0), 6)
    0.1
    """
    if relative_to not in ("target", "return difference"):
        raise ParameterError(f"relative_to must be 'target' or 'return difference', "
                             f"got {relative_to!r}")
    L = frequency_response(target, [omega])[0]
    KG = frequency_response(recovered, [omega])[0]
    gap = np.linalg.norm(L - KG, 2)
    if relative_to == "target":
        return float(gap / np.linalg.norm(L, 2))
    return float(gap / np.linalg.svd(np.eye(L.shape[0]) + L, compute_uv=False).min())


def largest_loop_gap(target: SystemLike, recovered: SystemLike, grid: ArrayLike, *,
                     relative_to: str = "target", samples: ArrayLike | None = None) -> Extremum:
    """The largest :func:`loop_gap` over [grid[0], grid[-1]], refined from the grid."""
    return refined_extremum(lambda omega: loop_gap(target, recovered, omega,
                                                   relative_to=relative_to),
                            grid, kind="max", samples=samples)
