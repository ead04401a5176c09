"""rotorlib.vibration against independent references.

References: the ODE itself, integrated by scipy's DOP853 (8th-order
Dormand-Prince, Hairer, Norsett & Wanner 1993) at rtol 1e-12, which is good to
~1e-11 of the response scale on these short horizons; closed forms (Rao 2004,
Ch. 2-3); Brent's method for the resonance peak.
"""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.integrate import solve_ivp
from scipy.optimize import minimize_scalar

from rotorlib import vibration as vib

WN = 3.0
T = np.linspace(0.0, 6.0, 601)


def ode_reference(t, wn, zeta, x0, v0, xs=0.0, w=0.0):
    """x'' + 2 zeta wn x' + wn^2 x = wn^2 xs sin(w t) integrated numerically."""

    def rhs(tt, y):
        return [y[1], -2 * zeta * wn * y[1] - wn**2 * y[0] + wn**2 * xs * np.sin(w * tt)]

    sol = solve_ivp(rhs, (t[0], t[-1]), [x0, v0], t_eval=t, method="DOP853", rtol=1e-12, atol=1e-14)
    assert sol.success
    return sol.y[0]


@pytest.mark.parametrize("zeta", [0.0, 0.05, 0.5, 1 - 1e-7, 1.0, 1 + 1e-7, 2.0, 10.0])
def test_free_response_matches_ode(zeta):
    x0, v0 = 0.7, -1.3
    x = vib.free_response(T, natural_frequency=WN, damping_ratio=zeta, x0=x0, v0=v0)
    ref = ode_reference(T, WN, zeta, x0, v0)
    assert np.max(np.abs(x - ref)) < 1e-9 * max(abs(x0), abs(v0) / WN)


@pytest.mark.parametrize("zeta", [0.0, 0.3, 1.0, 4.0])
def test_free_response_initial_conditions(zeta):
    x0, v0, h = 0.4, 2.5, 1e-5
    x = vib.free_response([0.0, h, 2 * h], natural_frequency=WN, damping_ratio=zeta, x0=x0, v0=v0)
    assert x[0] == pytest.approx(x0, abs=1e-15)
    # one-sided second-order difference: error ~ h^2 |x'''| ~ 1e-9
    assert (-3 * x[0] + 4 * x[1] - x[2]) / (2 * h) == pytest.approx(v0, abs=1e-7)


def test_free_response_is_smooth_through_critical_damping():
    # x depends analytically on zeta (through zeta^2 - 1), so a step of 1e-9
    # must change x by O(1e-9), never by round-off amplified by 1/sqrt(|1-zeta^2|)
    at = vib.free_response(T, natural_frequency=WN, damping_ratio=1.0, x0=1.0, v0=1.0)
    for eps in (1e-9, 1e-12, 1e-15):
        for zeta in (1 - eps, 1 + eps):
            x = vib.free_response(T, natural_frequency=WN, damping_ratio=zeta, x0=1.0, v0=1.0)
            assert np.max(np.abs(x - at)) < 10 * eps + 1e-14


def test_free_response_overdamped_long_time_has_no_overflow():
    x = vib.free_response([0.0, 1e3, 1e6], natural_frequency=50.0, damping_ratio=30.0, x0=1.0)
    assert np.all(np.isfinite(x)) and x[-1] == 0.0


def test_free_response_shape_follows_t():
    t = np.linspace(0, 1, 12).reshape(3, 4)
    assert vib.free_response(t, natural_frequency=1.0, x0=1.0).shape == (3, 4)
    assert vib.free_response(0.5, natural_frequency=1.0, x0=1.0).shape == ()


@pytest.mark.parametrize("zeta", [0.0, 0.02, 0.3, 1.0, 1.7])
@pytest.mark.parametrize("beta", [0.0, 0.4, 1.0, 1.0 + 1e-6, 2.3])
def test_forced_response_matches_ode(zeta, beta):
    k, p0, x0, v0 = 2.0, 3.0, 0.2, -0.5
    x = vib.forced_response(T, natural_frequency=WN, stiffness=k, force_amplitude=p0,
                            forcing_frequency=beta * WN, damping_ratio=zeta, x0=x0, v0=v0)
    ref = ode_reference(T, WN, zeta, x0, v0, xs=p0 / k, w=beta * WN)
    assert np.max(np.abs(x - ref)) < 1e-9 * np.max(np.abs(ref))


def test_undamped_resonance_is_the_limiting_form():
    # exact: x = (x_s / 2)(sin wn t - wn t cos wn t) from rest (Rao 2004, Sec. 3.3)
    x = vib.forced_response(T, natural_frequency=WN, stiffness=4.0, force_amplitude=2.0, forcing_frequency=WN)
    exact = 0.25 * (np.sin(WN * T) - WN * T * np.cos(WN * T))
    assert np.max(np.abs(x - exact)) < 1e-14 * np.max(np.abs(exact)) * 10
    assert np.all(np.isfinite(x))


def test_undamped_near_resonance_is_smooth():
    at = vib.forced_response(T, natural_frequency=WN, stiffness=1.0, force_amplitude=1.0, forcing_frequency=WN)
    diffs = [np.max(np.abs(vib.forced_response(T, natural_frequency=WN, stiffness=1.0, force_amplitude=1.0,
                                                 forcing_frequency=WN * (1 + e)) - at)) for e in (1e-6, 1e-8)]
    assert diffs[0] / diffs[1] == pytest.approx(100.0, rel=1e-3)


def test_steady_state_amplitude_and_phase_match_the_ode():
    # long after the transient the ODE itself (DOP853, rtol 1e-12) must settle on x_s D sin(wt - phi)
    zeta, beta = 0.25, 1.4
    t = np.linspace(0.0, 45.0, 4501)  # e^{-zeta wn t} = e^{-33.75} ~ 2e-15 at the end
    ref = ode_reference(t, WN, zeta, 0.0, 0.0, xs=1.0, w=beta * WN)
    d = vib.amplification_factor(beta, damping_ratio=zeta)
    phi = vib.phase_angle(beta, damping_ratio=zeta)
    late = t > 42.0
    assert np.max(np.abs(ref[late] - d * np.sin(beta * WN * t[late] - phi))) < 1e-9


def test_amplification_factor_closed_form_values():
    # exact values of Eq. (1.21)
    assert vib.amplification_factor(0.0, damping_ratio=0.3) == 1.0
    assert vib.amplification_factor(1.0, damping_ratio=0.1) == pytest.approx(5.0, rel=1e-15)
    assert vib.amplification_factor(2.0, damping_ratio=0.0) == pytest.approx(1 / 3, rel=1e-15)
    assert vib.amplification_factor(1.0, damping_ratio=0.0) == np.inf


def test_phase_angle_limits():
    assert vib.phase_angle(0.5, damping_ratio=0.0) == 0.0
    assert vib.phase_angle(1.5, damping_ratio=0.0) == pytest.approx(np.pi)
    assert vib.phase_angle(1.0, damping_ratio=0.0) == pytest.approx(np.pi / 2)
    assert vib.phase_angle(1.0, damping_ratio=0.37) == pytest.approx(np.pi / 2, abs=1e-15)


def test_broadcasting():
    beta = np.linspace(0, 3, 7)
    zeta = np.array([[0.1], [0.5]])
    assert vib.amplification_factor(beta, damping_ratio=zeta).shape == (2, 7)
    assert vib.phase_angle(beta, damping_ratio=zeta).shape == (2, 7)
    assert isinstance(vib.amplification_factor(0.5, damping_ratio=0.1), float)


@settings(max_examples=200, deadline=None)
@given(beta=st.floats(0.0, 50.0), zeta=st.floats(1e-3, 5.0))
def test_amplitude_and_phase_are_the_transfer_function(beta, zeta):
    # independent route (complex arithmetic): x_p = Im(H e^{i w t}) x_s with H = 1/(1 - beta^2 + 2 i zeta beta),
    # so D = |H| and phi = -arg H (Rao 2004, Sec. 3.4); both to a few ulps of complex division
    h = 1.0 / complex(1.0 - beta * beta, 2.0 * zeta * beta)
    d, phi = vib.amplification_factor(beta, damping_ratio=zeta), vib.phase_angle(beta, damping_ratio=zeta)
    assert 0.0 <= phi <= np.pi
    assert d == pytest.approx(abs(h), rel=1e-12)
    assert phi == pytest.approx(-np.angle(h), rel=1e-9, abs=1e-15)


@settings(max_examples=100, deadline=None)
@given(beta=st.floats(0.0, 10.0), z1=st.floats(0.0, 3.0), z2=st.floats(0.0, 3.0))
def test_more_damping_never_amplifies_more(beta, z1, z2):
    lo, hi = sorted((z1, z2))
    d_hi, d_lo = vib.amplification_factor(beta, damping_ratio=hi), vib.amplification_factor(beta, damping_ratio=lo)
    assert d_hi <= d_lo * (1 + 1e-12)


@pytest.mark.parametrize("zeta", [0.01, 0.1, 0.3, 0.6])
def test_peak_matches_numerical_maximum(zeta):
    beta_p, d_p = vib.peak_amplification(damping_ratio=zeta)
    res = minimize_scalar(lambda b: -vib.amplification_factor(b, damping_ratio=zeta), bounds=(0, 1),
                          method="bounded",
                          options={"xatol": 1e-12})
    # the maximum is flat to 2nd order: location to ~sqrt(eps), height to ~eps
    assert res.x == pytest.approx(beta_p, abs=1e-6)
    assert -res.fun == pytest.approx(d_p, rel=1e-12)


def test_peak_limits():
    assert vib.peak_amplification(damping_ratio=0.0) == (1.0, np.inf)
    assert vib.peak_amplification(damping_ratio=0.8) == (0.0, 1.0)


def test_damping_regime():
    assert [vib.damping_regime(damping_ratio=z) for z in (0, 0.5, 1, 2)] == [
        "undamped", "underdamped", "critically damped", "overdamped"]


def test_huge_inputs_give_the_physical_limits():
    # each limit is exact to the digits shown: heavy damping freezes the mass where it starts (x -> x0), a forcing
    # far above resonance leaves only the free response, and D -> 0 and phi -> pi as beta -> inf
    x = vib.free_response([0.0, 1.0, 5.0], natural_frequency=2.0, damping_ratio=1e200, x0=0.7)
    assert x == pytest.approx([0.7, 0.7, 0.7], rel=1e-12)
    free = vib.free_response(T, natural_frequency=WN, damping_ratio=0.1, x0=0.3)
    forced = vib.forced_response(T, natural_frequency=WN, stiffness=1.0, force_amplitude=1.0,
                                 forcing_frequency=1e200, damping_ratio=0.1, x0=0.3)
    assert np.max(np.abs(forced - free)) < 1e-15
    assert vib.amplification_factor(1e200, damping_ratio=0.3) == 0.0
    assert vib.phase_angle(1e200, damping_ratio=0.3) == pytest.approx(np.pi, rel=1e-15)
    assert vib.phase_angle(1e-310, damping_ratio=0.3) == pytest.approx(0.0, abs=1e-300)


def test_out_of_range_products_are_refused_by_name():
    with pytest.raises(ValueError, match=r"natural_frequency=.*damping_ratio"):
        vib.free_response([0.0, 1.0], natural_frequency=1e300, damping_ratio=1e300, x0=1.0)
    with pytest.raises(ValueError, match=r"stiffness=.*force_amplitude"):
        vib.forced_response([0.0, 1.0], natural_frequency=1.0, stiffness=1e-320, force_amplitude=1e10,
                            forcing_frequency=0.5)


def test_frequency_response_result_and_plot():
    import matplotlib.pyplot as plt

    fr = vib.frequency_response(np.linspace(0, 3, 301), damping_ratio=[0.1, 0.2])
    assert fr.amplification.shape == fr.phase.shape == (2, 301)
    assert vib.frequency_response(1.0, damping_ratio=0.1).amplification.tolist() == [[5.0]]  # scalars: one value
    assert fr.peak_ratio == pytest.approx([np.sqrt(1 - 2 * 0.01), np.sqrt(1 - 2 * 0.04)], abs=0.01)
    ax_d, ax_p = fr.plot()
    assert len(ax_d.get_lines()) == 2 and len(ax_p.get_lines()) == 2
    plt.close("all")
