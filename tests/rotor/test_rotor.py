"""rotorlib.rotor: the elastic rotor of Chapter 5 (hover stability against the Lock number)."""

import numpy as np
import pytest

from rotorlib import rotor as rt
from rotorlib.examples import Rotor, hingeless_rotor
from rotorlib.flap import hover_flap_roots


def _nearest_error(roots, reference):
    return max(np.min(np.abs(r[:, None] - ref[None, :]), axis=1).max() for r, ref in zip(roots, reference,
                                                                                           strict=True))


def test_hinged_blade_one_mode_is_the_rigid_flap_equation():
    hinged = Rotor(n_blades=4, lock_number=8.0, solidity=0.07, lift_slope=5.73, drag_coefficient=0.01, speed=8.0,
                   root="hinged")
    gammas = np.linspace(0.0, 20.0, 37)          # avoids γ = 16, the double root (error ~ sqrt(eps) there)
    result = rt.hover_stability(hinged, lock_numbers=gammas)
    # reference: the closed-form roots of β'' + (γ/8)β' + β = 0 (Johnson 1980, Eq. 9.18 in hover)
    reference = np.array([hover_flap_roots(lock_number=g) for g in gammas])
    assert _nearest_error(result.roots, reference) < 1e-10


def test_stand_in_rotor_starts_at_its_rotating_frequencies():
    rotor = hingeless_rotor()
    result = rt.hover_stability(rotor, lock_numbers=np.linspace(0.0, 20.0, 21), n_modes=3)
    per_rev = rotor.blade().frequencies(speed=rotor.speed, n_modes=3) / rotor.speed          # the modal problem, no air
    np.testing.assert_allclose(np.sort(result.roots[0].imag)[3:], per_rev, rtol=1e-10)
    assert abs(per_rev[0] - 1.189) < 1e-9
    assert np.all(result.roots[1:].real < 0)                                     # air damps every mode
    # tracking: each branch moves continuously (steps in γ of 1 move a root by far less than the mode spacing)
    assert np.max(np.abs(np.diff(result.roots, axis=0))) < 0.5
    assert result.roots.shape == (21, 6) and result.n_modes == 3


@pytest.mark.parametrize("call, exc, word", [
    (lambda: rt.hover_stability("rotor", lock_numbers=[1.0]), TypeError, "rotor"),
    (lambda: rt.hover_stability(hingeless_rotor(), lock_numbers=[-1.0]), ValueError, "lock_numbers"),
    (lambda: rt.hover_stability(hingeless_rotor(), lock_numbers=[]), ValueError, "lock_numbers"),
    (lambda: rt.hover_stability(hingeless_rotor(), lock_numbers=[1.0], n_modes=0), ValueError, "n_modes"),
])
def test_hover_stability_bad_input(call, exc, word):
    with pytest.raises(exc, match=word):
        call()


# ---- forward flight (§5.3) ---------------------------------------------------------------------------------
import dataclasses  # noqa: E402

from rotorlib import aero  # noqa: E402
from rotorlib.examples import FlightCase, book_flight_cases  # noqa: E402
from rotorlib.flap import flight_condition  # noqa: E402
from rotorlib.integrate import rk4_system  # noqa: E402
from rotorlib.periodic import harmonic_balance  # noqa: E402
from rotorlib.timefe import ResolutionWarning  # noqa: E402

_CASES = book_flight_cases()
_FINE = np.linspace(0.0, 2 * np.pi, 181)


@pytest.fixture(scope="module")
def case2():
    return rt.forward_flight_response(hingeless_rotor(), _CASES[1])


@pytest.mark.parametrize("inflow, model", [("uniform", "uniform"), ("linear", "drees")])
def test_hinged_one_mode_blade_is_the_chapter_1_flapping_blade(inflow, model):
    # A hinged uniform blade's first mode is the rigid flap w = βx at 1/rev exactly, so one mode must give the
    # rigid blade of Chapter 1: flight_condition solves the same thrust and inflow by another chain
    # (rotor_coefficients' closed-form thrust, consistent_inflow's root finder, harmonic balance).
    hinged = dataclasses.replace(hingeless_rotor(), root="hinged")
    for case in _CASES:
        result = rt.forward_flight_response(hinged, case, inflow=inflow, n_modes=1, tol=1e-13)
        rigid = flight_condition(lock_number=hinged.lock_number, solidity=hinged.solidity,
                                 advance_ratio=case.advance_ratio, collective=case.collective - 0.75 * case.twist,
                                 twist=case.twist, cyclic_cos=case.cyclic_cos, cyclic_sin=case.cyclic_sin,
                                 disk_angle=case.disk_angle, lift_slope=hinged.lift_slope, model=model,
                                 n_harmonics=20)
        # both loops stop at ~1e-12 in C_T; the time elements and 20 harmonics are good to 1e-12 in β
        assert abs(result.thrust_coefficient - rigid.thrust_coefficient) < 1e-10
        assert np.max(np.abs(result.evaluate(_FINE) - rigid.response(_FINE))) < 1e-9


def test_time_elements_agree_with_harmonic_balance_and_a_converged_march(case2):
    system = case2.model.system()
    fe = np.asarray(case2.response.evaluate(_FINE))
    # harmonic balance, an independent method: 16 harmonics reach its round-off (residual ~1e-15)
    hb = harmonic_balance(system, n_harmonics=16)
    assert hb.residual < 1e-12
    assert np.max(np.abs(hb(_FINE) - fe)) < 1e-10
    # RK4 from rest, 12 revolutions at 256 steps/rev: the transient (slowest decay ~0.3/rad) is below 1e-9 and
    # the step error (h⁴) about 7e-10
    n = 256
    march = rk4_system(system, q0=np.zeros(5), v0=np.zeros(5), t_end=24 * np.pi, step=2 * np.pi / n)
    last = march.y[:5, -(n + 1):]
    assert np.max(np.abs(last - np.asarray(case2.response.evaluate(march.t[-(n + 1):])))) < 5e-9


def test_default_time_elements_are_converged_and_the_books_element_is_close(case2):
    rotor = hingeless_rotor()
    fine = rt.forward_flight_response(rotor, _CASES[1], n_elements=24)
    assert np.max(np.abs(fine.evaluate(_FINE) - case2.evaluate(_FINE))) < 1e-11
    book = rt.forward_flight_response(rotor, _CASES[1], n_elements=1, n_nodes=17, nodes="equispaced")
    error = np.max(np.abs(book.evaluate(_FINE) - case2.evaluate(_FINE)))
    assert 1e-8 < error < 1e-4          # measured 2e-5: one element cannot follow the 1-4/rev content exactly


def _blade_thrust(result, rotor, case):
    """C_T of a response by a thrust integral on another grid: trapezoid in ψ, Gauss in r."""
    psi = 2 * np.pi * np.arange(720) / 720
    xs, ws = np.polynomial.legendre.leggauss(40)
    xs, ws = (xs + 1) / 2, ws / 2
    beam = rotor.blade()
    f, v = np.asarray(result.response.evaluate(psi)), np.asarray(result.response.velocity_at(psi))
    forcing = aero.blade_forcing(advance_ratio=case.advance_ratio, collective=case.collective - 0.75 * case.twist,
                                 twist=case.twist, cyclic_cos=case.cyclic_cos, cyclic_sin=case.cyclic_sin,
                                 inflow=result.inflow)
    load = forcing.evaluate(xs[:, None], psi[None, :], rate=beam.shape_values(result.model.modes, xs) @ v,
                            slope=beam.shape_values(result.model.modes, xs, derivative=1) @ f)
    return 0.5 * rotor.solidity * rotor.lift_slope * float(ws @ load.mean(axis=1))


def test_thrust_and_inflow_are_consistent(case2):
    # momentum theory at the reported C_T returns the reported inflow (α = -αs), and a thrust integral on a
    # different grid (trapezoid in ψ, Gauss in r, from the final response) returns the reported C_T
    case, rotor = _CASES[1], hingeless_rotor()
    lam = aero.forward_flight_inflow(case2.thrust_coefficient, advance_ratio=0.3, disk_angle=case.disk_angle)
    assert abs(lam.inflow - case2.inflow) < 1e-12
    assert abs(_blade_thrust(case2, rotor, case) - case2.thrust_coefficient) < 1e-10 * case2.thrust_coefficient
    assert case2.iterations == case2.history.size and case2.history[-1] <= 1e-10


def test_root_moment_approaches_force_summation(case2):
    # Force summation, M(0) = ∫(γ/6 F - ẅ) x dx - ∫ x w dx (moment equilibrium of the blade outboard of the root,
    # centrifugal tension ½(1 - x²)), converges fast in the modes; the curvature (mode displacement) slowly.
    rotor, case = hingeless_rotor(), _CASES[1]
    xs, ws = np.polynomial.legendre.leggauss(60)
    xs, ws = (xs + 1) / 2, ws / 2
    gaps = []
    for n_modes in (2, 5, 10):
        r = rt.forward_flight_response(rotor, case, n_modes=n_modes)
        system, psi = r.model.system(), r.psi
        m, c, k, d = system.at(psi)
        f, v = r.modal_coordinates, np.atleast_2d(r.response.velocity)
        acc = np.linalg.solve(m, (d - np.einsum("pab,bp->pa", c, v) - np.einsum("pab,bp->pa", k, f))[..., None])
        shape = rotor.blade().shape_values(r.model.modes, xs).reshape(xs.size, -1)
        slope = rotor.blade().shape_values(r.model.modes, xs, derivative=1).reshape(xs.size, -1)
        forcing = aero.blade_forcing(advance_ratio=0.3, collective=case.collective - 0.75 * case.twist,
                                     twist=case.twist, cyclic_cos=case.cyclic_cos, cyclic_sin=case.cyclic_sin,
                                     inflow=r.inflow)
        load = forcing.evaluate(xs[:, None], psi[None, :], rate=shape @ v, slope=slope @ f)
        summed = ((rotor.lock_number / 6) * load - shape @ acc[..., 0].T - shape @ f).T @ (ws * xs)
        gaps.append(np.max(np.abs(summed - r.root_moment)) / np.max(np.abs(summed)))
    assert gaps[0] > gaps[1] > gaps[2] and gaps[2] < 4e-3     # measured 8.7e-3 (5 modes), 2.6e-3 (10)


def test_the_three_cases_fly_at_nearly_one_blade_loading():
    # the sign reading of §5.3 (collective at 0.75R, αs a forward tilt): a trimmed helicopter of one weight
    # keeps C_T/σ nearly constant as it speeds up; the readings with αs aft or θ1s positive do not
    loads = [rt.forward_flight_response(hingeless_rotor(), c).thrust_per_solidity for c in _CASES]
    assert max(loads) / min(loads) < 1.05 and 0.07 < min(loads)


def test_modes_converge():
    rotor, case = hingeless_rotor(), _CASES[2]
    tips = {n: rt.forward_flight_response(rotor, case, n_modes=n).evaluate(_FINE) for n in (1, 3, 5, 8)}
    gaps = [np.max(np.abs(tips[n] - tips[8])) for n in (1, 3, 5)]
    assert gaps[0] > gaps[1] > gaps[2] and gaps[2] < 1e-5


def test_harmonics_rebuild_the_tip_response(case2):
    mean, cos, sin = case2.harmonics(n_harmonics=40)
    n = np.arange(1, 41)
    rebuilt = mean + np.cos(np.outer(_FINE, n)) @ cos + np.sin(np.outer(_FINE, n)) @ sin
    assert np.max(np.abs(rebuilt - case2.evaluate(_FINE))) < 1e-10
    assert abs(mean - case2.tip_deflection[:-1].mean()) < 1e-3 * abs(mean)   # nodes cluster, so only roughly


@pytest.mark.parametrize("kwargs, exc, word", [
    (dict(inflow="drees"), ValueError, "inflow"),
    (dict(inflow="linear", linear_model="nope"), ValueError, "linear_model"),
    (dict(linear_model="pitt-peters"), ValueError, "linear_model"),      # forgotten inflow="linear"
    (dict(n_nodes=2), ValueError, "n_nodes"),
    (dict(n_modes=41), ValueError, "n_modes"),
    (dict(max_iter=2), ValueError, "max_iter"),
    (dict(tol=0.0), ValueError, "tol"),
])
def test_forward_flight_bad_input(kwargs, exc, word):
    with pytest.raises(exc, match=word):
        rt.forward_flight_response(hingeless_rotor(), _CASES[0], **kwargs)


def test_forward_flight_refuses_what_it_cannot_fly():
    with pytest.raises(TypeError, match="case"):
        rt.forward_flight_response(hingeless_rotor(), dict(advance_ratio=0.3))
    with pytest.raises(ValueError, match="advance_ratio"):
        FlightCase(advance_ratio=-0.1, collective=0.1, twist=0.0, cyclic_cos=0.0, cyclic_sin=0.0, disk_angle=0.0)
    with pytest.raises(TypeError, match="cyclic_sin"):
        FlightCase(advance_ratio=0.1, collective=0.1, twist=0.0, cyclic_cos=0.0, disk_angle=0.0)
    down = FlightCase(advance_ratio=0.2, collective=-0.1, twist=0.0, cyclic_cos=0.0, cyclic_sin=0.0, disk_angle=0.0)
    with pytest.raises(ValueError, match="no positive thrust"):
        rt.forward_flight_response(hingeless_rotor(), down)


def test_a_tapered_hinged_blade_keeps_the_rigid_hover_roots():
    # A hinged blade without offset flaps rigidly at 1/rev whatever its mass distribution, and with γ defined by
    # its own flap inertia I_b = ∫ m r² dr the hover roots are -γ/16 ± i sqrt(1 - (γ/16)²) (Johnson 1980): this
    # fails if the aerodynamic scale assumes a uniform blade (J = 1/3 instead of 5/12 here)
    tapered = Rotor(n_blades=4, lock_number=8.0, solidity=0.07, lift_slope=5.73, drag_coefficient=0.01, speed=8.0,
                    root="hinged", mass_per_length=lambda x: 2.0 - x)
    gammas = np.array([2.0, 6.0, 10.0])
    result = rt.hover_stability(tapered, lock_numbers=gammas)
    reference = np.array([hover_flap_roots(lock_number=g) for g in gammas])
    assert _nearest_error(result.roots, reference) < 1e-10


def test_hover_thrust_is_the_closed_form_of_the_three_quarter_radius_pitch():
    # In hover with uniform inflow a steady blade has U_P = λ, and for a linear twist ∫θx²dx = θ(0.75)/3 exactly,
    # so C_T = (σa/2)(θ.75/3 - λ/2) with λ = sqrt(C_T/2) (Johnson 1980, Eq. 2.33) for any twist: a check of the
    # collective's reference station and of the thrust integral
    rotor = hingeless_rotor()
    sa = rotor.solidity * rotor.lift_slope
    theta = 0.12
    # the quadratic in u = sqrt(C_T/2): 2u² + (sa/4)u - sa θ/6 = 0
    u = (-sa / 4 + np.sqrt((sa / 4) ** 2 + 4 * 2 * sa * theta / 6)) / 4
    for twist in (0.0, -0.14, 0.1):
        case = FlightCase(advance_ratio=0.0, collective=theta, twist=twist, cyclic_cos=0.0, cyclic_sin=0.0,
                          disk_angle=0.0)
        result = rt.forward_flight_response(rotor, case, tol=1e-14)
        assert abs(result.thrust_coefficient - 2 * u**2) < 1e-12


@pytest.mark.parametrize("change, word", [
    (dict(advance_ratio=0.6), "reverse-flow"),
    (dict(collective=1.5, twist=-0.5), "pitch"),
    (dict(disk_angle=-1.5), "disk_angle"),
    (dict(advance_ratio=0.5, collective=0.2, twist=0.0, cyclic_sin=0.9), "small-angle"),
])
def test_cases_outside_the_equation_are_refused_by_name(change, word):
    case = dataclasses.replace(_CASES[1], **change)
    with pytest.raises(ValueError, match=word):
        rt.forward_flight_response(hingeless_rotor(), case)


def test_a_coarse_time_mesh_warns_or_is_refused_by_its_error_indicator():
    # one 6-node element, case 1: 1.9e-2 error in the tip response (against 24 elements), indicator 13 % of the
    # tip deflection: degraded, warned about
    with pytest.warns(ResolutionWarning, match="n_elements"):
        coarse = rt.forward_flight_response(hingeless_rotor(), _CASES[0], n_elements=1, n_nodes=6)
    assert coarse.time_error > 0.005              # absolute |v - dq/dψ|: 13 % of a 0.064 tip deflection
    # one 5-node element, case 3: 64 % error, indicator 92 % of the deflection: refused, naming the settings
    with pytest.raises(ValueError, match=r"cannot follow this response.*n_elements or n_nodes"):
        rt.forward_flight_response(hingeless_rotor(), _CASES[2], n_elements=1, n_nodes=5)
    fine = rt.forward_flight_response(hingeless_rotor(), _CASES[1])
    assert fine.time_error < 1e-9                 # measured 3e-11, for a true error of 2e-13


def test_the_result_is_a_snapshot():
    scale = {"ei": 1.0}
    rotor = dataclasses.replace(hingeless_rotor(), flexural_stiffness=lambda x: scale["ei"] * np.ones_like(x))
    result = rt.forward_flight_response(rotor, _CASES[1], n_modes=2)
    moment = result.root_moment.copy()
    scale["ei"] = 3.0                             # the rotor's callable changes after the solve
    np.testing.assert_array_equal(result.root_moment, moment)
    for array in (result.psi, result.modal_coordinates, result.history):
        with pytest.raises(ValueError, match="read-only"):
            array[...] = 0.0


def test_the_tolerance_is_relative():
    tiny = dataclasses.replace(hingeless_rotor(), solidity=1e-5)
    result = rt.forward_flight_response(tiny, _CASES[1], tol=1e-10)
    # the blade's own thrust closes on the reported one to tol relative (it was 5e-5 with an absolute 1e-10)
    assert abs(_blade_thrust(result, tiny, _CASES[1]) / result.thrust_coefficient - 1) < 1e-9


# ---- beyond the book: forward-flight stability --------------------------------------------------------------
from rotorlib.flap import flap_instability_onset  # noqa: E402


def test_forward_flight_exponents_start_at_the_hover_eigenvalues():
    # issue target: at μ = 0 the Floquet exponents equal the constant-coefficient hover eigenvalues to 1e-10
    rotor = hingeless_rotor()
    result = rt.forward_flight_stability(rotor, advance_ratios=[0.0, 0.1, 0.2], n_modes=3)
    hover = rt.hover_stability(rotor, lock_numbers=[rotor.lock_number], n_modes=3).roots[0]
    assert _nearest_error([result.exponents[0]], [hover]) < 1e-10
    assert result.onset is None and result.exponents.shape == (3, 6)


def test_hinged_one_mode_onset_is_the_rigid_blade_onset():
    # the rigid flapping blade of Chapter 4 (closed-form coefficients, its own onset search) against the hinged
    # elastic blade's first mode (finite elements, modal reduction): the same equation, the same onset
    hinged = dataclasses.replace(hingeless_rotor(), root="hinged", lock_number=8.0)
    result = rt.forward_flight_stability(hinged, advance_ratios=np.linspace(0.0, 1.6, 17), n_modes=1)
    rigid = flap_instability_onset(lock_number=8.0, flap_frequency=1.0, max_advance_ratio=1.6)
    assert abs(result.onset_advance_ratio - rigid.parameter) < 1e-8 and result.onset.kind == rigid.kind


def test_damping_rates_obey_liouville():
    # det Φ = exp ∫ tr A dψ: the real parts of all exponents add up to the azimuth average of tr(-A⁻¹B)
    rotor = hingeless_rotor()
    mus = np.array([0.0, 0.4, 0.8])
    result = rt.forward_flight_stability(rotor, advance_ratios=mus, n_modes=2)
    forcing = [aero.blade_forcing(advance_ratio=mu, inflow=0.0) for mu in mus]
    from rotorlib.fem import reduce

    for mu, f, s in zip(mus, forcing, result.exponents, strict=True):
        m = reduce(rotor.blade(), f, speed=rotor.speed, n_modes=2, scale=rotor.aero_scale())
        psi = 2 * np.pi * np.arange(64) / 64
        mass, damping, _, _ = m.system().at(psi)
        trace = -np.mean(np.trace(np.linalg.solve(mass, damping), axis1=1, axis2=2))
        assert abs(np.sum(s.real) - trace) < 1e-10, mu


def test_forward_flight_stability_bad_input():
    rotor = hingeless_rotor()
    with pytest.raises(ValueError, match="advance_ratios"):
        rt.forward_flight_stability(rotor, advance_ratios=[0.3, 0.1])
    with pytest.raises(ValueError, match="advance_ratios"):
        rt.forward_flight_stability(rotor, advance_ratios=[0.1])
    with pytest.raises(ValueError, match="advance_ratios"):
        rt.forward_flight_stability(rotor, advance_ratios=[0.0, 3.5])
    with pytest.raises(ValueError, match="n_modes"):
        rt.forward_flight_stability(rotor, advance_ratios=[0.0, 0.1], n_modes=0)
    with pytest.raises(ValueError, match="unstable at the first"):
        rt.forward_flight_stability(rotor, advance_ratios=[2.0, 2.1], n_modes=1)


# ---- beyond the book: root and hub loads --------------------------------------------------------------------
def test_hub_loads_pass_only_multiples_of_the_blade_number_and_carry_the_thrust(case2):
    rotor = hingeless_rotor()
    hub = rt.hub_loads(case2)
    fz = np.abs(hub.harmonics[:, 0])
    # the blade sum cancels every harmonic but 0, 4, 8, ... to round-off (a trigonometric identity)
    others = [k for k in range(1, 33) if k % 4]
    assert np.max(fz[others]) < 1e-14 * fz[0] and fz[4] > 1e-3 * fz[0]
    # the mean vertical force is the rotor thrust: N·mean S = C_T ρπR²(ΩR)² = N γ J C_T/(aσ) in m₀Ω²R² (J = 1/3)
    thrust = rotor.n_blades * rotor.lock_number / 3 * case2.thrust_coefficient / (rotor.lift_slope * rotor.solidity)
    assert abs(fz[0] / thrust - 1) < 1e-6
    moments = np.abs(hub.harmonics[:, 1:])
    assert np.max(moments[others]) < 1e-14 * np.max(moments[0])


def test_hinged_root_moment_vanishes_by_force_summation():
    # one hinged mode is the rigid flap whose equation is the moment balance about the hinge: M(0) = 0 exactly
    hinged = dataclasses.replace(hingeless_rotor(), root="hinged")
    loads = rt.root_loads(rt.forward_flight_response(hinged, _CASES[1], n_modes=1))
    assert np.max(np.abs(loads["moment"])) < 1e-14 and np.max(np.abs(loads["shear"])) > 1e-2


def test_force_summation_converges_faster_than_the_curvature(case2):
    rotor = hingeless_rotor()
    ref = rt.root_loads(rt.forward_flight_response(rotor, _CASES[1], n_modes=12))["moment"]
    fs3 = rt.root_loads(rt.forward_flight_response(rotor, _CASES[1], n_modes=3))["moment"]
    assert np.max(np.abs(fs3 - ref)) < 1e-3 * np.ptp(ref)                 # measured 1.8e-4
    # the curvature moment, sampled at the time-element nodes, against force summation there
    curvature = rt.root_loads(case2)                                      # same case, 5 modes
    assert np.max(np.abs(curvature["moment"].mean() - case2.root_moment.mean())) < 2e-2 * np.ptp(ref)


def test_loads_bad_input(case2):
    with pytest.raises(TypeError, match="response"):
        rt.root_loads("case 2")
    with pytest.raises(ValueError, match="name"):
        rt.hub_loads(case2)["thrust"]
    with pytest.raises(ValueError, match="harmonic"):
        rt.hub_loads(case2).amplitude("vertical_force", 10_000)


# ---- beyond the book: trim ----------------------------------------------------------------------------------
def _classical_zero_flapping_trim(rotor, mu, ct, alpha_s, twist):
    """θ.75, θ1c, θ1s of the first-harmonic theory (ν = 1, uniform inflow) with β1c = β1s = 0 (Johnson 1980, §5.2;
    the chapter-1 closed forms of FlappingBlade.classical_coefficients): thrust and β1c = 0 are linear in
    θ0 (root) and θ1s, then β1s = 0 gives θ1c = (4/3)μβ0/(1 + μ²/2)."""
    g, a, s = rotor.lock_number, rotor.lift_slope, rotor.solidity
    lam = aero.forward_flight_inflow(ct, advance_ratio=mu, disk_angle=-alpha_s).inflow
    matrix = np.array([[(a / 2) * (1 / 3 + mu * mu / 2), (a / 2) * mu / 2], [8 / 3 * mu, 1 + 1.5 * mu * mu]])
    rhs = np.array([ct / s - (a / 2) * (twist * (1 + mu * mu) / 4 - lam / 2), -(2 * mu * twist - 2 * mu * lam)])
    root, t1s = np.linalg.solve(matrix, rhs)
    beta0 = g * (root * (1 + mu * mu) / 8 + twist * (1 / 10 + mu * mu / 12) + mu * t1s / 6 - lam / 6)
    return np.array([root + 0.75 * twist, 4 / 3 * mu * beta0 / (1 + mu * mu / 2), t1s])


@pytest.mark.parametrize("mu, alpha_s, allowed_deg", [(0.15, -0.02, 0.01), (0.35, -0.073, 0.1)])
def test_hinged_trim_is_the_classical_first_harmonic_trim(mu, alpha_s, allowed_deg):
    # the classical theory drops the 2/rev and higher flapping, whose coupling grows like μ³-μ⁴: measured
    # 0.006° at μ = 0.15 and 0.07° at μ = 0.35 (on θ1c)
    hinged = dataclasses.replace(hingeless_rotor(), root="hinged")
    result = rt.trim(hinged, advance_ratio=mu, thrust_coefficient=0.0057, disk_angle=-alpha_s, n_modes=1)
    classical = _classical_zero_flapping_trim(hinged, mu, 0.0057, alpha_s, np.radians(-8.0))
    assert np.max(np.abs(np.degrees(np.array(result.controls) - classical))) < allowed_deg


def test_trim_zeroes_the_hub_moments_and_reaches_the_thrust():
    rotor = hingeless_rotor()
    result = rt.trim(rotor, advance_ratio=0.3, thrust_coefficient=0.0057, disk_angle=_CASES[1].disk_angle)
    assert np.max(np.abs(result.residual)) < 1e-10 and result.iterations <= 4
    hub = rt.hub_loads(result.response)                        # the hub moments by their own path: the blade sum
    assert abs(hub.harmonics[0, 1]) < 1e-10 and abs(hub.harmonics[0, 2]) < 1e-10
    assert abs(result.response.thrust_coefficient - 0.0057) < 1e-10
    assert result.history.shape == (result.iterations + 1, 4)


@pytest.mark.parametrize("kwargs, word", [
    (dict(thrust_coefficient=-0.001), "thrust_coefficient"),
    (dict(thrust_coefficient=float("nan")), "thrust_coefficient"),
    (dict(thrust_coefficient=0.0), "thrust_coefficient"),
    (dict(advance_ratio=0.6), "advance_ratio"),
    (dict(inflow="dynamic"), "inflow"),
    (dict(max_iter=1, tol=1e-11), "could not reach"),
    (dict(tol=1e-13), "tol"),
    (dict(thrust_coefficient=1e-7), "thrust_coefficient"),
    (dict(disk_angle=1.5), "disk_angle"),
    (dict(thrust_coefficient=0.05), "could not reach"),          # C_T/σ = 0.7: beyond the small-angle loads
])
def test_trim_bad_input_and_unreachable_targets(kwargs, word):
    args = dict(advance_ratio=0.3, thrust_coefficient=0.0057, disk_angle=0.068) | kwargs
    with pytest.raises(ValueError, match=word):
        rt.trim(hingeless_rotor(), **args)


def test_trim_with_a_hub_offset_zeroes_the_moment_about_the_hub_centre():
    # the shear acts at the offset: the hub moment is Σ (M + eS) sin/cos ψ_k, not the root moment alone
    offset = dataclasses.replace(hingeless_rotor(), hub_offset=0.2)
    result = rt.trim(offset, advance_ratio=0.3, thrust_coefficient=0.0057, disk_angle=0.068)
    loads, hub = rt.root_loads(result.response), rt.hub_loads(result.response)
    assert abs(hub.harmonics[0, 1]) < 1e-12 and abs(hub.harmonics[0, 2]) < 1e-12
    assert abs(loads.harmonics[1, 1]) > 1e-5              # the root moment alone is not zero at this trim
    manual = np.mean((loads["moment"] + 0.2 * loads["shear"]) * np.sin(loads.psi)) * 4
    assert abs(manual - hub.harmonics[0, 1].real) < 1e-14


def test_stability_refuses_what_it_cannot_resolve():
    rotor = hingeless_rotor()
    with pytest.raises(ValueError, match="too coarse"):
        rt.forward_flight_stability(rotor, advance_ratios=np.linspace(0.0, 3.0, 7), n_modes=3)
    with pytest.raises(ValueError, match="round-off"):
        rt.forward_flight_stability(dataclasses.replace(rotor, lock_number=60.0), advance_ratios=[0.0, 0.01],
                                    n_modes=1)
    with pytest.raises(ValueError, match="n_modes"):
        rt.forward_flight_stability(rotor, advance_ratios=[0.0, 0.01], n_modes=9)


def test_loads_are_read_by_name(case2):
    hub = rt.hub_loads(case2)
    np.testing.assert_array_equal(hub["vertical_force"], hub.values[:, 0])
    with pytest.raises(ValueError, match="name"):
        hub[3]


# ---- one eigensolve per rotor ----------------------------------------------------------------------------------
def _counting_modes(monkeypatch):
    """Count the blade eigensolves: every modal basis comes from RotatingBeam.modes."""
    from rotorlib.fem import RotatingBeam

    calls = []
    solve = RotatingBeam.modes

    def counted(self, *args, **kwargs):
        calls.append(kwargs)
        return solve(self, *args, **kwargs)

    monkeypatch.setattr(RotatingBeam, "modes", counted)
    return calls


@pytest.mark.parametrize("inflow", ["uniform", "linear"])
def test_a_forward_flight_response_solves_the_blade_modes_once(monkeypatch, inflow):
    # before the modal basis was shared: 3 eigensolves (uniform) and 5 (linear), one per reduced forcing
    calls = _counting_modes(monkeypatch)
    rotor = dataclasses.replace(hingeless_rotor(), name=f"eigensolve count, {inflow}")   # a rotor not seen before
    rt.forward_flight_response(rotor, _CASES[1], inflow=inflow)
    assert len(calls) == 1


def test_a_trim_solves_the_blade_modes_once(monkeypatch):
    # before: 27 eigensolves (and 19 blade assemblies) for modes that never change
    calls = _counting_modes(monkeypatch)
    rotor = dataclasses.replace(hingeless_rotor(), name="eigensolve count, trim")
    rt.trim(rotor, advance_ratio=0.3, thrust_coefficient=0.0057, disk_angle=_CASES[1].disk_angle)
    assert len(calls) == 1


def test_the_disk_angle_is_the_books_shaft_angle_reversed():
    for case in _CASES:
        assert case.shaft_tilt == -case.disk_angle and case.disk_angle > 0      # the book's cases tilt forward
    case = FlightCase.from_degrees(advance_ratio=0.3, collective=8.5, twist=-8.0, cyclic_cos=1.8, cyclic_sin=-5.4,
                                   disk_angle=3.9)
    assert case.disk_angle == _CASES[1].disk_angle == np.radians(3.9)
    with pytest.raises(AttributeError):
        case.shaft_tilt = 0.1


def test_a_rotor_keeps_its_own_blade_not_one_of_an_equal_looking_rotor():
    """The modes are kept per rotor instance: two rotors built with one mass function that reads changed state
    must not share a blade (a cache keyed on the fields did, and answered with the old blade), and a
    property that cannot be hashed is accepted. Reference: the blade built afresh."""
    state = {"m": 1.0}

    def mass(x):
        return np.full(np.shape(x), state["m"])

    def make():
        return Rotor(n_blades=4, lock_number=5.5, solidity=0.07, lift_slope=5.73, drag_coefficient=0.01, speed=7.0,
                     mass_per_length=mass)

    first = make().flap_frequency
    state["m"] = 2.0
    second = make()
    fresh = second.blade().frequencies(speed=7.0, n_modes=1)[0] / 7.0
    assert second.flap_frequency == pytest.approx(fresh, rel=1e-14) and abs(second.flap_frequency - first) > 1e-2

    @dataclasses.dataclass
    class Taper:           # an ordinary dataclass with __call__: unhashable
        root: float
        tip: float

        def __call__(self, x):
            return self.root + (self.tip - self.root) * np.asarray(x)

    tapered = Rotor(n_blades=4, lock_number=5.5, solidity=0.07, lift_slope=5.73, drag_coefficient=0.01, speed=7.0,
                    mass_per_length=Taper(1.0, 0.5))
    assert tapered.modal_basis(n_modes=2) is tapered.modal_basis(n_modes=2)
