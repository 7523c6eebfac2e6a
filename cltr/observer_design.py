"""Minimum-norm observer gains for unstable plants (thesis section 2.6.3 and appendix A).

When A − B₁C₂ is not stable, H∞/CLTR can only recover T_cs approximately:
T_c = T_cs + α(s)L with L = B₁ − K_f, so the correction ΔK = K_f − B₁ should
be as small as possible while A − K_fC₂ is stable. ΔK need only act on the
unstable modes: in an ordered real Schur basis [Q_u Q_s] of M = A − B₁C₂,
ΔK = Q_u K_u makes the spectrum eig(A_u − K_uC_u) ∪ eig(A_s), with
‖ΔK‖_F = ‖K_u‖_F.

Appendix A parametrizes the observer by its poles λ_i: in the observable
canonical form (Ā, c̄) the observer ż = Fz + K_f y has F = diag(λ_i), T with
rows (1, λ_i, …, λ_i^{n−1}) and K_f = (TĀ − FT)[0; 1] (eqs. A-6 to A-9), and
the gain in state coordinates is T⁻¹K_f. The norm is minimized over real
poles λ_i ≤ −margin by a bounded quasi-Newton search (for a single output the
poles determine the gain, evaluated by Ackermann's formula); the baseline is the
"minimal-energy" Riccati injection that mirrors the unstable poles, shifted
by the same margin. Both are reported and the smaller is used.
"""

from __future__ import annotations

from dataclasses import dataclass

import control as ct
import numpy as np
import scipy.linalg as sla
from numpy.typing import ArrayLike, NDArray
from scipy.optimize import minimize

from cltr.errors import PlantAssumptionError
from cltr.riccati import solve_care, solve_dare
from cltr.validation import as_matrix

__all__ = ["AppendixAObserver", "MinimumNormGain", "appendix_a_observer",
           "minimum_norm_observer_gain"]


@dataclass(frozen=True)
class AppendixAObserver:
    """The observer of appendix A for given poles: F, T, K_f (z coordinates) and the state gain."""

    F: NDArray[np.float64]
    T: NDArray[np.float64]
    Kf: NDArray[np.float64]
    state_gain: NDArray[np.float64]


def appendix_a_observer(A_bar: ArrayLike, c_bar: ArrayLike, poles: ArrayLike) -> AppendixAObserver:
    """Appendix A, eqs. (A-6)–(A-9), for a single output in observable canonical form.

    ``A_bar`` has ones on the sub-diagonal and the characteristic coefficients
    in its last column, ``c_bar`` = [0 … 0 c] (c ≠ 0); ``poles`` are distinct
    real numbers. Returns F = diag(λ), T (rows (1, λ_i, …, λ_i^{n−1})),
    K_f = (TĀ − FT)[0; …; 0; 1]/c and the equivalent gain T⁻¹K_f of the
    full-order observer in x̄ coordinates, for which Ā − T⁻¹K_f c̄ has
    eigenvalues λ_i.

    Examples
    --------
    The example of appendix A.1, with λ = −1, −2:

    >>> obs = appendix_a_observer([[0.0, -6.0], [1.0, 5.0]], [[0.0, 1.0]], [-1.0, -2.0])
    >>> obs.Kf.ravel()        # −6 + 5λ − λ²
    array([-12., -20.])
    """
    A = as_matrix("A_bar", A_bar)
    n = A.shape[0]
    c = as_matrix("c_bar", c_bar, (1, n))
    if np.any(c[0, :-1]) or c[0, -1] == 0:
        raise PlantAssumptionError("c_bar must be [0 … 0 c] with c ≠ 0 (observable canonical form)")
    lam = np.asarray(poles, dtype=float).ravel()
    if lam.size != n or np.unique(lam).size != n:
        raise PlantAssumptionError(f"appendix A needs {n} distinct real poles, got {lam}")
    T = np.vander(lam, n, increasing=True)
    F = np.diag(lam)
    Kf = (T @ A - F @ T)[:, -1:] / c[0, -1]
    return AppendixAObserver(F=F, T=T, Kf=Kf, state_gain=np.linalg.solve(T, Kf))


@dataclass(frozen=True)
class MinimumNormGain:
    """A stabilizing correction ΔK of minimal Frobenius norm, with the baseline it beat.

    Attributes
    ----------
    gain
        ΔK (n × p): M − ΔK C has every unstable mode (Re ≥ 0) moved to Re ≤ −margin;
        the stable modes of M are left where they are.
    norm
        ‖ΔK‖_F.
    method
        ``"appendix A"`` or ``"Riccati baseline"``, whichever is smaller.
    appendix_a_norm
        ‖ΔK‖_F of the appendix-A optimum (``None`` for several outputs, where
        the appendix's single-output parametrization does not apply).
    baseline_norm
        ‖ΔK‖_F of the mirrored-pole Riccati injection.
    observer_poles
        Eigenvalues the chosen correction gives the unstable part.
    """

    gain: NDArray[np.float64]
    norm: float
    method: str
    appendix_a_norm: float | None
    baseline_norm: float
    observer_poles: NDArray[np.complex128]


def minimum_norm_observer_gain(M: ArrayLike, C: ArrayLike, margin: float = 1e-2,
                               sample_period: float = 0.0) -> MinimumNormGain:
    """Smallest ΔK (Frobenius norm) making M − ΔK C stable with margin (section 2.6.3).

    ``sample_period`` T > 0 makes M a discrete error dynamics: the unstable modes
    are those with ∣z∣ ≥ 1, and they are moved inside the radius e^{−margin·T}
    (the image of Re s ≤ −margin under z = e^{sT}) by the discrete mirrored-pole
    Riccati injection (the appendix-A search over real poles is continuous only).

    Raises
    ------
    PlantAssumptionError
        If an unstable mode of M is unobservable from C.

    Examples
    --------
    >>> result = minimum_norm_observer_gain([[1.0, 0.0], [0.0, -3.0]], [[1.0, 1.0]], 0.1)
    >>> result.method, round(result.norm, 6)                # pole 1 moved to −0.1
    ('appendix A', 1.1)
    """
    M = as_matrix("M", M)
    n = M.shape[0]
    C = as_matrix("C", C, (None, n))
    discrete = sample_period > 0

    def unstable(re: float, im: float) -> bool:
        return bool(np.hypot(re, im) >= 1.0) if discrete else re >= 0.0

    T, Z, k = sla.schur(M, output="real", sort=unstable)
    Q_u, A_u, C_u = Z[:, :k], T[:k, :k], C @ Z[:, :k]
    if np.linalg.matrix_rank(ct.obsv(A_u, C_u)) < k:
        raise PlantAssumptionError(
            "an unstable mode of A − B1 C2 is unobservable from C2: no observer gain stabilizes it")
    zero, identity = np.zeros((k, k)), np.eye(C_u.shape[0])
    if discrete:
        # The mirror of A_u/r puts the poles at r²/λ̄, inside the radius r.
        radius = float(np.exp(-margin * sample_period))
        riccati = solve_dare((A_u / radius).T, C_u.T, zero, identity, require=None)
        baseline = radius * riccati.gain.T
    else:
        riccati = solve_care((A_u + margin * np.eye(k)).T, C_u.T, zero, identity, require=None)
        baseline = riccati.gain.T
    candidates = {"Riccati baseline": baseline}
    appendix_norm = None
    if C_u.shape[0] == 1 and not discrete:
        optimum = _appendix_a_optimum(A_u, C_u, margin, baseline)
        candidates["appendix A"] = optimum
        appendix_norm = float(np.linalg.norm(optimum))
    method = min(candidates, key=lambda name: np.linalg.norm(candidates[name]))
    K_u = candidates[method]
    return MinimumNormGain(
        gain=Q_u @ K_u, norm=float(np.linalg.norm(K_u)), method=method,
        appendix_a_norm=appendix_norm, baseline_norm=float(np.linalg.norm(baseline)),
        observer_poles=np.linalg.eigvals(A_u - K_u @ C_u))


def _appendix_a_optimum(A_u: NDArray, C_u: NDArray, margin: float, baseline: NDArray
                        ) -> NDArray:
    """Minimize ‖K_u‖_F over real observer poles λ_i ≤ −margin (appendix A, single output).

    For a single output the poles fix the gain uniquely; it equals T⁻¹K_f of
    :func:`appendix_a_observer` for distinct poles and is evaluated here by
    Ackermann's formula, which stays finite as poles coalesce — the optimum
    typically lies there, with every pole pushed to −margin.
    """
    k = A_u.shape[0]

    def gain(theta: NDArray) -> NDArray:
        poles = -margin - np.exp(theta)              # λ_i = −margin − e^{θ_i} < −margin
        return np.asarray(ct.acker(A_u.T, C_u.T, poles)).reshape(1, k).T

    def objective(theta: NDArray) -> float:
        return float(np.sum(gain(theta) ** 2))

    scale = max(1.0, float(np.abs(np.linalg.eigvals(A_u)).max()))
    low, high = np.log(1e-12 * (scale + margin)), np.log(1e3 * scale)
    starts = [np.full(k, low), np.log(np.linspace(1e-3, 1e-2, k) * scale),
              np.log(np.linspace(0.3, 1.0, k) * scale)]
    best = min((minimize(objective, start, method="L-BFGS-B", bounds=[(low, high)] * k)
                for start in starts), key=lambda result: result.fun)
    result = gain(best.x)
    return result if np.isfinite(result).all() else baseline
