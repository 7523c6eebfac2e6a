"""The reproduction scorecard: one entry per thesis figure, table and printed number.

``data/scorecard.yaml`` holds the entries; each has a ``status`` from DESIGN.md
(*reproduced*, *reproduced in shape*, *deviates*, *not yet*), the measured
difference and a one-line reason. An entry marked reproduced names, in
``check``, the ``cltr.thesis.reference.FIGURES`` entry whose reference check must
keep passing. An entry for a printed number also names, in ``printed``, the
transcription (``file:key`` of ``data/thesis/``) and, in ``computed``, the array
of that figure that must round to it; :func:`verify` runs both checks, so a
number that stops reproducing fails the tests.
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass

import yaml

from cltr.errors import CLTRError
from cltr.thesis.data_paths import data_dir
from cltr.thesis.figure_data import FigureData
from cltr.thesis.printed import PrintedAgreement, compare_printed, printed
from cltr.thesis.reference import FIGURES, check_reference

__all__ = ["STATUSES", "ScorecardEntry", "counts", "load_scorecard", "markdown_table", "verify"]

STATUSES = ("reproduced", "reproduced in shape", "deviates", "not yet")


@dataclass(frozen=True)
class ScorecardEntry:
    """One thesis item and how far this project reproduces it."""

    id: str
    kind: str
    title: str
    page: int | None
    example: str
    issue: int | None
    status: str
    measured: str | None
    reason: str
    check: str | None = None
    printed: str | None = None
    computed: str | None = None
    note: str | None = None

    def printed_agreement(self, data: FigureData | None = None) -> PrintedAgreement | None:
        """How the computed array compares with the printed value (None if no printed value).

        ``data`` is the already computed check figure, if the caller has it.
        """
        if self.printed is None or self.check is None or self.computed is None:
            return None
        name, key = self.printed.split(":")
        data = FIGURES[self.check]() if data is None else data
        return compare_printed(data.arrays[self.computed], printed(name, key))


def load_scorecard() -> list[ScorecardEntry]:
    """Read and validate ``data/scorecard.yaml``.

    Raises
    ------
    CLTRError
        On an unknown status, a duplicate id, a reproduced entry without a
        ``check``, or a ``check`` that names no figure.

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
        if entry.status not in STATUSES:
            raise CLTRError(f"{entry.id}: unknown status {entry.status!r} (one of {STATUSES})")
        if entry.id in seen:
            raise CLTRError(f"{entry.id}: listed twice in the scorecard")
        seen.add(entry.id)
        if entry.status.startswith("reproduced") and entry.check is None:
            raise CLTRError(f"{entry.id}: marked {entry.status} without a check that proves it")
        if entry.check is not None and entry.check not in FIGURES:
            raise CLTRError(f"{entry.id}: check {entry.check!r} is not a known figure")
        if (entry.printed is None) != (entry.computed is None):
            raise CLTRError(f"{entry.id}: printed and computed must be given together")
        if entry.status == "deviates" and not entry.measured:
            raise CLTRError(f"{entry.id}: marked deviates without the measured difference")
    return entries


def counts(entries: list[ScorecardEntry]) -> dict[str, int]:
    """Number of entries per status, in the order of ``STATUSES``."""
    tally = Counter(entry.status for entry in entries)
    return {status: tally.get(status, 0) for status in STATUSES}


def verify(entries: list[ScorecardEntry]) -> dict[str, bool]:
    """Run the checks of every reproduced entry; True where it still passes.

    The reference check of the named figure must pass and, for a printed
    number, the computed array must round to the printed value.
    """
    results = {}
    for entry in entries:
        if entry.status.startswith("reproduced"):
            data = FIGURES[entry.check]()
            agreement = entry.printed_agreement(data)
            results[entry.id] = (check_reference(data).passed
                                 and (agreement is None or agreement.reproduced))
    return results


def markdown_table(entries: list[ScorecardEntry]) -> str:
    """The scorecard as a Markdown table, one row per entry."""
    lines = ["| item | title | page | example | status | measured | reason |",
             "|---|---|---|---|---|---|---|"]
    for e in entries:
        page = "" if e.page is None else str(e.page)
        lines.append(f"| {e.id} | {e.title} | {page} | {e.example} | {e.status} | "
                     f"{e.measured or ''} | {e.reason} |")
    return "\n".join(lines)
