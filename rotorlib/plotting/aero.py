"""Plots for rotor aerodynamics and the flapping blade (book Sections 1.10-1.15)."""

import numpy as np

__all__ = ["disk_map", "flap_explorer", "inflow_explorer"]


def disk_map(func, *, ax=None, title=None, label=None, levels=21, points=(41, 145)):
    """Filled contours of ``func(r, psi)`` over the rotor disk, seen from above.

    ψ = 0 points downstream (to the bottom, the tail of a helicopter flying up
    the page) and the blades turn anticlockwise, so the advancing side
    (ψ = 90°) is on the right. ``ax`` must be a polar Axes if given.

    Parameters
    ----------
    func : callable
        ``func(r, psi)``, vectorized.
    title, label : str, optional
        Axes title and colour-bar label.
    levels : int or array_like, optional
        Contour levels.
    points : (int, int), optional
        Grid in r and ψ.

    Returns
    -------
    matplotlib Axes (polar)
    """
    if ax is None:
        import matplotlib.pyplot as plt

        _, ax = plt.subplots(subplot_kw={"projection": "polar"})
    r = np.linspace(0.0, 1.0, points[0])
    psi = np.linspace(0.0, 2 * np.pi, points[1])
    rr, pp = np.meshgrid(r, psi)
    values = np.asarray(func(rr, pp), dtype=float)
    ax.set_theta_zero_location("S")
    ax.set_theta_direction(1)
    filled = ax.contourf(pp, rr, values, levels=levels, cmap="viridis")
    ax.figure.colorbar(filled, ax=ax, pad=0.1, label=label)
    ax.set_yticklabels([])
    ax.set_xticks(np.radians([0, 90, 180, 270]), ["ψ = 0°\ndownstream", "90°\nadv.", "180°", "270°\nret."])
    if title:
        ax.set_title(title, pad=18)
    return ax


def inflow_explorer(fig, *, advance_ratio, model="drees", thrust_coefficient=0.006, disk_angle_deg=4.0):
    """One frame of the inflow explorer: the linear inflow over the disk at one advance ratio.

    Parameters
    ----------
    advance_ratio : float
    model : str, optional
        One of :data:`rotorlib.aero.INFLOW_MODELS`.
    thrust_coefficient : float, optional
    disk_angle_deg : float, optional
        Disk angle in degrees (positive tilted forward).
    """
    from ..aero import linear_inflow

    ax = fig.add_subplot(projection="polar")
    lin = linear_inflow(thrust_coefficient, advance_ratio, np.radians(disk_angle_deg), model=model)
    disk_map(lin, ax=ax, label="λ", levels=np.linspace(-0.02, 0.12, 29),
             title=f"{model}: μ = {advance_ratio:.2f}, λ0 = {lin.mean:.4f}, kx = {lin.kx:.3f}, ky = {lin.ky:.3f}")
    return ax


#: Controls of the flap explorer: a lightly loaded rotor, angles in rad.
FLAP_EXPLORER_CONTROLS = {"collective": np.radians(12.0), "twist": np.radians(-8.0), "cyclic_sin": 0.0,
                          "cyclic_cos": 0.0, "thrust_coefficient": 0.006, "disk_angle": np.radians(3.0)}


def flap_explorer(fig, *, advance_ratio, lock_number, n_harmonics=8):
    """One frame of the flap explorer: β(ψ) over one revolution, and its first harmonics.

    Fixed controls (:data:`FLAP_EXPLORER_CONTROLS`), no cyclic pitch, Drees inflow:
    the flapping the blade does when nothing trims it out.

    Parameters
    ----------
    advance_ratio, lock_number : float
        μ and γ.
    n_harmonics : int, optional
        Harmonics of the harmonic balance.
    """
    from ..aero import linear_inflow
    from ..flap import FlappingBlade

    c = FLAP_EXPLORER_CONTROLS
    lam = linear_inflow(c["thrust_coefficient"], advance_ratio, c["disk_angle"])
    blade = FlappingBlade(lock_number=lock_number, advance_ratio=advance_ratio, collective=c["collective"],
                          twist=c["twist"], cyclic_cos=c["cyclic_cos"], cyclic_sin=c["cyclic_sin"], inflow=lam)
    sol = blade.harmonic_balance(n_harmonics)
    ax_t, ax_h = fig.subplots(1, 2, gridspec_kw={"width_ratios": [2, 1]})
    psi = np.linspace(0, 2 * np.pi, 361)
    ax_t.plot(np.degrees(psi), np.degrees(sol(psi)))
    ax_t.set_xticks([0, 90, 180, 270, 360])
    ax_t.set_ylim(-12, 12)
    ax_t.set_xlabel("azimuth ψ [deg]")
    ax_t.set_ylabel("flap angle β [deg]")
    ax_t.set_title(f"μ = {advance_ratio:.2f}, γ = {lock_number:g}", fontsize="medium")
    names = ["β0", "β1c", "β1s", "β2c", "β2s"]
    values = np.degrees([sol.mean, sol.cos[0], sol.sin[0], sol.cos[1], sol.sin[1]])
    ax_h.bar(names, values, color=["C0", "C1", "C2", "C3", "C4"])
    ax_h.set_ylim(-12, 12)
    ax_h.axhline(0, color="0.3", lw=0.8)
    ax_h.set_ylabel("deg")
    fig.subplots_adjust(left=0.08, right=0.98, bottom=0.15, top=0.9, wspace=0.3)
    return ax_t, ax_h
