"""The chapter-4 plants in the realizations the thesis's gains are expressed in."""

from __future__ import annotations

import numpy as np
import pytest

from cltr import DimensionError, NonFiniteError
from cltr.lti import compare_systems
from cltr.plants import (
    companion_realization,
    double_mass_spring,
    hydraulic_actuator,
    hydraulic_actuator_with_integrator,
)


def test_the_two_mass_spring_models_differ_by_the_factor_two():
    equations = double_mass_spring(2.0, 0.5, model="equations")
    computed = double_mass_spring(2.0, 0.5)
    assert np.allclose(np.poly(equations.A), [1, 1.0, 4.0, 0, 0])
    assert np.allclose(np.poly(computed.A), [1, 0.5, 2.0, 0, 0])
    assert np.allclose(computed.C, [[0, 0, 0.5, 2.0]])


def test_table_4_1_realization_is_g_o_over_s():
    Ga = hydraulic_actuator_with_integrator()
    integrator_times_Go = companion_realization([9000.0], [1.0, 30.0, 700.0, 1000.0, 0.0])
    assert compare_systems(Ga, integrator_times_Go).equivalent
    assert compare_systems(hydraulic_actuator(), companion_realization(
        [9000.0], [1.0, 30.0, 700.0, 1000.0])).equivalent


@pytest.mark.parametrize("k, b", [(0.0, 0.25), (1.5, -0.1), (float("nan"), 0.25)])
def test_nonpositive_or_nan_parameters_are_refused(k, b):
    with pytest.raises((DimensionError, NonFiniteError), match="must be"):
        double_mass_spring(k, b)
