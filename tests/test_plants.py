"""The chapter-4 plants in the realizations the thesis's gains are expressed in."""

from __future__ import annotations

import control as ct
import numpy as np
import pytest

from cltr import NonFiniteError, ParameterError
from cltr.comparison import compare_systems
from cltr.thesis.plants import (
    companion_realization,
    double_mass_spring,
    hydraulic_actuator,
    hydraulic_actuator_with_integrator,
    large_space_structure,
    lss_weights,
    lss_with_integrators,
    zoh_companion,
)


def test_the_two_mass_spring_models_differ_by_the_factor_two():
    equations = double_mass_spring(2.0, 0.5, model="equations")
    computed = double_mass_spring(2.0, 0.5)
    assert np.allclose(np.poly(equations.A), [1, 1.0, 4.0, 0, 0])
    assert np.allclose(np.poly(computed.A), [1, 0.5, 2.0, 0, 0])
    assert np.allclose(computed.C, [[0, 0, 0.5, 2.0]])


def test_table_4_1_realization_is_g_o_over_s():
    Ga = hydraulic_actuator_with_integrator()
    integrator_times_Go = companion_realization([9000.0], [1.0, 30.0, 700.0, 1000.0, 0.0])
    assert compare_systems(Ga, integrator_times_Go).equivalent
    assert compare_systems(hydraulic_actuator(), companion_realization(
        [9000.0], [1.0, 30.0, 700.0, 1000.0])).equivalent


@pytest.mark.parametrize("k, b", [(0.0, 0.25), (1.5, -0.1), (float("nan"), 0.25)])
def test_nonpositive_or_nan_parameters_are_refused(k, b):
    with pytest.raises((ParameterError, NonFiniteError), match="must be"):
        double_mass_spring(k, b)


def test_zoh_companion_is_the_zoh_transfer_function_in_tf2ss_ordering():
    G = ct.tf([9000.0], [1.0, 30.0, 700.0, 1000.0])
    Gz = zoh_companion(G, 0.01)
    reference = ct.tf(ct.c2d(ct.ss(G), 0.01, "zoh"))
    assert Gz.dt == 0.01
    assert np.allclose(Gz.A[0], -reference.den[0][0][1:] / reference.den[0][0][0])
    z = np.exp(1j * np.array([0.1, 1.0, 3.0]))
    assert np.allclose([Gz(x) for x in z], [reference(x) for x in z], rtol=1e-10)


def test_large_space_structure_is_stable_and_its_integrators_come_first():
    G = large_space_structure()
    assert np.all(G.poles().real < 0)
    Ga = lss_with_integrators()
    assert np.allclose(Ga.C @ Ga.B, 0.0) and np.allclose(Ga.B[:2], np.eye(2))
    assert np.sum(np.abs(Ga.poles()) < 1e-12) == 2
    W1, W2 = lss_weights(1.5)
    assert abs(W1(0.0)) == pytest.approx(150.0) and abs(W1(1e9j)) == pytest.approx(
        150.0 * (100.0 / 5000.0) ** 2, rel=1e-6)
    assert abs(W2(2000j)) == pytest.approx(1.0)


def test_the_balancing_weight_balances_both_singular_values_at_both_ends():
    # s·H(sI − A_α)⁻¹B_α → H_lᵀ ≈ I as s → ∞ and → H_lᵀ − H_kᵀA_g⁻¹B_g ≈ 1.5 I as s → 0:
    # a multiple of the identity at each end, so the two singular values coincide there.
    from cltr.thesis.large_space_structure import balancing_weight

    Ga = lss_with_integrators()
    loop = ct.ss(Ga.A, Ga.B, balancing_weight(large_space_structure()), 0.0)
    for s in (1e-6j, 1e8j):
        assert np.linalg.cond(s * loop(s)) < 1.02
