"""The Luenberger family: conditions (i)–(iii) and the recovery-error identity."""

from __future__ import annotations

import control as ct
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from cltr import PlantAssumptionError
from cltr.lti import frequency_response
from cltr.observers import (
    full_order_observer,
    minimal_order_observer,
    minimal_order_recovery_gain,
    output_coordinates,
    recovery_error,
    state_feedback_loop,
)
from tests.conftest import minimum_phase_square_plant

W = np.logspace(-2, 3, 100)


def identity_gap(observer, G, Kc) -> float:
    """max |E_formula − (L − KG)| relative to max |L − KG| (or 1)."""
    direct = frequency_response(state_feedback_loop(G, Kc) - observer.compensator() * G, W)
    formula = frequency_response(recovery_error(observer, G, Kc), W)
    return float(np.max(np.abs(formula - direct)) / max(np.max(np.abs(direct)), 1.0))


@given(seed=st.integers(0, 10_000), n=st.integers(2, 6), m=st.integers(1, 2))
def test_recovery_error_identity_for_full_order_observer(seed, n, m):
    rng = np.random.default_rng(seed)
    G = minimum_phase_square_plant(seed, n, m)
    Kc = rng.standard_normal((m, n))
    F = ct.place(G.A.T, G.C.T, -np.arange(1, n + 1, dtype=float)).T
    observer = full_order_observer(G, Kc, F)
    assert observer.conditions(G, Kc).holds()
    assert identity_gap(observer, G, Kc) < 1e-9


@given(seed=st.integers(0, 10_000), n=st.integers(2, 6), m=st.integers(1, 2))
def test_recovery_error_identity_for_minimal_order_observer(seed, n, m):
    rng = np.random.default_rng(seed)
    G = minimum_phase_square_plant(seed, n, m)
    # rotate the state so that C is no longer [I 0]
    Tr = np.linalg.qr(rng.standard_normal((n, n)))[0]
    G = ct.similarity_transform(G, Tr)
    Kc = rng.standard_normal((m, n))
    V2 = minimal_order_recovery_gain(G) + 0.1 * rng.standard_normal((n - m, m))
    observer = minimal_order_observer(G, Kc, V2)
    conditions = observer.conditions(G, Kc)
    assert max(conditions.sylvester, conditions.input_map, conditions.gain_split) < 1e-9
    if conditions.D_stable:
        assert identity_gap(observer, G, Kc) < 1e-8


@given(seed=st.integers(0, 10_000), n=st.integers(2, 6), m=st.integers(1, 2))
def test_exact_minimal_order_recovery(seed, n, m):
    rng = np.random.default_rng(seed)
    G = minimum_phase_square_plant(seed, n, m)
    Kc = rng.standard_normal((m, n))
    observer = minimal_order_observer(G, Kc, minimal_order_recovery_gain(G))
    np.testing.assert_allclose(observer.G, 0.0, atol=1e-12)
    KG = frequency_response(observer.compensator() * G, W)
    L = frequency_response(state_feedback_loop(G, Kc), W)
    assert np.max(np.abs(KG - L)) <= 1e-8 * max(1.0, np.max(np.abs(L)))


def test_exact_recovery_refuses_non_minimum_phase_and_singular_cb():
    nmp = ct.ss(ct.tf([-1.0, 1.0], [1.0, 3.0, 2.0]))   # zero at +1, CB ≠ 0
    with pytest.raises(PlantAssumptionError, match="minimum-phase"):
        minimal_order_recovery_gain(nmp)
    cb_zero = ct.ss([[0.0, 1.0], [-1.0, -1.0]], [[0.0], [1.0]], [[1.0, 0.0]], [[0.0]])
    with pytest.raises(PlantAssumptionError, match="det\\(CB\\)"):
        minimal_order_recovery_gain(cb_zero)


def test_output_coordinates_put_c_in_identity_form():
    C = np.array([[1.0, 2.0, 3.0], [0.0, 1.0, 1.0]])
    Theta = output_coordinates(C)
    np.testing.assert_allclose(C @ np.linalg.inv(Theta), [[1, 0, 0], [0, 1, 0]], atol=1e-12)
    with pytest.raises(PlantAssumptionError, match="full row rank"):
        output_coordinates(np.array([[1.0, 1.0], [2.0, 2.0]]))
