r"""Stability of linear systems: constant-coefficient eigenanalysis, root loci and Floquet theory (book Ch. 4).

* :func:`state_matrix` -- :math:`M q'' + C q' + K q = 0` as :math:`x' = A x`, :math:`x = (q, q')` (Eqs 4.8-4.10).
* :func:`eigen_stability` -- eigenvalues of a constant A: damping rates, frequencies, damping ratios (§4.2-4.3).
* :func:`root_locus` -- eigenvalues of A(p) along a parameter, *tracked* by continuity (not re-sorted).
* :func:`instability_onset` -- the first parameter value at which a Floquet analysis turns unstable.
* :func:`floquet` -- the transition matrix :math:`\Phi(T, 0)` of a periodic :math:`A(\psi)`, its multipliers and
  characteristic exponents (§4.4-4.6), by a sixth-order Magnus product (default), DOP853, or the book's
  piecewise-exponential product (Eqs 4.23-4.28, second order).
"""

import itertools
import math
import warnings

import numpy as np
import scipy.integrate
import scipy.optimize

from . import _validation as _v
from .periodic import PERIODICITY_RTOL, PeriodicSystem
from .results import EigenStability, FloquetResult, RootLocus, StabilityOnset

__all__ = ["eigen_stability", "floquet", "instability_onset", "root_locus", "state_matrix"]

#: Largest state dimension accepted (a dense eigen-problem or 2n² ODEs per step beyond this is not this module's job).
MAX_STATES = 2000
#: Most parameter values of a root locus, and most pieces of the piecewise-exponential method.
MAX_PARAMETER_VALUES = 100_000
MAX_STEPS = 1_000_000
#: Most samples of an onset search (each a Floquet analysis): split a longer search into intervals.
MAX_ONSET_SAMPLES = 2000
#: Pieces of the piecewise-exponential method when ``n_steps`` is None.
DEFAULT_STEPS = 256
#: Fewest pieces of the adaptive Magnus method, and the error of Φ (relative to max(1, max|Φ|)) it aims at.
MAGNUS_START, MAGNUS_TOLERANCE = 16, 1e-12
#: Floquet methods (the first is the default).
METHODS = ("magnus", "dop853", "piecewise-exponential")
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
    with np.errstate(over="ignore", invalid="ignore"):
        lower = -np.linalg.solve(m, np.concatenate([k, c], axis=1))
    if not np.isfinite(lower).all():
        raise ValueError("damping and stiffness are too large against mass: M^-1 [K C] overflows the float range "
                         f"(largest |mass| {sv[0]:.3g})")
    return np.block([[np.zeros((n, n)), np.eye(n)], [lower]])


def _sorted(eigenvalues):
    """Decreasing real part, then decreasing imaginary part (real parts equal to 1e-9 of the largest ``|λ|`` tie)."""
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
    with np.errstate(over="ignore", invalid="ignore"):
        eigenvalues = np.linalg.eigvals(a).astype(complex)
    if not np.isfinite(eigenvalues).all():
        raise ValueError(f"state is too large for its eigenvalues to be computed (largest entry "
                         f"{np.max(np.abs(a)):.3g}): scale the problem")
    eigenvalues = _sorted(eigenvalues)
    return EigenStability(eigenvalues=eigenvalues, tolerance=TOLERANCE)


def _rewrapped(exc, message):
    """``exc``'s type with ``message`` (its base TypeError/ValueError/RuntimeError if that type needs more)."""
    try:
        return type(exc)(message)
    except Exception:   # a subclass whose constructor wants other arguments
        base = next(t for t in (TypeError, ValueError, RuntimeError) if isinstance(exc, t))
        return base(message)


def _call_matrix(build, arg, name, what, shape=None):
    try:
        raw = build(arg)
    except (TypeError, ValueError) as exc:
        raise _rewrapped(exc, f"{name} failed at {what} = {float(arg):g}: {exc}") from exc
    try:
        out = np.asarray(raw)
    except ValueError as exc:   # a ragged nested list
        raise TypeError(f"{name} must return a real square matrix, got {_v.describe(raw)} at {what} = "
                        f"{float(arg):g}") from exc
    if out.dtype == object or not (np.issubdtype(out.dtype, np.integer) or np.issubdtype(out.dtype, np.floating)):
        raise TypeError(f"{name} must return a real square matrix, got dtype {out.dtype} at {what} = {arg:g}")
    out = out.astype(float)
    if out.ndim == 0 and shape in (None, (1, 1)):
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
        raise TypeError(f"build must be callable (p -> state matrix), got {_v.describe(build)}")
    values = _v.as_float_array(parameter_values, "parameter_values")
    if values.ndim == 0:
        values = values.reshape(1)
    if values.ndim != 1 or values.size == 0 or values.size > MAX_PARAMETER_VALUES:
        raise ValueError(f"parameter_values must be a 1-D array of 1 to {MAX_PARAMETER_VALUES} values, "
                         f"got shape {values.shape}")
    first = _call_matrix(build, values[0], "build", "p")
    rows = [eigen_stability(first).eigenvalues]
    for p in values[1:]:
        lam = np.linalg.eigvals(_call_matrix(build, p, "build", "p", first.shape)).astype(complex)
        guess = rows[-1] if len(rows) < 2 else 2.0 * rows[-1] - rows[-2]
        cost = np.abs(guess[:, None] - lam[None, :])
        _, col = scipy.optimize.linear_sum_assignment(cost)
        rows.append(lam[col])
    return RootLocus(parameter_values=values, eigenvalues=np.array(rows))


def _resolve(system, period):
    if isinstance(system, PeriodicSystem):
        if period is not None:
            period = _v.positive(_v.finite_scalar(period, "period"), "period")
            if not np.isclose(period, system.period, rtol=1e-12, atol=0.0):
                raise ValueError(f"period must be None or the system's own period {system.period:g}, got {period:g}")
        return system.state_matrix, system.period, True
    if not callable(system):
        raise TypeError(f"system must be a rotorlib.periodic.PeriodicSystem or a callable psi -> A(psi), "
                        f"got {_v.describe(system)}")
    if period is None:
        raise ValueError("period must be given when system is a callable psi -> A(psi)")
    period = _v.bounded(period, "period", 1e-9, 1e9)
    _check_periodic(system, period)
    return system, period, False


def _check_periodic(func, period):
    """Refuse a callable A(ψ) that does not repeat with ``period`` (as :class:`~rotorlib.periodic.PeriodicSystem`
    does for its coefficients, to the same relative tolerance, on fewer samples: a callable is called per point)."""
    base = period * _v.spread_fractions(8)
    shape = _call_matrix(func, 0.0, "system", "psi").shape
    here = [_call_matrix(func, float(p), "system", "psi", shape) for p in base]
    there = [_call_matrix(func, float(p + period), "system", "psi", shape) for p in base]
    _v.repeats("system(psi)", base, here, there, period, PERIODICITY_RTOL)


def _evaluate(func, points, vectorised, n):
    """A at every point: one call for a PeriodicSystem, one checked call per point for a callable."""
    if vectorised:
        a = np.asarray(func(points), dtype=float).reshape(len(points), n, n)
        if not np.isfinite(a).all():
            bad = points[~np.isfinite(a).all(axis=(1, 2))][0]
            raise ValueError(f"system returned a value that is not finite at psi = {bad:g}")
        return a
    return np.array([_call_matrix(func, float(p), "system", "psi", (n, n)) for p in points])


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


#: Padé [13/13] coefficients and the 1-norm bound of scaling and squaring (Higham, SIAM J. Matrix Anal. Appl. 26
#: (2005) 1179-1193, Table 2.3 and Eq. 2.3).
_PADE13 = (64764752532480000.0, 32382376266240000.0, 7771770303897600.0, 1187353796428800.0, 129060195264000.0,
           10559470521600.0, 670442572800.0, 33522128640.0, 1323241920.0, 40840800.0, 960960.0, 16380.0, 182.0, 1.0)
_THETA13 = 5.371920351148152


def _expm_stack(x):
    """exp of every matrix of a stack (K, n, n): Padé [13/13] with one scaling and squaring for the whole stack.

    ``scipy.linalg.expm`` loops over a stack in Python (~100 µs per small matrix); this is a handful of batched
    products and one batched solve. The scaling brings the largest 1-norm below θ13, where the [13/13] Padé
    approximant is accurate to the unit round-off (Higham 2005); smaller members are only more accurate.
    """
    norm = float(np.max(np.abs(x).sum(axis=-2))) if x.size else 0.0
    squarings = max(0, math.ceil(math.log2(norm / _THETA13))) if norm > _THETA13 else 0
    x = x / 2.0**squarings
    b = _PADE13
    eye = np.broadcast_to(np.eye(x.shape[-1]), x.shape)
    x2 = x @ x
    x4 = x2 @ x2
    x6 = x4 @ x2
    u = x @ (x6 @ (b[13] * x6 + b[11] * x4 + b[9] * x2) + b[7] * x6 + b[5] * x4 + b[3] * x2 + b[1] * eye)
    v = x6 @ (b[12] * x6 + b[10] * x4 + b[8] * x2) + b[6] * x6 + b[4] * x4 + b[2] * x2 + b[0] * eye
    r = np.linalg.solve(v - u, v + u)
    for _ in range(squarings):
        r = r @ r
    return r


def _commutator(x, y):
    return x @ y - y @ x


#: Gauss-Legendre nodes on [0, 1] of the sixth-order Magnus step.
_GAUSS3 = 0.5 + np.array([-1.0, 0.0, 1.0]) * np.sqrt(15.0) / 10.0


def _magnus_pieces(func, first, count, h, vectorised, n):
    r"""exp(Ω_k) of each piece, Ω the sixth-order Magnus step on three Gauss nodes.

    Blanes, Casas, Oteo & Ros, Phys. Rep. 470 (2009) 151-238, Eq. (253): with :math:`A_i = A(t_k + c_i h)`,
    :math:`\alpha_1 = hA_2`, :math:`\alpha_2 = \frac{\sqrt{15}h}{3}(A_3 - A_1)`,
    :math:`\alpha_3 = \frac{10h}{3}(A_3 - 2A_2 + A_1)`, :math:`C_1 = [\alpha_1, \alpha_2]`,
    :math:`C_2 = -\frac1{60}[\alpha_1, 2\alpha_3 + C_1]` and
    :math:`\Omega = \alpha_1 + \frac{\alpha_3}{12} + \frac1{240}[-20\alpha_1 - \alpha_3 + C_1, \alpha_2 + C_2]`.
    """
    starts = (first + np.arange(count)) * h
    a = _evaluate(func, (starts[None, :] + _GAUSS3[:, None] * h).ravel(), vectorised, n).reshape(3, count, n, n)
    a1, a2, a3 = a
    alpha1 = h * a2
    alpha2 = (np.sqrt(15.0) * h / 3.0) * (a3 - a1)
    alpha3 = (10.0 * h / 3.0) * (a3 - 2.0 * a2 + a1)
    c1 = _commutator(alpha1, alpha2)
    c2 = -_commutator(alpha1, 2.0 * alpha3 + c1) / 60.0
    omega = alpha1 + alpha3 / 12.0 + _commutator(-20.0 * alpha1 - alpha3 + c1, alpha2 + c2) / 240.0
    return _expm_stack(omega)


def _piecewise_pieces(func, first, count, h, vectorised, n):
    """exp(h Ā_k) of each piece, Ā_k the 2-point Gauss-Legendre average of A over it (the book's method)."""
    mid = (first + np.arange(count) + 0.5) * h
    offset = h / (2.0 * np.sqrt(3.0))
    a = _evaluate(func, np.concatenate([mid - offset, mid + offset]), vectorised, n)
    return _expm_stack(h * 0.5 * (a[:count] + a[count:]))


def _dop853(func, period, n):
    def rhs(psi, y):
        a = _call_matrix(func, float(psi), "system", "psi", (n, n))
        return (a @ y.reshape(n, n)).ravel()

    sol = scipy.integrate.solve_ivp(rhs, (0.0, period), np.eye(n).ravel(), method="DOP853", rtol=1e-12, atol=1e-14)
    if not sol.success:
        raise RuntimeError(f"DOP853 failed over the period: {sol.message}")
    return sol.y[:, -1].reshape(n, n)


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
                              f"short of {MAGNUS_TOLERANCE:g}", RuntimeWarning, stacklevel=3)
                return phi, k
            last_change = change
        trusted = previous is not None and change <= 1e-4 * scale
        previous, previous_k = phi, k
        grow = 1.2 * (estimate / (MAGNUS_TOLERANCE * scale)) ** (1.0 / 6.0) if trusted else 2.0
        k = int(np.ceil(k * min(max(grow, 2.0), 8.0) / 8.0) * 8)
    raise RuntimeError(f"the Magnus transition matrix did not settle within {MAX_STEPS} pieces (ρ(A(0)) = {norm:.3g}, "
                       f"estimated error {estimate:.3g} against {MAGNUS_TOLERANCE:g}): A(psi) is too large or varies "
                       "too fast for one period to be resolved")


def floquet(system, period=None, *, method="magnus", n_steps=None):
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
    RuntimeError
        If DOP853 fails over the period, or the adaptive Magnus pieces do not settle by 1000000.

    Warns
    -----
    RuntimeWarning
        If the adaptive Magnus result stops improving short of its target (round-off: the solution grows and
        cancels within the period); the message gives the accuracy reached.

    Examples
    --------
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
    a0 = _call_matrix(func, 0.0, "system", "psi")
    n = a0.shape[0]
    with np.errstate(over="ignore", invalid="ignore"):
        if method == "dop853":
            phi = _dop853(func, period, n)
        elif method == "piecewise-exponential":
            n_steps = DEFAULT_STEPS if n_steps is None else n_steps
            phi = _transition(lambda first, count, h: _piecewise_pieces(func, first, count, h, vectorised, n),
                              period, n_steps, n)
        elif n_steps is None:
            phi, n_steps = _adaptive_magnus(func, period, vectorised, n, a0)
        else:
            phi = _transition(lambda first, count, h: _magnus_pieces(func, first, count, h, vectorised, n),
                              period, n_steps, n)
    if not np.isfinite(phi).all():
        raise ValueError("the transition matrix overflows the float range: the system grows too fast over a period")
    multipliers = np.linalg.eigvals(phi).astype(complex)
    multipliers = multipliers[np.lexsort((-multipliers.imag, -np.round(np.abs(multipliers), 12)))]
    return FloquetResult(transition_matrix=phi, multipliers=multipliers, period=float(period), method=method,
                         n_steps=n_steps, tolerance=TOLERANCE)


def _largest_modulus(analyse, p):
    try:
        result = analyse(p)
    except (TypeError, ValueError, RuntimeError) as exc:
        raise _rewrapped(exc, f"analyse failed at p = {p:g}: {exc}") from exc
    if not isinstance(result, FloquetResult):
        raise TypeError(f"analyse(p) must return a FloquetResult (from floquet), got {_v.describe(result)} "
                        f"at p = {p:g}")
    moduli = np.abs(np.asarray(result.multipliers))
    if moduli.size == 0 or not np.all(np.isfinite(moduli)):
        raise ValueError(f"analyse(p) returned multipliers that are not all finite at p = {p:g} "
                         f"({_v.describe(result.multipliers)}): stability cannot be read from them")
    return float(np.max(moduli)), result


def instability_onset(analyse, start, stop, *, step=None, xtol=1e-10):
    r"""The first parameter value in [start, stop] where a Floquet analysis turns unstable.

    The largest multiplier modulus :math:`\rho(p) = \max|\Lambda(p)|` is sampled on a grid from ``start`` to
    ``stop``; at the first sample with :math:`\rho > 1` the crossing :math:`\rho(p) = 1` is located between it
    and the sample before by Brent's method (``scipy.optimize.brentq``, to ``xtol``). An instability region
    narrower than the grid step can be missed: the step is the caller's part.

    Parameters
    ----------
    analyse : callable
        ``analyse(p)`` returns the :class:`~rotorlib.results.FloquetResult` at parameter p (for example
        ``lambda mu: FlappingBlade(lock_number=8, advance_ratio=mu).floquet()``).
    start, stop : float
        The search interval, start < stop; the system must be stable at ``start``.
    step : float, optional
        Grid step, in (0, stop − start], at most 2000 samples; default (stop − start)/60.
    xtol : float, optional
        Absolute tolerance on the onset, in [1e-14, 1e-2].

    Returns
    -------
    StabilityOnset
        ``parameter`` None when the system stays stable up to ``stop``.

    Examples
    --------
    >>> decay = lambda p: floquet(lambda psi: np.array([[p - 1.0]]), period=1.0)
    >>> round(instability_onset(decay, 0.0, 2.0).parameter, 8)
    1.0
    """
    if not callable(analyse):
        raise TypeError(f"analyse must be callable (p -> FloquetResult), got {_v.describe(analyse)}")
    start, stop = _v.finite_scalar(start, "start"), _v.finite_scalar(stop, "stop")
    if not start < stop:
        raise ValueError(f"start must be below stop, got start = {start!r}, stop = {stop!r}")
    if not np.isfinite(stop - start):
        raise ValueError(f"stop - start must be a finite number, got start = {start!r}, stop = {stop!r}")
    if step is None:
        step = (stop - start) / 60.0
    else:
        step = _v.finite_scalar(step, "step")
        if not 0 < step <= stop - start:
            raise ValueError(f"step must lie in (0, stop − start] = (0, {stop - start:g}] (start = {start:g}, "
                             f"stop = {stop:g}), got {step!r}")
    if (stop - start) / step > MAX_ONSET_SAMPLES:
        raise ValueError(f"start, stop and step must give at most {MAX_ONSET_SAMPLES} samples, "
                         f"got {(stop - start) / step:.3g}")
    xtol = _v.bounded(xtol, "xtol", 1e-14, 1e-2)
    grid = np.append(start + step * np.arange(math.ceil((stop - start) / step - 1e-9)), stop)
    if not np.all(np.diff(grid) > 0):
        raise ValueError(f"start = {start!r} and stop = {stop!r} are too close for their size: the grid's points "
                         f"(step {step:g}) do not all differ in floating point")
    limit = 1.0 + TOLERANCE    # the margin of FloquetResult.is_stable: a neutral system (|Λ| = 1) is not unstable
    samples = [_largest_modulus(analyse, grid[0])[0]]
    if samples[0] > limit:
        raise ValueError(f"the system must be stable at start = {start:g} (largest multiplier modulus "
                         f"{samples[0]:.6g})")
    for lower, upper in itertools.pairwise(grid):
        rho = _largest_modulus(analyse, upper)[0]
        samples.append(rho)
        if rho > limit:
            onset = scipy.optimize.brentq(lambda p: _largest_modulus(analyse, p)[0] - limit, lower, upper,
                                          xtol=xtol, rtol=4 * np.finfo(float).eps)
            result = _largest_modulus(analyse, onset)[1]
            return StabilityOnset(parameter=float(onset), floquet=result, grid=grid[:len(samples)],
                                  largest_modulus=np.array(samples))
    return StabilityOnset(parameter=None, floquet=None, grid=grid, largest_modulus=np.array(samples))
