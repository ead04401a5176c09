r"""Single degree of freedom: free and forced responses (book Sections 1.1-1.4).

The spring-mass-damper

.. math:: m\ddot x + c\dot x + kx = P_0 \sin\omega t

is written with the natural frequency :math:`\omega_n = \sqrt{k/m}` (rad/s),
the damping ratio :math:`\zeta = c / (2\sqrt{km})` and the frequency ratio
:math:`\beta = \omega/\omega_n`. Time ``t`` is in seconds, frequencies in
rad/s; displacement has the units of ``x0`` and ``force_amplitude/stiffness``.

Every response here is an exact closed form, written so that it stays accurate
where the textbook form loses digits: through critical damping
(:math:`\zeta \to 1`, where the over- and under-damped formulas both divide by
:math:`\sqrt{|1-\zeta^2|}`) and through undamped resonance
(:math:`\beta \to 1`, where the particular solution divides by
:math:`1-\beta^2`).

.. rubric:: References

Ganguli & Panchore (2016), Sections 1.1-1.4, Eqs. (1.2)-(1.21).
Rao, *Mechanical Vibrations* (2004), Chapters 2-3.
"""

from dataclasses import dataclass

import numpy as np

from .. import _validation as _v
from .. import plotting

__all__ = [
    "FrequencyResponse",
    "amplification_factor",
    "damping_regime",
    "forced_response",
    "free_response",
    "frequency_response",
    "peak_amplification",
    "phase_angle",
]


def _times(t):
    t = _v.as_float_array(t, "t")
    if np.any(t < 0):
        raise ValueError("t must be non-negative (time measured from the initial conditions)")
    return t


def _oscillator(t, natural_frequency, damping_ratio, x0, v0):
    """Validated (t, wn, zeta, x0, v0) shared by the free and forced responses."""
    return (
        _times(t),
        _v.positive(_v.finite_scalar(natural_frequency, "natural_frequency"), "natural_frequency"),
        _v.nonnegative(_v.finite_scalar(damping_ratio, "damping_ratio"), "damping_ratio"),
        _v.finite_scalar(x0, "x0"),
        _v.finite_scalar(v0, "v0"),
    )


def _finite_or_refuse(x, **inputs):
    """The response if every value is finite; else a refusal naming the inputs that drove it out of range."""
    if np.all(np.isfinite(x)):
        return x
    named = ", ".join(f"{k}={v!r}" for k, v in inputs.items())
    raise ValueError(f"the response overflows the float range (|x| < 1.8e308) for {named}: "
                     "scale the problem (units) so that these products stay in range")


def damping_regime(*, damping_ratio):
    """Name the regime of a damping ratio: ``"undamped"``, ``"underdamped"``,
    ``"critically damped"`` or ``"overdamped"``.

    Parameters
    ----------
    damping_ratio : float
        ζ ≥ 0.

    Returns
    -------
    str

    Examples
    --------
    >>> damping_regime(damping_ratio=0.2)
    'underdamped'
    """
    zeta = _v.nonnegative(_v.finite_scalar(damping_ratio, "damping_ratio"), "damping_ratio")
    if zeta == 0:
        return "undamped"
    if zeta < 1:
        return "underdamped"
    return "critically damped" if zeta == 1 else "overdamped"


def _free(t, wn, zeta, x0, v0):
    """Exact free response on validated inputs (shared with the forced case)."""
    a = wn * (np.sqrt(abs(1.0 - zeta)) * np.sqrt(1.0 + zeta))  # damped frequency, or decay split; no zeta**2
    b = v0 + zeta * wn * x0
    if zeta < 1.0:
        # e^{-zeta wn t} (x0 cos at + b sin(at)/a); sin(at)/a = t sinc, exact as a -> 0
        return np.exp(-zeta * wn * t) * (x0 * np.cos(a * t) + b * t * np.sinc(a * t / np.pi))
    # zeta >= 1: e^{-zeta wn t} cosh(at) and sinh(at)/a rewritten with the slow
    # root r1 = -wn/(zeta + sqrt(zeta^2 - 1)) (no cancellation, no overflow).
    r1 = -wn / (zeta + np.sqrt(zeta - 1.0) * np.sqrt(zeta + 1.0))
    r2 = -zeta * wn - a
    y = 2.0 * a * t
    with np.errstate(invalid="ignore", divide="ignore"):
        g = np.where(y > 0, -np.expm1(-y) / np.where(y > 0, y, 1.0), 1.0)  # (1 - e^-y)/y
    return x0 * 0.5 * (np.exp(r1 * t) + np.exp(r2 * t)) + b * t * np.exp(r1 * t) * g


def free_response(t, *, natural_frequency, damping_ratio=0.0, x0=0.0, v0=0.0):
    r"""Free vibration x(t) of a spring-mass(-damper) from x(0) = x0, x'(0) = v0.

    .. math::
        x(t) = e^{-\zeta\omega_n t}\left[x_0\cos\omega_d t
               + \frac{v_0 + \zeta\omega_n x_0}{\omega_d}\sin\omega_d t\right],
        \qquad \omega_d = \omega_n\sqrt{1-\zeta^2},

    for :math:`\zeta < 1` (Eq. (1.3) when :math:`\zeta = 0`, Eq. (1.10)
    otherwise); :math:`e^{-\omega_n t}[x_0 + (v_0 + \omega_n x_0)t]` at
    critical damping; and the sum of two decaying exponentials (Eq. (1.9)) when
    overdamped. The three forms are evaluated so that the result is smooth
    and accurate through :math:`\zeta = 1`.

    Parameters
    ----------
    t : array_like
        Times in s, non-negative, any shape.
    natural_frequency : float
        :math:`\omega_n = \sqrt{k/m}` in rad/s, positive.
    damping_ratio : float, optional
        :math:`\zeta \ge 0`.
    x0, v0 : float, optional
        Initial displacement and velocity.

    Returns
    -------
    ndarray
        x(t), with the shape of ``t``.

    References
    ----------
    Ganguli & Panchore (2016), Eqs. (1.2)-(1.10).

    Examples
    --------
    >>> x = free_response([0.0, 1.0], natural_frequency=2.0, x0=1.0)
    >>> [round(float(v), 6) for v in x]
    [1.0, -0.416147]
    """
    t, wn, zeta, x0, v0 = _oscillator(t, natural_frequency, damping_ratio, x0, v0)
    with np.errstate(over="ignore", invalid="ignore"):
        x = _free(t, wn, zeta, x0, v0)
    return _finite_or_refuse(x, t=f"up to {np.max(t, initial=0.0):g}", natural_frequency=wn, damping_ratio=zeta,
                             x0=x0, v0=v0)


def forced_response(
    t,
    *,
    natural_frequency,
    stiffness,
    force_amplitude,
    forcing_frequency,
    damping_ratio=0.0,
    x0=0.0,
    v0=0.0,
):
    r"""Total response to :math:`P_0\sin\omega t` from the given initial conditions.

    With the static deflection :math:`x_s = P_0/k` and :math:`\beta = \omega/\omega_n`
    the steady-state part is (Eqs. (1.20)-(1.21))

    .. math::
        x_p = x_s\,D\,\sin(\omega t - \phi), \qquad
        D = \frac{1}{\sqrt{(1-\beta^2)^2 + (2\zeta\beta)^2}}, \qquad
        \tan\phi = \frac{2\zeta\beta}{1-\beta^2},

    and the free response (:func:`free_response`) is added so that
    :math:`x(0) = x_0`, :math:`\dot x(0) = v_0`. Undamped, the forced part
    from rest is :math:`x_s(\sin\omega t - \beta\sin\omega_n t)/(1-\beta^2)`
    (Eq. (1.16)); it is evaluated in a form that never divides by
    :math:`1-\beta^2` and tends to the resonant response
    :math:`\tfrac{x_s}{2}(\sin\omega_n t - \omega_n t\cos\omega_n t)` as
    :math:`\beta \to 1`.

    Parameters
    ----------
    t : array_like
        Times in s, non-negative.
    natural_frequency : float
        :math:`\omega_n` in rad/s, positive.
    stiffness : float
        k, positive (force per displacement).
    force_amplitude : float
        :math:`P_0` (any sign).
    forcing_frequency : float
        :math:`\omega` in rad/s, non-negative.
    damping_ratio : float, optional
        :math:`\zeta \ge 0`.
    x0, v0 : float, optional
        Initial displacement and velocity.

    Returns
    -------
    ndarray
        x(t), with the shape of ``t``.

    References
    ----------
    Ganguli & Panchore (2016), Eqs. (1.12)-(1.21).

    Examples
    --------
    >>> x = forced_response([0.0, 0.5], natural_frequency=1.0, stiffness=1.0,
    ...                     force_amplitude=1.0, forcing_frequency=1.0)
    >>> round(float(x[1]), 6)   # resonance: (sin t - t cos t)/2
    0.020317
    """
    t, wn, zeta, x0, v0 = _oscillator(t, natural_frequency, damping_ratio, x0, v0)
    k = _v.positive(_v.finite_scalar(stiffness, "stiffness"), "stiffness")
    p0 = _v.finite_scalar(force_amplitude, "force_amplitude")
    w = _v.nonnegative(_v.finite_scalar(forcing_frequency, "forcing_frequency"), "forcing_frequency")

    inputs = dict(t=f"up to {np.max(t, initial=0.0):g}", natural_frequency=wn, stiffness=k, force_amplitude=p0,
                  forcing_frequency=w, damping_ratio=zeta)
    with np.errstate(over="ignore", invalid="ignore"):
        xs = np.float64(p0) / k
        beta = np.float64(w) / wn
        if zeta == 0.0:
            # x_s/(1+beta) [sin wn t - wn t cos((w+wn)t/2) sinc((beta-1) wn t/2)]
            delta = 0.5 * (w - wn) * t
            forced = xs / (1.0 + beta) * (
                np.sin(wn * t) - wn * t * np.cos(0.5 * (w + wn) * t) * np.sinc(delta / np.pi)
            )
            return _finite_or_refuse(forced + _free(t, wn, 0.0, x0, v0), **inputs)
        # steady part x_s D sin(wt - phi), with D and phi evaluated where they cannot overflow
        amp = xs * float(amplification_factor(beta, damping_ratio=zeta))
        phi = float(phase_angle(beta, damping_ratio=zeta))
        c_sin, c_cos = amp * np.cos(phi), -amp * np.sin(phi)
        steady = c_sin * np.sin(w * t) + c_cos * np.cos(w * t)
        return _finite_or_refuse(steady + _free(t, wn, zeta, x0 - c_cos, v0 - c_sin * w), **inputs)


def _ratios(frequency_ratio, damping_ratio):
    beta = _v.nonnegative(_v.as_float_array(frequency_ratio, "frequency_ratio"), "frequency_ratio")
    zeta = _v.nonnegative(_v.as_float_array(damping_ratio, "damping_ratio"), "damping_ratio")
    _v.broadcast_shape(frequency_ratio=beta, damping_ratio=zeta)  # fail early, naming both
    return beta, zeta


def _scalar_if_0d(array):
    return array[()] if array.ndim == 0 else array


def amplification_factor(frequency_ratio, *, damping_ratio):
    r"""Dynamic amplification factor :math:`D(\beta, \zeta)` (Eq. (1.21)).

    .. math:: D = \frac{1}{\sqrt{(1-\beta^2)^2 + (2\zeta\beta)^2}}

    the steady amplitude over the static deflection :math:`P_0/k`. Broadcasts
    over arrays; the undamped resonance :math:`\beta = 1, \zeta = 0` gives
    ``inf`` (the limit), without a warning.

    Parameters
    ----------
    frequency_ratio : array_like
        :math:`\beta = \omega/\omega_n \ge 0`.
    damping_ratio : array_like
        :math:`\zeta \ge 0`.

    Returns
    -------
    float or ndarray
        D, with the broadcast shape of the inputs.

    References
    ----------
    Ganguli & Panchore (2016), Eq. (1.21), Fig. 1.7.

    Examples
    --------
    >>> float(amplification_factor(1.0, damping_ratio=0.1))
    5.0
    """
    beta, zeta = _ratios(frequency_ratio, damping_ratio)
    with np.errstate(over="ignore", divide="ignore"):  # huge beta or zeta: den = inf, D = 0, the limit
        # (1 - beta^2)^2 + (2 zeta beta)^2 with as few temporaries as possible
        den = np.array(np.square(1.0 - np.square(beta)) + np.square(2.0 * zeta * beta), copy=None, ndmin=0)
        np.sqrt(den, out=den)
        return _scalar_if_0d(np.divide(1.0, den, out=den))


def phase_angle(frequency_ratio, *, damping_ratio):
    r"""Phase lag :math:`\phi(\beta, \zeta)` of the steady response, radians in [0, π].

    .. math:: \phi = \operatorname{atan2}\!\left(2\zeta\beta,\; 1-\beta^2\right)

    (Eq. (1.21)). Undamped, the response is in phase below resonance (0) and in
    antiphase above it (π); at :math:`\beta = 1, \zeta = 0` the value
    returned is π/2, the limit as :math:`\zeta \to 0^+`.

    Parameters
    ----------
    frequency_ratio : array_like
        :math:`\beta \ge 0`.
    damping_ratio : array_like
        :math:`\zeta \ge 0`.

    Returns
    -------
    float or ndarray
        φ in radians, with the broadcast shape of the inputs.

    Examples
    --------
    >>> round(float(phase_angle(1.0, damping_ratio=0.3)), 12) == round(float(np.pi / 2), 12)
    True
    """
    beta, zeta = _ratios(frequency_ratio, damping_ratio)
    # atan2(2 zeta beta, 1 - beta^2) with both arguments divided by beta > 0: nothing overflows for huge beta
    with np.errstate(divide="ignore", over="ignore"):
        safe = np.where(beta > 0, beta, 1.0)
        phi = np.where(beta > 0, np.arctan2(2.0 * zeta, 1.0 / safe - safe), 0.0)
    phi = np.where((zeta == 0) & (beta == 1), 0.5 * np.pi, phi)
    return _scalar_if_0d(phi)


def peak_amplification(*, damping_ratio):
    r"""Location and height of the resonance peak of :math:`D(\beta)`.

    For :math:`0 < \zeta < 1/\sqrt 2` the maximum is at
    :math:`\beta_p = \sqrt{1-2\zeta^2}` with
    :math:`D_p = 1/(2\zeta\sqrt{1-\zeta^2})`; for larger damping D decreases
    monotonically from its maximum D = 1 at β = 0. Undamped, the peak is
    infinite at β = 1.

    Parameters
    ----------
    damping_ratio : float
        ζ ≥ 0.

    Returns
    -------
    (float, float)
        :math:`(\beta_p, D_p)`.

    Examples
    --------
    >>> peak_amplification(damping_ratio=0.5)
    (0.7071067811865476, 1.1547005383792517)
    """
    zeta = _v.nonnegative(_v.finite_scalar(damping_ratio, "damping_ratio"), "damping_ratio")
    if zeta == 0:
        return 1.0, float("inf")
    if 2.0 * zeta * zeta >= 1.0:
        return 0.0, 1.0
    return float(np.sqrt(1.0 - 2.0 * zeta * zeta)), float(1.0 / (2.0 * zeta * np.sqrt(1.0 - zeta * zeta)))


@dataclass(frozen=True, eq=False)
class FrequencyResponse:
    """Steady-state amplification and phase of a damped SDOF system.

    Attributes
    ----------
    frequency_ratio : ndarray, shape (n,)
        β = ω/ω_n.
    damping_ratio : ndarray, shape (m,)
        ζ, one row of the tables per value.
    amplification : ndarray, shape (m, n)
        Dynamic amplification factor D (dimensionless), Eq. (1.21).
    phase : ndarray, shape (m, n)
        Phase lag φ in radians, in [0, π].
    """

    frequency_ratio: np.ndarray
    damping_ratio: np.ndarray
    amplification: np.ndarray
    phase: np.ndarray

    @property
    def peak_ratio(self):
        """ndarray, shape (m,): grid β at which D is largest, per damping ratio."""
        return self.frequency_ratio[np.argmax(self.amplification, axis=1)]

    def plot(self, ax=None, *, phase=True):
        """Draw D(β) (the book's Fig. 1.7) and, if ``phase``, φ(β) below it.

        Parameters
        ----------
        ax : Axes or pair of Axes, optional
            Where to draw (a pair, amplification then phase, when ``phase``); new ones when None.
        phase : bool
            Also draw the phase angle φ(β) in degrees.

        Returns
        -------
        matplotlib Axes, or a pair of them when ``phase`` is true
        """
        return plotting.frequency_response(self, ax=ax, phase=phase)


def frequency_response(frequency_ratio, *, damping_ratio):
    """Amplification factor and phase on a grid of frequency and damping ratios.

    Parameters
    ----------
    frequency_ratio : array_like, shape (n,)
        β values, non-negative (a scalar is taken as one value).
    damping_ratio : array_like, shape (m,)
        ζ values, non-negative (a scalar is taken as one value).

    Returns
    -------
    FrequencyResponse
        ``.amplification`` and ``.phase`` of shape (m, n); ``.plot()`` draws
        the book's Fig. 1.7 (and the phase below it).

    Examples
    --------
    >>> fr = frequency_response([0.0, 1.0], damping_ratio=[0.1, 0.5])
    >>> fr.amplification.shape
    (2, 2)
    """
    beta = np.atleast_1d(_v.nonnegative(_v.as_float_array(frequency_ratio, "frequency_ratio"), "frequency_ratio"))
    zeta = _v.nonnegative(_v.as_float_array(damping_ratio, "damping_ratio"), "damping_ratio")
    if beta.ndim != 1 or beta.size == 0:
        raise ValueError(f"frequency_ratio must be a non-empty 1-D array, got shape {beta.shape}")
    zeta = np.atleast_1d(zeta)
    if zeta.ndim != 1:
        raise ValueError(f"damping_ratio must be a scalar or a 1-D array, got shape {zeta.shape}")
    grid_z, grid_b = zeta[:, None], beta[None, :]
    return FrequencyResponse(
        frequency_ratio=beta,
        damping_ratio=zeta,
        amplification=np.asarray(amplification_factor(grid_b, damping_ratio=grid_z)),
        phase=np.asarray(phase_angle(grid_b, damping_ratio=grid_z)),
    )
