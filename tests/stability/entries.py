"""Registry entries: rotorlib.stability (chapter 4), its result records and their plots."""

import numpy as np
from matplotlib.figure import Figure
from registry import Entry, cleared

from rotorlib import plotting
from rotorlib import stability as st
from rotorlib.results import EigenStability, FloquetResult, RootLocus, StabilityOnset

_RECORD = "a record: stores computed values"
_FIG = Figure(figsize=(2.0, 1.5))
_AX = _FIG.add_subplot()
_M, _C, _K = np.diag([3.0, 4.0]), np.array([[1.0, 2.0], [3.0, 4.0]]), np.array([[5.0, 0.0], [0.0, 9.0]])
_A = st.state_matrix(_M, _C, _K)


def _build(p):
    return st.state_matrix(1.0, p, 1.0)


def _mathieu(t):
    return np.array([[0.0, 1.0], [-(1.0 - 2.0 * np.cos(2.0 * t)), 0.0]])


def _decay(p):   # one piece: exact for a constant A, and cheap enough for thousands of samples
    return st.floquet(lambda psi: np.array([[p - 1.0]]), period=1.0, method="piecewise-exponential", n_steps=1)


def _cleared(draw):
    return cleared(_AX.figure, draw)


def _eigen():
    return st.eigen_stability(_A)


def _locus():
    return st.root_locus(_build, np.linspace(0.0, 3.0, 5))


def _floquet():
    return st.floquet(_mathieu, period=np.pi)


_PLOT = "a plotting Axes"
_FLOQUET_FIELDS = ("transition_matrix", "multipliers", "period", "method", "n_steps", "tolerance")
ENTRIES = [
    Entry(st.state_matrix, dict(mass=_M, damping=_C, stiffness=_K)),
    Entry(st.eigen_stability, dict(state=_A)),
    Entry(st.root_locus, dict(build=_build, parameter_values=np.linspace(0.0, 3.0, 5))),
    Entry(st.match_branches, dict(predicted=np.array([1.0 + 0.4j, -0.2 + 0.9j]),
                                  candidates=np.array([-0.1 - 0.05j, 1.1 + 0.4j]), fold=1.0)),
    Entry(st.floquet, dict(system=_mathieu, period=np.pi, method="magnus", n_steps=16),
          counts=("n_steps",), costly={"n_steps": (1, 1000), "period": (1e-3, 100.0)}),
    # a tiny step is valid but means thousands of Floquet analyses
    Entry(st.instability_onset, dict(analyse=_decay, start=0.0, stop=2.0, step=0.5, xtol=1e-8),
          costly={"step": (0.05, 2.0)}),
    Entry(StabilityOnset, dict.fromkeys(("parameter", "floquet", "grid", "largest_modulus")),
          skip=dict.fromkeys(("parameter", "floquet", "grid", "largest_modulus"), _RECORD)),
    Entry(EigenStability, dict(eigenvalues=None, tolerance=None), skip=dict.fromkeys(("eigenvalues", "tolerance"),
                                                                                      _RECORD)),
    Entry(RootLocus, dict(parameter_values=None, eigenvalues=None),
          skip=dict.fromkeys(("parameter_values", "eigenvalues"), _RECORD)),
    Entry(FloquetResult, dict.fromkeys(_FLOQUET_FIELDS), skip=dict.fromkeys(_FLOQUET_FIELDS, _RECORD)),
    Entry(EigenStability.plot, dict(ax=_AX), call=_cleared(lambda **kw: _eigen().plot(**kw)), draws=True),
    Entry(RootLocus.plot, dict(ax=_AX), call=_cleared(lambda **kw: _locus().plot(**kw)), draws=True),
    Entry(FloquetResult.plot, dict(ax=_AX), call=_cleared(lambda **kw: _floquet().plot(**kw)), draws=True),
    Entry(plotting.eigenvalue_plane, dict(result=_eigen(), ax=_AX),
          call=_cleared(plotting.eigenvalue_plane), draws=True),
    Entry(plotting.root_locus_plot, dict(result=_locus(), ax=_AX), call=_cleared(plotting.root_locus_plot), draws=True),
    Entry(plotting.floquet_multipliers, dict(result=_floquet(), ax=_AX),
          call=_cleared(plotting.floquet_multipliers), draws=True),
]
