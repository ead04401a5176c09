r"""Assembly and solution of the time-element equations (book Eqs. (3.4)-(3.5), (3.27)-(3.30), (3.46)-(3.47)).

Element matrices are evaluated at all elements and quadrature points at once (``einsum``) and, for a periodic
problem, scattered into one sparse matrix with the last node tied to the first; an initial-value problem is
marched element by element. Every solve is row- and column-scaled and refused when its reciprocal condition
number falls below :data:`RCOND_LIMIT`. Public names of a private module: the solvers of
:mod:`rotorlib.timefe.solvers` are built on them.
"""

import numpy as np
import scipy.linalg as sla
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from .. import _quadrature
from ..periodic._linalg import reciprocal
from .element import EQUISPACED_WARN

__all__ = ["MAX_ENTRIES", "RCOND_LIMIT", "check_size", "element_loads", "element_matrices", "march",
           "periodic_matrix", "singular", "solve"]

#: Most entries n_elements * (2 n_dof n_nodes)^2 of the element matrices held at once (~160 MB).
MAX_ENTRIES = 20_000_000
#: Below this reciprocal condition number (after row and column scaling) a system is refused as singular: the
#: answer would amplify round-off and discretization error by more than ~1e10. Healthy systems measure 1e-6 to 1e-1
#: (up to 2000 elements, 60 Lobatto nodes); an undamped resonance 1e-12 to 1e-18; equispaced nodes fall ~10x per
#: added node (1.7e-10 at 24 nodes).
RCOND_LIMIT = 1e-10
_DENSE_LIMIT = 1200


def check_size(n_elements, n_nodes, n_dof):
    """Refuse a mesh whose element matrices would hold more than :data:`MAX_ENTRIES` entries."""
    entries = n_elements * (2 * n_dof * n_nodes) ** 2
    if entries > MAX_ENTRIES:
        raise ValueError(f"the element matrices would hold {entries:.3g} entries (n_elements = {n_elements}, "
                         f"n_nodes = {n_nodes}, {n_dof} degrees of freedom), more than {MAX_ENTRIES:.0e}: "
                         "use fewer elements or nodes")


def element_matrices(system, edges, element):
    r"""E[e, i, r, j, c] and b[e, i, r] of every element, and the quadrature times ψ (E, G) they used.

    Row (i, r): test function N_i, equation r (r < n: the dynamic equation, r >= n: v - q' = 0).
    Column (j, c): node j, unknown c (c < n: q, c >= n: v).
    """
    n, p = system.n_dof, element.x.size
    h = np.diff(edges)
    psi, wq = _quadrature.over_elements(edges, element.gauss.size)              # (E, G); dψ = (h/2) dξ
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
    return big, element_loads(element, wq, forcing), psi



def element_loads(element, wq, forcing):
    """b[e, i, r] = ∫ N_i F_r dψ of every element (zero in the rows of v - q' = 0), F at the Gauss times."""
    e, _, n = forcing.shape
    rhs = np.zeros((e, element.x.size, 2 * n))
    rhs[:, :, :n] = np.einsum("eg,gi,egr->eir", wq, element.n, forcing, optimize=True)
    return rhs


def singular(rcond, where, n_nodes, nodes, why=None):
    """The refusal of a singular system; ``why`` defaults to the periodic problem's reason."""
    if nodes == "equispaced" and n_nodes > EQUISPACED_WARN:
        why = (f"{n_nodes} equispaced nodes make the Lagrange basis ill-conditioned: use nodes='lobatto' "
               "(the same polynomials, well conditioned)")
    elif why is None:
        why = ("the homogeneous system has a periodic solution (a Floquet multiplier at 1: e.g. an undamped "
               "system forced at resonance, or a free rigid-body mode), so the periodic response is not unique")
    return ValueError(f"the {where} linear system is singular or ill-conditioned (reciprocal condition number "
                      f"{rcond:.2e} after scaling): {why}")


def solve(matrix, rhs, where, n_nodes, nodes):
    """Solve the scaled sparse system (``rhs`` one vector or one column per load); refuse a singular one by its
    condition estimate."""
    size = rhs.shape[0]
    r = reciprocal(abs(matrix).max(axis=1).toarray().ravel())
    scaled = sp.diags(r) @ matrix
    c = reciprocal(abs(scaled).max(axis=0).toarray().ravel())
    scaled = (scaled @ sp.diags(c)).tocsc()
    b = r.reshape(-1, *[1] * (rhs.ndim - 1)) * rhs
    if size <= _DENSE_LIMIT:
        dense = scaled.toarray()
        lu, piv = sla.lu_factor(dense, check_finite=False)
        rcond, _ = sla.lapack.dgecon(lu, np.linalg.norm(dense, 1), norm="1")
        if not rcond > RCOND_LIMIT:
            raise singular(rcond, where, n_nodes, nodes)
        y = sla.lu_solve((lu, piv), b, check_finite=False)
    else:
        try:
            lu = spla.splu(scaled)
        except RuntimeError:
            raise singular(0.0, where, n_nodes, nodes) from None
        inverse = spla.LinearOperator((size, size), matvec=lu.solve, rmatvec=lambda x: lu.solve(x, trans="T"),
                                      dtype=float)
        rcond = 1.0 / (spla.norm(scaled, 1) * spla.onenormest(inverse, t=1))   # t=1: deterministic (Hager)
        if not rcond > RCOND_LIMIT:
            raise singular(rcond, where, n_nodes, nodes)
        y = lu.solve(b)
    x = c.reshape(-1, *[1] * (rhs.ndim - 1)) * y
    if not np.all(np.isfinite(x)):
        raise singular(0.0, where, n_nodes, nodes)
    return x, float(rcond)


def march(big, rhs, start, n_nodes, nodes):
    """Nodal states (q, v) of an element-by-element march from ``start`` (2n,), element matrices ``big``, ``rhs``."""
    n_elements, p, two_n = big.shape[0], n_nodes, big.shape[2]
    m = (p - 1) * two_n
    own = big[:, 1:, :, 1:, :].reshape(n_elements, m, m)
    known = big[:, 1:, :, 0, :].reshape(n_elements, m, two_n)
    scale = reciprocal(np.abs(own).max(axis=2))[:, :, None]                # row equilibration
    own, known, load = own * scale, known * scale, rhs[:, 1:].reshape(n_elements, m, 1) * scale
    short = "an element too long for the system's time scales: use more elements"
    try:
        solved = np.linalg.solve(own, np.concatenate([load, known, np.broadcast_to(np.eye(m), own.shape)], axis=2))
    except np.linalg.LinAlgError:
        raise singular(0.0, "initial-value element", n_nodes, nodes, short) from None
    inverse = solved[:, :, 1 + two_n:]                 # for the condition number only; the march uses the solves
    rcond = 1.0 / (np.abs(own).sum(axis=1).max(axis=1) * np.abs(inverse).sum(axis=1).max(axis=1))
    worst = int(np.argmin(rcond))
    if not rcond[worst] > RCOND_LIMIT:
        raise singular(rcond[worst], f"initial-value (element {worst + 1})", n_nodes, nodes, short)
    states = np.empty((n_elements * (p - 1) + 1, two_n))
    states[0] = start
    with np.errstate(over="ignore", invalid="ignore"):
        for e in range(n_elements):
            rest = solved[e, :, 0] - solved[e, :, 1:1 + two_n] @ states[e * (p - 1)]
            states[e * (p - 1) + 1:(e + 1) * (p - 1) + 1] = rest.reshape(p - 1, two_n)
    return states



def periodic_matrix(system, edges, element, loads=()):
    """The periodic time-element matrix (sparse CSR, the last node tied to the first), one right-hand side
    column for the system's forcing and one per load (``load(psi) -> (m, n)`` of a 1-D array of azimuths), and
    the quadrature times ψ (E, G).

    Returns
    -------
    matrix : scipy.sparse.csr_matrix, shape (size, size)
    vectors : ndarray, shape (size, 1 + len(loads))
    psi : ndarray, shape (E, G)
    """
    n, p, n_elements = system.n_dof, element.x.size, edges.size - 1
    big, rhs, psi = element_matrices(system, edges, element)
    if loads:
        _, wq = _quadrature.over_elements(edges, element.gauss.size)
        rhs = [rhs] + [element_loads(element, wq, np.asarray(load(psi.ravel()), dtype=float).reshape(*psi.shape, n))
                       for load in loads]
    else:
        rhs = [rhs]
    distinct = n_elements * (p - 1)
    node = (np.arange(n_elements)[:, None] * (p - 1) + np.arange(p)[None, :]) % distinct       # (E, p)
    dof = node[:, :, None] * (2 * n) + np.arange(2 * n)[None, None, :]                        # (E, p, 2n)
    rows = np.broadcast_to(dof[:, :, :, None, None], big.shape)
    cols = np.broadcast_to(dof[:, None, None, :, :], big.shape)
    size = distinct * 2 * n
    matrix = sp.coo_matrix((big.ravel(), (rows.ravel(), cols.ravel())), shape=(size, size)).tocsr()
    vectors = np.stack([np.bincount(dof.ravel(), weights=b.ravel(), minlength=size) for b in rhs], axis=1)
    return matrix, vectors, psi
