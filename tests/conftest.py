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
    """Keep the tests that share an expensive session fixture on one xdist worker (``--dist loadgroup``, as
    scripts/test.sh runs the suite): the book is built once, for every test that reads it, and each notebook
    is executed once, for every test of tests/test_notebooks.py.  Without xdist the marks do nothing."""
    for item in items:
        if "book_html" in getattr(item, "fixturenames", ()):
            item.add_marker(pytest.mark.xdist_group("book"))
        elif item.path.name == "test_notebooks.py":
            item.add_marker(pytest.mark.xdist_group("notebooks"))


def _say(line):
    """A progress line on the terminal, also from an xdist worker (whose captured output nobody sees: its
    standard error is the terminal's)."""
    import sys

    print(line, end="" if line.endswith("\n") else "\n", file=sys.__stderr__ if os.environ.get("PYTEST_XDIST_WORKER")
          else sys.stdout, flush=True)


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
    """The built HTML book, built once per test session and shared by every test that needs it.

    ``MSDS_BOOK_HTML=<folder>`` names an existing build to check instead.  Otherwise this runs
    ``bash scripts/book.sh`` (every notebook executed, warnings are errors) into ``_build/html``, with
    its per-notebook progress lines shown live, and says where the book is.
    """
    import subprocess
    from pathlib import Path

    from browser import require

    require("playwright")  # before the 3-minute build: skips here, fails under CI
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
    env = {k: v for k, v in os.environ.items() if k not in ("MPLBACKEND", "MSDS_BOOK_EXECUTE")}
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
    return root / "_build" / "html"
