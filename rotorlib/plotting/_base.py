"""Shared style and helpers of the plotting functions."""

import numpy as np
from cycler import cycler

from .. import _validation as _v
from .._validation import describe

__all__ = ["PALETTE", "STYLE", "style"]

#: The colour cycle C0-C6: Okabe & Ito's palette for colour-blind readers (blue, orange, green, vermillion,
#: reddish purple, sky blue, black), in an order that keeps C3, the companion's highlight, a red.
PALETTE = ("#0072B2", "#E69F00", "#009E73", "#D55E00", "#CC79A7", "#56B4E9", "#000000")

#: rcParams for plots that read well on a projector and in the HTML book.
STYLE = {
    "axes.prop_cycle": cycler(color=PALETTE),
    "figure.figsize": (7.0, 4.0),
    "figure.dpi": 100,
    "savefig.dpi": 100,
    "font.size": 12,
    "axes.grid": True,
    "grid.alpha": 0.35,
    "axes.spines.top": False,
    "axes.spines.right": False,
    "lines.linewidth": 1.8,
    "legend.frameon": False,
}


def style():
    """Apply the companion's plotting style (:data:`STYLE`) to matplotlib."""
    import matplotlib as mpl

    mpl.rcParams.update(STYLE)


def _axes(ax, *, polar=False):
    """``ax``, or new Axes when it is None; anything but a matplotlib Axes is refused by name."""
    from matplotlib.axes import Axes

    if ax is None:
        import matplotlib.pyplot as plt

        _, ax = plt.subplots(subplot_kw={"projection": "polar"} if polar else None)
    if not isinstance(ax, Axes):
        raise TypeError(f"ax must be a matplotlib Axes (or None for a new figure), got {describe(ax)}")
    if polar and ax.name != "polar":
        raise ValueError(f"ax must be a polar Axes (subplot_kw={{'projection': 'polar'}}), got a {ax.name!r} Axes")
    return ax


def _pair(ax, *, figsize=(11.0, 3.8)):
    """``ax`` as two Axes side by side, or a new figure's pair when it is None; anything else refused by name."""
    from matplotlib.axes import Axes

    if ax is None:
        import matplotlib.pyplot as plt

        _, ax = plt.subplots(1, 2, figsize=figsize)
    if isinstance(ax, Axes) or len(np.shape(ax)) != 1 or np.size(ax) != 2 or not all(
            isinstance(a, Axes) for a in ax):
        raise TypeError(f"ax must be a pair of matplotlib Axes (or None for a new figure), got {describe(ax)}")
    return ax[0], ax[1]


def _figure(fig):
    """``fig`` if it is a matplotlib Figure (or SubFigure) to draw into; refused by name otherwise."""
    from matplotlib.figure import FigureBase

    if not isinstance(fig, FigureBase):
        raise TypeError(f"fig must be a matplotlib Figure, got {describe(fig)}")
    return fig


def _data(value, name, *, ndim=1, like=None, finite=True):
    """Plot data as a float array of ``ndim`` dimensions, named in every refusal.

    ``like=(other_name, other_array)`` asks for as many rows as that array has.
    Values must be finite unless ``finite`` is false (then NaN and infinities
    are drawn as gaps).
    """
    array = _v.as_float_array(value, name) if finite else _v.real_array(value, name)
    if array.ndim != ndim or array.size == 0:
        raise ValueError(f"{name} must be a non-empty {ndim}-D array, got shape {array.shape}")
    if like is not None and array.shape[0] != like[1].shape[0]:
        raise ValueError(f"{name} must have one row per entry of {like[0]} ({like[1].shape[0]}), "
                         f"got shape {array.shape}")
    return array


def _signed(value):
    """``value`` to 3 significant digits, with a true minus sign (U+2212) rather than a hyphen."""
    return f"{value:.3g}".replace("-", "\N{MINUS SIGN}")


def _text(value, name):
    """A title or label: a str (or None for none)."""
    if value is not None and not isinstance(value, str):
        raise TypeError(f"{name} must be a string or None, got {describe(value)}")
    return value


def _instance(value, cls, name):
    if not isinstance(value, cls):
        raise TypeError(f"{name} must be a {cls.__module__}.{cls.__name__}, got {describe(value)}")
    return value


def _finish_shapes(ax, *, ylabel, title):
    """Common frame of the mode-shape plots: zero line, labels, legend."""
    ax.axhline(0.0, color="0.3", lw=0.8)
    ax.set_xlabel("x / L")
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.legend(fontsize="small")
    return ax
