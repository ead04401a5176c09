r"""Stability of linear systems: constant-coefficient eigenanalysis, root loci and Floquet theory (book Ch. 4).

* :func:`state_matrix` -- :math:`M q'' + C q' + K q = 0` as :math:`x' = A x`, :math:`x = (q, q')` (Eqs 4.8-4.10).
* :func:`eigen_stability` -- eigenvalues of a constant A: damping rates, frequencies, damping ratios (§4.2-4.3).
* :func:`root_locus` -- eigenvalues of A(p) along a parameter, *tracked* by continuity (not re-sorted).
* :func:`floquet` -- the transition matrix :math:`\Phi(T, 0)` of a periodic :math:`A(\psi)`, its multipliers and
  characteristic exponents (§4.4-4.6), by DOP853 (default, accurate) or the book's piecewise-exponential product
  (Eqs 4.23-4.28, second order).
"""

import numpy as np
import scipy.integrate
import scipy.linalg
import scipy.optimize

from . import _validation as _v
from .results import EigenStability, FloquetResult, RootLocus

__all__ = ["eigen_stability", "floquet", "root_locus", "state_matrix"]

#: Largest state dimension accepted (a dense eigen-problem or 2n² ODEs per step beyond this is not this module's job).
MAX_STATES = 2000
#: Most parameter values of a root locus, and most pieces of the piecewise-exponential method.
MAX_PARAMETER_VALUES = 100_000
MAX_STEPS = 1_000_000
#: Pieces of the piecewise-exponential method when ``n_steps`` is None.
DEFAULT_STEPS = 256
#: Floquet methods.
METHODS = ("dop853", "piecewise-exponential")
#: Relative tolerance of the stability decisions (see :class:`~rotorlib.results.EigenStability`).
TOLERANCE = 1e-10


def _square(value, name):
    array = _v.as_float_array(value, name)
    if array.ndim == 0:
        array = array.reshape(1, 1)
    if array.ndim != 2 or array.shape[0] != array.shape[1] or array.shape[0] == 0:
        raise ValueError(f"{name} must be a number or a non-empty square matrix, got shape {array.shape}")
    if array.shape[0] > MAX_STATES:
        raise ValueError(f"{name} must have at most {MAX_STATES} rows, got {array.shape[0]}")
    return array


def state_matrix(mass, damping, stiffness):
    r"""The first-order matrix of :math:`M q'' + C q' + K q = 0`: :math:`x' = A x` with :math:`x = (q, q')`.

    .. math::
        A = \begin{bmatrix} 0 & I \\ -M^{-1}K & -M^{-1}C \end{bmatrix},

    :math:`M^{-1}[K\;C]` obtained by solving with M (never inverting it).

    Parameters
    ----------
    mass : float or array_like, shape (n, n)
        M, nonsingular (its smallest singular value above 1e-12 of its largest).
    damping : float or array_like, shape (n, n)
        C.
    stiffness : float or array_like, shape (n, n)
        K.

    Returns
    -------
    ndarray, shape (2n, 2n)

    Examples
    --------
    >>> state_matrix(1.0, 0.2, 4.0)
    array([[ 0. ,  1. ],
           [-4. , -0.2]])
    """
    m, c, k = _square(mass, "mass"), _square(damping, "damping"), _square(stiffness, "stiffness")
    if not m.shape == c.shape == k.shape:
        raise ValueError(f"mass, damping and stiffness must have one shape, got {m.shape}, {c.shape} and {k.shape}")
    sv = np.linalg.svd(m, compute_uv=False)
    if not sv[-1] > 1e-12 * sv[0]:
        raise ValueError(f"mass must be nonsingular, its smallest singular value is {sv[-1]:.3g} "
                         f"(largest {sv[0]:.3g})")
    n = m.shape[0]
    lower = -np.linalg.solve(m, np.concatenate([k, c], axis=1))
    return np.block([[np.zeros((n, n)), np.eye(n)], [lower]])


def _sorted(eigenvalues):
    """Decreasing real part, then decreasing imaginary part (real parts equal to 1e-9 of the largest |λ| tie)."""
    scale = max(1.0, float(np.max(np.abs(eigenvalues)))) if eigenvalues.size else 1.0
    real = np.round(eigenvalues.real / scale, 9)
    return eigenvalues[np.lexsort((-eigenvalues.imag, -real))]


def eigen_stability(state):
    r"""Eigenvalues of a constant state matrix and the stability they imply (book §4.2-4.3).

    Parameters
    ----------
    state : float or array_like, shape (n, n)
        The constant matrix A of :math:`x' = A x` (for example from :func:`state_matrix`).

    Returns
    -------
    EigenStability
        Eigenvalues sorted by decreasing real part, then by decreasing imaginary part (real parts that agree
        to 1e-9 of max(1, max|λ|) count as equal, so a conjugate pair lists +iω first).

    Examples
    --------
    >>> r = eigen_stability(state_matrix(1.0, 0.2, 4.0))
    >>> r.is_stable, round(float(r.frequencies[0]), 4)
    (True, 1.9975)
    """
    a = _square(state, "state")
    eigenvalues = _sorted(np.linalg.eigvals(a).astype(complex))
    return EigenStability(eigenvalues=eigenvalues, tolerance=TOLERANCE)


def _call_matrix(build, arg, name, what, shape=None):
    try:
        out = np.asarray(build(arg))
    except (TypeError, ValueError) as exc:
        raise type(exc)(f"{name} failed at {what} = {arg!r}: {exc}") from exc
    if out.dtype == object or not (np.issubdtype(out.dtype, np.integer) or np.issubdtype(out.dtype, np.floating)):
        raise TypeError(f"{name} must return a real square matrix, got dtype {out.dtype} at {what} = {arg:g}")
    out = out.astype(float)
    if out.ndim == 0 and shape is None:
        out = out.reshape(1, 1)
    if shape is None:
        if out.ndim != 2 or out.shape[0] != out.shape[1] or out.shape[0] == 0 or out.shape[0] > MAX_STATES:
            raise ValueError(f"{name} must return a non-empty square matrix (at most {MAX_STATES} rows), "
                             f"got shape {out.shape} at {what} = {arg:g}")
    elif out.shape != shape:
        raise ValueError(f"{name} must return shape {shape} at every {what}, got {out.shape} at {what} = {arg:g}")
    if not np.isfinite(out).all():
        raise ValueError(f"{name} returned a value that is not finite at {what} = {arg:g}")
    return out


def root_locus(build, parameter_values):
    r"""Eigenvalues of A(p) along a parameter, tracked by continuity.

    At the first value the eigenvalues are sorted as by :func:`eigen_stability`; at each next value they are
    matched to the previous ones by the assignment that minimises the sum of distances
    :math:`|\lambda_i(p_{k}) - \hat\lambda_j|` (``scipy.optimize.linear_sum_assignment``), where
    :math:`\hat\lambda_j` is branch j at the previous value, linearly extrapolated from the two previous values
    (from the second step on). The extrapolation carries a branch straight through a crossing, even one that
    falls exactly on a grid point, where two branches meet with equal distances; a fine enough parameter grid is
    the caller's part.

    Parameters
    ----------
    build : callable
        ``build(p)`` returns the state matrix (n × n, real, finite, one shape for every p).
    parameter_values : array_like, shape (m,)
        The parameter values, 1 to 100000 finite numbers, in the order the branches are followed.

    Returns
    -------
    RootLocus

    Examples
    --------
    >>> r = root_locus(lambda c: state_matrix(1.0, c, 1.0), [0.0, 1.0, 3.0])
    >>> r.eigenvalues.shape
    (3, 2)
    """
    if not callable(build):
        raise TypeError(f"build must be callable (p -> state matrix), got {_v._describe(build)}")
    values = _v.as_float_array(parameter_values, "parameter_values")
    if values.ndim == 0:
        values = values.reshape(1)
    if values.ndim != 1 or values.size == 0 or values.size > MAX_PARAMETER_VALUES:
        raise ValueError(f"parameter_values must be a 1-D array of 1 to {MAX_PARAMETER_VALUES} values, "
                         f"got shape {values.shape}")
    first = _call_matrix(build, values[0], "build", "p")
    rows = [_sorted(np.linalg.eigvals(first).astype(complex))]
    for p in values[1:]:
        lam = np.linalg.eigvals(_call_matrix(build, p, "build", "p", first.shape)).astype(complex)
        guess = rows[-1] if len(rows) < 2 else 2.0 * rows[-1] - rows[-2]
        cost = np.abs(guess[:, None] - lam[None, :])
        _, col = scipy.optimize.linear_sum_assignment(cost)
        rows.append(lam[col])
    return RootLocus(parameter_values=values, eigenvalues=np.array(rows))


def _resolve(system, period):
    from .periodic import PeriodicSystem

    if isinstance(system, PeriodicSystem):
        if period is not None:
            period = _v.positive(_v.finite_scalar(period, "period"), "period")
            if not np.isclose(period, system.period, rtol=1e-12, atol=0.0):
                raise ValueError(f"period must be None or the system's own period {system.period:g}, got {period:g}")
        return system.state_matrix, system.period, True
    if not callable(system):
        raise TypeError(f"system must be a rotorlib.periodic.PeriodicSystem or a callable psi -> A(psi), "
                        f"got {_v._describe(system)}")
    if period is None:
        raise ValueError("period must be given when system is a callable psi -> A(psi)")
    period = _v.finite_scalar(period, "period")
    if period <= 0:
        raise ValueError(f"period must be positive, got {period!r}")
    return system, period, False


def floquet(system, period=None, *, method="dop853", n_steps=None):
    r"""Floquet analysis of :math:`x' = A(\psi) x`, A of period T: transition matrix, multipliers, exponents.

    ``"dop853"`` (default) integrates :math:`\Phi' = A(\psi)\Phi`, :math:`\Phi(0) = I` over one period with
    ``scipy.integrate.solve_ivp`` (DOP853, rtol 1e-12, atol 1e-14, all columns at once). The book's
    ``"piecewise-exponential"`` (Eqs 4.23-4.28) cuts the period into K = ``n_steps`` pieces of length h,
    replaces A on each by its 2-point Gauss-Legendre average :math:`\bar A_k` and takes
    :math:`\Phi = e^{h\bar A_K}\cdots e^{h\bar A_1}` (``scipy.linalg.expm``); neglecting the commutators of A
    within a piece leaves a global error O(h²): second order.

    Parameters
    ----------
    system : PeriodicSystem or callable
        A :class:`rotorlib.periodic.PeriodicSystem` (its ``.state_matrix(psi)`` and ``.period`` are used), or a
        callable ψ -> A(ψ) returning a real finite n × n matrix.
    period : float, optional
        T > 0; required for a callable, None (or the same value) for a PeriodicSystem.
    method : {"dop853", "piecewise-exponential"}
        Integration method.
    n_steps : int, optional
        Pieces K of ``"piecewise-exponential"``, 1 to 1000000 (default 256). Refused with ``"dop853"``, which
        chooses its own steps.

    Returns
    -------
    FloquetResult

    Raises
    ------
    RuntimeError
        If DOP853 fails to integrate over the period.

    Examples
    --------
    >>> r = floquet(lambda psi: np.array([[-0.5]]), period=2.0)
    >>> round(float(r.multipliers[0].real), 6), round(float(r.exponents[0].real), 6)
    (0.367879, -0.5)
    """
    method = _v.choice(method, "method", METHODS)
    func, period, vectorised = _resolve(system, period)
    if method == "dop853":
        if n_steps is not None:
            raise ValueError("n_steps applies to method 'piecewise-exponential' only; "
                             "'dop853' chooses its own steps (leave n_steps=None)")
    else:
        n_steps = DEFAULT_STEPS if n_steps is None else _v.bounded_int(n_steps, "n_steps", 1, MAX_STEPS)
    a0 = _call_matrix(func, 0.0, "system", "psi")
    n = a0.shape[0]
    if method == "dop853":
        def rhs(psi, y):
            a = _call_matrix(func, float(psi), "system", "psi", (n, n))
            return (a @ y.reshape(n, n)).ravel()

        sol = scipy.integrate.solve_ivp(rhs, (0.0, period), np.eye(n).ravel(), method="DOP853",
                                        rtol=1e-12, atol=1e-14)
        if not sol.success:
            raise RuntimeError(f"DOP853 failed over the period: {sol.message}")
        phi = sol.y[:, -1].reshape(n, n)
    else:
        h = period / n_steps
        mid = (np.arange(n_steps) + 0.5) * h
        offset = h / (2.0 * np.sqrt(3.0))
        points = np.concatenate([mid - offset, mid + offset])
        if vectorised:
            a = func(points)
        else:
            a = np.array([_call_matrix(func, float(p), "system", "psi", (n, n)) for p in points])
        average = 0.5 * (a[:n_steps] + a[n_steps:])
        pieces = scipy.linalg.expm(h * average)
        phi = np.eye(n)
        for piece in pieces:
            phi = piece @ phi
    if not np.isfinite(phi).all():
        raise ValueError("the transition matrix overflows the float range: the system grows too fast over a period")
    multipliers = np.linalg.eigvals(phi).astype(complex)
    multipliers = multipliers[np.lexsort((-multipliers.imag, -np.round(np.abs(multipliers), 12)))]
    return FloquetResult(transition_matrix=phi, multipliers=multipliers, period=float(period), method=method,
                         tolerance=TOLERANCE)
