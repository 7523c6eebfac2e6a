"""The one γ engine the three H∞ syntheses share (issue 27): ``cltr.gamma_search.synthesize``."""

from __future__ import annotations

import pytest

from cltr import InfeasibleGammaError, UndecidedGammaError
from cltr.gamma_search import LevelTests, synthesize

OPTIMUM = 0.8


def _tests(calls: list[str], units: list[str]) -> LevelTests[float]:
    """A synthesis whose levels above OPTIMUM are feasible; in "balanced" units the exact
    design is undecided (round-off), in the plant's own it is not."""

    def screen(level: float) -> float:
        calls.append("screen")
        if level <= OPTIMUM:
            raise UndecidedGammaError(f"γ = {level}: screening rejected it")
        return level

    def prove(level: float) -> float:
        calls.append("prove")
        if level <= OPTIMUM:
            raise InfeasibleGammaError(f"γ = {level}: certified")
        return level

    def design(level: float) -> float:
        calls.append(f"design in {units[0]}")
        if units[0] == "balanced" or level <= OPTIMUM:
            raise UndecidedGammaError(f"γ = {level}: the norm is not below γ")
        return level

    return LevelTests(screen=screen, prove=prove, design=design, lower=0.1,
                      start=lambda: 4.0 if units[0] == "balanced" else 2.0,
                      reformulate=lambda: units.__setitem__(0, "plant"))


def test_a_fixed_level_undecided_in_one_formulation_is_retried_in_the_other():
    calls: list[str] = []
    found = synthesize(_tests(calls, ["balanced"]), 1.0, 1e-4)
    assert (found.gamma, found.result, found.gamma_lower) == (1.0, 1.0, 0.1)
    assert calls == ["design in balanced", "design in plant"]
    assert [trial.outcome for trial in found.trials] == ["feasible"]


def test_without_a_reformulation_a_fixed_level_stays_undecided():
    tests = _tests([], ["balanced"])
    with pytest.raises(UndecidedGammaError, match="not below"):
        synthesize(LevelTests(**{**tests.__dict__, "reformulate": None}), 1.0, 1e-4)


def test_the_search_proves_its_lower_end_and_confirms_in_the_other_formulation():
    calls: list[str] = []
    found = synthesize(_tests(calls, ["balanced"]), None, 1e-3)
    assert OPTIMUM < found.gamma <= OPTIMUM * (1 + 1e-3) ** 2
    assert OPTIMUM * (1 - 2e-3) <= found.gamma_lower <= OPTIMUM
    # The balanced run never confirms a level, so the plant-units run's search is the result.
    assert "prove" in calls and "design in balanced" in calls and calls[-1] == "design in plant"
    assert found.trials and found.trials[-1].feasible
