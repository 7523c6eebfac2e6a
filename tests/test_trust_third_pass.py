"""Issue 25 (trust, third pass): bounds that bound, and certificates that stand clear of round-off.

Each test is built from the issue's reproducer.
"""

from __future__ import annotations

import warnings

import control as ct
import numpy as np
import pytest

import cltr
from cltr.bench.sweep import compleib_plants
from cltr.norms import hinf_norm
from cltr.riccati import solve_care

PLANTS = dict(compleib_plants())


def quietly(function, *args, **kwargs):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", cltr.CLTRWarning)
        return function(*args, **kwargs)


def reached(P, design) -> float:
    return hinf_norm(P.state_feedback_closed_loop(design.Kc)).norm


def test_a_lower_bound_never_exceeds_the_level_its_own_gain_reaches():
    """COMPleib DLR1 (D12 = I): γ_lower was 6.0e-8 while K_c reached 8.8e-16.

    A − B2 D12⁻¹ C1 is stable, so K_c = D12⁻¹C1 zeroes T_cs: the optimum is 0. The
    difference C_Hᵀ(I − E_HΞ_HE_Hᵀ)C_H left 10⁻¹⁶ of noise where 0 belongs, which a
    Hamiltonian with a 10¹³ quadratic term put on the imaginary axis.
    """
    P = PLANTS["COMPleib DLR1"]
    design = hinf_state_feedback_quiet(P)
    assert design.regularized_gamma_lower is None              # D12 has full column rank
    assert design.gamma_lower <= reached(P, design) <= design.gamma


def hinf_state_feedback_quiet(P, **kwargs):
    return quietly(cltr.hinf_state_feedback, P, tol=1e-4, **kwargs)


@pytest.mark.parametrize("name", ["COMPleib UWV", "COMPleib AC1"])
def test_a_singular_problem_names_its_bracket_regularized(name):
    """UWV, AC1 (singular D12): the bracket bounds the ε-family, not the problem posed."""
    P = PLANTS[name]
    design = hinf_state_feedback_quiet(P)
    assert design.regularized_gamma_lower is not None
    assert design.gamma_lower == pytest.approx(np.linalg.norm(P.D11, 2) if P.D11.size else 0.0)
    assert design.gamma_lower <= reached(P, design)
    text = design.summary()
    assert "ε-regularized family" in text and "proved bracket" not in text
    assert "the level reached is the result" in text


def _delay_plant():
    s = ct.tf("s")
    num, den = ct.pade(0.5, 3)
    return 3 * ct.tf(num, den) / (2 * s + 1), (s / 2 + 0.5) / (s + 0.5e-4)


def test_dgkf_gives_no_false_infeasibility_proof():
    """Issue 25's G = 3·pade(0.5 s, 3)/(2s + 1): DGKF "proved" 0.6996 infeasible.

    Its own controller reached 0.6894, and mixsyn and hinf_cltr reach 0.652. The
    "proof" was Y (positive semidefinite by construction) with a smallest eigenvalue
    of −3.3e-13 against an estimated forward error of 2.8e-49.
    """
    G, ws = _delay_plant()
    brackets = []
    for balance in (True, False):
        design = quietly(cltr.mixed_sensitivity, G, ws=ws, wks=0.1, method="dgkf",
                         balance=balance)
        assert design.gamma_lower <= design.closed_loop_norm <= design.gamma
        assert design.gamma_lower <= 0.65200
        for trial in design.trials:
            if trial.outcome == "infeasible":
                assert trial.gamma <= design.closed_loop_norm
        brackets.append((design.gamma_lower, design.gamma))
    (low_a, high_a), (low_b, high_b) = brackets
    assert low_a <= high_b and low_b <= high_a                  # the two brackets overlap


def test_forward_error_is_never_below_round_off_of_the_data():
    """X = 0 exactly, with data that cancel (Q − SR⁻¹Sᵀ = 0, a filter with D21 square).

    The last Newton correction was 10⁻⁴⁸ here; the error estimate must reflect the
    rounding of the data instead, and a −10⁻¹³ eigenvalue must not be a certificate.
    """
    rng = np.random.default_rng(7)
    n = 4
    A = -np.eye(n) - 0.3 * rng.standard_normal((n, n))
    B1 = rng.standard_normal((n, 2))
    D21 = rng.standard_normal((2, 2))
    C2 = rng.standard_normal((2, n))
    X = solve_care(A.T, C2.T, B1 @ B1.T,
                   D21 @ D21.T, B1 @ D21.T, require="psd")
    data_size = np.linalg.norm(B1 @ B1.T, 2)
    assert X.forward_error >= np.finfo(float).eps * data_size
    assert X.definiteness in ("positive semidefinite", "positive definite")


def test_reconciled_demotes_contradicted_certificates():
    from cltr.gamma_search import GammaSearch, GammaTrial, reconciled

    search = GammaSearch(1.0, None, (GammaTrial(0.4, "infeasible", "a"),
                                     GammaTrial(0.8, "infeasible", "b"),
                                     GammaTrial(1.0, "feasible", "c")), lower=0.1,
                         gamma_lower=0.8)
    fixed = reconciled(search, achieved=0.6)
    assert fixed.gamma_lower == 0.4
    assert [t.outcome for t in fixed.trials] == ["infeasible", "undecided", "feasible"]
    assert "contradicted" in fixed.trials[1].reason


def test_sampled_data_functions_refuse_what_they_cannot_answer():
    """Item 5: an unstable sampled loop had a gain of 0.19, harmonics=-1 one of 0.0."""
    from cltr.sampled_data import prewarped_weight, sampled_data_gain

    G, ws = ct.tf([1.0], [1.0, 1.0]), ct.tf([1.0], [1.0, 0.1])
    with pytest.raises(cltr.UnstableSystemError, match="sampled loop is not stable"):
        sampled_data_gain(G, ct.ss(ct.tf([-3.0], [1.0], 0.1)), ws=ws)
    with pytest.raises(cltr.ParameterError, match="harmonics must be an integer"):
        sampled_data_gain(G, ct.ss(ct.tf([2.0], [1.0], 0.1)), ws=ws, harmonics=-1)
    with pytest.raises(cltr.TimeDomainError):
        prewarped_weight(ct.tf([1.0], [1.0, -0.5], 0.1), 0.1, 1.0)    # a discrete weight


def _time_scaled(P, a):
    """The same problem with time in units 1/a: A, B₁, B₂ times a (‖T_zw‖∞ unchanged)."""
    return cltr.GeneralizedPlant(A=P.A * a, B1=P.B1 * a, B2=P.B2 * a, C1=P.C1, D11=P.D11,
                                 D12=P.D12, C2=P.C2, D21=P.D21, D22=P.D22)


@pytest.mark.parametrize("scale", [1e-8, 1e8])
def test_dgkf_does_not_depend_on_time_units(scale):
    """Item 7: with time scaled by 1e-8 a zero at −3.3e-8 ± 3.0e-8j counted as "on the
    axis", and a weight pole at −5e-13 as on the boundary; the exact check's failures
    then became a "proved" lower end above the optimum."""
    G, ws = _delay_plant()
    P = cltr.augment(G, ws=ws, wks=0.1)
    reference = quietly(cltr.hinf_dgkf, P)
    scaled = quietly(cltr.hinf_dgkf, _time_scaled(P, scale))
    assert scaled.gamma_lower <= reference.gamma and reference.gamma_lower <= scaled.gamma
    assert scaled.gamma_lower <= scaled.closed_loop_norm <= scaled.gamma


def test_a_similarity_of_condition_1e6_leaves_the_brackets_consistent():
    G, ws = _delay_plant()
    P = cltr.augment(G, ws=ws, wks=0.1)
    t = 10.0 ** np.random.default_rng(0).uniform(-3, 3, P.n)
    S = cltr.GeneralizedPlant(A=P.A * t[None, :] / t[:, None], B1=P.B1 / t[:, None],
                              B2=P.B2 / t[:, None], C1=P.C1 * t[None, :], D11=P.D11,
                              D12=P.D12, C2=P.C2 * t[None, :], D21=P.D21, D22=P.D22)
    for method in (cltr.hinf_dgkf, cltr.hinf_state_feedback):
        a, b = quietly(method, P), quietly(method, S)
        assert a.gamma_lower <= b.gamma and b.gamma_lower <= a.gamma, method.__name__
        assert b.gamma == pytest.approx(a.gamma, rel=1e-3)


def _mp_closed_loop_peak(P, K, omegas):
    """max σ̄ of T_zw(jω) over ``omegas``, closed in 40 digits on P's and K's realizations."""
    import mpmath as mp

    mp.mp.dps = 40

    def response(system, omega):
        A, B, C, D = (mp.matrix(np.asarray(m).tolist()) if np.asarray(m).size else None
                      for m in (system.A, system.B, system.C, system.D))
        if A is None:
            return D
        M = mp.mpc(0, omega) * mp.eye(A.rows) - A
        solved = mp.matrix(A.rows, B.cols)
        for j in range(B.cols):
            column = mp.lu_solve(M, B[:, j])
            for i in range(A.rows):
                solved[i, j] = column[i]
        return C * solved + D

    def solve(L, R):
        out = mp.matrix(L.rows, R.cols)
        for j in range(R.cols):
            column = mp.lu_solve(L, R[:, j])
            for i in range(L.rows):
                out[i, j] = column[i]
        return out

    best = 0.0
    for omega in omegas:
        Pw, Kw = response(P.ss, omega), response(K, omega)
        z, w = P.nz, P.nw
        P11, P12 = Pw[:z, :w], Pw[:z, w:]
        P21, P22 = Pw[z:, :w], Pw[z:, w:]
        T = P11 + P12 * Kw * solve(mp.eye(P.ny) - P22 * Kw, P21)
        best = max(best, float(max(mp.svd_c(T, compute_uv=False))))
    return best


def test_the_reported_level_bounds_what_the_controller_reaches_in_40_digits():
    """Item 4: G = 1e-12/(s² + 2e-6 s + 1e-12), gains of 1e11–1e14: the level reached was
    reported below what the controller does, measured in 40 digits from P and K."""
    s = ct.tf("s")
    G = 1e-12 / (s**2 + 2e-6 * s + 1e-12)
    ws, wt = 1 / (s + 0.01), (s + 1) / (0.01 * s + 10)
    design = quietly(cltr.mixed_sensitivity, G, ws=ws, wt=wt)
    P = cltr.augment(G, ws=ws, wt=wt)
    peak = _mp_closed_loop_peak(P, design.controller, np.geomspace(1e-9, 1e3, 61))
    assert peak <= design.gamma                        # γ bounds what K does
    if abs(peak - design.closed_loop_norm) > 1e-6 * peak:   # and an inexact level says so
        notes = [n for n in design.warnings if n.startswith("UncertainLevelWarning")]
        assert notes and "is above both" in notes[0]
        spread = float(notes[0].split("known to ")[1].split(" only")[0])
        assert abs(peak - design.closed_loop_norm) <= spread * peak


def test_a_rank_deficient_d12_dwarfed_by_its_eps_term_is_still_designed():
    """COMPleib AC9 (D₁₂ of rank 1 with four inputs) raised numpy's LinAlgError.

    In balanced units Ξ_H is about 10⁻¹⁰ and ΦᵀΦ/ε up to 10¹², so M = Ξ_H + ΦᵀΦ/ε has
    a condition of 10²², and inverting it lost Ξ_H's part (numpy: "Singular matrix").
    M⁻¹ is now formed in closed form.
    """
    P = PLANTS["COMPleib AC9"]
    design = hinf_state_feedback_quiet(P)
    assert design.regularized_gamma_lower is not None
    assert design.gamma_lower <= reached(P, design) <= design.gamma


@pytest.mark.parametrize("seed", range(4))
def test_the_closed_form_of_m_inverse_is_the_inverse_of_m(seed):
    """R of (2.6.2-1) holds M⁻¹ = Ξ_H⁺ + εΦᵀΦ; where M is well conditioned, it is inv(M)."""
    from cltr.state_feedback import riccati_matrices, zhou_khargonekar_data

    rng = np.random.default_rng(seed)
    n, nu, nz = 3, 3, 4
    D12 = rng.standard_normal((nz, 1)) @ rng.standard_normal((1, nu))     # rank 1
    P = cltr.GeneralizedPlant(A=-np.eye(n), B1=rng.standard_normal((n, 2)),
                              B2=rng.standard_normal((n, nu)), C1=rng.standard_normal((nz, n)),
                              D11=0.1 * rng.standard_normal((nz, 2)), D12=D12)
    data = zhou_khargonekar_data(P, 5.0)
    for eps in (1.0, 1e-2):
        M = data.Xi + data.Phi.T @ data.Phi / eps
        R = riccati_matrices(P, data, eps, np.eye(n))[3]
        assert np.allclose(R[2:, 2:], np.linalg.inv(M), rtol=1e-12, atol=1e-12)


@pytest.mark.parametrize("name", ["COMPleib AC1", "COMPleib ROC5"])
def test_the_eps_family_is_searched_for_the_lowest_level_reached(name):
    """Singular D₁₂: the level reached is the result, so the ε grid can be searched for it.

    At the same γ, ``eps_choice="lowest level"`` returns the grid's ε whose exact
    ‖T_cs‖∞ is least, never above step (4)'s largest ε (AC1: 1.0e-14 → 1.1e-15,
    ROC5: 2.9e-6 → 5.1e-7 when this test was written).
    """
    P = PLANTS[name]
    step_4 = hinf_state_feedback_quiet(P)
    lowest = hinf_state_feedback_quiet(P, eps_choice="lowest level")
    assert lowest.gamma == step_4.gamma
    assert lowest.eps <= step_4.eps
    assert reached(P, lowest) == pytest.approx(lowest.closed_loop_norm, rel=1e-9)
    assert lowest.closed_loop_norm <= step_4.closed_loop_norm
    with pytest.raises(cltr.ParameterError, match="eps_choice"):
        cltr.hinf_state_feedback(P, eps_choice="smallest")


def test_a_qz_iteration_that_does_not_converge_is_no_verdict():
    """COMPleib NN10: LAPACK's ggev did not converge on a Hamiltonian pencil (a raw LinAlgError).

    The pencil's failure now leaves that candidate solution undecided, and the next
    one is tried. NN10's state feedback reaches ‖T_cs‖∞ = 0 (to round-off).
    """
    P = PLANTS["COMPleib NN10"]
    design = hinf_state_feedback_quiet(P)
    assert design.gamma_lower <= reached(P, design) <= design.gamma


def test_a_failed_pencil_decomposition_raises_a_riccati_error(monkeypatch):
    import scipy.linalg

    def failing(*args, **kwargs):
        raise np.linalg.LinAlgError("did not converge (LAPACK info=15)")

    monkeypatch.setattr(scipy.linalg, "eig", failing)
    with pytest.raises(cltr.RiccatiError, match="could not be computed"):
        cltr.riccati.hamiltonian_spectrum([[-1.0]], [[1.0]], [[1.0]], [[-0.5]])


def test_an_axis_zero_of_p12_leaves_only_the_eps_family_bounded():
    """COMPleib NN16 (D₁₂ of full column rank, P₁₂ with a zero at s = j).

    The ε = 0 equation has no stabilizing solution at any γ there, yet its negative
    X at γ = 0.3723 was taken as a proof: the bracket read [0.3723, 0.9556]. Only the
    ε-regularized equation (εQ with Q > 0) is regular, so its certificates bound the
    ε-family, and the problem posed gets σ̄(D₁₁).
    """
    P = PLANTS["COMPleib NN16"]
    assert P.axis_zero_findings(measured=False)
    design = hinf_state_feedback_quiet(P)
    assert design.regularized_gamma_lower is not None
    assert design.regularized_gamma_lower <= reached(P, design) <= design.gamma
    assert design.gamma_lower == pytest.approx(np.linalg.norm(P.D11, 2) if P.D11.size else 0.0)
    assert not any("ε = 0 form decides" in trial.reason for trial in design.trials)
    assert "only the ε-family is bounded" in design.summary()


@pytest.mark.parametrize("domain, eigenvalue", [("continuous", -1.0), ("discrete", 0.5)])
def test_a_defective_stable_matrix_is_certified_stable(domain, eigenvalue):
    """A Jordan block's first-order eigenvalue bound is infinite; a Lyapunov certificate is not."""
    A = eigenvalue * np.eye(4) + np.diag(np.ones(3), 1)
    assert cltr.riccati.certified_stable(A, domain)
    boundary = np.eye(4) * (0.0 if domain == "continuous" else 1.0) + np.diag(np.ones(3), 1)
    assert not cltr.riccati.certified_stable(boundary, domain)


def test_regularized_nn11_is_decided_where_sb10ad_is():
    """COMPleib NN11 with D12 = [0; 1e-3 I], D21 = [0 1e-3 I]: DGKF was undecided at every level.

    X's closed loop has a defective eigenvalue near −0.97, whose first-order error
    bound is infinite, so no solution was certified stabilizing. SB10AD's controller
    reaches 0.057477 here.
    """
    control = pytest.importorskip("control")
    pytest.importorskip("slycot")
    P = PLANTS["COMPleib NN11"]
    r = 1e-3
    Q = cltr.GeneralizedPlant(
        A=P.A, B1=np.hstack([P.B1, np.zeros((P.n, P.ny))]), B2=P.B2,
        C1=np.vstack([P.C1, np.zeros((P.nu, P.n))]),
        D11=np.zeros((P.nz + P.nu, P.nw + P.ny)), D12=np.vstack([P.D12, r * np.eye(P.nu)]),
        C2=P.C2, D21=np.hstack([P.D21, r * np.eye(P.ny)]))
    design = quietly(cltr.hinf_dgkf, Q, tol=1e-4)
    K, *_ = control.hinfsyn(Q.ss, Q.ny, Q.nu)
    peer = hinf_norm(Q.closed_loop(K)).norm
    assert design.gamma_lower <= peer
    assert design.closed_loop_norm <= design.gamma <= peer * (1 + 2e-4)


def test_dgkf_on_eb5_reaches_the_reference_level():
    """Issue 25: DGKF on COMPleib EB5 stopped at 2.239 with the bracket [1.436, 2.239]; the
    reference is 1.797. The bracket is now within the search tolerance of it."""
    P = PLANTS["COMPleib EB5"]
    design = quietly(cltr.hinf_dgkf, P, tol=1e-4)
    assert design.gamma_lower <= design.closed_loop_norm <= design.gamma
    assert design.gamma / design.gamma_lower - 1 < 2e-4
    assert design.gamma < 1.798
