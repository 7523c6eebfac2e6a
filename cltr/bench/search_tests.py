"""How many γ levels the searches test: the bench problems and a hold-out set.

Run ``python -m cltr.bench.search_tests``. It prints, for every search, the
number of levels tried to reach relative tolerance 10⁻⁴ and the totals, and
writes them to ``data/bench/search_tests.json`` (``--out``), which the book's
performance page shows. The
hold-out set is twelve seeded random stable SISO plants (orders 2–11) under
randomly drawn mixed-sensitivity weights, each searched by
:func:`cltr.state_feedback.hinf_state_feedback` and :func:`cltr.hinf.hinf_dgkf`:
plants no search heuristic was developed on, so that a change to the search can
be judged on problems it was not tuned to.
"""

from __future__ import annotations

import argparse
import json
import subprocess
from collections.abc import Sequence
from pathlib import Path

import control as ct
import numpy as np

from cltr.bench import GAMMA_TOL, random_mixed_sensitivity_plant
from cltr.generalized import GeneralizedPlant, augment
from cltr.hinf import hinf_dgkf
from cltr.state_feedback import hinf_state_feedback
from cltr.thesis.data_paths import data_dir
from cltr.thesis.plants import (
    hydraulic_actuator,
    hydraulic_weights,
    large_space_structure,
    lss_weights,
)

__all__ = ["bench_problems", "hold_out_problems", "main"]


def hold_out_problems(count: int = 12) -> dict[str, GeneralizedPlant]:
    """Seeded random stable plants (seeds 1000, 1001, …) under random mixed-sensitivity weights."""
    problems = {}
    for seed in range(count):
        rng = np.random.default_rng(1000 + seed)
        n = int(rng.integers(2, 12))
        A = rng.standard_normal((n, n))
        A -= (np.linalg.eigvals(A).real.max() + rng.uniform(0.1, 2.0)) * np.eye(n)
        G = ct.ss(A, rng.standard_normal((n, 1)), rng.standard_normal((1, n)), 0.0)
        problems[f"hold-out {seed} (n = {n})"] = augment(
            G, ws=ct.tf([rng.uniform(0.5, 5.0)], [1.0, rng.uniform(1e-3, 1e-1)]),
            wks=rng.uniform(0.01, 1.0), wt=ct.tf([1.0, 1.0], [0.01, rng.uniform(1.0, 100.0)]))
    return problems


def bench_problems() -> dict[str, tuple[GeneralizedPlant, GeneralizedPlant]]:
    """The bench's problems: (plant for the state feedback, plant for DGKF)."""
    G = ct.ss(hydraulic_actuator())
    W1, W2 = hydraulic_weights(2.0)
    L1, L2 = lss_weights(1.5)
    lss = augment(large_space_structure(), ws=L1, wt=L2)
    problems = {"hydraulic": (augment(G, ws=W1, wt=W2), augment(G, ws=W1, wks=1e-3, wt=W2)),
                "LSS": (lss, lss)}
    for n in (4, 8, 16, 32, 64, 128):
        P = random_mixed_sensitivity_plant(n, seed=n)
        problems[f"random, n = {n}"] = (P, P)
    return problems


def main(argv: Sequence[str] | None = None) -> int:
    """Print the number of levels each search tests and the totals per set; write the JSON."""
    parser = argparse.ArgumentParser(prog="python -m cltr.bench.search_tests",
                                     description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", type=Path, default=data_dir() / "bench" / "search_tests.json")
    args = parser.parse_args(argv)
    sets = {"bench": bench_problems(),
            "hold-out": {name: (P, P) for name, P in hold_out_problems().items()}}
    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True,
                            text=True, cwd=Path(__file__).parent).stdout.strip()
    results: dict[str, object] = {"commit": commit or "unknown", "sets": {}}
    for label, problems in sets.items():
        rows = []
        for name, (P_sf, P_dgkf) in problems.items():
            row = {"problem": name,
                   "hinf_state_feedback": len(hinf_state_feedback(P_sf, tol=GAMMA_TOL).trials),
                   "hinf_dgkf": len(hinf_dgkf(P_dgkf, tol=GAMMA_TOL).trials)}
            rows.append(row)
            print(f"{label:8s} {name:24s} hinf_state_feedback {row['hinf_state_feedback']:3d}  "
                  f"hinf_dgkf {row['hinf_dgkf']:3d}")
        counts = [r[m] for r in rows for m in ("hinf_state_feedback", "hinf_dgkf")]
        print(f"{label}: {len(counts)} searches, {sum(counts)} tests, "
              f"{min(counts)}–{max(counts)} per search")
        results["sets"][label] = rows
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(results, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
