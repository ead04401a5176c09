"""Plots for the vibration chapters (book Sections 1.1-1.9)."""

import numpy as np

from ._base import _axes, _finish_shapes

__all__ = [
    "beam_mode_explorer",
    "beam_modes",
    "forced_vibration_explorer",
    "free_vibration_explorer",
    "frequency_response",
    "mode_components",
    "time_response",
    "two_dof_explorer",
]

def time_response(t, responses, *, ax=None, xlabel="time t [s]", ylabel="displacement x", title=None):
    """Plot one or more time histories.

    Parameters
    ----------
    t : array_like, shape (n,)
    responses : dict of label -> array_like (n,), or one array
    ax : matplotlib Axes, optional
    xlabel, ylabel, title : str, optional

    Returns
    -------
    matplotlib Axes
    """
    ax = _axes(ax)
    if not isinstance(responses, dict):
        responses = {None: responses}
    for label, x in responses.items():
        ax.plot(t, x, label=label)
    ax.axhline(0.0, color="0.4", lw=0.8)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    if title:
        ax.set_title(title)
    if any(label is not None for label in responses):
        ax.legend()
    return ax


def frequency_response(result, *, axes=None, phase=True):
    """Draw D(β) for each damping ratio (Fig. 1.7) and, if ``phase``, φ(β) in degrees.

    Parameters
    ----------
    result : rotorlib.results.FrequencyResponse
    axes : Axes or pair of Axes, optional
    phase : bool

    Returns
    -------
    Axes, or (Axes, Axes) when ``phase`` is true
    """
    if axes is None:
        import matplotlib.pyplot as plt

        if phase:
            _, axes = plt.subplots(2, 1, sharex=True, figsize=(7.0, 6.0))
        else:
            _, axes = plt.subplots()
    ax_d, ax_p = (axes[0], axes[1]) if phase else (axes, None)
    beta = result.frequency_ratio
    for zeta, d, phi in zip(result.damping_ratio, result.amplification, result.phase, strict=False):
        (line,) = ax_d.plot(beta, d, label=f"ζ = {zeta:g}")
        if ax_p is not None:
            ax_p.plot(beta, np.degrees(phi), color=line.get_color())
    finite = result.amplification[np.isfinite(result.amplification)]
    ax_d.set_ylim(0.0, min(float(finite.max()) * 1.05, 6.0))
    ax_d.set_ylabel("amplification factor D")
    ax_d.legend(ncol=2, fontsize="small")
    if ax_p is None:
        ax_d.set_xlabel("frequency ratio β = ω/ω$_n$")
        return ax_d
    ax_p.set_ylabel("phase φ [deg]")
    ax_p.set_yticks([0, 45, 90, 135, 180])
    ax_p.set_xlabel("frequency ratio β = ω/ω$_n$")
    return ax_d, ax_p


def free_vibration_explorer(fig, *, damping_ratio, natural_frequency=2 * np.pi, x0=1.0, v0=0.0, duration=3.0):
    """One frame of the free-vibration explorer: x(t) and its decay envelope.

    Draws into the matplotlib Figure ``fig`` (used by the live sliders and the
    pre-rendered scrubbers of :mod:`rotorlib.widgets`) and returns its Axes.

    Parameters
    ----------
    damping_ratio : float
    natural_frequency : float, optional
        rad/s (default 2π: one cycle per second).
    x0, v0 : float, optional
        Initial displacement and velocity.
    duration : float, optional
        Time span in s.
    """
    from ..vibration import damping_regime, free_response

    ax = fig.add_subplot()
    t = np.linspace(0.0, duration, 600)
    x = free_response(t, natural_frequency=natural_frequency, damping_ratio=damping_ratio, x0=x0, v0=v0)
    ax.plot(t, x, label="x(t)")
    if 0 < damping_ratio < 1:
        amp = np.hypot(x0, (v0 + damping_ratio * natural_frequency * x0)
                       / (natural_frequency * np.sqrt(1 - damping_ratio**2)))
        env = amp * np.exp(-damping_ratio * natural_frequency * t)
        ax.plot(t, env, "--", color="0.5", lw=1, label="envelope $\\pm Ae^{-\\zeta\\omega_n t}$")
        ax.plot(t, -env, "--", color="0.5", lw=1)
    ax.axhline(0.0, color="0.4", lw=0.8)
    ax.set_ylim(-1.1 * max(abs(x0), 1e-12) - 0.2 * abs(v0), 1.1 * max(abs(x0), 1e-12) + 0.2 * abs(v0))
    ax.set_xlabel("time t [s]")
    ax.set_ylabel("x")
    ax.set_title(f"ζ = {damping_ratio:.2f}: {damping_regime(damping_ratio)}")
    ax.legend(loc="upper right", fontsize="small")
    fig.subplots_adjust(left=0.1, right=0.97, bottom=0.16, top=0.9)
    return ax


def forced_vibration_explorer(fig, *, damping_ratio, frequency_ratio, beta_max=3.0, periods=12):
    """One frame of the forced-vibration explorer.

    Left: D(β) for the chosen ζ with the operating point marked. Right: the
    response from rest to a unit static deflection, x_s sin ωt with x_s = 1,
    against the steady-state amplitude ±D. Returns the two Axes.

    Parameters
    ----------
    damping_ratio, frequency_ratio : float
        ζ and β of the operating point.
    beta_max : float, optional
        Right end of the D(β) axis.
    periods : int, optional
        Natural periods shown in the time history.
    """
    from ..vibration import amplification_factor, forced_response, phase_angle

    ax_d, ax_t = fig.subplots(1, 2, gridspec_kw={"width_ratios": [1, 1.4]})
    beta = np.linspace(0.0, beta_max, 601)
    d_curve = amplification_factor(beta, damping_ratio)
    d_here = float(amplification_factor(frequency_ratio, damping_ratio))
    phi_here = float(phase_angle(frequency_ratio, damping_ratio))
    ax_d.plot(beta, d_curve)
    ax_d.plot([frequency_ratio], [min(d_here, 9.5)], "o", color="C3")
    ax_d.set_ylim(0.0, 10.0)
    ax_d.set_xlabel("β = ω/ω$_n$")
    ax_d.set_ylabel("D")
    ax_d.set_title(f"D = {d_here:.3g},  φ = {np.degrees(phi_here):.0f}°", fontsize="medium")

    wn = 2 * np.pi
    t_end = periods * 2 * np.pi / wn
    t = np.linspace(0.0, t_end, 1500)
    x = forced_response(t, natural_frequency=wn, stiffness=1.0, force_amplitude=1.0,
                        forcing_frequency=frequency_ratio * wn, damping_ratio=damping_ratio)
    ax_t.plot(t, x, label="x(t) from rest")
    if np.isfinite(d_here):
        ax_t.axhline(d_here, ls="--", color="C3", lw=1, label="steady amplitude ±D")
        ax_t.axhline(-d_here, ls="--", color="C3", lw=1)
    lim = max(1.2 * float(np.max(np.abs(x))), 1.5)
    ax_t.set_ylim(-lim, 1.45 * lim)  # headroom for the legend
    ax_t.set_xlabel("time t [periods of ω$_n$]")
    ax_t.set_ylabel("x / x$_s$")
    ax_t.set_title(f"ζ = {damping_ratio:.2f}, β = {frequency_ratio:.2f}", fontsize="medium")
    ax_t.legend(loc="upper left", ncol=2, fontsize="small")
    fig.subplots_adjust(left=0.07, right=0.98, bottom=0.15, top=0.9, wspace=0.22)  # cheaper than tight_layout
    return ax_d, ax_t


def mode_components(result, *, ax=None, labels=None):
    """Grouped bars of mode shapes (one group per degree of freedom, one bar per mode).

    Parameters
    ----------
    result : rotorlib.results.ModalAnalysis
    labels : list of str, optional
        Names of the degrees of freedom.
    """
    ax = _axes(ax)
    modes = result.modes
    n_dof, n_modes = modes.shape
    width = 0.8 / n_modes
    pos = np.arange(n_dof)
    for j in range(n_modes):
        ax.bar(pos + (j - (n_modes - 1) / 2) * width, modes[:, j], width,
               label=f"mode {j + 1}: ω = {result.frequencies[j]:.4g} rad/s")
    ax.axhline(0.0, color="0.3", lw=0.8)
    ax.set_xticks(pos, labels or [f"x{i + 1}" for i in range(n_dof)])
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
    length : float, optional
    points : int, optional
        Points along the beam.
    """
    from ..beams import characteristic_roots, mode_shape

    ax = _axes(ax)
    x = np.linspace(0.0, length, points)
    roots = characteristic_roots(boundary, n_modes)
    for r in range(1, n_modes + 1):
        ax.plot(x / length, mode_shape(boundary, r, x, length=length), label=f"mode {r}, βL = {roots[r - 1]:.4f}")
    return _finish_shapes(ax, ylabel="φ(x)", title=f"{boundary} beam")


def beam_mode_explorer(fig, *, boundary, mode):
    """One frame of the beam-mode explorer: shape, nodes and curvature of one mode.

    Parameters
    ----------
    boundary : str
        One of :data:`rotorlib.beams.BOUNDARIES`.
    mode : int
        Elastic mode number, from 1.
    """
    from ..beams import characteristic_roots, mode_shape

    ax = fig.add_subplot()
    x = np.linspace(0.0, 1.0, 801)
    phi = mode_shape(boundary, mode, x, length=1.0)
    curvature = mode_shape(boundary, mode, x, length=1.0, derivative=2)
    lam = characteristic_roots(boundary, mode)[-1]
    ax.plot(x, phi, label="φ(x)")
    ax.plot(x, curvature / lam**2, "--", lw=1.2, label="φ''(x) / β²  (bending moment)")
    inner = np.flatnonzero(np.sign(phi[1:-2]) != np.sign(phi[2:-1])) + 1
    ax.plot(x[inner], np.zeros(inner.size), "o", color="C3", label=f"{inner.size} interior nodes")
    ax.axhline(0.0, color="0.3", lw=0.8)
    ax.set_ylim(-2.6, 3.2)
    ax.set_xlabel("x / L")
    ax.set_title(f"{boundary}, mode {mode}: βL = {lam:.6f}, ω = {lam**2:.4g} √(EI/mL⁴)", fontsize="medium")
    ax.legend(loc="upper left", ncol=3, fontsize="small")
    fig.subplots_adjust(left=0.07, right=0.98, bottom=0.15, top=0.9)
    return ax


def two_dof_explorer(fig, *, mass_ratio, stiffness_ratio, points=1500):
    """One frame of the two-DOF explorer (Fig. 1.8 system forced at mass 1).

    Masses m1 = 1, m2 = ``mass_ratio``; springs k1 = 1, k2 = ``stiffness_ratio``.
    Left: the two mode shapes. Right: steady amplitude of each mass against
    frequency, with the natural frequencies and the anti-resonance of mass 1
    (ω² = k2/m2) marked.

    Parameters
    ----------
    mass_ratio, stiffness_ratio : float
        m2/m1 and k2/k1.
    points : int, optional
        Frequencies evaluated.
    """
    from ..vibration import harmonic_response, modal_analysis, two_dof_matrices

    ax_m, ax_f = fig.subplots(1, 2, gridspec_kw={"width_ratios": [1, 2]})
    mass, stiffness = two_dof_matrices(1.0, mass_ratio, 1.0, stiffness_ratio)
    modal = modal_analysis(mass, stiffness)
    mode_components(modal, ax=ax_m, labels=["m1", "m2"])
    ax_m.legend(fontsize="x-small")
    w_max = 1.6 * modal.frequencies[-1]
    w = np.linspace(0.0, w_max, points) + w_max / (3.1 * points)  # never exactly on a resonance
    x = np.abs(harmonic_response(w, mass=mass, stiffness=stiffness, force=[1.0, 0.0]))
    ax_f.semilogy(w, x[:, 0], label="|X1|, mass 1 (forced)")
    ax_f.semilogy(w, x[:, 1], label="|X2|, mass 2")
    for wn in modal.frequencies:
        ax_f.axvline(wn, color="0.5", ls=":", lw=1)
    w_anti = np.sqrt(stiffness_ratio / mass_ratio)
    ax_f.axvline(w_anti, color="C0", ls="--", lw=1, label=f"anti-resonance √(k2/m2) = {w_anti:.3g}")
    ax_f.set_ylim(1e-3, 1e3)
    ax_f.set_xlabel("ω / √(k1/m1)")
    ax_f.set_ylabel("amplitude / (P1/k1)")
    ax_f.set_title(f"m2/m1 = {mass_ratio:g}, k2/k1 = {stiffness_ratio:g}", fontsize="medium")
    ax_f.legend(loc="upper right", fontsize="x-small")
    fig.subplots_adjust(left=0.07, right=0.98, bottom=0.15, top=0.9, wspace=0.25)
    return ax_m, ax_f
