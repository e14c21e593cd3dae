#!/usr/bin/env bash
# The whole book as one PDF, offline: build the single-page HTML (reusing the notebooks' outputs from
# Jupyter Book's cache when they are there, see `bash scripts/book.sh --cache`; otherwise every notebook
# is executed once and cached), then print it with Debian's headless chromium through Playwright.
# Writes _build/html/msds-book.pdf (beside the HTML book, whose landing page names it) and _build/pdf/msds-book.pdf.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$ROOT/scripts/env.sh"
cd "$ROOT"
bash "$ROOT/scripts/browser.sh"
bash "$ROOT/scripts/book.sh" --cache --builder singlehtml
mkdir -p "$ROOT/_build/pdf" "$ROOT/_build/html"
"$VENV/bin/python" "$ROOT/scripts/print_pdf.py" "$ROOT/_build/singlehtml" "$ROOT/_build/pdf/msds-book.pdf"
cp "$ROOT/_build/pdf/msds-book.pdf" "$ROOT/_build/html/msds-book.pdf"
echo "msds: the PDF is at $ROOT/_build/html/msds-book.pdf (and _build/pdf/)"
