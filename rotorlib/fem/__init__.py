"""Finite elements in space (book Chapter 2).

- :mod:`~rotorlib.fem.basis`: cubic Hermite and hierarchical high-order beam shape functions;
- :mod:`~rotorlib.fem.beam`: the rotating beam (mass, bending and centrifugal
  stiffness), its modes, and the frequencies of a uniform beam;
- :mod:`~rotorlib.fem.campbell`: frequencies against speed, tracked by mode;
- :mod:`~rotorlib.fem.series`: the same frequencies to 30 digits by the
  Frobenius power series (Wright et al. 1982), an independent check.
"""

from .basis import hermite_cubic
from .beam import ROOTS, RotatingBeam, uniform_beam_frequencies
from .campbell import campbell
from .series import frobenius_frequencies

__all__ = ["ROOTS", "RotatingBeam", "campbell", "frobenius_frequencies", "hermite_cubic", "uniform_beam_frequencies"]
