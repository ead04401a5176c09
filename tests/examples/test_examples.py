"""rotorlib.examples: the stand-in rotor of Table 5.1, the flight cases of §5.3 and the Bo 105 dimensions."""

import dataclasses

import numpy as np
import pytest

from rotorlib import examples
from rotorlib.fem import frobenius_frequencies


def test_stand_in_rotor_flies_at_1189_per_rev():
    rotor = examples.hingeless_rotor()
    assert (rotor.n_blades, rotor.lock_number, rotor.solidity, rotor.lift_slope, rotor.drag_coefficient,
            rotor.root, rotor.hub_offset) == (4, 5.5, 0.07, 5.73, 0.01, "clamped", 0.0)   # the dataset
    # reference: the Frobenius series of the rotating uniform beam (Wright et al. 1982), not the finite elements
    first = frobenius_frequencies(speed=rotor.speed, n_modes=1, root="clamped")[0]
    assert abs(first / rotor.speed - examples.FLAP_FREQUENCY) < 1e-9
    # the book's 200 cubic elements give the same rotor to ~1e-6 (O(h^4) of 200 elements)
    book = rotor.blade(n_elements=200, order=3).frequencies(speed=rotor.speed, n_modes=1)[0] / rotor.speed
    assert abs(book - examples.FLAP_FREQUENCY) < 1e-6
    with pytest.raises(dataclasses.FrozenInstanceError):
        rotor.speed = 7.0


def test_book_cases_in_radians():
    cases = examples.book_flight_cases()
    degrees = [(c.advance_ratio, *np.degrees([c.collective, c.twist, c.cyclic_cos, c.cyclic_sin, c.shaft_tilt]))
               for c in cases]
    # reference: the book's §5.3 as printed (signs in the usual convention, BOOK_MAP)
    np.testing.assert_allclose(degrees, [(0.15, 6.75, -8, 1.9, -2.4, -1.2), (0.30, 8.5, -8, 1.8, -5.4, -3.9),
                                         (0.35, 9.3, -8, 1.8, -6.8, -4.2)], rtol=0, atol=1e-12)


@pytest.mark.parametrize("call, word", [
    (lambda: examples.Rotor(**{**_kw(), "n_blades": 0}), "n_blades"),
    (lambda: examples.Rotor(**{**_kw(), "solidity": 1.0}), "solidity"),
    (lambda: examples.Rotor(**{**_kw(), "speed": 0.0}), "speed"),
    (lambda: examples.Rotor(**{**_kw(), "root": "free"}), "root"),
    (lambda: examples.Rotor(**{**_kw(), "mass_per_length": -1.0}), "mass_per_length"),
    (lambda: examples.FlightCase(advance_ratio=0.3, collective=8.5, twist=0, cyclic_cos=0, cyclic_sin=0,
                                 disk_angle=0), "collective"),
    (lambda: examples.FlightCase.from_degrees(advance_ratio=0.3, collective=95, twist=0, cyclic_cos=0,
                                              cyclic_sin=0, disk_angle=0), "collective"),
    (lambda: examples.FlightCase.from_degrees(advance_ratio=-0.1, collective=5, twist=0, cyclic_cos=0,
                                              cyclic_sin=0, disk_angle=0), "advance_ratio"),
])
def test_bad_input_named(call, word):
    with pytest.raises((ValueError, TypeError), match=word):
        call()


def test_bo105_dimensions_and_what_they_imply():
    bo = examples.bo105_dimensions()
    # reference: the values of the HEROES Bo 105 model (built on Padfield 2007), typed in again here
    assert (bo.n_blades, bo.radius_m, bo.rotor_speed_rad_s, bo.chord_m, bo.flap_inertia_kg_m2,
            bo.flap_spring_n_m_rad, bo.lift_slope) == (4, 4.91, 44.4, 0.27, 231.7, 113330.0, 6.113)
    assert "Padfield" in bo.source
    # derived values by hand (a calculator, not the properties): ΩR, rpm, σ, γ at sea level, 3Iβ/R³, ν
    assert abs(bo.tip_speed - 218.004) < 1e-9
    assert abs(bo.rpm - 423.98877) < 1e-4
    assert abs(bo.solidity - 1.08 / (np.pi * 4.91)) < 1e-15 and abs(bo.solidity - 0.07) < 1e-4   # = the stand-in
    assert abs(bo.lock_number() - 1.225 * 6.113 * 0.27 * 4.91**4 / 231.7) < 1e-12
    assert abs(bo.lock_number(air_density=1.0) / bo.lock_number() - 1 / 1.225) < 1e-15
    assert abs(bo.mass_per_length - 695.1 / 118.370771) < 1e-6
    assert abs(bo.flap_frequency - np.sqrt(1 + 113330 / (231.7 * 44.4**2))) < 1e-15
    # EI = m Ω² R⁴/λ² inverts λ = Ω sqrt(m R⁴/EI)
    ei = bo.flexural_stiffness(speed=6.9)
    assert abs(44.4 * np.sqrt(bo.mass_per_length * 4.91**4 / ei) - 6.9) < 1e-12
    with pytest.raises(dataclasses.FrozenInstanceError):
        bo.radius_m = 5.0


@pytest.mark.parametrize("change, word", [
    ({"radius_m": 0.0}, "radius_m"), ({"chord_m": 5.0}, "chord_m"), ({"rotor_speed_rad_s": -1.0}, "rotor_speed"),
    ({"flap_spring_n_m_rad": -1.0}, "flap_spring"), ({"source": " "}, "source"), ({"name": 3}, "name"),
    ({"n_blades": 13}, "n_blades"), ({"lift_slope": 9.0}, "lift_slope"),
])
def test_bad_dimensions_named(change, word):
    kw = {**dataclasses.asdict(examples.bo105_dimensions()), **change}
    with pytest.raises((ValueError, TypeError), match=word):
        examples.RotorDimensions(**kw)
    with pytest.raises(ValueError, match="air_density"):
        examples.bo105_dimensions().lock_number(air_density=0.0)
    with pytest.raises(ValueError, match="speed"):
        examples.bo105_dimensions().flexural_stiffness(speed=0.0)


def _kw():
    return dict(n_blades=4, lock_number=5.5, solidity=0.07, lift_slope=5.73, drag_coefficient=0.01, speed=6.9)


def test_mathieu_system_against_the_closed_form_at_q_zero_and_an_independent_monodromy():
    import scipy.integrate

    import rotorlib as rl

    # exact at q = 0: Φ(π) of y'' + a y = 0 has trace 2 cos(π√a)
    for a in (0.25, 2.0, 5.0):
        trace = np.trace(rl.stability.floquet(examples.mathieu_system(a=a, q=0.0)).transition_matrix)
        assert abs(trace - 2 * np.cos(np.pi * np.sqrt(a))) < 1e-10
    # q ≠ 0: against a DOP853 monodromy of the equation written out here
    a, q = 1.0, 1.0
    columns = [scipy.integrate.solve_ivp(lambda t, x: [x[1], -(a - 2 * q * np.cos(2 * t)) * x[0]], (0, np.pi), x0,
                                         method="DOP853", rtol=1e-12, atol=1e-14).y[:, -1] for x0 in np.eye(2)]
    system = examples.mathieu_system(a=a, q=q)
    assert system.is_homogeneous and abs(system.period - np.pi) < 1e-15
    np.testing.assert_allclose(rl.stability.floquet(system).transition_matrix, np.array(columns).T, atol=1e-9)
    t = np.linspace(0.0, np.pi, 7)
    np.testing.assert_allclose(system.at(t).stiffness[:, 0, 0], a - 2 * q * np.cos(2 * t), rtol=0, atol=1e-15)


@pytest.mark.parametrize("n_harmonics", [1, 3, 5])
def test_book_oscillator_solution_against_harmonic_balance_and_the_closed_form(n_harmonics):
    import rotorlib as rl

    example = examples.book_oscillator(n_harmonics=n_harmonics)
    psi = np.linspace(0.0, 2 * np.pi, 97)
    # a second method: the library's harmonic balance of the same system
    balance = rl.periodic.harmonic_balance(example.system, n_harmonics=n_harmonics + 3)
    np.testing.assert_allclose(example.solution(psi), balance(psi), rtol=0, atol=1e-12)
    assert example.solution.residual < 1e-12 and example.n_harmonics == n_harmonics
    forcing = np.array([example.system.at(p).forcing[0] for p in psi[:5]])
    n = np.arange(1, n_harmonics + 1)
    np.testing.assert_allclose(forcing, [np.sum(np.sin(n * p) + np.cos(n * p)) for p in psi[:5]], atol=1e-14)
    if n_harmonics == 1:      # exact by hand: u = sin(ψ)/2
        np.testing.assert_allclose(example.solution(psi), np.sin(psi) / 2, rtol=0, atol=1e-15)


@pytest.mark.parametrize("call, word", [
    (lambda: examples.mathieu_system(a=np.nan, q=1.0), "a"),
    (lambda: examples.mathieu_system(a=1.0, q="x"), "q"),
    (lambda: examples.book_oscillator(n_harmonics=0), "n_harmonics"),
    (lambda: examples.book_oscillator(n_harmonics=2.5), "n_harmonics"),
])
def test_small_systems_refuse_bad_input_by_name(call, word):
    with pytest.raises((ValueError, TypeError), match=word):
        call()
