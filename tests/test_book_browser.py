"""The built book in a real browser: every page loads offline, every figure loads, the math is typeset,
and no output cell shows an error.

Builds the book once (about 3 minutes) unless MSDS_BOOK_HTML names an existing build to check.
"""

import os
import subprocess
import sys
from pathlib import Path

import pytest

from browser import browser, require, serve

ROOT = Path(__file__).resolve().parent.parent


@pytest.fixture(scope="session")
def book_html():
    require("playwright")  # before the 3-minute build: skips here, fails under CI
    given = os.environ.get("MSDS_BOOK_HTML")
    if given:
        return Path(given)
    jb = Path(sys.executable).parent / "jupyter-book"
    env = {k: v for k, v in os.environ.items() if k != "MPLBACKEND"}
    r = subprocess.run([str(jb), "build", ".", "--all", "--toc", "book/_toc.yml", "--config", "_config.yml", "-W",
                        "--keep-going", "--quiet"], cwd=ROOT, capture_output=True, text=True, env=env)
    assert r.returncode == 0, (r.stdout + r.stderr)[-4000:]
    return ROOT / "_build" / "html"


def pages(html):
    skip = {"genindex.html", "search.html", "py-modindex.html", "index.html"}  # index.html: a redirect stub
    return sorted(p for p in html.rglob("*.html") if p.name not in skip and "_static" not in p.parts
                  and "_sources" not in p.parts and not any(part.startswith(".") for part in p.parts))


def test_every_page_in_a_real_browser(book_html):
    all_pages = pages(book_html)
    assert len(all_pages) >= 12  # intro, 6 notebooks, 5 reference pages
    with serve(book_html) as base, browser() as b:
        for path in all_pages:
            rel = path.relative_to(book_html).as_posix()
            page = b.new_page()
            outside, failed, js_errors = [], [], []
            local = (base, "data:", "about:", "blob:")  # anything else would need the network
            page.on("request", lambda req: None if req.url.startswith(local) else outside.append(req.url))
            page.on("response", lambda res: failed.append((res.status, res.url)) if res.status >= 400 else None)
            page.on("pageerror", lambda exc: js_errors.append(str(exc)))
            resp = page.goto(f"{base}/{rel}", wait_until="load")
            assert resp is not None and resp.status == 200, rel
            broken = page.eval_on_selector_all(
                "img", "els => els.filter(e => !(e.complete && e.naturalWidth > 0)).map(e => e.src)")
            assert broken == [], (rel, broken)
            if page.query_selector(".math"):
                page.wait_for_function(
                    "() => window.MathJax && MathJax.Hub && MathJax.Hub.queue && MathJax.Hub.queue.pending === 0 "
                    "&& document.querySelectorAll('.MathJax, .MathJax_Display').length > 0", timeout=60000)
                assert page.query_selector_all(".merror, .MathJax_Error") == [], rel
            text = page.inner_text("body")
            assert "Traceback (most recent call last)" not in text, rel
            assert page.query_selector_all(".output.traceback, .output.error") == [], rel
            assert outside == [], (rel, outside[:5])
            assert failed == [], (rel, failed[:5])
            assert js_errors == [], (rel, js_errors[:3])
            page.close()


def test_index_redirects_to_the_introduction(book_html):
    with serve(book_html) as base, browser() as b:
        page = b.new_page()
        page.goto(f"{base}/index.html")
        page.wait_for_url("**/book/intro.html", timeout=20000)
        assert "msds" in page.title()


def test_figures_are_present(book_html):
    """Each executed notebook page carries its figures as images."""
    for nb in sorted((ROOT / "notebooks").glob("0[1-6]_*.ipynb")):
        html = (book_html / "notebooks" / f"{nb.stem}.html").read_text()
        assert html.count("<img") >= 1, nb.stem
