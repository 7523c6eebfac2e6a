"""Benchmarks: one Riccati against two, against python-control/slycot, and the cost floor.

Run ``python -m cltr.bench`` (about 8 minutes on two cores; ``--quick`` stops
the size sweep at n = 64 and skips the book timing). Everything runs in one
process and one run, side by side, with a warm-up call and repeated timing
(median and the range of the repeats). The peer — python-control's
``mixsyn``/``hinfsyn`` on slycot's SB10AD — runs in a child process with a
timeout, because ``mixsyn`` does not return on problems without a control
weight. The results go to a JSON file (``data/bench/results.json`` by
default) that the book's performance page plots; this is a benchmark, not a
test, and nothing in ``pytest`` runs it.

Notes
-----
What is timed:

1. The hydraulic actuator (section 4.3 weights) and the large space structure
   (section 4.5): the time to the optimal γ (relative tolerance 10⁻⁴) of
   :func:`cltr.recovery.hinf_cltr`, :func:`cltr.state_feedback.hinf_state_feedback`,
   :func:`cltr.hinf.hinf_dgkf` and the peer, the γ each reports and the exact
   ‖T_zw‖∞ of the controller each returns, on the problem without any
   control weight.
2. Seeded random stable plants with mixed-sensitivity weights, n = 4 … 256.
3. The floor: the bare scipy Riccati solves of each method for its number of γ steps,
   and one bare solve, the unit in which a whole synthesis's cost is counted.
4. :func:`cltr.norms.hinf_norm` against slycot's AB13DD and a 10⁴-point grid, on four
   systems and on seeded random lightly damped systems of order 4 … 64.
5. The whole book: ``pytest`` and a cold ``jupyter-book build``.
6. :func:`cltr.discrete_state_feedback.discrete_hinf_state_feedback` against the bilinear route.
"""

from __future__ import annotations

import argparse
import cProfile
import json
import multiprocessing
import os
import platform
import pstats
import shutil
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable, Sequence
from pathlib import Path

import control as ct
import numpy as np
import scipy
import scipy.linalg as sla

from cltr.discrete_state_feedback import discrete_hinf_state_feedback
from cltr.generalized import GeneralizedPlant, augment
from cltr.hinf import hinf_dgkf
from cltr.lti import singular_values
from cltr.norms import hinf_norm
from cltr.recovery import hinf_cltr
from cltr.state_feedback import hinf_state_feedback, riccati_matrices, zhou_khargonekar_data
from cltr.thesis.chapter5 import bilinear_image, discrete_hydraulic_plant, route_summary
from cltr.thesis.data_paths import data_dir
from cltr.thesis.plants import (
    hydraulic_actuator,
    hydraulic_weights,
    large_space_structure,
    lss_weights,
)

__all__ = ["GAMMA_TOL", "NORM_SIZES", "SIZES", "main", "norm_sizes", "peer_controller",
           "random_mixed_sensitivity_plant", "random_stable_system", "run_peer", "timed"]

GAMMA_TOL = 1e-4
SIZES = (4, 8, 16, 24, 32, 64, 128, 256)
#: Control weights tried, none first, then smallest first, until the peer returns a controller.
PEER_CONTROL_WEIGHTS = (0.0, 1e-6, 1e-5, 1e-4, 1e-3, 1e-2)
PEER_TIMEOUT = 60.0


def timed(call: Callable[[], object], repeats: int, warm_up: bool = True
          ) -> tuple[dict[str, float], object]:
    """Warm up once (unless told not to), then time ``repeats`` calls: median, min, max (s)."""
    result = call() if warm_up else None
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        result = call()
        times.append(time.perf_counter() - start)
    return ({"median": float(np.median(times)), "min": float(np.min(times)),
             "max": float(np.max(times)), "repeats": repeats}, result)


def random_mixed_sensitivity_plant(n: int, seed: int) -> GeneralizedPlant:
    """A seeded random stable SISO plant of order n, weighted for mixed sensitivity.

    W₁ = 1/(s + .01) on S, W_KS = 0.1 on KS (DGKF and the peer need D₁₂ ≠ 0) and
    W₂ = (s + 1)/(.01s + 1) on T.
    """
    rng = np.random.default_rng(seed)
    A = rng.standard_normal((n, n)) / np.sqrt(n)
    A -= (np.linalg.eigvals(A).real.max() + 0.5) * np.eye(n)
    G = ct.ss(A, rng.standard_normal((n, 1)), rng.standard_normal((1, n)), 0.0)
    return augment(G, ws=ct.tf([1.0], [1.0, 0.01]), wks=0.1, wt=ct.tf([1.0, 1.0], [0.01, 1.0]))


# ----------------------------------------------------------------------------- the peer

def _peer_child(queue: multiprocessing.Queue, kind: str, payload: dict, repeats: int) -> None:
    try:
        if kind == "mixsyn":
            G, W1, wks, W2 = payload["G"], payload["W1"], payload["wks"], payload["W2"]
            control = ct.tf([wks], [1.0]) if wks else None
            call = lambda: ct.mixsyn(G, W1, control, W2)  # noqa: E731
            timing, (K, _, (gamma, _)) = timed(call, repeats)
        else:
            P, nmeas, ncon = payload["P"], payload["nmeas"], payload["ncon"]
            call = lambda: ct.hinfsyn(P, nmeas, ncon)  # noqa: E731
            timing, (K, _, gamma, _) = timed(call, repeats, warm_up=payload["warm_up"])
        queue.put({"timing": timing, "gamma": float(gamma),
                   "K": [np.asarray(M).tolist() for M in (K.A, K.B, K.C, K.D)]})
    except Exception as exc:  # the peer's failure is a result to report
        queue.put({"error": f"{type(exc).__name__}: {exc}"})


def run_peer(kind: str, payload: dict, repeats: int, timeout: float = PEER_TIMEOUT) -> dict:
    """Time control.mixsyn or control.hinfsyn in a child process, killed after ``timeout`` s."""
    context = multiprocessing.get_context("fork")
    queue = context.Queue()
    child = context.Process(target=_peer_child, args=(queue, kind, payload, repeats))
    child.start()
    child.join(timeout)
    if child.is_alive():
        child.kill()
        child.join()
        return {"error": f"no result within {timeout:.0f} s"}
    return queue.get() if not queue.empty() else {"error": "the child exited without a result"}


def peer_controller(result: dict) -> ct.StateSpace:
    """The controller a :func:`run_peer` result carries, as a ``StateSpace``."""
    return ct.ss(*(np.asarray(M, dtype=float).reshape(np.shape(M)) for M in result["K"]))


# ----------------------------------------------------------------------------- problems

def _exact_level(P: GeneralizedPlant, K: ct.StateSpace) -> dict[str, float]:
    """‖T_zw‖∞ of the loop K closes on P, by :func:`cltr.norms.hinf_norm` and by slycot's AB13DD."""
    closed = P.closed_loop(K)
    if np.any(closed.poles().real >= 0):
        return {"cltr": np.inf, "linfnorm": np.inf}
    return {"cltr": float(hinf_norm(closed).norm), "linfnorm": float(ct.linfnorm(closed)[0])}


def _search_of(design: object) -> object:
    """The design that carries the γ search (H∞/CLTR: its state feedback)."""
    return design if getattr(design, "trials", None) else design.state_feedback


def _trials(design: object) -> int:
    """Number of γ levels a design's search tried (H∞/CLTR: those of its state feedback)."""
    return len(_search_of(design).trials)


def _gamma_lower(design: object) -> float:
    """The proved lower end of a design's γ bracket."""
    return float(_search_of(design).gamma_lower)


def _ours(P_sf: GeneralizedPlant, P_dgkf: GeneralizedPlant, reference: GeneralizedPlant,
          repeats: int) -> dict:
    rows = {}
    for name, call in (("hinf_cltr", lambda: hinf_cltr(P_sf, tol=GAMMA_TOL)),
                       ("hinf_state_feedback", lambda: hinf_state_feedback(P_sf, tol=GAMMA_TOL)),
                       ("hinf_dgkf", lambda: hinf_dgkf(P_dgkf, tol=GAMMA_TOL))):
        timing, design = timed(call, repeats)
        row = {"timing": timing, "gamma": design.gamma, "trials": _trials(design),
               "gamma_lower": _gamma_lower(design)}
        if name == "hinf_cltr":
            sf = design.state_feedback
            row["bare_riccati"] = _bare_solve_time(P_sf, sf.gamma, sf.eps, max(repeats, 5))
        if name == "hinf_state_feedback":
            target = reference.state_feedback_closed_loop(design.Kc)
            row["exact_level"] = {"cltr": hinf_norm(target).norm,
                                  "linfnorm": float(ct.linfnorm(target)[0])}
        else:
            row["exact_level"] = _exact_level(reference, design.controller)
        rows[name] = row
    return rows


#: How many functions a profile breakdown lists.
PROFILE_ROWS = 14


def profile_breakdown(call: Callable[[], object], repeats: int = 1) -> dict:
    """Where ``call``'s time goes: the functions with the most time of their own.

    One cProfile run of ``repeats`` calls after a warm-up. The rows are the
    ``PROFILE_ROWS`` functions of cltr, numpy, scipy and slycot (and numpy's compiled
    methods) with the largest own time, each with its share of the total, its share
    with its callees, and its number of calls per call of ``call``.
    """
    call()
    profiler = cProfile.Profile()
    profiler.enable()
    for _ in range(repeats):
        call()
    profiler.disable()
    stats = pstats.Stats(profiler).stats
    total = max((entry[3] for entry in stats.values()), default=0.0)
    rows = []
    for (path, line, name), (_, calls, own, cumulative, _) in stats.items():
        path = path.replace("\\", "/")
        roots = ("cltr", "numpy", "scipy", "slycot")
        module = next((root for root in roots if f"/{root}/" in path),
                      "numpy" if path == "~" and "numpy" in name else None)
        if module is None or not total:
            continue
        where = path.split(f"/{module}/", 1)[1].removesuffix(".py") if path != "~" else "compiled"
        rows.append({"function": f"{module}/{where}:{name}", "line": line, "own": own / total,
                     "share": cumulative / total, "calls": calls / repeats})
    rows.sort(key=lambda row: -row["own"])
    return {"seconds_per_call": total / repeats, "rows": rows[:PROFILE_ROWS]}


def hydraulic_problem(repeats: int) -> dict:
    """Section 4.3: W₁ = 2·5/(s + .001), W₂ = 9.5(s + 10)/(s + 300)."""
    G = ct.ss(hydraulic_actuator())
    W1, W2 = hydraulic_weights(2.0)
    P = augment(G, ws=W1, wt=W2)
    rows = _ours(P, augment(G, ws=W1, wks=1e-3, wt=W2), P, repeats)
    rows["hinf_dgkf"]["control_weight"] = 1e-3
    attempts = []
    for wks in PEER_CONTROL_WEIGHTS:
        result = run_peer("mixsyn", {"G": G, "W1": W1, "wks": wks, "W2": W2}, repeats,
                          timeout=PEER_TIMEOUT if wks else 20.0)
        attempts.append({"control_weight": wks, "error": result.get("error")})
        if "error" not in result:
            result["control_weight"] = wks
            result["exact_level"] = _exact_level(P, peer_controller(result))
            del result["K"]
            rows["control.mixsyn"] = result
            break
    rows["peer_attempts"] = attempts
    return rows


def lss_problem(repeats: int) -> dict:
    """Section 4.5: W₁ at γ = 1.5 and W₂ = s/2000 (D₁₂ = C_gB_g/2000 needs no control weight)."""
    W1, W2 = lss_weights(1.5)
    P = augment(large_space_structure(), ws=W1, wt=W2)
    rows = _ours(P, P, P, repeats)
    result = run_peer("hinfsyn", {"P": P.ss, "nmeas": P.ny, "ncon": P.nu, "warm_up": True},
                      repeats)
    if "error" not in result:
        result["exact_level"] = _exact_level(P, peer_controller(result))
        del result["K"]
    rows["control.hinfsyn"] = result
    return rows


def independent_bisection(P: GeneralizedPlant, tol: float = 1e-6) -> float | None:
    """The optimal DGKF γ by bisection on slycot's SB10AD in suboptimal mode (job = 4).

    Independent of :mod:`cltr`'s Riccati code; each level is accepted only if
    SB10AD returns a controller whose closed loop, checked exactly, is below it.
    """
    from slycot import sb10ad

    def feasible(gamma: float) -> bool:
        try:
            out = sb10ad(P.n, P.nw + P.nu, P.nz + P.ny, P.nu, P.ny, gamma, P.ss.A, P.ss.B,
                         P.ss.C, P.ss.D, job=4)
        except Exception:
            return False
        K = ct.ss(out[1], out[2], out[3], out[4])
        closed = P.closed_loop(K)
        return not np.any(closed.poles().real >= 0) and hinf_norm(closed).norm < gamma

    low, high = 1e-3, 1.0
    while not feasible(high):
        if high > 1e8:
            return None
        low, high = high, 2.0 * high
    while feasible(low) and low > 1e-12:
        high, low = low, low / 2.0
    while high > low * (1.0 + tol):
        middle = float(np.sqrt(low * high))
        low, high = (low, middle) if feasible(middle) else (middle, high)
    return high


# ----------------------------------------------------------------------------- sizes

def _bare_solve_time(P: GeneralizedPlant, gamma: float, eps: float, repeats: int) -> float:
    """Median time of scipy's solve_continuous_are on (2.6.2-1) at (γ, ε), no verification."""
    A, B, Q, R = riccati_matrices(P, zhou_khargonekar_data(P, gamma), eps, np.eye(P.n))
    timing, _ = timed(lambda: sla.solve_continuous_are(A, B, Q, R), repeats)
    return timing["median"]


def _bare_dgkf_time(P: GeneralizedPlant, gamma: float, repeats: int) -> float:
    """Median time of the two scipy Riccati solves of DGKF (X∞ and Y∞) at γ."""
    B = np.hstack([P.B1, P.B2])
    D1 = np.hstack([P.D11, P.D12])
    R = D1.T @ D1 - sla.block_diag(gamma**2 * np.eye(P.nw), np.zeros((P.nu, P.nu)))
    C = np.vstack([P.C1, P.C2])
    D2 = np.vstack([P.D11, P.D21])
    Rt = D2 @ D2.T - sla.block_diag(gamma**2 * np.eye(P.nz), np.zeros((P.ny, P.ny)))

    def both() -> None:
        sla.solve_continuous_are(P.A, B, P.C1.T @ P.C1, R, s=P.C1.T @ D1)
        sla.solve_continuous_are(P.A.T, C.T, P.B1 @ P.B1.T, Rt, s=P.B1 @ D2.T)
    timing, _ = timed(both, repeats)
    return timing["median"]


def size_sweep(sizes: Sequence[int], log: Callable[[str], None]) -> list[dict]:
    """Time every method on :func:`random_mixed_sensitivity_plant` at each n, with the floor."""
    rows = []
    for n in sizes:
        repeats = 5 if n <= 32 else (2 if n <= 64 else 1)
        warm_up = n <= 64                  # a warm-up run of the large sizes would double them
        P = random_mixed_sensitivity_plant(n, seed=n)
        row: dict[str, object] = {"n": n, "states": P.n}
        for name, method in (("hinf_cltr", hinf_cltr), ("hinf_state_feedback", hinf_state_feedback),
                             ("hinf_dgkf", hinf_dgkf)):
            timing, design = timed(lambda m=method, p=P: m(p, tol=GAMMA_TOL), repeats, warm_up)
            row[name] = {"timing": timing, "gamma": design.gamma, "trials": _trials(design),
                         "gamma_lower": _gamma_lower(design)}
            if name == "hinf_state_feedback":
                eps = design.eps
        steps = row["hinf_state_feedback"]["trials"]
        row["bare_one_riccati"] = _bare_solve_time(P, row["hinf_state_feedback"]["gamma"], eps,
                                                   max(repeats, 3))
        row["floor_one_riccati"] = steps * row["bare_one_riccati"]
        row["floor_two_riccati"] = row["hinf_dgkf"]["trials"] * _bare_dgkf_time(
            P, row["hinf_dgkf"]["gamma"], max(repeats, 3))
        peer = run_peer("hinfsyn", {"P": P.ss, "nmeas": 1, "ncon": 1, "warm_up": warm_up},
                        repeats, timeout=PEER_TIMEOUT if n <= 64 else 30.0)
        if "error" not in peer:
            peer["exact_level"] = _exact_level(P, peer_controller(peer))
            del peer["K"]
        row["control.hinfsyn"] = peer
        rows.append(row)
        log(f"n = {n}: cltr {row['hinf_cltr']['timing']['median']:.3f} s, "
            f"dgkf {row['hinf_dgkf']['timing']['median']:.3f} s, "
            f"floor {row['floor_one_riccati']:.3f} s")
    return rows


def fitted_exponent(sizes: Sequence[int], times: Sequence[float]) -> float:
    """Slope of log t against log n over the sizes n ≥ 16 (least squares)."""
    sizes, times = np.asarray(sizes, dtype=float), np.asarray(times, dtype=float)
    keep = sizes >= 16
    return float(np.polyfit(np.log(sizes[keep]), np.log(times[keep]), 1)[0])


# ----------------------------------------------------------------------------- norms

def _weighted_plant(P: GeneralizedPlant) -> ct.StateSpace:
    """P₁₁ of a mixed-sensitivity plant: the weights stacked on the (stable) plant."""
    return ct.ss(P.A, P.B1, P.C1, P.D11)


def norm_comparison(repeats: int) -> list[dict]:
    """:func:`cltr.norms.hinf_norm` against control.linfnorm (AB13DD) and a 10⁴-point grid."""
    W1, W2 = hydraulic_weights(2.0)
    cases = {
        "hydraulic H∞/CLTR loop": hinf_cltr(augment(ct.ss(hydraulic_actuator()), ws=W1, wt=W2),
                                            tol=GAMMA_TOL).closed_loop,
        "LSS H∞/CLTR loop (gains 1e15)": hinf_cltr(
            augment(large_space_structure(), ws=lss_weights(1.5)[0], wt=lss_weights()[1]),
            tol=GAMMA_TOL).closed_loop,
        "lightly damped mode, ζ = 1e-4": ct.ss(ct.tf([1.0], [1.0, 2e-4, 1.0])),
        "random stable, n = 64": _weighted_plant(random_mixed_sensitivity_plant(64, 3)),
    }
    grid = np.logspace(-4, 6, 10_000)
    rows = []
    for name, system in cases.items():
        ours_time, ours = timed(lambda s=system: hinf_norm(s).norm, repeats)
        peer_time, peer = timed(lambda s=system: float(ct.linfnorm(s)[0]), repeats)
        grid_time, on_grid = timed(lambda s=system: float(singular_values(s, grid)[:, 0].max()),
                                   repeats)
        rows.append({"system": name, "states": system.nstates,
                     "cltr": {"timing": ours_time, "norm": ours},
                     "control.linfnorm": {"timing": peer_time, "norm": peer},
                     "grid": {"timing": grid_time, "norm": on_grid}})
    return rows


#: Orders of the random systems on which hinf_norm and AB13DD are timed.
NORM_SIZES = (4, 8, 16, 32, 64)


def random_stable_system(n: int, seed: int) -> ct.StateSpace:
    """A seeded random stable 2×2 system of order n with lightly damped modes (ζ ≥ 10⁻³)."""
    rng = np.random.default_rng(seed)
    pairs = n // 2
    frequencies = np.exp(rng.uniform(np.log(0.1), np.log(100.0), pairs))
    damping = np.exp(rng.uniform(np.log(1e-3), np.log(0.5), pairs))
    blocks = [np.array([[-z * w, w * np.sqrt(1 - z * z)], [-w * np.sqrt(1 - z * z), -z * w]])
              for w, z in zip(frequencies, damping, strict=True)]
    if n % 2:
        blocks.append(np.array([[-rng.uniform(0.1, 10.0)]]))
    A = sla.block_diag(*blocks)
    T = rng.standard_normal((n, n))                       # a non-normal realization
    A = np.linalg.solve(T, A @ T)
    return ct.ss(A, rng.standard_normal((n, 2)), rng.standard_normal((2, n)),
                 0.1 * rng.standard_normal((2, 2)))


def norm_sizes(repeats: int) -> list[dict]:
    """:func:`cltr.norms.hinf_norm` against AB13DD on :func:`random_stable_system` of each order."""
    rows = []
    for n in NORM_SIZES:
        system = random_stable_system(n, seed=n)
        ours_time, ours = timed(lambda s=system: hinf_norm(s).norm, repeats)
        peer_time, peer = timed(lambda s=system: float(ct.linfnorm(s)[0]), repeats)
        rows.append({"n": n, "cltr": {"timing": ours_time, "norm": ours},
                     "control.linfnorm": {"timing": peer_time, "norm": peer}})
    return rows


# ----------------------------------------------------------------------------- discrete

def discrete_routes(sizes: Sequence[int], repeats: int) -> list[dict]:
    """Direct discrete H∞ state feedback against the bilinear route: γ, time, Riccati accuracy.

    The discrete hydraulic problem of section 4.4, then ZOH (T = 0.05 s)
    discretizations of :func:`random_mixed_sensitivity_plant`.
    """
    problems = {"discrete hydraulic (section 4.4)": (discrete_hydraulic_plant(), 0.005)}
    for n in sizes:
        P = random_mixed_sensitivity_plant(n, seed=100 + n)
        problems[f"random, n = {n}"] = (GeneralizedPlant.from_statespace(
            ct.c2d(P.ss, 0.05, "zoh"), nw=P.nw, nu=P.nu, ny=P.ny), 0.025)
    rows = []
    for name, (Pz, alpha) in problems.items():
        row: dict[str, object] = {"problem": name, "states": Pz.n}
        for route, method, plant in (("direct", discrete_hinf_state_feedback, Pz),
                                     ("bilinear", hinf_state_feedback, bilinear_image(Pz, alpha))):
            timing, design = timed(lambda m=method, p=plant: m(p, tol=GAMMA_TOL), repeats)
            row[route] = {"timing": timing, **route_summary(design)}
        rows.append(row)
    return rows


# ----------------------------------------------------------------------------- the book

def book_timings(root: Path) -> dict:
    """Wall time of ``pytest`` and of a cold ``jupyter-book build`` into a fresh directory."""
    environment = {**os.environ, "MPLBACKEND": "Agg"}
    results = {}
    start = time.perf_counter()
    done = subprocess.run([sys.executable, "-m", "pytest", "-q"], cwd=root, env=environment,
                          capture_output=True, text=True)
    results["pytest"] = {"seconds": time.perf_counter() - start, "returncode": done.returncode,
                         "summary": done.stdout.strip().splitlines()[-1] if done.stdout else ""}
    # The console script beside this interpreter (a venv need not be activated).
    book = shutil.which("jupyter-book", path=str(Path(sys.executable).parent)) or "jupyter-book"
    with tempfile.TemporaryDirectory() as output:
        start = time.perf_counter()
        done = subprocess.run([book, "build", "book/", "--path-output", output],
                              cwd=root, env=environment, capture_output=True, text=True)
        results["jupyter_book_build"] = {"seconds": time.perf_counter() - start,
                                         "returncode": done.returncode}
    return results


def main(argv: Sequence[str] | None = None) -> int:
    """Run the benchmarks and write the JSON result."""
    parser = argparse.ArgumentParser(prog="python -m cltr.bench", description=__doc__.split(
        "\n\n")[0], formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--out", type=Path, default=data_dir() / "bench" / "results.json",
                        help="where to write the JSON result (default: %(default)s)")
    parser.add_argument("--quick", action="store_true",
                        help="sizes up to n = 64 only, no book timing")
    parser.add_argument("--no-book", action="store_true", help="skip the pytest/book timing")
    args = parser.parse_args(argv)
    started = time.perf_counter()

    def log(message: str) -> None:
        print(f"[{time.perf_counter() - started:6.1f} s] {message}", flush=True)

    results: dict[str, object] = {
        "machine": {"python": platform.python_version(), "numpy": np.__version__,
                    "scipy": scipy.__version__, "control": ct.__version__,
                    "cpus": os.cpu_count(), "platform": platform.platform(),
                    "blas_threads": os.environ.get("OPENBLAS_NUM_THREADS", "default")}}
    log("hydraulic actuator")
    results["hydraulic"] = hydraulic_problem(repeats=5)
    W1, W2 = hydraulic_weights(2.0)
    results["hydraulic"]["dgkf_independent_bisection"] = independent_bisection(
        augment(ct.ss(hydraulic_actuator()), ws=W1, wks=1e-3, wt=W2))
    hydraulic = augment(ct.ss(hydraulic_actuator()), ws=W1, wt=W2)
    loop = hinf_cltr(hydraulic, tol=GAMMA_TOL).closed_loop
    results["profiles"] = {
        "hinf_cltr, hydraulic": profile_breakdown(lambda: hinf_cltr(hydraulic, tol=GAMMA_TOL)),
        "hinf_norm, hydraulic H∞/CLTR loop": profile_breakdown(lambda: hinf_norm(loop), 20)}
    log("large space structure")
    results["lss"] = lss_problem(repeats=3)
    results["lss"]["dgkf_independent_bisection"] = independent_bisection(
        augment(large_space_structure(), ws=lss_weights(1.5)[0], wt=lss_weights()[1]))
    log("direct discrete state feedback against the bilinear route")
    results["discrete"] = discrete_routes((4, 16, 64), repeats=3)
    log("H∞ norms")
    results["norms"] = norm_comparison(repeats=3)
    results["norm_sizes"] = norm_sizes(repeats=5)
    sizes = [n for n in SIZES if not args.quick or n <= 64]
    results["sizes"] = size_sweep(sizes, log)
    for name in ("hinf_cltr", "hinf_state_feedback", "hinf_dgkf"):
        results.setdefault("exponents", {})[name] = fitted_exponent(
            sizes, [row[name]["timing"]["median"] for row in results["sizes"]])
    if not (args.quick or args.no_book):
        log("pytest and a cold book build")
        results["book"] = book_timings(Path(__file__).resolve().parents[2])
    results["total_seconds"] = time.perf_counter() - started
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(results, indent=1, default=float) + "\n")
    log(f"wrote {args.out}")
    return 0
