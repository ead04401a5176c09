r"""The rotor and flight cases of the book's Chapter 5, in one place.

* :func:`hingeless_rotor` -- the stand-in for the book's Table 5.1 (whose numbers our copy does not have): a
  four-bladed hingeless rotor with a uniform blade, Lock number 5.5, solidity 0.07, lift slope 5.73/rad, profile
  drag 0.01, and the nondimensional speed :math:`\lambda = \Omega\sqrt{mR^4/EI}` *solved* so that the first
  rotating flap frequency is 1.189/rev (the value of the book's hover study, §5.4).
* :func:`book_flight_cases` -- the three controls-and-attitude cases of §5.3 (μ = 0.15, 0.30, 0.35).
* :func:`bo105_dimensions` -- dimensional values of a real four-bladed hingeless rotor of this class (the
  MBB Bo 105), as a :class:`RotorDimensions`, to give the nondimensional numbers a size.

Swapping the dataset is a one-line change: every chapter-5 computation takes a :class:`Rotor`.

The OCR lost the signs of §5.3; the cases keep the usual convention: negative twist and θ1s, and the printed
shaft angle :math:`\alpha_s` (negative, a forward tilt) stored as the disk angle :math:`\alpha = -\alpha_s`
of :mod:`rotorlib.aero` (positive forward; :attr:`FlightCase.shaft_tilt` reads back :math:`\alpha_s`).
:class:`Rotor` and :class:`FlightCase` live in :mod:`rotorlib.rotor.model`; they are re-exported here.
"""

import functools
from dataclasses import dataclass

import numpy as np
from scipy.optimize import brentq

from . import _validation as _v
from .fem import RotatingBeam
from .periodic import HarmonicResponse, PeriodicSystem
from .rotor.model import MAX_BLADES, FlightCase, Rotor

__all__ = ["FLAP_FREQUENCY", "FlightCase", "Rotor", "RotorDimensions", "bo105_dimensions", "book_flight_cases",
           "hingeless_rotor"]

#: First rotating flap frequency of the stand-in rotor, per rev (book §5.4).
FLAP_FREQUENCY = 1.189


@functools.lru_cache(maxsize=16)
def _speed_for_flap_frequency(per_rev, root="clamped"):
    """λ at which the uniform blade's first rotating frequency is ``per_rev`` per rev (Brent's method)."""
    beam = RotatingBeam.uniform(root=root)

    def excess(speed):
        return beam.frequencies(speed=speed, n_modes=1)[0] / speed - per_rev

    # ω̄₁/λ falls from infinity (λ → 0, the non-rotating 3.516) towards 1 (λ → ∞, the string limit)
    return float(brentq(excess, 1.0, 200.0, xtol=1e-13, rtol=4 * np.finfo(float).eps))


@functools.cache
def hingeless_rotor():
    r"""The stand-in for the book's Table 5.1: a four-bladed hingeless rotor with uniform blades.

    One frozen instance, built once: every page and solver that asks for it shares its blade modes (a
    :class:`~rotorlib.rotor.Rotor` keeps them, :meth:`~rotorlib.rotor.Rotor.modal_basis`).

    γ = 5.5, σ = 0.07, a = 5.73/rad, profile drag 0.01, clamped root, no hub offset; λ solved (Brent's method on
    the default finite elements, good to 1e-9) for a first rotating flap frequency of 1.189/rev, which gives
    λ ≈ 6.9028.

    Returns
    -------
    Rotor

    Examples
    --------
    >>> rotor = hingeless_rotor()
    >>> rotor.n_blades, round(rotor.speed, 4), round(rotor.flap_frequency, 6)
    (4, 6.9028, 1.189)
    """
    return Rotor(n_blades=4, lock_number=5.5, solidity=0.07, lift_slope=5.73, drag_coefficient=0.01,
                 speed=_speed_for_flap_frequency(FLAP_FREQUENCY), root="clamped", hub_offset=0.0,
                 name="four-bladed hingeless rotor (stand-in for Table 5.1)")


def book_flight_cases():
    r"""The three flight cases of the book's §5.3, from slow (μ = 0.15) to fast (μ = 0.35) flight.

    =====  =====  ======  =====  =====  ======  ======
    case   μ      θ0 (°)  θtw    θ1c    θ1s     αs
    =====  =====  ======  =====  =====  ======  ======
    1      0.15   6.75    −8     1.9    −2.4    −1.2
    2      0.30   8.5     −8     1.8    −5.4    −3.9
    3      0.35   9.3     −8     1.8    −6.8    −4.2
    =====  =====  ======  =====  =====  ======  ======

    Returns
    -------
    tuple of FlightCase

    Examples
    --------
    >>> [case.advance_ratio for case in book_flight_cases()]
    [0.15, 0.3, 0.35]
    """
    # the book's αs (last column), stored as the disk angle α = -αs
    table = ((0.15, 6.75, 1.9, -2.4, -1.2), (0.30, 8.5, 1.8, -5.4, -3.9), (0.35, 9.3, 1.8, -6.8, -4.2))
    return tuple(FlightCase.from_degrees(advance_ratio=mu, collective=t0, twist=-8.0, cyclic_cos=t1c, cyclic_sin=t1s,
                                         disk_angle=-alpha_s) for mu, t0, t1c, t1s, alpha_s in table)


#: Sea-level air density of the International Standard Atmosphere, kg/m³.
SEA_LEVEL_DENSITY = 1.225


@dataclass(frozen=True, kw_only=True)
class RotorDimensions:
    r"""Dimensional data of a real rotor, as published, with what follows from them (all keyword arguments).

    Only published numbers are fields; everything derived from them is a property or a method and says so.
    The flap inertia stands in for the mass distribution, which the sources we could verify do not give:
    :attr:`mass_per_length` is that of the *uniform* blade with the same flap inertia about the axis.

    Attributes
    ----------
    name : str
        The rotor.
    n_blades : int
        Number of blades, 1 to 12.
    radius_m : float
        Rotor radius R in m, in [0.01, 50].
    rotor_speed_rad_s : float
        Rotor speed Ω in rad/s, in [0.01, 1000].
    chord_m : float
        Blade chord c in m, at least 1e-4 and below the radius.
    flap_inertia_kg_m2 : float
        Flap moment of inertia of one blade about the axis, I_β in kg m², in [1e-6, 1e7].
    flap_spring_n_m_rad : float
        Root spring of the equivalent rigid blade, k_β in N m/rad, in [0, 1e10] (0 for a hinged blade).
    lift_slope : float
        Lift-curve slope a per rad, in [0.1, 2π·1.2].
    source : str
        Where the numbers come from (author, title, year, table), not empty.
    tip_speed : float
        ΩR in m/s (derived).
    rpm : float
        Ω in revolutions per minute (derived).
    solidity : float
        σ = N c/(πR) (derived).
    mass_per_length : float
        m = 3I_β/R³ in kg/m: the uniform blade with the published flap inertia (derived, an assumption).
    flap_frequency : float
        ν = sqrt(1 + k_β/(I_β Ω²)) per rev, the equivalent rigid blade's flap frequency (derived).
    """

    name: str
    n_blades: int
    radius_m: float
    rotor_speed_rad_s: float
    chord_m: float
    flap_inertia_kg_m2: float
    flap_spring_n_m_rad: float
    lift_slope: float
    source: str

    def __post_init__(self):
        for label in ("name", "source"):
            value = getattr(self, label)
            if not isinstance(value, str):
                raise TypeError(f"{label} must be a str, got {_v.describe(value)}")
        if not self.source.strip():
            raise ValueError("source must say where the numbers come from, got an empty string")
        checks = {
            "n_blades": _v.bounded_int(self.n_blades, "n_blades", 1, MAX_BLADES),
            "radius_m": _v.bounded(self.radius_m, "radius_m", 0.01, 50.0, unit=" m"),
            "rotor_speed_rad_s": _v.bounded(self.rotor_speed_rad_s, "rotor_speed_rad_s", 0.01, 1000.0, unit=" rad/s"),
            "chord_m": _v.bounded(self.chord_m, "chord_m", 1e-4, 50.0, unit=" m"),
            "flap_inertia_kg_m2": _v.bounded(self.flap_inertia_kg_m2, "flap_inertia_kg_m2", 1e-6, 1e7, unit=" kg m²"),
            "flap_spring_n_m_rad": _v.bounded(self.flap_spring_n_m_rad, "flap_spring_n_m_rad", 0.0, 1e10,
                                              unit=" N m/rad"),
            "lift_slope": _v.bounded(self.lift_slope, "lift_slope", 0.1, 1.2 * 2 * np.pi, why="per rad"),
        }
        if not checks["chord_m"] < checks["radius_m"]:
            raise ValueError(f"chord_m must be below radius_m, got {checks['chord_m']!r} >= {checks['radius_m']!r}")
        for label, value in checks.items():
            object.__setattr__(self, label, value)

    @property
    def tip_speed(self):
        """float: the tip speed ΩR in m/s (derived)."""
        return self.rotor_speed_rad_s * self.radius_m

    @property
    def rpm(self):
        """float: the rotor speed in revolutions per minute (derived)."""
        return self.rotor_speed_rad_s * 60.0 / (2 * np.pi)

    @property
    def solidity(self):
        """float: σ = N c/(πR), blade area over disk area (derived)."""
        return self.n_blades * self.chord_m / (np.pi * self.radius_m)

    @property
    def mass_per_length(self):
        """float: m = 3I_β/R³ in kg/m, the uniform blade with the published flap inertia (derived)."""
        return 3.0 * self.flap_inertia_kg_m2 / self.radius_m**3

    @property
    def flap_frequency(self):
        """float: ν = sqrt(1 + k_β/(I_β Ω²)) per rev, the equivalent rigid blade's flap frequency (derived)."""
        return float(np.sqrt(1.0 + self.flap_spring_n_m_rad / (self.flap_inertia_kg_m2 * self.rotor_speed_rad_s**2)))

    def lock_number(self, air_density=SEA_LEVEL_DENSITY):
        r"""The Lock number γ = ρacR⁴/I_β at an air density (derived).

        Parameters
        ----------
        air_density : float
            ρ in kg/m³, in [1e-6, 2] (sea level, ISA: 1.225).

        Returns
        -------
        float
        """
        rho = _v.bounded(air_density, "air_density", 1e-6, 2.0, unit=" kg/m³")
        return rho * self.lift_slope * self.chord_m * self.radius_m**4 / self.flap_inertia_kg_m2

    def flexural_stiffness(self, *, speed):
        r"""The uniform blade's EI in N m² that a nondimensional speed λ = Ω·sqrt(mR⁴/EI) implies (derived).

        EI = mΩ²R⁴/λ², with m = :attr:`mass_per_length`.

        Parameters
        ----------
        speed : float
            λ, in [0.001, 1000].

        Returns
        -------
        float
        """
        speed = _v.bounded(speed, "speed", 1e-3, 1000.0, why="λ = Ω sqrt(mR⁴/EI)")
        return self.mass_per_length * self.rotor_speed_rad_s**2 * self.radius_m**4 / speed**2


def bo105_dimensions():
    r"""The MBB Bo 105 main rotor: a four-bladed hingeless rotor of the class of the book's Table 5.1.

    ====================  ===============  ========================================
    quantity              value            status
    ====================  ===============  ========================================
    blades                4                published
    radius R              4.91 m           published (diameter 9.84 m elsewhere)
    rotor speed Ω         44.4 rad/s       published (424 rpm)
    chord c               0.27 m           published
    flap inertia I_β      231.7 kg m²      published
    root spring k_β       113330 N m/rad   published (equivalent rigid blade)
    lift slope a          6.113 /rad       published
    ====================  ===============  ========================================

    Source: the Bo 105 model of the HEROES helicopter toolbox (A. Cuerva Tejero et al., Universidad Politécnica
    de Madrid; file ``heroes/heroesData/rigidHe/rigidBo105.m``, public copy in the GitHub repository
    Musero45/TFG), which is built on the Bo 105 data of G. D. Padfield, *Helicopter Flight Dynamics*, 2nd ed.,
    Blackwell, 2007, and cites Padfield for several of its numbers. We could read neither Padfield's table nor
    another primary source, so the values are second-hand. The rotor diameter 9.84 m of aircraft data sheets
    (e.g. aeropedia.com.au, MBB BO-105) gives R = 4.92 m, 0.2 % from 4.91 m. The blade mass distribution and
    the flap bending stiffness EI were not found; the properties of :class:`RotorDimensions` derive what the
    published numbers imply.

    Returns
    -------
    RotorDimensions

    Examples
    --------
    >>> bo = bo105_dimensions()
    >>> round(bo.tip_speed, 1), round(bo.solidity, 4), round(bo.flap_frequency, 3)
    (218.0, 0.07, 1.117)
    """
    return RotorDimensions(
        name="MBB Bo 105 main rotor", n_blades=4, radius_m=4.91, rotor_speed_rad_s=44.4, chord_m=0.27,
        flap_inertia_kg_m2=231.7, flap_spring_n_m_rad=113330.0, lift_slope=6.113,
        source=("HEROES helicopter toolbox (Cuerva Tejero et al., UPM), heroes/heroesData/rigidHe/rigidBo105.m, "
                "built on the Bo 105 data of Padfield, Helicopter Flight Dynamics, 2nd ed., Blackwell (2007)"))


# The book's small systems (Chapters 3-4): written once here, used by the pages and the explorers.

__all__ += ["OscillatorExample", "book_oscillator", "mathieu_system"]

#: Most harmonics of the forcing of :func:`book_oscillator` (the book uses 1 to 5).
MAX_OSCILLATOR_HARMONICS = 100


def mathieu_system(*, a, q):
    r"""Mathieu's equation :math:`y'' + (a - 2q\cos 2t)\,y = 0` as a homogeneous PeriodicSystem of period π.

    The classic test of Floquet theory; not an equation of the book, whose Chapter-4 pages use it beside the
    flapping blade (Sections 4.4-4.6). M = 1, C = 0,
    :math:`K(t) = a - 2q\cos 2t`, F = 0. The system is vectorized: :meth:`~rotorlib.periodic.PeriodicSystem.at`
    evaluates K for a whole array of t in one call.

    Parameters
    ----------
    a : float
        Mathieu's a, the square of the natural frequency (nondimensional time t).
    q : float
        Mathieu's q, the depth of the parametric pumping.

    Returns
    -------
    PeriodicSystem
        One degree of freedom, homogeneous, period π.

    References
    ----------
    M. Abramowitz & I. A. Stegun, *Handbook of Mathematical Functions* (1964), Eq. (20.1.1); the form of
    ``scipy.special.mathieu_a``.

    Examples
    --------
    >>> system = mathieu_system(a=1.0, q=0.5)
    >>> round(system.period, 6), system.is_homogeneous
    (3.141593, True)
    >>> float(system.at(0.0).stiffness[0, 0])
    0.0
    """
    a = _v.finite_scalar(a, "a")
    q = _v.finite_scalar(q, "q")

    def coefficients(t):
        return 1.0, 0.0, a - 2.0 * q * np.cos(2.0 * t), 0.0

    return PeriodicSystem.from_function(coefficients, period=np.pi, vectorized=True).homogeneous()


@dataclass(frozen=True)
class OscillatorExample:
    r"""The chapter-3 example of :func:`book_oscillator`: the system and its exact periodic solution.

    Attributes
    ----------
    system : PeriodicSystem
        :math:`u'' + 2u' + 3u = f(\psi)`, period 2π.
    solution : HarmonicResponse
        The exact periodic solution u(ψ) as a Fourier series (call it: ``solution(psi)``, or
        ``solution(psi, derivative=1)`` for u'); its ``residual`` is measured on 64 points per harmonic.
    n_harmonics : int
        N, the harmonics of the forcing.
    """

    system: PeriodicSystem
    solution: HarmonicResponse
    n_harmonics: int


def book_oscillator(*, n_harmonics=5):
    r"""The book's chapter-3 example :math:`u'' + 2u' + 3u = \sum_{n=1}^{N}(\sin n\psi + \cos n\psi)`.

    Eq. (3.15) with N = 5 (Section 3.3), Eqs. (3.49)-(3.59) with N = 1-3 (Sections 3.7-3.8). Its periodic
    solution is exact by harmonic balance, one 2×2 solve per harmonic:

    .. math::
        u(\psi) = \sum_{n=1}^{N} a_n\cos n\psi + b_n\sin n\psi,\qquad
        a_n = \frac{3 - n^2 - 2n}{d_n},\quad b_n = \frac{3 - n^2 + 2n}{d_n},\quad d_n = (3 - n^2)^2 + 4n^2.

    Parameters
    ----------
    n_harmonics : int, optional
        N, 1 to 100.

    Returns
    -------
    OscillatorExample
        ``system`` (a :class:`~rotorlib.periodic.PeriodicSystem`, period 2π) and ``solution`` (the exact
        periodic u(ψ), a :class:`~rotorlib.periodic.HarmonicResponse`).

    References
    ----------
    Ganguli & Panchore (2016), Section 3.3, Eq. (3.15); Sections 3.7-3.8, Eqs. (3.49)-(3.59).

    Examples
    --------
    >>> example = book_oscillator(n_harmonics=1)     # u = sin(psi)/2
    >>> round(float(example.solution(np.pi / 2)), 12)
    0.5
    """
    n_harmonics = _v.bounded_int(n_harmonics, "n_harmonics", 1, MAX_OSCILLATOR_HARMONICS)
    n = np.arange(1, n_harmonics + 1)
    d = (3 - n**2) ** 2 + 4 * n**2
    cos, sin = (3 - n**2 - 2 * n) / d, (3 - n**2 + 2 * n) / d

    def forcing(psi):
        return float(np.sum(np.sin(n * psi) + np.cos(n * psi)))

    system = PeriodicSystem(1.0, 2.0, 3.0, forcing)
    series = dict(mean=np.zeros(1), cos=cos[None, :], sin=sin[None, :], period=2 * np.pi)
    exact = HarmonicResponse(**series, residual=0.0)
    psi = np.linspace(0.0, 2 * np.pi, 64 * n_harmonics, endpoint=False)
    load = np.sin(np.outer(psi, n)).sum(axis=1) + np.cos(np.outer(psi, n)).sum(axis=1)
    residual = exact(psi, 2) + 2.0 * exact(psi, 1) + 3.0 * exact(psi) - load
    solution = HarmonicResponse(**series, residual=float(np.max(np.abs(residual))))
    return OscillatorExample(system=system, solution=solution, n_harmonics=n_harmonics)
