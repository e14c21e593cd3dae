"""Regenerate the README figure: ``.venv/bin/python scripts/readme_figure.py``.

Writes book/_static/readme_figure.png (Fig. 3 of the paper under each reading of Eq. 13).
"""

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from msds.fit import InterferenceFit, bending_stiffness  # noqa: E402

deltas = np.linspace(0.005e-3, 0.02e-3, 61)
fit = InterferenceFit(delta=deltas)
ei = float(bending_stiffness(InterferenceFit(delta=1e-5), "shaft"))
fig, ax = plt.subplots(figsize=(6.4, 3.6), dpi=120)
for label, kw in [
    ("Eq. (13) as printed (π/64 section)", dict(model="literal", section="pi/64")),
    ("Eq. (13) with the π/4 section", dict(model="literal", section="pi/4")),
    ("consistent: contracted section", dict(model="contracted")),
]:
    k = bending_stiffness(fit, **kw)
    ax.plot(deltas * 1e3, 100 * (k / k[0] - 1), label=label)
ax.set_xlabel("interference δ (mm)")
ax.set_ylabel("change of K_i from δ = 0.005 mm (%)")
ax.set_title(f"Fig. 3 recomputed: the reading decides the effect (EI = {ei:.0f} N m²)", fontsize=9)
ax.grid(alpha=0.3)
ax.legend(fontsize=8)
fig.tight_layout()
out = Path(__file__).resolve().parent.parent / "book" / "_static" / "readme_figure.png"
fig.savefig(out, metadata={"Software": None})
print(out)
