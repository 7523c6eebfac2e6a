"""Shared hypothesis settings and random-system builders for the unit tests."""

from __future__ import annotations

import control as ct
import numpy as np
import pytest
from hypothesis import HealthCheck, settings

settings.register_profile(
    "cltr", max_examples=40, deadline=None, derandomize=True,
    suppress_health_check=[HealthCheck.too_slow])
settings.load_profile("cltr")


def lightly_damped_system(seed: int, n: int, p: int, m: int, *, zeta_range=(1e-4, 1e-1),
                          with_d: bool = False) -> ct.StateSpace:
    """Stable system with mostly lightly damped modes, in orthogonally rotated coordinates."""
    rng = np.random.default_rng(seed)
    A = np.zeros((n, n))
    k = 0
    while k < n:
        if k + 1 < n and rng.random() < 0.7:
            w = 10 ** rng.uniform(-1, 2)
            zeta = 10 ** rng.uniform(np.log10(zeta_range[0]), np.log10(zeta_range[1]))
            A[k:k + 2, k:k + 2] = [[-zeta * w, w], [-w, -zeta * w]]
            k += 2
        else:
            A[k, k] = -(10 ** rng.uniform(-1, 2))
            k += 1
    Q, _ = np.linalg.qr(rng.standard_normal((n, n)))
    A = Q @ A @ Q.T
    B = rng.standard_normal((n, m))
    C = rng.standard_normal((p, n))
    D = rng.standard_normal((p, m)) if with_d else np.zeros((p, m))
    return ct.ss(A, B, C, D)


def minimum_phase_square_plant(seed: int, n: int, m: int) -> ct.StateSpace:
    """Square plant with det CB ≠ 0 and all n − m transmission zeros in the LHP.

    Built in coordinates with C = [I 0], where the zeros are the eigenvalues of
    A₂₂ − B₂B₁⁻¹A₁₂; A₂₂ is chosen to put them at a random stable matrix Z.
    """
    rng = np.random.default_rng(seed)
    B1 = rng.standard_normal((m, m)) + 2 * np.eye(m)
    B2 = rng.standard_normal((n - m, m))
    A11 = rng.standard_normal((m, m))
    A12 = rng.standard_normal((m, n - m))
    A21 = rng.standard_normal((n - m, m))
    Z = rng.standard_normal((n - m, n - m))
    if n > m:
        Z = Z - (np.max(np.linalg.eigvals(Z).real) + rng.uniform(0.5, 2.0)) * np.eye(n - m)
    A22 = Z + B2 @ np.linalg.solve(B1, A12)
    A = np.block([[A11, A12], [A21, A22]])
    B = np.vstack([B1, B2])
    C = np.hstack([np.eye(m), np.zeros((m, n - m))])
    return ct.ss(A, B, C, np.zeros((m, m)))


@pytest.fixture
def double_integrator() -> ct.StateSpace:
    return ct.ss([[0.0, 1.0], [0.0, 0.0]], [[0.0], [1.0]], [[1.0, 0.0]], [[0.0]])
