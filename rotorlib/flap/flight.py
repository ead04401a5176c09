"""A rigid flapping blade in the inflow its own thrust induces (book Sections 1.12-1.14).

.. rubric:: References

Ganguli & Panchore (2016), Sections 1.12-1.14; Johnson, *Helicopter Theory* (1980), Section 5.2.
"""

from dataclasses import dataclass

import numpy as np

from .. import _validation as _v
from ..aero import consistent_inflow
from .blade import FlappingBlade, PeriodicResponse

__all__ = ["FlightCondition", "flight_condition"]


@dataclass(frozen=True, eq=False)
class FlightCondition:
    """A flapping blade in an inflow that its own thrust induces.

    Attributes
    ----------
    blade : FlappingBlade
        The blade, its ``inflow`` the consistent linear inflow.
    operating_point : ConsistentInflow
        The thrust coefficient, the solidity and the inflow, solved together.
    response : PeriodicResponse
        The blade's periodic flapping in that inflow (harmonic balance).
    """

    blade: FlappingBlade
    operating_point: object
    response: PeriodicResponse

    @property
    def thrust_coefficient(self):
        """float: :math:`C_T` of the blade-element thrust with the flapping included."""
        return self.operating_point.thrust_coefficient

    @property
    def thrust_per_solidity(self):
        """float: blade loading :math:`C_T/\\sigma`."""
        return self.operating_point.thrust_per_solidity

    @property
    def coning(self):
        """float: β0, the mean flap angle (rad)."""
        return self.response.mean

    def plot(self, ax=None, *, points=361):
        """The blade's periodic flapping β(ψ) over one revolution (:meth:`PeriodicResponse.plot`).

        Parameters
        ----------
        ax : matplotlib Axes, optional
            Where to draw (default: a new figure).
        points : int, optional
            Azimuths sampled on [0, 2π], 2 to 100000.

        Returns
        -------
        matplotlib Axes
        """
        return self.response.plot(ax=ax, points=points)


def flight_condition(*, lock_number, solidity, advance_ratio, collective, twist=0.0, cyclic_cos=0.0,
                     cyclic_sin=0.0, disk_angle=0.0, flap_frequency=1.0, lift_slope=2 * np.pi, model="drees",
                     n_harmonics=8):
    r"""A rigid flapping blade whose inflow is the one its thrust induces.

    The thrust of the flapping blade (:func:`~rotorlib.aero.rotor_coefficients`
    with its flap response) and the momentum inflow
    (:func:`~rotorlib.aero.linear_inflow`) are solved together by
    :func:`~rotorlib.aero.consistent_inflow`, each thrust evaluation flapping
    the blade in the current inflow by harmonic balance.

    Parameters
    ----------
    lock_number : float
        γ in [0, 100].
    solidity : float
        σ = N_b c/(πR).
    advance_ratio : float
        μ in [0, 1].
    collective, twist, cyclic_cos, cyclic_sin : float
        θ0, θtw, θ1c, θ1s in rad.
    disk_angle : float, optional
        Shaft (hub-plane) angle α in rad, positive tilted forward.
    flap_frequency : float, optional
        ν per rev.
    lift_slope : float, optional
        a, per rad (the same a as in the Lock number).
    model : str, optional
        Linear inflow model.
    n_harmonics : int, optional
        Harmonics of the flap response.

    Returns
    -------
    FlightCondition

    Examples
    --------
    >>> fc = flight_condition(lock_number=8.0, solidity=0.1, advance_ratio=0.0, collective=0.2, twist=-0.14)
    >>> round(fc.thrust_per_solidity, 4), round(float(np.degrees(fc.coning)), 2)
    (0.0344, 1.88)
    """
    n_h = _v.bounded_int(n_harmonics, "n_harmonics", 1, 200)
    blade_args = dict(lock_number=lock_number, flap_frequency=flap_frequency, advance_ratio=advance_ratio,
                      collective=collective, twist=twist, cyclic_cos=cyclic_cos, cyclic_sin=cyclic_sin)
    FlappingBlade(**blade_args)   # validates the blade's arguments once, by name

    def flap(inflow):
        response = FlappingBlade(**blade_args, inflow=inflow).harmonic_balance(n_harmonics=n_h)
        largest = float(np.max(np.abs(response(np.linspace(0.0, 2 * np.pi, 4 * n_h + 16)))))
        if largest >= np.pi / 2:
            shown = ", ".join(f"{k} = {v:.4g}" for k, v in blade_args.items())
            raise ValueError(f"with these controls ({shown}) the blade flaps to {np.degrees(largest):.0f}°, "
                             "beyond the small-angle model")
        return response

    point = consistent_inflow(solidity=solidity, collective=collective, twist=twist, cyclic_cos=cyclic_cos,
                              cyclic_sin=cyclic_sin, advance_ratio=advance_ratio, disk_angle=disk_angle,
                              lift_slope=lift_slope, model=model, flap=flap)
    blade = FlappingBlade(**blade_args, inflow=point.inflow)
    return FlightCondition(blade=blade, operating_point=point, response=blade.harmonic_balance(n_harmonics=n_h))
