"""Registry entries: rotorlib.vibration (one and several degrees of freedom, the pendulum)."""

import numpy as np
from registry import Entry

from rotorlib import vibration as vib

_T = np.linspace(0.0, 2.0, 5)
_M = np.diag([2.0, 1.0])
_K = np.array([[3.0, -1.0], [-1.0, 1.0]])
_C = 0.05 * _K
_FORCED = dict(t=_T, natural_frequency=3.0, stiffness=2.0, force_amplitude=1.5, forcing_frequency=2.0,
               damping_ratio=0.1, x0=0.1, v0=-0.2)

ENTRIES = [
    Entry(vib.free_response, dict(t=_T, natural_frequency=3.0, damping_ratio=0.2, x0=0.5, v0=-0.3)),
    Entry(vib.forced_response, _FORCED),
    Entry(vib.damping_regime, dict(damping_ratio=0.3)),
    # D = inf at undamped resonance (beta = 1, zeta = 0) is the documented limit, not an error
    Entry(vib.amplification_factor, dict(frequency_ratio=np.array([0.0, 0.5, 1.5]), damping_ratio=0.1),
          allow_inf=True),
    Entry(vib.phase_angle, dict(frequency_ratio=np.array([0.0, 0.5, 1.5]), damping_ratio=0.1)),
    # D_p = inf for zeta = 0: the undamped peak, documented
    Entry(vib.peak_amplification, dict(damping_ratio=0.2), allow_inf=True),
    # as for amplification_factor: the undamped resonance is infinite by design
    Entry(vib.frequency_response, dict(frequency_ratio=np.linspace(0.0, 3.0, 7), damping_ratio=np.array([0.1, 0.3])),
          allow_inf=True),
    Entry(vib.two_dof_matrices, dict(m1=1.0, m2=0.5, k1=2.0, k2=1.0)),
    Entry(vib.two_dof_frequencies, dict(m1=1.0, m2=0.5, k1=2.0, k2=1.0)),
    Entry(vib.modal_analysis, dict(mass=_M, stiffness=_K)),
    Entry(vib.modal_response, dict(t=_T, mass=_M, stiffness=_K, x0=np.array([0.1, -0.2]), v0=np.array([0.0, 0.3]),
                                   force=np.array([1.0, 0.0]), forcing_frequency=1.3, modal_damping=0.05)),
    Entry(vib.harmonic_response, dict(frequencies=np.array([0.3, 0.9]), mass=_M, stiffness=_K,
                                      force=np.array([1.0, 0.0]), damping=_C)),
    Entry(vib.pendulum_response, dict(t=_T, length=1.0, amplitude=0.5, gravity=9.81, linear=False)),
    Entry(vib.pendulum_period, dict(length=1.0, amplitude=0.5, gravity=9.81)),
    Entry(vib.pendulum_energy, dict(theta=np.array([0.1, -0.3]), theta_dot=np.array([0.0, 1.2]), length=1.0,
                                    gravity=9.81)),
]
