#!/usr/bin/env bash
# Serve the explorers (notebook 07) as a dashboard on this machine: http://127.0.0.1:${MSDS_PORT:-8866}/
# Works offline: Voila serves the widget JavaScript itself.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$ROOT/scripts/env.sh"
cd "$ROOT"
PORT="${MSDS_PORT:-8866}"
echo "msds: the dashboard is at http://127.0.0.1:$PORT/ (Ctrl-C stops it)" >&2
# Cells tagged remove-dashboard (the exercises: MyST directives the book renders and Voila would show raw)
# are left out of the dashboard.
exec "$VENV/bin/voila" notebooks/07_explorers.ipynb --no-browser --port="$PORT" --Voila.ip=127.0.0.1 \
  --TagRemovePreprocessor.enabled=True --TagRemovePreprocessor.remove_cell_tags=remove-dashboard "$@"
