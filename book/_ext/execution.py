"""Notebook execution in the book build: one progress line per notebook, and the execution mode.

``jupyter-book build --quiet`` hides Sphinx's own progress, and myst-nb executes each notebook while
Sphinx parses it, so a build used to sit silent for minutes.  This extension times every page that is a
notebook (an ``.ipynb``, or a MyST Markdown page with a ``kernelspec``) from Sphinx's ``source-read``
event to its ``doctree-read`` event (parsing includes the execution) and prints, on stderr::

    msds: [3/9] notebooks/03_stiffness_verification executed in 41.2 s

or ``reused from the cache`` when ``execute_notebooks: cache`` found it unchanged, or ``executed in the
parallel pre-pass in 41.2 s`` when ``scripts/execute_book.py`` executed it for this build (see below).  It writes to
stderr directly rather than through Sphinx's logger, so ``--quiet`` does not hide it and ``-W`` does
not turn it into an error.

The execution mode is ``force`` (``_config.yml``: every build executes every notebook, as CI does).
``MSDS_BOOK_EXECUTE=cache`` (what ``bash scripts/book.sh --cache`` sets) switches one build to
Jupyter Book's ``cache`` mode for authors: a notebook is executed only when its code cells changed
since the last build (``_build/.jupyter_cache``); otherwise its stored outputs are reused.  The cache
keys on the notebook's code; ``scripts/execute_book.py`` (below) empties it when the ``msds`` package or
``book/data`` changed.  Used alone (``MSDS_BOOK_JOBS=0``), this mode does not see such changes.

``bash scripts/book.sh`` executes the pages before the build, in parallel (``scripts/execute_book.py``),
into a Jupyter cache, and then builds in ``cache`` mode on it: ``MSDS_BOOK_CACHE_PATH`` names that cache
(``nb_execution_cache_path``) and ``MSDS_BOOK_T0`` (seconds since the epoch) the start of the build, so that
a page cached after it is reported as executed for this build rather than reused.
"""

import os
import sys
import time
from pathlib import Path

_STATE = "msds_progress"


def _is_notebook(path):
    path = Path(path)
    if path.suffix == ".ipynb":
        return True
    if path.suffix == ".md":
        head = path.read_text(encoding="utf-8", errors="replace")[:2000]
        return head.startswith("---") and "kernelspec:" in head.split("\n---", 1)[0]
    return False


def _say(text):
    print(f"msds: {text}", file=sys.stderr, flush=True)


MODES = ("force", "cache", "auto", "off")


def _mode_from_environment(app, config):
    mode = os.environ.get("MSDS_BOOK_EXECUTE", "").strip()
    if not mode:
        return
    if mode not in MODES:
        raise ValueError(f"MSDS_BOOK_EXECUTE={mode!r}: must be one of {', '.join(MODES)}")
    config.nb_execution_mode = mode
    path = os.environ.get("MSDS_BOOK_CACHE_PATH", "").strip()
    if path:
        config.nb_execution_cache_path = path


def _before_read(app, env, docnames):
    notebooks = [d for d in docnames if _is_notebook(env.doc2path(d))]
    setattr(app, _STATE, {"todo": notebooks, "start": {}, "done": [], "t0": time.monotonic()})
    if notebooks:
        mode = app.config.nb_execution_mode
        _say(f"{len(notebooks)} notebook pages to read (execution mode: {mode})")


def _source_read(app, docname, source):
    state = getattr(app, _STATE, None)
    if state and docname in state["todo"]:
        state["start"][docname] = (time.monotonic(), time.time())


def _doctree_read(app, doctree):
    state = getattr(app, _STATE, None)
    docname = app.env.docname
    if not state or docname not in state["start"]:
        return
    t_mono, t_wall = state["start"].pop(docname)
    elapsed = time.monotonic() - t_mono
    state["done"].append((elapsed, docname))
    how, prepass = _how(app.env, docname, t_wall, elapsed)
    if prepass is not None:
        state.setdefault("prepass", []).append(prepass)
    _say(f"[{len(state['done'])}/{len(state['todo'])}] {docname} {how}")


def _how(env, docname, t_wall, elapsed):
    """How a page was executed, as a phrase, and the seconds of its execution in the parallel pre-pass (else None)."""
    from myst_nb.sphinx_ import NbMetadataCollector

    data = NbMetadataCollector.get_exec_data(env, docname) or {}
    method = data.get("method")
    if not data or method in (None, "off"):
        return f"read in {elapsed:.1f} s (not executed)", None
    if not data.get("succeeded", True):
        return f"FAILED after {elapsed:.1f} s ({data.get('error')})", None
    if method == "cache" and data.get("mtime") is not None and data["mtime"] < t_wall:
        t0 = os.environ.get("MSDS_BOOK_T0", "").strip()
        if t0 and data["mtime"] >= float(t0) and data.get("runtime") is not None:
            return f"executed in the parallel pre-pass in {data['runtime']:.1f} s", float(data["runtime"])
        return f"reused from the cache ({elapsed:.1f} s)", None
    return f"executed in {elapsed:.1f} s", None


def _finished(app, exception):
    state = getattr(app, _STATE, None)
    if not state or not state["done"] or exception is not None:
        return
    total = sum(t for t, _ in state["done"])
    slowest = max(state["done"])
    pre = state.get("prepass", [])
    if pre:
        _say(f"{len(state['done'])} notebook pages read in {total:.0f} s ({len(pre)} executed in the parallel "
             f"pre-pass, {sum(pre):.0f} s of execution); whole build {time.monotonic() - state['t0']:.0f} s")
        return
    _say(f"{len(state['done'])} notebook pages in {total:.0f} s (slowest: {slowest[1]}, {slowest[0]:.0f} s); "
         f"whole build {time.monotonic() - state['t0']:.0f} s")


def setup(app):
    app.connect("config-inited", _mode_from_environment)
    app.connect("env-before-read-docs", _before_read)
    app.connect("source-read", _source_read)
    app.connect("doctree-read", _doctree_read)
    app.connect("build-finished", _finished)
    return {"parallel_read_safe": False, "parallel_write_safe": True}
