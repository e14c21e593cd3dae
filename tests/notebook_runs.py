"""Run the notebooks with their quick parameters; shared by the tests and the reference regeneration."""

import base64
import json
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
NOTEBOOKS = sorted((ROOT / "notebooks").glob("[0-9][0-9]_*.ipynb"))
REFERENCE = Path(__file__).resolve().parent / "reference"
#: Keys of the figure data that are measurements of time, not results.
VOLATILE = ("t_fig5", "t_sweep")


def execute(nb, out_dir):
    """Execute ``nb`` quick into ``out_dir``; return the executed notebook (dict). Data files land in out_dir."""
    import os

    import papermill

    os.environ.pop("MPLBACKEND", None)  # the kernel must use matplotlib's inline backend to display figures
    # Notebooks 03-06 and the reproduction page share one computation of the paper's studies
    # (msds.reproduce.compute); its cache is keyed by a digest of the package's source.
    import tempfile

    os.environ.setdefault("MSDS_CACHE_DIR", str(Path(tempfile.gettempdir()) / "msds-test-cache"))
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    papermill.execute_notebook(str(nb), str(out_dir / nb.name), parameters={"quick": True, "output_dir": str(out_dir)},
                               kernel_name="python3", progress_bar=False, cwd=str(nb.parent))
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
