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

The package, one idea per file: :mod:`.element` (nodes, Lagrange shape functions), ``_assembly`` (element
matrices, the periodic matrix, scaled solves, the march), :mod:`.response` (:class:`TimeResponse`, which owns
its interpolant, and :func:`superpose`), :mod:`.solvers` (:func:`periodic_response`,
:func:`periodic_responses`, :func:`initial_value_response`).

.. rubric:: References

Ganguli & Panchore (2016), Chapter 3, Eqs. (3.1)-(3.47).
Borri, M. (1986), Helicopter rotor dynamics by finite element time approximation,
*Computers & Mathematics with Applications* 12A(1), 149-160.
"""


from ..exceptions import ResolutionWarning
from ._assembly import MAX_ENTRIES, RCOND_LIMIT
from .element import EQUISPACED_WARN, MAX_NODES, NODE_PLACEMENTS, element_nodes, shape_functions
from .response import TimeResponse, superpose
from .solvers import (
    MARCH_REFUSE,
    MARCH_WARN,
    MAX_ELEMENTS,
    PERIODIC_REFUSE,
    PERIODIC_WARN,
    RCOND_SUSPECT,
    RESOLUTION,
    RESOLUTION_LIMIT,
    RESONANCE_TOLERANCE,
    initial_value_response,
    periodic_response,
    periodic_responses,
)

__all__ = ["EQUISPACED_WARN", "MARCH_REFUSE", "MARCH_WARN", "MAX_ELEMENTS", "MAX_ENTRIES", "MAX_NODES",
           "NODE_PLACEMENTS", "PERIODIC_REFUSE", "PERIODIC_WARN", "RCOND_LIMIT", "RCOND_SUSPECT", "RESOLUTION",
           "RESOLUTION_LIMIT", "RESONANCE_TOLERANCE", "ResolutionWarning", "TimeResponse", "element_nodes",
           "initial_value_response", "periodic_response", "periodic_responses", "shape_functions", "superpose"]
