"""Checks and conversions shared by the rotor solvers (private to :mod:`rotorlib.rotor`)."""

import numpy as np

from .. import _validation as _v
from .model import FlightCase, Rotor

__all__ = ["MAX_ADVANCE_RATIO", "MAX_SLOPE"]

#: Largest advance ratio of :func:`forward_flight_response` (its air loads have no reverse flow).
MAX_ADVANCE_RATIO = 0.5
#: Largest blade slope ``|w'|`` of a response (tan 27°): beyond it the small-angle air loads do not apply.
MAX_SLOPE = 0.5


def check_rotor(rotor):
    """``rotor`` as a :class:`~rotorlib.rotor.model.Rotor`, or a TypeError naming it."""
    if not isinstance(rotor, Rotor):
        raise TypeError(f"rotor must be a rotorlib.examples.Rotor (e.g. hingeless_rotor()), got {_v.describe(rotor)}")


def check_flight_case(case):
    """``case`` as a :class:`~rotorlib.rotor.model.FlightCase`, or a TypeError naming it."""
    if not isinstance(case, FlightCase):
        raise TypeError(f"case must be a rotorlib.examples.FlightCase (e.g. book_flight_cases()[0]), got "
                        f"{_v.describe(case)}")


def forcing_controls(case):
    """The case's μ and pitch as :func:`rotorlib.aero.blade_forcing` takes them: its θ = collective + twist·r
    starts at the root, the case's collective is at 0.75R."""
    return dict(advance_ratio=case.advance_ratio, collective=case.collective - 0.75 * case.twist, twist=case.twist,
                cyclic_cos=case.cyclic_cos, cyclic_sin=case.cyclic_sin)


def frozen(array):
    array.setflags(write=False)
    return array


def check_case(case, hub_offset):
    """The flight case within the equation's range: μ, pitch along the blade, the free-stream inflow."""
    mu = case.advance_ratio
    if mu > MAX_ADVANCE_RATIO:
        raise ValueError(f"case has advance_ratio = {mu:g}; forward_flight_response takes at most "
                         f"{MAX_ADVANCE_RATIO:g}: its air loads have no reverse-flow region, which beyond that "
                         f"covers much of the retreating side")
    for where, x in (("root", hub_offset), ("tip", 1.0)):
        pitch = case.collective + case.twist * (x - 0.75)
        if not abs(pitch) < np.pi / 2:
            raise ValueError(f"case gives a pitch of {np.degrees(pitch):.0f}° at the blade {where} "
                             f"(θ0 + θtw(x - 0.75)); the small-angle air loads need far less than 90°")
    climb = mu * np.tan(case.disk_angle)
    if not abs(climb) <= 0.5:
        raise ValueError(f"case's disk_angle = {case.disk_angle:g} rad gives a free-stream inflow μ tan α = "
                         f"{climb:.3g} through the disk; at most 0.5 in magnitude is accepted")


def small_angles(largest_slope, case, rotor):
    if largest_slope > MAX_SLOPE:
        raise ValueError(f"case flaps the blade of rotor (lock_number = {rotor.lock_number:g}) to slopes of "
                         f"{np.degrees(np.arctan(largest_slope)):.0f}°, beyond the small-angle model (at most "
                         f"{np.degrees(np.arctan(MAX_SLOPE)):.0f}° accepted): reduce the case's collective or cyclic, "
                         "or the rotor's Lock number")
