"""The bench's profile breakdown, which the performance page shows where a target is missed."""

from __future__ import annotations

import control as ct

from cltr.bench import PROFILE_ROWS, profile_breakdown
from cltr.norms import hinf_norm


def test_profile_breakdown_lists_cltr_functions_by_share_with_calls_per_call():
    G = ct.ss(ct.tf([1.0], [1.0, 0.02, 1.0]))
    profile = profile_breakdown(lambda: hinf_norm(G), repeats=3)
    rows = profile["rows"]
    assert profile["seconds_per_call"] > 0 and 0 < len(rows) <= PROFILE_ROWS
    shares = [row["share"] for row in rows]
    assert shares == sorted(shares, reverse=True) and all(0 < s <= 1 for s in shares)
    top = rows[0]
    assert top["function"] == "cltr/norms:hinf_norm" and top["calls"] == 1
    assert all(row["function"].split("/")[0] in ("cltr", "scipy", "slycot") for row in rows)
