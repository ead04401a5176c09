"""The rotating beam by finite elements, against an independent high-precision oracle.

Oracle: the Frobenius power-series solution of Wright et al. (1982), evaluated
at 40 digits with mpmath (rotorlib.fem.series, which shares no code with the
finite elements). Published 4-5 digit
values: Wright et al. (1982) and Hodges & Rutkowski (1981), as quoted in the
issue and the book's Table 5.2 comparison.
"""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from numpy.polynomial import Polynomial as P

from rotorlib import fem
from rotorlib.fem import basis


@pytest.fixture(scope="module")
def oracle():
    cache = {}

    def get(speed, root="clamped", hub=0.0):
        key = (speed, root, hub)
        if key not in cache:
            guess = fem.RotatingBeam.uniform(root=root, hub_offset=hub).modes(speed, 5).frequencies
            cache[key] = np.array(fem.frobenius_frequencies(guess, speed, root=root, hub_offset=hub))
        return cache[key]

    return get


CASES = [(s, r, h) for s in (0.0, 3.0, 6.0, 9.0, 12.0) for r in fem.ROOTS for h in (0.0, 0.1)
         if not (r == "hinged" and s == 0.0)]


@pytest.mark.parametrize(("speed", "root", "hub"), CASES)
def test_default_frequencies_within_1e_9_of_the_oracle(oracle, speed, root, hub):
    w = fem.uniform_beam_frequencies(speed, 5, root=root, hub_offset=hub)
    assert np.max(np.abs(w / oracle(speed, root, hub) - 1)) < 1e-9


def test_published_values():
    # Wright et al. (1982) / Hodges & Rutkowski (1981), 4-5 digits
    assert fem.uniform_beam_frequencies(0.0, 3) == pytest.approx([3.5160, 22.0345, 61.6972], abs=6e-5)
    assert fem.uniform_beam_frequencies(12.0, 3) == pytest.approx([13.1702, 37.6031, 79.6145], abs=6e-5)


def test_hinged_rigid_mode_is_exactly_one_per_rev():
    speeds = np.array([0.5, 3.0, 12.0])
    w = fem.uniform_beam_frequencies(speeds, 3, root="hinged")
    assert w[:, 0] == pytest.approx(speeds, rel=1e-12)
    assert fem.uniform_beam_frequencies(0.0, 2, root="hinged")[0] == pytest.approx(0.0, abs=1e-6)


def test_2000_cubic_elements_keep_their_accuracy(oracle):
    w = fem.uniform_beam_frequencies(12.0, 5, n_elements=2000)
    assert np.max(np.abs(w / oracle(12.0) - 1)) < 1e-8   # target 1e-6; measured ~1e-12


def test_cubic_convergence_rate_is_h4(oracle):
    ref = oracle(6.0)
    n = np.array([8, 16, 32, 64])
    err = np.array([abs(fem.uniform_beam_frequencies(6.0, 3, n_elements=k)[2] / ref[2] - 1) for k in n])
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


def test_shape_functions_properties():
    # Kronecker delta at the nodes, and completeness: rigid-body and constant-curvature fields exact
    h = 0.7
    ends = fem.hermite_cubic(np.array([0.0, h]), h)
    assert ends[0].tolist() == [1.0, 0.0, 0.0, 0.0] and ends[1] == pytest.approx([0, 0, 1, 0], abs=1e-15)
    x = np.linspace(0, h, 9)
    for c0, c1, c2 in [(1.0, 0.0, 0.0), (0.3, 2.0, 0.0), (0.0, 0.0, 1.5)]:
        w = c0 + c1 * x + c2 * x**2
        dofs = np.array([c0, c1, c0 + c1 * h + c2 * h * h, c1 + 2 * c2 * h])
        assert fem.hermite_cubic(x, h) @ dofs == pytest.approx(w, abs=1e-14)
    # bubbles vanish with their slope at both ends; their curvatures are orthonormal
    _, w, _, _, d2 = basis.reference_basis(9, 14)
    ends = basis.evaluate(9, np.array([-1.0, 1.0]))
    slopes = basis.evaluate(9, np.array([-1.0, 1.0]), 1)
    assert np.max(np.abs(ends[:, 4:])) < 1e-14 and np.max(np.abs(slopes[:, 4:])) < 1e-13
    gram = (d2[:, 4:] * w[:, None]).T @ d2[:, 4:]
    assert gram == pytest.approx(np.eye(6), abs=1e-12)


def test_matrices_symmetric_positive_definite():
    beam = fem.RotatingBeam(lambda x: 1 + x, lambda x: 2 - x, n_elements=6, order=5, hub_offset=0.1)
    for mat in (beam.mass_matrix(), beam.stiffness_matrix(5.0)):
        dense = mat.toarray()
        assert np.max(np.abs(dense - dense.T)) < 1e-13 * np.abs(dense).max()
        assert np.linalg.eigvalsh(dense)[0] > 0


@settings(max_examples=25, deadline=None)
@given(s1=st.floats(0.0, 15.0), s2=st.floats(0.0, 15.0))
def test_rotation_stiffens(s1, s2):
    lo, hi = sorted((s1, s2))
    beam = fem.RotatingBeam.uniform(n_elements=3, order=8)
    assert np.all(beam.modes(hi, 4).frequencies >= beam.modes(lo, 4).frequencies * (1 - 1e-12))


def test_stations_and_callables_agree_and_converge():
    stations = np.linspace(0, 1, 6)
    ei, m = 1.0 - 0.5 * stations, 1.0 - 0.3 * stations
    a = fem.RotatingBeam(ei, m, stations=stations, n_elements=5, order=9).modes(8.0, 4).frequencies
    b = fem.RotatingBeam(lambda x: 1.0 - 0.5 * x, lambda x: 1.0 - 0.3 * x, n_elements=5, order=9).modes(8.0, 4)
    assert a == pytest.approx(b.frequencies, rel=1e-12)
    finer = fem.RotatingBeam(lambda x: 1.0 - 0.5 * x, lambda x: 1.0 - 0.3 * x, n_elements=10, order=12)
    assert a == pytest.approx(finer.modes(8.0, 4).frequencies, rel=1e-11)


def test_stations_on_a_fine_uniform_mesh_do_not_make_tiny_elements():
    stations = np.linspace(0.0, 1.0, 11)   # 0.1, 0.2, ... are not exactly on linspace(0, 1, 401)
    beam = fem.RotatingBeam(1.0 - 0.5 * stations, 1.0, stations=stations, n_elements=400, order=3)
    assert beam.n_elements == 400 and np.diff(beam.nodes).min() > 1e-3
    ref = fem.RotatingBeam(lambda x: 1.0 - 0.5 * x, 1.0, n_elements=10, order=12).modes(6.0, 3).frequencies
    assert beam.modes(6.0, 3).frequencies == pytest.approx(ref, rel=1e-9)


def test_mode_shapes_normalized_and_clamped():
    modes = fem.RotatingBeam.uniform().modes(6.0, 3)
    assert np.abs(modes.shapes).max(axis=0) == pytest.approx([1, 1, 1])
    assert np.all(modes.shapes[-1] > 0) and np.all(np.abs(modes.shapes[0]) < 1e-14)
    assert modes.per_rev == pytest.approx(modes.frequencies / 6.0)


BAD = [
    (lambda: fem.RotatingBeam.uniform(n_elements=0), ValueError, "n_elements must be a positive integer"),
    (lambda: fem.RotatingBeam.uniform(root="fixed"), ValueError, "root must be one of 'clamped', 'hinged'"),
    (lambda: fem.RotatingBeam.uniform(hub_offset=1.0), ValueError, "hub_offset must lie in [0, 1)"),
    (lambda: fem.RotatingBeam.uniform(hub_offset=-0.1), ValueError, "hub_offset must be non-negative"),
    (lambda: fem.RotatingBeam.uniform(order=2), ValueError, "order must be at least 3"),
    (lambda: fem.RotatingBeam(-1.0, 1.0), ValueError, "flexural_stiffness must be positive"),
    (lambda: fem.RotatingBeam(1.0, 0.0), ValueError, "mass_per_length must be positive"),
    (lambda: fem.RotatingBeam([1.0, 2.0], 1.0), ValueError, "give the stations"),
    (lambda: fem.RotatingBeam([1.0, 2.0], 1.0, stations=[0.0, 0.5, 1.0]), ValueError,
     "flexural_stiffness has shape (2,) but stations has shape (3,)"),
    (lambda: fem.RotatingBeam([1.0, 2.0], 1.0, stations=[0.0, 0.5]), ValueError, "stations must increase"),
    (lambda: fem.RotatingBeam(lambda x: -x, 1.0), ValueError, "flexural_stiffness must return finite positive"),
    (lambda: fem.uniform_beam_frequencies(-1.0), ValueError, "speed must be non-negative"),
    (lambda: fem.uniform_beam_frequencies(np.nan), ValueError, "speed must be finite"),
    (lambda: fem.RotatingBeam.uniform(n_elements=1, order=3).modes(1.0, 3), ValueError,
     "n_modes = 3 exceeds the 2 degrees of freedom"),
    (lambda: fem.RotatingBeam.uniform().modes(1.0, 0), ValueError, "n_modes must be a positive integer"),
]


@pytest.mark.parametrize(("call", "error", "text"), BAD, ids=[b[2][:40] for b in BAD])
def test_bad_input(call, error, text):
    with pytest.raises(error) as info:
        call()
    assert text in str(info.value)


def test_campbell_tracks_modes_and_finds_crossings():
    beam = fem.RotatingBeam.uniform()
    speeds = np.linspace(0.0, 12.0, 61)
    c = fem.campbell(beam, speeds, 5)
    assert c.frequencies[-1] == pytest.approx(fem.uniform_beam_frequencies(12.0, 5), rel=1e-12)
    assert c.correlation.min() > 0.99
    # mode 2 crosses 4P where w2(lam) = 4 lam: check against a root found on the frequency itself
    from scipy.optimize import brentq

    (speed,) = [s for mode, n, s, _ in c.crossings([4]) if mode == 2]
    exact = brentq(lambda s: fem.uniform_beam_frequencies(s, 2)[1] - 4 * s, 5.0, 10.0, xtol=1e-12)
    assert speed == pytest.approx(exact, abs=2e-3)   # linear interpolation on a 0.2 grid


def test_frobenius_reports_failure_and_bad_guesses():
    with pytest.raises(ValueError, match="guesses must be positive"):
        fem.frobenius_frequencies([-1.0], 0.0)
    with pytest.raises(ValueError, match="root must be one of"):
        fem.frobenius_frequencies([3.5], 0.0, root="free")


def test_campbell_bad_input():
    beam = fem.RotatingBeam.uniform()
    with pytest.raises(ValueError, match="speeds must be an increasing"):
        fem.campbell(beam, [3.0, 1.0], 2)
    with pytest.raises(ValueError, match="speeds must be non-negative"):
        fem.campbell(beam, [-1.0, 1.0], 2)
