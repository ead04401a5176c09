"""Gauss-Legendre rules on an interval and over a mesh of elements (floor 0: numpy only).

Every quadrature of the library maps the reference rule on [-1, 1] the same way; written once here.
"""

import functools

import numpy as np


@functools.cache
def _reference(n_points):
    points, weights = np.polynomial.legendre.leggauss(n_points)
    points.setflags(write=False)
    weights.setflags(write=False)
    return points, weights


def gauss(n_points, start=-1.0, end=1.0):
    """The ``n_points``-point Gauss-Legendre rule on [start, end]: (points, weights), each shape (n_points,).

    Exact for polynomials of degree 2 n_points - 1; the weights sum to ``end - start``.
    """
    t, w = _reference(int(n_points))
    half = 0.5 * (end - start)
    return start + half * (t + 1.0), half * w


def over_elements(edges, n_points):
    """The rule on each element of the mesh ``edges`` (shape (E+1,)): points and weights of shape (E, n_points)."""
    edges = np.asarray(edges, dtype=float)
    t, w = _reference(int(n_points))
    half = 0.5 * np.diff(edges)[:, None]
    return edges[:-1, None] + half * (t[None, :] + 1.0), half * w[None, :]
