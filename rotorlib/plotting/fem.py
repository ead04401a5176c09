"""Plots for the finite elements in space (book Chapter 2 and Section 5.2)."""

import numpy as np

from ._base import _axes, _finish_shapes

__all__ = ["beam_mode_shapes", "campbell_diagram", "rotating_beam_explorer"]


def beam_mode_shapes(modes, *, ax=None):
    """Plot the mode shapes of ``modes``, a :class:`~rotorlib.results.BeamModes`, against x/L."""
    ax = _axes(ax)
    for j in range(modes.shapes.shape[1]):
        label = f"mode {j + 1}: ω̄ = {modes.frequencies[j]:.4f}"
        if modes.speed > 0:
            label += f" ({modes.per_rev[j]:.3f}/rev)"
        ax.plot(modes.x, modes.shapes[:, j], label=label)
    return _finish_shapes(ax, ylabel="mode shape", title=f"λ = {modes.speed:g}")


def campbell_diagram(diagram, *, ax=None, harmonics=range(1, 11)):
    """Plot a :class:`~rotorlib.results.CampbellDiagram`: tracked frequencies, nP lines, crossings.

    Parameters
    ----------
    diagram : CampbellDiagram
    harmonics : iterable of int, optional
        The n of the nP lines drawn.
    """
    ax = _axes(ax)
    s = diagram.speeds
    top = float(np.max(diagram.frequencies)) * 1.05
    for n in harmonics:
        ax.plot(s, n * s, color="0.75", lw=0.9, zorder=1)
        end = min(s[-1], top / n)
        ax.annotate(f"{n}P", (end, n * end), fontsize="x-small", color="0.45", xytext=(2, 2),
                    textcoords="offset points")
    for j in range(diagram.frequencies.shape[1]):
        ax.plot(s, diagram.frequencies[:, j], lw=2, label=f"mode {j + 1}", zorder=2)
    cross = diagram.crossings(harmonics)
    if cross:
        _, _, xs, ys = zip(*cross, strict=True)
        ax.plot(xs, ys, "o", ms=5, mfc="white", mec="C3", zorder=3, label="crossings with nP")
    ax.set_xlim(s[0], s[-1])
    ax.set_ylim(0, top)
    ax.set_xlabel("rotor speed λ = Ω√(mL⁴/EI)")
    ax.set_ylabel("frequency ω̄ = ω√(mL⁴/EI)")
    ax.legend(fontsize="small", loc="upper left")
    return ax


def rotating_beam_explorer(fig, *, speed, root="clamped", n_elements=None, n_modes=4):
    """One frame of the rotating-beam explorer: the first mode shapes at one speed.

    With ``n_elements`` the beam is modelled with that many cubic elements (the
    book's), and each legend entry also gives the relative frequency error
    against the default high-order model.

    Parameters
    ----------
    speed : float
        λ.
    root : {"clamped", "hinged"}
    n_elements : int, optional
        Cubic elements (default: the accurate default model).
    n_modes : int, optional
    """
    from ..fem import RotatingBeam

    ax = fig.add_subplot()
    reference = RotatingBeam.uniform(root=root).modes(speed, n_modes)
    if n_elements is None:
        modes, title = reference, f"{root} root, λ = {speed:g} (default elements)"
    else:
        modes = RotatingBeam.uniform(root=root, n_elements=n_elements, order=3).modes(speed, n_modes)
        title = f"{root} root, λ = {speed:g}, {n_elements} cubic elements"
    beam_mode_shapes(modes, ax=ax)
    if n_elements is not None:
        errors = np.abs(modes.frequencies / np.where(reference.frequencies > 0, reference.frequencies, 1.0) - 1)
        for line, err in zip(ax.get_lines()[:n_modes], errors, strict=True):
            line.set_label(f"{line.get_label()}, error {err:.1e}")
    ax.set_ylim(-1.1, 1.1)
    ax.set_title(title, fontsize="medium")
    ax.legend(fontsize="x-small", loc="lower left")
    fig.subplots_adjust(left=0.08, right=0.98, bottom=0.15, top=0.9)
    return ax
