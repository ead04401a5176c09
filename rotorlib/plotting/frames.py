"""Whole-figure frames of the notebook explorers: they draw what :mod:`rotorlib.widgets` computed.

Each ``*_frame(fig, ...)`` takes a matplotlib Figure and data already computed (arrays, duck-typed result
records), draws one frame into the figure and returns its Axes. Each chapter's frames live in that chapter's
plotting module; this module gathers them under their old address.
"""

from .aero import flap_frame, inflow_frame
from .fem import rotating_beam_frame
from .rotor import forward_flight_frame, hover_stability_frame
from .stability import floquet_exponent_frame, floquet_response_frame, transition_matrix_frame
from .timefe import time_element_frame
from .vibration import beam_mode_frame, forced_vibration_frame, free_vibration_frame, two_dof_frame

__all__ = [
    "beam_mode_frame",
    "flap_frame",
    "floquet_exponent_frame",
    "floquet_response_frame",
    "forced_vibration_frame",
    "forward_flight_frame",
    "free_vibration_frame",
    "hover_stability_frame",
    "inflow_frame",
    "rotating_beam_frame",
    "time_element_frame",
    "transition_matrix_frame",
    "two_dof_frame",
]
