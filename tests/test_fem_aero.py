"""Aerodynamic loads in finite-element form and the modal reduction (book Section 2.14).

References: exact polynomial integration of the cubic shape functions (numpy
Polynomial); and the rigid flapping blade of rotorlib.flap (Section 1.14), which
the one-mode reduction of a hinged blade must reproduce: its only mode is the
rigid flap w = r, so the reduced equation is the flap equation, term by term.
"""

import numpy as np
import pytest
from numpy.polynomial import Polynomial as P

from rotorlib import aero, fem, flap

CONTROLS = dict(advance_ratio=0.3, collective=0.15, twist=-0.14, cyclic_cos=0.02, cyclic_sin=-0.08)


@pytest.mark.parametrize("inflow", [0.04, aero.linear_inflow(0.006, advance_ratio=0.3, disk_angle=0.05)],
                         ids=["uniform", "drees"])
def test_one_mode_hinged_blade_is_the_rigid_flap_equation(inflow):
    lam, gamma = 8.0, 8.0
    beam = fem.RotatingBeam.uniform(root="hinged")
    forcing = aero.blade_forcing(**CONTROLS, inflow=inflow)
    model = fem.reduce(beam, forcing, speed=lam, n_modes=1, scale=fem.aero_scale(gamma, lam))
    blade = flap.FlappingBlade(lock_number=gamma, **CONTROLS, inflow=inflow)
    tip = beam.shape_values(model.modes, np.array([1.0]))[0, 0]      # the mode is w = tip * xi
    for psi in np.linspace(0, 2 * np.pi, 9):
        a, b, c, d = model.coefficients(psi)
        damping, stiffness, force = blade.coefficients(psi)
        assert b[0, 0] / a[0, 0] == pytest.approx(damping, rel=1e-9, abs=1e-9)
        assert c[0, 0] / a[0, 0] == pytest.approx(stiffness, rel=1e-9, abs=1e-9)
        assert d[0] / a[0, 0] * tip == pytest.approx(force, rel=1e-9, abs=1e-11)


def test_load_vectors_and_matrices_match_exact_integrals():
    # one cubic element over the whole clamped beam: each entry is one exact polynomial integral
    hub = 0.1
    forcing = aero.blade_forcing(advance_ratio=0.2, collective=0.1, twist=-0.1, inflow=0.05)
    m = fem.aero_matrices(fem.RotatingBeam.uniform(n_elements=1, order=3, hub_offset=hub), forcing)
    s = P([0, 1])                                   # xi
    r = hub + (1 - hub) * s
    h = [1 - 3 * s**2 + 2 * s**3, s - 2 * s**2 + s**3, 3 * s**2 - 2 * s**3, s**3 - s**2]
    free = [2, 3]                                   # clamped: the tip deflection and slope remain
    for term, vec in m.loads:
        assert vec == pytest.approx([(h[i] * r**term.power).integ()(1.0) for i in free], rel=1e-13)
    for term, mat in m.damping:
        exact = [[(1 - hub) * (r**term.power * h[i] * h[j]).integ()(1.0) for j in free] for i in free]
        assert mat == pytest.approx(np.array(exact), rel=1e-13)
    for term, mat in m.stiffness:
        exact = [[(r**term.power * h[i] * h[j].deriv()).integ()(1.0) for j in free] for i in free]
        assert mat == pytest.approx(np.array(exact), rel=1e-13)


def test_global_terms_sum_to_the_reduced_model():
    beam = fem.RotatingBeam.uniform()
    forcing = aero.blade_forcing(**CONTROLS, inflow=0.04)
    mats = fem.aero_matrices(beam, forcing)
    model = fem.reduce(beam, forcing, speed=6.0, n_modes=3, scale=2.5)
    phi = model.modes
    for psi in (0.3, 2.0):
        q, c, d = mats.at(psi)
        a, b, cc, dd = model.coefficients(psi)
        assert a == pytest.approx(36.0 * phi.T @ (beam.mass_matrix() @ phi), rel=1e-12)
        assert b == pytest.approx(-2.5 * phi.T @ c @ phi, rel=1e-12, abs=1e-14)
        assert dd == pytest.approx(2.5 * phi.T @ q, rel=1e-12, abs=1e-14)
        k = phi.T @ (beam.stiffness_matrix(6.0) @ phi)
        assert cc == pytest.approx(k - 2.5 * phi.T @ d @ phi, rel=1e-12, abs=1e-12)


def test_aero_scale_and_bad_input():
    assert fem.aero_scale(6.0, 2.0) == pytest.approx(4.0)
    assert fem.aero_scale(6.0, 2.0, 0.5) == pytest.approx(6.0 * 4.0 * (1 - 0.125) / 3.0)
    with pytest.raises(ValueError, match="lock_number must be non-negative"):
        fem.aero_scale(-1.0, 2.0)
    with pytest.raises(ValueError, match="hub_offset must lie in"):
        fem.aero_scale(6.0, 2.0, 1.0)
    beam = fem.RotatingBeam.uniform()
    forcing = aero.blade_forcing(advance_ratio=0.1, inflow=0.04)
    with pytest.raises(ValueError, match="scale must be non-negative"):
        fem.reduce(beam, forcing, speed=6.0, n_modes=2, scale=-1.0)
    with pytest.raises(ValueError, match="n_modes must be a positive integer"):
        fem.reduce(beam, forcing, speed=6.0, n_modes=0, scale=1.0)
