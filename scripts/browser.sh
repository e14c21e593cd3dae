#!/usr/bin/env bash
# Install Debian's Chromium for the browser tests when it is missing (needs root and apt-get).
# Never downloads a browser of its own: Playwright drives /usr/bin/chromium.
# Exit status: 0 when chromium is available; when it is not, 1 under CI (the CI variable set: the browser
# tests are the only ones that build the book and serve the dashboard, so CI must not pass without them)
# and 0 elsewhere (the browser tests then skip, saying why).
set -uo pipefail
if command -v chromium >/dev/null 2>&1 || command -v chromium-browser >/dev/null 2>&1; then exit 0; fi
why="chromium not found and cannot be installed here (needs root and apt-get)"
if command -v apt-get >/dev/null 2>&1 && [ "$(id -u)" = 0 ]; then
  echo "msds: installing Debian's chromium for the browser tests" >&2
  log="$(mktemp)"
  if (apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium) >"$log" 2>&1 \
      && command -v chromium >/dev/null 2>&1; then
    rm -f "$log"
    exit 0
  fi
  why="could not install chromium with apt-get: $(tail -n 1 "$log")"
  rm -f "$log"
fi
if [ -n "${CI:-}" ]; then
  echo "msds: error: $why; CI needs the browser tests" >&2
  exit 1
fi
echo "msds: $why; the browser tests will be skipped" >&2
exit 0
