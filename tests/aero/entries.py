"""Registry entries: rotorlib.aero (momentum theory, blade elements, blade forcing)."""

import numpy as np
from matplotlib.figure import Figure
from registry import Entry

from rotorlib import aero
from rotorlib.aero import InflowSolution, LinearInflow, thrust
from rotorlib.flap import PeriodicResponse

_POLAR_FIG = Figure(figsize=(2.0, 2.0))
_POLAR = _POLAR_FIG.add_subplot(projection="polar")


def _on_clean_polar(**kw):
    _POLAR.cla()
    return aero.linear_inflow(0.006, advance_ratio=0.3, disk_angle=0.05).plot(**kw)


_FLAP = PeriodicResponse(mean=0.05, cos=np.array([0.01]), sin=np.array([-0.02]), residual=0.0)

_FORCING = dict(advance_ratio=0.3, collective=0.12, twist=-0.14, cyclic_cos=0.02, cyclic_sin=-0.08, inflow=0.04)

ENTRIES = [
    Entry(aero.hover_inflow, dict(thrust_coefficient=0.006)),
    Entry(aero.climb_inflow, dict(thrust_coefficient=0.006, climb_ratio=0.02)),
    Entry(aero.ideal_power_coefficient, dict(thrust_coefficient=0.006, induced_power_factor=1.15)),
    Entry(aero.forward_flight_inflow, dict(thrust_coefficient=0.006, advance_ratio=0.3, disk_angle=0.05,
                                           tol=1e-12, max_iter=50), counts=("max_iter",)),
    Entry(aero.linear_inflow, dict(thrust_coefficient=0.006, advance_ratio=0.3, disk_angle=0.05, model="drees")),
    Entry(LinearInflow, dict(uniform=0.0, induced=0.0, kx=0.0, ky=0.0, model="drees", wake_skew=0.0),
          skip={k: "a record: stores computed values" for k in ("uniform", "induced", "kx", "ky", "model",
                                                                  "wake_skew")}),
    Entry(LinearInflow.__call__, dict(r=np.linspace(0, 1, 4), psi=np.linspace(0, 6, 4)),
          call=lambda **kw: aero.linear_inflow(0.006, advance_ratio=0.3, disk_angle=0.05)(**kw)),
    Entry(LinearInflow.plot, dict(ax=_POLAR, title="drees"), call=_on_clean_polar, draws=True),
    Entry(InflowSolution, dict(inflow=0.05, induced=0.05, iterations=1, converged=True, residual=0.0,
                               history=np.zeros(2)),
          skip={k: "a record: stores computed values" for k in ("inflow", "induced", "iterations", "converged",
                                                                  "residual", "history")}),
    Entry(aero.consistent_inflow, dict(solidity=0.1, collective=0.15, twist=-0.14, cyclic_cos=0.03,
                                       cyclic_sin=-0.09, advance_ratio=0.3, disk_angle=-0.07, lift_slope=5.7,
                                       model="drees", flap=None)),
    Entry(aero.ConsistentInflow, dict(thrust_coefficient=0.006, solidity=0.1, inflow=None, iterations=1,
                                      converged=True, residual=0.0),
          skip={k: "a record: stores computed values" for k in ("thrust_coefficient", "solidity", "inflow",
                                                                  "iterations", "converged", "residual")}),
    Entry(aero.section_velocities, dict(r=np.linspace(0.1, 1, 5), psi=np.linspace(0, 6, 5), advance_ratio=0.3,
                                        inflow=0.04, flap=0.05, flap_rate=0.01)),
    Entry(aero.section_loads, dict(ut=np.array([0.5, 1.0]), up=np.array([0.04, 0.05]), pitch=np.array([0.1, 0.08]),
                                   lift_slope=5.7, drag_coefficient=0.01, small_angle=False)),
    Entry(aero.rotor_coefficients, dict(solidity=0.1, collective=0.14, twist=-0.14, cyclic_cos=0.0,
                                        cyclic_sin=-0.05, advance_ratio=0.3, inflow=0.04, lift_slope=5.7,
                                        drag_coefficient=0.01, root_cutout=0.1, small_angle=False, flap=_FLAP,
                                        n_radial=20, n_azimuth=24), counts=("n_radial", "n_azimuth")),
    Entry(aero.RotorCoefficients, dict(thrust=0.006, power=0.0004),
          skip={"thrust": "a record: stores computed values", "power": "a record: stores computed values"}),
    Entry(aero.thrust_coefficient_linear, dict(solidity=0.1, lift_slope=5.7, collective=0.14, twist=-0.14,
                                               cyclic_sin=-0.05, advance_ratio=0.3, inflow=0.04)),
    Entry(aero.bemt_inflow, dict(r=np.linspace(0.2, 1, 5), pitch=np.full(5, 0.1), solidity=0.1, lift_slope=5.7,
                                 climb_ratio=0.0)),
    Entry(aero.blade_forcing, _FORCING),
    Entry(aero.BladeForcing, dict(terms=()), skip={"terms": "a record: stores computed values"}),
    Entry(aero.SeparableTerm, dict(multiplies="1", power=0, mean=0.0, cos=np.zeros(4), sin=np.zeros(4)),
          skip={k: "a record: stores computed values" for k in ("multiplies", "power", "mean", "cos", "sin")}),
    Entry(aero.BladeForcing.evaluate,
          dict(r=np.linspace(0, 1, 4), psi=np.linspace(0, 6, 4), rate=0.01, slope=0.02),
          call=lambda **kw: aero.blade_forcing(**_FORCING).evaluate(**kw)),
    Entry(aero.BladeForcing.select, dict(multiplies="rate"),
          call=lambda **kw: aero.blade_forcing(**_FORCING).select(**kw)),
    Entry(aero.SeparableTerm.azimuthal, dict(psi=np.linspace(0, 6, 4)),
          call=lambda **kw: aero.blade_forcing(**_FORCING).terms[0].azimuthal(**kw)),
    Entry(aero.SeparableTerm.spanwise, dict(r=np.linspace(0, 1, 4)),
          call=lambda **kw: aero.blade_forcing(**_FORCING).terms[0].spanwise(**kw)),
    Entry(thrust.thrust_balance, dict(blade_thrust=lambda ct: (0.01 - 0.5 * ct, None), tol=1e-12, max_iter=20,
                                      what="a linear thrust"),
          counts=("max_iter",), skip={"blade_thrust": "a callable: its outputs are the caller's",
                                      "what": "a label for messages"}),
    Entry(thrust.ThrustBalance, dict.fromkeys(("thrust_coefficient", "value", "blade_thrust", "iterations",
                                               "history")),
          skip=dict.fromkeys(("thrust_coefficient", "value", "blade_thrust", "iterations", "history"), "a record")),
]
