"""rotorlib.aero against closed forms, scipy's brentq and the momentum balance.

References: momentum theory (Johnson 1980, Secs. 2.3 and 4.1; Leishman 2002,
Secs. 2.4-2.14); linear blade element theory closed forms (Johnson 1980, Sec. 2.4
and 5.2, derived again in the chapter notebook); Brent's root finder.
"""


import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.optimize import brentq

from rotorlib import aero
from rotorlib.exceptions import ConvergenceError


def glauert(lam, ct, mu, alpha):
    return lam - mu * np.tan(alpha) - ct / (2 * np.sqrt(mu**2 + lam**2))


def test_hover_inflow():
    assert aero.hover_inflow(0.008) == pytest.approx(np.sqrt(0.004), rel=1e-15)
    assert aero.hover_inflow([0.0, 0.002]).tolist() == [0.0, pytest.approx(np.sqrt(0.001))]


def test_climb_inflow_satisfies_momentum():
    # CT = 2 lambda (lambda - lambda_c)
    lam = aero.climb_inflow(0.006, climb_ratio=0.05)
    assert 2 * lam * (lam - 0.05) == pytest.approx(0.006, rel=1e-13)


def test_ideal_power():
    assert aero.ideal_power_coefficient(0.008) == pytest.approx(0.008 * np.sqrt(0.004), rel=1e-14)


@settings(max_examples=150, deadline=None)
@given(ct=st.floats(1e-4, 0.02), mu=st.floats(0.0, 0.5), alpha=st.floats(-0.2, 0.2))
def test_newton_inflow_solves_glauert_and_matches_brentq(ct, mu, alpha):
    sol = aero.forward_flight_inflow(ct, advance_ratio=mu, disk_angle=alpha)
    assert sol.converged and sol.iterations <= 12
    assert abs(glauert(sol.inflow, ct, mu, alpha)) <= 1e-12
    # the root lies between mu tan(alpha) (f < 0 there) and that plus the hover value (f >= 0)
    low = mu * np.tan(alpha)
    ref = brentq(glauert, low + 1e-9, low + np.sqrt(ct / 2) + 1e-3, args=(ct, mu, alpha), xtol=1e-15, rtol=1e-15)
    # Newton stops at |f| <= 1e-12 and f' >= 1, so its lambda is within 1e-12 of the root
    assert sol.inflow == pytest.approx(ref, abs=1.01e-12)
    assert sol.induced == pytest.approx(sol.inflow - mu * np.tan(alpha), abs=1e-15)


def test_newton_converges_quadratically():
    sol = aero.forward_flight_inflow(0.006, advance_ratio=0.1, disk_angle=0.02)
    h = sol.history
    assert sol.iterations >= 3
    # e_{n+1} ~ C e_n^2: the ratio log e_{n+1} / log e_n approaches 2
    ratios = np.log(h[2:-1]) / np.log(h[1:-2])
    assert ratios[-1] > 1.7


def test_hover_limit_and_high_speed_limit():
    assert aero.forward_flight_inflow(0.006, advance_ratio=0.0).inflow == pytest.approx(np.sqrt(0.003), rel=1e-14)
    assert aero.forward_flight_inflow(0.006, advance_ratio=1e-9).inflow == pytest.approx(np.sqrt(0.003), rel=1e-9)
    # at high speed lambda_i -> CT / (2 mu)
    assert aero.forward_flight_inflow(0.006, advance_ratio=0.5).induced == pytest.approx(0.006 / 1.0, rel=2e-3)
    free = aero.forward_flight_inflow(0.0, advance_ratio=0.3, disk_angle=0.1).inflow
    assert free == pytest.approx(0.3 * np.tan(0.1), rel=1e-15)


def test_non_convergence_is_refused():
    """One Newton step cannot reach 1e-12 from momentum theory's hover start at μ = 0.1: no inflow returned
    (before, a non-converged value came back under a warning)."""
    with pytest.raises(ConvergenceError, match=r"did not converge in max_iter = 1 iterations \(\|f\| = "):
        aero.forward_flight_inflow(0.006, advance_ratio=0.1, disk_angle=0.02, max_iter=1)
    assert aero.forward_flight_inflow(0.006, advance_ratio=0.1, disk_angle=0.02, max_iter=8).converged


def test_linear_inflow_models():
    mu, ct, alpha = 0.25, 0.006, 0.05
    lam = aero.forward_flight_inflow(ct, advance_ratio=mu, disk_angle=alpha).inflow
    chi = np.arctan(mu / lam)
    drees = aero.linear_inflow(ct, advance_ratio=mu, disk_angle=alpha)
    # Drees as Johnson (1980) writes it, and as Leishman (2002) writes it: the same number
    johnson = 4 / 3 * ((1 - 1.8 * mu**2) * np.sqrt(1 + (lam / mu) ** 2) - lam / mu)
    leishman = 4 / 3 * (1 - np.cos(chi) - 1.8 * mu**2) / np.sin(chi)
    assert drees.kx == pytest.approx(johnson, rel=1e-12) and drees.kx == pytest.approx(leishman, rel=1e-12)
    assert drees.ky == pytest.approx(-2 * mu)
    book = aero.linear_inflow(ct, advance_ratio=mu, disk_angle=alpha, model="drees-book")
    assert book.kx - drees.kx == pytest.approx(2.4 * mu * lam, rel=1e-10)
    def kx(model):
        return aero.linear_inflow(ct, advance_ratio=mu, disk_angle=alpha, model=model).kx

    assert kx("coleman") == pytest.approx(np.tan(chi / 2))
    assert kx("white-blake") == pytest.approx(np.sqrt(2) * np.sin(chi))
    assert kx("pitt-peters") == pytest.approx(15 * np.pi / 23 * np.tan(chi / 2))
    assert kx("howlett") == pytest.approx(np.sin(chi) ** 2)


def test_linear_inflow_gradient_acts_on_the_induced_part_only():
    # lambda(r, psi) = mu tan(alpha) + lambda_i (1 + kx r cos psi + ky r sin psi): the free stream is uniform over
    # the disk (Johnson 1980, Eq. 4.34; Leishman 2002, Sec. 3.5). Evaluated here from its parts, not from the result.
    ct, mu, alpha = 0.006, 0.35, np.radians(3.0)
    lam = aero.forward_flight_inflow(ct, advance_ratio=mu, disk_angle=alpha).inflow
    free = mu * np.tan(alpha)
    induced = lam - free
    kx = 4 / 3 * ((1 - 1.8 * mu**2) * np.sqrt(1 + (lam / mu) ** 2) - lam / mu)   # Drees, as Johnson writes it
    ky = -2 * mu
    r, psi = np.meshgrid(np.linspace(0, 1, 11), np.linspace(0, 2 * np.pi, 37))
    expected = free + induced * (1 + kx * r * np.cos(psi) + ky * r * np.sin(psi))
    lin = aero.linear_inflow(ct, advance_ratio=mu, disk_angle=alpha)
    assert lin(r, psi) == pytest.approx(expected, rel=1e-13, abs=1e-16)
    assert (lin.uniform, lin.induced, lin.mean) == pytest.approx((free, induced, lam), rel=1e-14)
    # the case discriminates: the gradient applied to the whole inflow differs by far more than 10 %
    whole = lam * (1 + kx * r * np.cos(psi) + ky * r * np.sin(psi))
    assert np.max(np.abs(whole - expected) / np.abs(expected)) > 0.5
    assert free / lam > 0.6   # the free stream is about two thirds of the inflow here


@pytest.mark.parametrize("model", sorted(aero.INFLOW_MODELS))
def test_hover_at_zero_thrust_has_zero_gradients(model):
    lin = aero.linear_inflow(0.0, advance_ratio=0.0, model=model)
    assert (lin.uniform, lin.induced, lin.kx, lin.ky) == (0.0, 0.0, 0.0, 0.0)
    assert lin(np.linspace(0, 1, 5), 1.0) == pytest.approx(np.zeros(5), abs=0.0)


def test_consistent_inflow_in_hover_matches_the_closed_form():
    # hover, uniform inflow: 2 s^2 + (sigma a / 4) s - (sigma a / 2)(theta0/3 + theta_tw/4) = 0 with s = sqrt(CT/2),
    # from C_T = (sigma a/2)(theta0/3 + theta_tw/4 - lambda/2) and lambda = sqrt(C_T/2) (Johnson 1980, Sec. 2.4)
    sigma, a, t0, tw = 0.08, 5.7, np.radians(12.0), np.radians(-8.0)
    k = sigma * a / 2 * (t0 / 3 + tw / 4)
    s = (-sigma * a / 4 + np.sqrt((sigma * a / 4) ** 2 + 8 * k)) / 4
    op = aero.consistent_inflow(solidity=sigma, lift_slope=a, collective=t0, twist=tw, advance_ratio=0.0)
    assert op.thrust_coefficient == pytest.approx(2 * s * s, rel=1e-13)
    assert op.inflow.mean == pytest.approx(s, rel=1e-13) and op.converged and op.residual < 1e-17


@pytest.mark.parametrize("model", ["uniform", "drees"])
def test_consistent_inflow_satisfies_both_equations(model):
    kw = dict(solidity=0.1, collective=np.radians(8.5), twist=np.radians(-8.0), cyclic_sin=np.radians(-5.4),
              advance_ratio=0.3)
    op = aero.consistent_inflow(**kw, cyclic_cos=np.radians(1.8), disk_angle=np.radians(-3.9), lift_slope=5.7,
                                model=model)
    ct = op.thrust_coefficient
    assert ct > 0 and op.thrust_per_solidity == pytest.approx(ct / 0.1)
    # momentum: Glauert's equation at that thrust (Eq. 1.77, written out here)
    lam = op.inflow.mean
    assert lam - 0.3 * np.tan(np.radians(-3.9)) - ct / (2 * np.hypot(0.3, lam)) == pytest.approx(0.0, abs=1e-15)
    # blade elements: the closed-form thrust of linear theory; with linear inflow the lateral gradient adds
    # -<int lambda_i ky r sin(psi) (r + mu sin(psi)) dr> = -lambda_i ky mu / 4 (the longitudinal one averages out)
    closed = aero.thrust_coefficient_linear(**kw, lift_slope=5.7, inflow=lam)
    closed -= 0.5 * 0.1 * 5.7 * op.inflow.induced * op.inflow.ky * 0.3 / 4
    assert ct == pytest.approx(closed, rel=1e-12)


def test_consistent_inflow_refuses_controls_without_thrust():
    with pytest.raises(ValueError, match="no positive thrust"):
        aero.consistent_inflow(solidity=0.1, collective=np.radians(8.5), twist=np.radians(-8.0),
                               cyclic_sin=np.radians(-5.4), advance_ratio=0.3, disk_angle=np.radians(3.9))


def test_drees_hover_limit_is_smooth():
    assert aero.linear_inflow(0.006, advance_ratio=1e-8).kx == pytest.approx(0.0, abs=1e-5)


def test_section_loads_small_angle_limit():
    ut, up, theta = 0.8, 1e-5, 0.05
    exact = aero.section_loads(ut, up, theta, lift_slope=5.7, drag_coefficient=0.01)
    small = aero.section_loads(ut, up, theta, lift_slope=5.7, drag_coefficient=0.01, small_angle=True)
    assert exact[0] == pytest.approx(small[0], rel=1e-4) and exact[1] == pytest.approx(small[1], rel=1e-3)


def test_section_loads_reverse_with_the_wind():
    # A thin symmetric section is a plate: turned end for end relative to the air (U_T, U_P -> -U_T, -U_P)
    # it meets the same angle between chord and wind and feels the opposite force. This covers reverse flow
    # (U_T < 0), where the trailing edge meets the air first; measuring the angle from the leading edge
    # (theta - atan2 = theta - pi) would give a lift coefficient near -a*pi instead.
    ut, up = np.meshgrid(np.linspace(-2.0, 2.0, 21), np.linspace(-1.5, 1.5, 13))
    for theta in (-0.4, 0.0, 0.1, 0.3, 1.2):
        forward = aero.section_loads(ut, up, theta, lift_slope=5.7, drag_coefficient=0.02)
        reverse = aero.section_loads(-ut, -up, theta, lift_slope=5.7, drag_coefficient=0.02)
        for f, r in zip(forward, reverse, strict=True):
            np.testing.assert_allclose(r, -f, rtol=1e-12, atol=1e-12)
    # Wind from the trailing edge of a section pitched nose up by 0.1 rad is turned upwards by it: the
    # section is pushed down with the lift of 0.1 rad, -a*0.1 per unit dynamic pressure.
    fz, fx = aero.section_loads(-1.0, 0.0, 0.1, lift_slope=5.7)
    assert fz == pytest.approx(-0.57, rel=1e-12) and fx == pytest.approx(0.0, abs=1e-15)


@pytest.mark.parametrize("mu", [0.0, 0.15, 0.35])
def test_blade_element_thrust_matches_closed_form(mu):
    kw = dict(solidity=0.08, collective=0.14, twist=-0.14, cyclic_sin=-0.06, advance_ratio=mu, inflow=0.04)
    numeric = aero.rotor_coefficients(**kw, lift_slope=5.7, small_angle=True).thrust
    closed = aero.thrust_coefficient_linear(**kw, lift_slope=5.7)
    assert numeric == pytest.approx(closed, rel=1e-13)


def test_hover_power_is_induced_plus_profile():
    # linear theory: C_P = lambda C_T + sigma Cd0 / 8 in hover with uniform inflow
    c = aero.rotor_coefficients(solidity=0.1, collective=0.15, inflow=0.05, lift_slope=6.0, drag_coefficient=0.01,
                                small_angle=True)
    assert c.power == pytest.approx(0.05 * c.thrust + 0.1 * 0.01 / 8, rel=1e-13)


def test_bemt_momentum_and_blade_element_agree():
    r = np.linspace(0.01, 1.0, 200)
    theta = 0.2 - 0.1 * r
    lam = aero.bemt_inflow(r, theta, solidity=0.1, lift_slope=5.7, climb_ratio=0.02)
    assert 4 * lam * (lam - 0.02) == pytest.approx(0.5 * 0.1 * 5.7 * (theta * r - lam), rel=1e-12)


def test_bemt_ideal_twist_gives_uniform_inflow():
    # theta = theta_tip / r makes lambda uniform and equal to sqrt(CT/2) (Leishman 2002, Sec. 3.3.3)
    r = np.linspace(0.1, 1.0, 50)
    lam = aero.bemt_inflow(r, 0.08 / r, solidity=0.1, lift_slope=5.7)
    assert np.ptp(lam) < 1e-15
    ct = 0.5 * 0.1 * 5.7 * (0.08 - lam[0]) / 2   # integral of (theta_tip r - lambda r) dr over [0, 1]
    assert lam[0] == pytest.approx(np.sqrt(ct / 2), rel=1e-12)


BAD = [
    (lambda: aero.hover_inflow(-0.001), ValueError, "thrust_coefficient must be non-negative"),
    (lambda: aero.hover_inflow(np.nan), ValueError, "thrust_coefficient must be finite"),
    (lambda: aero.forward_flight_inflow(0.005, advance_ratio=-0.1), ValueError, "advance_ratio must lie in [0, 1]"),
    (lambda: aero.forward_flight_inflow(0.005, advance_ratio=0.1, disk_angle=2.0), ValueError,
     "disk_angle must satisfy"),
    (lambda: aero.forward_flight_inflow(0.005, advance_ratio=0.1, max_iter=0), ValueError,
     "max_iter must be a positive integer"),
    (lambda: aero.forward_flight_inflow("x", advance_ratio=0.1), TypeError, "thrust_coefficient must be a real scalar"),
    (lambda: aero.linear_inflow(0.005, advance_ratio=0.1, model="mangler"), ValueError,
     "'drees', 'drees-book', 'coleman'"),
    (lambda: aero.climb_inflow(0.005, climb_ratio=-0.01), ValueError, "climb_ratio must lie in [0, 1]"),
    (lambda: aero.rotor_coefficients(solidity=0.1, collective=0.1, inflow=0.05, root_cutout=1.0), ValueError,
     "root_cutout must lie in [0, 0.99]"),
    (lambda: aero.rotor_coefficients(solidity=-0.1, collective=0.1, inflow=0.05), ValueError,
     "solidity must lie in [0.0001, 1]"),
    (lambda: aero.rotor_coefficients(solidity=0.1, collective=0.1, inflow=np.inf), ValueError, "inflow must be finite"),
    (lambda: aero.bemt_inflow([0.5, 1.0], [0.1, 0.1, 0.1], solidity=0.1), ValueError, "shapes do not broadcast"),
]


@pytest.mark.parametrize(("call", "error", "text"), BAD, ids=[b[2][:40] for b in BAD])
def test_bad_input(call, error, text):
    with pytest.raises(error) as info:
        call()
    assert text in str(info.value)


def test_thrust_balance_survives_a_vanishing_blade_thrust_and_names_a_bad_callback():
    """C_T(blade) = 0.01 - C_T vanishes at the first secant point (C_T = 0.01): the root 0.005 (closed form)
    is still found; a callback returning no pair, or NaN, is refused by name."""
    from rotorlib.aero.thrust import thrust_balance

    assert thrust_balance(lambda ct: (0.01 - ct, None), tol=1e-12, max_iter=20).thrust_coefficient == \
        pytest.approx(0.005, rel=1e-12)
    with pytest.raises(TypeError, match=r"blade_thrust\(ct\) must return a pair"):
        thrust_balance(lambda ct: 0.01 - 0.5 * ct, tol=1e-12, max_iter=20)
    with pytest.raises(ValueError, match=r"blade_thrust\(ct\)\[0\].*must be finite"):
        thrust_balance(lambda ct: (float("nan"), None), tol=1e-12, max_iter=20)
    with pytest.raises(ValueError, match="no root within momentum theory's range"):
        thrust_balance(lambda ct: (5.0 - 2.0 * ct, None), tol=1e-12, max_iter=20)
