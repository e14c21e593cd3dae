"""Pages that read on a laptop and a phone: the book's stylesheet and two small rewrites of each page.

* ``book/_static/msds.css`` (added to every page): code and output lines wrap inside their column,
  tables wrap their cells and, on a phone, stack each row as a card, figures never leave the column
  and are never shrunk below legible text (see below), and between 1200 and 1440 px the page's table
  of contents moves into the header's drawer so that the text column is wide enough for the figures.
* Every figure image (a PNG that Sphinx copied into ``_images``) gets a minimum displayed width:
  the width at which text of 10 pt, matplotlib's default size and the smallest text it draws unless
  told otherwise, is ``LEGIBLE_PX`` CSS pixels tall at the dpi recorded in the PNG (100 dpi when the
  file records none).  Where the column is narrower (a phone), the figure keeps that width and its own
  box scrolls sideways; the page itself does not.
* Every table with a header row gets ``data-label`` attributes on its cells (the column's heading),
  which the phone layout prints in front of each cell.

``tests/test_book_browser.py`` checks the result on every page at 1280 and 390 px.
"""

import os
import re

from bs4 import BeautifulSoup

#: The smallest figure text wanted on screen, in CSS px, and the text size assumed in figures, in pt.
LEGIBLE_PX = 9.0
FIGURE_TEXT_PT = 10.0
DEFAULT_DPI = 100.0


def legible_width(natural_width, dpi):
    """The displayed width (CSS px) at which ``FIGURE_TEXT_PT`` text of a ``dpi`` image is ``LEGIBLE_PX``."""
    em = FIGURE_TEXT_PT * (dpi or DEFAULT_DPI) / 72.0  # px per em in the image's own pixels
    return min(natural_width, int(-(-natural_width * LEGIBLE_PX // em)))


def png_size_and_dpi(path):
    """(width, height, dpi) of an image file; dpi is None when the file does not record it."""
    from PIL import Image

    with Image.open(path) as im:
        dpi = im.info.get("dpi")
        return im.size[0], im.size[1], (float(dpi[0]) if dpi else None)


def _add_static(app):
    static = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "_static")
    app.config.html_static_path.append(static)
    app.add_css_file("msds.css")


def _image_sources(app):
    """Map the name of each file in ``_images`` to its source path."""
    return {dest: os.path.join(app.srcdir, src) for src, dest in getattr(app.builder, "images", {}).items()}


def _rewrite(app, pagename, templatename, context, doctree):
    body = context.get("body")
    if not body or ("<img" not in body and "<table" not in body):
        return
    soup = BeautifulSoup(body, "html.parser")
    sources = _image_sources(app)
    for img in soup.find_all("img"):
        name = os.path.basename(img.get("src", ""))
        src = sources.get(name)
        if not src or not re.search(r"\.(png|jpe?g)$", src, re.I) or not os.path.exists(src):
            continue
        width, _, dpi = png_size_and_dpi(src)
        style = img.get("style", "").strip().rstrip(";")
        img["style"] = f"{style}{'; ' if style else ''}--msds-legible-width: {legible_width(width, dpi)}px"
        img["class"] = img.get("class", []) + ["msds-figure"]
    for table in soup.find_all("table"):
        head = table.find("thead")
        if head is None:
            continue
        labels = [th.get_text(" ", strip=True) for th in head.find_all("th")]
        if len(labels) < 3:
            continue
        table["class"] = table.get("class", []) + ["msds-stack"]
        for row in table.find("tbody").find_all("tr") if table.find("tbody") else []:
            for label, cell in zip(labels, row.find_all(["td", "th"], recursive=False)):
                cell["data-label"] = label
    context["body"] = str(soup)


def setup(app):
    # myst-nb gives its collapsible code cells (the "hide-input" tag) visitors for the html builder only; once another
    # extension (sphinx-exercise) registers visitors for singlehtml, Sphinx looks up singlehtml's alone, and the
    # single-page build (scripts/pdf.sh) stops at the first such cell.  The same visitors for singlehtml:
    from myst_nb.sphinx_ import HideCodeCellNode, depart_HideCellInput, visit_HideCellInput

    app.add_node(HideCodeCellNode, override=True, html=(visit_HideCellInput, depart_HideCellInput),
                 singlehtml=(visit_HideCellInput, depart_HideCellInput))
    app.connect("builder-inited", _add_static)
    app.connect("html-page-context", _rewrite, priority=400)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
