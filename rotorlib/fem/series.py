r"""Uniform rotating beam frequencies to 30 digits by power series: an independent check of the finite elements.

The Frobenius (power-series) method of Wright, Smith, Thresher & Wang (1982):
for a uniform beam of length L spinning at Ω with hub offset e, in the
coordinate :math:`\xi = x/L \in [0, 1]` and with :math:`\bar e = e/L`,

.. math::
    w'''' - (G w')' = \bar\omega^2 w, \qquad G(\xi) = \lambda^2\left[\bar e(1 - \xi) + (1 - \xi^2)/2\right],

where :math:`\lambda = \Omega\sqrt{mL^4/EI}` and :math:`\bar\omega = \omega\sqrt{mL^4/EI}`.
The coefficients are polynomials, so :math:`w = \sum a_n\xi^n` converges on
the whole beam, with the recurrence (from the :math:`\xi^n` coefficient)

.. math::
    (n+1)(n+2)(n+3)(n+4)\,a_{n+4} = g_0(n+1)(n+2)\,a_{n+2} + g_1(n+1)^2\,a_{n+1}
    + \left(g_2n(n+1) + \bar\omega^2\right)a_n,

:math:`G = g_0 + g_1\xi + g_2\xi^2`. The root conditions fix two of
:math:`a_0..a_3` (clamped: :math:`a_0 = a_1 = 0`; hinged: :math:`a_0 = a_2 = 0`);
the free tip needs :math:`w''(1) = w'''(1) = 0` (G(1) = 0). The frequencies
are the zeros of that 2x2 determinant.

The roots are found without any estimate from the finite elements: the
determinant is scanned on a grid of :math:`\sqrt{\bar\omega}` from 0 (step
0.25; over the accepted range consecutive roots lie at least 2.19 apart in that
variable, measured on 12 modes for λ = 0-50, e/R = 0-0.9 and both roots, and
about π at rest), in double precision where its sums keep 10 digits and in
extended precision elsewhere; each bracket is then refined to 30 digits in
extended precision, with the working precision raised by the digits the
alternating series cancels. The extended precision is Python's
:mod:`decimal` (exact decimal arithmetic at a chosen number of digits).

.. rubric:: References

Wright, A. D., Smith, C. E., Thresher, R. W., Wang, J. L. C., "Vibration modes of
centrifugally stiffened beams", J. Appl. Mech. 49 (1982) 197-202.
"""

from decimal import Decimal, localcontext

import numpy as np

from .. import _validation as _v
from ..exceptions import ConvergenceError

__all__ = ["MAX_SERIES_MODES", "MAX_SERIES_SPEED", "frobenius_frequencies"]

#: Most roots one call returns. Inside this and :data:`MAX_SERIES_SPEED` the series needs at most ~500
#: terms and loses at most ~60 digits to cancellation (measured), which the working precision makes up;
#: outside, the cost grows without bound (a root search that used to run out of memory).
MAX_SERIES_MODES = 20
#: The largest effective speed λ√(ē + 1/2) accepted, the bound that goes with :data:`MAX_SERIES_MODES`.
MAX_SERIES_SPEED = 100.0
_SCAN_STEP = 0.25       # in sqrt(ω̄); the closest roots of the accepted range lie 2.19 apart
_SCAN_LIMIT = 120.0     # sqrt(ω̄) beyond every root of the accepted range (mode 20 at λ = 100: ~70)
_MAX_TERMS = 5000
_TINY_SPEED = 1e-7      # hinged: below it the rigid mode is λ√(1 + 3ē/2) to double precision
_DIGITS = 30


def _coefficients(speed, hub):
    """(g0, g1, g2) of G(ξ) = g0 + g1 ξ + g2 ξ² (floats)."""
    ebar = hub / (1.0 - hub)
    lam2 = speed * speed
    return lam2 * (ebar + 0.5), -lam2 * ebar, -lam2 / 2.0


def _starts(root, one, zero):
    return [(zero, zero, one, zero), (zero, zero, zero, one)] if root == "clamped" else \
        [(zero, one, zero, zero), (zero, zero, zero, one)]


def _scan(w, g, root):
    """The determinant at each ω̄ of the array ``w``, in double precision (signs for bracketing)."""
    g0, g1, g2 = g
    w2 = w * w
    tips = []
    for start in _starts(root, np.ones_like(w), np.zeros_like(w)):
        a = [np.asarray(s, dtype=float) for s in start]
        d2 = sum(n * (n - 1) * a[n] for n in range(4))
        d3 = sum(n * (n - 1) * (n - 2) * a[n] for n in range(4))
        top = np.zeros_like(w)
        for n in range(_MAX_TERMS):
            new = (g0 * (n + 1) * (n + 2) * a[n + 2] + g1 * (n + 1) ** 2 * a[n + 1]
                   + (g2 * n * (n + 1) + w2) * a[n]) / ((n + 1) * (n + 2) * (n + 3) * (n + 4))
            a.append(new)
            m = n + 4
            t3 = m * (m - 1) * (m - 2) * new
            d2, d3 = d2 + m * (m - 1) * new, d3 + t3
            top = np.maximum(top, np.abs(t3))
            if m > 12 and np.all(np.abs(np.stack(a[-4:])) * m**3 <= 1e-17 * top):
                break
        else:
            raise ConvergenceError("Frobenius series: the scan did not converge")  # excluded by the bounds
        tips.append((d2, d3, top))
    (p2, p3, tp), (q2, q3, tq) = tips
    return p2 * q3 - p3 * q2, np.maximum(tp, 1.0) * np.maximum(tq, 1.0)


def _characteristic(wbar, speed, hub, root, eps):
    """The determinant at one ω̄ (a Decimal) in the current decimal context's precision."""
    lam2, ebar = Decimal(speed) ** 2, Decimal(hub) / (1 - Decimal(hub))
    g0, g1, g2 = lam2 * (ebar + Decimal("0.5")), -lam2 * ebar, -lam2 / 2
    w2 = wbar * wbar
    tips = []
    for start in _starts(root, Decimal(1), Decimal(0)):
        a = list(start)
        d2 = sum((n * (n - 1) * a[n] for n in range(4)), Decimal(0))
        d3 = sum((n * (n - 1) * (n - 2) * a[n] for n in range(4)), Decimal(0))
        top, small = Decimal(0), 0
        for n in range(_MAX_TERMS):
            new = (g0 * ((n + 1) * (n + 2)) * a[n + 2] + g1 * ((n + 1) ** 2) * a[n + 1]
                   + (g2 * (n * (n + 1)) + w2) * a[n]) / ((n + 1) * (n + 2) * (n + 3) * (n + 4))
            a.append(new)
            m = n + 4
            t3 = (m * (m - 1) * (m - 2)) * new
            d2 += (m * (m - 1)) * new
            d3 += t3
            size = abs(t3)
            top = max(top, size)
            small = small + 1 if size <= eps * top else 0
            if small >= 4 and m > 12:      # four negligible terms in a row: the tail is negligible too
                break
        else:
            raise ConvergenceError(f"Frobenius series did not converge in {_MAX_TERMS} terms at ω̄ = {float(wbar):g}")
        tips.append((d2, d3))
    (p2, p3), (q2, q3) = tips
    return p2 * q3 - p3 * q2


def frobenius_frequencies(*, speed, n_modes=5, root="clamped", hub_offset=0.0):
    r"""The first ``n_modes`` frequencies ω̄ of a uniform rotating beam to ~30 digits, by power series.

    Independent of the finite elements: the roots of the characteristic
    determinant are bracketed by a scan in :math:`\sqrt{\bar\omega}` from 0,
    then refined in extended precision.

    Parameters
    ----------
    speed : float
        :math:`\lambda = \Omega\sqrt{mL^4/EI} \ge 0`, with
        :math:`\lambda\sqrt{\bar e + 1/2} \le` :data:`MAX_SERIES_SPEED` (ē = e/L).
    n_modes : int
        Number of frequencies, 1 to :data:`MAX_SERIES_MODES`.
    root : {"clamped", "hinged"}
        Root condition; a hinged beam at rest has the rigid mode ω̄ = 0.
    hub_offset : float
        e/R in [0, 1).

    Returns
    -------
    ndarray, shape (n_modes,)
        ω̄, ascending (rounded to double precision from a ~30-digit root).

    References
    ----------
    Wright, Smith, Thresher & Wang (1982), J. Appl. Mech. 49, 197-202.

    Examples
    --------
    >>> [round(float(w), 10) for w in frobenius_frequencies(speed=0.0, n_modes=2)]
    [3.5160152685, 22.0344915647]
    """
    speed = _v.nonnegative(_v.finite_scalar(speed, "speed"), "speed")
    root, hub = _v.choice(root, "root", ("clamped", "hinged")), _v.hub_offset(hub_offset)
    n_modes = _v.bounded_int(n_modes, "n_modes", 1, MAX_SERIES_MODES,
                             why="the accepted range of the series oracle")
    effective = speed * np.sqrt(hub / (1.0 - hub) + 0.5)
    if not effective <= MAX_SERIES_SPEED:
        raise ValueError(f"speed·√(e/L + 1/2) must be at most {MAX_SERIES_SPEED:g} for the series (with "
                         f"hub_offset = {hub:g}, speed ≤ {MAX_SERIES_SPEED / np.sqrt(hub / (1 - hub) + 0.5):.4g}); "
                         f"got speed = {speed!r}")
    g = _coefficients(speed, hub)
    found, start = [], 0.0
    if root == "hinged" and speed <= _TINY_SPEED:
        # the rigid flap mode: ω̄² = λ²(1 + 3ē/2) + O(λ⁴), exact to double precision below _TINY_SPEED
        found, start = [speed * np.sqrt(1.0 + 1.5 * hub / (1.0 - hub))], _SCAN_STEP
    while len(found) < n_modes:
        if start >= _SCAN_LIMIT:
            raise ConvergenceError(f"Frobenius series: only {len(found)} roots below ω̄ = {_SCAN_LIMIT**2:g}")
        k = start + _SCAN_STEP * np.arange(65)
        w = k * k
        det, scale = _scan(w, g, root)
        signs = np.sign(det)
        # where the double-precision sums cancel to fewer than 10 digits, take the sign in extended precision
        for i in np.flatnonzero(~(np.abs(det) > 1e-10 * scale)):
            signs[i] = _precise(w[i], speed, hub, root, scale[i])
        for i in range(1, k.size):       # point 0 is the previous chunk's last point
            if len(found) == n_modes:
                break
            if signs[i] == 0:            # a root exactly on the grid (the rigid mode ω̄ = λ without offset)
                found.append(float(w[i]))
            elif signs[i - 1] * signs[i] < 0:
                found.append(_refine(w[i - 1], w[i], speed, hub, root, float(max(scale[i - 1], scale[i]))))
        start = k[-1]
    return np.array(found[:n_modes])


def _precision(scale):
    """A decimal context with the digits the alternating sums cancel (log10 of ``scale``) made up, and its eps."""
    lost = int(np.log10(max(scale, 1.0))) + 5
    return localcontext(prec=_DIGITS + 10 + lost), Decimal(10) ** -(_DIGITS + 5 + lost)


def _precise(w, speed, hub, root, scale):
    """The sign of the determinant at ω̄ = w in extended precision."""
    context, eps = _precision(scale)
    with context:
        value = _characteristic(Decimal(w), speed, hub, root, eps)
    return float(np.sign(value))


def _illinois(f, a, b, fa, fb, tol, steps):
    """A root of f in the bracket [a, b] (f(a), f(b) of opposite signs) to relative width ``tol``, or None."""
    for _ in range(steps):
        c = (a * fb - b * fa) / (fb - fa)
        if abs(c - b) <= tol * abs(c):      # the secant step is below the tolerance: converged
            return c
        fc = f(c)
        if fc == 0:
            return c
        if (fc < 0) != (fb < 0):
            a, fa = b, fb
        else:
            fa = fa / 2           # Illinois: halve the stale end so that the bracket shrinks from both sides
        b, fb = c, fc
        if abs(b - a) <= tol * abs(b):
            return b
    return None


def _refine(w_lo, w_hi, speed, hub, root, scale):
    """The root of the determinant in the bracket [w_lo, w_hi] of ω̄, to ~30 digits (Illinois, extended precision)."""
    context, eps = _precision(scale)
    with context:
        def f(w):
            return _characteristic(w, speed, hub, root, eps)

        tol = Decimal(10) ** -(_DIGITS + 3)
        a, b = Decimal(w_lo), Decimal(w_hi)
        fa, fb = f(a), f(b)
        if fa == 0 or fb == 0:
            return float(a if fa == 0 else b)
        if fa * fb > 0:
            raise ConvergenceError(f"Frobenius series: the bracket [{w_lo:g}, {w_hi:g}] of a root is not confirmed "
                               "in extended precision")
        w = _illinois(f, a, b, fa, fb, tol, 400)
    if w is None:
        raise ConvergenceError(f"Frobenius series: no convergence in the bracket [{w_lo:g}, {w_hi:g}]")
    return float(w)
