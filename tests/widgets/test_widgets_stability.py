"""The stability explorers (Chapter 4 pages): their titles against independent solve_ivp monodromies."""

import re

import numpy as np
import pytest
import scipy.integrate
from matplotlib.figure import Figure

import rotorlib as rl


def _monodromy(rhs, period):
    """Φ(T, 0) of x' = rhs(t, x) for a 2-state system, one DOP853 solve per column (rtol 1e-12)."""
    columns = []
    for x0 in np.eye(2):
        sol = scipy.integrate.solve_ivp(rhs, (0.0, period), x0, method="DOP853", rtol=1e-12, atol=1e-14)
        columns.append(sol.y[:, -1])
    return np.array(columns).T


def _number(title, label):
    return float(re.search(label + r"\s*([-+0-9.e]+)", title).group(1))


@pytest.mark.parametrize(("mu", "gamma", "nu"), [(0.3, 8.0, 1.0), (0.8, 6.0, 1.1), (2.0, 8.0, 1.0)])
def test_flap_title_gives_the_largest_multiplier_of_an_independent_monodromy(mu, gamma, nu):
    fig = Figure()
    rl.widgets.flap_stability_explorer(fig, lock_number=gamma, advance_ratio=mu, flap_frequency=nu)
    title = fig._suptitle.get_text()

    def rhs(psi, x):     # β'' + γ(1/8 + μ sin ψ/6) β' + (ν² + γμ cos ψ (1/6 + μ sin ψ/4)) β = 0, written out here
        s, c = np.sin(psi), np.cos(psi)
        return [x[1], -gamma * (1 / 8 + mu * s / 6) * x[1] - (nu**2 + gamma * mu * c * (1 / 6 + mu * s / 4)) * x[0]]

    largest = np.max(np.abs(np.linalg.eigvals(_monodromy(rhs, 2 * np.pi))))
    assert _number(title, r"\|Λ\| =") == pytest.approx(largest, rel=1e-3, abs=1e-4)
    assert ("not stable" in title) == (largest >= 1.0)


@pytest.mark.parametrize(("mu", "gamma"), [(0.0, 8.0), (0.6, 8.0), (1.6, 12.0)])
def test_flap_exponent_panel_draws_ln_of_independent_multipliers_and_the_folded_hover_roots(mu, gamma):
    fig = Figure()
    ax, _ = rl.widgets.flap_stability_explorer(fig, lock_number=gamma, advance_ratio=mu)

    def rhs(psi, x):
        s, c = np.sin(psi), np.cos(psi)
        return [x[1], -gamma * (1 / 8 + mu * s / 6) * x[1] - (1.0 + gamma * mu * c * (1 / 6 + mu * s / 4)) * x[0]]

    exact = np.log(np.linalg.eigvals(_monodromy(rhs, 2 * np.pi)).astype(complex)) / (2 * np.pi)
    crosses = next(line for line in ax.lines if line.get_marker() == "x")
    lo, hi = ax.get_xlim()
    margin = 0.03 * (hi - lo)
    drawn = np.sort_complex(crosses.get_xdata() + 1j * crosses.get_ydata())
    expected = np.sort_complex(np.clip(exact.real, lo + margin, hi - margin) + 1j * exact.imag)
    np.testing.assert_allclose(drawn, expected, atol=1e-6)
    circles = next(line for line in ax.lines if line.get_marker() == "o")
    w = np.sqrt(1.0 - (gamma / 16) ** 2)                 # hover roots -γ/16 ± i√(1 - (γ/16)²), |Im| < 1/2 once folded
    hover = np.sort_complex(circles.get_xdata() + 1j * circles.get_ydata())
    folded = np.sort_complex(np.array([-gamma / 16 + 1j * (w - 1), -gamma / 16 - 1j * (w - 1)]))
    np.testing.assert_allclose(hover, folded, atol=1e-12)
    if mu == 0.0:                                       # hover: the exponents are the hover roots
        np.testing.assert_allclose(drawn, folded, atol=1e-6)


def test_off_scale_multipliers_pinned_together_share_one_label():
    fig = Figure()
    _, ax = rl.widgets.transition_matrix_explorer(fig, n_steps=16, q=1.0, a=1.0)
    labels = [t.get_text() for t in ax.texts]
    assert len(labels) == 1 and labels[0].startswith("pieces |Λ| = ") and "accurate 4.16" in labels[0]


def test_mathieu_multiplier_view_is_fixed_and_the_response_symlog():
    for a, q in ((2.5, 1.0), (1.0, 5.0)):
        ax_m, ax_r = rl.widgets.mathieu_explorer(Figure(), a=a, q=q)
        assert ax_m.get_xlim() == (-3.0, 3.0) and ax_m.get_ylim() == (-3.0, 3.0)
        assert ax_r.get_yscale() == "symlog"


@pytest.mark.parametrize(("a", "q"), [(2.0, 1.0), (1.0, 1.0), (-2.0, 6.0), (8.0, 3.0)])
def test_mathieu_title_gives_the_trace_and_the_verdict_of_an_independent_monodromy(a, q):
    fig = Figure()
    rl.widgets.mathieu_explorer(fig, a=a, q=q)
    title = fig._suptitle.get_text()
    trace = np.trace(_monodromy(lambda t, x: [x[1], -(a - 2 * q * np.cos(2 * t)) * x[0]], np.pi))
    assert _number(title, "tr Φ =") == pytest.approx(trace, rel=1e-3)
    assert ("unstable" in title) == (abs(trace) > 2.0)


def test_mathieu_response_is_the_solution_from_one_zero():
    fig = Figure()
    _, ax = rl.widgets.mathieu_explorer(fig, a=0.25, q=0.0)        # y = cos(t/2)
    t, y = max((line.get_data() for line in ax.lines), key=lambda d: np.size(d[0]))
    assert np.max(np.abs(y - np.cos(t / 2))) < 1e-8


def test_transition_matrix_error_falls_as_the_square_of_the_pieces():
    errors = []
    for k in (16, 32):
        fig = Figure()
        rl.widgets.transition_matrix_explorer(fig, n_steps=k, q=1.0, a=1.0)
        errors.append(_number(fig._suptitle.get_text(), "error"))
    assert errors[0] / errors[1] == pytest.approx(4.0, rel=0.05)


def test_transition_matrix_staircase_holds_the_piece_averages():
    fig = Figure()
    ax, _ = rl.widgets.transition_matrix_explorer(fig, n_steps=4, q=2.0, a=3.0)
    stairs = next(p for p in ax.patches if hasattr(p, "get_data"))
    values, edges = stairs.get_data()[:2]
    e0, e1 = edges[:-1], edges[1:]
    exact = -3.0 + 4.0 * (np.sin(2 * e1) - np.sin(2 * e0)) / (2 * (e1 - e0))   # exact mean of the entry
    np.testing.assert_allclose(values, exact, atol=2e-2)   # 2-point Gauss vs exact mean: O(h⁴ q) ≈ 1e-2


@pytest.mark.parametrize(("func", "kwargs", "name"), [
    (rl.widgets.transition_matrix_explorer, dict(n_steps=0), "n_steps"),
    (rl.widgets.transition_matrix_explorer, dict(n_steps=8.0), "n_steps"),
    (rl.widgets.transition_matrix_explorer, dict(n_steps=8, q=-1.0), "q"),
    (rl.widgets.mathieu_explorer, dict(a=np.nan, q=1.0), "a"),
    (rl.widgets.mathieu_explorer, dict(a=1.0, q=100.0), "q"),
    (rl.widgets.flap_stability_explorer, dict(lock_number=-1.0, advance_ratio=0.3), "lock_number"),
    (rl.widgets.flap_stability_explorer, dict(lock_number=8.0, advance_ratio=3.5), "advance_ratio"),
    (rl.widgets.flap_stability_explorer, dict(lock_number=8.0, advance_ratio=0.3, flap_frequency=0.0),
     "flap_frequency"),
])
def test_bad_arguments_are_refused_by_name(func, kwargs, name):
    with pytest.raises((TypeError, ValueError), match=name):
        func(Figure(), **kwargs)


def test_frames_refuse_mismatched_data_by_name():
    with pytest.raises(ValueError, match="edges"):
        rl.plotting.transition_matrix_frame(Figure(), [0, 1], [0, 1], [0, 1], [1.0, 2.0], [1j], [1j])
    with pytest.raises(TypeError, match="multipliers"):
        rl.plotting.floquet_response_frame(Figure(), "x", [0, 1], [0, 1], period=1.0)
    with pytest.raises(ValueError, match="period"):
        rl.plotting.floquet_response_frame(Figure(), [1j], [0, 1], [0, 1], period=0.0)
    with pytest.raises(ValueError, match="yscale"):
        rl.plotting.floquet_response_frame(Figure(), [1j], [0, 1], [0, 1], period=1.0, yscale="log")
    with pytest.raises(ValueError, match="xlim"):
        rl.plotting.frames.floquet_exponent_frame(Figure(), [1j], [0, 1], [0, 1], period=1.0, xlim=(1.0, 0.0))
