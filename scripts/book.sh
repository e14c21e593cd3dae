#!/usr/bin/env bash
# Build the book: set up .venv if needed, execute every notebook, write HTML to _build/html.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$ROOT/scripts/env.sh"
cd "$ROOT"
"$VENV/bin/python" -m msds.symbolic.codegen --check
# -W: warnings are errors; execution is forced in _config.yml.
"$VENV/bin/jupyter-book" build . --all --toc book/_toc.yml --config _config.yml -W --keep-going --quiet "$@"
echo "msds: the book is at $ROOT/_build/html/index.html"
