"""Input checks shared by the whole package.

Every check raises :class:`ParameterError` (a :class:`ValueError`) whose
message names the parameter, the value it got and the allowed range, so the
command line can print it as one line.
"""

from __future__ import annotations

import math

import numpy as np

__all__ = ["ParameterError", "positive", "nonnegative", "in_range", "choice", "finite"]


class ParameterError(ValueError):
    """A parameter is outside its allowed range."""


def _fmt(arr, ok):
    """The offending value (scalar) or the first offending element (array)."""
    arr = np.asarray(arr)
    if arr.ndim == 0:
        return repr(arr.item())
    first = arr[~np.asarray(ok)].ravel()[0].item()
    return f"{first!r} (first offending element of an array of shape {arr.shape})"


def finite(name, value):
    """Reject NaN and infinity (never let a silent NaN through)."""
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise ParameterError(f"{name} must be a number, got {value!r}") from None
    if not np.all(np.isfinite(arr)):
        raise ParameterError(f"{name} must be finite, got {_fmt(arr, np.isfinite(arr))}")
    return value


def positive(name, value):
    """``value > 0`` (element-wise for arrays)."""
    finite(name, value)
    arr = np.asarray(value, dtype=float)
    if not np.all(arr > 0):
        raise ParameterError(f"{name} must be > 0, got {_fmt(arr, arr > 0)}")
    return value


def nonnegative(name, value):
    """``value >= 0``."""
    finite(name, value)
    arr = np.asarray(value, dtype=float)
    if not np.all(arr >= 0):
        raise ParameterError(f"{name} must be >= 0, got {_fmt(arr, arr >= 0)}")
    return value


def in_range(name, value, low, high, *, low_open=False, high_open=False):
    """``low <= value <= high``, either end optionally open."""
    finite(name, value)
    arr = np.asarray(value, dtype=float)
    ok_lo = arr > low if low_open else arr >= low
    ok_hi = arr < high if high_open else arr <= high
    ok = ok_lo & ok_hi
    if not np.all(ok):
        lb = "(" if low_open else "["
        rb = ")" if high_open else "]"
        lo = "-inf" if low == -math.inf else repr(low)
        hi = "inf" if high == math.inf else repr(high)
        raise ParameterError(f"{name} must be in {lb}{lo}, {hi}{rb}, got {_fmt(arr, ok)}")
    return value


def choice(name, value, options):
    """``value in options``."""
    if value not in options:
        raise ParameterError(f"{name} must be one of {', '.join(map(repr, options))}; got {value!r}")
    return value
