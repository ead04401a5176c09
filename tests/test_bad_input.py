"""Every public entry point rejects bad input at the door, naming the argument."""

import numpy as np
import pytest

import rotorlib as rl
from rotorlib import vibration as vib

FREE = dict(natural_frequency=2.0, damping_ratio=0.1, x0=1.0, v0=0.0)
FORCED = dict(natural_frequency=2.0, stiffness=1.0, force_amplitude=1.0, forcing_frequency=1.0, damping_ratio=0.1)

CASES = [
    # (function, positional args, keyword overrides, error, text the message must contain)
    (vib.free_response, ([0, 1],), {"natural_frequency": -1.0}, ValueError, "natural_frequency must be positive"),
    (vib.free_response, ([0, 1],), {"natural_frequency": 0.0}, ValueError, "natural_frequency must be positive"),
    (vib.free_response, ([0, 1],), {"damping_ratio": -0.1}, ValueError, "damping_ratio must be non-negative"),
    (vib.free_response, ([0, 1],), {"damping_ratio": np.nan}, ValueError, "damping_ratio must be finite"),
    (vib.free_response, ([0, 1],), {"x0": np.inf}, ValueError, "x0 must be finite"),
    (vib.free_response, ([0, 1],), {"v0": "fast"}, TypeError, "v0 must be a real scalar"),
    (vib.free_response, ([0, 1],), {"natural_frequency": [1.0, 2.0]}, TypeError,
     "natural_frequency must be a real scalar"),
    (vib.free_response, ([0, np.nan],), {}, ValueError, "t must be finite"),
    (vib.free_response, ([-1.0, 0.0],), {}, ValueError, "t must be non-negative"),
    (vib.free_response, ("soon",), {}, TypeError, "t must be a real number"),
    (vib.free_response, ([[0, 1], [2]],), {}, TypeError, "t must be a real number"),
    (vib.free_response, ([0, 1j],), {}, TypeError, "t must be a real number"),
    (vib.forced_response, ([0, 1],), {"stiffness": 0.0}, ValueError, "stiffness must be positive"),
    (vib.forced_response, ([0, 1],), {"forcing_frequency": -2.0}, ValueError, "forcing_frequency must be non-negative"),
    (vib.forced_response, ([0, 1],), {"force_amplitude": None}, TypeError, "force_amplitude must be a real scalar"),
    (vib.forced_response, ([0, 1],), {"damping_ratio": True}, TypeError, "damping_ratio must be a real scalar"),
    (vib.forced_response, ([0, 1],), {"natural_frequency": np.inf}, ValueError, "natural_frequency must be finite"),
    (vib.amplification_factor, ([0.5, -1.0],), {"damping_ratio": 0.1}, ValueError,
     "frequency_ratio must be non-negative"),
    (vib.amplification_factor, (0.5,), {"damping_ratio": -0.1}, ValueError, "damping_ratio must be non-negative"),
    (vib.amplification_factor, ([0.5, 1.0, 2.0],), {"damping_ratio": [0.1, 0.2]}, ValueError,
     "frequency_ratio (3,), damping_ratio (2,)"),
    (vib.amplification_factor, (np.nan,), {"damping_ratio": 0.1}, ValueError, "frequency_ratio must be finite"),
    (vib.phase_angle, ("x",), {"damping_ratio": 0.1}, TypeError, "frequency_ratio must be a real number"),
    (vib.phase_angle, (1.0,), {"damping_ratio": [0.1, np.inf]}, ValueError, "damping_ratio must be finite"),
    (vib.phase_angle, ([1.0, 2.0],), {"damping_ratio": [0.1, 0.2, 0.3]}, ValueError, "shapes do not broadcast"),
    (vib.peak_amplification, (), {"damping_ratio": -1.0}, ValueError, "damping_ratio must be non-negative"),
    (vib.damping_regime, (), {"damping_ratio": "low"}, TypeError, "damping_ratio must be a real scalar"),
    (vib.frequency_response, ([],), {"damping_ratio": 0.1}, ValueError,
     "frequency_ratio must be a non-empty 1-D array"),
    (vib.frequency_response, ([[0.1, 0.2]],), {"damping_ratio": 0.1}, ValueError,
     "frequency_ratio must be a non-empty 1-D array"),
    (vib.frequency_response, ([0.1, 0.2],), {"damping_ratio": [[0.1]]}, ValueError,
     "damping_ratio must be a scalar or a 1-D array"),
]


def _call(func, args, overrides):
    base = FREE if func is vib.free_response else FORCED if func is vib.forced_response else {}
    return func(*args, **{**base, **overrides})


@pytest.mark.parametrize(("func", "args", "overrides", "error", "text"), CASES,
                         ids=[f"{c[0].__name__}-{c[4][:30]}" for c in CASES])
def test_bad_input_is_named(func, args, overrides, error, text):
    with pytest.raises(error) as info:
        _call(func, args, overrides)
    assert text in str(info.value)


@pytest.mark.parametrize("call", [
    lambda: vib.free_response([0.0, 1.0], 2.0),
    lambda: vib.amplification_factor(1.0, 0.1),
    lambda: vib.phase_angle(1.0, 0.1),
    lambda: vib.peak_amplification(0.1),
    lambda: vib.damping_regime(0.1),
    lambda: vib.frequency_response([1.0], 0.1),
    lambda: vib.two_dof_frequencies(1.0, 1.0, 1.0, 1.0),
    lambda: vib.two_dof_matrices(1.0, 1.0, 1.0, 1.0),
    lambda: vib.modal_analysis(np.eye(2), np.eye(2)),
])
def test_physics_arguments_are_keyword_only(call):
    with pytest.raises(TypeError, match="positional argument"):
        call()


def test_widgets_bad_input():
    draw = rl.widgets.free_vibration_explorer
    with pytest.raises(TypeError, match="draw must be callable"):
        rl.widgets.scrubber("plot", damping_ratio=[0.1])
    with pytest.raises(ValueError, match="needs at least one parameter"):
        rl.widgets.scrubber(draw)
    with pytest.raises(ValueError, match="damping_ratio must be a non-empty list"):
        rl.widgets.scrubber(draw, damping_ratio=[])
    with pytest.raises(ValueError, match="more than 200"):
        rl.widgets.scrubber(draw, damping_ratio=list(range(15)), x0=list(range(15)))
    with pytest.raises(ValueError, match="slider damping_ratio must be"):
        rl.widgets.live(draw, damping_ratio=(1.0, 0.0, 0.1))
    with pytest.raises(ValueError, match="slider damping_ratio must be"):
        rl.widgets.live(draw, damping_ratio="wide")
    with pytest.raises(ValueError, match="at least one slider"):
        rl.widgets.live(draw)


def test_unknown_submodule():
    with pytest.raises(AttributeError, match="has no attribute 'fem_typo'"):
        rl.fem_typo
