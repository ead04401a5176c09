r"""Beyond the book: Floquet stability of the elastic blade in forward flight against the advance ratio.

:func:`forward_flight_stability` -- the free motion of the modal blade equation, reduced on the rotor's modal
basis (computed once) at each μ, through :func:`rotorlib.stability.floquet`; the exponents followed from the
hover eigenvalues by continuity, and the onset of instability located by
:func:`rotorlib.stability.instability_onset`.
"""

from dataclasses import dataclass

import numpy as np

from .. import _validation as _v
from .. import plotting
from ..aero import blade_forcing
from ..stability import eigen_stability, floquet, instability_onset, match_branches, state_matrix
from ._common import check_rotor

__all__ = ["MAX_BRANCH_STEP", "MAX_STABILITY_MODES", "MAX_SWEEP", "MIN_MULTIPLIER_RATIO", "ForwardFlightStability",
           "forward_flight_stability"]

#: Most advance ratios of one stability sweep.
MAX_SWEEP = 2000
#: Most modes of a stability sweep: beyond, the fastest modes (40/rev and more) make Magnus take thousands of pieces.
MAX_STABILITY_MODES = 8
#: A branch may move at most this far (per rev) from its extrapolated value between two samples.
MAX_BRANCH_STEP = 0.2
#: Smallest ``|multiplier|`` relative to the largest that one period's transition matrix resolves.
MIN_MULTIPLIER_RATIO = 1e-12


@dataclass(frozen=True, eq=False)
class ForwardFlightStability:
    """Floquet exponents of the elastic blade's free motion against μ (from :func:`forward_flight_stability`).

    Attributes
    ----------
    advance_ratios : ndarray, shape (m,)
        μ, ascending.
    exponents : ndarray of complex, shape (m, 2 n_modes)
        Characteristic exponents per rev; column j is one branch followed along μ, its imaginary part continued
        from the hover frequencies (Floquet theory fixes it only up to a whole number per rev, §4.4).
    multipliers : ndarray of complex, shape (m, 2 n_modes)
        The Floquet multipliers e^{2π s}, in the same columns.
    n_modes : int
        Modes kept.
    onset : StabilityOnset or None
        The first μ of the sweep's range where a multiplier leaves the unit circle (located by
        :func:`rotorlib.stability.instability_onset` between the bracketing samples); None if stable throughout.
    """

    advance_ratios: np.ndarray
    exponents: np.ndarray
    multipliers: np.ndarray
    n_modes: int
    onset: object

    @property
    def onset_advance_ratio(self):
        """float or None: the onset μ (None when the blade stays stable over the sweep)."""
        return None if self.onset is None else self.onset.parameter

    @property
    def largest_modulus(self):
        """ndarray, shape (m,): max ``|multiplier|`` at each μ."""
        return np.max(np.abs(self.multipliers), axis=1)

    def plot(self, ax=None):
        """Damping (Re s) and frequency (Im s) of every branch against μ, the onset marked.

        Parameters
        ----------
        ax : pair of matplotlib Axes, optional
            The two Axes to draw on; a new figure's when None.

        Returns
        -------
        (Axes, Axes)
        """
        return plotting.floquet_sweep(self, ax=ax)


def forward_flight_stability(rotor, *, advance_ratios, n_modes=3):
    r"""Floquet stability of the elastic blade in forward flight against μ, with the onset of instability.

    The free motion of the modal blade equation :math:`A\ddot f + B(\psi)\dot f + C(\psi)f = 0`
    (the rotor's modal basis, :meth:`~rotorlib.rotor.model.Rotor.modal_basis`, computed once, reducing the
    motion-dependent air loads of :func:`rotorlib.aero.blade_forcing`;
    the controls and the inflow enter only the forcing, so they do not change stability) goes through
    :func:`rotorlib.stability.floquet` (sixth-order Magnus) at every μ. The exponents are followed from the
    hover eigenvalues (the constant-coefficient problem of §4.2, Chapter 4) by continuity, each step assigning
    the folded exponents to the branches. Where the largest multiplier first exceeds 1 the onset is located by
    :func:`rotorlib.stability.instability_onset` between the two bracketing samples.

    Parameters
    ----------
    rotor : Rotor
        From :mod:`rotorlib.examples` (blade, γ, λ, hub offset).
    advance_ratios : array_like, shape (m,)
        μ values, ascending, 2 to 2000 of them in [0, 3] (beyond 0.5 the air loads lack reverse flow: the
        stability of this equation, as in §4.7, not of a real rotor).
    n_modes : int, optional
        Rotating flap modes kept, 1 to 8.

    Returns
    -------
    ForwardFlightStability

    Raises
    ------
    ValueError
        For bad arguments; when the sweep starts unstable; when a sample step is too coarse to tell the branches
        apart (an exponent lands more than 0.2/rev from its extrapolation); when a mode decays by more than
        1e-12 per revolution (its exponent is below the round-off of the transition matrix).

    Examples
    --------
    >>> from rotorlib.examples import hingeless_rotor
    >>> r = forward_flight_stability(hingeless_rotor(), advance_ratios=[0.0, 0.3], n_modes=1)
    >>> r.onset is None, bool(np.all(r.exponents.real < 0))
    (True, True)
    """
    check_rotor(rotor)
    mus = np.atleast_1d(_v.bounded_array(advance_ratios, "advance_ratios", 0.0, _v.MAX_STABILITY_ADVANCE_RATIO))
    if mus.ndim != 1 or not 2 <= mus.size <= MAX_SWEEP:
        raise ValueError(f"advance_ratios must be a 1-D array of 2 to {MAX_SWEEP} values, got shape {mus.shape}")
    if not np.all(np.diff(mus) > 0):
        raise ValueError("advance_ratios must be strictly ascending (the branches are followed along them)")
    n_modes = _v.bounded_int(n_modes, "n_modes", 1, MAX_STABILITY_MODES,
                             why="higher modes make one period's transition matrix very stiff")
    basis = rotor.modal_basis(n_modes=n_modes)
    scale = rotor.aero_scale()

    def model(mu):
        return basis.reduce(blade_forcing(advance_ratio=mu, inflow=0.0), scale=scale)

    def analyse(mu):
        return floquet(model(mu).system().homogeneous())

    results = [analyse(mu) for mu in mus]
    # the first branch values: the eigenvalues of the azimuth-averaged equation (exact in hover)
    grid = 2 * np.pi * np.arange(64) / 64
    mass, damping, stiffness, _ = model(mus[0]).system().at(grid)
    start = eigen_stability(state_matrix(mass[0], damping.mean(axis=0), stiffness.mean(axis=0))).eigenvalues
    exponents = np.empty((mus.size, 2 * n_modes), dtype=complex)
    multipliers = np.empty_like(exponents)
    previous, slope = start, np.zeros_like(start)
    for i, result in enumerate(results):
        small = np.min(np.abs(result.multipliers)) / np.max(np.abs(result.multipliers))
        if not small > MIN_MULTIPLIER_RATIO:
            raise ValueError(f"at μ = {mus[i]:g} a mode of this rotor (lock_number = {rotor.lock_number:g}) decays "
                             f"by {small:.1e} over one revolution, below the round-off of the transition matrix: "
                             "its exponent cannot be resolved (a lower Lock number, or fewer modes)")
        exponents[i], order, jump = match_branches(previous + slope, result.exponents, fold=1.0)
        if i and jump > MAX_BRANCH_STEP:
            raise ValueError(f"advance_ratios are too coarse to follow the branches: between μ = {mus[i - 1]:g} and "
                             f"{mus[i]:g} an exponent is {jump:.2f}/rev from its prediction (at most "
                             f"{MAX_BRANCH_STEP:g}); sample more finely")
        multipliers[i] = result.multipliers[order]
        slope = exponents[i] - previous if i else np.zeros_like(start)
        previous = exponents[i]
    largest = np.max(np.abs(multipliers), axis=1)
    onset = None
    beyond = np.flatnonzero(largest > 1.0)
    if beyond.size:
        k = int(beyond[0])
        if k == 0:
            raise ValueError(f"the blade is already unstable at the first advance ratio, μ = {mus[0]:g}: start the "
                             "sweep where it is stable")
        onset = instability_onset(analyse, float(mus[k - 1]), float(mus[k]), step=float(mus[k] - mus[k - 1]))
    for array in (mus, exponents, multipliers):
        array.setflags(write=False)
    return ForwardFlightStability(advance_ratios=mus, exponents=exponents, multipliers=multipliers,
                                  n_modes=n_modes, onset=onset)
