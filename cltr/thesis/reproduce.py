"""``python -m cltr reproduce``: every thesis figure and table as files, checked as it goes.

For each scorecard item that is a figure or a table (or those named with
``--only``), the figure data is recomputed, its curves are written as CSV and
drawn as PNG and PDF (tables: CSV and a rendering of the arrays), and the
item's reference check runs. The command prints one line per item, ends with
the scorecard counts, and exits with status 1 if any item the scorecard does
not mark *deviates* (a reproduced number, or a figure whose stated properties
hold) no longer passes its check.
"""

from __future__ import annotations

import argparse
import csv
import time
from collections.abc import Sequence
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

from cltr.thesis.figure_data import FigureData
from cltr.thesis.reference import FIGURES, check_reference
from cltr.thesis.scorecard import ScorecardEntry, counts, load_scorecard

__all__ = ["AXES", "UNITS", "main", "select", "short_id", "write_item"]

#: The abscissas a figure's curves can be drawn against, and how.
AXES = {"omega": ("Frequency (rad/s)", True), "theta": ("θ = ωT (rad)", True),
        "time": ("Time (s)", False)}
#: The unit of each abscissa, for the CSV header.
UNITS = {"omega": "rad/s", "theta": "rad", "time": "s"}


def short_id(entry: ScorecardEntry) -> str:
    """The name ``--only`` takes for an item: "4.20" for Fig. 4.20, "T4.3" for Table 4.3."""
    return entry.id.replace("Fig. ", "").replace("Table ", "T")


def select(entries: Sequence[ScorecardEntry], only: Sequence[str]) -> list[ScorecardEntry]:
    """The figure and table items to reproduce: all, or those named as "4.20" or "T4.3".

    Raises
    ------
    SystemExit
        If a name matches no item.
    """
    items = [e for e in entries if e.kind in ("figure", "table") and e.check]
    if not only:
        return items
    wanted = {("Table " + name[1:]) if name.upper().startswith("T") else ("Fig. " + name)
              for name in only}
    unknown = wanted - {e.id for e in items}
    if unknown:
        raise SystemExit(
            f"no figure or table {', '.join(sorted(unknown))} in the scorecard; the items are "
            f"{' '.join(short_id(e) for e in items)} (python -m cltr reproduce --list)")
    return [e for e in items if e.id in wanted]


def _curves(data: FigureData) -> tuple[str | None, dict[str, np.ndarray]]:
    """The abscissa key and the arrays of the same length (columns of 2-D arrays split)."""
    axis = next((key for key in AXES if key in data.arrays), None)
    if axis is None:
        return None, {}
    x = data.arrays[axis]
    curves: dict[str, np.ndarray] = {}
    for key, value in data.arrays.items():
        if key == axis or value.shape[:1] != x.shape:
            continue
        columns = value.reshape(len(x), -1)
        for k in range(columns.shape[1]):
            curves[key if columns.shape[1] == 1 else f"{key}[{k}]"] = columns[:, k]
    return axis, curves


def write_item(entry: ScorecardEntry, data: FigureData, folder: Path) -> list[Path]:
    """Write one item's CSV, PNG and PDF; returns the paths written."""
    stem = folder / data.name
    axis, curves = _curves(data)
    paths = [stem.with_suffix(".csv")]
    with paths[0].open("w", newline="") as handle:
        writer = csv.writer(handle)
        if axis is not None:
            # Frequency responses: each curve linear and in dB (the plots' scale); time
            # responses: the values as they are.
            logarithmic = AXES[axis][1]
            header = [f"{axis} ({UNITS[axis]})"]
            columns = [data.arrays[axis]]
            for key, y in curves.items():
                if logarithmic:
                    header += [f"{key} (linear)", f"{key} (dB)"]
                    columns += [y, 20 * np.log10(np.maximum(np.abs(y), 1e-300))]
                else:
                    header.append(key)
                    columns.append(y)
            writer.writerow(header)
            writer.writerows(np.column_stack(columns).tolist())
        else:
            writer.writerow(["array", "index", "value"])
            for key, value in data.arrays.items():
                writer.writerows([key, i, v] for i, v in enumerate(np.ravel(value)))
    fig, ax = plt.subplots(figsize=(7.0, 4.2), layout="constrained")
    ax.set_title(f"{entry.id} {entry.title}")
    if axis is not None:
        label, logarithmic = AXES[axis]
        for key, y in curves.items():
            if logarithmic:
                ax.semilogx(data.arrays[axis], 20 * np.log10(np.maximum(np.abs(y), 1e-300)),
                            label=key)
            else:
                ax.plot(data.arrays[axis], y, label=key)
        ax.set_xlabel(label)
        ax.set_ylabel("Magnitude (dB)" if logarithmic else "Value")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7)
    else:
        ax.axis("off")
        lines = [f"{key} = {np.array2string(np.asarray(value), precision=5, max_line_width=90)}"
                 for key, value in data.arrays.items()]
        ax.text(0.0, 1.0, "\n".join(lines)[:3000], va="top", family="monospace", fontsize=6)
    for suffix in (".png", ".pdf"):
        fig.savefig(stem.with_suffix(suffix), dpi=120)
        paths.append(stem.with_suffix(suffix))
    plt.close(fig)
    return paths


def main(argv: Sequence[str] | None = None) -> int:
    """Command line of ``python -m cltr reproduce``."""
    parser = argparse.ArgumentParser(
        prog="python -m cltr reproduce", description=__doc__.split("\n\n")[0],
        epilog="Examples: python -m cltr reproduce; python -m cltr reproduce --only 4.20 4.21 "
        "T4.3 --out figures/")
    parser.add_argument("--only", nargs="+", default=[], metavar="ITEM",
                        help="figures as 4.20, tables as T4.3 (default: every one)")
    parser.add_argument("--out", type=Path, default=Path("_build/figures"),
                        help="folder for the PNG, PDF and CSV files (default: %(default)s)")
    parser.add_argument("--list", action="store_true",
                        help="list the items (the names --only takes), their status and title")
    args = parser.parse_args(argv)
    entries = load_scorecard()
    if args.list:
        for entry in select(entries, []):
            print(f"{short_id(entry):<8} {entry.status:<16} {entry.design or '':<10} "
                  f"{entry.title}")
        return 0
    plt.switch_backend("Agg")              # files only, no window
    items = select(entries, args.only)
    args.out.mkdir(parents=True, exist_ok=True)
    failures = []
    computed: dict[str, FigureData] = {}   # items sharing a check (Appendix B) share one run
    for number, entry in enumerate(items, start=1):
        start = time.perf_counter()
        if entry.check not in computed:
            computed[entry.check] = FIGURES[entry.check]()
            write_item(entry, computed[entry.check], args.out)
        data = computed[entry.check]
        check = check_reference(data)
        agreement = entry.printed_agreement(data)
        ok = check.passed and (agreement is None or agreement.reproduced)
        if entry.status != "deviates" and not ok:
            failures.append(entry.id)
        print(f"[{number:2d}/{len(items)}] {entry.id:<12} {entry.status:<16} "
              f"reference {'ok' if ok else 'CHANGED'}  ({time.perf_counter() - start:.1f} s) "
              f"→ {args.out / data.name}.{{png,pdf,csv}}", flush=True)
    tally = ", ".join(f"{status}: {count}" for status, count in counts(entries).items())
    print(f"scorecard: {tally}")
    if failures:
        print("no longer reproduced: " + ", ".join(failures))
        return 1
    return 0
