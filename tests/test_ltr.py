"""LQR loop shaping, the Kalman equality, and Doyle–Stein recovery."""

from __future__ import annotations

import control as ct
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from cltr.lti import crossing_frequencies
from cltr.ltr import (
    crossover_estimate,
    kalman_bucy_filter,
    kalman_equality,
    lqg_compensator,
    lqg_ltr,
    lqr_loop_shaping,
    recovery_factor,
)
from cltr.thesis.plants import TWO_BY_TWO_H, two_by_two_example
from tests.conftest import minimum_phase_square_plant

W = np.logspace(-2, 3, 120)


def stabilizable_plant(seed: int, n: int, m: int) -> tuple[ct.StateSpace, np.ndarray]:
    rng = np.random.default_rng(seed)
    A = rng.standard_normal((n, n))
    B = rng.standard_normal((n, m))
    C = rng.standard_normal((m, n))
    H = rng.standard_normal((m, n))
    return ct.ss(A, B, C, np.zeros((m, m))), H


@given(seed=st.integers(0, 10_000), n=st.integers(1, 7), m=st.integers(1, 3),
       log_rho=st.floats(-3, 2))
def test_kalman_equality_holds_for_the_lqr_gain(seed, n, m, log_rho):
    G, H = stabilizable_plant(seed, n, m)
    rho = 10.0**log_rho
    design = lqr_loop_shaping(G, H, rho)
    assert kalman_equality(G, H, rho, design.Kc, W).relative_error < 1e-9
    # and it singles the LQR gain out: a perturbed gain violates it
    perturbed = design.Kc + 1e-2 * (1 + np.linalg.norm(design.Kc))
    assert kalman_equality(G, H, rho, perturbed, W).relative_error > 1e-6


@given(seed=st.integers(0, 10_000), n=st.integers(1, 6), m=st.integers(1, 2))
def test_lqr_gain_matches_python_control(seed, n, m):
    G, H = stabilizable_plant(seed, n, m)
    ours = lqr_loop_shaping(G, H, 0.5).Kc
    peer, _, _ = ct.lqr(G.A, G.B, H.T @ H, 0.5 * np.eye(m))
    np.testing.assert_allclose(ours, peer, rtol=1e-7, atol=1e-9)


def test_return_difference_is_at_least_one():
    # A consequence of (2.4-6) for single-input loops: |1 + L(jω)| ≥ 1.
    G = ct.ss(ct.tf([1.0, 3.0], [1.0, 0.5, 4.0, 0.0]))
    design = lqr_loop_shaping(G, np.ones((1, G.nstates)), 0.1)
    L = design.target_loop
    assert np.all(np.abs(1 + np.array([complex(L(1j * w)) for w in W])) >= 1 - 1e-12)


def test_crossover_estimate_is_approached_as_rho_shrinks():
    G = two_by_two_example()
    ratios = []
    for rho in (1e-2, 1e-4, 1e-6):
        design = lqr_loop_shaping(G, TWO_BY_TWO_H, rho)
        measured = crossing_frequencies(design.target_loop, 1.0).max()
        ratios.append(measured / crossover_estimate(G, TWO_BY_TWO_H, rho))
    assert abs(ratios[-1] - 1) < abs(ratios[0] - 1)
    assert ratios[-1] == pytest.approx(1.0, rel=1e-2)


@given(seed=st.integers(0, 10_000), n=st.integers(2, 6), m=st.integers(1, 2))
def test_recovery_improves_as_q_grows_for_minimum_phase_plants(seed, n, m):
    G = minimum_phase_square_plant(seed, n, m)
    H = np.random.default_rng(seed).standard_normal((m, n))
    errors = [lqg_ltr(G, H, 1.0, q=q).relative_recovery_error for q in (1e2, 1e4, 1e6)]
    assert errors[1] < errors[0] and errors[2] < errors[1]
    assert errors[2] < 1e-2


def test_filter_gain_asymptotics():
    G = two_by_two_example()
    kbf = kalman_bucy_filter(G, 1e6)
    Kf = kbf.Kf / 1e6
    assert np.linalg.norm(Kf @ Kf.T - G.B @ G.B.T) < 1e-4


def test_compensator_formula():
    G = two_by_two_example()
    Kc = lqr_loop_shaping(G, TWO_BY_TWO_H, 0.1).Kc
    Kf = kalman_bucy_filter(G, 10.0).Kf
    K = lqg_compensator(G, Kc, Kf)
    s = 2.0j
    expected = Kc @ np.linalg.solve(s * np.eye(4) - G.A + G.B @ Kc + Kf @ G.C, Kf)
    np.testing.assert_allclose(K(s), expected, rtol=1e-12)


@pytest.mark.parametrize("scale", [1e6, 1e12])
def test_lqg_ltr_does_not_depend_on_the_units_of_the_states(scale):
    """Issue 28: states 10⁶ apart made the PBH test call a plant with an integrator unstabilizable.

    The same transfer function and the same weight H(sI − A)⁻¹B in other units give
    the same compensator K(s).
    """
    A, B, C = np.array([[0.0, 1.0], [0.0, -1.0]]), np.array([[0.0], [1.0]]), np.array([[1.0, 0.0]])
    H = np.array([[1.0, 0.5]])
    t = np.array([1.0, scale])
    reference = lqg_ltr((A, B, C, [[0.0]]), H, 1.0, q=1e4)
    scaled = lqg_ltr((A * t[None, :] / t[:, None], B / t[:, None], C * t[None, :], [[0.0]]),
                     H * t[None, :], 1.0, q=1e4)
    omega = np.logspace(-2, 3, 7)
    expected = reference.controller.frequency_response(omega).fresp
    got = scaled.controller.frequency_response(omega).fresp
    assert np.allclose(got, expected, rtol=1e-6, atol=0)


def _high_precision_sigma(systems, omega: float, digits: int = 50) -> float:
    """σ̄ of E = (L − KG)(I + L)⁻¹ at jω, with L and KG evaluated in ``digits`` digits."""
    import mpmath as mp

    with mp.workdps(digits):
        def response(sys):
            A, B = mp.matrix(sys.A.tolist()), mp.matrix(sys.B.tolist())
            C, D = mp.matrix(sys.C.tolist()), mp.matrix(sys.D.tolist())
            return C * (mp.inverse(mp.mpc(0, omega) * mp.eye(A.rows) - A) * B) + D

        L, KG = (response(sys) for sys in systems)
        E = (L - KG) * mp.inverse(mp.eye(L.rows) + L)
        return float(mp.sqrt(max(mp.re(e) for e in mp.eig(E.H * E, left=False, right=False))))


@pytest.mark.parametrize("q", [1e4, 1e6])
def test_the_relative_recovery_error_is_the_peak_of_e_evaluated_in_50_digits(q):
    """Issue 28: on COMPleib AC1 (the AIRC aircraft) with integral action, ρ = 0.01, the
    relative recovery error rose with q (0.985 → 1.873 → 2.247, reproduced here) while E fell.

    E was formed as (L − KG)·(I + L)⁻¹, whose integrators cancel only to round-off and
    left slow spurious poles with a false peak at ω = 0 (1.873 where E is 0.571 in 50
    digits). It is now (K_c − KC)(sI − A + BK_c)⁻¹B, free of L's poles.
    """
    from cltr import integral_action
    from cltr.bench.sweep import compleib_plants
    from cltr.norms import linf_norm

    P = dict(compleib_plants())["COMPleib AC1"]
    shaped = integral_action(ct.ss(P.A, P.B2, P.C2, np.zeros((3, 3))))
    design = lqg_ltr(shaped.design_plant, shaped.H, 1e-2, q=q)
    loops = (design.target_loop, design.recovered_loop)
    peak = linf_norm(recovery_factor(shaped.design_plant, design.Kc,
                                     ct.ss(design.controller))).peak_frequency
    assert design.relative_recovery_error == pytest.approx(
        _high_precision_sigma(loops, peak), rel=1e-7)
    for omega in (1e-9, 1e-6, 1.0):
        assert _high_precision_sigma(loops, omega) <= design.relative_recovery_error


@pytest.mark.parametrize("outputs, inputs, step", [(2, 1, "W·G"), (1, 2, "G·V")])
def test_a_non_square_plant_is_refused_with_the_squaring_down_step(outputs, inputs, step):
    """Issue 28: lqg_ltr takes square plants; the refusal names the standard squaring-down."""
    from cltr.errors import DimensionError

    G = ct.ss(-np.eye(2), np.ones((2, inputs)), np.ones((outputs, 2)), np.zeros((outputs, inputs)))
    with pytest.raises(DimensionError, match=f"square it down to {step}"):
        lqg_ltr(G, np.eye(2), 1.0, q=1e3)
