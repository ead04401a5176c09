"""The rigid flapping blade (book Section 1.14).

- :mod:`~rotorlib.flap.blade`: the flap equation, :class:`FlappingBlade` (harmonic balance, time
  integration, Floquet stability), its periodic response and the hover roots;
- :mod:`~rotorlib.flap.flight`: the blade in the inflow its own thrust induces.

Everything is importable from ``rotorlib.flap`` directly.
"""

from .blade import MAX_BLADE_ADVANCE_RATIO as MAX_BLADE_ADVANCE_RATIO
from .blade import MAX_FLAP_FREQUENCY as MAX_FLAP_FREQUENCY
from .blade import MAX_LOCK_NUMBER as MAX_LOCK_NUMBER
from .blade import (
    FlappingBlade,
    PeriodicResponse,
    flap_instability_onset,
    hover_flap_roots,
)
from .flight import FlightCondition, flight_condition

__all__ = [
    "FlappingBlade",
    "FlightCondition",
    "PeriodicResponse",
    "flap_instability_onset",
    "flight_condition",
    "hover_flap_roots",
]
