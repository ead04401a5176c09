"""The separable blade forcing (Eq. 1.120) equals the blade-element load it was built from.

Reference: the small-angle section load a(theta U_T^2 - U_P U_T) of
rotorlib.aero.section_loads, evaluated directly at random points, divided by a.
"""

import numpy as np
import pytest

from rotorlib import aero

CASES = [
    dict(advance_ratio=0.0, collective=0.12, twist=-0.1, inflow=0.05),
    dict(advance_ratio=0.35, collective=0.16, twist=-0.14, cyclic_cos=0.03, cyclic_sin=-0.1, inflow=0.02),
    dict(advance_ratio=0.3, collective=0.15, twist=-0.14, cyclic_cos=0.02, cyclic_sin=-0.08,
         inflow=aero.linear_inflow(0.006, advance_ratio=0.3, disk_angle=0.05)),
]


@pytest.mark.parametrize("case", CASES, ids=["hover", "uniform", "drees"])
def test_separable_form_equals_direct_blade_element_load(case):
    rng = np.random.default_rng(2016)
    r, psi = rng.uniform(0.0, 1.0, 2000), rng.uniform(0.0, 2 * np.pi, 2000)
    rate, slope = rng.normal(0, 0.05, 2000), rng.normal(0, 0.1, 2000)
    forcing = aero.blade_forcing(**case)
    mu = case["advance_ratio"]
    # the elastic blade: r beta' -> w*, beta -> w'
    ut = r + mu * np.sin(psi)
    inflow = case["inflow"]
    lam = inflow(r, psi) if callable(inflow) else inflow
    up = lam + rate + mu * slope * np.cos(psi)
    pitch = (case["collective"] + case["twist"] * r + case.get("cyclic_cos", 0.0) * np.cos(psi)
             + case.get("cyclic_sin", 0.0) * np.sin(psi))
    direct, _ = aero.section_loads(ut, up, pitch, lift_slope=5.7, small_angle=True)
    assert np.max(np.abs(forcing.evaluate(r, psi, rate=rate, slope=slope) - direct / 5.7)) < 1e-15 * 50


def test_terms_are_grouped_and_the_motion_terms_are_exact():
    f = aero.blade_forcing(advance_ratio=0.3, collective=0.1, inflow=0.04)
    assert {t.multiplies for t in f.terms} == {"1", "rate", "slope"}
    assert len({(t.multiplies, t.power) for t in f.terms}) == len(f.terms)
    # -U_T = -r - mu sin(psi) multiplies w*;  -mu cos(psi) U_T = -mu r cos - (mu^2/2) sin 2psi multiplies w'
    rate = {t.power: t for t in f.select("rate")}
    assert rate[1].mean == -1.0 and rate[0].sin[0] == pytest.approx(-0.3)
    slope = {t.power: t for t in f.select("slope")}
    assert slope[1].cos[0] == pytest.approx(-0.3) and slope[0].sin[1] == pytest.approx(-0.045)


def test_rigid_blade_limit_reproduces_the_flap_equation():
    # w = r beta: integrating r F dr over the blade gives the flap moment of rotorlib.flap (times 2)
    from rotorlib import flap

    case = CASES[1]
    forcing = aero.blade_forcing(**case)
    blade = flap.FlappingBlade(lock_number=1.0, **{k: v for k, v in case.items()})
    psi = np.linspace(0, 2 * np.pi, 13)
    x, w = np.polynomial.legendre.leggauss(12)
    r, w = 0.5 * (x + 1), 0.5 * w
    beta, beta_rate = 0.03, -0.01
    moment = np.array([0.5 * np.sum(w * r * forcing.evaluate(r, p, rate=r * beta_rate, slope=beta)) for p in psi])
    c, k, f = blade.coefficients(psi)
    assert moment == pytest.approx(f - c * beta_rate - (k - 1.0) * beta, abs=1e-15)


def test_bad_input():
    with pytest.raises(ValueError, match=r"advance_ratio must lie in \[0, 3\]"):
        aero.blade_forcing(advance_ratio=-0.1, inflow=0.05)
    with pytest.raises(TypeError, match="inflow must be a real scalar"):
        aero.blade_forcing(advance_ratio=0.1, inflow="drees")
    with pytest.raises(ValueError, match="multiplies must be"):
        aero.blade_forcing(advance_ratio=0.1, inflow=0.05).select("w")
