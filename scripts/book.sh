#!/usr/bin/env bash
# Build the book: set up .venv if needed, execute every notebook, write HTML to _build/html.
#   bash scripts/book.sh            every notebook executed (as CI does), one progress line each
#   bash scripts/book.sh --cache    for authors: re-execute only notebooks whose code changed since the
#                                   last --cache build (Jupyter Book's cache, _build/.jupyter_cache);
#                                   after a change to msds/ itself, build without --cache
# Other arguments go to `jupyter-book build` (e.g. --builder singlehtml).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$ROOT/scripts/env.sh"
cd "$ROOT"
ARGS=()
for a in "$@"; do
  case "$a" in
    --cache) export MSDS_BOOK_EXECUTE=cache ;;
    *) ARGS+=("$a") ;;
  esac
done
"$VENV/bin/python" -m msds.symbolic.codegen --check
# The paper's studies (msds.reproduce.compute) are shared by notebooks 03-06 and the reproduction page:
# computed once per build and kept under _build/, keyed by a digest of msds's source and presets.
export MSDS_CACHE_DIR="${MSDS_CACHE_DIR:-$ROOT/_build/.msds-cache}"
# -W: warnings are errors; execution is forced in _config.yml (book/_ext/execution.py reads MSDS_BOOK_EXECUTE).
"$VENV/bin/jupyter-book" build . --all --toc book/_toc.yml --config _config.yml -W --keep-going --quiet ${ARGS[@]+"${ARGS[@]}"}
OUT="$ROOT/_build/html"
for a in ${ARGS[@]+"${ARGS[@]}"}; do [ "$a" = singlehtml ] && OUT="$ROOT/_build/singlehtml"; done
echo "msds: the book is at $OUT/index.html"
