r"""The thrust–inflow balance: the thrust whose momentum inflow gives, through the blades, that same thrust.

Momentum theory gives the inflow for a thrust; the blades (blade-element theory, or the elastic blade's
response in that inflow) give the thrust for an inflow. A consistent operating point is the root of

.. math::
    g(C_T) = C_T^{blade}\big(\lambda(C_T)\big) - C_T ,

one scalar equation. :func:`thrust_balance` solves it for both users, :func:`rotorlib.aero.consistent_inflow`
(a rigid disk, a flapping blade) and :func:`rotorlib.rotor.forward_flight_response` (the elastic rotor): the
blade thrust at the inflow of zero thrust starts it (one fixed-point step), then a secant iteration kept in
momentum theory's range, :math:`[C_T/2,\ C_T^{max}]` per step. The blade thrust falls as the inflow grows, so
the root is unique; if even the free-stream inflow gives no positive thrust, there is none.

.. rubric:: References

Johnson, *Helicopter Theory* (1980), Sections 4.1 and 5.2; Leishman (2002), Section 3.5.
"""

from dataclasses import dataclass

import numpy as np

from .. import _validation as _v
from ..exceptions import ConvergenceError
from .momentum import MAX_THRUST_COEFFICIENT

__all__ = ["ThrustBalance", "thrust_balance"]


@dataclass(frozen=True, eq=False)
class ThrustBalance:
    """The root of the thrust–inflow balance (from :func:`thrust_balance`).

    Attributes
    ----------
    thrust_coefficient : float
        :math:`C_T` at the last evaluation.
    value : object
        What ``blade_thrust`` returned with the thrust there (the inflow, say).
    blade_thrust : float
        :math:`C_T^{blade}` there.
    iterations : int
        Evaluations after the first (at the inflow of zero thrust).
    history : ndarray, shape (iterations,)
        :math:`|C_T^{blade} - C_T|/C_T^{blade}` after each of them.
    """

    thrust_coefficient: float
    value: object
    blade_thrust: float
    iterations: int
    history: np.ndarray

    @property
    def residual(self):
        """float: :math:`|C_T^{blade} - C_T|` at the returned point."""
        return abs(self.blade_thrust - self.thrust_coefficient)

    @property
    def converged(self):
        """bool: whether the last relative mismatch is within round-off of the root (always True: a balance
        that does not close raises :class:`~rotorlib.exceptions.ConvergenceError`)."""
        return True


def thrust_balance(blade_thrust, *, tol, max_iter, what="the controls"):
    r"""Solve :math:`C_T^{blade}(\lambda(C_T)) = C_T` for :math:`C_T` (secant, started by one fixed-point step).

    Parameters
    ----------
    blade_thrust : callable
        ``blade_thrust(ct) -> (thrust, value)``: the blade thrust :math:`C_T^{blade}` in the inflow that
        momentum theory gives for ``ct``, and anything to keep with it (that inflow, say).
    tol : float
        Stop when :math:`|C_T^{blade} - C_T|/C_T^{blade}` is at most this, in [0, 1e-3]; at round-off (a
        secant step that no longer moves :math:`C_T`) the iteration stops in any case.
    max_iter : int
        Most evaluations, 2 to 1000.
    what : str, optional
        What gives the thrust, for the messages.

    Returns
    -------
    ThrustBalance

    Raises
    ------
    ValueError
        When the blades give no positive thrust at the inflow of zero thrust (momentum theory has no inflow
        for it), or when at the first step the thrust does not fall as the inflow grows (no root below it).
    ConvergenceError
        When ``max_iter`` evaluations do not close the balance to ``tol``.

    Examples
    --------
    >>> b = thrust_balance(lambda ct: (0.01 - 0.5 * ct, None), tol=1e-14, max_iter=20)
    >>> round(b.thrust_coefficient * 300, 12)
    2.0
    """
    if not callable(blade_thrust):
        raise TypeError(f"blade_thrust must be callable as blade_thrust(ct) -> (thrust, value), got "
                        f"{_v.describe(blade_thrust)}")
    tol = _v.bounded(tol, "tol", 0.0, 1e-3)
    max_iter = _v.bounded_int(max_iter, "max_iter", 2, 1000)

    def residual(ct):
        out = blade_thrust(ct)
        if not (isinstance(out, tuple) and len(out) == 2):
            raise TypeError(f"blade_thrust(ct) must return a pair (thrust, value), got {_v.describe(out)}")
        thrust = _v.finite_scalar(out[0], "blade_thrust(ct)[0] (the blade's thrust coefficient)")
        return thrust - ct, out[1]

    ct_old = 0.0
    g_old, value = residual(ct_old)
    if not g_old > 0:
        raise ValueError(f"no positive thrust from {what}: C_T = {g_old:.3g} at the inflow of zero thrust (the "
                         "free stream alone), and the momentum inflow needs C_T > 0; raise the collective or change "
                         "the disk angle")
    history = [1.0]                              # |C_T(blade) - C_T| / C_T(blade); zero thrust assumed first
    ct = min(g_old, MAX_THRUST_COEFFICIENT)      # one fixed-point step: the thrust at the zero-thrust inflow
    while True:
        g, value = residual(ct)
        history.append(abs(g) / max(abs(g + ct), ct))     # relative to C_T: the blade's thrust may vanish
        if history[-1] <= tol:
            break
        if len(history) == 2 and g > 0:
            if ct == MAX_THRUST_COEFFICIENT:
                raise ValueError(f"the thrust balance of {what} has no root within momentum theory's range: the "
                                 f"blade's thrust still exceeds C_T at its largest value {ct:g} "
                                 "(MAX_THRUST_COEFFICIENT); lower the collective")
            raise ValueError(f"the thrust balance of {what} has no root below thrust_coefficient = {ct:g}: there "
                             "the thrust does not fall as the inflow grows")
        if len(history) >= max_iter:
            raise ConvergenceError(f"the thrust-inflow balance did not converge in max_iter = {max_iter} thrust "
                                   f"evaluations: |C_T(blade) - C_T| / C_T = {history[-1]:.3g} > tol = {tol:g} "
                                   f"(at C_T = {ct:.6g})")
        step = -g * (ct - ct_old) / (g - g_old) if g != g_old else -g
        ct_old, g_old = ct, g
        ct = min(max(ct + step, 0.5 * ct), MAX_THRUST_COEFFICIENT)     # secant, kept in momentum theory's range
        if ct == ct_old:                                               # at round-off: the step no longer moves
            break
    history = np.array(history[1:])
    history.setflags(write=False)
    return ThrustBalance(thrust_coefficient=float(ct), value=value, blade_thrust=float(g + ct),
                         iterations=history.size, history=history)
