"""The rotating beam by finite elements, against an independent high-precision oracle.

Oracle: the Frobenius power-series solution of Wright et al. (1982), evaluated
to 30 digits (rotorlib.fem.series, which shares no code with the finite
elements and brackets its roots by scanning the characteristic determinant
from zero, never from the values it checks). The oracle itself is checked
against the closed-form characteristic equations of the non-rotating beam
(cos βL cosh βL = -1, tan βL = tanh βL, solved here with brentq). Published
4-5 digit values: Wright et al. (1982) and Hodges & Rutkowski (1981).
"""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from numpy.polynomial import Polynomial as P
from scipy.optimize import brentq

from rotorlib import fem
from rotorlib.fem import basis, series


@pytest.fixture(scope="module")
def oracle():
    cache = {}

    def get(speed, root="clamped", hub=0.0, n_modes=5):
        key = (speed, root, hub, n_modes)
        if key not in cache:
            cache[key] = fem.frobenius_frequencies(speed=speed, n_modes=n_modes, root=root, hub_offset=hub)
        return cache[key]

    return get


def _closed_form_roots(equation, n):
    """The first n positive roots βL of a non-rotating beam's characteristic equation (brentq on a fine grid)."""
    grid = np.linspace(0.5, (n + 1) * np.pi, 4000)
    values = equation(grid)
    brackets = np.flatnonzero(np.sign(values[:-1]) * np.sign(values[1:]) < 0)[:n]
    return np.array([brentq(equation, grid[i], grid[i + 1], xtol=1e-15) for i in brackets])


def test_oracle_matches_the_closed_form_beam_at_rest():
    # exact: clamped-free cos b cosh b + 1 = 0; pinned-free tan b = tanh b (written without poles); ω̄ = b²
    clamped = _closed_form_roots(lambda b: np.cos(b) + 1 / np.cosh(b), 8) ** 2
    pinned = _closed_form_roots(lambda b: np.sin(b) * np.cosh(b) - np.cos(b) * np.sinh(b), 7) ** 2
    assert fem.frobenius_frequencies(speed=0.0, n_modes=8) == pytest.approx(clamped, rel=2e-15)
    hinged = fem.frobenius_frequencies(speed=0.0, n_modes=8, root="hinged")
    assert hinged[0] == 0.0 and hinged[1:] == pytest.approx(pinned, rel=2e-15)


def test_oracle_misses_no_root():
    # a scan five times finer finds the same roots (the default step is 0.25 in sqrt(ω̄); the closest
    # roots of the accepted range lie 2.19 apart there), here at the closest-root case, hinged at λ = 6
    coarse = fem.frobenius_frequencies(speed=6.0, n_modes=8, root="hinged", hub_offset=0.1)
    step = series._SCAN_STEP
    try:
        series._SCAN_STEP = step / 5
        fine = fem.frobenius_frequencies(speed=6.0, n_modes=8, root="hinged", hub_offset=0.1)
    finally:
        series._SCAN_STEP = step
    assert coarse == pytest.approx(fine, rel=1e-15)
    assert np.all(np.diff(coarse) > 0)


CASES = [(s, r, h) for s in (0.0, 3.0, 6.0, 9.0, 12.0) for r in fem.ROOTS for h in (0.0, 0.1)
         if not (r == "hinged" and s == 0.0)]


@pytest.mark.parametrize(("speed", "root", "hub"), CASES)
def test_default_frequencies_within_1e_9_of_the_oracle(oracle, speed, root, hub):
    w = fem.uniform_beam_frequencies(speed=speed, n_modes=5, root=root, hub_offset=hub)
    assert np.max(np.abs(w / oracle(speed, root, hub) - 1)) < 1e-9


def test_published_values():
    # Wright et al. (1982) / Hodges & Rutkowski (1981), 4-5 digits
    assert fem.uniform_beam_frequencies(speed=0.0, n_modes=3) == pytest.approx([3.5160, 22.0345, 61.6972], abs=6e-5)
    assert fem.uniform_beam_frequencies(speed=12.0, n_modes=3) == pytest.approx([13.1702, 37.6031, 79.6145],
                                                                               abs=6e-5)


def test_hinged_rigid_mode_is_exactly_one_per_rev():
    # exact: without offset the rigid flap w = ξ solves the equation with ω = Ω
    speeds = np.array([0.5, 3.0, 12.0])
    w = fem.uniform_beam_frequencies(speed=speeds, n_modes=3, root="hinged")
    assert w[:, 0] == pytest.approx(speeds, rel=1e-12)
    assert fem.uniform_beam_frequencies(speed=0.0, n_modes=2, root="hinged")[0] == pytest.approx(0.0, abs=1e-6)


def test_2000_cubic_elements_keep_their_accuracy(oracle):
    w = fem.uniform_beam_frequencies(speed=12.0, n_modes=5, n_elements=2000)
    assert np.max(np.abs(w / oracle(12.0) - 1)) < 1e-8   # target 1e-6; measured ~1e-12


def test_high_order_meshes_hold_round_off(oracle):
    # 8 elements of order 30: eigh(K, M) gave 6e-11 here (its error scales with the highest mode);
    # the dense shift-invert form M v = μ (K + M) v gives round-off (measured 6e-16)
    w = fem.RotatingBeam.uniform(n_elements=8, order=30).frequencies(speed=12.0, n_modes=10)
    assert np.max(np.abs(w / oracle(12.0, n_modes=10) - 1)) < 1e-13


def test_cubic_convergence_rate_is_h4(oracle):
    ref = oracle(6.0)
    n = np.array([8, 16, 32, 64])
    err = np.array([abs(fem.uniform_beam_frequencies(speed=6.0, n_modes=3, n_elements=k)[2] / ref[2] - 1) for k in n])
    slope = np.polyfit(np.log(1.0 / n), np.log(err), 1)[0]
    assert slope == pytest.approx(4.0, abs=0.15)


def test_cubic_element_matrices_match_closed_forms():
    # the classical cubic element on [0, h]: mass m h/420 [...], bending EI/h^3 [...]
    h = 0.25
    beam = fem.RotatingBeam.uniform(n_elements=4, order=3)
    m_ref = h / 420 * np.array([[156, 22 * h, 54, -13 * h], [22 * h, 4 * h * h, 13 * h, -3 * h * h],
                                [54, 13 * h, 156, -22 * h], [-13 * h, -3 * h * h, -22 * h, 4 * h * h]])
    k_ref = 1 / h**3 * np.array([[12, 6 * h, -12, 6 * h], [6 * h, 4 * h * h, -6 * h, 2 * h * h],
                                 [-12, -6 * h, 12, -6 * h], [6 * h, 2 * h * h, -6 * h, 4 * h * h]])
    assert beam._elements["mass"][2] == pytest.approx(m_ref, abs=1e-15)
    assert beam._elements["bending"][2] == pytest.approx(k_ref, rel=1e-13)


def test_centrifugal_element_matrix_is_exact():
    # K2 of element i, G/lam^2 = ebar (1 - x) + (1 - x^2)/2, integrated exactly with numpy polynomials
    hub = 0.2
    ebar = hub / (1 - hub)
    beam = fem.RotatingBeam.uniform(n_elements=5, order=3, hub_offset=hub)
    a, h = 0.4, 0.2
    s = P([0, 1])                      # local coordinate on the element, x = a + h s
    x = a + h * s
    shapes = [1 - 3 * s**2 + 2 * s**3, h * (s - 2 * s**2 + s**3), 3 * s**2 - 2 * s**3, h * (s**3 - s**2)]
    g = ebar * (1 - x) + (1 - x**2) / 2
    # int G H_i' H_j' dx = int_0^1 G (dH_i/ds)(dH_j/ds) / h ds
    ref = np.array([[(g * si.deriv() * sj.deriv()).integ()(1.0) / h for sj in shapes] for si in shapes])
    assert beam._elements["centrifugal"][2] == pytest.approx(ref, rel=1e-12, abs=1e-14)


def test_assembled_load_vector_is_the_exact_integral():
    # ∫ ξ² N dξ over the beam through the public quadrature and assembly, against exact polynomial integrals
    beam = fem.RotatingBeam.uniform(n_elements=1, order=3, root="hinged")
    q = beam.quadrature
    vector = beam.assemble_vector(np.einsum("eq,eqa->ea", q.weights * q.points**2, q.values))
    s = P([0, 1])
    shapes = [1 - 3 * s**2 + 2 * s**3, s - 2 * s**2 + s**3, 3 * s**2 - 2 * s**3, s**3 - s**2]
    exact = [(s**2 * f).integ()(1.0) for f in shapes[1:]]      # hinged: the root deflection is fixed
    assert vector == pytest.approx(exact, rel=1e-14)


def test_shape_functions_properties():
    # Kronecker delta at the nodes, and completeness: rigid-body and constant-curvature fields exact
    h = 0.7
    ends = fem.hermite_cubic(np.array([0.0, h]), length=h)
    assert ends[0].tolist() == [1.0, 0.0, 0.0, 0.0] and ends[1] == pytest.approx([0, 0, 1, 0], abs=1e-15)
    x = np.linspace(0, h, 9)
    for c0, c1, c2 in [(1.0, 0.0, 0.0), (0.3, 2.0, 0.0), (0.0, 0.0, 1.5)]:
        w = c0 + c1 * x + c2 * x**2
        dofs = np.array([c0, c1, c0 + c1 * h + c2 * h * h, c1 + 2 * c2 * h])
        assert fem.hermite_cubic(x, length=h) @ dofs == pytest.approx(w, abs=1e-14)


@pytest.mark.parametrize("order", [9, 25, 60, basis.MAX_ORDER])
def test_bubbles_vanish_at_the_nodes_and_have_orthonormal_curvatures(order):
    # the monomial form of (1-t²)²P_n^(2,2) drifted by 4e-2 at order 25 and went NaN at 26
    _, w, _, _, d2 = basis.reference_basis(order, order + 4)
    ends = basis.evaluate(order, np.array([-1.0, 1.0]))
    slopes = basis.evaluate(order, np.array([-1.0, 1.0]), 1)
    assert np.max(np.abs(ends[:, 4:])) < 1e-14 and np.max(np.abs(slopes[:, 4:])) < 1e-13
    gram = (d2[:, 4:] * w[:, None]).T @ d2[:, 4:]
    assert np.max(np.abs(gram - np.eye(order - 3))) < 1e-12


def test_matrices_symmetric_positive_definite():
    beam = fem.RotatingBeam(lambda x: 1 + x, lambda x: 2 - x, n_elements=6, order=5, hub_offset=0.1)
    for mat in (beam.mass_matrix(), beam.stiffness_matrix(speed=5.0)):
        dense = mat.toarray()
        assert np.max(np.abs(dense - dense.T)) < 1e-13 * np.abs(dense).max()
        assert np.linalg.eigvalsh(dense)[0] > 0


@settings(max_examples=25, deadline=None)
@given(s1=st.floats(0.0, 15.0), s2=st.floats(0.0, 15.0))
def test_rotation_stiffens(s1, s2):
    lo, hi = sorted((s1, s2))
    beam = fem.RotatingBeam.uniform(n_elements=3, order=8)
    assert np.all(beam.modes(speed=hi, n_modes=4).frequencies
                  >= beam.modes(speed=lo, n_modes=4).frequencies * (1 - 1e-12))


def test_stations_and_callables_agree_and_converge():
    stations = np.linspace(0, 1, 6)
    ei, m = 1.0 - 0.5 * stations, 1.0 - 0.3 * stations
    a = fem.RotatingBeam(ei, m, stations=stations, n_elements=5, order=9).modes(speed=8.0, n_modes=4).frequencies
    b = fem.RotatingBeam(lambda x: 1.0 - 0.5 * x, lambda x: 1.0 - 0.3 * x, n_elements=5,
                         order=9).modes(speed=8.0, n_modes=4)
    assert a == pytest.approx(b.frequencies, rel=1e-12)
    finer = fem.RotatingBeam(lambda x: 1.0 - 0.5 * x, lambda x: 1.0 - 0.3 * x, n_elements=10, order=12)
    assert a == pytest.approx(finer.modes(speed=8.0, n_modes=4).frequencies, rel=1e-11)


def test_stations_on_a_fine_uniform_mesh_do_not_make_tiny_elements():
    stations = np.linspace(0.0, 1.0, 11)   # 0.1, 0.2, ... are not exactly on linspace(0, 1, 401)
    beam = fem.RotatingBeam(1.0 - 0.5 * stations, 1.0, stations=stations, n_elements=400, order=3)
    assert beam.n_elements == 400 and np.diff(beam.nodes).min() > 1e-3
    ref = fem.RotatingBeam(lambda x: 1.0 - 0.5 * x, 1.0, n_elements=10,
                           order=12).modes(speed=6.0, n_modes=3).frequencies
    assert beam.modes(speed=6.0, n_modes=3).frequencies == pytest.approx(ref, rel=1e-9)


def test_mode_shapes_normalized_and_clamped():
    modes = fem.RotatingBeam.uniform().modes(speed=6.0, n_modes=3)
    assert np.abs(modes.shapes).max(axis=0) == pytest.approx([1, 1, 1])
    assert np.all(modes.shapes[-1] > 0) and np.all(np.abs(modes.shapes[0]) < 1e-14)


def test_shape_values_slope_is_the_derivative_of_the_deflection():
    # a central difference of the deflection (an independent route) against the slope
    beam = fem.RotatingBeam.uniform(n_elements=3, order=6)
    vectors = beam.modes(speed=4.0, n_modes=2).vectors
    x, d = np.linspace(0.05, 0.95, 7), 1e-5
    slope = (beam.shape_values(vectors, x + d) - beam.shape_values(vectors, x - d)) / (2 * d)
    assert beam.shape_values(vectors, x, derivative=1) == pytest.approx(slope, rel=1e-7, abs=1e-8)
    assert beam.shape_values(vectors[:, 0], 0.5).shape == ()


BAD = [
    (lambda: fem.RotatingBeam.uniform(n_elements=0), ValueError, "n_elements must be an integer in [1, 10000]"),
    (lambda: fem.RotatingBeam.uniform(n_elements=10**5), ValueError, "n_elements must be an integer in [1, 10000]"),
    (lambda: fem.RotatingBeam.uniform(root="fixed"), ValueError, "root must be one of 'clamped', 'hinged'"),
    (lambda: fem.RotatingBeam.uniform(hub_offset=1.0), ValueError, "hub_offset must lie in [0, 1)"),
    (lambda: fem.RotatingBeam.uniform(hub_offset=-0.1), ValueError, "hub_offset must be non-negative"),
    (lambda: fem.RotatingBeam.uniform(order=2), ValueError, "order must be an integer from 3"),
    (lambda: fem.RotatingBeam.uniform(order=101), ValueError, "order must be an integer from 3"),
    (lambda: fem.RotatingBeam.uniform(n_elements=1000, order=100), ValueError, "degrees of freedom"),
    (lambda: fem.RotatingBeam(-1.0, 1.0), ValueError, "flexural_stiffness must be positive"),
    (lambda: fem.RotatingBeam(1.0, 0.0), ValueError, "mass_per_length must be positive"),
    (lambda: fem.RotatingBeam(1e300, 1.0), ValueError, "flexural_stiffness must be at most"),
    (lambda: fem.RotatingBeam([1.0, 2.0], 1.0), ValueError, "give the stations"),
    (lambda: fem.RotatingBeam([1.0, 2.0], 1.0, stations=[0.0, 0.5, 1.0]), ValueError,
     "flexural_stiffness has shape (2,) but stations has shape (3,)"),
    (lambda: fem.RotatingBeam([1.0, 2.0], 1.0, stations=[0.0, 0.5]), ValueError, "stations must increase"),
    (lambda: fem.RotatingBeam(lambda x: -x, 1.0), ValueError, "flexural_stiffness must return values in (0, "),
    (lambda: fem.RotatingBeam(lambda x: np.full_like(x, np.nan), 1.0), ValueError,
     "flexural_stiffness returned a value that is not finite"),
    (lambda: fem.RotatingBeam(1.0, lambda x: np.ones(3)), ValueError, "mass_per_length must return an array of shape"),
    (lambda: fem.RotatingBeam(1.0, lambda x: "heavy"), TypeError, "mass_per_length must return real numbers"),
    (lambda: fem.uniform_beam_frequencies(speed=-1.0), ValueError, "speed must lie in [0, 1000]"),
    (lambda: fem.uniform_beam_frequencies(speed=np.nan), ValueError, "speed must be finite"),
    (lambda: fem.uniform_beam_frequencies(speed=[[1.0]]), ValueError, "speed must be a scalar or a 1-D array"),
    (lambda: fem.RotatingBeam.uniform(n_elements=1, order=3).modes(speed=1.0, n_modes=3), ValueError,
     "n_modes must be an integer in [1, 2] (this model has 2 degrees of freedom"),
    (lambda: fem.RotatingBeam.uniform().modes(speed=1.0, n_modes=10**6), ValueError,
     "n_modes must be an integer in [1, 40]"),
    (lambda: fem.RotatingBeam.uniform().modes(speed=1.0, n_modes=0), ValueError, "n_modes must be an integer"),
    (lambda: fem.RotatingBeam.uniform().modes(speed=1.0, n_modes=2, points=10**9), ValueError,
     "points must be an integer in"),
    (lambda: fem.RotatingBeam.uniform().modes(speed=1e4, n_modes=2), ValueError, "speed must lie in [0, 1000]"),
    (lambda: fem.RotatingBeam.uniform().shape_values(np.ones(40), [0.5, 1.5]), ValueError, "x must lie in [0, 1]"),
    (lambda: fem.RotatingBeam.uniform().shape_values(np.ones(39), 0.5), ValueError, "vectors must have shape (40,)"),
    (lambda: fem.RotatingBeam.uniform().shape_values(np.ones(40), 0.5, derivative=4), ValueError,
     "derivative must be an integer in [0, 3]"),
    (lambda: fem.RotatingBeam.uniform().assemble_vector(np.ones((4, 11))), ValueError,
     "element_vectors must have shape (4, 12)"),
    (lambda: fem.hermite_cubic([0.5, 1.5], length=1.0), ValueError, "x must lie on the element"),
    (lambda: fem.hermite_cubic(0.5, length=0.0), ValueError, "length must be positive"),
    (lambda: basis.reference_basis(26, 10**6), ValueError, "n_points must be at most"),
]


@pytest.mark.parametrize(("call", "error", "text"), BAD, ids=[b[2][:40] for b in BAD])
def test_bad_input(call, error, text):
    with pytest.raises(error) as info:
        call()
    assert text in str(info.value)


def test_callback_exceptions_propagate_unchanged():
    def broken(x):
        raise ZeroDivisionError("the caller's own bug")

    with pytest.raises(ZeroDivisionError, match="the caller's own bug"):
        fem.RotatingBeam(broken, 1.0)


def test_campbell_follows_the_uniform_blade_and_finds_crossings():
    beam = fem.RotatingBeam.uniform()
    speeds = np.linspace(0.0, 12.0, 61)
    c = fem.campbell(beam, speeds=speeds, n_modes=5)
    assert c.frequencies[-1] == pytest.approx(fem.uniform_beam_frequencies(speed=12.0, n_modes=5), rel=1e-12)
    assert c.correlation.min() > 0.99
    # mode 2 crosses 4P where w2(lam) = 4 lam: check against a root found on the frequency itself
    (speed,) = [s for mode, n, s, _ in c.crossings([4]) if mode == 2]
    exact = brentq(lambda s: fem.uniform_beam_frequencies(speed=s, n_modes=2)[1] - 4 * s, 5.0, 10.0, xtol=1e-12)
    assert speed == pytest.approx(exact, abs=2e-3)   # linear interpolation on a 0.2 grid


def _block_blade():
    """A blade with a heavy, stiff block at 0.4-0.6 R and a light outboard tail.

    The block nearly clamps both parts, so the blade has an inboard mode (the span 0-0.4 between root and
    block, stiffened fast by the block's centrifugal load) and a tail mode (hardly changed by rotation)
    that cross near λ = 2.25 with a gap of about 1e-3 of their frequency.
    """
    stations = np.array([0.0, 0.4, 0.401, 0.599, 0.6, 1.0])
    mass = np.array([1.0, 1.0, 1000.0, 1000.0, 0.1, 0.1])
    beam = fem.RotatingBeam(np.array([1.0, 1.0, 1e4, 1e4, 0.3, 0.3]), mass, stations=stations, n_elements=10,
                            order=6)
    return beam, stations, mass


def test_campbell_tracks_modes_through_a_crossing_where_sorting_would_swap_them():
    beam, stations, mass = _block_blade()
    speeds = np.linspace(0.0, 5.0, 11)
    c = fem.campbell(beam, speeds=speeds, n_modes=5)
    # independent identification: the share of kinetic energy a mode has on the inboard span 0-0.4
    x = np.linspace(0.0, 1.0, 4001)
    density = np.interp(x, stations, mass)
    inboard_frequency, tail_frequency = [], []
    for s in speeds:
        modes = beam.modes(speed=s, n_modes=6, points=2)
        energy = density[:, None] * beam.shape_values(modes.vectors, x) ** 2
        share = np.trapezoid(energy[x <= 0.4], x[x <= 0.4], axis=0) / np.trapezoid(energy, x, axis=0)
        inboard, tail = np.flatnonzero(share > 0.99), np.flatnonzero(share < 0.01)
        inboard_frequency.append(modes.frequencies[inboard[0]])      # the lowest inboard mode
        tail_frequency.append(modes.frequencies[tail[tail > 2][0]])  # the tail's third mode
    # the test is meaningful: the two modes change order, so sorting would swap them at the crossing
    assert inboard_frequency[0] < tail_frequency[0] and inboard_frequency[-1] > tail_frequency[-1]
    assert c.frequencies[:, 3] == pytest.approx(inboard_frequency, rel=1e-12)
    assert c.frequencies[:, 4] == pytest.approx(tail_frequency, rel=1e-12)
    assert c.correlation.min() > 0.999


def test_campbell_bad_input():
    beam = fem.RotatingBeam.uniform()
    with pytest.raises(ValueError, match="speeds must be an increasing"):
        fem.campbell(beam, speeds=[3.0, 1.0], n_modes=2)
    with pytest.raises(ValueError, match=r"speeds must lie in \[0, 1000\]"):
        fem.campbell(beam, speeds=[-1.0, 1.0], n_modes=2)
    with pytest.raises(ValueError, match="speeds must be a 1-D array of at least two"):
        fem.campbell(beam, speeds=5.0)
    with pytest.raises(TypeError, match="beam must be a RotatingBeam"):
        fem.campbell("beam", speeds=[0.0, 1.0])
    diagram = fem.campbell(beam, speeds=[0.0, 6.0], n_modes=2)
    with pytest.raises(ValueError, match="harmonics must be integers from 1 to 1000"):
        diagram.crossings([0.5])
    with pytest.raises(ValueError, match="harmonics must hold at most 1000"):
        diagram.crossings(range(1, 10**9))
    assert diagram.crossings(4) == diagram.crossings([4])


def test_frobenius_bad_input():
    with pytest.raises(ValueError, match="root must be one of"):
        fem.frobenius_frequencies(speed=0.0, root="free")
    with pytest.raises(ValueError, match=r"n_modes must be an integer in \[1, 20\]"):
        fem.frobenius_frequencies(speed=0.0, n_modes=10**6)
    with pytest.raises(ValueError, match="speed·√"):
        fem.frobenius_frequencies(speed=1e6)
    with pytest.raises(ValueError, match="speed must be non-negative"):
        fem.frobenius_frequencies(speed=-1.0)


def test_the_beams_evaluators_are_its_properties():
    beam = fem.RotatingBeam(lambda x: 1.0 - 0.5 * x, lambda x: 2.0 - x, hub_offset=0.2, n_elements=3, order=5)
    x = np.linspace(0.0, 1.0, 7)
    np.testing.assert_array_equal(beam.flexural_stiffness_at(x), 1.0 - 0.5 * x)
    np.testing.assert_array_equal(beam.mass_per_length_at(x), 2.0 - x)
    # J = ∫ (2 - ξ)(h + (1 - h)ξ)² (1 - h) dξ, h = 0.2: exact for the 48-point rule (a cubic)
    h = 0.2
    exact = (1 - h) * (2 * (h**2 + h * (1 - h) + (1 - h) ** 2 / 3)
                       - (h**2 / 2 + 2 * h * (1 - h) / 3 + (1 - h) ** 2 / 4))
    assert beam.flap_inertia() == pytest.approx(exact, rel=1e-14)
    assert fem.RotatingBeam.uniform().flap_inertia() == pytest.approx(1 / 3, rel=1e-14)
    with pytest.raises(ValueError, match="x"):
        beam.mass_per_length_at(1.5)


def test_a_modal_basis_reduces_any_forcing_as_reduce_does():
    from rotorlib import aero

    beam = fem.RotatingBeam.uniform(hub_offset=0.1)
    basis = fem.modal_basis(beam, speed=6.0, n_modes=3)
    psi = np.linspace(0.0, 2 * np.pi, 9)
    for forcing in (aero.blade_forcing(advance_ratio=0.3, collective=0.1, cyclic_sin=-0.05, inflow=0.04),
                    aero.blade_forcing(advance_ratio=0.0, inflow=0.0)):
        direct = fem.reduce(beam, forcing, speed=6.0, n_modes=3, scale=7.0)
        shared = basis.reduce(forcing, scale=7.0)
        for a, b in zip(direct.coefficients(0.7), shared.coefficients(0.7), strict=True):
            np.testing.assert_array_equal(a, b)
        expected = np.array([direct.coefficients(p)[3] for p in psi])
        np.testing.assert_allclose(shared.modal_forcing(psi), expected, rtol=1e-14, atol=1e-14)
    with pytest.raises(ValueError, match="psi"):
        shared.modal_forcing(np.ones((2, 2)))


def test_flap_inertia_integrates_mass_given_at_stations_exactly():
    """m = 1 on [0, 0.5], rising linearly to 3 at the tip: J = ∫ m ξ² dξ = 1/24 + 31/48 = 0.6875 (closed form);
    one Gauss rule over the whole blade missed the kink at the station by 4e-5."""
    beam = fem.RotatingBeam(flexural_stiffness=1.0, mass_per_length=np.array([1.0, 1.0, 3.0]),
                            stations=np.array([0.0, 0.5, 1.0]))
    assert beam.flap_inertia() == pytest.approx(0.6875, rel=1e-13)
    assert fem.RotatingBeam.uniform(hub_offset=0.1).flap_inertia() == pytest.approx((1 - 0.1**3) / 3, rel=1e-13)
