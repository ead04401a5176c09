r"""Stability of linear systems: constant-coefficient eigenanalysis, root loci and Floquet theory (book Ch. 4).

* :func:`state_matrix` -- :math:`M q'' + C q' + K q = 0` as :math:`x' = A x`, :math:`x = (q, q')` (Eqs 4.8-4.10).
* :func:`eigen_stability` -- eigenvalues of a constant A: damping rates, frequencies, damping ratios (§4.2-4.3).
* :func:`root_locus` -- eigenvalues of A(p) along a parameter, *tracked* by continuity (not re-sorted);
  :func:`match_branches`, its one continuation step (also used for Floquet exponents along μ).
* :func:`instability_onset` -- the first parameter value at which a Floquet analysis turns unstable.
* :func:`floquet` -- the transition matrix :math:`\Phi(T, 0)` of a periodic :math:`A(\psi)`, its multipliers and
  characteristic exponents (§4.4-4.6), by a sixth-order Magnus product (default), DOP853, or the book's
  piecewise-exponential product (Eqs 4.23-4.28, second order).

One idea per file: :mod:`.eigen`, :mod:`.tracking`, :mod:`.floquet` (the methods as a table), :mod:`.onset`;
each result class lives beside its solver. :func:`state_matrix` is :func:`rotorlib.periodic.state_matrix`.
"""

from ..periodic import MAX_STATES, state_matrix
from .eigen import TOLERANCE, EigenStability, eigen_stability
from .floquet import (
           BLOCK_FLOATS,
           DEFAULT_STEPS,
           MAGNUS_START,
           MAGNUS_TOLERANCE,
           MAX_STEPS,
           METHODS,
           FloquetResult,
           floquet,
)
from .onset import MAX_ONSET_SAMPLES, StabilityOnset, instability_onset
from .tracking import MAX_PARAMETER_VALUES, RootLocus, match_branches, root_locus

__all__ = ["BLOCK_FLOATS", "DEFAULT_STEPS", "MAGNUS_START", "MAGNUS_TOLERANCE", "MAX_ONSET_SAMPLES",
           "MAX_PARAMETER_VALUES", "MAX_STATES", "MAX_STEPS", "METHODS", "TOLERANCE", "EigenStability",
           "FloquetResult", "RootLocus", "StabilityOnset", "eigen_stability", "floquet", "instability_onset",
           "match_branches", "root_locus", "state_matrix"]
