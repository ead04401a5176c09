r"""The first-order state matrix of a constant-coefficient system (book Eqs. 4.8-4.10): the one
:math:`A = [0, I; -M^{-1}K, -M^{-1}C]` of the library, shared with :meth:`PeriodicSystem.state_matrix
<rotorlib.periodic.PeriodicSystem.state_matrix>` and re-exported by :mod:`rotorlib.stability`."""

import numpy as np

from ._linalg import first_order, square

__all__ = ["MAX_STATES", "state_matrix"]

#: Largest matrix of the dense stability tools (:func:`state_matrix`, :mod:`rotorlib.stability`): a dense
#: eigen-problem or 2n² ODEs per step beyond this is not their job.
MAX_STATES = 2000


def state_matrix(mass, damping, stiffness):
    r"""The first-order matrix of :math:`M q'' + C q' + K q = 0`: :math:`x' = A x` with :math:`x = (q, q')`.

    .. math::
        A = \begin{bmatrix} 0 & I \\ -M^{-1}K & -M^{-1}C \end{bmatrix},

    :math:`M^{-1}[K\;C]` obtained by solving with M (never inverting it); the same matrix as
    :meth:`PeriodicSystem.state_matrix` at one azimuth (Eqs. 4.8-4.10).

    Parameters
    ----------
    mass : float or array_like, shape (n, n)
        M, nonsingular (its smallest singular value above 1e-12 of its largest).
    damping : float or array_like, shape (n, n)
        C.
    stiffness : float or array_like, shape (n, n)
        K.

    Returns
    -------
    ndarray, shape (2n, 2n)

    Examples
    --------
    >>> state_matrix(1.0, 0.2, 4.0)
    array([[ 0. ,  1. ],
           [-4. , -0.2]])
    """
    m, c, k = (square(value, name, MAX_STATES) for value, name in
               ((mass, "mass"), (damping, "damping"), (stiffness, "stiffness")))
    if not m.shape == c.shape == k.shape:
        raise ValueError(f"mass, damping and stiffness must have one shape, got {m.shape}, {c.shape} and {k.shape}")
    sv = np.linalg.svd(m, compute_uv=False)
    if not sv[-1] > 1e-12 * sv[0]:
        raise ValueError(f"mass must be nonsingular, its smallest singular value is {sv[-1]:.3g} "
                         f"(largest {sv[0]:.3g})")
    with np.errstate(over="ignore", invalid="ignore"):
        a = first_order(m, c, k)
    if not np.isfinite(a).all():
        raise ValueError("damping and stiffness are too large against mass: M^-1 [K C] overflows the float range "
                         f"(largest |mass| {sv[0]:.3g})")
    return a
