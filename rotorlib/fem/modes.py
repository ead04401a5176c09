r"""The rotating beam's natural modes: the generalized eigenproblem :math:`Kq = \bar\omega^2Mq` and its result.

* :class:`BeamModes` -- frequencies and mode shapes at one speed (from :meth:`RotatingBeam.modes
  <rotorlib.fem.RotatingBeam.modes>`).
* :func:`lowest_eigenvectors` -- the lowest eigenvectors, dense shift-invert for small models and sparse
  shift-invert (``eigsh``) for large ones; the eigenvalues are then taken as Rayleigh quotients of the energies
  summed from Gauss-point values (see :mod:`rotorlib.fem.beam`).
"""

from dataclasses import dataclass

import numpy as np
from scipy.linalg import eigh
from scipy.sparse.linalg import eigsh

from .. import plotting

__all__ = ["BeamModes"]

#: Models with at most this many free degrees of freedom are solved densely.
DENSE_LIMIT = 600


@dataclass(frozen=True, eq=False)
class BeamModes:
    r"""Natural frequencies and mode shapes of a rotating beam at one speed.

    Attributes
    ----------
    speed : float
        λ = Ω sqrt(m0 L⁴/EI0).
    frequencies : ndarray, shape (n_modes,)
        ω̄ = ω sqrt(m0 L⁴/EI0), ascending.
    per_rev : ndarray, shape (n_modes,)
        ω/Ω = ω̄/λ (inf at λ = 0).
    x : ndarray, shape (n_points,)
        ξ = x/L where the shapes are given.
    shapes : ndarray, shape (n_points, n_modes)
        Mode shapes, unit maximum, positive tip deflection.
    vectors : ndarray, shape (n_dof, n_modes)
        The same modes as finite-element vectors (free degrees of freedom).
    """

    speed: float
    frequencies: np.ndarray
    per_rev: np.ndarray
    x: np.ndarray
    shapes: np.ndarray
    vectors: np.ndarray

    def plot(self, ax=None):
        """Plot the mode shapes against x/L.

        Parameters
        ----------
        ax : matplotlib Axes, optional
            The Axes to draw on; a new figure's Axes when None.

        Returns
        -------
        matplotlib Axes
        """
        return plotting.beam_mode_shapes(self, ax=ax)


def lowest_eigenvectors(mass, stiffness, n_modes, *, dense):
    """The ``n_modes`` lowest eigenvectors of K q = ω̄² M q (columns, in no particular order).

    Parameters
    ----------
    mass, stiffness : ndarray or scipy.sparse matrix, shape (n, n)
        M and K on the free degrees of freedom (dense arrays when ``dense``).
    n_modes : int
        Number of eigenvectors, 1 to n.
    dense : bool
        Dense shift-invert (small models) or sparse ``eigsh`` with σ = -1 (large ones).

    Returns
    -------
    ndarray, shape (n, n_modes)
    """
    if dense:
        # shift-invert in dense form, M v = μ (K + M) v with μ = 1/(λ + 1): the lowest modes are the
        # largest μ, resolved relative to themselves; eigh(K, M) resolves them relative to the highest
        # mode, and loses up to ~1e-5 on high-order meshes (8 elements of order 60, measured)
        n = mass.shape[0]
        _, vecs = eigh(mass, stiffness + mass, subset_by_index=[n - n_modes, n - 1])
        return vecs
    _, vecs = eigsh(stiffness.tocsc(), k=n_modes, M=mass.tocsc(), sigma=-1.0, which="LM")
    return vecs
