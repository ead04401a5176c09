"""rotorlib.periodic: the one input type of chapters 3-5."""

import numpy as np
import pytest

import rotorlib as rl
from rotorlib.periodic import PeriodicSystem

RNG = np.random.default_rng(3)
_A = RNG.normal(size=(3, 3))
MASS = _A @ _A.T + 3 * np.eye(3)   # symmetric positive definite, not diagonal


def damping(psi):
    return np.array([[1.0, 0.2, 0.0], [0.1, 2.0, 0.3], [0.0, 0.4, 1.5]]) * (1 + 0.3 * np.sin(psi))


def stiffness(psi):
    return np.diag([4.0, 9.0, 16.0]) + 0.5 * np.cos(2 * psi) * np.ones((3, 3))


def forcing(psi):
    return np.array([np.sin(psi), 0.0, np.cos(3 * psi)])


SYSTEM = PeriodicSystem(MASS, damping, stiffness, forcing)


def test_state_matrix_turns_the_second_order_equation_into_first_order():
    # x' = A x with x = (q, q') must give q'' that satisfies M q'' + C q' + K q = 0 (the definition, not the formula)
    for psi in (0.0, 0.7, 2.5):
        a = SYSTEM.state_matrix(psi)
        x = RNG.normal(size=6)
        q, v = x[:3], x[3:]
        dx = a @ x
        assert dx[:3] == pytest.approx(v, abs=1e-15)
        assert MASS @ dx[3:] + damping(psi) @ v + stiffness(psi) @ q == pytest.approx(np.zeros(3), abs=1e-12)


def test_one_dof_state_matrix_is_the_companion_matrix():
    sys = PeriodicSystem(2.0, 3.0, 8.0)
    assert sys.state_matrix(1.0) == pytest.approx(np.array([[0.0, 1.0], [-4.0, -1.5]]), abs=1e-15)
    assert sys.n_dof == 1 and sys.is_homogeneous


def test_at_is_vectorized_with_a_leading_axis():
    psi = np.linspace(0, 2 * np.pi, 7)
    many = SYSTEM.at(psi)
    assert many.mass.shape == (7, 3, 3) and many.forcing.shape == (7, 3)
    for i, p in enumerate(psi):
        one = SYSTEM.at(p)
        assert one.damping == pytest.approx(damping(p)) and many.stiffness[i] == pytest.approx(stiffness(p))
        assert many.forcing[i] == pytest.approx(forcing(p))
    assert SYSTEM.state_matrix(psi).shape == (7, 6, 6)


def test_homogeneous_drops_the_forcing_only():
    free = SYSTEM.homogeneous()
    assert free.is_homogeneous and not SYSTEM.is_homogeneous
    assert free.at(1.0).forcing == pytest.approx(np.zeros(3), abs=0.0)
    assert free.state_matrix(1.0) == pytest.approx(SYSTEM.state_matrix(1.0))


@pytest.mark.parametrize(("kwargs", "error", "text"), [
    (dict(mass=np.ones((2, 3))), ValueError, "mass must be a number or a square matrix"),
    (dict(stiffness=np.eye(3)), ValueError, "mass, damping and stiffness must have the same size"),
    (dict(forcing=np.ones(3)), ValueError, "forcing must be a vector of length 2"),
    (dict(period=0.0), ValueError, "period must lie in"),
    (dict(damping=lambda p: np.full((2, 2), np.nan)), ValueError, "damping(psi) returned a value that is not finite"),
    (dict(damping=lambda p: np.eye(3)), ValueError, "mass, damping and stiffness must have the same size"),
    (dict(mass=np.zeros((2, 2))), ValueError, "mass must be nonsingular"),
    (dict(forcing="wind"), TypeError, "forcing must be a number, an array or a callable"),
    (dict(stiffness=lambda p: "stiff"), TypeError, "stiffness(psi) must return real numbers"),
])
def test_bad_input_is_named(kwargs, error, text):
    base = dict(mass=np.eye(2), damping=np.eye(2), stiffness=np.eye(2), forcing=None)
    base.update(kwargs)
    with pytest.raises(error) as info:
        PeriodicSystem(base.pop("mass"), base.pop("damping"), base.pop("stiffness"), **base)
    assert text in str(info.value)


def test_a_callable_that_changes_shape_later_is_caught():
    # over most of the period: caught at construction, where the coefficients are sampled over the period
    with pytest.raises(ValueError, match=r"^damping\(psi\) must return the shape it returned at psi = 0"):
        PeriodicSystem(1.0, lambda p: 1.0 if p < 1 else [1.0, 2.0], 1.0)
    # at one azimuth the samples miss: caught when a consumer evaluates there, and the message names the system
    sys = PeriodicSystem(1.0, lambda p: [1.0, 2.0] if p == 2.0 else 1.0, 1.0)
    with pytest.raises(ValueError, match=r"the system's damping\(psi\) must return the shape it returned at psi = 0"):
        sys.at([0.0, 2.0])


def test_constants_are_copied_and_callback_outputs_checked():
    mass = np.eye(2)
    sys = PeriodicSystem(mass, np.eye(2), np.eye(2))
    mass[:] = np.nan                      # the caller's array changes later: the system keeps its own copy
    assert sys.at(0.0).mass == pytest.approx(np.eye(2))
    for bad in ("1", True, None):
        with pytest.raises(TypeError, match=r"damping\(psi\) must return real numbers"):
            PeriodicSystem(1.0, lambda p, bad=bad: bad, 1.0)


def test_a_mass_that_vanishes_away_from_zero_is_refused():
    # cos²(ψ/2) = (1 + cos ψ)/2 touches zero at ψ = π only, where no sample falls: found by the local search
    with pytest.raises(ValueError, match=r"mass\(psi\) must be nonsingular at every psi of the period: near psi = "
                                         r"3.14159"):
        PeriodicSystem(lambda p: np.cos(p / 2) ** 2, 0.1, 1.0)
    # a 2 x 2 mass whose determinant changes sign between samples (singular at ψ = 1 and 1 + π)
    with pytest.raises(ValueError, match=r"mass.* must be nonsingular at every psi of the period"):
        PeriodicSystem(lambda p: np.array([[1.0, 0.0], [0.0, np.sin(p - 1.0)]]), np.eye(2), np.eye(2))
    # the book's systems stay accepted: a mass that varies but never vanishes
    PeriodicSystem(lambda p: 1.0 + 0.9 * np.cos(p), 0.1, 1.0)


def test_from_function_calls_the_shared_function_once_per_azimuth():
    calls = []

    def coefficients(psi):
        calls.append(psi)
        return MASS, damping(psi), stiffness(psi), forcing(psi)

    sys = PeriodicSystem.from_function(coefficients)
    psi = np.linspace(0.5, 6.0, 5)                      # azimuths not yet seen (construction probes psi = 0)
    calls.clear()
    at = sys.at(psi)
    assert len(calls) == len(psi)                       # not once per coefficient
    assert at.damping[2] == pytest.approx(damping(psi[2])) and at.forcing[4] == pytest.approx(forcing(psi[4]))
    with pytest.raises(ValueError, match=r"coefficients\(psi\) must return four values"):
        PeriodicSystem.from_function(lambda psi: (1.0, 2.0))


def test_harmonic_balance_of_a_constant_system_is_its_frequency_response():
    # reference: for constant M, C, K and F = f1 cos ψ + f3 sin 3ψ the periodic response is, harmonic by
    # harmonic, Re[(K - k²M + ikC)⁻¹ f e^{ikψ}] (the closed-form frequency response)
    from rotorlib.periodic import harmonic_balance

    m, c, k = np.diag([3.0, 4.0]), np.array([[1.0, 0.2], [0.2, 0.5]]), np.array([[5.0, -1.0], [-1.0, 9.0]])
    f1, f3 = np.array([1.0, 2.0]), np.array([0.5, -1.0])
    system = PeriodicSystem(m, c, k, lambda psi: f1 * np.cos(psi) + f3 * np.sin(3 * psi))
    out = harmonic_balance(system, n_harmonics=5)
    x1 = np.linalg.solve(k - m + 1j * c, f1)             # cos ψ = Re e^{iψ}
    x3 = np.linalg.solve(k - 9 * m + 3j * c, -1j * f3)   # sin 3ψ = Re(-i e^{3iψ})
    psi = np.linspace(0.0, 2 * np.pi, 50)
    exact = (x1[:, None] * np.exp(1j * psi) + x3[:, None] * np.exp(3j * psi)).real
    assert np.max(np.abs(out(psi) - exact)) < 1e-13
    assert out.residual < 1e-13 and out.mean.shape == (2,) and out.cos.shape == (2, 5)
    second = -(x1[:, None] * np.exp(1j * psi) + 9 * x3[:, None] * np.exp(3j * psi)).real
    assert np.max(np.abs(out(psi, 2) - second)) < 1e-12


def test_harmonic_balance_refuses_a_free_periodic_motion():
    from rotorlib.periodic import harmonic_balance

    with pytest.raises(ValueError, match="singular"):
        harmonic_balance(PeriodicSystem(1.0, 0.0, 4.0, lambda psi: np.cos(2 * psi)), n_harmonics=3)


def test_one_refusal_of_a_non_system_everywhere():
    # periodic.as_system is the one check: every consumer gives the same message, naming the argument
    calls = [lambda: rl.periodic.harmonic_balance("x"), lambda: rl.timefe.periodic_response("x"),
             lambda: rl.timefe.periodic_responses("x"),
             lambda: rl.timefe.initial_value_response("x", q0=0.0, v0=0.0, t_end=1.0, n_elements=2),
             lambda: rl.integrate.rk4_system("x", q0=0.0, v0=0.0, t_end=1.0, step=0.1)]
    for call in calls:
        with pytest.raises(TypeError, match=r"^system must be a rotorlib\.periodic\.PeriodicSystem, got "):
            call()
    with pytest.raises(TypeError, match=r"^system must be a rotorlib\.periodic\.PeriodicSystem or a callable psi"):
        rl.stability.floquet("x", period=1.0)
    system = PeriodicSystem(1.0, 0.1, 1.0)
    assert rl.periodic.as_system(system) is system
    assert rl.stability.state_matrix is rl.periodic.state_matrix
    np.testing.assert_array_equal(system.state_matrix(0.3), rl.periodic.state_matrix(1.0, 0.1, 1.0))
