"""Generalized plants and the mixed-sensitivity augmentation of section 2.5.5.1."""

from __future__ import annotations

import control as ct
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from cltr import (
    DimensionError,
    GeneralizedPlant,
    PlantAssumptionError,
    TimeDomainError,
    augment,
)
from cltr.lti import frequency_response

W = np.logspace(-3, 3, 60)
WS = ct.tf([5.0], [1.0, 0.001])
WT = ct.tf([9.5, 95.0], [1.0, 300.0])


def responses(*systems):
    return [frequency_response(s, W) for s in systems]


@given(seed=st.integers(0, 10_000), with_wks=st.booleans())
def test_augmented_closed_loop_is_weighted_s_ks_t(seed, with_wks):
    rng = np.random.default_rng(seed)
    G = ct.ss(ct.tf([rng.uniform(1, 10)], np.poly(-rng.uniform(0.5, 20, 3))))
    K = ct.ss(ct.tf([rng.uniform(0.1, 2), rng.uniform(0.1, 2)], [1.0, rng.uniform(1, 10)]))
    wks = ct.tf([0.1, 1.0], [1.0, 100.0]) if with_wks else None
    P = augment(G, ws=WS, wks=wks, wt=WT)
    g, k, ws, wt = (r[:, 0, 0] for r in responses(G, K, WS, WT))
    S = 1 / (1 + g * k)
    expected = [ws * S] + ([frequency_response(wks, W)[:, 0, 0] * k * S] if with_wks else [])
    expected.append(wt * g * k * S)
    got = frequency_response(P.closed_loop(K), W)[:, :, 0]
    expected = np.stack(expected, axis=1)
    # normwise per frequency: the weights span seven decades, so entrywise relative
    # accuracy of the small channel is limited by the large one
    error = np.linalg.norm(got - expected, axis=1) / np.linalg.norm(expected, axis=1)
    assert error.max() < 1e-10


def test_mimo_plant_with_siso_weights_is_diagonal():
    G = ct.ss(ct.tf([[[1.0], [0.5]], [[0.2], [2.0]]],
                    [[[1.0, 1.0], [1.0, 2.0]], [[1.0, 3.0], [1.0, 4.0]]]))
    P = augment(G, ws=WS, wt=WT)
    assert (P.nz, P.nw, P.nu, P.ny) == (4, 2, 2, 2)
    np.testing.assert_array_equal(P.D21, np.eye(2))
    np.testing.assert_allclose(P.C2[:, :G.nstates], -G.C)


def test_improper_t_weight_is_absorbed_through_the_plant():
    G = ct.ss(ct.tf([9000.0], [1.0, 30.0, 700.0, 1000.0]))
    P = augment(G, ws=WS, wt=ct.tf([1.0, 0.0], [2000.0]))
    K = ct.ss(ct.tf([2.0, 1.0], [1.0, 5.0]))
    g, k, ws = (r[:, 0, 0] for r in responses(G, K, WS))
    S = 1 / (1 + g * k)
    expected = np.stack([ws * S, 1j * W / 2000 * g * k * S], axis=1)
    got = frequency_response(P.closed_loop(K), W)[:, :, 0]
    error = np.linalg.norm(got - expected, axis=1) / np.linalg.norm(expected, axis=1)
    assert error.max() < 1e-10


def test_improper_weights_that_cannot_be_absorbed_are_refused():
    G = ct.ss(ct.tf([1.0, 1.0], [1.0, 2.0]))        # biproper: s·G is improper
    with pytest.raises(PlantAssumptionError, match="relative degree"):
        augment(G, wt=ct.tf([1.0, 0.0], [1.0]))
    with pytest.raises(PlantAssumptionError, match="ws must be proper"):
        augment(ct.tf([1.0], [1.0, 1.0]), ws=ct.tf([1.0, 0.0], [1.0]))


def test_bad_weights_and_plants_are_refused():
    G = ct.tf([1.0], [1.0, 1.0])
    with pytest.raises(DimensionError, match="ws must be SISO or 1×1"):
        augment(G, ws=ct.ss(-np.eye(2), np.eye(2), np.eye(2), np.zeros((2, 2))))
    with pytest.raises(DimensionError, match="at least one"):
        augment(G)
    with pytest.raises(TimeDomainError, match="continuous-time weight but the plant is discrete"):
        augment(ct.c2d(ct.ss(G), 0.1), ws=WS)
    with pytest.raises(TimeDomainError, match="discrete-time weight"):
        augment(G, ws=ct.c2d(WS, 0.1))
    with pytest.raises(TimeDomainError, match=r"sampling period 0\.2"):
        augment(ct.c2d(ct.ss(G), 0.1), ws=ct.c2d(WS, 0.2))


def test_generalized_plant_checks_dimensions():
    with pytest.raises(DimensionError, match="B2 must have shape"):
        GeneralizedPlant(A=np.eye(2), B1=np.ones((2, 1)), B2=np.ones((3, 1)), C1=np.ones((1, 2)))
    with pytest.raises(DimensionError, match="need C2"):
        GeneralizedPlant(A=np.eye(1), B1=[[1.0]], B2=[[1.0]], C1=[[1.0]], D21=[[1.0]])
    P = GeneralizedPlant(A=-np.eye(1), B1=[[1.0]], B2=[[1.0]], C1=[[1.0]])
    assert P.ny == 0 and P.ss.noutputs == 1
    with pytest.raises(DimensionError, match="measured output"):
        P.closed_loop(1.0)
    with pytest.raises(ValueError):
        P.A[0, 0] = 3.0          # frozen: arrays are read-only
