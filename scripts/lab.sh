#!/usr/bin/env bash
# Open the notebooks in JupyterLab, from .venv, on this machine only: edit a cell, re-run it, change a
# parameter.  Starts no browser (prints the URL to open); works offline (no update check, no news feed,
# no extension downloads).  MSDS_LAB_PORT picks the port (default 8888); Ctrl-C stops it.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$ROOT/scripts/env.sh"
cd "$ROOT/notebooks"
PORT="${MSDS_LAB_PORT:-8888}"
ROOT_FLAG=()
if [ "$(id -u)" = 0 ]; then ROOT_FLAG=(--allow-root); fi  # containers run as root
TOKEN="$("$VENV/bin/python" -c 'import secrets; print(secrets.token_hex(16))')"
echo "msds: JupyterLab on the notebooks: http://127.0.0.1:$PORT/lab?token=$TOKEN (Ctrl-C stops it)" >&2
exec "$VENV/bin/jupyter-lab" --no-browser --ip=127.0.0.1 --port="$PORT" --ServerApp.port_retries=0 \
  --ServerApp.root_dir="$ROOT/notebooks" --IdentityProvider.token="$TOKEN" \
  --LabApp.check_for_updates_class=jupyterlab.NeverCheckForUpdate --LabApp.news_url=None \
  --LabApp.extension_manager=readonly ${ROOT_FLAG[@]+"${ROOT_FLAG[@]}"} "$@"
