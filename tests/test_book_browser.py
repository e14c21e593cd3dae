"""The built book in a real browser, at a laptop's and a phone's width: every page loads offline, every
figure loads, the math is typeset, no output cell shows an error, and nothing leaves the text column.

The book is built once per test session (the ``book_html`` fixture in conftest.py, about 3 minutes)
unless MSDS_BOOK_HTML names an existing build to check.

Layout checks, on every page at 1280 px and at 390 px wide (``TOL`` px of rounding allowed):

* the page itself never scrolls sideways (document scrollWidth <= viewport width);
* every table, code block, output block, display equation and figure lies inside the text column
  (``article.bd-article``): its left and right edges, or those of the scrolling box it sits in;
* no such block scrolls sideways inside its own box (scrollWidth <= clientWidth): code and printed
  lines wrap, tables fit (on a phone as stacked cards).  The one exception is a figure at a width
  below ``FIGURE_SCROLL_BELOW``: when the column is narrower than the figure's legible width, the
  figure keeps that width and its own box scrolls; the test lists those figures.  Likewise a display
  equation wider than the column at such a width scrolls in its own line (MathJax 3 does not break
  lines; MathJax 2, the book's renderer before, clipped its boxes so that the browser did not report
  their width), and the test lists those equations;
* every figure image is legible: text of 10 pt (matplotlib's default, the smallest size it draws
  unless a notebook asks for less) at the dpi recorded in the PNG, scaled by displayed width /
  natural width, is at least ``LEGIBLE_PX`` CSS px tall;
* consecutive printed lines of one cell are one output block, not one box per line.
"""

import os
from pathlib import Path
from urllib.parse import unquote, urlparse

import pytest

from browser import browser, require, serve, wait_for_math

ROOT = Path(__file__).resolve().parent.parent

#: Viewports: a laptop and a phone (CSS px).
VIEWPORTS = {"laptop": (1280, 800), "phone": (390, 844)}
#: Rounding allowed in layout comparisons (px).
TOL = 1.0
#: Smallest figure text wanted (CSS px) and the text size assumed in figures (pt).
LEGIBLE_PX = 9.0
FIGURE_TEXT_PT = 10.0
#: Below this viewport width a figure may scroll inside its own box (the column is too narrow for it).
FIGURE_SCROLL_BELOW = 992

LAYOUT_JS = """(tol) => {
  const col = document.querySelector('article.bd-article');
  if (!col) return {problems: ['no article.bd-article on the page'], images: [], scrolling: []};
  const c = col.getBoundingClientRect();
  const problems = [], images = [], scrolling = [];
  const describe = (el) => {
    const cls = (typeof el.className === 'string' && el.className) ? '.' + el.className.trim().split(/\\s+/).join('.') : '';
    const text = (el.innerText || el.getAttribute('alt') || el.getAttribute('src') || '').trim().replace(/\\s+/g, ' ');
    return el.tagName.toLowerCase() + cls + ' "' + text.slice(0, 60) + '"';
  };
  const tex = new Map();  // each typeset equation's TeX source, to name it
  if (window.MathJax && MathJax.startup && MathJax.startup.document)
    for (const m of MathJax.startup.document.math) tex.set(m.typesetRoot, m.math);
  const page = document.documentElement.scrollWidth;
  if (page > window.innerWidth + tol) problems.push(`the page scrolls sideways: ${page} px wide in a ${window.innerWidth} px window`);
  const scrollsX = (el) => el.scrollWidth > el.clientWidth + tol;
  const scrollBox = (el) => {  // the nearest ancestor inside the column that scrolls sideways
    for (let p = el.parentElement; p && p !== col; p = p.parentElement) if (scrollsX(p)) return p;
    return null;
  };
  const blocks = col.querySelectorAll(
    'table, pre, div.highlight, div.cell_output, div.output, div.math, mjx-container[display="true"], figure, img, .pst-scrollable-table-container');
  for (const el of blocks) {
    if (!el.getClientRects().length || el.closest('details:not([open])')) continue;  // not displayed
    const box = scrollBox(el) || el;
    const r = box.getBoundingClientRect();
    if (r.left < c.left - tol || r.right > c.right + tol)
      problems.push(`${describe(el)} leaves the column: [${Math.round(r.left)}, ${Math.round(r.right)}] px vs [${Math.round(c.left)}, ${Math.round(c.right)}]`);
    if (scrollsX(el)) {
      const figs = [...el.querySelectorAll('img.msds-figure')];
      const widest = Math.max(0, ...figs.map(i => i.getBoundingClientRect().width));
      const legible = figs.some(i => Math.abs(i.getBoundingClientRect().width - parseFloat(getComputedStyle(i).minWidth)) <= tol
                                      && i.getBoundingClientRect().width >= el.scrollWidth - 4 * 16);
      const name = figs.map(i => i.src.split('/').pop().slice(0, 12) + ` (${i.naturalWidth} px)`).join(', ');
      const narrow = window.innerWidth < %(FIGURE_SCROLL_BELOW)d;
      if (legible && narrow) scrolling.push(`${name} shown ${Math.round(widest)} px wide in ${el.clientWidth} px`);
      else if (narrow && el.matches('mjx-container[display="true"]'))
        scrolling.push(`equation ${(tex.get(el) || '').trim().replace(/\\s+/g, ' ').slice(0, 40)} ... ${el.scrollWidth} px wide in ${el.clientWidth} px`);
      else problems.push(`${describe(el)} scrolls sideways: ${el.scrollWidth} px of content in ${el.clientWidth} px`);
    }
  }
  for (const img of col.querySelectorAll('img')) {
    if (!img.getClientRects().length || img.naturalWidth < 50) continue;
    images.push([img.src, img.getBoundingClientRect().width, img.naturalWidth]);
  }
  for (const out of col.querySelectorAll('.cell_output')) {
    const kids = [...out.children];
    for (let i = 1; i < kids.length; i++)
      if (kids[i].matches('.output.stream') && kids[i - 1].matches('.output.stream'))
        problems.push(`${describe(out)}: printed lines split into several output boxes`);
  }
  return {problems, images, scrolling};
}""" % {"FIGURE_SCROLL_BELOW": FIGURE_SCROLL_BELOW}

def pages(html):
    skip = {"genindex.html", "search.html", "py-modindex.html", "index.html"}  # index.html: a redirect stub
    return sorted(p for p in html.rglob("*.html") if p.name not in skip and "_static" not in p.parts
                  and "_sources" not in p.parts and not any(part.startswith(".") for part in p.parts))


def image_file(html, src):
    """The file behind an <img> URL of the served book."""
    return html / unquote(urlparse(src).path).lstrip("/")


def figure_text_px(path, displayed, natural):
    """Height in CSS px of FIGURE_TEXT_PT text of the image at ``path`` shown ``displayed`` px wide."""
    from PIL import Image

    with Image.open(path) as im:
        dpi = float((im.info.get("dpi") or (100.0,))[0])
    return FIGURE_TEXT_PT * dpi / 72.0 * displayed / natural


def check_layout(page, html):
    """Problems of the loaded page's layout (a list of sentences) and the figures that scroll in their box."""
    result = page.evaluate(LAYOUT_JS, TOL)
    problems = list(result["problems"])
    for src, displayed, natural in result["images"]:
        path = image_file(html, src)
        if path.suffix.lower() not in (".png", ".jpg", ".jpeg") or not path.is_file():
            continue
        px = figure_text_px(path, displayed, natural)
        if px < LEGIBLE_PX - 0.05:
            problems.append(f"figure {path.name} shown {displayed:.0f} of {natural} px wide: its {FIGURE_TEXT_PT:g} pt "
                            f"text is {px:.1f} px (wanted >= {LEGIBLE_PX:g})")
    return problems, result["scrolling"]


#: After a change of the viewport: MathJax measures the surrounding font again and typesets anew (its output is
#: sized by the font it measured, which the theme makes larger on a phone), then the layout and the theme's CSS
#: transitions (the sidebars sliding out of sight) finish.
RESIZED_JS = """async () => {
  const doc = window.MathJax && MathJax.startup && MathJax.startup.document;
  if (doc && doc.math.length) await MathJax.startup.promise.then(() => doc.rerender(MathJax._.core.MathItem.STATE.METRICS));
  await new Promise(done => requestAnimationFrame(() => requestAnimationFrame(done)));
  const finite = (a) => !(a.effect && a.effect.getComputedTiming().endTime === Infinity);  // not a spinner's loop
  await Promise.all(document.getAnimations().filter(finite).map(a => a.finished));
  return true;
}"""


def test_every_page_in_a_real_browser(book_html):
    """Each page is loaded once, at the first viewport, and its layout is checked at every viewport in turn: the
    window resized, the math typeset again for the new font size (``RESIZED_JS``).  Compared with a page loaded at
    the phone's width on every page of the book: the same position and size of every table, code block, output,
    equation, figure and image in the text column, and the same layout check; the one load per page instead of one
    per viewport takes about half the test's time off.  Last, on the pages with exercises: every solution
    (sphinx-exercise) starts closed and the first opens on its button."""
    all_pages = pages(book_html)
    assert len(all_pages) >= 12  # intro, 7 notebooks, reference pages
    with_solutions = [p.relative_to(book_html).as_posix() for p in all_pages if 'class="solution' in p.read_text()]
    assert "book/notation.html" in with_solutions  # the demonstration exercise
    layout = {device: {} for device in VIEWPORTS}
    scrolling = {device: {} for device in VIEWPORTS}
    first = next(iter(VIEWPORTS.values()))
    with serve(book_html) as base, browser() as b:
        context = b.new_context(viewport={"width": first[0], "height": first[1]})
        for path in all_pages:
            rel = path.relative_to(book_html).as_posix()
            page = context.new_page()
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
                assert wait_for_math(page) == "", rel
                errors = page.eval_on_selector_all("mjx-merror", "els => els.map(e => e.textContent)")
                assert errors == [], (rel, errors[:3])  # a TeX error is typeset in place of its formula
            text = page.inner_text("body")
            assert "Traceback (most recent call last)" not in text, rel
            assert page.query_selector_all(".output.traceback, .output.error") == [], rel
            for device, (width, height) in VIEWPORTS.items():
                if (width, height) != first:
                    page.set_viewport_size({"width": width, "height": height})
                    page.evaluate(RESIZED_JS)
                assert page.evaluate("[window.innerWidth, window.innerHeight]") == [width, height], (rel, device)
                problems, scrolls = check_layout(page, book_html)
                if problems:
                    layout[device][rel] = problems
                if scrolls:
                    scrolling[device][rel] = scrolls
            if rel in with_solutions:  # after the layout checks: opening a solution changes the layout
                solutions = page.query_selector_all("div.solution")
                assert solutions, rel
                for sol in solutions:
                    body = sol.query_selector(":scope > :not(.admonition-title)")
                    assert body is not None and not body.is_visible(), (rel, sol.get_attribute("id"))
                solutions[0].query_selector("button.toggle-button").click()
                body = solutions[0].query_selector(":scope > :not(.admonition-title)")
                body.wait_for_element_state("visible", timeout=5000)
            assert outside == [], (rel, outside[:5])
            assert failed == [], (rel, failed[:5])
            assert js_errors == [], (rel, js_errors[:3])
            page.close()
        context.close()
    for device, (width, height) in VIEWPORTS.items():
        if scrolling[device]:
            print(f"\n{device} ({width} px): figures (at a legible size) and display equations wider than the column "
                  "scroll in their own box:")
            for rel, items in scrolling[device].items():
                print(f"  {rel}: " + "; ".join(items))
    assert layout == {device: {} for device in VIEWPORTS}, "\n".join(
        f"{device} ({VIEWPORTS[device][0]} px): {rel}: {p}" for device in VIEWPORTS
        for rel, ps in layout[device].items() for p in ps)


def test_the_table_of_contents_drawer_opens_on_a_laptop(book_html):
    """Between 1200 and 1440 px the page's contents live in a drawer (msds.css): its button opens it."""
    with serve(book_html) as base, browser() as b:
        page = b.new_page(viewport={"width": 1280, "height": 800})
        page.goto(f"{base}/notebooks/05_steady_unbalance.html", wait_until="load")
        assert not page.is_visible("div.bd-sidebar-secondary")
        toggle = [t for t in page.query_selector_all("button.secondary-toggle") if t.is_visible()]
        assert toggle, "no visible button for the page's contents"
        toggle[0].click()
        drawer = page.wait_for_selector("#pst-secondary-sidebar-modal[open]", timeout=5000)
        box = drawer.bounding_box()
        assert box["width"] > 200 and box["height"] > 300
        assert "Contents" in drawer.inner_text()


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


def test_no_launch_button_while_the_repository_is_unknown(book_html):
    """_config.yml leaves repository.url empty: no page may offer a launch (or repository) link, and
    nothing may point at Jupyter Book's own repository (its default)."""
    import yaml

    url = (yaml.safe_load((ROOT / "_config.yml").read_text()).get("repository") or {}).get("url")
    if url:
        pytest.skip(f"repository.url is set ({url}): tests/test_book_config.py checks the buttons")
    wrong = ("mybinder.org", "colab.research.google.com", "executablebooks/jupyter-book", "hub/user-redirect")
    for path in pages(book_html):
        text = path.read_text()
        assert "launch-buttons" not in text, path
        for w in wrong:
            assert w not in text, (path, w)


def test_the_figure_criterion_matches_the_build(book_html):
    """In the executed notebooks of the book build (where their code is the current code), the cells with a PNG
    output are exactly the cells the source criterion of tests/test_book_config.py calls figures."""
    from test_book_config import FIGURE_NOTEBOOKS, _figure_cells, _notebook

    built = book_html.parent / "jupyter_execute" / "notebooks"
    checked = 0
    for path in FIGURE_NOTEBOOKS:
        ex = built / path.name
        if not ex.is_file():
            continue
        src, exe = _notebook(path), _notebook(ex)
        code = [c for c in src["cells"] if c["cell_type"] == "code"]
        ran = [c for c in exe["cells"] if c["cell_type"] == "code"]
        if ["".join(c["source"]) for c in code] != ["".join(c["source"]) for c in ran]:
            continue  # built from other code
        with_png = [c.get("id") for c in ran if any("image/png" in o.get("data", {}) for o in c.get("outputs", []))]
        assert with_png == [c.get("id") for c in _figure_cells(src)], path.name
        checked += 1
    if not checked:  # an older build given by MSDS_BOOK_HTML; under CI the build is this run's
        (pytest.fail if os.environ.get("CI") else pytest.skip)(f"no executed notebook of the current code in {built}")


def test_no_unrendered_markdown_in_the_prose(book_html):
    """Glued Markdown renders: no paragraph of any page shows raw dollar math or a Markdown table (an inline
    ``{glue:md}`` role renders a table or ``$...$`` as plain text; they need the directive with ``:format: myst``),
    nor the repr of a Markdown object (glued with ``Markdown(...)`` but pasted with ``{glue:text}``)."""
    import re

    raw = re.compile(r"\$\\[A-Za-z]+|\|\s*-{3,}\s*\||&lt;IPython\.")  # the last: an object's repr glued as text
    for path in pages(book_html):
        html = path.read_text()
        # Code cells and their outputs are allowed to show source: only the prose paragraphs count.
        prose = re.findall(r"<p>(.*?)</p>", re.sub(r'<div class="(?:highlight|cell_output)[^"]*".*?</div>', "", html,
                                                    flags=re.S), flags=re.S)
        bad = [p for p in prose if raw.search(p)]
        assert not bad, (path.name, [re.sub(r"\s+", " ", b)[:160] for b in bad[:3]])


def test_every_local_link_of_the_book_resolves(book_html):
    """Every relative link (``<a href>``, ``<link href>``) of every page names a file of the build: none is broken in an
    HTML build as it comes (the PDF of scripts/pdf.sh, for one, is not there, so no page links to it)."""
    import re

    broken, checked = [], 0
    for path in pages(book_html):
        for href in re.findall(r'<(?:a|link)\b[^>]*?\bhref="([^"]*)"', path.read_text()):
            url = urlparse(href)
            if url.scheme or url.netloc or not url.path:  # another site (the offline test checks none is loaded)
                continue                                   # or an anchor on the page itself
            checked += 1
            if not (path.parent / unquote(url.path)).exists():
                broken.append((path.relative_to(book_html).as_posix(), href))
    assert checked > 100
    assert broken == [], broken[:10]
