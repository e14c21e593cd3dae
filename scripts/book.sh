#!/usr/bin/env bash
# Build the book: set up .venv if needed, execute every notebook, write HTML to _build/html.
#   bash scripts/book.sh            every notebook executed (as CI does), one progress line each
#   bash scripts/book.sh --cache    for authors: re-execute only notebooks whose code changed since the
#                                   last --cache build (Jupyter Book's cache, _build/.jupyter_cache),
#                                   or every notebook after a change to msds/ or book/data
# Other arguments go to `jupyter-book build` (e.g. --builder singlehtml).
# The notebooks are executed first, in parallel (scripts/execute_book.py; MSDS_BOOK_JOBS processes, default
# one per core), into a Jupyter cache; the build then reads them from it (myst-nb's cache mode).
# MSDS_BOOK_JOBS=0 skips that pass: myst-nb executes each page as Sphinx reads it, one at a time.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$ROOT/scripts/env.sh"
cd "$ROOT"
ARGS=()
KEEP=""
CACHE=""
for a in "$@"; do
  case "$a" in
    --cache) export MSDS_BOOK_EXECUTE=cache; KEEP=1 ;;
    *) ARGS+=("$a") ;;
  esac
done
# The paper's studies (msds.reproduce.compute) are shared by notebooks 03-06 and the reproduction page:
# computed once per build and kept under _build/, keyed by a digest of msds's source and presets.
export MSDS_CACHE_DIR="${MSDS_CACHE_DIR:-$ROOT/_build/.msds-cache}"
# Each notebook also writes its figure data (JSON) into MSDS_NOTEBOOK_DATA: the test suite compares them, and the
# executed notebooks' figures (_build/jupyter_execute), with its references (tests/test_notebooks.py).  A build
# that executes every page starts the default folder afresh.
if [ -z "${MSDS_NOTEBOOK_DATA:-}" ]; then
  export MSDS_NOTEBOOK_DATA="$ROOT/_build/notebook-data"
  [ -z "$KEEP" ] && rm -rf "$MSDS_NOTEBOOK_DATA"
fi
if [ "${MSDS_BOOK_JOBS:-}" != 0 ]; then
  # A fresh cache of this build's own (every page executed), or, with --cache, the authors' cache kept.
  CACHE="$ROOT/_build/.jupyter_cache-build"
  [ -n "$KEEP" ] && CACHE="$ROOT/_build/.jupyter_cache"
  MSDS_BOOK_T0="$(date +%s)"
  export MSDS_BOOK_T0
  "$VENV/bin/python" "$ROOT/scripts/execute_book.py" --cache-path "$CACHE" ${KEEP:+--keep}
  export MSDS_BOOK_EXECUTE=cache MSDS_BOOK_CACHE_PATH="$CACHE"
fi
# The generated code's check (about 8 s of SymPy) runs beside the build, which is one process and leaves the
# other core idle (beside the notebooks' execution it would take a core from them); its result is waited for
# after the build, and a failure fails the command.  MSDS_BOOK_CODEGEN_CHECK=0 skips it (the test suite's build
# does: tests/test_codegen.py checks the same in that session).
CHECK=""
if [ "${MSDS_BOOK_CODEGEN_CHECK:-1}" != 0 ]; then
  "$VENV/bin/python" -m msds.symbolic.codegen --check &
  CHECK=$!
fi
# -W: warnings are errors.  Without the pre-pass (MSDS_BOOK_JOBS=0) execution is forced in _config.yml
# (book/_ext/execution.py reads MSDS_BOOK_EXECUTE).
"$VENV/bin/jupyter-book" build . --all --toc book/_toc.yml --config _config.yml -W --keep-going --quiet ${ARGS[@]+"${ARGS[@]}"}
if [ -n "$CHECK" ]; then
  wait "$CHECK" || { echo "msds: msds/generated is not what msds.symbolic.codegen writes (see above)" >&2; exit 1; }
fi
if [ -n "${CACHE:-}" ]; then  # the executed notebooks, with their outputs (see scripts/execute_book.py)
  "$VENV/bin/python" "$ROOT/scripts/execute_book.py" --cache-path "$CACHE" --write-executed "$ROOT/_build/jupyter_execute"
fi
OUT="$ROOT/_build/html"
for a in ${ARGS[@]+"${ARGS[@]}"}; do [ "$a" = singlehtml ] && OUT="$ROOT/_build/singlehtml"; done
echo "msds: the book is at $OUT/index.html"
