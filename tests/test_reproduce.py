"""``python -m cltr reproduce``: files, progress lines, counts and the exit status."""

from __future__ import annotations

import csv

import pytest

from cltr.__main__ import main as cltr_main
from cltr.thesis import reproduce
from cltr.thesis.reference import ReferenceCheck


def test_named_items_are_written_with_their_curves(tmp_path, capsys):
    assert cltr_main(["reproduce", "--only", "4.20", "T4.3", "--out", str(tmp_path)]) == 0
    for stem in ("fig_4_20", "table_4_3"):
        for suffix in (".png", ".pdf", ".csv"):
            assert (tmp_path / f"{stem}{suffix}").stat().st_size > 0
    with (tmp_path / "fig_4_20.csv").open() as handle:
        header = next(csv.reader(handle))
    assert header == ["omega (rad/s)", "T_cs (linear)", "T_cs (dB)", "T_c (linear)", "T_c (dB)"]
    out = capsys.readouterr().out
    assert "[ 1/2] Fig. 4.20" in out and "scorecard: reproduced:" in out


def test_unknown_items_and_commands_are_refused(capsys):
    with pytest.raises(SystemExit, match=r"no figure or table Fig\. 9\.99 .* items are 4\.2 "):
        reproduce.main(["--only", "9.99"])
    assert cltr_main(["frobnicate"]) == 2


def test_list_names_every_item(capsys):
    assert reproduce.main(["--list"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert any(line.startswith("4.20 ") for line in lines)
    assert any(line.startswith("T4.3 ") for line in lines)


def test_a_reproduced_item_that_stops_reproducing_fails_the_command(tmp_path, monkeypatch):
    def changed(data, rtol=1e-7):
        return ReferenceCheck(name=data.name, deviations={"x": 1.0}, missing=(), rtol=rtol,
                              tolerances={})
    monkeypatch.setattr(reproduce, "check_reference", changed)
    assert reproduce.main(["--only", "4.20", "--out", str(tmp_path)]) == 1
