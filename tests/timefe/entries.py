"""Registry entries: rotorlib.timefe (finite elements in time), its TimeResponse, its plot, and the elastic
blade's ReducedRotorModel.system (the time elements' input from chapter 2)."""

from functools import cache

import numpy as np
from matplotlib.figure import Figure
from registry import Entry, cleared

from rotorlib import aero, fem, plotting, timefe
from rotorlib.periodic import PeriodicSystem
from rotorlib.results import TimeResponse

_RECORD = "a record: stores computed values"
_FIG = Figure(figsize=(2.0, 1.5))
_AX = _FIG.add_subplot()
_M, _C, _K = np.diag([3.0, 4.0]), np.array([[0.5, 0.1], [0.2, 0.4]]), np.array([[5.0, -1.0], [-1.0, 9.0]])


def _system():
    return PeriodicSystem(_M, lambda psi: _C * (1 + 0.2 * np.cos(psi)), _K,
                          lambda psi: np.array([np.sin(psi), np.cos(2 * psi)]))


@cache
def _periodic():
    return timefe.periodic_response(_system(), n_elements=2, n_nodes=5)


@cache
def _initial():
    return timefe.initial_value_response(_system(), q0=[0.1, 0.0], v0=[0.0, 0.2], t_end=3.0, n_elements=3, n_nodes=4)


@cache
def _model():
    beam = fem.RotatingBeam.uniform(n_elements=2, order=5, hub_offset=0.05)
    forcing = aero.blade_forcing(advance_ratio=0.3, collective=0.12, twist=-0.14, cyclic_cos=0.02, cyclic_sin=-0.08,
                                 inflow=0.04)
    return fem.reduce(beam, forcing, speed=6.0, n_modes=2, scale=2.0)


def _cleared(draw):
    return cleared(_FIG, draw)


_FIELDS = ("psi", "displacement", "velocity", "n_elements", "n_nodes", "nodes", "periodic", "period", "edges")

ENTRIES = [
    Entry(timefe.periodic_response, dict(system=_system(), n_elements=2, n_nodes=5, nodes="lobatto"),
          counts=("n_elements", "n_nodes")),
    Entry(timefe.initial_value_response,
          dict(system=_system(), q0=np.array([0.1, 0.0]), v0=np.array([0.0, 0.2]), t_end=3.0, n_elements=3, n_nodes=4,
               nodes="equispaced"),
          counts=("n_elements", "n_nodes")),
    Entry(timefe.element_nodes, dict(n_nodes=5, nodes="lobatto", start=0.0, end=2.0), counts=("n_nodes",)),
    Entry(timefe.shape_functions, dict(psi=np.linspace(0.5, 1.5, 4), n_nodes=4, nodes="equispaced", start=0.5,
                                       end=1.5, derivative=1), counts=("n_nodes", "derivative")),
    Entry(TimeResponse, dict.fromkeys(_FIELDS), skip=dict.fromkeys(_FIELDS, _RECORD)),
    Entry(TimeResponse.evaluate, dict(psi=np.linspace(-1.0, 8.0, 5), derivative=1), counts=("derivative",),
          call=lambda **kw: _periodic().evaluate(**kw)),
    Entry(timefe.periodic_responses,
          dict(system=_system(), loads=[lambda p: np.stack([np.cos(p), 0 * p], axis=1)], n_elements=2, n_nodes=5,
               nodes="lobatto"),
          counts=("n_elements", "n_nodes")),
    Entry(timefe.superpose, dict(base=_periodic(), terms=[(0.5, _periodic())])),
    Entry(TimeResponse.velocity_mismatch, dict(psi=np.linspace(0.0, 3.0, 5)),
          call=lambda **kw: _initial().velocity_mismatch(**kw)),
    Entry(TimeResponse.velocity_at, dict(psi=np.linspace(0.0, 3.0, 5)), call=lambda **kw: _initial().velocity_at(**kw)),
    Entry(TimeResponse.plot, dict(ax=_AX, velocity=True), call=_cleared(lambda **kw: _periodic().plot(**kw)),
          draws=True),
    Entry(fem.ReducedRotorModel.system, {}, call=lambda **kw: _model().system(**kw)),
    Entry(plotting.time_fe_response, dict(response=_initial(), ax=_AX, velocity=False),
          call=_cleared(plotting.time_fe_response), draws=True),
]
