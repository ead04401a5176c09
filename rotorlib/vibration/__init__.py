"""Vibration basics (book Sections 1.1-1.9).

- :mod:`~rotorlib.vibration.sdof`: one degree of freedom, free and forced
  (Sections 1.1-1.4);
- :mod:`~rotorlib.vibration.mdof`: two and more degrees of freedom, modal
  analysis and modal superposition (Sections 1.5, 1.8-1.9);
- :mod:`~rotorlib.vibration.pendulum`: the pendulum of Lagrange's equations
  (Section 1.7).

Everything is importable from ``rotorlib.vibration`` directly.
"""

from .mdof import (
    ModalAnalysis,
    harmonic_response,
    modal_analysis,
    modal_response,
    two_dof_frequencies,
    two_dof_matrices,
)
from .pendulum import pendulum_energy, pendulum_period, pendulum_response
from .sdof import (
    FrequencyResponse,
    amplification_factor,
    damping_regime,
    forced_response,
    free_response,
    frequency_response,
    peak_amplification,
    phase_angle,
)

__all__ = [
    "FrequencyResponse",
    "ModalAnalysis",
    "amplification_factor",
    "damping_regime",
    "forced_response",
    "free_response",
    "frequency_response",
    "harmonic_response",
    "modal_analysis",
    "modal_response",
    "peak_amplification",
    "pendulum_energy",
    "pendulum_period",
    "pendulum_response",
    "phase_angle",
    "two_dof_frequencies",
    "two_dof_matrices",
]
