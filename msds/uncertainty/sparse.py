r"""Smolyak sparse-grid Chebyshev surrogates on nested Clenshaw-Curtis points (for r >= 4 variables).

Level ``L`` in ``d`` variables uses the combination technique

.. math::

    A(L, d) = \sum_{L+1 \le |i| - d + 1 \le L + d} (-1)^{L + d - |i|}
              \binom{d-1}{L + d - |i|}\; U^{i_1}\otimes\cdots\otimes U^{i_d},

where :math:`U^i` interpolates at the :math:`m_i` Chebyshev extrema
(:math:`m_1 = 1` at 0, :math:`m_i = 2^{i-1}+1`).  The grids are nested, so the
deterministic model runs once per unique point: 41 and 137 points for
``d = 4`` at levels 2 and 3, 113 and 589 for ``d = 7``.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass
from math import comb

import numpy as np
from numpy.polynomial import chebyshev as npc

from .. import _validate as v

__all__ = ["SparseSurrogate", "sparse_points", "fit_sparse"]


def _m(i):
    return 1 if i == 1 else 2 ** (i - 1) + 1


def _cc(i):
    m = _m(i)
    return np.array([0.0]) if m == 1 else -np.cos(np.pi * np.arange(m) / (m - 1))


def _multi_indices(level, d):
    out = []
    for i in itertools.product(range(1, level + 2), repeat=d):
        s = sum(i)
        if d <= s <= d + level and s >= level + 1:
            out.append(i)
    return [i for i in out if level + 1 <= sum(i) <= level + d]


def _key(x):
    return tuple(np.round(x, 12) + 0.0)


def sparse_points(d, level):
    """Unique sparse-grid points, shape (N, d), in a fixed order."""
    v.in_range("d (number of interval variables)", d, 1, 20)
    v.in_range("level", level, 0, 8)
    seen = {}
    for idx in _multi_indices(level, d):
        for p in itertools.product(*[_cc(i) for i in idx]):
            seen.setdefault(_key(np.array(p)), np.array(p))
    return np.array(list(seen.values()))


@dataclass(frozen=True)
class SparseSurrogate:
    """A sum of tensor Chebyshev interpolants (combination technique)."""

    terms: tuple  #: (coefficient, multi-index, Chebyshev coefficients (m_1, ..., m_d) + out)
    d: int
    level: int

    def __call__(self, x):
        x = np.atleast_2d(np.asarray(x, dtype=float))
        if x.shape[-1] != self.d:
            raise v.ParameterError(f"x must have a last axis of length d={self.d}, got shape {x.shape}")
        total = None
        for w, idx, coef in self.terms:
            res = np.tensordot(npc.chebvander(x[:, 0], _m(idx[0]) - 1), coef, axes=([1], [0]))
            for k in range(1, self.d):
                res = np.einsum("nk,nk...->n...", npc.chebvander(x[:, k], _m(idx[k]) - 1), res)
            total = w * res if total is None else total + w * res
        return total


def _cheb_coeffs_extrema(vals, m):
    """Chebyshev coefficients of the interpolant at m extrema -cos(pi j/(m-1)) along axis 0."""
    if m == 1:
        return vals
    x = -np.cos(np.pi * np.arange(m) / (m - 1))
    V = npc.chebvander(x, m - 1)  # exact interpolation: solve the (well-conditioned) Vandermonde system
    return np.tensordot(np.linalg.inv(V), vals, axes=([1], [0]))


def fit_sparse(values, points, d, level):
    """Build a :class:`SparseSurrogate` from model values at :func:`sparse_points` (same order)."""
    vals = np.asarray(values, dtype=float)
    index = {_key(p): k for k, p in enumerate(np.asarray(points))}
    terms = []
    for idx in _multi_indices(level, d):
        s = sum(idx)
        w = (-1) ** (level + d - s) * comb(d - 1, level + d - s)
        grids = [_cc(i) for i in idx]
        sub = np.array([vals[index[_key(np.array(p))]] for p in itertools.product(*grids)])
        coef = sub.reshape(tuple(_m(i) for i in idx) + vals.shape[1:])
        for k, i in enumerate(idx):
            coef = np.moveaxis(_cheb_coeffs_extrema(np.moveaxis(coef, k, 0), _m(i)), 0, k)
        terms.append((w, idx, coef))
    return SparseSurrogate(tuple(terms), int(d), int(level))
