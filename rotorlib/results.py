"""Result objects returned by rotorlib's solvers.

Small frozen dataclasses: fields are documented with shape and units, derived
quantities are properties, and ``.plot()`` delegates to :mod:`rotorlib.plotting`
(imported only when a plot is asked for, so results stay cheap to create).
"""

from dataclasses import dataclass

import numpy as np

__all__ = ["FrequencyResponse"]


@dataclass(frozen=True, eq=False)
class FrequencyResponse:
    """Steady-state amplification and phase of a damped SDOF system.

    Attributes
    ----------
    frequency_ratio : ndarray, shape (n,)
        β = ω/ω_n.
    damping_ratio : ndarray, shape (m,)
        ζ, one row of the tables per value.
    amplification : ndarray, shape (m, n)
        Dynamic amplification factor D (dimensionless), Eq. (1.21).
    phase : ndarray, shape (m, n)
        Phase lag φ in radians, in [0, π].
    """

    frequency_ratio: np.ndarray
    damping_ratio: np.ndarray
    amplification: np.ndarray
    phase: np.ndarray

    @property
    def peak_ratio(self):
        """ndarray, shape (m,): grid β at which D is largest, per damping ratio."""
        return self.frequency_ratio[np.argmax(self.amplification, axis=1)]

    def plot(self, axes=None, *, phase=True):
        """Draw D(β) (the book's Fig. 1.7) and, if ``phase``, φ(β) below it.

        Returns the Axes (a pair when ``phase`` is true).
        """
        from . import plotting

        return plotting.frequency_response(self, axes=axes, phase=phase)
