import os

# Small dense linear algebra is much slower with two BLAS threads on this machine.
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
# Notebook kernels inherit the environment and must keep their inline backend; the test process
# itself renders off-screen.
os.environ.pop("MPLBACKEND", None)
import matplotlib  # noqa: E402

matplotlib.use("Agg")

import pytest


def pytest_collection_modifyitems(config, items):
    """The browser tests of the built book first, the tests of its executed notebooks last: under pytest-xdist
    (``--dist loadfile``, as scripts/test.sh runs the suite) the build, the longest single piece of the suite,
    then starts at once on one worker while the other files fill both, and the notebooks' checks come when the
    build is done instead of holding the other worker waiting for it; in one process the order does not matter.

    The rank is a file's (xdist hands out whole files, in the order of their first test): a file with a browser
    test first, one with a notebook test (and none of the browser's) last, whatever its other tests use."""
    def rank(item):
        names = getattr(item, "fixturenames", ())
        return 0 if "book_html" in names else 2 if "book_build" in names else 1

    by_file = {}
    for item in items:
        r, f = rank(item), item.nodeid.split("::")[0]
        by_file[f] = r if f not in by_file else (0 if 0 in (r, by_file[f]) else max(r, by_file[f]))
    items.sort(key=lambda item: by_file[item.nodeid.split("::")[0]])  # stable within a file


def _say(line):
    """A progress line on the terminal, also from an xdist worker (whose captured output nobody sees: its
    standard error is the terminal's)."""
    import sys

    out = sys.__stderr__ if os.environ.get("PYTEST_XDIST_WORKER") else sys.stdout
    print(line, end="" if line.endswith("\n") else "\n", file=out, flush=True)


@pytest.fixture(scope="session")
def paper_model():
    from msds.presets.paper_rotor import paper_model as build

    return build()


@pytest.fixture(scope="session")
def paper_rotor(paper_model):
    from msds.fe import assemble

    return assemble(paper_model)


@pytest.fixture(scope="session")
def preset_rotor(paper_model):
    """The calibrated preset under its own stiffness reading (what the CLI and every paper figure use)."""
    from msds.fe import assemble
    from msds.presets.paper_rotor import paper_stiffness

    return assemble(paper_model, **paper_stiffness())


@pytest.fixture(scope="session")
def book_html(request):
    """The built HTML book for the browser tests (:func:`book_build`, once Playwright is known to be there)."""
    from browser import require

    require("playwright")  # before the 2-minute build: skips here, fails under CI
    return request.getfixturevalue("book_build")


@pytest.fixture(scope="session")
def book_build(request):
    """The built HTML book's folder, built once per test session and shared by every test that needs it.

    ``MSDS_BOOK_HTML=<folder>`` names an existing build to check instead.  Otherwise this runs
    ``bash scripts/book.sh`` (every notebook executed, warnings are errors) into ``_build/html``, with
    its per-notebook progress lines shown live, and says where the book is.  Beside the HTML folder a build
    leaves the executed notebooks (``jupyter_execute/``) and their figure data (``notebook-data/``), which
    tests/test_notebooks.py reads.
    """
    from pathlib import Path

    root = Path(__file__).resolve().parent.parent
    reporter = request.config.pluginmanager.get_plugin("terminalreporter")
    capture = request.config.pluginmanager.get_plugin("capturemanager")
    given = os.environ.get("MSDS_BOOK_HTML")
    if given:
        html = Path(given).resolve()
        assert (html / "index.html").is_file(), f"MSDS_BOOK_HTML={given} holds no built book"
        if reporter:
            reporter.write_line(f"msds: checking the book already built at {html}")
        return html
    html = root / "_build" / "html"
    # Under pytest-xdist every worker that needs the book gets here: the first builds it, holding a lock, and
    # the others wait for it and read the same build (one build per run, keyed by xdist's run id).
    run_id = os.environ.get("PYTEST_XDIST_TESTRUNUID")
    lock = None
    if run_id:
        import fcntl

        (root / "_build").mkdir(exist_ok=True)
        lock = (root / "_build" / ".book-build.lock").open("a+")
        fcntl.flock(lock, fcntl.LOCK_EX)
        lock.seek(0)
        if lock.read().strip() == run_id:
            lock.close()
            return html
    try:
        _build_book(root, capture)
        if lock is not None:  # built: the waiting workers read it (after a failed build they try again)
            lock.seek(0)
            lock.truncate()
            lock.write(run_id)
    finally:
        if lock is not None:
            lock.close()  # releases the lock
    return html


def _build_book(root, capture):
    import subprocess

    from notebook_runs import book_build_env

    env = book_build_env()
    env["MSDS_BOOK_CODEGEN_CHECK"] = "0"  # tests/test_codegen.py checks the generated code in this session
    with capture.global_and_fixture_disabled():
        _say("\nmsds: building the book once for this test session (bash scripts/book.sh) ...")
        proc = subprocess.Popen(["bash", str(root / "scripts" / "book.sh")], cwd=root, env=env,
                                stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, bufsize=1)
        tail = []
        for line in proc.stdout:
            tail = (tail + [line])[-200:]
            if line.startswith("msds:"):  # the progress lines and where the book is
                _say(line)
        proc.wait()
    assert proc.returncode == 0, "".join(tail)[-6000:]
