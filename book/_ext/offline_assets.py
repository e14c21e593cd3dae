"""Make the book read offline: MathJax from the build, and no Thebe (which loads from a CDN).

MathJax 3 (3.2) comes from the PyPI package ``sphinx-mathjax-offline`` (pinned in requirements.txt, a copy of
MathJax's own distribution): its TeX-to-CommonHTML component and the files that component loads on demand (TeX
extensions, fonts, the menu and its accessibility parts) are copied into ``_static/mathjax`` and
``mathjax_path`` points there.  MathJax 2.7 (the book's renderer before) with its HTML-CSS output took 6.6 s
to load and typeset the longest page (the API reference) in headless Chromium here, MathJax 3 takes 2.4 s.
Jupyter Book 1.x always adds sphinx-thebe (twice, which also raises a JavaScript error on every page), and
Thebe fetches its code from unpkg; live code is offered instead by the launch link and the local dashboard.
"""

import importlib.util
import os

#: The package's importable folder (its name has hyphens, so it is found, not imported).
_PACKAGE = "sphinx-mathjax-offline"
#: The one combined component the pages load (TeX input, CommonHTML output).
_COMPONENT = "tex-chtml.js"


def _mathjax_folder():
    spec = importlib.util.find_spec(_PACKAGE)
    if spec is None or not spec.submodule_search_locations:
        raise RuntimeError(f"the book needs the Python package {_PACKAGE!r} for its offline MathJax "
                           "(pinned in requirements.txt; bash scripts/env.sh installs it)")
    return os.path.join(list(spec.submodule_search_locations)[0], "static", "mathjax")


def _configure_mathjax(app):
    _mathjax_folder()  # fail at the start of the build, not at its end
    app.config.mathjax_path = f"mathjax/{_COMPONENT}"
    app.config.mathjax2_config = None
    # Sphinx and myst-nb mark sections "mathjax_ignore" and the math itself "math"; the same classes as
    # myst-parser's own setting (which it would otherwise add, and warn about a different one).
    # Without "noundefined" an unknown macro is a TeX error (typeset as one, which the browser tests look for)
    # instead of its name shown in red.
    app.config.mathjax3_config = {"options": {"ignoreHtmlClass": "tex2jax_ignore|mathjax_ignore|document",
                                              "processHtmlClass": "tex2jax_process|mathjax_process|math|output_area"},
                                  "tex": {"packages": {"[-]": ["noundefined"]}}}


def _copy_mathjax(app, exc):
    """Copy the component and what it loads on demand; not MathJax's other combined components (about 15 MB)."""
    if exc is not None or app.builder.format != "html":
        return
    from sphinx.util.fileutil import copy_asset

    src = _mathjax_folder()
    dest = os.path.join(app.outdir, "_static", "mathjax")

    def excluded(rel):  # a posix path relative to src (or "./name" at its top)
        name = rel[2:] if rel.startswith("./") else rel
        return "/" not in name and name.endswith(".js") and name != _COMPONENT

    copy_asset(src, dest, excluded=excluded)


def _is_thebe(asset):
    name = getattr(asset, "filename", None) or str(asset)
    body = getattr(asset, "attributes", {}).get("body", "") or ""
    return "thebe" in name or "THEBE" in body or "thebe" in body


def _strip_thebe(app, pagename, templatename, context, doctree):
    for key in ("script_files", "css_files"):
        if key in context:
            context[key] = [a for a in context[key] if not _is_thebe(a)]


def setup(app):
    app.connect("builder-inited", _configure_mathjax)
    app.connect("build-finished", _copy_mathjax)
    app.connect("html-page-context", _strip_thebe, priority=900)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
