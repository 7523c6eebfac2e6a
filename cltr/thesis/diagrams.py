"""The block diagrams of chapters 2 and 3, drawn by code (matplotlib), with the thesis's labels.

Each ``fig_*`` function draws one thesis figure on a new matplotlib figure and
returns it. :class:`Diagram` is the small drawing vocabulary they share:
blocks, summing junctions, arrows and labelled signal lines on a unit grid.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import matplotlib.pyplot as plt
from matplotlib.figure import Figure
from matplotlib.patches import Circle, FancyArrowPatch, Rectangle

__all__ = ["DIAGRAMS", "Diagram"]

Point = tuple[float, float]


class Diagram:
    """A block diagram on a grid: ``block``, ``junction``, ``wire`` (arrowed polyline)."""

    def __init__(self, width: float, height: float, title: str) -> None:
        self.figure, self.ax = plt.subplots(figsize=(0.9 * width, 0.9 * height),
                                            layout="constrained")
        self.ax.set_xlim(0, width)
        self.ax.set_ylim(0, height)
        self.ax.set_aspect("equal")
        self.ax.axis("off")
        self.ax.set_title(title, fontsize=11)

    def block(self, x: float, y: float, label: str, width: float = 1.4,
              height: float = 0.8) -> None:
        """A box centred at (x, y)."""
        self.ax.add_patch(Rectangle((x - width / 2, y - height / 2), width, height, fill=False,
                                    linewidth=1.4))
        self.ax.text(x, y, label, ha="center", va="center", fontsize=10)

    def junction(self, x: float, y: float, signs: str = "") -> None:
        """A summing junction at (x, y); ``signs`` like "+-" are drawn beside it."""
        self.ax.add_patch(Circle((x, y), 0.18, fill=False, linewidth=1.4))
        places = ((-0.3, 0.22), (0.22, -0.32), (0.22, 0.3))[:len(signs)]
        for sign, (dx, dy) in zip(signs, places, strict=True):
            self.ax.text(x + dx, y + dy, sign, fontsize=9, ha="center", va="center")

    def wire(self, points: Sequence[Point], label: str = "", at: int = 0,
             arrow: bool = True, offset: Point = (0.0, 0.22)) -> None:
        """A polyline through ``points``, arrowed at its end, labelled beside segment ``at``."""
        self.ax.plot([p[0] for p in points], [p[1] for p in points], color="k", linewidth=1.2)
        if arrow:
            self.ax.add_patch(FancyArrowPatch(points[-2], points[-1], arrowstyle="-|>",
                                              mutation_scale=12, color="k", linewidth=1.2))
        if label:
            (x0, y0), (x1, y1) = points[at], points[at + 1]
            self.ax.text((x0 + x1) / 2 + offset[0], (y0 + y1) / 2 + offset[1], label,
                         ha="center", va="center", fontsize=10, style="italic")


def fig_2_1() -> Figure:
    """Fig. 2.1 Standard feedback control system: u = K(s)e, e = r − y, y = Gu + d, noise n."""
    d = Diagram(11, 3.6, "Fig. 2.1 Standard feedback control system")
    d.wire([(0.3, 2), (1.3, 2)], "r")
    d.junction(1.5, 2, "+-")
    d.wire([(1.7, 2), (3.0, 2)], "e")
    d.block(3.7, 2, "K(s)")
    d.wire([(4.4, 2), (5.6, 2)], "u")
    d.block(6.3, 2, "G(s)")
    d.wire([(7.0, 2), (7.8, 2)])
    d.junction(8.0, 2, "+")
    d.wire([(8.0, 3.3), (8.0, 2.2)], "d", offset=(0.25, 0.0))
    d.wire([(8.2, 2), (10.6, 2)], "y", at=0, offset=(1.0, 0.22))
    d.wire([(9.2, 2), (9.2, 0.6), (8.2, 0.6)], arrow=True)
    d.junction(8.0, 0.6, "+")
    d.wire([(8.0, -0.0 + 0.05), (8.0, 0.4)], arrow=True)
    d.ax.text(8.3, 0.12, "n", fontsize=10, style="italic")
    d.wire([(7.8, 0.6), (1.5, 0.6), (1.5, 1.8)])
    return d.figure


def fig_2_5() -> Figure:
    """Fig. 2.5 LQG/LTR compensator: x̂' = (A − BK_c − K_fC)x̂ + K_f e, u = K_c x̂ (2.4.2.2)."""
    d = Diagram(12, 4.6, "Fig. 2.5 LQG/LTR compensator (the dashed box is K(s))")
    d.ax.add_patch(Rectangle((2.1, 0.8), 6.6, 3.0, fill=False, linestyle="--", linewidth=1.0))
    d.wire([(0.2, 1.5), (1.2, 1.5)], "r")
    d.junction(1.4, 1.5, "+-")
    d.wire([(1.6, 1.5), (2.4, 1.5)], "e")
    d.block(2.95, 1.5, "K_f", width=0.9)
    d.wire([(3.4, 1.5), (4.2, 1.5)])
    d.junction(4.4, 1.5, "++")
    d.wire([(4.6, 1.5), (5.2, 1.5)])
    d.block(5.7, 1.5, "1/s", width=0.8)
    d.wire([(6.1, 1.5), (7.3, 1.5)], "x̂", offset=(-0.3, 0.22))
    d.block(7.8, 1.5, "K_c", width=0.8)
    d.wire([(6.6, 1.5), (6.6, 3.1), (5.7, 3.1)])
    d.block(4.4, 3.1, "A − BK_c − K_fC", width=2.6)
    d.wire([(4.4, 2.7), (4.4, 1.7)])
    d.wire([(8.2, 1.5), (9.7, 1.5)], "u")
    d.block(10.3, 1.5, "G(s)", width=1.0)
    d.wire([(10.8, 1.5), (11.6, 1.5), (11.6, 0.3), (1.4, 0.3), (1.4, 1.3)], "y", at=1,
           offset=(0.25, 0.0))
    return d.figure


def fig_2_6() -> Figure:
    """Fig. 2.6 Target feedback loop: L(s) = K_c(sI − A)⁻¹B broken at the plant input."""
    d = Diagram(10, 3.2, "Fig. 2.6 Target feedback loop L(s) = K_c(sI − A)⁻¹B")
    d.wire([(0.3, 1.8), (1.3, 1.8)], "r")
    d.junction(1.5, 1.8, "+-")
    d.wire([(1.7, 1.8), (3.0, 1.8)])
    d.block(3.8, 1.8, "B", width=1.0)
    d.wire([(4.3, 1.8), (5.2, 1.8)])
    d.block(6.1, 1.8, "(sI − A)⁻¹", width=1.6)
    d.wire([(6.9, 1.8), (8.0, 1.8)], "x")
    d.block(8.6, 1.8, "K_c", width=1.0)
    d.wire([(9.1, 1.8), (9.6, 1.8), (9.6, 0.5), (1.5, 0.5), (1.5, 1.6)])
    return d.figure


def fig_2_7() -> Figure:
    """Fig. 2.7 Linear fractional transformation: T_zw = F_l(P, K) (eq. 2.5.1-4)."""
    d = Diagram(8, 4.4, "Fig. 2.7 Linear fractional transformation F_l(P, K)")
    d.block(4, 3.0, "P(s)", width=2.4, height=1.6)
    d.wire([(0.6, 3.4), (2.8, 3.4)], "w")
    d.wire([(5.2, 3.4), (7.4, 3.4)], "z")
    d.block(4, 0.8, "K(s)", width=1.6)
    d.wire([(5.2, 2.6), (6.4, 2.6), (6.4, 0.8), (4.8, 0.8)], "y", at=1, offset=(0.3, 0.0))
    d.wire([(3.2, 0.8), (1.6, 0.8), (1.6, 2.6), (2.8, 2.6)], "u", at=1, offset=(-0.3, 0.0))
    return d.figure


def fig_2_8() -> Figure:
    """Fig. 2.8 Weighted performance and robustness problem: z = [W₁e; W₂y] (section 2.5.4)."""
    d = Diagram(12, 5.2, "Fig. 2.8 Weighted performance and robustness problem")
    d.wire([(0.2, 2.6), (1.2, 2.6)], "r")
    d.junction(1.4, 2.6, "+-")
    d.wire([(1.6, 2.6), (3.2, 2.6)], "e", offset=(-0.4, 0.22))
    d.block(3.9, 2.6, "K(s)", width=1.2)
    d.wire([(4.5, 2.6), (6.1, 2.6)], "u")
    d.block(6.8, 2.6, "G(s)", width=1.2)
    d.wire([(7.4, 2.6), (9.3, 2.6)], "y")
    d.wire([(8.6, 2.6), (8.6, 1.2), (1.4, 1.2), (1.4, 2.4)])
    d.wire([(2.4, 2.6), (2.4, 4.2), (4.8, 4.2)])
    d.block(5.5, 4.2, "W₁(s)", width=1.2)
    d.wire([(6.1, 4.2), (11.6, 4.2)], "z₁ = W₁e", offset=(2.5, 0.22))
    d.wire([(8.6, 2.6), (8.6, 3.4), (9.6, 3.4)])
    d.block(10.3, 3.4, "W₂(s)", width=1.2)
    d.wire([(10.9, 3.4), (11.6, 3.4)])
    d.ax.text(11.0, 3.0, "z₂ = W₂y", fontsize=10, style="italic")
    return d.figure


def fig_2_9() -> Figure:
    """Fig. 2.9 H∞/CLTR controller structure: observer (K_f) and H∞ state feedback (K_c)."""
    d = Diagram(10, 5.4, "Fig. 2.9 H∞/CLTR controller structure")
    d.block(5, 4.2, "P(s)", width=2.4, height=1.4)
    d.wire([(0.6, 4.5), (3.8, 4.5)], "w")
    d.wire([(6.2, 4.5), (9.4, 4.5)], "z")
    d.ax.add_patch(Rectangle((2.2, 0.3), 5.6, 2.5, fill=False, linestyle="--", linewidth=1.0))
    d.ax.text(7.0, 2.5, "K(s)", fontsize=10)
    d.wire([(6.2, 3.9), (8.6, 3.9), (8.6, 1.6), (7.4, 1.6)], "y", at=1, offset=(0.3, 0.0))
    d.block(6.5, 1.6, "observer\nx̂' = Ax̂ + B₂u\n+ K_f(y − C₂x̂)", width=1.8, height=1.3)
    d.wire([(5.6, 1.6), (4.6, 1.6)], "x̂")
    d.block(3.9, 1.6, "−K_c", width=1.2)
    d.wire([(3.3, 1.6), (1.4, 1.6), (1.4, 3.9), (3.8, 3.9)], "u", at=1, offset=(-0.3, 0.0))
    d.wire([(1.4, 0.8), (6.5, 0.8), (6.5, 0.95)], arrow=True)
    return d.figure


def fig_3_5() -> Figure:
    """Fig. 3.5 State feedback with a unit-step delay: u(k) = −K_c x̂(k|k−1) (section 3.4.2)."""
    d = Diagram(11, 3.4, "Fig. 3.5 State feedback control with a unit-step delay")
    d.wire([(0.3, 2), (1.3, 2)], "r")
    d.junction(1.5, 2, "+-")
    d.wire([(1.7, 2), (2.9, 2)])
    d.block(3.6, 2, "z⁻¹", width=1.0)
    d.wire([(4.1, 2), (5.1, 2)], "u")
    d.block(5.7, 2, "B", width=0.8)
    d.wire([(6.1, 2), (6.9, 2)])
    d.block(7.8, 2, "(zI − A)⁻¹", width=1.6)
    d.wire([(8.6, 2), (9.6, 2)], "x")
    d.block(10.1, 2, "K_c", width=0.8)
    d.wire([(10.5, 2), (10.8, 2), (10.8, 0.6), (1.5, 0.6), (1.5, 1.8)])
    return d.figure


def fig_3_6() -> Figure:
    """Fig. 3.6 LQG/LTR compensator with a current estimator (section 3.4.1), regulator form."""
    d = Diagram(12, 5.0, "Fig. 3.6 LQG/LTR compensator with a current estimator")
    d.ax.add_patch(Rectangle((0.9, 0.8), 8.0, 3.8, fill=False, linestyle="--", linewidth=1.0))
    d.junction(1.6, 1.5, "-+")
    d.wire([(1.8, 1.5), (2.6, 1.5)])
    d.block(3.2, 1.5, "K_f", width=1.0)
    d.wire([(3.7, 1.5), (4.6, 1.5)])
    d.junction(4.8, 1.5, "++")
    d.wire([(5.0, 1.5), (6.5, 1.5)], "x̂(k|k)")
    d.block(7.1, 1.5, "−K_c", width=1.0)
    d.wire([(7.6, 1.5), (9.8, 1.5)], "u(k)", offset=(0.8, 0.22))
    d.block(10.5, 1.5, "G(z)", width=1.2)
    d.wire([(11.1, 1.5), (11.6, 1.5), (11.6, 0.3), (1.6, 0.3), (1.6, 1.3)], "y(k)", at=1,
           offset=(0.35, 0.0))
    d.block(5.4, 3.8, "x̄(k) = z⁻¹[A x̂(k|k) + B u(k)]", width=3.8)
    d.wire([(8.3, 1.5), (8.3, 3.8), (7.3, 3.8)])
    d.wire([(3.5, 3.8), (2.4, 3.8)], "x̄(k)", offset=(0.0, 0.25))
    d.block(2.0, 3.8, "C", width=0.8)
    d.wire([(2.0, 3.4), (2.0, 2.6), (1.6, 2.6), (1.6, 1.7)])
    d.wire([(3.0, 3.8), (3.0, 2.8), (4.8, 2.8), (4.8, 1.7)])
    return d.figure


#: The diagrams by thesis figure number.
DIAGRAMS: dict[str, Callable[[], Figure]] = {
    "Fig. 2.1": fig_2_1, "Fig. 2.5": fig_2_5, "Fig. 2.6": fig_2_6, "Fig. 2.7": fig_2_7,
    "Fig. 2.8": fig_2_8, "Fig. 2.9": fig_2_9, "Fig. 3.5": fig_3_5, "Fig. 3.6": fig_3_6,
}
