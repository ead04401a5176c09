r"""The elastic rotor of the book's Chapter 5: the blade's finite elements, reduced to modes, with its air loads.

* :func:`forward_flight_response` -- the blade's steady response in forward flight (§5.3, Figs 5.2-5.3):
  :func:`rotorlib.fem.reduce` with the air loads of :func:`rotorlib.aero.blade_forcing` for a
  :class:`~rotorlib.examples.FlightCase`, the periodic solution by time finite elements
  (:func:`rotorlib.timefe.periodic_response`), and the inflow of momentum theory
  (:func:`rotorlib.aero.forward_flight_inflow` or :func:`~rotorlib.aero.linear_inflow`) at the thrust of the
  computed response, iterated to a consistent pair.
* Beyond the book: :func:`forward_flight_stability` (Floquet exponents of the elastic blade against μ and the
  onset of instability), :func:`root_loads` and :func:`hub_loads` (force summation, and the blade sum that passes
  only multiples of the blade number to the hub), :func:`trim` (the controls for a thrust with no hub moment).
* :func:`hover_stability` -- the roots of the modal hover equation against the Lock number (§5.4,
  Figs 5.4-5.5): :func:`rotorlib.fem.reduce` of the blade at the rotor's speed with the aerodynamic matrices
  of :func:`rotorlib.aero.blade_forcing` (μ = 0), the constant-coefficient state matrix of Chapter 4, and
  its eigenvalues tracked along γ by :func:`rotorlib.stability.root_locus`.
"""

from dataclasses import dataclass, field

import numpy as np

from . import _validation as _v

__all__ = ["ForwardFlightResponse", "ForwardFlightStability", "HoverStability", "RotorLoads", "TrimResult",
           "forward_flight_response", "forward_flight_stability", "hover_stability", "hub_loads", "root_loads", "trim"]

#: Most Lock numbers of one sweep.
MAX_LOCK_NUMBERS = 10_000
#: Inflow models of :func:`forward_flight_response`.
INFLOWS = ("uniform", "linear")
#: Most flap modes of a reduced blade model.
MAX_MODES = 20
#: Largest advance ratio of :func:`forward_flight_response` (its air loads have no reverse flow).
MAX_ADVANCE_RATIO = 0.5
#: Largest blade slope |w'| of a response (tan 27°): beyond it the small-angle air loads do not apply.
MAX_SLOPE = 0.5
#: A ResolutionWarning when the time elements' error indicator exceeds this share of the largest tip deflection.
TIME_ERROR_WARN = 0.05
#: ... and a refusal beyond this share, where the error may be as large as the answer: on the stand-in rotor's three
#: cases with 1-2 coarse elements (3-9 nodes) the indicator measured 0.3 to 10 times the true error (against 24
#: elements), and cases past 0.5 had errors of 0.07 to 0.64 of the tip deflection.
TIME_ERROR_REFUSE = 0.5


@dataclass(frozen=True, eq=False)
class HoverStability:
    """Roots of the modal hover equation against the Lock number (from :func:`hover_stability`).

    Attributes
    ----------
    lock_numbers : ndarray, shape (m,)
        γ.
    roots : ndarray of complex, shape (m, 2 n_modes)
        Roots per rev; column j is one branch, tracked across γ.
    n_modes : int
        Modes kept.
    """

    lock_numbers: np.ndarray
    roots: np.ndarray
    n_modes: int

    def plot(self, ax=None):
        """The root locus, with γ marked along each branch.

        Parameters
        ----------
        ax : matplotlib Axes, optional
            The Axes to draw on; a new figure's Axes when None.
        """
        from . import plotting
        from .results import RootLocus

        ax = plotting.root_locus_plot(RootLocus(parameter_values=self.lock_numbers, eigenvalues=self.roots), ax=ax)
        ax.set_title(f"hover roots per rev against the Lock number ({self.n_modes} mode"
                     f"{'s' if self.n_modes > 1 else ''})")
        return ax


def hover_stability(rotor, lock_numbers, *, n_modes=1):
    r"""Roots per rev of the hovering elastic blade, :math:`A\ddot f + B\dot f + Cf = 0`, against γ (§5.4).

    The modal matrices come from :func:`rotorlib.fem.reduce` with the motion-dependent air loads of hover
    (:math:`-\tfrac{\gamma}{6}x\dot w` per unit span: damping only, no stiffness at μ = 0), scaled by
    :func:`rotorlib.fem.aero_scale`; at γ = 0 the roots are ±i ω̄ₖ/λ, the rotating frequencies per rev.

    Parameters
    ----------
    rotor : Rotor
        From :mod:`rotorlib.examples` (its blade, speed and hub offset are used; its own Lock number is not).
    lock_numbers : array_like, shape (m,)
        γ values, 1 to 10000 of them in [0, 100], in the order the branches are followed.
    n_modes : int, optional
        Flap modes kept, 1 to 20.

    Returns
    -------
    HoverStability

    Examples
    --------
    >>> from rotorlib.examples import hingeless_rotor
    >>> r = hover_stability(hingeless_rotor(), [0.0, 5.5])
    >>> [round(float(s.imag), 4) for s in r.roots[0]]
    [1.189, -1.189]
    """
    from .aero import blade_forcing
    from .fem import reduce
    from .stability import root_locus, state_matrix

    _check_rotor(rotor)
    gammas = np.atleast_1d(_v.bounded_array(lock_numbers, "lock_numbers", 0.0, 100.0))
    if gammas.ndim != 1 or not 1 <= gammas.size <= MAX_LOCK_NUMBERS:
        raise ValueError(f"lock_numbers must be a 1-D array of 1 to {MAX_LOCK_NUMBERS} values, got shape "
                         f"{gammas.shape}")
    n_modes = _v.bounded_int(n_modes, "n_modes", 1, MAX_MODES)
    beam = rotor.blade()
    forcing = blade_forcing(advance_ratio=0.0, inflow=0.0)   # the motion terms are all that stability needs
    unit = reduce(beam, forcing, speed=rotor.speed, n_modes=n_modes,
                  scale=_aero_scale(beam, rotor, lock_number=1.0))
    mass, damping, stiffness, _ = unit.coefficients(0.0)    # damping is linear in γ: the γ = 1 matrix, scaled

    def build(gamma):
        return state_matrix(mass, gamma * damping, stiffness)

    locus = root_locus(build, gammas)
    return HoverStability(lock_numbers=gammas, roots=locus.eigenvalues, n_modes=n_modes)


def _flap_inertia(beam, hub_offset):
    """J = I_b/(m₀R³) = ∫ m/m₀ (r/R)² d(r/R) over the blade, by 48-point Gauss quadrature in ξ."""
    t, w = np.polynomial.legendre.leggauss(48)
    xi, w = (t + 1.0) / 2.0, w / 2.0
    return (1.0 - hub_offset) * float(np.sum(w * beam._m(xi) * (hub_offset + (1.0 - hub_offset) * xi) ** 2))


def _aero_scale(beam, rotor, lock_number=None):
    r"""The load factor s of :func:`rotorlib.fem.reduce` for the rotor's blade, any mass distribution.

    :math:`s = \tfrac12\rho ca\,\Omega^2R^2L^3/EI_0 = \gamma\lambda^2 J\,R/(2L)` with the Lock number
    :math:`\gamma = \rho acR^4/I_b` and :math:`J = I_b/(m_0R^3)` (:func:`_flap_inertia`);
    :func:`rotorlib.fem.aero_scale` for a uniform blade (J = (1 - h³)/3).
    """
    gamma = rotor.lock_number if lock_number is None else lock_number
    return gamma * rotor.speed**2 * _flap_inertia(beam, rotor.hub_offset) / (2.0 * (1.0 - rotor.hub_offset))


def _check_rotor(rotor):
    from .examples import Rotor

    if not isinstance(rotor, Rotor):
        raise TypeError(f"rotor must be a rotorlib.examples.Rotor (e.g. hingeless_rotor()), got {_v.describe(rotor)}")


@dataclass(frozen=True, eq=False)
class ForwardFlightResponse:
    r"""The elastic blade's steady response in forward flight with its consistent inflow (from
    :func:`forward_flight_response`).

    Attributes
    ----------
    rotor : Rotor
        The rotor.
    case : FlightCase
        Controls, attitude and μ.
    inflow_model : str
        ``"uniform"``, or the linear model's name (``"drees"`` by default).
    inflow_field : float or LinearInflow
        The converged inflow: uniform λ, or the :class:`~rotorlib.results.LinearInflow`.
    thrust_coefficient : float
        :math:`C_T = \tfrac{\sigma a}{2}\int\langle\theta U_T^2 - U_TU_P\rangle_\psi\,dr` of the response.
    iterations : int
        Thrust evaluations (inflow → response → C_T) after the first (at zero thrust's inflow) until the blade's
        thrust and the inflow's agreed.
    history : ndarray, shape (iterations,)
        :math:`|C_T^{blade} - C_T^{inflow}|/C_T^{blade}` after each of them.
    time_error : float
        The time elements' error indicator: the largest ``|v − dq/dψ|`` of the tip over the revolution (v and q are
        separate unknowns, equal for the exact solution); measured 2-170 times the true error of w(R)/R.
    model : ReducedRotorModel
        The modal blade equation with the converged inflow's loads.
    response : TimeResponse
        The modal coordinates' periodic solution by time finite elements.
    """

    rotor: object
    case: object
    inflow_model: str
    inflow_field: object
    thrust_coefficient: float
    iterations: int
    history: np.ndarray = field(repr=False)
    time_error: float
    model: object = field(repr=False)
    response: object = field(repr=False)
    _tip: np.ndarray = field(repr=False)
    _root: np.ndarray = field(repr=False)

    @property
    def psi(self):
        """ndarray: the node times ψ of the time elements over [0, 2π] (rad)."""
        return self.response.psi

    @property
    def n_modes(self):
        """int: flap modes kept."""
        return self.model.mass.shape[0]

    @property
    def modal_coordinates(self):
        """ndarray, shape (n_modes, n_times): the modal coordinates f(ψ) at the node times."""
        return np.atleast_2d(self.response.displacement)

    @property
    def inflow(self):
        """float: the mean inflow λ over the disk (free stream and induced)."""
        field = self.inflow_field
        return float(field) if self.inflow_model == "uniform" else field.mean

    @property
    def thrust_per_solidity(self):
        """float: C_T/σ."""
        return self.thrust_coefficient / self.rotor.solidity

    @property
    def tip_deflection(self):
        """ndarray: the tip deflection w(R, ψ)/R at the node times."""
        return self._tip @ self.modal_coordinates

    def evaluate(self, psi):
        """The tip deflection w(R, ψ)/R at any azimuths (from the time elements' polynomials).

        Parameters
        ----------
        psi : float or array_like, shape (m,)
            Azimuths ψ (rad); any real (the response is periodic).

        Returns
        -------
        float or ndarray, shape (m,)
        """
        coords = np.asarray(self.response.evaluate(psi)).reshape(self.n_modes, -1)
        out = self._tip @ coords
        return float(out[0]) if np.ndim(psi) == 0 else out

    @property
    def root_moment(self):
        r"""ndarray: the root flap bending moment :math:`EI\,\partial^2w/\partial x^2` at the node times, over
        :math:`m_0\Omega^2R^3` (from the modes' curvature, the mode-displacement method; zero for a hinged root)."""
        return self._root @ self.modal_coordinates

    def harmonics(self, n_harmonics=6):
        """Mean and the cos nψ, sin nψ coefficients (n = 1..N) of the tip deflection w(R, ψ)/R.

        Parameters
        ----------
        n_harmonics : int, optional
            N, 1 to 100.

        Returns
        -------
        tuple of (float, ndarray (N,), ndarray (N,))
            The mean, the cosine and the sine coefficients (a discrete Fourier transform of 512 equally spaced
            azimuths of the element polynomials).
        """
        n_h = _v.bounded_int(n_harmonics, "n_harmonics", 1, 100)
        m = 512
        spectrum = np.fft.rfft(self.evaluate(2 * np.pi * np.arange(m) / m)) / m
        return float(spectrum[0].real), 2 * spectrum[1:n_h + 1].real, -2 * spectrum[1:n_h + 1].imag

    def plot(self, ax=None, *, label=None):
        """Plot the tip deflection over one revolution (node values as dots).

        Parameters
        ----------
        ax : matplotlib Axes, optional
            The Axes to draw on; a new figure's Axes when None.
        label : str, optional
            Legend label (default: μ and the inflow model).

        Returns
        -------
        matplotlib Axes
        """
        from . import plotting

        return plotting.tip_response(self, ax=ax, label=label)


def _azimuth_grid(edges, per_element=24):
    """Gauss-Legendre points over the time elements, with weights that average over the period."""
    t, w = np.polynomial.legendre.leggauss(per_element)
    half = np.diff(edges)[:, None] / 2
    points = (edges[:-1, None] + half * (t[None, :] + 1.0)).ravel()
    weights = (half * w[None, :]).ravel()
    return points, weights / weights.sum()


def forward_flight_response(rotor, case, *, inflow="uniform", n_modes=5, time_elements=4, time_nodes=17,
                            nodes="lobatto", linear_model="drees", tol=1e-10, max_iter=50):
    r"""The elastic blade's steady flap response in forward flight, with a consistent inflow (§5.3, Figs 5.2-5.3).

    The blade equation (x = r/R, w over R, ψ = Ωt, dots ψ-derivatives, κ = 1/λ²)

    .. math::
        \kappa w'''' + \ddot w - [\tfrac12(1 - x^2)w']' = \tfrac{\gamma}{6}(\theta U_T^2 - U_TU_P), \qquad
        U_T = x + \mu\sin\psi, \quad U_P = \lambda(x, \psi) + \dot w + \mu w'\cos\psi,

    with :math:`\theta = \theta_0 + \theta_{tw}(x - 0.75) + \theta_{1c}\cos\psi + \theta_{1s}\sin\psi`, is
    reduced to the first ``n_modes`` rotating flap modes (:func:`rotorlib.fem.reduce`) and its periodic solution
    found by time finite elements (:func:`rotorlib.timefe.periodic_response`). The inflow is momentum theory's
    at the disk angle :math:`\alpha = -\alpha_s`: uniform (:func:`rotorlib.aero.forward_flight_inflow`), or
    linear with the gradients on the induced part only (:func:`rotorlib.aero.linear_inflow`, Drees by default),
    at the thrust :math:`C_T = \tfrac{\sigma a}{2}\int_e^1\langle\theta U_T^2 - U_TU_P\rangle_\psi\,dx` of the
    computed response, the blade's motion included in :math:`U_P`.

    The response is linear in the inflow's parameters (its mean, and the two gradients), so it is solved, with
    one factorization of the time-element matrix, for the controls and for each parameter; each thrust
    evaluation of the inflow loop, and the final response, only combine those solutions. The loop is a secant
    iteration on :math:`C_T^{blade}(\lambda(C_T)) - C_T`, started by one fixed-point step, until the two agree
    to ``tol``. The time elements are checked by convergence, not by the free-motion rule of
    :func:`~rotorlib.timefe.periodic_response` (its :class:`~rotorlib.timefe.ResolutionWarning` is about
    transients, which a periodic response does not contain): for the stand-in rotor the defaults agree with 24
    elements to 1e-12 in w/R, the book's one element of 17 equispaced nodes to about 1e-5.

    Parameters
    ----------
    rotor : Rotor
        From :mod:`rotorlib.examples` (its blade, γ, σ, a, λ and hub offset).
    case : FlightCase
        μ, the controls and the shaft tilt (e.g. one of :func:`rotorlib.examples.book_flight_cases`).
    inflow : {"uniform", "linear"}, optional
        Momentum inflow, uniform or linear over the disk.
    n_modes : int, optional
        Rotating flap modes kept, 1 to 20 (and at most the blade's degrees of freedom).
    time_elements : int, optional
        Time elements over the revolution, 1 to 2000 (the book: 1).
    time_nodes : int, optional
        Nodes per time element, 2 to 60 (the book: 17).
    nodes : {"lobatto", "equispaced"}, optional
        Node placement in each time element (the book: ``"equispaced"``).
    linear_model : str, optional
        The gradient model of ``inflow="linear"``: a name of :data:`rotorlib.aero.INFLOW_MODELS`.
    tol : float, optional
        Agreement of the blade's thrust with the inflow's, in C_T, in [1e-14, 1e-3].
    max_iter : int, optional
        Most thrust evaluations of the inflow loop, 2 to 200.

    Returns
    -------
    ForwardFlightResponse

    Raises
    ------
    ValueError
        For bad arguments; when the controls give no positive thrust (momentum theory has no inflow for it);
        when the inflow loop does not converge (the message gives its residual).

    References
    ----------
    Ganguli & Panchore (2016), Sections 5.3, 2.14 and 3.2; Johnson (1980), Sections 4.1 and 5.2.

    Examples
    --------
    >>> from rotorlib.examples import book_flight_cases, hingeless_rotor
    >>> r = forward_flight_response(hingeless_rotor(), book_flight_cases()[1])
    >>> r.iterations < 10
    True
    """
    import warnings

    from .aero import INFLOW_MODELS, blade_forcing, forward_flight_inflow, linear_inflow
    from .aero.momentum import MAX_THRUST_COEFFICIENT
    from .examples import FlightCase
    from .fem import reduce
    from .results import LinearInflow
    from .timefe import MAX_ELEMENTS, MAX_NODES, NODE_PLACEMENTS, ResolutionWarning, periodic_responses, superpose

    _check_rotor(rotor)
    if not isinstance(case, FlightCase):
        raise TypeError(f"case must be a rotorlib.examples.FlightCase (e.g. book_flight_cases()[0]), got "
                        f"{_v.describe(case)}")
    inflow = _v.choice(inflow, "inflow", INFLOWS)
    linear_model = _v.choice(linear_model, "linear_model", tuple(m for m in INFLOW_MODELS if m != "uniform"))
    if inflow == "uniform" and linear_model != "drees":
        raise ValueError(f"linear_model = {linear_model!r} applies only with inflow='linear' (inflow is 'uniform')")
    tol = _v.bounded(tol, "tol", 1e-14, 1e-3)
    max_iter = _v.bounded_int(max_iter, "max_iter", 2, 200)
    time_elements = _v.bounded_int(time_elements, "time_elements", 1, MAX_ELEMENTS)
    time_nodes = _v.bounded_int(time_nodes, "time_nodes", 3, MAX_NODES,
                                why="two-node elements give no estimate of their own error")
    nodes = _v.choice(nodes, "nodes", NODE_PLACEMENTS)
    beam = rotor.blade()
    n_modes = _v.bounded_int(n_modes, "n_modes", 1, min(MAX_MODES, beam.n_dof),
                             why=f"the blade has {beam.n_dof} degrees of freedom")
    mu, h = case.advance_ratio, rotor.hub_offset
    _check_case(case, h)
    controls = _forcing_controls(case)
    scale = _aero_scale(beam, rotor)

    def field(ct):
        if inflow == "uniform":
            return forward_flight_inflow(ct, advance_ratio=mu, disk_angle=-case.shaft_tilt, tol=1e-14).inflow
        return linear_inflow(ct, advance_ratio=mu, disk_angle=-case.shaft_tilt, model=linear_model)

    def model_of(forcing):
        return reduce(beam, forcing, speed=rotor.speed, n_modes=n_modes, scale=scale)

    # The response is linear in the loads: one factorization of the time-element matrix serves the controls
    # and unit inflows (mean λ = 1; λi = 1 with one gradient 1, its mean's share removed below), no controls.
    model = model_of(blade_forcing(**controls, inflow=0.0))
    zero = dict(controls, collective=0.0, twist=0.0, cyclic_cos=0.0, cyclic_sin=0.0)
    units = [1.0] if inflow == "uniform" else [
        1.0, *(LinearInflow(uniform=0.0, induced=1.0, kx=kx, ky=1.0 - kx, model="unit", wake_skew=0.0)
               for kx in (1.0, 0.0))]
    loads = [model_of(blade_forcing(**zero, inflow=unit))._coefficients for unit in units]
    base, *solved = periodic_responses(model.system(), [lambda psi, load=load: load(psi)[3] for load in loads],
                                       n_elements=time_elements, n_nodes=time_nodes, nodes=nodes)
    psi, weights = _azimuth_grid(base.edges)
    x = beam.quadrature.points.ravel()
    dr = (1.0 - h) * beam.quadrature.weights.ravel()
    r = h + (1.0 - h) * x
    shape, slope = (beam.shape_values(model.modes, x, derivative=d) for d in (0, 1))

    def motion(resp):   # modal displacement and velocity on the azimuth grid, (n_psi, n_modes) each
        return (np.asarray(resp.evaluate(psi)).reshape(n_modes, -1).T,
                np.asarray(resp.velocity_at(psi)).reshape(n_modes, -1).T)

    parts = [motion(resp) for resp in solved]
    parts[1:] = [(f - parts[0][0], v - parts[0][1]) for f, v in parts[1:]]
    solved[1:] = [superpose(resp, [(-1.0, solved[0])]) for resp in solved[1:]]
    base_f, base_v = motion(base)

    def coefficients(value):
        return (value,) if inflow == "uniform" else (value.mean, *value.gradients)

    def thrust(value):
        coef = coefficients(value)
        f = base_f + sum(c * p[0] for c, p in zip(coef, parts, strict=True))
        v = base_v + sum(c * p[1] for c, p in zip(coef, parts, strict=True))
        rate, w_slope = (1.0 - h) * v @ shape.T, f @ slope.T                  # w* and w' over the blade
        _small_angles(np.max(np.abs(w_slope)), case, rotor)
        load = blade_forcing(**controls, inflow=value).evaluate(r[None, :], psi[:, None], rate=rate, slope=w_slope)
        return 0.5 * rotor.solidity * rotor.lift_slope * float(weights @ load @ dr)

    def residual(ct):
        value = field(ct)
        return thrust(value) - ct, value

    ct_old = 0.0
    g_old, value = residual(ct_old)
    if not g_old > 0:
        raise ValueError(f"case gives no positive thrust (C_T = {g_old:.3g} at the inflow of zero thrust): the "
                         "momentum inflow of rotorlib.aero needs C_T > 0; raise the collective")
    history = [1.0]                              # |C_T(blade) - C_T(inflow)| / C_T(blade); zero thrust assumed first
    ct = min(g_old, MAX_THRUST_COEFFICIENT)      # one fixed-point step: the thrust at the zero-thrust inflow
    while True:
        g, value = residual(ct)
        history.append(abs(g) / abs(g + ct))
        if history[-1] <= tol:
            break
        if len(history) >= max_iter:
            raise ValueError(f"the inflow loop did not converge in max_iter = {max_iter} thrust evaluations: "
                             f"|C_T(blade) - C_T(inflow)| / C_T = {history[-1]:.3g} > tol = {tol:g} "
                             f"(at C_T = {ct:.6g})")
        step = -g * (ct - ct_old) / (g - g_old) if g != g_old else -g
        ct_old, g_old = ct, g
        ct = min(max(ct + step, 0.5 * ct), MAX_THRUST_COEFFICIENT)     # secant, kept in momentum theory's range
    coef = coefficients(value)            # the converged response, by the same superposition
    for array in (base.psi, base.edges):
        array.setflags(write=False)
    response = superpose(base, zip(coef, solved, strict=True))
    model = model_of(blade_forcing(**controls, inflow=value))
    tip = (1.0 - h) * beam.shape_values(model.modes, 1.0)
    # the time elements' own error indicator: v and dq/dψ are separate unknowns, equal for the exact solution
    # (measured 2-170 times the true error of the tip deflection, from 1e-13 to 2e-2)
    mismatch = float(np.max(np.abs(tip @ np.asarray(response.velocity_mismatch(psi)).reshape(n_modes, -1))))
    size = float(np.max(np.abs(tip @ np.asarray(response.evaluate(psi)).reshape(n_modes, -1))))
    if mismatch > TIME_ERROR_REFUSE * size:
        raise ValueError(f"the time elements cannot follow this response: |v - dq/dψ| at the tip reaches "
                         f"{mismatch:.2g}, {mismatch / size:.0%} of the largest tip deflection, so the answer is not "
                         f"returned; use more time_elements or time_nodes (the defaults, 4 x 17, are good to ~1e-12 "
                         "for the stand-in rotor)")
    if mismatch > TIME_ERROR_WARN * size:
        warnings.warn(f"the time elements do not resolve this response: |v - dq/dψ| at the tip reaches "
                      f"{mismatch:.2g}, {mismatch / size:.0%} of the largest tip deflection; use more time_elements or "
                      f"time_nodes (the defaults, 4 x 17, are good to ~1e-12 for the stand-in rotor)",
                      ResolutionWarning, stacklevel=2)
    ei = float(beam._ei(np.zeros(1))[0])
    root = ei * (1.0 - h) ** 3 * beam.shape_values(model.modes, 0.0, derivative=2) / rotor.speed**2
    for array in (tip, root):
        array.setflags(write=False)
    name = "uniform" if inflow == "uniform" else linear_model
    return ForwardFlightResponse(rotor=rotor, case=case, inflow_model=name, inflow_field=value,
                                 thrust_coefficient=float(ct), iterations=len(history) - 1,
                                 history=_frozen(np.array(history[1:])), time_error=mismatch, model=model,
                                 response=response, _tip=tip, _root=root)


def _forcing_controls(case):
    """The case's μ and pitch as :func:`rotorlib.aero.blade_forcing` takes them: its θ = collective + twist·r
    starts at the root, the case's collective is at 0.75R."""
    return dict(advance_ratio=case.advance_ratio, collective=case.collective - 0.75 * case.twist, twist=case.twist,
                cyclic_cos=case.cyclic_cos, cyclic_sin=case.cyclic_sin)


def _frozen(array):
    array.setflags(write=False)
    return array


def _check_case(case, hub_offset):
    """The flight case within the equation's range: μ, pitch along the blade, the free-stream inflow."""
    mu = case.advance_ratio
    if mu > MAX_ADVANCE_RATIO:
        raise ValueError(f"case has advance_ratio = {mu:g}; forward_flight_response takes at most "
                         f"{MAX_ADVANCE_RATIO:g}: its air loads have no reverse-flow region, which beyond that "
                         f"covers much of the retreating side")
    for where, x in (("root", hub_offset), ("tip", 1.0)):
        pitch = case.collective + case.twist * (x - 0.75)
        if not abs(pitch) < np.pi / 2:
            raise ValueError(f"case gives a pitch of {np.degrees(pitch):.0f}° at the blade {where} "
                             f"(θ0 + θtw(x - 0.75)); the small-angle air loads need far less than 90°")
    climb = mu * np.tan(-case.shaft_tilt)
    if not abs(climb) <= 0.5:
        raise ValueError(f"case's shaft_tilt = {case.shaft_tilt:g} rad gives a free-stream inflow μ tan αs = "
                         f"{-climb:.3g} through the disk; at most 0.5 in magnitude is accepted")


def _small_angles(largest_slope, case, rotor):
    if largest_slope > MAX_SLOPE:
        raise ValueError(f"case flaps the blade of rotor (lock_number = {rotor.lock_number:g}) to slopes of "
                         f"{np.degrees(np.arctan(largest_slope)):.0f}°, beyond the small-angle model (at most "
                         f"{np.degrees(np.arctan(MAX_SLOPE)):.0f}° accepted): reduce the case's collective or cyclic, "
                         "or the rotor's Lock number")


# ---- beyond the book: forward-flight stability, loads, trim ---------------------------------------------------
#: Most advance ratios of one stability sweep.
MAX_SWEEP = 2000
#: Most modes of a stability sweep: beyond, the fastest modes (40/rev and more) make Magnus take thousands of pieces.
MAX_STABILITY_MODES = 8
#: A branch may move at most this far (per rev) from its extrapolated value between two samples.
MAX_BRANCH_STEP = 0.2
#: Smallest |multiplier| relative to the largest that one period's transition matrix resolves.
MIN_MULTIPLIER_RATIO = 1e-12


@dataclass(frozen=True, eq=False)
class ForwardFlightStability:
    """Floquet exponents of the elastic blade's free motion against μ (from :func:`forward_flight_stability`).

    Attributes
    ----------
    advance_ratios : ndarray, shape (m,)
        μ, ascending.
    exponents : ndarray of complex, shape (m, 2 n_modes)
        Characteristic exponents per rev; column j is one branch followed along μ, its imaginary part continued
        from the hover frequencies (Floquet theory fixes it only up to a whole number per rev, §4.4).
    multipliers : ndarray of complex, shape (m, 2 n_modes)
        The Floquet multipliers e^{2π s}, in the same columns.
    n_modes : int
        Modes kept.
    onset : StabilityOnset or None
        The first μ of the sweep's range where a multiplier leaves the unit circle (located by
        :func:`rotorlib.stability.instability_onset` between the bracketing samples); None if stable throughout.
    """

    advance_ratios: np.ndarray
    exponents: np.ndarray
    multipliers: np.ndarray
    n_modes: int
    onset: object

    @property
    def onset_advance_ratio(self):
        """float or None: the onset μ (None when the blade stays stable over the sweep)."""
        return None if self.onset is None else self.onset.parameter

    @property
    def largest_modulus(self):
        """ndarray, shape (m,): max ``|multiplier|`` at each μ."""
        return np.max(np.abs(self.multipliers), axis=1)

    def plot(self, ax=None):
        """Damping (Re s) and frequency (Im s) of every branch against μ, the onset marked.

        Parameters
        ----------
        ax : pair of matplotlib Axes, optional
            The two Axes to draw on; a new figure's when None.

        Returns
        -------
        (Axes, Axes)
        """
        from . import plotting

        return plotting.floquet_sweep(self, ax=ax)


def _unfold(folded, previous, slope):
    """Each branch's next exponent: the folded exponents plus whole numbers of i/rev, assigned to the branches
    (extrapolated by ``slope``) at least total distance."""
    from scipy.optimize import linear_sum_assignment

    predicted = previous + slope
    shift = np.round(predicted.imag[:, None] - folded.imag[None, :])             # (branch, exponent)
    candidates = folded[None, :] + 1j * shift
    distance = np.abs(candidates - predicted[:, None])
    rows, cols = linear_sum_assignment(distance)
    out = np.empty_like(previous)
    out[rows] = candidates[rows, cols]
    return out, cols, float(np.max(distance[rows, cols]))


def forward_flight_stability(rotor, advance_ratios, *, n_modes=3):
    r"""Floquet stability of the elastic blade in forward flight against μ, with the onset of instability.

    The free motion of the modal blade equation :math:`A\ddot f + B(\psi)\dot f + C(\psi)f = 0`
    (:func:`rotorlib.fem.reduce` with the motion-dependent air loads of :func:`rotorlib.aero.blade_forcing`;
    the controls and the inflow enter only the forcing, so they do not change stability) goes through
    :func:`rotorlib.stability.floquet` (sixth-order Magnus) at every μ. The exponents are followed from the
    hover eigenvalues (the constant-coefficient problem of §4.2, Chapter 4) by continuity, each step assigning
    the folded exponents to the branches. Where the largest multiplier first exceeds 1 the onset is located by
    :func:`rotorlib.stability.instability_onset` between the two bracketing samples.

    Parameters
    ----------
    rotor : Rotor
        From :mod:`rotorlib.examples` (blade, γ, λ, hub offset).
    advance_ratios : array_like, shape (m,)
        μ values, ascending, 2 to 2000 of them in [0, 3] (beyond 0.5 the air loads lack reverse flow: the
        stability of this equation, as in §4.7, not of a real rotor).
    n_modes : int, optional
        Rotating flap modes kept, 1 to 8.

    Returns
    -------
    ForwardFlightStability

    Raises
    ------
    ValueError
        For bad arguments; when the sweep starts unstable; when a sample step is too coarse to tell the branches
        apart (an exponent lands more than 0.2/rev from its extrapolation); when a mode decays by more than
        1e-12 per revolution (its exponent is below the round-off of the transition matrix).

    Examples
    --------
    >>> from rotorlib.examples import hingeless_rotor
    >>> r = forward_flight_stability(hingeless_rotor(), [0.0, 0.3], n_modes=1)
    >>> r.onset is None, bool(np.all(r.exponents.real < 0))
    (True, True)
    """
    from .aero import blade_forcing
    from .fem import reduce
    from .stability import eigen_stability, floquet, instability_onset, state_matrix

    _check_rotor(rotor)
    mus = np.atleast_1d(_v.bounded_array(advance_ratios, "advance_ratios", 0.0, _v.MAX_STABILITY_ADVANCE_RATIO))
    if mus.ndim != 1 or not 2 <= mus.size <= MAX_SWEEP:
        raise ValueError(f"advance_ratios must be a 1-D array of 2 to {MAX_SWEEP} values, got shape {mus.shape}")
    if not np.all(np.diff(mus) > 0):
        raise ValueError("advance_ratios must be strictly ascending (the branches are followed along them)")
    beam = rotor.blade()
    n_modes = _v.bounded_int(n_modes, "n_modes", 1, min(MAX_STABILITY_MODES, beam.n_dof),
                             why="higher modes make one period's transition matrix very stiff")
    scale = _aero_scale(beam, rotor)

    def model(mu):
        return reduce(beam, blade_forcing(advance_ratio=mu, inflow=0.0), speed=rotor.speed, n_modes=n_modes,
                      scale=scale)

    def analyse(mu):
        return floquet(model(mu).system().homogeneous())

    results = [analyse(mu) for mu in mus]
    # the first branch values: the eigenvalues of the azimuth-averaged equation (exact in hover)
    grid = 2 * np.pi * np.arange(64) / 64
    mass, damping, stiffness, _ = model(mus[0]).system().at(grid)
    start = eigen_stability(state_matrix(mass[0], damping.mean(axis=0), stiffness.mean(axis=0))).eigenvalues
    exponents = np.empty((mus.size, 2 * n_modes), dtype=complex)
    multipliers = np.empty_like(exponents)
    previous, slope = start, np.zeros_like(start)
    for i, result in enumerate(results):
        small = np.min(np.abs(result.multipliers)) / np.max(np.abs(result.multipliers))
        if not small > MIN_MULTIPLIER_RATIO:
            raise ValueError(f"at μ = {mus[i]:g} a mode of this rotor (lock_number = {rotor.lock_number:g}) decays "
                             f"by {small:.1e} over one revolution, below the round-off of the transition matrix: "
                             "its exponent cannot be resolved (a lower Lock number, or fewer modes)")
        exponents[i], order, jump = _unfold(result.exponents, previous, slope)
        if i and jump > MAX_BRANCH_STEP:
            raise ValueError(f"advance_ratios are too coarse to follow the branches: between μ = {mus[i - 1]:g} and "
                             f"{mus[i]:g} an exponent is {jump:.2f}/rev from its prediction (at most "
                             f"{MAX_BRANCH_STEP:g}); sample more finely")
        multipliers[i] = result.multipliers[order]
        slope = exponents[i] - previous if i else np.zeros_like(start)
        previous = exponents[i]
    largest = np.max(np.abs(multipliers), axis=1)
    onset = None
    beyond = np.flatnonzero(largest > 1.0)
    if beyond.size:
        k = int(beyond[0])
        if k == 0:
            raise ValueError(f"the blade is already unstable at the first advance ratio, μ = {mus[0]:g}: start the "
                             "sweep where it is stable")
        onset = instability_onset(analyse, float(mus[k - 1]), float(mus[k]), step=float(mus[k] - mus[k - 1]))
    for array in (mus, exponents, multipliers):
        array.setflags(write=False)
    return ForwardFlightStability(advance_ratios=mus, exponents=exponents, multipliers=multipliers,
                                  n_modes=n_modes, onset=onset)


#: Azimuths per blade passage of the loads' grid (the grid has this many times n_blades points).
LOAD_POINTS_PER_BLADE = 64


@dataclass(frozen=True, eq=False)
class RotorLoads:
    r"""Loads over one revolution on an equally spaced azimuth grid, with their harmonics (from :func:`root_loads`
    and :func:`hub_loads`).

    Forces are in units of :math:`m_0\Omega^2R^2`, moments of :math:`m_0\Omega^2R^3` (m₀ the blade's reference
    mass per length).

    Attributes
    ----------
    psi : ndarray, shape (m,)
        Azimuths 2πj/m of blade 1 (rad).
    names : tuple of str
        The quantities, one per column of ``values``.
    values : ndarray, shape (m, q)
        Each quantity at each azimuth.
    harmonics : ndarray of complex, shape (m // 2 + 1, q)
        Row k: the k/rev coefficients c_k, quantity(ψ) = Re Σ_k c_k e^{ikψ} (c_0 the mean; ``|c_k|`` the amplitude).
    n_blades : int
        Blades summed (1 for one blade's root loads).
    """

    psi: np.ndarray
    names: tuple
    values: np.ndarray
    harmonics: np.ndarray
    n_blades: int

    def __getitem__(self, name):
        """The values of one quantity over the grid.

        Parameters
        ----------
        name : str
            One of :attr:`names`.
        """
        name = _v.choice(name, "name", self.names)
        return self.values[:, self.names.index(name)]

    def amplitude(self, name, harmonic):
        """``|c_k|``, the amplitude of one quantity's k/rev harmonic (its mean for k = 0).

        Parameters
        ----------
        name : str
            One of :attr:`names`.
        harmonic : int
            k, 0 to m/2.
        """
        name = _v.choice(name, "name", self.names)
        k = _v.bounded_int(harmonic, "harmonic", 0, self.harmonics.shape[0] - 1)
        return float(abs(self.harmonics[k, self.names.index(name)]))

    def plot(self, ax=None, *, n_harmonics=12):
        """Each quantity over the revolution (left) and the bar chart of its harmonic amplitudes (right).

        Parameters
        ----------
        ax : pair of matplotlib Axes, optional
            The two Axes to draw on; a new figure's when None.
        n_harmonics : int, optional
            Harmonics shown in the bar chart, 1 to 64 (and at most half the grid's azimuths).

        Returns
        -------
        (Axes, Axes)
        """
        from . import plotting

        return plotting.rotor_loads(self, ax=ax, n_harmonics=n_harmonics)


def _fourier(values):
    """c_k of equally spaced samples (m, q): c_0 the mean, c_k = 2 X_k / m for k ≥ 1 (the Nyquist row halved)."""
    m = values.shape[0]
    c = np.fft.rfft(values, axis=0) / m
    c[1:] *= 2.0
    if m % 2 == 0:
        c[-1] /= 2.0
    return c


def _loads_record(psi, names, values, n_blades):
    values = np.ascontiguousarray(values)
    harmonics = _fourier(values)
    for array in (psi, values, harmonics):
        array.setflags(write=False)
    return RotorLoads(psi=psi, names=tuple(names), values=values, harmonics=harmonics, n_blades=n_blades)


def _blade_loads(response, psi):
    """Root vertical shear and flap moment of one blade at the azimuths ``psi``, by force summation."""
    from .aero import blade_forcing

    rotor, case, model = response.rotor, response.case, response.model
    beam, h = rotor.blade(), rotor.hub_offset
    n = response.n_modes
    f = np.asarray(response.response.evaluate(psi)).reshape(n, -1)
    v = np.asarray(response.response.velocity_at(psi)).reshape(n, -1)
    mass, damping, stiffness, forcing = model.system().at(psi)
    acc = np.linalg.solve(mass[0], (forcing - np.einsum("pab,bp->pa", damping, v)
                                    - np.einsum("pab,bp->pa", stiffness, f)).T)              # A f'' = D - B f' - C f
    t, wt = np.polynomial.legendre.leggauss(48)
    xi, wt = (t + 1.0) / 2.0, wt / 2.0
    r, dr = h + (1.0 - h) * xi, (1.0 - h) * wt
    shape = beam.shape_values(model.modes, xi).reshape(xi.size, n)
    slope = beam.shape_values(model.modes, xi, derivative=1).reshape(xi.size, n)
    w, rate, accel = ((1.0 - h) * shape @ q for q in (f, v, acc))                            # over R, (r, ψ)
    load = blade_forcing(**_forcing_controls(case), inflow=response.inflow_field).evaluate(
        r[:, None], psi[None, :], rate=rate, slope=slope @ f)
    m = beam._m(xi)[:, None]
    inertia = _flap_inertia(beam, h)                                                          # J = I_b/(m₀R³)
    net = 0.5 * rotor.lock_number * inertia * load - m * accel      # air minus inertia, per unit span / m₀Ω²R
    shear = dr @ net
    moment = (dr * (r - h)) @ net - (dr * r) @ (m * w)              # ... and the centrifugal force's arm w
    return shear, moment


def root_loads(response):
    r"""The blade's root vertical shear and flap bending moment over a revolution, by force summation.

    Force summation adds up what acts on the blade outboard of the root, the air load
    :math:`\tfrac{\gamma J}{2}F` (with :math:`J = I_b/m_0R^3`, 1/3 for a uniform blade) less the inertia
    :math:`m\ddot w`, and for the moment the centrifugal force :math:`m r\,dr` on its arm :math:`w`:

    .. math::
        S = \int_e^R\left(\tfrac{\gamma J}{2}F - m\ddot w\right)dr, \qquad
        M = \int_e^R\left(\tfrac{\gamma J}{2}F - m\ddot w\right)(r - e)\,dr - \int_e^R m\,r\,w\,dr .

    It needs only the modal response, not the modes' curvature, and so converges much faster in the modes than
    the mode-displacement moment :attr:`ForwardFlightResponse.root_moment` (page 24: 2e-4 with three modes,
    against 3e-3 with twelve). The accelerations come from the modal equation itself.

    Parameters
    ----------
    response : ForwardFlightResponse
        From :func:`forward_flight_response`.

    Returns
    -------
    RotorLoads
        ``names`` ``("shear", "moment")``, on 64 n_blades azimuths.

    Examples
    --------
    >>> from rotorlib.examples import book_flight_cases, hingeless_rotor
    >>> loads = root_loads(forward_flight_response(hingeless_rotor(), book_flight_cases()[1]))
    >>> loads.names, loads.values.shape
    (('shear', 'moment'), (256, 2))
    """
    if not isinstance(response, ForwardFlightResponse):
        raise TypeError(f"response must be a ForwardFlightResponse (from forward_flight_response), got "
                        f"{_v.describe(response)}")
    # a record whose fields were replaced by hand fails inside the summation: say so, naming the argument
    try:
        m = LOAD_POINTS_PER_BLADE * _v.positive_int(response.rotor.n_blades, "n_blades")
        psi = 2 * np.pi * np.arange(m) / m
        shear, moment = _blade_loads(response, psi)
    except (TypeError, ValueError, AttributeError, IndexError) as exc:
        raise ValueError(f"response is not a consistent ForwardFlightResponse (its fields are not those "
                         f"forward_flight_response made): {exc}") from exc
    if not (np.all(np.isfinite(shear)) and np.all(np.isfinite(moment))):
        raise ValueError("response gives loads that are not finite: its fields are not those forward_flight_response "
                         "made")
    return _loads_record(psi, ("shear", "moment"), np.stack([shear, moment], axis=1), 1)


def hub_loads(response):
    r"""The rotor's hub loads over a revolution: all blades' root loads summed in the non-rotating frame.

    Blade k (k = 0 … N − 1) is at azimuth :math:`\psi_k = \psi + 2\pi k/N`; with its root shear
    :math:`S(\psi_k)` and flap moment :math:`M(\psi_k)` from :func:`root_loads`, and :math:`M_h = M + eS` the
    moment about the hub centre (the shear acts at the offset e), the hub vertical force and the roll and pitch
    moments are

    .. math::
        F_z = \sum_k S(\psi_k), \qquad M_x = \sum_k M_h(\psi_k)\sin\psi_k, \qquad
        M_y = -\sum_k M_h(\psi_k)\cos\psi_k

    (:math:`M_x` positive with the advancing side up, :math:`M_y` positive nose up; Johnson 1980, §12.1). In
    steady flight all blades make the same motion, so the sum passes only the harmonics pN of the vertical force
    (p = 0, 1, ...) and, of the moments, the blade harmonics pN ± 1: the rest cancels.

    Parameters
    ----------
    response : ForwardFlightResponse
        From :func:`forward_flight_response`; the rotor's ``n_blades`` are summed.

    Returns
    -------
    RotorLoads
        ``names`` ``("vertical_force", "roll_moment", "pitch_moment")``; ``harmonics[k]`` the k/rev content.

    Examples
    --------
    >>> from rotorlib.examples import book_flight_cases, hingeless_rotor
    >>> hub = hub_loads(forward_flight_response(hingeless_rotor(), book_flight_cases()[1]))
    >>> hub.amplitude("vertical_force", 1) < 1e-12 * hub.amplitude("vertical_force", 0)
    True
    """
    blade = root_loads(response)
    n, m = response.rotor.n_blades, blade.psi.size
    shift = m // n                                                  # the grid holds a whole passage per blade
    shear, moment = blade["shear"], blade["moment"]
    fz, mx, my = np.zeros(m), np.zeros(m), np.zeros(m)
    about_hub = moment + response.rotor.hub_offset * shear         # the root shear acts at the offset e
    for k in range(n):
        psi_k = blade.psi + 2 * np.pi * k / n
        s_k, m_k = np.roll(shear, -k * shift), np.roll(about_hub, -k * shift)   # at ψ + 2πk/N on the grid
        fz += s_k
        mx += m_k * np.sin(psi_k)
        my -= m_k * np.cos(psi_k)
    return _loads_record(blade.psi.copy(), ("vertical_force", "roll_moment", "pitch_moment"),
                         np.stack([fz, mx, my], axis=1), n)


@dataclass(frozen=True, eq=False)
class TrimResult:
    r"""Controls that fly the rotor at a thrust with no hub moment (from :func:`trim`).

    Attributes
    ----------
    case : FlightCase
        The trimmed case: μ, θ0 (at 0.75R), θtw, θ1c, θ1s and αs.
    response : ForwardFlightResponse
        The blade's response at the trimmed controls.
    residual : ndarray, shape (3,)
        :math:`C_T/C_T^* - 1` and the two trim moments over the mean root shear at the solution (see :func:`trim`;
        for a hinged blade without offset the 1/rev tip flapping, over R).
    iterations : int
        Newton steps taken.
    history : ndarray, shape (iterations + 1, 4)
        θ0, θ1c, θ1s (rad) and the largest ``|residual|`` before each step and at the end.
    """

    case: object
    response: object = field(repr=False)
    residual: np.ndarray
    iterations: int
    history: np.ndarray = field(repr=False)

    @property
    def controls(self):
        """(float, float, float): θ0 at 0.75R, θ1c and θ1s in rad."""
        return self.case.collective, self.case.cyclic_cos, self.case.cyclic_sin

    @property
    def convergence_rates(self):
        """ndarray: the order estimates log(r_{k+1}/r_k) / log(r_k/r_{k-1}) of successive largest residuals r_k (2 for
        quadratic convergence once the start is close; empty with fewer than three residuals)."""
        r = self.history[:, 3]
        r = r[r > 0]
        return np.log(r[2:] / r[1:-1]) / np.log(r[1:-1] / r[:-2]) if r.size > 2 else np.array([])


def _trim_moments(response, scale):
    """The 1/rev cos and sin parts of the blade's moment about the hub centre, M + eS (force summation), over
    ``scale``; for a hinged blade without offset, whose hub takes no moment, of the tip deflection (over R): zero
    first-harmonic flapping relative to the shaft."""
    if response.rotor.root == "hinged" and response.rotor.hub_offset == 0:
        _, cos, sin = response.harmonics(1)
        return float(cos[0]), float(sin[0])
    loads = root_loads(response)
    c1 = loads.harmonics[1, 1] + response.rotor.hub_offset * loads.harmonics[1, 0]
    return float(c1.real) / scale, float(-c1.imag) / scale


def trim(rotor, *, advance_ratio, thrust_coefficient, shaft_tilt, inflow="uniform", twist=-0.13962634015954636,
         n_modes=5, tol=1e-10, max_iter=20):
    r"""Moment trim: the collective and cyclic pitch that give the thrust ``thrust_coefficient`` with zero mean hub
    pitch and roll moments, by Newton's method with a finite-difference Jacobian.

    The mean hub moments of N blades are :math:`(N/2)(M_{1s}, -M_{1c})` with :math:`M_{1c}, M_{1s}` the 1/rev
    harmonics of each blade's moment about the hub centre, :math:`M + eS` (:func:`hub_loads`), so the trim
    conditions, made dimensionless by the target and by the mean root shear :math:`S_0 = \gamma JC_T^*/(a\sigma)`
    (:math:`J = I_b/m_0R^3`), are

    .. math::
        C_T/C_T^* - 1 = 0, \qquad M_{1c}/S_0 = 0, \qquad M_{1s}/S_0 = 0,

    each evaluation a :func:`forward_flight_response` (its own inflow loop to 1e-13) and :func:`root_loads`. A
    hinged blade without offset passes no moment to the hub whatever the controls; for it the conditions are zero
    1/rev flapping of the tip relative to the shaft, the classical trim of an articulated rotor. The start is
    :math:`\theta_{.75} = (2C_T^*/\sigma a + \lambda/2)/(1/3 + \mu^2/2)` with the momentum inflow at :math:`C_T^*`
    and no cyclic. The Jacobian is taken by forward differences of 1e-6 rad; as the response is nearly linear in
    the controls, Newton converges in two or three steps.

    Parameters
    ----------
    rotor : Rotor
        From :mod:`rotorlib.examples`.
    advance_ratio : float
        μ in [0, 0.5] (the range of :func:`forward_flight_response`).
    thrust_coefficient : float
        The target :math:`C_T^*`, in [1e-5, 0.05] (C_T/σ of a real rotor stays below about 0.15).
    shaft_tilt : float
        αs in rad (negative: tilted forward), as in :class:`~rotorlib.examples.FlightCase`.
    inflow : {"uniform", "linear"}, optional
        The inflow of :func:`forward_flight_response`.
    twist : float, optional
        θtw in rad, held fixed (default −8°, the book's cases).
    n_modes : int, optional
        Flap modes of the response, 1 to 20.
    tol : float, optional
        Stop when the largest ``|residual|`` (dimensionless, above) is below it, in [1e-11, 1e-4].
    max_iter : int, optional
        Most Newton steps, 1 to 100.

    Returns
    -------
    TrimResult

    Raises
    ------
    ValueError
        For bad arguments, and when the target cannot be reached (the message gives the last controls and the
        residual): Newton does not converge, or the controls leave the range of the air loads.

    Examples
    --------
    >>> from rotorlib.examples import hingeless_rotor
    >>> t = trim(hingeless_rotor(), advance_ratio=0.3, thrust_coefficient=0.0057, shaft_tilt=-0.068)
    >>> bool(np.max(np.abs(t.residual)) < 1e-10), t.iterations < 6
    (True, True)
    """
    from .aero import forward_flight_inflow
    from .examples import FlightCase

    _check_rotor(rotor)
    mu = _v.advance_ratio(advance_ratio, maximum=MAX_ADVANCE_RATIO, why="the range of forward_flight_response")
    target = _v.bounded(thrust_coefficient, "thrust_coefficient", 1e-5, 0.05,
                        why="C_T/σ of a real rotor stays below about 0.15")
    alpha_s = _v.angle(shaft_tilt, "shaft_tilt")
    twist = _v.angle(twist, "twist")
    inflow = _v.choice(inflow, "inflow", INFLOWS)
    tol = _v.bounded(tol, "tol", 1e-11, 1e-4)
    max_iter = _v.bounded_int(max_iter, "max_iter", 1, 100)
    n_modes = _v.bounded_int(n_modes, "n_modes", 1, MAX_MODES)
    if not abs(mu * np.tan(alpha_s)) <= 0.5:
        raise ValueError(f"shaft_tilt = {alpha_s:g} rad gives a free-stream inflow μ tan αs = "
                         f"{mu * np.tan(alpha_s):.3g} through the disk; at most 0.5 in magnitude is accepted")
    beam = rotor.blade()
    # the mean root shear at the target thrust, γ J C_T*/(aσ): the moments' scale
    shear_scale = rotor.lock_number * _flap_inertia(beam, rotor.hub_offset) * target / (rotor.lift_slope
                                                                                       * rotor.solidity)

    def case_of(x):
        return FlightCase(advance_ratio=mu, collective=x[0], twist=twist, cyclic_cos=x[1], cyclic_sin=x[2],
                          shaft_tilt=alpha_s)

    def evaluate(x):
        response = forward_flight_response(rotor, case_of(x), inflow=inflow, n_modes=n_modes, tol=1e-12)
        return np.array([response.thrust_coefficient / target - 1, *_trim_moments(response, shear_scale)]), response

    def unreachable(x, residual, why):
        shown = "unknown" if residual is None else f"{np.max(np.abs(residual)):.3g}"
        return ValueError(f"trim could not reach thrust_coefficient = {target:g} at advance_ratio = {mu:g}, "
                          f"shaft_tilt = {alpha_s:g}: {why}; last controls θ0 = {np.degrees(x[0]):.3f}°, "
                          f"θ1c = {np.degrees(x[1]):.3f}°, θ1s = {np.degrees(x[2]):.3f}°, largest residual {shown}")

    lam = forward_flight_inflow(target, advance_ratio=mu, disk_angle=-alpha_s).inflow
    x = np.array([(2 * target / (rotor.solidity * rotor.lift_slope) + lam / 2) / (1 / 3 + mu * mu / 2), 0.0, 0.0])
    step = 1e-6
    history, residual = [], None
    for iteration in range(max_iter + 1):
        try:
            residual, response = evaluate(x)
        except ValueError as exc:
            raise unreachable(x, residual, f"the response failed ({exc})") from None
        history.append([*x, float(np.max(np.abs(residual)))])
        if history[-1][3] <= tol:
            break
        if iteration == max_iter:
            raise unreachable(x, residual, f"no convergence in max_iter = {max_iter} Newton steps")
        jacobian = np.empty((3, 3))
        for j in range(3):
            probe = x.copy()
            probe[j] += step
            try:
                jacobian[:, j] = (evaluate(probe)[0] - residual) / step
            except ValueError as exc:
                raise unreachable(x, residual, f"the response failed ({exc})") from None
        try:
            x = x - np.linalg.solve(jacobian, residual)
        except np.linalg.LinAlgError:
            raise unreachable(x, residual, "the trim Jacobian is singular") from None
    history = np.array(history)
    for array in (residual, history):
        array.setflags(write=False)
    return TrimResult(case=case_of(x), response=response, residual=residual, iterations=len(history) - 1,
                      history=history)
