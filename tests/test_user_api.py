"""The user-facing API of issue 17: shared field names, summaries, saving, warnings,
output-side LTR, discrete augment, one-call designs and integral action."""

from __future__ import annotations

import dataclasses
import importlib
import inspect
import json
import typing
import warnings

import control as ct
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

import cltr
from cltr import storage
from cltr.diagnostics import HIGH_GAIN
from cltr.lti import frequency_response
from cltr.report import DesignReport
from tests.conftest import minimum_phase_square_plant

WS = ct.tf([1.0], [1.0, 0.01])
WT = ct.tf([1.0, 1.0], [0.01, 10.0])
STABLE = ct.tf([10.0], [1.0, 3.0, 2.0])
UNSTABLE = ct.tf([1.0], [1.0, -1.0])
T_SAMPLE = 0.05


def quietly(design, *args, **kwargs):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", cltr.CLTRWarning)
        return design(*args, **kwargs)


@pytest.fixture(scope="module")
def designs() -> dict[str, DesignReport]:
    """One design of every public design class."""
    G = ct.ss(STABLE)
    Gz = ct.c2d(G, T_SAMPLE)
    P = cltr.augment(G, ws=WS, wks=0.1, wt=WT)
    Pz = cltr.augment(Gz, ws=ct.c2d(WS, T_SAMPLE, "tustin"), wks=0.1)
    return {
        "LQGLTRDesign": quietly(cltr.lqg_ltr, G, G.C, 0.01, q=1e4),
        "DiscreteLQGLTRDesign": quietly(cltr.discrete_lqg_ltr, Gz, Gz.C, 0.01),
        "HinfCLTRDesign": quietly(cltr.hinf_cltr, P),
        "HinfDesign": quietly(cltr.hinf_dgkf, P),
        "HinfStateFeedbackDesign": quietly(cltr.hinf_state_feedback, P),
        "DiscreteHinfStateFeedbackDesign": quietly(cltr.discrete_hinf_state_feedback, Pz),
        "DiscreteHinfCLTRDesign": quietly(cltr.discrete_hinf_cltr, Gz, ws=WS, wt=WT),
        "DiscreteHinfCLTRDirectDesign": quietly(
            cltr.discrete_hinf_cltr_direct,
            cltr.augment(Gz, ws=ct.c2d(WS, T_SAMPLE, "tustin"), wks=0.1)),
        "SimplifiedSISOLTRDesign": cltr.simplified_siso_ltr(
            ct.tf([1.0, -0.5], [1.0, -1.5, 0.56], 1.0), [0.2]),
        "NcfLoopShapingDesign": cltr.ncf_loop_shaping(G, ct.tf([1.0, 1.0], [1.0, 0.0])),
    }


def public_design_classes() -> set[str]:
    members = {name: getattr(cltr, name) for name in cltr.__all__}
    return {name for name, member in members.items()
            if inspect.isclass(member) and issubclass(member, DesignReport)}


HINF = {"gamma", "gamma_lower", "closed_loop", "closed_loop_norm", "controller", "warnings"}
RECOVERY = {"Kc", "Kf", "controller", "target_or_state_feedback_loop", "recovery",
            "recovery_error", "closed_loop", "closed_loop_norm", "warnings"}
SHARED = {
    # Issue 28: the step-1 design is `state_feedback` on every two-step design, and the
    # design behind K_f `observer_gain_design` where there is one.
    "LQGLTRDesign": RECOVERY | {"relative_recovery_error", "side", "plant", "state_feedback",
                                "observer_gain_design"},
    "DiscreteLQGLTRDesign": RECOVERY | {"relative_recovery_error", "side", "plant",
                                        "state_feedback"},
    "HinfCLTRDesign": HINF | RECOVERY | {"state_feedback", "observer_gain_design"},
    "DiscreteHinfCLTRDesign": HINF | {"recovery", "recovery_error", "state_feedback"},
    "DiscreteHinfCLTRDirectDesign": HINF | RECOVERY | {"state_feedback", "observer_gain_design",
                                                       "estimator"},
    "HinfDesign": HINF,
    "HinfStateFeedbackDesign": HINF | {"Kc"},
    "DiscreteHinfStateFeedbackDesign": HINF | {"Kc"},
    "SimplifiedSISOLTRDesign": {"controller", "closed_loop", "warnings"},
    "NcfLoopShapingDesign": HINF | {"plant", "gamma_min", "margin"},
}
KINDS = {"gamma": float, "gamma_lower": float, "closed_loop_norm": float, "recovery_error": float,
         "relative_recovery_error": float, "recovery": str, "warnings": tuple,
         "Kc": np.ndarray, "Kf": np.ndarray}


def test_every_public_design_class_is_covered(designs):
    assert public_design_classes() == set(designs) == set(SHARED)


@pytest.mark.parametrize("name", sorted(SHARED))
def test_shared_fields_have_the_same_names_and_kinds(designs, name):
    design = designs[name]
    for field in SHARED[name]:
        if field == "target_or_state_feedback_loop":
            assert hasattr(design, "target_loop") or hasattr(design, "state_feedback_loop")
            continue
        assert hasattr(design, field), f"{name} has no {field}"
        if field in KINDS:
            assert isinstance(getattr(design, field), KINDS[field]), (name, field)
    if "closed_loop_norm" in SHARED[name] and isinstance(design.closed_loop, ct.StateSpace):
        assert design.closed_loop_norm == pytest.approx(cltr.hinf_norm(design.closed_loop).norm,
                                                        rel=1e-8)


@pytest.mark.parametrize("name", sorted(SHARED))
def test_repr_is_short_and_summary_names_levels_and_warnings(designs, name):
    design = designs[name]
    assert len(repr(design)) < 300 and repr(design).startswith(name + "(")
    text = design.summary()
    assert text.splitlines()[0].startswith(name) and "warnings" in text
    if hasattr(design, "gamma"):
        assert f"{design.gamma:.6g}" in text and "level reached" in text


def assert_same(saved, loaded, path="design"):
    if isinstance(saved, np.ndarray):
        assert isinstance(loaded, np.ndarray) and saved.dtype == loaded.dtype, path
        assert np.array_equal(saved, loaded, equal_nan=True), path
    elif isinstance(saved, ct.StateSpace):
        for part in "ABCD":
            assert_same(np.asarray(getattr(saved, part)), np.asarray(getattr(loaded, part)),
                        f"{path}.{part}")
        assert saved.dt == loaded.dt, path
        assert (saved.input_labels, saved.output_labels, saved.state_labels) == (
            loaded.input_labels, loaded.output_labels, loaded.state_labels), path
    elif isinstance(saved, ct.TransferFunction):
        for i in range(saved.noutputs):
            for j in range(saved.ninputs):
                assert_same(np.asarray(saved.num[i][j]), np.asarray(loaded.num[i][j]), path)
                assert_same(np.asarray(saved.den[i][j]), np.asarray(loaded.den[i][j]), path)
    elif dataclasses.is_dataclass(saved):
        assert type(saved) is type(loaded), path
        for field in dataclasses.fields(saved):
            assert_same(getattr(saved, field.name), getattr(loaded, field.name),
                        f"{path}.{field.name}")
    elif isinstance(saved, (tuple, list)):
        assert type(saved) is type(loaded) and len(saved) == len(loaded), path
        for k, (a, b) in enumerate(zip(saved, loaded, strict=True)):
            assert_same(a, b, f"{path}[{k}]")
    elif isinstance(saved, float) and np.isnan(saved):
        assert isinstance(loaded, float) and np.isnan(loaded), path
    else:
        assert saved == loaded and type(saved) is type(loaded), path


@pytest.mark.parametrize("name", sorted(SHARED))
def test_save_and_load_round_trip_exactly(designs, name, tmp_path):
    design = designs[name]
    design.save(tmp_path / "design.npz")
    loaded = cltr.load_design(tmp_path / "design.npz")
    assert_same(design, loaded)
    assert repr(loaded) == repr(design)


def test_load_refuses_other_files(tmp_path):
    np.savez(tmp_path / "other.npz", x=np.ones(2))
    with pytest.raises(cltr.DesignFileError, match="not a 'cltr-design 2' file"):
        cltr.load_design(tmp_path / "other.npz")


def _contents(source):
    with np.load(source, allow_pickle=False) as archive:
        arrays = {key: archive[key] for key in archive.files}
    return json.loads(str(arrays.pop("__manifest__"))), arrays


def _write(target, manifest, arrays, digest=True):
    """A design file with ``manifest``, signed with a fresh digest unless ``digest=False``."""
    arrays = {k: v for k, v in arrays.items() if k != "__digest__"}
    text = json.dumps(manifest)
    data = {k: v for k, v in arrays.items() if not k.startswith("__")}
    extra = {"__digest__": np.array(storage._digest(text, data))} if digest else {}
    np.savez(target, __manifest__=np.array(text), **arrays, **extra)


def _tampered(source, target, change):
    """The file with its manifest changed and re-signed, as a deliberate forger would."""
    manifest, arrays = _contents(source)
    change(manifest)
    _write(target, manifest, arrays)


@pytest.mark.parametrize(("change", "message"), [
    # Loading a file whose manifest named cltr.bench.__main__.X ran the benchmark suite.
    (lambda m: m.update({"__dataclass__": "cltr.bench.__main__.X"}), "not a cltr design class"),
    (lambda m: m.update({"__dataclass__": "os.system"}), "not a cltr design class"),
    (lambda m: m.update({"__dataclass__": 3}), "not a cltr design class"),
    (lambda m: m["fields"].pop("gamma"), r"missing: \['gamma'\]"),
    (lambda m: m["fields"].update({"payload": 1}), r"unknown: \['payload'\]"),
])
def test_load_builds_only_registered_classes_with_their_fields(designs, tmp_path, change,
                                                                message, monkeypatch):
    designs["HinfCLTRDesign"].save(tmp_path / "design.npz")
    _tampered(tmp_path / "design.npz", tmp_path / "tampered.npz", change)
    imported = []
    real_import = importlib.import_module
    monkeypatch.setattr(importlib, "import_module",
                        lambda name, *a: imported.append(name) or real_import(name, *a))
    with pytest.raises(cltr.DesignFileError, match=message):
        cltr.load_design(tmp_path / "tampered.npz")
    assert "cltr.bench.__main__" not in imported and "os" not in imported


def _first_array_key(manifest, name):
    return manifest["fields"][name]["__array__"]


def _nan_array(manifest, arrays):
    arrays[_first_array_key(manifest, "Kc")] = np.full_like(
        arrays[_first_array_key(manifest, "Kc")], np.nan)


def _reshaped(manifest, arrays):
    key = _first_array_key(manifest, "Kc")
    arrays[key] = np.zeros((7, 7))


def _deleted(manifest, arrays):
    del arrays[_first_array_key(manifest, "Kc")]


@pytest.mark.parametrize(("change", "message"), [
    (lambda m, a: m["fields"].update({"gamma": "0.5"}),
     "a str where HinfStateFeedbackDesign holds"),
    (lambda m, a: m["fields"].update({"gamma": [1.0]}),
     "a list where HinfStateFeedbackDesign holds"),
    (lambda m, a: m["fields"].update({"trials": 3}), r"\.trials: a int"),
    (lambda m, a: m["fields"].update({"Kc": 1.0}), r"\.Kc: a float"),
    (lambda m, a: m.update({"__dataclass__": "cltr.hinf.HinfDesign"}), "does not have that class"),
    (_nan_array, "NaN or infinite"),
    (_reshaped, "shape"),
    (_deleted, "missing"),
    (lambda m, a: m["fields"]["closed_loop"]["__statespace__"].pop("A"), "exactly"),
])
def test_damaged_or_forged_files_raise_a_named_error(designs, tmp_path, change, message):
    """Issue 25, item 3: each tampering a named refusal, even when the digest is recomputed."""
    design = designs["HinfStateFeedbackDesign"]
    design.save(tmp_path / "design.npz")
    manifest, arrays = _contents(tmp_path / "design.npz")
    change(manifest, arrays)
    _write(tmp_path / "forged.npz", manifest, arrays)
    with pytest.raises(cltr.DesignFileError, match=message):
        cltr.load_design(tmp_path / "forged.npz")
    _write(tmp_path / "edited.npz", manifest, arrays, digest=False)   # the old digest kept
    with pytest.raises(cltr.DesignFileError):
        cltr.load_design(tmp_path / "edited.npz")


def test_an_edited_file_fails_its_digest(designs, tmp_path):
    designs["HinfStateFeedbackDesign"].save(tmp_path / "design.npz")
    manifest, arrays = _contents(tmp_path / "design.npz")
    manifest["fields"]["gamma"] = manifest["fields"]["gamma"] * 0.5      # a plausible lie
    np.savez(tmp_path / "edited.npz", __manifest__=np.array(json.dumps(manifest)), **arrays)
    with pytest.raises(cltr.DesignFileError, match="digest does not match"):
        cltr.load_design(tmp_path / "edited.npz")


def test_truncated_and_unknown_version_files_are_refused(designs, tmp_path):
    designs["HinfStateFeedbackDesign"].save(tmp_path / "design.npz")
    data = (tmp_path / "design.npz").read_bytes()
    (tmp_path / "short.npz").write_bytes(data[: len(data) // 2])
    with pytest.raises(cltr.DesignFileError, match="damaged or truncated"):
        cltr.load_design(tmp_path / "short.npz")
    manifest, arrays = _contents(tmp_path / "design.npz")
    arrays["__format__"] = np.array("cltr-design 9")
    _write(tmp_path / "future.npz", manifest, arrays)
    with pytest.raises(cltr.DesignFileError, match="'cltr-design 9' file; this cltr reads"):
        cltr.load_design(tmp_path / "future.npz")


def test_a_design_with_nan_matrices_is_not_saved(designs, tmp_path):
    design = dataclasses.replace(designs["HinfStateFeedbackDesign"],
                                 Kc=np.full_like(designs["HinfStateFeedbackDesign"].Kc, np.nan))
    with pytest.raises(cltr.NonFiniteError):
        design.save(tmp_path / "nan.npz")


_JSON = st.recursive(
    st.none() | st.booleans() | st.floats(allow_nan=False) | st.integers() | st.text(max_size=8)
    | st.sampled_from(["os.system", "cltr.bench.__main__.X", "cltr.hinf.HinfDesign",
                       "cltr.gamma_search.GammaTrial", "builtins.eval"]),
    lambda inner: st.lists(inner, max_size=3) | st.dictionaries(
        st.sampled_from(["__dataclass__", "fields", "__array__", "__tuple__", "__complex__",
                         "__statespace__", "shape", "dtype", "gamma", "x"]), inner, max_size=3),
    max_leaves=8)


def _paths(tree, path=()):
    yield path
    if isinstance(tree, dict):
        for key, value in tree.items():
            yield from _paths(value, (*path, key))
    elif isinstance(tree, list):
        for k, value in enumerate(tree):
            yield from _paths(value, (*path, k))


@given(data=st.data())
def test_no_forged_manifest_imports_or_returns_another_design(saved_design, data):
    """Issue 25: fuzzed manifests (types, shapes, names), re-signed: refused or unchanged."""
    import sys

    path, manifest, arrays, original = saved_design
    places = list(_paths(manifest))
    where = data.draw(st.sampled_from(places))
    forged = json.loads(json.dumps(manifest))
    if where:
        parent = forged
        for step in where[:-1]:
            parent = parent[step]
        parent[where[-1]] = data.draw(_JSON)
    else:
        forged = data.draw(_JSON)
    before = set(sys.modules)
    # Kept with the digest it was saved with: refused, or exactly what was saved.
    target = path.with_name("fuzzed.npz")
    _write(target, forged, {**arrays, "__digest__": arrays["__digest__"]}, digest=False)
    try:
        assert_same(original, cltr.load_design(target))
        assert forged == manifest
    except cltr.DesignFileError:
        assert forged != manifest
    # Re-signed, as a forger would: refused, or a registered class with fields of its types.
    _write(target, forged, arrays)
    try:
        loaded = cltr.load_design(target)
    except cltr.DesignFileError:
        loaded = None
    assert set(sys.modules) == before                    # nothing imported
    if loaded is not None:
        assert storage._registry()[f"{type(loaded).__module__}.{type(loaded).__qualname__}"]
        hints = typing.get_type_hints(type(loaded))
        assert all(storage._conforms(getattr(loaded, f.name), hints[f.name])
                   for f in dataclasses.fields(loaded))


@pytest.fixture(scope="module")
def saved_design(designs, tmp_path_factory):
    path = tmp_path_factory.mktemp("fuzz") / "design.npz"
    designs["HinfStateFeedbackDesign"].save(path)
    manifest, arrays = _contents(path)
    return path, manifest, arrays, designs["HinfStateFeedbackDesign"]


@pytest.mark.parametrize("name", sorted(SHARED))
def test_controllers_name_their_signals(designs, name):
    K = designs[name].controller
    if isinstance(K, ct.TransferFunction):
        return
    assert all(label.startswith("u[") for label in K.output_labels)
    assert all(label[0] in "eyx" for label in K.input_labels)


def test_approximate_recovery_warns_with_the_gap():
    P = cltr.augment(UNSTABLE, ws=WS, wt=0.5)
    with pytest.warns(cltr.ApproximateRecoveryWarning, match="against the state-feedback level"):
        design = cltr.hinf_cltr(P)
    assert design.recovery == "approximate" and design.closed_loop_norm > design.gamma
    assert any(note.startswith("ApproximateRecoveryWarning") for note in design.warnings)
    assert f"{design.closed_loop_norm:.6g}" in design.warnings[0]


def test_integrating_plant_warns_that_the_recovery_error_is_near_the_level():
    P = cltr.augment(ct.tf([1.0], [1.0, 1.0, 0.0]), ws=WS, wt=WT)
    with pytest.warns(cltr.RecoveryErrorWarning, match="origin shift"):
        design = cltr.hinf_cltr(P, tol=1e-3)
    assert design.recovery == "origin-shift"
    assert design.recovery_error >= 0.5 * design.closed_loop_norm


def test_high_gains_warn_and_the_named_gamma_tames_them():
    P = cltr.augment(STABLE, ws=WS, wt=WT)          # no control weight: D12 = 0
    with pytest.warns(cltr.HighGainWarning, match="no full column rank") as record:
        design = cltr.hinf_state_feedback(P, balance=False)
    assert np.linalg.norm(design.Kc, 2) > HIGH_GAIN
    message = str(record[0].message)
    tamer = float(message.split("the suboptimal γ = ")[1].split(" ")[0])
    with warnings.catch_warnings():
        warnings.simplefilter("error", cltr.HighGainWarning)
        tamed = cltr.hinf_state_feedback(P, tamer, balance=False)
    assert np.linalg.norm(tamed.Kc, 2) <= HIGH_GAIN and tamed.warnings == ()


def test_a_change_of_units_alone_does_not_raise_the_gain_warning():
    P = cltr.augment(STABLE, ws=WS, wks=0.1, wt=WT)
    scaled = dataclasses.replace(P, B2=P.B2 * 1e-9, D12=P.D12 * 1e-9)    # u in units 1e9 larger
    with warnings.catch_warnings():
        warnings.simplefilter("error", cltr.HighGainWarning)
        design = cltr.hinf_state_feedback(scaled)
    assert np.linalg.norm(design.Kc, 2) > HIGH_GAIN


def test_lqg_ltr_warns_on_a_non_minimum_phase_plant():
    G = ct.ss(ct.tf([-1.0, 1.0], [1.0, 3.0, 2.0]))
    with pytest.warns(cltr.NonMinimumPhaseWarning, match="zeros at 1"):
        design = cltr.lqg_ltr(G, G.C, 0.1, q=1e3)
    assert design.warnings and design.relative_recovery_error > 0.1


def test_the_realization_h_refers_to_is_exposed():
    design = cltr.lqg_ltr(STABLE, [[1.0, 0.0]], 0.01, q=1e4)        # a transfer function
    plant = design.plant
    target = ct.ss(plant.A, plant.B, design.Kc, 0)
    omega = np.logspace(-2, 2, 9)
    assert np.allclose(frequency_response(target, omega),
                       frequency_response(design.target_loop, omega), rtol=1e-12)
    assert np.allclose(frequency_response(plant, omega), frequency_response(STABLE, omega))


def test_q_is_a_keyword_everywhere():
    G = ct.ss(STABLE)
    with pytest.raises(TypeError):
        cltr.lqg_ltr(G, G.C, 0.01, 1e4)
    with pytest.raises(TypeError):
        cltr.discrete_lqg_ltr(ct.c2d(G, T_SAMPLE), G.C, 0.01, 1e4)
    with pytest.raises(cltr.ParameterError, match="side must be"):
        cltr.lqg_ltr(G, G.C, 0.01, q=1e4, side="middle")


@given(seed=st.integers(0, 10_000), n=st.integers(2, 5), m=st.integers(1, 2),
       log_rho=st.floats(-2, 1))
def test_output_side_filter_satisfies_the_kalman_filter_equality(seed, n, m, log_rho):
    """(I + L)ρ(I + L)ᴴ = ρI + WWᴴ, L = C(jωI − A)⁻¹K_f, W = C(jωI − A)⁻¹Hᵀ (the dual of 2.4-6)."""
    G = minimum_phase_square_plant(seed, n, m)
    H = np.random.default_rng(seed).standard_normal((m, n))
    rho = 10.0**log_rho
    design = quietly(cltr.lqg_ltr, G, H, rho, q=10.0, side="output")
    omega = np.logspace(-2, 2, 9)
    L = frequency_response(ct.ss(G.A, design.Kf, G.C, 0), omega)
    W = frequency_response(ct.ss(G.A, H.T, G.C, 0), omega)
    I = np.eye(m)
    lhs = (I + L) @ (rho * np.conj(np.swapaxes(I + L, 1, 2)))
    rhs = rho * I + W @ np.conj(np.swapaxes(W, 1, 2))
    assert np.max(np.abs(lhs - rhs)) <= 1e-8 * np.max(np.abs(rhs))
    assert np.max(np.abs(frequency_response(design.target_loop, omega) - L)) <= 1e-8 * max(
        1.0, np.max(np.abs(L)))


@given(seed=st.integers(0, 10_000), n=st.integers(2, 5), m=st.integers(1, 2))
def test_output_side_recovery_improves_as_q_grows(seed, n, m):
    G = minimum_phase_square_plant(seed, n, m)
    H = np.random.default_rng(seed).standard_normal((m, n))
    errors = [quietly(cltr.lqg_ltr, G, H, 1.0, q=q, side="output").relative_recovery_error
              for q in (1e2, 1e4, 1e6)]
    assert errors[1] < errors[0] and errors[2] < errors[1] and errors[2] < 1e-2


@given(seed=st.integers(0, 10_000), n=st.integers(2, 5), m=st.integers(1, 2))
def test_discrete_output_side_recovers_exactly(seed, n, m):
    """G(z)K(z) = L(z) to round-off with the dual's perfect gain, on minimum-phase plants."""
    Gz = ct.c2d(minimum_phase_square_plant(seed, n, m), 0.1)
    zeros = Gz.zeros()
    if np.any(np.abs(zeros[np.isfinite(zeros)]) >= 0.999):
        return                  # the discretization made a zero non-minimum phase
    H = np.random.default_rng(seed).standard_normal((m, n))
    design = cltr.discrete_lqg_ltr(Gz, H, 1.0, side="output")
    scale = cltr.hinf_norm(design.target_loop).norm if np.all(
        np.abs(design.target_loop.poles()) < 1) else 1.0
    assert design.recovery_error <= 1e-7 * max(1.0, scale)
    assert design.relative_recovery_error <= 1e-7


def test_discrete_augment_is_the_mixed_sensitivity_plant():
    Gz = ct.c2d(ct.ss(STABLE), T_SAMPLE)
    Wz = ct.c2d(WS, T_SAMPLE, "tustin")
    P = cltr.augment(Gz, ws=Wz, wks=0.1)
    assert P.dt == T_SAMPLE
    theta = np.linspace(0.01, np.pi - 0.01, 7) / T_SAMPLE
    response = frequency_response(P.ss, theta)
    G, W = frequency_response(Gz, theta), frequency_response(Wz, theta)
    zero = np.zeros_like(G)
    expected = np.block([[W, -W * G], [zero, zero + 0.1], [np.ones_like(G), -G]])
    assert np.max(np.abs(response - expected)) <= 1e-10 * np.max(np.abs(expected))
    design = quietly(cltr.discrete_hinf_state_feedback, P)
    assert design.closed_loop_norm < design.gamma


def test_display_prints_one_line_per_level_tested(capsys):
    design = quietly(cltr.hinf_dgkf, cltr.augment(STABLE, ws=WS, wks=0.1, wt=WT), display=True)
    lines = capsys.readouterr().out.rstrip().splitlines()
    assert "p/f" in lines[0]
    # A long reason wraps under its column (issue 28: it was cut at 90 characters).
    entries = [line for line in lines[1:] if line[:22].strip()]
    assert len(entries) == len(design.trials)
    assert [line.split()[1] for line in entries] == [
        {"feasible": "p", "infeasible": "f", "undecided": "?"}[t.outcome] for t in design.trials]
    printed = " ".join(" ".join(line.split()) for line in lines[1:])
    assert all(" ".join(t.reason.split()) in printed for t in design.trials)


def test_mixed_sensitivity_is_augment_then_the_synthesis():
    one_call = quietly(cltr.mixed_sensitivity, UNSTABLE, ws=WS, wks=0.1, method="dgkf")
    by_hand = cltr.hinf_dgkf(cltr.augment(UNSTABLE, ws=WS, wks=0.1))
    assert one_call.gamma == by_hand.gamma
    assert one_call.controller.input_labels == ["e[0]"]
    cltr_design = quietly(cltr.mixed_sensitivity, STABLE, ws=WS, wt=WT, observer_margin=2.0)
    assert cltr_design.recovery == "perfect"
    discrete = quietly(cltr.mixed_sensitivity, ct.c2d(ct.ss(STABLE), T_SAMPLE), ws=WS, wt=WT)
    assert isinstance(discrete, cltr.DiscreteHinfCLTRDesign)
    with pytest.raises(cltr.PlantAssumptionError, match="needs D12 of full column rank"):
        cltr.mixed_sensitivity(STABLE, ws=WS, wt=WT, method="dgkf")
    with pytest.raises(cltr.ParameterError, match="w-plane"):
        cltr.mixed_sensitivity(ct.c2d(ct.ss(STABLE), T_SAMPLE), ws=WS, wt=WT, method="dgkf")
    with pytest.raises(cltr.ParameterError, match="method must be"):
        cltr.mixed_sensitivity(STABLE, ws=WS, method="lqg")


DISTILLATION = ct.tf([[[87.8], [-86.4]], [[108.2], [-109.6]]],
                     [[[75.0, 1.0], [75.0, 1.0]], [[75.0, 1.0], [75.0, 1.0]]])


@pytest.mark.parametrize("T", [0.0, 1.0])
def test_integral_action_gives_zero_steady_state_error(T):
    G = ct.ss(DISTILLATION) if T == 0 else ct.c2d(ct.ss(DISTILLATION), T)
    shaped = cltr.integral_action(G)
    omega = np.logspace(-3, 0, 5)
    assert np.max(np.abs(frequency_response(shaped.design_plant, omega)
                         - frequency_response(G * shaped.integrator, omega))) < 1e-9
    design = (cltr.lqg_ltr(shaped.design_plant, shaped.H, 0.01, q=1e4) if T == 0
              else cltr.discrete_lqg_ltr(shaped.design_plant, shaped.H, 0.01))
    K = shaped.controller(design.controller)
    closed = ct.feedback(G * K, np.eye(2))
    assert cltr.is_stable(closed)
    assert np.max(np.abs(closed.dcgain() - np.eye(2))) < 1e-8
    if T:
        assert design.recovery == "perfect" and design.relative_recovery_error < 1e-8


def test_a_delayed_discrete_integrator_is_named_as_the_cause():
    Gz = ct.c2d(ct.ss(ct.tf([1.0], [1.0, 1.0])), 0.1)
    delayed = Gz * ct.tf([0.1], [1.0, -1.0], 0.1)
    with pytest.raises(cltr.PlantAssumptionError, match=r"T/\(z − 1\)"):
        cltr.discrete_lqg_ltr(ct.ss(delayed), [[1.0, 1.0]], 1.0)


def test_mixed_sensitivity_takes_mixsyns_weights_in_its_order_and_as_num_den():
    """Issue 28: mixed_sensitivity(G, Ws) raised TypeError, and ws=(num, den) was refused."""
    s = ct.tf("s")
    G, ws, wt = 1 / (s + 1), 1 / (s + 0.01), (s + 1) / (0.01 * s + 10)
    by_name = cltr.mixed_sensitivity(G, ws=ws, wks=0.1, wt=wt, method="dgkf")
    positional = cltr.mixed_sensitivity(G, ws, 0.1, wt, method="dgkf")
    as_tuple = cltr.mixed_sensitivity(G, ([1.0], [1.0, 0.01]), 0.1, wt, method="dgkf")
    assert positional.gamma == by_name.gamma == as_tuple.gamma


def test_mixed_sensitivity_names_an_unknown_option_itself():
    s = ct.tf("s")
    with pytest.raises(cltr.ParameterError, match=r"mixed_sensitivity.*no option 'foo'"):
        cltr.mixed_sensitivity(1 / (s + 1), 1 / (s + 0.01), foo=1)
    with pytest.raises(cltr.ParameterError, match=r"method='dgkf'.*'origin_shift'"):
        cltr.mixed_sensitivity(1 / (s + 1), 1 / (s + 0.01), 0.1, method="dgkf", origin_shift=-1)


def test_a_discrete_plant_takes_discrete_weights_and_no_wt():
    """Issue 28: a discrete plant without wt was told 'wt must be a StateSpace … got NoneType',
    and a discrete weight 'the plant is continuous'. A discrete weight of the plant's period
    is the Tustin image of the w-plane weight, so both give one design."""
    s = ct.tf("s")
    Gz = ct.c2d(ct.ss(1 / (s + 1)), 0.1)
    ws = 1 / (s + 0.01)
    assert np.isfinite(cltr.mixed_sensitivity(Gz, ws).closed_loop_norm)
    w_plane = cltr.mixed_sensitivity(Gz, ws, wt=0.5)
    sampled = cltr.mixed_sensitivity(Gz, cltr.w_to_z(ct.ss(ws), dt=0.1), wt=0.5)
    assert sampled.closed_loop_norm == pytest.approx(w_plane.closed_loop_norm, rel=1e-8)
    with pytest.raises(cltr.TimeDomainError, match="plant's period"):
        cltr.mixed_sensitivity(Gz, cltr.w_to_z(ct.ss(ws), dt=0.2), wt=0.5)


def test_w_to_z_defaults_alpha_as_z_to_w_does():
    Gw = ct.ss(ct.tf([1.0], [1.0, 1.0]))
    assert np.allclose(cltr.w_to_z(Gw, dt=0.1).A, cltr.w_to_z(Gw, 0.05, 0.1).A)
    with pytest.raises(cltr.ParameterError, match="needs α or the sampling period"):
        cltr.w_to_z(Gw)


@pytest.mark.parametrize("old", sorted(cltr.renames.RENAMED))
def test_an_old_name_still_works_and_names_its_successor(old):
    """Issue 28's naming scheme: each renamed object keeps its old name, deprecated, one release."""
    module, new = cltr.renames.RENAMED[old]
    for home in ("cltr", module):
        with pytest.warns(DeprecationWarning, match=f"renamed {new}"):
            obj = getattr(importlib.import_module(home), old)
        assert obj is getattr(importlib.import_module(module), new)
    with pytest.raises(AttributeError):
        cltr.no_such_name  # noqa: B018


def test_the_scheme_holds_for_every_public_name():
    """Discrete functions start with discrete_, design result classes end in Design."""
    from cltr.report import DesignReport

    for name in cltr.__all__:
        obj = getattr(cltr, name)
        if isinstance(obj, type) and issubclass(obj, DesignReport):
            assert name.endswith("Design"), name
        assert not name.endswith("_discrete"), name


def test_a_file_saved_under_an_old_class_name_loads_as_the_new_class(designs, tmp_path):
    design = designs["HinfStateFeedbackDesign"]
    design.save(tmp_path / "design.npz")
    _tampered(tmp_path / "design.npz", tmp_path / "old.npz",
              lambda m: m.update({"__dataclass__": "cltr.state_feedback.HinfStateFeedback"}))
    loaded = cltr.load_design(tmp_path / "old.npz")
    assert type(loaded) is cltr.HinfStateFeedbackDesign
    assert loaded.gamma == design.gamma
