"""Plots for the finite elements in time (book Chapter 3)."""

import numpy as np

from .. import _validation as _v
from ._base import _axes, _instance

__all__ = ["time_fe_response"]

#: Points drawn per element (the element polynomials between the nodes), and at most this many in all.
POINTS_PER_ELEMENT = 40
MAX_POINTS = 20_000


def time_fe_response(response, *, ax=None, velocity=False):
    """Plot a :class:`~rotorlib.results.TimeResponse` against ψ: element polynomials as lines, nodes as dots.

    Parameters
    ----------
    response : TimeResponse
        From :func:`rotorlib.timefe.periodic_response` or :func:`rotorlib.timefe.initial_value_response`.
    ax : matplotlib Axes, optional
        The Axes to draw on; a new figure's Axes when None.
    velocity : bool
        Draw the velocity v instead of the displacement q.

    Returns
    -------
    matplotlib Axes
    """
    from ..results import TimeResponse

    _instance(response, TimeResponse, "response")
    velocity = _v.boolean(velocity, "velocity")
    ax = _axes(ax)
    count = min(MAX_POINTS, POINTS_PER_ELEMENT * response.n_elements + 1)
    psi = np.linspace(response.edges[0], response.edges[-1], count)
    curves = response.velocity_at(psi) if velocity else response.evaluate(psi)
    nodal = response.velocity if velocity else response.displacement
    curves = np.atleast_2d(curves)
    symbol = "v" if velocity else "q"
    for k in range(response.n_dof):
        label = symbol if response.n_dof == 1 else f"{symbol}{k + 1}"
        (line,) = ax.plot(psi, curves[k], label=label)
        ax.plot(response.psi, nodal[k], "o", ms=3, color=line.get_color())
    ax.axhline(0.0, color="0.4", lw=0.8)
    ax.set_xlabel("ψ (rad)")
    ax.set_ylabel("velocity dq/dψ" if velocity else "displacement q")
    kind = "periodic" if response.periodic else "initial-value"
    ax.set_title(f"{kind}: {response.n_elements} element(s) × {response.n_nodes} {response.nodes} nodes")
    ax.legend(fontsize="small")
    return ax
