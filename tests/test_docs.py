"""Meta-tests: every public entry point is documented, and documents each of its parameters."""

import importlib
import inspect

import pytest

MODULES = ["rotorlib.vibration", "rotorlib.beams", "rotorlib.aero", "rotorlib.flap", "rotorlib.fem",
           "rotorlib.results", "rotorlib.plotting", "rotorlib.widgets"]


def _public():
    for name in MODULES:
        module = importlib.import_module(name)
        for attr in module.__all__:
            obj = getattr(module, attr)
            if inspect.isfunction(obj) or inspect.isclass(obj):
                yield f"{name}.{attr}", obj


PUBLIC = sorted(dict(_public()).items())


@pytest.mark.parametrize(("name", "obj"), PUBLIC, ids=[p[0] for p in PUBLIC])
def test_documented(name, obj):
    doc = inspect.getdoc(obj)
    assert doc and len(doc) > 20, f"{name} has no docstring"
    if inspect.isfunction(obj):
        undocumented = [p for p in inspect.signature(obj).parameters
                        if p not in ("self", "fig", "ax", "axes") and not p.startswith("_") and p not in doc]
        assert not undocumented, f"{name} does not mention its parameters {undocumented}"
