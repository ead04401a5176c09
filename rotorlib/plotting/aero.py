"""Plots for rotor aerodynamics and the flapping blade (book Sections 1.10-1.15)."""

import numpy as np

from .. import _validation as _v
from .._validation import describe
from ._base import _axes, _text

__all__ = ["disk_map"]

#: Largest grid of :func:`disk_map` in each direction (a finer one shows nothing more and costs memory).
MAX_GRID = 2000


def _levels(levels):
    if isinstance(levels, (int, np.integer)) and not isinstance(levels, bool):
        return _v.bounded_int(levels, "levels", 2, 1000)
    values = _v.as_float_array(levels, "levels")
    if values.ndim != 1 or values.size < 2 or np.any(np.diff(values) <= 0):
        raise ValueError(f"levels must be a count or an increasing 1-D array of at least 2 values, "
                         f"got {describe(levels)}")
    return values


def disk_map(func, *, ax=None, title=None, label=None, levels=21, points=(41, 145)):
    """Filled contours of ``func(r, psi)`` over the rotor disk, seen from above.

    ψ = 0 points downstream (to the bottom, the tail of a helicopter flying up
    the page) and the blades turn anticlockwise, so the advancing side
    (ψ = 90°) is on the right. ``ax`` must be a polar Axes if given.

    Parameters
    ----------
    func : callable
        ``func(r, psi)``, vectorized: called once with two 2-D grids of the same
        shape, it must return finite real values of that shape.
    ax : matplotlib Axes (polar), optional
        Where to draw (default: a new figure).
    title, label : str, optional
        Axes title and colour-bar label.
    levels : int or array_like, optional
        Number of contour levels (2 to 1000), or the increasing levels themselves.
    points : (int, int), optional
        Grid in r and ψ, each 2 to :data:`MAX_GRID`.

    Returns
    -------
    matplotlib Axes (polar)
    """
    if not callable(func):
        raise TypeError(f"func must be callable as func(r, psi), got {describe(func)}")
    _v.accepts(func, "func", 2, "r, psi")
    _text(title, "title")
    _text(label, "label")
    levels = _levels(levels)
    if isinstance(points, (str, bytes)) or np.shape(points) != (2,):
        raise ValueError(f"points must be a pair (n_r, n_psi) of integers, got {describe(points)}")
    n_r, n_psi = (_v.bounded_int(p, "points", 2, MAX_GRID) for p in points)
    r = np.linspace(0.0, 1.0, n_r)
    psi = np.linspace(0.0, 2 * np.pi, n_psi)
    rr, pp = np.meshgrid(r, psi)
    values = _v.as_float_array(func(rr, pp), "func(r, psi)")  # the callback's own exceptions propagate
    if values.shape != rr.shape:
        raise ValueError(f"func(r, psi) must return an array of the grid's shape {rr.shape}, got {values.shape}")
    ax = _axes(ax, polar=True)
    ax.set_theta_zero_location("S")
    ax.set_theta_direction(1)
    filled = ax.contourf(pp, rr, values, levels=levels, cmap="viridis")
    ax.figure.colorbar(filled, ax=ax, pad=0.2, label=label)  # room for the "90° adv." tick label
    ax.set_yticklabels([])
    ax.set_xticks(np.radians([0, 90, 180, 270]), ["ψ = 0°\ndownstream", "90°\nadv.", "180°", "270°\nret."])
    if title:
        ax.set_title(title, pad=18)
    return ax
