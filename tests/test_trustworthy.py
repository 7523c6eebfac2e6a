"""Issue 14's regressions: a solver failure is never a verdict, nothing wrong returns silently.

Each test is built from a reproducer of the issue: the distillation column whose
realization moved DGKF's γ 2–30×, the benign 2×2 plant refused outright, the
lightly damped pole that fooled ``hinf_norm_below``, the near-axis peaks that made
``hinf_norm`` under-report, the high-gain controllers ``minimal_realization``
destroyed, and the unit and realization changes that moved γ.
"""

from __future__ import annotations

from unittest import mock

import control as ct
import mpmath as mp
import numpy as np
import pytest
import scipy.linalg as sla
from hypothesis import given, settings
from hypothesis import strategies as st

from cltr import (
    CLTRError,
    GeneralizedPlant,
    InfeasibleGammaError,
    UndecidedGammaError,
    augment,
    hinf_cltr,
    hinf_dgkf,
    hinf_norm,
    hinf_state_feedback,
    lqg_ltr,
    solve_care,
    solve_dare,
)
from cltr.gamma_search import search_gamma
from cltr.lti import frequency_response
from cltr.norms import hinf_norm_below
from cltr.realization import minimal_realization
from cltr.riccati import RiccatiSolution, certified_stable, hamiltonian_spectrum, screen_care
from cltr.state_feedback import (
    EPSILONS,
    riccati_matrices,
    state_feedback_gain,
    zhou_khargonekar_data,
)
from cltr.thesis.plants import TWO_BY_TWO_H, two_by_two_example

TOL = 1e-4
S = ct.tf("s")
G0 = np.array([[87.8, -86.4], [108.2, -109.6]])


def distillation(realization: str, A: float) -> GeneralizedPlant:
    """The 2×2 distillation column G₀/(75s + 1) with W_S = (s/2 + .05)/(s + .05A), W_KS = 1."""
    I = np.eye(2)
    G = ct.ss(-I / 75, I / 75, G0, 0) if realization == "output" else ct.ss(-I / 75, G0 / 75, I, 0)
    return augment(G, ws=(S / 2 + 0.05) / (S + 0.05 * A), wks=1)


@pytest.mark.parametrize("A", [1e-2, 1e-3, 1e-4, 1e-5])
def test_distillation_gamma_does_not_depend_on_the_realization(A):
    # Reported: hinf_dgkf gave 9.31, 56.98, 4.00, 15.83 on the first realization, because
    # scipy's refusals ("eigenvalues too close to the imaginary axis") counted as proofs.
    designs = [hinf_dgkf(distillation(r, A), tol=TOL) for r in ("output", "input")]
    designs.append(hinf_cltr(distillation("output", A), tol=TOL))
    levels = [d.gamma for d in designs]
    # What each search proved holds for the others: every γ is achieved, and above every
    # proved lower bound. Near the optimum the DGKF central controller's norm equals γ to
    # about six digits, so some levels there are undecided: the spread measured is 2.5e-4.
    assert all(d.gamma >= other.gamma_lower for d in designs for other in designs)
    assert max(levels) / min(levels) - 1 <= 5e-4
    assert 1.74 < min(levels) and max(levels) < 1.76


def test_benign_plant_is_not_refused():
    # Reported: "no γ up to 1e12 is feasible" because ε = 1e-12 alone decided feasibility;
    # mixsyn with a 1e-3 control weight reaches 0.472.
    G = ct.ss([[-0.198734, -1.842786], [0.692267, -1.30703]],
              [[-0.92571, -0.618457], [2.242451, -0.829952]],
              [[-0.706027, -0.276582], [-1.022559, 1.190457]], np.zeros((2, 2)))
    ws = (0.422331 * S + 2.135929) / (S + 0.002136)
    wt = (S + 1.067964) / (0.01 * S + 21.35929)
    design = hinf_cltr(augment(G, ws=ws, wt=wt), tol=TOL)
    assert design.state_feedback.closed_loop_norm < design.gamma < 0.4721
    assert design.recovery == "perfect"           # T_c = T_cs, to round-off
    assert design.closed_loop_norm <= design.gamma * (1 + 1e-6)
    assert design.gamma_lower <= design.gamma
    with_weight = hinf_dgkf(augment(G, ws=ws, wks=1e-3, wt=wt), tol=TOL)
    assert abs(with_weight.gamma / design.gamma - 1) < 1e-3


def test_dgkf_at_a_huge_level_is_not_refused():
    # Reported: "Matrix r is numerically singular" at γ = 1e8 on a plant whose optimum is 0.73.
    P = GeneralizedPlant(A=[[-1.0]], B1=[[1.0, 0.0]], B2=[[1.0]], C1=[[1.0], [0.0]],
                         D12=[[0.0], [1.0]], C2=[[1.0]], D21=[[0.0, 1.0]])
    for level in (1e8, 1e12):
        assert hinf_dgkf(P, gamma=level).closed_loop_norm < 1.0


def test_norm_below_sees_past_a_lightly_damped_pole():
    # Reported: "not below" at every level once a pole's damping is below about 1e-6.
    G = ct.ss([[-1, 0, 0], [0, -1e-7, 1], [0, -1, -1e-7]], [[1], [1e-4], [0]],
              [[1, 1e-4, 0]], [[0]])
    assert hinf_norm_below(G, 100.0) and hinf_norm_below(G, 1.01)
    assert not hinf_norm_below(G, 0.99)


def resonant_system(seed: int, modes: int = 4):
    """A random similarity of lightly damped modes (ζ from 10⁻⁷), peaks up to about 10⁹."""
    rng = np.random.default_rng(seed)
    blocks = []
    for _ in range(modes):
        w, zeta = 10 ** rng.uniform(-1, 2), 10 ** rng.uniform(-7, -2)
        blocks.append((-zeta * w, w))
    A = np.zeros((2 * modes, 2 * modes))
    for k, (a, w) in enumerate(blocks):
        A[2 * k:2 * k + 2, 2 * k:2 * k + 2] = [[a, w], [-w, a]]
    T = rng.standard_normal(A.shape)
    return (T @ A @ np.linalg.inv(T), rng.standard_normal((2 * modes, 2)),
            rng.standard_normal((2, 2 * modes)), blocks)


def slow_exact_norm(A, B, C, blocks) -> float:
    """σ̄ in 40-digit arithmetic, maximized by golden sections over each resonance.

    Slow and independent of the Hamiltonian iteration: the reference the bound is
    tested against (the peak of a mode of damping ζ lies within 10|Re λ| of |Im λ|).
    """
    mp.mp.dps = 40
    n = A.shape[0]
    Bm, Cm = mp.matrix(B.tolist()), mp.matrix(C.tolist())

    def sigma(w):
        M = mp.matrix(n, n)
        for i in range(n):
            for j in range(n):
                M[i, j] = (1j * w if i == j else 0) - mp.mpf(A[i, j])
        X = mp.matrix(n, B.shape[1])
        for k in range(B.shape[1]):
            column = mp.lu_solve(M, Bm[:, k])
            for i in range(n):
                X[i, k] = column[i]
        G = Cm * X
        return mp.sqrt(max(mp.re(e) for e in mp.eig(G.H * G)[0]))

    best = mp.mpf(0)
    ratio = (mp.sqrt(5) - 1) / 2
    for a, w in blocks:
        low, high = mp.mpf(w) - 10 * abs(a), mp.mpf(w) + 10 * abs(a)
        c, d = high - ratio * (high - low), low + ratio * (high - low)
        fc, fd = sigma(c), sigma(d)
        for _ in range(50):
            if fc > fd:
                high, d, fd = d, c, fc
                c = high - ratio * (high - low)
                fc = sigma(c)
            else:
                low, c, fc = c, d, fd
                d = low + ratio * (high - low)
                fd = sigma(d)
        best = max(best, fc, fd)
    return float(best)


@pytest.mark.parametrize("seed", [0, 6])
def test_hinf_norm_keeps_its_bound_on_sharp_high_peaks(seed):
    # Reported: a 10.4 % under-report on a 50-state system with poles near the axis.
    A, B, C, blocks = resonant_system(seed)
    reference = slow_exact_norm(A, B, C, blocks)
    tol = 1e-10
    computed = hinf_norm(ct.ss(A, B, C, np.zeros((2, 2))), tol=tol).norm
    # σ̄ itself is evaluated in double precision, with a relative error of about
    # u/ζ = 2e-9 at ζ = 1e-7: the bound holds up to that evaluation error.
    assert computed >= reference / (1 + 2 * tol) * (1 - 1e-7)
    assert reference > 1e5                         # the systems do have sharp, high peaks


def test_minimal_realization_never_destroys_a_high_gain_controller():
    # Reported: a 1.8e12-gain controller came back with 0 states; LQG/LTR at q ≥ 1e6 lost two.
    G = two_by_two_example()
    omega = np.logspace(-3, 4, 100)
    for q in (1e6, 1e10):
        K = lqg_ltr(G, TWO_BY_TWO_H, 0.01, q=q).controller
        for scaled in (K, ct.similarity_transform(K, np.diag([1e-6, 1.0, 1e6, 1.0]))):
            reduced = minimal_realization(scaled)
            assert reduced.nstates == 4
            R1, R2 = frequency_response(scaled, omega), frequency_response(reduced, omega)
            assert np.max(np.linalg.norm(R1 - R2, axis=(1, 2))
                          / np.linalg.norm(R1, axis=(1, 2))) <= 1e-6
    assert np.abs(ct.similarity_transform(K, np.diag([1e-6, 1.0, 1e6, 1.0])).B).max() > 1e12


def test_minimal_realization_still_removes_what_is_not_there():
    G = ct.ss([[-1.0, 0.0], [0.0, -2.0]], [[1.0], [0.0]], [[1.0, 1e12]], [[0.0]])
    assert minimal_realization(G).nstates == 1


def test_a_certified_stable_matrix_excludes_the_axis():
    # Reported: solve_care on a Hamiltonian with eigenvalues at ±j reported stabilizing=True.
    assert not certified_stable([[0.0, 1.0], [-1.0, 0.0]])
    assert certified_stable([[-1e-6, 0.0], [0.0, -2.0]])
    spectrum = hamiltonian_spectrum([[-1.0]], [[1.0]], [[1.0]], [[-0.5]])
    assert spectrum.on_axis.size == 2 and spectrum.stable == 0


def test_care_fallback_solves_what_scipy_refuses():
    # The filter equation Y (2.5.5.2-2) of the distillation column, normalized (D₂₁ = [0 I]),
    # at γ = 4: its solution is Y = 0, where scipy's relative symmetry test fails.
    I, Z = np.eye(2), np.zeros((2, 2))
    A = np.block([[-I / 75, Z], [-G0, -5e-4 * I]])
    B1 = np.vstack([Z, I])
    C1 = np.block([[G0 / 2, -0.04975 * I], [Z, Z]])
    C2 = np.hstack([-G0, Z])
    Ddot1 = np.vstack([-0.5 * I, Z, I])
    gamma = 4.0
    R = Ddot1 @ Ddot1.T - np.diag(np.r_[np.full(4, gamma**2), np.zeros(2)])
    arguments = (A.T, np.vstack([C1, C2]).T, B1 @ B1.T, R, B1 @ Ddot1.T)
    # Whether scipy refuses this equation depends on the BLAS kernel (it does with
    # Sandybridge and Prescott, not with Haswell or Zen): the refusal is forced.
    refusal = np.linalg.LinAlgError("the eigenvalues are too close to the imaginary axis")
    with mock.patch.object(sla, "solve_continuous_are", side_effect=refusal) as refused:
        result = solve_care(*arguments, require="psd")
    assert refused.called
    assert result.stabilizing and result.relative_residual < 1e-8
    assert np.abs(result.X).max() < 1e-8


def test_dare_fallback_solves_what_scipy_refuses():
    # scipy's solve_discrete_are raised "Reordering failed" at one ρ of the delayed
    # loop-shaping page on one CPU; the refusal is forced here on a resonant plant.
    rng = np.random.default_rng(3)
    A = np.array([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [0.9, -1.2, 1.1]])
    B = rng.normal(size=(3, 2))
    Q, R = np.eye(3), np.diag([1.0, 1e-3])
    expected = sla.solve_discrete_are(A, B, Q, R)
    refusal = ValueError("Reordering failed in ?tgsen")
    with mock.patch.object(sla, "solve_discrete_are", side_effect=refusal) as refused:
        result = solve_dare(A, B, Q, R)
    assert refused.called and result.stabilizing
    assert result.relative_residual < 1e-12
    assert np.linalg.norm(result.X - expected) <= 1e-10 * np.linalg.norm(expected)


def test_search_concludes_only_from_proofs():
    def attempt(gamma):
        if gamma < 1.0:
            raise InfeasibleGammaError("proved")
        if gamma < 2.0:
            raise UndecidedGammaError("solver failure")
        return gamma
    search = search_gamma(attempt, lower=0.0, tol=1e-6, start=8.0)
    assert abs(search.gamma - 2.0) < 1e-5
    assert {t.outcome for t in search.trials} == {"feasible", "infeasible", "undecided"}
    # Undecided levels in [1, 2) moved the bisection up but proved nothing:
    assert search.gamma_lower == max(t.gamma for t in search.trials if t.outcome == "infeasible")
    assert search.gamma_lower < 1.0

    def never(gamma):
        raise UndecidedGammaError("solver failure")
    with pytest.raises(UndecidedGammaError, match="undecided") as info:
        search_gamma(never, lower=0.5, tol=1e-3)
    assert info.value.gamma_lower == 0.5


def test_screened_levels_are_proved_at_the_end():
    """A screening attempt reports failures as undecided; prove() certifies the low end."""
    def screen(gamma):
        if gamma < 2.0:
            raise UndecidedGammaError("screened, not certified")
        return gamma

    def prove(gamma):
        if gamma < 2.0:
            raise InfeasibleGammaError("proved")
        return gamma
    search = search_gamma(screen, lower=0.0, tol=1e-6, prove=prove)
    assert abs(search.gamma - 2.0) < 2e-6
    last = search.trials[-1]
    assert last.outcome == "infeasible" and last.reason.startswith("full test")
    assert search.gamma_lower == last.gamma > 2.0 / (1 + 2e-6)
    # Without prove() nothing is proved: the bound stays the a-priori one.
    assert search_gamma(screen, lower=0.0, tol=1e-6).gamma_lower == 0.0


def test_prove_that_finds_a_level_feasible_resumes_the_search():
    def screen(gamma):
        if gamma < 2.0:
            raise UndecidedGammaError("screened, wrongly")
        return gamma

    def prove(gamma):
        if gamma < 1.5:
            raise InfeasibleGammaError("proved")
        return gamma
    search = search_gamma(screen, lower=0.0, tol=1e-4, prove=prove)
    assert search.gamma < 2.0 and search.gamma_lower <= search.gamma


MIXED = augment(ct.ss(ct.tf([9000.0], [1.0, 30.0, 700.0, 1000.0])), ws=ct.tf([1.0], [1.0, 0.01]),
                wks=0.1, wt=ct.tf([1.0, 1.0], [0.01, 100.0]))
BASE = {"hinf_dgkf": hinf_dgkf(MIXED, tol=TOL), "hinf_cltr": hinf_cltr(MIXED, tol=TOL)}


def transformed(P: GeneralizedPlant, T: np.ndarray, sz: float, sw: float, su: float, sy: float
                ) -> GeneralizedPlant:
    Ti = np.linalg.inv(T)
    return GeneralizedPlant(
        A=Ti @ P.A @ T, B1=Ti @ P.B1 * sw, B2=Ti @ P.B2 * su, C1=sz * P.C1 @ T,
        D11=sz * P.D11 * sw, D12=sz * P.D12 * su, C2=sy * P.C2 @ T, D21=sy * P.D21 * sw,
        D22=sy * P.D22 * su)


@settings(max_examples=6, deadline=None)
@given(states=st.lists(st.integers(-8, 8), min_size=5, max_size=5),
       scales=st.lists(st.integers(-8, 8), min_size=4, max_size=4),
       method=st.sampled_from(["hinf_dgkf", "hinf_cltr"]))
def test_gamma_does_not_depend_on_units(states, scales, method):
    # Reported: diag(1e8, 1, 1, 1e-8) moved the state-feedback γ from 0.433 to 4.96, z scaled
    # by 1e±8 was refused, and DGKF with z scaled by 1e-8 returned 3.4× the optimum.
    sz, sw, su, sy = (10.0 ** k for k in scales)
    P = transformed(MIXED, np.diag(10.0 ** np.array(states, dtype=float)), sz, sw, su, sy)
    design = {"hinf_dgkf": hinf_dgkf, "hinf_cltr": hinf_cltr}[method](P, tol=TOL)
    assert abs(design.gamma / (sz * sw) / BASE[method].gamma - 1) <= 2 * TOL
    assert design.closed_loop_norm < design.gamma


@settings(max_examples=4, deadline=None)
@given(seed=st.integers(0, 10_000), log_condition=st.floats(0.0, 6.0),
       method=st.sampled_from(["hinf_dgkf", "hinf_cltr"]))
def test_gamma_under_a_similarity_agrees_to_what_was_proved(seed, log_condition, method):
    # A non-diagonal similarity of condition up to 1e6 cannot be undone by balancing: near
    # the optimum some levels become undecided. What is claimed must still hold: each
    # design's γ is achieved, and lies above the other's proved lower bound.
    rng = np.random.default_rng(seed)
    Q, _ = np.linalg.qr(rng.standard_normal((MIXED.n, MIXED.n)))
    T = Q @ np.diag(np.logspace(0.0, log_condition, MIXED.n))
    design = {"hinf_dgkf": hinf_dgkf, "hinf_cltr": hinf_cltr}[method](
        transformed(MIXED, T, 1.0, 1.0, 1.0, 1.0), tol=TOL)
    base = BASE[method]
    assert design.closed_loop_norm < design.gamma
    assert design.gamma >= base.gamma_lower and base.gamma >= design.gamma_lower
    assert abs(design.gamma / base.gamma - 1) <= 1e-2


def test_w_to_z_takes_the_period_that_alpha_fixes():
    # Reported: w_to_z(Gw, alpha) returned dt=True, not the sampling period 2α.
    from cltr import w_to_z
    assert w_to_z(ct.tf([1.0], [1.0, 1.0]), 0.05).dt == pytest.approx(0.1)
    assert w_to_z(ct.tf([1.0], [1.0, 1.0]), 0.05, 0.2).dt == pytest.approx(0.2)


@pytest.mark.parametrize("exponents", [(6, -6), (-8, 8)])
def test_discrete_state_feedback_does_not_depend_on_units(exponents):
    # The direct discrete design had no balancing: states scaled by 10^±6 left every level
    # undecided (the bilinear map of the norm saw a "pole at z = −1" in cond(I + A)).
    from cltr import discrete_hinf_state_feedback
    from cltr.thesis.chapter5 import discrete_hydraulic_plant
    P = discrete_hydraulic_plant()
    t = np.logspace(*exponents, P.n)
    Q = GeneralizedPlant(A=P.A * t[None, :] / t[:, None], B1=1e3 * P.B1 / t[:, None],
                         B2=P.B2 / t[:, None], C1=P.C1 * t[None, :], D11=1e3 * P.D11,
                         D12=P.D12, dt=P.dt)
    base, scaled = discrete_hinf_state_feedback(P), discrete_hinf_state_feedback(Q)
    assert abs(scaled.gamma / 1e3 / base.gamma - 1) <= 2 * TOL
    assert scaled.closed_loop_norm < scaled.gamma and scaled.gamma_lower <= scaled.gamma


def test_returned_designs_are_verified_not_screened():
    """Screenings only steer the search: what a synthesis returns is solved and verified in full."""
    cltr_design, dgkf_design = BASE["hinf_cltr"], BASE["hinf_dgkf"]
    for X in (cltr_design.state_feedback.X, dgkf_design.X, dgkf_design.Y):
        assert isinstance(X, RiccatiSolution) and X.relative_residual < 1e-8
    assert cltr_design.state_feedback.closed_loop_norm < cltr_design.state_feedback.gamma
    assert dgkf_design.closed_loop_norm < dgkf_design.gamma
    # The bracket's lower end is proved by a full test, not by a screening.
    last_proof = max((t for t in dgkf_design.trials if t.outcome == "infeasible"),
                     key=lambda t: t.gamma)
    assert dgkf_design.gamma_lower == last_proof.gamma
    assert dgkf_design.gamma / dgkf_design.gamma_lower - 1 < 10 * TOL


@given(seed=st.integers(0, 10_000))
@settings(max_examples=25, deadline=None)
def test_screening_agrees_with_the_verified_solver(seed):
    """Where both return a solution, the Hamiltonian Schur form's X is scipy's refined X."""
    rng = np.random.default_rng(seed)
    n, m = int(rng.integers(1, 7)), int(rng.integers(1, 3))
    A = rng.standard_normal((n, n))
    B = rng.standard_normal((n, m))
    C = rng.standard_normal((n, n))
    Q = C @ C.T + 1e-3 * np.eye(n)
    screened = screen_care(A, B, Q, np.eye(m))
    verified = solve_care(A, B, Q, np.eye(m))
    assert screened is not None and screened.stable
    scale = max(float(np.linalg.norm(verified.X, 2)), 1.0)
    assert np.linalg.norm(screened.X - verified.X, 2) <= 1e-7 * scale
    assert screened.definiteness == verified.definiteness


def test_final_epsilon_is_the_largest_of_the_grid_that_works():
    """The galloping ε scan picks what the thesis's top-down scan (step (4)) picks."""
    P = MIXED
    level = 1.05 * BASE["hinf_cltr"].state_feedback.gamma
    design = hinf_state_feedback(P, level)
    largest = next(eps for eps in EPSILONS if _works(P, level, eps))
    assert design.eps == largest


def _works(P: GeneralizedPlant, level: float, eps: float) -> bool:
    """Step (4) by hand, at one ε: (2.6.2-1) has a verified X ≥ 0 whose gain achieves the level."""
    scaled, scaling = P.solving_form(True)
    plant, unit = scaling.level_problem(scaled, level)
    data = zhou_khargonekar_data(plant, unit)
    try:
        X = solve_care(*riccati_matrices(plant, data, eps, np.eye(P.n)), require="psd",
                       certify_stability=False)
    except CLTRError:
        return False
    Kc = scaling.state_gain(state_feedback_gain(data, eps, X.X))
    closed = P.state_feedback_closed_loop(Kc)
    return bool(np.all(closed.poles().real < 0)) and hinf_norm(closed).norm < level


def _w_plane_plant_with_tiny_balanced_d12() -> GeneralizedPlant:
    """A w-plane plant (sampled, lightly damped) whose balanced D12 is ~1e-7 at unit level.

    Found by the chapter-5 comparison of the direct discrete design with the w-plane route:
    in balanced units a certificate at ε = 1e-12 refused γ = 3 (feasible: ‖T_cs‖∞ = 2.40 in
    the plant's units), and above γ ≈ 50 every level was undecided.
    """
    from cltr.bench import random_stable_system
    from cltr.thesis.chapter5 import bilinear_image

    T = 0.05
    Gz = ct.c2d(random_stable_system(2, 4)[0, 0], T)
    Pz = augment(Gz, ws=ct.c2d(ct.tf([0.5, 1.0], [1.0, 1e-3]), T, "tustin"), wks=0.1)
    return bilinear_image(Pz, T / 2)


def test_full_rank_d12_is_decided_at_eps_zero_in_any_units():
    P = _w_plane_plant_with_tiny_balanced_d12()
    balanced = hinf_state_feedback(P, 3.0)                   # once refused with a "proof"
    assert balanced.closed_loop_norm < 3.0
    plain = hinf_state_feedback(P, tol=1e-4, balance=False)
    searched = hinf_state_feedback(P, tol=1e-4)
    assert searched.gamma_lower <= plain.gamma and plain.gamma_lower <= searched.gamma
    assert searched.gamma == pytest.approx(plain.gamma, rel=3e-4)
    assert searched.gamma <= searched.gamma_lower * (1 + 1e-4) ** 3     # the bracket closed


def test_a_retry_never_discards_a_verified_design():
    from dataclasses import dataclass

    from cltr.gamma_search import retried

    @dataclass(frozen=True)
    class Found:
        gamma: float
        gamma_lower: float
        trials: tuple = ()

    def second() -> Found:
        raise InfeasibleGammaError("plant units: every level refused")

    first = Found(gamma=2.0, gamma_lower=0.5)              # an open bracket: retried
    calls = iter([first, Found(gamma=1.5, gamma_lower=1.4999)])
    merged = retried(lambda: next(calls), lambda: None, 1e-4)
    assert (merged.gamma, merged.gamma_lower) == (1.5, 1.4999)
    outcomes = iter([first])

    def run() -> Found:
        try:
            return next(outcomes)
        except StopIteration:
            return second()

    assert retried(run, lambda: None, 1e-4) is first


def test_a_stable_loop_with_gains_of_1e16_is_not_refused():
    """The large space structure at W₁ scale 1.84817 reaches ‖K_c‖ ≈ 10¹⁶ near the optimum.

    The 2n × 2n loop matrix's computed eigenvalues then put a pole at +1.16 and the loop
    was refused as unstable; by the separation principle its poles are those of
    A − B₂K_c and A − K_fC₂, and the loop is stable. Its level is ‖T_cs‖∞, exactly.
    """
    from cltr.thesis.large_space_structure import lss_plant

    plant = lss_plant(1.8481651186172507)
    design = hinf_cltr(plant, tol=1e-4, balance=False)
    assert np.linalg.norm(design.Kc, 2) > 1e15
    assert design.recovery_error == 0.0
    for matrix in (plant.A - plant.B2 @ design.Kc, plant.A - design.Kf @ plant.C2):
        assert np.linalg.eigvals(matrix).real.max() < 0
    assert design.closed_loop_norm == pytest.approx(
        hinf_norm(plant.state_feedback_closed_loop(design.Kc)).norm, rel=1e-12)
    assert design.closed_loop_norm < design.gamma
