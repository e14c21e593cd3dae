"""The dashboard (Voila serving notebook 07) in a real browser: widgets render, a slider moves, the plot
changes and no error shows."""

import os
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

import pytest

from browser import browser, free_port, require

ROOT = Path(__file__).resolve().parent.parent


@pytest.fixture(scope="module")
def dashboard():
    require("playwright", "voila")  # skips here, fails under CI
    port = free_port()
    env = {k: v for k, v in os.environ.items() if k != "MPLBACKEND"}
    voila = Path(sys.executable).parent / "voila"
    # The options of scripts/dashboard.sh (the test cannot exec the script: it sources the environment).
    proc = subprocess.Popen([str(voila), "notebooks/07_explorers.ipynb", "--no-browser", f"--port={port}",
                             "--Voila.ip=127.0.0.1", "--TagRemovePreprocessor.enabled=True",
                             "--TagRemovePreprocessor.remove_cell_tags=remove-dashboard"], cwd=ROOT, env=env,
                            stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, text=True)
    url = f"http://127.0.0.1:{port}/"
    deadline = time.time() + 120
    while time.time() < deadline:
        try:
            with urllib.request.urlopen(url, timeout=2):
                break
        except OSError:
            if proc.poll() is not None:
                pytest.fail("voila exited: " + proc.stdout.read()[-2000:])
            time.sleep(0.5)
    else:
        proc.kill()
        pytest.fail("voila did not start within 120 s")
    yield url
    proc.terminate()
    try:
        proc.wait(timeout=10)
    except subprocess.TimeoutExpired:
        proc.kill()


def test_slider_changes_the_plot(dashboard):
    with browser() as b:
        page = b.new_page()
        blocked, js_errors = [], []
        local = (dashboard, "data:", "blob:", "about:", "ws://127.0.0.1")

        def offline(route):  # a classroom without internet: every non-local request fails
            if route.request.url.startswith(local):
                route.continue_()
            else:
                blocked.append(route.request.url)
                route.abort()

        page.route("**/*", offline)
        page.on("pageerror", lambda e: js_errors.append(str(e)))
        page.goto(dashboard, wait_until="load", timeout=120000)
        page.wait_for_selector(".widget-slider .noUi-handle", timeout=120000)
        page.wait_for_function("() => document.querySelectorAll('.widget-image img, img.widget-image').length >= 4",
                               timeout=120000)
        sel = ".widget-image img, img.widget-image"
        before = page.eval_on_selector_all(sel, "els => els.map(e => e.src)")
        handle = page.query_selector(".widget-slider .noUi-handle")  # the first explorer's delta slider
        handle.focus()
        for _ in range(4):
            page.keyboard.press("ArrowLeft")
        page.wait_for_function(f"(b) => document.querySelectorAll('{sel}')[0].src !== b", arg=before[0],
                               timeout=30000)
        after = page.eval_on_selector_all(sel, "els => els.map(e => e.src)")
        assert after[0] != before[0]          # the first plot changed
        text = page.inner_text("body")
        assert "Traceback" not in text and "invalid input" not in text and "Error" not in text
        # The texts of a live page: the explorers say they are live, not pictures; no raw MyST directives.
        assert "Each explorer below is live" in text and "appears as a picture" not in text
        assert "The picture shows" not in text  # the static captions stay out of the live page
        assert "{exercise}" not in text and "{solution}" not in text
        assert text.count("What to notice") >= 4
        assert js_errors == [], js_errors[:3]
        # Voila's template asks a CDN for the Font Awesome icon stylesheets only (cosmetic); nothing else.
        assert all("fontawesome" in u and u.endswith(".css") for u in blocked), blocked
