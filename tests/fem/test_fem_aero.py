"""Aerodynamic loads in finite-element form and the modal reduction (book Section 2.14).

References: exact polynomial integration of the cubic shape functions (numpy
Polynomial); the rigid flapping blade of rotorlib.flap (Section 1.14), which
the one-mode reduction of a hinged blade must reproduce: its only mode is the
rigid flap w = r, so the reduced equation is the flap equation, term by term;
the reduced terms against integrals of the sampled mode shapes (Gauss rules of
their own per element, not the assembly's); and the load factor s against its
definition from dimensional blade data.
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
    model = fem.reduce(beam, forcing, speed=lam, n_modes=1, scale=fem.aero_scale(lock_number=gamma, speed=lam))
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


def _span_integral(beam, integrand, points=12):
    """∫_0^1 integrand(ξ) dξ by a 12-point Gauss rule on each element of ``beam`` (exact for its polynomials)."""
    t, w = np.polynomial.legendre.leggauss(points)
    a, b = beam.nodes[:-1, None], beam.nodes[1:, None]
    x = (a + 0.5 * (b - a) * (t + 1.0)).ravel()
    weights = (0.5 * (b - a) * w).ravel()
    return np.tensordot(weights, integrand(x), axes=(0, 0))


def test_reduced_terms_are_integrals_of_the_mode_shapes():
    hub, lam, s = 0.1, 6.0, 2.5
    beam = fem.RotatingBeam.uniform(hub_offset=hub)
    forcing = aero.blade_forcing(**CONTROLS, inflow=0.04)
    model = fem.reduce(beam, forcing, speed=lam, n_modes=3, scale=s)
    phi = model.modes

    def shape(x, derivative=0):
        return beam.shape_values(phi, x, derivative=derivative)

    def radius(x):
        return hub + (1 - hub) * x

    modes = beam.modes(speed=lam, n_modes=3)
    for psi in (0.3, 2.0):
        a, b, c, d = model.coefficients(psi)
        damping = sum(t.azimuthal(psi) * _span_integral(beam, lambda x, t=t: (1 - hub) * radius(x)[:, None, None]
                                                        ** t.power * shape(x)[:, :, None] * shape(x)[:, None, :])
                      for t in forcing.select("rate"))
        slope = sum(t.azimuthal(psi) * _span_integral(beam, lambda x, t=t: radius(x)[:, None, None] ** t.power
                                                      * shape(x)[:, :, None] * shape(x, 1)[:, None, :])
                    for t in forcing.select("slope"))
        load = sum(t.azimuthal(psi) * _span_integral(beam, lambda x, t=t: radius(x)[:, None] ** t.power * shape(x))
                   for t in forcing.select("1"))
        mass = _span_integral(beam, lambda x: shape(x)[:, :, None] * shape(x)[:, None, :])
        assert a == pytest.approx(lam**2 * mass, rel=1e-12, abs=1e-12 * np.abs(a).max())
        assert b == pytest.approx(-s * damping, rel=1e-11, abs=1e-12 * np.abs(b).max())
        assert d == pytest.approx(s * load, rel=1e-11, abs=1e-12 * np.abs(d).max())
        # the structural part from the eigenproblem: Φᵀ K Φ = diag(ω̄²) Φᵀ M Φ for M-orthogonal modes
        structural = np.diag(modes.frequencies**2 * np.diag(mass))
        assert c == pytest.approx(structural - s * slope, rel=1e-9, abs=1e-9 * np.abs(c).max())


def test_aero_scale_from_dimensional_blade_data():
    # s = ½ρca(ΩR)² L³/EI by definition, with γ = ρacR⁴/I, I = m(R³ - e³)/3 and λ = Ω√(mL⁴/EI)
    rho, chord, slope, radius, offset, mass, stiffness, omega = 1.2, 0.5, 5.7, 8.0, 0.4, 10.0, 3e5, 30.0
    length = radius - offset
    gamma = rho * slope * chord * radius**4 / (mass * (radius**3 - offset**3) / 3)
    lam = omega * np.sqrt(mass * length**4 / stiffness)
    expected = 0.5 * rho * chord * slope * (omega * radius) ** 2 * length**3 / stiffness
    assert fem.aero_scale(lock_number=gamma, speed=lam, hub_offset=offset / radius) == pytest.approx(expected,
                                                                                                    rel=1e-13)


def test_aero_bad_input():
    with pytest.raises(ValueError, match=r"lock_number must lie in \[0, 100\]"):
        fem.aero_scale(lock_number=-1.0, speed=2.0)
    with pytest.raises(ValueError, match="hub_offset must lie in"):
        fem.aero_scale(lock_number=6.0, speed=2.0, hub_offset=1.0)
    beam = fem.RotatingBeam.uniform()
    forcing = aero.blade_forcing(advance_ratio=0.1, inflow=0.04)
    with pytest.raises(ValueError, match=r"scale must lie in \[0, 1e\+08\]"):
        fem.reduce(beam, forcing, speed=6.0, n_modes=2, scale=-1.0)
    with pytest.raises(ValueError, match="n_modes must be an integer"):
        fem.reduce(beam, forcing, speed=6.0, n_modes=0, scale=1.0)
    with pytest.raises(TypeError, match="beam must be a RotatingBeam"):
        fem.aero_matrices("blade", forcing)
    with pytest.raises(TypeError, match="forcing must be a BladeForcing"):
        fem.reduce(beam, 0.04, speed=6.0, n_modes=2, scale=1.0)


def test_a_modal_basis_at_rest_is_refused_by_speed():
    """At λ = 0 the reduced (aerodynamically scaled) mass vanishes: refused where the speed enters."""
    with pytest.raises(ValueError, match="speed must be positive for a modal basis"):
        fem.modal_basis(fem.RotatingBeam.uniform(), speed=0.0, n_modes=2)
