r"""Beam element shape functions: cubic Hermite plus hierarchical bubbles (book Sections 2.6-2.8).

On the reference element :math:`t \in [-1, 1]` (physical length h,
:math:`x = x_a + (1 + t)h/2`) the four cubic Hermite functions carry the
deflection and slope at the two nodes,

.. math::
    H_1 = \tfrac14(1-t)^2(2+t),\quad H_2 = \tfrac h8(1-t)^2(1+t),\quad
    H_3 = \tfrac14(1+t)^2(2-t),\quad H_4 = \tfrac h8(1+t)^2(t-1),

and an element of order p adds p - 3 *bubbles*
:math:`b_n = (1-t^2)^2P_n^{(2,2)}(t)`, n = 0..p-4, which vanish with their slope
at both nodes (so C¹ continuity is kept) and whose second derivatives are
Legendre polynomials: for a uniform beam their bending stiffness is diagonal,
which keeps high-order elements well conditioned. Order 3 is the book's cubic
element; the higher orders are the variable-order elements of Hodges &
Rutkowski (1981).

References
----------
Ganguli & Panchore (2016), Sections 2.6-2.8, 2.11.
Hodges, D. H., Rutkowski, M. J., "Free-vibration analysis of rotating beams by a
variable-order finite-element method", AIAA J. 19 (1981) 1459-1466.
"""

from functools import lru_cache

import numpy as np
from numpy.polynomial import Polynomial
from scipy.special import jacobi

__all__ = ["hermite_cubic", "reference_basis"]


def hermite_cubic(x, length=1.0):
    r"""The four cubic Hermite shape functions of an element [0, length] at x (book Eqs. (2.15)-(2.25)).

    Returns an array of shape ``x.shape + (4,)``: H1 (deflection at 0), H2 (slope
    at 0), H3 (deflection at length), H4 (slope at length).

    Examples
    --------
    >>> [round(float(v), 12) for v in hermite_cubic(0.0, 2.0)]
    [1.0, 0.0, 0.0, 0.0]
    """
    s = np.asarray(x, dtype=float) / length
    return np.stack([1 - 3 * s**2 + 2 * s**3, length * (s - 2 * s**2 + s**3), 3 * s**2 - 2 * s**3,
                     length * (s**3 - s**2)], axis=-1)


@lru_cache(maxsize=32)
def _polynomials(order):
    """Shape functions of an element of ``order`` as Polynomials in t (slopes per unit dx/dt)."""
    t = Polynomial([0.0, 1.0])
    # Hermite, with the slope functions for dx/dt = 1 (scaled by h/2 per element later)
    funcs = [0.25 * (1 - t) ** 2 * (2 + t), 0.25 * (1 - t) ** 2 * (1 + t),
             0.25 * (1 + t) ** 2 * (2 - t), 0.25 * (1 + t) ** 2 * (t - 1)]
    for n in range(order - 3):
        bubble = (1 - t**2) ** 2 * Polynomial(jacobi(n, 2, 2).coeffs[::-1])
        curvature = bubble.deriv(2)
        norm = np.sqrt((curvature**2).integ()(1.0) - (curvature**2).integ()(-1.0))
        funcs.append(bubble / norm)  # unit curvature energy on the reference element
    return tuple(funcs)


@lru_cache(maxsize=64)
def reference_basis(order, n_points):
    """Gauss points, weights and the basis with its first two t-derivatives there.

    Returns ``(t, weights, values, d1, d2)``; the basis arrays have shape
    (n_points, order + 1). Cached: the element matrices reuse them.
    """
    if order < 3:
        raise ValueError(f"order must be at least 3 (the cubic Hermite element), got {order!r}")
    t, w = np.polynomial.legendre.leggauss(n_points)
    funcs = _polynomials(order)
    values = np.column_stack([f(t) for f in funcs])
    d1 = np.column_stack([f.deriv(1)(t) for f in funcs])
    d2 = np.column_stack([f.deriv(2)(t) for f in funcs])
    for array in (t, w, values, d1, d2):
        array.setflags(write=False)
    return t, w, values, d1, d2


def evaluate(order, t, derivative=0):
    """The basis (or a t-derivative) at arbitrary reference points ``t``; shape t.shape + (order + 1,)."""
    funcs = _polynomials(order)
    return np.stack([f.deriv(derivative)(np.asarray(t, dtype=float)) if derivative else f(np.asarray(t, dtype=float))
                     for f in funcs], axis=-1)
