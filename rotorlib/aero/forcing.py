r"""Aerodynamic flap forcing of an elastic blade as a sum of separable terms (book Section 1.15).

For the elastic blade the flap angle of the rigid blade becomes the local
slope: with :math:`r = x/R`, :math:`\bar w = w/R` and :math:`(\,)^* = \partial/\partial\psi`,

.. math::
    U_T = r + \mu\sin\psi, \qquad U_P = \lambda + \bar w^* + \mu\bar w'\cos\psi,

and the linear (small-angle) lift per unit span, in units of
:math:`\tfrac12\rho ca(\Omega R)^2`, is

.. math::
    F = \theta U_T^2 - U_PU_T
      = \underbrace{\theta U_T^2 - \lambda U_T}_{\sum_p r^p A_p(\psi)}
      \;\underbrace{-\,U_T}_{\sum_p r^p B_p(\psi)}\;\bar w^*
      \;\underbrace{-\,\mu\cos\psi\,U_T}_{\sum_p r^p C_p(\psi)}\;\bar w' ,

the separable form of Eq. (1.120): each term is a power of r times a
trigonometric polynomial in ψ. The terms multiplying :math:`\bar w^*` and
:math:`\bar w'` become the motion-dependent aerodynamic damping and stiffness
matrices of Section 2.14; the rest is the load vector. Pitch
:math:`\theta = \theta_0 + \theta_{tw}r + \theta_{1c}\cos\psi + \theta_{1s}\sin\psi`
and inflow :math:`\lambda + \lambda_i(k_xr\cos\psi + k_yr\sin\psi)` (λ the mean, λi its induced
part; uniform when
:math:`k_x = k_y = 0`).

.. rubric:: References

Ganguli & Panchore (2016), Section 1.15, Eqs. (1.108)-(1.120).
"""

from dataclasses import dataclass

import numpy as np

from .. import _validation as _v
from .._fourier import fourier_series
from .momentum import LinearInflow

__all__ = ["BladeForcing", "SeparableTerm", "blade_forcing"]

_H = 4  # highest harmonic the products can reach (degree 3 in sin/cos here)


@dataclass(frozen=True, eq=False)
class SeparableTerm:
    r"""One separable term :math:`r^p\,A(\psi)` of the forcing.

    Attributes
    ----------
    multiplies : str
        ``"1"`` (load), ``"rate"`` (multiplies :math:`\bar w^*`) or ``"slope"``
        (multiplies :math:`\bar w'`).
    power : int
        p, the power of r = x/R.
    mean : float
        Constant part of A(ψ).
    cos, sin : ndarray, shape (4,)
        Coefficients of cos nψ and sin nψ, n = 1..4.
    """

    multiplies: str
    power: int
    mean: float
    cos: np.ndarray
    sin: np.ndarray

    def azimuthal(self, psi):
        """A(ψ) at the azimuths ``psi`` (rad).

        Parameters
        ----------
        psi : array_like
            Azimuth ψ (rad).

        Returns
        -------
        ndarray, with the shape of ``psi``
        """
        return fourier_series(_v.as_float_array(psi, "psi"), self.mean, self.cos, self.sin)

    def spanwise(self, r):
        """r**p at the radii ``r`` (over R).

        Parameters
        ----------
        r : array_like
            Radial position r = x/R, in [0, 1].

        Returns
        -------
        ndarray, with the shape of ``r``
        """
        return _v.unit_interval(r, "r") ** self.power


@dataclass(frozen=True, eq=False)
class BladeForcing:
    """The forcing of Eq. (1.120) as a tuple of :class:`SeparableTerm`.

    Attributes
    ----------
    terms : tuple of SeparableTerm
        The separable terms whose sum is the forcing.
    """

    terms: tuple

    def select(self, multiplies):
        r"""The terms that multiply ``"1"``, ``"rate"`` or ``"slope"``.

        Parameters
        ----------
        multiplies : {"1", "rate", "slope"}
            Which factor the selected terms multiply: the load itself, :math:`\bar w^*` or :math:`\bar w'`.

        Returns
        -------
        tuple of SeparableTerm
        """
        if multiplies not in ("1", "rate", "slope"):
            raise ValueError(f"multiplies must be '1', 'rate' or 'slope', got {multiplies!r}")
        return tuple(t for t in self.terms if t.multiplies == multiplies)

    def evaluate(self, r, psi, *, rate=0.0, slope=0.0):
        r"""F(r, ψ) in units of :math:`\tfrac12\rho ca(\Omega R)^2`.

        Parameters
        ----------
        r : array_like
            Radial position r = x/R, in [0, 1].
        psi : array_like
            Azimuth ψ (rad), broadcast against ``r``.
        rate : float or array_like, optional
            :math:`\bar w^*`, the nondimensional flap rate at the same points (default 0), within ±10.
        slope : float or array_like, optional
            :math:`\bar w'`, the flap slope at the same points (default 0), within ±10.

        Returns
        -------
        ndarray
            F, with the broadcast shape of the inputs.
        """
        r, psi = _v.unit_interval(r, "r"), _v.as_float_array(psi, "psi")
        rate, slope = _v.bounded_array(rate, "rate", -10.0, 10.0), _v.bounded_array(slope, "slope", -10.0, 10.0)
        _v.broadcast_shape(r=r, psi=psi, rate=rate, slope=slope)
        factor = {"1": 1.0, "rate": np.asarray(rate), "slope": np.asarray(slope)}
        return sum(t.spanwise(r) * t.azimuthal(psi) * factor[t.multiplies] for t in self.terms)


# Functions of (r, psi) as {power of r: complex Fourier coefficients c_n, n = -H..H}.
def _const(value):
    coef = np.zeros(2 * _H + 1, dtype=complex)
    coef[_H] = value
    return {0: coef}


def _trig(cos=0.0, sin=0.0):  # cos * cos(psi) + sin * sin(psi)
    coef = np.zeros(2 * _H + 1, dtype=complex)
    coef[_H + 1] = 0.5 * (cos - 1j * sin)
    coef[_H - 1] = 0.5 * (cos + 1j * sin)
    return {0: coef}


def _radius():  # the function r
    return {1: _const(1.0)[0]}


def _add(*fs):
    out = {}
    for f in fs:
        for p, c in f.items():
            out[p] = out.get(p, 0) + c
    return out


def _mul(f, g):
    out = {}
    for p, a in f.items():
        for q, b in g.items():
            full = np.convolve(a, b)  # harmonics -2H..2H; the products here stay within +-H
            if np.any(np.abs(full[:_H]) > 0) or np.any(np.abs(full[-_H:]) > 0):
                raise AssertionError("harmonic beyond the representable range")
            out[p + q] = out.get(p + q, 0) + full[_H:-_H]
    return out


def _scale(f, k):
    return {p: k * c for p, c in f.items()}


def _terms(kind, f):
    terms = []
    for p in sorted(f):
        c = f[p]
        mean = c[_H].real
        cos = np.array([2 * c[_H + n].real for n in range(1, _H + 1)])
        sin = np.array([-2 * c[_H + n].imag for n in range(1, _H + 1)])
        if abs(mean) > 0 or np.any(cos != 0) or np.any(sin != 0):
            terms.append(SeparableTerm(multiplies=kind, power=p, mean=float(mean), cos=cos, sin=sin))
    return terms


def blade_forcing(*, advance_ratio, collective=0.0, twist=0.0, cyclic_cos=0.0, cyclic_sin=0.0, inflow):
    """The separable aerodynamic flap forcing of an elastic blade (Eq. (1.120)).

    Parameters
    ----------
    advance_ratio : float
        μ in [0, 3]; beyond 1 only for the stability of the blade equation (the loads have no reverse flow).
    collective, twist, cyclic_cos, cyclic_sin : float
        θ0, θtw, θ1c, θ1s in rad.
    inflow : float or LinearInflow
        Uniform λ or a linear inflow from :func:`rotorlib.aero.linear_inflow`.

    Returns
    -------
    BladeForcing
        ``.terms``: power of r and azimuthal Fourier coefficients of each term,
        grouped by what they multiply; ``.evaluate(r, psi, rate=, slope=)``.

    Examples
    --------
    >>> f = blade_forcing(advance_ratio=0.0, collective=0.1, inflow=0.05)
    >>> [(t.multiplies, t.power, round(t.mean, 12)) for t in f.terms]
    [('1', 1, -0.05), ('1', 2, 0.1), ('rate', 1, -1.0)]
    """
    mu = _v.advance_ratio(advance_ratio, maximum=_v.MAX_STABILITY_ADVANCE_RATIO, why=_v.STABILITY_ONLY)
    t0, tw, t1c, t1s = _v.angles(collective=collective, twist=twist, cyclic_cos=cyclic_cos, cyclic_sin=cyclic_sin)
    if isinstance(inflow, LinearInflow):
        lam0, (gx, gy) = inflow.mean, inflow.gradients
    else:
        lam0, gx, gy = _v.bounded(inflow, "inflow", -1.0, 1.0), 0.0, 0.0
    ut = _add(_radius(), _trig(sin=mu))
    theta = _add(_const(t0), _scale(_radius(), tw), _trig(cos=t1c, sin=t1s))
    lam = _add(_const(lam0), _mul(_radius(), _trig(cos=gx, sin=gy)))
    load = _add(_mul(theta, _mul(ut, ut)), _scale(_mul(lam, ut), -1.0))
    rate = _scale(ut, -1.0)
    slope = _scale(_mul(_trig(cos=mu), ut), -1.0)
    return BladeForcing(terms=tuple(_terms("1", load) + _terms("rate", rate) + _terms("slope", slope)))
