"""Plots for stability (book Chapter 4): eigenvalues, root loci, Floquet multipliers."""

import numpy as np

from ._base import _axes, _instance, _signed

__all__ = ["eigenvalue_plane", "floquet_multipliers", "floquet_sweep", "root_locus_plot"]

#: Parameter values written along each branch of a root locus.
LABELS_PER_BRANCH = 3


def _frame(ax, title):
    ax.axhline(0.0, color="0.6", lw=0.6)
    ax.axvline(0.0, color="0.6", lw=0.6)
    ax.set_xlabel("Re λ (growth rate)")
    ax.set_ylabel("Im λ (frequency)")
    ax.set_title(title)
    return ax


def eigenvalue_plane(result, *, ax=None):
    """Plot the eigenvalues of an :class:`~rotorlib.results.EigenStability` in the complex plane.

    Parameters
    ----------
    result : EigenStability
        From :func:`rotorlib.stability.eigen_stability`.
    ax : matplotlib Axes, optional
        The Axes to draw on; a new figure's Axes when None.

    Returns
    -------
    matplotlib Axes
    """
    from ..results import EigenStability

    _instance(result, EigenStability, "result")
    ax = _axes(ax)
    lam = result.eigenvalues
    ax.plot(lam.real, lam.imag, "x", ms=8, mew=2, color="C3" if not result.is_stable else "C0")
    return _frame(ax, "eigenvalues: " + ("stable" if result.is_stable else "not stable"))


def root_locus_plot(result, *, ax=None):
    """Plot each tracked branch of a :class:`~rotorlib.results.RootLocus`, with parameter values along it.

    Parameters
    ----------
    result : RootLocus
        From :func:`rotorlib.stability.root_locus`.
    ax : matplotlib Axes, optional
        The Axes to draw on; a new figure's Axes when None.

    Returns
    -------
    matplotlib Axes
    """
    from ..results import RootLocus

    _instance(result, RootLocus, "result")
    ax = _axes(ax)
    p, lam = result.parameter_values, result.eigenvalues
    marks = np.unique(np.linspace(0, p.size - 1, LABELS_PER_BRANCH).round().astype(int))
    for j in range(lam.shape[1]):
        branch = lam[:, j]
        line, = ax.plot(branch.real, branch.imag, "-", lw=1.2)
        ax.plot(branch.real[0], branch.imag[0], "o", color=line.get_color(), ms=4)
        ax.plot(branch.real[-1], branch.imag[-1], "x", color=line.get_color(), ms=6)
        for k in marks:
            ax.annotate(_signed(p[k]), (branch.real[k], branch.imag[k]), fontsize="small",
                        textcoords="offset points", xytext=(3, 3))
    return _frame(ax, "root locus (o first, x last parameter value)")


def floquet_multipliers(result, *, ax=None):
    """Plot the multipliers of a :class:`~rotorlib.results.FloquetResult` and the unit circle.

    The view reaches ``|Λ|`` = 3 at most; a multiplier beyond is drawn at its edge, labelled with its modulus.

    Parameters
    ----------
    result : FloquetResult
        From :func:`rotorlib.stability.floquet`.
    ax : matplotlib Axes, optional
        The Axes to draw on; a new figure's Axes when None.

    Returns
    -------
    matplotlib Axes
    """
    from ..results import FloquetResult

    _instance(result, FloquetResult, "result")
    from .frames import _draw_multipliers, _unit_circle

    ax = _axes(ax)
    reach = _unit_circle(ax, result.multipliers)
    _draw_multipliers(ax, result.multipliers, reach, "x", ms=8, mew=2, color="C0" if result.is_stable else "C3")
    ax.set_title(f"Floquet multipliers ({result.method}): " + ("stable" if result.is_stable else "not stable"))
    return ax


def floquet_sweep(result, *, ax=None):
    """Damping Re s and frequency Im s (per rev) of each tracked Floquet exponent against μ, the onset marked.

    Parameters
    ----------
    result : ForwardFlightStability
        From :func:`rotorlib.rotor.forward_flight_stability`.
    ax : pair of matplotlib Axes, optional
        The two Axes to draw on; a new figure's when None.

    Returns
    -------
    (Axes, Axes)
    """
    from ..rotor import ForwardFlightStability
    from ._base import _pair

    _instance(result, ForwardFlightStability, "result")
    left, right = _pair(ax)
    mu, s = result.advance_ratios, result.exponents
    taken = set()
    for j in np.argsort(-s[0].imag):                  # one of each conjugate pair (its upper root), for clarity
        if j in taken:
            continue
        others = [k for k in range(s.shape[1]) if k != j and k not in taken]
        partner = min(others, key=lambda k: abs(s[0, k] - np.conj(s[0, j]))) if others else j
        taken.update((j, partner))
        line, = left.plot(mu, s[:, j].real, lw=1.4)
        right.plot(mu, s[:, j].imag, lw=1.4, color=line.get_color())
        left.plot(mu, s[:, partner].real, lw=0.8, ls=":", color=line.get_color())
    left.axhline(0.0, color="k", lw=0.8)
    if result.onset_advance_ratio is not None:
        for ax in (left, right):
            ax.axvline(result.onset_advance_ratio, color="C3", ls="--", lw=1.0)
        left.annotate(f"onset μ = {result.onset_advance_ratio:.4f}", (result.onset_advance_ratio, 0.0),
                      textcoords="offset points", xytext=(-6, 8), ha="right", fontsize="small", color="C3")
    left.set_xlabel("advance ratio μ")
    left.set_ylabel("Re s (per rev)")
    left.set_title("damping of each branch (dotted: its partner)")
    right.set_xlabel("advance ratio μ")
    right.set_ylabel("Im s (per rev, continued from hover)")
    right.set_title(f"frequencies, {result.n_modes} mode{'s' if result.n_modes > 1 else ''}")
    return left, right
