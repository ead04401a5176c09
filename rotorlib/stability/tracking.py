r"""Root loci: eigenvalues of a state matrix A(p) along a parameter, tracked by continuity (not re-sorted)."""

from dataclasses import dataclass

import numpy as np
import scipy.optimize

from .. import _validation as _v
from .. import plotting
from ..periodic import MAX_STATES
from ._callback import call_matrix
from .eigen import eigen_stability

__all__ = ["MAX_PARAMETER_VALUES", "RootLocus", "match_branches", "root_locus"]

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

        Returns
        -------
        matplotlib Axes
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
        rows.append(match_branches(guess, lam)[0])
    return RootLocus(parameter_values=values, eigenvalues=np.array(rows))


def match_branches(predicted, candidates, *, fold=None):
    r"""Assign ``candidates`` to the branches whose next values were ``predicted``, at least total distance.

    The one continuation step of the library (root loci, Floquet exponents along a parameter): the
    assignment minimises :math:`\sum_i |c_{j(i)} - \hat\lambda_i|` (``scipy.optimize.linear_sum_assignment``),
    so branches that cross keep their identity where sorting would swap them. With ``fold`` = ω, each
    candidate stands for the whole family :math:`c + ik\omega` (Floquet exponents are defined modulo
    :math:`i\,2\pi/T`, §4.4) and the member nearest its branch's prediction is taken.

    Parameters
    ----------
    predicted : array_like, complex, shape (n,)
        The branches' predicted next values (e.g. extrapolated from the last two).
    candidates : array_like, complex, shape (n,)
        The values found at the next parameter, in any order.
    fold : float, optional
        ω > 0: candidates are defined modulo iω. None: taken as they are.

    Returns
    -------
    values : ndarray, complex, shape (n,)
        Each branch's next value (a candidate, shifted by a whole number of iω when ``fold`` is given).
    order : ndarray of int, shape (n,)
        ``values[i]`` comes from ``candidates[order[i]]``.
    distance : float
        The largest distance of a value from its prediction (a step too coarse to follow shows here).

    Examples
    --------
    >>> values, order, _ = match_branches([1.0, 2.0], [2.1, 0.9])
    >>> order.tolist()
    [1, 0]
    >>> match_branches([0.1 + 0.95j], [0.1 - 0.05j], fold=1.0)[0].round(12).tolist()
    [(0.1+0.95j)]
    """
    predicted, candidates = _branch_values(predicted, "predicted"), _branch_values(candidates, "candidates")
    if candidates.shape != predicted.shape:
        raise ValueError(f"candidates must hold one value per branch: {predicted.size} predicted, got "
                         f"{candidates.size} candidates")
    if fold is None:
        options = np.broadcast_to(candidates[None, :], (predicted.size, candidates.size))
    else:
        fold = _v.bounded(fold, "fold", 1e-9, 1e9, why="a frequency step, per unit time")
        options = candidates[None, :] + 1j * fold * np.round((predicted.imag[:, None] - candidates.imag[None, :])
                                                             / fold)
    distance = np.abs(options - predicted[:, None])
    rows, order = scipy.optimize.linear_sum_assignment(distance)
    return options[rows, order], order, float(np.max(distance[rows, order]))


def _branch_values(value, name):
    array = _v.complex_array(value, name)
    if array.size > MAX_STATES:
        raise ValueError(f"{name} must be a 1-D array of 1 to {MAX_STATES} values, got shape {array.shape}")
    return array
