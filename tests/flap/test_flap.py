"""rotorlib.flap: harmonic balance against an independent periodic solution by shooting.

The periodic solution of the linear periodic ODE is found by integrating one
revolution with scipy's DOP853 (rtol 1e-12) from two unit initial conditions
and the particular one, then solving (I - Phi) x0 = x_p for the periodic start:
independent of the harmonic balance, accurate to ~1e-11.
"""

import itertools

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from rotorlib import aero, flap

BLADE = dict(lock_number=8.0, advance_ratio=0.3, collective=np.radians(9), twist=np.radians(-8),
             cyclic_cos=np.radians(1.5), cyclic_sin=np.radians(-6))


def periodic_by_shooting(blade, psi):
    def rhs(p, y, forced):
        c, k, f = blade.coefficients(p)
        return [y[1], (f if forced else 0.0) - c * y[1] - k * y[0]]

    def run(y0, forced, t_eval=None):
        return solve_ivp(rhs, (0, 2 * np.pi), y0, args=(forced,), method="DOP853", rtol=1e-12, atol=1e-14,
                         t_eval=t_eval)

    phi = np.column_stack([run([1.0, 0.0], False).y[:, -1], run([0.0, 1.0], False).y[:, -1]])
    xp = run([0.0, 0.0], True).y[:, -1]
    x0 = np.linalg.solve(np.eye(2) - phi, xp)
    return run(x0, True, t_eval=psi).y[0]


@pytest.mark.parametrize("inflow", ["uniform", "drees"])
def test_harmonic_balance_matches_shooting(inflow):
    lam = aero.linear_inflow(0.007, advance_ratio=0.3, disk_angle=np.radians(5), model=inflow)
    blade = flap.FlappingBlade(**BLADE, inflow=lam)
    psi = np.linspace(0, 2 * np.pi, 181)
    ref = periodic_by_shooting(blade, psi)
    hb = blade.harmonic_balance(n_harmonics=12)
    assert np.max(np.abs(hb(psi) - ref)) < 1e-10
    assert hb.residual < 1e-10


def test_harmonic_balance_converges_geometrically():
    blade = flap.FlappingBlade(**BLADE, inflow=0.04)
    psi = np.linspace(0, 2 * np.pi, 91)
    ref = blade.harmonic_balance(n_harmonics=16)(psi)
    errors = [np.max(np.abs(blade.harmonic_balance(n_harmonics=n)(psi) - ref)) for n in (1, 2, 3, 4, 5)]
    assert all(b < a / 3 for a, b in itertools.pairwise(errors))


def test_classical_coefficients_are_the_one_harmonic_balance():
    for inflow in (0.04, aero.linear_inflow(0.007, advance_ratio=0.3, disk_angle=np.radians(5))):
        blade = flap.FlappingBlade(**BLADE, inflow=inflow)
        hb = blade.harmonic_balance(n_harmonics=1)
        b0, b1c, b1s = blade.classical_coefficients()
        assert (b0, b1c, b1s) == pytest.approx((hb.mean, hb.cos[0], hb.sin[0]), abs=1e-14)


def test_hover_coning_closed_form():
    # hover, nu = 1: beta0 = gamma (theta0/8 + theta_tw/10 - lambda/6), no cyclic flapping
    blade = flap.FlappingBlade(lock_number=6.0, collective=0.15, twist=-0.1, inflow=0.05)
    hb = blade.harmonic_balance(n_harmonics=4)
    assert hb.mean == pytest.approx(6.0 * (0.15 / 8 - 0.01 - 0.05 / 6), rel=1e-13)
    assert np.max(np.abs(np.concatenate([hb.cos, hb.sin]))) < 1e-15


def test_time_integration_reaches_the_periodic_solution():
    blade = flap.FlappingBlade(**BLADE, inflow=0.04)
    psi = np.linspace(0, 2 * np.pi * 30, 30 * 72 + 1)
    beta, _ = blade.integrate(psi, rtol=1e-12, atol=1e-14)
    last = psi >= 2 * np.pi * 29
    # hover-like decay e^{-gamma psi/16}: 29 revs at gamma = 8 leave e^{-91}
    assert np.max(np.abs(beta[last] - blade.harmonic_balance(n_harmonics=12)(psi[last]))) < 1e-9


@pytest.mark.parametrize(("gamma", "nu"), [(0.0, 1.0), (8.0, 1.0), (12.0, 1.15), (20.0, 1.0)])
def test_hover_roots_are_state_matrix_eigenvalues(gamma, nu):
    eig = np.linalg.eigvals(np.array([[0.0, 1.0], [-nu * nu, -gamma / 8]]))
    roots = flap.hover_flap_roots(lock_number=gamma, flap_frequency=nu)
    assert np.sort_complex(roots) == pytest.approx(np.sort_complex(eig), abs=1e-14)


def test_bad_input():
    with pytest.raises(ValueError, match=r"lock_number must lie in \[0, 100\]"):
        flap.FlappingBlade(lock_number=-1.0)
    with pytest.raises(ValueError, match="flap_frequency must be positive"):
        flap.hover_flap_roots(lock_number=8.0, flap_frequency=0.0)
    with pytest.raises(TypeError, match="collective must be a real scalar"):
        flap.FlappingBlade(lock_number=8.0, collective="8 deg")
    with pytest.raises(ValueError, match="inflow must be finite"):
        flap.FlappingBlade(lock_number=8.0, inflow=np.nan)
    with pytest.raises(ValueError, match=r"n_harmonics must be an integer in \[1, 200\]"):
        flap.FlappingBlade(lock_number=8.0).harmonic_balance(n_harmonics=0)
    with pytest.raises(ValueError, match="needs flap_frequency = 1"):
        flap.FlappingBlade(lock_number=8.0, flap_frequency=1.1).classical_coefficients()
    with pytest.raises(ValueError, match="psi must be an increasing"):
        flap.FlappingBlade(lock_number=8.0).integrate([0.0, -1.0])
    with pytest.raises(ValueError, match="no unique periodic solution"):
        flap.FlappingBlade(lock_number=0.0, flap_frequency=1.0, collective=0.1).harmonic_balance(n_harmonics=3)


def test_flight_condition_thrust_with_flapping_matches_the_closed_form():
    # Hub-plane thrust of a flapping blade, uniform inflow: the flap terms of U_P = lambda + r beta' + mu beta cos(psi)
    # add -<int (r beta' + mu beta cos psi)(r + mu sin psi) dr> = -mu^2 beta_2s / 4 (first harmonics cancel;
    # derived by hand, integrating by parts over the period), so C_T = C_T(linear theory) - (sigma a/2) mu^2 beta_2s/4.
    sigma, a, mu = 0.1, 5.7, 0.35
    kw = dict(collective=np.radians(9.3), twist=np.radians(-8.0), cyclic_sin=np.radians(-6.8))
    fc = flap.flight_condition(lock_number=8.0, solidity=sigma, lift_slope=a, advance_ratio=mu,
                               cyclic_cos=np.radians(1.8), disk_angle=np.radians(-4.2), model="uniform", **kw,
                               n_harmonics=12)
    lam = fc.blade.inflow.mean
    closed = aero.thrust_coefficient_linear(solidity=sigma, lift_slope=a, advance_ratio=mu, inflow=lam, **kw)
    closed -= sigma * a / 2 * mu**2 * fc.response.sin[1] / 4
    assert fc.thrust_coefficient == pytest.approx(closed, rel=1e-12)
    assert abs(fc.response.sin[1]) > 1e-4            # the correction is really exercised
    assert fc.thrust_per_solidity > 0 and fc.coning > 0
    # the blade flaps in the inflow its own thrust induces (Glauert's equation written out)
    assert lam - mu * np.tan(np.radians(-4.2)) - fc.thrust_coefficient / (2 * np.hypot(mu, lam)) == pytest.approx(
        0.0, abs=1e-15)


def test_flap_forcing_uses_the_gradient_of_the_induced_part_only():
    # F(psi) of the flap equation against a direct quadrature of gamma * 1/2 int (theta U_T^2 - U_P U_T) r dr with
    # the inflow mu tan(alpha) + lambda_i (1 + kx r cos psi + ky r sin psi) built here from its parts
    mu, alpha, gamma = 0.35, np.radians(3.0), 8.0
    lin = aero.linear_inflow(0.006, advance_ratio=mu, disk_angle=alpha)
    blade = flap.FlappingBlade(lock_number=gamma, advance_ratio=mu, collective=0.2, twist=-0.14, inflow=lin)
    psi = np.linspace(0, 2 * np.pi, 13)
    x, w = np.polynomial.legendre.leggauss(6)
    r, w = 0.5 * (x + 1), 0.5 * w
    rr, pp = np.meshgrid(r, psi)
    lam = mu * np.tan(alpha) + lin.induced * (1 + lin.kx * rr * np.cos(pp) + lin.ky * rr * np.sin(pp))
    ut = rr + mu * np.sin(pp)
    theta = 0.2 - 0.14 * rr
    direct = gamma * 0.5 * ((theta * ut**2 - lam * ut) * rr) @ w
    assert blade.coefficients(psi)[2] == pytest.approx(direct, rel=1e-13, abs=1e-15)


def test_system_is_the_flap_equation():
    blade = flap.FlappingBlade(**BLADE, inflow=aero.linear_inflow(0.007, advance_ratio=0.3, disk_angle=np.radians(5)))
    sys = blade.system()
    psi = np.linspace(0, 2 * np.pi, 9)
    c, k, f = blade.coefficients(psi)
    at = sys.at(psi)
    assert sys.n_dof == 1 and sys.period == pytest.approx(2 * np.pi)
    assert at.mass[:, 0, 0] == pytest.approx(np.ones(9)) and at.damping[:, 0, 0] == pytest.approx(c)
    assert at.stiffness[:, 0, 0] == pytest.approx(k) and at.forcing[:, 0] == pytest.approx(f)


def test_floquet_in_hover_gives_the_hover_roots():
    # constant coefficients: the multipliers are exp(2 pi s) for the roots s of beta'' + (gamma/8) beta' + nu^2 beta
    result = flap.FlappingBlade(lock_number=8.0, flap_frequency=1.1).floquet()
    expected = np.exp(2 * np.pi * flap.hover_flap_roots(lock_number=8.0, flap_frequency=1.1))
    assert np.sort_complex(result.multipliers) == pytest.approx(np.sort_complex(expected), abs=1e-12)
    assert result.is_stable
