"""`python -m bench`: every benchmark, written to results/bench.md (see bench/runner.py).

The thread limits are set before numpy is imported anywhere, so that the
BLAS behind numpy and scipy runs on the one core the benchmarks are pinned to.
"""

import os
import sys

for _name in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ[_name] = "1"

from bench.runner import main  # noqa: E402

sys.exit(main())
