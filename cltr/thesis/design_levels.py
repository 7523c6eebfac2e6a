"""The levels at which the book draws its searched H∞ designs (``data/design_levels.yaml``).

A γ search stops anywhere in [γ_opt, γ_opt(1 + tol)], and which level it ends on
depends on round-off near the optimum, so a design taken where it stopped is not a
well-defined function of the plant. Each figure's design is therefore drawn at a
recorded level, fixed once by a stated rule — ``margin``: a margin above the upper
end of the search's bracket, rounded up; ``toolbox``: the toolbox's level 1, which
the thesis ran — and the search's answer is reported as its bracket.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cache
from typing import Literal

import yaml

from cltr.errors import CLTRError
from cltr.thesis.data_paths import data_dir

__all__ = ["DesignLevel", "design_level", "level_by_rule", "recorded_levels"]


@dataclass(frozen=True)
class DesignLevel:
    """One recorded level: the γ a figure's design is drawn at, and the rule that fixed it."""

    name: str
    level: float
    rule: Literal["margin", "toolbox"]
    problem: str
    search: str
    margin: float
    digits: int

    def follows_rule(self, upper: float) -> bool:
        """Whether ``level`` is what its rule gives for a search whose bracket ends at ``upper``.

        ``margin``: exactly :func:`level_by_rule`; ``toolbox``: 1, at least ``margin``
        above ``upper``.
        """
        if self.rule == "margin":
            return self.level == level_by_rule(upper, self.margin, self.digits)
        return self.level == 1.0 and self.level >= (1.0 + self.margin) * upper


def level_by_rule(upper: float, margin: float, digits: int) -> float:
    """(1 + margin)·``upper`` rounded up to ``digits`` significant digits.

    Examples
    --------
    >>> level_by_rule(0.6157493, 0.01, 3)
    0.622
    """
    target = (1.0 + margin) * upper
    unit = 10.0 ** (math.floor(math.log10(target)) - digits + 1)
    return round(math.ceil(round(target / unit, 9)) * unit, digits + 3)


@cache
def _levels() -> dict[str, DesignLevel]:
    stored = yaml.safe_load((data_dir() / "design_levels.yaml").read_text())
    margin, digits = float(stored["margin"]), int(stored["digits"])
    levels = {}
    for name, entry in stored["levels"].items():
        if entry["rule"] not in ("margin", "toolbox"):
            raise CLTRError(f"design level {name!r}: unknown rule {entry['rule']!r}")
        levels[name] = DesignLevel(name=name, level=float(entry["level"]), rule=entry["rule"],
                                   problem=str(entry["problem"]), search=str(entry["search"]),
                                   margin=margin, digits=digits)
    return levels


def design_level(name: str) -> float:
    """The recorded level γ of design ``name`` (``data/design_levels.yaml``).

    Raises
    ------
    CLTRError
        If no level is recorded under ``name``.
    """
    try:
        return _levels()[name].level
    except KeyError:
        raise CLTRError(f"no design level recorded as {name!r} in data/design_levels.yaml; "
                        f"recorded: {', '.join(sorted(_levels()))}") from None


def recorded_levels() -> dict[str, DesignLevel]:
    """Every recorded level by name."""
    return dict(_levels())
