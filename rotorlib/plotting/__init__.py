"""Every matplotlib call of rotorlib.

Functions take ``ax=None`` (or ``axes``/``fig``) and return what they drew on,
so notebook cells stay one line and figures can be composed. matplotlib is
imported only when a plot is asked for. The ``*_explorer(fig, **params)``
functions draw one frame for :mod:`rotorlib.widgets`.
"""

from ._base import STYLE, style
from .aero import FLAP_EXPLORER_CONTROLS, disk_map, flap_explorer, inflow_explorer
from .fem import beam_mode_shapes, campbell_diagram, rotating_beam_explorer
from .vibration import (
    beam_mode_explorer,
    beam_modes,
    forced_vibration_explorer,
    free_vibration_explorer,
    frequency_response,
    mode_components,
    time_response,
    two_dof_explorer,
)

__all__ = [
    "FLAP_EXPLORER_CONTROLS",
    "STYLE",
    "beam_mode_explorer",
    "beam_mode_shapes",
    "beam_modes",
    "campbell_diagram",
    "disk_map",
    "flap_explorer",
    "forced_vibration_explorer",
    "free_vibration_explorer",
    "frequency_response",
    "inflow_explorer",
    "mode_components",
    "rotating_beam_explorer",
    "style",
    "time_response",
    "two_dof_explorer",
]
