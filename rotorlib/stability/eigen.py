r"""Eigenvalues of a constant state matrix and the stability they imply (book §4.2-4.3, Eqs. 4.8-4.10)."""

from dataclasses import dataclass

import numpy as np

from .. import plotting
from ..periodic import MAX_STATES
from ..periodic._linalg import square

__all__ = ["TOLERANCE", "EigenStability", "eigen_stability"]

#: Relative tolerance of the stability decisions (see :class:`EigenStability`).
TOLERANCE = 1e-10


@dataclass(frozen=True, eq=False)
class EigenStability:
    r"""Eigenvalues of a constant state matrix (from :func:`rotorlib.stability.eigen_stability`).

    Attributes
    ----------
    eigenvalues : ndarray of complex, shape (n,)
        λ, by decreasing real part, then decreasing imaginary part.
    tolerance : float
        Relative tolerance of :attr:`is_stable`.
    """

    eigenvalues: np.ndarray
    tolerance: float

    @property
    def damping_rates(self):
        """Re λ (negative: decaying)."""
        return self.eigenvalues.real

    @property
    def frequencies(self):
        """Im λ (rad per unit time)."""
        return self.eigenvalues.imag

    @property
    def damping_ratios(self):
        r"""ζ = −Re λ / ``|λ|``; ζ = 0 for λ = 0 (neither growing nor decaying)."""
        size = np.abs(self.eigenvalues)
        return np.divide(-self.eigenvalues.real, size, out=np.zeros(size.shape), where=size > 0)

    @property
    def is_stable(self):
        """Every Re λ < −tolerance · max(1, max|λ|) (asymptotic stability; a zero or imaginary root is not)."""
        scale = max(1.0, float(np.max(np.abs(self.eigenvalues))))
        return bool(np.all(self.eigenvalues.real < -self.tolerance * scale))

    def plot(self, ax=None):
        """Plot the eigenvalues in the complex plane.

        Parameters
        ----------
        ax : matplotlib Axes, optional
            The Axes to draw on; a new figure's Axes when None.

        Returns
        -------
        matplotlib Axes
        """
        return plotting.eigenvalue_plane(self, ax=ax)


def _sorted(eigenvalues):
    """Decreasing real part, then decreasing imaginary part (real parts equal to 1e-9 of the largest ``|λ|`` tie)."""
    scale = max(1.0, float(np.max(np.abs(eigenvalues)))) if eigenvalues.size else 1.0
    real = np.round(eigenvalues.real / scale, 9)
    return eigenvalues[np.lexsort((-eigenvalues.imag, -real))]


def eigen_stability(state):
    r"""Eigenvalues of a constant state matrix and the stability they imply (book §4.2-4.3).

    Parameters
    ----------
    state : float or array_like, shape (n, n)
        The constant matrix A of :math:`x' = A x` (for example from :func:`state_matrix`).

    Returns
    -------
    EigenStability
        Eigenvalues sorted by decreasing real part, then by decreasing imaginary part (real parts that agree
        to 1e-9 of max(1, max|λ|) count as equal, so a conjugate pair lists +iω first).

    Examples
    --------
    >>> from rotorlib.stability import state_matrix
    >>> r = eigen_stability(state_matrix(1.0, 0.2, 4.0))
    >>> r.is_stable, round(float(r.frequencies[0]), 4)
    (True, 1.9975)
    """
    a = square(state, "state", MAX_STATES)
    with np.errstate(over="ignore", invalid="ignore"):
        eigenvalues = np.linalg.eigvals(a).astype(complex)
    if not np.isfinite(eigenvalues).all():
        raise ValueError(f"state is too large for its eigenvalues to be computed (largest entry "
                         f"{np.max(np.abs(a)):.3g}): scale the problem")
    eigenvalues = _sorted(eigenvalues)
    return EigenStability(eigenvalues=eigenvalues, tolerance=TOLERANCE)
