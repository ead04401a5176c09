"""Explorer of the time-element pages (book Sections 3.7-3.8): compute one frame, then draw it."""

import warnings

import numpy as np

__all__ = ["time_element_explorer"]


def _book_example(n_harmonics):
    """u'' + 2u' + 3u = sum_{n<=N} (sin n psi + cos n psi) as a PeriodicSystem, and its exact periodic solution."""
    from ..periodic import PeriodicSystem

    n = np.arange(1, n_harmonics + 1)
    d = (3 - n**2) ** 2 + 4 * n**2
    a, b = (3 - n**2 - 2 * n) / d, (3 - n**2 + 2 * n) / d   # harmonic balance, one 2x2 solve per harmonic

    def exact(psi):
        return np.cos(np.outer(psi, n)) @ a + np.sin(np.outer(psi, n)) @ b

    system = PeriodicSystem(1.0, 2.0, 3.0, lambda p: float(np.sum(np.sin(n * p) + np.cos(n * p))))
    return system, exact


def time_element_explorer(fig, *, n_nodes, n_elements=1, n_harmonics=3, nodes="equispaced"):
    """One frame of the time-element explorer: the book's example u'' + 2u' + 3u = f with periodic conditions.

    The forcing is :math:`f = \\sum_{n=1}^{N}(\\sin n\\psi + \\cos n\\psi)` (Eqs. (3.49)-(3.59) for N = 1-3,
    Eq. (3.15) for N = 5); the exact periodic solution comes from harmonic balance.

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
    from .. import _validation as _v
    from .. import plotting
    from ..timefe import ResolutionWarning, periodic_response

    n_harmonics = _v.bounded_int(n_harmonics, "n_harmonics", 1, 10)
    system, exact = _book_example(n_harmonics)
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
