#!/usr/bin/env bash
# Run the whole test suite: set up .venv if needed, then pytest (arguments are passed on).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$ROOT/scripts/env.sh"
cd "$ROOT"
bash "$ROOT/scripts/browser.sh"
exec "$VENV/bin/python" -m pytest "$@"
