r"""The simple pendulum, the book's example of Lagrange's equations (Section 1.7).

With :math:`T = \tfrac12 mL^2\dot\theta^2` and :math:`U = mgL(1-\cos\theta)`,
Lagrange's equation gives :math:`\ddot\theta + (g/L)\sin\theta = 0` (Eq. (1.48)).
Released from rest at :math:`\theta_0`, its exact solution is

.. math::
    \theta(t) = 2\arcsin\!\left[k\,\operatorname{sn}(K(k) - \omega_0 t;\,k)\right],
    \qquad k = \sin\frac{\theta_0}{2},\quad \omega_0 = \sqrt{g/L},

with period :math:`4K(k)/\omega_0`, where K is the complete elliptic integral
of the first kind and sn a Jacobi elliptic function. The linearized equation
:math:`\ddot\theta + \omega_0^2\theta = 0` gives :math:`\theta_0\cos\omega_0 t`
and the period :math:`2\pi/\omega_0` at any amplitude.

.. rubric:: References

Ganguli & Panchore (2016), Section 1.7, Eqs. (1.45)-(1.48).
Lawden, *Elliptic Functions and Applications* (1989), Section 5.2.
"""

import numpy as np
from scipy.special import ellipj, ellipk

from .. import _validation as _v

__all__ = ["pendulum_energy", "pendulum_period", "pendulum_response"]

STANDARD_GRAVITY = 9.80665  # m/s^2


def _params(length, amplitude, gravity):
    length = _v.positive(_v.finite_scalar(length, "length"), "length")
    gravity = _v.positive(_v.finite_scalar(gravity, "gravity"), "gravity")
    theta0 = _v.finite_scalar(amplitude, "amplitude")
    if not 0 < abs(theta0) < np.pi or np.sin(abs(theta0) / 2) ** 2 >= 1.0:
        # (the second test: so close to π that sin²(θ0/2) rounds to 1 and the period is infinite)
        raise ValueError(f"amplitude must satisfy 0 < |amplitude| < π rad (a swing, not a rotation), got {theta0!r}")
    with np.errstate(over="ignore", under="ignore"):
        w0 = np.sqrt(np.float64(gravity) / length)
    if not (np.isfinite(w0) and w0 > 0 and np.isfinite(1.0 / w0)):
        raise ValueError(f"gravity/length = {gravity!r}/{length!r} leaves the float range: "
                         "choose units that bring g/L within about 1e-300 to 1e300")
    return length, theta0, w0


def pendulum_response(t, *, length, amplitude, gravity=STANDARD_GRAVITY, linear=False):
    r"""Angle θ(t) in rad of a pendulum released from rest at ``amplitude``.

    Parameters
    ----------
    t : array_like
        Times in s, any shape.
    length : float
        L in m.
    amplitude : float
        Release angle :math:`\theta_0` in rad, :math:`0 < |\theta_0| < \pi`.
    gravity : float, optional
        g in m/s².
    linear : bool, optional
        Return the linearized response :math:`\theta_0\cos\omega_0 t` instead of
        the exact one.

    Returns
    -------
    ndarray, with the shape of ``t``

    Examples
    --------
    >>> theta = pendulum_response([0.0], length=1.0, amplitude=0.5)
    >>> round(float(theta[0]), 12)
    0.5
    """
    t = _v.as_float_array(t, "t")
    _, theta0, w0 = _params(length, amplitude, gravity)
    if _v.boolean(linear, "linear"):
        return theta0 * np.cos(w0 * t)
    k = np.sin(abs(theta0) / 2)
    sn, _, _, _ = ellipj(ellipk(k * k) - w0 * t, k * k)
    return np.sign(theta0) * 2.0 * np.arcsin(np.clip(k * sn, -1.0, 1.0))


def pendulum_period(*, length, amplitude, gravity=STANDARD_GRAVITY):
    r"""Exact period :math:`4K(\sin^2(\theta_0/2))/\omega_0` in s (``ellipk`` takes the parameter m = k²).

    Parameters
    ----------
    length : float
        L in m.
    amplitude : float
        Release angle :math:`\theta_0` in rad, :math:`0 < |\theta_0| < \pi`.
    gravity : float, optional
        g in m/s².

    Returns
    -------
    float
        The period in s.

    Examples
    --------
    >>> round(pendulum_period(length=1.0, amplitude=1e-6, gravity=1.0) / (2 * np.pi), 9)
    1.0
    """
    _, theta0, w0 = _params(length, amplitude, gravity)
    return float(4.0 * ellipk(np.sin(theta0 / 2) ** 2) / w0)


def pendulum_energy(theta, theta_dot, *, length, gravity=STANDARD_GRAVITY):
    r"""Energy per unit mass, :math:`\tfrac12 L^2\dot\theta^2 + gL(1-\cos\theta)`, in J/kg.

    Constant along every exact trajectory: the check of a numerical solution.

    Parameters
    ----------
    theta, theta_dot : array_like
        Angle (rad) and angular velocity (rad/s); the two broadcast.
    length : float
        L in m.
    gravity : float, optional
        g in m/s².

    Returns
    -------
    ndarray
        Energy per unit mass in J/kg, with the broadcast shape of ``theta`` and ``theta_dot``.
    """
    length = _v.positive(_v.finite_scalar(length, "length"), "length")
    gravity = _v.positive(_v.finite_scalar(gravity, "gravity"), "gravity")
    theta = _v.as_float_array(theta, "theta")
    theta_dot = _v.as_float_array(theta_dot, "theta_dot")
    _v.broadcast_shape(theta=theta, theta_dot=theta_dot)
    with np.errstate(over="ignore", invalid="ignore"):
        energy = 0.5 * np.square(length * theta_dot) + np.float64(gravity) * length * (1.0 - np.cos(theta))
    if not np.all(np.isfinite(energy)):
        raise ValueError("the energy overflows the float range (1.8e308 J/kg): length, gravity or theta_dot is "
                         "too large for these units")
    return energy
