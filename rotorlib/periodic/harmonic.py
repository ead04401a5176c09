r"""Harmonic balance: the periodic response of a :class:`~rotorlib.periodic.PeriodicSystem` as a Fourier series
(book Eq. (1.107), for n degrees of freedom), a method independent of the time elements.

.. rubric:: References

Ganguli & Panchore (2016), Eq. (1.107).
"""

import warnings
from dataclasses import dataclass

import numpy as np
import scipy.linalg as sla

from .. import _fourier
from .. import _validation as _v
from .._fourier import FourierSeries
from ._linalg import reciprocal
from .system import as_system

__all__ = ["MAX_HARMONICS", "MAX_UNKNOWNS", "HarmonicResponse", "harmonic_balance"]

#: Most harmonics of :func:`harmonic_balance`.
MAX_HARMONICS = 200
#: Most unknowns (degrees of freedom × (2N + 1)) of one harmonic-balance solve (a dense matrix of 64 MB).
MAX_UNKNOWNS = 3000


@dataclass(frozen=True, eq=False)
class HarmonicResponse(FourierSeries):
    r"""A periodic response of n degrees of freedom as Fourier series, :math:`q(\psi) = a_0 + \sum_k(a_k\cos k\omega\psi
    + b_k\sin k\omega\psi)`, ω = 2π/T (from :func:`harmonic_balance`): a :class:`~rotorlib._fourier.FourierSeries`
    with the residual of the equation it solves.

    Attributes
    ----------
    mean : ndarray, shape (n,)
        :math:`a_0`.
    cos, sin : ndarray, shape (n, N)
        :math:`a_k` and :math:`b_k` for k = 1..N.
    period : float
        T.
    residual : float
        Largest ``|M q'' + C q' + K q − F|`` of the truncated series on a grid finer than the solve's.
    """

    residual: float

    def __call__(self, psi, derivative=0):
        """q(ψ), or its ``derivative``-th ψ-derivative: :meth:`FourierSeries.__call__
        <rotorlib._fourier.FourierSeries.__call__>`.

        Parameters
        ----------
        psi : float or array_like, shape (m,)
            Times ψ (any real; the series is periodic).
        derivative : {0, 1, 2}
            Order of the ψ-derivative returned.

        Returns
        -------
        ndarray, shape (n, m), or (m,) for one degree of freedom (no m axis for a scalar ``psi``)
        """
        return super().__call__(psi, derivative)


def harmonic_balance(system, *, n_harmonics=12):
    r"""The periodic response of ``system`` as N harmonics, by Galerkin harmonic balance (Eq. (1.107), n dof).

    The residual of :math:`q = a_0 + \sum_{k\le N}(a_k\cos k\omega\psi + b_k\sin k\omega\psi)` in
    :math:`Mq'' + C(\psi)q' + K(\psi)q = F(\psi)` is made orthogonal to 1, cos kωψ and sin kωψ (k ≤ N), with
    the projections summed on 4N + 64 equally spaced times: exact when the coefficients are trigonometric
    polynomials of degree below 2N + 64 (a rotor's are of degree 4 or less), spectrally accurate otherwise. A
    method independent of the time elements (:func:`rotorlib.timefe.periodic_response`), with an error that
    falls geometrically with N for smooth coefficients.

    Parameters
    ----------
    system : PeriodicSystem
        The system, with its forcing.
    n_harmonics : int, optional
        N, 1 to 200 (at most 3000 unknowns, n (2N + 1)).

    Returns
    -------
    HarmonicResponse

    Raises
    ------
    ValueError
        When the harmonic-balance matrix is singular (a free periodic motion: undamped at resonance).

    Examples
    --------
    >>> import numpy as np
    >>> from rotorlib.periodic import PeriodicSystem
    >>> system = PeriodicSystem(1.0, 2.0, 3.0, lambda psi: np.sin(psi) + np.cos(psi))
    >>> r = harmonic_balance(system, n_harmonics=3)
    >>> round(float(r.sin[0, 0]), 12), abs(float(r.cos[0, 0])) < 1e-14      # exact: sin(ψ)/2
    (0.5, True)
    """
    as_system(system)
    n_h = _v.bounded_int(n_harmonics, "n_harmonics", 1, MAX_HARMONICS)
    n, period = system.n_dof, system.period
    size = n * (2 * n_h + 1)
    if size > MAX_UNKNOWNS:
        raise ValueError(f"n_harmonics = {n_h} gives {size} unknowns for {n} degrees of freedom; at most "
                         f"{MAX_UNKNOWNS} are allowed (lower n_harmonics)")
    omega = 2 * np.pi / period
    m = 4 * n_h + 64
    psi = period * np.arange(m) / m
    basis, d1, d2 = _fourier.basis(psi, n_h, omega)
    mass, damping, stiffness, forcing = system.at(psi)
    # G[i a, j b] = sum_p basis_i(p) [M d2_j + C d1_j + K basis_j](p)_ab: the Galerkin matrix, unknowns (j, b)
    operator = (mass[:, :, None, :] * d2[:, None, :, None] + damping[:, :, None, :] * d1[:, None, :, None]
                + stiffness[:, :, None, :] * basis[:, None, :, None])                    # (p, a, j, b)
    matrix = (basis.T @ operator.reshape(m, -1)).reshape(size, size)
    rhs = (basis.T @ forcing).ravel()
    solution = None
    if np.all(np.isfinite(matrix)):
        rows = reciprocal(np.abs(matrix).max(axis=1))       # equilibrate, so that the condition estimate is
        scaled = rows[:, None] * matrix                      # independent of the period's units
        cols = reciprocal(np.abs(scaled).max(axis=0))
        scaled *= cols[None, :]
        with warnings.catch_warnings():     # a singular matrix is refused below, by its condition estimate
            warnings.simplefilter("ignore", sla.LinAlgWarning)
            lu, piv = sla.lu_factor(scaled, check_finite=False)
        rcond, _ = sla.lapack.dgecon(lu, np.linalg.norm(scaled, 1), norm="1")
        if rcond > 1e-13:
            solution = (cols * sla.lu_solve((lu, piv), rows * rhs, check_finite=False)).reshape(2 * n_h + 1, n)
    if solution is None:
        raise ValueError("no unique periodic solution: the harmonic-balance matrix of system is singular (the "
                         "homogeneous system has a free periodic motion, e.g. undamped and forced at resonance)")
    coef = solution.T                                                              # (n, 2N+1)
    fine = period * np.arange(3 * m) / (3 * m)
    fb, f1, f2 = _fourier.basis(fine, n_h, omega)
    q, dq, ddq = (coef @ b.T for b in (fb, f1, f2))                                 # (n, 3m)
    mf, cf, kf, ff = system.at(fine)
    res = (np.einsum("pab,bp->ap", mf, ddq) + np.einsum("pab,bp->ap", cf, dq) + np.einsum("pab,bp->ap", kf, q)
           - ff.T)
    parts = [coef[:, 0].copy(), coef[:, 1:n_h + 1].copy(), coef[:, n_h + 1:].copy()]
    for array in parts:
        array.setflags(write=False)
    return HarmonicResponse(mean=parts[0], cos=parts[1], sin=parts[2], period=float(period),
                            residual=float(np.max(np.abs(res))))
