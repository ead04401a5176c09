"""The vibration and flap result records: fourier_series, PeriodicResponse, ModalAnalysis.to_modal.

References are closed forms written out by hand here (not the library's own sum): the series of
f(psi) = 0.3 + 0.2 cos psi - 0.1 sin 2 psi + 0.05 cos 3 psi and its derivatives.
"""

import numpy as np
import pytest

from rotorlib import results
from rotorlib import vibration as vib

PSI = np.linspace(-1.0, 7.0, 33)
MEAN, COS, SIN = 0.3, np.array([0.2, 0.0, 0.05]), np.array([0.0, -0.1, 0.0])
EXACT = {
    0: 0.3 + 0.2 * np.cos(PSI) - 0.1 * np.sin(2 * PSI) + 0.05 * np.cos(3 * PSI),
    1: -0.2 * np.sin(PSI) - 0.2 * np.cos(2 * PSI) - 0.15 * np.sin(3 * PSI),
    2: -0.2 * np.cos(PSI) + 0.4 * np.sin(2 * PSI) - 0.45 * np.cos(3 * PSI),
}


@pytest.mark.parametrize("derivative", [0, 1, 2])
def test_fourier_series_and_its_derivatives(derivative):
    # exact to round-off: a few terms of size <= 0.5
    value = results.fourier_series(PSI, MEAN, COS, SIN, derivative)
    assert np.max(np.abs(value - EXACT[derivative])) < 1e-15
    response = results.PeriodicResponse(mean=MEAN, cos=COS, sin=SIN, residual=0.0)
    assert np.array_equal(response(PSI, derivative), value)
    assert response(PSI.reshape(3, 11), derivative).shape == (3, 11)


def test_fourier_series_refuses_by_name():
    with pytest.raises(ValueError, match=r"derivative must be 0, 1 or 2 \(an int\)"):
        results.fourier_series(PSI, MEAN, COS, SIN, 1.0)
    with pytest.raises(ValueError, match="derivative must be 0, 1 or 2"):
        results.fourier_series(PSI, MEAN, COS, SIN, True)
    with pytest.raises(ValueError, match="derivative must be 0, 1 or 2"):
        results.PeriodicResponse(mean=MEAN, cos=COS, sin=SIN, residual=0.0)(PSI, 3)
    with pytest.raises(ValueError, match="psi must be finite"):
        results.fourier_series([0.0, np.nan], MEAN, COS, SIN)
    with pytest.raises(ValueError, match="cos and sin must be 1-D arrays of one length"):
        results.fourier_series(PSI, MEAN, COS, SIN[:2])
    with pytest.raises(TypeError, match="mean must be a real scalar"):
        results.fourier_series(PSI, [0.1, 0.2], COS, SIN)
    with pytest.raises(ValueError, match="series overflows"):
        results.fourier_series(PSI, MEAN, np.array([0.0, 0.0, 1e308]), SIN, 2)


def test_to_modal_inverts_the_modal_expansion():
    # x = Phi q  <=>  q = Phi^T M x for mass-normalized modes; checked on a known q
    mass, stiffness = np.diag([2.0, 1.0, 1.5]), np.array([[3.0, -1.0, 0.0], [-1.0, 2.0, -1.0], [0.0, -1.0, 1.0]])
    modal = vib.modal_analysis(mass=mass, stiffness=stiffness)
    q = np.array([[0.3, -1.2, 0.7], [1.0, 0.0, 0.0]])
    assert modal.to_modal(q @ modal.modes.T) == pytest.approx(q, abs=1e-14)
    with pytest.raises(ValueError, match="x must have 3 entries"):
        modal.to_modal([1.0, 2.0])
