"""The book's configuration without building the whole book: the launch buttons follow the one setting
(repository.url in _config.yml), and the book's local extensions behave.

These tests build a one-notebook book with the project's own _config.yml settings and book/_ext:
once with the repository URL unset (for the launch buttons and the progress lines) and twice with it set in
Jupyter Book's cache mode (the launch buttons, and a page executed once then reused), the notebook executed each time.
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


def _mini_config(url):
    """A mini book's _config.yml: the project's launch settings with ``repository.url = url``, its local
    extensions, and its notebooks executed (``execute_notebooks: force``; book/_ext/execution.py turns that into
    cache mode under MSDS_BOOK_EXECUTE=cache)."""
    project = yaml.safe_load((ROOT / "_config.yml").read_text())
    ext = str(ROOT / "book" / "_ext")
    return {
        "title": "mini", "author": "test", "only_build_toc_files": True,
        "execute": {"execute_notebooks": "force"},
        "html": {"use_repository_button": False},
        "repository": dict(project["repository"], url=url),
        "launch_buttons": project["launch_buttons"],
        "sphinx": {"local_extensions": {"launch": ext, "offline_assets": ext, "execution": ext}},
    }


def _mini_book(tmp_path, url, env=None):
    """Build a one-notebook book with the project's launch settings and ``repository.url = url``;
    return the notebook page's HTML and the build's stderr."""
    config = _mini_config(url)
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


@pytest.fixture(scope="module")
def forced_unset(tmp_path_factory):
    """The one-notebook book with the repository URL unset and its notebook executed: (page HTML, stderr), shared
    by the launch-button test (the URL unset) and the progress-line test (the execution)."""
    return _mini_book(tmp_path_factory.mktemp("force"), "")


URL = "https://github.com/example-owner/msds-example"


@pytest.fixture(scope="module")
def cached_set(tmp_path_factory):
    """The one-notebook book with the repository URL set, built twice in Jupyter Book's cache mode
    (MSDS_BOOK_EXECUTE=cache, as ``bash scripts/book.sh --cache``): [(page HTML, stderr)] of the two builds, shared
    by the launch-button test (the URL set) and the progress-line test (executed once, then reused)."""
    src = tmp_path_factory.mktemp("cache")
    return [_mini_book(src, URL, env={"MSDS_BOOK_EXECUTE": "cache"}) for _ in range(2)]


def test_launch_buttons_follow_the_repository_url(forced_unset, cached_set):
    unset, _ = forced_unset
    for wrong in ("mybinder.org", "colab.research.google.com", "executablebooks", "launch-buttons"):
        assert wrong not in unset, wrong
    page, _ = cached_set[0]
    assert "launch-buttons" in page
    assert "https://mybinder.org/v2/gh/example-owner/msds-example/main?urlpath=lab/tree/notebooks/page.ipynb" in page
    assert "https://colab.research.google.com/github/example-owner/msds-example/blob/main/notebooks/page.ipynb" in page
    assert "executablebooks" not in page


def test_the_build_reports_each_notebook_and_no_kernel_warning(forced_unset, cached_set):
    """book/_ext/execution.py prints a line per executed notebook on stderr, even with --quiet; the
    kernel configuration that scripts/env.sh writes into .venv keeps the kernel's TCP warning away."""
    _, err = forced_unset
    assert "msds: 1 notebook pages to read (execution mode: force)" in err
    assert re.search(r"msds: \[1/1\] notebooks/page executed in \d+\.\d s", err), err
    assert "without encryption" not in err
    # MSDS_BOOK_EXECUTE=cache (bash scripts/book.sh --cache): executed once, then reused.
    (_, err), (_, again) = cached_set
    assert "execution mode: cache" in err and "notebooks/page executed in" in err
    assert "notebooks/page reused from the cache" in again, again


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


# ---- figures: every figure of notebooks 01-09 has a number, a caption and a reference from the text

FIGURE_NOTEBOOKS = sorted((ROOT / "notebooks").glob("0[1-9]_*.ipynb"))
#: A code cell shows a figure when it opens a matplotlib figure or builds an explorer (whose static picture
#: is a PNG).  The notebooks are stored without outputs, so the criterion reads the source;
#: test_book_browser.py::test_the_figure_criterion_matches_the_build checks it against the executed
#: notebooks of the book build.
FIGURE_CALL = re.compile(r"\bplt\.(?:subplots|figure|subplot_mosaic)\(|\w_explorer\(")
NUMREF = re.compile(r"\{numref\}`(?:[^`<]*<)?([^`<>]+)>?`")


def _notebook(path):
    return json.loads(path.read_text(encoding="utf-8"))


def _code(cell):
    """A code cell's source without its comments (enough for matching calls)."""
    return re.sub(r"#.*", "", "".join(cell["source"]))


def _figure_cells(nb):
    return [c for c in nb["cells"] if c["cell_type"] == "code" and FIGURE_CALL.search(_code(c))]


def test_every_figure_has_a_label_and_a_caption():
    names = []
    for path in FIGURE_NOTEBOOKS:
        nb = _notebook(path)
        figures = _figure_cells(nb)
        for c in nb["cells"]:
            fig = c.get("metadata", {}).get("mystnb", {}).get("figure")
            where = f"{path.name}, cell {c.get('id')}"
            if c not in figures:
                assert fig is None, f"{where}: a figure caption on a cell that draws no figure"
                continue
            assert fig, f"{where} draws a figure without mystnb.figure metadata (name and caption)"
            assert str(fig.get("name", "")).startswith("fig-"), f"{where}: the figure's name must start with 'fig-'"
            caption = str(fig.get("caption", "")).strip()
            assert caption, f"{where}: the figure has no caption"
            # A caption states the case's inputs, never a computed result (those are glued into the prose).
            assert "{glue" not in caption, f"{where}: a glued (computed) value in a caption"
            # myst-nb wraps every display output of the cell in the figure: one figure per cell, and an
            # explorer displayed alone (msds.widgets.show would add its static caption as a second output).
            assert len(FIGURE_CALL.findall(_code(c))) == 1, f"{where}: more than one figure in one cell"
            assert not re.search(r"(?<![.\w])show\(", _code(c)), f"{where}: show() displays two outputs"
            names.append(fig["name"])
        assert figures, f"{path.name} has no figure"
    assert len(names) == len(set(names)), sorted(n for n in names if names.count(n) > 1)


def test_every_figure_is_referenced_from_the_text_of_its_notebook():
    for path in FIGURE_NOTEBOOKS:
        nb = _notebook(path)
        refs = {r for c in nb["cells"] if c["cell_type"] == "markdown" for r in NUMREF.findall("".join(c["source"]))}
        for c in _figure_cells(nb):
            name = c["metadata"].get("mystnb", {}).get("figure", {}).get("name")
            assert name in refs, f"{path.name}: no {{numref}} of figure {name!r} in its markdown"


def test_figures_are_numbered():
    """Jupyter Book numbers figures (Sphinx numfig) unless the configuration turns it off."""
    config = yaml.safe_load((ROOT / "_config.yml").read_text())
    assert (config.get("sphinx", {}).get("config") or {}).get("numfig", True) is True


MYST_PAGE = """---
jupytext:
  text_representation:
    extension: .md
    format_name: myst
kernelspec:
  display_name: Python 3
  language: python
  name: python3
---
# A MyST page

```{code-cell} python
print(6 * 7)
```
"""


def _prepass_book(tmp_path, failing=False):
    """A two-page book (a notebook and a MyST Markdown page) for scripts/execute_book.py."""
    src = tmp_path / "src"
    (src / "notebooks").mkdir(parents=True, exist_ok=True)
    (src / "_config.yml").write_text(yaml.safe_dump(_mini_config("")))
    (src / "_toc.yml").write_text("format: jb-book\nroot: intro\nchapters:\n  - file: notebooks/page\n"
                                  "  - file: notebooks/myst\n")
    (src / "intro.md").write_text("# Intro\n")
    nb = json.loads(json.dumps(NOTEBOOK))
    if failing:
        nb["cells"][1]["source"] = ["raise RuntimeError('a page that fails')"]
    (src / "notebooks" / "page.ipynb").write_text(json.dumps(nb))
    (src / "notebooks" / "myst.md").write_text(MYST_PAGE)
    return src


def _prepass(src, cache, *extra):
    base = {k: v for k, v in os.environ.items() if k not in ("MPLBACKEND", "MSDS_BOOK_EXECUTE", "MSDS_CACHE_DIR")}
    return subprocess.run([sys.executable, str(ROOT / "scripts" / "execute_book.py"), "--root", str(src),
                           "--toc", str(src / "_toc.yml"), "--cache-path", str(cache), *extra],
                          capture_output=True, text=True, env=base)


def test_the_parallel_prepass_executes_every_page_once_for_the_build(tmp_path):
    """scripts/execute_book.py executes both kinds of notebook page on two processes into a Jupyter cache; the
    build in cache mode on it executes nothing again and shows the pages' outputs."""
    import time

    src = _prepass_book(tmp_path)
    cache = tmp_path / "cache"
    t0 = int(time.time())
    r = _prepass(src, cache, "--jobs", "2")
    assert r.returncode == 0, r.stderr
    assert "executing 2 of 2 notebook pages on 2 processes" in r.stderr, r.stderr
    assert re.search(r"notebooks/page executed in \d+\.\d s", r.stderr) and "notebooks/myst executed in" in r.stderr
    times = json.loads((src / "_build" / ".page-times.json").read_text())
    assert set(times) == {"notebooks/page", "notebooks/myst"}
    jb = Path(sys.executable).parent / "jupyter-book"
    base = {k: v for k, v in os.environ.items() if k not in ("MPLBACKEND", "MSDS_BOOK_EXECUTE")}
    env = dict(base, MSDS_BOOK_EXECUTE="cache", MSDS_BOOK_CACHE_PATH=str(cache), MSDS_BOOK_T0=str(t0))
    b = subprocess.run([str(jb), "build", str(src), "-W", "--quiet"], capture_output=True, text=True, env=env)
    assert b.returncode == 0, (b.stdout + b.stderr)[-3000:]
    for page in ("page", "myst"):
        assert re.search(rf"notebooks/{page} executed in the parallel pre-pass in \d+\.\d s", b.stderr), b.stderr
    assert re.search(r"2 notebook pages read in \d+ s \(2 executed in the parallel pre-pass", b.stderr), b.stderr
    html = (src / "_build" / "html" / "notebooks")
    assert re.search(r"<pre><span></span>42\s*</pre>", (html / "myst.html").read_text())
    assert re.search(r"<pre><span></span>2\s*</pre>", (html / "page.html").read_text())
    # The executed notebooks with their outputs beside the HTML (myst-nb's cache mode writes them without).
    r = _prepass(src, cache, "--write-executed", str(src / "_build" / "jupyter_execute"))
    assert r.returncode == 0, r.stderr
    for page, text in (("page", "2"), ("myst", "42")):
        nb = json.loads((src / "_build" / "jupyter_execute" / "notebooks" / f"{page}.ipynb").read_text())
        outs = [o for c in nb["cells"] if c["cell_type"] == "code" for o in c["outputs"]]
        assert any(text in "".join(o.get("text", "")) + "".join(o.get("data", {}).get("text/plain", ""))
                   for o in outs), (page, outs)
    # Unchanged pages with --keep: nothing to execute; without it, everything again.
    r = _prepass(src, cache, "--keep")
    assert r.returncode == 0 and "2 notebook pages, all current in the cache" in r.stderr, r.stderr
    (src / "notebooks" / "page.ipynb").write_text(json.dumps(dict(NOTEBOOK, cells=NOTEBOOK["cells"] + [
        {"cell_type": "code", "execution_count": None, "metadata": {}, "outputs": [], "source": ["3"]}])))
    r = _prepass(src, cache, "--keep")
    assert r.returncode == 0 and "executing 1 of 2 notebook pages" in r.stderr, r.stderr  # only the changed one
    # A change to what every page reads (the package, book/data) executes every page again.
    (src / "book" / "data").mkdir(parents=True)
    (src / "book" / "data" / "numbers.json").write_text("[1]")
    r = _prepass(src, cache, "--keep")
    assert r.returncode == 0 and "changed since the cache was written" in r.stderr, r.stderr
    assert "executing 2 of 2 notebook pages" in r.stderr
    r = _prepass(src, cache, "--keep")
    assert "2 notebook pages, all current in the cache" in r.stderr, r.stderr
    # One process: tested with a failing page below (the same pool, without executing both pages again here).


def test_a_failing_page_stops_the_prepass_with_its_traceback(tmp_path):
    r = _prepass(_prepass_book(tmp_path, failing=True), tmp_path / "cache", "--jobs", "2")
    assert r.returncode == 1
    assert "notebooks/page FAILED" in r.stderr and "a page that fails" in r.stderr, r.stderr
    assert "1 page(s) failed: notebooks/page" in r.stderr
    # One process: the page after the failing one never starts.
    r = _prepass(_prepass_book(tmp_path / "one", failing=True), tmp_path / "cache1", "--jobs", "1")
    assert r.returncode == 1 and "notebooks/page FAILED" in r.stderr and "notebooks/myst" not in r.stderr, r.stderr
    assert "executing 2 of 2 notebook pages on 1 processes" in r.stderr, r.stderr
    r = _prepass(_prepass_book(tmp_path / "b"), tmp_path / "cache2", "--jobs", "0")
    assert r.returncode == 2 and "--jobs must be >= 1, got 0" in r.stderr
    base = {k: v for k, v in os.environ.items() if k != "MSDS_CACHE_DIR"}
    r = subprocess.run([sys.executable, str(ROOT / "scripts" / "execute_book.py"), "--cache-path", str(tmp_path / "c3")],
                       capture_output=True, text=True, env=dict(base, MSDS_BOOK_JOBS="two"))
    assert r.returncode == 2 and r.stderr.strip() == ("msds: MSDS_BOOK_JOBS must be a whole number of processes "
                                                      "(>= 1), got 'two'"), r.stderr


def test_the_prepass_runs_the_readers_of_the_shared_reproduction_last():
    sys.path.insert(0, str(ROOT / "scripts"))
    try:
        import execute_book
    finally:
        sys.path.pop(0)
    pages = execute_book.notebook_pages()
    order = [d for d, _ in execute_book.schedule(pages, {"notebooks/09_beyond_the_paper": 50.0,
                                                          "notebooks/04_interval_transients": 80.0})]
    assert sorted(order) == sorted(d for d, _ in pages)
    readers = [d for d, p in pages if execute_book.reads_shared(p)]
    assert "notebooks/04_interval_transients" in readers and "book/intro" in readers
    assert order[0] == "notebooks/09_beyond_the_paper"  # the longest of those that do not read it
    assert order[len(order) - len(readers)] == "notebooks/04_interval_transients"  # the longest reader first
    assert set(order[len(order) - len(readers):]) == set(readers)
