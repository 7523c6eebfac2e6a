"""Frequency claims off the grid (cltr.extrema), loop responses closed on G and K, and Ξ in LTR."""

from __future__ import annotations

import control as ct
import numpy as np
import pytest

from cltr import CLTRError, lqg_ltr
from cltr.errors import DimensionError, ParameterError
from cltr.extrema import (
    largest_loop_gap,
    loop_gap,
    refined_extremum,
    robust_stability_margin,
    threshold_crossings,
    worst_case_bound,
)
from cltr.lti import frequency_response, loop_sensitivities, loop_sensitivity_responses
from cltr.ltr import kalman_bucy_filter


@pytest.mark.parametrize("zeta", [0.3, 0.05, 0.005])
def test_a_resonance_between_grid_points_is_found_exactly(zeta):
    """The peak of 1/abs(1 − ω² + 2jζω) is 1/(2ζ√(1 − ζ²)) at ω = √(1 − 2ζ²)."""
    peak = refined_extremum(lambda w: 1.0 / abs(1.0 - w**2 + 2j * zeta * w),
                            np.geomspace(0.1, 10.0, 21), kind="max")
    exact = 1.0 / (2.0 * zeta * np.sqrt(1.0 - zeta**2))
    assert peak.value == pytest.approx(exact, rel=1e-8)
    assert peak.at == pytest.approx(np.sqrt(1.0 - 2.0 * zeta**2), rel=1e-5)
    assert peak.grid_value <= peak.value


def test_a_minimum_uses_the_cheap_samples_only_to_locate_it():
    f = lambda x: (x - 2.2) ** 2 + 1.0          # noqa: E731
    grid = np.linspace(0.0, 5.0, 11)
    shifted = [f(x) + 5.0 for x in grid]      # a biased estimate: same shape, wrong values
    result = refined_extremum(f, grid, log=False, samples=shifted)
    assert result.value == pytest.approx(1.0, abs=1e-12)
    assert result.at == pytest.approx(2.2, abs=1e-6)
    assert result.grid_value == pytest.approx(min(shifted))


def test_within_skips_minima_far_above_the_lowest():
    f = lambda x: min((x - 1.0) ** 2, (x - 4.0) ** 2 + 10.0)   # noqa: E731
    result = refined_extremum(f, np.linspace(0.0, 5.0, 9), log=False, within=1.25)
    assert result.at == pytest.approx(1.0, abs=1e-6)


@pytest.mark.parametrize("kwargs, message", [
    (dict(kind="median"), "kind"), (dict(grid=[1.0, 2.0]), "three"),
    (dict(grid=[3.0, 2.0, 1.0]), "increasing"), (dict(grid=[-1.0, 0.0, 1.0]), "positive"),
    (dict(samples=[1.0, 2.0]), "one value per grid point")])
def test_bad_arguments_are_refused_by_name(kwargs, message):
    arguments = dict(grid=[1.0, 2.0, 3.0]) | kwargs
    with pytest.raises(CLTRError, match=message):
        refined_extremum(lambda x: x, **arguments)


def test_the_worst_case_bound_is_the_box_maximum_not_the_grid_maximum():
    """G(s, a) = 1/(s + a) on a ∈ [1, 2] about a₀ = 1.5: abs(G/G₀ − 1) = abs(a₀ − a)/abs(jω + a)."""
    nominal = ct.tf([1.0], [1.0, 1.5])
    model = lambda a: ct.tf([1.0], [1.0, a])    # noqa: E731
    starts = [[1.3], [1.5], [1.7]]             # a grid that misses the corner a = 1
    for omega in (0.0, 0.7, 3.0):
        exact = max(abs(1.5 - a) / abs(1j * omega + a) for a in (1.0, 2.0))
        grid = max(abs(1.5 - a[0]) / abs(1j * omega + a[0]) for a in starts)
        bound = worst_case_bound(model, nominal, [(1.0, 2.0)], omega, starts)
        assert bound == pytest.approx(exact, rel=1e-6)
        assert bound > grid
    with pytest.raises(DimensionError, match="points of the 1-dimensional box"):
        worst_case_bound(model, nominal, [(1.0, 2.0)], 1.0, [[1.0, 2.0]])


def test_the_robust_stability_margin_matches_a_dense_search():
    nominal = ct.tf([1.0], [1.0, 1.5])
    model = lambda a: ct.tf([1.0], [1.0, a])    # noqa: E731
    loop = ct.tf([3.0], [1.0, 0.4, 1.0])
    grid = np.geomspace(0.01, 100.0, 40)
    starts = [[1.0], [1.5], [2.0]]
    coarse = np.array([worst_case_bound(model, nominal, [(1.0, 2.0)], w, starts) for w in grid])
    margin = robust_stability_margin(loop, model, nominal, [(1.0, 2.0)], starts, grid, coarse)
    dense = np.geomspace(0.01, 100.0, 20001)
    inverse = np.abs(1.0 + 1.0 / frequency_response(loop, dense)[:, 0, 0])
    exact_bound = np.maximum(0.5 / np.abs(1j * dense + 1.0), 0.5 / np.abs(1j * dense + 2.0))
    assert margin.value == pytest.approx(np.min(inverse / exact_bound), rel=1e-6)


def test_threshold_crossings_are_roots_to_round_off():
    crossings = threshold_crossings(np.sin, np.linspace(0.5, 7.0, 14), 0.5,
                                    np.sin(np.linspace(0.5, 7.0, 14)))
    assert crossings == pytest.approx([np.pi / 6, 5 * np.pi / 6, np.pi / 6 + 2 * np.pi],
                                      abs=1e-10)


def test_loop_gap_and_its_largest_value():
    target = ct.tf([1.0], [1.0, 0.0])
    recovered = ct.tf([1.0], [1.0, 0.0]) * ct.tf([10.0], [1.0, 10.0])
    # abs(L − KG)/abs(L) = abs(jω/(jω + 10)) rises to one; relative to abs(1 + L) it peaks
    assert loop_gap(target, recovered, 10.0) == pytest.approx(1 / np.sqrt(2), rel=1e-12)
    largest = largest_loop_gap(target, recovered, np.geomspace(0.01, 1e4, 30))
    assert largest.value == pytest.approx(1.0, abs=1e-6)
    with pytest.raises(ParameterError, match="relative_to"):
        loop_gap(target, recovered, 1.0, relative_to="output")


def test_loop_responses_agree_with_the_closed_loop_and_sum_to_identity():
    G = ct.ss(ct.tf([1.0, 2.0], [1.0, 0.6, 4.0, 1.0]))
    K = ct.ss(ct.tf([5.0, 1.0], [1.0, 8.0]))
    omega = np.geomspace(0.01, 100.0, 50)
    S, T = loop_sensitivity_responses(G, K, omega)
    loops = loop_sensitivities(G, K)
    assert np.allclose(S, frequency_response(loops.S, omega), rtol=1e-10, atol=1e-13)
    assert np.allclose(S + T, np.eye(1))


def test_loop_responses_stay_accurate_with_enormous_gains():
    """A stable first-order plant closed by K = k/(s + 1) with k = 10¹⁴: S is known exactly."""
    k = 1e14
    G = ct.ss([[-1.0]], [[1.0]], [[1.0]], [[0.0]])
    K = ct.ss([[-1.0]], [[k]], [[1.0]], [[0.0]])
    omega = np.array([0.1, 1.0, 10.0])
    S, _ = loop_sensitivity_responses(G, K, omega)
    s = 1j * omega
    exact = 1.0 / (1.0 + k / (s + 1.0) ** 2)
    assert np.allclose(S[:, 0, 0], exact, rtol=1e-9)


def test_process_noise_enters_the_filter_riccati_equation():
    G = ct.ss([[0.0, 1.0], [-2.0, -0.5]], [[0.0], [1.0]], [[1.0, 0.0]], [[0.0]])
    plain = kalman_bucy_filter(G, 10.0)
    zero = kalman_bucy_filter(G, 10.0, np.zeros((2, 2)))
    assert np.allclose(plain.Kf, zero.Kf)
    Xi = np.array([[3.0, 1.0], [1.0, 2.0]])
    noisy = kalman_bucy_filter(G, 10.0, Xi)
    P = noisy.riccati.X
    residual = G.A @ P + P @ G.A.T - P @ G.C.T @ G.C @ P + Xi + 100.0 * G.B @ G.B.T
    assert np.abs(residual).max() < 1e-9 * np.abs(P).max()
    assert np.allclose(noisy.Kf, P @ G.C.T)
    assert np.allclose(noisy.Rw, Xi + 100.0 * G.B @ G.B.T)


@pytest.mark.parametrize("Xi, message", [
    (np.array([[1.0, 2.0], [0.0, 1.0]]), "symmetric"), (-np.eye(2), "semidefinite"),
    (np.eye(3), "shape"), (np.array([[np.nan, 0.0], [0.0, 1.0]]), "NaN")])
def test_a_bad_process_noise_is_refused_by_name(Xi, message):
    G = ct.ss([[0.0, 1.0], [-2.0, -0.5]], [[0.0], [1.0]], [[1.0, 0.0]], [[0.0]])
    with pytest.raises(CLTRError, match=message):
        kalman_bucy_filter(G, 10.0, Xi)


def test_process_noise_belongs_to_the_input_side():
    G = ct.ss([[0.0, 1.0], [-2.0, -0.5]], [[0.0], [1.0]], [[1.0, 0.0]], [[0.0]])
    design = lqg_ltr(G, [[1.0, 1.0]], 1.0, q=1e3, process_noise=np.eye(2))
    assert np.allclose(design.kbf.Rw, np.eye(2) + 1e6 * G.B @ G.B.T)
    with pytest.raises(ParameterError, match="input-side"):
        lqg_ltr(G, [[1.0, 1.0]], 1.0, q=1e3, side="output", process_noise=np.eye(2))
