r"""One time element: its nodes and its Lagrange shape functions (book Eqs. (3.6)-(3.14)).

On the reference element ξ ∈ [-1, 1] the ``n_nodes`` nodes are Gauss-Lobatto-Legendre points (``"lobatto"``)
or equally spaced (``"equispaced"``, the book's element); the shape functions :math:`N_j(\xi)` are the Lagrange
polynomials through them, evaluated by the barycentric formula (exact at the nodes), with the
differentiation matrix :math:`D_{ij} = N_j'(\xi_i)`. A :class:`ReferenceElement` also holds the shape
functions at its Gauss-Legendre quadrature points (``2 n_nodes + 8``, from :mod:`rotorlib._quadrature`).

Equispaced nodes are ill-conditioned at high order (the condition number grows ~10x per node): above about
20 nodes use ``"lobatto"``.
"""

import functools
import warnings

import numpy as np
from scipy.special import roots_jacobi

from .. import _quadrature
from .. import _validation as _v

__all__ = ["EQUISPACED_WARN", "MAX_NODES", "NODE_PLACEMENTS", "element_nodes", "shape_functions"]

#: Node placements within an element.
NODE_PLACEMENTS = ("lobatto", "equispaced")
#: Most nodes per element (Lobatto nodes stay well conditioned; equispaced ones are ill-conditioned beyond ~20).
MAX_NODES = 60
#: Equispaced elements with more nodes than this get a warning (and a refusal names the node placement).
EQUISPACED_WARN = 20



# ---- shape functions --------------------------------------------------------------------------------------
def _reference_nodes(n_nodes, nodes):
    """Nodes on [-1, 1], ascending, ends included."""
    if nodes == "equispaced":
        return np.linspace(-1.0, 1.0, n_nodes)
    inner = roots_jacobi(n_nodes - 2, 1.0, 1.0)[0] if n_nodes > 2 else np.empty(0)   # zeros of P'_{p-1}
    return np.concatenate([[-1.0], np.sort(inner), [1.0]])


def _barycentric_weights(x):
    diff = x[:, None] - x[None, :]
    np.fill_diagonal(diff, 1.0)
    # scaled by a power of 2 per factor so that 60 nodes neither overflow nor underflow
    return 1.0 / np.prod(diff * 0.5, axis=1)


def _lagrange(x, weights, xi):
    """N_j(xi): (m, p), by the first (modified) barycentric formula, exact at the nodes."""
    diff = xi[:, None] - x[None, :]
    hit = diff == 0.0
    diff[hit] = 1.0
    ell = np.prod(diff * 0.5, axis=1)
    values = ell[:, None] * weights[None, :] / diff
    rows = hit.any(axis=1)
    values[rows] = hit[rows].astype(float)
    return values


def _differentiation(x, weights):
    """D with D[i, j] = N_j'(x_i) on the reference element; N'(xi) = N(xi) @ D exactly (degree p-2)."""
    diff = x[:, None] - x[None, :]
    np.fill_diagonal(diff, 1.0)
    d = (weights[None, :] / weights[:, None]) / diff
    np.fill_diagonal(d, 0.0)
    np.fill_diagonal(d, -d.sum(axis=1))
    return d


@functools.lru_cache(maxsize=32)
def reference_element(n_nodes, nodes):
    """The :class:`ReferenceElement` of ``n_nodes`` ``nodes`` (cached: its arrays are shared, never written).

    Returns
    -------
    ReferenceElement
    """
    return ReferenceElement(n_nodes, nodes)


class ReferenceElement:
    """Reference element data: nodes ``x``, barycentric weights ``w``, differentiation matrix ``d``, the
    Gauss-Legendre points ``gauss`` and weights ``gauss_weights`` on [-1, 1], and the shape functions ``n`` and
    their ξ-derivatives ``dn`` at those points (m, p)."""

    def __init__(self, n_nodes, nodes):
        self.x = _reference_nodes(n_nodes, nodes)
        self.w = _barycentric_weights(self.x)
        self.d = _differentiation(self.x, self.w)
        self.gauss, self.gauss_weights = _quadrature.gauss(2 * n_nodes + 8)
        self.n = _lagrange(self.x, self.w, self.gauss)
        self.dn = self.n @ self.d

    def values(self, xi, derivative):
        """Shape functions (derivative 0) or their ξ-derivatives (1) at reference points ``xi``: (m, p)."""
        n = _lagrange(self.x, self.w, xi)
        return n if derivative == 0 else n @ self.d


def check_nodes(n_nodes, nodes):
    """``(n_nodes, nodes)`` checked (a warning for many equispaced nodes)."""
    n_nodes = _v.bounded_int(n_nodes, "n_nodes", 2, MAX_NODES, why="2 for a linear element")
    nodes = _v.choice(nodes, "nodes", NODE_PLACEMENTS)
    if nodes == "equispaced" and n_nodes > EQUISPACED_WARN:
        warnings.warn(f"{n_nodes} equispaced nodes: the Lagrange basis is ill-conditioned at this order "
                      "(use nodes='lobatto' or more elements)", RuntimeWarning, stacklevel=3)
    return n_nodes, nodes


def element_nodes(*, n_nodes, nodes="lobatto", start=0.0, end=2 * np.pi):
    """The node times of one time element on [start, end].

    Parameters
    ----------
    n_nodes : int
        Nodes per element, 2 to :data:`MAX_NODES`.
    nodes : {"lobatto", "equispaced"}
        Gauss-Lobatto-Legendre points, or equal spacing (the book's element).
    start, end : float
        The element's first and last time ψ (rad), start < end.

    Returns
    -------
    ndarray, shape (n_nodes,)

    Examples
    --------
    >>> element_nodes(n_nodes=4, nodes="equispaced") / np.pi   # the book's 0, 2π/3, 4π/3, 2π
    array([0.        , 0.66666667, 1.33333333, 2.        ])
    """
    n_nodes, nodes = check_nodes(n_nodes, nodes)
    start, end = check_interval(start, end)
    return start + (_reference_nodes(n_nodes, nodes) + 1.0) * (end - start) / 2


def check_interval(start, end):
    """``(start, end)`` checked: finite, start < end."""
    start = _v.bounded(start, "start", -1e9, 1e9)
    end = _v.bounded(end, "end", -1e9, 1e9)
    if not end - start > 1e-9 * max(1.0, abs(start)):
        raise ValueError(f"end must exceed start, got start = {start!r}, end = {end!r}")
    return start, end


def shape_functions(psi, *, n_nodes, nodes="lobatto", start=0.0, end=2 * np.pi, derivative=0):
    r"""Lagrange shape functions :math:`N_j(\psi)` of one time element (Eqs. (3.10)-(3.14)), or :math:`dN_j/d\psi`.

    Parameters
    ----------
    psi : array_like, shape (m,)
        Times ψ (rad) in [start, end].
    n_nodes : int
        Nodes per element, 2 to :data:`MAX_NODES`.
    nodes : {"lobatto", "equispaced"}
        Node placement.
    start, end : float
        The element's first and last time ψ (rad), start < end.
    derivative : {0, 1}
        0 for :math:`N_j`, 1 for :math:`dN_j/d\psi`.

    Returns
    -------
    ndarray, shape (m, n_nodes)
        Column j is :math:`N_j`; each row sums to 1 (derivative 0) or 0 (derivative 1).

    Examples
    --------
    >>> shape_functions([0.0, np.pi], n_nodes=3, nodes="equispaced")
    array([[1., 0., 0.],
           [0., 1., 0.]])
    """
    n_nodes, nodes = check_nodes(n_nodes, nodes)
    start, end = check_interval(start, end)
    derivative = _v.bounded_int(derivative, "derivative", 0, 1)
    psi = _v.as_float_array(psi, "psi")
    if psi.ndim > 1 or psi.size > 1_000_000:
        raise ValueError(f"psi must be a number or a 1-D array of at most 1000000 times, got shape {psi.shape}")
    span = end - start
    if np.any(psi < start - 1e-12 * span) or np.any(psi > end + 1e-12 * span):
        raise ValueError(f"psi must lie in the element [start, end] = [{start:g}, {end:g}]")
    element = reference_element(n_nodes, nodes)
    xi = np.clip(2.0 * (np.atleast_1d(psi) - start) / span - 1.0, -1.0, 1.0)
    return element.values(xi, derivative) * (2.0 / span if derivative else 1.0)
