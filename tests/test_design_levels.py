"""The recorded design levels (data/design_levels.yaml) follow their rules on today's searches."""

from __future__ import annotations

import numpy as np
import pytest

from cltr.errors import CLTRError
from cltr.thesis import discrete_hydraulic, hydraulic_actuator, large_space_structure
from cltr.thesis.design_levels import design_level, level_by_rule, recorded_levels
from cltr.thesis.reference import deviation


def _brackets() -> dict[str, np.ndarray]:
    return {**hydraulic_actuator.optimum_brackets(), **large_space_structure.optimum_brackets(),
            "discrete_hydraulic_cltr": discrete_hydraulic.optimum_bracket()}


def test_every_recorded_level_follows_its_rule_and_lies_above_the_proved_optimum():
    brackets = _brackets()
    assert set(brackets) == set(recorded_levels())
    for name, level in recorded_levels().items():
        lower, upper = brackets[name]
        assert lower <= upper
        assert level.follows_rule(upper), (name, level.level, upper)
        # A design drawn at the level is clear of the optimum by the margin.
        assert level.level >= (1.0 + level.margin) * upper


def test_rule_rounds_up_to_three_digits():
    assert level_by_rule(0.5949055, 0.01, 3) == 0.601
    assert level_by_rule(0.8960785, 0.01, 3) == 0.906
    assert level_by_rule(0.99, 0.0, 3) == 0.99


def test_unknown_level_is_refused_by_name():
    with pytest.raises(CLTRError, match="no design level recorded as 'nonsense'"):
        design_level("nonsense")


def test_brackets_are_compared_as_brackets():
    assert deviation("optimum_bracket", np.array([0.9, 1.0]), np.array([0.95, 1.05])) == 0.0
    assert deviation("optimum_bracket", np.array([0.9, 1.0]), np.array([1.1, 1.2])) > 0.09
    assert deviation("x_excess", np.array([0.5, 0.2]), np.array([0.5, 0.205])) == \
        pytest.approx(0.005)


def test_round_off_zeros_below_the_floor_agree():
    stored = np.array([1.0, 1e-13, 0.5])
    assert deviation("value", np.array([1.0, -3e-12, 0.5]), stored) == 0.0
    assert deviation("value", np.array([1.0, 2e-9, 0.5]), stored) > 1.0


def test_roots_are_compared_as_complex_numbers():
    from cltr.thesis.reference import deviations

    # A double pole at −1 split by round-off into −1 ± 1e-8j is 1e-8 away, not 100 % away.
    stored = {"p_real": np.array([-1.0, -1.0, -5.0]), "p_imag": np.array([0.0, 0.0, 0.0])}
    computed = {"p_real": np.array([-1.0, -1.0, -5.0]), "p_imag": np.array([-1e-8, 1e-8, 0.0])}
    moved = deviations(computed, stored)
    assert moved["p_imag"] == moved["p_real"] == pytest.approx(1e-8)
    # Table 4.3's naming: the real parts without a suffix.
    assert deviations({"q": np.array([2.0]), "q_imag": np.array([1.0])},
                      {"q": np.array([2.0]), "q_imag": np.array([-1.0])})["q"] == \
        pytest.approx(2 / np.sqrt(5))
