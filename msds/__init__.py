"""msds: companion to Wang et al. (2024), a magnetically suspended dual rotor with uncertain interference fits.

The public API is flat; names are imported on first use, so ``import msds`` does no work and imports
neither matplotlib nor ipywidgets::

    import msds
    model = msds.paper_model()                       # Table 1 + the assumptions register
    rotor = msds.assemble(model, "contracted")       # M, K, C, G per shaft
    msds.modes(rotor, 580.0).natural_frequencies     # rad/s
"""

from importlib import import_module

__version__ = "0.1.0"

_NAMES = {
    # parameters and fit
    "Material": "msds.parameters", "Shaft": "msds.parameters", "Disc": "msds.parameters",
    "Sleeve": "msds.parameters", "LinearBearing": "msds.parameters", "MagneticBearing": "msds.parameters",
    "ShaftBearing": "msds.parameters", "RotorModel": "msds.parameters",
    "InterferenceFit": "msds.fit", "fit_state": "msds.fit", "bending_stiffness": "msds.fit",
    "stiffness_table": "msds.fit", "STIFFNESS_MODELS": "msds.fit",
    "ParameterError": "msds._validate",
    # model building
    "paper_model": "msds.presets.paper_rotor", "load_model": "msds.model_file", "loads_model": "msds.model_file",
    "dump_model": "msds.model_file",
    "assemble": "msds.fe", "AssembledRotor": "msds.fe",
    # solvers
    "modes": "msds.solvers", "campbell": "msds.solvers", "critical_speeds": "msds.solvers",
    "first_bending_critical": "msds.solvers",
    "Unbalance": "msds.solvers.harmonic", "unbalance_set": "msds.solvers.harmonic",
    "harmonic_response": "msds.solvers.harmonic", "steady_state": "msds.solvers.harmonic",
    "journal_amplitudes": "msds.solvers.harmonic",
    "runup": "msds.solvers.runup", "transient": "msds.solvers.runup", "envelope": "msds.solvers.runup",
    # uncertainty
    "Interval": "msds.uncertainty", "uncertain": "msds.uncertainty", "interval_analysis": "msds.uncertainty",
    "scan_model": "msds.uncertainty", "monte_carlo": "msds.uncertainty", "RotorProblem": "msds.uncertainty",
    # calibration and reproduction
    "calibrate": "msds.calibration", "reproduction": "msds.reproduce",
}

__all__ = sorted(_NAMES) + ["__version__"]


def __getattr__(name):
    if name in _NAMES:
        value = getattr(import_module(_NAMES[name]), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'msds' has no attribute {name!r}")


def __dir__():
    return __all__
