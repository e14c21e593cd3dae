"""Execute the book's notebook pages in parallel, into the Jupyter cache that ``jupyter-book build`` then reads.

    .venv/bin/python scripts/execute_book.py --cache-path _build/.jupyter_cache-build [--jobs N] [--keep]

``bash scripts/book.sh`` runs this before ``jupyter-book build`` (it is not meant to be called alone).  Sphinx
reads (and myst-nb executes) the pages one at a time; on this two-core machine the pages' execution was
about 95 % of a build.  Here every notebook page of the table of contents (``book/_toc.yml``: an ``.ipynb``,
or a MyST Markdown page with a ``kernelspec``) is executed in a pool of ``--jobs`` processes (default: the
number of cores), each with its own kernel in the page's folder, as myst-nb would, and the executed notebook
is stored in the Jupyter cache at ``--cache-path``.  The build then runs in myst-nb's ``cache`` mode on that
cache and finds every page there, so nothing is executed twice.

Without ``--keep`` the cache is emptied first: every page is executed, as CI requires (``bash
scripts/book.sh``).  With ``--keep`` (``bash scripts/book.sh --cache``, for authors) a page whose code is
unchanged since it was cached is not executed again, as long as what every page reads is unchanged too: the
package (``msds/``: its code, presets and data) and the book's stored data (``book/data``).  Their digest is
kept beside the cache (``msds-inputs.sha256``); when it differs, every page is executed again.

Order.  The pages that read the paper's shared reproduction (``msds.reproduce.compute``, kept in
``MSDS_CACHE_DIR`` for the build) would otherwise compute it at once on both processes, or one would wait
for the other's lock: so the first task computes it (when ``MSDS_CACHE_DIR`` is set), the pages that do not
mention ``msds.reproduce`` come next and those that do last, each group longest first by the times of the
previous run (``_build/.page-times.json`` under the root; table-of-contents order the first time).  The order changes the
build's duration only: the lock in ``compute`` keeps the results right whatever the order.

myst-nb's cache mode writes the notebooks it reads from a cache into ``_build/jupyter_execute`` without their
outputs (myst-nb 1.4 writes the notebook it parsed, not the one it merged the outputs into), so after the build
``--write-executed DIR`` writes every page's executed notebook, from the cache, to ``DIR/<page>.ipynb``.

A page that fails (or the shared reproduction) stops the build: its traceback is printed, nothing more starts,
and the exit status is 1 once the pages already running finish (one per process is in flight at a time).
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import sys
import time
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
# The kernels inherit this: two BLAS threads make the notebooks' small eigen-solves many times slower here
# (scripts/env.sh exports the same for bash scripts/book.sh; this covers a direct call).
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
#: Marks a page as a reader of the shared reproduction (scheduling only, see the module docstring).
SHARED = "msds.reproduce"


def _say(text):
    print(f"msds: {text}", file=sys.stderr, flush=True)


def notebook_pages(root=ROOT, toc=None):
    """The notebook pages of the table of contents ``toc`` (default ``root/book/_toc.yml``; its files are
    relative to the book's ``root``) as ``(docname, path)``, in its order."""
    sys.path.insert(0, str(ROOT / "book" / "_ext"))
    from execution import _is_notebook  # the build's own test of what a notebook page is
    from sphinx_external_toc.parsing import parse_toc_yaml  # the parser Jupyter Book reads the same file with

    toc = Path(root) / "book" / "_toc.yml" if toc is None else Path(toc)
    pages = []
    for doc in parse_toc_yaml(str(toc)):  # its documents, in order, without suffixes
        for suffix in (".ipynb", ".md"):
            path = Path(root) / (doc + suffix)
            if path.is_file():
                if _is_notebook(path):
                    pages.append((doc, path))
                break
        else:
            raise SystemExit(f"msds: {toc}: no page file for {doc!r}")
    return pages


def read_page(path):
    """The notebook of a page, read as myst-nb reads it (MyST Markdown through myst-nb's own reader)."""
    import nbformat

    if path.suffix == ".ipynb":
        return nbformat.read(str(path), as_version=4)
    from myst_nb.core.read import myst_nb_reader_plugin

    return myst_nb_reader_plugin(str(path))


def _execute(path, timeout):
    """Run in a worker process: execute one page in its folder; returns (executed notebook as JSON, s, error)."""
    import nbformat
    from jupyter_cache.executors.utils import single_nb_execution

    nb = read_page(Path(path))
    t0 = time.perf_counter()
    result = single_nb_execution(nb, cwd=str(Path(path).parent), timeout=timeout, allow_errors=False,
                                 meta_override=True)
    elapsed = time.perf_counter() - t0
    if result.err is not None:
        return None, elapsed, result.exc_string or repr(result.err)
    return nbformat.writes(nb), elapsed, None


def _shared_reproduction():
    """Run in a worker process: compute (or load) the shared reproduction into MSDS_CACHE_DIR."""
    from msds.reproduce import compute

    t0 = time.perf_counter()
    compute()
    return time.perf_counter() - t0


#: What every page reads besides its own code (folders under the root, and the file suffixes that count).
INPUTS = (("msds", (".py", ".toml", ".json")), ("book/data", (".json", ".csv", ".toml")))


def inputs_digest(root):
    """A digest of the files every page reads besides its own code (:data:`INPUTS` under ``root``)."""
    import hashlib

    h = hashlib.sha256()
    for folder, suffixes in INPUTS:
        base = Path(root) / folder
        for f in sorted(base.rglob("*")) if base.is_dir() else []:
            if f.suffix in suffixes and f.is_file() and "__pycache__" not in f.parts:
                h.update(str(f.relative_to(root)).encode())
                h.update(f.read_bytes())
    return h.hexdigest()


def write_executed(cache, pages, out_dir):
    """Each page's notebook with its cached outputs (as myst-nb merges them) to ``out_dir/<docname>.ipynb``."""
    import nbformat

    for doc, path in pages:
        _, nb = cache.merge_match_into_notebook(read_page(path))
        target = Path(out_dir) / f"{doc}.ipynb"
        target.parent.mkdir(parents=True, exist_ok=True)
        target.write_text(nbformat.writes(nb), encoding="utf-8")


def reads_shared(path):
    """Whether a page mentions the shared reproduction (:data:`SHARED`): a scheduling hint, see the module docstring."""
    return SHARED in Path(path).read_text(encoding="utf-8", errors="replace")


def schedule(pages, times):
    """Pages that do not read the shared reproduction first, then those that do; each longest first."""
    def key(page):
        return -times.get(page[0], 0.0)

    shared = [p for p in pages if reads_shared(p[1])]
    alone = [p for p in pages if p not in shared]
    return sorted(alone, key=key) + sorted(shared, key=key)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cache-path", required=True, type=Path)
    ap.add_argument("--root", type=Path, default=ROOT, help="the book's root (default: the repository)")
    ap.add_argument("--toc", type=Path, help="its table of contents (default: ROOT/book/_toc.yml)")
    ap.add_argument("--jobs", type=int, help="processes (default: MSDS_BOOK_JOBS, else one per core)")
    ap.add_argument("--keep", action="store_true", help="keep the cache: execute only pages whose code changed")
    ap.add_argument("--timeout", type=int, default=900, help="seconds per cell (as _config.yml's execute.timeout)")
    ap.add_argument("--write-executed", type=Path, metavar="DIR",
                    help="only write the cached executed notebooks to DIR/<page>.ipynb (after the build)")
    a = ap.parse_args(argv)
    if a.jobs is None:
        env = os.environ.get("MSDS_BOOK_JOBS", "").strip()
        try:
            a.jobs = int(env) if env else (os.cpu_count() or 1)
        except ValueError:
            print(f"msds: MSDS_BOOK_JOBS must be a whole number of processes (>= 1), got {env!r}", file=sys.stderr)
            return 2
    if a.jobs < 1:
        print(f"msds: --jobs must be >= 1, got {a.jobs}", file=sys.stderr)
        return 2
    from jupyter_cache import get_cache
    from jupyter_cache.base import CacheBundleIn
    import nbformat

    pages = notebook_pages(a.root, a.toc)
    if a.write_executed is not None:
        try:
            write_executed(get_cache(str(a.cache_path)), pages, a.write_executed)
        except KeyError as exc:
            print(f"msds: --write-executed: a page is not in the cache {a.cache_path} ({exc})", file=sys.stderr)
            return 1
        return 0
    stamp, digest = a.cache_path / "msds-inputs.sha256", inputs_digest(a.root)
    if a.keep and a.cache_path.exists() and (not stamp.is_file() or stamp.read_text().strip() != digest):
        _say("msds/ or book/data changed since the cache was written: every page is executed again")
        a.keep = False
    if not a.keep and a.cache_path.exists():
        shutil.rmtree(a.cache_path)
    a.cache_path.mkdir(parents=True, exist_ok=True)
    cache = get_cache(str(a.cache_path))
    # Written before the pages run: a page that fails stays out of the cache, the others stay valid.
    stamp.write_text(digest + "\n")
    times_file = a.root / "_build" / ".page-times.json"
    todo = []
    for doc, path in pages:
        try:
            cache.match_cache_notebook(read_page(path))
        except KeyError:
            todo.append((doc, path))
    if not todo:
        _say(f"{len(pages)} notebook pages, all current in the cache ({a.cache_path})")
        return 0
    times = json.loads(times_file.read_text()) if times_file.is_file() else {}
    todo = schedule(todo, times)
    jobs = min(a.jobs, len(todo) + 1)
    _say(f"executing {len(todo)} of {len(pages)} notebook pages on {jobs} processes")
    t0 = time.monotonic()
    failed, done, busy = [], 0, 0.0
    queue = list(todo)
    if os.environ.get("MSDS_CACHE_DIR") and any(reads_shared(p) for _, p in todo):
        queue.insert(0, None)  # the shared reproduction first
    with ProcessPoolExecutor(max_workers=jobs) as pool:
        running = {}
        while queue or running:
            # At most one task per process in flight, so that after a failure nothing more starts.
            while queue and len(running) < jobs:
                page = queue.pop(0)
                fut = pool.submit(_shared_reproduction) if page is None else pool.submit(_execute, str(page[1]),
                                                                                          a.timeout)
                running[fut] = page
            finished, _ = wait(running, return_when=FIRST_COMPLETED)
            for fut in finished:
                page = running.pop(fut)
                try:
                    result = fut.result()
                except Exception:  # outside a notebook's cells (the worker, the kernel's start, the shared study)
                    import traceback

                    result = (None, 0.0, traceback.format_exc())
                if page is None:
                    if isinstance(result, tuple):  # the shared reproduction failed: its readers would fail too
                        failed.append("msds.reproduce.compute")
                        _say(f"the shared reproduction (msds.reproduce.compute) FAILED:\n{result[2]}")
                        queue.clear()  # what runs finishes, nothing more starts
                        continue
                    busy += result
                    _say(f"the shared reproduction (msds.reproduce.compute) in {result:.1f} s")
                    continue
                doc, path = page
                text, took, err = result
                busy += took
                done += 1
                if err is not None:
                    failed.append(doc)
                    _say(f"[{done}/{len(todo)}] {doc} FAILED after {took:.1f} s:\n{err}")
                    queue.clear()  # what runs finishes, nothing more starts
                    continue
                cache.cache_notebook_bundle(CacheBundleIn(nbformat.reads(text, as_version=4), str(path),
                                                          data={"execution_seconds": took}),
                                            check_validity=False, overwrite=True)
                times[doc] = round(took, 2)
                _say(f"[{done}/{len(todo)}] {doc} executed in {took:.1f} s")
    wall = time.monotonic() - t0
    if failed:
        _say(f"{len(failed)} page(s) failed: {', '.join(failed)}")
        return 1
    times_file.parent.mkdir(parents=True, exist_ok=True)
    times_file.write_text(json.dumps(dict(sorted(times.items())), indent=1) + "\n")
    _say(f"{len(todo)} notebook pages executed in {wall:.0f} s on {jobs} processes ({busy:.0f} s of execution)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
