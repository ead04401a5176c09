r"""p-version finite elements in time: periodic and initial-value responses (book Sections 3.2-3.8).

The second-order system :math:`M q'' + C(\psi) q' + K(\psi) q = F(\psi)` of a
:class:`~rotorlib.periodic.PeriodicSystem` is written in first-order form with
displacement and velocity as unknowns (Eqs. (3.2)-(3.3), (3.25)-(3.26)),

.. math::
    M v' + C v + K q = F, \qquad v - q' = 0.

On each time element both are interpolated by Lagrange polynomials
:math:`N_j(\psi)` through ``n_nodes`` nodes, :math:`q = \sum_j N_j q_j`,
:math:`v = \sum_j N_j v_j` (Eqs. (3.6)-(3.14)), and the residuals are made
orthogonal to the same functions (Bubnov-Galerkin, Eqs. (3.4)-(3.5),
(3.27)-(3.30)):

.. math::
    \int N_i\Big(M\sum_j N_j' v_j + C\sum_j N_j v_j + K\sum_j N_j q_j - F\Big)\,d\psi = 0, \qquad
    \int N_i\Big(\sum_j N_j v_j - \sum_j N_j' q_j\Big)\,d\psi = 0.

Displacement and velocity are continuous across elements (shared nodes). The
integrals use Gauss-Legendre quadrature with ``2 n_nodes + 8`` points per
element: exact for the constant-coefficient products (degree ``2 n_nodes - 2``)
and with margin for coefficients that vary periodically within an element.
Element matrices are evaluated at all elements and points at once
(``einsum``) and scattered into one sparse matrix.

*Periodic conditions* :math:`q(0) = q(T)`, :math:`v(0) = v(T)` tie the last
node to the first (global node index modulo the number of distinct nodes); for
one element this is the book's Eq. (3.47), which adds the first and last rows
and columns of Eq. (3.46). *Initial conditions* march element by element: the
first node of each element is known from the previous one, and the equations of
its first test function are dropped.

Nodes are ``"equispaced"`` (the book's element) or ``"lobatto"``
(Gauss-Lobatto-Legendre points). Equispaced nodes are ill-conditioned at high
order (the condition number grows ~10x per node): above about 20 nodes use
``"lobatto"``, or more elements. Both placements span the same polynomials, so
where both are well conditioned they give the same solution to round-off.

.. rubric:: References

Ganguli & Panchore (2016), Chapter 3, Eqs. (3.1)-(3.47).
Borri, M. (1986), Helicopter rotor dynamics by finite element time approximation,
*Computers & Mathematics with Applications* 12A(1), 149-160.
"""

import dataclasses
import functools
import warnings

import numpy as np
import scipy.linalg as sla
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from scipy.special import roots_jacobi

from . import _validation as _v
from .exceptions import ResolutionWarning
from .periodic import PeriodicSystem, _reciprocal
from .results import TimeResponse
from .stability import MAX_STATES, floquet

__all__ = ["MAX_ELEMENTS", "MAX_NODES", "NODE_PLACEMENTS", "ResolutionWarning", "element_nodes",
           "initial_value_response", "periodic_response", "periodic_responses", "shape_functions", "superpose"]

#: Node placements within an element.
NODE_PLACEMENTS = ("lobatto", "equispaced")
#: Most elements per solve.
MAX_ELEMENTS = 2000
#: Most nodes per element (Lobatto nodes stay well conditioned; equispaced ones are ill-conditioned beyond ~20).
MAX_NODES = 60
#: Most entries n_elements * (2 n_dof n_nodes)^2 of the element matrices held at once (~160 MB).
MAX_ENTRIES = 20_000_000
#: Below this reciprocal condition number (after row and column scaling) a system is refused as singular: the
#: answer would amplify round-off and discretization error by more than ~1e10. Healthy systems measure 1e-6 to 1e-1
#: (up to 2000 elements, 60 Lobatto nodes); an undamped resonance 1e-12 to 1e-18; equispaced nodes fall ~10x per
#: added node (1.7e-10 at 24 nodes).
RCOND_LIMIT = 1e-10
#: Equispaced elements with more nodes than this get a warning (and a refusal names the node placement).
EQUISPACED_WARN = 20
_DENSE_LIMIT = 1200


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
def _element(n_nodes, nodes):
    """The reference element of ``n_nodes`` ``nodes`` (cached: its arrays are shared, never written)."""
    return _Element(n_nodes, nodes)


class _Element:
    """Reference element data: nodes, weights, differentiation matrix, quadrature."""

    def __init__(self, n_nodes, nodes):
        self.x = _reference_nodes(n_nodes, nodes)
        self.w = _barycentric_weights(self.x)
        self.d = _differentiation(self.x, self.w)
        self.gauss, self.gauss_weights = np.polynomial.legendre.leggauss(2 * n_nodes + 8)
        self.n = _lagrange(self.x, self.w, self.gauss)
        self.dn = self.n @ self.d

    def values(self, xi, derivative):
        """Shape functions (derivative 0) or their ξ-derivatives (1) at reference points ``xi``: (m, p)."""
        n = _lagrange(self.x, self.w, xi)
        return n if derivative == 0 else n @ self.d


def _check_nodes(n_nodes, nodes):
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
    n_nodes, nodes = _check_nodes(n_nodes, nodes)
    start, end = _interval(start, end)
    return start + (_reference_nodes(n_nodes, nodes) + 1.0) * (end - start) / 2


def _interval(start, end):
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
    n_nodes, nodes = _check_nodes(n_nodes, nodes)
    start, end = _interval(start, end)
    derivative = _v.bounded_int(derivative, "derivative", 0, 1)
    psi = _v.as_float_array(psi, "psi")
    if psi.ndim > 1 or psi.size > 1_000_000:
        raise ValueError(f"psi must be a number or a 1-D array of at most 1000000 times, got shape {psi.shape}")
    span = end - start
    if np.any(psi < start - 1e-12 * span) or np.any(psi > end + 1e-12 * span):
        raise ValueError(f"psi must lie in the element [start, end] = [{start:g}, {end:g}]")
    element = _element(n_nodes, nodes)
    xi = np.clip(2.0 * (np.atleast_1d(psi) - start) / span - 1.0, -1.0, 1.0)
    return element.values(xi, derivative) * (2.0 / span if derivative else 1.0)


# ---- element matrices ------------------------------------------------------------------------------------
def _check_system(system):
    if not isinstance(system, PeriodicSystem):
        raise TypeError(f"system must be a rotorlib.periodic.PeriodicSystem, got {_v.describe(system)}")
    return system


def _check_size(n_elements, n_nodes, n_dof):
    entries = n_elements * (2 * n_dof * n_nodes) ** 2
    if entries > MAX_ENTRIES:
        raise ValueError(f"the element matrices would hold {entries:.3g} entries (n_elements = {n_elements}, "
                         f"n_nodes = {n_nodes}, {n_dof} degrees of freedom), more than {MAX_ENTRIES:.0e}: "
                         "use fewer elements or nodes")


def _element_matrices(system, edges, element):
    r"""E[e, i, r, j, c] and b[e, i, r] of every element.

    Row (i, r): test function N_i, equation r (r < n: the dynamic equation, r >= n: v - q' = 0).
    Column (j, c): node j, unknown c (c < n: q, c >= n: v).
    """
    n, p = system.n_dof, element.x.size
    h = np.diff(edges)
    psi, wq = _quadrature_times(edges, element)                                 # (E, G); dψ = (h/2) dξ
    mass, damping, stiffness, forcing = (a.reshape(*psi.shape, *a.shape[1:]) for a in system.at(psi.ravel()))
    nn = np.einsum("eg,gi,gj->egij", wq, element.n, element.n)                  # N_i N_j dψ per point
    ndn = np.einsum("g,gi,gj->ij", element.gauss_weights, element.n, element.dn)   # ∫ N_i N_j' dψ (h cancels)
    big = np.zeros((h.size, p, 2 * n, p, 2 * n))
    ndn_g = np.einsum("g,gi,gj->gij", element.gauss_weights, element.n, element.dn)   # N_i N_j' per point
    big[:, :, :n, :, :n] = np.einsum("egij,egrc->eirjc", nn, stiffness, optimize=True)
    big[:, :, :n, :, n:] = (np.einsum("egij,egrc->eirjc", nn, damping, optimize=True)
                            + np.einsum("gij,egrc->eirjc", ndn_g, mass, optimize=True))
    eye = np.eye(n)
    big[:, :, n:, :, :n] = -np.einsum("ij,rc->irjc", ndn, eye)[None]
    big[:, :, n:, :, n:] = np.einsum("eij,rc->eirjc", nn.sum(axis=1), eye)
    return big, _element_loads(element, wq, forcing), _resolution(system, psi.ravel(), h, p)


def _quadrature_times(edges, element):
    """The Gauss times ψ (E, G) of every element and their weights dψ."""
    h = np.diff(edges)
    return (edges[:-1, None] + (element.gauss[None, :] + 1.0) * h[:, None] / 2,
            element.gauss_weights[None, :] * h[:, None] / 2)


def _element_loads(element, wq, forcing):
    """b[e, i, r] = ∫ N_i F_r dψ of every element (zero in the rows of v - q' = 0), F at the Gauss times."""
    e, _, n = forcing.shape
    rhs = np.zeros((e, element.x.size, 2 * n))
    rhs[:, :, :n] = np.einsum("eg,gi,egr->eir", wq, element.n, forcing, optimize=True)
    return rhs


#: A degree-d element follows the free motion e^{s psi} of a system while h |s| <= RESOLUTION * d. Measured on
#: q'' + q = 0 marched over 20 elements: 6 nodes give errors 1e-2, 0.9 at h|s| = 0.5 d, 1.0 d; 17 nodes 9e-8, 5e-3,
#: and order one at 1.5 d.
RESOLUTION = 1.0
#: Beyond h |s| = RESOLUTION_LIMIT * d a periodic answer that also moves on a finer mesh is refused (order-one error
#: measured at 1.5 d with 17 nodes).
RESOLUTION_LIMIT = 1.5
#: A march (initial-value response) is refused when the error its elements make on the system's fastest free motion,
#: accumulated over the elements, exceeds MARCH_REFUSE of that motion's size (order one), and warned about beyond
#: MARCH_WARN. The per-element error is measured, not modelled: see :func:`_element_error`.
MARCH_REFUSE, MARCH_WARN = 0.5, 1e-3
#: A periodic problem whose homogeneous system has a Floquet multiplier within this distance of 1 has no unique
#: periodic solution (resonance, or a free rigid mode): its response would be amplified ~1/|1 - Λ| > 1e8, far
#: beyond what the discretization can vouch for. The multipliers (sixth-order Magnus, Φ to 1e-12) are computed
#: only when the scaled time-element matrix is suspicious (reciprocal condition below RCOND_SUSPECT: healthy
#: meshes measure 1e-6 to 1e-1, an undamped resonance on a coarse mesh 1e-5 to 1e-7).
RESONANCE_TOLERANCE = 1e-8
RCOND_SUSPECT = 1e-3
#: Where the free-motion rule flags a periodic response, the answer is compared with one on twice the elements: a
#: change beyond PERIODIC_REFUSE of the response is refused when h|s| also exceeds RESOLUTION_LIMIT x degree (the
#: elements follow neither the motion nor the answer), and a change beyond PERIODIC_WARN is warned about.
PERIODIC_REFUSE, PERIODIC_WARN = 0.5, 1e-6


def _resolution(system, psi, h, p):
    """(h |s| / degree, the elements h |s| <= RESOLUTION * degree needs, |s|): s the fastest eigenvalue of the
    state matrix on a subsample of the quadrature times ``psi``."""
    sample = psi[:: max(1, psi.size // 64)]                   # a subsample of the quadrature points is enough
    fastest = float(np.max(np.abs(np.linalg.eigvals(system.state_matrix(sample)))))
    ratio = float(np.max(h)) * fastest / (p - 1)
    needed = int(np.ceil(np.sum(h) * fastest / (RESOLUTION * (p - 1))))
    return ratio, needed, fastest


def _too_long(ratio, needed, fastest, p, over="over the period"):
    return (f"the time elements are too long for this system: its fastest free motion has rate |s| = {fastest:.3g} "
            f"per unit psi, and an element of degree {p - 1} follows it only while h |s| <= {RESOLUTION * (p - 1):g}, "
            f"but h |s| = {ratio * (p - 1):.3g}; use at least {needed} elements {over} (n_elements), or more nodes "
            "per element (n_nodes)")


def _singular(rcond, where, n_nodes, nodes, why=None):
    """The refusal of a singular system; ``why`` defaults to the periodic problem's reason."""
    if nodes == "equispaced" and n_nodes > EQUISPACED_WARN:
        why = (f"{n_nodes} equispaced nodes make the Lagrange basis ill-conditioned: use nodes='lobatto' "
               "(the same polynomials, well conditioned)")
    elif why is None:
        why = ("the homogeneous system has a periodic solution (a Floquet multiplier at 1: e.g. an undamped "
               "system forced at resonance, or a free rigid-body mode), so the periodic response is not unique")
    return ValueError(f"the {where} linear system is singular or ill-conditioned (reciprocal condition number "
                      f"{rcond:.2e} after scaling): {why}")


def _solve(matrix, rhs, where, n_nodes, nodes):
    """Solve the scaled sparse system (``rhs`` one vector or one column per load); refuse a singular one by its
    condition estimate."""
    size = rhs.shape[0]
    r = _reciprocal(abs(matrix).max(axis=1).toarray().ravel())
    scaled = sp.diags(r) @ matrix
    c = _reciprocal(abs(scaled).max(axis=0).toarray().ravel())
    scaled = (scaled @ sp.diags(c)).tocsc()
    b = r.reshape(-1, *[1] * (rhs.ndim - 1)) * rhs
    if size <= _DENSE_LIMIT:
        dense = scaled.toarray()
        lu, piv = sla.lu_factor(dense, check_finite=False)
        rcond, _ = sla.lapack.dgecon(lu, np.linalg.norm(dense, 1), norm="1")
        if not rcond > RCOND_LIMIT:
            raise _singular(rcond, where, n_nodes, nodes)
        y = sla.lu_solve((lu, piv), b, check_finite=False)
    else:
        try:
            lu = spla.splu(scaled)
        except RuntimeError:
            raise _singular(0.0, where, n_nodes, nodes) from None
        inverse = spla.LinearOperator((size, size), matvec=lu.solve, rmatvec=lambda x: lu.solve(x, trans="T"),
                                      dtype=float)
        rcond = 1.0 / (spla.norm(scaled, 1) * spla.onenormest(inverse, t=1))   # t=1: deterministic (Hager)
        if not rcond > RCOND_LIMIT:
            raise _singular(rcond, where, n_nodes, nodes)
        y = lu.solve(b)
    x = c.reshape(-1, *[1] * (rhs.ndim - 1)) * y
    if not np.all(np.isfinite(x)):
        raise _singular(0.0, where, n_nodes, nodes)
    return x, float(rcond)


def _result(system, edges, element, states, *, nodes, periodic):
    n = system.n_dof
    return TimeResponse(psi=_node_times(edges, element.x), displacement=np.ascontiguousarray(states[:, :n].T),
                        velocity=np.ascontiguousarray(states[:, n:].T), n_elements=edges.size - 1,
                        n_nodes=element.x.size, nodes=nodes, periodic=periodic, period=system.period, edges=edges)


def _node_times(edges, x):
    local = edges[:-1, None] + (x[None, :-1] + 1.0) * np.diff(edges)[:, None] / 2
    return np.concatenate([local.ravel(), edges[-1:]])


# ---- solvers ---------------------------------------------------------------------------------------------
def periodic_response(system, *, n_elements=4, n_nodes=17, nodes="lobatto"):
    r"""The steady periodic response of ``system`` over one period, by finite elements in time (Section 3.2).

    Solves the weak form of module :mod:`rotorlib.timefe` on ``n_elements``
    equal elements of [0, T] with :math:`q(0) = q(T)`, :math:`v(0) = v(T)`
    (Eqs. (3.46)-(3.47)). The error falls exponentially with ``n_nodes`` and as
    :math:`h^{2\lfloor p/2\rfloor}` with the element length h (p = ``n_nodes``:
    an even-degree element loses one order, as Galerkin approximations of a
    first-order operator do on uniform meshes). The node placement changes the
    basis, not the polynomial space: where both are well conditioned, equispaced
    and Lobatto nodes give the same solution to round-off. For
    :math:`u'' + 2u' + 3u = \sum_{n=1}^5(\sin n\psi + \cos n\psi)` (Eq. (3.15))
    the defaults reach a maximum error of 3e-10 over the period; the book's element,
    ``n_elements=1, n_nodes=17, nodes="equispaced"``, cannot follow five harmonics
    (error 0.4; 2.5e-3 with three). The system's coefficients are periodic
    (checked by :class:`~rotorlib.periodic.PeriodicSystem`).

    No answer is returned that the elements cannot vouch for:

    * a problem with no unique periodic solution (an undamped system forced at
      resonance, a free rigid mode: a Floquet multiplier within 1e-8 of 1) is
      refused on every mesh;
    * where the elements are too long for the system's fastest free motion
      (h|s| > degree), the answer is compared with the one on twice the
      elements: a change above half the response with h|s| > 1.5 degree is
      refused, a change above 1e-6 of it gives a :class:`ResolutionWarning` with
      the estimated error, a smaller one (a stiff mode driven quasi-statically)
      is accepted silently. (A coarse mesh that the free-motion rule accepts can
      still miss fast forcing: the book's one element of 17 nodes has error 0.4
      on five harmonics.)

    Parameters
    ----------
    system : PeriodicSystem
        :math:`M q'' + C(\psi) q' + K(\psi) q = F(\psi)` with its period T.
    n_elements : int
        Number of equal time elements over one period, 1 to :data:`MAX_ELEMENTS`.
    n_nodes : int
        Nodes per element (polynomial degree + 1), 2 to :data:`MAX_NODES`.
    nodes : {"lobatto", "equispaced"}
        Gauss-Lobatto-Legendre nodes (well conditioned at any order) or equally
        spaced ones (the book's; ill-conditioned beyond ~20 nodes, with a warning).

    Returns
    -------
    TimeResponse
        Node times over [0, T] (the last equals the first), displacement and velocity.

    Raises
    ------
    ValueError
        For a singular periodic problem (the homogeneous system has a T-periodic
        solution, e.g. undamped and forced at resonance), for a mesh that does not
        resolve the response (the message gives the elements needed), and for bad
        arguments.

    Warns
    -----
    ResolutionWarning
        When the answer is degraded: it changes by more than 1e-6 of its size on
        twice the elements.

    References
    ----------
    Ganguli & Panchore (2016), Sections 3.2-3.8, Eqs. (3.4)-(3.14), (3.25)-(3.31), (3.46)-(3.47).

    Examples
    --------
    >>> sys = PeriodicSystem(1.0, 2.0, 3.0, lambda psi: np.sin(psi) + np.cos(psi))
    >>> r = periodic_response(sys)
    >>> float(np.max(np.abs(r.displacement[0] - 0.5 * np.sin(r.psi)))) < 1e-12   # exact: sin(ψ)/2
    True
    """
    system = _check_system(system)
    n_elements = _v.bounded_int(n_elements, "n_elements", 1, MAX_ELEMENTS)
    n_nodes, nodes = _check_nodes(n_nodes, nodes)
    _check_size(n_elements, n_nodes, system.n_dof)
    response, (ratio, needed, fastest), rcond = _periodic(system, n_elements, n_nodes, nodes, resolution=True)
    if ratio <= RESOLUTION:
        return response[0]
    # The free-motion rule is about transients, which a periodic response lacks: a stiff mode driven
    # quasi-statically is followed by elements far longer than its period. So the flagged answer is judged by the
    # same problem on twice the elements (the difference estimates the coarse answer's error).
    finer = 2 * n_elements
    if finer > MAX_ELEMENTS or finer * (2 * system.n_dof * n_nodes) ** 2 > MAX_ENTRIES:
        warnings.warn(_too_long(ratio, needed, fastest, n_nodes) + " (not checked against a finer mesh: it would "
                      "exceed the size limits)", ResolutionWarning, stacklevel=2)
        return response[0]
    # the Floquet test of resonance depends on the system alone: not run again if the first solve ran it
    fine = _periodic(system, finer, n_nodes, nodes, check_resonance=rcond >= RCOND_SUSPECT)[0]
    coarse = response[0]
    size = float(np.max(np.abs(fine.displacement)))
    change = float(np.max(np.abs(coarse.displacement - np.asarray(fine.evaluate(coarse.psi)).reshape(
        coarse.displacement.shape)))) / size if size > 0 else 0.0
    if change > PERIODIC_REFUSE and ratio > RESOLUTION_LIMIT:
        raise ValueError(f"{_too_long(ratio, needed, fastest, n_nodes)}: on {finer} elements the response changes "
                         f"by {change:.2g} of its size, so this mesh does not resolve it")
    if change > PERIODIC_WARN:
        warnings.warn(f"{_too_long(ratio, needed, fastest, n_nodes)}: on {finer} elements the response changes by "
                      f"{change:.2g} of its size (the error of this answer, roughly)", ResolutionWarning, stacklevel=2)
    return coarse


def periodic_responses(system, loads=(), *, n_elements=4, n_nodes=17, nodes="lobatto"):
    r"""Periodic responses of ``system`` to its own forcing and to each of ``loads``, with one factorization.

    The time-element matrix of :func:`periodic_response` depends on the system's mass, damping and stiffness
    only; its factorization serves any number of right-hand sides. A caller whose forcing is a combination of
    known parts (a rotor's controls and unit inflows, say) solves for each part once and combines the
    responses with :func:`superpose`.

    Unlike :func:`periodic_response`, nothing is re-solved on a finer mesh and no
    :class:`~rotorlib.exceptions.ResolutionWarning` is raised: the caller checks convergence, for example with
    :meth:`~rotorlib.results.TimeResponse.velocity_mismatch`. A problem without a unique periodic solution
    (a Floquet multiplier of the homogeneous system at 1) is refused as there.

    Parameters
    ----------
    system : PeriodicSystem
        :math:`M q'' + C(\psi) q' + K(\psi) q = F(\psi)`.
    loads : sequence of callables, optional
        Further forcings, each ``load(psi)`` taking a 1-D array of m azimuths (rad) and returning shape
        (m, n_dof).
    n_elements : int, optional
        Equal time elements over the period, 1 to 2000.
    n_nodes : int, optional
        Nodes per element, 2 to 60.
    nodes : {"lobatto", "equispaced"}, optional
        Node placement in each element.

    Returns
    -------
    tuple of TimeResponse
        ``1 + len(loads)`` responses on one mesh: to ``system``'s forcing, then to each load.

    Examples
    --------
    >>> from rotorlib.periodic import PeriodicSystem
    >>> import numpy as np
    >>> sys = PeriodicSystem(1.0, 0.2, 4.0, lambda p: np.cos(p))
    >>> own, unit = periodic_responses(sys, [lambda p: np.ones((p.size, 1))])
    >>> round(float(unit.evaluate(1.0)), 12)   # q = 1/4 for the constant load 1
    0.25
    """
    _check_system(system)
    n_elements = _v.bounded_int(n_elements, "n_elements", 1, MAX_ELEMENTS)
    n_nodes = _v.bounded_int(n_nodes, "n_nodes", 2, MAX_NODES)
    nodes = _check_nodes(n_nodes, nodes)
    if callable(loads) or isinstance(loads, (str, bytes)):
        raise TypeError(f"loads must be a sequence of callables load(psi), got {_v.describe(loads)}")
    try:
        loads = list(loads)
    except TypeError:
        raise TypeError(f"loads must be a sequence of callables load(psi), got {_v.describe(loads)}") from None
    for k, load in enumerate(loads):
        if not callable(load):
            raise TypeError(f"loads[{k}] must be a callable load(psi), got {_v.describe(load)}")
    _check_size(n_elements, n_nodes, system.n_dof)
    shape = (system.n_dof,)

    def checked(k, load):
        def call(psi):
            out = _v.as_float_array(load(psi), f"loads[{k}](psi)")
            if out.shape != (psi.size, *shape):
                raise ValueError(f"loads[{k}](psi) must return shape (len(psi), n_dof) = ({psi.size}, "
                                 f"{shape[0]}), got {out.shape}")
            if not np.all(np.isfinite(out)):
                raise ValueError(f"loads[{k}](psi) must return finite values")
            return out
        return call

    return tuple(_periodic(system, n_elements, n_nodes, nodes, [checked(k, f) for k, f in enumerate(loads)]))


def superpose(base, terms):
    """The response ``base + sum(c * r for c, r in terms)`` of a linear system, on ``base``'s mesh.

    Responses of one system to several loads (:func:`periodic_responses`) add: the combination is the
    response to the combined load, node values and element polynomials alike.

    Parameters
    ----------
    base : TimeResponse
        The first response.
    terms : iterable of (float, TimeResponse)
        Coefficients and responses on the same mesh as ``base`` (same times, degrees of freedom, nodes).

    Returns
    -------
    TimeResponse

    Examples
    --------
    >>> from rotorlib.periodic import PeriodicSystem
    >>> import numpy as np
    >>> sys = PeriodicSystem(1.0, 0.2, 4.0, lambda p: np.cos(p))
    >>> own, unit = periodic_responses(sys, [lambda p: np.ones((p.size, 1))])
    >>> round(float(superpose(own, [(2.0, unit)]).evaluate(0.0) - own.evaluate(0.0)), 12)
    0.5
    """
    if not isinstance(base, TimeResponse):
        raise TypeError(f"base must be a TimeResponse (from rotorlib.timefe), got {_v.describe(base)}")
    displacement, velocity = base.displacement.copy(), base.velocity.copy()
    try:
        terms = list(terms)
    except TypeError:
        raise TypeError(f"terms must be an iterable of (coefficient, TimeResponse) pairs, got "
                        f"{_v.describe(terms)}") from None
    for k, term in enumerate(terms):
        if not (isinstance(term, tuple) and len(term) == 2 and isinstance(term[1], TimeResponse)):
            raise TypeError(f"terms[{k}] must be a (coefficient, TimeResponse) pair, got {_v.describe(term)}")
        c = _v.finite_scalar(term[0], f"terms[{k}][0]")
        r = term[1]
        if (r.displacement.shape != displacement.shape or r.nodes != base.nodes or r.periodic != base.periodic
                or not np.array_equal(r.edges, base.edges) or r.n_nodes != base.n_nodes):
            raise ValueError(f"terms[{k}] is on another mesh than base (elements, nodes or degrees of freedom "
                             "differ): only responses of one solve add")
        displacement += c * r.displacement
        velocity += c * r.velocity
    for array in (displacement, velocity):
        array.setflags(write=False)
    return dataclasses.replace(base, displacement=displacement, velocity=velocity)


def _periodic(system, n_elements, n_nodes, nodes, loads=(), *, resolution=False, check_resonance=True):
    """Periodic responses of the checked ``system`` to its own forcing and to each of ``loads``, with one
    factorization: each load is a callable ``load(psi) -> (m, n)`` of a 1-D array of azimuths. With
    ``resolution``, also the free-motion measure of :func:`_resolution` and the matrix's reciprocal condition.

    A singular periodic problem is refused at any mesh: by the condition estimate of the time-element matrix,
    and, where that is suspicious but not conclusive (a coarse mesh moves a multiplier off 1 by its phase
    error), by the Floquet multipliers of the homogeneous system (unless ``check_resonance`` is false: the
    caller has run that test on this system already)."""
    n, p = system.n_dof, n_nodes
    element = _element(n_nodes, nodes)
    edges = np.linspace(0.0, system.period, n_elements + 1)
    big, rhs, measure = _element_matrices(system, edges, element)
    psi, wq = _quadrature_times(edges, element)
    rhs = [rhs] + [_element_loads(element, wq, np.asarray(load(psi.ravel()), dtype=float).reshape(*psi.shape, n))
                   for load in loads]
    distinct = n_elements * (p - 1)
    node = (np.arange(n_elements)[:, None] * (p - 1) + np.arange(p)[None, :]) % distinct       # (E, p)
    dof = node[:, :, None] * (2 * n) + np.arange(2 * n)[None, None, :]                        # (E, p, 2n)
    rows = np.broadcast_to(dof[:, :, :, None, None], big.shape)
    cols = np.broadcast_to(dof[:, None, None, :, :], big.shape)
    size = distinct * 2 * n
    matrix = sp.coo_matrix((big.ravel(), (rows.ravel(), cols.ravel())), shape=(size, size)).tocsr()
    vectors = np.stack([np.bincount(dof.ravel(), weights=b.ravel(), minlength=size) for b in rhs], axis=1)
    states, rcond = _solve(matrix, vectors, "periodic", n_nodes, nodes)
    if check_resonance and rcond < RCOND_SUSPECT:
        _refuse_resonance(system, rcond)
    states = states.reshape(distinct, 2 * n, len(rhs))
    states = np.concatenate([states, states[:1]])
    out = [_result(system, edges, element, states[:, :, k], nodes=nodes, periodic=True) for k in range(len(rhs))]
    return (out, measure, rcond) if resolution else out


def _refuse_resonance(system, rcond):
    """Refuse a system whose homogeneous part has a Floquet multiplier within RESONANCE_TOLERANCE of 1."""
    if 2 * system.n_dof > MAX_STATES:
        return      # too large for a dense Floquet analysis: the condition estimate alone decides
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)   # an accuracy short of 1e-12 is plenty for this test
        try:
            multipliers = floquet(system.homogeneous()).multipliers
        except (ValueError, RuntimeError):   # Φ overflows or does not settle: a fast-growing system, not resonant
            return
    distance = float(np.min(np.abs(multipliers - 1.0)))
    if distance <= RESONANCE_TOLERANCE:
        raise ValueError(f"the periodic problem has no unique solution: the homogeneous system has a Floquet "
                         f"multiplier at 1 (|Λ - 1| = {distance:.1e}; the time-element matrix's reciprocal condition "
                         f"is {rcond:.1e} on this mesh): an undamped system forced at resonance, or a free rigid "
                         "mode. Add damping or remove the free mode")


def _initial_state(value, name, n):
    array = _v.as_float_array(value, name)
    if array.shape not in ((n,), () if n == 1 else (n,)):
        raise ValueError(f"{name} must be {'a number or ' if n == 1 else ''}a vector of length {n} "
                         f"(the system's degrees of freedom), got shape {array.shape}")
    return array.reshape(n)


def initial_value_response(system, *, q0, v0, t_end, n_elements, n_nodes=6, nodes="lobatto"):
    r"""The response of ``system`` from :math:`q(0) = q_0`, :math:`v(0) = v_0` up to ``t_end``, transient included.

    Marches element by element over ``n_elements`` equal elements of
    [0, t_end]: the first node of each element is known (the initial state, or
    the previous element's last node) and the Galerkin equations of the first
    test function are dropped, leaving a square system for the other nodes
    (for one element, the book's initial-condition solve of Section 3.3). The
    nodal error falls as :math:`h^{p-1}` (p = ``n_nodes``): the test space is the
    trial space vanishing at each element's start.

    The elements must follow the system's fastest free motion :math:`e^{s\psi}`:
    one element is run on :math:`q'' + q = 0` over :math:`h|s|`, and its error,
    times the number of elements, estimates the march's (within a factor of ~2
    of marches measured over 20 elements). An estimate above 0.5 of the motion's
    size is refused with the number of elements that keeps :math:`h|s| \le` the
    degree; one above 1e-3 gives a :class:`ResolutionWarning`.

    Parameters
    ----------
    system : PeriodicSystem
        :math:`M q'' + C(\psi) q' + K(\psi) q = F(\psi)`.
    q0, v0 : float or array_like, shape (n,)
        Initial displacement and velocity (a number for one degree of freedom).
    t_end : float
        Final time ψ (rad), in (0, 1e6].
    n_elements : int
        Number of equal time elements, 1 to :data:`MAX_ELEMENTS`.
    n_nodes : int
        Nodes per element, 2 to :data:`MAX_NODES`.
    nodes : {"lobatto", "equispaced"}
        Node placement within each element.

    Returns
    -------
    TimeResponse
        With ``periodic=False``; node times over [0, t_end].

    Raises
    ------
    ValueError
        If the elements are too long for the system's fastest free motion
        (estimated error above 0.5; the message gives the elements needed), if an element's
        system is singular, if the response leaves the float range (an unstable
        system over a long time), and for bad arguments.

    Warns
    -----
    ResolutionWarning
        When that estimated error lies between 1e-3 and 0.5: the answer is degraded.

    References
    ----------
    Ganguli & Panchore (2016), Section 3.3, Eqs. (3.19)-(3.31), Fig. 3.1(c)-(d).

    Examples
    --------
    >>> sys = PeriodicSystem(1.0, 0.0, 1.0)                          # q'' + q = 0
    >>> r = initial_value_response(sys, q0=1.0, v0=0.0, t_end=2 * np.pi, n_elements=16)
    >>> bool(abs(r.displacement[0, -1] - 1.0) < 1e-6)                 # exact: cos ψ
    True
    """
    system = _check_system(system)
    n = system.n_dof
    q0, v0 = _initial_state(q0, "q0", n), _initial_state(v0, "v0", n)
    t_end = _v.bounded(t_end, "t_end", 1e-9, 1e6)
    n_elements = _v.bounded_int(n_elements, "n_elements", 1, MAX_ELEMENTS)
    n_nodes, nodes = _check_nodes(n_nodes, nodes)
    p = n_nodes
    _check_size(n_elements, n_nodes, n)
    element = _element(n_nodes, nodes)
    edges = np.linspace(0.0, t_end, n_elements + 1)
    big, rhs, (ratio, needed, fastest) = _element_matrices(system, edges, element)
    error = n_elements * _element_error(fastest * t_end / n_elements, element)
    if error > MARCH_REFUSE:
        raise ValueError(f"{_too_long(ratio, needed, fastest, p, f'over t_end = {t_end:g}')}: over {n_elements} "
                         f"elements the error of that motion would reach {error:.2g} of its size, so no answer is "
                         "returned")
    if error > MARCH_WARN:
        warnings.warn(f"the time elements are too long for this system's fastest free motion (rate |s| = "
                      f"{fastest:.3g}): over {n_elements} elements its error reaches about {error:.2g} of its size; "
                      f"use more elements (n_elements; {needed} keep h |s| <= degree) or more nodes per element "
                      "(n_nodes)", ResolutionWarning, stacklevel=2)
    states = _march(big, rhs, np.concatenate([q0, v0]), n_nodes, nodes)
    if not np.all(np.isfinite(states)):
        raise ValueError(f"the response leaves the float range before t_end = {t_end:g} (an unstable system): "
                         "shorten t_end")
    return _result(system, edges, element, states, nodes=nodes, periodic=False)


def _march(big, rhs, start, n_nodes, nodes):
    """Nodal states (q, v) of an element-by-element march from ``start`` (2n,), element matrices ``big``, ``rhs``."""
    n_elements, p, two_n = big.shape[0], n_nodes, big.shape[2]
    m = (p - 1) * two_n
    own = big[:, 1:, :, 1:, :].reshape(n_elements, m, m)
    known = big[:, 1:, :, 0, :].reshape(n_elements, m, two_n)
    scale = _reciprocal(np.abs(own).max(axis=2))[:, :, None]                # row equilibration
    own, known, load = own * scale, known * scale, rhs[:, 1:].reshape(n_elements, m, 1) * scale
    short = "an element too long for the system's time scales: use more elements"
    try:
        solved = np.linalg.solve(own, np.concatenate([load, known, np.broadcast_to(np.eye(m), own.shape)], axis=2))
    except np.linalg.LinAlgError:
        raise _singular(0.0, "initial-value element", n_nodes, nodes, short) from None
    inverse = solved[:, :, 1 + two_n:]                 # for the condition number only; the march uses the solves
    rcond = 1.0 / (np.abs(own).sum(axis=1).max(axis=1) * np.abs(inverse).sum(axis=1).max(axis=1))
    worst = int(np.argmin(rcond))
    if not rcond[worst] > RCOND_LIMIT:
        raise _singular(rcond[worst], f"initial-value (element {worst + 1})", n_nodes, nodes, short)
    states = np.empty((n_elements * (p - 1) + 1, two_n))
    states[0] = start
    with np.errstate(over="ignore", invalid="ignore"):
        for e in range(n_elements):
            rest = solved[e, :, 0] - solved[e, :, 1:1 + two_n] @ states[e * (p - 1)]
            states[e * (p - 1) + 1:(e + 1) * (p - 1) + 1] = rest.reshape(p - 1, two_n)
    return states


def _element_error(z, element):
    """The error of one element on the free motion it must follow: q'' + q = 0 from (1, 0) over an element of
    length z = h|s| (ψ scaled by the rate |s|), against (cos z, −sin z) at its end.

    The element's one-step map is a rational approximation of e^{hs}: its error at z is what a motion of rate
    |s| loses per element (for a growing or decaying motion of the same rate it is of the same order), and a
    march accumulates it element by element. Measured on q'' + q = 0 over 20 elements, 20 × this estimate matches
    the observed error to within a factor of ~2 where it is below order one.
    """
    if z == 0.0:
        return 0.0
    probe = PeriodicSystem(1.0, 0.0, 1.0)
    big, rhs, _ = _element_matrices(probe, np.array([0.0, z]), element)
    try:
        end = _march(big, rhs, np.array([1.0, 0.0]), element.x.size, "lobatto")[-1]
    except ValueError:
        return np.inf
    return float(np.hypot(end[0] - np.cos(z), end[1] + np.sin(z)))


def _evaluate(response, psi, values, derivative, derivative_name):
    """Values (or ψ-derivatives) of the element polynomials through ``values`` (n_dof, n_times) at ``psi``."""
    derivative = _v.bounded_int(derivative, derivative_name, 0, 1)
    psi = _v.as_float_array(psi, "psi")
    if psi.ndim > 1 or psi.size > 1_000_000:
        raise ValueError(f"psi must be a number or a 1-D array of at most 1000000 times, got shape {psi.shape}")
    edges, p = response.edges, response.n_nodes
    start, end = float(edges[0]), float(edges[-1])
    t = np.atleast_1d(psi)
    if response.periodic:
        t = start + np.mod(t - start, end - start)
    elif np.any(t < start - 1e-12 * (end - start)) or np.any(t > end + 1e-12 * (end - start)):
        raise ValueError(f"psi must lie in [{start:g}, {end:g}], the span of this initial-value response")
    e = np.clip(np.searchsorted(edges, t, side="right") - 1, 0, edges.size - 2)
    h = edges[e + 1] - edges[e]
    xi = np.clip(2.0 * (t - edges[e]) / h - 1.0, -1.0, 1.0)
    shape = _element(p, response.nodes).values(xi, derivative)
    if derivative:
        shape = shape * (2.0 / h)[:, None]
    local = values[:, e[:, None] * (p - 1) + np.arange(p)[None, :]]           # (n_dof, m, p)
    out = np.einsum("mp,dmp->dm", shape, local)
    out = out.reshape(out.shape[0], *psi.shape)
    return out[0] if out.shape[0] == 1 else out
