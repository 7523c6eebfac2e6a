"""Every kind of bad input raises a cltr exception whose message names the condition."""

from __future__ import annotations

import control as ct
import numpy as np
import pytest

from cltr import (
    CLTRError,
    DimensionError,
    NonFiniteError,
    StabilizabilityError,
    TimeDomainError,
    hinf_norm,
    internal_stability,
)
from cltr.ltr import kalman_bucy_filter, lqg_ltr, lqr_loop_shaping
from cltr.plants import TWO_BY_TWO_H, two_by_two_example

G = two_by_two_example()


@pytest.mark.parametrize("call, error, message", [
    # wrong dimensions
    (lambda: lqr_loop_shaping(G, np.ones((2, 3)), 1.0), DimensionError, "H must have shape"),
    (lambda: lqg_ltr(ct.ss(G.A, G.B[:, :1], G.C, np.zeros((2, 1))), TWO_BY_TWO_H, 1.0, 10.0),
     DimensionError, "must be square"),
    (lambda: lqr_loop_shaping(([[0.0, 1.0]], [[1.0]], [[1.0]], [[0.0]]), [[1.0]], 1.0),
     DimensionError, "G.A must be square"),
    (lambda: internal_stability(G, np.ones((3, 2))), DimensionError, "K must map"),
    # NaN and infinity
    (lambda: lqr_loop_shaping(G, np.full((2, 4), np.nan), 1.0), NonFiniteError, "H has NaN"),
    (lambda: hinf_norm(ct.ss([[np.inf]], [[1.0]], [[1.0]], [[0.0]])), NonFiniteError,
     "sys.A has NaN or infinite"),
    (lambda: lqg_ltr(G, TWO_BY_TWO_H, float("nan"), 10.0), NonFiniteError, "rho must be finite"),
    (lambda: lqg_ltr(G, TWO_BY_TWO_H, -1.0, 10.0), DimensionError, "rho must be positive"),
    # wrong time domain
    (lambda: lqg_ltr(ct.c2d(G, 0.1), TWO_BY_TWO_H, 1.0, 10.0), TimeDomainError,
     "discrete-time system"),
    (lambda: internal_stability(G, ct.c2d(ct.ss(-np.eye(2), np.eye(2), np.eye(2), 0 * np.eye(2)),
                                          0.1)), TimeDomainError, "continuous-time system is"),
    # unstabilizable / undetectable
    (lambda: lqr_loop_shaping(([[1.0, 0.0], [0.0, -1.0]], [[0.0], [1.0]], [[1.0, 1.0]], [[0.0]]),
                              [[1.0, 1.0]], 1.0),
     StabilizabilityError, r"\(A, B\) is not stabilizable"),
    (lambda: lqr_loop_shaping(([[1.0, 0.0], [0.0, -1.0]], [[1.0], [1.0]], [[1.0, 1.0]], [[0.0]]),
                              [[0.0, 1.0]], 1.0),
     StabilizabilityError, r"\(A, H\) is not detectable"),
    (lambda: kalman_bucy_filter(([[1.0, 0.0], [0.0, -1.0]], [[1.0], [1.0]], [[0.0, 1.0]],
                                 [[0.0]]), 10.0),
     StabilizabilityError, r"\(A, C\) is not detectable"),
    # not a system
    (lambda: hinf_norm("G(s)"), DimensionError, "must be a StateSpace"),
])
def test_refusal_names_the_condition(call, error, message):
    with pytest.raises(error, match=message) as info:
        call()
    assert isinstance(info.value, CLTRError)


def test_argument_errors_are_value_errors_too():
    with pytest.raises(ValueError):
        lqr_loop_shaping(G, np.ones((2, 3)), 1.0)
