"""Uniform rotating beam frequencies to 30+ digits by power series: an independent check of the finite elements.

The Frobenius (power-series) method of Wright, Smith, Thresher & Wang (1982):
for a uniform beam of length L spinning at Omega with hub offset e, in the
coordinate xi = x/L in [0, 1] and with ebar = e/L,

    w'''' - (G w')' = wbar^2 w,  G(xi) = lam^2 [ebar (1 - xi) + (1 - xi^2)/2],

where lam = Omega sqrt(m L^4/EI) and wbar = omega sqrt(m L^4/EI). The
coefficients are polynomials, so w = sum a_n xi^n converges on the whole beam,
with the recurrence (from the xi^n coefficient)

    (n+1)(n+2)(n+3)(n+4) a_{n+4} = g0 (n+1)(n+2) a_{n+2} + g1 (n+1)^2 a_{n+1}
                                   + (g2 n (n+1) + wbar^2) a_n,

G = g0 + g1 xi + g2 xi^2. The root conditions fix two of a0..a3 (clamped:
a0 = a1 = 0; hinged: a0 = a2 = 0); the free tip needs w''(1) = w'''(1) = 0
(G(1) = 0). The frequencies are the zeros of the 2x2 determinant, found with
mpmath at 40 digits. Independent of the finite elements: the tests and the
chapter notebook use it as the reference. mpmath is imported on first use.

Reference: Wright, A. D., Smith, C. E., Thresher, R. W., Wang, J. L. C.,
"Vibration modes of centrifugally stiffened beams", J. Appl. Mech. 49 (1982) 197-202.
"""

__all__ = ["frobenius_frequencies"]


def _mp():
    import mpmath

    return mpmath


def _tip(wbar2, g, start, terms):
    """w''(1), w'''(1) of the series solution with the given a0..a3."""
    mp = _mp()
    g0, g1, g2 = g
    a = list(start) + [mp.mpf(0)] * terms
    for n in range(terms):
        a[n + 4] = (g0 * (n + 1) * (n + 2) * a[n + 2] + g1 * (n + 1) ** 2 * a[n + 1]
                    + (g2 * n * (n + 1) + wbar2) * a[n]) / ((n + 1) * (n + 2) * (n + 3) * (n + 4))
    d2 = mp.fsum(n * (n - 1) * a[n] for n in range(2, len(a)))
    d3 = mp.fsum(n * (n - 1) * (n - 2) * a[n] for n in range(3, len(a)))
    return d2, d3


def _characteristic(wbar, speed, root, hub):
    mp = _mp()
    lam2 = mp.mpf(speed) ** 2
    ebar = mp.mpf(hub) / (1 - mp.mpf(hub))
    g = (lam2 * (ebar + mp.mpf(1) / 2), -lam2 * ebar, -lam2 / 2)
    terms = int(60 + 4 * float(abs(wbar)) ** 0.5 + 2 * float(speed))
    w2 = mp.mpf(wbar) ** 2
    zero, one = mp.mpf(0), mp.mpf(1)
    starts = [(zero, zero, one, zero), (zero, zero, zero, one)] if root == "clamped" else \
        [(zero, one, zero, zero), (zero, zero, zero, one)]
    (p2, p3), (q2, q3) = (_tip(w2, g, s, terms) for s in starts)
    return p2 * q3 - p3 * q2


def frobenius_frequencies(guesses, speed, *, root="clamped", hub_offset=0.0):
    r"""Refine approximate frequencies ``guesses`` (ω̄) of a uniform rotating beam to ~30 digits.

    Parameters
    ----------
    guesses : sequence of float
        Starting values, e.g. from :func:`~rotorlib.fem.uniform_beam_frequencies`;
        each converges to the nearest root of the characteristic determinant.
    speed : float
        λ = Ω sqrt(mL⁴/EI).
    root : {"clamped", "hinged"}
    hub_offset : float
        e/R in [0, 1).

    Returns
    -------
    list of float

    Examples
    --------
    >>> [round(w, 10) for w in frobenius_frequencies([3.5, 22.0], 0.0)]
    [3.5160152685, 22.0344915647]
    """
    from .. import _validation as _v
    from .beam import _hub, _root, _speed

    mp = _mp()
    speed, root, hub = _speed(speed), _root(root), _hub(hub_offset)
    with mp.workdps(40):
        out = []
        for w0 in guesses:
            w0 = _v.positive(_v.finite_scalar(w0, "guesses"), "guesses")
            try:
                w = mp.findroot(lambda x: _characteristic(x, speed, root, hub), mp.mpf(w0) * (1 + mp.mpf(1e-7)),
                                solver="secant", tol=mp.mpf(10) ** -30, maxsteps=100)
            except ValueError as exc:  # mpmath's way of saying it did not converge
                raise RuntimeError(f"Frobenius series: no root found near the guess {w0!r} at speed {speed!r}") from exc
            out.append(float(w))
    return out
