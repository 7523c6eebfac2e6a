"""The thesis's printed numbers (``data/thesis/``) and whether a computation reproduces them.

Each file of ``data/thesis/`` transcribes one example section: every value is
kept as the printed string (after any recorded OCR correction), so its printed
precision is known. A computed number *reproduces* a printed one when it
rounds to it — when the two differ by at most half a unit in the last printed
digit ("within the printed precision": the scorecard's *reproduced*). An entry
whose damage no independent evidence repairs is listed under ``unread``: it
stays NaN and is compared with nothing.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, replace
from functools import cache

import numpy as np
import yaml
from numpy.typing import ArrayLike, NDArray

from cltr.errors import CLTRError, DimensionError
from cltr.thesis.data_paths import data_dir

__all__ = ["PrintedAgreement", "PrintedValue", "compare_printed", "half_unit",
           "one_digit_misreadings", "printed", "printed_file", "reference_data"]

_NUMBER = re.compile(r"^[+-]?(\d*)\.?(\d*)(?:[eE]([+-]?\d+))?$")


@dataclass(frozen=True)
class PrintedValue:
    """A printed number or array with its precision and provenance."""

    key: str
    values: NDArray[np.float64]
    half_units: NDArray[np.float64]
    text: object
    where: str
    line: int
    raw: str
    correction: str | None = None
    note: str | None = None
    #: Why the entries left NaN (the transcription's ``unread`` indices) cannot be read.
    damage: str | None = None

    def part(self, index: object) -> PrintedValue:
        """The entries ``values[index]`` (raveled) with their precision, e.g. one block of a table.

        Examples
        --------
        >>> printed("section_4_2_double_mass_spring", "Kc").part(slice(1, 3)).values
        array([0.1018, 0.4077])
        """
        return replace(self, key=f"{self.key}[{index}]", values=self.values[index].ravel(),
                       half_units=self.half_units[index].ravel())


@dataclass(frozen=True)
class PrintedAgreement:
    """How a computed array compares with a printed one.

    ``excess`` is max abs(computed − printed) / (half a unit of the last
    printed digit) over the ``compared`` entries that can be read (of ``entries``):
    at most 1 means every one of them rounds to what the thesis printed.
    """

    excess: float
    max_abs_difference: float
    max_relative_difference: float
    compared: int
    entries: int

    @property
    def reproduced(self) -> bool:
        """Whether every entry that can be read rounds to the printed value."""
        return self.excess <= 1.0


def half_unit(text: str) -> float:
    """Half a unit in the last printed digit of a number written as ``text``.

    Examples
    --------
    >>> half_unit(".2659"), half_unit("9.9920e8"), half_unit("9000")
    (5e-05, 5000.0, 0.5)
    """
    match = _NUMBER.match(text.strip())
    if match is None or not (match.group(1) or match.group(2)):
        raise CLTRError(f"{text!r} is not a printed number")
    decimals = len(match.group(2))
    exponent = int(match.group(3) or 0)
    return 0.5 * 10.0 ** (exponent - decimals)


def one_digit_misreadings(text: str) -> NDArray[np.float64]:
    """Every number that ``text`` becomes when one digit of its mantissa is read as another.

    The OCR damage pattern "a digit misread" (a 6 for an 8, a 1 for a 7);
    the exponent is kept. Sorted.

    Examples
    --------
    >>> one_digit_misreadings("1.5")[:3]
    array([0.5, 1. , 1.1])
    """
    half_unit(text)     # refuses what is not a printed number
    mantissa, _, exponent = text.strip().lower().partition("e")
    readings = {float(mantissa[:k] + digit + mantissa[k + 1:] + ("e" + exponent if exponent
                                                                  else ""))
                for k, character in enumerate(mantissa) if character.isdigit()
                for digit in "0123456789" if digit != character}
    return np.array(sorted(readings))


@cache
def printed_file(name: str) -> dict:
    """The parsed transcription ``data/thesis/<name>.yaml``."""
    path = data_dir() / "thesis" / f"{name}.yaml"
    if not path.exists():
        raise CLTRError(f"no transcription {path}")
    return yaml.safe_load(path.read_text())


@cache
def reference_data(name: str) -> dict:
    """Numbers from outside the thesis, ``data/thesis/external/<name>.yaml``, with their source.

    Reference data (e.g. the 1988 Robust-Control Toolbox demos the examples
    follow) that fill what the OCR copy lost; each file names its source.
    """
    path = data_dir() / "thesis" / "external" / f"{name}.yaml"
    if not path.exists():
        raise CLTRError(f"no reference data {path}")
    return yaml.safe_load(path.read_text())


def printed(name: str, key: str) -> PrintedValue:
    """The printed value ``key`` of transcription ``name``, as numbers with their precision.

    Examples
    --------
    >>> Kc = printed("section_4_2_double_mass_spring", "Kc")
    >>> Kc.values, float(Kc.half_units[0])
    (array([0.2659, 0.1018, 0.4077, 0.053 ]), 5e-05)
    """
    entries = printed_file(name)["values"]
    if key not in entries:
        raise CLTRError(f"{name} transcribes no value {key!r} (it has {', '.join(entries)})")
    entry = entries[key]
    text = entry["printed"]
    strings = np.array(text, dtype=object)
    try:
        values = np.vectorize(float, otypes=[float])(strings)
        halves = np.vectorize(half_unit, otypes=[float])(strings)
    except ValueError as exc:
        raise CLTRError(f"{name}:{key} is not numeric ({text!r})") from exc
    values = np.atleast_1d(values)
    unread = entry.get("unread", [])
    if unread and not entry.get("damage"):
        raise CLTRError(f"{name}:{key} leaves entries {unread} unread without saying why (damage)")
    if not all(isinstance(index, int) and 0 <= index < values.size for index in unread):
        raise CLTRError(f"{name}:{key}: unread {unread!r} are not indices of its "
                        f"{values.size} entries")
    values.reshape(-1)[unread] = np.nan
    return PrintedValue(key=key, values=values, half_units=np.atleast_1d(halves),
                        text=text, where=entry["where"], line=entry["line"], raw=entry["raw"],
                        correction=entry.get("correction"), note=entry.get("note"),
                        damage=entry.get("damage"))


def compare_printed(computed: ArrayLike, value: PrintedValue) -> PrintedAgreement:
    """Compare a computed array with a printed value, entry by entry.

    Only for numbers whose realization the thesis fixes (gains in a stated
    state ordering, scalars); realization-dependent matrices are compared by
    invariants instead.

    Raises
    ------
    DimensionError
        If the shapes differ.
    CLTRError
        If every printed entry is unread.

    Examples
    --------
    >>> Kc = printed("section_4_2_double_mass_spring", "Kc")
    >>> compare_printed([0.26588, 0.10181, 0.40772, 0.05302], Kc).reproduced
    True
    """
    computed = np.atleast_1d(np.asarray(computed, dtype=float))
    if computed.shape != value.values.shape:
        raise DimensionError(f"{value.key}: computed shape {computed.shape} differs from the "
                             f"printed {value.values.shape}")
    read = np.isfinite(value.values)
    if not read.any():
        raise CLTRError(f"{value.key}: every printed entry is unread, so nothing can be compared")
    difference = np.abs(computed - value.values)[read]
    scale = np.maximum(np.abs(value.values), value.half_units)[read]
    return PrintedAgreement(excess=float((difference / value.half_units[read]).max()),
                            max_abs_difference=float(difference.max()),
                            max_relative_difference=float((difference / scale).max()),
                            compared=int(read.sum()), entries=int(read.size))
