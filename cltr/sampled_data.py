"""Sampled-data loops: a continuous plant, a ZOH, a discrete controller — between the samples.

The thesis's third recommendation (section 5.2): carry a continuous-time
specification to a discrete design, and check how much of it the sampled-data
loop meets. Three pieces:

- **Prewarping** (:func:`prewarped_weight`). A w-plane weight W(w) bounds the loop at
  the warped frequency ν = (2/T)tan(ωT/2), not at ω. W(c·w) with c = ω₀/ν₀ makes the
  w-plane weight equal W(jω₀) exactly at a chosen ω₀ (the bandwidth).
- **The ZOH** (:func:`hold_response`). A held sequence has the spectrum
  H̃(jω) = (1 − e^{−jωT})/(jωT) = e^{−jωT/2}·sin(ωT/2)/(ωT/2) times the sequence's: a
  half-sample delay and a gain loss, both growing with ωT.
- **The harmonic (lifted) frequency response** (:func:`sampled_data_gain`). For
  r(t) = Σₙ rₙ e^{jωₙt}, ωₙ = ω + 2πn/T, the sampler folds every harmonic onto e^{jωT}:
  e_d = S_d(e^{jωT}) Σₙ rₙ with S_d = (1 + G_dK)⁻¹ and G_d the ZOH equivalent, and the
  continuous output has the harmonics

      y_m = G(jω_m) H̃(jω_m) K(e^{jωT}) S_d(e^{jωT}) Σₙ rₙ,     e_m = r_m − y_m.

  The map from the input harmonics (rₙ) to the weighted outputs
  [W_S(jω_m)e_m; W_T(jω_m)y_m] is the loop's harmonic transfer function, the frequency
  response of its lifted (time-invariant) representation. Its induced norm from r is
  *unbounded*: r reaches the sampler directly, and Σₙ rₙ grows like √(2N + 1) over
  unit-energy inputs — the sampled-data L₂ gain needs an anti-aliasing filter before the
  sampler. What is bounded, and what a specification on S and T means for a sinusoidal
  reference, is the response to one sinusoid r = e^{jωt}: its column of the harmonic
  transfer function, whose norm √(Σ_m ∣W(jω_m)·output_m∣²) is the RMS of the weighted
  output, intersample ripple included (the *sinusoidal gain*; the harmonics decay with
  the plant's roll-off, so N harmonics converge). Its m = 0 entry alone,
  1 − G(jω)H̃(jω)K S_d for e, is the same-frequency sensitivity. The discrete design's
  ‖T_c(z)‖∞ sees the sample instants only.

SISO loops only (a MIMO harmonic matrix is the same construction with blocks).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import control as ct
import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.optimize import minimize_scalar

from cltr.errors import DimensionError, ParameterError, UnstableSystemError
from cltr.lti import frequency_response
from cltr.riccati import certified_stable
from cltr.validation import SystemLike, as_positive, as_statespace, sample_period

__all__ = ["SampledDataGain", "hold_response", "prewarped_weight", "sampled_data_gain",
           "sinusoid_response"]

#: The ω grid of :func:`sampled_data_gain` starts this fraction of the Nyquist frequency.
GRID_START = 1e-4


def hold_response(omega: ArrayLike, T: float) -> NDArray[np.complex128]:
    """H̃(jω) = (1 − e^{−jωT})/(jωT), the ZOH's spectrum per unit sample (1 at ω = 0).

    Examples
    --------
    >>> h = hold_response([0.0, np.pi / 0.1], 0.1)               # 1, and 2/π at Nyquist, −90°
    >>> np.round(np.abs(h), 4).tolist(), np.round(np.angle(h, deg=True), 1).tolist()
    ([1.0, 0.6366], [0.0, -90.0])
    """
    w = np.asarray(omega, dtype=float) * as_positive("T", T)
    safe = np.where(w == 0.0, 1.0, w)
    return np.where(w == 0.0, 1.0 + 0.0j, (1.0 - np.exp(-1j * safe)) / (1j * safe))


def prewarped_weight(W: SystemLike, T: float, frequency: float) -> ct.TransferFunction:
    """W(c·w), c = ω₀/ν₀ with ν₀ = (2/T)tan(ω₀T/2): equal to W(jω₀) at the warped ν₀.

    Used as a w-plane weight (:func:`cltr.discrete.discrete_hinf_cltr` with
    α = T/2), it bounds the discrete loop at z = e^{jω₀T} exactly as W bounds the
    continuous loop at ω₀; elsewhere the frequency axis is warped.

    Examples
    --------
    >>> W = ct.tf([1.0], [1.0, 1.0])
    >>> Ww = prewarped_weight(W, 0.5, 2.0)
    >>> nu = 2.0 / 0.5 * np.tan(2.0 * 0.5 / 2.0)
    >>> bool(abs(Ww(1j * nu) - W(2j)) < 1e-12)
    True
    """
    T = as_positive("T", T)
    frequency = as_positive("frequency", frequency)
    if frequency * T >= np.pi:
        raise ParameterError(f"the prewarping frequency {frequency:g} rad/s is not below the "
                             f"Nyquist frequency π/T = {np.pi / T:g} rad/s")
    weight = ct.tf(as_statespace(W, name="W", domain="continuous"))
    if (weight.ninputs, weight.noutputs) != (1, 1):
        raise DimensionError("prewarped_weight takes a SISO weight")
    c = frequency / ((2.0 / T) * np.tan(frequency * T / 2.0))
    num = np.atleast_1d(np.asarray(weight.num[0][0], dtype=float))
    den = np.atleast_1d(np.asarray(weight.den[0][0], dtype=float))
    def scaled(p: NDArray) -> NDArray:              # the coefficients of p(c·w)
        return p * c ** np.arange(p.size - 1, -1, -1)

    return ct.tf(scaled(num), scaled(den))


@dataclass(frozen=True)
class SampledDataGain:
    """The weighted loop's gains over ω ∈ (0, π/T] and the sup of the lifted one.

    Attributes
    ----------
    omega
        The base frequencies (rad/s), up to the Nyquist frequency.
    discrete
        ∣[W_S(jω)S_d; W_T(jω)T_d]∣ at z = e^{jωT}: the specification, at the true
        frequency, on the loop seen at the sample instants only.
    fundamental
        ∣[W_S(jω)(1 − y₀); W_T(jω)y₀]∣ for r = e^{jωt}: same frequency in and out.
    sinusoidal
        The sinusoidal gain: the RMS of the weighted output, all harmonics ∣m∣ ≤ N, for
        r = e^{jωt} (the n = 0 column of the harmonic transfer function).
    norm
        sup_ω of ``sinusoidal``: the largest grid value, refined by a bounded scalar
        search between its neighbours.
    discrete_norm
        sup_ω of ``discrete``, found the same way.
    peak_frequency
        Where ``norm`` is attained.
    harmonics
        N: the harmonics n = −N … N kept.
    """

    omega: NDArray[np.float64]
    discrete: NDArray[np.float64]
    fundamental: NDArray[np.float64]
    sinusoidal: NDArray[np.float64]
    norm: float
    peak_frequency: float
    discrete_norm: float
    harmonics: int


def _loop(G: SystemLike, Kz: SystemLike, ws: SystemLike, wt: SystemLike | None
          ) -> tuple[ct.StateSpace, ct.StateSpace, ct.StateSpace, float, list[ct.StateSpace],
                     list[str]]:
    """The checked loop: plant, controller, ZOH plant, T, weights and what each weighs."""
    plant = as_statespace(G, name="G", domain="continuous")
    K = as_statespace(Kz, name="Kz", domain="discrete")
    if (plant.ninputs, plant.noutputs, K.ninputs, K.noutputs) != (1, 1, 1, 1):
        raise DimensionError("a sampled-data loop here is SISO: one plant input and output, "
                             "and a SISO controller")
    T = sample_period(K)
    weights, outputs = [as_statespace(ws, name="ws", domain="continuous")], ["e"]
    if wt is not None:
        weights.append(as_statespace(wt, name="wt", domain="continuous"))
        outputs.append("y")
    return plant, K, ct.c2d(plant, T, "zoh"), T, weights, outputs


def sinusoid_response(G: SystemLike, Kz: SystemLike, omega: float, *, ws: SystemLike,
                      wt: SystemLike | None = None, harmonics: int = 40
                      ) -> NDArray[np.complex128]:
    """The weighted output harmonics [W_S(jω_m)e_m; W_T(jω_m)y_m], m = −N … N, for r = e^{jωt}.

    The steady state of the sampled-data loop (module docstring); ‖·‖₂ of the result is
    the RMS of the weighted output.

    Examples
    --------
    >>> G, Kz = ct.tf([1.0], [1.0, 1.0]), ct.ss(ct.tf([2.0], [1.0], 0.1))
    >>> harmonics = sinusoid_response(G, Kz, 1.0, ws=1.0, harmonics=5)
    >>> harmonics.shape, bool(abs(harmonics[5]) > abs(harmonics[6]))   # m = 0 dominates
    ((11,), True)
    """
    return _sinusoid_response(*_loop(G, Kz, ws, wt), float(omega), harmonics)


def _sinusoid_response(G: ct.StateSpace, Kz: ct.StateSpace, Gz: ct.StateSpace, T: float,
                       weights: list[ct.StateSpace], outputs: list[str], omega: float,
                       harmonics: int) -> NDArray[np.complex128]:
    """:func:`sinusoid_response` for a checked loop."""
    m = np.arange(-harmonics, harmonics + 1)
    frequencies = omega + 2.0 * np.pi * m / T
    z = np.exp(1j * omega * T)
    K = Kz(z)
    S_d = 1.0 / (1.0 + Gz(z) * K)
    y = frequency_response(G, frequencies)[:, 0, 0] * hold_response(frequencies, T) * K * S_d
    e = (m == 0).astype(float) - y               # e_m = r_m − y_m, r = e^{jωt}
    blocks = [frequency_response(weight, frequencies)[:, 0, 0] * (e if out == "e" else y)
              for weight, out in zip(weights, outputs, strict=True)]
    return np.concatenate(blocks)


def sampled_data_gain(G: SystemLike, Kz: SystemLike, *, ws: SystemLike,
                      wt: SystemLike | None = None, points: int = 300,
                      harmonics: int = 40) -> SampledDataGain:
    """The sampled-data gains of the loop u = K(z)e[k], e = r − y, y = G·ZOH·u (module docstring).

    ``G`` is the continuous SISO plant, ``Kz`` the discrete controller (its sampling
    period is the loop's), ``ws`` and ``wt`` the continuous weights on e and y.

    Raises
    ------
    DimensionError
        If the loop is not SISO.
    TimeDomainError
        If ``G`` is discrete or ``Kz`` continuous.
    UnstableSystemError
        If the sampled loop is not certified stable (its gains are then infinite).
    ParameterError
        If ``harmonics`` is not an integer ≥ 0 or ``points`` not one ≥ 2.

    Examples
    --------
    >>> G = ct.tf([1.0], [1.0, 1.0])
    >>> Kz = ct.ss(ct.tf([2.0], [1.0], 0.1))                    # a static gain of 2
    >>> gains = sampled_data_gain(G, Kz, ws=ct.tf([1.0], [1.0, 0.1]))
    >>> bool(gains.norm >= gains.fundamental.max() - 1e-12)
    True
    """
    plant, K, Gz, T, weights, outputs = _loop(G, Kz, ws, wt)
    for name, count, least in (("harmonics", harmonics, 0), ("points", points, 2)):
        if isinstance(count, bool) or not isinstance(count, (int, np.integer)) or count < least:
            raise ParameterError(f"{name} must be an integer ≥ {least}, got {count!r}")
    loop = ct.feedback(Gz * K, 1)
    if not certified_stable(loop.A, "discrete"):
        raise UnstableSystemError(
            "the sampled loop is not stable (closed-loop pole of modulus "
            f"{np.abs(loop.poles()).max():.6g}): its gains are unbounded")
    nyquist = np.pi / T
    omega = np.geomspace(GRID_START * nyquist, nyquist, points)

    def sinusoidal(w: NDArray) -> NDArray:
        return np.array([np.linalg.norm(_sinusoid_response(plant, K, Gz, T, weights, outputs,
                                                           float(f), harmonics))
                         for f in np.atleast_1d(w)])

    def fundamental_and_discrete(w: NDArray) -> tuple[NDArray, NDArray]:
        w = np.atleast_1d(w)
        controller = frequency_response(K, w)[:, 0, 0]
        S_d = 1.0 / (1.0 + frequency_response(Gz, w)[:, 0, 0] * controller)
        y0 = frequency_response(plant, w)[:, 0, 0] * hold_response(w, T) * controller * S_d
        held, sampled = [], []
        for weight, output in zip(weights, outputs, strict=True):
            W_c = frequency_response(weight, w)[:, 0, 0]
            held.append(np.abs(W_c * (1.0 - y0 if output == "e" else y0)))
            sampled.append(np.abs(W_c * (S_d if output == "e" else 1.0 - S_d)))
        return (np.sqrt(np.sum(np.square(held), axis=0)),
                np.sqrt(np.sum(np.square(sampled), axis=0)))

    values = sinusoidal(omega)
    fundamental, discrete = fundamental_and_discrete(omega)
    peak, norm = _refined_max(lambda w: float(sinusoidal(w)[0]), omega, values)
    _, discrete_norm = _refined_max(lambda w: float(fundamental_and_discrete(w)[1][0]), omega,
                                    discrete)
    return SampledDataGain(omega=omega, discrete=discrete, fundamental=fundamental,
                           sinusoidal=values, norm=norm, peak_frequency=peak,
                           discrete_norm=discrete_norm, harmonics=harmonics)


def _refined_max(f: Callable[[float], float], omega: NDArray, values: NDArray
                 ) -> tuple[float, float]:
    """The largest of ``values`` on ``omega``, refined by a bounded search beside it."""
    k = int(np.argmax(values))
    low, high = omega[max(k - 1, 0)], omega[min(k + 1, omega.size - 1)]
    refined = minimize_scalar(lambda w: -f(w), bounds=(low, high), method="bounded",
                              options={"xatol": 1e-10 * high})
    if -float(refined.fun) < values[k]:
        return float(omega[k]), float(values[k])
    return float(refined.x), -float(refined.fun)
