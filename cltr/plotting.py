"""Matplotlib helpers that draw :mod:`cltr.thesis.chapter2` data in the thesis's style.

Singular values are plotted in dB against frequency in rad/s on a logarithmic
axis, as in every frequency-domain figure of the thesis.
"""

from __future__ import annotations

from collections.abc import Sequence

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from numpy.typing import ArrayLike

__all__ = ["db", "sigma_figure", "sigma_plot"]


def db(values: ArrayLike) -> np.ndarray:
    """20·log₁₀|x|, the thesis's dB scale for singular values.

    Examples
    --------
    >>> db([1.0, 10.0, 0.1])
    array([  0.,  20., -20.])
    """
    return 20.0 * np.log10(np.abs(np.asarray(values, dtype=float)))


def sigma_plot(ax: Axes, omega: ArrayLike, sigma: ArrayLike, label: str, *,
               style: str = "-", color: str | None = None, all_values: bool = True) -> None:
    """Draw singular values (one line each, or only σ̄ and σ̲) against frequency."""
    sigma = np.atleast_2d(np.asarray(sigma, dtype=float).T).T
    last = sigma.shape[1] - 1
    columns: Sequence[int] = range(last + 1) if all_values else sorted({0, last})
    for k, column in enumerate(columns):
        lines = ax.semilogx(omega, db(sigma[:, column]), style, color=color,
                            label=label if k == 0 else None)
        color = lines[0].get_color()


def sigma_figure(title: str, *, ylabel: str = "Singular values (dB)") -> tuple[Figure, Axes]:
    """A figure with the thesis's axes: log frequency (rad/s) and dB."""
    fig, ax = plt.subplots(figsize=(7.0, 4.2), layout="constrained")
    ax.set_title(title)
    ax.set_xlabel("Frequency (rad/s)")
    ax.set_ylabel(ylabel)
    ax.grid(True, which="both", alpha=0.3)
    return fig, ax
