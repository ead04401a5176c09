r"""The rotating beam by finite elements in space (book Sections 2.9-2.13).

The flap bending of a beam of length L spinning at Ω about an axis a hub
offset e from its root, in the coordinate :math:`\xi = x/L \in [0, 1]`:

.. math::
    \left(EI\,w''\right)'' - \left(G\,w'\right)' + m\ddot w = 0, \qquad
    G(\xi) = \Omega^2\int_\xi^1 m(s)\,(\bar e + s)\,ds,

with :math:`\bar e = e/L`. From the energies (Eqs. (2.28)-(2.38)) the element
matrices are

.. math::
    M = \int m\,H^TH\,d\xi, \qquad K_1 = \int EI\,H''^TH''\,d\xi, \qquad
    K_2 = \int G\,H'^TH'\,d\xi,

and the natural frequencies solve :math:`(K_1 + K_2)q = \bar\omega^2 Mq`.
Everything is nondimensional: EI and m relative to reference values
:math:`EI_0, m_0`, lengths over L, the rotor speed
:math:`\lambda = \Omega\sqrt{m_0L^4/EI_0}` and the frequencies
:math:`\bar\omega = \omega\sqrt{m_0L^4/EI_0}` (so :math:`\bar\omega/\lambda` is per rev).

Numerics. Element matrices are formed for all elements at once from the basis
at Gauss points (:mod:`rotorlib.fem.basis`) and scattered into sparse
matrices. Eigenpairs come from a dense solver for small models and sparse
shift-invert for large ones; each eigenvalue is then recomputed as the Rayleigh
quotient of its eigenvector with the energies summed element by element from
curvatures and slopes at the Gauss points. That sum has only positive terms,
so it does not suffer the cancellation of forming :math:`K q` for a smooth q
on a fine mesh, and the quotient is second-order in the eigenvector's error:
refinement to thousands of cubic elements keeps the frequencies to ~1e-9.

References
----------
Ganguli & Panchore (2016), Sections 2.9-2.13, Eqs. (2.28)-(2.50).
Hodges & Rutkowski (1981); Wright, Smith, Thresher & Wang (1982).
"""

from functools import lru_cache

import numpy as np
from scipy import sparse
from scipy.linalg import eigh
from scipy.sparse.linalg import eigsh

from .. import _validation as _v
from ..results import BeamModes
from . import basis

__all__ = ["ROOTS", "RotatingBeam", "uniform_beam_frequencies"]

#: Root conditions: "clamped" (hingeless, w = w' = 0) or "hinged" (articulated, w = 0).
ROOTS = ("clamped", "hinged")
DEFAULT_ELEMENTS, DEFAULT_ORDER = 4, 11      # 4 elements of order 11: 40 free degrees of freedom (clamped)
_DENSE_LIMIT = 600
_G_POINTS = 24


def _root(root):
    if not isinstance(root, str) or root not in ROOTS:
        raise ValueError(f"root must be one of {', '.join(repr(r) for r in ROOTS)}; got {root!r}")
    return root


def _hub(hub_offset):
    hub = _v.nonnegative(_v.finite_scalar(hub_offset, "hub_offset"), "hub_offset")
    if hub >= 1:
        raise ValueError(f"hub_offset must lie in [0, 1) (it is e/R), got {hub!r}")
    return hub


def _speed(speed):
    return _v.nonnegative(_v.finite_scalar(speed, "speed"), "speed")


def _property(value, name, stations):
    """A property as a vectorized function of xi; scalars, callables or values at stations."""
    if callable(value):
        def func(xi):
            out = np.asarray(value(xi), dtype=float)
            if out.shape != np.shape(xi) or not np.all(np.isfinite(out)) or np.any(out <= 0):
                raise ValueError(f"{name} must return finite positive values of the shape of its argument")
            return out
        return func
    if np.ndim(value) == 0:
        v = _v.positive(_v.finite_scalar(value, name), name)
        return lambda xi: np.full(np.shape(xi), v)
    values = _v.positive(_v.as_float_array(value, name), name)
    if stations is None:
        raise ValueError(f"{name} is an array: give the stations (xi = x/L) where its values apply")
    if values.shape != stations.shape:
        raise ValueError(f"{name} has shape {values.shape} but stations has shape {stations.shape}")
    return lambda xi: np.interp(xi, stations, values)


class RotatingBeam:
    r"""A rotating blade (or beam) in flap, discretized by finite elements.

    Parameters
    ----------
    flexural_stiffness, mass_per_length : float, callable or array_like
        :math:`EI/EI_0` and :math:`m/m_0`: a constant, a function of
        :math:`\xi = x/L`, or values at ``stations`` (linearly interpolated).
    stations : array_like, optional
        Increasing positions from 0 to 1 for array properties; they become
        element boundaries, so the piecewise-linear data are integrated exactly.
    hub_offset : float
        e/R in [0, 1): hinge offset or root cut-out; the beam spans e..R.
    root : {"clamped", "hinged"}
    n_elements : int, optional
        Number of elements (default 4).
    order : int, optional
        Polynomial order of the elements, 3 (the book's cubic Hermite) or more
        (default 11).

    Examples
    --------
    >>> beam = RotatingBeam.uniform()
    >>> [round(float(w), 4) for w in beam.modes(speed=0.0, n_modes=2).frequencies]
    [3.516, 22.0345]
    """

    def __init__(self, flexural_stiffness=1.0, mass_per_length=1.0, *, stations=None, hub_offset=0.0,
                 root="clamped", n_elements=None, order=None):
        self.root = _root(root)
        self.hub_offset = _hub(hub_offset)
        self.order = DEFAULT_ORDER if order is None else _v.positive_int(order, "order")
        if self.order < 3:
            raise ValueError(f"order must be at least 3 (the cubic Hermite element), got {order!r}")
        n_el = DEFAULT_ELEMENTS if n_elements is None else _v.positive_int(n_elements, "n_elements")
        if stations is not None:
            stations = _v.as_float_array(stations, "stations")
            if stations.ndim != 1 or stations.size < 2 or stations[0] != 0 or stations[-1] != 1 \
                    or np.any(np.diff(stations) <= 0):
                raise ValueError("stations must increase strictly from 0 to 1 (positions x/L)")
        self._ei = _property(flexural_stiffness, "flexural_stiffness", stations)
        self._m = _property(mass_per_length, "mass_per_length", stations)
        nodes = np.linspace(0.0, 1.0, n_el + 1)
        if stations is not None:
            # stations become element boundaries; merge nodes that coincide up to round-off
            nodes = np.unique(np.concatenate([stations, nodes]))
            nodes = nodes[np.concatenate([[True], np.diff(nodes) > 1e-9])]
            nodes[-1] = 1.0
        self.nodes = nodes
        self.n_elements = nodes.size - 1
        self._assemble()

    @classmethod
    def uniform(cls, *, n_elements=None, order=None, root="clamped", hub_offset=0.0):
        """A uniform beam (EI = m = 1 in reference units)."""
        return cls(1.0, 1.0, n_elements=n_elements, order=order, root=root, hub_offset=hub_offset)

    # -- assembly ---------------------------------------------------------------------------------
    def _axial_per_speed2(self, xq):
        r"""G/λ² = ∫_ξ^1 m(s)(ē + s) ds at points xq (shape (E, Q)), element by element."""
        ebar = self.hub_offset / (1.0 - self.hub_offset)
        tg, wg = np.polynomial.legendre.leggauss(_G_POINTS)
        a, b = self.nodes[:-1], self.nodes[1:]

        def integral(lo, hi):  # ∫_lo^hi m(s)(ē + s) ds, vectorized over the bounds
            s = 0.5 * (hi - lo)[..., None] * (tg + 1.0) + lo[..., None]
            return 0.5 * (hi - lo) * np.sum(wg * self._m(s) * (ebar + s), axis=-1)

        whole = integral(a, b)
        outboard = np.concatenate([np.cumsum(whole[::-1])[::-1][1:], [0.0]])  # elements after each one
        return integral(xq, np.broadcast_to(b[:, None], xq.shape)) + outboard[:, None]

    def _assemble(self):
        p = self.order
        t, w, values, d1, d2 = basis.reference_basis(p, p + 4)
        a, h = self.nodes[:-1], np.diff(self.nodes)
        xq = a[:, None] + 0.5 * h[:, None] * (t + 1.0)                       # (E, Q)
        scale = np.ones((self.n_elements, p + 1))
        scale[:, [1, 3]] = 0.5 * h[:, None]                                   # slope dofs: dx/dt = h/2
        jac = 0.5 * h[:, None] * w                                            # (E, Q)
        n0 = values[None] * scale[:, None, :]                                 # (E, Q, A)
        n1 = d1[None] * scale[:, None, :] * (2.0 / h)[:, None, None]
        n2 = d2[None] * scale[:, None, :] * ((2.0 / h) ** 2)[:, None, None]
        self._quad = {"jac": jac, "n0": n0, "n1": n1, "n2": n2, "m": self._m(xq), "ei": self._ei(xq),
                      "g": self._axial_per_speed2(xq), "x": xq}
        q = self._quad
        self._elements = {
            "mass": np.einsum("eq,eqa,eqb->eab", jac * q["m"], n0, n0),
            "bending": np.einsum("eq,eqa,eqb->eab", jac * q["ei"], n2, n2),
            "centrifugal": np.einsum("eq,eqa,eqb->eab", jac * q["g"], n1, n1),
        }
        n_nodes = self.n_elements + 1
        bubbles = p - 3
        dofs = np.empty((self.n_elements, p + 1), dtype=int)
        e = np.arange(self.n_elements)
        dofs[:, 0], dofs[:, 1], dofs[:, 2], dofs[:, 3] = 2 * e, 2 * e + 1, 2 * e + 2, 2 * e + 3
        dofs[:, 4:] = 2 * n_nodes + e[:, None] * bubbles + np.arange(bubbles)
        self._dofs = dofs
        self.n_total = 2 * n_nodes + self.n_elements * bubbles
        fixed = [0, 1] if self.root == "clamped" else [0]
        self._free = np.setdiff1d(np.arange(self.n_total), fixed)
        self._global = {k: self._scatter(v) for k, v in self._elements.items()}
        # small models are solved densely: keep dense copies once
        self._dense = ({k: m.toarray() for k, m in self._global.items()}
                       if self._free.size <= _DENSE_LIMIT else None)

    def _scatter(self, element_matrices):
        rows = np.repeat(self._dofs, self.order + 1, axis=1).ravel()
        cols = np.tile(self._dofs, (1, self.order + 1)).ravel()
        full = sparse.coo_matrix((element_matrices.ravel(), (rows, cols)), shape=(self.n_total,) * 2).tocsr()
        return full[self._free][:, self._free]

    def _checked_modes(self, n_modes):
        n_modes = _v.positive_int(n_modes, "n_modes")
        if n_modes > self.n_dof:
            raise ValueError(f"n_modes = {n_modes} exceeds the {self.n_dof} degrees of freedom of this model")
        return n_modes

    @property
    def n_dof(self):
        """int: number of free degrees of freedom."""
        return self._free.size

    # -- matrices -------------------------------------------------------------------------------
    def mass_matrix(self):
        """Global mass matrix M (sparse CSR, free degrees of freedom)."""
        return self._global["mass"].copy()

    def bending_stiffness(self):
        """Global bending stiffness K1 (sparse CSR)."""
        return self._global["bending"].copy()

    def centrifugal_stiffness(self, speed):
        """Global centrifugal stiffness K2 at nondimensional speed λ (sparse CSR)."""
        return self._global["centrifugal"] * _speed(speed) ** 2

    def stiffness_matrix(self, speed):
        """K = K1 + K2(λ) (sparse CSR)."""
        return self._global["bending"] + self.centrifugal_stiffness(speed)

    # -- modes ------------------------------------------------------------------------------------
    def _eigen(self, speed, n_modes):
        if self.n_dof <= _DENSE_LIMIT:
            d = self._dense
            k = d["bending"] + speed**2 * d["centrifugal"]
            _, vecs = eigh(k, d["mass"], subset_by_index=[0, n_modes - 1])
        else:
            k, m = self.stiffness_matrix(speed), self._global["mass"]
            _, vecs = eigsh(k.tocsc(), k=n_modes, M=m.tocsc(), sigma=-1.0, which="LM")
        return self._rayleigh(vecs, speed), vecs

    def _rayleigh(self, vecs, speed):
        """Eigenvalues as Rayleigh quotients, energies summed from Gauss-point values."""
        full = np.zeros((self.n_total, vecs.shape[1]))
        full[self._free] = vecs
        local = full[self._dofs]                                         # (E, A, n)
        q = self._quad
        w0 = np.einsum("eqa,ean->eqn", q["n0"], local)
        w1 = np.einsum("eqa,ean->eqn", q["n1"], local)
        w2 = np.einsum("eqa,ean->eqn", q["n2"], local)
        strain = np.einsum("eq,eqn->n", q["jac"] * q["ei"], w2**2) \
            + speed**2 * np.einsum("eq,eqn->n", q["jac"] * q["g"], w1**2)
        kinetic = np.einsum("eq,eqn->n", q["jac"] * q["m"], w0**2)
        return strain / kinetic

    def frequencies(self, speed, n_modes=5):
        """ω̄ of the first ``n_modes`` modes at speed λ, ascending (no mode shapes: faster)."""
        speed = _speed(speed)
        n_modes = self._checked_modes(n_modes)
        lam, _ = self._eigen(speed, n_modes)
        return np.sqrt(np.maximum(np.sort(lam), 0.0))

    def modes(self, speed, n_modes=5, *, points=201):
        r"""Natural frequencies and mode shapes at nondimensional speed λ.

        Returns
        -------
        BeamModes
            ``.frequencies`` (ω̄, ascending), ``.per_rev`` (ω̄/λ), ``.x`` (ξ grid)
            and ``.shapes`` (one column per mode, unit maximum, positive tip).
        """
        speed = _speed(speed)
        n_modes = self._checked_modes(n_modes)
        lam, vecs = self._eigen(speed, n_modes)
        order = np.argsort(lam)
        lam, vecs = lam[order], vecs[:, order]
        x = np.linspace(0.0, 1.0, _v.positive_int(points, "points"))
        shapes = self.shape_values(vecs, x)
        big = np.abs(shapes).max(axis=0)
        sign = np.where(np.abs(shapes[-1]) > 1e-8 * big, np.sign(shapes[-1]), 1.0)
        shapes = shapes * (sign / big)
        freqs = np.sqrt(np.maximum(lam, 0.0))
        with np.errstate(over="ignore"):  # a denormal speed gives inf per rev, as 0 does
            per_rev = freqs / speed if speed > 0 else np.full_like(freqs, np.inf)
        return BeamModes(speed=speed, frequencies=freqs, per_rev=per_rev, x=x, shapes=shapes,
                         vectors=vecs * (sign / big))

    def shape_values(self, vectors, x, derivative=0):
        """Deflection (or a ξ-derivative) of free-dof vectors at positions ``x`` in [0, 1]."""
        x = np.asarray(x, dtype=float)
        full = np.zeros((self.n_total, *vectors.shape[1:]))
        full[self._free] = vectors
        e = np.clip(np.searchsorted(self.nodes, x, side="right") - 1, 0, self.n_elements - 1)
        h = np.diff(self.nodes)[e]
        t = 2.0 * (x - self.nodes[e]) / h - 1.0
        vals = basis.evaluate(self.order, t, derivative) * (2.0 / h[:, None]) ** derivative
        vals[:, [1, 3]] *= 0.5 * h[:, None]
        return np.einsum("xa,xan->xn", vals, full[self._dofs[e]])


def uniform_beam_frequencies(speed, n_modes=5, *, n_elements=None, root="clamped", hub_offset=0.0):
    r"""Nondimensional frequencies :math:`\bar\omega = \omega\sqrt{mL^4/EI}` of a uniform rotating beam.

    Parameters
    ----------
    speed : float or array_like
        :math:`\lambda = \Omega\sqrt{mL^4/EI} \ge 0`; an array gives one row per speed.
    n_modes : int
    n_elements : int, optional
        None (default) picks the accurate default discretization (4 elements of
        order 11: better than 1e-9 on five modes for λ ≤ 12); an integer uses
        that many of the book's cubic elements.
    root : {"clamped", "hinged"}
        With "hinged" the first mode is the rigid flap mode (ω̄ = λ without offset).
    hub_offset : float
        e/R in [0, 1).

    Returns
    -------
    ndarray, shape (n_modes,) or (n_speeds, n_modes)

    Examples
    --------
    >>> [round(float(w), 4) for w in uniform_beam_frequencies(12.0, 3)]
    [13.1702, 37.6031, 79.6145]
    """
    speeds = _v.nonnegative(_v.as_float_array(speed, "speed"), "speed")
    if np.ndim(speeds) > 1:
        raise ValueError(f"speed must be a scalar or a 1-D array, got shape {np.shape(speeds)}")
    root, hub = _root(root), _hub(hub_offset)
    if n_elements is None:
        beam = _uniform_model(DEFAULT_ELEMENTS, DEFAULT_ORDER, root, hub)
    else:
        beam = _uniform_model(_v.positive_int(n_elements, "n_elements"), 3, root, hub)
    out = np.array([beam.frequencies(float(s), n_modes) for s in np.atleast_1d(speeds)])
    return out[0] if np.ndim(speeds) == 0 else out


@lru_cache(maxsize=16)
def _uniform_model(n_elements, order, root, hub):
    """Uniform models reused across calls (their matrices do not change)."""
    return RotatingBeam.uniform(n_elements=n_elements, order=order, root=root, hub_offset=hub)
