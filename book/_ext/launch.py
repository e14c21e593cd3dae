"""Launch buttons (Binder, Colab, a JupyterHub) only once the book knows its own repository.

The one setting is ``repository: url:`` in ``_config.yml`` (the project's public GitHub URL).  While
it is empty, this extension removes every launch service from the theme's options, so no page shows a
launch button; Jupyter Book's own default repository (``executablebooks/jupyter-book``) is never used,
since a button built from it would open the wrong project.  Once the URL is set, the services listed
under ``launch_buttons`` in ``_config.yml`` get their buttons on every notebook page.
"""

#: Jupyter Book 1.x's default ``repository.url`` (default_config.yml): not this project.
JUPYTER_BOOK_DEFAULT = "https://github.com/executablebooks/jupyter-book"
SERVICES = ("binderhub_url", "jupyterhub_url", "colab_url", "deepnote_url", "jupyterlite_url", "thebe")


def repository_url(theme_options):
    """The configured repository URL, or "" when unset (or still Jupyter Book's default)."""
    url = (theme_options.get("repository_url") or "").strip().rstrip("/")
    return "" if url in ("", JUPYTER_BOOK_DEFAULT) else url


def _guard(app, config):
    options = dict(config.html_theme_options or {})
    if repository_url(options):
        return
    launch = dict(options.get("launch_buttons") or {})
    for key in SERVICES:
        if key in launch:
            launch[key] = False if key == "thebe" else ""
    options["launch_buttons"] = launch
    options["repository_url"] = ""
    config.html_theme_options = options


def setup(app):
    app.connect("config-inited", _guard, priority=100)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
