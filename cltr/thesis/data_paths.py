"""Where the repository's ``data/`` folder is."""

from __future__ import annotations

import os
from pathlib import Path

__all__ = ["data_dir"]


def data_dir() -> Path:
    """The repository's ``data/`` folder (override with the ``CLTR_DATA`` variable)."""
    return Path(os.environ.get("CLTR_DATA", Path(__file__).resolve().parents[2] / "data"))
