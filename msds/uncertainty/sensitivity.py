r"""Sensitivity of a response to each interval variable, and the probabilistic view of the same box.

Everything here works on the surrogate the interval method already built
(:class:`~msds.uncertainty.chebyshev.ChebyshevSurrogate`, on the normalised box
:math:`[-1, 1]^r`): no new deterministic solve, except in :func:`jansen_indices`, the
sampling estimate on the full model that checks the others.

One-at-a-time bands
    :func:`one_at_a_time` moves one variable over :math:`[-1, 1]` with the others at their
    midpoints (0) and reports the band of the response and the uncertain degree of
    Eq. (22) that the variable alone causes.

Variance-based (Sobol) indices
    For independent inputs :math:`x_i` with densities :math:`p_i`, the ANOVA decomposition
    :math:`f = f_0 + \sum_i f_i(x_i) + \sum_{i<j} f_{ij}(x_i, x_j) + \dots` splits the
    variance as :math:`D = \sum_u D_u`.  The first-order index of :math:`x_i` is
    :math:`S_i = D_{\{i\}}/D = \mathrm{Var}(E[f\,|\,x_i])/D` and its total index
    :math:`S_{T_i} = \sum_{u \ni i} D_u / D = E[\mathrm{Var}(f\,|\,x_{\sim i})]/D`
    (Sobol 1993; Homma and Saltelli 1996).

    *Uniform inputs (the interval box read as a uniform law): exact, from the coefficients.*
    The Chebyshev basis is not orthogonal for the uniform measure on :math:`[-1, 1]`, so the
    tensor coefficients are first transformed, axis by axis, to the Legendre basis, which is:
    :math:`T_k = \sum_{j \le k} A_{jk} P_j` with
    :math:`A_{jk} = \frac{2j+1}{2}\int_{-1}^{1} T_k P_j\,dx`, computed by Gauss-Legendre
    quadrature with :math:`n+1` nodes (exact: the integrand has degree :math:`\le 2n`).  With
    :math:`E[P_j P_k] = \delta_{jk}/(2j+1)` for the density :math:`1/2`, the surrogate
    :math:`\sum_{\mathbf j} \ell_{\mathbf j} \prod_i P_{j_i}(x_i)` has

    .. math::

        f_0 = \ell_{\mathbf 0}, \qquad
        D_u = \sum_{\mathbf j:\ \mathrm{supp}(\mathbf j) = u} \ell_{\mathbf j}^2 \prod_i \frac{1}{2 j_i + 1},

    a finite sum with no quadrature or sampling error (the transform is exact to rounding).

    *Any product law (e.g. the truncated normal below): tensor Gauss quadrature.*  The
    surrogate is evaluated on a tensor grid of ``quad_points`` Gauss-Legendre nodes per axis
    weighted by the density, and :math:`\mathrm{Var}(E[f\,|\,x_u])` follows by contracting the
    other axes with the weights.  For the uniform law and ``quad_points >= n + 1`` this is exact
    too, and a test checks that the two methods agree to rounding.

Vector responses (an envelope over speed) give indices per output point; ``aggregated``
indices divide the sum of the partial variances over the outputs by the sum of the variances
(Gamboa, Janon, Klein and Lagnoux 2014), one number per variable.

The probabilistic view
    The interval box says nothing about how likely its points are.  Two laws on each
    normalised variable: ``uniform`` (every interference in the tolerance band equally
    likely) and ``truncnorm`` (a manufacturing process centred on the nominal with standard
    deviation ``sigma`` times the half-width, e.g. 1/3: the tolerance is a 3-sigma band,
    truncated to the band).  :func:`response_distribution` samples the surrogate under either
    and returns the quantiles of the response's peak and of the sample's change of it; the
    interval bounds are the envelope of every law on the box.

Sampling reference
    :func:`jansen_indices` estimates the same indices from ``n (r + 2)`` runs of the full
    model, with the Saltelli (2010) first-order and the Jansen (1999) total estimators on
    scrambled Sobol' points (``scipy.stats.qmc``).
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np
from numpy.polynomial import chebyshev as npc
from numpy.polynomial import legendre as npl

from .. import _validate as v
from .chebyshev import ChebyshevSurrogate

__all__ = ["InputDistribution", "SobolIndices", "OneAtATime", "ResponseDistribution", "chebyshev_to_legendre",
           "legendre_coefficients", "sobol_indices", "one_at_a_time", "jansen_indices", "response_distribution",
           "sample_inputs", "sleeve_energy_shares", "sensitivity_summary", "DISTRIBUTIONS"]

#: Names accepted by :class:`InputDistribution`.
DISTRIBUTIONS = ("uniform", "truncnorm")


@dataclass(frozen=True)
class InputDistribution:
    r"""A law of one normalised interval variable on :math:`[-1, 1]` (every variable independent, the same law).

    Parameters
    ----------
    kind : {"uniform", "truncnorm"}
        ``uniform``: density 1/2.  ``truncnorm``: a normal of mean 0 and standard deviation
        ``sigma`` (in half-widths) truncated to :math:`[-1, 1]`.
    sigma : float
        Standard deviation of the parent normal, in units of the half-width (``truncnorm``
        only), in (0, 10]; 1/3 reads the interval as a 3-sigma tolerance band.
    """

    kind: str = "uniform"
    sigma: float = 1.0 / 3.0

    def __post_init__(self):
        v.choice("distribution", self.kind, DISTRIBUTIONS)
        v.in_range("sigma", self.sigma, 0.0, 10.0, low_open=True)

    @property
    def label(self):
        return "uniform" if self.kind == "uniform" else f"truncated normal (sigma = {self.sigma:.3g} half-widths)"

    def _truncnorm(self):
        from scipy.stats import truncnorm

        return truncnorm(-1.0 / self.sigma, 1.0 / self.sigma, loc=0.0, scale=self.sigma)

    def pdf(self, x):
        """Density at ``x`` (zero outside [-1, 1])."""
        x = np.asarray(x, dtype=float)
        if self.kind == "uniform":
            return np.where(np.abs(x) <= 1, 0.5, 0.0)
        return self._truncnorm().pdf(x)

    def ppf(self, u):
        """Inverse distribution function of ``u`` in [0, 1]."""
        u = np.asarray(u, dtype=float)
        if self.kind == "uniform":
            return 2.0 * u - 1.0
        return np.clip(self._truncnorm().ppf(u), -1.0, 1.0)

    def variance(self):
        """Variance of the variable (normalised units^2)."""
        if self.kind == "uniform":
            return 1.0 / 3.0
        return float(self._truncnorm().var())

    def quadrature(self, n):
        """``n`` Gauss-Legendre nodes on [-1, 1] and weights times the density (summing to 1)."""
        v.in_range("quad_points", n, 1, 4096)
        x, w = npl.leggauss(int(n))
        w = w * self.pdf(x)
        return x, w / w.sum()


def _dist(distribution, sigma):
    if isinstance(distribution, InputDistribution):
        return distribution
    return InputDistribution(distribution, 1.0 / 3.0 if sigma is None else sigma)


def sample_inputs(n, r, distribution="uniform", *, sigma=None, seed=0):
    """``n`` independent samples of ``r`` normalised variables, shape (n, r) (fixed seed).

    Parameters
    ----------
    n, r : int
    distribution : {"uniform", "truncnorm"} or InputDistribution
    sigma : float, optional
        For ``truncnorm`` (half-widths; default 1/3).
    seed : int
    """
    v.in_range("n", n, 1, 10**8)
    v.in_range("r", r, 1, 20)
    d = _dist(distribution, sigma)
    rng = np.random.default_rng(seed)
    return d.ppf(rng.uniform(0.0, 1.0, (int(n), int(r))))


# ---------------------------------------------------------------- Sobol indices

def chebyshev_to_legendre(n):
    r"""Matrix ``A`` (n+1, n+1) with :math:`T_k = \sum_j A_{jk} P_j` (upper triangular).

    :math:`A_{jk} = \frac{2j+1}{2}\int_{-1}^1 T_k P_j\,dx` by Gauss-Legendre quadrature with
    ``n + 1`` nodes, exact for the degree-``2n`` integrand.
    """
    v.in_range("n", n, 0, 200)
    x, w = npl.leggauss(int(n) + 1)
    T = npc.chebvander(x, int(n))  # (q, n+1): T_k(x_q)
    P = npl.legvander(x, int(n))  # (q, n+1): P_j(x_q)
    return (2 * np.arange(n + 1) + 1)[:, None] / 2.0 * (P.T @ (w[:, None] * T))


def legendre_coefficients(surrogate: ChebyshevSurrogate):
    """The surrogate's coefficients in the tensor Legendre basis (same shape as ``surrogate.coefficients``)."""
    _check_surrogate(surrogate)
    A = chebyshev_to_legendre(surrogate.order)
    c = surrogate.coefficients
    for i in range(surrogate.r):
        c = np.moveaxis(np.tensordot(A, c, axes=([1], [i])), 0, i)
    return c


def _check_surrogate(s):
    if not isinstance(s, ChebyshevSurrogate):
        raise v.ParameterError(f"surrogate must be a tensor ChebyshevSurrogate (grid='tensor'), got {type(s).__name__}")


def _subsets(r):
    """Every non-empty subset of range(r), by size then lexicographically."""
    return [u for k in range(1, r + 1) for u in itertools.combinations(range(r), k)]


@dataclass(frozen=True)
class SobolIndices:
    r"""Variance-based sensitivity indices of a response.

    Attributes
    ----------
    first_order, total : ndarray (r,) + output_shape
        :math:`S_i` and :math:`S_{T_i}` (0 where the response has no variance).
    mean, variance : ndarray (output_shape)
        :math:`f_0` and :math:`D` of the response (its units and units^2).
    partial : dict
        ``{u: D_u / D}`` for every non-empty subset ``u`` (a tuple of variable indices), the
        ANOVA shares; they sum to 1.
    aggregated_first_order, aggregated_total : ndarray (r,)
        Indices of the whole output: partial variances summed over the outputs divided by the
        summed variance (equal to ``first_order``/``total`` for a scalar response).
    distribution : str
    method : str
        ``"legendre"`` (exact transform), ``"quadrature"`` or ``"jansen"`` (sampling estimate).
    evaluations : int
        Full-model runs used (0 for the surrogate methods).
    """

    first_order: np.ndarray
    total: np.ndarray
    mean: np.ndarray
    variance: np.ndarray
    partial: dict
    aggregated_first_order: np.ndarray
    aggregated_total: np.ndarray
    distribution: str
    method: str
    evaluations: int = 0

    @property
    def r(self):
        return self.first_order.shape[0]

    def to_dict(self, names=None):
        """Plain data; ``names`` labels the variables (default ``x1..xr``)."""
        names = [f"x{i + 1}" for i in range(self.r)] if names is None else list(names)
        out = {"variables": names, "first_order": self.aggregated_first_order.tolist(),
               "total": self.aggregated_total.tolist(), "distribution": self.distribution, "method": self.method,
               "evaluations": int(self.evaluations)}
        if self.first_order.ndim > 1:
            out["first_order_pointwise"] = np.moveaxis(self.first_order, 0, -1).tolist()
            out["total_pointwise"] = np.moveaxis(self.total, 0, -1).tolist()
        out["interactions"] = {"+".join(names[i] for i in u): float(np.sum(self._partial_var(u)) /
                                                                     max(float(np.sum(self.variance)), 1e-300))
                               for u in self.partial if len(u) > 1}
        return out

    def _partial_var(self, u):
        return self.partial[u] * self.variance


def _indices_from_partials(D_u, D, r, mean, distribution, method, evaluations=0):
    """Assemble :class:`SobolIndices` from partial variances ``{u: D_u}`` and the total variance ``D``."""
    D = np.asarray(D, dtype=float)
    safe = np.where(D > 0, D, 1.0)
    S = np.array([np.where(D > 0, D_u[(i,)] / safe, 0.0) for i in range(r)])
    T = np.array([np.where(D > 0, sum(D_u[u] for u in D_u if i in u) / safe, 0.0) for i in range(r)])
    partial = {u: np.where(D > 0, D_u[u] / safe, 0.0) for u in D_u}
    Dsum = float(np.sum(D))
    agg = lambda parts: np.array([float(np.sum(p)) / Dsum if Dsum > 0 else 0.0 for p in parts])  # noqa: E731
    aS = agg([D_u[(i,)] for i in range(r)])
    aT = agg([sum(D_u[u] for u in D_u if i in u) for i in range(r)])
    return SobolIndices(S, T, np.asarray(mean), D, partial, aS, aT, distribution, method, evaluations)


def _closed_to_partial(Vc, r):
    """Partial variances D_u from closed variances Var(E[f|x_u]) by inclusion-exclusion."""
    D_u = {}
    for u in _subsets(r):
        acc = 0.0
        for k in range(1, len(u) + 1):
            for w in itertools.combinations(u, k):
                acc = acc + (-1) ** (len(u) - k) * Vc[w]
        D_u[u] = acc
    return D_u


def sobol_indices(surrogate: ChebyshevSurrogate, distribution="uniform", *, sigma=None, method=None,
                  quad_points=None):
    r"""Sobol indices of a tensor Chebyshev surrogate, with no model runs.

    Parameters
    ----------
    surrogate : ChebyshevSurrogate
        Built by :func:`msds.uncertainty.interval_analysis` (``grid="tensor"``) on the box
        :math:`[-1, 1]^r`, any output shape.
    distribution : {"uniform", "truncnorm"} or InputDistribution
        The law of every normalised variable (see the module docstring).
    sigma : float, optional
        ``truncnorm`` standard deviation in half-widths (default 1/3).
    method : {"legendre", "quadrature"}, optional
        ``legendre`` (default for the uniform law): exact, from the Legendre coefficients.
        ``quadrature`` (the only one for other laws): tensor Gauss quadrature of the surrogate.
    quad_points : int, optional
        Nodes per axis for ``quadrature`` (default ``order + 1`` for the uniform law, where it is
        exact, and ``max(32, 2 (order + 1))`` for the truncated normal, converged to rounding for the
        surrogates of the interval method).

    Returns
    -------
    SobolIndices
    """
    _check_surrogate(surrogate)
    d = _dist(distribution, sigma)
    method = ("legendre" if d.kind == "uniform" else "quadrature") if method is None else method
    v.choice("method", method, ("legendre", "quadrature"))
    r, n = surrogate.r, surrogate.order
    if method == "legendre":
        if d.kind != "uniform":
            raise v.ParameterError("method='legendre' is exact for the uniform law only; use method='quadrature'")
        L = legendre_coefficients(surrogate)
        out_nd = L.ndim - r
        w = 1.0 / (2 * np.arange(n + 1) + 1)
        norm = np.ones((n + 1,) * r)
        for i in range(r):
            shape = [1] * r
            shape[i] = n + 1
            norm = norm * w.reshape(shape)
        contrib = L**2 * norm.reshape(norm.shape + (1,) * out_nd)
        idx = np.indices((n + 1,) * r).reshape(r, -1).T  # multi-indices in C order
        flat = contrib.reshape((-1,) + L.shape[r:])
        D_u = {u: np.zeros(L.shape[r:]) for u in _subsets(r)}
        for row, j in enumerate(idx):
            supp = tuple(int(i) for i in np.nonzero(j)[0])
            if supp:
                D_u[supp] = D_u[supp] + flat[row]
        D = sum(D_u.values())
        return _indices_from_partials(D_u, D, r, L[(0,) * r], d.kind, "legendre")
    q = (n + 1 if d.kind == "uniform" else max(32, 2 * (n + 1))) if quad_points is None else quad_points
    x, w = d.quadrature(q)
    grid = np.array(np.meshgrid(*[x] * r, indexing="ij")).reshape(r, -1).T
    F = surrogate(grid).reshape((int(q),) * r + surrogate.output_shape)

    mean = _contract(F, w, range(r))
    D = _contract(F**2, w, range(r)) - mean**2
    Vc = {}
    for u in _subsets(r):
        others = [i for i in range(r) if i not in u]
        E_u = _contract(F, w, others)  # shape (q,)*|u| + out
        Vc[u] = _contract(E_u**2, w, range(len(u))) - mean**2
    D_u = _closed_to_partial(Vc, r)
    return _indices_from_partials(D_u, D, r, mean, d.kind, "quadrature")


def _contract(A, w, axes):
    """Weighted sum of ``A`` over ``axes`` (leading quadrature axes) with the 1-D weights ``w``."""
    for ax in sorted(axes, reverse=True):  # descending, so the remaining axes keep their positions
        A = np.tensordot(A, w, axes=([ax], [0]))
    return A


# ---------------------------------------------------------------- sampling reference

def jansen_indices(f, r, n=1024, distribution="uniform", *, sigma=None, seed=0, executor=None):
    r"""Sampling estimate of the Sobol indices of ``f`` (the full model): ``n (r + 2)`` runs.

    With two independent sample matrices :math:`A, B` (n, r) and :math:`A_B^{(i)}` equal to
    :math:`A` with column :math:`i` from :math:`B`,

    .. math::

        S_i \approx \frac{\frac1n\sum f(B)\,[f(A_B^{(i)}) - f(A)]}{D}, \qquad
        S_{T_i} \approx \frac{\frac1{2n}\sum [f(A) - f(A_B^{(i)})]^2}{D}

    (Saltelli et al. 2010, Table 2 (b) and (f); the second is Jansen's), with :math:`D` the
    sample variance of :math:`f(A), f(B)` and every :math:`f` centred on their sample mean (which
    removes from the first-order estimate a noise term proportional to the mean).  The points are
    scrambled Sobol' points in :math:`[0, 1)^{2r}` (``scipy.stats.qmc.Sobol``, ``seed``) mapped by
    the law's inverse distribution function.  Statistical error falls like :math:`n^{-1/2}` or faster.

    Parameters
    ----------
    f : callable
        ``f(x)`` for normalised ``x`` of shape (N, r), returning (N,) + output_shape.
    r : int
    n : int
        Base sample size (a power of 2 keeps the Sobol' points balanced).
    distribution, sigma : see :func:`sobol_indices`.
    seed : int
    executor : concurrent.futures.Executor, optional
        Passed to :func:`msds.uncertainty.analysis.evaluate`.

    Returns
    -------
    SobolIndices
        ``method="jansen"``; ``partial`` holds the first-order shares only.
    """
    from scipy.stats import qmc

    from .analysis import evaluate

    v.in_range("r", r, 1, 20)
    v.in_range("n", n, 2, 10**7)
    d = _dist(distribution, sigma)
    U = qmc.Sobol(2 * int(r), scramble=True, seed=seed).random(int(n))
    U = np.clip(U, 1e-12, 1 - 1e-12)
    A, B = d.ppf(U[:, :r]), d.ppf(U[:, r:])
    blocks = [A, B] + [np.where(np.arange(r) == i, B, A) for i in range(r)]
    Y = evaluate(f, np.vstack(blocks), executor)
    Y = Y.reshape((r + 2, int(n)) + Y.shape[1:])
    # Centre the outputs on their sample mean: the estimators are unchanged in expectation, but the first-order
    # one loses a noise term proportional to the mean (large here: a response varies by percent about its value).
    mean = np.mean(Y[:2].reshape((2 * int(n),) + Y.shape[2:]), axis=0)
    fA, fB, fAB = Y[0] - mean, Y[1] - mean, Y[2:] - mean
    D = np.var(np.concatenate([fA, fB], axis=0), axis=0)
    D_first = {(i,): np.mean(fB * (fAB[i] - fA), axis=0) for i in range(r)}
    D_tot = [0.5 * np.mean((fA - fAB[i]) ** 2, axis=0) for i in range(r)]
    safe = np.where(D > 0, D, 1.0)
    S = np.array([np.where(D > 0, D_first[(i,)] / safe, 0.0) for i in range(r)])
    T = np.array([np.where(D > 0, D_tot[i] / safe, 0.0) for i in range(r)])
    Dsum = float(np.sum(D))
    aS = np.array([float(np.sum(D_first[(i,)])) / Dsum for i in range(r)]) if Dsum > 0 else np.zeros(r)
    aT = np.array([float(np.sum(D_tot[i])) / Dsum for i in range(r)]) if Dsum > 0 else np.zeros(r)
    return SobolIndices(S, T, mean, D, {(i,): S[i] for i in range(r)}, aS, aT, d.kind, "jansen", int(n) * (r + 2))


# ---------------------------------------------------------------- one at a time

@dataclass(frozen=True)
class OneAtATime:
    r"""The response's band when one variable moves over its interval and the others stay at the midpoint.

    Attributes
    ----------
    x : ndarray (n_points,)
        Normalised values scanned (including -1, 0, 1).
    curves : ndarray (r, n_points) + output_shape
        The surrogate along each variable's axis.
    lower, upper : ndarray (r,) + output_shape
        Band of each variable.
    nominal : ndarray (output_shape)
        The response at the midpoint (the surrogate's value there, or the given nominal).
    lambda_peak : ndarray (r,)
        Eq. (22) on the peak (largest value over the output) of the band of each variable alone.
    """

    x: np.ndarray
    curves: np.ndarray
    lower: np.ndarray
    upper: np.ndarray
    nominal: np.ndarray
    lambda_peak: np.ndarray


def one_at_a_time(surrogate, nominal=None, *, points=201):
    """One-at-a-time bands of a surrogate (callable on normalised points; any output shape).

    Parameters
    ----------
    surrogate : callable
        A surrogate on [-1, 1]^r with attribute ``r`` (e.g. ``IntervalResult.surrogate``).
    nominal : array_like, optional
        The response at the midpoint (default: the surrogate's value there); the bands contain it.
    points : int
        Points per axis (odd, so that 0 is one of them; >= 3).

    Returns
    -------
    OneAtATime
    """
    from .analysis import lambda_metrics

    v.in_range("points", points, 3, 100001)
    if int(points) % 2 == 0:
        raise v.ParameterError(f"points must be odd (so that the midpoint 0 is scanned), got {points}")
    r = surrogate.r if hasattr(surrogate, "r") else surrogate.d
    x = np.linspace(-1.0, 1.0, int(points))
    zero = np.zeros((1, r))
    nom = surrogate(zero)[0] if nominal is None else np.asarray(nominal, dtype=float)
    curves, lo, hi, lam = [], [], [], []
    for i in range(r):
        X = np.zeros((x.size, r))
        X[:, i] = x
        y = surrogate(X)
        curves.append(y)
        a, b = np.minimum(y.min(axis=0), nom), np.maximum(y.max(axis=0), nom)
        lo.append(a)
        hi.append(b)
        lam.append(lambda_metrics(nom, a, b)[1])
    return OneAtATime(x, np.array(curves), np.array(lo), np.array(hi), nom, np.array(lam))


# ---------------------------------------------------------------- distributions

@dataclass(frozen=True)
class ResponseDistribution:
    r"""The response's peak under a law on the box, sampled on the surrogate.

    Attributes
    ----------
    distribution : str
    samples : ndarray (n,)
        The peak (largest value over the output; the value itself for a scalar response) of
        each sample, response units.
    change : ndarray (n,)
        Signed relative change of the peak, :math:`(Z - Z^c)/Z^c`.
    lam : ndarray (n,)
        The sample's uncertain degree :math:`|Z - Z^c|/Z^c` (Eq. 22 for one sample).
    nominal : float
        :math:`Z^c`, the peak at the midpoint.
    quantile_levels : ndarray
    quantiles_change, quantiles_lambda : ndarray
        Quantiles of ``change`` and ``lam`` at ``quantile_levels``.
    mean_change, std_change : float
    envelope : (float, float)
        The interval bounds of the peak's relative change (the interval method's answer), when given.
    """

    distribution: str
    samples: np.ndarray
    change: np.ndarray
    lam: np.ndarray
    nominal: float
    quantile_levels: np.ndarray
    quantiles_change: np.ndarray
    quantiles_lambda: np.ndarray
    mean_change: float
    std_change: float
    envelope: tuple = None

    def to_dict(self):
        out = {"distribution": self.distribution, "nominal": float(self.nominal),
               "quantile_levels": self.quantile_levels.tolist(), "quantiles_change": self.quantiles_change.tolist(),
               "quantiles_lambda": self.quantiles_lambda.tolist(), "mean_change": self.mean_change,
               "std_change": self.std_change, "n": int(self.samples.size)}
        if self.envelope is not None:
            out["envelope"] = [float(self.envelope[0]), float(self.envelope[1])]
        return out


def response_distribution(surrogate, nominal=None, distribution="uniform", *, sigma=None, n=20000, seed=0,
                          quantiles=(0.05, 0.5, 0.95), bounds=None, chunk=5000):
    r"""Distribution of the response's peak when the normalised variables follow ``distribution``.

    Parameters
    ----------
    surrogate : callable
        Surrogate on [-1, 1]^r (attribute ``r``); no model runs.
    nominal : float or array_like, optional
        The response at the midpoint (default: the surrogate there); its peak is :math:`Z^c`.
    distribution, sigma : see :func:`sobol_indices`.
    n : int
        Samples.
    seed : int
    quantiles : sequence of float in [0, 1]
    bounds : (lower, upper), optional
        The interval bounds of the response (e.g. ``IntervalResult.lower, .upper``): their peaks
        give ``envelope``, the interval view of the same quantity.
    chunk : int
        Samples evaluated at once (bounds memory for vector responses).

    Returns
    -------
    ResponseDistribution
    """
    v.in_range("n", n, 1, 10**8)
    q = np.asarray(quantiles, dtype=float)
    v.in_range("quantiles", q, 0.0, 1.0)
    d = _dist(distribution, sigma)
    r = surrogate.r if hasattr(surrogate, "r") else surrogate.d
    X = sample_inputs(n, r, d, seed=seed)
    peaks = np.empty(int(n))
    for k in range(0, int(n), int(chunk)):
        y = surrogate(X[k:k + int(chunk)])
        peaks[k:k + int(chunk)] = y.reshape(y.shape[0], -1).max(axis=1)
    nom = surrogate(np.zeros((1, r)))[0] if nominal is None else np.asarray(nominal, dtype=float)
    zc = float(np.max(nom))
    if not zc > 0:
        raise v.ParameterError(f"the nominal peak must be > 0 for relative changes, got {zc!r}")
    change = (peaks - zc) / zc
    lam = np.abs(change)
    env = None
    if bounds is not None:
        lo, hi = (float(np.max(np.asarray(b, dtype=float))) for b in bounds)
        env = ((lo - zc) / zc, (hi - zc) / zc)
    return ResponseDistribution(d.label, peaks, change, lam, zc, q, np.quantile(change, q), np.quantile(lam, q),
                                float(change.mean()), float(change.std()), env)


# ---------------------------------------------------------------- why: strain energy in the sleeves

def sleeve_energy_shares(rotor, speed, unbalances, *, disc=None, factors=None):
    r"""Each sleeve span's share of the strain energy of the mode behind ``disc``'s response at ``speed``.

    The mode is the one that contributes most to the steady unbalance response at ``speed``
    (:func:`msds.solvers.participation.mode_behind`); its shares are
    :math:`\phi^H f_j K^{(j)}_{sleeve}\phi / \phi^H K(f)\phi` (dimensionless; they sum to the
    mode's ``sleeve_energy_fraction``).  A fit whose span stores little of the mode's strain
    energy cannot move its frequency, hence the resonance peak, much: to first order
    :math:`\partial\omega^2/\omega^2 = \sum_j e_j\,\partial f_j/f_j`.

    Returns
    -------
    (ndarray (n_sleeves,), ModeContribution)
    """
    from ..solvers.modes import modes
    from ..solvers.participation import mode_behind

    mb = mode_behind(rotor, speed, unbalances, disc=disc, factors=factors)
    m = modes(rotor, speed, factors=factors)
    j = int(np.argmin(np.abs(m.natural_frequencies - mb.frequency)))
    phi = m.shapes[:, j]
    f = np.ones(len(rotor.sleeve_names)) if factors is None else np.asarray(factors, float)
    K = rotor.stiffness(factors)
    u = float(np.real(phi.conj() @ K @ phi))
    shares = np.array([f[k] * float(np.real(phi.conj() @ rotor.K_sleeves[k] @ phi)) / u
                       for k in range(len(rotor.sleeve_names))])
    return shares, mb


def sensitivity_summary(result, names=None, *, sigma=1.0 / 3.0):
    """Plain-data sensitivity of an interval result (for the command line's ``--sensitivity``).

    Parameters
    ----------
    result : IntervalResult
        From :func:`msds.uncertainty.interval_analysis` with ``grid="tensor"``.
    names : sequence of str, optional
        Variable names (default ``x1..xr``).
    sigma : float
        Standard deviation of the truncated-normal law, half-widths.

    Returns
    -------
    dict
        ``sobol`` (uniform law, exact from the surrogate), ``sobol_truncnorm`` (quadrature) and
        ``one_at_a_time`` (``lambda_peak`` of each variable alone, Eq. 22 on the peak); no model runs.
    """
    s = result.surrogate
    _check_surrogate(s)
    names = [f"x{i + 1}" for i in range(s.r)] if names is None else list(names)
    if len(names) != s.r:
        raise v.ParameterError(f"names must hold one name per variable ({s.r}), got {len(names)}")
    oat = one_at_a_time(s, result.nominal)
    return {"sobol": sobol_indices(s).to_dict(names),
            "sobol_truncnorm": {**sobol_indices(s, "truncnorm", sigma=sigma).to_dict(names), "sigma": float(sigma)},
            "one_at_a_time": {"variables": names, "lambda_peak": oat.lambda_peak.tolist()},
            "evaluations": 0}
