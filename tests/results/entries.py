"""Registry entries: the records of the vibration and flap solvers (re-exported by rotorlib.results) and
fourier_series.

(BeamModes, CampbellDiagram, LinearInflow and InflowSolution are registered with the fem and aero areas.)
"""

import numpy as np
from matplotlib.figure import Figure
from registry import Entry, cleared

from rotorlib import flap, results
from rotorlib import vibration as vib

_RECORD = "a record: stores computed values"
_FIG = Figure(figsize=(2.0, 1.5))
_AX = _FIG.add_subplot()
_PAIR = tuple(_FIG.subplots(2, 1))
_M = np.diag([2.0, 1.0])
_K = np.array([[3.0, -1.0], [-1.0, 1.0]])
_SERIES = dict(mean=0.05, cos=np.array([0.02, -0.01]), sin=np.array([-0.03, 0.004]))


def _cleared(draw):
    return cleared(_FIG, draw)


def _frequency_response():
    return vib.frequency_response(np.linspace(0.0, 3.0, 7), damping_ratio=[0.1, 0.3])


def _modal():
    return vib.modal_analysis(mass=_M, stiffness=_K)


def _periodic():
    return flap.PeriodicResponse(**_SERIES, residual=0.0)


ENTRIES = [
    Entry(results.fourier_series, dict(psi=np.linspace(0.0, 6.0, 5), **_SERIES, derivative=1),
          counts=("derivative",)),
    Entry(vib.FrequencyResponse, dict(frequency_ratio=None, damping_ratio=None, amplification=None, phase=None),
          skip=dict.fromkeys(("frequency_ratio", "damping_ratio", "amplification", "phase"), _RECORD)),
    Entry(vib.FrequencyResponse.plot, dict(ax=_PAIR, phase=True),
          call=_cleared(lambda **kw: _frequency_response().plot(**kw)), draws=True),
    Entry(vib.ModalAnalysis, dict(frequencies=None, modes=None, mass=None, stiffness=None),
          skip=dict.fromkeys(("frequencies", "modes", "mass", "stiffness"), _RECORD)),
    Entry(vib.ModalAnalysis.to_modal, dict(x=np.array([[0.1, -0.2], [0.3, 0.0]])),
          call=lambda **kw: _modal().to_modal(**kw)),
    Entry(vib.ModalAnalysis.plot, dict(ax=_AX, labels=["m1", "m2"]),
          call=_cleared(lambda **kw: _modal().plot(**kw)), draws=True),
    Entry(flap.PeriodicResponse, dict(mean=None, cos=None, sin=None, residual=None),
          skip=dict.fromkeys(("mean", "cos", "sin", "residual"), _RECORD)),
    Entry(flap.PeriodicResponse.__call__, dict(psi=np.linspace(0.0, 6.0, 5), derivative=2), counts=("derivative",),
          call=lambda **kw: _periodic()(**kw)),
]
ENTRIES.append(Entry(flap.PeriodicResponse.plot, dict(ax=_AX, points=50), counts=("points",),
                     call=_cleared(lambda **kw: _periodic().plot(**kw)), draws=True))
