#!/usr/bin/env bash
# Install Debian's Chromium for the browser tests when it is missing (needs root and apt-get).
# Never downloads a browser of its own: Playwright drives /usr/bin/chromium.
set -uo pipefail
if command -v chromium >/dev/null 2>&1; then exit 0; fi
if command -v apt-get >/dev/null 2>&1 && [ "$(id -u)" = 0 ]; then
  echo "msds: installing Debian's chromium for the browser tests" >&2
  (apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium) >/dev/null 2>&1 \
    || echo "msds: could not install chromium; the browser tests will be skipped" >&2
else
  echo "msds: chromium not found and cannot be installed here; the browser tests will be skipped" >&2
fi
exit 0
