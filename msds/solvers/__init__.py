"""Solvers as plain functions: modes, Campbell diagrams, critical speeds."""

from .campbell import Campbell, CriticalSpeed, campbell, critical_speeds, excitation_lines, first_bending_critical
from .modes import Modes, modes, state_matrix

__all__ = ["Modes", "modes", "state_matrix", "Campbell", "CriticalSpeed", "campbell", "critical_speeds",
           "excitation_lines", "first_bending_critical"]
