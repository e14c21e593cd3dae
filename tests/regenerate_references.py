"""Regenerate the notebook reference data and images: ``.venv/bin/python tests/regenerate_references.py [NN ...]``.

With arguments, only the notebooks whose names start with them (e.g. ``03 04``).

Runs every notebook with its quick parameters and writes tests/reference/<notebook>/: the figure data
(JSON) each notebook writes and every figure it displays (fig_NN.png).  Review the diff before committing:
a change of reference is a change of result.
"""

import shutil
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from notebook_runs import NOTEBOOKS, REFERENCE, execute, images  # noqa: E402


def main(prefixes=()):
    for nb in NOTEBOOKS:
        if prefixes and not nb.stem.startswith(tuple(prefixes)):
            continue
        dest = REFERENCE / nb.stem
        if dest.exists():
            shutil.rmtree(dest)
        dest.mkdir(parents=True)
        with tempfile.TemporaryDirectory() as tmp:
            ex = execute(nb, tmp)
            for f in sorted(Path(tmp).glob("*.json")):
                shutil.copy(f, dest / f.name)
        for k, png in enumerate(images(ex)):
            (dest / f"fig_{k:02d}.png").write_bytes(png)
        print(f"{nb.stem}: {len(list(dest.glob('*.json')))} data files, {len(list(dest.glob('*.png')))} images")


if __name__ == "__main__":
    main(sys.argv[1:])
