"""Generalized plants P(s) and the mixed-sensitivity augmentation (thesis section 2.5.5.1).

A generalized plant has exogenous inputs w, controls u, errors z and
measurements y (eq. 2.6.1-1):

    ẋ = A x + B₁ w + B₂ u
    z = C₁ x + D₁₁ w + D₁₂ u
    y = C₂ x + D₂₁ w + D₂₂ u

and a controller closes it as u = K(s) y (the lower LFT of eq. 2.5.1-4).
In the mixed-sensitivity set-up y is the tracking error e = r − y_p, so this
is the same u = K(s)e convention as every other controller of :mod:`cltr`.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, replace
from functools import cached_property

import control as ct
import numpy as np
import scipy.linalg as sla
from numpy.typing import ArrayLike, NDArray

from cltr.errors import (
    ArgumentTypeError,
    DimensionError,
    PlantAssumptionError,
    StabilizabilityError,
    TimeDomainError,
)
from cltr.extrema import refined_extremum
from cltr.lti import frequency_response
from cltr.realization import balanced
from cltr.validation import (
    SystemLike,
    as_matrix,
    as_statespace,
    domain_of,
    is_numerically_singular,
    require_detectable,
    require_stabilizable,
    sample_period,
)
from cltr.weights import Weight, realize_weight

__all__ = ["GeneralizedPlant", "PlantScaling", "augment", "axis_zeros", "require_generalized"]

#: A zero counts as on the imaginary axis when its real part is below this fraction of
#: the norm of the system matrix (a weight pole at −5·10⁻⁷ beside entries of 200 is not
#: on the axis) ...
AXIS_ZERO_RTOL = 1e-10
#: ... and the smallest singular value of the system matrix at its frequency below this
#: one (a true zero gives round-off, about 10⁻¹⁶; a point near one, far more).
AXIS_RANK_RTOL = 1e-13


def axis_zeros(A: NDArray, B: NDArray, C: NDArray, D: NDArray) -> NDArray[np.complex128]:
    """Zeros on the imaginary axis of a tall or square system: where [A − sI, B; C, D] drops rank.

    Candidates are the finite zeros of a square-down (C, D rows combined by a
    fixed random matrix), which contain every zero of the tall system; each
    candidate near the axis is confirmed by the rank of the full system matrix.

    Examples
    --------
    >>> axis_zeros(np.array([[-1.0]]), np.array([[1.0]]), np.array([[0.0], [1.0]]),
    ...            np.array([[0.0], [-1.0]])).round(9)      # −s/(s + 1) on the second row
    array([0.+0.j])
    """
    n, m = B.shape
    p = C.shape[0]
    if p < m or n == 0:
        return np.zeros(0, dtype=complex)
    # In the plant's own frequency units (its fastest pole at 1): the tests below are
    # relative to the system matrix, and a plant whose time is scaled by 10⁻⁸ must
    # have the same zeros, scaled (rows of [A − sI, B] divided by ρ: the same rank).
    rho = _fastest_pole(A)
    return rho * _unit_axis_zeros(A / rho, B / rho, C, D)


def _fastest_pole(A: NDArray) -> float:
    """The largest ∣eigenvalue∣ of A, the plant's frequency scale (1 if A is nilpotent)."""
    rho = float(np.max(np.abs(np.linalg.eigvals(A)))) if A.size else 0.0
    return rho if np.isfinite(rho) and rho > 0 else 1.0


def _unit_axis_zeros(A: NDArray, B: NDArray, C: NDArray, D: NDArray) -> NDArray[np.complex128]:
    """:func:`axis_zeros` of a system in units where its fastest pole is at 1."""
    n, m = B.shape
    p = C.shape[0]
    mix = np.random.default_rng(12345).standard_normal((m, p)) if p > m else np.eye(m)
    M = np.block([[A, B], [mix @ C, mix @ D]])
    N = sla.block_diag(np.eye(n), np.zeros((m, m)))
    candidates = sla.eigvals(M, N)
    candidates = candidates[np.isfinite(candidates)]
    scale = max(float(np.linalg.norm(np.block([[A, B], [C, D]]), 2)), 1.0)
    near = candidates[np.abs(candidates.real) <= AXIS_ZERO_RTOL * np.maximum(
        scale, np.abs(candidates))]
    confirmed = []
    for z in near:
        system = np.block([[A - 1j * z.imag * np.eye(n), B], [C, D]])
        if np.linalg.svd(system, compute_uv=False)[-1] <= AXIS_RANK_RTOL * scale:
            confirmed.append(1j * z.imag)
    return np.array(confirmed, dtype=complex)


def require_generalized(P: object, method: str) -> GeneralizedPlant:
    """Return P if it is a :class:`GeneralizedPlant` with w, z, u and states, else say what to do.

    Raises
    ------
    ArgumentTypeError
        If P is a plain plant (a ``StateSpace``, ``TransferFunction`` or tuple):
        the H∞ syntheses need the generalized plant of the weighted problem.
    DimensionError
        If P has no states, no exogenous input w, no error z or no control u.
    """
    if not isinstance(P, GeneralizedPlant):
        raise ArgumentTypeError(
            f"{method} needs a GeneralizedPlant, got {type(P).__name__}: build it from your "
            "plant with cltr.augment(G, ws=..., wks=..., wt=...) for a mixed-sensitivity "
            "problem, or GeneralizedPlant.from_statespace(P, nw, nu, ny) for a plant with "
            "inputs [w; u] and outputs [z; y]")
    for size, what in ((P.n, "states"), (P.nw, "exogenous inputs w (B1 has no columns)"),
                       (P.nz, "errors z (C1 has no rows)"), (P.nu, "controls u")):
        if size == 0:
            raise DimensionError(f"{method}: the generalized plant has no {what}; the H∞ "
                                 "problem needs at least one of each")
    return P


def _log_balance(P: GeneralizedPlant
                 ) -> tuple[NDArray, NDArray, NDArray, float, float]:
    """Factors (states t, u, y, z, w) that balance the magnitudes of P's entries.

    With x the logarithms of the factors of the columns (states, u, w) and rows
    (states, z, y) of the system matrix, the scaled entry m̃ = m·e^{x_col − x_row}.
    The x minimizing Σ (log|m| + x_col − x_row)² over the nonzero entries (the
    diagonal of A excepted, which no factor changes) solve a graph-Laplacian
    system; the minimum-norm solution is taken where a global constant is free.
    """
    n, nw, nu, nz, ny = P.n, P.nw, P.nu, P.nz, P.ny
    states, controls, w, z = np.arange(n), n + np.arange(nu), n + nu, n + nu + 1
    measurements = n + nu + 2 + np.arange(ny)
    size = n + nu + 2 + ny
    blocks = [(P.A, states, states), (P.B1, states, np.full(nw, w)), (P.B2, states, controls),
              (P.C1, np.full(nz, z), states), (P.D11, np.full(nz, z), np.full(nw, w)),
              (P.D12, np.full(nz, z), controls)]
    if P.C2 is not None:
        blocks += [(P.C2, measurements, states), (P.D21, measurements, np.full(nw, w)),
                   (P.D22, measurements, controls)]
    rows, cols, logs = [], [], []
    for M, row_nodes, col_nodes in blocks:
        r, c = np.nonzero(M)
        keep = row_nodes[r] != col_nodes[c]
        rows.append(row_nodes[r][keep])
        cols.append(col_nodes[c][keep])
        logs.append(np.log(np.abs(M[r, c][keep])))
    row, col, value = (np.concatenate(v) for v in (rows, cols, logs))
    laplacian = np.zeros((size, size))
    np.add.at(laplacian, (col, col), 1.0)
    np.add.at(laplacian, (row, row), 1.0)
    np.add.at(laplacian, (col, row), -1.0)
    np.add.at(laplacian, (row, col), -1.0)
    rhs = np.zeros(size)
    np.add.at(rhs, col, -value)
    np.add.at(rhs, row, value)
    x = np.linalg.lstsq(laplacian, rhs, rcond=None)[0]
    factors = np.exp(np.clip(x, -700.0, 700.0))
    return (factors[states], factors[controls], factors[measurements], float(factors[z]),
            float(factors[w]))


@dataclass(frozen=True)
class PlantScaling:
    """How :meth:`GeneralizedPlant.balanced` rescaled a plant, to undo it afterwards.

    In the balanced plant P̃: x = diag(``states``) x̃, u = diag(``u``) ũ,
    y = diag(``y``) ỹ, z = ``z`` z̃ and w = ``w`` w̃. z and w are scaled
    uniformly, since only a common factor keeps the H∞ problem the same:
    T̃_z̃w̃ = (``w``/``z``) T_zw, so a level γ̃ of P̃ is the level γ = γ̃·``z``/``w``
    of P. ``unit_level`` says whether each level is solved at level one, with z
    divided by γ̃ (:meth:`~cltr.generalized.PlantScaling.level_problem`);
    :meth:`~cltr.generalized.PlantScaling.identity` keeps the levels.
    """

    states: NDArray[np.float64]
    u: NDArray[np.float64]
    y: NDArray[np.float64]
    z: float
    w: float
    unit_level: bool = True

    @classmethod
    def identity(cls, P: GeneralizedPlant) -> PlantScaling:
        """No scaling at all, for a plant solved in its own coordinates and levels."""
        return cls(states=np.ones(P.n), u=np.ones(P.nu), y=np.ones(P.ny), z=1.0, w=1.0,
                   unit_level=False)

    def level_problem(self, scaled: GeneralizedPlant, gamma: float
                      ) -> tuple[GeneralizedPlant, float]:
        """The problem "‖T_zw‖∞ < γ for P" as it is solved: a plant and a level.

        For a balanced plant the level is brought to one by dividing z by γ̃ (the
        convention of the Robust-Control Toolbox, which fixes the H∞ level at 1), so
        the equations are solved at the same scale whatever γ and the units are;
        ``identity()`` keeps the plant and the level as given.
        """
        level = self.scaled_gamma(gamma)
        if not self.unit_level:
            return scaled, level
        return replace(scaled, C1=scaled.C1 / level, D11=scaled.D11 / level,
                       D12=scaled.D12 / level), 1.0

    def gamma(self, scaled_gamma: float) -> float:
        """The level of the original plant that a level γ̃ of the balanced plant means."""
        return scaled_gamma * self.z / self.w

    @property
    def search_start(self) -> float | None:
        """The level a γ search starts from, γ̃ = 1 in the plant's units (None, the default)."""
        return self.gamma(1.0) if self.unit_level else None

    def scaled_gamma(self, gamma: float) -> float:
        """The level γ̃ of the balanced plant that a level γ of the original plant means."""
        return gamma * self.w / self.z

    def state_gain(self, scaled_gain: NDArray) -> NDArray:
        """K_c of u = −K_c x from K̃_c of ũ = −K̃_c x̃: K_c = diag(u) K̃_c diag(states)⁻¹."""
        return self.u[:, None] * scaled_gain / self.states[None, :]

    def scaled_state_gain(self, gain: NDArray) -> NDArray:
        """K̃_c from K_c, the inverse of :meth:`state_gain`: the gain in balanced units."""
        return gain / self.u[:, None] * self.states[None, :]

    def controller(self, scaled: ct.StateSpace) -> ct.StateSpace:
        """K(s) of u = K y from K̃(s) of ũ = K̃ ỹ: K = diag(u) K̃ diag(y)⁻¹."""
        left, right = np.diag(self.u), np.diag(1.0 / self.y)
        return ct.ss(scaled.A, scaled.B @ right, left @ scaled.C, left @ scaled.D @ right,
                     scaled.dt)


@dataclass(frozen=True)
class GeneralizedPlant:
    """A generalized plant [A B₁ B₂; C₁ D₁₁ D₁₂; C₂ D₂₁ D₂₂], continuous or discrete.

    Built by keyword, ``GeneralizedPlant(A=..., B1=..., B2=..., C1=..., D11=..., D12=...,
    C2=..., D21=..., D22=...)``. ``C2``, ``D21`` and ``D22`` may be omitted for a
    pure state-feedback problem (then there is no measured output); ``D11``,
    ``D12``, ``D21`` and ``D22`` default to zero. ``dt`` is 0 for a continuous
    plant (the default) and the sampling period T > 0 for a discrete one.

    Examples
    --------
    >>> P = GeneralizedPlant(A=[[-1.0]], B1=[[1.0]], B2=[[1.0]], C1=[[1.0], [0.0]],
    ...                      D12=[[0.0], [1.0]], C2=[[1.0]], D21=[[1.0]])
    >>> P.n, P.nw, P.nu, P.nz, P.ny
    (1, 1, 1, 2, 1)
    >>> P.ss.ninputs, P.ss.noutputs
    (2, 3)
    """

    A: NDArray[np.float64]
    B1: NDArray[np.float64]
    B2: NDArray[np.float64]
    C1: NDArray[np.float64]
    D11: NDArray[np.float64] | None = None
    D12: NDArray[np.float64] | None = None
    C2: NDArray[np.float64] | None = None
    D21: NDArray[np.float64] | None = None
    D22: NDArray[np.float64] | None = None
    dt: float = 0.0

    def __post_init__(self) -> None:
        if not (np.isfinite(self.dt) and self.dt >= 0.0):
            raise DimensionError(f"dt must be 0 (continuous) or a sampling period > 0, "
                                 f"got {self.dt}")
        A = as_matrix("A", self.A)
        n = A.shape[0]
        if A.shape != (n, n):
            raise DimensionError(f"A must be square, got {A.shape}")
        B1 = as_matrix("B1", self.B1, (n, None))
        B2 = as_matrix("B2", self.B2, (n, None))
        C1 = as_matrix("C1", self.C1, (None, n))
        nw, nu, nz = B1.shape[1], B2.shape[1], C1.shape[0]
        values = {"A": A, "B1": B1, "B2": B2, "C1": C1,
                  "D11": self._block("D11", self.D11, nz, nw),
                  "D12": self._block("D12", self.D12, nz, nu)}
        if self.C2 is None:
            if self.D21 is not None or self.D22 is not None:
                raise DimensionError("D21 and D22 need C2 (the measured output) to be given")
        else:
            C2 = as_matrix("C2", self.C2, (None, n))
            ny = C2.shape[0]
            values.update(C2=C2, D21=self._block("D21", self.D21, ny, nw),
                          D22=self._block("D22", self.D22, ny, nu))
        for key, value in values.items():
            value.setflags(write=False)
            object.__setattr__(self, key, value)

    @classmethod
    def from_statespace(cls, sys: SystemLike, nw: int, nu: int, ny: int) -> GeneralizedPlant:
        """The plant of a system with inputs [w; u] and outputs [z; y] (the inverse of :attr:`ss`).

        Examples
        --------
        >>> P = GeneralizedPlant(A=[[-1.0]], B1=[[1.0]], B2=[[2.0]], C1=[[1.0]], C2=[[3.0]])
        >>> Q = GeneralizedPlant.from_statespace(P.ss, nw=1, nu=1, ny=1)
        >>> float(Q.B2[0, 0]), float(Q.C2[0, 0])
        (2.0, 3.0)
        """
        G = as_statespace(sys, name="P")
        if G.ninputs != nw + nu or G.noutputs <= ny:
            raise DimensionError(f"P has {G.ninputs} inputs and {G.noutputs} outputs, which "
                                 f"nw = {nw}, nu = {nu}, ny = {ny} do not split")
        nz = G.noutputs - ny
        if G.dt is True:
            raise TimeDomainError(
                "P is discrete with an unspecified sampling period (dt=True); give the period, "
                "e.g. ct.ss(A, B, C, D, T)")
        return cls(A=G.A, B1=G.B[:, :nw], B2=G.B[:, nw:], C1=G.C[:nz], D11=G.D[:nz, :nw],
                   D12=G.D[:nz, nw:], C2=G.C[nz:], D21=G.D[nz:, :nw], D22=G.D[nz:, nw:],
                   dt=float(G.dt or 0.0))

    def balanced(self) -> tuple[GeneralizedPlant, PlantScaling]:
        """The plant in balanced units, and the scaling that undoes it.

        Every state, every control u and every measurement y get a factor of its
        own (a controller absorbs the u and y factors), and z and w one common
        factor each (only a common factor keeps the H∞ problem the same). The
        factors minimize the spread of the magnitudes of all nonzero entries of
        [A B₁ B₂; C₁ D₁₁ D₁₂; C₂ D₂₁ D₂₂]: Σ (log|m̃_ij|)², a linear least-squares
        problem in the logarithms of the factors. Its
        solution moves with any diagonal change of units, so the balanced plant is
        the same, to round-off, whatever units the plant came in: states scaled by
        10⁸, z by 10⁻⁸, u by 10⁵ all give it back. The syntheses solve the balanced
        plant, so that their results do not depend on the units.

        Examples
        --------
        The same plant with w in units 10⁸ and z in units 10⁻⁶ balances to the same:

        >>> P = GeneralizedPlant(A=[[-1.0, 2.0], [0.0, -3.0]], B1=[[1.0], [0.5]],
        ...                      B2=[[0.0], [1.0]], C1=[[1.0, 0.0], [0.0, 0.0]],
        ...                      D12=[[0.0], [1.0]])
        >>> Q = GeneralizedPlant(A=P.A, B1=1e8 * P.B1, B2=P.B2, C1=1e-6 * P.C1, D12=1e-6 * P.D12)
        >>> (a, scale_a), (b, scale_b) = P.balanced(), Q.balanced()
        >>> all(np.allclose(getattr(a, m), getattr(b, m)) for m in ("A", "B1", "B2", "C1", "D12"))
        True
        >>> round(scale_b.gamma(1.0) / scale_a.gamma(1.0), 6)     # γ of Q is 100 γ of P
        100.0
        """
        return self._balanced_form

    def solving_form(self, balance: bool) -> tuple[GeneralizedPlant, PlantScaling]:
        """The plant a synthesis solves, and the scaling back: :meth:`balanced`, or P as it is."""
        return self.balanced() if balance else (self, PlantScaling.identity(self))

    @cached_property
    def _balanced_form(self) -> tuple[GeneralizedPlant, PlantScaling]:
        """:meth:`balanced`, computed once per plant (its checks and its synthesis share it)."""
        t, su, sy, sz, sw = _log_balance(self)
        A = self.A * t[None, :] / t[:, None]
        B1, B2 = self.B1 * sw / t[:, None], self.B2 * su[None, :] / t[:, None]
        C1 = self.C1 * t[None, :] / sz
        D11, D12 = self.D11 * sw / sz, self.D12 * su[None, :] / sz
        C2 = D21 = D22 = None
        if self.C2 is not None:
            C2 = self.C2 * t[None, :] / sy[:, None]
            D21 = self.D21 * sw / sy[:, None]
            D22 = self.D22 * su[None, :] / sy[:, None]
        scaled = GeneralizedPlant(A=A, B1=B1, B2=B2, C1=C1, D11=D11, D12=D12, C2=C2, D21=D21,
                                  D22=D22, dt=self.dt)
        return scaled, PlantScaling(states=t, u=su, y=sy, z=sz, w=sw)

    @staticmethod
    def _block(name: str, value: ArrayLike | None, rows: int, cols: int) -> NDArray[np.float64]:
        return np.zeros((rows, cols)) if value is None else as_matrix(name, value, (rows, cols))

    @property
    def n(self) -> int:
        """Number of states."""
        return self.A.shape[0]

    @property
    def nw(self) -> int:
        """Number of exogenous inputs w."""
        return self.B1.shape[1]

    @property
    def nu(self) -> int:
        """Number of control inputs u."""
        return self.B2.shape[1]

    @property
    def nz(self) -> int:
        """Number of errors z."""
        return self.C1.shape[0]

    @property
    def ny(self) -> int:
        """Number of measured outputs y (0 for a pure state-feedback problem)."""
        return 0 if self.C2 is None else self.C2.shape[0]

    @property
    def ss(self) -> ct.StateSpace:
        """The plant as a ``StateSpace`` with inputs [w; u] and outputs [z; y]."""
        B = np.hstack([self.B1, self.B2])
        C, D = self.C1, np.hstack([self.D11, self.D12])
        outputs = [f"z[{i}]" for i in range(self.nz)]
        if self.C2 is not None:
            C = np.vstack([C, self.C2])
            D = np.vstack([D, np.hstack([self.D21, self.D22])])
            outputs += [f"y[{i}]" for i in range(self.ny)]
        inputs = [f"w[{i}]" for i in range(self.nw)] + [f"u[{i}]" for i in range(self.nu)]
        return ct.ss(self.A, B, C, D, self.dt, inputs=inputs, outputs=outputs)

    @property
    def domain(self) -> str:
        """``"continuous"`` or ``"discrete"``."""
        return "discrete" if self.dt else "continuous"

    def require_domain(self, domain: str, method: str) -> None:
        """Raise :class:`~cltr.errors.TimeDomainError` unless the plant is ``domain``."""
        if self.domain != domain:
            other = "cltr.discrete_hinf_state_feedback" if domain == "continuous" else (
                "the continuous syntheses")
            raise TimeDomainError(f"{method} needs a {domain} generalized plant; this one is "
                                  f"{self.domain} (dt = {self.dt}); see {other}")

    def require_hinf_assumptions(self, method: str, *, measured: bool) -> None:
        """Raise unless (A, B₂) is stabilizable and, with ``measured``, (A, C₂) detectable.

        The message names the modes and the usual cause: a weight's pole on or
        right of the imaginary axis.
        """
        hint = (" A weight's pole on the imaginary axis or right of it (an integrator in ws) "
                "is neither moved by u nor seen by y: put it at s = −ε (e.g. 1/(s + 1e-3) "
                "for 1/s).")
        # On the units-free plant: a PBH rank test relative to ‖[A B₂]‖ otherwise calls
        # a B₂ of 0.1 beside an A of 3·10⁵ rank-deficient (COMPleib PAS).
        P = self.balanced()[0] if self.domain == "continuous" else self
        try:
            require_stabilizable(P.A, P.B2, names=("A", "B2"), domain=self.domain)
            if measured:
                require_detectable(P.A, P.C2, names=("A", "C2"), domain=self.domain)
        except StabilizabilityError as exc:
            raise StabilizabilityError(f"{method}: {exc}." + hint) from exc

    def axis_zero_findings(self, *, measured: bool) -> list[str]:
        """The zeros on the imaginary axis of P₁₂ (and, with ``measured``, of P₂₁), in words.

        Only blocks whose D (D₁₂, D₂₁) has full rank are examined; such a zero
        leaves the two-Riccati (DGKF) equations without a stabilizing solution at
        any γ. The rank tests run on the units-free plant: time in units of its
        fastest pole, then :meth:`balanced`.
        """
        if self.domain != "continuous":
            return []
        # In time units where the fastest pole is at 1, then balanced: time scaled by
        # 10⁻⁸ is no diagonal change of units, and balancing alone left the zeros of
        # such a plant within "round-off" of the axis (issue 25).
        rho = _fastest_pole(self.A)
        P = (replace(self, A=self.A / rho, B1=self.B1 / rho, B2=self.B2 / rho)
             if rho != 1.0 else self).balanced()[0]
        blocks = [("P12 = (A, B2, C1, D12)", P.A, P.B2, P.C1, P.D12)]
        if measured:
            blocks.append(("P21 = (A, B1, C2, D21)", P.A.T, P.C2.T, P.B1.T, P.D21.T))
        findings = []
        for name, A, B, C, D in blocks:
            if np.linalg.matrix_rank(D) < D.shape[1]:
                continue
            zeros = axis_zeros(A, B, C, D)
            if zeros.size:
                findings.append(f"{name} has a zero at s = {zeros[0]:.6g} on the imaginary axis")
        return findings

    def require_measurement(self) -> None:
        """Raise unless the plant has a measured output (C₂ given)."""
        if self.C2 is None:
            raise DimensionError("this method needs the measured output y: give C2 (and D21)")

    def closed_loop(self, K: SystemLike) -> ct.StateSpace:
        """The lower LFT T_zw = P₁₁ + P₁₂K(I − P₂₂K)⁻¹P₂₁ with u = K(s)y (eq. 2.5.1-4).

        Raises
        ------
        DimensionError
            If K does not map the ny measurements to the nu controls, or the
            loop is ill-posed (I − D₂₂D_K singular).
        """
        Ks = self._controller(K)
        loop = np.eye(self.ny) - self.D22 @ Ks.D
        # y = M⁻¹(C2 x + D22 C_K x_K + D21 w), u = C_K x_K + D_K y
        inverse = np.linalg.inv(loop)
        Cy = inverse @ np.hstack([self.C2, self.D22 @ Ks.C])
        Dy = inverse @ self.D21
        Cu = np.hstack([np.zeros((self.nu, self.n)), Ks.C]) + Ks.D @ Cy
        Du = Ks.D @ Dy
        A = np.block([[self.A, np.zeros((self.n, Ks.nstates))],
                      [np.zeros((Ks.nstates, self.n)), Ks.A]])
        A = A + np.vstack([self.B2 @ Cu, Ks.B @ Cy])
        B = np.vstack([self.B1 + self.B2 @ Du, Ks.B @ Dy])
        C = np.hstack([self.C1, np.zeros((self.nz, Ks.nstates))]) + self.D12 @ Cu
        D = self.D11 + self.D12 @ Du
        return ct.ss(A, B, C, D, self.dt)

    def _controller(self, K: SystemLike) -> ct.StateSpace:
        """K as a state-space system, checked to close a well-posed LFT with this plant."""
        self.require_measurement()
        Ks = as_statespace(K, name="K", domain=self.domain)
        if (Ks.ninputs, Ks.noutputs) != (self.ny, self.nu):
            raise DimensionError(
                f"K must map the {self.ny} measurements to the {self.nu} controls; "
                f"it has {Ks.ninputs} inputs and {Ks.noutputs} outputs")
        if is_numerically_singular(np.eye(self.ny) - self.D22 @ Ks.D):
            raise DimensionError("the LFT is ill-posed: I − D22 D_K is singular")
        return Ks

    def closed_loop_response(self, K: SystemLike, omega: ArrayLike) -> NDArray[np.complex128]:
        """T_zw(jω) = P₁₁ + P₁₂K(I − P₂₂K)⁻¹P₂₁ closed on the frequency responses of P and K.

        The same T_zw as :meth:`closed_loop`, without forming its realization: with
        compensator gains of 10¹⁴ that realization's response loses digits (σ̄(T_c)
        of the large space structure moved by 4·10⁻⁴ between BLAS kernels). P and K
        are evaluated separately, K on its power-of-two balanced realization, and the
        LFT is closed at each frequency. Shape ``(len(omega), nz, nw)``.

        Examples
        --------
        >>> P = GeneralizedPlant(A=[[-1.0]], B1=[[1.0]], B2=[[1.0]], C1=[[1.0]], D12=[[0.0]],
        ...                      C2=[[1.0]], D21=[[0.0]])
        >>> K = ct.ss([], [], [], [[-2.0]])
        >>> bool(abs(P.closed_loop_response(K, [1.0])[0, 0, 0] - P.closed_loop(K)(1j)) < 1e-15)
        True
        """
        return self._closed_loop_responses(K)(omega)

    def _closed_loop_responses(self, K: SystemLike
                               ) -> Callable[[ArrayLike], NDArray[np.complex128]]:
        """:meth:`closed_loop_response` as a function of ω, K checked and balanced once."""
        plant, controller = self.ss, balanced(self._controller(K))
        z, w = slice(0, self.nz), slice(0, self.nw)
        y, u = slice(self.nz, None), slice(self.nw, None)

        def responses(omega: ArrayLike) -> NDArray[np.complex128]:
            P = frequency_response(plant, omega)
            Kw = frequency_response(controller, omega)
            loop = np.eye(self.ny) - P[:, y, u] @ Kw
            return P[:, z, w] + P[:, z, u] @ Kw @ np.linalg.solve(loop, P[:, y, w])

        return responses

    def closed_loop_peak(self, K: SystemLike, near: float) -> float:
        """Max σ̄(T_zw(jω)) near ω = ``near``, closed on the responses of P and K.

        A second evaluation of the level reached, beside the exact norm of the
        loop's realization (:meth:`closed_loop`), whose gains can cost it digits:
        :meth:`closed_loop_response` on 81 points over a decade each side of
        ``near``, its three highest local peaks refined by Brent's method
        (:func:`cltr.extrema.refined_extremum`).
        A peak at ``near`` = 0 is looked for from 10⁻³ times the plant's slowest
        nonzero pole up to that pole.
        """
        if near > 0:
            grid = np.geomspace(near / 10.0, near * 10.0, 81)
        else:
            magnitudes = np.abs(np.linalg.eigvals(self.A))
            slowest = float(magnitudes[magnitudes > 0].min()) if np.any(magnitudes > 0) else 1.0
            grid = np.geomspace(1e-3 * slowest, slowest, 81)

        responses = self._closed_loop_responses(K)

        def sigma(omega: float) -> float:
            return float(np.linalg.svd(responses([omega])[0], compute_uv=False)[0])

        # The grid in one evaluation; Brent refines its three highest local peaks (a flat
        # peak, such as the hydraulic loop's below 10⁻³ rad/s, makes nearly every grid
        # point one), each evaluation at one frequency.
        samples = np.linalg.svd(responses(grid), compute_uv=False)[:, 0]
        return refined_extremum(sigma, grid, kind="max", samples=samples, keep=3).value

    def state_feedback_closed_loop(self, Kc: ArrayLike) -> ct.StateSpace:
        """T_cs(s) = (C₁ − D₁₂K_c)(sI − A + B₂K_c)⁻¹B₁ + D₁₁ with u = −K_c x (eq. 2.6.2-3)."""
        gain = as_matrix("Kc", Kc, (self.nu, self.n))
        return ct.ss(self.A - self.B2 @ gain, self.B1, self.C1 - self.D12 @ gain, self.D11,
                     self.dt)


def _markov_terms(G: ct.StateSpace, weight: Weight) -> tuple[NDArray, NDArray]:
    """C₁ and D₁₂ contributions of W's polynomial part Σ P_k s^k acting on y_p = G u.

    s^k y_p = C A^k x + C A^{k−1} B u, valid when D = 0 and C A^j B = 0 for
    j < k − 1 (otherwise W G is improper and no state space realizes it).
    """
    C_term = np.zeros((weight.size, G.nstates))
    D_term = np.zeros((weight.size, G.ninputs))
    for k, P in enumerate(weight.polynomial, start=1):
        if not np.any(P):
            continue
        markov = [G.D] + [G.C @ np.linalg.matrix_power(G.A, j) @ G.B for j in range(k - 1)]
        scale = max(1.0, float(np.abs(G.C).max() * np.abs(G.B).max()))
        if any(np.abs(M).max(initial=0.0) > 1e-12 * scale for M in markov):
            raise PlantAssumptionError(
                f"the improper weight term s^{k} on T needs a plant of relative degree ≥ {k} "
                "(W(s)G(s) must be proper)")
        C_term = C_term + P @ G.C @ np.linalg.matrix_power(G.A, k)
        D_term = D_term + P @ G.C @ np.linalg.matrix_power(G.A, k - 1) @ G.B
    return C_term, D_term


def augment(G: SystemLike, *, ws: object = None, wks: object = None, wt: object = None
            ) -> GeneralizedPlant:
    """The mixed-sensitivity generalized plant of section 2.5.5.1.

    With w = r and the measurement y = e = r − y_p (so D₂₁ = I, D₂₂ = −D_p),
    the errors are z = [W_S e; W_KS u; W_T y_p] for the weights given, so that
    the closed loop is T_zw = [W_S S; W_KS KS; W_T T]. ``ws`` is the thesis's
    W₁ (on S), ``wt`` its W₂ (on T); ``wks`` is the control weight of MATLAB's
    three-weight form (``augw``'s W2). The states are ordered [x_p; x_ws;
    x_wks; x_wt], as in the thesis.

    Improper ``wt`` (e.g. s/2000 of section 4.5) is absorbed into C₁ and D₁₂
    through the plant's Markov parameters, which needs W_T G to be proper.

    A discrete plant takes discrete weights with its sampling period (or
    numbers), and gives a discrete plant (``dt`` = T) for
    :func:`cltr.discrete_state_feedback.discrete_hinf_state_feedback`; discrete
    weights must be proper. This is MATLAB's ``augw`` in either domain.

    Raises
    ------
    DimensionError
        If a weight has the wrong size or no weight is given.
    PlantAssumptionError
        If ``ws`` or ``wks`` is improper, or W_T G is improper (or, for a
        discrete plant, any weight is improper).
    TimeDomainError
        If a weight's time domain or sampling period is not the plant's.

    Examples
    --------
    >>> import control as ct
    >>> G = ct.tf([9000.0], [1.0, 30.0, 700.0, 1000.0])
    >>> P = augment(G, ws=ct.tf([5.0], [1.0, 0.001]), wt=ct.tf([9.5, 95.0], [1.0, 300.0]))
    >>> P.n, P.nz, P.ny, float(np.abs(P.D12).max())
    (5, 2, 1, 0.0)
    """
    plant = as_statespace(G, name="G")
    dt = sample_period(plant) if domain_of(plant) == "discrete" else 0.0
    p, m = plant.noutputs, plant.ninputs
    if ws is None and wks is None and wt is None:
        raise DimensionError("augment needs at least one of ws, wks, wt")
    parts = []
    for name, spec, size in (("ws", ws, p), ("wks", wks, m), ("wt", wt, p)):
        if spec is None:
            continue
        weight = realize_weight(spec, size, name, dt)
        if weight.polynomial and (name != "wt" or dt):
            raise PlantAssumptionError(
                f"{name} must be proper; only the weight on T (wt) of a continuous plant may "
                "be improper")
        parts.append((name, weight))
    n_p = plant.nstates
    offsets, total = [], n_p
    for _, weight in parts:
        offsets.append(total)
        total += weight.proper.nstates
    A = np.zeros((total, total))
    A[:n_p, :n_p] = plant.A
    B1 = np.zeros((total, p))
    B2 = np.zeros((total, m))
    B2[:n_p] = plant.B
    C1_list, D11_list, D12_list = [], [], []
    for (name, weight), offset in zip(parts, offsets, strict=True):
        W = weight.proper
        k = W.nstates
        block = slice(offset, offset + k)
        A[block, block] = W.A
        C1 = np.zeros((weight.size, total))
        C1[:, block] = W.C
        if name == "ws":            # input e = w − C_p x_p − D_p u
            A[block, :n_p] = -W.B @ plant.C
            B1[block] = W.B
            B2[block] = -W.B @ plant.D
            C1[:, :n_p] = -W.D @ plant.C
            D11_list.append(W.D)
            D12_list.append(-W.D @ plant.D)
        elif name == "wks":         # input u
            B2[block] = W.B
            D11_list.append(np.zeros((m, p)))
            D12_list.append(W.D)
        else:                       # input y_p = C_p x_p + D_p u
            A[block, :n_p] = W.B @ plant.C
            B2[block] = W.B @ plant.D
            C_poly, D_poly = _markov_terms(plant, weight)
            C1[:, :n_p] = W.D @ plant.C + C_poly
            D11_list.append(np.zeros((p, p)))
            D12_list.append(W.D @ plant.D + D_poly)
        C1_list.append(C1)
    C2 = np.zeros((p, total))
    C2[:, :n_p] = -plant.C
    return GeneralizedPlant(A=A, B1=B1, B2=B2, C1=np.vstack(C1_list), D11=np.vstack(D11_list),
                            D12=np.vstack(D12_list), C2=C2, D21=np.eye(p), D22=-plant.D, dt=dt)
