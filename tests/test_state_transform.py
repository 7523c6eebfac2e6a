"""The state-transform fit behind Appendix B's realization-invariant comparison (issue 26)."""

from __future__ import annotations

import numpy as np
import pytest

from cltr import DimensionError
from cltr.thesis.state_transform import PrintedRealization, fit_state_transform


def _printed(A, B, C, T, digits=5):
    """(T⁻¹AT, T⁻¹B, CT) rounded to ``digits`` significant digits, as a print would be."""
    inverse = np.linalg.inv(T)
    parts = [inverse @ A @ T, inverse @ B, C @ T]
    halves = [0.5 * 10.0 ** (np.floor(np.log10(np.abs(x))) - (digits - 1)) for x in parts]
    rounded = [np.round(x / (2 * h)) * 2 * h for x, h in zip(parts, halves, strict=True)]
    return rounded, halves


def test_a_rounded_transform_fits_and_a_damaged_entry_does_not():
    rng = np.random.default_rng(3)
    A = np.diag([-1.0, -2.0, -5.0, -10.0]) + 0.3 * rng.standard_normal((4, 4))
    B, C = rng.standard_normal((4, 2)), rng.standard_normal((2, 4))
    T = np.eye(4) + 0.4 * rng.standard_normal((4, 4))
    (Ap, Bp, Cp), (hA, hB, hC) = _printed(A, B, C, T)
    Ap[:, 2:] = np.nan          # the print lost two columns of A and a row of B
    Bp[0] = np.nan
    legible = PrintedRealization(Ap, Bp, Cp, hA, hB, hC)
    fit = fit_state_transform(A, B, C, legible)
    assert (fit.equations, fit.unknowns) == (8 + 8 + 8, 16 + 2)
    assert fit.residual < 3.0
    assert np.allclose(fit.lost_B, (np.linalg.inv(T) @ B)[0], rtol=1e-3)
    damaged = Cp.copy()
    damaged[0, 0] *= -1.0       # a lost minus sign
    assert fit_state_transform(A, B, C, PrintedRealization(Ap, Bp, damaged, hA, hB, hC)
                               ).residual > 100.0


def test_shapes_must_match():
    A, B, C = -np.eye(3), np.ones((3, 1)), np.ones((1, 3))
    legible = PrintedRealization(A[:2, :2], B[:2], C[:, :2], A[:2, :2], B[:2], C[:, :2])
    with pytest.raises(DimensionError, match="shapes differ"):
        fit_state_transform(A, B, C, legible)
