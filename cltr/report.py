"""What a design says about itself: a one-line ``repr``, a ``summary()`` and ``save``.

Every design class of :mod:`cltr` derives from :class:`DesignReport`. The
report reads the fields the designs share (see the user's guide, "Reading a
design"):

- ``gamma`` and ``gamma_lower``: the proved bracket of the synthesis level γ (for
  H∞/CLTR, the state-feedback level of step 1); where D₁₂ is singular,
  ``regularized_gamma_lower`` is the lower end of the ε-family's bracket and
  ``gamma_lower`` the bound proved for the problem itself;
- ``closed_loop_norm``: the level reached, ‖T_zw‖∞ of ``closed_loop``, exact;
- ``recovery`` and ``recovery_error``: how the observer recovers the target, and
  the exact ‖T_c − T_cs‖∞ (H∞/CLTR) or ‖L − KG‖∞ (LQG/LTR);
- ``Kc``, ``Kf``: the gains; ``controller``: what to connect, with its signals named;
- ``warnings``: what the design warned about when it was made.
"""

from __future__ import annotations

import os
from typing import Any

import control as ct
import numpy as np

from cltr.storage import save_design

__all__ = ["DesignReport", "RecoveredDesign"]


def _number(value: float) -> str:
    return f"{value:.6g}"


def _stability_text(system: ct.StateSpace) -> str:
    """The slowest pole of ``system``: max Re p (continuous) or max ∣p∣ (discrete)."""
    poles = system.poles() if system.nstates else np.array([])
    if not poles.size:
        return "no poles"
    if ct.isdtime(system, strict=True):
        return f"{poles.size} poles, max |z| = {np.abs(poles).max():.6g}"
    return f"{poles.size} poles, max Re s = {poles.real.max():.6g}"


def _signals(system: ct.StateSpace) -> str:
    return f"{', '.join(system.input_labels)} → {', '.join(system.output_labels)}"


class DesignReport:
    """Mixin of the design dataclasses: a short ``repr``, ``summary()`` and ``save(path)``."""

    def _fields(self) -> dict[str, Any]:
        names = ("recovery", "gamma", "gamma_lower", "regularized_gamma_lower",
                 "closed_loop_norm", "recovery_error")
        return {name: getattr(self, name) for name in names if hasattr(self, name)}

    def __repr__(self) -> str:
        parts = []
        fields = self._fields()
        if "recovery" in fields:
            parts.append(f"recovery={fields['recovery']!r}")
        if "gamma" in fields:
            regularized = fields.get("regularized_gamma_lower")
            if regularized is None:
                parts.append(f"γ ∈ [{_number(fields.get('gamma_lower', 0.0))}, "
                             f"{_number(fields['gamma'])}]")
            else:
                parts.append(f"γ = {_number(fields['gamma'])} (ε-family bracket from "
                             f"{_number(regularized)}; optimum ≥ {_number(fields['gamma_lower'])})")
        for name in ("closed_loop_norm", "recovery_error"):
            if name in fields:
                parts.append(f"{name}={_number(fields[name])}")
        controller = getattr(self, "controller", None)
        if isinstance(controller, ct.StateSpace):
            parts.append(f"controller: {controller.nstates} states, {_signals(controller)}")
        count = len(getattr(self, "warnings", ()))
        if count:
            parts.append(f"{count} warning{'s' if count > 1 else ''}")
        return f"{type(self).__name__}({', '.join(parts)})"

    def summary(self) -> str:
        """A few lines: levels, norms, recovery, the gains' size, poles and warnings.

        ``print(design.summary())`` shows it.
        """
        fields = self._fields()
        doc = (type(self).__doc__ or "").strip().splitlines()
        lines = [f"{type(self).__name__}: {doc[0] if doc else ''}"]
        if "gamma" in fields:
            trials = getattr(self, "trials", None)
            if trials is None and hasattr(self, "state_feedback"):
                trials = self.state_feedback.trials
            tried = ""
            if trials:
                undecided = sum(t.outcome == "undecided" for t in trials)
                tried = f" ({len(trials)} levels tested, {undecided} undecided)"
            regularized = fields.get("regularized_gamma_lower")
            if regularized is None:
                lines.append(f"  synthesis level γ       {_number(fields['gamma'])}, "
                             f"proved bracket [{_number(fields.get('gamma_lower', 0.0))}, "
                             f"{_number(fields['gamma'])}]{tried}")
            else:
                lines.append(f"  synthesis level γ       {_number(fields['gamma'])}, bracket "
                             f"of the ε-regularized family (ε ≥ 1e-12) [{_number(regularized)}, "
                             f"{_number(fields['gamma'])}]{tried}")
                lines.append(f"  proved for the problem  optimum ≥ {_number(fields['gamma_lower'])}"
                             " (only the ε-family is bounded, D12 being singular or P12 "
                             "having a zero on the imaginary axis: the level reached is the "
                             "result)")
        if "closed_loop_norm" in fields:
            lines.append(f"  level reached           ‖closed loop‖∞ = "
                         f"{_number(fields['closed_loop_norm'])}")
        if "recovery" in fields:
            lines.append(f"  recovery                {fields['recovery']}")
        if "recovery_error" in fields:
            error = fields["recovery_error"]
            relative = ""
            if ("closed_loop_norm" in fields and fields["closed_loop_norm"] > 0
                    and np.isfinite(error)):
                relative = f" ({error / fields['closed_loop_norm']:.3g} × the level reached)"
            lines.append(f"  recovery error          {_number(error)}{relative}")
        for name in ("Kc", "Kf"):
            gain = getattr(self, name, None)
            if isinstance(gain, np.ndarray):
                size = _number(np.linalg.norm(gain, 2))
                lines.append(f"  ‖{name}‖₂{' ' * (17 - len(name))}{size}"
                             f" ({gain.shape[0]}×{gain.shape[1]})")
        controller = getattr(self, "controller", None)
        if isinstance(controller, ct.StateSpace):
            lines.append(f"  controller              {controller.nstates} states, "
                         f"{_signals(controller)}; {_stability_text(controller)}")
        closed = getattr(self, "closed_loop", None)
        if isinstance(closed, ct.StateSpace):
            lines.append(f"  closed loop             {_stability_text(closed)}")
        notes = getattr(self, "warnings", ())
        lines.append(f"  warnings                {len(notes) or 'none'}")
        lines.extend(f"    - {note}" for note in notes)
        return "\n".join(lines)

    def save(self, path: str | os.PathLike[str]) -> None:
        """Write the design to ``path`` (``.npz``); see :func:`cltr.storage.load_design`."""
        save_design(self, path)


class RecoveredDesign(DesignReport):
    """Mixin of the two-step designs: the γ bracket is that of the step-1 ``state_feedback``."""

    @property
    def gamma_lower(self) -> float:
        """The largest state-feedback level γ proved infeasible, the lower end of the bracket."""
        return self.state_feedback.gamma_lower

    @property
    def regularized_gamma_lower(self) -> float | None:
        """For a singular D₁₂, the ε-family's proved lower end at step 1 (``None`` otherwise)."""
        return getattr(self.state_feedback, "regularized_gamma_lower", None)
