"""Result objects returned by rotorlib's solvers.

Small frozen dataclasses: fields are documented with shape and units, derived
quantities are properties, and ``.plot()`` delegates to :mod:`rotorlib.plotting`
(imported only when a plot is asked for, so results stay cheap to create).
"""

from dataclasses import dataclass

import numpy as np

from ._fourier import fourier_series
from .integrate import RK4Result
from .stability import EigenStability, FloquetResult, RootLocus, StabilityOnset
from .timefe import TimeResponse


# Chapters 1-2: FrequencyResponse, ModalAnalysis (vibration), InflowSolution, LinearInflow (aero),
# CampbellDiagram (fem.campbell) and PeriodicResponse (flap) live beside their solvers and are re-exported here.
# Interim: loaded on first access, because stability, timefe, integrate, fem.beam and aero.operating still
# import from this module at import time (a plain import would close a cycle); once they no longer do, this
# block becomes `from .vibration import FrequencyResponse, ModalAnalysis` and its three siblings.
def __getattr__(name):
    if name in ("FrequencyResponse", "ModalAnalysis"):
        from . import vibration as home
    elif name in ("InflowSolution", "LinearInflow"):
        from .aero import momentum as home
    elif name == "CampbellDiagram":
        from .fem.campbell import CampbellDiagram

        return CampbellDiagram
    elif name == "PeriodicResponse":
        from .flap import blade as home
    else:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    return getattr(home, name)


__all__ = [
    "BeamModes",
    "CampbellDiagram",  # noqa: F822 (re-exported on access, see __getattr__)
    "EigenStability",
    "FloquetResult",
    "FrequencyResponse",  # noqa: F822 (re-exported on access, see __getattr__)
    "InflowSolution",  # noqa: F822 (re-exported on access, see __getattr__)
    "LinearInflow",  # noqa: F822 (re-exported on access, see __getattr__)
    "ModalAnalysis",  # noqa: F822 (re-exported on access, see __getattr__)
    "PeriodicResponse",  # noqa: F822 (re-exported on access, see __getattr__)
    "RK4Result",
    "RootLocus",
    "StabilityOnset",
    "TimeResponse",
    "fourier_series",
]


@dataclass(frozen=True, eq=False)
class BeamModes:
    r"""Natural frequencies and mode shapes of a rotating beam at one speed.

    Attributes
    ----------
    speed : float
        λ = Ω sqrt(m0 L⁴/EI0).
    frequencies : ndarray, shape (n_modes,)
        ω̄ = ω sqrt(m0 L⁴/EI0), ascending.
    per_rev : ndarray, shape (n_modes,)
        ω/Ω = ω̄/λ (inf at λ = 0).
    x : ndarray, shape (n_points,)
        ξ = x/L where the shapes are given.
    shapes : ndarray, shape (n_points, n_modes)
        Mode shapes, unit maximum, positive tip deflection.
    vectors : ndarray, shape (n_dof, n_modes)
        The same modes as finite-element vectors (free degrees of freedom).
    """

    speed: float
    frequencies: np.ndarray
    per_rev: np.ndarray
    x: np.ndarray
    shapes: np.ndarray
    vectors: np.ndarray

    def plot(self, ax=None):
        """Plot the mode shapes against x/L.

        Parameters
        ----------
        ax : matplotlib Axes, optional
            The Axes to draw on; a new figure's Axes when None.
        """
        from . import plotting

        return plotting.beam_mode_shapes(self, ax=ax)
