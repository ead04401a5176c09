r"""Where a Floquet analysis turns unstable along a parameter: a sampled search, then Brent's method."""

import itertools
import math
from dataclasses import dataclass

import numpy as np
import scipy.optimize

from .. import _validation as _v
from ._callback import rewrapped
from .eigen import TOLERANCE
from .floquet import FloquetResult

__all__ = ["MAX_ONSET_SAMPLES", "StabilityOnset", "instability_onset"]

#: Most samples of an onset search (each a Floquet analysis): split a longer search into intervals.
MAX_ONSET_SAMPLES = 2000


@dataclass(frozen=True, eq=False)
class StabilityOnset:
    """Where a Floquet analysis turns unstable (from :func:`rotorlib.stability.instability_onset`).

    Attributes
    ----------
    parameter : float or None
        The onset p (largest multiplier modulus = 1); None if stable on the whole search interval.
    floquet : FloquetResult or None
        The analysis at the onset.
    grid : ndarray
        The parameter values sampled (up to the first unstable one).
    largest_modulus : ndarray
        max ``|multiplier|`` at each of them.
    """

    parameter: object
    floquet: object
    grid: np.ndarray
    largest_modulus: np.ndarray

    @property
    def kind(self):
        """How stability is lost: ``"+1"`` (a real multiplier through +1: the period of A), ``"-1"`` (through −1:
        twice the period), ``"complex pair"`` (a pair through e^{±iωT}), or None when no onset was found."""
        if self.floquet is None:
            return None
        top = self.floquet.multipliers[np.argmax(np.abs(self.floquet.multipliers))]
        if abs(top.imag) > 1e-6:
            return "complex pair"
        return "+1" if top.real > 0 else "-1"


def _largest_modulus(analyse, p):
    try:
        result = analyse(p)
    except (TypeError, ValueError, RuntimeError) as exc:
        raise rewrapped(exc, f"analyse failed at p = {p:g}: {exc}") from exc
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
    >>> import numpy as np
    >>> from rotorlib.stability import floquet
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
