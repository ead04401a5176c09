r"""Floquet theory (book §4.4-4.6): the transition matrix :math:`\Phi(T, 0)` of :math:`x' = A(\psi)x`, A of
period T, its multipliers and characteristic exponents, by three methods kept in one table
(:data:`METHODS`): a sixth-order Magnus product (the default), DOP853, and the book's piecewise-exponential
product (Eqs 4.23-4.28, second order)."""

import warnings
from dataclasses import dataclass

import numpy as np
import scipy.integrate

from .. import _quadrature, plotting
from .. import _validation as _v
from ..exceptions import ConvergenceError
from ..periodic import PERIODICITY_RTOL, PeriodicSystem, as_system
from ._callback import call_matrix
from ._expm import expm_stack
from .eigen import TOLERANCE

__all__ = ["BLOCK_FLOATS", "DEFAULT_STEPS", "MAGNUS_START", "MAGNUS_TOLERANCE", "MAX_STEPS", "METHODS",
           "FloquetResult", "floquet"]

#: Most pieces of the Magnus and piecewise-exponential methods.
MAX_STEPS = 1_000_000
#: Pieces of the piecewise-exponential method when ``n_steps`` is None.
DEFAULT_STEPS = 256
#: Fewest pieces of the adaptive Magnus method, and the error of Φ (relative to max(1, max|Φ|)) it aims at.
MAGNUS_START, MAGNUS_TOLERANCE = 16, 1e-12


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

        Returns
        -------
        matplotlib Axes
        """
        return plotting.floquet_multipliers(self, ax=ax)


def _resolve(system, period):
    if isinstance(system, PeriodicSystem):
        if period is not None:
            period = _v.positive(_v.finite_scalar(period, "period"), "period")
            if not np.isclose(period, system.period, rtol=1e-12, atol=0.0):
                raise ValueError(f"period must be None or the system's own period {system.period:g}, got {period:g}")
        return system.state_matrix, system.period, True
    if not callable(system):
        as_system(system, alternative="a callable psi -> A(psi)")
    if period is None:
        raise ValueError("period must be given when system is a callable psi -> A(psi)")
    period = _v.bounded(period, "period", 1e-9, 1e9)
    _check_periodic(system, period)
    return system, period, False


def _check_periodic(func, period):
    """Refuse a callable A(ψ) that does not repeat with ``period`` (as :class:`~rotorlib.periodic.PeriodicSystem`
    does for its coefficients, to the same relative tolerance, on fewer samples: a callable is called per point)."""
    base = period * _v.spread_fractions(8)
    shape = call_matrix(func, 0.0, "system", "psi").shape
    here = [call_matrix(func, float(p), "system", "psi", shape) for p in base]
    there = [call_matrix(func, float(p + period), "system", "psi", shape) for p in base]
    _v.repeats("system(psi)", base, here, there, period, PERIODICITY_RTOL)


def _evaluate(func, points, vectorised, n):
    """A at every point: one call for a PeriodicSystem, one checked call per point for a callable."""
    if vectorised:
        a = np.asarray(func(points), dtype=float).reshape(len(points), n, n)
        if not np.isfinite(a).all():
            bad = points[~np.isfinite(a).all(axis=(1, 2))][0]
            raise ValueError(f"system returned a value that is not finite at psi = {bad:g}")
        return a
    return np.array([call_matrix(func, float(p), "system", "psi", (n, n)) for p in points])


def _product(pieces):
    """E_K ... E_2 E_1 of pieces = [E_1, ..., E_K], multiplied pairwise (log2 K batched products)."""
    while len(pieces) > 1:
        if len(pieces) % 2:
            pieces = np.concatenate([pieces, np.eye(pieces.shape[-1])[None]])
        pieces = pieces[1::2] @ pieces[0::2]
    return pieces[0]


#: Largest block of pieces held at once (about this many n × n matrices, times ten, are in memory).
BLOCK_FLOATS = 2_000_000


def _transition(pieces_of, period, n_steps, n):
    """Φ = E_K ... E_1 with the pieces made block by block: ``pieces_of(first, count, h)`` gives E of pieces
    first ... first + count - 1 of length h."""
    h = period / n_steps
    block = max(1, min(100_000, BLOCK_FLOATS // (n * n)))   # and at most 300000 azimuths per call
    phi = np.eye(n)
    for first in range(0, n_steps, block):
        phi = _product(pieces_of(first, min(block, n_steps - first), h)) @ phi
    return phi


def _commutator(x, y):
    return x @ y - y @ x


def _gauss_times(first, count, h, n_points):
    """The ``n_points`` Gauss-Legendre times of pieces first ... first + count - 1 of length h, point by point:
    shape (n_points, count)."""
    return _quadrature.over_elements((first + np.arange(count + 1)) * h, n_points)[0].T


def _magnus_pieces(func, first, count, h, vectorised, n):
    r"""exp(Ω_k) of each piece, Ω the sixth-order Magnus step on three Gauss nodes.

    Blanes, Casas, Oteo & Ros, Phys. Rep. 470 (2009) 151-238, Eq. (253): with :math:`A_i = A(t_k + c_i h)`,
    :math:`\alpha_1 = hA_2`, :math:`\alpha_2 = \frac{\sqrt{15}h}{3}(A_3 - A_1)`,
    :math:`\alpha_3 = \frac{10h}{3}(A_3 - 2A_2 + A_1)`, :math:`C_1 = [\alpha_1, \alpha_2]`,
    :math:`C_2 = -\frac1{60}[\alpha_1, 2\alpha_3 + C_1]` and
    :math:`\Omega = \alpha_1 + \frac{\alpha_3}{12} + \frac1{240}[-20\alpha_1 - \alpha_3 + C_1, \alpha_2 + C_2]`.
    """
    a = _evaluate(func, _gauss_times(first, count, h, 3).ravel(), vectorised, n).reshape(3, count, n, n)
    a1, a2, a3 = a
    alpha1 = h * a2
    alpha2 = (np.sqrt(15.0) * h / 3.0) * (a3 - a1)
    alpha3 = (10.0 * h / 3.0) * (a3 - 2.0 * a2 + a1)
    c1 = _commutator(alpha1, alpha2)
    c2 = -_commutator(alpha1, 2.0 * alpha3 + c1) / 60.0
    omega = alpha1 + alpha3 / 12.0 + _commutator(-20.0 * alpha1 - alpha3 + c1, alpha2 + c2) / 240.0
    return expm_stack(omega)


def _piecewise_pieces(func, first, count, h, vectorised, n):
    """exp(h Ā_k) of each piece, Ā_k the 2-point Gauss-Legendre average of A over it (the book's method)."""
    a = _evaluate(func, _gauss_times(first, count, h, 2).ravel(), vectorised, n)
    return expm_stack(h * 0.5 * (a[:count] + a[count:]))


def _dop853(func, period, vectorised, n, a0, n_steps):
    def rhs(psi, y):
        a = call_matrix(func, float(psi), "system", "psi", (n, n))
        return (a @ y.reshape(n, n)).ravel()

    sol = scipy.integrate.solve_ivp(rhs, (0.0, period), np.eye(n).ravel(), method="DOP853", rtol=1e-12, atol=1e-14)
    if not sol.success:
        raise ConvergenceError(f"DOP853 failed over the period: {sol.message}")
    return sol.y[:, -1].reshape(n, n), None


def _magnus(func, period, vectorised, n, a0, n_steps):
    if n_steps is None:
        return _adaptive_magnus(func, period, vectorised, n, a0)
    return _transition(lambda first, count, h: _magnus_pieces(func, first, count, h, vectorised, n),
                       period, n_steps, n), n_steps


def _piecewise_exponential(func, period, vectorised, n, a0, n_steps):
    n_steps = DEFAULT_STEPS if n_steps is None else n_steps
    return _transition(lambda first, count, h: _piecewise_pieces(func, first, count, h, vectorised, n),
                       period, n_steps, n), n_steps


def _adaptive_magnus(func, period, vectorised, n, a0):
    r"""Sixth-order Magnus with K raised until the estimated error of Φ is below MAGNUS_TOLERANCE.

    Two results with K and K' = rK pieces estimate the error of the finer one as
    :math:`|\Phi_{K'} - \Phi_K| / (r^6 - 1)` (Richardson, the method being of order 6). It is trusted only once
    the two already agree to 1e-4 (an extrapolation from an unresolved K is not): until then K doubles, after
    that the next K is the one the estimate predicts (times 1.2, 2 to 8 times the last). When the differences
    stop shrinking (round-off: the solution grows and cancels within the period), the last Φ is returned with
    a RuntimeWarning giving the accuracy reached.
    """
    norm = float(np.max(np.abs(np.linalg.eigvals(a0))))
    k = max(MAGNUS_START, int(np.ceil(2.0 * period * norm)))   # h·ρ(A) ≤ 1/2 at ψ = 0; the estimate does the rest
    if k > MAX_STEPS:
        raise ValueError(f"system is too fast for its period: ρ(A(0)) = {norm:.3g} over period T = {period:.3g} needs "
                         f"at least 2 T ρ = {k:.3g} Magnus pieces, more than MAX_STEPS = {MAX_STEPS}; a transition "
                         "matrix over so many oscillations is not computed (shorten the period or rescale the system)")
    previous, previous_k, estimate, last_change = None, None, np.inf, np.inf

    def pieces(first, count, h):
        return _magnus_pieces(func, first, count, h, vectorised, n)

    while k <= MAX_STEPS:
        phi = _transition(pieces, period, k, n)
        if not np.isfinite(phi).all():
            raise ValueError("the transition matrix overflows the float range: the system grows too fast over a "
                             "period")
        scale = max(1.0, float(np.max(np.abs(phi))))
        if previous is not None:
            change = float(np.max(np.abs(phi - previous)))
            estimate = change / ((k / previous_k) ** 6 - 1.0)
            if estimate <= MAGNUS_TOLERANCE * scale and change <= 1e-4 * scale:
                return phi, k
            if change <= 1e-4 * scale and change > 0.5 * last_change:
                warnings.warn(f"floquet: the Magnus transition matrix stops improving at {change / scale:.1e} of "
                              f"max|Φ| with {k} pieces (round-off: the solution grows and cancels within the period), "
                              f"short of {MAGNUS_TOLERANCE:g}", RuntimeWarning, stacklevel=4)
                return phi, k
            last_change = change
        trusted = previous is not None and change <= 1e-4 * scale
        previous, previous_k = phi, k
        grow = 1.2 * (estimate / (MAGNUS_TOLERANCE * scale)) ** (1.0 / 6.0) if trusted else 2.0
        k = int(np.ceil(k * min(max(grow, 2.0), 8.0) / 8.0) * 8)
    raise ConvergenceError(f"the Magnus transition matrix did not settle within {MAX_STEPS} pieces (ρ(A(0)) = "
                           f"{norm:.3g}, estimated error {estimate:.3g} against {MAGNUS_TOLERANCE:g}): A(psi) is too "
                           "large or varies too fast for one period to be resolved")


def floquet(system, *, period=None, method="magnus", n_steps=None):
    r"""Floquet analysis of :math:`x' = A(\psi) x`, A of period T: transition matrix, multipliers, exponents.

    Three ways to the transition matrix :math:`\Phi(T, 0)`:

    * ``"magnus"`` (default): the period in K pieces, on each the sixth-order Magnus exponential of A at three
      Gauss-Legendre points (Blanes et al. 2009, Eq. 253), :math:`\Phi = e^{\Omega_K}\cdots e^{\Omega_1}`; global
      error O(h⁶). With ``n_steps=None`` K starts at max(16, 2T·ρ(A(0))) (ρ the spectral radius) and grows
      until the Richardson estimate of the error of Φ, from the last two K, is below 1e-12 of max(1, max|Φ|);
      the pieces used are in the result's ``n_steps``. :math:`\det\Phi` is exactly the exponential of the Gauss
      quadrature of tr A.
    * ``"dop853"``: :math:`\Phi' = A(\psi)\Phi`, :math:`\Phi(0) = I` integrated over one period with
      ``scipy.integrate.solve_ivp`` (DOP853, rtol 1e-12, atol 1e-14, all columns at once); a second, independent
      method, slower because A is called one azimuth at a time.
    * ``"piecewise-exponential"``: the book's method (Eqs 4.23-4.28): K pieces of length h, A replaced on each by
      its 2-point Gauss-Legendre average :math:`\bar A_k`, :math:`\Phi = e^{h\bar A_K}\cdots e^{h\bar A_1}`;
      neglecting the commutators of A within a piece leaves a global error O(h²): second order.

    Parameters
    ----------
    system : PeriodicSystem or callable
        A :class:`rotorlib.periodic.PeriodicSystem` (its ``.state_matrix(psi)`` and ``.period`` are used), or a
        callable ψ -> A(ψ) returning a real finite n × n matrix.
    period : float, optional
        T in [1e-9, 1e9]; required for a callable, None (or the same value) for a PeriodicSystem.
    method : {"magnus", "dop853", "piecewise-exponential"}
        How Φ is computed (see above).
    n_steps : int, optional
        Pieces K, 1 to 1000000: for ``"magnus"`` None means chosen adaptively as above; for
        ``"piecewise-exponential"`` None means 256. Refused with ``"dop853"``, which chooses its own steps.

    Returns
    -------
    FloquetResult

    Raises
    ------
    ConvergenceError
        If DOP853 fails over the period, or the adaptive Magnus pieces do not settle by 1000000 (a
        :class:`~rotorlib.exceptions.ConvergenceError`, both a RuntimeError and a ValueError).

    Warns
    -----
    RuntimeWarning
        If the adaptive Magnus result stops improving short of its target (round-off: the solution grows and
        cancels within the period); the message gives the accuracy reached.

    Examples
    --------
    >>> import numpy as np
    >>> r = floquet(lambda psi: np.array([[-0.5]]), period=2.0)
    >>> round(float(r.multipliers[0].real), 6), round(float(r.exponents[0].real), 6)
    (0.367879, -0.5)
    """
    method = _v.choice(method, "method", METHODS)
    func, period, vectorised = _resolve(system, period)
    if method == "dop853" and n_steps is not None:
        raise ValueError("n_steps applies to methods 'magnus' and 'piecewise-exponential' only; "
                         "'dop853' chooses its own steps (leave n_steps=None)")
    if n_steps is not None:
        n_steps = _v.bounded_int(n_steps, "n_steps", 1, MAX_STEPS)
    a0 = call_matrix(func, 0.0, "system", "psi")
    n = a0.shape[0]
    with np.errstate(over="ignore", invalid="ignore"):
        phi, n_steps = _METHODS[method](func, period, vectorised, n, a0, n_steps)
    if not np.isfinite(phi).all():
        raise ValueError("the transition matrix overflows the float range: the system grows too fast over a period")
    multipliers = np.linalg.eigvals(phi).astype(complex)
    multipliers = multipliers[np.lexsort((-multipliers.imag, -np.round(np.abs(multipliers), 12)))]
    return FloquetResult(transition_matrix=phi, multipliers=multipliers, period=float(period), method=method,
                         n_steps=n_steps, tolerance=TOLERANCE)


#: The Floquet methods: name -> ``method(func, period, vectorised, n, a0, n_steps) -> (Φ, n_steps)``.
_METHODS = {"magnus": _magnus, "dop853": _dop853, "piecewise-exponential": _piecewise_exponential}
#: Floquet methods (the first is the default).
METHODS = tuple(_METHODS)
