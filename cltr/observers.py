"""Observer-based compensators and their loop transfer recovery (thesis section 2.4.2).

Every observer here is a member of the Luenberger family (2.4.2.1-1)

    ż = D z + G u + E y,    w = K_c x̂ = P z + V y,

whose matrices satisfy the three conditions of [4] (lost in the OCR copy,
restored from the observer-error argument the thesis gives):

    (i)   T A − D T = E C,   (ii)  G = T B,   (iii)  K_c = P T + V C,

with D a stability matrix, so that the observer error e = z − T x obeys
ė = D e. The compensator is K(s) = V + P(sI − D + GP)⁻¹(E − GV), the recovery
matrix M(s) = P(sI − D)⁻¹G, and the recovery error at the plant input is

    E(s) = K_c(sI − A)⁻¹B − K(s)G(s) = M(s)(I + M(s))⁻¹(I + L(s)).
"""

from __future__ import annotations

from dataclasses import dataclass

import control as ct
import numpy as np
import scipy.linalg as sla
from numpy.typing import ArrayLike, NDArray

from cltr.errors import DimensionError, PlantAssumptionError
from cltr.lti import frequency_response
from cltr.validation import (
    Domain,
    SystemLike,
    as_matrix,
    as_statespace,
    domain_of,
    is_numerically_singular,
    unstable_region,
)

__all__ = [
    "LuenbergerObserver",
    "ObserverConditions",
    "full_order_observer",
    "minimal_order_observer",
    "minimal_order_recovery_gain",
    "output_coordinates",
    "recovery_error",
    "recovery_error_response",
    "state_feedback_loop",
    "strictly_proper_plant",
]


def strictly_proper_plant(G: SystemLike, name: str = "G", domain: Domain = "continuous"
                          ) -> ct.StateSpace:
    """Return G as a ``StateSpace`` of ``domain`` after checking D = 0 (eqs. 2.4-2, 3.4).

    Examples
    --------
    >>> strictly_proper_plant(([[-1.0]], [[1.0]], [[1.0]], [[0.5]]))
    Traceback (most recent call last):
    ...
    cltr.errors.PlantAssumptionError: G must be strictly proper (D = 0, eq. 2.4-2) ...
    """
    plant = as_statespace(G, name=name, domain=domain)
    if np.any(plant.D != 0):
        raise PlantAssumptionError(
            f"{name} must be strictly proper (D = 0, eq. 2.4-2) for an observer-based compensator")
    return plant


def state_feedback_loop(G: SystemLike, Kc: ArrayLike) -> ct.StateSpace:
    """The target loop L(s) = K_c(sI − A)⁻¹B broken at the plant input (Fig. 2.6).

    Examples
    --------
    >>> L = state_feedback_loop(([[0.0]], [[1.0]], [[1.0]], [[0.0]]), [[2.0]])
    >>> complex(L(1j))
    -2j
    """
    plant = as_statespace(G)
    gain = as_matrix("Kc", Kc, (plant.ninputs, plant.nstates))
    return ct.ss(plant.A, plant.B, gain, np.zeros((plant.ninputs, plant.ninputs)), plant.dt)


@dataclass(frozen=True)
class ObserverConditions:
    """Residuals of the Luenberger conditions (i)–(iii) and the stability of D."""

    sylvester: float
    input_map: float
    gain_split: float
    D_stable: bool

    def holds(self, rtol: float = 1e-9) -> bool:
        """True when D is stable and every residual is below ``rtol``."""
        return self.D_stable and max(self.sylvester, self.input_map, self.gain_split) <= rtol


@dataclass(frozen=True)
class LuenbergerObserver:
    """The matrices D, G, P, E, V, T of an observer of the family (2.4.2.1-1)."""

    D: NDArray[np.float64]
    G: NDArray[np.float64]
    P: NDArray[np.float64]
    E: NDArray[np.float64]
    V: NDArray[np.float64]
    T: NDArray[np.float64]

    def compensator(self) -> ct.StateSpace:
        """K(s) = V + P(sI − D + GP)⁻¹(E − GV), used as u = K(s)e with e = r − y."""
        return ct.ss(self.D - self.G @ self.P, self.E - self.G @ self.V, self.P, self.V)

    def recovery_matrix(self) -> ct.StateSpace:
        """M(s) = P(sI − D)⁻¹G; the recovery is exact if and only if M ≡ 0."""
        m = self.P.shape[0]
        return ct.ss(self.D, self.G, self.P, np.zeros((m, m)))

    def conditions(self, plant: SystemLike, Kc: ArrayLike) -> ObserverConditions:
        """Relative residuals of (i) TA − DT = EC, (ii) G = TB, (iii) K_c = PT + VC."""
        sys = as_statespace(plant)
        gain = as_matrix("Kc", Kc, (sys.ninputs, sys.nstates))
        A, B, C, T = sys.A, sys.B, sys.C, self.T

        def relative(left: NDArray, right: NDArray) -> float:
            scale = max(np.linalg.norm(left), np.linalg.norm(right), np.finfo(float).tiny)
            return float(np.linalg.norm(left - right) / scale)

        eigenvalues = np.linalg.eigvals(self.D) if self.D.size else np.array([])
        return ObserverConditions(
            sylvester=relative(T @ A - self.D @ T, self.E @ C),
            input_map=relative(self.G, T @ B),
            gain_split=relative(gain, self.P @ T + self.V @ C),
            D_stable=not bool(unstable_region(eigenvalues, "continuous").any()))


def full_order_observer(G: SystemLike, Kc: ArrayLike, F: ArrayLike) -> LuenbergerObserver:
    """The full-order observer: D = A − FC, G = B, P = K_c, E = F, V = 0, T = I.

    With F = K_f of the Kalman–Bucy filter this is the LQG compensator
    K(s) = K_c(sI − A + BK_c + K_fC)⁻¹K_f (section 2.4.2.2).

    Examples
    --------
    >>> plant = ([[0.0, 1.0], [0.0, 0.0]], [[0.0], [1.0]], [[1.0, 0.0]], [[0.0]])
    >>> obs = full_order_observer(plant, [[1.0, 1.4]], [[2.0], [1.0]])
    >>> obs.conditions(plant, [[1.0, 1.4]]).holds()
    True
    """
    plant = strictly_proper_plant(G)
    n, m, p = plant.nstates, plant.ninputs, plant.noutputs
    gain = as_matrix("Kc", Kc, (m, n))
    F = as_matrix("F", F, (n, p))
    return LuenbergerObserver(D=plant.A - F @ plant.C, G=plant.B, P=gain, E=F,
                              V=np.zeros((m, p)), T=np.eye(n))


def output_coordinates(C: ArrayLike) -> NDArray[np.float64]:
    """An invertible Θ = [C; Zᵀ] with CZ = 0, so that x̄ = Θx has C̄ = CΘ⁻¹ = [I 0].

    Raises
    ------
    PlantAssumptionError
        If C does not have full row rank.

    Examples
    --------
    >>> C = [[1.0, 1.0]]
    >>> (np.asarray(C) @ np.linalg.inv(output_coordinates(C))).round(12) + 0.0
    array([[1., 0.]])
    """
    C = as_matrix("C", C)
    if np.linalg.matrix_rank(C) < C.shape[0]:
        raise PlantAssumptionError("C must have full row rank for a minimal-order observer")
    return np.vstack([C, sla.null_space(C).T])


def _partition(plant: ct.StateSpace, Kc: NDArray) -> tuple[NDArray, ...]:
    """Plant and gain in coordinates with C̄ = [I 0], split as in section 2.4.2.3."""
    Theta = output_coordinates(plant.C)
    m = plant.noutputs
    A = Theta @ plant.A @ np.linalg.inv(Theta)
    B = Theta @ plant.B
    K = Kc @ np.linalg.inv(Theta)
    return Theta, A[:m, :m], A[:m, m:], A[m:, :m], A[m:, m:], B[:m], B[m:], K[:, :m], K[:, m:]


def minimal_order_observer(G: SystemLike, Kc: ArrayLike, V2: ArrayLike) -> LuenbergerObserver:
    """The minimal-order observer of section 2.4.2.3 with gain V₂.

    In coordinates where C = [I_m 0] (computed by :func:`output_coordinates`
    when the plant's C has another form):

        D = A₂₂ − V₂A₁₂,  G = B₂ − V₂B₁,  P = K₂,
        E = A₂₁ − V₂A₁₁ + A₂₂V₂ − V₂A₁₂V₂,  V = K₁ + K₂V₂,  T = [−V₂ I],

    where K_c = [K₁ K₂]. The recovery matrix is
    M(s) = K₂(sI − A₂₂ + V₂A₁₂)⁻¹(B₂ − V₂B₁) (the OCR copy prints "+" for the
    products V₂A₁₂ and V₂B₁).

    Parameters
    ----------
    G
        Strictly proper continuous plant whose C has full row rank.
    Kc
        State-feedback gain (m × n), in the plant's own coordinates.
    V2
        Observer gain ((n − m) × p) in the output coordinates.

    Examples
    --------
    >>> plant = ([[0.0, 1.0], [-2.0, -3.0]], [[1.0], [1.0]], [[1.0, 0.0]], [[0.0]])
    >>> obs = minimal_order_observer(plant, [[1.0, 2.0]], [[3.0]])
    >>> obs.D, obs.conditions(plant, [[1.0, 2.0]]).holds()
    (array([[-6.]]), True)
    """
    plant = strictly_proper_plant(G)
    n, p = plant.nstates, plant.noutputs
    gain = as_matrix("Kc", Kc, (plant.ninputs, n))
    V2 = as_matrix("V2", V2, (n - p, p))
    Theta, A11, A12, A21, A22, B1, B2, K1, K2 = _partition(plant, gain)
    return LuenbergerObserver(
        D=A22 - V2 @ A12, G=B2 - V2 @ B1, P=K2,
        E=A21 - V2 @ A11 + A22 @ V2 - V2 @ A12 @ V2, V=K1 + K2 @ V2,
        T=np.hstack([-V2, np.eye(n - p)]) @ Theta)


def minimal_order_recovery_gain(G: SystemLike) -> NDArray[np.float64]:
    """The gain V₂ = B₂B₁⁻¹ that makes G = B₂ − V₂B₁ = 0, hence M(s) ≡ 0.

    The recovery of L(s) is then exact. It needs det(CB) ≠ 0, and the observer
    poles eig(A₂₂ − B₂B₁⁻¹A₁₂) are the plant's transmission zeros, so the
    plant must be minimum phase.

    Raises
    ------
    PlantAssumptionError
        If CB is singular or the plant has a zero in the closed right half plane.

    Examples
    --------
    >>> plant = ([[-1.0, 1.0], [0.0, -2.0]], [[1.0], [1.0]], [[1.0, 0.0]], [[0.0]])
    >>> minimal_order_recovery_gain(plant)
    array([[1.]])
    """
    plant = strictly_proper_plant(G)
    if plant.ninputs != plant.noutputs:
        raise DimensionError(
            f"exact minimal-order recovery needs a square plant, got {plant.noutputs} outputs "
            f"and {plant.ninputs} inputs")
    _, _, A12, _, A22, B1, B2, _, _ = _partition(plant, np.zeros((plant.ninputs, plant.nstates)))
    if is_numerically_singular(B1):
        raise PlantAssumptionError("exact minimal-order recovery needs det(CB) ≠ 0; CB is singular")
    V2 = B2 @ np.linalg.inv(B1)
    zeros = np.linalg.eigvals(A22 - V2 @ A12) if A22.size else np.array([])
    bad = zeros[unstable_region(zeros, domain_of(plant))]
    if bad.size:
        raise PlantAssumptionError(
            "exact minimal-order recovery needs a minimum-phase plant; transmission zeros "
            + ", ".join(f"{z:.6g}" for z in bad) + " are not in the open left half plane")
    return V2


def recovery_error(observer: LuenbergerObserver, G: SystemLike, Kc: ArrayLike) -> ct.StateSpace:
    """E(s) = M(s)(I + M(s))⁻¹(I + L(s)) with L(s) = K_c(sI − A)⁻¹B (section 2.4.2.1).

    It equals K_c(sI − A)⁻¹B − K(s)G(s) for every observer of the family.

    Examples
    --------
    >>> plant = ([[0.0, 1.0], [-2.0, -3.0]], [[0.0], [1.0]], [[1.0, 0.0]], [[0.0]])
    >>> Kc, F = [[1.0, 1.0]], [[5.0], [4.0]]
    >>> obs = full_order_observer(plant, Kc, F)
    >>> E = recovery_error(obs, plant, Kc)
    >>> direct = state_feedback_loop(plant, Kc) - obs.compensator() * as_statespace(plant)
    >>> bool(abs(complex(E(2j)) - complex(direct(2j))) < 1e-12)
    True
    """
    M = observer.recovery_matrix()
    identity = np.eye(M.noutputs)
    return M * ct.feedback(as_statespace(identity), M) * (identity + state_feedback_loop(G, Kc))


def recovery_error_response(observer: LuenbergerObserver, G: SystemLike, Kc: ArrayLike,
                            omega: ArrayLike) -> NDArray[np.complex128]:
    """E(jω) = M(jω)(I + M(jω))⁻¹(I + L(jω)) evaluated point by point (section 2.4.2.1).

    The same E as :func:`recovery_error`, but formed from the responses of M and
    L at each frequency instead of from one state-space series connection. With
    recovery gains of 10¹⁰ that connection carries states on scales 10²⁰ apart and
    its response loses every digit of an E of 10⁻⁸ (it moved by a factor 4 between
    two BLAS kernels); the point-wise product keeps E's relative accuracy.

    Returns
    -------
    numpy.ndarray
        E(jω), shape ``(len(omega), m, m)``.

    Examples
    --------
    >>> plant = ([[0.0, 1.0], [-2.0, -3.0]], [[0.0], [1.0]], [[1.0, 0.0]], [[0.0]])
    >>> obs = full_order_observer(plant, [[1.0, 1.0]], [[5.0], [4.0]])
    >>> E = recovery_error_response(obs, plant, [[1.0, 1.0]], [2.0])
    >>> bool(abs(E[0, 0, 0] - complex(recovery_error(obs, plant, [[1.0, 1.0]])(2j))) < 1e-12)
    True
    """
    M = frequency_response(observer.recovery_matrix(), omega)
    L = frequency_response(state_feedback_loop(G, Kc), omega)
    identity = np.eye(M.shape[1])
    return M @ np.linalg.solve(identity + M, identity + L)
