"""The transcriptions in data/thesis/ and the printed-precision comparison."""

from __future__ import annotations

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
