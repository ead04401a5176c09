"""Calling a user's matrix function: one checked call, errors that name the function and the point, and a
re-raise that keeps the caller's exception type (public names of a private module, shared by
:mod:`.tracking`, :mod:`.floquet` and :mod:`.onset`)."""

import numpy as np

from .. import _validation as _v
from ..periodic import MAX_STATES

__all__ = ["call_matrix", "rewrapped"]


def rewrapped(exc, message):
    """``exc``'s type with ``message`` (its base TypeError/ValueError/RuntimeError if that type needs more)."""
    try:
        return type(exc)(message)
    except Exception:   # a subclass whose constructor wants other arguments
        base = next(t for t in (TypeError, ValueError, RuntimeError) if isinstance(exc, t))
        return base(message)


def call_matrix(build, arg, name, what, shape=None):
    """``build(arg)`` as a real finite square float matrix (of ``shape`` when given), or an error naming ``name``
    and the point ``what = arg``."""
    try:
        raw = build(arg)
    except (TypeError, ValueError) as exc:
        raise rewrapped(exc, f"{name} failed at {what} = {float(arg):g}: {exc}") from exc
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
