"""Regenerate the README figure: ``.venv/bin/python scripts/readme_figure.py [OUT]``.

Writes book/_static/readme_figure.png (default; the README shows it): Fig. 3 of the paper under three readings of
Eq. (13), drawn by ``msds.plotting.stiffness_readings``, the function the book's introduction draws the same figure
with.  tests/test_plotting.py checks that the committed file is what this writes.
"""

import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from msds.plotting import stiffness_readings  # noqa: E402

OUT = Path(__file__).resolve().parent.parent / "book" / "_static" / "readme_figure.png"


def main(out=OUT):
    fig, ax = plt.subplots(figsize=(6.4, 3.6), dpi=120)
    stiffness_readings(ax=ax)
    fig.tight_layout()
    fig.savefig(out, metadata={"Software": None})
    plt.close(fig)
    return out


if __name__ == "__main__":
    print(main(Path(sys.argv[1]) if len(sys.argv) > 1 else OUT))
