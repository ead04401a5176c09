r"""The rotor and its flight cases: the data every Chapter-5 solver takes.

* :class:`Rotor` -- a rotor with elastic blades in flap, nondimensional; its blade as a
  :class:`rotorlib.fem.RotatingBeam`, the blade's modal basis (computed once per rotor and number of modes),
  its flap inertia and aerodynamic load factor.
* :class:`FlightCase` -- μ, the controls and the disk angle of one flight case.

:mod:`rotorlib.examples` holds the book's rotor and cases built from these.
"""

from dataclasses import dataclass

import numpy as np

from .. import _validation as _v
from ..fem import RotatingBeam, modal_basis

__all__ = ["MAX_BLADES", "MAX_MODES", "FlightCase", "Rotor"]

#: Most blades of a rotor.
MAX_BLADES = 12
#: Most flap modes of a reduced blade model.
MAX_MODES = 20


@dataclass(frozen=True, kw_only=True)
class Rotor:
    r"""A rotor with elastic blades in flap, in the book's nondimensional form (all keyword arguments).

    Parameters
    ----------
    n_blades : int
        Number of blades, 1 to 12 (the blade response of Chapter 5 does not depend on it; the hub loads do).
    lock_number : float
        γ = ρacR⁴/I_b with I_b = ∫ m r² dr the blade's flap inertia about the rotor axis, in (0, 100].
    solidity : float
        σ = N c/(πR), in (0, 1).
    lift_slope : float
        a per rad, in (0, 2π·1.2].
    drag_coefficient : float
        Profile drag coefficient, in [0, 0.1] (a datum of the rotor: no flap equation here contains it).
    speed : float
        λ = Ω·sqrt(mL⁴/EI) with L = R − e the blade's length (R without hub offset), in [0.01, 1000].
    root : {"clamped", "hinged"}
        Root condition of the blade (hingeless: clamped).
    hub_offset : float
        e/R in [0, 1).
    flexural_stiffness, mass_per_length : float or callable
        EI/EI₀ and m/m₀ along the blade, as functions of ξ = (r − e)/(R − e) (x = r/R without hub offset),
        as for :class:`rotorlib.fem.RotatingBeam` (1 for a uniform blade).
    name : str
        A label for tables and plots.
    """

    n_blades: int
    lock_number: float
    solidity: float
    lift_slope: float
    drag_coefficient: float
    speed: float
    root: str = "clamped"
    hub_offset: float = 0.0
    flexural_stiffness: object = 1.0
    mass_per_length: object = 1.0
    name: str = ""

    def __post_init__(self):
        checks = {
            "n_blades": _v.bounded_int(self.n_blades, "n_blades", 1, MAX_BLADES),
            "lock_number": _v.bounded(self.lock_number, "lock_number", 0.0, 100.0, why="real blades: 2-15"),
            "solidity": _v.bounded(self.solidity, "solidity", 0.0, 1.0),
            "lift_slope": _v.bounded(self.lift_slope, "lift_slope", 0.0, 1.2 * 2 * np.pi, why="per rad"),
            "drag_coefficient": _v.bounded(self.drag_coefficient, "drag_coefficient", 0.0, 0.1),
            "speed": _v.bounded(self.speed, "speed", 0.01, 1000.0, why="λ = Ω sqrt(mL⁴/EI), L = R - e"),
            "hub_offset": _v.hub_offset(self.hub_offset),
        }
        for name in ("lock_number", "solidity", "lift_slope"):
            if checks[name] == 0:
                raise ValueError(f"{name} must be positive, got 0.0")
        if checks["solidity"] == 1:
            raise ValueError("solidity must be below 1 (blades would cover the disk), got 1.0")
        for name, value in checks.items():
            object.__setattr__(self, name, value)
        if not isinstance(self.name, str):
            raise TypeError(f"name must be a str, got {_v.describe(self.name)}")
        for name in ("flexural_stiffness", "mass_per_length"):
            value = getattr(self, name)
            if not callable(value) and np.ndim(value) != 0:
                raise TypeError(f"{name} must be a number or a callable of ξ (the position along the blade), got "
                                f"{_v.describe(value)}")
        if isinstance(self.root, str):
            object.__setattr__(self, "root", str(self.root))
        # validates root, flexural_stiffness and mass_per_length by building the blade, kept for the solvers on
        # the instance (not in a cache keyed on the fields: a callable property may read state that changes
        # between two equal-looking rotors, and need not be hashable)
        object.__setattr__(self, "_cache", {"blade": self.blade()})

    def blade(self, *, n_elements=None, order=None):
        """The blade as a :class:`rotorlib.fem.RotatingBeam` (the accurate default elements unless given).

        Parameters
        ----------
        n_elements : int, optional
            Elements (the book's Table 5.2 uses 200 cubic ones: ``n_elements=200, order=3``).
        order : int, optional
            Polynomial order of the elements, 3 (the book's) to 11 (the default).

        Returns
        -------
        RotatingBeam
        """
        return RotatingBeam(self.flexural_stiffness, self.mass_per_length, hub_offset=self.hub_offset,
                            root=self.root, n_elements=n_elements, order=order)

    @property
    def flap_frequency(self):
        """float: the first rotating flap frequency per rev, ω̄₁/λ (default elements)."""
        return float(self._cache["blade"].frequencies(speed=self.speed, n_modes=1)[0] / self.speed)

    def modal_basis(self, *, n_modes):
        """The blade's first ``n_modes`` rotating modes at the rotor's speed (default elements), computed once
        per rotor and ``n_modes`` and kept: every Chapter-5 solver of one rotor reduces its forcing on it.

        Parameters
        ----------
        n_modes : int
            Rotating flap modes, 1 to :data:`MAX_MODES` (and at most the blade's degrees of freedom).

        Returns
        -------
        ModalBasis
            :func:`rotorlib.fem.modal_basis` of :meth:`blade` at ``speed``.
        """
        n_modes = _v.bounded_int(n_modes, "n_modes", 1, MAX_MODES)
        key = ("modal_basis", n_modes)
        if key not in self._cache:
            beam = self._cache["blade"]
            n_modes = _v.bounded_int(n_modes, "n_modes", 1, min(MAX_MODES, beam.n_dof),
                                     why=f"the blade has {beam.n_dof} degrees of freedom")
            self._cache[key] = modal_basis(beam, speed=self.speed, n_modes=n_modes)
        return self._cache[key]

    @property
    def flap_inertia(self):
        """float: J = I_b/(m₀R³), the blade's flap inertia about the rotor axis (1/3 uniform, no offset)."""
        return self._cache["blade"].flap_inertia()

    def aero_scale(self, *, lock_number=None):
        r"""The aerodynamic load factor s of :func:`rotorlib.fem.reduce` for this rotor's blade, any mass
        distribution: :math:`s = \tfrac12\rho ca\,\Omega^2R^2L^3/EI_0 = \gamma\lambda^2 J\,R/(2L)`.

        With the Lock number :math:`\gamma = \rho acR^4/I_b` and :math:`J = I_b/(m_0R^3)`
        (:attr:`flap_inertia`); :func:`rotorlib.fem.aero_scale` for a uniform blade (J = (1 - h³)/3).

        Parameters
        ----------
        lock_number : float, optional
            γ in [0, 100] instead of the rotor's own (hover stability scales the γ = 1 matrices).

        Returns
        -------
        float
            s, dimensionless.
        """
        gamma = self.lock_number if lock_number is None else _v.bounded(lock_number, "lock_number", 0.0, 100.0)
        return gamma * self.speed**2 * self.flap_inertia / (2.0 * (1.0 - self.hub_offset))


@dataclass(frozen=True, kw_only=True)
class FlightCase:
    r"""Controls and attitude of one flight case, in rad (all keyword arguments).

    Parameters
    ----------
    advance_ratio : float
        μ in [0, 1].
    collective : float
        θ0 at 0.75R.
    twist : float
        θtw, linear over the blade (negative: nose down towards the tip).
    cyclic_cos, cyclic_sin : float
        θ1c and θ1s.
    disk_angle : float
        α, the disk's angle of attack, positive with the disk tilted forward (the free stream down through
        it), as in :mod:`rotorlib.aero`. The book prints the shaft angle :math:`\alpha_s = -\alpha`
        (negative: tilted forward), read back as :attr:`shaft_tilt`.
    """

    advance_ratio: float
    collective: float
    twist: float
    cyclic_cos: float
    cyclic_sin: float
    disk_angle: float

    def __post_init__(self):
        object.__setattr__(self, "advance_ratio", _v.advance_ratio(self.advance_ratio) + 0.0)   # no -0.0
        for name in ("collective", "twist", "cyclic_cos", "cyclic_sin", "disk_angle"):
            object.__setattr__(self, name, _v.angle(getattr(self, name), name))

    @property
    def shaft_tilt(self):
        """float: the book's shaft angle αs = −disk_angle in rad (negative: tilted forward), read only."""
        return -self.disk_angle

    @classmethod
    def from_degrees(cls, *, advance_ratio, collective, twist, cyclic_cos, cyclic_sin, disk_angle):
        """The same case with its angles given in degrees.

        Parameters
        ----------
        advance_ratio : float
            μ in [0, 1].
        collective, twist, cyclic_cos, cyclic_sin, disk_angle : float
            θ0 (at 0.75R), θtw, θ1c, θ1s and α (positive tilted forward; α = −αs) in degrees, each of
            magnitude below 90.

        Returns
        -------
        FlightCase

        Examples
        --------
        >>> case = FlightCase.from_degrees(advance_ratio=0.3, collective=8.5, twist=-8.0, cyclic_cos=1.8,
        ...                                cyclic_sin=-5.4, disk_angle=3.9)
        >>> round(case.collective, 6)
        0.148353
        """
        angles = {name: _v.finite_scalar(value, name) for name, value in
                  dict(collective=collective, twist=twist, cyclic_cos=cyclic_cos, cyclic_sin=cyclic_sin,
                       disk_angle=disk_angle).items()}
        for name, value in angles.items():
            if not abs(value) < 90:
                raise ValueError(f"{name} must be below 90 degrees in magnitude, got {value!r}")
        return cls(advance_ratio=advance_ratio, **{k: float(np.radians(v)) for k, v in angles.items()})
