"""Result objects returned by rotorlib's solvers.

Small frozen dataclasses: fields are documented with shape and units, derived
quantities are properties, and ``.plot()`` delegates to :mod:`rotorlib.plotting`
(imported only when a plot is asked for, so results stay cheap to create).
"""

from dataclasses import dataclass

import numpy as np

__all__ = [
    "BeamModes",
    "CampbellDiagram",
    "EigenStability",
    "FloquetResult",
    "FrequencyResponse",
    "InflowSolution",
    "LinearInflow",
    "ModalAnalysis",
    "PeriodicResponse",
    "RK4Result",
    "RootLocus",
    "StabilityOnset",
    "TimeResponse",
    "fourier_series",
]


def fourier_series(psi, mean, cos, sin, derivative=0):
    r""":math:`a_0 + \sum_n(a_n\cos n\psi + b_n\sin n\psi)`, or its ``derivative``-th ψ-derivative (0, 1, 2).

    Parameters
    ----------
    psi : array_like
        Azimuth ψ (rad), any shape.
    mean : float
        :math:`a_0`.
    cos, sin : array_like, shape (N,)
        :math:`a_n` and :math:`b_n` for n = 1..N.
    derivative : {0, 1, 2}
        Order of the ψ-derivative returned (an int).

    Returns
    -------
    ndarray, with the shape of ``psi``
    """
    from . import _validation as _v

    psi = _v.as_float_array(psi, "psi")
    mean = _v.finite_scalar(mean, "mean")
    cos, sin = _v.as_float_array(cos, "cos"), _v.as_float_array(sin, "sin")
    if cos.ndim != 1 or sin.shape != cos.shape:
        raise ValueError(f"cos and sin must be 1-D arrays of one length N (harmonics 1..N), "
                         f"got shapes {cos.shape} and {sin.shape}")
    if isinstance(derivative, bool) or not isinstance(derivative, (int, np.integer)) or derivative not in (0, 1, 2):
        raise ValueError(f"derivative must be 0, 1 or 2 (an int), got {derivative!r}")
    n = np.arange(1, cos.size + 1)
    phase = np.multiply.outer(psi, n)
    with np.errstate(over="ignore", invalid="ignore"):  # refused below, by name
        if derivative == 0:
            value = mean + np.cos(phase) @ cos + np.sin(phase) @ sin
        elif derivative == 1:
            value = (-np.sin(phase) * n) @ cos + (np.cos(phase) * n) @ sin
        else:
            value = (-np.cos(phase) * n**2) @ cos + (-np.sin(phase) * n**2) @ sin
    if not np.all(np.isfinite(value)):
        raise ValueError("the series overflows the float range: its coefficients (mean, cos, sin) are too large")
    return value


@dataclass(frozen=True, eq=False)
class FrequencyResponse:
    """Steady-state amplification and phase of a damped SDOF system.

    Attributes
    ----------
    frequency_ratio : ndarray, shape (n,)
        β = ω/ω_n.
    damping_ratio : ndarray, shape (m,)
        ζ, one row of the tables per value.
    amplification : ndarray, shape (m, n)
        Dynamic amplification factor D (dimensionless), Eq. (1.21).
    phase : ndarray, shape (m, n)
        Phase lag φ in radians, in [0, π].
    """

    frequency_ratio: np.ndarray
    damping_ratio: np.ndarray
    amplification: np.ndarray
    phase: np.ndarray

    @property
    def peak_ratio(self):
        """ndarray, shape (m,): grid β at which D is largest, per damping ratio."""
        return self.frequency_ratio[np.argmax(self.amplification, axis=1)]

    def plot(self, ax=None, *, phase=True):
        """Draw D(β) (the book's Fig. 1.7) and, if ``phase``, φ(β) below it.

        Returns the Axes (a pair when ``phase`` is true).

        Parameters
        ----------
        ax : Axes or pair of Axes, optional
            Where to draw (a pair, amplification then phase, when ``phase``); new ones when None.
        phase : bool
            Also draw the phase angle φ(β) in degrees.
        """
        from . import plotting

        return plotting.frequency_response(self, ax=ax, phase=phase)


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
        from . import _validation as _v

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
        """
        from . import plotting

        return plotting.mode_components(self, ax=ax, labels=labels)


@dataclass(frozen=True, eq=False)
class InflowSolution:
    """Uniform inflow ratio from Glauert's momentum equation, with its iteration record.

    Attributes
    ----------
    inflow : float
        λ = (V sin α + v_i)/(ΩR), positive down through the disk.
    induced : float
        λ_i = v_i/(ΩR), the induced part, λ - μ tan α.
    iterations : int
        Newton steps taken.
    converged : bool
        Whether ``|f(λ)|`` fell below the tolerance.
    residual : float
        ``|f(λ)|`` at the returned value.
    history : ndarray, shape (iterations + 1,)
        ``|f(λ_n)|`` from the starting value on: its quadratic fall is Newton's signature.
    """

    inflow: float
    induced: float
    iterations: int
    converged: bool
    residual: float
    history: np.ndarray


@dataclass(frozen=True, eq=False)
class LinearInflow:
    r"""Linear inflow :math:`\lambda(r, \psi) = \mu\tan\alpha + \lambda_i(1 + k_x r\cos\psi + k_y r\sin\psi)`.

    The free-stream part :math:`\mu\tan\alpha` is uniform over the disk; only
    the induced part :math:`\lambda_i` carries the gradients (Johnson 1980,
    Section 4.1; Leishman 2002, Section 3.5).

    Attributes
    ----------
    uniform : float
        μ tan α, the free-stream part (positive down through a disk tilted forward).
    induced : float
        λi, the mean induced inflow (momentum theory).
    kx, ky : float
        Longitudinal and lateral gradients of the induced part.
    model : str
        Name of the model that gave kx and ky.
    wake_skew : float
        Wake skew angle χ = atan(μ/λ) in rad, from the total mean inflow λ.
    """

    uniform: float
    induced: float
    kx: float
    ky: float
    model: str
    wake_skew: float

    @property
    def mean(self):
        """float: λ = μ tan α + λi, the disk average of the total inflow (the gradient terms average to zero)."""
        return self.uniform + self.induced

    @property
    def gradients(self):
        """(float, float): λi kx and λi ky, the coefficients of r cos ψ and r sin ψ in λ(r, ψ)."""
        return self.induced * self.kx, self.induced * self.ky

    def __call__(self, r, psi):
        """λ at radius ``r`` (over R, in [0, 1]) and azimuth ``psi`` (rad); the two broadcast.

        Parameters
        ----------
        r : float or array_like
            Radial position over R, each in [0, 1].
        psi : float or array_like
            Azimuth in rad (ψ = 0 downstream).
        """
        from . import _validation as _v

        r = _v.unit_interval(r, "r")
        psi = _v.as_float_array(psi, "psi")
        _v.broadcast_shape(r=r, psi=psi)
        gx, gy = self.gradients
        return self.uniform + self.induced + r * (gx * np.cos(psi) + gy * np.sin(psi))


@dataclass(frozen=True, eq=False)
class PeriodicResponse:
    r"""A periodic response as a Fourier series in azimuth,
    :math:`\beta(\psi) = \beta_0 + \sum_n(\beta_{nc}\cos n\psi + \beta_{ns}\sin n\psi)`.

    Attributes
    ----------
    mean : float
        β0.
    cos, sin : ndarray, shape (N,)
        β_nc and β_ns for n = 1..N (rad).
    residual : float
        Largest ``|equation residual|`` of the truncated series on a fine azimuth grid.
    """

    mean: float
    cos: np.ndarray
    sin: np.ndarray
    residual: float

    @property
    def n_harmonics(self):
        """int: N, the number of harmonics kept."""
        return self.cos.size

    def __call__(self, psi, derivative=0):
        """β(ψ), or its ``derivative``-th derivative with respect to ψ (0, 1 or 2).

        Parameters
        ----------
        psi : array_like
            Azimuth ψ (rad), any shape.
        derivative : {0, 1, 2}
            Order of the ψ-derivative returned.
        """
        return fourier_series(psi, self.mean, self.cos, self.sin, derivative)


@dataclass(frozen=True, eq=False)
class CampbellDiagram:
    r"""Rotating frequencies against rotor speed, one column per tracked mode.

    Attributes
    ----------
    speeds : ndarray, shape (n_speeds,)
        λ.
    frequencies : ndarray, shape (n_speeds, n_modes)
        ω̄ of each tracked mode.
    correlation : ndarray, shape (n_speeds, n_modes)
        MAC between a mode and its match at the previous speed (1 at the first);
        values well below 1 flag a step too large to track reliably.
    """

    speeds: np.ndarray
    frequencies: np.ndarray
    correlation: np.ndarray

    @property
    def per_rev(self):
        """ndarray: frequencies over speed (ω/Ω); inf at λ = 0."""
        with np.errstate(divide="ignore"):
            return self.frequencies / self.speeds[:, None]

    def crossings(self, harmonics=range(1, 11)):
        """Speeds where a mode crosses an nP line ω̄ = nλ, by linear interpolation between speeds.

        Parameters
        ----------
        harmonics : int or iterable of int
            The n of the nP lines searched, each from 1 to 1000 (default 1..10).

        Returns
        -------
        list of (int, int, float, float)
            ``(mode, n, speed, frequency)`` for each crossing, mode 1-based.
        """
        from . import _validation as _v

        out = []
        for n in _v.harmonics(harmonics):
            gap = self.frequencies - n * self.speeds[:, None]
            for j in range(gap.shape[1]):
                idx = np.flatnonzero(np.sign(gap[:-1, j]) * np.sign(gap[1:, j]) < 0)
                for i in idx:
                    f = gap[i, j] / (gap[i, j] - gap[i + 1, j])
                    s = self.speeds[i] + f * (self.speeds[i + 1] - self.speeds[i])
                    out.append((j + 1, n, float(s), float(n * s)))
        return out

    def plot(self, ax=None, *, harmonics=range(1, 11)):
        """Campbell diagram with the 1P..nP lines and their crossings marked.

        Parameters
        ----------
        ax : matplotlib Axes, optional
            The Axes to draw on; a new figure's Axes when None.
        harmonics : int or iterable of int
            The n of the nP lines drawn, each from 1 to 1000 (default 1..10).

        Returns
        -------
        matplotlib Axes
        """
        from . import _validation as _v
        from . import plotting

        return plotting.campbell_diagram(self, ax=ax, harmonics=_v.harmonics(harmonics))


@dataclass(frozen=True, eq=False)
class TimeResponse:
    r"""A time-element response: displacement and velocity at the nodes, and the element polynomials between them.

    Returned by :func:`rotorlib.timefe.periodic_response` and
    :func:`rotorlib.timefe.initial_value_response`. Times are nondimensional
    (ψ, rad); displacement and velocity are in the units of the system's q and
    dq/dψ.

    Attributes
    ----------
    psi : ndarray, shape (n_times,)
        Every node time, ascending, element ends shared: ``n_elements * (n_nodes - 1) + 1`` times over
        [0, T] (periodic; the last node repeats the first) or [0, t_end].
    displacement : ndarray, shape (n_dof, n_times)
        q at the nodes.
    velocity : ndarray, shape (n_dof, n_times)
        v = dq/dψ at the nodes (an unknown of its own, not a derivative of q's polynomial).
    n_elements : int
        Number of time elements.
    n_nodes : int
        Nodes per element.
    nodes : str
        ``"lobatto"`` or ``"equispaced"``.
    periodic : bool
        True for a periodic solve (then :meth:`evaluate` takes ψ modulo the period).
    period : float
        T, the system's period (rad).
    edges : ndarray, shape (n_elements + 1,)
        The element ends ψ (rad).
    """

    psi: np.ndarray
    displacement: np.ndarray
    velocity: np.ndarray
    n_elements: int
    n_nodes: int
    nodes: str
    periodic: bool
    period: float
    edges: np.ndarray

    @property
    def n_dof(self):
        """int: the number of degrees of freedom n."""
        return self.displacement.shape[0]

    def evaluate(self, psi, derivative=0):
        """Displacement (``derivative=0``) or its ψ-derivative (1) at any ``psi``, from the element polynomials.

        Parameters
        ----------
        psi : float or array_like, shape (m,)
            Times ψ (rad): any real for a periodic response (taken modulo the
            period), within [0, t_end] otherwise.
        derivative : {0, 1}
            0 for q, 1 for dq/dψ of q's polynomial.

        Returns
        -------
        ndarray, shape (n_dof, m), or (m,) for one degree of freedom (no m axis for a scalar ``psi``)
        """
        from .timefe import _evaluate

        return _evaluate(self, psi, self.displacement, derivative, "derivative")

    def velocity_at(self, psi):
        """Velocity v at any ``psi``, from the element polynomials of the velocity unknowns.

        Parameters
        ----------
        psi : float or array_like, shape (m,)
            Times ψ (rad), as for :meth:`evaluate`.

        Returns
        -------
        ndarray, shape (n_dof, m), or (m,) for one degree of freedom (no m axis for a scalar ``psi``)
        """
        from .timefe import _evaluate

        return _evaluate(self, psi, self.velocity, 0, "derivative")

    def velocity_mismatch(self, psi):
        """The time elements' own error indicator v - dq/dψ at any ``psi``.

        Velocity and displacement are separate unknowns, equal (v = dq/dψ) for the exact solution; their
        mismatch between the nodes measures how well the element polynomials follow the motion (on the
        rotor of Chapter 5, 2-170 times the true error of the tip deflection).

        Parameters
        ----------
        psi : float or array_like, shape (m,)
            Times ψ (rad), as for :meth:`evaluate`.

        Returns
        -------
        ndarray, shape (n_dof, m), or (m,) for one degree of freedom (no m axis for a scalar ``psi``)
        """
        return self.velocity_at(psi) - self.evaluate(psi, 1)

    def plot(self, ax=None, *, velocity=False):
        """Plot the response against ψ: element polynomials as curves, node values as dots.

        Parameters
        ----------
        ax : matplotlib Axes, optional
            The Axes to draw on; a new figure's Axes when None.
        velocity : bool
            Plot the velocity instead of the displacement.

        Returns
        -------
        matplotlib Axes
        """
        from . import plotting

        return plotting.time_fe_response(self, ax=ax, velocity=velocity)


@dataclass(frozen=True, eq=False)
class RK4Result:
    """A fixed-step Runge-Kutta march, laid out as ``scipy.integrate.solve_ivp``'s result.

    Attributes
    ----------
    t : ndarray, shape (n_t,)
        The kept times, from t0 to t_end (every ``save_every``-th step).
    y : ndarray, shape (n, n_t)
        The state at those times, one column per time (for a second-order
        system marched in first-order form: q in the first n_dof rows, q' below).
    step : float
        The step h asked for.
    last_step : float
        The length of the last step: h, or less when the span is not a whole
        number of steps (the march ends exactly at t_end).
    n_steps : int
        Steps taken.
    nfev : int
        Right-hand-side evaluations (4 per step).
    """

    t: np.ndarray
    y: np.ndarray
    step: float
    last_step: float
    n_steps: int
    nfev: int


@dataclass(frozen=True, eq=False)
class EigenStability:
    r"""Eigenvalues of a constant state matrix (from :func:`rotorlib.stability.eigen_stability`).

    Attributes
    ----------
    eigenvalues : ndarray of complex, shape (n,)
        λ, by decreasing real part, then decreasing imaginary part.
    tolerance : float
        Relative tolerance of :attr:`is_stable`.
    """

    eigenvalues: np.ndarray
    tolerance: float

    @property
    def damping_rates(self):
        """Re λ (negative: decaying)."""
        return self.eigenvalues.real

    @property
    def frequencies(self):
        """Im λ (rad per unit time)."""
        return self.eigenvalues.imag

    @property
    def damping_ratios(self):
        r"""ζ = −Re λ / ``|λ|``; ζ = 0 for λ = 0 (neither growing nor decaying)."""
        size = np.abs(self.eigenvalues)
        return np.divide(-self.eigenvalues.real, size, out=np.zeros(size.shape), where=size > 0)

    @property
    def is_stable(self):
        """Every Re λ < −tolerance · max(1, max|λ|) (asymptotic stability; a zero or imaginary root is not)."""
        scale = max(1.0, float(np.max(np.abs(self.eigenvalues))))
        return bool(np.all(self.eigenvalues.real < -self.tolerance * scale))

    def plot(self, ax=None):
        """Plot the eigenvalues in the complex plane.

        Parameters
        ----------
        ax : matplotlib Axes, optional
            The Axes to draw on; a new figure's Axes when None.
        """
        from . import plotting

        return plotting.eigenvalue_plane(self, ax=ax)


@dataclass(frozen=True, eq=False)
class RootLocus:
    """Eigenvalues along a parameter, tracked by continuity (from :func:`rotorlib.stability.root_locus`).

    Attributes
    ----------
    parameter_values : ndarray, shape (m,)
        The parameter values p.
    eigenvalues : ndarray of complex, shape (m, n)
        Column j is one branch λ_j(p).
    """

    parameter_values: np.ndarray
    eigenvalues: np.ndarray

    def plot(self, ax=None):
        """Plot each branch in the complex plane, with the parameter marked along it.

        Parameters
        ----------
        ax : matplotlib Axes, optional
            The Axes to draw on; a new figure's Axes when None.
        """
        from . import plotting

        return plotting.root_locus_plot(self, ax=ax)


@dataclass(frozen=True, eq=False)
class FloquetResult:
    r"""Floquet analysis over one period (from :func:`rotorlib.stability.floquet`).

    Attributes
    ----------
    transition_matrix : ndarray, shape (n, n)
        Φ(T, 0).
    multipliers : ndarray of complex, shape (n,)
        Eigenvalues of Φ, by decreasing modulus (then decreasing imaginary part).
    period : float
        T.
    method : str
        The method used.
    n_steps : int or None
        Pieces of the period (chosen by the adaptive Magnus method, or as given); None for ``"dop853"``.
    tolerance : float
        Margin of :attr:`is_stable`.
    """

    transition_matrix: np.ndarray
    multipliers: np.ndarray
    period: float
    method: str
    n_steps: object
    tolerance: float

    @property
    def exponents(self):
        r"""Characteristic exponents log(multipliers)/T = η + iω (principal branch).

        The imaginary part ω is defined only modulo 2π/T (the multiplier fixes ωT up to 2π); the principal
        branch gives ω in (−π/T, π/T] (a negative real multiplier gives +π/T). A multiplier below about
        1e-16 of the largest is round-off, not a resolved value, and so is its exponent; their product is
        still det Φ = exp∫tr A (Liouville).
        """
        with np.errstate(divide="ignore"):
            log = np.log(self.multipliers)
        log = np.where(log.imag <= -np.pi, log.real + 1j * np.pi, log)
        return log / self.period

    @property
    def is_stable(self):
        """Every ``|multiplier|`` < 1 − tolerance."""
        return bool(np.all(np.abs(self.multipliers) < 1.0 - self.tolerance))

    def plot(self, ax=None):
        """Plot the multipliers and the unit circle.

        Parameters
        ----------
        ax : matplotlib Axes, optional
            The Axes to draw on; a new figure's Axes when None.
        """
        from . import plotting

        return plotting.floquet_multipliers(self, ax=ax)


@dataclass(frozen=True, eq=False)
class StabilityOnset:
    """Where a Floquet analysis turns unstable (from :func:`rotorlib.stability.instability_onset`).

    Attributes
    ----------
    parameter : float or None
        The onset p (largest multiplier modulus = 1); None if stable on the whole search interval.
    floquet : FloquetResult or None
        The analysis at the onset.
    grid : ndarray
        The parameter values sampled (up to the first unstable one).
    largest_modulus : ndarray
        max ``|multiplier|`` at each of them.
    """

    parameter: object
    floquet: object
    grid: np.ndarray
    largest_modulus: np.ndarray

    @property
    def kind(self):
        """How stability is lost: ``"+1"`` (a real multiplier through +1: the period of A), ``"-1"`` (through −1:
        twice the period), ``"complex pair"`` (a pair through e^{±iωT}), or None when no onset was found."""
        if self.floquet is None:
            return None
        top = self.floquet.multipliers[np.argmax(np.abs(self.floquet.multipliers))]
        if abs(top.imag) > 1e-6:
            return "complex pair"
        return "+1" if top.real > 0 else "-1"


# Moved beside its solver (RotatingBeam.modes). At the end of the file, not in the import block, while
# rotorlib.aero still imports LinearInflow from here: fem imports aero, so an import at the top would run
# before LinearInflow is defined. Move it up once aero no longer imports from results.
from .fem.modes import BeamModes  # noqa: E402
