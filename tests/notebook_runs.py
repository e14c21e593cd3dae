"""The notebooks as the book build executed them (their figures and figure data), and a papermill run of one;
shared by the tests and the reference regeneration."""

import base64
import json
import re
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
NOTEBOOKS = sorted((ROOT / "notebooks").glob("[0-9][0-9]_*.ipynb"))
REFERENCE = Path(__file__).resolve().parent / "reference"
#: Keys of the figure data that are measurements of time, not results.
VOLATILE = ("t_fig5", "t_sweep")


def book_outputs(html):
    """``(figure data folder, executed notebooks folder)`` of the book build whose HTML is in ``html``: what
    ``bash scripts/book.sh`` leaves beside it (``notebook-data/``, from ``MSDS_NOTEBOOK_DATA``, and
    ``jupyter_execute/notebooks/``)."""
    build = Path(html).parent
    return build / "notebook-data", build / "jupyter_execute" / "notebooks"


def book_build_env():
    """The environment for ``bash scripts/book.sh`` from a test or the reference regeneration: without a matplotlib
    backend (the kernels need their inline one), an execution mode, or a figure data folder, so that the build
    executes every page and leaves its figure data where :func:`book_outputs` looks."""
    import os

    return {k: v for k, v in os.environ.items() if k not in ("MPLBACKEND", "MSDS_BOOK_EXECUTE", "MSDS_NOTEBOOK_DATA")}


def data_files(nb):
    """The names of the figure data files notebook ``nb`` writes (``os.path.join(output_dir, "<name>.json")``)."""
    return sorted(set(re.findall(r'os\.path\.join\(output_dir, \\?"(\w+\.json)\\?"\)', Path(nb).read_text())))


def executed_in_book(nb, html):
    """The executed notebook ``nb`` (dict) of the book build in ``html``."""
    path = book_outputs(html)[1] / f"{Path(nb).stem}.ipynb"
    assert path.is_file(), f"{path} is missing: the book build writes it (bash scripts/book.sh)"
    return json.loads(path.read_text())


def execute(nb, out_dir, parameters=None):
    """Execute ``nb`` with papermill into ``out_dir`` (``parameters``, default its quick run); return the executed
    notebook (dict). Data files land in out_dir."""
    import os

    import papermill

    os.environ.pop("MPLBACKEND", None)  # the kernel must use matplotlib's inline backend to display figures
    # Notebooks 03-06 and the reproduction page share one computation of the paper's studies
    # (msds.reproduce.compute); its cache is keyed by a digest of the package's source.
    import tempfile

    os.environ.setdefault("MSDS_CACHE_DIR", str(Path(tempfile.gettempdir()) / "msds-test-cache"))
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    values = {"quick": True, **(parameters or {}), "output_dir": str(out_dir)}
    papermill.execute_notebook(str(nb), str(out_dir / nb.name), parameters=values, kernel_name="python3",
                               progress_bar=False, cwd=str(nb.parent))
    return json.loads((out_dir / nb.name).read_text())


def images(executed):
    """PNG outputs of an executed notebook, in order, as bytes."""
    out = []
    for cell in executed["cells"]:
        for o in cell.get("outputs", []):
            data = o.get("data", {})
            if "image/png" in data:
                out.append(base64.b64decode(data["image/png"]))
    return out


def errors(executed):
    """Error outputs (should be none)."""
    return [o for c in executed["cells"] for o in c.get("outputs", []) if o.get("output_type") == "error"]
