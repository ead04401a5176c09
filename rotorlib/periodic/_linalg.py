r"""The linear algebra the periodic-coefficient solvers share: the one first-order state matrix and the
equilibration factors of a scaled solve and the square-matrix check (public names of a private module)."""

import numpy as np

from .. import _validation as _v

__all__ = ["constant", "first_order", "reciprocal", "square"]


def constant(stack):
    """Whether a stack of matrices (m, n, n) holds the same matrix at every azimuth."""
    return stack.shape[0] > 1 and bool(np.all(stack == stack[:1]))


def first_order(mass, damping, stiffness):
    r"""The state matrix :math:`A = \begin{bmatrix} 0 & I \\ -M^{-1}K & -M^{-1}C \end{bmatrix}` of
    :math:`M q'' + C q' + K q = 0` in the state :math:`x = (q, q')`, for one (n, n) triple or a stack
    (m, n, n), with :math:`M^{-1}[K\;C]` obtained by solving with M (never inverting it; one solve for a
    stack whose mass is the same at every azimuth).

    Returns
    -------
    ndarray, shape (2n, 2n) or (m, 2n, 2n)
    """
    n = mass.shape[-1]
    right = np.concatenate([stiffness, damping], axis=-1)
    if mass.ndim == 3 and constant(mass):     # one solve with M for every azimuth
        lower = -np.linalg.solve(mass[0], right.transpose(1, 0, 2).reshape(n, -1))
        lower = lower.reshape(n, mass.shape[0], 2 * n).transpose(1, 0, 2)
    else:
        lower = -np.linalg.solve(mass, right)
    upper = np.broadcast_to(np.concatenate([np.zeros((n, n)), np.eye(n)], axis=-1), lower.shape)
    return np.concatenate([upper, lower], axis=-2)


def reciprocal(maxima):
    """1 / max|entry| per row or column (1 where it is zero): the equilibration factors.

    Returns
    -------
    ndarray, the shape of ``maxima``
    """
    out = np.ones_like(maxima)
    np.divide(1.0, maxima, out=out, where=maxima > 0)
    return out


def square(value, name, limit):
    """``value`` as a non-empty square float matrix of at most ``limit`` rows (a number is 1 × 1).

    Returns
    -------
    ndarray, shape (n, n)
    """
    array = _v.as_float_array(value, name)
    if array.ndim == 0:
        array = array.reshape(1, 1)
    if array.ndim != 2 or array.shape[0] != array.shape[1] or array.shape[0] == 0:
        raise ValueError(f"{name} must be a number or a non-empty square matrix, got shape {array.shape}")
    if array.shape[0] > limit:
        raise ValueError(f"{name} must have at most {limit} rows, got {array.shape[0]}")
    return array
