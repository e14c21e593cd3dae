r"""The interval analysis: collocation, surrogate, bounds, the paper's :math:`\lambda`, and references.

Any function ``f(x) -> array`` of normalised samples ``x`` (N, r) works:
scalars, time series or orbits.  Deterministic solves go through
:func:`evaluate`, which accepts any :class:`concurrent.futures.Executor`
(a local process pool, or a ``dask.distributed`` client's executor), so a
large study spreads over workers without code changes.

Uncertain degree of the response (Eq. 22):
:math:`\lambda = \Delta Z / Z^c` with :math:`\Delta Z = \max(Z^c - \underline Z, \bar Z - Z^c)`.
``lambda_pointwise`` applies it at every abscissa (e.g. speed) and
``lambda_max`` is its largest value; ``lambda_peak`` applies it to the peak
amplitudes (the peak of each curve).  The two can differ a lot; the book
reports both.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .. import _validate as v
from .chebyshev import collocation_points, fit, scan_nodes, scan_points
from .intervals import vertices
from .sparse import fit_sparse, sparse_points

__all__ = ["IntervalResult", "evaluate", "interval_analysis", "interval_points", "interval_from_values", "scan_model", "monte_carlo", "lambda_metrics",
           "surrogate_bounds", "narrower", "n_evaluations", "MAX_EVALUATIONS"]

#: Default ceiling on the deterministic solves of one interval study (order 11 in three variables is 1729).
MAX_EVALUATIONS = 2000


def n_evaluations(r, *, order=4, points=None, grid="tensor", level=None):
    """Deterministic solves an :func:`interval_analysis` makes: ``m**r`` tensor points (or the sparse grid's
    points) plus the nominal.  Computed without building the grid, so it is safe to ask for any order."""
    v.integer("r", r, 1, 20)
    v.choice("grid", grid, ("tensor", "sparse"))
    if grid == "tensor":
        # Order 0 is a constant: its bounds are the nominal and every lambda 0, which would read as "certain".
        v.integer("order", order, 1)
        points = order + 1 if points is None else v.integer("points", points, 1)
        return int(points) ** int(r) + 1
    level = 2 if level is None else v.integer("level", level, 1, 8)  # level 0 is the nominal alone
    return len(sparse_points(r, level)) + 1


def evaluate(f, x, executor=None, chunks=None, progress=None):
    """``f(x)`` in one batch, or split into ``chunks`` batches over ``executor`` (order preserved).

    ``progress`` (a callable of a fraction) is passed to ``f`` as ``f(x, progress=...)`` when running
    in-process; executors report nothing (their workers are elsewhere).
    """
    x = np.atleast_2d(np.asarray(x, dtype=float))
    if executor is None:
        y = np.asarray(f(x) if progress is None else f(x, progress=progress))
    else:
        n = chunks or max(1, getattr(executor, "_max_workers", 2))
        parts = np.array_split(x, min(n, len(x)))
        y = np.concatenate([np.asarray(p) for p in executor.map(f, parts)], axis=0)
    return _finite_responses(y, x)


def _finite_responses(y, x):
    """``y`` (the model's responses at the points ``x``), refused when it is not one finite number (or array) per
    point: a NaN would otherwise come out of the bounds as lambda = 0, an interval that reads as certain."""
    try:
        y = np.asarray(y, dtype=float)
    except (TypeError, ValueError):
        raise v.ParameterError(f"the model must return numbers, got {type(y).__name__}") from None
    if y.shape[:1] != (len(x),):
        raise v.ParameterError(f"the model must return one response per point: {len(x)} rows for x of shape "
                               f"{x.shape}, got shape {y.shape}")
    bad = ~np.isfinite(y.reshape(len(x), -1)).all(axis=1)
    if bad.any():
        i = int(np.argmax(bad))
        raise v.ParameterError(f"the model returned non-finite responses (NaN or inf) at {int(bad.sum())} of "
                               f"{len(x)} points, the first at x = {np.round(x[i], 6).tolist()}; an interval needs "
                               "finite responses")
    return y


def lambda_metrics(nominal, lower, upper, *, signed=False):
    r"""``(pointwise, peak)`` uncertain degrees of Eq. (22).

    For an amplitude (``signed=False``) :math:`Z` is its largest value over the abscissa.  For a
    signed signal such as :math:`x(t)` (``signed=True``) :math:`Z` is the largest :math:`|x|`; its
    bounds are those of :math:`|x|` implied by :math:`[\underline x, \bar x]` at each instant
    (the upper bound :math:`\max(|\underline x|, |\bar x|)`, the lower one 0 where the interval holds 0).
    """
    nominal, lower, upper = (np.asarray(a, dtype=float) for a in (nominal, lower, upper))
    if signed:
        nominal, lower, upper = (np.abs(nominal), np.maximum(np.maximum(lower, -upper), 0.0),
                                 np.maximum(np.abs(lower), np.abs(upper)))
    dz = np.maximum(nominal - lower, upper - nominal)
    with np.errstate(divide="ignore", invalid="ignore"):
        pointwise = np.where(np.abs(nominal) > 0, dz / np.abs(nominal), 0.0)
    zc, zl, zu = nominal.max(), lower.max(), upper.max()
    peak = max(zc - zl, zu - zc) / zc if zc > 0 else 0.0
    return pointwise, float(peak)


def surrogate_bounds(s, points, chunk=None):
    """Min and max of a surrogate over ``points`` (evaluated in chunks to bound memory).

    ``chunk`` points per evaluation; by default as many as keep the evaluation's intermediate arrays
    (points x (n+1)^(r-1) x outputs for a tensor surrogate) near 2e7 numbers, so a surrogate of a
    whole time series (10^4 outputs and more) is scanned in bounded memory.
    """
    if chunk is None:
        coef = getattr(s, "coefficients", None)
        per_point = coef.size // (s.order + 1) if coef is not None else 64 * int(np.prod(np.shape(s(points[:1]))))
        chunk = int(min(2000, max(1, 2e7 // max(per_point, 1))))
    lo = hi = None
    for k in range(0, len(points), chunk):
        y = s(points[k:k + chunk])
        a, b = y.min(axis=0), y.max(axis=0)
        lo = a if lo is None else np.minimum(lo, a)
        hi = b if hi is None else np.maximum(hi, b)
    return lo, hi


def _scan(s, r, max_points, scale=1.0):
    """Min and max of surrogate ``s`` over ``scale`` times the scan grid of :func:`scan_points`: sum-factorised
    for a tensor surrogate (:meth:`ChebyshevSurrogate.grid_bounds`, the same grid and numbers; point by point
    the scan of a long time series cost more than its run-ups), point by point otherwise."""
    v.integer("scan_max_points", max_points, 2)
    if hasattr(s, "grid_bounds"):
        return s.grid_bounds(scale * scan_nodes(r, max_points=max_points))
    return surrogate_bounds(s, scale * scan_points(r, max_points=max_points))


@dataclass(frozen=True)
class IntervalResult:
    r"""Bounds of a response over the interval box.

    Attributes
    ----------
    nominal, lower, upper : ndarray
        Response at the midpoint and its bounds (output shape), by the selected bounding method.
    lambda_pointwise : ndarray
        Eq. (22) at every output point: the larger one-sided deviation of the bounds from the nominal over the
        nominal's magnitude, a fraction (0.05 is 5 %), output shape; 0 where the nominal is 0.
    lambda_max : float
        The largest of ``lambda_pointwise`` (a fraction).
    lambda_peak : float
        Eq. (22) on the peak: with :math:`Z^c`, :math:`\underline Z`, :math:`\bar Z` the largest nominal, lower
        and upper value over the outputs, :math:`\max(Z^c - \underline Z, \bar Z - Z^c) / Z^c` (a fraction;
        :func:`lambda_metrics`).
    evaluations : int
        Deterministic solves (collocation points + the nominal).
    method : str
        e.g. "chebyshev tensor n=4 m=5, bounds=scan".
    surrogate : object
        The fitted surrogate (callable on normalised points).
    alternatives : dict
        Bounds by every bounding method computed on the same surrogate:
        ``{"scan": {"lower", "upper", "lambda_peak", "lambda_max"}, "inclusion": {...}}``.
    """

    nominal: np.ndarray
    lower: np.ndarray
    upper: np.ndarray
    lambda_pointwise: np.ndarray
    lambda_max: float
    lambda_peak: float
    evaluations: int
    method: str
    surrogate: object = None
    alternatives: dict = None

    def to_dict(self):
        out = {"nominal": self.nominal.tolist(), "lower": self.lower.tolist(), "upper": self.upper.tolist(),
               "lambda_max": self.lambda_max, "lambda_peak": self.lambda_peak, "evaluations": self.evaluations,
               "method": self.method}
        if self.alternatives:
            out["lambda_by_bounds"] = {k: {"lambda_peak": a["lambda_peak"], "lambda_max": a["lambda_max"]}
                                       for k, a in self.alternatives.items()}
        return out


def interval_analysis(f, r, *, order=4, points=None, grid="tensor", level=None, bounds="scan", executor=None,
                      scan_max_points=5000, progress=None, signed=False, max_evaluations=MAX_EVALUATIONS):
    r"""Chebyshev interval analysis of ``f`` over [-1, 1]^r.

    Parameters
    ----------
    f : callable
        ``f(x)`` for ``x`` of shape (N, r), returning (N,) + output_shape.
    r : int
        Number of interval variables.
    order, points : int
        Expansion order n and points per variable m (default n + 1) for ``grid="tensor"``.
    grid : {"tensor", "sparse"}
        Tensor Gauss-Chebyshev (Eq. 18-21) or Smolyak sparse grid (``level``, default 2).
    bounds : {"scan", "inclusion"}
        Scan the surrogate on a dense grid with the vertices, or the Chebyshev
        inclusion function (tensor only; guaranteed for the surrogate, but wider).  Both are
        computed on a tensor grid (``IntervalResult.alternatives``); this selects the reported one.
    signed : bool
        The response is a signed signal (e.g. :math:`x(t)`): :math:`\lambda` on the peak uses
        :math:`|x|` (see :func:`lambda_metrics`).
    executor : concurrent.futures.Executor, optional
    progress : callable, optional
        Passed on to ``f`` (see :func:`evaluate`), e.g. to drive a progress bar.
    max_evaluations : int
        Refuse a study that needs more deterministic solves than this (:func:`n_evaluations`; default
        :data:`MAX_EVALUATIONS`), before any is made: ``order=20`` in three variables is 9262 solves.
    """
    X = interval_points(r, order=order, points=points, grid=grid, level=level, bounds=bounds,
                        max_evaluations=max_evaluations)
    Y = evaluate(f, X, executor, progress=progress)
    return _analyse(Y, X[:-1], r, order, points, grid, level, bounds, scan_max_points, signed)


def interval_points(r, *, order=4, points=None, grid="tensor", level=None, bounds="scan",
                    max_evaluations=MAX_EVALUATIONS):
    """The points :func:`interval_analysis` evaluates the model at, shape (n, r): the collocation grid of
    ``order``/``points`` (or the sparse grid of ``level``) and, last, the nominal (the origin).

    Solve the model there in one batch and pass the responses to :func:`interval_from_values`; the
    arguments are checked as :func:`interval_analysis` checks them."""
    v.in_range("r", r, 1, 20)
    v.choice("grid", grid, ("tensor", "sparse"))
    v.choice("bounds", bounds, ("scan", "inclusion"))
    n = n_evaluations(r, order=order, points=points, grid=grid, level=level)
    if n > max_evaluations:
        raise v.ParameterError(f"the study needs {n} deterministic solves, more than max_evaluations="
                               f"{max_evaluations}; lower the order (or level), or raise max_evaluations")
    if grid == "tensor":
        points = order + 1 if points is None else points
        if points < order + 1:
            raise v.ParameterError(f"points (m) must be >= order + 1 = {order + 1}, got {points}")
        X = collocation_points(r, points)
    else:
        X = sparse_points(r, 2 if level is None else level)
    if bounds == "inclusion" and grid != "tensor":
        raise v.ParameterError("bounds='inclusion' needs grid='tensor'")
    return np.vstack([X, np.zeros((1, r))])


def interval_from_values(values, r, *, order=4, points=None, grid="tensor", level=None, bounds="scan",
                         scan_max_points=5000, signed=False):
    """:func:`interval_analysis` of responses already computed at :func:`interval_points` (same arguments).

    ``values`` has shape (n,) + output_shape, row ``i`` the response at point ``i`` (the nominal last), so
    one batch of solves (e.g. a batched run-up) can be expanded as several outputs without solving again."""
    X = interval_points(r, order=order, points=points, grid=grid, level=level, bounds=bounds,
                        max_evaluations=np.inf)
    Y = np.asarray(values, dtype=float)
    if Y.shape[:1] != (len(X),):
        raise v.ParameterError(f"values must have {len(X)} rows (the points of interval_points, the nominal last), "
                               f"got shape {Y.shape}")
    Y = _finite_responses(Y, X)
    return _analyse(Y, X[:-1], r, order, points, grid, level, bounds, scan_max_points, signed)


def _analyse(Y, X, r, order, points, grid, level, bounds, scan_max_points, signed):
    """Fit, bound and read ``lambda`` from the responses ``Y`` at the grid ``X`` plus the nominal (last row)."""
    Yc, nominal = Y[:-1], Y[-1]
    if grid == "tensor":
        points = order + 1 if points is None else points
        s = fit(Yc, r, order, points)
        method = f"chebyshev tensor n={order} m={points}"
    else:
        level = 2 if level is None else level
        s = fit_sparse(Yc, X, r, level)
        method = f"chebyshev sparse level={level}"
    found = {"scan": _scan(s, r, scan_max_points)}
    if grid == "tensor":
        found["inclusion"] = s.inclusion_bounds()
    alternatives = {}
    for name, (lo, hi) in found.items():
        # The nominal is a computed point: the bounds contain it by definition.
        lo, hi = np.minimum(lo, nominal), np.maximum(hi, nominal)
        pw, pk = lambda_metrics(nominal, lo, hi, signed=signed)
        alternatives[name] = {"lower": lo, "upper": hi, "lambda_pointwise": pw, "lambda_peak": pk,
                              "lambda_max": float(np.max(pw))}
    a = alternatives[bounds]
    return IntervalResult(nominal, a["lower"], a["upper"], a["lambda_pointwise"], a["lambda_max"], a["lambda_peak"],
                          len(X) + 1, f"{method}, bounds={bounds}", s, alternatives)


def scan_model(f, r, *, per_dim=5, executor=None, signed=False):
    """Reference bounds by scanning the full model on a grid of per_dim**r points with the vertices."""
    v.in_range("per_dim", per_dim, 2, 1000)
    X = scan_points(r, per_dim=per_dim)
    Y = evaluate(f, np.vstack([X, np.zeros((1, r))]), executor)
    nominal = Y[-1]
    lo, hi = Y[:-1].min(axis=0), Y[:-1].max(axis=0)
    pw, pk = lambda_metrics(nominal, lo, hi, signed=signed)
    return IntervalResult(nominal, lo, hi, pw, float(np.max(pw)), pk, len(X) + 1, f"scan {per_dim}^{r} + vertices")


def monte_carlo(f, r, *, n=200, seed=0, executor=None, signed=False):
    """Inner bounds from ``n`` uniform random samples plus the vertices (fixed seed)."""
    v.integer("n", n, 1, 10**7)
    v.integer("seed", seed, 0)
    rng = np.random.default_rng(seed)
    X = np.vstack([rng.uniform(-1, 1, (int(n), r)), vertices(r), np.zeros((1, r))])
    Y = evaluate(f, X, executor)
    nominal = Y[-1]
    lo, hi = Y.min(axis=0), Y.max(axis=0)
    pw, pk = lambda_metrics(nominal, lo, hi, signed=signed)
    return IntervalResult(nominal, lo, hi, pw, float(np.max(pw)), pk, len(X), f"monte carlo n={n} seed={seed}")


def narrower(result: IntervalResult, scale, *, scan_max_points=5000, signed=False):
    """Bounds for a narrower box, reusing ``result``'s surrogate: the box [-scale, scale]^r, 0 < scale <= 1.

    With the uncertain degree as the interval variable, a surrogate built on degree
    :math:`\\beta_{max}` serves degree :math:`\\beta` with ``scale = beta / beta_max``; its error
    there is no larger than on the full box (the notebook shows it against direct builds).
    """
    v.in_range("scale", scale, 0.0, 1.0, low_open=True)
    s = result.surrogate
    if s is None:
        raise v.ParameterError("result has no surrogate (scanning and Monte Carlo results have none)")
    r = s.r if hasattr(s, "r") else s.d
    lo, hi = _scan(s, r, scan_max_points, scale)
    lo, hi = np.minimum(lo, result.nominal), np.maximum(hi, result.nominal)
    pw, pk = lambda_metrics(result.nominal, lo, hi, signed=signed)
    return IntervalResult(result.nominal, lo, hi, pw, float(np.max(pw)), pk, 0, result.method + f", sub-box {scale:g}",
                          s)
