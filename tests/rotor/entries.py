"""Registry entries: rotorlib.rotor (the elastic rotor of Chapter 5)."""

import numpy as np
from matplotlib.figure import Figure
from registry import Entry

from rotorlib import plotting, rotor
from rotorlib.examples import book_flight_cases, hingeless_rotor

_ROTOR = hingeless_rotor()
_FIG = Figure(figsize=(2.0, 1.5))
_AX = _FIG.add_subplot()


_CASE = book_flight_cases()[1]
_QUICK = dict(n_modes=2, n_elements=2, n_nodes=9, tol=1e-8)   # a cheap valid call: mutations run it often
_RESPONSE = rotor.forward_flight_response(_ROTOR, _CASE, **_QUICK)
_RECORD = ("rotor", "case", "inflow_model", "inflow_field", "thrust_coefficient", "iterations", "history",
           "time_error", "model", "response", "_tip", "_root")


_SWEEP = rotor.forward_flight_stability(_ROTOR, advance_ratios=np.linspace(0.0, 0.4, 3), n_modes=1)
_SWEEP_RECORD = ("advance_ratios", "exponents", "multipliers", "n_modes", "onset")
_PAIR = tuple(_FIG.subplots(1, 2))
_HUB = rotor.hub_loads(_RESPONSE)
_TRIM_RECORD = ("case", "response", "residual", "iterations", "history")
_LOADS_RECORD = ("psi", "names", "values", "harmonics", "n_blades")


def _clean(draw):
    def call(**kw):
        for ax in (_AX, *_PAIR):
            if len(ax.get_children()) > 200:
                ax.cla()
        return draw(**kw)
    return call


def _plot(**kw):
    if len(_AX.get_children()) > 200:
        _AX.cla()
    return rotor.hover_stability(_ROTOR, lock_numbers=[0.0, 5.0]).plot(**kw)


ENTRIES = [
    Entry(rotor.hover_stability, dict(rotor=_ROTOR, lock_numbers=np.linspace(0.0, 10.0, 5), n_modes=2),
          counts=("n_modes",)),
    Entry(rotor.HoverStability, dict.fromkeys(("lock_numbers", "roots", "n_modes")),
          skip=dict.fromkeys(("lock_numbers", "roots", "n_modes"), "a record: stores computed values")),
    Entry(rotor.HoverStability.plot, dict(ax=_AX), call=_plot, draws=True),
    Entry(rotor.forward_flight_response,
          dict(rotor=_ROTOR, case=_CASE, inflow="linear", nodes="lobatto", linear_model="drees", max_iter=50, **_QUICK),
          counts=("n_modes", "n_elements", "n_nodes", "max_iter"),
          costly=dict(n_elements=(1, 40), n_nodes=(2, 25), n_modes=(1, 8))),
    Entry(rotor.ForwardFlightResponse, dict.fromkeys(_RECORD),
          skip=dict.fromkeys(_RECORD, "a record: stores computed values")),
    Entry(rotor.ForwardFlightResponse.evaluate, dict(psi=np.linspace(0.0, 7.0, 5)), call=_RESPONSE.evaluate),
    Entry(rotor.ForwardFlightResponse.harmonics, dict(n_harmonics=4), call=_RESPONSE.harmonics,
          counts=("n_harmonics",)),
    Entry(rotor.ForwardFlightResponse.plot, dict(ax=_AX, label="case 2"), call=_clean(_RESPONSE.plot), draws=True),
    Entry(rotor.forward_flight_stability, dict(rotor=_ROTOR, advance_ratios=np.linspace(0.0, 0.4, 3), n_modes=1),
          counts=("n_modes",), costly=dict(n_modes=(1, 4))),
    Entry(rotor.ForwardFlightStability, dict.fromkeys(_SWEEP_RECORD),
          skip=dict.fromkeys(_SWEEP_RECORD, "a record: stores computed values")),
    Entry(rotor.ForwardFlightStability.plot, dict(ax=_PAIR), call=_clean(_SWEEP.plot), draws=True),
    Entry(plotting.floquet_sweep, dict(result=_SWEEP, ax=_PAIR), call=_clean(plotting.floquet_sweep), draws=True),
    Entry(rotor.root_loads, dict(response=_RESPONSE)),
    Entry(rotor.hub_loads, dict(response=_RESPONSE)),
    Entry(rotor.RotorLoads, dict.fromkeys(_LOADS_RECORD),
          skip=dict.fromkeys(_LOADS_RECORD, "a record: stores computed values")),
    Entry(rotor.RotorLoads.amplitude, dict(name="vertical_force", harmonic=4), call=_HUB.amplitude,
          counts=("harmonic",)),
    Entry(rotor.RotorLoads.plot, dict(ax=_PAIR, n_harmonics=8), call=_clean(_HUB.plot), draws=True,
          counts=("n_harmonics",)),
    Entry(plotting.rotor_loads, dict(loads=_HUB, ax=_PAIR, n_harmonics=8), call=_clean(plotting.rotor_loads),
          draws=True, counts=("n_harmonics",)),
    Entry(rotor.trim, dict(rotor=_ROTOR, advance_ratio=0.3, thrust_coefficient=0.0057, disk_angle=0.068,
                           inflow="uniform", twist=-0.14, n_modes=1, tol=1e-8, max_iter=10),
          counts=("n_modes", "max_iter"), costly=dict(n_modes=(1, 3), max_iter=(1, 10))),
    Entry(rotor.TrimResult, dict.fromkeys(_TRIM_RECORD), skip=dict.fromkeys(_TRIM_RECORD, "a record")),
    Entry(plotting.tip_response, dict(result=_RESPONSE, ax=_AX, label="case 2"), call=_clean(plotting.tip_response),
          draws=True),
]
