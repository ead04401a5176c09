"""Plots for the vibration chapters (book Sections 1.1-1.9)."""

import numpy as np

from .. import _validation as _v
from .._validation import describe
from ._base import PALETTE, _axes, _data, _finish_shapes, _instance, _text

__all__ = ["beam_modes", "frequency_response", "mode_components", "time_response"]

LINE_STYLES = ("-", "--", ":", "-.")  # one per round of the palette's colours

#: More curves than this in one mode-shape plot cannot be told apart.
MAX_CURVES = 50
#: Points along a beam in :func:`beam_modes` (a smooth curve needs a few hundred).
MAX_POINTS = 100_000


def time_response(t, responses, *, ax=None, xlabel="time t [s]", ylabel="displacement x", title=None):
    """Plot one or more time histories.

    Parameters
    ----------
    t : array_like, shape (n,)
        Times (or any abscissa).
    responses : dict of str -> array_like (n,), or one array_like (n,) or (n, k)
        The curves; the dictionary keys label them in a legend.
    ax : matplotlib Axes, optional
        Where to draw (default: a new figure).
    xlabel, ylabel, title : str, optional
        Axis labels and title.

    Returns
    -------
    matplotlib Axes
    """
    t = _data(t, "t")
    if isinstance(responses, dict):
        if not responses:
            raise ValueError("responses must hold at least one curve, got an empty dict")
        curves = {}
        for label, x in responses.items():
            if not isinstance(label, str):
                raise TypeError(f"responses must be labelled by strings, got the key {label!r}")
            curves[label] = _data(x, f"responses[{label!r}]", like=("t", t))
    else:
        x = _v.real_array(responses, "responses")
        if x.ndim not in (1, 2) or x.shape[0] != t.size:
            raise ValueError(f"responses must have shape ({t.size},) or ({t.size}, k) to match t, got {x.shape}")
        curves = {None: x}
    for name, value in (("xlabel", xlabel), ("ylabel", ylabel), ("title", title)):
        _text(value, name)
    ax = _axes(ax)
    for label, x in curves.items():
        ax.plot(t, x, label=label)
    ax.axhline(0.0, color="0.4", lw=0.8)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    if title:
        ax.set_title(title)
    if any(label is not None for label in curves):
        ax.legend()
    return ax


def _pair_of_axes(ax):
    from matplotlib.axes import Axes

    if ax is None:
        import matplotlib.pyplot as plt

        _, ax = plt.subplots(2, 1, sharex=True, figsize=(7.0, 6.0))
    if isinstance(ax, Axes) or len(np.shape(ax)) != 1 or np.size(ax) != 2 or not all(
            isinstance(a, Axes) for a in ax):
        raise TypeError(f"ax must be a pair of matplotlib Axes (amplification, phase) when phase is true, "
                        f"got {describe(ax)}")
    return ax[0], ax[1]


def frequency_response(result, *, ax=None, phase=True):
    """Draw D(β) for each damping ratio (Fig. 1.7) and, if ``phase``, φ(β) in degrees.

    Parameters
    ----------
    result : rotorlib.results.FrequencyResponse
        What to draw.
    ax : Axes or pair of Axes, optional
        One Axes, or (amplification, phase) Axes when ``phase`` is true (default: a new figure).
    phase : bool
        Draw the phase below the amplification.

    Returns
    -------
    Axes, or (Axes, Axes) when ``phase`` is true
    """
    from ..results import FrequencyResponse

    _instance(result, FrequencyResponse, "result")
    phase = _v.boolean(phase, "phase")
    ax_d, ax_p = _pair_of_axes(ax) if phase else (_axes(ax), None)
    beta = result.frequency_ratio
    for k, (zeta, d, phi) in enumerate(zip(result.damping_ratio, result.amplification, result.phase, strict=False)):
        # past the palette's colours the cycle starts again, so the line style tells the curves apart
        style = LINE_STYLES[(k // len(PALETTE)) % len(LINE_STYLES)]
        (line,) = ax_d.plot(beta, d, style, label=f"ζ = {zeta:g}")
        if ax_p is not None:
            ax_p.plot(beta, np.degrees(phi), style, color=line.get_color())
    finite = result.amplification[np.isfinite(result.amplification)]
    ax_d.set_ylim(0.0, min(float(finite.max()) * 1.05, 6.0) if finite.size else 6.0)
    ax_d.set_ylabel("amplification factor D")
    ax_d.legend(ncol=2, fontsize="small")
    if ax_p is None:
        ax_d.set_xlabel("frequency ratio β = ω/ω$_n$")
        return ax_d
    ax_p.set_ylabel("phase φ [deg]")
    ax_p.set_yticks([0, 45, 90, 135, 180])
    ax_p.set_xlabel("frequency ratio β = ω/ω$_n$")
    return ax_d, ax_p


def mode_components(result, *, ax=None, labels=None):
    """Grouped bars of mode shapes (one group per degree of freedom, one bar per mode).

    Parameters
    ----------
    result : rotorlib.results.ModalAnalysis
        The modes to draw.
    ax : matplotlib Axes, optional
        Where to draw (default: a new figure).
    labels : list of str, optional
        Names of the degrees of freedom, one per row of ``result.modes``.

    Returns
    -------
    matplotlib Axes
    """
    from ..results import ModalAnalysis

    _instance(result, ModalAnalysis, "result")
    modes = result.modes
    n_dof, n_modes = modes.shape
    if labels is not None and (isinstance(labels, str) or not all(isinstance(s, str) for s in np.ravel(labels))
                               or np.shape(labels) != (n_dof,)):
        raise ValueError(f"labels must be a list of {n_dof} strings, one per degree of freedom, "
                         f"got {describe(labels)}")
    ax = _axes(ax)
    width = 0.8 / n_modes
    pos = np.arange(n_dof)
    for j in range(n_modes):
        ax.bar(pos + (j - (n_modes - 1) / 2) * width, modes[:, j], width,
               label=f"mode {j + 1}: ω = {result.frequencies[j]:.4g} rad/s")
    ax.axhline(0.0, color="0.3", lw=0.8)
    ax.set_xticks(pos, list(labels) if labels is not None else [f"x{i + 1}" for i in range(n_dof)])
    ax.set_ylabel("mass-normalized amplitude")
    ax.legend(fontsize="small")
    return ax


def beam_modes(boundary, n_modes=3, *, ax=None, length=1.0, points=401):
    """The first ``n_modes`` elastic mode shapes of a uniform beam (Figs. 1.10, 1.12, 1.14).

    Shapes are normalized to unit mean square (see :func:`rotorlib.beams.mode_shape`).

    Parameters
    ----------
    boundary : str
        One of :data:`rotorlib.beams.BOUNDARIES`.
    n_modes : int, optional
        Number of modes drawn, 1 to :data:`MAX_CURVES`.
    ax : matplotlib Axes, optional
        Where to draw (default: a new figure).
    length : float, optional
        L, positive.
    points : int, optional
        Points along the beam, 2 to :data:`MAX_POINTS`.

    Returns
    -------
    matplotlib Axes
    """
    from ..beams import characteristic_roots, mode_shape

    n_modes = _v.bounded_int(n_modes, "n_modes", 1, MAX_CURVES, why="more curves cannot be told apart")
    points = _v.bounded_int(points, "points", 2, MAX_POINTS)
    length = _v.positive(_v.finite_scalar(length, "length"), "length")
    roots = characteristic_roots(boundary, n_modes)
    x = np.linspace(0.0, length, points)
    shapes = [mode_shape(boundary, r, x, length=length) for r in range(1, n_modes + 1)]
    ax = _axes(ax)
    for r, phi in enumerate(shapes, start=1):
        ax.plot(x / length, phi, label=f"mode {r}, βL = {roots[r - 1]:.4f}")
    return _finish_shapes(ax, ylabel="φ(x)", title=f"{boundary} beam")
