r"""Operating points that fly: the thrust and the inflow solved together.

Momentum theory gives the inflow for a thrust; blade element theory gives the
thrust for an inflow and a set of controls. A consistent operating point
satisfies both at once,

.. math::
    C_T = C_T^{BE}\big(\theta_0, \theta_{tw}, \theta_{1c}, \theta_{1s};\,
          \lambda(C_T, \mu, \alpha)\big),

one scalar equation in :math:`C_T`. Its right side falls as :math:`C_T` (and so
λ) grows, so the root is unique and bracketed by :math:`[0, C_T^{BE}(\lambda(0))]`;
:func:`rotorlib.aero.thrust.thrust_balance` (the solver the elastic rotor uses too)
finds it to round-off. If the controls give no positive thrust even with the
free-stream inflow alone, there is no operating point and the call says so.

.. rubric:: References

Johnson, *Helicopter Theory* (1980), Sections 4.1 and 5.2; Leishman (2002), Section 3.5.
"""

from dataclasses import dataclass

import numpy as np

from .. import _validation as _v
from ..exceptions import ConvergenceError
from .blade_element import rotor_coefficients
from .momentum import linear_inflow
from .thrust import thrust_balance

__all__ = ["ConsistentInflow", "consistent_inflow"]


@dataclass(frozen=True, eq=False)
class ConsistentInflow:
    """A thrust coefficient and the inflow it induces, each the other's source.

    Attributes
    ----------
    thrust_coefficient : float
        :math:`C_T`, equal to the blade-element thrust of the controls in the inflow below.
    solidity : float
        σ, so that ``thrust_per_solidity`` is :math:`C_T/\\sigma`.
    inflow : LinearInflow
        The inflow momentum theory gives for ``thrust_coefficient`` (from :func:`~rotorlib.aero.linear_inflow`).
    iterations : int
        Thrust evaluations of the balance (:func:`~rotorlib.aero.thrust.thrust_balance`), the first included.
    converged : bool
        Whether the thrust balance closed to round-off.
    residual : float
        :math:`|C_T^{BE} - C_T|` at the returned point.
    """

    thrust_coefficient: float
    solidity: float
    inflow: object
    iterations: int
    converged: bool
    residual: float

    @property
    def thrust_per_solidity(self):
        """float: blade loading :math:`C_T/\\sigma` (about 0.06-0.1 for a helicopter in level flight)."""
        return self.thrust_coefficient / self.solidity


def consistent_inflow(*, solidity, collective, twist=0.0, cyclic_cos=0.0, cyclic_sin=0.0, advance_ratio,
                      disk_angle=0.0, lift_slope=2 * np.pi, model="drees", flap=None):
    r"""Solve the blade-element thrust of a set of controls and the momentum inflow together.

    The thrust is that of linear (small-angle) blade element theory over the
    whole disk, :math:`C_T = \frac{\sigma}{2}\overline{\int_0^1 a(\theta U_T^2 - U_PU_T)\,dr}`,
    with :math:`U_P = \lambda(r,\psi) + r\beta' + \mu\beta\cos\psi` (:func:`~rotorlib.aero.rotor_coefficients`);
    the inflow is :func:`~rotorlib.aero.linear_inflow` of that same :math:`C_T`.

    Parameters
    ----------
    solidity : float
        σ = N_b c/(πR).
    collective, twist, cyclic_cos, cyclic_sin : float
        θ0, θtw (root to tip), θ1c, θ1s in rad.
    advance_ratio : float
        μ in [0, 1].
    disk_angle : float, optional
        α in rad, positive with the disk tilted forward (free stream down through it).
    lift_slope : float, optional
        a, per rad.
    model : str, optional
        Linear inflow model, one of :data:`~rotorlib.aero.INFLOW_MODELS`.
    flap : callable, optional
        ``flap(inflow)`` returning the blade's flap response (a callable
        ``beta(psi, derivative)`` such as a :class:`~rotorlib.results.PeriodicResponse`)
        in that inflow, so that the flapping enters the thrust; ``None`` for a
        disk that does not flap. (In the hub plane the first-harmonic flapping
        leaves the thrust unchanged; higher harmonics change it slightly.)

    Returns
    -------
    ConsistentInflow

    Raises
    ------
    ValueError
        If the controls give no positive thrust even with the free-stream inflow alone.
    ConvergenceError
        If the thrust balance does not close to round-off.

    Examples
    --------
    >>> op = consistent_inflow(solidity=0.1, collective=0.2, twist=-0.14, advance_ratio=0.0)
    >>> round(op.thrust_per_solidity, 4), bool(abs(op.inflow.induced - (op.thrust_coefficient / 2) ** 0.5) < 1e-15)
    (0.0344, True)
    """
    sigma = _v.bounded(solidity, "solidity", 1e-4, 1.0, why="real rotors: 0.03-0.15")
    names = ("collective", "twist", "cyclic_cos", "cyclic_sin")
    controls = dict(zip(names, _v.angles(collective=collective, twist=twist, cyclic_cos=cyclic_cos,
                                         cyclic_sin=cyclic_sin), strict=True))
    cyclic = np.hypot(controls["cyclic_cos"], controls["cyclic_sin"])
    largest = max(abs(controls["collective"]) + cyclic, abs(controls["collective"] + controls["twist"]) + cyclic)
    if not largest < np.pi / 2:
        raise ValueError(f"collective, twist, cyclic_cos and cyclic_sin give a pitch of up to "
                         f"{np.degrees(largest):.0f}° on the disk; the blade-element loads need less than 90°")
    mu = _v.advance_ratio(advance_ratio)
    alpha = _v.angle(disk_angle, "disk_angle")
    a = _v.bounded(lift_slope, "lift_slope", 0.1, 10.0, why="2π for a thin aerofoil")
    if not isinstance(model, str):
        raise TypeError(f"model must be a str naming an inflow model, got {model!r}")
    if flap is not None and not callable(flap):
        raise TypeError(f"flap must be callable as flap(inflow) -> beta(psi, derivative), or None; got {flap!r}")
    calls = [0]

    def inflow_for(ct):
        return linear_inflow(ct, advance_ratio=mu, disk_angle=alpha, model=model)

    def thrust(ct):
        calls[0] += 1
        inflow = inflow_for(ct)
        beta = None if flap is None else flap(inflow)
        return rotor_coefficients(solidity=sigma, **controls, advance_ratio=mu, inflow=inflow, lift_slope=a,
                                  small_angle=True, flap=beta).thrust

    shown = ", ".join(f"{k} = {v:.4g}" for k, v in controls.items())
    balance = thrust_balance(lambda ct: (thrust(ct), None), tol=4 * np.finfo(float).eps, max_iter=100,
                             what=f"these controls ({shown} rad) at advance_ratio = {mu:g}, disk_angle = {alpha:g} rad")
    ct, residual = balance.thrust_coefficient, balance.residual
    if not residual <= 1e-12 * max(ct, 1e-3):
        raise ConvergenceError(f"the thrust balance did not close: |C_T^BE - C_T| = {residual:.3g} after "
                               f"{calls[0]} thrust evaluations")
    return ConsistentInflow(thrust_coefficient=float(ct), solidity=sigma, inflow=inflow_for(ct),
                            iterations=calls[0], converged=True, residual=float(residual))
