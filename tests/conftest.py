import os

# Small dense linear algebra is much slower with two BLAS threads on this machine.
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
# Notebook kernels inherit the environment and must keep their inline backend; the test process
# itself renders off-screen.
os.environ.pop("MPLBACKEND", None)
import matplotlib  # noqa: E402

matplotlib.use("Agg")

import pytest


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
        print("\nmsds: building the book once for this test session (bash scripts/book.sh) ...", flush=True)
        proc = subprocess.Popen(["bash", str(root / "scripts" / "book.sh")], cwd=root, env=env,
                                stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, bufsize=1)
        tail = []
        for line in proc.stdout:
            tail = (tail + [line])[-200:]
            if line.startswith("msds:"):  # the progress lines and where the book is
                print(line, end="", flush=True)
        proc.wait()
    assert proc.returncode == 0, "".join(tail)[-6000:]
    return root / "_build" / "html"
