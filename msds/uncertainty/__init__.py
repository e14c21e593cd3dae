"""Interval uncertainty: intervals, Chebyshev surrogates (tensor and sparse), bounds, references."""

from .analysis import (MAX_EVALUATIONS, IntervalResult, evaluate, interval_analysis, interval_from_values,
                       interval_points, lambda_metrics, monte_carlo, n_evaluations, narrower, scan_model)
from .chebyshev import ChebyshevSurrogate, collocation_points, fit, scan_points
from .intervals import Interval, to_physical, to_unit, uncertain, vertices
from .problems import TARGETS, VARIABLES, RotorProblem, runup_bands
from .sparse import SparseSurrogate, fit_sparse, sparse_points

__all__ = ["Interval", "uncertain", "to_physical", "to_unit", "vertices", "ChebyshevSurrogate", "collocation_points",
           "fit", "scan_points", "SparseSurrogate", "sparse_points", "fit_sparse", "IntervalResult", "evaluate",
           "interval_analysis", "interval_points", "interval_from_values", "lambda_metrics", "monte_carlo", "narrower", "scan_model", "VARIABLES", "TARGETS",
           "RotorProblem", "runup_bands", "n_evaluations", "MAX_EVALUATIONS"]
