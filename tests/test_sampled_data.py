"""The harmonic (lifted) frequency response of a sampled-data loop, against a fine simulation."""

from __future__ import annotations

import control as ct
import numpy as np
import pytest

from cltr.errors import DimensionError, ParameterError
from cltr.lti import frequency_response
from cltr.sampled_data import (
    hold_response,
    prewarped_weight,
    sampled_data_gain,
    sinusoid_response,
)

T = 0.2
G = ct.ss(ct.tf([2.0], [1.0, 3.0, 2.0]))
KZ = ct.ss(ct.tf([1.5, -1.2], [1.0, -0.5], T))


def simulate_error(omega: float, periods_in_window: int, fine: int = 400,
                   settle: int = 400) -> tuple[np.ndarray, np.ndarray]:
    """e(t) = cos ωt − y(t) over one period of the steady state, on a grid T/fine."""
    plant = ct.c2d(G, T / fine, "zoh")             # exact for the held input
    x, xk = np.zeros(plant.nstates), np.zeros(KZ.nstates)
    window = periods_in_window * fine
    times, errors = [], []
    for k in range(settle + periods_in_window):
        t0 = k * T
        e_k = np.cos(omega * t0) - float((plant.C @ x)[0])
        u = KZ.C @ xk + KZ.D @ np.array([e_k])
        xk = KZ.A @ xk + KZ.B @ np.array([e_k])
        for j in range(fine):
            t = t0 + j * T / fine
            if k >= settle:
                times.append(t)
                errors.append(np.cos(omega * t) - float((plant.C @ x)[0]))
            x = plant.A @ x + plant.B @ u
    assert len(times) == window
    return np.array(times), np.array(errors)


@pytest.mark.parametrize("M", [8, 13])
def test_fundamental_and_first_harmonic_match_a_fine_simulation(M):
    omega = 2 * np.pi / (M * T)                     # e(t) is periodic with period M·T
    t, e = simulate_error(omega, M)
    period = M * T

    def coefficient(frequency: float) -> complex:
        return complex(np.mean(e * np.exp(-1j * frequency * t)))   # spectral for a smooth e

    z = np.exp(1j * omega * T)
    Gz = ct.c2d(G, T, "zoh")
    S_d = 1.0 / (1.0 + Gz(z) * KZ(z))
    harmonics = omega + 2 * np.pi * np.array([0, 1, -1]) / T
    a = frequency_response(G, harmonics)[:, 0, 0] * hold_response(harmonics, T) * KZ(z) * S_d
    predicted = {0: (1 - a[0]) / 2, 1: -a[1] / 2, -1: -a[2] / 2}   # cos = (e^{jωt} + e^{−jωt})/2
    for n, value in predicted.items():
        measured = coefficient(harmonics[[0, 1, -1].index(n)])
        assert abs(measured - value) <= 2e-4 * max(abs(value), 1e-3), (n, measured, value)
    assert period > 0


def test_sinusoidal_gain_bounds_the_fundamental_and_the_truncation_converges():
    ws = ct.tf([1.0, 1.0], [2.0, 0.02])
    wt = ct.tf([1.0, 0.0], [0.1, 10.0])
    coarse = sampled_data_gain(G, KZ, ws=ws, wt=wt, harmonics=10, points=80)
    fine = sampled_data_gain(G, KZ, ws=ws, wt=wt, harmonics=80, points=80)
    assert np.all(fine.sinusoidal >= fine.fundamental * (1 - 1e-12))
    assert fine.norm >= fine.sinusoidal.max() - 1e-12
    assert abs(fine.norm - coarse.norm) <= 1e-3 * fine.norm


@pytest.mark.parametrize("M", [8, 13])
def test_the_sinusoidal_gain_is_the_simulated_rms(M):
    """For r = cos ωt, RMS(W_S e) over a period = the gain of e^{jωt} and of e^{−jωt}, combined."""
    omega = 2 * np.pi / (M * T)
    _, e = simulate_error(omega, M)
    plus = sinusoid_response(G, KZ, omega, ws=1.0, harmonics=200)
    rms_predicted = np.sqrt(2 * np.sum(np.abs(plus) ** 2) / 4)    # cos: ½ e^{jωt} + ½ e^{−jωt}
    assert np.sqrt(np.mean(e**2)) == pytest.approx(rms_predicted, rel=1e-4)


def test_prewarped_weight_matches_at_the_chosen_frequency_and_refuses_nyquist():
    W = ct.tf([5.0], [1.0, 0.001])
    for w0 in (1.0, 10.0, 14.0):
        Ww = prewarped_weight(W, T, w0)
        nu = (2 / T) * np.tan(w0 * T / 2)
        assert abs(Ww(1j * nu) - W(1j * w0)) <= 1e-12 * abs(W(1j * w0))
    with pytest.raises(ParameterError, match="Nyquist"):
        prewarped_weight(W, T, np.pi / T)
    with pytest.raises(DimensionError, match="SISO"):
        sampled_data_gain(ct.ss([], [], [], np.eye(2)), KZ, ws=1.0)
