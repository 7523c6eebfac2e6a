"""The reproduction scorecard: one entry per thesis figure, table and printed number.

``data/scorecard.yaml`` holds the entries. Each has a ``status`` from
:data:`STATUSES`, which says exactly what was checked, the measured difference
and a one-line reason. A *reproduced* entry names its ``recipe`` and, in
``check``, the ``cltr.thesis.reference.FIGURES`` entry whose reference check
must keep passing; an entry for a printed number also names, in ``printed``,
the transcription (``file:key`` of ``data/thesis/``) and, in ``computed``, the
array of that figure that must round to it. :func:`verify` runs both checks,
so a number that stops reproducing fails the tests. :func:`circular_corrections`
finds transcription corrections whose only evidence is the number a
reproduced entry is then compared with.

A number a text states about our own computation is not typed in: it is quoted
from the reference data as ``{fig_4_21.weighted_peak:.4f}`` (figure, array, an
optional ``[index]`` and a format), filled in when the scorecard is loaded
(:func:`quoted`), so that a text cannot go on quoting an older design. The
figure entries whose designs come from a search (:data:`QUOTING`) must quote
every such number.
"""

from __future__ import annotations

import argparse
import html
import re
from collections import Counter
from dataclasses import dataclass, replace

import numpy as np
import yaml

from cltr.errors import CLTRError
from cltr.thesis.data_paths import data_dir
from cltr.thesis.figure_data import FigureData
from cltr.thesis.printed import PrintedAgreement, compare_printed, printed, printed_file
from cltr.thesis.reference import FIGURES, check_reference, load_reference

__all__ = ["CAUSES", "EVIDENCE_KINDS", "QUOTE", "QUOTING", "STATUSES", "ScorecardEntry",
           "circular_corrections", "counts", "details_html", "fits", "load_scorecard",
           "markdown_table", "overview_html", "quoted", "verify"]

#: The status words and what each says was checked.
STATUSES: dict[str, str] = {
    "reproduced": "a printed result recomputed from the thesis's inputs, at the printed "
                  "precision (or within the measured spread that the rounding of its printed "
                  "inputs causes); the recipe names every parameter the thesis does not print",
    "input": "what a design starts from — a printed plant, weight or matrix, used as given; "
             "using it reproduces nothing",
    "by construction": "a count or identity that follows from the method (a compensator's "
                       "order, K_f = B₁) and cannot fail",
    "properties hold": "a figure: the properties its text states, measured on our design; the "
                       "curves themselves cannot be compared (the OCR copy has no images), and "
                       "the design is the thesis's (its gains match the printed ones) or a "
                       "substitute, as the row says",
    "deviates": "the measured difference from what the thesis prints or states, with its cause",
}
#: The causes a *deviates* entry may give.
CAUSES = ("damaged beyond recovery", "inconsistent with another printed number", "different run",
          "definition differs", "thesis's claim fails", "not established")
#: The kinds of evidence a transcription correction may rest on; "fitted to" is recorded but
#: counts for nothing (see :func:`circular_corrections`).
EVIDENCE_KINDS = ("external source", "another printed number", "structural identity",
                  "dimensions", "fitted to")
DESIGNS = ("thesis", "substitute")
#: The pattern of a number quoted from the reference data, ``{figure.array}`` or
#: ``{figure.array[k]}``, with an optional format such as ``:.4f`` (digits and e, f or g).
QUOTE = re.compile(r"\{(?P<figure>[a-z0-9_]+)\.(?P<array>[A-Za-z0-9_]+)"
                   r"(?:\[(?P<index>\d+)\])?(?::(?P<spec>\.\d+[efg]))?\}")
#: A bare decimal number in a text; one of three or more significant digits is a
#: measurement (parameters such as T = 0.01 s or γ = 1.5 have fewer).
BARE_NUMBER = re.compile(r"(?<![\w.])\d+\.\d+(?![\w.])")
#: Figure entries whose texts must quote every number they state with three or more
#: significant digits (their designs sit at searched levels, which move when the search does).
QUOTING = ("Fig. 4.18", "Fig. 4.19", "Fig. 4.20", "Fig. 4.21", "Fig. 4.22", "Fig. 4.23",
           "Fig. 4.24", "Fig. 4.25", "Fig. 4.32", "Fig. 4.35")
#: The text fields of an entry in which quotes are filled in.
_TEXTS = ("measured", "reason", "note", "design_note", "recipe", "fit")


def quoted(text: str | None, where: str = "scorecard") -> str | None:
    """``text`` with every quote {figure.array[k]:spec} replaced by that stored value.

    ``k`` indexes the array raveled (row by row), so it reaches every entry of a matrix.

    Raises
    ------
    CLTRError
        If a quote names a figure or an array that has no reference data.

    Examples
    --------
    >>> quoted("level {fig_4_20.level:.4f}")
    'level 0.9999'
    """
    if text is None:
        return None

    def value(match: re.Match[str]) -> str:
        figure, array = match["figure"], match["array"]
        try:
            values = np.ravel(load_reference(figure)[array])
            number = float(values[int(match["index"] or 0)])
        except (KeyError, IndexError, FileNotFoundError, OSError) as exc:
            raise CLTRError(f"{where}: the quote {match[0]} names no stored value ({exc})") from exc
        return format(number, match["spec"] or ".6g")

    return QUOTE.sub(value, text)


@dataclass(frozen=True)
class ScorecardEntry:
    """One thesis item and how far this project reproduces it."""

    id: str
    kind: str
    title: str
    example: str
    status: str
    reason: str
    page: int | None = None
    issue: int | None = None
    measured: str | None = None
    check: str | None = None
    printed: str | None = None
    computed: str | None = None
    note: str | None = None
    design: str | None = None
    design_note: str | None = None
    recipe: str | None = None
    cause: str | None = None
    compares: list[str] | None = None
    #: For a reproduced entry that reads parameters off the printed numbers it then
    #: reproduces, what was read from what (with ``fit_parameters``, how many, and
    #: ``remaining``, how many printed entries remain as the test).
    fit: str | None = None
    fit_parameters: int | None = None
    remaining: int | None = None

    @property
    def status_text(self) -> str:
        """The status as shown, which for a fitted reproduction says so and names its test."""
        if self.fit is None:
            return self.status
        words = {1: "one", 2: "two", 3: "three"}.get(self.fit_parameters, str(self.fit_parameters))
        return (f"{self.status} (a {words}-parameter fit; {self.remaining} printed entries remain "
                "as the test)")

    def printed_agreement(self, data: FigureData | None = None) -> PrintedAgreement | None:
        """How the computed array compares with the printed value (None if no printed value).

        ``data`` is the already computed check figure, if the caller has it.
        """
        if self.printed is None or self.check is None or self.computed is None:
            return None
        name, key = self.printed.split(":")
        data = FIGURES[self.check]() if data is None else data
        return compare_printed(data.arrays[self.computed], printed(name, key))


def _validate(entry: ScorecardEntry) -> None:
    """Refuse an entry whose fields do not support its status."""
    if entry.status not in STATUSES:
        raise CLTRError(f"{entry.id}: unknown status {entry.status!r} (one of {tuple(STATUSES)})")
    if entry.kind == "figure" and entry.status in ("reproduced", "input", "by construction"):
        raise CLTRError(f"{entry.id}: a figure is {'properties hold'!r} or deviates")
    if entry.status == "reproduced" and entry.check is None:
        raise CLTRError(f"{entry.id}: marked reproduced without a check that proves it")
    if entry.status == "reproduced" and not entry.recipe:
        raise CLTRError(f"{entry.id}: marked reproduced without its recipe")
    if entry.check is not None and entry.check not in FIGURES:
        raise CLTRError(f"{entry.id}: check {entry.check!r} is not a known figure")
    if (entry.printed is None) != (entry.computed is None):
        raise CLTRError(f"{entry.id}: printed and computed must be given together")
    if entry.status == "deviates" and not entry.measured:
        raise CLTRError(f"{entry.id}: marked deviates without the measured difference")
    if entry.status == "deviates" and entry.cause not in CAUSES:
        raise CLTRError(f"{entry.id}: marked deviates without a cause from {CAUSES}")
    if entry.kind == "figure" and (entry.design not in DESIGNS or not entry.design_note):
        raise CLTRError(f"{entry.id}: a figure says whether it draws the thesis's design or a "
                        "substitute (design, design_note)")
    if entry.fit is not None and not (entry.status == "reproduced" and entry.fit_parameters
                                      and entry.remaining and entry.remaining > 0):
        raise CLTRError(f"{entry.id}: a fit is a reproduced entry that gives its fit_parameters "
                        "and the printed entries that remain as the test")
    if entry.id in QUOTING:
        for name in ("measured", "design_note"):
            bare = [number for number in BARE_NUMBER.findall(QUOTE.sub("", getattr(entry, name)
                                                                         or ""))
                    if len(number.replace(".", "").lstrip("0")) >= 3]
            if bare:
                raise CLTRError(f"{entry.id}: {name} types in {bare}; quote them from the "
                                "reference data ({figure.array:.4f})")


def load_scorecard() -> list[ScorecardEntry]:
    """Read and validate ``data/scorecard.yaml``.

    Raises
    ------
    CLTRError
        On an unknown status, a duplicate id, a reproduced entry without a
        ``check`` or a ``recipe``, a deviation without its measurement or cause,
        a figure without its design, or a ``check`` that names no figure.

    Examples
    --------
    >>> entries = load_scorecard()
    >>> sorted({e.kind for e in entries})
    ['figure', 'number', 'table']
    """
    raw = yaml.safe_load((data_dir() / "scorecard.yaml").read_text())
    entries = [ScorecardEntry(**item) for item in raw]
    seen: set[str] = set()
    for entry in entries:
        if entry.id in seen:
            raise CLTRError(f"{entry.id}: listed twice in the scorecard")
        seen.add(entry.id)
        _validate(entry)
    return [replace(entry, **{name: quoted(getattr(entry, name), entry.id) for name in _TEXTS})
            for entry in entries]


def _counted(item: dict, name: str) -> set[tuple[str, str]] | None:
    """The printed values an evidence item rests on, or None when it counts for nothing.

    The values are ``(file, key)`` pairs (``name`` is the item's transcription).
    An item counts for nothing if it is a fit, names no ``uses`` (an empty list
    says it rests on no printed number) or is marked ``decides: false`` (it
    shows that an entry is damaged, not how to read it).
    """
    if item.get("kind") == "fitted to" or item.get("decides", True) is not True:
        return None
    uses = item.get("uses")
    if not isinstance(uses, list):
        return None
    return {tuple(use.split(":")) if ":" in use else (name, use) for use in uses}


def circular_corrections(entries: list[ScorecardEntry]) -> list[str]:
    """Corrections of the transcriptions that rest on no evidence or on what they reproduce.

    A correction is circular when its only evidence is the number it helps reproduce.

    Every recorded correction must list its ``evidence``, each item of a kind in
    :data:`EVIDENCE_KINDS` with the printed values it ``uses`` (``key`` in the same
    transcription, ``file:key`` in another). An item counts only if it names its
    ``uses``, is not a fit and decides the reading. A correction needs one counted
    item; and for every printed value a reproduced entry compares (its ``printed``
    and ``compares`` keys) in the same transcription or named by an item, it must
    keep one once the items that use that very value are set aside: otherwise the
    correction was chosen by the number it is then said to reproduce. Returns
    ``file:key: why`` strings (empty when nothing is circular).
    """
    compared: set[tuple[str, str]] = set()
    for entry in entries:
        if entry.status == "reproduced":
            keys = ([entry.printed] if entry.printed else []) + list(entry.compares or [])
            compared |= {tuple(key.split(":")) for key in keys}
    problems = []
    for path in sorted((data_dir() / "thesis").glob("*.yaml")):
        name = path.stem
        for key, value in printed_file(name)["values"].items():
            if "correction" not in value:
                continue
            evidence = value.get("evidence") or []
            kinds = [item.get("kind") for item in evidence]
            if not evidence or any(kind not in EVIDENCE_KINDS for kind in kinds):
                problems.append(f"{name}:{key}: evidence missing or of an unknown kind {kinds}")
                continue
            counted = [uses for uses in (_counted(item, name) for item in evidence)
                       if uses is not None]
            if not counted:
                problems.append(f"{name}:{key}: no evidence item counts (a fit, an item "
                                "without uses, or one that does not decide the reading)")
                continue
            named = set().union(*counted)
            for file, reproduced in sorted(compared):
                relevant = file == name or (file, reproduced) in named
                if relevant and all((file, reproduced) in uses for uses in counted):
                    problems.append(f"{name}:{key}: its only evidence is {reproduced}, which "
                                    "the scorecard marks reproduced")
    return problems


def fits(entries: list[ScorecardEntry]) -> list[ScorecardEntry]:
    """The reproduced entries that are fits to the printed numbers they reproduce."""
    return [entry for entry in entries if entry.fit is not None]


def counts(entries: list[ScorecardEntry]) -> dict[str, int]:
    """Number of entries per status, in the order of ``STATUSES``."""
    tally = Counter(entry.status for entry in entries)
    return {status: tally.get(status, 0) for status in STATUSES}


def verify(entries: list[ScorecardEntry]) -> dict[str, bool]:
    """Run the checks of every reproduced entry; True where it still passes.

    The reference check of the named figure must pass and, for a printed
    number, the computed array must round to the printed value. Entries that
    share a check share one computation of it.
    """
    results = {}
    computed: dict[str, FigureData] = {}
    for entry in entries:
        if entry.status == "reproduced":
            if entry.check not in computed:
                computed[entry.check] = FIGURES[entry.check]()
            data = computed[entry.check]
            agreement = entry.printed_agreement(data)
            results[entry.id] = (check_reference(data).passed
                                 and (agreement is None or agreement.reproduced))
    return results


def _short(entry: ScorecardEntry) -> str:
    """The entry's measurement, its first clause whole, for a compact row.

    (It was cut at 110 characters with "…", which hid the part a reader needed; the
    book's tables wrap their cells.)
    """
    text = entry.measured or entry.reason
    return text.split("; ")[0]


def markdown_table(entries: list[ScorecardEntry]) -> str:
    """The scorecard as a compact Markdown table, one row per entry (no long evidence)."""
    lines = ["| item | status | design | measured |", "|---|---|---|---|"]
    for e in entries:
        design = e.design or ""
        lines.append(f"| {e.id} | {e.status_text} | {design} | {_short(e)} |")
    return "\n".join(lines)


def _example(entry: ScorecardEntry) -> str:
    """The worked example an entry belongs to: its plant, and "discrete" for the sampled ones."""
    plant = entry.example.split(",")[0]
    return f"{plant}, discrete" if "discrete" in entry.example else plant


def _examples(entries: list[ScorecardEntry]) -> list[str]:
    """The five worked examples in order of first appearance."""
    seen: list[str] = []
    for entry in entries:
        if _example(entry) not in seen:
            seen.append(_example(entry))
    return seen


STATUS_COLOURS = {"reproduced": "#1a7f37", "input": "#6e7781", "by construction": "#8c959f",
                  "properties hold": "#0969da", "deviates": "#cf222e"}


def overview_html(entries: list[ScorecardEntry]) -> str:
    """A coloured status matrix: one line per worked example, one square per item, with counts.

    Each square is titled with its item id and status (hover to read); the
    legend repeats the counts per status.
    """
    def square(entry: ScorecardEntry) -> str:
        colour = STATUS_COLOURS[entry.status]
        label = html.escape(f"{entry.id}: {entry.status}")
        return (f'<span title="{label}" style="display:inline-block;width:1.1em;height:1.1em;'
                f'margin:1px;background:{colour};border-radius:2px"></span>')
    rows = []
    for example in _examples(entries):
        items = [e for e in entries if _example(e) == example]
        rows.append(f"<tr><td>{html.escape(example)}</td><td>"
                    + "".join(square(e) for e in items) + "</td></tr>")
    legend = " ".join(
        f'<span style="white-space:nowrap"><span style="display:inline-block;width:0.9em;'
        f'height:0.9em;background:{STATUS_COLOURS[status]};border-radius:2px"></span> '
        f"{html.escape(status)}: {number}</span>"
        for status, number in counts(entries).items())
    return ('<table class="scorecard-overview"><thead><tr><th>example</th><th>items</th></tr>'
            "</thead><tbody>" + "".join(rows) + f"</tbody></table><p>{legend}</p>")


def _cell(label: str, value: str) -> str:
    """A details value, escaped unless it is the markup this module wrote itself."""
    return value if label == "checked by" else html.escape(value)


def details_html(entries: list[ScorecardEntry]) -> str:
    """Every entry's full evidence as a collapsed ``<details>`` block, grouped by example.

    The summary line is the item, its status (and cause or design); the body
    lists what was measured, the recipe, the design note, the reason and the
    reference check that keeps the entry honest.
    """
    parts = []
    for example in _examples(entries):
        parts.append(f"<h3>{html.escape(example)}</h3>")
        for e in (x for x in entries if _example(x) == example):
            tag = e.cause or e.design or ""
            summary = (f"<b>{html.escape(e.id)}</b> {html.escape(e.title)} — "
                       f"{html.escape(e.status_text)}")
            if tag:
                summary += f" ({html.escape(tag)})"
            rows = [("measured", e.measured), ("recipe", e.recipe), ("fitted", e.fit),
                    ("design", e.design_note),
                    ("why", e.reason), ("note", e.note),
                    ("checked by", f"reference figure <code>{e.check}</code>" if e.check else None)]
            body = "".join(f"<dt>{label}</dt><dd>{_cell(label, value)}</dd>"
                           for label, value in rows if value)
            parts.append(f"<details><summary>{summary}</summary><dl>{body}</dl></details>")
    return "\n".join(parts)


def main(argv: list[str] | None = None) -> int:
    """Command line: ``verify`` runs every reproduced entry's checks; status 1 if one fails.

    Run it under another OpenBLAS kernel (``OPENBLAS_CORETYPE=Sandybridge``) to see
    that a reproduced entry holds on another CPU too.
    """
    parser = argparse.ArgumentParser(prog="python -m cltr.thesis.scorecard",
                                     description=main.__doc__)
    parser.add_argument("action", choices=["verify"])
    parser.parse_args(argv)
    results = verify(load_scorecard())
    for entry, passed in results.items():
        print(f"{'holds ' if passed else 'FAILS '} {entry}")
    print(f"{sum(results.values())} of {len(results)} reproduced entries hold")
    return 0 if all(results.values()) else 1


if __name__ == "__main__":
    raise SystemExit(main())
