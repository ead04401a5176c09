r"""Element quadrature, the flap operator's terms, and the scatter into global matrices (private to fem).

The flap operator of the rotating beam is a short table, :data:`FLAP_TERMS`: each term is a property at the
Gauss points, the pair of shape-function derivatives it couples, whether it is inertia or stiffness, and the
power of the speed λ that multiplies it. Assembly, the stiffness at a speed and the Rayleigh quotient all read
that table, so a further term (the lag field's :math:`-m\Omega^2v`, say) is one more row.
"""

from dataclasses import dataclass

import numpy as np
from scipy import sparse

from . import basis


@dataclass(frozen=True)
class OperatorTerm:
    """One term of a beam operator: ∫ property · N^(derivative)ᵀ N^(derivative) dξ, times λ^speed_power."""

    name: str
    property: str          # "m", "ei" or "g" (the centrifugal tension per λ²), at the Gauss points
    derivative: int        # 0 values, 1 slopes, 2 curvatures
    role: str              # "inertia" or "stiffness"
    speed_power: int


#: The flap operator, (EI w'')'' - (G w')' + m ẅ (Eqs. (2.28)-(2.38)).
FLAP_TERMS = (
    OperatorTerm("mass", "m", 0, "inertia", 0),
    OperatorTerm("bending", "ei", 2, "stiffness", 0),
    OperatorTerm("centrifugal", "g", 1, "stiffness", 2),
)


@dataclass(frozen=True, eq=False)
class ElementQuadrature:
    r"""Gauss points of every element and the shape functions there, in the global coordinate ξ.

    With these an integral over the beam becomes a contraction:
    :math:`\int_0^1 f(\xi)\,N_a(\xi)\,d\xi \approx \sum_{e,q} w_{eq}\,f(\xi_{eq})\,N_{eqa}`,
    assembled with :meth:`RotatingBeam.assemble_vector` (or ``assemble_matrix``
    for products of two shape functions).

    Attributes
    ----------
    points : ndarray, shape (n_elements, n_points)
        ξ at the Gauss points of each element.
    weights : ndarray, shape (n_elements, n_points)
        Gauss weights times the Jacobian dξ/dt.
    values, slopes, curvatures : ndarray, shape (n_elements, n_points, order + 1)
        The element's shape functions N and their ξ-derivatives N', N'' there.
    """

    points: np.ndarray
    weights: np.ndarray
    values: np.ndarray
    slopes: np.ndarray
    curvatures: np.ndarray


def shape_derivative(quadrature, k):
    """The shape functions' k-th ξ-derivative at the Gauss points (k = 0, 1, 2): (E, Q, A)."""
    return (quadrature.values, quadrature.slopes, quadrature.curvatures)[k]


def element_quadrature(nodes, order):
    """The :class:`ElementQuadrature` of the mesh ``nodes`` with elements of ``order`` (order + 4 points each)."""
    t, w, values, d1, d2 = basis.reference_basis(order, order + 4)
    a, h = nodes[:-1], np.diff(nodes)
    xq = a[:, None] + 0.5 * h[:, None] * (t + 1.0)                       # (E, Q)
    scale = np.ones((h.size, order + 1))
    scale[:, [1, 3]] = 0.5 * h[:, None]                                   # slope dofs: dx/dt = h/2
    jac = 0.5 * h[:, None] * w                                            # (E, Q)
    n0 = values[None] * scale[:, None, :]                                 # (E, Q, A)
    n1 = d1[None] * scale[:, None, :] * (2.0 / h)[:, None, None]
    n2 = d2[None] * scale[:, None, :] * ((2.0 / h) ** 2)[:, None, None]
    for array in (xq, jac, n0, n1, n2):
        array.setflags(write=False)
    return ElementQuadrature(points=xq, weights=jac, values=n0, slopes=n1, curvatures=n2)


def element_matrices(quadrature, at_points, terms=FLAP_TERMS):
    """{term name: (E, A, A) element matrices} of each operator term."""
    q = quadrature
    out = {}
    for t in terms:
        n = shape_derivative(q, t.derivative)
        out[t.name] = np.einsum("eq,eqa,eqb->eab", q.weights * at_points[t.property], n, n)
    return out


def energies(quadrature, at_points, local, speed, terms=FLAP_TERMS):
    """(strain, kinetic) energies ×2 of local vectors (E, A, n), summed from Gauss-point values (all terms ≥ 0)."""
    q = quadrature
    out = {"inertia": 0.0, "stiffness": 0.0}
    for t in terms:
        w = np.einsum("eqa,ean->eqn", shape_derivative(q, t.derivative), local)
        out[t.role] = out[t.role] + speed**t.speed_power * np.einsum("eq,eqn->n", q.weights * at_points[t.property],
                                                                      w**2)
    return out["stiffness"], out["inertia"]


def combine(matrices, role, speed, terms=FLAP_TERMS):
    """Σ λ^p X over the terms of one role (``"inertia"`` or ``"stiffness"``) of ``matrices`` (name -> matrix)."""
    out = None
    for t in terms:
        if t.role == role:
            term = matrices[t.name] if t.speed_power == 0 else speed**t.speed_power * matrices[t.name]
            out = term if out is None else out + term
    return out


def dof_map(n_elements, order):
    """(E, order + 1) global dof of each local one (four Hermite unknowns, then the bubbles), and the total."""
    n_nodes = n_elements + 1
    bubbles = order - 3
    dofs = np.empty((n_elements, order + 1), dtype=int)
    e = np.arange(n_elements)
    dofs[:, 0], dofs[:, 1], dofs[:, 2], dofs[:, 3] = 2 * e, 2 * e + 1, 2 * e + 2, 2 * e + 3
    dofs[:, 4:] = 2 * n_nodes + e[:, None] * bubbles + np.arange(bubbles)
    return dofs, 2 * n_nodes + n_elements * bubbles


def scatter(element_matrices_, dofs, n_total, free):
    """Element matrices (E, A, A) summed into the global CSR matrix on the ``free`` dofs."""
    width = dofs.shape[1]
    rows = np.repeat(dofs, width, axis=1).ravel()
    cols = np.tile(dofs, (1, width)).ravel()
    full = sparse.coo_matrix((element_matrices_.ravel(), (rows, cols)), shape=(n_total,) * 2).tocsr()
    return full[free][:, free]
