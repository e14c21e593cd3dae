#!/usr/bin/env bash
# Run the whole test suite: set up .venv if needed, then pytest (arguments are passed on).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$ROOT/scripts/env.sh"
cd "$ROOT"
bash "$ROOT/scripts/browser.sh"
# Two workers (pytest-xdist; the machine has two cores), a test file at a time on one worker: the book build and
# its browser tests on one, the other files spread over both, and last the notebook tests, which read the build's
# executed notebooks and figure data (a file needing the book waits for the same build: tests/conftest.py).
# MSDS_TEST_WORKERS=0 runs everything in this one process.
# --no-loadscope-reorder keeps the collection order (the book's browser tests first, its notebook tests last)
# instead of the largest files first.  --durations=15: the slowest tests are listed at the end (where the time goes).
exec "$VENV/bin/python" -m pytest -n "${MSDS_TEST_WORKERS:-2}" --dist loadfile --no-loadscope-reorder --durations=15 "$@"
