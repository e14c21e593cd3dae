#!/usr/bin/env bash
# Run the whole test suite: set up .venv if needed, then pytest (arguments are passed on).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$ROOT/scripts/env.sh"
cd "$ROOT"
bash "$ROOT/scripts/browser.sh"
# Two workers (pytest-xdist; the machine has two cores): the book build and its browser tests on one, the other
# tests spread over both (tests/conftest.py groups what shares a session fixture).  MSDS_TEST_WORKERS=0 runs
# everything in this one process.
exec "$VENV/bin/python" -m pytest -n "${MSDS_TEST_WORKERS:-2}" --dist loadgroup "$@"
