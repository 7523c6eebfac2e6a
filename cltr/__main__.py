"""``python -m cltr COMMAND``: the package's command line.

Commands
--------
reproduce
    Regenerate every thesis figure and table as PNG, PDF and CSV
    (:mod:`cltr.thesis.reproduce`); ``python -m cltr reproduce --help`` explains it.
"""

from __future__ import annotations

import sys
from collections.abc import Sequence

COMMANDS = ("reproduce",)


def main(argv: Sequence[str] | None = None) -> int:
    """Dispatch to a command's own ``main``."""
    argv = list(sys.argv[1:] if argv is None else argv)
    if not argv or argv[0] not in COMMANDS:
        print("usage: python -m cltr {reproduce} [options]   (python -m cltr reproduce --help)")
        return 2
    from cltr.thesis import reproduce

    return reproduce.main(argv[1:])


if __name__ == "__main__":
    raise SystemExit(main())
