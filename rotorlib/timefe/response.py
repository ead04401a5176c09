r"""A time-element response and its interpolant: node values of displacement and velocity, and the element
polynomials between them (book Sections 3.2-3.8).

:class:`TimeResponse` evaluates its own element polynomials (:meth:`~TimeResponse.evaluate`,
:meth:`~TimeResponse.velocity_at`) and its error indicator (:meth:`~TimeResponse.velocity_mismatch`);
:func:`superpose` adds responses of one linear system on one mesh.
"""

import dataclasses
from dataclasses import dataclass

import numpy as np

from .. import _validation as _v
from .. import plotting
from .element import reference_element

__all__ = ["TimeResponse", "superpose"]


@dataclass(frozen=True, eq=False)
class TimeResponse:
    r"""A time-element response: displacement and velocity at the nodes, and the element polynomials between them.

    Returned by :func:`rotorlib.timefe.periodic_response` and
    :func:`rotorlib.timefe.initial_value_response`. Times are nondimensional
    (ψ, rad); displacement and velocity are in the units of the system's q and
    dq/dψ.

    Attributes
    ----------
    psi : ndarray, shape (n_times,)
        Every node time, ascending, element ends shared: ``n_elements * (n_nodes - 1) + 1`` times over
        [0, T] (periodic; the last node repeats the first) or [0, t_end].
    displacement : ndarray, shape (n_dof, n_times)
        q at the nodes.
    velocity : ndarray, shape (n_dof, n_times)
        v = dq/dψ at the nodes (an unknown of its own, not a derivative of q's polynomial).
    n_elements : int
        Number of time elements.
    n_nodes : int
        Nodes per element.
    nodes : str
        ``"lobatto"`` or ``"equispaced"``.
    periodic : bool
        True for a periodic solve (then :meth:`evaluate` takes ψ modulo the period).
    period : float
        T, the system's period (rad).
    edges : ndarray, shape (n_elements + 1,)
        The element ends ψ (rad).
    """

    psi: np.ndarray
    displacement: np.ndarray
    velocity: np.ndarray
    n_elements: int
    n_nodes: int
    nodes: str
    periodic: bool
    period: float
    edges: np.ndarray

    @property
    def n_dof(self):
        """int: the number of degrees of freedom n."""
        return self.displacement.shape[0]

    def evaluate(self, psi, derivative=0):
        """Displacement (``derivative=0``) or its ψ-derivative (1) at any ``psi``, from the element polynomials.

        Parameters
        ----------
        psi : float or array_like, shape (m,)
            Times ψ (rad): any real for a periodic response (taken modulo the
            period), within [0, t_end] otherwise.
        derivative : {0, 1}
            0 for q, 1 for dq/dψ of q's polynomial.

        Returns
        -------
        ndarray, shape (n_dof, m), or (m,) for one degree of freedom (no m axis for a scalar ``psi``)
        """
        return _interpolate(self, psi, self.displacement, derivative, "derivative")

    def velocity_at(self, psi):
        """Velocity v at any ``psi``, from the element polynomials of the velocity unknowns.

        Parameters
        ----------
        psi : float or array_like, shape (m,)
            Times ψ (rad), as for :meth:`evaluate`.

        Returns
        -------
        ndarray, shape (n_dof, m), or (m,) for one degree of freedom (no m axis for a scalar ``psi``)
        """
        return _interpolate(self, psi, self.velocity, 0, "derivative")

    def velocity_mismatch(self, psi):
        """The time elements' own error indicator v - dq/dψ at any ``psi``.

        Velocity and displacement are separate unknowns, equal (v = dq/dψ) for the exact solution; their
        mismatch between the nodes measures how well the element polynomials follow the motion (on the
        rotor of Chapter 5, 2-170 times the true error of the tip deflection with 5 to 17 nodes per element,
        but only about equal to it with 3).

        Parameters
        ----------
        psi : float or array_like, shape (m,)
            Times ψ (rad), as for :meth:`evaluate`.

        Returns
        -------
        ndarray, shape (n_dof, m), or (m,) for one degree of freedom (no m axis for a scalar ``psi``)
        """
        return self.velocity_at(psi) - self.evaluate(psi, 1)

    def plot(self, ax=None, *, velocity=False):
        """Plot the response against ψ: element polynomials as curves, node values as dots.

        Parameters
        ----------
        ax : matplotlib Axes, optional
            The Axes to draw on; a new figure's Axes when None.
        velocity : bool
            Plot the velocity instead of the displacement.

        Returns
        -------
        matplotlib Axes
        """
        return plotting.time_fe_response(self, ax=ax, velocity=velocity)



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
    >>> from rotorlib.timefe import periodic_responses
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


def from_states(system, edges, element, states, *, nodes, periodic):
    """The :class:`TimeResponse` of nodal states (n_times, 2n) (q then v) on the mesh ``edges`` of ``element``.

    Returns
    -------
    TimeResponse
    """
    n = system.n_dof
    return TimeResponse(psi=_node_times(edges, element.x), displacement=np.ascontiguousarray(states[:, :n].T),
                        velocity=np.ascontiguousarray(states[:, n:].T), n_elements=edges.size - 1,
                        n_nodes=element.x.size, nodes=nodes, periodic=periodic, period=system.period, edges=edges)


def _node_times(edges, x):
    local = edges[:-1, None] + (x[None, :-1] + 1.0) * np.diff(edges)[:, None] / 2
    return np.concatenate([local.ravel(), edges[-1:]])


def _interpolate(response, psi, values, derivative, derivative_name):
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
    shape = reference_element(p, response.nodes).values(xi, derivative)
    if derivative:
        shape = shape * (2.0 / h)[:, None]
    local = values[:, e[:, None] * (p - 1) + np.arange(p)[None, :]]           # (n_dof, m, p)
    out = np.einsum("mp,dmp->dm", shape, local)
    out = out.reshape(out.shape[0], *psi.shape)
    return out[0] if out.shape[0] == 1 else out
