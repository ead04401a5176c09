r"""One Fourier-series type (floor 0: numpy and the argument checks only).

.. math::
    q(\psi) = a_0 + \sum_{k=1}^{N}\big(a_k\cos k\omega\psi + b_k\sin k\omega\psi\big), \qquad \omega = 2\pi/T,

for one or n components. :class:`FourierSeries` holds the coefficients and evaluates the series and its first
two ψ-derivatives; :func:`basis` gives the columns [1, cos kωψ, sin kωψ] (and their derivatives) that a
harmonic-balance solve projects on; :func:`fourier_series` is the one-component series of period 2π.
Every mean/cos/sin series of the library is evaluated here.
"""

from dataclasses import dataclass

import numpy as np

from . import _validation as _v

__all__ = ["FourierSeries", "basis", "fourier_series"]


def basis(psi, n_harmonics, omega=1.0):
    """[1, cos kωψ, sin kωψ] (k = 1..N) at the points ``psi`` (m,) and its first two ψ-derivatives.

    Returns
    -------
    tuple of three ndarray, each shape (m, 2N + 1)
        The values, first and second derivatives of the columns.
    """
    psi = np.asarray(psi, dtype=float)
    k = omega * np.arange(1, n_harmonics + 1)
    ph = np.outer(psi, k)
    c, s = np.cos(ph), np.sin(ph)
    zero, one = np.zeros((psi.size, 1)), np.ones((psi.size, 1))
    return (np.hstack([one, c, s]), np.hstack([zero, -s * k, c * k]), np.hstack([zero, -c * k**2, -s * k**2]))


@dataclass(frozen=True, eq=False)
class FourierSeries:
    r"""A periodic function of n components as a Fourier series of period T.

    Attributes
    ----------
    mean : ndarray, shape (n,)
        :math:`a_0`.
    cos, sin : ndarray, shape (n, N)
        :math:`a_k` and :math:`b_k` for k = 1..N.
    period : float
        T.
    """

    mean: np.ndarray
    cos: np.ndarray
    sin: np.ndarray
    period: float

    @property
    def n_harmonics(self):
        """int: N, the number of harmonics kept."""
        return self.cos.shape[1]

    def _values(self, psi, derivative):
        """The series (or its ``derivative``-th ψ-derivative, 0 to 2) at the flat points ``psi``: shape (n, m)."""
        columns = basis(psi, self.n_harmonics, 2 * np.pi / self.period)[derivative]
        return np.concatenate([self.mean[:, None], self.cos, self.sin], axis=1) @ columns.T

    def __call__(self, psi, derivative=0):
        """q(ψ), or its ``derivative``-th ψ-derivative (0, 1 or 2).

        Parameters
        ----------
        psi : float or array_like, shape (m,)
            Times ψ (any real; the series is periodic).
        derivative : {0, 1, 2}
            Order of the ψ-derivative returned.

        Returns
        -------
        ndarray, shape (n, m), or (m,) for one component (no m axis for a scalar ``psi``)
        """
        psi = _v.as_float_array(psi, "psi")
        if psi.ndim > 1 or psi.size > 1_000_000:
            raise ValueError(f"psi must be a number or a 1-D array of at most 1000000 times, got shape {psi.shape}")
        derivative = _v.bounded_int(derivative, "derivative", 0, 2)
        out = self._values(np.atleast_1d(psi), derivative)
        out = out.reshape(out.shape[0], *psi.shape)
        return out[0] if out.shape[0] == 1 else out


def fourier_series(psi, mean, cos, sin, derivative=0):
    r""":math:`a_0 + \sum_n(a_n\cos n\psi + b_n\sin n\psi)`, or its ``derivative``-th ψ-derivative (0, 1, 2).

    Parameters
    ----------
    psi : array_like
        Azimuth ψ (rad), any shape.
    mean : float
        :math:`a_0`.
    cos, sin : array_like, shape (N,)
        :math:`a_n` and :math:`b_n` for n = 1..N.
    derivative : {0, 1, 2}
        Order of the ψ-derivative returned (an int).

    Returns
    -------
    ndarray, with the shape of ``psi``
    """
    psi = _v.as_float_array(psi, "psi")
    mean = _v.finite_scalar(mean, "mean")
    cos, sin = _v.as_float_array(cos, "cos"), _v.as_float_array(sin, "sin")
    if cos.ndim != 1 or sin.shape != cos.shape:
        raise ValueError(f"cos and sin must be 1-D arrays of one length N (harmonics 1..N), "
                         f"got shapes {cos.shape} and {sin.shape}")
    if isinstance(derivative, bool) or not isinstance(derivative, (int, np.integer)) or derivative not in (0, 1, 2):
        raise ValueError(f"derivative must be 0, 1 or 2 (an int), got {derivative!r}")
    series = FourierSeries(mean=np.array([mean]), cos=cos[None, :], sin=sin[None, :], period=2 * np.pi)
    with np.errstate(over="ignore", invalid="ignore"):  # refused below, by name
        value = series._values(psi.ravel(), int(derivative))[0].reshape(psi.shape)
    if not np.all(np.isfinite(value)):
        raise ValueError("the series overflows the float range: its coefficients (mean, cos, sin) are too large")
    return value
