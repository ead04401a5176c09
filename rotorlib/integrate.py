r"""The classical fourth-order Runge-Kutta method, as the book writes it (Section 3.9).

.. math::
    k_1 = f(t_i, y_i), \quad
    k_2 = f(t_i + \tfrac h2, y_i + \tfrac h2 k_1), \quad
    k_3 = f(t_i + \tfrac h2, y_i + \tfrac h2 k_2), \quad
    k_4 = f(t_i + h, y_i + h k_3),

.. math::
    y_{i+1} = y_i + \tfrac h6 (k_1 + 2k_2 + 2k_3 + k_4),

with a fixed step h (Eqs. 3.60-3.63; the book writes the stages for u and
v = u' separately, which is the same scheme on y = (u, v)). The call and the
result follow ``scipy.integrate.solve_ivp``: ``fun(t, y)`` returns dy/dt and
the result holds ``t`` (n_t,) and ``y`` (n, n_t), so one can be swapped for the
other. Use solve_ivp for adaptive, error-controlled work; this module is the
method the book teaches, for comparison with time finite elements.

The global error is O(h⁴). A periodic steady state is reached by marching
through the transient, which decays like e^{-ζωₙψ}: with light damping that is
many revolutions, the reason chapter 3 prefers time elements for periodic
response.

.. rubric:: References

Ganguli & Panchore (2016), Section 3.9, Eqs. (3.60)-(3.63), Fig. 3.5.
Hairer, Nørsett & Wanner, *Solving Ordinary Differential Equations I* (1993), Section II.1.
"""

import math
from dataclasses import dataclass

import numpy as np

from . import _validation as _v
from . import plotting
from .periodic import as_system

__all__ = ["MAX_STEPS", "RK4Result", "rk4", "rk4_system"]

#: The most steps one call takes (about a minute of Python-level stepping on a small system).
MAX_STEPS = 10**7
_MAX_STORED = 5 * 10**7   # floats kept in the result (400 MB); beyond that, save_every must thin the output
_MAX_STATES = 10**6
_CACHE_FLOATS = 2 * 10**7  # floats of the per-stage state matrices rk4_system keeps for one period


@dataclass(frozen=True, eq=False)
class RK4Result:
    """A fixed-step Runge-Kutta march, laid out as ``scipy.integrate.solve_ivp``'s result.

    Attributes
    ----------
    t : ndarray, shape (n_t,)
        The kept times, from t0 to t_end (every ``save_every``-th step).
    y : ndarray, shape (n, n_t)
        The state at those times, one column per time (for a second-order
        system marched in first-order form: q in the first n_dof rows, q' below).
    step : float
        The step h asked for.
    last_step : float
        The length of the last step: h, or less when the span is not a whole
        number of steps (the march ends exactly at t_end).
    n_steps : int
        Steps taken.
    nfev : int
        Right-hand-side evaluations (4 per step).
    """

    t: np.ndarray
    y: np.ndarray
    step: float
    last_step: float
    n_steps: int
    nfev: int

    def plot(self, ax=None, *, labels=None):
        """Plot every state component against t, one curve each.

        Parameters
        ----------
        ax : matplotlib Axes, optional
            The Axes to draw on; a new figure's Axes when None.
        labels : sequence of str, optional
            One legend entry per state component (default ``y[0]``, ``y[1]``, ...).

        Returns
        -------
        matplotlib Axes
        """
        names = [f"y[{k}]" for k in range(self.y.shape[0])] if labels is None else labels
        if isinstance(names, str) or not isinstance(names, (list, tuple)) or len(names) != self.y.shape[0] \
                or not all(isinstance(n, str) for n in names) or len(set(names)) != len(names):
            raise ValueError(f"labels must be {self.y.shape[0]} different strings, one per state component, got "
                             f"{labels!r}")
        return plotting.time_response(self.t, dict(zip(names, self.y, strict=True)), ax=ax, xlabel="t",
                                      ylabel="state y")


class _NonFinite(ValueError):
    """The march produced a non-finite state (``where`` says which stage, ``time`` when)."""

    def __init__(self, time, step_index, where):
        self.time, self.step_index, self.where = time, step_index, where
        super().__init__(where)


def _grid(t0, t_end, step):
    """Number of steps and the last step: whole steps of ``step``, the last shortened to land on ``t_end``.

    A span within 1e-9 (relative) of a whole number of steps takes exactly that number (no sliver step).
    """
    ratio = (t_end - t0) / step
    whole = round(ratio)
    n_steps = whole if abs(ratio - whole) <= 1e-9 * max(1.0, ratio) else math.ceil(ratio)
    n_steps = max(n_steps, 1)
    return n_steps, (t_end - t0) - (n_steps - 1) * step


def _checked_counts(n_states, n_steps, save_every, names):
    if n_steps > MAX_STEPS:
        raise ValueError(f"{names} ask for {n_steps} steps, more than MAX_STEPS = {MAX_STEPS}: "
                         "take a larger step or a shorter span")
    n_saved = n_steps // save_every + 1 + (n_steps % save_every != 0)
    if n_saved * n_states > _MAX_STORED:
        raise ValueError(f"{names} and save_every keep {n_saved} times x {n_states} states, more than "
                         f"{_MAX_STORED} values: raise save_every (keep every k-th step)")
    return n_saved


def _check_output(out, shape, t):
    """``fun``'s return value as a float array of ``shape``, or a TypeError/ValueError naming ``fun``."""
    try:
        array = np.asarray(out)
    except ValueError:      # a ragged nested list
        array = np.asarray(None)
    if array.dtype.kind not in "iuf" or array.dtype == bool:
        raise TypeError(f"fun(t, y) must return real numbers, got {out!r:.60} (dtype {array.dtype}) at t = {t!r}")
    if array.shape != shape:
        if not (shape == (1,) and array.shape == ()):
            raise ValueError(f"fun(t, y) returned shape {array.shape}, expected {shape} (the shape of y0) "
                             f"at t = {t!r}")
        array = array.reshape(1)
    return array.astype(float)   # always a copy (see _march)


def _march(fun, t0, y0, step, n_steps, t_end, save_every):
    """Fixed-step RK4 from (t0, y0) to t_end: ``n_steps`` steps, the last shortened; every ``save_every``-th kept."""
    shape = y0.shape

    def f(t, y):
        out = fun(t, y)
        if type(out) is np.ndarray and out.shape == shape and out.dtype.kind == "f":
            return out.astype(float)   # a copy: fun may return the same buffer at every call
        return _check_output(out, shape, t)

    n_saved = n_steps // save_every + 1 + (n_steps % save_every != 0)
    times, states = np.empty(n_saved), np.empty((shape[0], n_saved))
    times[0], states[:, 0] = t0, y0
    with np.errstate(over="ignore", invalid="ignore"):   # a non-finite state is reported below, by time
        return _steps(f, t0, y0, step, n_steps, t_end, save_every, times, states)


def _steps(f, t0, y0, step, n_steps, t_end, save_every, times, states):
    y, saved, h = y0.copy(), 1, step
    half, sixth = 0.5 * h, h / 6.0
    for i in range(n_steps):
        t = t0 + i * step
        if i == n_steps - 1:
            h = t_end - t
            half, sixth = 0.5 * h, h / 6.0
        k1 = f(t, y)
        k2 = f(t + half, y + half * k1)
        k3 = f(t + half, y + half * k2)
        k4 = f(t + h, y + h * k3)
        # y + h/6 (k1 + 2 k2 + 2 k3 + k4), in place on a fresh array (fun's arrays may be its own, not ours)
        y_new = k2 + k3
        y_new *= 2.0
        y_new += k1
        y_new += k4
        y_new *= sixth
        y_new += y
        if not np.isfinite(y_new).all():
            raise _diagnose(f, t, y, h, i)
        y = y_new
        if (i + 1) % save_every == 0 or i == n_steps - 1:
            times[saved] = t0 + (i + 1) * step if i < n_steps - 1 else t_end
            states[:, saved] = y
            saved += 1
    return times, states


def _diagnose(f, t, y, h, i):
    """Re-take the failed step stage by stage to say whether ``fun`` or the state itself went non-finite."""
    with np.errstate(all="ignore"):
        state, k = y, np.zeros_like(y)
        for stage, dt in enumerate((0.0, 0.5, 0.5, 1.0), start=1):
            state = y + (dt * h) * k
            if not np.isfinite(state).all():
                break
            k = f(t + dt * h, state)
            if not np.isfinite(k).all():
                return _NonFinite(t + dt * h, i, f"fun(t, y) returned a non-finite value at t = {t + dt * h!r} "
                                                 f"(stage {stage} of step {i + 1}) for a finite y")
    return _NonFinite(t + h, i, f"the solution blew up (left the float range) at t = {t + h!r}, step {i + 1}")


def rk4(fun, t_span, y0, *, step, save_every=1):
    r"""Integrate dy/dt = fun(t, y) from ``t_span[0]`` to ``t_span[1]`` with fixed-step RK4, Eqs. (3.60)-(3.63).

    The steps are ``t0, t0 + h, t0 + 2h, ...``; when the span is not a whole
    number of steps the **last step is shortened** so that the march ends
    exactly at ``t_end`` (a span within 1e-9 of a whole number takes exactly
    that number). The method is fourth order: halving ``step`` divides the
    error by about 16.

    Parameters
    ----------
    fun : callable
        ``fun(t, y)`` returning dy/dt, an array of the shape of ``y`` (n,), as
        for ``scipy.integrate.solve_ivp``; checked at every call for shape and
        real values, and the state for finiteness at every step.
    t_span : pair of float
        ``(t0, t_end)`` with t_end > t0 (marching backwards is not offered).
    y0 : float or array_like, shape (n,)
        Initial state; a number is a one-component state (``y`` then has one row).
    step : float
        The step h > 0, at most the span.
    save_every : int, optional
        Keep every ``save_every``-th step in the result (the first and last
        times are always kept): long marches to a steady state need not store
        every step.

    Returns
    -------
    RK4Result
        ``t`` (n_t,), ``y`` (n, n_t), the step, the number of steps and of
        ``fun`` evaluations.

    Raises
    ------
    ValueError
        For bad arguments (named), more than :data:`MAX_STEPS` steps, ``fun``
        returning the wrong shape or a non-finite value, or a state that blows
        up (the message gives the time): never a silent inf.

    References
    ----------
    Ganguli & Panchore (2016), Section 3.9.

    Examples
    --------
    >>> out = rk4(lambda t, y: -y, (0.0, 1.0), 1.0, step=0.1)
    >>> out.t.shape, out.y.shape, out.nfev
    ((11,), (1, 11), 40)
    >>> print(f"{out.y[0, -1]:.8f} vs exp(-1) = {np.exp(-1.0):.8f}")
    0.36787977 vs exp(-1) = 0.36787944
    """
    if not callable(fun):
        raise TypeError(f"fun must be callable as fun(t, y), got {fun!r:.60}")
    _v.accepts(fun, "fun", 2, "t, y")
    span = _v.as_float_array(t_span, "t_span")
    if span.shape != (2,):
        raise ValueError(f"t_span must be a pair (t0, t_end), got shape {span.shape}")
    t0, t_end = float(span[0]), float(span[1])
    if not t_end > t0:
        raise ValueError(f"t_span must have t_end > t0 (rk4 marches forward), got ({t0!r}, {t_end!r})")
    if not np.isfinite(t_end - t0):
        raise ValueError(f"t_span is too long for floating point: ({t0!r}, {t_end!r})")
    step = _v.finite_scalar(step, "step")
    if not step > 0:
        raise ValueError(f"step must be positive, got {step!r}")
    if step > (t_end - t0) * (1 + 1e-12):
        raise ValueError(f"step must not exceed the span t_end - t0 = {t_end - t0!r} of t_span, got {step!r}")
    if step < 1e-12 * max(abs(t0), abs(t_end)):
        raise ValueError(f"step {step!r} is below the floating-point resolution of the times in t_span "
                         f"({t0!r}, {t_end!r}): the times would not be distinct")
    save_every = _v.bounded_int(save_every, "save_every", 1, MAX_STEPS)
    y = _v.as_float_array(y0, "y0")
    if y.ndim > 1 or y.size == 0:
        raise ValueError(f"y0 must be a number or a non-empty 1-D array, got shape {y.shape}")
    y = y.reshape(-1)
    if y.size > _MAX_STATES:
        raise ValueError(f"y0 must have at most {_MAX_STATES} components, got {y.size}")
    n_steps, last = _grid(t0, t_end, step)
    _checked_counts(y.size, n_steps, save_every, "t_span and step")
    try:
        t, states = _march(fun, t0, y, step, n_steps, t_end, save_every)
    except _NonFinite as exc:
        raise ValueError(f"{exc.where}: a smaller step (stability), a smaller y0, or a fun that stays finite "
                         "may help") from None
    return RK4Result(t=t, y=states, step=step, last_step=last, n_steps=n_steps, nfev=4 * n_steps)


def _first_order(system, step, n_steps):
    """``f(psi, x)`` = A(ψ) x + [0; M⁻¹F(ψ)] for x = (q, q'), with M solved, never inverted.

    When ``step`` divides the period, the stage azimuths repeat every revolution: their matrices are computed
    once, for one period, and looked up; other azimuths (a shortened last step) are evaluated directly.
    """
    n = system.n_dof
    half = 0.5 * step
    per_period = system.period / half
    slots = round(per_period)
    exact = abs(per_period - slots) <= 1e-9 * per_period and slots >= 1

    def direct(psi, x):
        mass, damping, stiffness, forcing = system.at(psi)
        q, v = x[:n], x[n:]
        return np.concatenate([v, np.linalg.solve(mass, forcing - damping @ v - stiffness @ q)])

    if not exact or slots * (2 * n) ** 2 > _CACHE_FLOATS or slots > 2 * n_steps + 2:
        return direct
    psi = np.arange(slots) * half
    mass, _, _, forcing = system.at(psi)
    a = system.state_matrix(psi)            # the one state matrix (rotorlib.periodic)
    b = np.zeros((slots, 2 * n))
    b[:, n:] = np.linalg.solve(mass, forcing[:, :, None])[:, :, 0]

    def cached(psi, x):
        position = psi / half
        k = round(position)
        if abs(position - k) > 1e-6:
            return direct(psi, x)
        k %= slots
        out = np.dot(a[k], x)
        out += b[k]
        return out

    return cached


def rk4_system(system, *, q0, v0, t_end, step, save_every=1):
    r"""March :math:`M q'' + C(\psi) q' + K(\psi) q = F(\psi)` from ψ = 0 with RK4 in first-order form.

    The state is :math:`x = (q, q')` and

    .. math::
        x' = A(\psi)\,x + \begin{bmatrix} 0 \\ M^{-1}F(\psi) \end{bmatrix}, \qquad
        A = \begin{bmatrix} 0 & I \\ -M^{-1}K & -M^{-1}C \end{bmatrix},

    with :math:`M^{-1}` applied by solving with M (never inverted), Eq. (3.61)
    for many degrees of freedom. When ``step`` divides the period, the
    matrices at the stage azimuths are computed once for one revolution and
    reused (they repeat every revolution). Time is the azimuth ψ (rad); the
    step and ``t_end`` are in the same units. The last step is shortened to
    end exactly at ``t_end``, as in :func:`rk4`.

    Parameters
    ----------
    system : PeriodicSystem
        The system, from :class:`rotorlib.periodic.PeriodicSystem`.
    q0, v0 : float or array_like, shape (n_dof,)
        Initial displacement q(0) and velocity q'(0).
    t_end : float
        Final azimuth ψ_end > 0 (rad).
    step : float
        The step h > 0 in ψ (rad), at most ``t_end``; the book uses π/32.
    save_every : int, optional
        Keep every ``save_every``-th step (the first and last always).

    Returns
    -------
    RK4Result
        ``y`` has 2 n_dof rows: q in the first n_dof, q' in the last.

    References
    ----------
    Ganguli & Panchore (2016), Section 3.9, Eqs. (3.60)-(3.63).

    Examples
    --------
    >>> from rotorlib.periodic import PeriodicSystem
    >>> sys = PeriodicSystem(1.0, 2.0, 3.0, lambda psi: np.sin(psi) + np.cos(psi))
    >>> out = rk4_system(sys, q0=0.0, v0=0.0, t_end=20 * np.pi, step=np.pi / 64)
    >>> round(float(out.y[0, -1]), 6)   # the steady state sin(ψ)/2 at ψ = 20π
    0.0
    """
    n = as_system(system).n_dof
    start = []
    for name, value in (("q0", q0), ("v0", v0)):
        array = _v.as_float_array(value, name)
        if array.shape != (n,) and not (n == 1 and array.shape == ()):
            raise ValueError(f"{name} must have one entry per degree of freedom ({n}), got shape {array.shape}")
        start.append(array.reshape(n))
    t_end = _v.finite_scalar(t_end, "t_end")
    if not t_end > 0:
        raise ValueError(f"t_end must be positive (the march starts at psi = 0), got {t_end!r}")
    step = _v.finite_scalar(step, "step")
    if not 0 < step <= t_end * (1 + 1e-12):
        raise ValueError(f"step must be positive and at most t_end = {t_end!r}, got {step!r}")
    save_every = _v.bounded_int(save_every, "save_every", 1, MAX_STEPS)
    n_steps, last = _grid(0.0, t_end, step)
    _checked_counts(2 * n, n_steps, save_every, "t_end and step")
    fun = _first_order(system, step, n_steps)
    try:
        t, states = _march(fun, 0.0, np.concatenate(start), step, n_steps, t_end, save_every)
    except _NonFinite as exc:
        raise ValueError(f"the response blew up (left the float range) at psi = {exc.time!r}, step "
                         f"{exc.step_index + 1}: the system "
                         "is unstable, or step is too large for RK4's stability, or q0/v0 are too large") from None
    return RK4Result(t=t, y=states, step=step, last_step=last, n_steps=n_steps, nfev=4 * n_steps)
