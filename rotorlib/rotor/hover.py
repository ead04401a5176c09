r"""Hover stability of the elastic blade (the book's §5.4, Figs 5.4-5.5).

:func:`hover_stability` -- the roots of the modal hover equation against the Lock number: the rotor's modal
basis (:meth:`~rotorlib.rotor.model.Rotor.modal_basis`) reduces the aerodynamic matrices of
:func:`rotorlib.aero.blade_forcing` (μ = 0), the constant-coefficient state matrix of Chapter 4 follows, and its
eigenvalues are tracked along γ by :func:`rotorlib.stability.root_locus`.
"""

from dataclasses import dataclass

import numpy as np

from .. import _validation as _v
from .. import plotting
from ..aero import blade_forcing
from ..stability import RootLocus, root_locus, state_matrix
from ._common import check_rotor
from .model import MAX_MODES

__all__ = ["MAX_LOCK_NUMBERS", "HoverStability", "hover_stability"]

#: Most Lock numbers of one sweep.
MAX_LOCK_NUMBERS = 10_000


@dataclass(frozen=True, eq=False)
class HoverStability:
    """Roots of the modal hover equation against the Lock number (from :func:`hover_stability`).

    Attributes
    ----------
    lock_numbers : ndarray, shape (m,)
        γ.
    roots : ndarray of complex, shape (m, 2 n_modes)
        Roots per rev; column j is one branch, tracked across γ.
    n_modes : int
        Modes kept.
    """

    lock_numbers: np.ndarray
    roots: np.ndarray
    n_modes: int

    def plot(self, ax=None):
        """The root locus, with γ marked along each branch.

        Parameters
        ----------
        ax : matplotlib Axes, optional
            The Axes to draw on; a new figure's Axes when None.

        Returns
        -------
        matplotlib Axes
        """
        ax = plotting.root_locus_plot(RootLocus(parameter_values=self.lock_numbers, eigenvalues=self.roots), ax=ax)
        ax.set_title(f"hover roots per rev against the Lock number ({self.n_modes} mode"
                     f"{'s' if self.n_modes > 1 else ''})")
        return ax


def hover_stability(rotor, *, lock_numbers, n_modes=1):
    r"""Roots per rev of the hovering elastic blade, :math:`A\ddot f + B\dot f + Cf = 0`, against γ (§5.4).

    The modal matrices come from the rotor's modal basis (:meth:`~rotorlib.rotor.model.Rotor.modal_basis`) with
    the motion-dependent air loads of hover
    (:math:`-\tfrac{\gamma}{6}x\dot w` per unit span: damping only, no stiffness at μ = 0), scaled by
    :meth:`~rotorlib.rotor.model.Rotor.aero_scale`; at γ = 0 the roots are ±i ω̄ₖ/λ, the rotating frequencies per rev.

    Parameters
    ----------
    rotor : Rotor
        From :mod:`rotorlib.examples` (its blade, speed and hub offset are used; its own Lock number is not).
    lock_numbers : array_like, shape (m,)
        γ values, 1 to 10000 of them in [0, 100], in the order the branches are followed.
    n_modes : int, optional
        Flap modes kept, 1 to 20.

    Returns
    -------
    HoverStability

    Examples
    --------
    >>> from rotorlib.examples import hingeless_rotor
    >>> r = hover_stability(hingeless_rotor(), lock_numbers=[0.0, 5.5])
    >>> [round(float(s.imag), 4) for s in r.roots[0]]
    [1.189, -1.189]
    """
    check_rotor(rotor)
    gammas = np.atleast_1d(_v.bounded_array(lock_numbers, "lock_numbers", 0.0, 100.0))
    if gammas.ndim != 1 or not 1 <= gammas.size <= MAX_LOCK_NUMBERS:
        raise ValueError(f"lock_numbers must be a 1-D array of 1 to {MAX_LOCK_NUMBERS} values, got shape "
                         f"{gammas.shape}")
    n_modes = _v.bounded_int(n_modes, "n_modes", 1, MAX_MODES)
    forcing = blade_forcing(advance_ratio=0.0, inflow=0.0)   # the motion terms are all that stability needs
    unit = rotor.modal_basis(n_modes=n_modes).reduce(forcing, scale=rotor.aero_scale(lock_number=1.0))
    mass, damping, stiffness, _ = unit.coefficients(0.0)    # damping is linear in γ: the γ = 1 matrix, scaled

    def build(gamma):
        return state_matrix(mass, gamma * damping, stiffness)

    locus = root_locus(build, gammas)
    return HoverStability(lock_numbers=gammas, roots=locus.eigenvalues, n_modes=n_modes)
