"""Regenerate the notebook reference data and images: ``.venv/bin/python tests/regenerate_references.py [NN ...]``.

With arguments, only the notebooks whose names start with them (e.g. ``03 04``).

The references are what the book shows: this builds the book (``bash scripts/book.sh``, every notebook executed,
about 2 minutes; ``MSDS_BOOK_HTML=<folder>`` reads an existing build of this code instead) and writes
tests/reference/<notebook>/: the figure data (JSON) the notebook wrote (``MSDS_NOTEBOOK_DATA``, see
scripts/book.sh) and every figure its executed notebook displays (fig_NN.png).  Review the diff before
committing: a change of reference is a change of result.
"""

import os
import shutil
import subprocess
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from notebook_runs import (NOTEBOOKS, REFERENCE, book_build_env, book_outputs, data_files, executed_in_book,  # noqa: E402
                           images)

ROOT = Path(__file__).resolve().parent.parent


def build():
    """The HTML folder of a fresh book build (or of ``MSDS_BOOK_HTML``)."""
    given = os.environ.get("MSDS_BOOK_HTML")
    if given:
        return Path(given).resolve()
    subprocess.run(["bash", str(ROOT / "scripts" / "book.sh")], cwd=ROOT, env=book_build_env(), check=True)
    return ROOT / "_build" / "html"


def main(prefixes=()):
    html = build()
    data, _ = book_outputs(html)
    for nb in NOTEBOOKS:
        if prefixes and not nb.stem.startswith(tuple(prefixes)):
            continue
        ex = executed_in_book(nb, html)
        dest = REFERENCE / nb.stem
        if dest.exists():
            shutil.rmtree(dest)
        dest.mkdir(parents=True)
        for name in data_files(nb):
            shutil.copy(data / name, dest / name)
        for k, png in enumerate(images(ex)):
            (dest / f"fig_{k:02d}.png").write_bytes(png)
        print(f"{nb.stem}: {len(list(dest.glob('*.json')))} data files, {len(list(dest.glob('*.png')))} images")


if __name__ == "__main__":
    main(sys.argv[1:])
