r"""Beyond the book: moment trim, the collective and cyclic pitch for a thrust with no hub moment.

:func:`trim` -- Newton's method with a finite-difference Jacobian, each evaluation a
:func:`~rotorlib.rotor.forward_flight.forward_flight_response` (all on the rotor's one modal basis) and its
:func:`~rotorlib.rotor.loads.root_loads`.
"""

from dataclasses import dataclass, field

import numpy as np

from .. import _validation as _v
from ..aero import forward_flight_inflow
from ..exceptions import ConvergenceError
from ._common import MAX_ADVANCE_RATIO, check_rotor
from .forward_flight import INFLOWS, forward_flight_response
from .loads import root_loads
from .model import MAX_MODES, FlightCase

__all__ = ["TrimResult", "trim"]


@dataclass(frozen=True, eq=False)
class TrimResult:
    r"""Controls that fly the rotor at a thrust with no hub moment (from :func:`trim`).

    Attributes
    ----------
    case : FlightCase
        The trimmed case: μ, θ0 (at 0.75R), θtw, θ1c, θ1s and the disk angle α.
    response : ForwardFlightResponse
        The blade's response at the trimmed controls.
    residual : ndarray, shape (3,)
        :math:`C_T/C_T^* - 1` and the two trim moments over the mean root shear at the solution (see :func:`trim`;
        for a hinged blade without offset the 1/rev tip flapping, over R).
    iterations : int
        Newton steps taken.
    history : ndarray, shape (iterations + 1, 4)
        θ0, θ1c, θ1s (rad) and the largest ``|residual|`` before each step and at the end.
    """

    case: object
    response: object = field(repr=False)
    residual: np.ndarray
    iterations: int
    history: np.ndarray = field(repr=False)

    @property
    def controls(self):
        """(float, float, float): θ0 at 0.75R, θ1c and θ1s in rad."""
        return self.case.collective, self.case.cyclic_cos, self.case.cyclic_sin

    @property
    def convergence_rates(self):
        """ndarray: the order estimates log(r_{k+1}/r_k) / log(r_k/r_{k-1}) of successive largest residuals r_k (2 for
        quadratic convergence once the start is close; empty with fewer than three residuals)."""
        r = self.history[:, 3]
        r = r[r > 0]
        return np.log(r[2:] / r[1:-1]) / np.log(r[1:-1] / r[:-2]) if r.size > 2 else np.array([])


def _trim_moments(response, scale):
    """The 1/rev cos and sin parts of the blade's moment about the hub centre, M + eS (force summation), over
    ``scale``; for a hinged blade without offset, whose hub takes no moment, of the tip deflection (over R): zero
    first-harmonic flapping relative to the shaft."""
    if response.rotor.root == "hinged" and response.rotor.hub_offset == 0:
        _, cos, sin = response.harmonics(n_harmonics=1)
        return float(cos[0]), float(sin[0])
    loads = root_loads(response)
    c1 = loads.harmonics[1, 1] + response.rotor.hub_offset * loads.harmonics[1, 0]
    return float(c1.real) / scale, float(-c1.imag) / scale


def trim(rotor, *, advance_ratio, thrust_coefficient, disk_angle, inflow="uniform", twist=-0.13962634015954636,
         n_modes=5, tol=1e-10, max_iter=20):
    r"""Moment trim: the collective and cyclic pitch that give the thrust ``thrust_coefficient`` with zero mean hub
    pitch and roll moments, by Newton's method with a finite-difference Jacobian.

    The mean hub moments of N blades are :math:`(N/2)(M_{1s}, -M_{1c})` with :math:`M_{1c}, M_{1s}` the 1/rev
    harmonics of each blade's moment about the hub centre, :math:`M + eS` (:func:`hub_loads`), so the trim
    conditions, made dimensionless by the target and by the mean root shear :math:`S_0 = \gamma JC_T^*/(a\sigma)`
    (:math:`J = I_b/m_0R^3`), are

    .. math::
        C_T/C_T^* - 1 = 0, \qquad M_{1c}/S_0 = 0, \qquad M_{1s}/S_0 = 0,

    each evaluation a :func:`forward_flight_response` (its own inflow loop to 1e-13) and :func:`root_loads`. A
    hinged blade without offset passes no moment to the hub whatever the controls; for it the conditions are zero
    1/rev flapping of the tip relative to the shaft, the classical trim of an articulated rotor. The start is
    :math:`\theta_{.75} = (2C_T^*/\sigma a + \lambda/2)/(1/3 + \mu^2/2)` with the momentum inflow at :math:`C_T^*`
    and no cyclic. The Jacobian is taken by forward differences of 1e-6 rad; as the response is nearly linear in
    the controls, Newton converges in two or three steps.

    Parameters
    ----------
    rotor : Rotor
        From :mod:`rotorlib.examples`.
    advance_ratio : float
        μ in [0, 0.5] (the range of :func:`forward_flight_response`).
    thrust_coefficient : float
        The target :math:`C_T^*`, in [1e-5, 0.05] (C_T/σ of a real rotor stays below about 0.15).
    disk_angle : float
        α in rad, positive with the disk tilted forward (the book's shaft angle αs = −α), as in
        :class:`~rotorlib.examples.FlightCase`.
    inflow : {"uniform", "linear"}, optional
        The inflow of :func:`forward_flight_response`.
    twist : float, optional
        θtw in rad, held fixed (default −8°, the book's cases).
    n_modes : int, optional
        Flap modes of the response, 1 to 20.
    tol : float, optional
        Stop when the largest ``|residual|`` (dimensionless, above) is below it, in [1e-11, 1e-4].
    max_iter : int, optional
        Most Newton steps, 1 to 100.

    Returns
    -------
    TrimResult

    Raises
    ------
    ValueError
        For bad arguments, and when the controls leave the range of the air loads (the message gives the last
        controls and the residual).
    ConvergenceError
        When Newton does not converge in ``max_iter`` steps, or its Jacobian is singular (a ``ValueError`` too).

    Examples
    --------
    >>> from rotorlib.examples import hingeless_rotor
    >>> t = trim(hingeless_rotor(), advance_ratio=0.3, thrust_coefficient=0.0057, disk_angle=0.068)
    >>> bool(np.max(np.abs(t.residual)) < 1e-10), t.iterations < 6
    (True, True)
    """
    check_rotor(rotor)
    mu = _v.advance_ratio(advance_ratio, maximum=MAX_ADVANCE_RATIO, why="the range of forward_flight_response")
    target = _v.bounded(thrust_coefficient, "thrust_coefficient", 1e-5, 0.05,
                        why="C_T/σ of a real rotor stays below about 0.15")
    alpha = _v.angle(disk_angle, "disk_angle")
    twist = _v.angle(twist, "twist")
    inflow = _v.choice(inflow, "inflow", INFLOWS)
    tol = _v.bounded(tol, "tol", 1e-11, 1e-4)
    max_iter = _v.bounded_int(max_iter, "max_iter", 1, 100)
    n_modes = _v.bounded_int(n_modes, "n_modes", 1, MAX_MODES)
    if not abs(mu * np.tan(alpha)) <= 0.5:
        raise ValueError(f"disk_angle = {alpha:g} rad gives a free-stream inflow μ tan α = "
                         f"{mu * np.tan(alpha):.3g} through the disk; at most 0.5 in magnitude is accepted")
    # the mean root shear at the target thrust, γ J C_T*/(aσ): the moments' scale
    shear_scale = rotor.lock_number * rotor.flap_inertia * target / (rotor.lift_slope * rotor.solidity)

    def case_of(x):
        return FlightCase(advance_ratio=mu, collective=x[0], twist=twist, cyclic_cos=x[1], cyclic_sin=x[2],
                          disk_angle=alpha)

    def evaluate(x):
        response = forward_flight_response(rotor, case_of(x), inflow=inflow, n_modes=n_modes, tol=1e-12)
        return np.array([response.thrust_coefficient / target - 1, *_trim_moments(response, shear_scale)]), response

    def unreachable(x, residual, why, error=ValueError):
        shown = "unknown" if residual is None else f"{np.max(np.abs(residual)):.3g}"
        return error(f"trim could not reach thrust_coefficient = {target:g} at advance_ratio = {mu:g}, "
                     f"disk_angle = {alpha:g}: {why}; last controls θ0 = {np.degrees(x[0]):.3f}°, "
                     f"θ1c = {np.degrees(x[1]):.3f}°, θ1s = {np.degrees(x[2]):.3f}°, largest residual {shown}")

    lam = forward_flight_inflow(target, advance_ratio=mu, disk_angle=alpha).inflow
    x = np.array([(2 * target / (rotor.solidity * rotor.lift_slope) + lam / 2) / (1 / 3 + mu * mu / 2), 0.0, 0.0])
    step = 1e-6
    history, residual = [], None
    for iteration in range(max_iter + 1):
        try:
            residual, response = evaluate(x)
        except ValueError as exc:
            raise unreachable(x, residual, f"the response failed ({exc})") from None
        history.append([*x, float(np.max(np.abs(residual)))])
        if history[-1][3] <= tol:
            break
        if iteration == max_iter:
            raise unreachable(x, residual, f"no convergence in max_iter = {max_iter} Newton steps", ConvergenceError)
        jacobian = np.empty((3, 3))
        for j in range(3):
            probe = x.copy()
            probe[j] += step
            try:
                jacobian[:, j] = (evaluate(probe)[0] - residual) / step
            except ValueError as exc:
                raise unreachable(x, residual, f"the response failed ({exc})") from None
        try:
            x = x - np.linalg.solve(jacobian, residual)
        except np.linalg.LinAlgError:
            raise unreachable(x, residual, "the trim Jacobian is singular", ConvergenceError) from None
    history = np.array(history)
    for array in (residual, history):
        array.setflags(write=False)
    return TrimResult(case=case_of(x), response=response, residual=residual, iterations=len(history) - 1,
                      history=history)
