"""The scorecard covers every thesis figure and table, and reproduced entries stay reproduced."""

from __future__ import annotations

import pytest
import yaml

from cltr import CLTRError
from cltr.thesis.reference import data_dir
from cltr.thesis.scorecard import STATUSES, counts, load_scorecard, markdown_table, verify


def test_every_chapter_4_figure_table_and_appendix_b_is_listed():
    ids = {entry.id for entry in load_scorecard()}
    assert {f"Fig. 4.{k}" for k in range(2, 37)} <= ids
    assert {f"Table 4.{k}" for k in range(1, 6)} <= ids
    assert {"Appendix B, augmented plant", "Appendix B, H∞ compensator"} <= ids


def test_reproduced_entries_still_reproduce():
    results = verify(load_scorecard())
    assert all(results.values()), [k for k, ok in results.items() if not ok]


def test_counts_and_table_have_one_row_per_entry():
    entries = load_scorecard()
    assert sum(counts(entries).values()) == len(entries)
    assert set(counts(entries)) == set(STATUSES)
    assert markdown_table(entries).count("\n") == len(entries) + 1


def test_malformed_entries_are_refused(tmp_path, monkeypatch):
    raw = yaml.safe_load((data_dir() / "scorecard.yaml").read_text())
    (tmp_path / "reference").symlink_to(data_dir() / "reference")
    for change, message in ((dict(status="perfect"), "unknown status"),
                            (dict(status="reproduced", check=None), "without a check"),
                            (dict(status="deviates", measured=None),
                             "without the measured difference"),
                            (dict(printed="section_4_3_hydraulic:lqg_Kf"), "together"),
                            (dict(check="no such figure"), "not a known figure")):
        broken = [dict(raw[0], **change), *raw[1:]]
        (tmp_path / "scorecard.yaml").write_text(yaml.safe_dump(broken, allow_unicode=True))
        monkeypatch.setenv("CLTR_DATA", str(tmp_path))
        with pytest.raises(CLTRError, match=message):
            load_scorecard()


def test_no_entry_is_left_not_yet():
    assert [entry.id for entry in load_scorecard() if entry.status == "not yet"] == []


def test_printed_numbers_marked_reproduced_round_to_the_printed_value():
    for entry in load_scorecard():
        agreement = entry.printed_agreement()
        if agreement is not None and entry.status == "reproduced":
            assert agreement.reproduced, (entry.id, agreement)
