"""The project's reference data: reading, regenerating and checking it.

``data/reference/<name>.json`` holds the arrays of the figure ``name`` of
:data:`FIGURES` (chapter 2 and appendix A in :mod:`cltr.thesis.chapter2`,
chapter 3 in :mod:`cltr.thesis.chapter3`, chapter 4 in
:mod:`cltr.thesis.double_mass_spring`, :mod:`cltr.thesis.hydraulic_actuator`,
:mod:`cltr.thesis.discrete_mass_spring`, :mod:`cltr.thesis.discrete_hydraulic`,
:mod:`cltr.thesis.large_space_structure`; chapter 5 in :mod:`cltr.thesis.chapter5`)
as this project last regenerated them. They are written only by

    python -m cltr.thesis.reference regenerate [NAME ...]

and a change to them is a reviewed change. Notebooks call
:func:`assert_matches_reference`, so a drift of any figure fails nbval.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from cltr.thesis import (
    chapter2,
    chapter3,
    chapter5,
    discrete_hydraulic,
    discrete_mass_spring,
    double_mass_spring,
    hydraulic_actuator,
    large_space_structure,
)
from cltr.thesis.data_paths import data_dir
from cltr.thesis.figure_data import FigureData

__all__ = [
    "DEFAULT_RTOL",
    "EXCESS_ATOL",
    "FIGURES",
    "FLOOR",
    "KERNELS",
    "ReferenceCheck",
    "assert_matches_reference",
    "check_reference",
    "data_dir",
    "deviation",
    "deviations",
    "load_reference",
    "regenerate",
    "spread",
    "tolerance_of",
]

#: Every figure of the book by reference name.
FIGURES = {**chapter2.FIGURES, **chapter3.FIGURES, **double_mass_spring.FIGURES,
           **hydraulic_actuator.FIGURES, **discrete_mass_spring.FIGURES,
           **discrete_hydraulic.FIGURES, **large_space_structure.FIGURES,
           **chapter5.FIGURES}

#: Relative tolerance of a reference comparison. It lies far below the printed precision
#: (3–5 digits) of any thesis number, and above the spread every array without a
#: tolerance of its own shows across the OpenBLAS kernels CI runs (native,
#: Sandybridge, Prescott; measured by ``python -m cltr.thesis.reference spread``).
DEFAULT_RTOL = 1e-7
#: Entries of an array below this fraction of its largest are zeros. Two such agree, and
#: an entry compared with one is compared relative to the floor.
#: A response evaluated on a realization whose (jωI − A) has condition κ carries an
#: absolute error of about κ·u times the response's size, and κ reaches 10⁵–10⁶ on
#: the high-gain loops of the thesis: below 10⁻¹⁰ of an array's peak (−200 dB) an entry
#: has no stable digits. The case that fixed it: ∣T(e^{jπ})∣ of Fig. 4.25 is an exact
#: zero computed as 6.9e-16, moving by 2e-16 between kernels.
FLOOR = 1e-10
#: Absolute tolerance of an ``*excess*`` array. An excess is a computed number's distance
#: from a printed one in half units of the printed digit, an absolute quantity (1 decides
#: "reproduced"), and a relative comparison of a distance near 0 measures nothing. For
#: the gains compared (4–5 printed digits, abs(value) up to 10⁵ half units) 0.01 half
#: unit is the default relative tolerance 1e-7 of the number itself. Measured across the
#: three kernels: up to 4.7e-3 half units on the gains of 10⁸ of section 4.3.
EXCESS_ATOL = 1e-2


def _reference_path(name: str) -> Path:
    return data_dir() / "reference" / f"{name}.json"


def load_reference(name: str) -> dict[str, np.ndarray]:
    """The stored arrays of figure ``name``."""
    path = _reference_path(name)
    stored = json.loads(path.read_text())
    return {key: np.asarray(value, dtype=float) for key, value in stored["arrays"].items()}


def tolerance_of(key: str, tolerances: dict[str, float], rtol: float = DEFAULT_RTOL) -> float:
    """Array ``key``'s tolerance: its own, :data:`EXCESS_ATOL` for an excess, else ``rtol``."""
    return tolerances.get(key, EXCESS_ATOL if _is_excess(key) else rtol)


@dataclass(frozen=True)
class ReferenceCheck:
    """The largest deviation of each array from its reference, relative to the array's size."""

    name: str
    deviations: dict[str, float]
    missing: tuple[str, ...]
    rtol: float
    tolerances: dict[str, float]

    def tolerance(self, key: str) -> float:
        """The tolerance of one array: its own, :data:`EXCESS_ATOL` for an excess, or ``rtol``."""
        return tolerance_of(key, self.tolerances, self.rtol)

    @property
    def passed(self) -> bool:
        """True when no array is missing and every deviation is within its tolerance."""
        return not self.missing and all(d <= self.tolerance(k) for k, d in self.deviations.items())

    def report(self) -> str:
        """One line per array, worst first."""
        lines = [f"{self.name}: {'matches' if self.passed else 'DOES NOT MATCH'} its reference "
                 f"(rtol {self.rtol:g})"]
        for key, value in sorted(self.deviations.items(), key=lambda kv: -kv[1]):
            flag = "  <-- exceeds" if value > self.tolerance(key) else ""
            lines.append(f"  {key:34s} {value:.2e} (tol {self.tolerance(key):.0e}){flag}")
        lines.extend(f"  {key:34s} missing" for key in self.missing)
        return "\n".join(lines)


def _relative_deviation(computed: np.ndarray, stored: np.ndarray) -> float:
    if computed.shape != stored.shape:
        return float("inf")
    if computed.size == 0:
        return 0.0
    both_inf = np.isinf(computed) & np.isinf(stored) & (np.sign(computed) == np.sign(stored))
    floor = FLOOR * np.max(np.abs(stored[np.isfinite(stored)]), initial=1e-300)
    # Entries both below the floor have no stable digits: they agree (both are zero).
    agree = both_inf | ((np.abs(computed) <= floor) & (np.abs(stored) <= floor))
    difference = np.where(agree, 0.0, np.abs(computed - stored))
    scale = np.maximum(np.abs(stored), floor)
    return float(np.max(difference / scale))


def _is_excess(key: str) -> bool:
    return "excess" in key


def _absolute_deviation(computed: np.ndarray, stored: np.ndarray) -> float:
    if computed.shape != stored.shape:
        return float("inf")
    return float(np.max(np.abs(computed - stored), initial=0.0))


def _bracket_gap(computed: np.ndarray, stored: np.ndarray) -> float:
    """How far apart two proved brackets [γ_lower, γ] are, relative to γ: 0 when they overlap.

    Both bracket the same optimum, so they must intersect; where a search ends
    inside its bracket depends on round-off, so their ends are not compared.
    """
    if computed.shape != (2,) or stored.shape != (2,):
        return float("inf")
    gap = max(computed[0], stored[0]) - min(computed[1], stored[1])
    return max(float(gap), 0.0) / float(min(computed[1], stored[1]))


def deviation(key: str, computed: np.ndarray, stored: np.ndarray) -> float:
    """How far array ``key`` is from its stored value, in the measure its name calls for.

    A proved bracket (``*_bracket``) by how far it is from overlapping, an ``*excess*`` in half
    units absolutely, anything else entry by entry relative to each entry (or to
    :data:`FLOOR` times the array's largest).
    """
    compare = (_bracket_gap if key.endswith("_bracket") else
               _absolute_deviation if _is_excess(key) else _relative_deviation)
    return compare(np.asarray(computed, dtype=float), np.asarray(stored, dtype=float))


def _root_partner(key: str, keys: set[str]) -> str | None:
    """The real-part array of a root array's ``*_imag`` (named ``*_real`` or without suffix)."""
    if not key.endswith("_imag"):
        return None
    base = key[: -len("_imag")]
    return next((name for name in (f"{base}_real", base) if name in keys), None)


def deviations(computed: dict[str, np.ndarray], stored: dict[str, np.ndarray]
               ) -> dict[str, float]:
    """:func:`deviation` of every array ``computed`` and ``stored`` share, roots as complex numbers.

    A root array is stored as its real and imaginary parts (``p_real``/``p`` and
    ``p_imag``); the two are compared together, each root relative to its modulus (or to
    :data:`FLOOR` times the largest): the imaginary part of a double real pole, split
    by round-off into ±10⁻⁸, is not an error relative to itself.
    """
    shared = set(computed) & set(stored)
    result = {key: deviation(key, computed[key], stored[key]) for key in shared}
    for key in shared:
        partner = _root_partner(key, shared)
        if partner is None:
            continue
        roots = [np.asarray(arrays[partner], float) + 1j * np.asarray(arrays[key], float)
                 for arrays in (computed, stored)]
        if roots[0].shape != roots[1].shape:
            continue
        floor = FLOOR * np.max(np.abs(roots[1]), initial=1e-300)
        value = float(np.max(np.abs(roots[0] - roots[1]) / np.maximum(np.abs(roots[1]), floor),
                             initial=0.0))
        result[key] = result[partner] = value
    return result


def check_reference(data: FigureData, rtol: float = DEFAULT_RTOL) -> ReferenceCheck:
    """Compare a figure's arrays, entry by entry relative to each entry, with the stored ones.

    Entries below :data:`FLOOR` times an array's largest value are round-off zeros:
    two of them agree, and any other entry is compared relative to the floor.
    Arrays named ``*_bracket`` are proved brackets [γ_lower, γ] of a γ search and
    pass when they overlap the stored one; ``*excess*``
    arrays, in half units of a printed digit, are compared absolutely; roots as
    complex numbers (:func:`deviations`).
    """
    stored = load_reference(data.name)
    missing = tuple(sorted(set(stored) ^ set(data.arrays)))
    return ReferenceCheck(data.name, deviations(data.arrays, stored), missing, rtol,
                          dict(data.tolerances))


def assert_matches_reference(data: FigureData, rtol: float = DEFAULT_RTOL) -> ReferenceCheck:
    """Raise ``AssertionError`` with the full report unless ``data`` matches its reference."""
    check = check_reference(data, rtol)
    if not check.passed:
        raise AssertionError(check.report())
    return check


def regenerate(names: Sequence[str] | None = None) -> list[Path]:
    """Recompute figures and write their arrays to ``data/reference/``."""
    written = []
    for name in names or sorted(FIGURES):
        data = FIGURES[name]()
        path = _reference_path(name)
        path.parent.mkdir(parents=True, exist_ok=True)
        payload = {"name": name, "title": data.title,
                   "generated_by": "python -m cltr.thesis.reference regenerate",
                   "arrays": {key: np.asarray(value, dtype=float).tolist()
                              for key, value in data.arrays.items()}}
        path.write_text(json.dumps(payload, indent=1, allow_nan=True) + "\n")
        written.append(path)
    return written


#: The OpenBLAS kernels ``spread`` compares by default. They are the machine's own and
#: two that any x86-64 CPU runs, standing in for other CPUs.
KERNELS = ("native", "Sandybridge", "Prescott")


def _dump(path: Path, names: Sequence[str]) -> None:
    """Write every array of figures ``names`` and its tolerance to the npz file ``path``."""
    arrays: dict[str, np.ndarray] = {}
    for name in names:
        data = FIGURES[name]()
        for key, value in data.arrays.items():
            arrays[f"{name}/{key}"] = np.asarray(value, dtype=float)
            arrays[f"tolerance:{name}/{key}"] = np.asarray(tolerance_of(key, data.tolerances))
    np.savez(path, **arrays)


def spread(names: Sequence[str], kernels: Sequence[str] = KERNELS
           ) -> dict[str, tuple[float, float]]:
    """The largest deviation of every array between OpenBLAS kernels, with its tolerance.

    Each kernel computes the figures in a child process with ``OPENBLAS_CORETYPE``
    set (``native`` leaves it unset), two at a time; every array is then compared
    with the first kernel's by :func:`deviation`. Returns ``{"figure/key": (spread,
    tolerance)}``. This measures whether a number is defined well enough to be
    stored: one that moves by more than its tolerance is not.
    """
    with tempfile.TemporaryDirectory() as folder:
        jobs = []
        for kernel in kernels:
            environment = dict(os.environ)
            environment.pop("OPENBLAS_CORETYPE", None)
            if kernel != "native":
                environment["OPENBLAS_CORETYPE"] = kernel
            path = Path(folder) / f"{kernel}.npz"
            jobs.append((path, [sys.executable, "-m", "cltr.thesis.reference", "dump", str(path),
                                *names], environment))
        running: list[subprocess.Popen] = []
        for _, command, environment in jobs:
            if len(running) >= max(os.cpu_count() or 1, 1):
                running.pop(0).wait()
            running.append(subprocess.Popen(command, env=environment))
        for process in running:
            process.wait()
        failed = [kernel for kernel, (path, *_) in zip(kernels, jobs, strict=True)
                  if not path.exists()]
        if failed:
            raise RuntimeError(f"the figures could not be computed with kernel(s) {failed}")
        runs = []
        for path, *_ in jobs:
            with np.load(path, allow_pickle=False) as stored:
                runs.append({key: stored[key] for key in stored.files})
    def figures(run: dict[str, np.ndarray]) -> dict[str, dict[str, np.ndarray]]:
        grouped: dict[str, dict[str, np.ndarray]] = {}
        for key, value in run.items():
            if not key.startswith("tolerance:"):
                name, array = key.split("/", 1)
                grouped.setdefault(name, {})[array] = value
        return grouped
    first = figures(runs[0])
    moved = [{name: deviations(arrays, first[name]) for name, arrays in figures(run).items()}
             for run in runs[1:]]
    return {f"{name}/{key}": (max(run[name][key] for run in moved),
                              float(runs[0][f"tolerance:{name}/{key}"]))
            for name, arrays in first.items() for key in arrays}


def main(argv: Sequence[str] | None = None) -> int:
    """Command line: ``regenerate``, ``check`` against the references, ``spread`` over kernels."""
    parser = argparse.ArgumentParser(prog="python -m cltr.thesis.reference", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("action", choices=["regenerate", "check", "spread", "dump"],
                        help="spread: recompute under each OpenBLAS kernel of --kernels and "
                             "report every array that moves by more than a tenth of its "
                             "tolerance (status 1 if any moves by more than the tolerance)")
    parser.add_argument("names", nargs="*", help=f"figures to process (default all: "
                                                 f"{', '.join(sorted(FIGURES))})")
    parser.add_argument("--kernels", nargs="+", default=list(KERNELS),
                        help="OpenBLAS kernels for spread (native = as the machine picks)")
    args = parser.parse_args(argv)
    if args.action == "dump":
        _dump(Path(args.names[0]), args.names[1:] or sorted(FIGURES))
        return 0
    unknown = sorted(set(args.names) - set(FIGURES))
    if unknown:
        parser.error(f"unknown figure name(s): {', '.join(unknown)}")
    names = args.names or sorted(FIGURES)
    if args.action == "regenerate":
        for path in regenerate(names):
            print(f"wrote {path}")
        return 0
    if args.action == "spread":
        results = spread(names, args.kernels)
        worst = sorted(results.items(), key=lambda item: -item[1][0] / item[1][1])
        print(f"spread over kernels {', '.join(args.kernels)} ({len(results)} arrays):")
        for key, (value, tolerance) in worst:
            if value > 0.1 * tolerance:
                flag = "  <-- exceeds" if value > tolerance else ""
                print(f"  {key:60s} {value:.2e} (tol {tolerance:.0e}){flag}")
        return 1 if any(value > tolerance for value, tolerance in results.values()) else 0
    failures = 0
    for name in names:
        check = check_reference(FIGURES[name]())
        print(check.report())
        failures += not check.passed
    return 1 if failures else 0


if __name__ == "__main__":
    raise SystemExit(main())
