"""rotorlib.exceptions: one report per way a method falls short, caught by the handlers written before it."""

import pytest

from rotorlib import aero, exceptions, timefe


def test_a_convergence_error_is_caught_as_value_and_runtime_error():
    # two of the library's iterations that stop short: Newton for the inflow (one step from the hover start)
    with pytest.raises(ValueError):
        aero.forward_flight_inflow(0.006, advance_ratio=0.1, disk_angle=0.02, max_iter=1)
    with pytest.raises(RuntimeError) as caught:
        aero.forward_flight_inflow(0.006, advance_ratio=0.1, disk_angle=0.02, max_iter=1)
    assert type(caught.value) is exceptions.ConvergenceError
    assert issubclass(exceptions.ConvergenceError, RuntimeError) and issubclass(exceptions.ConvergenceError,
                                                                               ValueError)


def test_the_resolution_warning_is_one_class_wherever_it_is_imported():
    assert timefe.ResolutionWarning is exceptions.ResolutionWarning
    assert issubclass(exceptions.ResolutionWarning, RuntimeWarning)
