"""``python -m cltr.bench``: run the benchmarks (:func:`cltr.bench.main`)."""

from cltr.bench import main

raise SystemExit(main())
