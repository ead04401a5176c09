"""Rotor aerodynamics (book Sections 1.10-1.13).

- :mod:`~rotorlib.aero.momentum`: hover, climb and forward-flight inflow by
  momentum theory, Newton-Raphson on Glauert's equation, linear inflow models;
- :mod:`~rotorlib.aero.blade_element`: blade element velocities and loads,
  thrust and power by integration over the disk, blade element momentum theory;
- :mod:`~rotorlib.aero.forcing`: the flap forcing of an elastic blade as a sum
  of separable spanwise x azimuthal terms (Section 1.15);
- :mod:`~rotorlib.aero.thrust`: the thrust–inflow balance, one solver for the
  rigid disk and the elastic rotor;
- :mod:`~rotorlib.aero.operating`: operating points whose thrust and inflow
  are solved together (the blade-element thrust of the controls is the thrust
  that induces the inflow).

Everything is importable from ``rotorlib.aero`` directly.
"""

from .blade_element import (
    RotorCoefficients,
    bemt_inflow,
    rotor_coefficients,
    section_loads,
    section_velocities,
    thrust_coefficient_linear,
)
from .forcing import BladeForcing, SeparableTerm, blade_forcing
from .momentum import (
    INFLOW_MODELS,
    MAX_THRUST_COEFFICIENT,
    ConvergenceWarning,
    InflowSolution,
    LinearInflow,
    climb_inflow,
    forward_flight_inflow,
    hover_inflow,
    ideal_power_coefficient,
    linear_inflow,
)
from .operating import ConsistentInflow, consistent_inflow

__all__ = [
    "INFLOW_MODELS",
    "MAX_THRUST_COEFFICIENT",
    "BladeForcing",
    "ConsistentInflow",
    "ConvergenceWarning",
    "InflowSolution",
    "LinearInflow",
    "RotorCoefficients",
    "SeparableTerm",
    "bemt_inflow",
    "blade_forcing",
    "climb_inflow",
    "consistent_inflow",
    "forward_flight_inflow",
    "hover_inflow",
    "ideal_power_coefficient",
    "linear_inflow",
    "rotor_coefficients",
    "section_loads",
    "section_velocities",
    "thrust_coefficient_linear",
]
