"""Generated NumPy code (see :mod:`msds.symbolic.codegen`). Do not edit."""

from . import beam_element, interference_fit, rotating_fit, timoshenko_element

__all__ = ["beam_element", "interference_fit", "rotating_fit", "timoshenko_element"]
