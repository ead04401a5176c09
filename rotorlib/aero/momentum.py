r"""Momentum theory: hover, climb and forward-flight inflow, linear inflow models (book Sections 1.10-1.12).

All quantities are nondimensional on the tip speed ΩR: the inflow ratio
:math:`\lambda = (V\sin\alpha + v_i)/\Omega R` (positive down through the
disk), the advance ratio :math:`\mu = V\cos\alpha/\Omega R`, and the thrust
coefficient :math:`C_T = T/(\rho\pi R^2(\Omega R)^2)`. The disk angle α follows
Glauert's model as drawn by Leishman (2002, Fig. 2.23) and the book's
Eq. (1.77): positive when the disk is tilted forward, so that the free stream
has a component :math:`V\sin\alpha` down through the disk and
:math:`\lambda = \mu\tan\alpha + \lambda_i`. A rotor pulling a helicopter
forward has α > 0 in this convention.

.. rubric:: References

Ganguli & Panchore (2016), Sections 1.10-1.12, Eqs. (1.62)-(1.83).
Johnson, *Helicopter Theory* (1980), Sections 2.3, 4.1 and 4.2.
Leishman, *Principles of Helicopter Aerodynamics* (2002), Sections 2.4-2.14 and 3.5.
"""

from dataclasses import dataclass

import numpy as np

from .. import _validation as _v
from .. import plotting
from ..exceptions import ConvergenceError

__all__ = [
    "INFLOW_MODELS",
    "MAX_THRUST_COEFFICIENT",
    "ConvergenceWarning",
    "InflowSolution",
    "LinearInflow",
    "climb_inflow",
    "forward_flight_inflow",
    "hover_inflow",
    "ideal_power_coefficient",
    "linear_inflow",
]


class ConvergenceWarning(RuntimeWarning):
    """Kept so that code catching it still runs: no rotorlib solver issues it any more. A solver that stops
    short of its tolerance raises :class:`rotorlib.exceptions.ConvergenceError` instead."""


@dataclass(frozen=True, eq=False)
class InflowSolution:
    """Uniform inflow ratio from Glauert's momentum equation, with its iteration record.

    Attributes
    ----------
    inflow : float
        λ = (V sin α + v_i)/(ΩR), positive down through the disk.
    induced : float
        λ_i = v_i/(ΩR), the induced part, λ - μ tan α.
    iterations : int
        Newton steps taken.
    converged : bool
        Whether ``|f(λ)|`` fell below the tolerance: always True, since the solver refuses otherwise (a
        :class:`~rotorlib.exceptions.ConvergenceError`); kept so that a record says so itself.
    residual : float
        ``|f(λ)|`` at the returned value.
    history : ndarray, shape (iterations + 1,)
        ``|f(λ_n)|`` from the starting value on: its quadratic fall is Newton's signature.
    """

    inflow: float
    induced: float
    iterations: int
    converged: bool
    residual: float
    history: np.ndarray


@dataclass(frozen=True, eq=False)
class LinearInflow:
    r"""Linear inflow :math:`\lambda(r, \psi) = \mu\tan\alpha + \lambda_i(1 + k_x r\cos\psi + k_y r\sin\psi)`.

    The free-stream part :math:`\mu\tan\alpha` is uniform over the disk; only
    the induced part :math:`\lambda_i` carries the gradients (Johnson 1980,
    Section 4.1; Leishman 2002, Section 3.5).

    Attributes
    ----------
    uniform : float
        μ tan α, the free-stream part (positive down through a disk tilted forward).
    induced : float
        λi, the mean induced inflow (momentum theory).
    kx, ky : float
        Longitudinal and lateral gradients of the induced part.
    model : str
        Name of the model that gave kx and ky.
    wake_skew : float
        Wake skew angle χ = atan(μ/λ) in rad, from the total mean inflow λ.
    """

    uniform: float
    induced: float
    kx: float
    ky: float
    model: str
    wake_skew: float

    @property
    def mean(self):
        """float: λ = μ tan α + λi, the disk average of the total inflow (the gradient terms average to zero)."""
        return self.uniform + self.induced

    @property
    def gradients(self):
        """(float, float): λi kx and λi ky, the coefficients of r cos ψ and r sin ψ in λ(r, ψ)."""
        return self.induced * self.kx, self.induced * self.ky

    def __call__(self, r, psi):
        """λ at radius ``r`` (over R, in [0, 1]) and azimuth ``psi`` (rad); the two broadcast.

        Parameters
        ----------
        r : float or array_like
            Radial position over R, each in [0, 1].
        psi : float or array_like
            Azimuth in rad (ψ = 0 downstream).

        Returns
        -------
        float or ndarray
            λ, with the broadcast shape of ``r`` and ``psi``.
        """
        r = _v.unit_interval(r, "r")
        psi = _v.as_float_array(psi, "psi")
        _v.broadcast_shape(r=r, psi=psi)
        gx, gy = self.gradients
        return self.uniform + self.induced + r * (gx * np.cos(psi) + gy * np.sin(psi))

    def plot(self, ax=None, *, title=None):
        """The inflow λ(r, ψ) over the rotor disk, seen from above (ψ = 0 downstream, advancing side right).

        Parameters
        ----------
        ax : matplotlib Axes (polar), optional
            Where to draw (default: a new figure).
        title : str, optional
            Axes title (default: the model's name).

        Returns
        -------
        matplotlib Axes
        """
        return plotting.disk_map(self, ax=ax, title=self.model if title is None else title, label="inflow λ")


#: The largest thrust coefficient accepted: real rotors stay below about 0.02; above 1 nothing is a rotor.
MAX_THRUST_COEFFICIENT = 1.0


def _thrust(thrust_coefficient):
    return _v.bounded(thrust_coefficient, "thrust_coefficient", 0.0, MAX_THRUST_COEFFICIENT,
                      why="real rotors stay below about 0.02")


def hover_inflow(thrust_coefficient):
    r"""Hover inflow ratio :math:`\lambda_h = \sqrt{C_T/2}` (Eq. (1.74) made nondimensional).

    From :math:`T = 2\rho A v_h^2`: the induced velocity that momentum
    conservation requires of an ideal actuator disk.

    Parameters
    ----------
    thrust_coefficient : float or array_like
        :math:`C_T \ge 0`.

    Returns
    -------
    float or ndarray
        λh, with the shape of ``thrust_coefficient``.

    Examples
    --------
    >>> float(hover_inflow(0.005))
    0.05
    """
    ct = _v.nonnegative(_v.as_float_array(thrust_coefficient, "thrust_coefficient"), "thrust_coefficient")
    if np.any(ct > MAX_THRUST_COEFFICIENT):
        raise ValueError(f"thrust_coefficient must lie in [0, {MAX_THRUST_COEFFICIENT:g}] (real rotors stay below "
                         f"about 0.02), got a largest value of {np.max(ct)!r}")
    return np.sqrt(np.asarray(ct) / 2.0)[()]


def climb_inflow(thrust_coefficient, *, climb_ratio):
    r"""Inflow ratio in axial climb, :math:`\lambda = \lambda_c/2 + \sqrt{(\lambda_c/2)^2 + C_T/2}`.

    Parameters
    ----------
    thrust_coefficient : float
        :math:`C_T \ge 0`.
    climb_ratio : float
        :math:`\lambda_c = V_c/\Omega R` in [0, 1] (momentum theory is not valid in
        descent, where the flow reverses through the disk).

    Returns
    -------
    float
        λ, the total inflow ratio through the disk.

    Examples
    --------
    >>> round(float(climb_inflow(0.005, climb_ratio=0.0)), 12)
    0.05
    """
    ct = _thrust(thrust_coefficient)
    lc = _v.bounded(climb_ratio, "climb_ratio", 0.0, 1.0, why="a climb faster than the tip speed is not a rotor")
    return float(0.5 * lc + np.sqrt(0.25 * lc * lc + 0.5 * ct))


def ideal_power_coefficient(thrust_coefficient, *, induced_power_factor=1.0):
    r"""Induced power coefficient in hover, :math:`C_P = \kappa C_T^{3/2}/\sqrt2`.

    Parameters
    ----------
    thrust_coefficient : float
        :math:`C_T \ge 0`.
    induced_power_factor : float, optional
        κ in [1, 10]: 1 for the ideal disk, about 1.15 for a real rotor.

    Returns
    -------
    float
        :math:`C_P` (induced part).

    Examples
    --------
    >>> round(float(ideal_power_coefficient(0.005)), 8)
    0.00025
    """
    ct = _thrust(thrust_coefficient)
    kappa = _v.bounded(induced_power_factor, "induced_power_factor", 1.0, 10.0, why="1 for an ideal disk, about 1.15 "
                       "for a real rotor")
    return kappa * ct**1.5 / np.sqrt(2.0)


def forward_flight_inflow(thrust_coefficient, *, advance_ratio, disk_angle=0.0, tol=1e-12, max_iter=50):
    r"""Uniform inflow in forward flight by Newton-Raphson on Glauert's equation (Eq. (1.83)).

    Solves

    .. math::
        f(\lambda) = \lambda - \mu\tan\alpha - \frac{C_T}{2\sqrt{\mu^2 + \lambda^2}} = 0,
        \qquad f'(\lambda) = 1 + \frac{C_T\,\lambda}{2(\mu^2+\lambda^2)^{3/2}},

    with :math:`\lambda_{n+1} = \lambda_n - f(\lambda_n)/f'(\lambda_n)` from the
    hover value :math:`\sqrt{C_T/2}` (plus :math:`\mu\tan\alpha`).

    Parameters
    ----------
    thrust_coefficient : float
        :math:`C_T \ge 0`.
    advance_ratio : float
        μ in [0, 1].
    disk_angle : float, optional
        α in rad, ``|α|`` < π/2 (positive: disk tilted forward, free stream down through it).
    tol : float, optional
        Stop when :math:`|f(\lambda)| \le` ``tol``; in [1e-15, 1e-3].
    max_iter : int, optional
        At most this many Newton steps, 1 to 1000.

    Returns
    -------
    InflowSolution

    Raises
    ------
    ConvergenceError
        When ``tol`` is not met in ``max_iter`` steps (the message gives the residual): no inflow is returned
        that the iteration cannot vouch for.

    References
    ----------
    Ganguli & Panchore (2016), Eqs. (1.77)-(1.83); Johnson (1980), Eq. (4.5).

    Examples
    --------
    >>> sol = forward_flight_inflow(0.005, advance_ratio=0.0)
    >>> round(sol.inflow, 12), sol.converged
    (0.05, True)
    """
    ct = _thrust(thrust_coefficient)
    mu = _v.advance_ratio(advance_ratio)
    alpha = _v.angle(disk_angle, "disk_angle")
    tol = _v.bounded(tol, "tol", 1e-15, 1e-3)
    max_iter = _v.positive_int(max_iter, "max_iter")
    if max_iter > 1000:
        raise ValueError(f"max_iter must be at most 1000 (Newton converges here in under 10 steps), got {max_iter}")
    climb = mu * np.tan(alpha)

    def f(lam):
        return lam - climb - ct / (2.0 * np.sqrt(mu * mu + lam * lam)) if ct > 0 else lam - climb

    lam = climb + np.sqrt(ct / 2.0)
    history = [abs(f(lam))]
    n = 0
    while history[-1] > tol and n < max_iter:
        slope = 1.0 + ct * lam / (2.0 * (mu * mu + lam * lam) ** 1.5)
        lam = lam - f(lam) / slope
        n += 1
        history.append(abs(f(lam)))
    if not history[-1] <= tol:
        raise ConvergenceError(f"forward_flight_inflow did not converge in max_iter = {max_iter} iterations "
                               f"(|f| = {history[-1]:.3g} > tol = {tol:g}) for C_T = {ct:g}, μ = {mu:g}, "
                               f"α = {alpha:g}: raise max_iter or tol")
    return InflowSolution(inflow=float(lam), induced=float(lam - climb), iterations=n, converged=True,
                          residual=float(history[-1]), history=np.array(history))


def _drees(mu, lam, chi):
    # (4/3)[(1 - 1.8 mu^2) sqrt(1 + (lam/mu)^2) - lam/mu], written as
    # (4/3)[tan(chi/2) - 1.8 mu^2 / sin(chi)] without cancellation at small mu;
    # tan(chi/2) = mu / (speed + lam) is 0 in hover, including zero thrust (speed = 0)
    speed = np.hypot(mu, lam)
    half = mu / (speed + lam) if speed + lam > 0 else 0.0
    return (4.0 / 3.0) * (half - 1.8 * mu * speed), -2.0 * mu


def _drees_book(mu, lam, chi):
    # the book's printed form, (4/3)(1 - 1.8 mu^2)(sqrt(1 + (lam/mu)^2) - lam/mu)
    return (4.0 / 3.0) * (1.0 - 1.8 * mu * mu) * np.tan(chi / 2.0), -2.0 * mu


#: Linear inflow models: name -> (kx, ky) as functions of μ, λ0 and the wake skew χ = atan(μ/λ0).
INFLOW_MODELS = {
    "drees": _drees,                                                     # Drees (1949), via Johnson (1980)
    "drees-book": _drees_book,                                           # Ganguli & Panchore (2016), Sec. 1.11
    "coleman": lambda mu, lam, chi: (np.tan(chi / 2.0), 0.0),            # Coleman, Feingold & Stempin (1945)
    "white-blake": lambda mu, lam, chi: (np.sqrt(2.0) * np.sin(chi), 0.0),  # White & Blake (1979)
    "pitt-peters": lambda mu, lam, chi: (15.0 * np.pi / 23.0 * np.tan(chi / 2.0), 0.0),  # Pitt & Peters (1981)
    "howlett": lambda mu, lam, chi: (np.sin(chi) ** 2, 0.0),             # Howlett (1981)
    "uniform": lambda mu, lam, chi: (0.0, 0.0),
}


def linear_inflow(thrust_coefficient, *, advance_ratio, disk_angle=0.0, model="drees"):
    r"""Linear inflow :math:`\lambda(r, \psi) = \mu\tan\alpha + \lambda_i(1 + k_xr\cos\psi + k_yr\sin\psi)`.

    The free-stream part :math:`\mu\tan\alpha` is the same everywhere on the
    disk; the induced part :math:`\lambda_i` (its mean from Glauert's momentum
    equation, :func:`forward_flight_inflow`) is stronger at the rear of the disk
    than at the front, which the gradients :math:`k_x, k_y` describe (Johnson 1980,
    Section 4.1, Eq. 4.34; Leishman 2002, Section 3.5). The gradients depend on the wake skew
    angle :math:`\chi = \tan^{-1}(\mu/\lambda)`, with λ the total mean inflow:

    ===============  ===================================================================================  ==============
    model            :math:`k_x`                                                                          :math:`k_y`
    ===============  ===================================================================================  ==============
    ``drees``        :math:`\tfrac43\left[(1 - 1.8\mu^2)\sqrt{1 + (\lambda/\mu)^2} - \lambda/\mu\right]`  :math:`-2\mu`
    ``drees-book``   :math:`\tfrac43(1 - 1.8\mu^2)\left[\sqrt{1 + (\lambda/\mu)^2} - \lambda/\mu\right]`  :math:`-2\mu`
    ``coleman``      :math:`\tan(\chi/2)`                                                                 0
    ``white-blake``  :math:`\sqrt2\sin\chi`                                                               0
    ``pitt-peters``  :math:`\tfrac{15\pi}{23}\tan(\chi/2)`                                                0
    ``howlett``      :math:`\sin^2\chi`                                                                   0
    ``uniform``      0                                                                                    0
    ===============  ===================================================================================  ==============

    The default ``drees`` is Drees' formula as given by Johnson (1980) and
    Leishman (2002), who write it as
    :math:`\tfrac43(1 - \cos\chi - 1.8\mu^2)/\sin\chi`; the two are the same
    expression. The book prints the factor :math:`(1 - 1.8\mu^2)` on both
    terms (``drees-book``), which differs by :math:`2.4\mu\lambda`; both are
    offered so that the difference can be seen. ψ = 0 points downstream, and
    ψ = π/2 is the advancing side.

    Parameters
    ----------
    thrust_coefficient : float
        :math:`C_T` in [0, 1].
    advance_ratio : float
        μ in [0, 1].
    disk_angle : float, optional
        α in rad (positive: disk tilted forward).
    model : str
        One of :data:`INFLOW_MODELS`.

    Returns
    -------
    LinearInflow
        ``.uniform`` (μ tan α), ``.induced`` (λi), ``.kx``, ``.ky``, ``.mean``
        (λ); callable as ``inflow(r, psi)``.

    Examples
    --------
    >>> lin = linear_inflow(0.005, advance_ratio=0.0)
    >>> lin.kx, lin.ky
    (0.0, 0.0)
    """
    if not isinstance(model, str) or model not in INFLOW_MODELS:
        raise ValueError(f"model must be one of {', '.join(repr(m) for m in INFLOW_MODELS)}; got {model!r}")
    sol = forward_flight_inflow(thrust_coefficient, advance_ratio=advance_ratio, disk_angle=disk_angle)
    mu, lam = float(advance_ratio), sol.inflow
    chi = float(np.arctan2(mu, lam))
    kx, ky = INFLOW_MODELS[model](mu, lam, chi)
    # + 0.0 turns the -0.0 of ky = -2 mu in hover into 0.0
    return LinearInflow(uniform=lam - sol.induced, induced=sol.induced, kx=float(kx) + 0.0, ky=float(ky) + 0.0,
                        model=model, wake_skew=chi)
