"""Registry entries: rotorlib.integrate (fixed-step RK4, book Section 3.9) and its result record."""

import numpy as np
from matplotlib.figure import Figure
from registry import Entry

from rotorlib.integrate import rk4, rk4_system
from rotorlib.periodic import PeriodicSystem
from rotorlib.results import RK4Result

_RECORD = "a record: stores computed values"
_AX = Figure(figsize=(2.0, 1.5)).add_subplot()


def _decay(t, y):
    # works for any shape of y (the "flat" and "scalar" mutations of y0 change it)
    return -0.5 * y + np.sin(t)


_SYSTEM = PeriodicSystem(np.diag([3.0, 4.0]), lambda psi: np.array([[1.0, 0.2], [0.3, 0.8]]) * (1 + 0.1 * np.sin(psi)),
                         np.diag([5.0, 9.0]), lambda psi: np.array([np.sin(psi), np.cos(psi)]))

ENTRIES = [
    # a tiny step or a long span is valid and only slow (Python-level steps): hypothesis skips those draws
    Entry(rk4, dict(fun=_decay, t_span=[0.0, 2.0], y0=np.array([1.0, -0.5]), step=0.25, save_every=2),
          counts=("save_every",), costly={"step": (1e-3, np.inf)}),
    Entry(rk4_system, dict(system=_SYSTEM, q0=np.array([0.1, 0.0]), v0=np.array([0.0, -0.2]), t_end=3.0, step=0.25,
                           save_every=3),
          counts=("save_every",), costly={"step": (1e-3, np.inf), "t_end": (0.0, 100.0)}),
    Entry(RK4Result, dict(t=None, y=None, step=None, last_step=None, n_steps=None, nfev=None),
          skip=dict.fromkeys(("t", "y", "step", "last_step", "n_steps", "nfev"), _RECORD)),
    Entry(RK4Result.plot, dict(ax=_AX, labels=["x", "v"]), skip={"ax": "a matplotlib Axes"}, draws=True,
          call=lambda **kw: (_AX.cla(), rk4(_decay, [0.0, 1.0], np.array([1.0, 0.0]), step=0.25).plot(**kw))[1]),
]
