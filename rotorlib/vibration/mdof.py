r"""Several degrees of freedom: modal analysis and responses (book Sections 1.5, 1.8-1.9).

:math:`M\ddot x + C\dot x + Kx = F(t)` with symmetric M (positive definite)
and K. The generalized symmetric eigenproblem :math:`K\phi = \omega^2 M\phi`
gives the natural frequencies and mass-normalized modes,
:math:`\Phi^T M\Phi = I`, :math:`\Phi^T K\Phi = \operatorname{diag}(\omega^2)`;
in modal coordinates :math:`x = \Phi q` the equations decouple into single
oscillators (Eqs. (1.58)-(1.61)), each solved exactly by
:mod:`rotorlib.vibration.sdof`.

.. rubric:: References

Ganguli & Panchore (2016), Sections 1.5, 1.8-1.9, Eqs. (1.22)-(1.27), (1.50)-(1.61).
Meirovitch, *Fundamentals of Vibrations* (2002), Chapter 7.
"""

from dataclasses import dataclass

import numpy as np
from scipy.linalg import eigh

from .. import _validation as _v
from .. import plotting
from .sdof import forced_response

__all__ = [
    "ModalAnalysis",
    "harmonic_response",
    "modal_analysis",
    "modal_response",
    "two_dof_frequencies",
    "two_dof_matrices",
]


def _two_dof_parameters(*values):
    return [_v.positive(_v.finite_scalar(v, n), n) for v, n in zip(values, ("m1", "m2", "k1", "k2"), strict=True)]


def two_dof_matrices(*, m1, m2, k1, k2):
    """Mass and stiffness matrices of the book's Fig. 1.8 system (Eq. (1.23)).

    Mass m1 is tied to the ground by k1 and to mass m2 by k2:
    ``M = diag(m1, m2)``, ``K = [[k1 + k2, -k2], [-k2, k2]]``.

    Parameters
    ----------
    m1, m2 : float
        The two masses (kg), positive.
    k1, k2 : float
        The spring from the ground to mass 1 and the spring between the masses (N/m).

    Returns
    -------
    (ndarray, ndarray), each shape (2, 2)
        M (kg) and K (N/m).

    Examples
    --------
    >>> M, K = two_dof_matrices(m1=1.0, m2=2.0, k1=3.0, k2=4.0)
    >>> K.tolist()
    [[7.0, -4.0], [-4.0, 4.0]]
    """
    m1, m2, k1, k2 = _two_dof_parameters(m1, m2, k1, k2)
    return np.diag([m1, m2]), np.array([[k1 + k2, -k2], [-k2, k2]])


def two_dof_frequencies(*, m1, m2, k1, k2):
    r"""The two natural frequencies (rad/s, ascending) of the Fig. 1.8 system, Eq. (1.25).

    .. math::
        \omega^2 = \frac12\left(\frac{k_1+k_2}{m_1} + \frac{k_2}{m_2}\right)
        \mp \sqrt{\frac14\left(\frac{k_1+k_2}{m_1} + \frac{k_2}{m_2}\right)^2 - \frac{k_1k_2}{m_1m_2}}

    The lower root is computed as the product of the roots over the upper one,
    which avoids the cancellation of the minus sign when the two are far apart,
    and the discriminant is formed without squaring, so no ratio k/m in the
    float range overflows.

    Parameters
    ----------
    m1, m2 : float
        The two masses (kg), positive.
    k1, k2 : float
        The spring from the ground to mass 1 and the spring between the masses (N/m).

    Returns
    -------
    ndarray, shape (2,)
        ω1 < ω2 in rad/s.

    Examples
    --------
    >>> [round(float(w), 6) for w in two_dof_frequencies(m1=1.0, m2=1.0, k1=1.0, k2=1.0)]
    [0.618034, 1.618034]
    """
    m1, m2, k1, k2 = _two_dof_parameters(m1, m2, k1, k2)
    with np.errstate(over="ignore", invalid="ignore"):
        a, b = np.float64(k1 + k2) / m1, np.float64(k2) / m2
        # the square root of (a + b)^2/4 - k1 k2/(m1 m2) = (a - b)^2/4 + k2^2/(m1 m2), as a hypot: no squares
        upper = 0.5 * (a + b) + np.hypot(0.5 * (a - b), np.sqrt(k2 / m1) * np.sqrt(b))
        w = np.sqrt(np.array([(k1 / m1) * (b / upper), upper]))
    if not (np.all(np.isfinite(w)) and np.all(w > 0)):
        raise ValueError(f"the frequencies leave the float range for m1={m1!r}, m2={m2!r}, k1={k1!r}, k2={k2!r}: "
                         "choose units that bring k/m within about 1e-300 to 1e300")
    return w


@dataclass(frozen=True, eq=False)
class ModalAnalysis:
    r"""Natural frequencies and modes of :math:`K\phi = \omega^2 M\phi`.

    Attributes
    ----------
    frequencies : ndarray, shape (n,)
        Natural frequencies in rad/s, ascending.
    modes : ndarray, shape (n, n)
        Mode shapes, one per column, mass-normalized: ``modes.T @ mass @ modes = I``.
    mass, stiffness : ndarray, shape (n, n)
        The matrices analysed.
    """

    frequencies: np.ndarray
    modes: np.ndarray
    mass: np.ndarray
    stiffness: np.ndarray

    @property
    def frequencies_hz(self):
        """ndarray, shape (n,): natural frequencies in Hz."""
        return self.frequencies / (2 * np.pi)

    def to_modal(self, x):
        r"""Modal coordinates :math:`q = \Phi^T M x` of physical ones (last axis).

        Parameters
        ----------
        x : array_like, shape (..., n)
            Physical coordinates, one degree of freedom per entry of the last axis.

        Returns
        -------
        ndarray, shape (..., n)
        """
        x = _v.as_float_array(x, "x")
        n = self.modes.shape[0]
        if x.ndim == 0 or x.shape[-1] != n:
            raise ValueError(f"x must have {n} entries (one per degree of freedom) on its last axis, "
                             f"got shape {x.shape}")
        with np.errstate(over="ignore", invalid="ignore"):
            q = x @ (self.mass @ self.modes)
        if not np.all(np.isfinite(q)):
            raise ValueError("x is too large: its modal coordinates overflow the float range")
        return q

    def plot(self, ax=None, *, labels=None):
        """Bar chart of the mode shapes, one group of bars per degree of freedom.

        Parameters
        ----------
        ax : matplotlib Axes, optional
            The Axes to draw on; a new figure's Axes when None.
        labels : list of str, optional
            Names of the degrees of freedom.

        Returns
        -------
        matplotlib Axes
        """
        return plotting.mode_components(self, ax=ax, labels=labels)


def _mass_stiffness(mass, stiffness):
    """Validated M (symmetric positive definite) and K (symmetric semi-definite) of one shape."""
    m = _v.symmetric_matrix(mass, "mass", definite="positive")
    k = _v.symmetric_matrix(stiffness, "stiffness", definite="semi")
    if k.shape != m.shape:
        raise ValueError(f"mass and stiffness must have the same shape, got {m.shape} and {k.shape}")
    return m, k


def modal_analysis(*, mass, stiffness):
    r"""Natural frequencies and mass-normalized modes of :math:`K\phi = \omega^2 M\phi`.

    Parameters
    ----------
    mass : array_like, shape (n, n)
        Symmetric positive definite.
    stiffness : array_like, shape (n, n)
        Symmetric positive semi-definite (zero frequencies are rigid-body modes).

    Returns
    -------
    ModalAnalysis
        ``.frequencies`` (rad/s, ascending, shape (n,)) and ``.modes``
        (shape (n, n), one mode per column) with
        :math:`\Phi^T M\Phi = I`, :math:`\Phi^T K\Phi = \operatorname{diag}(\omega^2)`.
        Sign rule: the largest-magnitude entry of each mode is positive (the
        first one, if two are equal to round-off).

    References
    ----------
    Ganguli & Panchore (2016), Eqs. (1.50)-(1.57).

    Examples
    --------
    >>> res = modal_analysis(mass=[[1.0, 0.0], [0.0, 1.0]], stiffness=[[2.0, -1.0], [-1.0, 2.0]])
    >>> [round(float(w**2), 12) for w in res.frequencies]
    [1.0, 3.0]
    """
    m, k = _mass_stiffness(mass, stiffness)
    eigenvalues, modes = eigh(k, m)
    scale = max(abs(eigenvalues[-1]), np.finfo(float).tiny)
    eigenvalues = np.where(eigenvalues < 1e-12 * scale, 0.0, eigenvalues)  # round-off below a rigid mode
    for j in range(modes.shape[1]):
        col = modes[:, j]
        big = np.flatnonzero(np.abs(col) >= np.max(np.abs(col)) * (1 - 1e-9))[0]
        if col[big] < 0:
            modes[:, j] = -col
    return ModalAnalysis(frequencies=np.sqrt(eigenvalues), modes=modes, mass=m, stiffness=k)


def _vector(value, name, n):
    if value is None:
        return np.zeros(n)
    v = _v.as_float_array(value, name)
    if v.shape != (n,):
        raise ValueError(f"{name} must have shape ({n},) to match the matrices, got {v.shape}")
    return v


def modal_response(t, *, mass, stiffness, x0=None, v0=None, force=None, forcing_frequency=0.0, modal_damping=0.0):
    r"""Response x(t) by modal superposition: each mode solved exactly, then summed.

    Solves :math:`M\ddot x + C\dot x + Kx = F\sin\omega t` with
    :math:`x(0) = x_0`, :math:`\dot x(0) = v_0` and modal (proportional)
    damping: in modal coordinates :math:`x = \Phi q`,

    .. math::
        \ddot q_i + 2\zeta_i\omega_i\dot q_i + \omega_i^2 q_i = \phi_i^T F\sin\omega t,
        \quad q_i(0) = \phi_i^T M x_0,\quad \dot q_i(0) = \phi_i^T M v_0,

    Eq. (1.61), each solved by :func:`rotorlib.vibration.forced_response`.

    Parameters
    ----------
    t : array_like, shape (n_t,)
        Non-negative times, s.
    mass, stiffness : array_like, shape (n, n)
        As for :func:`modal_analysis`; stiffness must be positive definite here.
    x0, v0 : array_like, shape (n,), optional
        Initial displacements and velocities (default zero).
    force : array_like, shape (n,), optional
        Amplitudes F of the harmonic forces (default none).
    forcing_frequency : float, optional
        ω in rad/s.
    modal_damping : float or array_like, shape (n,), optional
        Damping ratio ζ_i of each mode.

    Returns
    -------
    ndarray, shape (n_t, n)

    Examples
    --------
    >>> x = modal_response([0.0], mass=[[1.0]], stiffness=[[4.0]], x0=[0.5])
    >>> x.tolist()
    [[0.5]]
    """
    modal = modal_analysis(mass=mass, stiffness=stiffness)
    n = modal.frequencies.size
    if np.any(modal.frequencies == 0):
        raise ValueError("stiffness must be positive definite for modal_response (rigid-body modes found)")
    t = _v.as_float_array(t, "t")
    if t.ndim != 1:
        raise ValueError(f"t must be a 1-D array of times, got shape {t.shape}")
    x0, v0, f = _vector(x0, "x0", n), _vector(v0, "v0", n), _vector(force, "force", n)
    w = _v.nonnegative(_v.finite_scalar(forcing_frequency, "forcing_frequency"), "forcing_frequency")
    zeta = _v.nonnegative(_v.as_float_array(modal_damping, "modal_damping"), "modal_damping")
    zeta = np.full(n, zeta) if np.ndim(zeta) == 0 else _vector(zeta, "modal_damping", n)
    phi, m = modal.modes, modal.mass
    q0, qd0, fq = phi.T @ m @ x0, phi.T @ m @ v0, phi.T @ f
    q = np.empty((t.size, n))
    for i, wi in enumerate(modal.frequencies):  # unit modal mass, modal stiffness wi^2
        try:
            q[:, i] = forced_response(t, natural_frequency=wi, stiffness=wi * wi, force_amplitude=fq[i],
                                      forcing_frequency=w, damping_ratio=zeta[i], x0=q0[i], v0=qd0[i])
        except ValueError as exc:  # out of float range: say which of our arguments drove mode i there
            raise ValueError(f"mode {i + 1} leaves the float range: t, mass, stiffness, x0, v0, force, "
                             f"forcing_frequency or modal_damping is too large for these units ({exc})") from None
    with np.errstate(over="ignore", invalid="ignore"):
        x = q @ phi.T
    if not np.all(np.isfinite(x)):
        raise ValueError("the response overflows the float range: x0, v0 or force is too large for these units")
    return x


def harmonic_response(frequencies, *, mass, stiffness, force, damping=None):
    r"""Complex steady-state amplitudes X(ω) of :math:`M\ddot x + C\dot x + Kx = F e^{i\omega t}`.

    :math:`X = (K - \omega^2 M + i\omega C)^{-1} F`: the displacement of
    each degree of freedom is :math:`\operatorname{Re}(X e^{i\omega t})`, so
    :math:`|X|` is its amplitude and :math:`-\arg X` its phase lag. Undamped,
    X is real and changes sign through each resonance; a zero of one component
    is an anti-resonance (for Fig. 1.8 forced at mass 1, at
    :math:`\omega^2 = k_2/m_2`).

    Parameters
    ----------
    frequencies : array_like, shape (n_w,)
        ω in rad/s, non-negative (a scalar is one frequency: the result has shape (1, n)).
    mass, stiffness : array_like, shape (n, n)
    force : array_like, shape (n,)
    damping : array_like, shape (n, n), optional
        Symmetric positive semi-definite damping matrix C.

    Returns
    -------
    ndarray of complex, shape (n_w, n)

    Examples
    --------
    >>> X = harmonic_response([0.0], mass=[[1.0]], stiffness=[[4.0]], force=[2.0])
    >>> X.real.tolist()
    [[0.5]]
    """
    m, k = _mass_stiffness(mass, stiffness)
    n = m.shape[0]
    c = np.zeros_like(m) if damping is None else _v.symmetric_matrix(damping, "damping", definite="semi")
    if c.shape != m.shape:
        raise ValueError(f"damping must have the shape of mass, {m.shape}, got {c.shape}")
    f = _vector(force, "force", n)
    w = np.atleast_1d(_v.nonnegative(_v.as_float_array(frequencies, "frequencies"), "frequencies"))
    if w.ndim != 1:
        raise ValueError(f"frequencies must be a scalar or a 1-D array, got shape {w.shape}")
    # divide the dynamic stiffness by s^2, s = max(1, w), so that w^2 never overflows: X = Y / s / s
    s = np.maximum(1.0, w)[:, None, None]
    with np.errstate(over="ignore", under="ignore", invalid="ignore"):
        ws = w[:, None, None] / s
        dynamic = k[None] / s / s - np.square(ws) * m[None] + 1j * (ws / s) * c[None]
        try:
            y = np.linalg.solve(dynamic, np.broadcast_to(f.astype(complex), (w.size, n))[..., None])[..., 0]
        except np.linalg.LinAlgError:
            raise ValueError("a frequency coincides with a natural frequency of the undamped system: "
                             "the steady amplitude is unbounded there (add damping or move the frequency)") from None
        x = y / s[:, :, 0] / s[:, :, 0]
    if not np.all(np.isfinite(x)):
        raise ValueError("the steady amplitude overflows the float range: a frequency lies too close to a natural "
                         "frequency of the undamped system (add damping), or force is too large for stiffness")
    return x
