r"""The elastic blade's steady response in forward flight (the book's §5.3, Figs 5.2-5.3).

:func:`forward_flight_response` -- the rotor's modal basis (:meth:`~rotorlib.rotor.model.Rotor.modal_basis`,
computed once per rotor) reduces the air loads of :func:`rotorlib.aero.blade_forcing` for a
:class:`~rotorlib.rotor.model.FlightCase`; time finite elements (:func:`rotorlib.timefe.periodic_responses`)
give the periodic solution; and the inflow of momentum theory (:func:`rotorlib.aero.forward_flight_inflow` or
:func:`~rotorlib.aero.linear_inflow`) at the thrust of the computed response closes the loop, by the
thrust–inflow balance of :func:`rotorlib.aero.thrust.thrust_balance`.
"""

import warnings
from dataclasses import dataclass, field

import numpy as np

from .. import _quadrature, plotting
from .. import _validation as _v
from ..aero import INFLOW_MODELS, blade_forcing, forward_flight_inflow, linear_inflow
from ..aero.momentum import LinearInflow
from ..aero.thrust import thrust_balance
from ..exceptions import ResolutionWarning
from ..timefe import MAX_ELEMENTS, MAX_NODES, NODE_PLACEMENTS, periodic_responses, superpose
from ._common import check_case, check_flight_case, check_rotor, forcing_controls, small_angles
from .model import MAX_MODES

__all__ = ["INFLOWS", "TIME_ERROR_REFUSE", "TIME_ERROR_WARN", "ForwardFlightResponse", "forward_flight_response"]

#: Inflow models of :func:`forward_flight_response`.
INFLOWS = ("uniform", "linear")
#: A ResolutionWarning when the time elements' error indicator exceeds this share of the largest tip deflection.
TIME_ERROR_WARN = 0.05
#: ... and a refusal beyond this share, where the error may be as large as the answer: on the stand-in rotor's three
#: cases with 1-2 coarse elements (3-9 nodes) the indicator measured 0.3 to 10 times the true error (against 24
#: elements), and cases past 0.5 had errors of 0.07 to 0.64 of the tip deflection.
TIME_ERROR_REFUSE = 0.5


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
        separate unknowns, equal for the exact solution); measured 2-170 times the true error of w(R)/R on meshes
        of 5 to 17 nodes, but about equal to it (0.9-1.2 times) on 3-node elements.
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

    def harmonics(self, *, n_harmonics=6):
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
        return plotting.tip_response(self, ax=ax, label=label)


def _azimuth_grid(edges, per_element=24):
    """Gauss-Legendre points over the time elements, with weights that average over the period."""
    points, weights = _quadrature.over_elements(edges, per_element)
    points, weights = points.ravel(), weights.ravel()
    return points, weights / weights.sum()


def forward_flight_response(rotor, case, *, inflow="uniform", n_modes=5, n_elements=4, n_nodes=17,
                            nodes="lobatto", linear_model="drees", tol=1e-10, max_iter=50):
    r"""The elastic blade's steady flap response in forward flight, with a consistent inflow (§5.3, Figs 5.2-5.3).

    The blade equation (x = r/R, w over R, ψ = Ωt, dots ψ-derivatives, κ = 1/λ²)

    .. math::
        \kappa w'''' + \ddot w - [\tfrac12(1 - x^2)w']' = \tfrac{\gamma}{6}(\theta U_T^2 - U_TU_P), \qquad
        U_T = x + \mu\sin\psi, \quad U_P = \lambda(x, \psi) + \dot w + \mu w'\cos\psi,

    with :math:`\theta = \theta_0 + \theta_{tw}(x - 0.75) + \theta_{1c}\cos\psi + \theta_{1s}\sin\psi`, is
    reduced to the first ``n_modes`` rotating flap modes (:func:`rotorlib.fem.reduce`) and its periodic solution
    found by time finite elements (:func:`rotorlib.timefe.periodic_response`). The inflow is momentum theory's
    at the case's disk angle α (positive forward, :math:`\alpha = -\alpha_s`): uniform
    (:func:`rotorlib.aero.forward_flight_inflow`), or
    linear with the gradients on the induced part only (:func:`rotorlib.aero.linear_inflow`, Drees by default),
    at the thrust :math:`C_T = \tfrac{\sigma a}{2}\int_e^1\langle\theta U_T^2 - U_TU_P\rangle_\psi\,dx` of the
    computed response, the blade's motion included in :math:`U_P`.

    The response is linear in the inflow's parameters (its mean, and the two gradients), so it is solved, with
    one factorization of the time-element matrix, for the controls and for each parameter; each thrust
    evaluation of the inflow loop, and the final response, only combine those solutions. The loop is a secant
    iteration on :math:`C_T^{blade}(\lambda(C_T)) - C_T`, started by one fixed-point step, until the two agree
    to ``tol`` (:func:`rotorlib.aero.thrust.thrust_balance`, the solver of
    :func:`~rotorlib.aero.consistent_inflow` too). The modes are the rotor's modal basis, computed once per
    rotor and ``n_modes`` (:meth:`~rotorlib.rotor.model.Rotor.modal_basis`): one eigensolve however many
    responses of one rotor are solved. The time elements are checked by convergence, not by the free-motion rule of
    :func:`~rotorlib.timefe.periodic_response` (its :class:`~rotorlib.timefe.ResolutionWarning` is about
    transients, which a periodic response does not contain): for the stand-in rotor the defaults agree with 24
    elements to 1e-12 in w/R, the book's one element of 17 equispaced nodes to about 1e-5.

    Parameters
    ----------
    rotor : Rotor
        From :mod:`rotorlib.examples` (its blade, γ, σ, a, λ and hub offset).
    case : FlightCase
        μ, the controls and the disk angle (e.g. one of :func:`rotorlib.examples.book_flight_cases`).
    inflow : {"uniform", "linear"}, optional
        Momentum inflow, uniform or linear over the disk.
    n_modes : int, optional
        Rotating flap modes kept, 1 to 20 (and at most the blade's degrees of freedom).
    n_elements : int, optional
        Time elements over the revolution (elements in ψ, not along the blade), 1 to 2000 (the book: 1).
    n_nodes : int, optional
        Nodes per time element, 3 to 60 (the book: 17).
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
        when the inflow loop does not converge (a :class:`~rotorlib.exceptions.ConvergenceError`, its message
        giving the residual).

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
    check_rotor(rotor)
    check_flight_case(case)
    inflow = _v.choice(inflow, "inflow", INFLOWS)
    linear_model = _v.choice(linear_model, "linear_model", tuple(m for m in INFLOW_MODELS if m != "uniform"))
    if inflow == "uniform" and linear_model != "drees":
        raise ValueError(f"linear_model = {linear_model!r} applies only with inflow='linear' (inflow is 'uniform')")
    tol = _v.bounded(tol, "tol", 1e-14, 1e-3)
    max_iter = _v.bounded_int(max_iter, "max_iter", 2, 200)
    n_elements = _v.bounded_int(n_elements, "n_elements", 1, MAX_ELEMENTS)
    n_nodes = _v.bounded_int(n_nodes, "n_nodes", 3, MAX_NODES,
                             why="two-node elements give no estimate of their own error")
    nodes = _v.choice(nodes, "nodes", NODE_PLACEMENTS)
    n_modes = _v.bounded_int(n_modes, "n_modes", 1, MAX_MODES)
    basis = rotor.modal_basis(n_modes=n_modes)
    beam = basis.beam
    mu, h = case.advance_ratio, rotor.hub_offset
    check_case(case, h)
    controls = forcing_controls(case)
    scale = rotor.aero_scale()

    def field(ct):
        if inflow == "uniform":
            return forward_flight_inflow(ct, advance_ratio=mu, disk_angle=case.disk_angle, tol=1e-14).inflow
        return linear_inflow(ct, advance_ratio=mu, disk_angle=case.disk_angle, model=linear_model)

    def model_of(forcing):
        return basis.reduce(forcing, scale=scale)

    # The response is linear in the loads: one factorization of the time-element matrix serves the controls
    # and unit inflows (mean λ = 1; λi = 1 with one gradient 1, its mean's share removed below), no controls.
    model = model_of(blade_forcing(**controls, inflow=0.0))
    zero = dict(controls, collective=0.0, twist=0.0, cyclic_cos=0.0, cyclic_sin=0.0)
    units = [1.0] if inflow == "uniform" else [
        1.0, *(LinearInflow(uniform=0.0, induced=1.0, kx=kx, ky=1.0 - kx, model="unit", wake_skew=0.0)
               for kx in (1.0, 0.0))]
    loads = [model_of(blade_forcing(**zero, inflow=unit)).modal_forcing for unit in units]
    base, *solved = periodic_responses(model.system(), loads, n_elements=n_elements, n_nodes=n_nodes, nodes=nodes)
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
        small_angles(np.max(np.abs(w_slope)), case, rotor)
        load = blade_forcing(**controls, inflow=value).evaluate(r[None, :], psi[:, None], rate=rate, slope=w_slope)
        return 0.5 * rotor.solidity * rotor.lift_slope * float(weights @ load @ dr)

    def balance(ct):
        value = field(ct)
        return thrust(value), value

    solution = thrust_balance(balance, tol=tol, max_iter=max_iter, what="case")
    ct, value = solution.thrust_coefficient, solution.value
    coef = coefficients(value)            # the converged response, by the same superposition
    for array in (base.psi, base.edges):
        array.setflags(write=False)
    response = superpose(base, zip(coef, solved, strict=True))
    model = model_of(blade_forcing(**controls, inflow=value))
    tip = (1.0 - h) * beam.shape_values(model.modes, 1.0)
    # the time elements' own error indicator: v and dq/dψ are separate unknowns, equal for the exact solution
    # (measured 2-170 times the true error of the tip deflection, from 1e-13 to 2e-2, on 5- to 17-node elements;
    # about equal to it on 3-node ones: there an answer is flagged from a 5 % error and refused from 50 %)
    mismatch = float(np.max(np.abs(tip @ np.asarray(response.velocity_mismatch(psi)).reshape(n_modes, -1))))
    size = float(np.max(np.abs(tip @ np.asarray(response.evaluate(psi)).reshape(n_modes, -1))))
    if mismatch > TIME_ERROR_REFUSE * size:
        raise ValueError(f"the time elements cannot follow this response: |v - dq/dψ| at the tip reaches "
                         f"{mismatch:.2g}, {mismatch / size:.0%} of the largest tip deflection, so the answer is not "
                         f"returned; use more n_elements or n_nodes (the defaults, 4 x 17, are good to ~1e-12 "
                         "for the stand-in rotor)")
    if mismatch > TIME_ERROR_WARN * size:
        warnings.warn(f"the time elements do not resolve this response: |v - dq/dψ| at the tip reaches "
                      f"{mismatch:.2g}, {mismatch / size:.0%} of the largest tip deflection; use more n_elements or "
                      f"n_nodes (the defaults, 4 x 17, are good to ~1e-12 for the stand-in rotor)",
                      ResolutionWarning, stacklevel=2)
    ei = float(beam.flexural_stiffness_at(0.0))
    root = ei * (1.0 - h) ** 3 * beam.shape_values(model.modes, 0.0, derivative=2) / rotor.speed**2
    for array in (tip, root):
        array.setflags(write=False)
    name = "uniform" if inflow == "uniform" else linear_model
    return ForwardFlightResponse(rotor=rotor, case=case, inflow_model=name, inflow_field=value,
                                 thrust_coefficient=float(ct), iterations=solution.iterations,
                                 history=solution.history, time_error=mismatch, model=model,
                                 response=response, _tip=tip, _root=root)
