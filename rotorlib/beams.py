r"""Analytical free vibration of uniform Euler-Bernoulli beams (book Section 1.6).

For :math:`EI\,w'''' + m\ddot w = 0` the modes are
:math:`w = \phi(x)e^{i\omega t}` with :math:`\phi'''' = \beta^4\phi`,
:math:`\beta^4 = m\omega^2/EI`, so

.. math:: \phi(x) = A\cosh\beta x + B\sinh\beta x + C\cos\beta x + D\sin\beta x

and the four boundary conditions leave a nontrivial solution only at the
roots :math:`\beta L` of a characteristic equation. The natural frequencies are
:math:`\omega = (\beta L)^2\sqrt{EI/(mL^4)}`.

Numerics. The textbook shape ``cosh - cos - sigma (sinh - sin)`` subtracts two
numbers of size :math:`e^{\beta L}/2` to get one of size 1 and loses all
digits past mode ~10. Here the hyperbolic part is carried as
:math:`P e^{\beta(x-L)} + Q e^{-\beta x}`: every basis function is bounded by 1
on the beam, the 4x4 boundary-condition matrix is well conditioned, its null
vector gives the coefficients, and shapes of any mode are accurate to round-off.
The characteristic equations are solved in the bounded forms
:math:`\cos\beta L \pm \operatorname{sech}\beta L = 0` and
:math:`\sin\beta L - \cos\beta L\tanh\beta L = 0`.

.. rubric:: References

Ganguli & Panchore (2016), Section 1.6, Eqs. (1.32)-(1.44).
Meirovitch, *Fundamentals of Vibrations* (2002), Section 8.9.
Blevins, *Formulas for Natural Frequency and Mode Shape* (1979), Table 8-1.
"""

from dataclasses import dataclass

import numpy as np
from scipy.optimize import brentq

from . import _validation as _v
from . import plotting
from .exceptions import ConvergenceError

__all__ = ["BOUNDARIES", "MAX_MODES", "UniformBeamModes", "asymptotic_roots", "characteristic_roots", "mode_shape",
           "natural_frequencies", "uniform_modes"]

#: Highest mode number (and largest ``n_modes``) accepted: beyond it βL ~ 3e4 and the shapes are not resolved
#: by any plot or quadrature a reader would use, while 10⁶ roots would take minutes.
MAX_MODES = 10_000

#: Valid boundary names: end at x = 0, then end at x = L. "pinned" is simply supported.
BOUNDARIES = ("pinned-pinned", "clamped-free", "pinned-free", "free-free", "clamped-clamped", "clamped-pinned")

# Derivative orders fixed to zero at an end: clamped w = w' = 0, pinned
# w = w'' = 0, free w'' = w''' = 0.
_END_CONDITIONS = {"clamped": (0, 1), "pinned": (0, 2), "free": (2, 3)}

#: Rigid-body modes that the elastic roots exclude (for the record in docs and errors).
RIGID_MODES = {"pinned-free": "one rigid rotation about the pin (βL = 0)",
               "free-free": "a rigid translation and a rigid rotation (βL = 0)"}


def _boundary(boundary):
    if not isinstance(boundary, str) or boundary not in BOUNDARIES:
        raise ValueError(f"boundary must be one of {', '.join(repr(b) for b in BOUNDARIES)}; got {boundary!r}")
    return boundary


def _sech(x):
    """sech x = 2e^{-x}/(1 + e^{-2x}) for x >= 0: cosh x would overflow past x = 710."""
    e = np.exp(-x)
    return 2.0 * e / (1.0 + e * e)


def _characteristic(boundary):
    """Bounded characteristic function f(x) of x = βL and the bracket of root n (1-based)."""
    if boundary == "pinned-pinned":
        return None, None
    if boundary == "clamped-free":  # 1 + cos x cosh x = 0
        return (lambda x: np.cos(x) + _sech(x)), (lambda n: ((n - 1) * np.pi, n * np.pi))
    if boundary in ("free-free", "clamped-clamped"):  # cos x cosh x = 1, x = 0 excluded
        return (lambda x: np.cos(x) - _sech(x)), (lambda n: (n * np.pi, (n + 1) * np.pi))
    # pinned-free, clamped-pinned: tan x = tanh x, x = 0 excluded
    return (lambda x: np.sin(x) - np.cos(x) * np.tanh(x)), (lambda n: (n * np.pi, (n + 0.5) * np.pi))


def _count(value, name):
    return _v.bounded_int(value, name, 1, MAX_MODES, why="higher modes are not resolved; see beams.MAX_MODES")


def _root(boundary, n):
    """βL of elastic mode n (1-based): one Brent solve on the bracket that holds it alone."""
    if boundary == "pinned-pinned":
        return n * np.pi
    f, bracket = _characteristic(boundary)
    return brentq(f, *bracket(n), xtol=1e-15, rtol=4 * np.finfo(float).eps)


def characteristic_roots(*, boundary, n_modes):
    r"""Roots :math:`\beta L` of the first ``n_modes`` elastic modes, ascending.

    =================  ======================================  ====================
    boundary           characteristic equation                 first roots
    =================  ======================================  ====================
    pinned-pinned      :math:`\sin\beta L = 0`                 π, 2π, 3π
    clamped-free       :math:`\cos\beta L\cosh\beta L = -1`    1.875104, 4.694091
    pinned-free        :math:`\tan\beta L = \tanh\beta L`      3.926602, 7.068583
    free-free          :math:`\cos\beta L\cosh\beta L = 1`     4.730041, 7.853205
    clamped-clamped    :math:`\cos\beta L\cosh\beta L = 1`     4.730041, 7.853205
    clamped-pinned     :math:`\tan\beta L = \tanh\beta L`      3.926602, 7.068583
    =================  ======================================  ====================

    Rigid-body modes (:math:`\beta L = 0`: one for pinned-free, two for
    free-free) are excluded. Roots are found by Brent's method on a bounded
    form of each equation, to about 1e-15 relative.

    Parameters
    ----------
    boundary : str
        One of :data:`BOUNDARIES`, naming the end at x = 0 first.
    n_modes : int
        Number of elastic modes, 1 to :data:`MAX_MODES`.

    Returns
    -------
    ndarray, shape (n_modes,)

    References
    ----------
    Ganguli & Panchore (2016), Section 1.6; Blevins (1979), Table 8-1.

    Examples
    --------
    >>> [round(float(r), 6) for r in characteristic_roots(boundary="clamped-free", n_modes=3)]
    [1.875104, 4.694091, 7.854757]
    """
    boundary = _boundary(boundary)
    n_modes = _count(n_modes, "n_modes")
    if boundary == "pinned-pinned":
        return np.arange(1, n_modes + 1) * np.pi
    return np.array([_root(boundary, k) for k in range(1, n_modes + 1)])


def asymptotic_roots(*, boundary, n_modes):
    r"""Large-mode approximations of :math:`\beta L`: exact for pinned-pinned,
    :math:`(2n-1)\pi/2` for clamped-free, :math:`(2n+1)\pi/2` for free-free and
    clamped-clamped, :math:`(4n+1)\pi/4` for pinned-free and clamped-pinned.
    The error falls like :math:`e^{-\beta L}`.

    Parameters
    ----------
    boundary : str
        One of :data:`BOUNDARIES`.
    n_modes : int
        Number of elastic modes, 1 to :data:`MAX_MODES`.

    Returns
    -------
    ndarray, shape (n_modes,)

    Examples
    --------
    >>> round(float(asymptotic_roots(boundary="clamped-free", n_modes=3)[-1]), 6)
    7.853982
    """
    boundary = _boundary(boundary)
    n = np.arange(1, _count(n_modes, "n_modes") + 1)
    return {
        "pinned-pinned": n * np.pi,
        "clamped-free": (2 * n - 1) * np.pi / 2,
        "free-free": (2 * n + 1) * np.pi / 2,
        "clamped-clamped": (2 * n + 1) * np.pi / 2,
        "pinned-free": (4 * n + 1) * np.pi / 4,
        "clamped-pinned": (4 * n + 1) * np.pi / 4,
    }[boundary]


def natural_frequencies(*, boundary, n_modes, flexural_stiffness, mass_per_length, length):
    r"""Natural frequencies :math:`\omega_r = (\beta_r L)^2\sqrt{EI/(mL^4)}` in rad/s.

    Parameters
    ----------
    boundary : str
        One of :data:`BOUNDARIES`.
    n_modes : int
    flexural_stiffness : float
        EI in N·m², positive.
    mass_per_length : float
        m in kg/m, positive.
    length : float
        L in m, positive.

    Returns
    -------
    ndarray, shape (n_modes,)

    References
    ----------
    Ganguli & Panchore (2016), Eq. (1.36).

    Examples
    --------
    >>> w = natural_frequencies(boundary="pinned-pinned", n_modes=2, flexural_stiffness=1.0, mass_per_length=1.0,
    ...                         length=1.0)
    >>> [round(float(v), 6) for v in w / np.pi**2]
    [1.0, 4.0]
    """
    ei = _v.positive(_v.finite_scalar(flexural_stiffness, "flexural_stiffness"), "flexural_stiffness")
    m = _v.positive(_v.finite_scalar(mass_per_length, "mass_per_length"), "mass_per_length")
    length = _v.positive(_v.finite_scalar(length, "length"), "length")
    roots = characteristic_roots(boundary=boundary, n_modes=n_modes)
    with np.errstate(over="ignore", under="ignore"):
        # sqrt(EI/(m L^4)) as sqrt(EI)/sqrt(m)/L^2, so L^4 is never formed
        omega = np.square(roots / length) * (np.sqrt(np.float64(ei)) / np.sqrt(m))
    if not (np.all(np.isfinite(omega)) and np.all(omega > 0)):
        raise ValueError(f"the frequencies leave the float range for flexural_stiffness={ei!r}, "
                         f"mass_per_length={m!r}, length={length!r}: choose units that bring EI/(m L⁴) "
                         "within about 1e-300 to 1e300")
    return omega


def _basis(xi, lam, order):
    """Bounded basis e^{xi-lam}, e^{-xi}, cos xi, sin xi and its d^order/dxi^order."""
    xi = np.asarray(xi, dtype=float)
    return np.stack([
        np.exp(xi - lam),
        (-1.0) ** order * np.exp(-xi),
        np.cos(xi + order * np.pi / 2),
        np.sin(xi + order * np.pi / 2),
    ], axis=-1)


def _gram(lam):
    r""":math:`G_{ij} = \int_0^{\lambda} b_i b_j\,d\xi` of the bounded basis, in closed form (exact at any λ)."""
    e, c, s = np.exp(-lam), np.cos(lam), np.sin(lam)
    g01, g02, g03 = lam * e, 0.5 * (c + s - e), 0.5 * (s - c + e)
    g12, g13, g23 = 0.5 * (e * (s - c) + 1.0), 0.5 * (1.0 - e * (s + c)), 0.5 * s * s
    g00 = 0.5 * (1.0 - e * e)
    return np.array([[g00, g01, g02, g03],
                     [g01, g00, g12, g13],
                     [g02, g12, 0.5 * lam + 0.25 * np.sin(2 * lam), g23],
                     [g03, g13, g23, 0.5 * lam - 0.25 * np.sin(2 * lam)]])


def _coefficients(boundary, lam):
    """Null vector of the boundary-condition matrix, normalised and signed."""
    left, right = boundary.split("-")
    rows = [_basis(0.0, lam, k) for k in _END_CONDITIONS[left]] + [_basis(lam, lam, k) for k in _END_CONDITIONS[right]]
    _, s, vt = np.linalg.svd(np.array(rows))
    if s[-1] > 1e-8 * s[0]:  # cannot happen for a converged root; guard against misuse
        raise ConvergenceError(f"no mode at βL = {lam!r} for {boundary} (smallest singular value {s[-1]:.1e})")
    coef = vt[-1]
    # unit mean square, (1/L)∫φ² dx = (1/λ) cᵀGc = 1, with the Gram matrix in closed form (any mode number)
    coef = coef / np.sqrt(coef @ _gram(lam) @ coef / lam)
    # sign: the first derivative at x = 0 that does not vanish is positive
    for k in range(4):
        value = _basis(0.0, lam, k) @ coef
        if abs(value) > 1e-6:
            return coef if value > 0 else -coef
    raise AssertionError("unreachable: a nonzero mode has a nonzero derivative at x = 0")


def mode_shape(x, *, boundary, mode, length, derivative=0):
    r"""Elastic mode shape :math:`\phi_r(x)` (or a derivative) of a uniform beam.

    Normalization: unit mean square, :math:`\frac1L\int_0^L \phi_r^2\,dx = 1`
    (for the cantilever this is the classical
    :math:`\cosh\beta x - \cos\beta x - \sigma(\sinh\beta x - \sin\beta x)`);
    sign: the lowest derivative of :math:`\phi_r` that is nonzero at x = 0 is
    positive. Accurate to round-off for any mode number (see the module notes).

    Parameters
    ----------
    x : array_like
        Positions in [0, length].
    boundary : str
        One of :data:`BOUNDARIES`.
    mode : int
        Elastic mode number, 1 to :data:`MAX_MODES` (rigid-body modes are not counted).
    length : float
        L, positive.
    derivative : int, optional
        0 for φ, 1 for dφ/dx, 2 for d²φ/dx² (curvature), 3 for d³φ/dx³.

    Returns
    -------
    ndarray, with the shape of ``x``

    References
    ----------
    Ganguli & Panchore (2016), Eqs. (1.37)-(1.44), Figs. 1.10, 1.12, 1.14.

    Examples
    --------
    >>> round(float(mode_shape(1.0, boundary="clamped-free", mode=1, length=1.0)), 6)   # tip of mode 1
    2.0
    """
    boundary = _boundary(boundary)
    mode = _count(mode, "mode")
    length = _v.positive(_v.finite_scalar(length, "length"), "length")
    x = _v.as_float_array(x, "x")
    if np.any(x < 0) or np.any(x > length * (1 + 1e-12)):
        raise ValueError(f"x must lie in [0, length] = [0, {length:g}]")
    if isinstance(derivative, bool) or not isinstance(derivative, (int, np.integer)) or derivative not in (0, 1, 2, 3):
        raise ValueError(f"derivative must be 0, 1, 2 or 3 (an int), got {derivative!r}")
    lam = float(_root(boundary, mode))
    coef = _coefficients(boundary, lam)
    beta = lam / length
    with np.errstate(over="ignore", invalid="ignore"):
        value = (_basis(np.minimum(beta * x, lam), lam, derivative) @ coef) * np.float64(beta) ** derivative
    if not np.all(np.isfinite(value)):
        raise ValueError(f"the {derivative}th derivative overflows the float range: length={length!r} is too small "
                         "for these units")
    return value


#: Points along the beam accepted by :func:`uniform_modes` (a smooth curve needs a few hundred).
MAX_POINTS = 100_000


@dataclass(frozen=True, eq=False)
class UniformBeamModes:
    """The first elastic mode shapes of a uniform beam, sampled along it (from :func:`uniform_modes`).

    Attributes
    ----------
    boundary : str
        One of :data:`BOUNDARIES`.
    length : float
        L.
    x : ndarray, shape (n,)
        Positions from 0 to L (same unit as L).
    shapes : ndarray, shape (n, k)
        φ_r(x) of modes 1 to k, one column each, unit mean square (see :func:`mode_shape`).
    roots : ndarray, shape (k,)
        βL of each mode (dimensionless).
    """

    boundary: str
    length: float
    x: np.ndarray
    shapes: np.ndarray
    roots: np.ndarray

    def plot(self, ax=None):
        """Draw the shapes against x/L (Figs. 1.10, 1.12, 1.14) with :func:`rotorlib.plotting.beam_modes`.

        Parameters
        ----------
        ax : matplotlib Axes, optional
            Where to draw (default: a new figure).

        Returns
        -------
        matplotlib Axes
        """
        return plotting.beam_modes(self, ax=ax)


def uniform_modes(*, boundary, n_modes=3, length=1.0, points=401):
    """The first ``n_modes`` elastic mode shapes of a uniform beam at ``points`` equally spaced positions.

    Parameters
    ----------
    boundary : str
        One of :data:`BOUNDARIES`.
    n_modes : int, optional
        Number of modes, 1 to 50 (more curves than that cannot be told apart in a plot).
    length : float, optional
        L, positive.
    points : int, optional
        Positions along the beam, 2 to :data:`MAX_POINTS`.

    Returns
    -------
    UniformBeamModes
        ``x`` from 0 to L, ``shapes`` of unit mean square, ``roots`` βL.

    References
    ----------
    Ganguli & Panchore (2016), Eqs. (1.37)-(1.44), Figs. 1.10, 1.12, 1.14.

    Examples
    --------
    >>> modes = uniform_modes(boundary="clamped-free", n_modes=2, points=3)
    >>> round(float(modes.shapes[-1, 0]), 6)   # tip of the first cantilever mode
    2.0
    """
    n_modes = _v.bounded_int(n_modes, "n_modes", 1, 50, why="more curves cannot be told apart")
    points = _v.bounded_int(points, "points", 2, MAX_POINTS)
    length = _v.positive(_v.finite_scalar(length, "length"), "length")
    roots = characteristic_roots(boundary=boundary, n_modes=n_modes)
    x = np.linspace(0.0, length, points)
    shapes = np.column_stack([mode_shape(x, boundary=boundary, mode=r, length=length) for r in range(1, n_modes + 1)])
    return UniformBeamModes(boundary=_boundary(boundary), length=float(length), x=x, shapes=shapes,
                            roots=np.asarray(roots, dtype=float))
