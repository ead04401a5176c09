"""Whole-figure frames of the notebook explorers: they draw what :mod:`rotorlib.widgets` computed.

Each ``*_frame(fig, ...)`` takes a matplotlib Figure and data already
computed (arrays, result objects), draws one frame into the figure and returns
its Axes. Nothing here solves anything; the explorers of
:mod:`rotorlib.widgets` compute with rotorlib and call these.
"""

import numpy as np

from .. import _validation as _v
from .._validation import describe
from ._base import _data, _figure, _instance, _text
from .aero import disk_map
from .fem import beam_mode_shapes
from .vibration import mode_components

__all__ = [
    "beam_mode_frame",
    "flap_frame",
    "floquet_exponent_frame",
    "floquet_response_frame",
    "forced_vibration_frame",
    "forward_flight_frame",
    "free_vibration_frame",
    "hover_stability_frame",
    "inflow_frame",
    "rotating_beam_frame",
    "time_element_frame",
    "transition_matrix_frame",
    "two_dof_frame",
]


def _pair(value, name):
    pair = _v.as_float_array(value, name)
    if pair.shape != (2,) or not pair[0] < pair[1]:
        raise ValueError(f"{name} must be a pair (low, high) with low < high, got {value!r}")
    return pair


def free_vibration_frame(fig, t, x, *, envelope=None, ylim=None, title=None):
    """x(t) of a free vibration, with its decay envelope ±A e^{-ζω_n t} when given.

    Parameters
    ----------
    fig : matplotlib Figure
        Drawn into (one Axes is added).
    t : array_like, shape (n,)
        Times in s.
    x : array_like, shape (n,)
        The displacement.
    envelope : array_like, shape (n,), optional
        The positive envelope; it is drawn as ±envelope.
    ylim : (float, float), optional
        Limits of the displacement axis (default: from the data).
    title : str, optional
        Axes title.

    Returns
    -------
    matplotlib Axes
    """
    fig = _figure(fig)
    t = _data(t, "t")
    x = _data(x, "x", like=("t", t))
    env = None if envelope is None else _data(envelope, "envelope", like=("t", t))
    ylim = None if ylim is None else _pair(ylim, "ylim")
    _text(title, "title")
    ax = fig.add_subplot()
    ax.plot(t, x, label="x(t)")
    if env is not None:
        ax.plot(t, env, "--", color="0.5", lw=1, label="envelope $\\pm Ae^{-\\zeta\\omega_n t}$")
        ax.plot(t, -env, "--", color="0.5", lw=1)
    ax.axhline(0.0, color="0.4", lw=0.8)
    if ylim is not None:
        ax.set_ylim(*ylim)
    ax.set_xlabel("time t [s]")
    ax.set_ylabel("x")
    if title:
        ax.set_title(title)
    ax.legend(loc="upper right", fontsize="small")
    fig.subplots_adjust(left=0.1, right=0.97, bottom=0.16, top=0.9)
    return ax


def forced_vibration_frame(fig, beta, amplification, t, x, *, frequency_ratio, damping_ratio, steady_amplitude,
                           phase):
    """D(β) with the operating point marked (left) and the response from rest against ±D (right).

    Parameters
    ----------
    fig : matplotlib Figure
        Drawn into (two Axes are added).
    beta : array_like, shape (n,)
        Frequency ratios of the D(β) curve.
    amplification : array_like, shape (n,)
        D at ``beta`` (infinities, at undamped resonance, are drawn as gaps).
        Every other array here must be finite.
    t : array_like, shape (m,)
        Times, in natural periods.
    x : array_like, shape (m,)
        Response over the static deflection.
    frequency_ratio, damping_ratio : float
        β ≥ 0 and ζ ≥ 0 of the operating point (marked, and named in the titles).
    steady_amplitude : float
        D at the operating point (may be infinite).
    phase : float
        Phase lag φ at the operating point, rad, in [0, π].

    Returns
    -------
    (Axes, Axes)
    """
    fig = _figure(fig)
    beta = _data(beta, "beta")
    d_curve = _data(amplification, "amplification", like=("beta", beta), finite=False)
    t = _data(t, "t")
    x = _data(x, "x", like=("t", t))
    b_here = _v.nonnegative(_v.finite_scalar(frequency_ratio, "frequency_ratio"), "frequency_ratio")
    z_here = _v.nonnegative(_v.finite_scalar(damping_ratio, "damping_ratio"), "damping_ratio")
    phi = _v.bounded(phase, "phase", 0.0, np.pi, unit=" rad")
    if isinstance(steady_amplitude, bool) or isinstance(steady_amplitude, (str, bytes)) or np.ndim(steady_amplitude):
        raise TypeError(f"steady_amplitude must be a real scalar, got {describe(steady_amplitude)}")
    d_here = float(_v.real_array(steady_amplitude, "steady_amplitude"))
    if np.isnan(d_here) or d_here < 0:
        raise ValueError(f"steady_amplitude must be non-negative (inf at undamped resonance), got {d_here!r}")
    ax_d, ax_t = fig.subplots(1, 2, gridspec_kw={"width_ratios": [1, 1.4]})
    ax_d.plot(beta, d_curve)
    ax_d.plot([b_here], [min(d_here, 9.5)], "o", color="C3")
    ax_d.set_ylim(0.0, 10.0)
    ax_d.set_xlabel("β = ω/ω$_n$")
    ax_d.set_ylabel("D")
    ax_d.set_title(f"D = {d_here:.3g},  φ = {np.degrees(phi):.0f}°", fontsize="medium")
    ax_t.plot(t, x, label="x(t) from rest")
    if np.isfinite(d_here):
        ax_t.axhline(d_here, ls="--", color="C3", lw=1, label="steady amplitude ±D")
        ax_t.axhline(-d_here, ls="--", color="C3", lw=1)
    lim = max(1.2 * float(np.max(np.abs(x))), 1.5)
    if np.isfinite(2.5 * lim):
        ax_t.set_ylim(-lim, 1.45 * lim)  # headroom for the legend
    ax_t.set_xlabel("time t [periods of ω$_n$]")
    ax_t.set_ylabel("x / x$_s$")
    ax_t.set_title(f"ζ = {z_here:.2f}, β = {b_here:.2f}", fontsize="medium")
    ax_t.legend(loc="upper left", ncol=2, fontsize="small")
    fig.subplots_adjust(left=0.07, right=0.98, bottom=0.15, top=0.9, wspace=0.22)  # cheaper than tight_layout
    return ax_d, ax_t


def two_dof_frame(fig, modal, frequencies, amplitudes, *, anti_resonance=None, title=None):
    """Mode shapes (left) and steady amplitude of each mass against frequency (right, log scale).

    Parameters
    ----------
    fig : matplotlib Figure
        Drawn into (two Axes are added).
    modal : rotorlib.results.ModalAnalysis
        The two modes; their natural frequencies are marked on the right.
    frequencies : array_like, shape (n,)
        Forcing frequencies.
    amplitudes : array_like, shape (n, 2)
        ``|X1|`` and ``|X2|`` at ``frequencies``.
    anti_resonance : float, optional
        A frequency to mark (where the forced mass stands still).
    title : str, optional
        Title of the right Axes.

    Returns
    -------
    (Axes, Axes)
    """
    from ..results import ModalAnalysis

    fig = _figure(fig)
    _instance(modal, ModalAnalysis, "modal")
    w = _data(frequencies, "frequencies")
    amp = _data(amplitudes, "amplitudes", ndim=2, like=("frequencies", w))
    if amp.shape[1] != 2:
        raise ValueError(f"amplitudes must have shape ({w.size}, 2), one column per mass, got {amp.shape}")
    w_anti = None if anti_resonance is None else _v.finite_scalar(anti_resonance, "anti_resonance")
    _text(title, "title")
    ax_m, ax_f = fig.subplots(1, 2, gridspec_kw={"width_ratios": [1, 2]})
    mode_components(modal, ax=ax_m, labels=["m1", "m2"])
    ax_m.legend(fontsize="small")
    ax_f.semilogy(w, amp[:, 0], label="|X1|, mass 1 (forced)")
    ax_f.semilogy(w, amp[:, 1], label="|X2|, mass 2")
    for wn in modal.frequencies:
        ax_f.axvline(wn, color="0.5", ls=":", lw=1)
    if w_anti is not None:
        ax_f.axvline(w_anti, color="C0", ls="--", lw=1, label=f"anti-resonance √(k2/m2) = {w_anti:.3g}")
    ax_f.set_ylim(1e-3, 1e3)
    ax_f.set_xlabel("ω / √(k1/m1)")
    ax_f.set_ylabel("amplitude / (P1/k1)")
    if title:
        ax_f.set_title(title, fontsize="medium")
    ax_f.legend(loc="upper right", fontsize="small")
    fig.subplots_adjust(left=0.07, right=0.98, bottom=0.15, top=0.9, wspace=0.25)
    return ax_m, ax_f


def beam_mode_frame(fig, x, shape, curvature, *, nodes=(), title=None):
    """One beam mode: its shape, its scaled curvature (the bending moment) and its interior nodes.

    Parameters
    ----------
    fig : matplotlib Figure
        Drawn into (one Axes is added).
    x : array_like, shape (n,)
        Positions over the length, x/L.
    shape : array_like, shape (n,)
        φ(x).
    curvature : array_like, shape (n,)
        φ''(x)/β², drawn dashed.
    nodes : array_like, optional
        x/L of the interior nodes, marked on the axis.
    title : str, optional
        Axes title.

    Returns
    -------
    matplotlib Axes
    """
    fig = _figure(fig)
    x = _data(x, "x")
    phi = _data(shape, "shape", like=("x", x))
    kappa = _data(curvature, "curvature", like=("x", x))
    nodes = _v.real_array(nodes, "nodes")
    if nodes.ndim != 1:
        raise ValueError(f"nodes must be a 1-D array of positions, got shape {nodes.shape}")
    _text(title, "title")
    ax = fig.add_subplot()
    ax.plot(x, phi, label="φ(x)")
    ax.plot(x, kappa, "--", lw=1.2, label="φ''(x) / β²  (bending moment)")
    ax.plot(nodes, np.zeros(nodes.size), "o", color="C3", label=f"{nodes.size} interior nodes")
    ax.axhline(0.0, color="0.3", lw=0.8)
    ax.set_ylim(-2.6, 3.2)
    ax.set_xlabel("x / L")
    if title:
        ax.set_title(title, fontsize="medium")
    ax.legend(loc="upper left", ncol=3, fontsize="small")
    fig.subplots_adjust(left=0.07, right=0.98, bottom=0.15, top=0.9)
    return ax


def rotating_beam_frame(fig, modes, *, errors=None, title=None):
    """The mode shapes of a rotating beam at one speed, each labelled with its frequency (and error).

    Parameters
    ----------
    fig : matplotlib Figure
        Drawn into (one Axes is added).
    modes : rotorlib.results.BeamModes
        What to draw.
    errors : array_like, shape (n_modes,), optional
        A relative frequency error per mode, added to the legend.
    title : str, optional
        Axes title.

    Returns
    -------
    matplotlib Axes
    """
    from ..results import BeamModes

    fig = _figure(fig)
    _instance(modes, BeamModes, "modes")
    n_modes = modes.shapes.shape[1]
    errors = None if errors is None else _data(errors, "errors")
    if errors is not None and errors.shape != (n_modes,):
        raise ValueError(f"errors must have one entry per mode ({n_modes}), got shape {errors.shape}")
    _text(title, "title")
    ax = fig.add_subplot()
    beam_mode_shapes(modes, ax=ax)
    if errors is not None:
        for line, err in zip(ax.get_lines()[:n_modes], errors, strict=True):
            line.set_label(f"{line.get_label()}, error {err:.1e}")
    ax.set_ylim(-1.1, 1.1)
    if title:
        ax.set_title(title, fontsize="medium")
    ax.legend(fontsize="small", loc="lower left")
    fig.subplots_adjust(left=0.08, right=0.98, bottom=0.15, top=0.9)
    return ax


def inflow_frame(fig, inflow, *, title=None):
    """λ(r, ψ) of a linear inflow over the disk, on the fixed colour scale of the inflow explorer.

    Parameters
    ----------
    fig : matplotlib Figure
        Drawn into (one polar Axes is added).
    inflow : rotorlib.results.LinearInflow
        What to draw.
    title : str, optional
        Axes title.

    Returns
    -------
    matplotlib Axes (polar)
    """
    from ..results import LinearInflow

    fig = _figure(fig)
    _instance(inflow, LinearInflow, "inflow")
    _text(title, "title")
    ax = fig.add_subplot(projection="polar")
    return disk_map(inflow, ax=ax, label="λ", levels=np.linspace(-0.02, 0.12, 29), title=title)


def flap_frame(fig, psi, flap, harmonics, *, title=None):
    """β(ψ) over one revolution (left) and bars of its first harmonics (right), in degrees.

    Parameters
    ----------
    fig : matplotlib Figure
        Drawn into (two Axes are added).
    psi : array_like, shape (n,)
        Azimuth, rad.
    flap : array_like, shape (n,)
        β(ψ), rad.
    harmonics : dict of str -> float
        Bar label -> coefficient in rad (e.g. ``{"β0": ..., "β1c": ...}``).
    title : str, optional
        Title of the left Axes.

    Returns
    -------
    (Axes, Axes)
    """
    fig = _figure(fig)
    psi = _data(psi, "psi")
    flap = _data(flap, "flap", like=("psi", psi))
    if not isinstance(harmonics, dict) or not harmonics or not all(isinstance(k, str) for k in harmonics):
        raise TypeError(f"harmonics must be a non-empty dict of label -> coefficient, got {describe(harmonics)}")
    values = np.degrees([_v.finite_scalar(v, f"harmonics[{k!r}]") for k, v in harmonics.items()])
    _text(title, "title")
    ax_t, ax_h = fig.subplots(1, 2, gridspec_kw={"width_ratios": [2, 1]})
    ax_t.plot(np.degrees(psi), np.degrees(flap))
    ax_t.set_xticks([0, 90, 180, 270, 360])
    ax_t.set_ylim(-12, 12)
    ax_t.set_xlabel("azimuth ψ [deg]")
    ax_t.set_ylabel("flap angle β [deg]")
    if title:
        ax_t.set_title(title, fontsize="medium")
    ax_h.bar(list(harmonics), values, color=[f"C{i % 10}" for i in range(values.size)])
    ax_h.set_ylim(-12, 12)
    ax_h.axhline(0, color="0.3", lw=0.8)
    ax_h.set_ylabel("deg")
    fig.subplots_adjust(left=0.08, right=0.98, bottom=0.15, top=0.9, wspace=0.3)
    return ax_t, ax_h


def time_element_frame(fig, psi, exact, approximate, node_times, node_values, *, title=None):
    """A time-element solution against the exact one over one period (left) and its error (right, log scale).

    Parameters
    ----------
    fig : matplotlib Figure
        Drawn into (two Axes are added).
    psi : array_like, shape (n,)
        Times ψ (rad) of the curves.
    exact, approximate : array_like, shape (n,)
        The exact solution and the time-element one at ``psi``; ``approximate`` None when the solver refused
        (only the exact curve is drawn, and the error panel says so).
    node_times, node_values : array_like, shape (m,)
        The element nodes and the solution there (drawn as dots); ignored when ``approximate`` is None.
    title : str, optional
        Title of the left Axes.

    Returns
    -------
    (Axes, Axes)
    """
    fig = _figure(fig)
    psi = _data(psi, "psi")
    exact = _data(exact, "exact", like=("psi", psi))
    if approximate is not None:
        approximate = _data(approximate, "approximate", like=("psi", psi))
        node_times = _data(node_times, "node_times")
        node_values = _data(node_values, "node_values", like=("node_times", node_times))
    _text(title, "title")
    ax_u, ax_e = fig.subplots(1, 2, gridspec_kw={"width_ratios": [3, 2]})
    ax_u.plot(psi, exact, color="0.6", lw=4, label="exact")
    if approximate is not None:
        ax_u.plot(psi, approximate, "C0", lw=1.2, label="time elements")
        ax_u.plot(node_times, node_values, "C0o", ms=3)
    ax_u.set_ylim(-1.2, 1.2)
    ax_u.set_xlabel("ψ [rad]")
    ax_u.set_ylabel("u")
    ax_u.legend(fontsize="small", loc="upper right")
    if title:
        ax_u.set_title(title, fontsize="medium")
    if approximate is not None:
        ax_e.semilogy(psi, np.maximum(np.abs(approximate - exact), 1e-17), "C3", lw=1)
    else:
        ax_e.set_yscale("log")
        ax_e.set_xlim(psi[0], psi[-1])
        ax_e.text(0.5, 0.5, "no answer:\nthe elements cannot\nfollow the response", transform=ax_e.transAxes,
                  ha="center", va="center", fontsize="small")
    ax_e.set_ylim(1e-16, 10)
    ax_e.set_xlabel("ψ [rad]")
    ax_e.set_ylabel("|error|")
    fig.subplots_adjust(left=0.08, right=0.98, bottom=0.15, top=0.9, wspace=0.3)
    return ax_u, ax_e


def _multipliers(value, name):
    """Floquet multipliers: a non-empty 1-D array of finite complex numbers, refused by name otherwise."""
    return _complex_data(value, name)


#: Widest view of the multiplier plane (in |Λ|); multipliers beyond are drawn at its edge, their modulus written.
MULTIPLIER_VIEW = 3.0


def _unit_circle(ax, *sets, reach=None):
    """The unit circle and axes, limits wide enough for the multipliers of ``sets`` up to MULTIPLIER_VIEW.

    ``reach`` fixes the half-width of the view instead (frames of one explorer that should not jump).
    """
    s = np.linspace(0.0, 2.0 * np.pi, 241)
    ax.plot(np.cos(s), np.sin(s), color="0.5", lw=0.8)
    ax.axhline(0.0, color="0.7", lw=0.6)
    ax.axvline(0.0, color="0.7", lw=0.6)
    if reach is None:
        reach = min(MULTIPLIER_VIEW, max(1.3, 1.1 * max(float(np.max(np.abs(m))) for m in sets)))
    ax.set_xlim(-reach, reach)
    ax.set_ylim(-reach, reach)
    ax.set_aspect("equal", adjustable="box")
    ax.set_xlabel("Re Λ")
    ax.set_ylabel("Im Λ")
    return reach


def _pinned(multipliers, reach):
    """Which multipliers lie beyond the view, and where they are drawn (at its edge, same direction)."""
    far = np.abs(multipliers) > 0.92 * reach
    shown = np.where(far, 0.92 * reach * multipliers / np.where(far, np.abs(multipliers), 1.0), multipliers)
    return far, shown


def _label_pinned(ax, reach, named_sets):
    """One label per cluster of off-scale multipliers pinned close together at the edge of the view.

    ``named_sets`` is a sequence of (name or None, multipliers); a cluster's label lists the moduli of every
    set in it ("pieces ``|Λ|`` = 4.25, accurate 4.16"), so pinned markers on top of each other get one legible
    label instead of several printed over each other.
    """
    points = []
    for name, multipliers in named_sets:
        far, shown = _pinned(multipliers, reach)
        points += [(p, name, abs(v)) for p, v in zip(shown[far], multipliers[far], strict=True)]
    clusters = []
    for point in points:
        for cluster in clusters:
            if abs(cluster[0][0] - point[0]) < 0.15 * reach:
                cluster.append(point)
                break
        else:
            clusters.append([point])
    for cluster in clusters:
        parts, names = [], []
        for _, name, _ in cluster:
            if name not in names:
                names.append(name)
        for i, name in enumerate(names):
            moduli = ", ".join(f"{m:.3g}" for _, n, m in cluster if n == name)
            head = "|Λ| = " if i == 0 else ""
            parts.append(f"{name + ' ' if name else ''}{head}{moduli}")
        anchor = cluster[0][0]
        # Labels lie inside the view, towards the centre: below a point on or above the real axis, above one
        # below it; a point at the left or right edge gets a label that starts or ends there.
        ha = "left" if anchor.real < -0.5 * reach else "right" if anchor.real > 0.5 * reach else "center"
        dx = 4 if ha == "left" else -4 if ha == "right" else 0
        ax.annotate(", ".join(parts), (anchor.real, anchor.imag), fontsize="small", ha=ha,
                    va="top" if anchor.imag >= 0 else "bottom", textcoords="offset points",
                    xytext=(dx, -9 if anchor.imag >= 0 else 9))


def _draw_multipliers(ax, multipliers, reach, marker, *, labels=True, **style):
    """Multipliers as markers; those beyond the view at its edge (same direction), labelled with ``|Λ|``.

    ``labels=False`` leaves the labels to :func:`_label_pinned` (several sets drawn in one view).
    """
    multipliers = np.asarray(multipliers, dtype=complex)
    _, shown = _pinned(multipliers, reach)
    line, = ax.plot(shown.real, shown.imag, marker, linestyle="none", **style)
    if labels:
        _label_pinned(ax, reach, [(None, multipliers)])
    return line


def transition_matrix_frame(fig, t, entry, edges, averages, multipliers, reference, *, title=None):
    """A periodic entry of A(t) with its piecewise-constant replacement (left), and multipliers (right).

    The book's transition matrix (Eqs 4.23-4.28) replaces A on each piece by a constant; the left panel draws
    the entry and those constants as a staircase, the right panel the multipliers so obtained against
    reference ones, on the unit circle.

    Parameters
    ----------
    fig : matplotlib Figure
        Drawn into (two Axes are added).
    t : array_like, shape (n,)
        Times of the curve.
    entry : array_like, shape (n,)
        The entry of A(t) at ``t``.
    edges : array_like, shape (k + 1,)
        The ends of the k pieces.
    averages : array_like, shape (k,)
        The constant of each piece.
    multipliers : array_like of complex, shape (m,)
        Multipliers of the piecewise-constant product (crosses; beyond ``|Λ|`` = 3 drawn at the edge of the view
        and labelled with their modulus).
    reference : array_like of complex, shape (m,)
        Accurate multipliers (circles).
    title : str, optional
        Figure title.

    Returns
    -------
    (Axes, Axes)
    """
    fig = _figure(fig)
    t = _data(t, "t")
    entry = _data(entry, "entry", like=("t", t))
    edges = _data(edges, "edges")
    averages = _data(averages, "averages")
    if edges.size != averages.size + 1 or not np.all(np.diff(edges) > 0):
        raise ValueError(f"edges must be increasing, one more than averages ({averages.size}), "
                         f"got shape {edges.shape}")
    multipliers = _multipliers(multipliers, "multipliers")
    reference = _multipliers(reference, "reference")
    _text(title, "title")
    ax_a, ax_m = fig.subplots(1, 2, gridspec_kw={"width_ratios": [3, 2]})
    ax_a.plot(t, entry, color="0.6", lw=3, label="A(t) entry")
    ax_a.stairs(averages, edges, color="C0", lw=1.4, baseline=None, label="constant on each piece")
    ax_a.set_xlabel("t")
    ax_a.set_ylabel("entry of A")
    ax_a.legend(fontsize="small", loc="upper right")
    reach = _unit_circle(ax_m, multipliers, reference)
    _draw_multipliers(ax_m, reference, reach, "o", labels=False, mfc="none", ms=10, mew=1.5, color="0.3",
                      label="accurate")
    _draw_multipliers(ax_m, multipliers, reach, "x", labels=False, ms=8, mew=2, color="C3", label="pieces")
    _label_pinned(ax_m, reach, [("pieces", multipliers), ("accurate", reference)])
    ax_m.legend(fontsize="small", loc="upper right")
    if title:
        fig.suptitle(title, fontsize="medium")
    fig.subplots_adjust(left=0.08, right=0.98, bottom=0.15, top=0.88, wspace=0.3)
    return ax_a, ax_m


def floquet_response_frame(fig, multipliers, t, response, *, period, xlabel="t", ylabel="response", title=None,
                           reach=None, yscale="linear"):
    """Floquet multipliers on the unit circle (left) and a free response over several periods (right).

    Parameters
    ----------
    fig : matplotlib Figure
        Drawn into (two Axes are added).
    multipliers : array_like of complex, shape (m,)
        The multipliers (red when one lies outside the unit circle).
    t : array_like, shape (n,)
        Times of the response.
    response : array_like, shape (n,)
        The response at ``t``.
    period : float
        The period; its multiples are marked on the time axis.
    xlabel, ylabel : str, optional
        Labels of the response Axes.
    title : str, optional
        Figure title.
    reach : float, optional
        Fixed half-width of the multiplier view (so that the frames of an explorer do not jump); by default
        wide enough for the multipliers, at most 3. Multipliers beyond are drawn at its edge, labelled.
    yscale : {"linear", "symlog"}, optional
        Scale of the response axis; "symlog" (linear within ±1, logarithmic beyond) shows a growth by
        orders of magnitude as straight envelopes.

    Returns
    -------
    (Axes, Axes)
    """
    fig = _figure(fig)
    multipliers = _multipliers(multipliers, "multipliers")
    if reach is not None:
        reach = float(_v.positive(_v.finite_scalar(reach, "reach"), "reach"))
    if yscale not in ("linear", "symlog"):
        raise ValueError(f"yscale must be 'linear' or 'symlog', got {describe(yscale)}")
    t = _data(t, "t")
    response = _data(response, "response", like=("t", t))
    period = float(_v.positive(_v.finite_scalar(period, "period"), "period"))
    _text(xlabel, "xlabel")
    _text(ylabel, "ylabel")
    _text(title, "title")
    ax_m, ax_r = fig.subplots(1, 2, gridspec_kw={"width_ratios": [2, 3]})
    reach = _unit_circle(ax_m, multipliers, reach=reach)
    outside = np.abs(multipliers) > 1.0
    _draw_multipliers(ax_m, multipliers, reach, "x", ms=8, mew=2, color="C3" if outside.any() else "C0")
    span = t[-1] - t[0]
    if span > 0 and span / period <= 100:
        for k in np.arange(np.ceil(t[0] / period), np.floor(t[-1] / period) + 1):
            ax_r.axvline(k * period, color="0.85", lw=0.8)
    ax_r.plot(t, response, "C0", lw=1.2)
    ax_r.axhline(0.0, color="0.4", lw=0.8)
    if yscale == "symlog":
        ax_r.set_yscale("symlog", linthresh=1.0)
    ax_r.set_xlabel(xlabel)
    ax_r.set_ylabel(f"{ylabel or ''} (symlog)".strip() if yscale == "symlog" else ylabel)
    if title:
        fig.suptitle(title, fontsize="medium")
    fig.subplots_adjust(left=0.08, right=0.98, bottom=0.15, top=0.88, wspace=0.3)
    return ax_m, ax_r


def floquet_exponent_frame(fig, exponents, t, response, *, period, marks=None, band=None, xlim=(-1.2, 0.4),
                           ylim=(-0.6, 0.6), xlabel="t", ylabel="response", title=None):
    """Characteristic exponents in the complex plane (left) and a free response over several periods (right).

    The exponents s = ln(Λ)/T of Floquet multipliers Λ spread out what the unit circle crowds at its centre:
    a well-damped system has ``|Λ|`` = e^{T Re s} near zero, but Re s readable. The stability boundary Re s = 0
    is drawn; exponents beyond the fixed view are drawn at its edge and labelled with their real part.

    Parameters
    ----------
    fig : matplotlib Figure
        Drawn into (two Axes are added).
    exponents : array_like of complex, shape (m,)
        The characteristic exponents (crosses, red when one has Re s > 0).
    t : array_like, shape (n,)
        Times of the response.
    response : array_like, shape (n,)
        The response at ``t``.
    period : float
        The period; its multiples are marked on the time axis.
    marks : array_like of complex, optional
        Reference exponents (hollow circles), e.g. the roots of the constant-coefficient limit.
    band : float, optional
        Half-height π/T of the principal band of Im s, drawn as dotted lines when given.
    xlim, ylim : (float, float), optional
        The fixed view of the exponent plane.
    xlabel, ylabel : str, optional
        Labels of the response Axes.
    title : str, optional
        Figure title.

    Returns
    -------
    (Axes, Axes)
    """
    fig = _figure(fig)
    exponents = _multipliers(exponents, "exponents")
    marks = None if marks is None else _multipliers(marks, "marks")
    t = _data(t, "t")
    response = _data(response, "response", like=("t", t))
    period = float(_v.positive(_v.finite_scalar(period, "period"), "period"))
    if band is not None:
        band = float(_v.positive(_v.finite_scalar(band, "band"), "band"))
    xlim, ylim = _pair(xlim, "xlim"), _pair(ylim, "ylim")
    _text(xlabel, "xlabel")
    _text(ylabel, "ylabel")
    _text(title, "title")
    ax_s, ax_r = fig.subplots(1, 2, gridspec_kw={"width_ratios": [2, 3]})
    if xlim[1] > 0:
        ax_s.axvspan(0.0, xlim[1], color="#f4c7b8", lw=0, zorder=0)
    ax_s.axvline(0.0, color="C3", lw=1.0, label="Re s = 0 (stability boundary)")
    ax_s.axhline(0.0, color="0.7", lw=0.6)
    if band is not None:
        for y in (-band, band):
            ax_s.axhline(y, color="0.6", lw=0.8, ls=":")
    margin = 0.03 * (xlim[1] - xlim[0])
    lo, hi = xlim[0] + margin, xlim[1] - margin
    if marks is not None:
        ax_s.plot(np.clip(marks.real, lo, hi), marks.imag, "o", mfc="none", ms=10, mew=1.5, color="0.4",
                  label="hover roots")
    unstable = (exponents.real > 0).any()
    ax_s.plot(np.clip(exponents.real, lo, hi), exponents.imag, "x", ms=8, mew=2, color="C3" if unstable else "C0",
              label="exponents")
    for s in exponents[(exponents.real < lo) | (exponents.real > hi)]:
        edge = lo if s.real < lo else hi
        ax_s.annotate(f"Re s = {s.real:.3g}", (edge, s.imag), fontsize="small",
                      ha="left" if s.real < lo else "right", va="bottom", textcoords="offset points",
                      xytext=(4 if s.real < lo else -4, 5))
    ax_s.set_xlim(*xlim)
    ax_s.set_ylim(*ylim)
    ax_s.set_xlabel("Re s")
    ax_s.set_ylabel("Im s")
    ax_s.legend(fontsize="small", loc="lower left")
    span = t[-1] - t[0]
    if span > 0 and span / period <= 100:
        for k in np.arange(np.ceil(t[0] / period), np.floor(t[-1] / period) + 1):
            ax_r.axvline(k * period, color="0.85", lw=0.8)
    ax_r.plot(t, response, "C0", lw=1.2)
    ax_r.axhline(0.0, color="0.4", lw=0.8)
    ax_r.set_xlabel(xlabel)
    ax_r.set_ylabel(ylabel)
    if title:
        fig.suptitle(title, fontsize="medium")
    fig.subplots_adjust(left=0.08, right=0.98, bottom=0.15, top=0.88, wspace=0.3)
    return ax_s, ax_r


def _complex_data(value, name, *, ndim=1, rows=None):
    """Roots for a frame: a non-empty finite complex array of ``ndim`` dimensions (``rows`` rows), refused by name."""
    if isinstance(value, (str, bytes)) or value is None:
        raise TypeError(f"{name} must be an array of complex numbers, got {describe(value)}")
    try:
        array = np.asarray(value)
    except (TypeError, ValueError) as exc:
        raise TypeError(f"{name} must be an array of complex numbers, got {describe(value)}") from exc
    if array.dtype == bool or not np.issubdtype(array.dtype, np.number):
        raise TypeError(f"{name} must be an array of complex numbers, got {describe(value)} (dtype {array.dtype})")
    array = array.astype(complex)
    if array.ndim != ndim or array.size == 0:
        raise ValueError(f"{name} must be a non-empty {ndim}-D array, got shape {array.shape}")
    if rows is not None and array.shape[0] != rows[1]:
        raise ValueError(f"{name} must have one row per entry of {rows[0]} ({rows[1]}), got shape {array.shape}")
    if not np.isfinite(array).all():
        raise ValueError(f"{name} must be finite, got {describe(value)}")
    return array


def hover_stability_frame(fig, lock_numbers, loci, damping_ratios, roots, *, lock_number, rigid_loci=None,
                          rigid_damping=None, rigid_roots=None, xlim=(-2.2, 0.2), ylim=(-0.1, 1.4), zoom=None,
                          title=None):
    """Hover roots against the Lock number: the root plane (left) and each mode's damping ratio (right).

    Left, the loci of a γ sweep as faint lines, the roots at one γ as crosses and, when given, the rigid-blade
    equivalent (locus dashed, roots as open circles), in a fixed view (the lower half-plane mirrors the upper
    one); with ``zoom``, an inset in the plane's left half repeats its lowest strip (the first mode, squashed
    when the view holds the higher modes too) over the same real-axis view. Right, the damping ratio of each
    mode along the sweep, the rigid one dashed, the chosen γ marked.

    Parameters
    ----------
    fig : matplotlib Figure
        Drawn into (two Axes are added).
    lock_numbers : array_like, shape (m,)
        γ of the sweep.
    loci : array_like of complex, shape (m, k)
        The roots per rev along the sweep, one column per branch.
    damping_ratios : array_like, shape (m, n)
        ζ of each mode along the sweep, one column per mode.
    roots : array_like of complex, shape (p,)
        The roots per rev at ``lock_number`` (crosses).
    lock_number : float
        The chosen γ (a vertical line in the damping panel).
    rigid_loci : array_like of complex, shape (m, j), optional
        The rigid-blade roots along the sweep (dashed).
    rigid_damping : array_like, shape (m,), optional
        The rigid blade's damping ratio along the sweep (dashed).
    rigid_roots : array_like of complex, shape (q,), optional
        The rigid-blade roots at ``lock_number`` (open circles).
    xlim, ylim : (float, float), optional
        The fixed view of the root plane, per rev.
    zoom : (float, float), optional
        The Im s view of the inset, per rev, inside ``ylim``; None for no inset.
    title : str, optional
        Figure title.

    Returns
    -------
    (Axes, Axes)
        The root plane (its inset, if any, is in its ``child_axes``) and the damping panel.
    """
    fig = _figure(fig)
    gammas = _data(lock_numbers, "lock_numbers")
    m = ("lock_numbers", gammas.shape[0])
    loci = _complex_data(loci, "loci", ndim=2, rows=m)
    zeta = _data(damping_ratios, "damping_ratios", ndim=2, like=("lock_numbers", gammas))
    roots = _complex_data(roots, "roots")
    here = _v.finite_scalar(lock_number, "lock_number")
    rigid_loci = None if rigid_loci is None else _complex_data(rigid_loci, "rigid_loci", ndim=2, rows=m)
    rigid_zeta = None if rigid_damping is None else _data(rigid_damping, "rigid_damping", like=("lock_numbers", gammas))
    rigid_roots = None if rigid_roots is None else _complex_data(rigid_roots, "rigid_roots")
    xlim, ylim = _pair(xlim, "xlim"), _pair(ylim, "ylim")
    if zoom is not None:
        zoom = _pair(zoom, "zoom")
        if zoom[0] < ylim[0] or zoom[1] > ylim[1]:
            raise ValueError(f"zoom must lie inside ylim {tuple(ylim)!r} (the inset enlarges part of the view), "
                             f"got {tuple(zoom)!r}")
    _text(title, "title")
    ax_s, ax_z = fig.subplots(1, 2, gridspec_kw={"width_ratios": [1, 1]})

    def plane(ax, labels):
        ax.axhline(0.0, color="0.7", lw=0.6)
        ax.axvline(0.0, color="C3", lw=1.0)
        for j in range(loci.shape[1]):
            ax.plot(loci[:, j].real, loci[:, j].imag, color="C0", lw=1.2, alpha=0.45,
                    label=f"elastic, γ = {gammas.min():g}-{gammas.max():g}" if labels and j == 0 else None)
        if rigid_loci is not None:
            for j in range(rigid_loci.shape[1]):
                ax.plot(rigid_loci[:, j].real, rigid_loci[:, j].imag, "--", color="0.45", lw=1.0, alpha=0.7,
                        label="rigid equivalent" if labels and j == 0 else None)
        if rigid_roots is not None:
            ax.plot(rigid_roots.real, rigid_roots.imag, "o", mfc="none", ms=10, mew=1.5, color="0.35",
                    label=f"rigid at γ = {here:g}" if labels else None)
        ax.plot(roots.real, roots.imag, "x", ms=8, mew=2, color="C3" if (roots.real > 0).any() else "C0",
                label=f"elastic at γ = {here:g}" if labels else None)
        ax.set_xlim(*xlim)

    plane(ax_s, True)
    ax_s.set_ylim(*ylim)
    ax_s.set_xlabel("Re s [per rev]")
    ax_s.set_ylabel("Im s [per rev]")
    ax_s.legend(fontsize="small", loc="upper left")
    if zoom is not None:      # below the legend, left of the higher modes' loci (Re s > -1.1 in the default view)
        ax_in = ax_s.inset_axes([0.04, 0.13, 0.42, 0.5])
        plane(ax_in, False)
        ax_in.set_ylim(*zoom)
        ax_in.tick_params(labelsize="small", length=2, pad=1)
        ax_in.text(0.03, 0.95, "enlarged", transform=ax_in.transAxes, fontsize="small", va="top")
    for k in range(zeta.shape[1]):
        ax_z.plot(gammas, zeta[:, k], color=f"C{k % 10}", lw=1.5, label=f"mode {k + 1}")
    if rigid_zeta is not None:
        ax_z.plot(gammas, rigid_zeta, "--", color="0.4", lw=1.2, label="rigid, γ/16ν")
    ax_z.axvline(here, color="0.3", lw=0.8, ls=":")
    top = max(1.0, 1.05 * float(np.max(zeta)), 1.05 * float(np.max(rigid_zeta)) if rigid_zeta is not None else 0.0)
    ax_z.set_xlim(gammas.min(), gammas.max() if gammas.max() > gammas.min() else gammas.min() + 1.0)
    ax_z.set_ylim(min(0.0, float(np.min(zeta))), top)
    ax_z.set_xlabel("Lock number γ")
    ax_z.set_ylabel("damping ratio ζ")
    ax_z.legend(fontsize="small", loc="upper left")
    if title:
        fig.suptitle(title, fontsize="medium")
    fig.subplots_adjust(left=0.08, right=0.98, bottom=0.15, top=0.88, wspace=0.25)
    return ax_s, ax_z


def forward_flight_frame(fig, psi, tip, amplitudes, *, message=None, ylim=(-0.05, 0.15), amplitude_range=(1e-8, 1.0),
                         title=None):
    """The tip deflection over one revolution (left) and its harmonic amplitudes (right, log scale).

    With ``message`` (and no data) both panels keep their fixed views and the message is written across them:
    a frame for controls that have no solution.

    Parameters
    ----------
    fig : matplotlib Figure
        Drawn into (two Axes are added).
    psi : array_like, shape (n,) or None
        Azimuths ψ (rad) of the curve; None with ``message``.
    tip : array_like, shape (n,) or None
        The tip deflection w(R, ψ)/R at ``psi``; None with ``message``.
    amplitudes : array_like, shape (h + 1,) or None
        The amplitude of each harmonic 0, 1, ..., h per rev (the mean's magnitude first), each ≥ 0; None with
        ``message``.
    message : str, optional
        Drawn instead of the data.
    ylim : (float, float), optional
        The fixed view of the deflection axis.
    amplitude_range : (float, float), optional
        The fixed view of the amplitude axis (log scale), both positive.
    title : str, optional
        Figure title.

    Returns
    -------
    (Axes, Axes)
    """
    from matplotlib.ticker import NullFormatter

    fig = _figure(fig)
    if message is not None:
        _text(message, "message")
        for value, name in ((psi, "psi"), (tip, "tip"), (amplitudes, "amplitudes")):
            if value is not None:
                raise ValueError(f"{name} must be None when message is given (a frame shows data or a message)")
    else:
        psi = _data(psi, "psi")
        tip = _data(tip, "tip", like=("psi", psi))
        amplitudes = _v.nonnegative(_data(amplitudes, "amplitudes"), "amplitudes")
    ylim = _pair(ylim, "ylim")
    low, high = _pair(amplitude_range, "amplitude_range")
    if low <= 0:
        raise ValueError(f"amplitude_range must be positive (a log axis), got {amplitude_range!r}")
    _text(title, "title")
    ax_t, ax_h = fig.subplots(1, 2, gridspec_kw={"width_ratios": [3, 2]})
    ax_h.set_yscale("log")
    if message is None:
        ax_t.plot(np.degrees(psi), tip, color="C0", lw=1.5)
        n = np.arange(amplitudes.size)
        ax_h.bar(n, np.where(amplitudes > 0, amplitudes, np.nan), color=[f"C{k % 10}" for k in n], bottom=low)
        ax_h.set_xticks(n)
    else:
        for ax in (ax_t, ax_h):
            ax.text(0.5, 0.5, message, transform=ax.transAxes, ha="center", va="center", wrap=True,
                    fontsize="small", color="C3")
        ax_h.set_xticks(range(7))
    ax_t.set_xticks(range(0, 361, 90))
    ax_t.set_xlim(0, 360)
    ax_t.set_ylim(*ylim)
    ax_t.set_xlabel("azimuth ψ [deg]")
    ax_t.set_ylabel("tip deflection w(R, ψ)/R")
    ax_h.set_ylim(low, high)
    decades = np.arange(np.ceil(np.log10(low)), np.floor(np.log10(high)) + 1)
    step = max(1, int(np.ceil(decades.size / 6)))
    ax_h.set_yticks(10.0 ** decades[::step], labels=[f"1e{int(d)}" for d in decades[::step]])  # no mathtext: fast
    ax_h.yaxis.set_minor_formatter(NullFormatter())
    ax_h.set_xlabel("harmonic [per rev]")
    ax_h.set_ylabel("amplitude of w(R)/R")
    if title:
        fig.suptitle(title, fontsize="medium")
    fig.subplots_adjust(left=0.09, right=0.98, bottom=0.15, top=0.88, wspace=0.3)
    return ax_t, ax_h
