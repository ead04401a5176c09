"""Explorers for the notebooks: live sliders and pre-rendered scrubbers.

Two views of the same drawing function ``draw(fig, **params)`` (see the
``*_explorer`` functions of :mod:`rotorlib.plotting`):

* :func:`live` recomputes on every slider move; it needs a running kernel.
* :func:`scrubber` renders the figure once for each combination of a few
  parameter values and links sliders to the pictures in the browser (widget
  ``jslink``), so it keeps working in the static HTML book with no kernel and
  no network.

ipywidgets is imported here only.
"""

import base64
import io
import itertools
from html import escape

import numpy as np

__all__ = ["live", "scrubber"]

MAX_FRAMES = 200


def _check_draw(draw):
    if not callable(draw):
        raise TypeError(f"draw must be callable as draw(fig, **params), got {draw!r}")


def live(draw, *, figsize=(9.0, 3.6), **sliders):
    """Live sliders: ``draw(fig, **params)`` is re-run whenever a slider moves.

    Parameters
    ----------
    draw : callable
        ``draw(fig, **params)`` drawing into a matplotlib Figure.
    figsize : (float, float)
    **sliders
        ``name=(min, max, step)`` for a float slider, or a list of values.

    Returns
    -------
    ipywidgets.interactive
        Display it (it is the last expression of a cell). In the HTML book it
        has no kernel; pair it with a :func:`scrubber`.
    """
    import ipywidgets
    import matplotlib.pyplot as plt

    _check_draw(draw)
    if not sliders:
        raise ValueError("live needs at least one slider, e.g. damping_ratio=(0.0, 1.0, 0.01)")
    controls = {}
    for name, spec in sliders.items():
        if isinstance(spec, tuple) and len(spec) == 3:
            lo, hi, step = (float(s) for s in spec)
            if not lo < hi or step <= 0:
                raise ValueError(f"slider {name} must be (min, max, step) with min < max and step > 0, got {spec}")
            controls[name] = ipywidgets.FloatSlider(value=lo, min=lo, max=hi, step=step, description=name,
                                                    continuous_update=False, style={"description_width": "initial"})
        elif isinstance(spec, (list, np.ndarray)) and len(spec) > 0:
            controls[name] = ipywidgets.SelectionSlider(options=list(spec), description=name,
                                                        style={"description_width": "initial"})
        else:
            raise ValueError(f"slider {name} must be (min, max, step) or a non-empty list, got {spec!r}")

    def _redraw(**params):
        fig = plt.figure(figsize=figsize)
        draw(fig, **params)
        plt.show()

    return ipywidgets.interactive(_redraw, **controls)


def _png(draw, params, figsize, dpi):
    from matplotlib.figure import Figure

    fig = Figure(figsize=figsize)  # not pyplot: nothing is shown or kept alive
    draw(fig, **params)
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=dpi)
    return base64.b64encode(buf.getvalue()).decode("ascii")


def _label(value):
    return f"{value:.3g}" if isinstance(value, (float, np.floating)) else str(value)


def scrubber(draw, *, figsize=(9.0, 3.6), dpi=80, **values):
    """A pre-rendered explorer that works without a kernel.

    The figure is drawn for every combination of the given parameter values;
    one slider per parameter picks the picture on the browser side.

    Parameters
    ----------
    draw : callable
        ``draw(fig, **params)``.
    figsize : (float, float)
    dpi : int
        Resolution of the pictures (their size is stored in the notebook).
    **values
        ``name=[v1, v2, ...]``: the values each slider steps through. At most
        :data:`MAX_FRAMES` combinations in all.

    Returns
    -------
    ipywidgets.VBox
    """
    import ipywidgets

    _check_draw(draw)
    if not values:
        raise ValueError("scrubber needs at least one parameter, e.g. damping_ratio=[0.0, 0.1, 0.5]")
    for name, vals in values.items():
        if np.ndim(vals) != 1 or len(vals) == 0:
            raise ValueError(f"{name} must be a non-empty list of values, got {vals!r}")
    names = list(values)
    n_frames = int(np.prod([len(values[n]) for n in names]))
    if n_frames > MAX_FRAMES:
        raise ValueError(f"scrubber would render {n_frames} pictures (more than {MAX_FRAMES}); pass fewer values")

    pictures = {}
    for combo in itertools.product(*(range(len(values[n])) for n in names)):
        params = {n: values[n][i] for n, i in zip(names, combo, strict=False)}
        alt = escape(", ".join(f"{n} = {_label(v)}" for n, v in params.items()))
        pictures[combo] = ipywidgets.HTML(
            f'<img src="data:image/png;base64,{_png(draw, params, figsize, dpi)}" alt="{alt}" '
            'style="max-width:100%;height:auto">'
        )

    sliders = [
        ipywidgets.SelectionSlider(options=[(_label(v), i) for i, v in enumerate(values[n])], value=0,
                                   description=n, style={"description_width": "initial"},
                                   layout={"width": "420px"})
        for n in names
    ]

    def nest(level, prefix):
        if level == len(names):
            return pictures[prefix]
        stack = ipywidgets.Stack([nest(level + 1, (*prefix, i)) for i in range(len(values[names[level]]))],
                                 selected_index=0)
        ipywidgets.jslink((sliders[level], "index"), (stack, "selected_index"))
        return stack

    # No Play button: in the static page (html-manager 1.0.15) a linked Play
    # widget neither plays nor lets the slider links fire.
    return ipywidgets.VBox([*sliders, nest(0, ())])
