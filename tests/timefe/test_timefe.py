"""rotorlib.timefe: finite elements in time (book Sections 3.2-3.8) against closed forms and scipy's solve_ivp.

References named next to each tolerance:
- "exact (harmonic balance)": the particular solution of a constant-coefficient system, one harmonic at a time,
  derived here (not copied from the book, whose OCR lost the signs);
- "exact (homogeneous + particular)": with the initial conditions, for u'' + 2u' + 3u = f;
- "shooting (solve_ivp)": monodromy matrix and fixed point from scipy's DOP853 at rtol 1e-12.
- "Fourier collocation": a spectral periodic solve on equispaced points, written here (a second method).
"""

import time
import warnings

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from rotorlib import timefe
from rotorlib.flap import FlappingBlade
from rotorlib.periodic import PeriodicSystem
from rotorlib.results import TimeResponse
from rotorlib.timefe.element import reference_element
from rotorlib.timefe.solvers import element_error

TWO_PI = 2 * np.pi
FINE = np.linspace(0.0, TWO_PI, 2001)


# ---- exact references --------------------------------------------------------------------------------------
def harmonic(n):
    """(a_n, b_n) of u_p = a cos nψ + b sin nψ for u'' + 2u' + 3u = sin nψ + cos nψ.

    u'' = -n² u, u' = n(-a sin + b cos): cos terms (3 - n²) a + 2n b = 1, sin terms -2n a + (3 - n²) b = 1.
    """
    matrix = np.array([[3.0 - n * n, 2.0 * n], [-2.0 * n, 3.0 - n * n]])
    return np.linalg.solve(matrix, [1.0, 1.0])


def forcing(n_harmonics):
    return lambda psi: sum(np.sin(n * psi) + np.cos(n * psi) for n in range(1, n_harmonics + 1))


def exact(psi, n_harmonics=5, derivative=0):
    out = np.zeros_like(np.asarray(psi, dtype=float))
    for n in range(1, n_harmonics + 1):
        a, b = harmonic(n)
        if derivative == 0:
            out = out + a * np.cos(n * psi) + b * np.sin(n * psi)
        else:
            out = out + n * (-a * np.sin(n * psi) + b * np.cos(n * psi))
    return out


def scalar_system(n_harmonics=5):
    return PeriodicSystem(1.0, 2.0, 3.0, forcing(n_harmonics))     # Eq. (3.15)


def max_error(response, n_harmonics=5):
    return float(np.max(np.abs(response.evaluate(FINE) - exact(FINE, n_harmonics))))


def shooting(system, times):
    """Periodic q(times), v(times) from solve_ivp: Φ(T) and x_p(T) in one integration, x0 = (I - Φ)⁻¹ x_p(T)."""
    n, period = system.n_dof, system.period
    size = 2 * n

    def parts(psi):
        c = system.at(psi)
        return system.state_matrix(psi), np.linalg.solve(c.mass, c.forcing)

    def rhs(psi, y):
        a, f = parts(psi)
        out = a @ y.reshape(size, size + 1)
        out[n:, 0] += f
        return out.ravel()

    start = np.concatenate([np.zeros((size, 1)), np.eye(size)], axis=1).ravel()
    end = solve_ivp(rhs, (0.0, period), start, method="DOP853", rtol=1e-12, atol=1e-13).y[:, -1]
    end = end.reshape(size, size + 1)
    x0 = np.linalg.solve(np.eye(size) - end[:, 1:], end[:, 0])

    def one(psi, x):
        a, f = parts(psi)
        return a @ x + np.concatenate([np.zeros(n), f])

    sol = solve_ivp(one, (0.0, period), x0, method="DOP853", rtol=1e-12, atol=1e-13, t_eval=times)
    return sol.y[:n], sol.y[n:]


def fourier_collocation(system, points):
    """Periodic q at ``points`` equispaced times by Fourier collocation (a second method, spectrally accurate).

    q(ψ_k) are the unknowns; q' = D q with the periodic spectral differentiation matrix (even ``points``),
    D_jk = (1/2)(-1)^(j-k) cot((j-k)h/2) for a 2π period, scaled by 2π/T.
    """
    n, period = system.n_dof, system.period
    h = 2 * np.pi / points
    psi = np.arange(points) * period / points
    k = np.arange(points)
    gap = k[:, None] - k[None, :]
    with np.errstate(divide="ignore"):
        d = np.where(gap == 0, 0.0, 0.5 * (-1.0) ** gap / np.tan(np.where(gap == 0, 1, gap) * h / 2))
    d *= 2 * np.pi / period
    c = system.at(psi)
    block = lambda a: np.einsum("jk,jrc->jrkc", np.eye(points), a)   # noqa: E731  (block diagonal, point-wise)
    big = (np.einsum("jrc,jk->jrkc", c.mass, d @ d) + np.einsum("jrc,jk->jrkc", c.damping, d)
           + block(c.stiffness)).reshape(points * n, points * n)
    q = np.linalg.solve(big, c.forcing.reshape(points * n)).reshape(points, n).T
    return psi, q[0] if n == 1 else q


# ---- the scalar example, Eq. (3.15) ------------------------------------------------------------------------
def test_derived_particular_solution_has_the_books_magnitudes():
    # the book prints |coefficients| 1/2, 3/17, 5/17, 1/6, 5/233, 21/233, 3/146, 4/73 (Eq. 3.17; OCR lost signs)
    book = {1: (0.0, 1 / 2), 2: (5 / 17, 3 / 17), 3: (1 / 6, 0.0), 4: (21 / 233, 5 / 233), 5: (4 / 73, 3 / 146)}
    for n, (cos_mag, sin_mag) in book.items():
        a, b = harmonic(n)
        assert (abs(a), abs(b)) == pytest.approx((cos_mag, sin_mag), abs=1e-15)
    # and the derived series satisfies the equation (residual on a grid, exact: derivatives by hand)
    psi = FINE
    second = sum(-n * n * (harmonic(n)[0] * np.cos(n * psi) + harmonic(n)[1] * np.sin(n * psi)) for n in range(1, 6))
    residual = second + 2 * exact(psi, derivative=1) + 3 * exact(psi) - forcing(5)(psi)
    assert np.max(np.abs(residual)) < 1e-13


def test_four_lobatto_elements_of_17_nodes_reach_1e_9():
    # issue 9: 4 elements × 17 Lobatto nodes ≤ 1e-9 max error; reference: exact (harmonic balance)
    started = time.perf_counter()
    r = timefe.periodic_response(scalar_system(), n_elements=4, n_nodes=17, nodes="lobatto")
    elapsed = time.perf_counter() - started
    nodal = np.max(np.abs(r.displacement[0] - exact(r.psi)))
    velocity = np.max(np.abs(r.velocity[0] - exact(r.psi, derivative=1)))
    print(f"4 x 17 Lobatto: max error {max_error(r):.2e} (nodes {nodal:.2e}, velocity {velocity:.2e}), "
          f"{elapsed * 1e3:.1f} ms")
    assert max_error(r) <= 1e-9 and nodal <= 1e-9 and velocity <= 2e-9
    assert np.max(np.abs(r.velocity_at(FINE) - exact(FINE, derivative=1))) <= 2e-9
    # dq/dψ of q's polynomial is one degree lower, so less accurate than the velocity unknowns (measured 4.9e-8)
    assert np.max(np.abs(r.evaluate(FINE, derivative=1) - exact(FINE, derivative=1))) <= 1e-7
    assert elapsed < 0.5            # milliseconds in practice; generous for a loaded machine
    assert r.periodic and (r.n_elements, r.n_nodes, r.nodes) == (4, 17, "lobatto")


def test_exponential_convergence_in_the_node_count():
    # reference: exact (harmonic balance); ln(error) falls linearly in n_nodes (a straight line on a semi-log plot)
    counts = np.arange(8, 21, 2)
    errors = np.array([max_error(timefe.periodic_response(scalar_system(), n_elements=4, n_nodes=int(p)))
                       for p in counts])
    slope, _ = np.polyfit(counts, np.log(errors), 1)
    print(f"4 elements: errors {', '.join(f'{e:.1e}' for e in errors)} at n_nodes {counts.tolist()}; "
          f"ln(error) slope {slope:.2f} per node (error x {np.exp(slope):.3f} per added node)")
    assert slope < -1.5
    # exponential, not algebraic: the log-log slope keeps steepening
    local = np.diff(np.log(errors)) / np.diff(np.log(counts))
    assert np.all(np.diff(local) < 0)
    assert errors[-1] < 1e-12


@pytest.mark.parametrize(("n_nodes", "rate"), [(5, 4), (6, 6)])
def test_algebraic_convergence_in_the_element_count(n_nodes, rate):
    # reference: exact (harmonic balance). Observed rate 2*floor(n_nodes/2): degree k = n_nodes - 1 gives
    # h^(k+1) for odd k and h^k for even k, as Bubnov-Galerkin approximations of a first-order operator do on
    # uniform meshes (the even-degree element loses one order)
    elements = np.array([24, 32, 48, 64])
    errors = np.array([max_error(timefe.periodic_response(scalar_system(), n_elements=int(e), n_nodes=n_nodes))
                       for e in elements])
    slope = -np.polyfit(np.log(elements), np.log(errors), 1)[0]
    print(f"n_nodes = {n_nodes}: errors {', '.join(f'{e:.1e}' for e in errors)} at n_elements {elements.tolist()}; "
          f"fitted order {slope:.2f}")
    assert slope == pytest.approx(rate, abs=0.4)


def test_node_placement_changes_the_basis_not_the_solution():
    # equispaced and Lobatto Lagrange bases span the same polynomials and the quadrature is exact for them, so the
    # Galerkin solutions agree to round-off (reference: the other placement); only conditioning differs
    for n_elements, n_nodes in ((1, 11), (16, 6), (1, 17)):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", timefe.ResolutionWarning)   # 1 x 11 is too coarse: see below
            a = timefe.periodic_response(scalar_system(), n_elements=n_elements, n_nodes=n_nodes, nodes="equispaced")
            b = timefe.periodic_response(scalar_system(), n_elements=n_elements, n_nodes=n_nodes, nodes="lobatto")
        assert np.max(np.abs(a.evaluate(FINE) - b.evaluate(FINE))) < 1e-9
    # the book's element with 16 elements × 6 nodes (Fig. 3.1a-b): reference exact (harmonic balance)
    book = timefe.periodic_response(scalar_system(), n_elements=16, n_nodes=6, nodes="equispaced")
    print(f"Fig 3.1a-b (16 x 6 equispaced): max error {max_error(book):.2e}")
    assert max_error(book) < 3e-5


def test_many_equispaced_nodes_are_refused_where_lobatto_keeps_converging():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        with pytest.raises(ValueError, match="equispaced nodes make the Lagrange basis ill-conditioned"):
            timefe.periodic_response(scalar_system(), n_elements=1, n_nodes=40, nodes="equispaced")
    with pytest.warns(RuntimeWarning, match="equispaced"):
        timefe.element_nodes(n_nodes=30, nodes="equispaced")
    lobatto = timefe.periodic_response(scalar_system(), n_elements=1, n_nodes=40, nodes="lobatto")
    assert max_error(lobatto) < 1e-12          # exact (harmonic balance)


# ---- harmonic content (Figs 3.3-3.4, Eqs. 3.49-3.59) -------------------------------------------------------
def test_one_11_node_element_cannot_follow_three_harmonics():
    # the book's observation (Fig 3.4); reference: exact (harmonic balance) with 1, 2, 3 harmonics
    errors = [max_error(timefe.periodic_response(scalar_system(k), n_elements=1, n_nodes=11, nodes="equispaced"), k)
              for k in (1, 2, 3)]
    print("1 element x 11 equispaced nodes, 1/2/3 harmonics: " + ", ".join(f"{e:.1e}" for e in errors))
    assert errors[0] < 1e-4 and errors[1] < 0.05 and errors[2] > 0.2
    assert errors[2] > 10 * errors[1] > 100 * errors[0]
    fixes = {"1 x 17 equispaced": (1, 17, "equispaced", 5e-3), "2 x 11 equispaced": (2, 11, "equispaced", 5e-4),
             "1 x 25 Lobatto": (1, 25, "lobatto", 1e-7), "1 x 40 Lobatto": (1, 40, "lobatto", 1e-13),
             "4 x 11 Lobatto": (4, 11, "lobatto", 1e-6)}
    for label, (e, p, nodes, tol) in fixes.items():
        err = max_error(timefe.periodic_response(scalar_system(3), n_elements=e, n_nodes=p, nodes=nodes), 3)
        print(f"3 harmonics, {label}: {err:.1e}")
        assert err < tol


def test_node_count_6_11_17_with_two_harmonics():
    # Fig 3.3 (Eq. 3.49, two harmonics, one element); reference: exact (harmonic balance)
    errors = [max_error(timefe.periodic_response(scalar_system(2), n_elements=1, n_nodes=p, nodes="equispaced"), 2)
              for p in (6, 11, 17)]
    print("Fig 3.3, 1 element, 6/11/17 nodes: " + ", ".join(f"{e:.1e}" for e in errors))
    assert errors[0] > errors[1] > errors[2] and errors[2] < 2e-5


# ---- initial conditions (Fig 3.1c-d) ----------------------------------------------------------------------
def exact_transient(psi):
    """u(0) = u'(0) = 0: u = u_p + e^{-ψ}(A cos √2ψ + B sin √2ψ), roots of s² + 2s + 3 = 0 are -1 ± i√2."""
    a = -exact(0.0)
    b = (a - exact(0.0, derivative=1)) / np.sqrt(2)
    s2 = np.sqrt(2)
    u = exact(psi) + np.exp(-psi) * (a * np.cos(s2 * psi) + b * np.sin(s2 * psi))
    v = (exact(psi, derivative=1)
         + np.exp(-psi) * ((b * s2 - a) * np.cos(s2 * psi) - (a * s2 + b) * np.sin(s2 * psi)))
    return u, v


def test_initial_value_response_against_the_exact_transient():
    t_end = 10 * np.pi                          # five periods
    psi = np.linspace(0.0, t_end, 3001)
    book = timefe.initial_value_response(scalar_system(), q0=0.0, v0=0.0, t_end=t_end, n_elements=40, n_nodes=6,
                                         nodes="equispaced")
    u, v = exact_transient(psi)
    err_book = np.max(np.abs(book.evaluate(psi) - u))
    fine = timefe.initial_value_response(scalar_system(), q0=0.0, v0=0.0, t_end=t_end, n_elements=40, n_nodes=12)
    err_fine, err_v = np.max(np.abs(fine.evaluate(psi) - u)), np.max(np.abs(fine.velocity_at(psi) - v))
    print(f"Fig 3.1c-d (40 x 6 over 5 periods): {err_book:.1e}; 40 x 12 Lobatto: {err_fine:.1e} (velocity {err_v:.1e})")
    assert err_book < 2e-3                      # exact (homogeneous + particular)
    assert err_fine < 5e-9 and err_v < 2e-8     # exact (homogeneous + particular)
    assert not fine.periodic and fine.psi[0] == 0.0 and fine.psi[-1] == pytest.approx(t_end, rel=1e-15)
    assert fine.displacement[0, 0] == 0.0 and fine.velocity[0, 0] == 0.0


def test_initial_value_convergence_order():
    # reference: exact (homogeneous + particular); observed nodal order n_nodes - 1 (the first test function of
    # each element is dropped, so the test space is the trial space vanishing at the element's start)
    t_end, counts = 4 * np.pi, np.array([20, 40, 80])
    errors = []
    for e in counts:
        r = timefe.initial_value_response(scalar_system(), q0=0.0, v0=0.0, t_end=t_end, n_elements=int(e), n_nodes=6)
        errors.append(np.max(np.abs(r.displacement[0] - exact_transient(r.psi)[0])))
    order = -np.polyfit(np.log(counts), np.log(errors), 1)[0]
    print(f"initial-value, 6 nodes: errors {', '.join(f'{x:.1e}' for x in errors)}; order {order:.2f}")
    assert order == pytest.approx(5.0, abs=0.5)


def test_one_element_initial_value_solve():
    # q'' + q = 0, q(0) = 1, v(0) = 0 over one period in one 25-node element; exact: cos ψ, -sin ψ
    r = timefe.initial_value_response(PeriodicSystem(1.0, 0.0, 1.0), q0=[1.0], v0=0.0, t_end=TWO_PI, n_elements=1,
                                      n_nodes=25)
    assert np.max(np.abs(r.evaluate(FINE) - np.cos(FINE))) < 1e-10
    assert np.max(np.abs(r.velocity_at(FINE) + np.sin(FINE))) < 1e-10


# ---- the coupled example, Eq. (3.32) ----------------------------------------------------------------------
# [3 0; 0 4] f'' + [5 0; 0 9] f = [1 2; 3 4] f' + [4 9; 6 7] f + [f; f]; with the motion-dependent terms on the
# left (Eqs. 3.41-3.42: 3p1' - p1 - 2p2 + f1 - 9f2 = f, 4p2' - 3p1 - 4p2 - 6f1 + 2f2 = f):
M32 = np.diag([3.0, 4.0])
C32 = -np.array([[1.0, 2.0], [3.0, 4.0]])
K32 = np.diag([5.0, 9.0]) - np.array([[4.0, 9.0], [6.0, 7.0]])


def coupled(n_harmonics):
    f = forcing(n_harmonics)
    return PeriodicSystem(M32, C32, K32, lambda psi: np.array([f(psi), f(psi)]))


def coupled_exact(psi, n_harmonics):
    """Harmonic balance: sin nψ + cos nψ = Re((1 - i) e^{inψ}), so (K - n²M + inC) Q = (1 - i)[1, 1]."""
    out = np.zeros((2, np.size(psi)))
    for n in range(1, n_harmonics + 1):
        amplitude = np.linalg.solve(K32 - n * n * M32 + 1j * n * C32, (1 - 1j) * np.ones(2))
        out += np.real(np.outer(amplitude, np.exp(1j * n * psi)))
    return out


def test_coupled_two_dof_example_in_one_17_node_element():
    # the book's setting (Fig 3.2: 1 element × 17 equispaced nodes; its forcing f(ψ) is not in our text: sin + cos)
    r = timefe.periodic_response(coupled(1), n_elements=1, n_nodes=17, nodes="equispaced")
    err = np.max(np.abs(r.evaluate(FINE) - coupled_exact(FINE, 1)))
    r3 = timefe.periodic_response(coupled(3), n_elements=4, n_nodes=17)
    err3 = np.max(np.abs(r3.evaluate(FINE) - coupled_exact(FINE, 3)))
    print(f"Eq 3.32, 1 x 17 equispaced, f = sin + cos: {err:.1e}; 3 harmonics, 4 x 17 Lobatto: {err3:.1e}")
    assert err < 1e-9 and err3 < 1e-12            # exact (harmonic balance per harmonic)
    assert r.displacement.shape == (2, 17) and r.evaluate(FINE).shape == (2, FINE.size)


def test_coupled_example_is_unstable_so_initial_conditions_diverge():
    # the book: "solution may not converge with initial conditions so we use periodic conditions". The state
    # matrix has a real eigenvalue ≈ 2.206 > 0: from the periodic state plus a small offset, the transient grows
    system = coupled(1)
    growth = max(np.linalg.eigvals(system.state_matrix(0.0)).real)
    periodic = timefe.periodic_response(system, n_elements=1, n_nodes=17)
    q0, v0 = periodic.displacement[:, 0] + 1e-6, periodic.velocity[:, 0]
    r = timefe.initial_value_response(system, q0=q0, v0=v0, t_end=TWO_PI, n_elements=16, n_nodes=10)
    gap = np.abs(r.evaluate(TWO_PI) - periodic.evaluate(0.0)).max()
    assert growth == pytest.approx(2.2057, abs=1e-3)
    assert gap > 1e-6 * np.exp(0.8 * growth * TWO_PI)


# ---- periodic coefficients (Eq. 3.48, the rigid flapping blade) -------------------------------------------
def test_flapping_blade_against_shooting():
    blade = FlappingBlade(lock_number=8.0, flap_frequency=1.1, advance_ratio=0.35, collective=0.15, twist=-0.1,
                          cyclic_cos=0.02, cyclic_sin=-0.06, inflow=0.05)
    r = timefe.periodic_response(blade.system(), n_elements=4, n_nodes=17)
    q, v = shooting(blade.system(), r.psi)
    err_q, err_v = np.max(np.abs(r.displacement - q)), np.max(np.abs(r.velocity - v))
    print(f"flapping blade vs shooting: displacement {err_q:.1e}, velocity {err_v:.1e} "
          f"(amplitude {np.abs(q).max():.3f})")
    assert err_q < 1e-10 and err_v < 1e-10        # shooting (solve_ivp)


def test_periodic_mass_damping_and_stiffness_against_shooting():
    def mass(psi):
        return np.array([[2.0 + 0.3 * np.cos(psi), 0.1], [0.1, 1.0]])

    def damping(psi):
        return np.array([[0.2, 0.05 * np.sin(2 * psi)], [0.0, 0.3]])

    def stiffness(psi):
        return np.array([[3.0 + np.sin(psi), -0.5], [-0.5, 5.0 + 0.5 * np.cos(3 * psi)]])

    system = PeriodicSystem(mass, damping, stiffness, lambda psi: np.array([np.cos(psi), np.sin(2 * psi)]))
    r = timefe.periodic_response(system, n_elements=6, n_nodes=15)
    q, v = shooting(system, r.psi)
    err = max(np.max(np.abs(r.displacement - q)), np.max(np.abs(r.velocity - v)))
    print(f"periodic M, C, K vs shooting: {err:.1e}")
    assert err < 1e-9                            # shooting (solve_ivp)


def test_elastic_blade_system_matches_its_coefficients_and_fourier_collocation():
    from rotorlib import aero, fem

    beam = fem.RotatingBeam.uniform(n_elements=3, order=5, hub_offset=0.05)
    loads = aero.blade_forcing(advance_ratio=0.3, collective=0.12, twist=-0.14, cyclic_cos=0.02, cyclic_sin=-0.08,
                               inflow=0.04)
    model = fem.reduce(beam, loads, speed=6.0, n_modes=2,
                       scale=fem.aero_scale(lock_number=8.0, speed=6.0, hub_offset=0.05))
    system = model.system()
    for psi in (0.0, 1.3, 4.0):
        a, b, c, d = model.coefficients(psi)
        got = system.at(psi)
        assert np.array_equal(got.mass, a) and np.array_equal(got.damping, b)
        assert np.array_equal(got.stiffness, c) and np.array_equal(got.forcing, d)
    r = timefe.periodic_response(system, n_elements=4, n_nodes=17)
    psi, q = fourier_collocation(system, 48)
    err = np.max(np.abs(r.evaluate(psi) - q))
    print(f"elastic blade (2 modes) vs Fourier collocation: {err:.1e}")
    assert err < 1e-11   # Fourier collocation (spectral, 48 points); measured 5e-13 (4 x 13 elements: 1.2e-9)


# ---- shape functions, evaluation, result --------------------------------------------------------------------
def test_shape_functions_are_the_lagrange_basis():
    psi = timefe.element_nodes(n_nodes=4, nodes="equispaced")
    assert psi == pytest.approx([0.0, TWO_PI / 3, 2 * TWO_PI / 3, TWO_PI], abs=1e-15)   # the book's 4 nodes
    for nodes in timefe.NODE_PLACEMENTS:
        at_nodes = timefe.shape_functions(timefe.element_nodes(n_nodes=9, nodes=nodes), n_nodes=9, nodes=nodes)
        assert at_nodes == pytest.approx(np.eye(9), abs=1e-13)                  # Kronecker delta
        x = np.linspace(0.0, TWO_PI, 50)
        values = timefe.shape_functions(x, n_nodes=9, nodes=nodes)
        slopes = timefe.shape_functions(x, n_nodes=9, nodes=nodes, derivative=1)
        nodal = timefe.element_nodes(n_nodes=9, nodes=nodes)
        assert values.sum(axis=1) == pytest.approx(np.ones(50), abs=1e-13)     # completeness
        assert values @ nodal ** 3 == pytest.approx(x ** 3, rel=1e-11)           # reproduces degree ≤ 8
        assert slopes @ nodal ** 3 == pytest.approx(3 * x ** 2, rel=1e-10, abs=1e-11)
    # Lobatto interior nodes are the zeros of P'_{p-1} (Legendre), mapped to [0, 2π]
    inner = np.sort(np.polynomial.legendre.Legendre.basis(8).deriv().roots())
    assert timefe.element_nodes(n_nodes=9, nodes="lobatto")[1:-1] == pytest.approx((inner + 1) * np.pi, abs=1e-13)


def test_evaluate_shapes_and_periodicity():
    r = timefe.periodic_response(scalar_system(1), n_elements=3, n_nodes=7)
    assert r.psi.shape == (19,) and r.displacement.shape == (1, 19) and r.velocity.shape == (1, 19)
    assert r.evaluate(r.psi) == pytest.approx(r.displacement[0], abs=1e-15)           # nodal interpolation
    assert r.evaluate(1.0) == pytest.approx(r.evaluate(1.0 + 3 * TWO_PI), abs=1e-14)   # modulo the period
    assert np.ndim(r.evaluate(1.0)) == 0 and r.evaluate([1.0, 2.0]).shape == (2,)
    assert r.displacement[0, 0] == r.displacement[0, -1] and r.n_dof == 1
    two = timefe.periodic_response(coupled(1), n_elements=2, n_nodes=5)
    assert two.evaluate(0.5).shape == (2,) and two.velocity_at([0.1, 0.2, 0.3]).shape == (2, 3)
    ivp = timefe.initial_value_response(scalar_system(1), q0=0.0, v0=1.0, t_end=3.0, n_elements=2)
    with pytest.raises(ValueError, match="psi"):
        ivp.evaluate(3.5)
    with pytest.raises(ValueError, match="derivative"):
        r.evaluate(1.0, derivative=2)


def test_plot_draws_each_dof_with_its_nodes():
    from matplotlib.figure import Figure

    ax = Figure().add_subplot()
    r = timefe.periodic_response(coupled(1), n_elements=2, n_nodes=5)
    assert r.plot(ax=ax) is ax and len(ax.lines) == 2 * 2 + 1        # two curves, two node sets, the zero line
    ax2 = Figure().add_subplot()
    r.plot(ax=ax2, velocity=True)
    curve = ax2.lines[0]
    assert np.interp(1.0, curve.get_xdata(), curve.get_ydata()) == pytest.approx(float(r.velocity_at(1.0)[0]),
                                                                                 abs=1e-3)


# ---- bad input ---------------------------------------------------------------------------------------------
def test_bad_input_is_refused_by_name():
    system = scalar_system(1)
    for kwargs, word in [(dict(n_nodes=1), "n_nodes"), (dict(n_nodes=61), "n_nodes"),
                         (dict(n_elements=0), "n_elements"), (dict(n_elements=2001), "n_elements"),
                         (dict(nodes="chebyshev"), "nodes"),
                         (dict(n_elements=2000, n_nodes=60), "n_elements")]:
        with pytest.raises(ValueError, match=word):
            timefe.periodic_response(system, **kwargs)
    with pytest.raises(TypeError, match="n_nodes"):
        timefe.periodic_response(system, n_nodes=6.0)
    with pytest.raises(TypeError, match=r"system must be a rotorlib\.periodic\.PeriodicSystem"):
        timefe.periodic_response((1.0, 2.0, 3.0))
    with pytest.raises(TypeError, match="system"):
        timefe.initial_value_response(None, q0=0.0, v0=0.0, t_end=1.0, n_elements=2)
    with pytest.raises(ValueError, match="q0 must be a vector of length 2"):
        timefe.initial_value_response(coupled(1), q0=0.0, v0=[0.0, 0.0], t_end=1.0, n_elements=2)
    with pytest.raises(ValueError, match="v0"):
        timefe.initial_value_response(system, q0=0.0, v0=[0.0, 1.0], t_end=1.0, n_elements=2)
    with pytest.raises(ValueError, match="t_end"):
        timefe.initial_value_response(system, q0=0.0, v0=0.0, t_end=-1.0, n_elements=2)
    with pytest.raises(TypeError, match="n_elements"):
        timefe.initial_value_response(system, q0=0.0, v0=0.0, t_end=1.0, n_elements=None)
    with pytest.raises(ValueError, match="nodes"):
        timefe.shape_functions([0.0], n_nodes=3, nodes="gauss")
    with pytest.raises(ValueError, match="psi"):
        timefe.shape_functions([7.0], n_nodes=3)


@pytest.mark.parametrize("n_elements", [1, 4, 120])
def test_undamped_resonance_is_refused_as_singular(n_elements):
    # q'' + 4q = cos 2ψ: the homogeneous system has the periodic solutions cos 2ψ, sin 2ψ (120 elements: sparse path)
    resonant = PeriodicSystem(1.0, 0.0, 4.0, lambda psi: np.cos(2 * psi))
    with pytest.raises(ValueError, match=r"singular or ill-conditioned.*forced at resonance"):
        timefe.periodic_response(resonant, n_elements=n_elements, n_nodes=17 if n_elements < 100 else 6)
    with pytest.raises(ValueError, match="rigid-body"):
        timefe.periodic_response(PeriodicSystem(1.0, 0.0, 0.0, 1.0), n_elements=n_elements, n_nodes=6)
    # slightly off resonance the response is large but right: exact 1/(4.41 - 4) cos 2ψ
    off = timefe.periodic_response(PeriodicSystem(1.0, 0.0, 4.41, lambda psi: np.cos(2 * psi)), n_elements=4)
    assert np.max(np.abs(off.evaluate(FINE) - np.cos(2 * FINE) / 0.41)) < 1e-9


def test_unstable_initial_value_response_that_overflows_is_refused():
    with pytest.raises(ValueError, match="t_end"):
        timefe.initial_value_response(PeriodicSystem(1.0, -2.0, 1.0), q0=1.0, v0=0.0, t_end=1000.0, n_elements=2000,
                                      n_nodes=3)


def test_time_response_is_a_frozen_record():
    r = timefe.periodic_response(scalar_system(1), n_elements=1, n_nodes=5)
    assert isinstance(r, TimeResponse)
    with pytest.raises(AttributeError):
        r.n_nodes = 3


def test_elements_too_long_for_the_motion_are_refused_or_warned():
    # q'' + 400 q = sin 20 psi (a hostile review's case): rate |s| = 20, 4 elements of degree 16 give h|s| = 31 > 1.5
    # x 16, and twice the elements change the answer by order one: refused, with the elements the rule asks for
    fast = PeriodicSystem(1.0, 0.01, 400.0, lambda p: np.sin(20 * p))
    with pytest.raises(ValueError, match="use at least 8 elements over the period"):
        timefe.periodic_response(fast)
    with warnings.catch_warnings():
        warnings.simplefilter("error", timefe.ResolutionWarning)   # resolved: no warning
        timefe.periodic_response(fast, n_elements=12)
    # a march: h|s| = 10 against degree 5 loses order one per element: refused, with the elements h|s| <= d needs
    free = PeriodicSystem(1.0, 0.0, 1.0)
    with pytest.raises(ValueError, match=r"use at least 20 elements over t_end = 100 \(n_elements\)"):
        timefe.initial_value_response(free, q0=1.0, v0=0.0, t_end=100.0, n_elements=10)
    # h|s| = 2.5: degraded, and the warning's estimate is the error (exact: cos ψ)
    with pytest.warns(timefe.ResolutionWarning, match=r"its error reaches about 0\.00[5-9]"):
        degraded = timefe.initial_value_response(free, q0=1.0, v0=0.0, t_end=25.0, n_elements=10)
    actual = np.max(np.abs(degraded.displacement[0] - np.cos(degraded.psi)))
    assert 2e-3 < actual < 2e-2
    # the estimate follows the measured error table of q'' + q = 0 over 20 elements (timefe.RESOLUTION comment):
    # 17 nodes at h|s| = d: 5.1e-3 measured; 6 nodes at 0.5 d: 1.3e-2
    for n_nodes, ratio, measured in ((17, 1.0, 5.1e-3), (6, 0.5, 1.3e-2)):
        estimate = 20 * element_error(ratio * (n_nodes - 1), reference_element(n_nodes, "lobatto"))
        assert measured / 2 < estimate < 2 * measured
    # the issue's case: q'' - q' + q = 0.5 grows like e^{ψ/2}; two elements of 50 returned the static 0.5 before
    with pytest.raises(ValueError, match="use at least 20 elements"):
        timefe.initial_value_response(PeriodicSystem(1.0, -1.0, 1.0, 0.5), q0=0.0, v0=0.0, t_end=100.0, n_elements=2)


def test_a_periodic_answer_is_judged_by_a_finer_mesh_where_the_free_motion_rule_flags_it():
    # Eq. (3.15) on one 11-node element: h|s| = 2π√3 = 10.9 > 10 flags it, and five harmonics are not followed (the
    # answer moves by ~0.6 on two elements): a warning that gives the estimated error
    with pytest.warns(timefe.ResolutionWarning, match=r"on 2 elements the response changes by 0\.6"):
        coarse = timefe.periodic_response(scalar_system(), n_elements=1, n_nodes=11)
    assert max_error(coarse) > 0.1                                      # exact: harmonic balance
    # a stiff mode driven quasi-statically (ω = 50.7, h|s| = 5 x degree): no warning, and right to 1e-12
    stiff = PeriodicSystem(1.0, 0.0, 50.7**2, lambda p: np.cos(p))
    with warnings.catch_warnings():
        warnings.simplefilter("error", timefe.ResolutionWarning)
        response = timefe.periodic_response(stiff)
    exact_stiff = np.cos(FINE) / (50.7**2 - 1.0)                        # exact: the one harmonic's amplitude
    assert np.max(np.abs(response.evaluate(FINE) - exact_stiff)) < 1e-12 * np.max(np.abs(exact_stiff))


def test_resonance_is_refused_on_every_mesh():
    # q'' + q = cos ψ has no periodic solution. On coarse meshes the elements' phase error moves the discrete
    # multiplier off 1 and the matrix looks healthy (rcond 1e-5 at 1 x 6); the Floquet multipliers decide
    resonant = PeriodicSystem(1.0, 0.0, 1.0, lambda p: np.cos(p))
    for n_elements, n_nodes in ((1, 6), (2, 6), (1, 17), (4, 17), (16, 17)):
        with pytest.raises(ValueError, match=r"no unique|singular"):
            timefe.periodic_response(resonant, n_elements=n_elements, n_nodes=n_nodes)
    with pytest.raises(ValueError, match="Floquet multiplier at 1"):
        timefe.periodic_response(resonant, n_elements=2, n_nodes=6)
    # light damping (ζ = 0.001) has a periodic solution, amplitude 1/(2ζ) = 500: answered (exact: sin ψ / 0.002)
    light = PeriodicSystem(1.0, 0.002, 1.0, lambda p: np.cos(p))
    answer = timefe.periodic_response(light)
    assert np.max(np.abs(answer.evaluate(FINE) - np.sin(FINE) / 0.002)) < 1e-8 * 500


def test_coefficients_not_periodic_with_the_period_are_refused():
    with pytest.raises(ValueError, match=r"forcing\(psi\) is not periodic with period = 1"):
        timefe.periodic_response(PeriodicSystem(1.0, 0.2, 3.0, np.sin, period=1.0))


def test_periodic_responses_share_one_factorization_and_superpose_linearly():
    """Loads add (a second method: one periodic_response of the summed forcing); the mismatch indicator
    is small where the elements resolve the motion and large where they cannot."""
    m, c, k = np.diag([1.0, 2.0]), np.array([[0.3, 0.1], [0.0, 0.2]]), np.diag([4.0, 9.0])
    sys = PeriodicSystem(m, c, k, lambda p: np.array([np.cos(p), np.sin(2 * p)]))
    extra = [lambda p: np.stack([np.sin(3 * p), np.ones_like(p)], axis=1), lambda p: np.stack([p * 0, np.cos(p)], 1)]
    own, first, second = timefe.periodic_responses(sys, extra)
    combined = timefe.superpose(own, [(2.0, first), (-0.5, second)])
    total = PeriodicSystem(m, c, k,
                           lambda p: (np.array([np.cos(p), np.sin(2 * p)]) + 2.0 * extra[0](np.array([p]))[0]
                                      - 0.5 * extra[1](np.array([p]))[0]))
    direct = timefe.periodic_response(total)
    psi = np.linspace(0.0, 2 * np.pi, 37)
    # both are the same linear solve of the same mesh: agreement to round-off (1e-12 on O(1) values)
    assert np.max(np.abs(combined.evaluate(psi) - direct.evaluate(psi))) < 1e-12
    assert np.max(np.abs(combined.velocity_at(psi) - direct.velocity_at(psi))) < 1e-12
    assert np.max(np.abs(combined.velocity_mismatch(psi))) < 1e-8
    coarse, = timefe.periodic_responses(PeriodicSystem(1.0, 0.1, 1.0, lambda p: np.cos(9 * p)),
                                           n_elements=1, n_nodes=5)
    assert np.max(np.abs(coarse.velocity_mismatch(psi))) > 0.1 * np.max(np.abs(coarse.evaluate(psi)))


def test_periodic_responses_and_superpose_refuse_by_name():
    sys = PeriodicSystem(1.0, 0.2, 4.0, lambda p: np.cos(p))
    with pytest.raises(ValueError, match=r"loads\[0\]\(psi\) must return shape"):
        timefe.periodic_responses(sys, [lambda p: np.ones(p.size)])
    with pytest.raises(ValueError, match=r"loads\[0\]\(psi\) is not periodic with period = 6\.28319"):
        timefe.periodic_responses(sys, [lambda p: p[:, None]])          # a ramp: PeriodicSystem refuses it too
    with pytest.raises(TypeError, match="loads must be a sequence"):
        timefe.periodic_responses(sys, lambda p: p)
    a, = timefe.periodic_responses(sys, n_elements=2)
    b, = timefe.periodic_responses(sys, n_elements=3)
    with pytest.raises(ValueError, match=r"terms\[0\] is on another mesh"):
        timefe.superpose(a, [(1.0, b)])
    with pytest.raises(TypeError, match=r"terms\[0\] must be a \(coefficient, TimeResponse\) pair"):
        timefe.superpose(a, [b])


def test_periodic_responses_honour_the_node_placement():
    # nodes="equispaced" reached the solve as given (it was once replaced by a (n_nodes, nodes) pair)
    system = PeriodicSystem(1.0, 0.2, 4.0, lambda p: np.cos(p))
    (equi,) = timefe.periodic_responses(system, n_elements=2, n_nodes=7, nodes="equispaced")
    single = timefe.periodic_response(system, n_elements=2, n_nodes=7, nodes="equispaced")
    assert equi.nodes == "equispaced"
    np.testing.assert_allclose(equi.psi, single.psi, rtol=0, atol=1e-15)
    np.testing.assert_allclose(equi.displacement, single.displacement, rtol=0, atol=1e-13)
