"""H∞/CLTR: perfect recovery for stable plants, origin shifts, approximate recovery."""

from __future__ import annotations

import control as ct
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from cltr import (
    GeneralizedPlant,
    PlantAssumptionError,
    appendix_a_observer,
    augment,
    hinf_cltr,
    minimum_norm_observer_gain,
    singular_values,
)
from cltr.lti import frequency_response, is_stable
from cltr.recovery import observer_compensator, recovery_error_system

WS = ct.tf([1.0], [1.0, 0.01])
WT = ct.tf([1.0, 1.0], [1.0, 100.0])


def stable_plant(seed: int) -> ct.StateSpace:
    rng = np.random.default_rng(seed)
    order = int(rng.integers(1, 4))
    poles = -rng.uniform(0.2, 20.0, order)
    return ct.ss(ct.tf([rng.uniform(1.0, 20.0) * np.prod(-poles)], np.poly(poles)))


@settings(max_examples=15)
@given(seed=st.integers(0, 10_000), control_weight=st.booleans())
def test_stable_plants_are_recovered_to_rounding(seed, control_weight):
    P = augment(stable_plant(seed), ws=WS, wks=0.01 if control_weight else None, wt=WT)
    design = hinf_cltr(P, tol=1e-3)
    assert design.recovery == "perfect"
    np.testing.assert_array_equal(design.Kf, P.B1)
    relative = design.recovery_error / design.closed_loop_norm
    if control_weight:
        assert relative <= 1e-8
    else:
        # D12 = 0: the ε route gives |K_c| of 1e9–1e10, and the measured error is
        # rounding in the closed loop's evaluation, ~1e-17–1e-16 × max|K_c| (1e-8–2e-7)
        assert relative <= 1e-15 * np.abs(design.Kc).max()
    # internal stability: both A − B2Kc and A − KfC2 are stable
    assert np.all(np.linalg.eigvals(P.A - P.B2 @ design.Kc).real < 0)
    assert np.all(np.linalg.eigvals(P.A - design.Kf @ P.C2).real < 0)
    # ‖T_cs‖∞ < γ is guaranteed; T_c inherits it. The recovery error is measured on the
    # error-coordinate realization, where it is exactly zero here, so the two norms differ
    # only by the rounding of evaluating each loop — the same ~1e-15 × max|K_c| as above.
    assert design.state_feedback.closed_loop_norm < design.gamma
    rounding = max(1e-12, 1e-15 * np.abs(design.Kc).max())
    assert design.closed_loop_norm <= design.state_feedback.closed_loop_norm * (1 + rounding) + (
        design.recovery_error)


def test_controller_sign_convention_closes_the_thesis_loop():
    G = stable_plant(7)
    P = augment(G, ws=WS, wks=0.01, wt=WT)
    # At twice the optimal level (0.107) the gains are moderate, so the two evaluations
    # agree to 1e-9; near the optimum ‖K_c‖ reaches 10⁸ and they agree only to ~1e-8.
    design = hinf_cltr(P, 0.2)
    # K(s) = −K_c(sI − A + B2K_c + K_fC2)⁻¹K_f, used as u = K e with e = r − y
    s = 3.0j
    expected = -design.Kc @ np.linalg.solve(
        s * np.eye(P.n) - P.A + P.B2 @ design.Kc + design.Kf @ P.C2, design.Kf)
    np.testing.assert_allclose(design.controller(s), expected, rtol=1e-9)
    w = np.logspace(-3, 3, 40)
    g = frequency_response(G, w)[:, 0, 0]
    k = frequency_response(design.controller, w)[:, 0, 0]
    first = frequency_response(design.closed_loop, w)[:, 0, 0]
    np.testing.assert_allclose(first, frequency_response(WS, w)[:, 0, 0] / (1 + g * k),
                               rtol=1e-7)


def test_integrating_plant_uses_origin_shift_and_error_stays_at_low_frequency():
    P = augment(ct.tf([1.0], [1.0, 1.0, 0.0]), ws=WS, wt=WT)
    design = hinf_cltr(P, tol=1e-3, origin_shift=-1e-3)
    assert design.recovery == "origin-shift"
    assert np.all(design.closed_loop.poles().real < 0)
    w = np.logspace(0, 3, 30)                      # three decades above the shift and more
    error = singular_values(design.closed_loop - design.state_feedback_loop, w)[:, 0]
    target = singular_values(design.state_feedback_loop, w)[:, 0]
    assert np.all(error <= 1e-2 * target)


def test_unstable_plant_gets_approximate_recovery_with_a_minimum_norm_gain():
    G = ct.tf([1.0], [1.0, -1.0]) * ct.tf([10.0], [1.0, 10.0])
    P = augment(G, ws=WS, wt=WT)
    design = hinf_cltr(P, tol=1e-3, observer_margin=1.0)
    assert design.recovery == "approximate"
    assert np.all(design.closed_loop.poles().real < 0)
    gain = design.observer_gain_design
    assert gain.norm <= gain.baseline_norm
    assert np.all(gain.observer_poles.real <= -1.0 + 1e-9)
    assert design.recovery_error > 1e-3            # no longer perfect: α(s)(B1 − K_f) ≠ 0


def test_appendix_a_example():
    A_bar, c_bar = [[0.0, -6.0], [1.0, 5.0]], [[0.0, 1.0]]
    for poles in ([-1.0, -2.0], [-0.5, -7.0]):
        obs = appendix_a_observer(A_bar, c_bar, poles)
        lam = np.array(poles)
        np.testing.assert_allclose(obs.Kf.ravel(), -6 + 5 * lam - lam**2)
        # T A − F T = K_f c (the Sylvester condition), and the state gain places the poles
        np.testing.assert_allclose(obs.T @ np.array(A_bar) - obs.F @ obs.T,
                                   obs.Kf @ np.array(c_bar), atol=1e-12)
        placed = np.linalg.eigvals(np.array(A_bar) - obs.state_gain @ np.array(c_bar))
        np.testing.assert_allclose(np.sort(placed.real), np.sort(lam))


@pytest.mark.parametrize("a, c, margin", [(1.0, 1.0, 0.1), (3.0, 2.0, 0.5), (0.2, -1.0, 1.0)])
def test_scalar_minimum_norm_gain_is_the_closed_form(a, c, margin):
    # one unstable pole a: k = (a + margin)/c moves it to −margin; the Riccati mirror
    # (shifted by the margin) needs twice that
    result = minimum_norm_observer_gain([[a, 0.0], [0.0, -5.0]], [[c, 1.0]], margin)
    assert result.norm == pytest.approx((a + margin) / abs(c), rel=1e-6)
    assert result.baseline_norm == pytest.approx(2 * (a + margin) / abs(c), rel=1e-6)
    assert result.method == "appendix A"


def test_bad_input_is_refused():
    P = GeneralizedPlant(A=[[-1.0]], B1=[[1.0, 0.0]], B2=[[1.0]], C1=[[1.0]], C2=[[1.0]],
                         D21=[[1.0, 1.0]])
    with pytest.raises(PlantAssumptionError, match="D21 square and invertible"):
        hinf_cltr(P)
    with pytest.raises(PlantAssumptionError, match="unobservable"):
        minimum_norm_observer_gain([[1.0, 0.0], [0.0, -1.0]], [[0.0, 1.0]])


@pytest.mark.parametrize("seed", range(4))
def test_the_error_coordinates_realize_the_recovery_difference(seed):
    rng = np.random.default_rng(seed)
    n = 4
    A = rng.standard_normal((n, n)) - 3.0 * np.eye(n)
    P = GeneralizedPlant(A=A, B1=rng.standard_normal((n, 1)), B2=rng.standard_normal((n, 1)),
                         C1=rng.standard_normal((2, n)), D12=rng.standard_normal((2, 1)),
                         C2=rng.standard_normal((1, n)), D21=[[1.0]])
    Kc = rng.standard_normal((1, n))
    Kf = P.B1 + 0.3 * rng.standard_normal((n, 1))       # imperfect: a nonzero difference
    closed = P.closed_loop(observer_compensator(P, Kc, Kf))
    if not is_stable(closed):
        pytest.skip("this random gain pair does not stabilize")
    generic = closed - P.state_feedback_closed_loop(Kc)
    structured = recovery_error_system(P, Kc, Kf)
    for w in (0.0, 0.3, 2.0, 40.0):
        np.testing.assert_allclose(structured(1j * w), generic(1j * w), rtol=1e-8, atol=1e-12)
