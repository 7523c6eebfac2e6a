"""The bench's profile breakdown, which the performance page shows where a target is missed."""

from __future__ import annotations

import control as ct

from cltr.bench import PROFILE_ROWS, profile_breakdown
from cltr.norms import hinf_norm


def test_profile_breakdown_lists_functions_by_own_time_with_calls_per_call():
    G = ct.ss(ct.tf([1.0], [1.0, 0.02, 1.0]))
    profile = profile_breakdown(lambda: hinf_norm(G), repeats=3)
    rows = profile["rows"]
    assert profile["seconds_per_call"] > 0 and 0 < len(rows) <= PROFILE_ROWS
    own = [row["own"] for row in rows]
    assert own == sorted(own, reverse=True)
    assert all(0 <= row["own"] <= row["share"] <= 1 and row["calls"] > 0 for row in rows)
    assert all(row["function"].split("/")[0] in ("cltr", "numpy", "scipy", "slycot")
               for row in rows)
    assert any(row["function"].startswith("cltr/norms:") for row in rows)
