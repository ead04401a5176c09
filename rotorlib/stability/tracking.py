r"""Root loci: eigenvalues of a state matrix A(p) along a parameter, tracked by continuity (not re-sorted)."""

from dataclasses import dataclass

import numpy as np
import scipy.optimize

from .. import _validation as _v
from .. import plotting
from ._callback import call_matrix
from .eigen import eigen_stability

__all__ = ["MAX_PARAMETER_VALUES", "RootLocus", "root_locus"]

#: Most parameter values of a root locus.
MAX_PARAMETER_VALUES = 100_000


@dataclass(frozen=True, eq=False)
class RootLocus:
    """Eigenvalues along a parameter, tracked by continuity (from :func:`rotorlib.stability.root_locus`).

    Attributes
    ----------
    parameter_values : ndarray, shape (m,)
        The parameter values p.
    eigenvalues : ndarray of complex, shape (m, n)
        Column j is one branch λ_j(p).
    """

    parameter_values: np.ndarray
    eigenvalues: np.ndarray

    def plot(self, ax=None):
        """Plot each branch in the complex plane, with the parameter marked along it.

        Parameters
        ----------
        ax : matplotlib Axes, optional
            The Axes to draw on; a new figure's Axes when None.
        """
        return plotting.root_locus_plot(self, ax=ax)



def root_locus(build, parameter_values):
    r"""Eigenvalues of A(p) along a parameter, tracked by continuity.

    At the first value the eigenvalues are sorted as by :func:`eigen_stability`; at each next value they are
    matched to the previous ones by the assignment that minimises the sum of distances
    :math:`|\lambda_i(p_{k}) - \hat\lambda_j|` (``scipy.optimize.linear_sum_assignment``), where
    :math:`\hat\lambda_j` is branch j at the previous value, linearly extrapolated from the two previous values
    (from the second step on). The extrapolation carries a branch straight through a crossing, even one that
    falls exactly on a grid point, where two branches meet with equal distances; a fine enough parameter grid is
    the caller's part.

    Parameters
    ----------
    build : callable
        ``build(p)`` returns the state matrix (n × n, real, finite, one shape for every p).
    parameter_values : array_like, shape (m,)
        The parameter values, 1 to 100000 finite numbers, in the order the branches are followed.

    Returns
    -------
    RootLocus

    Examples
    --------
    >>> from rotorlib.stability import state_matrix
    >>> r = root_locus(lambda c: state_matrix(1.0, c, 1.0), [0.0, 1.0, 3.0])
    >>> r.eigenvalues.shape
    (3, 2)
    """
    if not callable(build):
        raise TypeError(f"build must be callable (p -> state matrix), got {_v.describe(build)}")
    values = _v.as_float_array(parameter_values, "parameter_values")
    if values.ndim == 0:
        values = values.reshape(1)
    if values.ndim != 1 or values.size == 0 or values.size > MAX_PARAMETER_VALUES:
        raise ValueError(f"parameter_values must be a 1-D array of 1 to {MAX_PARAMETER_VALUES} values, "
                         f"got shape {values.shape}")
    first = call_matrix(build, values[0], "build", "p")
    rows = [eigen_stability(first).eigenvalues]
    for p in values[1:]:
        lam = np.linalg.eigvals(call_matrix(build, p, "build", "p", first.shape)).astype(complex)
        guess = rows[-1] if len(rows) < 2 else 2.0 * rows[-1] - rows[-2]
        cost = np.abs(guess[:, None] - lam[None, :])
        _, col = scipy.optimize.linear_sum_assignment(cost)
        rows.append(lam[col])
    return RootLocus(parameter_values=values, eigenvalues=np.array(rows))
