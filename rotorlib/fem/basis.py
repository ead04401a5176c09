r"""Beam element shape functions: cubic Hermite plus hierarchical bubbles (book Sections 2.6-2.8).

On the reference element :math:`t \in [-1, 1]` (physical length h,
:math:`x = x_a + (1 + t)h/2`) the four cubic Hermite functions carry the
deflection and slope at the two nodes,

.. math::
    H_1 = \tfrac14(1-t)^2(2+t),\quad H_2 = \tfrac h8(1-t)^2(1+t),\quad
    H_3 = \tfrac14(1+t)^2(2-t),\quad H_4 = \tfrac h8(1+t)^2(t-1),

and an element of order p adds p - 3 *bubbles*
:math:`b_n \propto (1-t^2)^2P_n^{(2,2)}(t)`, n = 0..p-4, which vanish with their
slope at both nodes (so C¹ continuity is kept) and whose second derivatives are
Legendre polynomials, :math:`b_n'' = \sqrt{(2n+5)/2}\,P_{n+2}`: for a uniform
beam their bending stiffness is the identity, which keeps high-order elements
well conditioned. Order 3 is the book's cubic element; the higher orders are
the variable-order elements of Hodges & Rutkowski (1981).

Numerics. Each bubble is held as a short Legendre series (the double integral
of :math:`P_{n+2}`, three terms) and evaluated by Clenshaw's recurrence. The
monomial form :math:`(1-t^2)^2P_n^{(2,2)}(t)` cancels catastrophically: its
curvatures drift from orthonormal by 3e-11 at order 11 and 4e-2 at order 25,
and at order 26 the normalization goes NaN. The Legendre form stays within
2e-14 of orthonormal to order 60 and 6e-13 at order 200; :data:`MAX_ORDER`
bounds the order (see there for the measurement).

.. rubric:: References

Ganguli & Panchore (2016), Sections 2.6-2.8, 2.11.
Hodges, D. H., Rutkowski, M. J., "Free-vibration analysis of rotating beams by a
variable-order finite-element method", AIAA J. 19 (1981) 1459-1466.
Szabó, B., Babuška, I., *Finite Element Analysis*, Wiley (1991), Section 3.1
(integrated Legendre polynomials as hierarchical shape functions).
"""

from functools import lru_cache

import numpy as np
from numpy.polynomial import Legendre, Polynomial

from .. import _validation as _v

__all__ = ["MAX_ORDER", "hermite_cubic", "reference_basis"]

#: Highest element order accepted. Measured (clamped uniform beam, ten modes at λ = 0 and 12 against the
#: Frobenius series): the Legendre-form bubbles keep their curvatures orthonormal to 8e-14 at order 100
#: (5e-13 at 150), and meshes of order 30-150 hold the frequencies to round-off (≤ 1.2e-15). One element
#: of order 30 is already at round-off, so higher orders only add cost (∝ p³ per element).
MAX_ORDER = 100
_MAX_POINTS = 200    # Gauss points per element: far beyond what order MAX_ORDER needs (p + 4)


def hermite_cubic(x, *, length=1.0):
    r"""The four cubic Hermite shape functions of an element [0, length] at x (book Eqs. (2.15)-(2.25)).

    .. math::
        H_1 = 1 - 3s^2 + 2s^3,\quad H_2 = L_e(s - 2s^2 + s^3),\quad
        H_3 = 3s^2 - 2s^3,\quad H_4 = L_e(s^3 - s^2),\qquad s = x/L_e.

    Parameters
    ----------
    x : float or array_like
        Positions on the element, in [0, length] (same unit as ``length``).
    length : float, optional
        The element length :math:`L_e` > 0 (default 1).

    Returns
    -------
    ndarray, shape ``np.shape(x) + (4,)``
        H1 (deflection at 0), H2 (slope at 0), H3 (deflection at length),
        H4 (slope at length).

    References
    ----------
    Ganguli & Panchore (2016), Section 2.7, Eqs. (2.15)-(2.25).

    Examples
    --------
    >>> [round(float(v), 12) for v in hermite_cubic(0.0, length=2.0)]
    [1.0, 0.0, 0.0, 0.0]
    """
    length = _v.positive(_v.finite_scalar(length, "length"), "length")
    x = _v.as_float_array(x, "x")
    if np.any(x < -1e-12 * length) or np.any(x > length * (1 + 1e-12)):
        raise ValueError(f"x must lie on the element, in [0, length] = [0, {length:g}]")
    s = x / length
    return np.stack([1 - 3 * s**2 + 2 * s**3, length * (s - 2 * s**2 + s**3), 3 * s**2 - 2 * s**3,
                     length * (s**3 - s**2)], axis=-1)


def checked_order(order, name="order"):
    """An element order: an integer from 3 (the cubic Hermite element) to :data:`MAX_ORDER`."""
    if isinstance(order, bool) or not isinstance(order, (int, np.integer)):
        raise TypeError(f"{name} must be an integer from 3 to {MAX_ORDER}, got {order!r}")
    if not 3 <= order <= MAX_ORDER:
        raise ValueError(f"{name} must be an integer from 3 (the cubic Hermite element) to {MAX_ORDER} "
                         f"(one element of order 30 is already at round-off), got {order!r}")
    return int(order)


def _bubble(n):
    r""":math:`b_n` as a Legendre series: the double integral of :math:`\sqrt{(2m+1)/2}\,P_m`, m = n + 2."""
    m = n + 2
    c = np.zeros(m + 3)
    # int int P_m = [(P_{m+2} - P_m)/(2m+3) - (P_m - P_{m-2})/(2m-1)] / (2m+1): zero value and slope at ±1
    c[m + 2] += 1.0 / (2 * m + 3)
    c[m] -= 1.0 / (2 * m + 3) + 1.0 / (2 * m - 1)
    c[m - 2] += 1.0 / (2 * m - 1)
    return Legendre(c * np.sqrt((2 * m + 1) / 2.0) / (2 * m + 1))


@lru_cache(maxsize=32)
def _functions(order):
    """Shape functions of an element of ``order`` in t (slopes per unit dx/dt), with ``.deriv()``."""
    t = Polynomial([0.0, 1.0])
    # Hermite, with the slope functions for dx/dt = 1 (scaled by h/2 per element later)
    hermite = [0.25 * (1 - t) ** 2 * (2 + t), 0.25 * (1 - t) ** 2 * (1 + t),
               0.25 * (1 + t) ** 2 * (2 - t), 0.25 * (1 + t) ** 2 * (t - 1)]
    return tuple(hermite + [_bubble(n) for n in range(order - 3)])


@lru_cache(maxsize=64)
def reference_basis(order, n_points):
    """Gauss points, weights and the basis with its first two t-derivatives there.

    Parameters
    ----------
    order : int
        Element order p, from 3 to :data:`MAX_ORDER`.
    n_points : int
        Number of Gauss-Legendre points on [-1, 1] (p + 4 integrates the
        element matrices of a polynomial beam exactly).

    Returns
    -------
    t, weights : ndarray, shape (n_points,)
        The Gauss points and weights.
    values, d1, d2 : ndarray, shape (n_points, order + 1)
        The shape functions and their first and second t-derivatives (slope
        functions per unit dx/dt). Read-only; cached, the element matrices reuse them.

    Examples
    --------
    >>> t, w, values, d1, d2 = reference_basis(3, 4)
    >>> values.shape
    (4, 4)
    """
    order = checked_order(order)
    n_points = _v.positive_int(n_points, "n_points")
    if n_points > _MAX_POINTS:
        raise ValueError(f"n_points must be at most {_MAX_POINTS} (order {MAX_ORDER} needs {MAX_ORDER + 4}), "
                         f"got {n_points}")
    t, w = np.polynomial.legendre.leggauss(n_points)
    values, d1, d2 = (evaluate(order, t, k) for k in range(3))
    for array in (t, w, values, d1, d2):
        array.setflags(write=False)
    return t, w, values, d1, d2


def evaluate(order, t, derivative=0):
    """The basis (or a t-derivative) at reference points ``t`` in [-1, 1]; shape ``t.shape + (order + 1,)``.

    Internal: the callers have validated ``order``, ``t`` and ``derivative``.
    """
    t = np.asarray(t, dtype=float)
    funcs = _functions(order)
    return np.stack([(f.deriv(derivative) if derivative else f)(t) for f in funcs], axis=-1)
