"""Two and more degrees of freedom, and the pendulum, against independent references.

References: scipy.linalg.eigh (LAPACK) for Eq. (1.25); the ODEs integrated by
DOP853 at rtol 1e-12 (accurate to ~1e-11 of the response scale here); the
exact anti-resonance w^2 = k2/m2 of the Fig. 1.8 system forced at mass 1.
"""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.integrate import solve_ivp
from scipy.linalg import eigh

from rotorlib import vibration as vib

M3 = np.diag([2.0, 1.0, 1.5])
I2 = np.eye(2)
K3 = np.array([[3.0, -1.0, 0.0], [-1.0, 2.0, -1.0], [0.0, -1.0, 1.0]])


@settings(max_examples=100, deadline=None)
@given(m1=st.floats(0.1, 10), m2=st.floats(0.1, 10), k1=st.floats(0.1, 10), k2=st.floats(0.1, 10))
def test_two_dof_frequencies_match_eigh(m1, m2, k1, k2):
    mass, stiffness = vib.two_dof_matrices(m1=m1, m2=m2, k1=k1, k2=k2)
    ref = np.sqrt(eigh(stiffness, mass, eigvals_only=True))
    assert vib.two_dof_frequencies(m1=m1, m2=m2, k1=k1, k2=k2) == pytest.approx(ref, rel=1e-10)


def test_two_dof_frequencies_stay_accurate_when_far_apart():
    # k1 >> k2 and m2 << m1: the product formula avoids cancellation in the low root
    w = vib.two_dof_frequencies(m1=1.0, m2=1e-6, k1=1e6, k2=1e-6)
    mass, stiffness = vib.two_dof_matrices(m1=1.0, m2=1e-6, k1=1e6, k2=1e-6)
    scale = np.diag(1 / np.sqrt(np.diag(mass)))
    lam = np.sort(np.linalg.eigvalsh(scale @ stiffness @ scale))
    assert w**2 == pytest.approx(lam, rel=1e-9)


def test_two_dof_limits_of_huge_ratios():
    # k1 -> inf clamps mass 1: the low mode tends to mass 2 on k2 alone (w1^2 -> k2/m2, error O(k2/k1)) and the
    # high one to mass 1 on k1 (w2^2 -> k1/m1); no intermediate square may overflow
    w = vib.two_dof_frequencies(m1=1.0, m2=2.0, k1=1e300, k2=3.0)
    assert w**2 == pytest.approx([1.5, 1e300], rel=1e-12)
    with pytest.raises(ValueError, match=r"m1=.*k2="):
        vib.two_dof_frequencies(m1=1e-320, m2=1.0, k1=1e10, k2=1.0)


def test_harmonic_response_far_above_resonance():
    # X -> -M^{-1} F / w^2 as w -> inf (the masses respond as free masses); at w = 1e155 the naive K - w^2 M
    # overflows. Relative error O(|K| / (m w^2)) plus the denormal rounding of 5e-311 (~1e-13)
    x = vib.harmonic_response(1e155, mass=np.diag([2.0, 1.0]), stiffness=[[3.0, -1.0], [-1.0, 1.0]],
                              force=[1.0, 0.0])
    assert x.shape == (1, 2)
    assert x[0, 0].real == pytest.approx(-0.5e-310, rel=1e-9)
    assert x[0, 1] == 0.0   # O(w^-4): below the smallest float


def test_mode_ratios_eq_1_26():
    # r = C1/C2 = k2 / (k1 + k2 - m1 w^2) = (k2 - m2 w^2) / k2, Eqs. (1.26)-(1.27)
    m1, m2, k1, k2 = 2.0, 1.0, 3.0, 1.5
    mass, stiffness = vib.two_dof_matrices(m1=m1, m2=m2, k1=k1, k2=k2)
    modal = vib.modal_analysis(mass=mass, stiffness=stiffness)
    for w, phi in zip(modal.frequencies, modal.modes.T, strict=True):
        assert phi[0] / phi[1] == pytest.approx(k2 / (k1 + k2 - m1 * w**2), rel=1e-12)
        assert phi[0] / phi[1] == pytest.approx((k2 - m2 * w**2) / k2, rel=1e-12)


def test_modal_analysis_orthogonality_and_sign_rule():
    modal = vib.modal_analysis(mass=M3, stiffness=K3)
    phi = modal.modes
    assert phi.T @ M3 @ phi == pytest.approx(np.eye(3), abs=1e-13)
    assert phi.T @ K3 @ phi == pytest.approx(np.diag(modal.frequencies**2), abs=1e-13)
    assert np.all(np.diff(modal.frequencies) > 0)
    for col in phi.T:
        assert col[np.argmax(np.abs(col))] > 0
    again = vib.modal_analysis(mass=M3.tolist(), stiffness=K3.tolist())
    assert np.array_equal(again.modes, phi)  # deterministic


def test_rigid_body_mode():
    modal = vib.modal_analysis(mass=np.eye(2), stiffness=[[1.0, -1.0], [-1.0, 1.0]])
    assert modal.frequencies[0] == 0.0
    assert modal.frequencies[1] == pytest.approx(np.sqrt(2.0))


def _coupled_reference(t, x0, v0, force=None, w=0.0, c=None):
    n = len(x0)
    minv = np.linalg.inv(M3)
    f = np.zeros(n) if force is None else np.asarray(force)
    c = np.zeros((n, n)) if c is None else c

    def rhs(tt, y):
        x, v = y[:n], y[n:]
        return np.concatenate([v, minv @ (f * np.sin(w * tt) - c @ v - K3 @ x)])

    sol = solve_ivp(rhs, (t[0], t[-1]), np.concatenate([x0, v0]), t_eval=t, method="DOP853", rtol=1e-12, atol=1e-14)
    return sol.y[:n].T


def test_modal_superposition_free_matches_coupled_integration():
    t = np.linspace(0, 20, 401)
    x0, v0 = np.array([0.3, -0.2, 0.5]), np.array([0.0, 0.4, -0.1])
    x = vib.modal_response(t, mass=M3, stiffness=K3, x0=x0, v0=v0)
    assert np.max(np.abs(x - _coupled_reference(t, x0, v0))) < 1e-9


def test_modal_superposition_forced_damped_matches_coupled_integration():
    t = np.linspace(0, 20, 401)
    zeta = np.array([0.02, 0.05, 0.1])
    modal = vib.modal_analysis(mass=M3, stiffness=K3)
    # the damping matrix that is diagonal in modal coordinates with ratios zeta
    minv_phi_t = M3 @ modal.modes
    c = minv_phi_t @ np.diag(2 * zeta * modal.frequencies) @ minv_phi_t.T
    force = np.array([1.0, 0.0, -0.5])
    x = vib.modal_response(t, mass=M3, stiffness=K3, force=force, forcing_frequency=1.3, modal_damping=zeta)
    ref = _coupled_reference(t, np.zeros(3), np.zeros(3), force=force, w=1.3, c=c)
    assert np.max(np.abs(x - ref)) < 1e-9 * np.max(np.abs(ref))


def test_harmonic_response_anti_resonance_and_static_limit():
    m1, m2, k1, k2 = 1.0, 0.5, 2.0, 1.0
    mass, stiffness = vib.two_dof_matrices(m1=m1, m2=m2, k1=k1, k2=k2)
    x = vib.harmonic_response([0.0, np.sqrt(k2 / m2)], mass=mass, stiffness=stiffness, force=[1.0, 0.0])
    assert x[0].real == pytest.approx(np.linalg.solve(stiffness, [1.0, 0.0]), rel=1e-14)
    assert abs(x[1, 0]) < 1e-14  # mass 1 stands still: mass 2 absorbs the force
    assert x[1, 1].real == pytest.approx(-1.0 / k2, rel=1e-12)  # and k2 x2 balances P1


def test_harmonic_response_matches_steady_state_of_modal_response():
    zeta, w = 0.1, 0.9
    modal = vib.modal_analysis(mass=M3, stiffness=K3)
    mp = M3 @ modal.modes
    c = mp @ np.diag(2 * zeta * modal.frequencies) @ mp.T
    force = np.array([0.0, 1.0, 0.0])
    amp = vib.harmonic_response([w], mass=M3, stiffness=K3, force=force, damping=c)[0]
    t = np.linspace(1200.0, 1210.0, 101)  # slowest transient: e^{-zeta w1 t} < 1e-16
    x = vib.modal_response(t, mass=M3, stiffness=K3, force=force, forcing_frequency=w, modal_damping=zeta)
    # F sin(wt) = Im(F e^{iwt}) -> x = Im(X e^{iwt})
    assert np.max(np.abs(x - np.imag(amp[None, :] * np.exp(1j * w * t)[:, None]))) < 1e-10


def test_pendulum_exact_solution_matches_integration_and_conserves_energy():
    length, theta0 = 0.8, 2.5  # a large swing, far from linear
    w0 = np.sqrt(vib.pendulum.STANDARD_GRAVITY / length)
    t = np.linspace(0, 10, 501)
    sol = solve_ivp(lambda tt, y: [y[1], -w0**2 * np.sin(y[0])], (0, 10), [theta0, 0.0], t_eval=t,
                    method="DOP853", rtol=1e-12, atol=1e-14)
    exact = vib.pendulum_response(t, length=length, amplitude=theta0)
    assert np.max(np.abs(exact - sol.y[0])) < 1e-8
    energy = vib.pendulum_energy(sol.y[0], sol.y[1], length=length)
    assert np.ptp(energy) < 1e-9 * energy[0]


def test_pendulum_period_and_linear_limit():
    length = 2.0
    w0 = np.sqrt(vib.pendulum.STANDARD_GRAVITY / length)
    assert vib.pendulum_period(length=length, amplitude=1e-4) == pytest.approx(2 * np.pi / w0, rel=1e-8)
    # series: T = T0 (1 + theta0^2/16 + 11 theta0^4/3072 + ...)
    th = 0.2
    series = 2 * np.pi / w0 * (1 + th**2 / 16 + 11 * th**4 / 3072)
    assert vib.pendulum_period(length=length, amplitude=th) == pytest.approx(series, rel=1e-7)
    period = vib.pendulum_period(length=length, amplitude=2.0)
    assert vib.pendulum_response([period], length=length, amplitude=2.0)[0] == pytest.approx(2.0, abs=1e-12)
    t = np.linspace(0.0, 5.0, 51)
    lin = vib.pendulum_response(t, length=length, amplitude=0.1, linear=True)
    sol = solve_ivp(lambda tt, y: [y[1], -w0**2 * y[0]], (0, 5), [0.1, 0.0], t_eval=t, method="DOP853",
                    rtol=1e-12, atol=1e-14)  # the linearized equation, integrated (accurate to ~1e-12 here)
    assert np.max(np.abs(lin - sol.y[0])) < 1e-10
    with pytest.raises(TypeError, match="linear must be True or False"):
        vib.pendulum_response(t, length=length, amplitude=0.1, linear="False")
    assert vib.pendulum_response([0.3], length=length, amplitude=-0.5)[0] == pytest.approx(
        -vib.pendulum_response([0.3], length=length, amplitude=0.5)[0])


BAD = [
    (lambda: vib.two_dof_frequencies(m1=-1.0, m2=1.0, k1=1.0, k2=1.0), ValueError, "m1 must be positive"),
    (lambda: vib.two_dof_frequencies(m1=1.0, m2=1.0, k1=1.0, k2=np.nan), ValueError, "k2 must be finite"),
    (lambda: vib.modal_analysis(mass=[[1.0, 0.1], [0.0, 1.0]], stiffness=I2), ValueError, "mass must be symmetric"),
    (lambda: vib.modal_analysis(mass=I2, stiffness=[[1.0, 2.0], [0.0, 1.0]]), ValueError,
     "stiffness must be symmetric"),
    (lambda: vib.modal_analysis(mass=[[1.0, 0.0], [0.0, -1.0]], stiffness=I2), ValueError,
     "mass must be positive definite"),
    (lambda: vib.modal_analysis(mass=I2, stiffness=[[1.0, 0.0], [0.0, -1.0]]), ValueError,
     "stiffness must be positive semi-definite"),
    (lambda: vib.modal_analysis(mass=I2, stiffness=np.eye(3)), ValueError, "must have the same shape"),
    (lambda: vib.modal_analysis(mass=np.ones((2, 3)), stiffness=I2), ValueError,
     "mass must be a non-empty square matrix"),
    (lambda: vib.modal_analysis(mass="M", stiffness=I2), TypeError, "mass must be a real number"),
    (lambda: vib.modal_response([0.0, 1.0], mass=I2, stiffness=I2, x0=[1.0]), ValueError,
     "x0 must have shape (2,)"),
    (lambda: vib.modal_response([0.0, 1.0], mass=I2, stiffness=I2, modal_damping=[0.1, -0.1]),
     ValueError, "modal_damping must be non-negative"),
    (lambda: vib.modal_response([0.0, 1.0], mass=I2, stiffness=[[1.0, -1.0], [-1.0, 1.0]]), ValueError,
     "stiffness must be positive definite"),
    (lambda: vib.modal_response([-1.0], mass=I2, stiffness=I2), ValueError, "t must be non-negative"),
    (lambda: vib.harmonic_response([1.0], mass=I2, stiffness=I2, force=[1.0, 0.0]), ValueError,
     "coincides with a natural frequency"),
    (lambda: vib.harmonic_response([0.5], mass=I2, stiffness=I2, force=[1.0, 0.0], damping=np.eye(3)),
     ValueError, "damping must have the shape"),
    (lambda: vib.pendulum_response([0.0], length=1.0, amplitude=4.0), ValueError, "amplitude must satisfy"),
    (lambda: vib.pendulum_period(length=0.0, amplitude=1.0), ValueError, "length must be positive"),
]


@pytest.mark.parametrize(("call", "error", "text"), BAD, ids=[b[2][:40] for b in BAD])
def test_bad_input(call, error, text):
    with pytest.raises(error) as info:
        call()
    assert text in str(info.value)
