"""Registry entries: rotorlib.periodic (the periodic-coefficient system of chapters 3-5)."""

import numpy as np
from registry import Entry

from rotorlib.periodic import Coefficients, HarmonicResponse, PeriodicSystem, as_system, harmonic_balance

_M, _C, _K = np.diag([3.0, 4.0]), np.array([[1.0, 2.0], [3.0, 4.0]]), np.array([[5.0, 0.0], [0.0, 9.0]])
_KW = dict(mass=_M, damping=lambda psi: _C * (1 + 0.1 * np.cos(psi)), stiffness=_K,
           forcing=lambda psi: np.array([np.sin(psi), np.cos(psi)]), period=2 * np.pi)


def _system():
    return PeriodicSystem(**_KW)


ENTRIES = [
    Entry(PeriodicSystem, _KW),
    Entry(PeriodicSystem.at, dict(psi=np.linspace(0, 6, 4)), call=lambda **kw: _system().at(**kw)),
    Entry(PeriodicSystem.state_matrix, dict(psi=np.linspace(0, 6, 4)),
          call=lambda **kw: _system().state_matrix(**kw)),
    Entry(PeriodicSystem.homogeneous, {}, call=lambda **kw: _system().homogeneous(**kw)),
    Entry(Coefficients, dict(mass=_M, damping=_C, stiffness=_K, forcing=np.zeros(2)),
          skip={k: "a record: stores computed values" for k in ("mass", "damping", "stiffness", "forcing")}),
]
ENTRIES.append(Entry(PeriodicSystem.from_function,
                     dict(coefficients=lambda psi: (_M, _C * (1 + 0.1 * np.cos(psi)), _K, np.array([np.sin(psi), 0.0])),
                          period=2 * np.pi, vectorized=False)))
ENTRIES.append(Entry(harmonic_balance, dict(system=_system(), n_harmonics=4), counts=("n_harmonics",),
                     costly=dict(n_harmonics=(1, 100))))
_HB = harmonic_balance(_system(), n_harmonics=3)
_HB_RECORD = ("mean", "cos", "sin", "period", "residual")
ENTRIES.append(Entry(HarmonicResponse, dict.fromkeys(_HB_RECORD),
                     skip=dict.fromkeys(_HB_RECORD, "a record: stores computed values")))
ENTRIES.append(Entry(HarmonicResponse.__call__, dict(psi=np.linspace(0.0, 7.0, 5), derivative=1), call=_HB))
ENTRIES.append(Entry(as_system, dict(value=_system(), name="system", alternative="a callable"),
                     aliases=dict(value=("system",)),
                     skip=dict(name="the argument's name, for the message", alternative="text for the message")))
