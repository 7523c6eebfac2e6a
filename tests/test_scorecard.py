"""The scorecard covers every thesis figure and table, its statuses say what was checked,
reproduced entries stay reproduced, and no transcription correction is circular."""

from __future__ import annotations

import re
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
import yaml

from cltr import CLTRError
from cltr.thesis.printed import compare_printed, printed, printed_file
from cltr.thesis.reference import data_dir, load_reference
from cltr.thesis.scorecard import (
    STATUSES,
    circular_corrections,
    counts,
    fits,
    load_scorecard,
    markdown_table,
    overview_html,
)

BOOK = Path(__file__).resolve().parents[1] / "book"


def test_every_chapter_4_figure_table_and_appendix_b_is_listed():
    ids = {entry.id for entry in load_scorecard()}
    assert {f"Fig. 4.{k}" for k in range(2, 37)} <= ids
    assert {f"Table 4.{k}" for k in range(1, 6)} <= ids
    assert {"Appendix B, augmented plant", "Appendix B, H∞ compensator"} <= ids


def test_reproduced_entries_round_to_the_printed_values_in_their_references():
    """Each reproduced printed number's stored reference array rounds to the printed value.

    That the designs still compute those arrays is ``verify``'s part, which the
    scorecard page runs under nbval in the same test command (and CI under two
    more BLAS kernels); recomputing every check here as well took a quarter of
    all worker time (issue 27).
    """
    reproduced = [e for e in load_scorecard() if e.status == "reproduced"]
    assert reproduced and all(e.check for e in reproduced)
    for entry in reproduced:
        if entry.printed:
            name, key = entry.printed.split(":")
            stored = load_reference(entry.check)[entry.computed]
            assert compare_printed(stored, printed(name, key)).reproduced, entry.id


def test_the_scorecard_page_runs_verify():
    """The page's assertions are where the reproduced entries are recomputed in pytest."""
    source = (BOOK / "scorecard.ipynb").read_text()
    assert "results = verify(entries)" in source and "all(results.values())" in source


def test_counts_table_and_overview_have_one_item_per_entry():
    entries = load_scorecard()
    assert sum(counts(entries).values()) == len(entries)
    assert set(counts(entries)) == set(STATUSES)
    assert markdown_table(entries).count("\n") == len(entries) + 1
    assert overview_html(entries).count("<span title=") == len(entries)


def test_malformed_entries_are_refused(tmp_path, monkeypatch):
    raw = yaml.safe_load((data_dir() / "scorecard.yaml").read_text())
    (tmp_path / "reference").symlink_to(data_dir() / "reference")
    (tmp_path / "thesis").symlink_to(data_dir() / "thesis")
    number = next(item for item in raw if item["status"] == "reproduced")
    figure = next(item for item in raw if item["kind"] == "figure")
    for base, change, message in (
            (number, dict(status="perfect"), "unknown status"),
            (number, dict(check=None), "without a check"),
            (number, dict(recipe=None), "without its recipe"),
            (number, dict(status="deviates", measured=None), "without the measured difference"),
            (number, dict(status="deviates", cause="solver residue"), "without a cause"),
            (figure, dict(status="reproduced"), "a figure is"),
            (figure, dict(design=None), "thesis's design or a substitute"),
            (number, dict(printed="section_4_3_hydraulic:lqg_Kf", computed=None), "together"),
            (number, dict(check="no such figure"), "not a known figure"),
            # Issue 26: Figs 4.20–4.22 quoted an older design's numbers, typed in.
            (next(item for item in raw if item["id"] == "Fig. 4.21"),
             dict(measured="‖W₁S‖∞ = 0.504 at level 0.595"), r"types in \['0.504', '0.595'\]"),
            (number, dict(measured="{fig_4_20.no_such_array:.3f}"), "names no stored value"),
            (number, dict(fit="γ read off the gain", fit_parameters=1, remaining=None),
             "printed entries that remain as the test")):
        broken = [dict(base, **change), *[item for item in raw if item is not base]]
        (tmp_path / "scorecard.yaml").write_text(yaml.safe_dump(broken, allow_unicode=True))
        monkeypatch.setenv("CLTR_DATA", str(tmp_path))
        with pytest.raises(CLTRError, match=message):
            load_scorecard()


def test_no_reproduced_entry_is_an_input_or_a_count():
    for entry in load_scorecard():
        if entry.status == "reproduced":
            assert (entry.printed or entry.compares) and entry.recipe, entry.id
            assert "order" not in entry.id and "= B₁" not in entry.id, entry.id


def test_no_correction_is_circular():
    assert circular_corrections(load_scorecard()) == []


def _problems_with(tmp_path, monkeypatch, name: str, raw: dict) -> list[str]:
    """What circular_corrections finds with transcription ``name`` replaced by ``raw``."""
    if not (tmp_path / "thesis").exists():
        for entry in ("reference", "scorecard.yaml"):
            (tmp_path / entry).symlink_to(data_dir() / entry)
        (tmp_path / "thesis").mkdir()
        for path in (data_dir() / "thesis").glob("*.yaml"):
            (tmp_path / "thesis" / path.name).write_text(path.read_text())
    (tmp_path / "thesis" / f"{name}.yaml").write_text(yaml.safe_dump(raw, allow_unicode=True))
    monkeypatch.setenv("CLTR_DATA", str(tmp_path))
    printed_file.cache_clear()
    try:
        return circular_corrections(load_scorecard())
    finally:
        printed_file.cache_clear()


NOTHING_COUNTS = ("no evidence item counts (a fit, an item without uses, or one that does not "
                  "decide the reading)")


def test_a_correction_fitted_to_the_number_it_reproduces_is_found(tmp_path, monkeypatch):
    """The withdrawn A_g(3,3) = −511.7 reading, whose only evidence was a fit to K_c."""
    name = "section_4_5_large_space_structure"
    raw = yaml.safe_load((data_dir() / "thesis" / f"{name}.yaml").read_text())
    raw["values"]["Ag"]["evidence"] = [{"kind": "fitted to", "uses": ["lqg_Kc"],
                                        "detail": "fits the printed LQG/LTR gain best"}]
    assert _problems_with(tmp_path, monkeypatch, name, raw) == [f"{name}:Ag: {NOTHING_COUNTS}"]
    raw["values"]["Ag"]["evidence"] = [{"kind": "another printed number", "uses": ["lqg_Kc"],
                                        "detail": "the LQG/LTR gain comes out with it"}]
    assert _problems_with(tmp_path, monkeypatch, name, raw) == [
        f"{name}:Ag: its only evidence is lqg_Kc, which the scorecard marks reproduced"]


def test_an_item_that_names_no_uses_or_decides_nothing_counts_for_nothing(tmp_path, monkeypatch):
    """Issue 26: 4.3 K_f's "4.4325e4" passed only because its format item named no ``uses``;
    that item proves a digit is lost, not which one."""
    name = "section_4_3_hydraulic"
    raw = yaml.safe_load((data_dir() / "thesis" / f"{name}.yaml").read_text())
    withdrawn = dict(raw["values"]["lqg_Kf"], printed=["1.0e7", "4.4325e4", "109.0398", ".1557"],
                     correction="read as 4.4325e4")
    del withdrawn["unread"], withdrawn["damage"]
    for evidence in (
            [{"kind": "dimensions", "detail": "0.4325e4 would be written 4.325e3"},
             {"kind": "fitted to", "detail": "the design gives 4.43246e4", "uses": ["lqg_Kf"]}],
            [{"kind": "dimensions", "detail": "a digit is lost", "uses": [], "decides": False}]):
        raw["values"]["lqg_Kf"] = dict(withdrawn, evidence=evidence)
        assert _problems_with(tmp_path, monkeypatch, name, raw) == [
            f"{name}:lqg_Kf: {NOTHING_COUNTS}"]
    # Evidence from another transcription names it as file:key and is checked against it.
    raw["values"]["lqg_Kf"] = dict(withdrawn, evidence=[
        {"kind": "another printed number", "detail": "x", "uses": [f"{name}:lqg_Kc"]}])
    raw["values"]["lqg_Kc"]["correction"] = "none"
    raw["values"]["lqg_Kc"]["evidence"] = [
        {"kind": "another printed number", "detail": "y", "uses": [f"{name}:lqg_Kf"]}]
    assert _problems_with(tmp_path, monkeypatch, name, raw) == [
        f"{name}:lqg_Kc: its only evidence is lqg_Kf, which the scorecard marks reproduced",
        f"{name}:lqg_Kf: its only evidence is lqg_Kc, which the scorecard marks reproduced"]


def test_an_unread_entry_is_compared_with_nothing():
    Kf = printed("section_4_3_hydraulic", "lqg_Kf")
    assert np.isnan(Kf.values[1]) and "lost a digit" in Kf.damage
    agreement = compare_printed([1.0e7, 12345.0, 109.0398, 0.1557], Kf)
    assert agreement.reproduced and (agreement.compared, agreement.entries) == (3, 4)
    assert not compare_printed([1.0e7, 12345.0, 109.04, 0.1557], Kf).reproduced
    assert not compare_printed([1.0e7, 12345.0, np.nan, 0.1557], Kf).reproduced
    nothing = replace(Kf, values=np.full(4, np.nan))
    with pytest.raises(CLTRError, match="every printed entry is unread"):
        compare_printed(np.zeros(4), nothing)


def test_the_intro_states_the_current_counts():
    entries = load_scorecard()
    text = " ".join((BOOK / "intro.md").read_text().split())
    tally = counts(entries)
    thesis_designs = sum(1 for e in entries
                         if e.status == "properties hold" and e.design == "thesis")
    for words in (f"Of its {len(entries)} entries", f"{tally['reproduced']} printed results",
                  f"{tally['input']} are **inputs**", f"{tally['by construction']} hold",
                  f"{tally['properties hold']} figures", f"{thesis_designs} of them",
                  f"{tally['deviates']} **deviate**", f"{len(fits(entries))} of them are fits"):
        assert re.search(re.escape(words), text), words
    remaining = sorted({e.remaining for e in fits(entries)})
    assert f"leave {' or '.join(map(str, remaining))} printed entries as the test" in text


def test_quoted_numbers_are_the_stored_reference_values():
    """Issue 26: a scorecard text's numbers about our designs come from the reference data."""
    from cltr.thesis.reference import load_reference
    from cltr.thesis.scorecard import QUOTE, QUOTING

    raw = {item["id"]: item for item in yaml.safe_load((data_dir() / "scorecard.yaml").read_text())}
    entries = {entry.id: entry for entry in load_scorecard()}
    for name in QUOTING:
        quotes = QUOTE.findall(raw[name]["measured"])
        assert quotes, name                               # every such entry quotes its data
        assert "{" not in entries[name].measured          # and every quote is filled
    level = float(load_reference("fig_4_20")["level"][0])
    for name in ("Fig. 4.20", "Fig. 4.21", "Fig. 4.22"):  # the thesis's own design's level
        assert f"{level:.6f}" in entries[name].measured + entries[name].design_note


def test_4_4_Kc_is_the_small_eps_limit_within_table_4_4s_rounding():
    """Issue 26: the printed 4.4 K_c, called inconsistent with Table 4.4, is the thesis's own
    step 1 in its small-ε limit, within the spread Table 4.4's rounding causes."""
    from cltr.thesis.discrete_hydraulic import table_4_4

    a = table_4_4().arrays
    low, high = a["small_eps_Kc_excess_spread"]
    assert np.all((low <= a["small_eps_Kc_excess"]) & (a["small_eps_Kc_excess"] <= high))
    assert a["small_eps_Kc_closed_loop_max_real"][0] < 0         # ours stabilizes
    assert a["rounded_Kc_closed_loop_max_real"][0] > 0           # rounded to print, it does not
    assert a["printed_Kc_closed_loop_max_real"][0] > 0
    assert a["step4_eps"][0] == 1e-2 and a["step4_gain_ratio"][0] > 2.5
    entry = next(e for e in load_scorecard() if e.id == "4.4 K_c")
    assert entry.status == "reproduced" and "small-ε limit" in entry.recipe


def test_table_4_5_dk_is_compared_with_the_recovered_4_4_design():
    """Issue 26: D_K was compared with a substitute design's; the recovered 4.4 design's is the
    comparison, and the printed 18.747 lies outside what Table 4.4's rounding moves it by."""
    from cltr.thesis.reference import load_reference

    a = load_reference("table_4_5")
    low, high = a["recovered_D_spread"]
    assert low <= a["recovered_D"][0] <= high
    assert not low <= a["printed_D"][0] <= high
    entry = next(e for e in load_scorecard() if e.id == "Table 4.5")
    assert f"{a['recovered_D'][0]:.3f}" in entry.measured


def test_appendix_b_compensator_is_the_printed_h_infinity_cltr_design():
    """Issue 26: with its OCR slips corrected, Appendix B's B_K is section 4.5.4's K_f and its
    C_K is −K_c, so C_KB_K (realization-invariant) agrees with −K_cK_f."""
    source = "section_4_5_large_space_structure"
    Kc, Kf, Bk = (printed(source, key).values for key in ("cltr_Kc", "cltr_Kf",
                                                           "appendix_b_compensator_Bk"))
    lines = printed(source, "appendix_b_compensator_Ck").values
    Ck = np.hstack([lines[:2], lines[2:]])
    assert np.abs(Bk - Kf).max() <= 5e-4 + 1e-12
    assert np.all(np.abs(Ck / -Kc - 1.0) < 0.025)
    ours, thesis = (np.sort(np.linalg.eigvals(M).real) for M in (Ck @ Bk, -Kc @ Kf))
    assert np.allclose(ours, thesis, rtol=3e-3)


@pytest.mark.parametrize("entry_id, words", [
    ("4.2 discrete K(z)", "tried in issue 26"),
    ("4.2 discrete G_o(z) numerator", "tried in issue 26"),
    ("Appendix B, H∞ compensator", "first Markov parameter"), ("4.5.4 K_c", "K_cB₁"),
    ("4.5.2 K_f", "OCR patterns tried"), ("Table 4.5", "one-digit misreadings")])
def test_the_entries_not_yet_tried_hard_say_what_was_tried(entry_id, words):
    entry = next(e for e in load_scorecard() if e.id == entry_id)
    assert words in f"{entry.measured} {entry.reason}", entry_id


def test_the_compact_table_cuts_no_clause():
    """Issue 28: scorecard cells ended in "…"; each row now holds its first clause whole."""
    entries = load_scorecard()
    table = markdown_table(entries)
    assert "…" not in table
    for entry in entries:
        assert (entry.measured or entry.reason).split("; ")[0] in table
