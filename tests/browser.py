"""Helpers for the browser tests: a localhost static server and a headless Chromium driven by Playwright."""

import contextlib
import functools
import http.server
import importlib.util
import os
import shutil
import socket
import threading

import pytest

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
#: Flags for a root, offline, headless Chromium (no background traffic to the outside).
FLAGS = ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking",
         "--disable-component-update", "--disable-sync", "--disable-default-apps", "--disable-extensions"]


def free_port():
    """A TCP port on 127.0.0.1 that is free now (for a server the test starts)."""
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def unavailable(*modules):
    """Why the browser tests cannot run here, or None."""
    for m in modules:
        if importlib.util.find_spec(m) is None:
            return f"the Python package {m!r} is not installed"
    if CHROMIUM is None:
        return "Debian's chromium is not installed (scripts/browser.sh installs it when run as root)"
    return None


def require(*modules):
    """Skip when a browser test cannot run here, except under CI (``CI`` set): there it fails with the reason,
    because these are the only tests that build the book and serve the dashboard."""
    why = unavailable(*modules)
    if why is None:
        return
    if os.environ.get("CI"):
        pytest.fail(f"CI is set and {why}: the browser tests must run in CI", pytrace=False)
    pytest.skip(why)


@contextlib.contextmanager
def serve(directory):
    """Serve ``directory`` on 127.0.0.1 (a free port); yields the base URL."""

    class Quiet(http.server.SimpleHTTPRequestHandler):
        def log_message(self, *args):
            pass

    srv = http.server.ThreadingHTTPServer(("127.0.0.1", 0), functools.partial(Quiet, directory=str(directory)))
    th = threading.Thread(target=srv.serve_forever, daemon=True)
    th.start()
    try:
        yield f"http://127.0.0.1:{srv.server_address[1]}"
    finally:
        srv.shutdown()
        srv.server_close()


#: Resolves with "" once MathJax 3 has typeset the page (its startup promise), else with why not: MathJax absent
#: (the page has no math, or its script did not load), nothing typeset, or not done within ``ms`` milliseconds.
_MATH_TYPESET = """async (ms) => {
  if (!(window.MathJax && MathJax.startup && MathJax.startup.promise)) return 'MathJax 3 is not loaded';
  const late = new Promise(done => setTimeout(() => done(`MathJax did not finish typesetting in ${ms} ms`), ms));
  const typeset = MathJax.startup.promise.then(
    () => document.querySelector('mjx-container') ? '' : 'MathJax typeset nothing');
  return await Promise.race([typeset, late]);
}"""


def wait_for_math(page, timeout_ms=60000):
    """Wait until MathJax has typeset the loaded ``page``; returns "" when it has, else the reason it has not.

    MathJax 3 (loaded with ``defer``) typesets after the page's "load" event, and moves the layout while it does,
    so a check of the layout, or a click, waits for it first."""
    return page.evaluate(_MATH_TYPESET, timeout_ms)


@contextlib.contextmanager
def browser():
    """A headless Chromium (Debian's) under Playwright."""
    from playwright.sync_api import sync_playwright

    with sync_playwright() as p:
        b = p.chromium.launch(executable_path=CHROMIUM, headless=True, args=FLAGS)
        try:
            yield b
        finally:
            b.close()
