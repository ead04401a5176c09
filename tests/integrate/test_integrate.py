r"""rotorlib.integrate: fixed-step RK4 (book Section 3.9, Eqs. 3.60-3.63, Fig. 3.5).

References used below:
- exact: the closed-form solution of u'' + 2u' + 3u = Σ_{n=1}^{N} (sin nψ + cos nψ), u(0) = u'(0) = 0, derived
  here: the particular part by harmonic balance, the homogeneous part e^{-ψ}(A cos √2ψ + B sin √2ψ) from the roots
  s = -1 ± i√2 of s² + 2s + 3 = 0, A and B from the initial conditions;
- scipy: ``scipy.integrate.solve_ivp`` with DOP853 at rtol 1e-12, atol 1e-14 (a second, adaptive method).
"""

from fractions import Fraction

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from rotorlib.integrate import MAX_STEPS, rk4, rk4_system
from rotorlib.periodic import PeriodicSystem

SQRT2 = np.sqrt(2.0)


def harmonic_balance(n):
    """(a_n, b_n) of u_p = a sin nψ + b cos nψ for u'' + 2u' + 3u = sin nψ + cos nψ, as exact fractions.

    sin: (3 - n²) a - 2n b = 1;  cos: 2n a + (3 - n²) b = 1.
    """
    c, d = Fraction(3 - n * n), Fraction(2 * n)
    det = c * c + d * d
    return (c + d) / det, (c - d) / det


def exact(psi, n_harmonics):
    """u, u', and the periodic parts u_p, u_p', and the transient amplitude sqrt(A² + B²) (see the module doc)."""
    coeffs = [(n, *map(float, harmonic_balance(n))) for n in range(1, n_harmonics + 1)]
    up = sum(a * np.sin(n * psi) + b * np.cos(n * psi) for n, a, b in coeffs)
    vp = sum(n * (a * np.cos(n * psi) - b * np.sin(n * psi)) for n, a, b in coeffs)
    big_a = -sum(b for _, _, b in coeffs)                          # u(0) = 0
    big_b = (big_a - sum(n * a for n, a, _ in coeffs)) / SQRT2     # u'(0) = -A + √2 B + u_p'(0) = 0
    decay, c, s = np.exp(-psi), np.cos(SQRT2 * psi), np.sin(SQRT2 * psi)
    uh = decay * (big_a * c + big_b * s)
    vh = decay * ((-big_a + SQRT2 * big_b) * c - (big_b + SQRT2 * big_a) * s)
    return up + uh, vp + vh, up, vp, float(np.hypot(big_a, big_b))


def scalar_example(n_harmonics):
    """Eq. (3.15) (N = 5) as y' = fun(ψ, y), y = (u, v): u' = v, v' = f(ψ) - 2v - 3u (Eqs. 3.62-3.63)."""
    n = np.arange(1, n_harmonics + 1)

    def fun(psi, y):
        return np.array([y[1], np.sum(np.sin(n * psi) + np.cos(n * psi)) - 2.0 * y[1] - 3.0 * y[0]])

    return fun


def test_the_exact_solution_is_one():
    # guards the oracle: harmonic-balance coefficients against the book's fractions (signs re-derived: the OCR
    # lost them), the ODE residual and the initial conditions of the closed form
    book = {1: (Fraction(1, 2), 0), 2: (Fraction(3, 17), Fraction(-5, 17)), 3: (0, Fraction(-1, 6)),
            4: (Fraction(-5, 233), Fraction(-21, 233)), 5: (Fraction(-3, 146), Fraction(-4, 73))}
    for n, ab in book.items():
        assert harmonic_balance(n) == ab
    psi = np.linspace(0.0, 8.0, 2001)
    u, v, *_ = exact(psi, 5)
    assert u[0] == pytest.approx(0.0, abs=1e-15) and v[0] == pytest.approx(0.0, abs=1e-15)
    # residual by finite differences of v (central, O(dψ²) ~ 1e-5): u' = v and v' + 2v + 3u = f
    dpsi = psi[1] - psi[0]
    dv = np.gradient(v, dpsi, edge_order=2)
    du = np.gradient(u, dpsi, edge_order=2)
    force = sum(np.sin(n * psi) + np.cos(n * psi) for n in range(1, 6))
    assert np.max(np.abs(du - v)) < 1e-4 and np.max(np.abs(dv + 2 * v + 3 * u - force)) < 1e-3


def test_book_step_pi_over_32_fig_3_5():
    # Fig. 3.5: Eq. (3.15) (five harmonics) from rest with step π/32 over two revolutions, against exact
    out = rk4(scalar_example(5), (0.0, 4 * np.pi), [0.0, 0.0], step=np.pi / 32)
    assert out.t.shape == (129,) and out.y.shape == (2, 129) and out.nfev == 4 * 128
    u, v, *_ = exact(out.t, 5)
    err_u, err_v = np.max(np.abs(out.y[0] - u)), np.max(np.abs(out.y[1] - v))
    # measured 1.68e-5 and 3.99e-5 (exact: closed form); the response itself is of order 0.5
    assert 1e-5 < err_u < 2.5e-5 and 2e-5 < err_v < 6e-5


def test_fourth_order_convergence():
    # slope of log(max error) against log(step) over four halvings, π/32 ... π/512 (exact: closed form)
    steps = np.pi / np.array([32, 64, 128, 256, 512])
    errors = []
    for h in steps:
        out = rk4(scalar_example(5), (0.0, 4 * np.pi), [0.0, 0.0], step=h)
        u, v, *_ = exact(out.t, 5)
        errors.append(max(np.max(np.abs(out.y[0] - u)), np.max(np.abs(out.y[1] - v))))
    slope = np.polyfit(np.log(steps), np.log(errors), 1)[0]
    assert slope == pytest.approx(4.0, abs=0.15)     # measured 4.03
    assert errors[-1] < 1e-9


def test_nonlinear_pendulum_against_solve_ivp():
    # θ'' = -sin θ from θ = 1 rad (period 6.6 % longer than the linear one), 20 time units; the reference is
    # scipy's DOP853 at rtol 1e-12 at the same times (its dense output is less accurate than its steps)
    def fun(t, y):
        return np.array([y[1], -np.sin(y[0])])

    t_end, errors = 20.0, []
    for h in (0.02, 0.01):
        out = rk4(fun, (0.0, t_end), [1.0, 0.0], step=h)
        ref = solve_ivp(fun, (0.0, t_end), [1.0, 0.0], method="DOP853", rtol=1e-12, atol=1e-14, t_eval=out.t)
        errors.append(np.max(np.abs(out.y - ref.y)))
    assert errors[0] < 3e-8                            # measured 1.58e-8
    assert errors[0] / errors[1] == pytest.approx(16.0, abs=1.0)   # measured 15.8
    # (from 2.5 rad, near the separatrix, the halving ratio is still 12 at h = 0.01: not yet asymptotic)


def test_layout_matches_solve_ivp():
    # a number y0 gives one row, as in solve_ivp; the times start at t0 and end exactly at t_end
    out = rk4(lambda t, y: -y, (1.0, 2.0), 3.0, step=0.25)
    ref = solve_ivp(lambda t, y: -y, (1.0, 2.0), [3.0], t_eval=out.t, rtol=1e-12, atol=1e-14)
    assert out.y.shape == ref.y.shape == (1, 5)
    assert out.y == pytest.approx(ref.y, rel=1e-4)     # RK4 at h = 0.25 on y' = -y: 3e-5 relative per unit time
    assert out.t[0] == 1.0 and out.t[-1] == 2.0


def test_last_step_is_shortened_to_land_on_t_end():
    # 1.0 / 0.3: three whole steps and one of 0.1; exact: e^{-t}, the short step is an RK4 step of its own
    out = rk4(lambda t, y: -y, (0.0, 1.0), 1.0, step=0.3)
    assert out.n_steps == 4 and out.last_step == pytest.approx(0.1)
    assert out.t == pytest.approx([0.0, 0.3, 0.6, 0.9, 1.0], abs=1e-15) and out.t[-1] == 1.0
    g = lambda h: 1 - h + h**2 / 2 - h**3 / 6 + h**4 / 24   # noqa: E731  (RK4's amplification on y' = -y)
    assert out.y[0, -1] == pytest.approx(g(0.3) ** 3 * g(0.1), rel=1e-14)
    # a whole number of steps up to round-off takes no sliver step
    whole = rk4(lambda t, y: -y, (0.0, 2 * np.pi), 1.0, step=2 * np.pi / 7)
    assert whole.n_steps == 7 and whole.last_step == pytest.approx(2 * np.pi / 7, rel=1e-12)


def test_save_every_keeps_every_kth_step_and_the_last():
    full = rk4(scalar_example(1), (0.0, 10.0), [0.0, 0.0], step=0.1)
    thin = rk4(scalar_example(1), (0.0, 10.0), [0.0, 0.0], step=0.1, save_every=30)
    assert thin.t == pytest.approx(full.t[[0, 30, 60, 90, 100]], abs=1e-12)
    assert thin.y == pytest.approx(full.y[:, [0, 30, 60, 90, 100]], abs=0.0)


def test_marching_to_the_periodic_steady_state():
    # Eq. (3.15) from rest: the transient is e^{-ψ}(A cos √2ψ + B sin √2ψ) (ζω_n = 1), so the deviation of (u, u')
    # from the periodic solution is at most √3 C e^{-ψ}, C = sqrt(A² + B²) (|s| = √3 multiplies C for u').
    # It is below 1e-8 over a whole revolution k once √3 C e^{-2πk} < 1e-8: a bound on k from the decay rate.
    out = rk4(scalar_example(5), (0.0, 6 * 2 * np.pi), [0.0, 0.0], step=np.pi / 512)   # RK4 error ~3e-10
    *_, up, vp, c = exact(out.t, 5)
    bound = int(np.ceil(np.log(np.sqrt(3) * c / 1e-8) / (2 * np.pi)))
    deviation = np.maximum(np.abs(out.y[0] - up), np.abs(out.y[1] - vp))
    per_rev = [np.max(deviation[(out.t >= 2 * np.pi * k) & (out.t <= 2 * np.pi * (k + 1))]) for k in range(6)]
    first = next(k for k, d in enumerate(per_rev) if d < 1e-8)
    u, v, up, vp, _ = exact(out.t, 5)   # the exact transient, for the same count
    exact_dev = np.maximum(np.abs(u - up), np.abs(v - vp))
    exact_first = next(k for k in range(6)
                       if np.max(exact_dev[(out.t >= 2 * np.pi * k) & (out.t <= 2 * np.pi * (k + 1))]) < 1e-8)
    assert first == exact_first == 3 and first <= bound == 3
    # one revolution multiplies the transient by e^{-2π} = 1.87e-3 (while it is well above RK4's error)
    assert per_rev[2] / per_rev[1] == pytest.approx(np.exp(-2 * np.pi), rel=0.35)   # measured 1.39e-3
    # with the book's step π/32 the march never gets there: from revolution 3 on it stalls at RK4's own
    # steady-state error, 4.0e-5 (measured; the π/32 error of the test above), whatever the number of revolutions
    book = rk4(scalar_example(5), (0.0, 6 * 2 * np.pi), [0.0, 0.0], step=np.pi / 32)
    *_, up, vp, _ = exact(book.t, 5)
    stall = np.maximum(np.abs(book.y[0] - up), np.abs(book.y[1] - vp))[book.t >= 6 * np.pi]
    assert 3e-5 < np.max(stall) < 5e-5


# ---- rk4_system --------------------------------------------------------------------------------------------

def _two_dof():
    mass = np.array([[3.0, 0.5], [0.5, 4.0]])
    return PeriodicSystem(mass, lambda p: np.array([[0.4, 0.1], [0.0, 0.3]]) * (1 + 0.5 * np.sin(p)),
                          lambda p: np.array([[5.0, -1.0], [-1.0, 9.0]]) + np.cos(p) * np.eye(2),
                          lambda p: np.array([np.sin(p), np.cos(2 * p)]))


def test_rk4_system_against_solve_ivp_on_a_periodic_coefficient_system():
    # first-order form solved independently here with numpy's inverse-free solve; scipy DOP853 rtol 1e-12
    system = _two_dof()
    mass = system.at(0.0).mass

    def rhs(p, x):
        _, c, k, f = system.at(p)
        return np.concatenate([x[2:], np.linalg.solve(mass, f - c @ x[2:] - k @ x[:2])])

    q0, v0, t_end = np.array([0.1, -0.2]), np.array([0.0, 0.3]), 4 * np.pi

    def error(out):
        ref = solve_ivp(rhs, (0.0, t_end), np.concatenate([q0, v0]), method="DOP853", rtol=1e-12, atol=1e-14,
                        t_eval=out.t)
        return np.max(np.abs(out.y - ref.y))

    cached = rk4_system(system, q0=q0, v0=v0, t_end=t_end, step=np.pi / 64)   # divides the period: cached path
    direct = rk4_system(system, q0=q0, v0=v0, t_end=t_end, step=np.pi / 63.7)  # does not: direct evaluation
    finer = rk4_system(system, q0=q0, v0=v0, t_end=t_end, step=np.pi / 128)
    assert cached.y.shape == (4, 257) and direct.t[-1] == t_end
    assert error(cached) < 3e-6 and error(direct) < 3e-6                # measured 2.15e-6 and 2.19e-6
    assert error(cached) / error(finer) == pytest.approx(16.0, rel=0.05)  # measured 16.0
    # the cached path is the same scheme as rk4 on the first-order function: identical to round-off
    generic = rk4(rhs, (0.0, t_end), np.concatenate([q0, v0]), step=np.pi / 64)
    assert cached.y == pytest.approx(generic.y, abs=1e-13)


def test_rk4_system_one_dof_reaches_the_book_steady_state():
    # u'' + 2u' + 3u = sin ψ + cos ψ (Eq. 3.49 with one harmonic): steady state sin(ψ)/2 (exact: harmonic balance)
    system = PeriodicSystem(1.0, 2.0, 3.0, lambda p: np.sin(p) + np.cos(p))
    out = rk4_system(system, q0=0.0, v0=0.0, t_end=10 * np.pi, step=np.pi / 64, save_every=16)
    u, v, *_ = exact(out.t, 1)
    assert np.max(np.abs(out.y[0] - u)) < 2.5e-7 and np.max(np.abs(out.y[1] - v)) < 3.5e-7   # 1.8e-7, 2.6e-7
    same = rk4(scalar_example(1), (0.0, 10 * np.pi), [0.0, 0.0], step=np.pi / 64, save_every=16)
    assert out.y == pytest.approx(same.y, abs=1e-14) and out.t == pytest.approx(same.t, abs=1e-14)


# ---- bad input ----------------------------------------------------------------------------------------------

def _decay(t, y):
    return -y


@pytest.mark.parametrize(("kwargs", "error", "words"), [
    (dict(fun="f"), TypeError, "fun must be callable"),
    (dict(fun=lambda t, y: np.zeros(3)), ValueError, "fun(t, y) returned shape (3,), expected (2,)"),
    (dict(fun=lambda t, y: "x"), TypeError, "fun(t, y) must return real numbers"),
    (dict(fun=lambda t, y: np.array([1.0, np.nan])), ValueError, "fun(t, y) returned a non-finite value at t = 0.0"),
    (dict(fun=lambda t, y: y * (1 + 0j)), TypeError, "fun(t, y)"),
    (dict(t_span=(1.0, 0.0)), ValueError, "t_end > t0"),
    (dict(t_span=(0.0, 0.0)), ValueError, "t_end > t0"),
    (dict(t_span=(0.0,)), ValueError, "t_span must be a pair"),
    (dict(t_span=(0.0, np.inf)), ValueError, "t_span"),
    (dict(t_span=(0.0, 1e7)), ValueError, f"ask for 100000000 steps, more than MAX_STEPS = {MAX_STEPS}"),
    (dict(t_span=(0.0, 1e300)), ValueError, "floating-point resolution of the times in t_span"),
    (dict(t_span=(1e10, 1e10 + 1), step=1e-3), ValueError, "floating-point resolution"),
    (dict(step=0.0), ValueError, "step must be positive"),
    (dict(step=-0.1), ValueError, "step must be positive"),
    (dict(step=2.0), ValueError, "step must not exceed the span"),
    (dict(step="0.1"), TypeError, "step"),
    (dict(step=1e-8), ValueError, "more than MAX_STEPS = 10000000"),
    (dict(y0=[[1.0, 2.0]]), ValueError, "y0 must be a number or a non-empty 1-D array"),
    (dict(y0=[]), ValueError, "y0 must be a number or a non-empty 1-D array"),
    (dict(y0=[1.0, np.nan]), ValueError, "y0 must be finite"),
    (dict(save_every=0), ValueError, "save_every"),
    (dict(save_every=1.5), TypeError, "save_every"),
])
def test_bad_input_is_named(kwargs, error, words):
    args = {**dict(fun=_decay, t_span=(0.0, 1.0), y0=[1.0, 2.0], step=0.1), **kwargs}
    with pytest.raises(error) as info:
        rk4(args.pop("fun"), args.pop("t_span"), args.pop("y0"), **args)
    assert words in str(info.value)


def test_blow_up_is_an_error_naming_the_time():
    # y' = y², y(0) = 1: y = 1/(1 - t); the RK4 solution steps past t = 1 and leaves the float range at 1.002
    with pytest.raises(ValueError, match=r"non-finite value at t = 1\.00\d* \(stage \d of step 100\d\)") as info:
        rk4(lambda t, y: y * y, (0.0, 2.0), 1.0, step=1e-3)
    assert "step" in str(info.value)
    unstable = PeriodicSystem(1.0, -1.0, 1.0)   # negative damping: grows like e^{ψ/2}
    with pytest.raises(ValueError, match=r"blew up .* at psi = \d"):
        rk4_system(unstable, q0=1.0, v0=0.0, t_end=1500.0, step=0.5)
    with pytest.raises(ValueError, match="blew up"):   # RK4's stability limit: |λh| ≤ 2.8 on the imaginary axis
        rk4_system(PeriodicSystem(1.0, 0.0, 100.0), q0=1.0, v0=0.0, t_end=2000.0, step=0.5)


@pytest.mark.parametrize(("kwargs", "error", "words"), [
    (dict(system="x"), TypeError, "system must be a rotorlib.periodic.PeriodicSystem"),
    (dict(q0=[0.0]), ValueError, "q0 must have one entry per degree of freedom (2), got shape (1,)"),
    (dict(v0=np.zeros((2, 2))), ValueError, "v0 must have one entry per degree of freedom"),
    (dict(v0=[0.0, np.inf]), ValueError, "v0 must be finite"),
    (dict(t_end=0.0), ValueError, "t_end must be positive"),
    (dict(t_end=1e300), ValueError, "t_end and step ask for"),
    (dict(step=0.0), ValueError, "step must be positive and at most t_end"),
    (dict(step=20.0), ValueError, "step must be positive and at most t_end"),
    (dict(save_every=-1), ValueError, "save_every"),
])
def test_rk4_system_bad_input_is_named(kwargs, error, words):
    args = {**dict(system=_two_dof(), q0=[0.0, 0.0], v0=[0.0, 0.0], t_end=10.0, step=0.1), **kwargs}
    with pytest.raises(error) as info:
        rk4_system(args.pop("system"), **args)
    assert words in str(info.value)


def test_a_fun_that_reuses_its_output_buffer_is_safe():
    # a hostile review's case: fun writes dy/dt into one buffer and returns it at every call; the stages must not
    # alias it (exact: y' = -y from 1 gives e^-1)
    buf = np.zeros(1)

    def fun(t, y):
        buf[0] = -y[0]
        return buf

    out = rk4(fun, (0.0, 1.0), 1.0, step=0.1)
    assert out.y[0, -1] == pytest.approx(np.exp(-1.0), rel=1e-6)   # RK4 error at h = 0.1: ~3e-7


def test_rk4_result_plot_draws_each_component_against_t():
    from matplotlib.figure import Figure

    result = rk4(lambda t, y: np.array([y[1], -y[0]]), (0.0, 2.0), np.array([1.0, 0.0]), step=0.1)
    ax = result.plot(Figure().add_subplot(), labels=["q", "q'"])
    lines = [line for line in ax.get_lines() if not line.get_label().startswith("_")]
    assert [line.get_label() for line in lines] == ["q", "q'"]
    assert np.array_equal(lines[1].get_ydata(), result.y[1]) and np.array_equal(lines[0].get_xdata(), result.t)
    for bad in (["q"], ["q", "q"]):        # too few; repeated (a legend keyed by label would drop a curve)
        with pytest.raises(ValueError, match="labels must be 2 different strings"):
            result.plot(labels=bad)
