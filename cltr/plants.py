"""Named plants used by the book.

The thesis's own plants: the hydraulic actuator of section 4.3 (the double
mass–spring and the large space structure come with their chapter-4
pages). The chapter-2 illustrations
use :func:`two_by_two_example`, which is *not* from the thesis: it is chosen to
satisfy the assumptions of section 2.4 visibly (square, stable, minimum phase,
det CB ≠ 0) while having lightly damped modes that make singular-value plots
informative.
"""

from __future__ import annotations

import control as ct
import numpy as np

__all__ = ["TWO_BY_TWO_H", "hydraulic_actuator", "two_by_two_example"]


def hydraulic_actuator() -> ct.StateSpace:
    """The hydraulic actuator of section 4.3: G_o(s) = 9000/(s³ + 30s² + 700s + 1000).

    Examples
    --------
    >>> round(float(hydraulic_actuator().dcgain()), 6)
    9.0
    """
    return ct.ss(ct.tf([9000.0], [1.0, 30.0, 700.0, 1000.0]))


def two_by_two_example() -> ct.StateSpace:
    """A 2-input, 2-output, 4-state illustrative plant (not from the thesis).

    ẋ = Ax + Bu, y = Cx with C = [I 0]: poles −0.066 ± 1.96j and
    −0.58 ± 3.00j (damping ratios 0.034 and 0.19), transmission zeros −0.7 and
    −1.1, CB = [[1, 0.2], [0, 1]].

    Examples
    --------
    >>> G = two_by_two_example()
    >>> np.sort(G.zeros().real).round(6)
    array([-1.1, -0.7])
    """
    A = np.array([[0.0, 0.0, 1.0, 0.0],
                  [0.0, -1.0, 0.0, 1.0],
                  [-4.0, 1.0, -0.1, 0.0],
                  [1.0, -9.0, 0.0, -0.2]])
    B = np.array([[1.0, 0.2],
                  [0.0, 1.0],
                  [1.0, 0.0],
                  [0.0, 0.5]])
    C = np.hstack([np.eye(2), np.zeros((2, 2))])
    return ct.ss(A, B, C, np.zeros((2, 2)))


#: The loop-shaping weight H = C used with :func:`two_by_two_example`, so that
#: W(s) = H(sI − A)⁻¹B is the plant itself and L(s) ≈ G(s)/√ρ (eq. 2.4-7).
TWO_BY_TWO_H = np.hstack([np.eye(2), np.zeros((2, 2))])
