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
