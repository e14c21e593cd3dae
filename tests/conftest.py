import os

# Small dense linear algebra is much slower with two BLAS threads on this machine.
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("MPLBACKEND", "Agg")
