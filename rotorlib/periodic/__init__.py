r"""One input type for chapters 3-5: a linear system with periodic coefficients.

.. math::
    M(\psi)\,q'' + C(\psi)\,q' + K(\psi)\,q = F(\psi), \qquad
    M, C, K, F \text{ periodic in } \psi \text{ with period } T.

* :class:`PeriodicSystem` (:mod:`.system`) -- the system, validated once at construction; :func:`as_system`,
  the one check "must be a PeriodicSystem" of every consumer.
* :func:`state_matrix` (:mod:`.state`) -- the first-order matrix :math:`A = [0, I; -M^{-1}K, -M^{-1}C]`, the
  one the whole library uses (also :meth:`PeriodicSystem.state_matrix` and :func:`rotorlib.stability.state_matrix`).
* :func:`harmonic_balance` (:mod:`.harmonic`) -- the periodic response as a Fourier series.

.. rubric:: References

Ganguli & Panchore (2016), Eqs. (1.107), (2.60)-(2.61), (3.2)-(3.3), (4.8)-(4.10), (4.29)-(4.33).
"""

from .harmonic import MAX_HARMONICS, MAX_UNKNOWNS, HarmonicResponse, harmonic_balance
from .state import MAX_STATES, state_matrix
from .system import MASS_RCOND, MAX_DOF, PERIODICITY_RTOL, Coefficients, PeriodicSystem, as_system

__all__ = ["MASS_RCOND", "MAX_DOF", "MAX_HARMONICS", "MAX_STATES", "MAX_UNKNOWNS", "PERIODICITY_RTOL", "Coefficients",
           "HarmonicResponse", "PeriodicSystem", "as_system", "harmonic_balance", "state_matrix"]
