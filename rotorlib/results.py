"""Result objects returned by rotorlib's solvers.

Small frozen dataclasses: fields are documented with shape and units, derived
quantities are properties, and ``.plot()`` delegates to :mod:`rotorlib.plotting`
(imported only when a plot is asked for, so results stay cheap to create).
"""

from dataclasses import dataclass

import numpy as np

__all__ = ["FrequencyResponse", "ModalAnalysis"]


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


@dataclass(frozen=True, eq=False)
class ModalAnalysis:
    r"""Natural frequencies and modes of :math:`K\phi = \omega^2 M\phi`.

    Attributes
    ----------
    frequencies : ndarray, shape (n,)
        Natural frequencies in rad/s, ascending.
    modes : ndarray, shape (n, n)
        Mode shapes, one per column, mass-normalized: ``modes.T @ mass @ modes = I``.
    mass, stiffness : ndarray, shape (n, n)
        The matrices analysed.
    """

    frequencies: np.ndarray
    modes: np.ndarray
    mass: np.ndarray
    stiffness: np.ndarray

    @property
    def frequencies_hz(self):
        """ndarray, shape (n,): natural frequencies in Hz."""
        return self.frequencies / (2 * np.pi)

    def to_modal(self, x):
        r"""Modal coordinates :math:`q = \Phi^T M x` of physical ones (last axis)."""
        return np.asarray(x) @ (self.mass @ self.modes)

    def plot(self, ax=None, *, labels=None):
        """Bar chart of the mode shapes, one group of bars per degree of freedom."""
        from . import plotting

        return plotting.mode_components(self, ax=ax, labels=labels)
