"""Finite elements in space (book Chapter 2).

- :mod:`~rotorlib.fem.basis`: cubic Hermite and hierarchical high-order beam shape functions;
- :mod:`~rotorlib.fem.beam`: the rotating beam (mass, bending and centrifugal
  stiffness), its modes, and the frequencies of a uniform beam;
- :mod:`~rotorlib.fem.campbell`: frequencies against speed, tracked by mode.
"""

from .basis import hermite_cubic
from .beam import ROOTS, RotatingBeam, uniform_beam_frequencies
from .campbell import campbell

__all__ = ["ROOTS", "RotatingBeam", "campbell", "hermite_cubic", "uniform_beam_frequencies"]
