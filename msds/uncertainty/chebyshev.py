r"""Tensor-product Chebyshev interval expansion (Eq. 18-21 of the paper), batched.

For ``r`` interval variables normalised to :math:`x_i = \cos\theta_i \in [-1, 1]`,

.. math::

    q(x) \approx \sum_{k_1=0}^{n}\cdots\sum_{k_r=0}^{n} \left(\tfrac12\right)^{l(k)}
        \tilde q_{k_1\ldots k_r}\, \cos k_1\theta_1 \cdots \cos k_r\theta_r ,
    \qquad
    \tilde q_{k} = \left(\tfrac{2}{m}\right)^r \sum_{j_1=1}^{m}\cdots\sum_{j_r=1}^{m}
        q(\cos\theta_{j_1}, \ldots, \cos\theta_{j_r}) \prod_i \cos k_i\theta_{j_i},

with :math:`\theta_j = \frac{2j-1}{m}\frac{\pi}{2}` (Gauss-Chebyshev points, ``numpy.polynomial.chebyshev.chebpts1``),
:math:`m \ge n+1` and :math:`l(k)` the number of zero indices.  Corrections to the
paper's transcription (the book's "Auditing the paper" page): the polynomials' argument is the normalised
:math:`x`, not :math:`K`; the right side of Eq. (20) is the deterministic
solution at the collocation points; the exponent :math:`l` is not the element
length.  With ``m = n + 1`` the expansion interpolates the collocation values.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.polynomial import chebyshev as npc

from .. import _validate as v
from .intervals import vertices

__all__ = ["ChebyshevSurrogate", "collocation_points", "fit", "scan_nodes", "scan_points"]


def collocation_points(r, m):
    """Tensor grid of Gauss-Chebyshev points, shape (m^r, r), last variable fastest."""
    v.in_range("r (number of interval variables)", r, 1, 12)
    v.in_range("m (points per variable)", m, 1, 64)
    x = npc.chebpts1(int(m))[::-1]  # cos((2j-1) pi / (2m)), j = 1..m (descending in x)
    return np.array(np.meshgrid(*[x] * int(r), indexing="ij")).reshape(int(r), -1).T


@dataclass(frozen=True)
class ChebyshevSurrogate:
    """Coefficients of the expansion; ``coefficients`` has shape ``(n+1,)*r + output_shape``.

    The stored coefficients already include the :math:`(1/2)^l` factor, so the
    surrogate is :math:`\\sum_k c_k \\prod_i T_{k_i}(x_i)`.
    """

    coefficients: np.ndarray
    order: int
    points: int
    r: int

    @property
    def output_shape(self):
        return self.coefficients.shape[self.r:]

    def __call__(self, x):
        """Evaluate at normalised points ``x`` of shape (N, r); returns (N,) + output_shape."""
        x = np.atleast_2d(np.asarray(x, dtype=float))
        if x.shape[-1] != self.r:
            raise v.ParameterError(f"x must have a last axis of length r={self.r}, got shape {x.shape}")
        T = [npc.chebvander(x[:, i], self.order) for i in range(self.r)]  # (N, n+1) each
        out = self.coefficients
        # Contract the first coefficient axis with each variable in turn, keeping the sample axis.
        res = np.tensordot(T[0], out, axes=([1], [0]))  # (N, n+1, ..., out)
        for i in range(1, self.r):
            res = np.einsum("nk,nk...->n...", T[i], res)
        return res

    def grid_bounds(self, nodes, *, max_numbers=2e6):
        r"""Min and max of the surrogate over the tensor grid ``nodes``^r (``nodes`` 1-D in [-1, 1]).

        The same numbers as evaluating it at every grid point (:meth:`__call__` on :func:`scan_points`), by
        sum factorisation: one axis contracted at a time with the Chebyshev-Vandermonde matrix of the nodes,
        one slab of the grid (first variable fixed) and a block of outputs at a time, so the work is
        :math:`O(p (n+1)^r + p^2 (n+1)^{r-1} + \ldots + p^r (n+1))` per output instead of
        :math:`O(p^r (n+1)^r)`, and the memory at most ``max_numbers`` numbers.  Returns ``(lower, upper)``
        of the output shape.
        """
        g = np.asarray(nodes, dtype=float).ravel()
        T = npc.chebvander(g, self.order)  # (p, n+1)
        p, r, k = g.size, self.r, self.order + 1
        out_shape = self.output_shape
        c = self.coefficients.reshape((k,) * r + (-1,))
        n_out = c.shape[-1]
        block = int(max(1, min(n_out, max_numbers // (p ** (r - 1) + k ** (r - 1)))))
        rows = int(max(1, min(p, max_numbers // (block * (p ** (r - 1) + k ** (r - 1))))))  # grid slabs at once
        lo, hi = np.full(n_out, np.inf), np.full(n_out, -np.inf)
        for o in range(0, n_out, block):
            A = np.tensordot(T, c[..., o:o + block], axes=([1], [0]))  # (p, k, ..., k, block)
            for i in range(0, p, rows):  # slabs of the grid: the first variable at nodes i .. i + rows
                B = A[i:i + rows]
                for j in range(1, r):  # the axis after the j grid axes made so far; tensordot puts it first
                    B = np.tensordot(T, B, axes=([1], [j]))
                B = B.reshape(-1, B.shape[-1])
                lo[o:o + block] = np.minimum(lo[o:o + block], B.min(axis=0))
                hi[o:o + block] = np.maximum(hi[o:o + block], B.max(axis=0))
        return lo.reshape(out_shape), hi.reshape(out_shape)

    def inclusion_bounds(self):
        """Chebyshev inclusion function: ``c_0 -/+ sum_{k != 0} |c_k|`` (every T_k in [-1, 1]).

        Guaranteed to enclose the surrogate's range, but overestimates (and may go negative for amplitudes).
        """
        c = self.coefficients
        c0 = c[(0,) * self.r]
        spread = np.sum(np.abs(c), axis=tuple(range(self.r))) - np.abs(c0)
        return c0 - spread, c0 + spread


def fit(values, r, n, m):
    """Chebyshev coefficients (Eq. 20, with the (1/2)^l factor of Eq. 18) from values at :func:`collocation_points`.

    Parameters
    ----------
    values : array_like, shape (m^r,) + output_shape
        Deterministic responses at the collocation points, in their order.
    r, n, m : int
        Variables, expansion order, points per variable (``m >= n + 1``).
    """
    v.in_range("n (expansion order)", n, 0, 63)
    if m < n + 1:
        raise v.ParameterError(f"m (points per variable) must be >= n + 1 = {n + 1}, got {m}")
    vals = np.asarray(values, dtype=float)
    if vals.shape[0] != m**r:
        raise v.ParameterError(f"values must have m^r = {m ** r} rows, got {vals.shape[0]}")
    theta = (2 * np.arange(1, m + 1) - 1) * np.pi / (2 * m)
    C = np.cos(np.outer(np.arange(n + 1), theta))  # (n+1, m): cos(k theta_j)
    grid = vals.reshape((m,) * r + vals.shape[1:])
    coef = grid
    for i in range(r):  # contract axis i (points) with C -> order axis, moved to position i
        coef = np.moveaxis(np.tensordot(C, coef, axes=([1], [i])), 0, i)
    coef = coef * (2.0 / m) ** r
    # (1/2)^l, l = number of zero indices.
    half = np.ones((n + 1,) * r)
    for i in range(r):
        shape = [1] * r
        shape[i] = n + 1
        h = np.ones(n + 1)
        h[0] = 0.5
        half = half * h.reshape(shape)
    coef = coef * half.reshape(half.shape + (1,) * (vals.ndim - 1))
    return ChebyshevSurrogate(coef, int(n), int(m), int(r))


def scan_nodes(r, *, per_dim=None, max_points=20000):
    """The 1-D nodes of :func:`scan_points`: ``per_dim`` (default the most with ``per_dim^r <= max_points``, at
    least 2) equally spaced points of [-1, 1], both ends included."""
    if per_dim is None:
        per_dim = max(2, int(np.floor(max_points ** (1.0 / r))))
    return np.linspace(-1.0, 1.0, int(per_dim))


def scan_points(r, *, per_dim=None, max_points=20000):
    """Dense tensor grid of [-1, 1]^r including all vertices (for scanning a surrogate or a model)."""
    g = scan_nodes(r, per_dim=per_dim, max_points=max_points)
    pts = np.array(np.meshgrid(*[g] * r, indexing="ij")).reshape(r, -1).T
    return np.unique(np.vstack([pts, vertices(r)]), axis=0)
