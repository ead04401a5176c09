"""Shared style and helpers of the plotting functions."""

__all__ = ["STYLE", "style"]

#: rcParams for plots that read well on a projector and in the HTML book.
STYLE = {
    "figure.figsize": (7.0, 4.0),
    "figure.dpi": 100,
    "savefig.dpi": 100,
    "font.size": 11,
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


def _axes(ax):
    if ax is None:
        import matplotlib.pyplot as plt

        _, ax = plt.subplots()
    return ax


def _finish_shapes(ax, *, ylabel, title):
    """Common frame of the mode-shape plots: zero line, labels, legend."""
    ax.axhline(0.0, color="0.3", lw=0.8)
    ax.set_xlabel("x / L")
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.legend(fontsize="small")
    return ax
