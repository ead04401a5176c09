r"""The bar under distributed axial load: strong form, weak form, Galerkin and finite elements (book Sections 2.2-2.5).

:math:`EA\,u'' + f(x) = 0` on [0, L] with u(0) = 0 and EA u'(L) = 0
(Eqs. (2.1)-(2.3), the load f acting along +x). The weak form (Eq. (2.5))

.. math:: \int_0^L EA\,u'v'\,dx = \int_0^L f\,v\,dx \quad\text{for all } v,\ v(0) = 0,

is solved with a global basis (Galerkin's method) or with linear elements.
The exact solution is :math:`u(x) = \frac1{EA}\int_0^L f(t)\min(x, t)\,dt`
(the Green's function of the problem).

.. rubric:: References

Ganguli & Panchore (2016), Sections 2.2-2.5, Eqs. (2.1)-(2.14); Hutton (2005), Chapters 2 and 5.
"""

from dataclasses import dataclass

import numpy as np
from scipy.linalg import solve_banded

from .. import _validation as _v
from .._quadrature import gauss, over_elements

__all__ = ["MAX_BAR_ELEMENTS", "MAX_GALERKIN_TERMS", "BarSolution", "bar_exact", "bar_fe", "bar_galerkin"]

_POINTS = 40
#: Most linear elements: the error between nodes (~h²/8 of u'') is 1e-11 there, and the tridiagonal
#: solve keeps memory linear (~10 MB at the limit).
MAX_BAR_ELEMENTS = 100_000
#: Most Galerkin terms per basis. Sine: the error falls like N⁻² (4e-9 at 1000) while the dense
#: (4N + 40) x N quadrature grows like N². Polynomial: the monomials' Gram matrix loses digits like
#: e^(3.5N); measured on a load e^(2x), the error is smallest at N = 10 (3e-11) and only grows after 15.
MAX_GALERKIN_TERMS = {"sine": 1000, "polynomial": 15}


def _inputs(load, length, axial_stiffness):
    if not callable(load):
        raise TypeError(f"load must be a function f(x) of position, got {load!r}")
    return (_v.positive(_v.finite_scalar(length, "length"), "length"),
            _v.positive(_v.finite_scalar(axial_stiffness, "axial_stiffness"), "axial_stiffness"))


def _load(load, x):
    """f(x) of the caller's load function, checked for shape and finiteness."""
    return _v.callback_output(load, "load", x, shape=np.shape(x))


def _finite(u):
    """The displacements, unless load, length and axial_stiffness together overflow double precision."""
    if not np.all(np.isfinite(u)):
        raise ValueError("load, length and axial_stiffness give displacements beyond double precision "
                         "(about f L²/EA > 1e308): rescale them")
    return u


def _positions(x, length):
    x = _v.as_float_array(x, "x")
    if np.any(x < 0) or np.any(x > length):
        raise ValueError(f"x must lie in [0, length] = [0, {length:g}]")
    return x


def bar_exact(x, load, *, length=1.0, axial_stiffness=1.0):
    r"""Exact displacement :math:`u(x) = \frac1{EA}\left[\int_0^x t f(t)\,dt + x\int_x^L f(t)\,dt\right]`.

    The integrals use 40-point Gauss-Legendre rules on [0, x] and [x, L]: exact
    for polynomial loads of degree up to 78, round-off accurate for smooth ones.

    Parameters
    ----------
    x : array_like
        Positions in [0, length].
    load : callable
        f(x), the axial load per unit length (vectorized).
    length, axial_stiffness : float, optional
        L and EA.

    Returns
    -------
    ndarray, with the shape of ``x``
        u(x), in the units of load·length²/axial_stiffness.

    Examples
    --------
    >>> round(float(bar_exact(1.0, lambda x: np.ones_like(x))), 12)   # f0 L^2 / (2 EA)
    0.5
    """
    length, ea = _inputs(load, length, axial_stiffness)
    x = _positions(x, length)
    t1, w1 = gauss(_POINTS, np.zeros_like(x)[..., None], x[..., None])
    t2, w2 = gauss(_POINTS, x[..., None], np.full_like(x, length)[..., None])
    with np.errstate(over="ignore", invalid="ignore"):
        u = (np.sum(w1 * t1 * _load(load, t1), axis=-1) + x * np.sum(w2 * _load(load, t2), axis=-1)) / ea
    return _finite(u)


@dataclass(frozen=True, eq=False)
class BarSolution:
    """An approximate bar displacement u(x) = Σ c_j φ_j(x).

    Attributes
    ----------
    coefficients : ndarray
        Nodal displacements (finite elements) or basis coefficients (Galerkin).
    method : str
        Which approximation produced it, e.g. ``"linear FE, 8 elements"``.
    length : float
        L, the bar's length: u and du/dx are defined on [0, L].
    """

    coefficients: np.ndarray
    method: str
    length: float
    _evaluate: object
    _strain: object

    def __call__(self, x):
        """u(x), the approximate displacement.

        Parameters
        ----------
        x : array_like
            Positions along the bar, 0 ≤ x ≤ L (units of ``length``).

        Returns
        -------
        ndarray, shape of ``x``
        """
        return self._evaluate(_positions(x, self.length))

    def strain(self, x):
        """du/dx, the approximate strain.

        Parameters
        ----------
        x : array_like
            Positions along the bar, 0 ≤ x ≤ L (units of ``length``).

        Returns
        -------
        ndarray, shape of ``x``
        """
        return self._strain(_positions(x, self.length))


def bar_fe(load, *, n_elements, length=1.0, axial_stiffness=1.0):
    """Linear (two-node) finite elements, with the consistent load vector (Eqs. (2.10)-(2.14)).

    For this problem the nodal values are exact whatever the load (a property of
    1D elements whose shape functions solve the homogeneous equation); between
    the nodes the error falls like h².

    Parameters
    ----------
    load : callable
        f(x), vectorized.
    n_elements : int
    length, axial_stiffness : float, optional
        L and EA.

    Returns
    -------
    BarSolution
        Callable as ``sol(x)``; ``sol.strain(x)`` gives u'(x).

    Examples
    --------
    >>> sol = bar_fe(lambda x: np.ones_like(x), n_elements=4)
    >>> round(float(sol(1.0)), 12)
    0.5
    """
    length, ea = _inputs(load, length, axial_stiffness)
    n = _v.bounded_int(n_elements, "n_elements", 1, MAX_BAR_ELEMENTS,
                       why="the error between nodes is already ~1e-11 at the limit")
    nodes = np.linspace(0.0, length, n + 1)
    h = length / n
    x, w = over_elements(nodes, 8)
    s = (x - nodes[:-1, None]) / h
    f_x = _load(load, x)
    fe = np.stack([np.sum(w * f_x * (1 - s), axis=-1), np.sum(w * f_x * s, axis=-1)], axis=-1)
    f = np.zeros(n + 1)
    np.add.at(f, np.arange(n), fe[:, 0])
    np.add.at(f, np.arange(1, n + 1), fe[:, 1])
    # the assembled stiffness EA/h [[1, -1], [-1, 1]] per element is tridiagonal: 2, -1 inside, 1 at the tip
    bands = np.zeros((3, n))
    bands[0, 1:] = -ea / h
    bands[1, :] = 2.0 * ea / h
    bands[1, -1] = ea / h
    bands[2, :-1] = -ea / h
    u = np.zeros(n + 1)
    with np.errstate(over="ignore", invalid="ignore"):
        u[1:] = solve_banded((1, 1), bands, f[1:], check_finite=False)
    _finite(u)

    def strain(xx):
        element = np.clip(np.searchsorted(nodes, xx, side="right") - 1, 0, n - 1)
        return np.diff(u)[element] / h

    return BarSolution(coefficients=u, method=f"linear FE, {n} elements", length=length,
                       _evaluate=lambda xx: np.interp(xx, nodes, u), _strain=strain)


def bar_galerkin(load, *, n_terms, length=1.0, axial_stiffness=1.0, basis="sine"):
    r"""Galerkin's method with a global basis (Eqs. (2.6)-(2.9)).

    ``basis="sine"``: :math:`\phi_j = \sin\frac{(2j-1)\pi x}{2L}`, which satisfy
    u(0) = 0 and the natural condition u'(L) = 0 and make the stiffness
    diagonal; ``basis="polynomial"``: :math:`\phi_j = (x/L)^j`, which satisfy
    only u(0) = 0 (the natural condition is left to the weak form).

    Parameters
    ----------
    load : callable
        f(x), vectorized.
    n_terms : int
        N.
    length, axial_stiffness : float, optional
        L and EA.
    basis : {"sine", "polynomial"}

    Returns
    -------
    BarSolution
        Callable as ``sol(x)``; ``sol.strain(x)`` gives u'(x).

    Examples
    --------
    >>> sol = bar_galerkin(lambda x: np.ones_like(x), n_terms=2, basis="polynomial")
    >>> round(float(sol(1.0)), 12)
    0.5
    """
    length, ea = _inputs(load, length, axial_stiffness)
    basis = _v.choice(basis, "basis", ("sine", "polynomial"))
    n = _v.bounded_int(n_terms, "n_terms", 1, MAX_GALERKIN_TERMS[basis],
                       why=f"for the {basis} basis: beyond, round-off or cost grow without gain")
    j = np.arange(1, n + 1)
    if basis == "sine":
        k = (2 * j - 1) * np.pi / (2 * length)

        def phi(x):
            return np.sin(np.multiply.outer(x, k))

        def dphi(x):
            return np.cos(np.multiply.outer(x, k)) * k
    else:
        def phi(x):
            return (np.asarray(x)[..., None] / length) ** j

        def dphi(x):
            return j * (np.asarray(x)[..., None] / length) ** (j - 1) / length
    x, w = gauss(4 * n + 40, 0.0, length)
    slopes = dphi(x)
    stiffness = ea * (slopes * w[:, None]).T @ slopes
    force = (w * _load(load, x)) @ phi(x)
    with np.errstate(over="ignore", invalid="ignore"):
        c = _finite(np.linalg.solve(stiffness, force))
    return BarSolution(coefficients=c, method=f"Galerkin, {n} {basis} terms", length=length,
                       _evaluate=lambda xx: phi(xx) @ c, _strain=lambda xx: dphi(xx) @ c)
