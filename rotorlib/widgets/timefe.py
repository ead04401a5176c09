"""Explorer of the time-element pages (book Sections 3.7-3.8): compute one frame, then draw it."""

import warnings

import numpy as np

from .. import _validation as _v
from .. import plotting
from ..examples import book_oscillator
from ..exceptions import ResolutionWarning
from ..timefe import periodic_response

__all__ = ["time_element_explorer"]


def time_element_explorer(fig, *, n_nodes, n_elements=1, n_harmonics=3, nodes="equispaced"):
    """One frame of the time-element explorer: the book's example u'' + 2u' + 3u = f with periodic conditions.

    The forcing is :math:`f = \\sum_{n=1}^{N}(\\sin n\\psi + \\cos n\\psi)` (Eqs. (3.49)-(3.59) for N = 1-3,
    Eq. (3.15) for N = 5), built by :func:`rotorlib.examples.book_oscillator` with its exact periodic solution.

    Parameters
    ----------
    fig : matplotlib Figure
        Drawn into.
    n_nodes : int
        Nodes per element.
    n_elements : int, optional
        Elements over the period.
    n_harmonics : int, optional
        N, the harmonics of the forcing, 1 to 10.
    nodes : {"equispaced", "lobatto"}, optional
        Node placement (the book's is equispaced).

    Returns
    -------
    (Axes, Axes)
    """
    n_harmonics = _v.bounded_int(n_harmonics, "n_harmonics", 1, 10)
    example = book_oscillator(n_harmonics=n_harmonics)
    system, exact = example.system, example.solution
    psi = np.linspace(0.0, 2 * np.pi, 721)
    with warnings.catch_warnings(record=True) as caught:   # shown in the title rather than as a log line
        warnings.simplefilter("always", ResolutionWarning)
        try:
            response = periodic_response(system, n_elements=n_elements, n_nodes=n_nodes, nodes=nodes)
        except ValueError:      # the elements cannot follow the response: the library returns no answer to draw
            response = None
    head = f"{n_elements} × {n_nodes} {nodes} nodes, N = {n_harmonics}"
    if response is None:
        return plotting.time_element_frame(fig, psi, exact(psi), None, None, None,
                                           title=f"{head}: refused (elements too long)")
    coarse = any(issubclass(w.category, ResolutionWarning) for w in caught)
    approximate = response.evaluate(psi)
    error = float(np.max(np.abs(approximate - exact(psi))))
    title = f"{head}: error {error:.1e}" + (" (elements too long)" if coarse else "")
    return plotting.time_element_frame(fig, psi, exact(psi), approximate, response.psi, response.displacement[0],
                                       title=title)
