"""rotorlib.beams against published roots, asymptotics and the beam equation itself.

Published roots: Blevins, Formulas for Natural Frequency and Mode Shape (1979),
Table 8-1 (6-7 significant digits, hence the 5e-7 tolerance); the book's
7.8547 (cantilever mode 3) and 10.2101 (pinned-free mode 3) agree with them.
"""

import numpy as np
import pytest

from rotorlib import beams

PUBLISHED = {
    "clamped-free": [1.875104, 4.694091, 7.854757],
    "pinned-free": [3.926602, 7.068583, 10.210176],
    "free-free": [4.730041, 7.853205, 10.995608],
    "clamped-clamped": [4.730041, 7.853205, 10.995608],
    "clamped-pinned": [3.926602, 7.068583, 10.210176],
    "pinned-pinned": [np.pi, 2 * np.pi, 3 * np.pi],
}
# the original (unbounded) characteristic equations, for residual checks
EQUATIONS = {
    "clamped-free": lambda x: 1 + np.cos(x) * np.cosh(x),
    "pinned-free": lambda x: np.tan(x) - np.tanh(x),
    "free-free": lambda x: np.cos(x) * np.cosh(x) - 1,
    "clamped-clamped": lambda x: np.cos(x) * np.cosh(x) - 1,
    "clamped-pinned": lambda x: np.tan(x) - np.tanh(x),
    "pinned-pinned": lambda x: np.sin(x),
}
# derivative orders that must vanish at x = 0 and at x = L
CONDITIONS = {"clamped": (0, 1), "pinned": (0, 2), "free": (2, 3)}
GAUSS_X, GAUSS_W = np.polynomial.legendre.leggauss(200)
GAUSS_X = 0.5 * (GAUSS_X + 1.0)  # on [0, 1]
GAUSS_W = 0.5 * GAUSS_W


@pytest.mark.parametrize("boundary", beams.BOUNDARIES)
def test_roots_match_published_values(boundary):
    assert beams.characteristic_roots(boundary=boundary, n_modes=3) == pytest.approx(PUBLISHED[boundary], abs=5e-7)


@pytest.mark.parametrize("boundary", beams.BOUNDARIES)
def test_roots_solve_their_equation_to_round_off(boundary):
    roots = beams.characteristic_roots(boundary=boundary, n_modes=20)
    assert np.all(np.diff(roots) > 2.0)  # ascending, one per ~pi
    for r in roots[:6]:
        # a relative step of 1e-12 in the root must change the sign of the residual
        lo, hi = EQUATIONS[boundary](r * (1 - 1e-12)), EQUATIONS[boundary](r * (1 + 1e-12))
        assert lo * hi < 0 or abs(EQUATIONS[boundary](r)) < 1e-9


@pytest.mark.parametrize("boundary", beams.BOUNDARIES)
def test_roots_approach_asymptotic_formula(boundary):
    # error of the leading asymptotic formula falls like 2 e^{-beta L}
    roots = beams.characteristic_roots(boundary=boundary, n_modes=12)
    approx = beams.asymptotic_roots(boundary=boundary, n_modes=12)
    assert np.all(np.abs(roots - approx)[5:] < 3 * np.exp(-approx[5:]) + 1e-13)


def test_cantilever_root_second_order_asymptotics():
    # 1 + cos x cosh x = 0 with x = x0 + d, cos x0 = 0: d = 2 (-1)^{n+1} e^{-x0} + O(e^{-2 x0})
    n = np.arange(6, 13)
    x0 = (2 * n - 1) * np.pi / 2
    predicted = x0 + 2 * (-1.0) ** (n + 1) * np.exp(-x0)
    assert beams.characteristic_roots(boundary="clamped-free", n_modes=12)[5:] == pytest.approx(predicted, abs=1e-12)


@pytest.mark.parametrize("boundary", beams.BOUNDARIES)
@pytest.mark.parametrize("mode", [1, 2, 5, 25])
def test_mode_shapes_satisfy_boundary_conditions(boundary, mode):
    left, right = boundary.split("-")
    lam = beams.characteristic_roots(boundary=boundary, n_modes=mode)[-1]
    for end, x in ((left, 0.0), (right, 1.0)):
        for k in CONDITIONS[end]:
            value = beams.mode_shape(x, boundary=boundary, mode=mode, length=1.0, derivative=k) / lam**k
            assert abs(value) < 1e-11, (end, k, value)


@pytest.mark.parametrize("boundary", beams.BOUNDARIES)
def test_mode_shapes_satisfy_the_beam_equation(boundary):
    # phi'''' = beta^4 phi: check with derivative 3 differentiated by central differences
    x = np.linspace(0.05, 0.95, 19)
    for mode in (1, 4):
        lam = beams.characteristic_roots(boundary=boundary, n_modes=mode)[-1]
        h = 1e-5
        d4 = (beams.mode_shape(x + h, boundary=boundary, mode=mode, length=1.0, derivative=3)
              - beams.mode_shape(x - h, boundary=boundary, mode=mode, length=1.0, derivative=3)) / (2 * h)
        phi = beams.mode_shape(x, boundary=boundary, mode=mode, length=1.0)
        assert np.max(np.abs(d4 - lam**4 * phi)) < 1e-6 * lam**4


@pytest.mark.parametrize("boundary", beams.BOUNDARIES)
def test_mode_shapes_orthonormal(boundary):
    phi = np.array([beams.mode_shape(GAUSS_X, boundary=boundary, mode=r, length=1.0) for r in range(1, 13)])
    gram = (phi * GAUSS_W) @ phi.T
    assert np.max(np.abs(gram - np.eye(12))) < 1e-10


def test_cantilever_matches_classical_closed_form_low_modes():
    x = np.linspace(0, 1, 11)
    for mode in (1, 2, 3):
        lam = beams.characteristic_roots(boundary="clamped-free", n_modes=mode)[-1]
        sigma = (np.cosh(lam) + np.cos(lam)) / (np.sinh(lam) + np.sin(lam))
        classic = np.cosh(lam * x) - np.cos(lam * x) - sigma * (np.sinh(lam * x) - np.sin(lam * x))
        assert beams.mode_shape(x, boundary="clamped-free", mode=mode, length=1.0) == pytest.approx(classic, abs=1e-12)


@pytest.mark.parametrize("mode", [10, 30, 60])
def test_cantilever_high_modes_match_the_asymptotic_shape(mode):
    # for large beta L: phi = e^{-bx} - cos bx + sin bx + (sin bL - cos bL) e^{b(x - L)}, exact to O(e^{-bL})
    lam = beams.characteristic_roots(boundary="clamped-free", n_modes=mode)[-1]
    x = np.linspace(0, 1, 501)
    xi = lam * x
    ref = np.exp(-xi) - np.cos(xi) + np.sin(xi) + (np.sin(lam) - np.cos(lam)) * np.exp(xi - lam)
    phi = beams.mode_shape(x, boundary="clamped-free", mode=mode, length=1.0)
    assert np.max(np.abs(phi - ref)) < 1e-9 + 10 * np.exp(-lam)


def test_pinned_pinned_is_a_sine():
    x = np.linspace(0, 2.0, 9)
    assert beams.mode_shape(x, boundary="pinned-pinned", mode=3, length=2.0) == pytest.approx(
        np.sqrt(2) * np.sin(3 * np.pi * x / 2.0), abs=1e-13)


def test_natural_frequencies_against_published_values_and_scaling():
    # Blevins (1979) Table 8-1 gives (beta L)^2 = 3.51602, 22.0345 for the cantilever (6 digits, hence 2e-6);
    # with EI = 2, m = 0.5, L = 3 the factor sqrt(EI/(m L^4)) is 2/9 exactly
    w = beams.natural_frequencies(boundary="clamped-free", n_modes=2, flexural_stiffness=2.0, mass_per_length=0.5,
                                  length=3.0)
    assert w == pytest.approx(np.array([3.51602, 22.0345]) * 2.0 / 9.0, rel=2e-6)

    # the laws that define the scaling: omega ~ L^-2, ~ EI^(1/2), ~ m^(-1/2) (exact, to round-off)
    def base(ei=1.0, m=1.0, length=1.0):
        return beams.natural_frequencies(boundary="free-free", n_modes=3, flexural_stiffness=ei, mass_per_length=m,
                                         length=length)

    assert base(length=2.0) == pytest.approx(base() / 4.0, rel=1e-14)
    assert base(ei=9.0) == pytest.approx(base() * 3.0, rel=1e-14)
    assert base(m=4.0) == pytest.approx(base() / 2.0, rel=1e-14)
    # a length of 1e-200 m would need L^4 = 1e-800 in the textbook form; the frequencies themselves are 1e400: refused
    with pytest.raises(ValueError, match=r"flexural_stiffness=.*length="):
        base(length=1e-200)
    assert np.all(np.isfinite(base(length=1e-100)))   # L^4 underflows but (beta/L)^2 does not


@pytest.mark.parametrize("boundary", ["clamped-free", "free-free", "pinned-free"])
def test_high_mode_is_normalized_and_meets_its_end_conditions(boundary):
    # mode 2000 (beta L ~ 6300): the closed-form normalization against a composite Gauss rule, 20 points on each
    # of 2000 panels (a panel spans half a wavelength; the 20-point rule is then exact to far below 1e-12)
    mode = 2000
    nodes, weights = np.polynomial.legendre.leggauss(20)
    edges = np.linspace(0.0, 1.0, 2001)
    half = 0.5 * np.diff(edges)[:, None]
    x = (edges[:-1, None] + half * (nodes + 1.0)).ravel()
    phi = beams.mode_shape(x, boundary=boundary, mode=mode, length=1.0)
    assert np.dot((half * weights).ravel(), phi**2) == pytest.approx(1.0, abs=1e-10)
    left, right = boundary.split("-")
    lam = beams.characteristic_roots(boundary=boundary, n_modes=mode)[-1]
    for end, x in ((left, 0.0), (right, 1.0)):
        for k in CONDITIONS[end]:
            assert abs(beams.mode_shape(x, boundary=boundary, mode=mode, length=1.0, derivative=k) / lam**k) < 1e-9


def test_bad_input():
    with pytest.raises(ValueError, match="'pinned-pinned', 'clamped-free'"):
        beams.characteristic_roots(boundary="cantilever", n_modes=3)
    with pytest.raises(ValueError, match=r"n_modes must be an integer in \[1, 10000\]"):
        beams.characteristic_roots(boundary="clamped-free", n_modes=0)
    with pytest.raises(TypeError, match="n_modes must be an integer"):
        beams.characteristic_roots(boundary="clamped-free", n_modes=2.0)
    with pytest.raises(ValueError, match=r"n_modes must be an integer in \[1, 10000\]"):
        beams.natural_frequencies(boundary="free-free", n_modes=10**6, flexural_stiffness=1.0, mass_per_length=1.0,
                                  length=1.0)
    with pytest.raises(ValueError, match=r"mode must be an integer in \[1, 10000\]"):
        beams.mode_shape(0.5, boundary="clamped-free", mode=0, length=1.0)
    with pytest.raises(ValueError, match=r"x must lie in \[0, length\]"):
        beams.mode_shape([0.5, 1.5], boundary="clamped-free", mode=1, length=1.0)
    with pytest.raises(ValueError, match="derivative must be 0, 1, 2 or 3"):
        beams.mode_shape(0.5, boundary="clamped-free", mode=1, length=1.0, derivative=4)
    with pytest.raises(ValueError, match="length must be positive"):
        beams.mode_shape(0.5, boundary="clamped-free", mode=1, length=-1.0)
    with pytest.raises(ValueError, match="flexural_stiffness must be positive"):
        beams.natural_frequencies(boundary="free-free", n_modes=2, flexural_stiffness=0.0, mass_per_length=1.0,
                                  length=1.0)
    with pytest.raises(ValueError, match="boundary must be one of"):
        beams.mode_shape(0.5, boundary=None, mode=1, length=1.0)
