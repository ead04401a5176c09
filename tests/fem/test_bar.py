"""The bar under axial load (book Sections 2.2-2.5) against its closed-form solutions.

Exact: u = f0 (L x - x^2/2)/EA for a constant load; u = f0 (L^2 x/2 - x^3/6)/(EA L)
for f = f0 x / L (integrate EA u'' = -f twice with u(0) = 0, u'(L) = 0).
"""

import numpy as np
import pytest

from rotorlib import fem

L, EA, F0 = 2.0, 3.0, 1.5


def constant(x):
    return np.full_like(np.asarray(x, dtype=float), F0)


def linear(x):
    return F0 * np.asarray(x) / L


def test_exact_solution_closed_forms():
    x = np.linspace(0, L, 7)
    assert fem.bar_exact(x, constant, length=L, axial_stiffness=EA) == pytest.approx(
        F0 * (L * x - x**2 / 2) / EA, rel=1e-14, abs=1e-15)
    assert fem.bar_exact(x, linear, length=L, axial_stiffness=EA) == pytest.approx(
        F0 * (L**2 * x / 2 - x**3 / 6) / (EA * L), rel=1e-14, abs=1e-15)


@pytest.mark.parametrize("load", [constant, linear, lambda x: np.exp(np.asarray(x))], ids=["const", "linear", "exp"])
def test_linear_elements_are_nodally_exact(load):
    sol = fem.bar_fe(load, n_elements=5, length=L, axial_stiffness=EA)
    nodes = np.linspace(0, L, 6)
    assert sol(nodes) == pytest.approx(fem.bar_exact(nodes, load, length=L, axial_stiffness=EA), rel=1e-12,
                                       abs=1e-15)


def test_linear_elements_converge_like_h2_between_nodes():
    x = np.linspace(0, L, 2001)
    exact = fem.bar_exact(x, constant, length=L, axial_stiffness=EA)
    n = np.array([4, 8, 16, 32])
    err = [np.max(np.abs(fem.bar_fe(constant, n_elements=k, length=L, axial_stiffness=EA)(x) - exact)) for k in n]
    assert np.polyfit(np.log(1.0 / n), np.log(err), 1)[0] == pytest.approx(2.0, abs=0.05)


def test_galerkin_polynomial_basis_is_exact_once_it_contains_the_solution():
    x = np.linspace(0, L, 11)
    sol = fem.bar_galerkin(linear, n_terms=3, basis="polynomial", length=L, axial_stiffness=EA)
    assert sol(x) == pytest.approx(fem.bar_exact(x, linear, length=L, axial_stiffness=EA), rel=1e-12, abs=1e-14)


def test_galerkin_sine_basis_converges():
    x = np.linspace(0, L, 201)
    exact = fem.bar_exact(x, constant, length=L, axial_stiffness=EA)
    n = np.array([2, 4, 8, 16, 32])
    err = [np.max(np.abs(fem.bar_galerkin(constant, n_terms=k, length=L, axial_stiffness=EA)(x) - exact)) for k in n]
    # the sine coefficients of the quadratic solution fall like k^-3, so the largest error like N^-2
    assert np.polyfit(np.log(n), np.log(err), 1)[0] == pytest.approx(-2.0, abs=0.05)


def test_many_elements_are_cheap_and_nodally_exact():
    # the tridiagonal solve: 100 000 elements (the limit) in linear memory; nodes exact up to round-off
    sol = fem.bar_fe(linear, n_elements=fem.bar.MAX_BAR_ELEMENTS, length=L, axial_stiffness=EA)
    nodes = np.linspace(0, L, 5)
    assert sol(nodes) == pytest.approx(F0 * (L**2 * nodes / 2 - nodes**3 / 6) / (EA * L), rel=1e-9, abs=1e-12)


def test_bad_input():
    with pytest.raises(TypeError, match="load must be a function"):
        fem.bar_fe(1.0, n_elements=3)
    with pytest.raises(ValueError, match=r"n_elements must be an integer in \[1, 100000\]"):
        fem.bar_fe(constant, n_elements=0)
    with pytest.raises(ValueError, match=r"n_elements must be an integer in \[1, 100000\]"):
        fem.bar_fe(constant, n_elements=10**9)
    with pytest.raises(ValueError, match=r"n_terms must be an integer in \[1, 15\]"):
        fem.bar_galerkin(constant, n_terms=16, basis="polynomial")
    with pytest.raises(ValueError, match="basis must be one of 'sine', 'polynomial'"):
        fem.bar_galerkin(constant, n_terms=3, basis="chebyshev")
    with pytest.raises(ValueError, match="x must lie in"):
        fem.bar_exact([3.0], constant, length=L)
    with pytest.raises(ValueError, match="x must lie in"):
        fem.bar_fe(constant, n_elements=3, length=L).strain([L + 0.1])
    with pytest.raises(ValueError, match="axial_stiffness must be positive"):
        fem.bar_fe(constant, n_elements=3, axial_stiffness=0.0)
    with pytest.raises(ValueError, match="load returned a value that is not finite"):
        fem.bar_fe(lambda x: np.full_like(x, np.nan), n_elements=3)
    with pytest.raises(ValueError, match="load must return an array of shape"):
        fem.bar_galerkin(lambda x: np.ones(2), n_terms=3)
    with pytest.raises(ValueError, match="beyond double precision"):
        fem.bar_fe(constant, n_elements=3, length=1e300)
