r"""Beyond the book: the blade's root loads and the rotor's hub loads over a revolution, by force summation.

* :func:`root_loads` -- one blade's root vertical shear and flap moment (air load less inertia, and the
  centrifugal force's moment), from a :class:`~rotorlib.rotor.forward_flight.ForwardFlightResponse`.
* :func:`hub_loads` -- all blades summed in the non-rotating frame (only multiples of the blade number pass).
"""

from dataclasses import dataclass

import numpy as np

from .. import _quadrature, plotting
from .. import _validation as _v
from ..aero import blade_forcing
from ._common import forcing_controls
from .forward_flight import ForwardFlightResponse

__all__ = ["LOAD_POINTS_PER_BLADE", "RotorLoads", "hub_loads", "root_loads"]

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
        return plotting.rotor_loads(self, ax=ax, n_harmonics=n_harmonics)


def _fourier(values):
    """c_k of equally spaced samples (m, q): c_0 the mean, c_k = 2 X_k / m for k ≥ 1 (the Nyquist row halved).

    The rotor's own Fourier convention, kept here until rotorlib's one Fourier-series type takes it over."""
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
    rotor, case, model = response.rotor, response.case, response.model
    beam, h = rotor.modal_basis(n_modes=response.n_modes).beam, rotor.hub_offset
    n = response.n_modes
    f = np.asarray(response.response.evaluate(psi)).reshape(n, -1)
    v = np.asarray(response.response.velocity_at(psi)).reshape(n, -1)
    mass, damping, stiffness, forcing = model.system().at(psi)
    acc = np.linalg.solve(mass[0], (forcing - np.einsum("pab,bp->pa", damping, v)
                                    - np.einsum("pab,bp->pa", stiffness, f)).T)              # A f'' = D - B f' - C f
    xi, wt = _quadrature.gauss(48, 0.0, 1.0)
    r, dr = h + (1.0 - h) * xi, (1.0 - h) * wt
    shape = beam.shape_values(model.modes, xi).reshape(xi.size, n)
    slope = beam.shape_values(model.modes, xi, derivative=1).reshape(xi.size, n)
    w, rate, accel = ((1.0 - h) * shape @ q for q in (f, v, acc))                            # over R, (r, ψ)
    load = blade_forcing(**forcing_controls(case), inflow=response.inflow_field).evaluate(
        r[:, None], psi[None, :], rate=rate, slope=slope @ f)
    m = beam.mass_per_length_at(xi)[:, None]
    inertia = beam.flap_inertia()                                                             # J = I_b/(m₀R³)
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
    >>> from rotorlib.rotor import forward_flight_response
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
    >>> from rotorlib.rotor import forward_flight_response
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
