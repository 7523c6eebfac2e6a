"""cltr imports and works with slycot unavailable (it is only a peer for tests and benchmarks)."""

from __future__ import annotations

import subprocess
import sys
import textwrap

SCRIPT = textwrap.dedent("""
    import sys
    sys.modules["slycot"] = None          # any `import slycot` now raises ImportError
    import control as ct
    import numpy as np
    import cltr
    G = ct.ss(ct.tf([1.0], [1.0, 2e-3, 1.0]))
    assert abs(cltr.hinf_norm(G).norm - 500.00025) < 1e-3
    P = cltr.augment(ct.tf([10.0], [1.0, 1.0]), ws=ct.tf([1.0], [1.0, 0.01]), wt=0.5)
    design = cltr.hinf_cltr(P, tol=1e-3)
    assert design.recovery == "perfect"
    assert design.recovery_error <= 1e-8 * design.closed_loop_norm
    assert cltr.compare_systems(G, ct.similarity_transform(G, [[0.0, 1.0], [1.0, 1.0]])).equivalent
    Gz = ct.c2d(ct.ss(ct.tf([1.0, 2.0], [1.0, 4.0, 3.0])), 0.1)
    assert cltr.discrete_lqg_ltr(Gz, [[1.0, 1.0]], 1.0).recovery == "perfect"
    print("ok without slycot")
""")


def test_cltr_works_when_slycot_cannot_be_imported():
    result = subprocess.run([sys.executable, "-c", SCRIPT], capture_output=True, text=True,
                            timeout=300)
    assert result.returncode == 0, result.stderr
    assert "ok without slycot" in result.stdout
