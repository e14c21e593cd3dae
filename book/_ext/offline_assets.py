"""Make the book read offline: MathJax from the build, and no Thebe (which loads from a CDN).

MathJax 2.7 comes from the PyPI package ``jupyter-server-mathjax`` (pinned in requirements.txt);
its files are copied into ``_static/`` and ``mathjax_path`` points there.  Jupyter Book 1.x always
adds sphinx-thebe (twice, which also raises a JavaScript error on every page), and Thebe fetches
its code from unpkg; live code is offered instead by the launch link and the local dashboard.
"""

import os


def _add_mathjax(app):
    import jupyter_server_mathjax

    static = os.path.join(os.path.dirname(jupyter_server_mathjax.__file__), "static")
    app.config.html_static_path.append(static)
    app.config.mathjax_path = "MathJax.js?config=TeX-AMS-MML_HTMLorMML-full"
    # The package ships the STIX-Web fonts only: tell MathJax 2 to use them (and no image fonts).
    fonts = {"availableFonts": ["STIX-Web"], "preferredFont": "STIX-Web", "webFont": "STIX-Web", "imageFont": None}
    # Sphinx and myst-nb mark sections "mathjax_ignore" and the math itself "math" (MathJax 3's
    # processHtmlClass); the MathJax 2 equivalent is tex2jax's ignoreClass/processClass.
    tex2jax = {"ignoreClass": "tex2jax_ignore|mathjax_ignore|document",
               "processClass": "tex2jax_process|mathjax_process|math|output_area"}
    app.config.mathjax2_config = {"HTML-CSS": fonts, "SVG": {"font": "STIX-Web"}, "tex2jax": tex2jax}
    app.config.mathjax3_config = None


def _is_thebe(asset):
    name = getattr(asset, "filename", None) or str(asset)
    body = getattr(asset, "attributes", {}).get("body", "") or ""
    return "thebe" in name or "THEBE" in body or "thebe" in body


def _strip_thebe(app, pagename, templatename, context, doctree):
    for key in ("script_files", "css_files"):
        if key in context:
            context[key] = [a for a in context[key] if not _is_thebe(a)]


def setup(app):
    app.connect("builder-inited", _add_mathjax)
    app.connect("html-page-context", _strip_thebe, priority=900)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
