"""The README's own-plant snippet runs as written."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np

README = Path(__file__).resolve().parents[1] / "README.md"


def own_plant_snippet() -> str:
    """The first Python block after the heading "Using `cltr` on your own plant"."""
    text = README.read_text()
    section = text[text.index("## Using `cltr` on your own plant"):]
    return re.search(r"```python\n(.*?)```", section, re.DOTALL).group(1)


def test_readme_snippet_runs_and_its_numbers_hold(capsys):
    namespace: dict[str, object] = {}
    exec(compile(own_plant_snippet(), "README.md", "exec"), namespace)
    assert np.isfinite(namespace["norm"])
    hinf = namespace["hinf"]
    assert hinf.gamma_lower <= hinf.gamma and hinf.closed_loop_norm <= hinf.gamma * (1 + 1e-6)
    assert "γ in [" in capsys.readouterr().out
    K, T = namespace["K"], namespace["T"]
    assert K.input_labels == ["e[0]"] and K.output_labels == ["u[0]"]
    assert abs(T.dcgain() - 1.0) < 1e-8              # the integral action the snippet asks for
    assert hinf.summary().startswith("HinfCLTRDesign")
