"""Interval variables and their normalisation to [-1, 1]."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .. import _validate as v

__all__ = ["Interval", "uncertain", "to_physical", "to_unit", "vertices"]


@dataclass(frozen=True)
class Interval:
    """A closed interval ``[lower, upper]`` (``lower <= upper``, finite).

    ``midpoint`` is :math:`x^c`, ``radius`` :math:`(\\bar x - \\underline x)/2` and
    ``degree`` the paper's uncertain degree :math:`\\beta = r / x^c`.
    """

    lower: float
    upper: float

    def __post_init__(self):
        v.finite("lower", self.lower)
        v.finite("upper", self.upper)
        if not self.upper >= self.lower:
            raise v.ParameterError(f"upper must be >= lower={self.lower!r}, got {self.upper!r}")

    @property
    def midpoint(self):
        return 0.5 * (self.lower + self.upper)

    @property
    def radius(self):
        return 0.5 * (self.upper - self.lower)

    @property
    def degree(self):
        return self.radius / abs(self.midpoint) if self.midpoint != 0 else np.inf


def uncertain(midpoint, degree):
    """The interval ``midpoint * [1 - degree, 1 + degree]`` (Eq. 15), ``0 < degree < 1``."""
    v.finite("midpoint", midpoint)
    v.in_range("uncertain degree", degree, 0.0, 1.0, low_open=True, high_open=True)
    return Interval(midpoint * (1 - degree), midpoint * (1 + degree)) if midpoint >= 0 else \
        Interval(midpoint * (1 + degree), midpoint * (1 - degree))


def to_physical(intervals, x):
    """Map normalised points ``x`` (..., r) in [-1, 1] to the physical intervals."""
    x = np.asarray(x, dtype=float)
    mid = np.array([i.midpoint for i in intervals])
    rad = np.array([i.radius for i in intervals])
    return mid + rad * x


def to_unit(intervals, p):
    """Inverse of :func:`to_physical` (degenerate intervals map to 0)."""
    p = np.asarray(p, dtype=float)
    mid = np.array([i.midpoint for i in intervals])
    rad = np.array([i.radius for i in intervals])
    return np.divide(p - mid, rad, out=np.zeros_like(p), where=rad > 0)


def vertices(r):
    """The 2^r vertices of [-1, 1]^r, shape (2^r, r)."""
    return np.array(np.meshgrid(*[[-1.0, 1.0]] * r, indexing="ij")).reshape(r, -1).T
