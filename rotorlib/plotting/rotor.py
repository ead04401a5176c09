"""Plots for the elastic rotor (book Chapter 5 and beyond): the blade's response in forward flight, its loads."""

import numpy as np

from ._base import _axes, _instance, _signed

__all__ = ["rotor_loads", "tip_response"]


def tip_response(result, *, ax=None, label=None):
    """Plot the tip deflection w(R, ψ)/R of a forward-flight response over one revolution.

    The element polynomials are drawn as a curve against ψ in degrees, the node values as dots.

    Parameters
    ----------
    result : ForwardFlightResponse
        From :func:`rotorlib.rotor.forward_flight_response`.
    ax : matplotlib Axes, optional
        The Axes to draw on; a new figure's Axes when None.
    label : str, optional
        Legend label (default: μ and the inflow model).

    Returns
    -------
    matplotlib Axes
    """
    from ..rotor import ForwardFlightResponse
    from ._base import _text

    _instance(result, ForwardFlightResponse, "result")
    label = (f"μ = {result.case.advance_ratio:g}, {result.inflow_model} inflow" if label is None
             else _text(label, "label"))
    ax = _axes(ax)
    fine = np.linspace(0.0, 2 * np.pi, 361)
    line, = ax.plot(np.degrees(fine), result.evaluate(fine), lw=1.5, label=label)
    ax.plot(np.degrees(result.psi), result.tip_deflection, ".", color=line.get_color(), ms=4)
    ax.set_xticks(range(0, 361, 90))
    ax.set_xlim(0, 360)
    ax.set_xlabel("azimuth ψ (deg)")
    ax.set_ylabel("tip deflection w(R)/R")
    ax.set_title("tip response over one revolution")
    ax.legend(fontsize="small")
    return ax


_LOAD_LABELS = {"shear": "root vertical shear S / m₀Ω²R²", "moment": "root flap moment M / m₀Ω²R³",
                "vertical_force": "hub vertical force F_z / m₀Ω²R²", "roll_moment": "hub roll moment M_x / m₀Ω²R³",
                "pitch_moment": "hub pitch moment M_y / m₀Ω²R³"}


def rotor_loads(loads, *, ax=None, n_harmonics=12):
    """Plot loads over one revolution (left, each quantity's variation about its mean) and the bar chart of their
    harmonic amplitudes (right, log scale; multiples of the blade number marked).

    Parameters
    ----------
    loads : RotorLoads
        From :func:`rotorlib.rotor.root_loads` or :func:`rotorlib.rotor.hub_loads`.
    ax : pair of matplotlib Axes, optional
        The two Axes to draw on; a new figure's when None.
    n_harmonics : int, optional
        Harmonics shown in the bar chart, 1 to 64.

    Returns
    -------
    (Axes, Axes)
    """
    from .. import _validation as _v
    from ..rotor import RotorLoads
    from ._base import _pair

    _instance(loads, RotorLoads, "loads")
    n_h = _v.bounded_int(n_harmonics, "n_harmonics", 1, min(64, loads.harmonics.shape[0] - 1))
    left, right = _pair(ax)
    k = np.arange(n_h + 1)
    width = 0.8 / len(loads.names)
    for j, name in enumerate(loads.names):
        values = loads.values[:, j]
        line, = left.plot(np.degrees(loads.psi), values - values.mean(), lw=1.4,
                          label=f"{_LOAD_LABELS.get(name, name)} (mean {_signed(values.mean())})")
        amp = np.maximum(np.abs(loads.harmonics[: n_h + 1, j]), 1e-20)
        right.bar(k + (j - (len(loads.names) - 1) / 2) * width, amp, width=width, color=line.get_color(),
                  label=name.replace("_", " "))
    if loads.n_blades > 1:
        for p in range(0, n_h + 1, loads.n_blades):
            right.axvline(p, color="0.8", lw=3, zorder=0)
    left.set_xticks(range(0, 361, 90))
    left.set_xlim(0, 360)
    left.set_xlabel("azimuth ψ (deg)")
    left.set_ylabel("variation about the mean")
    left.set_title("one blade's root loads" if loads.n_blades == 1 else f"hub loads, {loads.n_blades} blades")
    left.legend(fontsize="small")
    right.set_yscale("log")
    right.set_ylim(1e-12, None)
    right.set_xticks(k)
    right.set_xlabel("harmonic (per rev)")
    right.set_ylabel("amplitude")
    right.set_title("harmonic content" + (f" (grey: multiples of {loads.n_blades}/rev)"
                                          if loads.n_blades > 1 else ""))
    # an opaque box: the grey lines at multiples of the blade number must not run through the text
    right.legend(fontsize="small", frameon=True, facecolor="white", edgecolor="none", framealpha=1.0)
    return left, right
