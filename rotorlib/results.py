"""Result objects returned by rotorlib's solvers.

Small frozen dataclasses: fields are documented with shape and units, derived
quantities are properties, and ``.plot()`` delegates to :mod:`rotorlib.plotting`
(imported only when a plot is asked for, so results stay cheap to create).
"""

from dataclasses import dataclass

import numpy as np

from ._fourier import fourier_series
from .integrate import RK4Result
from .stability import EigenStability, FloquetResult, RootLocus, StabilityOnset
from .timefe import TimeResponse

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
class BeamModes:
    r"""Natural frequencies and mode shapes of a rotating beam at one speed.

    Attributes
    ----------
    speed : float
        λ = Ω sqrt(m0 L⁴/EI0).
    frequencies : ndarray, shape (n_modes,)
        ω̄ = ω sqrt(m0 L⁴/EI0), ascending.
    per_rev : ndarray, shape (n_modes,)
        ω/Ω = ω̄/λ (inf at λ = 0).
    x : ndarray, shape (n_points,)
        ξ = x/L where the shapes are given.
    shapes : ndarray, shape (n_points, n_modes)
        Mode shapes, unit maximum, positive tip deflection.
    vectors : ndarray, shape (n_dof, n_modes)
        The same modes as finite-element vectors (free degrees of freedom).
    """

    speed: float
    frequencies: np.ndarray
    per_rev: np.ndarray
    x: np.ndarray
    shapes: np.ndarray
    vectors: np.ndarray

    def plot(self, ax=None):
        """Plot the mode shapes against x/L.

        Parameters
        ----------
        ax : matplotlib Axes, optional
            The Axes to draw on; a new figure's Axes when None.
        """
        from . import plotting

        return plotting.beam_mode_shapes(self, ax=ax)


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
