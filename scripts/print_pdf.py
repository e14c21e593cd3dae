"""Print a built single-page HTML book to PDF with Debian's headless chromium (Playwright), offline.

Usage: python scripts/print_pdf.py SINGLEHTML_DIR OUT.pdf

Serves the folder on 127.0.0.1, refuses every request that would leave the machine, waits for MathJax
to typeset and for every image to load, then prints A4 pages with page numbers.
"""

import re
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "tests"))
from browser import CHROMIUM, browser, serve, wait_for_math  # noqa: E402  (the helpers the browser tests use)

FOOTER = ('<div style="font-size:8px;width:100%;text-align:center;color:#666">'
          '<span class="pageNumber"></span> / <span class="totalPages"></span></div>')


def start_page(folder):
    """The book's one page, at the top of ``folder``.

    Jupyter Book's index.html only redirects to the root document (book/intro.html), whose links to
    _static/ and _images/ are written relative to the top folder; a copy there resolves them.
    """
    index = (folder / "index.html").read_text()
    m = re.search(r'http-equiv="Refresh" content="0; url=([^"]+)"', index, re.I)
    if not m:
        return "index.html"
    (folder / "msds-book.html").write_text((folder / m.group(1)).read_text())
    return "msds-book.html"


def main(folder, out):
    if CHROMIUM is None:
        sys.exit("msds: chromium is not installed (bash scripts/browser.sh installs Debian's)")
    folder, out = Path(folder), Path(out)
    t0 = time.monotonic()
    with serve(folder) as base, browser() as b:
        page = b.new_page(viewport={"width": 1000, "height": 1400})
        blocked = []

        def offline(route):
            if route.request.url.startswith((base, "data:", "blob:", "about:")):
                route.continue_()
            else:
                blocked.append(route.request.url)
                route.abort()

        page.route("**/*", offline)
        page.goto(f"{base}/{start_page(folder)}", wait_until="load", timeout=120000)
        if page.query_selector(".math"):
            why = wait_for_math(page, 300000)
            if why:
                sys.exit(f"msds: {why}")
        page.wait_for_function("() => [...document.images].every(i => i.complete)", timeout=120000)
        page.emulate_media(media="print")
        page.pdf(path=str(out), format="A4", print_background=True, display_header_footer=True,
                 header_template="<span></span>", footer_template=FOOTER,
                 margin={"top": "15mm", "bottom": "15mm", "left": "12mm", "right": "12mm"})
    if blocked:
        print(f"msds: blocked {len(blocked)} request(s) that would leave the machine, e.g. {blocked[0]}",
              file=sys.stderr)
    print(f"msds: printed {out} ({out.stat().st_size / 1e6:.1f} MB) in {time.monotonic() - t0:.0f} s", file=sys.stderr)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(*sys.argv[1:])
