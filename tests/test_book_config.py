"""The book's configuration without building the whole book: the launch buttons follow the one setting
(repository.url in _config.yml), and the book's local extensions behave.

The launch test builds a one-page book (a notebook that is not executed) with the project's own
_config.yml launch settings and book/_ext/launch.py, once with the repository URL unset and once set.
"""

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parent.parent
pytest.importorskip("jupyter_book")

NOTEBOOK = {"cells": [{"cell_type": "markdown", "metadata": {}, "source": ["# A page\n", "\n", "Text."]},
                      {"cell_type": "code", "execution_count": None, "metadata": {}, "outputs": [],
                       "source": ["1 + 1"]}],
            "metadata": {"kernelspec": {"display_name": "Python 3", "language": "python", "name": "python3"}},
            "nbformat": 4, "nbformat_minor": 5}


def _mini_book(tmp_path, url):
    """Build a one-notebook book with the project's launch settings and ``repository.url = url``."""
    project = yaml.safe_load((ROOT / "_config.yml").read_text())
    config = {
        "title": "mini", "author": "test", "only_build_toc_files": True,
        "execute": {"execute_notebooks": "off"},
        "html": {"use_repository_button": False},
        "repository": dict(project["repository"], url=url),
        "launch_buttons": project["launch_buttons"],
        "sphinx": {"local_extensions": {"launch": str(ROOT / "book" / "_ext"),
                                        "offline_assets": str(ROOT / "book" / "_ext")}},
    }
    src = tmp_path / "src"
    (src / "notebooks").mkdir(parents=True)
    (src / "_config.yml").write_text(yaml.safe_dump(config))
    (src / "_toc.yml").write_text("format: jb-book\nroot: intro\nchapters:\n  - file: notebooks/page\n")
    (src / "intro.md").write_text("# Intro\n")
    (src / "notebooks" / "page.ipynb").write_text(json.dumps(NOTEBOOK))
    jb = Path(sys.executable).parent / "jupyter-book"
    r = subprocess.run([str(jb), "build", str(src), "-W", "--quiet"], capture_output=True, text=True,
                       env={k: v for k, v in os.environ.items() if k != "MPLBACKEND"})
    assert r.returncode == 0, (r.stdout + r.stderr)[-3000:]
    return (src / "_build" / "html" / "notebooks" / "page.html").read_text()


def test_the_config_has_one_setting_for_launch_buttons():
    config = yaml.safe_load((ROOT / "_config.yml").read_text())
    assert "url" in config["repository"]
    assert config["launch_buttons"]["binderhub_url"] and config["launch_buttons"]["colab_url"]


def test_launch_buttons_follow_the_repository_url(tmp_path):
    unset = _mini_book(tmp_path / "unset", "")
    for wrong in ("mybinder.org", "colab.research.google.com", "executablebooks", "launch-buttons"):
        assert wrong not in unset, wrong
    url = "https://github.com/example-owner/msds-example"
    page = _mini_book(tmp_path / "set", url)
    assert "launch-buttons" in page
    assert "https://mybinder.org/v2/gh/example-owner/msds-example/main?urlpath=lab/tree/notebooks/page.ipynb" in page
    assert "https://colab.research.google.com/github/example-owner/msds-example/blob/main/notebooks/page.ipynb" in page
    assert "executablebooks" not in page


def test_the_default_repository_of_jupyter_book_counts_as_unset():
    sys.path.insert(0, str(ROOT / "book" / "_ext"))
    try:
        import launch
    finally:
        sys.path.pop(0)
    assert launch.repository_url({"repository_url": launch.JUPYTER_BOOK_DEFAULT}) == ""
    assert launch.repository_url({}) == ""
    assert launch.repository_url({"repository_url": "https://github.com/a/b/"}) == "https://github.com/a/b"


def test_legible_width_of_a_figure():
    sys.path.insert(0, str(ROOT / "book" / "_ext"))
    try:
        import layout
    finally:
        sys.path.pop(0)
    # 10 pt at 100 dpi is 13.9 px in the image: 9 px needs 65 % of the natural width.
    assert layout.legible_width(1000, 100.0) == 648
    assert layout.legible_width(1000, None) == 648       # no dpi recorded: matplotlib's 100
    assert layout.legible_width(560, 80.0) == 454
    assert layout.legible_width(300, 40.0) == 300         # never wider than the image itself
