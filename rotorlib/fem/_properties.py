"""The rotating beam's distributed properties, EI(ξ)/EI₀ and m(ξ)/m₀, and the centrifugal tension they give.

Private to :mod:`rotorlib.fem`: :class:`~rotorlib.fem.RotatingBeam` takes its properties as numbers, callables or
values at stations; here each becomes one vectorized function of ξ, checked once.
"""

import numpy as np

from .. import _quadrature
from .. import _validation as _v

MAX_PROPERTY = 1e6       # EI/EI0 and m/m0: ratios to reference values, O(1) by construction
G_POINTS = 24            # Gauss points of each piece of the integral for G


def as_function(value, name, stations):
    """A property as a vectorized function of xi; scalars, callables or values at stations."""
    if callable(value):
        def func(xi):
            out = _v.callback_output(value, name, xi, shape=np.shape(xi))
            if np.any(out <= 0) or np.any(out > MAX_PROPERTY):
                raise ValueError(f"{name} must return values in (0, {MAX_PROPERTY:g}] (ratios to the reference "
                                 f"value), got {short_range(out)}")
            return out
        return func
    if np.ndim(value) == 0:
        v = _v.positive(_v.finite_scalar(value, name), name)
    else:
        v = _v.positive(_v.as_float_array(value, name), name)
    if np.any(np.asarray(v) > MAX_PROPERTY):
        raise ValueError(f"{name} must be at most {MAX_PROPERTY:g} (a ratio to the reference value: choose the "
                         f"reference near the blade's own values), got {short_range(v)}")
    if np.ndim(v) == 0:
        return lambda xi: np.full(np.shape(xi), v)
    if stations is None:
        raise ValueError(f"{name} is an array: give the stations (xi = x/L) where its values apply")
    if v.shape != stations.shape:
        raise ValueError(f"{name} has shape {v.shape} but stations has shape {stations.shape}")
    return lambda xi: np.interp(xi, stations, v)


def short_range(values):
    """``"lo..hi"`` of an array, for messages."""
    values = np.asarray(values, dtype=float)
    return f"{values.min():.3g}..{values.max():.3g}" if values.size else "none"


def checked_stations(stations, max_elements):
    """Stations as a strictly increasing float array from 0 to 1 (they become element boundaries), or None."""
    if stations is None:
        return None
    stations = _v.as_float_array(stations, "stations")
    if stations.ndim != 1 or stations.size < 2 or stations[0] != 0 or stations[-1] != 1 \
            or np.any(np.diff(stations) <= 0):
        raise ValueError("stations must increase strictly from 0 to 1 (positions x/L)")
    if stations.size > max_elements + 1:
        raise ValueError(f"stations become element boundaries: at most {max_elements + 1}, got {stations.size}")
    return stations


def axial_per_speed2(mass, nodes, hub_offset, xq):
    r"""G/λ² = ∫_ξ^1 m(s)(ē + s) ds at points xq (shape (E, Q)) of the mesh ``nodes``, element by element."""
    ebar = hub_offset / (1.0 - hub_offset)
    a, b = nodes[:-1], nodes[1:]

    def integral(lo, hi):  # ∫_lo^hi m(s)(ē + s) ds, vectorized over the bounds
        s, w = _quadrature.gauss(G_POINTS, lo[..., None], hi[..., None])
        return np.sum(w * mass(s) * (ebar + s), axis=-1)

    whole = integral(a, b)
    outboard = np.concatenate([np.cumsum(whole[::-1])[::-1][1:], [0.0]])  # elements after each one
    return integral(xq, np.broadcast_to(b[:, None], xq.shape)) + outboard[:, None]


def flap_inertia(mass, hub_offset, nodes, n_points=24):
    r"""J = I_b/(m₀R³) = ∫ m/m₀ (r/R)² d(r/R) over the blade, r/R = h + (1 - h)ξ, by Gauss quadrature in ξ on
    each element (``nodes``, the stations among them: data given at stations is integrated exactly)."""
    xi, w = _quadrature.over_elements(nodes, n_points)
    return (1.0 - hub_offset) * float(np.sum(w * mass(xi) * (hub_offset + (1.0 - hub_offset) * xi) ** 2))
