"""rotorlib.stability: state matrices, eigen-stability, tracked root loci, Floquet analysis (book Ch. 4)."""

import numpy as np
import pytest
import scipy.linalg
import scipy.special

from rotorlib import stability as st
from rotorlib.flap import FlappingBlade, flap_instability_onset, hover_flap_roots
from rotorlib.periodic import PeriodicSystem, harmonic_balance
from rotorlib.stability._expm import expm_stack


def mathieu(a, q):
    """State matrix of y'' + (a - 2q cos 2t) y = 0 (period pi)."""
    return lambda t: np.array([[0.0, 1.0], [-(a - 2.0 * q * np.cos(2.0 * t)), 0.0]])


# --- constant coefficients -------------------------------------------------------------------------------------

def test_state_matrix_and_eigen_stability_closed_form():
    m, c, k = 2.0, 0.6, 5.0
    a = st.state_matrix(m, c, k)
    np.testing.assert_allclose(a, [[0.0, 1.0], [-k / m, -c / m]], rtol=0, atol=1e-15)  # reference: [[0,1],[-k/m,-c/m]]
    r = st.eigen_stability(a)
    root = np.sqrt(complex(c * c - 4 * m * k))
    expected = np.array([(-c + root) / (2 * m), (-c - root) / (2 * m)])  # closed form λ = (−c ± √(c²−4mk))/2m
    np.testing.assert_allclose(r.eigenvalues, expected, rtol=1e-13)
    assert r.eigenvalues[0].imag > 0  # sorting rule: +iω first within a pair
    np.testing.assert_allclose(r.damping_rates, -c / (2 * m), rtol=1e-13)
    np.testing.assert_allclose(r.damping_ratios, c / (2 * np.sqrt(m * k)), rtol=1e-13)  # ζ = c / 2√(mk)
    assert r.is_stable
    assert not st.eigen_stability(st.state_matrix(m, -c, k)).is_stable
    assert not st.eigen_stability(st.state_matrix(m, 0.0, k)).is_stable  # undamped: not asymptotically stable
    np.testing.assert_array_equal(st.eigen_stability(np.zeros((2, 2))).damping_ratios, [0.0, 0.0])


def test_state_matrix_two_dof_solves_with_mass():
    m = np.array([[2.0, 0.5], [0.5, 1.0]])
    c = np.array([[0.1, 0.0], [0.0, 0.2]])
    k = np.array([[3.0, -1.0], [-1.0, 1.0]])
    a = st.state_matrix(m, c, k)
    x = np.array([0.3, -0.2, 0.7, 0.1])
    # reference: the second-order equation itself, M q'' = -(C q' + K q)
    np.testing.assert_allclose(m @ (a @ x)[2:], -(c @ x[2:] + k @ x[:2]), rtol=0, atol=1e-14)
    np.testing.assert_array_equal((a @ x)[:2], x[2:])


def test_eigenvalues_sorted_by_decreasing_real_part():
    r = st.eigen_stability(np.diag([-3.0, 1.0, -0.5]))
    np.testing.assert_array_equal(r.eigenvalues.real, [1.0, -0.5, -3.0])


# --- root locus ------------------------------------------------------------------------------------------------

def test_root_locus_tracks_crossing_branches():
    rotate = np.array([[np.cos(0.4), -np.sin(0.4)], [np.sin(0.4), np.cos(0.4)]])
    p = np.linspace(0.0, 1.0, 41)
    r = st.root_locus(lambda s: rotate @ np.diag([s, 1.0 - s]) @ rotate.T, p)
    # reference: the branches are exactly s and 1 - s; they cross at s = 0.5, where sorting would swap them
    np.testing.assert_allclose(r.eigenvalues[:, 0].real, 1.0 - p, atol=1e-12)
    np.testing.assert_allclose(r.eigenvalues[:, 1].real, p, atol=1e-12)
    np.testing.assert_array_equal(r.parameter_values, p)


def test_root_locus_complex_pair_follows_damping():
    c = np.linspace(0.0, 1.0, 11)
    r = st.root_locus(lambda d: st.state_matrix(1.0, d, 1.0), c)
    expected = (-c + np.sqrt(c * c - 4.0 + 0j)) / 2.0  # closed form, the +iω root
    np.testing.assert_allclose(r.eigenvalues[:, 0], expected, atol=1e-12)


# --- Floquet -----------------------------------------------------------------------------------------------------

@pytest.mark.parametrize("q", [0.5, 1.0, 2.0, 5.0])
def test_mathieu_transition_curves(q):
    for kind, orders in (("a", (0, 1, 2)), ("b", (1, 2))):
        for m in orders:
            a = (scipy.special.mathieu_a if kind == "a" else scipy.special.mathieu_b)(m, q)
            r = st.floquet(mathieu(a, q), period=np.pi)
            # reference: scipy's characteristic values; on them the multipliers are a double (-1)^m
            assert abs(np.trace(r.transition_matrix) - 2.0 * (-1) ** m) < 1e-8, (kind, m, q)


def _damped_two_dof():
    m = np.array([[2.0, 0.3], [0.3, 1.0]])
    return PeriodicSystem(m, lambda psi: np.array([[0.4 + 0.2 * np.cos(psi), 0.1], [0.0, 0.3 + 0.1 * np.sin(2 * psi)]]),
                          lambda psi: np.array([[3.0 + np.sin(psi), -1.0], [-1.0, 2.0]]), period=2 * np.pi)


def test_liouville():
    system = _damped_two_dof()
    r = st.floquet(system)
    mass = np.array([[2.0, 0.3], [0.3, 1.0]])
    # tr A = -tr(M⁻¹C(ψ)); the cos ψ and sin 2ψ parts of C average to zero over 2π, so the integral is closed form
    integral = -2 * np.pi * np.trace(np.linalg.solve(mass, [[0.4, 0.1], [0.0, 0.3]]))
    assert abs(np.linalg.det(r.transition_matrix) / np.exp(integral) - 1.0) < 1e-12


def test_piecewise_exponential_second_order():
    system = _damped_two_dof()
    exact = st.floquet(system).transition_matrix  # reference: DOP853 at rtol 1e-12
    ks = np.array([16, 32, 64, 128, 256])
    errors = [np.abs(st.floquet(system, method="piecewise-exponential", n_steps=int(k)).transition_matrix
                     - exact).max() for k in ks]
    slope = np.polyfit(np.log(2 * np.pi / ks), np.log(errors), 1)[0]
    assert abs(slope - 2.0) < 0.2, slope


def test_constant_coefficients_multipliers():
    a = st.state_matrix(np.diag([1.0, 2.0]), np.array([[0.2, 0.1], [0.1, 0.3]]), np.array([[4.0, -1.0], [-1.0, 3.0]]))
    period = 1.7
    for method in st.METHODS:
        r = st.floquet(lambda psi: a, period=period, method=method)
        expected = np.exp(np.linalg.eigvals(a) * period)  # reference: μ = exp(λT), λ from numpy's eigvals
        np.testing.assert_allclose(np.sort_complex(r.multipliers), np.sort_complex(expected), rtol=0, atol=1e-12)
        assert r.period == period and r.method == method
    assert np.all(np.diff(np.abs(r.multipliers)) <= 1e-15)


def test_hover_flap_exponents_match_roots():
    system = FlappingBlade(lock_number=8.0).system()
    r = st.floquet(system)
    roots = hover_flap_roots(lock_number=8.0)  # reference: closed-form hover roots
    step = 2 * np.pi / r.period  # the imaginary part is defined modulo 2π/T
    for root in roots:
        gap = r.exponents - root
        gap = gap.real + 1j * (gap.imag - step * np.round(gap.imag / step))
        assert np.min(np.abs(gap)) < 1e-10
    assert r.is_stable
    assert np.all(np.abs(r.exponents.imag) <= np.pi / r.period + 1e-15)


def test_floquet_unstable_and_periodic_system_period():
    r = st.floquet(mathieu(1.0, 1.0), period=np.pi)  # inside the first instability tongue (a=1, q=1)
    assert not r.is_stable and np.abs(r.multipliers[0]) > 1
    system = _damped_two_dof()
    np.testing.assert_array_equal(st.floquet(system, period=2 * np.pi).transition_matrix,
                                  st.floquet(system).transition_matrix)


def test_plots():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    st.eigen_stability(st.state_matrix(1.0, 0.2, 4.0)).plot()
    st.root_locus(lambda d: st.state_matrix(1.0, d, 1.0), np.linspace(0, 3, 7)).plot()
    st.floquet(mathieu(1.0, 1.0), period=np.pi).plot()
    plt.close("all")


# --- bad input ---------------------------------------------------------------------------------------------------

@pytest.mark.parametrize("call, exc, word", [
    (lambda: st.state_matrix(np.zeros((2, 2)), np.eye(2), np.eye(2)), ValueError, "mass"),
    (lambda: st.state_matrix(np.eye(2), np.eye(3), np.eye(2)), ValueError, "shape"),
    (lambda: st.state_matrix(np.ones((2, 3)), np.eye(2), np.eye(2)), ValueError, "mass"),
    (lambda: st.eigen_stability([[1.0, np.nan], [0.0, 1.0]]), ValueError, "state"),
    (lambda: st.eigen_stability(np.ones((2, 3))), ValueError, "state"),
    (lambda: st.root_locus(3.0, [1.0]), TypeError, "build"),
    (lambda: st.root_locus(lambda p: np.eye(2), []), ValueError, "parameter_values"),
    (lambda: st.root_locus(lambda p: np.eye(2) if p < 1 else np.eye(3), [0.0, 2.0]), ValueError, "p = 2"),
    (lambda: st.floquet(mathieu(1, 1), period=np.pi, method="rk4"), ValueError, "piecewise-exponential"),
    (lambda: st.floquet(mathieu(1, 1), period=np.pi, method="piecewise-exponential", n_steps=0), ValueError, "n_steps"),
    (lambda: st.floquet(mathieu(1, 1), period=np.pi, method="piecewise-exponential", n_steps=10**9), ValueError,
     "n_steps"),
    (lambda: st.floquet(mathieu(1, 1), period=np.pi, method="dop853", n_steps=10), ValueError, "n_steps"),
    (lambda: st.floquet(mathieu(1, 1), period=0.0), ValueError, "period"),
    (lambda: st.floquet(mathieu(1, 1), period=-1.0), ValueError, "period"),
    (lambda: st.floquet(mathieu(1, 1)), ValueError, "period"),
    (lambda: st.floquet("A", period=1.0), TypeError, "system"),
    (lambda: st.floquet(lambda t: np.ones((2, 3)), period=1.0), ValueError, "system"),
    (lambda: st.floquet(lambda t: np.eye(2) * (np.nan if t > 0.5 else 1.0), period=1.0), ValueError,
     "system returned a value that is not finite at psi = 0.6"),
    (lambda: st.floquet(lambda t: np.eye(2) if t < 0.5 else np.eye(3), period=1.0, method="piecewise-exponential",
                        n_steps=4), ValueError, "system must return shape"),
    (lambda: st.floquet(lambda t: np.eye(2) * (1 + 0.05 * t), period=1.0), ValueError,
     "system.* not periodic with period"),
    (lambda: st.floquet(lambda t: np.eye(2) * np.cos(t), period=np.pi), ValueError,
     "system.* not periodic with period"),
    (lambda: st.floquet(_damped_two_dof(), period=3.0), ValueError, "period"),
])
def test_bad_input(call, exc, word):
    with pytest.raises(exc, match=word):
        call()


# --- the Magnus default, vectorized coefficients, the onset of instability -------------------------------------

def test_magnus_sixth_order_and_adaptive_accuracy():
    f = mathieu(1.3, 1.0)
    reference = st.floquet(f, period=np.pi, method="dop853").transition_matrix   # independent: DOP853 at rtol 1e-12
    steps = np.array([8, 16, 32, 64])
    errors = [np.max(np.abs(st.floquet(f, period=np.pi, n_steps=k).transition_matrix - reference)) for k in steps]
    slope = -np.polyfit(np.log(steps), np.log(errors), 1)[0]
    assert 5.8 < slope < 6.3, slope          # Blanes et al. (2009): the 3-node Magnus step is of order 6
    adaptive = st.floquet(f, period=np.pi)
    assert adaptive.method == "magnus" and 64 <= adaptive.n_steps <= 512
    # the DOP853 reference is itself good to ~1e-12 at these tolerances
    assert np.max(np.abs(adaptive.transition_matrix - reference)) < 5e-12


def test_vectorized_from_function_matches_per_point():
    blade = FlappingBlade(lock_number=8.0, advance_ratio=0.4, collective=0.1, cyclic_sin=-0.05)

    def one(psi):
        c, k, f = blade.coefficients(psi)
        return 1.0, float(c), float(k), float(f)

    psi = np.linspace(0.0, 2 * np.pi, 37)
    per_point = PeriodicSystem.from_function(one)
    batched = blade.system()
    for a, b in zip(per_point.at(psi), batched.at(psi), strict=True):
        np.testing.assert_allclose(b, a, rtol=0, atol=1e-15)
    np.testing.assert_allclose(batched.homogeneous().state_matrix(psi), per_point.state_matrix(psi), atol=1e-15)
    assert not np.any(batched.homogeneous().at(psi).forcing)
    with pytest.raises(ValueError, match="damping"):
        PeriodicSystem.from_function(lambda p: (1.0, np.ones(3), np.atleast_1d(p) * 0 + 1.0, 0.0),
                                     vectorized=True).at(psi)


def _hill_determinant(gamma, nu, mu, n_harmonics=30):
    """det of the harmonic-balance (Hill) matrix of beta'' + C beta' + K beta = 0, rows scaled by 1/(1 + n^2).

    C = gamma (1/8 + mu sin psi / 6), K = nu^2 + gamma mu cos psi (1/6 + mu sin psi / 4), written out here from
    the flap equation (Johnson 1980, Eq. 5.25): a Floquet multiplier +1 is a 2 pi-periodic solution, a zero of det.
    """
    n = np.arange(-n_harmonics, n_harmonics + 1)
    d = n[:, None] - n[None, :]

    def series(c0, c1, c2):
        return np.select([d == 0, d == 1, d == -1, d == 2, d == -2], [c0, c1, np.conj(c1), c2, np.conj(c2)], 0)

    damping = series(gamma / 8, gamma * mu / 12j, 0)
    stiffness = series(nu**2, gamma * mu / 12, gamma * mu**2 / 16j)
    hill = np.diag(-n**2 + 0j) + 1j * n[None, :] * damping + stiffness
    return np.linalg.det(hill / (1 + n[:, None] ** 2)).real


@pytest.mark.parametrize("gamma, nu", [(4.0, 1.0), (12.0, 1.189)])
def test_flap_onset_against_hill_determinant(gamma, nu):
    import scipy.optimize

    onset = flap_instability_onset(lock_number=gamma, flap_frequency=nu)
    assert onset.kind == "+1"
    mu = onset.parameter
    root = scipy.optimize.brentq(lambda m: _hill_determinant(gamma, nu, m), mu - 0.02, mu + 0.02, xtol=1e-13)
    assert abs(mu - root) < 1e-9                   # Brent to 1e-10 on a Magnus modulus good to ~1e-12
    # Liouville: the product of the multipliers is exp(-pi gamma / 4) at every mu, so the other one is that
    np.testing.assert_allclose(np.sort(np.abs(onset.floquet.multipliers)), [np.exp(-np.pi * gamma / 4), 1.0],
                               rtol=1e-9)
    assert np.all(onset.largest_modulus[:-1] < 1.0) and onset.largest_modulus[-1] > 1.0


def test_instability_onset_closed_form_and_no_onset():
    decay = lambda p: st.floquet(lambda psi: np.array([[p - 1.0]]), period=1.0)   # noqa: E731  multiplier e^(p-1)
    assert abs(st.instability_onset(decay, 0.0, 2.0).parameter - 1.0) < 1e-9
    none = st.instability_onset(decay, 0.0, 0.5)
    assert none.parameter is None and none.floquet is None and none.kind is None and none.grid[-1] == 0.5


@pytest.mark.parametrize("call, exc, word", [
    (lambda: st.instability_onset(3, 0.0, 1.0), TypeError, "analyse"),
    (lambda: st.instability_onset(lambda p: 1.0, 0.0, 1.0), TypeError, "FloquetResult"),
    (lambda: st.instability_onset(lambda p: st.floquet(lambda s: np.array([[p]]), period=1.0), 1.0, 0.0), ValueError,
     "start"),
    (lambda: st.instability_onset(lambda p: st.floquet(lambda s: np.array([[p]]), period=1.0), 0.5, 1.0), ValueError,
     "stable at start"),
    (lambda: st.instability_onset(lambda p: st.floquet(lambda s: np.array([[p]]), period=1.0), -1.0, 1.0, step=0.0),
     ValueError, "step"),
    (lambda: st.instability_onset(lambda p: st.floquet(lambda s: np.array([[p]]), period=1.0), -1.0, 1.0, xtol=0.0),
     ValueError, "xtol"),
    (lambda: flap_instability_onset(lock_number=0.0), ValueError, "lock_number"),
    (lambda: flap_instability_onset(lock_number=8.0, max_advance_ratio=3.5), ValueError, "max_advance_ratio"),
    (lambda: FlappingBlade(lock_number=8.0, advance_ratio=3.5), ValueError, "advance_ratio"),
])
def test_onset_bad_input(call, exc, word):
    with pytest.raises(exc, match=word):
        call()


# --- found by a hostile review -----------------------------------------------------------------------------------

def _mathieu_system(a, q):
    return PeriodicSystem.from_function(lambda t: (1.0, 0.0, a - 2 * q * np.cos(2 * t), 0.0), period=np.pi,
                                        vectorized=True)


def test_onset_of_a_neutral_system_is_the_transition_curve():
    # undamped Mathieu: |Λ| = 1 up to round-off inside the stable band; the onset is scipy's b1(q)
    onset = st.instability_onset(lambda a: st.floquet(_mathieu_system(a, 0.5)), 0.0, 0.9, step=0.05)
    assert abs(onset.parameter - scipy.special.mathieu_b(1, 0.5)) < 1e-8
    assert st.instability_onset(lambda a: st.floquet(_mathieu_system(a, 0.1)), 0.2, 0.8, step=0.1).parameter is None


def test_round_off_floor_is_reported_not_hidden():
    a, q = scipy.special.mathieu_a(0, 20.0), 20.0     # the solution grows ~5e3-fold inside the period
    with pytest.warns(RuntimeWarning, match="stops improving"):
        r = st.floquet(_mathieu_system(a, q))
    assert abs(np.trace(r.transition_matrix) - 2.0) < 1e-7   # on the curve a0(20): tr Φ = 2


def test_exponents_principal_branch_and_many_pieces():
    r = st.floquet(lambda p: np.array([[-0.1, 1.0], [-1.0, -0.1]]), period=np.pi)   # multipliers e^(-0.1 pi) (-1, -1)
    np.testing.assert_allclose(r.exponents, [-0.1 + 1j, -0.1 + 1j], atol=1e-12)   # +π/T, never −π/T
    r = st.floquet(PeriodicSystem(1.0, 0.1, 1.0), n_steps=400_000)               # 1.2e6 azimuths, in blocks
    # 4e5 products of exponentials: round-off ~ sqrt(K) eps to K eps, 1e-11 measured
    np.testing.assert_allclose(np.abs(r.multipliers), np.exp(-0.1 * np.pi), rtol=1e-10)


def test_callback_errors_keep_their_meaning():
    class Picky(ValueError):
        def __init__(self, a, b):
            super().__init__(a)

    def raiser(p):
        raise Picky("x", "y")

    with pytest.raises(ValueError, match="psi = 0: x"):
        st.floquet(raiser, period=1.0)
    # a number is 1x1
    assert st.floquet(lambda p: -1, period=1.0).multipliers[0] == pytest.approx(np.exp(-1.0), rel=1e-12)


def test_stacked_exponential_against_scipy():
    rng = np.random.default_rng(3)
    for n, scale in ((1, 0.3), (2, 0.5), (4, 3.0), (6, 40.0)):
        x = rng.normal(size=(50, n, n)) * scale
        # reference: scipy.linalg.expm one matrix at a time (its own scaling per matrix)
        reference = np.array([scipy.linalg.expm(m) for m in x])
        size = np.maximum(1.0, np.abs(reference).max(axis=(1, 2), keepdims=True))
        # Padé 13 with scaling is backward stable; the forward error grows with the squarings (~s·κ·eps)
        assert np.max(np.abs(expm_stack(x) - reference) / size) < 1e-11, (n, scale)


@pytest.mark.parametrize("call, exc, word", [
    (lambda: st.state_matrix(1e-300, 1e300, 1e300), ValueError, "stiffness"),
    (lambda: st.eigen_stability([[1e308, 1e308], [1e308, 1e308]]), ValueError, "state"),
    (lambda: st.root_locus(lambda p: [[1, 2], [3]], [1.0]), TypeError, "square matrix"),
])
def test_overflow_and_ragged_input_named(call, exc, word):
    with pytest.raises(exc, match=word):
        call()


def test_vectorized_from_function_messages():
    psi = np.linspace(0.0, 6.2, 632)
    nan_at = PeriodicSystem.from_function(lambda p: (1.0, 0.1, np.where(np.abs(p - 0.98) < 0.01, np.nan, 1.0), 0.0),
                                          vectorized=True)
    with pytest.raises(ValueError,
                       match=r"the system's coefficients\(psi\)\[2\] \(stiffness\) .* not finite at psi = 0.97"):
        nan_at.at(psi)                                      # the azimuth itself, not the range
    with pytest.raises(ValueError, match="first axis runs over the azimuths"):
        PeriodicSystem.from_function(lambda p: (np.eye(2), np.eye(2), np.eye(2), np.zeros(2)), vectorized=True)


def test_period_and_n_harmonics_are_keyword_only():
    # the system is positional; period (floquet) and n_harmonics (harmonic_balance) are named
    with pytest.raises(TypeError):
        st.floquet(lambda psi: np.array([[-1.0]]), 1.0)
    with pytest.raises(TypeError):
        harmonic_balance(PeriodicSystem(1.0, 0.5, 1.0, 1.0), 3)


def test_match_branches_keeps_crossing_branches_and_unfolds_exponents():
    """Two lines λ = ±(p - 1) cross at p = 1: sorting swaps them there, matching by prediction does not.
    A Floquet exponent found at -0.05i (folded into one strip of width 1/rev) belongs to the branch predicted
    at 0.95i: the family c + ik contains it (the reference is the unfolded value itself, 0.1 + 0.95i)."""
    p = np.linspace(0.0, 2.0, 21)
    exact = np.stack([p - 1.0, 1.0 - p], axis=1).astype(complex)
    rows = [exact[0], exact[1]]
    for k in range(2, p.size):
        rows.append(st.match_branches(2 * rows[-1] - rows[-2], exact[k][::-1])[0])
    assert np.allclose(np.array(rows), exact, atol=1e-14)
    assert not np.allclose(np.sort(exact.real, axis=1), exact.real)     # sorting would have swapped them
    values, order, distance = st.match_branches([0.1 + 0.95j, 0.3 - 0.2j], [0.3 - 0.2j, 0.1 - 0.05j], fold=1.0)
    assert np.allclose(values, [0.1 + 0.95j, 0.3 - 0.2j], atol=1e-14) and order.tolist() == [1, 0]
    assert distance < 1e-14
    with pytest.raises(ValueError, match="candidates must hold one value per branch"):
        st.match_branches([1.0, 2.0], [1.0])
    for fold in (0.0, 1e-310):
        with pytest.raises(ValueError, match=r"fold must lie in \[1e-09, 1e\+09\]"):
            st.match_branches([1.0], [1.0], fold=fold)
