"""Input checks shared by the whole package.

Every check raises :class:`ParameterError` (a :class:`ValueError`) whose
message names the parameter, the value it got and the allowed range, so the
command line can print it as one line.
"""

from __future__ import annotations

import math

import numpy as np

__all__ = ["ParameterError", "positive", "nonnegative", "in_range", "choice", "finite", "integer", "text"]


class ParameterError(ValueError):
    """A parameter is outside its allowed range."""


def _fmt(arr, ok):
    """The offending value (scalar) or the first offending element (array)."""
    arr = np.asarray(arr)
    if arr.size == 1:
        return repr(arr.ravel()[0].item())
    first = arr[~np.asarray(ok)].ravel()[0].item()
    return f"{first!r} (first offending element of an array of shape {arr.shape})"


def _not_a_number(value):
    """Why ``value`` is not a real number (or an array of them), or None if it is one.

    ``numpy.asarray(..., dtype=float)`` would turn ``"1.5"`` into 1.5 and ``True`` into 1.0; a model
    given either is a typo or a wrong type, never a number, so both are refused here.
    """
    if value is None:
        return "None"
    if isinstance(value, (str, bytes)):
        return f"a string ({value!r})"
    if isinstance(value, (bool, np.bool_)):
        return f"a boolean ({value!r})"
    if isinstance(value, np.ndarray):
        if value.dtype.kind in "biuf":
            return None if value.dtype.kind != "b" else "an array of booleans"
        if value.dtype.kind == "c":
            return "complex"
        if value.dtype.kind != "O":
            return f"an array of {value.dtype.name}"
        items = value.ravel().tolist()
    elif isinstance(value, (list, tuple)):
        items = value
    else:
        if isinstance(value, (complex, np.complexfloating)):
            return f"complex ({value!r})"
        return None
    # Iterative walk (no recursion: a hostile nesting depth cannot raise RecursionError here).
    stack = list(items)
    while stack:
        x = stack.pop()
        if isinstance(x, (list, tuple)):
            stack.extend(x)
        elif isinstance(x, np.ndarray):
            why = _not_a_number(x)
            if why:
                return why
        elif isinstance(x, (str, bytes, bool, np.bool_, complex, np.complexfloating)) or x is None:
            return f"a sequence holding {x!r}"
    return None


def finite(name, value):
    """Reject non-numbers (strings, booleans, None, complex), NaN and infinity (never let a silent NaN through)."""
    why = _not_a_number(value)
    if why is not None:
        raise ParameterError(f"{name} must be a number, got {why}")
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError, OverflowError):
        raise ParameterError(f"{name} must be a number, got {value!r}") from None
    if not np.all(np.isfinite(arr)):
        raise ParameterError(f"{name} must be finite, got {_fmt(arr, np.isfinite(arr))}")
    return value


def integer(name, value, low=None, high=None):
    """An integer (Python or NumPy, not a boolean) in ``[low, high]``; returns it as ``int``."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, np.integer)):
        raise ParameterError(f"{name} must be an integer, got {value!r} ({type(value).__name__})")
    if (low is not None and value < low) or (high is not None and value > high):
        lo = "-inf" if low is None else repr(low)
        hi = "inf" if high is None else repr(high)
        raise ParameterError(f"{name} must be an integer in [{lo}, {hi}], got {int(value)!r}")
    return int(value)


#: Largest interference accepted, m (RotorProblem's ``delta`` and the command line's ``--delta``): a centimetre, far
#: beyond any shrink fit on shafts of a few centimetres.
INTERFERENCE_MAX = 1e-2


def single(name, value, unit, hint=None):
    """One number, not an array (``unit`` for the message; ``hint``, e.g. the function to use for many)."""
    if np.ndim(value) != 0:
        raise ParameterError(f"{name} must be a single number ({unit}), got shape {np.shape(value)}"
                             + (f"; {hint}" if hint else ""))
    return value


def text(name, value):
    """A non-empty string (names of shafts, discs, bearings)."""
    if not isinstance(value, str) or not value:
        raise ParameterError(f"{name} must be a non-empty string, got {value!r}")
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
