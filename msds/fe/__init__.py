"""Finite-element assembly of multi-shaft rotors (calls the generated element matrices)."""

from .assembly import AssembledRotor, DofMap, assemble, sleeve_stiffness

__all__ = ["AssembledRotor", "DofMap", "assemble", "sleeve_stiffness"]
