"""The robustness sweep: public benchmark plants, textbook examples and random plants.

Run ``python -m cltr.bench.sweep`` (a few minutes on two cores). Every problem is
solved by :func:`cltr.state_feedback.hinf_state_feedback` and, where it has a
measured output, by :func:`cltr.hinf.hinf_dgkf` and by the peer, python-control's
``hinfsyn`` on slycot's SB10AD (in a child process with a timeout). Each result
is one of

- *solved*: a design, its reported γ, the proved lower bound ``gamma_lower`` and
  the exact ‖T_zw‖∞ its controller achieves;
- *refused with proof*: :class:`~cltr.errors.InfeasibleGammaError`;
- *refused, assumption*: a named refusal (rank of D₁₂ or D₂₁, stabilizability,
  a zero on the imaginary axis, dimensions);
- *undecided*: :class:`~cltr.errors.UndecidedGammaError`, with its bracket;
- *error*: any other exception, which would be a defect.

For the output-feedback problems the best known γ is the smallest level achieved
(exact norm of the returned controller) by either method in this run, and the
gap is how far each reported γ lies above it. The peer's own reported γ is also
checked against the level its controller achieves: a peer γ below what its
controller achieves is an optimum it did not reach. The results go to
``data/bench/sweep.json``, which the book's failure-modes page summarizes; this
is a benchmark, not a test.

The plants are the 107 examples of COMPleib 1.1 of order below 50, those with
.mat data included (``data/bench/compleib.json``, with their provenance), the distillation column
and the 2×2 plant of issue 14 in both realizations, the thesis's hydraulic
actuator and large space structure problems, and seeded random mixed-sensitivity
plants, some of them rescaled by a random diagonal similarity of condition 10¹².
"""

from __future__ import annotations

import argparse
import json
import time
from collections.abc import Callable, Iterator, Sequence
from pathlib import Path

import control as ct
import numpy as np

from cltr.bench import GAMMA_TOL, peer_controller, random_mixed_sensitivity_plant, run_peer
from cltr.errors import (
    CLTRError,
    InfeasibleGammaError,
    UndecidedGammaError,
)
from cltr.generalized import GeneralizedPlant, augment
from cltr.hinf import hinf_dgkf
from cltr.norms import hinf_norm
from cltr.state_feedback import hinf_state_feedback
from cltr.thesis.data_paths import data_dir
from cltr.thesis.plants import (
    hydraulic_actuator,
    hydraulic_weights,
    large_space_structure,
    lss_weights,
)

__all__ = ["compleib_plants", "main", "solve", "summary", "sweep_plants", "textbook_plants"]

#: Seconds the peer may take on one problem.
PEER_TIMEOUT = 10.0


def compleib_plants() -> Iterator[tuple[str, GeneralizedPlant]]:
    """The COMPleib examples of ``data/bench/compleib.json`` as generalized plants."""
    data = json.loads((data_dir() / "bench" / "compleib.json").read_text())
    for name, m in data["plants"].items():
        yield f"COMPleib {name}", GeneralizedPlant(
            A=m["A"], B1=m["B1"], B2=m["B2"], C1=m["C1"], D11=m["D11"], D12=m["D12"],
            C2=m["C2"], D21=m["D21"])


def textbook_plants() -> Iterator[tuple[str, GeneralizedPlant]]:
    """The reproducers of issue 14 and the thesis's two continuous H∞ problems."""
    s = ct.tf("s")
    G0 = np.array([[87.8, -86.4], [108.2, -109.6]])
    I = np.eye(2)
    for A in (1e-2, 1e-3, 1e-4, 1e-5):
        ws = (s / 2 + 0.05) / (s + 0.05 * A)
        for label, G in (("output", ct.ss(-I / 75, I / 75, G0, 0)),
                         ("input", ct.ss(-I / 75, G0 / 75, I, 0))):
            yield f"distillation A={A:g} ({label} realization)", augment(G, ws=ws, wks=1)
    G = ct.ss([[-0.198734, -1.842786], [0.692267, -1.30703]],
              [[-0.92571, -0.618457], [2.242451, -0.829952]],
              [[-0.706027, -0.276582], [-1.022559, 1.190457]], np.zeros((2, 2)))
    ws = (0.422331 * s + 2.135929) / (s + 0.002136)
    wt = (s + 1.067964) / (0.01 * s + 21.35929)
    yield "benign 2×2, W_KS = 1e-3", augment(G, ws=ws, wks=1e-3, wt=wt)
    W1, W2 = hydraulic_weights(2.0)
    yield "hydraulic actuator (section 4.3), W_KS = 1e-3", augment(
        ct.ss(hydraulic_actuator()), ws=W1, wks=1e-3, wt=W2)
    yield "large space structure (section 4.5)", augment(
        large_space_structure(), ws=lss_weights(1.5)[0], wt=lss_weights()[1])


def _rescaled(P: GeneralizedPlant, seed: int) -> GeneralizedPlant:
    """P in states rescaled by a random diagonal of condition 10¹² (same transfer function)."""
    t = 10.0 ** np.random.default_rng(seed).uniform(-6.0, 6.0, P.n)
    return GeneralizedPlant(A=P.A * t[None, :] / t[:, None], B1=P.B1 / t[:, None],
                            B2=P.B2 / t[:, None], C1=P.C1 * t[None, :], D11=P.D11, D12=P.D12,
                            C2=P.C2 * t[None, :], D21=P.D21, D22=P.D22)


def random_plants() -> Iterator[tuple[str, GeneralizedPlant]]:
    """Seeded random mixed-sensitivity plants, and the same rescaled."""
    for n in (4, 8, 16):
        for seed in range(4):
            P = random_mixed_sensitivity_plant(n, seed)
            yield f"random n={n} seed={seed}", P
            yield f"random n={n} seed={seed}, states rescaled 1e±6", _rescaled(P, seed)


def sweep_plants() -> Iterator[tuple[str, str, GeneralizedPlant]]:
    """Every problem of the sweep as (collection, name, plant)."""
    for collection, plants in (("COMPleib", compleib_plants), ("textbook", textbook_plants),
                               ("random", random_plants)):
        for name, P in plants():
            yield collection, name, P


def solve(call: Callable[[], object], achieved: Callable[[object], float]) -> dict:
    """Run one synthesis and classify what came back."""
    start = time.perf_counter()
    try:
        design = call()
    except InfeasibleGammaError as exc:
        return {"outcome": "refused with proof", "reason": str(exc)[:300],
                "seconds": time.perf_counter() - start}
    except UndecidedGammaError as exc:
        return {"outcome": "undecided", "gamma_lower": exc.gamma_lower,
                "gamma_upper": exc.gamma_upper, "reason": str(exc)[:300],
                "seconds": time.perf_counter() - start}
    except CLTRError as exc:
        return {"outcome": "refused, assumption", "refusal": type(exc).__name__,
                "reason": str(exc)[:300], "seconds": time.perf_counter() - start}
    except Exception as exc:  # a defect to report, not to hide
        return {"outcome": "error", "reason": f"{type(exc).__name__}: {exc}"[:300],
                "seconds": time.perf_counter() - start}
    seconds = time.perf_counter() - start
    entry = {"outcome": "solved", "gamma": float(design.gamma),
             "gamma_lower": float(design.gamma_lower), "achieved": achieved(design),
             "seconds": seconds}
    regularized = getattr(design, "regularized_gamma_lower", None)
    if regularized is not None:
        entry["regularized_gamma_lower"] = float(regularized)
    return entry


def _achieved_norm(closed: ct.StateSpace) -> float:
    try:
        return float(hinf_norm(closed).norm)
    except CLTRError:
        return float("inf")                  # the loop is not stable


def _peer(P: GeneralizedPlant) -> dict:
    start = time.perf_counter()
    result = run_peer("hinfsyn", {"P": P.ss, "nmeas": P.ny, "ncon": P.nu, "warm_up": False},
                      repeats=1, timeout=PEER_TIMEOUT)
    seconds = time.perf_counter() - start
    if "error" in result:
        return {"outcome": "refused, assumption", "reason": result["error"][:300],
                "seconds": seconds}
    return {"outcome": "solved", "gamma": result["gamma"],
            "achieved": _achieved_norm(P.closed_loop(peer_controller(result))),
            "seconds": seconds}


def run_problem(P: GeneralizedPlant) -> dict:
    """State feedback, DGKF and the peer on one plant."""
    def state_feedback(eps_choice: str) -> dict:
        return solve(lambda: hinf_state_feedback(P, tol=GAMMA_TOL, eps_choice=eps_choice),
                     lambda d: _achieved_norm(P.state_feedback_closed_loop(d.Kc)))

    row = {"n": P.n, "state_feedback": state_feedback("largest")}
    if "regularized_gamma_lower" in row["state_feedback"]:
        # Only the ε-family bounded (a singular D12, or P12 with an axis zero): the level
        # reached is the result, so the ε grid is searched for it.
        row["state_feedback_lowest_level"] = state_feedback("lowest level")
    if P.C2 is not None:
        row["dgkf"] = solve(lambda: hinf_dgkf(P, tol=GAMMA_TOL),
                            lambda d: _achieved_norm(P.closed_loop(d.controller)))
        row["peer"] = _peer(P)
        levels = [row[k]["achieved"] for k in ("dgkf", "peer")
                  if row[k]["outcome"] == "solved" and np.isfinite(row[k]["achieved"])]
        if levels:
            best = min(levels)
            row["best_known"] = best
            for key in ("dgkf", "peer"):
                if row[key]["outcome"] == "solved":
                    row[key]["gap"] = row[key]["gamma"] / best - 1.0
    return row


#: The methods of a row: the state feedback (step (4)'s ε, and where only the ε-family is
#: bounded also the ε of the grid with the lowest level reached), DGKF and the peer.
METHODS = ("state_feedback", "state_feedback_lowest_level", "dgkf", "peer")

#: Relative margin by which a lower bound must exceed a level reached (or a level reached
#: the reported γ) to count as a contradiction, the exact norms being computed to 1e-10.
CONTRADICTION_RTOL = 1e-9


def summary(rows: Sequence[dict]) -> dict:
    """Counts of each outcome per method, the worst gaps and brackets, and the contradictions.

    ``lower_bound_above_reached`` counts the problems whose proved lower bound
    ``gamma_lower`` (of a solved or an undecided run) lies above a level that the
    method's own controller, or for the output-feedback methods any
    output-feedback controller of the run, reached; ``reached_above_reported`` those
    whose controller reaches more than the γ reported. Both must be 0: either is
    a false statement. ``reached_over_step_4`` (of ``state_feedback_lowest_level``)
    is the range of the ε grid's lowest level reached over step (4)'s, at the same γ.
    """
    result: dict[str, dict] = {}
    for method in METHODS:
        entries = [r[method] for r in rows if method in r]
        counts: dict[str, int] = {}
        for entry in entries:
            counts[entry["outcome"]] = counts.get(entry["outcome"], 0) + 1
        solved = [e for e in entries if e["outcome"] == "solved"]
        stats: dict[str, object] = {"problems": len(entries), "outcomes": counts}
        gaps = [e["gap"] for e in solved if "gap" in e]
        if gaps:
            stats["worst_gap_to_best_known"] = max(gaps)
        brackets = [e["gamma"] / e["gamma_lower"] - 1.0 for e in solved
                    if e.get("gamma_lower", 0) > 0]
        if brackets:
            stats["widest_proved_bracket"] = max(brackets)
        regularized = [e["gamma"] / e["regularized_gamma_lower"] - 1.0 for e in solved
                       if e.get("regularized_gamma_lower", 0) > 0]
        if regularized:
            stats["widest_regularized_bracket"] = max(regularized)
        stats["regularized_problems"] = sum("regularized_gamma_lower" in e for e in solved)
        above = 0
        for row in rows:
            entry = row.get(method)
            if entry is None or "gamma_lower" not in entry:
                continue
            own = entry["achieved"] if entry["outcome"] == "solved" else float("inf")
            # DGKF's bound is about output feedback: any output-feedback level refutes it.
            reached = min(own, row.get("best_known", own)) if method == "dgkf" else own
            above += bool(entry["gamma_lower"] > reached * (1 + CONTRADICTION_RTOL))
        stats["lower_bound_above_reached"] = above
        stats["reached_above_reported"] = sum(
            1 for e in solved if np.isfinite(e["achieved"])
            and e["achieved"] > e["gamma"] * (1 + CONTRADICTION_RTOL))
        result[method] = stats
    ratios = [r["state_feedback_lowest_level"]["achieved"] / r["state_feedback"]["achieved"]
              for r in rows if all(r.get(k, {}).get("outcome") == "solved" and
                                   0 < r[k]["achieved"] < np.inf for k in METHODS[:2])]
    if ratios:
        # How far the ε grid's lowest level lies below step (4)'s, at the same γ.
        result[METHODS[1]]["reached_over_step_4"] = [min(ratios), max(ratios)]
    return result


def main(argv: Sequence[str] | None = None) -> int:
    """Run the sweep and write the JSON result."""
    parser = argparse.ArgumentParser(prog="python -m cltr.bench.sweep",
                                     description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", type=Path, default=data_dir() / "bench" / "sweep.json",
                        help="where to write the JSON result (default: %(default)s)")
    args = parser.parse_args(argv)
    started = time.perf_counter()
    rows = []
    for collection, name, P in sweep_plants():
        row = {"collection": collection, "name": name, **run_problem(P)}
        rows.append(row)
        outcomes = ", ".join(f"{k} {row[k]['outcome']}" for k in METHODS if k in row)
        print(f"[{time.perf_counter() - started:6.1f} s] {name}: {outcomes}", flush=True)
    result = {"summary": summary(rows), "problems": rows,
              "total_seconds": time.perf_counter() - started}
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(result, indent=1, default=float) + "\n")
    print(json.dumps(result["summary"], indent=1, default=float))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
