"""The transcriptions in data/thesis/ and the printed-precision comparison."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest

from cltr import CLTRError, DimensionError
from cltr.thesis.data_paths import data_dir
from cltr.thesis.printed import compare_printed, half_unit, printed, printed_file

SEED = Path(__file__).resolve().parents[2] / "shared" / "seed" / "000_369575c8dc03f69c.txt"
FILES = sorted(path.stem for path in (data_dir() / "thesis").glob("*.yaml"))


@pytest.mark.parametrize("name", FILES)
def test_every_value_has_its_source(name):
    for key, entry in printed_file(name)["values"].items():
        assert entry["where"] and entry["raw"] and entry["line"] > 0, key


@pytest.mark.skipif(not SEED.exists(), reason="the OCR copy of the thesis is not beside the repo")
@pytest.mark.parametrize("name", FILES)
def test_raw_text_is_found_on_the_cited_line(name):
    lines = SEED.read_text().splitlines()
    for key, entry in printed_file(name)["values"].items():
        assert entry["raw"][:18] in lines[entry["line"] - 1], key


def test_half_unit_follows_the_printed_digits():
    assert half_unit("4.4325e4") == pytest.approx(0.5)
    assert half_unit("-3.8196") == pytest.approx(5e-5)
    assert half_unit("1.0e7") == pytest.approx(5e5)
    with pytest.raises(CLTRError, match="not a printed number"):
        half_unit("k_0")


def test_rounding_decides_reproduction():
    Kc = printed("section_4_2_double_mass_spring", "Kc")
    assert compare_printed(Kc.values + 4.9e-5, Kc).reproduced
    assert not compare_printed(Kc.values + np.array([0, 0, 0, 5.1e-5]), Kc).reproduced
    with pytest.raises(DimensionError, match="shape"):
        compare_printed(Kc.values[:3], Kc)


def test_symbolic_and_unknown_values_are_refused():
    with pytest.raises(CLTRError, match="not numeric"):
        printed("section_4_2_double_mass_spring", "C")
    with pytest.raises(CLTRError, match="transcribes no value"):
        printed("section_4_2_double_mass_spring", "no such value")


_WORDS = {1: "one", 2: "two", 3: "three", 4: "four", 5: "five", 6: "six", 7: "seven", 8: "eight"}
_NUMBER = re.compile(r"(?<![\w.])[-+]?(?:\d+\.?\d*|\.\d+)(?:e[+-]?\d+)?")


def _numbers_near(lines: list[str], line: int) -> tuple[set[float], str]:
    """The numbers the OCR prints from two lines before ``line`` to 22 after, and that text.

    OCR spacing is normalized ("e + 001" → e+001, "- 3.10" → −3.10); a "10^{k}" on the
    lines also admits every number times 10^k (gains printed as "10⁸ [.0001 …]").
    """
    text = "\n".join(lines[max(0, line - 3): line + 22])
    text = text.replace("−", "-").replace("÷", "+")
    text = re.sub(r"e\s*([+-])\s*(\d+)", r"e\1\2", text)
    text = re.sub(r"-\s+(?=[\d.])", "-", text)
    values = {float(match.group()) for match in _NUMBER.finditer(text)}
    scales = [10.0 ** int(k) for k in re.findall(r"10\^\{?(-?\d+)\}?", text)]
    return values | {value * scale for value in values for scale in scales}, text.lower()


@pytest.mark.skipif(not SEED.exists(), reason="the OCR copy of the thesis is not beside the repo")
@pytest.mark.parametrize("name", FILES)
def test_every_uncorrected_number_is_printed_on_its_lines(name):
    """A line-by-line audit: a transcribed number without a recorded correction is in the OCR.

    Found with its sign, as a number on the cited lines (or, for a count, as a word; the
    leading 1 of a monic polynomial is not printed). Every number the OCR does not print
    as transcribed must carry a ``correction`` with its ``evidence``.
    """
    lines = SEED.read_text().splitlines()
    for key, entry in printed_file(name)["values"].items():
        if "correction" in entry:
            assert entry.get("evidence"), key
            continue
        numbers, text = _numbers_near(lines, entry["line"])
        strings = np.atleast_1d(np.array(entry["printed"], dtype=object)).ravel()
        for position, string in enumerate(strings):
            try:
                value = float(string)
            except ValueError:
                continue
            monic = key.endswith("denominator") and position == 0 and value == 1.0
            word = value in _WORDS and _WORDS[int(value)] in text
            found = any(abs(number - value) <= 1e-9 * max(1.0, abs(value)) for number in numbers)
            assert found or monic or word, (key, string)
