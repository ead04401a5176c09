"""Registry entries: rotorlib.flap (the rigid flapping blade)."""

import numpy as np
from matplotlib.figure import Figure
from registry import Entry

from rotorlib import aero, flap

_BLADE = dict(lock_number=8.0, flap_frequency=1.0, advance_ratio=0.3, collective=0.15, twist=-0.14, cyclic_cos=0.03,
              cyclic_sin=-0.09, inflow=0.02)
_RECORD = "a record: stores computed values"


_FIG = Figure(figsize=(2.0, 1.5))
_AX = _FIG.add_subplot()


def _flight():
    return flap.flight_condition(lock_number=8.0, solidity=0.1, advance_ratio=0.3, collective=0.15, twist=-0.14,
                                 n_harmonics=4)


def _blade():
    return flap.FlappingBlade(**{**_BLADE, "inflow": aero.linear_inflow(0.005, advance_ratio=0.3, disk_angle=-0.07)})


ENTRIES = [
    Entry(flap.hover_flap_roots, dict(lock_number=8.0, flap_frequency=1.1)),
    Entry(flap.FlappingBlade, _BLADE),
    Entry(flap.FlappingBlade.coefficients, dict(psi=np.linspace(0, 6, 5)),
          call=lambda **kw: _blade().coefficients(**kw)),
    Entry(flap.FlappingBlade.harmonic_balance, dict(n_harmonics=4), counts=("n_harmonics",),
          call=lambda **kw: _blade().harmonic_balance(**kw)),
    Entry(flap.FlappingBlade.classical_coefficients, {}, call=lambda **kw: _blade().classical_coefficients(**kw)),
    Entry(flap.FlappingBlade.integrate,
          dict(psi=np.linspace(0, 2, 5), flap=0.01, flap_rate=0.0, rtol=1e-8, atol=1e-10),
          call=lambda **kw: _blade().integrate(**kw)),
    Entry(flap.flight_condition, dict(lock_number=8.0, solidity=0.1, advance_ratio=0.3, collective=0.15, twist=-0.14,
                                      cyclic_cos=0.03, cyclic_sin=-0.09, disk_angle=-0.07, flap_frequency=1.0,
                                      lift_slope=5.7, model="drees", n_harmonics=4), counts=("n_harmonics",)),
    Entry(flap.FlightCondition, dict(blade=None, operating_point=None, response=None),
          skip={"blade": _RECORD, "operating_point": _RECORD, "response": _RECORD}),
    Entry(flap.FlightCondition.plot, dict(ax=_AX, points=50), counts=("points",), draws=True,
          call=lambda **kw: (_AX.cla(), _flight().plot(**kw))[1]),
]
ENTRIES.append(Entry(flap.FlappingBlade.system, {}, call=lambda **kw: _blade().system(**kw)))
# many pieces are valid but slow (the blade's coefficients are Python callables): hypothesis skips those draws
ENTRIES.append(Entry(flap.FlappingBlade.floquet, dict(method="piecewise-exponential", n_steps=32), counts=("n_steps",),
                     costly={"n_steps": (1, 1000)}, call=lambda **kw: _blade().floquet(**kw)))
# the search samples 60 Floquet analyses: a shorter interval keeps the mutated calls quick
ENTRIES.append(Entry(flap.flap_instability_onset, dict(lock_number=8.0, flap_frequency=1.0, max_advance_ratio=0.5)))
