r"""The elastic rotor of the book's Chapter 5: the blade's finite elements, reduced to modes, with its air loads.

* :func:`forward_flight_response` -- the blade's steady response in forward flight (§5.3, Figs 5.2-5.3):
  the rotor's modal basis reducing the air loads of :func:`rotorlib.aero.blade_forcing` for a
  :class:`~rotorlib.examples.FlightCase`, the periodic solution by time finite elements
  (:func:`rotorlib.timefe.periodic_responses`), and the inflow of momentum theory
  (:func:`rotorlib.aero.forward_flight_inflow` or :func:`~rotorlib.aero.linear_inflow`) at the thrust of the
  computed response, iterated to a consistent pair (:func:`rotorlib.aero.thrust.thrust_balance`).
* Beyond the book: :func:`forward_flight_stability` (Floquet exponents of the elastic blade against μ and the
  onset of instability), :func:`root_loads` and :func:`hub_loads` (force summation, and the blade sum that passes
  only multiples of the blade number to the hub), :func:`trim` (the controls for a thrust with no hub moment).
* :func:`hover_stability` -- the roots of the modal hover equation against the Lock number (§5.4,
  Figs 5.4-5.5): the rotor's modal basis reducing the aerodynamic matrices
  of :func:`rotorlib.aero.blade_forcing` (μ = 0), the constant-coefficient state matrix of Chapter 4, and
  its eigenvalues tracked along γ by :func:`rotorlib.stability.root_locus`.

One package, one module per solver, each result class beside the solver that returns it:

* :mod:`~rotorlib.rotor.model` -- :class:`Rotor` and :class:`FlightCase` (also in :mod:`rotorlib.examples`);
  a rotor's modal basis (:meth:`Rotor.modal_basis`) is computed once per rotor and number of modes and
  shared by every solver below, so a trim's thirty-odd responses cost one eigensolve;
* :mod:`~rotorlib.rotor.hover` -- :func:`hover_stability`, :class:`HoverStability`;
* :mod:`~rotorlib.rotor.forward_flight` -- :func:`forward_flight_response`, :class:`ForwardFlightResponse`;
* :mod:`~rotorlib.rotor.flight_stability` -- :func:`forward_flight_stability`, :class:`ForwardFlightStability`;
* :mod:`~rotorlib.rotor.loads` -- :func:`root_loads`, :func:`hub_loads`, :class:`RotorLoads`;
* :mod:`~rotorlib.rotor.trimming` -- :func:`trim`, :class:`TrimResult` (the module named apart from
  the function).
"""

from ._common import MAX_ADVANCE_RATIO, MAX_SLOPE
from .flight_stability import (
    MAX_BRANCH_STEP,
    MAX_STABILITY_MODES,
    MAX_SWEEP,
    MIN_MULTIPLIER_RATIO,
    ForwardFlightStability,
    forward_flight_stability,
)
from .forward_flight import (
    INFLOWS,
    TIME_ERROR_REFUSE,
    TIME_ERROR_WARN,
    ForwardFlightResponse,
    forward_flight_response,
)
from .hover import MAX_LOCK_NUMBERS, HoverStability, hover_stability
from .loads import LOAD_POINTS_PER_BLADE, RotorLoads, hub_loads, root_loads
from .model import MAX_MODES, FlightCase, Rotor
from .trimming import TrimResult, trim

__all__ = [
    "INFLOWS",
    "LOAD_POINTS_PER_BLADE",
    "MAX_ADVANCE_RATIO",
    "MAX_BRANCH_STEP",
    "MAX_LOCK_NUMBERS",
    "MAX_MODES",
    "MAX_SLOPE",
    "MAX_STABILITY_MODES",
    "MAX_SWEEP",
    "MIN_MULTIPLIER_RATIO",
    "TIME_ERROR_REFUSE",
    "TIME_ERROR_WARN",
    "FlightCase",
    "ForwardFlightResponse",
    "ForwardFlightStability",
    "HoverStability",
    "Rotor",
    "RotorLoads",
    "TrimResult",
    "forward_flight_response",
    "forward_flight_stability",
    "hover_stability",
    "hub_loads",
    "root_loads",
    "trim",
]
