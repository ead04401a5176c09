r"""One input type for chapters 3-5: a linear system with periodic coefficients.

.. math::
    M(\psi)\,q'' + C(\psi)\,q' + K(\psi)\,q = F(\psi), \qquad
    M, C, K, F \text{ periodic in } \psi \text{ with period } T,

with ψ the nondimensional time (the azimuth ψ = Ωt for a rotor, T = 2π). The
rigid flapping blade (:meth:`rotorlib.flap.FlappingBlade.system`), the modal
elastic blade (:meth:`rotorlib.fem.ReducedRotorModel.system`) and the book's
small examples all become a :class:`PeriodicSystem`, and every solver of the
later chapters (time finite elements, Floquet stability) takes one.

Each coefficient is a number (one degree of freedom), an (n, n) array (a
length-n vector for F), or a callable of a scalar ψ returning one of those.
What every solver relies on is checked once, here, at construction: callables
of one argument returning real, finite arrays of one shape; coefficients that
repeat with the period (at 32 azimuths ψ, ``|f(ψ + T) − f(ψ)|`` within 1e-8 of
``max|f|``); and a mass that is nonsingular over the whole period (its
determinant's sign at the samples, and a bounded search for the smallest
singular value near the two worst samples). Every later evaluation is checked
for shape and finiteness too, and its errors name the system.

.. rubric:: References

Ganguli & Panchore (2016), Eqs. (2.60)-(2.61), (3.2)-(3.3), (4.29)-(4.33).
"""

from typing import ClassVar, NamedTuple

import numpy as np
import scipy.optimize

from .. import _validation as _v
from ._linalg import constant as _constant
from ._linalg import first_order

__all__ = ["MASS_RCOND", "MAX_DOF", "PERIODICITY_RTOL", "Coefficients", "PeriodicSystem", "as_system"]

#: Most degrees of freedom of a system.
MAX_DOF = 10_000
#: Coefficients must repeat with the period to this relative tolerance: at 32 sampled azimuths ψ,
#: ``|f(ψ + T) − f(ψ)| ≤ PERIODICITY_RTOL · max|f|``. Round-off in a trigonometric coefficient at ψ + T is ~1e-15;
#: a slow drift such as 1 + 0.05ψ, or a 2π-periodic term declared with T = π, differs at order one.
PERIODICITY_RTOL = 1e-8
#: M is refused as singular where its smallest singular value is below this share of its largest (a condition
#: number above 1e12: M⁻¹K and M⁻¹C would keep fewer than four significant digits).
MASS_RCOND = 1e-12
_NAMES = ("mass", "damping", "stiffness", "forcing")
# Fractions of the period where the coefficients are checked.
_CHECK_AZIMUTHS = _v.spread_fractions(32)


class Coefficients(NamedTuple):
    """M, C, K, F at one azimuth, or at several with a leading ψ axis.

    Parameters
    ----------
    mass, damping, stiffness : ndarray, shape (n, n) or (m, n, n)
        M, C and K.
    forcing : ndarray, shape (n,) or (m, n)
        F.
    """

    mass: np.ndarray
    damping: np.ndarray
    stiffness: np.ndarray
    forcing: np.ndarray


def _describe_shape(value):
    return "a number" if np.ndim(value) == 0 else f"shape {np.shape(value)}"


class PeriodicSystem:
    r"""The system :math:`M q'' + C(\psi) q' + K(\psi) q = F(\psi)` with period ``period``.

    Parameters
    ----------
    mass, damping, stiffness : float, array_like (n, n) or callable
        M, C, K: a number for one degree of freedom, a square matrix, or a
        function ``f(psi)`` of a scalar azimuth returning either.
    forcing : float, array_like (n,) or callable, optional
        F; ``None`` for a homogeneous system (F = 0).
    period : float, optional
        T > 0 (2π for one rotor revolution).

    Raises
    ------
    TypeError
        For a coefficient that is not a number, an array or a callable of one argument, or a callable that
        returns something other than real numbers (text, None, a ragged list).
    ValueError
        For wrong shapes, non-finite values, coefficients that are not periodic with ``period``, and a mass
        that is singular anywhere in the period (the message names the coefficient and the azimuth).

    Examples
    --------
    >>> sys = PeriodicSystem(1.0, 2.0, 3.0, lambda psi: np.sin(psi))
    >>> sys.n_dof, round(sys.period, 6)
    (1, 6.283185)
    >>> sys.state_matrix(0.0)
    array([[ 0.,  1.],
           [-3., -2.]])
    """

    #: One call for many azimuths (set by :meth:`from_function` with ``vectorized=True``).
    _batch = None
    #: How errors name each coefficient: by its argument, or as a part of ``from_function``'s ``coefficients``.
    _labels: ClassVar[dict] = {name: f"{name}(psi)" for name in _NAMES}
    #: Prefix of errors raised once the system is built (a consumer's evaluation): they name ``system``.
    _owner = ""

    def __init__(self, mass, damping, stiffness, forcing=None, *, period=2 * np.pi):
        self._setup({"mass": mass, "damping": damping, "stiffness": stiffness, "forcing": forcing}, period)

    def _setup(self, raw, period, *, check=True):
        self._period = _v.bounded(period, "period", 1e-9, 1e9)
        for name, value in raw.items():
            if callable(value):
                _v.accepts(value, name, 1)
        present = {name: value for name, value in raw.items() if value is not None or name != "forcing"}
        first = {name: self._probe(value, name, 0.0) for name, value in present.items()}
        n = None
        for name in ("mass", "damping", "stiffness"):
            value = first[name]
            if np.ndim(value) not in (0, 2) or (np.ndim(value) == 2 and value.shape[0] != value.shape[1]):
                raise ValueError(f"{name} must be a number or a square matrix, got {_describe_shape(value)}")
            size = 1 if np.ndim(value) == 0 else value.shape[0]
            if size == 0:
                raise ValueError(f"{name} must not be empty")
            n = size if n is None else n
            if size != n:
                listed = ", ".join(f"{k} {_describe_shape(first[k])}" for k in ("mass", "damping", "stiffness"))
                raise ValueError(f"mass, damping and stiffness must have the same size: {listed}")
        self._n = n
        if n > MAX_DOF:
            raise ValueError(f"the system must have at most {MAX_DOF} degrees of freedom, got {n} (mass "
                             f"{_describe_shape(first['mass'])})")
        if "forcing" in first:
            f0 = first["forcing"]
            if not (np.ndim(f0) == 0 and n == 1) and np.shape(f0) != (n,):
                raise ValueError(f"forcing must be {'a number or ' if n == 1 else ''}a vector of length {n} "
                                 f"(the size of mass), got {_describe_shape(f0)}")
        self._coefficients = {name: value if callable(value) or value is None else first[name]
                              for name, value in raw.items()}
        self._shapes = {name: np.shape(v) for name, v in first.items()}
        m0 = self._matrix("mass", 0.0)
        sv = np.linalg.svd(m0, compute_uv=False)
        self._mass_scale = float(sv[0])
        if not sv[-1] > MASS_RCOND * sv[0]:
            raise ValueError(f"mass must be nonsingular: at psi = 0 its smallest singular value is {sv[-1]:.3g}, "
                             f"{sv[-1] / sv[0] if sv[0] else 0.0:.3g} of its largest (a condition number above "
                             f"{1 / MASS_RCOND:.0e} is refused)")
        if check:
            self._check_over_period()
        self._owner = "the system's "

    # ---- construction helpers ---------------------------------------------------------------------------
    def _check_over_period(self):
        """What every consumer relies on, checked once over the whole period: periodic coefficients and a mass
        that stays nonsingular (samples, then a local search for the smallest singular value of M)."""
        period = self._period
        base = period * _CHECK_AZIMUTHS
        here, there = self.at(base), self.at(base + period)
        for name, a, b in zip(_NAMES, here, there, strict=True):
            if callable(self._coefficients[name]):
                _v.repeats(self._labels[name], base, a, b, period, PERIODICITY_RTOL)
        if callable(self._coefficients["mass"]):
            self._check_mass(base, here.mass)

    def _check_mass(self, base, masses):
        """Refuse a mass that is singular somewhere in the period, not only at the points a consumer uses."""
        if _constant(masses):
            return
        order = np.argsort(base)
        psi, stack = base[order], masses[order]
        sv = np.linalg.svd(stack, compute_uv=False)
        scale = float(np.max(sv[:, 0]))
        ratio = sv[:, -1] / scale
        sign = np.linalg.slogdet(stack)[0]
        flips = np.flatnonzero(sign[1:] * sign[:-1] < 0)
        candidates = []
        if flips.size:      # det M changes sign between two samples: M is singular between them (continuity)
            k = int(flips[0])
            candidates.append((0.0, 0.5 * (psi[k] + psi[k + 1])))
        for k in np.argsort(ratio)[:2]:     # the two smallest samples, refined by a bounded scalar search
            low, high = psi[max(k - 1, 0)], psi[min(k + 1, psi.size - 1)]
            found = scipy.optimize.minimize_scalar(
                lambda p: np.linalg.svd(self._matrix("mass", float(p)), compute_uv=False)[-1] / scale,
                bounds=(low, high), method="bounded", options={"xatol": 1e-12 * self._period})
            candidates.append((float(found.fun), float(found.x)))
        value, where = min(candidates)
        if not value > MASS_RCOND:
            raise ValueError(f"{self._labels['mass']} must be nonsingular at every psi of the period: near psi = "
                             f"{where:.6g} its smallest singular value falls to {value:.2g} of the largest over the "
                             f"period (a condition number above {1 / MASS_RCOND:.0e} is refused): the equation has no "
                             "unique acceleration there")

    def _returned(self, out, name, psi):
        """A callback's output as a real float array: numbers only (no str, bool or None), all finite."""
        label = self._owner + self._labels[name]
        try:
            array = np.asarray(out) if out is not None else None
        except ValueError:          # a ragged nested list
            array = None
        if array is None or array.dtype.kind not in "iuf":
            raise TypeError(f"{label} must return real numbers (a number, a square array, or a vector for "
                            f"forcing), got {_v.describe(out)} at psi = {psi}")
        array = array.astype(float)
        if not np.isfinite(array).all():
            raise ValueError(f"{label} returned a value that is not finite at psi = {psi}")
        return array

    def _probe(self, value, name, psi):
        if callable(value):
            return self._returned(value(psi), name, psi)
        if isinstance(value, (str, bytes, bool)) or value is None:
            raise TypeError(f"{name} must be a number, an array or a callable of psi, got {value!r:.60}")
        return np.array(_v.as_float_array(value, name))   # a copy: later changes to the caller's array do not leak

    def _value(self, name, psi):
        """The coefficient ``name`` at a scalar ``psi``, flattened to n*n (or n) checked entries."""
        value = self._coefficients[name]
        size = self._n if name == "forcing" else self._n * self._n
        if value is None:
            return np.zeros(size)
        if not callable(value):
            return value.reshape(size)
        array = self._returned(value(psi), name, psi)
        if array.shape != self._shapes[name]:
            raise ValueError(f"{self._owner}{self._labels[name]} must return the shape it returned at psi = 0, "
                             f"{self._shapes[name]}; got {_describe_shape(array)} at psi = {psi}")
        return array.reshape(size)

    def _matrix(self, name, psi):
        return self._value(name, psi).reshape(self._n, self._n)

    @classmethod
    def from_function(cls, coefficients, *, period=2 * np.pi, vectorized=False):
        """A system whose M, C, K, F all come from one function ``coefficients(psi) -> (M, C, K, F)``.

        Each coefficient becomes a callable of ψ that shares one ``coefficients(psi)`` call per azimuth
        (the system evaluates M, C, K and F separately, and a blade's coefficients are computed together).

        Parameters
        ----------
        coefficients : callable
            ``coefficients(psi)`` for a scalar ψ, returning the four coefficients (numbers, or (n, n) arrays
            and a length-n vector).
        period : float, optional
            T > 0.
        vectorized : bool, optional
            If True, ``coefficients`` takes a 1-D array of m azimuths and returns each coefficient either as a
            number (the same at every ψ) or as an array whose first axis runs over the azimuths ((m,) for one
            degree of freedom, (m, n, n) and (m, n) otherwise); :meth:`at` and :meth:`state_matrix` then make
            one call for a whole array of azimuths instead of one per azimuth.

        Returns
        -------
        PeriodicSystem
        """
        if not callable(coefficients):
            raise TypeError(f"coefficients must be callable as coefficients(psi) -> (M, C, K, F), "
                            f"got {_v.describe(coefficients)}")
        _v.accepts(coefficients, "coefficients", 1)
        vectorized = _v.boolean(vectorized, "vectorized")
        memo = {}

        def four(out, where):
            if not isinstance(out, (tuple, list)) or len(out) != 4:
                raise ValueError(f"coefficients(psi) must return four values (M, C, K, F), got "
                                 f"{_v.describe(out)} at psi = {where}")
            return out

        def single(psi):
            if not vectorized:
                return four(coefficients(psi), psi)
            out = four(coefficients(np.array([psi])), psi)
            for name, v in zip(_NAMES, out, strict=True):
                if np.ndim(v) > 0 and np.shape(v)[0] != 1:
                    raise ValueError(f"with vectorized=True, coefficients(psi) must return {name} as a number or "
                                     f"an array whose first axis runs over the azimuths (1 of them here), got "
                                     f"shape {np.shape(v)}")
            return [v if np.ndim(v) == 0 else np.asarray(v)[0] for v in out]

        def part(k):
            def value(psi):
                key = float(psi)
                if key not in memo:
                    if len(memo) >= 16384:   # bounded: a long march does not keep every azimuth
                        memo.clear()
                    memo[key] = single(key)
                return memo[key][k]
            return value

        system = cls.__new__(cls)
        system._labels = {name: f"coefficients(psi)[{k}] ({name})" for k, name in enumerate(_NAMES)}
        if vectorized:
            system._batch = lambda points: four(coefficients(points), f"{points[0]:g} ... {points[-1]:g}")
        system._setup(dict(zip(_NAMES, (part(k) for k in range(4)), strict=True)), period)
        return system

    def _batched(self, points):
        """M, C, K, F at every point from one vectorized call (see :meth:`from_function`), checked."""
        out = self._batch(points)
        n, m = self._n, points.size
        arrays = []
        for name, value, tail in zip(_NAMES, out,
                                     ((n, n), (n, n), (n, n), (n,)), strict=True):
            raw = np.asarray(value) if value is not None else None
            if raw is not None and raw.dtype.kind in "iuf" and raw.ndim >= 1 and raw.shape[0] == m:
                finite = np.isfinite(raw.reshape(m, -1)).all(axis=1)
                if not finite.all():
                    raise ValueError(f"{self._owner}{self._labels[name]} returned a value that is not finite at "
                                     f"psi = {points[np.flatnonzero(~finite)[0]]:g}")
            array = self._returned(value, name, f"{points[0]:g} ... {points[-1]:g}")
            if array.ndim == 0:
                array = np.broadcast_to(array, (m, *tail))
            elif array.shape == (m,) and n == 1:
                array = array.reshape(m, *tail)
            elif array.shape != (m, *tail):
                raise ValueError(f"coefficients(psi) must return {name} of shape {(m, *tail)} (or a number) for "
                                 f"{m} azimuths (vectorized: the first axis runs over the azimuths), got "
                                 f"{_describe_shape(array)}")
            arrays.append(np.array(array))
        return arrays

    # ---- public interface ---------------------------------------------------------------------------------
    @property
    def n_dof(self):
        """int: the number of degrees of freedom n."""
        return self._n

    @property
    def period(self):
        """float: the period T of the coefficients."""
        return self._period

    @property
    def is_homogeneous(self):
        """bool: whether the forcing is zero (given as None)."""
        return self._coefficients["forcing"] is None

    def at(self, psi):
        """M, C, K, F at ``psi``: (n, n), (n, n), (n, n), (n,) arrays, with a leading axis for an array ``psi``.

        Parameters
        ----------
        psi : float or array_like, shape (m,)
            Azimuths (nondimensional times).

        Returns
        -------
        Coefficients
            ``(mass, damping, stiffness, forcing)``.
        """
        psi_array = _v.as_float_array(psi, "psi")
        if psi_array.ndim > 1:
            raise ValueError(f"psi must be a number or a 1-D array, got shape {psi_array.shape}")
        points = np.atleast_1d(psi_array)
        if points.size > 1_000_000:
            raise ValueError(f"psi must have at most 1000000 azimuths, got {points.size}")
        n = self._n
        names = _NAMES
        if self._batch is not None and points.size > 1:
            out = self._batched(points)
            if self._coefficients["forcing"] is None:
                out[3] = np.zeros((points.size, n))
        else:
            out = [np.empty((points.size, n, n)) for _ in range(3)] + [np.empty((points.size, n))]
            for k, name in enumerate(names):
                if not callable(self._coefficients[name]):
                    out[k][:] = self._value(name, 0.0).reshape(out[k].shape[1:])
                    continue
                for i, p in enumerate(points):
                    out[k][i] = self._value(name, float(p)).reshape(out[k].shape[1:])
        if callable(self._coefficients["mass"]):
            # singular values against the size of M at psi = 0: catches a 1x1 mass that passes through zero too
            # (once when a callable returns the same mass at every azimuth, as a modal blade model does)
            constant = _constant(out[0])
            sv = np.linalg.svd(out[0][:1] if constant else out[0], compute_uv=False)
            bad = ~((sv[:, -1] > 1e-14 * sv[:, 0]) & (sv[:, -1] > 1e-14 * self._mass_scale))
            bad = np.broadcast_to(bad, (points.size,))
            sv = np.broadcast_to(sv, (points.size, sv.shape[1]))
            if np.any(bad):
                where = points[bad][0]
                raise ValueError(f"{self._owner}{self._labels['mass']} must be nonsingular at every psi; at psi = "
                                 f"{where:g} its smallest singular value is {sv[bad][0, -1]:.3g} (largest at psi = 0: "
                                 f"{self._mass_scale:.3g})")
        if psi_array.ndim == 0:
            out = [a[0] for a in out]
        return Coefficients(*out)

    def state_matrix(self, psi):
        r"""The first-order matrix :math:`A(\psi)` of :math:`x' = A x + b`, :math:`x = (q, q')`.

        .. math::
            A = \begin{bmatrix} 0 & I \\ -M^{-1}K & -M^{-1}C \end{bmatrix},

        with :math:`M^{-1}[K\;C]` obtained by solving with M (never inverting it).

        Parameters
        ----------
        psi : float or array_like, shape (m,)
            Azimuths.

        Returns
        -------
        ndarray, shape (2n, 2n) or (m, 2n, 2n)
        """
        mass, damping, stiffness, _ = self.at(psi)
        return first_order(mass, damping, stiffness)

    def homogeneous(self):
        """The same system with F = 0 (for stability analysis).

        Returns
        -------
        PeriodicSystem
        """
        system = PeriodicSystem.__new__(PeriodicSystem)
        system._labels, system._batch = self._labels, self._batch
        system._setup({**self._coefficients, "forcing": None}, self._period, check=False)   # checked already
        return system

    def __repr__(self):
        kinds = ", ".join(f"{k}={'callable' if callable(v) else 'None' if v is None else 'constant'}"
                          for k, v in self._coefficients.items())
        return f"PeriodicSystem(n_dof={self._n}, period={self._period:.6g}, {kinds})"


def as_system(value, name="system", *, alternative=None):
    """``value`` if it is a :class:`PeriodicSystem`; otherwise the one refusal every consumer gives.

    Parameters
    ----------
    value : object
        The argument to check.
    name : str, optional
        The argument's name, for the message.
    alternative : str, optional
        What else the consumer accepts, named in the message (e.g. ``"a callable psi -> A(psi)"``).

    Returns
    -------
    PeriodicSystem
        ``value`` itself.

    Raises
    ------
    TypeError
        "<name> must be a rotorlib.periodic.PeriodicSystem, got ..." (with " or <alternative>" when given).

    Examples
    --------
    >>> as_system(PeriodicSystem(1.0, 0.0, 1.0)).n_dof
    1
    """
    if not isinstance(value, PeriodicSystem):
        extra = f" or {alternative}" if alternative else ""
        raise TypeError(f"{name} must be a rotorlib.periodic.PeriodicSystem{extra}, got {_v.describe(value)}")
    return value

