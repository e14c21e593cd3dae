"""The book's configuration without building the whole book: the launch buttons follow the one setting
(repository.url in _config.yml), and the book's local extensions behave.

These tests build a one-notebook book with the project's own _config.yml settings and book/_ext:
for the launch buttons once with the repository URL unset and once set (the notebook not executed),
and for the progress lines with the notebook executed.
"""

import json
import os
import re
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


def _mini_book(tmp_path, url, execute="off", env=None):
    """Build a one-notebook book with the project's launch settings and ``repository.url = url``;
    return the notebook page's HTML and the build's stderr."""
    project = yaml.safe_load((ROOT / "_config.yml").read_text())
    ext = str(ROOT / "book" / "_ext")
    config = {
        "title": "mini", "author": "test", "only_build_toc_files": True,
        "execute": {"execute_notebooks": execute},
        "html": {"use_repository_button": False},
        "repository": dict(project["repository"], url=url),
        "launch_buttons": project["launch_buttons"],
        "sphinx": {"local_extensions": {"launch": ext, "offline_assets": ext, "execution": ext}},
    }
    src = tmp_path / "src"
    (src / "notebooks").mkdir(parents=True, exist_ok=True)
    (src / "_config.yml").write_text(yaml.safe_dump(config))
    (src / "_toc.yml").write_text("format: jb-book\nroot: intro\nchapters:\n  - file: notebooks/page\n")
    (src / "intro.md").write_text("# Intro\n")
    (src / "notebooks" / "page.ipynb").write_text(json.dumps(NOTEBOOK))
    jb = Path(sys.executable).parent / "jupyter-book"
    base = {k: v for k, v in os.environ.items() if k not in ("MPLBACKEND", "MSDS_BOOK_EXECUTE")}
    r = subprocess.run([str(jb), "build", str(src), "-W", "--quiet"], capture_output=True, text=True,
                       env=dict(base, **(env or {})))
    assert r.returncode == 0, (r.stdout + r.stderr)[-3000:]
    return (src / "_build" / "html" / "notebooks" / "page.html").read_text(), r.stderr


def test_the_config_has_one_setting_for_launch_buttons():
    config = yaml.safe_load((ROOT / "_config.yml").read_text())
    assert "url" in config["repository"]
    assert config["launch_buttons"]["binderhub_url"] and config["launch_buttons"]["colab_url"]


def test_launch_buttons_follow_the_repository_url(tmp_path):
    unset, _ = _mini_book(tmp_path / "unset", "")
    for wrong in ("mybinder.org", "colab.research.google.com", "executablebooks", "launch-buttons"):
        assert wrong not in unset, wrong
    url = "https://github.com/example-owner/msds-example"
    page, _ = _mini_book(tmp_path / "set", url)
    assert "launch-buttons" in page
    assert "https://mybinder.org/v2/gh/example-owner/msds-example/main?urlpath=lab/tree/notebooks/page.ipynb" in page
    assert "https://colab.research.google.com/github/example-owner/msds-example/blob/main/notebooks/page.ipynb" in page
    assert "executablebooks" not in page


def test_the_build_reports_each_notebook_and_no_kernel_warning(tmp_path):
    """book/_ext/execution.py prints a line per executed notebook on stderr, even with --quiet; the
    kernel configuration that scripts/env.sh writes into .venv keeps the kernel's TCP warning away."""
    _, err = _mini_book(tmp_path / "force", "", execute="force")
    assert "msds: 1 notebook pages to read (execution mode: force)" in err
    assert re.search(r"msds: \[1/1\] notebooks/page executed in \d+\.\d s", err), err
    assert "without encryption" not in err
    # MSDS_BOOK_EXECUTE=cache (bash scripts/book.sh --cache): executed once, then reused.
    _, err = _mini_book(tmp_path / "cache", "", execute="force", env={"MSDS_BOOK_EXECUTE": "cache"})
    assert "execution mode: cache" in err and "notebooks/page executed in" in err
    _, err = _mini_book(tmp_path / "cache", "", execute="force", env={"MSDS_BOOK_EXECUTE": "cache"})
    assert "notebooks/page reused from the cache" in err, err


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
