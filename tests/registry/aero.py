"""Registry entries: rotorlib.aero (momentum theory, blade elements, blade forcing)."""

import numpy as np

from rotorlib import aero

from . import Entry

_FORCING = dict(advance_ratio=0.3, collective=0.12, twist=-0.14, cyclic_cos=0.02, cyclic_sin=-0.08, inflow=0.04)

ENTRIES = [
    Entry(aero.hover_inflow, dict(thrust_coefficient=0.006)),
    Entry(aero.climb_inflow, dict(thrust_coefficient=0.006, climb_ratio=0.02)),
    Entry(aero.ideal_power_coefficient, dict(thrust_coefficient=0.006, induced_power_factor=1.15)),
    Entry(aero.forward_flight_inflow, dict(thrust_coefficient=0.006, advance_ratio=0.3, disk_angle=0.05,
                                           tol=1e-12, max_iter=50), counts=("max_iter",)),
    Entry(aero.linear_inflow, dict(thrust_coefficient=0.006, advance_ratio=0.3, disk_angle=0.05, model="drees")),
    Entry(aero.section_velocities, dict(r=np.linspace(0.1, 1, 5), psi=np.linspace(0, 6, 5), advance_ratio=0.3,
                                        inflow=0.04, flap=0.05, flap_rate=0.01)),
    Entry(aero.section_loads, dict(ut=np.array([0.5, 1.0]), up=np.array([0.04, 0.05]), pitch=np.array([0.1, 0.08]),
                                   lift_slope=5.7, drag_coefficient=0.01, small_angle=False)),
    Entry(aero.rotor_coefficients, dict(solidity=0.1, collective=0.14, twist=-0.14, cyclic_cos=0.0,
                                        cyclic_sin=-0.05, advance_ratio=0.3, inflow=0.04, lift_slope=5.7,
                                        drag_coefficient=0.01, root_cutout=0.1, small_angle=False, n_radial=20,
                                        n_azimuth=24), counts=("n_radial", "n_azimuth")),
    Entry(aero.RotorCoefficients, dict(thrust=0.006, power=0.0004)),
    Entry(aero.thrust_coefficient_linear, dict(solidity=0.1, lift_slope=5.7, collective=0.14, twist=-0.14,
                                               cyclic_sin=-0.05, advance_ratio=0.3, inflow=0.04)),
    Entry(aero.bemt_inflow, dict(r=np.linspace(0.2, 1, 5), pitch=np.full(5, 0.1), solidity=0.1, lift_slope=5.7,
                                 climb_ratio=0.0)),
    Entry(aero.blade_forcing, _FORCING),
    Entry(aero.BladeForcing.evaluate,
          dict(r=np.linspace(0, 1, 4), psi=np.linspace(0, 6, 4), rate=0.01, slope=0.02),
          call=lambda **kw: aero.blade_forcing(**_FORCING).evaluate(**kw)),
    Entry(aero.BladeForcing.select, dict(multiplies="rate"),
          call=lambda **kw: aero.blade_forcing(**_FORCING).select(**kw)),
    Entry(aero.SeparableTerm.azimuthal, dict(psi=np.linspace(0, 6, 4)),
          call=lambda **kw: aero.blade_forcing(**_FORCING).terms[0].azimuthal(**kw)),
    Entry(aero.SeparableTerm.spanwise, dict(r=np.linspace(0, 1, 4)),
          call=lambda **kw: aero.blade_forcing(**_FORCING).terms[0].spanwise(**kw)),
]
