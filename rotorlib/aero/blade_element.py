r"""Blade element theory: section velocities and loads, rotor thrust and power (book Section 1.13).

A blade section at radius :math:`r = y/R` and azimuth ψ sees, in units of the
tip speed ΩR, the tangential and perpendicular velocities (Eqs. (1.91)-(1.92))

.. math::
    U_T = r + \mu\sin\psi, \qquad U_P = \lambda + r\beta' + \mu\beta\cos\psi,

the inflow angle :math:`\phi = \tan^{-1}(U_P/U_T)`, the angle of attack
:math:`\alpha = \theta - \phi`, and lift and drag per unit span
:math:`\tfrac12\rho c(\Omega R)^2(U_T^2 + U_P^2)(C_l, C_d)` (Eqs. (1.84)-(1.85)),
resolved normal and parallel to the disk (Eqs. (1.87)-(1.88)):

.. math::
    dF_z = dL\cos\phi - dD\sin\phi, \qquad dF_x = dL\sin\phi + dD\cos\phi .

Loads here are per unit span, in units of :math:`\tfrac12\rho c(\Omega R)^2`.
Integrating :math:`N_b` blades over span and azimuth gives
:math:`C_T = \frac{\sigma}{2}\,\overline{\int dF_z\,dr}` and
:math:`C_P = C_Q = \frac{\sigma}{2}\,\overline{\int dF_x\,r\,dr}`, the bar an
average over ψ.

.. rubric:: References

Ganguli & Panchore (2016), Section 1.13, Eqs. (1.84)-(1.92).
Johnson, *Helicopter Theory* (1980), Sections 2.4 and 5.2.
Leishman, *Principles of Helicopter Aerodynamics* (2002), Sections 3.2-3.3.
"""

from dataclasses import dataclass

import numpy as np

from .. import _validation as _v
from .._quadrature import gauss

__all__ = ["RotorCoefficients", "bemt_inflow", "rotor_coefficients", "section_loads", "section_velocities",
           "thrust_coefficient_linear"]


def _inflow_at(inflow, r, psi):
    shape = np.broadcast_shapes(np.shape(r), np.shape(psi))
    if callable(inflow):
        return _v.callback_values(inflow(r, psi), "inflow(r, psi)", shape)
    return np.broadcast_to(_v.bounded(inflow, "inflow", -1.0, 1.0), shape)


def section_velocities(r, psi, *, advance_ratio, inflow, flap=0.0, flap_rate=0.0):
    r"""Tangential and perpendicular velocities :math:`(U_T, U_P)` over ΩR, Eqs. (1.91)-(1.92).

    Parameters
    ----------
    r, psi : array_like
        Radius over R in [0, 1] and azimuth in rad (ψ = 0 downstream); broadcast together.
    advance_ratio : float
        μ in [0, 1].
    inflow : float or callable
        λ, uniform, or a function ``inflow(r, psi)`` such as :func:`~rotorlib.aero.linear_inflow`'s result.
    flap, flap_rate : float or array_like, optional
        Flap angle β (``|β|`` < π/2 rad) and its rate β' = dβ/dψ (``|β'|`` ≤ 10 per rad) of a rigid blade.

    Returns
    -------
    (ndarray, ndarray)
        :math:`U_T` and :math:`U_P` over ΩR, with the broadcast shape of the inputs.

    Examples
    --------
    >>> ut, up = section_velocities(0.5, np.pi / 2, advance_ratio=0.2, inflow=0.05)
    >>> round(float(ut), 12), round(float(up), 12)
    (0.7, 0.05)
    """
    r = _v.bounded_array(r, "r", 0.0, 1.0)
    psi = _v.as_float_array(psi, "psi")
    mu = _v.advance_ratio(advance_ratio)
    beta = _v.bounded_array(flap, "flap", -np.pi / 2, np.pi / 2)
    beta_rate = _v.bounded_array(flap_rate, "flap_rate", -10.0, 10.0)
    _v.broadcast_shape(r=r, psi=psi, flap=beta, flap_rate=beta_rate)
    ut = r + mu * np.sin(psi)
    up = _inflow_at(inflow, r, psi) + r * beta_rate + mu * beta * np.cos(psi)
    return ut, up


def section_loads(ut, up, pitch, *, lift_slope=2 * np.pi, drag_coefficient=0.0, small_angle=False):
    r"""Normal and in-plane section loads :math:`(dF_z, dF_x)`, Eqs. (1.84)-(1.88).

    In units of :math:`\tfrac12\rho c(\Omega R)^2` per unit span, for a
    section with :math:`C_l = a(\theta - \phi)` and constant :math:`C_d`.
    With ``small_angle`` the usual linearization :math:`\phi \approx U_P/U_T`,
    :math:`U^2 \approx U_T^2` gives :math:`dF_z = a(\theta U_T^2 - U_PU_T)` and
    :math:`dF_x = a(\theta U_TU_P - U_P^2) + C_dU_T^2`.

    In reverse flow (:math:`U_T < 0`, the inboard retreating side in forward
    flight) the trailing edge meets the air first. The full loads then
    measure the angle of attack from the chord whichever edge leads:
    :math:`\theta - \phi` is taken into :math:`[-\pi/2, \pi/2)`, so that
    the section behaves as a thin symmetric plate, whose loads reverse with
    the wind, :math:`dF(-U_T, -U_P) = -dF(U_T, U_P)`. The small-angle loads
    are the book's linearization and, as in the book, carry no reverse-flow
    correction: there :math:`\theta U_T^2` keeps its forward-flow sign.

    Parameters
    ----------
    ut, up : array_like
        Section velocities :math:`U_T, U_P` over ΩR (:func:`section_velocities`), each within ±10.
    pitch : array_like
        Section pitch θ in rad, ``|θ|`` < π/2.
    lift_slope : float, optional
        a, per rad, in [0.1, 10].
    drag_coefficient : float, optional
        Profile drag coefficient :math:`C_d` in [0, 2].
    small_angle : bool, optional
        Use the linearized loads.

    Returns
    -------
    (ndarray, ndarray)
        :math:`dF_z, dF_x` in units of :math:`\tfrac12\rho c(\Omega R)^2`.

    Examples
    --------
    >>> fz, fx = section_loads(1.0, 0.0, 0.1, lift_slope=6.0)
    >>> round(float(fz), 12), round(float(fx), 12)
    (0.6, 0.0)
    """
    ut, up = _v.bounded_array(ut, "ut", -10.0, 10.0), _v.bounded_array(up, "up", -10.0, 10.0)
    theta = _v.bounded_array(pitch, "pitch", -np.pi / 2, np.pi / 2)
    _v.broadcast_shape(ut=ut, up=up, pitch=theta)
    a = _v.bounded(lift_slope, "lift_slope", 0.1, 10.0, why="2π for a thin aerofoil")
    cd = _v.bounded(drag_coefficient, "drag_coefficient", 0.0, 2.0)
    small_angle = _v.boolean(small_angle, "small_angle")
    if small_angle:
        return a * (theta * ut * ut - up * ut), a * (theta * ut * up - up * up) + cd * ut * ut
    phi = np.arctan2(up, ut)
    alpha = np.mod(theta - phi + np.pi / 2, np.pi) - np.pi / 2  # from the chord, whichever edge leads
    q = ut * ut + up * up
    lift, drag = q * a * alpha, q * cd
    return lift * np.cos(phi) - drag * np.sin(phi), lift * np.sin(phi) + drag * np.cos(phi)


@dataclass(frozen=True, eq=False)
class RotorCoefficients:
    """Rotor thrust and power coefficients from blade element integration.

    Attributes
    ----------
    thrust : float
        C_T = T / (ρπR²(ΩR)²).
    power : float
        C_P = C_Q = P / (ρπR²(ΩR)³).
    """

    thrust: float
    power: float


def rotor_coefficients(*, solidity, collective, twist=0.0, cyclic_cos=0.0, cyclic_sin=0.0, advance_ratio=0.0,
                       inflow, lift_slope=2 * np.pi, drag_coefficient=0.0, root_cutout=0.0, small_angle=False,
                       flap=None, n_radial=40, n_azimuth=48):
    r"""Thrust and power coefficients by integrating the section loads over the disk.

    Pitch :math:`\theta = \theta_0 + \theta_{tw}r + \theta_{1c}\cos\psi + \theta_{1s}\sin\psi`
    (rad). Without ``flap`` the disk does not flap; with it, a rigid blade's
    flap angle β(ψ) and rate β'(ψ) enter :math:`U_P` (hub-plane loads).
    Gauss-Legendre in r and the trapezoidal rule in ψ (spectrally accurate for
    periodic integrands) integrate the polynomial-in-r, trigonometric-in-ψ loads
    of the small-angle theory exactly.

    Parameters
    ----------
    solidity : float
        σ = N_b c/(πR).
    collective, twist, cyclic_cos, cyclic_sin : float
        θ0, θtw (root to tip), θ1c, θ1s in rad.
    advance_ratio : float
    inflow : float or callable
        Uniform λ or ``inflow(r, psi)``.
    lift_slope, drag_coefficient : float
    root_cutout : float
        Inner radius over R where the blade begins, in [0, 1).
    small_angle : bool
        Use the linearized section loads.
    flap : callable, optional
        ``flap(psi, derivative)``: the flap angle β (derivative 0) and its rate
        β' (derivative 1), e.g. a :class:`~rotorlib.flap.PeriodicResponse`.
    n_radial, n_azimuth : int
        Quadrature points, each at most 2000.

    Returns
    -------
    RotorCoefficients

    Examples
    --------
    >>> c = rotor_coefficients(solidity=0.1, collective=0.1, inflow=0.05, lift_slope=6.0, small_angle=True)
    >>> round(c.thrust, 12)   # (σa/2)(θ0/3 - λ/2)
    0.0025
    """
    sigma = _v.bounded(solidity, "solidity", 1e-4, 1.0, why="real rotors: 0.03-0.15")
    cut = _v.bounded(root_cutout, "root_cutout", 0.0, 0.99)
    n_radial = _v.bounded_int(n_radial, "n_radial", 1, 2000)
    n_azimuth = _v.bounded_int(n_azimuth, "n_azimuth", 1, 2000)
    theta0, tw, t1c, t1s = _v.angles(collective=collective, twist=twist, cyclic_cos=cyclic_cos,
                                     cyclic_sin=cyclic_sin)
    if flap is not None:
        if not callable(flap):
            raise TypeError(f"flap must be callable as flap(psi, derivative), or None; got {flap!r}")
        _v.accepts(flap, "flap", 2, "psi, derivative")
    r, w = gauss(n_radial, cut, 1.0)
    psi = 2 * np.pi * np.arange(n_azimuth) / n_azimuth
    rr, pp = np.meshgrid(r, psi, indexing="ij")
    beta = beta_rate = 0.0
    if flap is not None:
        beta = _v.callback_values(flap(pp, 0), "flap(psi, 0)", pp.shape)
        beta_rate = _v.callback_values(flap(pp, 1), "flap(psi, 1)", pp.shape)
    ut, up = section_velocities(rr, pp, advance_ratio=advance_ratio, inflow=inflow, flap=beta, flap_rate=beta_rate)
    pitch = theta0 + tw * rr + t1c * np.cos(pp) + t1s * np.sin(pp)
    fz, fx = section_loads(ut, up, pitch, lift_slope=lift_slope, drag_coefficient=drag_coefficient,
                           small_angle=small_angle)
    thrust = 0.5 * sigma * float(w @ fz.mean(axis=1))
    power = 0.5 * sigma * float((w * r) @ fx.mean(axis=1))
    return RotorCoefficients(thrust=thrust, power=power)


def thrust_coefficient_linear(*, solidity, lift_slope, collective, twist=0.0, cyclic_sin=0.0, advance_ratio=0.0,
                              inflow):
    r"""Closed-form thrust coefficient of linear blade element theory.

    .. math::
        C_T = \frac{\sigma a}{2}\left[\theta_0\left(\frac13 + \frac{\mu^2}{2}\right)
        + \frac{\theta_{tw}}{4}(1 + \mu^2) + \frac{\mu\theta_{1s}}{2} - \frac{\lambda}{2}\right]

    for uniform inflow, small angles, no root cut-out and no flapping; in hover
    :math:`C_T = \frac{\sigma a}{2}\left(\frac{\theta_0}{3} + \frac{\theta_{tw}}{4} - \frac\lambda2\right)`.

    Parameters
    ----------
    solidity, lift_slope : float
        σ and a.
    collective, twist, cyclic_sin : float
        θ0, θtw and θ1s in rad.
    advance_ratio : float
        μ.
    inflow : float
        Uniform λ.

    Returns
    -------
    float
        :math:`C_T`.

    Examples
    --------
    >>> round(thrust_coefficient_linear(solidity=0.1, lift_slope=6.0, collective=0.1, inflow=0.05), 12)
    0.0025
    """
    sigma = _v.bounded(solidity, "solidity", 1e-4, 1.0, why="real rotors: 0.03-0.15")
    a = _v.bounded(lift_slope, "lift_slope", 0.1, 10.0, why="2π for a thin aerofoil")
    mu = _v.advance_ratio(advance_ratio)
    theta0, tw, t1s = _v.angles(collective=collective, twist=twist, cyclic_sin=cyclic_sin)
    lam = _v.bounded(inflow, "inflow", -1.0, 1.0)
    return 0.5 * sigma * a * (theta0 * (1 / 3 + mu * mu / 2) + tw * (1 + mu * mu) / 4 + mu * t1s / 2 - lam / 2)


def bemt_inflow(r, pitch, *, solidity, lift_slope=2 * np.pi, climb_ratio=0.0):
    r"""Inflow λ(r) of blade element momentum theory in hover or axial climb.

    Equating the thrust of an annulus from momentum,
    :math:`dC_T = 4\lambda(\lambda - \lambda_c)r\,dr`, and from blade elements,
    :math:`dC_T = \frac{\sigma a}{2}(\theta r^2 - \lambda r)\,dr`, gives

    .. math::
        \lambda(r) = \sqrt{\left(\frac{\sigma a}{16} - \frac{\lambda_c}{2}\right)^2 + \frac{\sigma a}{8}\theta r}
        - \left(\frac{\sigma a}{16} - \frac{\lambda_c}{2}\right),

    no tip loss (Leishman 2002, Eq. 3.59).

    Parameters
    ----------
    r : array_like
        Radii over R, in [0, 1].
    pitch : array_like
        θ at each ``r`` (rad), in [0, 100]: a section at negative pitch would need reverse flow; the
        ideal twist :math:`\theta_{tip}/r` grows large near the root, which the formula handles.
    solidity, lift_slope : float
        σ and a.
    climb_ratio : float, optional
        :math:`\lambda_c \ge 0` (0 in hover).

    Returns
    -------
    ndarray
        λ(r), with the broadcast shape of ``r`` and ``pitch``.

    Examples
    --------
    >>> lam = bemt_inflow([0.5, 1.0], [0.2, 0.1], solidity=0.1, lift_slope=6.0)
    >>> bool(abs(lam[0] - lam[1]) < 1e-15)   # ideal twist theta ~ 1/r: uniform inflow
    True
    """
    r = _v.bounded_array(r, "r", 0.0, 1.0)
    theta = _v.bounded_array(pitch, "pitch", 0.0, 100.0)   # large near the root for the ideal twist theta_tip/r
    _v.broadcast_shape(r=r, pitch=theta)
    sigma = _v.bounded(solidity, "solidity", 1e-4, 1.0, why="real rotors: 0.03-0.15")
    a = _v.bounded(lift_slope, "lift_slope", 0.1, 10.0, why="2π for a thin aerofoil")
    lc = _v.bounded(climb_ratio, "climb_ratio", 0.0, 1.0)
    half_b = sigma * a / 16 - lc / 2
    return np.sqrt(half_b * half_b + sigma * a * theta * r / 8) - half_b
