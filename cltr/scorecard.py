"""The reproduction scorecard: one entry per thesis figure, table and printed number.

``data/scorecard.yaml`` holds the entries; each has a ``status`` from DESIGN.md
(*reproduced*, *reproduced in shape*, *deviates*, *not yet*), the measured
difference and a one-line reason. An entry marked reproduced names, in
``check``, the ``cltr.reference.FIGURES`` entry whose reference check must
keep passing; :func:`verify` runs those checks, so a number that stops
reproducing fails the tests.
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass

import yaml

from cltr.errors import CLTRError
from cltr.reference import FIGURES, check_reference, data_dir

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
    note: str | None = None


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
    ['figure', 'table']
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
        if entry.status == "deviates" and not entry.measured:
            raise CLTRError(f"{entry.id}: marked deviates without the measured difference")
    return entries


def counts(entries: list[ScorecardEntry]) -> dict[str, int]:
    """Number of entries per status, in the order of ``STATUSES``."""
    tally = Counter(entry.status for entry in entries)
    return {status: tally.get(status, 0) for status in STATUSES}


def verify(entries: list[ScorecardEntry]) -> dict[str, bool]:
    """Run the reference check of every reproduced entry; True where it still passes."""
    results = {}
    for entry in entries:
        if entry.status.startswith("reproduced"):
            results[entry.id] = check_reference(FIGURES[entry.check]()).passed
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
