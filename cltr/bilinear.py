"""The bilinear (w-plane) transformation of thesis section 3.6.1.

z = (1 + αw)/(1 − αw) and w = (1/α)(z − 1)/(z + 1), with α > 0 (α = T/2 for a
sampled-data system, which makes the map python-control's Tustin
transformation). In balanced state-space form, for G(z) = H(zI − Φ)⁻¹Γ + J and
G(w) = C(wI − A)⁻¹B + D:

    A = (1/α)(Φ + I)⁻¹(Φ − I)        Φ = (I − αA)⁻¹(I + αA)
    B = √(2/α)(Φ + I)⁻¹Γ             Γ = √(2α)(I − αA)⁻¹B
    C = √(2/α) H(Φ + I)⁻¹            H = √(2α) C(I − αA)⁻¹
    D = J − H(Φ + I)⁻¹Γ              J = D + αC(I − αA)⁻¹B

(the OCR copy prints C = √(2/α)H(Φ + I)⁻¹Γ and Γ = √2·α(I − αA)⁻¹B; the forms
above are the ones for which the two maps are inverse and the transfer
functions agree, as the tests check). The map sends the unit circle onto the
imaginary axis, so H∞ norms are preserved.
"""

from __future__ import annotations

import control as ct
import numpy as np

from cltr.errors import ParameterError, PlantAssumptionError
from cltr.validation import (
    SystemLike,
    as_positive,
    as_statespace,
    is_numerically_singular,
    sample_period,
)

__all__ = ["w_to_z", "z_to_w"]


def _alpha(alpha: float | None, T: float) -> float:
    return as_positive("α of the bilinear transformation", T / 2.0 if alpha is None else alpha)


def z_to_w(Gz: SystemLike, alpha: float | None = None) -> ct.StateSpace:
    """Map a discrete system to the w-plane (a continuous-time ``StateSpace``).

    Parameters
    ----------
    Gz
        A discrete-time system.
    alpha
        The constant α > 0; by default T/2 with T the sampling period.

    Raises
    ------
    PlantAssumptionError
        If Φ has an eigenvalue at z = −1, where the map is singular.

    Examples
    --------
    >>> import control as ct
    >>> Gz = ct.tf([0.5], [1.0, -0.5], 0.1)
    >>> Gw = z_to_w(Gz)
    >>> round(float(Gw.dcgain()), 12)          # z = 1 ↔ w = 0
    1.0
    """
    G = as_statespace(Gz, name="Gz", domain="discrete")
    a = _alpha(alpha, sample_period(G))
    n = G.nstates
    shifted = G.A + np.eye(n)
    if n and is_numerically_singular(shifted):
        raise PlantAssumptionError(
            "the bilinear transformation is singular: Gz has a pole at z = −1")
    A = np.linalg.solve(shifted, G.A - np.eye(n)) / a
    B = np.sqrt(2.0 / a) * np.linalg.solve(shifted, G.B)
    C = np.sqrt(2.0 / a) * np.linalg.solve(shifted.T, G.C.T).T
    D = G.D - G.C @ np.linalg.solve(shifted, G.B)
    return ct.ss(A, B, C, D)


def w_to_z(Gw: SystemLike, alpha: float | None = None, dt: float | None = None
           ) -> ct.StateSpace:
    """Map a w-plane (continuous) system back to the z-plane with sampling period ``dt``.

    Give α, ``dt`` or both. ``dt`` defaults to T = 2α, the period that α = T/2 of
    the transformation w = (1/α)(z − 1)/(z + 1) fixes; α defaults to T/2, as in
    :func:`z_to_w`; give both for a prewarped α.

    Raises
    ------
    ParameterError
        If neither α nor ``dt`` is given.
    PlantAssumptionError
        If A has an eigenvalue at w = 1/α, where the map is singular.

    Examples
    --------
    >>> import control as ct
    >>> Gw = ct.tf([1.0], [1.0, 1.0])
    >>> Gz = w_to_z(Gw, 0.05, 0.1)
    >>> round(float(Gz.dcgain()), 12)
    1.0
    >>> w_to_z(Gw, 0.05).dt                 # T = 2α
    0.1
    >>> bool(np.allclose(w_to_z(Gw, dt=0.1).A, Gz.A))   # α = T/2
    True
    """
    G = as_statespace(Gw, name="Gw", domain="continuous")
    if alpha is None and dt is None:
        raise ParameterError("w_to_z needs α or the sampling period dt (then α = dt/2)")
    dt = None if dt is None else as_positive("dt", dt)
    a = _alpha(alpha, dt if dt is not None else 0.0)
    dt = 2.0 * a if dt is None else dt
    n = G.nstates
    shifted = np.eye(n) - a * G.A
    if n and is_numerically_singular(shifted):
        raise PlantAssumptionError(
            f"the bilinear transformation is singular: Gw has a pole at w = 1/α = {1 / a:.6g}")
    Phi = np.linalg.solve(shifted, np.eye(n) + a * G.A)
    Gamma = np.sqrt(2.0 * a) * np.linalg.solve(shifted, G.B)
    H = np.sqrt(2.0 * a) * np.linalg.solve(shifted.T, G.C.T).T
    J = G.D + a * G.C @ np.linalg.solve(shifted, G.B)
    return ct.ss(Phi, Gamma, H, J, dt)
