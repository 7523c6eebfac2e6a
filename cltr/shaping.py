"""Integral action for loop shaping: the design plant, the H that shapes it, the real controller.

LQG/LTR recovers a loop L = K_c(sI − A)⁻¹B of the plant it is given. To get
integral action the loop is shaped on the plant with an integrator at each
input, G̃ = G·(I/s), and the controller applied to the real plant is then
(I/s)·K(s). :func:`integral_action` builds G̃ with its states in a fixed order,
[x_i; x_p] (integrators first, as python-control's series connection also
orders them), returns the H of Q = HᵀH that makes the design loop
W(s) = H(sI − Ã)⁻¹B̃ = I/s exactly, and maps a design's controller back.

In discrete time the integrator is T z/(z − 1), not T/(z − 1): the latter adds
a pure delay, so that the first Markov parameter C̃B̃ of the design plant
vanishes and the perfect-recovery gain B(CB)⁻¹ of section 3.4.1 does not exist.
"""

from __future__ import annotations

from dataclasses import dataclass

import control as ct
import numpy as np
from numpy.typing import NDArray

from cltr.lti import named_controller
from cltr.validation import (
    SystemLike,
    as_statespace,
    domain_of,
    require_square,
    sample_period,
    unstable_region,
)

__all__ = ["IntegralAction", "integral_action"]


@dataclass(frozen=True)
class IntegralAction:
    """A plant with an integrator at each input, for loop shaping with integral action.

    Attributes
    ----------
    plant
        The real plant G.
    integrator
        I/s (continuous) or T z/(z − 1)·I (discrete), m × m.
    design_plant
        G̃ = G·integrator, states [x_i; x_p]: Ã = [[0, 0], [B, A]], B̃ = [I; 0],
        C̃ = [D C], D̃ = 0 (continuous); Ã = [[I, 0], [B, A]], B̃ = [T I; T B],
        C̃ = [D C], D̃ = T D (discrete).
    H
        The shaping matrix of Q = HᵀH: [I 0] when A is stable, so that
        W = H(sI − Ã)⁻¹B̃ = I/s (or T/(z − 1)) exactly and σ_i(L) ≈ 1/(ω√ρ) below
        crossover (eq. 2.4-7); [I C] otherwise, since (Ã, [I 0]) is then not
        detectable.
    """

    plant: ct.StateSpace
    integrator: ct.StateSpace
    design_plant: ct.StateSpace
    H: NDArray[np.float64]

    def controller(self, K: SystemLike) -> ct.StateSpace:
        """The controller for the real plant: integrator · K, used as u = (integrator·K) e.

        ``K`` is a controller designed on ``design_plant``; the result has
        inputs ``e[i]`` and outputs ``u[i]``.
        """
        design = as_statespace(K, name="K", domain=domain_of(self.plant))
        return named_controller(self.integrator * design, "e")


def integral_action(G: SystemLike) -> IntegralAction:
    """Put an integrator at each input of a square plant, for LQG/LTR with integral action.

    Examples
    --------
    >>> import cltr
    >>> G = ct.tf([[[87.8], [-86.4]], [[108.2], [-109.6]]],
    ...           [[[75.0, 1.0], [75.0, 1.0]], [[75.0, 1.0], [75.0, 1.0]]])
    >>> shaped = integral_action(G)
    >>> design = cltr.lqg_ltr(shaped.design_plant, shaped.H, 0.01, q=1e4)
    >>> K = shaped.controller(design.controller)
    >>> T = ct.feedback(ct.ss(G) * K, np.eye(2))      # integral action: T(0) = I
    >>> K.input_labels, bool(abs(T.dcgain() - np.eye(2)).max() < 1e-8)
    (['e[0]', 'e[1]'], True)
    """
    plant = as_statespace(G, name="G")
    m = require_square(plant)
    n = plant.nstates
    discrete = domain_of(plant) == "discrete"
    T = sample_period(plant) if discrete else 1.0
    identity = np.eye(m)
    A = np.zeros((m + n, m + n))
    A[m:, :m] = plant.B
    A[m:, m:] = plant.A
    if discrete:
        A[:m, :m] = identity
        B = np.vstack([T * identity, T * plant.B])
        integrator = ct.ss(identity, T * identity, identity, T * identity, plant.dt)
    else:
        B = np.vstack([identity, np.zeros((n, m))])
        integrator = ct.ss(np.zeros((m, m)), identity, identity, np.zeros((m, m)))
    # y = C x_p + D u_p with u_p = x_i (continuous) or x_i + T v (discrete).
    C = np.hstack([plant.D, plant.C])
    D = T * plant.D if discrete else np.zeros((m, m))
    design_plant = ct.ss(A, B, C, D, plant.dt,
                         states=[f"xi[{i}]" for i in range(m)] + [f"x[{i}]" for i in range(n)])
    stable = not unstable_region(np.linalg.eigvals(plant.A), domain_of(plant)).any() if n else True
    H = np.hstack([identity, np.zeros((m, n)) if stable else plant.C])
    return IntegralAction(plant=plant, integrator=integrator, design_plant=design_plant, H=H)
