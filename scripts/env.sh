#!/usr/bin/env bash
# Create (once) and update (when the pins change) the project's virtual environment in .venv.
# Sourced by scripts/book.sh and scripts/test.sh; prints nothing when the environment is current.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
VENV="$ROOT/.venv"
PY="${MSDS_PYTHON:-python3}"

if [ ! -x "$VENV/bin/python" ]; then
  echo "msds: creating the virtual environment in $VENV" >&2
  if ! "$PY" -m venv "$VENV" 2>/dev/null; then
    # Debian ships ensurepip separately; install it when we may.
    rm -rf "$VENV"
    if command -v apt-get >/dev/null && [ "$(id -u)" = 0 ]; then
      ver="$("$PY" -c 'import sys; print(f"{sys.version_info[0]}.{sys.version_info[1]}")')"
      apt-get update -qq && apt-get install -y -qq "python${ver}-venv" >/dev/null
      "$PY" -m venv "$VENV"
    else
      echo "msds: '$PY -m venv' failed; install the venv module (Debian: apt-get install python3-venv)" >&2
      exit 1
    fi
  fi
fi

STAMP="$VENV/.msds-installed"
WANT="$(cat "$ROOT/requirements.txt" "$ROOT/pyproject.toml" | sha256sum | cut -d' ' -f1)"
if [ ! -f "$STAMP" ] || [ "$(cat "$STAMP")" != "$WANT" ]; then
  echo "msds: installing the pinned requirements (requirements.txt)" >&2
  "$VENV/bin/python" -m pip install -q --disable-pip-version-check -r "$ROOT/requirements.txt"
  "$VENV/bin/python" -m pip install -q --disable-pip-version-check --no-deps --no-build-isolation -e "$ROOT"
  echo "$WANT" > "$STAMP"
fi
# Kernels started from .venv (book build, tests, JupyterLab, the dashboard) would each print "Kernel is
# running over TCP without encryption": the kernel and its client talk over 127.0.0.1 on this machine,
# and the messages are signed with a per-kernel key.  Keep the kernel application's own log to errors.
KCONF="$VENV/etc/ipython/ipython_kernel_config.json"
if [ ! -f "$KCONF" ]; then
  mkdir -p "$(dirname "$KCONF")"
  echo '{"IPKernelApp": {"log_level": "ERROR"}}' > "$KCONF"
fi
# One BLAS thread: small dense eigen-solves are far slower with two here.
export OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1 MKL_NUM_THREADS=1
# No MPLBACKEND here: notebook kernels must use the inline backend to display figures.
export PYDEVD_DISABLE_FILE_VALIDATION=1
