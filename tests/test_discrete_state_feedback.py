"""Direct discrete H∞ state feedback, its search policy, and the time-domain checks."""

from __future__ import annotations

import control as ct
import numpy as np
import pytest

from cltr import (
    GeneralizedPlant,
    InfeasibleGammaError,
    TimeDomainError,
    discrete_hinf_state_feedback,
    hinf_cltr,
    hinf_dgkf,
    hinf_state_feedback,
)
from cltr.norms import hinf_norm, hinf_norm_below


def random_discrete_plant(seed: int) -> GeneralizedPlant:
    rng = np.random.default_rng(seed)
    n = 4
    A = rng.standard_normal((n, n))
    A *= 0.9 / np.abs(np.linalg.eigvals(A)).max()
    return GeneralizedPlant(A=A, B1=rng.standard_normal((n, 1)), B2=rng.standard_normal((n, 1)),
                            C1=rng.standard_normal((2, n)), D12=[[0.0], [1.0]], dt=0.1)


def test_scalar_example_matches_the_hand_solution():
    # x⁺ = x/2 + w + u, z = (x, u): ‖T‖ = √(1 + k²)/(1 − |½ − k|) is least at k = ½: √5/2
    P = GeneralizedPlant(A=[[0.5]], B1=[[1.0]], B2=[[1.0]], C1=[[1.0], [0.0]],
                         D12=[[0.0], [1.0]], dt=1.0)
    design = discrete_hinf_state_feedback(P, tol=1e-8)
    assert design.gamma == pytest.approx(np.sqrt(5) / 2, rel=1e-7)
    assert design.Kc[0, 0] == pytest.approx(0.5, abs=1e-5)


@pytest.mark.parametrize("seed", range(5))
def test_the_level_is_reached_and_is_optimal_to_the_tolerance(seed):
    P = random_discrete_plant(seed)
    design = discrete_hinf_state_feedback(P, tol=1e-5)
    assert design.closed_loop_norm == pytest.approx(hinf_norm(design.closed_loop).norm)
    assert design.closed_loop_norm < design.gamma
    assert np.all(np.abs(np.linalg.eigvals(P.A - P.B2 @ design.Kc)) < 1)
    with pytest.raises(InfeasibleGammaError):
        discrete_hinf_state_feedback(P, gamma=design.gamma * (1 - 1e-3))


def test_each_synthesis_refuses_the_other_time_domain():
    Pz = random_discrete_plant(0)
    with pytest.raises(TimeDomainError, match="needs a continuous generalized plant"):
        hinf_state_feedback(Pz)
    Pc = GeneralizedPlant(A=[[-1.0]], B1=[[1.0]], B2=[[1.0]], C1=[[1.0], [0.0]],
                          D12=[[0.0], [1.0]], C2=[[1.0]], D21=[[1.0]])
    with pytest.raises(TimeDomainError, match="needs a discrete generalized plant"):
        discrete_hinf_state_feedback(Pc)
    measured = GeneralizedPlant(**{**Pc.__dict__, "dt": 0.1})
    for synthesis in (hinf_dgkf, hinf_cltr):
        with pytest.raises(TimeDomainError, match="continuous"):
            synthesis(measured)
    with pytest.raises(Exception, match="dt must be 0"):
        GeneralizedPlant(A=[[-1.0]], B1=[[1.0]], B2=[[1.0]], C1=[[1.0]], dt=-1.0)


@pytest.mark.parametrize("seed", range(6))
def test_the_single_hamiltonian_test_agrees_with_the_norm(seed):
    rng = np.random.default_rng(seed)
    A = rng.standard_normal((5, 5)) - 3.0 * np.eye(5)
    G = ct.ss(A, rng.standard_normal((5, 2)), rng.standard_normal((2, 5)),
              0.1 * rng.standard_normal((2, 2)))
    norm = hinf_norm(G).norm
    assert hinf_norm_below(G, norm * (1 + 1e-6))
    assert not hinf_norm_below(G, norm * (1 - 1e-6))
